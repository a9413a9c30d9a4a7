//! Stepping through the core: model stops, warnings, initialization, step checks, time.

use super::*;

#[test]
fn discard_sets_terminated_and_last_successful_time() {
    let (mut inst, log) = new_instance();
    let _ = inst.set_real(&[vr::Y_MAX, vr::U, vr::T_CONST], &[0.5, 1.0, 1.0]);
    let _ = inst.enter_initialization_mode();
    let _ = inst.exit_initialization_mode();
    let mut terminated = true;
    assert_eq!(
        inst.get_boolean_status(status_kind(types::fmi2Terminated), &mut terminated),
        Status::Ok
    );
    assert!(!terminated);
    let h = 0.1;
    let mut k = 0;
    let status = loop {
        let s = inst.do_step(k as f64 * h, h, &mut StepReport::default());
        if s != Status::Ok {
            break s;
        }
        k += 1;
        assert!(k < 100);
    };
    assert_eq!(status, Status::Discard);
    assert_eq!(inst.state(), MachineState::StepFailed);
    let rec = log.lock().unwrap().last().cloned().unwrap();
    assert_eq!(rec.0, Status::Discard);
    assert_eq!(rec.1, "logStatusDiscard");
    assert!(rec.2.contains("barrier crossed at t = "), "{}", rec.2);
    assert!(
        rec.2.contains("z1 = ") && rec.2.contains("k_a1 = "),
        "{}",
        rec.2
    );
    assert!(
        inst.get_boolean_status(status_kind(types::fmi2Terminated), &mut terminated) == Status::Ok
            && terminated
    );
    let mut t_ok = 0.0;
    assert_eq!(
        inst.get_real_status(status_kind(types::fmi2LastSuccessfulTime), &mut t_ok),
        Status::Ok
    );
    let t_step = k as f64 * h;
    assert!(
        t_ok >= t_step && t_ok < t_step + h,
        "t_ok {t_ok} step start {t_step}"
    );
    assert_eq!(t_ok, inst.model().last_consistent_time());
    assert!(t_ok > t_step, "the model got some sub-steps done: {t_ok}");
    // values are readable for debugging, stepping is over
    assert!(real(&mut inst, vr::Y) <= 0.5);
    assert_eq!(
        inst.get_status(status_kind(types::fmi2DoStepStatus)),
        Status::Discard
    );
    assert_eq!(
        inst.get_real_status(status_kind(types::fmi2Terminated), &mut t_ok),
        Status::Discard
    );
    assert_eq!(
        inst.get_integer_status(status_kind(types::fmi2LastSuccessfulTime)),
        Status::Discard
    );
    assert_eq!(
        inst.get_string_status(status_kind(types::fmi2PendingStatus)),
        Status::Discard
    );
    assert_eq!(
        inst.get_boolean_status(status_kind(42), &mut terminated),
        Status::Discard
    );
    assert_eq!(
        inst.terminate(),
        Status::Ok,
        "fmpy terminates after a Discard"
    );
}

#[test]
fn model_warning_in_a_step() {
    let (mut inst, log) = new_instance();
    let _ = inst.set_real(&[vr::U, vr::T_CONST], &[1.0, 0.2]);
    let _ = inst.enter_initialization_mode();
    let _ = inst.exit_initialization_mode();
    let mut warnings = 0;
    for k in 0..50 {
        match inst.do_step(k as f64 * 0.1, 0.1, &mut StepReport::default()) {
            Ok(Done::Ok) => {}
            Ok(Done::Warning) => warnings += 1,
            s => panic!("{s:?}"),
        }
    }
    assert_eq!(warnings, 1, "edge-triggered warning once");
    let rec = log.lock().unwrap();
    let w: Vec<_> = rec.iter().filter(|r| r.0 == Status::Warning).collect();
    assert_eq!(w.len(), 1);
    assert_eq!(w[0].1, "logStatusWarning");
    assert!(w[0].2.starts_with("fmi2DoStep: at t = "), "{}", w[0].2);
}

#[test]
fn exit_initialization_errors() {
    let (mut inst, log) = new_instance();
    let _ = inst.set_real(&[vr::Y0], &[20.0]);
    let _ = inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    assert_eq!(inst.state(), MachineState::Error);
    let m = last_message(&log);
    assert!(
        m.starts_with("fmi2ExitInitializationMode: infeasible start"),
        "{m}"
    );
    let (mut inst, log) = new_instance();
    let _ = inst.set_real(&[vr::Y_MAX], &[0.0]);
    let _ = inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    let m = last_message(&log);
    assert!(m.contains("invalid parameter y_max = 0e0"), "{m}");
    // Reset gets out of Error
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.state(), MachineState::Instantiated);
}

#[test]
fn setup_experiment_checks_and_defaults() {
    let (mut inst, _) = new_instance();
    assert_eq!(inst.setup_experiment(None, f64::NAN, None), Status::Error);
    let (mut inst, _) = new_instance();
    assert_eq!(inst.setup_experiment(None, 2.0, Some(1.0)), Status::Error);
    let (mut inst, _) = new_instance();
    assert_eq!(
        inst.setup_experiment(None, 2.0, Some(f64::INFINITY)),
        Status::Ok
    );
    assert_eq!(inst.layer().stop_time, None);
    // start time used when stepping
    let _ = inst.enter_initialization_mode();
    let _ = inst.exit_initialization_mode();
    assert_eq!(inst.time(), 2.0);
    assert_eq!(
        inst.do_step(0.0, 0.1, &mut StepReport::default()),
        Status::Error
    );
    // never called: start = 0
    let (mut inst, _) = initialized();
    assert_eq!(inst.time(), 0.0);
    assert_eq!(
        inst.do_step(0.0, 0.1, &mut StepReport::default()),
        Status::Ok
    );
}

#[test]
fn do_step_argument_checks() {
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        let (mut inst, log) = initialized();
        assert_eq!(
            inst.do_step(0.0, h, &mut StepReport::default()),
            Status::Error,
            "h = {h}"
        );
        let m = last_message(&log);
        assert!(m.starts_with("fmi2DoStep: communicationStepSize = "), "{m}");
    }
    let (mut inst, log) = initialized();
    assert_eq!(
        inst.do_step(0.0, 0.1, &mut StepReport::default()),
        Status::Ok
    );
    assert_eq!(
        inst.do_step(0.2, 0.1, &mut StepReport::default()),
        Status::Error,
        "a skipped step"
    );
    let m = last_message(&log);
    assert!(
        m.contains("currentCommunicationPoint = 0.2 does not match the FMU's time 0.1"),
        "{m}"
    );
    // rounding noise is accepted
    let (mut inst, _) = initialized();
    assert_eq!(
        inst.do_step(0.0, 0.1, &mut StepReport::default()),
        Status::Ok
    );
    assert_eq!(
        inst.do_step(0.1 + 3e-12, 0.1, &mut StepReport::default()),
        Status::Ok
    );
    assert_eq!(
        inst.do_step(0.2 - 1e-12, 0.1, &mut StepReport::default()),
        Status::Ok
    );
    let (mut inst, _) = initialized();
    assert_eq!(
        inst.do_step(f64::NAN, 0.1, &mut StepReport::default()),
        Status::Error
    );
    // stop time: a last step that ends at stop time up to rounding is fine
    let (mut inst, _) = new_instance();
    let _ = inst.setup_experiment(None, 0.0, Some(0.3));
    let _ = inst.enter_initialization_mode();
    let _ = inst.exit_initialization_mode();
    for k in 0..3 {
        assert_eq!(
            inst.do_step(k as f64 * 0.1, 0.1, &mut StepReport::default()),
            Status::Ok
        );
    }
    assert_eq!(
        inst.do_step(0.3, 1e-3, &mut StepReport::default()),
        Status::Error
    );
}

#[test]
fn time_does_not_drift_over_a_million_steps() {
    let (mut inst, log) = new_instance();
    let _ = inst.set_integer(&[vr::N_SUB], &[1]);
    let _ = inst.enter_initialization_mode();
    let _ = inst.exit_initialization_mode();
    let h = 1e-4;
    for k in 0..1_000_000u32 {
        let s = inst.do_step(k as f64 * h, h, &mut StepReport::default());
        if s != Status::Ok {
            panic!("step {k}: {s:?} {}", last_message(&log));
        }
    }
    assert!((inst.time() - 100.0).abs() < 1e-9, "{}", inst.time());
}

#[test]
fn the_internal_step_guard_uses_the_models_typed_hook() {
    // regression (issue 15, defect 5): the guard used to look for a variable named
    // "solver.step"; the toy names its fixed step "integrator.dt"
    let (mut inst, log) = new_instance();
    assert_eq!(inst.set_real(&[vr::DT], &[1e-9]), Status::Ok);
    let _ = inst.enter_initialization_mode();
    // the typed hook also tells ExitInitializationMode that the run will be slow
    assert_eq!(inst.exit_initialization_mode(), Status::Warning);
    let m = last_message(&log);
    assert!(
        m.contains("slow configuration: the internal solver step 1e-9 s"),
        "{m}"
    );
    assert_eq!(
        inst.do_step(0.0, 1.0, &mut StepReport::default()),
        Status::Error
    );
    let m = last_message(&log);
    assert!(m.contains("would take 1.000e9 internal steps"), "{m}");
    assert_eq!(inst.state(), MachineState::Error);
}

#[test]
fn a_step_after_new_inputs_evaluates_the_model_once() {
    // regression (issue 15, defect 7): DoStep used to call calculate_values before the
    // model's own step, which evaluates the inputs again
    let (mut inst, _) = initialized();
    let before = int(&mut inst, vr::N_CALC);
    assert_eq!(inst.set_real(&[vr::U], &[0.5]), Status::Ok);
    assert_eq!(
        inst.do_step(0.0, 0.1, &mut StepReport::default()),
        Status::Ok
    );
    assert_eq!(int(&mut inst, vr::N_CALC), before);
    // and the step used the new input: the same as after a Get that refreshed e
    let (mut other, _) = initialized();
    assert_eq!(other.set_real(&[vr::U], &[0.5]), Status::Ok);
    let _ = real(&mut other, vr::E);
    assert_eq!(
        other.do_step(0.0, 0.1, &mut StepReport::default()),
        Status::Ok
    );
    assert_eq!(real(&mut inst, vr::Y), real(&mut other, vr::Y));
}
