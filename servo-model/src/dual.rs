//! Forward-mode dual numbers: exact directional derivatives of the models' own equations.
//!
//! A [`Dual`] carries a value and a tangent (its derivative along one direction). Code
//! written over the [`Real`] trait runs with `f64` (the Co-Simulation and Model Exchange
//! evaluations: [`Real`] for `f64` is the plain arithmetic, so the `f64` code is the same
//! machine code as before it became generic) and with `Dual`, which gives f(x) and
//! f'(x) s for a seed direction s in one pass: the directional derivative that
//! `fmi2GetDirectionalDerivative` asks for, exact to rounding (no difference quotient, no
//! step size to choose). Branches compare values ([`Real::v`]): at a kink (a valve edge at
//! zero drop, a saturation) the derivative is the one of the branch the value takes.
//!
//! Rules (x = a + b ε with ε² = 0):
//! (a + b ε)(c + d ε) = ac + (ad + bc) ε; (a + b ε)/(c + d ε) = a/c + (b - (a/c) d)/c ε;
//! sqrt(a + b ε) = sqrt a + b/(2 sqrt a) ε; exp(a + b ε) = e^a + b e^a ε;
//! |a + b ε| = |a| + sgn(a) b ε; sin(a + b ε) = sin a + b cos a ε, cos(a + b ε) =
//! cos a - b sin a ε; atan(a + b ε) = atan a + b/(1 + a²) ε.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// The scalar of the generic model code: `f64`, or [`Dual`] for derivatives.
pub trait Real:
    Copy
    + Debug
    + PartialEq
    + Default
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
{
    /// A constant (tangent 0).
    fn c(v: f64) -> Self;
    /// The value.
    fn v(self) -> f64;
    fn sqrt(self) -> Self;
    fn exp(self) -> Self;
    fn abs(self) -> Self;
    /// (sin, cos) ([`crate::math::sin_cos`] for f64).
    fn sin_cos(self) -> (Self, Self);
    fn atan(self) -> Self;
    /// max(self, c) with `f64::max`'s value (NaN loses); the tangent of the branch taken.
    fn max_c(self, c: f64) -> Self;
    /// max(self, o) with `f64::max`'s value; the tangent of the branch taken.
    fn max(self, o: Self) -> Self;
    /// The zero-drop root of [M2]: 0 (a constant) for a negative value, else sqrt; NaN
    /// stays NaN ([`crate::plant::valve::root_drop`]).
    #[inline(always)]
    fn root_drop(self) -> Self {
        if self.v() < 0.0 {
            Self::c(0.0)
        } else {
            self.sqrt()
        }
    }
}

/// Symmetric saturation |u| <= u_max (model.md 1.2), NaN passing through; `u_max = +inf`
/// means none. (Shared by the plant's valve and the controller's command.)
#[inline]
pub fn saturate<T: Real>(u: T, u_max: f64) -> T {
    if u.v() > u_max {
        T::c(u_max)
    } else if u.v() < -u_max {
        T::c(-u_max)
    } else {
        u
    }
}

impl Real for f64 {
    #[inline(always)]
    fn c(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn v(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn exp(self) -> f64 {
        crate::math::exp(self)
    }
    #[inline(always)]
    fn abs(self) -> f64 {
        f64::abs(self)
    }
    #[inline(always)]
    fn sin_cos(self) -> (f64, f64) {
        crate::math::sin_cos(self)
    }
    #[inline(always)]
    fn atan(self) -> f64 {
        crate::math::atan(self)
    }
    #[inline(always)]
    fn max_c(self, c: f64) -> f64 {
        f64::max(self, c)
    }
    #[inline(always)]
    fn max(self, o: f64) -> f64 {
        f64::max(self, o)
    }
    /// The same values as the default: sqrt(+0) = +0 for a negative value, and -0, NaN and
    /// the rest pass the select unchanged (one SSE2 `maxsd` of 0 and the value, instead of
    /// a compare and a mask after the root).
    #[inline(always)]
    fn root_drop(self) -> f64 {
        f64::sqrt(if 0.0 > self { 0.0 } else { self })
    }
}

/// A value and its tangent along one direction.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dual {
    pub v: f64,
    pub d: f64,
}

impl Dual {
    /// A variable with tangent `d` (the seed of the direction).
    pub const fn new(v: f64, d: f64) -> Dual {
        Dual { v, d }
    }
}

impl Real for Dual {
    #[inline(always)]
    fn c(v: f64) -> Dual {
        Dual { v, d: 0.0 }
    }
    #[inline(always)]
    fn v(self) -> f64 {
        self.v
    }
    #[inline]
    fn sqrt(self) -> Dual {
        let s = self.v.sqrt();
        // d sqrt(a) = da/(2 sqrt a); a constant stays constant (also at a = 0)
        let d = if self.d == 0.0 {
            0.0
        } else {
            self.d / (2.0 * s)
        };
        Dual { v: s, d }
    }
    #[inline]
    fn exp(self) -> Dual {
        let e = crate::math::exp(self.v);
        Dual {
            v: e,
            d: self.d * e,
        }
    }
    #[inline]
    fn abs(self) -> Dual {
        if self.v < 0.0 {
            -self
        } else {
            self
        }
    }
    #[inline]
    fn sin_cos(self) -> (Dual, Dual) {
        let (s, c) = crate::math::sin_cos(self.v);
        (
            Dual {
                v: s,
                d: self.d * c,
            },
            Dual {
                v: c,
                d: -self.d * s,
            },
        )
    }
    #[inline]
    fn atan(self) -> Dual {
        Dual {
            v: crate::math::atan(self.v),
            d: self.d / (1.0 + self.v * self.v),
        }
    }
    #[inline]
    fn max_c(self, c: f64) -> Dual {
        self.max(Dual::c(c))
    }
    #[inline]
    fn max(self, o: Dual) -> Dual {
        if self.v.max(o.v) == self.v {
            self
        } else {
            o
        }
    }
}

impl Add for Dual {
    type Output = Dual;
    #[inline(always)]
    fn add(self, o: Dual) -> Dual {
        Dual {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}

impl Sub for Dual {
    type Output = Dual;
    #[inline(always)]
    fn sub(self, o: Dual) -> Dual {
        Dual {
            v: self.v - o.v,
            d: self.d - o.d,
        }
    }
}

impl Mul for Dual {
    type Output = Dual;
    #[inline(always)]
    fn mul(self, o: Dual) -> Dual {
        Dual {
            v: self.v * o.v,
            d: self.v * o.d + self.d * o.v,
        }
    }
}

impl Div for Dual {
    type Output = Dual;
    #[inline(always)]
    fn div(self, o: Dual) -> Dual {
        let q = self.v / o.v;
        Dual {
            v: q,
            d: (self.d - q * o.d) / o.v,
        }
    }
}

impl Neg for Dual {
    type Output = Dual;
    #[inline(always)]
    fn neg(self) -> Dual {
        Dual {
            v: -self.v,
            d: -self.d,
        }
    }
}

impl AddAssign for Dual {
    #[inline(always)]
    fn add_assign(&mut self, o: Dual) {
        *self = *self + o;
    }
}

impl SubAssign for Dual {
    #[inline(always)]
    fn sub_assign(&mut self, o: Dual) {
        *self = *self - o;
    }
}

impl MulAssign for Dual {
    #[inline(always)]
    fn mul_assign(&mut self, o: Dual) {
        *self = *self * o;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central difference of f at x (step h).
    fn central(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    /// f(x) over `Real`, evaluated with f64 and with a dual seeded 1: the value is the f64
    /// result bit for bit and the tangent matches a central difference.
    #[test]
    fn tangents_match_central_differences() {
        fn f<T: Real>(x: T) -> T {
            let a = x * x - T::c(3.0) * x + T::c(0.5);
            let b = (x * x + T::c(1.0)).sqrt() / (T::c(2.0) - x);
            let (sn, cs) = (T::c(1.3) * x).sin_cos();
            (-a).abs() + b * (T::c(-0.2) * x).exp() + sn * cs.atan()
        }
        for x in [-1.7, -0.3, 0.4, 1.1, 1.9] {
            let d = f(Dual::new(x, 1.0));
            assert_eq!(d.v.to_bits(), f(x).to_bits());
            let fd = central(f::<f64>, x, 1e-6);
            assert!(
                (d.d - fd).abs() <= 1e-7 * fd.abs().max(1.0),
                "x {x}: {} vs {fd}",
                d.d
            );
        }
    }

    /// Constants have no tangent, also through sqrt at 0.
    #[test]
    fn constants_stay_constant() {
        let z = Dual::c(0.0).sqrt();
        assert_eq!((z.v, z.d), (0.0, 0.0));
        let k = Dual::c(2.0) * Dual::new(3.0, 1.0);
        assert_eq!((k.v, k.d), (6.0, 2.0));
    }
}
