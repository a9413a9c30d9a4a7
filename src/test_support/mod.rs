//! Test support (feature `test-support`; the unit tests get the toy model without it): the
//! one harness of the tests, the fuzz targets and the benches.
//!
//! - [`toy`]: a tiny model for states the real models reach only with effort.
//! - [`Recorder`] + [`callbacks`]: the master's logger, a real C-variadic function
//!   (`recording_logger.c`, built by `build.rs` with the `cc` crate) that formats the
//!   message with `vsnprintf` and records it; it checks the layer's logging rules on every
//!   message (category declared, `%` escaped, no NULL strings).
//! - [`instantiate`], [`fmu::Fmu`]: instances through the exported C functions.
//! - [`fmi3`]: FMI 3.0's recording logger (not variadic) and instantiation helpers.

pub mod toy;

#[cfg(feature = "test-support")]
pub mod matrix;

#[cfg(feature = "test-support")]
pub mod fmi3;
#[cfg(feature = "test-support")]
pub mod fmu;
#[cfg(feature = "test-support")]
mod recorder;
#[cfg(feature = "test-support")]
pub use recorder::*;

use servo_model::fmus::{self, ModelEntry};

pub use toy::{vr, Lag, PANIC_STEP};

/// The toy model as a registry entry.
pub static TOY: ModelEntry = fmus::entry::<Lag>();
/// A registry that holds only the toy model (for `instantiate_with`).
pub static TOY_REGISTRY: &[ModelEntry] = std::slice::from_ref(&TOY);
