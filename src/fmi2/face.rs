//! The FMI 2.0 face of the core ([`FMI2`]): FMI 2.0's column of the operation table, its
//! state names, the Discard of a model stop inside a step, no trailing value references
//! and no array view.
#![forbid(unsafe_code)]

use super::state::{cs_phase, me_phase, CS_STATES, ME_STATES};
use crate::fmi_core::face::{Face, FaceData, StopReport};
use crate::fmi_core::layer::Interface;
use crate::fmi_core::state::{MachineState, Phase};
use crate::operations::{Function, Row};

/// The FMI 2.0 face (Co-Simulation and Model Exchange).
pub struct Fmi2Face;

/// The one FMI 2.0 face.
pub const FMI2: Fmi2Face = Fmi2Face;

/// The words and lists of FMI 2.0.
static DATA: FaceData = FaceData {
    version: "2.0",
    interfaces: ["fmi2CoSimulation", "fmi2ModelExchange"],
    states: [&CS_STATES, &ME_STATES],
    types: ["Real", "Integer", "Boolean"],
    trailing_vrs: false,
    array_view: false,
    stop_report: StopReport::Discard,
    capability_before_state: true,
};

impl Face for Fmi2Face {
    fn data(&self) -> &'static FaceData {
        &DATA
    }
    fn row(&self, f: Function) -> Row {
        f.fmi2()
    }
    fn phase(&self, i: Interface, s: MachineState) -> Option<Phase> {
        match i {
            Interface::CoSimulation => cs_phase(s),
            Interface::ModelExchange => me_phase(s),
        }
    }
    fn state_name(&self, s: MachineState) -> &'static str {
        s.name()
    }
    fn stop_flags(&self, t: f64) -> String {
        format!("fmi2Terminated = true, fmi2LastSuccessfulTime = {t}")
    }
    /// `fmi2SetReal` of continuous states in Continuous-Time Mode acts like
    /// `fmi2SetContinuousStates` for those elements. FMI 2.0 (section 3.2.3) lists only
    /// continuous inputs there, and is silent on states by value reference; this is a
    /// deliberate interoperability choice: CasADi's `DaeBuilder` sets the states of
    /// `f(x, u)` that way. Not in Event Mode (the states are FMI 2.0's to re-initialise
    /// there, through `valuesOfContinuousStatesChanged`).
    fn states_settable(&self, i: Interface, s: MachineState) -> bool {
        i == Interface::ModelExchange && s == MachineState::ContinuousTimeMode
    }
}
