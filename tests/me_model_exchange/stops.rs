//! Stops in Model Exchange: a barrier crossing, the controller without a plant, a state-constraint crossing, each ending the simulation with its reason.

use super::*;

#[test]
fn a_barrier_crossing_ends_the_simulation_with_the_cs_message() {
    // the controller alone: a measured position far outside the barrier k_a1
    let e = *archives()
        .iter()
        .find(|e| e.model_identifier == "TvblfController")
        .unwrap();
    let mut inst = Inst::me(e);
    inst.init();
    inst.enter_ctm();
    let z = inst.indicators();
    assert!(
        z[1..7].iter().all(|&v| v > 0.0),
        "margins positive at the start: {z:?}"
    );
    // beyond the barrier k_a1 (the reference starts at 0), within the constraint k_b1
    let x = inst.vr("x_meas");
    let (ka1, kb1) = (
        inst.reals(&[inst.vr("ka1")])[0],
        inst.reals(&[inst.vr("kb1")])[0],
    );
    assert_eq!(inst.set_real(&[x], &[0.5 * (ka1 + kb1)]), OK);
    let z = inst.indicators();
    assert!(z[1] < 0.0 || z[2] < 0.0, "k_a1 -/+ z1 negative: {z:?}");
    // derivatives beyond the barrier: the controller is frozen (W' = 0)
    assert!(inst.derivatives().iter().all(|&v| v == 0.0));
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi2EnterEventMode(inst.c) }, OK);
    let mut info = fmi2EventInfo::default();
    // SAFETY: live instance, writable struct.
    let s = unsafe { fmi2NewDiscreteStates(inst.c, &mut info) };
    assert_eq!(s, WARNING);
    assert_eq!(info.terminateSimulation, 1);
    assert!(
        inst.rec.contains("fmi2NewDiscreteStates: simulation ends at t = 0 s: barrier crossed at t = 0 s: |z1| >= k_a1"),
        "{:?}",
        inst.rec.all()
    );
    // Model Exchange's words: no fixed solver step, no held command
    assert!(!inst.rec.contains("solver step") && !inst.rec.contains("held"));
    let (mut ev, mut term) = (0, 0);
    // SAFETY: live instance (EventMode: CompletedIntegratorStep is illegal; Terminate is legal)
    assert_eq!(unsafe { fmi2Terminate(inst.c) }, OK);
    let _ = (&mut ev, &mut term);

    // the loop: states pushed beyond the barrier in continuous-time mode, then a step
    for id in ["ServoLoop", "PaperExample"] {
        let e = *archives()
            .iter()
            .find(|e| e.model_identifier == id)
            .unwrap();
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let mut x = inst.states();
        let ka1 = inst.reals(&[inst.vr("ka1")])[0];
        let kb1 = inst.reals(&[inst.vr("kb1")])[0];
        let z1 = inst.reals(&[inst.vr("z1")])[0];
        // z1 to 1.05 k_a1 (beyond the barrier), x1 within k_b1
        x[0] += 1.05 * ka1 - z1;
        // (PaperExample starts with k_a1 = k_b1: there the constraint is reached first)
        let reason = if x[0].abs() < kb1 {
            "barrier crossed"
        } else {
            "state constraint crossed"
        };
        assert_eq!(inst.set_states(&x), OK);
        assert!(inst.indicators().iter().any(|&v| v < 0.0));
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2EnterEventMode(inst.c) }, OK);
        let info = inst.new_discrete_states();
        assert_eq!(info.terminateSimulation, 1, "{id}: {:?}", inst.rec.all());
        assert!(inst.rec.contains(reason), "{id}: {:?}", inst.rec.all());
        assert!(
            inst.rec
                .contains("the command follows the states continuously")
                && !inst.rec.contains("solver step")
                && !inst.rec.contains("held"),
            "{id}: {:?}",
            inst.rec.all()
        );
    }
}

/// The controller alone in Model Exchange, its measurement never moving while the
/// reference does: the barrier crossing says that it runs without a plant (as in
/// Co-Simulation).
#[test]
fn the_controller_alone_says_it_runs_without_a_plant() {
    let e = *archives()
        .iter()
        .find(|e| e.model_identifier == "TvblfController")
        .unwrap();
    let mut inst = Inst::me(e);
    inst.init();
    inst.enter_ctm();
    // Euler with the inputs held (x_meas = 0), an event at every sign change, until the
    // simulation ends
    let mut t = 0.0;
    let mut z0 = inst.indicators();
    let h = 1e-3;
    let mut ended = false;
    while t < 20.0 && !ended {
        let x = inst.states();
        let d = inst.derivatives();
        let x: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + h * b).collect();
        t += h;
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2SetTime(inst.c, t) }, OK);
        assert_eq!(inst.set_states(&x), OK);
        let z = inst.indicators();
        if z.iter().zip(&z0).any(|(a, b)| (a > &0.0) != (b > &0.0)) {
            // SAFETY: live instance.
            assert_eq!(unsafe { fmi2EnterEventMode(inst.c) }, OK);
            let info = inst.new_discrete_states();
            ended = info.terminateSimulation == 1;
            if !ended {
                // SAFETY: live instance.
                assert_eq!(unsafe { fmi2EnterContinuousTimeMode(inst.c) }, OK);
            }
        }
        z0 = z;
    }
    assert!(ended, "still running at t = {t}: {:?}", inst.rec.all());
    assert!(
        inst.rec
            .contains("the controller is running without a plant"),
        "{:?}",
        inst.rec.all()
    );
}

/// A state constraint |x_i| < k_bi reached in Model Exchange: its margins k_bi -/+ x_i
/// are event indicators, and the event ends the simulation with the reason (never a
/// silent constraints_ok = 0).
#[test]
fn a_state_constraint_crossing_ends_the_simulation_with_the_reason() {
    for id in ["ServoLoop", "PaperExample", "TvblfController"] {
        let e = *archives()
            .iter()
            .find(|e| e.model_identifier == id)
            .unwrap();
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let plant = PLANT_INDICATORS_OF(id);
        let z = inst.indicators();
        let kb3 = inst.reals(&[inst.vr("kb3")])[0];
        let margins = &z[plant + 13..plant + 19];
        assert!(margins.iter().all(|&v| v > 0.0), "{id}: {margins:?}");
        // a measured acceleration just beyond k_b3 with the barrier k_a3 still kept is not
        // reachable by setting one state; so move x3 beyond k_b3 and look at the indicator
        if id == "TvblfController" {
            let a = inst.vr("a_meas");
            assert_eq!(inst.set_real(&[a], &[1.01 * kb3]), OK);
        } else {
            let mut x = inst.states();
            let ka1 = inst.reals(&[inst.vr("kb1")])[0];
            x[0] = 1.0001 * ka1; // x1 just beyond k_b1 (and beyond the barrier k_a1 < k_b1)
            assert_eq!(inst.set_states(&x), OK);
        }
        let z = inst.indicators();
        assert!(
            z[plant + 13..plant + 19].iter().any(|&v| v < 0.0),
            "{id}: {z:?}"
        );
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2EnterEventMode(inst.c) }, OK);
        let info = inst.new_discrete_states();
        assert_eq!(info.terminateSimulation, 1, "{id}: {:?}", inst.rec.all());
        let which = if id == "TvblfController" { 3 } else { 1 };
        assert!(
            inst.rec.contains(&format!(
                "simulation ends at t = 0 s: state constraint crossed at t = 0 s: |x{which}| >= k_b{which}"
            )),
            "{id}: {:?}",
            inst.rec.all()
        );
    }
}

#[allow(non_snake_case)]
fn PLANT_INDICATORS_OF(id: &str) -> usize {
    if id == "TvblfController" {
        0
    } else {
        servo_model::fmus::me::PLANT_INDICATORS.len()
    }
}
