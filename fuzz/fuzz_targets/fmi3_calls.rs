//! Random sequences of FMI 3.0 calls with random arguments on up to two instances (any of
//! the four models, Co-Simulation with or without Event Mode and early return, or Model
//! Exchange), in-process. Checks: no crash or panic, every status is a valid fmi3Status,
//! every fmi3Error of a live instance was logged, every message has a declared category
//! (the recording logger aborts otherwise), a step that returned OK leaves finite outputs
//! and a `lastSuccessfulTime` within the step, Booleans are written as 0/1. Also
//! Configuration Mode with random grids (the structural parameters, UInt64; mostly small
//! grids, sometimes the edges 0, 257, u64::MAX) and array Gets of random sizes; the state
//! vector's size is asked of the instance (it follows the grid). Aliased arguments: one
//! variable for every flag of fmi3DoStep, fmi3UpdateDiscreteStates and
//! fmi3CompletedIntegratorStep (written 0/1), the seed buffer of a directional or adjoint
//! derivative reused for its result (the result of separate buffers), value references
//! inside the value buffer of a Get (the values of separate arrays); serialize buffers
//! smaller (refused) or larger (filled up to the state's size) than the state; lists that
//! repeat an array's value reference thousands of times (refused by the sizes, with an
//! allocation bounded by nValues).
//!
//! The work is bounded: the harness never sets `solver.step` (Set calls skip its value
//! reference), and steps are at most 0.1 s (1e3 internal steps of the default 1e-4 s).
#![no_main]

use libfuzzer_sys::fuzz_target;
use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_me, Log3};
use servo_fmu::fmi3::types::*;
use servo_fmu::fmi3::*;
use servo_model::variables::{Causality, VarType};
use servo_fmu_fuzz::Bytes;
use std::ptr::null_mut;
use std::sync::LazyLock;

static LOG: LazyLock<Log3> = LazyLock::new(Log3::counting);

struct Inst {
    c: fmi3Instance,
    model: usize,
    outputs: Vec<u32>,
    n_vr: u32,
    skip: Option<u32>,
    t: f64,
    states: Vec<fmi3FMUState>,
}

const STEPS: [f64; 8] = [1e-4, 1e-3, 1e-2, 0.1, 0.0, -1e-3, f64::NAN, 1e300];

fn valid(s: fmi3Status) -> bool {
    (0..=4).contains(&(s as i32))
}

/// The number of continuous states the instance lists now (0 where it cannot say).
fn listed_states(c: fmi3Instance) -> usize {
    let mut n = 0;
    // SAFETY: live instance; a writable out-pointer.
    let s = unsafe { fmi3GetNumberOfContinuousStates(c, &mut n) };
    if s == fmi3Status::fmi3OK {
        n
    } else {
        0
    }
}

fuzz_target!(|data: &[u8]| {
    servo_fmu_fuzz::allow_known_contained_panics();
    let mut b = Bytes::new(data);
    let models = servo_model::fmus::MODELS;
    let descs = servo_fmu_fuzz::descriptors();
    let mut slots: [Option<Inst>; 2] = [None, None];
    let mut images: Vec<Vec<u8>> = Vec::new();
    for _ in 0..150 {
        if b.is_empty() {
            break;
        }
        let op = b.u8() % 22;
        let k = (b.u8() % 2) as usize;
        if op == 0 {
            if let Some(old) = slots[k].take() {
                // SAFETY: live instance, freed once (with its states).
                unsafe { fmi3FreeInstance(old.c) };
            }
            let m = b.u8() as usize % models.len();
            let kind = b.u8() % 4;
            let c = if kind == 3 {
                instantiate_me(&models[m], &LOG)
            } else {
                instantiate_cs(&models[m], &LOG, kind >= 1, kind == 2)
            };
            assert!(!c.is_null());
            let d = &descs[m];
            let tv = d.trailing_vrs();
            slots[k] = Some(Inst {
                c,
                model: m,
                outputs: d
                    .variables
                    .iter()
                    .filter(|v| {
                        v.var_type == VarType::Real && v.meta.causality == Causality::Output
                    })
                    .map(|v| v.vr)
                    .collect(),
                n_vr: tv.first_event_indicator + tv.event_indicators + 2,
                skip: d
                    .variables
                    .iter()
                    .find(|v| v.meta.name == "solver.step")
                    .map(|v| v.vr),
                t: 0.0,
                states: Vec::new(),
            });
            continue;
        }
        let Some(inst) = slots[k].as_mut() else {
            continue;
        };
        let c = inst.c;
        let errors_before = LOG.errors();
        let vr = {
            let r = b.u32() % inst.n_vr;
            if Some(r) == inst.skip {
                0
            } else {
                r
            }
        };
        // SAFETY (every call below): `c` is a live instance of this library; every array
        // and out-pointer holds at least the count passed with it.
        let st = unsafe {
            match op {
                1 => fmi3EnterInitializationMode(c, b.u8() % 2, 1e-6, 0.0, b.u8() % 2, 10.0),
                2 => fmi3ExitInitializationMode(c),
                3 => {
                    let h = STEPS[b.u8() as usize % STEPS.len()];
                    let (mut e, mut term, mut early, mut last) = (9, 9, 9, f64::NAN);
                    let s = if b.u8() % 4 == 0 {
                        // one dummy for the three flags
                        let p: *mut u8 = &mut e;
                        let s = fmi3DoStep(c, inst.t, h, 0, p, p, p, &mut last);
                        (term, early) = (e, e);
                        s
                    } else {
                        fmi3DoStep(c, inst.t, h, 0, &mut e, &mut term, &mut early, &mut last)
                    };
                    assert!(e <= 1 && term <= 1 && early <= 1);
                    if s == fmi3Status::fmi3OK {
                        assert!(last > inst.t - 1e-9 && last <= inst.t + h + 1e-9, "{last}");
                        inst.t = last;
                        let mut v = vec![0.0; inst.outputs.len()];
                        let g = fmi3GetFloat64(
                            c,
                            inst.outputs.as_ptr(),
                            v.len(),
                            v.as_mut_ptr(),
                            v.len(),
                        );
                        if g == fmi3Status::fmi3OK {
                            assert!(v.iter().all(|x| x.is_finite()));
                        }
                    }
                    s
                }
                4 => {
                    let mut v = [0.0; 2];
                    let n = (b.u8() % 3) as usize;
                    fmi3GetFloat64(c, [vr, vr].as_ptr(), n.min(2), v.as_mut_ptr(), n.min(2))
                }
                5 => {
                    let x = f64::from_bits(b.u64());
                    fmi3SetFloat64(c, [vr].as_ptr(), 1, [x].as_ptr(), 1)
                }
                6 => fmi3EnterEventMode(c),
                7 => {
                    let mut f = [9u8; 5];
                    let mut next = 0.0;
                    if b.u8() % 4 == 0 {
                        // one dummy for the five flags
                        let p: *mut u8 = &mut f[0];
                        let s = fmi3UpdateDiscreteStates(c, p, p, p, p, p, &mut next);
                        assert!(f[0] <= 1 || s != fmi3Status::fmi3OK);
                        s
                    } else {
                        let [a, bb, cc, dd, ee] = &mut f;
                        let s = fmi3UpdateDiscreteStates(c, a, bb, cc, dd, ee, &mut next);
                        assert!(f.iter().all(|x| *x <= 1) || s != fmi3Status::fmi3OK);
                        s
                    }
                }
                8 => fmi3EnterStepMode(c),
                9 => fmi3EnterContinuousTimeMode(c),
                10 => {
                    let t = [0.0, 0.01, 1.0, f64::NAN][b.u8() as usize % 4];
                    inst.t = if t.is_finite() { t } else { inst.t };
                    fmi3SetTime(c, t)
                }
                11 => {
                    let n = listed_states(c);
                    let mut x = vec![0.0; n];
                    let s = fmi3GetContinuousStates(c, x.as_mut_ptr(), n);
                    if n > 0 {
                        let i = b.u8() as usize % n;
                        x[i] = f64::from_bits(b.u64());
                    }
                    let len = if b.u8() % 8 == 0 { n + 1 } else { n };
                    x.push(0.0);
                    let _ = s; // in a state without states: an error, logged
                    fmi3SetContinuousStates(c, x.as_ptr(), len)
                }
                12 => {
                    let n = listed_states(c);
                    let mut dx = vec![0.0; n];
                    fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), n)
                }
                13 => {
                    let m = descs[inst.model].me.event_indicators.len();
                    let mut z = vec![0.0; m];
                    fmi3GetEventIndicators(c, z.as_mut_ptr(), m)
                }
                14 => {
                    let (mut e, mut term) = (9, 9);
                    if b.u8() % 2 == 0 {
                        let p: *mut u8 = &mut e;
                        let s = fmi3CompletedIntegratorStep(c, 1, p, p);
                        assert!(e <= 1 || s != fmi3Status::fmi3OK);
                        s
                    } else {
                        fmi3CompletedIntegratorStep(c, 1, &mut e, &mut term)
                    }
                }
                15 => {
                    let mut s: fmi3FMUState = null_mut();
                    let r = fmi3GetFMUState(c, &mut s);
                    if r == fmi3Status::fmi3OK {
                        let mut size = 0;
                        if fmi3SerializedFMUStateSize(c, s, &mut size) == fmi3Status::fmi3OK {
                            // the announced size, a smaller buffer (refused) or a larger
                            // one (filled up to `size`, the rest untouched)
                            let n = match b.u8() % 8 {
                                0 => size.saturating_sub(1 + b.u8() as usize % 4),
                                1 => size + 1 + b.u8() as usize,
                                _ => size,
                            };
                            let mut buf = vec![0xa5u8; n];
                            let r = fmi3SerializeFMUState(c, s, buf.as_mut_ptr(), n);
                            assert_eq!(r == fmi3Status::fmi3OK, n >= size, "size {size}, buffer {n}");
                            if r == fmi3Status::fmi3OK {
                                assert!(buf[size..].iter().all(|&x| x == 0xa5));
                                buf.truncate(size);
                                images.push(buf);
                            }
                        }
                        inst.states.push(s);
                    }
                    r
                }
                16 => match inst.states.last() {
                    Some(&s) => fmi3SetFMUState(c, s),
                    None => fmi3Status::fmi3OK,
                },
                17 => match images.pop() {
                    Some(mut img) => {
                        if !img.is_empty() && b.u8() % 4 == 0 {
                            let i = b.u32() as usize % img.len();
                            img[i] ^= b.u8() | 1;
                        }
                        let mut s: fmi3FMUState = null_mut();
                        let r = fmi3DeserializeFMUState(c, img.as_ptr(), img.len(), &mut s);
                        if r == fmi3Status::fmi3OK {
                            inst.states.push(s);
                        }
                        r
                    }
                    None => fmi3Status::fmi3OK,
                },
                18 => {
                    let n = (b.u8() % 3) as usize;
                    let known = [vr; 2];
                    let unknown = [inst.outputs.first().copied().unwrap_or(0); 2];
                    let seed = [f64::from_bits(b.u64()), 1.0];
                    let mut out = [0.0; 2];
                    let adjoint = b.u8() % 2 == 1;
                    let s = if !adjoint {
                        fmi3GetDirectionalDerivative(
                            c,
                            unknown.as_ptr(),
                            n.min(2),
                            known.as_ptr(),
                            n.min(2),
                            seed.as_ptr(),
                            n.min(2),
                            out.as_mut_ptr(),
                            n.min(2),
                        )
                    } else {
                        fmi3GetAdjointDerivative(
                            c,
                            unknown.as_ptr(),
                            n.min(2),
                            known.as_ptr(),
                            n.min(2),
                            seed.as_ptr(),
                            n.min(2),
                            out.as_mut_ptr(),
                            n.min(2),
                        )
                    };
                    if s == fmi3Status::fmi3OK && b.u8() % 2 == 0 {
                        // in place: the seed buffer reused for the sensitivity
                        let mut buf = seed;
                        let f = if adjoint {
                            fmi3GetAdjointDerivative
                        } else {
                            fmi3GetDirectionalDerivative
                        };
                        let m = n.min(2);
                        let p = buf.as_mut_ptr();
                        let s2 = f(c, unknown.as_ptr(), m, known.as_ptr(), m, p, m, p, m);
                        assert_eq!(s2, s, "in-place derivative: status");
                        let same = out[..m].iter().zip(&buf).all(|(x, y)| x.to_bits() == y.to_bits());
                        assert!(same, "in-place derivative: {out:?} vs {buf:?}");
                    }
                    s
                }
                19 => {
                    let grids: Vec<u32> = ["net.grid1", "net.grid2", "net.grid3"]
                        .iter()
                        .filter_map(|n| {
                            descs[inst.model]
                                .variables
                                .iter()
                                .find(|v| v.meta.name == *n)
                                .map(|v| v.vr)
                        })
                        .collect();
                    match b.u8() % 4 {
                        0 => fmi3EnterConfigurationMode(c),
                        1 => fmi3ExitConfigurationMode(c),
                        _ => {
                            let pick = |x: u8| match x % 16 {
                                0 => 0,
                                1 => 257,
                                2 => u64::MAX,
                                x => u64::from(x % 4 + 1),
                            };
                            let v = [pick(b.u8()), pick(b.u8()), pick(b.u8())];
                            let n = grids.len().min((b.u8() % 4) as usize);
                            let vrs = if grids.is_empty() {
                                vec![vr; n]
                            } else {
                                grids[..n].to_vec()
                            };
                            fmi3SetUInt64(c, vrs.as_ptr(), n, v.as_ptr(), n)
                        }
                    }
                }
                20 => match b.u8() % 4 {
                    0 => {
                        // a list repeating one value reference (an array's, say) up to
                        // 16 320 times with a small nValues: refused by the sizes, nothing
                        // expanded beyond nValues
                        let reps = 1 + b.u8() as usize * 64;
                        let list = vec![vr; reps];
                        let n = b.u8() as usize;
                        let mut v = vec![0.0; n];
                        fmi3GetFloat64(c, list.as_ptr(), reps, v.as_mut_ptr(), n)
                    }
                    1 => {
                        // the value references inside the value buffer: the values of
                        // separate arrays
                        let mut sep = [0.0; 2];
                        let s = fmi3GetFloat64(c, [vr, vr].as_ptr(), 2, sep.as_mut_ptr(), 2);
                        if (s as i32) <= 1 {
                            let mut buf = [0u64; 2];
                            let p = buf.as_mut_ptr() as *mut u32;
                            p.write(vr);
                            p.add(1).write(vr);
                            let s2 = fmi3GetFloat64(c, p, 2, buf.as_mut_ptr() as *mut f64, 2);
                            assert_eq!(s2, s, "aliased Get: status");
                            assert!(sep.iter().zip(&buf).all(|(x, y)| x.to_bits() == *y));
                        }
                        s
                    }
                    _ => {
                        // an array (or anything) with a random nValues
                        let n = b.u8() as usize + (b.u8() % 4) as usize * 256;
                        let mut v = vec![0.0; n];
                        fmi3GetFloat64(c, [vr].as_ptr(), 1, v.as_mut_ptr(), n)
                    }
                },
                _ => match b.u8() % 4 {
                    0 => fmi3Terminate(c),
                    1 => fmi3Reset(c),
                    2 => {
                        let mut x = [0u8; 1];
                        fmi3GetBoolean(c, [vr].as_ptr(), 1, x.as_mut_ptr(), 1)
                    }
                    _ => {
                        let mut x = [0i64; 1];
                        fmi3GetInt64(c, [vr].as_ptr(), 1, x.as_mut_ptr(), 1)
                    }
                },
            }
        };
        assert!(valid(st));
        if st == fmi3Status::fmi3Error {
            assert!(
                LOG.errors() > errors_before,
                "op {op}: fmi3Error without a message"
            );
        }
    }
    for inst in slots.into_iter().flatten() {
        // SAFETY: live instance, freed once (with the states it owns).
        unsafe { fmi3FreeInstance(inst.c) };
    }
});
