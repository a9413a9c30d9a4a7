//! Logging through a face's sink (checklist section 3): the core formats, filters and
//! hands each message to the [`LogSink`] the face made from the importer's callback
//! (FMI 2.0's variadic `fmi2CallbackLogger`: `crate::fmi2::logger`; FMI 3.0's
//! `fmi3LogMessageCallback`: `crate::fmi3::logger`), or to a Rust closure (tests).
//!
//! - Formatting happens only when a message will actually be emitted.
//! - The category is never NULL and is one of [`LOG_CATEGORIES`].
//!
//! Filter (what `loggingOn` / `SetDebugLogging` switch):
//! - Error and Fatal messages are always emitted; they cannot be switched off (FMI 3.0.2
//!   section 2.3.1 says that with `loggingOn = fmi3False` the FMU must not call the logger
//!   at all; this FMU keeps its errors, as the Reference FMUs do, because the same section
//!   also requires every status other than OK to come with its reason, and an importer
//!   that lost the reason of an Error cannot tell the user anything).
//! - Warning and Discard messages (categories logStatusWarning, logStatusDiscard): on
//!   without `loggingOn` where the face says so ([`Logger::new`]); both faces do (the same
//!   reason: a status worse than OK comes with its reason; see `crate::fmi3::logger` for
//!   the FMI 3.0 deviation). A master can switch them off explicitly with
//!   `SetDebugLogging(false, ...)`, or on.
//! - Informational messages (logEvents) follow `loggingOn`.
//! - `SetDebugLogging(on, 0, NULL)` switches every category; with names, only those;
//!   `logAll` stands for every category. An unknown name is ignored with a Warning (the
//!   known names in the same call are still applied).
#![forbid(unsafe_code)]

use super::outcome::Status;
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

    /// The category name as a C string.
    pub fn c_name(self) -> &'static CStr {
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

/// A Rust logging sink (tests, or a Rust host): receives status, category and the message
/// escaped as FMI 2.0's printf-style logger would receive it ([`escape_message`]).
pub type RustSink = Box<dyn Fn(Status, &str, &str) + Send>;

/// Where a face sends the messages of an instance: the importer's C callback, called with
/// the face's C types. `text` is the formatted message (each face escapes what its
/// callback needs); `instance_name` the name given at instantiation ("?" if none).
pub trait LogSink: Send {
    fn emit(&self, status: Status, category: Category, instance_name: &CStr, text: &str);
}

enum Sink {
    None,
    Face(Box<dyn LogSink>),
    Rust(RustSink),
}

/// Where and what an instance logs.
pub struct Logger {
    sink: Sink,
    instance_name: CString,
    enabled: [bool; N_CATEGORIES],
}

impl Logger {
    fn with_sink(
        sink: Sink,
        instance_name: &[u8],
        logging_on: bool,
        status_reasons_by_default: bool,
    ) -> Logger {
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
        if status_reasons_by_default {
            l.enabled[Category::StatusWarning as usize] = true;
            l.enabled[Category::StatusDiscard as usize] = true;
        }
        l
    }

    /// A logger into a face's sink (`None`: no logging). `status_reasons_by_default`:
    /// Warning and Discard are on even with `logging_on = false` (the face's policy, see
    /// the module documentation).
    pub fn new(
        sink: Option<Box<dyn LogSink>>,
        instance_name: &[u8],
        logging_on: bool,
        status_reasons_by_default: bool,
    ) -> Logger {
        let sink = sink.map_or(Sink::None, Sink::Face);
        Logger::with_sink(sink, instance_name, logging_on, status_reasons_by_default)
    }

    /// A logger that drops everything.
    pub fn none(instance_name: &[u8]) -> Logger {
        Logger::with_sink(Sink::None, instance_name, false, true)
    }

    /// Logging into a Rust closure (Warning and Discard on by default).
    pub fn rust(sink: RustSink, instance_name: &[u8], logging_on: bool) -> Logger {
        Logger::with_sink(Sink::Rust(sink), instance_name, logging_on, true)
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

    /// Formats and emits one message, if enabled. Allocates only then.
    pub fn log(&self, status: Status, category: Category, args: fmt::Arguments<'_>) {
        if !self.enabled(status, category) {
            return;
        }
        let text = fmt::format(args);
        match &self.sink {
            Sink::None => {}
            Sink::Face(sink) => sink.emit(status, category, &self.instance_name, &text),
            Sink::Rust(f) => f(
                status,
                category.name(),
                &escape_message(&text).to_string_lossy(),
            ),
        }
    }
}

/// A C string from bytes; interior NUL bytes become `?`.
pub fn c_string_lossy(bytes: &[u8]) -> CString {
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
    fn a_face_may_keep_warnings_off_without_logging_on() {
        struct Count(Arc<Mutex<Vec<Status>>>);
        impl LogSink for Count {
            fn emit(&self, status: Status, _: Category, _: &CStr, _: &str) {
                self.0.lock().unwrap().push(status);
            }
        }
        let seen: Arc<Mutex<Vec<Status>>> = Arc::default();
        let l = Logger::new(Some(Box::new(Count(seen.clone()))), b"i", false, false);
        l.status(Status::Warning, format_args!("w"));
        l.status(Status::Discard, format_args!("d"));
        l.log(Status::Ok, Category::Events, format_args!("e"));
        l.status(Status::Error, format_args!("kept"));
        assert_eq!(*seen.lock().unwrap(), [Status::Error]);
        let l = Logger::new(Some(Box::new(Count(seen.clone()))), b"i", false, true);
        l.status(Status::Warning, format_args!("w"));
        assert_eq!(*seen.lock().unwrap(), [Status::Error, Status::Warning]);
    }

    #[test]
    fn no_sink_means_nothing_enabled() {
        let l = Logger::none(b"");
        assert!(!l.enabled(Status::Error, Category::StatusError));
        assert_eq!(l.instance_name().to_bytes(), b"?");
        l.status(Status::Error, format_args!("dropped"));
    }
}
