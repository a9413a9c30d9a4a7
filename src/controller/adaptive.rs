//! The adaptive laws [M14] (model.md 3.3): sigma-modification, optional norm projection of
//! W1, W2 and the componentwise floor of W3. Loops touch only the first n nodes.

use super::{ControllerParams, Measurement, Weights, MAX_NODES};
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
        let sc = &self.net.scale;
        let th = &self.theta;
        let sg = &self.sigma;
        // tau_ij = a_i phi_j + b_i W_ij, i.e. [M14] with Phi_i = scale_i phi (3.2):
        let a = [
            -th[0] * sc[0] * m.x2 * s3, // [M14] tau1 = -Theta1 (Phi1 x2 s3 + sigma1 W1)
            -th[1] * sc[1] * s3,        // [M14] tau2 = -Theta2 (Phi2 s3 + sigma2 W2)
            th[2] * sc[2] * s3 * g * u, // [M14] tau3 = Theta3 (Phi3 s3 g u - sigma3 W3)
        ];
        let b = [-th[0] * sg[0], -th[1] * sg[1], -th[2] * sg[2]];

        // phi(X) once (3.2), parked in dw.w[0].
        let phi = &mut dw.w[0];
        self.net.for_each_phi(m, |j, v| phi[j] = v);

        let [dw1, dw2, dw3] = &mut dw.w;
        let [w1, w2, w3] = &w.w;
        let mut norm2 = [0.0_f64; 2]; // ||W1||^2, ||W2||^2
        let mut wtau = [0.0_f64; 2]; // W1^T tau1, W2^T tau2
        let mut abs_sum = [0.0_f64; 3];
        for j in 0..n {
            let phi = dw1[j];
            let t1 = a[0] * phi + b[0] * w1[j]; // [M14] tau1_j
            let t2 = a[1] * phi + b[1] * w2[j]; // [M14] tau2_j
            let mut t3 = a[2] * phi + b[2] * w3[j]; // [M14] tau3_j
            if w3[j] <= self.m_f3 && t3 < 0.0 {
                t3 = 0.0; // 3.3: W3j' = 0 if W3j <= m_f3 and tau3j < 0
            }
            norm2[0] += w1[j] * w1[j];
            norm2[1] += w2[j] * w2[j];
            wtau[0] += w1[j] * t1;
            wtau[1] += w2[j] * t2;
            abs_sum[0] += t1.abs();
            abs_sum[1] += t2.abs();
            abs_sum[2] += t3.abs();
            dw1[j] = t1;
            dw2[j] = t2;
            dw3[j] = t3;
        }
        // 3.3 norm projection: if ||W|| >= M and W^T tau > 0, W' = tau - W W^T tau/||W||^2.
        let mm = &self.w_norm_max;
        for (k, (dwk, wk)) in [(dw1, w1), (dw2, w2)].into_iter().enumerate() {
            if norm2[k] >= mm[k] * mm[k] && wtau[k] > 0.0 && norm2[k] > 0.0 {
                let f = wtau[k] / norm2[k];
                for j in 0..n {
                    dwk[j] -= f * wk[j]; // 3.3: tau - W (W^T tau)/||W||^2
                }
            }
        }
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
