//! The XML generator on a toy model: structure of a good table, rejection of bad tables,
//! escaping, parse-back.

mod common;

use build_fmu::describe::{generate_xml, parse_xml, validate, XmlOptions, LOG_CATEGORIES};
use build_fmu::Error;
use common::{idx, toy, TOY_DESCRIPTION};
use servo_model::fmus::FmuDescriptor;
use servo_model::variables::{Causality, Dependencies, Initial, Value, Variability};

fn xml(desc: &FmuDescriptor) -> String {
    generate_xml(desc, &XmlOptions::default()).expect("toy generates")
}

/// The problems reported for a descriptor that must be rejected.
fn problems(desc: &FmuDescriptor) -> Vec<String> {
    match generate_xml(desc, &XmlOptions::default()) {
        Err(Error::Invalid { model, problems }) => {
            assert_eq!(model, "Toy");
            assert!(!problems.is_empty());
            problems
        }
        Err(e) => panic!("expected a validation error, got {e}"),
        Ok(_) => panic!("a bad table was accepted"),
    }
}

fn assert_rejected(desc: &FmuDescriptor, needles: &[&str]) {
    let ps = problems(desc);
    let ok = ps.iter().any(|p| needles.iter().all(|n| p.contains(n)));
    assert!(ok, "no problem mentions all of {needles:?}; got {ps:#?}");
}

#[test]
fn toy_is_valid() {
    assert_eq!(validate(&toy()), Vec::<String>::new());
}

#[test]
fn header_flags_and_element_order() {
    let x = xml(&toy());
    assert!(x.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription "));
    assert!(x.ends_with("</fmiModelDescription>\n"));
    for attr in [
        "fmiVersion=\"2.0\"",
        "modelName=\"Toy model\"",
        "author=\"servo-fmu contributors\"",
        "variableNamingConvention=\"structured\"",
        "needsExecutionTool=\"false\"",
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canInterpolateInputs=\"false\"",
        "maxOutputDerivativeOrder=\"0\"",
        "canRunAsynchronuously=\"false\"",
        "canBeInstantiatedOnlyOncePerProcess=\"false\"",
        "canNotUseMemoryManagementFunctions=\"true\"",
        "canGetAndSetFMUstate=\"true\"",
        "canSerializeFMUstate=\"true\"",
        "providesDirectionalDerivative=\"false\"",
    ] {
        assert!(x.contains(attr), "missing {attr}");
    }
    assert!(!x.contains("generationDateAndTime"));
    common::assert_element_order(&x);
    assert!(!x.contains("TypeDefinitions"));
    assert!(!x.contains("inf"), "no infinite values");

    let stamped = generate_xml(
        &toy(),
        &XmlOptions {
            generation_date_and_time: Some("2024-02-29T23:59:59Z".into()),
        },
    )
    .unwrap();
    assert_eq!(
        stamped.replacen(" generationDateAndTime=\"2024-02-29T23:59:59Z\"", "", 1),
        x,
        "the timestamp is the only difference"
    );
}

#[test]
fn parses_back_with_the_descriptor_guid() {
    let desc = toy();
    let md = parse_xml(&xml(&desc)).expect("parses");
    assert_eq!(md.guid, desc.guid);
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.co_simulation.model_identifier, "Toy");
    assert_eq!(md.description.as_deref(), Some(TOY_DESCRIPTION));
    assert_eq!(md.model_variables.variables.len(), desc.variables.len());
    let cats: Vec<_> = md
        .log_categories
        .unwrap()
        .categories
        .into_iter()
        .map(|c| c.name)
        .collect();
    let expected: Vec<_> = LOG_CATEGORIES.iter().map(|(n, _)| n.to_string()).collect();
    assert_eq!(cats, expected);
    let de = md.default_experiment.unwrap();
    assert_eq!(de.start_time.as_deref(), Some("0"));
    assert_eq!(de.stop_time.as_deref(), Some("2"));
    assert_eq!(de.step_size.as_deref(), Some("0.001"));
    assert_eq!(de.tolerance, None);
}

#[test]
fn escapes_special_characters() {
    let x = xml(&toy());
    assert!(x.contains(
        "description=\"A toy &lt;gain&gt; &amp; &quot;friends&quot; &apos;quoted&apos;\""
    ));
    assert!(x.contains("Command &lt;u&gt; &amp; &quot;co&quot; &apos;x&apos; [M1]"));
    let md = parse_xml(&x).unwrap();
    let u = &md.model_variables.variables[0];
    assert_eq!(
        u.description.as_deref(),
        Some("Command <u> & \"co\" 'x' [M1]")
    );
}

#[test]
fn variables_attributes() {
    let md = parse_xml(&xml(&toy())).unwrap();
    let vars = &md.model_variables.variables;
    let get = |n: &str| vars.iter().find(|v| v.name == n).unwrap();
    // inputs: no initial, start present
    let u = get("u");
    assert_eq!(u.causality.as_deref(), Some("input"));
    assert_eq!(u.variability.as_deref(), Some("continuous"));
    assert_eq!(u.initial, None);
    assert_eq!(u.real.as_ref().unwrap().start.as_deref(), Some("0.5"));
    assert_eq!(u.real.as_ref().unwrap().unit.as_deref(), Some("V"));
    let f = get("load.F").real.clone().unwrap();
    assert_eq!(f.start.as_deref(), Some("-1250"));
    assert_eq!(f.display_unit.as_deref(), Some("kN"));
    // parameters: initial exact, min/max, exponent form for tiny numbers
    let k = get("gain.k");
    assert_eq!(k.initial.as_deref(), Some("exact"));
    assert_eq!(k.variability.as_deref(), Some("tunable"));
    let kr = k.real.clone().unwrap();
    assert_eq!(
        (kr.min.as_deref(), kr.max.as_deref()),
        (Some("0"), Some("10"))
    );
    assert_eq!(
        get("solver.eps").real.as_ref().unwrap().start.as_deref(),
        Some("1e-12")
    );
    // calculated outputs: no start
    let y = get("y");
    assert_eq!(y.initial.as_deref(), Some("calculated"));
    assert_eq!(y.real.as_ref().unwrap().start, None);
    assert_eq!(
        get("p").real.as_ref().unwrap().start.as_deref(),
        Some("100000")
    );
    assert_eq!(get("n").integer.as_ref().unwrap().start, None);
    assert!(get("ok").boolean.is_some());
    // independent: no initial, no start
    let t = get("time");
    assert_eq!(
        (t.initial.as_ref(), t.real.as_ref().unwrap().start.as_ref()),
        (None, None)
    );
    // value references are the row indices
    for (i, v) in vars.iter().enumerate() {
        assert_eq!(v.value_reference as usize, i);
        assert!(v.description.as_deref().is_some_and(|d| !d.is_empty()));
    }
}

#[test]
fn model_structure_is_exact() {
    let desc = toy();
    let md = parse_xml(&xml(&desc)).unwrap();
    let one = |n: &str| (idx(&desc, n) + 1) as u32;
    let outputs: Vec<_> = md
        .model_structure
        .outputs
        .unwrap()
        .unknowns
        .into_iter()
        .map(|u| (u.index, u.dependencies))
        .collect();
    let mut yd = [one("u"), one("load.F")];
    yd.sort();
    assert_eq!(
        outputs,
        vec![
            (one("y"), Some(format!("{} {}", yd[0], yd[1]))),
            (one("x"), Some(String::new())),
            (one("p"), Some(String::new())),
            (one("n"), Some(String::new())),
            (one("ok"), Some(String::new())),
        ]
    );
    // outputs with initial calculated + calculated parameters; p (exact) is not one
    let initial: Vec<_> = md
        .model_structure
        .initial_unknowns
        .unwrap()
        .unknowns
        .into_iter()
        .map(|u| (u.index, u.dependencies))
        .collect();
    assert_eq!(
        initial,
        vec![
            (one("y"), None),
            (one("x"), None),
            (one("n"), None),
            (one("ok"), None),
            (one("k2"), None),
        ]
    );
    assert!(!xml(&desc).contains("Derivatives"));
}

#[test]
fn unit_definitions_cover_exactly_the_used_units() {
    let md = parse_xml(&xml(&toy())).unwrap();
    let units = md.unit_definitions.unwrap().units;
    let names: Vec<_> = units.iter().map(|u| u.name.as_str()).collect();
    assert_eq!(names, ["m", "m/s", "s", "N", "Pa", "m3/s", "V"]);
    let get = |n: &str| units.iter().find(|u| u.name == n).unwrap();
    let v = get("V").base_unit.clone().unwrap();
    assert_eq!(
        (v.kg, v.m, v.s, v.a, v.k),
        (Some(1), Some(2), Some(-3), Some(-1), None)
    );
    let pa = get("Pa");
    let du: Vec<_> = pa
        .display_units
        .iter()
        .map(|d| (d.name.as_str(), d.factor.as_deref()))
        .collect();
    assert_eq!(du, [("bar", Some("1e-5")), ("MPa", Some("1e-6"))]);
    let q = &get("m3/s").display_units[0];
    assert_eq!(
        (q.name.as_str(), q.factor.as_deref()),
        ("L/min", Some("60000"))
    );
    assert_eq!(get("m").display_units[0].factor.as_deref(), Some("1000"));
}

// ---- bad tables -------------------------------------------------------------------

#[test]
fn rejects_duplicate_names() {
    let mut d = toy();
    let i = idx(&d, "x");
    d.variables[i].meta.name = "y";
    assert_rejected(&d, &["\"y\"", "duplicate"]);
}

#[test]
fn rejects_missing_description() {
    let mut d = toy();
    let i = idx(&d, "gain.k");
    d.variables[i].meta.description = "  ";
    assert_rejected(&d, &["gain.k", "description is empty"]);
}

#[test]
fn rejects_unknown_unit_naming_variable_and_unit() {
    let mut d = toy();
    let i = idx(&d, "x");
    d.variables[i].meta.unit = Some("furlong");
    assert_rejected(&d, &["\"x\"", "\"furlong\"", "units.rs"]);
}

#[test]
fn rejects_display_unit_of_another_unit() {
    let mut d = toy();
    let i = idx(&d, "x");
    d.variables[i].meta.display_unit = Some("bar");
    assert_rejected(&d, &["\"x\"", "displayUnit \"bar\""]);
}

#[test]
fn rejects_illegal_causality_variability() {
    let mut d = toy();
    let i = idx(&d, "gain.k");
    d.variables[i].meta.variability = Variability::Continuous;
    assert_rejected(&d, &["gain.k", "parameter", "continuous", "not a legal"]);

    let mut d = toy();
    d.variables[i].meta.variability = Variability::Constant;
    assert_rejected(&d, &["gain.k", "constant"]);

    let mut d = toy();
    let i = idx(&d, "k2");
    d.variables[i].meta.variability = Variability::Constant;
    assert_rejected(&d, &["k2", "calculatedParameter"]);

    let mut d = toy();
    let i = idx(&d, "u");
    d.variables[i].meta.initial = Some(Initial::Exact);
    assert_rejected(&d, &["\"u\"", "must not have an initial"]);

    let mut d = toy();
    let i = idx(&d, "n");
    d.variables[i].meta.variability = Variability::Continuous;
    assert_rejected(&d, &["\"n\"", "Integer", "continuous"]);

    let mut d = toy();
    let i = idx(&d, "gain.k");
    d.variables[i].meta.initial = Some(Initial::Calculated);
    d.variables[i].start = None;
    assert_rejected(&d, &["gain.k", "initial=\"calculated\" is not allowed"]);
}

#[test]
fn rejects_output_dependency_on_a_non_input() {
    let mut d = toy();
    let i = idx(&d, "y");
    d.variables[i].meta.dependencies = Dependencies::On(&["gain.k"]);
    assert_rejected(&d, &["\"y\"", "\"gain.k\"", "not an input"]);

    d.variables[i].meta.dependencies = Dependencies::On(&["nope"]);
    assert_rejected(&d, &["\"y\"", "\"nope\"", "not a variable"]);

    d.variables[i].meta.dependencies = Dependencies::NotApplicable;
    assert_rejected(&d, &["\"y\"", "must state its direct dependencies"]);

    let mut d = toy();
    let i = idx(&d, "flow.Q");
    d.variables[i].meta.dependencies = Dependencies::None;
    assert_rejected(&d, &["flow.Q", "only for outputs"]);
}

#[test]
fn rejects_bad_starts_and_bounds() {
    let mut d = toy();
    let i = idx(&d, "u");
    d.variables[i].start = None;
    assert_rejected(&d, &["\"u\"", "start value is required"]);

    let mut d = toy();
    let i = idx(&d, "y");
    d.variables[i].start = Some(Value::Real(1.0));
    assert_rejected(&d, &["\"y\"", "must not"]);

    let mut d = toy();
    let i = idx(&d, "gain.k");
    d.variables[i].start = Some(Value::Real(11.0));
    assert_rejected(&d, &["gain.k", "outside [min, max]"]);

    d.variables[i].start = Some(Value::Real(f64::INFINITY));
    assert_rejected(&d, &["gain.k", "not finite"]);

    let mut d = toy();
    d.variables[i].meta.min = Some(20.0);
    assert_rejected(&d, &["gain.k", "min = 20 > max = 10"]);
}

#[test]
fn rejects_bad_names_and_several_independents() {
    let mut d = toy();
    let i = idx(&d, "x");
    d.variables[i].meta.name = "x y";
    assert_rejected(&d, &["\"x y\"", "structured"]);

    let mut d = toy();
    let i = idx(&d, "flow.Q");
    d.variables[i].meta.causality = Causality::Independent;
    assert_rejected(&d, &["independent", "at most one"]);
}

#[test]
fn reports_all_problems_at_once() {
    let mut d = toy();
    let a = idx(&d, "x");
    let b = idx(&d, "gain.k");
    d.variables[a].meta.unit = Some("furlong");
    d.variables[b].meta.description = "";
    let ps = problems(&d);
    assert_eq!(ps.len(), 2, "{ps:#?}");
    let msg = Error::Invalid {
        model: "Toy".into(),
        problems: ps,
    }
    .to_string();
    assert!(msg.starts_with("model Toy: 2 problem(s)"), "{msg}");
}
