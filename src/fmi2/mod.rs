//! FMI 2.0 Co-Simulation layer (the only module with unsafe code).
//!
//! - [`types`]: the C types with their spec names.
//! - [`exports`]: the 34 `#[no_mangle] extern "C"` functions; each checks its pointers and
//!   array lengths, catches panics and forwards to the safe core. All `unsafe` lives there
//!   (plus one call into the master's logger in [`logger`]).
//! - [`instance`]: the safe core ([`instance::Instance`]) that drives any `Box<dyn DynModel>`.
//! - [`state`]: the state machine as one table; [`clock`]: drift-free time;
//!   [`logger`]: logging; [`snapshot`]: FMU states and their byte images;
//!   [`uri`]: the resource-location parser.
//!
//! No global mutable state: several instances may live in one process, on several threads.
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod clock;
pub mod exports;
pub mod instance;
pub mod logger;
pub mod snapshot;
pub mod state;
pub mod types;
pub mod uri;

#[cfg(test)]
mod instance_tests;
#[cfg(test)]
pub(crate) mod toy;

pub use exports::*;
pub use logger::LOG_CATEGORIES;
