//! THE operation table of the FMI layer: every operation of the core on an instance, with,
//! per FMI version, its exported C name and the states in which it is legal in
//! Co-Simulation and in Model Exchange. The [`Function`] enum, its list
//! ([`Function::ALL`]) and the per-version rows ([`Function::fmi2`], [`Function::fmi3`])
//! are generated from this one table; the core knows only the enum, each face reads its
//! own column ([`crate::fmi2::face`], [`crate::fmi3::face`]).
//!
//! A mask of `NONE` means "not a function of that interface" (the message says so); an
//! operation with both masks `NONE` under a version has no function of that version.
//!
//! Sources: FMI 2.0.4 sections 4.2.4 (the Co-Simulation state machine; the checklist's
//! section 2) and 3.2.3 (Model Exchange); FMI 3.0.2 section 2.3 (common states: 2.3.1 FMU
//! State Settable, 2.3.2 Instantiated, 2.3.3 Initialization Mode, 2.3.4 Initialized,
//! 2.3.5 Event Mode, 2.3.6 Configuration Mode, 2.3.7 Reconfiguration Mode, 2.3.8
//! Terminated), 3.2.1 (Continuous-Time Mode) and 4.2.1 (Step Mode). Each FMI 3.0 mask below
//! names the sections whose "Allowed Function Calls" (or table of "Functions Influencing
//! Equations") list the function.
//!
//! Readings taken where the 3.0.2 text leaves room (also in the report of this change):
//! - The core's state Error is FMI 3.0's Terminated entered by an `fmi3Error` (2.3.1: "If
//!   any function called in super state FMU State Settable returns fmi3Error, the FMU
//!   enters state Terminated"): Error has the rows of Terminated (Get "for debugging"),
//!   and the FMU-state functions and Reset, which restore a usable instance.
//! - Get in Instantiated: the table of 2.3.2 lists `fmi3Get{VariableType}` ("Get variable
//!   start values as defined in modelDescription.xml") although its list of allowed calls
//!   does not; the table is taken (the Reference FMUs do the same).
//! - Get in Configuration Mode: 2.3.6 lists only Set and fmi3ExitConfigurationMode. Taken:
//!   every Get is legal there too (the start values of 2.3.2, and the structural parameters
//!   as just set, so that an importer can read back what it set; the Reference FMUs allow
//!   it). Arrays keep their size until fmi3ExitConfigurationMode (2.3.6: "Resize arrays
//!   with dimensions that just changed" is its action).
//! - Event Mode Set of "continuous-time states with reinit = false" (2.3.5): none of the
//!   models' states declares `reinit`, so every state qualifies (default false), in both
//!   interfaces (2.3.5 is a common state).
//! - `fmi3GetNumberOfVariableDependencies` / `fmi3GetVariableDependencies` (2.2.10) are
//!   listed in no state: legal in every state but Configuration Mode and Fatal, as before.
//! - StepFailed is Step Mode after a model stop reported with `terminateSimulation`: the
//!   rows of Step Mode but no fmi3DoStep, fmi3EnterEventMode or Set (the FMU does not
//!   continue).
#![forbid(unsafe_code)]

use crate::fmi_core::state::{MachineState, States};

use MachineState::{
    ConfigurationMode as Cfg, ContinuousTimeMode as Ctm, Error as Err_, EventMode as Ev,
    Fatal as Fat, InitializationMode as Init, Instantiated as Inst, StepCanceled as Canc,
    StepComplete as Compl, StepFailed as Fail, StepInProgress as Prog, Terminated as Term,
};

/// One version's row of an operation: its exported C name and where it is legal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Row {
    pub name: &'static str,
    /// Co-Simulation states (`NONE`: not a Co-Simulation function).
    pub cs: States,
    /// Model Exchange states (`NONE`: not a Model Exchange function).
    pub me: States,
}

const NONE: States = States::NONE;

// ----- FMI 2.0 Co-Simulation (2.0.4 section 4.2.4) ----------------------------------------
const C2_ALL_BUT_FATAL: States = States::of(&[Inst, Init, Compl, Prog, Fail, Canc, Term, Err_]);
/// FreeInstance is also accepted in Fatal: it is the only way to release the memory.
const C2_FREE: States = States::of(&[Inst, Init, Compl, Fail, Canc, Term, Err_, Fat]);
/// Reset and the FMU-state functions: everywhere except while a step is in progress (and
/// Fatal).
const C2_ANY: States = States::of(&[Inst, Init, Compl, Fail, Canc, Term, Err_]);
/// Get: StepFailed, StepCanceled and Error "for debugging only".
const C2_GET: States = States::of(&[Init, Compl, Fail, Canc, Term, Err_]);
/// Set: rule 1 in Instantiated, 2 in InitializationMode, 3 in StepComplete.
const C2_SET: States = States::of(&[Inst, Init, Compl]);
const C2_OUTPUT_DER: States = States::of(&[Compl, Fail, Canc, Term, Err_]);
const C2_TERMINATE: States = States::of(&[Compl, Fail]);
const C2_CANCEL: States = States::of(&[Prog]);
const C2_STATUS: States = States::of(&[Compl, Prog, Fail, Term]);

// ----- FMI 2.0 Model Exchange (2.0.4 section 3.2.3) ---------------------------------------
const M2_TERMINATE: States = States::of(&[Ev, Ctm]);
const M2_ALL_BUT_FATAL: States = States::of(&[Inst, Init, Ev, Ctm, Term, Err_]);
const M2_FREE: States = States::of(&[Inst, Init, Ev, Ctm, Term, Err_, Fat]);
/// Reading values: "for debugging" also in Error.
const M2_GET: States = States::of(&[Init, Ev, Ctm, Term, Err_]);
const M2_SET_REAL: States = States::of(&[Inst, Init, Ev, Ctm]);
/// Discrete (Integer, Boolean, String) values change only at events.
const M2_SET_DISCRETE: States = States::of(&[Inst, Init, Ev]);

// ----- FMI 3.0 Co-Simulation (3.0.2 sections 2.3 and 4.2.1) -------------------------------
/// 2.3.1 FMU State Settable: every state of the super state (and Error, see above).
const C3_ANY: States = States::of(&[Inst, Cfg, Init, Ev, Compl, Fail, Term, Err_]);
const C3_FREE: States = States::of(&[Inst, Cfg, Init, Ev, Compl, Fail, Term, Err_, Fat]);
/// Get: 2.3.2 (start values), Configuration Mode (reading above), 2.3.3, 2.3.5, 4.2.1,
/// 2.3.8 (and Error = Terminated).
const C3_GET: States = States::of(&[Inst, Cfg, Init, Ev, Compl, Fail, Term, Err_]);
/// Set: 2.3.2, 2.3.6 (structural parameters only: the core's rule), 2.3.3, 2.3.5, 4.2.1.
const C3_SET: States = States::of(&[Inst, Cfg, Init, Ev, Compl]);
/// Directional and adjoint derivatives: 2.3.3, 2.3.5, 4.2.1, 2.3.8.
const C3_DERIVATIVES: States = States::of(&[Init, Ev, Compl, Fail, Term, Err_]);
/// fmi3GetOutputDerivatives: 4.2.1, 2.3.8.
const C3_OUTPUT_DER: States = States::of(&[Compl, Fail, Term, Err_]);
/// fmi3Terminate: 2.3.4 Initialized (Event Mode and Step Mode).
const C3_TERMINATE: States = States::of(&[Ev, Compl, Fail]);
/// fmi3EnterConfigurationMode: 2.3.2 (into Configuration Mode), 2.3.5 and 4.2.1 (into
/// Reconfiguration Mode, which the core refuses with its reason).
const C3_ENTER_CFG: States = States::of(&[Inst, Ev, Compl]);
/// Variable dependencies (2.2.10, no state named).
const C3_DEPENDENCIES: States = States::of(&[Inst, Init, Ev, Compl, Fail, Term, Err_]);

// ----- FMI 3.0 Model Exchange (3.0.2 sections 2.3 and 3.2.1) ------------------------------
const M3_ANY: States = States::of(&[Inst, Cfg, Init, Ev, Ctm, Term, Err_]);
const M3_FREE: States = States::of(&[Inst, Cfg, Init, Ev, Ctm, Term, Err_, Fat]);
/// Get: 2.3.2, Configuration Mode (reading above), 2.3.3, 2.3.5, 3.2.1, 2.3.8.
const M3_GET: States = States::of(&[Inst, Cfg, Init, Ev, Ctm, Term, Err_]);
/// Set: 2.3.2, 2.3.6, 2.3.3, 2.3.5, 3.2.1 ("only for continuous inputs and continuous-time
/// states": the core's rule per variable).
const M3_SET: States = States::of(&[Inst, Cfg, Init, Ev, Ctm]);
/// Directional and adjoint derivatives, continuous states, their derivatives and the event
/// indicators: 2.3.3, 2.3.5, 3.2.1, 2.3.8.
const M3_EVALUATE: States = States::of(&[Init, Ev, Ctm, Term, Err_]);
/// fmi3GetNominalsOfContinuousStates: 2.3.3, 2.3.4 Initialized (Event and Continuous-Time
/// Mode), 2.3.8.
const M3_NOMINALS: States = M3_EVALUATE;
/// fmi3GetNumberOfContinuousStates / EventIndicators: 2.3.2 and 2.3.5.
const M3_NUMBER_OF: States = States::of(&[Inst, Ev]);
const M3_TERMINATE: States = States::of(&[Ev, Ctm]);
const M3_ENTER_CFG: States = States::of(&[Inst, Ev]);
const M3_DEPENDENCIES: States = States::of(&[Inst, Init, Ev, Ctm, Term, Err_]);

// ----- both FMI 3.0 interfaces --------------------------------------------------------------
const INST: States = States::of(&[Inst]);
const INIT: States = States::of(&[Init]);
const EVENT: States = States::of(&[Ev]);
const CFG: States = States::of(&[Cfg]);
const INIT_EVENT: States = States::of(&[Init, Ev]);
const STEP: States = States::of(&[Compl]);
const CTM: States = States::of(&[Ctm]);

/// Generates [`Function`], [`Function::ALL`], [`Function::fmi2`] and [`Function::fmi3`]
/// from the rows `Operation: fmi2("name", cs, me), fmi3("name", cs, me);`.
macro_rules! operations {
    ($( $op:ident : fmi2($n2:expr, $cs2:expr, $me2:expr), fmi3($n3:expr, $cs3:expr, $me3:expr); )*) => {
        /// Every operation of the core on an instance (the functions that take no instance,
        /// such as the Instantiate functions and GetVersion, are not operations).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Function {
            $($op,)*
        }

        impl Function {
            /// Every operation, in table order.
            pub const ALL: &'static [Function] = &[$(Function::$op,)*];

            /// The FMI 2.0 row.
            pub const fn fmi2(self) -> Row {
                match self {
                    $(Function::$op => Row { name: $n2, cs: $cs2, me: $me2 },)*
                }
            }

            /// The FMI 3.0 row.
            pub const fn fmi3(self) -> Row {
                match self {
                    $(Function::$op => Row { name: $n3, cs: $cs3, me: $me3 },)*
                }
            }
        }
    };
}

const NOT2: &str = "(not an FMI 2.0 function)";
const NOT3: &str = "(not an FMI 3.0 function)";

operations! {
    // 3.0: 2.3.1
    SetDebugLogging: fmi2("fmi2SetDebugLogging", C2_ALL_BUT_FATAL, M2_ALL_BUT_FATAL),
        fmi3("fmi3SetDebugLogging", C3_ANY, M3_ANY);
    // 3.0: 2.3.1 (and Fatal: the only way to release the memory)
    FreeInstance: fmi2("fmi2FreeInstance", C2_FREE, M2_FREE),
        fmi3("fmi3FreeInstance", C3_FREE, M3_FREE);
    // 3.0: fmi3EnterInitializationMode carries the experiment (2.3.2)
    SetupExperiment: fmi2("fmi2SetupExperiment", INST, INST),
        fmi3("fmi3EnterInitializationMode", INST, INST);
    // 3.0: 2.3.2
    EnterInitializationMode: fmi2("fmi2EnterInitializationMode", INST, INST),
        fmi3("fmi3EnterInitializationMode", INST, INST);
    // 3.0: 2.3.3
    ExitInitializationMode: fmi2("fmi2ExitInitializationMode", INIT, INIT),
        fmi3("fmi3ExitInitializationMode", INIT, INIT);
    // 3.0: 2.3.4
    Terminate: fmi2("fmi2Terminate", C2_TERMINATE, M2_TERMINATE),
        fmi3("fmi3Terminate", C3_TERMINATE, M3_TERMINATE);
    // 3.0: 2.3.1
    Reset: fmi2("fmi2Reset", C2_ANY, M2_ALL_BUT_FATAL),
        fmi3("fmi3Reset", C3_ANY, M3_ANY);
    // 3.0: 2.3.2, 2.3.3, 2.3.5, 3.2.1, 4.2.1, 2.3.8 (and Configuration Mode, see above)
    GetReal: fmi2("fmi2GetReal", C2_GET, M2_GET), fmi3("fmi3GetFloat64", C3_GET, M3_GET);
    GetInteger: fmi2("fmi2GetInteger", C2_GET, M2_GET), fmi3("fmi3GetInt32", C3_GET, M3_GET);
    GetBoolean: fmi2("fmi2GetBoolean", C2_GET, M2_GET), fmi3("fmi3GetBoolean", C3_GET, M3_GET);
    GetString: fmi2("fmi2GetString", C2_GET, M2_GET), fmi3("fmi3GetString", C3_GET, M3_GET);
    // 3.0: 2.3.2, 2.3.6, 2.3.3, 2.3.5, 3.2.1, 4.2.1
    SetReal: fmi2("fmi2SetReal", C2_SET, M2_SET_REAL), fmi3("fmi3SetFloat64", C3_SET, M3_SET);
    SetInteger: fmi2("fmi2SetInteger", C2_SET, M2_SET_DISCRETE),
        fmi3("fmi3SetInt32", C3_SET, M3_SET);
    SetBoolean: fmi2("fmi2SetBoolean", C2_SET, M2_SET_DISCRETE),
        fmi3("fmi3SetBoolean", C3_SET, M3_SET);
    SetString: fmi2("fmi2SetString", C2_SET, M2_SET_DISCRETE),
        fmi3("fmi3SetString", C3_SET, M3_SET);
    // 3.0: 2.3.1
    GetFMUstate: fmi2("fmi2GetFMUstate", C2_ANY, M2_ALL_BUT_FATAL),
        fmi3("fmi3GetFMUState", C3_ANY, M3_ANY);
    SetFMUstate: fmi2("fmi2SetFMUstate", C2_ANY, M2_ALL_BUT_FATAL),
        fmi3("fmi3SetFMUState", C3_ANY, M3_ANY);
    FreeFMUstate: fmi2("fmi2FreeFMUstate", C2_ANY, M2_ALL_BUT_FATAL),
        fmi3("fmi3FreeFMUState", C3_ANY, M3_ANY);
    SerializedFMUstateSize: fmi2("fmi2SerializedFMUstateSize", C2_ANY, M2_ALL_BUT_FATAL),
        fmi3("fmi3SerializedFMUStateSize", C3_ANY, M3_ANY);
    SerializeFMUstate: fmi2("fmi2SerializeFMUstate", C2_ANY, M2_ALL_BUT_FATAL),
        fmi3("fmi3SerializeFMUState", C3_ANY, M3_ANY);
    DeSerializeFMUstate: fmi2("fmi2DeSerializeFMUstate", C2_ANY, M2_ALL_BUT_FATAL),
        fmi3("fmi3DeserializeFMUState", C3_ANY, M3_ANY);
    // 3.0: 2.3.3, 2.3.5, 3.2.1, 4.2.1, 2.3.8
    GetDirectionalDerivative: fmi2("fmi2GetDirectionalDerivative", C2_GET, M2_GET),
        fmi3("fmi3GetDirectionalDerivative", C3_DERIVATIVES, M3_EVALUATE);
    SetRealInputDerivatives: fmi2("fmi2SetRealInputDerivatives", C2_SET, NONE),
        fmi3(NOT3, NONE, NONE);
    // 3.0: 4.2.1, 2.3.8
    GetRealOutputDerivatives: fmi2("fmi2GetRealOutputDerivatives", C2_OUTPUT_DER, NONE),
        fmi3("fmi3GetOutputDerivatives", C3_OUTPUT_DER, NONE);
    // 3.0: 4.2.1
    DoStep: fmi2("fmi2DoStep", STEP, NONE), fmi3("fmi3DoStep", STEP, NONE);
    CancelStep: fmi2("fmi2CancelStep", C2_CANCEL, NONE), fmi3(NOT3, NONE, NONE);
    GetStatus: fmi2("fmi2GetStatus", C2_STATUS, NONE), fmi3(NOT3, NONE, NONE);
    GetRealStatus: fmi2("fmi2GetRealStatus", C2_STATUS, NONE), fmi3(NOT3, NONE, NONE);
    GetIntegerStatus: fmi2("fmi2GetIntegerStatus", C2_STATUS, NONE), fmi3(NOT3, NONE, NONE);
    GetBooleanStatus: fmi2("fmi2GetBooleanStatus", C2_STATUS, NONE), fmi3(NOT3, NONE, NONE);
    GetStringStatus: fmi2("fmi2GetStringStatus", C2_STATUS, NONE), fmi3(NOT3, NONE, NONE);
    // 3.0: 4.2.1 (Co-Simulation, into Event Mode), 3.2.1 (Model Exchange)
    EnterEventMode: fmi2("fmi2EnterEventMode", NONE, CTM),
        fmi3("fmi3EnterEventMode", STEP, CTM);
    // 3.0: fmi3UpdateDiscreteStates, 2.3.5
    NewDiscreteStates: fmi2("fmi2NewDiscreteStates", NONE, EVENT),
        fmi3("fmi3UpdateDiscreteStates", EVENT, EVENT);
    // 3.0: 2.3.5
    EnterContinuousTimeMode: fmi2("fmi2EnterContinuousTimeMode", NONE, EVENT),
        fmi3("fmi3EnterContinuousTimeMode", NONE, EVENT);
    // 3.0: 3.2.1
    CompletedIntegratorStep: fmi2("fmi2CompletedIntegratorStep", NONE, CTM),
        fmi3("fmi3CompletedIntegratorStep", NONE, CTM);
    // 2.0: Event Mode and Continuous-Time Mode; 3.0: 3.2.1 only (2.3.5 does not list it)
    SetTime: fmi2("fmi2SetTime", NONE, M2_TERMINATE),
        fmi3("fmi3SetTime", NONE, CTM);
    // 3.0: 3.2.1
    SetContinuousStates: fmi2("fmi2SetContinuousStates", NONE, CTM),
        fmi3("fmi3SetContinuousStates", NONE, CTM);
    // 3.0: 2.3.3, 2.3.5, 3.2.1, 2.3.8
    GetDerivatives: fmi2("fmi2GetDerivatives", NONE, M2_GET),
        fmi3("fmi3GetContinuousStateDerivatives", NONE, M3_EVALUATE);
    GetEventIndicators: fmi2("fmi2GetEventIndicators", NONE, M2_GET),
        fmi3("fmi3GetEventIndicators", NONE, M3_EVALUATE);
    GetContinuousStates: fmi2("fmi2GetContinuousStates", NONE, M2_GET),
        fmi3("fmi3GetContinuousStates", NONE, M3_EVALUATE);
    // 3.0: 2.3.3, 2.3.4, 2.3.8
    GetNominalsOfContinuousStates: fmi2("fmi2GetNominalsOfContinuousStates", NONE, M2_ALL_BUT_FATAL),
        fmi3("fmi3GetNominalsOfContinuousStates", NONE, M3_NOMINALS);
    // 3.0: 2.3.2, 2.3.5, 4.2.1
    EnterConfigurationMode: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3EnterConfigurationMode", C3_ENTER_CFG, M3_ENTER_CFG);
    // 3.0: 2.3.6
    ExitConfigurationMode: fmi2(NOT2, NONE, NONE), fmi3("fmi3ExitConfigurationMode", CFG, CFG);
    // 3.0: 2.3.5
    EnterStepMode: fmi2(NOT2, NONE, NONE), fmi3("fmi3EnterStepMode", EVENT, NONE);
    // 3.0: 2.3.3, 2.3.5, 3.2.1, 4.2.1, 2.3.8
    GetAdjointDerivative: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3GetAdjointDerivative", C3_DERIVATIVES, M3_EVALUATE);
    // 3.0: 2.3.2, 2.3.5
    GetNumberOfContinuousStates: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3GetNumberOfContinuousStates", NONE, M3_NUMBER_OF);
    GetNumberOfEventIndicators: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3GetNumberOfEventIndicators", NONE, M3_NUMBER_OF);
    // 3.0: 2.2.10 (no state named)
    GetNumberOfVariableDependencies: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3GetNumberOfVariableDependencies", C3_DEPENDENCIES, M3_DEPENDENCIES);
    GetVariableDependencies: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3GetVariableDependencies", C3_DEPENDENCIES, M3_DEPENDENCIES);
    // 3.0: 2.3.5
    EvaluateDiscreteStates: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3EvaluateDiscreteStates", EVENT, EVENT);
    // 3.0: Scheduled Execution only (not offered)
    ActivateModelPartition: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3ActivateModelPartition", NONE, NONE);
    // 3.0: as GetReal
    GetFloat32: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetFloat32", C3_GET, M3_GET);
    GetInt8: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetInt8", C3_GET, M3_GET);
    GetUInt8: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetUInt8", C3_GET, M3_GET);
    GetInt16: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetInt16", C3_GET, M3_GET);
    GetUInt16: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetUInt16", C3_GET, M3_GET);
    GetUInt32: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetUInt32", C3_GET, M3_GET);
    GetInt64: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetInt64", C3_GET, M3_GET);
    // the structural parameters: read back in Configuration Mode (see above)
    GetUInt64: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetUInt64", C3_GET, M3_GET);
    GetBinary: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetBinary", C3_GET, M3_GET);
    // 3.0: 2.3.5
    GetClock: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetClock", EVENT, EVENT);
    // 3.0: as SetReal
    SetFloat32: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetFloat32", C3_SET, M3_SET);
    SetInt8: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetInt8", C3_SET, M3_SET);
    SetUInt8: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetUInt8", C3_SET, M3_SET);
    SetInt16: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetInt16", C3_SET, M3_SET);
    SetUInt16: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetUInt16", C3_SET, M3_SET);
    SetUInt32: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetUInt32", C3_SET, M3_SET);
    SetInt64: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetInt64", C3_SET, M3_SET);
    SetUInt64: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetUInt64", C3_SET, M3_SET);
    SetBinary: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetBinary", C3_SET, M3_SET);
    // 3.0: 2.3.5
    SetClock: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetClock", EVENT, EVENT);
    // 3.0: 2.3.3, 2.3.5
    GetIntervalDecimal: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3GetIntervalDecimal", INIT_EVENT, INIT_EVENT);
    GetIntervalFraction: fmi2(NOT2, NONE, NONE),
        fmi3("fmi3GetIntervalFraction", INIT_EVENT, INIT_EVENT);
    // 3.0: 2.3.3
    GetShiftDecimal: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetShiftDecimal", INIT, INIT);
    GetShiftFraction: fmi2(NOT2, NONE, NONE), fmi3("fmi3GetShiftFraction", INIT, INIT);
    SetIntervalDecimal: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetIntervalDecimal", INIT, INIT);
    SetIntervalFraction: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetIntervalFraction", INIT, INIT);
    SetShiftDecimal: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetShiftDecimal", INIT, INIT);
    SetShiftFraction: fmi2(NOT2, NONE, NONE), fmi3("fmi3SetShiftFraction", INIT, INIT);
}
