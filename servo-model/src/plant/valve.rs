//! The servo valve (model.md 1.2): command saturation, the four-edge orifice law [M2] of the
//! two-chamber model and the load flow [M3] of the lumped model.
//!
//! All functions are branch-light, allocation-free and never panic. A NaN input propagates
//! to a NaN flow (so that the caller's finiteness check reports it) instead of being hidden.

use crate::dual::Real;

/// Command saturation |u| <= u_max (model.md 1.2, beyond the paper). `u_max = +inf` means
/// none. NaN passes through unchanged (`f64::clamp` would panic on a NaN bound and
/// `f64::max` would silently replace a NaN command by a bound).
pub use crate::dual::saturate;

/// sqrt of a metering-edge pressure drop with the zero-drop rule of [M2]: the root of a
/// negative drop is 0 (flow cannot reverse through an edge that has no pressure drop).
/// NaN stays NaN. (Generic over [`Real`] as every function of the right-hand side: with
/// dual numbers the same code gives exact directional derivatives.)
#[inline]
pub fn root_drop<T: Real>(dp: T) -> T {
    dp.root_drop() // (f64: one select before the root, the same values)
}

/// [M2]: flows of the four-edge valve at opening `u` (spool position in command units,
/// `Kf = kf ks`). Returns `(Q1, Q2)` with Q1 the flow **into** chamber 1 and Q2 the flow
/// **out of** chamber 2, so u > 0 gives Q1, Q2 >= 0 and u < 0 gives Q1, Q2 <= 0:
///
/// ```text
/// u >= 0: Q1 = Kf u sqrt(Ps - P1),  Q2 = Kf u sqrt(P2 - Pr)
/// u <  0: Q1 = Kf u sqrt(P1 - Pr),  Q2 = Kf u sqrt(Ps - P2)
/// ```
/// sgn(0) = +1 (irrelevant: u = 0 gives no flow); the root of a negative drop is 0.
#[inline]
pub fn chamber_flows(kf: f64, u: f64, p1: f64, p2: f64, ps: f64, pr: f64) -> (f64, f64) {
    chamber_flows_k(kf * u, u, p1, p2, ps, pr)
}

/// [`chamber_flows`] with `k = Kf u` given (a caller holding u over a step forms it once).
#[inline(always)]
pub(crate) fn chamber_flows_k<T: Real>(k: T, u: T, p1: T, p2: T, ps: f64, pr: f64) -> (T, T) {
    let (ps, pr) = (T::c(ps), T::c(pr));
    // [M2]
    if u.v() >= 0.0 {
        (k * root_drop(ps - p1), k * root_drop(p2 - pr))
    } else {
        (k * root_drop(p1 - pr), k * root_drop(ps - p2))
    }
}

/// [M3], generalised to Pr >= 0: the load flow Q = (Q1 + Q2)/2 of the lumped model,
///
/// ```text
/// Q = Kf u sqrt((Ps - Pr - sgn(u) PL)/2)
/// ```
/// with `dp_supply = Ps - Pr`. Derivation: the lumped model assumes the chamber pressures
/// stay symmetric about the mean of supply and return, P1 = (Ps + Pr + PL)/2 and
/// P2 = (Ps + Pr - PL)/2 (for Pr = 0 this is the paper's P1 + P2 = Ps of (7)). Then for
/// u >= 0 both metering drops of [M2] are equal, Ps - P1 = P2 - Pr = (Ps - Pr - PL)/2, and for
/// u < 0, P1 - Pr = Ps - P2 = (Ps - Pr + PL)/2; so Q1 = Q2 = Q. The /2 is the erratum of the
/// paper's (6). The root of a negative drop is 0 ([M2]'s zero-drop rule).
#[inline]
pub fn load_flow(kf: f64, u: f64, pl: f64, dp_supply: f64) -> f64 {
    let s_pl = if u >= 0.0 { pl } else { -pl };
    kf * u * root_drop(0.5 * (dp_supply - s_pl))
}

#[cfg(test)]
mod tests {
    use super::*;

    const KF: f64 = 1.2e-8;
    const PS: f64 = 7e6;

    /// The f64 zero-drop root (a select before the root) is the rule's value bit for bit:
    /// signed zeros, negative values, subnormals and infinities (and NaN stays NaN).
    #[test]
    fn f64_root_drop_is_the_zero_drop_rule() {
        let rule = |dp: f64| if dp < 0.0 { 0.0 } else { dp.sqrt() };
        for dp in [
            0.0,
            -0.0,
            -1e-300,
            -5e-324,
            5e-324,
            1e-310,
            -1.0,
            2.0,
            3.5e6,
            -7e6,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ] {
            let (a, b) = (root_drop(dp), rule(dp));
            if b.is_nan() {
                assert!(a.is_nan(), "{dp:e}");
            } else {
                assert_eq!(a.to_bits(), b.to_bits(), "{dp:e}");
            }
        }
    }

    #[test]
    fn saturation_clips_and_keeps_nan() {
        assert_eq!(saturate(12.0, 10.0), 10.0);
        assert_eq!(saturate(-12.0, 10.0), -10.0);
        assert_eq!(saturate(3.0, 10.0), 3.0);
        assert_eq!(saturate(1e300, f64::INFINITY), 1e300);
        assert!(saturate(f64::NAN, 10.0).is_nan());
    }

    #[test]
    fn flow_signs_follow_the_command() {
        let (p1, p2) = (0.5 * PS, 0.5 * PS);
        let (q1, q2) = chamber_flows(KF, 1.0, p1, p2, PS, 0.0);
        assert!(q1 > 0.0 && q2 > 0.0, "u > 0: Q1 = {q1}, Q2 = {q2}");
        let (q1n, q2n) = chamber_flows(KF, -1.0, p1, p2, PS, 0.0);
        assert!(q1n < 0.0 && q2n < 0.0, "u < 0: Q1 = {q1n}, Q2 = {q2n}");
        // Antisymmetric at the centre.
        assert_eq!(q1, -q1n);
        assert_eq!(q2, -q2n);
        let expected = KF * (0.5 * PS).sqrt();
        assert!((q1 - expected).abs() <= 1e-15 * expected);
        assert_eq!(chamber_flows(KF, 0.0, p1, p2, PS, 0.0), (0.0, 0.0));
    }

    #[test]
    fn each_branch_uses_its_own_metering_edge() {
        // u > 0 uses Ps - P1 and P2 - Pr; u < 0 uses P1 - Pr and Ps - P2.
        let (pr, p1, p2) = (0.3e6, 2e6, 5e6);
        let (q1, q2) = chamber_flows(KF, 2.0, p1, p2, PS, pr);
        assert_eq!(q1, 2.0 * KF * (PS - p1).sqrt());
        assert_eq!(q2, 2.0 * KF * (p2 - pr).sqrt());
        let (q1, q2) = chamber_flows(KF, -2.0, p1, p2, PS, pr);
        assert_eq!(q1, -2.0 * KF * (p1 - pr).sqrt());
        assert_eq!(q2, -2.0 * KF * (PS - p2).sqrt());
    }

    #[test]
    fn zero_and_negative_drops_give_zero_flow() {
        // Zero drop on both active edges.
        assert_eq!(chamber_flows(KF, 1.0, PS, 0.0, PS, 0.0), (0.0, 0.0));
        assert_eq!(chamber_flows(KF, -1.0, 0.0, PS, PS, 0.0), (0.0, 0.0));
        // Negative drops (P1 above supply, P2 below tank): zero, not NaN.
        let (q1, q2) = chamber_flows(KF, 1.0, 1.1 * PS, -1e5, PS, 0.0);
        assert_eq!((q1, q2), (0.0, 0.0));
        let (q1, q2) = chamber_flows(KF, -1.0, -1e5, 1.1 * PS, PS, 0.0);
        assert_eq!((q1, q2), (0.0, 0.0));
        // Lumped: PL beyond the metering side's range.
        assert_eq!(load_flow(KF, 1.0, 1.5 * PS, PS), 0.0);
        assert_eq!(load_flow(KF, -1.0, -1.5 * PS, PS), 0.0);
        assert_eq!(load_flow(KF, 1.0, PS, PS), 0.0);
        // NaN is not hidden.
        assert!(chamber_flows(KF, 1.0, f64::NAN, 0.0, PS, 0.0).0.is_nan());
        assert!(load_flow(KF, f64::NAN, 0.0, PS).is_nan());
    }

    #[test]
    fn load_flow_is_the_mean_of_symmetric_chamber_flows() {
        // [M3] with Pr != 0: P1 = (Ps + Pr + PL)/2, P2 = (Ps + Pr - PL)/2 give Q1 = Q2 = Q.
        let pr = 0.4e6;
        for &u in &[3.0, -3.0, 0.7, -0.2] {
            for &pl in &[-5e6, -1e6, 0.0, 2e6, 6e6] {
                let p1 = 0.5 * (PS + pr + pl);
                let p2 = 0.5 * (PS + pr - pl);
                let (q1, q2) = chamber_flows(KF, u, p1, p2, PS, pr);
                let q = load_flow(KF, u, pl, PS - pr);
                let tol = 1e-12 * q.abs().max(1e-20);
                assert!((q1 - q).abs() <= tol, "u {u} PL {pl}: Q1 {q1} vs Q {q}");
                assert!((q2 - q).abs() <= tol, "u {u} PL {pl}: Q2 {q2} vs Q {q}");
            }
        }
        // The paper's form with the /2 (erratum of (6)) at Pr = 0.
        let q = load_flow(KF, 2.0, 1e6, PS);
        assert!((q - 2.0 * KF * ((PS - 1e6) / 2.0).sqrt()).abs() <= 1e-15 * q);
    }
}
