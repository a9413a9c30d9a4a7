//! The FMI 3.0 face: the Co-Simulation and Model Exchange state tables of FMI 3.0 as one
//! declarative table over the core's operations ([`Function`]), the FMI 3.0 names of
//! functions, states, interfaces and arguments, and the settability phases.
//!
//! States: the core's states under their FMI 3.0 names — StepComplete is Step Mode,
//! StepFailed is Step Mode after a model stop that set `terminateSimulation` (where
//! FMI 2.0 has its Discard; only Get, FMU-state calls, Terminate and Reset are legal
//! there), Event Mode serves both
//! interfaces (Co-Simulation only with `eventModeUsed`). Configuration Mode (from
//! Instantiated, models with structural parameters: the network grid) sets the structural
//! parameters only; Reconfiguration Mode is refused (they are fixed).

use crate::fmi2::face::{Face, Version};
use crate::fmi2::layer::Interface;
use crate::fmi2::state::{Function, MachineState, Phase, States};

use MachineState::{
    ConfigurationMode as Cfg, ContinuousTimeMode as Ctm, Error as Err_, EventMode as Ev,
    Fatal as Fat, InitializationMode as Init, Instantiated as Inst, StepComplete as Step,
    StepFailed as Disc, Terminated as Term,
};

const NONE: States = States::of(&[]);
const CS_ALL_BUT_FATAL: States = States::of(&[Inst, Init, Ev, Step, Disc, Term, Err_]);
/// The calls of the FMU State Setable super state that are legal in Configuration Mode too.
const CS_ANY: States = States::of(&[Inst, Cfg, Init, Ev, Step, Disc, Term, Err_]);
const ME_ANY: States = States::of(&[Inst, Cfg, Init, Ev, Ctm, Term, Err_]);
const ME_ALL_BUT_FATAL: States = States::of(&[Inst, Init, Ev, Ctm, Term, Err_]);
/// Get: "for debugging" also after a Discard, in Terminated and in Error.
const CS_GET: States = States::of(&[Init, Ev, Step, Disc, Term, Err_]);
const ME_GET: States = States::of(&[Init, Ev, Ctm, Term, Err_]);
/// Clocks: Event Mode only; intervals and shifts: where FMI 3.0 lets them be read or set.
const EVENT: States = States::of(&[Ev]);
const INIT: States = States::of(&[Init]);
const INIT_EVENT: States = States::of(&[Init, Ev]);
const CS_UINT64_GET: States = States::of(&[Inst, Init, Ev, Step, Disc, Term, Err_]);
const ME_UINT64_GET: States = States::of(&[Inst, Init, Ev, Ctm, Term, Err_]);
/// Configuration Mode: only structural parameters (the core refuses the others).
const CS_SET: States = States::of(&[Inst, Cfg, Init, Ev, Step]);
/// Model Exchange: continuous-time inputs also in Continuous-Time Mode.
const ME_SET_FLOAT: States = States::of(&[Inst, Cfg, Init, Ev, Ctm]);
/// Set is a legal call in Continuous-Time Mode for every type: the core refuses the
/// variables that are not continuous inputs or states, naming them.
const ME_SET_DISCRETE: States = ME_SET_FLOAT;

/// One row: the FMI 3.0 C name of the operation, and where it is legal in Co-Simulation
/// and in Model Exchange (`NONE`: not a function of that interface; both `NONE`: an FMI 2.0
/// operation with no FMI 3.0 counterpart).
pub fn row(f: Function) -> (&'static str, States, States) {
    use Function as F;
    let both = |name, cs, me| (name, cs, me);
    match f {
        F::SetDebugLogging => both("fmi3SetDebugLogging", CS_ANY, ME_ANY),
        F::FreeInstance => both(
            "fmi3FreeInstance",
            States::of(&[Inst, Cfg, Init, Ev, Step, Disc, Term, Err_, Fat]),
            States::of(&[Inst, Cfg, Init, Ev, Ctm, Term, Err_, Fat]),
        ),
        // fmi3EnterInitializationMode carries the experiment (FMI 2.0's SetupExperiment)
        F::SetupExperiment | F::EnterInitializationMode => both(
            "fmi3EnterInitializationMode",
            States::of(&[Inst]),
            States::of(&[Inst]),
        ),
        F::ExitInitializationMode => both(
            "fmi3ExitInitializationMode",
            States::of(&[Init]),
            States::of(&[Init]),
        ),
        F::EnterEventMode => both(
            "fmi3EnterEventMode",
            States::of(&[Step]),
            States::of(&[Ctm]),
        ),
        F::Terminate => both(
            "fmi3Terminate",
            States::of(&[Ev, Step, Disc]),
            States::of(&[Ev, Ctm]),
        ),
        F::Reset => both("fmi3Reset", CS_ANY, ME_ANY),
        F::GetReal => both("fmi3GetFloat64", CS_GET, ME_GET),
        F::GetInteger => both("fmi3GetInt32", CS_GET, ME_GET),
        F::GetBoolean => both("fmi3GetBoolean", CS_GET, ME_GET),
        F::GetString => both("fmi3GetString", CS_GET, ME_GET),
        F::GetFloat32 => both("fmi3GetFloat32", CS_GET, ME_GET),
        F::GetInt8 => both("fmi3GetInt8", CS_GET, ME_GET),
        F::GetUInt8 => both("fmi3GetUInt8", CS_GET, ME_GET),
        F::GetInt16 => both("fmi3GetInt16", CS_GET, ME_GET),
        F::GetUInt16 => both("fmi3GetUInt16", CS_GET, ME_GET),
        F::GetUInt32 => both("fmi3GetUInt32", CS_GET, ME_GET),
        F::GetInt64 => both("fmi3GetInt64", CS_GET, ME_GET),
        // the structural parameters are UInt64: readable in Instantiated too (their start values)
        F::GetUInt64 => both("fmi3GetUInt64", CS_UINT64_GET, ME_UINT64_GET),
        F::GetBinary => both("fmi3GetBinary", CS_GET, ME_GET),
        F::GetClock => both("fmi3GetClock", EVENT, EVENT),
        F::SetReal => both("fmi3SetFloat64", CS_SET, ME_SET_FLOAT),
        F::SetFloat32 => both("fmi3SetFloat32", CS_SET, ME_SET_FLOAT),
        F::SetInteger => both("fmi3SetInt32", CS_SET, ME_SET_DISCRETE),
        F::SetBoolean => both("fmi3SetBoolean", CS_SET, ME_SET_DISCRETE),
        F::SetString => both("fmi3SetString", CS_SET, ME_SET_DISCRETE),
        F::SetInt8 => both("fmi3SetInt8", CS_SET, ME_SET_DISCRETE),
        F::SetUInt8 => both("fmi3SetUInt8", CS_SET, ME_SET_DISCRETE),
        F::SetInt16 => both("fmi3SetInt16", CS_SET, ME_SET_DISCRETE),
        F::SetUInt16 => both("fmi3SetUInt16", CS_SET, ME_SET_DISCRETE),
        F::SetUInt32 => both("fmi3SetUInt32", CS_SET, ME_SET_DISCRETE),
        F::SetInt64 => both("fmi3SetInt64", CS_SET, ME_SET_DISCRETE),
        F::SetUInt64 => both("fmi3SetUInt64", CS_SET, ME_SET_DISCRETE),
        F::SetBinary => both("fmi3SetBinary", CS_SET, ME_SET_DISCRETE),
        F::SetClock => both("fmi3SetClock", EVENT, EVENT),
        F::GetFMUstate => both("fmi3GetFMUState", CS_ANY, ME_ANY),
        F::SetFMUstate => both("fmi3SetFMUState", CS_ANY, ME_ANY),
        F::FreeFMUstate => both("fmi3FreeFMUState", CS_ANY, ME_ANY),
        F::SerializedFMUstateSize => both("fmi3SerializedFMUStateSize", CS_ANY, ME_ANY),
        F::SerializeFMUstate => both("fmi3SerializeFMUState", CS_ANY, ME_ANY),
        F::DeSerializeFMUstate => both("fmi3DeserializeFMUState", CS_ANY, ME_ANY),
        // Initialization Mode is in the rows; the core refuses it with its reason
        F::GetDirectionalDerivative => both("fmi3GetDirectionalDerivative", CS_GET, ME_GET),
        F::GetAdjointDerivative => both("fmi3GetAdjointDerivative", CS_GET, ME_GET),
        F::GetRealOutputDerivatives => both(
            "fmi3GetOutputDerivatives",
            States::of(&[Step, Disc, Term, Err_]),
            NONE,
        ),
        F::DoStep => both("fmi3DoStep", States::of(&[Step]), NONE),
        F::EnterStepMode => both("fmi3EnterStepMode", States::of(&[Ev]), NONE),
        F::NewDiscreteStates => both(
            "fmi3UpdateDiscreteStates",
            States::of(&[Ev]),
            States::of(&[Ev]),
        ),
        F::EnterContinuousTimeMode => both("fmi3EnterContinuousTimeMode", NONE, States::of(&[Ev])),
        F::CompletedIntegratorStep => both("fmi3CompletedIntegratorStep", NONE, States::of(&[Ctm])),
        F::SetTime => both("fmi3SetTime", NONE, States::of(&[Ev, Ctm])),
        F::SetContinuousStates => both("fmi3SetContinuousStates", NONE, States::of(&[Ctm])),
        F::GetDerivatives => both("fmi3GetContinuousStateDerivatives", NONE, ME_GET),
        F::GetEventIndicators => both("fmi3GetEventIndicators", NONE, ME_GET),
        F::GetContinuousStates => both("fmi3GetContinuousStates", NONE, ME_GET),
        F::GetNominalsOfContinuousStates => {
            both("fmi3GetNominalsOfContinuousStates", NONE, ME_ALL_BUT_FATAL)
        }
        F::GetNumberOfContinuousStates => {
            both("fmi3GetNumberOfContinuousStates", NONE, ME_ALL_BUT_FATAL)
        }
        F::GetNumberOfEventIndicators => {
            both("fmi3GetNumberOfEventIndicators", NONE, ME_ALL_BUT_FATAL)
        }
        // from Instantiated: Configuration Mode (models with structural parameters; the
        // others are refused with that reason); from Event/Step Mode: Reconfiguration Mode,
        // refused with its reason (the structural parameters are fixed)
        F::EnterConfigurationMode => both(
            "fmi3EnterConfigurationMode",
            States::of(&[Inst, Ev, Step]),
            States::of(&[Inst, Ev]),
        ),
        F::ExitConfigurationMode => both(
            "fmi3ExitConfigurationMode",
            States::of(&[Cfg]),
            States::of(&[Cfg]),
        ),
        F::GetNumberOfVariableDependencies => both(
            "fmi3GetNumberOfVariableDependencies",
            CS_ALL_BUT_FATAL,
            ME_ALL_BUT_FATAL,
        ),
        F::GetVariableDependencies => both(
            "fmi3GetVariableDependencies",
            CS_ALL_BUT_FATAL,
            ME_ALL_BUT_FATAL,
        ),
        F::EvaluateDiscreteStates => both(
            "fmi3EvaluateDiscreteStates",
            CS_ALL_BUT_FATAL,
            ME_ALL_BUT_FATAL,
        ),
        F::ActivateModelPartition => both("fmi3ActivateModelPartition", NONE, NONE),
        F::GetIntervalDecimal => both("fmi3GetIntervalDecimal", INIT_EVENT, INIT_EVENT),
        F::GetIntervalFraction => both("fmi3GetIntervalFraction", INIT_EVENT, INIT_EVENT),
        F::GetShiftDecimal => both("fmi3GetShiftDecimal", INIT, INIT),
        F::GetShiftFraction => both("fmi3GetShiftFraction", INIT, INIT),
        F::SetIntervalDecimal => both("fmi3SetIntervalDecimal", INIT, INIT),
        F::SetIntervalFraction => both("fmi3SetIntervalFraction", INIT, INIT),
        F::SetShiftDecimal => both("fmi3SetShiftDecimal", INIT, INIT),
        F::SetShiftFraction => both("fmi3SetShiftFraction", INIT, INIT),
        // FMI 2.0 only
        F::SetRealInputDerivatives
        | F::CancelStep
        | F::GetStatus
        | F::GetRealStatus
        | F::GetIntegerStatus
        | F::GetBooleanStatus
        | F::GetStringStatus => ("(not an FMI 3.0 function)", NONE, NONE),
    }
}

fn allowed(i: Interface, f: Function, s: MachineState) -> bool {
    let (_, cs, me) = row(f);
    match i {
        Interface::CoSimulation => cs.contains(s),
        Interface::ModelExchange => me.contains(s),
    }
}

fn of_interface(i: Interface, f: Function) -> bool {
    let (_, cs, me) = row(f);
    match i {
        Interface::CoSimulation => cs != NONE,
        Interface::ModelExchange => me != NONE,
    }
}

fn phase(i: Interface, s: MachineState) -> Option<Phase> {
    match (i, s) {
        (_, Inst) => Some(Phase::Instantiated),
        (_, Init) => Some(Phase::InitializationMode),
        // Event Mode takes the Step Mode rule (inputs and tunable parameters)
        (_, Ev) | (Interface::CoSimulation, Step) => Some(Phase::StepComplete),
        (Interface::ModelExchange, Ctm) => Some(Phase::ContinuousTimeMode),
        _ => None,
    }
}

fn state_name(s: MachineState) -> &'static str {
    match s {
        Step => "StepMode",
        Disc => "StepMode after terminateSimulation",
        s => s.name(),
    }
}

fn interface_name(i: Interface) -> &'static str {
    match i {
        Interface::CoSimulation => "fmi3CoSimulation",
        Interface::ModelExchange => "fmi3ModelExchange",
    }
}

fn arg(a: &'static str) -> &'static str {
    match a {
        "nx" => "nContinuousStates",
        "ni" => "nEventIndicators",
        "vKnown_ref" => "knowns",
        "vUnknown_ref" => "unknowns",
        "dvKnown" => "seed",
        "dvUnknown" => "sensitivity",
        "FMUstate" => "FMUState",
        a => a,
    }
}

/// The states of each interface (a restored FMU state must be in one of them).
pub const CS_STATES: [MachineState; 9] = [Inst, Cfg, Init, Ev, Step, Disc, Term, Err_, Fat];
pub const ME_STATES: [MachineState; 8] = [Inst, Cfg, Init, Ev, Ctm, Term, Err_, Fat];

fn states(i: Interface) -> &'static [MachineState] {
    match i {
        Interface::CoSimulation => &CS_STATES,
        Interface::ModelExchange => &ME_STATES,
    }
}

/// The FMI 3.0 face.
pub static FMI3: Face = Face {
    version: Version::Fmi3,
    name: |f| row(f).0,
    allowed,
    of_interface,
    phase,
    state_name,
    interface_name,
    arg,
    states,
};

#[cfg(test)]
mod tests {
    use super::*;
    use Function as F;

    #[test]
    fn the_standards_rows() {
        let cs = |f: Function, s| allowed(Interface::CoSimulation, f, s);
        let me = |f: Function, s| allowed(Interface::ModelExchange, f, s);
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
        }
        for s in ME_STATES {
            assert_eq!(me(F::EnterContinuousTimeMode, s), s == Ev, "{s}");
            assert_eq!(me(F::CompletedIntegratorStep, s), s == Ctm, "{s}");
            assert_eq!(me(F::SetTime, s), s == Ev || s == Ctm, "{s}");
            assert_eq!(me(F::Terminate, s), s == Ev || s == Ctm, "{s}");
            assert!(!me(F::DoStep, s));
            assert_eq!(
                me(F::SetReal, s),
                phase(Interface::ModelExchange, s).is_some() || s == Cfg,
                "{s}"
            );
        }
        assert_eq!(row(F::GetReal).0, "fmi3GetFloat64");
        assert_eq!(row(F::DeSerializeFMUstate).0, "fmi3DeserializeFMUState");
        assert_eq!(
            row(F::GetDerivatives).0,
            "fmi3GetContinuousStateDerivatives"
        );
        assert_eq!(state_name(Step), "StepMode");
    }

    #[test]
    fn every_exported_function_has_its_row() {
        // each FMI 3.0 export but the three that take no instance names one operation
        let named: std::collections::BTreeSet<&str> =
            ALL_FUNCTIONS.iter().map(|&f| row(f).0).collect();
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

    /// Every operation of the core.
    const ALL_FUNCTIONS: [Function; 79] = {
        use Function::*;
        [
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
        ]
    };
}
