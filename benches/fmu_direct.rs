//! The FMU models stepped directly in Rust (Model::do_step + every Real output read through
//! the variable table), one communication step = one internal step, and the same through the
//! exported FMI functions in-process (the test support's `Fmu`: fmi2DoStep + fmi2GetReal of
//! every Real output), to compare with the C-ABI harness of scripts/bench-ffi.sh. Figures only.

use servo_fmu::fmi2::types::fmi2Status;
use servo_fmu::test_support::fmu::{Fmu, WARNING};
use servo_model::controller::ReferenceMode;
use servo_model::fmus::{HydraulicServo, PaperExample, ServoLoop, TvblfController};
use servo_model::fmus::{ModelEntry, MODELS};
use servo_model::model::Model;
use servo_model::variables::{Access, Causality};
use std::hint::black_box;
use std::time::Instant;

fn bench<M: Model>(h: f64, n: u64, setup: fn(&mut M)) -> f64 {
    let outputs: Vec<fn(&M) -> f64> = M::variables()
        .iter()
        .filter(|v| v.meta.causality == Causality::Output)
        .filter_map(|v| match v.access {
            Access::Real { get, .. } => Some(get),
            _ => None,
        })
        .collect();
    let mut runs = Vec::new();
    for _ in 0..5 {
        let mut m = M::default();
        setup(&mut m);
        m.exit_initialization(0.0).expect("init");
        let t0 = Instant::now();
        let mut sink = 0.0;
        for k in 0..n {
            m.do_step(k as f64 * h, h).expect("step");
            for g in &outputs {
                sink += g(&m);
            }
        }
        black_box(sink);
        runs.push(t0.elapsed().as_secs_f64() * 1e9 / n as f64);
    }
    runs.sort_by(|a, b| a.total_cmp(b));
    runs[2]
}

/// The same run through the exported functions (median ns per fmi2DoStep + fmi2GetReal).
fn bench_fmi(id: &str, h: f64, n: u64, external_reference: bool) -> f64 {
    let entry: &'static ModelEntry = MODELS
        .iter()
        .find(|e| e.model_identifier == id)
        .expect("registered");
    let ok = |s: fmi2Status| assert!(s <= WARNING, "{id}: {s:?}");
    let mut runs = Vec::new();
    for _ in 0..5 {
        let mut fmu = Fmu::new(entry);
        if external_reference {
            let vr = fmu.vr_of("reference.external");
            ok(fmu.set_boolean(&[vr], &[1]));
        }
        ok(fmu.setup());
        ok(fmu.enter());
        ok(fmu.exit());
        let outputs = fmu.outputs();
        let mut out = vec![0.0; outputs.len()];
        let t0 = Instant::now();
        for _ in 0..n {
            ok(fmu.step(h));
            ok(fmu.get_real_into(&outputs, &mut out));
        }
        black_box(&out);
        runs.push(t0.elapsed().as_secs_f64() * 1e9 / n as f64);
    }
    runs.sort_by(|a, b| a.total_cmp(b));
    runs[2]
}

fn main() {
    println!(
        "{:<18} {:>10} {:>8} {:>14} {:>14}",
        "model", "step [s]", "steps", "Rust ns/step", "FMI ns/step"
    );
    let n = 200_000;
    let rows = [
        (
            "HydraulicServo",
            1e-4,
            bench::<HydraulicServo>(1e-4, n, |_| {}),
        ),
        // alone, with constant inputs, the controller runs on an external (zero) reference
        (
            "TvblfController",
            1e-4,
            bench::<TvblfController>(1e-4, n, |m| m.ctrl.reference = ReferenceMode::External),
        ),
        ("ServoLoop", 1e-4, bench::<ServoLoop>(1e-4, n, |_| {})),
        ("PaperExample", 1e-3, bench::<PaperExample>(1e-3, n, |_| {})),
    ];
    for (name, h, ns) in rows {
        let fmi = bench_fmi(name, h, n, name == "TvblfController");
        println!("{name:<18} {h:>10} {n:>8} {ns:>14.1} {fmi:>14.1}");
    }
}
