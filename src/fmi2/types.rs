//! The C types of FMI 2.0 (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) with their spec names.
//!
//! Rules (checklist section 0): `fmi2Boolean` is a C `int` (never Rust `bool`); enums that
//! the FMU *receives* (`fmi2Type`, `fmi2StatusKind`) are plain `c_int` plus constants, because
//! an out-of-range value in a Rust enum would be undefined behaviour; `fmi2Status`, which the
//! FMU only *produces*, is a `#[repr(C)]` enum.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
/// A C `int`: 4 bytes. `fmi2True` = 1, `fmi2False` = 0; on input any nonzero value is true.
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Status` (returned by almost every function; `fmi2Pending` is part of the C enum but
/// never returned: this FMU has no asynchronous steps).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum fmi2Status {
    fmi2OK = 0,
    fmi2Warning = 1,
    fmi2Discard = 2,
    fmi2Error = 3,
    fmi2Fatal = 4,
    fmi2Pending = 5,
}

impl From<crate::fmi_core::outcome::Status> for fmi2Status {
    #[inline]
    fn from(s: crate::fmi_core::outcome::Status) -> fmi2Status {
        use crate::fmi_core::outcome::Status;
        match s {
            Status::Ok => fmi2Status::fmi2OK,
            Status::Warning => fmi2Status::fmi2Warning,
            Status::Discard => fmi2Status::fmi2Discard,
            Status::Error => fmi2Status::fmi2Error,
            Status::Fatal => fmi2Status::fmi2Fatal,
        }
    }
}

/// `fmi2Type` (argument of `fmi2Instantiate`).
pub type fmi2Type = c_int;
pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2StatusKind` (argument of `fmi2Get*Status`).
pub type fmi2StatusKind = c_int;
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `void logger(fmi2ComponentEnvironment, fmi2String instanceName, fmi2Status status,
/// fmi2String category, fmi2String message, ...)`. The FMU always calls it with a fully
/// formatted message (`%` escaped as `%%`) and no variadic arguments.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
/// `void* allocateMemory(size_t nobj, size_t size)` (never called: the FMU declares
/// `canNotUseMemoryManagementFunctions="true"`).
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// `void freeMemory(void* obj)` (never called).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// `void stepFinished(fmi2ComponentEnvironment, fmi2Status)` (only for asynchronous
/// `fmi2DoStep`, which this FMU does not do).
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// `fmi2CallbackFunctions`: field order is part of the ABI.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

// ABI sizes the checklist insists on (checked at compile time).
const _: () = {
    assert!(std::mem::size_of::<fmi2Boolean>() == 4);
    assert!(std::mem::size_of::<fmi2Status>() == std::mem::size_of::<c_int>());
    assert!(std::mem::size_of::<fmi2ValueReference>() == 4);
    assert!(std::mem::size_of::<fmi2CallbackLogger>() == std::mem::size_of::<*const c_void>());
    assert!(
        std::mem::size_of::<fmi2CallbackFunctions>() == 5 * std::mem::size_of::<*const c_void>()
    );
};

#[cfg(test)]
mod tests {
    use super::*;
    use std::mem::offset_of;

    #[test]
    fn callback_struct_field_order() {
        let p = std::mem::size_of::<*const c_void>();
        assert_eq!(offset_of!(fmi2CallbackFunctions, logger), 0);
        assert_eq!(offset_of!(fmi2CallbackFunctions, allocateMemory), p);
        assert_eq!(offset_of!(fmi2CallbackFunctions, freeMemory), 2 * p);
        assert_eq!(offset_of!(fmi2CallbackFunctions, stepFinished), 3 * p);
        assert_eq!(
            offset_of!(fmi2CallbackFunctions, componentEnvironment),
            4 * p
        );
    }

    #[test]
    fn status_values() {
        assert_eq!(fmi2Status::fmi2OK as c_int, 0);
        assert_eq!(fmi2Status::fmi2Warning as c_int, 1);
        assert_eq!(fmi2Status::fmi2Discard as c_int, 2);
        assert_eq!(fmi2Status::fmi2Error as c_int, 3);
        assert_eq!(fmi2Status::fmi2Fatal as c_int, 4);
        assert_eq!(fmi2Status::fmi2Pending as c_int, 5);
        assert_eq!(fmi2CoSimulation, 1);
        assert_eq!(fmi2Terminated, 3);
        assert_eq!(fmi2LastSuccessfulTime, 2);
    }
}
