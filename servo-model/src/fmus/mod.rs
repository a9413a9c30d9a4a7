//! The four FMU models of fmus.md. Each wraps the core into a [`Model`] with one variable
//! table. Nothing here knows FMI's C ABI.

use crate::dyn_model::DynModel;
use crate::model::{Known, MeKind, Model, ModelExchange, ModelInfo};
use crate::variables::{interface_guid, Value, VarMeta, VarType};
use std::fmt;
use std::sync::OnceLock;

/// A type-erased description of one FMU model, for the exporter and the tests.
#[derive(Debug, Clone)]
pub struct FmuDescriptor {
    pub info: ModelInfo,
    pub guid: String,
    pub variables: Vec<VarDescription>,
    /// The Model Exchange interface: states, derivatives, event indicators.
    pub me: MeDescription,
    /// [`Model::INPUT_DERIVATIVE_ORDER`] (`canInterpolateInputs` when > 0) and
    /// [`Model::OUTPUT_DERIVATIVE_ORDER`] (`maxOutputDerivativeOrder`).
    pub input_derivative_order: u32,
    pub output_derivative_order: u32,
    /// [`crate::model::ModelExchange::DIRECTIONAL_DERIVATIVES`]
    /// (`providesDirectionalDerivative` of both interfaces).
    pub directional_derivatives: bool,
    /// The array view of the rows and the structural parameters (FMI 3.0;
    /// [`crate::arrays`]). Value references are those of `variables`.
    pub arrays: crate::arrays::ArrayLayout,
}

impl FmuDescriptor {
    /// The value references of the independent variable and the event indicators, after
    /// every variable (FMI 3.0 lists them as variables).
    pub fn trailing_vrs(&self) -> crate::dyn_model::TrailingVrs {
        crate::dyn_model::TrailingVrs::of(self.variables.len(), self.me.event_indicators.len())
    }
}

/// The Model Exchange part of a model's description.
#[derive(Debug, Clone, Default)]
pub struct MeDescription {
    /// For state k (0-based): the value references of the state and of its derivative
    /// variable, the nominal value, and the derivative's direct dependencies (`None`: on
    /// every state and input).
    pub states: Vec<MeStateDescription>,
    /// What each event indicator is.
    pub event_indicators: Vec<&'static str>,
    /// For each output (by name): the states it depends on (`None`: all) and the inputs
    /// it follows in Model Exchange beyond those its row declares.
    pub outputs: Vec<MeOutputDependencies>,
}

/// An output's Model Exchange dependencies: its name, the states it reads (`None`: all),
/// the inputs it follows in Model Exchange beyond those its row declares.
pub type MeOutputDependencies = (&'static str, Option<Vec<usize>>, &'static [&'static str]);

/// One continuous state, as the XML sees it.
#[derive(Debug, Clone)]
pub struct MeStateDescription {
    pub state_vr: u32,
    pub derivative_vr: u32,
    pub nominal: f64,
    pub dependencies: Option<Vec<Known>>,
}

/// One variable as the XML sees it.
#[derive(Debug, Clone)]
pub struct VarDescription {
    pub vr: u32,
    pub meta: VarMeta,
    pub var_type: VarType,
    /// The start value (from `M::default()`), present iff FMI 2.0 requires one.
    pub start: Option<Value>,
}

/// The GUID of model `M` (derived from its interface; see [`interface_guid`]): the
/// variable table, then the Model Exchange rows (names, value references, kinds).
pub fn guid<M: Model + ModelExchange>() -> String {
    let me = M::me_variables();
    if me.is_empty() {
        return interface_guid(M::INFO.model_identifier, M::variables());
    }
    let mut id = String::from(M::INFO.model_identifier);
    let base = M::variables().len();
    for (k, v) in me.iter().enumerate() {
        use std::fmt::Write;
        let kind = match v.kind {
            MeKind::State { index, .. } => format!("s{index}"),
            MeKind::Derivative { index } => format!("d{index}"),
        };
        let _ = write!(id, "|{}:{}:{kind}", v.meta.name, base + k);
    }
    let _ = write_counts(&mut id, M::STATES, M::EVENT_INDICATORS);
    interface_guid(&id, M::variables())
}

fn write_counts(s: &mut String, states: usize, indicators: usize) -> std::fmt::Result {
    use std::fmt::Write;
    write!(s, "|states={states}|indicators={indicators}")
}

/// Describes model `M` from its variable table, its ME rows and its default instance.
pub fn describe<M: Model + ModelExchange>() -> FmuDescriptor {
    let model = M::default();
    let mut variables: Vec<VarDescription> = M::variables()
        .iter()
        .enumerate()
        .map(|(vr, v)| VarDescription {
            vr: vr as u32,
            meta: v.meta,
            var_type: v.access.var_type(),
            start: v.has_start().then(|| v.value(&model)),
        })
        .collect();
    let base = variables.len() as u32;
    let mut states = Vec::with_capacity(M::STATES);
    let me_rows = M::me_variables();
    for (k, v) in me_rows.iter().enumerate() {
        variables.push(VarDescription {
            vr: base + k as u32,
            meta: v.meta,
            var_type: VarType::Real,
            start: None,
        });
        if let MeKind::State { index, nominal } = v.kind {
            let derivative_vr = me_rows
                .iter()
                .position(|d| d.kind == MeKind::Derivative { index })
                .map_or(u32::MAX, |p| base + p as u32);
            states.push((
                index,
                MeStateDescription {
                    state_vr: base + k as u32,
                    derivative_vr,
                    nominal,
                    dependencies: M::me_derivative_dependencies(index),
                },
            ));
        }
    }
    states.sort_by_key(|(i, _)| *i);
    FmuDescriptor {
        info: M::INFO,
        guid: guid::<M>(),
        variables,
        input_derivative_order: M::INPUT_DERIVATIVE_ORDER,
        output_derivative_order: M::OUTPUT_DERIVATIVE_ORDER,
        directional_derivatives: M::DIRECTIONAL_DERIVATIVES,
        arrays: M::arrays().clone(),
        me: MeDescription {
            states: states.into_iter().map(|(_, s)| s).collect(),
            event_indicators: (0..M::EVENT_INDICATORS)
                .map(M::me_event_indicator_description)
                .collect(),
            outputs: if M::STATES == 0 {
                Vec::new()
            } else {
                M::variables()
                    .iter()
                    .filter(|v| v.meta.causality == crate::variables::Causality::Output)
                    .map(|v| {
                        let (s, i) = M::me_output_dependencies(v.meta.name);
                        (v.meta.name, s, i)
                    })
                    .collect()
            },
        },
    }
}

/// One entry of the model registry: how to describe and how to create a model. Its GUID
/// is computed on first use and stored (a registry lives in a `static`).
pub struct ModelEntry {
    pub model_identifier: &'static str,
    guid: OnceLock<String>,
    compute_guid: fn() -> String,
    pub describe: fn() -> FmuDescriptor,
    pub create: fn() -> Box<dyn DynModel>,
}

impl ModelEntry {
    /// The model's GUID (computed once per entry).
    pub fn guid(&self) -> &str {
        self.guid.get_or_init(self.compute_guid)
    }
}

impl fmt::Debug for ModelEntry {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ModelEntry")
            .field("model_identifier", &self.model_identifier)
            .finish_non_exhaustive()
    }
}

/// The registry entry of model `M`.
pub const fn entry<M: Model + ModelExchange>() -> ModelEntry {
    ModelEntry {
        model_identifier: M::INFO.model_identifier,
        guid: OnceLock::new(),
        compute_guid: guid::<M>,
        describe: describe::<M>,
        create: || Box::new(M::default()),
    }
}

static REGISTRY: [ModelEntry; 4] = [
    entry::<HydraulicServo>(),
    entry::<TvblfController>(),
    entry::<ServoLoop>(),
    entry::<PaperExample>(),
];

/// The one list of FMU models in this library (fmus.md). `fmi2Instantiate` looks models up
/// here by GUID; `build-fmu` packages each of them.
pub static MODELS: &[ModelEntry] = &REGISTRY;

/// The entry of `registry` whose GUID is `guid`.
pub fn find_in<'a>(registry: &'a [ModelEntry], guid: &str) -> Option<&'a ModelEntry> {
    registry.iter().find(|e| e.guid() == guid)
}

/// The entry of [`MODELS`] whose GUID is `guid`.
pub fn find_by_guid(guid: &str) -> Option<&'static ModelEntry> {
    find_in(MODELS, guid)
}

pub mod docs;
pub mod hydraulic_servo;
pub mod loops;
pub mod me;
pub mod rows;
mod tangents;
pub mod tvblf_controller;

pub use hydraulic_servo::HydraulicServo;
pub use loops::{PaperExample, ServoLoop};
pub use tvblf_controller::TvblfController;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_guid_is_computed_once_per_entry() {
        // regression (issue 15, defect 4): the GUID used to be re-hashed on every use
        for e in MODELS {
            let first = e.guid().as_ptr();
            let found = find_by_guid(e.guid()).expect("registered");
            assert!(std::ptr::eq(found, e), "{}", e.model_identifier);
            assert_eq!(found.guid().as_ptr(), first, "{}", e.model_identifier);
            assert_eq!(e.guid(), (e.describe)().guid);
        }
    }
}
