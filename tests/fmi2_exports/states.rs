//! FMU states through C, foreign pointers and junk images, instances on several threads, the real models through fmi2Instantiate.

use super::*;
use servo_model::fmus::{FmuDescriptor, ModelEntry};
use servo_model::variables::VarType;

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

/// Instantiates model `e` for Co-Simulation through the exported fmi2Instantiate and
/// initializes it over its default experiment.
fn instantiate_real_model(
    e: &ModelEntry,
    cb: &fmi2CallbackFunctions,
    rec: &Recorder,
) -> fmi2Component {
    let name = CString::new(e.model_identifier).unwrap();
    let guid = CString::new(e.guid()).unwrap();
    let exp = (e.describe)().info.default_experiment;
    // SAFETY: the strings and the callbacks are live for the call (the FMU copies the
    // strings); the component is live from a non-NULL return on.
    unsafe {
        let c = Instantiate {
            registry: None,
            name: name.as_ptr(),
            guid: guid.as_ptr(),
            resource: c"file:///tmp/x/resources".as_ptr(),
            ..Instantiate::toy(cb)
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
        c
    }
}

/// The value references of the variables of type `t`, in table order.
fn vrs_of_type(desc: &FmuDescriptor, t: VarType) -> Vec<u32> {
    desc.variables
        .iter()
        .filter(|v| v.var_type == t)
        .map(|v| v.vr)
        .collect()
}

/// Every variable is readable with its type; the Booleans read as 0 or 1.
fn assert_every_variable_readable(c: fmi2Component, desc: &FmuDescriptor) {
    let (reals, ints, bools) = (
        vrs_of_type(desc, VarType::Real),
        vrs_of_type(desc, VarType::Integer),
        vrs_of_type(desc, VarType::Boolean),
    );
    let mut rv = vec![0.0; reals.len()];
    let mut iv = vec![0; ints.len()];
    let mut bv = vec![0; bools.len()];
    // SAFETY: live instance; each value array holds as many elements as its references.
    unsafe {
        assert!(fmi2GetReal(c, reals.as_ptr(), reals.len(), rv.as_mut_ptr()) <= WARNING);
        assert_eq!(
            fmi2GetInteger(c, ints.as_ptr(), ints.len(), iv.as_mut_ptr()),
            OK
        );
        assert_eq!(
            fmi2GetBoolean(c, bools.as_ptr(), bools.len(), bv.as_mut_ptr()),
            OK
        );
    }
    assert!(bv.iter().all(|&b| b == 0 || b == 1));
}

/// Five steps of `h` from `t`, each OK or a warning; returns the time after them.
fn five_steps(c: fmi2Component, e: &ModelEntry, rec: &Recorder, t: f64, h: f64) -> f64 {
    let mut t = t;
    for _ in 0..5 {
        // SAFETY: live instance.
        let st = unsafe { fmi2DoStep(c, t, h, 0) };
        assert!(
            st <= WARNING,
            "{}: {st:?} {:?}",
            e.model_identifier,
            rec.all()
        );
        t += h;
    }
    t
}

/// Five steps of `h` from `t`, the bits of every Real after each.
fn five_steps_read(c: fmi2Component, reals: &[u32], t: f64, h: f64) -> Vec<u64> {
    let mut out = Vec::new();
    let mut tt = t;
    for _ in 0..5 {
        let mut v = vec![0.0; reals.len()];
        // SAFETY: live instance; `v` holds reals.len() elements.
        unsafe {
            assert!(fmi2DoStep(c, tt, h, 0) <= WARNING);
            tt += h;
            fmi2GetReal(c, reals.as_ptr(), reals.len(), v.as_mut_ptr());
        }
        out.extend(v.iter().map(|x| x.to_bits()));
    }
    out
}

/// A snapshot at `t` and its serialized bytes; the trajectory after restoring the
/// deserialized bytes is bit-identical to the one after taking the snapshot.
fn snapshot_round_trip(
    c: fmi2Component,
    e: &ModelEntry,
    rec: &Recorder,
    reals: &[u32],
    t: f64,
    h: f64,
) -> (fmi2FMUstate, Vec<fmi2Byte>) {
    let mut s: fmi2FMUstate = null_mut();
    // SAFETY: live instance; `buf` holds `size` bytes; the states are the instance's.
    unsafe {
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size), OK);
        let a = five_steps_read(c, reals, t, h);
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s2),
            OK,
            "{:?}",
            rec.all()
        );
        assert_eq!(fmi2SetFMUstate(c, s2), OK);
        let b = five_steps_read(c, reals, t, h);
        assert!(
            a == b,
            "{}: trajectory after deserialize differs",
            e.model_identifier
        );
        (s, buf)
    }
}

/// Every other model refuses model `e`'s FMU state `s` and its serialized bytes `buf`,
/// saying it is another model's.
fn assert_state_refused_by_other_models(
    e: &ModelEntry,
    s: fmi2FMUstate,
    buf: &[fmi2Byte],
    cb: &fmi2CallbackFunctions,
    rec: &Recorder,
) {
    for other in servo_model::fmus::MODELS
        .iter()
        .filter(|o| o.model_identifier != e.model_identifier)
    {
        let oname = CString::new("other").unwrap();
        let oguid = CString::new(other.guid()).unwrap();
        // SAFETY: the strings and the callbacks are live; `o` is live from a non-NULL
        // return on and freed once; `buf` holds buf.len() bytes.
        unsafe {
            let o = Instantiate {
                registry: None,
                name: oname.as_ptr(),
                guid: oguid.as_ptr(),
                ..Instantiate::toy(cb)
            }
            .call();
            assert!(!o.is_null());
            assert_eq!(fmi2SetFMUstate(o, s), ERROR);
            let mut s3: fmi2FMUstate = null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(o, buf.as_ptr(), buf.len(), &mut s3),
                ERROR
            );
            assert!(
                rec.last().message.contains("another model"),
                "{}",
                rec.last().message
            );
            fmi2FreeInstance(o);
        }
    }
}

/// fmi2Reset returns every Real with a start value to that start value (bit for bit).
fn assert_reset_restores_start_values(c: fmi2Component, e: &ModelEntry, desc: &FmuDescriptor) {
    let reals = vrs_of_type(desc, VarType::Real);
    let mut rv2 = vec![0.0; reals.len()];
    // SAFETY: live instance; `rv2` holds reals.len() elements.
    unsafe {
        assert_eq!(fmi2Reset(c), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        fmi2GetReal(c, reals.as_ptr(), reals.len(), rv2.as_mut_ptr());
    }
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
}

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
        let desc = (e.describe)();
        let exp = desc.info.default_experiment;
        let c = instantiate_real_model(e, &cb, &rec);
        assert_every_variable_readable(c, &desc);
        // a few steps, a snapshot, a round trip through bytes
        let h = exp.step_size;
        let t = five_steps(c, e, &rec, exp.start_time, h);
        let reals = vrs_of_type(&desc, VarType::Real);
        let (mut s, buf) = snapshot_round_trip(c, e, &rec, &reals, t, h);
        // a state of one model is refused by another
        assert_state_refused_by_other_models(e, s, &buf, &cb, &rec);
        assert_reset_restores_start_values(c, e, &desc);
        // SAFETY: live instance and its state, each freed once.
        unsafe {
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
