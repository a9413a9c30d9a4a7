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
//! Arrays (issue 13 item 3), from the descriptor's [`ArrayLayout`]: the structural
//! parameters (Integer rows in 2.0) are `<UInt64 causality="structuralParameter">` at the
//! same value reference; an array is one variable at the value reference of its element 0,
//! with that row's type and attributes, the array's name and description, one
//! `<Dimension start>` (fixed size) or one `<Dimension valueReference>` per structural
//! parameter, and as `start` the element start values of the default size. The rows of its
//! other elements are not 3.0 variables: they are left out of `<ModelVariables>` and of
//! `<ModelStructure>` (an array derivative is one `<ContinuousStateDerivative>`, standing
//! for as many states as the array has elements).

use crate::describe::{
    causality_str, default_experiment, ensure_valid, generation_tool, initial_str,
    is_structured_name, join_refs, log_categories, me_attributes, real_attr, scalar_variable,
    structure, to_xml, unit_definitions, used_units, validate as validate2, variability_str,
    XmlOptions, AUTHOR,
};
use crate::error::{Error, Result};
use crate::schema::ScalarVariable;
use crate::schema3::*;
use servo_model::arrays::{ArrayLayout, ArrayVar, Extent};
use servo_model::dyn_model::TrailingVrs;
use servo_model::fmus::FmuDescriptor;
use servo_model::variables::{effective_initial, Causality, Initial, Value, VarType, Variability};
use std::collections::{HashMap, HashSet};

pub const FMI_VERSION: &str = "3.0";

/// Unit and description of the `time` variable.
pub const TIME_UNIT: &str = "s";
pub const TIME_DESCRIPTION: &str = "Simulation time, the independent variable";

/// The causality of the structural parameters.
pub const STRUCTURAL_PARAMETER: &str = "structuralParameter";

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
    validate_arrays(desc, &mut p);
    p
}

/// What a row of the table is in the FMI 3.0 view.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Row<'a> {
    /// A scalar variable (as in 2.0).
    Scalar,
    /// A structural parameter (`<UInt64>`).
    Structural,
    /// Element 0 of an array: the array variable.
    Array(&'a ArrayVar),
    /// Element k > 0 of an array: not a variable.
    Inner(&'a ArrayVar, u32),
}

fn row_kind(layout: &ArrayLayout, vr: u32) -> Row<'_> {
    if let Some(a) = layout.array(vr) {
        Row::Array(a)
    } else if let Some((a, k)) = layout.inner_element(vr) {
        Row::Inner(a, k)
    } else if layout.is_structural(vr) {
        Row::Structural
    } else {
        Row::Scalar
    }
}

/// Whether the row at `vr` is a variable of the FMI 3.0 view (not an inner array element).
pub fn is_fmi3_variable(desc: &FmuDescriptor, vr: u32) -> bool {
    desc.arrays.inner_element(vr).is_none()
}

fn positions(desc: &FmuDescriptor) -> HashMap<u32, usize> {
    desc.variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.vr, i))
        .collect()
}

/// The number of elements of array `a` at the default configuration: its fixed size, or
/// the product of its structural parameters' start values (`None` where one has none).
pub fn default_len(desc: &FmuDescriptor, a: &ArrayVar) -> Option<u64> {
    match a.extent {
        Extent::Fixed(n) => Some(u64::from(n)),
        Extent::Structural(dims) => {
            let pos = positions(desc);
            dims.iter().try_fold(1u64, |p, d| {
                match pos.get(d).and_then(|&i| desc.variables[i].start) {
                    Some(Value::Integer(n)) if n >= 0 => Some(p.saturating_mul(n as u64)),
                    _ => None,
                }
            })
        }
    }
}

/// The `<Dimension>` children of array `a`.
fn dimensions(a: &ArrayVar) -> Vec<Dimension> {
    match a.extent {
        Extent::Fixed(n) => vec![Dimension {
            start: Some(u64::from(n)),
            value_reference: None,
        }],
        Extent::Structural(dims) => dims
            .iter()
            .map(|&d| Dimension {
                start: None,
                value_reference: Some(d),
            })
            .collect(),
    }
}

/// The FMI 3.0 rules for arrays and structural parameters (the model layer's unit test
/// checks the layout too; this catches a descriptor the writer cannot express).
fn validate_arrays(desc: &FmuDescriptor, p: &mut Vec<String>) {
    let pos = positions(desc);
    validate_structural_parameters(desc, &pos, p);
    validate_array_overlaps(&desc.arrays, p);
    let mut names = fmi3_scalar_names(desc);
    for a in &desc.arrays.arrays {
        let who = format!("array {:?}", a.name);
        validate_array_header(desc, a, &who, &mut names, p);
        validate_array_elements(desc, &pos, a, &who, p);
    }
    validate_array_states(desc, p);
}

/// Structural parameters: Integer parameters, start >= 1, UInt64-representable bounds,
/// not array elements themselves.
fn validate_structural_parameters(
    desc: &FmuDescriptor,
    pos: &HashMap<u32, usize>,
    p: &mut Vec<String>,
) {
    let layout = &desc.arrays;
    for &s in &layout.structural {
        let who = format!("structural parameter at valueReference {s}");
        let Some(&i) = pos.get(&s) else {
            p.push(format!("{who}: no such row"));
            continue;
        };
        let v = &desc.variables[i];
        let who = format!("structural parameter {:?}", v.meta.name);
        if v.var_type != VarType::Integer {
            p.push(format!("{who}: not an Integer row (it becomes a UInt64)"));
        }
        if v.meta.causality != Causality::Parameter
            || !matches!(
                v.meta.variability,
                Variability::Fixed | Variability::Tunable
            )
        {
            p.push(format!(
                "{who}: not a fixed or tunable parameter (FMI 3.0 structuralParameter)"
            ));
        }
        if !matches!(v.start, Some(Value::Integer(n)) if n >= 1) {
            p.push(format!("{who}: its start is not an Integer >= 1"));
        }
        if v.meta.min.is_some_and(|m| m < 0.0) || v.meta.max.is_some_and(|m| m < 0.0) {
            p.push(format!("{who}: min or max below 0 (a UInt64)"));
        }
        if layout.array(s).is_some() || layout.inner_element(s).is_some() {
            p.push(format!("{who}: it is an array element"));
        }
    }
}

/// The names of the FMI 3.0 variables that are not arrays: the scalar rows, the
/// structural parameters, `time` and the event indicators (an array name must be none of
/// them).
fn fmi3_scalar_names(desc: &FmuDescriptor) -> HashSet<String> {
    let layout = &desc.arrays;
    let mut names: HashSet<String> = desc
        .variables
        .iter()
        .filter(|v| matches!(row_kind(layout, v.vr), Row::Scalar | Row::Structural))
        .map(|v| v.meta.name.to_string())
        .collect();
    names.insert(TrailingVrs::TIME_NAME.into());
    names.extend((0..desc.me.event_indicators.len()).map(event_indicator_name));
    names
}

/// The value references of two neighbouring arrays (the layout is sorted) do not overlap.
fn validate_array_overlaps(layout: &ArrayLayout, p: &mut Vec<String>) {
    for w in layout.arrays.windows(2) {
        if w[0].vr.saturating_add(w[0].capacity) > w[1].vr {
            p.push(format!(
                "array {:?}: its elements overlap array {:?}",
                w[0].name, w[1].name
            ));
        }
    }
}

/// The array variable itself: a structured name unique among the 3.0 variables (added to
/// `names`), a description, a fixed size or structural dimensions, and a default size
/// within its capacity.
fn validate_array_header(
    desc: &FmuDescriptor,
    a: &ArrayVar,
    who: &str,
    names: &mut HashSet<String>,
    p: &mut Vec<String>,
) {
    let layout = &desc.arrays;
    if !is_structured_name(a.name) {
        p.push(format!("{who}: not a structured name"));
    }
    if !names.insert(a.name.to_string()) {
        p.push(format!("{who}: the name is another FMI 3.0 variable's"));
    }
    if a.description.trim().is_empty() || a.description.chars().any(|c| c.is_control()) {
        p.push(format!(
            "{who}: its description is empty or has a control character"
        ));
    }
    match a.extent {
        Extent::Fixed(n) if n == 0 || n > a.capacity => {
            p.push(format!(
                "{who}: fixed size {n} is not in 1..={}",
                a.capacity
            ));
        }
        Extent::Fixed(_) => {}
        Extent::Structural(dims) => {
            for d in dims {
                if !layout.is_structural(d) {
                    p.push(format!(
                        "{who}: Dimension valueReference {d} is not a structural parameter (FMI 3.0: a UInt64 constant or structural parameter)"
                    ));
                }
            }
        }
    }
    match default_len(desc, a) {
        Some(n) if (1..=u64::from(a.capacity)).contains(&n) => {}
        n => p.push(format!(
            "{who}: default size {n:?} is not in 1..={}",
            a.capacity
        )),
    }
}

/// The elements of array `a`: Float64 rows, one per element up to its capacity, all of
/// one type, unit, causality, variability, initial and range.
fn validate_array_elements(
    desc: &FmuDescriptor,
    pos: &HashMap<u32, usize>,
    a: &ArrayVar,
    who: &str,
    p: &mut Vec<String>,
) {
    let Some(&i0) = pos.get(&a.vr) else {
        p.push(format!("{who}: no row at its valueReference {}", a.vr));
        return;
    };
    let v0 = &desc.variables[i0];
    if v0.var_type != VarType::Real {
        p.push(format!(
            "{who}: elements of type {:?} (the writer writes Float64 arrays only)",
            v0.var_type
        ));
    }
    for k in 1..a.capacity {
        match pos.get(&(a.vr + k)) {
            None => p.push(format!("{who}: no row for element {k}")),
            Some(&i) if element_key(&desc.variables[i]) != element_key(v0) => p.push(format!(
                "{who}: element {k} ({:?}) differs from element 0 ({:?}) in type, unit, causality, variability, initial, range or having a start",
                desc.variables[i].meta.name, v0.meta.name
            )),
            Some(_) => {}
        }
    }
}

/// What the elements of one array must share.
type ElementKey = (
    VarType,
    Option<&'static str>,
    Option<&'static str>,
    Causality,
    Variability,
    Option<Initial>,
    Option<u64>,
    Option<u64>,
    bool,
);

fn element_key(v: &servo_model::fmus::VarDescription) -> ElementKey {
    let m = &v.meta;
    (
        v.var_type,
        m.unit,
        m.display_unit,
        m.causality,
        m.variability,
        effective_initial(m),
        m.min.map(f64::to_bits),
        m.max.map(f64::to_bits),
        v.start.is_some(),
    )
}

/// States and derivatives: both scalars, or the same element of arrays of one extent.
fn validate_array_states(desc: &FmuDescriptor, p: &mut Vec<String>) {
    let layout = &desc.arrays;
    let element = |r: Row<'_>| match r {
        Row::Array(a) => Some((a.extent, a.capacity, 0)),
        Row::Inner(a, i) => Some((a.extent, a.capacity, i)),
        _ => None,
    };
    for (k, s) in desc.me.states.iter().enumerate() {
        let sk = row_kind(layout, s.state_vr);
        let dk = row_kind(layout, s.derivative_vr);
        if element(sk) != element(dk) {
            p.push(format!(
                "state {k} (valueReference {}) and its derivative ({}) are not the same element of arrays of one size",
                s.state_vr, s.derivative_vr
            ));
        }
    }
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

/// The FMI 3.0 variable of the table row at `pos`: a scalar, a structural parameter, an
/// array (its element 0's row), or `None` for the other element rows of an array.
pub(crate) fn variable(desc: &FmuDescriptor, pos: usize) -> Result<Option<Variable>> {
    let v = &desc.variables[pos];
    match row_kind(&desc.arrays, v.vr) {
        Row::Scalar => scalar(desc, pos).map(Some),
        Row::Structural => structural_parameter(desc, pos).map(Some),
        Row::Array(a) => array(desc, pos, a).map(Some),
        Row::Inner(..) => Ok(None),
    }
}

/// A structural parameter: its Integer row as a `<UInt64 causality="structuralParameter">`.
fn structural_parameter(desc: &FmuDescriptor, pos: usize) -> Result<Variable> {
    let Variable::Int32(i) = scalar(desc, pos)? else {
        return Err(Error::Xml(format!(
            "structural parameter {:?} is not an Integer row",
            desc.variables[pos].meta.name
        )));
    };
    let unsigned = |x: Option<i32>| -> Result<Option<u64>> {
        x.map(|n| {
            u64::try_from(n)
                .map_err(|_| Error::Xml(format!("structural parameter {:?}: {n} < 0", i.name)))
        })
        .transpose()
    };
    Ok(Variable::UInt64(UInt64 {
        min: unsigned(i.min)?,
        max: unsigned(i.max)?,
        start: unsigned(i.start)?,
        name: i.name,
        value_reference: i.value_reference,
        description: i.description,
        causality: Some(STRUCTURAL_PARAMETER.into()),
        variability: i.variability,
        initial: i.initial,
        dimensions: Vec::new(),
    }))
}

/// An array: element 0's row under the array's name and description, its `<Dimension>`s,
/// and the start values of the elements of the default size (where the rows have one).
fn array(desc: &FmuDescriptor, pos: usize, a: &ArrayVar) -> Result<Variable> {
    let Variable::Float64(mut f) = scalar(desc, pos)? else {
        return Err(Error::Xml(format!(
            "array {:?}: the writer writes Float64 arrays only",
            a.name
        )));
    };
    f.name = a.name.into();
    f.description = Some(a.description.into());
    f.dimensions = dimensions(a);
    if f.start.is_some() {
        let len = default_len(desc, a)
            .ok_or_else(|| Error::Xml(format!("array {:?}: no default size", a.name)))?;
        let pos_of = positions(desc);
        let starts = (0..len)
            .map(|k| {
                let v = u32::try_from(k)
                    .ok()
                    .and_then(|k| pos_of.get(&(a.vr + k)))
                    .map(|&i| &desc.variables[i]);
                match v.and_then(|v| v.start) {
                    Some(Value::Real(x)) => real_attr(a.name, x),
                    _ => Err(Error::Xml(format!(
                        "array {:?}: element {k} has no Real start",
                        a.name
                    ))),
                }
            })
            .collect::<Result<Vec<_>>>()?;
        f.start = Some(starts.join(" "));
    }
    Ok(Variable::Float64(f))
}

/// The typed scalar variable of the table row at `pos`: the 2.0 `<ScalarVariable>`'s
/// attributes under the 3.0 element, `derivative` as the state's value reference.
fn scalar(desc: &FmuDescriptor, pos: usize) -> Result<Variable> {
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
            dimensions: Vec::new(),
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
            dimensions: Vec::new(),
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
            dimensions: Vec::new(),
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
/// indicators of the 2.0 structure ([`structure`]) by value reference, each with its
/// `dependencies` (importers such as CasADi read them and have no default for a missing
/// list). An array stands for its elements: an entry of an inner element row is dropped
/// (element 0's, the array's value reference, comes first and is listed once), so an array
/// derivative is one `<ContinuousStateDerivative>`, in state order, and a dependency on an
/// element is one on the array.
///
/// The knowns (FMI 3.0.2 section 2.4.8, `dependencies`): for `<Output>` and
/// `<ContinuousStateDerivative>` the inputs, the continuous states, the parameters and the
/// independent variable; for `<InitialUnknown>` the inputs, the variables with
/// initial = exact (the parameters) and the independent variable. The model layer states
/// the input and state dependencies exactly (those FMI 2.0 lists); it does not say which
/// parameters an unknown reads, so every unknown lists every parameter and time (the
/// built-in flow error, the reference and the constraints move with it): a listed known
/// may have a zero partial derivative, an unlisted one may not have a nonzero one, so the
/// lists are true. `dependencies` of event indicators are for debugging only and not
/// stated.
fn model_structure(desc: &FmuDescriptor) -> Result<ModelStructure> {
    let st = structure(desc)?;
    let vr = |pos: usize| desc.variables[pos].vr;
    let tv = desc.trailing_vrs();
    // the 3.0 variable a row belongs to (an inner element: its array)
    let owner = |r: u32| desc.arrays.inner_element(r).map_or(r, |(a, _)| a.vr);
    let of_causality = |c: Causality| -> Vec<u32> {
        desc.variables
            .iter()
            .filter(|v| v.meta.causality == c && !desc.arrays.is_structural(v.vr))
            .map(|v| owner(v.vr))
            .collect()
    };
    let parameters = of_causality(Causality::Parameter);
    let inputs = of_causality(Causality::Input);
    let states: Vec<u32> = desc.me.states.iter().map(|s| owner(s.state_vr)).collect();
    let mut every_known: Vec<u32> = inputs.clone();
    every_known.extend(&states);
    let listed = |vr_of: u32, deps: Option<Vec<u32>>| {
        let dependencies = deps.map(join_refs);
        let dependencies_kind = dependencies
            .as_deref()
            .map(|d| vec![DEPENDENCY_KIND; d.split_whitespace().count()].join(" "));
        Unknown {
            value_reference: vr_of,
            dependencies,
            dependencies_kind,
        }
    };
    // inputs and states of a 2.0 list (None: all of them), plus parameters and time
    let with_parameters = |deps: Option<&[usize]>, base: &[u32]| -> Vec<u32> {
        let mut d: Vec<u32> = match deps {
            Some(list) => list.iter().map(|&p| owner(vr(p))).collect(),
            None => base.to_vec(),
        };
        d.extend(&parameters);
        d.push(tv.time);
        d
    };
    // the 3.0 variables among `entries`, each once, in order
    let of_variables = |entries: &mut dyn Iterator<Item = (usize, Vec<u32>)>| -> Vec<Unknown> {
        let mut seen = HashSet::new();
        entries
            .map(|(pos, deps)| (vr(pos), deps))
            .filter(|(r, _)| is_fmi3_variable(desc, *r) && seen.insert(*r))
            .map(|(r, deps)| listed(r, Some(deps)))
            .collect()
    };
    Ok(ModelStructure {
        outputs: of_variables(
            &mut st
                .outputs
                .iter()
                .map(|(pos, deps)| (*pos, with_parameters(Some(deps), &every_known))),
        ),
        continuous_state_derivatives: of_variables(
            &mut st
                .derivatives
                .iter()
                .map(|(pos, deps)| (*pos, with_parameters(deps.as_deref(), &every_known))),
        ),
        // initialization: the inputs, the parameters and the start time
        initial_unknowns: of_variables(
            &mut st
                .initial_unknowns
                .iter()
                .map(|&pos| (pos, with_parameters(None, &inputs))),
        ),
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
        .filter_map(|i| variable(desc, i).transpose())
        .collect::<Result<Vec<_>>>()?;
    variables.extend(trailing_variables(desc));
    Ok(FmiModelDescription {
        fmi_version: FMI_VERSION.into(),
        model_name: info.model_name.into(),
        instantiation_token: desc.guid.clone(),
        description: Some(info.description.into()),
        author: Some(AUTHOR.into()),
        version: Some(servo_model::VERSION.into()),
        license: Some(servo_model::LICENSE.into()),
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
