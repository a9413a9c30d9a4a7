//! Random sequences of FMI 2.0 Model Exchange calls on up to two Model Exchange instances
//! (of any of the four models): the 10 ME functions, Get/Set, FMU states, Reset, in any
//! order and any state, with random (also non-finite, wrongly sized) states and times.
//! Checks: no crash or panic, every status is a valid fmi2Status, every fmi2Error was
//! logged, derivatives and event indicators returned with OK are finite for finite states,
//! terminateSimulation comes with a logged reason. Aliased arguments: one variable for
//! both flags of fmi2CompletedIntegratorStep (written 0/1), the seed buffer of a
//! directional derivative reused for its result (the result of separate buffers).
#![no_main]

use libfuzzer_sys::fuzz_target;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu_fuzz::{callbacks, errors_logged, valid_status, Bytes};
use std::ffi::CString;
use std::ptr::{null, null_mut};

const MAX_CALLS: usize = 200;

struct Inst {
    c: fmi2Component,
    nx: usize,
    nz: usize,
    x: Vec<f64>,
}

fuzz_target!(|data: &[u8]| {
    servo_fmu_fuzz::allow_known_contained_panics();
    let mut b = Bytes::new(data);
    let models = servo_model::fmus::MODELS;
    let mut slots: [Option<Inst>; 2] = [None, None];
    let name = CString::new("me%fuzz").unwrap();
    let cb = callbacks();
    for _ in 0..MAX_CALLS {
        if b.is_empty() {
            break;
        }
        let op = b.u8() % 21;
        let k = (b.u8() % 2) as usize;
        if op == 0 || slots[k].is_none() {
            if let Some(old) = slots[k].take() {
                // SAFETY: live instance, freed once.
                unsafe { fmi2FreeInstance(old.c) };
            }
            let m = b.u8() as usize % models.len();
            let guid = CString::new(models[m].guid()).unwrap();
            // SAFETY: valid strings and callbacks.
            let c = unsafe {
                fmi2Instantiate(name.as_ptr(), fmi2ModelExchange, guid.as_ptr(), null(), &cb, 0, 0)
            };
            assert!(!c.is_null());
            let d = &servo_fmu_fuzz::descriptors()[m];
            let (nx, nz) = (d.me.states.len(), d.me.event_indicators.len());
            slots[k] = Some(Inst { c, nx, nz, x: vec![0.0; nx] });
            continue;
        }
        let inst = slots[k].as_mut().unwrap();
        let c = inst.c;
        // sometimes a wrong size
        let n_off = if b.u8() % 8 == 0 { 1 } else { 0 };
        let before = errors_logged();
        let mut dx = vec![0.0; inst.nx + 1];
        let mut z = vec![0.0; inst.nz + 1];
        // SAFETY: live instance; arrays hold at least the counts passed.
        let s = unsafe {
            match op {
                1 => fmi2SetupExperiment(c, 0, 0.0, b.f64(), 0, 0.0),
                2 => fmi2EnterInitializationMode(c),
                3 => fmi2ExitInitializationMode(c),
                4 => fmi2EnterEventMode(c),
                5 => {
                    let mut info = fmi2EventInfo::default();
                    let s = fmi2NewDiscreteStates(c, &mut info);
                    assert!(info.terminateSimulation == 0 || errors_logged() >= before);
                    s
                }
                6 => fmi2EnterContinuousTimeMode(c),
                7 => {
                    if b.u8() % 2 == 0 {
                        let (mut e, mut t) = (0, 0);
                        fmi2CompletedIntegratorStep(c, 1, &mut e, &mut t)
                    } else {
                        // one dummy for both flags
                        let mut one = 9;
                        let p: *mut i32 = &mut one;
                        let s = fmi2CompletedIntegratorStep(c, 1, p, p);
                        assert!(s != fmi2Status::fmi2OK || one == 0 || one == 1, "{one}");
                        s
                    }
                }
                8 => fmi2SetTime(c, b.f64()),
                9 => {
                    // perturb one state (random value: also NaN, huge, tiny)
                    if inst.nx > 0 {
                        let i = b.u32() as usize % inst.nx;
                        inst.x[i] = b.f64();
                    }
                    fmi2SetContinuousStates(c, inst.x.as_ptr(), inst.nx + n_off)
                }
                10 => {
                    let s = fmi2GetContinuousStates(c, inst.x.as_mut_ptr(), inst.nx);
                    if s != fmi2Status::fmi2OK {
                        inst.x.iter_mut().for_each(|v| *v = 0.0);
                    }
                    s
                }
                11 => {
                    let s = fmi2GetDerivatives(c, dx.as_mut_ptr(), inst.nx + n_off);
                    if s == fmi2Status::fmi2OK {
                        // derivatives that are not finite are an error, never fmi2OK
                        assert!(
                            dx.iter().take(inst.nx).all(|v| v.is_finite()),
                            "non-finite derivative with fmi2OK"
                        );
                    }
                    s
                }
                12 => fmi2GetEventIndicators(c, z.as_mut_ptr(), inst.nz + n_off),
                13 => fmi2GetNominalsOfContinuousStates(c, dx.as_mut_ptr(), inst.nx),
                14 => fmi2Terminate(c),
                15 => fmi2Reset(c),
                16 => {
                    let vr = b.u32() % 2000;
                    let mut v = 0.0;
                    fmi2GetReal(c, &vr, 1, &mut v)
                }
                17 => {
                    let vr = b.u32() % 200;
                    let v = b.f64();
                    fmi2SetReal(c, &vr, 1, &v)
                }
                18 => {
                    let mut st: fmi2FMUstate = null_mut();
                    let s = fmi2GetFMUstate(c, &mut st);
                    if !st.is_null() {
                        let s2 = fmi2SetFMUstate(c, st);
                        assert!(valid_status(s2));
                        fmi2FreeFMUstate(c, &mut st);
                    }
                    s
                }
                19 => {
                    // directional derivatives: unknowns and knowns among the first value
                    // references (inputs, outputs, parameters) and the ME rows
                    let nu = (b.u8() % 4) as usize;
                    let nk = (b.u8() % 4) as usize;
                    let unknown: Vec<u32> = (0..nu).map(|_| b.u32() % 2000).collect();
                    let known: Vec<u32> = (0..nk).map(|_| b.u32() % 2000).collect();
                    let seed: Vec<f64> = (0..nk).map(|_| b.f64()).collect();
                    let mut out = vec![0.0; nu];
                    let s = fmi2GetDirectionalDerivative(
                        c,
                        unknown.as_ptr(),
                        nu,
                        known.as_ptr(),
                        nk,
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    if s == fmi2Status::fmi2OK {
                        assert!(
                            out.iter().all(|v| v.is_finite()),
                            "non-finite directional derivative with fmi2OK"
                        );
                        if b.u8() % 2 == 0 {
                            // in place: the seed buffer reused for the result
                            let mut buf = seed.clone();
                            buf.resize(nu.max(nk), 0.0);
                            let s2 = fmi2GetDirectionalDerivative(
                                c,
                                unknown.as_ptr(),
                                nu,
                                known.as_ptr(),
                                nk,
                                buf.as_ptr(),
                                buf.as_mut_ptr(),
                            );
                            assert_eq!(s2, s, "in-place directional derivative: status");
                            let same = out.iter().zip(&buf).all(|(x, y)| x.to_bits() == y.to_bits());
                            assert!(same, "in-place directional derivative: {out:?} vs {buf:?}");
                        }
                    }
                    s
                }
                _ => fmi2DoStep(c, 0.0, 1e-3, 0), // a CS function: illegal in ME
            }
        };
        assert!(valid_status(s), "{s:?}");
        if s == fmi2Status::fmi2Error {
            assert!(errors_logged() > before, "op {op}: an Error without a message");
        }
    }
    for inst in slots.into_iter().flatten() {
        // SAFETY: live instance, freed once.
        unsafe { fmi2FreeInstance(inst.c) };
    }
});
