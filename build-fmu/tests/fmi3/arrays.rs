//! Arrays: dimensions from structural parameters, the loops arrays, the array rules, the documentation page.

use super::*;
use crate::structure::assert_rejected;

/// Every `<Dimension>` is fixed or refers to a UInt64 structural parameter; arrays exactly
/// where the layout has them; the continuous states at the default grid.
#[test]
fn dimensions_refer_to_structural_parameters() {
    for (desc, _, md3) in models() {
        let id = desc.info.model_identifier;
        let vars = by_vr(&md3);
        let mut arrays = 0;
        for v in &md3.model_variables.variables {
            if v.dimensions().is_empty() {
                continue;
            }
            arrays += 1;
            let a = desc
                .arrays
                .array(v.value_reference())
                .unwrap_or_else(|| panic!("{id}: {} is no array of the layout", v.name()));
            assert_eq!(v.name(), a.name);
            for d in v.dimensions() {
                match (d.start, d.value_reference) {
                    (Some(n), None) => assert!(n >= 1, "{id}: {}", a.name),
                    (None, Some(r)) => {
                        let Some(Variable::UInt64(p)) = vars.get(&r) else {
                            panic!(
                                "{id}: {}: Dimension valueReference {r} is not a UInt64",
                                a.name
                            )
                        };
                        assert_eq!(p.causality.as_deref(), Some(STRUCTURAL_PARAMETER));
                    }
                    other => panic!("{id}: {}: Dimension {other:?}", a.name),
                }
            }
        }
        assert_eq!(arrays, desc.arrays.arrays.len(), "{id}");
        let structural = md3
            .model_variables
            .variables
            .iter()
            .filter(|v| v.causality() == Some(STRUCTURAL_PARAMETER))
            .count();
        assert_eq!(structural, desc.arrays.structural.len(), "{id}");
        // the states the 3.0 description lists at the default configuration
        let states: u64 = md3
            .model_structure
            .continuous_state_derivatives
            .iter()
            .map(|u| {
                desc.arrays
                    .array(u.value_reference)
                    .map_or(1, |a| describe3::default_len(&desc, a).unwrap())
            })
            .sum();
        let expected = match id {
            "HydraulicServo" => 5,
            "TvblfController" => 3,
            "ServoLoop" | "PaperExample" => 8,
            other => panic!("unknown model {other}"),
        };
        assert_eq!(
            states, expected,
            "{id}: continuous states at the default grid"
        );
    }
}

/// The ServoLoop's arrays as the brief of issue 13 item 3 has them: the weights sized by
/// the grid, the gains as arrays of 3, the grid as UInt64 structural parameters, no inner
/// element rows.
#[test]
fn servo_loop_arrays() {
    let e = MODELS
        .iter()
        .find(|e| e.model_identifier == "ServoLoop")
        .unwrap();
    let desc = describe_entry(e).unwrap();
    let xml = golden_xml3(&desc).unwrap();
    let md3 = parse_xml(&xml).unwrap();
    let by_name: HashMap<&str, &Variable> = md3
        .model_variables
        .variables
        .iter()
        .map(|v| (v.name(), v))
        .collect();
    let grid: Vec<u32> = ["net.grid1", "net.grid2", "net.grid3"]
        .iter()
        .map(|n| by_name[n].value_reference())
        .collect();
    assert_eq!(grid, desc.arrays.structural);
    for (n, &vr) in ["net.grid1", "net.grid2", "net.grid3"].iter().zip(&grid) {
        let Variable::UInt64(g) = by_name[n] else {
            panic!("{n} is not a UInt64")
        };
        assert_eq!(g.value_reference, desc.variables[idx(&desc, n)].vr);
        assert_eq!(g.value_reference, vr);
        assert_eq!(g.causality.as_deref(), Some(STRUCTURAL_PARAMETER));
        assert_eq!(g.variability.as_deref(), Some("fixed"));
        assert_eq!(
            (g.start, g.min, g.max),
            (Some(1), Some(1), Some(256)),
            "{n}"
        );
    }
    let on_grid: Vec<Dimension> = grid
        .iter()
        .map(|&r| Dimension {
            start: None,
            value_reference: Some(r),
        })
        .collect();
    let Variable::Float64(w1) = by_name["weights.W1"] else {
        panic!("weights.W1 is not a Float64")
    };
    assert_eq!(w1.dimensions, on_grid);
    assert_eq!(
        w1.value_reference,
        desc.variables[idx(&desc, "weights.W1[1]")].vr
    );
    assert_eq!(w1.causality.as_deref(), Some("local"));
    assert_eq!(w1.variability.as_deref(), Some("continuous"));
    let Variable::Float64(dw1) = by_name["der(weights.W1)"] else {
        panic!("der(weights.W1) is not a Float64")
    };
    assert_eq!(dw1.dimensions, on_grid);
    assert_eq!(dw1.derivative, Some(w1.value_reference));
    let Variable::Float64(gamma) = by_name["gain.gamma"] else {
        panic!("gain.gamma is not a Float64")
    };
    assert_eq!(
        gamma.dimensions,
        vec![Dimension {
            start: Some(3),
            value_reference: None
        }]
    );
    assert_eq!(gamma.unit.as_deref(), Some("1/s"));
    let starts: Vec<String> = ["gain.gamma1", "gain.gamma2", "gain.gamma3"]
        .iter()
        .map(|n| match desc.variables[idx(&desc, n)].start {
            Some(servo_model::variables::Value::Real(x)) => describe::fmt_real(x).unwrap(),
            other => panic!("{n}: start {other:?}"),
        })
        .collect();
    assert_eq!(gamma.start.as_deref(), Some(starts.join(" ").as_str()));
    // the inner element rows are no variables, neither in ModelVariables nor in the text
    for gone in [
        "weights.W1[1]",
        "weights.W1[2]",
        "der(weights.W1[2])",
        "gain.gamma2",
        "net.Phi3",
    ] {
        assert!(!by_name.contains_key(gone), "{gone}");
        assert!(!xml.contains(&format!("name=\"{gone}\"")), "{gone}");
    }
    assert!(!xml.contains("<Int32 name=\"net.grid"));
    // 5 plant states, then one derivative array per network
    let derivs: Vec<u32> = md3
        .model_structure
        .continuous_state_derivatives
        .iter()
        .map(|u| u.value_reference)
        .collect();
    assert_eq!(derivs.len(), 8);
    assert_eq!(derivs[5], dw1.value_reference);
}

/// The array rules of FMI 3.0 (validate): a Dimension on something that is not a structural
/// parameter, a structural parameter that cannot be a UInt64, array names, elements that
/// differ.
#[test]
fn fmi3_array_rules() {
    let e = MODELS
        .iter()
        .find(|e| e.model_identifier == "ServoLoop")
        .unwrap();
    let good = describe_entry(e).unwrap();
    assert_eq!(validate(&good), Vec::<String>::new());
    let w1 = good
        .arrays
        .arrays
        .iter()
        .position(|a| a.name == "weights.W1")
        .unwrap();
    let gamma = good
        .arrays
        .arrays
        .iter()
        .position(|a| a.name == "gain.gamma")
        .unwrap();
    // a Dimension valueReference that is no structural parameter
    let mut d = good.clone();
    let not_structural = d.variables[idx(&d, "net.gaussian")].vr;
    d.arrays.arrays[w1].extent = Extent::Structural([not_structural, 74, 75]);
    assert!(describe::validate(&d).is_empty(), "fine for 2.0");
    assert_rejected(&d, &["\"weights.W1\"", "not a structural parameter"]);
    // a structural parameter that is no Integer parameter
    let mut d = good.clone();
    let g = idx(&d, "net.grid2");
    d.variables[g].meta.causality = Causality::Local;
    assert_rejected(&d, &["\"net.grid2\"", "structuralParameter"]);
    let mut d = good.clone();
    d.variables[g].start = Some(servo_model::variables::Value::Integer(0));
    assert_rejected(&d, &["\"net.grid2\"", ">= 1"]);
    // array names: structured, unique among the 3.0 variables
    let mut d = good.clone();
    d.arrays.arrays[gamma].name = "gain gamma";
    assert_rejected(&d, &["\"gain gamma\"", "structured"]);
    let mut d = good.clone();
    let scalar = d.variables[0].meta.name;
    assert!(d.arrays.array(d.variables[0].vr).is_none());
    d.arrays.arrays[gamma].name = scalar;
    assert_rejected(&d, &[&format!("{scalar:?}"), "another FMI 3.0 variable"]);
    let mut d = good.clone();
    d.arrays.arrays[gamma].name = TrailingVrs::TIME_NAME;
    assert_rejected(&d, &["\"time\"", "another FMI 3.0 variable"]);
    // elements of one unit and causality
    let mut d = good.clone();
    let g2 = idx(&d, "gain.gamma2");
    d.variables[g2].meta.unit = Some("m");
    assert!(describe::validate(&d).is_empty(), "fine for 2.0");
    assert_rejected(&d, &["\"gain.gamma\"", "element 1", "unit"]);
    let mut d = good.clone();
    d.variables[g2].meta.causality = Causality::CalculatedParameter;
    assert_rejected(&d, &["\"gain.gamma\"", "element 1"]);
    // a state array whose derivative is no array of the same size
    let mut d = good.clone();
    let dw1 = d
        .arrays
        .arrays
        .iter()
        .position(|a| a.name == "der(weights.W1)")
        .unwrap();
    d.arrays.arrays.remove(dw1);
    assert_rejected(&d, &["not the same element"]);
}

/// The FMI 3.0 documentation page lists the arrays (shape, value reference, the table rows
/// they group) and the structural parameters; the 2.0 page and a model without arrays do not.
#[test]
fn the_fmi3_documentation_lists_the_arrays() {
    use build_fmu::docs::index_html_for;
    use build_fmu::package::FmiVersion;
    for e in MODELS {
        let desc = (e.describe)();
        let v3 = index_html_for(&desc, FmiVersion::V3);
        let v2 = index_html_for(&desc, FmiVersion::V2);
        assert!(
            !v2.contains("Arrays and structural parameters"),
            "{}",
            e.model_identifier
        );
        if desc.arrays.arrays.is_empty() {
            assert!(!v3.contains("Arrays and structural parameters"));
            continue;
        }
        assert!(v3.contains("Arrays and structural parameters (FMI 3.0)"));
        assert!(v3.contains("<code>net.grid1, net.grid2, net.grid3</code>"));
        assert!(v3.contains("[net.grid1][net.grid2][net.grid3]"));
        assert!(v3.contains("weights.W1[1] .. weights.W1[256]"));
        assert!(v3.contains("gain.gamma1 .. gain.gamma3"));
    }
}
