//! The layer's part of an instance state (time, machine state, flags), saved in snapshots
//! next to the model. Its own module so that [`super::instance`] and [`super::snapshot`]
//! both depend on it and not on each other.
#![forbid(unsafe_code)]

use super::clock::Clock;
use super::state::MachineState;
use serde::{Deserialize, Serialize};

/// Which interface an instance serves (chosen at instantiation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Interface {
    #[default]
    CoSimulation,
    ModelExchange,
}

impl Interface {
    /// The core's name of the interface (a face names it its way in messages,
    /// [`super::face::Face::interface_name`]).
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "Co-Simulation",
            Interface::ModelExchange => "Model Exchange",
        }
    }
}

/// The layer's part of an instance state (saved in snapshots next to the model).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LayerState {
    pub machine: MachineState,
    /// Co-Simulation or Model Exchange (fixed at instantiation; a snapshot of one cannot be
    /// restored into an instance of the other).
    pub interface: Interface,
    pub clock: Clock,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Stored, not used: the models are fixed-step.
    pub tolerance: Option<f64>,
    /// The model asked to stop (`fmi2GetBooleanStatus(fmi2Terminated)`).
    pub terminated: bool,
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub last_successful_time: f64,
    /// A Set happened since the last `calculate_values` (lazy direct feedthrough).
    pub dirty: bool,
}

impl Default for LayerState {
    fn default() -> Self {
        LayerState {
            machine: MachineState::Instantiated,
            interface: Interface::CoSimulation,
            clock: Clock::new(0.0),
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            terminated: false,
            last_successful_time: 0.0,
            dirty: false,
        }
    }
}

impl LayerState {
    /// Plausibility of a decoded layer state.
    pub fn validate(&self) -> Result<(), String> {
        if !self.machine.restorable() {
            return Err(format!("state {} cannot be restored", self.machine));
        }
        let me_state = matches!(
            self.machine,
            MachineState::EventMode | MachineState::ContinuousTimeMode
        );
        let cs_state = matches!(
            self.machine,
            MachineState::StepComplete | MachineState::StepFailed
        );
        if (me_state && self.interface != Interface::ModelExchange)
            || (cs_state && self.interface != Interface::CoSimulation)
        {
            return Err(format!(
                "state {} is not a state of {}",
                self.machine,
                self.interface.name()
            ));
        }
        if !self.clock.is_valid() {
            return Err(format!("invalid time {:?}", self.clock));
        }
        if !self.start_time.is_finite() || !self.last_successful_time.is_finite() {
            return Err(format!(
                "non-finite start time {} or last successful time {}",
                self.start_time, self.last_successful_time
            ));
        }
        if self.stop_time.is_some_and(|s| s.is_nan()) || self.tolerance.is_some_and(|t| t.is_nan())
        {
            return Err("NaN stop time or tolerance".into());
        }
        Ok(())
    }
}
