//! The `.fmu` archive: a zip with a fixed entry order, fixed timestamps, fixed permissions
//! and Deflate, so that the same inputs give the same bytes.

use crate::error::{Error, Result};
use crate::time::zip_date_time;
use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// Platform folder and extension of the shipped binary.
pub const PLATFORM: &str = "linux64";
pub const LIB_EXTENSION: &str = "so";

/// What goes into one FMU.
#[derive(Debug, Clone)]
pub struct FmuContents<'a> {
    pub model_identifier: &'a str,
    /// Text of `modelDescription.xml`.
    pub model_description_xml: &'a str,
    /// Text of `documentation/index.html`.
    pub documentation_html: &'a str,
    /// The compiled library, copied to `binaries/linux64/<modelIdentifier>.so`.
    pub library: &'a Path,
    /// Optional icon, copied to `model.png`.
    pub icon: Option<&'a Path>,
    /// Build epoch (seconds since 1970) for the entries' timestamps.
    pub epoch: i64,
}

/// An archive entry name is safe if it is relative, uses forward slashes, has no empty,
/// `.` or `..` components and only portable characters.
pub fn check_entry_name(name: &str) -> Result<()> {
    let portable = name
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '/' | '.' | '_' | '-'));
    let components_ok = name
        .split('/')
        .all(|part| !part.is_empty() && part != "." && part != "..");
    if name.is_empty() || name.starts_with('/') || !portable || !components_ok {
        return Err(Error::Zip(format!("unsafe archive entry name {name:?}")));
    }
    Ok(())
}

fn read(path: &Path, what: &'static str) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| Error::io(what, path, e))
}

/// The entries of the archive, in archive order.
pub fn entries(c: &FmuContents<'_>) -> Result<Vec<(String, Vec<u8>)>> {
    let mut out = vec![(
        "modelDescription.xml".to_string(),
        c.model_description_xml.as_bytes().to_vec(),
    )];
    if let Some(icon) = c.icon {
        out.push(("model.png".to_string(), read(icon, "read the icon")?));
    }
    let lib = read(c.library, "read the library")?;
    if !lib.starts_with(b"\x7fELF") {
        return Err(Error::Build(format!(
            "library {} is not an ELF shared object",
            c.library.display()
        )));
    }
    out.push((
        format!("binaries/{PLATFORM}/{}.{LIB_EXTENSION}", c.model_identifier),
        lib,
    ));
    out.push((
        "documentation/index.html".to_string(),
        c.documentation_html.as_bytes().to_vec(),
    ));
    // the specification the pages cite ([Mn]), so that the archive is complete on its own
    out.push((
        "documentation/model.html".to_string(),
        crate::docs::model_html().into_bytes(),
    ));
    out.push((
        "documentation/model.md".to_string(),
        crate::docs::MODEL_MD.as_bytes().to_vec(),
    ));
    Ok(out)
}

/// Zips `entries` in the given order; every entry gets the same timestamp (from `epoch`),
/// permissions 0644 and Deflate.
pub fn zip_entries(entries: &[(String, Vec<u8>)], epoch: i64) -> Result<Vec<u8>> {
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(zip_date_time(epoch))
        .unix_permissions(0o644);
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    for (name, data) in entries {
        check_entry_name(name)?;
        zip.start_file(name.as_str(), options)
            .map_err(|e| Error::Zip(format!("{name}: {e}")))?;
        zip.write_all(data)
            .map_err(|e| Error::Zip(format!("{name}: {e}")))?;
    }
    let cursor = zip.finish().map_err(|e| Error::Zip(e.to_string()))?;
    Ok(cursor.into_inner())
}

/// The bytes of the `.fmu` archive.
pub fn archive(c: &FmuContents<'_>) -> Result<Vec<u8>> {
    zip_entries(&entries(c)?, c.epoch)
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` (via a temporary file and a rename) and
/// returns its path and size.
pub fn package_fmu(c: &FmuContents<'_>, out_dir: &Path) -> Result<(PathBuf, u64)> {
    let bytes = archive(c)?;
    std::fs::create_dir_all(out_dir).map_err(|e| Error::io("create", out_dir, e))?;
    let path = out_dir.join(format!("{}.fmu", c.model_identifier));
    let tmp = out_dir.join(format!(".{}.fmu.tmp", c.model_identifier));
    std::fs::write(&tmp, &bytes).map_err(|e| Error::io("write", &tmp, e))?;
    std::fs::rename(&tmp, &path).map_err(|e| Error::io("rename into place", &path, e))?;
    Ok((path, bytes.len() as u64))
}

/// The icon for a model: `<assets>/<modelIdentifier>.png`, else `<assets>/model.png`.
pub fn find_icon(assets: &Path, model_identifier: &str) -> Option<PathBuf> {
    [format!("{model_identifier}.png"), "model.png".to_string()]
        .iter()
        .map(|f| assets.join(f))
        .find(|p| p.is_file())
}
