//! Plant and controller coupled in one fixed-step RK4 integration (model.md 3.3).
//!
//! One solver step from t_k of size h:
//! 1. the controller evaluates [M13] at (t_k, x_k, W_k): u_k, with the barrier check of
//!    model.md 5 (the evaluation made at the end of the previous step is reused);
//! 2. u_k is held over the step (zero-order hold) while RK4 integrates the plant
//!    ([M4]/[M5]/[M6]) and the weights ([M14]) together; at each stage the adaptive law
//!    sees the stage's z3, k_a3 and g with the held u_k;
//! 3. after the step W3 is floored at m_f3 (model.md 3.3) and the controller is evaluated at
//!    (t_{k+1}, x_{k+1}, W_{k+1}) for the outputs and the next step.
//!
//! Time is t_k = t_start + k h within an interval ([`SubSteps`]), never an accumulated sum.

use crate::controller::{Constraints, ControlOutput, Measurement, Reference, Weights};
use crate::model::{finite, ModelError, ModelWarning, StepResult};
use crate::ode::{OdeState, OdeSystem, Rk4, SubSteps};
use crate::plant::{PlantInputs, PlantOutputs, PlantParams, PlantState, WarningLatch};
use crate::presets::Preset;
use serde::{Deserialize, Serialize};

/// The closed loop's integrated state: plant states and network weights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoopState {
    pub x: PlantState,
    pub w: Weights,
}

impl OdeState for LoopState {
    #[inline]
    fn set_axpy(&mut self, base: &Self, a: f64, d: &Self) {
        self.x.set_axpy(&base.x, a, &d.x);
        self.w.set_axpy(&base.w, a, &d.w);
    }
    #[inline]
    fn add_scaled(&mut self, a: f64, d: &Self) {
        self.x.add_scaled(a, &d.x);
        self.w.add_scaled(a, &d.w);
    }
}

/// Time-dependent signals at one instant: reference, constraints and flow error w(t).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
struct TimeSample {
    t: f64,
    r: Reference,
    c: Constraints,
    w: f64,
}

/// A two-slot memo of [`TimeSample`]s: RK4 asks for t, t + h/2 (twice) and t + h, and the
/// next step starts where this one ended, so two slots remove most transcendental calls.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
struct TimeCache {
    slots: [TimeSample; 2],
    valid: [bool; 2],
    next: usize,
}

impl TimeCache {
    #[inline]
    fn get(&mut self, t: f64, p: &Preset) -> TimeSample {
        for k in 0..2 {
            if self.valid[k] && self.slots[k].t == t {
                return self.slots[k];
            }
        }
        let s = TimeSample {
            t,
            r: p.controller.reference(t),
            c: p.controller.constraints(t),
            // model.md 4.1/4.2: w(t) = w_amp (sin t + 2)
            w: p.w_amp * (t.sin() + 2.0),
        };
        let k = self.next;
        self.slots[k] = s;
        self.valid[k] = true;
        self.next = 1 - k;
        s
    }
}

/// The coupled RHS for one step: the command is held.
struct Coupled<'a> {
    p: &'a Preset,
    u: f64,
    cache: &'a mut TimeCache,
}

impl OdeSystem<LoopState> for Coupled<'_> {
    #[inline]
    fn rhs(&mut self, t: f64, s: &LoopState, ds: &mut LoopState) -> Result<(), ModelError> {
        let ts = self.cache.get(t, self.p);
        let inp = PlantInputs {
            u: self.u,
            d: self.p.d,
            d_dot: 0.0,
            w: ts.w,
        };
        self.p.plant.rhs(t, &s.x, &inp, &mut ds.x)?;
        let m = self.p.plant.measure(&s.x);
        ds.w.n = s.w.n;
        self.p
            .controller
            .weight_rhs(t, &ts.r, &ts.c, &m, self.u, &s.w, &mut ds.w)
    }
}

/// The closed loop: a preset, its state, and the last controller evaluation.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ClosedLoop {
    pub preset: Preset,
    pub state: LoopState,
    /// Time of `state` [s].
    pub t: f64,
    /// Controller evaluation at (t, state): the command applied over the next step.
    pub out: ControlOutput,
    /// Reference at t (for outputs).
    pub reference: Reference,
    latch: WarningLatch,
    cache: TimeCache,
    #[serde(skip, default = "scratch")]
    rk: Rk4<LoopState>,
}

fn zero_state() -> LoopState {
    LoopState {
        x: PlantState::zeros(),
        w: Weights {
            n: 1,
            w: [crate::controller::NodeVec::zeros(); 3],
        },
    }
}

fn scratch() -> Rk4<LoopState> {
    Rk4::new(&zero_state())
}

/// What `servo-sim` and the FMU outputs report at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Sample {
    pub t: f64,
    pub yd: f64,
    /// x1, x2, x3 as the controller measures them.
    pub x: [f64; 3],
    pub z: [f64; 3],
    pub ka: [f64; 3],
    pub kb: [f64; 3],
    pub u: f64,
    /// W_i (the weight, or its Euclidean norm for multi-node networks).
    pub w: [f64; 3],
    pub plant: PlantOutputs,
}

impl ClosedLoop {
    /// Validates the preset, sets the initial state at `t0` and checks feasibility
    /// (model.md 2: |z_i(0)| < k_ai(0), k_ai(0) > 0).
    pub fn new(preset: Preset, t0: f64) -> Result<Self, ModelError> {
        preset.plant.validate()?;
        preset.controller.validate()?;
        let mut me = Self::unchecked(preset, t0);
        let ts = me.cache.get(t0, &me.preset);
        let m = me.measure();
        me.preset.controller.check_feasible(t0, &ts.r, &ts.c, &m)?;
        me.evaluate()?;
        Ok(me)
    }

    /// The initial state at `t0` without validation or feasibility check (for start values
    /// before initialization); the controller outputs are evaluated if possible.
    pub fn unchecked(preset: Preset, t0: f64) -> Self {
        let p = &preset.plant;
        let x = p.initial_state(preset.x0, preset.v0, preset.p1_0, preset.p2_0);
        let w = preset.controller.initial_weights();
        let mut me = ClosedLoop {
            preset,
            state: LoopState { x, w },
            t: t0,
            out: ControlOutput::default(),
            reference: Reference::default(),
            latch: WarningLatch::default(),
            cache: TimeCache::default(),
            rk: scratch(),
        };
        let _ = me.evaluate();
        me
    }

    /// The controller's measurement of the current plant state.
    #[inline]
    pub fn measure(&self) -> Measurement {
        self.preset.plant.measure(&self.state.x)
    }

    /// Plant inputs at the current time with the current command.
    pub fn plant_inputs(&self) -> PlantInputs {
        PlantInputs {
            u: self.out.u,
            d: self.preset.d,
            d_dot: 0.0,
            w: self.preset.w_amp * (self.t.sin() + 2.0),
        }
    }

    /// Evaluates the control law at (t, state) and stores it in `out`.
    fn evaluate(&mut self) -> Result<(), ModelError> {
        let ts = self.cache.get(self.t, &self.preset);
        let m = self.measure();
        self.out = self
            .preset
            .controller
            .evaluate(self.t, &ts.r, &ts.c, &m, &self.state.w)?;
        self.reference = ts.r;
        Ok(())
    }

    /// One solver step of size `h` from `self.t`, ending at `t_end` (passed so that times
    /// are computed as start + k h by the caller). On error the state is unchanged.
    pub fn step_to(&mut self, h: f64, t_end: f64) -> StepResult {
        let t = self.t;
        let mut next = self.state.clone();
        {
            let mut sys = Coupled {
                p: &self.preset,
                u: self.out.u,
                cache: &mut self.cache,
            };
            self.rk.step(&mut sys, t, &mut next, h)?;
        }
        self.preset.controller.apply_w3_floor(&mut next.w);
        for i in 0..next.x.len() {
            finite(t_end, "plant state", next.x[i])?;
        }
        let saved = std::mem::replace(&mut self.state, next);
        let saved_t = self.t;
        self.t = t_end;
        if let Err(e) = self.evaluate() {
            // keep the last consistent point: the state before this step
            self.state = saved;
            self.t = saved_t;
            return Err(e);
        }
        Ok(self
            .preset
            .plant
            .check_state(t_end, &self.state.x, &mut self.latch))
    }

    /// Advances by `h` with solver steps of `preset.step` (an integer number plus a shorter
    /// last one). Returns the first warning raised, if any. On error the loop stays at the
    /// last successful solver step (`self.t`).
    pub fn advance(&mut self, h: f64) -> StepResult {
        let plan = SubSteps::new(h, self.preset.step);
        let t0 = self.t;
        let n = plan.count();
        let mut warning = None;
        for k in 0..n {
            let (_, dt) = plan.step(t0, k);
            let t_end = if k + 1 == n {
                t0 + h
            } else {
                t0 + (k + 1) as f64 * plan.dt
            };
            if let Some(w) = self.step_to(dt, t_end)? {
                warning.get_or_insert(w);
            }
        }
        Ok(warning)
    }

    /// The current values in the paper's symbols.
    pub fn sample(&self) -> Sample {
        let m = self.measure();
        let n = self.state.w.n;
        let w = |i: usize| -> f64 {
            if n == 1 {
                self.state.w.w[i][0]
            } else {
                self.state.w.w[i].rows(0, n).norm()
            }
        };
        Sample {
            t: self.t,
            yd: self.reference.yd[0],
            x: [m.x1, m.x2, m.x3],
            z: self.out.z,
            ka: self.out.ka,
            kb: self.out.kb,
            u: self.out.u,
            w: [w(0), w(1), w(2)],
            plant: self
                .preset
                .plant
                .outputs(&self.state.x, &self.plant_inputs()),
        }
    }

    /// The plant parameters.
    pub fn plant(&self) -> &PlantParams {
        &self.preset.plant
    }
}
