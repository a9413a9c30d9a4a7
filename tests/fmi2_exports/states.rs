//! FMU states through C, foreign pointers and junk images, instances on several threads, the real models through fmi2Instantiate.

use super::*;

#[test]
fn fmu_states_through_c() {
    unsafe {
        let a = Toy::initialized();
        run(a.c, 0.0, 20);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(a.c, &mut s), OK);
        assert!(!s.is_null());
        let first = run(a.c, 0.2, 30);
        assert_eq!(fmi2SetFMUstate(a.c, s), OK);
        assert_eq!(run(a.c, 0.2, 30), first);
        // overwrite in place keeps the pointer
        let before = s;
        assert_eq!(fmi2GetFMUstate(a.c, &mut s), OK);
        assert_eq!(s, before);
        assert_eq!(fmi2SetFMUstate(a.c, s), OK);
        assert_eq!(fmi2SetFMUstate(a.c, before), OK);
        let at_half = run(a.c, 0.5, 10);
        assert_eq!(fmi2SetFMUstate(a.c, s), OK);

        // serialize
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(a.c, s, &mut size), OK);
        assert!(size > 40);
        let mut buf = vec![0 as fmi2Byte; size + 1];
        assert_eq!(
            fmi2SerializeFMUstate(a.c, s, buf.as_mut_ptr(), size - 1),
            ERROR
        );
        assert!(a.last().contains("size = "), "{}", a.last());
        assert_eq!(fmi2Reset(a.c), OK);
        assert_eq!(fmi2SerializeFMUstate(a.c, s, buf.as_mut_ptr(), size), OK);
        buf.truncate(size);
        let bytes: Vec<u8> = buf.iter().map(|&b| b as u8).collect();
        assert_eq!(&bytes[..8], b"SRVOFMU\0");

        // deserialize into another instance: new state, then restore and continue
        let b = Toy::new(false);
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(b.c, buf.as_ptr(), size, &mut s2),
            OK
        );
        assert!(!s2.is_null());
        assert_eq!(fmi2SetFMUstate(b.c, s2), OK);
        assert_eq!(run(b.c, 0.5, 10), at_half);
        // a state of instance a used by instance b (same model)
        assert_eq!(fmi2SetFMUstate(b.c, s), OK);
        assert_eq!(run(b.c, 0.5, 10), at_half);
        // ... but only its creator frees it
        let mut foreign = s;
        assert_eq!(fmi2FreeFMUstate(b.c, &mut foreign), ERROR);
        assert!(b.last().contains("created by another instance"));
        assert!(!foreign.is_null());
        // deserialize over an existing state
        let c = Toy::initialized();
        let mut s3: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c.c, &mut s3), OK);
        assert_eq!(
            fmi2DeSerializeFMUstate(c.c, buf.as_ptr(), size, &mut s3),
            OK
        );
        assert_eq!(fmi2SetFMUstate(c.c, s3), OK);
        assert_eq!(run(c.c, 0.5, 10), at_half);
        // free
        assert_eq!(fmi2FreeFMUstate(a.c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(
            fmi2FreeFMUstate(a.c, &mut s),
            OK,
            "NULL state: nothing to do"
        );
        // s3 is left for fmi2FreeInstance to free
    }
}

#[test]
fn fmu_state_pointers_that_are_not_ours_are_refused() {
    unsafe {
        let t = Toy::initialized();
        let mut fake = [0u64; 32];
        let p = fake.as_mut_ptr() as fmi2FMUstate;
        assert_eq!(fmi2SetFMUstate(t.c, p), ERROR);
        assert!(
            t.last().contains("not an FMU state of this FMU"),
            "{}",
            t.last()
        );
        let t = Toy::initialized();
        let mut q = p;
        assert_eq!(fmi2FreeFMUstate(t.c, &mut q), ERROR);
        let t = Toy::initialized();
        assert_eq!(fmi2SerializedFMUstateSize(t.c, p, &mut 0), ERROR);
        assert!(fake.iter().all(|&w| w == 0));
    }
}

#[test]
fn deserialize_refuses_junk_without_panicking() {
    unsafe {
        let t = Toy::initialized();
        let mut s: fmi2FMUstate = null_mut();
        fmi2GetFMUstate(t.c, &mut s);
        let mut size = 0;
        fmi2SerializedFMUstateSize(t.c, s, &mut size);
        let mut good = vec![0 as fmi2Byte; size];
        fmi2SerializeFMUstate(t.c, s, good.as_mut_ptr(), size);
        let mut seed = 0x1234_5678_9abc_def0u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for round in 0..300 {
            let mut bytes = good.clone();
            match round % 3 {
                0 => {
                    let i = (next() as usize) % bytes.len();
                    bytes[i] ^= ((next() as u8) | 1) as fmi2Byte;
                }
                1 => bytes.truncate((next() as usize) % bytes.len()),
                _ => bytes = (0..(next() % 200)).map(|_| next() as fmi2Byte).collect(),
            }
            let u = Toy::initialized();
            let mut out: fmi2FMUstate = null_mut();
            let st = fmi2DeSerializeFMUstate(u.c, bytes.as_ptr(), bytes.len(), &mut out);
            assert_eq!(st, ERROR, "round {round}");
            assert!(out.is_null());
            assert!(
                u.last().starts_with("fmi2DeSerializeFMUstate: refused"),
                "{}",
                u.last()
            );
        }
    }
}

#[test]
fn instances_on_several_threads_through_c() {
    let reference = {
        let t = Toy::initialized();
        run(t.c, 0.0, 300)
    };
    let handles: Vec<_> = (0..4)
        .map(|_| {
            std::thread::spawn(|| {
                let t = Toy::initialized();
                run(t.c, 0.0, 300)
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), reference);
    }
    // an instance created on one thread, stepped on another, freed on a third
    struct Send_(fmi2Component);
    // SAFETY (test): the component is used by one thread at a time.
    unsafe impl Send for Send_ {}
    let t = Toy::initialized();
    let c = Send_(t.c);
    let c = std::thread::spawn(move || {
        let c = c;
        run(c.0, 0.0, 10);
        c
    })
    .join()
    .unwrap();
    std::thread::spawn(move || {
        let c = c;
        unsafe { assert_eq!(fmi2DoStep(c.0, 0.1, 0.01, 0), OK) };
    })
    .join()
    .unwrap();
}

// ===== the real FMU models ===============================================================

#[test]
fn real_models_through_fmi2_instantiate() {
    let models = servo_model::fmus::MODELS;
    if models.is_empty() {
        eprintln!("WARNING: servo_model::fmus::MODELS is empty: no real model was exercised");
        return;
    }
    for e in models {
        let rec = Recorder::default();
        let cb = callbacks(&rec);
        let name = CString::new(e.model_identifier).unwrap();
        let guid = CString::new(e.guid()).unwrap();
        let desc = (e.describe)();
        let exp = desc.info.default_experiment;
        unsafe {
            let c = Instantiate {
                registry: None,
                name: name.as_ptr(),
                guid: guid.as_ptr(),
                resource: c"file:///tmp/x/resources".as_ptr(),
                ..Instantiate::toy(&cb)
            }
            .call();
            assert!(!c.is_null(), "{}: {:?}", e.model_identifier, rec.all());
            assert_eq!(
                fmi2SetupExperiment(c, 0, 0.0, exp.start_time, 1, exp.stop_time),
                OK
            );
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            let st = fmi2ExitInitializationMode(c);
            assert!(
                st <= WARNING,
                "{}: {st:?} {:?}",
                e.model_identifier,
                rec.all()
            );
            // every variable readable with its type
            use servo_model::variables::VarType;
            let of = |t: VarType| -> Vec<u32> {
                desc.variables
                    .iter()
                    .filter(|v| v.var_type == t)
                    .map(|v| v.vr)
                    .collect()
            };
            let (reals, ints, bools) = (
                of(VarType::Real),
                of(VarType::Integer),
                of(VarType::Boolean),
            );
            let mut rv = vec![0.0; reals.len()];
            let mut iv = vec![0; ints.len()];
            let mut bv = vec![0; bools.len()];
            assert!(fmi2GetReal(c, reals.as_ptr(), reals.len(), rv.as_mut_ptr()) <= WARNING);
            assert_eq!(
                fmi2GetInteger(c, ints.as_ptr(), ints.len(), iv.as_mut_ptr()),
                OK
            );
            assert_eq!(
                fmi2GetBoolean(c, bools.as_ptr(), bools.len(), bv.as_mut_ptr()),
                OK
            );
            assert!(bv.iter().all(|&b| b == 0 || b == 1));
            // a few steps, a snapshot, a round trip through bytes
            let h = exp.step_size;
            let mut t = exp.start_time;
            for _ in 0..5 {
                let st = fmi2DoStep(c, t, h, 0);
                assert!(
                    st <= WARNING,
                    "{}: {st:?} {:?}",
                    e.model_identifier,
                    rec.all()
                );
                t += h;
            }
            let mut s: fmi2FMUstate = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
            let mut size = 0;
            assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK);
            let mut buf = vec![0 as fmi2Byte; size];
            assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size), OK);
            let step_and_read = |t: f64| {
                let mut out = Vec::new();
                let mut tt = t;
                for _ in 0..5 {
                    assert!(fmi2DoStep(c, tt, h, 0) <= WARNING);
                    tt += h;
                    let mut v = vec![0.0; reals.len()];
                    fmi2GetReal(c, reals.as_ptr(), reals.len(), v.as_mut_ptr());
                    out.extend(v.iter().map(|x| x.to_bits()));
                }
                out
            };
            let a = step_and_read(t);
            let mut s2: fmi2FMUstate = null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s2),
                OK,
                "{:?}",
                rec.all()
            );
            assert_eq!(fmi2SetFMUstate(c, s2), OK);
            let b = step_and_read(t);
            assert!(
                a == b,
                "{}: trajectory after deserialize differs",
                e.model_identifier
            );
            // a state of one model is refused by another
            for other in models
                .iter()
                .filter(|o| o.model_identifier != e.model_identifier)
            {
                let oname = CString::new("other").unwrap();
                let oguid = CString::new(other.guid()).unwrap();
                let o = Instantiate {
                    registry: None,
                    name: oname.as_ptr(),
                    guid: oguid.as_ptr(),
                    ..Instantiate::toy(&cb)
                }
                .call();
                assert!(!o.is_null());
                assert_eq!(fmi2SetFMUstate(o, s), ERROR);
                let mut s3: fmi2FMUstate = null_mut();
                assert_eq!(
                    fmi2DeSerializeFMUstate(o, buf.as_ptr(), size, &mut s3),
                    ERROR
                );
                assert!(
                    rec.last().message.contains("another model"),
                    "{}",
                    rec.last().message
                );
                fmi2FreeInstance(o);
            }
            // reset returns to the start values
            assert_eq!(fmi2Reset(c), OK);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            let mut rv2 = vec![0.0; reals.len()];
            fmi2GetReal(c, reals.as_ptr(), reals.len(), rv2.as_mut_ptr());
            for (v, d) in desc
                .variables
                .iter()
                .filter(|v| v.var_type == VarType::Real)
                .zip(&rv2)
            {
                if let Some(servo_model::variables::Value::Real(start)) = v.start {
                    assert_eq!(
                        start.to_bits(),
                        d.to_bits(),
                        "{}: {} after reset",
                        e.model_identifier,
                        v.meta.name
                    );
                }
            }
            assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
            fmi2FreeInstance(c);
        }
        assert!(
            rec.all()
                .iter()
                .all(|r| r.status <= WARNING || r.message.contains("another model")),
            "{}: {:?}",
            e.model_identifier,
            rec.all()
        );
    }
}
