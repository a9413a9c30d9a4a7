//! The FMI 3.0 logger sink: the importer's `fmi3LogMessageCallback` with its
//! `instanceEnvironment`. The message is passed as it is (not a printf format; NUL bytes,
//! which would cut it, become `?`).
//!
//! With `loggingOn = fmi3False` (3.0.2 section 2.3.1, `loggingOn`: "any logging is
//! disabled and the logMessage callback function must not be called by the FMU") the FMU
//! still passes the reason of every status worse than OK (Warning, Discard, Error, Fatal);
//! only the informational messages (logEvents) follow `loggingOn`. A documented deviation:
//! the same section also says "If a function does not return fmi3OK, it must provide the
//! reason by calling logMessage at least once with this status", and the Reference FMUs
//! keep their errors whatever `loggingOn` says; this FMU keeps its Warnings and Discards
//! too, because a model stop inside a step (a barrier crossing) is reported as a Warning
//! with `terminateSimulation`, and an importer that lost that reason cannot tell the user
//! why the simulation ended. `fmi3SetDebugLogging(fmi3False, ...)` switches the Warning
//! and Discard categories off for an importer that wants silence.

use super::types::{fmi3InstanceEnvironment, fmi3LogMessageCallback};
use crate::fmi_core::logger::{c_string_lossy, Category, LogSink, Logger};
use crate::fmi_core::outcome::Status;
use std::ffi::{c_int, CStr};

type LoggerFn = <fmi3LogMessageCallback as IntoIterator>::Item;

struct Fmi3Sink {
    logger: LoggerFn,
    env: fmi3InstanceEnvironment,
}

// SAFETY: the only non-Send fields are the importer's callback and its opaque
// `instanceEnvironment`, which the FMU never dereferences and only hands back to that
// callback (an importer may call one instance from several threads, one call at a time).
unsafe impl Send for Fmi3Sink {}

impl LogSink for Fmi3Sink {
    fn emit(&self, status: Status, category: Category, _instance_name: &CStr, text: &str) {
        let message = c_string_lossy(text.as_bytes());
        // SAFETY: `logger` is the importer's fmi3LogMessageCallback copied at
        // instantiation; both strings are valid NUL-terminated C strings that outlive the
        // call; the status is one of fmi3Status's values (0..=4).
        unsafe {
            (self.logger)(
                self.env,
                status as c_int,
                category.c_name().as_ptr(),
                message.as_ptr(),
            )
        }
    }
}

/// The logger of an FMI 3.0 instance (`None`: no logging).
pub fn from_callback(
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    instance_name: &[u8],
    logging_on: bool,
) -> Logger {
    let sink = logger.map(|logger| Box::new(Fmi3Sink { logger, env }) as Box<dyn LogSink>);
    Logger::new(sink, instance_name, logging_on, true)
}
