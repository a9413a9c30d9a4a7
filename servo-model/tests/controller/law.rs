//! The control law [M13]: an independent transcription, the Lyapunov decrease, feasibility, typed errors, the external reference, g and saturation.

use super::*;
use crate::derivatives::*;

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
