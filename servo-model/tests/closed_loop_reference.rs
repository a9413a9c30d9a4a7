//! Results stay what they were: `servo-sim` is run for the paper, physical and
//! physical-gaussian presets over 0..50 s with output every 0.5 s, and every column of every
//! row (the last row is the final state) is compared with the committed reference values in
//! tests/data/reference-*.csv (written by scripts/reference-data.sh from the code before the
//! performance work of issue 12).
//!
//! Tolerance, per column c with reference values r_k and scale s_c = max_k |r_k|:
//! |x_k - r_k| <= 1e-12 max(|r_k|, 1e-3 s_c). That is 1e-12 relative for every value above a
//! thousandth of its column's largest magnitude, and 1e-15 of the column's scale for values
//! near a zero crossing (z_i, u, velocities), where a relative bound would be meaningless.
//! The largest deviation found is printed (`-- --nocapture`); bit-identical runs print 0.
//! Run in release mode: 1.1 million RK4 steps.

use std::path::PathBuf;
use std::process::Command;

const REL: f64 = 1e-12;
const FLOOR: f64 = 1e-3;

fn parse(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("a header line")
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .filter(|l| !l.is_empty())
        .map(|l| {
            l.split(',')
                .map(|v| v.parse::<f64>().unwrap_or_else(|e| panic!("'{v}': {e}")))
                .collect()
        })
        .collect();
    (header, rows)
}

fn compare(preset: &str) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let reference =
        std::fs::read_to_string(root.join(format!("tests/data/reference-{preset}.csv")))
            .expect("committed reference values (scripts/reference-data.sh)");
    let out = std::env::temp_dir().join(format!(
        "servo-fmu-reference-{preset}-{}.csv",
        std::process::id()
    ));
    let status = Command::new(env!("CARGO_BIN_EXE_servo-sim"))
        .args(["--preset", preset, "--every", "0.5", "--out"])
        .arg(&out)
        .output()
        .expect("servo-sim runs");
    assert!(
        status.status.success(),
        "{preset}: servo-sim failed: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    let now = std::fs::read_to_string(&out).expect("servo-sim's CSV");
    let _ = std::fs::remove_file(&out);
    let (h_ref, r_ref) = parse(&reference);
    let (h_now, r_now) = parse(&now);
    assert_eq!(h_now, h_ref, "{preset}: columns");
    assert_eq!(r_now.len(), r_ref.len(), "{preset}: row count");
    assert!(r_ref.len() >= 101, "{preset}: 0..50 s every 0.5 s");
    let mut worst = (0.0_f64, String::new());
    let mut identical = true;
    for (c, name) in h_ref.iter().enumerate() {
        let scale = r_ref.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
        for (k, (a, r)) in r_now.iter().zip(&r_ref).enumerate() {
            let (x, y) = (a[c], r[c]);
            identical &= x.to_bits() == y.to_bits();
            let bound = REL * y.abs().max(FLOOR * scale);
            let dev = (x - y).abs();
            assert!(
                dev <= bound,
                "{preset}: column {name}, row {k} (t = {}): {x} vs reference {y} \
                 (deviation {dev:e} > {bound:e})",
                r[0]
            );
            let rel = if bound > 0.0 { dev / bound * REL } else { 0.0 };
            if rel > worst.0 {
                worst = (rel, format!("{name} at t = {}", r[0]));
            }
        }
    }
    println!(
        "{preset}: {} rows x {} columns, bit-identical: {identical}, largest deviation {:e} \
         (relative to the bound's scale) {}",
        r_ref.len(),
        h_ref.len(),
        worst.0,
        worst.1
    );
}

#[test]
fn paper_preset_matches_the_reference_values() {
    compare("paper");
}

#[test]
fn physical_preset_matches_the_reference_values() {
    compare("physical");
}

#[test]
fn physical_gaussian_preset_matches_the_reference_values() {
    compare("physical-gaussian");
}
