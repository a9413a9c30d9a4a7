//! The transcendental functions of the model code, in one place.
//!
//! Every sin, cos, exp, atan (and any other libm call the model needs later: tanh, ln, powf,
//! ...) of the plant, the controller and the closed loop goes through this module, so that a
//! switch to a portable implementation (for the same bits on every platform, whatever the
//! system's libm) is a change here only. Today each function is the standard library's,
//! i.e. the platform libm. `sqrt` is not here: IEEE 754 requires it correctly rounded, so it
//! is the same on every platform.

/// sin x.
#[inline]
pub fn sin(x: f64) -> f64 {
    x.sin()
}

/// cos x.
#[inline]
pub fn cos(x: f64) -> f64 {
    x.cos()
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
    x.exp()
}

/// atan x.
#[inline]
pub fn atan(x: f64) -> f64 {
    x.atan()
}

/// tanh x.
#[inline]
pub fn tanh(x: f64) -> f64 {
    x.tanh()
}

/// ln x.
#[inline]
pub fn ln(x: f64) -> f64 {
    x.ln()
}

/// x^y.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    x.powf(y)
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
