//! FMI 2.0: the fmi2Instantiate arguments of its own (fmuType, resource locations, the
//! callback struct; the GUID, instance names and twins: `instantiate.rs` of the crate).

use super::*;
use servo_fmu::test_support::matrix::Matrix;
use servo_fmu::test_support::{callbacks, Recorder};
use std::ffi::CString;
use std::ptr::{null, null_mut};

const F: &str = "fmi2Instantiate";

/// Instantiates with raw arguments; returns the component (or NULL).
pub fn raw(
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

/// Unknown fmuTypes (fmi2ModelExchange = 0 is served: tests/me_model_exchange.rs).
fn fmu_types(m: &mut Matrix, e: &'static ModelEntry) {
    let guid = e.guid();
    let g = guid.as_bytes();
    // fmuType
    // (fmi2ModelExchange = 0 is served: tests/me_model_exchange.rs)
    for ty in [2, -1, i32::MAX, i32::MIN] {
        let rec = Recorder::default();
        let c = raw(Some(b"inst"), ty, Some(g), None, Some(&callbacks(&rec)));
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
        let c = raw(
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

/// Callbacks: NULL struct, NULL logger, misaligned struct: the instance works, logs nowhere.
fn callback_structs(m: &mut Matrix, e: &'static ModelEntry) {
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
}

#[test]
fn fmu_types_resources_and_callbacks() {
    let mut m = Matrix::default();
    for e in real_models() {
        fmu_types(&mut m, e);
        resources(&mut m, e);
        callback_structs(&mut m, e);
    }
    m.finish_face(
        Fmu::VERSION,
        Fmu::CLASSES,
        "fmi2Instantiate: fmuType, resource locations, callbacks",
    );
}
