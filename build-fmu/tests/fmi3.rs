//! The FMI 3.0 model descriptions: the committed `modelDescription/fmi3/*.xml` are what the
//! writer produces; each is the 2.0 description of the same model in 3.0 form (same
//! variables, value references and dependencies, checked against the parsed 2.0 XML; the
//! rows of an array's elements as one array variable, the structural parameters as UInt64),
//! plus `time` and the event indicators at the value references of `TrailingVrs`; the
//! arrays of the controller models; the toy's header, flags and rejections.

mod common;

use build_fmu::describe::{self, XmlOptions};
use build_fmu::describe3::{
    self, event_indicator_name, generate_xml, parse_xml, validate, DEPENDENCY_KIND,
    STRUCTURAL_PARAMETER, TIME_DESCRIPTION,
};
use build_fmu::schema::ScalarVariable;
use build_fmu::schema3::{Dimension, FmiModelDescription, Unknown, Variable};
use build_fmu::{
    committed_xml3_dir, describe_entry, golden_xml, golden_xml3, packaged_xml3, Error,
};
use common::{idx, toy, toy3};
use servo_model::arrays::Extent;
use servo_model::dyn_model::TrailingVrs;
use servo_model::fmus::{FmuDescriptor, MODELS};
use servo_model::variables::Causality;
use std::collections::{BTreeSet, HashMap};

const REGENERATE: &str = "cargo run -p build-fmu -- --write-xml modelDescription";

/// Both descriptions of every registered model: (descriptor, 2.0, 3.0), parsed back.
fn models() -> Vec<(
    FmuDescriptor,
    build_fmu::schema::FmiModelDescription,
    FmiModelDescription,
)> {
    MODELS
        .iter()
        .map(|e| {
            let desc = describe_entry(e).unwrap_or_else(|err| panic!("{err}"));
            let md2 = describe::parse_xml(&golden_xml(&desc).unwrap()).unwrap();
            let md3 = parse_xml(&golden_xml3(&desc).unwrap())
                .unwrap_or_else(|err| panic!("{}: {err}", e.model_identifier));
            (desc, md2, md3)
        })
        .collect()
}

fn by_vr(md3: &FmiModelDescription) -> HashMap<u32, &Variable> {
    let mut m = HashMap::new();
    for v in &md3.model_variables.variables {
        assert!(
            m.insert(v.value_reference(), v).is_none(),
            "valueReference {} twice",
            v.value_reference()
        );
    }
    m
}

fn refs(list: Option<&str>) -> Option<BTreeSet<u32>> {
    list.map(|s| s.split_whitespace().map(|x| x.parse().unwrap()).collect())
}

#[test]
fn committed_fmi3_model_descriptions_are_up_to_date() {
    let dir = committed_xml3_dir();
    let mut stale = Vec::new();
    for entry in MODELS {
        let desc = describe_entry(entry).unwrap();
        let xml = golden_xml3(&desc).unwrap();
        let path = dir.join(format!("{}.xml", entry.model_identifier));
        match std::fs::read_to_string(&path) {
            Ok(c) if c == xml => {}
            Ok(c) => {
                let line = c
                    .lines()
                    .zip(xml.lines())
                    .position(|(a, b)| a != b)
                    .map_or(c.lines().count().min(xml.lines().count()) + 1, |i| i + 1);
                stale.push(format!(
                    "{} is out of date (first difference at line {line})",
                    path.display()
                ));
            }
            Err(e) => stale.push(format!("{}: {e}", path.display())),
        }
    }
    assert!(
        stale.is_empty(),
        "{}\nregenerate with: {REGENERATE}",
        stale.join("\n")
    );
    for f in std::fs::read_dir(&dir).unwrap() {
        let name = f.unwrap().file_name().to_string_lossy().into_owned();
        let id = name.strip_suffix(".xml").unwrap_or(&name);
        assert!(
            MODELS.iter().any(|m| m.model_identifier == id),
            "modelDescription/fmi3/{name} belongs to no model; delete it"
        );
    }
}

#[test]
fn root_and_interfaces() {
    for (desc, md2, md3) in models() {
        let id = desc.info.model_identifier;
        assert_eq!(md3.fmi_version, "3.0");
        assert_eq!(md3.instantiation_token, md2.guid, "{id}: token = 2.0 GUID");
        assert!(
            md3.instantiation_token.starts_with('{'),
            "{id}: with braces"
        );
        assert_eq!(md3.model_name, md2.model_name);
        assert_eq!(md3.description, md2.description);
        assert_eq!(
            md3.variable_naming_convention.as_deref(),
            Some("structured")
        );
        assert_eq!(
            md3.unit_definitions.is_some(),
            md2.unit_definitions.is_some()
        );
        assert_eq!(md3.log_categories, md2.log_categories);
        assert_eq!(md3.default_experiment, md2.default_experiment);
        // every 2.0 unit is there, with the same definition; plus "s" for time
        let u3 = md3.unit_definitions.as_ref().unwrap();
        for u in &md2.unit_definitions.as_ref().unwrap().units {
            assert!(u3.units.contains(u), "{id}: unit {}", u.name);
        }
        assert!(u3.units.iter().any(|u| u.name == "s"));
        let cs = &md3.co_simulation;
        assert_eq!(cs.model_identifier, id);
        assert!(cs.can_handle_variable_communication_step_size);
        assert!(cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
        assert!(cs.has_event_mode && cs.might_return_early_from_do_step);
        assert!(!cs.provides_intermediate_update);
        assert_eq!(cs.max_output_derivative_order, desc.output_derivative_order);
        assert_eq!(
            cs.provides_directional_derivatives,
            desc.directional_derivatives
        );
        assert_eq!(
            cs.provides_adjoint_derivatives,
            desc.directional_derivatives
        );
        // Model Exchange exactly where 2.0 has it
        assert_eq!(
            md3.model_exchange.is_some(),
            md2.model_exchange.is_some(),
            "{id}"
        );
        if let Some(me) = &md3.model_exchange {
            assert_eq!(me.model_identifier, id);
            assert!(!me.needs_completed_integrator_step);
            assert!(me.can_get_and_set_fmu_state && me.can_serialize_fmu_state);
            assert_eq!(
                me.provides_directional_derivatives,
                desc.directional_derivatives
            );
        }
    }
}

/// The 2.0 rows that are no 3.0 variable: the inner elements of arrays.
fn inner_rows(desc: &FmuDescriptor) -> usize {
    desc.variables
        .iter()
        .filter(|v| desc.arrays.inner_element(v.vr).is_some())
        .count()
}

#[test]
fn every_2_0_variable_is_there_with_its_value_reference_and_type() {
    for (desc, md2, md3) in models() {
        let id = desc.info.model_identifier;
        let vars = by_vr(&md3);
        let tv = desc.trailing_vrs();
        assert_eq!(
            vars.len(),
            md2.model_variables.variables.len() - inner_rows(&desc)
                + 1
                + desc.me.event_indicators.len(),
            "{id}: the 2.0 variables (an array once), time and the event indicators"
        );
        let v2_by_index = &md2.model_variables.variables;
        for sv in v2_by_index {
            let vr = sv.value_reference;
            // an array element k is element k of the array variable at the array's vr
            let (array, k) = match desc.arrays.inner_element(vr) {
                Some((a, k)) => (Some(a), k),
                None => (desc.arrays.array(vr), 0),
            };
            let at = array.map_or(vr, |a| a.vr);
            let v = vars
                .get(&at)
                .unwrap_or_else(|| panic!("{id}: {} missing", sv.name));
            assert_eq!(v.causality().is_some(), sv.causality.is_some());
            if desc.arrays.is_structural(vr) {
                check_structural(id, sv, v);
                continue;
            }
            assert_eq!(v.causality(), sv.causality.as_deref(), "{id}: {}", sv.name);
            match array {
                None => {
                    assert_eq!(v.name(), sv.name);
                    assert!(v.dimensions().is_empty(), "{id}: {} is a scalar", sv.name);
                    check_type_mapping(id, sv, v, v2_by_index, None);
                }
                Some(a) => {
                    assert_eq!(v.name(), a.name, "{id}: {} is in {}", sv.name, a.name);
                    assert!(!v.dimensions().is_empty(), "{id}: {} is an array", a.name);
                    let len = describe3::default_len(&desc, a).unwrap();
                    check_type_mapping(id, sv, v, v2_by_index, Some((k, len)));
                }
            }
        }
        // time and the event indicators, at TrailingVrs's value references
        let Variable::Float64(t) = vars[&tv.time] else {
            panic!("{id}: time is not Float64")
        };
        assert_eq!(t.name, TrailingVrs::TIME_NAME);
        assert_eq!(t.causality.as_deref(), Some("independent"));
        assert_eq!(t.variability.as_deref(), Some("continuous"));
        assert_eq!(t.description.as_deref(), Some(TIME_DESCRIPTION));
        assert_eq!((t.start.as_ref(), t.initial.as_ref()), (None, None));
        let independents = md3
            .model_variables
            .variables
            .iter()
            .filter(|v| v.causality() == Some("independent"))
            .count();
        assert_eq!(independents, 1, "{id}: exactly one independent variable");
        assert_eq!(tv.event_indicators as usize, desc.me.event_indicators.len());
        for (i, d) in desc.me.event_indicators.iter().enumerate() {
            let vr = tv.first_event_indicator + i as u32;
            assert_eq!(tv.event_indicator(vr), Some(i));
            let Variable::Float64(e) = vars[&vr] else {
                panic!("{id}: indicator {i} is not Float64")
            };
            assert_eq!(e.name, event_indicator_name(i));
            assert_eq!(e.description.as_deref(), Some(*d));
            assert_eq!(e.causality.as_deref(), Some("local"));
            assert_eq!(e.variability.as_deref(), Some("continuous"));
            assert_eq!(e.start, None);
        }
    }
}

/// A structural parameter: the 2.0 Integer row as a UInt64 structuralParameter, same name,
/// value reference, description, bounds and start.
fn check_structural(id: &str, sv: &ScalarVariable, v: &Variable) {
    let who = format!("{id}: {}", sv.name);
    let (Variable::UInt64(u), Some(i)) = (v, &sv.integer) else {
        panic!("{who}: a structural parameter is an Integer row and a UInt64")
    };
    assert_eq!(u.name, sv.name);
    assert_eq!(u.description, sv.description);
    assert_eq!(u.causality.as_deref(), Some(STRUCTURAL_PARAMETER), "{who}");
    assert_eq!(sv.causality.as_deref(), Some("parameter"), "{who}");
    assert_eq!((&u.variability, &u.initial), (&sv.variability, &sv.initial));
    let wide = |x: Option<i32>| x.map(|n| u64::try_from(n).unwrap());
    assert_eq!(
        (u.min, u.max, u.start),
        (wide(i.min), wide(i.max), wide(i.start)),
        "{who}"
    );
    assert!(u.start.unwrap() >= 1, "{who}");
    assert!(u.dimensions.is_empty());
}

/// Real -> Float64, Integer -> Int32, Boolean -> Boolean with the same attributes; a 2.0
/// `derivative` (1-based index) becomes the state's value reference. `element`: the row is
/// element k of an array of default size len (its start is the k-th of the array's start
/// list if k < len, none else; a derivative names the state array).
fn check_type_mapping(
    id: &str,
    sv: &ScalarVariable,
    v: &Variable,
    all2: &[ScalarVariable],
    element: Option<(u32, u64)>,
) {
    let who = format!("{id}: {}", sv.name);
    match (v, &sv.real, &sv.integer, &sv.boolean) {
        (Variable::Float64(f), Some(r), None, None) => {
            let start = match element {
                None => f.start.clone(),
                Some((k, len)) => f.start.as_ref().and_then(|list| {
                    let items: Vec<&str> = list.split(' ').collect();
                    assert_eq!(items.len() as u64, len, "{who}: start of each element");
                    items.get(k as usize).map(|x| x.to_string())
                }),
            };
            let start2 = match element {
                Some((k, len)) if u64::from(k) >= len => None,
                _ => r.start.clone(),
            };
            assert_eq!(
                (&f.unit, &f.display_unit, &f.min, &f.max, &f.nominal, &start),
                (
                    &r.unit,
                    &r.display_unit,
                    &r.min,
                    &r.max,
                    &r.nominal,
                    &start2
                ),
                "{who}"
            );
            assert_eq!((&f.variability, &f.initial), (&sv.variability, &sv.initial));
            let k = element.map_or(0, |(k, _)| k);
            let state_vr = r
                .derivative
                .map(|i| all2[i as usize - 1].value_reference - k);
            assert_eq!(f.derivative, state_vr, "{who}: derivative");
        }
        (Variable::Int32(n), None, Some(i), None) => {
            assert!(element.is_none(), "{who}: Float64 arrays only");
            assert_eq!((n.min, n.max, n.start), (i.min, i.max, i.start), "{who}");
            assert_eq!((&n.variability, &n.initial), (&sv.variability, &sv.initial));
        }
        (Variable::Boolean(b), None, None, Some(b2)) => {
            assert!(element.is_none(), "{who}: Float64 arrays only");
            assert_eq!(b.start, b2.start, "{who}");
            assert_eq!((&b.variability, &b.initial), (&sv.variability, &sv.initial));
        }
        _ => panic!("{who}: 2.0 type does not map to {}", v.type_name()),
    }
}

#[test]
fn model_structure_is_the_2_0_structure_by_value_reference() {
    for (desc, md2, md3) in models() {
        let id = desc.info.model_identifier;
        let vars2 = &md2.model_variables.variables;
        let vr_of_index = |i: u32| vars2[i as usize - 1].value_reference;
        let map = |deps: Option<&String>| {
            refs(deps.map(String::as_str))
                .map(|s| s.into_iter().map(vr_of_index).collect::<BTreeSet<_>>())
        };
        let ms2 = &md2.model_structure;
        let ms3 = &md3.model_structure;
        let kinds_match = |u: &Unknown| match (&u.dependencies, &u.dependencies_kind) {
            (None, None) => true,
            (Some(d), Some(k)) => {
                let k: Vec<_> = k.split_whitespace().collect();
                k.len() == d.split_whitespace().count() && k.iter().all(|x| *x == DEPENDENCY_KIND)
            }
            _ => false,
        };
        // FMI 3.0's knowns add the parameters and time to the 2.0 lists (inputs, states;
        // an element stands for its array)
        let owner = |r: u32| desc.arrays.inner_element(r).map_or(r, |(a, _)| a.vr);
        let of_causality = |c: &str| -> BTreeSet<u32> {
            md3.model_variables
                .variables
                .iter()
                .filter(|v| v.causality() == Some(c))
                .map(|v| v.value_reference())
                .collect()
        };
        let mut extra = of_causality("parameter");
        extra.extend(of_causality("independent"));
        assert_eq!(of_causality("independent").len(), 1);
        let inputs3 = of_causality("input");
        let states3: BTreeSet<u32> = desc.me.states.iter().map(|s| owner(s.state_vr)).collect();
        let full = |deps: Option<BTreeSet<u32>>| -> Option<BTreeSet<u32>> {
            let mut d: BTreeSet<u32> = match deps {
                Some(d) => d.into_iter().map(owner).collect(),
                None => inputs3.union(&states3).copied().collect(),
            };
            d.extend(&extra);
            Some(d)
        };
        // outputs: every output, in table order, with its dependencies
        let outputs2 = ms2.outputs.as_ref().map_or(&[][..], |u| &u.unknowns[..]);
        let expected: Vec<_> = outputs2
            .iter()
            .map(|u| (vr_of_index(u.index), full(map(u.dependencies.as_ref()))))
            .collect();
        let got: Vec<_> = ms3
            .outputs
            .iter()
            .map(|u| (u.value_reference, refs(u.dependencies.as_deref())))
            .collect();
        assert_eq!(got, expected, "{id}: outputs");
        let n_out = vars2
            .iter()
            .filter(|v| v.causality.as_deref() == Some("output"))
            .count();
        assert_eq!(ms3.outputs.len(), n_out);
        // state derivatives: in state order (the state vector's), an array derivative once
        // (at its element 0, the first in state order), 2.0 dependencies
        let is_var = |vr: &u32| desc.arrays.inner_element(*vr).is_none();
        let derivs: Vec<u32> = desc
            .me
            .states
            .iter()
            .map(|s| s.derivative_vr)
            .filter(is_var)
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
        let derivs2: HashMap<u32, Option<BTreeSet<u32>>> = ms2
            .derivatives
            .as_ref()
            .map_or(&[][..], |u| &u.unknowns[..])
            .iter()
            .map(|u| (vr_of_index(u.index), map(u.dependencies.as_ref())))
            .collect();
        assert_eq!(derivs2.len(), desc.me.states.len());
        let vars3 = by_vr(&md3);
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
                full(derivs2[&u.value_reference].clone()),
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
        // initial unknowns: the same set as 2.0, an array once
        let init2: BTreeSet<u32> = ms2
            .initial_unknowns
            .as_ref()
            .map_or(&[][..], |u| &u.unknowns[..])
            .iter()
            .map(|u| vr_of_index(u.index))
            .filter(is_var)
            .collect();
        let init3: BTreeSet<u32> = ms3
            .initial_unknowns
            .iter()
            .map(|u| u.value_reference)
            .collect();
        assert_eq!(init3, init2, "{id}: initial unknowns");
        // ... each depending on the inputs, the parameters and the start time
        let mut init_knowns = inputs3.clone();
        init_knowns.extend(&extra);
        for u in &ms3.initial_unknowns {
            assert_eq!(
                refs(u.dependencies.as_deref()).as_ref(),
                Some(&init_knowns),
                "{id}: initial unknown {}",
                u.value_reference
            );
        }
        assert_eq!(init3.len(), ms3.initial_unknowns.len(), "{id}: no repeats");
        // event indicators: every one, in order
        let tv = desc.trailing_vrs();
        let got: Vec<u32> = ms3
            .event_indicators
            .iter()
            .map(|u| u.value_reference)
            .collect();
        let want: Vec<u32> = (0..tv.event_indicators)
            .map(|i| tv.first_event_indicator + i)
            .collect();
        assert_eq!(got, want, "{id}: event indicators");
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

fn assert_rejected(desc: &FmuDescriptor, needles: &[&str]) {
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
