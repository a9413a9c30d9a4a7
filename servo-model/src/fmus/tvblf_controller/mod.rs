//! `TvblfController`: the controller alone (model.md sections 2-3; fmus.md).
//!
//! The command u is a direct-feedthrough output: after new inputs are set it is recomputed
//! from them on the next Get (lazily, once per change). `fmi2DoStep` evaluates u at the
//! step's start from the inputs, then integrates the weights [M14] over the step with the
//! inputs and u held (the zero-order hold of model.md 3.3); the reference [M7] and the
//! constraints [M8]-[M9] follow the time within the step. Inputs whose derivatives were set
//! (`fmi2SetRealInputDerivatives`) follow their polynomials in the weight integration
//! instead of being held, and u at the step's end is evaluated from their moved values.
//! No output derivatives (an exact u' would need the derivative of the whole law [M13]).

use super::rows::{self, HasController};
use crate::controller::{
    Constraints, ControlOutput, ControllerParams, GMode, Measurement, Reference, ReferenceMode,
    Weights,
};
use crate::model::{
    require, DefaultExperiment, DerivativeError, InputPolynomials, MeasuredInputs, Model,
    ModelError, ModelInfo, ModelWarning, Saturation, StepResult,
};
use crate::ode::{OdeSystem, Rk4, SubSteps};
use crate::variables::{Dependencies, Variable};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The controller FMU's model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TvblfController {
    pub ctrl: ControllerParams,
    /// Internal solver step for the weights [s].
    pub step: f64,
    /// Inputs: measured x1, x2, x3, PL.
    pub meas: Measurement,
    /// Inputs: external reference yd..yd''' (used when `reference.external`).
    pub ext_ref: Reference,
    /// Time derivatives of the inputs (table rows 0..8: x_meas, v_meas, a_meas, PL_meas,
    /// yd .. yd_ddd) with which the weight integration [M14] extrapolates them over the
    /// next step (all 0: held).
    pub input_rates: InputPolynomials,
    pub weights: Weights,
    pub t: f64,
    pub out: ControlOutput,
    /// Reference used at t.
    pub reference: Reference,
    /// Whether the last evaluation kept every |z_i| < k_ai.
    pub ok: bool,
    /// The measurements at the last communication point where they changed, that time,
    /// and the last communication step: what a barrier message reports (model.md 5).
    pub(super) prev_meas: Measurement,
    pub(super) meas_since: f64,
    h_last: f64,
    /// Since when the command has been saturated, |u_unsat| >= u_max (NaN: it is not):
    /// what a barrier message reports first (model.md 1.2, 5).
    sat_since: f64,
    /// The grid of the FMI 2.0 archive this instance belongs to ([`crate::fmus::sized`]):
    /// the instance's, not the FMU state's (not serialized; kept when a state is loaded).
    #[serde(skip)]
    pub(super) me_grid: Option<[u32; 3]>,
    #[serde(skip, default = "scratch")]
    rk: Rk4<Weights>,
}

fn scratch() -> Rk4<Weights> {
    Rk4::new(&Weights {
        n: 1,
        w: [crate::controller::NodeVec::zeros(); 3],
    })
}

impl Default for TvblfController {
    fn default() -> Self {
        // the split pair's defaults (model.md 4.3)
        let p = crate::presets::physical_split();
        let mut me = TvblfController {
            ctrl: p.controller,
            step: p.step,
            meas: Measurement::default(),
            ext_ref: Reference::default(),
            input_rates: InputPolynomials::default(),
            weights: p.controller.initial_weights(),
            t: 0.0,
            out: ControlOutput::default(),
            reference: Reference::default(),
            ok: true,
            prev_meas: Measurement::default(),
            meas_since: 0.0,
            h_last: 0.0,
            sat_since: f64::NAN,
            me_grid: None,
            rk: scratch(),
        };
        // start values of the outputs: the evaluation at t = 0 with zero inputs
        let _ = me.evaluate();
        me
    }
}

impl HasController for TvblfController {
    fn ctrl(&self) -> &ControllerParams {
        &self.ctrl
    }
    fn ctrl_mut(&mut self) -> &mut ControllerParams {
        &mut self.ctrl
    }
}

impl TvblfController {
    /// The reference at time t: built-in [M7] or the held external inputs.
    fn reference_at(&self, t: f64) -> Reference {
        match self.ctrl.reference {
            ReferenceMode::Builtin => self.ctrl.reference(t),
            ReferenceMode::External => self.ext_ref,
        }
    }

    /// Evaluates [M13] at (t, inputs, weights) into `out`.
    pub(super) fn evaluate(&mut self) -> Result<(), ModelError> {
        let r = self.reference_at(self.t);
        let c = self.ctrl.constraints(self.t);
        self.reference = r;
        match self
            .ctrl
            .evaluate(self.t, &r, &c, &self.meas, &self.weights)
        {
            Ok(o) => {
                self.out = o;
                self.ok = true;
                // 1.2 command saturation: note when |u| first sat at its limit
                let saturated = o.u_unsat.abs() >= self.ctrl.u_max;
                if !saturated {
                    self.sat_since = f64::NAN;
                } else if self.sat_since.is_nan() {
                    self.sat_since = self.t;
                }
                Ok(())
            }
            Err(e) => {
                // fail safe: close the valve and flag the violation
                self.out.u = 0.0;
                self.out.ka = [c.ka[0][0], c.ka[1][0], c.ka[2][0]];
                self.out.kb = [c.kb[0][0], c.kb[1][0], c.kb[2][0]];
                self.ok = false;
                Err(e)
            }
        }
    }

    /// A barrier crossing with what the measurement inputs did (model.md 5): frozen since
    /// `meas_since` when they did not change at the current communication point `t` (and
    /// are not `changed` since it).
    fn in_context(&self, t: f64, changed: bool, e: ModelError) -> ModelError {
        match e {
            ModelError::BarrierViolated { t: tb, i, z, ka } => ModelError::ControllerBarrier {
                t: tb,
                i,
                z,
                ka,
                inputs: if !changed && self.meas_since < t {
                    MeasuredInputs::Frozen {
                        since: self.meas_since,
                    }
                } else {
                    MeasuredInputs::Sampled {
                        h: self.h_last,
                        saturation: self.saturation(),
                    }
                },
            },
            e => e,
        }
    }

    /// The command's saturation up to now (None when the last evaluation was inside the
    /// limits), with the measured load pressure and the supply pressure of g ([M13]).
    fn saturation(&self) -> Option<Saturation> {
        if self.sat_since.is_nan() {
            return None;
        }
        Some(Saturation {
            since: self.sat_since,
            u: self.out.u_unsat.signum() * self.ctrl.u_max,
            pl: self.meas.pl,
            ps: match self.ctrl.g {
                GMode::Pressure { ps, .. } => ps,
                GMode::Constant(_) => f64::NAN,
            },
        })
    }

    /// Moves the inputs along their polynomials from the step's start `t` to the model's
    /// time (nothing when they are held).
    fn advance_inputs(&mut self, t: f64) {
        if self.input_rates.is_zero() {
            return;
        }
        let done = self.t - t;
        let (m, r) = inputs_along(&self.meas, &self.ext_ref, &self.input_rates, done);
        for i in 0..InputPolynomials::MAX_INPUTS {
            self.input_rates.advance(i, 0.0, done);
        }
        self.meas = m;
        self.ext_ref = r;
    }

    /// Notes whether the measurement inputs changed at communication point t.
    pub(super) fn note_inputs(&mut self, t: f64) {
        if self.meas != self.prev_meas {
            self.prev_meas = self.meas;
            self.meas_since = t;
        }
    }

    fn integrate(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        let plan = SubSteps::new(h, self.step);
        let n = plan.count();
        let mut sys = HeldMeasurement {
            ctrl: &self.ctrl,
            meas: self.meas,
            ext_ref: self.ext_ref,
            u: self.out.u,
            rates: (!self.input_rates.is_zero()).then_some((self.input_rates, t)),
        };
        for k in 0..n {
            let (tk, dt) = plan.step(t, k);
            // RK4 changes the weights only after all four stages succeeded (no 6 KB copy)
            self.rk.step(&mut sys, tk, &mut self.weights, dt)?;
            self.ctrl.apply_w3_floor(&mut self.weights);
            self.t = if k + 1 == n { t + h } else { tk + dt };
        }
        Ok(())
    }
}

struct HeldMeasurement<'a> {
    ctrl: &'a ControllerParams,
    meas: Measurement,
    ext_ref: Reference,
    u: f64,
    /// The input derivatives and the step's start time, if any is nonzero (else held).
    rates: Option<(InputPolynomials, f64)>,
}

/// The inputs (measurement, external reference) at `s = t - t_k` after a step's start,
/// moved along their polynomials from their values at t_k.
#[inline]
fn inputs_along(
    meas: &Measurement,
    ext_ref: &Reference,
    rates: &InputPolynomials,
    s: f64,
) -> (Measurement, Reference) {
    let m = Measurement {
        x1: rates.value(0, meas.x1, s),
        x2: rates.value(1, meas.x2, s),
        x3: rates.value(2, meas.x3, s),
        pl: rates.value(3, meas.pl, s),
    };
    let mut r = *ext_ref;
    for (k, y) in r.yd.iter_mut().enumerate() {
        *y = rates.value(4 + k, *y, s);
    }
    (m, r)
}

impl OdeSystem<Weights> for HeldMeasurement<'_> {
    #[inline]
    fn rhs(&mut self, t: f64, w: &Weights, dw: &mut Weights) -> Result<(), ModelError> {
        let (meas, ext_ref) = match &self.rates {
            None => (self.meas, self.ext_ref),
            Some((rates, t0)) => inputs_along(&self.meas, &self.ext_ref, rates, t - t0),
        };
        let r: Reference = match self.ctrl.reference {
            ReferenceMode::Builtin => self.ctrl.reference(t),
            ReferenceMode::External => ext_ref,
        };
        let c: Constraints = self.ctrl.constraints(t);
        dw.n = w.n;
        self.ctrl.weight_rhs(t, &r, &c, &meas, self.u, w, dw)
    }
}

const X: &str = "x_meas";
const V: &str = "v_meas";
const A: &str = "a_meas";
const P: &str = "PL_meas";
const R0: &str = "yd";
const R1: &str = "yd_d";
const R2: &str = "yd_dd";
const R3: &str = "yd_ddd";
const DEP_Z1: Dependencies = Dependencies::On(&[X, R0]);
const DEP_ALPHA1: Dependencies = Dependencies::On(&[X, R0, R1]);
const DEP_Z2: Dependencies = Dependencies::On(&[X, V, R0, R1]);
const DEP_ALPHA2: Dependencies = Dependencies::On(&[X, V, R0, R1, R2]);
const DEP_Z3: Dependencies = Dependencies::On(&[X, V, A, R0, R1, R2]);
const DEP_U: Dependencies = Dependencies::On(&[X, V, A, P, R0, R1, R2, R3]);
const DEP_NET: Dependencies = Dependencies::On(&[X, V, A]);
const NO: Dependencies = Dependencies::None;

/// The measurements (x1, x2, x3, PL) and the external reference with its derivatives.
fn inputs() -> Vec<Variable<TvblfController>> {
    use rows::input;
    type M = TvblfController;
    vec![
        input(
            X,
            "Measured position x1 [M10]",
            Some("m"),
            |s: &M| s.meas.x1,
            |s, v| s.meas.x1 = v,
        )
        .display("mm"),
        input(
            V,
            "Measured velocity x2 [M11]",
            Some("m/s"),
            |s: &M| s.meas.x2,
            |s, v| s.meas.x2 = v,
        )
        .display("mm/s"),
        input(
            A,
            "Measured acceleration x3 [M12] (accelerometer, or (A PL - b x2)/m from pressures)",
            Some("m/s2"),
            |s: &M| s.meas.x3,
            |s, v| s.meas.x3 = v,
        ),
        input(
            P,
            "Measured load pressure PL, used in g of [M13]",
            Some("Pa"),
            |s: &M| s.meas.pl,
            |s, v| s.meas.pl = v,
        )
        .display("bar"),
        input(
            R0,
            "External reference yd (used when reference.external) [M10]",
            Some("m"),
            |s: &M| s.ext_ref.yd[0],
            |s, v| s.ext_ref.yd[0] = v,
        )
        .display("mm"),
        input(
            R1,
            "External reference derivative yd' [M10]",
            Some("m/s"),
            |s: &M| s.ext_ref.yd[1],
            |s, v| s.ext_ref.yd[1] = v,
        ),
        input(
            R2,
            "External reference derivative yd'' (3.1)",
            Some("m/s2"),
            |s: &M| s.ext_ref.yd[2],
            |s, v| s.ext_ref.yd[2] = v,
        ),
        input(
            R3,
            "External reference derivative yd''' (3.1)",
            Some("m/s3"),
            |s: &M| s.ext_ref.yd[3],
            |s, v| s.ext_ref.yd[3] = v,
        ),
    ]
}

/// The command and the backstepping errors z1..z3.
fn error_outputs() -> Vec<Variable<TvblfController>> {
    use rows::output;
    type M = TvblfController;
    vec![
        output(
            "u",
            "Valve command u [M13] (0 while a constraint is violated)",
            Some("V"),
            DEP_U,
            |s: &M| s.out.u,
        ),
        output(
            "z1",
            "Tracking error z1 = x1 - yd [M10]",
            Some("m"),
            DEP_Z1,
            |s: &M| s.out.z[0],
        )
        .display("mm"),
        output(
            "z2",
            "Error z2 = x2 - alpha1 [M11]",
            Some("m/s"),
            DEP_Z2,
            |s: &M| s.out.z[1],
        ),
        output(
            "z3",
            "Error z3 = x3 - alpha2 [M12]",
            Some("m/s2"),
            DEP_Z3,
            |s: &M| s.out.z[2],
        ),
    ]
}

/// The error barriers k_a and the state constraints k_b.
fn constraint_outputs() -> Vec<Variable<TvblfController>> {
    use rows::output;
    type M = TvblfController;
    vec![
        output(
            "ka1",
            "Error barrier k_a1 = k_b1 - D1 [M9]",
            Some("m"),
            NO,
            |s: &M| s.out.ka[0],
        )
        .display("mm"),
        output(
            "ka2",
            "Error barrier k_a2 [M9]",
            Some("m/s"),
            NO,
            |s: &M| s.out.ka[1],
        ),
        output(
            "ka3",
            "Error barrier k_a3 [M9]",
            Some("m/s2"),
            NO,
            |s: &M| s.out.ka[2],
        ),
        output(
            "kb1",
            "State constraint k_b1 on |x1| [M8]",
            Some("m"),
            NO,
            |s: &M| s.out.kb[0],
        )
        .display("mm"),
        output(
            "kb2",
            "State constraint k_b2 on |x2| [M8]",
            Some("m/s"),
            NO,
            |s: &M| s.out.kb[1],
        ),
        output(
            "kb3",
            "State constraint k_b3 on |x3| [M8]",
            Some("m/s2"),
            NO,
            |s: &M| s.out.kb[2],
        ),
    ]
}

/// The virtual controls and the network estimates.
fn estimate_outputs() -> Vec<Variable<TvblfController>> {
    use rows::output;
    type M = TvblfController;
    vec![
        output(
            "alpha1",
            "Virtual control alpha1 [M10]",
            Some("m/s"),
            DEP_ALPHA1,
            |s: &M| s.out.alpha[0],
        ),
        output(
            "alpha2",
            "Virtual control alpha2 [M11]",
            Some("m/s2"),
            DEP_ALPHA2,
            |s: &M| s.out.alpha[1],
        ),
        output(
            "f1_hat",
            "Network estimate W1^T Phi1 of f1 [M6], [M13]",
            Some("1/s2"),
            DEP_NET,
            |s: &M| s.out.f_hat[0],
        ),
        output(
            "f2_hat",
            "Network estimate W2^T Phi2 of f2 [M6], [M13]",
            Some("m/s3"),
            DEP_NET,
            |s: &M| s.out.f_hat[1],
        ),
        output(
            "f3_hat",
            "Network estimate W3^T Phi3 of f3 [M6], [M13]",
            None,
            DEP_NET,
            |s: &M| s.out.f_hat[2],
        ),
    ]
}

/// How close the errors are to their barriers.
fn monitor_outputs() -> Vec<Variable<TvblfController>> {
    use rows::{bool_output, output};
    type M = TvblfController;
    vec![
        output(
            "barrier_usage",
            "max_i |z_i|/k_ai: below 1 while every error constraint holds (model.md 5)",
            None,
            DEP_Z3,
            |s: &M| s.out.barrier_usage,
        ),
        bool_output(
            "constraints_ok",
            "true while |z_i| < k_ai for i = 1..3 (model.md 5)",
            DEP_U,
            |s: &M| s.ok,
        ),
    ]
}

/// The variable table in value-reference order: inputs, outputs, the controller parameters,
/// the pressure-based g, the solver step.
fn table() -> Vec<Variable<TvblfController>> {
    type M = TvblfController;
    let mut v = inputs();
    v.extend(error_outputs());
    v.extend(constraint_outputs());
    v.extend(estimate_outputs());
    v.extend(monitor_outputs());
    v.extend(rows::controller_rows::<M>(["m", "m/s", "m/s2"]));
    v.extend(rows::g_pressure_rows::<M>());
    v.push(rows::solver_step(
        "Internal fixed RK4 step of the weight integration",
        |s: &M| s.step,
        |s, v| s.step = v,
    ));
    v
}

static TABLE: OnceLock<Vec<Variable<TvblfController>>> = OnceLock::new();

impl Model for TvblfController {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "TvblfController",
        model_name: "TvblfController",
        description: "Adaptive RBF neural-network backstepping controller with time-varying \
                      barrier Lyapunov functions for a hydraulic servo (model.md sections 2-3)",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 50.0,
            step_size: 1e-4,
            tolerance: None,
        },
        documentation_html: super::docs::TVBLF_CONTROLLER,
    };

    fn variables() -> &'static [Variable<Self>] {
        TABLE.get_or_init(table)
    }

    fn validate(&self) -> Result<(), ModelError> {
        self.ctrl.validate()?;
        require(
            self.step > 0.0 && self.step.is_finite(),
            "solver.step",
            self.step,
            "0 < solver.step < inf",
        )
    }

    fn exit_initialization(&mut self, t0: f64) -> StepResult {
        Model::validate(self)?;
        self.t = t0;
        self.weights = self.ctrl.initial_weights();
        let r = self.reference_at(t0);
        let c = self.ctrl.constraints(t0);
        self.ctrl.check_feasible(t0, &r, &c, &self.meas)?;
        self.prev_meas = self.meas;
        self.meas_since = t0;
        self.h_last = 0.0;
        self.sat_since = f64::NAN;
        self.evaluate()?;
        Ok(None)
    }

    fn calculate_values(&mut self) -> StepResult {
        let was_ok = self.ok;
        let t = self.t;
        // a network configuration set before initialization (net.grid*, net.gaussian) with
        // weights still sized for the previous one: the start weights of the new one
        // (3.2, 3.3), as exit_initialization will set them
        let nodes = self.ctrl.net.nodes();
        if self.weights.n != nodes && (1..=crate::controller::MAX_NODES).contains(&nodes) {
            self.weights = self.ctrl.initial_weights();
        }
        match self.evaluate() {
            Ok(()) => Ok(None),
            Err(e) if was_ok => {
                // the inputs were just set: changed ones are a sampled loop's new values
                let changed = self.meas != self.prev_meas;
                Ok(Some(ModelWarning::Controller(
                    self.in_context(t, changed, e),
                )))
            }
            Err(_) => Ok(None),
        }
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepResult {
        self.note_inputs(t);
        self.h_last = h;
        // u from the inputs at the step's start (they may have changed since the last Get)
        let r = self
            .evaluate()
            .and_then(|()| self.integrate(t, h))
            .and_then(|()| {
                self.advance_inputs(t);
                self.evaluate()
            });
        match r {
            Ok(()) => Ok(None),
            Err(e) => Err(self.in_context(t, false, e)),
        }
    }

    fn solver_step(&self) -> Option<f64> {
        Some(self.step)
    }

    fn last_consistent_time(&self) -> f64 {
        self.t
    }

    const INPUT_DERIVATIVE_ORDER: u32 = 2;
    /// u' (and the first derivative of every Real output), exact: the law [M13] and its
    /// chain differentiated along time, the inputs' set derivatives and the weights' rates
    /// [M14], by dual numbers (`super::tangents::controller_output_rates`).
    const OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    fn output_derivative(&self, row: usize, order: u32) -> Result<f64, DerivativeError> {
        if order != 1 {
            return Err(DerivativeError::NotAvailable(
                "only first derivatives are available",
            ));
        }
        let v = Self::variables()
            .get(row)
            .ok_or(DerivativeError::NotAvailable("not an output of this model"))?;
        let crate::variables::Access::Real { get, .. } = v.access else {
            return Err(DerivativeError::NotAvailable("not a Real output"));
        };
        let rates =
            crate::model::OutputRates::output_rates(self).map_err(DerivativeError::Model)?;
        Ok(get(&rates))
    }

    // rows 0..8 of the table are the inputs x_meas, v_meas, a_meas, PL_meas, yd .. yd_ddd, in the order of `input_rates`
    const INTERPOLATED_INPUTS: usize = 8;
    fn input_polynomials(&mut self) -> Option<&mut InputPolynomials> {
        Some(&mut self.input_rates)
    }
}

#[cfg(test)]
mod tests;
