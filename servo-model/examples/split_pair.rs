//! The split pair — `HydraulicServo` + `TvblfController`, the two FMU models themselves —
//! coupled as co-simulation masters couple them, at communication steps H from 1e-4 s to
//! 1e-2 s (docs/model.md 4.3, README "Plant and controller at real communication steps").
//!
//! * `jacobi` (libcosim, ecos, fmucontainer's parallel mode, Simulink's FMU block): both
//!   models step [t_k, t_k + H] from the values communicated after the previous step, then
//!   every output is transferred. The controller's u (direct feedthrough) is read before its
//!   inputs change: the plant applies over [t_k, t_k + H] the command computed from the
//!   measurements of t_{k-1} (one step of loop lag).
//! * `gauss-seidel` (controller first): the controller's inputs are set from the plant's
//!   outputs at t_k, its u is read (recomputed from them) and given to the plant; then both
//!   step. No lag, only the zero-order hold of u.
//!
//! Parameters are set by name through the models' variable tables (the FMU's own setters),
//! and the models are stepped with their `Model` methods, so the figures are those of the
//! FMUs. Reported per run: whether every constraint held (|x_i| < k_bi on the plant's
//! states, |z_i| < k_ai as the controller checks them at every evaluation), where it broke,
//! RMS of the true tracking error x(t) - yd(t) over the last 10 s, max |u|, and the largest
//! barrier use max_t |z_i|/k_ai.
//!
//! ```sh
//! nice -n 10 cargo run --release --example split_pair -- baseline      # the design note's table
//! nice -n 10 cargo run --release --example split_pair -- sweep [--stop 50] [--scheme jacobi]
//!     [--preset physical|split] [--ctrl gain.gamma1=60 ...] [--plant disturbance.w_amp=0 ...]
//! nice -n 10 cargo run --release --example split_pair -- table         # before/after, README
//! nice -n 10 cargo run --release --example split_pair -- loop          # ServoLoop's coupling
//! ```

use servo_model::closed_loop::ClosedLoop;
use servo_model::controller::Measurement;

use servo_model::fmus::{HydraulicServo, TvblfController};
use servo_model::model::{Model, ModelError, ModelExchange};
use servo_model::presets;
use servo_model::variables::Causality;

#[derive(Clone, Copy, PartialEq, Debug)]
enum Scheme {
    Jacobi,
    GaussSeidel,
}

impl Scheme {
    fn name(self) -> &'static str {
        match self {
            Scheme::Jacobi => "Jacobi (1-step lag)",
            Scheme::GaussSeidel => "Gauss-Seidel (no lag)",
        }
    }
}

/// Parameter changes by FMU variable name.
#[derive(Clone, Default)]
struct Setup {
    ctrl: Vec<(String, f64)>,
    plant: Vec<(String, f64)>,
}

#[derive(Clone, Debug)]
struct Outcome {
    /// None: every constraint held up to t_stop.
    broke: Option<(f64, String)>,
    t_end: f64,
    rms_tail: f64,
    max_u: f64,
    usage: [f64; 3],
    x_usage: [f64; 3],
}

fn set_by_name<M: Model + ModelExchange>(m: &mut M, name: &str, value: f64) {
    use servo_model::dyn_model::DynModel;
    let vr = M::variables()
        .iter()
        .position(|v| v.meta.name == name)
        .unwrap_or_else(|| panic!("{} has no variable {name}", M::INFO.model_identifier));
    let meta = &M::variables()[vr].meta;
    assert!(
        meta.causality == Causality::Parameter || meta.causality == Causality::Input,
        "{name} is not a parameter"
    );
    let vr = vr as u32;
    let r = match DynModel::variable(m, vr).map(|(_, t)| t) {
        Some(servo_model::variables::VarType::Boolean) => {
            DynModel::set_boolean(m, vr, value != 0.0)
        }
        Some(servo_model::variables::VarType::Integer) => {
            DynModel::set_integer(m, vr, value as i32)
        }
        _ => DynModel::set_real(m, vr, value),
    };
    r.unwrap_or_else(|e| panic!("set {name} = {value}: {e:?}"));
}

fn measurement(p: &HydraulicServo) -> Measurement {
    Measurement {
        x1: p.out.x,
        x2: p.out.v,
        x3: p.out.a,
        pl: p.out.pl,
    }
}

/// Runs the pair over [0, t_stop] at communication step h.
fn run(setup: &Setup, scheme: Scheme, h: f64, t_stop: f64) -> Outcome {
    let mut plant = HydraulicServo::default();
    let mut ctrl = TvblfController::default();
    for (n, v) in &setup.plant {
        set_by_name(&mut plant, n, *v);
    }
    for (n, v) in &setup.ctrl {
        set_by_name(&mut ctrl, n, *v);
    }
    // initialization mode: one transfer of every connection (outputs read, then written)
    let meas = measurement(&plant);
    let _ = ctrl.calculate_values();
    let u0 = ctrl.out.u;
    ctrl.meas = meas;
    plant.inputs.u = u0;
    let mut out = Outcome {
        broke: None,
        t_end: 0.0,
        rms_tail: f64::NAN,
        max_u: 0.0,
        usage: [0.0; 3],
        x_usage: [0.0; 3],
    };
    if let Err(e) = plant.exit_initialization(0.0) {
        out.broke = Some((0.0, format!("plant: {e}")));
        return out;
    }
    if let Err(e) = ctrl.exit_initialization(0.0) {
        out.broke = Some((0.0, format!("controller: {e}")));
        return out;
    }
    let n = (t_stop / h).round() as u64;
    let tail = t_stop - 10.0;
    let (mut sum, mut cnt) = (0.0, 0u64);
    let fail = |t: f64, who: &str, e: ModelError| Some((t, format!("{who}: {e}")));
    for k in 0..n {
        let tk = k as f64 * h;
        if scheme == Scheme::GaussSeidel {
            ctrl.meas = measurement(&plant);
            let _ = ctrl.calculate_values();
            plant.inputs.u = ctrl.out.u;
        }
        out.max_u = out.max_u.max(plant.inputs.u.abs());
        if let Err(e) = ctrl.do_step(tk, h) {
            out.broke = fail(Model::last_consistent_time(&ctrl), "controller", e);
            break;
        }
        // the plant holds its inputs over the step, so stepping it in m pieces of at most
        // 1e-4 s is the same integration (same RK4 steps): z1 is sampled between the
        // communication points too (an oscillation at the step's rate cannot hide)
        let m = (h / 1e-4).round().max(1.0) as u64;
        let hs = h / m as f64;
        let mut plant_err = None;
        for j in 0..m {
            let ts = tk + j as f64 * hs;
            if let Err(e) = Model::do_step(&mut plant, ts, hs) {
                plant_err = Some(e);
                break;
            }
            let t = ts + hs;
            if t > tail + 1e-9 * h {
                let z1 = plant.out.x - ctrl.ctrl.reference(t).yd[0];
                sum += z1 * z1;
                cnt += 1;
            }
        }
        if let Some(e) = plant_err {
            out.broke = fail(Model::last_consistent_time(&plant), "plant", e);
            break;
        }
        let t = (k + 1) as f64 * h;
        out.t_end = t;
        if scheme == Scheme::Jacobi {
            let meas = measurement(&plant);
            plant.inputs.u = ctrl.out.u;
            ctrl.meas = meas;
        }
        // monitors: the controller's own check (its last evaluation) and the states
        for i in 0..3 {
            let z = ctrl.out.z[i].abs() / ctrl.out.ka[i];
            out.usage[i] = out.usage[i].max(z);
        }
        let c = ctrl.ctrl.constraints(t);
        let xs = [plant.out.x, plant.out.v, plant.out.a];
        let mut state_broken = None;
        for (i, x) in xs.iter().enumerate() {
            let r = x.abs() / c.kb[i][0];
            out.x_usage[i] = out.x_usage[i].max(r);
            if r >= 1.0 && state_broken.is_none() {
                state_broken = Some(i);
            }
        }
        if let Some(i) = state_broken {
            out.broke = Some((
                t,
                format!(
                    "state constraint |x{}| = {:e} >= k_b{} = {:e}",
                    i + 1,
                    xs[i].abs(),
                    i + 1,
                    c.kb[i][0]
                ),
            ));
            break;
        }
    }
    if cnt > 0 && out.broke.is_none() {
        out.rms_tail = (sum / cnt as f64).sqrt();
    }
    out
}

/// ServoLoop's coupling (plant and controller in one RK4 step of 1e-4 s, u held) for the
/// same controller and plant parameters.
fn servo_loop_rms(setup: &Setup, t_stop: f64) -> Outcome {
    let mut plant = HydraulicServo::default();
    let mut ctrl = TvblfController::default();
    for (n, v) in &setup.plant {
        set_by_name(&mut plant, n, *v);
    }
    for (n, v) in &setup.ctrl {
        set_by_name(&mut ctrl, n, *v);
    }
    let mut p = presets::physical();
    p.plant = plant.plant;
    p.controller = ctrl.ctrl;
    p.w_amp = plant.w_amp;
    p.step = 1e-4;
    let mut out = Outcome {
        broke: None,
        t_end: 0.0,
        rms_tail: f64::NAN,
        max_u: 0.0,
        usage: [0.0; 3],
        x_usage: [0.0; 3],
    };
    let mut cl = match ClosedLoop::new(p, 0.0) {
        Ok(c) => c,
        Err(e) => {
            out.broke = Some((0.0, e.to_string()));
            return out;
        }
    };
    let n = (t_stop / p.step).round() as u64;
    let mut s = servo_model::summary::Summary::new(t_stop);
    s.add(&cl.sample());
    for k in 0..n {
        let t = (k + 1) as f64 * p.step;
        if let Err(e) = cl.step_to(p.step, t) {
            out.broke = Some((cl.t, e.to_string()));
            break;
        }
        s.add(&cl.sample());
        out.t_end = t;
    }
    if !s.constraints_held() && out.broke.is_none() {
        out.broke = Some((out.t_end, "a margin <= 0".into()));
    }
    out.rms_tail = s.rms_z1_tail();
    out.max_u = s.max_abs_u;
    let ka = [s.error_margin[0], s.error_margin[1], s.error_margin[2]];
    out.usage = ka; // margins, printed as such
    out
}

fn line(h: f64, o: &Outcome) -> String {
    let status = match &o.broke {
        None => "kept".to_string(),
        Some((t, why)) => format!("BROKE at t = {t:.4} s: {why}"),
    };
    format!(
        "  H = {h:8.1e}  {status}\n      t_end {:.3}  RMS z1 tail {:.4} mm  max|u| {:.4} V  use z {:.3} {:.3} {:.3}  use x {:.3} {:.3} {:.3}",
        o.t_end,
        o.rms_tail * 1e3,
        o.max_u,
        o.usage[0],
        o.usage[1],
        o.usage[2],
        o.x_usage[0],
        o.x_usage[1],
        o.x_usage[2]
    )
}

const STEPS: [f64; 9] = [1e-4, 2e-4, 3e-4, 5e-4, 1e-3, 2e-3, 3e-3, 5e-3, 1e-2];

fn parse_kv(s: &str) -> (String, f64) {
    let (k, v) = s.split_once('=').expect("NAME=VALUE");
    let v = match v {
        "true" => 1.0,
        "false" => 0.0,
        _ => v.parse().expect("a number"),
    };
    (k.to_string(), v)
}

/// The physical preset's controller on both FMUs (the defaults before the split preset).
fn physical_setup() -> Setup {
    let p = presets::physical();
    let c = p.controller;
    let mut ctrl = vec![];
    for i in 0..3 {
        ctrl.push((format!("constraint.c{}", i + 1), c.kb_c[i]));
        ctrl.push((format!("constraint.a{}", i + 1), c.kb_a[i]));
        ctrl.push((format!("constraint.D{}", i + 1), c.d[i]));
        ctrl.push((format!("gain.gamma{}", i + 1), c.gamma[i]));
        ctrl.push((format!("gain.delta{}", i + 1), c.delta[i]));
        ctrl.push((format!("adapt.Theta{}", i + 1), c.theta[i]));
        ctrl.push((format!("adapt.sigma{}", i + 1), c.sigma[i]));
    }
    Setup {
        ctrl,
        plant: vec![],
    }
}

/// The sweep's options: `--stop`, `--scheme`, `--steps`, `--preset`, `--ctrl`, `--plant`.
struct SweepArgs {
    setup: Setup,
    stop: f64,
    schemes: Vec<Scheme>,
    steps: Vec<f64>,
}

/// The options after the mode (`args[0]`).
fn parse_sweep_args(args: &[String]) -> SweepArgs {
    let mut setup = Setup::default();
    let mut stop = 50.0;
    let mut schemes = vec![Scheme::Jacobi, Scheme::GaussSeidel];
    let mut steps: Vec<f64> = STEPS.to_vec();
    let mut i = 1;
    while i < args.len() {
        match args[i].as_str() {
            "--stop" => {
                stop = args[i + 1].parse().unwrap();
                i += 1;
            }
            "--scheme" => {
                schemes = match args[i + 1].as_str() {
                    "jacobi" => vec![Scheme::Jacobi],
                    "gauss-seidel" => vec![Scheme::GaussSeidel],
                    _ => schemes,
                };
                i += 1;
            }
            "--steps" => {
                steps = args[i + 1].split(',').map(|s| s.parse().unwrap()).collect();
                i += 1;
            }
            "--preset" => {
                if args[i + 1] == "physical" {
                    let p = physical_setup();
                    setup.ctrl.extend(p.ctrl);
                }
                i += 1;
            }
            "--ctrl" => {
                setup.ctrl.push(parse_kv(&args[i + 1]));
                i += 1;
            }
            "--plant" => {
                setup.plant.push(parse_kv(&args[i + 1]));
                i += 1;
            }
            a => panic!("unknown argument {a}"),
        }
        i += 1;
    }
    SweepArgs {
        setup,
        stop,
        schemes,
        steps,
    }
}

/// `baseline`: the design note's table: physical preset, 0..5 s, Q_error = 0.
fn print_baseline() {
    let mut s = physical_setup();
    s.plant.push(("disturbance.w_amp".into(), 0.0));
    println!("baseline: physical preset on both FMUs, 0..5 s, no flow error");
    for sc in [Scheme::GaussSeidel, Scheme::Jacobi] {
        println!("{}", sc.name());
        for h in [1e-4, 2e-4, 3e-4, 5e-4, 1e-3, 2e-3] {
            println!("{}", line(h, &run(&s, sc, h, 5.0)));
        }
    }
}

/// `table`: README "Plant and controller at real communication steps": largest step kept
/// on the grid, RMS z1 over 40..50 s at 1, 2, 5 ms; before = the physical preset.
fn print_table() {
    for (name, s) in [("before", physical_setup()), ("after", Setup::default())] {
        for sc in [Scheme::Jacobi, Scheme::GaussSeidel] {
            let (largest, first_broken) = largest_kept_step(&s, sc);
            let rms: Vec<String> = [1e-3, 2e-3, 5e-3]
                .iter()
                .map(|&h| {
                    let o = run(&s, sc, h, 50.0);
                    match o.broke {
                        None => format!("{:.4} mm", o.rms_tail * 1e3),
                        Some((t, _)) => format!("crossed at {t:.3} s"),
                    }
                })
                .collect();
            println!(
                "{name:6} {:22} largest {:?}, first crossing (H, t) {:?}; RMS z1 at 1/2/5 ms: {}",
                sc.name(),
                largest,
                first_broken,
                rms.join(" / ")
            );
        }
    }
}

/// Over the table's grid of steps, 0..50 s: the largest step kept before the first
/// crossing, and that first crossing (step, time).
fn largest_kept_step(s: &Setup, sc: Scheme) -> (Option<f64>, Option<(f64, f64)>) {
    const GRID: [f64; 14] = [
        1e-4, 2e-4, 3e-4, 4e-4, 5e-4, 6e-4, 8e-4, 1e-3, 2e-3, 5e-3, 6e-3, 6.5e-3, 7e-3, 8e-3,
    ];
    let mut largest = None;
    let mut first_broken = None;
    for &h in &GRID {
        let o = run(s, sc, h, 50.0);
        match &o.broke {
            None if first_broken.is_none() => largest = Some(h),
            Some((t, _)) if first_broken.is_none() => first_broken = Some((h, *t)),
            _ => {}
        }
    }
    (largest, first_broken)
}

/// `loop`: the ServoLoop coupling (both models in one FMU) at 1e-4 s.
fn print_servo_loop(setup: &Setup, stop: f64) {
    let o = servo_loop_rms(setup, stop);
    println!(
        "ServoLoop coupling at 1e-4 s: {:?}\n  RMS z1 tail {:.4} mm  max|u| {:.4}  min margins z {:e} {:e} {:e}",
        o.broke,
        o.rms_tail * 1e3,
        o.max_u,
        o.usage[0],
        o.usage[1],
        o.usage[2]
    );
}

/// `sweep` (the default): every scheme at every step.
fn print_sweep(a: &SweepArgs) {
    println!(
        "0..{} s, ctrl {:?}, plant {:?}",
        a.stop, a.setup.ctrl, a.setup.plant
    );
    for &sc in &a.schemes {
        println!("{}", sc.name());
        for &h in &a.steps {
            println!("{}", line(h, &run(&a.setup, sc, h, a.stop)));
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mode = args.first().map(String::as_str).unwrap_or("sweep");
    let a = parse_sweep_args(&args);
    match mode {
        "baseline" => print_baseline(),
        "table" => print_table(),
        "loop" => print_servo_loop(&a.setup, a.stop),
        _ => print_sweep(&a),
    }
}
