//! Exact derivatives of the reference, constraints and virtual controls against finite differences, and the hand simplifications against the plain chain rule.

use super::*;

#[test]
fn reference_derivatives_match_finite_differences() {
    for p in [paper(), physical()] {
        let ts = times(50.0);
        for k in 0..3 {
            fd_check(
                &format!("yd^({}) (ad = {})", k + 1, p.ad),
                &ts,
                H,
                REL_TOL,
                |t| {
                    let r = p.reference(t);
                    (r.yd[k], r.yd[k + 1])
                },
            );
        }
        // Values at t = 0 (model.md 2): yd = yd' = 0, yd'' = 2 Ad wd.
        let r0 = p.reference(0.0);
        assert_eq!(r0.yd[0], 0.0);
        assert!(r0.yd[1].abs() < 1e-15);
        assert!((r0.yd[2] - 2.0 * p.ad * p.wd).abs() < 1e-12 * p.ad);
    }
    // Direct value of [M7] at one point.
    let p = paper();
    let t = 1.3_f64;
    let direct = 40.0 * (p.wd * t).sin().atan() * (1.0 - (-t).exp());
    assert!((p.reference(t).yd[0] - direct).abs() < 1e-12);
}

#[test]
fn constraint_derivatives_match_finite_differences() {
    for p in [paper(), physical()] {
        let ts = times(20.0);
        for i in 0..3 {
            for k in 0..3 {
                fd_check(&format!("k_b{}^({})", i + 1, k + 1), &ts, H, REL_TOL, |t| {
                    let c = p.constraints(t);
                    (c.kb[i][k], c.kb[i][k + 1])
                });
                fd_check(&format!("k_a{}^({})", i + 1, k + 1), &ts, H, REL_TOL, |t| {
                    let c = p.constraints(t);
                    (c.ka[i][k], c.ka[i][k + 1])
                });
            }
            let t = 0.77;
            let c = p.constraints(t);
            let kb = p.kb_c[i] + p.kb_a[i] * (p.kb_w * t).sin(); // [M8]
            assert!((c.kb[i][0] - kb).abs() < 1e-14 * kb.abs().max(1.0));
            assert!((c.ka[i][0] - (kb - p.d[i])).abs() < 1e-14 * kb.abs().max(1.0));
            // [M9]
        }
    }
}

/// A smooth measured trajectory with x1' = x2, x2' = x3 exactly: x = yd + e, e(t) =
/// eps (sin 1.7t + 0.5 cos(2.3t + 0.4) + 0.2 sin(0.6t)).
pub(crate) fn synthetic(
    p: &ControllerParams,
    eps: f64,
    t: f64,
) -> (Reference, Constraints, Measurement) {
    let r = p.reference(t);
    let c = p.constraints(t);
    let (s1, c1) = (1.7 * t).sin_cos();
    let (s2, c2) = (2.3 * t + 0.4).sin_cos();
    let (s3, c3) = (0.6 * t).sin_cos();
    let e = eps * (s1 + 0.5 * c2 + 0.2 * s3);
    let e1 = eps * (1.7 * c1 - 0.5 * 2.3 * s2 + 0.2 * 0.6 * c3);
    let e2 = eps * (-1.7 * 1.7 * s1 - 0.5 * 2.3 * 2.3 * c2 - 0.2 * 0.36 * s3);
    let m = Measurement {
        x1: r.yd[0] + e,
        x2: r.yd[1] + e1,
        x3: r.yd[2] + e2,
        pl: 0.0,
    };
    (r, c, m)
}

/// The two presets with perturbation amplitudes that keep every |z_i| < k_ai (model.md 2) but
/// make z1, z2, z3 clearly non-zero, so that every term of alpha1', alpha2' contributes.
pub(crate) fn cases() -> Vec<(&'static str, ControllerParams, f64)> {
    vec![("paper", paper(), 0.5), ("physical", physical(), 1e-4)]
}

#[test]
fn virtual_control_derivatives_match_finite_differences() {
    for (name, p, eps) in cases() {
        let ts = times(10.0);
        let vc = |t: f64| {
            let (r, c, m) = synthetic(&p, eps, t);
            p.virtual_controls(t, &r, &c, &m)
                .unwrap_or_else(|e| panic!("{name}: synthetic trajectory infeasible: {e}"))
        };
        // The errors must be genuinely non-zero relative to their barriers.
        let usage = ts
            .iter()
            .map(|&t| {
                let v = vc(t);
                let c = p.constraints(t);
                (0..3).fold(0.0_f64, |a, i| a.max(v.z[i].abs() / c.ka[i][0]))
            })
            .fold(0.0_f64, f64::max);
        assert!(usage > 0.05 && usage < 1.0, "{name}: barrier usage {usage}");

        fd_check(&format!("{name} alpha1'"), &ts, H, REL_TOL, |t| {
            let v = vc(t);
            (v.alpha[0], v.alpha_dot[0])
        });
        fd_check(&format!("{name} alpha1''"), &ts, H, REL_TOL, |t| {
            let v = vc(t);
            (v.alpha_dot[0], v.alpha1_ddot)
        });
        fd_check(&format!("{name} rho12'"), &ts, H, REL_TOL, |t| {
            let v = vc(t);
            (v.rho12, v.rho12_dot)
        });
        fd_check(&format!("{name} alpha2'"), &ts, H, REL_TOL, |t| {
            let v = vc(t);
            (v.alpha[1], v.alpha_dot[1])
        });
        // The same alpha' through evaluate's output.
        let w = p.initial_weights();
        for &t in ts.iter().step_by(37) {
            let (r, c, m) = synthetic(&p, eps, t);
            let out = p.evaluate(t, &r, &c, &m, &w).unwrap();
            let v = vc(t);
            assert_eq!(out.alpha_dot, v.alpha_dot);
            assert_eq!(out.alpha, v.alpha);
            assert_eq!(out.z, v.z);
        }
    }
}

/// An independent, deliberately plain transcription of model.md 3 and 3.1 (quotient rule
/// written out, no factoring), to check the implementation's hand simplifications.
pub(crate) struct Plain {
    pub(crate) z: [f64; 3],
    pub(crate) alpha: [f64; 2],
    pub(crate) alpha_dot: [f64; 2],
    pub(crate) rho12: f64,
    pub(crate) rho12_dot: f64,
    pub(crate) rho23: f64,
    pub(crate) beta: [f64; 3],
    pub(crate) r: [f64; 3],
}

pub(crate) fn plain(
    p: &ControllerParams,
    r: &Reference,
    c: &Constraints,
    m: &Measurement,
) -> Plain {
    let yd = r.yd;
    let ka = c.ka;
    let rr = |i: usize| ka[i][1] / ka[i][0];
    let rd = |i: usize| ka[i][2] / ka[i][0] - rr(i).powi(2);
    let rdd1 = ka[0][3] / ka[0][0] - ka[0][2] * ka[0][1] / ka[0][0].powi(2) - 2.0 * rr(0) * rd(0);
    let gb = |i: usize| (rr(i).powi(2) + p.delta[i]).sqrt();
    let gbd = |i: usize| rr(i) * rd(i) / gb(i);
    let gbdd1 = (rd(0).powi(2) + rr(0) * rdd1) / gb(0) - (rr(0) * rd(0)).powi(2) / gb(0).powi(3);
    let beta = |i: usize| p.gamma[i] + gb(i);
    let z1 = m.x1 - yd[0];
    let a1 = -beta(0) * z1 + yd[1];
    let z1d = m.x2 - yd[1];
    let z1dd = m.x3 - yd[2];
    let a1d = -gbd(0) * z1 - beta(0) * z1d + yd[2];
    let a1dd = -gbdd1 * z1 - 2.0 * gbd(0) * z1d - beta(0) * z1dd + yd[3];
    let z2 = m.x2 - a1;
    let z2d = m.x3 - a1d;
    let n12 = ka[1][0].powi(2) - z2.powi(2);
    let d12 = ka[0][0].powi(2) - z1.powi(2);
    let rho12 = n12 / d12;
    let n12d = 2.0 * ka[1][0] * ka[1][1] - 2.0 * z2 * z2d;
    let d12d = 2.0 * ka[0][0] * ka[0][1] - 2.0 * z1 * z1d;
    let rho12d = (n12d * d12 - n12 * d12d) / d12.powi(2);
    let a2 = -beta(1) * z2 + a1d - rho12 * z1;
    let a2d = -gbd(1) * z2 - beta(1) * z2d + a1dd - rho12d * z1 - rho12 * z1d;
    let z3 = m.x3 - a2;
    let rho23 = (ka[2][0].powi(2) - z3.powi(2)) / (ka[1][0].powi(2) - z2.powi(2));
    Plain {
        z: [z1, z2, z3],
        alpha: [a1, a2],
        alpha_dot: [a1d, a2d],
        rho12,
        rho12_dot: rho12d,
        rho23,
        beta: [beta(0), beta(1), beta(2)],
        r: [rr(0), rr(1), rr(2)],
    }
}

pub(crate) fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn hand_simplifications_match_plain_chain_rule() {
    for (name, p, eps) in cases() {
        for &t in times(10.0).iter().step_by(7) {
            let (r, c, m) = synthetic(&p, eps, t);
            let v = p.virtual_controls(t, &r, &c, &m).unwrap();
            let q = plain(&p, &r, &c, &m);
            for i in 0..3 {
                assert!(close(v.z[i], q.z[i], 1e-9), "{name} z{} at {t}", i + 1);
                assert!(close(v.beta[i], q.beta[i], 1e-12), "{name} beta{}", i + 1);
            }
            for i in 0..2 {
                assert!(
                    close(v.alpha[i], q.alpha[i], 1e-9),
                    "{name} alpha{} at {t}",
                    i + 1
                );
                assert!(
                    close(v.alpha_dot[i], q.alpha_dot[i], 1e-9),
                    "{name} alpha{}' at {t}: {} vs {}",
                    i + 1,
                    v.alpha_dot[i],
                    q.alpha_dot[i]
                );
            }
            assert!(close(v.rho12, q.rho12, 1e-9), "{name} rho12 at {t}");
            assert!(
                close(v.rho12_dot, q.rho12_dot, 1e-8),
                "{name} rho12' at {t}"
            );
            assert!(close(v.rho23, q.rho23, 1e-9), "{name} rho23 at {t}");
        }
    }
}
