//! The FMI 3.0 functions through the C ABI (the exported `fmi3*` symbols of the library):
//! lifecycle per interface, illegal calls, typed access and wrong sizes, time and the event
//! indicators as variables, FMU-state round trips, the exact Jacobians (directional and
//! adjoint), the early return of a step at a barrier crossing, and each FMI 3.0 instance
//! against its FMI 2.0 twin (bit-identical: the same core and model code).

use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi3::types::*;
use servo_fmu::fmi3::*;
use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_me, Log3};
use servo_fmu::test_support::{callbacks, guid_c, Instantiate, Recorder};
use servo_model::arrays::StateSegments;
use servo_model::dyn_model::TrailingVrs;
use servo_model::fmus::{FmuDescriptor, ModelEntry, MODELS};
use servo_model::variables::{Causality, VarType};

const OK: fmi3Status = fmi3Status::fmi3OK;
const ERROR: fmi3Status = fmi3Status::fmi3Error;

fn entry(model: &str) -> &'static ModelEntry {
    MODELS
        .iter()
        .find(|e| e.model_identifier == model)
        .expect("a model of the registry")
}

fn outputs(d: &FmuDescriptor) -> Vec<u32> {
    d.variables
        .iter()
        .filter(|v| v.var_type == VarType::Real && v.meta.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}

fn vr_of(d: &FmuDescriptor, name: &str) -> u32 {
    d.variables
        .iter()
        .find(|v| v.meta.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// EnterInitializationMode (start 0, no stop time) and ExitInitializationMode.
fn initialize(c: fmi3Instance) {
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi3ExitInitializationMode(c), OK);
    }
}

struct Step {
    status: fmi3Status,
    event: bool,
    terminate: bool,
    early: bool,
    last: f64,
}

fn do_step(c: fmi3Instance, t: f64, h: f64) -> Step {
    let (mut e, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
    // SAFETY: live instance; valid out-pointers.
    let status = unsafe { fmi3DoStep(c, t, h, 0, &mut e, &mut term, &mut early, &mut last) };
    assert!(e <= 1 && term <= 1 && early <= 1, "Booleans written as 0/1");
    Step {
        status,
        event: e == 1,
        terminate: term == 1,
        early: early == 1,
        last,
    }
}

fn get(c: fmi3Instance, vr: &[u32]) -> (fmi3Status, Vec<f64>) {
    let mut v = vec![f64::NAN; vr.len()];
    // SAFETY: live instance; both arrays hold vr.len() elements.
    let s = unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len()) };
    (s, v)
}

fn free(c: fmi3Instance) {
    // SAFETY: live instance, freed once.
    unsafe { fmi3FreeInstance(c) }
}

/// Every model, Co-Simulation: the FMI 3.0 instance gives the same outputs, bit for bit,
/// as an FMI 2.0 instance of the same model after the same steps.
#[test]
fn every_model_cs_reproduces_its_fmi2_twin_bit_for_bit() {
    for e in MODELS {
        let d = (e.describe)();
        let out = outputs(&d);
        let log = Log3::default();
        let c3 = instantiate_cs(e, &log, false, false);
        assert!(!c3.is_null(), "{}: {:?}", e.model_identifier, log.all());
        initialize(c3);
        let rec = Recorder::default();
        let guid = guid_c(e);
        let cb = callbacks(&rec);
        // SAFETY: valid strings and callbacks.
        let c2 = unsafe { Instantiate::of(e, c"twin", &guid, &cb).call() };
        assert!(!c2.is_null());
        // SAFETY: live FMI 2.0 instance.
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
        }
        let h = 1e-3;
        for k in 0..200 {
            let t = k as f64 * h;
            let s3 = do_step(c3, t, h);
            // SAFETY: live instance.
            let s2 = unsafe { fmi2DoStep(c2, t, h, fmi2True) };
            // the controller alone stops at a barrier: FMI 2.0 with Discard, FMI 3.0 with
            // a Warning and terminateSimulation
            if s2 != fmi2Status::fmi2OK {
                assert_eq!(s2, fmi2Status::fmi2Discard);
                assert_eq!(
                    s3.status,
                    fmi3Status::fmi3Warning,
                    "{} step {k}",
                    e.model_identifier
                );
                assert!(s3.terminate && !s3.early);
                let mut t2 = 0.0;
                // SAFETY: live instance; valid out-pointer.
                unsafe { fmi2GetRealStatus(c2, fmi2LastSuccessfulTime, &mut t2) };
                assert_eq!(s3.last, t2, "both stop at the same point");
                break;
            }
            assert_eq!(s3.status, OK, "{} step {k}", e.model_identifier);
            assert_eq!(
                s3.last,
                (k + 1) as f64 * h,
                "the drift-free communication time"
            );
            let (st, a) = get(c3, &out);
            assert_eq!(st, OK);
            let mut b = vec![0.0; out.len()];
            // SAFETY: live instance; arrays of out.len().
            unsafe { fmi2GetReal(c2, out.as_ptr(), out.len(), b.as_mut_ptr()) };
            for (i, (x, y)) in a.iter().zip(&b).enumerate() {
                assert_eq!(
                    x.to_bits(),
                    y.to_bits(),
                    "{} vr {}",
                    e.model_identifier,
                    out[i]
                );
            }
        }
        free(c3);
        // SAFETY: live instance, freed once.
        unsafe { fmi2FreeInstance(c2) };
        assert!(log.errors_since(0).is_empty(), "{:?}", log.all());
    }
}

/// The states FMI 3.0 lists for a model in its default configuration (the plant's, then
/// the active weights), as ranges of the FMI 2.0 state vector.
fn listed_states(e: &ModelEntry, d: &FmuDescriptor) -> StateSegments {
    let m = (e.create)();
    let table = d.variables.len() - m.me_variables().len();
    if d.arrays.arrays.is_empty() {
        StateSegments::all(d.me.states.len())
    } else {
        d.arrays.state_segments(&*m, table)
    }
}

/// Every model, Model Exchange: states, derivatives, event indicators and nominals through
/// FMI 3.0 equal FMI 2.0's at the same point (3.0 lists the plant's states and the active
/// weights, 2.0 all 3 x 256 weight slots), and the counts are those of the XML.
#[test]
fn every_model_me_matches_its_fmi2_twin() {
    for e in MODELS {
        let d = (e.describe)();
        let (n, m) = (d.me.states.len(), d.me.event_indicators.len());
        let seg = listed_states(e, &d);
        let n3 = seg.len();
        if !d.arrays.arrays.is_empty() {
            assert_eq!(
                n3,
                n - 3 * 255,
                "{}: three weights at grid 1 x 1 x 1",
                e.model_identifier
            );
        }
        let log = Log3::default();
        let c3 = instantiate_me(e, &log);
        assert!(!c3.is_null());
        let rec = Recorder::default();
        let guid = guid_c(e);
        let cb = callbacks(&rec);
        let me2 = Instantiate {
            fmu_type: fmi2ModelExchange,
            ..Instantiate::of(e, c"twin", &guid, &cb)
        };
        // SAFETY: valid strings and callbacks.
        let c2 = unsafe { me2.call() };
        // SAFETY: live instances; every array has the announced size.
        unsafe {
            let (mut n3, mut m3) = (0, 0);
            assert_eq!(fmi3GetNumberOfContinuousStates(c3, &mut n3), OK);
            assert_eq!(fmi3GetNumberOfEventIndicators(c3, &mut m3), OK);
            assert_eq!((n3, m3), (seg.len(), m), "{}", e.model_identifier);
            let n3 = seg.len();
            initialize(c3);
            assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
            let mut upd = [0u8; 5];
            let mut next = 0.0;
            let [a, b, cc, dd, ee] = &mut upd;
            assert_eq!(
                fmi3UpdateDiscreteStates(c3, a, b, cc, dd, ee, &mut next),
                OK
            );
            assert_eq!(upd[1], 0, "no termination at the start");
            assert_eq!(fmi3EnterContinuousTimeMode(c3), OK);
            let mut info = std::mem::zeroed::<fmi2EventInfo>();
            assert_eq!(fmi2NewDiscreteStates(c2, &mut info), fmi2Status::fmi2OK);
            assert_eq!(fmi2EnterContinuousTimeMode(c2), fmi2Status::fmi2OK);
            let t = 0.05;
            assert_eq!(fmi3SetTime(c3, t), OK);
            assert_eq!(fmi2SetTime(c2, t), fmi2Status::fmi2OK);
            let mut x = vec![0.0; n3];
            assert_eq!(fmi3GetContinuousStates(c3, x.as_mut_ptr(), n3), OK);
            let mut x2 = vec![0.0; n];
            assert_eq!(
                fmi2GetContinuousStates(c2, x2.as_mut_ptr(), n),
                fmi2Status::fmi2OK
            );
            let mut listed = vec![0.0; n3];
            seg.gather(&x2, &mut listed);
            assert_eq!(x, listed, "{}: the listed states", e.model_identifier);
            for (i, v) in x.iter_mut().enumerate() {
                *v *= 1.0 + 1e-3 * (i % 7) as f64; // a point off the start
            }
            seg.scatter(&x, &mut x2);
            assert_eq!(fmi3SetContinuousStates(c3, x.as_ptr(), n3), OK);
            assert_eq!(
                fmi2SetContinuousStates(c2, x2.as_ptr(), n),
                fmi2Status::fmi2OK
            );
            let (mut d3, mut d2) = (vec![0.0; n3], vec![1.0; n]);
            assert_eq!(
                fmi3GetContinuousStateDerivatives(c3, d3.as_mut_ptr(), n3),
                OK
            );
            assert_eq!(
                fmi2GetDerivatives(c2, d2.as_mut_ptr(), n),
                fmi2Status::fmi2OK
            );
            seg.gather(&d2, &mut listed);
            assert_eq!(d3, listed, "{}", e.model_identifier);
            // the inactive slots have derivative 0 in FMI 2.0 (so 3.0 drops nothing)
            let mut back = d2.clone();
            seg.scatter(&vec![0.0; n3], &mut back);
            assert!(back.iter().all(|v| *v == 0.0), "{}", e.model_identifier);
            let (mut z3, mut z2) = (vec![0.0; m], vec![1.0; m]);
            assert_eq!(fmi3GetEventIndicators(c3, z3.as_mut_ptr(), m), OK);
            assert_eq!(
                fmi2GetEventIndicators(c2, z2.as_mut_ptr(), m),
                fmi2Status::fmi2OK
            );
            assert_eq!(z3, z2, "{}", e.model_identifier);
            // the event indicators and time as Float64 variables
            let tv = d.trailing_vrs();
            let vrs: Vec<u32> = std::iter::once(tv.time)
                .chain((0..m as u32).map(|i| tv.first_event_indicator + i))
                .collect();
            let (st, v) = get(c3, &vrs);
            assert_eq!(st, OK);
            assert_eq!(v[0], t);
            assert_eq!(&v[1..], &z3[..]);
            let mut nom = vec![0.0; n3];
            assert_eq!(
                fmi3GetNominalsOfContinuousStates(c3, nom.as_mut_ptr(), n3),
                OK
            );
            assert!(nom.iter().all(|v| *v > 0.0));
            let (mut enter, mut term) = (9u8, 9u8);
            assert_eq!(
                fmi3CompletedIntegratorStep(c3, 1, &mut enter, &mut term),
                OK
            );
            assert_eq!((enter, term), (0, 0));
            // wrong sizes are refused naming the FMI 3.0 argument
            let from = log.len();
            assert_eq!(
                fmi3GetContinuousStates(c3, x.as_mut_ptr(), n3.saturating_sub(1)),
                ERROR
            );
            let errs = log.errors_since(from);
            assert!(
                errs.len() == 1
                    && errs[0].starts_with("fmi3GetContinuousStates:")
                    && errs[0].contains("nContinuousStates"),
                "{errs:?}"
            );
            free(c3);
            fmi2FreeInstance(c2);
        }
    }
}

/// Illegal calls name the FMI 3.0 function and state; functions of the other interface
/// say so; an FMI 2.0 instance is refused by FMI 3.0 functions and the reverse.
#[test]
fn illegal_calls_are_errors_named_in_fmi3_terms() {
    let e = entry("HydraulicServo");
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    let s = do_step(c, 0.0, 1e-3);
    assert_eq!(s.status, ERROR);
    let errs = log.errors_since(0);
    assert_eq!(errs, ["fmi3DoStep: illegal call in state Instantiated"]);
    // SAFETY: live instance.
    unsafe { assert_eq!(fmi3Reset(c), OK) };
    initialize(c);
    let from = log.len();
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi3SetTime(c, 1.0) }, ERROR);
    let errs = log.errors_since(from);
    assert!(
        errs[0].starts_with(
            "fmi3SetTime: illegal call in state StepMode: not a function of the interface"
        ) && errs[0].contains("fmi3CoSimulation"),
        "{errs:?}"
    );
    // SAFETY: live instance.
    unsafe { assert_eq!(fmi3Reset(c), OK) };
    initialize(c);
    // Event Mode needs eventModeUsed
    let from = log.len();
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi3EnterEventMode(c) }, ERROR);
    assert!(log.errors_since(from)[0].contains("eventModeUsed = false"));
    // an FMI 3.0 instance passed to an FMI 2.0 function
    let from = log.len();
    // SAFETY: the instance is one of this library's.
    assert_eq!(
        unsafe { fmi2Terminate(c as fmi2Component) },
        fmi2Status::fmi2Error
    );
    assert!(log.errors_since(from)[0].contains("instance of FMI 3.0"));
    free(c);
    // and the FMI 3.0 functions refuse NULL and foreign pointers without touching them
    let mut junk = [0u64; 4];
    // SAFETY: NULL and a pointer to memory that is not an instance (cookie check only).
    unsafe {
        assert_eq!(fmi3Terminate(std::ptr::null_mut()), ERROR);
        assert_eq!(fmi3Terminate(junk.as_mut_ptr() as fmi3Instance), ERROR);
        fmi3FreeInstance(std::ptr::null_mut());
    }
    // wrong instantiation token
    let log = Log3::default();
    // SAFETY: valid strings and logger.
    let c = unsafe {
        fmi3InstantiateModelExchange(
            c"x".as_ptr(),
            c"{not-a-token}".as_ptr(),
            std::ptr::null(),
            0,
            0,
            log.env(),
            Some(servo_fmu::test_support::fmi3::log3),
        )
    };
    assert!(c.is_null());
    assert!(log.errors_since(0)[0].contains("wrong instantiationToken '{not-a-token}'"));
    // Scheduled Execution is not offered
    let log = Log3::default();
    // SAFETY: valid strings and logger.
    let c = unsafe {
        fmi3InstantiateScheduledExecution(
            c"x".as_ptr(),
            c"t".as_ptr(),
            std::ptr::null(),
            0,
            0,
            log.env(),
            Some(servo_fmu::test_support::fmi3::log3),
            None,
            None,
            None,
        )
    };
    assert!(c.is_null());
    assert!(log.errors_since(0)[0].contains("ScheduledExecution"));
}

/// Typed access: wrong sizes, unknown references, the types no variable has, time and the
/// event indicators (read-only), Booleans as bytes.
#[test]
fn typed_access_and_bad_input() {
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    initialize(c);
    let x1 = vr_of(&d, "x1");
    let tv: TrailingVrs = d.trailing_vrs();
    // SAFETY: live instance; every array is at least as long as the count given.
    unsafe {
        let mut v = [0.0; 2];
        let from = log.len();
        assert_eq!(
            fmi3GetFloat64(c, [x1].as_ptr(), 1, v.as_mut_ptr(), 2),
            ERROR
        );
        let errs = log.errors_since(from);
        assert!(
            errs[0].starts_with("fmi3GetFloat64:")
                && errs[0].contains("1 value references but 2 values"),
            "{errs:?}"
        );
        assert_eq!(fmi3Reset(c), OK);
        initialize(c);
        let from = log.len();
        let mut f32s = [0f32; 1];
        assert_eq!(
            fmi3GetFloat32(c, [x1].as_ptr(), 1, f32s.as_mut_ptr(), 1),
            ERROR
        );
        let errs = log.errors_since(from);
        assert!(
            errs[0].contains("no Float32 variables")
                && errs[0].contains("x1 is a Float64 variable"),
            "{errs:?}"
        );
        assert_eq!(fmi3Reset(c), OK);
        initialize(c);
        // nValueReferences = 0 of an absent type is fine
        assert_eq!(
            fmi3GetInt64(c, std::ptr::null(), 0, std::ptr::null_mut(), 0),
            OK
        );
        // time: readable, not settable
        let (st, t) = get(c, &[tv.time]);
        assert_eq!((st, t[0]), (OK, 0.0));
        let s = do_step(c, 0.0, 0.01);
        assert_eq!(s.status, OK);
        assert_eq!(get(c, &[tv.time]).1[0], 0.01);
        let from = log.len();
        assert_eq!(
            fmi3SetFloat64(c, [tv.time].as_ptr(), 1, [1.0].as_ptr(), 1),
            ERROR
        );
        assert!(log.errors_since(from)[0].contains("is time, which cannot be set"));
        assert_eq!(fmi3Reset(c), OK);
        initialize(c);
        // beyond the last event indicator: unknown
        let beyond = tv.first_event_indicator + tv.event_indicators;
        let from = log.len();
        assert_eq!(get(c, &[beyond]).0, ERROR);
        let errs = log.errors_since(from);
        assert!(errs[0].contains(&format!("0..{}", beyond - 1)), "{errs:?}");
        assert_eq!(fmi3Reset(c), OK);
        initialize(c);
        // Booleans: the byte 2 is true; the output reads back as 0/1
        let ok = d
            .variables
            .iter()
            .find(|v| v.var_type == VarType::Boolean && v.meta.causality == Causality::Output)
            .expect("a Boolean output")
            .vr;
        let mut b = [7u8; 1];
        assert_eq!(fmi3GetBoolean(c, [ok].as_ptr(), 1, b.as_mut_ptr(), 1), OK);
        assert_eq!(b[0], 1);
        // NULL array with a count
        let from = log.len();
        assert_eq!(
            fmi3GetFloat64(c, std::ptr::null(), 1, v.as_mut_ptr(), 1),
            ERROR
        );
        assert!(log.errors_since(from)[0].contains("argument valueReferences is NULL"));
        free(c);
    }
}

/// A step that crosses a barrier: with Event Mode and early return, it returns early at
/// the last consistent point with the event, and Event Mode asks to terminate with the
/// reason; otherwise a Warning with terminateSimulation at that point (earlyReturn where
/// allowed).
#[test]
fn a_barrier_crossing_returns_early_with_the_event() {
    // the controller alone (measurements frozen) reaches a barrier within 2 s
    let e = entry("TvblfController");
    let h = 0.1;
    for (event_mode, early) in [(true, true), (false, false), (true, false), (false, true)] {
        let log = Log3::default();
        let c = instantiate_cs(e, &log, event_mode, early);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi3ExitInitializationMode(c), OK);
            if event_mode {
                // eventModeUsed: Event Mode after initialization
                let mut f = [0u8; 5];
                let mut next = 0.0;
                let [a, b, cc, dd, ee] = &mut f;
                assert_eq!(fmi3UpdateDiscreteStates(c, a, b, cc, dd, ee, &mut next), OK);
                assert_eq!(f[1], 0);
                assert_eq!(fmi3EnterStepMode(c), OK);
            }
        }
        let mut t = 0.0;
        let stop = loop {
            let s = do_step(c, t, h);
            if s.status != OK || s.early || s.terminate {
                break s;
            }
            t += h;
            assert!((s.last - t).abs() < 1e-12);
            assert!(t < 3.0, "no barrier crossing");
        };
        if event_mode && early {
            assert_eq!(stop.status, OK);
            assert!(stop.early && stop.event && !stop.terminate);
            assert!(
                stop.last > t - 1e-12 && stop.last < t + h,
                "{} in ({t}, {})",
                stop.last,
                t + h
            );
            let tv = (e.describe)().trailing_vrs();
            assert_eq!(
                get(c, &[tv.time]).1[0],
                stop.last,
                "the FMU stands where it stopped"
            );
            // SAFETY: live instance; valid out-pointers.
            unsafe {
                assert_eq!(fmi3EnterEventMode(c), OK);
                let mut f = [9u8; 5];
                let mut next = 0.0;
                let [a, b, cc, dd, ee] = &mut f;
                let from = log.len();
                assert_eq!(
                    fmi3UpdateDiscreteStates(c, a, b, cc, dd, ee, &mut next),
                    fmi3Status::fmi3Warning
                );
                assert_eq!(f, [0, 1, 0, 0, 0], "terminateSimulation only");
                let msgs: Vec<String> = log.all()[from..]
                    .iter()
                    .map(|r| r.message.clone())
                    .collect();
                assert!(
                    msgs.iter()
                        .any(|m| m.contains("barrier") && m.contains("terminateSimulation = true")),
                    "{msgs:?}"
                );
                // fmpy enters Step Mode before it ends: a Warning, and the next step stays
                assert_eq!(fmi3EnterStepMode(c), fmi3Status::fmi3Warning);
                let again = do_step(c, stop.last, h);
                assert_eq!(again.status, fmi3Status::fmi3Warning);
                assert!(again.terminate && again.early && again.last == stop.last);
                assert!(log.errors_since(from).is_empty());
                assert_eq!(fmi3Terminate(c), OK);
            }
        } else {
            // FMI 3.0's Discard would mean "unchanged since the call": a stop at the last
            // consistent point is a Warning with terminateSimulation instead
            assert_eq!(stop.status, fmi3Status::fmi3Warning);
            assert!(stop.terminate && !stop.event);
            assert_eq!(stop.early, early, "earlyReturn exactly where allowed");
            assert!(stop.last > t - 1e-12 && stop.last < t + h);
            let msgs: Vec<String> = log.all().iter().map(|r| r.message.clone()).collect();
            assert!(
                msgs.iter().any(|m| m.starts_with("fmi3DoStep:")
                    && m.contains("barrier")
                    && m.contains("terminateSimulation = true")),
                "{msgs:?}"
            );
            // Get is legal, a further step is refused with the state named, Terminate ends it
            let out = outputs(&(e.describe)());
            assert!(get(c, &out).1.iter().all(|v| v.is_finite()));
            let from = log.len();
            assert_eq!(do_step(c, stop.last, h).status, ERROR);
            assert!(log.errors_since(from)[0].contains("StepMode after terminateSimulation"));
        }
        free(c);
    }
}

/// FMU states: get, serialize, deserialize, set; the continuation is bit-identical; an
/// FMI 2.0 image of the same model loads too (the same checked format).
#[test]
fn fmu_state_round_trip_continues_bit_for_bit() {
    let e = entry("PaperExample");
    let d = (e.describe)();
    let out = outputs(&d);
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    initialize(c);
    for k in 0..5 {
        assert_eq!(do_step(c, k as f64 * 0.01, 0.01).status, OK);
    }
    // SAFETY: live instance; valid pointers; each state freed once.
    unsafe {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut s), OK);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut size), OK);
        let mut buf = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(c, s, buf.as_mut_ptr(), size), OK);
        assert_eq!(do_step(c, 0.05, 0.01).status, OK);
        let a = get(c, &out).1;
        let mut s2: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3DeserializeFMUState(c, buf.as_ptr(), size, &mut s2), OK);
        assert_eq!(fmi3SetFMUState(c, s2), OK);
        assert_eq!(do_step(c, 0.05, 0.01).status, OK);
        let b = get(c, &out).1;
        assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
        // a wrong size is refused naming the FMI 3.0 function
        let from = log.len();
        assert_eq!(
            fmi3SerializeFMUState(c, s, buf.as_mut_ptr(), size - 1),
            ERROR
        );
        let errs = log.errors_since(from);
        assert!(errs[0].contains("fmi3SerializedFMUStateSize"), "{errs:?}");
        assert_eq!(fmi3FreeFMUState(c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(fmi3FreeFMUState(c, &mut s2), OK);
        free(c);
    }
}

/// `fmi3GetAdjointDerivative` is seed^T J for the same J as the directional derivative
/// (Model Exchange: derivatives and outputs with respect to states and inputs).
#[test]
fn adjoint_is_the_transpose_of_the_directional_derivative() {
    let e = entry("HydraulicServo");
    let d = (e.describe)();
    let log = Log3::default();
    let c = instantiate_me(e, &log);
    initialize(c);
    let knowns: Vec<u32> =
        d.me.states
            .iter()
            .map(|s| s.state_vr)
            .chain(
                d.variables
                    .iter()
                    .filter(|v| v.var_type == VarType::Real && v.meta.causality == Causality::Input)
                    .map(|v| v.vr),
            )
            .collect();
    let unknowns: Vec<u32> =
        d.me.states
            .iter()
            .map(|s| s.derivative_vr)
            .chain(outputs(&d))
            .collect();
    let (nk, nu) = (knowns.len(), unknowns.len());
    // J column by column from the directional derivative
    let mut jac = vec![vec![0.0; nu]; nk];
    for (j, col) in jac.iter_mut().enumerate() {
        let mut seed = vec![0.0; nk];
        seed[j] = 1.0;
        // SAFETY: live instance; every array has its announced size.
        let st = unsafe {
            fmi3GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                nu,
                knowns.as_ptr(),
                nk,
                seed.as_ptr(),
                nk,
                col.as_mut_ptr(),
                nu,
            )
        };
        assert_eq!(st, OK, "{:?}", log.all());
    }
    assert!(jac.iter().flatten().any(|v| *v != 0.0));
    let w: Vec<f64> = (0..nu).map(|i| 1.0 + i as f64 * 0.25).collect();
    let mut adj = vec![f64::NAN; nk];
    // SAFETY: live instance; every array has its announced size.
    let st = unsafe {
        fmi3GetAdjointDerivative(
            c,
            unknowns.as_ptr(),
            nu,
            knowns.as_ptr(),
            nk,
            w.as_ptr(),
            nu,
            adj.as_mut_ptr(),
            nk,
        )
    };
    assert_eq!(st, OK);
    for (j, a) in adj.iter().enumerate() {
        let expected: f64 = jac[j].iter().zip(&w).map(|(x, y)| x * y).sum();
        assert!(
            (a - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "known {j}: {a} vs {expected}"
        );
    }
    // the sizes of FMI 3.0: nSeed = nUnknowns for the adjoint
    let from = log.len();
    // SAFETY: live instance; arrays at least as long as the counts.
    let st = unsafe {
        fmi3GetAdjointDerivative(
            c,
            unknowns.as_ptr(),
            nu,
            knowns.as_ptr(),
            nk,
            w.as_ptr(),
            nu - 1,
            adj.as_mut_ptr(),
            nk,
        )
    };
    assert_eq!(st, ERROR);
    assert!(log.errors_since(from)[0].starts_with("fmi3GetAdjointDerivative:"));
    free(c);
}

/// The capabilities the XML declares false answer fmi3Error with their reason.
#[test]
fn capabilities_not_offered_say_why() {
    let e = entry("HydraulicServo");
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    // SAFETY: live instance; the other arguments are not read.
    unsafe {
        let from = log.len();
        assert_eq!(fmi3EnterConfigurationMode(c), ERROR);
        assert!(log.errors_since(from)[0].contains("no structural parameters"));
        assert_eq!(fmi3Reset(c), OK);
        // fmi3EvaluateDiscreteStates is an Event Mode function (3.0.2 section 2.3.5):
        // elsewhere an illegal call, in Event Mode the missing capability
        let from = log.len();
        assert_eq!(fmi3EvaluateDiscreteStates(c), ERROR);
        assert_eq!(
            log.errors_since(from),
            ["fmi3EvaluateDiscreteStates: illegal call in state Instantiated"]
        );
        assert_eq!(fmi3Reset(c), OK);
        let me = instantiate_me(e, &log);
        initialize(me);
        let from = log.len();
        assert_eq!(fmi3EvaluateDiscreteStates(me), ERROR);
        assert!(log.errors_since(from)[0].contains("providesEvaluateDiscreteStates"));
        free(me);
        // (legal in Initialization and Event Mode: elsewhere an illegal call)
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        let from = log.len();
        assert_eq!(
            fmi3GetIntervalDecimal(
                c,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            ERROR
        );
        assert!(log.errors_since(from)[0].contains("no clocks"));
        assert_eq!(fmi3Reset(c), OK);
        let mut n = 0;
        let from = log.len();
        assert_eq!(fmi3GetNumberOfVariableDependencies(c, 0, &mut n), ERROR);
        assert!(log.errors_since(from)[0].contains("providesPerElementDependencies"));
        // the instance is usable after Reset
        assert_eq!(fmi3Reset(c), OK);
        initialize(c);
        assert_eq!(do_step(c, 0.0, 1e-3).status, OK);
        let v = CStr_version();
        assert_eq!(v, "3.0");
        free(c);
    }
}

#[allow(non_snake_case)]
fn CStr_version() -> String {
    // SAFETY: fmi3GetVersion returns a static NUL-terminated string.
    unsafe { std::ffi::CStr::from_ptr(fmi3GetVersion()) }
        .to_string_lossy()
        .into_owned()
}

/// NULL arrays and out-pointers with counts > 0: every FMI 3.0 function with such an
/// argument refuses it with fmi3Error naming the function and the argument, nothing is
/// written, and the instance is usable again after fmi3Reset.
#[test]
fn null_arrays_and_out_pointers_are_refused_naming_the_argument() {
    use std::ptr::{null, null_mut};
    let e = entry("TvblfController");
    let n = (e.describe)().me.states.len();
    type Call = Box<dyn Fn(fmi3Instance) -> fmi3Status>;
    let vr = [0u32];
    // SAFETY (every closure): `c` is a live instance; each non-NULL array holds its count.
    let cs: Vec<(&str, &str, Call)> = vec![
        (
            "fmi3GetFloat64",
            "valueReferences",
            Box::new(|c| unsafe { fmi3GetFloat64(c, null(), 1, [0.0].as_mut_ptr(), 1) }),
        ),
        (
            "fmi3GetFloat64",
            "values",
            Box::new(move |c| unsafe { fmi3GetFloat64(c, vr.as_ptr(), 1, null_mut(), 1) }),
        ),
        (
            "fmi3SetFloat64",
            "values",
            Box::new(move |c| unsafe { fmi3SetFloat64(c, vr.as_ptr(), 1, null(), 1) }),
        ),
        (
            "fmi3GetInt32",
            "values",
            Box::new(move |c| unsafe { fmi3GetInt32(c, vr.as_ptr(), 1, null_mut(), 1) }),
        ),
        (
            "fmi3SetBoolean",
            "values",
            Box::new(move |c| unsafe { fmi3SetBoolean(c, vr.as_ptr(), 1, null(), 1) }),
        ),
        (
            "fmi3GetBinary",
            "valueSizes",
            Box::new(move |c| unsafe {
                fmi3GetBinary(c, vr.as_ptr(), 1, null_mut(), [null(); 1].as_mut_ptr(), 1)
            }),
        ),
        (
            "fmi3GetString",
            "values",
            Box::new(move |c| unsafe { fmi3GetString(c, vr.as_ptr(), 1, null_mut(), 1) }),
        ),
        (
            "fmi3GetOutputDerivatives",
            "orders",
            Box::new(move |c| unsafe {
                fmi3GetOutputDerivatives(c, vr.as_ptr(), 1, null(), [0.0].as_mut_ptr(), 1)
            }),
        ),
        (
            "fmi3DoStep",
            "eventHandlingNeeded",
            Box::new(|c| unsafe {
                fmi3DoStep(c, 0.0, 1e-3, 0, null_mut(), &mut 0, &mut 0, &mut 0.0)
            }),
        ),
        (
            "fmi3DoStep",
            "lastSuccessfulTime",
            Box::new(|c| unsafe {
                fmi3DoStep(c, 0.0, 1e-3, 0, &mut 0, &mut 0, &mut 0, null_mut())
            }),
        ),
        (
            "fmi3GetDirectionalDerivative",
            "unknowns",
            Box::new(move |c| unsafe {
                fmi3GetDirectionalDerivative(
                    c,
                    null(),
                    1,
                    vr.as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    1,
                    [0.0].as_mut_ptr(),
                    1,
                )
            }),
        ),
        (
            "fmi3GetDirectionalDerivative",
            "sensitivity",
            Box::new(move |c| unsafe {
                fmi3GetDirectionalDerivative(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    1,
                    null_mut(),
                    1,
                )
            }),
        ),
        (
            "fmi3GetAdjointDerivative",
            "seed",
            Box::new(move |c| unsafe {
                fmi3GetAdjointDerivative(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    null(),
                    1,
                    [0.0].as_mut_ptr(),
                    1,
                )
            }),
        ),
        (
            "fmi3GetFMUState",
            "FMUState",
            Box::new(|c| unsafe { fmi3GetFMUState(c, null_mut()) }),
        ),
        (
            "fmi3SetFMUState",
            "FMUState",
            Box::new(|c| unsafe { fmi3SetFMUState(c, null_mut()) }),
        ),
        (
            "fmi3SerializedFMUStateSize",
            "FMUState",
            Box::new(|c| unsafe { fmi3SerializedFMUStateSize(c, null_mut(), &mut 0) }),
        ),
        (
            "fmi3DeserializeFMUState",
            "serializedState",
            Box::new(|c| unsafe { fmi3DeserializeFMUState(c, null(), 8, &mut null_mut()) }),
        ),
        (
            "fmi3SetDebugLogging",
            "categories",
            Box::new(|c| unsafe { fmi3SetDebugLogging(c, 1, 2, null()) }),
        ),
    ];
    let me: Vec<(&str, &str, Call)> = vec![
        (
            "fmi3GetContinuousStates",
            "continuousStates",
            Box::new(move |c| unsafe { fmi3GetContinuousStates(c, null_mut(), n) }),
        ),
        (
            "fmi3SetContinuousStates",
            "continuousStates",
            Box::new(move |c| unsafe { fmi3SetContinuousStates(c, null(), n) }),
        ),
        (
            "fmi3GetContinuousStateDerivatives",
            "derivatives",
            Box::new(move |c| unsafe { fmi3GetContinuousStateDerivatives(c, null_mut(), n) }),
        ),
        (
            "fmi3GetEventIndicators",
            "eventIndicators",
            Box::new(|c| unsafe { fmi3GetEventIndicators(c, null_mut(), 3) }),
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            "nominals",
            Box::new(move |c| unsafe { fmi3GetNominalsOfContinuousStates(c, null_mut(), n) }),
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            "nContinuousStates",
            Box::new(|c| unsafe { fmi3GetNumberOfContinuousStates(c, null_mut()) }),
        ),
        (
            "fmi3CompletedIntegratorStep",
            "terminateSimulation",
            Box::new(|c| unsafe { fmi3CompletedIntegratorStep(c, 1, &mut 0, null_mut()) }),
        ),
        (
            "fmi3UpdateDiscreteStates",
            "nextEventTime",
            Box::new(|c| unsafe {
                fmi3UpdateDiscreteStates(c, &mut 0, &mut 0, &mut 0, &mut 0, &mut 0, null_mut())
            }),
        ),
    ];
    let mut cases = 0;
    for (model_exchange, calls) in [(false, cs), (true, me)] {
        for (f, arg, call) in calls {
            let log = Log3::default();
            let c = if model_exchange {
                instantiate_me(e, &log)
            } else {
                instantiate_cs(e, &log, false, false)
            };
            initialize(c);
            if model_exchange && f != "fmi3UpdateDiscreteStates" {
                // SAFETY: live instance.
                unsafe { assert_eq!(fmi3EnterContinuousTimeMode(c), OK) };
            }
            let from = log.len();
            assert_eq!(call(c), ERROR, "{f}({arg} = NULL)");
            let errs = log.errors_since(from);
            assert!(
                errs.len() == 1
                    && errs[0].starts_with(&format!("{f}:"))
                    && errs[0].contains(&format!("argument {arg} is NULL")),
                "{f}({arg}): {errs:?}"
            );
            // SAFETY: live instance.
            unsafe { assert_eq!(fmi3Reset(c), OK) };
            initialize(c);
            free(c);
            cases += 1;
        }
    }
    println!("FMI 3.0 NULL-argument cases: {cases}");
    assert_eq!(cases, 26);
}

// ===== arrays and structural parameters (the network grid) ================================

fn set_u64(c: fmi3Instance, vr: &[u32], v: &[u64]) -> fmi3Status {
    // SAFETY: live instance; both arrays hold their lengths.
    unsafe { fmi3SetUInt64(c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len()) }
}

fn get_n(c: fmi3Instance, vr: &[u32], n: usize) -> (fmi3Status, Vec<f64>) {
    let mut v = vec![f64::NAN; n];
    // SAFETY: live instance; `v` holds n values.
    let s = unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n) };
    (s, v)
}

/// The value references of the structural parameters net.grid1..3 (the model layer's).
fn grid_vrs(d: &FmuDescriptor) -> Vec<u32> {
    assert_eq!(d.arrays.structural.len(), 3, "{}", d.info.model_identifier);
    d.arrays.structural.clone()
}

/// The grid through Configuration Mode: (g1, g2, g3), then the Gaussian basis on.
fn configure(c: fmi3Instance, d: &FmuDescriptor, grid: [u64; 3]) {
    let g = grid_vrs(d);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi3EnterConfigurationMode(c), OK);
        assert_eq!(set_u64(c, &g, &grid), OK);
        assert_eq!(fmi3ExitConfigurationMode(c), OK);
        let gauss = vr_of(d, "net.gaussian");
        assert_eq!(
            fmi3SetBoolean(c, [gauss].as_ptr(), 1, [1u8].as_ptr(), 1),
            OK
        );
    }
}

/// The structural parameters at their edges: settable in Configuration Mode only (and
/// nothing else there), UInt64 only, 1..256 each, their product at most 256 (checked
/// when Configuration Mode is left), Reconfiguration Mode refused; 1 node and 256 nodes
/// give the Model Exchange state vectors 5 + 3 and 5 + 768 of ServoLoop.
#[test]
fn structural_parameters_at_their_edges() {
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let g = grid_vrs(&d);
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    let expect_error = |status: fmi3Status, from: usize, parts: &[&str]| {
        assert_eq!(status, ERROR);
        let errs = log.errors_since(from);
        assert!(
            errs.len() == 1 && parts.iter().all(|p| errs[0].contains(p)),
            "{parts:?}: {errs:?}"
        );
    };
    // SAFETY: live instance; every array holds its count.
    unsafe {
        let mut u = [9u64; 3];
        assert_eq!(fmi3GetUInt64(c, g.as_ptr(), 3, u.as_mut_ptr(), 3), OK);
        assert_eq!(u, [1, 1, 1], "the paper's one node per network");
        let from = log.len();
        expect_error(
            set_u64(c, &g[..1], &[2]),
            from,
            &[
                "fmi3SetUInt64:",
                "net.grid1",
                "Configuration Mode only",
                "Instantiated",
            ],
        );
        assert_eq!(fmi3Reset(c), OK);
        let from = log.len();
        expect_error(
            fmi3SetInt32(c, g.as_ptr(), 1, [2].as_ptr(), 1),
            from,
            &["fmi3SetInt32:", "net.grid1", "UInt64"],
        );
        assert_eq!(fmi3Reset(c), OK);
        let from = log.len();
        let span = vr_of(&d, "net.span");
        expect_error(
            set_u64(c, &[span], &[1]),
            from,
            &[
                "net.span is a Float64 variable",
                "net.grid1, net.grid2, net.grid3",
            ],
        );
        assert_eq!(fmi3Reset(c), OK);
        // in Configuration Mode only the structural parameters
        assert_eq!(fmi3EnterConfigurationMode(c), OK);
        let from = log.len();
        expect_error(
            fmi3SetFloat64(c, [span].as_ptr(), 1, [0.5].as_ptr(), 1),
            from,
            &["net.span", "only the structural parameters"],
        );
        assert_eq!(fmi3Reset(c), OK);
        for (bad, what) in [
            (0u64, "net.grid1"),
            (257, "net.grid1"),
            (u64::MAX, "net.grid1"),
        ] {
            assert_eq!(fmi3EnterConfigurationMode(c), OK);
            let from = log.len();
            expect_error(
                set_u64(c, &g[..1], &[bad]),
                from,
                &[what, "nothing was set"],
            );
            assert_eq!(fmi3Reset(c), OK);
        }
        // each in range, the product not: refused when leaving Configuration Mode
        assert_eq!(fmi3EnterConfigurationMode(c), OK);
        assert_eq!(set_u64(c, &g, &[16, 16, 2]), OK);
        let from = log.len();
        expect_error(
            fmi3ExitConfigurationMode(c),
            from,
            &[
                "fmi3ExitConfigurationMode:",
                "net.grid1*net.grid2*net.grid3 = 16*16*2 = 512",
                "1 to 256",
            ],
        );
        assert_eq!(fmi3Reset(c), OK);
        assert_eq!(fmi3GetUInt64(c, g.as_ptr(), 3, u.as_mut_ptr(), 3), OK);
        assert_eq!(u, [1, 1, 1], "Reset restores the start values");
        // Reconfiguration Mode (from Step Mode) is refused
        initialize(c);
        let from = log.len();
        expect_error(
            fmi3EnterConfigurationMode(c),
            from,
            &["Reconfiguration Mode", "StepMode"],
        );
        free(c);
    }
    // 1 and 256 nodes in Model Exchange
    for (grid, nodes) in [([1u64, 1, 1], 1usize), ([16, 16, 1], 256)] {
        let c = instantiate_me(e, &log);
        configure(c, &d, grid);
        let mut n = 0;
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut n), OK);
            assert_eq!(n, 5 + 3 * nodes, "{grid:?}");
            initialize(c);
            let mut x = vec![0.0; n];
            assert_eq!(fmi3GetContinuousStates(c, x.as_mut_ptr(), n), OK);
            let w1 = vr_of(&d, "weights.W1[1]");
            let (st, w) = get_n(c, &[w1], nodes);
            assert_eq!(st, OK);
            assert_eq!(
                &x[5..5 + nodes],
                &w[..],
                "the array is the state vector's slice"
            );
        }
        free(c);
    }
    assert_eq!(log.errors_since(0).len(), 9, "{:?}", log.all());
}

/// Array access: whole arrays by their value reference in row-major order, nValues the
/// total size, inner element rows refused, all-or-nothing Set; a 256-node Co-Simulation
/// instance reproduces an FMI 2.0 instance with the same grid bit for bit.
#[test]
fn array_access_with_wrong_sizes_and_the_largest_grid() {
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    configure(c, &d, [3, 3, 1]);
    initialize(c);
    let gamma = vr_of(&d, "gain.gamma1");
    let w1 = vr_of(&d, "weights.W1[1]");
    let x1 = vr_of(&d, "x1");
    let errors = |from: usize| log.errors_since(from);
    // SAFETY: live instance; every array holds its count.
    unsafe {
        let (st, v) = get_n(c, &[gamma], 3);
        assert_eq!(st, OK);
        let (_, scalars) = get_n(c, &[x1, gamma], 4);
        assert_eq!(&scalars[1..], &v[..]);
        let (st, all) = get_n(c, &[x1, gamma, w1], 1 + 3 + 9);
        assert_eq!(st, OK);
        assert_eq!(&all[1..4], &v[..]);
        let from = log.len();
        assert_eq!(get_n(c, &[gamma], 1).0, ERROR);
        let e0 = errors(from);
        assert!(
            e0[0].contains("nValues = 1")
                && e0[0].contains("hold 3 values")
                && e0[0].contains("gain.gamma has 3 elements"),
            "{e0:?}"
        );
        assert_eq!(fmi3Reset(c), OK);
        configure(c, &d, [3, 3, 1]);
        initialize(c);
        let from = log.len();
        assert_eq!(get_n(c, &[w1], 3).0, ERROR);
        let e1 = errors(from);
        assert!(
            e1[0].contains("weights.W1 has 9 elements: net.grid1*net.grid2*net.grid3 = 3*3*1"),
            "{e1:?}"
        );
        assert_eq!(fmi3Reset(c), OK);
        configure(c, &d, [3, 3, 1]);
        initialize(c);
        let from = log.len();
        assert_eq!(get_n(c, &[gamma + 1], 1).0, ERROR);
        let e2 = errors(from);
        assert!(
            e2[0].contains("element 2 of the array gain.gamma"),
            "{e2:?}"
        );
        assert_eq!(fmi3Reset(c), OK);
        configure(c, &d, [3, 3, 1]);
        // Set: the whole array or nothing
        let new = [11.0, 12.0, 13.0];
        assert_eq!(fmi3SetFloat64(c, [gamma].as_ptr(), 1, new.as_ptr(), 3), OK);
        let from = log.len();
        assert_eq!(
            fmi3SetFloat64(c, [gamma].as_ptr(), 1, [1.0, -1.0, 1.0].as_ptr(), 3),
            ERROR
        );
        assert!(
            errors(from)[0].contains("gain.gamma2"),
            "{:?}",
            errors(from)
        );
        assert_eq!(fmi3Reset(c), OK);
        configure(c, &d, [3, 3, 1]);
        assert_eq!(fmi3SetFloat64(c, [gamma].as_ptr(), 1, new.as_ptr(), 3), OK);
        assert_eq!(
            fmi3SetFloat64(c, [gamma].as_ptr(), 1, [1.0, -1.0, 1.0].as_ptr(), 3),
            ERROR
        );
        assert_eq!(fmi3Reset(c), OK);
        configure(c, &d, [3, 3, 1]);
        assert_eq!(fmi3SetFloat64(c, [gamma].as_ptr(), 1, new.as_ptr(), 3), OK);
        initialize(c);
        assert_eq!(get_n(c, &[gamma], 3).1, new.to_vec());
        free(c);
    }
    // the largest grid, CS: 3.0 (Configuration Mode) = 2.0 (grid set as Integers)
    let c3 = instantiate_cs(e, &log, false, false);
    configure(c3, &d, [16, 16, 1]);
    initialize(c3);
    let rec = Recorder::default();
    let guid = guid_c(e);
    let cb = callbacks(&rec);
    // SAFETY: valid strings and callbacks.
    let c2 = unsafe { Instantiate::of(e, c"twin", &guid, &cb).call() };
    let g = grid_vrs(&d);
    let out = outputs(&d);
    // SAFETY: live FMI 2.0 instance; arrays of their lengths.
    unsafe {
        assert_eq!(
            fmi2SetInteger(c2, g.as_ptr(), 3, [16, 16, 1].as_ptr()),
            fmi2Status::fmi2OK
        );
        let gauss = vr_of(&d, "net.gaussian");
        assert_eq!(
            fmi2SetBoolean(c2, [gauss].as_ptr(), 1, [fmi2True].as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
        let h = 1e-3;
        for k in 0..50 {
            let t = k as f64 * h;
            assert_eq!(do_step(c3, t, h).status, OK, "step {k}");
            assert_eq!(fmi2DoStep(c2, t, h, fmi2True), fmi2Status::fmi2OK);
        }
        let (_, a) = get(c3, &out);
        let mut b = vec![0.0; out.len()];
        fmi2GetReal(c2, out.as_ptr(), out.len(), b.as_mut_ptr());
        assert_eq!(
            a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        // all 256 weights of network 1 through the array, = the 2.0 scalars
        let (st, w) = get_n(c3, &[w1], 256);
        assert_eq!(st, OK);
        let rows: Vec<u32> = (0..256).map(|k| w1 + k).collect();
        let mut w2 = vec![0.0; 256];
        fmi2GetReal(c2, rows.as_ptr(), 256, w2.as_mut_ptr());
        assert_eq!(w, w2);
        fmi2FreeInstance(c2);
    }
    free(c3);
    assert_eq!(log.errors_since(0).len(), 5, "{:?}", log.all());
}

/// Jacobians with array knowns and unknowns (Model Exchange, 2 x 1 x 1 nodes): the
/// directional derivative of der(weights.W1) along weights.W1 equals FMI 2.0's over the
/// element rows, and the seed must have the arrays' total size.
#[test]
fn directional_derivatives_of_arrays() {
    let e = entry("TvblfController");
    let d = (e.describe)();
    let log = Log3::default();
    let c3 = instantiate_me(e, &log);
    configure(c3, &d, [2, 1, 1]);
    initialize(c3);
    let w1 = vr_of(&d, "weights.W1[1]");
    let dw1 = vr_of(&d, "der(weights.W1[1])");
    let rec = Recorder::default();
    let guid = guid_c(e);
    let cb = callbacks(&rec);
    let me2 = Instantiate {
        fmu_type: fmi2ModelExchange,
        ..Instantiate::of(e, c"twin", &guid, &cb)
    };
    // SAFETY: valid strings and callbacks; then live instances, arrays of their counts.
    unsafe {
        let c2 = me2.call();
        let g = grid_vrs(&d);
        assert_eq!(
            fmi2SetInteger(c2, g.as_ptr(), 3, [2, 1, 1].as_ptr()),
            fmi2Status::fmi2OK
        );
        let gauss = vr_of(&d, "net.gaussian");
        assert_eq!(
            fmi2SetBoolean(c2, [gauss].as_ptr(), 1, [fmi2True].as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
        let seed = [1.0, 0.5];
        let mut s3 = [0.0; 2];
        assert_eq!(
            fmi3GetDirectionalDerivative(
                c3,
                [dw1].as_ptr(),
                1,
                [w1].as_ptr(),
                1,
                seed.as_ptr(),
                2,
                s3.as_mut_ptr(),
                2
            ),
            OK
        );
        let mut s2 = [0.0; 2];
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c2,
                [dw1, dw1 + 1].as_ptr(),
                2,
                [w1, w1 + 1].as_ptr(),
                2,
                seed.as_ptr(),
                s2.as_mut_ptr()
            ),
            fmi2Status::fmi2OK
        );
        assert_eq!(s3, s2);
        let mut a3 = [0.0; 2];
        assert_eq!(
            fmi3GetAdjointDerivative(
                c3,
                [dw1].as_ptr(),
                1,
                [w1].as_ptr(),
                1,
                seed.as_ptr(),
                2,
                a3.as_mut_ptr(),
                2
            ),
            OK
        );
        let from = log.len();
        assert_eq!(
            fmi3GetDirectionalDerivative(
                c3,
                [dw1].as_ptr(),
                1,
                [w1].as_ptr(),
                1,
                seed.as_ptr(),
                1,
                s3.as_mut_ptr(),
                2
            ),
            ERROR
        );
        let errs = log.errors_since(from);
        assert!(
            errs[0].contains("nSeed = 1") && errs[0].contains("hold 2 values"),
            "{errs:?}"
        );
        fmi2FreeInstance(c2);
    }
    free(c3);
}

/// An FMU state carries the configuration: restoring an image of a 3 x 3 x 1 instance into
/// an instance of the default grid gives it the 5 + 27 states and the nine-node weights,
/// and both continue bit for bit; an image taken in Configuration Mode restores it.
#[test]
fn fmu_states_carry_the_structural_grid() {
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let log = Log3::default();
    let a = instantiate_me(e, &log);
    configure(a, &d, [3, 3, 1]);
    initialize(a);
    let b = instantiate_me(e, &log);
    initialize(b);
    let w1 = vr_of(&d, "weights.W1[1]");
    // SAFETY: live instances; every array holds its count; states freed once.
    unsafe {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(a, &mut s), OK);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(a, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(a, s, bytes.as_mut_ptr(), size), OK);
        let mut t: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3DeserializeFMUState(b, bytes.as_ptr(), size, &mut t), OK);
        let mut n = 0;
        assert_eq!(fmi3GetNumberOfContinuousStates(b, &mut n), OK);
        assert_eq!(n, 8);
        assert_eq!(fmi3SetFMUState(b, t), OK);
        assert_eq!(fmi3GetNumberOfContinuousStates(b, &mut n), OK);
        assert_eq!(n, 5 + 27, "the image brought the grid");
        let (st, wa) = get_n(a, &[w1], 9);
        assert_eq!(st, OK);
        assert_eq!(get_n(b, &[w1], 9), (OK, wa));
        let (mut da, mut db) = (vec![0.0; n], vec![1.0; n]);
        assert_eq!(fmi3GetContinuousStateDerivatives(a, da.as_mut_ptr(), n), OK);
        assert_eq!(fmi3GetContinuousStateDerivatives(b, db.as_mut_ptr(), n), OK);
        assert_eq!(da, db);
        assert_eq!(fmi3FreeFMUState(a, &mut s), OK);
        assert_eq!(fmi3FreeFMUState(b, &mut t), OK);
        // Configuration Mode: the image of a configured instance restores the mode and grid
        let c = instantiate_cs(e, &log, false, false);
        let g = grid_vrs(&d);
        assert_eq!(fmi3EnterConfigurationMode(c), OK);
        assert_eq!(set_u64(c, &g, &[2, 2, 2]), OK);
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut s), OK);
        assert_eq!(fmi3Reset(c), OK);
        assert_eq!(fmi3SetFMUState(c, s), OK);
        assert_eq!(
            fmi3ExitConfigurationMode(c),
            OK,
            "back in Configuration Mode"
        );
        let mut u = [0u64; 3];
        assert_eq!(fmi3GetUInt64(c, g.as_ptr(), 3, u.as_mut_ptr(), 3), OK);
        assert_eq!(u, [2, 2, 2]);
        assert_eq!(fmi3FreeFMUState(c, &mut s), OK);
        free(c);
    }
    free(a);
    free(b);
    assert!(log.errors_since(0).is_empty(), "{:?}", log.all());
}
