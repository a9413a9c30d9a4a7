//! The FMI 2.0 face of the bad-input matrix: its functions and their pointer arguments, the
//! call adapter (`call.rs`), the checklist's state table (written independently of
//! `src/operations.rs`, and checked against it), and its own classes: mistyped value
//! references and Strings, values of inputs and parameters, fmuType, resource URIs and
//! callback structs, steps of too many internal steps and status kinds.

mod call;
pub mod instantiate;
pub mod scalars;
pub mod value_refs;
pub mod values;

use crate::derivatives::DerVar;
use crate::face::{self, Exp, Face, Logged, StateArgs, Status};
pub use call::Args;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi_core::state::MachineState;
use servo_fmu::operations::Function;
use servo_fmu::test_support::fmu::*;
use servo_fmu::test_support::matrix::ensure;
use servo_fmu::test_support::{callbacks, vr, Recorder, TOY};
use servo_model::fmus::ModelEntry;
use servo_model::variables::{Causality, VarType};
use std::ffi::{c_char, c_void};

impl From<fmi2Status> for Status {
    fn from(s: fmi2Status) -> Status {
        match s {
            fmi2Status::fmi2OK => Status::Ok,
            fmi2Status::fmi2Warning => Status::Warning,
            fmi2Status::fmi2Discard => Status::Discard,
            fmi2Status::fmi2Error => Status::Error,
            fmi2Status::fmi2Fatal => Status::Fatal,
            fmi2Status::fmi2Pending => Status::Pending,
        }
    }
}

/// The FMI 2.0 face (Co-Simulation; the Model Exchange table: tests/me_model_exchange.rs).
#[derive(Debug, Clone, Copy)]
pub struct Cs;

const STATES: [&str; 6] = [
    "Instantiated",
    "InitializationMode",
    "StepComplete",
    "StepFailed",
    "Terminated",
    "Error",
];

/// The checklist's state table (section 2), written out independently of `state.rs`:
/// one character per state of [`STATES`]: X legal, - illegal.
fn legal(f: &str) -> &'static str {
    match f {
        "fmi2SetDebugLogging" | "fmi2FreeInstance" | "fmi2Reset" => "XXXXXX",
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => "X-----",
        "fmi2ExitInitializationMode" => "-X----",
        "fmi2Terminate" => "--XX--",
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => "-XXXXX",
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => "XXX---",
        "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => "XXXXXX",
        "fmi2GetDirectionalDerivative" => "-XXXXX",
        "fmi2SetRealInputDerivatives" => "XXX---",
        "fmi2GetRealOutputDerivatives" => "--XXXX",
        "fmi2DoStep" => "--X---",
        "fmi2CancelStep" => "------",
        "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => "--XXX-",
        "fmi2GetTypesPlatform" => "XXXXXX",
        // Model Exchange functions: legal in no Co-Simulation state (the ME table is
        // checked in tests/me_model_exchange.rs)
        "fmi2EnterEventMode"
        | "fmi2NewDiscreteStates"
        | "fmi2EnterContinuousTimeMode"
        | "fmi2CompletedIntegratorStep"
        | "fmi2SetTime"
        | "fmi2SetContinuousStates"
        | "fmi2GetDerivatives"
        | "fmi2GetEventIndicators"
        | "fmi2GetContinuousStates"
        | "fmi2GetNominalsOfContinuousStates" => "------",
        _ => panic!("{f}"),
    }
}

/// The pointer arguments of each function that the FMU must check (NULL with n > 0).
fn pointer_args(f: &str) -> &'static [&'static str] {
    match f {
        "fmi2SetDebugLogging" => &["categories"],
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" | "fmi2SetReal"
        | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => &["vr", "value"],
        "fmi2GetFMUstate" | "fmi2SetFMUstate" | "fmi2FreeFMUstate" => &["FMUstate"],
        "fmi2SerializedFMUstateSize" => &["FMUstate", "size"],
        "fmi2SerializeFMUstate" => &["FMUstate", "serializedState"],
        "fmi2DeSerializeFMUstate" => &["serializedState", "FMUstate"],
        "fmi2SetRealInputDerivatives" | "fmi2GetRealOutputDerivatives" => &["vr", "order", "value"],
        "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => &["value"],
        // Model Exchange
        "fmi2NewDiscreteStates" => &["eventInfo"],
        "fmi2CompletedIntegratorStep" => &["enterEventMode", "terminateSimulation"],
        "fmi2SetContinuousStates" | "fmi2GetContinuousStates" => &["x"],
        "fmi2GetDerivatives" => &["derivatives"],
        "fmi2GetEventIndicators" => &["eventIndicators"],
        "fmi2GetNominalsOfContinuousStates" => &["x_nominal"],
        _ => &[],
    }
}

/// The independent table agrees with the layer's table (the matrix then checks the FMU
/// against the independent one).
pub fn table_agrees_with_operations() {
    let ms = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepFailed,
        MachineState::Terminated,
        MachineState::Error,
    ];
    for f in <Fmu as Face>::functions() {
        let Some(func) = Function::ALL
            .iter()
            .find(|x| x.fmi2().name == f && !x.fmi2().cs.is_empty())
        else {
            continue;
        };
        for (i, s) in ms.iter().enumerate() {
            assert_eq!(
                func.fmi2().cs.contains(*s),
                legal(f).as_bytes()[i] == b'X',
                "{f} in {s}"
            );
        }
    }
}

/// Drives `fmu` into a StepFailed state: the models' own failure modes with extreme (legal)
/// inputs or gains (the toy: its barrier y_max made small).
fn enter_step_failed(fmu: &mut Fmu) -> bool {
    fmu.reset();
    if std::ptr::eq(fmu.entry, &TOY) {
        fmu.set_real(&[vr::Y_MAX], &[0.01]);
        fmu.init();
        fmu.set_real(&[vr::U], &[50.0]);
        return fmu.step(0.1) == DISCARD;
    }
    let find = |fmu: &Fmu, n: &str| {
        fmu.desc
            .variables
            .iter()
            .find(|v| v.meta.name == n)
            .map(|v| v.vr)
    };
    let input = ["F_load", "x_meas"].into_iter().find_map(|n| find(fmu, n));
    if let Some(vr) = input {
        fmu.init();
        fmu.set_real(&[vr], &[1e300]);
        return (0..50).any(|_| fmu.step(fmu.h) == DISCARD);
    }
    // no input: a legal but extreme parameter (at the max of its declared range: a flow
    // error or a reference far beyond the constraints) drives an error across its barrier
    for n in [
        "disturbance.w_amp",
        "reference.Ad",
        "adapt.Theta1",
        "gain.gamma1",
    ] {
        let Some(vr) = find(fmu, n) else { continue };
        let x = fmu.desc.variables[vr as usize].meta.max.unwrap_or(1e300);
        fmu.reset();
        fmu.set_real(&[vr], &[x]);
        if [fmu.setup(), fmu.enter(), fmu.exit()]
            .iter()
            .all(|&s| s <= WARNING)
            && (0..50).any(|_| fmu.step(fmu.h) == DISCARD)
        {
            return true;
        }
    }
    false
}

/// The logged error of an FMI 2.0-only case: the last record is an error naming `func`
/// and containing `needle`.
pub fn logged_error(fmu: &Fmu, func: &str, needle: &str) -> Result<(), String> {
    let Some(r) = fmu.rec.all().last().cloned() else {
        return Err("nothing logged".into());
    };
    ensure(
        r.status == ERROR
            && r.category == "logStatusError"
            && r.message.starts_with(&format!("{func}: "))
            && r.message.contains(needle),
        || {
            format!(
                "logged {:?} {} '{}', expected '{func}: ...{needle}...'",
                r.status, r.category, r.message
            )
        },
    )
}

/// `status` is fmi2Error, the last record an error naming `func` and containing `needle`,
/// the instance is in state Error, and Reset makes it usable again.
pub fn refused(fmu: &mut Fmu, status: fmi2Status, func: &str, needle: &str) -> Result<(), String> {
    ensure(status == ERROR, || {
        format!("status {status:?}, expected fmi2Error")
    })?;
    logged_error(fmu, func, needle)?;
    face::in_error(fmu)?;
    fmu.usable(3)
}

impl Face for Fmu {
    const VERSION: &'static str = "FMI 2.0";
    /// The eight shared classes and value_refs, values, instantiate, scalars.
    const CLASSES: usize = 12;
    const FREE: &'static str = "fmi2FreeInstance";
    const INSTANCE_FREE: &'static [&'static str] = &["fmi2GetTypesPlatform"];
    const FMU_STATE_FNS: [&'static str; 6] = [
        "fmi2SetFMUstate",
        "fmi2GetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
    ];
    const STEP_FN: &'static str = "fmi2DoStep";
    const EXPERIMENT_FN: &'static str = "fmi2SetupExperiment";
    const EXIT_INIT_FN: &'static str = "fmi2ExitInitializationMode";
    const LOGGING_FN: &'static str = "fmi2SetDebugLogging";
    const INSTANTIATE_FN: &'static str = "fmi2Instantiate";
    const TOKEN_ARG: &'static str = "fmuGUID";
    const TOKEN_NAME: &'static str = "GUID";
    type Model = &'static ModelEntry;
    type Mode = Cs;
    type State = &'static str;
    type Args = Args;

    fn models() -> Vec<&'static ModelEntry> {
        real_models().iter().collect()
    }
    fn state_models() -> Vec<&'static ModelEntry> {
        let mut models = Self::models();
        models.push(&TOY);
        models
    }
    fn model_id(m: &&'static ModelEntry) -> &'static str {
        m.model_identifier
    }
    fn modes() -> Vec<Cs> {
        vec![Cs]
    }
    fn token(m: &&'static ModelEntry) -> String {
        m.guid().to_owned()
    }
    fn instantiate_raw(
        m: &&'static ModelEntry,
        name: Option<&[u8]>,
        token: Option<&[u8]>,
        logger: bool,
    ) -> Result<Fmu, Vec<Logged>> {
        let rec = Box::<Recorder>::default();
        let cb = logger.then(|| callbacks(&rec));
        let c = instantiate::raw(name, fmi2CoSimulation, token, None, cb.as_ref());
        let desc = (m.describe)();
        let h = desc.info.default_experiment.step_size;
        let fmu = Fmu {
            c,
            rec,
            entry: m,
            desc,
            t: 0.0,
            h,
        };
        if c.is_null() {
            Err(fmu.logged_since(0))
        } else {
            Ok(fmu)
        }
    }
    fn open(m: &&'static ModelEntry, _: Cs) -> Fmu {
        Fmu::new(m)
    }

    /// Every exported function but fmi2Instantiate (its own class) and fmi2GetVersion
    /// (instance-free: fmi2GetTypesPlatform stays in as the instance-free probe).
    fn functions() -> Vec<&'static str> {
        EXPORTED_FUNCTIONS
            .iter()
            .copied()
            .filter(|f| !matches!(*f, "fmi2Instantiate" | "fmi2GetVersion"))
            .collect()
    }
    fn pointer_args(f: &str) -> &'static [&'static str] {
        pointer_args(f)
    }
    fn zero_length_functions() -> &'static [&'static str] {
        &[
            "fmi2GetReal",
            "fmi2SetReal",
            "fmi2GetInteger",
            "fmi2SetBoolean",
            "fmi2GetString",
            "fmi2SetString",
            "fmi2SetDebugLogging",
        ]
    }

    fn args(&mut self) -> Args {
        Args::valid(self)
    }
    fn null_arg(f: &str, name: &'static str, a: &mut Args) {
        a.null = name;
        let typed =
            (f.starts_with("fmi2Get") && !f.ends_with("Status")) || f.starts_with("fmi2Set");
        if typed && (f.ends_with("Integer") || f.ends_with("Boolean") || f.ends_with("String")) {
            a.vr = vec![u32::MAX]; // the NULL check comes first
        }
    }
    fn zero_length(a: &mut Args) {
        a.nvr = 0;
        a.vr.clear();
        a.cats.clear();
        a.null = "vr";
    }
    fn fmu_state(a: &mut Args) -> &mut StateArgs {
        &mut a.st
    }

    fn call(&mut self, f: &str, a: &mut Args) -> Status {
        let s = call::call(self.c, self.t, f, a);
        if f == Self::FREE {
            self.c = std::ptr::null_mut();
        }
        s.into()
    }
    fn call_on(c: *mut c_void, f: &str, a: &mut Args) -> Status {
        call::call(c, 0.0, f, a).into()
    }

    fn mark(&self) -> usize {
        self.rec.all().len()
    }
    fn logged_since(&self, from: usize) -> Vec<Logged> {
        face::logged_from(&self.rec.all(), from, |r| Logged {
            status: r.status.into(),
            category: r.category.clone(),
            message: r.message.clone(),
            instance: Some(r.instance.clone()),
        })
    }

    /// (Starts a new log: the recorder copies all its records on every read.)
    fn initialize(&mut self) {
        self.rec.clear();
        self.init();
    }
    fn probe_error_state(&mut self) -> (&'static str, Status) {
        ("fmi2DoStep", self.step(self.h).into())
    }
    fn recover(&mut self) -> Result<(), String> {
        self.usable(2)
    }

    fn typed_functions(&self) -> Vec<(&'static str, Option<u32>)> {
        value_refs::TYPED
            .iter()
            .map(|&f| {
                let causality = f.starts_with("fmi2Set").then_some(Causality::Input);
                let valid = match value_refs::type_of(f) {
                    Some(ty) => self.vrs(ty, causality).first().copied(),
                    None => None, // no String variables
                };
                (f, valid)
            })
            .collect()
    }
    fn first_unknown_vr(&self) -> u32 {
        self.desc.variables.len() as u32
    }
    fn with_vrs(a: &mut Args, vrs: Vec<u32>) {
        a.nvr = vrs.len();
        a.vr = vrs;
        a.reals = vec![0.5; a.nvr];
        a.ints = vec![1; a.nvr];
        a.strs = vec![c"x".as_ptr(); a.nvr];
    }
    const SET_REAL: &'static str = "fmi2SetReal";
    fn read_real(&self, vr: u32) -> f64 {
        self.get_real(&[vr]).1[0]
    }

    const DERIVATIVE_ARGS: [&'static str; 3] = ["vr", "order", "value"];
    fn derivative_functions(&self) -> Vec<(&'static str, i32, Causality)> {
        vec![
            (
                "fmi2SetRealInputDerivatives",
                self.desc.input_derivative_order as i32,
                Causality::Input,
            ),
            (
                "fmi2GetRealOutputDerivatives",
                self.desc.output_derivative_order as i32,
                Causality::Output,
            ),
        ]
    }
    fn derivative_variables(&self) -> Vec<DerVar> {
        let vars = self.desc.variables.iter();
        vars.map(|v| DerVar {
            vr: v.vr,
            causality: v.meta.causality,
            real: v.var_type == VarType::Real,
            name: v.meta.name.to_owned(),
        })
        .collect()
    }
    fn call_derivative(&mut self, f: &str, vr: u32, order: i32, value: f64) -> Status {
        let (vr, order, mut value) = ([vr], [order], [value]);
        // SAFETY: live instance; arrays of one element.
        unsafe {
            if f == "fmi2SetRealInputDerivatives" {
                fmi2SetRealInputDerivatives(self.c, vr.as_ptr(), 1, order.as_ptr(), value.as_ptr())
            } else {
                let out = value.as_mut_ptr();
                fmi2GetRealOutputDerivatives(self.c, vr.as_ptr(), 1, order.as_ptr(), out)
            }
        }
        .into()
    }
    fn model_id_of(&self) -> &'static str {
        self.id()
    }

    fn time(&self) -> f64 {
        self.t
    }
    fn step_size(&self) -> f64 {
        self.h
    }
    fn step_at(&mut self, tc: f64, h: f64) -> Status {
        // SAFETY: live instance.
        let s = unsafe { fmi2DoStep(self.c, tc, h, fmi2False) };
        if s <= WARNING {
            self.t = tc + h;
        }
        s.into()
    }
    fn experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        self.reset();
        self.t = start;
        let defined = (tolerance.is_some() as i32, stop.is_some() as i32);
        let (tol, stop) = (tolerance.unwrap_or(0.0), stop.unwrap_or(0.0));
        // SAFETY: live instance.
        unsafe { fmi2SetupExperiment(self.c, defined.0, tol, start, defined.1, stop) }.into()
    }
    fn finish_init(&mut self) -> Status {
        Status::from(self.enter()).max(self.exit().into())
    }
    fn set_debug_logging(&mut self, on: u8, categories: &[*const c_char]) -> Status {
        let (n, p) = (categories.len(), categories.as_ptr());
        // SAFETY: `categories` holds n NULL or NUL-terminated strings.
        unsafe { fmi2SetDebugLogging(self.c, i32::from(on), n, p) }.into()
    }
    fn outputs_finite(&self) -> Result<(), String> {
        let bad = self.non_finite_outputs();
        ensure(bad.is_empty(), || format!("non-finite outputs {bad:?}"))
    }

    fn states(_: &&'static ModelEntry, _: Cs) -> Vec<&'static str> {
        STATES.to_vec()
    }
    fn state_name(s: &'static str) -> &'static str {
        s
    }
    fn expected(&self, _: Cs, f: &str, s: &'static str) -> Exp {
        // the derivative functions: capabilities of some models only (their metadata);
        // where not offered: fmi2Error in every state
        let unsupported = match f {
            "fmi2GetDirectionalDerivative" => !self.desc.directional_derivatives,
            "fmi2CancelStep" => true,
            "fmi2SetRealInputDerivatives" => self.desc.input_derivative_order == 0,
            "fmi2GetRealOutputDerivatives" => self.desc.output_derivative_order == 0,
            _ => false,
        };
        let i = STATES.iter().position(|x| *x == s).expect("a state");
        if unsupported {
            Exp::Unsupported
        } else if legal(f).as_bytes()[i] == b'X' {
            Exp::Legal(Some(match f {
                "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => {
                    &[Status::Discard]
                }
                "fmi2ExitInitializationMode" | "fmi2DoStep" => &[Status::Ok, Status::Warning],
                _ => &[Status::Ok],
            }))
        } else {
            Exp::Illegal
        }
    }
    fn reach(&mut self, s: &'static str, f: &str) -> Result<Args, String> {
        // a state and its image taken in StepComplete, valid in every state
        self.rec.clear();
        self.init();
        self.step(self.h);
        let mut a = Args::valid(self);
        self.reset();
        match s {
            "Instantiated" => {}
            "InitializationMode" => {
                self.setup();
                self.enter();
            }
            "StepFailed" => ensure(enter_step_failed(self), || "no StepFailed".into())?,
            _ => {
                self.init();
                self.step(self.h);
                match s {
                    "Terminated" => ensure(self.terminate() == OK, || "Terminate".into())?,
                    "Error" => ensure(self.step(-1.0) == ERROR, || "no Error".into())?,
                    _ => {}
                }
            }
        }
        a.nvr = 0; // legality only; values are other classes
        a.kind = if f == "fmi2GetBooleanStatus" {
            fmi2Terminated
        } else {
            fmi2LastSuccessfulTime
        };
        Ok(a)
    }
}

shared_classes!(Fmu);

#[test]
fn state_table_agrees_with_operations() {
    table_agrees_with_operations();
}
