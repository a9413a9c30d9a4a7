//! The FMU-state functions (the bodies are shared with FMI 2.0).
#![allow(non_snake_case)]

use super::*;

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
