//! The models an instance can be made of: the faces reach the model layer only through
//! here. A registry is a list of [`ModelEntry`]s ([`servo_model::fmus::MODELS`], the four
//! FMU models, by default; tests and hosts may pass their own).
#![forbid(unsafe_code)]

use servo_model::fmus::ModelEntry;

/// The models an Instantiate function chooses from by GUID (instantiation token).
pub type Registry = &'static [ModelEntry];

/// The models of this library.
pub const MODELS: Registry = servo_model::fmus::MODELS;

/// The entry whose GUID is `guid` (bytes from the importer: not UTF-8 ⇒ none).
pub fn find(registry: Registry, guid: &[u8]) -> Option<&'static ModelEntry> {
    std::str::from_utf8(guid)
        .ok()
        .and_then(|g| servo_model::fmus::find_in(registry, g))
}

/// `"HydraulicServo {GUID}, ..."`, or `"none"`: the models for a wrong-GUID message.
pub fn known(registry: Registry) -> String {
    if registry.is_empty() {
        return "none".to_owned();
    }
    registry
        .iter()
        .map(|e| format!("{} {}", e.model_identifier, e.guid()))
        .collect::<Vec<_>>()
        .join(", ")
}
