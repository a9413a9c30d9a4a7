//! The FMI layer (the only module with unsafe code): one generic core and, over it, the
//! FMI 2.0 Co-Simulation face.
//!
//! Generic core (knows no FMI 2.0 function, type or state table; Model Exchange and FMI 3.0
//! faces are meant to reuse it as it is):
//! - [`outcome`]: typed call outcomes `Outcome = Result<Done, Failure>` (`Done::{Ok,
//!   Warning}`, `Failure::{Discard, Error, Fatal}`) and the flat [`outcome::Status`].
//! - [`logger`]: the master's logger (copied callback + environment), category filter,
//!   message escaping; the categories are the model layer's [`servo_model::model::LOG_CATEGORIES`].
//! - [`snapshot`]: FMU states and their byte images; [`layer`]: the layer's part of an
//!   instance state (saved in snapshots); [`clock`]: drift-free time; [`uri`]: the
//!   resource-location parser.
//! - [`args`]: the argument checks at the C boundary (`array_in`, `array_out`,
//!   `pointer_out`: NULL, alignment and length checks, each failure a logged Error naming
//!   the argument).
//! - The value tables are the models' variable tables ([`servo_model::variables`]), reached
//!   through [`servo_model::dyn_model::DynModel`]; ranges are checked by
//!   [`servo_model::variables::check_range`] only.
//!
//! FMI 2.0 Co-Simulation face:
//! - [`types`]: the C types with their spec names.
//! - [`state`]: the CS state machine as one table ([`state::STATE_TABLE`]) and the CS
//!   settability rules ([`state::settable`]).
//! - [`instance`]: [`instance::Instance`], the safe core of one instance (time keeping,
//!   settability, stepping, FMU states) over any `Box<dyn DynModel>`; it serves the
//!   interface chosen at instantiation ([`layer::Interface`]) and checks every call against
//!   that interface's table.
//! - [`exports`]: the 44 `#[no_mangle] extern "C"` functions (34 CS + common, and the 10 of
//!   Model Exchange in `exports::me_exports`): the component and snapshot cookies, the
//!   argument checks of [`args`], then one call of the core.
//!
//! FMI 2.0 Model Exchange face (same core, same value tables, snapshots and checks):
//! - [`me_state`]: the ME state machine as one table ([`me_state::ME_STATE_TABLE`]:
//!   Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated, Error,
//!   Fatal) and the ME settability phases.
//! - [`me`]: the 10 ME calls as methods of [`instance::Instance`] (time, continuous states,
//!   derivatives, event indicators, nominals, event iteration), over the models'
//!   [`servo_model::model::ModelExchange`] hooks.
//!
//! Where the `unsafe` is: the exported functions ([`exports`]) and the argument checks
//! ([`args`]);
//! the call of the master's C-variadic logger and the `unsafe impl Send for Logger`
//! ([`logger`]); the volatile cookie clears in the drops of the component and of
//! [`snapshot::Snapshot`] (a plain store before the free is dead and optimised away), and
//! one unit test of [`snapshot`] that reads the cookie of a dropped state; and
//! the test support ([`test_support`], feature `test-support`, not in a shipped FMU).
//! Every block has a `// SAFETY:` comment.
//!
//! Call chain of one instance function (e.g. `fmi2SetReal`):
//! ```text
//! fmi2SetReal(c, vr, nvr, value)                       exports.rs
//!   guarded!/guard(c, f, body)  component cookie check, catch_unwind
//!     body: array_in(vr, nvr)?, array_in(value, nvr)?  args.rs (Err: logged Error)
//!           Instance::set_real(vr, values)             instance.rs
//!             Instance::call(f, |inst| ..)             state-table check (state.rs)
//!               check_settable: type, settable(meta, phase), finite, check_range
//!               DynModel::set_real                     dyn_model.rs -> the variable table
//!             Instance::settle(&outcome)               Err(Error) -> state Error
//!     Instance::settle(&outcome)                       (also for the export's own errors)
//!   Status::from(outcome) -> fmi2Status                a panic: logged, state Error, fmi2Error
//! ```
//! `fmi2DoStep` adds the step checks (h > 0, the communication point, the stop time, at most
//! [`instance::MAX_INTERNAL_STEPS`] steps of `Model::solver_step`), then
//! `DynModel::do_step` and the output scan; a model error becomes Discard (state StepFailed)
//! or Error. `fmi2Instantiate` looks the GUID up in a registry ([`servo_model::fmus::MODELS`], or
//! the one given to [`exports::instantiate_with`]) and boxes a `Component { cookie,
//! instance, owned_states }`.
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
//!   [`instance::MAX_INTERNAL_STEPS`] internal steps (`h / Model::solver_step()`, e.g. a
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
//! - Time: [`clock::Clock`] counts `anchor + k*h` (re-anchored when h changes by more than
//!   1e-12 relative); `currentCommunicationPoint` and the stop time are compared with
//!   [`clock::time_tolerance`]: max(1e-9 h + 1e-12, 1e-9 max(1, |t|)), capped at h/4.
//! - Logging ([`logger`]): Error/Fatal always; Warning/Discard on by default (a master may
//!   switch their categories off, also after `loggingOn = true`); logEvents follows
//!   `loggingOn`; `logAll` switches every category. Unknown category names in
//!   `fmi2SetDebugLogging`: fmi2Warning, ignored, the known ones applied.
//! - Resource location: parsed by [`uri`]; a location that is not understood is logged as
//!   a Warning and ignored (no model needs resources yet), it does not fail Instantiate.
//! - FMU states ([`snapshot`]): heap snapshots owned by the instance that created them
//!   (freed by fmi2FreeFMUstate or at the latest by fmi2FreeInstance); other instances of
//!   the same model may use them. A freed state (like a freed instance) has its cookie
//!   cleared (a volatile store, kept by the optimiser; checked on the release library by
//!   scripts/memcheck.sh), so a stale pointer is refused while its memory is not reused; passing a freed
//!   pointer at all stays undefined by contract. Serialized images: versioned header + GUID
//!   + length + fnv1a128 checksum; `fmi2SerializeFMUstate` needs a buffer of at least the announced size.
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

pub mod exports;
pub mod me_state;
pub mod state;
pub mod types;

// transitional: the core's modules under their old paths
pub use crate::fmi_core::{
    args, array_view, clock, face, instance, layer, logger, me, outcome, snapshot, uri,
};
#[cfg(any(test, feature = "test-support"))]
pub use crate::test_support;

pub use exports::*;
pub use servo_model::model::LOG_CATEGORIES;
