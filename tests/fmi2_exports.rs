//! The exported C functions, called in-process (the rlib exports them), with a recording
//! logger. Most tests use the toy model through `instantiate_with`; `real_models_*` iterate
//! over `servo_model::fmus::MODELS` through `fmi2Instantiate` itself.

mod common;

use common::*;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

const OK: fmi2Status = fmi2Status::fmi2OK;
const WARNING: fmi2Status = fmi2Status::fmi2Warning;
const DISCARD: fmi2Status = fmi2Status::fmi2Discard;
const ERROR: fmi2Status = fmi2Status::fmi2Error;

/// An instance of the toy model with a recording logger; freed on drop.
struct Toy {
    c: fmi2Component,
    rec: Box<Recorder>,
}

impl Toy {
    fn new(logging_on: bool) -> Toy {
        Toy::with_resource(logging_on, None)
    }
    fn with_resource(logging_on: bool, uri: Option<&str>) -> Toy {
        let rec = Box::<Recorder>::default();
        let cb = callbacks(&rec);
        let name = CString::new("toy1").unwrap();
        let guid = guid_c(&TOY);
        let uri = uri.map(|u| CString::new(u).unwrap());
        let c = unsafe {
            Instantiate {
                name: name.as_ptr(),
                guid: guid.as_ptr(),
                resource: uri.as_ref().map_or(null(), |u| u.as_ptr()),
                logging_on,
                ..Instantiate::toy(&cb)
            }
            .call()
        };
        assert!(!c.is_null(), "{:?}", rec.all());
        Toy { c, rec }
    }
    fn initialized() -> Toy {
        let t = Toy::new(false);
        unsafe {
            assert_eq!(fmi2SetupExperiment(t.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(t.c), OK);
            assert_eq!(fmi2ExitInitializationMode(t.c), OK);
        }
        t
    }
    fn get_real(&self, r: u32) -> f64 {
        let mut v = [f64::NAN];
        assert!(unsafe { fmi2GetReal(self.c, [r].as_ptr(), 1, v.as_mut_ptr()) } <= WARNING);
        v[0]
    }
    fn last(&self) -> String {
        self.rec.last().message
    }
}

impl Drop for Toy {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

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

#[test]
fn null_component_is_an_error_everywhere() {
    let c: fmi2Component = null_mut();
    let vr = [0u32];
    let mut r = [0.0];
    let mut i = [0];
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let mut st = OK;
    let mut b = 0;
    let mut sp: fmi2String = null();
    unsafe {
        fmi2FreeInstance(c);
        assert_eq!(fmi2SetDebugLogging(c, 1, 0, null()), ERROR);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!(fmi2EnterInitializationMode(c), ERROR);
        assert_eq!(fmi2ExitInitializationMode(c), ERROR);
        assert_eq!(fmi2Terminate(c), ERROR);
        assert_eq!(fmi2Reset(c), ERROR);
        assert_eq!(fmi2GetReal(c, vr.as_ptr(), 1, r.as_mut_ptr()), ERROR);
        assert_eq!(fmi2GetInteger(c, vr.as_ptr(), 1, i.as_mut_ptr()), ERROR);
        assert_eq!(fmi2GetBoolean(c, vr.as_ptr(), 1, i.as_mut_ptr()), ERROR);
        assert_eq!(fmi2GetString(c, vr.as_ptr(), 1, &mut sp), ERROR);
        assert_eq!(fmi2SetReal(c, vr.as_ptr(), 1, r.as_ptr()), ERROR);
        assert_eq!(fmi2SetInteger(c, vr.as_ptr(), 1, i.as_ptr()), ERROR);
        assert_eq!(fmi2SetBoolean(c, vr.as_ptr(), 1, i.as_ptr()), ERROR);
        assert_eq!(fmi2SetString(c, vr.as_ptr(), 1, &sp), ERROR);
        assert_eq!(fmi2GetFMUstate(c, &mut s), ERROR);
        assert_eq!(fmi2SetFMUstate(c, s), ERROR);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), ERROR);
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), ERROR);
        assert_eq!(fmi2SerializeFMUstate(c, s, null_mut(), 0), ERROR);
        assert_eq!(fmi2DeSerializeFMUstate(c, null(), 0, &mut s), ERROR);
        assert_eq!(
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            ERROR
        );
        assert_eq!(
            fmi2SetRealInputDerivatives(c, null(), 0, null(), null()),
            ERROR
        );
        assert_eq!(
            fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()),
            ERROR
        );
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), ERROR);
        assert_eq!(fmi2CancelStep(c), ERROR);
        assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut st), ERROR);
        assert_eq!(
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut r[0]),
            ERROR
        );
        assert_eq!(fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut i[0]), ERROR);
        assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut b), ERROR);
        assert_eq!(fmi2GetStringStatus(c, fmi2PendingStatus, &mut sp), ERROR);
    }
}

#[test]
fn a_pointer_that_is_not_an_instance_is_refused() {
    // valid memory that does not carry the instance cookie
    let mut fake = [0u64; 64];
    let c = fake.as_mut_ptr() as fmi2Component;
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), ERROR);
        assert_eq!(fmi2Reset(c), ERROR);
        fmi2FreeInstance(c);
    }
    assert!(fake.iter().all(|&w| w == 0), "nothing written");
}

#[test]
fn nvr_zero_is_ok_and_null_arrays_are_errors() {
    unsafe {
        let t = Toy::initialized();
        assert_eq!(fmi2GetReal(t.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetInteger(t.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetBoolean(t.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2GetString(t.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2SetReal(t.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetInteger(t.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetBoolean(t.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetString(t.c, null(), 0, null()), OK);
        assert_eq!(fmi2SetDebugLogging(t.c, 1, 0, null()), OK);

        let vr = [vr::U];
        let mut out = [0.0];
        type Call = Box<dyn Fn(fmi2Component) -> fmi2Status>;
        let cases: Vec<(&str, Call)> = vec![
            (
                "fmi2GetReal: argument vr is NULL but nvr = 1",
                Box::new(|c| fmi2GetReal(c, null(), 1, [0.0].as_mut_ptr())),
            ),
            (
                "fmi2GetReal: argument value is NULL but nvr = 1",
                Box::new(move |c| fmi2GetReal(c, vr.as_ptr(), 1, null_mut())),
            ),
            (
                "fmi2GetInteger: argument value is NULL",
                Box::new(move |c| fmi2GetInteger(c, vr.as_ptr(), 1, null_mut())),
            ),
            (
                "fmi2GetBoolean: argument vr is NULL",
                Box::new(|c| fmi2GetBoolean(c, null(), 2, [0; 2].as_mut_ptr())),
            ),
            (
                "fmi2GetString: argument value is NULL",
                Box::new(move |c| fmi2GetString(c, vr.as_ptr(), 1, null_mut())),
            ),
            (
                "fmi2SetReal: argument value is NULL but nvr = 1",
                Box::new(move |c| fmi2SetReal(c, vr.as_ptr(), 1, null())),
            ),
            (
                "fmi2SetInteger: argument vr is NULL",
                Box::new(|c| fmi2SetInteger(c, null(), 1, [0].as_ptr())),
            ),
            (
                "fmi2SetBoolean: argument value is NULL",
                Box::new(move |c| fmi2SetBoolean(c, vr.as_ptr(), 1, null())),
            ),
            (
                "fmi2SetString: argument vr is NULL",
                Box::new(|c| fmi2SetString(c, null(), 1, [null()].as_ptr())),
            ),
            (
                "fmi2SetDebugLogging: argument categories is NULL but nCategories = 2",
                Box::new(|c| fmi2SetDebugLogging(c, 1, 2, null())),
            ),
            (
                "fmi2GetFMUstate: argument FMUstate is NULL",
                Box::new(|c| fmi2GetFMUstate(c, null_mut())),
            ),
            (
                "fmi2SetFMUstate: argument FMUstate is NULL",
                Box::new(|c| fmi2SetFMUstate(c, null_mut())),
            ),
            (
                "fmi2FreeFMUstate: argument FMUstate is NULL",
                Box::new(|c| fmi2FreeFMUstate(c, null_mut())),
            ),
            (
                "fmi2SerializedFMUstateSize: argument FMUstate is NULL",
                Box::new(|c| fmi2SerializedFMUstateSize(c, null_mut(), &mut 0)),
            ),
            (
                "fmi2DeSerializeFMUstate: argument serializedState is NULL but size = 4",
                Box::new(|c| fmi2DeSerializeFMUstate(c, null(), 4, &mut null_mut())),
            ),
            (
                "fmi2GetRealStatus: argument value is NULL",
                Box::new(|c| fmi2GetRealStatus(c, fmi2LastSuccessfulTime, null_mut())),
            ),
            (
                "fmi2GetBooleanStatus: argument value is NULL",
                Box::new(|c| fmi2GetBooleanStatus(c, fmi2Terminated, null_mut())),
            ),
            (
                "fmi2GetStatus: argument value is NULL",
                Box::new(|c| fmi2GetStatus(c, fmi2DoStepStatus, null_mut())),
            ),
        ];
        for (needle, call) in cases {
            let t = Toy::initialized();
            assert_eq!(call(t.c), ERROR, "{needle}");
            assert!(
                t.last().starts_with(needle),
                "expected '{needle}', got '{}'",
                t.last()
            );
            // an Error moves the instance to the Error state
            assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), ERROR);
            assert!(
                t.last().contains("illegal call in state Error"),
                "{}",
                t.last()
            );
        }
        // misaligned arrays are refused, not dereferenced
        let t = Toy::initialized();
        let raw = [0u8; 16];
        let mis = raw.as_ptr().add(1) as *mut f64;
        assert_eq!(fmi2GetReal(t.c, vr.as_ptr(), 1, mis), ERROR);
        assert!(t.last().contains("misaligned"));
        let _ = &mut out;
    }
}

#[test]
fn illegal_call_sequences() {
    unsafe {
        let t = Toy::new(false);
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), ERROR);
        assert_eq!(t.last(), "fmi2DoStep: illegal call in state Instantiated");
        let t = Toy::new(false);
        assert_eq!(fmi2ExitInitializationMode(t.c), ERROR);
        assert_eq!(
            t.last(),
            "fmi2ExitInitializationMode: illegal call in state Instantiated"
        );
        let t = Toy::new(false);
        fmi2EnterInitializationMode(t.c);
        assert_eq!(fmi2SetupExperiment(t.c, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!(
            t.last(),
            "fmi2SetupExperiment: illegal call in state InitializationMode"
        );
        let t = Toy::new(false);
        let mut v = [0.0];
        assert_eq!(fmi2GetReal(t.c, [vr::Y].as_ptr(), 1, v.as_mut_ptr()), ERROR);
        assert_eq!(t.last(), "fmi2GetReal: illegal call in state Instantiated");
        let t = Toy::initialized();
        fmi2Terminate(t.c);
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), ERROR);
        assert_eq!(t.last(), "fmi2DoStep: illegal call in state Terminated");
        assert_eq!(fmi2Terminate(t.c), ERROR);
        // Error state: Reset works
        assert_eq!(fmi2Reset(t.c), OK);
        assert_eq!(fmi2EnterInitializationMode(t.c), OK);
        // unsupported capabilities
        let t = Toy::initialized();
        assert_eq!(
            fmi2GetDirectionalDerivative(t.c, null(), 0, null(), 0, null(), null_mut()),
            ERROR
        );
        assert!(
            t.last()
                .starts_with("fmi2GetDirectionalDerivative: not supported"),
            "{}",
            t.last()
        );
        let t = Toy::initialized();
        assert_eq!(fmi2CancelStep(t.c), ERROR);
        assert!(t.last().starts_with("fmi2CancelStep: not supported"));
        // the derivative functions (the toy has both): nvr = 0 with NULL arrays is fine,
        // values go through, a bad order is an error naming it
        let t = Toy::initialized();
        assert_eq!(
            fmi2SetRealInputDerivatives(t.c, null(), 0, null(), null()),
            OK
        );
        assert_eq!(
            fmi2GetRealOutputDerivatives(t.c, null(), 0, null(), null_mut()),
            OK
        );
        assert_eq!(fmi2SetReal(t.c, [vr::U].as_ptr(), 1, [0.25].as_ptr()), OK);
        let mut d = [f64::NAN];
        assert_eq!(
            fmi2GetRealOutputDerivatives(t.c, [vr::Y].as_ptr(), 1, [1].as_ptr(), d.as_mut_ptr()),
            OK
        );
        // y' = (K u - y)/T with K = 2, T = 0.5, y = 0
        assert_eq!(d[0], 1.0);
        assert_eq!(
            fmi2SetRealInputDerivatives(t.c, [vr::U].as_ptr(), 1, [1].as_ptr(), [2.0].as_ptr()),
            OK
        );
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), OK);
        let mut u = [f64::NAN];
        assert_eq!(fmi2GetReal(t.c, [vr::U].as_ptr(), 1, u.as_mut_ptr()), OK);
        assert_eq!(u[0], 0.25 + 0.1 * 2.0);
        assert_eq!(
            fmi2GetRealOutputDerivatives(t.c, [vr::Y].as_ptr(), 1, [2].as_ptr(), d.as_mut_ptr()),
            ERROR
        );
        assert!(
            t.last().starts_with(
                "fmi2GetRealOutputDerivatives: order[0] = 2 for vr[0] = 1 (y) is not available"
            ),
            "{}",
            t.last()
        );
    }
}

#[test]
fn lifecycle_discard_and_status_like_fmpy() {
    unsafe {
        let t = Toy::with_resource(true, Some("file:///tmp/my%20fmu/%7Bguid%7D/resources"));
        assert!(
            t.rec.contains("resources: /tmp/my fmu/{guid}/resources"),
            "{:?}",
            t.rec.all()
        );
        assert_eq!(fmi2SetupExperiment(t.c, 0, 0.0, 0.0, 1, 100.0), OK);
        // start values settable while instantiated
        let vrs = [vr::Y_MAX, vr::T_CONST];
        assert_eq!(fmi2SetReal(t.c, vrs.as_ptr(), 2, [0.5, 1.0].as_ptr()), OK);
        assert_eq!(
            fmi2SetBoolean(t.c, [vr::ENABLED].as_ptr(), 1, [1].as_ptr()),
            OK
        );
        assert_eq!(fmi2EnterInitializationMode(t.c), OK);
        assert_eq!(fmi2SetReal(t.c, [vr::U].as_ptr(), 1, [1.0].as_ptr()), OK);
        assert_eq!(fmi2ExitInitializationMode(t.c), OK);
        let mut b = [7];
        assert_eq!(
            fmi2GetBoolean(t.c, [vr::HIGH].as_ptr(), 1, b.as_mut_ptr()),
            OK
        );
        assert_eq!(b[0], 0);
        let mut steps = [-1];
        // fmpy's loop
        let h = 0.1;
        let mut time = 0.0;
        let mut n = 0;
        loop {
            let s = fmi2DoStep(t.c, time, h, 1);
            if s == DISCARD {
                let mut terminated = 0;
                assert_eq!(
                    fmi2GetBooleanStatus(t.c, fmi2Terminated, &mut terminated),
                    OK
                );
                assert_eq!(terminated, fmi2True);
                assert_eq!(
                    fmi2GetRealStatus(t.c, fmi2LastSuccessfulTime, &mut time),
                    OK
                );
                break;
            }
            assert_eq!(s, OK, "{}", t.last());
            n += 1;
            time = n as f64 * h;
            assert!(n < 100);
        }
        assert!(time > n as f64 * h && time < (n + 1) as f64 * h, "{time}");
        let r = t.rec.last();
        assert_eq!(r.status, DISCARD);
        assert_eq!(r.category, "logStatusDiscard");
        assert!(r.message.contains("barrier crossed"), "{}", r.message);
        let mut st = OK;
        assert_eq!(fmi2GetStatus(t.c, fmi2DoStepStatus, &mut st), DISCARD);
        assert_eq!(
            fmi2GetInteger(t.c, [vr::STEPS].as_ptr(), 1, steps.as_mut_ptr()),
            OK
        );
        assert!(steps[0] > 0);
        assert_eq!(fmi2Terminate(t.c), OK);
        assert!(t.get_real(vr::Y) <= 0.5);
    }
}

#[test]
fn percent_and_hash_are_escaped_in_messages() {
    let t = Toy::with_resource(false, Some("file:///tmp/100%zz#frag"));
    let r = t.rec.all();
    let w = r
        .iter()
        .find(|r| r.status == WARNING)
        .expect("a warning about the URI");
    assert!(
        w.message.contains("'file:///tmp/100%%zz##frag'"),
        "{}",
        w.message
    );
    assert!(w.message.contains("bad percent escape"), "{}", w.message);
    assert_eq!(w.category, "logStatusWarning");
}

#[test]
fn set_debug_logging_through_c() {
    unsafe {
        let t = Toy::new(false);
        let a = CString::new("logEvents").unwrap();
        let b = CString::new("logBogus").unwrap();
        let cats = [a.as_ptr(), b.as_ptr(), null()];
        assert_eq!(fmi2SetDebugLogging(t.c, 1, 3, cats.as_ptr()), WARNING);
        assert!(t
            .rec
            .contains("unknown log category categories[1] = 'logBogus' ignored"));
        assert!(t.rec.contains("categories[2] is NULL"));
        t.rec.clear();
        assert_eq!(fmi2EnterInitializationMode(t.c), OK);
        let r = t.rec.last();
        assert_eq!(r.category, "logEvents");
        assert_eq!(r.status, OK);
    }
}

#[test]
fn bad_values_through_c() {
    unsafe {
        let t = Toy::initialized();
        let vrs = [vr::K, vr::U];
        assert_eq!(
            fmi2SetReal(t.c, vrs.as_ptr(), 2, [3.0, f64::NAN].as_ptr()),
            ERROR
        );
        assert!(
            t.last().starts_with("fmi2SetReal: u (vr 0) = NaN"),
            "{}",
            t.last()
        );
        assert_eq!(t.get_real(vr::K), 2.0, "nothing changed");
        let t = Toy::initialized();
        assert_eq!(
            fmi2SetReal(t.c, [vr::T_CONST].as_ptr(), 1, [1.0].as_ptr()),
            ERROR
        );
        assert!(t.last().contains("T (vr 3") && t.last().contains("state StepComplete"));
        let t = Toy::initialized();
        assert_eq!(fmi2SetReal(t.c, [vr::Y].as_ptr(), 1, [1.0].as_ptr()), ERROR);
        let t = Toy::initialized();
        assert_eq!(fmi2SetReal(t.c, [1000].as_ptr(), 1, [1.0].as_ptr()), ERROR);
        assert!(t.last().contains("unknown value reference vr[0] = 1000"));
        let t = Toy::initialized();
        let mut s: fmi2String = null();
        assert_eq!(fmi2GetString(t.c, [0].as_ptr(), 1, &mut s), ERROR);
        assert!(t.last().contains("unknown value reference"), "{}", t.last());
    }
}

#[test]
fn panics_never_cross_the_abi() {
    unsafe {
        let t = Toy::initialized();
        assert_eq!(fmi2DoStep(t.c, 0.0, PANIC_STEP, 0), ERROR);
        let m = t.last();
        assert!(
            m.starts_with("fmi2DoStep: internal error (panic: toy model asked to panic)"),
            "{m}"
        );
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), ERROR, "state Error");
        assert_eq!(fmi2Reset(t.c), OK);
        assert_eq!(fmi2EnterInitializationMode(t.c), OK);
        assert_eq!(fmi2ExitInitializationMode(t.c), OK);
        assert_eq!(fmi2DoStep(t.c, 0.0, 0.1, 0), OK);
    }
}

fn run(c: fmi2Component, t0: f64, n: usize) -> Vec<u64> {
    let h = 0.01;
    let mut out = Vec::new();
    for k in 0..n {
        let t = t0 + k as f64 * h;
        let u = [(2.0 * t).cos()];
        unsafe {
            assert_eq!(fmi2SetReal(c, [vr::U].as_ptr(), 1, u.as_ptr()), OK);
            assert!(fmi2DoStep(c, t, h, 0) <= WARNING);
            let mut v = [0.0; 2];
            assert_eq!(
                fmi2GetReal(c, [vr::Y, vr::E].as_ptr(), 2, v.as_mut_ptr()),
                OK
            );
            out.extend(v.iter().map(|x| x.to_bits()));
        }
    }
    out
}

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
