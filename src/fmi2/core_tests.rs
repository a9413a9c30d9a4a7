//! Tests of the safe core ([`Instance`]) under the FMI 2.0 face, driven with the toy model of
//! the test support (`test_support::toy`).

use super::exports::status_kind;
use super::face::FMI2;
use super::types;
use crate::fmi_core::instance::{Instance, StepReport};
use crate::fmi_core::layer::Interface;
use crate::fmi_core::logger::Logger;
use crate::fmi_core::outcome::{Done, Failure, Status};
use crate::fmi_core::snapshot::{self, Snapshot};
use crate::fmi_core::state::MachineState;
use crate::operations::Function;
use crate::test_support::{vr, Lag};
use servo_model::fmus;
use std::sync::{Arc, Mutex};

type Log = Arc<Mutex<Vec<(Status, String, String)>>>;

fn new_instance() -> (Instance, Log) {
    let log: Log = Arc::default();
    let l = log.clone();
    let logger = Logger::rust(
        Box::new(move |s, c, m| l.lock().unwrap().push((s, c.to_owned(), m.to_owned()))),
        b"toy",
        false,
    );
    let inst = Instance::new(
        &FMI2,
        Interface::CoSimulation,
        Box::new(Lag::default()),
        fmus::guid::<Lag>(),
        logger,
        None,
    );
    (inst, log)
}

fn last_message(log: &Log) -> String {
    log.lock()
        .unwrap()
        .last()
        .map(|r| r.2.clone())
        .unwrap_or_default()
}

fn real(inst: &mut Instance, r: u32) -> f64 {
    let mut v = [f64::NAN];
    assert!(inst.get_real(&[r], &mut v) <= Status::Warning);
    v[0]
}

fn int(inst: &mut Instance, r: u32) -> i32 {
    let mut v = [i32::MIN];
    assert!(inst.get_integer(&[r], &mut v) <= Status::Warning);
    v[0]
}

fn boolean(inst: &mut Instance, r: u32) -> i32 {
    let mut v = [-1];
    assert!(inst.get_boolean(&[r], &mut v) <= Status::Warning);
    v[0]
}

fn initialized() -> (Instance, Log) {
    let (mut inst, log) = new_instance();
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    (inst, log)
}

/// An instance brought into `target` (the reachable states).
fn in_state(target: MachineState) -> (Instance, Log) {
    use MachineState as S;
    let (mut inst, log) = new_instance();
    match target {
        S::Instantiated => {}
        S::InitializationMode => assert_eq!(inst.enter_initialization_mode(), Status::Ok),
        S::StepComplete => {
            let _ = inst.enter_initialization_mode();
            let _ = inst.exit_initialization_mode();
        }
        S::StepFailed => {
            let _ = inst.set_real(&[vr::Y_MAX, vr::U], &[0.05, 1.0]);
            let _ = inst.enter_initialization_mode();
            let _ = inst.exit_initialization_mode();
            assert_eq!(
                inst.do_step(0.0, 1.0, &mut StepReport::default()),
                Status::Discard
            );
        }
        S::Terminated => {
            let _ = inst.enter_initialization_mode();
            let _ = inst.exit_initialization_mode();
            assert_eq!(inst.terminate(), Status::Ok);
        }
        S::Error => {
            assert_eq!(
                inst.do_step(0.0, 1.0, &mut StepReport::default()),
                Status::Error
            );
        }
        other => panic!("{other} is not reachable"),
    }
    assert_eq!(inst.state(), target);
    (inst, log)
}

const REACHABLE: [MachineState; 6] = [
    MachineState::Instantiated,
    MachineState::InitializationMode,
    MachineState::StepComplete,
    MachineState::StepFailed,
    MachineState::Terminated,
    MachineState::Error,
];

/// Calls `f` with harmless arguments.
fn call(inst: &mut Instance, f: Function, snap: &Snapshot, image: &[u8]) -> Status {
    use Function as F;
    let flat = |r: Result<Snapshot, Failure>| r.map(|_| Done::Ok);
    let outcome = match f {
        F::SetDebugLogging => inst.set_debug_logging(true, &[]),
        F::FreeInstance => Ok(Done::Ok),
        F::SetupExperiment => inst.setup_experiment(None, 0.0, None),
        F::EnterInitializationMode => inst.enter_initialization_mode(),
        F::ExitInitializationMode => inst.exit_initialization_mode(),
        F::Terminate => inst.terminate(),
        F::Reset => inst.reset(),
        F::GetReal => inst.get_real(&[], &mut []),
        F::GetInteger => inst.get_integer(&[], &mut []),
        F::GetBoolean => inst.get_boolean::<i32>(&[], &mut []),
        F::GetString => inst.get_string(&[]),
        F::SetReal => inst.set_real(&[], &[]),
        F::SetInteger => inst.set_integer(&[], &[]),
        F::SetBoolean => inst.set_boolean::<i32>(&[], &[]),
        F::SetString => inst.set_string(&[]),
        F::GetFMUstate => flat(inst.get_fmu_state()),
        F::SetFMUstate => inst.set_fmu_state(snap),
        F::FreeFMUstate => inst.free_fmu_state(snap),
        F::SerializedFMUstateSize | F::SerializeFMUstate => {
            inst.serialize_fmu_state(f, snap).map(|_| Done::Ok)
        }
        F::DeSerializeFMUstate => flat(inst.deserialize_fmu_state(image)),
        F::SetRealInputDerivatives => inst.set_real_input_derivatives(&[], &[], &[]),
        F::GetRealOutputDerivatives => inst.get_real_output_derivatives(&[], &[], &mut []),
        F::GetDirectionalDerivative | F::CancelStep => inst.unsupported(f, "x"),
        F::DoStep => {
            let t = inst.time();
            inst.do_step(t, 0.01, &mut StepReport::default())
        }
        F::GetStatus => inst.get_status(status_kind(types::fmi2DoStepStatus)),
        F::GetRealStatus => {
            inst.get_real_status(status_kind(types::fmi2LastSuccessfulTime), &mut 0.0)
        }
        F::GetIntegerStatus => inst.get_integer_status(status_kind(types::fmi2DoStepStatus)),
        F::GetBooleanStatus => {
            inst.get_boolean_status(status_kind(types::fmi2Terminated), &mut false)
        }
        F::GetStringStatus => inst.get_string_status(status_kind(types::fmi2PendingStatus)),
        // Model Exchange (legal in no Co-Simulation state)
        F::EnterEventMode => inst.enter_event_mode(),
        F::NewDiscreteStates => inst.new_discrete_states(&mut Default::default()),
        F::EnterContinuousTimeMode => inst.enter_continuous_time_mode(),
        F::CompletedIntegratorStep => inst.completed_integrator_step(&mut false, &mut false),
        F::SetTime => inst.set_time(0.0),
        F::SetContinuousStates => inst.set_continuous_states(&[]),
        F::GetDerivatives => inst.get_derivatives(&mut []),
        F::GetEventIndicators => inst.get_event_indicators(&mut []),
        F::GetContinuousStates => inst.get_continuous_states(&mut []),
        F::GetNominalsOfContinuousStates => inst.get_nominals_of_continuous_states(&mut []),
        // FMI 3.0 only (tested by the FMI 3.0 face's table tests)
        _ => inst.unsupported(f, "an FMI 3.0 function"),
    };
    outcome.into()
}

/// The FMI 2.0 Co-Simulation functions that take an instance (31).
fn cs_functions() -> impl Iterator<Item = Function> {
    Function::ALL
        .iter()
        .copied()
        .filter(|f| !f.fmi2().cs.is_empty())
}

#[test]
fn every_call_in_every_reachable_state_follows_the_table() {
    let (mut donor, _) = in_state(MachineState::StepComplete);
    let snap = donor.get_fmu_state().unwrap();
    let image = donor
        .serialize_fmu_state(Function::SerializeFMUstate, &snap)
        .unwrap();
    let unsupported = [Function::GetDirectionalDerivative, Function::CancelStep];
    let mut checked = 0;
    for state in REACHABLE {
        for f in cs_functions() {
            if f == Function::FreeInstance || unsupported.contains(&f) {
                continue;
            }
            let (mut inst, log) = in_state(state);
            let status = call(&mut inst, f, &snap, &image);
            if f.fmi2().cs.contains(state) {
                assert_ne!(
                    status,
                    Status::Error,
                    "{f:?} in {state}: {}",
                    last_message(&log)
                );
            } else {
                assert_eq!(status, Status::Error, "{f:?} in {state} must be illegal");
                assert_eq!(inst.state(), MachineState::Error, "{f:?} in {state}");
                assert_eq!(
                    last_message(&log),
                    format!("{}: illegal call in state {state}", f.fmi2().name),
                    "{f:?} in {state}"
                );
                let rec = log.lock().unwrap();
                assert_eq!(rec.last().unwrap().1, "logStatusError");
            }
            checked += 1;
        }
    }
    assert_eq!(checked, REACHABLE.len() * (cs_functions().count() - 3));
}

#[test]
fn unsupported_capabilities_are_errors_naming_the_function() {
    for f in [Function::GetDirectionalDerivative, Function::CancelStep] {
        let (mut inst, log) = in_state(MachineState::StepComplete);
        assert_eq!(
            inst.unsupported(f, "providesDirectionalDerivative=\"false\""),
            Err(Failure::Error)
        );
        let m = last_message(&log);
        assert!(
            m.starts_with(&format!("{}: not supported", f.fmi2().name)),
            "{m}"
        );
        assert_eq!(inst.state(), MachineState::Error);
    }
}

#[test]
fn full_lifecycle() {
    let (mut inst, log) = new_instance();
    assert_eq!(inst.state(), MachineState::Instantiated);
    assert_eq!(
        inst.setup_experiment(Some(1e-6), 0.0, Some(1.0)),
        Status::Ok
    );
    assert_eq!(
        inst.set_real(&[vr::K, vr::T_CONST], &[1.0, 0.1]),
        Status::Ok
    );
    assert_eq!(inst.set_integer(&[vr::N_SUB], &[10]), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.set_real(&[vr::U], &[0.5]), Status::Ok);
    assert_eq!(real(&mut inst, vr::E), 0.5, "lazy feedthrough in init mode");
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    assert_eq!(inst.state(), MachineState::StepComplete);
    let h = 0.01;
    for i in 0..100 {
        let s = inst.do_step(i as f64 * h, h, &mut StepReport::default());
        assert_eq!(s, Status::Ok, "{}", last_message(&log));
    }
    assert!((inst.time() - 1.0).abs() < 1e-12);
    // y -> K u (1 - exp(-t/T)) = 0.5 (1 - e^-10)
    let y = real(&mut inst, vr::Y);
    assert!((y - 0.5 * (1.0 - (-10.0f64).exp())).abs() < 2e-3, "{y}");
    assert_eq!(int(&mut inst, vr::STEPS), 1000);
    assert_eq!(boolean(&mut inst, vr::HIGH), 0);
    let mut t_ok = 0.0;
    assert_eq!(
        inst.get_real_status(status_kind(types::fmi2LastSuccessfulTime), &mut t_ok),
        Status::Ok
    );
    assert!((t_ok - 1.0).abs() < 1e-12);
    // the stop time is honoured
    assert_eq!(
        inst.do_step(1.0, h, &mut StepReport::default()),
        Status::Error
    );
    assert!(
        last_message(&log).contains("exceeds the stop time 1"),
        "{}",
        last_message(&log)
    );
    let (mut inst, _) = in_state(MachineState::StepComplete);
    assert_eq!(
        inst.do_step(0.0, 0.5, &mut StepReport::default()),
        Status::Ok
    );
    assert_eq!(inst.terminate(), Status::Ok);
    assert_eq!(inst.state(), MachineState::Terminated);
    real(&mut inst, vr::Y);
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.state(), MachineState::Instantiated);
}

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

fn trajectory(inst: &mut Instance, t0: f64, n: usize) -> Vec<u64> {
    let h = 0.01;
    let mut out = Vec::new();
    for k in 0..n {
        let t = t0 + k as f64 * h;
        let _ = inst.set_real(&[vr::U], &[(3.0 * t).sin()]);
        assert!(inst.do_step(t, h, &mut StepReport::default()) <= Status::Warning);
        out.push(real(inst, vr::Y).to_bits());
        out.push(real(inst, vr::E).to_bits());
        out.push(int(inst, vr::STEPS) as u64);
    }
    out
}

#[test]
fn fmu_state_round_trips_reproduce_the_trajectory_bit_for_bit() {
    let (mut inst, _) = initialized();
    trajectory(&mut inst, 0.0, 50);
    let t_mid = inst.time();
    let snap = inst.get_fmu_state().unwrap();
    let a = trajectory(&mut inst, t_mid, 50);
    // restore in place
    assert_eq!(inst.set_fmu_state(&snap), Status::Ok);
    assert_eq!(inst.time(), t_mid);
    let b = trajectory(&mut inst, t_mid, 50);
    assert_eq!(a, b);
    // overwrite an existing snapshot, then go back to it
    let mut later = inst.get_fmu_state().unwrap();
    assert_eq!(inst.get_fmu_state_into(&mut later), Status::Ok);
    // serialize, deserialize in a fresh instance of the same model
    let image = inst
        .serialize_fmu_state(Function::SerializeFMUstate, &snap)
        .unwrap();
    let (mut other, _) = new_instance();
    let restored = other.deserialize_fmu_state(&image).unwrap();
    assert_eq!(other.set_fmu_state(&restored), Status::Ok);
    assert_eq!(other.state(), MachineState::StepComplete);
    let c = trajectory(&mut other, t_mid, 50);
    assert_eq!(a, c);
    // serialization is deterministic
    let image2 = other
        .serialize_fmu_state(Function::SerializeFMUstate, &restored)
        .unwrap();
    assert_eq!(image, image2);
    // deserialize into an existing snapshot
    let mut target = other.get_fmu_state().unwrap();
    assert_eq!(
        other.deserialize_fmu_state_into(&image, &mut target),
        Status::Ok
    );
    assert_eq!(target.layer(), snap.layer());
}

#[test]
fn set_fmu_state_leaves_step_failed_and_error() {
    let (mut inst, _) = new_instance();
    let _ = inst.set_real(&[vr::Y_MAX, vr::U], &[0.5, 1.0]);
    let _ = inst.enter_initialization_mode();
    let _ = inst.exit_initialization_mode();
    let snap = inst.get_fmu_state().unwrap();
    assert_eq!(
        inst.do_step(0.0, 10.0, &mut StepReport::default()),
        Status::Discard
    );
    assert_eq!(inst.set_fmu_state(&snap), Status::Ok);
    assert_eq!(inst.state(), MachineState::StepComplete);
    let mut terminated = true;
    let _ = inst.get_boolean_status(status_kind(types::fmi2Terminated), &mut terminated);
    assert!(!terminated);
    assert_eq!(
        inst.do_step(0.0, 0.01, &mut StepReport::default()),
        Status::Ok
    );
    // from Error
    assert_eq!(
        inst.do_step(5.0, 0.01, &mut StepReport::default()),
        Status::Error
    );
    assert_eq!(inst.state(), MachineState::Error);
    assert_eq!(inst.set_fmu_state(&snap), Status::Ok);
    assert_eq!(inst.state(), MachineState::StepComplete);
    assert_eq!(inst.time(), 0.0);
}

#[test]
fn deserialize_refuses_bad_images() {
    let (mut inst, _) = initialized();
    let snap = inst.get_fmu_state().unwrap();
    let image = inst
        .serialize_fmu_state(Function::SerializeFMUstate, &snap)
        .unwrap();
    let cases: Vec<(Vec<u8>, &str)> = vec![
        (
            {
                let mut b = image.clone();
                b[0] ^= 1;
                b
            },
            "bad magic",
        ),
        (
            {
                let mut b = image.clone();
                b[8] = 9;
                b
            },
            "version 9",
        ),
        (
            {
                let mut b = image.clone();
                let n = b.len();
                b[n - 1] ^= 0x40;
                b
            },
            "checksum",
        ),
        (image[..image.len() - 1].to_vec(), "length mismatch"),
        (image[..10].to_vec(), "truncated"),
        (Vec::new(), "truncated"),
        (
            {
                let mut b = image.clone();
                b.push(0);
                b
            },
            "length mismatch",
        ),
        (
            {
                let mut b = image.clone();
                b[17] ^= 1;
                b
            },
            "another model",
        ),
    ];
    for (bytes, needle) in cases {
        let (mut inst, log) = initialized();
        assert!(inst.deserialize_fmu_state(&bytes).is_err(), "{needle}");
        let m = last_message(&log);
        assert!(m.starts_with("fmi2DeSerializeFMUstate: refused"), "{m}");
        assert!(m.contains(needle), "expected '{needle}' in: {m}");
        assert_eq!(inst.state(), MachineState::Error);
    }
    // a valid header around a garbage payload
    let junk = snapshot::encode_image(&fmus::guid::<Lag>(), &[3, 0, 0, 0, 1, 2, 3, 4, 5]);
    let (mut inst, log) = initialized();
    assert!(inst.deserialize_fmu_state(&junk).is_err());
    assert!(
        last_message(&log).contains("cannot decode"),
        "{}",
        last_message(&log)
    );
    // a snapshot of another model (foreign GUID inside the struct)
    let (mut inst, log) = initialized();
    let alien = Snapshot::new(
        "{other}".into(),
        inst.layer().clone(),
        Box::new(Lag::default()),
    );
    assert_eq!(inst.set_fmu_state(&alien), Status::Error);
    assert!(last_message(&log).contains("belongs to another model"));
}

#[test]
fn deserialize_never_panics_on_mutations() {
    let (mut inst, _) = initialized();
    trajectory(&mut inst, 0.0, 3);
    let snap = inst.get_fmu_state().unwrap();
    let image = inst
        .serialize_fmu_state(Function::SerializeFMUstate, &snap)
        .unwrap();
    let payload_start = image.len() - snapshot::decode_image(&image, inst.guid()).unwrap().len();
    // Corrupt each payload byte but fix the checksum, so the decoders themselves are hit.
    for i in payload_start..image.len() {
        for x in [0x01u8, 0xff] {
            let mut payload = image[payload_start..].to_vec();
            payload[i - payload_start] ^= x;
            let bytes = snapshot::encode_image(inst.guid(), &payload);
            let (mut fresh, _) = initialized();
            let _ = fresh.deserialize_fmu_state(&bytes);
        }
    }
}

#[test]
fn reset_is_deterministic_and_keeps_logging_settings() {
    let (mut inst, log) = new_instance();
    let _ = inst.set_debug_logging(true, &[Some(b"logEvents")]);
    let run = |inst: &mut Instance| {
        let _ = inst.set_real(&[vr::K], &[1.5]);
        let _ = inst.setup_experiment(None, 0.0, Some(10.0));
        let _ = inst.enter_initialization_mode();
        let _ = inst.exit_initialization_mode();
        trajectory(inst, 0.0, 30)
    };
    let a = run(&mut inst);
    assert_eq!(inst.reset(), Status::Ok);
    assert_eq!(inst.state(), MachineState::Instantiated);
    assert_eq!(inst.layer(), &crate::fmi_core::layer::LayerState::default());
    assert_eq!(inst.model().get_real(vr::K), Ok(2.0), "start values back");
    let before = log.lock().unwrap().len();
    let b = run(&mut inst);
    assert_eq!(a, b);
    let rec = log.lock().unwrap();
    assert!(
        rec[before..].iter().any(|r| r.1 == "logEvents"),
        "logging settings kept"
    );
}

#[test]
fn set_debug_logging_categories() {
    let (mut inst, log) = new_instance();
    assert_eq!(
        inst.set_debug_logging(true, &[Some(b"logEvents"), Some(b"logNope")]),
        Status::Warning
    );
    let m = last_message(&log);
    assert!(
        m.contains("unknown log category categories[1] = 'logNope' ignored"),
        "{m}"
    );
    assert_eq!(inst.set_debug_logging(true, &[None]), Status::Warning);
    assert_eq!(
        inst.state(),
        MachineState::Instantiated,
        "a warning keeps the state"
    );
    // logEvents was applied
    let before = log.lock().unwrap().len();
    let _ = inst.enter_initialization_mode();
    assert!(log.lock().unwrap().len() > before);
    // switching everything off silences info but not errors
    assert_eq!(inst.set_debug_logging(false, &[]), Status::Ok);
    let before = log.lock().unwrap().len();
    let _ = inst.exit_initialization_mode();
    assert_eq!(log.lock().unwrap().len(), before);
    let _ = inst.do_step(1.0, 0.1, &mut StepReport::default());
    assert_eq!(log.lock().unwrap().len(), before + 1);
}

#[test]
fn instances_on_several_threads() {
    let handles: Vec<_> = (0..4)
        .map(|i| {
            std::thread::spawn(move || {
                let (mut inst, _) = new_instance();
                let _ = inst.set_real(&[vr::K], &[1.0 + i as f64]);
                let _ = inst.enter_initialization_mode();
                let _ = inst.exit_initialization_mode();
                trajectory(&mut inst, 0.0, 200)
            })
        })
        .collect();
    let results: Vec<Vec<u64>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    for (i, r) in results.iter().enumerate() {
        let (mut inst, _) = new_instance();
        let _ = inst.set_real(&[vr::K], &[1.0 + i as f64]);
        let _ = inst.enter_initialization_mode();
        let _ = inst.exit_initialization_mode();
        assert_eq!(&trajectory(&mut inst, 0.0, 200), r);
    }
}

#[test]
fn the_internal_step_guard_uses_the_models_typed_hook() {
    // regression (issue 15, defect 5): the guard used to look for a variable named
    // "solver.step"; the toy names its fixed step "integrator.dt"
    let (mut inst, log) = new_instance();
    assert_eq!(inst.set_real(&[vr::DT], &[1e-9]), Status::Ok);
    let _ = inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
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

// ----- input and output derivatives ---------------------------------------------------

/// The input derivatives set in StepComplete apply over the next step (u moves along
/// u + u' s + u'' s^2/2), and a new fmi2SetReal of u ends them.
#[test]
fn input_derivatives_apply_until_the_next_set_real() {
    let (mut inst, log) = initialized();
    assert_eq!(inst.set_real(&[vr::U], &[1.0]), Status::Ok);
    assert_eq!(
        inst.set_real_input_derivatives(&[vr::U, vr::U], &[1, 2], &[2.0, 4.0]),
        Status::Ok,
        "{}",
        last_message(&log)
    );
    assert!(inst.do_step(0.0, 0.5, &mut StepReport::default()) <= Status::Warning);
    // u(0.5) = 1 + 2 (0.5) + 4 (0.5)^2 / 2
    assert_eq!(real(&mut inst, vr::U), 2.5);
    assert!(inst.do_step(0.5, 0.5, &mut StepReport::default()) <= Status::Warning);
    // still applying, from u(0.5) with u'(0.5) = 2 + 4 (0.5)
    assert_eq!(real(&mut inst, vr::U), 2.5 + 0.5 * 4.0 + 0.5 * 0.25 * 4.0);
    assert_eq!(inst.set_real(&[vr::U], &[1.0]), Status::Ok);
    assert!(inst.do_step(1.0, 0.5, &mut StepReport::default()) <= Status::Warning);
    assert_eq!(
        real(&mut inst, vr::U),
        1.0,
        "fmi2SetReal ended the derivatives"
    );
}

/// The output derivative is the toy's right-hand side y' = (K u - y)/T at the current time.
#[test]
fn output_derivatives_come_from_the_model() {
    let (mut inst, log) = initialized();
    assert_eq!(inst.set_real(&[vr::U], &[0.7]), Status::Ok);
    assert_eq!(
        inst.do_step(0.0, 0.1, &mut StepReport::default()),
        Status::Ok
    );
    let y = real(&mut inst, vr::Y);
    let mut d = [f64::NAN];
    assert_eq!(
        inst.get_real_output_derivatives(&[vr::Y], &[1], &mut d),
        Status::Ok,
        "{}",
        last_message(&log)
    );
    assert_eq!(d[0], (2.0 * 0.7 - y) / 0.5);
    assert!(d[0] != 0.0);
}

/// Bad arguments: each an fmi2Error naming the function, the argument and the value;
/// nothing of a refused array is set.
#[test]
fn derivative_calls_with_bad_arguments_are_errors_naming_them() {
    type Case = (&'static [u32], &'static [i32], &'static [f64], &'static str);
    let set_cases: [Case; 7] = [
        (
            &[vr::Y],
            &[1],
            &[1.0],
            "vr[0] = 1 (y) has causality Output, not input",
        ),
        (
            &[vr::K],
            &[1],
            &[1.0],
            "vr[0] = 4 (K) has causality Parameter, not input",
        ),
        (
            &[vr::COUNT + 5],
            &[1],
            &[1.0],
            "unknown value reference vr[0] = 19",
        ),
        (
            &[vr::U],
            &[3],
            &[1.0],
            "order[0] = 3 for vr[0] = 0 (u) is not available: this FMU supports orders 1..2",
        ),
        (
            &[vr::U, vr::U],
            &[1, 0],
            &[1.0, 1.0],
            "order[1] = 0 for vr[1] = 0 (u)",
        ),
        (
            &[vr::U, vr::U],
            &[1, 2],
            &[1.0, f64::NAN],
            "value[1] = NaN (order 2 derivative of u, vr 0) is not a finite number",
        ),
        (&[vr::U], &[1], &[f64::INFINITY], "value[0] = inf"),
    ];
    for (vrs, order, values, want) in set_cases {
        let (mut inst, log) = initialized();
        assert_eq!(
            inst.set_real_input_derivatives(vrs, order, values),
            Status::Error
        );
        let m = last_message(&log);
        assert!(
            m.starts_with("fmi2SetRealInputDerivatives: ") && m.contains(want),
            "{m} (wanted {want})"
        );
        assert_eq!(inst.state(), MachineState::Error);
    }
    let get_cases: [(&[u32], &[i32], &str); 5] = [
        (
            &[vr::U],
            &[1],
            "vr[0] = 0 (u) has causality Input, not output",
        ),
        (
            &[vr::Y],
            &[2],
            "order[0] = 2 for vr[0] = 1 (y) is not available: this FMU supports orders 1..1",
        ),
        (&[vr::Y], &[-1], "order[0] = -1"),
        (
            &[vr::E],
            &[1],
            "vr[0] = 2 (e), order 1, at t = 0 s: only y has a derivative",
        ),
        (
            &[vr::HIGH],
            &[1],
            "vr[0] = 7 (high) is a Boolean variable, not Real",
        ),
    ];
    for (vrs, order, want) in get_cases {
        let (mut inst, log) = initialized();
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(
            inst.get_real_output_derivatives(vrs, order, &mut out),
            Status::Error
        );
        let m = last_message(&log);
        assert!(
            m.starts_with("fmi2GetRealOutputDerivatives: ") && m.contains(want),
            "{m} (wanted {want})"
        );
    }
    // mismatched lengths (the C layer passes nvr for all three; the core checks anyway)
    let (mut inst, log) = initialized();
    assert_eq!(
        inst.set_real_input_derivatives(&[vr::U], &[1, 1], &[1.0]),
        Status::Error
    );
    assert!(last_message(&log).contains("1 value references but 2 values"));
}

/// A snapshot taken with input derivatives set restores them: the restored instance
/// continues exactly as the original (also through a serialized image).
#[test]
fn snapshots_carry_the_input_derivatives() {
    let (mut inst, _) = initialized();
    assert_eq!(inst.set_real(&[vr::U], &[0.3]), Status::Ok);
    assert_eq!(
        inst.set_real_input_derivatives(&[vr::U, vr::U], &[1, 2], &[1.5, -2.0]),
        Status::Ok
    );
    let snap = inst.get_fmu_state().unwrap();
    let image = inst
        .serialize_fmu_state(Function::SerializeFMUstate, &snap)
        .unwrap();
    assert_eq!(
        inst.do_step(0.0, 0.25, &mut StepReport::default()),
        Status::Ok
    );
    let want = (real(&mut inst, vr::Y), real(&mut inst, vr::U));
    assert!(want.1 != 0.3);
    for from_image in [false, true] {
        let (mut other, _) = initialized();
        let s = if from_image {
            other.deserialize_fmu_state(&image).unwrap()
        } else {
            snapshot_clone(&snap)
        };
        assert_eq!(other.set_fmu_state(&s), Status::Ok);
        assert_eq!(
            other.do_step(0.0, 0.25, &mut StepReport::default()),
            Status::Ok
        );
        assert_eq!(
            (real(&mut other, vr::Y), real(&mut other, vr::U)),
            want,
            "from image: {from_image}"
        );
    }
}

fn snapshot_clone(s: &Snapshot) -> Snapshot {
    Snapshot::new(
        s.guid().to_owned(),
        s.layer().clone(),
        s.model().clone_box(),
    )
}

/// A model without derivatives (ServoLoop declares maxOutputDerivativeOrder 0):
/// fmi2GetRealOutputDerivatives is an error saying so.
#[test]
fn output_derivatives_of_a_model_without_them_are_errors() {
    let logger = Logger::rust(Box::new(|_, _, _| {}), b"c", false);
    let mut inst = Instance::new(
        &FMI2,
        Interface::CoSimulation,
        Box::new(fmus::ServoLoop::default()),
        fmus::guid::<fmus::ServoLoop>(),
        logger,
        None,
    );
    let _ = inst.enter_initialization_mode();
    let _ = inst.exit_initialization_mode();
    assert_eq!(
        inst.get_real_output_derivatives(&[8], &[1], &mut [0.0]),
        Status::Error
    );
}
