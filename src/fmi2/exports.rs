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
use crate::fmi_core::args::{
    array_in, array_in_apart, array_out, bad_pointer, check_out, panic_message, pointer_out, Span,
};
use crate::fmi_core::face::Face;
use crate::fmi_core::instance::Instance;
use crate::fmi_core::layer::Interface;
use crate::fmi_core::logger::{Category, Logger};
use crate::fmi_core::outcome::{Done, Outcome, Status};
use crate::fmi_core::registry;
use crate::fmi_core::snapshot::{Snapshot, SNAPSHOT_COOKIE};
use crate::fmi_core::step::{StatusKind, StatusQuery, StepReport};
use crate::fmi_core::uri;
use crate::operations::Function;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

pub(crate) const COMPONENT_COOKIE: u64 = u64::from_le_bytes(*b"SRVOINST");

/// What an `fmi2Component` points to. `#[repr(C)]`: the cookie is the first word.
#[repr(C)]
pub(crate) struct Component {
    pub(crate) cookie: u64,
    pub(crate) instance: Instance,
    /// FMU states created by this instance (freed at the latest with the instance).
    pub(crate) owned_states: Vec<*mut Snapshot>,
    /// Copies of input arrays that overlap the call's output array
    /// ([`super::args::array_in_apart`]); empty until an importer passes overlapping arrays.
    pub(crate) scratch: Scratch,
}

/// The buffers of [`Component::scratch`]: one per input array of a call that has an output
/// array (value references, seeds, orders), grown on first use and kept.
#[derive(Default)]
pub(crate) struct Scratch {
    pub(crate) vr: Vec<u32>,
    pub(crate) vr2: Vec<u32>,
    pub(crate) real: Vec<f64>,
    pub(crate) int: Vec<i32>,
}

impl Component {
    /// A new component around `instance`; the pointer the master receives.
    pub(crate) fn boxed(instance: Instance) -> *mut std::ffi::c_void {
        Box::into_raw(Box::new(Component {
            cookie: COMPONENT_COOKIE,
            instance,
            owned_states: Vec::new(),
            scratch: Scratch::default(),
        })) as *mut std::ffi::c_void
    }

    /// Takes ownership of a new FMU state; the pointer the master receives.
    pub(crate) fn own(&mut self, s: Snapshot) -> fmi2FMUstate {
        let p = Box::into_raw(Box::new(s));
        self.owned_states.push(p);
        p as fmi2FMUstate
    }
}

impl Drop for Component {
    fn drop(&mut self) {
        for p in self.owned_states.drain(..) {
            // SAFETY: every pointer in `owned_states` came from `Box::into_raw` in this
            // module and is removed from the list when it is freed: live and owned here.
            drop(unsafe { Box::from_raw(p) });
        }
        // Clears the cookie so that a freed instance is refused while its memory is not
        // reused. A plain `self.cookie = 0` is a dead store (the memory is freed right
        // after) that the optimiser removes in the shipped library (fat LTO, opt-level 3);
        // a volatile store is kept. Checked on the release library by scripts/memcheck.sh
        // (tools/memcheck/freed_pointers.c under an allocator that never touches freed memory).
        crate::fmi_core::args::clear_cookie(&mut self.cookie);
    }
}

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

/// The component behind `c`, if `c` looks like one of ours.
///
/// # Safety
/// `c` is NULL or points to at least 8 readable bytes (FMI contract: a live instance).
pub(crate) unsafe fn component_ptr(c: fmi2Component) -> Option<*mut Component> {
    let p = c as *mut Component;
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // SAFETY: by the contract `c` is a live `Component`, whose first field (`repr(C)`) is
    // the u64 cookie; only that word is read before the cookie is confirmed.
    let cookie = unsafe { (c as *const u64).read() };
    (cookie == COMPONENT_COOKIE).then_some(p)
}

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

/// [`guard`] for the functions of one FMI version (also the FMI 3.0 face's): an instance
/// of the other version (an `fmi2Component` passed to an fmi3 function, or the reverse) is
/// refused with a logged Error.
///
/// # Safety
/// `c` is NULL or a live instance of this library, not used concurrently.
pub(crate) unsafe fn guard_version(
    c: *mut std::ffi::c_void,
    f: Function,
    face: &'static dyn Face,
    body: impl FnOnce(&mut Component) -> Outcome,
) -> Status {
    // SAFETY: forwarded contract.
    let Some(p) = (unsafe { component_ptr(c) }) else {
        return Status::Error;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `p` is a live component, and FMI forbids concurrent calls on one
        // instance, so this is the only reference to it.
        let comp = unsafe { &mut *p };
        if comp.instance.face().version() != face.version() {
            let r: Outcome = Err(comp.instance.error(
                f,
                format_args!(
                    "called with an instance of FMI {} (from the other version's Instantiate function); nothing was done",
                    comp.instance.face().version()
                ),
            ));
            return r;
        }
        let outcome = body(comp);
        comp.instance.settle(&outcome);
        outcome
    }));
    match result {
        Ok(outcome) => Status::from(outcome),
        Err(payload) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: the closure's reference ended with the unwind; `p` is still live.
                let comp = unsafe { &mut *p };
                comp.instance.after_panic(f, panic_message(&*payload));
            }));
            Status::Error
        }
    }
}

/// Resolves an `fmi2FMUstate` to a snapshot: one of this instance's own states, or a state
/// of another instance that carries the snapshot cookie (the GUID is checked by the core).
///
/// # Safety
/// `s` is non-NULL and, if not one of `comp`'s own states, a live state of this library.
pub(crate) unsafe fn resolve<'a>(
    comp: &mut Component,
    f: Function,
    s: fmi2FMUstate,
) -> Outcome<&'a mut Snapshot> {
    let sp = s as *mut Snapshot;
    if comp.owned_states.contains(&sp) {
        // SAFETY: created and still owned by this instance: live; FMI forbids concurrent
        // use, so no other reference exists during this call.
        return Ok(unsafe { &mut *sp });
    }
    if !sp.is_aligned() {
        return Err(bad_pointer(
            &comp.instance,
            f,
            "FMUstate",
            "not an FMU state of this FMU",
        ));
    }
    // SAFETY: by the contract a foreign pointer is a live state of another instance of
    // this library; only its first word (the cookie, `repr(C)`) is read before checking.
    let cookie = unsafe { (s as *const u64).read() };
    if cookie != SNAPSHOT_COOKIE {
        return Err(bad_pointer(
            &comp.instance,
            f,
            "FMUstate",
            "not an FMU state of this FMU",
        ));
    }
    // SAFETY: the cookie identifies a `Snapshot` allocated by this module (contract above).
    Ok(unsafe { &mut *sp })
}

// ===== inquire platform and version =======================================================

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

/// The body of `fmi2SetDebugLogging` and `fmi3SetDebugLogging`: the category names (a NULL
/// entry is reported by the core), then the core's [`Instance::set_debug_logging`].
///
/// # Safety
/// `categories` holds `n` pointers, each NULL or a NUL-terminated string.
pub(crate) unsafe fn set_debug_logging(
    comp: &mut Component,
    f: Function,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Outcome {
    // SAFETY: contract: `categories` holds `n` pointers.
    let cats = unsafe {
        array_in(
            &comp.instance,
            f,
            "categories",
            categories,
            "nCategories",
            n,
        )
    }?;
    let names: Vec<Option<&[u8]>> = cats
        .iter()
        .map(|&p| {
            // SAFETY: contract: each non-NULL entry is a NUL-terminated string.
            (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_bytes())
        })
        .collect();
    comp.instance.set_debug_logging(on, &names)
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

/// Frees the component behind `c` if its state table allows it (FreeInstance is legal in
/// every state but one that is mid-call); NULL or a foreign pointer: nothing.
///
/// # Safety
/// `c` is NULL or a live instance of this library, not used afterwards.
pub(crate) unsafe fn free_component(c: *mut std::ffi::c_void) {
    // SAFETY: forwarded contract.
    let Some(p) = (unsafe { component_ptr(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `p` is live and exclusively ours during this call.
        if unsafe { &mut *p }
            .instance
            .begin(Function::FreeInstance)
            .is_ok()
        {
            // SAFETY: `p` came from `Box::into_raw` in `instantiate_checked`; the master
            // gives it up with this call.
            drop(unsafe { Box::from_raw(p) });
        }
    }));
}

// ===== simulation setup ===================================================================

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

/// The bodies of the FMU-state functions, shared by the FMI 2.0 and FMI 3.0 exports (the
/// argument names of messages through the instance's face).
pub(crate) mod fmu_state {
    use super::*;

    /// The body of `fmi2GetFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2GetFMUstate`.
    pub(crate) unsafe fn get(
        comp: &mut Component,
        f: Function,
        FMUstate: *mut fmi2FMUstate,
    ) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        // SAFETY: contract.
        let slot = unsafe { pointer_out(&comp.instance, f, state_arg, FMUstate) }?;
        let current = slot.read();
        if current.is_null() {
            let s = comp.instance.get_fmu_state()?;
            slot.write(comp.own(s));
            Ok(Done::Ok)
        } else {
            // SAFETY: contract: a non-NULL state is a live state of this FMU.
            let s = unsafe { resolve(comp, f, current) }?;
            comp.instance.get_fmu_state_into(s)
        }
    }

    /// The body of `fmi2SetFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2SetFMUstate`.
    pub(crate) unsafe fn set(comp: &mut Component, f: Function, FMUstate: fmi2FMUstate) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        if FMUstate.is_null() {
            return Err(bad_pointer(&comp.instance, f, state_arg, "NULL"));
        }
        // SAFETY: contract.
        let s = unsafe { resolve(comp, f, FMUstate) }?;
        comp.instance.set_fmu_state(s)
    }

    /// The body of `fmi2FreeFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2FreeFMUstate`.
    pub(crate) unsafe fn free(
        comp: &mut Component,
        f: Function,
        FMUstate: *mut fmi2FMUstate,
    ) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        // SAFETY: contract.
        let slot = unsafe { pointer_out(&comp.instance, f, state_arg, FMUstate) }?;
        let current = slot.read();
        if current.is_null() {
            comp.instance.begin(f)?;
            return Ok(Done::Ok);
        }
        let sp = current as *mut Snapshot;
        let Some(pos) = comp.owned_states.iter().position(|&p| p == sp) else {
            // SAFETY: contract.
            unsafe { resolve(comp, f, current) }?;
            return Err(comp.instance.error(
                f,
                format_args!(
                    "the FMU state was created by another instance; free it through that instance"
                ),
            ));
        };
        // SAFETY: owned by this instance, hence live.
        let status = comp.instance.free_fmu_state(unsafe { &*sp });
        if status.is_ok() {
            comp.owned_states.swap_remove(pos);
            // SAFETY: created by `Box::into_raw` here, removed from the owner list just now.
            drop(unsafe { Box::from_raw(sp) });
            slot.write(ptr::null_mut());
        }
        status
    }

    /// The body of `fmi2SerializedFMUstateSize` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2SerializedFMUstateSize`.
    pub(crate) unsafe fn size(
        comp: &mut Component,
        f: Function,
        FMUstate: fmi2FMUstate,
        size: *mut usize,
    ) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        if FMUstate.is_null() {
            return Err(bad_pointer(&comp.instance, f, state_arg, "NULL"));
        }
        // SAFETY: contract.
        let size = unsafe { pointer_out(&comp.instance, f, "size", size) }?;
        // SAFETY: contract.
        let s = unsafe { resolve(comp, f, FMUstate) }?;
        size.write(comp.instance.serialize_fmu_state(f, s)?.len());
        Ok(Done::Ok)
    }

    /// The body of `fmi2SerializeFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2SerializeFMUstate`.
    pub(crate) unsafe fn serialize(
        comp: &mut Component,
        f: Function,
        FMUstate: fmi2FMUstate,
        serializedState: *mut fmi2Byte,
        size: usize,
    ) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        if FMUstate.is_null() {
            return Err(bad_pointer(&comp.instance, f, state_arg, "NULL"));
        }
        // SAFETY: contract: room for `size` bytes.
        let out = unsafe {
            array_out(
                &comp.instance,
                f,
                "serializedState",
                serializedState as *mut u8,
                "size",
                size,
            )
        }?;
        // SAFETY: contract.
        let s = unsafe { resolve(comp, f, FMUstate) }?;
        let bytes = comp.instance.serialize_fmu_state(f, s)?;
        // FMI 2.0.4 section 2.1.8 / FMI 3.0.2 section 2.2.6.4: the environment provides a
        // buffer of length `size`; the image needs the size that SerializedFMUstateSize
        // reported. A larger buffer is fine (the image's own length field says where it
        // ends; the bytes after it are not touched), a smaller one is refused.
        if size < bytes.len() {
            return Err(comp.instance.error(
                f,
                format_args!(
                    "size = {size} is smaller than the serialized state ({} bytes, as {} reports); nothing was written",
                    bytes.len(),
                    comp.instance.fname(Function::SerializedFMUstateSize)
                ),
            ));
        }
        out[..bytes.len()].copy_from_slice(&bytes);
        Ok(Done::Ok)
    }

    /// The body of `fmi2DeSerializeFMUstate` (and of its FMI 3.0 twin).
    ///
    /// # Safety
    /// As for `fmi2DeSerializeFMUstate`.
    pub(crate) unsafe fn deserialize(
        comp: &mut Component,
        f: Function,
        serializedState: *const fmi2Byte,
        size: usize,
        FMUstate: *mut fmi2FMUstate,
    ) -> Outcome {
        let state_arg = comp.instance.face().arg("FMUstate");
        // SAFETY: contract: `size` readable bytes.
        let bytes = unsafe {
            array_in(
                &comp.instance,
                f,
                "serializedState",
                serializedState as *const u8,
                "size",
                size,
            )
        }?;
        // SAFETY: contract.
        let slot = unsafe { pointer_out(&comp.instance, f, state_arg, FMUstate) }?;
        let current = slot.read();
        if current.is_null() {
            let s = comp.instance.deserialize_fmu_state(bytes)?;
            // `bytes` is not used after this point: the slot may lie inside the image
            slot.write(comp.own(s));
            Ok(Done::Ok)
        } else {
            // SAFETY: contract.
            let s = unsafe { resolve(comp, f, current) }?;
            comp.instance.deserialize_fmu_state_into(bytes, s)
        }
    }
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
