//! The four FMU models of fmus.md. Each wraps the core into a [`Model`] with one variable
//! table. Nothing here knows FMI's C ABI.

use crate::dyn_model::DynModel;
use crate::model::{Model, ModelInfo};
use crate::variables::{interface_guid, Value, VarMeta, VarType};

/// A type-erased description of one FMU model, for the exporter and the tests.
#[derive(Debug, Clone)]
pub struct FmuDescriptor {
    pub info: ModelInfo,
    pub guid: String,
    pub variables: Vec<VarDescription>,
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

/// The GUID of model `M` (derived from its interface; see [`interface_guid`]).
pub fn guid<M: Model>() -> String {
    interface_guid(M::INFO.model_identifier, M::variables())
}

/// Describes model `M` from its variable table and its default instance.
pub fn describe<M: Model>() -> FmuDescriptor {
    let model = M::default();
    let variables = M::variables()
        .iter()
        .enumerate()
        .map(|(vr, v)| VarDescription {
            vr: vr as u32,
            meta: v.meta,
            var_type: v.access.var_type(),
            start: v.has_start().then(|| v.value(&model)),
        })
        .collect();
    FmuDescriptor {
        info: M::INFO,
        guid: guid::<M>(),
        variables,
    }
}

/// One entry of the model registry: how to describe and how to create a model.
#[derive(Clone, Copy)]
pub struct ModelEntry {
    pub model_identifier: &'static str,
    pub guid: fn() -> String,
    pub describe: fn() -> FmuDescriptor,
    pub create: fn() -> Box<dyn DynModel>,
}

/// The registry entry of model `M`.
pub const fn entry<M: Model>() -> ModelEntry {
    ModelEntry {
        model_identifier: M::INFO.model_identifier,
        guid: guid::<M>,
        describe: describe::<M>,
        create: || Box::new(M::default()),
    }
}

/// The one list of FMU models in this library (fmus.md). `fmi2Instantiate` looks models up
/// here by GUID; `build-fmu` packages each of them.
pub const MODELS: &[ModelEntry] = &[
    entry::<HydraulicServo>(),
    entry::<TvblfController>(),
    entry::<ServoLoop>(),
    entry::<PaperExample>(),
];

/// The registry entry whose GUID is `guid`.
pub fn find_by_guid(guid: &str) -> Option<&'static ModelEntry> {
    MODELS.iter().find(|e| (e.guid)() == guid)
}

pub mod docs;
pub mod hydraulic_servo;
pub mod loops;
pub mod rows;
pub mod tvblf_controller;

pub use hydraulic_servo::HydraulicServo;
pub use loops::{PaperExample, ServoLoop};
pub use tvblf_controller::TvblfController;
