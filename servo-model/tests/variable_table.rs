//! The variable tables obey FMI 2.0's rules (checklist section 4) and our own conventions:
//! dense unique value references, unique names, legal causality/variability/initial,
//! start values where required, dependencies naming inputs, distinct GUIDs.

use servo_model::fmus::{FmuDescriptor, MODELS};
use servo_model::variables::{
    effective_initial, Causality, Dependencies, Initial, Value, VarType, Variability,
};
use std::collections::HashSet;

fn all() -> Vec<FmuDescriptor> {
    MODELS.iter().map(|e| (e.describe)()).collect()
}

#[test]
fn four_models_with_distinct_identifiers_and_guids() {
    let d = all();
    let ids: Vec<_> = d.iter().map(|m| m.info.model_identifier).collect();
    assert_eq!(
        ids,
        [
            "HydraulicServo",
            "TvblfController",
            "ServoLoop",
            "PaperExample"
        ]
    );
    let guids: HashSet<_> = d.iter().map(|m| m.guid.clone()).collect();
    assert_eq!(guids.len(), 4, "GUIDs must differ between models");
    for m in &d {
        assert_eq!(
            m.guid.len(),
            38,
            "{}: GUID {} is not {{8-4-4-4-12}}",
            m.info.model_identifier,
            m.guid
        );
        assert_eq!(
            m.guid,
            MODELS
                .iter()
                .find(|e| e.model_identifier == m.info.model_identifier)
                .unwrap()
                .guid()
        );
    }
}

#[test]
fn value_references_dense_and_names_unique() {
    for m in all() {
        let mut names = HashSet::new();
        for (i, v) in m.variables.iter().enumerate() {
            assert_eq!(
                v.vr as usize, i,
                "{}: value references must be the row index",
                m.info.model_identifier
            );
            assert!(
                names.insert(v.meta.name),
                "{}: duplicate name {}",
                m.info.model_identifier,
                v.meta.name
            );
            assert!(
                !v.meta.description.trim().is_empty(),
                "{}: {} has no description",
                m.info.model_identifier,
                v.meta.name
            );
        }
    }
}

#[test]
fn causality_variability_initial_are_legal_and_starts_present() {
    use Causality as C;
    use Variability as V;
    for m in all() {
        let id = m.info.model_identifier;
        for v in &m.variables {
            let name = v.meta.name;
            let legal = matches!(
                (v.meta.causality, v.meta.variability),
                (C::Parameter, V::Fixed | V::Tunable)
                    | (C::CalculatedParameter, V::Fixed | V::Tunable)
                    | (C::Input, V::Discrete | V::Continuous)
                    | (C::Output, V::Constant | V::Discrete | V::Continuous)
                    | (C::Local, _)
                    | (C::Independent, V::Continuous)
            );
            assert!(legal, "{id}: {name} has an illegal causality/variability");
            if v.var_type != VarType::Real {
                assert_ne!(
                    v.meta.variability,
                    V::Continuous,
                    "{id}: {name} is a non-Real continuous variable"
                );
            }
            let init = effective_initial(&v.meta);
            match v.meta.causality {
                C::Input => assert!(
                    v.meta.initial.is_none(),
                    "{id}: input {name} must not carry initial"
                ),
                C::Parameter => assert_eq!(init, Some(Initial::Exact), "{id}: parameter {name}"),
                _ => {}
            }
            let needs_start = v.meta.causality == C::Input
                || matches!(init, Some(Initial::Exact | Initial::Approx));
            assert_eq!(v.start.is_some(), needs_start, "{id}: start of {name}");
            if let Some(Value::Real(x)) = v.start {
                assert!(x.is_finite(), "{id}: start of {name} is {x}");
                if let Some(lo) = v.meta.min {
                    assert!(x >= lo, "{id}: start {x} of {name} below min {lo}");
                }
                if let Some(hi) = v.meta.max {
                    assert!(x <= hi, "{id}: start {x} of {name} above max {hi}");
                }
            }
        }
    }
}

#[test]
fn output_dependencies_name_inputs_and_plant_has_no_feedthrough() {
    for m in all() {
        let id = m.info.model_identifier;
        let inputs: HashSet<_> = m
            .variables
            .iter()
            .filter(|v| v.meta.causality == Causality::Input)
            .map(|v| v.meta.name)
            .collect();
        for v in &m.variables {
            match (v.meta.causality, v.meta.dependencies) {
                (Causality::Output, Dependencies::NotApplicable) => {
                    panic!("{id}: output {} must state its dependencies", v.meta.name)
                }
                (Causality::Output, Dependencies::On(names)) => {
                    for n in names {
                        assert!(
                            inputs.contains(n),
                            "{id}: {} depends on {n}, not an input",
                            v.meta.name
                        );
                    }
                }
                (Causality::Output, Dependencies::None) => {}
                (_, Dependencies::NotApplicable) => {}
                (_, _) => panic!("{id}: non-output {} has dependencies", v.meta.name),
            }
        }
        if id == "HydraulicServo" {
            assert!(m
                .variables
                .iter()
                .filter(|v| v.meta.causality == Causality::Output)
                .all(|v| v.meta.dependencies == Dependencies::None));
        }
        if id == "TvblfController" {
            let u = m.variables.iter().find(|v| v.meta.name == "u").expect("u");
            assert!(matches!(u.meta.dependencies, Dependencies::On(n) if n.len() == inputs.len()));
        }
    }
}

#[test]
fn fmus_md_minimum_interface_is_present() {
    let want: [(&str, &[&str]); 4] = [
        (
            "HydraulicServo",
            &[
                "u", "F_load", "Q_error", "x", "v", "a", "P1", "P2", "PL", "Q1", "Q2",
            ],
        ),
        (
            "TvblfController",
            &[
                "x_meas",
                "v_meas",
                "a_meas",
                "PL_meas",
                "yd",
                "yd_d",
                "yd_dd",
                "yd_ddd",
                "u",
                "z1",
                "z2",
                "z3",
                "ka1",
                "ka2",
                "ka3",
                "kb1",
                "kb2",
                "kb3",
                "alpha1",
                "alpha2",
                "f1_hat",
                "f2_hat",
                "f3_hat",
                "barrier_usage",
                "constraints_ok",
            ],
        ),
        (
            "ServoLoop",
            &[
                "yd", "x1", "x2", "x3", "z1", "z2", "z3", "ka1", "ka2", "ka3", "kb1", "kb2", "kb3",
                "u", "W1", "W2", "W3", "PL", "P1", "P2",
            ],
        ),
        (
            "PaperExample",
            &[
                "yd", "x1", "x2", "x3", "z1", "z2", "z3", "ka1", "ka2", "ka3", "kb1", "kb2", "kb3",
                "u", "W1", "W2", "W3", "PL",
            ],
        ),
    ];
    for (id, names) in want {
        let m = all()
            .into_iter()
            .find(|m| m.info.model_identifier == id)
            .expect(id);
        for n in names {
            assert!(
                m.variables.iter().any(|v| v.meta.name == *n),
                "{id} lacks {n}"
            );
        }
    }
}
