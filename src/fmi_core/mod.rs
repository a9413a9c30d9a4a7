//! The generic core of the FMI layer: one instance of any model of the model layer, served
//! to the faces (`crate::fmi2`, `crate::fmi3`).
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod args;
pub mod array_view;
pub mod clock;
pub mod face;
pub mod instance;
pub mod layer;
pub mod logger;
pub mod me;
pub mod outcome;
pub mod snapshot;
pub mod uri;

#[cfg(test)]
mod instance_tests;

// transitional: what the core still takes from the FMI 2.0 face
pub use crate::fmi2::{me_state, state, types};
