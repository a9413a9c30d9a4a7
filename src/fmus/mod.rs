//! The four FMU models of fmus.md. Each wraps the core into a [`Model`] with one variable
//! table. Nothing here knows FMI's C ABI.

use crate::dyn_model::DynModel;
use crate::model::{Model, ModelInfo};
use crate::variables::{interface_guid, Value, VarMeta, VarType};
use std::fmt;
use std::sync::OnceLock;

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
pub const fn entry<M: Model>() -> ModelEntry {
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
pub mod rows;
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
