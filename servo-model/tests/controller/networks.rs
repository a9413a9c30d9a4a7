//! The RBF networks (3.2) and the adaptive law [M14]: bases, node counts, sigma modification, the W3 floor, the norm projection.

use super::*;
use crate::derivatives::*;

pub(crate) fn gaussian(
    mut p: ControllerParams,
    grid: [usize; 3],
    normalized: bool,
) -> ControllerParams {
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
