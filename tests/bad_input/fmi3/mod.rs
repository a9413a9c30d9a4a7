//! The FMI 3.0 face of the bad-input matrix: every FMI 3.0 function that takes an instance
//! in every reachable state of Co-Simulation (with and without `eventModeUsed`) and Model
//! Exchange, the call adapter (`call.rs`), and its own class: every variable of the 3.0 view
//! (arrays by the value reference of element 0, the structural parameters, `time` and the
//! event indicators) × every class of bad value (`variables.rs`).
//!
//! The state table (`state_table.rs`) is written from the FMI 3.0.2 text (sections 2.3, 3.2, 4.2: the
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

mod call;
mod state_table;
pub mod variables;

use crate::derivatives::DerVar;
use crate::face::{self, Exp, Face, Logged, StateArgs, Status};
pub use call::{Args, H};
use servo_fmu::fmi3::types::*;
use servo_fmu::fmi3::*;
use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_me, log3, Log3};
use servo_fmu::test_support::matrix::ensure;
use servo_model::fmus::{FmuDescriptor, ModelEntry};
use servo_model::variables::Causality;
use state_table::{expected, Exp3, TYPES};
use std::ffi::{c_int, c_void, CString};
use std::ptr::{null, null_mut};
use variables::V3;

pub const OK: fmi3Status = fmi3Status::fmi3OK;
pub const ERROR: fmi3Status = fmi3Status::fmi3Error;

impl From<fmi3Status> for Status {
    fn from(s: fmi3Status) -> Status {
        match s {
            fmi3Status::fmi3OK => Status::Ok,
            fmi3Status::fmi3Warning => Status::Warning,
            fmi3Status::fmi3Discard => Status::Discard,
            fmi3Status::fmi3Error => Status::Error,
            fmi3Status::fmi3Fatal => Status::Fatal,
        }
    }
}

fn status_of(s: c_int) -> Status {
    [
        Status::Ok,
        Status::Warning,
        Status::Discard,
        Status::Error,
        Status::Fatal,
    ]
    .get(s as usize)
    .copied()
    .unwrap_or(Status::Fatal)
}

// ===== instances, states, recovery ========================================================

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Iface {
    Cs { event_mode: bool },
    Me,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum St {
    Inst,
    Cfg,
    Init,
    Ev,
    Step,
    Ctm,
    Term,
}

impl St {
    pub fn name(self) -> &'static str {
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
pub struct Model {
    pub e: &'static ModelEntry,
    pub d: FmuDescriptor,
    pub vars: Vec<V3>,
    pub nx: usize,
    pub nz: usize,
}

/// One instance with its own log.
pub struct Case {
    pub m: &'static Model,
    pub iface: Iface,
    pub log: Box<Log3>,
    pub c: fmi3Instance,
    /// The time fmi3DoStep and fmi3SetTime are called with.
    pub t: f64,
}

impl Drop for Case {
    fn drop(&mut self) {
        // SAFETY: live instance (or NULL after a fmi3FreeInstance case), freed once.
        unsafe { fmi3FreeInstance(self.c) }
    }
}

impl Case {
    pub fn new(m: &'static Model, iface: Iface) -> Case {
        let log = Box::<Log3>::default();
        let c = match iface {
            Iface::Cs { event_mode } => instantiate_cs(m.e, &log, event_mode, false),
            Iface::Me => instantiate_me(m.e, &log),
        };
        assert!(!c.is_null(), "{}: {:?}", m.e.model_identifier, log.all());
        Case {
            m,
            iface,
            log,
            c,
            t: 0.0,
        }
    }

    fn cs(&self) -> bool {
        matches!(self.iface, Iface::Cs { .. })
    }

    /// The error messages logged from record `from` on.
    pub fn errors(&self, from: usize) -> Vec<String> {
        self.log.errors_since(from)
    }

    /// Runs the calls of `seq` (valid arguments, see [`call`]); each must return fmi3OK.
    fn run(&mut self, why: &str, seq: &[&str]) -> Result<(), String> {
        let mut a = self.no_args();
        a.ctm = true; // (fmi3SetContinuousStates only runs in Continuous-Time Mode here)
        for f in seq {
            let from = self.log.len();
            a.t = self.t;
            let s = call::call(self.c, f, &mut a);
            ensure(s == OK, || {
                format!("{why}: {f} gave {s:?} {:?}", self.errors(from))
            })?;
        }
        Ok(())
    }

    /// Arguments without value references or FMU states.
    fn no_args(&self) -> Args {
        Args {
            vr: Vec::new(),
            nvr: 0,
            null: "",
            st: StateArgs {
                state: null_mut(),
                slot: null_mut(),
                image: Vec::new(),
                size: 0,
            },
            t: self.t,
            ctm: false,
            nx: self.m.nx,
            nz: self.m.nz,
        }
    }

    /// Reaches `s` by the legal calls (from Instantiated).
    pub fn reach(&mut self, s: St) -> Result<(), String> {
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

    /// After fmi3Reset: a full initialization and a few steps or ME calls, finite outputs
    /// (and, ME, finite derivatives).
    pub fn usable(&mut self) -> Result<(), String> {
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
        self.finite_outputs(why)
    }

    fn finite_outputs(&self, why: &str) -> Result<(), String> {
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
    pub fn refused(
        &mut self,
        from: usize,
        status: fmi3Status,
        func: &str,
        needles: &[&str],
    ) -> Result<(), String> {
        face::refused(self, from, status.into(), func, needles)
    }
}

pub fn get_f64(c: fmi3Instance, vr: &[u32], n: usize) -> (fmi3Status, Vec<f64>) {
    let mut v = vec![f64::NAN; n];
    // SAFETY: live instance; the arrays hold their counts.
    let s = unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n) };
    (s, v)
}

// ===== the face ===========================================================================

/// The models with their 3.0 view, computed once for every test of the binary.
pub fn all_models() -> &'static [Model] {
    static MODELS: std::sync::OnceLock<Vec<Model>> = std::sync::OnceLock::new();
    MODELS.get_or_init(variables::models)
}

/// The Model Exchange functions (their NULL cases run on a Model Exchange instance).
const ME_ONLY: [&str; 10] = [
    "fmi3UpdateDiscreteStates",
    "fmi3CompletedIntegratorStep",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterContinuousTimeMode",
];

/// The pointer arguments of each function that the FMU checks (NULL with n > 0), by the
/// names of the FMI 3.0 headers.
fn pointer_args(f: &str) -> &'static [&'static str] {
    const VR_VALUES: &[&str] = &["valueReferences", "values"];
    let typed = |pre: &str| f.strip_prefix(pre).is_some_and(|t| TYPES.contains(&t));
    match f {
        "fmi3SetDebugLogging" => &["categories"],
        "fmi3GetBinary" | "fmi3SetBinary" => &["valueReferences", "valueSizes", "values"],
        _ if typed("fmi3Get") || typed("fmi3Set") => VR_VALUES,
        "fmi3GetFMUState" | "fmi3SetFMUState" | "fmi3FreeFMUState" => &["FMUState"],
        "fmi3SerializedFMUStateSize" => &["FMUState", "size"],
        "fmi3SerializeFMUState" => &["FMUState", "serializedState"],
        "fmi3DeserializeFMUState" => &["serializedState", "FMUState"],
        "fmi3DoStep" => &[
            "eventHandlingNeeded",
            "terminateSimulation",
            "earlyReturn",
            "lastSuccessfulTime",
        ],
        "fmi3UpdateDiscreteStates" => &[
            "discreteStatesNeedUpdate",
            "terminateSimulation",
            "nominalsOfContinuousStatesChanged",
            "valuesOfContinuousStatesChanged",
            "nextEventTimeDefined",
            "nextEventTime",
        ],
        "fmi3CompletedIntegratorStep" => &["enterEventMode", "terminateSimulation"],
        "fmi3SetContinuousStates" | "fmi3GetContinuousStates" => &["continuousStates"],
        "fmi3GetContinuousStateDerivatives" => &["derivatives"],
        "fmi3GetEventIndicators" => &["eventIndicators"],
        "fmi3GetNominalsOfContinuousStates" => &["nominals"],
        "fmi3GetNumberOfContinuousStates" => &["nContinuousStates"],
        "fmi3GetNumberOfEventIndicators" => &["nEventIndicators"],
        _ => &[],
    }
}

impl Face for Case {
    const VERSION: &'static str = "FMI 3.0";
    /// The eight shared classes and variables.
    const CLASSES: usize = 9;
    const FREE: &'static str = "fmi3FreeInstance";
    const INSTANCE_FREE: &'static [&'static str] = &[];
    const FMU_STATE_FNS: [&'static str; 6] = [
        "fmi3SetFMUState",
        "fmi3GetFMUState",
        "fmi3FreeFMUState",
        "fmi3SerializedFMUStateSize",
        "fmi3SerializeFMUState",
        "fmi3DeserializeFMUState",
    ];
    const STEP_FN: &'static str = "fmi3DoStep";
    const EXPERIMENT_FN: &'static str = "fmi3EnterInitializationMode";
    const EXIT_INIT_FN: &'static str = "fmi3ExitInitializationMode";
    const LOGGING_FN: &'static str = "fmi3SetDebugLogging";
    const INSTANTIATE_FN: &'static str = "fmi3InstantiateCoSimulation";
    const TOKEN_ARG: &'static str = "instantiationToken";
    const TOKEN_NAME: &'static str = "instantiationToken";
    type Model = &'static Model;
    type Mode = Iface;
    type State = St;
    type Args = Args;

    fn models() -> Vec<&'static Model> {
        all_models().iter().collect()
    }
    fn model_id(m: &&'static Model) -> &'static str {
        m.e.model_identifier
    }
    fn modes() -> Vec<Iface> {
        vec![
            Iface::Cs { event_mode: false },
            Iface::Cs { event_mode: true },
            Iface::Me,
        ]
    }
    fn mode_for(f: &str) -> Iface {
        if ME_ONLY.contains(&f) {
            Iface::Me
        } else {
            Iface::Cs { event_mode: false }
        }
    }
    fn token(m: &&'static Model) -> String {
        m.e.guid().to_owned()
    }
    fn instantiate_raw(
        m: &&'static Model,
        name: Option<&[u8]>,
        token: Option<&[u8]>,
        logger: bool,
    ) -> Result<Case, Vec<Logged>> {
        let log = Box::<Log3>::default();
        let name = name.map(|n| CString::new(n).unwrap());
        let token = token.map(|t| CString::new(t).unwrap());
        let opt = |s: &Option<CString>| s.as_ref().map_or(null(), |s| s.as_ptr());
        let callback: fmi3LogMessageCallback = if logger { Some(log3) } else { None };
        // SAFETY: NUL-terminated strings or NULL; a logger of the callback's type with its
        // environment (the Log3 outlives the instance: the Case owns both).
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                opt(&name),
                opt(&token),
                null(),
                fmi3False,
                fmi3True,
                fmi3False,
                fmi3False,
                null(),
                0,
                log.env(),
                callback,
                None,
            )
        };
        let k = Case {
            m,
            iface: Iface::Cs { event_mode: false },
            log,
            c,
            t: 0.0,
        };
        if c.is_null() {
            Err(k.logged_since(0))
        } else {
            Ok(k)
        }
    }
    fn open(m: &&'static Model, mode: Iface) -> Case {
        Case::new(m, mode)
    }

    /// Every exported function but the Instantiate functions and fmi3GetVersion.
    fn functions() -> Vec<&'static str> {
        EXPORTED_FUNCTIONS
            .iter()
            .copied()
            .filter(|f| *f != "fmi3GetVersion" && !f.starts_with("fmi3Instantiate"))
            .collect()
    }
    fn pointer_args(f: &str) -> &'static [&'static str] {
        pointer_args(f)
    }
    fn zero_length_functions() -> &'static [&'static str] {
        &[
            "fmi3GetFloat64",
            "fmi3SetFloat64",
            "fmi3GetInt32",
            "fmi3SetBoolean",
            "fmi3GetUInt64",
            "fmi3GetString",
            "fmi3SetString",
            "fmi3SetDebugLogging",
        ]
    }

    /// Valid arguments: one scalar output, a fresh FMU state and its image.
    fn args(&mut self) -> Args {
        let out = self.m.vars.iter().find(|v| v.output() && v.n == 1);
        let mut a = self.no_args();
        a.vr = vec![out.expect("a scalar output").vr];
        a.nvr = 1;
        let st = &mut a.st;
        // SAFETY: live instance; valid out-pointers; the buffer holds `size` bytes.
        unsafe {
            assert_eq!(fmi3GetFMUState(self.c, &mut st.state), OK);
            assert_eq!(
                fmi3SerializedFMUStateSize(self.c, st.state, &mut st.size),
                OK
            );
            st.image = vec![0u8; st.size];
            let image = st.image.as_mut_ptr();
            assert_eq!(fmi3SerializeFMUState(self.c, st.state, image, st.size), OK);
        }
        a
    }
    fn null_arg(_: &str, name: &'static str, a: &mut Args) {
        a.null = name;
    }
    fn zero_length(a: &mut Args) {
        a.nvr = 0;
        a.vr.clear();
        a.null = "*";
    }
    fn fmu_state(a: &mut Args) -> &mut StateArgs {
        &mut a.st
    }

    fn call(&mut self, f: &str, a: &mut Args) -> Status {
        a.t = self.t;
        let s = call::call(self.c, f, a);
        if f == Self::FREE {
            self.c = null_mut();
        }
        s.into()
    }
    fn call_on(c: *mut c_void, f: &str, a: &mut Args) -> Status {
        call::call(c, f, a).into()
    }

    fn mark(&self) -> usize {
        self.log.len()
    }
    fn logged_since(&self, from: usize) -> Vec<Logged> {
        face::logged_from(&self.log.since(from), 0, |r| Logged {
            status: status_of(r.status),
            category: r.category.clone(),
            message: r.message.clone(),
            instance: None,
        })
    }

    fn initialize(&mut self) {
        self.t = 0.0;
        let init = [
            "fmi3Reset",
            "fmi3EnterInitializationMode",
            "fmi3ExitInitializationMode",
        ];
        self.run("initialize", &init).unwrap();
    }
    /// The next fmi3DoStep (CS) or fmi3EnterContinuousTimeMode (ME; fmi3GetContinuousStates
    /// is a Get, which the FMU serves in Error "for debugging").
    fn probe_error_state(&mut self) -> (&'static str, Status) {
        let f = if self.cs() {
            "fmi3DoStep"
        } else {
            "fmi3EnterContinuousTimeMode"
        };
        let mut a = self.no_args();
        (f, call::call(self.c, f, &mut a).into())
    }
    fn recover(&mut self) -> Result<(), String> {
        self.usable()
    }

    fn typed_functions(&self) -> Vec<(&'static str, Option<u32>)> {
        let scalar = |t: &str, set: bool| {
            let v = self.m.vars.iter().find(|v| {
                variables::type_name(v.ty) == t
                    && v.n == 1
                    && v.array.is_none()
                    && (!set || variables::settable(v, St::Step))
            });
            v.map(|v| v.vr)
        };
        let name = |pre: &str, t: &str| -> &'static str {
            let f = format!("fmi3{pre}{t}");
            EXPORTED_FUNCTIONS
                .iter()
                .copied()
                .find(|x| *x == f)
                .expect("a typed function")
        };
        TYPES
            .iter()
            .flat_map(|t| {
                [
                    (name("Get", t), scalar(t, false)),
                    (name("Set", t), scalar(t, true)),
                ]
            })
            .collect()
    }
    fn first_unknown_vr(&self) -> u32 {
        let t = self.m.d.trailing_vrs();
        t.first_event_indicator + t.event_indicators
    }
    fn with_vrs(a: &mut Args, vrs: Vec<u32>) {
        a.nvr = vrs.len();
        a.vr = vrs;
    }
    const SET_REAL: &'static str = "fmi3SetFloat64";
    fn read_real(&self, vr: u32) -> f64 {
        get_f64(self.c, &[vr], 1).1[0]
    }

    /// The arguments of fmi3GetOutputDerivatives as its messages name them (3.0.2 section
    /// 4.1.2).
    const DERIVATIVE_ARGS: [&'static str; 3] = ["valueReferences", "orders", "values"];
    fn derivative_functions(&self) -> Vec<(&'static str, i32, Causality)> {
        let max = self.m.d.output_derivative_order as i32;
        vec![("fmi3GetOutputDerivatives", max, Causality::Output)]
    }
    /// The scalar variables of the 3.0 view.
    fn derivative_variables(&self) -> Vec<DerVar> {
        let scalars = self.m.vars.iter().filter(|v| v.n == 1 && v.array.is_none());
        scalars
            .filter_map(|v| {
                Some(DerVar {
                    vr: v.vr,
                    causality: v.meta()?.causality,
                    real: v.ty == variables::T3::Float64,
                    name: v.name.clone(),
                })
            })
            .collect()
    }
    fn call_derivative(&mut self, _: &str, vr: u32, order: i32, _: f64) -> Status {
        let (vr, order, mut out) = ([vr], [order], [0.0]);
        let (v, o, x) = (vr.as_ptr(), order.as_ptr(), out.as_mut_ptr());
        // SAFETY: live instance; arrays of one element.
        unsafe { fmi3GetOutputDerivatives(self.c, v, 1, o, x, 1) }.into()
    }
    fn model_id_of(&self) -> &'static str {
        self.m.e.model_identifier
    }

    fn time(&self) -> f64 {
        self.t
    }
    fn step_size(&self) -> f64 {
        H
    }
    fn step_at(&mut self, tc: f64, h: f64) -> Status {
        let (mut event, mut term, mut early, mut last) = (0, 0, 0, 0.0);
        let (c, e, t, r, l) = (self.c, &mut event, &mut term, &mut early, &mut last);
        // SAFETY: live instance; local out-values.
        let s = Status::from(unsafe { fmi3DoStep(c, tc, h, 0, e, t, r, l) });
        if s <= Status::Warning {
            self.t = tc + h;
        }
        s
    }
    fn experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        self.t = start;
        // SAFETY: live instance.
        unsafe {
            fmi3Reset(self.c);
            fmi3EnterInitializationMode(
                self.c,
                u8::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                u8::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
        .into()
    }
    fn finish_init(&mut self) -> Status {
        // SAFETY: live instance.
        unsafe { fmi3ExitInitializationMode(self.c) }.into()
    }
    fn set_debug_logging(&mut self, on: u8, categories: &[*const std::ffi::c_char]) -> Status {
        let (n, p) = (categories.len(), categories.as_ptr());
        // SAFETY: `categories` holds n NULL or NUL-terminated strings.
        unsafe { fmi3SetDebugLogging(self.c, on, n, p) }.into()
    }
    fn outputs_finite(&self) -> Result<(), String> {
        self.finite_outputs("after the run")
    }

    fn states(m: &&'static Model, mode: Iface) -> Vec<St> {
        states(mode, &m.d)
    }
    fn state_name(s: St) -> &'static str {
        s.name()
    }
    fn expected(&self, mode: Iface, f: &str, s: St) -> Exp {
        match expected(mode, f, s) {
            Exp3::Legal => Exp::Legal(None),
            Exp3::Illegal => Exp::Illegal,
            Exp3::Either => Exp::Either,
        }
    }
    fn reach(&mut self, s: St, _: &str) -> Result<Args, String> {
        self.t = 0.0;
        self.run("Reset", &["fmi3Reset"])?;
        // the FMU state and its image taken in Instantiated, valid in every state
        let mut a = self.args();
        a.vr.clear();
        a.nvr = 0; // legality only; values are the other classes
        Case::reach(self, s)?;
        a.ctm = s == St::Ctm;
        Ok(a)
    }
}

shared_classes!(Case);
