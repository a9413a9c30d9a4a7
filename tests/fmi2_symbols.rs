//! The built shared library exports exactly the 34 FMI 2.0 CS functions and depends on
//! nothing beyond the C runtime (checklist sections 0-1; importers.md section 4).
//! Needs `nm` and `readelf` (binutils); Linux only.
#![cfg(target_os = "linux")]

use servo_fmu::fmi2::exports::EXPORTED_FUNCTIONS;
use std::collections::BTreeSet;
use std::path::PathBuf;
use std::process::Command;

/// target/<profile>/libservo_fmu.so next to this test binary (target/<profile>/deps/..);
/// built with `cargo build --lib` if it is not there.
fn shared_library() -> PathBuf {
    let exe = std::env::current_exe().expect("test binary path");
    let profile_dir = exe
        .parent()
        .and_then(|deps| deps.parent())
        .expect("target/<profile>/deps/<test>")
        .to_path_buf();
    let so = profile_dir.join("libservo_fmu.so");
    if !so.exists() {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.args(["build", "--lib", "--manifest-path"])
            .arg(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"));
        if profile_dir.file_name().is_some_and(|p| p == "release") {
            cmd.arg("--release");
        }
        let status = cmd.status().expect("run cargo build --lib");
        assert!(status.success(), "cargo build --lib failed");
    }
    assert!(so.exists(), "{} not found", so.display());
    so
}

fn tool(name: &str, args: &[&str], so: &PathBuf) -> String {
    let out = Command::new(name)
        .args(args)
        .arg(so)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {name}: {e}"));
    assert!(
        out.status.success(),
        "{name} {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8 output")
}

#[test]
fn exports_exactly_the_44_fmi2_functions() {
    let so = shared_library();
    let nm = tool("nm", &["-D", "--defined-only"], &so);
    let mut fmi2 = BTreeSet::new();
    let mut others = Vec::new();
    for line in nm.lines() {
        let mut parts = line.split_whitespace().rev();
        let (Some(name), Some(kind)) = (parts.next(), parts.next()) else {
            continue;
        };
        if name.starts_with("fmi2") {
            assert_eq!(kind, "T", "{name} should be a text symbol: {line}");
            assert!(fmi2.insert(name.to_owned()), "{name} twice");
        } else {
            others.push(line.to_owned());
        }
    }
    let expected: BTreeSet<String> = EXPORTED_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(expected.len(), 44); // 25 common + 9 Co-Simulation + 10 Model Exchange
    let missing: Vec<_> = expected.difference(&fmi2).collect();
    let extra: Vec<_> = fmi2.difference(&expected).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "missing {missing:?}, extra {extra:?}"
    );
    // nothing else is exported either (Rust cdylibs export only #[no_mangle] items)
    assert!(others.is_empty(), "other exported symbols: {others:?}");
}

#[test]
fn depends_only_on_the_c_runtime() {
    let so = shared_library();
    const ALLOWED: &[&str] = &[
        "libc.so.6",
        "libm.so.6",
        "libdl.so.2",
        "libpthread.so.0",
        "libgcc_s.so.1",
        "ld-linux-x86-64.so.2",
        "ld-linux-aarch64.so.1",
    ];
    let dynamic = tool("readelf", &["-d", "-W"], &so);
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
        "no NEEDED entries parsed from:\n{dynamic}"
    );
    for n in &needed {
        assert!(
            ALLOWED.contains(&n.as_str()),
            "unexpected dependency {n} (NEEDED: {needed:?})"
        );
    }
    // every undefined symbol is versioned by glibc / libgcc, or weak
    let undefined = tool("nm", &["-D", "--undefined-only"], &so);
    let mut count = 0;
    for line in undefined.lines() {
        let mut parts = line.split_whitespace().rev();
        let (Some(name), Some(kind)) = (parts.next(), parts.next()) else {
            continue;
        };
        count += 1;
        let versioned = name.contains("@GLIBC_") || name.contains("@GCC_");
        let weak = matches!(kind, "w" | "v");
        assert!(
            versioned || weak,
            "undefined symbol outside the C runtime: {line}"
        );
    }
    assert!(
        count > 0,
        "nm found no undefined symbols at all (malloc?):\n{undefined}"
    );
}
