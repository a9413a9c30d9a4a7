//! The FMI 3.0 model descriptions: the committed `modelDescription/fmi3/*.xml` are what the
//! writer produces; each is the 2.0 description of the same model in 3.0 form (same
//! variables, value references and dependencies, checked against the parsed 2.0 XML), plus
//! `time` and the event indicators at the value references of `TrailingVrs`; the toy's
//! header, flags and rejections.

mod common;

use build_fmu::describe::{self, XmlOptions};
use build_fmu::describe3::{
    event_indicator_name, generate_xml, parse_xml, validate, DEPENDENCY_KIND, TIME_DESCRIPTION,
};
use build_fmu::schema::ScalarVariable;
use build_fmu::schema3::{FmiModelDescription, Unknown, Variable};
use build_fmu::{
    committed_xml3_dir, describe_entry, golden_xml, golden_xml3, packaged_xml3, Error,
};
use common::{idx, toy, toy3};
use servo_fmu::dyn_model::TrailingVrs;
use servo_fmu::fmus::{FmuDescriptor, MODELS};
use servo_fmu::variables::Causality;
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

#[test]
fn every_2_0_variable_is_there_with_its_value_reference_and_type() {
    for (desc, md2, md3) in models() {
        let id = desc.info.model_identifier;
        let vars = by_vr(&md3);
        let tv = desc.trailing_vrs();
        assert_eq!(
            vars.len(),
            md2.model_variables.variables.len() + 1 + desc.me.event_indicators.len(),
            "{id}: the 2.0 variables, time and the event indicators"
        );
        let v2_by_index = &md2.model_variables.variables;
        for sv in v2_by_index {
            let v = vars
                .get(&sv.value_reference)
                .unwrap_or_else(|| panic!("{id}: {} missing", sv.name));
            assert_eq!(v.name(), sv.name);
            assert_eq!(v.causality(), sv.causality.as_deref());
            check_type_mapping(id, sv, v, v2_by_index);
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

/// Real -> Float64, Integer -> Int32, Boolean -> Boolean with the same attributes; a 2.0
/// `derivative` (1-based index) becomes the state's value reference.
fn check_type_mapping(id: &str, sv: &ScalarVariable, v: &Variable, all2: &[ScalarVariable]) {
    let who = format!("{id}: {}", sv.name);
    match (v, &sv.real, &sv.integer, &sv.boolean) {
        (Variable::Float64(f), Some(r), None, None) => {
            assert_eq!(
                (
                    &f.unit,
                    &f.display_unit,
                    &f.min,
                    &f.max,
                    &f.nominal,
                    &f.start
                ),
                (
                    &r.unit,
                    &r.display_unit,
                    &r.min,
                    &r.max,
                    &r.nominal,
                    &r.start
                ),
                "{who}"
            );
            assert_eq!((&f.variability, &f.initial), (&sv.variability, &sv.initial));
            let state_vr = r.derivative.map(|i| all2[i as usize - 1].value_reference);
            assert_eq!(f.derivative, state_vr, "{who}: derivative");
        }
        (Variable::Int32(n), None, Some(i), None) => {
            assert_eq!((n.min, n.max, n.start), (i.min, i.max, i.start), "{who}");
            assert_eq!((&n.variability, &n.initial), (&sv.variability, &sv.initial));
        }
        (Variable::Boolean(b), None, None, Some(b2)) => {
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
        // outputs: every output, in table order, without dependency lists (FMI 3.0's knowns
        // include parameters and time, which the model layer's lists do not cover)
        let outputs2 = ms2.outputs.as_ref().map_or(&[][..], |u| &u.unknowns[..]);
        let expected: Vec<_> = outputs2
            .iter()
            .map(|u| (vr_of_index(u.index), None))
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
        // state derivatives: in state order (the state vector's), 2.0 dependencies
        let derivs: Vec<u32> = desc.me.states.iter().map(|s| s.derivative_vr).collect();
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
        assert_eq!(derivs2.len(), derivs.len());
        let vars3 = by_vr(&md3);
        for (k, u) in ms3.continuous_state_derivatives.iter().enumerate() {
            assert!(
                derivs2.contains_key(&u.value_reference),
                "{id}: derivative {k}"
            );
            assert_eq!(
                refs(u.dependencies.as_deref()),
                None,
                "{id}: derivative {k}"
            );
            assert!(kinds_match(u));
            // its derivative attribute points at state k
            let Variable::Float64(d) = vars3[&u.value_reference] else {
                panic!("{id}: derivative {k} is not Float64")
            };
            assert_eq!(d.derivative, Some(desc.me.states[k].state_vr));
        }
        // initial unknowns: the same set as 2.0
        let init2: BTreeSet<u32> = ms2
            .initial_unknowns
            .as_ref()
            .map_or(&[][..], |u| &u.unknowns[..])
            .iter()
            .map(|u| vr_of_index(u.index))
            .collect();
        let init3: BTreeSet<u32> = ms3
            .initial_unknowns
            .iter()
            .map(|u| u.value_reference)
            .collect();
        assert_eq!(init3, init2, "{id}: initial unknowns");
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
                    matches!(known, Some("input") | Some("local")),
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
