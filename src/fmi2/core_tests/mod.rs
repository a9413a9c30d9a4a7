//! Tests of the safe core ([`Instance`]) under the FMI 2.0 face, driven with the toy model of
//! the test support (`test_support::toy`).

use super::exports::status_kind;
use super::face::FMI2;
use super::types;
use crate::fmi_core::instance::Instance;
use crate::fmi_core::layer::Interface;
use crate::fmi_core::logger::Logger;
use crate::fmi_core::outcome::{Done, Failure, Status};
use crate::fmi_core::snapshot::{self, Snapshot};
use crate::fmi_core::state::MachineState;
use crate::fmi_core::step::StepReport;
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

mod derivatives;
mod fmu_states;
mod stepping;
mod values;
