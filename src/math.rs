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

/// (sin x, cos x), the same values as [`sin`] and [`cos`] (the standard library's
/// `sin_cos` is the pair of the two calls).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    (sin(x), cos(x))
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

    /// The pair is the two single calls, bit for bit.
    #[test]
    fn sin_cos_is_sin_and_cos() {
        for k in 0..1000 {
            let x = -50.0 + 0.1037 * k as f64;
            let (s, c) = sin_cos(x);
            assert_eq!(s.to_bits(), sin(x).to_bits());
            assert_eq!(c.to_bits(), cos(x).to_bits());
        }
    }
}
