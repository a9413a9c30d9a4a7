//! Classes 6 and 7 of the FMI 2.0 bad-input matrix: fmi2Instantiate arguments, FMU states that are not this instance's.
//! (A module of `tests/reliability_matrix.rs`.)

use super::*;

// ===== class 6: fmi2Instantiate arguments =================================================

/// Instantiates with raw arguments; returns the component (or NULL) and what was logged.
fn instantiate_raw(
    name: Option<&[u8]>,
    ty: fmi2Type,
    guid: Option<&[u8]>,
    uri: Option<&[u8]>,
    cb: Option<&fmi2CallbackFunctions>,
) -> fmi2Component {
    let name = name.map(|n| CString::new(n).unwrap());
    let guid = guid.map(|g| CString::new(g).unwrap());
    let uri = uri.map(|u| CString::new(u).unwrap());
    let opt = |s: &Option<CString>| s.as_ref().map_or(null(), |s| s.as_ptr());
    // SAFETY: NUL-terminated strings or NULL, callbacks NULL or valid.
    unsafe {
        fmi2Instantiate(
            opt(&name),
            ty,
            opt(&guid),
            opt(&uri),
            cb.map_or(null(), |c| c as *const _),
            0,
            1,
        )
    }
}

#[test]
fn instantiate_arguments() {
    let mut m = Matrix::default();
    const F: &str = "fmi2Instantiate";
    for e in real_models() {
        let guid = e.guid();
        let g = guid.as_bytes();
        // GUIDs
        let long = vec![b'{'; 100_000];
        let upper = guid.to_uppercase();
        let mut bad_guids: Vec<(&str, Vec<u8>)> = vec![
            ("empty", vec![]),
            ("braces", b"{}".to_vec()),
            ("truncated", g[..g.len() - 1].to_vec()),
            ("trailing space", [g, b" "].concat()),
            ("without braces", g[1..g.len() - 1].to_vec()),
            ("non-UTF-8", [&g[..5], &[0xff, 0xfe][..], &g[7..]].concat()),
            ("100k bytes", long),
            ("percent", b"%s%n%x".to_vec()),
        ];
        if upper != guid {
            bad_guids.push(("upper case", upper.into_bytes()));
        }
        for (label, bad) in bad_guids {
            let rec = Recorder::default();
            let cb = callbacks(&rec);
            let c = instantiate_raw(Some(b"inst"), fmi2CoSimulation, Some(&bad), None, Some(&cb));
            let r = ensure(c.is_null(), || "not NULL".into()).and_then(|_| {
                let last = rec.last();
                ensure(
                    last.status == ERROR && last.message.starts_with("fmi2Instantiate: wrong GUID"),
                    || format!("{last:?}"),
                )
            });
            m.case(F, format!("{} GUID {label}", e.model_identifier), r);
        }
        {
            let rec = Recorder::default();
            let c = instantiate_raw(
                Some(b"inst"),
                fmi2CoSimulation,
                None,
                None,
                Some(&callbacks(&rec)),
            );
            m.case(
                F,
                "GUID NULL",
                ensure(c.is_null() && rec.contains("fmuGUID is NULL"), || {
                    format!("{:?}", rec.all())
                }),
            );
        }
        // fmuType
        // (fmi2ModelExchange = 0 is served: tests/me_model_exchange.rs)
        for ty in [2, -1, i32::MAX, i32::MIN] {
            let rec = Recorder::default();
            let c = instantiate_raw(Some(b"inst"), ty, Some(g), None, Some(&callbacks(&rec)));
            m.case(
                F,
                format!("{} fmuType {ty}", e.model_identifier),
                ensure(
                    c.is_null() && rec.contains(&format!("fmuType = {ty} ")),
                    || format!("{:?}", rec.all()),
                ),
            );
        }
        // instance names
        for (label, name, ok) in [
            ("NULL", None, false),
            ("empty", Some(b"".to_vec()), false),
            ("one char", Some(b"a".to_vec()), true),
            ("100k chars", Some(vec![b'n'; 100_000]), true),
            ("non-UTF-8", Some(vec![b'a', 0xff, 0xfe, b'z']), true),
            ("percent", Some(b"%s%n%d%%".to_vec()), true),
            ("hash", Some(b"#r0# ##".to_vec()), true),
            (
                "spaces and unicode",
                Some("a b \u{fc}\u{e9}".as_bytes().to_vec()),
                true,
            ),
        ] {
            let rec = Recorder::default();
            let c = instantiate_raw(
                name.as_deref(),
                fmi2CoSimulation,
                Some(g),
                None,
                Some(&callbacks(&rec)),
            );
            let r = if ok {
                ensure(!c.is_null(), || format!("{:?}", rec.all())).and_then(|_| {
                    // SAFETY: live instance; an illegal call logs with the instance name.
                    let s = unsafe { fmi2DoStep(c, 0.0, 1.0, 0) };
                    let last = rec.last();
                    let expected = String::from_utf8_lossy(name.as_deref().unwrap()).into_owned();
                    // SAFETY: live instance, freed once.
                    unsafe { fmi2FreeInstance(c) };
                    ensure(
                        s == ERROR
                            && last.instance == expected
                            && last.message.starts_with("fmi2DoStep: illegal call"),
                        || format!("{s:?} {last:?}"),
                    )
                })
            } else {
                ensure(
                    c.is_null()
                        && rec.last().instance == "?"
                        && rec.contains("instanceName is NULL or empty"),
                    || format!("{:?}", rec.all()),
                )
            };
            m.case(F, format!("{} name {label}", e.model_identifier), r);
        }
        // resource locations: never fail Instantiate; what is not understood is a Warning
        for (uri, understood) in [
            (&b"file:///tmp/a%20b/resources"[..], true),
            (b"file:/tmp/x", true),
            (b"file://localhost/tmp/x/", true),
            (b"file:///C:/dir/resources", true),
            (b"file:///tmp/%7B8-4-4%7D/r%C3%A9sources", true),
            (b"file:///tmp/with%25percent/and%23hash", true),
            (b"", true),
            (b"http://example.com/resources", false),
            (b"file://remote-host/x", false),
            (b"file:///bad%zzescape", false),
            (b"file:///nul%00byte", false),
            (b"relative/path", false),
            (b"file:", false),
            (b"%", false),
            (b"file:///trailing%", false),
            (b"file:///tmp/\xff\xfe", true),
        ] {
            let rec = Recorder::default();
            let c = instantiate_raw(
                Some(b"inst"),
                fmi2CoSimulation,
                Some(g),
                Some(uri),
                Some(&callbacks(&rec)),
            );
            let warned = rec
                .all()
                .iter()
                .any(|r| r.status == WARNING && r.message.contains("fmuResourceLocation"));
            let r = ensure(!c.is_null() && warned != understood, || {
                format!("understood {understood}: {:?}", rec.all())
            });
            if !c.is_null() {
                // SAFETY: live instance, freed once.
                unsafe { fmi2FreeInstance(c) };
            }
            m.case(
                F,
                format!(
                    "{} resource '{}'",
                    e.model_identifier,
                    String::from_utf8_lossy(uri)
                ),
                r,
            );
        }
        // callbacks: NULL struct, NULL logger, misaligned struct: instance works, logs nowhere
        let no_logger = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        let mut raw = vec![0u8; std::mem::size_of::<fmi2CallbackFunctions>() + 1];
        for (label, cb) in [
            ("NULL struct", null()),
            ("NULL logger", &no_logger as *const fmi2CallbackFunctions),
            (
                "misaligned struct",
                raw[1..].as_mut_ptr() as *const fmi2CallbackFunctions,
            ),
        ] {
            let name = CString::new("cb").unwrap();
            let gc = CString::new(g).unwrap();
            // SAFETY: valid strings; `cb` NULL or pointing to enough readable bytes.
            let c = unsafe {
                fmi2Instantiate(
                    name.as_ptr(),
                    fmi2CoSimulation,
                    gc.as_ptr(),
                    null(),
                    cb,
                    0,
                    1,
                )
            };
            let r = ensure(!c.is_null(), || "NULL".into()).and_then(|_| {
                // SAFETY: live instance.
                let s = unsafe {
                    [
                        fmi2DoStep(c, 0.0, 1.0, 0),
                        fmi2Reset(c),
                        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                        fmi2EnterInitializationMode(c),
                        fmi2ExitInitializationMode(c),
                    ]
                };
                // SAFETY: freed once.
                unsafe { fmi2FreeInstance(c) };
                ensure(s[0] == ERROR && s[1] == OK && s[4] <= WARNING, || {
                    format!("{s:?}")
                })
            });
            m.case(F, format!("{} callbacks {label}", e.model_identifier), r);
        }
        // wrong GUID without a logger: NULL, no crash
        let c = instantiate_raw(Some(b"x"), fmi2CoSimulation, Some(b"{nope}"), None, None);
        m.case(
            F,
            "wrong GUID, no callbacks",
            ensure(c.is_null(), || "not NULL".into()),
        );
        // the same instance name twice: independent instances
        let mut a = Fmu::named(e, "twin");
        let mut b = Fmu::named(e, "twin");
        a.init();
        b.init();
        a.step(a.h);
        b.free();
        m.case(
            F,
            format!("{} same name twice", e.model_identifier),
            a.usable(3),
        );
    }
    m.finish("fmi2Instantiate arguments");
}

// ===== class 7: FMU states that are not this instance's ===================================

#[test]
fn foreign_fmu_states_and_images() {
    let mut m = Matrix::default();
    let models = real_models();
    for (i, e) in models.iter().enumerate() {
        let other_model = &models[(i + 1) % models.len()];
        let mut fmu = Fmu::new(e);
        let mut twin = Fmu::new(e);
        let mut other = Fmu::new(other_model);
        twin.init();
        other.init();
        let twin_args = Args::valid(&mut twin);
        let other_args = Args::valid(&mut other);
        let mut fake = vec![0u64; 64];
        let fake_state = fake.as_mut_ptr() as fmi2FMUstate;
        // SAFETY: one byte into a live allocation.
        let misaligned = unsafe { (fake.as_mut_ptr() as *mut u8).add(1) } as fmi2FMUstate;
        for f in [
            "fmi2SetFMUstate",
            "fmi2GetFMUstate",
            "fmi2FreeFMUstate",
            "fmi2SerializedFMUstateSize",
            "fmi2SerializeFMUstate",
            "fmi2DeSerializeFMUstate",
        ] {
            for (label, state, needle) in [
                (
                    "of another model",
                    other_args.state,
                    if f == "fmi2FreeFMUstate" {
                        "another instance"
                    } else {
                        "another model"
                    },
                ),
                ("zeroed memory", fake_state, "not an FMU state of this FMU"),
                ("misaligned", misaligned, "not an FMU state of this FMU"),
                ("of another instance", twin_args.state, ""),
            ] {
                fmu.init();
                let mut a = Args::valid(&mut fmu);
                a.state = state;
                a.slot = state; // Get and DeSerialize overwrite the state given
                let mut s = match f {
                    "fmi2GetFMUstate" => {
                        // SAFETY: live instance; slot holds the pointer under test.
                        unsafe { fmi2GetFMUstate(fmu.c, &mut a.slot) }
                    }
                    "fmi2DeSerializeFMUstate" => {
                        // SAFETY: valid image of this model, slot under test.
                        unsafe {
                            fmi2DeSerializeFMUstate(
                                fmu.c,
                                a.image.as_ptr() as *const c_char,
                                a.size,
                                &mut a.slot,
                            )
                        }
                    }
                    _ => OK,
                };
                if !matches!(f, "fmi2GetFMUstate" | "fmi2DeSerializeFMUstate") {
                    if f == "fmi2SerializeFMUstate" && label == "of another model" {
                        a.image = vec![0; other_args.size];
                        a.size = other_args.size;
                    }
                    if f == "fmi2FreeFMUstate" {
                        // SAFETY: live instance; slot under test.
                        s = unsafe { fmi2FreeFMUstate(fmu.c, &mut a.slot) };
                    } else {
                        s = call(fmu.c, fmu.t, f, &mut a);
                    }
                }
                let r = if label == "of another instance" {
                    // other instances of the same model may use (not free) a state
                    if f == "fmi2FreeFMUstate" {
                        refused(&mut fmu, s, f, "created by another instance")
                    } else {
                        ensure(s == OK, || format!("{s:?} {:?}", fmu.rec.all()))
                            .and_then(|_| fmu.usable(2))
                    }
                } else {
                    refused(&mut fmu, s, f, needle)
                };
                m.case(f, format!("{} state {label}", e.model_identifier), r);
            }
        }
        assert!(
            fake.iter().all(|&w| w == 0),
            "nothing written into the fake state"
        );
        // images: another model's, truncated, extended, corrupted, empty
        fmu.init();
        let own = Args::valid(&mut fmu).image;
        let mut images: Vec<(String, Vec<u8>, &str)> = vec![
            (
                "of another model".into(),
                other_args.image.clone(),
                "another model",
            ),
            ("empty".into(), vec![], ""),
            (
                "one byte more".into(),
                [own.clone(), vec![0]].concat(),
                "length mismatch",
            ),
            ("junk".into(), vec![0xa5; own.len()], "bad magic"),
        ];
        for cut in [1, 8, 12, 16, 40, own.len() / 2, own.len() - 1] {
            images.push((format!("first {cut} bytes"), own[..cut].to_vec(), "refused"));
        }
        for at in [0, 9, 13, 20, own.len() / 2, own.len() - 1] {
            let mut bad = own.clone();
            bad[at] ^= 0x10;
            images.push((format!("byte {at} flipped"), bad, "refused"));
        }
        for (label, image, needle) in images {
            fmu.init();
            let mut slot: fmi2FMUstate = null_mut();
            fmu.rec.clear();
            // SAFETY: `image` holds image.len() bytes (a dangling non-NULL pointer for 0).
            let s = unsafe {
                fmi2DeSerializeFMUstate(
                    fmu.c,
                    image.as_ptr() as *const c_char,
                    image.len(),
                    &mut slot,
                )
            };
            let r = if image.is_empty() {
                refused(
                    &mut fmu,
                    s,
                    "fmi2DeSerializeFMUstate",
                    "refused a serialized state of 0 bytes",
                )
            } else {
                refused(&mut fmu, s, "fmi2DeSerializeFMUstate", needle)
            }
            .and_then(|_| ensure(slot.is_null(), || "a state was created".into()));
            m.case(
                "fmi2DeSerializeFMUstate",
                format!("{} image {label}", e.model_identifier),
                r,
            );
        }
        // SerializeFMUstate into a buffer smaller than the state (a larger one is
        // accepted: tests/c_boundary.rs)
        for delta in [-1i64, -8] {
            fmu.init();
            let mut a = Args::valid(&mut fmu);
            a.size = (a.size as i64 + delta) as usize;
            a.image.resize(a.size, 0);
            fmu.rec.clear();
            let s = call(fmu.c, fmu.t, "fmi2SerializeFMUstate", &mut a);
            m.case(
                "fmi2SerializeFMUstate",
                format!("{} size {delta:+}", e.model_identifier),
                refused(
                    &mut fmu,
                    s,
                    "fmi2SerializeFMUstate",
                    "is smaller than the serialized state",
                ),
            );
        }
    }
    m.finish("foreign FMU states and images");
}
