//! FMI 2.0: unknown and mistyped value references (alone, after a valid one, a large array
//! of unknown ones; a refused Set changes nothing), the String functions (no String
//! variables) and a large valid array.

use super::*;
use servo_fmu::test_support::matrix::Matrix;
use servo_model::variables::{Causality, VarType};

const TYPED: [&str; 8] = [
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2GetInteger",
    "fmi2SetInteger",
    "fmi2GetBoolean",
    "fmi2SetBoolean",
    "fmi2GetString",
    "fmi2SetString",
];

fn type_of(f: &str) -> VarType {
    if f.ends_with("Integer") {
        VarType::Integer
    } else if f.ends_with("Boolean") {
        VarType::Boolean
    } else {
        VarType::Real
    }
}

/// One unknown value reference `u` in `layout` through `f`.
fn unknown_case(fmu: &mut Fmu, f: &str, u: u32, layout: &str, valid: u32) -> Result<(), String> {
    let n = fmu.desc.variables.len();
    fmu.init();
    let mut a = Args::valid(fmu);
    a.vr = match layout {
        "alone" => vec![u],
        "after valid" => vec![valid, u],
        _ => vec![u; 4 * n],
    };
    a.nvr = a.vr.len();
    a.reals = vec![0.5; a.nvr];
    a.ints = vec![1; a.nvr];
    a.strs = vec![c"x".as_ptr(); a.nvr];
    let before = fmu.get_real(&[valid]).1[0];
    fmu.rec.clear();
    let s = call::call(fmu.c, fmu.t, f, &mut a);
    ensure(s == ERROR, || format!("{s:?}"))?;
    logged_error(fmu, f, "unknown value reference")?;
    if f == "fmi2SetReal" && layout == "after valid" {
        let after = fmu.get_real(&[valid]).1[0];
        ensure(after.to_bits() == before.to_bits(), || {
            format!(
                "vr {valid} changed {before} -> {after}: a refused Set applied part of the array"
            )
        })?;
    }
    face::in_error(fmu).and_then(|_| fmu.usable(2))
}

fn unknown(m: &mut Matrix, fmu: &mut Fmu) {
    let n = fmu.desc.variables.len() as u32;
    let unknown = [n, n + 1, n + 1000, i32::MAX as u32, u32::MAX - 1, u32::MAX];
    for f in TYPED {
        let ty = type_of(f);
        // a valid value reference of the same type (for Set: one settable now)
        let causality = f.starts_with("fmi2Set").then_some(Causality::Input);
        let valid = fmu.vrs(ty, causality).first().copied();
        for &u in &unknown {
            // alone, at the end of a valid array, and nvr far beyond the variable count
            // (a large valid array of unknown value references)
            for layout in ["alone", "after valid", "4n unknown"] {
                if layout == "after valid" && (valid.is_none() || f.ends_with("String")) {
                    continue;
                }
                let v = valid.unwrap_or(fmu.outputs()[0]);
                let r = unknown_case(fmu, f, u, layout, v);
                m.case(f, format!("{} vr {u} {layout}", fmu.id()), r);
            }
        }
    }
}

/// A variable of another type.
fn mistyped(m: &mut Matrix, fmu: &mut Fmu) {
    let types = [VarType::Real, VarType::Integer, VarType::Boolean];
    for (f, want) in [
        ("fmi2GetInteger", VarType::Integer),
        ("fmi2GetBoolean", VarType::Boolean),
        ("fmi2GetReal", VarType::Real),
    ] {
        for other in types {
            let Some(vr) = fmu.vrs(other, None).first().copied() else {
                continue;
            };
            if other == want {
                continue;
            }
            fmu.init();
            let mut a = Args::valid(fmu);
            a.vr = vec![vr];
            fmu.rec.clear();
            let s = call::call(fmu.c, fmu.t, f, &mut a);
            let r = refused(fmu, s, f, "variable, not");
            m.case(f, format!("{} vr {vr} of type {other:?}", fmu.id()), r);
        }
    }
}

#[test]
fn unknown_and_mistyped_value_references() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
        unknown(&mut m, &mut fmu);
        mistyped(&mut m, &mut fmu);
        // Strings: every value reference is unknown (no String variables)
        for vr in 0..fmu.desc.variables.len() as u32 {
            fmu.init();
            let mut a = Args::valid(&mut fmu);
            a.vr = vec![vr];
            fmu.rec.clear();
            let s = call::call(fmu.c, fmu.t, "fmi2GetString", &mut a);
            m.case(
                "fmi2GetString",
                format!("{} vr {vr}", e.model_identifier),
                refused(&mut fmu, s, "fmi2GetString", "no String variables"),
            );
        }
        // a large valid array (every Real variable 10 times) is fine
        fmu.init();
        let reals: Vec<u32> = fmu.vrs(VarType::Real, None).repeat(10);
        let (s, _) = fmu.get_real(&reals);
        m.case(
            "fmi2GetReal",
            format!("{} {} valid VRs", e.model_identifier, reals.len()),
            ensure(s == OK, || format!("{s:?}")),
        );
    }
    m.finish_face(
        Fmu::VERSION,
        Fmu::CLASSES,
        "unknown and mistyped value references",
    );
}
