//! Fixed-step classical Runge-Kutta (RK4) integration, generic over the state type, with
//! caller-owned scratch space so that a step never allocates (model.md 3.3).
//!
//! A state only needs the two vector operations RK4 uses ([`OdeState`]); it is implemented
//! for every `SVector<f64, N>` and by the closed loop's composite state (plant + weights,
//! which touches only the active network nodes).

use crate::model::error::ModelError;
use nalgebra::SVector;

/// The vector-space operations RK4 needs, done in place.
pub trait OdeState: Clone {
    /// `self = base + a * d`
    fn set_axpy(&mut self, base: &Self, a: f64, d: &Self);
    /// `self += a * d`
    fn add_scaled(&mut self, a: f64, d: &Self);
}

impl<const N: usize> OdeState for SVector<f64, N> {
    #[inline]
    fn set_axpy(&mut self, base: &Self, a: f64, d: &Self) {
        for i in 0..N {
            self[i] = base[i] + a * d[i];
        }
    }
    #[inline]
    fn add_scaled(&mut self, a: f64, d: &Self) {
        for i in 0..N {
            self[i] += a * d[i];
        }
    }
}

/// A right-hand side `dx = f(t, x)`. It may fail (barrier crossed, non-finite value, stroke
/// limit); the failure stops the step and leaves the state untouched.
pub trait OdeSystem<S> {
    fn rhs(&mut self, t: f64, x: &S, dx: &mut S) -> Result<(), ModelError>;
}

/// Scratch space for one RK4 step (the four stages and the stage state).
#[derive(Clone, Debug)]
pub struct Rk4<S> {
    k1: S,
    k2: S,
    k3: S,
    k4: S,
    tmp: S,
}

impl<S: OdeState> Rk4<S> {
    /// Scratch space shaped like `proto` (its values are irrelevant).
    pub fn new(proto: &S) -> Self {
        Rk4 {
            k1: proto.clone(),
            k2: proto.clone(),
            k3: proto.clone(),
            k4: proto.clone(),
            tmp: proto.clone(),
        }
    }

    /// One classical RK4 step of size `h` from `(t, x)`. On error `x` is unchanged.
    pub fn step<F: OdeSystem<S>>(
        &mut self,
        sys: &mut F,
        t: f64,
        x: &mut S,
        h: f64,
    ) -> Result<(), ModelError> {
        let half = 0.5 * h;
        sys.rhs(t, x, &mut self.k1)?;
        self.tmp.set_axpy(x, half, &self.k1);
        sys.rhs(t + half, &self.tmp, &mut self.k2)?;
        self.tmp.set_axpy(x, half, &self.k2);
        sys.rhs(t + half, &self.tmp, &mut self.k3)?;
        self.tmp.set_axpy(x, h, &self.k3);
        sys.rhs(t + h, &self.tmp, &mut self.k4)?;
        x.add_scaled(h / 6.0, &self.k1);
        x.add_scaled(h / 3.0, &self.k2);
        x.add_scaled(h / 3.0, &self.k3);
        x.add_scaled(h / 6.0, &self.k4);
        Ok(())
    }
}

/// How an interval of length `h` is cut into solver steps of nominal size `dt`: `n_full`
/// steps of exactly `dt` and, if the interval is not a multiple of `dt`, one shorter last
/// step `last`. Intervals within a relative 1e-9 of a multiple of `dt` count as a multiple
/// (so that a communication step of 0.10000000000000003 with dt = 1e-3 gives 100 steps, not
/// 100 plus one of 3e-17 s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubSteps {
    pub n_full: u64,
    pub last: f64,
    pub dt: f64,
}

impl SubSteps {
    pub fn new(h: f64, dt: f64) -> Self {
        let ratio = h / dt;
        let nearest = ratio.round();
        if nearest >= 1.0 && (ratio - nearest).abs() <= 1e-9 * nearest.max(1.0) {
            return SubSteps {
                n_full: nearest as u64,
                last: 0.0,
                dt: h / nearest,
            };
        }
        let n_full = ratio.floor().max(0.0);
        let last = h - n_full * dt;
        SubSteps {
            n_full: n_full as u64,
            last: if last > 0.0 { last } else { 0.0 },
            dt,
        }
    }

    /// Total number of solver steps.
    pub fn count(&self) -> u64 {
        self.n_full + u64::from(self.last > 0.0)
    }

    /// Start time and size of solver step `k` (0-based) of an interval starting at `t0`.
    /// Times are `t0 + k * dt`, never accumulated sums.
    #[inline]
    pub fn step(&self, t0: f64, k: u64) -> (f64, f64) {
        let tk = t0 + k as f64 * self.dt;
        if k < self.n_full {
            (tk, self.dt)
        } else {
            (tk, self.last)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Harmonic;
    impl OdeSystem<SVector<f64, 2>> for Harmonic {
        fn rhs(
            &mut self,
            _t: f64,
            x: &SVector<f64, 2>,
            dx: &mut SVector<f64, 2>,
        ) -> Result<(), ModelError> {
            dx[0] = x[1];
            dx[1] = -x[0];
            Ok(())
        }
    }

    fn error_at_pi(n: u64) -> f64 {
        let mut x = SVector::<f64, 2>::new(1.0, 0.0);
        let mut rk = Rk4::new(&x);
        let h = std::f64::consts::PI / n as f64;
        for k in 0..n {
            rk.step(&mut Harmonic, k as f64 * h, &mut x, h).unwrap();
        }
        ((x[0] + 1.0).powi(2) + x[1].powi(2)).sqrt()
    }

    #[test]
    fn rk4_is_fourth_order_on_harmonic_oscillator() {
        // x'' = -x, x(0) = 1: x(pi) = -1 exactly. Halving h must divide the error by ~16.
        let e1 = error_at_pi(50);
        let e2 = error_at_pi(100);
        let e3 = error_at_pi(200);
        let p1 = (e1 / e2).log2();
        let p2 = (e2 / e3).log2();
        assert!((p1 - 4.0).abs() < 0.1, "observed order {p1}");
        assert!((p2 - 4.0).abs() < 0.1, "observed order {p2}");
    }

    #[test]
    fn substeps_split_intervals() {
        let s = SubSteps::new(0.10000000000000003, 1e-3);
        assert_eq!((s.n_full, s.last), (100, 0.0));
        let s = SubSteps::new(2.5e-3, 1e-3);
        assert_eq!(s.n_full, 2);
        assert!((s.last - 0.5e-3).abs() < 1e-15);
        assert_eq!(s.count(), 3);
        let s = SubSteps::new(1e-7, 1e-4);
        assert_eq!((s.n_full, s.count()), (0, 1));
        assert!((s.last - 1e-7).abs() < 1e-20);
    }
}
