//! The FMI 3.0 state machines (3.0.2 section 2.3 common states, 3.2 Model Exchange, 4.2
//! Co-Simulation): the states of each interface under their FMI 3.0 names and their
//! settability phases. Which function is legal in which state is FMI 3.0's column of the
//! operation table ([`crate::operations`], each mask citing its sections).
//!
//! States: the core's states under their FMI 3.0 names — StepComplete is Step Mode,
//! StepFailed is Step Mode after a model stop that set `terminateSimulation` (where
//! FMI 2.0 has its Discard; only Get, FMU-state calls, Terminate and Reset are legal
//! there), Event Mode serves both interfaces (Co-Simulation only with `eventModeUsed`).
//! Configuration Mode (from Instantiated, models with structural parameters: the network
//! grid) sets the structural parameters only; Reconfiguration Mode is refused (they are
//! fixed).
#![forbid(unsafe_code)]

use crate::fmi_core::layer::Interface;
use crate::fmi_core::state::{MachineState, Phase};

use MachineState::{
    ConfigurationMode as Cfg, ContinuousTimeMode as Ctm, Error as Err_, EventMode as Ev,
    Fatal as Fat, InitializationMode as Init, Instantiated as Inst, StepComplete as Step,
    StepFailed as Disc, Terminated as Term,
};

/// The states of each interface (a restored FMU state must be in one of them).
pub const CS_STATES: [MachineState; 9] = [Inst, Cfg, Init, Ev, Step, Disc, Term, Err_, Fat];
pub const ME_STATES: [MachineState; 8] = [Inst, Cfg, Init, Ev, Ctm, Term, Err_, Fat];

/// The settability phase of a state: 2.3.2 Instantiated, 2.3.3 Initialization Mode,
/// 2.3.5 Event Mode and 4.2.1 Step Mode (inputs and tunable parameters), 3.2.1
/// Continuous-Time Mode (continuous inputs). Configuration Mode has no phase: only the
/// structural parameters, by the core's array view.
pub fn phase(i: Interface, s: MachineState) -> Option<Phase> {
    match (i, s) {
        (_, Inst) => Some(Phase::Instantiated),
        (_, Init) => Some(Phase::InitializationMode),
        (_, Ev) | (Interface::CoSimulation, Step) => Some(Phase::StepComplete),
        (Interface::ModelExchange, Ctm) => Some(Phase::ContinuousTimeMode),
        _ => None,
    }
}

/// The FMI 3.0 name of a state in messages.
pub fn state_name(s: MachineState) -> &'static str {
    match s {
        Step => "StepMode",
        Disc => "StepMode after terminateSimulation",
        s => s.name(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::operations::Function as F;

    fn cs(f: F, s: MachineState) -> bool {
        f.fmi3().cs.contains(s)
    }
    fn me(f: F, s: MachineState) -> bool {
        f.fmi3().me.contains(s)
    }

    #[test]
    fn the_standards_rows() {
        for s in CS_STATES {
            assert_eq!(cs(F::DoStep, s), s == Step, "{s}");
            assert_eq!(cs(F::EnterStepMode, s), s == Ev, "{s}");
            assert_eq!(cs(F::NewDiscreteStates, s), s == Ev, "{s}");
            assert_eq!(cs(F::ExitInitializationMode, s), s == Init, "{s}");
            assert_eq!(cs(F::Reset, s), s != Fat, "{s}");
            assert!(cs(F::FreeInstance, s));
            assert!(!cs(F::SetContinuousStates, s));
            // Configuration Mode: Set is legal, the core's structural rule decides per variable
            assert_eq!(
                cs(F::SetReal, s),
                phase(Interface::CoSimulation, s).is_some() || s == Cfg,
                "{s}"
            );
            // 2.3.2: Get of start values in Instantiated; and in Configuration Mode
            assert_eq!(cs(F::GetReal, s), s != Fat, "{s}");
            assert_eq!(cs(F::GetUInt64, s), s != Fat, "{s}");
        }
        for s in ME_STATES {
            assert_eq!(me(F::EnterContinuousTimeMode, s), s == Ev, "{s}");
            assert_eq!(me(F::CompletedIntegratorStep, s), s == Ctm, "{s}");
            assert_eq!(me(F::SetTime, s), s == Ctm, "{s}");
            assert_eq!(me(F::Terminate, s), s == Ev || s == Ctm, "{s}");
            assert!(!me(F::DoStep, s));
            assert_eq!(
                me(F::SetReal, s),
                phase(Interface::ModelExchange, s).is_some() || s == Cfg,
                "{s}"
            );
            assert_eq!(me(F::GetFloat32, s), s != Fat, "{s}");
            assert_eq!(me(F::GetNumberOfContinuousStates, s), s == Inst || s == Ev);
        }
        assert_eq!(F::GetReal.fmi3().name, "fmi3GetFloat64");
        assert_eq!(
            F::DeSerializeFMUstate.fmi3().name,
            "fmi3DeserializeFMUState"
        );
        assert_eq!(
            F::GetDerivatives.fmi3().name,
            "fmi3GetContinuousStateDerivatives"
        );
        assert_eq!(state_name(Step), "StepMode");
    }

    #[test]
    fn every_exported_function_has_its_row() {
        // each FMI 3.0 export but the four that take no instance names one operation
        let named: std::collections::BTreeSet<&str> =
            F::ALL.iter().map(|&f| f.fmi3().name).collect();
        for name in super::super::EXPORTED_FUNCTIONS {
            if matches!(
                name,
                "fmi3GetVersion"
                    | "fmi3InstantiateModelExchange"
                    | "fmi3InstantiateCoSimulation"
                    | "fmi3InstantiateScheduledExecution"
            ) {
                continue;
            }
            assert!(named.contains(name), "{name} has no row");
        }
    }
}
