//! The bad-input matrix: every exported function × every class of bad argument that applies,
//! on every FMU model, generated from tables (the model's variable table, a per-function list
//! of pointer arguments, an independent copy of the checklist's state table).
//!
//! Each case asserts the exact status, that an error was logged (category logStatusError,
//! message starting with the function's name and naming the culprit), and afterwards that the
//! instance reports itself in state Error (the next DoStep is an "illegal call in state Error")
//! and is usable again after fmi2Reset (full initialisation and a run with finite outputs).
//!
//! Not testable from C, hence not here: an `nvr` larger than the array really is (the FMU
//! cannot know an array's length; that is the caller's contract, as for every C API) — the
//! matrix instead passes large, valid arrays of unknown value references; dangling or freed
//! component / FMU-state pointers (undefined behaviour for any C library).
//!
//! Denormals and huge finite values are legal floats: Set accepts them unless they violate a
//! declared min/max; physically impossible values are refused by the model's validation at
//! fmi2ExitInitializationMode (fmi2Error naming the parameter); whatever passes validation
//! ends every step in a defined status (OK/Warning with finite outputs, or Discard with
//! fmi2Terminated = true and a message). A GetReal that would return a non-finite number
//! returns fmi2Warning with a message (possible only after a Discard).

mod common;

use common::fmu::*;
use common::*;
use servo_fmu::fmi2::state::{Function, MachineState};
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::test_support::matrix::{ensure, Matrix};
use servo_model::fmus::ModelEntry;
use servo_model::variables::{Causality, VarType};
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

/// `status` is fmi2Error, an error naming `func` and containing `needle` was logged last, the
/// instance is in state Error, and Reset makes it usable again.
fn refused(fmu: &mut Fmu, status: fmi2Status, func: &str, needle: &str) -> Result<(), String> {
    ensure(status == ERROR, || {
        format!("status {status:?}, expected fmi2Error")
    })?;
    logged_error(fmu, func, needle)?;
    in_error_state(fmu)?;
    fmu.usable(3)
}

fn logged_error(fmu: &Fmu, func: &str, needle: &str) -> Result<(), String> {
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

fn in_error_state(fmu: &mut Fmu) -> Result<(), String> {
    fmu.rec.clear();
    let s = fmu.step(fmu.h);
    ensure(
        s == ERROR && fmu.rec.contains("illegal call in state Error"),
        || {
            format!(
                "not in state Error afterwards (DoStep gave {s:?}, {:?})",
                fmu.rec.all()
            )
        },
    )
}

/// GetReal of every output: non-finite values only with fmi2Warning and a message.
fn outputs_defined(fmu: &Fmu) -> Result<(), String> {
    let vrs = fmu.outputs();
    fmu.rec.clear();
    let (s, v) = fmu.get_real(&vrs);
    let bad: Vec<_> = vrs
        .iter()
        .zip(&v)
        .filter(|(_, x)| !x.is_finite())
        .map(|(&r, x)| format!("{} = {x}", fmu.name_of(r)))
        .collect();
    if bad.is_empty() {
        ensure(s <= WARNING, || {
            format!("GetReal of the outputs gave {s:?}")
        })
    } else {
        ensure(
            s == WARNING && fmu.rec.contains("is not a finite number"),
            || format!("non-finite outputs {bad:?} returned with {s:?} and no message"),
        )
    }
}

// ===== the functions and their arguments ==================================================

/// Every exported function but fmi2Instantiate (its own class) and fmi2GetVersion
/// (instance-free: fmi2GetTypesPlatform stays in as the instance-free probe).
fn funcs() -> impl Iterator<Item = &'static str> {
    servo_fmu::fmi2::EXPORTED_FUNCTIONS
        .iter()
        .copied()
        .filter(|f| !matches!(*f, "fmi2Instantiate" | "fmi2GetVersion"))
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

/// Arguments of one call; `null` names the pointer argument to pass as NULL.
struct Args {
    vr: Vec<u32>,
    nvr: usize,
    reals: Vec<f64>,
    ints: Vec<i32>,
    strs: Vec<fmi2String>,
    cats: Vec<fmi2String>,
    state: fmi2FMUstate,
    slot: fmi2FMUstate,
    image: Vec<u8>,
    size: usize,
    kind: fmi2StatusKind,
    h: f64,
    null: &'static str,
    /// Model Exchange: room for the continuous states and the event indicators.
    xs: Vec<f64>,
    zs: Vec<f64>,
}

impl Args {
    /// Valid arguments for `fmu` (a fresh FMU state of it, its image, one output VR).
    fn valid(fmu: &mut Fmu) -> Args {
        let out = fmu.outputs()[0];
        let mut state: fmi2FMUstate = null_mut();
        // SAFETY: live instance, writable slot.
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, OK);
        let mut size = 0;
        // SAFETY: live instance and state.
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(fmu.c, state, &mut size) },
            OK
        );
        let mut image = vec![0u8; size];
        // SAFETY: buffer of `size` bytes.
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(fmu.c, state, image.as_mut_ptr() as *mut c_char, size) },
            OK
        );
        Args {
            vr: vec![out],
            nvr: 1,
            reals: vec![0.0],
            ints: vec![0],
            strs: vec![c"".as_ptr()],
            cats: vec![c"logEvents".as_ptr()],
            state,
            slot: null_mut(),
            image,
            size,
            kind: fmi2LastSuccessfulTime,
            h: fmu.h,
            null: "",
            xs: vec![0.0; fmu.desc.me.states.len()],
            zs: vec![0.0; fmu.desc.me.event_indicators.len()],
        }
    }
}

fn p<T>(nul: &str, name: &str, v: *const T) -> *const T {
    if nul == name {
        null()
    } else {
        v
    }
}
fn pm<T>(nul: &str, name: &str, v: *mut T) -> *mut T {
    if nul == name {
        null_mut()
    } else {
        v
    }
}

/// Calls exported function `f` on `c` with `a`. FreeInstance returns OK (it is void).
fn call(c: fmi2Component, t: f64, f: &str, a: &mut Args) -> fmi2Status {
    let n = a.nvr;
    let nul = a.null;
    let vr = p(nul, "vr", a.vr.as_ptr());
    let mut st = OK;
    let mut r = 0.0;
    let mut i = 0;
    let mut sp: fmi2String = null();
    let mut size = 0usize;
    // SAFETY: every non-NULL pointer points to live memory with room for `n` elements (the
    // Args vectors hold at least `nvr` elements; see the callers); states are live.
    unsafe {
        match f {
            "fmi2SetDebugLogging" => {
                fmi2SetDebugLogging(c, 1, a.cats.len(), p(nul, "categories", a.cats.as_ptr()))
            }
            "fmi2FreeInstance" => {
                fmi2FreeInstance(c);
                OK
            }
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2GetReal" => fmi2GetReal(c, vr, n, pm(nul, "value", a.reals.as_mut_ptr())),
            "fmi2GetInteger" => fmi2GetInteger(c, vr, n, pm(nul, "value", a.ints.as_mut_ptr())),
            "fmi2GetBoolean" => fmi2GetBoolean(c, vr, n, pm(nul, "value", a.ints.as_mut_ptr())),
            "fmi2GetString" => fmi2GetString(c, vr, n, pm(nul, "value", a.strs.as_mut_ptr())),
            "fmi2SetReal" => fmi2SetReal(c, vr, n, p(nul, "value", a.reals.as_ptr())),
            "fmi2SetInteger" => fmi2SetInteger(c, vr, n, p(nul, "value", a.ints.as_ptr())),
            "fmi2SetBoolean" => fmi2SetBoolean(c, vr, n, p(nul, "value", a.ints.as_ptr())),
            "fmi2SetString" => fmi2SetString(c, vr, n, p(nul, "value", a.strs.as_ptr())),
            "fmi2GetFMUstate" => fmi2GetFMUstate(c, pm(nul, "FMUstate", &mut a.slot)),
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, pm(nul, "FMUstate", a.state)),
            "fmi2FreeFMUstate" => {
                a.slot = a.state;
                let s = fmi2FreeFMUstate(c, pm(nul, "FMUstate", &mut a.slot));
                if s == OK {
                    a.state = null_mut(); // freed
                }
                s
            }
            "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(
                c,
                pm(nul, "FMUstate", a.state),
                pm(nul, "size", &mut size),
            ),
            "fmi2SerializeFMUstate" => fmi2SerializeFMUstate(
                c,
                pm(nul, "FMUstate", a.state),
                pm(nul, "serializedState", a.image.as_mut_ptr() as *mut c_char),
                a.size,
            ),
            "fmi2DeSerializeFMUstate" => fmi2DeSerializeFMUstate(
                c,
                p(nul, "serializedState", a.image.as_ptr() as *const c_char),
                a.size,
                pm(nul, "FMUstate", &mut a.slot),
            ),
            "fmi2GetDirectionalDerivative" => fmi2GetDirectionalDerivative(
                c,
                vr,
                n,
                vr,
                n,
                a.reals.as_ptr(),
                a.reals.as_mut_ptr(),
            ),
            "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivatives(
                c,
                vr,
                n,
                p(nul, "order", a.ints.as_ptr()),
                p(nul, "value", a.reals.as_ptr()),
            ),
            "fmi2GetRealOutputDerivatives" => fmi2GetRealOutputDerivatives(
                c,
                vr,
                n,
                p(nul, "order", a.ints.as_ptr()),
                pm(nul, "value", a.reals.as_mut_ptr()),
            ),
            "fmi2DoStep" => fmi2DoStep(c, t, a.h, 0),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => fmi2GetStatus(c, a.kind, pm(nul, "value", &mut st)),
            "fmi2GetRealStatus" => fmi2GetRealStatus(c, a.kind, pm(nul, "value", &mut r)),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, a.kind, pm(nul, "value", &mut i)),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, a.kind, pm(nul, "value", &mut i)),
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, a.kind, pm(nul, "value", &mut sp)),
            "fmi2GetTypesPlatform" => {
                assert!(!fmi2GetTypesPlatform().is_null() && !fmi2GetVersion().is_null());
                OK
            }
            // Model Exchange
            "fmi2EnterEventMode" => fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => {
                let mut info = fmi2EventInfo::default();
                fmi2NewDiscreteStates(c, pm(nul, "eventInfo", &mut info))
            }
            "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => {
                let (mut e, mut s) = (0, 0);
                fmi2CompletedIntegratorStep(
                    c,
                    1,
                    pm(nul, "enterEventMode", &mut e),
                    pm(nul, "terminateSimulation", &mut s),
                )
            }
            "fmi2SetTime" => fmi2SetTime(c, t),
            "fmi2SetContinuousStates" => {
                fmi2SetContinuousStates(c, p(nul, "x", a.xs.as_ptr()), a.xs.len())
            }
            "fmi2GetContinuousStates" => {
                fmi2GetContinuousStates(c, pm(nul, "x", a.xs.as_mut_ptr()), a.xs.len())
            }
            "fmi2GetDerivatives" => {
                fmi2GetDerivatives(c, pm(nul, "derivatives", a.xs.as_mut_ptr()), a.xs.len())
            }
            "fmi2GetNominalsOfContinuousStates" => fmi2GetNominalsOfContinuousStates(
                c,
                pm(nul, "x_nominal", a.xs.as_mut_ptr()),
                a.xs.len(),
            ),
            "fmi2GetEventIndicators" => {
                fmi2GetEventIndicators(c, pm(nul, "eventIndicators", a.zs.as_mut_ptr()), a.zs.len())
            }
            other => panic!("no call for {other}"),
        }
    }
}

// ===== class 1: component pointers that are not instances =================================

#[test]
fn bad_component_pointers() {
    let mut m = Matrix::default();
    let mut zeros = vec![0u64; 512];
    let kinds: [(&str, fmi2Component); 3] = [
        ("NULL", null_mut()),
        ("zeroed memory", zeros.as_mut_ptr() as fmi2Component),
        // SAFETY: one byte into a live allocation: a valid, misaligned address.
        (
            "misaligned",
            unsafe { (zeros.as_mut_ptr() as *mut u8).add(1) } as fmi2Component,
        ),
    ];
    // an instance only for building valid arguments (an FMU state, an image)
    let mut owner = Fmu::new(&real_models()[0]);
    owner.init();
    for f in funcs() {
        if f == "fmi2GetTypesPlatform" {
            continue;
        }
        for (kind, c) in kinds {
            let mut a = Args::valid(&mut owner);
            let s = call(c, 0.0, f, &mut a);
            let expected = if f == "fmi2FreeInstance" { OK } else { ERROR };
            m.case(f, kind, ensure(s == expected, || format!("{s:?}")));
        }
    }
    // nothing was written into the fake instance, and the real one is untouched
    assert!(zeros.iter().all(|&w| w == 0));
    owner.usable(3).unwrap();
    m.finish("component pointers that are not instances (no instance to log to: status only)");
}

// ===== class 2: NULL arrays and pointers ==================================================

#[test]
fn null_pointer_arguments() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        for f in funcs() {
            for &arg in pointer_args(f) {
                fmu.init();
                fmu.step(fmu.h);
                let mut a = Args::valid(&mut fmu);
                a.null = arg;
                let get_set =
                    f.starts_with("fmi2Get") && !f.ends_with("Status") || f.starts_with("fmi2Set");
                if get_set
                    && (f.ends_with("Integer") || f.ends_with("Boolean") || f.ends_with("String"))
                {
                    a.vr = vec![u32::MAX]; // the NULL check comes first
                }
                fmu.rec.clear();
                let s = call(fmu.c, fmu.t, f, &mut a);
                let r = refused(&mut fmu, s, f, &format!("argument {arg} is NULL"));
                m.case(f, format!("{} {arg} = NULL", e.model_identifier), r);
            }
        }
        // NULL arrays with n = 0 are fine (nothing is read)
        for f in [
            "fmi2GetReal",
            "fmi2SetReal",
            "fmi2GetInteger",
            "fmi2SetBoolean",
            "fmi2GetString",
            "fmi2SetString",
            "fmi2SetDebugLogging",
        ] {
            fmu.init();
            let mut a = Args::valid(&mut fmu);
            a.nvr = 0;
            a.vr.clear();
            a.null = "vr";
            let s = call(fmu.c, fmu.t, f, &mut a);
            m.case(
                f,
                format!("{} nvr = 0, vr = NULL", e.model_identifier),
                ensure(s == OK, || format!("{s:?}")),
            );
        }
        fmu.free();
        // fmi2FreeInstance(NULL) is a no-op
        // SAFETY: NULL is allowed.
        unsafe { fmi2FreeInstance(null_mut()) };
        m.case("fmi2FreeInstance", "NULL", Ok(()));
    }
    m.finish("NULL pointer arguments");
}

// ===== class 3: value references ==========================================================

#[test]
fn unknown_and_mistyped_value_references() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        let n = fmu.desc.variables.len() as u32;
        let unknown = [n, n + 1, n + 1000, i32::MAX as u32, u32::MAX - 1, u32::MAX];
        type Getter =
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut i32) -> fmi2Status;
        let funcs = [
            "fmi2GetReal",
            "fmi2SetReal",
            "fmi2GetInteger",
            "fmi2SetInteger",
            "fmi2GetBoolean",
            "fmi2SetBoolean",
            "fmi2GetString",
            "fmi2SetString",
        ];
        for f in funcs {
            for &u in &unknown {
                // alone, at the end of a valid array, and nvr far beyond the variable count
                // (a large valid array of unknown value references)
                let ty = if f.ends_with("Integer") {
                    VarType::Integer
                } else if f.ends_with("Boolean") {
                    VarType::Boolean
                } else {
                    VarType::Real
                };
                // a valid value reference of the same type (for Set: one settable now)
                let valid = if f.starts_with("fmi2Set") {
                    fmu.vrs(ty, Some(Causality::Input))
                } else {
                    fmu.vrs(ty, None)
                }
                .first()
                .copied();
                for layout in ["alone", "after valid", "4n unknown"] {
                    if layout == "after valid" && (valid.is_none() || f.ends_with("String")) {
                        continue;
                    }
                    fmu.init();
                    let mut a = Args::valid(&mut fmu);
                    let valid = valid.unwrap_or(a.vr[0]);
                    a.vr = match layout {
                        "alone" => vec![u],
                        "after valid" => vec![valid, u],
                        _ => vec![u; 4 * n as usize],
                    };
                    a.nvr = a.vr.len();
                    a.reals = vec![0.5; a.nvr];
                    a.ints = vec![1; a.nvr];
                    a.strs = vec![c"x".as_ptr(); a.nvr];
                    let before = fmu.get_real(&[valid]).1[0];
                    fmu.rec.clear();
                    let s = call(fmu.c, fmu.t, f, &mut a);
                    let mut r = ensure(s == ERROR, || format!("{s:?}"));
                    if r.is_ok() {
                        r = logged_error(&fmu, f, "unknown value reference");
                    }
                    if r.is_ok() && f == "fmi2SetReal" && layout == "after valid" {
                        let after = fmu.get_real(&[valid]).1[0];
                        r = ensure(after.to_bits() == before.to_bits(), || {
                            format!("vr {valid} changed {before} -> {after}: a refused Set applied part of the array")
                        });
                    }
                    if r.is_ok() {
                        r = in_error_state(&mut fmu).and_then(|_| fmu.usable(2));
                    }
                    m.case(f, format!("{} vr {u} {layout}", e.model_identifier), r);
                }
            }
        }
        // a variable of another type
        let firsts: Vec<(VarType, Option<u32>)> =
            [VarType::Real, VarType::Integer, VarType::Boolean]
                .into_iter()
                .map(|t| (t, fmu.vrs(t, None).first().copied()))
                .collect();
        let by_type = |t: VarType| firsts.iter().find(|(x, _)| *x == t).and_then(|(_, v)| *v);
        for (f, want) in [
            ("fmi2GetInteger", VarType::Integer),
            ("fmi2GetBoolean", VarType::Boolean),
            ("fmi2GetReal", VarType::Real),
        ] {
            for other in [VarType::Real, VarType::Integer, VarType::Boolean] {
                let Some(vr) = by_type(other).filter(|_| other != want) else {
                    continue;
                };
                fmu.init();
                let mut a = Args::valid(&mut fmu);
                a.vr = vec![vr];
                fmu.rec.clear();
                let s = call(fmu.c, fmu.t, f, &mut a);
                let r = refused(&mut fmu, s, f, "variable, not");
                m.case(
                    f,
                    format!("{} vr {vr} of type {other:?}", e.model_identifier),
                    r,
                );
            }
        }
        // Strings: every value reference is unknown (no String variables)
        for vr in 0..n {
            fmu.init();
            let mut a = Args::valid(&mut fmu);
            a.vr = vec![vr];
            fmu.rec.clear();
            let s = call(fmu.c, fmu.t, "fmi2GetString", &mut a);
            m.case(
                "fmi2GetString",
                format!("{} vr {vr}", e.model_identifier),
                refused(&mut fmu, s, "fmi2GetString", "no String variables"),
            );
        }
        // a large valid array (every Real variable 10 times) is fine
        fmu.init();
        let reals: Vec<u32> = fmu.vrs(VarType::Real, None).repeat(10);
        let (s, _) = fmu.get_real(&reals);
        m.case(
            "fmi2GetReal",
            format!("{} {} valid VRs", e.model_identifier, reals.len()),
            ensure(s == OK, || format!("{s:?}")),
        );
        let _: Option<Getter> = None;
    }
    m.finish("unknown and mistyped value references");
}

// ===== class 4: values of inputs and parameters ===========================================

const NON_FINITE: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
/// Legal floats that stress the models: denormals, huge, signed zero.
const EXTREME: [f64; 9] = [
    5e-324,
    -5e-324,
    1e-310,
    f64::MIN_POSITIVE,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    -0.0,
];

fn below(x: f64) -> f64 {
    if x == 0.0 {
        -5e-324
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}
fn above(x: f64) -> f64 {
    -below(-x)
}

/// After Set(vr = v) in state Instantiated (parameters) or StepComplete (inputs) succeeded:
/// initialise if needed and run; every outcome must be defined.
fn run_defined(fmu: &mut Fmu, initialised: bool, steps: usize) -> Result<(), String> {
    if !initialised {
        fmu.rec.clear();
        let s = [fmu.setup(), fmu.enter(), fmu.exit()];
        if s[2] == ERROR {
            let msg = fmu.rec.last().message;
            ensure(
                fmu.rec.last().status == ERROR && msg.starts_with("fmi2ExitInitializationMode: "),
                || format!("ExitInit Error without a message: {:?}", fmu.rec.all()),
            )?;
            if msg.contains("invalid parameter") {
                let names: Vec<&str> = fmu
                    .desc
                    .variables
                    .iter()
                    .filter(|v| v.meta.causality == Causality::Parameter)
                    .map(|v| v.meta.name)
                    .collect();
                ensure(names.iter().any(|n| msg.contains(n)), || {
                    format!("the message names no FMI parameter: '{msg}'")
                })?;
            }
            return in_error_state(fmu);
        }
        ensure(s.iter().all(|&s| s <= WARNING), || {
            format!("init gave {s:?}")
        })?;
        outputs_defined(fmu)?;
    }
    for k in 0..steps {
        fmu.rec.clear();
        let s = fmu.step(fmu.h);
        match s {
            OK | WARNING => {
                if s == WARNING {
                    ensure(fmu.rec.all().iter().any(|r| r.status == WARNING), || {
                        "Warning without a message".into()
                    })?;
                }
                let bad = fmu.non_finite_outputs();
                ensure(bad.is_empty(), || {
                    format!("step {k} gave {s:?} with non-finite outputs {bad:?}")
                })?;
            }
            DISCARD => {
                ensure(fmu.rec.all().iter().any(|r| r.status == DISCARD), || {
                    "Discard without a message".into()
                })?;
                ensure(fmu.terminated_flag() == Some(true), || {
                    "Discard without fmi2Terminated".into()
                })?;
                return outputs_defined(fmu);
            }
            _ => {
                ensure(
                    s == ERROR && fmu.rec.all().iter().any(|r| r.status == ERROR),
                    || format!("step {k}: {s:?} {:?}", fmu.rec.all()),
                )?;
                return Ok(());
            }
        }
    }
    Ok(())
}

#[test]
fn values_of_every_input_and_parameter() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        let vars: Vec<_> = fmu.desc.variables.clone();
        for v in &vars {
            let name = v.meta.name;
            let input = v.meta.causality == Causality::Input;
            if !(input || v.meta.causality == Causality::Parameter) {
                continue;
            }
            match v.var_type {
                VarType::Real => {
                    // non-finite: refused in every phase where the variable is settable
                    for &x in &NON_FINITE {
                        for phase in if input {
                            &["Instantiated", "StepComplete"][..]
                        } else {
                            &["Instantiated"][..]
                        } {
                            fmu.reset();
                            if *phase == "StepComplete" {
                                fmu.init();
                            }
                            let before = if *phase == "StepComplete" {
                                fmu.get_real(&[v.vr]).1[0]
                            } else {
                                0.0
                            };
                            fmu.rec.clear();
                            let s = fmu.set_real(&[v.vr], &[x]);
                            let mut r = ensure(s == ERROR, || format!("{s:?}")).and_then(|_| {
                                logged_error(
                                    &fmu,
                                    "fmi2SetReal",
                                    &format!("{name} (vr {}) = {x}: not a finite number", v.vr),
                                )
                            });
                            if r.is_ok() && *phase == "StepComplete" {
                                let after = fmu.get_real(&[v.vr]).1[0];
                                r = ensure(after.to_bits() == before.to_bits(), || {
                                    format!("changed to {after}")
                                });
                            }
                            let r = r
                                .and_then(|_| in_error_state(&mut fmu))
                                .and_then(|_| fmu.usable(2));
                            m.case(
                                "fmi2SetReal",
                                format!("{} {name} = {x} in {phase}", e.model_identifier),
                                r,
                            );
                        }
                    }
                    // legal floats: defined outcome
                    let mut values: Vec<f64> = EXTREME.to_vec();
                    values.extend(v.meta.min.map(|x| [x, below(x)]).into_iter().flatten());
                    values.extend(v.meta.max.map(|x| [x, above(x)]).into_iter().flatten());
                    for x in values {
                        fmu.reset();
                        if input {
                            fmu.init();
                        }
                        fmu.rec.clear();
                        let s = fmu.set_real(&[v.vr], &[x]);
                        let out_of_bounds = v.meta.min.is_some_and(|lo| x < lo)
                            || v.meta.max.is_some_and(|hi| x > hi);
                        let r = if out_of_bounds {
                            let bound = if v.meta.min.is_some_and(|lo| x < lo) {
                                "below its min"
                            } else {
                                "above its max"
                            };
                            refused(
                                &mut fmu,
                                s,
                                "fmi2SetReal",
                                &format!("{name} (vr {}) = {x} is {bound}", v.vr),
                            )
                        } else {
                            ensure(s == OK, || format!("Set gave {s:?}: {:?}", fmu.rec.all()))
                                .and_then(|_| run_defined(&mut fmu, input, 10))
                        };
                        let r = r.and_then(|_| fmu.usable(2));
                        m.case(
                            if out_of_bounds {
                                "fmi2SetReal"
                            } else {
                                "fmi2ExitInitializationMode+fmi2DoStep"
                            },
                            format!("{} {name} = {x:e}", e.model_identifier),
                            r,
                        );
                    }
                }
                VarType::Integer => {
                    for x in [0, -1, 1, 2, 256, 257, 1 << 20, i32::MAX, i32::MIN] {
                        fmu.reset();
                        fmu.rec.clear();
                        let s = fmu.set_integer(&[v.vr], &[x]);
                        let xf = f64::from(x);
                        let below = v.meta.min.is_some_and(|lo| xf < lo);
                        let above = v.meta.max.is_some_and(|hi| xf > hi);
                        let r = if below || above {
                            let bound = if below {
                                "below its min"
                            } else {
                                "above its max"
                            };
                            refused(
                                &mut fmu,
                                s,
                                "fmi2SetInteger",
                                &format!("{name} (vr {}) = {x} is {bound}", v.vr),
                            )
                        } else {
                            ensure(s == OK, || format!("Set gave {s:?}"))
                                .and_then(|_| run_defined(&mut fmu, false, 3))
                        };
                        let r = r.and_then(|_| fmu.usable(2));
                        m.case(
                            "fmi2SetInteger",
                            format!("{} {name} = {x}", e.model_identifier),
                            r,
                        );
                    }
                }
                VarType::Boolean => {
                    for x in [0, 1, 2, -1, i32::MIN] {
                        fmu.reset();
                        let s = fmu.set_boolean(&[v.vr], &[x]);
                        let r = ensure(s == OK, || format!("Set gave {s:?}"))
                            .and_then(|_| run_defined(&mut fmu, false, 3))
                            .and_then(|_| fmu.usable(2));
                        m.case(
                            "fmi2SetBoolean",
                            format!("{} {name} = {x}", e.model_identifier),
                            r,
                        );
                    }
                }
            }
        }
    }
    m.finish("values of every input and parameter (non-finite, denormal, huge, bounds)");
}

// ===== class 5: every call in every state =================================================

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

/// Drives `fmu` into a StepFailed state: the models' own failure modes with extreme (legal)
/// inputs or gains.
fn enter_step_failed(fmu: &mut Fmu) -> bool {
    fmu.reset();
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

fn enter(fmu: &mut Fmu, state: &str) {
    fmu.reset();
    match state {
        "Instantiated" => {}
        "InitializationMode" => {
            fmu.setup();
            fmu.enter();
        }
        "StepFailed" => assert!(enter_step_failed(fmu), "{}: no StepFailed", fmu.id()),
        _ => {
            fmu.init();
            fmu.step(fmu.h);
            match state {
                "Terminated" => assert_eq!(fmu.terminate(), OK),
                "Error" => assert_eq!(fmu.step(-1.0), ERROR),
                _ => {}
            }
        }
    }
}

#[test]
fn every_call_in_every_state() {
    // the independent table agrees with the layer's table
    let by_name = |n: &str| {
        servo_fmu::fmi2::state::STATE_TABLE
            .iter()
            .find(|r| r.name == n)
            .map(|r| r.function)
    };
    let ms = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepFailed,
        MachineState::Terminated,
        MachineState::Error,
    ];
    for f in funcs() {
        if let Some(func) = by_name(f) {
            let func: Function = func;
            for (i, s) in ms.iter().enumerate() {
                assert_eq!(
                    func.allowed_in(*s),
                    legal(f).as_bytes()[i] == b'X',
                    "{f} in {s}"
                );
            }
        }
    }
    let mut m = Matrix::default();
    let mut models: Vec<&'static ModelEntry> = real_models().iter().collect();
    models.push(&TOY);
    for e in models {
        let mut fmu = Fmu::new(e);
        for f in funcs() {
            for (i, state) in STATES.iter().enumerate() {
                if std::ptr::eq(e, &TOY) && *state == "StepFailed" {
                    // the toy's barrier: y_max small
                    fmu.reset();
                    fmu.set_real(&[vr::Y_MAX], &[0.01]);
                    fmu.init();
                    fmu.set_real(&[vr::U], &[50.0]);
                    assert_eq!(fmu.step(0.1), DISCARD, "{:?}", fmu.rec.all());
                } else {
                    fmu.init();
                    fmu.step(fmu.h);
                    // a state and its image taken in StepComplete, valid in every state
                    let mut a = Args::valid(&mut fmu);
                    enter(&mut fmu, state);
                    run_state_case(
                        &mut m,
                        &mut fmu,
                        f,
                        state,
                        legal(f).as_bytes()[i] == b'X',
                        &mut a,
                    );
                    continue;
                }
                let mut a = Args::valid(&mut fmu);
                run_state_case(
                    &mut m,
                    &mut fmu,
                    f,
                    state,
                    legal(f).as_bytes()[i] == b'X',
                    &mut a,
                );
            }
        }
    }
    m.finish("every call in every state");
}

fn run_state_case(
    m: &mut Matrix,
    fmu: &mut Fmu,
    f: &'static str,
    state: &str,
    is_legal: bool,
    a: &mut Args,
) {
    a.nvr = 0; // legality only; values are class 3 and 4
    a.kind = if f == "fmi2GetBooleanStatus" {
        fmi2Terminated
    } else {
        fmi2LastSuccessfulTime
    };
    let label = format!("{} in {state}", fmu.id());
    fmu.rec.clear();
    let s = call(fmu.c, fmu.t, f, a);
    if f == "fmi2FreeInstance" {
        fmu.c = null_mut();
        *fmu = Fmu::new(fmu.entry);
        m.case(f, label, Ok(()));
        return;
    }
    let illegal_logged = fmu.rec.contains("illegal call in state");
    // the derivative functions: capabilities of some models only (their metadata)
    let unsupported = match f {
        "fmi2GetDirectionalDerivative" => !fmu.desc.directional_derivatives,
        "fmi2CancelStep" => true,
        "fmi2SetRealInputDerivatives" => fmu.desc.input_derivative_order == 0,
        "fmi2GetRealOutputDerivatives" => fmu.desc.output_derivative_order == 0,
        _ => false,
    };
    let r = if unsupported {
        // capabilities this FMU does not offer: fmi2Error in every state (the state check
        // would not make the answer more useful)
        logged_error(fmu, f, "not supported by this FMU")
            .and_then(|_| ensure(s == ERROR, || format!("{s:?}")))
            .and_then(|_| in_error_state(fmu))
    } else if is_legal && f == "fmi2GetDirectionalDerivative" && state == "InitializationMode" {
        // legal, but the Jacobian of the initial unknowns is not provided: a clear error
        ensure(!illegal_logged && s == ERROR, || format!("{s:?}"))
            .and_then(|_| logged_error(fmu, f, "not available in state InitializationMode"))
    } else if is_legal {
        let expected: &[fmi2Status] = match f {
            "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus" => &[DISCARD],
            "fmi2ExitInitializationMode" | "fmi2DoStep" => &[OK, WARNING],
            _ => &[OK],
        };
        ensure(!illegal_logged && expected.contains(&s), || {
            format!("legal call gave {s:?}: {:?}", fmu.rec.all())
        })
        .and_then(|_| {
            if s == ERROR {
                logged_error(fmu, f, "not supported")
            } else {
                Ok(())
            }
        })
    } else {
        ensure(s == ERROR, || format!("illegal call gave {s:?}"))
            .and_then(|_| logged_error(fmu, f, &format!("illegal call in state {state}")))
            .and_then(|_| in_error_state(fmu))
    };
    m.case(f, label, r.and_then(|_| fmu.usable(2)));
}

// ===== class 6: fmi2Instantiate arguments =================================================

/// Instantiates with raw arguments; returns the component (or NULL) and what was logged.
fn instantiate_raw(
    name: Option<&[u8]>,
    ty: fmi2Type,
    guid: Option<&[u8]>,
    uri: Option<&[u8]>,
    cb: Option<&fmi2CallbackFunctions>,
) -> fmi2Component {
    let name = name.map(|n| CString::new(n).unwrap());
    let guid = guid.map(|g| CString::new(g).unwrap());
    let uri = uri.map(|u| CString::new(u).unwrap());
    let opt = |s: &Option<CString>| s.as_ref().map_or(null(), |s| s.as_ptr());
    // SAFETY: NUL-terminated strings or NULL, callbacks NULL or valid.
    unsafe {
        fmi2Instantiate(
            opt(&name),
            ty,
            opt(&guid),
            opt(&uri),
            cb.map_or(null(), |c| c as *const _),
            0,
            1,
        )
    }
}

#[test]
fn instantiate_arguments() {
    let mut m = Matrix::default();
    const F: &str = "fmi2Instantiate";
    for e in real_models() {
        let guid = e.guid();
        let g = guid.as_bytes();
        // GUIDs
        let long = vec![b'{'; 100_000];
        let upper = guid.to_uppercase();
        let mut bad_guids: Vec<(&str, Vec<u8>)> = vec![
            ("empty", vec![]),
            ("braces", b"{}".to_vec()),
            ("truncated", g[..g.len() - 1].to_vec()),
            ("trailing space", [g, b" "].concat()),
            ("without braces", g[1..g.len() - 1].to_vec()),
            ("non-UTF-8", [&g[..5], &[0xff, 0xfe][..], &g[7..]].concat()),
            ("100k bytes", long),
            ("percent", b"%s%n%x".to_vec()),
        ];
        if upper != guid {
            bad_guids.push(("upper case", upper.into_bytes()));
        }
        for (label, bad) in bad_guids {
            let rec = Recorder::default();
            let cb = callbacks(&rec);
            let c = instantiate_raw(Some(b"inst"), fmi2CoSimulation, Some(&bad), None, Some(&cb));
            let r = ensure(c.is_null(), || "not NULL".into()).and_then(|_| {
                let last = rec.last();
                ensure(
                    last.status == ERROR && last.message.starts_with("fmi2Instantiate: wrong GUID"),
                    || format!("{last:?}"),
                )
            });
            m.case(F, format!("{} GUID {label}", e.model_identifier), r);
        }
        {
            let rec = Recorder::default();
            let c = instantiate_raw(
                Some(b"inst"),
                fmi2CoSimulation,
                None,
                None,
                Some(&callbacks(&rec)),
            );
            m.case(
                F,
                "GUID NULL",
                ensure(c.is_null() && rec.contains("fmuGUID is NULL"), || {
                    format!("{:?}", rec.all())
                }),
            );
        }
        // fmuType
        // (fmi2ModelExchange = 0 is served: tests/me_model_exchange.rs)
        for ty in [2, -1, i32::MAX, i32::MIN] {
            let rec = Recorder::default();
            let c = instantiate_raw(Some(b"inst"), ty, Some(g), None, Some(&callbacks(&rec)));
            m.case(
                F,
                format!("{} fmuType {ty}", e.model_identifier),
                ensure(
                    c.is_null() && rec.contains(&format!("fmuType = {ty} ")),
                    || format!("{:?}", rec.all()),
                ),
            );
        }
        // instance names
        for (label, name, ok) in [
            ("NULL", None, false),
            ("empty", Some(b"".to_vec()), false),
            ("one char", Some(b"a".to_vec()), true),
            ("100k chars", Some(vec![b'n'; 100_000]), true),
            ("non-UTF-8", Some(vec![b'a', 0xff, 0xfe, b'z']), true),
            ("percent", Some(b"%s%n%d%%".to_vec()), true),
            ("hash", Some(b"#r0# ##".to_vec()), true),
            (
                "spaces and unicode",
                Some("a b \u{fc}\u{e9}".as_bytes().to_vec()),
                true,
            ),
        ] {
            let rec = Recorder::default();
            let c = instantiate_raw(
                name.as_deref(),
                fmi2CoSimulation,
                Some(g),
                None,
                Some(&callbacks(&rec)),
            );
            let r = if ok {
                ensure(!c.is_null(), || format!("{:?}", rec.all())).and_then(|_| {
                    // SAFETY: live instance; an illegal call logs with the instance name.
                    let s = unsafe { fmi2DoStep(c, 0.0, 1.0, 0) };
                    let last = rec.last();
                    let expected = String::from_utf8_lossy(name.as_deref().unwrap()).into_owned();
                    // SAFETY: live instance, freed once.
                    unsafe { fmi2FreeInstance(c) };
                    ensure(
                        s == ERROR
                            && last.instance == expected
                            && last.message.starts_with("fmi2DoStep: illegal call"),
                        || format!("{s:?} {last:?}"),
                    )
                })
            } else {
                ensure(
                    c.is_null()
                        && rec.last().instance == "?"
                        && rec.contains("instanceName is NULL or empty"),
                    || format!("{:?}", rec.all()),
                )
            };
            m.case(F, format!("{} name {label}", e.model_identifier), r);
        }
        // resource locations: never fail Instantiate; what is not understood is a Warning
        for (uri, understood) in [
            (&b"file:///tmp/a%20b/resources"[..], true),
            (b"file:/tmp/x", true),
            (b"file://localhost/tmp/x/", true),
            (b"file:///C:/dir/resources", true),
            (b"file:///tmp/%7B8-4-4%7D/r%C3%A9sources", true),
            (b"file:///tmp/with%25percent/and%23hash", true),
            (b"", true),
            (b"http://example.com/resources", false),
            (b"file://remote-host/x", false),
            (b"file:///bad%zzescape", false),
            (b"file:///nul%00byte", false),
            (b"relative/path", false),
            (b"file:", false),
            (b"%", false),
            (b"file:///trailing%", false),
            (b"file:///tmp/\xff\xfe", true),
        ] {
            let rec = Recorder::default();
            let c = instantiate_raw(
                Some(b"inst"),
                fmi2CoSimulation,
                Some(g),
                Some(uri),
                Some(&callbacks(&rec)),
            );
            let warned = rec
                .all()
                .iter()
                .any(|r| r.status == WARNING && r.message.contains("fmuResourceLocation"));
            let r = ensure(!c.is_null() && warned != understood, || {
                format!("understood {understood}: {:?}", rec.all())
            });
            if !c.is_null() {
                // SAFETY: live instance, freed once.
                unsafe { fmi2FreeInstance(c) };
            }
            m.case(
                F,
                format!(
                    "{} resource '{}'",
                    e.model_identifier,
                    String::from_utf8_lossy(uri)
                ),
                r,
            );
        }
        // callbacks: NULL struct, NULL logger, misaligned struct: instance works, logs nowhere
        let no_logger = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        let mut raw = vec![0u8; std::mem::size_of::<fmi2CallbackFunctions>() + 1];
        for (label, cb) in [
            ("NULL struct", null()),
            ("NULL logger", &no_logger as *const fmi2CallbackFunctions),
            (
                "misaligned struct",
                raw[1..].as_mut_ptr() as *const fmi2CallbackFunctions,
            ),
        ] {
            let name = CString::new("cb").unwrap();
            let gc = CString::new(g).unwrap();
            // SAFETY: valid strings; `cb` NULL or pointing to enough readable bytes.
            let c = unsafe {
                fmi2Instantiate(
                    name.as_ptr(),
                    fmi2CoSimulation,
                    gc.as_ptr(),
                    null(),
                    cb,
                    0,
                    1,
                )
            };
            let r = ensure(!c.is_null(), || "NULL".into()).and_then(|_| {
                // SAFETY: live instance.
                let s = unsafe {
                    [
                        fmi2DoStep(c, 0.0, 1.0, 0),
                        fmi2Reset(c),
                        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                        fmi2EnterInitializationMode(c),
                        fmi2ExitInitializationMode(c),
                    ]
                };
                // SAFETY: freed once.
                unsafe { fmi2FreeInstance(c) };
                ensure(s[0] == ERROR && s[1] == OK && s[4] <= WARNING, || {
                    format!("{s:?}")
                })
            });
            m.case(F, format!("{} callbacks {label}", e.model_identifier), r);
        }
        // wrong GUID without a logger: NULL, no crash
        let c = instantiate_raw(Some(b"x"), fmi2CoSimulation, Some(b"{nope}"), None, None);
        m.case(
            F,
            "wrong GUID, no callbacks",
            ensure(c.is_null(), || "not NULL".into()),
        );
        // the same instance name twice: independent instances
        let mut a = Fmu::named(e, "twin");
        let mut b = Fmu::named(e, "twin");
        a.init();
        b.init();
        a.step(a.h);
        b.free();
        m.case(
            F,
            format!("{} same name twice", e.model_identifier),
            a.usable(3),
        );
    }
    m.finish("fmi2Instantiate arguments");
}

// ===== class 7: FMU states that are not this instance's ===================================

#[test]
fn foreign_fmu_states_and_images() {
    let mut m = Matrix::default();
    let models = real_models();
    for (i, e) in models.iter().enumerate() {
        let other_model = &models[(i + 1) % models.len()];
        let mut fmu = Fmu::new(e);
        let mut twin = Fmu::new(e);
        let mut other = Fmu::new(other_model);
        twin.init();
        other.init();
        let twin_args = Args::valid(&mut twin);
        let other_args = Args::valid(&mut other);
        let mut fake = vec![0u64; 64];
        let fake_state = fake.as_mut_ptr() as fmi2FMUstate;
        // SAFETY: one byte into a live allocation.
        let misaligned = unsafe { (fake.as_mut_ptr() as *mut u8).add(1) } as fmi2FMUstate;
        for f in [
            "fmi2SetFMUstate",
            "fmi2GetFMUstate",
            "fmi2FreeFMUstate",
            "fmi2SerializedFMUstateSize",
            "fmi2SerializeFMUstate",
            "fmi2DeSerializeFMUstate",
        ] {
            for (label, state, needle) in [
                (
                    "of another model",
                    other_args.state,
                    if f == "fmi2FreeFMUstate" {
                        "another instance"
                    } else {
                        "another model"
                    },
                ),
                ("zeroed memory", fake_state, "not an FMU state of this FMU"),
                ("misaligned", misaligned, "not an FMU state of this FMU"),
                ("of another instance", twin_args.state, ""),
            ] {
                fmu.init();
                let mut a = Args::valid(&mut fmu);
                a.state = state;
                a.slot = state; // Get and DeSerialize overwrite the state given
                let mut s = match f {
                    "fmi2GetFMUstate" => {
                        // SAFETY: live instance; slot holds the pointer under test.
                        unsafe { fmi2GetFMUstate(fmu.c, &mut a.slot) }
                    }
                    "fmi2DeSerializeFMUstate" => {
                        // SAFETY: valid image of this model, slot under test.
                        unsafe {
                            fmi2DeSerializeFMUstate(
                                fmu.c,
                                a.image.as_ptr() as *const c_char,
                                a.size,
                                &mut a.slot,
                            )
                        }
                    }
                    _ => OK,
                };
                if !matches!(f, "fmi2GetFMUstate" | "fmi2DeSerializeFMUstate") {
                    if f == "fmi2SerializeFMUstate" && label == "of another model" {
                        a.image = vec![0; other_args.size];
                        a.size = other_args.size;
                    }
                    if f == "fmi2FreeFMUstate" {
                        // SAFETY: live instance; slot under test.
                        s = unsafe { fmi2FreeFMUstate(fmu.c, &mut a.slot) };
                    } else {
                        s = call(fmu.c, fmu.t, f, &mut a);
                    }
                }
                let r = if label == "of another instance" {
                    // other instances of the same model may use (not free) a state
                    if f == "fmi2FreeFMUstate" {
                        refused(&mut fmu, s, f, "created by another instance")
                    } else {
                        ensure(s == OK, || format!("{s:?} {:?}", fmu.rec.all()))
                            .and_then(|_| fmu.usable(2))
                    }
                } else {
                    refused(&mut fmu, s, f, needle)
                };
                m.case(f, format!("{} state {label}", e.model_identifier), r);
            }
        }
        assert!(
            fake.iter().all(|&w| w == 0),
            "nothing written into the fake state"
        );
        // images: another model's, truncated, extended, corrupted, empty
        fmu.init();
        let own = Args::valid(&mut fmu).image;
        let mut images: Vec<(String, Vec<u8>, &str)> = vec![
            (
                "of another model".into(),
                other_args.image.clone(),
                "another model",
            ),
            ("empty".into(), vec![], ""),
            (
                "one byte more".into(),
                [own.clone(), vec![0]].concat(),
                "length mismatch",
            ),
            ("junk".into(), vec![0xa5; own.len()], "bad magic"),
        ];
        for cut in [1, 8, 12, 16, 40, own.len() / 2, own.len() - 1] {
            images.push((format!("first {cut} bytes"), own[..cut].to_vec(), "refused"));
        }
        for at in [0, 9, 13, 20, own.len() / 2, own.len() - 1] {
            let mut bad = own.clone();
            bad[at] ^= 0x10;
            images.push((format!("byte {at} flipped"), bad, "refused"));
        }
        for (label, image, needle) in images {
            fmu.init();
            let mut slot: fmi2FMUstate = null_mut();
            fmu.rec.clear();
            // SAFETY: `image` holds image.len() bytes (a dangling non-NULL pointer for 0).
            let s = unsafe {
                fmi2DeSerializeFMUstate(
                    fmu.c,
                    image.as_ptr() as *const c_char,
                    image.len(),
                    &mut slot,
                )
            };
            let r = if image.is_empty() {
                refused(
                    &mut fmu,
                    s,
                    "fmi2DeSerializeFMUstate",
                    "refused a serialized state of 0 bytes",
                )
            } else {
                refused(&mut fmu, s, "fmi2DeSerializeFMUstate", needle)
            }
            .and_then(|_| ensure(slot.is_null(), || "a state was created".into()));
            m.case(
                "fmi2DeSerializeFMUstate",
                format!("{} image {label}", e.model_identifier),
                r,
            );
        }
        // SerializeFMUstate into a buffer smaller than the state (a larger one is
        // accepted: tests/c_boundary.rs)
        for delta in [-1i64, -8] {
            fmu.init();
            let mut a = Args::valid(&mut fmu);
            a.size = (a.size as i64 + delta) as usize;
            a.image.resize(a.size, 0);
            fmu.rec.clear();
            let s = call(fmu.c, fmu.t, "fmi2SerializeFMUstate", &mut a);
            m.case(
                "fmi2SerializeFMUstate",
                format!("{} size {delta:+}", e.model_identifier),
                refused(
                    &mut fmu,
                    s,
                    "fmi2SerializeFMUstate",
                    "is smaller than the serialized state",
                ),
            );
        }
    }
    m.finish("foreign FMU states and images");
}

// ===== class 8: scalar arguments (times, step sizes, status kinds, log categories) ========

#[test]
fn scalar_arguments() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        // step sizes
        for h in [
            0.0,
            -0.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -5e-324,
        ] {
            fmu.init();
            fmu.rec.clear();
            let s = fmu.step(h);
            m.case(
                "fmi2DoStep",
                format!("{} h = {h}", e.model_identifier),
                refused(&mut fmu, s, "fmi2DoStep", "communicationStepSize"),
            );
        }
        // a step so long (or a solver step so short) that it would not return for hours:
        // solver.step cannot go below its declared min any more (1e-300 is refused at
        // fmi2SetReal), so the shortest legal solver step with a long communication step
        let smallest = fmu
            .desc
            .variables
            .iter()
            .find(|v| v.meta.name == "solver.step")
            .and_then(|v| v.meta.min)
            .expect("solver.step has a min");
        for (h, step) in [
            (1e12, None),
            (f64::MAX, None),
            (1e3, Some(smallest)),
            (1e12 * smallest, Some(smallest)),
        ] {
            fmu.reset();
            if let Some(st) = step {
                let vr = fmu
                    .desc
                    .variables
                    .iter()
                    .find(|v| v.meta.name == "solver.step")
                    .unwrap()
                    .vr;
                assert_eq!(fmu.set_real(&[vr], &[st]), OK);
            }
            fmu.rec.clear();
            let r = match [fmu.setup(), fmu.enter(), fmu.exit()] {
                [OK, OK, OK | WARNING] => {
                    let s = fmu.step(h);
                    refused(&mut fmu, s, "fmi2DoStep", "internal steps")
                }
                s => ensure(s[2] == ERROR && fmu.rec.contains("solver.step"), || {
                    format!("{s:?}")
                })
                .and_then(|_| fmu.usable(2)),
            };
            m.case(
                "fmi2DoStep",
                format!("{} h = {h:e}, solver.step = {step:?}", e.model_identifier),
                r,
            );
        }
        // communication points
        for (label, dt) in [
            ("NaN", f64::NAN),
            ("inf", f64::INFINITY),
            ("one step ahead", 1.0),
            ("one step back", -1.0),
            ("1e3 s ahead", 1e3 / fmu.h),
        ] {
            fmu.init();
            fmu.step(fmu.h);
            fmu.rec.clear();
            let tc = fmu.t + dt * fmu.h;
            // SAFETY: live instance.
            let s = unsafe { fmi2DoStep(fmu.c, tc, fmu.h, 0) };
            m.case(
                "fmi2DoStep",
                format!("{} tc {label}", e.model_identifier),
                refused(&mut fmu, s, "fmi2DoStep", "currentCommunicationPoint"),
            );
        }
        // stop time
        fmu.reset();
        // SAFETY: live instance.
        let s = unsafe { fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 2.5 * fmu.h) };
        assert_eq!(s, OK);
        assert_eq!(fmu.enter(), OK);
        assert!(fmu.exit() <= WARNING);
        let ok = [fmu.step(fmu.h), fmu.step(fmu.h)];
        fmu.rec.clear();
        let s = fmu.step(fmu.h);
        m.case(
            "fmi2DoStep",
            format!("{} beyond the stop time", e.model_identifier),
            ensure(ok.iter().all(|&s| s <= WARNING), || format!("{ok:?}"))
                .and_then(|_| refused(&mut fmu, s, "fmi2DoStep", "exceeds the stop time")),
        );
        // SetupExperiment arguments
        for (label, tol, start, stop, needle) in [
            ("start NaN", None, f64::NAN, None, "startTime"),
            ("start inf", None, f64::INFINITY, None, "startTime"),
            ("start -inf", None, f64::NEG_INFINITY, None, "startTime"),
            ("stop < start", None, 1.0, Some(0.5), "stopTime"),
            ("stop NaN", None, 0.0, Some(f64::NAN), "stopTime"),
            ("stop -inf", None, 0.0, Some(f64::NEG_INFINITY), "stopTime"),
        ] {
            fmu.reset();
            fmu.rec.clear();
            // SAFETY: live instance.
            let s = unsafe {
                fmi2SetupExperiment(
                    fmu.c,
                    tol.is_some() as i32,
                    tol.unwrap_or(0.0),
                    start,
                    stop.is_some() as i32,
                    stop.unwrap_or(0.0),
                )
            };
            m.case(
                "fmi2SetupExperiment",
                format!("{} {label}", e.model_identifier),
                refused(&mut fmu, s, "fmi2SetupExperiment", needle),
            );
        }
        for (label, tol, start) in [
            ("tolerance NaN", f64::NAN, 0.0),
            ("tolerance -1", -1.0, 0.0),
            ("start -1e3", 1e-6, -1e3),
            ("start 1e9", 1e-6, 1e9),
        ] {
            fmu.reset();
            fmu.rec.clear();
            // SAFETY: live instance.
            let s = unsafe { fmi2SetupExperiment(fmu.c, 1, tol, start, 0, 0.0) };
            let r = ensure(s == OK, || format!("{s:?}")).and_then(|_| {
                ensure(fmu.enter() == OK, || format!("{:?}", fmu.rec.all()))?;
                let s = fmu.exit();
                if s == ERROR {
                    // the models' built-in reference overflows far before t = 0 (e^-t), and
                    // loses its constraints far after it: a refusal with the reason
                    println!("{} {label}: {:?}", fmu.id(), fmu.rec.last().message);
                    return logged_error(&fmu, "fmi2ExitInitializationMode", " at t = ")
                        .and_then(|_| in_error_state(&mut fmu));
                }
                ensure(s <= WARNING, || format!("{:?}", fmu.rec.all()))?;
                fmu.t = start;
                let st: Vec<_> = (0..3).map(|_| fmu.step(fmu.h)).collect();
                ensure(
                    st.iter().all(|&s| s <= WARNING) && fmu.non_finite_outputs().is_empty(),
                    || format!("{st:?} {:?}", fmu.rec.all()),
                )
            });
            m.case(
                "fmi2SetupExperiment",
                format!("{} {label}", e.model_identifier),
                r,
            );
        }
        // status kinds
        for f in [
            "fmi2GetStatus",
            "fmi2GetRealStatus",
            "fmi2GetIntegerStatus",
            "fmi2GetBooleanStatus",
            "fmi2GetStringStatus",
        ] {
            for kind in [
                fmi2DoStepStatus,
                fmi2PendingStatus,
                fmi2LastSuccessfulTime,
                fmi2Terminated,
                -1,
                4,
                i32::MAX,
                i32::MIN,
            ] {
                fmu.init();
                fmu.step(fmu.h);
                let mut a = Args::valid(&mut fmu);
                a.kind = kind;
                fmu.rec.clear();
                let s = call(fmu.c, fmu.t, f, &mut a);
                let available = (f == "fmi2GetRealStatus" && kind == fmi2LastSuccessfulTime)
                    || (f == "fmi2GetBooleanStatus" && kind == fmi2Terminated);
                let r = if available {
                    ensure(s == OK, || format!("{s:?}"))
                } else {
                    ensure(
                        s == DISCARD
                            && fmu
                                .rec
                                .all()
                                .iter()
                                .any(|r| r.status == DISCARD && r.message.starts_with(f)),
                        || format!("{s:?} {:?}", fmu.rec.all()),
                    )
                };
                m.case(
                    f,
                    format!("{} kind {kind}", e.model_identifier),
                    r.and_then(|_| fmu.usable(2)),
                );
            }
        }
        // log categories
        let bad_utf8 = [0xffu8, 0xfe, 0];
        for (label, cats, expected) in [
            ("logEvents", vec![c"logEvents".as_ptr()], OK),
            ("logAll", vec![c"logAll".as_ptr()], OK),
            (
                "all known",
                servo_model::model::LOG_CATEGORIES
                    .iter()
                    .map(|(n, _)| CString::new(*n).unwrap().into_raw() as fmi2String)
                    .collect(),
                OK,
            ),
            ("unknown", vec![c"nope".as_ptr()], WARNING),
            ("empty name", vec![c"".as_ptr()], WARNING),
            ("NULL entry", vec![null()], WARNING),
            ("non-UTF-8", vec![bad_utf8.as_ptr() as fmi2String], WARNING),
            (
                "known and unknown",
                vec![c"logEvents".as_ptr(), c"%s%n".as_ptr()],
                WARNING,
            ),
        ] {
            fmu.init();
            fmu.rec.clear();
            for on in [0, 1, 2] {
                // SAFETY: `cats` holds cats.len() NULL or NUL-terminated strings.
                let s = unsafe { fmi2SetDebugLogging(fmu.c, on, cats.len(), cats.as_ptr()) };
                let r = ensure(s == expected, || format!("{s:?}")).and_then(|_| {
                    ensure(
                        expected == OK
                            || fmu.rec.all().iter().any(|r| {
                                r.status == WARNING && r.message.starts_with("fmi2SetDebugLogging")
                            }),
                        || format!("{:?}", fmu.rec.all()),
                    )
                });
                m.case(
                    "fmi2SetDebugLogging",
                    format!("{} {label} loggingOn {on}", e.model_identifier),
                    r.and_then(|_| fmu.usable(1)),
                );
            }
        }
    }
    m.finish("scalar arguments (step sizes, times, status kinds, log categories)");
}

// ===== class 8: input and output derivatives ==============================================

fn set_input_derivatives(fmu: &Fmu, vr: &[u32], order: &[i32], value: &[f64]) -> fmi2Status {
    // SAFETY: live instance; arrays of vr.len() elements.
    unsafe {
        fmi2SetRealInputDerivatives(fmu.c, vr.as_ptr(), vr.len(), order.as_ptr(), value.as_ptr())
    }
}

fn get_output_derivatives(fmu: &Fmu, vr: &[u32], order: &[i32], out: &mut [f64]) -> fmi2Status {
    // SAFETY: live instance; arrays of vr.len() elements.
    unsafe {
        fmi2GetRealOutputDerivatives(
            fmu.c,
            vr.as_ptr(),
            vr.len(),
            order.as_ptr(),
            out.as_mut_ptr(),
        )
    }
}

/// Every variable of every model through both derivative functions: where the model
/// declares the capability, inputs (set) and outputs (get) at orders 1..max are accepted
/// (output derivatives finite, or an error naming why that output has none); every other
/// variable, order 0 and max + 1, unknown value references and non-finite values are
/// fmi2Error naming the function, the argument and the value, and the instance is in
/// state Error and usable after Reset. Where the capability is not declared, every call is
/// an error saying so.
#[test]
fn derivative_arguments() {
    let mut m = Matrix::default();
    let mut models: Vec<&'static ModelEntry> = real_models().iter().collect();
    models.push(&TOY);
    for e in models {
        let mut fmu = Fmu::new(e);
        let (max_in, max_out) = (
            fmu.desc.input_derivative_order as i32,
            fmu.desc.output_derivative_order as i32,
        );
        let vars: Vec<(u32, Causality, VarType, &'static str)> = fmu
            .desc
            .variables
            .iter()
            .map(|v| (v.vr, v.meta.causality, v.var_type, v.meta.name))
            .collect();
        let unknown = vars.len() as u32 + 7;
        for (f, max, wanted) in [
            ("fmi2SetRealInputDerivatives", max_in, Causality::Input),
            ("fmi2GetRealOutputDerivatives", max_out, Causality::Output),
        ] {
            let call = |fmu: &Fmu, vr: u32, order: i32, value: f64| {
                if wanted == Causality::Input {
                    set_input_derivatives(fmu, &[vr], &[order], &[value])
                } else {
                    get_output_derivatives(fmu, &[vr], &[order], &mut [0.0])
                }
            };
            let label = |what: &dyn std::fmt::Display| format!("{} {what}", e.model_identifier);
            if max == 0 {
                fmu.init();
                fmu.rec.clear();
                let s = call(&fmu, vars[0].0, 1, 1.0);
                let r = refused(&mut fmu, s, f, "not supported by this FMU");
                m.case(f, label(&"not declared"), r);
                continue;
            }
            for &(vr, causality, ty, name) in &vars {
                for order in 0..=max + 1 {
                    fmu.init();
                    fmu.step(fmu.h);
                    fmu.rec.clear();
                    let s = call(&fmu, vr, order, 0.5);
                    let what = format!("{name} (vr {vr}) order {order}");
                    let r = if ty != VarType::Real {
                        refused(&mut fmu, s, f, &format!("vr[0] = {vr} ({name}) is a"))
                    } else if causality != wanted {
                        refused(
                            &mut fmu,
                            s,
                            f,
                            &format!("vr[0] = {vr} ({name}) has causality"),
                        )
                    } else if order < 1 || order > max {
                        refused(
                            &mut fmu,
                            s,
                            f,
                            &format!(
                                "order[0] = {order} for vr[0] = {vr} ({name}) is not available"
                            ),
                        )
                    } else if s == OK {
                        Ok(())
                    } else {
                        // an output without a derivative: the reason, by name
                        refused(
                            &mut fmu,
                            s,
                            f,
                            &format!("vr[0] = {vr} ({name}), order {order}"),
                        )
                    };
                    m.case(f, label(&what), r);
                }
            }
            fmu.init();
            fmu.rec.clear();
            let s = call(&fmu, unknown, 1, 1.0);
            let r = refused(
                &mut fmu,
                s,
                f,
                &format!("unknown value reference vr[0] = {unknown}"),
            );
            m.case(f, label(&"unknown vr"), r);
            if wanted == Causality::Input {
                let input = vars
                    .iter()
                    .find(|v| v.1 == Causality::Input && v.2 == VarType::Real);
                let (vr, name) = input.map(|v| (v.0, v.3)).expect("an input");
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    fmu.init();
                    fmu.rec.clear();
                    let s = call(&fmu, vr, 1, bad);
                    let r = refused(
                        &mut fmu,
                        s,
                        f,
                        &format!("value[0] = {bad} (order 1 derivative of {name}, vr {vr}) is not a finite number"),
                    );
                    m.case(f, label(&format!("{name} = {bad}")), r);
                }
            }
        }
    }
    m.finish("input and output derivatives");
}
