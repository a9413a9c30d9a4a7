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
//!
//! Cost (see benches/closed_loop.rs): a step normally runs fused — the RK4 stage updates
//! are written straight into the new state and the next stage point, the adaptive law is
//! fused into the weight update (one pass per network over the n active nodes), the first
//! stage reuses the last evaluation's chain and basis values — and falls back to the
//! checked, generic path ([`crate::ode::Rk4`] over the coupled right-hand side) for anything
//! unusual, which also reports every error. Both compute the same values in the same order
//! (unit tests below). The t-only signals come from a memo; the midpoint t + h/2 advances the phases
//! at t by angle addition, so new sin/cos/exp calls are needed only at t + h.

mod fused;
#[cfg(test)]
mod tests;
mod time_cache;

use crate::controller::{ControlOutput, Measurement, Reference, Weights};
use crate::dual::Real;
use crate::model::{finite, ModelError, StepResult};
use crate::ode::{OdeState, Rk4, SubSteps};
use crate::plant::{PlantCoeffs, PlantInputs, PlantOutputs, PlantParams, PlantState, WarningLatch};
use crate::presets::Preset;
use fused::{fused_scratch, Coupled, FirstStage, Fused};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use time_cache::TimeCache;

/// The closed loop's integrated state: plant states and network weights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoopState {
    pub x: PlantState,
    pub w: Weights,
}

impl LoopState {
    /// Copies the plant state and the active weights of `src`.
    #[inline]
    pub fn copy_active_from(&mut self, src: &Self) {
        self.x = src.x;
        self.w.copy_active_from(&src.w);
    }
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
    /// The state before the current step (restored if the step fails).
    #[serde(skip, default = "zero_state")]
    backup: LoopState,
    /// `out` is the successful evaluation at (t, state) (not serialised: a restored loop
    /// rebuilds the first stage's chain, with the same result).
    #[serde(skip)]
    evaluated: bool,
    /// The measurement of the state `out` was evaluated at (valid when `evaluated`).
    #[serde(skip)]
    measured: Measurement,
    #[serde(skip, default = "fused_scratch")]
    fused: Fused,
    /// The plant's derived constants and the parameters they belong to (rebuilt when
    /// `preset.plant` changes; not serialised).
    #[serde(skip)]
    coeffs: Option<CoeffsMemo>,
}

/// Whether two parameter sets derive the same [`PlantCoeffs`]: the same bits in every
/// field the constants are built from (so that they are the same, NaN included; `stroke`
/// is not one of them), in one branch-free comparison instead of fourteen.
#[inline(always)]
fn same_params(a: &PlantParams, b: &PlantParams) -> bool {
    // exhaustive: a new parameter field does not compile until it is compared here
    let f = |p: &PlantParams| {
        let PlantParams {
            variant,
            m,
            area,
            b,
            bv,
            ps,
            pr,
            v01,
            v02,
            cm,
            kf,
            u_max,
            tau_v,
            stroke: _, // read by check_state from the parameters, not by PlantCoeffs
            length_scale,
        } = *p;
        [
            m.to_bits(),
            area.to_bits(),
            b.to_bits(),
            bv.to_bits(),
            ps.to_bits(),
            pr.to_bits(),
            v01.to_bits(),
            v02.to_bits(),
            cm.to_bits(),
            kf.to_bits(),
            u_max.to_bits(),
            tau_v.to_bits(),
            length_scale.to_bits(),
            variant as u64,
        ]
    };
    let (fa, fb) = (f(a), f(b));
    // two lanes of bit differences (pairs of fields: 16-byte SSE2 operations), one test;
    // `black_box` keeps the OR of the differences from being split back into one compare
    // and branch per field
    let mut diff = [0u64; 2];
    for i in 0..fa.len() / 2 {
        diff[0] |= fa[2 * i] ^ fb[2 * i];
        diff[1] |= fa[2 * i + 1] ^ fb[2 * i + 1];
    }
    let diff = std::hint::black_box(diff);
    (diff[0] | diff[1]) == 0
}

/// [`PlantCoeffs`] with the [`PlantParams`] they were derived from.
#[derive(Debug, Clone, Copy)]
struct CoeffsMemo {
    of: PlantParams,
    k: PlantCoeffs,
}

pub(super) fn zero_state() -> LoopState {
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
/// (`T`: [`Real`], f64 or dual numbers for the tangents of the outputs.)
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Sample<T = f64> {
    pub t: f64,
    pub yd: T,
    /// x1, x2, x3 as the controller measures them.
    pub x: [T; 3],
    pub z: [T; 3],
    pub ka: [T; 3],
    pub kb: [T; 3],
    pub u: T,
    /// W_i (the weight, or its Euclidean norm for multi-node networks).
    pub w: [T; 3],
    pub plant: PlantOutputs<T>,
}

impl<T: Real> Sample<T> {
    /// The sample at plant state `x` with the weights (or norms) `w`, the control output
    /// `out` at them, the reference value `yd` and the load `d` (generic over [`Real`]; the
    /// outputs read u and d only: the flow error w, a sine of t, is left at 0).
    pub fn of(
        k: &PlantCoeffs,
        t: f64,
        yd: f64,
        x: &SVector<T, 5>,
        w: [T; 3],
        out: &ControlOutput<T>,
        d: T,
    ) -> Sample<T> {
        let m = k.measure(x);
        Sample {
            t,
            yd: T::c(yd),
            x: [m.x1, m.x2, m.x3],
            z: out.z,
            ka: out.ka,
            kb: out.kb,
            u: out.u,
            w,
            plant: k.outputs(
                x,
                &PlantInputs {
                    u: out.u,
                    d,
                    d_dot: T::c(0.0),
                    w: T::c(0.0),
                },
            ),
        }
    }
}

impl ClosedLoop {
    /// Validates the preset, sets the initial state at `t0` and checks feasibility
    /// (model.md 2: |z_i(0)| < k_ai(0), k_ai(0) > 0).
    pub fn new(preset: Preset, t0: f64) -> Result<Self, ModelError> {
        preset.plant.validate()?;
        preset.controller.validate()?;
        let mut me = Self::unchecked(preset, t0);
        let m = me.measure();
        let ts = me.cache.get(t0, &me.preset);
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
            backup: zero_state(),
            evaluated: false,
            measured: Measurement::default(),
            fused: fused_scratch(),
            coeffs: None,
        };
        let _ = me.evaluate();
        me
    }

    /// The controller's measurement of the current plant state.
    #[inline]
    pub fn measure(&self) -> Measurement {
        self.with_coeffs(|k| k.measure(&self.state.x))
    }

    /// The measurement of the state at which the control output `out` was evaluated (the
    /// last successful evaluation of [M13]: after `new` or a successful step, that of the
    /// current state, with the values of [`Self::measure`]), if there is one.
    #[inline]
    pub fn evaluated_measurement(&self) -> Option<Measurement> {
        self.evaluated.then_some(self.measured)
    }

    /// Calls `f` with the plant's derived constants: the memo if it belongs to the current
    /// parameters, else freshly built ones.
    #[inline]
    fn with_coeffs<R>(&self, f: impl FnOnce(&PlantCoeffs) -> R) -> R {
        match &self.coeffs {
            Some(m) if same_params(&m.of, &self.preset.plant) => f(&m.k),
            _ => f(&self.preset.plant.coeffs()),
        }
    }

    /// Makes the memo of the plant's derived constants belong to `preset.plant` (public: it
    /// may change between steps), so that a step does not rebuild them (4 divisions and a
    /// square root).
    #[inline]
    fn refresh_coeffs(&mut self) {
        if !matches!(&self.coeffs, Some(m) if same_params(&m.of, &self.preset.plant)) {
            self.rebuild_coeffs();
        }
    }

    /// A copy of the plant's derived constants (for the checked path).
    fn coeffs_copy(&self) -> PlantCoeffs {
        self.with_coeffs(|k| *k)
    }

    #[cold]
    #[inline(never)]
    fn rebuild_coeffs(&mut self) {
        let of = self.preset.plant;
        self.coeffs = Some(CoeffsMemo { of, k: of.coeffs() });
    }

    /// Plant inputs at the current time with the current command.
    pub fn plant_inputs(&self) -> PlantInputs {
        PlantInputs {
            u: self.out.u,
            d: self.preset.d,
            d_dot: 0.0,
            w: self.preset.w_amp * (crate::math::sin(self.t) + 2.0),
        }
    }

    /// Evaluates the control law at (t, state) and stores it in `out`.
    fn evaluate(&mut self) -> Result<(), ModelError> {
        self.refresh_coeffs();
        let k = self.coeffs_copy();
        self.evaluate_with(&k)
    }

    /// [`Self::evaluate`] with the plant's derived constants at hand.
    #[inline]
    fn evaluate_with(&mut self, k: &PlantCoeffs) -> Result<(), ModelError> {
        self.evaluated = false;
        let m = k.measure(&self.state.x);
        let ts = self.cache.get(self.t, &self.preset);
        let ctl = &self.preset.controller;
        // phi kept for the next step's first stage; f_hat as `evaluate` computes it
        let phi = &mut self.fused.phi;
        let phi = phi.as_mut_slice();
        ctl.net.for_each_phi(&m, |j, v| phi[j] = v);
        let f = ctl.f_hat_from_phi(phi, &self.state.w);
        self.out = ctl.evaluate_with_f_hat(self.t, &ts.r, &ts.c, &m, &self.state.w, f)?;
        self.reference = ts.r;
        self.measured = m;
        self.evaluated = true;
        Ok(())
    }

    /// One solver step of size `h` from `self.t`, ending at `t_end` (passed so that times
    /// are computed as start + k h by the caller). On error the state is unchanged.
    ///
    /// The step runs fused (RK4 stages and the adaptive law in one pass over the weights,
    /// the first stage's chain taken from the last evaluation) and, if anything on that
    /// path is not clearly fine (an error, a non-finite value, a norm projection), redoes
    /// the step on the checked path, which reports the error. Both compute the same
    /// values in the same order.
    pub fn step_to(&mut self, h: f64, t_end: f64) -> StepResult {
        // the preset is public and may change between steps: its constants are checked here
        self.refresh_coeffs();
        if !self.fused_step(h, t_end) {
            let k = self.coeffs_copy();
            self.checked_step(&k, h, t_end)?;
        }
        self.preset
            .plant
            .check_state_result(t_end, &self.state.x, &mut self.latch)
    }

    /// The checked step: generic RK4 over [`Coupled`], then the W3 floor, the finiteness
    /// check and the evaluation at `t_end`. On error the state is restored.
    fn checked_step(&mut self, k: &PlantCoeffs, h: f64, t_end: f64) -> Result<(), ModelError> {
        let t = self.t;
        self.backup.copy_active_from(&self.state);
        let mut sys = Coupled {
            p: &self.preset,
            k,
            u: self.out.u,
            cache: &mut self.cache,
            t0: t,
            half: 0.5 * h,
            first: self.evaluated.then(|| FirstStage::from_output(&self.out)),
            mid: None,
        };
        // RK4 changes the state only after all four stages succeeded
        self.rk.step(&mut sys, t, &mut self.state, h)?;
        self.preset.controller.apply_w3_floor(&mut self.state.w);
        let checked = self.check_finite(t_end).and_then(|()| {
            self.t = t_end;
            self.evaluate_with(k)
        });
        if let Err(e) = checked {
            // keep the last consistent point: the state before this step
            self.state.copy_active_from(&self.backup);
            self.t = t;
            let _ = self.evaluate_with(k);
            return Err(e);
        }
        Ok(())
    }

    fn check_finite(&self, t: f64) -> Result<(), ModelError> {
        for i in 0..self.state.x.len() {
            finite(t, "plant state", self.state.x[i])?;
        }
        let n = self.state.w.active();
        for (i, name) in ["W1", "W2", "W3"].into_iter().enumerate() {
            for j in 0..n {
                finite(t, name, self.state.w.w[i][j])?;
            }
        }
        Ok(())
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
        self.with_coeffs(|k| self.sample_with(k))
    }

    /// [`Self::sample`] with the plant's derived constants at hand.
    #[inline]
    fn sample_with(&self, k: &PlantCoeffs) -> Sample {
        let n = self.state.w.active();
        let w = |i: usize| -> f64 {
            if n == 1 {
                self.state.w.w[i][0]
            } else {
                self.state.w.w[i].rows(0, n).norm()
            }
        };
        Sample::of(
            k,
            self.t,
            self.reference.yd[0],
            &self.state.x,
            [w(0), w(1), w(2)],
            &self.out,
            self.preset.d,
        )
    }

    /// The plant parameters.
    pub fn plant(&self) -> &PlantParams {
        &self.preset.plant
    }
}
