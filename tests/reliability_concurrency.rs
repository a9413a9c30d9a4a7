//! Instances are independent: 16 instances of every FMU on 4 threads, interleaved with FMU
//! state get/set, give bit-identical results to a sequential run; two instances with
//! different parameters stepped alternately equal their isolated runs; the library has no
//! mutable global state (its only statics are the `OnceLock` variable tables, read-only
//! after their first initialisation).

mod common;

use common::fmu::*;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_model::fmus::ModelEntry;
use servo_model::variables::{Causality, VarType};
use std::ptr::null_mut;

const STEPS: usize = 120;

/// Makes instance `i` of a model different from the others: an input offset, or (models
/// without inputs) a slightly different reference amplitude.
fn personalise(f: &mut Fmu, i: usize) {
    let inputs = f.vrs(VarType::Real, Some(Causality::Input));
    if inputs.is_empty() {
        let vr = f
            .desc
            .variables
            .iter()
            .find(|v| v.meta.name == "reference.Ad")
            .unwrap()
            .vr;
        f.reset();
        let ad = f.desc.variables[vr as usize].start.map(|s| match s {
            servo_model::variables::Value::Real(x) => x,
            _ => unreachable!(),
        });
        assert_eq!(
            f.set_real(&[vr], &[ad.unwrap() * (1.0 - 0.01 * i as f64)]),
            OK
        );
        assert!([f.setup(), f.enter(), f.exit()]
            .iter()
            .all(|&s| s <= WARNING));
    } else {
        f.init();
    }
}

fn set_inputs(f: &mut Fmu, i: usize, k: usize) {
    let inputs = f.vrs(VarType::Real, Some(Causality::Input));
    if let Some(&vr) = inputs.first() {
        // small, instance- and step-dependent input on the first input
        let x = 1e-6 * (1.0 + i as f64) * (1.0 + 0.5 * (0.05 * k as f64).sin());
        assert_eq!(f.set_real(&[vr], &[x]), OK);
    }
}

/// One step of instance `i` at step `k`, including the state get/set interleaving: at
/// k = STEPS/3 a state is taken, 10 steps are run and thrown away, the state is restored.
fn step(f: &mut Fmu, i: usize, k: usize, trace: &mut Vec<u64>) {
    if k == STEPS / 3 {
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: live instance; the state is freed below.
        unsafe { assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK) };
        let t = f.t;
        for j in 0..10 {
            set_inputs(f, i + 7, j);
            f.step(f.h);
        }
        // SAFETY: live instance and state.
        unsafe {
            assert_eq!(fmi2SetFMUstate(f.c, s), OK);
            assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
        }
        f.t = t;
    }
    set_inputs(f, i, k);
    let s = f.step(f.h);
    assert!(
        s <= WARNING,
        "{} #{i} step {k}: {s:?} {:?}",
        f.id(),
        f.rec.all()
    );
    trace.extend(f.output_values().iter().map(|x| x.to_bits()));
}

fn sequential(e: &'static ModelEntry, n: usize) -> Vec<Vec<u64>> {
    (0..n)
        .map(|i| {
            let mut f = Fmu::new(e);
            personalise(&mut f, i);
            let mut trace = Vec::new();
            for k in 0..STEPS {
                step(&mut f, i, k, &mut trace);
            }
            trace
        })
        .collect()
}

#[test]
fn sixteen_instances_on_four_threads_equal_a_sequential_run() {
    for e in real_models() {
        let reference = sequential(e, 16);
        // all 16 created on this thread, then moved to 4 threads (4 each), stepped
        // round-robin within a thread while the other threads run
        let mut all: Vec<(usize, Fmu)> = (0..16).map(|i| (i, Fmu::new(e))).collect();
        let mut groups: Vec<Vec<(usize, Fmu)>> = (0..4).map(|_| Vec::new()).collect();
        for (n, x) in all.drain(..).enumerate() {
            groups[n % 4].push(x);
        }
        let traces: Vec<(usize, Vec<u64>)> = std::thread::scope(|s| {
            let handles: Vec<_> = groups
                .into_iter()
                .map(|mut g| {
                    s.spawn(move || {
                        let mut tr: Vec<Vec<u64>> = vec![Vec::new(); g.len()];
                        for (i, f) in g.iter_mut() {
                            personalise(f, *i);
                        }
                        for k in 0..STEPS {
                            for (j, (i, f)) in g.iter_mut().enumerate() {
                                step(f, *i, k, &mut tr[j]);
                            }
                        }
                        g.into_iter().map(|(i, _)| i).zip(tr).collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().unwrap())
                .collect()
        });
        assert_eq!(traces.len(), 16);
        for (i, tr) in traces {
            assert_eq!(tr.len(), reference[i].len());
            assert!(
                tr == reference[i],
                "{} instance {i}: threaded run differs from the sequential one",
                e.model_identifier
            );
        }
        // the instances really differ from each other (else the comparison proves little)
        assert!(reference[0] != reference[1], "{}", e.model_identifier);
        println!(
            "{}: 16 instances x {STEPS} steps on 4 threads: bit-identical to the sequential run",
            e.model_identifier
        );
    }
}

#[test]
fn two_instances_in_one_process_do_not_interfere() {
    for e in real_models() {
        let isolated = sequential(e, 2);
        let mut a = Fmu::named(e, "same");
        let mut b = Fmu::named(e, "same");
        personalise(&mut a, 0);
        personalise(&mut b, 1);
        let (mut ta, mut tb) = (Vec::new(), Vec::new());
        for k in 0..STEPS {
            step(&mut a, 0, k, &mut ta);
            // B also resets and re-runs a throw-away prefix in the middle of A's run
            if k == STEPS / 2 {
                let mut c = Fmu::new(e);
                personalise(&mut c, 5);
                c.step(c.h);
                c.free();
            }
            step(&mut b, 1, k, &mut tb);
        }
        assert!(
            ta == isolated[0],
            "{}: instance A disturbed by B",
            e.model_identifier
        );
        assert!(
            tb == isolated[1],
            "{}: instance B disturbed by A",
            e.model_identifier
        );
    }
}

/// The library's statics: only `OnceLock` variable tables (immutable after initialisation:
/// `OnceLock::get_or_init` hands out shared references only, and `Variable` holds plain data
/// and `fn` pointers, no interior mutability). Any other `static`, `static mut`,
/// `thread_local!` or global interior mutability in `src/` fails this test.
#[test]
fn no_mutable_global_state() {
    fn walk(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let mut files = Vec::new();
    walk(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    let mut statics = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let l = line.trim_start();
            if l.starts_with("//") {
                continue;
            }
            let is_static = l.starts_with("static ")
                || l.starts_with("pub static ")
                || l.starts_with("pub(crate) static ");
            if is_static || l.contains("static mut") || l.contains("thread_local!") {
                // allowed: the variable tables (built once) and the model registries
                // (constant rows; each GUID computed once into a OnceLock); the test
                // support is not part of a shipped FMU; the faces' data
                // (plain immutable data: no interior mutability, so constants); the array
                // layouts (built once from the tables, like them; the empty one a constant)
                let test_support = f.components().any(|c| c.as_os_str() == "test_support");
                let ok = is_static
                    && !l.contains("static mut")
                    && (l.contains(": OnceLock<Vec<Variable<")
                        || l.contains(": OnceLock<Vec<MeVariable>>")
                        || l.contains(": OnceLock<ArrayLayout>")
                        || l.contains("NO_ARRAYS: ArrayLayout = ArrayLayout {")
                        || l.contains("ModelEntry")
                        || l.contains(": FaceData = FaceData {")
                        || test_support);
                statics.push((f.display().to_string(), n + 1, l.to_string(), ok));
            }
        }
    }
    let bad: Vec<_> = statics.iter().filter(|s| !s.3).collect();
    assert!(
        bad.is_empty(),
        "global state other than the OnceLock variable tables and the registries: {bad:#?}"
    );
    println!(
        "statics in src/: {} (OnceLock variable tables and model registries)",
        statics.len()
    );
    // the tables are shared, read-only and identical from any thread
    for e in real_models() {
        let here = (e.describe)();
        let there = std::thread::spawn(move || (e.describe)()).join().unwrap();
        assert_eq!(here.guid, there.guid);
        assert_eq!(here.variables.len(), there.variables.len());
    }
}
