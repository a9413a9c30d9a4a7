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

use crate::controller::{
    BasisKind, ChainTime, Constraints, ControlOutput, ControllerParams, HeldG, Measurement,
    NodeVec, PhaseStep, Phases, Reference, RkStage, TauCoeffs, TauConsts, Weights,
};
use crate::dual::Real;
use crate::model::{finite, ModelError, StepResult};
use crate::ode::{OdeState, OdeSystem, Rk4, SubSteps};
use crate::plant::dynamics::Valve;
use crate::plant::{PlantCoeffs, PlantInputs, PlantOutputs, PlantParams, PlantState, WarningLatch};
use crate::presets::Preset;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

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

/// Time-dependent signals at one instant: the phases, the flow error w(t), and (once
/// `full`) the reference and constraints computed from the phases.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
struct TimeSample {
    t: f64,
    ph: Phases,
    /// Valid when `full` (functions of `ph` alone: the fused step, which needs only their
    /// parts, leaves them out).
    r: Reference,
    c: Constraints,
    w: f64,
    /// `r` and `c` belong to `ph` (not serialised: a restored sample computes them again,
    /// with the same values).
    #[serde(skip)]
    full: bool,
}

impl TimeSample {
    /// The phases and w(t) at t (r and c not yet).
    #[inline(always)]
    fn set(&mut self, t: f64, ph: Phases, p: &Preset) {
        self.t = t;
        self.ph = ph;
        self.w = p.w_amp * (ph.s1 + 2.0); // model.md 4.1/4.2: w(t) = w_amp (sin t + 2)
        self.full = false;
    }

    /// [`TimeSample::set`] with the phases at t computed in place (no copy through a
    /// temporary).
    #[inline(always)]
    fn set_at(&mut self, t: f64, p: &Preset) {
        self.ph = p.controller.phases(t);
        self.t = t;
        self.w = p.w_amp * (self.ph.s1 + 2.0); // model.md 4.1/4.2: w(t) = w_amp (sin t + 2)
        self.full = false;
    }

    /// The reference and constraints from the phases, if not yet computed.
    #[inline]
    fn fill(&mut self, p: &Preset) {
        if !self.full {
            self.fill_from_phases(p);
        }
    }

    #[inline(never)]
    fn fill_from_phases(&mut self, p: &Preset) {
        let ph = self.ph;
        self.r = p.controller.reference_from(&ph);
        p.controller.constraints_into(&ph, &mut self.c); // in place: no 312-byte copy
        self.full = true;
    }
}

/// A two-slot memo of [`TimeSample`]s: RK4 asks for t, t + h/2 (twice) and t + h, and the
/// next step starts where this one ended, so two slots remove most transcendental calls.
/// The midpoint t + h/2 is computed from the phases at t advanced by h/2 (angle addition),
/// so that a step needs new transcendental calls only at t + h (and the atan of [M7]).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
struct TimeCache {
    slots: [TimeSample; 2],
    valid: [bool; 2],
    next: usize,
    /// The phases of the half step h/2 (rebuilt when h changes).
    #[serde(skip)]
    half: Option<PhaseStep>,
}

impl TimeCache {
    /// The slot holding t, if any: RK4's last stage t + h and the step's end t0 + (k+1) h
    /// differ by an ulp or so: treat them as one instant (1e-15 relative is far below any
    /// effect on the loop).
    #[inline(always)]
    fn find(&self, t: f64) -> Option<usize> {
        let tol = 4.0 * f64::EPSILON * t.abs().max(1.0);
        let hit = |k: usize| self.valid[k] & ((self.slots[k].t - t).abs() <= tol);
        if hit(0) {
            Some(0)
        } else if hit(1) {
            Some(1)
        } else {
            None
        }
    }

    /// Inserts the phases at t (and w(t)) into the older slot and returns its index.
    #[inline]
    fn insert(&mut self, t: f64, ph: Phases, p: &Preset) -> usize {
        let k = self.take_slot();
        self.slots[k].set(t, ph, p);
        k
    }

    /// [`TimeCache::insert`] of the phases at t, computed in the slot.
    #[inline(always)]
    fn insert_at(&mut self, t: f64, p: &Preset) -> usize {
        let k = self.take_slot();
        self.slots[k].set_at(t, p);
        k
    }

    /// The older slot's index, marked valid and the newer one (its sample is set next).
    #[inline(always)]
    fn take_slot(&mut self) -> usize {
        // `& 1`: a deserialized state cannot point outside the two slots
        let k = self.next & 1;
        self.valid[k] = true;
        self.next = 1 - k;
        k
    }

    /// The slot of t (found, or made with the phases at t), with its phases and w(t) only.
    #[inline(always)]
    fn get_phases(&mut self, t: f64, p: &Preset) -> usize {
        match self.find(t) {
            Some(k) => k,
            None => self.insert_at(t, p),
        }
    }

    /// The full sample in slot `k` (the reference and constraints computed if not yet).
    #[inline]
    fn full(&mut self, k: usize, p: &Preset) -> &TimeSample {
        let s = &mut self.slots[k & 1];
        s.fill(p);
        s
    }

    /// The full sample at t.
    #[inline]
    fn get(&mut self, t: f64, p: &Preset) -> &TimeSample {
        let k = self.get_phases(t, p);
        self.full(k, p)
    }

    /// Inserts the sample at the midpoint `t0 + half` of a step from `t0` and returns its
    /// slot: from the phases at t0 (which the step's first stage has just looked up)
    /// advanced by `half`, whatever the cache holds near t0 + half (the fused step computes
    /// the midpoint so, without a lookup).
    #[inline(always)]
    fn insert_mid(&mut self, t0: f64, half: f64, p: &Preset) -> usize {
        let t = t0 + half;
        let ph = match self.find(t0) {
            Some(k) => {
                let st = self.half_step(half, p);
                self.slots[k].ph.advanced(&st)
            }
            None => p.controller.phases(t),
        };
        self.insert(t, ph, p)
    }

    /// The phases of the half step `half` (kept while `half` stays the same).
    #[inline(always)]
    fn half_step(&mut self, half: f64, p: &Preset) -> PhaseStep {
        match self.half {
            Some(st) if st.dt == half => st,
            _ => {
                let st = p.controller.phase_step(half);
                self.half = Some(st);
                st
            }
        }
    }
}

/// What the stages of a fused step share: the plant and controller constants and the held
/// command with what depends on it alone (the valve quantities, the constants of g).
struct Held<'a> {
    k: &'a PlantCoeffs,
    tc: &'a TauConsts,
    u: f64,
    d: f64,
    valve: Option<Valve>,
    g: HeldG,
}

impl Held<'_> {
    /// The stage quantities at a stage point (plant derivative into `dx`, the tau
    /// coefficients of [M14], phi unless `UNIT`) from the stage's time-only chain inputs
    /// `ct` and flow error `w`, or None where the checked path must take over.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn stage<const UNIT: bool>(
        &self,
        ctl: &ControllerParams,
        ts: f64,
        ct: &ChainTime,
        w: f64,
        x: &PlantState,
        dx: &mut PlantState,
        phi: &mut NodeVec,
    ) -> Option<TauCoeffs> {
        let (k, u) = (self.k, self.u);
        let inp = PlantInputs {
            u,
            d: self.d,
            d_dot: 0.0,
            w,
        };
        // the new state's finiteness test covers the derivative's (see fused_step)
        // (the measurement's PL finite, see rhs_held_measured)
        let m = k.rhs_held_measured(ts, x, self.valve, &inp, dx).ok()?;
        let s3 = ControllerParams::stage_s3(ct, &m)?;
        let g = self.g.at(m.pl); // [M6] g with sgn(u) of the held command
        if !UNIT {
            let phi_w = phi.as_mut_slice();
            ctl.net.for_each_phi(&m, |j, v| phi_w[j] = v);
        }
        Some(ControllerParams::tau_coeffs_with(self.tc, m.x2, s3, g, u))
    }
}

/// The coupled RHS for one step: the command is held.
struct Coupled<'a> {
    p: &'a Preset,
    /// The plant's derived constants, built once per step.
    k: &'a PlantCoeffs,
    u: f64,
    cache: &'a mut TimeCache,
    /// Start and half size of the step (RK4 asks for t0 + half at its midpoint stages).
    t0: f64,
    half: f64,
    /// Set when the controller has been evaluated at the step's start (t, x, W) (the first
    /// RK4 stage's point): that stage reuses the evaluation's chain instead of rebuilding it.
    first: Option<FirstStage>,
    /// The cache slot of the midpoint sample, once the first midpoint stage has made it.
    mid: Option<usize>,
}

/// What the adaptive law [M14] needs from the chain at the step's start, taken from the
/// evaluation of [M13] at the same point (bit-identical to rebuilding it).
#[derive(Clone, Copy)]
struct FirstStage {
    /// s3 = z3/(k_a3^2 - z3^2) (3.3).
    s3: f64,
}

impl FirstStage {
    /// From an evaluation at the stage's point: z3 and k_a3 as `Chain` computed them.
    #[inline]
    fn from_output(out: &ControlOutput) -> Self {
        let z3 = out.z[2];
        let ka3 = out.ka[2];
        FirstStage {
            s3: z3 / ((ka3 - z3) * (ka3 + z3)), // 3.3: s3 = z3/(k_a3^2 - z3^2), as in Chain
        }
    }
}

impl OdeSystem<LoopState> for Coupled<'_> {
    #[inline]
    fn rhs(&mut self, t: f64, s: &LoopState, ds: &mut LoopState) -> Result<(), ModelError> {
        let p = self.p;
        let ts = if t == self.t0 + self.half {
            let j = match self.mid {
                Some(j) => j,
                None => {
                    let j = self.cache.insert_mid(self.t0, self.half, p);
                    self.mid = Some(j);
                    j
                }
            };
            self.cache.full(j, p)
        } else {
            self.cache.get(t, p)
        };
        let inp = PlantInputs {
            u: self.u,
            d: p.d,
            d_dot: 0.0,
            w: ts.w,
        };
        self.k.rhs(t, &s.x, &inp, &mut ds.x)?;
        let m = self.k.measure(&s.x);
        match self.first.take() {
            Some(f) => p
                .controller
                .weight_rhs_evaluated(t, f.s3, &m, self.u, &s.w, &mut ds.w),
            None => {
                ds.w.n = s.w.n;
                p.controller
                    .weight_rhs(t, &ts.r, &ts.c, &m, self.u, &s.w, &mut ds.w)
            }
        }
    }
}

/// Scratch space of the fused step ([`ClosedLoop::step_to`]): the new state as RK4
/// accumulates it, the stage point, and the basis values phi (after an evaluation: at
/// (t, state), for the next step's first stage).
#[derive(Debug, Clone)]
struct Fused {
    acc: LoopState,
    tmp: LoopState,
    phi: NodeVec,
}

fn fused_scratch() -> Fused {
    Fused {
        acc: zero_state(),
        tmp: zero_state(),
        phi: NodeVec::zeros(),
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

    /// The fused step: RK4 with the stage updates written straight into the accumulated
    /// new state `acc` and the next stage point `tmp` (no stored k_i), the adaptive law
    /// fused into the weight update, the first stage from the last evaluation (chain and
    /// phi), the stages written out one by one (the stage kind known at compile time) and
    /// the final evaluation of [M13] with its checks folded into one
    /// ([`ControllerParams::evaluate_fast`]). Changes nothing but scratch space (and the
    /// time cache, a memo) unless the whole step, with the evaluation at `t_end`, succeeds;
    /// returns whether it did. Needs the plant constants refreshed (`refresh_coeffs`).
    #[inline]
    fn fused_step(&mut self, h: f64, t_end: f64) -> bool {
        if self.preset.controller.net.kind == BasisKind::Constant {
            self.fused_step_with::<true, true>(h, t_end)
        } else if self.state.w.n == 1 {
            self.fused_step_with::<false, true>(h, t_end)
        } else {
            self.fused_step_with::<false, false>(h, t_end)
        }
    }

    /// [`Self::fused_step`]; `UNIT`: the constant basis (phi = 1, one node); `ONE`: one
    /// node (the weights of a step in locals instead of the scratch states).
    #[inline(always)]
    fn fused_step_with<const UNIT: bool, const ONE: bool>(&mut self, h: f64, t_end: f64) -> bool {
        let ClosedLoop {
            preset: p,
            state: base,
            t,
            out,
            reference,
            cache,
            evaluated,
            measured,
            fused,
            coeffs,
            ..
        } = self;
        let Some(memo) = coeffs.as_ref() else {
            return false;
        };
        let k = &memo.k;
        let ctl = &p.controller;
        let n = base.w.active();
        if !*evaluated
            || ctl.w_norm_max.iter().any(|m| m.is_finite())
            || ctl.net.nodes() != n
            || n == 0
            || (ONE && n != 1)
        {
            return false;
        }
        let Fused { acc, tmp, phi } = fused;
        let t0 = *t;
        let u = out.u;
        let half = 0.5 * h;
        let (h6, h3) = (h / 6.0, h / 3.0);
        let tc = ctl.tau_consts();
        let held = Held {
            k,
            tc: &tc,
            u,
            d: p.d,
            valve: k.held_valve(u),
            g: ctl.held_g(u >= 0.0),
        };
        let mut dx = PlantState::zeros();
        // the plant parts of base, acc and tmp in locals (registers, no aliasing with the
        // weights in memory)
        let bx = base.x;
        let mut ax = PlantState::zeros();
        let mut tx = PlantState::zeros();

        // ONE: the weights of base, tmp and acc (one node per network) in locals
        let bw = [base.w.w[0][0], base.w.w[1][0], base.w.w[2][0]];
        let mut tw = [0.0_f64; 3];
        let mut aw = [0.0_f64; 3];
        // one RK4 stage of the weights (adaptive law fused in)
        macro_rules! weight_stage {
            ($stage:expr, $c:expr, $bk:expr, $ck:expr) => {
                if ONE {
                    // the constant basis: phi = 1 (3.2), whatever the buffer holds
                    let p1 = if UNIT { 1.0 } else { phi.as_slice()[0] };
                    ctl.fused_weight_stage_one($stage, &$c, p1, &bw, &mut tw, &mut aw, $bk, $ck)
                } else {
                    let phi_s = &phi.as_slice()[..n];
                    ctl.fused_weight_stage(
                        $stage, &$c, UNIT, phi_s, &base.w, &mut tmp.w, &mut acc.w, $bk, $ck,
                    )
                }
            };
        }

        // k1 at (t, x, W): s3 from the evaluation there, phi kept by it
        let s0 = &cache.slots[cache.get_phases(t0, p)];
        let (w0, ph0) = (s0.w, s0.ph);
        // the phases at t + h (new sin/cos/exp calls) now, while few values are live (the
        // cache's order of lookups is that of the stages: t, then t + h; the sample at t is
        // read before, a new slot may take its place)
        let tl = t0 + h;
        let kl = cache.get_phases(tl, p);
        let inp = PlantInputs {
            u,
            d: p.d,
            d_dot: 0.0,
            w: w0,
        };
        // no finiteness test of the stage derivatives: a non-finite one makes the new state
        // non-finite (acc accumulates h/6, h/3 of each), which is tested below
        if k.rhs_held_unchecked_finite(t0, &bx, held.valve, &inp, &mut dx)
            .is_err()
        {
            return false;
        }
        let m = k.measure(&bx);
        let g = held.g.at(m.pl); // [M6] g with sgn(u) of the held command
        let s3 = FirstStage::from_output(out).s3;
        let c = ControllerParams::tau_coeffs_with(&tc, m.x2, s3, g, u);
        for i in 0..5 {
            ax[i] = bx[i] + h6 * dx[i]; // RK4: x + h/6 k1
            tx[i] = bx[i] + half * dx[i]; // RK4: x + h/2 k1
        }
        if !weight_stage!(RkStage::First, c, h6, half) {
            return false;
        }

        // k2 and k3 at t + h/2: the chain's time-only inputs from the phases at t advanced
        // by h/2, as `TimeCache::insert_mid` computes them (not stored: the rest of the
        // sample is for [M13] only)
        let tm = t0 + half;
        let ph = ph0.advanced(&cache.half_step(half, p));
        let ct = ctl.chain_time_from(&ph);
        let wm = p.w_amp * (ph.s1 + 2.0); // model.md 4.1/4.2: w(t) = w_amp (sin t + 2), as in TimeSample::fill
        let Some(c) = held.stage::<UNIT>(ctl, tm, &ct, wm, &tx, &mut dx, phi) else {
            return false;
        };
        for i in 0..5 {
            ax[i] += h3 * dx[i]; // RK4: + h/3 k2
            tx[i] = bx[i] + half * dx[i]; // RK4: x + h/2 k2
        }
        if !weight_stage!(RkStage::Mid, c, h3, half) {
            return false;
        }
        let Some(c) = held.stage::<UNIT>(ctl, tm, &ct, wm, &tx, &mut dx, phi) else {
            return false;
        };
        for i in 0..5 {
            ax[i] += h3 * dx[i]; // RK4: + h/3 k3
            tx[i] = bx[i] + h * dx[i]; // RK4: x + h k3
        }
        if !weight_stage!(RkStage::Mid, c, h3, h) {
            return false;
        }

        // k4 at t + h: the phases there (new sin/cos/exp calls), and from them only what
        // the stage and the law [M13] read of the reference and constraints (the rest of
        // the sample is for the checked path, which computes it when it needs it)
        let (phl, wl) = (cache.slots[kl].ph, cache.slots[kl].w);
        let lt = ctl.law_time_from(&phl);
        let Some(c) = held.stage::<UNIT>(ctl, tl, &lt.ct, wl, &tx, &mut dx, phi) else {
            return false;
        };
        for i in 0..5 {
            ax[i] += h6 * dx[i]; // RK4: + h/6 k4
        }
        if !weight_stage!(RkStage::Last, c, h6, 0.0) {
            return false;
        }
        if !ax.iter().all(|v| v.is_finite()) {
            return false;
        }

        // [M13] at (t_end, new state): t_end is t + h within the cache's tolerance (it is
        // the slot the cache finds for t_end; otherwise the checked path takes the step)
        if t_end != tl && cache.find(t_end) != Some(kl) {
            return false;
        }
        let m = k.measure(&ax);
        if !UNIT {
            let phi_w = phi.as_mut_slice();
            ctl.net.for_each_phi(&m, |j, v| phi_w[j] = v);
        }
        // the constant basis: phi = 1 (3.2), whatever the buffer holds
        let phi_s = if UNIT {
            &[1.0][..]
        } else {
            &phi.as_slice()[..n]
        };
        // (the weights' node count is n, the configuration's: tested before the first stage)
        let f = if ONE {
            ctl.f_hat_one(phi_s[0], &aw)
        } else {
            ctl.f_hat_from_phi(phi_s, &acc.w)
        };
        if !ctl.evaluate_fast(&lt, &m, f, out) {
            return false;
        }
        base.x = ax;
        if ONE {
            base.w.n = 1;
            for (wi, &a) in base.w.w.iter_mut().zip(&aw) {
                wi[0] = a;
            }
        } else if n == 1 {
            base.w.n = 1;
            for i in 0..3 {
                base.w.w[i][0] = acc.w.w[i][0];
            }
        } else {
            base.w.copy_active_from(&acc.w);
        }
        *t = t_end;
        *measured = m;
        let ct = &lt.ct;
        *reference = Reference {
            yd: [ct.yd[0], ct.yd[1], ct.yd[2], lt.tt.yd3],
        };
        true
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    fn cases() -> Vec<Preset> {
        let mut g = presets::physical();
        g.controller.net = presets::gaussian_network(27, &g);
        vec![presets::paper(), presets::physical(), g]
    }

    /// The fused step and the checked step (generic RK4 over `Coupled`) compute the same
    /// values, bit for bit.
    #[test]
    fn fused_and_checked_steps_agree() {
        for p in cases() {
            let mut a = ClosedLoop::new(p, 0.0).unwrap();
            let mut b = a.clone();
            for k in 0..3000 {
                let t_end = (k + 1) as f64 * p.step;
                a.refresh_coeffs();
                assert!(a.fused_step(p.step, t_end), "fused path gave up at {k}");
                let kb = b.preset.plant.coeffs();
                b.checked_step(&kb, p.step, t_end).unwrap();
                assert_eq!(a.t, b.t);
                assert_eq!(a.state, b.state, "step {k}");
                assert_eq!(a.out, b.out, "step {k}");
                assert_eq!(a.reference, b.reference);
            }
        }
    }

    /// The memo's comparison leaves out `stroke`, the only parameter the plant constants
    /// are not built from; every other parameter changes them.
    #[test]
    fn plant_constants_do_not_depend_on_the_stroke() {
        let p = presets::physical().plant;
        let q = PlantParams { stroke: 0.37, ..p };
        assert_eq!(p.coeffs(), q.coeffs());
        assert!(!same_params(&p, &PlantParams { pr: 1.0, ..p }));
        assert!(!same_params(
            &p,
            &PlantParams {
                length_scale: 2.0,
                ..p
            }
        ));
        assert!(!same_params(
            &p,
            &PlantParams {
                variant: crate::plant::PlantVariant::Lumped,
                ..p
            }
        ));
        assert!(same_params(&p, &q));
    }

    /// The plant constants are a memo: a parameter changed between steps (the preset is
    /// public) takes effect at the next step, as with constants built afresh.
    #[test]
    fn plant_parameter_change_between_steps_takes_effect() {
        let p = presets::physical();
        let mut a = ClosedLoop::new(p, 0.0).unwrap();
        for k in 0..100 {
            a.step_to(p.step, (k + 1) as f64 * p.step).unwrap();
        }
        let mut b = a.clone();
        a.preset.plant.bv *= 0.8;
        b.preset.plant.bv *= 0.8;
        for k in 100..300 {
            let t_end = (k + 1) as f64 * p.step;
            a.step_to(p.step, t_end).unwrap();
            let kb = b.preset.plant.coeffs();
            b.checked_step(&kb, p.step, t_end).unwrap();
            assert_eq!(a.state, b.state, "step {k}");
            assert_eq!(a.out, b.out, "step {k}");
            assert_eq!(a.sample(), b.sample(), "step {k}");
        }
    }

    /// Adaptation gains so large that tau overflows (the fused one-node update has no test
    /// of tau of its own, the new weights cover it): step by step the same states, outputs
    /// and errors as a loop that only takes the checked path.
    #[test]
    fn overflowing_adaptation_matches_the_checked_path() {
        for (theta, sigma) in [(1e300, 0.0), (1e290, 1e20), (1e308, 1.0)] {
            for mut p in [presets::paper(), presets::physical()] {
                p.controller.theta = [theta; 3];
                p.controller.sigma = [sigma; 3];
                let mut a = ClosedLoop::new(p, 0.0).unwrap();
                let mut b = a.clone();
                for k in 0..200 {
                    let t_end = (k + 1) as f64 * p.step;
                    let ra = a.step_to(p.step, t_end);
                    let kb = b.preset.plant.coeffs();
                    let rb = b.checked_step(&kb, p.step, t_end);
                    assert_eq!(a.state, b.state, "step {k}");
                    assert_eq!(a.out, b.out, "step {k}");
                    match (ra, rb) {
                        (Ok(_), Ok(())) => {}
                        (Err(ea), Err(eb)) => {
                            // (by their text: the value may be NaN)
                            assert_eq!(format!("{ea:?}"), format!("{eb:?}"));
                            break;
                        }
                        (ra, rb) => panic!("step {k}: {ra:?} vs {rb:?}"),
                    }
                }
            }
        }
    }

    /// A step that fails (the physical preset at 1e-3 s crosses a barrier, model.md 5)
    /// reports the checked path's error and keeps the state before the step, as a loop
    /// that only takes the checked path.
    #[test]
    fn failing_step_reports_the_checked_error() {
        let mut p = presets::physical();
        p.step = 1e-3;
        let mut a = ClosedLoop::new(p, 0.0).unwrap();
        let mut b = a.clone();
        for k in 0..50_000 {
            let t_end = (k + 1) as f64 * p.step;
            let ra = a.step_to(p.step, t_end);
            let kb = b.preset.plant.coeffs();
            let rb = b.checked_step(&kb, p.step, t_end);
            assert_eq!(a.state, b.state);
            assert_eq!(a.out, b.out);
            match (ra, rb) {
                (Ok(_), Ok(())) => {}
                (Err(ea), Err(eb)) => {
                    assert_eq!(ea, eb);
                    assert!(matches!(ea, ModelError::BarrierViolated { .. }), "{ea}");
                    return;
                }
                (ra, rb) => panic!("step {k}: {ra:?} vs {rb:?}"),
            }
        }
        panic!("the coarse step was expected to cross a barrier");
    }
}

#[cfg(test)]
mod corrupt_state_tests {
    use super::*;

    /// A deserialized state may carry any node count or cache index (found by fuzzing):
    /// reading outputs and stepping must stay in bounds and end in a status, not a panic.
    #[test]
    fn out_of_range_node_count_and_cache_index_cannot_panic() {
        let mut cl = ClosedLoop::new(crate::presets::physical(), 0.0).unwrap();
        cl.state.w.n = 100_000;
        cl.cache.next = 7;
        let s = cl.sample();
        assert!(s.w.iter().all(|w| w.is_finite()));
        let _ = cl.step_to(1e-4, 1e-4);
        cl.state.w.n = 0;
        let _ = cl.sample();
        let _ = cl.step_to(1e-4, 2e-4);
    }
}
