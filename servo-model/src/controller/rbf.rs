//! The shared RBF basis phi(X) of the three networks (model.md 3.2, (12)-(13)).
//!
//! Gaussian nodes sit on a tensor grid, so a node's Gaussian (13) factorises over the input
//! dimensions: exp(-||X - mu||^2/eta^2) = prod_d exp(-(X_d - mu_d)^2/eta^2). One evaluation
//! therefore costs grid[0] + grid[1] + grid[2] (<= n + 2) exps and n products; centres are
//! computed on the fly from the grid, nothing is allocated, and only the first n nodes are
//! touched. Node j = (a grid[1] + b) grid[2] + c has centre (mu_a, mu_b, mu_c) with
//! mu_k = -span + 2 span k/(grid_d - 1) (mu = 0 for a dimension with one centre).
//!
//! With normalisation (partition of unity) every dimension's factors are shifted by their
//! largest value, which cancels in the quotient, so the sum is >= 1 and a far-away input
//! never gives 0/0.

use super::{BasisKind, Measurement, NetworkConfig, MAX_NODES};
use crate::dual::Real;

/// Storage for the per-dimension factors: grid[0] + grid[1] + grid[2] <= MAX_NODES + 2 when
/// the product is <= MAX_NODES.
const FACTOR_LEN: usize = MAX_NODES + 2;
/// Factor storage for grids with grid[0] + grid[1] + grid[2] <= 32 (all of `presets::grid_for`).
const SMALL_FACTOR_LEN: usize = 32;

impl NetworkConfig {
    /// Number of nodes n: 1 for the constant basis, the grid product for Gaussian nodes
    /// (saturating, so an absurd grid cannot overflow; `validate` rejects n outside 1..=256).
    pub fn nodes(&self) -> usize {
        match self.kind {
            BasisKind::Constant => 1,
            BasisKind::Gaussian => self.grid[0]
                .saturating_mul(self.grid[1])
                .saturating_mul(self.grid[2]),
        }
    }

    /// Normalised network input X_j = x_j/input_scale[j] (3.2; +inf gives X_j = 0).
    #[inline]
    pub fn input<T: Real>(&self, m: &Measurement<T>) -> [T; 3] {
        let c = T::c;
        [
            m.x1 / c(self.input_scale[0]),
            m.x2 / c(self.input_scale[1]),
            m.x3 / c(self.input_scale[2]),
        ]
    }

    /// Centre k of dimension d (3.2: uniform grid over [-span, span]).
    #[inline]
    pub fn centre(&self, d: usize, k: usize) -> f64 {
        let g = self.grid[d];
        if g <= 1 {
            0.0
        } else {
            -self.span + 2.0 * self.span / (g - 1) as f64 * k as f64
        }
    }

    /// Calls `visit(j, phi_j)` for the n nodes in index order, phi from (13) (normalised if
    /// configured). An invalid grid (n = 0 or n > MAX_NODES, refused by `validate`) visits
    /// nothing, so that j < MAX_NODES always holds.
    /// Generic over [`Real`] (the Gaussian factors are exact functions of the measurement).
    #[inline]
    pub(crate) fn for_each_phi<T: Real, F: FnMut(usize, T)>(
        &self,
        m: &Measurement<T>,
        mut visit: F,
    ) {
        if self.kind == BasisKind::Constant {
            visit(0, T::c(1.0)); // 3.2: constant basis, phi = 1
            return;
        }
        let n = self.nodes();
        if n == 0 || n > MAX_NODES {
            return;
        }
        // factor scratch sized to the grid (zeroing all FACTOR_LEN entries on every call
        // was a quarter of a Gaussian closed-loop step); grid[d] >= 1 here, so the sum
        // is <= n + 2
        if self.grid.iter().sum::<usize>() <= SMALL_FACTOR_LEN {
            self.phi_with::<SMALL_FACTOR_LEN, T, F>(m, visit)
        } else {
            self.phi_with::<FACTOR_LEN, T, F>(m, visit)
        }
    }

    /// [`Self::for_each_phi`] for a valid grid with grid[0] + grid[1] + grid[2] <= L.
    /// (The shift by the smallest exponent of the normalised basis is a constant of the
    /// tangent: the normalised phi does not depend on it.)
    #[inline]
    fn phi_with<const L: usize, T: Real, F: FnMut(usize, T)>(
        &self,
        m: &Measurement<T>,
        mut visit: F,
    ) {
        let c = T::c;
        let x = self.input(m);
        let inv_eta2 = c(1.0 / (self.width * self.width));
        let mut f = [c(0.0); L];
        let off = [0, self.grid[0], self.grid[0] + self.grid[1]];
        let mut norm = c(1.0);
        for d in 0..3 {
            let g = self.grid[d];
            let fd = &mut f[off[d]..off[d] + g];
            let (mu0, step) = if g > 1 {
                (-self.span, 2.0 * self.span / (g - 1) as f64) // 3.2 grid over [-span, span]
            } else {
                (0.0, 0.0)
            };
            let mut e_min = f64::INFINITY;
            for (k, fk) in fd.iter_mut().enumerate() {
                let dx = x[d] - c(mu0 + step * k as f64); // same value as `centre(d, k)`
                *fk = dx * dx * inv_eta2; // (13) exponent, dimension d
                e_min = e_min.min(fk.v());
            }
            let shift = c(if self.normalized { e_min } else { 0.0 });
            let mut sum = c(0.0);
            for fk in fd.iter_mut() {
                *fk = (shift - *fk).exp(); // (13) factor exp(-(X_d - mu_d)^2/eta^2), shifted
                sum += *fk;
            }
            norm *= sum;
        }
        let s0 = if self.normalized {
            c(1.0) / norm
        } else {
            c(1.0)
        }; // 3.2 partition of unity
        let (f0, rest) = f.split_at(off[1]);
        let (f1, f2) = rest.split_at(self.grid[1]);
        let f2 = &f2[..self.grid[2]];
        let mut j = 0;
        for &fa in f0 {
            let fa = fa * s0;
            for &fb in f1 {
                let fab = fa * fb;
                for &fc in f2 {
                    visit(j, fab * fc); // (13) phi_j = prod_d factor_d
                    j += 1;
                }
            }
        }
    }
}
