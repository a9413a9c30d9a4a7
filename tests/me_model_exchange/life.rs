//! The life cycle on every FMU, derivatives against the Co-Simulation right-hand side, FMU states and images, reset, instances on threads.

use super::*;

#[test]
fn life_cycle_on_every_fmu() {
    for &e in archives() {
        let mut inst = Inst::me(e);
        assert!(inst.nx() > 0 && inst.nz() > 0, "{}", inst.id());
        inst.init();
        inst.enter_ctm();
        let x = inst.states();
        assert!(x.iter().all(|v| v.is_finite()), "{}", inst.id());
        let d = inst.derivatives();
        assert!(d.iter().all(|v| v.is_finite()), "{}", inst.id());
        let z = inst.indicators();
        assert!(z.iter().all(|v| v.is_finite()), "{}: {z:?}", inst.id());
        // nominals: positive, from the XML
        let mut n = vec![0.0; inst.nx()];
        // SAFETY: room for nx values.
        assert_eq!(
            unsafe { fmi2GetNominalsOfContinuousStates(inst.c, n.as_mut_ptr(), n.len()) },
            OK
        );
        for (k, s) in inst.desc.me.states.iter().enumerate() {
            assert_eq!(n[k], s.nominal);
            assert!(s.nominal > 0.0);
        }
        // the state variables read the same values as GetContinuousStates, the
        // derivative variables the same as GetDerivatives
        let svr: Vec<u32> = inst.desc.me.states.iter().map(|s| s.state_vr).collect();
        let dvr: Vec<u32> = inst
            .desc
            .me
            .states
            .iter()
            .map(|s| s.derivative_vr)
            .collect();
        assert_eq!(inst.reals(&svr), x, "{}", inst.id());
        assert_eq!(inst.reals(&dvr), d, "{}", inst.id());
        // wrong sizes are refused with the count in the message
        let mut short = vec![0.0; inst.nx() - 1];
        // SAFETY: room for nx - 1 values.
        let s = unsafe { fmi2GetDerivatives(inst.c, short.as_mut_ptr(), short.len()) };
        assert_eq!(s, ERROR);
        assert!(
            inst.rec.contains(&format!(
                "fmi2GetDerivatives: nx = {}, but this model has {} continuous states",
                inst.nx() - 1,
                inst.nx()
            )),
            "{:?}",
            inst.rec.all()
        );
        // SAFETY: live instance (Error state: Reset is legal).
        assert_eq!(unsafe { fmi2Reset(inst.c) }, OK);
        inst.init();
        inst.enter_ctm();
        // a NaN state is refused and names the state
        let mut bad = inst.states();
        bad[0] = f64::NAN;
        assert_eq!(inst.set_states(&bad), ERROR);
        let name = inst.desc.variables[inst.desc.me.states[0].state_vr as usize]
            .meta
            .name;
        assert!(
            inst.rec.contains(&format!("x[0] ({name}) = NaN")),
            "{:?}",
            inst.rec.all()
        );
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2Reset(inst.c), OK);
        }
        inst.init();
        inst.enter_ctm();
        let (t, stopped) = inst.euler(0.0, 1e-5, 20);
        assert!(!stopped, "{}: {:?}", inst.id(), inst.rec.all());
        assert!((t - 2e-4).abs() < 1e-12);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2EnterEventMode(inst.c), OK);
            assert_eq!(fmi2Terminate(inst.c), OK);
        }
        let out: Vec<u32> = inst
            .desc
            .variables
            .iter()
            .filter(|v| {
                v.meta.causality == servo_model::variables::Causality::Output
                    && v.var_type == servo_model::variables::VarType::Real
            })
            .map(|v| v.vr)
            .collect();
        assert!(
            inst.reals(&out).iter().all(|v| v.is_finite()),
            "{}",
            inst.id()
        );
    }
}

// ===== derivatives = the Co-Simulation right-hand side =====================================

/// One CS step of h from the start (one internal RK4 step) moves the states by h times the
/// ME derivative, up to O(h^2 |f'| ) and rounding.
#[test]
fn derivatives_are_the_cs_right_hand_side() {
    for &e in archives() {
        let mut me = Inst::me(e);
        me.init();
        me.enter_ctm();
        let x0 = me.states();
        let d = me.derivatives();
        let svr: Vec<u32> = me.desc.me.states.iter().map(|s| s.state_vr).collect();
        let mut cs = Inst::new(e, fmi2CoSimulation);
        cs.init();
        assert_eq!(cs.reals(&svr), x0, "{}: same start state", me.id());
        let h = 1e-8;
        // SAFETY: live instance.
        let s = unsafe { fmi2DoStep(cs.c, 0.0, h, 0) };
        assert!(s <= WARNING, "{:?}", cs.rec.all());
        let x1 = cs.reals(&svr);
        // the derivative one Euler step later: RK4 differs from h f(x0) by about
        // h (f(x0 + h f) - f(x0))/2
        me.set_time(h);
        let xe: Vec<f64> = x0.iter().zip(&d).map(|(a, b)| a + h * b).collect();
        assert_eq!(me.set_states(&xe), OK);
        let d1 = me.derivatives();
        let mut checked = 0;
        for k in 0..x0.len() {
            let fd = (x1[k] - x0[k]) / h;
            // second-order term, relative 1e-6, and rounding of x (eps |x| / h)
            // (+ 1e-9 nominal per second for higher orders at a state at rest)
            let nominal = me.desc.me.states[k].nominal;
            let tol =
                (d1[k] - d[k]).abs() + 1e-6 * d[k].abs() + 4e-16 * x0[k].abs() / h + 1e-9 * nominal;
            assert!(
                (fd - d[k]).abs() <= tol,
                "{} state {k}: CS (x1 - x0)/h = {fd:e}, ME derivative {:e}",
                me.id(),
                d[k]
            );
            if d[k] != 0.0 {
                checked += 1;
            }
        }
        assert!(checked > 0, "{}: all derivatives zero", me.id());
    }
}

// ===== FMU states, serialization, reset ====================================================

#[test]
fn fmu_states_and_images_in_model_exchange() {
    for &e in archives() {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        inst.euler(0.0, 1e-5, 5);
        let x = inst.states();
        let d = inst.derivatives();
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: live instance; slot.
        assert_eq!(unsafe { fmi2GetFMUstate(inst.c, &mut s) }, OK);
        let mut size = 0;
        // SAFETY: live state.
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(inst.c, s, &mut size) },
            OK
        );
        let mut image = vec![0u8; size];
        // SAFETY: `size` bytes.
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(inst.c, s, image.as_mut_ptr() as *mut c_char, size) },
            OK
        );
        inst.euler(5e-5, 1e-5, 5);
        assert_ne!(inst.states(), x);
        // SAFETY: live state.
        assert_eq!(unsafe { fmi2SetFMUstate(inst.c, s) }, OK);
        assert_eq!(inst.states(), x, "{}", inst.id());
        assert_eq!(inst.derivatives(), d);
        // still in continuous-time mode
        inst.set_time(5e-5);
        // a fresh ME instance restores the image
        let mut other = Inst::me(e);
        let mut s2: fmi2FMUstate = null_mut();
        // SAFETY: `size` bytes; slot.
        assert_eq!(
            unsafe {
                fmi2DeSerializeFMUstate(other.c, image.as_ptr() as *const c_char, size, &mut s2)
            },
            OK
        );
        // SAFETY: live state.
        assert_eq!(unsafe { fmi2SetFMUstate(other.c, s2) }, OK);
        assert_eq!(other.states(), x);
        assert_eq!(other.derivatives(), d);
        // a Co-Simulation instance refuses the ME state
        let cs = Inst::new(e, fmi2CoSimulation);
        let mut s3: fmi2FMUstate = null_mut();
        // SAFETY: `size` bytes; slot.
        unsafe {
            fmi2DeSerializeFMUstate(cs.c, image.as_ptr() as *const c_char, size, &mut s3);
        }
        if !s3.is_null() {
            // SAFETY: live state of `cs`.
            assert_eq!(unsafe { fmi2SetFMUstate(cs.c, s3) }, ERROR);
        }
        assert!(
            cs.rec.contains("fmi2ModelExchange") || cs.rec.contains("is not a state of"),
            "{:?}",
            cs.rec.all()
        );
        // SAFETY: live states.
        unsafe {
            fmi2FreeFMUstate(inst.c, &mut s);
            fmi2FreeFMUstate(other.c, &mut s2);
        }
        let _ = &mut other;
    }
}

#[test]
fn reset_returns_to_a_fresh_model_exchange_instance() {
    for &e in archives() {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let x0 = inst.states();
        let d0 = inst.derivatives();
        inst.euler(0.0, 1e-5, 10);
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2Reset(inst.c) }, OK);
        // Instantiated again, still a Model Exchange instance
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2SetTime(inst.c, 0.0) }, ERROR);
        assert!(inst
            .rec
            .contains("fmi2SetTime: illegal call in state Instantiated"));
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2Reset(inst.c) }, OK);
        inst.init();
        inst.enter_ctm();
        assert_eq!(inst.states(), x0);
        assert_eq!(inst.derivatives(), d0);
    }
}

// ===== threads ============================================================================

#[test]
fn instances_on_threads_give_the_same_numbers() {
    let run = |e: &'static ModelEntry| -> Vec<u64> {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        inst.euler(0.0, 1e-5, 200);
        inst.states().iter().map(|v| v.to_bits()).collect()
    };
    let reference: Vec<Vec<u64>> = archives().iter().map(|&e| run(e)).collect();
    let handles: Vec<_> = (0..8)
        .map(|k| {
            let e = archives()[k % MODELS.len()];
            std::thread::spawn(move || (k % MODELS.len(), run(e)))
        })
        .collect();
    for h in handles {
        let (k, bits) = h.join().unwrap();
        assert_eq!(bits, reference[k], "{}", MODELS[k].model_identifier);
    }
}

// ===== barrier crossings ==================================================================
