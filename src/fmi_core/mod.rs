//! The generic core of the FMI layer: one instance of any model of the model layer, served
//! to the faces (`crate::fmi2`, `crate::fmi3`) through the [`face::Face`] trait. It knows
//! no FMI version: no C type, no function name, no state table of either; the operations
//! it runs are those of the one operation table ([`crate::operations`]).
//!
//! - [`instance`]: [`instance::Instance`] (its state, the one `call` every operation runs
//!   through, errors and warnings with their messages, the life cycle), with its other
//!   responsibilities in [`step`] (stepping, status queries), `values` (Get and Set),
//!   `derivatives` (input, output, directional and adjoint derivatives), `fmu_states`,
//!   [`me`] (the Model Exchange operations) and [`array_view`] (arrays, structural
//!   parameters, Configuration Mode, for faces that serve them);
//! - [`face`]: the [`face::Face`] trait a face implements (names, state tables, policy);
//! - [`state`]: the instance states, state sets and settability phases;
//! - [`logger`]: filtering and formatting, into a face's [`logger::LogSink`];
//! - [`registry`]: the models a face instantiates, by GUID;
//! - [`outcome`], [`layer`], [`clock`], [`snapshot`], [`uri`]: typed outcomes, the
//!   layer's part of a state, drift-free time, FMU-state images, resource locations;
//! - [`args`]: the argument checks at the C boundary (raw pointers to slices).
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
pub mod step;
pub mod uri;
mod values;
