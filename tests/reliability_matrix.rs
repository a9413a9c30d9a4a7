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
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi_core::state::MachineState;
use servo_fmu::operations::Function;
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

#[path = "matrix2/states.rs"]
mod states;

#[path = "matrix2/instantiate_and_fmu_states.rs"]
mod instantiate_and_fmu_states;

#[path = "matrix2/scalars_and_derivatives.rs"]
mod scalars_and_derivatives;

#[path = "matrix2/values.rs"]
mod values;
