//! Shared class: unknown value references through every typed Get and Set (alone, after a
//! valid one, a large array of unknown ones); a refused Set changes nothing. Mistyped value
//! references: each face's own (FMI 2.0 `fmi2/value_refs.rs`, FMI 3.0 `fmi3/variables.rs`).

use crate::face::{refused, Face, Status};
use servo_fmu::test_support::matrix::{ensure, Matrix};

/// One unknown value reference `u` in `layout` through `f`; `valid` is a value reference
/// of `f`'s type (settable after `initialize` for a Set).
fn unknown_case<F: Face>(
    k: &mut F,
    f: &str,
    u: u32,
    layout: &str,
    valid: Option<u32>,
) -> Result<(), String> {
    k.initialize();
    let n = k.first_unknown_vr() as usize;
    let mut a = k.args();
    let vrs = match (layout, valid) {
        ("alone", _) => vec![u],
        ("after valid", Some(v)) => vec![v, u],
        _ => vec![u; 4 * n],
    };
    F::with_vrs(&mut a, vrs);
    let watched = valid.filter(|_| f == F::SET_REAL && layout == "after valid");
    let before = watched.map(|v| k.read_real(v));
    let from = k.mark();
    let s = k.call(f, &mut a);
    ensure(s == Status::Error, || format!("{s:?}"))?;
    if let (Some(v), Some(before)) = (watched, before) {
        let after = k.read_real(v);
        ensure(after.to_bits() == before.to_bits(), || {
            format!("vr {v} changed {before} -> {after}: a refused Set applied part of the array")
        })?;
    }
    refused(
        k,
        from,
        s,
        f,
        &["unknown value reference", &format!("= {u}")],
    )
}

pub fn unknown_value_references<F: Face>() {
    let mut m = Matrix::default();
    for model in F::models() {
        let id = F::model_id(&model);
        let mut k = F::open(&model, F::modes()[0]);
        let n = k.first_unknown_vr();
        let unknown = [n, n + 1, n + 1000, i32::MAX as u32, u32::MAX - 1, u32::MAX];
        for (f, valid) in k.typed_functions() {
            for &u in &unknown {
                for layout in ["alone", "after valid", "4n unknown"] {
                    if layout == "after valid" && valid.is_none() {
                        continue;
                    }
                    let r = unknown_case(&mut k, f, u, layout, valid);
                    m.case(f, format!("{id} vr {u} {layout}"), r);
                }
            }
        }
    }
    m.finish_face(F::VERSION, F::CLASSES, "unknown value references");
}
