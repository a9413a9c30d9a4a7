//! The controller's Model Exchange: [M13] evaluated at the current point, the weights' rates
//! [M14], its event indicators and events, and the `TvblfController` hooks.

use super::tangents::*;
use super::*;
use crate::dual::{Dual, Real};
use crate::model::OutputRates;

// ----- controller evaluation ----------------------------------------------------------------

/// u of [M13] at (t, m, w), or why not.
pub(crate) fn control(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
) -> Result<ControlOutput, ModelError> {
    let c = p.constraints(t);
    p.evaluate(t, r, &c, m, w)
}

/// Weight derivatives at (t, m, w) with u following the states ([M14] with u of [M13]);
/// writes `WEIGHT_STATES` values. Returns u (0 when frozen beyond a barrier).
pub(crate) fn weight_derivatives(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
    dx: &mut [f64],
) -> Result<f64, ModelError> {
    dx.iter_mut().for_each(|v| *v = 0.0);
    let out = match control(p, t, r, m, w) {
        Ok(o) => o,
        // beyond a barrier (a solver's trial point): the controller is frozen
        Err(ModelError::BarrierViolated { .. }) => return Ok(0.0),
        Err(e) => return Err(e),
    };
    let c = p.constraints(t);
    let mut dw = Weights::zeros(w.n);
    p.weight_rhs(t, r, &c, m, out.u, w, &mut dw)?;
    let n = w.active();
    for i in 0..3 {
        for j in 0..n {
            dx[i * MAX_NODES + j] = dw.w[i][j];
        }
    }
    Ok(out.u)
}

/// The controller's 19 event indicators at (t, m, w). Each is a smooth function of the
/// states and inputs that changes sign at its event and is never identically zero over an
/// interval: a clamped quantity's indicator switches, on its bound, to the rate that would
/// leave it (the W3 floor to tau3j, a norm bound to the outward rate W^T tau), and the
/// saturation indicators read the command before saturation.
pub(crate) fn controller_indicators(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
    z: &mut [f64],
) {
    z.iter_mut().for_each(|v| *v = 1.0);
    let n = w.active();
    let out = control(p, t, r, m, w);
    let on_floor = (0..n).any(|j| w.w[2][j] <= p.m_f3);
    let norms = [0, 1].map(|k| (0..n).map(|j| w.w[k][j] * w.w[k][j]).sum::<f64>().sqrt());
    let on_norm = (0..2).any(|k| p.w_norm_max[k].is_finite() && norms[k] >= p.w_norm_max[k]);
    // [M14] tau without the floor and the projection (only on a bound)
    let raw = match (&out, on_floor || on_norm) {
        (Ok(o), true) => raw_rates(p, t, r, m, o.u, w),
        _ => None,
    };
    let floor = (0..n)
        .map(|j| {
            let v = w.w[2][j];
            if v > p.m_f3 {
                (v - p.m_f3) / p.m_f3
            } else {
                raw.as_ref().map_or(-1.0, |d| d.w[2][j] / p.m_f3)
            }
        })
        .fold(f64::INFINITY, f64::min);
    z[0] = if floor.is_finite() { floor } else { 1.0 };
    for k in 0..2 {
        let mk = p.w_norm_max[k];
        if mk.is_finite() {
            z[11 + k] = if norms[k] < mk {
                (mk - norms[k]) / mk
            } else {
                let wt: f64 = raw
                    .as_ref()
                    .map_or(1.0, |d| (0..n).map(|j| w.w[k][j] * d.w[k][j]).sum());
                -wt / (mk * mk)
            };
        }
    }
    let c = p.constraints(t);
    let x = [m.x1, m.x2, m.x3];
    for i in 0..3 {
        let kb = c.kb[i][0]; // [M8]
        z[13 + 2 * i] = (kb - x[i]) / kb;
        z[14 + 2 * i] = (kb + x[i]) / kb;
    }
    match out {
        Ok(o) => {
            for i in 0..3 {
                let k = o.ka[i] * (1.0 - BARRIER_STOP);
                z[1 + 2 * i] = (k - o.z[i]) / o.ka[i];
                z[2 + 2 * i] = (k + o.z[i]) / o.ka[i];
            }
            z[7] = o.u_unsat;
            if let GMode::Pressure { ps, floor } = p.g {
                let dp = if o.numerator >= 0.0 {
                    ps - m.pl
                } else {
                    ps + m.pl
                };
                z[8] = (dp - floor * ps) / ps;
            }
            if p.u_max.is_finite() {
                z[9] = (p.u_max - o.u_unsat) / p.u_max;
                z[10] = (p.u_max + o.u_unsat) / p.u_max;
            }
        }
        Err(ModelError::BarrierViolated { i, z: zi, ka, .. }) if (1..=3).contains(&i) => {
            let k = ka * (1.0 - BARRIER_STOP);
            z[2 * i - 1] = (k - zi) / ka;
            z[2 * i] = (k + zi) / ka;
        }
        Err(_) => {}
    }
}

/// The adaptive law's rates tau_ij ([M14]) at (t, m, u, w) without the W3 floor and the
/// norm projection (3.3): what the clamped weights' indicators read on their bounds.
pub(crate) fn raw_rates(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    u: f64,
    w: &Weights,
) -> Option<Weights> {
    let mut q = *p;
    q.m_f3 = f64::NEG_INFINITY;
    q.w_norm_max = [f64::INFINITY; 2];
    let c = p.constraints(t);
    let mut dw = Weights::zeros(w.n);
    q.weight_rhs(t, r, &c, m, u, w, &mut dw).ok().map(|_| dw)
}

/// The event check of the controller: a state constraint or a barrier reached (within
/// [`BARRIER_EVENT_MARGIN`]) is the reason to stop; then the W3 floor clamp (3.3).
/// Ok(states changed). `plant`: where the states came from (for the message).
pub(crate) fn controller_event(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &mut Weights,
    plant: MePlant,
) -> Result<bool, ModelError> {
    let near = |v: f64, bound: f64| v.abs() >= bound * (1.0 - BARRIER_EVENT_MARGIN);
    // the state constraints first: what constraints_ok reports
    let c = p.constraints(t);
    for (i, &x) in [m.x1, m.x2, m.x3].iter().enumerate() {
        let kb = c.kb[i][0]; // [M8]
        if near(x, kb) {
            return Err(ModelError::StateConstraint {
                t,
                i: i + 1,
                x,
                kb,
                plant,
            });
        }
    }
    match control(p, t, r, m, w) {
        Ok(o) => {
            for i in 0..3 {
                if near(o.z[i], o.ka[i] * (1.0 - BARRIER_STOP)) {
                    return Err(ModelError::MeBarrier {
                        t,
                        i: i + 1,
                        z: o.z[i],
                        ka: o.ka[i],
                        plant,
                    });
                }
            }
        }
        Err(ModelError::BarrierViolated { i, z, ka, .. }) => {
            return Err(ModelError::MeBarrier { t, i, z, ka, plant })
        }
        Err(_) => {}
    }
    let mut changed = false;
    let n = w.active();
    for v in w.w[2].iter_mut().take(n) {
        if *v < p.m_f3 {
            *v = p.m_f3; // 3.3: W3j <- max(W3j, m_f3)
            changed = true;
        }
    }
    Ok(changed)
}

pub(crate) fn get_weights(w: &Weights, x: &mut [f64]) {
    for i in 0..3 {
        for j in 0..MAX_NODES {
            x[i * MAX_NODES + j] = w.w[i][j];
        }
    }
}

pub(crate) fn set_weights(w: &mut Weights, x: &[f64]) {
    for i in 0..3 {
        for j in 0..MAX_NODES {
            w.w[i][j] = x[i * MAX_NODES + j];
        }
    }
}

// ----- plant helpers ------------------------------------------------------------------------

// ----- TvblfController ----------------------------------------------------------------------

pub(crate) static CONTROLLER_ROWS: OnceLock<Vec<MeVariable>> = OnceLock::new();

impl TvblfController {
    /// Where the measured states came from at time t: frozen inputs (no plant) when they
    /// have not changed since an earlier time.
    fn me_plant(&mut self, t: f64) -> MePlant {
        let changed = self.meas != self.prev_meas;
        self.note_inputs(t);
        if !changed && self.meas_since < t {
            MePlant::Frozen {
                since: self.meas_since,
            }
        } else {
            MePlant::Measured
        }
    }

    pub(crate) fn me_reference(&self) -> Reference {
        match self.ctrl.reference {
            ReferenceMode::Builtin => self.ctrl.reference(self.t),
            ReferenceMode::External => self.ext_ref,
        }
    }
}

impl ModelExchange for TvblfController {
    const STATES: usize = WEIGHT_STATES;
    const EVENT_INDICATORS: usize = CONTROLLER_INDICATORS.len();

    fn me_variables() -> &'static [MeVariable] {
        CONTROLLER_ROWS.get_or_init(|| rows(weight_specs()))
    }
    fn arrays() -> &'static ArrayLayout {
        static LAYOUT: OnceLock<ArrayLayout> = OnceLock::new();
        LAYOUT.get_or_init(|| {
            ArrayLayout::resolve::<Self>(Self::me_variables(), &NET_GRIDS, &controller_arrays())
        })
    }
    fn me_derivative_dependencies(k: usize) -> Option<Vec<Known>> {
        let m: Vec<Known> = S3_INPUTS.iter().map(|&n| Known::Input(n)).collect();
        weight_dependencies(k, 0, &m)
    }
    fn me_event_indicator_description(k: usize) -> &'static str {
        CONTROLLER_INDICATORS.get(k).copied().unwrap_or("")
    }
    fn me_grid(&self) -> Option<[u32; 3]> {
        self.me_grid
    }
    fn keep_me_grid(&mut self, grid: Option<[u32; 3]>) {
        self.me_grid = grid;
    }
    fn set_me_grid(&mut self, grid: [u32; 3]) {
        apply_grid(&mut self.ctrl, grid);
        self.weights = self.ctrl.initial_weights();
        let _ = self.evaluate();
        self.me_grid = Some(grid);
    }
    fn me_nodes_needed(&self) -> usize {
        self.ctrl.net.nodes()
    }
    fn me_output_dependencies(name: &str) -> (Option<Vec<usize>>, &'static [&'static str]) {
        // the weights enter only through the network estimates (u, f_hat, the monitors of
        // the weights); the errors, virtual controls and barriers depend on the inputs only
        let through_weights = name == "u" || name.starts_with('f') || name == "constraints_ok";
        (
            if through_weights {
                None
            } else {
                Some(Vec::new())
            },
            &[],
        )
    }
    fn me_get_states(&self, x: &mut [f64]) {
        get_weights(&self.weights, x);
    }
    fn me_set_states(&mut self, x: &[f64]) {
        set_weights(&mut self.weights, x);
    }
    fn me_set_time(&mut self, t: f64) {
        self.t = t;
    }
    fn me_derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        let r = self.me_reference();
        weight_derivatives(&self.ctrl, self.t, &r, &self.meas, &self.weights, dx).map(|_| ())
    }
    fn me_event_indicators(&self, z: &mut [f64]) -> Result<(), ModelError> {
        let r = self.me_reference();
        controller_indicators(&self.ctrl, self.t, &r, &self.meas, &self.weights, z);
        Ok(())
    }
    fn me_update_outputs(&mut self) -> StepResult {
        self.note_inputs(self.t);
        let r = self.me_reference();
        let c = self.ctrl.constraints(self.t);
        self.reference = r;
        match self
            .ctrl
            .evaluate(self.t, &r, &c, &self.meas, &self.weights)
        {
            Ok(o) => {
                self.out = o;
                self.ok = true;
            }
            Err(_) => {
                // as in Co-Simulation: close the valve and flag the violation
                self.out.u = 0.0;
                self.out.ka = [c.ka[0][0], c.ka[1][0], c.ka[2][0]];
                self.out.kb = [c.kb[0][0], c.kb[1][0], c.kb[2][0]];
                self.ok = false;
            }
        }
        Ok(None)
    }
    fn me_event_update(&mut self) -> Result<bool, ModelError> {
        let r = self.me_reference();
        let (t, m) = (self.t, self.meas);
        let plant = self.me_plant(t);
        controller_event(&self.ctrl, t, &r, &m, &mut self.weights, plant)
    }
    const DIRECTIONAL_DERIVATIVES: bool = true;
    fn directional(
        &self,
        _cs: bool,
        ds: &[f64],
        du: &[f64],
        d_der: &mut [f64],
    ) -> Result<Box<Self>, ModelError> {
        // the outputs feed through from the measurement inputs in both interfaces
        controller_directional(self, ds, du, d_der)
    }
}

/// The start values of a sized archive's grid: the grid, and the Gaussian basis when it
/// has more than one node (model.md 3.2).
pub(crate) fn apply_grid(c: &mut ControllerParams, grid: [u32; 3]) {
    c.net.grid = grid.map(|g| g as usize);
    if grid.iter().product::<u32>() > 1 {
        c.net.kind = crate::controller::BasisKind::Gaussian;
    }
}

// ----- exact derivatives by dual numbers ------------------------------------------------

/// Whether the f64 controller is frozen at (t, m, w) (beyond a barrier), or the error the
/// evaluation reports.
pub(super) fn frozen(
    p: &ControllerParams,
    t: f64,
    r: &Reference,
    m: &Measurement,
    w: &Weights,
) -> Result<bool, ModelError> {
    match control(p, t, r, m, w) {
        Ok(_) => Ok(false),
        Err(ModelError::BarrierViolated { .. }) => Ok(true),
        Err(e) => Err(e),
    }
}

/// TvblfController: [M13] and [M14] along the seeds of the measurement (and external
/// reference) inputs and the weights.
fn controller_directional(
    s: &TvblfController,
    ds: &[f64],
    du: &[f64],
    d_der: &mut [f64],
) -> Result<Box<TvblfController>, ModelError> {
    type M = TvblfController;
    let mut f = vec![0.0; WEIGHT_STATES];
    s.me_derivatives(&mut f)?;
    let r = s.me_reference();
    // the constraints at a constant (dual) time: tangent 0
    let c = s.ctrl.constraints(Dual::c(s.t));
    let is_frozen = frozen(&s.ctrl, s.t, &r, &s.meas, &s.weights)?;
    let m = Measurement {
        x1: Dual::new(s.meas.x1, seed_of::<M>(du, "x_meas")),
        x2: Dual::new(s.meas.x2, seed_of::<M>(du, "v_meas")),
        x3: Dual::new(s.meas.x3, seed_of::<M>(du, "a_meas")),
        pl: Dual::new(s.meas.pl, seed_of::<M>(du, "PL_meas")),
    };
    let external = s.ctrl.reference == ReferenceMode::External;
    let names = ["yd", "yd_d", "yd_dd", "yd_ddd"];
    let rd = Reference {
        yd: std::array::from_fn(|k| {
            let sd = if external {
                seed_of::<M>(du, names[k])
            } else {
                0.0
            };
            Dual::new(r.yd[k], sd)
        }),
    };
    let w = (!is_frozen).then_some(&s.weights);
    let out = controller_tangent(&s.ctrl, &rd, &c, &m, w, ds, d_der);
    let mut tangent = Box::new(s.clone());
    tangent.out = control_tangent(&out);
    Ok(tangent)
}

/// The output derivatives along the trajectory (fmi2GetRealOutputDerivatives): [M7]-[M14]
/// along time, the inputs' set derivatives and the weights' rates.
impl OutputRates for TvblfController {
    fn output_rates(&self) -> Result<Box<Self>, ModelError> {
        controller_output_rates(self)
    }
}

/// TvblfController: the copy of the model whose outputs are d/dt of u, z, alpha, k_a, k_b,
/// f_hat, ... ([M7]-[M14] along time, the measurement (and external reference) inputs'
/// set derivatives and the weights' rates [M14]).
fn controller_output_rates(s: &TvblfController) -> Result<Box<TvblfController>, ModelError> {
    let r = s.me_reference();
    let c = s.ctrl.constraints(s.t);
    // the outputs exist where the law does (else the FMU outputs its fail-safe u = 0)
    s.ctrl.evaluate(s.t, &r, &c, &s.meas, &s.weights)?;
    // the weights' rates at this point (the law with f64: the values of weight_rhs)
    let n = s.weights.active();
    let mut wd = Box::new([[0.0_f64; MAX_NODES]; 3]);
    {
        let [w1, w2, w3] = &s.weights.w;
        let [d1, d2, d3] = &mut *wd;
        s.ctrl.law_and_rates(
            &r,
            &c,
            &s.meas,
            [
                &w1.as_slice()[..n],
                &w2.as_slice()[..n],
                &w3.as_slice()[..n],
            ],
            [&mut d1[..n], &mut d2[..n], &mut d3[..n]],
        );
    }
    let slope = |i: usize| s.input_rates.slope(i, 0.0);
    let m = Measurement {
        x1: Dual::new(s.meas.x1, slope(0)),
        x2: Dual::new(s.meas.x2, slope(1)),
        x3: Dual::new(s.meas.x3, slope(2)),
        pl: Dual::new(s.meas.pl, slope(3)),
    };
    let t = Dual::new(s.t, 1.0);
    let rd = match s.ctrl.reference {
        ReferenceMode::Builtin => s.ctrl.reference(t),
        ReferenceMode::External => Reference {
            yd: std::array::from_fn(|k| Dual::new(s.ext_ref.yd[k], slope(4 + k))),
        },
    };
    let cd = s.ctrl.constraints(t);
    let mut seeds = vec![0.0; WEIGHT_STATES];
    for (i, wi) in wd.iter().enumerate() {
        seeds[i * MAX_NODES..i * MAX_NODES + n].copy_from_slice(&wi[..n]);
    }
    let mut d_der = vec![0.0; WEIGHT_STATES];
    let out = controller_tangent(&s.ctrl, &rd, &cd, &m, Some(&s.weights), &seeds, &mut d_der);
    let mut tangent = Box::new(s.clone());
    tangent.out = control_tangent(&out);
    Ok(tangent)
}
