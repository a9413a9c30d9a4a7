//! The safe core of one FMU instance: any `Box<dyn DynModel>` behind the state machine of
//! its face ([`super::face::Face`]), settability rules, time keeping, logging and FMU
//! states. No pointers, no FFI, no FMI version: the export layer of a face converts C
//! arguments into slices and calls these methods.
//!
//! Every public call runs through [`Instance::call`]: the state-table check, the body, then
//! [`Instance::settle`] (an `Err(Failure::Error)` moves the instance to
//! [`MachineState::Error`]). A [`Failure`] exists only with its logged message
//! ([`Instance::error`], [`Instance::discard`]), which names the function, the offending
//! argument / value reference / value.

#![forbid(unsafe_code)]

use super::clock::Clock;
use super::face::Face;
use super::layer::{Interface, LayerState};
use super::logger::{Category, Logger};
use super::outcome::{Done, Failure, Outcome, Status};
use super::state::MachineState;
use super::uri::ResourcePath;
use crate::operations::Function;
use servo_model::dyn_model::{AccessError, DynModel};
use servo_model::model::{slow_configuration, ModelError, ModelWarning};
use servo_model::variables::{Causality, VarType};
use std::fmt;

/// An FMI Boolean in memory: a C `int` (FMI 2.0's `fmi2Boolean`) or a C `bool`, one byte
/// (FMI 3.0's `fmi3Boolean`). Any nonzero value reads as true; true is written as 1.
pub trait FmiBoolean: Copy + Default + PartialEq + From<bool> + fmt::Display {}
impl FmiBoolean for std::ffi::c_int {}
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
    /// The FMI version's names, state tables and policy ([`super::face`]).
    pub(super) face: &'static dyn Face,
    /// Co-Simulation with events (the importer's choice at instantiation, where the face
    /// offers it): Event Mode is used after initialization and after a step that needs
    /// event handling (`eventModeUsed`), and a step may return early at an event
    /// (`earlyReturnAllowed`). False unless set.
    pub(crate) event_mode_used: bool,
    pub(crate) early_return_allowed: bool,
    /// Co-Simulation with events: why the model stopped in a step that returned early (the
    /// next event update asks to terminate).
    pub(crate) pending_stop: Option<ModelError>,
    /// Room for the full continuous-state vector (FMI 3.0 lists a part of it, see
    /// [`super::array_view`]), allocated once here so that the ME calls allocate nothing.
    pub(super) me_scratch: Vec<f64>,
}

impl Instance {
    /// A new instance of `interface` under `face`, in state Instantiated. `model` must be
    /// in its start state.
    pub fn new(
        face: &'static dyn Face,
        interface: Interface,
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
            layer: LayerState {
                interface,
                ..LayerState::default()
            },
            outputs,
            face,
            event_mode_used: false,
            early_return_allowed: false,
            pending_stop: None,
            me_scratch,
        }
    }

    /// The face (FMI version) this instance serves.
    pub fn face(&self) -> &'static dyn Face {
        self.face
    }

    /// The exported C name of `f` under this instance's face.
    pub fn fname(&self, f: Function) -> &'static str {
        self.face.name(f)
    }

    /// The name of the current state under this instance's face.
    pub(crate) fn machine_name(&self) -> &'static str {
        self.face.state_name(self.layer.machine)
    }

    /// The name of this instance's interface under its face.
    pub(crate) fn interface_name(&self) -> &'static str {
        self.face.interface_name(self.layer.interface)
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

    pub(super) fn info(&self, f: Function, args: fmt::Arguments<'_>) {
        self.logger.log(
            Status::Ok,
            Category::Events,
            format_args!("{}: {args}", self.fname(f)),
        );
    }

    /// The state-table check of the instance's interface (the face's column of the
    /// operation table, [`crate::operations`]): `Err(Error)` (logged) if `f` is illegal now.
    pub fn begin(&self, f: Function) -> Outcome<()> {
        let s = self.layer.machine;
        let i = self.layer.interface;
        if self.face.allowed(i, f, s) {
            Ok(())
        } else if !self.face.of_interface(i, f) {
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
    pub(super) fn phase(&self) -> Option<super::state::Phase> {
        self.face.phase(self.layer.interface, self.layer.machine)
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
    pub(super) fn unsupported_order(&mut self, f: Function) -> Outcome {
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
        let n = if self.face.trailing_vrs() {
            let t = self.trailing_vrs();
            (t.first_event_indicator + t.event_indicators) as usize
        } else {
            self.model.variable_count()
        };
        match e {
            AccessError::UnknownReference => match self.trailing_name(vr) {
                Some(name) => self.error(
                    f,
                    format_args!(
                        "value reference {}[{i}] = {vr} ({name}) is a Float64 variable, not {}",
                        self.face.arg("vr"),
                        self.face.type_name(wanted)
                    ),
                ),
                None => self.error(
                    f,
                    format_args!(
                        "unknown value reference {}[{i}] = {vr} (this model has value references 0..{})",
                        self.face.arg("vr"),
                        n.saturating_sub(1)
                    ),
                ),
            },
            AccessError::WrongType { actual } => {
                let name = self.model.variable(vr).map_or("?", |(m, _)| m.name);
                self.error(
                    f,
                    format_args!(
                        "value reference {}[{i}] = {vr} ({name}) is a {} variable, not {}",
                        self.face.arg("vr"),
                        self.type_name_of(vr, actual),
                        self.face.type_name(wanted)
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
                    let done = this.warning_status(f, w);
                    // a run that will take minutes says so once, here, with the figures
                    let de = this.model.info().default_experiment;
                    let stop = this.layer.stop_time.unwrap_or(de.stop_time);
                    let slow = slow_configuration(this.model.solver_step(), t0, stop, de.step_size);
                    Ok(match slow {
                        Some(w) => this.warning(f, format_args!("{w}")),
                        None => done,
                    })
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
}
