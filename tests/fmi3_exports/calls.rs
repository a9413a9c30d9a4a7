//! Calls in FMI 3.0 terms: illegal calls, typed access and bad input, the early return at a barrier, FMU states, the adjoint, refused capabilities.

use super::*;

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
