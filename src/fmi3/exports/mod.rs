//! The 75 functions of the FMI 3.0 headers (v3.0.2), exported unprefixed beside the 44 of
//! FMI 2.0 from the same library, over the same core ([`crate::fmi_core::instance::Instance`]
//! under the [`FMI3`] face) and the same component, cookie, panic guard and argument
//! checks as the FMI 2.0 exports (`crate::fmi2::exports`).
//!
//! Every export: (1) checks the instance pointer (NULL, misaligned, not ours, or an
//! instance of FMI 2.0 ⇒ `fmi3Error`), (2) checks pointer arguments and array lengths
//! (`n > 0` with a NULL array ⇒ logged `fmi3Error`), (3) runs the core inside
//! `catch_unwind`. Capabilities the XML declares false (Scheduled Execution, clocks,
//! per-element dependencies, `fmi3EvaluateDiscreteStates`, configuration mode: the models
//! have no structural parameters) and the types no variable has (Float32, the 8/16/64-bit
//! and unsigned integers, String, Binary, Clock) answer `fmi3Error` with a message naming
//! the reason or the value reference.
//!
//! Value references: those of the FMI 2.0 variables, then `time` and the event indicators
//! ([`servo_model::dyn_model::TrailingVrs`]); arrays are not used yet, so `nValues` must equal
//! `nValueReferences`.
#![allow(non_snake_case)]

use super::face::FMI3;
use super::logger::from_callback;
use super::types::*;
use crate::component::{
    completed_integrator_step, fmu_state, free_component, guard_version, set_debug_logging,
    Component,
};
use crate::fmi_core::args::{
    array_in, array_in_apart, array_out, check_out, panic_message, pointer_out, OutPtr, Span,
};
use crate::fmi_core::array_view::Expanded;
use crate::fmi_core::face::Face;
use crate::fmi_core::instance::Instance;
use crate::fmi_core::layer::Interface;
use crate::fmi_core::logger::Category;
use crate::fmi_core::me::EventInfo;
use crate::fmi_core::outcome::{Outcome, Status};
use crate::fmi_core::registry;
use crate::fmi_core::step::StepReport;
use crate::operations::Function;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// Runs `body` on the FMI 3.0 instance behind `c` ([`guard_version`]).
macro_rules! guarded {
    ($c:expr, $f:expr, |$comp:ident| $body:expr) => {{
        let body = |$comp: &mut Component| -> Outcome { $body };
        // SAFETY: the export's contract: `c` is NULL or a live instance from an FMI 3.0
        // Instantiate function, not used concurrently.
        fmi3Status::from(unsafe { guard_version($c, $f, &FMI3, body) })
    }};
}

// ===== inquire version, instantiation ======================================================

/// `const char* fmi3GetVersion(void)`: `"3.0"`.
///
/// # Safety
/// None needed; `unsafe` only for uniformity with the other exports.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`. Unknown category names are ignored with `fmi3Warning`.
///
/// # Safety
/// `instance` is NULL or a live instance; `categories` holds `nCategories` NULL or
/// NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let f = Function::SetDebugLogging;
    // SAFETY: forwarded contract.
    guarded!(instance, f, |comp| unsafe {
        set_debug_logging(comp, f, loggingOn != 0, nCategories, categories)
    })
}

/// The arguments both Instantiate functions share.
struct Common {
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
}

/// Instantiation of either interface: the model by its instantiation token (the GUID of
/// the FMI 2.0 archive, the same string) in [`registry::MODELS`].
///
/// # Safety
/// The strings are NULL or NUL-terminated; `log_message` is NULL or a function of the
/// callback's type.
unsafe fn instantiate(
    f: &'static str,
    interface: Interface,
    a: &Common,
    configure: impl FnOnce(&mut Instance),
) -> fmi3Instance {
    let name: Vec<u8> = if a.instance_name.is_null() {
        Vec::new()
    } else {
        // SAFETY: contract: a non-NULL instanceName is NUL-terminated.
        unsafe { CStr::from_ptr(a.instance_name) }
            .to_bytes()
            .to_vec()
    };
    let logger = || from_callback(a.log_message, a.env, &name, a.logging_on != 0);
    let result = catch_unwind(AssertUnwindSafe(|| {
        let logger = logger();
        let fail = |args: std::fmt::Arguments<'_>| {
            logger.status(Status::Error, format_args!("{f}: {args}"));
            ptr::null_mut()
        };
        if name.is_empty() {
            return fail(format_args!("argument instanceName is NULL or empty"));
        }
        if a.token.is_null() {
            return fail(format_args!("argument instantiationToken is NULL"));
        }
        // SAFETY: contract: NUL-terminated.
        let token = unsafe { CStr::from_ptr(a.token) }.to_bytes();
        let Some(entry) = registry::find(registry::MODELS, token) else {
            return fail(format_args!(
                "wrong instantiationToken '{}': no model in this binary has it (the binary and modelDescription.xml do not match); models here: {}",
                String::from_utf8_lossy(token),
                registry::known(registry::MODELS)
            ));
        };
        let resources = if a.resource_path.is_null() {
            "none".to_owned()
        } else {
            // SAFETY: contract: NUL-terminated.
            String::from_utf8_lossy(unsafe { CStr::from_ptr(a.resource_path) }.to_bytes())
                .into_owned()
        };
        logger.log(
            Status::Ok,
            Category::Events,
            format_args!(
                "{f}: {} instantiated for {} (instantiationToken {}), resources: {resources} (not needed)",
                entry.model_identifier,
                FMI3.interface_name(interface),
                entry.guid(),
            ),
        );
        let mut instance = Instance::new(
            &FMI3,
            interface,
            entry.new_model(),
            entry.guid().to_owned(),
            logger,
            None,
        );
        configure(&mut instance);
        Component::boxed(instance)
    }));
    match result {
        Ok(c) => c,
        Err(payload) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                logger().status(
                    Status::Error,
                    format_args!("{f}: internal error (panic: {})", panic_message(&*payload)),
                )
            }));
            ptr::null_mut()
        }
    }
}

/// `fmi3InstantiateModelExchange`.
///
/// # Safety
/// Strings are NULL or NUL-terminated; `logMessage` is NULL or a logger function.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let a = Common {
        instance_name: instanceName,
        token: instantiationToken,
        resource_path: resourcePath,
        logging_on: loggingOn,
        env: instanceEnvironment,
        log_message: logMessage,
    };
    // SAFETY: forwarded contract.
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            Interface::ModelExchange,
            &a,
            |_| {},
        )
    }
}

/// `fmi3InstantiateCoSimulation`. `eventModeUsed` and `earlyReturnAllowed` decide what a
/// model stop inside `fmi3DoStep` does (an early return at the event, or a Discard); no
/// intermediate update (`providesIntermediateUpdate="false"`: the callback and the
/// required intermediate variables are not used).
///
/// # Safety
/// Strings are NULL or NUL-terminated; `logMessage` is NULL or a logger function.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let a = Common {
        instance_name: instanceName,
        token: instantiationToken,
        resource_path: resourcePath,
        logging_on: loggingOn,
        env: instanceEnvironment,
        log_message: logMessage,
    };
    // SAFETY: forwarded contract.
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            Interface::CoSimulation,
            &a,
            |i| {
                i.event_mode_used = eventModeUsed != 0;
                i.early_return_allowed = earlyReturnAllowed != 0;
            },
        )
    }
}

/// `fmi3InstantiateScheduledExecution`: not offered (no `<ScheduledExecution>` in the
/// XML); logs why and returns NULL.
///
/// # Safety
/// Strings are NULL or NUL-terminated; `logMessage` is NULL or a logger function.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name: Vec<u8> = if instanceName.is_null() {
            Vec::new()
        } else {
            // SAFETY: contract: a non-NULL instanceName is NUL-terminated.
            unsafe { CStr::from_ptr(instanceName) }.to_bytes().to_vec()
        };
        from_callback(logMessage, instanceEnvironment, &name, loggingOn != 0).status(
            Status::Error,
            format_args!(
                "fmi3InstantiateScheduledExecution: not supported by this FMU (modelDescription.xml has no ScheduledExecution interface; use Co-Simulation or Model Exchange)"
            ),
        );
    }));
    ptr::null_mut()
}

/// `fmi3FreeInstance`: frees the instance and the FMU states it created. NULL: no-op.
///
/// # Safety
/// `instance` is NULL or a live instance, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: forwarded contract.
    unsafe { free_component(instance) }
}

// ===== initialization, events, termination ================================================

/// `fmi3EnterInitializationMode`: the experiment (FMI 2.0's fmi2SetupExperiment), then
/// Initialization Mode.
///
/// # Safety
/// `instance` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    guarded!(instance, Function::EnterInitializationMode, |comp| {
        comp.instance.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )?;
        comp.instance.enter_initialization_mode()
    })
}

macro_rules! simple {
    ($(#[$doc:meta])* $name:ident, $f:ident, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance) -> fmi3Status {
            guarded!(instance, Function::$f, |comp| comp.instance.$method())
        }
    };
}

simple!(
    /// `fmi3ExitInitializationMode`: to Step Mode (Co-Simulation; Event Mode with
    /// `eventModeUsed`) or Event Mode (Model Exchange).
    fmi3ExitInitializationMode, ExitInitializationMode, exit_initialization_mode
);
simple!(
    /// `fmi3EnterEventMode` (Model Exchange; Co-Simulation with `eventModeUsed`).
    fmi3EnterEventMode, EnterEventMode, enter_event_mode
);
simple!(
    /// `fmi3Terminate`.
    fmi3Terminate, Terminate, terminate
);
simple!(
    /// `fmi3Reset`: back to the state after instantiation.
    fmi3Reset, Reset, reset
);
simple!(
    /// `fmi3EnterContinuousTimeMode` (Model Exchange).
    fmi3EnterContinuousTimeMode, EnterContinuousTimeMode, enter_continuous_time_mode
);
simple!(
    /// `fmi3EnterStepMode` (Co-Simulation with `eventModeUsed`): from Event Mode back to
    /// Step Mode; refused after a request to terminate.
    fmi3EnterStepMode, EnterStepMode, enter_step_mode
);

/// Writes a Boolean out-argument (through its pointer: several out-arguments may be one
/// variable, as for an importer's single dummy for the flags it ignores; the later write
/// in argument order wins).
fn put(slot: &OutPtr<fmi3Boolean>, v: bool) {
    slot.write(if v { fmi3True } else { fmi3False });
}

/// `fmi3UpdateDiscreteStates` (Event Mode of both interfaces): Model Exchange applies the
/// model's event rules; a model stop (a barrier margin reaching zero, a stroke end) sets
/// `terminateSimulation` with the reason logged; Co-Simulation reports the stop of a step
/// that returned early. No time events.
///
/// # Safety
/// `instance` is NULL or a live instance; every out-pointer is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    let f = Function::NewDiscreteStates;
    guarded!(instance, f, |comp| {
        let i = &comp.instance;
        // SAFETY: contract: writable out-pointers (this and the five below).
        let need =
            unsafe { pointer_out(i, f, "discreteStatesNeedUpdate", discreteStatesNeedUpdate) }?;
        // SAFETY: as above.
        let term = unsafe { pointer_out(i, f, "terminateSimulation", terminateSimulation) }?;
        // SAFETY: as above.
        let nominals = unsafe {
            pointer_out(
                i,
                f,
                "nominalsOfContinuousStatesChanged",
                nominalsOfContinuousStatesChanged,
            )
        }?;
        // SAFETY: as above.
        let values = unsafe {
            pointer_out(
                i,
                f,
                "valuesOfContinuousStatesChanged",
                valuesOfContinuousStatesChanged,
            )
        }?;
        // SAFETY: as above.
        let defined = unsafe { pointer_out(i, f, "nextEventTimeDefined", nextEventTimeDefined) }?;
        // SAFETY: as above.
        let next = unsafe { pointer_out(i, f, "nextEventTime", nextEventTime) }?;
        let mut info = EventInfo::default();
        let status = comp.instance.new_discrete_states(&mut info)?;
        put(&need, info.new_discrete_states_needed);
        put(&term, info.terminate_simulation);
        put(&nominals, info.nominals_of_continuous_states_changed);
        put(&values, info.values_of_continuous_states_changed);
        put(&defined, info.next_event_time.is_some());
        next.write(info.next_event_time.unwrap_or(0.0));
        Ok(status)
    })
}

/// `fmi3CompletedIntegratorStep` (Model Exchange): no step events.
///
/// # Safety
/// `instance` is NULL or a live instance; the out-pointers are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let f = Function::CompletedIntegratorStep;
    // SAFETY: forwarded contract.
    guarded!(instance, f, |comp| unsafe {
        completed_integrator_step(comp, f, enterEventMode, terminateSimulation)
    })
}

mod derivatives;
mod states;
mod stepping;
mod values;
pub use derivatives::*;
pub use states::*;
pub use stepping::*;
pub use values::*;

/// Every function this module exports (the 75 of the FMI 3.0 headers).
pub const EXPORTED_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];
