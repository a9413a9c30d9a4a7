//! The FMI 2.0 Co-Simulation state machine (checklist section 2) as one declarative table:
//! for every instance function, the set of states in which it may be called.
//!
//! Which *variables* a Set may touch in a legal state is decided separately, per variable,
//! by [`settable`] (rules 1-3, from the variable's causality, variability and initial).
//! Both are FMI 2.0 Co-Simulation rules: a Model Exchange or FMI 3.0 face brings its own
//! table and phases, the model layer knows none of them.

use serde::{Deserialize, Serialize};
use servo_model::variables::{effective_initial, Causality, Initial, VarMeta, Variability};
use std::fmt;

/// The state of one instance (checklist section 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// Only with asynchronous `fmi2DoStep` (not offered): never entered.
    StepInProgress,
    StepFailed,
    /// Only after `fmi2CancelStep` (not offered): never entered.
    StepCanceled,
    Terminated,
    Error,
    Fatal,
    /// Model Exchange only ([`super::me_state`]).
    EventMode,
    /// Model Exchange only ([`super::me_state`]).
    ContinuousTimeMode,
    /// FMI 3.0 only: structural parameters may be set ([`crate::fmi3::state`]).
    ConfigurationMode,
}

impl MachineState {
    pub const ALL: [MachineState; 9] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepInProgress,
        MachineState::StepFailed,
        MachineState::StepCanceled,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];

    const fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// The settability phase (rules 1-3) of this state, if Set calls are legal in it.
    pub fn phase(self) -> Option<Phase> {
        match self {
            MachineState::Instantiated => Some(Phase::Instantiated),
            MachineState::InitializationMode => Some(Phase::InitializationMode),
            MachineState::StepComplete => Some(Phase::StepComplete),
            _ => None,
        }
    }

    /// Whether a snapshot may put an instance into this state (the asynchronous states and
    /// Fatal can never be restored).
    pub fn restorable(self) -> bool {
        !matches!(
            self,
            MachineState::StepInProgress | MachineState::StepCanceled | MachineState::Fatal
        )
    }
}

impl MachineState {
    /// The FMI 2.0 name of the state.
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
}

/// Every FMI 2.0 CS function that takes an instance (`fmi2GetTypesPlatform`,
/// `fmi2GetVersion` and `fmi2Instantiate` take none).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    // Model Exchange only (their rows are in `super::me_state::ME_STATE_TABLE`; in
    // Co-Simulation they are legal in no state)
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    // FMI 3.0 only (rows in `crate::fmi3::state`; in FMI 2.0 legal in no state)
    EnterConfigurationMode,
    ExitConfigurationMode,
    EnterStepMode,
    GetAdjointDerivative,
    GetNumberOfContinuousStates,
    GetNumberOfEventIndicators,
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    EvaluateDiscreteStates,
    ActivateModelPartition,
    GetFloat32,
    GetInt8,
    GetUInt8,
    GetInt16,
    GetUInt16,
    GetUInt32,
    GetInt64,
    GetUInt64,
    GetBinary,
    GetClock,
    SetFloat32,
    SetInt8,
    SetUInt8,
    SetInt16,
    SetUInt16,
    SetUInt32,
    SetInt64,
    SetUInt64,
    SetBinary,
    SetClock,
    GetIntervalDecimal,
    GetIntervalFraction,
    GetShiftDecimal,
    GetShiftFraction,
    SetIntervalDecimal,
    SetIntervalFraction,
    SetShiftDecimal,
    SetShiftFraction,
}

/// One row of the state table.
#[derive(Debug, Clone, Copy)]
pub struct Rule {
    pub function: Function,
    /// The exported C name.
    pub name: &'static str,
    pub allowed: States,
}

use MachineState::{
    Error as Err_, InitializationMode as Init, Instantiated as Inst, StepCanceled as Canc,
    StepComplete as Compl, StepFailed as Fail, StepInProgress as Prog, Terminated as Term,
};

/// States in which values may be read. StepFailed, StepCanceled and Error: "for debugging
/// only" (the values are those of the last consistent point).
const GET: States = States::of(&[Init, Compl, Fail, Canc, Term, Err_]);
/// Set: rule 1 in Instantiated, 2 in InitializationMode, 3 in StepComplete.
const SET: States = States::of(&[Inst, Init, Compl]);
/// FMU state functions: everywhere except while a step is in progress (and Fatal).
const FMU_STATE: States = States::of(&[Inst, Init, Compl, Fail, Canc, Term, Err_]);
const STATUS: States = States::of(&[Compl, Prog, Fail, Term]);
const ALL_BUT_FATAL: States = States::of(&[Inst, Init, Compl, Prog, Fail, Canc, Term, Err_]);

macro_rules! rule {
    ($f:ident, $allowed:expr) => {
        Rule {
            function: Function::$f,
            name: concat!("fmi2", stringify!($f)),
            allowed: $allowed,
        }
    };
}
/// One row of a state table (the CS table here, the ME table in `me_state`).
pub(super) use rule;

/// THE state table (checklist section 2). Row `i` describes `Function` number `i`.
pub const STATE_TABLE: [Rule; 31] = [
    rule!(SetDebugLogging, ALL_BUT_FATAL),
    // FreeInstance is also accepted in Fatal: it is the only way to release the memory.
    rule!(
        FreeInstance,
        States::of(&[
            Inst,
            Init,
            Compl,
            Fail,
            Canc,
            Term,
            Err_,
            MachineState::Fatal
        ])
    ),
    rule!(SetupExperiment, States::of(&[Inst])),
    rule!(EnterInitializationMode, States::of(&[Inst])),
    rule!(ExitInitializationMode, States::of(&[Init])),
    rule!(Terminate, States::of(&[Compl, Fail])),
    rule!(
        Reset,
        States::of(&[Inst, Init, Compl, Fail, Canc, Term, Err_])
    ),
    rule!(GetReal, GET),
    rule!(GetInteger, GET),
    rule!(GetBoolean, GET),
    rule!(GetString, GET),
    rule!(SetReal, SET),
    rule!(SetInteger, SET),
    rule!(SetBoolean, SET),
    rule!(SetString, SET),
    rule!(GetFMUstate, FMU_STATE),
    rule!(SetFMUstate, FMU_STATE),
    rule!(FreeFMUstate, FMU_STATE),
    rule!(SerializedFMUstateSize, FMU_STATE),
    rule!(SerializeFMUstate, FMU_STATE),
    rule!(DeSerializeFMUstate, FMU_STATE),
    rule!(
        GetDirectionalDerivative,
        States::of(&[Init, Compl, Fail, Canc, Term, Err_])
    ),
    rule!(SetRealInputDerivatives, States::of(&[Inst, Init, Compl])),
    rule!(
        GetRealOutputDerivatives,
        States::of(&[Compl, Fail, Canc, Term, Err_])
    ),
    rule!(DoStep, States::of(&[Compl])),
    rule!(CancelStep, States::of(&[Prog])),
    rule!(GetStatus, STATUS),
    rule!(GetRealStatus, STATUS),
    rule!(GetIntegerStatus, STATUS),
    rule!(GetBooleanStatus, STATUS),
    rule!(GetStringStatus, STATUS),
];

impl Function {
    /// The Co-Simulation row (`None` for the Model Exchange functions).
    pub fn cs_rule(self) -> Option<&'static Rule> {
        STATE_TABLE.get(self as usize)
    }
    /// The Model Exchange row.
    pub fn me_rule(self) -> &'static Rule {
        super::me_state::me_rule(self)
    }
    /// The exported C name, e.g. `"fmi2DoStep"`.
    pub fn name(self) -> &'static str {
        self.cs_rule().unwrap_or_else(|| self.me_rule()).name
    }
    /// Legal in Co-Simulation state `s`.
    pub fn allowed_in(self, s: MachineState) -> bool {
        self.cs_rule().is_some_and(|r| r.allowed.contains(s))
    }
}

impl fmt::Display for Function {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The states in which Set calls are legal, as the settability rules name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    /// Co-Simulation StepComplete, and Model Exchange EventMode (the same rule).
    StepComplete,
    /// Model Exchange ContinuousTimeMode: only continuous inputs.
    ContinuousTimeMode,
}

/// FMI 2.0 CS settability (checklist section 2, rules 1-3), derived from the variable's
/// causality, variability and initial.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_rows_are_in_enum_order() {
        for (i, r) in STATE_TABLE.iter().enumerate() {
            assert_eq!(r.function as usize, i, "row {i} is {:?}", r.function);
            assert_eq!(r.name, format!("fmi2{:?}", r.function));
        }
        assert_eq!(Function::DoStep.name(), "fmi2DoStep");
        assert_eq!(
            Function::DeSerializeFMUstate.name(),
            "fmi2DeSerializeFMUstate"
        );
    }

    #[test]
    fn checklist_rows() {
        use Function as F;
        // DoStep only in StepComplete.
        for s in MachineState::ALL {
            assert_eq!(F::DoStep.allowed_in(s), s == Compl, "{s}");
            assert_eq!(F::ExitInitializationMode.allowed_in(s), s == Init, "{s}");
            assert_eq!(F::SetupExperiment.allowed_in(s), s == Inst, "{s}");
            assert_eq!(F::CancelStep.allowed_in(s), s == Prog, "{s}");
        }
        assert!(
            F::Terminate.allowed_in(Fail),
            "fmpy terminates after Discard"
        );
        assert!(!F::Terminate.allowed_in(Err_));
        assert!(!F::GetReal.allowed_in(Inst));
        assert!(F::GetReal.allowed_in(Err_));
        assert!(F::SetReal.allowed_in(Inst));
        assert!(!F::SetReal.allowed_in(Fail));
        assert!(!F::SetReal.allowed_in(Term));
        assert!(F::SetFMUstate.allowed_in(Err_));
        assert!(F::SetFMUstate.allowed_in(Fail));
        assert!(!F::SetFMUstate.allowed_in(Prog));
        assert!(F::Reset.allowed_in(Err_));
        assert!(!F::Reset.allowed_in(MachineState::Fatal));
        assert!(F::FreeInstance.allowed_in(MachineState::Fatal));
        assert!(F::GetBooleanStatus.allowed_in(Fail));
        assert!(!F::GetBooleanStatus.allowed_in(Init));
    }

    #[test]
    fn error_state_accepts_only_debugging_calls() {
        use Function as F;
        let allowed: Vec<Function> = STATE_TABLE
            .iter()
            .filter(|r| r.allowed.contains(Err_))
            .map(|r| r.function)
            .collect();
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
    }

    #[test]
    fn fatal_accepts_only_free() {
        let allowed: Vec<Function> = STATE_TABLE
            .iter()
            .filter(|r| r.allowed.contains(MachineState::Fatal))
            .map(|r| r.function)
            .collect();
        assert_eq!(allowed, [Function::FreeInstance]);
    }

    #[test]
    fn phases() {
        assert_eq!(Inst.phase(), Some(Phase::Instantiated));
        assert_eq!(Init.phase(), Some(Phase::InitializationMode));
        assert_eq!(Compl.phase(), Some(Phase::StepComplete));
        assert_eq!(Term.phase(), None);
        for s in MachineState::ALL {
            // Set is legal exactly where a settability phase exists.
            assert_eq!(Function::SetReal.allowed_in(s), s.phase().is_some(), "{s}");
        }
    }
}
