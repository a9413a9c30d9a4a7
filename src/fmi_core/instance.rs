//! The safe core of one FMU instance: any `Box<dyn DynModel>` behind the FMI 2.0 CS state
//! machine, settability rules, time keeping, logging and FMU states. No pointers, no FFI:
//! the export layer converts C arguments into slices and calls these methods.
//!
//! Every public call runs through [`Instance::call`]: the state-table check, the body, then
//! [`Instance::settle`] (an `Err(Failure::Error)` moves the instance to
//! [`MachineState::Error`]). A [`Failure`] exists only with its logged message
//! ([`Instance::error`], [`Instance::discard`]), which names the function, the offending
//! argument / value reference / value.

use super::clock::{time_tolerance, Clock};
use super::face::{Face, Version, FMI2};
use super::layer::{Interface, LayerState};
use super::logger::{Category, Logger};
use super::outcome::{Done, Failure, Outcome, Status};
use super::snapshot::{self, Snapshot};
use super::state::{settable, Function, MachineState};
use super::types;
use super::uri::ResourcePath;
use servo_model::dyn_model::{AccessError, DynModel, TrailingVrs};
use servo_model::model::{MeKind, ModelError, ModelWarning, StepResult};
use servo_model::variables::{check_range, Causality, VarMeta, VarType};
use std::fmt;

/// An FMI Boolean in memory: FMI 2.0's `fmi2Boolean` (C int) or FMI 3.0's `fmi3Boolean`
/// (C bool, one byte). Any nonzero value reads as true; true is written as 1.
pub trait FmiBoolean: Copy + Default + PartialEq + From<bool> + fmt::Display {}
impl FmiBoolean for types::fmi2Boolean {}
impl FmiBoolean for u8 {}

/// One FMU instance.
pub struct Instance {
    pub(super) model: Box<dyn DynModel>,
    pub(super) guid: String,
    pub(super) logger: Logger,
    pub(super) resource: Option<ResourcePath>,
    pub(super) layer: LayerState,
    /// Value references of the Real outputs (checked for finiteness after every step).
    pub(super) outputs: Vec<u32>,
    /// The FMI version's names and state tables ([`super::face`]).
    pub(super) face: &'static Face,
    /// FMI 3.0 Co-Simulation: the importer uses Event Mode (`eventModeUsed`), and lets
    /// `fmi3DoStep` return early at an event (`earlyReturnAllowed`). False in FMI 2.0.
    pub(crate) event_mode_used: bool,
    pub(crate) early_return_allowed: bool,
    /// FMI 3.0 Co-Simulation: why the model stopped in a step that returned early (the
    /// next `fmi3UpdateDiscreteStates` asks to terminate).
    pub(crate) pending_stop: Option<ModelError>,
    /// Room for the full continuous-state vector (FMI 3.0 lists a part of it, see
    /// [`super::array_view`]), allocated once here so that the ME calls allocate nothing.
    pub(super) me_scratch: Vec<f64>,
}

/// The out-arguments of `fmi3DoStep`.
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

/// What a value reference of fmi2GetDirectionalDerivative designates.
#[derive(Debug, Clone, Copy)]
enum Operand {
    /// A variable-table row (input or output).
    Row(usize),
    /// Continuous state number k (a known), or its derivative (an unknown).
    State(usize),
}

pub(super) fn type_name(version: Version, t: VarType) -> &'static str {
    match (version, t) {
        (Version::Fmi2, VarType::Real) => "Real",
        (Version::Fmi2, VarType::Integer) => "Integer",
        (Version::Fmi3, VarType::Real) => "Float64",
        (Version::Fmi3, VarType::Integer) => "Int32",
        (_, VarType::Boolean) => "Boolean",
    }
}

fn status_kind_name(kind: types::fmi2StatusKind) -> &'static str {
    match kind {
        types::fmi2DoStepStatus => "fmi2DoStepStatus",
        types::fmi2PendingStatus => "fmi2PendingStatus",
        types::fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
        types::fmi2Terminated => "fmi2Terminated",
        _ => "an unknown fmi2StatusKind",
    }
}

impl Instance {
    /// A new instance in state Instantiated. `model` must be in its start state.
    pub fn new(
        model: Box<dyn DynModel>,
        guid: String,
        logger: Logger,
        resource: Option<ResourcePath>,
    ) -> Instance {
        let outputs = (0..model.variable_count() as u32)
            .filter(|&vr| {
                matches!(model.variable(vr), Some((meta, VarType::Real)) if meta.causality == Causality::Output)
            })
            .collect();
        let me_scratch = vec![0.0; model.me_sizes().0];
        Instance {
            model,
            guid,
            logger,
            resource,
            layer: LayerState::default(),
            outputs,
            face: &FMI2,
            event_mode_used: false,
            early_return_allowed: false,
            pending_stop: None,
            me_scratch,
        }
    }

    /// A new instance of `interface` under another face (FMI 3.0), in state Instantiated.
    pub fn new_with_face(
        face: &'static Face,
        interface: Interface,
        model: Box<dyn DynModel>,
        guid: String,
        logger: Logger,
        resource: Option<ResourcePath>,
    ) -> Instance {
        let mut i = Instance::new(model, guid, logger, resource);
        i.face = face;
        i.layer.interface = interface;
        i
    }

    /// The face (FMI version) this instance serves.
    pub fn face(&self) -> &'static Face {
        self.face
    }

    /// The exported C name of `f` under this instance's face.
    pub fn fname(&self, f: Function) -> &'static str {
        (self.face.name)(f)
    }

    /// The name of the current state under this instance's face.
    pub(crate) fn machine_name(&self) -> &'static str {
        (self.face.state_name)(self.layer.machine)
    }

    /// The name of this instance's interface under its face.
    pub(crate) fn interface_name(&self) -> &'static str {
        (self.face.interface_name)(self.layer.interface)
    }

    // ----- accessors -------------------------------------------------------------------

    pub fn state(&self) -> MachineState {
        self.layer.machine
    }
    pub fn layer(&self) -> &LayerState {
        &self.layer
    }
    /// The communication time.
    pub fn time(&self) -> f64 {
        self.layer.clock.now()
    }
    pub fn guid(&self) -> &str {
        &self.guid
    }
    pub fn model(&self) -> &dyn DynModel {
        &*self.model
    }
    pub fn model_identifier(&self) -> &'static str {
        self.model.info().model_identifier
    }
    /// The decoded `fmuResourceLocation` (None if none or not understood).
    pub fn resource_path(&self) -> Option<&ResourcePath> {
        self.resource.as_ref()
    }
    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    // ----- common helpers ----------------------------------------------------------------

    /// Runs one call: the state-table check for `f`, then `body`, then [`Self::settle`].
    /// Every public call of the core goes through here (the Reference FMUs' `CALL`).
    pub fn call<T>(
        &mut self,
        f: Function,
        body: impl FnOnce(&mut Self) -> Outcome<T>,
    ) -> Outcome<T> {
        let r = self.begin(f).and_then(|()| body(self));
        self.settle(&r);
        r
    }

    /// The state change an outcome implies: Error moves to state Error, Fatal to Fatal
    /// (Fatal stays). Discard has already moved the instance to StepFailed where it applies.
    pub fn settle<T>(&mut self, r: &Outcome<T>) {
        match r {
            Err(Failure::Error) if self.layer.machine != MachineState::Fatal => {
                self.layer.machine = MachineState::Error
            }
            Err(Failure::Fatal) => self.layer.machine = MachineState::Fatal,
            _ => {}
        }
    }

    /// Logs an error `"<function>: <message>"`; the [`Failure`] to return with it.
    pub fn error(&self, f: Function, args: fmt::Arguments<'_>) -> Failure {
        self.logger
            .status(Status::Error, format_args!("{}: {args}", self.fname(f)));
        Failure::Error
    }

    /// Logs why a request could not be completed; the [`Failure`] to return with it.
    pub fn discard(&self, f: Function, args: fmt::Arguments<'_>) -> Failure {
        self.logger
            .status(Status::Discard, format_args!("{}: {args}", self.fname(f)));
        Failure::Discard
    }

    /// Logs a warning; the [`Done`] to return with it.
    pub fn warning(&self, f: Function, args: fmt::Arguments<'_>) -> Done {
        self.logger
            .status(Status::Warning, format_args!("{}: {args}", self.fname(f)));
        Done::Warning
    }

    fn info(&self, f: Function, args: fmt::Arguments<'_>) {
        self.logger.log(
            Status::Ok,
            Category::Events,
            format_args!("{}: {args}", self.fname(f)),
        );
    }

    /// The state-table check of the instance's interface (Co-Simulation:
    /// [`super::state::STATE_TABLE`], Model Exchange: [`super::me_state::ME_STATE_TABLE`]):
    /// `Err(Error)` (logged) if `f` is illegal now.
    pub fn begin(&self, f: Function) -> Outcome<()> {
        let s = self.layer.machine;
        let i = self.layer.interface;
        if (self.face.allowed)(i, f, s) {
            Ok(())
        } else if !(self.face.of_interface)(i, f) {
            Err(self.error(
                f,
                format_args!(
                    "illegal call in state {}: not a function of the interface this instance was instantiated for ({})",
                    self.machine_name(),
                    self.interface_name()
                ),
            ))
        } else {
            Err(self.error(
                f,
                format_args!("illegal call in state {}", self.machine_name()),
            ))
        }
    }

    /// The interface this instance serves.
    pub fn interface(&self) -> Interface {
        self.layer.interface
    }

    /// The settability phase of the current state (rules 1-3 of the interface).
    fn phase(&self) -> Option<super::state::Phase> {
        (self.face.phase)(self.layer.interface, self.layer.machine)
    }

    /// Called by the export layer after catching a panic inside `f`.
    pub fn after_panic(&mut self, f: Function, message: &str) {
        let r: Outcome = Err(self.error(
            f,
            format_args!("internal error (panic: {message}); the instance is now in state Error, only Reset, SetFMUstate or FreeInstance can continue"),
        ));
        self.settle(&r);
    }

    /// A capability this FMU does not offer (in any state): fmi2Error.
    pub fn unsupported(&mut self, f: Function, capability: &str) -> Outcome {
        let r = Err(self.error(
            f,
            format_args!(
                "not supported by this FMU ({capability} is false in modelDescription.xml)"
            ),
        ));
        self.settle(&r);
        r
    }

    /// `maxOutputDerivativeOrder = 0`: the error, in any state.
    fn unsupported_order(&mut self, f: Function) -> Outcome {
        let r = Err(self.error(
            f,
            format_args!(
                "not supported by this FMU (maxOutputDerivativeOrder is 0 in modelDescription.xml)"
            ),
        ));
        self.settle(&r);
        r
    }

    /// A function this FMU refuses in every state, with the reason (FMI 3.0: configuration
    /// mode without structural parameters, clocks, ...): Error.
    pub fn refuse(&mut self, f: Function, why: &str) -> Outcome {
        self.call(f, |this| Err(this.error(f, format_args!("{why}"))))
    }

    pub(crate) fn lengths(&self, f: Function, nvr: usize, nvalues: usize) -> Outcome<()> {
        if nvr == nvalues {
            Ok(())
        } else {
            Err(self.error(
                f,
                format_args!("{nvr} value references but {nvalues} values"),
            ))
        }
    }

    pub(super) fn access_error(
        &self,
        f: Function,
        i: usize,
        vr: u32,
        wanted: VarType,
        e: AccessError,
    ) -> Failure {
        let version = self.face.version;
        let n = match version {
            Version::Fmi2 => self.model.variable_count(),
            Version::Fmi3 => {
                let t = self.trailing_vrs();
                (t.first_event_indicator + t.event_indicators) as usize
            }
        };
        match e {
            AccessError::UnknownReference => match self.trailing_name(vr) {
                Some(name) => self.error(
                    f,
                    format_args!(
                        "value reference vr[{i}] = {vr} ({name}) is a Float64 variable, not {}",
                        type_name(version, wanted)
                    ),
                ),
                None => self.error(
                    f,
                    format_args!("unknown value reference vr[{i}] = {vr} (this model has value references 0..{})", n.saturating_sub(1)),
                ),
            },
            AccessError::WrongType { actual } => {
                let name = self.model.variable(vr).map_or("?", |(m, _)| m.name);
                self.error(
                    f,
                    format_args!(
                        "value reference vr[{i}] = {vr} ({name}) is a {} variable, not {}",
                        self.type_name_of(vr, actual),
                        type_name(version, wanted)
                    ),
                )
            }
            AccessError::ReadOnly => {
                let name = self.model.variable(vr).map_or("?", |(m, _)| m.name);
                self.error(
                    f,
                    format_args!("variable {name} (vr {vr}) cannot be set (it has no setter)"),
                )
            }
        }
    }

    /// Lazy direct feedthrough: after a Set, the next Get (in InitializationMode or
    /// StepComplete) first recomputes the outputs, once per change.
    pub(super) fn refresh(&mut self, f: Function) -> Outcome {
        if self.layer.dirty
            && matches!(
                self.layer.machine,
                MachineState::EventMode | MachineState::ContinuousTimeMode
            )
        {
            // Model Exchange: the outputs follow time, states and inputs
            return match self.model.me_update_outputs() {
                Ok(w) => {
                    self.layer.dirty = false;
                    Ok(self.warning_status(f, w))
                }
                Err(e) => Err(self.error(
                    f,
                    format_args!("computing the outputs at t = {} s failed: {e}", self.time()),
                )),
            };
        }
        if !self.layer.dirty
            || !matches!(
                self.layer.machine,
                MachineState::InitializationMode | MachineState::StepComplete
            )
        {
            return Ok(Done::Ok);
        }
        match self.model.calculate_values() {
            Ok(w) => {
                self.layer.dirty = false;
                Ok(self.warning_status(f, w))
            }
            Err(e) => Err(self.error(
                f,
                format_args!("computing the direct-feedthrough outputs failed: {e}"),
            )),
        }
    }

    pub(super) fn warning_status(&self, f: Function, w: Option<ModelWarning>) -> Done {
        match w {
            None => Done::Ok,
            Some(w) => self.warning(f, format_args!("{w}")),
        }
    }

    // ----- life cycle --------------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&[u8]>]) -> Outcome {
        let f = Function::SetDebugLogging;
        self.call(f, |this| {
            if categories.is_empty() {
                this.logger.set_all(on);
                return Ok(Done::Ok);
            }
            let mut status = Done::Ok;
            for (i, c) in categories.iter().enumerate() {
                match c {
                    None => {
                        status = this.warning(f, format_args!("categories[{i}] is NULL; ignored"));
                    }
                    Some(name) => {
                        if !this.logger.set_category(name, on) {
                            let known: Vec<&str> =
                                servo_model::model::LOG_CATEGORIES.iter().map(|c| c.0).collect();
                            status = this.warning(
                                f,
                                format_args!(
                                    "unknown log category categories[{i}] = '{}' ignored (known: {})",
                                    String::from_utf8_lossy(name),
                                    known.join(", ")
                                ),
                            );
                        }
                    }
                }
            }
            Ok(status)
        })
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Outcome {
        let f = Function::SetupExperiment;
        self.call(f, |this| {
            if !start_time.is_finite() {
                return Err(this.error(f, format_args!("startTime = {start_time} is not finite")));
            }
            // stopTimeDefined with +inf is the same as no stop time
            let stop = stop_time.filter(|s| *s != f64::INFINITY);
            if let Some(stop) = stop {
                if stop.is_nan() || stop < start_time {
                    return Err(this.error(
                        f,
                        format_args!(
                            "stopTime = {stop} is not a time at or after startTime = {start_time}"
                        ),
                    ));
                }
            }
            if let Some(tol) = tolerance {
                this.info(
                    f,
                    format_args!("tolerance = {tol} stored but not used (the model integrates with a fixed step)"),
                );
            }
            this.layer.tolerance = tolerance;
            this.layer.start_time = start_time;
            this.layer.stop_time = stop;
            this.layer.clock = Clock::new(start_time);
            this.layer.last_successful_time = start_time;
            Ok(Done::Ok)
        })
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        let f = Function::EnterInitializationMode;
        self.call(f, |this| {
            this.layer.machine = MachineState::InitializationMode;
            this.layer.clock = Clock::new(this.layer.start_time);
            this.info(f, format_args!("start time {} s", this.layer.start_time));
            Ok(Done::Ok)
        })
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        let f = Function::ExitInitializationMode;
        self.call(f, |this| {
            let t0 = this.layer.start_time;
            this.check_state_capacity(f)?;
            match this.model.exit_initialization(t0) {
                Ok(w) => {
                    this.layer.machine = match this.layer.interface {
                        // FMI 3.0 with eventModeUsed: Event Mode first, then fmi3EnterStepMode
                        Interface::CoSimulation if this.event_mode_used => MachineState::EventMode,
                        Interface::CoSimulation => MachineState::StepComplete,
                        Interface::ModelExchange => MachineState::EventMode,
                    };
                    this.layer.clock = Clock::new(t0);
                    this.layer.last_successful_time = t0;
                    this.layer.terminated = false;
                    this.layer.dirty = false;
                    Ok(this.warning_status(f, w))
                }
                Err(e) => Err(this.error(f, format_args!("{e}"))),
            }
        })
    }

    pub fn terminate(&mut self) -> Outcome {
        let f = Function::Terminate;
        self.call(f, |this| {
            this.layer.machine = MachineState::Terminated;
            this.info(f, format_args!("terminated at t = {} s", this.time()));
            Ok(Done::Ok)
        })
    }

    /// Back to exactly the state after instantiation (model start values, layer state);
    /// the logger settings, instance name and resource path are kept.
    pub fn reset(&mut self) -> Outcome {
        let f = Function::Reset;
        self.call(f, |this| {
            this.model.reset();
            this.pending_stop = None;
            this.layer = LayerState {
                interface: this.layer.interface,
                ..LayerState::default()
            };
            this.info(f, format_args!("back to state Instantiated"));
            Ok(Done::Ok)
        })
    }

    // ----- stepping ----------------------------------------------------------------------

    /// `fmi2DoStep`. Allocates nothing unless it logs.
    pub fn do_step(&mut self, tc: f64, h: f64, _no_set_prior: bool) -> Outcome {
        let f = Function::DoStep;
        self.call(f, |this| {
            let now = this.check_step(f, tc, h)?;
            let r = this.run_step(now, h);
            let status = this.step_outcome(f, now, h, r)?;
            this.complete_step(h);
            Ok(status)
        })
    }

    /// `fmi3DoStep`: as [`Self::do_step`] but for a model stop (a barrier crossing, a
    /// stroke end, a non-finite value: FMI 2.0's Discard). FMI 3.0's Discard means "the FMU
    /// is in the same state as before the call", which a stop at the last consistent point
    /// is not, so the stop is reported the FMI 3.0 way, at that point
    /// (`last_successful_time`):
    /// - Event Mode used and early return allowed: `Ok` with `early_return` and
    ///   `event_handling_needed` (the reason logged as an event); the next
    ///   `fmi3UpdateDiscreteStates` asks to terminate with the reason
    ///   ([`Self::new_discrete_states`]);
    /// - otherwise: `Warning` with the reason, `terminate_simulation` (and `early_return`
    ///   where allowed); the instance stays at that point, Get and FMU-state calls remain
    ///   legal, a further step is refused.
    pub fn do_step_fmi3(&mut self, tc: f64, h: f64, report: &mut StepReport) -> Outcome {
        let f = Function::DoStep;
        *report = StepReport {
            last_successful_time: self.time(),
            ..StepReport::default()
        };
        self.call(f, |this| {
            let now = this.check_step(f, tc, h)?;
            if this.layer.terminated {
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
                Err(e) if e.stops_the_model() => {
                    let t_ok = this.consistent_time(now);
                    this.layer.clock = Clock::new(t_ok);
                    this.layer.last_successful_time = t_ok;
                    this.layer.dirty = false;
                    report.last_successful_time = t_ok;
                    report.early_return = this.early_return_allowed;
                    if this.event_mode_used && this.early_return_allowed {
                        report.event_handling_needed = true;
                        // an event, not a warning: logged as one (logEvents); the request
                        // to terminate, with the reason, is fmi3UpdateDiscreteStates' Warning
                        this.info(
                            f,
                            format_args!(
                                "step [{now}, {}] s returned early at t = {t_ok} s: {e}. Event handling needed: \
                                 fmi3UpdateDiscreteStates will ask to terminate the simulation",
                                now + h
                            ),
                        );
                        this.pending_stop = Some(e);
                        return Ok(Done::Ok);
                    }
                    report.terminate_simulation = true;
                    this.layer.terminated = true;
                    this.layer.machine = MachineState::StepFailed;
                    Ok(this.warning(
                        f,
                        format_args!(
                            "step [{now}, {}] s stopped: {e}. The model stays at t = {t_ok} s \
                             (terminateSimulation = true, lastSuccessfulTime = {t_ok}); fmi3Terminate ends the run",
                            now + h
                        ),
                    ))
                }
                r => {
                    let status = this.step_outcome(f, now, h, r)?;
                    this.complete_step(h);
                    report.last_successful_time = this.layer.last_successful_time;
                    Ok(status)
                }
            }
        })
    }

    /// The checks of a step request (h, the communication point, the stop time, the
    /// internal step budget); the current time.
    fn check_step(&self, f: Function, tc: f64, h: f64) -> Outcome<f64> {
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
    fn run_step(&mut self, now: f64, h: f64) -> StepResult {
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
    fn complete_step(&mut self, h: f64) {
        self.layer.clock.advance(h);
        self.layer.last_successful_time = self.layer.clock.now();
        self.layer.dirty = false;
    }

    /// Where the model stands after a failed step from `now`.
    fn consistent_time(&self, now: f64) -> f64 {
        let t_ok = self.model.last_consistent_time();
        if t_ok.is_finite() {
            t_ok
        } else {
            now
        }
    }

    /// The first Real output that is NaN or infinite (a safety net: a step the model
    /// reports as successful must not hand NaN to the master).
    fn non_finite_output(&self, t: f64) -> Option<ModelError> {
        let vr = self.model.first_non_finite(&self.outputs)?;
        Some(ModelError::NonFinite {
            t,
            name: self.model.variable(vr).map_or("?", |(m, _)| m.name),
            value: self.model.get_real(vr).unwrap_or(f64::NAN),
        })
    }

    fn step_outcome(&mut self, f: Function, now: f64, h: f64, r: StepResult) -> Outcome {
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
                        match self.face.version {
                            Version::Fmi2 =>
                                format!("fmi2Terminated = true, fmi2LastSuccessfulTime = {t_ok}"),
                            Version::Fmi3 =>
                                format!("terminateSimulation = true, lastSuccessfulTime = {t_ok}"),
                        }
                    ),
                ))
            }
        }
    }

    // ----- status queries ----------------------------------------------------------------

    fn no_status(&self, f: Function, kind: types::fmi2StatusKind) -> Failure {
        self.discard(
            f,
            format_args!(
                "status kind {kind} ({}) is not available from this function (no asynchronous steps)",
                status_kind_name(kind)
            ),
        )
    }

    pub fn get_status(&mut self, kind: types::fmi2StatusKind) -> Outcome {
        let f = Function::GetStatus;
        self.call(f, |this| Err(this.no_status(f, kind)))
    }

    pub fn get_real_status(&mut self, kind: types::fmi2StatusKind, value: &mut f64) -> Outcome {
        let f = Function::GetRealStatus;
        self.call(f, |this| {
            if kind == types::fmi2LastSuccessfulTime {
                *value = this.layer.last_successful_time;
                Ok(Done::Ok)
            } else {
                Err(this.no_status(f, kind))
            }
        })
    }

    pub fn get_integer_status(&mut self, kind: types::fmi2StatusKind) -> Outcome {
        let f = Function::GetIntegerStatus;
        self.call(f, |this| Err(this.no_status(f, kind)))
    }

    pub fn get_boolean_status(&mut self, kind: types::fmi2StatusKind, value: &mut bool) -> Outcome {
        let f = Function::GetBooleanStatus;
        self.call(f, |this| {
            if kind == types::fmi2Terminated {
                *value = this.layer.terminated;
                Ok(Done::Ok)
            } else {
                Err(this.no_status(f, kind))
            }
        })
    }

    pub fn get_string_status(&mut self, kind: types::fmi2StatusKind) -> Outcome {
        let f = Function::GetStringStatus;
        self.call(f, |this| Err(this.no_status(f, kind)))
    }

    // ----- Get ---------------------------------------------------------------------------

    /// `fmi2GetReal`. Allocates nothing unless it logs.
    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Outcome {
        let f = Function::GetReal;
        self.call(f, |this| {
            this.lengths(f, vr.len(), out.len())?;
            let status = this.refresh(f)?;
            let n = this.model.variable_count();
            if this.face.version == Version::Fmi3 && vr.iter().any(|&r| r as usize >= n) {
                this.get_with_trailing(f, vr, out)?;
            } else if let Err((i, e)) = this.model.get_reals(vr, out) {
                return Err(this.access_error(f, i, vr[i], VarType::Real, e));
            }
            // a non-finite value (e.g. outputs after a failed step) comes with a Warning
            let bad = vr.iter().zip(out.iter()).find(|(_, v)| !v.is_finite());
            if let Some((&r, &v)) = bad {
                let name = this.model.variable(r).map_or("?", |(m, _)| m.name);
                let w = this.warning(
                    f,
                    format_args!(
                        "{name} (vr {r}) = {v} is not a finite number (state {}, t = {} s; see the previous messages)",
                        this.layer.machine,
                        this.time()
                    ),
                );
                return Ok(status.worst(w));
            }
            Ok(status)
        })
    }

    /// The value references after the variables (FMI 3.0): time and the event indicators.
    pub fn trailing_vrs(&self) -> TrailingVrs {
        TrailingVrs::of(self.model.variable_count(), self.model.me_sizes().1)
    }

    /// The name of a trailing value reference (FMI 3.0), if `vr` is one.
    pub(crate) fn trailing_name(&self, vr: u32) -> Option<String> {
        if self.face.version != Version::Fmi3 {
            return None;
        }
        let t = self.trailing_vrs();
        if vr == t.time {
            Some(TrailingVrs::TIME_NAME.to_owned())
        } else {
            t.event_indicator(vr).map(TrailingVrs::event_indicator_name)
        }
    }

    /// Get of Float64 values with time and event indicators among them (FMI 3.0).
    fn get_with_trailing(&self, f: Function, vr: &[u32], out: &mut [f64]) -> Outcome<()> {
        let t = self.trailing_vrs();
        let mut z: Option<Vec<f64>> = None;
        for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
            if r == t.time {
                *o = self.time();
            } else if let Some(k) = t.event_indicator(r) {
                if z.is_none() {
                    let mut v = vec![0.0; t.event_indicators as usize];
                    if let Err(e) = self.model.me_event_indicators(&mut v) {
                        return Err(self.error(
                            f,
                            format_args!("event indicators at t = {} s: {e}", self.time()),
                        ));
                    }
                    z = Some(v);
                }
                *o = z.as_ref().map_or(f64::NAN, |z| z[k]);
            } else {
                *o = self
                    .model
                    .get_real(r)
                    .map_err(|e| self.access_error(f, i, r, VarType::Real, e))?;
            }
        }
        Ok(())
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Outcome {
        let f = Function::GetInteger;
        self.call(f, |this| {
            this.lengths(f, vr.len(), out.len())?;
            let status = this.refresh(f)?;
            for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
                match this.model.get_integer(r) {
                    Ok(v) => *o = v,
                    Err(e) => return Err(this.access_error(f, i, r, VarType::Integer, e)),
                }
            }
            Ok(status)
        })
    }

    /// Booleans as `fmi2Boolean` (C int: 1 / 0).
    /// (`B`: FMI 2.0's `fmi2Boolean`, a C int, or FMI 3.0's `fmi3Boolean`, a C bool: true
    /// is written as 1, false as 0.)
    pub fn get_boolean<B: FmiBoolean>(&mut self, vr: &[u32], out: &mut [B]) -> Outcome {
        let f = Function::GetBoolean;
        self.call(f, |this| {
            this.lengths(f, vr.len(), out.len())?;
            let status = this.refresh(f)?;
            for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
                match this.model.get_boolean(r) {
                    Ok(v) => *o = B::from(v),
                    Err(e) => return Err(this.access_error(f, i, r, VarType::Boolean, e)),
                }
            }
            Ok(status)
        })
    }

    /// The models have no String variables: any value reference is unknown.
    pub fn get_string(&mut self, vr: &[u32]) -> Outcome {
        self.absent_type(Function::GetString, "String", vr)
    }

    pub fn set_string(&mut self, vr: &[u32]) -> Outcome {
        self.absent_type(Function::SetString, "String", vr)
    }

    /// Get or Set `f` of a type no variable of this model has (String; FMI 3.0 also
    /// Float32, the other integer types, Binary, Clock): `nvr = 0` is OK, any value
    /// reference is an error naming it and what it really is.
    pub fn absent_type(&mut self, f: Function, type_label: &str, vr: &[u32]) -> Outcome {
        self.call(f, |this| {
            if let Some(&r) = vr.first() {
                let what = match (this.model.variable(r), this.trailing_name(r)) {
                    (Some((m, t)), _) => {
                        format!(" ({} is a {} variable)", m.name, this.type_name_of(r, t))
                    }
                    (None, Some(name)) => format!(" ({name} is a Float64 variable)"),
                    (None, None) => String::new(),
                };
                return Err(this.error(
                    f,
                    format_args!("unknown value reference vr[0] = {r}: this model has no {type_label} variables{what}"),
                ));
            }
            Ok(Done::Ok)
        })
    }

    // ----- Set ---------------------------------------------------------------------------

    /// Checks one element of a Set array: the variable exists, has the right type, may be
    /// set in the current state, and (for parameters) respects min/max.
    fn check_settable(
        &self,
        f: Function,
        i: usize,
        vr: u32,
        wanted: VarType,
        value: Option<f64>,
        shown: &dyn fmt::Display,
    ) -> Outcome<&'static VarMeta> {
        let state = self.layer.machine;
        let Some((meta, ty)) = self.model.variable(vr) else {
            if let Some(name) = self.trailing_name(vr) {
                return Err(self.error(
                    f,
                    format_args!(
                        "valueReferences[{i}] = {vr} is {name}, which cannot be set (time is the independent variable, event indicators are computed); nothing was set"
                    ),
                ));
            }
            return Err(self.access_error(f, i, vr, wanted, AccessError::UnknownReference));
        };
        if ty != wanted {
            return Err(self.access_error(f, i, vr, wanted, AccessError::WrongType { actual: ty }));
        }
        let face_rule = self.face_settable(vr);
        if let Some(Err(why)) = &face_rule {
            return Err(self.error(
                f,
                format_args!("{} (vr {vr}) {why}; nothing was set", meta.name),
            ));
        }
        let may = face_rule.is_some() || self.phase().is_some_and(|p| settable(meta, p));
        if !may {
            return Err(self.error(
                f,
                format_args!(
                    "variable {} (vr {vr}, causality {:?}, variability {:?}) cannot be set in state {}; nothing was set",
                    meta.name, meta.causality, meta.variability, (self.face.state_name)(state)
                ),
            ));
        }
        if !self.model.has_setter(vr) {
            return Err(self.access_error(f, i, vr, wanted, AccessError::ReadOnly));
        }
        if let Some(v) = value {
            if v.is_nan() || v.is_infinite() {
                return Err(self.error(
                    f,
                    format_args!(
                        "{} (vr {vr}) = {shown}: not a finite number; nothing was set",
                        meta.name
                    ),
                ));
            }
            if meta.causality == Causality::Parameter {
                if let Err(e) = check_range(meta, v) {
                    return Err(self.error(
                        f,
                        format_args!("{} (vr {vr}) = {shown} {e}; nothing was set", meta.name),
                    ));
                }
            }
        }
        Ok(meta)
    }

    /// After tunable parameters changed in StepComplete: the model must still validate,
    /// else the old values come back.
    fn revalidate(&mut self, f: Function, undo: Vec<(u32, OldValue)>) -> Outcome {
        if undo.is_empty() {
            return Ok(Done::Ok);
        }
        if let Err(e) = self.model.validate() {
            for (vr, old) in undo.into_iter().rev() {
                let _ = match old {
                    OldValue::Real(v) => self.model.set_real(vr, v),
                    OldValue::Integer(v) => self.model.set_integer(vr, v),
                    OldValue::Boolean(v) => self.model.set_boolean(vr, v),
                };
            }
            return Err(self.error(f, format_args!("{e}; the previous values were kept")));
        }
        Ok(Done::Ok)
    }

    fn record_old(&self, meta: &VarMeta, vr: u32, undo: &mut Vec<(u32, OldValue)>) {
        if matches!(
            self.layer.machine,
            MachineState::StepComplete | MachineState::EventMode
        ) && meta.causality == Causality::Parameter
        {
            let old = match self.model.variable(vr).map(|(_, t)| t) {
                Some(VarType::Real) => self.model.get_real(vr).map(OldValue::Real),
                Some(VarType::Integer) => self.model.get_integer(vr).map(OldValue::Integer),
                _ => self.model.get_boolean(vr).map(OldValue::Boolean),
            };
            if let Ok(old) = old {
                undo.push((vr, old));
            }
        }
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Outcome {
        self.set_values(
            Function::SetReal,
            VarType::Real,
            vr,
            values,
            Some,
            |m, r, v| {
                m.set_real(r, v)?;
                // a new value of an input ends its derivatives (FMI 2.0 CS 4.2.1: they
                // apply until the next fmi2SetReal of that input)
                let (order, _) = m.derivative_orders();
                if order > 0
                    && m.variable(r)
                        .is_some_and(|(v, _)| v.causality == Causality::Input)
                {
                    for k in 1..=order {
                        let _ = m.set_input_derivative(r, k, 0.0);
                    }
                }
                Ok(())
            },
        )
    }

    // ----- input and output derivatives --------------------------------------------------

    /// Checks element `i` of a derivative call: `vr[i]` is a Real variable of causality
    /// `causality`, and `order[i]` lies in 1..=`max`.
    fn check_derivative(
        &self,
        f: Function,
        i: usize,
        vr: u32,
        order: i32,
        causality: Causality,
        max: u32,
    ) -> Outcome<&'static VarMeta> {
        let Some((meta, ty)) = self.model.variable(vr) else {
            return Err(self.access_error(f, i, vr, VarType::Real, AccessError::UnknownReference));
        };
        if ty != VarType::Real {
            return Err(self.access_error(
                f,
                i,
                vr,
                VarType::Real,
                AccessError::WrongType { actual: ty },
            ));
        }
        if meta.causality != causality {
            let what = if causality == Causality::Input {
                "input"
            } else {
                "output"
            };
            return Err(self.error(
                f,
                format_args!(
                    "vr[{i}] = {vr} ({}) has causality {:?}, not {what}: only {what}s have {what} derivatives",
                    meta.name, meta.causality
                ),
            ));
        }
        if order < 1 || order as u32 > max {
            return Err(self.error(
                f,
                format_args!(
                    "order[{i}] = {order} for vr[{i}] = {vr} ({}) is not available: this FMU supports orders 1..{max}",
                    meta.name
                ),
            ));
        }
        Ok(meta)
    }

    /// `fmi2SetRealInputDerivatives`: checks the whole array (lengths, every element:
    /// input, order, finite value), then hands the derivatives to the model; they apply
    /// from the current time over the next `fmi2DoStep` ([`servo_model::model::Model::set_input_derivative`]).
    pub fn set_real_input_derivatives(
        &mut self,
        vr: &[u32],
        order: &[i32],
        values: &[f64],
    ) -> Outcome {
        let f = Function::SetRealInputDerivatives;
        let (max, _) = self.model.derivative_orders();
        if max == 0 {
            // a capability not offered: fmi2Error in every state, as `unsupported`
            return self.unsupported(f, "canInterpolateInputs");
        }
        self.call(f, |this| {
            this.lengths(f, vr.len(), values.len())?;
            this.lengths(f, vr.len(), order.len())?;
            for (i, ((&r, &k), &v)) in vr.iter().zip(order).zip(values).enumerate() {
                let meta = this.check_derivative(f, i, r, k, Causality::Input, max)?;
                if !v.is_finite() {
                    return Err(this.error(
                        f,
                        format_args!(
                            "value[{i}] = {v} (order {k} derivative of {}, vr {r}) is not a finite number; nothing was set",
                            meta.name
                        ),
                    ));
                }
            }
            for (i, ((&r, &k), &v)) in vr.iter().zip(order).zip(values).enumerate() {
                if let Err(e) = this.model.set_input_derivative(r, k as u32, v) {
                    let name = this.model.variable(r).map_or("?", |(m, _)| m.name);
                    return Err(this.error(
                        f,
                        format_args!("vr[{i}] = {r} ({name}), order {k}: {e}"),
                    ));
                }
            }
            Ok(Done::Ok)
        })
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J dv_known` at the current point, J the
    /// exact Jacobian of the unknowns (Real outputs; in Model Exchange also state
    /// derivatives) with respect to the knowns (Real inputs; in Model Exchange also
    /// continuous states), from the model's own equations by dual numbers
    /// ([`servo_model::model::ModelExchange::directional`]). Co-Simulation: the Jacobian of the
    /// outputs with respect to the inputs at the current communication point (0 where an
    /// output has no direct feedthrough). In Initialization Mode the Jacobian of the initial
    /// unknowns with respect to the Real inputs ([`Self::directional_state`]). Allocates
    /// its scratch (not a step's hot path).
    pub fn get_directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Outcome {
        let f = Function::GetDirectionalDerivative;
        if !self.model.provides_directional_derivative() {
            return self.unsupported(f, "providesDirectionalDerivative");
        }
        self.call(f, |this| {
            this.directional_state(f)?;
            this.directional_product(f, unknown, known, dv_known, dv_unknown)
        })
    }

    /// `fmi3GetAdjointDerivative`: `sensitivity = seed^T J`, J as for
    /// [`Self::get_directional_derivative`] (rows: the unknowns, columns: the knowns), one
    /// column per known from the same dual-number pass.
    pub fn get_adjoint_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Outcome {
        let f = Function::GetAdjointDerivative;
        if !self.model.provides_directional_derivative() {
            return self.unsupported(f, "providesAdjointDerivatives");
        }
        self.call(f, |this| {
            this.directional_state(f)?;
            this.lengths(f, unknown.len(), seed.len())?;
            this.lengths(f, known.len(), sensitivity.len())?;
            if let Some((i, v)) = seed.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(this.error(
                    f,
                    format_args!(
                        "seed[{i}] = {v} (seed of unknowns[{i}] = {}) is not a finite number",
                        unknown[i]
                    ),
                ));
            }
            let mut column = vec![0.0; unknown.len()];
            let mut status = Done::Ok;
            for (&k, out) in known.iter().zip(sensitivity.iter_mut()) {
                status = status.worst(this.directional_product(
                    f,
                    unknown,
                    std::slice::from_ref(&k),
                    &[1.0],
                    &mut column,
                )?);
                *out = column.iter().zip(seed).map(|(c, s)| c * s).sum();
            }
            Ok(status)
        })
    }

    /// Directional and adjoint derivatives in every state the table allows. In
    /// Initialization Mode (FMI 2.0 section 2.1.9, FMI 3.0.2 section 3.2.3: the Jacobian of
    /// the initial unknowns with respect to the knowns of `InitialUnknowns`) the point is
    /// the one the start values and inputs give (the outputs are recomputed first).
    fn directional_state(&mut self, f: Function) -> Outcome<()> {
        if self.layer.machine == MachineState::InitializationMode {
            self.refresh(f)?;
        }
        Ok(())
    }

    /// Initialization Mode: a known that the Jacobian of the initial unknowns does not
    /// provide (a state, an initial unknown itself; a parameter, whose partial derivatives
    /// the model does not compute), or a state as unknown (its start value does not follow
    /// the inputs: 0). A refusal is a Discard: the instance stays usable.
    fn init_operand(&self, f: Function, known: bool, i: usize, vr: u32) -> Outcome<bool> {
        let me_rows = self.model.me_variables();
        let n_table = self.model.variable_count() - me_rows.len();
        let me_kind = (vr as usize)
            .checked_sub(n_table)
            .and_then(|k| me_rows.get(k))
            .map(|v| v.kind);
        let arg = (self.face.arg)(if known { "vKnown_ref" } else { "vUnknown_ref" });
        match (known, me_kind) {
            (true, Some(_)) => Err(self.discard(
                f,
                format_args!(
                    "{arg}[{i}] = {vr}: in Initialization Mode the continuous states and their derivatives are initial unknowns (initial = calculated), not knowns; the knowns there are the Real inputs"
                ),
            )),
            (true, None) => match self.model.variable(vr) {
                Some((meta, _)) if meta.causality == Causality::Parameter => Err(self.discard(
                    f,
                    format_args!(
                        "{arg}[{i}] = {vr} ({}): the Jacobian of the initial unknowns is provided with respect to the Real inputs, not to parameters (differentiate by finite differences of fmi2SetReal/fmi3SetFloat64)",
                        meta.name
                    ),
                )),
                _ => Ok(false),
            },
            (false, Some(MeKind::State { .. })) => Ok(true),
            _ => Ok(false),
        }
    }

    /// `dv_unknown = J dv_known` (the body of the directional derivative; the state check
    /// is the caller's).
    fn directional_product(
        &self,
        f: Function,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Outcome {
        let arg = self.face.arg;
        self.lengths(f, known.len(), dv_known.len())?;
        self.lengths(f, unknown.len(), dv_unknown.len())?;
        let me = self.layer.interface == Interface::ModelExchange;
        let (n_states, _) = self.model.me_sizes();
        let n_table = self.model.variable_count();
        let mut ds = vec![0.0; n_states];
        let mut du = vec![0.0; n_table];
        let (known_arg, unknown_arg) = (arg("vKnown_ref"), arg("vUnknown_ref"));
        let init = self.layer.machine == MachineState::InitializationMode;
        for (i, (&vr, &dv)) in known.iter().zip(dv_known).enumerate() {
            if init {
                self.init_operand(f, true, i, vr)?;
            }
            let slot = self.directional_operand(f, known_arg, i, vr, me, true)?;
            if !dv.is_finite() {
                return Err(self.error(
                    f,
                    format_args!(
                        "{}[{i}] = {dv} (seed of {}[{i}] = {vr}) is not a finite number",
                        arg("dvKnown"),
                        arg("vKnown_ref")
                    ),
                ));
            }
            match slot {
                Operand::Row(r) => du[r] += dv,
                Operand::State(k) => ds[k] += dv,
            }
        }
        for (i, &vr) in unknown.iter().enumerate() {
            // Initialization Mode: a state (ME) is an initial unknown, tangent 0
            if !(init && me && self.init_operand(f, false, i, vr)?) {
                self.directional_operand(f, unknown_arg, i, vr, me, false)?;
            }
        }
        let mut d_der = vec![0.0; n_states];
        // Initialization Mode: the outputs follow the inputs at the start point in both
        // interfaces (the Model Exchange view; the states do not follow the inputs)
        if let Err(e) =
            self.model
                .directional(!me && !init, &ds, &du, &mut d_der, unknown, dv_unknown)
        {
            // the point is outside the model's domain (e.g. beyond a barrier): Discard,
            // the instance stays usable
            return Err(self.discard(f, format_args!("at t = {} s: {e}", self.time())));
        }
        // as fmi2GetReal: a non-finite value (extreme seeds or states) comes with a Warning
        if let Some((i, v)) = dv_unknown.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Ok(self.warning(
                f,
                format_args!(
                    "{}[{i}] = {v} ({}[{i}] = {}) is not a finite number (t = {} s)",
                    arg("dvUnknown"),
                    arg("vUnknown_ref"),
                    unknown[i],
                    self.time()
                ),
            ));
        }
        Ok(Done::Ok)
    }

    /// Classifies operand `i` of fmi2GetDirectionalDerivative: a known (`known`) must be a
    /// Real input or, in Model Exchange, a continuous state; an unknown a Real output or,
    /// in Model Exchange, a state derivative. `Err` (logged) names the argument, the value
    /// reference, the variable and what it is.
    fn directional_operand(
        &self,
        f: Function,
        arg: &str,
        i: usize,
        vr: u32,
        me: bool,
        known: bool,
    ) -> Outcome<Operand> {
        let Some((meta, ty)) = self.model.variable(vr) else {
            return Err(self.error(
                f,
                format_args!("{arg}[{i}] = {vr} is not a value reference of this FMU"),
            ));
        };
        let row = vr as usize;
        // the ME rows follow the variable table (value reference = table length + k)
        let me_rows = self.model.me_variables();
        let n_table = self.model.variable_count() - me_rows.len();
        let me_kind = row
            .checked_sub(n_table)
            .and_then(|k| me_rows.get(k))
            .map(|v| v.kind);
        let ok = match (known, me_kind) {
            (true, None) => (ty == VarType::Real && meta.causality == Causality::Input)
                .then_some(Operand::Row(row)),
            (true, Some(MeKind::State { index, .. })) => me.then_some(Operand::State(index)),
            (false, None) => (ty == VarType::Real && meta.causality == Causality::Output)
                .then_some(Operand::Row(row)),
            (false, Some(MeKind::Derivative { index })) => me.then_some(Operand::State(index)),
            _ => None,
        };
        ok.ok_or_else(|| {
            let allowed = match (known, me) {
                (true, true) => "a Real input or a continuous state",
                (true, false) => "a Real input (Co-Simulation: the states are not knowns)",
                (false, true) => "a Real output or a state derivative",
                (false, false) => "a Real output (Co-Simulation)",
            };
            self.error(
                f,
                format_args!(
                    "{arg}[{i}] = {vr} ({}, causality {:?}) is not {allowed}",
                    meta.name, meta.causality
                ),
            )
        })
    }

    /// `fmi2GetRealOutputDerivatives`: the exact derivatives from the model's equations at
    /// the current time ([`servo_model::model::Model::output_derivative`]).
    pub fn get_real_output_derivatives(
        &mut self,
        vr: &[u32],
        order: &[i32],
        out: &mut [f64],
    ) -> Outcome {
        let f = Function::GetRealOutputDerivatives;
        let (_, max) = self.model.derivative_orders();
        if max == 0 && self.face.version == Version::Fmi2 {
            // FMI 2.0: a capability not offered is refused in every state
            return self.unsupported_order(f);
        }
        self.call(f, |this| {
            // FMI 3.0: the state table first (fmi3GetOutputDerivatives is a Co-Simulation
            // function of Step Mode), then the capability
            if max == 0 {
                return Err(this.error(
                    f,
                    format_args!("not supported by this FMU (maxOutputDerivativeOrder is 0 in modelDescription.xml)"),
                ));
            }
            this.lengths(f, vr.len(), out.len())?;
            this.lengths(f, vr.len(), order.len())?;
            for (i, (&r, &k)) in vr.iter().zip(order).enumerate() {
                this.check_derivative(f, i, r, k, Causality::Output, max)?;
            }
            let mut status = Done::Ok;
            for (i, ((&r, &k), o)) in vr.iter().zip(order).zip(out.iter_mut()).enumerate() {
                let name = this.model.variable(r).map_or("?", |(m, _)| m.name);
                match this.model.output_derivative(r, k as u32) {
                    // as fmi2GetReal: a non-finite value (extreme inputs) comes with a Warning
                    Ok(v) if !v.is_finite() && status == Done::Ok => {
                        *o = v;
                        status = this.warning(
                            f,
                            format_args!(
                                "vr[{i}] = {r} ({name}), order {k} = {v} is not a finite number (t = {} s)",
                                this.time()
                            ),
                        );
                    }
                    Ok(v) => *o = v,
                    Err(e) => {
                        return Err(this.error(
                            f,
                            format_args!(
                                "vr[{i}] = {r} ({name}), order {k}, at t = {} s: {e}",
                                this.time()
                            ),
                        ));
                    }
                }
            }
            Ok(status)
        })
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Outcome {
        let real = |v: i32| Some(f64::from(v));
        self.set_values(
            Function::SetInteger,
            VarType::Integer,
            vr,
            values,
            real,
            |m, r, v| m.set_integer(r, v),
        )
    }

    /// Booleans as `fmi2Boolean`: any nonzero value is true.
    pub fn set_boolean<B: FmiBoolean>(&mut self, vr: &[u32], values: &[B]) -> Outcome {
        self.set_values(
            Function::SetBoolean,
            VarType::Boolean,
            vr,
            values,
            |_| None,
            |m, r, v: B| m.set_boolean(r, v != B::default()),
        )
    }

    /// The one Set: checks the whole array (lengths, then every element: type,
    /// settability, finite, range), then applies it, then revalidates tunable changes.
    /// `real`: the value as a number for the checks (None: Booleans).
    pub(super) fn set_values<T: Copy + fmt::Display>(
        &mut self,
        f: Function,
        ty: VarType,
        vr: &[u32],
        values: &[T],
        real: fn(T) -> Option<f64>,
        set: fn(&mut dyn DynModel, u32, T) -> Result<(), AccessError>,
    ) -> Outcome {
        self.call(f, |this| {
            this.lengths(f, vr.len(), values.len())?;
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                this.check_settable(f, i, r, ty, real(v), &v)?;
            }
            let mut undo = Vec::new();
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                if let Some((meta, _)) = this.model.variable(r) {
                    this.record_old(meta, r, &mut undo);
                }
                if let Err(e) = set(&mut *this.model, r, v) {
                    return Err(this.access_error(f, i, r, ty, e));
                }
            }
            this.layer.dirty |= !vr.is_empty();
            this.revalidate(f, undo)
        })
    }

    // ----- FMU states --------------------------------------------------------------------

    fn check_snapshot(&self, f: Function, s: &Snapshot) -> Outcome<()> {
        if !s.cookie_ok() {
            return Err(self.error(f, format_args!("the FMU state is not a state of this FMU")));
        }
        if s.layer.interface != self.layer.interface {
            return Err(self.error(
                f,
                format_args!(
                    "the FMU state was taken from an instance of {}, this instance serves {}",
                    (self.face.interface_name)(s.layer.interface),
                    self.interface_name()
                ),
            ));
        }
        if s.guid() != self.guid {
            let own = format!("{} with GUID {}", self.model_identifier(), self.guid);
            return Err(self.error(
                f,
                format_args!(
                    "the FMU state belongs to another model (GUID {}, this instance is {own})",
                    s.guid()
                ),
            ));
        }
        Ok(())
    }

    fn take_snapshot(&self) -> Snapshot {
        Snapshot::new(
            self.guid.clone(),
            self.layer.clone(),
            self.model.clone_box(),
        )
    }

    /// `fmi2GetFMUstate` with `*state == NULL`: a new snapshot.
    pub fn get_fmu_state(&mut self) -> Outcome<Snapshot> {
        self.call(Function::GetFMUstate, |this| Ok(this.take_snapshot()))
    }

    /// `fmi2GetFMUstate` with an existing snapshot: overwrite it.
    pub fn get_fmu_state_into(&mut self, s: &mut Snapshot) -> Outcome {
        let f = Function::GetFMUstate;
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            *s = this.take_snapshot();
            Ok(Done::Ok)
        })
    }

    /// `fmi2SetFMUstate`: restores model and layer state (also from StepFailed / Error).
    pub fn set_fmu_state(&mut self, s: &Snapshot) -> Outcome {
        let f = Function::SetFMUstate;
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            if !(this.face.states)(s.layer.interface).contains(&s.layer.machine) {
                return Err(this.error(
                    f,
                    format_args!(
                        "the FMU state is in state {}, which is not a state of {}",
                        (this.face.state_name)(s.layer.machine),
                        this.interface_name()
                    ),
                ));
            }
            this.model = s.model.clone_box();
            this.layer = s.layer.clone();
            this.pending_stop = None;
            Ok(Done::Ok)
        })
    }

    /// The state check of `fmi2FreeFMUstate` (the export layer frees the memory).
    pub fn free_fmu_state(&mut self, s: &Snapshot) -> Outcome {
        let f = Function::FreeFMUstate;
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            Ok(Done::Ok)
        })
    }

    /// The byte image of a snapshot (for `fmi2SerializedFMUstateSize` and
    /// `fmi2SerializeFMUstate`).
    pub fn serialize_fmu_state(&mut self, f: Function, s: &Snapshot) -> Outcome<Vec<u8>> {
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            match snapshot::encode_payload(&s.layer, &*s.model) {
                Ok(payload) => Ok(snapshot::encode_image(&this.guid, &payload)),
                Err(e) => Err(this.error(f, format_args!("cannot serialize the state: {e}"))),
            }
        })
    }

    /// `fmi2DeSerializeFMUstate` into a new snapshot.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Outcome<Snapshot> {
        let f = Function::DeSerializeFMUstate;
        self.call(f, |this| this.decode_state(f, bytes))
    }

    fn decode_state(&self, f: Function, bytes: &[u8]) -> Outcome<Snapshot> {
        let decoded = snapshot::decode_image(bytes, &self.guid).and_then(snapshot::decode_payload);
        let (layer, model_bytes) = match decoded {
            Ok(x) => x,
            Err(e) => {
                return Err(self.error(
                    f,
                    format_args!("refused a serialized state of {} bytes: {e}", bytes.len()),
                ))
            }
        };
        // the interface check of every other state function, here already: a state that
        // could not be serialized, set or freed again must not be handed out
        if layer.interface != self.layer.interface {
            return Err(self.error(
                f,
                format_args!(
                    "refused a serialized state of {} bytes: it was taken from an instance of {}, \
                     this instance serves {}",
                    bytes.len(),
                    (self.face.interface_name)(layer.interface),
                    self.interface_name()
                ),
            ));
        }
        if !(self.face.states)(layer.interface).contains(&layer.machine) {
            return Err(self.error(
                f,
                format_args!(
                    "refused a serialized state of {} bytes: state {} is not a state of {}",
                    bytes.len(),
                    (self.face.state_name)(layer.machine),
                    self.interface_name()
                ),
            ));
        }
        let mut model = self.model.clone_box();
        if let Err(e) = model.deserialize_from(model_bytes) {
            return Err(self.error(
                f,
                format_args!(
                    "refused a serialized state of {} bytes: cannot decode the model: {e}",
                    bytes.len()
                ),
            ));
        }
        Ok(Snapshot::new(self.guid.clone(), layer, model))
    }

    /// `fmi2DeSerializeFMUstate` into an existing snapshot.
    pub fn deserialize_fmu_state_into(&mut self, bytes: &[u8], s: &mut Snapshot) -> Outcome {
        let f = Function::DeSerializeFMUstate;
        self.call(f, |this| {
            this.check_snapshot(f, s)?;
            *s = this.decode_state(f, bytes)?;
            Ok(Done::Ok)
        })
    }
}

enum OldValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}
