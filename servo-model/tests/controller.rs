//! Controller tests (model.md 2-3): exact derivatives against finite differences, the
//! control law [M13] against an independent transcription and the Lyapunov function,
//! feasibility and barrier errors, networks (3.2), adaptive laws [M14], parameter checks.

use servo_model::controller::{
    BasisKind, Constraints, ControllerParams, GMode, Measurement, Reference, ReferenceMode,
    Weights, MAX_NODES,
};
use servo_model::model::ModelError;
use servo_model::ode::{OdeSystem, Rk4};
use servo_model::presets;

use nalgebra::SVector;

fn paper() -> ControllerParams {
    presets::paper().controller
}

fn physical() -> ControllerParams {
    presets::physical().controller
}

/// Sample times: dense near t = 0, where the (1 - e^{-t}) factor of [M7] matters, then coarser.
fn times(t_end: f64) -> Vec<f64> {
    let mut ts: Vec<f64> = (0..=300).map(|k| k as f64 * 0.01).collect();
    let mut t = 3.0;
    while t <= t_end {
        ts.push(t);
        t += 0.0713;
    }
    ts
}

/// Central finite difference check of `exact` = d/dt `value` over `ts`:
/// max |(v(t+h) - v(t-h))/(2h) - exact(t)| <= rel_tol * max_t |exact(t)|.
/// Returns (max error, scale) for the caller's message.
fn fd_check<F: FnMut(f64) -> (f64, f64)>(
    what: &str,
    ts: &[f64],
    h: f64,
    rel_tol: f64,
    mut f: F,
) -> (f64, f64) {
    let mut max_err = 0.0_f64;
    let mut scale = 0.0_f64;
    let mut worst_t = 0.0;
    for &t in ts {
        let (vp, _) = f(t + h);
        let (vm, _) = f(t - h);
        let (_, exact) = f(t);
        let fd = (vp - vm) / (2.0 * h);
        let err = (fd - exact).abs();
        if err > max_err {
            max_err = err;
            worst_t = t;
        }
        scale = scale.max(exact.abs());
    }
    assert!(scale > 0.0, "{what}: derivative identically zero");
    assert!(
        max_err <= rel_tol * scale,
        "{what}: finite-difference mismatch {max_err:e} at t = {worst_t} (scale {scale:e}, tol {:e})",
        rel_tol * scale
    );
    (max_err, scale)
}

// Step sizes and tolerances. A central difference with step h has truncation error
// |f'''| h^2/6 and round-off ~ 1e-16 |f|/h. The signals here have time scales >= 1/25 s
// (w_k = 5 rad/s in [M8], its square in the k_a derivatives, wd = 1.26 rad/s and its
// harmonics in [M7]), so with h = 1e-4 the relative truncation error is <~ (25 h)^2/6 ~ 1e-6
// at worst and usually far less; rel_tol = 2e-5 leaves a safety factor >= 20. A wrong sign or
// a missing term in any derivative changes it by >= 1e-3 of its scale somewhere on the
// sampled trajectories (terms of [M7] involving b = 1 - e^{-t} are O(1) for t < 3, which is
// why `times` samples that interval densely), i.e. >= 50 times the tolerance.
// (Checked by mutation: flipping the sign of single terms of alpha1', alpha2', rho12' or
// yd''' makes these tests fail.)
const H: f64 = 1e-4;
const REL_TOL: f64 = 2e-5;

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
fn synthetic(p: &ControllerParams, eps: f64, t: f64) -> (Reference, Constraints, Measurement) {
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
fn cases() -> Vec<(&'static str, ControllerParams, f64)> {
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
struct Plain {
    z: [f64; 3],
    alpha: [f64; 2],
    alpha_dot: [f64; 2],
    rho12: f64,
    rho12_dot: f64,
    rho23: f64,
    beta: [f64; 3],
    r: [f64; 3],
}

fn plain(p: &ControllerParams, r: &Reference, c: &Constraints, m: &Measurement) -> Plain {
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

fn close(a: f64, b: f64, rel: f64) -> bool {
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

#[test]
fn control_law_matches_independent_transcription_and_decreases_lyapunov() {
    for (name, mut p, eps) in cases() {
        p.u_max = f64::INFINITY; // the identity below holds for the unsaturated law
        let mut w = p.initial_weights();
        w.w[1][0] += 0.37 * p.w0[2].abs().max(1.0); // W2 != 0 in both presets
        for &t in times(10.0).iter().step_by(11) {
            let (r, c, m) = synthetic(&p, eps, t);
            let out = p.evaluate(t, &r, &c, &m, &w).unwrap();
            let q = plain(&p, &r, &c, &m);
            let sc = p.net.scale;
            let f = [w.w[0][0] * sc[0], w.w[1][0] * sc[1], w.w[2][0] * sc[2]];
            let [_, z2, z3] = q.z;
            let ka = [c.ka[0][0], c.ka[1][0], c.ka[2][0]];
            // [M13], transcribed directly.
            let n = -q.beta[2] * z3 + f[0] * m.x2 + f[1] + q.alpha_dot[1]
                - q.rho23 * z2
                - z3 / (2.0 * (ka[2].powi(2) - z3.powi(2)));
            assert!(
                close(out.numerator, n, 1e-9),
                "{name} N at {t}: {} vs {n}",
                out.numerator
            );
            let g = match p.g {
                GMode::Constant(g) => g,
                GMode::Pressure { ps, floor } => {
                    let sgn = if n >= 0.0 { 1.0 } else { -1.0 };
                    ((ps - sgn * m.pl).max(floor * ps) / 2.0).sqrt()
                }
            };
            assert!(close(out.g, g, 1e-14));
            assert!(close(out.u, n / (f[2] * g), 1e-9), "{name} u at {t}");
            assert!(out.u == 0.0 || out.u.signum() == n.signum());

            // Lyapunov derivative (17) with the model matched by the network estimates
            // (x3' = -f1 x2 - f2 + f3 g u, [M6]):
            //   V' = sum_i s_i (z_i' - r_i z_i),  s_i = z_i/(k_ai^2 - z_i^2).
            // With [M13] the cross terms cancel and
            //   V' = -sum_i (beta_i + r_i) s_i z_i - s3^2/2 < 0.
            let x3d = -f[0] * m.x2 - f[1] + f[2] * g * out.u;
            let zd = [m.x2 - r.yd[1], m.x3 - q.alpha_dot[0], x3d - q.alpha_dot[1]];
            let s: Vec<f64> = (0..3)
                .map(|i| q.z[i] / (ka[i].powi(2) - q.z[i].powi(2)))
                .collect();
            let vdot: f64 = (0..3).map(|i| s[i] * (zd[i] - q.r[i] * q.z[i])).sum();
            let expect: f64 = -(0..3)
                .map(|i| (q.beta[i] + q.r[i]) * s[i] * q.z[i])
                .sum::<f64>()
                - s[2] * s[2] / 2.0;
            let scale: f64 = (0..3).map(|i| (s[i] * zd[i]).abs()).sum::<f64>() + expect.abs();
            assert!(
                (vdot - expect).abs() <= 1e-8 * scale,
                "{name} at {t}: V' = {vdot:e}, expected {expect:e}"
            );
            assert!(vdot < 0.0, "{name} at {t}: V' = {vdot:e} not negative");
        }
    }
}

/// Third-order chain x1' = x2, x2' = x3, x3' = -F1 x2 - F2 + F3 g u with F_i equal to the
/// controller's frozen estimates (Theta = 0), u evaluated at every RK4 stage (continuous
/// feedback): the barrier Lyapunov function V = sum_i 1/2 log(k_ai^2/(k_ai^2 - z_i^2)) (16)
/// must decrease monotonically.
struct ExactPlant {
    p: ControllerParams,
    w: Weights,
}

impl OdeSystem<SVector<f64, 3>> for ExactPlant {
    fn rhs(
        &mut self,
        t: f64,
        x: &SVector<f64, 3>,
        dx: &mut SVector<f64, 3>,
    ) -> Result<(), ModelError> {
        let m = Measurement {
            x1: x[0],
            x2: x[1],
            x3: x[2],
            pl: 0.0,
        };
        let out = self
            .p
            .evaluate(t, &self.p.reference(t), &self.p.constraints(t), &m, &self.w)?;
        let f = out.f_hat;
        dx[0] = x[1];
        dx[1] = x[2];
        dx[2] = -f[0] * x[1] - f[1] + f[2] * out.g * out.u;
        Ok(())
    }
}

fn lyapunov(p: &ControllerParams, t: f64, x: &SVector<f64, 3>) -> f64 {
    let m = Measurement {
        x1: x[0],
        x2: x[1],
        x3: x[2],
        pl: 0.0,
    };
    let v = p
        .virtual_controls(t, &p.reference(t), &p.constraints(t), &m)
        .unwrap();
    let c = p.constraints(t);
    (0..3)
        .map(|i| {
            let ka2 = c.ka[i][0].powi(2);
            0.5 * (ka2 / (ka2 - v.z[i].powi(2))).ln()
        })
        .sum()
}

#[test]
fn closed_loop_with_exact_model_decreases_barrier_lyapunov_function() {
    let mut p = paper();
    p.theta = [0.0; 3];
    let w = p.initial_weights();
    let mut sys = ExactPlant { p, w };
    let mut x = SVector::<f64, 3>::zeros();
    let mut rk = Rk4::new(&x);
    let h = 1e-3;
    let v0 = lyapunov(&p, 0.0, &x);
    assert!(v0 > 0.1, "V(0) = {v0}");
    let mut v_prev = v0;
    for k in 0..5000 {
        let t = k as f64 * h;
        rk.step(&mut sys, t, &mut x, h).unwrap();
        let v = lyapunov(&p, t + h, &x);
        assert!(
            v <= v_prev * (1.0 + 1e-9) + 1e-15,
            "V increased at t = {}: {v_prev:e} -> {v:e}",
            t + h
        );
        v_prev = v;
    }
    assert!(v_prev < 1e-6 * v0, "V(5) = {v_prev:e}, V(0) = {v0:e}");
}

#[test]
fn paper_preset_is_feasible_at_rest() {
    let p = paper();
    p.validate().unwrap();
    let m = Measurement::default();
    p.check_feasible(0.0, &p.reference(0.0), &p.constraints(0.0), &m)
        .unwrap();
    let ph = physical();
    ph.validate().unwrap();
    ph.check_feasible(0.0, &ph.reference(0.0), &ph.constraints(0.0), &m)
        .unwrap();
}

#[test]
fn d_equal_to_y_is_infeasible_with_paper_numbers() {
    // model.md 2: D_i = Y_{i-1} = (20, 10, 50): z3(0) = -yd''(0) = -2 Ad wd = -100.53 lies
    // outside k_a3(0) = 150 - 50 = 100.
    let mut p = paper();
    p.d = [20.0, 10.0, 50.0];
    p.validate().unwrap(); // k_ai(t) > 0 for all t: the parameters themselves are legal
    let err = p
        .check_feasible(
            0.0,
            &p.reference(0.0),
            &p.constraints(0.0),
            &Measurement::default(),
        )
        .unwrap_err();
    match err {
        ModelError::InfeasibleStart { t, i, z, ka } => {
            assert_eq!(t, 0.0);
            assert_eq!(i, 3);
            assert!(
                (z + 2.0 * 40.0 * 0.4 * std::f64::consts::PI).abs() < 1e-9,
                "z3 = {z}"
            );
            assert!((ka - 100.0).abs() < 1e-12, "k_a3 = {ka}");
        }
        e => panic!("expected InfeasibleStart, got {e:?}"),
    }
    let msg = err.to_string();
    assert!(msg.contains("i = 3") && msg.contains("k_a3"), "{msg}");
    // the message says what makes it infeasible: z3 = x3 - alpha2 [M12], at t = 0
    assert!(
        msg.contains("z3 = x3 - alpha2") && msg.contains("acceleration"),
        "{msg}"
    );
    assert!(!msg.contains("not the t = 0"), "{msg}");
}

/// A start time other than the t = 0 the start values are made for: the message says
/// so, with what does not fit (the position against the reference yd, [M10]).
#[test]
fn an_infeasible_start_time_is_explained() {
    let p = paper();
    let t0 = -1.3;
    let r = p.reference(t0);
    let m = Measurement::default();
    let msg = match p.check_feasible(t0, &r, &p.constraints(t0), &m) {
        Err(e @ ModelError::InfeasibleStart { .. }) => e.to_string(),
        other => panic!("the paper's start values do not fit t = {t0}: {other:?}"),
    };
    assert!(msg.contains("start time t = -1.3 s"), "{msg}");
    assert!(msg.contains("not the t = 0"), "{msg}");
    assert!(msg.contains("does not fit"), "{msg}");
}

#[test]
fn barrier_violation_is_a_typed_error() {
    let p = paper();
    let t = 2.0;
    let (r, c) = (p.reference(t), p.constraints(t));
    let w = p.initial_weights();
    let mut dw = Weights::zeros(w.n);
    // z1 beyond k_a1.
    let ka1 = c.ka[0][0];
    let m = Measurement {
        x1: r.yd[0] + 1.01 * ka1,
        x2: r.yd[1],
        x3: r.yd[2],
        pl: 0.0,
    };
    for res in [
        p.evaluate(t, &r, &c, &m, &w).map(|_| ()),
        p.weight_rhs(t, &r, &c, &m, 1.0, &w, &mut dw),
    ] {
        match res {
            Err(ModelError::BarrierViolated { t: te, i, z, ka }) => {
                assert_eq!((te, i), (t, 1));
                assert!((z - 1.01 * ka1).abs() < 1e-9);
                assert_eq!(ka, ka1);
            }
            other => panic!("expected BarrierViolated, got {other:?}"),
        }
    }
    // z2 on its barrier (z1 = 0: z2 = x2 - yd').
    let ka2 = c.ka[1][0];
    let m2 = Measurement {
        x1: r.yd[0],
        x2: r.yd[1] - ka2,
        x3: r.yd[2],
        pl: 0.0,
    };
    match p.evaluate(t, &r, &c, &m2, &w) {
        Err(ModelError::BarrierViolated { i: 2, z, ka, .. }) => {
            assert!((z + ka2).abs() < 1e-9 && ka == ka2)
        }
        other => panic!("expected BarrierViolated i = 2, got {other:?}"),
    }
    // z3 beyond k_a3 (z1 = z2 = 0: z3 = x3 - yd'').
    let m3 = Measurement {
        x3: r.yd[2] + 2.0 * c.ka[2][0],
        ..m2
    };
    let m3 = Measurement { x2: r.yd[1], ..m3 };
    assert!(matches!(
        p.evaluate(t, &r, &c, &m3, &w),
        Err(ModelError::BarrierViolated { i: 3, .. })
    ));
}

#[test]
fn non_finite_inputs_give_typed_errors() {
    let p = paper();
    let t = 1.0;
    let (r, c) = (p.reference(t), p.constraints(t));
    let w = p.initial_weights();
    let mut dw = Weights::zeros(w.n);
    let m = Measurement {
        x2: f64::NAN,
        ..Measurement::default()
    };
    assert!(matches!(
        p.evaluate(t, &r, &c, &m, &w),
        Err(ModelError::NonFinite { name: "x2", .. })
    ));
    assert!(matches!(
        p.weight_rhs(t, &r, &c, &m, 0.0, &w, &mut dw),
        Err(ModelError::NonFinite { name: "x2", .. })
    ));
    let mut r2 = r;
    r2.yd[3] = f64::INFINITY;
    assert!(matches!(
        p.evaluate(t, &r2, &c, &Measurement::default(), &w),
        Err(ModelError::NonFinite { name: "yd'''", .. })
    ));
    let mut wn = w.clone();
    wn.w[0][0] = f64::NAN;
    let (r0, c0) = (p.reference(0.0), p.constraints(0.0));
    assert!(matches!(
        p.evaluate(0.0, &r0, &c0, &Measurement::default(), &wn),
        Err(ModelError::NonFinite { name: "f1_hat", .. })
    ));
    assert!(matches!(
        p.weight_rhs(
            0.0,
            &r0,
            &c0,
            &Measurement::default(),
            f64::NAN,
            &w,
            &mut dw
        ),
        Err(ModelError::NonFinite { name: "u_held", .. })
    ));
    // W3 at zero: the denominator of [M13] vanishes.
    let mut w0 = w.clone();
    w0.w[2][0] = 0.0;
    assert!(matches!(
        p.evaluate(0.0, &r0, &c0, &Measurement::default(), &w0),
        Err(ModelError::SingularControl { .. })
    ));
}

#[test]
fn external_reference_mode_uses_the_supplied_reference() {
    let mut p = paper();
    p.reference = ReferenceMode::External;
    let r = Reference {
        yd: [5.0, 1.0, -2.0, 0.5],
    };
    let c = p.constraints(3.0);
    // x = (yd, yd', yd'') gives z1 = 0, alpha1 = yd', z2 = 0, alpha2 = alpha1' = yd'', z3 = 0.
    let m = Measurement {
        x1: 5.0,
        x2: 1.0,
        x3: -2.0,
        pl: 0.0,
    };
    let out = p.evaluate(3.0, &r, &c, &m, &p.initial_weights()).unwrap();
    assert_eq!(out.z, [0.0, 0.0, 0.0]);
    assert_eq!(out.alpha, [1.0, -2.0]);
    // N = W1 Phi1 x2 + W2 Phi2 + alpha2' with alpha2' = alpha1'' = yd''' (all z = 0).
    let n = -100.0 * 0.2 * 1.0 + 20.0 * 0.4 + 0.5;
    assert!(close(out.numerator, n, 1e-12), "{} vs {n}", out.numerator);
}

#[test]
fn pressure_g_and_saturation() {
    let p = physical();
    let GMode::Pressure { ps, floor } = p.g else {
        panic!("physical preset uses the pressure g")
    };
    // g = sqrt(max(Ps - sgn(u) PL, floor Ps)/2), sgn(0) = +1.
    assert!(close(
        p.g_value(true, 1e6),
        ((ps - 1e6) / 2.0).sqrt(),
        1e-15
    ));
    assert!(close(
        p.g_value(false, 1e6),
        ((ps + 1e6) / 2.0).sqrt(),
        1e-15
    ));
    assert!(close(
        p.g_value(true, 2.0 * ps),
        (floor * ps / 2.0).sqrt(),
        1e-15
    ));
    assert!(close(
        p.g_value(false, -2.0 * ps),
        (floor * ps / 2.0).sqrt(),
        1e-15
    ));
    // evaluate: sgn(u) = sgn(N), g with that sign and the measured PL, |u| <= u_max.
    let w = p.initial_weights();
    let mut saw = [false; 2];
    let mut saturated = false;
    for &t in times(10.0).iter().step_by(13) {
        let (r, c, mut m) = synthetic(&p, 1e-4, t);
        m.pl = 2e6 * (0.9 * t).sin();
        let out = p.evaluate(t, &r, &c, &m, &w).unwrap();
        let pos = out.numerator >= 0.0;
        saw[usize::from(pos)] = true;
        assert_eq!(out.g, p.g_value(pos, m.pl));
        assert_eq!(out.u >= 0.0, pos);
        assert!(out.u.abs() <= p.u_max);
        saturated |= out.u_unsat.abs() > p.u_max;
        if out.u_unsat.abs() <= p.u_max {
            assert_eq!(out.u, out.u_unsat);
        }
    }
    assert!(saw[0] && saw[1], "both signs of N exercised");
    // A small u_max forces saturation.
    let mut q = p;
    q.u_max = 1e-3;
    let (r, c, m) = synthetic(&q, 1e-4, 1.0);
    let out = q.evaluate(1.0, &r, &c, &m, &w).unwrap();
    assert_eq!(out.u.abs(), 1e-3);
    assert!(out.u_unsat.abs() > 1e-3);
    let _ = saturated;
}

fn gaussian(mut p: ControllerParams, grid: [usize; 3], normalized: bool) -> ControllerParams {
    p.net.kind = BasisKind::Gaussian;
    p.net.grid = grid;
    p.net.input_scale = [40.0, 60.0, 150.0];
    p.net.span = 1.0;
    p.net.width = 0.7;
    p.net.normalized = normalized;
    p
}

#[test]
fn constant_basis_estimate_is_weight_times_scale() {
    let p = paper();
    let w = p.initial_weights();
    assert_eq!(w.n, 1);
    let f = p.f_hat(
        &Measurement {
            x1: 3.0,
            x2: -7.0,
            x3: 1e4,
            pl: 0.0,
        },
        &w,
    );
    assert_eq!(f, [-100.0 * 0.2, 20.0 * 0.4, 10.0 * 0.06]);
}

#[test]
fn gaussian_basis_matches_13_and_normalised_basis_sums_to_one() {
    for normalized in [false, true] {
        let p = gaussian(paper(), [3, 4, 2], normalized);
        p.validate().unwrap();
        let n = p.net.nodes();
        assert_eq!(n, 24);
        let eta = p.net.width;
        for (k, &(x1, x2, x3)) in [
            (0.0, 0.0, 0.0),
            (13.0, -50.0, 80.0),
            (-39.0, 7.0, -149.0),
            (4e5, -3e6, 1e7),
        ]
        .iter()
        .enumerate()
        {
            let m = Measurement {
                x1,
                x2,
                x3,
                pl: 0.0,
            };
            let x = [x1 / 40.0, x2 / 60.0, x3 / 150.0];
            // phi_j through unit weight vectors: f1_hat = scale1 phi_j.
            let mut direct = vec![0.0; n];
            let mut j = 0;
            for a in 0..3 {
                for b in 0..4 {
                    for c in 0..2 {
                        let mu = [p.net.centre(0, a), p.net.centre(1, b), p.net.centre(2, c)];
                        let d2: f64 = (0..3).map(|d| (x[d] - mu[d]).powi(2)).sum();
                        direct[j] = (-d2 / (eta * eta)).exp(); // (13)
                        j += 1;
                    }
                }
            }
            let sum: f64 = direct.iter().sum();
            let mut total = 0.0;
            for (j, dj) in direct.iter().enumerate() {
                let mut w = Weights::zeros(n);
                w.w[0][j] = 1.0;
                let phi = p.f_hat(&m, &w)[0] / p.net.scale[0];
                total += phi;
                if k < 3 {
                    let expect = if normalized { dj / sum } else { *dj };
                    assert!(
                        (phi - expect).abs() <= 1e-12 * expect.abs().max(1e-300) + 1e-300,
                        "node {j}: {phi} vs {expect}"
                    );
                }
            }
            if normalized {
                // Partition of unity, also far outside the grid where every raw Gaussian
                // underflows to 0.
                assert!((total - 1.0).abs() < 1e-12, "sum phi = {total} at {m:?}");
            } else if k == 3 {
                assert_eq!(total, 0.0);
            }
        }
        // Centres span [-span, span].
        assert_eq!(p.net.centre(0, 0), -1.0);
        assert_eq!(p.net.centre(0, 2), 1.0);
        assert_eq!(p.net.centre(1, 3), 1.0);
    }
}

#[test]
fn dropped_input_does_not_change_the_basis() {
    let mut p = gaussian(paper(), [3, 3, 3], true);
    p.net.input_scale[2] = f64::INFINITY;
    let mut w = p.initial_weights();
    for j in 0..w.n {
        w.w[1][j] = (j as f64).sin();
    }
    let a = p.f_hat(
        &Measurement {
            x1: 5.0,
            x2: 3.0,
            x3: -100.0,
            pl: 0.0,
        },
        &w,
    );
    let b = p.f_hat(
        &Measurement {
            x1: 5.0,
            x2: 3.0,
            x3: 120.0,
            pl: 0.0,
        },
        &w,
    );
    assert_eq!(a, b);
}

#[test]
fn node_count_limits_and_only_active_nodes_are_touched() {
    for (grid, ok) in [
        ([1, 1, 1], true),
        ([4, 4, 16], true),
        ([256, 1, 1], true),
        ([1, 1, 0], false),
        ([257, 1, 1], false),
        ([16, 16, 2], false),
    ] {
        let p = gaussian(paper(), grid, true);
        let n = grid[0] * grid[1] * grid[2];
        match p.validate() {
            Ok(()) => assert!(ok, "grid {grid:?} accepted"),
            Err(ModelError::InvalidParameter { name, value, .. }) => {
                assert!(!ok, "grid {grid:?} rejected: {name}");
                assert!(name.starts_with("net.grid"), "{name}");
                assert!(value == n as f64 || value == 0.0);
            }
            Err(e) => panic!("{e:?}"),
        }
        if ok {
            // Weights beyond n are poisoned: a loop over all MAX_NODES would return NaN.
            let mut w = p.initial_weights();
            assert_eq!(w.n, n);
            for i in 0..3 {
                for j in n..MAX_NODES {
                    w.w[i][j] = f64::NAN;
                }
            }
            let t = 0.5;
            let (r, c, m) = synthetic(&p, 0.5, t);
            let out = p.evaluate(t, &r, &c, &m, &w).unwrap();
            assert!(out.u.is_finite());
            let mut dw = Weights::zeros(n);
            for i in 0..3 {
                for j in n..MAX_NODES {
                    dw.w[i][j] = f64::NAN;
                }
            }
            p.weight_rhs(t, &r, &c, &m, out.u, &w, &mut dw).unwrap();
            for i in 0..3 {
                assert!(dw.w[i].iter().take(n).all(|v| v.is_finite()));
                assert!(dw.w[i].iter().skip(n).all(|v| v.is_nan()), "wrote beyond n");
            }
        }
    }
    // Weights of the wrong size are refused, not indexed.
    let p = gaussian(paper(), [2, 2, 2], true);
    let w = Weights::zeros(5);
    let (r, c, m) = synthetic(&p, 0.5, 0.5);
    assert!(matches!(
        p.evaluate(0.5, &r, &c, &m, &w),
        Err(ModelError::InvalidParameter {
            name: "weights.n",
            ..
        })
    ));
}

#[test]
fn weight_law_matches_m14() {
    let base = gaussian(paper(), [3, 3, 2], true);
    let n = base.net.nodes();
    let mut w = base.initial_weights();
    for j in 0..n {
        w.w[0][j] = -100.0 + 3.0 * j as f64;
        w.w[1][j] = 20.0 - (j as f64).cos();
        w.w[2][j] = 10.0 + 0.1 * j as f64;
    }
    let t = 1.7;
    let (r, c, m) = synthetic(&base, 0.5, t);
    let u = -3.3e4;
    // Once without leakage (only the s3 terms of [M14], which are small here), once with it.
    for sigma in [[0.0; 3], base.sigma] {
        let mut p = base;
        p.sigma = sigma;
        let mut dw = Weights::zeros(n);
        p.weight_rhs(t, &r, &c, &m, u, &w, &mut dw).unwrap();
        let q = plain(&p, &r, &c, &m);
        let z3 = q.z[2];
        let s3 = z3 / (c.ka[2][0].powi(2) - z3 * z3);
        assert!(s3.abs() > 1e-6, "s3 = {s3}");
        let GMode::Constant(g) = p.g else {
            unreachable!()
        };
        for j in 0..n {
            let mut e = Weights::zeros(n);
            e.w[0][j] = 1.0;
            let phi = p.f_hat(&m, &e)[0] / p.net.scale[0];
            let sc = p.net.scale;
            let tau1 = -p.theta[0] * (sc[0] * phi * m.x2 * s3 + p.sigma[0] * w.w[0][j]);
            let tau2 = -p.theta[1] * (sc[1] * phi * s3 + p.sigma[1] * w.w[1][j]);
            let tau3 = p.theta[2] * (sc[2] * phi * s3 * g * u - p.sigma[2] * w.w[2][j]);
            assert!(tau1 != 0.0 && tau2 != 0.0 && tau3 != 0.0);
            assert!(close(dw.w[0][j], tau1, 1e-10), "tau1_{j}");
            assert!(close(dw.w[1][j], tau2, 1e-10), "tau2_{j}");
            assert!(close(dw.w[2][j], tau3, 1e-10), "tau3_{j}");
        }
    }
}

#[test]
fn sigma_modification_decays_weights_at_zero_error() {
    let p = paper();
    let t = 2.5;
    let (r, c) = (p.reference(t), p.constraints(t));
    // x = (yd, yd', yd'') makes z1 = z2 = z3 = 0, so s3 = 0 and W' = -Theta sigma W ([M14]).
    let m = Measurement {
        x1: r.yd[0],
        x2: r.yd[1],
        x3: r.yd[2],
        pl: 0.0,
    };
    let v = p.virtual_controls(t, &r, &c, &m).unwrap();
    assert_eq!(v.z, [0.0; 3]);
    let mut w = p.initial_weights();
    w.w[2][0] = 50.0; // well above the floor m_f3 = 3
    let w_start = w.clone();
    let mut dw = Weights::zeros(1);
    // Integrate W' = -Theta sigma W for 0.5 s with RK4 at frozen t and x.
    struct Frozen<'a> {
        p: &'a ControllerParams,
        t: f64,
        r: Reference,
        c: Constraints,
        m: Measurement,
    }
    impl OdeSystem<Weights> for Frozen<'_> {
        fn rhs(&mut self, _t: f64, w: &Weights, dw: &mut Weights) -> Result<(), ModelError> {
            self.p
                .weight_rhs(self.t, &self.r, &self.c, &self.m, 7.0, w, dw)
        }
    }
    let mut sys = Frozen { p: &p, t, r, c, m };
    let mut rk = Rk4::new(&w);
    let h = 1e-3;
    for _ in 0..500 {
        rk.step(&mut sys, 0.0, &mut w, h).unwrap();
        p.apply_w3_floor(&mut w);
    }
    for i in 0..3 {
        let expect = w_start.w[i][0] * (-p.theta[i] * p.sigma[i] * 0.5).exp();
        assert!(
            close(w.w[i][0], expect, 1e-9),
            "W{}: {} vs {expect}",
            i + 1,
            w.w[i][0]
        );
        assert!(w.w[i][0].abs() < w_start.w[i][0].abs());
    }
    p.weight_rhs(t, &r, &c, &m, 7.0, &w, &mut dw).unwrap();
    assert!(dw.w[0][0] > 0.0 && dw.w[1][0] < 0.0 && dw.w[2][0] < 0.0);
}

#[test]
fn w3_floor_holds() {
    let mut p = gaussian(paper(), [2, 2, 2], true);
    p.sigma = [0.0; 3]; // only the s3 g u term of [M14] acts: its sign is set by u
    let n = p.net.nodes();
    let t = 1.0;
    let (r, c, m) = synthetic(&p, 0.5, t);
    let v = p.virtual_controls(t, &r, &c, &m).unwrap();
    assert!(v.z[2].abs() > 1e-3);
    // Pick u so that s3 g u < 0: tau3 < 0 pushes W3 down (about -1/s per component).
    let u = -v.z[2].signum() * 1e6;
    let mut w = p.initial_weights();
    for j in 0..n {
        w.w[2][j] = if j % 2 == 0 { p.m_f3 } else { p.m_f3 - 0.5 };
    }
    let mut dw = Weights::zeros(n);
    p.weight_rhs(t, &r, &c, &m, u, &w, &mut dw).unwrap();
    for j in 0..n {
        assert_eq!(
            dw.w[2][j], 0.0,
            "W3_{j}' must be 0 at the floor when pushing down"
        );
    }
    // Above the floor the same push is not blocked.
    let mut w_hi = w.clone();
    for j in 0..n {
        w_hi.w[2][j] = p.m_f3 + 1.0;
    }
    p.weight_rhs(t, &r, &c, &m, u, &w_hi, &mut dw).unwrap();
    assert!((0..n).all(|j| dw.w[2][j] < 0.0));
    // At the floor a push up passes.
    p.weight_rhs(t, &r, &c, &m, -u, &w, &mut dw).unwrap();
    assert!((0..n).all(|j| dw.w[2][j] > 0.0));
    // apply_w3_floor lifts components below the floor and leaves the others.
    p.apply_w3_floor(&mut w);
    assert!((0..n).all(|j| w.w[2][j] == p.m_f3));
    // Integrate with the push-down held: W3 never goes below m_f3.
    struct Push<'a> {
        p: &'a ControllerParams,
        t: f64,
        r: Reference,
        c: Constraints,
        m: Measurement,
        u: f64,
    }
    impl OdeSystem<Weights> for Push<'_> {
        fn rhs(&mut self, _t: f64, w: &Weights, dw: &mut Weights) -> Result<(), ModelError> {
            self.p
                .weight_rhs(self.t, &self.r, &self.c, &self.m, self.u, w, dw)
        }
    }
    let mut sys = Push {
        p: &p,
        t,
        r,
        c,
        m,
        u,
    };
    let mut w = w_hi;
    let mut rk = Rk4::new(&w);
    for _ in 0..2000 {
        rk.step(&mut sys, 0.0, &mut w, 1e-2).unwrap();
        let below = (0..n).any(|j| w.w[2][j] < p.m_f3);
        p.apply_w3_floor(&mut w);
        assert!((0..n).all(|j| w.w[2][j] >= p.m_f3));
        let _ = below;
    }
    assert!((0..n).all(|j| w.w[2][j] == p.m_f3), "the floor was reached");
}

#[test]
fn norm_projection_bounds_w1_w2() {
    let mut p = gaussian(paper(), [2, 2, 1], true);
    p.sigma = [0.0; 3]; // no leakage: without projection the weights grow without bound
    p.w_norm_max = [250.0, 60.0];
    p.validate().unwrap();
    let n = p.net.nodes();
    let t = 1.0;
    let (r, c, m) = synthetic(&p, 0.5, t);
    // Gains that make the s3 terms of [M14] move W1, W2 by ~200/s.
    let mut dw = Weights::zeros(n);
    p.theta = [1.0, 1.0, 0.0];
    p.weight_rhs(t, &r, &c, &m, 1.0, &p.initial_weights(), &mut dw)
        .unwrap();
    let nd = |i: usize| dw.w[i].iter().take(n).map(|v| v * v).sum::<f64>().sqrt();
    p.theta = [200.0 / nd(0), 200.0 / nd(1), 0.0];
    struct Hold<'a> {
        p: &'a ControllerParams,
        t: f64,
        r: Reference,
        c: Constraints,
        m: Measurement,
    }
    impl OdeSystem<Weights> for Hold<'_> {
        fn rhs(&mut self, _t: f64, w: &Weights, dw: &mut Weights) -> Result<(), ModelError> {
            self.p
                .weight_rhs(self.t, &self.r, &self.c, &self.m, 1.0, w, dw)
        }
    }
    let norm = |w: &Weights, i: usize| w.w[i].iter().take(n).map(|v| v * v).sum::<f64>().sqrt();
    for post_step in [false, true] {
        let mut sys = Hold { p: &p, t, r, c, m };
        let mut w = p.initial_weights();
        let mut rk = Rk4::new(&w);
        let mut reached = [false; 2];
        for _ in 0..3000 {
            rk.step(&mut sys, 0.0, &mut w, 1e-3).unwrap();
            if post_step {
                p.apply_w3_floor(&mut w);
            }
            for (i, hit) in reached.iter_mut().enumerate() {
                let nm = norm(&w, i);
                let bound = p.w_norm_max[i];
                // The continuous projection keeps ||W|| <= M; a fixed-step integrator drifts
                // outward by O(h) (the right-hand side switches inside a step, and moving
                // along the sphere's tangent leaves it); apply_w3_floor removes that drift.
                // Unprojected, ||W|| would pass 600 within the 3 s.
                // (Observed here: 1e-3 without, 2e-16 with the post-step projection.)
                let tol = if post_step { 1e-12 } else { 5e-3 };
                assert!(nm <= bound * (1.0 + tol), "||W{}|| = {nm} > {bound}", i + 1);
                *hit |= nm >= bound * (1.0 - 1e-6);
            }
        }
        assert!(reached[0] && reached[1], "projection became active");
        // On the sphere, with the outward push, the projected derivative is tangential.
        let mut dw = Weights::zeros(n);
        p.weight_rhs(t, &r, &c, &m, 1.0, &w, &mut dw).unwrap();
        for i in 0..2 {
            let wd: f64 = (0..n).map(|j| w.w[i][j] * dw.w[i][j]).sum();
            let scale = norm(&w, i) * norm(&dw, i);
            assert!(wd <= 1e-9 * scale, "W{}^T W{}' = {wd:e}", i + 1, i + 1);
        }
    }
}

fn expect_invalid(p: ControllerParams, name: &str, value: f64) {
    let named = match p.validate() {
        Err(ModelError::InvalidParameter {
            name: got,
            value: v,
            ..
        }) => vec![(got, v)],
        // a relation between parameters names every one of them
        Err(ModelError::InvalidCombination { names, values, .. }) => {
            names.iter().copied().zip(values).collect()
        }
        other => panic!("expected InvalidParameter {name}, got {other:?}"),
    };
    assert!(
        named
            .iter()
            .any(|&(n, v)| n == name && (v == value || (v.is_nan() && value.is_nan()))),
        "{name} = {value} not among {named:?}"
    );
    let msg = p.validate().unwrap_err().to_string();
    assert!(msg.contains(name), "{msg}");
}

#[test]
fn bad_parameters_are_named() {
    let base = paper();
    base.validate().unwrap();
    physical().validate().unwrap();
    let mut gaussian_ok = gaussian(paper(), [4, 4, 4], true);
    gaussian_ok.w_norm_max = [1e4, 1e4];
    gaussian_ok.validate().unwrap();

    let set = |f: &dyn Fn(&mut ControllerParams)| {
        let mut p = base;
        f(&mut p);
        p
    };
    expect_invalid(set(&|p| p.gamma[0] = 0.0), "gain.gamma1", 0.0);
    expect_invalid(set(&|p| p.gamma[2] = f64::NAN), "gain.gamma3", f64::NAN);
    expect_invalid(set(&|p| p.delta[1] = 0.0), "gain.delta2", 0.0);
    expect_invalid(set(&|p| p.theta[2] = -1.0), "adapt.Theta3", -1.0);
    expect_invalid(set(&|p| p.sigma[0] = -0.1), "adapt.sigma1", -0.1);
    expect_invalid(set(&|p| p.d[1] = -1.0), "constraint.D2", -1.0);
    // k_a1 = c1 - |a1| - D1 must stay > 0: a large a1 names a1 (the one set), c1 and D1
    let big_a = set(&|p| p.kb_a[0] = 1e3);
    expect_invalid(big_a, "constraint.a1", 1e3);
    expect_invalid(big_a, "constraint.c1", big_a.kb_c[0]);
    // c_2 - |a_2| - D_2 = 60 - 2 - 58.5 < 0: k_a2(t) would reach 0.
    expect_invalid(set(&|p| p.d[1] = 58.5), "constraint.c2", 60.0);
    expect_invalid(set(&|p| p.kb_a[0] = -41.0), "constraint.c1", 40.0);
    expect_invalid(
        set(&|p| p.kb_a[2] = f64::INFINITY),
        "constraint.a3",
        f64::INFINITY,
    );
    expect_invalid(set(&|p| p.wd = f64::NAN), "reference.wd", f64::NAN);
    expect_invalid(
        set(&|p| p.kb_w = f64::INFINITY),
        "constraint.w",
        f64::INFINITY,
    );
    expect_invalid(
        set(&|p| p.ad = f64::INFINITY),
        "reference.Ad",
        f64::INFINITY,
    );
    expect_invalid(set(&|p| p.m_f3 = 0.0), "adapt.mf3", 0.0);
    expect_invalid(set(&|p| p.w0[2] = 2.0), "adapt.W3_start", 2.0);
    expect_invalid(set(&|p| p.u_max = 0.0), "command.u_max", 0.0);
    expect_invalid(set(&|p| p.u_max = f64::NAN), "command.u_max", f64::NAN);
    expect_invalid(set(&|p| p.net.scale[2] = 0.0), "net.Phi3", 0.0);
    expect_invalid(set(&|p| p.net.width = 0.0), "net.width", 0.0);
    expect_invalid(set(&|p| p.net.span = -1.0), "net.span", -1.0);
    expect_invalid(set(&|p| p.net.input_scale[1] = 0.0), "net.scale_x2", 0.0);
    expect_invalid(set(&|p| p.g = GMode::Constant(0.0)), "g", 0.0);
    expect_invalid(
        set(&|p| {
            p.g = GMode::Pressure {
                ps: -1.0,
                floor: 0.1,
            }
        }),
        "g.Ps",
        -1.0,
    );
    expect_invalid(
        set(&|p| {
            p.g = GMode::Pressure {
                ps: 7e6,
                floor: 0.0,
            }
        }),
        "g.floor",
        0.0,
    );
    expect_invalid(
        set(&|p| {
            p.g = GMode::Pressure {
                ps: 7e6,
                floor: 1.5,
            }
        }),
        "g.floor",
        1.5,
    );
    expect_invalid(set(&|p| p.w_norm_max[1] = 0.0), "adapt.M2", 0.0);
    // Initial weights outside the projection ball.
    expect_invalid(set(&|p| p.w_norm_max[0] = 50.0), "adapt.W1_start", -100.0);
    // u_max = +inf and w_norm_max = +inf are legal.
    set(&|p| p.u_max = f64::INFINITY).validate().unwrap();
}

#[test]
fn invalid_grid_never_panics() {
    let p = gaussian(paper(), [300, 1, 1], true);
    assert!(p.validate().is_err());
    let w = Weights::zeros(MAX_NODES);
    let m = Measurement::default();
    assert_eq!(p.f_hat(&m, &w), [0.0; 3]);
    let (r, c) = (p.reference(0.0), p.constraints(0.0));
    assert!(matches!(
        p.evaluate(0.0, &r, &c, &m, &w),
        Err(ModelError::InvalidParameter {
            name: "net.grid1*net.grid2*net.grid3",
            ..
        })
    ));
    let mut dw = Weights::zeros(MAX_NODES);
    assert!(p.weight_rhs(0.0, &r, &c, &m, 1.0, &w, &mut dw).is_err());
}
