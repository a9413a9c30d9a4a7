//! Run statistics of a closed-loop trajectory: constraint margins and tracking figures.

use crate::closed_loop::{ClosedLoop, Sample};

/// Accumulates the figures `servo-sim` prints, sample by sample (no storage of the run).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// min over t of k_bi - |x_i| (state constraints).
    pub state_margin: [f64; 3],
    /// min over t of k_ai - |z_i| (error barriers).
    pub error_margin: [f64; 3],
    pub max_abs_z1: f64,
    pub max_abs_u: f64,
    sum_z1_sq: f64,
    count: u64,
    sum_z1_sq_tail: f64,
    count_tail: u64,
    /// Start of the "last 10 s" window.
    pub tail_start: f64,
    pub t_last: f64,
}

impl Summary {
    /// A summary for a run ending at `t_stop` (the RMS tail window is [t_stop - 10, t_stop]).
    pub fn new(t_stop: f64) -> Self {
        Summary {
            state_margin: [f64::INFINITY; 3],
            error_margin: [f64::INFINITY; 3],
            max_abs_z1: 0.0,
            max_abs_u: 0.0,
            sum_z1_sq: 0.0,
            count: 0,
            sum_z1_sq_tail: 0.0,
            count_tail: 0,
            tail_start: (t_stop - 10.0).max(0.0),
            t_last: f64::NAN,
        }
    }

    pub fn add(&mut self, s: &Sample) {
        self.add_values(s.t, &s.x, &s.z, &s.ka, &s.kb, s.u);
    }

    /// [`Summary::add`] of the loop's current [`ClosedLoop::sample`], without building the
    /// sample (its weight norms and plant outputs are not needed here) and with the
    /// measurement the last evaluation made (no second one): the same figures.
    #[inline]
    pub fn add_loop(&mut self, cl: &ClosedLoop) {
        let m = match cl.evaluated_measurement() {
            Some(m) => m,
            None => cl.measure(),
        };
        let o = &cl.out;
        self.add_values(cl.t, &[m.x1, m.x2, m.x3], &o.z, &o.ka, &o.kb, o.u);
    }

    #[inline]
    fn add_values(
        &mut self,
        t: f64,
        x: &[f64; 3],
        z: &[f64; 3],
        ka: &[f64; 3],
        kb: &[f64; 3],
        u: f64,
    ) {
        for i in 0..3 {
            self.state_margin[i] = self.state_margin[i].min(kb[i] - x[i].abs());
            self.error_margin[i] = self.error_margin[i].min(ka[i] - z[i].abs());
        }
        self.max_abs_z1 = self.max_abs_z1.max(z[0].abs());
        self.max_abs_u = self.max_abs_u.max(u.abs());
        self.sum_z1_sq += z[0] * z[0];
        self.count += 1;
        if t >= self.tail_start {
            self.sum_z1_sq_tail += z[0] * z[0];
            self.count_tail += 1;
        }
        self.t_last = t;
    }

    /// RMS of z1 over all samples.
    pub fn rms_z1(&self) -> f64 {
        (self.sum_z1_sq / self.count.max(1) as f64).sqrt()
    }

    /// RMS of z1 over the last 10 s.
    pub fn rms_z1_tail(&self) -> f64 {
        (self.sum_z1_sq_tail / self.count_tail.max(1) as f64).sqrt()
    }

    /// Whether every margin stayed positive.
    pub fn constraints_held(&self) -> bool {
        self.state_margin
            .iter()
            .chain(self.error_margin.iter())
            .all(|m| *m > 0.0)
    }

    /// The printed summary table.
    pub fn report(&self) -> String {
        let mut s = String::new();
        s.push_str(&format!("summary up to t = {} s\n", self.t_last));
        for i in 0..3 {
            s.push_str(&format!(
                "  min k_b{n} - |x{n}| = {:.6e}    min k_a{n} - |z{n}| = {:.6e}\n",
                self.state_margin[i],
                self.error_margin[i],
                n = i + 1
            ));
        }
        s.push_str(&format!("  max |z1|          = {:.6e}\n", self.max_abs_z1));
        s.push_str(&format!("  RMS z1 (all)      = {:.6e}\n", self.rms_z1()));
        s.push_str(&format!(
            "  RMS z1 (t >= {})  = {:.6e}\n",
            self.tail_start,
            self.rms_z1_tail()
        ));
        s.push_str(&format!("  max |u|           = {:.6e}\n", self.max_abs_u));
        s.push_str(&format!(
            "  constraints held  = {}",
            if self.constraints_held() { "yes" } else { "NO" }
        ));
        s
    }
}
