//! The adaptive RBF-NN backstepping controller with time-varying barrier Lyapunov functions
//! (model.md sections 2-3): reference [M7], constraints [M8]-[M9], virtual controls
//! [M10]-[M12] with their exact derivatives (3.1), control law [M13], networks (3.2) and
//! adaptive laws [M14] (3.3).
//!
//! The controller is a set of pure functions of (t, measurement, reference, weights): the
//! caller owns the weights and integrates them (with [`crate::ode::Rk4`]) while the command
//! u is held over a step (zero-order hold, model.md 3.3).

use crate::model::ModelError;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Largest number of nodes per network.
pub const MAX_NODES: usize = 256;
/// Storage for one network's weights or basis values (only the first `n` entries are used).
pub type NodeVec = SVector<f64, MAX_NODES>;

/// What the controller measures (model.md 3: x1, x2, x3 and PL).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Measurement {
    pub x1: f64,
    pub x2: f64,
    pub x3: f64,
    /// Load pressure PL [Pa] (used by g of [M6]/[M13] in the physical preset).
    pub pl: f64,
}

/// The reference and its first three derivatives: yd[k] = yd^(k) ([M7], or external).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Reference {
    pub yd: [f64; 4],
}

/// The time-varying constraints at one instant: kb[i][k] = k_b(i+1)^(k) ([M8]) and
/// ka[i][k] = k_a(i+1)^(k) ([M9]), k = 0..3.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Constraints {
    pub kb: [[f64; 4]; 3],
    pub ka: [[f64; 4]; 3],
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
    /// Supplied by the caller at every evaluation.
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

/// Everything one evaluation of the control law produces (for outputs and monitors).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ControlOutput {
    /// Command after saturation [V].
    pub u: f64,
    /// Errors z1..z3 ([M10]-[M12]).
    pub z: [f64; 3],
    /// Virtual controls alpha1, alpha2.
    pub alpha: [f64; 2],
    /// k_ai and k_bi at t.
    pub ka: [f64; 3],
    pub kb: [f64; 3],
    /// g used in [M13].
    pub g: f64,
    /// Network estimates W_i^T Phi_i (f1_hat, f2_hat, f3_hat).
    pub f_hat: [f64; 3],
    /// max_i |z_i|/k_ai.
    pub barrier_usage: f64,
}

impl ControllerParams {
    /// Checks all parameters (gains > 0 where model.md needs it, D_i >= 0, k_bi(t) > 0
    /// for all t, network shape 1..=256 nodes, m_f3 > 0, u_max > 0, ...), naming the
    /// offending one.
    pub fn validate(&self) -> Result<(), ModelError> {
        todo!()
    }

    /// Initial weights (w0 on every node of each network).
    pub fn initial_weights(&self) -> Weights {
        todo!()
    }

    /// The built-in reference [M7] and its exact derivatives at t.
    pub fn reference(&self, t: f64) -> Reference {
        todo!()
    }

    /// The constraints [M8]-[M9] and their exact derivatives at t.
    pub fn constraints(&self, t: f64) -> Constraints {
        todo!()
    }

    /// Feasibility at start (model.md 2): k_ai(t0) > 0 and |z_i(0)| < k_ai(t0), i = 1..3.
    pub fn check_feasible(
        &self,
        t: f64,
        r: &Reference,
        c: &Constraints,
        m: &Measurement,
    ) -> Result<(), ModelError> {
        todo!()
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
        todo!()
    }

    /// The adaptive laws [M14] with the projections: dw = W' at a stage, with u the command
    /// held over the step and z3, k_a3, g evaluated at the stage. Barrier-checked.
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
        todo!()
    }

    /// After each integration step: W3j <- max(W3j, m_f3) (model.md 3.3).
    pub fn apply_w3_floor(&self, w: &mut Weights) {
        todo!()
    }
}

impl crate::ode::OdeState for Weights {
    fn set_axpy(&mut self, base: &Self, a: f64, d: &Self) {
        let n = base.n;
        self.n = n;
        for i in 0..3 {
            for j in 0..n {
                self.w[i][j] = base.w[i][j] + a * d.w[i][j];
            }
        }
    }
    fn add_scaled(&mut self, a: f64, d: &Self) {
        let n = self.n;
        for i in 0..3 {
            for j in 0..n {
                self.w[i][j] += a * d.w[i][j];
            }
        }
    }
}
