//! The FMI 2.0 state machines: the states of each interface and their settability phases.
//! Which function is legal in which state is FMI 2.0's column of the operation table
//! ([`crate::operations`]: [`Function::fmi2`](crate::operations::Function::fmi2)).
//!
//! - Co-Simulation (FMI 2.0.4 section 4.2.4, the checklist's section 2): Instantiated ->
//!   InitializationMode -> StepComplete <-> StepInProgress / StepFailed / StepCanceled ->
//!   Terminated, plus Error and Fatal. Set: rule 1 in Instantiated, 2 in
//!   InitializationMode, 3 in StepComplete.
//! - Model Exchange (section 3.2.3): Instantiated -> InitializationMode -> EventMode <->
//!   ContinuousTimeMode -> Terminated, plus Error and Fatal. Settability: Instantiated and
//!   InitializationMode as in Co-Simulation; EventMode: inputs and tunable parameters;
//!   ContinuousTimeMode: continuous inputs (and, by the face, the continuous states).
#![forbid(unsafe_code)]

use crate::fmi_core::state::{MachineState, Phase};

use MachineState::{
    ContinuousTimeMode as Ctm, Error as Err_, EventMode as Ev, Fatal as Fat,
    InitializationMode as Init, Instantiated as Inst, StepCanceled as Canc, StepComplete as Compl,
    StepFailed as Fail, StepInProgress as Prog, Terminated as Term,
};

/// Every Co-Simulation state.
pub const CS_STATES: [MachineState; 9] = [Inst, Init, Compl, Prog, Fail, Canc, Term, Err_, Fat];

/// Every Model Exchange state.
pub const ME_STATES: [MachineState; 7] = [Inst, Init, Ev, Ctm, Term, Err_, Fat];

/// The settability phase of a Co-Simulation state.
pub fn cs_phase(s: MachineState) -> Option<Phase> {
    match s {
        Inst => Some(Phase::Instantiated),
        Init => Some(Phase::InitializationMode),
        Compl => Some(Phase::StepComplete),
        _ => None,
    }
}

/// The settability phase of a Model Exchange state.
pub fn me_phase(s: MachineState) -> Option<Phase> {
    match s {
        Inst => Some(Phase::Instantiated),
        Init => Some(Phase::InitializationMode),
        Ev => Some(Phase::StepComplete),
        Ctm => Some(Phase::ContinuousTimeMode),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::operations::Function as F;

    fn cs(f: F, s: MachineState) -> bool {
        f.fmi2().cs.contains(s)
    }
    fn me(f: F, s: MachineState) -> bool {
        f.fmi2().me.contains(s)
    }

    #[test]
    fn names_follow_the_operations() {
        for &f in F::ALL {
            let r = f.fmi2();
            if r.cs.is_empty() && r.me.is_empty() {
                assert!(r.name.starts_with("(not"), "{f:?}");
            } else {
                assert_eq!(r.name, format!("fmi2{f:?}"));
            }
        }
    }

    #[test]
    fn checklist_rows() {
        for s in CS_STATES {
            assert_eq!(cs(F::DoStep, s), s == Compl, "{s}");
            assert_eq!(cs(F::ExitInitializationMode, s), s == Init, "{s}");
            assert_eq!(cs(F::SetupExperiment, s), s == Inst, "{s}");
            assert_eq!(cs(F::CancelStep, s), s == Prog, "{s}");
            // Set is legal exactly where a settability phase exists
            assert_eq!(cs(F::SetReal, s), cs_phase(s).is_some(), "{s}");
        }
        assert!(cs(F::Terminate, Fail), "fmpy terminates after Discard");
        assert!(!cs(F::Terminate, Err_));
        assert!(!cs(F::GetReal, Inst));
        assert!(cs(F::GetReal, Err_));
        assert!(cs(F::SetReal, Inst));
        assert!(!cs(F::SetReal, Fail));
        assert!(!cs(F::SetReal, Term));
        assert!(cs(F::SetFMUstate, Err_));
        assert!(cs(F::SetFMUstate, Fail));
        assert!(!cs(F::SetFMUstate, Prog));
        assert!(cs(F::Reset, Err_));
        assert!(!cs(F::Reset, Fat));
        assert!(cs(F::FreeInstance, Fat));
        assert!(cs(F::GetBooleanStatus, Fail));
        assert!(!cs(F::GetBooleanStatus, Init));
    }

    #[test]
    fn error_state_accepts_only_debugging_calls() {
        let allowed: Vec<F> = F::ALL.iter().copied().filter(|&f| cs(f, Err_)).collect();
        let expected = [
            F::SetDebugLogging,
            F::FreeInstance,
            F::Reset,
            F::GetReal,
            F::GetInteger,
            F::GetBoolean,
            F::GetString,
            F::GetFMUstate,
            F::SetFMUstate,
            F::FreeFMUstate,
            F::SerializedFMUstateSize,
            F::SerializeFMUstate,
            F::DeSerializeFMUstate,
            F::GetDirectionalDerivative,
            F::GetRealOutputDerivatives,
        ];
        assert_eq!(allowed, expected);
        let fatal: Vec<F> = F::ALL.iter().copied().filter(|&f| cs(f, Fat)).collect();
        assert_eq!(fatal, [F::FreeInstance]);
    }

    #[test]
    fn model_exchange_rows() {
        for s in ME_STATES {
            assert_eq!(me(F::NewDiscreteStates, s), s == Ev, "{s}");
            assert_eq!(me(F::EnterContinuousTimeMode, s), s == Ev, "{s}");
            assert_eq!(me(F::EnterEventMode, s), s == Ctm, "{s}");
            assert_eq!(me(F::CompletedIntegratorStep, s), s == Ctm, "{s}");
            assert_eq!(me(F::SetContinuousStates, s), s == Ctm, "{s}");
            assert_eq!(me(F::SetTime, s), s == Ev || s == Ctm, "{s}");
            assert_eq!(me(F::Terminate, s), s == Ev || s == Ctm, "{s}");
            assert!(!me(F::DoStep, s), "{s}");
            assert!(me(F::FreeInstance, s));
            assert_eq!(me(F::Reset, s), s != Fat, "{s}");
            assert_eq!(me(F::SetReal, s), me_phase(s).is_some(), "{s}");
        }
        assert!(!me(F::SetInteger, Ctm));
    }

    #[test]
    fn interfaces_split_the_functions() {
        // the 31 Co-Simulation functions, the 10 of Model Exchange only, the FMI 3.0 ones
        let cs_only = F::ALL
            .iter()
            .filter(|f| !f.fmi2().cs.is_empty() && f.fmi2().me.is_empty())
            .count();
        let me_only = F::ALL
            .iter()
            .filter(|f| f.fmi2().cs.is_empty() && !f.fmi2().me.is_empty())
            .count();
        let both = F::ALL
            .iter()
            .filter(|f| !f.fmi2().cs.is_empty() && !f.fmi2().me.is_empty())
            .count();
        assert_eq!((cs_only, me_only, both), (9, 10, 22));
    }
}
