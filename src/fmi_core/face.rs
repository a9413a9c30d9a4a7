//! Faces: what distinguishes one FMI version from another for the generic core. An
//! [`Instance`](super::instance::Instance) holds one `&'static dyn Face`, chosen at
//! instantiation; everything else — lifecycle, logging, settability, stepping, snapshots,
//! argument checks, value tables — is the core's and shared.
//!
//! A face gives the exported C names of the core's operations (its column of the
//! operation table, [`crate::operations`]), the states in which each is legal, the
//! settability phase of each state, the names of states, interfaces, types and arguments
//! in messages, which states a restored FMU state may be in, and its policy where the
//! versions differ (trailing value references, the array view, how a model stop inside a
//! step is reported, which continuous-time states may be set by value reference). The FMI
//! 2.0 face is `crate::fmi2::face::FMI2`, the FMI 3.0 face `crate::fmi3::face::FMI3`.
#![forbid(unsafe_code)]

use super::layer::Interface;
use super::state::{MachineState, Phase};
use crate::operations::{Function, Row};
use servo_model::variables::VarType;

/// How a face reports a model stop inside a step (a barrier crossing, a stroke end, a
/// non-finite value).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReport {
    /// Discard, state StepFailed, the status queries say terminated (FMI 2.0).
    Discard,
    /// At the last consistent point: early return into Event Mode where the importer
    /// allows it, else a Warning with `terminateSimulation` (FMI 3.0, whose Discard means
    /// "unchanged since the call").
    AtLastConsistentPoint,
}

/// One FMI version's view of the core (see the module documentation).
pub trait Face: Sync + 'static {
    /// The FMI version, e.g. `"2.0"`: an instance of one face is refused by the functions
    /// of the other.
    fn version(&self) -> &'static str;
    /// This version's row of the operation table for `f` (its C name, the states where it
    /// is legal per interface).
    fn row(&self, f: Function) -> Row;
    /// The exported C name of an operation, e.g. `fmi2GetReal` / `fmi3GetFloat64`.
    fn name(&self, f: Function) -> &'static str {
        self.row(f).name
    }
    /// Whether `f` may be called in state `s` of interface `i`.
    fn allowed(&self, i: Interface, f: Function, s: MachineState) -> bool {
        let r = self.row(f);
        match i {
            Interface::CoSimulation => r.cs.contains(s),
            Interface::ModelExchange => r.me.contains(s),
        }
    }
    /// Whether `f` belongs to interface `i` at all (else the message says so).
    fn of_interface(&self, i: Interface, f: Function) -> bool {
        let r = self.row(f);
        match i {
            Interface::CoSimulation => !r.cs.is_empty(),
            Interface::ModelExchange => !r.me.is_empty(),
        }
    }
    /// The settability phase of state `s`, where Set calls are legal.
    fn phase(&self, i: Interface, s: MachineState) -> Option<Phase>;
    /// The standard's name of a state in messages.
    fn state_name(&self, s: MachineState) -> &'static str;
    /// The name of an interface in messages (`fmi2CoSimulation`, `fmi3CoSimulation`).
    fn interface_name(&self, i: Interface) -> &'static str;
    /// The face's name of a C argument the core names in messages (the core uses the
    /// FMI 2.0 names, e.g. `nx`; FMI 3.0 says `nContinuousStates`).
    fn arg(&self, a: &'static str) -> &'static str {
        a
    }
    /// The states of interface `i` (a restored FMU state must be in one of them).
    fn states(&self, i: Interface) -> &'static [MachineState];
    /// The face's name of a core value type (`Real` / `Float64`).
    fn type_name(&self, t: VarType) -> &'static str;
    /// Whether time and the event indicators are variables after the variable table
    /// ([`servo_model::dyn_model::TrailingVrs`]).
    fn trailing_vrs(&self) -> bool;
    /// Whether the models' array view is served (array variables, structural parameters,
    /// Configuration Mode; [`super::array_view`]).
    fn array_view(&self) -> bool;
    /// How a model stop inside a step is reported.
    fn stop_report(&self) -> StopReport;
    /// The out-flags of a stopped step for the message, e.g. `fmi2Terminated = true,
    /// fmi2LastSuccessfulTime = 0.5`.
    fn stop_flags(&self, last_successful_time: f64) -> String;
    /// Whether the continuous-time states may be set by value reference in state `s` of
    /// interface `i` (beyond [`super::state::settable`]).
    fn states_settable(&self, i: Interface, s: MachineState) -> bool;
    /// Whether a capability the FMU does not offer is refused before the state table is
    /// consulted (FMI 2.0: in every state) or after it (FMI 3.0).
    fn capability_before_state(&self) -> bool;
}

impl std::fmt::Debug for dyn Face {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Face")
            .field("version", &self.version())
            .finish_non_exhaustive()
    }
}
