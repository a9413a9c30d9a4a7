//! Warnings, the stroke limit, non-finite values, saturation and spool lag.

use super::*;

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
