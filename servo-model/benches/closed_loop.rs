//! Closed-loop cost per RK4 step (plant + controller + adaptive law, u held): prints
//! ns/step for each preset and for Gaussian networks of 1, 16, 64 and 256 nodes, and the
//! wall time of the physical preset's 0..50 s at 1e-4 s (500 000 steps). Also the parts on
//! their own: the plant's RK4 step (4 dependent rhs calls, with cached [`PlantCoeffs`] and
//! through [`PlantParams::rhs`]), the controller's work per step (1 evaluate + 4 weight_rhs
//! at fixed inputs) and one reference + constraints evaluation (the t-only work of a time
//! point).
//!
//! ```text
//! cargo bench --bench closed_loop                    # everything, median of 5 runs
//! cargo bench --bench closed_loop -- --quick         # one run each
//! cargo bench --bench closed_loop -- physical        # only rows whose label contains "physical"
//! cargo bench --bench closed_loop -- 'n = 1$'        # a trailing $ anchors at the label's end
//! cargo bench --bench closed_loop -- --steps 20000   # override the step counts
//! ```
//! For instruction counts per step, run the bench binary under callgrind with collection
//! limited to the timed loop:
//! `valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*closed_loop*timed*'
//! target/release/deps/closed_loop-* --quick --steps 20000 'n = 64'` and divide the total by
//! the step count. Figures only: nothing here asserts a time.

use servo_model::closed_loop::ClosedLoop;
use servo_model::controller::{ControllerParams, Measurement, Reference, Weights};
use servo_model::model::ModelError;
use servo_model::ode::{OdeSystem, Rk4};
use servo_model::plant::{PlantCoeffs, PlantInputs, PlantParams, PlantState, PlantVariant};
use servo_model::presets::{self, Preset};
use std::hint::black_box;
use std::time::Instant;

struct Opts {
    reps: usize,
    steps: Option<u64>,
    filter: Vec<String>,
}

impl Opts {
    fn parse() -> Opts {
        let mut o = Opts {
            reps: 5,
            steps: None,
            filter: Vec::new(),
        };
        let mut it = std::env::args().skip(1);
        while let Some(a) = it.next() {
            match a.as_str() {
                "--quick" => o.reps = 1,
                "--steps" => o.steps = it.next().and_then(|s| s.parse().ok()),
                "--bench" => {}
                s if s.starts_with("--") => {}
                s => o.filter.push(s.to_string()),
            }
        }
        o
    }
    fn wants(&self, label: &str) -> bool {
        self.filter.is_empty()
            || self.filter.iter().any(|f| match f.strip_suffix('$') {
                Some(end) => label.ends_with(end),
                None => label.contains(f.as_str()),
            })
    }
    fn steps(&self, default: u64) -> u64 {
        self.steps.unwrap_or(default)
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

/// The timed closed loop (not inlined, so that callgrind can collect it alone).
#[inline(never)]
fn timed_closed_loop(cl: &mut ClosedLoop, step: f64, steps: u64) -> bool {
    for k in 0..steps {
        if cl.step_to(step, (k + 1) as f64 * step).is_err() {
            return false;
        }
    }
    true
}

/// Median ns per step over `reps` runs of `steps` steps.
fn ns_per_step(p: Preset, steps: u64, reps: usize) -> (f64, bool) {
    let mut times = Vec::with_capacity(reps);
    let mut ok = true;
    for _ in 0..reps {
        let mut cl = ClosedLoop::new(p, 0.0).expect("feasible start");
        let t0 = Instant::now();
        ok &= timed_closed_loop(&mut cl, p.step, steps);
        let dt = t0.elapsed().as_secs_f64();
        black_box(cl.sample());
        times.push(dt * 1e9 / steps as f64);
    }
    (median(times), ok)
}

struct Cached(PlantCoeffs, PlantInputs);
impl OdeSystem<PlantState> for Cached {
    fn rhs(&mut self, t: f64, x: &PlantState, dx: &mut PlantState) -> Result<(), ModelError> {
        self.0.rhs(t, x, &self.1, dx)
    }
}
struct Fresh(PlantParams, PlantInputs);
impl OdeSystem<PlantState> for Fresh {
    fn rhs(&mut self, t: f64, x: &PlantState, dx: &mut PlantState) -> Result<(), ModelError> {
        self.0.rhs(t, x, &self.1, dx)
    }
}

/// The plant's RK4 step alone (formerly the ignored test `tests/plant.rs::rk4_step_timing`).
#[inline(never)]
fn timed_plant<S: OdeSystem<PlantState>>(sys: &mut S, x0: PlantState, h: f64, n: u64) -> f64 {
    let mut x = x0;
    let mut rk = Rk4::new(&x);
    let start = Instant::now();
    for k in 0..n {
        rk.step(sys, k as f64 * h, &mut x, h).expect("plant step");
    }
    black_box(&x);
    start.elapsed().as_secs_f64() / n as f64 * 1e9
}

/// A point near the reference with non-zero errors (as in tests/controller.rs).
fn synthetic(p: &ControllerParams, eps: f64, t: f64) -> (Reference, Measurement) {
    let r = p.reference(t);
    let (s1, c1) = (1.7 * t).sin_cos();
    let (s2, c2) = (2.3 * t + 0.4).sin_cos();
    let s3 = (0.6 * t).sin();
    let c3 = (0.6 * t).cos();
    let e = eps * (s1 + 0.5 * c2 + 0.2 * s3);
    let e1 = eps * (1.7 * c1 - 0.5 * 2.3 * s2 + 0.2 * 0.6 * c3);
    let e2 = eps * (-1.7 * 1.7 * s1 - 0.5 * 2.3 * 2.3 * c2 - 0.2 * 0.36 * s3);
    let m = Measurement {
        x1: r.yd[0] + e,
        x2: r.yd[1] + e1,
        x3: r.yd[2] + e2,
        pl: 0.0,
    };
    (r, m)
}

/// The controller's work of one step at fixed inputs: 1 evaluate + 4 weight_rhs, reference
/// and constraints precomputed at 3 times (formerly the ignored test
/// `tests/controller.rs::bench_controller_step`).
#[inline(never)]
fn timed_controller(p: &ControllerParams, eps: f64, steps: u64) -> f64 {
    let mut w = p.initial_weights();
    let mut dw = Weights::zeros(w.n);
    let h = 1e-4;
    let pts = [1.0, 1.0 + h / 2.0, 1.0 + h].map(|t| {
        let (r, m) = synthetic(p, eps, t);
        (r, p.constraints(t), m)
    });
    let [(r0, c0, m0), (r1, c1, m1), (r2, c2, m2)] = &pts;
    let mut acc = 0.0;
    let start = Instant::now();
    for k in 0..steps {
        let t = 1.0 + black_box(k as f64 * 0.0);
        let out = p.evaluate(t, r0, c0, m0, &w).expect("evaluate");
        p.weight_rhs(t, r0, c0, m0, out.u, &w, &mut dw)
            .expect("rhs");
        p.weight_rhs(t, r1, c1, m1, out.u, &w, &mut dw)
            .expect("rhs");
        p.weight_rhs(t, r1, c1, m1, out.u, &w, &mut dw)
            .expect("rhs");
        p.weight_rhs(t, r2, c2, m2, out.u, &w, &mut dw)
            .expect("rhs");
        acc += out.u + dw.w[0][0];
        black_box(&mut w);
    }
    let ns = start.elapsed().as_nanos() as f64 / steps as f64;
    black_box(acc);
    ns
}

/// One reference [M7] + constraints [M8]-[M9] (with their time gains) evaluation.
#[inline(never)]
fn timed_time_point(p: &ControllerParams, steps: u64) -> f64 {
    let mut acc = 0.0;
    let start = Instant::now();
    for k in 0..steps {
        let t = black_box(1.0 + k as f64 * 1e-9);
        let r = p.reference(t);
        let c = p.constraints(t);
        acc += r.yd[3] + c.ka[2][3] + c.gains.gbar1_ddot;
    }
    let ns = start.elapsed().as_nanos() as f64 / steps as f64;
    black_box(acc);
    ns
}

fn row(label: &str, ns: f64, ok: bool) {
    println!("{label:<44} {ns:>12.1} {ok:>8}");
}

fn main() {
    let o = Opts::parse();
    let reps = o.reps;
    println!("closed-loop cost per RK4 step (median of {reps} runs)");
    println!("{:<44} {:>12} {:>8}", "configuration", "ns/step", "ran ok");
    let label = "paper (1e-3 s)";
    if o.wants(label) {
        let (ns, ok) = ns_per_step(presets::paper(), o.steps(50_000), reps);
        row(label, ns, ok);
    }
    let label = "physical (1e-4 s)";
    if o.wants(label) {
        let (ns, ok) = ns_per_step(presets::physical(), o.steps(500_000), reps);
        row(label, ns, ok);
        println!(
            "physical 0..50 s at 1e-4 s: {:.1} ms for 500 000 steps",
            ns * 500_000.0 / 1e6
        );
    }
    for n in [1usize, 16, 64, 256] {
        let label = format!("physical, Gaussian n = {n}");
        if !o.wants(&label) {
            continue;
        }
        let mut p = presets::physical();
        p.controller.net = presets::gaussian_network(n, &p);
        let steps = if n >= 64 { 20_000 } else { 100_000 };
        let (ns, ok) = ns_per_step(p, o.steps(steps), reps);
        row(&label, ns, ok);
    }

    // The parts on their own.
    let plants = [
        ("physical", presets::physical().plant, 1e-5),
        (
            "lumped",
            PlantParams {
                variant: PlantVariant::Lumped,
                ..presets::physical().plant
            },
            1e-5,
        ),
        ("paper", presets::paper().plant, 1e-3),
    ];
    for (name, p, h) in plants {
        let label = format!("plant RK4 step, {name}");
        if !o.wants(&label) {
            continue;
        }
        let x0 = p.initial_state(0.0, 0.0, 0.5 * p.ps, 0.5 * p.ps);
        let inp = PlantInputs {
            u: 0.01,
            ..PlantInputs::default()
        };
        let n = o.steps(200_000);
        let cached = median(
            (0..reps)
                .map(|_| timed_plant(&mut Cached(p.coeffs(), inp), x0, h, n))
                .collect(),
        );
        let fresh = median(
            (0..reps)
                .map(|_| timed_plant(&mut Fresh(p, inp), x0, h, n))
                .collect(),
        );
        row(&format!("{label} (PlantCoeffs)"), cached, true);
        row(&format!("{label} (PlantParams::rhs)"), fresh, true);
    }
    let ctrls = [
        ("paper", presets::paper().controller, 0.5),
        ("physical", presets::physical().controller, 1e-4),
    ];
    for (name, p, eps) in ctrls {
        let label = format!("controller step, {name}");
        if o.wants(&label) {
            let n = o.steps(100_000);
            let ns = median((0..reps).map(|_| timed_controller(&p, eps, n)).collect());
            row(&label, ns, true);
        }
        let label = format!("reference + constraints, {name}");
        if o.wants(&label) {
            let n = o.steps(200_000);
            let ns = median((0..reps).map(|_| timed_time_point(&p, n)).collect());
            row(&label, ns, true);
        }
    }
}
