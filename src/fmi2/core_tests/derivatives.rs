//! Input, output and directional derivatives through the core.

use super::*;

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
