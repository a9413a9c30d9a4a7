//! The FMI 3.0 face of the FMI layer: the C types ([`types`]), the state tables and names
//! ([`state`], the [`state::FMI3`] face) and the 75 exported functions ([`exports`]), over
//! the generic core of [`crate::fmi2`] (instance, logging, snapshots and their images,
//! argument checks, value tables). No model code knows it exists.
//!
//! What FMI 3.0 adds on top of the core:
//! - Co-Simulation with Event Mode: with `eventModeUsed` and `earlyReturnAllowed`, a model
//!   stop inside `fmi3DoStep` (a barrier crossing, a stroke end) returns early at the last
//!   consistent point with `earlyReturn` and `eventHandlingNeeded`; `fmi3EnterEventMode`,
//!   `fmi3UpdateDiscreteStates` (`terminateSimulation`, the reason logged) and
//!   `fmi3EnterStepMode` follow. Without them, a Warning with the reason and
//!   `terminateSimulation` at that point (FMI 3.0's Discard would claim the FMU is
//!   unchanged since the call, which a stop at the last consistent point is not).
//! - Variables FMI 2.0 does not list: `time` and one Float64 per event indicator, at the
//!   value references after the FMI 2.0 ones ([`servo_model::dyn_model::TrailingVrs`]).
//! - `fmi3GetAdjointDerivative` from the same exact Jacobian columns as the directional
//!   derivative.
//!
//! Not yet (issue 13): arrays and a structural parameter for the node count (so no
//! Configuration Mode), Float64 arrays for the weights.
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod exports;
pub mod state;
pub mod types;

pub use exports::*;
