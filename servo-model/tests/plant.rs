//! Integration tests of the plant (model.md section 1): equilibrium, valve signs, agreement
//! of the three variants, the mm scaling of [M6], parameter validation, warnings, stroke
//! limit, saturation and spool lag.

use servo_model::model::{ModelError, ModelWarning};
use servo_model::ode::{OdeSystem, Rk4};
use servo_model::plant::{
    PlantCoeffs, PlantInputs, PlantParams, PlantState, PlantVariant, WarningLatch,
};
use servo_model::presets;
use std::f64::consts::PI;

/// The plant driven by inputs that are a function of time (evaluated at every RK4 stage).
struct Driven<F: Fn(f64) -> PlantInputs> {
    c: PlantCoeffs,
    input: F,
}

impl<F: Fn(f64) -> PlantInputs> OdeSystem<PlantState> for Driven<F> {
    fn rhs(&mut self, t: f64, x: &PlantState, dx: &mut PlantState) -> Result<(), ModelError> {
        let inp = (self.input)(t);
        self.c.rhs(t, x, &inp, dx)
    }
}

/// Integrates `n` RK4 steps of size `h` from `x0`; returns the states at t = 0, h, ..., n h.
fn simulate<F: Fn(f64) -> PlantInputs>(
    p: &PlantParams,
    x0: PlantState,
    input: F,
    h: f64,
    n: usize,
) -> Result<Vec<PlantState>, ModelError> {
    let mut sys = Driven {
        c: p.coeffs(),
        input,
    };
    let mut x = x0;
    let mut rk = Rk4::new(&x);
    let mut out = Vec::with_capacity(n + 1);
    out.push(x);
    for k in 0..n {
        rk.step(&mut sys, k as f64 * h, &mut x, h)?;
        out.push(x);
    }
    Ok(out)
}

fn physical() -> PlantParams {
    presets::physical().plant
}

fn paper() -> PlantParams {
    presets::paper().plant
}

fn with_variant(mut p: PlantParams, v: PlantVariant) -> PlantParams {
    p.variant = v;
    p
}

fn inputs(u: f64) -> PlantInputs {
    PlantInputs {
        u,
        ..PlantInputs::default()
    }
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

// ---------------------------------------------------------------------------------------
// Equilibrium

#[test]
fn centred_piston_at_rest_stays_at_rest() {
    let phys = physical();
    let mut asym = phys;
    asym.v02 = 2.5 * asym.v01; // unequal dead volumes: the centre is still an equilibrium
    asym.pr = 0.3e6;
    asym.tau_v = 5e-3;
    let mid = |p: &PlantParams| 0.5 * (p.ps + p.pr);
    let cases = [
        ("two-chamber physical", phys),
        ("two-chamber asymmetric, Pr > 0, spool lag", asym),
        ("lumped physical", with_variant(phys, PlantVariant::Lumped)),
        ("state-space paper (mm)", paper()),
    ];
    for (label, p) in cases {
        p.validate().unwrap();
        let x0 = p.initial_state(0.0, 0.0, mid(&p), mid(&p));
        let mut dx = PlantState::repeat(1.0);
        p.rhs(0.0, &x0, &inputs(0.0), &mut dx).unwrap();
        assert_eq!(
            dx,
            PlantState::zeros(),
            "{label}: derivative at rest {dx:?}"
        );
        let traj = simulate(&p, x0, |_| inputs(0.0), 1e-4, 10_000).unwrap();
        let last = traj.last().unwrap();
        assert_eq!(*last, x0, "{label}: moved to {last:?}");
    }
}

// ---------------------------------------------------------------------------------------
// Valve signs [M2], [M3]

#[test]
fn command_sign_sets_flow_and_pressure_direction() {
    let p = physical();
    let x0 = p.initial_state(0.0, 0.0, 0.5 * p.ps, 0.5 * p.ps);
    let mut dx = PlantState::zeros();

    let o = p.outputs(&x0, &inputs(1.0));
    assert!(o.q1 > 0.0 && o.q2 > 0.0, "u > 0: {o:?}");
    p.rhs(0.0, &x0, &inputs(1.0), &mut dx).unwrap();
    assert!(
        dx[2] > 0.0 && dx[3] < 0.0,
        "u > 0 fills chamber 1, drains 2: {dx:?}"
    );

    let o = p.outputs(&x0, &inputs(-1.0));
    assert!(o.q1 < 0.0 && o.q2 < 0.0, "u < 0: {o:?}");
    p.rhs(0.0, &x0, &inputs(-1.0), &mut dx).unwrap();
    assert!(
        dx[2] < 0.0 && dx[3] > 0.0,
        "u < 0 drains chamber 1, fills 2: {dx:?}"
    );

    // Lumped: u > 0 raises PL and gives the load flow of [M3] (with the /2).
    let l = with_variant(p, PlantVariant::Lumped);
    let xl = l.initial_state(0.0, 0.0, 0.5 * p.ps, 0.5 * p.ps);
    l.rhs(0.0, &xl, &inputs(1.0), &mut dx).unwrap();
    assert!(dx[2] > 0.0);
    let o = l.outputs(&xl, &inputs(1.0));
    let q = p.kf * (p.ps / 2.0).sqrt();
    assert!((o.q1 - q).abs() < 1e-15 * q && o.q1 == o.q2, "{o:?}");
}

#[test]
fn zero_or_negative_pressure_drop_gives_zero_flow_not_nan() {
    let p = physical();
    let mut dx = PlantState::zeros();
    // P1 = Ps (zero drop on the supply edge), P2 = Pr (zero drop on the return edge).
    let x = p.initial_state(0.0, 0.0, p.ps, p.pr);
    let o = p.outputs(&x, &inputs(2.0));
    assert_eq!((o.q1, o.q2), (0.0, 0.0));
    // Over-pressure and cavitation: negative drops, still zero and finite.
    let x = p.initial_state(0.0, 0.0, 1.3 * p.ps, -0.1 * p.ps);
    let o = p.outputs(&x, &inputs(2.0));
    assert_eq!((o.q1, o.q2), (0.0, 0.0));
    p.rhs(0.0, &x, &inputs(2.0), &mut dx).unwrap();
    assert!(dx.iter().all(|v| v.is_finite()));
    // The other branch: u < 0 meters P1 -> tank and supply -> P2.
    let x = p.initial_state(0.0, 0.0, -0.1 * p.ps, 1.3 * p.ps);
    let o = p.outputs(&x, &inputs(-2.0));
    assert_eq!((o.q1, o.q2), (0.0, 0.0));
    // Lumped: |PL| beyond Ps - Pr on the metering side.
    let l = with_variant(p, PlantVariant::Lumped);
    let x = l.initial_state(0.0, 0.0, 1.5 * p.ps, 0.0);
    let o = l.outputs(&x, &inputs(2.0));
    assert_eq!(o.q1, 0.0);
    l.rhs(0.0, &x, &inputs(2.0), &mut dx).unwrap();
    assert!(dx.iter().all(|v| v.is_finite()));
}

// ---------------------------------------------------------------------------------------
// Agreement of the variants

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

// ---------------------------------------------------------------------------------------
// Measurement and outputs

#[test]
fn measurement_uses_pressures_and_no_load_force() {
    let p = physical();
    let x = PlantState::new(0.01, 0.03, 4.2e6, 2.9e6, 0.0);
    let d = 120.0;
    let inp = PlantInputs {
        d,
        ..PlantInputs::default()
    };
    let meas = p.measure(&x);
    let out = p.outputs(&x, &inp);
    let pl = 4.2e6 - 2.9e6;
    assert_eq!(meas.pl, pl);
    assert_eq!(out.pl, pl);
    let x3 = (p.area * pl - p.b * 0.03) / p.m;
    assert!((meas.x3 - x3).abs() <= 1e-12 * x3.abs());
    // The true acceleration includes -d/m; the measured one cannot know d.
    assert!((out.a - (x3 - d / p.m)).abs() <= 1e-12 * x3.abs());
    assert_eq!((meas.x1, meas.x2), (0.01, 0.03));

    // StateSpace: x3 is the state; PL in Pa from (m x3 + b x2)/(λ A).
    let s = paper();
    let xs = s.initial_state(10.0, 5.0, 3.0, 1.0);
    let m = s.measure(&xs);
    assert_eq!(m.x3, xs[2]);
    let pl = (s.m * xs[2] + s.b * xs[1]) / (s.length_scale * s.area);
    assert!((m.pl - pl).abs() <= 1e-12 * pl.abs());
    assert!(
        (m.pl - 2.0).abs() <= 1e-12,
        "initial PL = p1 - p2 = 2 Pa, got {}",
        m.pl
    );
    let o = s.outputs(&xs, &PlantInputs::default());
    assert!((o.pl - 2.0).abs() <= 1e-12);
    assert!((o.p1 - o.p2 - 2.0).abs() <= 1e-12 && (o.p1 + o.p2 - s.ps).abs() <= 1e-12);
}

#[test]
fn initial_state_layouts() {
    let p = physical();
    assert_eq!(
        p.initial_state(0.01, 0.2, 4e6, 3e6),
        PlantState::new(0.01, 0.2, 4e6, 3e6, 0.0)
    );
    let l = with_variant(p, PlantVariant::Lumped);
    assert_eq!(
        l.initial_state(0.01, 0.2, 4e6, 3e6),
        PlantState::new(0.01, 0.2, 1e6, 0.0, 0.0)
    );
    let s = paper();
    let x = s.initial_state(1.0, 2.0, 0.0, 0.0);
    assert_eq!(x, PlantState::new(1.0, 2.0, -s.b * 2.0 / s.m, 0.0, 0.0));
}

// ---------------------------------------------------------------------------------------
// Validation

fn expect_invalid(p: &PlantParams, name: &str, value: f64) {
    let e = p.validate().expect_err("invalid");
    let named = match e {
        ModelError::InvalidParameter {
            name: n, value: v, ..
        } => vec![(n, v)],
        // a relation between parameters names every one of them
        ModelError::InvalidCombination { names, values, .. } => {
            names.iter().copied().zip(values).collect()
        }
        other => panic!("expected InvalidParameter {name} = {value}, got {other:?}"),
    };
    assert!(
        named
            .iter()
            .any(|&(n, v)| n == name && ((v.is_nan() && value.is_nan()) || v == value)),
        "{e}: expected {name} = {value} among {named:?}"
    );
    let msg = e.to_string();
    assert!(msg.contains(name), "message must name {name}: {msg}");
    assert!(
        msg.contains(&format!("{value:e}")),
        "message must give {value:e}: {msg}"
    );
}

/// A relation between two parameters names both, so the one that was set is named: a
/// return pressure above the supply pressure names supply.Pr (not only supply.Ps).
#[test]
fn a_broken_relation_names_every_parameter_in_it() {
    let mut p = physical();
    p.pr = 1e8;
    expect_invalid(&p, "supply.Pr", 1e8);
    expect_invalid(&p, "supply.Ps", p.ps);
    let msg = p.validate().unwrap_err().to_string();
    assert!(
        msg.contains("Pr < Ps") && msg.contains("change any of them"),
        "{msg}"
    );
    let mut p = physical();
    p.v01 = 1e-6;
    expect_invalid(&p, "cylinder.V01", 1e-6);
    expect_invalid(&p, "cylinder.A", p.area);
}

#[test]
fn presets_validate() {
    physical().validate().unwrap();
    paper().validate().unwrap();
    with_variant(physical(), PlantVariant::Lumped)
        .validate()
        .unwrap();
}

#[test]
fn bad_parameters_give_the_named_error() {
    let base = physical();
    type Edit = fn(&mut PlantParams);
    let cases: &[(Edit, &str, f64)] = &[
        (|p| p.m = 0.0, "load.m", 0.0),
        (|p| p.m = f64::INFINITY, "load.m", f64::INFINITY),
        (|p| p.area = -2e-4, "cylinder.A", -2e-4),
        (|p| p.bv = f64::NAN, "oil.Bv", f64::NAN),
        (|p| p.b = -1.0, "load.b", -1.0),
        (|p| p.v01 = 0.0, "cylinder.V01", 0.0),
        (|p| p.v02 = -4e-5, "cylinder.V02", -4e-5),
        (|p| p.ps = 0.0, "supply.Ps", 0.0),
        (|p| p.pr = 8e6, "supply.Ps", 7e6),
        (|p| p.pr = -1.0, "supply.Pr", -1.0),
        (|p| p.cm = -1e-12, "cylinder.Cm", -1e-12),
        (|p| p.kf = f64::NAN, "valve.Kf", f64::NAN),
        (|p| p.u_max = 0.0, "valve.u_max", 0.0),
        (|p| p.u_max = f64::NAN, "valve.u_max", f64::NAN),
        (|p| p.tau_v = -1e-3, "valve.tau", -1e-3),
        (|p| p.tau_v = f64::INFINITY, "valve.tau", f64::INFINITY),
        (|p| p.length_scale = 0.0, "length_scale", 0.0),
        (
            |p| p.stroke = f64::INFINITY,
            "cylinder.stroke",
            f64::INFINITY,
        ),
        (|p| p.stroke = 0.0, "cylinder.stroke", 0.0),
        // A stroke = 2e-4 * 0.25 = 5e-5 > V01 = 4e-5: chamber 1 would reach zero volume.
        (|p| p.stroke = 0.25, "cylinder.stroke", 0.25),
        (
            |p| {
                p.v02 = 1e-5;
                p.stroke = 0.1
            },
            "cylinder.stroke",
            0.1,
        ),
    ];
    for (edit, name, value) in cases {
        let mut p = base;
        edit(&mut p);
        expect_invalid(&p, name, *value);
    }
    // Allowed edge values.
    let mut p = base;
    p.u_max = f64::INFINITY;
    p.tau_v = 0.0;
    p.b = 0.0;
    p.cm = 0.0;
    p.pr = 1e5;
    p.validate().unwrap();
    // An infinite stroke is fine for the lumped and state-space forms only.
    let mut l = with_variant(base, PlantVariant::Lumped);
    l.stroke = f64::INFINITY;
    l.validate().unwrap();
    l.stroke = f64::NAN;
    expect_invalid(&l, "cylinder.stroke", f64::NAN);
    let mut s = paper();
    s.length_scale = f64::NAN;
    expect_invalid(&s, "length_scale", f64::NAN);
}

// ---------------------------------------------------------------------------------------
// Warnings, stroke limit, non-finite values

#[test]
fn check_state_latches_and_rearms() {
    let p = physical();
    let mut latch = WarningLatch::default();
    let ok = p.initial_state(0.0, 0.0, 3.5e6, 3.5e6);
    let high = p.initial_state(0.0, 0.0, 7.2e6, 3.5e6);
    let low = p.initial_state(0.0, 0.0, 3.5e6, -1e4);
    assert_eq!(p.check_state(0.0, &ok, &mut latch), None);
    match p.check_state(1.0, &high, &mut latch) {
        Some(ModelWarning::PressureOutOfRange {
            t,
            name,
            value,
            lo,
            hi,
        }) => {
            assert_eq!((t, name, value, lo, hi), (1.0, "P1", 7.2e6, 0.0, 7e6));
        }
        w => panic!("expected a P1 warning, got {w:?}"),
    }
    // Still out of range (now P2): no new warning.
    assert_eq!(p.check_state(2.0, &low, &mut latch), None);
    assert_eq!(p.check_state(3.0, &high, &mut latch), None);
    // Back in range re-arms.
    assert_eq!(p.check_state(4.0, &ok, &mut latch), None);
    assert!(matches!(
        p.check_state(5.0, &low, &mut latch),
        Some(ModelWarning::PressureOutOfRange { name: "P2", .. })
    ));
    // Volume below 5 % of V02 (x > 0.95 V02/A = 0.19 m), together with a pressure
    // excursion that is already latched: the volume warning still comes, once.
    let near = p.initial_state(0.1905, 0.0, 3.5e6, -1e4);
    match p.check_state(6.0, &near, &mut latch) {
        Some(ModelWarning::VolumeNearZero {
            chamber, volume, ..
        }) => {
            assert_eq!(chamber, 2);
            assert!((volume - (p.v02 - p.area * 0.1905)).abs() < 1e-18);
        }
        w => panic!("expected a volume warning, got {w:?}"),
    }
    assert_eq!(p.check_state(7.0, &near, &mut latch), None);
    // Both start at once: pressure first, volume on the next call.
    let mut latch = WarningLatch::default();
    let both = p.initial_state(-0.1905, 0.0, 7.5e6, 3.5e6);
    assert!(matches!(
        p.check_state(0.0, &both, &mut latch),
        Some(ModelWarning::PressureOutOfRange { name: "P1", .. })
    ));
    assert!(matches!(
        p.check_state(0.0, &both, &mut latch),
        Some(ModelWarning::VolumeNearZero { chamber: 1, .. })
    ));
    assert_eq!(p.check_state(0.0, &both, &mut latch), None);
    // Lumped: P1, P2 = (Ps + Pr +- PL)/2 leave [Pr, Ps] when |PL| > Ps - Pr.
    let l = with_variant(p, PlantVariant::Lumped);
    let mut latch = WarningLatch::default();
    assert_eq!(
        l.check_state(0.0, &l.initial_state(0.0, 0.0, 6.9e6, 0.0), &mut latch),
        None
    );
    assert!(matches!(
        l.check_state(0.0, &l.initial_state(0.0, 0.0, 0.0, 7.1e6), &mut latch),
        Some(ModelWarning::PressureOutOfRange { name: "P1", value, .. }) if value == -0.05e6
    ));
}

#[test]
fn pressure_warning_fires_once_per_excursion_in_a_simulation() {
    // Closed valve, a load force ramped up to 3000 N > A Ps = 1400 N and back down, twice:
    // the trapped oil is compressed beyond Ps in chamber 1 and below Pr in chamber 2. Each
    // excursion gives exactly one warning, near the time where A PL = A Ps, i.e. d = 1400 N.
    let mut p = physical();
    p.b = 4000.0; // damping ratio ~0.5, so the pressures follow the ramp monotonically
    p.cm = 0.0; // no leakage creep: quasi-statically A PL = d
    let period = 2.0;
    let load = move |t: f64| {
        let s = (t % period) / period;
        3000.0 * (1.0 - (2.0 * s - 1.0).abs())
    };
    let h = 1e-4;
    let n = (2.0 * period / h) as usize;
    let traj = simulate(
        &p,
        p.initial_state(0.0, 0.0, 3.5e6, 3.5e6),
        |t| PlantInputs {
            d: load(t),
            ..PlantInputs::default()
        },
        h,
        n,
    )
    .unwrap();
    let mut latch = WarningLatch::default();
    let mut times = Vec::new();
    for (k, x) in traj.iter().enumerate() {
        if let Some(w) = p.check_state(k as f64 * h, x, &mut latch) {
            match w {
                ModelWarning::PressureOutOfRange { t, .. } => times.push(t),
                other => panic!("unexpected warning {other:?}"),
            }
        }
    }
    // d = 1400 N on the way up at t = 1400/3000 s into each period.
    let expected = [1400.0 / 3000.0, period + 1400.0 / 3000.0];
    assert_eq!(times.len(), 2, "warning times {times:?}");
    for (t, e) in times.iter().zip(expected) {
        assert!(
            (t - e).abs() < 0.02,
            "warning at {t} s, expected near {e} s"
        );
    }
}

#[test]
fn stroke_limit_error_when_a_chamber_volume_reaches_zero() {
    // Soft oil (Bv = 1 kPa) and a coasting piston: nothing stops it before V2 = V02 - A x
    // reaches 0 at x = V02/A = 0.2 m. Before the error, one volume warning.
    let mut p = physical();
    p.bv = 1e3;
    p.stroke = 0.19;
    p.validate().unwrap();
    let c = p.coeffs();
    let mut sys = Driven {
        c,
        input: |_| PlantInputs::default(),
    };
    let mut x = p.initial_state(0.0, 1.0, 3.5e6, 3.5e6);
    let mut rk = Rk4::new(&x);
    let h = 1e-4;
    let mut latch = WarningLatch::default();
    let mut warnings = Vec::new();
    let mut result = Ok(());
    for k in 0..10_000 {
        let before = x;
        result = rk.step(&mut sys, k as f64 * h, &mut x, h);
        if result.is_err() {
            assert_eq!(x, before, "a failed step leaves the state untouched");
            break;
        }
        if let Some(w) = p.check_state((k + 1) as f64 * h, &x, &mut latch) {
            warnings.push(w);
        }
    }
    match result {
        Err(ModelError::StrokeLimit { chamber, volume, t }) => {
            assert_eq!(chamber, 2);
            assert!(volume <= 0.0);
            assert!(t > 0.2 && t < 0.3, "t = {t}");
        }
        other => panic!("expected a stroke-limit error, got {other:?}"),
    }
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(matches!(
        warnings[0],
        ModelWarning::VolumeNearZero { chamber: 2, .. }
    ));
    // Directly: V1 <= 0 at x = -V01/A.
    let mut dx = PlantState::zeros();
    let x = p.initial_state(-p.v01 / p.area, 0.0, 3.5e6, 3.5e6);
    assert!(matches!(
        p.rhs(0.5, &x, &PlantInputs::default(), &mut dx),
        Err(ModelError::StrokeLimit { chamber: 1, t, .. }) if t == 0.5
    ));
}

#[test]
fn non_finite_values_are_reported_by_name() {
    let p = physical();
    let x = p.initial_state(0.0, 0.0, 3.5e6, 3.5e6);
    let mut dx = PlantState::zeros();
    match p.rhs(0.25, &x, &inputs(f64::NAN), &mut dx) {
        Err(ModelError::NonFinite { t, name, value }) => {
            assert_eq!(t, 0.25);
            assert_eq!(name, "dP1/dt");
            assert!(value.is_nan());
        }
        other => panic!("{other:?}"),
    }
    let mut q = p;
    q.u_max = f64::INFINITY;
    assert!(matches!(
        q.rhs(0.0, &x, &inputs(f64::INFINITY), &mut dx),
        Err(ModelError::NonFinite { .. })
    ));
    let s = paper();
    let xs = s.initial_state(0.0, 0.0, 0.0, 0.0);
    let bad = PlantInputs {
        d: f64::INFINITY,
        ..PlantInputs::default()
    };
    assert!(matches!(
        s.rhs(0.0, &xs, &bad, &mut dx),
        Err(ModelError::NonFinite { name: "dx3/dt", .. })
    ));
    let l = with_variant(p, PlantVariant::Lumped);
    let xl = PlantState::new(0.0, f64::NAN, 0.0, 0.0, 0.0);
    assert!(matches!(
        l.rhs(0.0, &xl, &inputs(0.0), &mut dx),
        Err(ModelError::NonFinite { name: "dx/dt", .. })
    ));
}

// ---------------------------------------------------------------------------------------
// Saturation and spool lag

#[test]
fn static_spool_saturates_the_command() {
    let p = physical(); // u_max = 10 V, tau_v = 0
    let x = p.initial_state(0.0, 0.0, 3.5e6, 3.5e6);
    let at = |u: f64| p.outputs(&x, &inputs(u));
    assert_eq!(at(25.0), at(10.0));
    assert_eq!(at(-25.0), at(-10.0));
    assert!(at(9.0).q1 < at(10.0).q1);
    let mut dx = PlantState::zeros();
    p.rhs(0.0, &x, &inputs(25.0), &mut dx).unwrap();
    assert_eq!(dx[4], 0.0, "static spool: the spool state does not move");
    let mut none = p;
    none.u_max = f64::INFINITY;
    assert!(none.outputs(&x, &inputs(25.0)).q1 > at(10.0).q1);
}

#[test]
fn spool_lag_step_response_is_first_order() {
    // tau_v x_s' = sat(u) - x_s: a step of 25 V saturated at 10 V gives
    // x_s = 10 (1 - exp(-t/tau_v)). RK4's error at h/tau = 0.01 is ~1e-12 relative.
    let mut p = physical();
    p.tau_v = 0.01;
    for &u in &[25.0f64, -25.0, 4.0] {
        let target = u.clamp(-p.u_max, p.u_max);
        let x0 = p.initial_state(0.0, 0.0, 3.5e6, 3.5e6);
        let h = 1e-4;
        let traj = simulate(&p, x0, |_| inputs(u), h, 500).unwrap();
        for (k, x) in traj.iter().enumerate() {
            let t = k as f64 * h;
            let exact = target * (1.0 - (-t / p.tau_v).exp());
            assert!(
                (x[4] - exact).abs() <= 1e-9 * target.abs(),
                "u = {u}, t = {t}: x_s = {} vs {exact}",
                x[4]
            );
        }
        // The flow follows the spool, not the command: closed at t = 0, ~open after 5 tau.
        let o0 = p.outputs(&x0, &inputs(u));
        assert_eq!((o0.q1, o0.q2), (0.0, 0.0));
        let last = traj.last().unwrap();
        let q = p.outputs(last, &inputs(u)).q1;
        let mut stat = p;
        stat.tau_v = 0.0;
        let q_static = stat.outputs(last, &inputs(u)).q1;
        assert!((q - q_static * (1.0 - (-5.0f64).exp())).abs() <= 1e-6 * q_static.abs());
    }
}
