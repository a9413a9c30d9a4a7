//! Call sequences and messages: illegal calls, the life cycle with a Discard as fmpy sees it, escaped messages, debug logging, bad values, panics.

use super::*;

#[test]
fn illegal_call_sequences() {
    unsafe {
        let t = Toy::new(false);
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), ERROR);
        assert_eq!(t.last(), "fmi2DoStep: illegal call in state Instantiated");
        let t = Toy::new(false);
        assert_eq!(fmi2ExitInitializationMode(t.c), ERROR);
        assert_eq!(
            t.last(),
            "fmi2ExitInitializationMode: illegal call in state Instantiated"
        );
        let t = Toy::new(false);
        fmi2EnterInitializationMode(t.c);
        assert_eq!(fmi2SetupExperiment(t.c, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!(
            t.last(),
            "fmi2SetupExperiment: illegal call in state InitializationMode"
        );
        let t = Toy::new(false);
        let mut v = [0.0];
        assert_eq!(fmi2GetReal(t.c, [vr::Y].as_ptr(), 1, v.as_mut_ptr()), ERROR);
        assert_eq!(t.last(), "fmi2GetReal: illegal call in state Instantiated");
        let t = Toy::initialized();
        fmi2Terminate(t.c);
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), ERROR);
        assert_eq!(t.last(), "fmi2DoStep: illegal call in state Terminated");
        assert_eq!(fmi2Terminate(t.c), ERROR);
        // Error state: Reset works
        assert_eq!(fmi2Reset(t.c), OK);
        assert_eq!(fmi2EnterInitializationMode(t.c), OK);
        // unsupported capabilities
        let t = Toy::initialized();
        assert_eq!(
            fmi2GetDirectionalDerivative(t.c, null(), 0, null(), 0, null(), null_mut()),
            ERROR
        );
        assert!(
            t.last()
                .starts_with("fmi2GetDirectionalDerivative: not supported"),
            "{}",
            t.last()
        );
        let t = Toy::initialized();
        assert_eq!(fmi2CancelStep(t.c), ERROR);
        assert!(t.last().starts_with("fmi2CancelStep: not supported"));
        // the derivative functions (the toy has both): nvr = 0 with NULL arrays is fine,
        // values go through, a bad order is an error naming it
        let t = Toy::initialized();
        assert_eq!(
            fmi2SetRealInputDerivatives(t.c, null(), 0, null(), null()),
            OK
        );
        assert_eq!(
            fmi2GetRealOutputDerivatives(t.c, null(), 0, null(), null_mut()),
            OK
        );
        assert_eq!(fmi2SetReal(t.c, [vr::U].as_ptr(), 1, [0.25].as_ptr()), OK);
        let mut d = [f64::NAN];
        assert_eq!(
            fmi2GetRealOutputDerivatives(t.c, [vr::Y].as_ptr(), 1, [1].as_ptr(), d.as_mut_ptr()),
            OK
        );
        // y' = (K u - y)/T with K = 2, T = 0.5, y = 0
        assert_eq!(d[0], 1.0);
        assert_eq!(
            fmi2SetRealInputDerivatives(t.c, [vr::U].as_ptr(), 1, [1].as_ptr(), [2.0].as_ptr()),
            OK
        );
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), OK);
        let mut u = [f64::NAN];
        assert_eq!(fmi2GetReal(t.c, [vr::U].as_ptr(), 1, u.as_mut_ptr()), OK);
        assert_eq!(u[0], 0.25 + 0.1 * 2.0);
        assert_eq!(
            fmi2GetRealOutputDerivatives(t.c, [vr::Y].as_ptr(), 1, [2].as_ptr(), d.as_mut_ptr()),
            ERROR
        );
        assert!(
            t.last().starts_with(
                "fmi2GetRealOutputDerivatives: order[0] = 2 for vr[0] = 1 (y) is not available"
            ),
            "{}",
            t.last()
        );
    }
}

#[test]
fn lifecycle_discard_and_status_like_fmpy() {
    unsafe {
        let t = Toy::with_resource(true, Some("file:///tmp/my%20fmu/%7Bguid%7D/resources"));
        assert!(
            t.rec.contains("resources: /tmp/my fmu/{guid}/resources"),
            "{:?}",
            t.rec.all()
        );
        assert_eq!(fmi2SetupExperiment(t.c, 0, 0.0, 0.0, 1, 100.0), OK);
        // start values settable while instantiated
        let vrs = [vr::Y_MAX, vr::T_CONST];
        assert_eq!(fmi2SetReal(t.c, vrs.as_ptr(), 2, [0.5, 1.0].as_ptr()), OK);
        assert_eq!(
            fmi2SetBoolean(t.c, [vr::ENABLED].as_ptr(), 1, [1].as_ptr()),
            OK
        );
        assert_eq!(fmi2EnterInitializationMode(t.c), OK);
        assert_eq!(fmi2SetReal(t.c, [vr::U].as_ptr(), 1, [1.0].as_ptr()), OK);
        assert_eq!(fmi2ExitInitializationMode(t.c), OK);
        let mut b = [7];
        assert_eq!(
            fmi2GetBoolean(t.c, [vr::HIGH].as_ptr(), 1, b.as_mut_ptr()),
            OK
        );
        assert_eq!(b[0], 0);
        let mut steps = [-1];
        // fmpy's loop
        let h = 0.1;
        let mut time = 0.0;
        let mut n = 0;
        loop {
            let s = fmi2DoStep(t.c, time, h, 1);
            if s == DISCARD {
                let mut terminated = 0;
                assert_eq!(
                    fmi2GetBooleanStatus(t.c, fmi2Terminated, &mut terminated),
                    OK
                );
                assert_eq!(terminated, fmi2True);
                assert_eq!(
                    fmi2GetRealStatus(t.c, fmi2LastSuccessfulTime, &mut time),
                    OK
                );
                break;
            }
            assert_eq!(s, OK, "{}", t.last());
            n += 1;
            time = n as f64 * h;
            assert!(n < 100);
        }
        assert!(time > n as f64 * h && time < (n + 1) as f64 * h, "{time}");
        let r = t.rec.last();
        assert_eq!(r.status, DISCARD);
        assert_eq!(r.category, "logStatusDiscard");
        assert!(r.message.contains("barrier crossed"), "{}", r.message);
        let mut st = OK;
        assert_eq!(fmi2GetStatus(t.c, fmi2DoStepStatus, &mut st), DISCARD);
        assert_eq!(
            fmi2GetInteger(t.c, [vr::STEPS].as_ptr(), 1, steps.as_mut_ptr()),
            OK
        );
        assert!(steps[0] > 0);
        assert_eq!(fmi2Terminate(t.c), OK);
        assert!(t.get_real(vr::Y) <= 0.5);
    }
}

#[test]
fn percent_and_hash_are_escaped_in_messages() {
    let t = Toy::with_resource(false, Some("file:///tmp/100%zz#frag"));
    let r = t.rec.all();
    let w = r
        .iter()
        .find(|r| r.status == WARNING)
        .expect("a warning about the URI");
    assert!(
        w.message.contains("'file:///tmp/100%%zz##frag'"),
        "{}",
        w.message
    );
    assert!(w.message.contains("bad percent escape"), "{}", w.message);
    assert_eq!(w.category, "logStatusWarning");
}

#[test]
fn set_debug_logging_through_c() {
    unsafe {
        let t = Toy::new(false);
        let a = CString::new("logEvents").unwrap();
        let b = CString::new("logBogus").unwrap();
        let cats = [a.as_ptr(), b.as_ptr(), null()];
        assert_eq!(fmi2SetDebugLogging(t.c, 1, 3, cats.as_ptr()), WARNING);
        assert!(t
            .rec
            .contains("unknown log category categories[1] = 'logBogus' ignored"));
        assert!(t.rec.contains("categories[2] is NULL"));
        t.rec.clear();
        assert_eq!(fmi2EnterInitializationMode(t.c), OK);
        let r = t.rec.last();
        assert_eq!(r.category, "logEvents");
        assert_eq!(r.status, OK);
    }
}

#[test]
fn bad_values_through_c() {
    unsafe {
        let t = Toy::initialized();
        let vrs = [vr::K, vr::U];
        assert_eq!(
            fmi2SetReal(t.c, vrs.as_ptr(), 2, [3.0, f64::NAN].as_ptr()),
            ERROR
        );
        assert!(
            t.last().starts_with("fmi2SetReal: u (vr 0) = NaN"),
            "{}",
            t.last()
        );
        assert_eq!(t.get_real(vr::K), 2.0, "nothing changed");
        let t = Toy::initialized();
        assert_eq!(
            fmi2SetReal(t.c, [vr::T_CONST].as_ptr(), 1, [1.0].as_ptr()),
            ERROR
        );
        assert!(t.last().contains("T (vr 3") && t.last().contains("state StepComplete"));
        let t = Toy::initialized();
        assert_eq!(fmi2SetReal(t.c, [vr::Y].as_ptr(), 1, [1.0].as_ptr()), ERROR);
        let t = Toy::initialized();
        assert_eq!(fmi2SetReal(t.c, [1000].as_ptr(), 1, [1.0].as_ptr()), ERROR);
        assert!(t.last().contains("unknown value reference vr[0] = 1000"));
        let t = Toy::initialized();
        let mut s: fmi2String = null();
        assert_eq!(fmi2GetString(t.c, [0].as_ptr(), 1, &mut s), ERROR);
        assert!(t.last().contains("unknown value reference"), "{}", t.last());
    }
}

#[test]
fn panics_never_cross_the_abi() {
    unsafe {
        let t = Toy::initialized();
        assert_eq!(fmi2DoStep(t.c, 0.0, PANIC_STEP, 0), ERROR);
        let m = t.last();
        assert!(
            m.starts_with("fmi2DoStep: internal error (panic: toy model asked to panic)"),
            "{m}"
        );
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), ERROR, "state Error");
        assert_eq!(fmi2Reset(t.c), OK);
        assert_eq!(fmi2EnterInitializationMode(t.c), OK);
        assert_eq!(fmi2ExitInitializationMode(t.c), OK);
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), OK);
    }
}
