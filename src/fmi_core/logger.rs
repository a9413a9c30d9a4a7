//! Logging to the master's `fmi2CallbackLogger` (checklist section 3).
//!
//! - Messages are formatted in Rust, escaped (`%` → `%%` because the message is a printf
//!   format, `#` → `##` because `#r12#` would be a variable reference), and passed without
//!   varargs. Formatting happens only when a message will actually be emitted.
//! - The category is never NULL and is one of [`LOG_CATEGORIES`].
//! - `componentEnvironment` is the one from the callbacks struct (may be NULL: passed through);
//!   the instance name is the one given to `fmi2Instantiate` ("?" if there was none).
//!
//! Filter (what `loggingOn` / `fmi2SetDebugLogging` switch):
//! - Error and Fatal messages are always emitted; they cannot be switched off.
//! - Warning and Discard messages (categories logStatusWarning, logStatusDiscard) are on by
//!   default, whatever `loggingOn` says: a status worse than OK should come with its reason.
//!   A master can switch them off explicitly with `fmi2SetDebugLogging(fmi2False, ...)`.
//! - Informational messages (logEvents) follow `loggingOn`.
//! - `fmi2SetDebugLogging(on, 0, NULL)` switches every category; with names, only those;
//!   `logAll` stands for every category. An unknown name is ignored with a Warning (the
//!   known names in the same call are still applied).

use super::outcome::Status;
use super::types::{fmi2CallbackFunctions, fmi2ComponentEnvironment};
use servo_model::model::LOG_CATEGORIES;
use std::ffi::{CStr, CString};
use std::fmt;

/// One of [`LOG_CATEGORIES`] (same order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    StatusWarning = 1,
    StatusDiscard = 2,
    StatusError = 3,
    StatusFatal = 4,
    All = 5,
}

const N_CATEGORIES: usize = 6;

impl Category {
    pub const ALL: [Category; N_CATEGORIES] = [
        Category::Events,
        Category::StatusWarning,
        Category::StatusDiscard,
        Category::StatusError,
        Category::StatusFatal,
        Category::All,
    ];

    pub fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }

    fn c_name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::StatusWarning => c"logStatusWarning",
            Category::StatusDiscard => c"logStatusDiscard",
            Category::StatusError => c"logStatusError",
            Category::StatusFatal => c"logStatusFatal",
            Category::All => c"logAll",
        }
    }

    /// The category of a message that explains a returned status.
    pub fn for_status(status: Status) -> Category {
        match status {
            Status::Ok => Category::Events,
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
        }
    }

    pub fn from_name(name: &[u8]) -> Option<Category> {
        Category::ALL
            .into_iter()
            .find(|c| c.name().as_bytes() == name)
    }
}

/// A Rust logging sink (tests, or a Rust host): receives status, category and the escaped
/// message (exactly what a C logger would receive).
pub type RustSink = Box<dyn Fn(Status, &str, &str) + Send>;

enum Sink {
    None,
    C {
        logger: unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            *const std::ffi::c_char,
            super::types::fmi2Status,
            *const std::ffi::c_char,
            *const std::ffi::c_char,
            ...
        ),
        env: fmi2ComponentEnvironment,
    },
    /// FMI 3.0's `fmi3LogMessageCallback` (not variadic: the message is passed as it is).
    C3 {
        logger: unsafe extern "C" fn(
            *mut std::ffi::c_void,
            std::ffi::c_int,
            *const std::ffi::c_char,
            *const std::ffi::c_char,
        ),
        env: *mut std::ffi::c_void,
    },
    Rust(RustSink),
}

/// Where and what an instance logs. Holds copies of the callback fields, never the
/// caller's struct pointer.
pub struct Logger {
    sink: Sink,
    instance_name: CString,
    enabled: [bool; N_CATEGORIES],
}

// SAFETY: the only non-Send fields are the master's logger function pointer and its opaque
// `componentEnvironment`, which the FMU never dereferences and only hands back to that
// logger. FMI 2.0 lets a master call one instance from different threads (one call at a
// time), so the master must already cope with its logger being called from any thread.
unsafe impl Send for Logger {}

impl Logger {
    fn with_sink(sink: Sink, instance_name: &[u8], logging_on: bool) -> Logger {
        let name = if instance_name.is_empty() {
            b"?".as_slice()
        } else {
            instance_name
        };
        let mut l = Logger {
            sink,
            instance_name: c_string_lossy(name),
            enabled: [false; N_CATEGORIES],
        };
        l.set_all(logging_on);
        l.enabled[Category::StatusWarning as usize] = true;
        l.enabled[Category::StatusDiscard as usize] = true;
        l
    }

    /// A logger that drops everything.
    pub fn none(instance_name: &[u8]) -> Logger {
        Logger::with_sink(Sink::None, instance_name, false)
    }

    /// From the master's callbacks (copied). `None` or a NULL logger: no logging.
    pub fn from_callbacks(
        callbacks: Option<&fmi2CallbackFunctions>,
        instance_name: &[u8],
        logging_on: bool,
    ) -> Logger {
        let sink = match callbacks {
            Some(fmi2CallbackFunctions {
                logger: Some(logger),
                componentEnvironment,
                ..
            }) => Sink::C {
                logger: *logger,
                env: *componentEnvironment,
            },
            _ => Sink::None,
        };
        Logger::with_sink(sink, instance_name, logging_on)
    }

    /// From FMI 3.0's `logMessage` callback and `instanceEnvironment` (`None`: no logging).
    pub fn from_fmi3(
        logger: Option<
            unsafe extern "C" fn(
                *mut std::ffi::c_void,
                std::ffi::c_int,
                *const std::ffi::c_char,
                *const std::ffi::c_char,
            ),
        >,
        env: *mut std::ffi::c_void,
        instance_name: &[u8],
        logging_on: bool,
    ) -> Logger {
        let sink = match logger {
            Some(logger) => Sink::C3 { logger, env },
            None => Sink::None,
        };
        Logger::with_sink(sink, instance_name, logging_on)
    }

    /// Logging into a Rust closure.
    pub fn rust(sink: RustSink, instance_name: &[u8], logging_on: bool) -> Logger {
        Logger::with_sink(Sink::Rust(sink), instance_name, logging_on)
    }

    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }

    /// Switches every category (Error and Fatal stay on regardless).
    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; N_CATEGORIES];
    }

    /// Switches one category by name; `false` if the name is not one of ours.
    pub fn set_category(&mut self, name: &[u8], on: bool) -> bool {
        match Category::from_name(name) {
            Some(Category::All) => {
                self.set_all(on);
                true
            }
            Some(c) => {
                self.enabled[c as usize] = on;
                true
            }
            None => false,
        }
    }

    /// Whether a message with this status and category would be emitted.
    #[inline]
    pub fn enabled(&self, status: Status, category: Category) -> bool {
        if matches!(self.sink, Sink::None) {
            return false;
        }
        // `logAll` is no filter of its own: switching it switches every category (so a
        // category switched off afterwards stays off)
        status >= Status::Error || self.enabled[category as usize]
    }

    /// Logs a message explaining `status` (category from the status).
    #[inline]
    pub fn status(&self, status: Status, args: fmt::Arguments<'_>) {
        self.log(status, Category::for_status(status), args);
    }

    /// Formats, escapes and emits one message, if enabled. Allocates only then.
    pub fn log(&self, status: Status, category: Category, args: fmt::Arguments<'_>) {
        if !self.enabled(status, category) {
            return;
        }
        let text = fmt::format(args);
        if let Sink::C3 { logger, env } = &self.sink {
            // FMI 3.0: a plain message (no printf format, no `#` references); NUL bytes,
            // which would cut it, become `?`
            let message = c_string_lossy(text.as_bytes());
            // SAFETY: `logger` is the master's fmi3LogMessageCallback copied at
            // instantiation; both strings are valid NUL-terminated C strings that outlive
            // the call; the status is one of fmi3Status's values (0..=4).
            unsafe {
                logger(
                    *env,
                    status as std::ffi::c_int,
                    category.c_name().as_ptr(),
                    message.as_ptr(),
                )
            };
            return;
        }
        let message = escape_message(&text);
        match &self.sink {
            Sink::None | Sink::C3 { .. } => {}
            Sink::C { logger, env } => {
                // SAFETY: `logger` is the master's fmi2CallbackLogger copied at instantiation;
                // every string argument is a valid NUL-terminated C string that outlives the
                // call; the message is fully formatted with `%` escaped, so the variadic
                // callee reads no varargs.
                unsafe {
                    logger(
                        *env,
                        self.instance_name.as_ptr(),
                        status.into(),
                        category.c_name().as_ptr(),
                        message.as_ptr(),
                    )
                }
            }
            Sink::Rust(f) => f(status, category.name(), &message.to_string_lossy()),
        }
    }
}

/// A C string from bytes; interior NUL bytes become `?`.
fn c_string_lossy(bytes: &[u8]) -> CString {
    let v: Vec<u8> = bytes
        .iter()
        .map(|&b| if b == 0 { b'?' } else { b })
        .collect();
    CString::new(v).unwrap_or_default()
}

/// Escapes a message for the printf-style logger: `%` → `%%`, `#` → `##`; NUL bytes
/// (which would cut the message) become `?`.
pub fn escape_message(text: &str) -> CString {
    let mut out = Vec::with_capacity(text.len() + 8);
    for &b in text.as_bytes() {
        match b {
            b'%' => out.extend_from_slice(b"%%"),
            b'#' => out.extend_from_slice(b"##"),
            0 => out.push(b'?'),
            _ => out.push(b),
        }
    }
    CString::new(out).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    type Records = Arc<Mutex<Vec<(Status, String, String)>>>;

    fn recording(logging_on: bool) -> (Logger, Records) {
        let rec: Records = Arc::default();
        let r = rec.clone();
        let l = Logger::rust(
            Box::new(move |s, c, m| r.lock().unwrap().push((s, c.to_owned(), m.to_owned()))),
            b"inst",
            logging_on,
        );
        (l, rec)
    }

    #[test]
    fn escapes_percent_and_hash() {
        assert_eq!(escape_message("50% of #r1#").to_bytes(), b"50%% of ##r1##");
        assert_eq!(escape_message("%s %d").to_bytes(), b"%%s %%d");
        assert_eq!(escape_message("a\0b").to_bytes(), b"a?b");
        assert_eq!(escape_message("plain").to_bytes(), b"plain");
        assert_eq!(escape_message("ünï %").to_str().unwrap(), "ünï %%");
    }

    #[test]
    fn categories_match_the_list() {
        for c in Category::ALL {
            assert_eq!(c.c_name().to_str().unwrap(), c.name());
            assert_eq!(Category::from_name(c.name().as_bytes()), Some(c));
        }
        assert_eq!(LOG_CATEGORIES.len(), Category::ALL.len());
        assert_eq!(Category::from_name(b"logNope"), None);
        assert_eq!(Category::for_status(Status::Error), Category::StatusError);
    }

    #[test]
    fn errors_always_logged_info_only_when_on() {
        let (l, rec) = recording(false);
        l.log(Status::Ok, Category::Events, format_args!("info"));
        l.status(Status::Error, format_args!("bad 100%"));
        l.status(Status::Warning, format_args!("warn"));
        let r = rec.lock().unwrap();
        assert_eq!(r.len(), 2, "{r:?}");
        assert_eq!(
            r[0],
            (Status::Error, "logStatusError".into(), "bad 100%%".into())
        );
        assert_eq!(r[1].1, "logStatusWarning");
    }

    #[test]
    fn set_debug_logging_by_category() {
        let (mut l, rec) = recording(false);
        assert!(l.set_category(b"logEvents", true));
        assert!(!l.set_category(b"logBogus", true));
        l.log(Status::Ok, Category::Events, format_args!("one"));
        assert!(l.set_category(b"logStatusWarning", false));
        l.status(Status::Warning, format_args!("hidden"));
        l.set_all(false);
        l.log(Status::Ok, Category::Events, format_args!("hidden"));
        l.status(Status::Fatal, format_args!("fatal shown"));
        assert!(l.set_category(b"logAll", true));
        l.status(Status::Discard, format_args!("discard shown"));
        let msgs: Vec<String> = rec.lock().unwrap().iter().map(|r| r.2.clone()).collect();
        assert_eq!(msgs, ["one", "fatal shown", "discard shown"]);
    }

    #[test]
    fn a_category_can_be_switched_off_after_logging_on() {
        // regression (issue 15, defect 1): `logAll` used to keep every category on
        let (mut l, rec) = recording(true);
        assert!(l.set_category(b"logEvents", false));
        assert!(l.set_category(b"logStatusWarning", false));
        assert!(l.set_category(b"logStatusDiscard", false));
        l.log(Status::Ok, Category::Events, format_args!("event"));
        l.status(Status::Warning, format_args!("warning"));
        l.status(Status::Discard, format_args!("discard"));
        l.status(Status::Error, format_args!("error"));
        let msgs: Vec<String> = rec.lock().unwrap().iter().map(|r| r.2.clone()).collect();
        assert_eq!(msgs, ["error"]);
        // and `logAll` switches them all on again
        assert!(l.set_category(b"logAll", true));
        l.log(Status::Ok, Category::Events, format_args!("event again"));
        assert_eq!(rec.lock().unwrap().len(), 2);
    }

    #[test]
    fn no_sink_means_nothing_enabled() {
        let l = Logger::none(b"");
        assert!(!l.enabled(Status::Error, Category::StatusError));
        assert_eq!(l.instance_name().to_bytes(), b"?");
        l.status(Status::Error, format_args!("dropped"));
    }
}
