//! What a model reports: the errors that refuse a configuration or stop a run, the
//! warnings, and the parameter checks that name the variable ([`require`],
//! [`require_all`], [`finite`]). Every variant carries the numbers a user needs.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Why a model refused to initialise or to take a step. Every variant carries the numbers
/// a user needs to understand the failure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelError {
    /// A parameter is outside its physical bounds.
    InvalidParameter {
        name: &'static str,
        value: f64,
        requirement: &'static str,
    },
    /// Parameters each valid alone that break a relation together (e.g. supply.Pr <
    /// supply.Ps): every one of them is named with its value, since any of them may be
    /// the one that was set (`params[..count]`).
    InvalidCombination {
        /// The parameters' names, and their values in the same order (at most 4).
        names: &'static [&'static str],
        values: [f64; 4],
        requirement: &'static str,
    },
    /// A parameter is outside the range its variable declares (`min` / `max`).
    OutOfRange {
        name: &'static str,
        value: f64,
        min: Option<f64>,
        max: Option<f64>,
    },
    /// The controller cannot start: |z_i(0)| >= k_ai(0) or k_ai(0) <= 0 (model.md section 2, [M9]).
    InfeasibleStart { t: f64, i: usize, z: f64, ka: f64 },
    /// |z_i| reached its barrier k_ai at time t (model.md section 5), in a loop sampled at
    /// its own fixed solver step (ServoLoop, PaperExample, servo-sim, the core API).
    BarrierViolated { t: f64, i: usize, z: f64, ka: f64 },
    /// The controller FMU's |z_i| reached k_ai at time t (model.md section 5), with what its
    /// measurement inputs had done, so that the message can say what happened.
    ControllerBarrier {
        t: f64,
        i: usize,
        z: f64,
        ka: f64,
        inputs: MeasuredInputs,
    },
    /// Model Exchange: |z_i| reached its barrier k_ai at time t (model.md section 5) in the
    /// continuous-time loop (no solver step, no hold: the command follows the states).
    /// `frozen_since`: the controller FMU's measurement inputs have not changed since then
    /// (it runs without a plant); `None` for a loop or inputs that moved.
    MeBarrier {
        t: f64,
        i: usize,
        z: f64,
        ka: f64,
        plant: MePlant,
    },
    /// Model Exchange: a state constraint |x_i| < k_bi ([M8]) reached its bound at time t.
    StateConstraint {
        t: f64,
        i: usize,
        x: f64,
        kb: f64,
        plant: MePlant,
    },
    /// A computed quantity became NaN or infinite.
    NonFinite {
        t: f64,
        name: &'static str,
        value: f64,
    },
    /// A chamber volume reached zero (stroke limit; model.md 1.3).
    StrokeLimit { t: f64, chamber: usize, volume: f64 },
    /// The control law's denominator W3^T Phi3 g is not positive ([M13]).
    SingularControl { t: f64, denominator: f64 },
}

impl ModelError {
    /// Whether the error stops a running model at its last consistent point (a barrier
    /// crossing, a stroke end, a non-finite value, a singular control law: Discard in
    /// FMI 2.0, an event in FMI 3.0), rather than refusing a configuration (an invalid or
    /// out-of-range parameter, an infeasible start: Error).
    pub fn stops_the_model(&self) -> bool {
        !matches!(
            self,
            ModelError::InvalidParameter { .. }
                | ModelError::InvalidCombination { .. }
                | ModelError::OutOfRange { .. }
                | ModelError::InfeasibleStart { .. }
        )
    }
}

/// Where a Model Exchange constraint crossing's states came from (what its message says).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MePlant {
    /// A loop FMU: its own plant.
    Inside,
    /// The controller FMU: measurement inputs that moved.
    Measured,
    /// The controller FMU: measurement inputs unchanged since time `since` (no plant).
    Frozen { since: f64 },
}

impl MePlant {
    fn advice(&self, f: &mut fmt::Formatter<'_>, what: &str) -> fmt::Result {
        match *self {
            MePlant::Inside => write!(
                f,
                " (Model Exchange: the command follows the states continuously, so the \
                 closed loop itself reached {what}: the controller cannot keep it against \
                 this disturbance; widen the constraint, reduce the disturbance or \
                 load, or, if the importer's integrator stepped across it, give it a \
                 smaller step or tolerance; model.md 5)"
            ),
            MePlant::Measured => write!(
                f,
                " (Model Exchange: the measurement inputs x_meas, v_meas, a_meas, PL_meas \
                 reached {what}: the measured plant was driven faster than the controller \
                 allows, e.g. by a stiff load contact; widen the constraint or reduce the \
                 disturbance; model.md 5)"
            ),
            MePlant::Frozen { since } => write!(
                f,
                " (the measurements x_meas, v_meas, a_meas, PL_meas have not changed \
                 since t = {since} s while the reference and the constraints moved on: \
                 the controller is running without a plant. Connect them to the \
                 plant's x, v, a, PL, or supply a reference that fits the held \
                 measurements with reference.external = true)"
            ),
        }
    }
}

/// What the controller FMU's measurement inputs (x_meas, v_meas, a_meas, PL_meas) had done
/// when a barrier was crossed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeasuredInputs {
    /// Unchanged since time `since` over more than one communication step: no plant is
    /// driving them (the controller runs alone, or its inputs are not connected).
    Frozen { since: f64 },
    /// They changed at the last communication point; `h` is the communication step
    /// (the length of the current fmi2DoStep); `saturation`: the valve command had been
    /// saturated up to the crossing (what then limits the loop is the actuator, not the
    /// step or the barrier).
    Sampled {
        h: f64,
        saturation: Option<Saturation>,
    },
}

/// The controller's command sat at its limit |u| = u_max from time `since` up to a barrier
/// crossing (model.md 1.2 saturation), with what the measurements said of the actuator's
/// capacity then: the load pressure PL_meas against the supply pressure g.Ps of the
/// controller's g (model.md 3.1; NaN when g is a constant and Ps unknown to it).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Saturation {
    /// Since when (the first evaluation with |u_unsat| >= u_max of the current run) [s].
    pub since: f64,
    /// The saturated command [V] (+-u_max).
    pub u: f64,
    /// The measured load pressure PL_meas at the last evaluation [Pa].
    pub pl: f64,
    /// The supply pressure the controller's g uses [Pa] (NaN: not known to it).
    pub ps: f64,
}

impl Saturation {
    /// Whether the load pressure has reached (90 % of) the supply pressure: the actuator
    /// delivers its full force A Ps ([M1] with |PL| -> Ps, [M3]) and the load needs more.
    pub fn force_limited(&self) -> bool {
        self.ps.is_finite() && self.pl.abs() >= 0.9 * self.ps
    }
}

impl fmt::Display for Saturation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the valve command has been saturated at u = {} V (the limit command.u_max) \
             since t = {} s: ",
            self.u, self.since
        )?;
        if self.force_limited() {
            write!(
                f,
                "the actuator is at its capacity, the load pressure |PL_meas| = {:e} Pa \
                 being {:.1} % of the supply pressure g.Ps = {:e} Pa, so the cylinder's \
                 force A Ps cannot hold the load. No communication step or barrier width \
                 helps while the valve is saturated: reduce the load, or raise the \
                 plant's supply.Ps or cylinder.A (and the controller's g.Ps with it)",
                self.pl.abs(),
                100.0 * self.pl.abs() / self.ps,
                self.ps
            )
        } else {
            write!(
                f,
                "the valve is fully open and passes less flow than the motion asks for \
                 (|PL_meas| = {:e} Pa against the supply pressure g.Ps = {:e} Pa). No \
                 communication step or barrier width helps while the valve is saturated: \
                 slow the reference (reference.wd, reference.Ad), or raise the valve's \
                 capacity (valve.Kf, valve.u_max with command.u_max)",
                self.pl.abs(),
                self.ps
            )
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ModelError::InvalidParameter {
                name,
                value,
                requirement,
            } => write!(
                f,
                "invalid parameter {name} = {value:e}: it must satisfy {requirement}"
            ),
            ModelError::InvalidCombination {
                names,
                values,
                requirement,
            } => {
                write!(f, "invalid parameter combination ")?;
                for (k, (name, value)) in names.iter().zip(values).enumerate() {
                    let sep = if k == 0 { "" } else { ", " };
                    write!(f, "{sep}{name} = {value:e}")?;
                }
                write!(f, ": together they must satisfy {requirement} (change any of them)")
            }
            ModelError::OutOfRange {
                name,
                value,
                min,
                max,
            } => {
                let bound = |b: Option<f64>, inf: &str| b.map_or(inf.to_owned(), |b| b.to_string());
                write!(
                    f,
                    "invalid parameter {name} = {value:e}: outside its range [{}, {}]",
                    bound(min, "-inf"),
                    bound(max, "inf")
                )
            }
            ModelError::InfeasibleStart { t, i, z, ka } => infeasible_start(f, t, i, z, ka),
            ModelError::BarrierViolated { t, i, z, ka } => write!(
                f,
                "barrier crossed at t = {t} s: |z{i}| >= k_a{i} with z{i} = {z:e}, k_a{i} = {ka:e} \
                 (the loop, sampled at its fixed solver step with the command held, jumped \
                 across the constraint between two steps; use a smaller solver step, \
                 model.md 5)"
            ),
            ModelError::ControllerBarrier {
                t,
                i,
                z,
                ka,
                inputs,
            } => controller_barrier(f, t, i, z, ka, inputs),
            ModelError::MeBarrier { t, i, z, ka, plant } => {
                if z.abs() >= ka {
                    write!(
                        f,
                        "barrier crossed at t = {t} s: |z{i}| >= k_a{i} with z{i} = {z:e}, \
                         k_a{i} = {ka:e}"
                    )?;
                } else {
                    write!(
                        f,
                        "barrier crossed at t = {t} s: |z{i}| >= 0.999 k_a{i} with z{i} = {z:e}, \
                         k_a{i} = {ka:e} (Model Exchange stops at 99.9 % of a barrier: at the \
                         barrier the controller's z{i}/(k_a{i}^2 - z{i}^2) terms are infinite)"
                    )?;
                }
                plant.advice(f, &format!("the barrier k_a{i}"))
            }
            ModelError::StateConstraint { t, i, x, kb, plant } => {
                write!(
                    f,
                    "state constraint crossed at t = {t} s: |x{i}| >= k_b{i} with x{i} = \
                     {x:e}, k_b{i} = {kb:e} ([M8])"
                )?;
                plant.advice(f, &format!("the constraint k_b{i}"))
            }
            ModelError::NonFinite { t, name, value } => {
                write!(f, "non-finite value at t = {t} s: {name} = {value}")
            }
            ModelError::StrokeLimit { t, chamber, volume } => write!(
                f,
                "stroke limit at t = {t} s: chamber {chamber} volume V{chamber} = {volume:e} m3 <= 0"
            ),
            ModelError::SingularControl { t, denominator } => write!(
                f,
                "singular control law at t = {t} s: W3^T Phi3 g = {denominator:e} <= 0"
            ),
        }
    }
}

impl std::error::Error for ModelError {}

/// The message of [`ModelError::InfeasibleStart`]: which error does not fit, and why.
fn infeasible_start(f: &mut fmt::Formatter<'_>, t: f64, i: usize, z: f64, ka: f64) -> fmt::Result {
    write!(
        f,
        "infeasible start at t = {t} s: constraint i = {i} needs |z{i}| < k_a{i} > 0, \
         but z{i} = {z:e} and k_a{i} = {ka:e}"
    )?;
    if ka <= 0.0 {
        // [M8]-[M9]: k_ai(t) = k_bi(t) - D_i - ... is not positive at t
        return write!(
            f,
            " (the barrier itself is closed at t = {t} s: k_a{i} = k_b{i} - D{i} \
             [M8]-[M9]; raise constraint.c{i} or lower constraint.D{i})"
        );
    }
    // [M10]-[M12]: z1 = x1 - yd, z2 = x2 - alpha1, z3 = x3 - alpha2
    let what = match i {
        1 => "z1 = x1 - yd [M10]: the initial position does not fit the reference yd",
        2 => "z2 = x2 - alpha1 [M11]: the initial velocity does not fit the virtual control alpha1 (from yd, yd' and z1)",
        _ => "z3 = x3 - alpha2 [M12]: the initial acceleration (from the initial pressures) does not fit the virtual control alpha2 (from yd, yd', yd'' and z1, z2)",
    };
    write!(f, " ({what} at the start time t = {t} s")?;
    if t != 0.0 {
        write!(
            f,
            ", which is not the t = 0 the start values and the reference are made for"
        )?;
    }
    write!(
        f,
        "; start where the reference fits the start values, set the start values \
         to the reference's there, or widen constraint.c{i})"
    )
}

/// The message of [`ModelError::ControllerBarrier`]: the crossing, then what the
/// measurements did (frozen, a saturated valve, or a coarse sampled loop).
fn controller_barrier(
    f: &mut fmt::Formatter<'_>,
    t: f64,
    i: usize,
    z: f64,
    ka: f64,
    inputs: MeasuredInputs,
) -> fmt::Result {
    write!(
        f,
        "barrier crossed at t = {t} s: |z{i}| >= k_a{i} with z{i} = {z:e}, \
         k_a{i} = {ka:e} "
    )?;
    match inputs {
        MeasuredInputs::Frozen { since } => write!(
            f,
            "(the measurements x_meas, v_meas, a_meas, PL_meas have not changed \
             since t = {since} s while the reference and the constraints moved on: \
             the controller is running without a plant. Connect them to the \
             plant's x, v, a, PL, or supply a reference that fits the held \
             measurements with reference.external = true)"
        ),
        MeasuredInputs::Sampled {
            saturation: Some(sat),
            ..
        } => write!(f, "({sat})"),
        MeasuredInputs::Sampled {
            h,
            saturation: None,
        } => write!(
            f,
            "(the measurements changed across the barrier within one \
             communication step{}: either the step is too coarse for \
             this loop - the master holds u over the step, and a Jacobi master \
             such as libcosim or ecos applies it one step late; with the default \
             parameters the pair keeps its constraints up to 6e-3 s, model.md \
             4.3 - so use a smaller communication step, or the plant was driven \
             faster than the barrier k_a{i} allows, e.g. by a stiff load contact, \
             so widen constraint.c{i} or reduce the disturbance)",
            if h > 0.0 {
                format!(" of {h} s")
            } else {
                String::new()
            }
        ),
    }
}

/// Something the user should know, but which did not stop the computation.
/// Models raise a warning when a condition starts (edge-triggered), not on every step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelWarning {
    /// A pressure left [Pr, Ps]: cavitation or over-pressure, outside the model's validity
    /// (model.md 1.3). The value is not clamped.
    PressureOutOfRange {
        t: f64,
        name: &'static str,
        value: f64,
        lo: f64,
        hi: f64,
    },
    /// A chamber volume fell below a small fraction of its dead volume (near the stroke end).
    VolumeNearZero { t: f64, chamber: usize, volume: f64 },
    /// The controller's inputs put an error z_i on or beyond its barrier; the controller
    /// outputs u = 0 until the next step reports the violation.
    Controller(ModelError),
    /// The internal solver step is so small against the communication step or the run
    /// that the run takes minutes or more (see [`slow_configuration`]).
    SlowConfiguration {
        /// solver.step [s].
        step: f64,
        /// The default experiment's communication step [s] and the internal steps in it.
        comm_step: f64,
        per_comm_step: f64,
        /// The stop time [s] and the internal steps to it from the start.
        stop: f64,
        to_stop: f64,
    },
}

/// More internal steps than this per communication step (of the default experiment) ...
pub const SLOW_STEPS_PER_COMMUNICATION_STEP: f64 = 1e6;
/// ... or than this from the start to the stop time make [`slow_configuration`] warn
/// (at roughly a microsecond per RK4 step, 1e8 steps are minutes).
pub const SLOW_STEPS_TO_STOP: f64 = 1e8;

/// The warning for a configuration whose internal `step` (solver.step) needs more than
/// [`SLOW_STEPS_PER_COMMUNICATION_STEP`] steps per communication step `comm_step`, or
/// more than [`SLOW_STEPS_TO_STOP`] over [t0, stop]; None otherwise (or without a step).
pub fn slow_configuration(
    step: Option<f64>,
    t0: f64,
    stop: f64,
    comm_step: f64,
) -> Option<ModelWarning> {
    let step = step.filter(|s| *s > 0.0 && s.is_finite())?;
    let per_comm_step = comm_step / step;
    let to_stop = if stop.is_finite() {
        (stop - t0) / step
    } else {
        0.0
    };
    (per_comm_step > SLOW_STEPS_PER_COMMUNICATION_STEP || to_stop > SLOW_STEPS_TO_STOP).then_some(
        ModelWarning::SlowConfiguration {
            step,
            comm_step,
            per_comm_step,
            stop,
            to_stop,
        },
    )
}

impl fmt::Display for ModelWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ModelWarning::PressureOutOfRange {
                t,
                name,
                value,
                lo,
                hi,
            } => write!(
                f,
                "at t = {t} s pressure {name} = {value:e} Pa left [{lo:e}, {hi:e}] Pa \
                 (cavitation or over-pressure: outside the model's validity)"
            ),
            ModelWarning::VolumeNearZero { t, chamber, volume } => write!(
                f,
                "at t = {t} s chamber {chamber} volume V{chamber} = {volume:e} m3 is near zero \
                 (piston close to its stroke end)"
            ),
            ModelWarning::Controller(e) => write!(f, "controller output set to 0: {e}"),
            ModelWarning::SlowConfiguration {
                step,
                comm_step,
                per_comm_step,
                stop,
                to_stop,
            } => write!(
                f,
                "slow configuration: the internal solver step {step:e} s takes \
                 {per_comm_step:.3e} internal steps per communication step of {comm_step} s \
                 (the default experiment's) and {to_stop:.3e} steps to the stop time \
                 {stop} s; at about a microsecond per step that is {:.0} s or more of \
                 computing. A larger internal step (solver.step) runs proportionally faster",
                to_stop.max(per_comm_step) * 1e-6
            ),
        }
    }
}

/// Checks that `value` is finite, else a [`ModelError::NonFinite`] naming it.
#[inline]
pub fn finite(t: f64, name: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::NonFinite { t, name, value })
    }
}

/// Parameter check helper: `Ok(())` if `ok`, else the named [`ModelError::InvalidParameter`].
#[inline]
/// [`ModelError::InvalidCombination`] naming every parameter of `names` (at most 4) with
/// its value in `values` unless `ok` (and no value is NaN).
pub fn require_all<const N: usize>(
    ok: bool,
    names: &'static [&'static str; N],
    values: [f64; N],
    requirement: &'static str,
) -> Result<(), ModelError> {
    if ok && values.iter().all(|v| !v.is_nan()) {
        return Ok(());
    }
    let mut all = [0.0; 4];
    let n = N.min(4);
    all[..n].copy_from_slice(&values[..n]);
    Err(ModelError::InvalidCombination {
        names: &names[..n],
        values: all,
        requirement,
    })
}

pub fn require(
    ok: bool,
    name: &'static str,
    value: f64,
    requirement: &'static str,
) -> Result<(), ModelError> {
    if ok && !value.is_nan() {
        Ok(())
    } else {
        Err(ModelError::InvalidParameter {
            name,
            value,
            requirement,
        })
    }
}

// ===== Model Exchange =====================================================================
