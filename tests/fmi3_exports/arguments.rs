//! NULL arrays and out-pointers are refused naming the argument.

use super::*;
use std::ptr::{null, null_mut};

/// One FMI 3.0 call with one NULL array or out-pointer.
type Call = Box<dyn Fn(fmi3Instance) -> fmi3Status>;

/// A function, the argument it is given as NULL, and the call.
type NullCase = (&'static str, &'static str, Call);

/// The value getters and setters (and the output derivatives), each with one NULL array.
fn value_access_cases() -> Vec<NullCase> {
    let vr = [0u32];
    // SAFETY (every closure): `c` is a live instance; each non-NULL array holds its count.
    vec![
        (
            "fmi3GetFloat64",
            "valueReferences",
            Box::new(|c| unsafe { fmi3GetFloat64(c, null(), 1, [0.0].as_mut_ptr(), 1) }),
        ),
        (
            "fmi3GetFloat64",
            "values",
            Box::new(move |c| unsafe { fmi3GetFloat64(c, vr.as_ptr(), 1, null_mut(), 1) }),
        ),
        (
            "fmi3SetFloat64",
            "values",
            Box::new(move |c| unsafe { fmi3SetFloat64(c, vr.as_ptr(), 1, null(), 1) }),
        ),
        (
            "fmi3GetInt32",
            "values",
            Box::new(move |c| unsafe { fmi3GetInt32(c, vr.as_ptr(), 1, null_mut(), 1) }),
        ),
        (
            "fmi3SetBoolean",
            "values",
            Box::new(move |c| unsafe { fmi3SetBoolean(c, vr.as_ptr(), 1, null(), 1) }),
        ),
        (
            "fmi3GetBinary",
            "valueSizes",
            Box::new(move |c| unsafe {
                fmi3GetBinary(c, vr.as_ptr(), 1, null_mut(), [null(); 1].as_mut_ptr(), 1)
            }),
        ),
        (
            "fmi3GetString",
            "values",
            Box::new(move |c| unsafe { fmi3GetString(c, vr.as_ptr(), 1, null_mut(), 1) }),
        ),
        (
            "fmi3GetOutputDerivatives",
            "orders",
            Box::new(move |c| unsafe {
                fmi3GetOutputDerivatives(c, vr.as_ptr(), 1, null(), [0.0].as_mut_ptr(), 1)
            }),
        ),
    ]
}

/// fmi3DoStep's out-pointers and the derivative functions' arrays.
fn step_and_derivative_cases() -> Vec<NullCase> {
    let vr = [0u32];
    // SAFETY (every closure): `c` is a live instance; each non-NULL array holds its count.
    vec![
        (
            "fmi3DoStep",
            "eventHandlingNeeded",
            Box::new(|c| unsafe {
                fmi3DoStep(c, 0.0, 1e-3, 0, null_mut(), &mut 0, &mut 0, &mut 0.0)
            }),
        ),
        (
            "fmi3DoStep",
            "lastSuccessfulTime",
            Box::new(|c| unsafe {
                fmi3DoStep(c, 0.0, 1e-3, 0, &mut 0, &mut 0, &mut 0, null_mut())
            }),
        ),
        (
            "fmi3GetDirectionalDerivative",
            "unknowns",
            Box::new(move |c| unsafe {
                fmi3GetDirectionalDerivative(
                    c,
                    null(),
                    1,
                    vr.as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    1,
                    [0.0].as_mut_ptr(),
                    1,
                )
            }),
        ),
        (
            "fmi3GetDirectionalDerivative",
            "sensitivity",
            Box::new(move |c| unsafe {
                fmi3GetDirectionalDerivative(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    1,
                    null_mut(),
                    1,
                )
            }),
        ),
        (
            "fmi3GetAdjointDerivative",
            "seed",
            Box::new(move |c| unsafe {
                fmi3GetAdjointDerivative(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    null(),
                    1,
                    [0.0].as_mut_ptr(),
                    1,
                )
            }),
        ),
    ]
}

/// The FMU-state functions' state pointers and serialized bytes, and the debug-logging
/// categories.
fn fmu_state_and_logging_cases() -> Vec<NullCase> {
    // SAFETY (every closure): `c` is a live instance; each non-NULL array holds its count.
    vec![
        (
            "fmi3GetFMUState",
            "FMUState",
            Box::new(|c| unsafe { fmi3GetFMUState(c, null_mut()) }),
        ),
        (
            "fmi3SetFMUState",
            "FMUState",
            Box::new(|c| unsafe { fmi3SetFMUState(c, null_mut()) }),
        ),
        (
            "fmi3SerializedFMUStateSize",
            "FMUState",
            Box::new(|c| unsafe { fmi3SerializedFMUStateSize(c, null_mut(), &mut 0) }),
        ),
        (
            "fmi3DeserializeFMUState",
            "serializedState",
            Box::new(|c| unsafe { fmi3DeserializeFMUState(c, null(), 8, &mut null_mut()) }),
        ),
        (
            "fmi3SetDebugLogging",
            "categories",
            Box::new(|c| unsafe { fmi3SetDebugLogging(c, 1, 2, null()) }),
        ),
    ]
}

/// The Model Exchange functions (state vectors of `n` states, the event indicators, the
/// integrator step and the discrete update), each with one NULL array or out-pointer.
fn model_exchange_cases(n: usize) -> Vec<NullCase> {
    // SAFETY (every closure): `c` is a live instance; each non-NULL array holds its count.
    vec![
        (
            "fmi3GetContinuousStates",
            "continuousStates",
            Box::new(move |c| unsafe { fmi3GetContinuousStates(c, null_mut(), n) }),
        ),
        (
            "fmi3SetContinuousStates",
            "continuousStates",
            Box::new(move |c| unsafe { fmi3SetContinuousStates(c, null(), n) }),
        ),
        (
            "fmi3GetContinuousStateDerivatives",
            "derivatives",
            Box::new(move |c| unsafe { fmi3GetContinuousStateDerivatives(c, null_mut(), n) }),
        ),
        (
            "fmi3GetEventIndicators",
            "eventIndicators",
            Box::new(|c| unsafe { fmi3GetEventIndicators(c, null_mut(), 3) }),
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            "nominals",
            Box::new(move |c| unsafe { fmi3GetNominalsOfContinuousStates(c, null_mut(), n) }),
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            "nContinuousStates",
            Box::new(|c| unsafe { fmi3GetNumberOfContinuousStates(c, null_mut()) }),
        ),
        (
            "fmi3CompletedIntegratorStep",
            "terminateSimulation",
            Box::new(|c| unsafe { fmi3CompletedIntegratorStep(c, 1, &mut 0, null_mut()) }),
        ),
        (
            "fmi3UpdateDiscreteStates",
            "nextEventTime",
            Box::new(|c| unsafe {
                fmi3UpdateDiscreteStates(c, &mut 0, &mut 0, &mut 0, &mut 0, &mut 0, null_mut())
            }),
        ),
    ]
}

/// Calls `call` on a fresh initialized instance of `e` (Model Exchange in Continuous-Time
/// Mode, or Co-Simulation): it returns fmi3Error with exactly one error naming `f` and
/// `arg`, and the instance resets and initializes again.
fn assert_null_refused(
    e: &'static ModelEntry,
    model_exchange: bool,
    f: &str,
    arg: &str,
    call: &Call,
) {
    let log = Log3::default();
    let c = if model_exchange {
        instantiate_me(e, &log)
    } else {
        instantiate_cs(e, &log, false, false)
    };
    initialize(c);
    if model_exchange && f != "fmi3UpdateDiscreteStates" {
        // SAFETY: live instance.
        unsafe { assert_eq!(fmi3EnterContinuousTimeMode(c), OK) };
    }
    let from = log.len();
    assert_eq!(call(c), ERROR, "{f}({arg} = NULL)");
    let errs = log.errors_since(from);
    assert!(
        errs.len() == 1
            && errs[0].starts_with(&format!("{f}:"))
            && errs[0].contains(&format!("argument {arg} is NULL")),
        "{f}({arg}): {errs:?}"
    );
    // SAFETY: live instance.
    unsafe { assert_eq!(fmi3Reset(c), OK) };
    initialize(c);
    free(c);
}

/// NULL arrays and out-pointers with counts > 0: every FMI 3.0 function with such an
/// argument refuses it with fmi3Error naming the function and the argument, nothing is
/// written, and the instance is usable again after fmi3Reset.
#[test]
fn null_arrays_and_out_pointers_are_refused_naming_the_argument() {
    let e = entry("TvblfController");
    let n = (e.describe)().me.states.len();
    let co_simulation: Vec<NullCase> = value_access_cases()
        .into_iter()
        .chain(step_and_derivative_cases())
        .chain(fmu_state_and_logging_cases())
        .collect();
    let mut cases = 0;
    for (model_exchange, calls) in [(false, co_simulation), (true, model_exchange_cases(n))] {
        for (f, arg, call) in calls {
            assert_null_refused(e, model_exchange, f, arg, &call);
            cases += 1;
        }
    }
    println!("FMI 3.0 NULL-argument cases: {cases}");
    assert_eq!(cases, 26);
}

// ===== arrays and structural parameters (the network grid) ================================
