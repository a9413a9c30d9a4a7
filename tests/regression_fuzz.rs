//! Regression tests of fuzz findings, as the call sequences the fuzz inputs decode to, made
//! through the C ABI as the fuzz harness makes them (fuzz/fuzz_targets/fmi_calls.rs).
//!
//! Issue 14, the fmi_calls timeout: two inputs (committed as fuzz/corpus/fmi_calls/
//! timeout-5100s and slow-5100s) ran 34 s and 26 s in the fuzz build. Both decode to
//! PaperExample: instantiate, initialize, `fmi2DoStep(0, 5100 s)`, then short calls on a
//! second instance. The long step is legal: 5100 s / solver.step 1e-3 = 5.1e6 internal
//! steps, under the layer's budget of 1e7 per call, a few seconds in a release build and
//! half a minute in the instrumented fuzz build. The FMU does exactly the work the host
//! asked for (these tests check that it completes, with every status as FMI 2.0 wants);
//! the harness now bounds the internal steps an input may ask for.
//!
//! On the shared test support (the C recording logger).

use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi_core::step::MAX_INTERNAL_STEPS;
use servo_fmu::test_support::{callbacks, guid_c, Instantiate, Recorder};

const OK: fmi2Status = fmi2Status::fmi2OK;
const ERROR: fmi2Status = fmi2Status::fmi2Error;

/// The messages with status >= fmi2Error among the first `from` recorded ones onwards.
fn errors_since(log: &Recorder, from: usize) -> Vec<String> {
    log.all()[from..]
        .iter()
        .filter(|r| r.status as i32 >= ERROR as i32)
        .map(|r| r.message.clone())
        .collect()
}

fn entry(model: &str) -> &'static servo_model::fmus::ModelEntry {
    servo_model::fmus::MODELS
        .iter()
        .find(|e| e.model_identifier == model)
        .expect("a model of the registry")
}

/// fmi2Instantiate as the harness calls it (its instance name and resource URI); the
/// instance logs to `log`, which must outlive it.
fn instantiate(model: &str, logging_on: bool, log: &Recorder) -> fmi2Component {
    let e = entry(model);
    let guid = guid_c(e);
    let cb = callbacks(log);
    let args = Instantiate {
        resource: c"file:///tmp/x%20y".as_ptr(),
        logging_on,
        ..Instantiate::of(e, c"fuzz%s#r1#", &guid, &cb)
    };
    // SAFETY: valid NUL-terminated strings and callbacks (copied by the FMU).
    let c = unsafe { args.call() };
    assert!(!c.is_null(), "{model}: fmi2Instantiate returned NULL");
    c
}

fn vr_of(model: &str, name: &str) -> u32 {
    let entry = entry(model);
    (entry.describe)()
        .variables
        .iter()
        .find(|v| v.meta.name == name)
        .unwrap_or_else(|| panic!("{model} has no {name}"))
        .vr
}

/// Every Real output of the model is finite.
fn assert_outputs_finite(c: fmi2Component, model: &str) {
    let entry = entry(model);
    let outputs: Vec<u32> = (entry.describe)()
        .variables
        .iter()
        .filter(|v| {
            v.var_type == servo_model::variables::VarType::Real
                && v.meta.causality == servo_model::variables::Causality::Output
        })
        .map(|v| v.vr)
        .collect();
    let mut v = vec![f64::NAN; outputs.len()];
    // SAFETY: live instance; both arrays hold outputs.len() elements.
    let st = unsafe { fmi2GetReal(c, outputs.as_ptr(), v.len(), v.as_mut_ptr()) };
    assert_eq!(st, OK);
    assert!(v.iter().all(|x| x.is_finite()), "{model}: {v:?}");
}

/// The part both inputs share: PaperExample, initialized without fmi2SetupExperiment,
/// one legal step of 5100 s (5.1e6 internal steps), one of 0.01 s, fmi2Reset.
fn paper_example_long_step(log: &Recorder) -> fmi2Component {
    let c = instantiate("PaperExample", false, log);
    let from = log.all().len();
    // SAFETY: `c` is a live instance; the out-pointer is valid.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        // the call of the timeout: legal, and the FMU completes it
        assert_eq!(fmi2DoStep(c, 0.0, 5100.0, fmi2True), OK);
        let mut t = f64::NAN;
        assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t), OK);
        assert_eq!(t, 5100.0, "the whole step was made");
        assert_outputs_finite(c, "PaperExample");
        assert_eq!(fmi2DoStep(c, 5100.0, 0.01, fmi2True), OK);
        assert_eq!(fmi2Reset(c), OK);
    }
    assert_eq!(errors_since(log, from), Vec::<String>::new());
    c
}

/// The rest of both inputs on the reset PaperExample: initialize again, free.
fn paper_example_again_and_free(c: fmi2Component) {
    // SAFETY: `c` is a live instance, freed once.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        fmi2FreeInstance(c);
    }
}

/// Input `AAn//2ZjLWRjNzlkLTOexpvJM/9mYy2VLi4GAAAuZJqampqampoAnC0zYgMABP9hMy0zYi0zQTczNg==`
/// (libFuzzer timeout, 34 s).
#[test]
fn fuzz_timeout_input_paper_example_5100_s_step() {
    let log = Recorder::default();
    let paper = paper_example_long_step(&log);
    let servo = instantiate("HydraulicServo", false, &log);
    let vrs = [4u32, 1_647_521_180];
    let mut v = [0.0; 2];
    let from = log.all().len();
    // SAFETY: live instance; both arrays hold 2 elements.
    let st = unsafe { fmi2GetReal(servo, vrs.as_ptr(), 2, v.as_mut_ptr()) };
    assert_eq!(st, ERROR, "fmi2GetReal before initialization");
    let errors = errors_since(&log, from);
    assert!(
        errors.len() == 1
            && errors[0].contains("fmi2GetReal")
            && errors[0].contains("Instantiated"),
        "{errors:?}"
    );
    paper_example_again_and_free(paper);
    // SAFETY: live instance, freed once.
    unsafe { fmi2FreeInstance(servo) };
}

/// Input `AAn//2ZjLWRjNzlkLTOexpvJM/9mYy2VLi4GAAAuZGM3OWQtM2I5ZC0zYgMABP9hMy0zYi0zQTczNg==`
/// (a slow unit, 26 s).
#[test]
fn fuzz_slow_input_paper_example_5100_s_step() {
    let log = Recorder::default();
    let paper = paper_example_long_step(&log);
    let servo = instantiate("HydraulicServo", true, &log);
    let from = log.all().len();
    // SAFETY: live instance.
    unsafe {
        // fmi2DoStep before initialization: refused, with a message each
        assert_eq!(fmi2DoStep(servo, 0.0, 1e-4, fmi2False), ERROR);
        assert_eq!(fmi2DoStep(servo, 1e-4, 1e-4, fmi2False), ERROR);
    }
    let errors = errors_since(&log, from);
    assert!(
        errors.len() == 2 && errors.iter().all(|m| m.contains("fmi2DoStep")),
        "{errors:?}"
    );
    paper_example_again_and_free(paper);
    // SAFETY: live instance, freed once.
    unsafe { fmi2FreeInstance(servo) };
}

/// The budget that bounds every legal step: just beyond it, PaperExample refuses the step
/// with a message naming the step size and the model's internal step; after fmi2Reset it works again.
#[test]
fn a_step_beyond_the_internal_step_budget_is_refused() {
    let log = Recorder::default();
    let c = instantiate("PaperExample", false, &log);
    let step = vr_of("PaperExample", "solver.step");
    let s = 1e-3;
    let from = log.all().len();
    // SAFETY: live instance; one-element arrays.
    unsafe {
        assert_eq!(fmi2SetReal(c, [step].as_ptr(), 1, [s].as_ptr()), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        let h = MAX_INTERNAL_STEPS * s * (1.0 + 1e-9);
        assert_eq!(fmi2DoStep(c, 0.0, h, fmi2True), ERROR);
        let errors = errors_since(&log, from);
        assert!(
            errors.len() == 1
                && errors[0].contains("communicationStepSize")
                && errors[0].contains("internal steps of the model's fixed step 0.001 s"),
            "{errors:?}"
        );
        // the instance reports itself failed (FMI 2.0: fmi2Error), and works after a reset
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), ERROR);
        assert_eq!(fmi2Reset(c), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), OK);
        assert_outputs_finite(c, "PaperExample");
        fmi2FreeInstance(c);
    }
}

/// The three `deserialize_payload` timeouts of the 1 h campaign (committed as
/// fuzz/corpus/deserialize_payload/timeout-running-copy-{1,2,3}): each is a ServoLoop FMU
/// state whose running loop holds a solver step of about 7e-310 s while the instance's
/// `solver.step` (what the layer's step budget reads) is 1e-4 s, so that the first
/// `fmi2DoStep` of 1e-4 s would have taken ~1e305 internal steps. Loading such a state is
/// now refused with an error naming the running loop's solver step; the instance stays
/// usable.
#[test]
fn fuzz_timeouts_deserialize_payload_running_loop_copy() {
    use servo_fmu::fmi_core::snapshot::encode_image;
    use std::ffi::c_char;
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/deserialize_payload");
    for k in 1..=3 {
        let path = dir.join(format!("timeout-running-copy-{k}"));
        let data = std::fs::read(&path).unwrap();
        // as fuzz_targets/deserialize_payload.rs decodes its input
        let (&m, payload) = data.split_first().unwrap();
        let models = servo_model::fmus::MODELS;
        let e = &models[m as usize % models.len()];
        assert_eq!(e.model_identifier, "ServoLoop", "{}", path.display());
        let image = encode_image(e.guid(), payload);
        let log = Recorder::default();
        let c = instantiate("ServoLoop", false, &log);
        let from = log.all().len();
        let mut slot: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instance; `image` holds image.len() bytes; valid out-pointer.
        let st = unsafe {
            fmi2DeSerializeFMUstate(c, image.as_ptr() as *const c_char, image.len(), &mut slot)
        };
        assert_eq!(st, ERROR, "{}", path.display());
        assert!(slot.is_null());
        let errors = errors_since(&log, from);
        assert!(
            errors.len() == 1
                && errors[0].contains("fmi2DeSerializeFMUstate")
                && errors[0].contains("solver.step")
                && errors[0].contains("running loop"),
            "{}: {errors:?}",
            path.display()
        );
        // the instance is unharmed: after the fmi2Error, fmi2Reset makes it usable (FMI 2.0)
        // SAFETY: live instance, freed once.
        unsafe {
            assert_eq!(fmi2Reset(c), OK);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), OK);
            assert_outputs_finite(c, "ServoLoop");
            fmi2FreeInstance(c);
        }
    }
}

/// A consistent ServoLoop state (taken after steps, with the load input changed after the
/// last step) still serializes, loads and continues bit for bit like the original: the
/// running-copy check refuses only states whose copy differs.
#[test]
fn servo_loop_state_with_a_changed_load_input_still_loads() {
    let log = Recorder::default();
    let c = instantiate("ServoLoop", false, &log);
    let f_load = vr_of("ServoLoop", "F_load");
    let y = vr_of("ServoLoop", "x1");
    // SAFETY: live instance; the arrays and out-pointers are valid; freed once.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, fmi2True), OK);
        assert_eq!(fmi2SetReal(c, [f_load].as_ptr(), 1, [25.0].as_ptr()), OK);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut buf = vec![0 as std::ffi::c_char; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size), OK);
        assert_eq!(fmi2DoStep(c, 0.01, 0.01, fmi2True), OK);
        let mut a = 0.0;
        assert_eq!(fmi2GetReal(c, &y, 1, &mut a), OK);
        let mut s2: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s2),
            OK,
            "{:?}",
            log.all()
        );
        assert_eq!(fmi2SetFMUstate(c, s2), OK);
        assert_eq!(fmi2DoStep(c, 0.01, 0.01, fmi2True), OK);
        let mut b = 0.0;
        assert_eq!(fmi2GetReal(c, &y, 1, &mut b), OK);
        assert_eq!(a.to_bits(), b.to_bits());
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s2), OK);
        fmi2FreeInstance(c);
    }
}

/// The `deserialize_payload` crash of the CI smoke run at stop 17 (committed as
/// fuzz/corpus/deserialize_payload/crash-serialize-after-load): a HydraulicServo image whose
/// layer state says Model Exchange, loaded into a Co-Simulation instance. It decoded, but the
/// state it gave could not be serialized, set or freed again (each of those checks the
/// interface), so the host held a state it could not use. Deserialization now refuses it with
/// the same reason.
#[test]
fn fuzz_crash_deserialize_payload_state_of_the_other_interface() {
    use servo_fmu::fmi_core::snapshot::encode_image;
    use std::ffi::c_char;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus/deserialize_payload/crash-serialize-after-load");
    let data = std::fs::read(&path).unwrap();
    let (&m, payload) = data.split_first().unwrap();
    let models = servo_model::fmus::MODELS;
    let e = &models[m as usize % models.len()];
    assert_eq!(e.model_identifier, "HydraulicServo");
    let image = encode_image(e.guid(), payload);
    let log = Recorder::default();
    let c = instantiate("HydraulicServo", false, &log);
    let from = log.all().len();
    let mut slot: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: live instance; `image` holds image.len() bytes; valid out-pointer.
    let st = unsafe {
        fmi2DeSerializeFMUstate(c, image.as_ptr() as *const c_char, image.len(), &mut slot)
    };
    assert_eq!(st, ERROR);
    assert!(slot.is_null());
    let errors = errors_since(&log, from);
    assert!(
        errors.len() == 1
            && errors[0].contains("fmi2DeSerializeFMUstate")
            && errors[0].contains("fmi2ModelExchange")
            && errors[0].contains("fmi2CoSimulation"),
        "{errors:?}"
    );
    // SAFETY: live instance, freed once.
    unsafe {
        assert_eq!(fmi2Reset(c), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, fmi2True), OK);
        assert_outputs_finite(c, "HydraulicServo");
        fmi2FreeInstance(c);
    }
}

/// The same refusal for a genuine image: a Model Exchange instance's serialized state loads
/// into another Model Exchange instance and is refused by a Co-Simulation one.
#[test]
fn a_serialized_model_exchange_state_loads_only_into_model_exchange() {
    let e = entry("HydraulicServo");
    let guid = guid_c(e);
    let log = Recorder::default();
    let cb = callbacks(&log);
    let me = Instantiate {
        fmu_type: fmi2ModelExchange,
        ..Instantiate::of(e, c"me", &guid, &cb)
    };
    // SAFETY: valid strings and callbacks; the instances are freed once.
    unsafe {
        let a = me.call();
        let b = me.call();
        assert!(!a.is_null() && !b.is_null());
        assert_eq!(fmi2EnterInitializationMode(a), OK);
        assert_eq!(fmi2ExitInitializationMode(a), OK);
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut s), OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(a, s, &mut size), OK);
        let mut buf = vec![0 as std::ffi::c_char; size];
        assert_eq!(fmi2SerializeFMUstate(a, s, buf.as_mut_ptr(), size), OK);
        let mut into_me: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(b, buf.as_ptr(), size, &mut into_me),
            OK
        );
        assert_eq!(fmi2SetFMUstate(b, into_me), OK);
        let cs = instantiate("HydraulicServo", false, &log);
        let from = log.all().len();
        let mut into_cs: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(cs, buf.as_ptr(), size, &mut into_cs),
            ERROR
        );
        assert!(into_cs.is_null());
        let errors = errors_since(&log, from);
        assert!(
            errors.len() == 1 && errors[0].contains("fmi2ModelExchange"),
            "{errors:?}"
        );
        assert_eq!(fmi2FreeFMUstate(a, &mut s), OK);
        assert_eq!(fmi2FreeFMUstate(b, &mut into_me), OK);
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
        fmi2FreeInstance(cs);
    }
}
