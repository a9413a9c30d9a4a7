//! Unit tests of the control law: time gains, g, the basis, the chain, the shared
//! evaluation.

use super::*;
use crate::presets;

fn cases() -> [ControllerParams; 2] {
    [presets::paper().controller, presets::physical().controller]
}

#[test]
fn time_gains_match_derivatives_of_r_and_gbar() {
    // r_i' and gbar_i' (3.1) against central differences of r_i, gbar_i; r_1'', gbar_1''
    // against differences of r_1', gbar_1'. Truncation ~ (w_k h)^2/6 ~ 4e-8 relative,
    // tolerance 1e-6 of (1 + |exact|).
    let h = 1e-4;
    for p in cases() {
        for k in 0..200 {
            let t = 0.013 + 0.05 * k as f64;
            let g = |t: f64| p.constraints(t).gains;
            let (gp, gm, g0) = (g(t + h), g(t - h), g(t));
            let fd = |a: f64, b: f64| (a - b) / (2.0 * h);
            let ok = |fd: f64, exact: f64, scale: f64| (fd - exact).abs() <= 1e-6 * scale;
            for i in 0..2 {
                let s = 1.0 + g0.r_dot[i].abs();
                assert!(
                    ok(fd(gp.r[i], gm.r[i]), g0.r_dot[i], s),
                    "r{}' at {t}",
                    i + 1
                );
                let s = 1.0 + g0.gbar_dot[i].abs();
                assert!(
                    ok(fd(gp.gbar[i], gm.gbar[i]), g0.gbar_dot[i], s),
                    "gbar{}' at {t}",
                    i + 1
                );
            }
            let s = 1.0 + g0.r1_ddot.abs();
            assert!(
                ok(fd(gp.r_dot[0], gm.r_dot[0]), g0.r1_ddot, s),
                "r1'' at {t}"
            );
            let s = 1.0 + g0.gbar1_ddot.abs();
            assert!(
                ok(fd(gp.gbar_dot[0], gm.gbar_dot[0]), g0.gbar1_ddot, s),
                "gbar1'' at {t}"
            );
            // gbar_i + r_i >= 0 ((27)), beta_i = gamma_i + gbar_i.
            for i in 0..3 {
                assert!(g0.gbar[i] + g0.r[i] >= 0.0);
                assert_eq!(g0.beta[i], p.gamma[i] + g0.gbar[i]);
            }
        }
    }
}

/// g from the held command's constants is g_value's, bit for bit (both signs, the
/// floor, NaN).
#[test]
fn held_g_matches_g_value() {
    for p in cases() {
        for positive in [true, false] {
            let hg = p.held_g(positive);
            for k in 0..400 {
                let pl = -1.2e7 + 6.1e4 * k as f64;
                let pl = if let GMode::Constant(_) = p.g {
                    pl * 1e-6
                } else {
                    pl
                };
                assert_eq!(hg.at(pl).to_bits(), p.g_value(positive, pl).to_bits());
            }
            assert_eq!(
                hg.at(f64::NAN).to_bits(),
                p.g_value(positive, f64::NAN).to_bits()
            );
        }
    }
}

#[test]
fn basis_visits_exactly_n_nodes_in_order() {
    let mut net = presets::paper().controller.net;
    net.kind = BasisKind::Gaussian;
    net.grid = [3, 2, 5];
    net.input_scale = [1.0; 3];
    let m = Measurement {
        x1: 0.3,
        x2: -0.2,
        x3: 0.9,
        pl: 0.0,
    };
    let mut seen = Vec::new();
    net.for_each_phi(&m, |j, phi| seen.push((j, phi)));
    assert_eq!(seen.len(), net.nodes());
    assert!(seen.iter().enumerate().all(|(k, &(j, _))| j == k));
    // Node j = (a grid1 + b) grid2 + c has centre (mu_a, mu_b, mu_c).
    let (a, b, c) = (2, 1, 3);
    let j = (a * 2 + b) * 5 + c;
    let mu = [net.centre(0, a), net.centre(1, b), net.centre(2, c)];
    let x = net.input(&m);
    let d2: f64 = (0..3).map(|d| (x[d] - mu[d]).powi(2)).sum();
    let sum: f64 = (0..net.nodes())
        .map(|jj| {
            let (a, r) = (jj / 10, jj % 10);
            let (b, c) = (r / 5, r % 5);
            let mu = [net.centre(0, a), net.centre(1, b), net.centre(2, c)];
            let d2: f64 = (0..3).map(|d| (x[d] - mu[d]).powi(2)).sum();
            (-d2 / (net.width * net.width)).exp()
        })
        .sum();
    let expect = (-d2 / (net.width * net.width)).exp() / sum; // (13), normalised
    assert!((seen[j].1 - expect).abs() < 1e-14);
    // The constant basis is one node with phi = 1.
    net.kind = BasisKind::Constant;
    let mut seen = Vec::new();
    net.for_each_phi(&m, |j, phi| seen.push((j, phi)));
    assert_eq!(seen, vec![(0, 1.0)]);
}

#[test]
fn chain_reports_the_first_failing_barrier() {
    let p = presets::paper().controller;
    let t = 0.4;
    let (r, c) = (p.reference(t), p.constraints(t));
    // z1 and z3 both outside: i = 1 is reported.
    let m = Measurement {
        x1: r.yd[0] + 2.0 * c.ka[0][0],
        x2: 0.0,
        x3: 1e6,
        pl: 0.0,
    };
    assert!(matches!(
        Chain::new(t, &r, &c, &m),
        Err(ModelError::BarrierViolated { i: 1, .. })
    ));
    // Constraints without gains (Default) are refused, not silently used.
    let mut c0 = Constraints {
        kb: c.kb,
        ka: c.ka,
        ..Constraints::default()
    };
    assert!(matches!(
        Chain::new(t, &r, &c0, &Measurement::default()),
        Err(ModelError::InvalidParameter {
            name: "constraints.gains",
            ..
        })
    ));
    // ... and hand-made ka with time_gains are accepted.
    c0.gains = p.time_gains(&c0.ka);
    assert_eq!(c0, c);
}

#[test]
fn evaluate_and_weight_rhs_share_the_chain() {
    // z3 used by the adaptive law equals the one reported by evaluate.
    let p = presets::paper().controller;
    let t = 1.1;
    let (r, c) = (p.reference(t), p.constraints(t));
    let m = Measurement {
        x1: r.yd[0] + 0.3,
        x2: r.yd[1] - 1.0,
        x3: r.yd[2] + 4.0,
        pl: 0.0,
    };
    let w = p.initial_weights();
    let out = p.evaluate(t, &r, &c, &m, &w).unwrap();
    let mut dw = Weights::zeros(1);
    p.weight_rhs(t, &r, &c, &m, out.u, &w, &mut dw).unwrap();
    let z3 = out.z[2];
    let s3 = z3 / (out.ka[2] * out.ka[2] - z3 * z3);
    let sc = p.net.scale;
    let tau2 = -p.theta[1] * (sc[1] * s3 + p.sigma[1] * w.w[1][0]); // [M14]
    assert!((dw.w[1][0] - tau2).abs() < 1e-12 * tau2.abs());
}
