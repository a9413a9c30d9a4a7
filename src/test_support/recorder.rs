//! The recording logger and the instantiate helpers.

use crate::fmi2::types::*;
use crate::fmi2::{fmi2Instantiate, instantiate_with, Registry};
use servo_model::fmus::{ModelEntry, MODELS};
use servo_model::model::LOG_CATEGORIES;
use std::ffi::{c_int, c_void, CStr, CString};
use std::ptr::null;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock};

extern "C" {
    /// `recording_logger.c`: `void servo_test_logger(void*, fmi2String, fmi2Status,
    /// fmi2String, fmi2String, ...)`, formats with `vsnprintf`, then calls the record
    /// function at the start of `env` (a [`Recorder`]); `env == NULL`: formats only.
    fn servo_test_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// The record function at the start of a [`Recorder`] (env, instance, status, category,
/// raw message, formatted text).
type RecordFn = unsafe extern "C" fn(*mut c_void, Str, c_int, Str, Str, Str);
type Str = fmi2String;

/// One logged message, as the C logger received it.
#[derive(Debug, Clone)]
pub struct Record {
    /// The `componentEnvironment` the logger was called with.
    pub env: usize,
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    /// The message as the FMU passed it (a printf format: `%` escaped as `%%`).
    pub message: String,
    /// The message as printed by the C logger (`vsnprintf`).
    pub text: String,
}

/// Collects messages; its address is the `componentEnvironment`. `#[repr(C)]`: the C
/// logger finds the record function in the first field.
#[repr(C)]
pub struct Recorder {
    record: RecordFn,
    /// Abort on a broken logging rule (the fuzz targets) instead of recording it.
    strict: bool,
    /// Keep the messages (tests) or only count them (fuzz targets).
    keep: bool,
    records: Mutex<Vec<Record>>,
    problems: Mutex<Vec<String>>,
    messages: AtomicU64,
    errors: AtomicU64,
}

impl Default for Recorder {
    fn default() -> Self {
        Recorder::with(false, true)
    }
}

impl Recorder {
    fn with(strict: bool, keep: bool) -> Recorder {
        Recorder {
            record,
            strict,
            keep,
            records: Mutex::default(),
            problems: Mutex::default(),
            messages: AtomicU64::new(0),
            errors: AtomicU64::new(0),
        }
    }

    /// Counts messages without keeping them, and aborts the process on a broken logging
    /// rule (for the fuzz targets, where an abort is a finding).
    pub fn strict_counter() -> Recorder {
        Recorder::with(true, false)
    }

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
    /// Messages received so far.
    pub fn messages(&self) -> u64 {
        self.messages.load(Ordering::Relaxed)
    }
    /// Messages with status >= fmi2Error so far.
    pub fn errors(&self) -> u64 {
        self.errors.load(Ordering::Relaxed)
    }
    /// Broken logging rules seen (empty: all messages followed them).
    pub fn problems(&self) -> Vec<String> {
        self.problems.lock().unwrap().clone()
    }
}

/// The logging rules of the FMI layer, checked on every message.
fn rule_problem(category: &str, message: &[u8]) -> Option<String> {
    if !LOG_CATEGORIES.iter().any(|(c, _)| *c == category) {
        return Some(format!("undeclared category {category}"));
    }
    if message.is_empty() {
        return Some("empty message".into());
    }
    let mut i = 0;
    while i < message.len() {
        if message[i] == b'%' {
            if message.get(i + 1) != Some(&b'%') {
                return Some(format!(
                    "unescaped % in {:?}",
                    String::from_utf8_lossy(message)
                ));
            }
            i += 1;
        }
        i += 1;
    }
    None
}

fn status_from(s: c_int) -> fmi2Status {
    match s {
        0 => fmi2Status::fmi2OK,
        1 => fmi2Status::fmi2Warning,
        2 => fmi2Status::fmi2Discard,
        3 => fmi2Status::fmi2Error,
        4 => fmi2Status::fmi2Fatal,
        _ => fmi2Status::fmi2Pending,
    }
}

/// Called by the C logger with the raw and the formatted message.
unsafe extern "C" fn record(
    env: *mut c_void,
    instance: fmi2String,
    status: c_int,
    category: fmi2String,
    message: fmi2String,
    text: fmi2String,
) {
    // SAFETY: the C logger passes the `componentEnvironment`, which `callbacks` set to a
    // live Recorder (it outlives the instance).
    let rec = unsafe { &*(env as *const Recorder) };
    let lossy = |p: fmi2String| -> Option<String> {
        // SAFETY: the FMU (and the C logger) pass NUL-terminated strings valid during the call.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    let (instance, category, message, text) = (
        lossy(instance),
        lossy(category),
        lossy(message),
        lossy(text),
    );
    let problem = match (&instance, &category, &message) {
        (Some(_), Some(c), Some(m)) => rule_problem(c, m.as_bytes()),
        _ => Some("the FMU passed a NULL string to the logger".into()),
    };
    if let Some(p) = problem {
        if rec.strict {
            // a finding: stop here (a panic in an extern "C" function aborts)
            panic!("logging rule broken: {p}");
        }
        rec.problems.lock().unwrap().push(p);
    }
    let status = status_from(status);
    rec.messages.fetch_add(1, Ordering::Relaxed);
    if status as i32 >= fmi2Status::fmi2Error as i32 {
        rec.errors.fetch_add(1, Ordering::Relaxed);
    }
    if rec.keep {
        rec.records.lock().unwrap().push(Record {
            env: env as usize,
            instance: instance.unwrap_or_default(),
            status,
            category: category.unwrap_or_default(),
            message: message.unwrap_or_default(),
            text: text.unwrap_or_default(),
        });
    }
}

/// Callbacks whose logger (the C recording logger) records into `rec`, which must outlive
/// the instance.
pub fn callbacks(rec: &Recorder) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(servo_test_logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: rec as *const Recorder as *mut c_void,
    }
}

/// The GUID of a registry entry as a C string.
pub fn guid_c(entry: &ModelEntry) -> CString {
    CString::new(entry.guid()).expect("GUIDs have no NUL")
}

/// The arguments of one `fmi2Instantiate` call, for tests that vary one or two of them
/// (`Instantiate { fmu_type: 7, ..Instantiate::of(&TOY, &name, &guid, &cb) }`).
#[derive(Clone, Copy)]
pub struct Instantiate {
    /// `None`: the exported `fmi2Instantiate` (the models of [`MODELS`]); `Some`:
    /// `instantiate_with` and this registry.
    pub registry: Option<Registry>,
    pub name: fmi2String,
    pub fmu_type: fmi2Type,
    pub guid: fmi2String,
    pub resource: fmi2String,
    pub functions: *const fmi2CallbackFunctions,
    pub logging_on: bool,
}

impl Instantiate {
    /// Co-Simulation, no resources, logging off; `entry` decides the way in: a model of
    /// [`MODELS`] through `fmi2Instantiate`, any other (the toy) through `instantiate_with`
    /// with a registry of that one entry.
    pub fn of(
        entry: &'static ModelEntry,
        name: &CStr,
        guid: &CStr,
        functions: *const fmi2CallbackFunctions,
    ) -> Instantiate {
        let registered = MODELS.iter().any(|m| std::ptr::eq(m, entry));
        Instantiate {
            registry: (!registered).then(|| std::slice::from_ref(entry)),
            name: name.as_ptr(),
            fmu_type: fmi2CoSimulation,
            guid: guid.as_ptr(),
            resource: null(),
            functions,
            logging_on: false,
        }
    }

    /// The toy model through `instantiate_with` and [`super::TOY_REGISTRY`]: instance name
    /// "inst", the toy's GUID, Co-Simulation, no resources, logging off.
    pub fn toy(functions: *const fmi2CallbackFunctions) -> Instantiate {
        static GUID: OnceLock<CString> = OnceLock::new();
        let guid = GUID.get_or_init(|| guid_c(&super::TOY));
        Instantiate {
            registry: Some(super::TOY_REGISTRY),
            name: c"inst".as_ptr(),
            fmu_type: fmi2CoSimulation,
            guid: guid.as_ptr(),
            resource: null(),
            functions,
            logging_on: false,
        }
    }

    /// Makes the call.
    ///
    /// # Safety
    /// The string pointers are NULL or NUL-terminated and `functions` is NULL or valid,
    /// for the duration of the call (as for `fmi2Instantiate`).
    pub unsafe fn call(&self) -> fmi2Component {
        let on = if self.logging_on { fmi2True } else { fmi2False };
        let s = self;
        // SAFETY: the caller's contract is that of fmi2Instantiate.
        unsafe {
            match s.registry {
                None => fmi2Instantiate(s.name, s.fmu_type, s.guid, s.resource, s.functions, 0, on),
                Some(r) => instantiate_with(
                    r,
                    s.name,
                    s.fmu_type,
                    s.guid,
                    s.resource,
                    s.functions,
                    0,
                    on,
                ),
            }
        }
    }
}

/// An instance of `entry` named `name`, logging into `rec` (which must outlive it), with
/// `loggingOn = fmi2False` (see [`Instantiate::of`] for the way in). NULL if the FMU
/// refused (the reason is in `rec`).
pub fn instantiate(entry: &'static ModelEntry, name: &str, rec: &Recorder) -> fmi2Component {
    instantiate_logging(entry, name, rec, false)
}

/// [`instantiate`] with the given `loggingOn`.
pub fn instantiate_logging(
    entry: &'static ModelEntry,
    name: &str,
    rec: &Recorder,
    logging_on: bool,
) -> fmi2Component {
    let cb = callbacks(rec);
    let name = CString::new(name).expect("instance names have no NUL");
    let guid = guid_c(entry);
    let args = Instantiate {
        logging_on,
        ..Instantiate::of(entry, &name, &guid, &cb)
    };
    // SAFETY: valid NUL-terminated strings and callbacks (copied by the FMU), alive for
    // the call; the recorder outlives the instance (the caller's contract).
    unsafe { args.call() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_c_logger_formats_like_printf_and_checks_the_rules() {
        let rec = Recorder::default();
        let env = &rec as *const Recorder as *mut c_void;
        // SAFETY: NUL-terminated strings; `env` is a live Recorder; the varargs match the
        // format (one int, one C string).
        unsafe {
            servo_test_logger(
                env,
                c"inst".as_ptr(),
                fmi2Status::fmi2Warning,
                c"logStatusWarning".as_ptr(),
                c"%d%% of %s".as_ptr(),
                50 as c_int,
                c"it".as_ptr(),
            );
        }
        let r = rec.last();
        assert_eq!(r.text, "50% of it");
        assert_eq!(r.status, fmi2Status::fmi2Warning);
        assert_eq!(r.env, env as usize);
        // that format has an unescaped %: a broken rule for the FMU's own messages
        assert_eq!(rec.problems().len(), 1, "{:?}", rec.problems());
        // a long message is formatted in full
        let long = CString::new("x".repeat(2000)).unwrap();
        // SAFETY: as above, no varargs.
        unsafe {
            servo_test_logger(
                env,
                c"inst".as_ptr(),
                fmi2Status::fmi2OK,
                c"logEvents".as_ptr(),
                long.as_ptr(),
            );
        }
        assert_eq!(rec.last().text.len(), 2000);
        assert_eq!(rec.messages(), 2);
        assert_eq!(rec.errors(), 0);
    }
}
