//! The safe core of one FMU instance: any `Box<dyn DynModel>` behind the FMI 2.0 CS state
//! machine, settability rules, time keeping, logging and FMU states. No pointers, no FFI:
//! the export layer converts C arguments into slices and calls these methods.
//!
//! Every method that returns [`Status::Error`] has logged a message naming the function,
//! the offending argument / value reference / value, and has moved the instance to
//! [`MachineState::Error`].

use super::clock::{time_tolerance, Clock};
use super::logger::{Category, Logger};
use super::snapshot::{self, Snapshot};
use super::state::{Function, MachineState, Status};
use super::types;
use super::uri::ResourcePath;
use crate::dyn_model::{settable, AccessError, DynModel};
use crate::model::{ModelError, ModelWarning, StepResult};
use crate::variables::{Causality, VarMeta, VarType};
use serde::{Deserialize, Serialize};
use std::fmt;

/// The layer's part of an instance state (saved in snapshots next to the model).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LayerState {
    pub machine: MachineState,
    pub clock: Clock,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Stored, not used: the models are fixed-step.
    pub tolerance: Option<f64>,
    /// The model asked to stop (`fmi2GetBooleanStatus(fmi2Terminated)`).
    pub terminated: bool,
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub last_successful_time: f64,
    /// A Set happened since the last `calculate_values` (lazy direct feedthrough).
    pub dirty: bool,
}

impl Default for LayerState {
    fn default() -> Self {
        LayerState {
            machine: MachineState::Instantiated,
            clock: Clock::new(0.0),
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            terminated: false,
            last_successful_time: 0.0,
            dirty: false,
        }
    }
}

impl LayerState {
    /// Plausibility of a decoded layer state.
    pub fn validate(&self) -> Result<(), String> {
        if !self.machine.restorable() {
            return Err(format!("state {} cannot be restored", self.machine));
        }
        if !self.clock.is_valid() {
            return Err(format!("invalid time {:?}", self.clock));
        }
        if !self.start_time.is_finite() || !self.last_successful_time.is_finite() {
            return Err(format!(
                "non-finite start time {} or last successful time {}",
                self.start_time, self.last_successful_time
            ));
        }
        if self.stop_time.is_some_and(|s| s.is_nan()) || self.tolerance.is_some_and(|t| t.is_nan())
        {
            return Err("NaN stop time or tolerance".into());
        }
        Ok(())
    }
}

/// One FMU instance.
pub struct Instance {
    model: Box<dyn DynModel>,
    guid: String,
    logger: Logger,
    resource: Option<ResourcePath>,
    layer: LayerState,
    /// Value references of the Real outputs (checked for finiteness after every step).
    outputs: Vec<u32>,
    /// The Real parameter `solver.step` (internal fixed step), if the model has one.
    solver_step: Option<u32>,
}

/// The most internal solver steps one `fmi2DoStep` may take (`h / solver.step`): beyond it
/// the call would not return for minutes or hours (a tiny `solver.step` such as 1e-300, or
/// a huge `h`), so the step is refused with fmi2Error instead of hanging the host.
pub const MAX_INTERNAL_STEPS: f64 = 1e7;

/// Result of the inner steps of a call: `Err(status)` stops the call with that status (the
/// message has been logged).
type Flow<T = ()> = Result<T, Status>;

fn done(r: Flow<Status>) -> Status {
    r.unwrap_or_else(|s| s)
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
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
        let mut outputs = Vec::new();
        let mut solver_step = None;
        for vr in 0..model.variable_count() as u32 {
            if let Some((meta, VarType::Real)) = model.variable(vr) {
                if meta.causality == Causality::Output {
                    outputs.push(vr);
                } else if meta.causality == Causality::Parameter && meta.name == "solver.step" {
                    solver_step = Some(vr);
                }
            }
        }
        Instance {
            model,
            guid,
            logger,
            resource,
            layer: LayerState::default(),
            outputs,
            solver_step,
        }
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

    /// Logs an error `"<function>: <message>"` and moves to the Error state (Fatal stays).
    pub fn error(&mut self, f: Function, args: fmt::Arguments<'_>) -> Status {
        self.logger
            .status(Status::Error, format_args!("{f}: {args}"));
        if self.layer.machine != MachineState::Fatal {
            self.layer.machine = MachineState::Error;
        }
        Status::Error
    }

    fn warn(&self, f: Function, w: &ModelWarning) {
        self.logger
            .status(Status::Warning, format_args!("{f}: {w}"));
    }

    fn info(&self, f: Function, args: fmt::Arguments<'_>) {
        self.logger
            .log(Status::Ok, Category::Events, format_args!("{f}: {args}"));
    }

    /// The state-table check: `Err(Error)` (logged, state Error) if `f` is illegal now.
    pub fn begin(&mut self, f: Function) -> Flow {
        let s = self.layer.machine;
        if f.allowed_in(s) {
            Ok(())
        } else {
            Err(self.error(f, format_args!("illegal call in state {s}")))
        }
    }

    /// Called by the export layer after catching a panic inside `f`.
    pub fn after_panic(&mut self, f: Function, message: &str) {
        self.error(
            f,
            format_args!("internal error (panic: {message}); the instance is now in state Error, only Reset, SetFMUstate or FreeInstance can continue"),
        );
    }

    /// A capability this FMU does not offer.
    pub fn unsupported(&mut self, f: Function, capability: &str) -> Status {
        self.error(
            f,
            format_args!(
                "not supported by this FMU ({capability} is false in modelDescription.xml)"
            ),
        )
    }

    fn lengths(&mut self, f: Function, nvr: usize, nvalues: usize) -> Flow {
        if nvr == nvalues {
            Ok(())
        } else {
            Err(self.error(
                f,
                format_args!("{nvr} value references but {nvalues} values"),
            ))
        }
    }

    fn access_error(
        &mut self,
        f: Function,
        i: usize,
        vr: u32,
        wanted: VarType,
        e: AccessError,
    ) -> Status {
        let n = self.model.variable_count();
        match e {
            AccessError::UnknownReference => self.error(
                f,
                format_args!("unknown value reference vr[{i}] = {vr} (this model has value references 0..{})", n.saturating_sub(1)),
            ),
            AccessError::WrongType { actual } => {
                let name = self.model.variable(vr).map_or("?", |(m, _)| m.name);
                self.error(
                    f,
                    format_args!(
                        "value reference vr[{i}] = {vr} ({name}) is a {} variable, not {}",
                        type_name(actual),
                        type_name(wanted)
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
    fn refresh(&mut self, f: Function) -> Flow<Status> {
        if !self.layer.dirty
            || !matches!(
                self.layer.machine,
                MachineState::InitializationMode | MachineState::StepComplete
            )
        {
            return Ok(Status::Ok);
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

    fn warning_status(&self, f: Function, w: Option<ModelWarning>) -> Status {
        match w {
            None => Status::Ok,
            Some(w) => {
                self.warn(f, &w);
                Status::Warning
            }
        }
    }

    // ----- life cycle --------------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&[u8]>]) -> Status {
        let f = Function::SetDebugLogging;
        done((|| {
            self.begin(f)?;
            if categories.is_empty() {
                self.logger.set_all(on);
                return Ok(Status::Ok);
            }
            let mut status = Status::Ok;
            for (i, c) in categories.iter().enumerate() {
                match c {
                    None => {
                        status = Status::Warning;
                        self.logger.status(
                            Status::Warning,
                            format_args!("{f}: categories[{i}] is NULL; ignored"),
                        );
                    }
                    Some(name) => {
                        if !self.logger.set_category(name, on) {
                            status = Status::Warning;
                            let known: Vec<&str> =
                                super::logger::LOG_CATEGORIES.iter().map(|c| c.0).collect();
                            self.logger.status(
                                Status::Warning,
                                format_args!(
                                    "{f}: unknown log category categories[{i}] = '{}' ignored (known: {})",
                                    String::from_utf8_lossy(name),
                                    known.join(", ")
                                ),
                            );
                        }
                    }
                }
            }
            Ok(status)
        })())
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        let f = Function::SetupExperiment;
        done((|| {
            self.begin(f)?;
            if !start_time.is_finite() {
                return Err(self.error(f, format_args!("startTime = {start_time} is not finite")));
            }
            // stopTimeDefined with +inf is the same as no stop time
            let stop = stop_time.filter(|s| *s != f64::INFINITY);
            if let Some(stop) = stop {
                if stop.is_nan() || stop < start_time {
                    return Err(self.error(
                        f,
                        format_args!(
                            "stopTime = {stop} is not a time at or after startTime = {start_time}"
                        ),
                    ));
                }
            }
            if let Some(tol) = tolerance {
                self.info(
                    f,
                    format_args!("tolerance = {tol} stored but not used (the model integrates with a fixed step)"),
                );
            }
            self.layer.tolerance = tolerance;
            self.layer.start_time = start_time;
            self.layer.stop_time = stop;
            self.layer.clock = Clock::new(start_time);
            self.layer.last_successful_time = start_time;
            Ok(Status::Ok)
        })())
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        let f = Function::EnterInitializationMode;
        done((|| {
            self.begin(f)?;
            self.layer.machine = MachineState::InitializationMode;
            self.layer.clock = Clock::new(self.layer.start_time);
            self.info(f, format_args!("start time {} s", self.layer.start_time));
            Ok(Status::Ok)
        })())
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let f = Function::ExitInitializationMode;
        done((|| {
            self.begin(f)?;
            let t0 = self.layer.start_time;
            match self.model.exit_initialization(t0) {
                Ok(w) => {
                    self.layer.machine = MachineState::StepComplete;
                    self.layer.clock = Clock::new(t0);
                    self.layer.last_successful_time = t0;
                    self.layer.terminated = false;
                    self.layer.dirty = false;
                    Ok(self.warning_status(f, w))
                }
                Err(e) => {
                    let hint = self.parameter_hint(&e);
                    Err(self.error(f, format_args!("{e}{hint}")))
                }
            }
        })())
    }

    /// For an invalid parameter, the FMI variable(s) it is set through (the models name
    /// their internal fields, e.g. `kb_c1` for `constraint.c1`): the parameters whose
    /// current value is the refused value, narrowed by name if that is ambiguous.
    fn parameter_hint(&self, e: &ModelError) -> String {
        let ModelError::InvalidParameter { name, value, .. } = *e else {
            return String::new();
        };
        let norm = |s: &str| -> String {
            s.chars()
                .filter(char::is_ascii_alphanumeric)
                .map(|c| c.to_ascii_lowercase())
                .collect()
        };
        let last = |s: &str| norm(s.rsplit('.').next().unwrap_or(s));
        let mut by_value: Vec<&'static str> = Vec::new();
        for vr in 0..self.model.variable_count() as u32 {
            let Some((meta, ty)) = self.model.variable(vr) else {
                continue;
            };
            if meta.causality != Causality::Parameter {
                continue;
            }
            if meta.name == name {
                return String::new(); // the message already names the variable
            }
            let v = match ty {
                VarType::Real => self.model.get_real(vr).ok(),
                VarType::Integer => self.model.get_integer(vr).ok().map(f64::from),
                VarType::Boolean => None,
            };
            // 0 stands for +inf in the "0 = none" parameters
            if v.is_some_and(|v| v == value || (v == 0.0 && value == f64::INFINITY)) {
                by_value.push(meta.name);
            }
        }
        let (want, want_last) = (norm(name), last(name));
        let same_last: Vec<_> = by_value
            .iter()
            .copied()
            .filter(|n| last(n) == want_last)
            .collect();
        let similar: Vec<_> = by_value
            .iter()
            .copied()
            .filter(|n| want.ends_with(&last(n)) || norm(n).ends_with(&want_last))
            .collect();
        let names = [same_last, similar, by_value]
            .into_iter()
            .find(|v| !v.is_empty())
            .unwrap_or_default();
        match names.len() {
            0 => String::new(),
            1 => format!(" (variable {})", names[0]),
            _ => format!(" (one of the variables {})", names.join(", ")),
        }
    }

    pub fn terminate(&mut self) -> Status {
        let f = Function::Terminate;
        done((|| {
            self.begin(f)?;
            self.layer.machine = MachineState::Terminated;
            self.info(f, format_args!("terminated at t = {} s", self.time()));
            Ok(Status::Ok)
        })())
    }

    /// Back to exactly the state after instantiation (model start values, layer state);
    /// the logger settings, instance name and resource path are kept.
    pub fn reset(&mut self) -> Status {
        let f = Function::Reset;
        done((|| {
            self.begin(f)?;
            self.model.reset();
            self.layer = LayerState::default();
            self.info(f, format_args!("back to state Instantiated"));
            Ok(Status::Ok)
        })())
    }

    // ----- stepping ----------------------------------------------------------------------

    /// `fmi2DoStep`. Allocates nothing unless it logs.
    pub fn do_step(&mut self, tc: f64, h: f64, _no_set_prior: bool) -> Status {
        let f = Function::DoStep;
        done((|| {
            self.begin(f)?;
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
            if let Some(vr) = self.solver_step {
                let step = self.model.get_real(vr).unwrap_or(f64::NAN);
                if step > 0.0 && h / step > MAX_INTERNAL_STEPS {
                    return Err(self.error(
                        f,
                        format_args!(
                            "communicationStepSize = {h} would take {:.3e} internal steps of solver.step = {step} s \
                             (at most {MAX_INTERNAL_STEPS:e} per call); use a shorter communication step or a larger solver.step",
                            h / step
                        ),
                    ));
                }
            }
            let mut status = Status::Ok;
            if self.layer.dirty {
                // the step holds outputs consistent with the latest inputs (zero-order hold),
                // whether or not the master has read them
                let r = self.model.calculate_values();
                status = self.step_outcome(f, now, h, r)?;
            }
            let mut r = self.model.do_step(now, h);
            if r.is_ok() {
                if let Some(e) = self.non_finite_output(now + h) {
                    r = Err(e);
                }
            }
            status = status.worst(self.step_outcome(f, now, h, r)?);
            self.layer.clock.advance(h);
            self.layer.last_successful_time = self.layer.clock.now();
            self.layer.dirty = false;
            Ok(status)
        })())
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

    fn step_outcome(&mut self, f: Function, now: f64, h: f64, r: StepResult) -> Flow<Status> {
        match r {
            Ok(w) => Ok(self.warning_status(f, w)),
            Err(e @ (ModelError::InvalidParameter { .. } | ModelError::InfeasibleStart { .. })) => {
                Err(self.error(f, format_args!("step [{now}, {}] s: {e}", now + h)))
            }
            Err(e) => {
                let mut t_ok = self.model.last_consistent_time();
                if !t_ok.is_finite() {
                    t_ok = now;
                }
                self.layer.machine = MachineState::StepFailed;
                self.layer.terminated = true;
                self.layer.last_successful_time = t_ok;
                self.logger.status(
                    Status::Discard,
                    format_args!(
                        "{f}: step [{now}, {}] s stopped: {e}. The model stays at t = {t_ok} s \
                         (fmi2Terminated = true, fmi2LastSuccessfulTime = {t_ok})",
                        now + h
                    ),
                );
                Err(Status::Discard)
            }
        }
    }

    // ----- status queries ----------------------------------------------------------------

    fn no_status(&self, f: Function, kind: types::fmi2StatusKind) -> Status {
        self.logger.status(
            Status::Discard,
            format_args!(
                "{f}: status kind {kind} ({}) is not available from this function (no asynchronous steps)",
                status_kind_name(kind)
            ),
        );
        Status::Discard
    }

    pub fn get_status(&mut self, kind: types::fmi2StatusKind) -> Status {
        let f = Function::GetStatus;
        done((|| {
            self.begin(f)?;
            Ok(self.no_status(f, kind))
        })())
    }

    pub fn get_real_status(&mut self, kind: types::fmi2StatusKind, value: &mut f64) -> Status {
        let f = Function::GetRealStatus;
        done((|| {
            self.begin(f)?;
            if kind == types::fmi2LastSuccessfulTime {
                *value = self.layer.last_successful_time;
                Ok(Status::Ok)
            } else {
                Ok(self.no_status(f, kind))
            }
        })())
    }

    pub fn get_integer_status(&mut self, kind: types::fmi2StatusKind) -> Status {
        let f = Function::GetIntegerStatus;
        done((|| {
            self.begin(f)?;
            Ok(self.no_status(f, kind))
        })())
    }

    pub fn get_boolean_status(&mut self, kind: types::fmi2StatusKind, value: &mut bool) -> Status {
        let f = Function::GetBooleanStatus;
        done((|| {
            self.begin(f)?;
            if kind == types::fmi2Terminated {
                *value = self.layer.terminated;
                Ok(Status::Ok)
            } else {
                Ok(self.no_status(f, kind))
            }
        })())
    }

    pub fn get_string_status(&mut self, kind: types::fmi2StatusKind) -> Status {
        let f = Function::GetStringStatus;
        done((|| {
            self.begin(f)?;
            Ok(self.no_status(f, kind))
        })())
    }

    // ----- Get ---------------------------------------------------------------------------

    /// `fmi2GetReal`. Allocates nothing unless it logs.
    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Status {
        let f = Function::GetReal;
        done((|| {
            self.begin(f)?;
            self.lengths(f, vr.len(), out.len())?;
            let status = self.refresh(f)?;
            if let Err((i, e)) = self.model.get_reals(vr, out) {
                return Err(self.access_error(f, i, vr[i], VarType::Real, e));
            }
            // a non-finite value (e.g. outputs after a failed step) comes with a Warning
            let bad = vr.iter().zip(out.iter()).find(|(_, v)| !v.is_finite());
            if let Some((&r, &v)) = bad {
                let name = self.model.variable(r).map_or("?", |(m, _)| m.name);
                self.logger.status(
                    Status::Warning,
                    format_args!(
                        "{f}: {name} (vr {r}) = {v} is not a finite number (state {}, t = {} s; see the previous messages)",
                        self.layer.machine,
                        self.time()
                    ),
                );
                return Ok(status.worst(Status::Warning));
            }
            Ok(status)
        })())
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Status {
        let f = Function::GetInteger;
        done((|| {
            self.begin(f)?;
            self.lengths(f, vr.len(), out.len())?;
            let status = self.refresh(f)?;
            for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
                match self.model.get_integer(r) {
                    Ok(v) => *o = v,
                    Err(e) => return Err(self.access_error(f, i, r, VarType::Integer, e)),
                }
            }
            Ok(status)
        })())
    }

    /// Booleans as `fmi2Boolean` (C int: 1 / 0).
    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [types::fmi2Boolean]) -> Status {
        let f = Function::GetBoolean;
        done((|| {
            self.begin(f)?;
            self.lengths(f, vr.len(), out.len())?;
            let status = self.refresh(f)?;
            for (i, (&r, o)) in vr.iter().zip(out.iter_mut()).enumerate() {
                match self.model.get_boolean(r) {
                    Ok(v) => *o = if v { types::fmi2True } else { types::fmi2False },
                    Err(e) => return Err(self.access_error(f, i, r, VarType::Boolean, e)),
                }
            }
            Ok(status)
        })())
    }

    /// The models have no String variables: any value reference is unknown.
    pub fn get_string(&mut self, vr: &[u32]) -> Status {
        self.no_strings(Function::GetString, vr)
    }

    pub fn set_string(&mut self, vr: &[u32]) -> Status {
        self.no_strings(Function::SetString, vr)
    }

    fn no_strings(&mut self, f: Function, vr: &[u32]) -> Status {
        done((|| {
            self.begin(f)?;
            if let Some(&r) = vr.first() {
                let what = match self.model.variable(r) {
                    Some((m, t)) => format!(" ({} is a {} variable)", m.name, type_name(t)),
                    None => String::new(),
                };
                return Err(self.error(
                    f,
                    format_args!("unknown value reference vr[0] = {r}: this model has no String variables{what}"),
                ));
            }
            Ok(Status::Ok)
        })())
    }

    // ----- Set ---------------------------------------------------------------------------

    /// Checks one element of a Set array: the variable exists, has the right type, may be
    /// set in the current state, and (for parameters) respects min/max.
    fn check_settable(
        &mut self,
        f: Function,
        i: usize,
        vr: u32,
        wanted: VarType,
        value: Option<f64>,
        shown: &dyn fmt::Display,
    ) -> Flow<&'static VarMeta> {
        let state = self.layer.machine;
        let Some((meta, ty)) = self.model.variable(vr) else {
            return Err(self.access_error(f, i, vr, wanted, AccessError::UnknownReference));
        };
        if ty != wanted {
            return Err(self.access_error(f, i, vr, wanted, AccessError::WrongType { actual: ty }));
        }
        let may = state.phase().is_some_and(|p| settable(meta, p));
        if !may {
            return Err(self.error(
                f,
                format_args!(
                    "variable {} (vr {vr}, causality {:?}, variability {:?}) cannot be set in state {state}; nothing was set",
                    meta.name, meta.causality, meta.variability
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
                if let Some(min) = meta.min.filter(|m| v < *m) {
                    return Err(self.error(
                        f,
                        format_args!(
                            "{} (vr {vr}) = {shown} is below its min = {min}; nothing was set",
                            meta.name
                        ),
                    ));
                }
                if let Some(max) = meta.max.filter(|m| v > *m) {
                    return Err(self.error(
                        f,
                        format_args!(
                            "{} (vr {vr}) = {shown} is above its max = {max}; nothing was set",
                            meta.name
                        ),
                    ));
                }
            }
        }
        Ok(meta)
    }

    /// After tunable parameters changed in StepComplete: the model must still validate,
    /// else the old values come back.
    fn revalidate(&mut self, f: Function, undo: Vec<(u32, OldValue)>) -> Flow<Status> {
        if undo.is_empty() {
            return Ok(Status::Ok);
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
        Ok(Status::Ok)
    }

    fn record_old(&self, meta: &VarMeta, vr: u32, undo: &mut Vec<(u32, OldValue)>) {
        if self.layer.machine == MachineState::StepComplete
            && meta.causality == Causality::Parameter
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

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Status {
        let f = Function::SetReal;
        done((|| {
            self.begin(f)?;
            self.lengths(f, vr.len(), values.len())?;
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                self.check_settable(f, i, r, VarType::Real, Some(v), &v)?;
            }
            let mut undo = Vec::new();
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                if let Some((meta, _)) = self.model.variable(r) {
                    self.record_old(meta, r, &mut undo);
                }
                if let Err(e) = self.model.set_real(r, v) {
                    return Err(self.access_error(f, i, r, VarType::Real, e));
                }
            }
            self.layer.dirty |= !vr.is_empty();
            self.revalidate(f, undo)
        })())
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Status {
        let f = Function::SetInteger;
        done((|| {
            self.begin(f)?;
            self.lengths(f, vr.len(), values.len())?;
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                self.check_settable(f, i, r, VarType::Integer, Some(v as f64), &v)?;
            }
            let mut undo = Vec::new();
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                if let Some((meta, _)) = self.model.variable(r) {
                    self.record_old(meta, r, &mut undo);
                }
                if let Err(e) = self.model.set_integer(r, v) {
                    return Err(self.access_error(f, i, r, VarType::Integer, e));
                }
            }
            self.layer.dirty |= !vr.is_empty();
            self.revalidate(f, undo)
        })())
    }

    /// Booleans as `fmi2Boolean`: any nonzero value is true.
    pub fn set_boolean(&mut self, vr: &[u32], values: &[types::fmi2Boolean]) -> Status {
        let f = Function::SetBoolean;
        done((|| {
            self.begin(f)?;
            self.lengths(f, vr.len(), values.len())?;
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                self.check_settable(f, i, r, VarType::Boolean, None, &v)?;
            }
            let mut undo = Vec::new();
            for (i, (&r, &v)) in vr.iter().zip(values).enumerate() {
                if let Some((meta, _)) = self.model.variable(r) {
                    self.record_old(meta, r, &mut undo);
                }
                if let Err(e) = self.model.set_boolean(r, v != 0) {
                    return Err(self.access_error(f, i, r, VarType::Boolean, e));
                }
            }
            self.layer.dirty |= !vr.is_empty();
            self.revalidate(f, undo)
        })())
    }

    // ----- FMU states --------------------------------------------------------------------

    fn check_snapshot(&mut self, f: Function, s: &Snapshot) -> Flow {
        if !s.cookie_ok() {
            return Err(self.error(f, format_args!("the FMU state is not a state of this FMU")));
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
    pub fn get_fmu_state(&mut self) -> Result<Snapshot, Status> {
        self.begin(Function::GetFMUstate)?;
        Ok(self.take_snapshot())
    }

    /// `fmi2GetFMUstate` with an existing snapshot: overwrite it.
    pub fn get_fmu_state_into(&mut self, s: &mut Snapshot) -> Status {
        let f = Function::GetFMUstate;
        done((|| {
            self.begin(f)?;
            self.check_snapshot(f, s)?;
            *s = self.take_snapshot();
            Ok(Status::Ok)
        })())
    }

    /// `fmi2SetFMUstate`: restores model and layer state (also from StepFailed / Error).
    pub fn set_fmu_state(&mut self, s: &Snapshot) -> Status {
        let f = Function::SetFMUstate;
        done((|| {
            self.begin(f)?;
            self.check_snapshot(f, s)?;
            self.model = s.model.clone_box();
            self.layer = s.layer.clone();
            Ok(Status::Ok)
        })())
    }

    /// The state check of `fmi2FreeFMUstate` (the export layer frees the memory).
    pub fn free_fmu_state(&mut self, s: &Snapshot) -> Status {
        let f = Function::FreeFMUstate;
        done((|| {
            self.begin(f)?;
            self.check_snapshot(f, s)?;
            Ok(Status::Ok)
        })())
    }

    /// The byte image of a snapshot (for `fmi2SerializedFMUstateSize` and
    /// `fmi2SerializeFMUstate`).
    pub fn serialize_fmu_state(&mut self, f: Function, s: &Snapshot) -> Result<Vec<u8>, Status> {
        self.begin(f)?;
        self.check_snapshot(f, s)?;
        match snapshot::encode_payload(&s.layer, &*s.model) {
            Ok(payload) => Ok(snapshot::encode_image(&self.guid, &payload)),
            Err(e) => Err(self.error(f, format_args!("cannot serialize the state: {e}"))),
        }
    }

    /// `fmi2DeSerializeFMUstate` into a new snapshot.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<Snapshot, Status> {
        let f = Function::DeSerializeFMUstate;
        self.begin(f)?;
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
    pub fn deserialize_fmu_state_into(&mut self, bytes: &[u8], s: &mut Snapshot) -> Status {
        let f = Function::DeSerializeFMUstate;
        done((|| {
            self.begin(f)?;
            self.check_snapshot(f, s)?;
            *s = self.deserialize_fmu_state(bytes)?;
            Ok(Status::Ok)
        })())
    }
}

enum OldValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}
