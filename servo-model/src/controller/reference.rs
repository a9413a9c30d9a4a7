//! The built-in reference [M7] and the time-varying constraints [M8]-[M9], each with its
//! exact derivatives up to the third (model.md 2).

use super::backstep::{ChainTime, LawTime, TailTime};
use super::{Constraints, ControllerParams, Reference};
use crate::dual::Real;
use crate::math;
use serde::{Deserialize, Serialize};

/// [M7] yd = Ad atan(sin(wd t)) (1 - e^{-t}) and yd', yd'', yd''' at t (generic over
/// [`Real`]: with a dual t, the tangents are the next derivatives, yd'''' included).
///
/// Cost: one sin/cos pair, one atan, one exp.
#[inline]
pub fn builtin_reference<T: Real>(ad: f64, wd: f64, t: T) -> Reference<T> {
    let (s, c) = (T::c(wd) * t).sin_cos();
    builtin_reference_from(ad, wd, s, c, (-t).exp())
}

/// [M7] from s = sin(wd t), c = cos(wd t) and e = e^{-t}.
#[inline]
pub fn builtin_reference_from<T: Real>(ad: f64, wd: f64, s: T, c: T, e: T) -> Reference<T> {
    let h = RefHead::new(ad, wd, s, c, e);
    let yd = h.yd();
    Reference {
        yd: [yd[0], yd[1], yd[2], h.yd3(ad, wd, c)],
    }
}

/// The part of [M7] the backstepping chain needs at a stage (a, a', a'', b = 1 - e^{-t}
/// and yd..yd''), shared by [`builtin_reference_from`] and the closed loop's stage samples.
#[derive(Clone, Copy)]
pub(crate) struct RefHead<T = f64> {
    s2: T,
    iq: T,
    a: [T; 3],
    b0: T,
    e: T,
}

impl<T: Real> RefHead<T> {
    #[inline(always)]
    pub(crate) fn new(ad: f64, wd: f64, s: T, c: T, e: T) -> RefHead<T> {
        let k = T::c;
        let s2 = s * s;
        let q = k(1.0) + s2; // [M7] q = 1 + s^2
        let iq = k(1.0) / q;
        let a0 = k(ad) * s.atan(); // [M7] a = Ad atan(s)
        let a1 = k(ad * wd) * c * iq; // [M7] a' = Ad wd c/q
        let a2 = k(-ad * wd * wd) * s * (k(3.0) - s2) * iq * iq; // [M7] a'' = -Ad wd^2 s (3 - s^2)/q^2
        let b0 = k(1.0) - e; // [M7] b = 1 - e^{-t}
        RefHead {
            s2,
            iq,
            a: [a0, a1, a2],
            b0,
            e,
        }
    }

    /// yd, yd', yd'' ([M7], Leibniz).
    #[inline(always)]
    pub(crate) fn yd(&self) -> [T; 3] {
        let [a0, a1, a2] = self.a;
        let (b0, e) = (self.b0, self.e);
        let (b1, b2) = (e, -e); // [M7] b' = e^{-t}, b'' = -e^{-t}
        [
            a0 * b0,                                 // [M7] yd = a b
            a1 * b0 + a0 * b1,                       // [M7] Leibniz, n = 1
            a2 * b0 + T::c(2.0) * a1 * b1 + a0 * b2, // [M7] Leibniz, n = 2
        ]
    }

    /// yd''' ([M7], Leibniz) with the parameters and c = cos(wd t) of [`RefHead::new`].
    #[inline(always)]
    pub(crate) fn yd3(&self, ad: f64, wd: f64, c: T) -> T {
        let k = T::c;
        let (s2, iq) = (self.s2, self.iq);
        // [M7] a'''
        let a3 = k(-ad * wd * wd * wd) * c * (k(3.0) - k(12.0) * s2 + s2 * s2) * iq * iq * iq;
        let [a0, a1, a2] = self.a;
        let (b0, e) = (self.b0, self.e);
        let (b1, b2, b3) = (e, -e, e); // [M7] b' = e^{-t}, b'' = -e^{-t}, b''' = e^{-t}
        a3 * b0 + k(3.0) * a2 * b1 + k(3.0) * a1 * b2 + a0 * b3 // [M7] Leibniz, n = 3
    }
}

/// [M8] k_bi = c_i + a_i sin(w_k t) and [M9] k_ai = k_bi - D_i, with derivatives to the third
/// (generic over [`Real`] as [`builtin_reference`]).
///
/// Cost: one sin/cos pair shared by the three constraints.
#[inline]
pub fn sinusoidal_constraints<T: Real>(
    c: &[f64; 3],
    a: &[f64; 3],
    wk: f64,
    d: &[f64; 3],
    t: T,
) -> Constraints<T> {
    let (s, co) = (T::c(wk) * t).sin_cos();
    sinusoidal_constraints_from(c, a, wk, d, s, co)
}

/// [M8]-[M9] from s = sin(w_k t), co = cos(w_k t) (time gains left at their default).
#[inline]
pub fn sinusoidal_constraints_from<T: Real>(
    c: &[f64; 3],
    a: &[f64; 3],
    wk: f64,
    d: &[f64; 3],
    s: T,
    co: T,
) -> Constraints<T> {
    let mut out = Constraints::default();
    sinusoidal_constraints_into(c, a, wk, d, s, co, &mut out);
    out
}

/// [`sinusoidal_constraints_from`] written into `out.kb`, `out.ka` (gains untouched).
#[inline(always)]
pub fn sinusoidal_constraints_into<T: Real>(
    c: &[f64; 3],
    a: &[f64; 3],
    wk: f64,
    d: &[f64; 3],
    s: T,
    co: T,
    out: &mut Constraints<T>,
) {
    let k = T::c;
    for i in 0..3 {
        let kb = [
            k(c[i]) + k(a[i]) * s,        // [M8] k_bi
            k(a[i] * wk) * co,            // [M8] k_bi'
            k(-a[i] * wk * wk) * s,       // [M8] k_bi''
            k(-a[i] * wk * wk * wk) * co, // [M8] k_bi'''
        ];
        out.kb[i] = kb;
        // [M9] k_ai = k_bi - D_i (D_i constant)
        out.ka[i] = [kb[0] - k(d[i]), kb[1], kb[2], kb[3]];
    }
}

/// The sinusoids and the exponential of the time-varying signals at one instant
/// (model.md 2, 4): sin/cos of wd t ([M7]), of w_k t ([M8]) and of t (the flow error
/// w(t) = w_amp (sin t + 2) of 4.1/4.2), and e^{-t} ([M7]).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Phases {
    pub sd: f64,
    pub cd: f64,
    pub sk: f64,
    pub ck: f64,
    pub s1: f64,
    pub c1: f64,
    pub e: f64,
}

/// [`Phases`] of a fixed time step dt, to advance phases by dt with the angle-addition
/// formulas instead of new transcendental calls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseStep {
    pub dt: f64,
    pub ph: Phases,
}

impl Phases {
    /// The phases dt later: sin(a + b) = sin a cos b + cos a sin b,
    /// cos(a + b) = cos a cos b - sin a sin b, e^{-(t + dt)} = e^{-t} e^{-dt} (a few
    /// roundings: the accuracy of a direct evaluation).
    #[inline(always)]
    pub fn advanced(&self, st: &PhaseStep) -> Phases {
        let d = &st.ph;
        Phases {
            sd: self.sd * d.cd + self.cd * d.sd,
            cd: self.cd * d.cd - self.sd * d.sd,
            sk: self.sk * d.ck + self.ck * d.sk,
            ck: self.ck * d.ck - self.sk * d.sk,
            s1: self.s1 * d.c1 + self.c1 * d.s1,
            c1: self.c1 * d.c1 - self.s1 * d.s1,
            e: self.e * d.e,
        }
    }
}

impl ControllerParams {
    /// The [`Phases`] at t (three sin/cos pairs, one exp).
    #[inline]
    pub fn phases(&self, t: f64) -> Phases {
        let (sd, cd) = math::sin_cos(self.wd * t);
        let (sk, ck) = math::sin_cos(self.kb_w * t);
        let (s1, c1) = math::sin_cos(t);
        Phases {
            sd,
            cd,
            sk,
            ck,
            s1,
            c1,
            e: math::exp(-t),
        }
    }

    /// The [`PhaseStep`] of dt.
    pub fn phase_step(&self, dt: f64) -> PhaseStep {
        PhaseStep {
            dt,
            ph: self.phases(dt),
        }
    }

    /// [`ControllerParams::reference`] from the phases at t.
    #[inline]
    pub fn reference_from(&self, ph: &Phases) -> Reference {
        builtin_reference_from(self.ad, self.wd, ph.sd, ph.cd, ph.e)
    }

    /// The time-only inputs of the backstepping chain ([`ChainTime`]: yd..yd'' of [M7],
    /// k_ai of [M9], beta1, beta2 and gbar1' of (20), 3.1) from the phases at t, computed
    /// with the operations of [`ControllerParams::reference_from`] and
    /// [`ControllerParams::constraints_into`] (so the same values), without the rest of
    /// [`Constraints`] (what only the control law [M13] needs). `valid` also needs yd'''.
    #[inline(always)]
    pub(crate) fn chain_time_from(&self, ph: &Phases) -> ChainTime {
        let h = RefHead::new(self.ad, self.wd, ph.sd, ph.cd, ph.e);
        let yd = h.yd();
        let yd3 = h.yd3(self.ad, self.wd, ph.cd);
        let (c, a, d, wk) = (&self.kb_c, &self.kb_a, &self.d, self.kb_w);
        let (s, co) = (ph.sk, ph.ck);
        let ka = [
            (c[0] + a[0] * s) - d[0], // [M8] k_b1, [M9] k_a1 = k_b1 - D1
            (c[1] + a[1] * s) - d[1], // [M8]-[M9] k_a2
            (c[2] + a[2] * s) - d[2], // [M8]-[M9] k_a3
        ];
        let ka1d = a[0] * wk * co; // [M8] k_a1' = k_b1'
        let ka2d = a[1] * wk * co; // [M8] k_a2'
        let ka1dd = -a[0] * wk * wk * s; // [M8] k_a1''
        let ik = [1.0 / ka[0], 1.0 / ka[1]];
        let r = [ka1d * ik[0], ka2d * ik[1]]; // 3: r_i = k_ai'/k_ai
        let r1_dot = ka1dd * ik[0] - r[0] * r[0]; // 3.1: r_1' = k_a1''/k_a1 - r_1^2
        let gbar = [
            (r[0] * r[0] + self.delta[0]).sqrt(), // (20) gbar_i = sqrt(r_i^2 + delta_i)
            (r[1] * r[1] + self.delta[1]).sqrt(), // (20)
        ];
        let ig1 = 1.0 / gbar[0];
        let rr1 = r[0] * r1_dot;
        let beta = [
            self.gamma[0] + gbar[0], // 3: beta_i = gamma_i + gbar_i
            self.gamma[1] + gbar[1], // 3: beta_i
        ];
        ChainTime {
            yd,
            ka,
            beta,
            gbar1_dot: rr1 * ig1, // 3.1: gbar_1' = r_1 r_1'/gbar_1
            valid: ChainTime::t_only_valid(yd3, beta[0], &ka),
        }
    }

    /// The time-only inputs of the control law [M13] ([`LawTime`]) from the phases at t,
    /// computed with the operations of [`ControllerParams::reference_from`] and
    /// [`ControllerParams::constraints_into`] (so the same values), without the rest of the
    /// reference and [`Constraints`] (the derivatives of k_bi, k_a3', k_a2''', r_1'' and
    /// the other gains the law does not read): the closed loop's fused step at t + h.
    #[inline(always)]
    pub(crate) fn law_time_from(&self, ph: &Phases) -> LawTime {
        let h = RefHead::new(self.ad, self.wd, ph.sd, ph.cd, ph.e);
        let yd = h.yd();
        let yd3 = h.yd3(self.ad, self.wd, ph.cd);
        let (c, a, d, wk) = (&self.kb_c, &self.kb_a, &self.d, self.kb_w);
        let (s, co) = (ph.sk, ph.ck);
        let kb = [
            c[0] + a[0] * s, // [M8] k_b1
            c[1] + a[1] * s, // [M8] k_b2
            c[2] + a[2] * s, // [M8] k_b3
        ];
        let ka = [kb[0] - d[0], kb[1] - d[1], kb[2] - d[2]]; // [M9] k_ai = k_bi - D_i
        let kad = [a[0] * wk * co, a[1] * wk * co, a[2] * wk * co]; // [M8] k_ai' = k_bi'
        let ka1dd = -a[0] * wk * wk * s; // [M8] k_a1''
        let ka2dd = -a[1] * wk * wk * s; // [M8] k_a2''
        let ka1ddd = -a[0] * wk * wk * wk * co; // [M8] k_a1'''
                                                // the gains as `time_gains` forms them
        let ik = [1.0 / ka[0], 1.0 / ka[1], 1.0 / ka[2]];
        let r = [kad[0] * ik[0], kad[1] * ik[1], kad[2] * ik[2]]; // 3: r_i = k_ai'/k_ai
        let r_dot = [
            ka1dd * ik[0] - r[0] * r[0], // 3.1: r_i' = k_ai''/k_ai - r_i^2
            ka2dd * ik[1] - r[1] * r[1], // 3.1: r_i'
        ];
        // 3.1: r_1'' = k_a1'''/k_a1 - k_a1'' k_a1'/k_a1^2 - 2 r_1 r_1'
        let r1_ddot = ka1ddd * ik[0] - ka1dd * ik[0] * r[0] - 2.0 * r[0] * r_dot[0];
        let gbar = [
            (r[0] * r[0] + self.delta[0]).sqrt(), // (20) gbar_i = sqrt(r_i^2 + delta_i)
            (r[1] * r[1] + self.delta[1]).sqrt(), // (20)
            (r[2] * r[2] + self.delta[2]).sqrt(), // (20)
        ];
        let ig1 = 1.0 / gbar[0];
        let rr1 = r[0] * r_dot[0];
        let gbar_dot = [
            rr1 * ig1,                 // 3.1: gbar_i' = r_i r_i'/gbar_i
            r[1] * r_dot[1] / gbar[1], // 3.1: gbar_i'
        ];
        // 3.1: gbar_1'' = (r_1'^2 + r_1 r_1'')/gbar_1 - (r_1 r_1')^2/gbar_1^3
        let gbar1_ddot = (r_dot[0] * r_dot[0] + r[0] * r1_ddot) * ig1 - rr1 * rr1 * ig1 * ig1 * ig1;
        let beta = [
            self.gamma[0] + gbar[0], // 3: beta_i = gamma_i + gbar_i
            self.gamma[1] + gbar[1], // 3: beta_i
            self.gamma[2] + gbar[2], // 3: beta_i
        ];
        LawTime {
            ct: ChainTime {
                yd,
                ka,
                beta: [beta[0], beta[1]],
                gbar1_dot: gbar_dot[0],
                valid: ChainTime::t_only_valid(yd3, beta[0], &ka),
            },
            tt: TailTime {
                yd2: yd[2],
                yd3,
                ka1: [ka[0], kad[0]],
                ka2: [ka[1], kad[1]],
                gbar_dot,
                gbar1_ddot,
                beta: [beta[0], beta[1]],
            },
            kb,
            beta3: beta[2],
        }
    }

    /// [`ControllerParams::constraints`] from the phases at t.
    #[inline]
    pub fn constraints_from(&self, ph: &Phases) -> Constraints {
        let mut c = Constraints::default();
        self.constraints_into(ph, &mut c);
        c
    }

    /// [`ControllerParams::constraints_from`] written into `c` (no copy of the result).
    #[inline(always)]
    pub fn constraints_into(&self, ph: &Phases, c: &mut Constraints) {
        sinusoidal_constraints_into(&self.kb_c, &self.kb_a, self.kb_w, &self.d, ph.sk, ph.ck, c);
        c.gains = self.time_gains(&c.ka);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    /// The stage samples' chain inputs are those of the full reference and constraints, bit
    /// for bit (with the same t-only validity).
    #[test]
    fn chain_time_from_phases_matches_the_full_sample() {
        for p in [presets::paper().controller, presets::physical().controller] {
            for k in 0..2000 {
                let t = 0.0137 * k as f64;
                let ph = p.phases(t);
                let full = ChainTime::of(&p.reference_from(&ph), &p.constraints_from(&ph));
                let light = p.chain_time_from(&ph);
                let bits = |c: &ChainTime| {
                    let mut v = vec![c.gbar1_dot.to_bits(), c.valid as u64];
                    v.extend(c.yd.iter().chain(&c.ka).chain(&c.beta).map(|x| x.to_bits()));
                    v
                };
                assert_eq!(bits(&full), bits(&light), "t = {t}");
                assert!(light.valid);
            }
        }
    }

    /// The law's time-only inputs are those of the full reference and constraints, bit for
    /// bit (every field the chain, its tail and the law read, and the t-only validity).
    #[test]
    fn law_time_from_phases_matches_the_full_sample() {
        let mut odd = presets::paper().controller;
        odd.wd = 1e120; // yd''' not finite: invalid in both
        for p in [
            presets::paper().controller,
            presets::physical().controller,
            odd,
        ] {
            for k in 0..2000 {
                let t = 0.0137 * k as f64;
                let ph = p.phases(t);
                let (r, c) = (p.reference_from(&ph), p.constraints_from(&ph));
                let (ct, tt) = (ChainTime::of(&r, &c), TailTime::of(&r, &c));
                let lt = p.law_time_from(&ph);
                let bits = |ct: &ChainTime, tt: &TailTime, kb: [f64; 3], beta3: f64| {
                    let mut v = vec![ct.gbar1_dot.to_bits(), ct.valid as u64];
                    v.extend(
                        ct.yd
                            .iter()
                            .chain(&ct.ka)
                            .chain(&ct.beta)
                            .map(|x| x.to_bits()),
                    );
                    v.extend(
                        [tt.yd2, tt.yd3, tt.gbar1_ddot, beta3]
                            .iter()
                            .chain(&tt.ka1)
                            .chain(&tt.ka2)
                            .chain(&tt.gbar_dot)
                            .chain(&tt.beta)
                            .chain(&kb)
                            .map(|x| x.to_bits()),
                    );
                    v
                };
                let kb = [c.kb[0][0], c.kb[1][0], c.kb[2][0]];
                assert_eq!(
                    bits(&ct, &tt, kb, c.gains.beta[2]),
                    bits(&lt.ct, &lt.tt, lt.kb, lt.beta3),
                    "t = {t}"
                );
                assert_eq!(r.yd[3].to_bits(), lt.tt.yd3.to_bits());
            }
        }
    }

    /// A non-finite yd''' (an absurd reference frequency, [M7]) makes a stage sample
    /// invalid, as the chain's own test of yd''' does.
    #[test]
    fn chain_time_validity_needs_a_finite_third_derivative() {
        let mut p = presets::paper().controller;
        p.wd = 1e120; // wd^3 overflows, wd^2 does not
        let ph = p.phases(0.3);
        let r = p.reference_from(&ph);
        assert!(!r.yd[3].is_finite() && r.yd[2].is_finite(), "{:?}", r.yd);
        assert!(!p.chain_time_from(&ph).valid);
        assert!(!ChainTime::of(&r, &p.constraints_from(&ph)).valid);
    }
}
