//! Numerical robustness through the C ABI: a 1e7-step run, step sizes from 1e-7 s to 1 s,
//! coarse solver steps that drive the loops into their barriers, pressure limits, and the
//! reproducer of a known contained panic. Every case ends in a defined status with a
//! message, never with a NaN output.

mod common;

use common::fmu::*;
use servo_fmu::fmi2::types::*;
use servo_fmu::fmi2::*;
use servo_fmu::fmi_core::snapshot::encode_image;
use std::ffi::c_char;
use std::ptr::null_mut;
use std::time::Instant;

fn vr_of(f: &Fmu, name: &str) -> u32 {
    f.desc
        .variables
        .iter()
        .find(|v| v.meta.name == name)
        .unwrap_or_else(|| panic!("{name}"))
        .vr
}

/// 1e7 steps of HydraulicServo at h = 1e-5 s (one RK4 step each): the FMU's time stays
/// start + n h (the layer's clock counts steps; it promises 1e-9 relative), no NaN.
#[test]
fn ten_million_steps() {
    let n: u64 = if cfg!(debug_assertions) {
        100_000
    } else {
        10_000_000
    };
    let h = 1e-5;
    let mut f = Fmu::new(&real_models()[0]);
    assert_eq!(f.id(), "HydraulicServo");
    f.reset();
    assert_eq!(f.set_real(&[vr_of(&f, "solver.step")], &[h]), OK);
    let start = 0.25;
    // SAFETY: live instance.
    unsafe { assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, start, 0, 0.0), OK) };
    assert_eq!(f.enter(), OK);
    assert!(f.exit() <= WARNING);
    let u = vr_of(&f, "u");
    let t0 = Instant::now();
    let mut worst = OK;
    for k in 0..n {
        if k % 1000 == 0 {
            let t = start + k as f64 * h;
            assert_eq!(f.set_real(&[u], &[0.05 * (2.0 * t).sin()]), OK);
        }
        // the master's own time: start + k h (not an accumulated sum)
        // SAFETY: live instance.
        let s = unsafe { fmi2DoStep(f.c, start + k as f64 * h, h, 1) };
        if s != OK {
            worst = worst.max(s);
            assert!(s <= WARNING, "step {k}: {s:?} {:?}", f.rec.all());
        }
    }
    let secs = t0.elapsed().as_secs_f64();
    let t_end = f.last_successful_time().unwrap();
    let expected = start + n as f64 * h;
    let rel = (t_end - expected).abs() / expected;
    println!(
        "HydraulicServo: {n} steps of {h} s in {secs:.2} s ({:.0} ns/step); time {t_end} vs start + n h = {expected} (relative {rel:e}); worst status {worst:?}; x = {}",
        secs * 1e9 / n as f64,
        f.real(vr_of(&f, "x"))
    );
    assert!(rel <= 1e-12, "clock drift {rel:e}");
    assert!(f.non_finite_outputs().is_empty());
    // the step after the run is accepted at exactly start + n h
    // SAFETY: live instance.
    assert!(unsafe { fmi2DoStep(f.c, expected, h, 1) } <= WARNING);
}

/// One step of each size from 1e-7 s to 1 s on every model: longer than the internal step
/// means sub-steps, shorter one short step. A step of 2h equals two steps of h (to rounding).
#[test]
fn step_sizes_from_1e_7_to_1_s() {
    for e in real_models() {
        for h in [1e-7, 1e-6, 1e-5, 3.3e-5, 1e-4, 1e-3, 1e-2, 0.1, 1.0] {
            let mut f = Fmu::new(e);
            f.init();
            f.rec.clear();
            let s = f.step(h);
            let msgs: Vec<_> = f.rec.all().iter().map(|r| r.message.clone()).collect();
            match s {
                OK | WARNING => {
                    assert!(f.non_finite_outputs().is_empty(), "{} h = {h}", f.id());
                    let t = f.last_successful_time().unwrap();
                    assert!(
                        (t - h).abs() <= 1e-15 * h.max(1.0),
                        "{} h = {h}: time {t}",
                        f.id()
                    );
                }
                DISCARD => {
                    assert_eq!(f.terminated_flag(), Some(true));
                    assert!(!msgs.is_empty());
                }
                _ => panic!("{} h = {h}: {s:?} {msgs:?}", f.id()),
            }
            println!(
                "{} h = {h:e}: {s:?} {}",
                f.id(),
                msgs.first().map_or("", |m| m.as_str())
            );
        }
        // 2h vs h + h (TvblfController samples its inputs once per communication step: a
        // sampled-data controller, so a longer step is a different controller by design)
        if e.model_identifier == "TvblfController" {
            continue;
        }
        let h = 1e-3;
        let mut one = Fmu::new(e);
        one.init();
        assert!(one.step(2.0 * h) <= WARNING);
        let mut two = Fmu::new(e);
        two.init();
        assert!(two.step(h) <= WARNING && two.step(h) <= WARNING);
        for (a, b) in one.output_values().iter().zip(two.output_values()) {
            assert!(
                (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1e-12),
                "{}: {a} vs {b}",
                e.model_identifier
            );
        }
    }
}

/// Coarse internal solver steps drive the loops across their barriers: a Discard naming the
/// barrier, fmi2Terminated and LastSuccessfulTime (or a stable run) — never NaN.
#[test]
fn coarse_solver_steps_and_barriers() {
    for e in real_models() {
        for step in [1e-5, 1e-4, 1e-3, 5e-3, 1e-2, 0.05] {
            let mut f = Fmu::new(e);
            f.reset();
            let vr = vr_of(&f, "solver.step");
            assert_eq!(f.set_real(&[vr], &[step]), OK);
            f.rec.clear();
            let s = [f.setup(), f.enter(), f.exit()];
            if s[2] == ERROR {
                println!(
                    "{} solver.step = {step}: ExitInit {}",
                    f.id(),
                    f.rec.last().message
                );
                continue;
            }
            let h = 0.01;
            let mut outcome = String::from("ran 2 s");
            for k in 0..200 {
                let s = f.step(h);
                assert!(s <= DISCARD, "{} step {k}: {s:?} {:?}", f.id(), f.rec.all());
                if s <= WARNING {
                    assert!(
                        f.non_finite_outputs().is_empty(),
                        "{}: NaN with {s:?}",
                        f.id()
                    );
                }
                if s == DISCARD {
                    let m = f
                        .rec
                        .all()
                        .iter()
                        .rev()
                        .find(|r| r.status == DISCARD)
                        .map(|r| r.message.clone())
                        .expect("Discard message");
                    assert_eq!(f.terminated_flag(), Some(true));
                    let t_ok = f.last_successful_time().unwrap();
                    assert!(t_ok.is_finite() && t_ok <= f.t + h);
                    outcome = format!("Discard at t = {:.3} s: {}", f.t, &m[..m.len().min(120)]);
                    break;
                }
            }
            println!("{} solver.step = {step}: {outcome}", f.id());
        }
    }
}

/// HydraulicServo pushed against a heavy load with full valve opening: the pressures leave
/// [Pr, Ps] (a Warning saying so), then the run continues or stops at the stroke limit
/// (Discard with the reason).
#[test]
fn pressure_limits_and_stroke_end() {
    for (u, load) in [(10.0, 5e4), (-10.0, -5e4), (10.0, -2e5), (1e3, 1e6)] {
        let mut f = Fmu::new(&real_models()[0]);
        f.init();
        assert_eq!(
            f.set_real(&[vr_of(&f, "u"), vr_of(&f, "F_load")], &[u, load]),
            OK
        );
        let mut warned = false;
        let mut outcome = String::from("ran 5 s");
        for k in 0..5000 {
            f.rec.clear();
            let s = f.step(1e-3);
            warned |= f
                .rec
                .all()
                .iter()
                .any(|r| r.status == WARNING && r.message.contains("pressure"));
            match s {
                OK | WARNING => assert!(f.non_finite_outputs().is_empty()),
                DISCARD => {
                    let m = f.rec.last().message;
                    assert!(
                        m.contains("stroke limit") || m.contains("non-finite"),
                        "{m}"
                    );
                    assert_eq!(f.terminated_flag(), Some(true));
                    outcome = format!("Discard at step {k}: {}", &m[..m.len().min(110)]);
                    break;
                }
                _ => panic!("{s:?} {:?}", f.rec.all()),
            }
        }
        println!("HydraulicServo u = {u}, F_load = {load}: pressure warning {warned}; {outcome}");
        assert!(warned, "no pressure warning for u = {u}, F_load = {load}");
    }
}

/// Reproducer of a bug found by the `deserialize_payload` fuzz target: a serialized
/// PaperExample state whose closed-loop time cache index (`TimeCache::next`,
/// src/closed_loop.rs) was out of range passed validation and the next step indexed out of
/// bounds (contained by the FMI layer's panic guard as an "internal error"). Fixed: the step
/// must now work or be refused with a message, never through the panic guard.
#[test]
fn time_cache_index_from_a_foreign_image_cannot_panic() {
    let data = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/time-cache-next-out-of-range.bin"
    ))
    .unwrap();
    let (&m, payload) = data.split_first().unwrap();
    let e = &real_models()[m as usize % real_models().len()];
    let image = encode_image(e.guid(), payload);
    let mut f = Fmu::new(e);
    let mut s: fmi2FMUstate = null_mut();
    // SAFETY: live instance; `image` holds image.len() bytes.
    let st = unsafe {
        fmi2DeSerializeFMUstate(f.c, image.as_ptr() as *const c_char, image.len(), &mut s)
    };
    // (a reproducer goes stale when the model's state layout changes: it is then refused at
    // DeSerialize; find a fresh one with FUZZ_STRICT=1 bash scripts/fuzz.sh deserialize_payload)
    let outcome = if st == OK {
        // SAFETY: live instance and state.
        assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
        let t = f.last_successful_time().unwrap_or(0.0);
        // SAFETY: live instance.
        let st = unsafe { fmi2DoStep(f.c, t, 1e-3, 0) };
        assert!(st <= ERROR);
        if st == ERROR {
            assert!(!f.rec.all().is_empty(), "Error without a message");
        }
        assert!(
            !f.rec.all().iter().any(|r| r.message.contains("panic")),
            "a panic reached the guard: {:?}",
            f.rec.all().last().map(|r| r.message.clone())
        );
        format!(
            "step {st:?}: {}",
            f.rec.all().last().map_or("-".into(), |r| r.message.clone())
        )
    } else {
        format!("refused at DeSerialize: {}", f.rec.last().message)
    };
    println!("{}: {outcome}", e.model_identifier);
    f.usable(3).unwrap();
}
