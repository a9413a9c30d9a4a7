//! Faces: what distinguishes one FMI version from another for the generic core. An
//! [`Instance`](super::instance::Instance) holds one `&'static Face`, chosen at
//! instantiation; everything else — lifecycle, logging, settability, stepping, snapshots,
//! argument checks, value tables — is the core's and shared.
//!
//! A face gives the exported C names of the core's operations ([`Function`]), the state
//! tables of its interfaces (Co-Simulation, Model Exchange), the settability phase of each
//! state, the names of states, interfaces and arguments in messages, and which states a
//! restored FMU state may be in. The FMI 2.0 face is [`FMI2`] (tables in
//! [`super::state`] and [`super::me_state`]); the FMI 3.0 face is [`crate::fmi3::state::FMI3`].

use super::layer::Interface;
use super::state::{Function, MachineState, Phase};

/// The FMI version of a face.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

/// One FMI version's view of the core (see the module documentation).
pub struct Face {
    pub version: Version,
    /// The exported C name of an operation, e.g. `fmi2GetReal` / `fmi3GetFloat64`.
    pub name: fn(Function) -> &'static str,
    /// Whether `f` may be called in state `s` of interface `i`.
    pub allowed: fn(Interface, Function, MachineState) -> bool,
    /// Whether `f` belongs to interface `i` at all (else the message says so).
    pub of_interface: fn(Interface, Function) -> bool,
    /// The settability phase (rules 1-3) of state `s`, where Set calls are legal.
    pub phase: fn(Interface, MachineState) -> Option<Phase>,
    /// The standard's name of a state in messages (FMI 3.0: `StepMode` for the core's
    /// StepComplete).
    pub state_name: fn(MachineState) -> &'static str,
    /// The name of an interface in messages (`fmi2CoSimulation`, `fmi3CoSimulation`).
    pub interface_name: fn(Interface) -> &'static str,
    /// The face's name of a C argument the core names in messages (FMI 2.0 names in,
    /// e.g. `nx` → `nContinuousStates` in FMI 3.0).
    pub arg: fn(&'static str) -> &'static str,
    /// The states of interface `i` (a restored FMU state must be in one of them).
    pub states: fn(Interface) -> &'static [MachineState],
}

impl std::fmt::Debug for Face {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Face")
            .field("version", &self.version)
            .finish_non_exhaustive()
    }
}

fn fmi2_allowed(i: Interface, f: Function, s: MachineState) -> bool {
    match i {
        Interface::CoSimulation => f.allowed_in(s),
        Interface::ModelExchange => super::me_state::me_rule(f).allowed.contains(s),
    }
}

fn fmi2_of_interface(i: Interface, f: Function) -> bool {
    match i {
        Interface::CoSimulation => super::me_state::is_cs_function(f),
        Interface::ModelExchange => super::me_state::is_me_function(f),
    }
}

fn fmi2_phase(i: Interface, s: MachineState) -> Option<Phase> {
    match i {
        Interface::CoSimulation => s.phase(),
        Interface::ModelExchange => super::me_state::me_phase(s),
    }
}

fn fmi2_state_name(s: MachineState) -> &'static str {
    s.name()
}

fn fmi2_states(i: Interface) -> &'static [MachineState] {
    match i {
        Interface::CoSimulation => &MachineState::ALL,
        Interface::ModelExchange => &super::me_state::ME_STATES,
    }
}

/// The FMI 2.0 face (Co-Simulation and Model Exchange).
pub static FMI2: Face = Face {
    version: Version::Fmi2,
    name: Function::name,
    allowed: fmi2_allowed,
    of_interface: fmi2_of_interface,
    phase: fmi2_phase,
    state_name: fmi2_state_name,
    interface_name: Interface::name,
    arg: |a| a,
    states: fmi2_states,
};
