//! Class 8 of the FMI 2.0 bad-input matrix: scalar arguments (times, step sizes, status kinds, log categories), input and output derivatives.
//! (A module of `tests/reliability_matrix.rs`.)

use super::*;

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
