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
//!
//! Design decisions (checklist references in brackets):
//! - Status policy: any fmi2Error moves the instance to state Error (only Get, FMU-state
//!   functions, Reset, FreeInstance and SetDebugLogging remain legal). A panic inside a call
//!   is caught, logged and returned as fmi2Error (not Fatal: no state is shared between
//!   instances, and Reset / SetFMUstate rebuild the instance completely). Fatal is in the
//!   table but never entered. Model errors in a step (barrier, non-finite, stroke limit,
//!   singular control) are fmi2Discard + StepFailed + `fmi2Terminated = true` +
//!   `fmi2LastSuccessfulTime = model.last_consistent_time()`; InvalidParameter and
//!   InfeasibleStart are fmi2Error. Unsupported capabilities are fmi2Error.
//! - Safety nets (tests/reliability_*.rs): a `fmi2DoStep` that would take more than
//!   [`instance::MAX_INTERNAL_STEPS`] internal steps (`h / solver.step`, e.g. a legal but tiny
//!   `solver.step = 1e-300`) is refused with fmi2Error instead of hanging the host; a step the
//!   model reports as successful but that leaves a non-finite output becomes a Discard; a
//!   `fmi2GetReal` that returns a non-finite value (outputs after a failed step) returns
//!   fmi2Warning with a message; an invalid internal parameter at ExitInitializationMode is
//!   traced back to the FMI variable(s) holding that value.
//! - Argument order: component pointer, then pointer/array arguments, then the state table,
//!   then values. `nvr = 0` never touches the arrays; an illegal state is still an error.
//! - Set: the whole array is checked (type, settability rule 1-3, finite, parameter
//!   min/max) before anything is applied; a tunable-parameter change in StepComplete that
//!   makes `Model::validate` fail is undone.
//! - Lazy direct feedthrough: a dirty flag set by every Set; the next Get in
//!   InitializationMode or StepComplete calls `calculate_values` once. `fmi2DoStep` also
//!   calls it first when dirty, so the step holds outputs consistent with the latest inputs
//!   whether or not the master read them (results do not depend on the master's Gets).
//! - Time: [`clock::Clock`] counts `anchor + k*h` (re-anchored when h changes by more than
//!   1e-12 relative); `currentCommunicationPoint` and the stop time are compared with
//!   [`clock::time_tolerance`]: max(1e-9 h + 1e-12, 1e-9 max(1, |t|)), capped at h/4.
//! - Logging ([`logger`]): Error/Fatal always; Warning/Discard on by default (a master may
//!   switch their categories off); logEvents follows `loggingOn`. Unknown category names in
//!   `fmi2SetDebugLogging`: fmi2Warning, ignored, the known ones applied.
//! - Resource location: parsed by [`uri`]; a location that is not understood is logged as
//!   a Warning and ignored (no model needs resources yet), it does not fail Instantiate.
//! - FMU states ([`snapshot`]): heap snapshots owned by the instance that created them
//!   (freed by fmi2FreeFMUstate or at the latest by fmi2FreeInstance); other instances of
//!   the same model may use them. Serialized images: versioned header + GUID + length +
//!   fnv1a128 checksum; `fmi2SerializeFMUstate` needs exactly the announced size.
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod clock;
pub mod exports;
pub mod instance;
pub mod layer;
pub mod logger;
pub mod me;
pub mod me_state;
pub mod outcome;
pub mod snapshot;
pub mod state;
pub mod types;
pub mod uri;

#[cfg(test)]
mod instance_tests;
#[cfg(any(test, feature = "test-support"))]
pub mod test_support;

pub use crate::model::LOG_CATEGORIES;
pub use exports::*;
