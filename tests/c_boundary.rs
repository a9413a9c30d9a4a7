//! The C boundary under pointers an importer may pass: aliased and overlapping arguments
//! through the exported functions of both faces (the same buffer as seed and result of the
//! directional and adjoint derivatives, one variable for every flag of fmi3DoStep,
//! fmi3UpdateDiscreteStates and both CompletedIntegratorSteps, value references inside the
//! value buffer of Get and Set), serialize buffers larger and smaller than the state, and the
//! bounded expansion of a value-reference list that repeats an array 1e6 times (a counting
//! global allocator in this test binary).
//!
//! Each aliased call is compared with the same call on separate buffers (bit for bit). The
//! FMI 2.0 instances log nowhere (NULL callbacks) and the FMI 3.0 ones into a Rust logger, so
//! that these tests also run under Miri (no C code): `cargo +nightly miri test --test
//! c_boundary` (the 1e6 list is not run there, see its test).

use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi3::types::*;
use servo_fmu::fmi3::*;
use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_me, Log3};
use servo_model::arrays::Extent;
use servo_model::fmus::{FmuDescriptor, ModelEntry, MODELS};
use servo_model::variables::{Causality, VarType};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::CString;
use std::ptr::{null, null_mut};

// ----- a counting allocator (per thread: parallel tests do not interfere) -----------------

struct Counting;

thread_local! {
    static BYTES: Cell<u64> = const { Cell::new(0) };
}

fn count(n: usize) {
    let _ = BYTES.try_with(|c| c.set(c.get() + n as u64));
}

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count(layout.size());
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count(new_size);
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn bytes_allocated() -> u64 {
    BYTES.with(|c| c.get())
}

// ----- helpers ---------------------------------------------------------------------------

const OK2: fmi2Status = fmi2Status::fmi2OK;
const ERROR2: fmi2Status = fmi2Status::fmi2Error;
const OK3: fmi3Status = fmi3Status::fmi3OK;
const ERROR3: fmi3Status = fmi3Status::fmi3Error;

fn entry(model: &str) -> &'static ModelEntry {
    MODELS
        .iter()
        .find(|e| e.model_identifier == model)
        .expect("a model of the registry")
}

fn vrs(d: &FmuDescriptor, ty: VarType, causality: Causality) -> Vec<u32> {
    d.variables
        .iter()
        .filter(|v| v.var_type == ty && v.meta.causality == causality)
        .map(|v| v.vr)
        .collect()
}

/// An FMI 2.0 instance without callbacks (no logging: no C logger, so Miri can run it).
fn instantiate2(e: &ModelEntry, ty: fmi2Type) -> fmi2Component {
    let guid = CString::new(e.guid()).unwrap();
    // SAFETY: valid strings; NULL callbacks are allowed (nothing is logged).
    let c = unsafe { fmi2Instantiate(c"b".as_ptr(), ty, guid.as_ptr(), null(), null(), 0, 0) };
    assert!(!c.is_null());
    c
}

fn init2(c: fmi2Component) {
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK2);
        assert_eq!(fmi2EnterInitializationMode(c), OK2);
        assert_eq!(fmi2ExitInitializationMode(c), OK2);
    }
}

fn init3(c: fmi3Instance) {
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK3);
        assert_eq!(fmi3ExitInitializationMode(c), OK3);
    }
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// A buffer of `words` u64 whose start holds `vr` as u32s (the value references inside the
/// value buffer, as an importer reusing one scratch array might pass them).
fn vr_inside(vr: &[u32], words: usize) -> Vec<u64> {
    let mut buf = vec![0u64; words.max(vr.len().div_ceil(2))];
    let p = buf.as_mut_ptr() as *mut u32;
    for (i, &r) in vr.iter().enumerate() {
        // SAFETY: `buf` has room for 2 * words >= vr.len() u32s.
        unsafe { p.add(i).write(r) };
    }
    buf
}

/// The ME Jacobian setting of HydraulicServo: knowns = the states, unknowns = their
/// derivatives (as many as knowns: a square J, one buffer can be seed and result).
fn me_square(d: &FmuDescriptor) -> (Vec<u32>, Vec<u32>) {
    let known = d.me.states.iter().map(|s| s.state_vr).collect();
    let unknown = d.me.states.iter().map(|s| s.derivative_vr).collect();
    (unknown, known)
}

// ----- Get and Set with overlapping value-reference and value arrays ---------------------

#[test]
fn fmi2_get_and_set_with_the_value_references_inside_the_value_buffer() {
    let e = entry("HydraulicServo");
    let d = (e.describe)();
    let c = instantiate2(e, fmi2CoSimulation);
    init2(c);
    let out = vrs(&d, VarType::Real, Causality::Output);
    let n = out.len();
    assert!(n >= 2);
    // SAFETY: live instance; every array holds its count.
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), OK2);
        let mut sep = vec![f64::NAN; n];
        assert_eq!(fmi2GetReal(c, out.as_ptr(), n, sep.as_mut_ptr()), OK2);
        // the references at the start of the value buffer, and 4 bytes in
        for shift in [0usize, 1] {
            let mut buf = vr_inside(&[], n + 1);
            let p = (buf.as_mut_ptr() as *mut u32).add(shift);
            for (i, &r) in out.iter().enumerate() {
                p.add(i).write(r);
            }
            let v = buf.as_mut_ptr() as *mut f64;
            assert_eq!(fmi2GetReal(c, p, n, v), OK2);
            let got: Vec<f64> = (0..n).map(|i| v.add(i).read()).collect();
            assert!(same_bits(&got, &sep), "shift {shift}: {got:?} vs {sep:?}");
        }
        // Integer and Boolean: 4-byte values over the very same array
        let ints = vrs(&d, VarType::Integer, Causality::Parameter);
        let bools = vrs(&d, VarType::Boolean, Causality::Parameter);
        for (list, get) in [
            (
                &ints,
                fmi2GetInteger as unsafe extern "C" fn(_, _, _, _) -> _,
            ),
            (&bools, fmi2GetBoolean),
        ] {
            if list.is_empty() {
                continue;
            }
            let mut sep = vec![-7; list.len()];
            assert_eq!(get(c, list.as_ptr(), list.len(), sep.as_mut_ptr()), OK2);
            let mut same: Vec<i32> = list.iter().map(|&r| r as i32).collect();
            let p = same.as_mut_ptr();
            assert_eq!(get(c, p as *const u32, list.len(), p), OK2);
            assert_eq!(same, sep);
        }
        // Set: the value array overlapping the references (both inputs): the values the
        // bytes hold are set, as with separate arrays
        let inputs = vrs(&d, VarType::Real, Causality::Input);
        let k = inputs.len().min(2);
        let mut buf = vr_inside(&inputs[..k], k + 1);
        let values: Vec<f64> = (0..k).map(|i| f64::from_bits(buf[i])).collect();
        let p = buf.as_mut_ptr();
        let st = fmi2SetReal(c, p as *const u32, k, p as *const f64);
        assert_eq!(st, OK2);
        let mut back = vec![f64::NAN; k];
        assert_eq!(fmi2GetReal(c, inputs.as_ptr(), k, back.as_mut_ptr()), OK2);
        assert!(same_bits(&back, &values), "{back:?} vs {values:?}");
        fmi2FreeInstance(c);
    }
}

#[test]
fn fmi3_get_and_set_with_the_value_references_inside_the_value_buffer() {
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    // SAFETY: live instance; every array holds its count.
    unsafe {
        // the structural parameters (UInt64) in Instantiated: 8-byte values over 4-byte
        // references
        let g = d.arrays.structural.clone();
        let mut sep = [0u64; 3];
        assert_eq!(fmi3GetUInt64(c, g.as_ptr(), 3, sep.as_mut_ptr(), 3), OK3);
        let mut buf = vr_inside(&g, 3);
        let p = buf.as_mut_ptr();
        assert_eq!(fmi3GetUInt64(c, p as *const u32, 3, p, 3), OK3);
        assert_eq!(buf, sep);
        init3(c);
        let out = vrs(&d, VarType::Real, Causality::Output);
        let n = out.len();
        let mut sep = vec![f64::NAN; n];
        assert_eq!(fmi3GetFloat64(c, out.as_ptr(), n, sep.as_mut_ptr(), n), OK3);
        let mut buf = vr_inside(&out, n);
        let p = buf.as_mut_ptr();
        assert_eq!(
            fmi3GetFloat64(c, p as *const u32, n, p as *mut f64, n),
            OK3,
            "{:?}",
            log.all()
        );
        let got: Vec<f64> = buf.iter().map(|&w| f64::from_bits(w)).collect();
        assert!(same_bits(&got, &sep));
        // Booleans: 1-byte values over the references
        let bools: Vec<u32> = d
            .variables
            .iter()
            .filter(|v| v.var_type == VarType::Boolean)
            .map(|v| v.vr)
            .collect();
        if !bools.is_empty() {
            let m = bools.len();
            let mut sep = vec![9u8; m];
            assert_eq!(
                fmi3GetBoolean(c, bools.as_ptr(), m, sep.as_mut_ptr(), m),
                OK3
            );
            let mut buf = vr_inside(&bools, m);
            let p = buf.as_mut_ptr();
            assert_eq!(fmi3GetBoolean(c, p as *const u32, m, p as *mut u8, m), OK3);
            // SAFETY: `buf` holds at least m bytes.
            let got = std::slice::from_raw_parts(buf.as_ptr() as *const u8, m);
            assert_eq!(got, &sep[..]);
        }
        // Set over the references (inputs only: nothing to alias, values as the bytes say)
        let inputs = vrs(&d, VarType::Real, Causality::Input);
        let k = inputs.len().min(2);
        let mut buf = vr_inside(&inputs[..k], k);
        let values: Vec<f64> = buf.iter().map(|&w| f64::from_bits(w)).collect();
        let p = buf.as_mut_ptr();
        assert_eq!(
            fmi3SetFloat64(c, p as *const u32, k, p as *const f64, k),
            OK3
        );
        let mut back = vec![f64::NAN; k];
        assert_eq!(
            fmi3GetFloat64(c, inputs.as_ptr(), k, back.as_mut_ptr(), k),
            OK3
        );
        assert!(same_bits(&back, &values[..k]));
        fmi3FreeInstance(c);
    }
}

// ----- the derivatives: one buffer as seed and result ------------------------------------

#[test]
fn fmi2_directional_derivative_in_place_equals_separate_buffers() {
    let e = entry("HydraulicServo");
    let d = (e.describe)();
    let c = instantiate2(e, fmi2ModelExchange);
    init2(c);
    let (unknown, known) = me_square(&d);
    let n = known.len();
    // SAFETY: live instance; every array holds its count.
    unsafe {
        for j in 0..n {
            let mut seed = vec![0.0; n];
            seed[j] = 1.0;
            seed[(j + 1) % n] += 0.5;
            let mut sep = vec![f64::NAN; n];
            let st = fmi2GetDirectionalDerivative(
                c,
                unknown.as_ptr(),
                n,
                known.as_ptr(),
                n,
                seed.as_ptr(),
                sep.as_mut_ptr(),
            );
            assert_eq!(st, OK2);
            let mut buf = seed.clone();
            let st = fmi2GetDirectionalDerivative(
                c,
                unknown.as_ptr(),
                n,
                known.as_ptr(),
                n,
                buf.as_ptr(),
                buf.as_mut_ptr(),
            );
            assert_eq!(st, OK2);
            assert!(same_bits(&buf, &sep), "column {j}: {buf:?} vs {sep:?}");
        }
        assert!(
            (0..n).any(|j| {
                let mut s = vec![0.0; n];
                s[j] = 1.0;
                let mut o = vec![0.0; n];
                fmi2GetDirectionalDerivative(
                    c,
                    unknown.as_ptr(),
                    n,
                    known.as_ptr(),
                    n,
                    s.as_ptr(),
                    o.as_mut_ptr(),
                );
                o.iter().any(|x| *x != 0.0)
            }),
            "a Jacobian that is not zero"
        );
        // the result one element further into the seed buffer (a partial overlap), and
        // the value references inside the result buffer
        let mut seed = vec![0.0; n + 1];
        seed[0] = 1.0;
        seed[1] = -2.0;
        let mut sep = vec![f64::NAN; n];
        let st = fmi2GetDirectionalDerivative(
            c,
            unknown.as_ptr(),
            n,
            known.as_ptr(),
            n,
            seed.as_ptr(),
            sep.as_mut_ptr(),
        );
        assert_eq!(st, OK2);
        let mut buf = seed.clone();
        let p = buf.as_mut_ptr();
        let st =
            fmi2GetDirectionalDerivative(c, unknown.as_ptr(), n, known.as_ptr(), n, p, p.add(1));
        assert_eq!(st, OK2);
        assert!(same_bits(&buf[1..], &sep));
        let mut out = vr_inside(&unknown, n);
        let p = out.as_mut_ptr();
        let st = fmi2GetDirectionalDerivative(
            c,
            p as *const u32,
            n,
            known.as_ptr(),
            n,
            seed.as_ptr(),
            p as *mut f64,
        );
        assert_eq!(st, OK2);
        let got: Vec<f64> = out.iter().map(|&w| f64::from_bits(w)).collect();
        assert!(same_bits(&got, &sep));
        fmi2FreeInstance(c);
    }
}

#[test]
fn fmi3_directional_and_adjoint_derivatives_in_place_equal_separate_buffers() {
    let e = entry("HydraulicServo");
    let d = (e.describe)();
    let log = Log3::default();
    let c = instantiate_me(e, &log);
    init3(c);
    let (unknown, known) = me_square(&d);
    let n = known.len();
    type Derivative = unsafe extern "C" fn(
        fmi3Instance,
        *const u32,
        usize,
        *const u32,
        usize,
        *const f64,
        usize,
        *mut f64,
        usize,
    ) -> fmi3Status;
    let both: [(&str, Derivative); 2] = [
        ("directional", fmi3GetDirectionalDerivative),
        ("adjoint", fmi3GetAdjointDerivative),
    ];
    // SAFETY: live instance; every array holds its count.
    unsafe {
        for (what, f) in both {
            let mut nonzero = false;
            for j in 0..n {
                let seed: Vec<f64> = (0..n).map(|i| if i == j { 1.0 } else { 0.25 }).collect();
                let mut sep = vec![f64::NAN; n];
                let u = unknown.as_ptr();
                let k = known.as_ptr();
                assert_eq!(f(c, u, n, k, n, seed.as_ptr(), n, sep.as_mut_ptr(), n), OK3);
                nonzero |= sep.iter().any(|x| *x != 0.0);
                let mut buf = seed.clone();
                let p = buf.as_mut_ptr();
                assert_eq!(f(c, u, n, k, n, p, n, p, n), OK3, "{:?}", log.all());
                assert!(same_bits(&buf, &sep), "{what} {j}: {buf:?} vs {sep:?}");
            }
            assert!(nonzero, "{what}: a Jacobian that is not zero");
        }
        fmi3FreeInstance(c);
    }
}

// ----- one variable for every flag ---------------------------------------------------------

#[test]
fn fmi2_completed_integrator_step_with_one_variable_for_both_flags() {
    let e = entry("HydraulicServo");
    let c = instantiate2(e, fmi2ModelExchange);
    init2(c);
    // SAFETY: live instance; the out-pointers are writable.
    unsafe {
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK2);
        let (mut ev, mut term) = (9, 9);
        assert_eq!(fmi2CompletedIntegratorStep(c, 1, &mut ev, &mut term), OK2);
        let mut one = 9;
        let p: *mut fmi2Boolean = &mut one;
        assert_eq!(fmi2CompletedIntegratorStep(c, 1, p, p), OK2);
        // written in argument order: the variable holds terminateSimulation
        assert_eq!(one, term);
        assert!(ev == 0 || ev == 1);
        fmi2FreeInstance(c);
    }
}

#[test]
fn fmi3_flags_with_one_variable_for_all_of_them() {
    let e = entry("HydraulicServo");
    let log = Log3::default();
    // two twins: separate flags in `a`, one variable for all of them in `b`
    let a = instantiate_cs(e, &log, true, true);
    let b = instantiate_cs(e, &log, true, true);
    init3(a);
    init3(b);
    // SAFETY: live instances; every out-pointer is writable.
    unsafe {
        // Event Mode after initialization (eventModeUsed): fmi3UpdateDiscreteStates with
        // its five flags in one variable
        let mut f = [9u8; 5];
        let mut next = f64::NAN;
        let [f0, f1, f2, f3, f4] = &mut f;
        assert_eq!(
            fmi3UpdateDiscreteStates(a, f0, f1, f2, f3, f4, &mut next),
            OK3
        );
        let mut one = 9u8;
        let p: *mut u8 = &mut one;
        let mut next_b = f64::NAN;
        assert_eq!(fmi3UpdateDiscreteStates(b, p, p, p, p, p, &mut next_b), OK3);
        assert_eq!(one, f[4], "nextEventTimeDefined, the last flag");
        assert_eq!(next.to_bits(), next_b.to_bits());
        // a flag over the first byte of nextEventTime too: the Float64 is written last
        let mut word = [u64::MAX; 1];
        let w = word.as_mut_ptr();
        let fb = w as *mut u8;
        assert_eq!(
            fmi3UpdateDiscreteStates(b, fb, fb, fb, fb, fb, w as *mut f64),
            OK3
        );
        assert_eq!(word[0], next.to_bits());
        assert_eq!(fmi3EnterStepMode(a), OK3);
        assert_eq!(fmi3EnterStepMode(b), OK3);
        let mut t = 0.0;
        for _ in 0..3 {
            let (mut ev, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
            let sa = fmi3DoStep(a, t, 1e-3, 0, &mut ev, &mut term, &mut early, &mut last);
            let mut one = 9u8;
            let p: *mut u8 = &mut one;
            let mut last_b = f64::NAN;
            let sb = fmi3DoStep(b, t, 1e-3, 0, p, p, p, &mut last_b);
            assert_eq!((sa, sb), (OK3, OK3), "{:?}", log.all());
            assert_eq!(one, early, "the last flag in argument order");
            assert!(ev <= 1 && term <= 1);
            assert_eq!(last.to_bits(), last_b.to_bits());
            t = last;
        }
        fmi3FreeInstance(a);
        fmi3FreeInstance(b);
    }
    // fmi3CompletedIntegratorStep (Model Exchange)
    let c = instantiate_me(e, &log);
    init3(c);
    // SAFETY: live instance; writable out-pointers.
    unsafe {
        assert_eq!(fmi3EnterContinuousTimeMode(c), OK3);
        let (mut ev, mut term) = (9u8, 9u8);
        assert_eq!(fmi3CompletedIntegratorStep(c, 1, &mut ev, &mut term), OK3);
        let mut one = 9u8;
        let p: *mut u8 = &mut one;
        assert_eq!(fmi3CompletedIntegratorStep(c, 1, p, p), OK3);
        assert_eq!(one, term);
        fmi3FreeInstance(c);
    }
}

// ----- serialize into a buffer of at least the state's size ------------------------------

#[test]
fn serialize_fills_a_larger_buffer_up_to_the_state_and_refuses_a_smaller_one() {
    let e = entry("TvblfController");
    // FMI 2.0
    let c = instantiate2(e, fmi2CoSimulation);
    init2(c);
    // SAFETY: live instance; every buffer holds its count.
    unsafe {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK2);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK2);
        assert!(size > 40);
        let mut exact = vec![0u8; size];
        let st = fmi2SerializeFMUstate(c, s, exact.as_mut_ptr() as *mut fmi2Byte, size);
        assert_eq!(st, OK2);
        let mut big = vec![0xa5u8; size + 100];
        let st = fmi2SerializeFMUstate(c, s, big.as_mut_ptr() as *mut fmi2Byte, big.len());
        assert_eq!(st, OK2);
        assert_eq!(&big[..size], &exact[..]);
        assert!(
            big[size..].iter().all(|&b| b == 0xa5),
            "nothing past the state"
        );
        // the image (its first `size` bytes) restores
        let mut s2: fmi2FMUstate = null_mut();
        let st = fmi2DeSerializeFMUstate(c, big.as_ptr() as *const fmi2Byte, size, &mut s2);
        assert_eq!(st, OK2);
        let mut small = vec![0xa5u8; size - 1];
        let st = fmi2SerializeFMUstate(c, s, small.as_mut_ptr() as *mut fmi2Byte, size - 1);
        assert_eq!(st, ERROR2);
        assert!(small.iter().all(|&b| b == 0xa5), "nothing written");
        fmi2FreeInstance(c);
    }
    // FMI 3.0, with the message
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    init3(c);
    // SAFETY: live instance; every buffer holds its count.
    unsafe {
        let mut s: fmi3FMUState = null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut s), OK3);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut size), OK3);
        let mut big = vec![0xa5u8; 2 * size];
        assert_eq!(
            fmi3SerializeFMUState(c, s, big.as_mut_ptr(), big.len()),
            OK3
        );
        assert!(big[size..].iter().all(|&b| b == 0xa5));
        let mut s2: fmi3FMUState = null_mut();
        assert_eq!(fmi3DeserializeFMUState(c, big.as_ptr(), size, &mut s2), OK3);
        assert_eq!(fmi3SetFMUState(c, s2), OK3);
        let from = log.len();
        assert_eq!(
            fmi3SerializeFMUState(c, s, big.as_mut_ptr(), size - 3),
            ERROR3
        );
        let errs = log.errors_since(from);
        let want = [
            "fmi3SerializeFMUState:".to_owned(),
            format!("size = {}", size - 3),
            format!("{size} bytes"),
        ];
        assert!(
            errs.len() == 1 && want.iter().all(|w| errs[0].contains(w.as_str())),
            "{errs:?}"
        );
        fmi3FreeInstance(c);
    }
}

// ----- bounded expansion of repeated array references ------------------------------------

/// A list of 1e6 value references that all name one weight array of 256 elements (grid
/// 16 x 16 x 1), with nValues = 1e6: refused naming both sizes, with an allocation that
/// does not grow with the list (the error message; before, the rows were expanded first:
/// 256e6 of them, 1 GB). Not run under Miri: its interpreter takes more than 15 minutes for
/// a list of even 2 000 (the raw-pointer handling it would check is the Get path of
/// the other tests, which Miri runs).
#[test]
#[cfg_attr(
    miri,
    ignore = "too slow under Miri; the same Get path runs in the other tests"
)]
fn a_list_repeating_an_array_a_million_times_is_refused_without_expanding_it() {
    let n = 1_000_000;
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    let g = d.arrays.structural.clone();
    let array = d
        .arrays
        .arrays
        .iter()
        .find(|a| matches!(a.extent, Extent::Structural(_)))
        .expect("ServoLoop has weight arrays sized by the grid");
    // SAFETY: live instance; every array holds its count.
    unsafe {
        assert_eq!(fmi3EnterConfigurationMode(c), OK3);
        assert_eq!(
            fmi3SetUInt64(c, g.as_ptr(), 3, [16u64, 16, 1].as_ptr(), 3),
            OK3
        );
        assert_eq!(fmi3ExitConfigurationMode(c), OK3);
        init3(c);
        let mut one = vec![0.0; 256];
        let st = fmi3GetFloat64(c, [array.vr].as_ptr(), 1, one.as_mut_ptr(), 256);
        assert_eq!(st, OK3, "the array has 256 elements: {:?}", log.all());
        let list = vec![array.vr; n];
        let mut values = vec![0.0f64; n];
        let from = log.len();
        let before = bytes_allocated();
        let st = fmi3GetFloat64(c, list.as_ptr(), n, values.as_mut_ptr(), n);
        let grown = bytes_allocated() - before;
        assert_eq!(st, ERROR3);
        let errs = log.errors_since(from);
        let want = [
            format!("nValues = {n}"),
            format!("these {n} variables hold {} values", 256 * n),
        ];
        assert!(
            errs.len() == 1 && want.iter().all(|w| errs[0].contains(w.as_str())),
            "{errs:?}"
        );
        // the message and its record, not the list: far below even one u32 per entry
        assert!(
            grown < 64 * 1024,
            "{grown} bytes allocated for a list of {n}"
        );
        // the same through a derivative's lists
        let mut out = vec![0.0; n];
        let seed = [0.0; 1];
        let from = log.len();
        let before = bytes_allocated();
        let st = fmi3GetDirectionalDerivative(
            c,
            list.as_ptr(),
            n,
            g.as_ptr(),
            1,
            seed.as_ptr(),
            1,
            out.as_mut_ptr(),
            n,
        );
        assert_eq!(st, ERROR3);
        assert!(bytes_allocated() - before < 64 * 1024);
        assert!(log.errors_since(from)[0].contains(&format!("nSensitivity = {n}")));
        fmi3FreeInstance(c);
    }
}
