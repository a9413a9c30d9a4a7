//! `HydraulicServo`: the plant alone (model.md section 1; fmus.md).
//!
//! Inputs u, F_load, Q_error are held over each communication step, or follow the
//! polynomials their derivatives set (`fmi2SetRealInputDerivatives`, [`InputPolynomials`]);
//! the outputs are computed at the end of the step from the state and the inputs there, so
//! no output depends directly on an input (ModelStructure: `dependencies=""` everywhere).
//! The output derivatives of x, v, a, P1, P2, PL are exact: the outputs differentiated along
//! the right-hand side and the inputs' set derivatives by dual numbers (`OutputRates`, implemented with
//! the pass `fmi2GetDirectionalDerivative` makes).
//!
//! The flow modelling error of [M4]/[M5] is w = w_amp (sin t + 2) + Q_error: the built-in
//! part (`disturbance.w_amp`, default the physical preset's, as in `ServoLoop`) follows the
//! time at every RK4 stage; the input `Q_error` is held and adds to it.

use super::rows::{self, HasPlant};
use crate::model::{
    finite, require, DefaultExperiment, DerivativeError, InputPolynomials, Model, ModelError,
    ModelInfo, ModelWarning, StepResult,
};
use crate::ode::{OdeSystem, Rk4, SubSteps};
use crate::plant::{PlantInputs, PlantOutputs, PlantParams, PlantState, WarningLatch};
use crate::variables::{Dependencies, Variable};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The plant FMU's model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct HydraulicServo {
    pub plant: PlantParams,
    /// Start values x, v, P1, P2.
    pub start: [f64; 4],
    /// Internal solver step [s].
    pub step: f64,
    pub inputs: PlantInputs,
    /// Time derivatives of the inputs u, F_load, Q_error (indices 0, 1, 2) applied over the
    /// next step (all 0: the inputs are held).
    pub input_rates: InputPolynomials,
    /// Amplitude of the built-in flow error w(t) = w_amp (sin t + 2) [m3/s] (model.md 4.2).
    pub w_amp: f64,
    pub state: PlantState,
    pub t: f64,
    pub out: PlantOutputs,
    latch: WarningLatch,
    /// Whether Initialization Mode was left (before: the outputs follow the start values
    /// and the inputs, the initial unknowns).
    initialized: bool,
    #[serde(skip, default = "scratch")]
    rk: Rk4<PlantState>,
}

fn scratch() -> Rk4<PlantState> {
    Rk4::new(&PlantState::zeros())
}

impl Default for HydraulicServo {
    fn default() -> Self {
        // the split pair's defaults (model.md 4.3)
        let p = crate::presets::physical_split();
        let mut me = HydraulicServo {
            plant: p.plant,
            start: [p.x0, p.v0, p.p1_0, p.p2_0],
            step: p.step,
            inputs: PlantInputs::default(),
            input_rates: InputPolynomials::default(),
            w_amp: p.w_amp,
            state: PlantState::zeros(),
            t: 0.0,
            out: PlantOutputs::default(),
            latch: WarningLatch::default(),
            initialized: false,
            rk: scratch(),
        };
        me.load_start_state();
        me
    }
}

impl HydraulicServo {
    /// Sets the state from the start parameters and recomputes the outputs.
    fn load_start_state(&mut self) {
        let [x, v, p1, p2] = self.start;
        self.state = self.plant.initial_state(x, v, p1, p2);
        self.out = self.plant.outputs(&self.state, &self.inputs);
    }

    /// Integrates [t, t + h] with the inputs held, in solver steps of `self.step`.
    fn integrate(&mut self, t: f64, h: f64) -> StepResult {
        let plan = SubSteps::new(h, self.step);
        let n = plan.count();
        let mut warning: Option<ModelWarning> = None;
        let mut sys = HeldInputs {
            p: &self.plant,
            inp: self.inputs,
            w_amp: self.w_amp,
            memo: (f64::NAN, 0.0),
            rates: (!self.input_rates.is_zero()).then_some((self.input_rates, t)),
        };
        for k in 0..n {
            let (tk, dt) = plan.step(t, k);
            let mut next = self.state;
            self.rk.step(&mut sys, tk, &mut next, dt)?;
            let t_end = if k + 1 == n { t + h } else { tk + dt };
            for i in 0..next.len() {
                finite(t_end, "plant state", next[i])?;
            }
            self.state = next;
            self.t = t_end;
            if let Some(w) = self.plant.check_state(t_end, &self.state, &mut self.latch) {
                warning.get_or_insert(w);
            }
        }
        Ok(warning)
    }
}

impl HasPlant for HydraulicServo {
    fn plant(&self) -> &PlantParams {
        &self.plant
    }
    fn plant_mut(&mut self) -> &mut PlantParams {
        &mut self.plant
    }
    fn plant_start(&self, i: usize) -> f64 {
        self.start[i]
    }
    fn set_plant_start(&mut self, i: usize, v: f64) {
        self.start[i] = v;
    }
}

/// The plant's inputs at `s = t - t_k` after a step's start t_k: the values `inp` set at
/// t_k moved along their polynomials (u, F_load, Q_error = indices 0, 1, 2 of `rates`),
/// d' the slope of F_load.
#[inline]
pub(super) fn inputs_along(inp: &PlantInputs, rates: &InputPolynomials, s: f64) -> PlantInputs {
    PlantInputs {
        u: rates.value(0, inp.u, s),
        d: rates.value(1, inp.d, s),
        d_dot: rates.slope(1, s),
        w: rates.value(2, inp.w, s),
    }
}

struct HeldInputs<'a> {
    p: &'a PlantParams,
    /// The inputs at the step's start.
    inp: PlantInputs,
    /// The input derivatives and the step's start time, if any is nonzero (else held).
    rates: Option<(InputPolynomials, f64)>,
    w_amp: f64,
    /// (t, w_amp (sin t + 2)) of the last stage: RK4's two midpoint stages, and a step's
    /// end and the next step's start, share their time.
    memo: (f64, f64),
}

impl OdeSystem<PlantState> for HeldInputs<'_> {
    #[inline]
    fn rhs(&mut self, t: f64, x: &PlantState, dx: &mut PlantState) -> Result<(), ModelError> {
        let mut inp = match &self.rates {
            None => self.inp,
            Some((rates, t0)) => inputs_along(&self.inp, rates, t - t0),
        };
        // model.md 4.2: w(t) = w_amp (sin t + 2), plus the held input Q_error
        if self.w_amp != 0.0 {
            if self.memo.0 != t {
                self.memo = (t, crate::presets::builtin_flow_error(self.w_amp, t));
            }
            inp.w += self.memo.1;
        }
        self.p.rhs(t, x, &inp, dx)
    }
}

const NO: Dependencies = Dependencies::None;

fn table() -> Vec<Variable<HydraulicServo>> {
    use rows::{input, output, param};
    type M = HydraulicServo;
    let mut v = vec![
        input(
            "u",
            "Valve command u (before saturation) [M2]",
            Some("V"),
            |s: &M| s.inputs.u,
            |s, v| s.inputs.u = v,
        ),
        input(
            "F_load",
            "External load force d on the rod, from a load model [M1]",
            Some("N"),
            |s: &M| s.inputs.d,
            |s, v| s.inputs.d = v,
        ),
        input(
            "Q_error",
            "Flow modelling error added to the built-in w_amp (sin t + 2) [M4], [M5]",
            Some("m3/s"),
            |s: &M| s.inputs.w,
            |s, v| s.inputs.w = v,
        )
        .display("L/min"),
        output("x", "Piston position x [M1]", Some("m"), NO, |s: &M| {
            s.out.x
        })
        .display("mm"),
        output(
            "v",
            "Piston velocity v = x' [M1]",
            Some("m/s"),
            NO,
            |s: &M| s.out.v,
        )
        .display("mm/s"),
        output(
            "a",
            "Piston acceleration a = (A PL - b v - d)/m [M1]",
            Some("m/s2"),
            NO,
            |s: &M| s.out.a,
        ),
        output(
            "P1",
            "Chamber 1 pressure P1 [M5] (lumped: (Ps + Pr + PL)/2)",
            Some("Pa"),
            NO,
            |s: &M| s.out.p1,
        )
        .display("bar"),
        output(
            "P2",
            "Chamber 2 pressure P2 [M5] (lumped: (Ps + Pr - PL)/2)",
            Some("Pa"),
            NO,
            |s: &M| s.out.p2,
        )
        .display("bar"),
        output(
            "PL",
            "Load pressure PL = P1 - P2 [M1], [M4]",
            Some("Pa"),
            NO,
            |s: &M| s.out.pl,
        )
        .display("bar"),
        output(
            "Q1",
            "Valve flow into chamber 1 [M2] (lumped: load flow Q [M3])",
            Some("m3/s"),
            NO,
            |s: &M| s.out.q1,
        )
        .display("L/min"),
        output(
            "Q2",
            "Valve flow out of chamber 2 [M2] (lumped: load flow Q [M3])",
            Some("m3/s"),
            NO,
            |s: &M| s.out.q2,
        )
        .display("L/min"),
    ];
    v.extend(rows::plant_rows::<M>());
    v.push(rows::solver_step(
        "Internal fixed RK4 step; communication steps are cut into steps of this size plus a shorter last one",
        |s: &M| s.step,
        |s, v| s.step = v,
    ));
    let w = rows::W_AMP_MAX_SI;
    v.push(
        param(
            "disturbance.w_amp",
            "Amplitude of the built-in flow modelling error w(t) = w_amp (sin t + 2) [M4], [M5] (model.md 4.2, as in ServoLoop); Q_error adds to it",
            Some("m3/s"),
            |s: &M| s.w_amp,
            |s, v| s.w_amp = v,
        )
        .range(-w, w),
    );
    v
}

static TABLE: OnceLock<Vec<Variable<HydraulicServo>>> = OnceLock::new();

impl Model for HydraulicServo {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "HydraulicServo",
        model_name: "HydraulicServo",
        description: "Valve-controlled double-rod hydraulic cylinder driving a load mass \
                      (two-chamber [M5] or lumped load-pressure [M4] model, model.md section 1)",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 50.0,
            step_size: 1e-4,
            tolerance: None,
        },
        documentation_html: super::docs::HYDRAULIC_SERVO,
    };

    fn variables() -> &'static [Variable<Self>] {
        TABLE.get_or_init(table)
    }

    fn validate(&self) -> Result<(), ModelError> {
        self.plant.validate()?;
        if self.plant.variant == crate::plant::PlantVariant::StateSpace {
            return Err(ModelError::InvalidParameter {
                name: "plant.variant",
                value: 2.0,
                requirement: "two-chamber or lumped",
            });
        }
        require(
            self.step > 0.0 && self.step.is_finite(),
            "solver.step",
            self.step,
            "0 < solver.step < inf",
        )?;
        let names = ["x_start", "v_start", "P1_start", "P2_start"];
        for (n, v) in names.iter().zip(self.start) {
            require(v.is_finite(), n, v, "a finite value")?;
        }
        require(
            self.start[0].abs() < self.plant.stroke,
            "x_start",
            self.start[0],
            "|x_start| < cylinder.stroke",
        )?;
        require(
            self.w_amp.is_finite(),
            "disturbance.w_amp",
            self.w_amp,
            "a finite value",
        )?;
        for i in 0..3 {
            let v = [self.inputs.u, self.inputs.d, self.inputs.w][i];
            require(
                v.is_finite(),
                ["u", "F_load", "Q_error"][i],
                v,
                "a finite value",
            )?;
        }
        Ok(())
    }

    fn exit_initialization(&mut self, t0: f64) -> StepResult {
        Model::validate(self)?;
        self.t = t0;
        self.load_start_state();
        self.initialized = true;
        Ok(self.plant.check_state(t0, &self.state, &mut self.latch))
    }

    fn calculate_values(&mut self) -> StepResult {
        // Initialization Mode: the initial unknowns follow the start values and inputs
        if !self.initialized {
            self.load_start_state();
        }
        Ok(None)
    }

    fn do_step(&mut self, t: f64, h: f64) -> StepResult {
        let result = self.integrate(t, h);
        if !self.input_rates.is_zero() {
            // the inputs move on along their polynomials to where the model stopped
            let done = self.t - t;
            let r = &mut self.input_rates;
            self.inputs.u = r.advance(0, self.inputs.u, done);
            self.inputs.d = r.advance(1, self.inputs.d, done);
            self.inputs.w = r.advance(2, self.inputs.w, done);
        }
        // outputs always describe the last consistent state, also after a failure
        self.out = self.plant.outputs(&self.state, &self.inputs);
        result
    }

    fn solver_step(&self) -> Option<f64> {
        Some(self.step)
    }

    fn last_consistent_time(&self) -> f64 {
        self.t
    }

    const INPUT_DERIVATIVE_ORDER: u32 = 2;
    const OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    // rows 0..3 of the table are the inputs u, F_load, Q_error, in the order of `input_rates`
    const INTERPOLATED_INPUTS: usize = 3;
    fn input_polynomials(&mut self) -> Option<&mut InputPolynomials> {
        Some(&mut self.input_rates)
    }

    fn output_derivative(&self, row: usize, order: u32) -> Result<f64, DerivativeError> {
        let name = Self::variables().get(row).map_or("", |v| v.meta.name);
        if order != 1 {
            return Err(DerivativeError::NotAvailable(
                "only first derivatives are available",
            ));
        }
        // the outputs [M1]-[M5] differentiated along dx/dt and the inputs' set derivatives
        // (one dual pass, `OutputRates` of the Model Exchange side)
        let rate = || -> Result<PlantOutputs, DerivativeError> {
            Ok(crate::model::OutputRates::output_rates(self)
                .map_err(DerivativeError::Model)?
                .out)
        };
        match name {
            "x" => Ok(rate()?.x),
            "v" => Ok(rate()?.v),
            "a" => Ok(rate()?.a),
            "P1" => Ok(rate()?.p1),
            "P2" => Ok(rate()?.p2),
            "PL" => Ok(rate()?.pl),
            "Q1" | "Q2" => Err(DerivativeError::NotAvailable(
                "the valve flows have no derivative here (the orifice law [M2] is not \
                 differentiable at a zero pressure drop); x, v, a, P1, P2 and PL have",
            )),
            _ => Err(DerivativeError::NotAvailable("not an output of this model")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closed_loop::ClosedLoop;
    use crate::controller::Measurement;
    use crate::fmus::TvblfController;

    /// Max |x_pair - x_loop| over 0..t_end: the split pair with its defaults under a
    /// Gauss-Seidel master at 1e-4 s (plant `w_amp` as given) against ServoLoop's coupling
    /// (`ClosedLoop`) of the same preset with the flow error on.
    fn pair_vs_loop(w_amp: f64, t_end: f64) -> f64 {
        let h = 1e-4;
        let (mut p, mut c) = (HydraulicServo::default(), TvblfController::default());
        p.w_amp = w_amp;
        p.exit_initialization(0.0).unwrap();
        c.exit_initialization(0.0).unwrap();
        let mut cl = ClosedLoop::new(crate::presets::physical_split(), 0.0).unwrap();
        let mut dev: f64 = 0.0;
        for k in 0..(t_end / h).round() as u64 {
            let t = k as f64 * h;
            c.meas = Measurement {
                x1: p.out.x,
                x2: p.out.v,
                x3: p.out.a,
                pl: p.out.pl,
            };
            c.calculate_values().unwrap();
            p.inputs.u = c.out.u;
            c.do_step(t, h).unwrap();
            p.do_step(t, h).unwrap();
            cl.step_to(h, t + h).unwrap();
            dev = dev.max((p.out.x - cl.sample().x[0]).abs());
        }
        dev
    }

    /// item 2 of issue 11: stepped finely, the split pair reproduces ServoLoop's coupling
    /// without any flow-error source, and that rests on the built-in flow error: without
    /// it the pair is visibly further away.
    #[test]
    #[cfg_attr(debug_assertions, ignore = "closed-loop run; use --release")]
    fn split_pair_reproduces_the_coupled_loop_with_its_built_in_flow_error() {
        let p = HydraulicServo::default();
        assert_eq!(p.w_amp, crate::presets::physical().w_amp);
        let ka1 = crate::presets::physical_split()
            .controller
            .constraints(0.0)
            .ka[0][0];
        let on = pair_vs_loop(p.w_amp, 5.0);
        let off = pair_vs_loop(0.0, 5.0);
        assert!(on < 0.01 * ka1, "deviation {on:e} against ka1 {ka1:e}");
        assert!(3.0 * on < off, "with w {on:e}, without {off:e}");
    }

    /// Q_error adds to the built-in flow error: the same constant extra flow changes the
    /// state with the built-in part on and off.
    #[test]
    fn q_error_adds_to_the_built_in_flow_error() {
        let run = |w_amp: f64, q: f64| {
            let mut p = HydraulicServo {
                w_amp,
                ..Default::default()
            };
            p.inputs.w = q;
            p.exit_initialization(0.0).unwrap();
            p.do_step(0.0, 1e-2).unwrap();
            p.state
        };
        let (none, builtin, input, both) = (
            run(0.0, 0.0),
            run(2e-7, 0.0),
            run(0.0, 3e-7),
            run(2e-7, 3e-7),
        );
        assert_eq!(none[0], 0.0);
        for s in [builtin, input, both] {
            assert!((s - none).norm() > 0.0);
        }
        // [M5] is linear in w at a given state: over a short step the effects add up to
        // second order
        let sum = (builtin - none) + (input - none);
        let d = both - none;
        assert!((d - sum).norm() < 1e-3 * d.norm(), "{d} vs {sum}");
    }
}

#[cfg(test)]
mod derivative_tests {
    use super::*;
    use crate::plant::PlantVariant;

    /// Input polynomials used below: u, F_load, Q_error with their first two derivatives at 0.
    const U: [f64; 3] = [0.05, 0.4, -1.5];
    const D: [f64; 3] = [5.0, 40.0, -60.0];
    const W: [f64; 3] = [1e-7, 2e-7, -3e-7];

    fn poly(c: [f64; 3], t: f64) -> f64 {
        c[0] + t * (c[1] + 0.5 * t * c[2])
    }

    fn started(variant: PlantVariant) -> HydraulicServo {
        let mut p = HydraulicServo::default();
        p.plant.variant = variant;
        p.inputs.u = U[0];
        p.inputs.d = D[0];
        p.inputs.w = W[0];
        p.exit_initialization(0.0).unwrap();
        p
    }

    fn set_rates(p: &mut HydraulicServo) {
        for (i, c) in [U, D, W].iter().enumerate() {
            for k in 1..=2 {
                p.set_input_derivative(i, k, c[k as usize]).unwrap();
            }
        }
    }

    /// Row of output `name`.
    fn row(name: &str) -> usize {
        HydraulicServo::variables()
            .iter()
            .position(|v| v.meta.name == name)
            .unwrap()
    }

    /// Max over the trajectory of |central difference - exact| / max |exact|, per output
    /// (x, v, a, P1, P2, PL), stepping 0..0.3 s at `h` (also the solver step) with
    /// polynomial inputs (u, F_load, Q_error all moving).
    fn fd_errors(variant: PlantVariant, h: f64) -> [f64; 6] {
        let names = ["x", "v", "a", "P1", "P2", "PL"];
        let mut p = started(variant);
        p.step = h;
        set_rates(&mut p);
        let n = (0.3 / h).round() as usize;
        let mut outs = Vec::with_capacity(n + 1);
        let mut ders = Vec::with_capacity(n + 1);
        for k in 0..=n {
            if k > 0 {
                p.do_step((k - 1) as f64 * h, h).unwrap();
            }
            let o = p.out;
            outs.push([o.x, o.v, o.a, o.p1, o.p2, o.pl]);
            let mut d = [0.0; 6];
            for (j, name) in names.iter().enumerate() {
                d[j] = p.output_derivative(row(name), 1).unwrap();
            }
            ders.push(d);
        }
        let mut rel = [0.0; 6];
        for (j, name) in names.iter().enumerate() {
            let scale = ders.iter().map(|d| d[j].abs()).fold(0.0, f64::max);
            assert!(scale > 0.0, "{variant:?} {name}' is identically 0");
            let mut worst: f64 = 0.0;
            for k in 1..n {
                let fd = (outs[k + 1][j] - outs[k - 1][j]) / (2.0 * h);
                worst = worst.max((fd - ders[k][j]).abs());
            }
            rel[j] = worst / scale;
        }
        rel
    }

    /// The exact output derivatives against central differences of the outputs along a
    /// trajectory with polynomial inputs, both plant variants: at h = 1e-4 s within 1e-4
    /// of each derivative's largest value (measured: <= 1.7e-5), and the difference
    /// shrinks like h^2 (the quotient's own error), not to a floor that a wrong term
    /// would leave: halving h divides it by more than 3.
    #[test]
    fn output_derivatives_match_central_differences_along_a_trajectory() {
        for variant in [PlantVariant::TwoChamber, PlantVariant::Lumped] {
            let coarse = fd_errors(variant, 1e-4);
            let fine = fd_errors(variant, 5e-5);
            for j in 0..6 {
                assert!(coarse[j] <= 1e-4, "{variant:?} output {j}: {:e}", coarse[j]);
                assert!(
                    fine[j] < coarse[j] / 3.0,
                    "{variant:?} output {j}: {:e} at h/2 vs {:e} at h",
                    fine[j],
                    coarse[j]
                );
            }
        }
    }

    /// The valve flows have no derivative (documented), and orders beyond 1 are refused.
    #[test]
    fn output_derivatives_that_do_not_exist_are_refused() {
        let p = started(PlantVariant::TwoChamber);
        for name in ["Q1", "Q2", "u", "load.m"] {
            assert!(
                matches!(
                    p.output_derivative(row(name), 1),
                    Err(DerivativeError::NotAvailable(_))
                ),
                "{name}"
            );
        }
        assert!(p.output_derivative(row("x"), 2).is_err());
        let mut q = p.clone();
        assert!(q.set_input_derivative(row("x"), 1, 1.0).is_err());
        assert!(q.set_input_derivative(0, 3, 1.0).is_err());
    }

    /// Interpolated inputs: steps of 0.05 s with the inputs' derivatives set once at t = 0
    /// reproduce the same polynomial inputs applied finely (held at the midpoint of
    /// steps of 1e-5 s, second-order accurate) to 1e-6 of each state's change over
    /// 0..0.5 s (measured: <= 9e-9), while holding the inputs over the same large steps
    /// misses by 1e-2 .. 0.4 of it.
    #[test]
    fn interpolated_inputs_at_large_steps_reproduce_fine_steps() {
        let t_end: f64 = 0.5;
        let fine = {
            let mut p = started(PlantVariant::TwoChamber);
            let h = 1e-5;
            for k in 0..(t_end / h).round() as usize {
                let t = k as f64 * h;
                let tm = t + 0.5 * h;
                p.inputs.u = poly(U, tm);
                p.inputs.d = poly(D, tm);
                p.inputs.w = poly(W, tm);
                p.do_step(t, h).unwrap();
            }
            p.state
        };
        let large = |interpolate: bool| {
            let mut p = started(PlantVariant::TwoChamber);
            if interpolate {
                set_rates(&mut p);
            }
            let h = 0.05;
            for k in 0..(t_end / h).round() as usize {
                let t = k as f64 * h;
                if !interpolate {
                    p.inputs.u = poly(U, t);
                    p.inputs.d = poly(D, t);
                    p.inputs.w = poly(W, t);
                }
                p.do_step(t, h).unwrap();
            }
            // the inputs moved along: at t_end they are the polynomials' values
            if interpolate {
                assert!((p.inputs.u - poly(U, t_end)).abs() < 1e-12);
                assert!((p.inputs.d - poly(D, t_end)).abs() < 1e-9);
            }
            p.state
        };
        let start = started(PlantVariant::TwoChamber).state;
        for i in 0..4 {
            let change = (fine[i] - start[i]).abs();
            let e_interp = (large(true)[i] - fine[i]).abs();
            let e_held = (large(false)[i] - fine[i]).abs();
            assert!(change > 0.0);
            assert!(
                e_interp <= 1e-6 * change,
                "state {i}: interpolated {e_interp:e}, change {change:e}"
            );
            assert!(
                e_held > 1e-3 * change,
                "state {i}: held {e_held:e} vs interpolated {e_interp:e}"
            );
        }
    }

    /// A serialized image with input derivatives set continues exactly as the original.
    #[test]
    fn serialized_state_keeps_the_input_derivatives() {
        let mut p = started(PlantVariant::TwoChamber);
        set_rates(&mut p);
        p.do_step(0.0, 0.01).unwrap();
        let mut image = Vec::new();
        crate::dyn_model::DynModel::serialize_into(&p, &mut image).unwrap();
        let mut q = HydraulicServo::default();
        crate::dyn_model::DynModel::deserialize_from(&mut q, &image).unwrap();
        assert_eq!(q.input_rates, p.input_rates);
        assert!(!q.input_rates.is_zero());
        p.do_step(0.01, 0.02).unwrap();
        q.do_step(0.01, 0.02).unwrap();
        assert_eq!(p.state, q.state);
        assert_eq!(p.inputs, q.inputs);
    }
}
