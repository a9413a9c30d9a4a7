//! The FMI 2.0 call adapter: one call of any exported function with [`Args`], split per
//! family (life cycle and status, values and derivatives, FMU states, Model Exchange).

use crate::face::StateArgs;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::test_support::fmu::*;
use std::ffi::c_char;
use std::ptr::{null, null_mut};

/// Arguments of one call; `null` names the pointer argument to pass as NULL.
pub struct Args {
    pub vr: Vec<u32>,
    pub nvr: usize,
    pub reals: Vec<f64>,
    pub ints: Vec<i32>,
    pub strs: Vec<fmi2String>,
    pub cats: Vec<fmi2String>,
    pub st: StateArgs,
    pub kind: fmi2StatusKind,
    pub h: f64,
    pub null: &'static str,
    /// Model Exchange: room for the continuous states and the event indicators.
    pub xs: Vec<f64>,
    pub zs: Vec<f64>,
}

impl Args {
    /// Valid arguments for `fmu` (a fresh FMU state of it, its image, one output VR).
    pub fn valid(fmu: &mut Fmu) -> Args {
        let out = fmu.outputs()[0];
        let mut state: fmi2FMUstate = null_mut();
        // SAFETY: live instance, writable slot.
        assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, OK);
        let mut size = 0;
        // SAFETY: live instance and state.
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(fmu.c, state, &mut size) },
            OK
        );
        let mut image = vec![0u8; size];
        // SAFETY: buffer of `size` bytes.
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(fmu.c, state, image.as_mut_ptr() as *mut c_char, size) },
            OK
        );
        Args {
            vr: vec![out],
            nvr: 1,
            reals: vec![0.0],
            ints: vec![0],
            strs: vec![c"".as_ptr()],
            cats: vec![c"logEvents".as_ptr()],
            st: StateArgs {
                state,
                slot: null_mut(),
                image,
                size,
            },
            kind: fmi2LastSuccessfulTime,
            h: fmu.h,
            null: "",
            xs: vec![0.0; fmu.desc.me.states.len()],
            zs: vec![0.0; fmu.desc.me.event_indicators.len()],
        }
    }
}

fn p<T>(nul: &str, name: &str, v: *const T) -> *const T {
    if nul == name {
        null()
    } else {
        v
    }
}
fn pm<T>(nul: &str, name: &str, v: *mut T) -> *mut T {
    if nul == name {
        null_mut()
    } else {
        v
    }
}

/// Calls exported function `f` on `c` at time `t` with `a`. FreeInstance returns OK (it is
/// void).
pub fn call(c: fmi2Component, t: f64, f: &str, a: &mut Args) -> fmi2Status {
    if f.contains("FMUstate") {
        fmu_states(c, f, a)
    } else if let Some(s) = values(c, f, a) {
        s
    } else if let Some(s) = life_cycle(c, t, f, a) {
        s
    } else {
        model_exchange(c, t, f, a)
    }
}

/// Get/Set, directional and input/output derivatives.
fn values(c: fmi2Component, f: &str, a: &mut Args) -> Option<fmi2Status> {
    let (n, nul) = (a.nvr, a.null);
    let vr = p(nul, "vr", a.vr.as_ptr());
    let (reals, ints, strs) = (
        a.reals.as_mut_ptr(),
        a.ints.as_mut_ptr(),
        a.strs.as_mut_ptr(),
    );
    // SAFETY: every non-NULL pointer points to live memory with room for `n` elements (the
    // Args vectors hold at least `nvr` elements; see the callers).
    let s = unsafe {
        match f {
            "fmi2GetReal" => fmi2GetReal(c, vr, n, pm(nul, "value", reals)),
            "fmi2GetInteger" => fmi2GetInteger(c, vr, n, pm(nul, "value", ints)),
            "fmi2GetBoolean" => fmi2GetBoolean(c, vr, n, pm(nul, "value", ints)),
            "fmi2GetString" => fmi2GetString(c, vr, n, pm(nul, "value", strs)),
            "fmi2SetReal" => fmi2SetReal(c, vr, n, p(nul, "value", reals)),
            "fmi2SetInteger" => fmi2SetInteger(c, vr, n, p(nul, "value", ints)),
            "fmi2SetBoolean" => fmi2SetBoolean(c, vr, n, p(nul, "value", ints)),
            "fmi2SetString" => fmi2SetString(c, vr, n, p(nul, "value", strs as *const _)),
            "fmi2GetDirectionalDerivative" => {
                fmi2GetDirectionalDerivative(c, vr, n, vr, n, reals, reals)
            }
            "fmi2SetRealInputDerivatives" => {
                fmi2SetRealInputDerivatives(c, vr, n, p(nul, "order", ints), p(nul, "value", reals))
            }
            "fmi2GetRealOutputDerivatives" => fmi2GetRealOutputDerivatives(
                c,
                vr,
                n,
                p(nul, "order", ints),
                pm(nul, "value", reals),
            ),
            _ => return None,
        }
    };
    Some(s)
}

/// The FMU-state functions.
fn fmu_states(c: fmi2Component, f: &str, a: &mut Args) -> fmi2Status {
    let nul = a.null;
    let st = &mut a.st;
    let mut size = 0usize;
    let image = st.image.as_mut_ptr() as *mut c_char;
    // SAFETY: the image holds `st.size` bytes; the states are live or under test (the
    // FMU checks them before use).
    unsafe {
        match f {
            "fmi2GetFMUstate" => fmi2GetFMUstate(c, pm(nul, "FMUstate", &mut st.slot)),
            "fmi2SetFMUstate" => fmi2SetFMUstate(c, pm(nul, "FMUstate", st.state)),
            "fmi2FreeFMUstate" => {
                st.slot = st.state;
                let s = fmi2FreeFMUstate(c, pm(nul, "FMUstate", &mut st.slot));
                if s == OK {
                    st.state = null_mut(); // freed
                }
                s
            }
            "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSize(
                c,
                pm(nul, "FMUstate", st.state),
                pm(nul, "size", &mut size),
            ),
            "fmi2SerializeFMUstate" => fmi2SerializeFMUstate(
                c,
                pm(nul, "FMUstate", st.state),
                pm(nul, "serializedState", image),
                st.size,
            ),
            "fmi2DeSerializeFMUstate" => fmi2DeSerializeFMUstate(
                c,
                p(nul, "serializedState", image as *const c_char),
                st.size,
                pm(nul, "FMUstate", &mut st.slot),
            ),
            other => panic!("no call for {other}"),
        }
    }
}

/// Life cycle, logging, stepping and the status functions.
fn life_cycle(c: fmi2Component, t: f64, f: &str, a: &mut Args) -> Option<fmi2Status> {
    let nul = a.null;
    let (mut st, mut r, mut i, mut sp) = (OK, 0.0, 0, null());
    // SAFETY: live instance or one under test; the out-values are local.
    let s = unsafe {
        match f {
            "fmi2SetDebugLogging" => {
                fmi2SetDebugLogging(c, 1, a.cats.len(), p(nul, "categories", a.cats.as_ptr()))
            }
            "fmi2FreeInstance" => {
                fmi2FreeInstance(c);
                OK
            }
            "fmi2SetupExperiment" => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => fmi2EnterInitializationMode(c),
            "fmi2ExitInitializationMode" => fmi2ExitInitializationMode(c),
            "fmi2Terminate" => fmi2Terminate(c),
            "fmi2Reset" => fmi2Reset(c),
            "fmi2DoStep" => fmi2DoStep(c, t, a.h, 0),
            "fmi2CancelStep" => fmi2CancelStep(c),
            "fmi2GetStatus" => fmi2GetStatus(c, a.kind, pm(nul, "value", &mut st)),
            "fmi2GetRealStatus" => fmi2GetRealStatus(c, a.kind, pm(nul, "value", &mut r)),
            "fmi2GetIntegerStatus" => fmi2GetIntegerStatus(c, a.kind, pm(nul, "value", &mut i)),
            "fmi2GetBooleanStatus" => fmi2GetBooleanStatus(c, a.kind, pm(nul, "value", &mut i)),
            "fmi2GetStringStatus" => fmi2GetStringStatus(c, a.kind, pm(nul, "value", &mut sp)),
            "fmi2GetTypesPlatform" => {
                assert!(!fmi2GetTypesPlatform().is_null() && !fmi2GetVersion().is_null());
                OK
            }
            _ => return None,
        }
    };
    Some(s)
}

/// The Model Exchange functions.
fn model_exchange(c: fmi2Component, t: f64, f: &str, a: &mut Args) -> fmi2Status {
    let nul = a.null;
    let (xs, nx) = (a.xs.as_mut_ptr(), a.xs.len());
    let (mut e, mut s) = (0, 0);
    let mut info = fmi2EventInfo::default();
    // SAFETY: the state and indicator buffers hold their counts; the out-values are local.
    unsafe {
        match f {
            "fmi2EnterEventMode" => fmi2EnterEventMode(c),
            "fmi2NewDiscreteStates" => fmi2NewDiscreteStates(c, pm(nul, "eventInfo", &mut info)),
            "fmi2EnterContinuousTimeMode" => fmi2EnterContinuousTimeMode(c),
            "fmi2CompletedIntegratorStep" => fmi2CompletedIntegratorStep(
                c,
                1,
                pm(nul, "enterEventMode", &mut e),
                pm(nul, "terminateSimulation", &mut s),
            ),
            "fmi2SetTime" => fmi2SetTime(c, t),
            "fmi2SetContinuousStates" => fmi2SetContinuousStates(c, p(nul, "x", xs), nx),
            "fmi2GetContinuousStates" => fmi2GetContinuousStates(c, pm(nul, "x", xs), nx),
            "fmi2GetDerivatives" => fmi2GetDerivatives(c, pm(nul, "derivatives", xs), nx),
            "fmi2GetNominalsOfContinuousStates" => {
                fmi2GetNominalsOfContinuousStates(c, pm(nul, "x_nominal", xs), nx)
            }
            "fmi2GetEventIndicators" => {
                fmi2GetEventIndicators(c, pm(nul, "eventIndicators", a.zs.as_mut_ptr()), a.zs.len())
            }
            other => panic!("no call for {other}"),
        }
    }
}
