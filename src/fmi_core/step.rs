//! Stepping: one communication step of an instance (the checks of the request, the
//! model's step, how a model stop is reported by the face) and the status queries.
#![forbid(unsafe_code)]

use super::clock::{time_tolerance, Clock};
use super::face::StopReport;
use super::instance::Instance;
use super::layer::LayerState;
use super::outcome::{Done, Failure, Outcome};
use super::state::MachineState;
use crate::operations::Function;
use servo_model::model::{ModelError, StepResult};

/// The out-arguments of a step (FMI 3.0's `fmi3DoStep`; FMI 2.0 reads the status queries).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// The most internal solver steps one `fmi2DoStep` may take (`h / Model::solver_step`):
/// beyond it the call would not return for minutes or hours (a tiny `solver.step` such as
/// 1e-300, or a huge `h`), so the step is refused with fmi2Error instead of hanging the host.
pub const MAX_INTERNAL_STEPS: f64 = 1e7;

/// The kind asked of a status query (FMI 2.0's `fmi2StatusKind`, converted by the face).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StatusKind {
    /// The C value as the importer passed it (for messages).
    pub code: i32,
    /// Its name, e.g. `fmi2LastSuccessfulTime` (or "an unknown ...").
    pub name: &'static str,
    /// What it asks for, if the core can answer it.
    pub asks: Option<StatusQuery>,
}

/// The answerable status queries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusQuery {
    LastSuccessfulTime,
    Terminated,
}

impl Instance {
    // ----- stepping ----------------------------------------------------------------------

    /// One communication step from `tc` by `h`. Allocates nothing unless it logs. A model
    /// stop inside the step (a barrier crossing, a stroke end, a non-finite value) is
    /// reported as the face says ([`StopReport`]): FMI 2.0's Discard (state StepFailed),
    /// or at the last consistent point (`Self::stop_at_consistent_point`). `report`
    /// receives the out-flags either way.
    pub fn do_step(&mut self, tc: f64, h: f64, report: &mut StepReport) -> Outcome {
        let f = Function::DoStep;
        *report = StepReport {
            last_successful_time: self.time(),
            ..StepReport::default()
        };
        self.call(f, |this| {
            let now = this.check_step(f, tc, h)?;
            let at_point = this.face.stop_report() == StopReport::AtLastConsistentPoint;
            if at_point && this.layer.terminated {
                // Step Mode again after a request to terminate: stay, and repeat it
                report.terminate_simulation = true;
                report.early_return = this.early_return_allowed;
                return Ok(this.warning(
                    f,
                    format_args!(
                        "the simulation was asked to terminate at t = {now} s; the FMU does not advance (terminateSimulation = true)"
                    ),
                ));
            }
            match this.run_step(now, h) {
                Err(e) if at_point && e.stops_the_model() => {
                    this.stop_at_consistent_point(f, now, h, e, report)
                }
                r => {
                    let stopped = matches!(&r, Err(e) if e.stops_the_model());
                    let status = this.step_outcome(f, now, h, r);
                    if stopped {
                        report.terminate_simulation = true;
                        report.last_successful_time = this.layer.last_successful_time;
                    }
                    let status = status?;
                    this.complete_step(h);
                    report.last_successful_time = this.layer.last_successful_time;
                    Ok(status)
                }
            }
        })
    }

    /// A model stop reported at the last consistent point (FMI 3.0's Discard means "the FMU
    /// is in the same state as before the call", which a stop at that point is not):
    /// - Event Mode used and early return allowed: `Ok` with `early_return` and
    ///   `event_handling_needed` (the reason logged as an event); the next event update
    ///   asks to terminate with the reason ([`Self::new_discrete_states`]);
    /// - otherwise: `Warning` with the reason, `terminate_simulation` (and `early_return`
    ///   where allowed); the instance stays at that point, Get and FMU-state calls remain
    ///   legal, a further step is refused.
    pub(super) fn stop_at_consistent_point(
        &mut self,
        f: Function,
        now: f64,
        h: f64,
        e: ModelError,
        report: &mut StepReport,
    ) -> Outcome {
        let t_ok = self.consistent_time(now);
        self.layer.clock = Clock::new(t_ok);
        self.layer.last_successful_time = t_ok;
        self.layer.dirty = false;
        report.last_successful_time = t_ok;
        report.early_return = self.early_return_allowed;
        if self.event_mode_used && self.early_return_allowed {
            report.event_handling_needed = true;
            // an event, not a warning: logged as one (logEvents); the request to
            // terminate, with the reason, is the event update's Warning
            self.info(
                f,
                format_args!(
                    "step [{now}, {}] s returned early at t = {t_ok} s: {e}. Event handling needed: \
                     {} will ask to terminate the simulation",
                    now + h,
                    self.fname(Function::NewDiscreteStates)
                ),
            );
            self.pending_stop = Some(e);
            return Ok(Done::Ok);
        }
        report.terminate_simulation = true;
        self.layer.terminated = true;
        self.layer.machine = MachineState::StepFailed;
        Ok(self.warning(
            f,
            format_args!(
                "step [{now}, {}] s stopped: {e}. The model stays at t = {t_ok} s \
                 ({}); {} ends the run",
                now + h,
                self.face.stop_flags(t_ok),
                self.fname(Function::Terminate)
            ),
        ))
    }

    /// The checks of a step request (h, the communication point, the stop time, the
    /// internal step budget); the current time.
    pub(super) fn check_step(&self, f: Function, tc: f64, h: f64) -> Outcome<f64> {
        if !(h.is_finite() && h > 0.0) {
            return Err(self.error(
                f,
                format_args!("communicationStepSize = {h} must be finite and > 0"),
            ));
        }
        let now = self.layer.clock.now();
        let tol = time_tolerance(now, h);
        if !tc.is_finite() || (tc - now).abs() > tol {
            return Err(self.error(
                f,
                format_args!(
                    "currentCommunicationPoint = {tc} does not match the FMU's time {now} (difference {:e} s, tolerance {tol:e} s)",
                    tc - now
                ),
            ));
        }
        if let Some(stop) = self.layer.stop_time {
            if now + h > stop + time_tolerance(stop, h) {
                return Err(self.error(
                    f,
                    format_args!(
                        "currentCommunicationPoint + communicationStepSize = {} exceeds the stop time {stop}",
                        now + h
                    ),
                ));
            }
        }
        if let Some(step) = self.model.solver_step() {
            if step > 0.0 && h / step > MAX_INTERNAL_STEPS {
                return Err(self.error(
                    f,
                    format_args!(
                        "communicationStepSize = {h} would take {:.3e} internal steps of the model's fixed step {step} s \
                         (at most {MAX_INTERNAL_STEPS:e} per call); use a shorter communication step or a larger internal step",
                        h / step
                    ),
                ));
            }
        }
        Ok(now)
    }

    /// The model's step from `now` by `h`, with the output scan.
    pub(super) fn run_step(&mut self, now: f64, h: f64) -> StepResult {
        // No `calculate_values` first: `Model::do_step` starts from the current inputs
        // itself (a model with direct feedthrough evaluates it at the step's start), so
        // the results do not depend on the master's Gets and nothing is evaluated twice.
        let mut r = self.model.do_step(now, h);
        if r.is_ok() {
            if let Some(e) = self.non_finite_output(now + h) {
                r = Err(e);
            }
        }
        r
    }

    /// After a successful step of `h`.
    pub(super) fn complete_step(&mut self, h: f64) {
        self.layer.clock.advance(h);
        self.layer.last_successful_time = self.layer.clock.now();
        self.layer.dirty = false;
    }

    /// Where the model stands after a failed step from `now`.
    pub(super) fn consistent_time(&self, now: f64) -> f64 {
        let t_ok = self.model.last_consistent_time();
        if t_ok.is_finite() {
            t_ok
        } else {
            now
        }
    }

    /// The first Real output that is NaN or infinite (a safety net: a step the model
    /// reports as successful must not hand NaN to the master).
    pub(super) fn non_finite_output(&self, t: f64) -> Option<ModelError> {
        let vr = self.model.first_non_finite(&self.outputs)?;
        Some(ModelError::NonFinite {
            t,
            name: self.model.variable(vr).map_or("?", |(m, _)| m.name),
            value: self.model.get_real(vr).unwrap_or(f64::NAN),
        })
    }

    pub(super) fn step_outcome(&mut self, f: Function, now: f64, h: f64, r: StepResult) -> Outcome {
        match r {
            Ok(w) => Ok(self.warning_status(f, w)),
            Err(e) if !e.stops_the_model() => {
                Err(self.error(f, format_args!("step [{now}, {}] s: {e}", now + h)))
            }
            Err(e) => {
                let t_ok = self.consistent_time(now);
                self.layer.machine = MachineState::StepFailed;
                self.layer.terminated = true;
                self.layer.last_successful_time = t_ok;
                Err(self.discard(
                    f,
                    format_args!(
                        "step [{now}, {}] s stopped: {e}. The model stays at t = {t_ok} s ({})",
                        now + h,
                        self.face.stop_flags(t_ok)
                    ),
                ))
            }
        }
    }

    // ----- status queries ----------------------------------------------------------------

    pub(super) fn no_status(&self, f: Function, kind: StatusKind) -> Failure {
        self.discard(
            f,
            format_args!(
                "status kind {} ({}) is not available from this function (no asynchronous steps)",
                kind.code, kind.name
            ),
        )
    }

    /// A status query of a type whose kind this FMU never answers.
    fn unanswered_status(&mut self, f: Function, kind: StatusKind) -> Outcome {
        self.call(f, |this| Err(this.no_status(f, kind)))
    }

    /// A status query that answers only the kind `query`, with `read` of the layer.
    fn answered_status<T>(
        &mut self,
        f: Function,
        kind: StatusKind,
        query: StatusQuery,
        read: impl FnOnce(&LayerState) -> T,
        value: &mut T,
    ) -> Outcome {
        self.call(f, |this| {
            if kind.asks == Some(query) {
                *value = read(&this.layer);
                Ok(Done::Ok)
            } else {
                Err(this.no_status(f, kind))
            }
        })
    }

    pub fn get_status(&mut self, kind: StatusKind) -> Outcome {
        self.unanswered_status(Function::GetStatus, kind)
    }

    pub fn get_real_status(&mut self, kind: StatusKind, value: &mut f64) -> Outcome {
        let (f, q) = (Function::GetRealStatus, StatusQuery::LastSuccessfulTime);
        self.answered_status(f, kind, q, |l| l.last_successful_time, value)
    }

    pub fn get_integer_status(&mut self, kind: StatusKind) -> Outcome {
        self.unanswered_status(Function::GetIntegerStatus, kind)
    }

    pub fn get_boolean_status(&mut self, kind: StatusKind, value: &mut bool) -> Outcome {
        let (f, q) = (Function::GetBooleanStatus, StatusQuery::Terminated);
        self.answered_status(f, kind, q, |l| l.terminated, value)
    }

    pub fn get_string_status(&mut self, kind: StatusKind) -> Outcome {
        self.unanswered_status(Function::GetStringStatus, kind)
    }
}
