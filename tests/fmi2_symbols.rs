//! The shipped libraries export exactly the 44 FMI 2.0 functions (CS and ME) and the 75 FMI 3.0 ones and depend on nothing
//! beyond the platform's C runtime (checklist sections 0-1; importers.md section 4):
//!
//! - linux64 and aarch64 `.so`: dynamic symbols and NEEDED entries (`readelf`), every
//!   undefined symbol versioned by glibc/libgcc, and the glibc version floor;
//! - win64 `.dll`: export and import tables (`x86_64-w64-mingw32-objdump -p`): only Windows
//!   system DLLs (libgcc and winpthread are linked statically).
//!
//! The cross libraries are built by `build-fmu --build-libs` (Debian's rustc-web; needs
//! `bash scripts/cross-toolchain.sh`). Without the cross toolchain these tests print
//! `SKIPPED` with the reason and return, except under CI (`CI=true`), where the toolchain
//! is required and its absence fails them. Linux host only.
#![cfg(target_os = "linux")]

use servo_fmu::fmi2::exports::EXPORTED_FUNCTIONS;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, OnceLock};

/// The glibc version floor of the `.so` files, as stated in the README ("Platforms"): no
/// symbol needs a newer glibc than this.
const GLIBC_FLOOR: (u32, u32) = (2, 34);

/// target/<profile> of this test binary (target/<profile>/deps/<test>).
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary path");
    exe.parent()
        .and_then(|deps| deps.parent())
        .expect("target/<profile>/deps/<test>")
        .to_path_buf()
}

fn is_release() -> bool {
    profile_dir().file_name().is_some_and(|p| p == "release")
}

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml")
}

/// The host library: target/<profile>/libservo_fmu.so, brought up to date with `cargo
/// build --lib` (cargo decides what is stale: a library left by an older build must not
/// be checked).
fn host_library() -> PathBuf {
    static BUILT: OnceLock<PathBuf> = OnceLock::new();
    BUILT
        .get_or_init(|| {
            let so = profile_dir().join("libservo_fmu.so");
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            let mut cmd = Command::new(cargo);
            cmd.args(["build", "--lib", "--manifest-path"])
                .arg(manifest());
            if is_release() {
                cmd.arg("--release");
            }
            let status = cmd.status().expect("run cargo build --lib");
            assert!(status.success(), "cargo build --lib failed");
            assert!(so.exists(), "{} not found", so.display());
            so
        })
        .clone()
}

/// A cross library (`win64`, `aarch64`), always a release build: `build-fmu --build-libs
/// --platforms P` builds it (or finds it up to date) and prints `P <path>`.
fn cross_library(platform: &'static str) -> Option<PathBuf> {
    static BUILT: OnceLock<Mutex<BTreeMap<&'static str, PathBuf>>> = OnceLock::new();
    let built = BUILT.get_or_init(Default::default);
    let mut built = built.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(p) = built.get(platform) {
        return Some(p.clone());
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.args(["run", "-q", "-p", "build-fmu", "--manifest-path"])
        .arg(manifest());
    if is_release() {
        cmd.arg("--release");
    }
    cmd.args(["--", "--build-libs", "--platforms", platform]);
    let out = cmd.output().expect("run build-fmu --build-libs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    let ci = std::env::var("CI").is_ok_and(|v| v == "true");
    if !out.status.success() && stderr.contains("cannot build") && stderr.contains("missing") && !ci
    {
        // build-fmu names what is missing; outside CI that is a skip, not a pass
        eprintln!("SKIPPED: {platform} library: {}", stderr.trim());
        return None;
    }
    assert!(
        out.status.success(),
        "build-fmu --build-libs --platforms {platform} failed:\n{}",
        stderr
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let path = stdout
        .lines()
        .find_map(|l| l.strip_prefix(platform)?.strip_prefix(' '))
        .map(PathBuf::from)
        .unwrap_or_else(|| panic!("no '{platform} <path>' line in:\n{stdout}"));
    assert!(path.is_file(), "{} not found", path.display());
    built.insert(platform, path.clone());
    Some(path)
}

fn tool(name: &str, args: &[&str], file: &Path) -> String {
    let out = Command::new(name)
        .args(args)
        .arg(file)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {name}: {e} (bash scripts/cross-toolchain.sh)"));
    assert!(
        out.status.success(),
        "{name} {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8 output")
}

/// The exported names are exactly the 44 FMI 2.0 functions (CS and ME) and the 75 of the
/// FMI 3.0 headers.
fn assert_exactly_fmi2(platform: &str, exported: &[String]) {
    let mut fmi2 = BTreeSet::new();
    for name in exported {
        assert!(
            fmi2.insert(name.clone()),
            "{platform}: {name} exported twice"
        );
    }
    let expected: BTreeSet<String> = EXPORTED_FUNCTIONS
        .iter()
        .chain(servo_fmu::fmi3::EXPORTED_FUNCTIONS.iter())
        .map(|s| s.to_string())
        .collect();
    // FMI 2.0: 25 common + 9 Co-Simulation + 10 Model Exchange; FMI 3.0: the headers' 75
    assert_eq!(expected.len(), 44 + 75);
    let missing: Vec<_> = expected.difference(&fmi2).collect();
    // anything else (Rust cdylibs export only #[no_mangle] items) a host could trip over
    let extra: Vec<_> = fmi2.difference(&expected).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "{platform}: missing {missing:?}, extra exports {extra:?}"
    );
}

/// One dynamic symbol of an ELF file (`readelf --dyn-syms -W`).
struct ElfSymbol {
    kind: String,
    bind: String,
    defined: bool,
    /// name, with `@VERSION` when versioned
    name: String,
}

fn elf_dynamic_symbols(so: &Path) -> Vec<ElfSymbol> {
    let text = tool("readelf", &["--dyn-syms", "-W"], so);
    let mut out = Vec::new();
    for line in text.lines() {
        // Num: Value Size Type Bind Vis Ndx Name [(version index)]
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 8 || !f[0].ends_with(':') || f[0] == "Num:" {
            continue;
        }
        if f[7].is_empty() {
            continue;
        }
        out.push(ElfSymbol {
            kind: f[3].into(),
            bind: f[4].into(),
            defined: f[6] != "UND",
            name: f[7].into(),
        });
    }
    assert!(!out.is_empty(), "no dynamic symbols parsed from:\n{text}");
    out
}

fn check_elf_exports(platform: &str, so: &Path) {
    let syms = elf_dynamic_symbols(so);
    let mut exported = Vec::new();
    for s in syms.iter().filter(|s| s.defined && s.bind != "LOCAL") {
        if s.name.starts_with("fmi2") {
            assert_eq!(
                s.kind, "FUNC",
                "{platform}: {} should be a function",
                s.name
            );
        }
        exported.push(s.name.split('@').next().unwrap_or(&s.name).to_owned());
    }
    assert_exactly_fmi2(platform, &exported);
}

/// NEEDED entries only of the C runtime; every undefined symbol versioned by glibc/libgcc
/// (or weak); returns the highest GLIBC_x.y version needed.
fn check_elf_dependencies(platform: &str, so: &Path) -> (u32, u32) {
    const ALLOWED: &[&str] = &[
        "libc.so.6",
        "libm.so.6",
        "libdl.so.2",
        "libpthread.so.0",
        "libgcc_s.so.1",
        "ld-linux-x86-64.so.2",
        "ld-linux-aarch64.so.1",
    ];
    let dynamic = tool("readelf", &["-d", "-W"], so);
    let needed: Vec<String> = dynamic
        .lines()
        .filter(|l| l.contains("(NEEDED)"))
        .filter_map(|l| {
            l.split('[')
                .nth(1)
                .and_then(|r| r.split(']').next())
                .map(str::to_owned)
        })
        .collect();
    assert!(
        !needed.is_empty(),
        "{platform}: no NEEDED entries parsed from:\n{dynamic}"
    );
    for n in &needed {
        assert!(
            ALLOWED.contains(&n.as_str()),
            "{platform}: unexpected dependency {n} (NEEDED: {needed:?})"
        );
    }
    let mut floor = (0, 0);
    let mut count = 0;
    for s in elf_dynamic_symbols(so).iter().filter(|s| !s.defined) {
        count += 1;
        let version = s
            .name
            .split_once('@')
            .map(|(_, v)| v.trim_start_matches('@'));
        let versioned = version.is_some_and(|v| v.starts_with("GLIBC_") || v.starts_with("GCC_"));
        assert!(
            versioned || s.bind == "WEAK",
            "{platform}: undefined symbol outside the C runtime: {}",
            s.name
        );
        if let Some(v) = version.and_then(|v| v.strip_prefix("GLIBC_")) {
            let mut parts = v.split('.').map(|p| p.parse::<u32>());
            if let (Some(Ok(major)), Some(Ok(minor))) = (parts.next(), parts.next()) {
                floor = floor.max((major, minor));
            } else {
                panic!("{platform}: unexpected glibc version in {}", s.name);
            }
        }
    }
    assert!(
        count > 0,
        "{platform}: no undefined symbols at all (malloc?)"
    );
    floor
}

fn check_glibc_floor(platform: &str, floor: (u32, u32)) {
    println!("{platform}: needs glibc >= {}.{}", floor.0, floor.1);
    assert!(
        floor <= GLIBC_FLOOR && floor >= (2, 2),
        "{platform}: needs glibc {}.{}, the README states {}.{}",
        floor.0,
        floor.1,
        GLIBC_FLOOR.0,
        GLIBC_FLOOR.1
    );
}

#[test]
fn linux64_exports_exactly_the_fmi2_and_fmi3_functions() {
    check_elf_exports("linux64", &host_library());
}

#[test]
fn linux64_depends_only_on_the_c_runtime() {
    let floor = check_elf_dependencies("linux64", &host_library());
    check_glibc_floor("linux64", floor);
}

#[test]
fn aarch64_exports_exactly_the_fmi2_and_fmi3_functions() {
    let Some(so) = cross_library("aarch64") else {
        return;
    };
    let header = tool("readelf", &["-h"], &so);
    assert!(header.contains("AArch64"), "not an AArch64 ELF:\n{header}");
    check_elf_exports("aarch64", &so);
}

#[test]
fn aarch64_depends_only_on_the_c_runtime() {
    let Some(so) = cross_library("aarch64") else {
        return;
    };
    let floor = check_elf_dependencies("aarch64", &so);
    check_glibc_floor("aarch64", floor);
}

/// Import table (DLL -> functions) and export names of a PE file.
fn pe_tables(dll: &Path) -> (BTreeMap<String, BTreeSet<String>>, Vec<String>) {
    let text = tool("x86_64-w64-mingw32-objdump", &["-p"], dll);
    let mut imports: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut exports = Vec::new();
    enum Section {
        None,
        Import(String),
        Export,
    }
    let mut section = Section::None;
    for line in text.lines() {
        let s = line.trim();
        if let Some(name) = s.strip_prefix("DLL Name:") {
            let name = name.trim().to_ascii_lowercase();
            imports.entry(name.clone()).or_default();
            section = Section::Import(name);
        } else if s.starts_with("[Ordinal/Name Pointer] Table") {
            section = Section::Export;
        } else if s.is_empty() || s.starts_with("The ") || s.starts_with("PE File Base") {
            if !matches!(section, Section::Import(_)) || s.starts_with("The ") {
                section = Section::None;
            }
        } else {
            match &section {
                // "vma:  Hint/Ord  Member-Name  Bound-To" rows: hex, hint, name
                Section::Import(dll) => {
                    let f: Vec<&str> = s.split_whitespace().collect();
                    if f.len() >= 3 && u64::from_str_radix(f[0], 16).is_ok() {
                        if let Ok(_hint) = f[1].parse::<u32>() {
                            imports.get_mut(dll).unwrap().insert(f[2].to_owned());
                        }
                    }
                }
                // "[   0] +base[   1] 0000 fmi2CancelStep"
                Section::Export => {
                    if let Some(name) = s.rsplit(' ').next().filter(|_| s.starts_with('[')) {
                        exports.push(name.to_owned());
                    }
                }
                Section::None => {}
            }
        }
    }
    (imports, exports)
}

#[test]
fn win64_exports_exactly_the_fmi2_and_fmi3_functions() {
    let Some(dll) = cross_library("win64") else {
        return;
    };
    let (_, exports) = pe_tables(&dll);
    assert_exactly_fmi2("win64", &exports);
}

#[test]
fn win64_imports_only_windows_system_dlls() {
    // system DLLs of Windows 10 and newer; libgcc_s_seh-1.dll and libwinpthread-1.dll (which a
    // host would not have) must not appear: they are linked statically
    const SYSTEM: &[&str] = &[
        "kernel32.dll",
        "ntdll.dll",
        "msvcrt.dll",
        "userenv.dll",
        "ws2_32.dll",
        "advapi32.dll",
        "bcryptprimitives.dll",
        "api-ms-win-core-synch-l1-2-0.dll",
    ];
    let Some(dll) = cross_library("win64") else {
        return;
    };
    let (imports, _) = pe_tables(&dll);
    assert!(
        imports.contains_key("kernel32.dll"),
        "no import table parsed: {imports:?}"
    );
    let names: Vec<&String> = imports.keys().collect();
    println!("win64 imports: {names:?}");
    for (dll, functions) in &imports {
        assert!(
            SYSTEM.contains(&dll.as_str()),
            "win64: imports {dll} ({} functions), not a Windows system DLL",
            functions.len()
        );
        assert!(!functions.is_empty(), "win64: nothing parsed for {dll}");
    }
}
