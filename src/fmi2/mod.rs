//! The FMI 2.0 face of the FMI layer (Co-Simulation and Model Exchange), over the generic
//! core ([`crate::fmi_core`]):
//! - [`types`]: the C types with their spec names.
//! - [`state`]: the states of each interface and their settability phases; where each
//!   function is legal is FMI 2.0's column of the operation table ([`crate::operations`]).
//! - [`face`]: [`face::FMI2`], the core's [`crate::fmi_core::face::Face`] for FMI 2.0 (names,
//!   state tables, Discard of a model stop, no trailing value references, no array view,
//!   `fmi2SetReal` of continuous states in Continuous-Time Mode).
//! - [`logger`]: the logger sink over the master's variadic `fmi2CallbackLogger`.
//! - [`exports`]: the 44 `#[no_mangle] extern "C"` functions (34 CS + common, and the 10 of
//!   Model Exchange in `exports::me_exports`): the component and snapshot cookies, the
//!   argument checks of [`crate::fmi_core::args`], then one call of the core.
//!
//! Where the `unsafe` is: the exported functions ([`exports`]) and the call of the master's
//! C-variadic logger with the `unsafe impl Send` of its sink ([`logger`]). Every block has
//! a `// SAFETY:` comment.
//!
//! Call chain of `fmi2DoStep`:
//! ```text
//! fmi2DoStep(c, tc, h, noSetPrior)                       fmi2/exports.rs
//!   guarded!/guard(c, f, body)  component cookie check, catch_unwind, instance of FMI 2.0
//!     body: Instance::do_step(tc, h, &mut report)        fmi_core/instance.rs
//!       Instance::call(f, |inst| ..)                     face.allowed: operations.rs fmi2 column
//!         check_step: h > 0, communication point, stop time, MAX_INTERNAL_STEPS
//!         run_step: DynModel::do_step, output scan       servo-model dyn_model.rs -> the model
//!         step_outcome: model stop -> Discard (face.stop_report), state StepFailed
//!       Instance::settle(&outcome)                       Err(Error) -> state Error
//!   Status::from(outcome) -> fmi2Status                  a panic: logged, state Error, fmi2Error
//! ```
//! `fmi2Instantiate` looks the GUID up in a registry ([`crate::fmi_core::registry`]: the
//! model layer's `MODELS`, or the one given to [`exports::instantiate_with`]) and boxes a
//! `Component { cookie, instance, owned_states }`.
//!
//! No global mutable state: several instances may live in one process, on several threads
//! (the registries compute each GUID once into a `OnceLock`).
//!
//! Design decisions (checklist references in brackets):
//! - Status policy: any fmi2Error moves the instance to state Error (only Get, FMU-state
//!   functions, Reset, FreeInstance and SetDebugLogging remain legal). A panic inside a call
//!   is caught, logged and returned as fmi2Error (not Fatal: no state is shared between
//!   instances, and Reset / SetFMUstate rebuild the instance completely). Fatal is in the
//!   table but never entered; fmi2Pending is never returned. Model errors in a step
//!   (barrier, non-finite, stroke limit, singular control) are fmi2Discard + StepFailed +
//!   `fmi2Terminated = true` + `fmi2LastSuccessfulTime = model.last_consistent_time()`;
//!   InvalidParameter, OutOfRange and InfeasibleStart are fmi2Error. Unsupported
//!   capabilities are fmi2Error. The unavailable status kinds of `fmi2Get*Status` are
//!   fmi2Discard.
//! - Safety nets (tests/reliability_*.rs): a `fmi2DoStep` that would take more than
//!   [`crate::fmi_core::step::MAX_INTERNAL_STEPS`] internal steps (`h / Model::solver_step()`, e.g. a
//!   legal but tiny `solver.step = 1e-300`) is refused with fmi2Error instead of hanging the
//!   host; a step the model reports as successful but that leaves a non-finite output
//!   becomes a Discard; a `fmi2GetReal` that returns a non-finite value (outputs after a
//!   failed step) returns fmi2Warning with a message.
//! - Parameter names: the models validate under their FMI variable names (one name per
//!   parameter), so a refused parameter at ExitInitializationMode is named as in
//!   modelDescription.xml, with its value.
//! - Argument order: component pointer, then pointer/array arguments, then the state table,
//!   then values. `nvr = 0` never touches the arrays; an illegal state is still an error.
//! - Set: the whole array is checked (type, settability rule 1-3, finite, parameter
//!   min/max) before anything is applied; a tunable-parameter change in StepComplete that
//!   makes the model's validation fail is undone.
//! - Lazy direct feedthrough: a dirty flag set by every Set; the next Get in
//!   InitializationMode or StepComplete calls `calculate_values` once. `fmi2DoStep` does not:
//!   `Model::do_step` starts from the current inputs itself, so the step holds outputs
//!   consistent with the latest inputs whether or not the master read them, and nothing is
//!   evaluated twice.
//! - Time: [`crate::fmi_core::clock::Clock`] counts `anchor + k*h` (re-anchored when h changes by more than
//!   1e-12 relative); `currentCommunicationPoint` and the stop time are compared with
//!   [`crate::fmi_core::clock::time_tolerance`]: max(1e-9 h + 1e-12, 1e-9 max(1, |t|)), capped at h/4.
//! - Logging ([`crate::fmi_core::logger`]): Error/Fatal always; Warning/Discard on by default (a master may
//!   switch their categories off, also after `loggingOn = true`); logEvents follows
//!   `loggingOn`; `logAll` switches every category. Unknown category names in
//!   `fmi2SetDebugLogging`: fmi2Warning, ignored, the known ones applied.
//! - Resource location: parsed by [`crate::fmi_core::uri`]; a location that is not understood is logged as
//!   a Warning and ignored (no model needs resources yet), it does not fail Instantiate.
//! - FMU states ([`crate::fmi_core::snapshot`]): heap snapshots owned by the instance that created them
//!   (freed by fmi2FreeFMUstate or at the latest by fmi2FreeInstance); other instances of
//!   the same model may use them. A freed state (like a freed instance) has its cookie
//!   cleared (a volatile store the optimiser keeps; checked on the release library by
//!   scripts/memcheck.sh), so a stale pointer is refused while its memory is not reused;
//!   passing a freed pointer at all stays undefined by contract. Serialized images:
//!   versioned header + GUID + length + fnv1a128 checksum; `fmi2SerializeFMUstate` needs a
//!   buffer of at least the announced size.
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod exports;
pub mod face;
pub mod logger;
pub mod state;
pub mod types;

pub use exports::*;

#[cfg(test)]
mod core_tests;
