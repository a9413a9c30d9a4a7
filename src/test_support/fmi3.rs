//! FMI 3.0 test support: a recording `fmi3LogMessageCallback` (FMI 3.0's logger is not
//! variadic, so it is plain Rust) and instantiation helpers.

use crate::fmi3::types::*;
use crate::fmi3::{fmi3InstantiateCoSimulation, fmi3InstantiateModelExchange};
use servo_model::fmus::ModelEntry;
use servo_model::model::LOG_CATEGORIES;
use std::ffi::{c_int, c_void, CStr, CString};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

/// One message as the FMI 3.0 logger received it.
#[derive(Debug, Clone)]
pub struct Record3 {
    pub status: c_int,
    pub category: String,
    pub message: String,
}

/// Collects the messages of the instances it is the environment of.
#[derive(Debug)]
pub struct Log3 {
    records: Mutex<Vec<Record3>>,
    /// Keep the messages (tests) or only count them (fuzz targets).
    keep: bool,
    errors: AtomicU64,
}

impl Default for Log3 {
    fn default() -> Self {
        Log3 {
            records: Mutex::default(),
            keep: true,
            errors: AtomicU64::new(0),
        }
    }
}

impl Log3 {
    /// Counts the messages without keeping them (the fuzz targets).
    pub fn counting() -> Log3 {
        Log3 {
            keep: false,
            ..Log3::default()
        }
    }
    /// Messages with status >= fmi3Error so far.
    pub fn errors(&self) -> u64 {
        self.errors.load(Ordering::Relaxed)
    }
    pub fn all(&self) -> Vec<Record3> {
        self.records.lock().map(|r| r.clone()).unwrap_or_default()
    }
    /// The records from `from` on (without copying the earlier ones).
    pub fn since(&self, from: usize) -> Vec<Record3> {
        self.records
            .lock()
            .map(|r| r[from.min(r.len())..].to_vec())
            .unwrap_or_default()
    }
    /// The messages with status >= fmi3Error from record `from` on.
    pub fn errors_since(&self, from: usize) -> Vec<String> {
        self.since(from)
            .iter()
            .filter(|r| r.status >= fmi3Status::fmi3Error as c_int)
            .map(|r| r.message.clone())
            .collect()
    }
    pub fn len(&self) -> usize {
        self.records.lock().map(|r| r.len()).unwrap_or(0)
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The environment pointer to pass at instantiation.
    pub fn env(&self) -> fmi3InstanceEnvironment {
        self as *const Log3 as *mut c_void
    }
}

/// The logger: `env` is a [`Log3`]. Checks the logging rules (a declared category, non-NULL
/// strings, a status in 0..=4) and panics on a broken one (the test fails).
///
/// # Safety
/// `env` is a live [`Log3`]; the strings are NUL-terminated.
pub unsafe extern "C" fn log3(
    env: fmi3InstanceEnvironment,
    status: c_int,
    category: fmi3String,
    message: fmi3String,
) {
    assert!(!env.is_null() && !category.is_null() && !message.is_null());
    assert!((0..=4).contains(&status), "status {status}");
    // SAFETY: contract: NUL-terminated strings; `env` is a live Log3.
    let (category, message, log) = unsafe {
        (
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
            &*(env as *const Log3),
        )
    };
    assert!(
        LOG_CATEGORIES.iter().any(|c| c.0 == category),
        "undeclared category {category}"
    );
    assert!(!message.is_empty());
    if status >= fmi3Status::fmi3Error as c_int {
        log.errors.fetch_add(1, Ordering::Relaxed);
    }
    if !log.keep {
        return;
    }
    if let Ok(mut r) = log.records.lock() {
        r.push(Record3 {
            status,
            category,
            message,
        });
    }
}

/// The instantiation token of a model (its GUID) as a C string.
pub fn token(entry: &ModelEntry) -> CString {
    CString::new(entry.guid()).expect("no NUL in a GUID")
}

/// `fmi3InstantiateCoSimulation` of `entry`, logging into `log` (which must outlive it),
/// with `loggingOn = fmi3True`.
pub fn instantiate_cs(
    entry: &ModelEntry,
    log: &Log3,
    event_mode_used: bool,
    early_return_allowed: bool,
) -> fmi3Instance {
    instantiate_cs_logging(entry, log, event_mode_used, early_return_allowed, true)
}

/// [`instantiate_cs`] with the given `loggingOn`.
pub fn instantiate_cs_logging(
    entry: &ModelEntry,
    log: &Log3,
    event_mode_used: bool,
    early_return_allowed: bool,
    logging_on: bool,
) -> fmi3Instance {
    let t = token(entry);
    // SAFETY: valid NUL-terminated strings, a logger of the callback's type and its
    // environment (the Log3 outlives the instance by the caller's contract).
    unsafe {
        fmi3InstantiateCoSimulation(
            c"test3".as_ptr(),
            t.as_ptr(),
            std::ptr::null(),
            fmi3False,
            u8::from(logging_on),
            u8::from(event_mode_used),
            u8::from(early_return_allowed),
            std::ptr::null(),
            0,
            log.env(),
            Some(log3),
            None,
        )
    }
}

/// `fmi3InstantiateModelExchange` of `entry`, logging into `log`.
pub fn instantiate_me(entry: &ModelEntry, log: &Log3) -> fmi3Instance {
    let t = token(entry);
    // SAFETY: as for `instantiate_cs`.
    unsafe {
        fmi3InstantiateModelExchange(
            c"test3".as_ptr(),
            t.as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3True,
            log.env(),
            Some(log3),
        )
    }
}
