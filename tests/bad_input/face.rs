//! What differs between the two FMI faces, as far as the bad-input matrix needs it: the
//! [`Face`] trait (implemented in `fmi2/` and `fmi3/`), the one status enum both map onto,
//! and the assertions every case class shares (refused with a message, in state Error,
//! usable after Reset).

use servo_fmu::test_support::matrix::ensure;
use std::ffi::c_void;
use std::fmt;

/// The status codes of both versions (FMI 3.0 has no Pending).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
}

/// One logged message: its status, category and text.
#[derive(Debug, Clone)]
pub struct Logged {
    pub status: Status,
    pub category: String,
    pub message: String,
    /// The instance name the logger received (FMI 2.0; FMI 3.0's logger gets none).
    pub instance: Option<String>,
}

/// The FMU-state arguments of a call (the same shape in both versions: opaque pointers and
/// a serialized image).
pub struct StateArgs {
    /// The state passed in (Set, Size, Serialize; Free frees a copy of it in `slot`).
    pub state: *mut c_void,
    /// The out-slot of Get and Deserialize (and the in/out pointer of Free).
    pub slot: *mut c_void,
    /// A serialized image (Serialize writes into it, Deserialize reads it).
    pub image: Vec<u8>,
    /// The size passed with `image`.
    pub size: usize,
}

/// What the standard says of a call in a state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exp {
    /// Legal; the statuses it may return (`None`: any, an Error then leaves state Error).
    Legal(Option<&'static [Status]>),
    /// An illegal call: fmi*Error, "illegal call in state ...", state Error.
    Illegal,
    /// A capability this FMU does not offer: fmi*Error "not supported by this FMU" in every
    /// state.
    Unsupported,
    /// The text names no state: served or refused as illegal.
    Either,
}

/// One FMI version's face: its functions and their arguments, the adapter onto its C
/// exports, its state table, and how an instance of it is driven, read and recovered.
pub trait Face: Sized {
    /// "FMI 2.0" or "FMI 3.0" (in the printed totals).
    const VERSION: &'static str;
    /// The number of case classes run for this face (the shared ones and its own): the
    /// last one to finish prints the face's total.
    const CLASSES: usize;
    /// The function that frees an instance (its call ends the case).
    const FREE: &'static str;
    /// Exported functions in [`Face::functions`] that take no instance.
    const INSTANCE_FREE: &'static [&'static str];
    /// The FMU-state functions: Set, Get, Free, Size, Serialize, Deserialize.
    const FMU_STATE_FNS: [&'static str; 6];
    /// DoStep, the function that takes the experiment (FMI 2.0: fmi2SetupExperiment; FMI
    /// 3.0: fmi3EnterInitializationMode), ExitInitializationMode, SetDebugLogging.
    const STEP_FN: &'static str;
    const EXPERIMENT_FN: &'static str;
    const EXIT_INIT_FN: &'static str;
    const LOGGING_FN: &'static str;
    /// The Instantiate function of [`Face::modes`]`[0]`, its token argument and what its
    /// messages call the token.
    const INSTANTIATE_FN: &'static str;
    const TOKEN_ARG: &'static str;
    const TOKEN_NAME: &'static str;
    /// A model under test (what the face needs to know about it across cases).
    type Model;
    /// An interface to instantiate (FMI 2.0: Co-Simulation; FMI 3.0: CS with and without
    /// Event Mode, Model Exchange).
    type Mode: Copy + fmt::Debug;
    /// A state of the state table.
    type State: Copy + fmt::Debug;
    /// Valid (or deliberately bad) arguments of every function.
    type Args;

    /// The models of most classes.
    fn models() -> Vec<Self::Model>;
    /// The models of every call in every state and of the derivatives (FMI 2.0: with the
    /// toy model, for the states the real models reach only with effort).
    fn state_models() -> Vec<Self::Model> {
        Self::models()
    }
    fn model_id(m: &Self::Model) -> &'static str;
    fn modes() -> Vec<Self::Mode>;
    /// The interface the NULL-argument cases of `f` run on.
    fn mode_for(_f: &str) -> Self::Mode {
        Self::modes()[0]
    }
    /// The instantiation token (the GUID) of `m`.
    fn token(m: &Self::Model) -> String;
    /// Instantiates `m` ([`Face::modes`]`[0]`) with a raw name and token (NULL: `None`),
    /// with a logger or without: the instance, or what was logged.
    fn instantiate_raw(
        m: &Self::Model,
        name: Option<&[u8]>,
        token: Option<&[u8]>,
        logger: bool,
    ) -> Result<Self, Vec<Logged>>;
    /// A fresh instance of `m`, in state Instantiated.
    fn open(m: &Self::Model, mode: Self::Mode) -> Self;

    /// Every exported function but the Instantiate functions and GetVersion.
    fn functions() -> Vec<&'static str>;
    /// The pointer arguments of `f` the FMU checks (NULL with n > 0).
    fn pointer_args(f: &str) -> &'static [&'static str];
    /// The functions whose arrays may be NULL with n = 0.
    fn zero_length_functions() -> &'static [&'static str];

    /// Valid arguments for this instance (a fresh FMU state of it, its image).
    fn args(&mut self) -> Self::Args;
    /// `a` with `name` passed as NULL (and, if needed, a value reference that would be
    /// refused later, so the NULL check must come first).
    fn null_arg(f: &str, name: &'static str, a: &mut Self::Args);
    /// `a` with zero-length arrays passed as NULL.
    fn zero_length(a: &mut Self::Args);
    fn fmu_state(a: &mut Self::Args) -> &mut StateArgs;

    /// Calls `f` on this instance with `a` (the FREE function leaves no instance behind).
    fn call(&mut self, f: &str, a: &mut Self::Args) -> Status;
    /// Calls `f` on a component pointer that may be no instance at all.
    fn call_on(c: *mut c_void, f: &str, a: &mut Self::Args) -> Status;

    /// The position in the log (for [`Face::logged_since`]).
    fn mark(&self) -> usize;
    fn logged_since(&self, from: usize) -> Vec<Logged>;

    /// Reset and initialise (FMI 2.0: StepComplete; FMI 3.0: out of Initialization Mode).
    fn initialize(&mut self);
    /// Calls the function that shows state Error ("illegal call in state Error"): its name
    /// and status.
    fn probe_error_state(&mut self) -> (&'static str, Status);
    /// Reset, a full initialisation and a short run with finite outputs.
    fn recover(&mut self) -> Result<(), String>;

    /// The typed Get and Set functions, each with a valid value reference of its type
    /// (for a Set: one settable after [`Face::initialize`]) where the model has one.
    fn typed_functions(&self) -> Vec<(&'static str, Option<u32>)>;
    /// The first value reference beyond the model's (unknown from here on).
    fn first_unknown_vr(&self) -> u32;
    /// `a` with the value references `vrs` (and as many values).
    fn with_vrs(a: &mut Self::Args, vrs: Vec<u32>);
    /// The real (Float64) Set function, and one real value read back.
    const SET_REAL: &'static str;
    fn read_real(&self, vr: u32) -> f64;

    /// The names the derivative functions' messages give their value reference, order and
    /// value arguments.
    const DERIVATIVE_ARGS: [&'static str; 3];
    /// The derivative functions with the declared maximum order and the causality they
    /// serve (FMI 2.0: input and output derivatives; FMI 3.0: output derivatives).
    fn derivative_functions(&self) -> Vec<(&'static str, i32, servo_model::variables::Causality)>;
    /// The variables the derivative functions are tried on.
    fn derivative_variables(&self) -> Vec<crate::derivatives::DerVar>;
    /// `f` with one value reference, order and value (Get: the value is an out-value).
    fn call_derivative(&mut self, f: &str, vr: u32, order: i32, value: f64) -> Status;
    /// The model identifier of this instance.
    fn model_id_of(&self) -> &'static str;

    /// The FMU's time and its default communication step.
    fn time(&self) -> f64;
    fn step_size(&self) -> f64;
    /// DoStep from `tc` over `h` (the time advances when it succeeds).
    fn step_at(&mut self, tc: f64, h: f64) -> Status;
    /// Reset, then the experiment (tolerance, start time, stop time): the status of
    /// [`Face::EXPERIMENT_FN`].
    fn experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status;
    /// From the experiment to the first step: the worst status.
    fn finish_init(&mut self) -> Status;
    fn set_debug_logging(&mut self, on: u8, categories: &[*const std::ffi::c_char]) -> Status;
    /// Every output finite.
    fn outputs_finite(&self) -> Result<(), String>;

    /// The states `mode` reaches by legal calls.
    fn states(m: &Self::Model, mode: Self::Mode) -> Vec<Self::State>;
    fn state_name(s: Self::State) -> &'static str;
    /// The independent state table: what `f` in `s` must do (on this instance: some
    /// capabilities depend on the model).
    fn expected(&self, mode: Self::Mode, f: &str, s: Self::State) -> Exp;
    /// Drives this instance (from any state: it starts with a Reset) into `s` and returns arguments valid there for `f` (no
    /// value references: legality only).
    fn reach(&mut self, s: Self::State, f: &str) -> Result<Self::Args, String>;
}

/// The records of `all` from `from` on, as [`Logged`].
pub fn logged_from<R>(all: &[R], from: usize, f: impl Fn(&R) -> Logged) -> Vec<Logged> {
    all[from.min(all.len())..].iter().map(f).collect()
}

/// The errors logged since `from`.
pub fn errors_since<F: Face>(k: &F, from: usize) -> Vec<Logged> {
    k.logged_since(from)
        .into_iter()
        .filter(|r| r.status >= Status::Error)
        .collect()
}

/// The first error since `from` is logged with category logStatusError, starts with
/// `func: ` and contains every needle.
pub fn logged_error<F: Face>(
    k: &F,
    from: usize,
    func: &str,
    needles: &[&str],
) -> Result<(), String> {
    let errs = errors_since(k, from);
    let Some(first) = errs.first() else {
        return Err(format!("no error logged, expected '{func}: ...'"));
    };
    ensure(
        first.category == "logStatusError"
            && first.message.starts_with(&format!("{func}: "))
            && needles.iter().all(|n| first.message.contains(n)),
        || {
            format!(
                "logged {errs:?}, expected '{func}: ...{}...'",
                needles.join("...")
            )
        },
    )
}

/// The instance is in state Error: the probe is an illegal call in state Error.
pub fn in_error<F: Face>(k: &mut F) -> Result<(), String> {
    let from = k.mark();
    let (f, s) = k.probe_error_state();
    let errs = errors_since(k, from);
    let want = format!("{f}: illegal call in state Error");
    ensure(
        s == Status::Error && errs.first().is_some_and(|m| m.message.starts_with(&want)),
        || format!("not in state Error afterwards ({f} gave {s:?}, {errs:?})"),
    )
}

/// `status` is Error, an error naming `func` and every needle was logged since `from`, the
/// instance is in state Error, and Reset makes it usable again.
pub fn refused<F: Face>(
    k: &mut F,
    from: usize,
    status: Status,
    func: &str,
    needles: &[&str],
) -> Result<(), String> {
    ensure(status == Status::Error, || {
        format!(
            "status {status:?}, expected Error ({:?})",
            errors_since(k, from)
        )
    })?;
    logged_error(k, from, func, needles)?;
    in_error(k)?;
    k.recover()
}
