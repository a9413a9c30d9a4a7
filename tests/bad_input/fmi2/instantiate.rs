//! FMI 2.0: fmi2Instantiate arguments (GUIDs, fmuType, instance names, resource
//! locations, callbacks, duplicate names).

use super::*;
use servo_fmu::test_support::matrix::Matrix;
use servo_fmu::test_support::{callbacks, Recorder};
use std::ffi::CString;
use std::ptr::{null, null_mut};

const F: &str = "fmi2Instantiate";

/// Instantiates with raw arguments; returns the component (or NULL).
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

/// Wrong GUIDs: NULL and a message.
fn guids(m: &mut Matrix, e: &'static ModelEntry) {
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
}

/// Unknown fmuTypes (fmi2ModelExchange = 0 is served: tests/me_model_exchange.rs).
fn fmu_types(m: &mut Matrix, e: &'static ModelEntry) {
    let guid = e.guid();
    let g = guid.as_bytes();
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
}

/// Instance names: NULL and empty refused, every other one kept as given.
fn names(m: &mut Matrix, e: &'static ModelEntry) {
    let guid = e.guid();
    let g = guid.as_bytes();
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
}

/// Resource locations: never fail Instantiate; what is not understood is a Warning.
fn resources(m: &mut Matrix, e: &'static ModelEntry) {
    let guid = e.guid();
    let g = guid.as_bytes();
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
}

/// Callbacks: NULL struct, NULL logger, misaligned struct (works, logs nowhere); no logger; the same name twice.
fn callbacks_and_twins(m: &mut Matrix, e: &'static ModelEntry) {
    let guid = e.guid();
    let g = guid.as_bytes();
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

#[test]
fn instantiate_arguments() {
    let mut m = Matrix::default();
    for e in real_models() {
        guids(&mut m, e);
        fmu_types(&mut m, e);
        names(&mut m, e);
        resources(&mut m, e);
        callbacks_and_twins(&mut m, e);
    }
    m.finish_face(Fmu::VERSION, Fmu::CLASSES, "fmi2Instantiate arguments");
}
