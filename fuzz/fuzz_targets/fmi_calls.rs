//! Random sequences of FMI calls with random arguments on up to three instances (of any of
//! the four models), in-process. Checks: no crash or panic, every status is a valid
//! fmi2Status, every fmi2Error returned by a live instance was logged, every message is a
//! well-formed printf format with a declared category, a step that returned OK/Warning
//! leaves finite outputs, and a GetReal that returns a non-finite value says so (Warning).
//! Aliased arguments: a GetReal, a directional derivative and an output derivative whose
//! input arrays share memory with the output array (value references inside the value
//! buffer, the seed buffer reused for the result) must give what the same call with
//! separate buffers gave; a serialize buffer larger than the state is filled up to the
//! state's size and not beyond, a smaller one is refused.
//!
//! The work one input asks for is bounded (see [`Steps`]): a legal `fmi2DoStep` takes
//! `h / solver.step` internal steps, up to the FMU's budget of 1e7 per call (seconds in a
//! release build, a minute in the instrumented fuzz build): legitimate work for a host,
//! but a libFuzzer timeout here (fuzz/corpus/fmi_calls/timeout-*: h = 5100 s, 5.1e6 steps).
#![no_main]

use libfuzzer_sys::fuzz_target;
use servo_fmu::fmi_core::step::MAX_INTERNAL_STEPS;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_model::variables::{Causality, VarType};
use servo_fmu_fuzz::{callbacks, errors_logged, valid_status, Bytes};
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

struct Inst {
    c: fmi2Component,
    model: usize,
    n: u32,
    outputs: Vec<u32>,
    t: f64,
    step: Steps,
}

struct State {
    s: fmi2FMUstate,
    owner: usize,
    step: Steps,
}

const MAX_CALLS: usize = 200;

// ----- the work bound (issue 14: the fmi_calls timeout) --------------------------------

/// Internal solver steps the legal `fmi2DoStep`s of one input may take together (about
/// 0.1 s in the fuzz build with the default networks, 2 s with 256 Gaussian nodes).
const STEPS_PER_INPUT: f64 = 2e4;

/// The values `solver.step` of an instance (or an FMU state, or an image) may have, as a
/// range `lo..=hi` tracked by the harness without asking the FMU: its start value, the
/// values the input passed to fmi2SetReal for it, those of the states restored into it.
/// Only positive finite values pass the FMU's validation, so only those count.
#[derive(Clone, Copy)]
struct Steps {
    lo: f64,
    hi: f64,
}

impl Steps {
    /// Nothing known: any positive step.
    const ANY: Steps = Steps {
        lo: f64::MIN_POSITIVE * f64::EPSILON,
        hi: f64::MAX,
    };
    fn of(start: Option<f64>) -> Steps {
        let mut s = Steps {
            lo: f64::INFINITY,
            hi: 0.0,
        };
        if let Some(x) = start {
            s.saw(x);
        }
        s
    }
    fn saw(&mut self, x: f64) {
        if x > 0.0 && x.is_finite() {
            self.lo = self.lo.min(x);
            self.hi = self.hi.max(x);
        }
    }
    fn union(self, o: Steps) -> Steps {
        Steps {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }
    /// Whether to make an `fmi2DoStep` of `h`: yes if the FMU refuses it whatever the
    /// step (`h` not positive, NaN, or beyond the budget even at the largest step), or if
    /// its internal steps fit in what is left of the input's `spent`; no otherwise. (No
    /// known step, `hi` = 0: a model without `solver.step`, nothing to bound.)
    fn allow(&self, h: f64, spent: &mut f64) -> bool {
        if h.is_nan() || h <= 0.0 || h / self.hi > MAX_INTERNAL_STEPS {
            return true;
        }
        let steps = (h / self.lo).ceil();
        if *spent + steps > STEPS_PER_INPUT {
            return false;
        }
        *spent += steps;
        true
    }
}

/// The value reference of a model's `solver.step` and its start value.
fn solver_step(d: &servo_model::fmus::FmuDescriptor) -> Option<(u32, Option<f64>)> {
    let v = d.variables.iter().find(|v| v.meta.name == "solver.step")?;
    let start = match v.start {
        Some(servo_model::variables::Value::Real(x)) => Some(x),
        _ => None,
    };
    Some((v.vr, start))
}

fuzz_target!(|data: &[u8]| {
    servo_fmu_fuzz::allow_known_contained_panics();
    let mut b = Bytes::new(data);
    let models = servo_model::fmus::MODELS;
    let descs = servo_fmu_fuzz::descriptors();
    let step_vars: Vec<_> = descs.iter().map(solver_step).collect();
    let start_step = |m: usize| Steps::of(step_vars[m].and_then(|(_, s)| s));
    let mut spent = 0.0;
    let mut slots: [Option<Inst>; 3] = [None, None, None];
    let mut states: Vec<State> = Vec::new();
    let mut images: Vec<(Vec<u8>, Steps)> = Vec::new();
    let name = CString::new("fuzz%s#r1#").unwrap();
    let cats = [
        c"logEvents".as_ptr(),
        c"logAll".as_ptr(),
        c"nope".as_ptr(),
        null(),
    ];

    for _ in 0..MAX_CALLS {
        if b.is_empty() {
            break;
        }
        let op = b.u8() % 24;
        let k = (b.u8() % 3) as usize;
        if op == 0 {
            // Instantiate (replaces the slot; frees the old instance and forgets its states)
            if let Some(old) = slots[k].take() {
                states.retain(|s| s.owner != k);
                // SAFETY: live instance, freed once.
                unsafe { fmi2FreeInstance(old.c) };
            }
            let m = b.u8() as usize % models.len();
            let guid = CString::new(models[m].guid()).unwrap();
            let cb = callbacks();
            let ty = if b.u8() % 16 == 0 {
                b.u32() as i32
            } else {
                fmi2CoSimulation
            };
            // SAFETY: valid strings and callbacks.
            let c = unsafe {
                fmi2Instantiate(
                    name.as_ptr(),
                    ty,
                    guid.as_ptr(),
                    c"file:///tmp/x%20y".as_ptr(),
                    &cb,
                    0,
                    b.u8() as i32 % 2,
                )
            };
            if ty == fmi2CoSimulation {
                assert!(!c.is_null());
            } else if ty == fmi2ModelExchange {
                // the same library serves Model Exchange (its call sequences: me_calls)
                assert!(!c.is_null());
                // SAFETY: a live instance, freed once.
                unsafe { fmi2FreeInstance(c) };
                continue;
            } else {
                assert!(c.is_null());
                continue;
            }
            let d = &descs[m];
            let outputs = d
                .variables
                .iter()
                .filter(|v| v.var_type == VarType::Real && v.meta.causality == Causality::Output)
                .map(|v| v.vr)
                .collect();
            slots[k] = Some(Inst {
                c,
                model: m,
                n: d.variables.len() as u32,
                outputs,
                t: 0.0,
                step: start_step(m),
            });
            continue;
        }
        let Some(inst) = slots[k].as_mut() else {
            continue;
        };
        let c = inst.c;
        let errors_before = errors_logged();
        // SAFETY: `c` is a live instance; every array passed holds `n` elements; FMU
        // states passed are live (states of freed instances are forgotten).
        let status = unsafe {
            match op {
                1 => {
                    states.retain(|s| s.owner != k);
                    fmi2FreeInstance(c);
                    slots[k] = None;
                    continue;
                }
                2 => {
                    let start = if b.u8() % 4 == 0 { b.f64() } else { 0.0 };
                    inst.t = start;
                    fmi2SetupExperiment(
                        c,
                        b.u8() as i32 % 2,
                        b.f64(),
                        start,
                        b.u8() as i32 % 2,
                        b.f64(),
                    )
                }
                3 => fmi2EnterInitializationMode(c),
                4 => fmi2ExitInitializationMode(c),
                5 => fmi2Terminate(c),
                6 => {
                    inst.t = 0.0;
                    let s = fmi2Reset(c);
                    if s == fmi2Status::fmi2OK {
                        inst.step = start_step(inst.model);
                    }
                    s
                }
                7 | 8 | 9 => {
                    let h = match b.u8() % 4 {
                        0 => b.f64(),
                        1 => 1e-4,
                        2 => 1e-3,
                        _ => 1e-2,
                    };
                    let tc = if b.u8() % 8 == 0 { b.f64() } else { inst.t };
                    let no_prior = b.u8() as i32 % 2;
                    if !inst.step.allow(h, &mut spent) {
                        continue;
                    }
                    let s = fmi2DoStep(c, tc, h, no_prior);
                    if s as i32 <= 1 {
                        inst.t = tc + h;
                        // a successful step leaves finite outputs
                        let mut v = vec![0.0; inst.outputs.len()];
                        let g = fmi2GetReal(c, inst.outputs.as_ptr(), v.len(), v.as_mut_ptr());
                        assert!(
                            g as i32 <= 1 && v.iter().all(|x| x.is_finite()),
                            "{g:?} {v:?}"
                        );
                    }
                    s
                }
                10 => {
                    let n = (b.u8() % 8) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| b.vr(inst.n)).collect();
                    let mut v = vec![0.0; n];
                    let s = fmi2GetReal(c, vrs.as_ptr(), n, v.as_mut_ptr());
                    if s == fmi2Status::fmi2OK {
                        assert!(
                            v.iter().all(|x| x.is_finite()),
                            "non-finite value with fmi2OK: {vrs:?} {v:?}"
                        );
                    }
                    if (s as i32) <= 1 && b.u8() % 2 == 0 {
                        // the value references inside the value buffer (at its start or
                        // 4 bytes in; the values from its first or second word): the same
                        // status and values as with separate arrays
                        let mut buf = vec![0u64; n + 1];
                        let vr_at = (buf.as_mut_ptr() as *mut u32).add((b.u8() % 2) as usize);
                        let val_at = (buf.as_mut_ptr() as *mut f64).add((b.u8() % 2) as usize);
                        for (i, &r) in vrs.iter().enumerate() {
                            vr_at.add(i).write(r);
                        }
                        let s2 = fmi2GetReal(c, vr_at, n, val_at);
                        assert_eq!(s2, s, "aliased GetReal: another status");
                        for (i, x) in v.iter().enumerate() {
                            let y = val_at.add(i).read();
                            assert_eq!(x.to_bits(), y.to_bits(), "aliased GetReal: {vrs:?}");
                        }
                        s2
                    } else {
                        s
                    }
                }
                11 | 12 => {
                    let n = (b.u8() % 4) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| b.vr(inst.n)).collect();
                    let v: Vec<f64> = (0..n).map(|_| b.f64()).collect();
                    if let Some((step_vr, _)) = step_vars[inst.model] {
                        for (_, &x) in vrs.iter().zip(&v).filter(|(&r, _)| r == step_vr) {
                            inst.step.saw(x);
                        }
                    }
                    fmi2SetReal(c, vrs.as_ptr(), n, v.as_ptr())
                }
                13 => {
                    let n = (b.u8() % 4) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| b.vr(inst.n)).collect();
                    let mut v = vec![0; n];
                    if b.u8() % 2 == 0 {
                        fmi2GetInteger(c, vrs.as_ptr(), n, v.as_mut_ptr())
                    } else {
                        fmi2GetBoolean(c, vrs.as_ptr(), n, v.as_mut_ptr())
                    }
                }
                14 => {
                    let n = (b.u8() % 3) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| b.vr(inst.n)).collect();
                    let v: Vec<i32> = (0..n)
                        .map(|_| {
                            if b.u8() % 2 == 0 {
                                b.u32() as i32
                            } else {
                                (b.u8() % 8) as i32
                            }
                        })
                        .collect();
                    if b.u8() % 2 == 0 {
                        fmi2SetInteger(c, vrs.as_ptr(), n, v.as_ptr())
                    } else {
                        fmi2SetBoolean(c, vrs.as_ptr(), n, v.as_ptr())
                    }
                }
                15 => {
                    let vrs = [b.vr(inst.n)];
                    let mut s: [fmi2String; 1] = [null()];
                    if b.u8() % 2 == 0 {
                        fmi2GetString(c, vrs.as_ptr(), 1, s.as_mut_ptr())
                    } else {
                        fmi2SetString(c, vrs.as_ptr(), 1, [c"x".as_ptr()].as_ptr())
                    }
                }
                16 => {
                    // GetFMUstate: new, or overwrite an existing one (maybe of another instance)
                    if !states.is_empty() && b.u8() % 2 == 0 {
                        let j = b.u8() as usize % states.len();
                        let mut s = states[j].s;
                        let st = fmi2GetFMUstate(c, &mut s);
                        assert_eq!(s, states[j].s, "GetFMUstate replaced the pointer");
                        if st == fmi2Status::fmi2OK {
                            states[j].step = states[j].step.union(inst.step);
                        }
                        st
                    } else {
                        let mut s: fmi2FMUstate = null_mut();
                        let st = fmi2GetFMUstate(c, &mut s);
                        if st == fmi2Status::fmi2OK {
                            states.push(State {
                                s,
                                owner: k,
                                step: inst.step,
                            });
                        } else {
                            assert!(s.is_null());
                        }
                        st
                    }
                }
                17 => {
                    if states.is_empty() {
                        continue;
                    }
                    let j = b.u8() as usize % states.len();
                    let s = fmi2SetFMUstate(c, states[j].s);
                    if s == fmi2Status::fmi2OK {
                        inst.step = inst.step.union(states[j].step);
                        let mut t = inst.t;
                        let _ = fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t);
                        inst.t = t;
                    }
                    s
                }
                18 => {
                    if states.is_empty() {
                        continue;
                    }
                    let j = b.u8() as usize % states.len();
                    let mut s = states[j].s;
                    let st = fmi2FreeFMUstate(c, &mut s);
                    if st == fmi2Status::fmi2OK {
                        assert!(
                            s.is_null() && states[j].owner == k,
                            "freed a state of another instance"
                        );
                        states.swap_remove(j);
                    }
                    st
                }
                19 => {
                    if states.is_empty() {
                        continue;
                    }
                    let j = b.u8() as usize % states.len();
                    let mut size = 0;
                    let st = fmi2SerializedFMUstateSize(c, states[j].s, &mut size);
                    if st != fmi2Status::fmi2OK {
                        st
                    } else {
                        // the announced size, a smaller buffer (refused) or a larger one
                        // (filled up to `size`, the rest untouched)
                        let n = match b.u8() % 8 {
                            0 => size.saturating_sub(1 + b.u8() as usize % 4),
                            1 => size + 1 + b.u8() as usize,
                            _ => size,
                        };
                        let mut img = vec![0xa5u8; n];
                        let st = fmi2SerializeFMUstate(
                            c,
                            states[j].s,
                            img.as_mut_ptr() as *mut c_char,
                            n,
                        );
                        assert_eq!(st == fmi2Status::fmi2OK, n >= size, "size {size}, buffer {n}");
                        if st == fmi2Status::fmi2OK {
                            assert!(img[size..].iter().all(|&x| x == 0xa5), "wrote past the state");
                            img.truncate(size);
                            if images.len() < 8 {
                                images.push((img, states[j].step));
                            }
                        }
                        st
                    }
                }
                20 => {
                    // DeSerialize an image (maybe corrupted) into a new or an existing state
                    let (mut img, step) = if images.is_empty() || b.u8() % 4 == 0 {
                        (b.take(64).to_vec(), Steps::ANY)
                    } else {
                        images[b.u8() as usize % images.len()].clone()
                    };
                    if !img.is_empty() && b.u8() % 2 == 0 {
                        let at = b.u8() as usize % img.len();
                        img[at] ^= b.u8();
                    }
                    if !states.is_empty() && b.u8() % 2 == 0 {
                        let j = b.u8() as usize % states.len();
                        let mut s = states[j].s;
                        let st = fmi2DeSerializeFMUstate(
                            c,
                            img.as_ptr() as *const c_char,
                            img.len(),
                            &mut s,
                        );
                        if st == fmi2Status::fmi2OK {
                            states[j].step = states[j].step.union(step);
                        }
                        st
                    } else {
                        let mut s: fmi2FMUstate = null_mut();
                        let st = fmi2DeSerializeFMUstate(
                            c,
                            img.as_ptr() as *const c_char,
                            img.len(),
                            &mut s,
                        );
                        if st == fmi2Status::fmi2OK {
                            states.push(State { s, owner: k, step });
                        }
                        st
                    }
                }
                21 => {
                    let kind = if b.u8() % 4 == 0 {
                        b.u32() as i32
                    } else {
                        (b.u8() % 4) as i32
                    };
                    let mut st = fmi2Status::fmi2OK;
                    let mut r = 0.0;
                    let mut i = 0;
                    let mut s: fmi2String = null();
                    match b.u8() % 5 {
                        0 => fmi2GetStatus(c, kind, &mut st),
                        1 => fmi2GetRealStatus(c, kind, &mut r),
                        2 => fmi2GetIntegerStatus(c, kind, &mut i),
                        3 => fmi2GetBooleanStatus(c, kind, &mut i),
                        _ => fmi2GetStringStatus(c, kind, &mut s),
                    }
                }
                22 => {
                    let n = (b.u8() % 5) as usize;
                    fmi2SetDebugLogging(c, b.u8() as i32 % 3, n, cats.as_ptr())
                }
                _ => {
                    // the derivative functions: mostly the model's own references and
                    // orders 0..3, sometimes empty calls
                    let n = (b.u8() % 4) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| b.vr(inst.n)).collect();
                    let orders: Vec<i32> = (0..n)
                        .map(|_| match b.u8() % 8 {
                            0 => b.u32() as i32,
                            k => i32::from(k % 4),
                        })
                        .collect();
                    match b.u8() % 4 {
                        0 => fmi2CancelStep(c),
                        1 => {
                            let m = (b.u8() % 4) as usize;
                            let known: Vec<u32> = (0..m).map(|_| b.vr(inst.n)).collect();
                            let dv: Vec<f64> = (0..m).map(|_| b.f64()).collect();
                            let mut out = vec![0.0; n];
                            let s = fmi2GetDirectionalDerivative(
                                c,
                                vrs.as_ptr(),
                                n,
                                known.as_ptr(),
                                m,
                                dv.as_ptr(),
                                out.as_mut_ptr(),
                            );
                            if s == fmi2Status::fmi2OK {
                                let finite_seed = dv.iter().all(|x| x.is_finite());
                                assert!(
                                    !finite_seed || out.iter().all(|x| x.is_finite()),
                                    "directional derivative not finite with fmi2OK: {out:?}"
                                );
                            }
                            if s == fmi2Status::fmi2OK && b.u8() % 2 == 0 {
                                // in place: one buffer for the seed and the result (as
                                // long as the longer of the two), the same result
                                let mut buf = dv.clone();
                                buf.resize(n.max(m), 0.0);
                                let s2 = fmi2GetDirectionalDerivative(
                                    c,
                                    vrs.as_ptr(),
                                    n,
                                    known.as_ptr(),
                                    m,
                                    buf.as_ptr(),
                                    buf.as_mut_ptr(),
                                );
                                assert_eq!(s2, s, "in-place directional derivative: status");
                                let same = out.iter().zip(&buf).all(|(x, y)| x.to_bits() == y.to_bits());
                                assert!(same, "in-place directional derivative: {out:?} vs {buf:?}");
                            }
                            s
                        }
                        2 => {
                            let v: Vec<f64> = (0..n).map(|_| b.f64()).collect();
                            fmi2SetRealInputDerivatives(
                                c,
                                vrs.as_ptr(),
                                n,
                                orders.as_ptr(),
                                v.as_ptr(),
                            )
                        }
                        _ => {
                            let mut v = vec![0.0; n];
                            let s = fmi2GetRealOutputDerivatives(
                                c,
                                vrs.as_ptr(),
                                n,
                                orders.as_ptr(),
                                v.as_mut_ptr(),
                            );
                            if s == fmi2Status::fmi2OK {
                                assert!(
                                    v.iter().all(|x| x.is_finite()),
                                    "non-finite output derivative with fmi2OK: {vrs:?} {v:?}"
                                );
                                if b.u8() % 2 == 0 {
                                    // the references in the first half of the value
                                    // buffer, the orders in the second: the same values
                                    let mut buf = vec![0u64; n];
                                    let p = buf.as_mut_ptr() as *mut u32;
                                    for i in 0..n {
                                        p.add(i).write(vrs[i]);
                                        p.add(n + i).write(orders[i] as u32);
                                    }
                                    let s2 = fmi2GetRealOutputDerivatives(
                                        c,
                                        p,
                                        n,
                                        p.add(n) as *const i32,
                                        buf.as_mut_ptr() as *mut f64,
                                    );
                                    assert_eq!(s2, s, "aliased output derivatives: status");
                                    let same = v.iter().zip(&buf).all(|(x, y)| x.to_bits() == *y);
                                    assert!(same, "aliased output derivatives: {v:?} vs {buf:?}");
                                }
                            }
                            s
                        }
                    }
                }
            }
        };
        assert!(valid_status(status), "op {op}: status {}", status as i32);
        if status == fmi2Status::fmi2Error {
            assert!(
                errors_logged() > errors_before,
                "op {op} on model {} returned fmi2Error without a message",
                inst.model
            );
        }
    }
    for inst in slots.into_iter().flatten() {
        // SAFETY: live instance, freed once (frees the states it owns).
        unsafe { fmi2FreeInstance(inst.c) };
    }
});
