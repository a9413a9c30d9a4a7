//! Serde structs for the subset of the FMI 3.0 `modelDescription.xml` schema
//! (fmi3ModelDescription.xsd and the files it includes) that the exporter writes: Model
//! Exchange and Co-Simulation, `Float64`, `Int32`, `UInt64` and `Boolean` variables, each
//! a scalar or an array (`<Dimension>` children). Field order is the XSD's element order;
//! attributes are `@`-prefixed fields.
//!
//! The elements FMI 3.0 kept from 2.0 unchanged (`UnitDefinitions`, `LogCategories`,
//! `DefaultExperiment`) are the 2.0 structs of [`crate::schema`].
//!
//! Arrays (issue 13 item 3): a variable's `<Dimension start|valueReference>` children are
//! its `dimensions` (none: a scalar); an array's `start` is the space-separated list of its
//! elements' start values (row-major). The structural parameters that size arrays are
//! `<UInt64 causality="structuralParameter">`.

use serde::{Deserialize, Serialize};

pub use crate::schema::{
    BaseUnit, Category, DefaultExperiment, DisplayUnit, LogCategories, Unit, UnitDefinitions,
};

/// `<fmiModelDescription>`, the root element.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// FMI 2.0's `guid`: the same string, checked by `fmi3Instantiate*`.
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    #[serde(rename = "@author", skip_serializing_if = "Option::is_none", default)]
    pub author: Option<String>,
    #[serde(rename = "@version", skip_serializing_if = "Option::is_none", default)]
    pub version: Option<String>,
    #[serde(rename = "@license", skip_serializing_if = "Option::is_none", default)]
    pub license: Option<String>,
    #[serde(
        rename = "@generationTool",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub generation_tool: Option<String>,
    #[serde(
        rename = "@generationDateAndTime",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub generation_date_and_time: Option<String>,
    #[serde(
        rename = "@variableNamingConvention",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variable_naming_convention: Option<String>,
    #[serde(
        rename = "ModelExchange",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub model_exchange: Option<ModelExchange>,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    #[serde(
        rename = "UnitDefinitions",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(
        rename = "LogCategories",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub log_categories: Option<LogCategories>,
    #[serde(
        rename = "DefaultExperiment",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `<ModelExchange>` (fmi3InterfaceType.xsd `fmi3ModelExchange`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    pub provides_adjoint_derivatives: bool,
    #[serde(rename = "@needsCompletedIntegratorStep")]
    pub needs_completed_integrator_step: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    pub provides_evaluate_discrete_states: bool,
}

/// `<CoSimulation>` (fmi3InterfaceType.xsd `fmi3CoSimulation`). FMI 3.0 has no
/// `canInterpolateInputs` (no `fmi3SetInputDerivatives`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    pub provides_adjoint_derivatives: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    pub provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    pub might_return_early_from_do_step: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    pub can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode")]
    pub has_event_mode: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    pub provides_evaluate_discrete_states: bool,
}

/// `<ModelVariables>`: typed elements in any order (the writer keeps the table's order,
/// then `time`, then the event indicators).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "$value", default)]
    pub variables: Vec<Variable>,
}

/// One variable: the element name is its type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Variable {
    Float64(Float64),
    Int32(Int32),
    UInt64(UInt64),
    Boolean(Boolean),
}

impl Variable {
    pub fn name(&self) -> &str {
        match self {
            Variable::Float64(v) => &v.name,
            Variable::Int32(v) => &v.name,
            Variable::UInt64(v) => &v.name,
            Variable::Boolean(v) => &v.name,
        }
    }
    pub fn value_reference(&self) -> u32 {
        match self {
            Variable::Float64(v) => v.value_reference,
            Variable::Int32(v) => v.value_reference,
            Variable::UInt64(v) => v.value_reference,
            Variable::Boolean(v) => v.value_reference,
        }
    }
    pub fn causality(&self) -> Option<&str> {
        match self {
            Variable::Float64(v) => v.causality.as_deref(),
            Variable::Int32(v) => v.causality.as_deref(),
            Variable::UInt64(v) => v.causality.as_deref(),
            Variable::Boolean(v) => v.causality.as_deref(),
        }
    }
    /// The `<Dimension>` children (empty: a scalar).
    pub fn dimensions(&self) -> &[Dimension] {
        match self {
            Variable::Float64(v) => &v.dimensions,
            Variable::Int32(v) => &v.dimensions,
            Variable::UInt64(v) => &v.dimensions,
            Variable::Boolean(v) => &v.dimensions,
        }
    }
    /// The element name (`Float64`, `Int32`, `UInt64`, `Boolean`).
    pub fn type_name(&self) -> &'static str {
        match self {
            Variable::Float64(_) => "Float64",
            Variable::Int32(_) => "Int32",
            Variable::UInt64(_) => "UInt64",
            Variable::Boolean(_) => "Boolean",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Float64 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    #[serde(
        rename = "@causality",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub causality: Option<String>,
    #[serde(
        rename = "@variability",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variability: Option<String>,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<String>,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
    pub unit: Option<String>,
    #[serde(
        rename = "@displayUnit",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub display_unit: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<String>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none", default)]
    pub nominal: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<String>,
    /// Value reference of the state this variable is the derivative of (FMI 2.0: its
    /// 1-based index).
    #[serde(
        rename = "@derivative",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub derivative: Option<u32>,
    /// `<Dimension>` children: empty for a scalar.
    #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty", default)]
    pub dimensions: Vec<Dimension>,
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Int32 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    #[serde(
        rename = "@causality",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub causality: Option<String>,
    #[serde(
        rename = "@variability",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variability: Option<String>,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<i32>,
    /// `<Dimension>` children: empty for a scalar.
    #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty", default)]
    pub dimensions: Vec<Dimension>,
}

/// `<UInt64>`: here only the structural parameters (`causality="structuralParameter"`),
/// which size the arrays.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct UInt64 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    #[serde(
        rename = "@causality",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub causality: Option<String>,
    #[serde(
        rename = "@variability",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variability: Option<String>,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<u64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<u64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<u64>,
    /// `<Dimension>` children: empty for a scalar.
    #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty", default)]
    pub dimensions: Vec<Dimension>,
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Boolean {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub description: Option<String>,
    #[serde(
        rename = "@causality",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub causality: Option<String>,
    #[serde(
        rename = "@variability",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub variability: Option<String>,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<bool>,
    /// `<Dimension>` children: empty for a scalar.
    #[serde(rename = "Dimension", skip_serializing_if = "Vec::is_empty", default)]
    pub dimensions: Vec<Dimension>,
}

/// `<Dimension start|valueReference>`: one extent of an array, either fixed (`start`) or
/// the current value of a structural parameter or constant (`valueReference`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Dimension {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<u64>,
    #[serde(
        rename = "@valueReference",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub value_reference: Option<u32>,
}

/// `<ModelStructure>`: each list in the XSD's order; every element is an [`Unknown`].
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Output", skip_serializing_if = "Vec::is_empty", default)]
    pub outputs: Vec<Unknown>,
    /// In state order: this order is the order of `fmi3GetContinuousStates` and friends.
    #[serde(
        rename = "ContinuousStateDerivative",
        skip_serializing_if = "Vec::is_empty",
        default
    )]
    pub continuous_state_derivatives: Vec<Unknown>,
    #[serde(
        rename = "InitialUnknown",
        skip_serializing_if = "Vec::is_empty",
        default
    )]
    pub initial_unknowns: Vec<Unknown>,
    /// In indicator order (`fmi3GetEventIndicators`).
    #[serde(
        rename = "EventIndicator",
        skip_serializing_if = "Vec::is_empty",
        default
    )]
    pub event_indicators: Vec<Unknown>,
}

/// `<Output|ContinuousStateDerivative|InitialUnknown|EventIndicator valueReference
/// dependencies dependenciesKind>`: `dependencies` lists value references; `Some("")`
/// means none, `None` means "depends on all knowns". `dependenciesKind` has one entry per
/// dependency and is present exactly when `dependencies` is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@dependencies",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies: Option<String>,
    #[serde(
        rename = "@dependenciesKind",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies_kind: Option<String>,
}
