//! The built-in reference [M7] and the time-varying constraints [M8]-[M9], each with its
//! exact derivatives up to the third (model.md 2).

use super::{Constraints, Reference};

/// [M7] yd = Ad atan(sin(wd t)) (1 - e^{-t}) and yd', yd'', yd''' at t.
///
/// Cost: one sin/cos pair, one atan, one exp.
#[inline]
pub fn builtin_reference(ad: f64, wd: f64, t: f64) -> Reference {
    let (s, c) = (wd * t).sin_cos();
    let s2 = s * s;
    let q = 1.0 + s2; // [M7] q = 1 + s^2
    let iq = 1.0 / q;
    let a0 = ad * s.atan(); // [M7] a = Ad atan(s)
    let a1 = ad * wd * c * iq; // [M7] a' = Ad wd c/q
    let a2 = -ad * wd * wd * s * (3.0 - s2) * iq * iq; // [M7] a'' = -Ad wd^2 s (3 - s^2)/q^2
    let a3 = -ad * wd * wd * wd * c * (3.0 - 12.0 * s2 + s2 * s2) * iq * iq * iq; // [M7] a'''
    let e = (-t).exp();
    let b0 = 1.0 - e; // [M7] b = 1 - e^{-t}
    let (b1, b2, b3) = (e, -e, e); // [M7] b' = e^{-t}, b'' = -e^{-t}, b''' = e^{-t}
    Reference {
        yd: [
            a0 * b0,                                           // [M7] yd = a b
            a1 * b0 + a0 * b1,                                 // [M7] Leibniz, n = 1
            a2 * b0 + 2.0 * a1 * b1 + a0 * b2,                 // [M7] Leibniz, n = 2
            a3 * b0 + 3.0 * a2 * b1 + 3.0 * a1 * b2 + a0 * b3, // [M7] Leibniz, n = 3
        ],
    }
}

/// [M8] k_bi = c_i + a_i sin(w_k t) and [M9] k_ai = k_bi - D_i, with derivatives to the third.
///
/// Cost: one sin/cos pair shared by the three constraints.
#[inline]
pub fn sinusoidal_constraints(
    c: &[f64; 3],
    a: &[f64; 3],
    wk: f64,
    d: &[f64; 3],
    t: f64,
) -> Constraints {
    let (s, co) = (wk * t).sin_cos();
    let mut out = Constraints::default();
    for i in 0..3 {
        let kb = [
            c[i] + a[i] * s,           // [M8] k_bi
            a[i] * wk * co,            // [M8] k_bi'
            -a[i] * wk * wk * s,       // [M8] k_bi''
            -a[i] * wk * wk * wk * co, // [M8] k_bi'''
        ];
        out.kb[i] = kb;
        out.ka[i] = [kb[0] - d[i], kb[1], kb[2], kb[3]]; // [M9] k_ai = k_bi - D_i (D_i constant)
    }
    out
}
