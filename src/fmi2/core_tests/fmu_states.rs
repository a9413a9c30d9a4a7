//! FMU states through the core: round trips, restores, images.

use super::*;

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
