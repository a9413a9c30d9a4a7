//! Agreement of the plant variants: lumped [M4], two-chamber [M5], state space [M6].

use super::*;

/// Small command about the centre: 0.05 V (0.5 % of u_max) at 5 Hz, on the physical plant.
fn small_command(t: f64) -> PlantInputs {
    inputs(0.05 * (2.0 * PI * 5.0 * t).sin())
}

#[test]
fn lumped_and_two_chamber_agree_for_small_motions() {
    // Two-chamber [M5] vs lumped [M4] for x << V0/A (V0/A = 0.2 m here). The lumped model
    // drops (a) the variation of the chamber stiffness, Bv A^2 (1/V1 + 1/V2) =
    // (4 Bv A^2/Ve)(1 + O((A x/V0)^2)) for V01 = V02, and (b) the drift of P1 + P2 away from
    // Ps, which the flows and volumes drive at first order in A x/V0 times the pressure
    // change. Both effects are O(A max|x|/V0) relative or smaller. The tolerance is
    // 2 A max|x|/V0 of max|x| (here 0.37 %: about 1.4e-6 m for max|x| = 3.7e-4 m; observed
    // 1e-10 m, the symmetric V01 = V02 case cancels the first order). A wrong sign or factor
    // anywhere in [M2]/[M5] gives an O(1) relative difference, a missing leakage term ~7 %.
    let p = physical();
    let l = with_variant(p, PlantVariant::Lumped);
    let (h, n) = (1e-4, 2000); // 0.2 s
    let tc = simulate(
        &p,
        p.initial_state(0.0, 0.0, 3.5e6, 3.5e6),
        small_command,
        h,
        n,
    )
    .unwrap();
    let lu = simulate(
        &l,
        l.initial_state(0.0, 0.0, 3.5e6, 3.5e6),
        small_command,
        h,
        n,
    )
    .unwrap();
    let xmax = max_abs(tc.iter().map(|s| s[0]));
    let err = max_abs(tc.iter().zip(&lu).map(|(a, b)| a[0] - b[0]));
    let plmax = max_abs(tc.iter().map(|s| s[2] - s[3]));
    let plerr = max_abs(tc.iter().zip(&lu).map(|(a, b)| (a[2] - a[3]) - b[2]));
    let rel = p.area * xmax / p.v01;
    assert!(
        xmax > 1e-4,
        "the test must move the piston: max|x| = {xmax}"
    );
    assert!(
        err <= 2.0 * rel * xmax,
        "max|x_2ch - x_lumped| = {err:e} vs max|x| = {xmax:e} (A x/V0 = {rel:e})"
    );
    assert!(
        plerr <= 2.0 * rel * plmax,
        "max|PL_2ch - PL_lumped| = {plerr:e} vs max|PL| = {plmax:e}"
    );
}

#[test]
fn two_chamber_flow_error_acts_like_half_the_lumped_one() {
    // [M5] puts w/2 into each chamber; summed with V1 = V2 = Ve/2 this is a load-flow error
    // of w/2 in [M4] terms (dynamics.rs module documentation). Pin that: the two-chamber
    // plant with w matches the lumped plant with w/2 (and not with w).
    let p = physical();
    let l = with_variant(p, PlantVariant::Lumped);
    let w = 2e-7;
    let (h, n) = (1e-4, 2000);
    let tc = simulate(
        &p,
        p.initial_state(0.0, 0.0, 3.5e6, 3.5e6),
        |_| PlantInputs {
            w,
            ..PlantInputs::default()
        },
        h,
        n,
    )
    .unwrap();
    let run_lumped = |wl: f64| {
        simulate(
            &l,
            l.initial_state(0.0, 0.0, 3.5e6, 3.5e6),
            |_| PlantInputs {
                w: wl,
                ..PlantInputs::default()
            },
            h,
            n,
        )
        .unwrap()
    };
    let half = run_lumped(0.5 * w);
    let full = run_lumped(w);
    let xmax = max_abs(tc.iter().map(|s| s[0]));
    let err_half = max_abs(tc.iter().zip(&half).map(|(a, b)| a[0] - b[0]));
    let err_full = max_abs(tc.iter().zip(&full).map(|(a, b)| a[0] - b[0]));
    let rel = p.area * xmax / p.v01;
    assert!(
        xmax > 5e-5,
        "the test must move the piston: max|x| = {xmax}"
    );
    assert!(
        err_half <= 2.0 * rel * xmax,
        "w/2: {err_half:e} of {xmax:e}"
    );
    assert!(err_full >= 0.3 * xmax, "w: {err_full:e} of {xmax:e}");
}

/// Lumped SI states (x, v, PL) and inputs at which [M6] is checked; u of both signs.
fn lumped_cases(p: &PlantParams) -> Vec<(PlantState, PlantInputs)> {
    let mut v = Vec::new();
    for &(x, vel, pl) in &[
        (0.0, 0.0, 0.0),
        (0.01, 0.05, 1.2e6),
        (-0.02, -0.1, -2.5e6),
        (0.005, 0.2, 0.3 * p.ps),
    ] {
        for &(u, d, d_dot, w) in &[
            (0.0, 0.0, 0.0, 0.0),
            (3.0, 150.0, -400.0, 2e-7),
            (-4.0, -80.0, 900.0, -1e-7),
        ] {
            v.push((
                PlantState::new(x, vel, pl, 0.0, 0.0),
                PlantInputs { u, d, d_dot, w },
            ));
        }
    }
    v
}

#[test]
fn state_space_f_terms_match_the_chain_rule_of_the_lumped_model() {
    // x3 = (A PL - b v - d)/m, so x3' = (A PL' - b v' - d')/m with PL', v' from the lumped
    // rhs ([M1], [M4]). [M6] must reproduce it with g = sqrt((Ps - sgn(u) PL)/2), the g of
    // [M3]: -f1 v - f2 + f3 g u.
    let mut p = physical();
    p.cm = 3e-12;
    let l = with_variant(p, PlantVariant::Lumped);
    let mut s = with_variant(p, PlantVariant::StateSpace);
    s.length_scale = 1.0;
    let (lc, sc) = (l.coeffs(), s.coeffs());
    for (xl, inp) in lumped_cases(&p) {
        let mut dl = PlantState::zeros();
        lc.rhs(0.0, &xl, &inp, &mut dl).unwrap();
        let da = (p.area * dl[2] - p.b * dl[1] - inp.d_dot) / p.m;
        let a = (p.area * xl[2] - p.b * xl[1] - inp.d) / p.m;
        let xs = PlantState::new(xl[0], xl[1], a, 0.0, 0.0);
        let [f1, f2, f3] = sc.state_space_f(&xs, &inp);
        let sgn = if inp.u >= 0.0 { 1.0 } else { -1.0 };
        let g = ((p.ps - sgn * xl[2]) / 2.0).sqrt();
        let m6 = -f1 * xl[1] - f2 + f3 * g * inp.u;
        let scale = da.abs().max(f1.abs() * xl[1].abs()).max(1e-9);
        assert!(
            (m6 - da).abs() <= 1e-10 * scale,
            "state {xl:?} inputs {inp:?}: [M6] {m6:e} vs chain rule {da:e}"
        );
        // The lumped plant's own f terms are the same functions.
        assert_eq!(lc.state_space_f(&xl, &inp)[0], f1);
        let f2l = lc.state_space_f(&xl, &inp)[1];
        assert!((f2l - f2).abs() <= 1e-12 * f2.abs().max(1e-9));
        // At PL = 0 the constant g equals [M3]'s g: the full StateSpace rhs matches.
        if xl[2] == 0.0 {
            let mut ds = PlantState::zeros();
            sc.rhs(0.0, &xs, &inp, &mut ds).unwrap();
            assert!((ds[2] - da).abs() <= 1e-10 * scale, "{} vs {da}", ds[2]);
            assert_eq!((ds[0], ds[1]), (xl[1], a));
        }
    }
    // f1 and f3 are the presets' nominal values (erratum b^2/m^2 included).
    let [f1, _, f3] = sc.state_space_f(&PlantState::zeros(), &PlantInputs::default());
    assert!((f1 - presets::nominal_f1(&p)).abs() <= 1e-12 * f1.abs());
    assert!((f3 - presets::nominal_f3(&p)).abs() <= 1e-12 * f3.abs());
}

#[test]
fn state_space_f_terms_match_finite_differences_of_the_lumped_acceleration() {
    // Independent of the chain rule above: integrate the lumped model with a load force
    // d(t) = d0 + d1 t (so d' = d1 really acts) and differentiate a(t) = (A PL - b v - d)/m
    // by a central difference; its O(h^2 a''') error is far below the tolerance.
    let mut p = physical();
    p.cm = 3e-12;
    let l = with_variant(p, PlantVariant::Lumped);
    let mut s = with_variant(p, PlantVariant::StateSpace);
    s.length_scale = 1.0;
    let sc = s.coeffs();
    let h = 1e-6;
    for (xl, inp) in lumped_cases(&p) {
        let (d0, d1) = (inp.d, inp.d_dot);
        let input = move |t: f64| PlantInputs {
            d: d0 + d1 * t,
            ..inp
        };
        let accel = |x: &PlantState, t: f64| (p.area * x[2] - p.b * x[1] - (d0 + d1 * t)) / p.m;
        let fwd = simulate(&l, xl, input, h, 1).unwrap();
        let bwd = simulate(&l, xl, input, -h, 1).unwrap();
        let da_fd = (accel(&fwd[1], h) - accel(&bwd[1], -h)) / (2.0 * h);
        let a = accel(&xl, 0.0);
        let xs = PlantState::new(xl[0], xl[1], a, 0.0, 0.0);
        let [f1, f2, f3] = sc.state_space_f(&xs, &inp);
        let sgn = if inp.u >= 0.0 { 1.0 } else { -1.0 };
        let g = ((p.ps - sgn * xl[2]) / 2.0).sqrt();
        let m6 = -f1 * xl[1] - f2 + f3 * g * inp.u;
        let scale = m6.abs().max(1.0);
        assert!(
            (m6 - da_fd).abs() <= 1e-5 * scale,
            "state {xl:?} inputs {inp:?}: [M6] {m6:e} vs finite difference {da_fd:e}"
        );
    }
}

#[test]
fn state_space_si_trajectory_matches_lumped_at_small_load_pressure() {
    // The StateSpace plant uses g = sqrt(Ps/2) instead of sqrt((Ps - sgn(u) PL)/2): a
    // relative flow difference of at most max|PL|/(2 Ps) (about 4e-3 here: the 5 Hz
    // acceleration needs |PL| up to 6e4 Pa). Over 0.2 s the position error must stay below
    // 3 times that relative bound of max|x| (observed: about half of it).
    let p = physical();
    let l = with_variant(p, PlantVariant::Lumped);
    let mut s = with_variant(p, PlantVariant::StateSpace);
    s.length_scale = 1.0;
    let (h, n) = (1e-4, 2000);
    let lu = simulate(&l, l.initial_state(0.0, 0.0, 0.0, 0.0), small_command, h, n).unwrap();
    let ss = simulate(&s, s.initial_state(0.0, 0.0, 0.0, 0.0), small_command, h, n).unwrap();
    let xmax = max_abs(lu.iter().map(|x| x[0]));
    let plmax = max_abs(lu.iter().map(|x| x[2]));
    let err = max_abs(lu.iter().zip(&ss).map(|(a, b)| a[0] - b[0]));
    let bound = plmax / (2.0 * p.ps);
    assert!(xmax > 1e-4 && bound < 1e-2, "max|x| {xmax}, bound {bound}");
    assert!(err <= 3.0 * bound * xmax, "{err:e} vs {:e}", bound * xmax);
    // The acceleration state follows the lumped model's (A PL - b v)/m along the way.
    let amax = max_abs(ss.iter().map(|x| x[2]));
    let aerr = max_abs(
        lu.iter()
            .zip(&ss)
            .map(|(a, b)| (p.area * a[2] - p.b * a[1]) / p.m - b[2]),
    );
    // The acceleration is more sensitive: sgn(u) PL makes the lumped g jump by ~PL/Ps
    // when u changes sign, which rings the lightly damped hydraulic mode (observed 4.3 times
    // the bound; the ratio stays the same for 10x larger or smaller commands, i.e. the g
    // difference is the only discrepancy).
    assert!(
        aerr <= 10.0 * bound * amax,
        "{aerr:e} vs {:e}",
        bound * amax
    );
}

#[test]
fn mm_state_space_gives_1000_times_the_si_trajectory() {
    // X = λ x exactly solves the scaled [M6] (dynamics.rs): λ = 1000 must give 1000 times the
    // λ = 1 trajectory, with every input (u, d, d', w) active. A missing λ on any term
    // breaks this by far more than rounding.
    let mm = paper();
    let mut si = mm;
    si.length_scale = 1.0;
    let input = |t: f64| PlantInputs {
        u: 2.0 * (3.0 * t).sin(),
        d: 5.0 * (2.0 * t).sin(),
        d_dot: 10.0 * (2.0 * t).cos(),
        w: 1e-6 * (t.sin() + 2.0),
    };
    let x0_si = si.initial_state(1e-3, 2e-3, 0.4, 0.1);
    let x0_mm = mm.initial_state(1.0, 2.0, 0.4, 0.1);
    for i in 0..3 {
        assert!((x0_mm[i] - 1000.0 * x0_si[i]).abs() <= 1e-12 * x0_mm[i].abs());
    }
    let (h, n) = (1e-3, 2000);
    let a = simulate(&si, x0_si, input, h, n).unwrap();
    let b = simulate(&mm, x0_mm, input, h, n).unwrap();
    for i in 0..3 {
        let scale = max_abs(b.iter().map(|x| x[i]));
        assert!(scale > 0.0);
        let err = max_abs(a.iter().zip(&b).map(|(s, m)| 1000.0 * s[i] - m[i]));
        assert!(err <= 1e-10 * scale, "state {i}: {err:e} of {scale:e}");
    }
    // Pressures and flows are physical (Pa, m3/s) in both unit systems.
    let (oa, ob) = (
        si.outputs(&a[n], &input(2.0)),
        mm.outputs(&b[n], &input(2.0)),
    );
    assert!(
        (oa.pl - ob.pl).abs() <= 1e-9 * oa.pl.abs(),
        "{oa:?} vs {ob:?}"
    );
    assert!((oa.q1 - ob.q1).abs() <= 1e-12 * oa.q1.abs());
    let (ma, mb) = (si.measure(&a[n]), mm.measure(&b[n]));
    assert!((ma.pl - mb.pl).abs() <= 1e-9 * ma.pl.abs().max(1e-30));
}
