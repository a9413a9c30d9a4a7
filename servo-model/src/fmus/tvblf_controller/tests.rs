//! The controller FMU model: output derivatives, barrier messages (frozen inputs, a coarse
//! sampled loop, a saturated valve), the weight integration along the inputs.

use super::*;
use crate::fmus::HydraulicServo;

fn row(name: &str) -> usize {
    TvblfController::variables()
        .iter()
        .position(|v| v.meta.name == name)
        .unwrap()
}

fn get(c: &TvblfController, name: &str) -> f64 {
    match TvblfController::variables()[row(name)].access {
        crate::variables::Access::Real { get, .. } => get(c),
        _ => unreachable!(),
    }
}

/// u' and the other output derivatives against forward differences of a step from the
/// communication point, with the measurement inputs moving along set derivatives (the
/// controller extrapolates them over the step): the difference of a forward quotient
/// is first order in h, so it is small (1e-3 of the derivative's size at h = 1e-6 s) and
/// halves with h; a wrong term would leave a floor.
#[test]
fn output_derivatives_match_forward_differences() {
    let mut c = TvblfController::default();
    c.exit_initialization(0.0).unwrap();
    for k in 0..20 {
        c.do_step(k as f64 * 1e-4, 1e-4).unwrap();
    }
    // x_meas, v_meas, a_meas, PL_meas moving (rows 0..3, first and second derivatives)
    for (r, d1, d2) in [
        (0, 2e-3, 0.1),
        (1, 0.05, -1.0),
        (2, -0.4, 3.0),
        (3, 2e4, -1e5),
    ] {
        c.set_input_derivative(r, 1, d1).unwrap();
        c.set_input_derivative(r, 2, d2).unwrap();
    }
    let t0 = c.t;
    let names = [
        "u", "z1", "z2", "z3", "alpha1", "alpha2", "ka1", "kb3", "f1_hat",
    ];
    let exact: Vec<f64> = names
        .iter()
        .map(|n| c.output_derivative(row(n), 1).unwrap())
        .collect();
    // (error of the quotient, its rounding floor 4 eps |value|/h)
    let err = |h: f64| -> Vec<(f64, f64)> {
        let mut d = c.clone();
        d.do_step(t0, h).unwrap();
        names
            .iter()
            .zip(&exact)
            .map(|(n, e)| {
                let (a, b) = (get(&d, n), get(&c, n));
                let floor = 4.0 * f64::EPSILON * a.abs().max(b.abs()) / h;
                (((a - b) / h - e).abs(), floor)
            })
            .collect()
    };
    let (e1, e2) = (err(1e-6), err(5e-7));
    for (k, n) in names.iter().enumerate() {
        let scale = exact[k].abs();
        let ((e1, _), (e2, floor2)) = (e1[k], e2[k]);
        assert!(scale > 0.0, "{n}' = 0");
        assert!(
            e1 <= 1e-3 * scale,
            "{n}': exact {:e}, error {e1:e}",
            exact[k]
        );
        assert!(
            e2 < 0.7 * e1 || e2 <= floor2,
            "{n}': error {e1:e} at h, {e2:e} at h/2 (rounding {floor2:e})"
        );
    }
    assert!(c.output_derivative(row("u"), 2).is_err());
}

/// The controller alone, its measurement inputs left at their start values while the
/// built-in reference moves: the barrier message says the inputs are frozen.
#[test]
fn barrier_message_for_frozen_measurements() {
    let mut c = TvblfController::default();
    c.exit_initialization(0.0).unwrap();
    let h = 1e-3;
    let err = (0..2000)
        .find_map(|k| c.do_step(k as f64 * h, h).err())
        .expect("the controller alone reaches a barrier");
    match err {
        ModelError::ControllerBarrier {
            inputs: MeasuredInputs::Frozen { since },
            ..
        } => assert_eq!(since, 0.0),
        e => panic!("expected a frozen-input barrier crossing, got {e:?}"),
    }
    let msg = err.to_string();
    assert!(msg.contains("without a plant") && msg.contains("reference.external"));
    assert!(!msg.contains("communication step"), "{msg}");
}

/// The pair under a Jacobi master at 7e-3 s, beyond the split preset's edge
/// (model.md 4.3): the message names the communication step and what to do.
#[test]
#[cfg_attr(debug_assertions, ignore = "closed-loop run; use --release")]
fn barrier_message_for_a_coarse_sampled_loop() {
    let (mut p, mut c) = (HydraulicServo::default(), TvblfController::default());
    let h = 7e-3;
    p.exit_initialization(0.0).unwrap();
    c.exit_initialization(0.0).unwrap();
    let mut err = None;
    for k in 0..1000 {
        let t = k as f64 * h;
        if let Err(e) = c.do_step(t, h) {
            err = Some(e);
            break;
        }
        p.do_step(t, h).unwrap();
        c.meas = Measurement {
            x1: p.out.x,
            x2: p.out.v,
            x3: p.out.a,
            pl: p.out.pl,
        };
        p.inputs.u = c.out.u;
    }
    let err = err.expect("7e-3 s is beyond the edge");
    assert!(
        matches!(
            err,
            ModelError::ControllerBarrier {
                inputs: MeasuredInputs::Sampled { h: hh, .. },
                ..
            } if hh == h
        ),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(msg.contains("communication step of 0.007 s"), "{msg}");
    assert!(msg.contains("smaller communication step"), "{msg}");
}

/// A spring load k x with k = 2e5 N/m on the split pair at 1 ms (Jacobi): at x = 7 mm,
/// inside the reference's stroke, the spring force reaches the actuator's capacity
/// A Ps = 1 400 N, the valve saturates and an error crosses its barrier. The message says so first (since when, at
/// which limit, |PL_meas| against g.Ps) and does not advise a smaller step.
#[test]
#[cfg_attr(debug_assertions, ignore = "closed-loop run; use --release")]
fn barrier_message_names_a_saturated_valve() {
    let (mut p, mut c) = (HydraulicServo::default(), TvblfController::default());
    let (h, k_spring) = (1e-3, 2e5);
    p.exit_initialization(0.0).unwrap();
    c.exit_initialization(0.0).unwrap();
    let mut err = None;
    for k in 0..10_000 {
        let t = k as f64 * h;
        if let Err(e) = c.do_step(t, h) {
            err = Some(e);
            break;
        }
        p.inputs.d = k_spring * p.out.x; // [M1]: d opposes positive motion

        p.do_step(t, h).unwrap();
        c.meas = Measurement {
            x1: p.out.x,
            x2: p.out.v,
            x3: p.out.a,
            pl: p.out.pl,
        };
        p.inputs.u = c.out.u;
    }
    let err = err.expect("the spring outgrows the actuator");
    let ModelError::ControllerBarrier {
        t,
        inputs:
            MeasuredInputs::Sampled {
                saturation: Some(sat),
                ..
            },
        ..
    } = err
    else {
        panic!("expected a barrier crossing with a saturated valve, got {err:?}");
    };
    assert!(sat.since < t, "saturated since {} before {t}", sat.since);
    assert_eq!(sat.u.abs(), c.ctrl.u_max);
    assert!(sat.force_limited(), "{sat:?}");
    let msg = err.to_string();
    assert!(
        msg.contains("saturated") && msg.contains("capacity"),
        "{msg}"
    );
    assert!(msg.contains(&format!("since t = {} s", sat.since)), "{msg}");
    assert!(!msg.contains("smaller communication step"), "{msg}");
}

/// The weight integration extrapolates the measurements with their derivatives: the
/// networks W1, W2 (whose laws [M14] do not read u) after one step of 0.05 s with the
/// measurements' derivatives set at its start match measurements that follow the same
/// polynomials applied finely (held at the midpoints of steps of 1e-5 s) a thousand
/// times better than holding the measurements over the step (W1 measured: 2e-11
/// against 1.6e-6; most of W1's change 0.4 is the sigma term, which does not read the
/// measurements). (W3's law reads the held u, which a fine stepping re-evaluates: not
/// comparable this way.) The measurements are second-order Taylor polynomials of the
/// reference at t = 0, plus 0.1 mm.
#[test]
fn weight_integration_extrapolates_the_measurements() {
    let r0 = TvblfController::default().ctrl.reference(0.0).yd;
    // x1, x2, x3 as [value, first, second derivative] at t = 0
    let c = [
        [r0[0] + 1e-4, r0[1], r0[2]],
        [r0[1], r0[2], r0[3]],
        [r0[2], r0[3], 0.0],
    ];
    let at = |k: usize, t: f64| c[k][0] + t * (c[k][1] + 0.5 * t * c[k][2]);
    let start = |rates: bool| {
        let mut m = TvblfController {
            meas: Measurement {
                x1: c[0][0],
                x2: c[1][0],
                x3: c[2][0],
                pl: 0.0,
            },
            ..Default::default()
        };
        m.exit_initialization(0.0).unwrap();
        if rates {
            for (k, ck) in c.iter().enumerate() {
                m.set_input_derivative(k, 1, ck[1]).unwrap();
                m.set_input_derivative(k, 2, ck[2]).unwrap();
            }
        }
        m
    };
    let h_large: f64 = 0.05;
    let w0 = start(false).weights;
    let fine = {
        let mut m = start(false);
        let h = 1e-5;
        for k in 0..(h_large / h).round() as usize {
            let t = k as f64 * h;
            let tm = t + 0.5 * h;
            m.meas.x1 = at(0, tm);
            m.meas.x2 = at(1, tm);
            m.meas.x3 = at(2, tm);
            m.integrate(t, h).unwrap();
        }
        m.weights
    };
    let large = |rates: bool| {
        let mut m = start(rates);
        m.integrate(0.0, h_large).unwrap();
        m.weights
    };
    let (interp, held) = (large(true), large(false));
    for i in 0..2 {
        let change = (fine.w[i] - w0.w[i]).norm();
        assert!(change > 0.0, "W{} did not move", i + 1);
        let e_interp = (interp.w[i] - fine.w[i]).norm();
        let e_held = (held.w[i] - fine.w[i]).norm();
        assert!(
            e_held > 1e-9 * change && e_interp <= 1e-3 * e_held,
            "W{}: extrapolated {e_interp:e}, held {e_held:e}, change {change:e}",
            i + 1
        );
    }
    // after a step the inputs have moved along their polynomials
    let mut m = start(true);
    m.do_step(0.0, h_large).unwrap();
    assert!((m.meas.x1 - at(0, h_large)).abs() < 1e-15);
    assert!((m.meas.x2 - at(1, h_large)).abs() < 1e-15);
}
