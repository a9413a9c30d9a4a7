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

/// What a face says in plain words and lists, no logic: read by the provided methods of
/// [`Face`], so that each face states each of them once and the methods are written once.
pub struct FaceData {
    /// The FMI version, e.g. `"2.0"`: an instance of one face is refused by the functions
    /// of the other.
    pub version: &'static str,
    /// The names of the interfaces in messages (`fmi2CoSimulation`, `fmi3CoSimulation`):
    /// Co-Simulation, then Model Exchange.
    pub interfaces: [&'static str; 2],
    /// The states of each interface (a restored FMU state must be in one of them):
    /// Co-Simulation, then Model Exchange.
    pub states: [&'static [MachineState]; 2],
    /// The face's names of the core's value types Real, Integer, Boolean (`Real` /
    /// `Float64`).
    pub types: [&'static str; 3],
    /// Whether time and the event indicators are variables after the variable table
    /// ([`servo_model::dyn_model::TrailingVrs`]).
    pub trailing_vrs: bool,
    /// Whether the models' array view is served (array variables, structural parameters,
    /// Configuration Mode; [`super::array_view`]).
    pub array_view: bool,
    /// How a model stop inside a step is reported.
    pub stop_report: StopReport,
    /// Whether a capability the FMU does not offer is refused before the state table is
    /// consulted (FMI 2.0: in every state) or after it (FMI 3.0).
    pub capability_before_state: bool,
}

/// The entry of a Co-Simulation / Model Exchange pair for interface `i`.
fn of<T: Copy>(pair: [T; 2], i: Interface) -> T {
    match i {
        Interface::CoSimulation => pair[0],
        Interface::ModelExchange => pair[1],
    }
}

/// One FMI version's view of the core (see the module documentation).
pub trait Face: Sync + 'static {
    /// The face's words and lists ([`FaceData`]).
    fn data(&self) -> &'static FaceData;
    /// This version's row of the operation table for `f` (its C name, the states where it
    /// is legal per interface).
    fn row(&self, f: Function) -> Row;
    /// The settability phase of state `s`, where Set calls are legal.
    fn phase(&self, i: Interface, s: MachineState) -> Option<Phase>;
    /// The standard's name of a state in messages.
    fn state_name(&self, s: MachineState) -> &'static str;
    /// The face's name of a C argument the core names in messages (the core uses the
    /// FMI 2.0 names, e.g. `nx`; FMI 3.0 says `nContinuousStates`).
    fn arg(&self, a: &'static str) -> &'static str {
        a
    }
    /// The out-flags of a stopped step for the message, e.g. `fmi2Terminated = true,
    /// fmi2LastSuccessfulTime = 0.5`.
    fn stop_flags(&self, last_successful_time: f64) -> String;
    /// Whether the continuous-time states may be set by value reference in state `s` of
    /// interface `i` (beyond [`super::state::settable`]).
    fn states_settable(&self, i: Interface, s: MachineState) -> bool;

    /// The exported C name of an operation, e.g. `fmi2GetReal` / `fmi3GetFloat64`.
    fn name(&self, f: Function) -> &'static str {
        self.row(f).name
    }
    /// Whether `f` may be called in state `s` of interface `i`.
    fn allowed(&self, i: Interface, f: Function, s: MachineState) -> bool {
        let r = self.row(f);
        of([r.cs, r.me], i).contains(s)
    }
    /// Whether `f` belongs to interface `i` at all (else the message says so).
    fn of_interface(&self, i: Interface, f: Function) -> bool {
        let r = self.row(f);
        !of([r.cs, r.me], i).is_empty()
    }
    /// [`FaceData::version`].
    fn version(&self) -> &'static str {
        self.data().version
    }
    /// [`FaceData::interfaces`].
    fn interface_name(&self, i: Interface) -> &'static str {
        of(self.data().interfaces, i)
    }
    /// [`FaceData::states`].
    fn states(&self, i: Interface) -> &'static [MachineState] {
        of(self.data().states, i)
    }
    /// [`FaceData::types`].
    fn type_name(&self, t: VarType) -> &'static str {
        let [real, integer, boolean] = self.data().types;
        match t {
            VarType::Real => real,
            VarType::Integer => integer,
            VarType::Boolean => boolean,
        }
    }
    /// [`FaceData::trailing_vrs`].
    fn trailing_vrs(&self) -> bool {
        self.data().trailing_vrs
    }
    /// [`FaceData::array_view`].
    fn array_view(&self) -> bool {
        self.data().array_view
    }
    /// [`FaceData::stop_report`].
    fn stop_report(&self) -> StopReport {
        self.data().stop_report
    }
    /// [`FaceData::capability_before_state`].
    fn capability_before_state(&self) -> bool {
        self.data().capability_before_state
    }
}

impl std::fmt::Debug for dyn Face {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Face")
            .field("version", &self.version())
            .finish_non_exhaustive()
    }
}
