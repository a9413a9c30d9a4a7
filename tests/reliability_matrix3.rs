//! The FMI 3.0 bad-input matrix (the counterpart of `reliability_matrix.rs`): every FMI 3.0
//! function that takes an instance × every reachable state of Co-Simulation (with and
//! without `eventModeUsed`) and Model Exchange, and every variable of the 3.0 view (arrays by
//! the value reference of element 0, the structural parameters, `time` and the event
//! indicators) × every class of bad value, on every model, generated from tables.
//!
//! Each failing case asserts the exact status (fmi3Error), the message (starting with the
//! function's name and naming the culprit), that the instance is then in state Error (the
//! next fmi3DoStep / fmi3EnterContinuousTimeMode is an "illegal call in state Error") and that
//! after fmi3Reset a full initialization and a few steps (CS) or Model Exchange calls succeed
//! with finite outputs.
//!
//! The state table below is written from the FMI 3.0.2 text (sections 2.3, 3.2, 4.2: the
//! "Allowed Function Calls" of each state and its table of "Functions Influencing
//! Equations"), independently of the operation table (`src/operations.rs`). "Legal" means
//! the state admits the call; the FMU may still refuse it with a reason (a capability it
//! does not have: clocks, Reconfiguration Mode, Event Mode without `eventModeUsed`,
//! `fmi3EvaluateDiscreteStates`), never as an illegal call. Readings taken where the text
//! leaves room (the same as the operation table's):
//! - fmi3Get{VariableType} in Instantiated: legal (the table of 2.3.2 lists "Get variable
//!   start values as defined in modelDescription.xml"; its list of allowed calls does not);
//! - fmi3Get{VariableType} in Configuration Mode: legal (2.3.6 is silent; read back the
//!   structural parameters just set, and the start values of 2.3.2);
//! - fmi3Set{VariableType} in Continuous-Time Mode: legal for every type (3.2.1 restricts
//!   the variables, continuous inputs and states, not the function; nValueReferences = 0
//!   sets nothing);
//! - fmi3SetTime: Continuous-Time Mode only (3.2.1; 2.3.5 does not list it);
//! - fmi3GetNominalsOfContinuousStates: Initialization Mode, Initialized (Event and
//!   Continuous-Time Mode) and Terminated, not Instantiated (2.3.2 does not list it);
//!   fmi3GetNumberOf{ContinuousStates,EventIndicators}: Instantiated and Event Mode (the
//!   only two states that list them);
//! - `Either` (served or refused as illegal) only where the text names no state at all:
//!   fmi3GetNumberOfVariableDependencies and fmi3GetVariableDependencies (2.2.10).

use servo_fmu::fmi3::types::*;
use servo_fmu::fmi3::*;
use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_me, Log3};
use servo_fmu::test_support::matrix::{ensure, Matrix};
use servo_model::arrays::{ArrayVar, Extent};
use servo_model::fmus::{FmuDescriptor, ModelEntry, MODELS};
use servo_model::variables::{Causality, Initial, Value, VarMeta, VarType, Variability};
use std::ffi::c_int;
use std::ptr::{null, null_mut};

const OK: fmi3Status = fmi3Status::fmi3OK;
const ERROR: fmi3Status = fmi3Status::fmi3Error;
const H: f64 = 1e-3;

// ===== instances, states, recovery ========================================================

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Iface {
    Cs { event_mode: bool },
    Me,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Inst,
    Cfg,
    Init,
    Ev,
    Step,
    Ctm,
    Term,
}

impl St {
    fn name(self) -> &'static str {
        match self {
            St::Inst => "Instantiated",
            St::Cfg => "ConfigurationMode",
            St::Init => "InitializationMode",
            St::Ev => "EventMode",
            St::Step => "StepMode",
            St::Ctm => "ContinuousTimeMode",
            St::Term => "Terminated",
        }
    }
}

/// The states an interface reaches by legal calls (Configuration Mode: models with
/// structural parameters).
fn states(i: Iface, d: &FmuDescriptor) -> Vec<St> {
    let mut s = vec![St::Inst];
    if !d.arrays.structural.is_empty() {
        s.push(St::Cfg);
    }
    s.push(St::Init);
    match i {
        Iface::Cs { event_mode } => {
            if event_mode {
                s.push(St::Ev);
            }
            s.push(St::Step);
        }
        Iface::Me => s.extend([St::Ev, St::Ctm]),
    }
    s.push(St::Term);
    s
}

/// What a model needs to know across cases.
struct Model {
    e: &'static ModelEntry,
    d: FmuDescriptor,
    vars: Vec<V3>,
    nx: usize,
    nz: usize,
}

/// One instance with its own log (fresh per case) and an FMU state taken in Instantiated.
struct Case<'m> {
    m: &'m Model,
    iface: Iface,
    log: Box<Log3>,
    c: fmi3Instance,
    state: fmi3FMUState,
    spare: fmi3FMUState,
    image: Vec<u8>,
    /// The time fmi3DoStep and fmi3SetTime are called with.
    t: f64,
}

impl Drop for Case<'_> {
    fn drop(&mut self) {
        // SAFETY: live instance (or NULL after a fmi3FreeInstance case), freed once.
        unsafe { fmi3FreeInstance(self.c) }
    }
}

impl<'m> Case<'m> {
    fn new(m: &'m Model, iface: Iface) -> Case<'m> {
        let log = Box::<Log3>::default();
        let c = match iface {
            Iface::Cs { event_mode } => instantiate_cs(m.e, &log, event_mode, false),
            Iface::Me => instantiate_me(m.e, &log),
        };
        assert!(!c.is_null(), "{}: {:?}", m.e.model_identifier, log.all());
        let (mut state, mut spare, mut size) = (null_mut(), null_mut(), 0);
        // SAFETY: live instance; valid out-pointers; the buffer holds `size` bytes.
        let image = unsafe {
            assert_eq!(fmi3GetFMUState(c, &mut state), OK);
            assert_eq!(fmi3GetFMUState(c, &mut spare), OK);
            assert_eq!(fmi3SerializedFMUStateSize(c, state, &mut size), OK);
            let mut image = vec![0u8; size];
            assert_eq!(
                fmi3SerializeFMUState(c, state, image.as_mut_ptr(), size),
                OK
            );
            image
        };
        Case {
            m,
            iface,
            log,
            c,
            state,
            spare,
            image,
            t: 0.0,
        }
    }

    fn cs(&self) -> bool {
        matches!(self.iface, Iface::Cs { .. })
    }

    /// The error messages logged from record `from` on.
    fn errors(&self, from: usize) -> Vec<String> {
        self.log.errors_since(from)
    }

    /// Runs the calls of `seq` (valid arguments, see [`call`]); each must return fmi3OK.
    fn run(&mut self, why: &str, seq: &[&str]) -> Result<(), String> {
        for f in seq {
            let from = self.log.len();
            // (fmi3SetContinuousStates only runs in Continuous-Time Mode here)
            let s = call(self, f, St::Ctm);
            ensure(s == OK, || {
                format!("{why}: {f} gave {s:?} {:?}", self.errors(from))
            })?;
        }
        Ok(())
    }

    /// Reaches `s` by the legal calls.
    fn reach(&mut self, s: St) -> Result<(), String> {
        let ev = matches!(self.iface, Iface::Cs { event_mode: true } | Iface::Me);
        let init = ["fmi3EnterInitializationMode", "fmi3ExitInitializationMode"];
        let mut seq: Vec<&str> = match s {
            St::Inst => vec![],
            St::Cfg => vec!["fmi3EnterConfigurationMode"],
            St::Init => init[..1].to_vec(),
            St::Ev | St::Step | St::Term => init.to_vec(),
            St::Ctm => vec![init[0], init[1], "fmi3EnterContinuousTimeMode"],
        };
        if self.cs() && ev && matches!(s, St::Step | St::Term) {
            seq.push("fmi3EnterStepMode");
        }
        if s == St::Term {
            seq.push("fmi3Terminate");
        }
        self.run(&format!("reaching {}", s.name()), &seq)
    }

    /// The instance is in state Error: the next fmi3DoStep (CS) or
    /// fmi3EnterContinuousTimeMode (ME; fmi3GetContinuousStates is a Get, which the FMU
    /// serves in Error "for debugging") is an illegal call in state Error.
    fn in_error(&mut self) -> Result<(), String> {
        let from = self.log.len();
        let f = if self.cs() {
            "fmi3DoStep"
        } else {
            "fmi3EnterContinuousTimeMode"
        };
        let s = call(self, f, St::Ctm);
        let errs = self.errors(from);
        let want = format!("{f}: illegal call in state Error");
        ensure(
            s == ERROR && errs.first().is_some_and(|m| m.starts_with(&want)),
            || format!("not in state Error afterwards ({f} gave {s:?}, {errs:?})"),
        )
    }

    /// After fmi3Reset: a full initialization and a few steps or ME calls, finite outputs
    /// (and, ME, finite derivatives).
    fn usable(&mut self) -> Result<(), String> {
        let why = "not usable after fmi3Reset";
        self.t = 0.0;
        self.run(
            why,
            &[
                "fmi3Reset",
                "fmi3EnterInitializationMode",
                "fmi3ExitInitializationMode",
            ],
        )?;
        let step: &[&str] = match self.iface {
            Iface::Cs { event_mode } => {
                if event_mode {
                    self.run(why, &["fmi3EnterStepMode"])?;
                }
                &["fmi3DoStep"]
            }
            Iface::Me => {
                self.run(
                    why,
                    &["fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode"],
                )?;
                &[
                    "fmi3GetContinuousStates",
                    "fmi3GetContinuousStateDerivatives",
                    "fmi3SetTime",
                    "fmi3SetContinuousStates",
                    "fmi3CompletedIntegratorStep",
                ]
            }
        };
        for k in 0..3 {
            self.t = k as f64 * H;
            self.run(why, step)?;
        }
        let outs: Vec<&V3> = self.m.vars.iter().filter(|v| v.output()).collect();
        let vr: Vec<u32> = outs.iter().map(|v| v.vr).collect();
        let (s, mut y) = get_f64(self.c, &vr, outs.iter().map(|v| v.n).sum());
        if !self.cs() {
            let mut dx = vec![f64::NAN; self.m.nx];
            // SAFETY: live instance; `dx` holds nx values.
            unsafe { fmi3GetContinuousStateDerivatives(self.c, dx.as_mut_ptr(), dx.len()) };
            y.extend(dx);
        }
        ensure(s == OK && y.iter().all(|v| v.is_finite()), || {
            format!("{why}: outputs (and derivatives) {s:?} {y:?}")
        })
    }

    /// `status` is fmi3Error; the first error since `from` starts with `func: ` and contains
    /// every needle; then the instance is in Error and usable again after Reset.
    fn refused(
        &mut self,
        from: usize,
        status: fmi3Status,
        func: &str,
        needles: &[&str],
    ) -> Result<(), String> {
        let errs = self.errors(from);
        ensure(status == ERROR, || {
            format!("status {status:?}, expected fmi3Error ({errs:?})")
        })?;
        let first = errs.first().cloned().unwrap_or_default();
        ensure(
            first.starts_with(&format!("{func}: ")) && needles.iter().all(|n| first.contains(n)),
            || {
                format!(
                    "logged {errs:?}, expected '{func}: ...{}...'",
                    needles.join("...")
                )
            },
        )?;
        self.in_error()?;
        self.usable()
    }
}

fn get_f64(c: fmi3Instance, vr: &[u32], n: usize) -> (fmi3Status, Vec<f64>) {
    let mut v = vec![f64::NAN; n];
    // SAFETY: live instance; the arrays hold their counts.
    let s = unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n) };
    (s, v)
}

// ===== class 1: every function in every state ============================================

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Exp {
    Legal,
    Illegal,
    Either,
}

/// The FMI 3.0.2 state table (see the header), for the functions that take an instance.
fn expected(i: Iface, f: &str, s: St) -> Exp {
    use Exp::*;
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

const TYPES: [&str; 13] = [
    "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
    "Boolean", "String", "Binary",
];

/// Calls `f` on the case's instance with valid, harmless arguments (no value references,
/// the FMU state taken at instantiation, the current states).
fn call(k: &mut Case, f: &str, s: St) -> fmi3Status {
    let c = k.c;
    let (nx, nz) = (k.m.nx, k.m.nz);
    let novr: [u32; 0] = [];
    let vr = novr.as_ptr();
    let (mut b1, mut b2, mut b3, mut b4, mut b5) = (0u8, 0u8, 0u8, 0u8, 0u8);
    let (mut t, mut n) = (0.0f64, 0usize);
    let mut buf = vec![0.0f64; nx.max(nz)];
    let (mut st, mut u1, mut u2) = (null_mut(), [0u64; 0], [0u64; 0]);
    let mut q = [0 as c_int; 0];
    // the typed Get and Set with no value references
    macro_rules! typed {
        ($($get:ident $set:ident $t:ty),*) => {$(
            if f == stringify!($get) {
                let mut v: [$t; 0] = [];
                // SAFETY: live instance; empty arrays (dangling, aligned pointers).
                return unsafe { $get(c, vr, 0, v.as_mut_ptr(), 0) };
            }
            if f == stringify!($set) {
                let v: [$t; 0] = [];
                // SAFETY: as above.
                return unsafe { $set(c, vr, 0, v.as_ptr(), 0) };
            }
        )*};
    }
    typed!(
        fmi3GetFloat32 fmi3SetFloat32 f32, fmi3GetFloat64 fmi3SetFloat64 f64,
        fmi3GetInt8 fmi3SetInt8 i8, fmi3GetUInt8 fmi3SetUInt8 u8,
        fmi3GetInt16 fmi3SetInt16 i16, fmi3GetUInt16 fmi3SetUInt16 u16,
        fmi3GetInt32 fmi3SetInt32 i32, fmi3GetUInt32 fmi3SetUInt32 u32,
        fmi3GetInt64 fmi3SetInt64 i64, fmi3GetUInt64 fmi3SetUInt64 u64,
        fmi3GetBoolean fmi3SetBoolean u8, fmi3GetString fmi3SetString fmi3String
    );
    // SAFETY: live instance; every array holds its count (0: a dangling, aligned pointer);
    // the FMU states are this instance's.
    unsafe {
        match f {
            "fmi3SetDebugLogging" => fmi3SetDebugLogging(c, 0, 0, null()),
            "fmi3FreeInstance" => {
                fmi3FreeInstance(c);
                k.c = null_mut();
                OK
            }
            "fmi3EnterInitializationMode" => fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi3ExitInitializationMode" => fmi3ExitInitializationMode(c),
            "fmi3EnterEventMode" => fmi3EnterEventMode(c),
            "fmi3Terminate" => fmi3Terminate(c),
            "fmi3Reset" => fmi3Reset(c),
            "fmi3EnterContinuousTimeMode" => fmi3EnterContinuousTimeMode(c),
            "fmi3EnterStepMode" => fmi3EnterStepMode(c),
            "fmi3EnterConfigurationMode" => fmi3EnterConfigurationMode(c),
            "fmi3ExitConfigurationMode" => fmi3ExitConfigurationMode(c),
            "fmi3EvaluateDiscreteStates" => fmi3EvaluateDiscreteStates(c),
            "fmi3GetBinary" => {
                let (mut sz, mut v) = ([0usize; 0], [] as [fmi3Binary; 0]);
                fmi3GetBinary(c, vr, 0, sz.as_mut_ptr(), v.as_mut_ptr(), 0)
            }
            "fmi3SetBinary" => {
                let (sz, v) = ([0usize; 0], [] as [fmi3Binary; 0]);
                fmi3SetBinary(c, vr, 0, sz.as_ptr(), v.as_ptr(), 0)
            }
            "fmi3GetClock" => fmi3GetClock(c, vr, 0, [0u8; 0].as_mut_ptr()),
            "fmi3SetClock" => fmi3SetClock(c, vr, 0, [0u8; 0].as_ptr()),
            "fmi3GetNumberOfVariableDependencies" => {
                fmi3GetNumberOfVariableDependencies(c, 0, &mut n)
            }
            "fmi3GetVariableDependencies" => fmi3GetVariableDependencies(
                c,
                0,
                [0usize; 0].as_mut_ptr(),
                [0u32; 0].as_mut_ptr(),
                [0usize; 0].as_mut_ptr(),
                [0 as c_int; 0].as_mut_ptr(),
                0,
            ),
            "fmi3GetFMUState" => fmi3GetFMUState(c, &mut st),
            "fmi3SetFMUState" => fmi3SetFMUState(c, k.state),
            "fmi3FreeFMUState" => fmi3FreeFMUState(c, &mut k.spare),
            "fmi3SerializedFMUStateSize" => fmi3SerializedFMUStateSize(c, k.state, &mut n),
            "fmi3SerializeFMUState" => {
                let mut img = vec![0u8; k.image.len()];
                fmi3SerializeFMUState(c, k.state, img.as_mut_ptr(), img.len())
            }
            "fmi3DeserializeFMUState" => {
                fmi3DeserializeFMUState(c, k.image.as_ptr(), k.image.len(), &mut st)
            }
            "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
                let fun = if f == "fmi3GetAdjointDerivative" {
                    fmi3GetAdjointDerivative
                } else {
                    fmi3GetDirectionalDerivative
                };
                fun(
                    c,
                    vr,
                    0,
                    vr,
                    0,
                    [0.0; 0].as_ptr(),
                    0,
                    [0.0; 0].as_mut_ptr(),
                    0,
                )
            }
            "fmi3GetIntervalDecimal" => {
                fmi3GetIntervalDecimal(c, vr, 0, buf.as_mut_ptr(), q.as_mut_ptr())
            }
            "fmi3GetIntervalFraction" => {
                fmi3GetIntervalFraction(c, vr, 0, u1.as_mut_ptr(), u2.as_mut_ptr(), q.as_mut_ptr())
            }
            "fmi3GetShiftDecimal" => fmi3GetShiftDecimal(c, vr, 0, buf.as_mut_ptr()),
            "fmi3GetShiftFraction" => {
                fmi3GetShiftFraction(c, vr, 0, u1.as_mut_ptr(), u2.as_mut_ptr())
            }
            "fmi3SetIntervalDecimal" => fmi3SetIntervalDecimal(c, vr, 0, buf.as_ptr()),
            "fmi3SetIntervalFraction" => {
                fmi3SetIntervalFraction(c, vr, 0, u1.as_ptr(), u2.as_ptr())
            }
            "fmi3SetShiftDecimal" => fmi3SetShiftDecimal(c, vr, 0, buf.as_ptr()),
            "fmi3SetShiftFraction" => fmi3SetShiftFraction(c, vr, 0, u1.as_ptr(), u2.as_ptr()),
            "fmi3UpdateDiscreteStates" => {
                fmi3UpdateDiscreteStates(c, &mut b1, &mut b2, &mut b3, &mut b4, &mut b5, &mut t)
            }
            "fmi3CompletedIntegratorStep" => fmi3CompletedIntegratorStep(c, 1, &mut b1, &mut b2),
            "fmi3SetTime" => fmi3SetTime(c, k.t),
            "fmi3SetContinuousStates" => {
                if s == St::Ctm {
                    fmi3GetContinuousStates(c, buf.as_mut_ptr(), nx);
                }
                fmi3SetContinuousStates(c, buf.as_ptr(), nx)
            }
            "fmi3GetContinuousStateDerivatives" => {
                fmi3GetContinuousStateDerivatives(c, buf.as_mut_ptr(), nx)
            }
            "fmi3GetEventIndicators" => fmi3GetEventIndicators(c, buf.as_mut_ptr(), nz),
            "fmi3GetContinuousStates" => fmi3GetContinuousStates(c, buf.as_mut_ptr(), nx),
            "fmi3GetNominalsOfContinuousStates" => {
                fmi3GetNominalsOfContinuousStates(c, buf.as_mut_ptr(), nx)
            }
            "fmi3GetNumberOfEventIndicators" => fmi3GetNumberOfEventIndicators(c, &mut n),
            "fmi3GetNumberOfContinuousStates" => fmi3GetNumberOfContinuousStates(c, &mut n),
            "fmi3GetOutputDerivatives" => {
                fmi3GetOutputDerivatives(c, vr, 0, [0i32; 0].as_ptr(), [0.0; 0].as_mut_ptr(), 0)
            }
            "fmi3DoStep" => {
                let (mut l, mut e) = (0.0, 0u8);
                fmi3DoStep(c, k.t, H, 0, &mut b1, &mut b2, &mut e, &mut l)
            }
            "fmi3ActivateModelPartition" => fmi3ActivateModelPartition(c, 0, 0.0),
            _ => panic!("{f}: no call"),
        }
    }
}

#[test]
fn every_function_in_every_state() {
    let mut m = Matrix::default();
    let funcs: Vec<&str> = EXPORTED_FUNCTIONS
        .iter()
        .copied()
        .filter(|f| !matches!(*f, "fmi3GetVersion") && !f.starts_with("fmi3Instantiate"))
        .collect();
    for model in models() {
        for iface in [
            Iface::Cs { event_mode: false },
            Iface::Cs { event_mode: true },
            Iface::Me,
        ] {
            for s in states(iface, &model.d) {
                for &f in &funcs {
                    let mut k = Case::new(&model, iface);
                    let want = expected(iface, f, s);
                    let r = k.reach(s).and_then(|_| {
                        let from = k.log.len();
                        let status = call(&mut k, f, s);
                        let errs = k.errors(from);
                        let illegal = errs
                            .first()
                            .is_some_and(|e| e.contains("illegal call in state"));
                        match want {
                            Exp::Illegal => {
                                let msg = format!("{f}: illegal call in state {}", s.name());
                                k.refused(from, status, f, &[&msg[f.len() + 2..]])
                            }
                            Exp::Legal | Exp::Either => {
                                ensure(want == Exp::Either || !illegal, || {
                                    format!("a legal call refused as illegal: {status:?} {errs:?}")
                                })?;
                                if status == ERROR {
                                    k.in_error()?;
                                    k.usable()
                                } else {
                                    Ok(())
                                }
                            }
                        }
                    });
                    m.case(
                        f,
                        format_args!(
                            "{} {iface:?} {} ({want:?})",
                            model.e.model_identifier,
                            s.name()
                        ),
                        r,
                    );
                }
            }
        }
    }
    m.finish("FMI 3.0: every function in every state");
}

#[path = "matrix3/variables.rs"]
mod variables;
use variables::*;
