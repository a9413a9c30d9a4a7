//! Gaussian networks against the constant basis on the physical preset (model.md 3.2, 4.2;
//! docs/gaussian-tuning.md): RMS z1 over the last 10 s, max |u|, the smallest error-barrier
//! margin min_t (k_ai - |z_i|)/k_ai(centre) over 0..50 s, and wall time per step, with the
//! flow error w on and off. A third row per case is a control experiment, not a preset: the
//! constant basis with its Theta2, Theta3 raised to the Gaussian's *effective* rate
//! Theta_i mean(sum_j phi_j^2), measured along the Gaussian run.
//! Run with `cargo run --release --example gaussian_tuning`.

use servo_model::closed_loop::ClosedLoop;
use servo_model::controller::Weights;
use servo_model::presets::{self, Preset};
use servo_model::summary::Summary;
use std::time::Instant;

#[derive(Clone, Copy)]
struct Run {
    s: Summary,
    ns_per_step: f64,
    /// mean over t >= 10 s of sum_j phi_j^2 (1 for the constant basis)
    phi2: f64,
}

fn run(p: Preset) -> Run {
    let c = &p.controller;
    let n = (p.t_stop / p.step).round() as u64;
    // pass 1: figures, and sum_j phi_j^2 every 100 steps for t >= 10 s (phi_j = f_hat
    // with W = e_j)
    let mut cl = ClosedLoop::new(p, 0.0).expect("feasible start");
    let mut s = Summary::new(p.t_stop);
    s.add(&cl.sample());
    let nodes = c.net.nodes();
    let mut w = Weights::zeros(nodes);
    let (mut acc, mut cnt) = (0.0, 0.0);
    for k in 0..n {
        if let Err(e) = cl.step_to(p.step, (k + 1) as f64 * p.step) {
            panic!("stopped with {e}\n{}", s.report());
        }
        s.add(&cl.sample());
        if k % 100 == 99 && cl.t >= 10.0 {
            let m = cl.measure();
            for j in 0..nodes {
                w.w[0][j] = 1.0;
                acc += (c.f_hat(&m, &w)[0] / c.net.scale[0]).powi(2);
                w.w[0][j] = 0.0;
            }
            cnt += 1.0;
        }
    }
    // pass 2: solver steps only (as benches/closed_loop.rs times them)
    let mut cl = ClosedLoop::new(p, 0.0).unwrap();
    let start = Instant::now();
    for k in 0..n {
        cl.step_to(p.step, (k + 1) as f64 * p.step).unwrap();
    }
    let ns_per_step = start.elapsed().as_secs_f64() * 1e9 / n as f64;
    std::hint::black_box(cl.sample());
    Run {
        s,
        ns_per_step,
        phi2: acc / cnt,
    }
}

fn margin(p: &Preset, s: &Summary) -> f64 {
    let c = &p.controller;
    (0..3)
        .map(|i| s.error_margin[i] / (c.kb_c[i] - c.d[i]))
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    println!("| basis | w | Theta | RMS z1 last 10 s [m] | max abs u [V] | min barrier margin | ns/step |");
    println!("|---|---|---|---|---|---|---|");
    for w_on in [true, false] {
        let mut c = presets::physical();
        let mut g = presets::physical_gaussian();
        if !w_on {
            c.w_amp = 0.0;
            g.w_amp = 0.0;
        }
        let rg = run(g);
        let mut cm = c;
        for i in 1..3 {
            cm.controller.theta[i] = g.controller.theta[i] * rg.phi2;
        }
        for (name, p, r) in [
            ("constant (preset)", c, run(c)),
            ("Gaussian 3x3 (x1, x2)", g, rg),
            ("constant, matched rate", cm, run(cm)),
        ] {
            let th = p.controller.theta;
            println!(
                "| {name} | {} | ({}, {:.4}, {:.3e}) | {:.3e} | {:.3} | {:.3} | {:.0} |",
                if w_on { "on" } else { "off" },
                th[0],
                th[1],
                th[2],
                r.s.rms_z1_tail(),
                r.s.max_abs_u,
                margin(&p, &r.s),
                r.ns_per_step
            );
        }
        println!(
            "(w {}: Gaussian mean sum phi^2 = {:.4})",
            if w_on { "on" } else { "off" },
            rg.phi2
        );
    }
}
