//! The committed FMI 3.0 descriptions, the root and interfaces, every FMI 2.0 variable with its value reference and type.

use super::*;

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
