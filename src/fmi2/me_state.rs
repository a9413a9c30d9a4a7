//! The FMI 2.0 Model Exchange state machine as one declarative table, the counterpart of
//! [`super::state::STATE_TABLE`]: for every instance function the Model Exchange states in
//! which it may be called. Co-Simulation-only functions (`fmi2DoStep`, the status queries,
//! input/output derivatives) are legal in no Model Exchange state.
//!
//! States (FMI 2.0 section 3.2.3): Instantiated -> InitializationMode -> EventMode <->
//! ContinuousTimeMode -> Terminated, plus Error and Fatal. Settability of variables per
//! state: [`me_phase`] (Instantiated and InitializationMode as in Co-Simulation; EventMode:
//! inputs and tunable parameters; ContinuousTimeMode: continuous inputs only).

use super::state::{Function, MachineState, Phase, Rule, States};

use MachineState::{
    ContinuousTimeMode as Ctm, Error as Err_, EventMode as Ev, Fatal as Fat,
    InitializationMode as Init, Instantiated as Inst, Terminated as Term,
};

const NONE: States = States::of(&[]);
const ALL_BUT_FATAL: States = States::of(&[Inst, Init, Ev, Ctm, Term, Err_]);
/// Reading values: "for debugging" also in Error.
const GET: States = States::of(&[Init, Ev, Ctm, Term, Err_]);
/// Discrete (Integer, Boolean, String) values change only at events.
const SET_DISCRETE: States = States::of(&[Inst, Init, Ev]);

use super::state::rule;

/// THE Model Exchange state table. Row `i` describes `Function` number `i`.
pub const ME_STATE_TABLE: [Rule; 41] = [
    rule!(SetDebugLogging, ALL_BUT_FATAL),
    rule!(
        FreeInstance,
        States::of(&[Inst, Init, Ev, Ctm, Term, Err_, Fat])
    ),
    rule!(SetupExperiment, States::of(&[Inst])),
    rule!(EnterInitializationMode, States::of(&[Inst])),
    rule!(ExitInitializationMode, States::of(&[Init])),
    rule!(Terminate, States::of(&[Ev, Ctm])),
    rule!(Reset, ALL_BUT_FATAL),
    rule!(GetReal, GET),
    rule!(GetInteger, GET),
    rule!(GetBoolean, GET),
    rule!(GetString, GET),
    rule!(SetReal, States::of(&[Inst, Init, Ev, Ctm])),
    rule!(SetInteger, SET_DISCRETE),
    rule!(SetBoolean, SET_DISCRETE),
    rule!(SetString, SET_DISCRETE),
    rule!(GetFMUstate, ALL_BUT_FATAL),
    rule!(SetFMUstate, ALL_BUT_FATAL),
    rule!(FreeFMUstate, ALL_BUT_FATAL),
    rule!(SerializedFMUstateSize, ALL_BUT_FATAL),
    rule!(SerializeFMUstate, ALL_BUT_FATAL),
    rule!(DeSerializeFMUstate, ALL_BUT_FATAL),
    rule!(GetDirectionalDerivative, GET),
    // Co-Simulation only
    rule!(SetRealInputDerivatives, NONE),
    rule!(GetRealOutputDerivatives, NONE),
    rule!(DoStep, NONE),
    rule!(CancelStep, NONE),
    rule!(GetStatus, NONE),
    rule!(GetRealStatus, NONE),
    rule!(GetIntegerStatus, NONE),
    rule!(GetBooleanStatus, NONE),
    rule!(GetStringStatus, NONE),
    // Model Exchange
    rule!(EnterEventMode, States::of(&[Ctm])),
    rule!(NewDiscreteStates, States::of(&[Ev])),
    rule!(EnterContinuousTimeMode, States::of(&[Ev])),
    rule!(CompletedIntegratorStep, States::of(&[Ctm])),
    rule!(SetTime, States::of(&[Ev, Ctm])),
    rule!(SetContinuousStates, States::of(&[Ctm])),
    rule!(GetDerivatives, GET),
    rule!(GetEventIndicators, GET),
    rule!(GetContinuousStates, GET),
    rule!(
        GetNominalsOfContinuousStates,
        States::of(&[Inst, Init, Ev, Ctm, Term, Err_])
    ),
];

/// The Model Exchange row of `f`.
/// The row of an FMI 3.0-only operation: legal in no FMI 2.0 state.
static NOT_FMI2: Rule = Rule {
    function: Function::EnterStepMode,
    name: "(not an FMI 2.0 function)",
    allowed: NONE,
};

pub fn me_rule(f: Function) -> &'static Rule {
    ME_STATE_TABLE.get(f as usize).unwrap_or(&NOT_FMI2)
}

/// Whether `f` is a function of the Model Exchange interface at all.
pub fn is_me_function(f: Function) -> bool {
    me_rule(f).allowed != NONE
}

/// Whether `f` is a function of the Co-Simulation interface at all.
pub fn is_cs_function(f: Function) -> bool {
    f.cs_rule().is_some()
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

/// Every Model Exchange state.
pub const ME_STATES: [MachineState; 7] = [Inst, Init, Ev, Ctm, Term, Err_, Fat];

#[cfg(test)]
mod tests {
    use super::*;
    use Function as F;

    #[test]
    fn rows_are_in_enum_order_and_named() {
        for (i, r) in ME_STATE_TABLE.iter().enumerate() {
            assert_eq!(r.function as usize, i, "row {i} is {:?}", r.function);
            assert_eq!(r.name, format!("fmi2{:?}", r.function));
            assert_eq!(r.function.name(), r.name);
        }
        assert_eq!(F::GetDerivatives.name(), "fmi2GetDerivatives");
        assert_eq!(F::DoStep.name(), "fmi2DoStep");
    }

    #[test]
    fn the_standards_rows() {
        for s in ME_STATES {
            let a = |f: Function| me_rule(f).allowed.contains(s);
            assert_eq!(a(F::NewDiscreteStates), s == Ev, "{s}");
            assert_eq!(a(F::EnterContinuousTimeMode), s == Ev, "{s}");
            assert_eq!(a(F::EnterEventMode), s == Ctm, "{s}");
            assert_eq!(a(F::CompletedIntegratorStep), s == Ctm, "{s}");
            assert_eq!(a(F::SetContinuousStates), s == Ctm, "{s}");
            assert_eq!(a(F::SetTime), s == Ev || s == Ctm, "{s}");
            assert_eq!(a(F::Terminate), s == Ev || s == Ctm, "{s}");
            assert!(!a(F::DoStep), "{s}");
            assert!(a(F::FreeInstance));
            assert_eq!(a(F::Reset), s != Fat, "{s}");
            // Set is legal exactly where a settability phase exists
            assert_eq!(a(F::SetReal), me_phase(s).is_some(), "{s}");
        }
        assert!(!me_rule(F::SetInteger).allowed.contains(Ctm));
    }

    #[test]
    fn interfaces_split_the_functions() {
        for r in ME_STATE_TABLE.iter() {
            let f = r.function;
            assert!(is_me_function(f) || is_cs_function(f), "{f}");
            // only the 10 ME functions are missing from Co-Simulation
            assert_eq!(!is_cs_function(f), (f as usize) >= 31, "{f}");
        }
        let me_only = ME_STATE_TABLE
            .iter()
            .filter(|r| !is_cs_function(r.function))
            .count();
        assert_eq!(me_only, 10);
        for s in super::super::state::MachineState::ALL {
            for f in [F::GetDerivatives, F::SetTime, F::EnterEventMode] {
                assert!(!f.allowed_in(s), "{f} is not a Co-Simulation function");
            }
        }
    }
}
