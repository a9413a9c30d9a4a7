//! Test support for the `fmi2_*` integration tests: the toy model, a model lookup for
//! `instantiate_with`, and a logger callback that records messages.
#![allow(dead_code, unused_imports)]

pub mod fmu;
pub mod toy;

use servo_fmu::fmi2::types::*;
use servo_fmu::fmus::{self, ModelEntry};
use std::ffi::{c_void, CStr, CString};
use std::sync::Mutex;

pub use toy::{vr, Lag, PANIC_STEP};

/// The toy model as a registry entry.
pub static TOY: ModelEntry = fmus::entry::<Lag>();

pub fn toy_guid() -> CString {
    CString::new((TOY.guid)()).unwrap()
}

/// A lookup that knows only the toy model (for `instantiate_with`).
pub fn toy_lookup(guid: &str) -> Option<&'static ModelEntry> {
    ((TOY.guid)() == guid).then_some(&TOY)
}

/// One logged message, as the C logger received it.
#[derive(Debug, Clone)]
pub struct Record {
    pub env: usize,
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Collects messages; its address is the `componentEnvironment`.
#[derive(Default)]
pub struct Recorder {
    pub records: Mutex<Vec<Record>>,
}

impl Recorder {
    pub fn all(&self) -> Vec<Record> {
        self.records.lock().unwrap().clone()
    }
    pub fn last(&self) -> Record {
        self.all().last().cloned().expect("no message logged")
    }
    pub fn clear(&self) {
        self.records.lock().unwrap().clear();
    }
    pub fn contains(&self, needle: &str) -> bool {
        self.all().iter().any(|r| r.message.contains(needle))
    }
}

fn lossy(p: fmi2String) -> String {
    assert!(!p.is_null(), "the FMU passed a NULL string to the logger");
    // SAFETY: the FMU passes NUL-terminated strings valid during the call.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// The logger, defined without the trailing `...`: stable Rust cannot define a C-variadic
/// function. It is transmuted to the variadic `fmi2CallbackLogger` type below. That is
/// sound on the targets we test (x86_64 SysV and Windows, AArch64 AAPCS64 incl. Apple)
/// because the fixed arguments of a variadic call are passed exactly as for a non-variadic
/// call, and the FMU never passes variadic arguments (its messages are pre-formatted).
/// On x86_64 the caller also sets %al (number of vector registers used), which a
/// non-variadic callee simply ignores.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    assert!(!env.is_null());
    // SAFETY: `env` is the address of a live Recorder (see `callbacks`).
    let rec = unsafe { &*(env as *const Recorder) };
    rec.records.lock().unwrap().push(Record {
        env: env as usize,
        instance: lossy(instance),
        status,
        category: lossy(category),
        message: lossy(message),
    });
}

type NonVariadicLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

/// Callbacks whose logger records into `rec` (which must outlive the instance).
pub fn callbacks(rec: &Recorder) -> fmi2CallbackFunctions {
    #[cfg(not(any(target_arch = "x86_64", target_arch = "aarch64")))]
    compile_error!("the non-variadic logger transmute is only argued for x86_64 and aarch64");
    // SAFETY: same size (function pointers); calling convention argued above.
    let logger = unsafe {
        std::mem::transmute::<
            NonVariadicLogger,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: rec as *const Recorder as *mut c_void,
    }
}
