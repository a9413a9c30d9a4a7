//! `servo-sim`: runs the closed loop (plant + TVBLF controller) of a preset and writes CSV.
//!
//! ```text
//! servo-sim --preset paper|physical|physical-split|physical-gaussian --out FILE.csv [--step H]
//!           [--stop T] [--every DT] [--nodes N] [--no-w]
//! servo-sim --preset P [--step H] [--nodes N] [--no-w] --parameters MODEL
//! ```
//! Prints a summary: min over t of k_bi - |x_i| and of k_ai - |z_i|, max|z1|, RMS z1 over the
//! run and over the last 10 s, max|u|. A barrier crossing or an infeasible start exits with
//! status 2 and the typed error's message.
//!
//! `--parameters MODEL` (HydraulicServo, TvblfController, ServoLoop or PaperExample) runs
//! nothing: it prints the preset as that FMU's parameter set, one `name<TAB>type<TAB>value`
//! line per parameter of the model's variable table (the values its getters read from a
//! model configured with the preset). It checks the set round-trips: a default model with
//! every listed value set through the table's setters must hold the preset (the model's part
//! of it); a preset the FMU cannot express (e.g. paper on ServoLoop) exits with status 2.
//! `servo-preset generate` (tools/servo_tools/presets) writes the `.ssv` files from this.

use servo_model::closed_loop::{ClosedLoop, Sample};
use servo_model::fmus::{HydraulicServo, PaperExample, ServoLoop, TvblfController};
use servo_model::model::Model;
use servo_model::presets::{self, Preset};
use servo_model::summary::Summary;
use servo_model::variables::{Access, Causality};
use std::fmt::Debug;
use std::io::{BufWriter, Write};
use std::process::ExitCode;

struct Args {
    preset: String,
    out: Option<String>,
    step: Option<f64>,
    stop: Option<f64>,
    every: f64,
    nodes: Option<usize>,
    no_w: bool,
    parameters: Option<String>,
}

const USAGE: &str = "usage: servo-sim --preset paper|physical|physical-split|physical-gaussian \
[--out FILE.csv] [--step H] [--stop T] [--every DT] [--nodes N] [--no-w] \
[--parameters HydraulicServo|TvblfController|ServoLoop|PaperExample]";

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        preset: String::new(),
        out: None,
        step: None,
        stop: None,
        every: 0.01,
        nodes: None,
        no_w: false,
        parameters: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = |name: &str| it.next().ok_or(format!("{name} needs a value"));
        let num = |name: &str, s: String| -> Result<f64, String> {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v > 0.0)
                .ok_or(format!("{name}: expected a positive number, got '{s}'"))
        };
        match flag.as_str() {
            "--preset" => a.preset = value("--preset")?,
            "--out" => a.out = Some(value("--out")?),
            "--step" => a.step = Some(num("--step", value("--step")?)?),
            "--stop" => a.stop = Some(num("--stop", value("--stop")?)?),
            "--every" => a.every = num("--every", value("--every")?)?,
            "--nodes" => {
                let s = value("--nodes")?;
                a.nodes = Some(
                    s.parse::<usize>()
                        .ok()
                        .filter(|n| (1..=256).contains(n))
                        .ok_or(format!("--nodes: expected 1..=256, got '{s}'"))?,
                )
            }
            "--no-w" => a.no_w = true,
            "--parameters" => a.parameters = Some(value("--parameters")?),
            "-h" | "--help" => return Err(USAGE.to_string()),
            other => return Err(format!("unknown argument '{other}'\n{USAGE}")),
        }
    }
    if a.preset.is_empty() {
        return Err(format!("--preset is required\n{USAGE}"));
    }
    Ok(a)
}

fn build_preset(a: &Args) -> Result<Preset, String> {
    let mut p = match a.preset.as_str() {
        "paper" => presets::paper(),
        "physical" => presets::physical(),
        "physical-split" => presets::physical_split(),
        "physical-gaussian" => presets::physical_gaussian(),
        other => {
            return Err(format!(
                "unknown preset '{other}' (paper|physical|physical-split|physical-gaussian)"
            ))
        }
    };
    if let Some(h) = a.step {
        p.step = h;
    }
    if let Some(t) = a.stop {
        p.t_stop = t;
    }
    if let Some(n) = a.nodes {
        // n Gaussian nodes with the tuned adaptation gains of the physical-gaussian preset
        p.controller.net = presets::gaussian_network(n, &p);
        if a.preset != "paper" {
            p.controller.theta = presets::PHYSICAL_GAUSSIAN_THETA;
        }
    }
    if a.no_w {
        p.w_amp = 0.0;
    }
    Ok(p)
}

fn header(two_chamber: bool) -> String {
    let mut h = String::from("t,yd,x1,x2,x3,z1,z2,z3,ka1,ka2,ka3,kb1,kb2,kb3,u,W1,W2,W3,PL");
    if two_chamber {
        h.push_str(",P1,P2");
    }
    h
}

fn row(s: &Sample, two_chamber: bool) -> String {
    let mut r = format!(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        s.t,
        s.yd,
        s.x[0],
        s.x[1],
        s.x[2],
        s.z[0],
        s.z[1],
        s.z[2],
        s.ka[0],
        s.ka[1],
        s.ka[2],
        s.kb[0],
        s.kb[1],
        s.kb[2],
        s.u,
        s.w[0],
        s.w[1],
        s.w[2],
        s.plant.pl
    );
    if two_chamber {
        r.push_str(&format!(",{},{}", s.plant.p1, s.plant.p2));
    }
    r
}

fn run(a: &Args) -> Result<Summary, String> {
    let p = build_preset(a)?;
    let two_chamber = p.plant.variant == servo_model::plant::PlantVariant::TwoChamber;
    let mut out: Option<BufWriter<std::fs::File>> = match &a.out {
        Some(path) => Some(BufWriter::new(
            std::fs::File::create(path).map_err(|e| format!("cannot create {path}: {e}"))?,
        )),
        None => None,
    };
    let write = |out: &mut Option<BufWriter<std::fs::File>>, line: &str| -> Result<(), String> {
        if let Some(f) = out {
            writeln!(f, "{line}").map_err(|e| format!("write error: {e}"))?;
        }
        Ok(())
    };
    write(&mut out, &header(two_chamber))?;
    let mut cl = ClosedLoop::new(p, 0.0).map_err(|e| e.to_string())?;
    let mut summary = Summary::new(p.t_stop);
    let s0 = cl.sample();
    summary.add(&s0);
    write(&mut out, &row(&s0, two_chamber))?;
    let n_out = (p.t_stop / a.every).round().max(1.0) as u64;
    let dt_out = p.t_stop / n_out as f64;
    let steps_per_out = (dt_out / p.step).round().max(1.0) as u64;
    let mut result = Ok(());
    'outer: for k in 0..n_out {
        let t0 = k as f64 * dt_out;
        // sample the summary at every solver step, the CSV every DT
        for j in 0..steps_per_out {
            let h = dt_out / steps_per_out as f64;
            let t_end = if j + 1 == steps_per_out {
                (k + 1) as f64 * dt_out
            } else {
                t0 + (j + 1) as f64 * h
            };
            if let Err(e) = cl.step_to(h, t_end) {
                result = Err(e);
                break 'outer;
            }
            summary.add_loop(&cl); // the figures of summary.add(&cl.sample()), cheaper
        }
        if out.is_some() {
            write(&mut out, &row(&cl.sample(), two_chamber))?;
        }
    }
    if let Some(f) = out.as_mut() {
        f.flush().map_err(|e| format!("write error: {e}"))?;
    }
    match result {
        Ok(()) => Ok(summary),
        Err(e) => {
            eprintln!("{}", summary.report());
            Err(e.to_string())
        }
    }
}

/// The parameter rows of `M`'s table read from `target`, as `name<TAB>type<TAB>value` lines,
/// after checking that setting them on `M::default()` gives a model whose `key` equals
/// `target`'s (the preset's part that `M` holds).
fn parameter_lines<M: Model, K: Debug>(
    target: &M,
    key: impl Fn(&M) -> K,
) -> Result<Vec<String>, String> {
    let mut rebuilt = M::default();
    let mut lines = Vec::new();
    for v in M::variables()
        .iter()
        .filter(|v| v.meta.causality == Causality::Parameter)
    {
        let name = v.meta.name;
        let missing = || {
            format!(
                "{} parameter {name} has no setter",
                M::INFO.model_identifier
            )
        };
        let line = match v.access {
            Access::Real { get, set } => {
                let x = get(target);
                set.ok_or_else(missing)?(&mut rebuilt, x);
                format!("{name}\tReal\t{x:?}")
            }
            Access::Integer { get, set } => {
                let x = get(target);
                set.ok_or_else(missing)?(&mut rebuilt, x);
                format!("{name}\tInteger\t{x}")
            }
            Access::Boolean { get, set } => {
                let x = get(target);
                set.ok_or_else(missing)?(&mut rebuilt, x);
                format!("{name}\tBoolean\t{x}")
            }
        };
        lines.push(line);
    }
    let (want, got) = (format!("{:?}", key(target)), format!("{:?}", key(&rebuilt)));
    if want != got {
        // the first field that differs, as Debug shows it
        let w: Vec<&str> = want.split(", ").collect();
        let g: Vec<&str> = got.split(", ").collect();
        let i = w.iter().zip(&g).position(|(a, b)| a != b).unwrap_or(0);
        let at = |v: &[&str]| v.get(i).copied().unwrap_or("").to_string();
        return Err(format!(
            "{}'s parameters cannot express it: set from them the model holds `{}` \
             where the preset has `{}`",
            M::INFO.model_identifier,
            at(&g),
            at(&w)
        ));
    }
    Ok(lines)
}

/// `--parameters MODEL`: the preset as the parameter set of FMU model `model`.
fn parameter_set(p: &Preset, model: &str) -> Result<Vec<String>, String> {
    // what a loop FMU holds of the preset: all of it but the default stop time
    let loop_key = |q: &Preset| Preset { t_stop: 0.0, ..*q };
    match model {
        "ServoLoop" => {
            let mut m = ServoLoop::default();
            m.preset = *p;
            parameter_lines(&m, |m: &ServoLoop| loop_key(&m.preset))
        }
        "PaperExample" => {
            let mut m = PaperExample::default();
            m.preset = *p;
            parameter_lines(&m, |m: &PaperExample| loop_key(&m.preset))
        }
        "HydraulicServo" => {
            if p.d != 0.0 {
                return Err(format!(
                    "HydraulicServo has no constant load d (the preset's is {} N)",
                    p.d
                ));
            }
            let mut m = HydraulicServo::default();
            m.plant = p.plant;
            m.start = [p.x0, p.v0, p.p1_0, p.p2_0];
            m.step = p.step;
            m.w_amp = p.w_amp;
            parameter_lines(&m, |m: &HydraulicServo| (m.plant, m.start, m.step, m.w_amp))
        }
        "TvblfController" => {
            let mut m = TvblfController::default();
            m.ctrl = p.controller;
            m.step = p.step;
            parameter_lines(&m, |m: &TvblfController| (m.ctrl, m.step))
        }
        other => Err(format!(
            "--parameters: unknown model '{other}' \
             (HydraulicServo|TvblfController|ServoLoop|PaperExample)"
        )),
    }
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("servo-sim: {e}");
            return ExitCode::from(1);
        }
    };
    if let Some(model) = &args.parameters {
        return match build_preset(&args).and_then(|p| parameter_set(&p, model)) {
            Ok(lines) => {
                println!("{}", lines.join("\n"));
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("servo-sim: preset {}: {e}", args.preset);
                ExitCode::from(2)
            }
        };
    }
    match run(&args) {
        Ok(s) => {
            println!("{}", s.report());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("servo-sim: {e}");
            ExitCode::from(2)
        }
    }
}
