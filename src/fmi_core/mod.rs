//! The generic core of the FMI layer: one instance of any model of the model layer, served
//! to the faces (`crate::fmi2`, `crate::fmi3`) through the [`face::Face`] trait. It knows
//! no FMI version: no C type, no function name, no state table of either; the operations
//! it runs are those of the one operation table ([`crate::operations`]).
//!
//! `unsafe` is forbidden in every module but [`args`], the raw-pointer helpers of the C
//! boundary.
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

#[allow(unsafe_code)]
pub mod args;
pub mod array_view;
pub mod clock;
mod derivatives;
pub mod face;
mod fmu_states;
pub mod instance;
pub mod layer;
pub mod logger;
pub mod me;
pub mod outcome;
pub mod registry;
pub mod snapshot;
pub mod state;
mod step;
pub mod uri;
mod values;
