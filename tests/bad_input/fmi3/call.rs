//! The FMI 3.0 call adapter: one call of any exported function that takes an instance with
//! [`Args`], split per family (typed values, the other value functions, FMU states, life
//! cycle and stepping, Model Exchange).

use crate::face::StateArgs;
use servo_fmu::fmi3::types::*;
use servo_fmu::fmi3::*;
use std::ffi::c_int;
use std::ptr::{null, null_mut};

/// The communication step of the matrix.
pub const H: f64 = 1e-3;

/// Arguments of one call: `nvr` value references of `vr` (and as many values), the FMU
/// state and image, the time; `null` names the pointer argument to pass as NULL ("*":
/// every array).
pub struct Args {
    pub vr: Vec<u32>,
    pub nvr: usize,
    pub null: &'static str,
    pub st: StateArgs,
    pub t: f64,
    /// In Continuous-Time Mode: fmi3SetContinuousStates sets the current states.
    pub ctm: bool,
    pub nx: usize,
    pub nz: usize,
}

fn p<T>(a: &Args, name: &str, v: *const T) -> *const T {
    if a.null == name || a.null == "*" {
        null()
    } else {
        v
    }
}
fn pm<T>(a: &Args, name: &str, v: *mut T) -> *mut T {
    p(a, name, v) as *mut T
}

/// Calls `f` on `c` with `a` (`c` may be no instance at all).
pub fn call(c: fmi3Instance, f: &str, a: &mut Args) -> fmi3Status {
    if let Some(s) = typed(c, f, a) {
        s
    } else if f.contains("FMUState") {
        fmu_states(c, f, a)
    } else if let Some(s) = other_values(c, f, a) {
        s
    } else if let Some(s) = life_cycle(c, f, a) {
        s
    } else {
        model_exchange(c, f, a)
    }
}

/// fmi3Get{VariableType} and fmi3Set{VariableType} of the numeric types, Boolean and
/// String.
fn typed(c: fmi3Instance, f: &str, a: &Args) -> Option<fmi3Status> {
    let n = a.nvr;
    let vr = p(a, "valueReferences", a.vr.as_ptr());
    macro_rules! typed {
        ($($get:ident $set:ident $t:ty = $zero:expr),*) => {$(
            if f == stringify!($get) {
                let mut v: Vec<$t> = vec![$zero; n];
                // SAFETY: the arrays hold `n` elements (or are NULL under test).
                return Some(unsafe { $get(c, vr, n, pm(a, "values", v.as_mut_ptr()), n) });
            }
            if f == stringify!($set) {
                let v: Vec<$t> = vec![$zero; n];
                // SAFETY: as above.
                return Some(unsafe { $set(c, vr, n, p(a, "values", v.as_ptr()), n) });
            }
        )*};
    }
    typed!(
        fmi3GetFloat32 fmi3SetFloat32 f32 = 0.0, fmi3GetFloat64 fmi3SetFloat64 f64 = 0.0,
        fmi3GetInt8 fmi3SetInt8 i8 = 0, fmi3GetUInt8 fmi3SetUInt8 u8 = 0,
        fmi3GetInt16 fmi3SetInt16 i16 = 0, fmi3GetUInt16 fmi3SetUInt16 u16 = 0,
        fmi3GetInt32 fmi3SetInt32 i32 = 0, fmi3GetUInt32 fmi3SetUInt32 u32 = 0,
        fmi3GetInt64 fmi3SetInt64 i64 = 0, fmi3GetUInt64 fmi3SetUInt64 u64 = 0,
        fmi3GetBoolean fmi3SetBoolean u8 = 0, fmi3GetString fmi3SetString fmi3String = c"".as_ptr()
    );
    None
}

/// Binary, clocks, intervals and shifts, dependencies, derivatives.
fn other_values(c: fmi3Instance, f: &str, a: &Args) -> Option<fmi3Status> {
    let n = a.nvr;
    let vr = p(a, "valueReferences", a.vr.as_ptr());
    let (mut sizes, mut bins) = (vec![0usize; n], vec![null::<u8>(); n]);
    let (mut flags, mut reals) = (vec![0u8; n], vec![0.0f64; n]);
    let (mut u1, mut u2, mut q) = (vec![0u64; n], vec![0u64; n], vec![0 as c_int; n]);
    let (sz, bn) = (pm(a, "valueSizes", sizes.as_mut_ptr()), bins.as_mut_ptr());
    let (fl, re) = (pm(a, "values", flags.as_mut_ptr()), reals.as_mut_ptr());
    let (u1, u2, q) = (u1.as_mut_ptr(), u2.as_mut_ptr(), q.as_mut_ptr());
    let mut count = 0usize;
    // SAFETY: every array holds `n` elements (or is NULL under test).
    let s = unsafe {
        match f {
            "fmi3GetBinary" => fmi3GetBinary(c, vr, n, sz, pm(a, "values", bn), n),
            "fmi3SetBinary" => fmi3SetBinary(c, vr, n, sz, p(a, "values", bn as _), n),
            "fmi3GetClock" => fmi3GetClock(c, vr, n, fl),
            "fmi3SetClock" => fmi3SetClock(c, vr, n, fl),
            "fmi3GetIntervalDecimal" => fmi3GetIntervalDecimal(c, vr, n, re, q),
            "fmi3GetIntervalFraction" => fmi3GetIntervalFraction(c, vr, n, u1, u2, q),
            "fmi3GetShiftDecimal" => fmi3GetShiftDecimal(c, vr, n, re),
            "fmi3GetShiftFraction" => fmi3GetShiftFraction(c, vr, n, u1, u2),
            "fmi3SetIntervalDecimal" => fmi3SetIntervalDecimal(c, vr, n, re),
            "fmi3SetIntervalFraction" => fmi3SetIntervalFraction(c, vr, n, u1, u2),
            "fmi3SetShiftDecimal" => fmi3SetShiftDecimal(c, vr, n, re),
            "fmi3SetShiftFraction" => fmi3SetShiftFraction(c, vr, n, u1, u2),
            "fmi3GetNumberOfVariableDependencies" => {
                fmi3GetNumberOfVariableDependencies(c, 0, &mut count)
            }
            "fmi3GetVariableDependencies" => {
                let (mut e, mut i, mut k, mut d) = ([0usize; 0], [0u32; 0], [0usize; 0], [0; 0]);
                let (e, i, k, d) = (
                    e.as_mut_ptr(),
                    i.as_mut_ptr(),
                    k.as_mut_ptr(),
                    d.as_mut_ptr(),
                );
                fmi3GetVariableDependencies(c, 0, e, i, k, d, 0)
            }
            "fmi3GetDirectionalDerivative" => {
                fmi3GetDirectionalDerivative(c, vr, n, vr, n, re, n, re, n)
            }
            "fmi3GetAdjointDerivative" => fmi3GetAdjointDerivative(c, vr, n, vr, n, re, n, re, n),
            "fmi3GetOutputDerivatives" => {
                let orders = vec![1i32; n];
                let o = p(a, "orders", orders.as_ptr());
                fmi3GetOutputDerivatives(c, vr, n, o, pm(a, "values", re), n)
            }
            _ => return None,
        }
    };
    Some(s)
}

/// The FMU-state functions.
fn fmu_states(c: fmi3Instance, f: &str, a: &mut Args) -> fmi3Status {
    let nul = |name: &str| a.null == name || a.null == "*";
    let (n_state, n_size, n_image) = (nul("FMUState"), nul("size"), nul("serializedState"));
    let st = &mut a.st;
    let mut size = 0usize;
    let or_null = |is_null: bool, v: *mut std::ffi::c_void| if is_null { null_mut() } else { v };
    let state = or_null(n_state, st.state);
    let image = if n_image {
        null_mut()
    } else {
        st.image.as_mut_ptr()
    };
    // SAFETY: the image holds `st.size` bytes; the states are live or under test (the FMU
    // checks them before use).
    unsafe {
        let slot: *mut fmi3FMUState = if n_state { null_mut() } else { &mut st.slot };
        match f {
            "fmi3GetFMUState" => fmi3GetFMUState(c, slot),
            "fmi3SetFMUState" => fmi3SetFMUState(c, state),
            "fmi3FreeFMUState" => {
                st.slot = st.state;
                let s = fmi3FreeFMUState(c, slot);
                if s == fmi3Status::fmi3OK {
                    st.state = null_mut(); // freed
                }
                s
            }
            "fmi3SerializedFMUStateSize" => {
                let size = if n_size { null_mut() } else { &mut size };
                fmi3SerializedFMUStateSize(c, state, size)
            }
            "fmi3SerializeFMUState" => fmi3SerializeFMUState(c, state, image, st.size),
            "fmi3DeserializeFMUState" => fmi3DeserializeFMUState(c, image, st.size, slot),
            other => panic!("{other}: no call"),
        }
    }
}

/// Life cycle, logging, modes and stepping.
fn life_cycle(c: fmi3Instance, f: &str, a: &mut Args) -> Option<fmi3Status> {
    let (mut b1, mut b2, mut b3, mut l) = (0u8, 0u8, 0u8, 0.0);
    let cats = [c"logEvents".as_ptr()];
    let ncats = if a.nvr == 0 { 0 } else { 1 };
    // SAFETY: live instance or one under test; the out-values are local.
    let s = unsafe {
        match f {
            "fmi3SetDebugLogging" => {
                fmi3SetDebugLogging(c, 1, ncats, p(a, "categories", cats.as_ptr()))
            }
            "fmi3FreeInstance" => {
                fmi3FreeInstance(c);
                fmi3Status::fmi3OK
            }
            "fmi3EnterInitializationMode" => fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi3ExitInitializationMode" => fmi3ExitInitializationMode(c),
            "fmi3EnterEventMode" => fmi3EnterEventMode(c),
            "fmi3Terminate" => fmi3Terminate(c),
            "fmi3Reset" => fmi3Reset(c),
            "fmi3EnterStepMode" => fmi3EnterStepMode(c),
            "fmi3EnterConfigurationMode" => fmi3EnterConfigurationMode(c),
            "fmi3ExitConfigurationMode" => fmi3ExitConfigurationMode(c),
            "fmi3EvaluateDiscreteStates" => fmi3EvaluateDiscreteStates(c),
            "fmi3DoStep" => fmi3DoStep(
                c,
                a.t,
                H,
                0,
                pm(a, "eventHandlingNeeded", &mut b1),
                pm(a, "terminateSimulation", &mut b2),
                pm(a, "earlyReturn", &mut b3),
                pm(a, "lastSuccessfulTime", &mut l),
            ),
            "fmi3ActivateModelPartition" => fmi3ActivateModelPartition(c, 0, 0.0),
            _ => return None,
        }
    };
    Some(s)
}

/// The Model Exchange functions.
fn model_exchange(c: fmi3Instance, f: &str, a: &mut Args) -> fmi3Status {
    let (nx, nz) = (a.nx, a.nz);
    let mut buf = vec![0.0f64; nx.max(nz)];
    let x = buf.as_mut_ptr();
    let (mut b, mut t, mut n) = ([0u8; 5], 0.0, 0usize);
    let [b0, b1, b2, b3, b4] = b.each_mut().map(|b| b as *mut u8);
    // SAFETY: `buf` holds nx and nz values; the out-values are local.
    unsafe {
        match f {
            "fmi3UpdateDiscreteStates" => fmi3UpdateDiscreteStates(
                c,
                pm(a, "discreteStatesNeedUpdate", b0),
                pm(a, "terminateSimulation", b1),
                pm(a, "nominalsOfContinuousStatesChanged", b2),
                pm(a, "valuesOfContinuousStatesChanged", b3),
                pm(a, "nextEventTimeDefined", b4),
                pm(a, "nextEventTime", &mut t),
            ),
            "fmi3EnterContinuousTimeMode" => fmi3EnterContinuousTimeMode(c),
            "fmi3CompletedIntegratorStep" => fmi3CompletedIntegratorStep(
                c,
                1,
                pm(a, "enterEventMode", b0),
                pm(a, "terminateSimulation", b1),
            ),
            "fmi3SetTime" => fmi3SetTime(c, a.t),
            "fmi3SetContinuousStates" => {
                if a.ctm {
                    fmi3GetContinuousStates(c, x, nx);
                }
                fmi3SetContinuousStates(c, p(a, "continuousStates", x), nx)
            }
            "fmi3GetContinuousStateDerivatives" => {
                fmi3GetContinuousStateDerivatives(c, pm(a, "derivatives", x), nx)
            }
            "fmi3GetEventIndicators" => fmi3GetEventIndicators(c, pm(a, "eventIndicators", x), nz),
            "fmi3GetContinuousStates" => {
                fmi3GetContinuousStates(c, pm(a, "continuousStates", x), nx)
            }
            "fmi3GetNominalsOfContinuousStates" => {
                fmi3GetNominalsOfContinuousStates(c, pm(a, "nominals", x), nx)
            }
            "fmi3GetNumberOfEventIndicators" => {
                fmi3GetNumberOfEventIndicators(c, pm(a, "nEventIndicators", &mut n))
            }
            "fmi3GetNumberOfContinuousStates" => {
                fmi3GetNumberOfContinuousStates(c, pm(a, "nContinuousStates", &mut n))
            }
            other => panic!("{other}: no call"),
        }
    }
}
