//! The exported C functions, called in-process (the rlib exports them), with a recording
//! logger. Most tests use the toy model through `instantiate_with`; `real_models_*` iterate
//! over `servo_model::fmus::MODELS` through `fmi2Instantiate` itself.

mod arguments;
mod calls;
mod instantiate;
mod states;

#[path = "../common/mod.rs"]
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
