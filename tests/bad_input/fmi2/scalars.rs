//! FMI 2.0: scalar arguments (step sizes, communication points, the stop time,
//! fmi2SetupExperiment's arguments, status kinds, log categories).

use super::*;
use servo_fmu::test_support::matrix::Matrix;
use std::ffi::CString;
use std::ptr::null;

/// Step sizes that are no step: refused naming communicationStepSize.
fn step_sizes(m: &mut Matrix, fmu: &mut Fmu) {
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
            format!("{} h = {h}", fmu.id()),
            refused(fmu, s, "fmi2DoStep", "communicationStepSize"),
        );
    }
}

/// A step so long (or a solver step so short) that it would not return for hours.
fn long_steps(m: &mut Matrix, fmu: &mut Fmu) {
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
                refused(fmu, s, "fmi2DoStep", "internal steps")
            }
            s => ensure(s[2] == ERROR && fmu.rec.contains("solver.step"), || {
                format!("{s:?}")
            })
            .and_then(|_| fmu.usable(2)),
        };
        m.case(
            "fmi2DoStep",
            format!("{} h = {h:e}, solver.step = {step:?}", fmu.id()),
            r,
        );
    }
}

/// Communication points off the FMU's time.
fn communication_points(m: &mut Matrix, fmu: &mut Fmu) {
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
            format!("{} tc {label}", fmu.id()),
            refused(fmu, s, "fmi2DoStep", "currentCommunicationPoint"),
        );
    }
}

/// A step beyond the stop time.
fn stop_time(m: &mut Matrix, fmu: &mut Fmu) {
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
        format!("{} beyond the stop time", fmu.id()),
        ensure(ok.iter().all(|&s| s <= WARNING), || format!("{ok:?}"))
            .and_then(|_| refused(fmu, s, "fmi2DoStep", "exceeds the stop time")),
    );
}

/// fmi2SetupExperiment: bad start and stop times refused; odd tolerances and start times a defined run.
fn setup_experiment(m: &mut Matrix, fmu: &mut Fmu) {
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
            format!("{} {label}", fmu.id()),
            refused(fmu, s, "fmi2SetupExperiment", needle),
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
                return logged_error(fmu, "fmi2ExitInitializationMode", " at t = ")
                    .and_then(|_| face::in_error(fmu));
            }
            ensure(s <= WARNING, || format!("{:?}", fmu.rec.all()))?;
            fmu.t = start;
            let st: Vec<_> = (0..3).map(|_| fmu.step(fmu.h)).collect();
            ensure(
                st.iter().all(|&s| s <= WARNING) && fmu.non_finite_outputs().is_empty(),
                || format!("{st:?} {:?}", fmu.rec.all()),
            )
        });
        m.case("fmi2SetupExperiment", format!("{} {label}", fmu.id()), r);
    }
}

/// Every status kind through every status function.
fn status_kinds(m: &mut Matrix, fmu: &mut Fmu) {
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
            let mut a = Args::valid(fmu);
            a.kind = kind;
            fmu.rec.clear();
            let s = call::call(fmu.c, fmu.t, f, &mut a);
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
                format!("{} kind {kind}", fmu.id()),
                r.and_then(|_| fmu.usable(2)),
            );
        }
    }
}

/// Log categories: known ones OK, unknown, empty, NULL and non-UTF-8 ones a Warning.
fn log_categories(m: &mut Matrix, fmu: &mut Fmu) {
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
                format!("{} {label} loggingOn {on}", fmu.id()),
                r.and_then(|_| fmu.usable(1)),
            );
        }
    }
}

#[test]
fn scalar_arguments() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        step_sizes(&mut m, &mut fmu);
        long_steps(&mut m, &mut fmu);
        communication_points(&mut m, &mut fmu);
        stop_time(&mut m, &mut fmu);
        setup_experiment(&mut m, &mut fmu);
        status_kinds(&mut m, &mut fmu);
        log_categories(&mut m, &mut fmu);
    }
    m.finish_face(
        Fmu::VERSION,
        Fmu::CLASSES,
        "scalar arguments (step sizes, times, status kinds, log categories)",
    );
}
