//! The FMI 3.0 face of the FMI layer: the C types ([`types`]), the state machines
//! ([`state`]; where each function is legal is FMI 3.0's column of the operation table,
//! [`crate::operations`]), the face policy ([`face::FMI3`]), the logger sink ([`logger`])
//! and the 75 exported functions ([`exports`]), over the generic core
//! ([`crate::fmi_core`]: instance, logging, snapshots and their images, argument checks,
//! value tables). No model code knows it exists.
//!
//! Call chain of `fmi3GetFloat64`:
//! ```text
//! fmi3GetFloat64(instance, vrs, nvr, values, nValues)      fmi3/exports/values.rs
//!   guarded!/guard_version(c, f, &FMI3, body)  cookie, catch_unwind, instance of FMI 3.0
//!     array_in(vrs, nvr)?, array_out(values, nValues)?     fmi_core/args.rs
//!     Instance::needs_expansion / expand (arrays)          fmi_core/array_view.rs
//!     Instance::get_real(vr, out)                          fmi_core/values.rs
//!       Instance::call(f, ..): face.allowed                operations.rs fmi3 column
//!                              (Instantiated: start values, 3.0.2 section 2.3.2)
//!         refresh (lazy feedthrough), DynModel::get_reals, trailing time/indicators
//!       Instance::settle(&outcome)
//!   fmi3Status::from(outcome)
//! ```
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
//! - Arrays where 2.0 has numbered scalars (the gains, the weights `weights.W1..3` shaped
//!   by the grid) and the grid `net.grid1..3` as structural parameters, set in
//!   Configuration Mode ([`crate::fmi_core::array_view`]; docs/fmi3.md).
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod exports;
pub mod face;
pub mod logger;
pub mod state;
pub mod types;

pub use exports::*;
