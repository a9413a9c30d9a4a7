//! The backstepping chain of model.md 3: errors z1..z3 [M10]-[M12], the time-varying gains
//! (20), the virtual controls alpha1, alpha2 and their exact derivatives (3.1), with the
//! barrier check of model.md 5 at every z_i.
//!
//! [`Chain`] is the part both `evaluate` and `weight_rhs` need (z1 -> alpha2 -> z3);
//! [`Tail`] adds what only the control law [M13] needs (alpha2', rho23, beta3).

use super::{Constraints, Measurement, Reference};
use crate::dual::Real;
use crate::model::ModelError;

const Z_NAMES: [&str; 3] = ["z1", "z2", "z3"];
const KA_NAMES: [&str; 3] = ["k_a1", "k_a2", "k_a3"];
const YD_NAMES: [&str; 4] = ["yd", "yd'", "yd''", "yd'''"];

/// Barrier check of model.md 5 for error i (0-based here, reported 1-based): z_i and k_ai
/// finite and |z_i| < k_ai (which implies k_ai > 0).
#[inline]
fn barrier(t: f64, i: usize, z: f64, ka: f64) -> Result<(), ModelError> {
    if !z.is_finite() {
        return Err(ModelError::NonFinite {
            t,
            name: Z_NAMES[i],
            value: z,
        });
    }
    if !ka.is_finite() {
        return Err(ModelError::NonFinite {
            t,
            name: KA_NAMES[i],
            value: ka,
        });
    }
    if z.abs() < ka {
        Ok(())
    } else {
        Err(ModelError::BarrierViolated { t, i: i + 1, z, ka })
    }
}

/// The measured and reference inputs must be finite (model.md 5).
#[inline]
fn check_inputs(t: f64, r: &Reference, m: &Measurement) -> Result<(), ModelError> {
    let xs = [(m.x1, "x1"), (m.x2, "x2"), (m.x3, "x3"), (m.pl, "pl")];
    for (v, name) in xs {
        if !v.is_finite() {
            return Err(ModelError::NonFinite { t, name, value: v });
        }
    }
    for (k, &v) in r.yd.iter().enumerate() {
        if !v.is_finite() {
            return Err(ModelError::NonFinite {
                t,
                name: YD_NAMES[k],
                value: v,
            });
        }
    }
    Ok(())
}

/// z1 -> alpha1 -> alpha1' -> z2 -> alpha2 -> z3, shared by `evaluate` and `weight_rhs`.
/// (`T`: [`Real`]: f64, or dual numbers for the exact derivatives of the FMUs' Jacobians.)
#[derive(Debug, Clone, Copy)]
pub(crate) struct Chain<T = f64> {
    /// z1, z2, z3 ([M10]-[M12]).
    pub z: [T; 3],
    /// z1' = x2 - yd' (3.1).
    pub z1d: T,
    pub alpha1: T,
    /// alpha1' (3.1).
    pub alpha1d: T,
    pub alpha2: T,
    /// rho12 = (k_a2^2 - z2^2)/(k_a1^2 - z1^2) ([M11]).
    pub rho12: T,
    /// 1/(k_a1^2 - z1^2), k_a2^2 - z2^2, k_a3^2 - z3^2 (all > 0 after the barrier checks).
    pub inv_d1: T,
    pub d2: T,
    pub d3: T,
}

/// The time-only inputs of [`Chain`] at one instant: yd, yd', yd'' ([M7] or external),
/// k_a1..k_a3 ([M9]), beta1, beta2 ((20), 3) and gbar1' (3.1), with `valid`: the chain's
/// t-only tests of model.md 5 (yd''' finite, beta1 > 0, k_ai < inf).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ChainTime<T = f64> {
    pub yd: [T; 3],
    pub ka: [T; 3],
    pub beta: [T; 2],
    pub gbar1_dot: T,
    pub valid: bool,
}

impl<T: Real> ChainTime<T> {
    /// From a reference and constraints (with their gains).
    #[inline(always)]
    pub fn of(r: &Reference<T>, c: &Constraints<T>) -> ChainTime<T> {
        let ka = [c.ka[0][0], c.ka[1][0], c.ka[2][0]];
        let gn = &c.gains;
        ChainTime {
            yd: [r.yd[0], r.yd[1], r.yd[2]],
            ka,
            beta: [gn.beta[0], gn.beta[1]],
            gbar1_dot: gn.gbar_dot[0],
            valid: ChainTime::t_only_valid(r.yd[3].v(), gn.beta[0].v(), &ka.map(T::v)),
        }
    }
}

impl ChainTime {
    /// model.md 5, the tests of the chain that depend on t only: yd''' finite, beta1 > 0
    /// (gains built by `constraints`), k_ai < inf.
    #[inline(always)]
    pub fn t_only_valid(yd3: f64, beta1: f64, ka: &[f64; 3]) -> bool {
        (yd3 * 0.0 == 0.0)
            & (beta1 > 0.0)
            & (ka[0] < f64::INFINITY)
            & (ka[1] < f64::INFINITY)
            & (ka[2] < f64::INFINITY)
    }
}

/// The time-only inputs of [`Chain::tail`] at one instant: yd'' and yd''' ([M7] or
/// external), k_a1, k_a1', k_a2, k_a2' ([M9]), gbar1', gbar2', gbar1'' (3.1) and beta1,
/// beta2 ((20), 3).
#[derive(Debug, Clone, Copy)]
pub(crate) struct TailTime<T = f64> {
    pub yd2: T,
    pub yd3: T,
    pub ka1: [T; 2],
    pub ka2: [T; 2],
    pub gbar_dot: [T; 2],
    pub gbar1_ddot: T,
    pub beta: [T; 2],
}

impl<T: Real> TailTime<T> {
    /// From a reference and constraints (with their gains).
    #[inline(always)]
    pub fn of(r: &Reference<T>, c: &Constraints<T>) -> TailTime<T> {
        let gn = &c.gains;
        TailTime {
            yd2: r.yd[2],
            yd3: r.yd[3],
            ka1: [c.ka[0][0], c.ka[0][1]],
            ka2: [c.ka[1][0], c.ka[1][1]],
            gbar_dot: gn.gbar_dot,
            gbar1_ddot: gn.gbar1_ddot,
            beta: [gn.beta[0], gn.beta[1]],
        }
    }
}

/// The time-only inputs of one evaluation of the control law [M13] (the closed loop's fused
/// step at t + h, [`super::ControllerParams::law_time_from`]): those of the chain and its
/// tail, k_b1..k_b3 ([M8]) and beta3 ((20), 3) — what [`ChainTime::of`],
/// [`TailTime::of`] and the law read from a full reference and constraints, nothing else.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LawTime {
    pub ct: ChainTime,
    pub tt: TailTime,
    pub kb: [f64; 3],
    pub beta3: f64,
}

/// What the control law [M13] needs beyond [`Chain`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tail<T = f64> {
    /// alpha1'' (3.1), needed by alpha2'.
    pub alpha1dd: T,
    /// alpha2' (3.1).
    pub alpha2d: T,
    /// rho12' (3.1).
    pub rho12d: T,
    /// rho23 = (k_a3^2 - z3^2)/(k_a2^2 - z2^2) ([M13]).
    pub rho23: T,
}

impl Chain {
    /// The chain at one instant, with the barrier check of each z_i as soon as it is known
    /// (a later z_i needs the earlier barriers to be respected: rho12 divides by k_a1^2 - z1^2).
    /// The time-only gains come from `c.gains` (see [`super::TimeGains`]).
    #[inline]
    pub fn new(
        t: f64,
        r: &Reference,
        c: &Constraints,
        m: &Measurement,
    ) -> Result<Chain, ModelError> {
        match Self::unchecked(r, c, m) {
            Some(ch) => Ok(ch),
            None => Self::checked(t, r, c, m),
        }
    }

    /// The chain with all checks of [`Chain::checked`] folded into one test at the end
    /// (the arithmetic has no side effects, so computing past a failed check is harmless):
    /// `Some` exactly when `checked` succeeds, with the same values; `None` sends the caller
    /// to `checked` for the error.
    #[inline(always)]
    pub(crate) fn unchecked(r: &Reference, c: &Constraints, m: &Measurement) -> Option<Chain> {
        let ct = ChainTime::of(r, c);
        let ch = Self::core(&ct, m);
        // model.md 5: inputs finite, the gains valid, |z_i| < k_ai < inf (false for a NaN or
        // infinite z_i or k_ai). A non-finite x1, x2, x3, yd, yd' or yd'' makes z1, z2 or
        // z3 non-finite (each enters one of them additively: x - y is non-finite whenever x
        // or y is), so only PL and yd''' need a test of their own (v 0 is 0 exactly for
        // finite v, NaN otherwise).
        let zero = |v: f64| v * 0.0;
        let [z1, z2, z3] = ch.z;
        let [ka1, ka2, ka3] = ct.ka;
        let ok = (zero(m.pl) + zero(r.yd[3]) == 0.0)
            & (ct.beta[0] > 0.0)
            & (z1.abs() < ka1)
            & (z2.abs() < ka2)
            & (z3.abs() < ka3)
            & (ka1 < f64::INFINITY)
            & (ka2 < f64::INFINITY)
            & (ka3 < f64::INFINITY);
        if !ok {
            return None;
        }
        Some(ch)
    }

    /// s3 = z3/(k_a3^2 - z3^2) (3.3) of the chain at a stage from its time-only inputs and a
    /// measurement whose PL is finite (the fused step's, `PlantCoeffs::rhs_held_measured`),
    /// or `None` exactly where [`Chain::unchecked`] with the same values gives `None` (its
    /// t-only tests are `ct.valid`).
    #[inline(always)]
    pub(crate) fn stage_s3(ct: &ChainTime, m: &Measurement) -> Option<f64> {
        let ch = Self::core(ct, m);
        let [z1, z2, z3] = ch.z;
        let [ka1, ka2, ka3] = ct.ka;
        // model.md 5, as in `unchecked`: |z_i| < k_ai (PL finite: the caller's)
        let ok = ct.valid & (z1.abs() < ka1) & (z2.abs() < ka2) & (z3.abs() < ka3);
        if !ok {
            return None;
        }
        Some(z3 / ch.d3) // 3.3: s3 = z3/(k_a3^2 - z3^2)
    }

    /// The chain with each check where the original order puts it (the first failure is
    /// the one reported).
    #[cold]
    #[inline(never)]
    fn checked(
        t: f64,
        r: &Reference,
        c: &Constraints,
        m: &Measurement,
    ) -> Result<Chain, ModelError> {
        check_inputs(t, r, m)?;
        let gn = &c.gains;
        if gn.beta[0].is_nan() || gn.beta[0] <= 0.0 {
            return Err(ModelError::InvalidParameter {
                name: "constraints.gains",
                value: gn.beta[0],
                requirement: "Constraints built by ControllerParams::constraints (beta1 > 0)",
            });
        }
        let yd = &r.yd;
        let ka1 = c.ka[0][0];
        let ka2 = c.ka[1][0];
        let ka3 = c.ka[2][0];

        let z1 = m.x1 - yd[0]; // [M10] z1 = x1 - yd
        barrier(t, 0, z1, ka1)?;
        let alpha1 = -gn.beta[0] * z1 + yd[1]; // [M10] (18) alpha1 = -beta1 z1 + yd'
        let z1d = m.x2 - yd[1]; // 3.1: z1' = x2 - yd'
                                // 3.1: alpha1' = -gbar1' z1 - beta1 z1' + yd''
        let alpha1d = -gn.gbar_dot[0] * z1 - gn.beta[0] * z1d + yd[2];

        let z2 = m.x2 - alpha1; // [M11] z2 = x2 - alpha1
        barrier(t, 1, z2, ka2)?;
        // 1/(k_a1^2 - z1^2) and k_a2^2 - z2^2, factored: accurate near the barrier.
        let inv_d1 = 1.0 / ((ka1 - z1) * (ka1 + z1));
        let d2 = (ka2 - z2) * (ka2 + z2);
        let rho12 = d2 * inv_d1; // [M11] rho12 = (k_a2^2 - z2^2)/(k_a1^2 - z1^2)
        let alpha2 = -gn.beta[1] * z2 + alpha1d - rho12 * z1; // [M11] (19)

        let z3 = m.x3 - alpha2; // [M12] z3 = x3 - alpha2
        barrier(t, 2, z3, ka3)?;
        let d3 = (ka3 - z3) * (ka3 + z3); // k_a3^2 - z3^2
        Ok(Chain {
            z: [z1, z2, z3],
            z1d,
            alpha1,
            alpha1d,
            alpha2,
            rho12,
            inv_d1,
            d2,
            d3,
        })
    }
}

impl<T: Real> Chain<T> {
    /// The chain's arithmetic, without any test (generic: f64, or dual numbers along
    /// the tangents of the measurement; the time-only inputs `ct` are constants).
    #[inline(always)]
    pub(crate) fn core(ct: &ChainTime<T>, m: &Measurement<T>) -> Chain<T> {
        let c = T::c;
        let yd = &ct.yd;
        let [ka1, ka2, ka3] = ct.ka;
        let [beta1, beta2] = ct.beta;
        let z1 = m.x1 - yd[0]; // [M10] z1 = x1 - yd
        let alpha1 = -beta1 * z1 + yd[1]; // [M10] (18) alpha1 = -beta1 z1 + yd'
        let z1d = m.x2 - yd[1]; // 3.1: z1' = x2 - yd'
                                // 3.1: alpha1' = -gbar1' z1 - beta1 z1' + yd''
        let alpha1d = -ct.gbar1_dot * z1 - beta1 * z1d + yd[2];
        let z2 = m.x2 - alpha1; // [M11] z2 = x2 - alpha1
        let inv_d1 = c(1.0) / ((ka1 - z1) * (ka1 + z1)); // 1/(k_a1^2 - z1^2)
        let d2 = (ka2 - z2) * (ka2 + z2); // k_a2^2 - z2^2
        let rho12 = d2 * inv_d1; // [M11] rho12 = (k_a2^2 - z2^2)/(k_a1^2 - z1^2)
        let alpha2 = -beta2 * z2 + alpha1d - rho12 * z1; // [M11] (19)
        let z3 = m.x3 - alpha2; // [M12] z3 = x3 - alpha2
        let d3 = (ka3 - z3) * (ka3 + z3); // k_a3^2 - z3^2
        Chain {
            z: [z1, z2, z3],
            z1d,
            alpha1,
            alpha1d,
            alpha2,
            rho12,
            inv_d1,
            d2,
            d3,
        }
    }

    /// alpha1'', alpha2', rho12', rho23 (3.1, [M13]); generic as [`Chain::core`].
    #[inline(always)]
    pub fn tail(&self, tt: &TailTime<T>, m: &Measurement<T>) -> Tail<T> {
        let ch = self;
        let k = T::c;
        let ka1 = &tt.ka1;
        let ka2 = &tt.ka2;
        let gn = tt;
        let [z1, z2, _] = ch.z;

        let z1dd = m.x3 - tt.yd2; // 3.1: z1'' = x3 - yd''
                                  // 3.1: alpha1'' = -gbar1'' z1 - 2 gbar1' z1' - beta1 z1'' + yd'''
        let alpha1dd =
            -gn.gbar1_ddot * z1 - k(2.0) * gn.gbar_dot[0] * ch.z1d - gn.beta[0] * z1dd + tt.yd3;

        let z2d = m.x3 - ch.alpha1d; // 3.1: z2' = x3 - alpha1'
        let n12d = k(2.0) * ka2[0] * ka2[1] - k(2.0) * z2 * z2d; // 3.1: N12' = 2 k_a2 k_a2' - 2 z2 z2'
        let d12d = k(2.0) * ka1[0] * ka1[1] - k(2.0) * z1 * ch.z1d; // 3.1: D12' = 2 k_a1 k_a1' - 2 z1 z1'
                                                                    // 3.1: rho12' = (N12' D12 - N12 D12')/D12^2 = (N12' - rho12 D12')/D12 (N12/D12 = rho12)
        let rho12d = (n12d - ch.rho12 * d12d) * ch.inv_d1;
        // 3.1: alpha2' = -gbar2' z2 - beta2 z2' + alpha1'' - rho12' z1 - rho12 z1'
        let alpha2d =
            -gn.gbar_dot[1] * z2 - gn.beta[1] * z2d + alpha1dd - rho12d * z1 - ch.rho12 * ch.z1d;

        let rho23 = self.d3 / self.d2; // [M13] rho23 = (k_a3^2 - z3^2)/(k_a2^2 - z2^2)
        Tail {
            alpha1dd,
            alpha2d,
            rho12d,
            rho23,
        }
    }
}
