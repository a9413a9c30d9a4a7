//! fmi2Instantiate and its arguments: version and platform, GUID, fmuType, names, callbacks.

use super::*;

#[test]
fn version_and_platform() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
            "default"
        );
    }
}

#[test]
fn wrong_guid_returns_null_and_logs() {
    let rec = Recorder::default();
    let cb = callbacks(&rec);
    let name = CString::new("inst").unwrap();
    let guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let c = unsafe {
        Instantiate {
            registry: None,
            name: name.as_ptr(),
            guid: guid.as_ptr(),
            ..Instantiate::toy(&cb)
        }
        .call()
    };
    assert!(c.is_null());
    let r = rec.last();
    assert_eq!(r.status, ERROR);
    assert_eq!(r.category, "logStatusError");
    assert_eq!(r.instance, "inst");
    assert_eq!(
        r.env, &rec as *const Recorder as usize,
        "componentEnvironment passed through"
    );
    assert!(
        r.message
            .starts_with("fmi2Instantiate: wrong GUID '{00000000-0000-0000-0000-000000000000}'"),
        "{}",
        r.message
    );
    // NULL GUID
    let c = unsafe { fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, null(), null(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(rec.last().message.contains("fmuGUID is NULL"));
    // the real models are listed in the message
    for e in servo_model::fmus::MODELS {
        assert!(r.message.contains(e.model_identifier), "{}", r.message);
    }
    // regression (issue 15, defect 3): instantiate_with lists the models of the registry
    // it was given, not the built-in ones
    let c = unsafe {
        Instantiate {
            guid: guid.as_ptr(),
            ..Instantiate::toy(&cb)
        }
        .call()
    };
    assert!(c.is_null());
    let m = rec.last().message;
    assert!(
        m.contains(&format!("models here: ToyLag {}", TOY.guid())),
        "{m}"
    );
    for e in servo_model::fmus::MODELS {
        assert!(!m.contains(e.model_identifier), "{m}");
    }
}

#[test]
fn wrong_fmu_type_returns_null() {
    // fmi2ModelExchange (0) and fmi2CoSimulation (1) are served (tests/me_model_exchange.rs)
    for t in [7, -1, 2] {
        let rec = Recorder::default();
        let cb = callbacks(&rec);
        let name = CString::new("inst").unwrap();
        let guid = guid_c(&TOY);
        let c = unsafe {
            Instantiate {
                name: name.as_ptr(),
                guid: guid.as_ptr(),
                fmu_type: t,
                ..Instantiate::toy(&cb)
            }
            .call()
        };
        assert!(c.is_null());
        let m = rec.last().message;
        assert!(
            m.starts_with(&format!("fmi2Instantiate: fmuType = {t} ")),
            "{m}"
        );
        assert!(
            m.contains("fmi2ModelExchange = 0 and fmi2CoSimulation = 1"),
            "{m}"
        );
    }
}

#[test]
fn null_or_empty_instance_name_returns_null() {
    let empty = CString::new("").unwrap();
    for name in [null(), empty.as_ptr()] {
        let rec = Recorder::default();
        let cb = callbacks(&rec);
        let guid = guid_c(&TOY);
        let c = unsafe {
            Instantiate {
                name,
                guid: guid.as_ptr(),
                ..Instantiate::toy(&cb)
            }
            .call()
        };
        assert!(c.is_null());
        let r = rec.last();
        assert_eq!(r.instance, "?");
        assert!(
            r.message.contains("instanceName is NULL or empty"),
            "{}",
            r.message
        );
    }
}

#[test]
fn null_callbacks_or_null_logger_mean_no_logging() {
    let name = CString::new("quiet").unwrap();
    let guid = guid_c(&TOY);
    let no_logger = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    for functions in [null(), &no_logger as *const fmi2CallbackFunctions] {
        unsafe {
            let c = Instantiate {
                name: name.as_ptr(),
                guid: guid.as_ptr(),
                logging_on: true,
                ..Instantiate::toy(functions)
            }
            .call();
            assert!(!c.is_null());
            assert_eq!(
                fmi2DoStep(c, 0.0, 0.1, 0),
                ERROR,
                "illegal call, logged to nowhere"
            );
            assert_eq!(fmi2Reset(c), OK);
            fmi2FreeInstance(c);
            // failures without a logger do not crash either
            let bad = CString::new("{nope}").unwrap();
            let c = Instantiate {
                name: name.as_ptr(),
                guid: bad.as_ptr(),
                logging_on: true,
                ..Instantiate::toy(functions)
            }
            .call();
            assert!(c.is_null());
        }
    }
}

#[test]
fn callbacks_struct_is_copied() {
    let rec = Box::<Recorder>::default();
    let name = CString::new("copy").unwrap();
    let guid = guid_c(&TOY);
    let c = {
        let cb = Box::new(callbacks(&rec));
        let c = unsafe {
            Instantiate {
                name: name.as_ptr(),
                guid: guid.as_ptr(),
                ..Instantiate::toy(&*cb)
            }
            .call()
        };
        drop(cb); // the master may free its struct right away
        c
    };
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), ERROR);
        fmi2FreeInstance(c);
    }
    assert!(rec.contains("fmi2DoStep: illegal call in state Instantiated"));
}
