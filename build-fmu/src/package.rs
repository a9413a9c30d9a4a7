//! The `.fmu` archive: a zip with a fixed entry order, fixed timestamps, fixed permissions
//! and Deflate, so that the same inputs give the same bytes; and the table of binary
//! platforms an archive can carry.

use crate::error::{Error, Result};
use crate::time::zip_date_time;
use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

pub use crate::version::FmiVersion;

/// The file format and machine a platform's library must have (checked before packing, so
/// that e.g. an aarch64 `.so` never lands in an x86_64 archive's `binaries/linux64`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinaryFormat {
    /// ELF shared object with this `e_machine` (62 x86_64, 183 AArch64).
    Elf { machine: u16 },
    /// PE/COFF DLL with this machine field (0x8664 x86_64).
    Pe { machine: u16 },
}

impl BinaryFormat {
    /// Checks the header of `bytes`; the error says what was found instead.
    pub fn check(self, bytes: &[u8]) -> std::result::Result<(), String> {
        let u16_at = |o: usize| {
            bytes
                .get(o..o + 2)
                .map(|b| u16::from_le_bytes([b[0], b[1]]))
        };
        let found = match self {
            BinaryFormat::Elf { .. } if !bytes.starts_with(b"\x7fELF") => {
                return Err("not an ELF shared object".into())
            }
            BinaryFormat::Elf { .. } => u16_at(18),
            BinaryFormat::Pe { .. } if !bytes.starts_with(b"MZ") => {
                return Err("not a PE/COFF DLL".into())
            }
            BinaryFormat::Pe { .. } => bytes
                .get(0x3c..0x40)
                .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
                .filter(|&pe| bytes.get(pe..pe + 4) == Some(b"PE\0\0"))
                .and_then(|pe| u16_at(pe + 4)),
        };
        let (want, kind) = match self {
            BinaryFormat::Elf { machine } => (machine, "ELF"),
            BinaryFormat::Pe { machine } => (machine, "PE"),
        };
        match found {
            Some(m) if m == want => Ok(()),
            Some(m) => Err(format!("{kind} machine {m:#x}, expected {want:#x}")),
            None => Err(format!("truncated {kind} header")),
        }
    }
}

/// One platform whose binary an archive can carry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// Name on the command line (`--platforms linux64,win64,aarch64`).
    pub name: &'static str,
    /// FMI 2.0 folder: `binaries/<folder>/<modelIdentifier>.<extension>`.
    pub folder: &'static str,
    /// FMI 3.0 platform tuple (`<arch>-<sys>`): `binaries/<tuple>/<modelIdentifier>.<ext>`.
    pub tuple: &'static str,
    pub extension: &'static str,
    /// Rust target triple; `None` for the host build (the `cargo` that runs build-fmu).
    pub target: Option<&'static str>,
    /// The file cargo writes into `<target dir>/[<triple>/]release/`.
    pub cargo_file: &'static str,
    pub format: BinaryFormat,
    /// FMI 2.0 archive set: `""` for the main set (`--out`, default `target/fmu`), else the
    /// suffix of its own directory (`<out>-aarch64`). fmpy 0.3 loads an FMI 2.0 binary from
    /// `binaries/linux64` on aarch64 Linux too, so an archive with both Linux libraries
    /// would hand an aarch64 fmpy the x86_64 one: the aarch64 `.so` gets archives of its
    /// own. (FMI 3.0 archives carry every platform: [`FMI3_SET`].)
    pub set: &'static str,
    /// Appended to the file stem of this set's FMI 2.0 archives (`<modelIdentifier><suffix>.fmu`),
    /// so that an archive of another machine cannot be taken for an x86_64 one by its name.
    pub fmi2_file_suffix: &'static str,
    /// The linker (from `.cargo/config.toml`) that must be on PATH.
    pub linker: Option<&'static str>,
    /// The std comes from source (`-Zbuild-std`, Debian's `rust-web-src`) instead of a
    /// prebuilt `libstd-rust-web-dev:<arch>`.
    pub build_std: bool,
}

pub const LINUX64: Platform = Platform {
    name: "linux64",
    folder: "linux64",
    tuple: "x86_64-linux",
    extension: "so",
    target: None,
    cargo_file: "libservo_fmu.so",
    format: BinaryFormat::Elf { machine: 62 },
    set: "",
    fmi2_file_suffix: "",
    linker: None,
    build_std: false,
};

pub const WIN64: Platform = Platform {
    name: "win64",
    folder: "win64",
    tuple: "x86_64-windows",
    extension: "dll",
    target: Some("x86_64-pc-windows-gnu"),
    cargo_file: "servo_fmu.dll",
    format: BinaryFormat::Pe { machine: 0x8664 },
    set: "",
    fmi2_file_suffix: "",
    linker: Some("x86_64-w64-mingw32-gcc"),
    build_std: true,
};

/// FMI 2.0 names only x86 platforms ("linux64" is 64-bit x86); for any other one FMI 2.0.4
/// section 2.3 says to use the FMI 3.0 platform tuple (3.0 section 2.5.1.4.1): the aarch64
/// library goes to `binaries/aarch64-linux/` in both versions, and its FMI 2.0 archives are
/// named `<modelIdentifier>-aarch64-linux.fmu`.
pub const AARCH64: Platform = Platform {
    name: "aarch64",
    folder: "aarch64-linux",
    tuple: "aarch64-linux",
    extension: "so",
    target: Some("aarch64-unknown-linux-gnu"),
    cargo_file: "libservo_fmu.so",
    format: BinaryFormat::Elf { machine: 183 },
    set: "-aarch64",
    fmi2_file_suffix: "-aarch64-linux",
    linker: Some("aarch64-linux-gnu-gcc"),
    build_std: false,
};

/// Every platform, in archive order.
pub const PLATFORMS: &[Platform] = &[LINUX64, WIN64, AARCH64];

/// The suffix of the FMI 3.0 archives' directory (`<out>3`, default `target/fmu3`): one
/// archive per model with every platform's library under its platform tuple.
pub const FMI3_SET: &str = "3";

/// The directory beside `out` with `suffix` appended to its name (`target/fmu` ->
/// `target/fmu-aarch64`, `target/fmu3`); `out` itself for an empty suffix.
pub fn sibling_dir(out: &Path, suffix: &str) -> PathBuf {
    if suffix.is_empty() {
        return out.to_path_buf();
    }
    match out.file_name() {
        Some(name) => {
            let mut name = name.to_os_string();
            name.push(suffix);
            out.with_file_name(name)
        }
        None => out.join(format!("fmu{suffix}")),
    }
}

/// The script that installs the cross toolchains.
pub const TOOLCHAIN_SCRIPT: &str = "scripts/cross-toolchain.sh";

impl Platform {
    pub fn by_name(name: &str) -> Option<&'static Platform> {
        PLATFORMS.iter().find(|p| p.name == name)
    }

    /// The binaries folder of this platform in an archive of version `fmi`.
    pub fn binaries_folder(&self, fmi: FmiVersion) -> &'static str {
        match fmi {
            FmiVersion::V2 => self.folder,
            FmiVersion::V3 => self.tuple,
        }
    }

    /// `binaries/<folder or tuple>/<modelIdentifier>.<extension>`
    pub fn entry_name(&self, model_identifier: &str, fmi: FmiVersion) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.binaries_folder(fmi),
            self.extension
        )
    }

    /// The directory of this platform's FMI 2.0 archive set.
    pub fn set_dir(&self, out: &Path) -> PathBuf {
        sibling_dir(out, self.set)
    }
}

/// Parses `--platforms` (comma- or space-separated names, no duplicates) into table order.
pub fn parse_platforms(list: &str) -> Result<Vec<&'static Platform>> {
    let mut chosen = Vec::new();
    for name in list.split([',', ' ']).filter(|s| !s.is_empty()) {
        let p = Platform::by_name(name).ok_or_else(|| {
            let known: Vec<_> = PLATFORMS.iter().map(|p| p.name).collect();
            Error::Usage(format!(
                "unknown platform {name:?}; known: {}",
                known.join(", ")
            ))
        })?;
        if chosen.contains(&p) {
            return Err(Error::Usage(format!("platform {name} given twice")));
        }
        chosen.push(p);
    }
    if chosen.is_empty() {
        return Err(Error::Usage(
            "--platforms needs at least one platform".into(),
        ));
    }
    chosen.sort_by_key(|p| PLATFORMS.iter().position(|q| q == *p));
    Ok(chosen)
}

/// Splits the selected platforms into archive sets: (suffix, platforms), main set first.
pub fn archive_sets<'p>(platforms: &[&'p Platform]) -> Vec<(&'static str, Vec<&'p Platform>)> {
    let mut sets: Vec<(&'static str, Vec<&'p Platform>)> = Vec::new();
    for p in platforms {
        match sets.iter_mut().find(|(s, _)| *s == p.set) {
            Some((_, v)) => v.push(p),
            None => sets.push((p.set, vec![p])),
        }
    }
    sets.sort_by_key(|(s, _)| !s.is_empty());
    sets
}

/// What goes into one FMU.
#[derive(Debug, Clone)]
pub struct FmuContents<'a> {
    /// The layout: binaries folders and icon entry.
    pub fmi: FmiVersion,
    pub model_identifier: &'a str,
    /// Text of `modelDescription.xml`.
    pub model_description_xml: &'a str,
    /// The files of `documentation/` (name below it, bytes), in archive order; one of them
    /// is `index.html`, the entry point (FMI 2.0 section 2.3, FMI 3.0 section 2.5.1.1).
    pub documentation: &'a [(String, Vec<u8>)],
    /// The compiled libraries, each copied to `binaries/<folder>/<modelIdentifier>.<ext>`
    /// of its platform ([`Platform::binaries_folder`]); packed in table order, one per
    /// folder.
    pub libraries: &'a [(&'a Platform, &'a Path)],
    /// Optional icon, copied to [`FmiVersion::icon_entry`].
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
        out.push((c.fmi.icon_entry().to_string(), read(icon, "read the icon")?));
    }
    if c.libraries.is_empty() {
        return Err(Error::Build("no library to pack".into()));
    }
    let mut libs: Vec<_> = c.libraries.to_vec();
    libs.sort_by_key(|(p, _)| PLATFORMS.iter().position(|q| q == *p));
    let folder = |p: &Platform| p.binaries_folder(c.fmi);
    for (i, (p, path)) in libs.iter().enumerate() {
        if let Some((q, _)) = libs[..i].iter().find(|(q, _)| folder(q) == folder(p)) {
            return Err(Error::Build(format!(
                "platforms {} and {} both need binaries/{}: they belong in separate archives",
                q.name,
                p.name,
                folder(p)
            )));
        }
        if let Some((q, _)) = libs[..i]
            .iter()
            .find(|(q, _)| c.fmi == FmiVersion::V2 && q.set != p.set)
        {
            return Err(Error::Build(format!(
                "platforms {} and {} belong in separate FMI 2.0 archives (fmpy loads \
                 binaries/linux64 on aarch64 too)",
                q.name, p.name
            )));
        }
        let lib = read(path, "read the library")?;
        p.format.check(&lib).map_err(|why| {
            Error::Build(format!("library {} for {}: {why}", path.display(), p.name))
        })?;
        out.push((p.entry_name(c.model_identifier, c.fmi), lib));
    }
    if !c.documentation.iter().any(|(n, _)| n == "index.html") {
        return Err(Error::Build("no documentation/index.html to pack".into()));
    }
    for (name, data) in c.documentation {
        out.push((format!("documentation/{name}"), data.clone()));
    }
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

impl FmuContents<'_> {
    /// The archive's file name: `<modelIdentifier>.fmu`, FMI 2.0 archives of another
    /// machine with their set's suffix (`HydraulicServo-aarch64-linux.fmu`).
    pub fn file_name(&self) -> String {
        let suffix = match self.fmi {
            FmiVersion::V2 => self
                .libraries
                .first()
                .map_or("", |(p, _)| p.fmi2_file_suffix),
            FmiVersion::V3 => "",
        };
        format!("{}{suffix}.fmu", self.model_identifier)
    }
}

/// Writes `<out_dir>/<file name>` ([`FmuContents::file_name`]; via a temporary file and a
/// rename) and returns its path and size.
pub fn package_fmu(c: &FmuContents<'_>, out_dir: &Path) -> Result<(PathBuf, u64)> {
    let bytes = archive(c)?;
    std::fs::create_dir_all(out_dir).map_err(|e| Error::io("create", out_dir, e))?;
    let name = c.file_name();
    let path = out_dir.join(&name);
    let tmp = out_dir.join(format!(".{name}.tmp"));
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
