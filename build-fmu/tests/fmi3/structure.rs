//! ModelStructure by value reference, the header flags and element order, the FMI 3.0 rules beyond 2.0.

use super::*;

type Md2 = build_fmu::schema::FmiModelDescription;

/// The value reference of the 2.0 variable with 1-based index `i`.
fn vr_of_index(md2: &Md2, i: u32) -> u32 {
    md2.model_variables.variables[i as usize - 1].value_reference
}

/// A 2.0 dependency list (indices) as value references.
fn deps2_by_vr(md2: &Md2, deps: Option<&String>) -> Option<BTreeSet<u32>> {
    refs(deps.map(String::as_str)).map(|s| s.into_iter().map(|i| vr_of_index(md2, i)).collect())
}

/// `dependenciesKind` is there exactly when `dependencies` is, one `DEPENDENCY_KIND` per
/// dependency.
fn kinds_match(u: &Unknown) -> bool {
    match (&u.dependencies, &u.dependencies_kind) {
        (None, None) => true,
        (Some(d), Some(k)) => {
            let k: Vec<_> = k.split_whitespace().collect();
            k.len() == d.split_whitespace().count() && k.iter().all(|x| *x == DEPENDENCY_KIND)
        }
        _ => false,
    }
}

/// The FMI 3.0 variable a row belongs to: an inner element's array, else the row itself.
fn owner(desc: &FmuDescriptor, r: u32) -> u32 {
    desc.arrays.inner_element(r).map_or(r, |(a, _)| a.vr)
}

/// Whether a row is an FMI 3.0 variable (not an inner array element).
fn is_var(desc: &FmuDescriptor, vr: u32) -> bool {
    desc.arrays.inner_element(vr).is_none()
}

fn of_causality(md3: &FmiModelDescription, c: &str) -> BTreeSet<u32> {
    md3.model_variables
        .variables
        .iter()
        .filter(|v| v.causality() == Some(c))
        .map(|v| v.value_reference())
        .collect()
}

/// The knowns FMI 3.0 adds to the 2.0 lists: the parameters and time.
fn extra_knowns(md3: &FmiModelDescription) -> BTreeSet<u32> {
    let mut extra = of_causality(md3, "parameter");
    extra.extend(of_causality(md3, "independent"));
    extra
}

/// The FMI 3.0 dependencies of an unknown with the 2.0 dependencies `deps` (value
/// references; `None` = on every input and state): the 2.0 knowns (inputs, states; an
/// element stands for its array) plus the parameters and time.
fn full_deps3(
    desc: &FmuDescriptor,
    md3: &FmiModelDescription,
    deps: Option<BTreeSet<u32>>,
) -> Option<BTreeSet<u32>> {
    let mut d: BTreeSet<u32> = match deps {
        Some(d) => d.into_iter().map(|r| owner(desc, r)).collect(),
        None => {
            let states3: BTreeSet<u32> = desc
                .me
                .states
                .iter()
                .map(|s| owner(desc, s.state_vr))
                .collect();
            of_causality(md3, "input")
                .union(&states3)
                .copied()
                .collect()
        }
    };
    d.extend(&extra_knowns(md3));
    Some(d)
}

fn check_time_is_the_one_independent_known(md3: &FmiModelDescription) {
    assert_eq!(of_causality(md3, "independent").len(), 1);
}

/// Outputs: every output, in table order, with its dependencies.
fn check_outputs(desc: &FmuDescriptor, md2: &Md2, md3: &FmiModelDescription) {
    let id = desc.info.model_identifier;
    let ms3 = &md3.model_structure;
    let outputs2 = md2
        .model_structure
        .outputs
        .as_ref()
        .map_or(&[][..], |u| &u.unknowns[..]);
    let expected: Vec<_> = outputs2
        .iter()
        .map(|u| {
            let deps = deps2_by_vr(md2, u.dependencies.as_ref());
            (vr_of_index(md2, u.index), full_deps3(desc, md3, deps))
        })
        .collect();
    let got: Vec<_> = ms3
        .outputs
        .iter()
        .map(|u| (u.value_reference, refs(u.dependencies.as_deref())))
        .collect();
    assert_eq!(got, expected, "{id}: outputs");
    let n_out = md2
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality.as_deref() == Some("output"))
        .count();
    assert_eq!(ms3.outputs.len(), n_out);
}

/// State derivatives: in state order (the state vector's), an array derivative once (at
/// its element 0, the first in state order), 2.0 dependencies, each pointing at its state.
fn check_state_derivatives(desc: &FmuDescriptor, md2: &Md2, md3: &FmiModelDescription) {
    let id = desc.info.model_identifier;
    let ms3 = &md3.model_structure;
    let derivs: Vec<u32> = desc
        .me
        .states
        .iter()
        .map(|s| s.derivative_vr)
        .filter(|&vr| is_var(desc, vr))
        .collect();
    let got: Vec<u32> = ms3
        .continuous_state_derivatives
        .iter()
        .map(|u| u.value_reference)
        .collect();
    assert_eq!(
        got, derivs,
        "{id}: ContinuousStateDerivative in state order"
    );
    let derivs2: HashMap<u32, Option<BTreeSet<u32>>> = md2
        .model_structure
        .derivatives
        .as_ref()
        .map_or(&[][..], |u| &u.unknowns[..])
        .iter()
        .map(|u| {
            let deps = deps2_by_vr(md2, u.dependencies.as_ref());
            (vr_of_index(md2, u.index), deps)
        })
        .collect();
    assert_eq!(derivs2.len(), desc.me.states.len());
    let vars3 = by_vr(md3);
    let state_of: HashMap<u32, u32> = desc
        .me
        .states
        .iter()
        .map(|s| (s.derivative_vr, s.state_vr))
        .collect();
    for (k, u) in ms3.continuous_state_derivatives.iter().enumerate() {
        assert!(
            derivs2.contains_key(&u.value_reference),
            "{id}: derivative {k}"
        );
        assert_eq!(
            refs(u.dependencies.as_deref()),
            full_deps3(desc, md3, derivs2[&u.value_reference].clone()),
            "{id}: derivative {k}"
        );
        assert!(kinds_match(u));
        // its derivative attribute points at its state (array)
        let Variable::Float64(d) = vars3[&u.value_reference] else {
            panic!("{id}: derivative {k} is not Float64")
        };
        assert_eq!(d.derivative, Some(state_of[&u.value_reference]));
        assert!(vars3.contains_key(&state_of[&u.value_reference]));
    }
}

/// Initial unknowns: the same set as 2.0, an array once, each depending on the inputs, the
/// parameters and the start time.
fn check_initial_unknowns(desc: &FmuDescriptor, md2: &Md2, md3: &FmiModelDescription) {
    let id = desc.info.model_identifier;
    let ms3 = &md3.model_structure;
    let init2: BTreeSet<u32> = md2
        .model_structure
        .initial_unknowns
        .as_ref()
        .map_or(&[][..], |u| &u.unknowns[..])
        .iter()
        .map(|u| vr_of_index(md2, u.index))
        .filter(|&vr| is_var(desc, vr))
        .collect();
    let init3: BTreeSet<u32> = ms3
        .initial_unknowns
        .iter()
        .map(|u| u.value_reference)
        .collect();
    assert_eq!(init3, init2, "{id}: initial unknowns");
    let mut init_knowns = of_causality(md3, "input");
    init_knowns.extend(&extra_knowns(md3));
    for u in &ms3.initial_unknowns {
        assert_eq!(
            refs(u.dependencies.as_deref()).as_ref(),
            Some(&init_knowns),
            "{id}: initial unknown {}",
            u.value_reference
        );
    }
    assert_eq!(init3.len(), ms3.initial_unknowns.len(), "{id}: no repeats");
}

/// Event indicators: every one, in order, at the trailing value references.
fn check_event_indicators(desc: &FmuDescriptor, md3: &FmiModelDescription) {
    let id = desc.info.model_identifier;
    let tv = desc.trailing_vrs();
    let got: Vec<u32> = md3
        .model_structure
        .event_indicators
        .iter()
        .map(|u| u.value_reference)
        .collect();
    let want: Vec<u32> = (0..tv.event_indicators)
        .map(|i| tv.first_event_indicator + i)
        .collect();
    assert_eq!(got, want, "{id}: event indicators");
}

/// Every unknown of every list: a matching `dependenciesKind`, a variable, and dependencies
/// on knowns only (inputs, locals, parameters, time).
fn check_unknowns_depend_on_knowns(desc: &FmuDescriptor, md3: &FmiModelDescription) {
    let id = desc.info.model_identifier;
    let ms3 = &md3.model_structure;
    let vars3 = by_vr(md3);
    for u in ms3
        .outputs
        .iter()
        .chain(&ms3.continuous_state_derivatives)
        .chain(&ms3.initial_unknowns)
        .chain(&ms3.event_indicators)
    {
        assert!(
            kinds_match(u),
            "{id}: dependenciesKind of {}",
            u.value_reference
        );
        assert!(vars3.contains_key(&u.value_reference));
        for r in refs(u.dependencies.as_deref()).unwrap_or_default() {
            let known = vars3.get(&r).and_then(|v| v.causality());
            assert!(
                matches!(
                    known,
                    Some("input") | Some("local") | Some("parameter") | Some("independent")
                ),
                "{id}: dependency {r} of {} is {known:?}",
                u.value_reference
            );
        }
    }
}

/// Every model's FMI 3.0 `<ModelStructure>` is its 2.0 one by value reference, with the
/// parameters and time added to the knowns.
#[test]
fn model_structure_is_the_2_0_structure_by_value_reference() {
    for (desc, md2, md3) in models() {
        check_time_is_the_one_independent_known(&md3);
        check_outputs(&desc, &md2, &md3);
        check_state_derivatives(&desc, &md2, &md3);
        check_initial_unknowns(&desc, &md2, &md3);
        check_event_indicators(&desc, &md3);
        check_unknowns_depend_on_knowns(&desc, &md3);
    }
}

#[test]
fn toy_header_flags_and_element_order() {
    let x = generate_xml(&toy3(), &XmlOptions::default()).unwrap();
    assert!(x.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription "));
    for attr in [
        "fmiVersion=\"3.0\"",
        "instantiationToken=\"",
        "variableNamingConvention=\"structured\"",
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canGetAndSetFMUState=\"true\"",
        "canSerializeFMUState=\"true\"",
        "hasEventMode=\"true\"",
        "mightReturnEarlyFromDoStep=\"true\"",
    ] {
        assert!(x.contains(attr), "missing {attr}");
    }
    for gone in [
        " guid=",
        "canInterpolateInputs",
        "canNotUseMemoryManagementFunctions",
        "numberOfEventIndicators",
        "ScalarVariable",
        "generationDateAndTime",
        "FMUstate",
    ] {
        assert!(!x.contains(gone), "{gone} is FMI 2.0");
    }
    common::assert_element_order(&x);
    // the toy's types: Int32 and Boolean outputs, escaping as in 2.0
    assert!(x.contains("<Int32 name=\"n\""));
    assert!(x.contains("<Boolean name=\"ok\""));
    assert!(x.contains("Command &lt;u&gt; &amp; &quot;co&quot; &apos;x&apos; [M1]"));
    let md = parse_xml(&x).unwrap();
    assert_eq!(md.instantiation_token, toy3().guid);
    let stamped = packaged_xml3(&toy3(), 1_709_251_199).unwrap();
    assert_eq!(
        stamped.replacen(" generationDateAndTime=\"2024-02-29T23:59:59Z\"", "", 1),
        x,
        "the timestamp is the only difference"
    );
}

fn problems(desc: &FmuDescriptor) -> Vec<String> {
    match generate_xml(desc, &XmlOptions::default()) {
        Err(Error::Invalid { problems, .. }) => problems,
        Err(e) => panic!("expected a validation error, got {e}"),
        Ok(_) => panic!("a bad table was accepted"),
    }
}

pub(crate) fn assert_rejected(desc: &FmuDescriptor, needles: &[&str]) {
    let ps = problems(desc);
    assert!(
        ps.iter().any(|p| needles.iter().all(|n| p.contains(n))),
        "no problem mentions all of {needles:?}; got {ps:#?}"
    );
}

#[test]
fn fmi3_rules_reject_what_2_0_allows() {
    assert_eq!(validate(&toy3()), Vec::<String>::new());
    // a table row of its own as the independent variable: 3.0 would have two
    assert!(describe::validate(&toy()).is_empty(), "fine for 2.0");
    assert_rejected(&toy(), &["\"time\"", "independent"]);
    // 2.0 value references are per type, 3.0 ones are unique across types
    let mut d = toy3();
    let (n, ok) = (idx(&d, "n"), idx(&d, "ok"));
    d.variables[ok].vr = d.variables[n].vr;
    assert!(describe::validate(&d).is_empty(), "fine for 2.0");
    assert_rejected(&d, &["\"ok\"", "unique across types"]);
    // a row at time's value reference
    let mut d = toy3();
    let y = idx(&d, "y");
    d.variables[y].vr = d.trailing_vrs().time;
    assert_rejected(&d, &["\"y\"", "TrailingVrs"]);
    // a row named like the writer's own variables
    let mut d = toy3();
    d.variables[y].meta.name = TrailingVrs::TIME_NAME;
    assert_rejected(&d, &["\"time\"", "writer's"]);
    // and the 2.0 rules still apply
    let mut d = toy3();
    d.variables[y].meta.causality = Causality::Input;
    assert!(!problems(&d).is_empty());
}
