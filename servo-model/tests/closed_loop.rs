//! Closed-loop checks in pure Rust (no FMI): both presets keep every constraint over 0..50 s,
//! coarse steps end in the typed barrier error, Gaussian networks against the constant
//! basis. Run in release mode (`cargo test --release`): each run is 5e4..5e5 RK4 steps.
//! Margins and figures are printed (`-- --nocapture` shows them).

use servo_model::closed_loop::ClosedLoop;
use servo_model::model::ModelError;
use servo_model::presets::{self, Preset};
use servo_model::summary::Summary;

/// Runs a preset from 0 to `t_stop`, sampling the summary at every solver step.
#[allow(clippy::result_large_err)] // a test helper: the summary up to the failure is the point
fn run(p: Preset, t_stop: f64) -> Result<Summary, (ModelError, Summary)> {
    let mut cl = ClosedLoop::new(p, 0.0).map_err(|e| (e, Summary::new(t_stop)))?;
    let mut s = Summary::new(t_stop);
    s.add(&cl.sample());
    let n = (t_stop / p.step).round() as u64;
    for k in 0..n {
        if let Err(e) = cl.step_to(p.step, (k + 1) as f64 * p.step) {
            return Err((e, s));
        }
        s.add(&cl.sample());
    }
    Ok(s)
}

fn check_all_constraints(name: &str, p: Preset) -> Summary {
    let s = match run(p, 50.0) {
        Ok(s) => s,
        Err((e, s)) => panic!("{name}: stopped with {e}\n{}", s.report()),
    };
    println!("{name}:\n{}", s.report());
    assert!(
        (s.t_last - 50.0).abs() < 1e-9,
        "{name}: ran to {}",
        s.t_last
    );
    for i in 0..3 {
        assert!(
            s.state_margin[i] > 0.0,
            "{name}: state constraint {} violated, margin {}",
            i + 1,
            s.state_margin[i]
        );
        assert!(
            s.error_margin[i] > 0.0,
            "{name}: error barrier {} violated, margin {}",
            i + 1,
            s.error_margin[i]
        );
    }
    assert!(s.max_abs_u.is_finite() && s.max_abs_u > 0.0);
    s
}

#[test]
fn paper_preset_keeps_every_constraint_over_50_s() {
    let s = check_all_constraints("paper", presets::paper());
    // the tracking error is far inside its barrier most of the time
    assert!(s.rms_z1() < 0.5 * presets::paper().controller.kb_c[0]);
}

#[test]
fn physical_preset_keeps_every_constraint_over_50_s() {
    let p = presets::physical();
    let s = check_all_constraints("physical", p);
    assert!(
        s.max_abs_u <= p.plant.u_max + 1e-12,
        "saturation: {}",
        s.max_abs_u
    );
}

#[test]
fn physical_preset_at_1ms_stops_with_the_barrier_error() {
    let mut p = presets::physical();
    p.step = 1e-3;
    match run(p, 50.0) {
        Ok(s) => panic!(
            "expected a barrier crossing at h = 1e-3, got\n{}",
            s.report()
        ),
        Err((ModelError::BarrierViolated { t, i, z, ka }, s)) => {
            println!(
                "physical @ 1e-3: barrier crossed at t = {t}, i = {i}, z = {z:e}, ka = {ka:e}"
            );
            assert!((1..=3).contains(&i));
            assert!(z.is_finite() && ka.is_finite() && z.abs() >= ka);
            assert!(t > 0.0 && t < 50.0);
            // every reported sample before the crossing was finite and inside the barriers
            assert!(s.error_margin.iter().all(|m| m.is_finite()));
        }
        Err((e, _)) => panic!("expected BarrierViolated, got {e}"),
    }
}

#[test]
fn infeasible_start_is_refused_with_the_offending_index() {
    // model.md 2: with the paper's numbers D_i = Y_{i-1} = (20, 10, 50) is infeasible
    let mut p = presets::paper();
    p.controller.d = [20.0, 10.0, 50.0];
    match ClosedLoop::new(p, 0.0) {
        Err(ModelError::InfeasibleStart { i, z, ka, .. }) => {
            assert!(z.abs() >= ka || ka <= 0.0, "i = {i}, z = {z}, ka = {ka}");
        }
        Ok(_) => panic!("start must be refused"),
        Err(e) => panic!("wrong error {e}"),
    }
}

#[test]
fn interval_splitting_does_not_change_the_trajectory() {
    // advance(h) with many short intervals vs. one long one: same solver steps up to the
    // rounding of t_k = t0 + k h.
    let p = presets::paper();
    let mut a = ClosedLoop::new(p, 0.0).unwrap();
    let mut b = ClosedLoop::new(p, 0.0).unwrap();
    for _ in 0..200 {
        a.advance(0.01).unwrap();
    }
    b.advance(2.0).unwrap();
    let (sa, sb) = (a.sample(), b.sample());
    assert!((sa.t - 2.0).abs() < 1e-12 && (sb.t - 2.0).abs() < 1e-12);
    for i in 0..3 {
        let scale = 1.0 + sa.x[i].abs();
        assert!(
            (sa.x[i] - sb.x[i]).abs() < 1e-9 * scale,
            "x{}: {} vs {}",
            i + 1,
            sa.x[i],
            sb.x[i]
        );
    }
    // a partial last step: 0.0105 = 10 steps of 1e-3 + one of 5e-4
    let mut c = ClosedLoop::new(p, 0.0).unwrap();
    c.advance(0.0105).unwrap();
    assert!((c.t - 0.0105).abs() < 1e-15);
}

/// Gaussian networks against the constant basis on the physical preset, with the flow
/// error on and off. Prints the table for the README; the Gaussian configuration must not
/// be worse than the constant basis in RMS z1 over the last 10 s.
#[test]
fn gaussian_networks_not_worse_than_constant_basis() {
    println!("| basis | w | RMS z1 last 10 s [m] | max abs u [V] |");
    println!("|---|---|---|---|");
    for w_on in [true, false] {
        let mut base = presets::physical();
        if !w_on {
            base.w_amp = 0.0;
        }
        let constant = check_all_constraints("constant", base);
        let mut g = base;
        g.controller = presets::physical_gaussian().controller;
        let gaussian = check_all_constraints("gaussian", g);
        for (name, s) in [("constant", &constant), ("gaussian", &gaussian)] {
            println!(
                "| {name} | {} | {:.3e} | {:.3} |",
                if w_on { "on" } else { "off" },
                s.rms_z1_tail(),
                s.max_abs_u
            );
        }
        assert!(
            gaussian.rms_z1_tail() <= constant.rms_z1_tail(),
            "w {}: Gaussian RMS z1 {:e} worse than constant {:e}",
            w_on,
            gaussian.rms_z1_tail(),
            constant.rms_z1_tail()
        );
    }
}

/// `Summary::add_loop` (servo-sim's per-step sampling, with the measurement the step's
/// evaluation made) gives the figures of `Summary::add` of the full sample, bit for bit, and
/// the evaluation's measurement is that of the state.
#[test]
fn add_loop_matches_add_of_the_sample() {
    let mut g = presets::physical();
    g.controller.net = presets::gaussian_network(27, &g);
    for p in [presets::paper(), presets::physical(), g] {
        let mut cl = ClosedLoop::new(p, 0.0).unwrap();
        let (mut a, mut b) = (Summary::new(1.0), Summary::new(1.0));
        for k in 0..3000 {
            cl.step_to(p.step, (k + 1) as f64 * p.step).unwrap();
            a.add_loop(&cl);
            b.add(&cl.sample());
            let (m, n) = (cl.evaluated_measurement().unwrap(), cl.measure());
            assert_eq!(
                [m.x1, m.x2, m.x3, m.pl].map(f64::to_bits),
                [n.x1, n.x2, n.x3, n.pl].map(f64::to_bits),
                "step {k}"
            );
        }
        assert_eq!(a, b);
    }
}
