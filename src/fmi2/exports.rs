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

// ===== getting and setting values =========================================================

macro_rules! get_values {
    ($(#[$doc:meta])* $name:ident, $f:ident, $t:ty, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `vr` and `value` hold `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            let f = Function::$f;
            guarded!(c, f, |comp| {
                    let apart = Span::of(value, nvr);
                    // SAFETY: contract: `vr` holds `nvr` value references (copied first if
                    // they overlap `value`).
                    let vr = unsafe {
                        array_in_apart(&comp.instance, f, "vr", vr, "nvr", nvr, apart, &mut comp.scratch.vr)
                    }?;
                    // SAFETY: contract: `value` has room for `nvr` values; no input left
                    // in use overlaps it.
                    let out = unsafe { array_out(&comp.instance, f, "value", value, "nvr", nvr) }?;
                    comp.instance.$method(vr, out)
            })
        }
    };
}

macro_rules! set_values {
    ($(#[$doc:meta])* $name:ident, $f:ident, $t:ty, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `vr` and `value` hold `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            let f = Function::$f;
            guarded!(c, f, |comp| {
                    // SAFETY: contract: `vr` holds `nvr` value references.
                    let vr = unsafe { array_in(&comp.instance, f, "vr", vr, "nvr", nvr) }?;
                    // SAFETY: contract: `value` holds `nvr` values.
                    let values = unsafe { array_in(&comp.instance, f, "value", value, "nvr", nvr) }?;
                    comp.instance.$method(vr, values)
            })
        }
    };
}

get_values!(
    /// `fmi2GetReal`.
    fmi2GetReal, GetReal, fmi2Real, get_real
);
get_values!(
    /// `fmi2GetInteger`.
    fmi2GetInteger, GetInteger, fmi2Integer, get_integer
);
get_values!(
    /// `fmi2GetBoolean` (values as C int 1/0).
    fmi2GetBoolean, GetBoolean, fmi2Boolean, get_boolean
);
set_values!(
    /// `fmi2SetReal`: NaN/inf refused; the whole array is checked before any value changes.
    fmi2SetReal, SetReal, fmi2Real, set_real
);
set_values!(
    /// `fmi2SetInteger`.
    fmi2SetInteger, SetInteger, fmi2Integer, set_integer
);
set_values!(
    /// `fmi2SetBoolean` (any nonzero value is true).
    fmi2SetBoolean, SetBoolean, fmi2Boolean, set_boolean
);

/// `fmi2GetString`: the models have no String variables (nvr > 0 ⇒ unknown value reference).
///
/// # Safety
/// `c` is NULL or a live instance; `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let f = Function::GetString;
    guarded!(c, f, |comp| {
        // SAFETY: contract: `vr` holds `nvr` value references.
        let vr = unsafe { array_in(&comp.instance, f, "vr", vr, "nvr", nvr) }?;
        // not written: only checked
        check_out(&comp.instance, f, "value", value, "nvr", nvr)?;
        comp.instance.get_string(vr)
    })
}

/// `fmi2SetString`: the models have no String variables (nvr > 0 ⇒ unknown value reference).
///
/// # Safety
/// `c` is NULL or a live instance; `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let f = Function::SetString;
    guarded!(c, f, |comp| {
        // SAFETY: contract: `vr` holds `nvr` value references.
        let vr = unsafe { array_in(&comp.instance, f, "vr", vr, "nvr", nvr) }?;
        // SAFETY: contract: `value` holds `nvr` pointers (not read).
        unsafe { array_in(&comp.instance, f, "value", value, "nvr", nvr) }?;
        comp.instance.set_string(vr)
    })
}

// ===== FMU state ==========================================================================

/// `fmi2GetFMUstate`: `*FMUstate == NULL` allocates a new state, else it is overwritten.
///
/// # Safety
/// `c` is NULL or a live instance; `FMUstate` is NULL or points to an `fmi2FMUstate` that
/// is NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Function::GetFMUstate;
    // SAFETY: forwarded contract (as documented above).
    guarded!(c, f, |comp| unsafe { fmu_state::get(comp, f, FMUstate) })
}

/// `fmi2SetFMUstate`: restores a state (also from StepFailed and Error).
///
/// # Safety
/// `c` is NULL or a live instance; `FMUstate` is NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    let f = Function::SetFMUstate;
    // SAFETY: forwarded contract (as documented above).
    guarded!(c, f, |comp| unsafe { fmu_state::set(comp, f, FMUstate) })
}

/// `fmi2FreeFMUstate`: frees a state this instance created and sets `*FMUstate = NULL`
/// (`*FMUstate == NULL`: nothing to do).
///
/// # Safety
/// `c` is NULL or a live instance; `FMUstate` is NULL or points to an `fmi2FMUstate` that
/// is NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Function::FreeFMUstate;
    // SAFETY: forwarded contract (as documented above).
    guarded!(c, f, |comp| unsafe { fmu_state::free(comp, f, FMUstate) })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` is NULL or a live instance; `FMUstate` a live state of this FMU; `size` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let f = Function::SerializedFMUstateSize;
    // SAFETY: forwarded contract (as documented above).
    guarded!(c, f, |comp| unsafe {
        fmu_state::size(comp, f, FMUstate, size)
    })
}

/// `fmi2SerializeFMUstate`: `size` must be at least `fmi2SerializedFMUstateSize` (that
/// many bytes are written, the rest of the buffer is not touched).
///
/// # Safety
/// `c` is NULL or a live instance; `FMUstate` a live state of this FMU; `serializedState`
/// has room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = Function::SerializeFMUstate;
    // SAFETY: forwarded contract (as documented above).
    guarded!(c, f, |comp| unsafe {
        fmu_state::serialize(comp, f, FMUstate, serializedState, size)
    })
}

/// `fmi2DeSerializeFMUstate`: `*FMUstate == NULL` allocates a new state, else it is
/// overwritten. Refuses (fmi2Error) anything that is not an intact image of this model.
///
/// # Safety
/// `c` is NULL or a live instance; `serializedState` holds `size` bytes; `FMUstate` is NULL
/// or points to an `fmi2FMUstate` that is NULL or a live state of this FMU.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Function::DeSerializeFMUstate;
    // SAFETY: forwarded contract (as documented above).
    guarded!(c, f, |comp| unsafe {
        fmu_state::deserialize(comp, f, serializedState, size, FMUstate)
    })
}

// ===== derivatives and capabilities not offered =======================================================

/// `fmi2GetDirectionalDerivative`: the exact directional derivative of the outputs (and,
/// in Model Exchange, the state derivatives) along a seed of the inputs (and states).
///
/// # Safety
/// `c` is NULL or a live instance; `vUnknown_ref` and `dvUnknown` hold `nUnknown`
/// elements, `vKnown_ref` and `dvKnown` hold `nKnown`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let f = Function::GetDirectionalDerivative;
    guarded!(c, f, |comp| {
        // the inputs that overlap `dvUnknown` (an in-place seed, say) are copied first
        let apart = Span::of(dvUnknown, nUnknown);
        let (i, scratch) = (&comp.instance, &mut comp.scratch);
        // SAFETY: contract: `vUnknown_ref` holds `nUnknown` value references.
        let unknown = unsafe {
            array_in_apart(
                i,
                f,
                "vUnknown_ref",
                vUnknown_ref,
                "nUnknown",
                nUnknown,
                apart,
                &mut scratch.vr,
            )
        }?;
        // SAFETY: contract: `vKnown_ref` holds `nKnown` value references.
        let known = unsafe {
            array_in_apart(
                i,
                f,
                "vKnown_ref",
                vKnown_ref,
                "nKnown",
                nKnown,
                apart,
                &mut scratch.vr2,
            )
        }?;
        // SAFETY: contract: `dvKnown` holds `nKnown` seeds.
        let dv_known = unsafe {
            array_in_apart(
                i,
                f,
                "dvKnown",
                dvKnown,
                "nKnown",
                nKnown,
                apart,
                &mut scratch.real,
            )
        }?;
        // SAFETY: contract: `dvUnknown` has room for `nUnknown` values; no input left in
        // use overlaps it.
        let dv_unknown = unsafe { array_out(i, f, "dvUnknown", dvUnknown, "nUnknown", nUnknown) }?;
        comp.instance
            .get_directional_derivative(unknown, known, dv_known, dv_unknown)
    })
}

/// `fmi2SetRealInputDerivatives`: the input derivatives (orders 1..2) applied over the next
/// step (fmi2Error for a model that holds its inputs, canInterpolateInputs="false").
///
/// # Safety
/// `c` is NULL or a live instance; `vr`, `order` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let f = Function::SetRealInputDerivatives;
    guarded!(c, f, |comp| {
        // SAFETY: contract: `vr` holds `nvr` value references.
        let vr = unsafe { array_in(&comp.instance, f, "vr", vr, "nvr", nvr) }?;
        // SAFETY: contract: `order` holds `nvr` orders.
        let order = unsafe { array_in(&comp.instance, f, "order", order, "nvr", nvr) }?;
        // SAFETY: contract: `value` holds `nvr` values.
        let values = unsafe { array_in(&comp.instance, f, "value", value, "nvr", nvr) }?;
        comp.instance.set_real_input_derivatives(vr, order, values)
    })
}

/// `fmi2GetRealOutputDerivatives`: exact output derivatives from the model's equations
/// (orders 1..maxOutputDerivativeOrder; fmi2Error where that is 0).
///
/// # Safety
/// `c` is NULL or a live instance; `vr` and `order` hold `nvr` elements, `value` has room
/// for `nvr` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = Function::GetRealOutputDerivatives;
    guarded!(c, f, |comp| {
        let apart = Span::of(value, nvr);
        let (i, scratch) = (&comp.instance, &mut comp.scratch);
        // SAFETY: contract: `vr` holds `nvr` value references (copied if they overlap `value`).
        let vr = unsafe { array_in_apart(i, f, "vr", vr, "nvr", nvr, apart, &mut scratch.vr) }?;
        // SAFETY: contract: `order` holds `nvr` orders (copied if they overlap `value`).
        let order =
            unsafe { array_in_apart(i, f, "order", order, "nvr", nvr, apart, &mut scratch.int) }?;
        // SAFETY: contract: `value` has room for `nvr` values; no input left in use overlaps it.
        let out = unsafe { array_out(i, f, "value", value, "nvr", nvr) }?;
        comp.instance.get_real_output_derivatives(vr, order, out)
    })
}

/// `fmi2CancelStep`: not supported (no asynchronous steps; fmi2Error).
///
/// # Safety
/// `c` is NULL or a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    let f = Function::CancelStep;
    guarded!(c, f, |comp| comp
        .instance
        .unsupported(f, "canRunAsynchronuously=\"false\""))
}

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

#[path = "me_exports.rs"]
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
