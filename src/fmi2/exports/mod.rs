//! The 34 FMI 2.0 Co-Simulation functions (25 common + 9 CS), exported unprefixed.
//!
//! Every export: (1) checks the component pointer (NULL, misaligned or not carrying our
//! cookie ⇒ `fmi2Error`, nothing dereferenced beyond the cookie word), (2) checks pointer
//! arguments and array lengths (`n > 0` with a NULL array ⇒ logged `fmi2Error`; `n = 0` never
//! touches the array), (3) runs the safe core inside `catch_unwind` (a panic is logged and
//! becomes `fmi2Error`, instance state Error; `fmi2Instantiate` returns NULL). Nothing
//! unwinds across the C boundary.
//!
//! Pointer validity that cannot be checked (documented contract, as for every C API):
//! a non-NULL `fmi2Component` must come from `fmi2Instantiate` and not be freed yet; arrays
//! must hold the announced number of elements; strings must be NUL-terminated. A non-NULL
//! `fmi2FMUstate` that this instance did not create is accepted only if it carries the
//! snapshot cookie and the same model GUID — but reading that cookie from a dangling or
//! foreign pointer is undefined behaviour that no C library can rule out.
//!
//! FMU state ownership: a state created by `fmi2GetFMUstate` / `fmi2DeSerializeFMUstate`
//! (with `*FMUstate == NULL`) belongs to the instance that created it; it is freed by
//! `fmi2FreeFMUstate` on that instance or, at the latest, by its `fmi2FreeInstance`. Other
//! instances of the same model may read (Set, Serialize) or overwrite (Get, DeSerialize) it,
//! but not free it.
#![allow(non_snake_case)]

use super::face::FMI2;
use super::logger::from_callbacks;
use super::types::*;
use crate::component::{fmu_state, free_component, guard_version, set_debug_logging, Component};
use crate::fmi_core::args::{
    array_in, array_in_apart, array_out, check_out, panic_message, pointer_out, Span,
};
use crate::fmi_core::instance::Instance;
use crate::fmi_core::layer::Interface;
use crate::fmi_core::logger::{Category, Logger};
use crate::fmi_core::outcome::{Outcome, Status};
use crate::fmi_core::registry;
use crate::fmi_core::step::{StatusKind, StatusQuery, StepReport};
use crate::fmi_core::uri;
use crate::operations::Function;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// Runs a closure on the component behind `c` through [`guard`]; the closure is defined
/// outside the `unsafe` block, so every unsafe operation inside it needs its own block.
macro_rules! guarded {
    ($c:expr, $f:expr, |$comp:ident| $body:expr) => {{
        let body = |$comp: &mut Component| -> Outcome { $body };
        // SAFETY: the export's contract: `c` is NULL or a live instance from
        // `fmi2Instantiate`, not used concurrently.
        unsafe { guard($c, $f, body) }
    }};
}

/// The models `fmi2Instantiate` chooses from by GUID ([`registry::MODELS`], or a registry
/// of test models).
pub use crate::fmi_core::registry::Registry;

/// THE helper every instance function goes through: finds the component behind `c`, runs
/// `body` on it catching panics, lets the core settle the outcome (Error moves the
/// instance to state Error) and maps it to `fmi2Status`.
///
/// # Safety
/// `c` is NULL or a live instance from `fmi2Instantiate`, not used concurrently.
unsafe fn guard(
    c: fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Component) -> Outcome,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { guard_version(c, f, &FMI2, body) }.into()
}

/// `const char* fmi2GetTypesPlatform(void)`: `"default"`.
///
/// # Safety
/// None needed; `unsafe` only for uniformity with the other exports.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `const char* fmi2GetVersion(void)`: `"2.0"`.
///
/// # Safety
/// None needed; `unsafe` only for uniformity with the other exports.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

// ===== creation and destruction ===========================================================

/// `fmi2SetDebugLogging`. Unknown category names are ignored with `fmi2Warning`.
///
/// # Safety
/// `c` is NULL or a live instance; `categories` holds `nCategories` NULL or NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let f = Function::SetDebugLogging;
    // SAFETY: forwarded contract.
    guarded!(c, f, |comp| unsafe {
        set_debug_logging(comp, f, loggingOn != 0, nCategories, categories)
    })
}

/// `fmi2Instantiate`: picks the model by GUID in [`registry::MODELS`].
///
/// # Safety
/// Strings are NULL or NUL-terminated; `functions` is NULL or points to a callbacks struct.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: forwarded contract.
    unsafe {
        instantiate_with(
            registry::MODELS,
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            visible,
            loggingOn,
        )
    }
}

/// `fmi2Instantiate` choosing from a caller-supplied registry (tests, and hosts that
/// register models of their own). The other arguments are those of `fmi2Instantiate`.
///
/// # Safety
/// As for [`fmi2Instantiate`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_with(
    registry: Registry,
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    // Copy the callback fields (the caller may free its struct after we return).
    let callbacks = if functions.is_null() || !functions.is_aligned() {
        None
    } else {
        // SAFETY: contract: a non-NULL `functions` points to an fmi2CallbackFunctions;
        // every field is a nullable pointer, valid for any bit pattern a C caller sends.
        Some(unsafe { functions.read() })
    };
    let name: Vec<u8> = if instanceName.is_null() {
        Vec::new()
    } else {
        // SAFETY: contract: a non-NULL instanceName is NUL-terminated.
        unsafe { CStr::from_ptr(instanceName) }.to_bytes().to_vec()
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let logger = from_callbacks(callbacks.as_ref(), &name, loggingOn != 0);
        // SAFETY: forwarded contract for the two strings.
        unsafe {
            instantiate_checked(
                registry,
                logger,
                &name,
                fmuType,
                fmuGUID,
                fmuResourceLocation,
            )
        }
    }));
    match result {
        Ok(c) => c,
        Err(payload) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                from_callbacks(callbacks.as_ref(), &name, loggingOn != 0).status(
                    Status::Error,
                    format_args!(
                        "fmi2Instantiate: internal error (panic: {})",
                        panic_message(&*payload)
                    ),
                )
            }));
            ptr::null_mut()
        }
    }
}

/// # Safety
/// `guid` and `resource` are NULL or NUL-terminated.
unsafe fn instantiate_checked(
    registry: Registry,
    logger: Logger,
    name: &[u8],
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource: fmi2String,
) -> fmi2Component {
    const F: &str = "fmi2Instantiate";
    let fail = |args: std::fmt::Arguments<'_>| {
        logger.status(Status::Error, format_args!("{F}: {args}"));
        ptr::null_mut()
    };
    if name.is_empty() {
        return fail(format_args!("argument instanceName is NULL or empty"));
    }
    if fmu_type != fmi2CoSimulation && fmu_type != fmi2ModelExchange {
        return fail(format_args!(
            "fmuType = {fmu_type} is unknown: this FMU implements fmi2ModelExchange = 0 and fmi2CoSimulation = 1"
        ));
    }
    if guid.is_null() {
        return fail(format_args!("argument fmuGUID is NULL"));
    }
    // SAFETY: contract: NUL-terminated.
    let guid_bytes = unsafe { CStr::from_ptr(guid) }.to_bytes();
    let Some(entry) = registry::find(registry, guid_bytes) else {
        // the models of the registry this call chose from (not necessarily MODELS)
        return fail(format_args!(
            "wrong GUID '{}': no model in this binary has it (the binary and modelDescription.xml do not match); models here: {}",
            String::from_utf8_lossy(guid_bytes),
            registry::known(registry)
        ));
    };
    let resource_path = if resource.is_null() {
        None
    } else {
        // SAFETY: contract: NUL-terminated.
        let bytes = unsafe { CStr::from_ptr(resource) }.to_bytes();
        if bytes.is_empty() {
            None
        } else {
            match uri::parse_file_uri(bytes) {
                Ok(p) => Some(p),
                Err(e) => {
                    logger.status(
                        Status::Warning,
                        format_args!(
                            "{F}: fmuResourceLocation = '{}' not understood ({e}); ignored (this model needs no resources)",
                            String::from_utf8_lossy(bytes)
                        ),
                    );
                    None
                }
            }
        }
    };
    let model = entry.new_model();
    logger.log(
        Status::Ok,
        Category::Events,
        format_args!(
            "{F}: {} instantiated for {} (GUID {}), resources: {}",
            entry.model_identifier,
            if fmu_type == fmi2ModelExchange {
                "Model Exchange"
            } else {
                "Co-Simulation"
            },
            entry.guid(),
            resource_path
                .as_ref()
                .map_or("none".into(), |p| String::from_utf8_lossy(p.as_bytes()))
        ),
    );
    let guid = entry.guid().to_owned();
    let interface = if fmu_type == fmi2ModelExchange {
        Interface::ModelExchange
    } else {
        Interface::CoSimulation
    };
    let instance = Instance::new(&FMI2, interface, model, guid, logger, resource_path);
    Component::boxed(instance) as fmi2Component
}

/// `fmi2FreeInstance`: frees the instance and the FMU states it created. NULL: no-op.
///
/// # Safety
/// `c` is NULL or a live instance, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: forwarded contract.
    unsafe { free_component(c) }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded!(c, Function::SetupExperiment, |comp| {
        comp.instance.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded!(c, Function::EnterInitializationMode, |comp| comp
        .instance
        .enter_initialization_mode())
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded!(c, Function::ExitInitializationMode, |comp| comp
        .instance
        .exit_initialization_mode())
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded!(c, Function::Terminate, |comp| comp.instance.terminate())
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded!(c, Function::Reset, |comp| comp.instance.reset())
}

mod derivatives;
mod values;
pub use derivatives::*;
pub use values::*;

// ===== stepping and status ================================================================

/// `fmi2DoStep`. No allocation unless a message is logged.
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded!(c, Function::DoStep, |comp| {
        // FMI 2.0 reports a model stop by Discard and the status queries, not out-flags
        let mut report = StepReport::default();
        comp.instance.do_step(
            currentCommunicationPoint,
            communicationStepSize,
            &mut report,
        )
    })
}

/// The core's view of an `fmi2StatusKind`.
#[allow(non_upper_case_globals)]
pub(crate) fn status_kind(kind: fmi2StatusKind) -> StatusKind {
    let (name, asks) = match kind {
        fmi2DoStepStatus => ("fmi2DoStepStatus", None),
        fmi2PendingStatus => ("fmi2PendingStatus", None),
        fmi2LastSuccessfulTime => (
            "fmi2LastSuccessfulTime",
            Some(StatusQuery::LastSuccessfulTime),
        ),
        fmi2Terminated => ("fmi2Terminated", Some(StatusQuery::Terminated)),
        _ => ("an unknown fmi2StatusKind", None),
    };
    StatusKind {
        code: kind,
        name,
        asks,
    }
}

macro_rules! status_query {
    ($(#[$doc:meta])* $name:ident, $f:ident, $t:ty, |$inst:ident, $kind:ident, $out:ident| $body:expr) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `value` is NULL or writable.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, s: fmi2StatusKind, value: *mut $t) -> fmi2Status {
            let f = Function::$f;
            guarded!(c, f, |comp| {
                    // SAFETY: contract.
                    let $out = unsafe { pointer_out(&comp.instance, f, "value", value) }?;
                    let $inst = &mut comp.instance;
                    let $kind = status_kind(s);
                    $body
            })
        }
    };
}

status_query!(
    /// `fmi2GetStatus`: no asynchronous steps, so every kind is unavailable (fmi2Discard).
    fmi2GetStatus, GetStatus, fmi2Status, |inst, kind, _out| inst.get_status(kind)
);
status_query!(
    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` (other kinds: fmi2Discard).
    fmi2GetRealStatus, GetRealStatus, fmi2Real, |inst, kind, out| {
        let mut t = 0.0;
        let outcome = inst.get_real_status(kind, &mut t)?;
        out.write(t);
        Ok(outcome)
    }
);
status_query!(
    /// `fmi2GetIntegerStatus`: no kinds defined in FMI 2.0 (fmi2Discard).
    fmi2GetIntegerStatus, GetIntegerStatus, fmi2Integer, |inst, kind, _out| inst.get_integer_status(kind)
);
status_query!(
    /// `fmi2GetBooleanStatus`: `fmi2Terminated` (other kinds: fmi2Discard).
    fmi2GetBooleanStatus, GetBooleanStatus, fmi2Boolean, |inst, kind, out| {
        let mut b = false;
        let outcome = inst.get_boolean_status(kind, &mut b)?;
        out.write(if b { fmi2True } else { fmi2False });
        Ok(outcome)
    }
);
status_query!(
    /// `fmi2GetStringStatus`: nothing pending, so unavailable (fmi2Discard).
    fmi2GetStringStatus, GetStringStatus, fmi2String, |inst, kind, _out| inst.get_string_status(kind)
);

#[path = "../me_exports.rs"]
mod me_exports;
pub use me_exports::*;

/// The 44 exported names (25 common + 9 Co-Simulation + 10 Model Exchange), for tests and
/// the exporter.
pub const EXPORTED_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    // Co-Simulation
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    // Model Exchange
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];
