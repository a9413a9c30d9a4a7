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
use crate::fmi2::exports::{
    fmu_state, free_component, guard_version, set_debug_logging, Component,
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
    guarded!(instance, f, |comp| {
        // SAFETY: contract: writable out-pointers.
        let enter = unsafe { pointer_out(&comp.instance, f, "enterEventMode", enterEventMode) }?;
        // SAFETY: as above.
        let term = unsafe {
            pointer_out(
                &comp.instance,
                f,
                "terminateSimulation",
                terminateSimulation,
            )
        }?;
        let (mut e, mut t) = (false, false);
        let status = comp.instance.completed_integrator_step(&mut e, &mut t)?;
        put(&enter, e);
        put(&term, t);
        Ok(status)
    })
}

// ===== getting and setting values =========================================================

macro_rules! get_values {
    ($(#[$doc:meta])* $name:ident, $f:ident, $t:ty, |$inst:ident, $vr:ident, $out:ident| $body:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; `valueReferences` holds
        /// `nValueReferences` elements, `values` room for `nValues`.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            let f = Function::$f;
            guarded!(instance, f, |comp| {
                let apart = Span::of(values, nValues);
                // SAFETY: contract: `valueReferences` holds `nValueReferences` elements
                // (copied first if they overlap `values`).
                let $vr = unsafe {
                    array_in_apart(&comp.instance, f, "valueReferences", valueReferences, "nValueReferences", nValueReferences, apart, &mut comp.scratch.vr)
                }?;
                // SAFETY: contract: `values` has room for `nValues` elements; no input left
                // in use overlaps it.
                let $out = unsafe { array_out(&comp.instance, f, "values", values, "nValues", nValues) }?;
                let $inst = &mut comp.instance;
                $body
            })
        }
    };
}

macro_rules! set_values {
    ($(#[$doc:meta])* $name:ident, $f:ident, $t:ty, |$inst:ident, $vr:ident, $values:ident| $body:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; `valueReferences` holds
        /// `nValueReferences` elements, `values` `nValues`.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            let f = Function::$f;
            guarded!(instance, f, |comp| {
                // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
                let $vr = unsafe {
                    array_in(&comp.instance, f, "valueReferences", valueReferences, "nValueReferences", nValueReferences)
                }?;
                // SAFETY: contract: `values` holds `nValues` elements.
                let $values = unsafe { array_in(&comp.instance, f, "values", values, "nValues", nValues) }?;
                let $inst = &mut comp.instance;
                $body
            })
        }
    };
}

/// A typed Get or Set of `n` values through the array view: arrays become their element
/// rows ([`Instance::expand`], which checks `n` against their sizes and refuses inner
/// element rows), then `body` runs on the scalar rows. `not_structural`: the type name under
/// which a structural parameter (UInt64) must be refused (Int32, which the core would
/// otherwise serve). Scalar lists (the step's hot path) pass through untouched.
fn with_elements(
    inst: &mut Instance,
    f: Function,
    vr: &[u32],
    n: usize,
    not_structural: Option<&str>,
    body: impl FnOnce(&mut Instance, &[u32]) -> Outcome,
) -> Outcome {
    if let Some(ty) = not_structural {
        inst.call(f, |this| this.refuse_structural(f, vr, ty))?;
    }
    if !inst.needs_expansion(vr) {
        return body(inst, vr);
    }
    let mut e = Expanded::default();
    inst.call(f, |this| this.expand(f, vr, n, "nValues", &mut e))?;
    body(inst, e.as_slice())
}

get_values!(
    /// `fmi3GetFloat64`: the Real variables of FMI 2.0 (arrays in row-major order),
    /// `time` and the event indicators.
    fmi3GetFloat64, GetReal, fmi3Float64, |inst, vr, out| {
        with_elements(inst, Function::GetReal, vr, out.len(), None, |i, e| i.get_real(e, out))
    }
);
get_values!(
    /// `fmi3GetInt32`: the Integer variables of FMI 2.0 but the structural parameters.
    fmi3GetInt32, GetInteger, fmi3Int32, |inst, vr, out| {
        with_elements(inst, Function::GetInteger, vr, out.len(), Some("Int32"), |i, e| i.get_integer(e, out))
    }
);
get_values!(
    /// `fmi3GetBoolean` (C `bool` values).
    fmi3GetBoolean, GetBoolean, fmi3Boolean, |inst, vr, out| {
        with_elements(inst, Function::GetBoolean, vr, out.len(), None, |i, e| i.get_boolean(e, out))
    }
);
get_values!(
    /// `fmi3GetUInt64`: the structural parameters (the network grid).
    fmi3GetUInt64, GetUInt64, fmi3UInt64, |inst, vr, out| inst.get_uint64(vr, out)
);
set_values!(
    /// `fmi3SetFloat64`: NaN/inf refused; the whole array is checked before any value changes.
    fmi3SetFloat64, SetReal, fmi3Float64, |inst, vr, values| {
        with_elements(inst, Function::SetReal, vr, values.len(), None, |i, e| i.set_real(e, values))
    }
);
set_values!(
    /// `fmi3SetInt32`.
    fmi3SetInt32, SetInteger, fmi3Int32, |inst, vr, values| {
        with_elements(inst, Function::SetInteger, vr, values.len(), Some("Int32"), |i, e| i.set_integer(e, values))
    }
);
set_values!(
    /// `fmi3SetBoolean` (any nonzero byte is true).
    fmi3SetBoolean, SetBoolean, fmi3Boolean, |inst, vr, values| {
        with_elements(inst, Function::SetBoolean, vr, values.len(), None, |i, e| i.set_boolean(e, values))
    }
);
set_values!(
    /// `fmi3SetUInt64`: the structural parameters, in Configuration Mode.
    fmi3SetUInt64, SetUInt64, fmi3UInt64, |inst, vr, values| inst.set_uint64(vr, values)
);

/// Get and Set of the types no variable of these models has: `nValueReferences = 0` is
/// OK, any value reference is refused naming it and its real type.
macro_rules! absent_types {
    ($($get:ident, $fget:ident, $set:ident, $fset:ident, $t:ty, $label:literal;)*) => {$(
        get_values!(
            #[doc = concat!("`", stringify!($get), "`: no ", $label, " variables.")]
            $get, $fget, $t, |inst, vr, _out| inst.absent_type(Function::$fget, $label, vr)
        );
        set_values!(
            #[doc = concat!("`", stringify!($set), "`: no ", $label, " variables.")]
            $set, $fset, $t, |inst, vr, _values| inst.absent_type(Function::$fset, $label, vr)
        );
    )*};
}

absent_types! {
    fmi3GetFloat32, GetFloat32, fmi3SetFloat32, SetFloat32, fmi3Float32, "Float32";
    fmi3GetInt8, GetInt8, fmi3SetInt8, SetInt8, fmi3Int8, "Int8";
    fmi3GetUInt8, GetUInt8, fmi3SetUInt8, SetUInt8, fmi3UInt8, "UInt8";
    fmi3GetInt16, GetInt16, fmi3SetInt16, SetInt16, fmi3Int16, "Int16";
    fmi3GetUInt16, GetUInt16, fmi3SetUInt16, SetUInt16, fmi3UInt16, "UInt16";
    fmi3GetUInt32, GetUInt32, fmi3SetUInt32, SetUInt32, fmi3UInt32, "UInt32";
    fmi3GetInt64, GetInt64, fmi3SetInt64, SetInt64, fmi3Int64, "Int64";
    fmi3GetString, GetString, fmi3SetString, SetString, fmi3String, "String";
}

/// `fmi3GetBinary`: no Binary variables.
///
/// # Safety
/// `instance` is NULL or a live instance; `valueReferences` holds `nValueReferences`
/// elements, `valueSizes` and `values` room for `nValues`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let f = Function::GetBinary;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
        let vr = unsafe {
            array_in(
                &comp.instance,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        // not written: only checked
        check_out(
            &comp.instance,
            f,
            "valueSizes",
            valueSizes,
            "nValues",
            nValues,
        )?;
        check_out(&comp.instance, f, "values", values, "nValues", nValues)?;
        comp.instance.absent_type(f, "Binary", vr)
    })
}

/// `fmi3SetBinary`: no Binary variables.
///
/// # Safety
/// `instance` is NULL or a live instance; `valueReferences` holds `nValueReferences`
/// elements, `valueSizes` and `values` `nValues`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let f = Function::SetBinary;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
        let vr = unsafe {
            array_in(
                &comp.instance,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        // SAFETY: contract: `nValues` sizes (not read).
        unsafe {
            array_in(
                &comp.instance,
                f,
                "valueSizes",
                valueSizes,
                "nValues",
                nValues,
            )
        }?;
        // SAFETY: contract: `nValues` pointers (not read).
        unsafe { array_in(&comp.instance, f, "values", values, "nValues", nValues) }?;
        comp.instance.absent_type(f, "Binary", vr)
    })
}

/// `fmi3GetClock`: no Clock variables.
///
/// # Safety
/// `instance` is NULL or a live instance; both arrays hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    let f = Function::GetClock;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
        let vr = unsafe {
            array_in(
                &comp.instance,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        // not written: only checked
        check_out(
            &comp.instance,
            f,
            "values",
            values,
            "nValueReferences",
            nValueReferences,
        )?;
        comp.instance.absent_type(f, "Clock", vr)
    })
}

/// `fmi3SetClock`: no Clock variables.
///
/// # Safety
/// `instance` is NULL or a live instance; both arrays hold `nValueReferences` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    let f = Function::SetClock;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements.
        let vr = unsafe {
            array_in(
                &comp.instance,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        // SAFETY: contract: `nValueReferences` values (not read).
        unsafe {
            array_in(
                &comp.instance,
                f,
                "values",
                values,
                "nValueReferences",
                nValueReferences,
            )
        }?;
        comp.instance.absent_type(f, "Clock", vr)
    })
}

// ===== Configuration Mode =================================================================

/// `fmi3EnterConfigurationMode`: from Instantiated, for the models with structural
/// parameters (the network grid); Reconfiguration Mode is refused with the reason.
///
/// # Safety
/// `instance` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    let f = Function::EnterConfigurationMode;
    guarded!(instance, f, |comp| comp.instance.enter_configuration_mode())
}

/// `fmi3ExitConfigurationMode`: back to Instantiated once the arrays fit.
///
/// # Safety
/// `instance` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    let f = Function::ExitConfigurationMode;
    guarded!(instance, f, |comp| comp.instance.exit_configuration_mode())
}

// ===== capabilities not offered ===========================================================

macro_rules! refused {
    ($(#[$doc:meta])* $name:ident, $f:ident, $why:literal, ($($arg:ident: $t:ty),*)) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance (no other argument is read).
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $(let _ = $arg;)*
            let f = Function::$f;
            guarded!(instance, f, |comp| comp.instance.refuse(f, $why))
        }
    };
}

refused!(
    /// `fmi3GetNumberOfVariableDependencies`.
    fmi3GetNumberOfVariableDependencies, GetNumberOfVariableDependencies,
    "not supported by this FMU (providesPerElementDependencies is false in modelDescription.xml; the dependencies are in its ModelStructure)",
    (_valueReference: fmi3ValueReference, _nDependencies: *mut usize)
);
refused!(
    /// `fmi3GetVariableDependencies`.
    fmi3GetVariableDependencies, GetVariableDependencies,
    "not supported by this FMU (providesPerElementDependencies is false in modelDescription.xml; the dependencies are in its ModelStructure)",
    (
        _dependent: fmi3ValueReference,
        _elementIndicesOfDependent: *mut usize,
        _independents: *mut fmi3ValueReference,
        _elementIndicesOfIndependents: *mut usize,
        _dependencyKinds: *mut fmi3DependencyKind,
        _nDependencies: usize
    )
);
refused!(
    /// `fmi3EvaluateDiscreteStates`.
    fmi3EvaluateDiscreteStates, EvaluateDiscreteStates,
    "not supported by this FMU (providesEvaluateDiscreteStates is false in modelDescription.xml)", ()
);
refused!(
    /// `fmi3ActivateModelPartition` (Scheduled Execution).
    fmi3ActivateModelPartition, ActivateModelPartition,
    "not supported by this FMU (no ScheduledExecution interface)",
    (_clockReference: fmi3ValueReference, _activationTime: fmi3Float64)
);
refused!(
    /// `fmi3GetIntervalDecimal`.
    fmi3GetIntervalDecimal, GetIntervalDecimal, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier)
);
refused!(
    /// `fmi3GetIntervalFraction`.
    fmi3GetIntervalFraction, GetIntervalFraction, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier)
);
refused!(
    /// `fmi3GetShiftDecimal`.
    fmi3GetShiftDecimal, GetShiftDecimal, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *mut fmi3Float64)
);
refused!(
    /// `fmi3GetShiftFraction`.
    fmi3GetShiftFraction, GetShiftFraction, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64)
);
refused!(
    /// `fmi3SetIntervalDecimal`.
    fmi3SetIntervalDecimal, SetIntervalDecimal, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _intervals: *const fmi3Float64)
);
refused!(
    /// `fmi3SetIntervalFraction`.
    fmi3SetIntervalFraction, SetIntervalFraction, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64)
);
refused!(
    /// `fmi3SetShiftDecimal`.
    fmi3SetShiftDecimal, SetShiftDecimal, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _shifts: *const fmi3Float64)
);
refused!(
    /// `fmi3SetShiftFraction`.
    fmi3SetShiftFraction, SetShiftFraction, "this FMU has no clocks",
    (_valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64)
);

// ===== FMU state (the bodies of the FMI 2.0 exports) ======================================

/// `fmi3GetFMUState`: `*FMUState == NULL` allocates a new state, else it is overwritten.
///
/// # Safety
/// `instance` is NULL or a live instance; `FMUState` is NULL or points to an
/// `fmi3FMUState` that is NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let f = Function::GetFMUstate;
    // SAFETY: forwarded contract.
    guarded!(instance, f, |comp| unsafe {
        fmu_state::get(comp, f, FMUState)
    })
}

/// `fmi3SetFMUState`.
///
/// # Safety
/// `instance` is NULL or a live instance; `FMUState` is NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    let f = Function::SetFMUstate;
    // SAFETY: forwarded contract.
    guarded!(instance, f, |comp| unsafe {
        fmu_state::set(comp, f, FMUState)
    })
}

/// `fmi3FreeFMUState`: frees a state this instance created and sets `*FMUState = NULL`.
///
/// # Safety
/// `instance` is NULL or a live instance; `FMUState` is NULL or points to an
/// `fmi3FMUState` that is NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let f = Function::FreeFMUstate;
    // SAFETY: forwarded contract.
    guarded!(instance, f, |comp| unsafe {
        fmu_state::free(comp, f, FMUState)
    })
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// `instance` is NULL or a live instance; `FMUState` is NULL or a live state of this FMU;
/// `size` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let f = Function::SerializedFMUstateSize;
    // SAFETY: forwarded contract.
    guarded!(instance, f, |comp| unsafe {
        fmu_state::size(comp, f, FMUState, size)
    })
}

/// `fmi3SerializeFMUState`: into a buffer of at least the announced size (that many bytes
/// are written, the rest is not touched; a smaller `size` is refused naming both).
///
/// # Safety
/// `instance` is NULL or a live instance; `FMUState` is NULL or a live state of this FMU;
/// `serializedState` has room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let f = Function::SerializeFMUstate;
    // SAFETY: forwarded contract.
    guarded!(instance, f, |comp| unsafe {
        fmu_state::serialize(comp, f, FMUState, serializedState as *mut c_char, size)
    })
}

/// `fmi3DeserializeFMUState`: the checked images of FMI 2.0 (version, GUID, length,
/// checksum, interface and state).
///
/// # Safety
/// `instance` is NULL or a live instance; `serializedState` holds `size` bytes; `FMUState`
/// is NULL or points to an `fmi3FMUState` that is NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let f = Function::DeSerializeFMUstate;
    // SAFETY: forwarded contract.
    guarded!(instance, f, |comp| unsafe {
        fmu_state::deserialize(comp, f, serializedState as *const c_char, size, FMUState)
    })
}

// ===== derivatives ========================================================================

/// One value-reference list of a derivative call: the list, the count of values its
/// variables must hold, that count's argument name, and the room for its element rows.
/// (Room only taken when the list names an array.)
type ElementList<'a, 'e> = (&'a [u32], usize, &'static str, &'e mut Option<Expanded>);

/// The unknowns and knowns of a derivative call as element rows (arrays expanded, each
/// list's total size checked against its seed or sensitivity count).
fn elements2<'a>(
    inst: &mut Instance,
    f: Function,
    u: ElementList<'a, 'a>,
    k: ElementList<'a, 'a>,
) -> Outcome<(&'a [u32], &'a [u32])> {
    let mut one = |(vr, n, label, e): ElementList<'a, 'a>| -> Outcome<&'a [u32]> {
        if !inst.needs_expansion(vr) {
            return Ok(vr);
        }
        let e = e.get_or_insert_with(Expanded::default);
        inst.call(f, |this| this.expand(f, vr, n, label, e))?;
        Ok(e.as_slice())
    };
    let u = one(u)?;
    let k = one(k)?;
    Ok((u, k))
}

/// The four arrays of the directional and adjoint derivatives: unknowns, knowns, seed,
/// sensitivity.
type DerivativeArrays<'a> = (&'a [u32], &'a [u32], &'a [f64], &'a mut [f64]);

/// The four arrays of the directional and adjoint derivatives; the inputs that overlap
/// `sensitivity` (a seed buffer reused for the result, say) are copied into the
/// component's scratch first.
///
/// # Safety
/// Each pointer holds (or has room for) its count of elements.
#[allow(clippy::too_many_arguments)]
unsafe fn derivative_arrays<'a>(
    comp: &'a mut Component,
    f: Function,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> Outcome<(&'a mut Instance, DerivativeArrays<'a>)> {
    let apart = Span::of(sensitivity, nSensitivity);
    let (inst, scratch) = (&mut comp.instance, &mut comp.scratch);
    // SAFETY: forwarded contract (this and the three below).
    let u = unsafe {
        array_in_apart(
            inst,
            f,
            "unknowns",
            unknowns,
            "nUnknowns",
            nUnknowns,
            apart,
            &mut scratch.vr,
        )
    }?;
    // SAFETY: as above.
    let k = unsafe {
        array_in_apart(
            inst,
            f,
            "knowns",
            knowns,
            "nKnowns",
            nKnowns,
            apart,
            &mut scratch.vr2,
        )
    }?;
    // SAFETY: as above.
    let s = unsafe {
        array_in_apart(
            inst,
            f,
            "seed",
            seed,
            "nSeed",
            nSeed,
            apart,
            &mut scratch.real,
        )
    }?;
    // SAFETY: as above; no input left in use overlaps `sensitivity`.
    let out = unsafe {
        array_out(
            inst,
            f,
            "sensitivity",
            sensitivity,
            "nSensitivity",
            nSensitivity,
        )
    }?;
    Ok((inst, (u, k, s, out)))
}

/// `fmi3GetDirectionalDerivative`: `sensitivity = J seed` (nSeed = nKnowns,
/// nSensitivity = nUnknowns), the exact Jacobian of FMI 2.0's
/// `fmi2GetDirectionalDerivative`.
///
/// # Safety
/// `instance` is NULL or a live instance; each array holds its count of elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let f = Function::GetDirectionalDerivative;
    guarded!(instance, f, |comp| {
        // SAFETY: forwarded contract.
        let (inst, (u, k, s, out)) = unsafe {
            derivative_arrays(
                comp,
                f,
                unknowns,
                nUnknowns,
                knowns,
                nKnowns,
                seed,
                nSeed,
                sensitivity,
                nSensitivity,
            )
        }?;
        let (mut eu, mut ek) = (None, None);
        let (u, k) = elements2(
            inst,
            f,
            (u, out.len(), "nSensitivity", &mut eu),
            (k, s.len(), "nSeed", &mut ek),
        )?;
        inst.get_directional_derivative(u, k, s, out)
    })
}

/// `fmi3GetAdjointDerivative`: `sensitivity = seed^T J` (nSeed = nUnknowns,
/// nSensitivity = nKnowns), one Jacobian column per known.
///
/// # Safety
/// `instance` is NULL or a live instance; each array holds its count of elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let f = Function::GetAdjointDerivative;
    guarded!(instance, f, |comp| {
        // SAFETY: forwarded contract.
        let (inst, (u, k, s, out)) = unsafe {
            derivative_arrays(
                comp,
                f,
                unknowns,
                nUnknowns,
                knowns,
                nKnowns,
                seed,
                nSeed,
                sensitivity,
                nSensitivity,
            )
        }?;
        let (mut eu, mut ek) = (None, None);
        let (u, k) = elements2(
            inst,
            f,
            (u, s.len(), "nSeed", &mut eu),
            (k, out.len(), "nSensitivity", &mut ek),
        )?;
        inst.get_adjoint_derivative(u, k, s, out)
    })
}

/// `fmi3GetOutputDerivatives` (Co-Simulation): the exact output derivatives of FMI 2.0's
/// `fmi2GetRealOutputDerivatives`.
///
/// # Safety
/// `instance` is NULL or a live instance; `valueReferences` and `orders` hold
/// `nValueReferences` elements, `values` room for `nValues`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let f = Function::GetRealOutputDerivatives;
    guarded!(instance, f, |comp| {
        let apart = Span::of(values, nValues);
        let (i, scratch) = (&comp.instance, &mut comp.scratch);
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements (copied
        // first if they overlap `values`).
        let vr = unsafe {
            array_in_apart(
                i,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
                apart,
                &mut scratch.vr,
            )
        }?;
        // SAFETY: contract: `orders` holds `nValueReferences` elements (as above).
        let order = unsafe {
            array_in_apart(
                i,
                f,
                "orders",
                orders,
                "nValueReferences",
                nValueReferences,
                apart,
                &mut scratch.int,
            )
        }?;
        // SAFETY: contract: `values` has room for `nValues` elements; no input left in use
        // overlaps it.
        let out = unsafe { array_out(i, f, "values", values, "nValues", nValues) }?;
        comp.instance.get_real_output_derivatives(vr, order, out)
    })
}

// ===== stepping ===========================================================================

/// `fmi3DoStep`. With `eventModeUsed` and `earlyReturnAllowed`, a model stop inside the
/// step (barrier crossing, stroke end, non-finite value) returns early at the last
/// consistent point with `earlyReturn` and `eventHandlingNeeded`; otherwise it is a
/// Warning with the reason and `terminateSimulation` at that point (`earlyReturn` where
/// allowed), not FMI 2.0's Discard: in FMI 3.0 a Discard says the FMU is unchanged since
/// the call. `lastSuccessfulTime` is where the FMU stands after the call.
///
/// # Safety
/// `instance` is NULL or a live instance; the out-pointers are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let f = Function::DoStep;
    guarded!(instance, f, |comp| {
        let i = &comp.instance;
        // SAFETY: contract: writable out-pointers (this and the three below).
        let event = unsafe { pointer_out(i, f, "eventHandlingNeeded", eventHandlingNeeded) }?;
        // SAFETY: as above.
        let term = unsafe { pointer_out(i, f, "terminateSimulation", terminateSimulation) }?;
        // SAFETY: as above.
        let early = unsafe { pointer_out(i, f, "earlyReturn", earlyReturn) }?;
        // SAFETY: as above.
        let last = unsafe { pointer_out(i, f, "lastSuccessfulTime", lastSuccessfulTime) }?;
        let mut report = StepReport::default();
        let r = comp.instance.do_step(
            currentCommunicationPoint,
            communicationStepSize,
            &mut report,
        );
        put(&event, report.event_handling_needed);
        put(&term, report.terminate_simulation);
        put(&early, report.early_return);
        last.write(report.last_successful_time);
        r
    })
}

// ===== Model Exchange =====================================================================

/// `fmi3SetTime`.
///
/// # Safety
/// `instance` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    guarded!(instance, Function::SetTime, |comp| comp
        .instance
        .set_time(time))
}

/// `fmi3SetContinuousStates`: all states, finite; nothing is set otherwise.
///
/// # Safety
/// `instance` is NULL or a live instance; `continuousStates` holds `nContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let f = Function::SetContinuousStates;
    guarded!(instance, f, |comp| {
        // SAFETY: contract: `nContinuousStates` values.
        let x = unsafe {
            array_in(
                &comp.instance,
                f,
                "continuousStates",
                continuousStates,
                "nContinuousStates",
                nContinuousStates,
            )
        }?;
        comp.instance.set_continuous_states(x)
    })
}

macro_rules! me_array_out {
    ($(#[$doc:meta])* $name:ident, $f:ident, $arg:ident, $count:ident, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; the array has room for its count.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            $arg: *mut fmi3Float64,
            $count: usize,
        ) -> fmi3Status {
            let f = Function::$f;
            guarded!(instance, f, |comp| {
                // SAFETY: contract: room for the count.
                let out = unsafe {
                    array_out(&comp.instance, f, stringify!($arg), $arg, stringify!($count), $count)
                }?;
                comp.instance.$method(out)
            })
        }
    };
}

me_array_out!(
    /// `fmi3GetContinuousStateDerivatives`: the models' own right-hand sides.
    fmi3GetContinuousStateDerivatives, GetDerivatives, derivatives, nContinuousStates, get_derivatives
);
me_array_out!(
    /// `fmi3GetEventIndicators` (listed in the XML's ModelStructure).
    fmi3GetEventIndicators, GetEventIndicators, eventIndicators, nEventIndicators, get_event_indicators
);
me_array_out!(
    /// `fmi3GetContinuousStates`.
    fmi3GetContinuousStates, GetContinuousStates, continuousStates, nContinuousStates, get_continuous_states
);
me_array_out!(
    /// `fmi3GetNominalsOfContinuousStates`.
    fmi3GetNominalsOfContinuousStates, GetNominalsOfContinuousStates, nominals, nContinuousStates, get_nominals_of_continuous_states
);

macro_rules! me_count {
    ($(#[$doc:meta])* $name:ident, $f:ident, $arg:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; the out-pointer is NULL or writable.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $arg: *mut usize) -> fmi3Status {
            let f = Function::$f;
            guarded!(instance, f, |comp| {
                // SAFETY: contract: writable.
                let out = unsafe { pointer_out(&comp.instance, f, stringify!($arg), $arg) }?;
                let mut n = 0;
                let outcome = comp.instance.get_number_of(f, &mut n)?;
                out.write(n);
                Ok(outcome)
            })
        }
    };
}

me_count!(
    /// `fmi3GetNumberOfContinuousStates` (Model Exchange).
    fmi3GetNumberOfContinuousStates, GetNumberOfContinuousStates, nContinuousStates
);
me_count!(
    /// `fmi3GetNumberOfEventIndicators` (Model Exchange).
    fmi3GetNumberOfEventIndicators, GetNumberOfEventIndicators, nEventIndicators
);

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
