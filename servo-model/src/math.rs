//! The transcendental functions of the model code, in one place.
//!
//! Every sin, cos, exp, atan (and tanh, ln, powf) of the plant, the controller and the
//! closed loop goes through this module, and each is the `libm` crate's: a pure-Rust port
//! of musl's libm, compiled with the crate like any other Rust code (no target features, no
//! FMA contraction, no runtime CPU dispatch). The FMUs therefore compute the same bits on
//! every x86-64 CPU and on win64 and aarch64 alike. The system libm would not: glibc picks
//! FMA variants of sin, cos and atan at load time on CPUs that have FMA (so two x86-64 machines
//! could differ in the last bit), and mingw's msvcrt libm differs from glibc's (win64 was
//! 1e-13 off linux64 with it). `sqrt` is not here: IEEE 754 requires it correctly rounded,
//! so it is the same everywhere.

/// sin x.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// (sin x, cos x), the same values as [`sin`] and [`cos`], from one evaluation: the
/// `libm` crate's `sincos` (musl's), which reduces the argument once instead of twice.
///
/// Bit-identical to the two calls (libm 0.2 source, checked by the tests below): all three
/// share the reduction `rem_pio2` and the kernels `k_sin(y0, y1, 1)`, `k_cos(y0, y1)` with
/// the same quadrant table (n & 3 = 0: (s, c), 1: (c, -s), 2: (-s, -c), 3: (-c, s)), give
/// `x - x` for inf/NaN, and for |x| ~< pi/4 the kernels `k_sin(x, 0, 0)`, `k_cos(x, 0)`.
/// They differ only below 2^-26: there `sin` returns x itself, `sincos` returns x below
/// 2^-27 sqrt 2 and `k_sin(x, 0, 0)` = x + x^3 (S1 + ...) between, where |x^3/6| <
/// 2^-54.5 |x| is below half an ulp of x, so it rounds to x as well; cos is 1 below
/// 2^-27 sqrt 2 in both and `k_cos(x, 0)` above.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// e^x.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// atan x.
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// tanh x.
#[inline]
pub fn tanh(x: f64) -> f64 {
    libm::tanh(x)
}

/// ln x.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// x^y.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_pair(x: f64) {
        let (s, c) = sin_cos(x);
        assert_eq!(s.to_bits(), sin(x).to_bits(), "sin {x:e}");
        assert_eq!(c.to_bits(), cos(x).to_bits(), "cos {x:e}");
    }

    /// The pair is the two single calls, bit for bit: a dense sweep over the closed loop's
    /// arguments (wd t, w_k t, t for t up to 1e4 s and beyond), every octave down to the
    /// subnormals (the small-argument branches differ in their thresholds), the branch
    /// thresholds of the reduction and the kernels, and the special values.
    #[test]
    fn sin_cos_is_sin_and_cos() {
        for k in 0..200_000 {
            let x = -50.0 + 0.000_517 * k as f64;
            assert_pair(x);
            assert_pair(x * 201.7);
        }
        for e in -1074..1024 {
            let x = 2f64.powi(e);
            for f in [
                1.0,
                1.0 - f64::EPSILON / 2.0,
                1.0 + f64::EPSILON,
                1.3,
                1.4,
                1.7,
            ] {
                assert_pair(x * f);
                assert_pair(-x * f);
            }
        }
        // high words of the thresholds of sin, cos, sincos and rem_pio2
        for hi in [
            0x3e46a09e_u64,
            0x3e500000,
            0x3fe921fb,
            0x4002d97c,
            0x400f6a7a,
            0x4012d97c,
            0x4015fdbc,
            0x401921fb,
            0x401c463b,
            0x413921fb,
            0x7fefffff,
        ] {
            for lo in [0u64, 1, 0x54442d18, 0xffffffff] {
                for d in [-2i64, -1, 0, 1, 2] {
                    let bits = ((hi << 32) | lo).wrapping_add(d as u64);
                    assert_pair(f64::from_bits(bits));
                    assert_pair(-f64::from_bits(bits));
                }
            }
        }
        for x in [
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MIN_POSITIVE,
        ] {
            assert_pair(x);
        }
        // every step time of the presets' 0..50 s runs (t = k h at 1e-4 s and 1e-3 s, the
        // phases' three arguments wd t, w_k t, t)
        let wd = 0.4 * std::f64::consts::PI;
        for k in 0..=500_000u32 {
            for t in [k as f64 * 1e-4, (k / 10) as f64 * 1e-3] {
                for x in [wd * t, 5.0 * t, t] {
                    assert_pair(x);
                }
            }
        }
    }
}
