//! The controller's parameter checks (model.md 2, 3): every refusal names the FMI
//! variable (or the variables of a relation) with its value.

use super::{ControllerParams, GMode, MAX_NODES, NODES};
use crate::model::{require, require_all, ModelError};

const GAMMA: [&str; 3] = ["gain.gamma1", "gain.gamma2", "gain.gamma3"];
const DELTA: [&str; 3] = ["gain.delta1", "gain.delta2", "gain.delta3"];
const THETA: [&str; 3] = ["adapt.Theta1", "adapt.Theta2", "adapt.Theta3"];
const SIGMA: [&str; 3] = ["adapt.sigma1", "adapt.sigma2", "adapt.sigma3"];
const KB_C: [&str; 3] = ["constraint.c1", "constraint.c2", "constraint.c3"];
const KB_A: [&str; 3] = ["constraint.a1", "constraint.a2", "constraint.a3"];
/// The parameters of k_ai = c_i - |a_i| - D_i ([M8]-[M9]) that a refusal names together.
const KB_CAD: [[&str; 3]; 3] = [
    ["constraint.c1", "constraint.a1", "constraint.D1"],
    ["constraint.c2", "constraint.a2", "constraint.D2"],
    ["constraint.c3", "constraint.a3", "constraint.D3"],
];
/// The parameters of the projection-ball condition (3.3) that a refusal names together.
const W0_NODES_M: [[&str; 3]; 2] = [
    ["adapt.W1_start", NODES, "adapt.M1"],
    ["adapt.W2_start", NODES, "adapt.M2"],
];
const D: [&str; 3] = ["constraint.D1", "constraint.D2", "constraint.D3"];
const W0: [&str; 3] = ["adapt.W1_start", "adapt.W2_start", "adapt.W3_start"];
const W_NORM_MAX: [&str; 2] = ["adapt.M1", "adapt.M2"];
const SCALE: [&str; 3] = ["net.Phi1", "net.Phi2", "net.Phi3"];
const GRID: [&str; 3] = ["net.grid1", "net.grid2", "net.grid3"];
const INPUT_SCALE: [&str; 3] = ["net.scale_x1", "net.scale_x2", "net.scale_x3"];

impl ControllerParams {
    /// Checks all parameters (gains > 0 where model.md needs it, D_i >= 0, k_ai(t) > 0
    /// for all t, network shape 1..=256 nodes, m_f3 > 0, u_max > 0, ...), naming the
    /// offending one by its FMI variable name ("gain.gamma1", "constraint.c2", "net.width";
    /// the node count as [`NODES`]).
    pub fn validate(&self) -> Result<(), ModelError> {
        require(self.ad.is_finite(), "reference.Ad", self.ad, "finite")?; // [M7]
        require(self.wd.is_finite(), "reference.wd", self.wd, "finite")?; // [M7]
        require(self.kb_w.is_finite(), "constraint.w", self.kb_w, "finite")?; // [M8]
        for i in 0..3 {
            let (c, a, d) = (self.kb_c[i], self.kb_a[i], self.d[i]);
            require(c.is_finite(), KB_C[i], c, "finite")?; // [M8]
            require(a.is_finite(), KB_A[i], a, "finite")?; // [M8]
            require(d.is_finite() && d >= 0.0, D[i], d, "finite and >= 0")?; // [M9]
                                                                             // [M8]-[M9]: min_t k_ai(t) = c_i - |a_i| - D_i must be > 0.
            require_all(
                c - a.abs() - d > 0.0,
                &KB_CAD[i],
                [c, a, d],
                "constraint.c_i - |constraint.a_i| - constraint.D_i > 0 (k_ai(t) > 0 for all t, [M8]-[M9])",
            )?;
            let g = self.gamma[i];
            require(g.is_finite() && g > 0.0, GAMMA[i], g, "finite and > 0")?; // (20)
            let dl = self.delta[i];
            // (20): delta_i > 0 keeps gbar_i = sqrt(r_i^2 + delta_i) smooth and >= sqrt(delta_i).
            require(dl.is_finite() && dl > 0.0, DELTA[i], dl, "finite and > 0")?;
            let th = self.theta[i];
            require(th.is_finite() && th >= 0.0, THETA[i], th, "finite and >= 0")?; // [M14]
            let sg = self.sigma[i];
            require(sg.is_finite() && sg >= 0.0, SIGMA[i], sg, "finite and >= 0")?; // [M14]
            let w0 = self.w0[i];
            require(w0.is_finite(), W0[i], w0, "finite")?;
        }
        let mf = self.m_f3;
        require(
            mf.is_finite() && mf > 0.0,
            "adapt.mf3",
            mf,
            "finite and > 0",
        )?; // 3.3
        require_all(
            self.w0[2] >= mf,
            &[W0[2], "adapt.mf3"],
            [self.w0[2], mf],
            "W3_start >= adapt.mf3 (3.3: W3 starts above its floor)",
        )?;
        require(
            self.u_max > 0.0,
            "command.u_max",
            self.u_max,
            "> 0 (+inf allowed)",
        )?;
        match self.g {
            GMode::Constant(g) => require(g.is_finite() && g > 0.0, "g", g, "finite and > 0")?,
            GMode::Pressure { ps, floor } => {
                require(ps.is_finite() && ps > 0.0, "g.Ps", ps, "finite and > 0")?;
                require(
                    floor > 0.0 && floor <= 1.0,
                    "g.floor",
                    floor,
                    "0 < floor <= 1",
                )?;
            }
        }
        // Networks (3.2).
        let net = &self.net;
        for i in 0..3 {
            let s = net.scale[i];
            require(s.is_finite() && s > 0.0, SCALE[i], s, "finite and > 0")?;
            let gr = net.grid[i];
            require(gr >= 1, GRID[i], gr as f64, ">= 1")?;
            let is = net.input_scale[i];
            require(is > 0.0, INPUT_SCALE[i], is, "> 0 (+inf drops the input)")?;
        }
        let n = net.nodes();
        require(
            (1..=MAX_NODES).contains(&n),
            NODES,
            n as f64,
            "1 <= net.grid1 net.grid2 net.grid3 <= 256 nodes",
        )?;
        require(
            net.width.is_finite() && net.width > 0.0,
            "net.width",
            net.width,
            "finite and > 0",
        )?;
        require(
            net.span.is_finite() && net.span >= 0.0,
            "net.span",
            net.span,
            "finite and >= 0",
        )?;
        // 3.3 norm projection: M > 0 (+inf = off) and the initial weights inside the ball.
        for k in 0..2 {
            let mk = self.w_norm_max[k];
            require(mk > 0.0, W_NORM_MAX[k], mk, "> 0 (+inf = no projection)")?;
            let norm0 = self.w0[k].abs() * (n as f64).sqrt();
            require_all(
                norm0 <= mk,
                &W0_NODES_M[k],
                [self.w0[k], n as f64, mk],
                "|adapt.Wi_start| sqrt(nodes) <= adapt.Mi (initial weights inside the projection ball)",
            )?;
        }
        Ok(())
    }
}
