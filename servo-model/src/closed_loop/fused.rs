//! The fused RK4 step of the closed loop (see the module documentation of
//! [`super`]): the shared stage constants, the scratch space and the step itself.

use super::time_cache::TimeCache;
use super::{zero_state, ClosedLoop, LoopState};
use crate::controller::{
    BasisKind, ChainTime, ControlOutput, ControllerParams, HeldG, LawTime, NodeVec, Reference,
    RkStage, TauCoeffs, TauConsts, Weights,
};

use crate::model::ModelError;
use crate::ode::OdeSystem;
use crate::plant::dynamics::Valve;
use crate::plant::{PlantCoeffs, PlantInputs, PlantState};
use crate::presets::Preset;

/// What the stages of a fused step share: the plant and controller constants and the held
/// command with what depends on it alone (the valve quantities, the constants of g).
pub(super) struct Held<'a> {
    pub(super) k: &'a PlantCoeffs,
    pub(super) tc: &'a TauConsts,
    pub(super) u: f64,
    pub(super) d: f64,
    pub(super) valve: Option<Valve>,
    pub(super) g: HeldG,
}

impl Held<'_> {
    /// The plant's inputs of a stage: the held command and load, the stage's flow error.
    #[inline(always)]
    fn inputs(&self, w: f64) -> PlantInputs {
        PlantInputs {
            u: self.u,
            d: self.d,
            d_dot: 0.0,
            w,
        }
    }

    /// The first stage at (t0, x, W): the plant derivative into `dx` and the tau
    /// coefficients of [M14] with s3 from the evaluation of [M13] at the same point `out`
    /// (phi kept by it), or None where the checked path must take over.
    #[inline(always)]
    pub(super) fn first_stage(
        &self,
        t0: f64,
        x: &PlantState,
        w: f64,
        out: &ControlOutput,
        dx: &mut PlantState,
    ) -> Option<TauCoeffs> {
        let (k, u) = (self.k, self.u);
        let inp = self.inputs(w);
        // no finiteness test of the stage derivatives: a non-finite one makes the new state
        // non-finite (acc accumulates h/6, h/3 of each), which is tested at the step's end
        k.rhs_held_unchecked_finite(t0, x, self.valve, &inp, dx)
            .ok()?;
        let m = k.measure(x);
        let g = self.g.at(m.pl); // [M6] g with sgn(u) of the held command
        let s3 = FirstStage::from_output(out).s3;
        Some(ControllerParams::tau_coeffs_with(self.tc, m.x2, s3, g, u))
    }

    /// The stage quantities at a stage point (plant derivative into `dx`, the tau
    /// coefficients of [M14], phi unless `UNIT`) from the stage's time-only chain inputs
    /// `ct` and flow error `w`, or None where the checked path must take over.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn stage<const UNIT: bool>(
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
        let inp = self.inputs(w);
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
pub(super) struct Coupled<'a> {
    pub(super) p: &'a Preset,
    /// The plant's derived constants, built once per step.
    pub(super) k: &'a PlantCoeffs,
    pub(super) u: f64,
    pub(super) cache: &'a mut TimeCache,
    /// Start and half size of the step (RK4 asks for t0 + half at its midpoint stages).
    pub(super) t0: f64,
    pub(super) half: f64,
    /// Set when the controller has been evaluated at the step's start (t, x, W) (the first
    /// RK4 stage's point): that stage reuses the evaluation's chain instead of rebuilding it.
    pub(super) first: Option<FirstStage>,
    /// The cache slot of the midpoint sample, once the first midpoint stage has made it.
    pub(super) mid: Option<usize>,
}

/// What the adaptive law [M14] needs from the chain at the step's start, taken from the
/// evaluation of [M13] at the same point (bit-identical to rebuilding it).
#[derive(Clone, Copy)]
pub(super) struct FirstStage {
    /// s3 = z3/(k_a3^2 - z3^2) (3.3).
    pub(super) s3: f64,
}

impl FirstStage {
    /// From an evaluation at the stage's point: z3 and k_a3 as `Chain` computed them.
    #[inline]
    pub(super) fn from_output(out: &ControlOutput) -> Self {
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
pub(super) struct Fused {
    pub(super) acc: LoopState,
    pub(super) tmp: LoopState,
    pub(super) phi: NodeVec,
}

pub(super) fn fused_scratch() -> Fused {
    Fused {
        acc: zero_state(),
        tmp: zero_state(),
        phi: NodeVec::zeros(),
    }
}

impl ClosedLoop {
    /// The fused step: RK4 with the stage updates written straight into the accumulated
    /// new state `acc` and the next stage point `tmp` (no stored k_i), the adaptive law
    /// fused into the weight update, the first stage from the last evaluation (chain and
    /// phi), the stages written out one by one (the stage kind known at compile time) and
    /// the final evaluation of [M13] with its checks folded into one
    /// ([`ControllerParams::evaluate_fast`]). Changes nothing but scratch space (and the
    /// time cache, a memo) unless the whole step, with the evaluation at `t_end`, succeeds;
    /// returns whether it did. Needs the plant constants refreshed (`refresh_coeffs`).
    #[inline]
    pub(super) fn fused_step(&mut self, h: f64, t_end: f64) -> bool {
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
    pub(super) fn fused_step_with<const UNIT: bool, const ONE: bool>(
        &mut self,
        h: f64,
        t_end: f64,
    ) -> bool {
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
        let ctl = &p.controller;
        let n = base.w.active();
        if !fused_applies::<ONE>(ctl, *evaluated, n) {
            return false;
        }
        let tc = ctl.tau_consts();
        let held = Held {
            k: &memo.k,
            tc: &tc,
            u: out.u,
            d: p.d,
            valve: memo.k.held_valve(out.u),
            g: ctl.held_g(out.u >= 0.0),
        };
        let Some(s) = fused_stages::<UNIT, ONE>(&held, p, base, fused, cache, out, *t, h) else {
            return false;
        };
        // [M13] at (t_end, new state): t_end is t + h within the cache's tolerance (it is
        // the slot the cache finds for t_end; otherwise the checked path takes the step)
        if t_end != s.tl && cache.find(t_end) != Some(s.kl) {
            return false;
        }
        let Fused { acc, phi, .. } = fused;
        let m = memo.k.measure(&s.ax);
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
            ctl.f_hat_one(phi_s[0], &s.aw)
        } else {
            ctl.f_hat_from_phi(phi_s, &acc.w)
        };
        if !ctl.evaluate_fast(&s.lt, &m, f, out) {
            return false;
        }
        base.x = s.ax;
        commit_weights::<ONE>(&mut base.w, &acc.w, &s.aw, n);
        *t = t_end;
        *measured = m;
        let ct = &s.lt.ct;
        *reference = Reference {
            yd: [ct.yd[0], ct.yd[1], ct.yd[2], s.lt.tt.yd3],
        };
        true
    }
}

/// Whether the fused step applies: an evaluation at the step's start to take the first
/// stage from, no weight-norm bound (the checked path projects), the configuration's node
/// count, and `ONE` only for one node.
#[inline(always)]
fn fused_applies<const ONE: bool>(ctl: &ControllerParams, evaluated: bool, n: usize) -> bool {
    evaluated
        && !ctl.w_norm_max.iter().any(|m| m.is_finite())
        && ctl.net.nodes() == n
        && n != 0
        && !(ONE && n != 1)
}

/// What the four stages of a fused step leave for the evaluation at its end: the new plant
/// state, the new weights when `ONE` (else in the scratch `acc`), the cache slot and time
/// of t + h and the law's time-only inputs there.
struct Stages {
    ax: PlantState,
    aw: [f64; 3],
    kl: usize,
    tl: f64,
    lt: LawTime,
}

/// RK4 (ode.rs): the accumulated new state `ax += wa k` and the next stage point
/// `tx = x + wt k` from a stage derivative `k`.
#[inline(always)]
fn rk_accumulate(
    ax: &mut PlantState,
    tx: &mut PlantState,
    x: &PlantState,
    k: &PlantState,
    wa: f64,
    wt: f64,
) {
    for i in 0..5 {
        ax[i] += wa * k[i];
        tx[i] = x[i] + wt * k[i];
    }
}

/// The four RK4 stages of a fused step from (t0, `base`), the stage updates written straight
/// into the new state and the next stage point, and the adaptive law fused into the weight
/// update; None where the checked path must take over.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn fused_stages<const UNIT: bool, const ONE: bool>(
    held: &Held,
    p: &Preset,
    base: &LoopState,
    fused: &mut Fused,
    cache: &mut TimeCache,
    out: &ControlOutput,
    t0: f64,
    h: f64,
) -> Option<Stages> {
    let ctl = &p.controller;
    let n = base.w.active();
    let Fused { acc, tmp, phi } = fused;
    let half = 0.5 * h;
    let (h6, h3) = (h / 6.0, h / 3.0);
    let mut dx = PlantState::zeros();
    // the plant parts of base, acc and tmp in locals (registers, no aliasing with the
    // weights in memory)
    let bx = base.x;
    let mut ax = bx;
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
    let c = held.first_stage(t0, &bx, w0, out, &mut dx)?;
    rk_accumulate(&mut ax, &mut tx, &bx, &dx, h6, half); // RK4: x + h/6 k1; x + h/2 k1
    if !weight_stage!(RkStage::First, c, h6, half) {
        return None;
    }

    // k2 and k3 at t + h/2: the chain's time-only inputs from the phases at t advanced
    // by h/2, as `TimeCache::insert_mid` computes them (not stored: the rest of the
    // sample is for [M13] only)
    let tm = t0 + half;
    let ph = ph0.advanced(&cache.half_step(half, p));
    let ct = ctl.chain_time_from(&ph);
    let wm = p.w_amp * (ph.s1 + 2.0); // model.md 4.1/4.2: w(t) = w_amp (sin t + 2), as in TimeSample::fill
    let c = held.stage::<UNIT>(ctl, tm, &ct, wm, &tx, &mut dx, phi)?;
    rk_accumulate(&mut ax, &mut tx, &bx, &dx, h3, half); // RK4: + h/3 k2; x + h/2 k2
    if !weight_stage!(RkStage::Mid, c, h3, half) {
        return None;
    }
    let c = held.stage::<UNIT>(ctl, tm, &ct, wm, &tx, &mut dx, phi)?;
    rk_accumulate(&mut ax, &mut tx, &bx, &dx, h3, h); // RK4: + h/3 k3; x + h k3
    if !weight_stage!(RkStage::Mid, c, h3, h) {
        return None;
    }

    // k4 at t + h: the phases there (new sin/cos/exp calls), and from them only what
    // the stage and the law [M13] read of the reference and constraints (the rest of
    // the sample is for the checked path, which computes it when it needs it)
    let (phl, wl) = (cache.slots[kl].ph, cache.slots[kl].w);
    let lt = ctl.law_time_from(&phl);
    let c = held.stage::<UNIT>(ctl, tl, &lt.ct, wl, &tx, &mut dx, phi)?;
    for i in 0..5 {
        ax[i] += h6 * dx[i]; // RK4: + h/6 k4
    }
    if !weight_stage!(RkStage::Last, c, h6, 0.0) {
        return None;
    }
    ax.iter()
        .all(|v| v.is_finite())
        .then_some(Stages { ax, aw, kl, tl, lt })
}

/// The new weights into the state: from the locals when `ONE`, else from the scratch `acc`
/// (its active nodes).
#[inline(always)]
fn commit_weights<const ONE: bool>(w: &mut Weights, acc: &Weights, aw: &[f64; 3], n: usize) {
    if ONE {
        w.n = 1;
        for (wi, &a) in w.w.iter_mut().zip(aw) {
            wi[0] = a;
        }
    } else if n == 1 {
        w.n = 1;
        for i in 0..3 {
            w.w[i][0] = acc.w[i][0];
        }
    } else {
        w.copy_active_from(acc);
    }
}
