//! Shared class: scalar arguments (step sizes, communication points, the stop time, the
//! experiment's start and stop times and tolerance, log categories), run for both faces.

use crate::face::{errors_since, in_error, logged_error, refused, Face, Status};
use servo_fmu::test_support::matrix::{ensure, Matrix};
use std::ffi::{c_char, CString};
use std::ptr::null;

/// Step sizes that are no step: refused naming communicationStepSize.
fn step_sizes<F: Face>(m: &mut Matrix, k: &mut F, id: &str) {
    let nan = f64::NAN;
    let (inf, ninf) = (f64::INFINITY, f64::NEG_INFINITY);
    for h in [0.0, -0.0, -1.0, nan, inf, ninf, -5e-324] {
        k.initialize();
        let from = k.mark();
        let s = k.step_at(k.time(), h);
        let r = refused(k, from, s, F::STEP_FN, &["communicationStepSize"]);
        m.case(F::STEP_FN, format!("{id} h = {h}"), r);
    }
}

/// Communication points off the FMU's time.
fn communication_points<F: Face>(m: &mut Matrix, k: &mut F, id: &str) {
    let h = k.step_size();
    for (label, dt) in [
        ("NaN", f64::NAN),
        ("inf", f64::INFINITY),
        ("one step ahead", 1.0),
        ("one step back", -1.0),
        ("1e3 s ahead", 1e3 / h),
    ] {
        k.initialize();
        let first = k.step_at(k.time(), h);
        let from = k.mark();
        let s = k.step_at(k.time() + dt * h, h);
        let r = ensure(first <= Status::Warning, || format!("first step {first:?}"))
            .and_then(|_| refused(k, from, s, F::STEP_FN, &["currentCommunicationPoint"]));
        m.case(F::STEP_FN, format!("{id} tc {label}"), r);
    }
}

/// A step beyond the stop time.
fn stop_time<F: Face>(m: &mut Matrix, k: &mut F, id: &str) {
    let h = k.step_size();
    let init = [k.experiment(None, 0.0, Some(2.5 * h)), k.finish_init()];
    let ok = [k.step_at(0.0, h), k.step_at(h, h)];
    let from = k.mark();
    let s = k.step_at(2.0 * h, h);
    let r = ensure(
        init.iter().chain(&ok).all(|&s| s <= Status::Warning),
        || format!("{init:?} {ok:?}"),
    )
    .and_then(|_| refused(k, from, s, F::STEP_FN, &["exceeds the stop time"]));
    m.case(F::STEP_FN, format!("{id} beyond the stop time"), r);
}

/// Bad start and stop times: refused where the experiment is given, naming the argument.
fn bad_experiments<F: Face>(m: &mut Matrix, k: &mut F, id: &str) {
    let (nan, inf, ninf) = (f64::NAN, f64::INFINITY, f64::NEG_INFINITY);
    for (label, start, stop, needle) in [
        ("start NaN", nan, None, "startTime"),
        ("start inf", inf, None, "startTime"),
        ("start -inf", ninf, None, "startTime"),
        ("stop < start", 1.0, Some(0.5), "stopTime"),
        ("stop NaN", 0.0, Some(nan), "stopTime"),
        ("stop -inf", 0.0, Some(ninf), "stopTime"),
    ] {
        let from = k.mark();
        let s = k.experiment(None, start, stop);
        let r = refused(k, from, s, F::EXPERIMENT_FN, &[needle]);
        m.case(F::EXPERIMENT_FN, format!("{id} {label}"), r);
    }
}

/// Odd tolerances and start times: accepted, then a defined run (or a refusal at the end of
/// initialisation with the reason).
fn odd_experiments<F: Face>(m: &mut Matrix, k: &mut F, id: &str) {
    for (label, tol, start) in [
        ("tolerance NaN", f64::NAN, 0.0),
        ("tolerance -1", -1.0, 0.0),
        ("start -1e3", 1e-6, -1e3),
        ("start 1e9", 1e-6, 1e9),
    ] {
        let s = k.experiment(Some(tol), start, None);
        let r = ensure(s == Status::Ok, || format!("{s:?}")).and_then(|_| {
            let from = k.mark();
            let s = k.finish_init();
            if s == Status::Error {
                // the models' built-in reference overflows far before t = 0 (e^-t), and
                // loses its constraints far after it: a refusal with the reason
                println!("{} {id} {label}: {:?}", F::VERSION, errors_since(k, from));
                return logged_error(k, from, F::EXIT_INIT_FN, &[" at t = "])
                    .and_then(|_| in_error(k));
            }
            ensure(s <= Status::Warning, || {
                format!("{:?}", errors_since(k, from))
            })?;
            let h = k.step_size();
            let st: Vec<_> = (0..3).map(|i| k.step_at(start + i as f64 * h, h)).collect();
            ensure(st.iter().all(|&s| s <= Status::Warning), || {
                format!("{st:?}")
            })?;
            k.outputs_finite()
        });
        m.case(F::EXPERIMENT_FN, format!("{id} {label}"), r);
    }
}

/// Log categories: known ones OK; unknown, empty, NULL and non-UTF-8 ones a Warning with a
/// message, for every loggingOn.
fn log_categories<F: Face>(m: &mut Matrix, k: &mut F, id: &str) {
    let bad_utf8 = [0xffu8, 0xfe, 0];
    let known: Vec<CString> = servo_model::model::LOG_CATEGORIES
        .iter()
        .map(|(n, _)| CString::new(*n).unwrap())
        .collect();
    let (ok, warning) = (Status::Ok, Status::Warning);
    for (label, cats, expected) in [
        ("logEvents", vec![c"logEvents".as_ptr()], ok),
        ("logAll", vec![c"logAll".as_ptr()], ok),
        ("all known", known.iter().map(|c| c.as_ptr()).collect(), ok),
        ("unknown", vec![c"nope".as_ptr()], warning),
        ("empty name", vec![c"".as_ptr()], warning),
        ("NULL entry", vec![null()], warning),
        (
            "non-UTF-8",
            vec![bad_utf8.as_ptr() as *const c_char],
            warning,
        ),
        (
            "known and unknown",
            vec![c"logEvents".as_ptr(), c"%s%n".as_ptr()],
            warning,
        ),
    ] {
        for on in [0, 1, 2] {
            k.initialize();
            let from = k.mark();
            let s = k.set_debug_logging(on, &cats);
            let warned = k
                .logged_since(from)
                .iter()
                .any(|r| r.status == Status::Warning && r.message.starts_with(F::LOGGING_FN));
            let r = ensure(s == expected && (expected == ok || warned), || {
                format!("{s:?} {:?}", k.logged_since(from))
            });
            m.case(
                F::LOGGING_FN,
                format!("{id} {label} loggingOn {on}"),
                r.and_then(|_| k.recover()),
            );
        }
    }
}

pub fn scalar_arguments<F: Face>() {
    let mut m = Matrix::default();
    for model in F::models() {
        let id = F::model_id(&model);
        let mut k = F::open(&model, F::modes()[0]);
        step_sizes(&mut m, &mut k, id);
        communication_points(&mut m, &mut k, id);
        stop_time(&mut m, &mut k, id);
        bad_experiments(&mut m, &mut k, id);
        odd_experiments(&mut m, &mut k, id);
        log_categories(&mut m, &mut k, id);
    }
    m.finish_face(
        F::VERSION,
        F::CLASSES,
        "scalar arguments (step sizes, communication points, experiment, log categories)",
    );
}
