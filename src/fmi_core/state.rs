//! The states of one instance, sets of them, and the settability phases: the core's half
//! of the state machines. Which operation is legal in which state is the faces' (their
//! columns of the one operation table, [`crate::operations`]); which *variables* a Set may
//! touch in a legal state is decided per variable by [`settable`] (from the variable's
//! causality, variability and initial), the rule both FMI versions share.
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};
use servo_model::variables::{effective_initial, Causality, Initial, VarMeta, Variability};
use std::fmt;

/// The state of one instance. The names are the core's; a face shows its own in messages
/// ([`super::face::Face::state_name`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    /// Stepping between communication points (FMI 3.0: Step Mode).
    StepComplete,
    /// Only with asynchronous steps (not offered): never entered.
    StepInProgress,
    /// After a model stop inside a step (FMI 3.0: Step Mode after `terminateSimulation`).
    StepFailed,
    /// Only after a cancelled asynchronous step (not offered): never entered.
    StepCanceled,
    Terminated,
    Error,
    Fatal,
    EventMode,
    /// Model Exchange between events.
    ContinuousTimeMode,
    /// Structural parameters may be set (models with an array view).
    ConfigurationMode,
}

impl MachineState {
    const fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// Whether a snapshot may put an instance into this state (the asynchronous states and
    /// Fatal can never be restored).
    pub fn restorable(self) -> bool {
        !matches!(
            self,
            MachineState::StepInProgress | MachineState::StepCanceled | MachineState::Fatal
        )
    }

    /// The core's name of the state (a face may show another).
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "Instantiated",
            MachineState::InitializationMode => "InitializationMode",
            MachineState::StepComplete => "StepComplete",
            MachineState::StepInProgress => "StepInProgress",
            MachineState::StepFailed => "StepFailed",
            MachineState::StepCanceled => "StepCanceled",
            MachineState::Terminated => "Terminated",
            MachineState::Error => "Error",
            MachineState::Fatal => "Fatal",
            MachineState::EventMode => "EventMode",
            MachineState::ContinuousTimeMode => "ContinuousTimeMode",
            MachineState::ConfigurationMode => "ConfigurationMode",
        }
    }
}

impl fmt::Display for MachineState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of states (bit mask, as in the Reference FMUs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct States(u16);

impl States {
    pub const NONE: States = States(0);

    pub const fn of(states: &[MachineState]) -> States {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        States(bits)
    }
    pub const fn contains(self, s: MachineState) -> bool {
        self.0 & s.bit() != 0
    }
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
}

/// The states in which Set calls are legal, as the settability rules name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    /// Co-Simulation StepComplete, and Event Mode (the same rule).
    StepComplete,
    /// Model Exchange ContinuousTimeMode: only continuous inputs.
    ContinuousTimeMode,
}

/// Settability (FMI 2.0 CS rules 1-3 of the checklist; FMI 3.0.2 sections 2.3.2, 2.3.3,
/// 2.3.5 and 4.2.1 say the same), derived from the variable's causality, variability and
/// initial. Continuous-time states by value reference are a face's rule on top
/// ([`super::face::Face::states_settable`]).
pub fn settable(meta: &VarMeta, phase: Phase) -> bool {
    let init = effective_initial(meta);
    let not_const = meta.variability != Variability::Constant;
    match phase {
        Phase::Instantiated => {
            meta.causality == Causality::Input
                || (not_const && matches!(init, Some(Initial::Exact) | Some(Initial::Approx)))
        }
        Phase::InitializationMode => {
            meta.causality == Causality::Input || (not_const && init == Some(Initial::Exact))
        }
        Phase::StepComplete => {
            meta.causality == Causality::Input
                || (meta.causality == Causality::Parameter
                    && meta.variability == Variability::Tunable)
        }
        Phase::ContinuousTimeMode => {
            meta.causality == Causality::Input && meta.variability == Variability::Continuous
        }
    }
}
