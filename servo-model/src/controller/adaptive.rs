//! The adaptive laws [M14] (model.md 3.3): sigma-modification, optional norm projection of
//! W1, W2 and the componentwise floor of W3. Loops touch only the first n nodes.

use super::backstep::{Chain, ChainTime};
use super::{ControllerParams, Measurement, Weights, MAX_NODES};
use crate::dual::Real;
use crate::model::ModelError;

/// The stage quantities the adaptive law [M14] needs.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stage {
    pub t: f64,
    /// Active node count n (1..=MAX_NODES).
    pub n: usize,
    /// s3 = z3/(k_a3^2 - z3^2) (3.3).
    pub s3: f64,
    /// g at the stage with sgn of the held command.
    pub g: f64,
    /// The held command u.
    pub u: f64,
}

const DW_NAMES: [&str; 3] = ["dW1", "dW2", "dW3"];

/// [M14] as tau_ij = a_i phi_j + b_i W_ij (Phi_i = scale_i phi, 3.2), before the W3 floor.
/// (`a` over [`Real`]; the b_i are parameter products.)
#[derive(Debug, Clone, Copy)]
pub(crate) struct TauCoeffs<T = f64> {
    pub a: [T; 3],
    pub b: [f64; 3],
}

/// The parameter products of [`TauCoeffs`] that do not depend on the stage: -Theta1
/// scale1, -Theta2 scale2, Theta3 scale3 and b_i = -Theta_i sigma_i ([M14], 3.2), computed
/// once per step instead of at each stage (the same roundings: the stage factors multiply
/// these products in the order of [`ControllerParams::tau_coeffs`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct TauConsts {
    pub ts: [f64; 3],
    pub b: [f64; 3],
}

/// Which stage of a classical RK4 step a fused weight update serves (see
/// [`ControllerParams::fused_weight_stage`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum RkStage {
    /// k1 at the base point: `acc = base + bk k1`, `tmp = base + ck k1`.
    First,
    /// k2, k3 at `tmp`: `acc += bk k`, `tmp = base + ck k`.
    Mid,
    /// k4 at `tmp`: `acc += bk k4`, then the W3 floor of 3.3 on `acc`.
    Last,
}

/// The fused update gives up (and the caller takes the checked path) when some
/// |tau_ij| exceeds this: with n <= 256 terms below it, the checked path's sums of |tau|
/// cannot overflow, so both paths accept exactly the same stages.
const TAU_LIMIT: f64 = 1e300;
/// ... and when some stage weight |W_ij| exceeds this: below it ||W||^2 cannot overflow, so
/// the checked path's norm projection test (M = +inf) is false as the fused path assumes.
const W_LIMIT: f64 = 1e150;

/// 3.3: W3j' = 0 if W3j <= m_f3 and tau3j < 0 (network index `i` = 2 only).
#[inline(always)]
fn w3_rule(i: usize, tau: f64, w: f64, m_f3: f64) -> f64 {
    if i == 2 && w <= m_f3 && tau < 0.0 {
        0.0
    } else {
        tau
    }
}

/// One node of [`ControllerParams::fused_weight_stage`] for network `i` (the one-node
/// path): tau at the stage weight (`base` at the first stage, `tmp` otherwise), the W3
/// rule, the stage update, with the checks left to the caller: returns (|W| at the stage,
/// the last stage's new weight is finite before the W3 floor). `k` = (m_f3, bk, ck, phi).
///
/// No test of tau itself: the new weight accumulates every stage's tau (after the W3 rule)
/// with the positive weights h/6, h/3, so it is not finite whenever some tau is not (the
/// checked path's error, dW not finite), and it is tested before the W3 floor (which would
/// turn -inf into m_f3); a finite tau gives the checked path's values, bit for bit, however
/// large (with one node the checked path's sum of |tau| is |tau|).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn fused_one(
    stage: RkStage,
    i: usize,
    c: &TauCoeffs,
    k: (f64, f64, f64, f64),
    base: f64,
    tmp: &mut f64,
    acc: &mut f64,
) -> (f64, bool) {
    let (mf3, bk, ck, phi) = k;
    let wj = if stage == RkStage::First { base } else { *tmp };
    let tau = w3_rule(i, c.a[i] * phi + c.b[i] * wj, wj, mf3); // [M14] tau_ij, 3.3
    let mut fin = true;
    match stage {
        RkStage::First => {
            *acc = wj + bk * tau; // RK4: x + h/6 k1
            *tmp = wj + ck * tau; // RK4: x + h/2 k1
        }
        RkStage::Mid => {
            *acc += bk * tau; // RK4: + h/3 k2 (k3)
            *tmp = base + ck * tau; // RK4: x + h/2 k2, x + h k3
        }
        RkStage::Last => {
            let mut v = *acc + bk * tau; // RK4: + h/6 k4
            fin = v.is_finite();
            if i == 2 && v < mf3 {
                v = mf3; // 3.3: W3j <- max(W3j, m_f3) after the step
            }
            *acc = v;
        }
    }
    (wj.abs(), fin)
}

const FIRST: u8 = 0;
const MID: u8 = 1;
const LAST: u8 = 2;

/// One network's pass of [`ControllerParams::fused_weight_stage`] over n nodes (`phi`,
/// `base`, `tmp`, `acc` of equal length), the same operations as [`fused_one`] without
/// branches: `k` = (a_i, b_i, m_f3, bk, ck), `W3` = the network is W3 (3.3 rules).
#[inline(always)]
fn pass<const STAGE: u8, const W3: bool>(
    k: (f64, f64, f64, f64, f64),
    phi: &[f64],
    base: &[f64],
    tmp: &mut [f64],
    acc: &mut [f64],
) -> bool {
    let (a, b, mf3, bk, ck) = k;
    let n = phi.len().min(base.len()).min(tmp.len()).min(acc.len());
    let (phi, base, tmp, acc) = (&phi[..n], &base[..n], &mut tmp[..n], &mut acc[..n]);
    let mut ok = true;
    for j in 0..n {
        let wj = if STAGE == FIRST { base[j] } else { tmp[j] };
        let t = a * phi[j] + b * wj; // [M14] tau_ij
                                     // 3.3: W3j' = 0 if W3j <= m_f3 and tau3j < 0
        let tau = if W3 && (wj <= mf3) & (t < 0.0) {
            0.0
        } else {
            t
        };
        ok &= (tau.abs() <= TAU_LIMIT) & (wj.abs() <= W_LIMIT); // false for NaN too
        if STAGE == FIRST {
            acc[j] = wj + bk * tau; // RK4: x + h/6 k1
            tmp[j] = wj + ck * tau; // RK4: x + h/2 k1
        } else if STAGE == MID {
            acc[j] += bk * tau; // RK4: + h/3 k2 (k3)
            tmp[j] = base[j] + ck * tau; // RK4: x + h/2 k2, x + h k3
        } else {
            let v = acc[j] + bk * tau; // RK4: + h/6 k4
            let v = if W3 && v < mf3 { mf3 } else { v }; // 3.3: W3j <- max(W3j, m_f3)
            ok &= v.is_finite();
            acc[j] = v;
        }
    }
    ok
}

impl ControllerParams {
    /// [M14] with the projections, given the stage quantities (s3, g at the stage and the
    /// held command u). `dw.w[0]` is used as scratch for phi first.
    #[inline]
    pub(crate) fn adaptive_law(
        &self,
        stage: &Stage,
        m: &Measurement,
        w: &Weights,
        dw: &mut Weights,
    ) -> Result<(), ModelError> {
        let Stage { t, n, s3, g, u } = *stage;
        let n = n.min(MAX_NODES);
        dw.n = n;
        let k = self.tau_coeffs(m.x2, s3, g, u);

        // phi(X) once (3.2)
        let mut phi = [0.0_f64; MAX_NODES];
        self.net.for_each_phi(m, |j, v| phi[j] = v);

        let [dw1, dw2, dw3] = &mut dw.w;
        let [w1, w2, w3] = &w.w;
        let abs_sum = self.law_nodes(
            &k,
            &phi[..n],
            [
                &w1.as_slice()[..n],
                &w2.as_slice()[..n],
                &w3.as_slice()[..n],
            ],
            [
                &mut dw1.as_mut_slice()[..n],
                &mut dw2.as_mut_slice()[..n],
                &mut dw3.as_mut_slice()[..n],
            ],
        );
        for (k, s) in abs_sum.iter().enumerate() {
            if !s.is_finite() {
                return Err(ModelError::NonFinite {
                    t,
                    name: DW_NAMES[k],
                    value: *s,
                });
            }
        }
        Ok(())
    }

    /// s3 = z3/(k_a3^2 - z3^2) (3.3) of the chain at a stage from its time-only inputs
    /// (`ChainTime::of` the stage's reference and constraints, or
    /// [`ControllerParams::chain_time_from`] its phases), or `None` where
    /// [`ControllerParams::weight_rhs`] would fail in the chain (the caller then takes the
    /// checked path, which reports the error).
    #[inline(always)]
    pub(crate) fn stage_s3(ct: &ChainTime, m: &Measurement) -> Option<f64> {
        Chain::stage_s3(ct, m)
    }

    /// [M14] for the n nodes: dw_i[j] = tau_ij = a_i phi_j + b_i W_ij with the W3 rule and
    /// the norm projection of 3.3, from `phi` and the weights `w` (all of length n).
    /// Returns sum_j |tau_ij| per network (before the projection), for the finiteness
    /// check. Generic over [`Real`]: the rules branch on values.
    #[inline]
    pub(crate) fn law_nodes<T: Real>(
        &self,
        k: &TauCoeffs<T>,
        phi: &[T],
        w: [&[T]; 3],
        dw: [&mut [T]; 3],
    ) -> [f64; 3] {
        let TauCoeffs { a, b } = *k;
        let b = b.map(T::c);
        let [w1, w2, w3] = w;
        let [dw1, dw2, dw3] = dw;
        let n = phi.len();
        let (w1, w2, w3) = (&w1[..n], &w2[..n], &w3[..n]);
        let (dw1, dw2, dw3) = (&mut dw1[..n], &mut dw2[..n], &mut dw3[..n]);
        let zero = T::c(0.0);
        let mut norm2 = [zero; 2]; // ||W1||^2, ||W2||^2
        let mut wtau = [zero; 2]; // W1^T tau1, W2^T tau2
        let mut abs_sum = [0.0_f64; 3];
        for j in 0..n {
            let phi = phi[j];
            let t1 = a[0] * phi + b[0] * w1[j]; // [M14] tau1_j
            let t2 = a[1] * phi + b[1] * w2[j]; // [M14] tau2_j
            let mut t3 = a[2] * phi + b[2] * w3[j]; // [M14] tau3_j
            if w3[j].v() <= self.m_f3 && t3.v() < 0.0 {
                t3 = zero; // 3.3: W3j' = 0 if W3j <= m_f3 and tau3j < 0
            }
            norm2[0] += w1[j] * w1[j];
            norm2[1] += w2[j] * w2[j];
            wtau[0] += w1[j] * t1;
            wtau[1] += w2[j] * t2;
            abs_sum[0] += t1.v().abs();
            abs_sum[1] += t2.v().abs();
            abs_sum[2] += t3.v().abs();
            dw1[j] = t1;
            dw2[j] = t2;
            dw3[j] = t3;
        }
        // 3.3 norm projection: if ||W|| >= M and W^T tau > 0, W' = tau - W W^T tau/||W||^2.
        let mm = &self.w_norm_max;
        for (k, (dwk, wk)) in [(dw1, w1), (dw2, w2)].into_iter().enumerate() {
            let (nk, wt) = (norm2[k].v(), wtau[k].v());
            if nk >= mm[k] * mm[k] && wt > 0.0 && nk > 0.0 {
                let f = wtau[k] / norm2[k];
                for j in 0..n {
                    dwk[j] -= f * wk[j]; // 3.3: tau - W (W^T tau)/||W||^2
                }
            }
        }
        abs_sum
    }

    /// The coefficients a_i, b_i of tau_ij = a_i phi_j + b_i W_ij ([M14]) at a stage
    /// (generic over [`Real`]).
    #[inline]
    pub(crate) fn tau_coeffs<T: Real>(&self, x2: T, s3: T, g: T, u: T) -> TauCoeffs<T> {
        let sc = &self.net.scale;
        let th = &self.theta;
        let sg = &self.sigma;
        let c = T::c;
        TauCoeffs {
            a: [
                c(-th[0] * sc[0]) * x2 * s3, // [M14] tau1 = -Theta1 (Phi1 x2 s3 + sigma1 W1)
                c(-th[1] * sc[1]) * s3,      // [M14] tau2 = -Theta2 (Phi2 s3 + sigma2 W2)
                c(th[2] * sc[2]) * s3 * g * u, // [M14] tau3 = Theta3 (Phi3 s3 g u - sigma3 W3)
            ],
            b: [-th[0] * sg[0], -th[1] * sg[1], -th[2] * sg[2]],
        }
    }

    /// The stage-independent products of [`ControllerParams::tau_coeffs`].
    #[inline]
    pub(crate) fn tau_consts(&self) -> TauConsts {
        let sc = &self.net.scale;
        let th = &self.theta;
        let sg = &self.sigma;
        TauConsts {
            ts: [-th[0] * sc[0], -th[1] * sc[1], th[2] * sc[2]],
            b: [-th[0] * sg[0], -th[1] * sg[1], -th[2] * sg[2]],
        }
    }

    /// [`ControllerParams::tau_coeffs`] from [`ControllerParams::tau_consts`] (the same
    /// values: the products are formed left to right in both).
    #[inline(always)]
    pub(crate) fn tau_coeffs_with(k: &TauConsts, x2: f64, s3: f64, g: f64, u: f64) -> TauCoeffs {
        TauCoeffs {
            a: [
                k.ts[0] * x2 * s3,    // [M14] tau1 = -Theta1 (Phi1 x2 s3 + sigma1 W1)
                k.ts[1] * s3,         // [M14] tau2 = -Theta2 (Phi2 s3 + sigma2 W2)
                k.ts[2] * s3 * g * u, // [M14] tau3 = Theta3 (Phi3 s3 g u - sigma3 W3)
            ],
            b: k.b,
        }
    }

    /// The network estimates W_i^T Phi_i from basis values `phi` (the first n entries, in
    /// the order and with the arithmetic of [`ControllerParams::f_hat`], so the result is the
    /// same).
    #[inline(always)]
    pub(crate) fn f_hat_from_phi(&self, phi: &[f64], w: &Weights) -> [f64; 3] {
        let n = w.active().min(phi.len());
        let [w1, w2, w3] = &w.w;
        self.f_hat_of(
            &phi[..n],
            [
                &w1.as_slice()[..n],
                &w2.as_slice()[..n],
                &w3.as_slice()[..n],
            ],
        )
    }

    /// W_i^T Phi_i from n basis values and the n weights of each network ((12), 3.2),
    /// generic over [`Real`].
    #[inline(always)]
    pub(crate) fn f_hat_of<T: Real>(&self, phi: &[T], w: [&[T]; 3]) -> [T; 3] {
        let n = phi.len();
        let [w1, w2, w3] = w;
        let (w1, w2, w3) = (&w1[..n], &w2[..n], &w3[..n]);
        let mut acc = [T::c(0.0); 3];
        for (j, &p) in phi.iter().enumerate() {
            acc[0] += w1[j] * p; // (12) W_i^T phi
            acc[1] += w2[j] * p;
            acc[2] += w3[j] * p;
        }
        let sc = self.net.scale.map(T::c);
        [acc[0] * sc[0], acc[1] * sc[1], acc[2] * sc[2]] // 3.2: Phi_i = scale_i phi
    }

    /// One RK4 stage of the weights with the adaptive law [M14] fused into the stage update
    /// (no stored k_i): tau at the stage point (`base` for [`RkStage::First`], `tmp`
    /// otherwise) from `phi` and `c`, the W3 rule of 3.3, then the [`RkStage`] update with
    /// the RK4 weights `bk` (into `acc`) and `ck` (the next stage point, into `tmp`). The
    /// operations and their order are those of `Rk4::step` over `weight_rhs` followed by
    /// `apply_w3_floor`, so the result is the same. Valid only without norm projection
    /// (w_norm_max = +inf). Returns false if some |tau_ij| > 1e300 or |W_ij| > 1e150 (or one
    /// is not finite), or
    /// (last stage) a weight is not finite: the caller then redoes the step on the checked
    /// path, which reports the error. `unit_phi`: the basis is the constant phi = 1 (3.2),
    /// so that a_i phi is a_i exactly and the product is left out.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(crate) fn fused_weight_stage(
        &self,
        stage: RkStage,
        c: &TauCoeffs,
        unit_phi: bool,
        phi: &[f64],
        base: &Weights,
        tmp: &mut Weights,
        acc: &mut Weights,
        bk: f64,
        ck: f64,
    ) -> bool {
        let n = base.active().min(phi.len());
        tmp.n = n;
        acc.n = n;
        let mf3 = self.m_f3;
        let mut ok = true;
        if n == 1 {
            // one node: no loops; the constant basis with phi = 1 (a 1.0 = a exactly)
            let p = if unit_phi { 1.0 } else { phi[0] };
            let b = [base.w[0][0], base.w[1][0], base.w[2][0]];
            let mut t = [tmp.w[0][0], tmp.w[1][0], tmp.w[2][0]];
            let mut a = [acc.w[0][0], acc.w[1][0], acc.w[2][0]];
            let ok = self.fused_weight_stage_one(stage, c, p, &b, &mut t, &mut a, bk, ck);
            for i in 0..3 {
                tmp.w[i][0] = t[i];
                acc.w[i][0] = a[i];
            }
            return ok;
        }
        let phi = &phi[..n];
        for i in 0..3 {
            let base = &base.w[i].as_slice()[..n];
            let tmp = &mut tmp.w[i].as_mut_slice()[..n];
            let acc = &mut acc.w[i].as_mut_slice()[..n];
            let (a, b) = (c.a[i], c.b[i]);
            let k = (a, b, mf3, bk, ck);
            // One branch-free pass per network, with the stage and the W3 rule constant in
            // each loop (so that it vectorises).
            ok &= match (stage, i == 2) {
                (RkStage::First, false) => pass::<FIRST, false>(k, phi, base, tmp, acc),
                (RkStage::First, true) => pass::<FIRST, true>(k, phi, base, tmp, acc),
                (RkStage::Mid, false) => pass::<MID, false>(k, phi, base, tmp, acc),
                (RkStage::Mid, true) => pass::<MID, true>(k, phi, base, tmp, acc),
                (RkStage::Last, false) => pass::<LAST, false>(k, phi, base, tmp, acc),
                (RkStage::Last, true) => pass::<LAST, true>(k, phi, base, tmp, acc),
            };
        }
        ok
    }

    /// [`ControllerParams::fused_weight_stage`] for one node with the weights of the three
    /// networks in arrays (so that a caller can keep them in registers): `p` = phi_1 (1 for
    /// the constant basis), `base`, `tmp`, `acc` the networks' single weights. The same
    /// operations in the same order. Returns false if some stage weight |W_1|, |W_2| exceeds
    /// 1e150 (or is NaN) or (last stage) a new weight is not finite before the W3 floor,
    /// which covers every non-finite tau and stage weight ([`fused_one`]).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(crate) fn fused_weight_stage_one(
        &self,
        stage: RkStage,
        c: &TauCoeffs,
        p: f64,
        base: &[f64; 3],
        tmp: &mut [f64; 3],
        acc: &mut [f64; 3],
        bk: f64,
        ck: f64,
    ) -> bool {
        let k = (self.m_f3, bk, ck, p);
        let [t1, t2, t3] = tmp;
        let [a1, a2, a3] = acc;
        let (w1, v1) = fused_one(stage, 0, c, k, base[0], t1, a1);
        let (w2, v2) = fused_one(stage, 1, c, k, base[1], t2, a2);
        let (_, v3) = fused_one(stage, 2, c, k, base[2], t3, a3);
        // one test for W1 and W2, whose squares the checked path's norm projection test
        // forms (the sum bounds both terms); W3 has no projection, and a non-finite stage
        // weight, like tau, makes the new weight non-finite (see fused_one)
        (w1 + w2 <= W_LIMIT) & v1 & v2 & v3
    }

    /// The network estimates of one node with weights `w` (phi_1 = `p`): the values of
    /// [`ControllerParams::f_hat_from_phi`] (the same sums from 0).
    #[inline(always)]
    pub(crate) fn f_hat_one(&self, p: f64, w: &[f64; 3]) -> [f64; 3] {
        let sc = &self.net.scale;
        [
            (0.0 + w[0] * p) * sc[0], // (12) W_i^T phi, 3.2: Phi_i = scale_i phi
            (0.0 + w[1] * p) * sc[1],
            (0.0 + w[2] * p) * sc[2],
        ]
    }

    /// [`ControllerParams::weight_rhs`] at a point where [`ControllerParams::evaluate`] has
    /// just succeeded with the same (t, r, c, m, w) and returned `u_held` (the closed loop's
    /// first RK4 stage): the chain, the barrier checks and the node count are the
    /// evaluation's, so only s3 = z3/(k_a3^2 - z3^2) is passed in. Same result as
    /// `weight_rhs`.
    #[inline]
    pub(crate) fn weight_rhs_evaluated(
        &self,
        t: f64,
        s3: f64,
        m: &Measurement,
        u_held: f64,
        w: &Weights,
        dw: &mut Weights,
    ) -> Result<(), ModelError> {
        let n = w.active();
        let u = u_held;
        let g = self.g_value(u >= 0.0, m.pl); // [M6] g with sgn(u) of the held command
        self.adaptive_law(&Stage { t, n, s3, g, u }, m, w, dw)
    }

    /// After each integration step (3.3): W3j <- max(W3j, m_f3); and, where a norm bound
    /// M = w_norm_max is finite, W1, W2 are scaled back radially onto ||W|| <= M (the
    /// continuous projection keeps the ball invariant; this removes the O(h^2) drift of a
    /// fixed-step integrator along the sphere). NaN weights are left as they are so that the
    /// next evaluation reports them.
    pub fn apply_w3_floor(&self, w: &mut Weights) {
        let n = w.n.min(MAX_NODES);
        for v in w.w[2].iter_mut().take(n) {
            if *v < self.m_f3 {
                *v = self.m_f3; // 3.3: W3j <- max(W3j, m_f3)
            }
        }
        for k in 0..2 {
            let mk = self.w_norm_max[k];
            if !mk.is_finite() {
                continue;
            }
            let norm = w.w[k].iter().take(n).map(|v| v * v).sum::<f64>().sqrt();
            if norm > mk {
                let f = mk / norm;
                for v in w.w[k].iter_mut().take(n) {
                    *v *= f; // 3.3: projection onto ||W|| <= M
                }
            }
        }
    }
}
