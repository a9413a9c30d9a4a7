//! The FMI 3.0 face of the core ([`FMI3`]): FMI 3.0's column of the operation table, its
//! names of states, interfaces, types and arguments, time and the event indicators as
//! variables after the table, the array view, and a model stop inside a step reported at
//! the last consistent point (Event Mode and early return where the importer allows them).
#![forbid(unsafe_code)]

use super::state::{phase, state_name, CS_STATES, ME_STATES};
use crate::fmi_core::face::{Face, FaceData, StopReport};
use crate::fmi_core::layer::Interface;
use crate::fmi_core::state::{MachineState, Phase};
use crate::operations::{Function, Row};

/// The FMI 3.0 face (Co-Simulation and Model Exchange).
pub struct Fmi3Face;

/// The one FMI 3.0 face.
pub const FMI3: Fmi3Face = Fmi3Face;

/// The words and lists of FMI 3.0.
static DATA: FaceData = FaceData {
    version: "3.0",
    interfaces: ["fmi3CoSimulation", "fmi3ModelExchange"],
    states: [&CS_STATES, &ME_STATES],
    types: ["Float64", "Int32", "Boolean"],
    trailing_vrs: true,
    array_view: true,
    stop_report: StopReport::AtLastConsistentPoint,
    capability_before_state: false,
};

impl Face for Fmi3Face {
    fn data(&self) -> &'static FaceData {
        &DATA
    }
    fn row(&self, f: Function) -> Row {
        f.fmi3()
    }
    fn phase(&self, i: Interface, s: MachineState) -> Option<Phase> {
        phase(i, s)
    }
    fn state_name(&self, s: MachineState) -> &'static str {
        state_name(s)
    }
    fn arg(&self, a: &'static str) -> &'static str {
        match a {
            "nx" => "nContinuousStates",
            "ni" => "nEventIndicators",
            "vKnown_ref" => "knowns",
            "vUnknown_ref" => "unknowns",
            "dvKnown" => "seed",
            "dvUnknown" => "sensitivity",
            "FMUstate" => "FMUState",
            // fmi3Get{VariableType} (3.0.2 section 2.2.7.2, "Getting and Setting Variable
            // Values") and fmi3GetOutputDerivatives (4.1.2, "Getting Derivatives of Continuous
            // Outputs")
            "vr" => "valueReferences",
            "order" => "orders",
            "value" => "values",
            a => a,
        }
    }
    fn stop_flags(&self, t: f64) -> String {
        format!("terminateSimulation = true, lastSuccessfulTime = {t}")
    }
    /// 3.0.2 section 3.2.1 (Continuous-Time Mode: "continuous-time states") and 2.3.5
    /// (Event Mode: "continuous-time states with reinit = false"; no state of the models
    /// declares `reinit`, whose default is false). Event Mode is a common state (2.3.5),
    /// so Co-Simulation with `eventModeUsed` may set them there too.
    fn states_settable(&self, i: Interface, s: MachineState) -> bool {
        match s {
            MachineState::ContinuousTimeMode => i == Interface::ModelExchange,
            MachineState::EventMode => true,
            _ => false,
        }
    }
}
