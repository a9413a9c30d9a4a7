//! Every model under FMI 3.0 against its FMI 2.0 twin: Co-Simulation bit for bit, Model Exchange over the listed states.

use super::*;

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

/// The FMI 2.0 twin of model `e` for Model Exchange (callbacks `cb`, GUID `guid`).
fn instantiate_me2(
    e: &'static ModelEntry,
    guid: &std::ffi::CStr,
    cb: &fmi2CallbackFunctions,
) -> fmi2Component {
    let me2 = Instantiate {
        fmu_type: fmi2ModelExchange,
        ..Instantiate::of(e, c"twin", guid, cb)
    };
    // SAFETY: valid strings and callbacks.
    unsafe { me2.call() }
}

/// The FMI 3.0 instance announces the listed states and every event indicator.
fn assert_counts(c3: fmi3Instance, e: &ModelEntry, n3: usize, m: usize) {
    let (mut got_n, mut got_m) = (0, 0);
    // SAFETY: live instance; valid out-pointers.
    unsafe {
        assert_eq!(fmi3GetNumberOfContinuousStates(c3, &mut got_n), OK);
        assert_eq!(fmi3GetNumberOfEventIndicators(c3, &mut got_m), OK);
    }
    assert_eq!((got_n, got_m), (n3, m), "{}", e.model_identifier);
}

/// Both instances initialized, through their event update at the start, into
/// Continuous-Time Mode, at time `t`.
fn enter_continuous_time_mode_at(c3: fmi3Instance, c2: fmi2Component, t: f64) {
    initialize(c3);
    // SAFETY: live instances; valid out-pointers.
    unsafe {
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
        assert_eq!(fmi3SetTime(c3, t), OK);
        assert_eq!(fmi2SetTime(c2, t), fmi2Status::fmi2OK);
    }
}

/// The FMI 3.0 states are FMI 2.0's listed ones; then both are set to the same point off
/// the start, which is returned (the FMI 3.0 state vector).
fn compare_states_and_move_off_the_start(
    c3: fmi3Instance,
    c2: fmi2Component,
    e: &ModelEntry,
    seg: &StateSegments,
    n: usize,
) -> Vec<f64> {
    let n3 = seg.len();
    let mut x = vec![0.0; n3];
    let mut x2 = vec![0.0; n];
    let mut listed = vec![0.0; n3];
    // SAFETY: live instances; every array has the announced size.
    unsafe {
        assert_eq!(fmi3GetContinuousStates(c3, x.as_mut_ptr(), n3), OK);
        assert_eq!(
            fmi2GetContinuousStates(c2, x2.as_mut_ptr(), n),
            fmi2Status::fmi2OK
        );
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
    }
    x
}

/// The FMI 3.0 derivatives are FMI 2.0's listed ones, and FMI 2.0's unlisted (inactive)
/// slots have derivative 0 (so 3.0 drops nothing).
fn compare_derivatives(
    c3: fmi3Instance,
    c2: fmi2Component,
    e: &ModelEntry,
    seg: &StateSegments,
    n: usize,
) {
    let n3 = seg.len();
    let (mut d3, mut d2) = (vec![0.0; n3], vec![1.0; n]);
    let mut listed = vec![0.0; n3];
    // SAFETY: live instances; every array has the announced size.
    unsafe {
        assert_eq!(
            fmi3GetContinuousStateDerivatives(c3, d3.as_mut_ptr(), n3),
            OK
        );
        assert_eq!(
            fmi2GetDerivatives(c2, d2.as_mut_ptr(), n),
            fmi2Status::fmi2OK
        );
    }
    seg.gather(&d2, &mut listed);
    assert_eq!(d3, listed, "{}", e.model_identifier);
    // the inactive slots have derivative 0 in FMI 2.0 (so 3.0 drops nothing)
    let mut back = d2.clone();
    seg.scatter(&vec![0.0; n3], &mut back);
    assert!(back.iter().all(|v| *v == 0.0), "{}", e.model_identifier);
}

/// The event indicators of both are equal, and FMI 3.0 gives them (and the time `t`) as
/// Float64 variables too.
fn compare_event_indicators(
    c3: fmi3Instance,
    c2: fmi2Component,
    e: &ModelEntry,
    d: &FmuDescriptor,
    t: f64,
) {
    let m = d.me.event_indicators.len();
    let (mut z3, mut z2) = (vec![0.0; m], vec![1.0; m]);
    // SAFETY: live instances; both arrays hold m elements.
    unsafe {
        assert_eq!(fmi3GetEventIndicators(c3, z3.as_mut_ptr(), m), OK);
        assert_eq!(
            fmi2GetEventIndicators(c2, z2.as_mut_ptr(), m),
            fmi2Status::fmi2OK
        );
    }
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
}

/// The nominals are positive, and a completed integrator step asks for no event and no
/// termination.
fn nominals_and_completed_step(c3: fmi3Instance, n3: usize) {
    let mut nom = vec![0.0; n3];
    let (mut enter, mut term) = (9u8, 9u8);
    // SAFETY: live instance; `nom` holds n3 elements; valid out-pointers.
    unsafe {
        assert_eq!(
            fmi3GetNominalsOfContinuousStates(c3, nom.as_mut_ptr(), n3),
            OK
        );
        assert!(nom.iter().all(|v| *v > 0.0));
        assert_eq!(
            fmi3CompletedIntegratorStep(c3, 1, &mut enter, &mut term),
            OK
        );
    }
    assert_eq!((enter, term), (0, 0));
}

/// A state vector one short is refused naming the FMI 3.0 argument.
fn wrong_state_count_is_refused(c3: fmi3Instance, log: &Log3, x: &mut [f64]) {
    let from = log.len();
    // SAFETY: live instance; `x` holds more elements than the count given.
    let st = unsafe { fmi3GetContinuousStates(c3, x.as_mut_ptr(), x.len().saturating_sub(1)) };
    assert_eq!(st, ERROR);
    let errs = log.errors_since(from);
    assert!(
        errs.len() == 1
            && errs[0].starts_with("fmi3GetContinuousStates:")
            && errs[0].contains("nContinuousStates"),
        "{errs:?}"
    );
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
        let c2 = instantiate_me2(e, &guid, &cb);
        assert_counts(c3, e, n3, m);
        let t = 0.05;
        enter_continuous_time_mode_at(c3, c2, t);
        let mut x = compare_states_and_move_off_the_start(c3, c2, e, &seg, n);
        compare_derivatives(c3, c2, e, &seg, n);
        compare_event_indicators(c3, c2, e, &d, t);
        nominals_and_completed_step(c3, n3);
        wrong_state_count_is_refused(c3, &log, &mut x);
        free(c3);
        // SAFETY: live instance, freed once.
        unsafe { fmi2FreeInstance(c2) };
    }
}
