//! Variable table -> FMI 3.0 `modelDescription.xml`, from the same [`FmuDescriptor`] as
//! the 2.0 one ([`crate::describe`]): the same validation (plus the 3.0 rules below), the
//! same units, start values, attributes and dependency information, mapped to the 3.0
//! form:
//!
//! - `instantiationToken` is the 2.0 `guid` string;
//! - every table row keeps its name and value reference; Real -> `<Float64>`, Integer ->
//!   `<Int32>`, Boolean -> `<Boolean>`; `derivative` names the state's value reference
//!   (2.0: its 1-based index);
//! - after the rows, at the value references of [`TrailingVrs`], the variables 3.0 lists
//!   and 2.0 does not: `time` (the independent variable) and one `<Float64>` per event
//!   indicator;
//! - `<ModelStructure>` refers to value references (2.0: indices); the state derivatives
//!   in state order, which is the order of the state vector.
//!
//! Scalars only. Arrays (issue 13 item 3) need the table to say which rows form an array
//! and which structural parameter sizes it; [`variable`] is where a `<Dimension>` would be
//! added (see [`crate::schema3`]).

use crate::describe::{
    causality_str, default_experiment, ensure_valid, generation_tool, initial_str,
    is_structured_name, join_refs, log_categories, me_attributes, scalar_variable, structure,
    to_xml, unit_definitions, used_units, validate as validate2, variability_str, XmlOptions,
    AUTHOR,
};
use crate::error::{Error, Result};
use crate::schema::ScalarVariable;
use crate::schema3::*;
use servo_fmu::dyn_model::TrailingVrs;
use servo_fmu::fmus::FmuDescriptor;
use servo_fmu::variables::{Causality, Initial, Variability};
use std::collections::HashMap;

pub const FMI_VERSION: &str = "3.0";

/// Unit and description of the `time` variable.
pub const TIME_UNIT: &str = "s";
pub const TIME_DESCRIPTION: &str = "Simulation time, the independent variable";

/// The `dependenciesKind` of every listed dependency: the table says which knowns an
/// unknown depends on, not how, so "no particular structure".
pub const DEPENDENCY_KIND: &str = "dependent";

/// The variable name of event indicator i (0-based), from the model layer
/// ([`TrailingVrs::event_indicator_name`]: `eventIndicator[<i + 1>]`).
pub fn event_indicator_name(i: usize) -> String {
    TrailingVrs::event_indicator_name(i)
}

/// All problems of one model for FMI 3.0, in table order: those of the 2.0 rules (the
/// table is the same) and the 3.0 ones. Empty = valid.
pub fn validate(desc: &FmuDescriptor) -> Vec<String> {
    let mut p = validate2(desc);
    let tv = desc.trailing_vrs();
    // FMI 3.0 has one value-reference space for all types (2.0: one per type)
    let mut seen: HashMap<u32, &str> = HashMap::new();
    for v in &desc.variables {
        let who = format!("variable {:?}", v.meta.name);
        if let Some(other) = seen.insert(v.vr, v.meta.name) {
            p.push(format!(
                "{who}: valueReference {} is also {other:?}'s (FMI 3.0 value references are \
                 unique across types)",
                v.vr
            ));
        }
        if v.vr == tv.time || tv.event_indicator(v.vr).is_some() {
            p.push(format!(
                "{who}: valueReference {} is TrailingVrs's (time or an event indicator)",
                v.vr
            ));
        }
        if v.meta.name == TrailingVrs::TIME_NAME
            || (0..desc.me.event_indicators.len()).any(|i| event_indicator_name(i) == v.meta.name)
        {
            p.push(format!(
                "{who}: the name is the FMI 3.0 writer's (time or an event indicator)"
            ));
        }
        if v.meta.causality == Causality::Independent {
            p.push(format!(
                "{who}: FMI 3.0 adds `time` as the independent variable; a table row cannot \
                 be one too"
            ));
        }
    }
    for (i, d) in desc.me.event_indicators.iter().enumerate() {
        let name = event_indicator_name(i);
        if !is_structured_name(&name) {
            p.push(format!(
                "event indicator {i}: {name:?} is not a structured name"
            ));
        }
        if d.trim().is_empty() || d.chars().any(|c| c.is_control()) {
            p.push(format!(
                "event indicator {i}: its description is empty or has a control character"
            ));
        }
    }
    p
}

/// `<ModelExchange>`: the capabilities of the 2.0 element, in 3.0 terms.
fn model_exchange(desc: &FmuDescriptor) -> ModelExchange {
    ModelExchange {
        model_identifier: desc.info.model_identifier.to_string(),
        needs_execution_tool: false,
        can_be_instantiated_only_once_per_process: false,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivatives: desc.directional_derivatives,
        provides_adjoint_derivatives: desc.directional_derivatives,
        needs_completed_integrator_step: false,
        provides_evaluate_discrete_states: false,
    }
}

/// `<CoSimulation>`: the 2.0 capabilities (without `canInterpolateInputs`, which 3.0 does
/// not have) plus event mode and early return.
fn co_simulation(desc: &FmuDescriptor) -> CoSimulation {
    CoSimulation {
        model_identifier: desc.info.model_identifier.to_string(),
        needs_execution_tool: false,
        can_be_instantiated_only_once_per_process: false,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivatives: desc.directional_derivatives,
        provides_adjoint_derivatives: desc.directional_derivatives,
        can_handle_variable_communication_step_size: true,
        max_output_derivative_order: desc.output_derivative_order,
        provides_intermediate_update: false,
        might_return_early_from_do_step: true,
        can_return_early_after_intermediate_update: false,
        has_event_mode: true,
        provides_evaluate_discrete_states: false,
    }
}

/// The typed variable of the table row at `pos`: the 2.0 `<ScalarVariable>`'s attributes
/// under the 3.0 element, `derivative` as the state's value reference. (An array row
/// would get its `<Dimension>` here.)
pub(crate) fn variable(desc: &FmuDescriptor, pos: usize) -> Result<Variable> {
    let ScalarVariable {
        name,
        value_reference,
        description,
        causality,
        variability,
        initial,
        real,
        integer,
        boolean,
    } = scalar_variable(desc, pos)?;
    if let Some(r) = real {
        let derivative = me_attributes(desc, pos).1.map(|s| desc.variables[s].vr);
        return Ok(Variable::Float64(Float64 {
            name,
            value_reference,
            description,
            causality,
            variability,
            initial,
            unit: r.unit,
            display_unit: r.display_unit,
            min: r.min,
            max: r.max,
            nominal: r.nominal,
            start: r.start,
            derivative,
        }));
    }
    if let Some(i) = integer {
        return Ok(Variable::Int32(Int32 {
            name,
            value_reference,
            description,
            causality,
            variability,
            initial,
            min: i.min,
            max: i.max,
            start: i.start,
        }));
    }
    match boolean {
        Some(b) => Ok(Variable::Boolean(Boolean {
            name,
            value_reference,
            description,
            causality,
            variability,
            initial,
            start: b.start,
        })),
        None => Err(Error::Xml(format!("variable {name:?} has no type"))),
    }
}

/// `time` and the event indicators, at the value references of [`TrailingVrs`].
fn trailing_variables(desc: &FmuDescriptor) -> Vec<Variable> {
    let tv = desc.trailing_vrs();
    let mut out = vec![Variable::Float64(Float64 {
        name: TrailingVrs::TIME_NAME.into(),
        value_reference: tv.time,
        description: Some(TIME_DESCRIPTION.into()),
        causality: Some(causality_str(Causality::Independent).into()),
        variability: Some(variability_str(Variability::Continuous).into()),
        unit: Some(TIME_UNIT.into()),
        ..Float64::default()
    })];
    for (i, d) in desc.me.event_indicators.iter().enumerate() {
        out.push(Variable::Float64(Float64 {
            name: event_indicator_name(i),
            value_reference: tv.first_event_indicator + i as u32,
            description: Some((*d).into()),
            causality: Some(causality_str(Causality::Local).into()),
            variability: Some(variability_str(Variability::Continuous).into()),
            initial: Some(initial_str(Initial::Calculated).into()),
            ..Float64::default()
        }));
    }
    out
}

/// `<ModelStructure>`: the outputs, state derivatives, initial unknowns and event
/// indicators of the 2.0 structure ([`structure`]) by value reference, without
/// `dependencies`.
///
/// FMI 3.0 counts parameters and the independent variable among the knowns of outputs and
/// state derivatives (section 2.4.8: a known that is not listed has a partial derivative
/// identically zero), and the models' outputs and derivatives depend on parameters (`a` on
/// `load.m`) and on time (the built-in flow error). The model layer states only the input
/// and state dependencies (all FMI 2.0 needs), so listing those would claim zeros that are
/// not; no `dependencies` attribute means "depends on every known", which is true. (The
/// FMI 2.0 XML keeps its lists: its knowns are inputs and states.)
fn model_structure(desc: &FmuDescriptor) -> Result<ModelStructure> {
    let st = structure(desc)?;
    let vr = |pos: usize| desc.variables[pos].vr;
    let listed = |vr_of: u32, deps: Option<&[usize]>| {
        let dependencies = deps.map(|list| join_refs(list.iter().map(|&p| vr(p)).collect()));
        let dependencies_kind = dependencies
            .as_deref()
            .map(|d| vec![DEPENDENCY_KIND; d.split_whitespace().count()].join(" "));
        Unknown {
            value_reference: vr_of,
            dependencies,
            dependencies_kind,
        }
    };
    let tv = desc.trailing_vrs();
    Ok(ModelStructure {
        outputs: st
            .outputs
            .iter()
            .map(|(pos, _)| listed(vr(*pos), None))
            .collect(),
        continuous_state_derivatives: st
            .derivatives
            .iter()
            .map(|(pos, _)| listed(vr(*pos), None))
            .collect(),
        initial_unknowns: st
            .initial_unknowns
            .iter()
            .map(|&pos| listed(vr(pos), None))
            .collect(),
        // their dependencies are for debugging only (FMI 3.0 section 2.4.8): not stated
        event_indicators: (0..tv.event_indicators)
            .map(|i| listed(tv.first_event_indicator + i, None))
            .collect(),
    })
}

/// Validates `desc` and builds its FMI 3.0 model description (no XML text yet).
pub fn model_description(desc: &FmuDescriptor, opts: &XmlOptions) -> Result<FmiModelDescription> {
    ensure_valid(desc, validate(desc))?;
    let info = &desc.info;
    let mut units = used_units(desc);
    units.insert(TIME_UNIT);
    let mut variables = (0..desc.variables.len())
        .map(|i| variable(desc, i))
        .collect::<Result<Vec<_>>>()?;
    variables.extend(trailing_variables(desc));
    Ok(FmiModelDescription {
        fmi_version: FMI_VERSION.into(),
        model_name: info.model_name.into(),
        instantiation_token: desc.guid.clone(),
        description: Some(info.description.into()),
        author: Some(AUTHOR.into()),
        version: Some(servo_fmu::VERSION.into()),
        license: Some(servo_fmu::LICENSE.into()),
        generation_tool: Some(generation_tool()),
        generation_date_and_time: opts.generation_date_and_time.clone(),
        variable_naming_convention: Some("structured".into()),
        // as in 2.0: Model Exchange where the model has continuous states
        model_exchange: (!desc.me.states.is_empty()).then(|| model_exchange(desc)),
        co_simulation: co_simulation(desc),
        unit_definitions: unit_definitions(&units)?,
        log_categories: Some(log_categories()),
        default_experiment: Some(default_experiment(desc)?),
        model_variables: ModelVariables { variables },
        model_structure: model_structure(desc)?,
    })
}

/// Validates `desc` and returns the text of its FMI 3.0 `modelDescription.xml`.
pub fn generate_xml(desc: &FmuDescriptor, opts: &XmlOptions) -> Result<String> {
    to_xml(&model_description(desc, opts)?)
}

/// Parses a `modelDescription.xml` written by [`generate_xml`].
pub fn parse_xml(xml: &str) -> Result<FmiModelDescription> {
    crate::describe::parse(xml)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn event_indicator_names_are_structured_and_distinct() {
        let names: Vec<_> = (0..12).map(event_indicator_name).collect();
        assert_eq!(names[0], "eventIndicator[1]");
        assert_eq!(names[11], "eventIndicator[12]");
        for n in &names {
            assert!(is_structured_name(n), "{n}");
        }
        let mut sorted = names.clone();
        sorted.dedup();
        assert_eq!(sorted.len(), names.len());
    }
}
