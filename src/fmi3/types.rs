//! The C types of FMI 3.0 (headers fmi3PlatformTypes.h and fmi3FunctionTypes.h, v3.0.2)
//! with their spec names.
//!
//! `fmi3Boolean` (C `bool`) is taken as a byte: a value a host writes into a `bool`
//! argument or array is read as `!= 0`, never as a Rust `bool` (which would be undefined
//! behaviour for anything but 0 and 1). Same size, alignment and passing as C `bool`.
#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3Status` (a C enum: an `int`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

impl From<crate::fmi_core::outcome::Status> for fmi3Status {
    fn from(s: crate::fmi_core::outcome::Status) -> Self {
        use crate::fmi_core::outcome::Status as S;
        match s {
            S::Ok => fmi3Status::fmi3OK,
            S::Warning => fmi3Status::fmi3Warning,
            S::Discard => fmi3Status::fmi3Discard,
            S::Error => fmi3Status::fmi3Error,
            S::Fatal => fmi3Status::fmi3Fatal,
        }
    }
}

/// `fmi3DependencyKind` and `fmi3IntervalQualifier` (C enums: `int`).
pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

/// `fmi3LogMessageCallback(instanceEnvironment, status, category, message)`; the status
/// as the C enum's `int`.
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, c_int, fmi3String, fmi3String)>;
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
