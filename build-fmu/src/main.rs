//! `build-fmu`: builds the release cdylib and packages every model as an FMU.
//!
//! ```text
//! cargo run --release -p build-fmu -- [--out DIR] [--only ID ...] [--platforms LIST]
//!                                      [--lib [PLATFORM=]PATH ...] [--build-libs]
//! cargo run -p build-fmu -- --check [--only ID ...]
//! cargo run -p build-fmu -- --write-xml DIR [--only ID ...]
//! cargo run -p build-fmu -- --write-docs docs/fmus.md
//! ```

use build_fmu::package::{
    archive_sets, find_icon, package_fmu, parse_platforms, sibling_dir, FmiVersion, FmuContents,
    Platform, FMI3_SET, PLATFORMS, TOOLCHAIN_SCRIPT,
};
use build_fmu::time::{build_epoch, xs_date_time, EpochSource};
use build_fmu::{
    assets_dir, check_registry, committed_xml_dir, describe_entry, describe_entry2, docs,
    golden_xml, golden_xml3, packaged_xml, packaged_xml3, workspace_root, Error, Result,
    FMI3_XML_DIR,
};
use servo_model::fmus::{Grid, ModelEntry, MODELS};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "\
usage: build-fmu [--out DIR] [--only ID ...] [--platforms LIST] [--lib [PLATFORM=]PATH ...]
                 [--grid G1xG2xG3 ...]
       build-fmu --build-libs [--platforms LIST]
       build-fmu --check [--only ID ...]
       build-fmu --write-xml DIR [--only ID ...]
       build-fmu --write-docs FILE

  (default)        build the release library of every platform (cargo build --release --lib
                   -p servo_fmu [--target T]) and write DIR/<modelIdentifier>.fmu for every
                   model (DIR: <target>/fmu) with binaries/linux64 and binaries/win64, and
                   DIR-aarch64/<modelIdentifier>-aarch64-linux.fmu with the aarch64 .so in
                   binaries/aarch64-linux (FMI 2.0); and DIR3/<modelIdentifier>.fmu (FMI 3.0)
                   with every platform under its tuple: binaries/x86_64-linux,
                   x86_64-windows, aarch64-linux
  --out DIR        output directory for the .fmu files
  --only ID ...    only these modelIdentifiers (repeatable)
  --platforms LIST linux64,win64,aarch64 (comma-separated); default: every platform whose
                   toolchain is installed (or whose --lib is given); a listed platform whose
                   toolchain is missing is an error (scripts/cross-toolchain.sh installs them)
  --lib [P=]PATH   package this library for platform P (default linux64) instead of
                   building it (repeatable)
  --grid G1xG2xG3  also write FMI 2.0 archives <modelIdentifier>_G1xG2xG3.fmu of the models
                   with networks (TvblfController, ServoLoop, PaperExample) whose Model
                   Exchange state vector holds G1 G2 G3 weights per network (Gaussian
                   basis; 1 <= Gi, G1 G2 G3 <= 256; repeatable). The default FMI 2.0
                   archives hold the default grid 1 x 1 x 1 (3 weights); FMI 3.0 archives
                   size their state vector by the structural parameters net.grid1..3
  --build-libs     only build the libraries and print <platform> <path> for each
  --check          validate every model and compare its XML with the committed
                   modelDescription/<modelIdentifier>.xml (FMI 2.0) and
                   modelDescription/fmi3/<modelIdentifier>.xml (FMI 3.0); builds nothing
  --write-xml DIR  write DIR/<modelIdentifier>.xml and DIR/fmi3/<modelIdentifier>.xml
                   (the committed golden forms)
  --write-docs FILE write the FMUs' reference (docs/fmus.md) from the variable tables
";

#[derive(Debug, Default)]
struct Args {
    out: Option<PathBuf>,
    only: Vec<String>,
    libs: Vec<(&'static Platform, PathBuf)>,
    platforms: Option<Vec<&'static Platform>>,
    build_libs: bool,
    check: bool,
    write_xml: Option<PathBuf>,
    write_docs: Option<PathBuf>,
    grids: Vec<Grid>,
}

/// `G1xG2xG3` as a network grid.
fn parse_grid(s: &str) -> Result<Grid> {
    let parts: Vec<Option<u32>> = s.split('x').map(|p| p.parse().ok()).collect();
    match parts.as_slice() {
        [Some(a), Some(b), Some(c)] if servo_model::fmus::grid_ok([*a, *b, *c]) => Ok([*a, *b, *c]),
        _ => Err(Error::Usage(format!(
            "--grid {s:?}: expected G1xG2xG3 with 1 <= Gi and G1 G2 G3 <= 256 nodes"
        ))),
    }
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
            "--lib" => {
                let v = value(i, "--lib")?;
                let (platform, path) = match v.split_once('=') {
                    Some((name, path)) => (parse_platforms(name)?[0], path),
                    None => (&PLATFORMS[0], v.as_str()),
                };
                if a.libs.iter().any(|(p, _)| *p == platform) {
                    return Err(Error::Usage(format!(
                        "--lib for {} given twice",
                        platform.name
                    )));
                }
                a.libs.push((platform, PathBuf::from(path)));
            }
            "--platforms" => a.platforms = Some(parse_platforms(&value(i, "--platforms")?)?),
            "--build-libs" => {
                a.build_libs = true;
                i += 1;
                continue;
            }
            "--grid" => a.grids.push(parse_grid(&value(i, "--grid")?)?),
            "--write-xml" => a.write_xml = Some(PathBuf::from(value(i, "--write-xml")?)),
            "--write-docs" => a.write_docs = Some(PathBuf::from(value(i, "--write-docs")?)),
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
    let modes = [
        a.check,
        a.write_xml.is_some(),
        a.build_libs,
        a.write_docs.is_some(),
    ];
    if modes.iter().filter(|m| **m).count() > 1 {
        return Err(Error::Usage(
            "--check, --write-xml, --write-docs and --build-libs exclude each other".into(),
        ));
    }
    Ok(Some(a))
}

fn selected(only: &[String]) -> Result<Vec<&'static ModelEntry>> {
    check_registry(MODELS)?;
    if MODELS.is_empty() {
        return Err(Error::Usage(
            "servo_model::fmus::MODELS is empty: there is nothing to export".into(),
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

/// The cargo and rustc of the cross builds: Debian's rustc-web (`SERVO_CROSS_CARGO`,
/// `SERVO_CROSS_RUSTC` override them). The rustup toolchain on PATH has no std for the
/// cross targets, and Debian's std does not match it.
fn cross_tools() -> (PathBuf, PathBuf) {
    let get = |var: &str, default: &str| {
        std::env::var_os(var)
            .filter(|v| !v.is_empty())
            .map_or_else(|| PathBuf::from(default), PathBuf::from)
    };
    (
        get("SERVO_CROSS_CARGO", "/usr/bin/cargo"),
        get("SERVO_CROSS_RUSTC", "/usr/bin/rustc"),
    )
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|d| d.join(program).is_file()))
}

/// What is missing to build `p` (empty: its toolchain is installed).
fn missing_toolchain(p: &Platform) -> Vec<String> {
    let Some(triple) = p.target else {
        return Vec::new(); // the host build uses the cargo that runs build-fmu
    };
    let (cargo, rustc) = cross_tools();
    let mut missing = Vec::new();
    for tool in [&cargo, &rustc] {
        if !tool.is_file() {
            missing.push(tool.display().to_string());
        }
    }
    if let Some(linker) = p.linker.filter(|l| !on_path(l)) {
        missing.push(linker.to_string());
    }
    if !missing.is_empty() {
        return missing;
    }
    let sysroot = Command::new(&rustc)
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    let Some(sysroot) = sysroot else {
        return vec![format!("a working {}", rustc.display())];
    };
    let rustlib = sysroot.join("lib").join("rustlib");
    if p.build_std {
        if !rustlib.join("src/rust/library/std/Cargo.toml").is_file() {
            missing.push("the std sources (rust-web-src)".into());
        }
    } else {
        let has_std = std::fs::read_dir(rustlib.join(triple).join("lib")).is_ok_and(|d| {
            d.flatten()
                .any(|e| e.file_name().to_string_lossy().starts_with("libstd-"))
        });
        if !has_std {
            missing.push(format!("the {triple} std (libstd-rust-web-dev)"));
        }
    }
    missing
}

/// The platforms to build: `--platforms` (each must have its toolchain or a `--lib`), else
/// every platform that has one of the two; and the line naming the skipped ones.
/// `missing` says what a platform's toolchain lacks ([`missing_toolchain`]).
fn choose_platforms(
    args: &Args,
    missing: impl Fn(&Platform) -> Vec<String>,
) -> Result<(Vec<&'static Platform>, Option<String>)> {
    let has_lib = |p: &Platform| args.libs.iter().any(|(q, _)| *q == p);
    let candidates = args
        .platforms
        .clone()
        .unwrap_or_else(|| PLATFORMS.iter().collect());
    let mut chosen = Vec::new();
    let mut skipped = Vec::new();
    for p in candidates {
        let missing = if has_lib(p) { Vec::new() } else { missing(p) };
        if missing.is_empty() {
            chosen.push(p);
        } else {
            skipped.push(format!("{} (missing {})", p.name, missing.join(", ")));
        }
    }
    let why = |what: &str| {
        format!(
            "{what} {}; bash {TOOLCHAIN_SCRIPT} installs the toolchains",
            skipped.join("; ")
        )
    };
    if args.platforms.is_some() && !skipped.is_empty() {
        return Err(Error::Build(why("cannot build")));
    }
    if chosen.is_empty() {
        return Err(Error::Build(why("no platform to build:")));
    }
    for (p, _) in &args.libs {
        if !chosen.contains(p) {
            return Err(Error::Usage(format!(
                "--lib given for {}, which --platforms does not list",
                p.name
            )));
        }
    }
    let note = (!skipped.is_empty()).then(|| why("skipped"));
    Ok((chosen, note))
}

/// Builds the release library for `p`: the host one with the cargo that runs build-fmu,
/// a cross one with Debian's cargo/rustc into `<target>/cross-<platform>` (linker and
/// runner from `.cargo/config.toml`, hence run in the workspace root).
fn build_library(p: &Platform) -> Result<PathBuf> {
    let root = workspace_root();
    let (mut cmd, lib) = match p.target {
        None => (
            Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into())),
            target_dir().join("release").join(p.cargo_file),
        ),
        Some(triple) => {
            let dir = target_dir().join(format!("cross-{}", p.name));
            let lib = dir.join(triple).join("release").join(p.cargo_file);
            (Command::new(cross_tools().0), lib)
        }
    };
    cmd.args([
        "build",
        "--release",
        "--lib",
        "-p",
        "servo_fmu",
        "--manifest-path",
    ])
    .arg(root.join("Cargo.toml"))
    .current_dir(&root);
    // The shipped libraries always get the workspace's release profile: a caller's
    // CARGO_PROFILE_* overrides (test.sh's quick test builds, for one) would change the
    // code in the archive and its bytes.
    for (key, _) in std::env::vars_os() {
        if key.to_string_lossy().starts_with("CARGO_PROFILE_") {
            cmd.env_remove(key);
        }
    }
    if let Some(triple) = p.target {
        let dir = target_dir().join(format!("cross-{}", p.name));
        cmd.args(["--target", triple, "--target-dir"])
            .arg(dir)
            .env("RUSTC", cross_tools().1)
            .env_remove("RUSTUP_TOOLCHAIN")
            .env_remove("CARGO_TARGET_DIR");
        if p.build_std {
            // Debian ships no prebuilt std for this target: build it from rust-web-src
            cmd.env("RUSTC_BOOTSTRAP", "1")
                .arg("-Zbuild-std=std,panic_unwind");
        }
    }
    eprintln!(
        "build-fmu: {}: cargo build --release --lib -p servo_fmu{}",
        p.name,
        p.target
            .map(|t| format!(" --target {t}"))
            .unwrap_or_default()
    );
    let status = cmd.status().map_err(|e| {
        Error::Build(format!(
            "cannot run {}: {e}",
            Path::new(cmd.get_program()).display()
        ))
    })?;
    if !status.success() {
        return Err(Error::Build(format!(
            "cargo build for {} failed ({status})",
            p.name
        )));
    }
    if !lib.is_file() {
        return Err(Error::Build(format!(
            "cargo build succeeded but {} does not exist",
            lib.display()
        )));
    }
    Ok(lib)
}

/// The library of every chosen platform: given with `--lib`, else built.
fn libraries(args: &Args) -> Result<Vec<(&'static Platform, PathBuf)>> {
    let (chosen, skipped) = choose_platforms(args, missing_toolchain)?;
    if let Some(line) = skipped {
        eprintln!("build-fmu: {line}");
    }
    let mut libs = Vec::new();
    for p in chosen {
        let lib = match args.libs.iter().find(|(q, _)| *q == p) {
            Some((_, l)) if l.is_file() => l.clone(),
            Some((_, l)) => {
                return Err(Error::Build(format!(
                    "library {} for {} does not exist",
                    l.display(),
                    p.name
                )))
            }
            None => build_library(p)?,
        };
        libs.push((p, lib));
    }
    Ok(libs)
}

/// The golden XML files of one model: (path under `dir`, text), FMI 2.0 at
/// `dir/<id>.xml`, FMI 3.0 at `dir/fmi3/<id>.xml`.
fn golden_files(m: &'static ModelEntry, dir: &Path) -> Result<Vec<(PathBuf, String)>> {
    let desc = describe_entry(m)?;
    let file = format!("{}.xml", m.model_identifier);
    Ok(vec![
        (dir.join(&file), golden_xml(&describe_entry2(m)?)?),
        (dir.join(FMI3_XML_DIR).join(&file), golden_xml3(&desc)?),
    ])
}

fn check(models: &[&'static ModelEntry]) -> Result<()> {
    let dir = committed_xml_dir();
    let mut stale = Vec::new();
    for m in models {
        for (path, xml) in golden_files(m, &dir)? {
            match std::fs::read_to_string(&path) {
                Ok(old) if old == xml => println!("ok       {}", path.display()),
                Ok(_) => stale.push(format!("{} differs", path.display())),
                Err(e) => stale.push(format!("{}: {e}", path.display())),
            }
        }
    }
    if stale.is_empty() {
        Ok(())
    } else {
        Err(Error::Stale(stale))
    }
}

fn write_xml(models: &[&'static ModelEntry], dir: &Path) -> Result<()> {
    for m in models {
        for (path, xml) in golden_files(m, dir)? {
            let parent = path.parent().unwrap_or(dir);
            std::fs::create_dir_all(parent).map_err(|e| Error::io("create", parent, e))?;
            std::fs::write(&path, xml).map_err(|e| Error::io("write", &path, e))?;
            println!("wrote    {}", path.display());
        }
    }
    Ok(())
}

fn build(models: &[&'static ModelEntry], args: &Args) -> Result<()> {
    let (epoch, source) = build_epoch(&workspace_root()).map_err(Error::Usage)?;
    let source = match source {
        EpochSource::SourceDateEpoch => "SOURCE_DATE_EPOCH",
        EpochSource::GitCommit => "last git commit",
        EpochSource::Fallback => "fixed fallback",
    };
    let stamp = xs_date_time(epoch).map_err(Error::Usage)?;
    // Validate everything before the (slow) library build.
    // per archive: (descriptor, version, XML, page); FMI 2.0 of a model with networks
    // sized for its default grid, and for every --grid
    let mut prepared = Vec::new();
    let check = |desc: &servo_model::fmus::FmuDescriptor| {
        docs::check(desc).map_err(|why| Error::Invalid {
            model: desc.info.model_identifier.to_string(),
            problems: vec![why],
        })
    };
    for m in models {
        let desc = describe_entry(m)?;
        check(&desc)?;
        let desc2 = describe_entry2(m)?;
        let (xml2, html2) = (
            packaged_xml(&desc2, epoch)?,
            docs::documentation(&desc2, FmiVersion::V2),
        );
        prepared.push((desc2, FmiVersion::V2, xml2, html2));
        for &g in &args.grids {
            let Some(e) = m.sized(g) else { continue };
            if e.grid == Some(servo_model::fmus::DEFAULT_GRID) {
                continue;
            }
            let d = describe_entry2(e)?;
            check(&d)?;
            let (x, h) = (
                packaged_xml(&d, epoch)?,
                docs::documentation(&d, FmiVersion::V2),
            );
            prepared.push((d, FmiVersion::V2, x, h));
        }
        let (xml3, html3) = (
            packaged_xml3(&desc, epoch)?,
            docs::documentation(&desc, FmiVersion::V3),
        );
        prepared.push((desc, FmiVersion::V3, xml3, html3));
    }
    let libs = libraries(args)?;
    let out = args.out.clone().unwrap_or_else(|| target_dir().join("fmu"));
    eprintln!("build-fmu: timestamp {stamp} ({source})");
    for (p, lib) in &libs {
        eprintln!("build-fmu: {:8} {}", p.name, lib.display());
    }
    let assets = assets_dir();
    let chosen: Vec<_> = libs.iter().map(|(p, _)| *p).collect();
    // FMI 2.0: the x86_64 set (linux64 with win64) and the aarch64 set apart (Platform::set);
    // FMI 3.0: every platform under its tuple in one archive, in <out>3
    let mut sets: Vec<(FmiVersion, PathBuf, Vec<&Platform>)> = archive_sets(&chosen)
        .into_iter()
        .map(|(_, set)| (FmiVersion::V2, set[0].set_dir(&out), set))
        .collect();
    sets.push((FmiVersion::V3, sibling_dir(&out, FMI3_SET), chosen.clone()));
    for (fmi, dir, set) in &sets {
        let set_libs: Vec<(&Platform, &Path)> = libs
            .iter()
            .filter(|(p, _)| set.contains(p))
            .map(|(p, l)| (*p, l.as_path()))
            .collect();
        for (desc, version, xml, html) in &prepared {
            if version != fmi {
                continue;
            }
            let id = desc.info.model_identifier;
            let icon = find_icon(&assets, id);
            let (path, size) = package_fmu(
                &FmuContents {
                    fmi: *fmi,
                    model_identifier: id,
                    model_description_xml: xml,
                    documentation: html,
                    libraries: &set_libs,
                    icon: icon.as_deref(),
                    epoch,
                },
                dir,
            )?;
            let names: Vec<_> = set_libs
                .iter()
                .map(|(p, _)| match fmi {
                    FmiVersion::V2 => p.name,
                    FmiVersion::V3 => p.tuple,
                })
                .collect();
            println!(
                "built    {} ({size} bytes, {}, GUID {})",
                path.display(),
                names.join("+"),
                desc.guid
            );
        }
    }
    Ok(())
}

fn run() -> Result<()> {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let Some(args) = parse_args(&argv)? else {
        print!("{USAGE}");
        return Ok(());
    };
    if args.build_libs {
        for (p, lib) in libraries(&args)? {
            println!("{} {}", p.name, lib.display());
        }
        return Ok(());
    }
    if let Some(path) = &args.write_docs {
        check_registry(MODELS)?;
        let descs = MODELS
            .iter()
            .map(describe_entry)
            .collect::<Result<Vec<_>>>()?;
        let v2 = MODELS
            .iter()
            .map(describe_entry2)
            .collect::<Result<Vec<_>>>()?;
        let text = build_fmu::fmus_md::fmus_md(&descs, &v2);
        std::fs::write(path, text).map_err(|e| Error::io("write", path, e))?;
        println!("wrote    {}", path.display());
        return Ok(());
    }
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
        assert_eq!(a.libs, [(&PLATFORMS[0], PathBuf::from("l.so"))]);
        assert!(parse("--help").unwrap().is_none());
        let a = parse("--platforms aarch64,linux64 --lib win64=w.dll --lib x.so --build-libs")
            .unwrap()
            .unwrap();
        let names: Vec<_> = a.platforms.unwrap().iter().map(|p| p.name).collect();
        assert_eq!(names, ["linux64", "aarch64"], "table order");
        let libs: Vec<_> = a.libs.iter().map(|(p, l)| (p.name, l.clone())).collect();
        assert_eq!(
            libs,
            [
                ("win64", PathBuf::from("w.dll")),
                ("linux64", "x.so".into())
            ]
        );
        assert!(a.build_libs);
    }

    /// A toolchain probe that knows only the given platforms.
    fn installed(names: &'static [&'static str]) -> impl Fn(&Platform) -> Vec<String> {
        move |p| {
            if names.contains(&p.name) {
                Vec::new()
            } else {
                vec![format!("{}-gcc", p.name)]
            }
        }
    }

    fn names(ps: &[&Platform]) -> Vec<&'static str> {
        ps.iter().map(|p| p.name).collect()
    }

    #[test]
    fn default_platforms_are_the_installed_ones_and_the_rest_is_named() {
        let a = parse("").unwrap().unwrap();
        let (all, note) =
            choose_platforms(&a, installed(&["linux64", "win64", "aarch64"])).unwrap();
        assert_eq!(names(&all), ["linux64", "win64", "aarch64"]);
        assert_eq!(note, None);
        let (some, note) = choose_platforms(&a, installed(&["linux64"])).unwrap();
        assert_eq!(names(&some), ["linux64"]);
        let note = note.expect("a line naming the skipped platforms");
        assert!(!note.contains('\n'), "one line: {note}");
        for needle in [
            "skipped",
            "win64 (missing win64-gcc)",
            "aarch64",
            TOOLCHAIN_SCRIPT,
        ] {
            assert!(note.contains(needle), "{needle:?} not in {note:?}");
        }
        // a --lib makes its platform available without the toolchain
        let a = parse("--lib aarch64=x.so").unwrap().unwrap();
        let (some, note) = choose_platforms(&a, installed(&["linux64"])).unwrap();
        assert_eq!(names(&some), ["linux64", "aarch64"]);
        assert!(note.unwrap().contains("win64"));
    }

    #[test]
    fn asking_for_a_missing_platform_fails_naming_the_script() {
        let a = parse("--platforms linux64,win64").unwrap().unwrap();
        let (ok, note) = choose_platforms(&a, installed(&["linux64", "win64"])).unwrap();
        assert_eq!((names(&ok), note), (vec!["linux64", "win64"], None));
        let e = choose_platforms(&a, installed(&["linux64", "aarch64"])).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("cannot build win64 (missing win64-gcc)")
                && msg.contains(TOOLCHAIN_SCRIPT),
            "{msg}"
        );
        assert!(
            !msg.contains("aarch64"),
            "only the asked-for platforms: {msg}"
        );
        // nothing at all available
        let a = parse("").unwrap().unwrap();
        assert!(choose_platforms(&a, installed(&[])).is_err());
        // a --lib for a platform that --platforms leaves out
        let a = parse("--platforms linux64 --lib win64=w.dll")
            .unwrap()
            .unwrap();
        assert!(matches!(
            choose_platforms(&a, installed(&["linux64", "win64"])),
            Err(Error::Usage(_))
        ));
    }

    #[test]
    fn rejects_bad_usage() {
        for bad in [
            "--out",
            "--only",
            "--only --check",
            "--frobnicate",
            "--check --write-xml d",
            "--check --build-libs",
            "--write-docs",
            "--write-docs f --check",
            "--platforms",
            "--platforms win32",
            "--platforms win64,win64",
            "--platforms ,",
            "--lib mac=x.dylib",
            "--lib a.so --lib linux64=b.so",
        ] {
            assert!(matches!(parse(bad), Err(Error::Usage(_))), "{bad}");
        }
    }
}
