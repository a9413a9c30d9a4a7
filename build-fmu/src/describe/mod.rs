//! Variable table -> `modelDescription.xml`: validation against the FMI 2.0 rules
//! (fmi2-checklist.md section 4-5), then the serde schema, then XML text.

use crate::error::{Error, Result};
use crate::schema::*;
use crate::units;
use servo_model::fmus::{FmuDescriptor, VarDescription};
use servo_model::model::Known;
use servo_model::variables::{
    effective_initial, Causality, Dependencies, Initial, Value, VarType, Variability,
};
use std::collections::{HashMap, HashSet};

/// The log categories declared in `<LogCategories>`: exactly those the FMI layer logs with.
pub use servo_model::model::LOG_CATEGORIES;

/// `author` of every FMU.
pub const AUTHOR: &str = "servo-fmu contributors";

/// Options that are not part of the model itself.
#[derive(Debug, Clone, Default)]
pub struct XmlOptions {
    /// `generationDateAndTime` (an `xs:dateTime`). `None` omits the attribute: that is how
    /// the committed golden files under `modelDescription/` are written, so that they
    /// change exactly when the interface does, not with every commit.
    pub generation_date_and_time: Option<String>,
}

/// Formats a Real for the XML: the shortest string that parses back to the same `f64`.
/// Plain decimal for magnitudes in [1e-3, 1e7), else exponent form (`1e-12`, `2.5e9`).
/// Non-finite values are an error (FMI has no portable spelling for them).
pub fn fmt_real(x: f64) -> std::result::Result<String, String> {
    if !x.is_finite() {
        return Err(format!("{x} is not a finite number"));
    }
    let a = x.abs();
    if a == 0.0 || (1e-3..1e7).contains(&a) {
        Ok(format!("{x}"))
    } else {
        Ok(format!("{x:e}"))
    }
}

pub(crate) fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub(crate) fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// Public names for the documentation generator.
pub fn causality_name(c: Causality) -> &'static str {
    causality_str(c)
}
pub fn variability_name(v: Variability) -> &'static str {
    variability_str(v)
}
pub fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

mod validate;
pub use validate::{is_c_identifier, is_structured_name, validate};

pub(crate) fn real_attr(who: &str, x: f64) -> Result<String> {
    fmt_real(x).map_err(|e| Error::Xml(format!("{who}: {e}")))
}

/// `<ModelExchange>`: the same binary and capabilities as Co-Simulation.
fn model_exchange(desc: &FmuDescriptor) -> ModelExchange {
    let model_identifier = desc.info.model_identifier;
    ModelExchange {
        model_identifier: model_identifier.to_string(),
        needs_execution_tool: false,
        completed_integrator_step_not_needed: true,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: desc.directional_derivatives,
    }
}

/// `<CoSimulation>`; the derivative capabilities from the model's metadata
/// (`Model::INPUT_DERIVATIVE_ORDER`, `Model::OUTPUT_DERIVATIVE_ORDER`).
fn co_simulation(desc: &FmuDescriptor) -> CoSimulation {
    CoSimulation {
        model_identifier: desc.info.model_identifier.to_string(),
        needs_execution_tool: false,
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: desc.input_derivative_order > 0,
        max_output_derivative_order: desc.output_derivative_order,
        can_run_asynchronuously: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: desc.directional_derivatives,
    }
}

/// The unit names the variable table uses.
pub(crate) fn used_units(desc: &FmuDescriptor) -> HashSet<&'static str> {
    desc.variables.iter().filter_map(|v| v.meta.unit).collect()
}

/// `<UnitDefinitions>` for the units in `used`, in unit-table order (the same element in
/// FMI 2.0 and 3.0).
pub(crate) fn unit_definitions(used: &HashSet<&str>) -> Result<Option<UnitDefinitions>> {
    let mut out = Vec::new();
    for def in units::UNITS.iter().filter(|u| used.contains(u.name)) {
        let base_unit = match def.base {
            None => None,
            Some(b) => {
                let nz = |e: i32| (e != 0).then_some(e);
                Some(BaseUnit {
                    kg: nz(b.kg),
                    m: nz(b.m),
                    s: nz(b.s),
                    a: nz(b.a),
                    k: nz(b.k),
                    mol: nz(b.mol),
                    cd: nz(b.cd),
                    rad: nz(b.rad),
                    factor: if def.factor != 1.0 {
                        Some(real_attr(def.name, def.factor)?)
                    } else {
                        None
                    },
                    offset: None,
                })
            }
        };
        let mut display_units = Vec::new();
        for d in def.display {
            display_units.push(DisplayUnit {
                name: d.name.to_string(),
                factor: if d.factor != 1.0 {
                    Some(real_attr(d.name, d.factor)?)
                } else {
                    None
                },
                offset: if d.offset != 0.0 {
                    Some(real_attr(d.name, d.offset)?)
                } else {
                    None
                },
            });
        }
        out.push(Unit {
            name: def.name.to_string(),
            base_unit,
            display_units,
        });
    }
    Ok((!out.is_empty()).then_some(UnitDefinitions { units: out }))
}

/// The ME attributes of the variable at 0-based position `pos`: its nominal (states) and
/// the 0-based ModelVariables position of the state it is the derivative of (derivatives).
/// Each FMI version refers to that state its own way (2.0: 1-based index, 3.0: value
/// reference).
pub(crate) fn me_attributes(desc: &FmuDescriptor, pos: usize) -> (Option<f64>, Option<usize>) {
    let vr = desc.variables[pos].vr;
    for s in &desc.me.states {
        if s.state_vr == vr {
            return (Some(s.nominal), None);
        }
        if s.derivative_vr == vr {
            let state = desc.variables.iter().position(|v| v.vr == s.state_vr);
            return (None, state);
        }
    }
    (None, None)
}

/// The FMI 2.0 `<ScalarVariable>` of the table row at `pos`; the FMI 3.0 writer maps it
/// to a typed variable (the attributes are the same, formatted the same way).
pub(crate) fn scalar_variable(desc: &FmuDescriptor, pos: usize) -> Result<ScalarVariable> {
    let v = &desc.variables[pos];
    let (nominal, derivative) = me_attributes(desc, pos);
    let derivative = derivative.map(|i| i as u32 + 1);
    let m = &v.meta;
    let initial = match m.causality {
        Causality::Input | Causality::Independent => None,
        _ => effective_initial(m).map(|i| initial_str(i).to_string()),
    };
    let (mut real, mut integer, mut boolean) = (None, None, None);
    match v.var_type {
        VarType::Real => {
            let start = match v.start {
                Some(Value::Real(x)) => Some(real_attr(m.name, x)?),
                _ => None,
            };
            real = Some(RealVar {
                unit: m.unit.map(str::to_string),
                display_unit: m.display_unit.map(str::to_string),
                min: m.min.map(|x| real_attr(m.name, x)).transpose()?,
                max: m.max.map(|x| real_attr(m.name, x)).transpose()?,
                nominal: nominal.map(|x| real_attr(m.name, x)).transpose()?,
                start,
                derivative,
            });
        }
        VarType::Integer => {
            integer = Some(IntegerVar {
                min: m.min.map(|x| x as i32),
                max: m.max.map(|x| x as i32),
                start: match v.start {
                    Some(Value::Integer(i)) => Some(i),
                    _ => None,
                },
            });
        }
        VarType::Boolean => {
            boolean = Some(BooleanVar {
                start: match v.start {
                    Some(Value::Boolean(b)) => Some(b),
                    _ => None,
                },
            });
        }
    }
    Ok(ScalarVariable {
        name: m.name.to_string(),
        value_reference: v.vr,
        description: Some(m.description.to_string()),
        causality: Some(causality_str(m.causality).to_string()),
        variability: Some(variability_str(m.variability).to_string()),
        initial,
        real,
        integer,
        boolean,
    })
}

/// A model's structure by 0-based ModelVariables position (of `desc.variables`): which
/// outputs, state derivatives and initial unknowns there are and what each depends on.
/// Each FMI version maps positions to its own references (2.0: 1-based index, 3.0: value
/// reference); the dependency information is the same.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Structure {
    /// Every output in table order, with the positions of the inputs and states it depends
    /// on (unsorted, may repeat).
    pub outputs: Vec<(usize, Vec<usize>)>,
    /// For state k (in state order, the order of the state vector): the position of its
    /// derivative variable and the positions of the states and inputs the derivative
    /// depends on (`None`: all knowns).
    pub derivatives: Vec<(usize, Option<Vec<usize>>)>,
    /// The unknowns of initialization mode, in table order: outputs and states or state
    /// derivatives with initial approx or calculated, calculated parameters. Their
    /// dependencies (which include parameters, which the table does not state) are not
    /// given: "depends on all knowns".
    pub initial_unknowns: Vec<usize>,
}

pub(crate) fn structure(desc: &FmuDescriptor) -> Result<Structure> {
    let pos_of: HashMap<&str, usize> = desc
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.meta.name, i))
        .collect();
    let pos_of_vr: HashMap<u32, usize> = desc
        .variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.vr, i))
        .collect();
    // ModelVariables position of ME state k
    let state_pos = |k: usize| -> Result<usize> {
        desc.me
            .states
            .get(k)
            .and_then(|s| pos_of_vr.get(&s.state_vr).copied())
            .ok_or_else(|| Error::Xml(format!("no ModelVariables entry for state {k}")))
    };
    let input_pos = |who: &str, n: &str| -> Result<usize> {
        pos_of
            .get(n)
            .copied()
            .ok_or_else(|| Error::Xml(format!("{who}: unknown dependency {n:?}")))
    };
    let me_states: HashSet<u32> = desc.me.states.iter().map(|s| s.state_vr).collect();
    let me_derivatives: HashSet<u32> = desc.me.states.iter().map(|s| s.derivative_vr).collect();
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    for (pos, v) in desc.variables.iter().enumerate() {
        let m = &v.meta;
        if m.causality == Causality::Output {
            let mut deps = Vec::new();
            if let Dependencies::On(names) = m.dependencies {
                for n in names {
                    deps.push(input_pos(m.name, n)?);
                }
            }
            // Model Exchange: the states the output depends on, and the inputs it follows
            if let Some((_, states, inputs)) = desc.me.outputs.iter().find(|o| o.0 == m.name) {
                for n in inputs.iter() {
                    deps.push(input_pos(m.name, n)?);
                }
                match states {
                    Some(list) => {
                        for &k in list {
                            deps.push(state_pos(k)?);
                        }
                    }
                    None => {
                        for k in 0..desc.me.states.len() {
                            deps.push(state_pos(k)?);
                        }
                    }
                }
            }
            outputs.push((pos, deps));
        }
        let calculated = matches!(
            effective_initial(m),
            Some(Initial::Approx) | Some(Initial::Calculated)
        );
        let in_initial = match m.causality {
            Causality::Output => calculated,
            Causality::CalculatedParameter => true,
            // Model Exchange: states and derivatives calculated at initialization
            _ => calculated && (me_states.contains(&v.vr) || me_derivatives.contains(&v.vr)),
        };
        if in_initial {
            initial_unknowns.push(pos);
        }
    }
    let mut derivatives = Vec::new();
    for (k, s) in desc.me.states.iter().enumerate() {
        let pos = pos_of_vr
            .get(&s.derivative_vr)
            .copied()
            .ok_or_else(|| Error::Xml(format!("no derivative variable for state {k}")))?;
        let deps = match &s.dependencies {
            None => None,
            Some(list) => Some(
                list.iter()
                    .map(|d| match d {
                        Known::State(j) => state_pos(*j),
                        Known::Input(n) => input_pos("derivative", n),
                    })
                    .collect::<Result<Vec<_>>>()?,
            ),
        };
        derivatives.push((pos, deps));
    }
    Ok(Structure {
        outputs,
        derivatives,
        initial_unknowns,
    })
}

/// A dependency list as the XML writes it: the references sorted, without repeats,
/// space-separated.
pub(crate) fn join_refs(mut refs: Vec<u32>) -> String {
    refs.sort_unstable();
    refs.dedup();
    refs.iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(" ")
}

/// FMI 2.0 `<ModelStructure>`: [`structure`] by 1-based ModelVariables index.
fn model_structure(desc: &FmuDescriptor) -> Result<ModelStructure> {
    let st = structure(desc)?;
    let index = |pos: usize| pos as u32 + 1;
    let indices = |list: &[usize]| join_refs(list.iter().map(|&p| index(p)).collect());
    let outputs: Vec<Unknown> = st
        .outputs
        .iter()
        .map(|(pos, deps)| Unknown {
            index: index(*pos),
            dependencies: Some(indices(deps)),
        })
        .collect();
    let mut derivatives: Vec<Unknown> = st
        .derivatives
        .iter()
        .map(|(pos, deps)| Unknown {
            index: index(*pos),
            dependencies: deps.as_deref().map(indices),
        })
        .collect();
    derivatives.sort_by_key(|u| u.index);
    let initial: Vec<Unknown> = st
        .initial_unknowns
        .iter()
        .map(|&pos| Unknown {
            index: index(pos),
            dependencies: None,
        })
        .collect();
    Ok(ModelStructure {
        outputs: (!outputs.is_empty()).then_some(Unknowns { unknowns: outputs }),
        derivatives: (!derivatives.is_empty()).then_some(Unknowns {
            unknowns: derivatives,
        }),
        initial_unknowns: (!initial.is_empty()).then_some(Unknowns { unknowns: initial }),
    })
}

/// `<LogCategories>`: [`LOG_CATEGORIES`] (the same element in FMI 2.0 and 3.0).
pub(crate) fn log_categories() -> LogCategories {
    LogCategories {
        categories: LOG_CATEGORIES
            .iter()
            .map(|(n, d)| Category {
                name: (*n).into(),
                description: Some((*d).into()),
            })
            .collect(),
    }
}

/// `<DefaultExperiment>` (the same element in FMI 2.0 and 3.0).
pub(crate) fn default_experiment(desc: &FmuDescriptor) -> Result<DefaultExperiment> {
    let de = &desc.info.default_experiment;
    let who = "DefaultExperiment";
    Ok(DefaultExperiment {
        start_time: Some(real_attr(who, de.start_time)?),
        stop_time: Some(real_attr(who, de.stop_time)?),
        tolerance: de.tolerance.map(|t| real_attr(who, t)).transpose()?,
        step_size: Some(real_attr(who, de.step_size)?),
    })
}

/// `generationTool` of every FMU.
pub(crate) fn generation_tool() -> String {
    format!("servo-fmu build-fmu {}", env!("CARGO_PKG_VERSION"))
}

/// `problems` (of a validation of `desc`) as the error that names them all, if any.
pub(crate) fn ensure_valid(desc: &FmuDescriptor, problems: Vec<String>) -> Result<()> {
    if problems.is_empty() {
        return Ok(());
    }
    Err(Error::Invalid {
        model: desc.info.model_identifier.to_string(),
        problems,
    })
}

/// Validates `desc` and builds its model description (no XML text yet).
pub fn model_description(desc: &FmuDescriptor, opts: &XmlOptions) -> Result<FmiModelDescription> {
    ensure_valid(desc, validate(desc))?;
    let info = &desc.info;
    Ok(FmiModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_name.into(),
        guid: desc.guid.clone(),
        description: Some(info.description.into()),
        author: Some(AUTHOR.into()),
        version: Some(servo_model::VERSION.into()),
        license: Some(servo_model::LICENSE.into()),
        generation_tool: Some(generation_tool()),
        generation_date_and_time: opts.generation_date_and_time.clone(),
        variable_naming_convention: Some("structured".into()),
        number_of_event_indicators: (!desc.me.states.is_empty())
            .then_some(desc.me.event_indicators.len() as u32),
        model_exchange: (!desc.me.states.is_empty()).then(|| model_exchange(desc)),
        co_simulation: co_simulation(desc),
        unit_definitions: unit_definitions(&used_units(desc))?,
        type_definitions: None,
        log_categories: Some(log_categories()),
        default_experiment: Some(default_experiment(desc)?),
        model_variables: ModelVariables {
            variables: (0..desc.variables.len())
                .map(|i| scalar_variable(desc, i))
                .collect::<Result<_>>()?,
        },
        model_structure: model_structure(desc)?,
    })
}

/// Serializes a model description: XML declaration, two-space indentation, all five XML
/// special characters escaped, trailing newline.
pub fn to_xml<T: serde::Serialize>(md: &T) -> Result<String> {
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))
        .map_err(|e| Error::Xml(e.to_string()))?;
    ser.indent(' ', 2);
    ser.set_quote_level(quick_xml::se::QuoteLevel::Full);
    serde::Serialize::serialize(md, ser).map_err(|e| Error::Xml(e.to_string()))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// Parses a `modelDescription.xml` written by [`to_xml`] (used by the tests and `--check`).
pub fn parse_xml(xml: &str) -> Result<FmiModelDescription> {
    parse(xml)
}

/// Parses XML into any of the schema structs (2.0 or 3.0).
pub(crate) fn parse<T: serde::de::DeserializeOwned>(xml: &str) -> Result<T> {
    quick_xml::de::from_str(xml).map_err(|e| Error::Xml(format!("parsing back: {e}")))
}

/// Validates `desc` and returns the text of its `modelDescription.xml`.
pub fn generate_xml(desc: &FmuDescriptor, opts: &XmlOptions) -> Result<String> {
    to_xml(&model_description(desc, opts)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_round_trip_and_read_well() {
        for (x, s) in [
            (0.0, "0"),
            (1.0, "1"),
            (-2.5, "-2.5"),
            (1e-12, "1e-12"),
            (2.5e-5, "2.5e-5"),
            (0.001, "0.001"),
            (1e-4, "1e-4"),
            (6e4, "60000"),
            (1e7, "1e7"),
            (7e8, "7e8"),
            (0.1 + 0.2, "0.30000000000000004"),
        ] {
            let t = fmt_real(x).unwrap();
            assert_eq!(t, s);
            assert_eq!(t.parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
        assert!(fmt_real(f64::INFINITY).is_err());
        assert!(fmt_real(f64::NAN).is_err());
    }

    #[test]
    fn structured_names() {
        for ok in [
            "x",
            "cylinder.A",
            "a_b.c1",
            "W[1]",
            "W[1,2].x",
            "der(x)",
            "der(a.b,2)",
        ] {
            assert!(is_structured_name(ok), "{ok}");
        }
        for bad in [
            "", "1x", "a..b", "a.", "a b", "W[]", "W[1", "der(x", "a-b", "x.'q'",
        ] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }

    #[test]
    fn c_identifiers() {
        assert!(is_c_identifier("HydraulicServo"));
        assert!(is_c_identifier("_a1"));
        assert!(!is_c_identifier("1a"));
        assert!(!is_c_identifier("a-b"));
        assert!(!is_c_identifier(""));
    }
}
