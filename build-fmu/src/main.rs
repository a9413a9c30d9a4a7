//! `build-fmu`: builds the release cdylib and packages every model as an FMU.
//!
//! ```text
//! cargo run --release -p build-fmu -- [--out DIR] [--only ID ...] [--lib PATH]
//! cargo run -p build-fmu -- --check [--only ID ...]
//! cargo run -p build-fmu -- --write-xml DIR [--only ID ...]
//! ```

use build_fmu::package::{find_icon, package_fmu, FmuContents};
use build_fmu::time::{build_epoch, xs_date_time, EpochSource};
use build_fmu::{
    assets_dir, check_registry, committed_xml_dir, describe_entry, docs, golden_xml, packaged_xml,
    workspace_root, Error, Result,
};
use servo_fmu::fmus::{ModelEntry, MODELS};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "\
usage: build-fmu [--out DIR] [--only ID ...] [--lib PATH]
       build-fmu --check [--only ID ...]
       build-fmu --write-xml DIR [--only ID ...]

  (default)        build the release library (cargo build --release --lib -p servo_fmu)
                   and write DIR/<modelIdentifier>.fmu for every model (DIR: <target>/fmu)
  --out DIR        output directory for the .fmu files
  --only ID ...    only these modelIdentifiers (repeatable)
  --lib PATH       package this library instead of building it
  --check          validate every model and compare its XML with the committed
                   modelDescription/<modelIdentifier>.xml; builds nothing
  --write-xml DIR  write DIR/<modelIdentifier>.xml (the committed golden form)
";

#[derive(Debug, Default)]
struct Args {
    out: Option<PathBuf>,
    only: Vec<String>,
    lib: Option<PathBuf>,
    check: bool,
    write_xml: Option<PathBuf>,
}

fn parse_args(args: &[String]) -> Result<Option<Args>> {
    let mut a = Args::default();
    let mut i = 0;
    let value = |i: usize, flag: &str| {
        args.get(i + 1)
            .filter(|v| !v.starts_with('-'))
            .cloned()
            .ok_or_else(|| Error::Usage(format!("{flag} needs a value\n\n{USAGE}")))
    };
    while i < args.len() {
        match args[i].as_str() {
            "-h" | "--help" => return Ok(None),
            "--out" => a.out = Some(PathBuf::from(value(i, "--out")?)),
            "--lib" => a.lib = Some(PathBuf::from(value(i, "--lib")?)),
            "--write-xml" => a.write_xml = Some(PathBuf::from(value(i, "--write-xml")?)),
            "--check" => {
                a.check = true;
                i += 1;
                continue;
            }
            "--only" => {
                a.only.push(value(i, "--only")?);
                i += 2;
                while i < args.len() && !args[i].starts_with('-') {
                    a.only.push(args[i].clone());
                    i += 1;
                }
                continue;
            }
            other => {
                return Err(Error::Usage(format!(
                    "unknown argument {other:?}\n\n{USAGE}"
                )))
            }
        }
        i += 2; // flag + value
    }
    if a.check && a.write_xml.is_some() {
        return Err(Error::Usage(
            "--check and --write-xml exclude each other".into(),
        ));
    }
    Ok(Some(a))
}

fn selected(only: &[String]) -> Result<Vec<&'static ModelEntry>> {
    check_registry(MODELS)?;
    if MODELS.is_empty() {
        return Err(Error::Usage(
            "servo_fmu::fmus::MODELS is empty: there is nothing to export".into(),
        ));
    }
    for id in only {
        if !MODELS.iter().any(|m| m.model_identifier == id) {
            let known: Vec<_> = MODELS.iter().map(|m| m.model_identifier).collect();
            return Err(Error::Usage(format!(
                "unknown model {id:?}; known: {}",
                known.join(", ")
            )));
        }
    }
    Ok(MODELS
        .iter()
        .filter(|m| only.is_empty() || only.iter().any(|o| o == m.model_identifier))
        .collect())
}

/// `CARGO_TARGET_DIR` (relative to the current directory, as cargo reads it), else
/// `<workspace>/target`.
fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => PathBuf::from(d),
        _ => workspace_root().join("target"),
    }
}

fn build_library() -> Result<PathBuf> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let manifest = workspace_root().join("Cargo.toml");
    eprintln!("build-fmu: cargo build --release --lib -p servo_fmu");
    let status = Command::new(&cargo)
        .args([
            "build",
            "--release",
            "--lib",
            "-p",
            "servo_fmu",
            "--manifest-path",
        ])
        .arg(&manifest)
        .status()
        .map_err(|e| Error::Build(format!("cannot run {}: {e}", Path::new(&cargo).display())))?;
    if !status.success() {
        return Err(Error::Build(format!("cargo build failed ({status})")));
    }
    let lib = target_dir().join("release").join("libservo_fmu.so");
    if !lib.is_file() {
        return Err(Error::Build(format!(
            "cargo build succeeded but {} does not exist",
            lib.display()
        )));
    }
    Ok(lib)
}

fn check(models: &[&ModelEntry]) -> Result<()> {
    let dir = committed_xml_dir();
    let mut stale = Vec::new();
    for m in models {
        let xml = golden_xml(&describe_entry(m)?)?;
        let path = dir.join(format!("{}.xml", m.model_identifier));
        match std::fs::read_to_string(&path) {
            Ok(old) if old == xml => println!("ok       {}", path.display()),
            Ok(_) => stale.push(format!("{} differs", path.display())),
            Err(e) => stale.push(format!("{}: {e}", path.display())),
        }
    }
    if stale.is_empty() {
        Ok(())
    } else {
        Err(Error::Stale(stale))
    }
}

fn write_xml(models: &[&ModelEntry], dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io("create", dir, e))?;
    for m in models {
        let xml = golden_xml(&describe_entry(m)?)?;
        let path = dir.join(format!("{}.xml", m.model_identifier));
        std::fs::write(&path, xml).map_err(|e| Error::io("write", &path, e))?;
        println!("wrote    {}", path.display());
    }
    Ok(())
}

fn build(models: &[&ModelEntry], args: &Args) -> Result<()> {
    let (epoch, source) = build_epoch(&workspace_root()).map_err(Error::Usage)?;
    let source = match source {
        EpochSource::SourceDateEpoch => "SOURCE_DATE_EPOCH",
        EpochSource::GitCommit => "last git commit",
        EpochSource::Fallback => "fixed fallback",
    };
    let stamp = xs_date_time(epoch).map_err(Error::Usage)?;
    // Validate everything before the (slow) library build.
    let mut prepared = Vec::new();
    for m in models {
        let desc = describe_entry(m)?;
        let xml = packaged_xml(&desc, epoch)?;
        let html = docs::index_html(&desc);
        prepared.push((desc, xml, html));
    }
    let lib = match &args.lib {
        Some(l) if l.is_file() => l.clone(),
        Some(l) => {
            return Err(Error::Build(format!(
                "library {} does not exist",
                l.display()
            )))
        }
        None => build_library()?,
    };
    let out = args.out.clone().unwrap_or_else(|| target_dir().join("fmu"));
    eprintln!(
        "build-fmu: timestamp {stamp} ({source}), library {}",
        lib.display()
    );
    let assets = assets_dir();
    for (desc, xml, html) in &prepared {
        let id = desc.info.model_identifier;
        let icon = find_icon(&assets, id);
        let (path, size) = package_fmu(
            &FmuContents {
                model_identifier: id,
                model_description_xml: xml,
                documentation_html: html,
                library: &lib,
                icon: icon.as_deref(),
                epoch,
            },
            &out,
        )?;
        println!(
            "built    {} ({size} bytes, GUID {})",
            path.display(),
            desc.guid
        );
    }
    Ok(())
}

fn run() -> Result<()> {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let Some(args) = parse_args(&argv)? else {
        print!("{USAGE}");
        return Ok(());
    };
    let models = selected(&args.only)?;
    if args.check {
        check(&models)
    } else if let Some(dir) = &args.write_xml {
        write_xml(&models, dir)
    } else {
        build(&models, &args)
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("build-fmu: error: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Option<Args>> {
        let v: Vec<String> = s.split_whitespace().map(String::from).collect();
        parse_args(&v)
    }

    #[test]
    fn parses_flags() {
        let a = parse("--out o --only A B --check --only C")
            .unwrap()
            .unwrap();
        assert_eq!(a.out, Some(PathBuf::from("o")));
        assert_eq!(a.only, ["A", "B", "C"]);
        assert!(a.check);
        let a = parse("--write-xml modelDescription --lib l.so")
            .unwrap()
            .unwrap();
        assert_eq!(a.write_xml, Some(PathBuf::from("modelDescription")));
        assert_eq!(a.lib, Some(PathBuf::from("l.so")));
        assert!(parse("--help").unwrap().is_none());
    }

    #[test]
    fn rejects_bad_usage() {
        for bad in [
            "--out",
            "--only",
            "--only --check",
            "--frobnicate",
            "--check --write-xml d",
        ] {
            assert!(matches!(parse(bad), Err(Error::Usage(_))), "{bad}");
        }
    }
}
