//! The adaptive RBF-NN backstepping controller with time-varying barrier Lyapunov functions
//! (model.md sections 2-3): reference [M7], constraints [M8]-[M9], virtual controls
//! [M10]-[M12] with their exact derivatives (3.1), control law [M13], networks (3.2) and
//! adaptive laws [M14] (3.3).
//!
//! The controller is a set of pure functions of (t, measurement, reference, weights): the
//! caller owns the weights and integrates them (with [`crate::ode::Rk4`]) while the command
//! u is held over a step (zero-order hold, model.md 3.3). One step from t to t + h:
//!
//! 1. `r = p.reference(t)` (or the external reference), `c = p.constraints(t)`; also at
//!    t + h/2 and t + h (cache them: the four RK4 stages need only these three times);
//! 2. at the start `p.check_feasible(t0, ..)` once (model.md 2);
//! 3. `out = p.evaluate(t, &r, &c, &m, &w)?`, hold `u = out.u` over the step;
//! 4. integrate W' = `p.weight_rhs(stage_t, stage_r, stage_c, stage_m, u, w, dw)` with RK4
//!    (with the plant, the stage measurement comes from the stage plant state);
//! 5. `p.apply_w3_floor(&mut w)` after the step (3.3).
//!
//! Every evaluation checks |z_i| < k_ai and finiteness and returns a typed [`ModelError`]
//! (model.md 5). Nothing allocates; network loops touch only the first n nodes. Modules:
//! `reference` ([M7]-[M9]), `backstep` (the z1 -> alpha2 chain and its derivatives, 3.1),
//! `rbf` (3.2), `adaptive` ([M14]).

mod adaptive;
mod backstep;
mod rbf;
mod reference;
mod validate;

pub use reference::{PhaseStep, Phases};

use crate::dual::{saturate, Real};
use crate::model::{finite, ModelError};
use adaptive::Stage;
pub(crate) use adaptive::{RkStage, TauCoeffs, TauConsts};
use backstep::{Chain, Tail, TailTime};
pub(crate) use backstep::{ChainTime, LawTime};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Largest number of nodes per network.
pub const MAX_NODES: usize = 256;
/// Storage for one network's weights or basis values (only the first `n` entries are used).
pub type NodeVec = SVector<f64, MAX_NODES>;

/// What the controller measures (defined in the neutral [`crate::signals`]).
pub use crate::signals::Measurement;

/// The reference and its first three derivatives: yd[k] = yd^(k) ([M7], or external).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
/// (`T`: [`Real`]; dual numbers carry the tangents of an external reference input.)
pub struct Reference<T = f64> {
    pub yd: [T; 4],
}

/// The time-varying constraints at one instant: kb[i][k] = k_b(i+1)^(k) ([M8]) and
/// ka[i][k] = k_a(i+1)^(k) ([M9]), k = 0..3, with the time-only gains derived from them.
///
/// Build it with [`ControllerParams::constraints`] (or, for hand-made `ka`, set `gains` with
/// [`ControllerParams::time_gains`]): `gains` must belong to these `ka` and to the same
/// `gamma`, `delta`. A `Default` value (zero gains) is refused by the control law.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Constraints<T = f64> {
    pub kb: [[T; 4]; 3],
    pub ka: [[T; 4]; 3],
    pub gains: TimeGains<T>,
}

/// The quantities of (20) and 3.1 that depend on t only (through k_ai), computed once per
/// distinct time instead of at each of the five evaluations of an RK4 step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TimeGains<T = f64> {
    /// r_i = k_ai'/k_ai (3).
    pub r: [T; 3],
    /// r_1', r_2' (3.1).
    pub r_dot: [T; 2],
    /// r_1'' (3.1).
    pub r1_ddot: T,
    /// gbar_i = sqrt(r_i^2 + delta_i) (20).
    pub gbar: [T; 3],
    /// gbar_1', gbar_2' (3.1).
    pub gbar_dot: [T; 2],
    /// gbar_1'' (3.1).
    pub gbar1_ddot: T,
    /// beta_i = gamma_i + gbar_i (3); > 0 when valid.
    pub beta: [T; 3],
}

/// Basis function family (model.md 3.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BasisKind {
    /// One node with a constant basis value (the paper's networks).
    Constant,
    /// Gaussian nodes on a grid over the (normalised) network input.
    Gaussian,
}

/// Shape of the three networks. All three share one basis phi(X); network i uses
/// Phi_i = scale[i] * phi(X).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NetworkConfig {
    pub kind: BasisKind,
    /// Gaussian: centres per input dimension (X1, X2, X3); the product is the node count n
    /// (1..=256). A dimension with 1 centre contributes a single centre at 0.
    pub grid: [usize; 3],
    /// X_j = x_j / input_scale[j] (normalised network input). +inf removes x_j from X.
    pub input_scale: [f64; 3],
    /// Centres spread uniformly over [-span, span] in each normalised dimension.
    pub span: f64,
    /// Gaussian width eta (normalised units), the same for all nodes.
    pub width: f64,
    /// Normalise the Gaussians to a partition of unity (sum_j phi_j = 1).
    pub normalized: bool,
    /// Basis amplitude per network: Phi_i = scale[i] * phi (paper: 0.2, 0.4, 0.06).
    pub scale: [f64; 3],
}

/// The adaptive weights of the three networks (only `w[i][0..n]` is used).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Weights {
    pub n: usize,
    pub w: [NodeVec; 3],
}

/// Where yd..yd''' come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ReferenceMode {
    /// [M7] with the parameters `ad`, `wd`.
    Builtin,
    /// Supplied by the caller at every evaluation: yd..yd''' are passed in a [`Reference`]
    /// to `check_feasible`, `evaluate` and `weight_rhs`; [`ControllerParams::reference`] is
    /// then not used by callers (`ad`, `wd` are ignored by the control law).
    External,
}

/// How g of [M13] is computed by the controller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum GMode {
    /// g constant (paper preset: sqrt(Ps/2)).
    Constant(f64),
    /// g = sqrt(max(Ps - sgn(u) PL, floor * Ps)/2) from the measured PL (physical preset).
    Pressure { ps: f64, floor: f64 },
}

/// All controller parameters (model.md 2-4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ControllerParams {
    pub reference: ReferenceMode,
    /// [M7] amplitude Ad and frequency wd [rad/s].
    pub ad: f64,
    pub wd: f64,
    /// [M8] k_bi = c_i + a_i sin(w_k t).
    pub kb_c: [f64; 3],
    pub kb_a: [f64; 3],
    pub kb_w: f64,
    /// [M9] k_ai = k_bi - D_i.
    pub d: [f64; 3],
    /// (20) gains gamma_i, delta_i.
    pub gamma: [f64; 3],
    pub delta: [f64; 3],
    /// [M14] adaptation gains Theta_i and sigma-modification sigma_i.
    pub theta: [f64; 3],
    pub sigma: [f64; 3],
    /// [M14] norm projection bounds M for W1, W2 (+inf = off).
    pub w_norm_max: [f64; 2],
    /// [M14] floor m_f3 for each W3 component.
    pub m_f3: f64,
    /// Initial weights W_i(0) (every node of network i starts at w0[i]).
    pub w0: [f64; 3],
    /// Networks (3.2).
    pub net: NetworkConfig,
    /// Command saturation |u| <= u_max (+inf = none).
    pub u_max: f64,
    pub g: GMode,
}

/// Everything one evaluation of the control law produces (for outputs and monitors;
/// `T`: [`Real`], f64 or dual numbers for the Jacobians).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ControlOutput<T = f64> {
    /// Command after saturation [V].
    pub u: T,
    /// Errors z1..z3 ([M10]-[M12]).
    pub z: [T; 3],
    /// Virtual controls alpha1, alpha2.
    pub alpha: [T; 2],
    /// k_ai and k_bi at t.
    pub ka: [T; 3],
    pub kb: [T; 3],
    /// g used in [M13].
    pub g: T,
    /// Network estimates W_i^T Phi_i (f1_hat, f2_hat, f3_hat).
    pub f_hat: [T; 3],
    /// max_i |z_i|/k_ai.
    pub barrier_usage: T,
    /// Numerator N of [M13].
    pub numerator: T,
    /// N/(W3^T Phi3 g) before saturation.
    pub u_unsat: T,
    /// alpha1', alpha2' (3.1).
    pub alpha_dot: [T; 2],
}

/// The virtual controls of model.md 3 and their exact derivatives (3.1) at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct VirtualControls {
    /// z1, z2, z3 ([M10]-[M12]).
    pub z: [f64; 3],
    /// alpha1 (18), alpha2 (19).
    pub alpha: [f64; 2],
    /// alpha1', alpha2' (3.1).
    pub alpha_dot: [f64; 2],
    /// alpha1'' (3.1).
    pub alpha1_ddot: f64,
    /// beta_i = gamma_i + gbar_i ((20), 3).
    pub beta: [f64; 3],
    /// rho12 ([M11]), its derivative (3.1), rho23 ([M13]).
    pub rho12: f64,
    pub rho12_dot: f64,
    pub rho23: f64,
}

/// g of [M13] for a held command ([`ControllerParams::held_g`]).
#[derive(Debug, Clone, Copy)]
pub(crate) enum HeldG {
    Constant(f64),
    Pressure { ps: f64, sgn: f64, floor_ps: f64 },
}

impl HeldG {
    /// g at the load pressure `pl`: the value of [`ControllerParams::g_value`].
    #[inline(always)]
    pub(crate) fn at(&self, pl: f64) -> f64 {
        match *self {
            HeldG::Constant(g) => g,
            HeldG::Pressure { ps, sgn, floor_ps } => {
                let dp = ps + sgn * pl; // [M6] Ps - sgn(u) PL
                                        // max(dp, floor Ps) as f64::max forms it (the floor for a NaN dp; floor Ps
                                        // > 0 is never NaN for valid parameters), in one comparison
                let floored = if dp > floor_ps { dp } else { floor_ps };
                (floored * 0.5).sqrt() // [M6] g, floored (model.md 4.2)
            }
        }
    }
}

impl Weights {
    /// n active nodes, all weights 0 (e.g. a derivative buffer for [`ControllerParams::weight_rhs`]).
    pub fn zeros(n: usize) -> Weights {
        Weights {
            n: n.min(MAX_NODES),
            w: [NodeVec::zeros(); 3],
        }
    }
}

/// The node count is the product of the grid counts: the error names all three.
pub const NODES: &str = "net.grid1*net.grid2*net.grid3";
const F_HAT: [&str; 3] = ["f1_hat", "f2_hat", "f3_hat"];

impl ControllerParams {
    /// Initial weights (w0 on every node of each network; nodes beyond n are 0).
    pub fn initial_weights(&self) -> Weights {
        let mut w = Weights::zeros(self.net.nodes());
        for i in 0..3 {
            for v in w.w[i].iter_mut().take(w.n) {
                *v = self.w0[i];
            }
        }
        w
    }

    /// The built-in reference [M7] and its exact derivatives at t.
    ///
    /// In [`ReferenceMode::External`] callers do not use this: they pass the externally
    /// supplied yd..yd''' as a [`Reference`] to `evaluate`/`weight_rhs`/`check_feasible`
    /// (this function still returns [M7] with `ad`, `wd`).
    #[inline]
    pub fn reference<T: Real>(&self, t: T) -> Reference<T> {
        reference::builtin_reference(self.ad, self.wd, t)
    }

    /// The constraints [M8]-[M9] and their exact derivatives at t, with their time-only
    /// gains ([`TimeGains`]).
    /// (Generic over [`Real`]: with a dual t, their time derivatives.)
    #[inline]
    pub fn constraints<T: Real>(&self, t: T) -> Constraints<T> {
        let mut c =
            reference::sinusoidal_constraints(&self.kb_c, &self.kb_a, self.kb_w, &self.d, t);
        c.gains = self.time_gains(&c.ka);
        c
    }

    /// The time-only quantities of (20) and 3.1 for given k_ai..k_ai''' (generic over
    /// [`Real`]: with a dual time, their time derivatives).
    #[inline(always)]
    pub fn time_gains<T: Real>(&self, ka: &[[T; 4]; 3]) -> TimeGains<T> {
        let k = T::c;
        let ik = [k(1.0) / ka[0][0], k(1.0) / ka[1][0], k(1.0) / ka[2][0]];
        let r = [ka[0][1] * ik[0], ka[1][1] * ik[1], ka[2][1] * ik[2]]; // 3: r_i = k_ai'/k_ai
        let r_dot = [
            ka[0][2] * ik[0] - r[0] * r[0], // 3.1: r_i' = k_ai''/k_ai - r_i^2
            ka[1][2] * ik[1] - r[1] * r[1], // 3.1: r_i'
        ];
        // 3.1: r_1'' = k_a1'''/k_a1 - k_a1'' k_a1'/k_a1^2 - 2 r_1 r_1'
        //      (k_a1'' k_a1'/k_a1^2 written as (k_a1''/k_a1) r_1)
        let r1_ddot = ka[0][3] * ik[0] - ka[0][2] * ik[0] * r[0] - k(2.0) * r[0] * r_dot[0];
        let gbar = [
            (r[0] * r[0] + k(self.delta[0])).sqrt(), // (20) gbar_i = sqrt(r_i^2 + delta_i)
            (r[1] * r[1] + k(self.delta[1])).sqrt(), // (20)
            (r[2] * r[2] + k(self.delta[2])).sqrt(), // (20)
        ];
        let ig1 = k(1.0) / gbar[0];
        let rr1 = r[0] * r_dot[0];
        let gbar_dot = [
            rr1 * ig1,                 // 3.1: gbar_i' = r_i r_i'/gbar_i
            r[1] * r_dot[1] / gbar[1], // 3.1: gbar_i'
        ];
        // 3.1: gbar_1'' = (r_1'^2 + r_1 r_1'')/gbar_1 - (r_1 r_1')^2/gbar_1^3
        let gbar1_ddot = (r_dot[0] * r_dot[0] + r[0] * r1_ddot) * ig1 - rr1 * rr1 * ig1 * ig1 * ig1;
        let beta = [
            k(self.gamma[0]) + gbar[0], // 3: beta_i = gamma_i + gbar_i
            k(self.gamma[1]) + gbar[1], // 3: beta_i
            k(self.gamma[2]) + gbar[2], // 3: beta_i
        ];
        TimeGains {
            r,
            r_dot,
            r1_ddot,
            gbar,
            gbar_dot,
            gbar1_ddot,
            beta,
        }
    }

    /// Feasibility at start (model.md 2): k_ai(t0) > 0 and |z_i(0)| < k_ai(t0), i = 1..3,
    /// checked in the order of the chain; the first failing i (1-based) is reported as
    /// [`ModelError::InfeasibleStart`] with z_i and k_ai.
    pub fn check_feasible(
        &self,
        t: f64,
        r: &Reference,
        c: &Constraints,
        m: &Measurement,
    ) -> Result<(), ModelError> {
        match Chain::new(t, r, c, m) {
            Ok(_) => Ok(()),
            Err(ModelError::BarrierViolated { t, i, z, ka }) => {
                Err(ModelError::InfeasibleStart { t, i, z, ka })
            }
            Err(e) => Err(e),
        }
    }

    /// The virtual controls and their exact derivatives (3.1), barrier-checked.
    pub fn virtual_controls(
        &self,
        t: f64,
        r: &Reference,
        c: &Constraints,
        m: &Measurement,
    ) -> Result<VirtualControls, ModelError> {
        let ch = Chain::new(t, r, c, m)?;
        let tl = ch.tail(&TailTime::of(r, c), m);
        Ok(VirtualControls {
            z: ch.z,
            alpha: [ch.alpha1, ch.alpha2],
            alpha_dot: [ch.alpha1d, tl.alpha2d],
            alpha1_ddot: tl.alpha1dd,
            beta: c.gains.beta,
            rho12: ch.rho12,
            rho12_dot: tl.rho12d,
            rho23: tl.rho23,
        })
    }

    /// g of [M13] for a command of sign `positive` (sgn(0) = +1): constant, or
    /// sqrt(max(Ps - sgn(u) PL, floor Ps)/2) from the measured PL.
    /// Generic over [`Real`].
    #[inline(always)]
    pub fn g_value<T: Real>(&self, positive: bool, pl: T) -> T {
        let c = T::c;
        match self.g {
            GMode::Constant(g) => c(g),
            GMode::Pressure { ps, floor } => {
                let dp = if positive { c(ps) - pl } else { c(ps) + pl }; // [M6] Ps - sgn(u) PL
                (dp.max_c(floor * ps) * c(0.5)).sqrt() // [M6] g, floored (model.md 4.2)
            }
        }
    }

    /// The constants of [`ControllerParams::g_value`] for a command of sign `positive` held
    /// over a step, formed once ([`HeldG::at`] gives the same values).
    #[inline(always)]
    pub(crate) fn held_g(&self, positive: bool) -> HeldG {
        match self.g {
            GMode::Constant(g) => HeldG::Constant(g),
            GMode::Pressure { ps, floor } => HeldG::Pressure {
                ps,
                // -PL = -1 PL and Ps + (-PL) = Ps - PL exactly: the same dp as g_value
                sgn: if positive { -1.0 } else { 1.0 },
                floor_ps: floor * ps,
            },
        }
    }

    /// n of the networks, checked against the weights (never indexes beyond MAX_NODES).
    #[inline]
    fn node_count(&self, w: &Weights) -> Result<usize, ModelError> {
        let n = self.net.nodes();
        if n == 0 || n > MAX_NODES {
            return Err(ModelError::InvalidParameter {
                name: NODES,
                value: n as f64,
                requirement: "1 <= net.grid1 net.grid2 net.grid3 <= 256 nodes",
            });
        }
        if w.n != n {
            return Err(ModelError::InvalidParameter {
                name: "weights.n",
                value: w.n as f64,
                requirement: "equal to the node count of the network configuration",
            });
        }
        Ok(n)
    }

    /// The network estimates W_i^T Phi_i(X), i = 1..3 ((12), 3.2: Phi_i = scale_i phi).
    #[inline]
    pub fn f_hat(&self, m: &Measurement, w: &Weights) -> [f64; 3] {
        let mut acc = [0.0_f64; 3];
        let [w1, w2, w3] = &w.w;
        self.net.for_each_phi(m, |j, phi| {
            acc[0] += w1[j] * phi;
            acc[1] += w2[j] * phi;
            acc[2] += w3[j] * phi;
        });
        let sc = &self.net.scale;
        [acc[0] * sc[0], acc[1] * sc[1], acc[2] * sc[2]]
    }

    /// The control law [M13] (N -> g -> u), with the barrier check of model.md 5.
    pub fn evaluate(
        &self,
        t: f64,
        r: &Reference,
        c: &Constraints,
        m: &Measurement,
        w: &Weights,
    ) -> Result<ControlOutput, ModelError> {
        self.evaluate_with_f_hat(t, r, c, m, w, self.f_hat(m, w))
    }

    /// [`ControllerParams::evaluate`] with the network estimates `f = self.f_hat(m, w)`
    /// already computed (the closed loop computes them from basis values it keeps).
    #[inline]
    pub(crate) fn evaluate_with_f_hat(
        &self,
        t: f64,
        r: &Reference,
        c: &Constraints,
        m: &Measurement,
        w: &Weights,
        f: [f64; 3],
    ) -> Result<ControlOutput, ModelError> {
        let ch = Chain::new(t, r, c, m)?;
        let tl = ch.tail(&TailTime::of(r, c), m);
        self.node_count(w)?;
        for (k, v) in f.iter().enumerate() {
            finite(t, F_HAT[k], *v)?;
        }
        // the law's arithmetic has no side effects: its checks follow in the law's order
        let out = self.law(c, m, &ch, &tl, f);
        finite(t, "N", out.numerator)?;
        let den = f[2] * out.g; // [M13] W3^T Phi3 g
        if den.is_nan() || den <= 0.0 {
            return Err(ModelError::SingularControl {
                t,
                denominator: den,
            });
        }
        finite(t, "u", out.u_unsat)?;
        Ok(out)
    }

    /// N of [M13] from the chain, its tail and the network estimates (generic over
    /// [`Real`]; every evaluation of the law forms N here).
    #[inline(always)]
    pub(crate) fn numerator<T: Real>(
        beta3: T,
        ch: &Chain<T>,
        tl: &Tail<T>,
        f: &[T; 3],
        x2: T,
    ) -> T {
        let [_, z2, z3] = ch.z;
        // [M13] N = -beta3 z3 + W1^T Phi1 x2 + W2^T Phi2 + alpha2' - rho23 z2 - z3/(2 (k_a3^2 - z3^2))
        -beta3 * z3 + f[0] * x2 + f[1] + tl.alpha2d - tl.rho23 * z2 - z3 / (T::c(2.0) * ch.d3)
    }

    /// The control law [M13] (N -> g -> u) and its monitors at a chain (no checks; generic
    /// over [`Real`]: with dual numbers, the exact tangents of every output).
    #[inline(always)]
    pub(crate) fn law<T: Real>(
        &self,
        c: &Constraints<T>,
        m: &Measurement<T>,
        ch: &Chain<T>,
        tl: &Tail<T>,
        f: [T; 3],
    ) -> ControlOutput<T> {
        let [z1, z2, z3] = ch.z;
        let numerator = Self::numerator(c.gains.beta[2], ch, tl, &f, m.x2);
        // [M13] evaluation order: sgn(u) = sgn(N) (denominator > 0), sgn(0) = +1.
        let g = self.g_value(numerator.v() >= 0.0, m.pl);
        let den = f[2] * g; // [M13] W3^T Phi3 g
        let u_unsat = numerator / den; // [M13] u = N/(W3^T Phi3 g)
        let u = saturate(u_unsat, self.u_max); // 1.2 command saturation |u| <= u_max
        let ka = [c.ka[0][0], c.ka[1][0], c.ka[2][0]];
        let usage = (z1.abs() / ka[0])
            .max(z2.abs() / ka[1])
            .max(z3.abs() / ka[2]);
        ControlOutput {
            u,
            z: ch.z,
            alpha: [ch.alpha1, ch.alpha2],
            ka,
            kb: [c.kb[0][0], c.kb[1][0], c.kb[2][0]],
            g,
            f_hat: f,
            barrier_usage: usage,
            numerator,
            u_unsat,
            alpha_dot: [ch.alpha1d, tl.alpha2d],
        }
    }

    /// The controller's continuous-time right-hand side over [`Real`] (Model Exchange,
    /// model.md 3.3): the law [M13] at (t, m, W) (`r`, `c` at t) and the weight rates [M14]
    /// with that u, for the n weights `w` of each network into `dw`. No checks: the caller
    /// has evaluated the same point with f64 ([`ControllerParams::evaluate`],
    /// [`ControllerParams::weight_rhs`]) and it succeeded, so with f64 this gives those
    /// values bit for bit, and with dual numbers their exact directional derivatives.
    pub fn law_and_rates<T: Real>(
        &self,
        r: &Reference<T>,
        c: &Constraints<T>,
        m: &Measurement<T>,
        w: [&[T]; 3],
        dw: [&mut [T]; 3],
    ) -> ControlOutput<T> {
        let n = w[0].len().min(MAX_NODES);
        let ch = Chain::core(&ChainTime::of(r, c), m);
        let tl = ch.tail(&TailTime::of(r, c), m);
        let mut phi = [T::c(0.0); MAX_NODES];
        self.net.for_each_phi(m, |j, v| phi[j] = v);
        let phi = &phi[..n];
        let out = self.law(c, m, &ch, &tl, self.f_hat_of(phi, w));
        // [M14] with u of [M13] (3.3: u follows the states), g with its sign
        let g = self.g_value(out.u.v() >= 0.0, m.pl);
        let s3 = ch.z[2] / ch.d3; // 3.3: s3 = z3/(k_a3^2 - z3^2)
        let k = self.tau_coeffs(m.x2, s3, g, out.u);
        self.law_nodes(&k, phi, w, dw);
        out
    }

    /// [`ControllerParams::evaluate_with_f_hat`] for the closed loop's fused step, from the
    /// law's time-only inputs `lt` ([`ControllerParams::law_time_from`] the phases at t:
    /// the values `evaluate_with_f_hat` reads from the reference and constraints at t): the
    /// same values in the same order, with every check (barriers, finiteness, the sign of
    /// the denominator) folded into one test at the end. Writes `out` and
    /// returns true exactly when `evaluate_with_f_hat` would succeed with the same `out`;
    /// otherwise leaves `out` unchanged and returns false (the caller then takes the checked
    /// path, which reports the error). The node count is the caller's: the fused step runs
    /// only with weights of the configuration's node count n, 1 <= n <= MAX_NODES (tested
    /// before its first stage), the node test of `evaluate_with_f_hat`.
    #[inline(always)]
    pub(crate) fn evaluate_fast(
        &self,
        lt: &LawTime,
        m: &Measurement,
        f: [f64; 3],
        out: &mut ControlOutput,
    ) -> bool {
        let ct = &lt.ct;
        let ch = Chain::core(ct, m);
        let tl = ch.tail(&lt.tt, m);
        let [z1, z2, z3] = ch.z;
        let [ka1, ka2, ka3] = ct.ka;
        let numerator = Self::numerator(lt.beta3, &ch, &tl, &f, m.x2);
        // [M13] evaluation order: sgn(u) = sgn(N) (denominator > 0), sgn(0) = +1.
        let g = self.held_g(numerator >= 0.0).at(m.pl); // g_value's value
        let den = f[2] * g; // [M13] W3^T Phi3 g
        let u_unsat = numerator / den; // [M13] u = N/(W3^T Phi3 g)
                                       // model.md 5: the chain's tests as in `Chain::unchecked` (its t-only tests are
                                       // `ct.valid`; PL finite, |z_i| < k_ai), f_hat, N and u finite (v 0 is 0 exactly for
                                       // finite v, NaN otherwise), den > 0 (false for NaN)
        let zero = |v: f64| v * 0.0;
        let ok = ct.valid
            & (z1.abs() < ka1)
            & (z2.abs() < ka2)
            & (z3.abs() < ka3)
            & ((zero(m.pl) + zero(f[0]))
                + (zero(f[1]) + zero(f[2]))
                + zero(numerator)
                + zero(u_unsat)
                == 0.0)
            & (den > 0.0);
        if !ok {
            return false;
        }
        let um = self.u_max;
        let u = if u_unsat > um {
            um
        } else if u_unsat < -um {
            -um
        } else {
            u_unsat
        }; // 1.2 command saturation |u| <= u_max
           // f64::max of the three quotients, each finite and >= +0 here (|z_i| < k_ai < inf):
           // one comparison each
        let max = |a: f64, b: f64| if a > b { a } else { b };
        let usage = max(max(z1.abs() / ka1, z2.abs() / ka2), z3.abs() / ka3);
        // field by field: no 224-byte temporary
        out.u = u;
        out.z = ch.z;
        out.alpha = [ch.alpha1, ch.alpha2];
        out.ka = ct.ka;
        out.kb = lt.kb;
        out.g = g;
        out.f_hat = f;
        out.barrier_usage = usage;
        out.numerator = numerator;
        out.u_unsat = u_unsat;
        out.alpha_dot = [ch.alpha1d, tl.alpha2d];
        true
    }

    /// The adaptive laws [M14] with the projections: dw = W' at a stage, with u the command
    /// held over the step and z3, k_a3, g evaluated at the stage. Barrier-checked.
    #[allow(clippy::too_many_arguments)]
    pub fn weight_rhs(
        &self,
        t: f64,
        r: &Reference,
        c: &Constraints,
        m: &Measurement,
        u_held: f64,
        w: &Weights,
        dw: &mut Weights,
    ) -> Result<(), ModelError> {
        let ch = Chain::new(t, r, c, m)?;
        let n = self.node_count(w)?;
        let u = finite(t, "u_held", u_held)?;
        let g = self.g_value(u >= 0.0, m.pl); // [M6] g with sgn(u) of the held command
        let s3 = ch.z[2] / ch.d3; // 3.3: s3 = z3/(k_a3^2 - z3^2)
        self.adaptive_law(&Stage { t, n, s3, g, u }, m, w, dw)
    }
}

impl Weights {
    /// Number of active nodes, never beyond the storage (a corrupted `n` cannot index out
    /// of bounds).
    #[inline]
    pub fn active(&self) -> usize {
        self.n.min(MAX_NODES)
    }

    /// Copies the active nodes of `src` (cheaper than `clone` for small networks).
    #[inline]
    pub fn copy_active_from(&mut self, src: &Self) {
        let n = src.active();
        self.n = n;
        for i in 0..3 {
            self.w[i].as_mut_slice()[..n].copy_from_slice(&src.w[i].as_slice()[..n]);
        }
    }
}

impl crate::ode::OdeState for Weights {
    fn set_axpy(&mut self, base: &Self, a: f64, d: &Self) {
        let n = base.active();
        self.n = n;
        for i in 0..3 {
            for j in 0..n {
                self.w[i][j] = base.w[i][j] + a * d.w[i][j];
            }
        }
    }
    fn add_scaled(&mut self, a: f64, d: &Self) {
        let n = self.active();
        for i in 0..3 {
            for j in 0..n {
                self.w[i][j] += a * d.w[i][j];
            }
        }
    }
}

#[cfg(test)]
mod tests;
