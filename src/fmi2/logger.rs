//! The FMI 2.0 logger sink: the importer's variadic `fmi2CallbackLogger` with its
//! `componentEnvironment`, copied from `fmi2CallbackFunctions` at instantiation.
//!
//! Messages are escaped (`%` → `%%` because the message is a printf format, `#` → `##`
//! because `#r12#` would be a variable reference) and passed without varargs.
//! `componentEnvironment` is passed through (may be NULL).

use super::types::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment};
use crate::fmi_core::logger::{escape_message, Category, LogSink, Logger};
use crate::fmi_core::outcome::Status;
use std::ffi::CStr;

struct Fmi2Sink {
    logger: LoggerFn,
    env: fmi2ComponentEnvironment,
}

type LoggerFn = <fmi2CallbackLogger as IntoIterator>::Item;

// SAFETY: the only non-Send fields are the master's logger function pointer and its opaque
// `componentEnvironment`, which the FMU never dereferences and only hands back to that
// logger. FMI 2.0 lets a master call one instance from different threads (one call at a
// time), so the master must already cope with its logger being called from any thread.
unsafe impl Send for Fmi2Sink {}

impl LogSink for Fmi2Sink {
    fn emit(&self, status: Status, category: Category, instance_name: &CStr, text: &str) {
        let message = escape_message(text);
        // SAFETY: `logger` is the master's fmi2CallbackLogger copied at instantiation;
        // every string argument is a valid NUL-terminated C string that outlives the call;
        // the message is fully formatted with `%` escaped, so the variadic callee reads no
        // varargs.
        unsafe {
            (self.logger)(
                self.env,
                instance_name.as_ptr(),
                status.into(),
                category.c_name().as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

/// The logger of an FMI 2.0 instance, from the master's callbacks (copied). `None` or a
/// NULL logger: no logging. Warning and Discard are on without `loggingOn` (see
/// [`crate::fmi_core::logger`]).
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
        }) => Some(Box::new(Fmi2Sink {
            logger: *logger,
            env: *componentEnvironment,
        }) as Box<dyn LogSink>),
        _ => None,
    };
    Logger::new(sink, instance_name, logging_on, true)
}
