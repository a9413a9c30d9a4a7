//! The FMI 3.0 functions through the C ABI (the exported `fmi3*` symbols of the library):
//! lifecycle per interface, illegal calls, typed access and wrong sizes, time and the event
//! indicators as variables, FMU-state round trips, the exact Jacobians (directional and
//! adjoint), the early return of a step at a barrier crossing, and each FMI 3.0 instance
//! against its FMI 2.0 twin (bit-identical: the same core and model code).

mod arguments;
mod arrays;
mod calls;
mod twins;

use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi3::types::*;
use servo_fmu::fmi3::*;
use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_me, Log3};
use servo_fmu::test_support::{callbacks, guid_c, Instantiate, Recorder};
use servo_model::arrays::StateSegments;
use servo_model::dyn_model::TrailingVrs;
use servo_model::fmus::{FmuDescriptor, ModelEntry, MODELS};
use servo_model::variables::{Causality, VarType};

const OK: fmi3Status = fmi3Status::fmi3OK;
const ERROR: fmi3Status = fmi3Status::fmi3Error;

fn entry(model: &str) -> &'static ModelEntry {
    MODELS
        .iter()
        .find(|e| e.model_identifier == model)
        .expect("a model of the registry")
}

fn outputs(d: &FmuDescriptor) -> Vec<u32> {
    d.variables
        .iter()
        .filter(|v| v.var_type == VarType::Real && v.meta.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}

fn vr_of(d: &FmuDescriptor, name: &str) -> u32 {
    d.variables
        .iter()
        .find(|v| v.meta.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// EnterInitializationMode (start 0, no stop time) and ExitInitializationMode.
fn initialize(c: fmi3Instance) {
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi3ExitInitializationMode(c), OK);
    }
}

struct Step {
    status: fmi3Status,
    event: bool,
    terminate: bool,
    early: bool,
    last: f64,
}

fn do_step(c: fmi3Instance, t: f64, h: f64) -> Step {
    let (mut e, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
    // SAFETY: live instance; valid out-pointers.
    let status = unsafe { fmi3DoStep(c, t, h, 0, &mut e, &mut term, &mut early, &mut last) };
    assert!(e <= 1 && term <= 1 && early <= 1, "Booleans written as 0/1");
    Step {
        status,
        event: e == 1,
        terminate: term == 1,
        early: early == 1,
        last,
    }
}

fn get(c: fmi3Instance, vr: &[u32]) -> (fmi3Status, Vec<f64>) {
    let mut v = vec![f64::NAN; vr.len()];
    // SAFETY: live instance; both arrays hold vr.len() elements.
    let s = unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len()) };
    (s, v)
}

fn free(c: fmi3Instance) {
    // SAFETY: live instance, freed once.
    unsafe { fmi3FreeInstance(c) }
}
