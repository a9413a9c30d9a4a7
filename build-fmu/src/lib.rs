//! build-fmu: packages the models of `servo_model::fmus::MODELS` as FMI 2.0 and FMI 3.0
//! FMUs (Co-Simulation and Model Exchange in one archive).
//!
//! - [`describe`] turns a variable table into a validated FMI 2.0 `modelDescription.xml`
//!   (via [`schema`] and [`units`]), [`describe3`] into the FMI 3.0 one (via [`schema3`],
//!   sharing the 2.0 writer's units, attributes and dependency structure),
//! - [`docs`] writes `documentation/` (the FMU's page with [`conventions`], and model.md
//!   rendered by [`markdown`] with equations typeset by [`mathml`]), [`fmus_md`] docs/fmus.md
//!   from the same tables,
//! - [`package`] writes the reproducible zip (the FMI version of its layout: [`version`]),
//! - [`time`] gives the build epoch (`SOURCE_DATE_EPOCH`, git, fixed) and `xs:dateTime`.

pub mod conventions;
pub mod describe;
pub mod describe3;
pub mod docs;
pub mod error;
pub mod fmus_md;
pub mod markdown;
pub mod mathml;
pub mod package;
pub mod schema;
pub mod schema3;
pub mod time;
pub mod units;
pub mod version;

pub use error::{Error, Result};

use describe::XmlOptions;
use servo_model::fmus::{FmuDescriptor, ModelEntry};
use std::path::{Path, PathBuf};

/// The workspace root (the directory of the `servo_fmu` package).
pub fn workspace_root() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.parent().unwrap_or(here).to_path_buf()
}

/// Where the committed, golden model descriptions live.
pub fn committed_xml_dir() -> PathBuf {
    workspace_root().join("modelDescription")
}

/// The subdirectory of [`committed_xml_dir`] (and of `--write-xml DIR`) for the FMI 3.0
/// model descriptions.
pub const FMI3_XML_DIR: &str = "fmi3";

/// Where the committed FMI 3.0 golden model descriptions live.
pub fn committed_xml3_dir() -> PathBuf {
    committed_xml_dir().join(FMI3_XML_DIR)
}

/// Where optional icons live (`<modelIdentifier>.png` or `model.png`).
pub fn assets_dir() -> PathBuf {
    workspace_root().join("build-fmu").join("assets")
}

/// The golden (committed) form of a model's XML: no `generationDateAndTime`.
pub fn golden_xml(desc: &FmuDescriptor) -> Result<String> {
    describe::generate_xml(desc, &XmlOptions::default())
}

/// The options of a shipped XML: `generationDateAndTime` from the build epoch.
fn stamped(epoch: i64) -> Result<XmlOptions> {
    Ok(XmlOptions {
        generation_date_and_time: Some(time::xs_date_time(epoch).map_err(Error::Xml)?),
    })
}

/// The XML as shipped inside the FMU: the golden form plus `generationDateAndTime`.
pub fn packaged_xml(desc: &FmuDescriptor, epoch: i64) -> Result<String> {
    describe::generate_xml(desc, &stamped(epoch)?)
}

/// The golden (committed) form of a model's FMI 3.0 XML: no `generationDateAndTime`.
pub fn golden_xml3(desc: &FmuDescriptor) -> Result<String> {
    describe3::generate_xml(desc, &XmlOptions::default())
}

/// The FMI 3.0 XML as shipped inside the FMU: the golden form plus `generationDateAndTime`.
pub fn packaged_xml3(desc: &FmuDescriptor, epoch: i64) -> Result<String> {
    describe3::generate_xml(desc, &stamped(epoch)?)
}

/// Describes a registry entry and checks that the registry and the descriptor agree.
/// A panic while describing (e.g. a `todo!()` in a model's `Default`) becomes an error.
pub fn describe_entry(entry: &ModelEntry) -> Result<FmuDescriptor> {
    let described = std::panic::catch_unwind(|| ((entry.describe)(), entry.guid().to_owned()));
    let (desc, guid) = described.map_err(|panic| {
        let why = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        Error::Invalid {
            model: entry.model_identifier.to_string(),
            problems: vec![format!("describing the model panicked: {why}")],
        }
    })?;
    let mut problems = Vec::new();
    if desc.info.model_identifier != entry.model_identifier {
        problems.push(format!(
            "registry modelIdentifier {:?} differs from ModelInfo's {:?}",
            entry.model_identifier, desc.info.model_identifier
        ));
    }
    if desc.guid != guid {
        problems.push(format!(
            "registry GUID {guid} differs from the descriptor's {}",
            desc.guid
        ));
    }
    if problems.is_empty() {
        Ok(desc)
    } else {
        Err(Error::Invalid {
            model: entry.model_identifier.to_string(),
            problems,
        })
    }
}

/// Describes a registry entry's FMI 2.0 archive ([`ModelEntry::describe_sized`]: for a
/// model with networks, the archive sized for its grid) and checks it as
/// [`describe_entry`] does.
pub fn describe_entry2(entry: &'static ModelEntry) -> Result<FmuDescriptor> {
    if entry.grid.is_none() {
        describe_entry(entry)?;
    }
    let desc = std::panic::catch_unwind(|| entry.describe_sized()).map_err(|_| Error::Invalid {
        model: entry.model_identifier.to_string(),
        problems: vec!["describing the FMI 2.0 archive panicked".into()],
    })?;
    Ok(desc)
}

/// Checks that model identifiers and GUIDs are unique across the registry.
pub fn check_registry(models: &[ModelEntry]) -> Result<()> {
    let mut problems = Vec::new();
    for (i, a) in models.iter().enumerate() {
        for b in &models[..i] {
            if a.model_identifier == b.model_identifier {
                problems.push(format!("modelIdentifier {} twice", a.model_identifier));
            }
            if a.guid() == b.guid() {
                problems.push(format!(
                    "{} and {} have the same GUID",
                    a.model_identifier, b.model_identifier
                ));
            }
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(Error::Invalid {
            model: "(registry)".into(),
            problems,
        })
    }
}
