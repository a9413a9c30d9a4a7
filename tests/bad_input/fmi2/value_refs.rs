//! FMI 2.0: mistyped value references, the String functions (no String variables) and a
//! large valid array (unknown value references: `value_refs.rs` of the crate).

use super::*;
use servo_fmu::test_support::matrix::Matrix;
use servo_model::variables::VarType;

/// The typed Get and Set functions.
pub const TYPED: [&str; 8] = [
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2GetInteger",
    "fmi2SetInteger",
    "fmi2GetBoolean",
    "fmi2SetBoolean",
    "fmi2GetString",
    "fmi2SetString",
];

/// The variable type of a typed function (None: String, of which there are none).
pub fn type_of(f: &str) -> Option<VarType> {
    if f.ends_with("Integer") {
        Some(VarType::Integer)
    } else if f.ends_with("Boolean") {
        Some(VarType::Boolean)
    } else if f.ends_with("Real") {
        Some(VarType::Real)
    } else {
        None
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
fn mistyped_value_references_and_strings() {
    let mut m = Matrix::default();
    for e in real_models() {
        let mut fmu = Fmu::new(e);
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
        "mistyped value references, Strings, a large valid array",
    );
}
