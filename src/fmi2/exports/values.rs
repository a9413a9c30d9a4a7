//! Getting and setting values, and the FMU-state functions.
#![allow(non_snake_case)]

use super::*;
use crate::component::{get_values, set_values, ValueArgs};

// ===== getting and setting values =========================================================

/// The names of the typed Get/Set arguments in the FMI 2.0 headers (one count for both).
const VALUE_ARGS: ValueArgs = ["vr", "nvr", "value", "nvr"];

/// The typed Get and Set exports, one row per FMI 2.0 type: the two C names, the C element
/// type, the two operations and the core's two methods; the bodies are the component's
/// `get_values` and `set_values`.
macro_rules! typed_values {
    ($(
        $(#[$doc:meta])*
        $get:ident / $set:ident, $t:ty, $fget:ident / $fset:ident, $mget:ident / $mset:ident;
    )*) => {$(
        #[doc = concat!("`", stringify!($get), "`.")]
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `vr` and `value` hold `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            let f = Function::$fget;
            guarded!(c, f, |comp| {
                // SAFETY: forwarded contract.
                unsafe { get_values(comp, f, VALUE_ARGS, (vr, nvr), (value, nvr), |i, vr, v| i.$mget(vr, v)) }
            })
        }

        #[doc = concat!("`", stringify!($set), "`.")]
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is NULL or a live instance; `vr` and `value` hold `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            let f = Function::$fset;
            guarded!(c, f, |comp| {
                // SAFETY: forwarded contract.
                unsafe { set_values(comp, f, VALUE_ARGS, (vr, nvr), (value, nvr), |i, vr, v| i.$mset(vr, v)) }
            })
        }
    )*};
}

typed_values! {
    /// Set: NaN/inf refused; the whole array is checked before any value changes.
    fmi2GetReal / fmi2SetReal, fmi2Real, GetReal / SetReal, get_real / set_real;
    fmi2GetInteger / fmi2SetInteger, fmi2Integer, GetInteger / SetInteger, get_integer / set_integer;
    /// Values as C int 1/0 (on Set any nonzero value is true).
    fmi2GetBoolean / fmi2SetBoolean, fmi2Boolean, GetBoolean / SetBoolean, get_boolean / set_boolean;
}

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
