//! The fused and the checked step agree; corrupted states cannot panic.

use super::*;
use crate::presets;

fn cases() -> Vec<Preset> {
    let mut g = presets::physical();
    g.controller.net = presets::gaussian_network(27, &g);
    vec![presets::paper(), presets::physical(), g]
}

/// The fused step and the checked step (generic RK4 over `Coupled`) compute the same
/// values, bit for bit.
#[test]
fn fused_and_checked_steps_agree() {
    for p in cases() {
        let mut a = ClosedLoop::new(p, 0.0).unwrap();
        let mut b = a.clone();
        for k in 0..3000 {
            let t_end = (k + 1) as f64 * p.step;
            a.refresh_coeffs();
            assert!(a.fused_step(p.step, t_end), "fused path gave up at {k}");
            let kb = b.preset.plant.coeffs();
            b.checked_step(&kb, p.step, t_end).unwrap();
            assert_eq!(a.t, b.t);
            assert_eq!(a.state, b.state, "step {k}");
            assert_eq!(a.out, b.out, "step {k}");
            assert_eq!(a.reference, b.reference);
        }
    }
}

/// The memo's comparison leaves out `stroke`, the only parameter the plant constants
/// are not built from; every other parameter changes them.
#[test]
fn plant_constants_do_not_depend_on_the_stroke() {
    let p = presets::physical().plant;
    let q = PlantParams { stroke: 0.37, ..p };
    assert_eq!(p.coeffs(), q.coeffs());
    assert!(!same_params(&p, &PlantParams { pr: 1.0, ..p }));
    assert!(!same_params(
        &p,
        &PlantParams {
            length_scale: 2.0,
            ..p
        }
    ));
    assert!(!same_params(
        &p,
        &PlantParams {
            variant: crate::plant::PlantVariant::Lumped,
            ..p
        }
    ));
    assert!(same_params(&p, &q));
}

/// The plant constants are a memo: a parameter changed between steps (the preset is
/// public) takes effect at the next step, as with constants built afresh.
#[test]
fn plant_parameter_change_between_steps_takes_effect() {
    let p = presets::physical();
    let mut a = ClosedLoop::new(p, 0.0).unwrap();
    for k in 0..100 {
        a.step_to(p.step, (k + 1) as f64 * p.step).unwrap();
    }
    let mut b = a.clone();
    a.preset.plant.bv *= 0.8;
    b.preset.plant.bv *= 0.8;
    for k in 100..300 {
        let t_end = (k + 1) as f64 * p.step;
        a.step_to(p.step, t_end).unwrap();
        let kb = b.preset.plant.coeffs();
        b.checked_step(&kb, p.step, t_end).unwrap();
        assert_eq!(a.state, b.state, "step {k}");
        assert_eq!(a.out, b.out, "step {k}");
        assert_eq!(a.sample(), b.sample(), "step {k}");
    }
}

/// Adaptation gains so large that tau overflows (the fused one-node update has no test
/// of tau of its own, the new weights cover it): step by step the same states, outputs
/// and errors as a loop that only takes the checked path.
#[test]
fn overflowing_adaptation_matches_the_checked_path() {
    for (theta, sigma) in [(1e300, 0.0), (1e290, 1e20), (1e308, 1.0)] {
        for mut p in [presets::paper(), presets::physical()] {
            p.controller.theta = [theta; 3];
            p.controller.sigma = [sigma; 3];
            let mut a = ClosedLoop::new(p, 0.0).unwrap();
            let mut b = a.clone();
            for k in 0..200 {
                let t_end = (k + 1) as f64 * p.step;
                let ra = a.step_to(p.step, t_end);
                let kb = b.preset.plant.coeffs();
                let rb = b.checked_step(&kb, p.step, t_end);
                assert_eq!(a.state, b.state, "step {k}");
                assert_eq!(a.out, b.out, "step {k}");
                match (ra, rb) {
                    (Ok(_), Ok(())) => {}
                    (Err(ea), Err(eb)) => {
                        // (by their text: the value may be NaN)
                        assert_eq!(format!("{ea:?}"), format!("{eb:?}"));
                        break;
                    }
                    (ra, rb) => panic!("step {k}: {ra:?} vs {rb:?}"),
                }
            }
        }
    }
}

/// A step that fails (the physical preset at 1e-3 s crosses a barrier, model.md 5)
/// reports the checked path's error and keeps the state before the step, as a loop
/// that only takes the checked path.
#[test]
fn failing_step_reports_the_checked_error() {
    let mut p = presets::physical();
    p.step = 1e-3;
    let mut a = ClosedLoop::new(p, 0.0).unwrap();
    let mut b = a.clone();
    for k in 0..50_000 {
        let t_end = (k + 1) as f64 * p.step;
        let ra = a.step_to(p.step, t_end);
        let kb = b.preset.plant.coeffs();
        let rb = b.checked_step(&kb, p.step, t_end);
        assert_eq!(a.state, b.state);
        assert_eq!(a.out, b.out);
        match (ra, rb) {
            (Ok(_), Ok(())) => {}
            (Err(ea), Err(eb)) => {
                assert_eq!(ea, eb);
                assert!(matches!(ea, ModelError::BarrierViolated { .. }), "{ea}");
                return;
            }
            (ra, rb) => panic!("step {k}: {ra:?} vs {rb:?}"),
        }
    }
    panic!("the coarse step was expected to cross a barrier");
}

mod corrupt_state_tests {
    use crate::closed_loop::*;

    /// A deserialized state may carry any node count or cache index (found by fuzzing):
    /// reading outputs and stepping must stay in bounds and end in a status, not a panic.
    #[test]
    fn out_of_range_node_count_and_cache_index_cannot_panic() {
        let mut cl = ClosedLoop::new(crate::presets::physical(), 0.0).unwrap();
        cl.state.w.n = 100_000;
        cl.cache.next = 7;
        let s = cl.sample();
        assert!(s.w.iter().all(|w| w.is_finite()));
        let _ = cl.step_to(1e-4, 1e-4);
        cl.state.w.n = 0;
        let _ = cl.sample();
        let _ = cl.step_to(1e-4, 2e-4);
    }
}
