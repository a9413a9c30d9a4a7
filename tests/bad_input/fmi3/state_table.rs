//! The FMI 3.0.2 state table of the bad-input matrix (its readings where the text leaves
//! room are in the header of `mod.rs`): for every function that takes an instance, whether
//! the text makes it legal in each state. Written from the standard, not from
//! `src/operations.rs`, which it checks.

use super::{Iface, St};

/// What the text says of a call in a state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Exp3 {
    Legal,
    Illegal,
    Either,
}

/// The FMI 3.0.2 state table (see the header), for the functions that take an instance.
pub(super) fn expected(i: Iface, f: &str, s: St) -> Exp3 {
    use Exp3::*;
    use St::*;
    let cs = matches!(i, Iface::Cs { .. });
    let me = !cs;
    let when = |ok: bool| if ok { Legal } else { Illegal };
    let typed = |pre: &str| f.strip_prefix(pre).filter(|t| TYPES.contains(t)).is_some();
    let initialized = matches!(s, Ev | Step | Ctm);
    match f {
        // super state FMU State Settable: every state (Configuration Mode included)
        "fmi3FreeInstance"
        | "fmi3SetDebugLogging"
        | "fmi3Reset"
        | "fmi3GetFMUState"
        | "fmi3SetFMUState"
        | "fmi3FreeFMUState"
        | "fmi3SerializedFMUStateSize"
        | "fmi3SerializeFMUState"
        | "fmi3DeserializeFMUState" => Legal,
        "fmi3EnterInitializationMode" => when(s == Inst),
        "fmi3ExitInitializationMode" => when(s == Init),
        // from Event Mode (ME) or Step Mode (CS): Reconfiguration Mode, not from CT Mode
        // 2.3.2 (into Configuration Mode), 2.3.5 and 4.2.1 (into Reconfiguration Mode)
        "fmi3EnterConfigurationMode" => when(matches!(s, Inst | Ev | Step)),
        "fmi3ExitConfigurationMode" => when(s == Cfg),
        // 2.3.4 Initialized
        "fmi3Terminate" => when(initialized),
        // 2.3.2, (Configuration Mode: reading), 2.3.3, 2.3.5, 3.2.1, 4.2.1, 2.3.8
        _ if typed("fmi3Get") => when(matches!(s, Inst | Cfg | Init | Ev | Step | Ctm | Term)),
        // 2.3.2, 2.3.6, 2.3.3, 2.3.5, 3.2.1, 4.2.1
        _ if typed("fmi3Set") => when(matches!(s, Inst | Cfg | Init | Ev | Step | Ctm)),
        // 2.3.5
        "fmi3GetClock" | "fmi3SetClock" | "fmi3EvaluateDiscreteStates" => when(s == Ev),
        // 2.3.3, 2.3.5
        "fmi3GetIntervalDecimal" | "fmi3GetIntervalFraction" => when(matches!(s, Init | Ev)),
        // 2.3.3
        "fmi3GetShiftDecimal"
        | "fmi3GetShiftFraction"
        | "fmi3SetIntervalDecimal"
        | "fmi3SetIntervalFraction"
        | "fmi3SetShiftDecimal"
        | "fmi3SetShiftFraction" => when(s == Init),
        // 2.2.10: no state named
        "fmi3GetNumberOfVariableDependencies" | "fmi3GetVariableDependencies" => Either,
        // 2.3.3, 2.3.5, 3.2.1, 4.2.1, 2.3.8
        "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
            when(matches!(s, Init | Ev | Step | Ctm | Term))
        }
        // Scheduled Execution only
        "fmi3ActivateModelPartition" => Illegal,
        // Co-Simulation: 4.2.1, 2.3.8
        "fmi3GetOutputDerivatives" => when(cs && matches!(s, Step | Term)),
        "fmi3DoStep" => when(cs && s == Step),
        // 2.3.5
        "fmi3EnterStepMode" => when(cs && s == Ev),
        // 4.2.1 (Co-Simulation; refused with the reason without eventModeUsed), 3.2.1
        "fmi3EnterEventMode" => match i {
            Iface::Cs { .. } => when(s == Step),
            Iface::Me => when(s == Ctm),
        },
        // 2.3.5
        "fmi3UpdateDiscreteStates" => when(s == Ev),
        // Model Exchange: 2.3.5
        "fmi3EnterContinuousTimeMode" => when(me && s == Ev),
        // 3.2.1
        "fmi3CompletedIntegratorStep" | "fmi3SetContinuousStates" | "fmi3SetTime" => {
            when(me && s == Ctm)
        }
        // 2.3.3, 2.3.5, 3.2.1, 2.3.8
        "fmi3GetContinuousStateDerivatives"
        | "fmi3GetEventIndicators"
        | "fmi3GetContinuousStates" => when(me && matches!(s, Init | Ev | Ctm | Term)),
        // 2.3.3, 2.3.4, 2.3.8
        "fmi3GetNominalsOfContinuousStates" => when(me && matches!(s, Init | Ev | Ctm | Term)),
        // 2.3.2, 2.3.5
        "fmi3GetNumberOfContinuousStates" | "fmi3GetNumberOfEventIndicators" => {
            when(me && matches!(s, Inst | Ev))
        }
        _ => panic!("{f}: not in the table"),
    }
}

pub(super) const TYPES: [&str; 13] = [
    "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
    "Boolean", "String", "Binary",
];
