//! Get and Set through the core: refusals, Booleans, lazy feedthrough.

use super::*;

#[test]
fn set_refuses_non_finite_values_and_changes_nothing() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (mut inst, log) = in_state(MachineState::InitializationMode);
        assert_eq!(
            inst.set_real(&[vr::K, vr::U, vr::T_CONST], &[3.0, bad, 0.2]),
            Status::Error
        );
        let m = last_message(&log);
        assert!(m.starts_with("fmi2SetReal: u (vr 0) = "), "{m}");
        assert!(m.contains(&format!("{bad}")), "{m}");
        assert_eq!(inst.state(), MachineState::Error);
        // K (first element, valid) untouched: the whole array is checked first
        assert_eq!(real(&mut inst, vr::K), 2.0);
        assert_eq!(real(&mut inst, vr::T_CONST), 0.5);
    }
}

#[test]
fn set_refusals_name_variable_and_state() {
    // output
    let (mut inst, log) = new_instance();
    assert_eq!(inst.set_real(&[vr::Y], &[1.0]), Status::Error);
    let m = last_message(&log);
    assert!(
        m.contains("fmi2SetReal: variable y (vr 1") && m.contains("state Instantiated"),
        "{m}"
    );
    // fixed parameter after initialization
    let (mut inst, log) = in_state(MachineState::StepComplete);
    assert_eq!(inst.set_real(&[vr::T_CONST], &[1.0]), Status::Error);
    let m = last_message(&log);
    assert!(
        m.contains("variable T (vr 3") && m.contains("state StepComplete"),
        "{m}"
    );
    // fixed Integer parameter after initialization
    let (mut inst, _) = in_state(MachineState::StepComplete);
    assert_eq!(inst.set_integer(&[vr::N_SUB], &[3]), Status::Error);
    // tunable parameter and input are fine after initialization
    let (mut inst, _) = in_state(MachineState::StepComplete);
    assert_eq!(inst.set_real(&[vr::K, vr::U], &[1.5, 0.25]), Status::Ok);
    assert_eq!(inst.set_boolean(&[vr::ENABLED], &[0]), Status::Ok);
    // a constant, even though the toy's table gives it a setter
    let (mut inst, log) = new_instance();
    assert_eq!(inst.set_integer(&[vr::VERSION], &[8]), Status::Error);
    assert!(last_message(&log).contains("version"));
    // a local calculated variable
    let (mut inst, _) = in_state(MachineState::InitializationMode);
    assert_eq!(inst.set_integer(&[vr::N_CALC], &[8]), Status::Error);
    // unknown value reference
    let (mut inst, log) = new_instance();
    assert_eq!(inst.set_real(&[vr::U, 99], &[1.0, 1.0]), Status::Error);
    assert!(
        last_message(&log).contains("unknown value reference vr[1] = 99"),
        "{}",
        last_message(&log)
    );
    assert_eq!(inst.get_fmu_state().map(|_| ()), Ok(()));
    // wrong type
    let (mut inst, log) = new_instance();
    assert_eq!(inst.set_real(&[vr::ENABLED], &[1.0]), Status::Error);
    let m = last_message(&log);
    assert!(
        m.contains("(enabled) is a Boolean variable, not Real"),
        "{m}"
    );
    // below min / above max (parameters)
    let (mut inst, log) = new_instance();
    assert_eq!(inst.set_real(&[vr::T_CONST], &[1e-4]), Status::Error);
    assert!(last_message(&log).contains("T (vr 3) = 0.0001 is below its min = 0.001"));
    let (mut inst, log) = new_instance();
    assert_eq!(inst.set_integer(&[vr::N_SUB], &[5000]), Status::Error);
    assert!(last_message(&log).contains("above its max"));
    // a tunable change that the model rejects is undone
    let (mut inst, log) = in_state(MachineState::StepComplete);
    assert_eq!(
        inst.set_real(&[vr::K, vr::Y_MAX], &[3.0, 0.0]),
        Status::Error
    );
    assert!(
        last_message(&log).contains("y_max"),
        "{}",
        last_message(&log)
    );
    assert_eq!(real(&mut inst, vr::Y_MAX), 10.0);
    assert_eq!(real(&mut inst, vr::K), 2.0);
    // strings
    let (mut inst, log) = in_state(MachineState::StepComplete);
    assert_eq!(inst.get_string(&[0]), Status::Error);
    assert!(last_message(&log).contains("unknown value reference"));
    let (mut inst, _) = in_state(MachineState::StepComplete);
    assert_eq!(inst.set_string(&[5]), Status::Error);
    let (mut inst, _) = in_state(MachineState::StepComplete);
    assert_eq!(inst.get_string(&[]), Status::Ok);
    // length mismatch
    let (mut inst, _) = in_state(MachineState::StepComplete);
    assert_eq!(inst.get_real(&[0, 1], &mut [0.0]), Status::Error);
}

#[test]
fn get_errors() {
    let (mut inst, log) = in_state(MachineState::StepComplete);
    let mut v = [0.0; 2];
    assert_eq!(inst.get_real(&[vr::Y, vr::COUNT], &mut v), Status::Error);
    let expected = format!("fmi2GetReal: unknown value reference vr[1] = {}", vr::COUNT);
    assert!(last_message(&log).starts_with(&expected));
    let (mut inst, log) = in_state(MachineState::StepComplete);
    assert_eq!(inst.get_integer(&[vr::Y], &mut [0]), Status::Error);
    assert!(last_message(&log).contains("(y) is a Real variable, not Integer"));
}

#[test]
fn booleans_are_c_ints() {
    let (mut inst, _) = new_instance();
    assert_eq!(inst.set_boolean(&[vr::ENABLED], &[0]), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(boolean(&mut inst, vr::ENABLED), 0);
    assert_eq!(inst.set_boolean(&[vr::ENABLED], &[-7]), Status::Ok);
    assert_eq!(boolean(&mut inst, vr::ENABLED), 1);
}

#[test]
fn lazy_feedthrough_once_per_change() {
    let (mut inst, log) = in_state(MachineState::InitializationMode);
    assert_eq!(int(&mut inst, vr::N_CALC), 0);
    let _ = inst.set_real(&[vr::U], &[1.0]);
    let _ = inst.set_real(&[vr::U], &[2.0]);
    assert_eq!(real(&mut inst, vr::E), 2.0);
    assert_eq!(real(&mut inst, vr::E), 2.0);
    assert_eq!(int(&mut inst, vr::N_CALC), 1);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let n = int(&mut inst, vr::N_CALC);
    let _ = inst.set_real(&[vr::U], &[3.0]);
    assert_eq!(real(&mut inst, vr::E), 3.0);
    assert_eq!(int(&mut inst, vr::N_CALC), n + 1);
    // a warning from calculate_values: logged once, that Get returns Warning
    let before = log.lock().unwrap().len();
    let _ = inst.set_real(&[vr::U], &[200.0]);
    let mut v = [0.0];
    assert_eq!(inst.get_real(&[vr::E], &mut v), Status::Warning);
    assert_eq!(v[0], 200.0);
    assert_eq!(inst.get_real(&[vr::E], &mut v), Status::Ok);
    let rec = log.lock().unwrap();
    assert_eq!(rec.len(), before + 1);
    assert_eq!(rec[before].0, Status::Warning);
    assert_eq!(rec[before].1, "logStatusWarning");
    assert!(
        rec[before].2.starts_with("fmi2GetReal: "),
        "{}",
        rec[before].2
    );
}

#[test]
fn do_step_feeds_through_pending_inputs_first() {
    // The step sees outputs consistent with the latest inputs whether or not they were read.
    let (mut a, _) = in_state(MachineState::StepComplete);
    let (mut b, _) = in_state(MachineState::StepComplete);
    let _ = a.set_real(&[vr::U], &[1.0]);
    let _ = b.set_real(&[vr::U], &[1.0]);
    real(&mut b, vr::E);
    let _ = a.do_step(0.0, 0.1, &mut StepReport::default());
    let _ = b.do_step(0.0, 0.1, &mut StepReport::default());
    assert_eq!(real(&mut a, vr::Y).to_bits(), real(&mut b, vr::Y).to_bits());
    assert_eq!(real(&mut a, vr::E).to_bits(), real(&mut b, vr::E).to_bits());
}
