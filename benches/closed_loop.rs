//! Closed-loop cost per RK4 step (plant + controller + adaptive law, u held): prints
//! ns/step for each preset and for Gaussian networks of 1, 16, 64 and 256 nodes, and the
//! wall time of the physical preset's 0..50 s at 1e-4 s (500 000 steps).
//! Run with `cargo bench --bench closed_loop`. Figures only: nothing here asserts a time.

use servo_fmu::closed_loop::ClosedLoop;
use servo_fmu::presets::{self, Preset};
use std::hint::black_box;
use std::time::Instant;

/// Median ns per step over `reps` runs of `steps` steps.
fn ns_per_step(p: Preset, steps: u64, reps: usize) -> (f64, bool) {
    let mut times = Vec::with_capacity(reps);
    let mut ok = true;
    for _ in 0..reps {
        let mut cl = ClosedLoop::new(p, 0.0).expect("feasible start");
        let t0 = Instant::now();
        for k in 0..steps {
            if cl.step_to(p.step, (k + 1) as f64 * p.step).is_err() {
                ok = false;
                break;
            }
        }
        let dt = t0.elapsed().as_secs_f64();
        black_box(cl.sample());
        times.push(dt * 1e9 / steps as f64);
    }
    times.sort_by(|a, b| a.total_cmp(b));
    (times[times.len() / 2], ok)
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 1 } else { 5 };
    println!("closed-loop cost per RK4 step (median of {reps} runs)");
    println!("{:<28} {:>12} {:>8}", "configuration", "ns/step", "ran ok");
    let paper = presets::paper();
    let (ns, ok) = ns_per_step(paper, 50_000, reps);
    println!("{:<28} {:>12.1} {:>8}", "paper (1e-3 s)", ns, ok);
    let phys = presets::physical();
    let (ns, ok) = ns_per_step(phys, 500_000, reps);
    println!("{:<28} {:>12.1} {:>8}", "physical (1e-4 s)", ns, ok);
    println!(
        "physical 0..50 s at 1e-4 s: {:.1} ms for 500 000 steps",
        ns * 500_000.0 / 1e6
    );
    for n in [1usize, 16, 64, 256] {
        let mut p = presets::physical();
        p.controller.net = presets::gaussian_network(n, &p);
        let steps = if n >= 64 { 20_000 } else { 100_000 };
        let (ns, ok) = ns_per_step(p, steps, reps);
        println!(
            "{:<28} {:>12.1} {:>8}",
            format!("physical, Gaussian n = {n}"),
            ns,
            ok
        );
    }
}
