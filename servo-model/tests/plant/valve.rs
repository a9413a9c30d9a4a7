//! Equilibrium and the valve signs [M2], [M3].

use super::*;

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
