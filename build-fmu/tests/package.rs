//! The `.fmu` archive: reproducible bytes, exact entries, safe names, the platform table
//! and its selection. Uses fake library files (valid headers only), so no cargo build is
//! needed.

mod common;

use build_fmu::docs::{documentation, index_html, index_html_for};
use build_fmu::package::{
    archive, archive_sets, check_entry_name, find_icon, package_fmu, parse_platforms, sibling_dir,
    BinaryFormat, FmiVersion, FmuContents, Platform, AARCH64, FMI3_SET, LINUX64, PLATFORMS,
    TOOLCHAIN_SCRIPT, WIN64,
};
use build_fmu::{packaged_xml, packaged_xml3, time};
use common::{scratch, toy, toy3};
use std::io::{Cursor, Read};
use std::path::{Path, PathBuf};
use std::process::Command;

/// An ELF header (64-bit, little endian, shared object) with this `e_machine`, then text.
fn fake_elf(machine: u16) -> Vec<u8> {
    let mut b = b"\x7fELF\x02\x01\x01\0\0\0\0\0\0\0\0\0\x03\0".to_vec();
    b.extend_from_slice(&machine.to_le_bytes());
    b.extend_from_slice(b" fake shared object for the packaging tests\n");
    b
}

/// An MZ stub pointing at a PE header with this machine, then text.
fn fake_pe(machine: u16) -> Vec<u8> {
    let mut b = vec![0u8; 0x40];
    b[..2].copy_from_slice(b"MZ");
    b[0x3c..0x40].copy_from_slice(&0x40u32.to_le_bytes());
    b.extend_from_slice(b"PE\0\0");
    b.extend_from_slice(&machine.to_le_bytes());
    b.extend_from_slice(b" fake DLL for the packaging tests\n");
    b
}
const EPOCH: i64 = 1_709_251_199; // 2024-02-29T23:59:59Z

struct Inputs {
    xml: String,
    html: String,
    docs: Vec<(String, Vec<u8>)>,
}

fn inputs(epoch: i64) -> Inputs {
    let desc = toy();
    Inputs {
        xml: packaged_xml(&desc, epoch).unwrap(),
        html: index_html(&desc),
        docs: documentation(&desc, FmiVersion::V2),
    }
}

fn inputs3(epoch: i64) -> Inputs {
    let desc = toy3();
    Inputs {
        xml: packaged_xml3(&desc, epoch).unwrap(),
        html: index_html_for(&desc, FmiVersion::V3),
        docs: documentation(&desc, FmiVersion::V3),
    }
}

/// The archive contents with these libraries (a leaked slice: tests only).
fn contents_with<'a>(
    i: &'a Inputs,
    libs: &[(&'static Platform, PathBuf)],
    icon: Option<&'a Path>,
    epoch: i64,
) -> FmuContents<'a> {
    contents_for(FmiVersion::V2, i, libs, icon, epoch)
}

/// The archive contents of FMI version `fmi` with these libraries.
fn contents_for<'a>(
    fmi: FmiVersion,
    i: &'a Inputs,
    libs: &[(&'static Platform, PathBuf)],
    icon: Option<&'a Path>,
    epoch: i64,
) -> FmuContents<'a> {
    let libs: Vec<(&Platform, &Path)> = libs
        .iter()
        .map(|(p, l)| (*p, &*Box::leak(l.clone().into_boxed_path())))
        .collect();
    FmuContents {
        fmi,
        model_identifier: "Toy",
        model_description_xml: &i.xml,
        documentation: &i.docs,
        libraries: Box::leak(libs.into_boxed_slice()),
        icon,
        epoch,
    }
}

/// The archive contents with the linux64 library `lib` only.
fn contents<'a>(
    i: &'a Inputs,
    lib: &'a Path,
    icon: Option<&'a Path>,
    epoch: i64,
) -> FmuContents<'a> {
    contents_with(i, &[(&LINUX64, lib.to_path_buf())], icon, epoch)
}

fn fake_lib(dir: &Path) -> PathBuf {
    let p = dir.join("libservo_fmu.so");
    std::fs::write(&p, fake_elf(62)).unwrap();
    p
}

fn fake_dll(dir: &Path) -> PathBuf {
    let p = dir.join("servo_fmu.dll");
    std::fs::write(&p, fake_pe(0x8664)).unwrap();
    p
}

fn fake_aarch64(dir: &Path) -> PathBuf {
    let p = dir.join("libservo_fmu-aarch64.so");
    std::fs::write(&p, fake_elf(183)).unwrap();
    p
}

#[test]
fn packaging_twice_gives_identical_bytes() {
    let root = scratch("reproducible");
    let lib = fake_lib(&root);
    let (a, b) = (root.join("a"), root.join("b"));
    // Inputs are regenerated for each build, as two separate runs would do.
    let ia = inputs(EPOCH);
    let (pa, sa) = package_fmu(&contents(&ia, &lib, None, EPOCH), &a).unwrap();
    let ib = inputs(EPOCH);
    let (pb, sb) = package_fmu(&contents(&ib, &lib, None, EPOCH), &b).unwrap();
    assert_eq!(pa.file_name().unwrap(), "Toy.fmu");
    let (ba, bb) = (std::fs::read(&pa).unwrap(), std::fs::read(&pb).unwrap());
    assert_eq!(sa, ba.len() as u64);
    assert_eq!(sa, sb);
    assert!(ba == bb, "the two archives differ");
    // and the epoch is what makes them differ otherwise
    let other = inputs(EPOCH + 86_400);
    let bc = archive(&contents(&other, &lib, None, EPOCH + 86_400)).unwrap();
    assert_ne!(ba, bc);
    // no temporary file left behind
    let left: Vec<_> = std::fs::read_dir(&a)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, ["Toy.fmu"]);
}

/// One archive entry as read back: name, data, unix mode, compression, mtime.
type Entry = (
    String,
    Vec<u8>,
    Option<u32>,
    zip::CompressionMethod,
    zip::DateTime,
);

/// Every entry, in archive order.
fn entries(bytes: Vec<u8>) -> Vec<Entry> {
    let mut z = zip::ZipArchive::new(Cursor::new(bytes)).expect("valid zip");
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            (
                f.name().to_string(),
                data,
                f.unix_mode(),
                f.compression(),
                f.last_modified().unwrap_or_default(),
            )
        })
        .collect()
}

#[test]
fn archive_has_exactly_the_expected_entries() {
    let root = scratch("entries");
    let lib = fake_lib(&root);
    let i = inputs(EPOCH);
    let es = entries(archive(&contents(&i, &lib, None, EPOCH)).unwrap());
    let names: Vec<_> = es.iter().map(|e| e.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "binaries/linux64/Toy.so",
            "documentation/index.html",
            "documentation/model.html",
            "documentation/model.md"
        ]
    );
    assert_eq!(es[0].1, i.xml.as_bytes());
    assert_eq!(es[1].1, fake_elf(62));
    assert_eq!(es[2].1, i.html.as_bytes());
    // the specification the pages cite travels with them
    assert_eq!(es[4].1, build_fmu::docs::MODEL_MD.as_bytes());
    let model_html = String::from_utf8(es[3].1.clone()).unwrap();
    assert!(model_html.contains("id=\"M13\"") && model_html.contains("<h1 id="));
    let stamp = time::zip_date_time(EPOCH);
    for (name, _, mode, method, mtime) in &es {
        check_entry_name(name).unwrap();
        assert!(!name.contains('\\') && !name.starts_with('/') && !name.contains(".."));
        assert_eq!(mode.map(|m| m & 0o777), Some(0o644), "{name}");
        assert_eq!(*method, zip::CompressionMethod::Deflated, "{name}");
        assert_eq!(mtime, &stamp, "{name}");
    }
    let (y, mo, d, h, mi) = (
        stamp.year(),
        stamp.month(),
        stamp.day(),
        stamp.hour(),
        stamp.minute(),
    );
    assert_eq!((y, mo, d, h, mi), (2024, 2, 29, 23, 59));
    // the shipped XML carries the same epoch as the zip entries
    assert!(i
        .xml
        .contains("generationDateAndTime=\"2024-02-29T23:59:59Z\""));
}

#[test]
fn icon_is_included_as_model_png() {
    let root = scratch("icon");
    let lib = fake_lib(&root);
    let assets = root.join("assets");
    std::fs::create_dir_all(&assets).unwrap();
    assert_eq!(find_icon(&assets, "Toy"), None);
    std::fs::write(assets.join("model.png"), b"generic").unwrap();
    assert_eq!(find_icon(&assets, "Toy"), Some(assets.join("model.png")));
    std::fs::write(assets.join("Toy.png"), b"specific").unwrap();
    let icon = find_icon(&assets, "Toy").unwrap();
    assert_eq!(icon, assets.join("Toy.png"));
    let i = inputs(EPOCH);
    let es = entries(archive(&contents(&i, &lib, Some(&icon), EPOCH)).unwrap());
    let names: Vec<_> = es.iter().map(|e| e.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "model.png",
            "binaries/linux64/Toy.so",
            "documentation/index.html",
            "documentation/model.html",
            "documentation/model.md"
        ]
    );
    assert_eq!(es[1].1, b"specific");
}

#[test]
fn unsafe_entry_names_are_rejected() {
    for ok in [
        "modelDescription.xml",
        "binaries/linux64/A_b-1.so",
        "documentation/index.html",
    ] {
        assert!(check_entry_name(ok).is_ok(), "{ok}");
    }
    for bad in [
        "",
        "/etc/passwd",
        "../x",
        "a/../b",
        "a/./b",
        "./a",
        "a//b",
        "a/",
        "a\\b",
        "C:/x",
        "a b",
        "ä",
    ] {
        assert!(check_entry_name(bad).is_err(), "{bad:?} accepted");
    }
    let root = scratch("unsafe");
    let e = build_fmu::package::zip_entries(&[("../evil".into(), vec![1])], EPOCH).unwrap_err();
    assert!(e.to_string().contains("unsafe archive entry name"), "{e}");
    let _ = root;
}

#[test]
fn missing_library_is_a_clear_error() {
    let root = scratch("missing");
    let i = inputs(EPOCH);
    let lib = root.join("nope.so");
    let e = package_fmu(&contents(&i, &lib, None, EPOCH), &root.join("out")).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("cannot read the library") && msg.contains("nope.so"),
        "{msg}"
    );
    assert!(!root.join("out").join("Toy.fmu").exists());

    let junk = root.join("junk.so");
    std::fs::write(&junk, b"not a library").unwrap();
    let msg = package_fmu(&contents(&i, &junk, None, EPOCH), &root.join("out"))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("not an ELF shared object"), "{msg}");
}

#[test]
fn win64_dll_sits_next_to_the_linux64_so_reproducibly() {
    let root = scratch("win64");
    let (so, dll) = (fake_lib(&root), fake_dll(&root));
    let i = inputs(EPOCH);
    // given in any order, packed in table order
    let libs = [(&WIN64, dll.clone()), (&LINUX64, so.clone())];
    let bytes = archive(&contents_with(&i, &libs, None, EPOCH)).unwrap();
    let es = entries(bytes.clone());
    let names: Vec<_> = es.iter().map(|e| e.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "binaries/linux64/Toy.so",
            "binaries/win64/Toy.dll",
            "documentation/index.html",
            "documentation/model.html",
            "documentation/model.md",
        ]
    );
    assert_eq!(es[1].1, fake_elf(62));
    assert_eq!(es[2].1, fake_pe(0x8664));
    let again = archive(&contents_with(&inputs(EPOCH), &libs[..], None, EPOCH)).unwrap();
    assert!(bytes == again, "two builds differ");
    let reversed = [(&LINUX64, so), (&WIN64, dll)];
    let third = archive(&contents_with(&inputs(EPOCH), &reversed, None, EPOCH)).unwrap();
    assert!(
        bytes == third,
        "the order of --lib arguments changes the bytes"
    );
}

#[test]
fn a_library_of_the_wrong_machine_or_format_is_refused() {
    let root = scratch("machine");
    let (so, dll, arm) = (fake_lib(&root), fake_dll(&root), fake_aarch64(&root));
    let i = inputs(EPOCH);
    for (platform, lib, needle) in [
        (&LINUX64, &arm, "ELF machine 0xb7, expected 0x3e"),
        (&AARCH64, &so, "ELF machine 0x3e, expected 0xb7"),
        (&WIN64, &so, "not a PE/COFF DLL"),
        (&LINUX64, &dll, "not an ELF shared object"),
    ] {
        let msg = archive(&contents_with(&i, &[(platform, lib.clone())], None, EPOCH))
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains(needle) && msg.contains(platform.name),
            "{}: {msg}",
            platform.name
        );
    }
    // a truncated PE header
    let stub = root.join("stub.dll");
    std::fs::write(&stub, b"MZ").unwrap();
    let msg = archive(&contents_with(&i, &[(&WIN64, stub)], None, EPOCH))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("truncated PE header"), "{msg}");
    assert!(BinaryFormat::Pe { machine: 0x8664 }
        .check(&fake_pe(0x8664))
        .is_ok());
    // linux64 and aarch64 are separate FMI 2.0 archive sets (fmpy loads binaries/linux64
    // on aarch64 too): never in one FMI 2.0 archive
    let msg = archive(&contents_with(
        &i,
        &[(&LINUX64, so), (&AARCH64, arm)],
        None,
        EPOCH,
    ))
    .unwrap_err()
    .to_string();
    assert!(msg.contains("separate FMI 2.0 archives"), "{msg}");
    let msg = archive(&contents_with(&i, &[], None, EPOCH))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("no library"), "{msg}");
}

#[test]
fn platform_table_and_archive_sets() {
    let names: Vec<_> = PLATFORMS.iter().map(|p| p.name).collect();
    assert_eq!(names, ["linux64", "win64", "aarch64"]);
    let v2 = FmiVersion::V2;
    let v3 = FmiVersion::V3;
    assert_eq!(
        WIN64.entry_name("ServoLoop", v2),
        "binaries/win64/ServoLoop.dll"
    );
    // FMI 2.0.4 section 2.3: platforms beyond x86 use the FMI 3.0 platform tuple
    assert_eq!(
        AARCH64.entry_name("ServoLoop", v2),
        "binaries/aarch64-linux/ServoLoop.so"
    );
    // FMI 3.0 platform tuples (FMI 3.0 section 2.5.1.4)
    let tuples: Vec<_> = PLATFORMS.iter().map(|p| p.entry_name("S", v3)).collect();
    assert_eq!(
        tuples,
        [
            "binaries/x86_64-linux/S.so",
            "binaries/x86_64-windows/S.dll",
            "binaries/aarch64-linux/S.so"
        ]
    );
    for p in PLATFORMS {
        check_entry_name(&p.entry_name("A_b-1", v2)).unwrap();
        check_entry_name(&p.entry_name("A_b-1", v3)).unwrap();
    }
    assert_eq!(v2.icon_entry(), "model.png");
    assert_eq!(v3.icon_entry(), "terminalsAndIcons/icon.png");
    let out = Path::new("target").join("fmu");
    assert_eq!(LINUX64.set_dir(&out), out);
    assert_eq!(WIN64.set_dir(&out), out);
    assert_eq!(
        AARCH64.set_dir(&out),
        Path::new("target").join("fmu-aarch64")
    );
    assert_eq!(AARCH64.set_dir(Path::new("/")), Path::new("/fmu-aarch64"));
    assert_eq!(
        sibling_dir(&out, FMI3_SET),
        Path::new("target").join("fmu3")
    );
    assert_eq!(sibling_dir(&out, ""), out);

    let all = parse_platforms("aarch64 , win64,linux64").unwrap();
    let sets = archive_sets(&all);
    let sets: Vec<(&str, Vec<&str>)> = sets
        .iter()
        .map(|(s, ps)| (*s, ps.iter().map(|p| p.name).collect()))
        .collect();
    assert_eq!(
        sets,
        [
            ("", vec!["linux64", "win64"]),
            ("-aarch64", vec!["aarch64"])
        ]
    );
    let only_arm = archive_sets(&parse_platforms("aarch64").unwrap());
    assert_eq!(only_arm.len(), 1);
    assert_eq!(only_arm[0].0, "-aarch64");
    for bad in ["", ",", "linux32", "win64,win64", "Win64"] {
        assert!(parse_platforms(bad).is_err(), "{bad:?} accepted");
    }
}

/// Runs the build-fmu binary with a cross cargo that does not exist (as on a machine
/// without the cross toolchain).
fn build_fmu_without_cross_toolchain(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_build-fmu"))
        .args(args)
        .env("SERVO_CROSS_CARGO", "/nonexistent/cargo")
        .env("SOURCE_DATE_EPOCH", EPOCH.to_string())
        .output()
        .expect("run build-fmu")
}

/// By default the platforms without a toolchain are skipped in one line naming them, the
/// cross cargo and the script; the archives carry the platform that has one (here only
/// linux64, given by --lib), and the FMI 3.0 archive only x86_64-linux.
#[test]
fn missing_toolchains_are_skipped_by_default() {
    let root = scratch("selection-default");
    let so = fake_lib(&root);
    let so_arg = format!("linux64={}", so.display());
    let out_dir = root.join("fmu");
    let out_arg = out_dir.display().to_string();
    let r = build_fmu_without_cross_toolchain(&["--out", &out_arg, "--lib", &so_arg]);
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(r.status.success(), "{stderr}");
    let skipped: Vec<_> = stderr.lines().filter(|l| l.contains("skipped")).collect();
    assert_eq!(skipped.len(), 1, "{stderr}");
    for needle in ["win64", "aarch64", "/nonexistent/cargo", TOOLCHAIN_SCRIPT] {
        assert!(skipped[0].contains(needle), "{needle:?} in {skipped:?}");
    }
    let z = std::fs::read(out_dir.join("ServoLoop.fmu")).unwrap();
    let names: Vec<_> = entries(z).into_iter().map(|e| e.0).collect();
    assert!(names.contains(&"binaries/linux64/ServoLoop.so".to_string()));
    assert!(!names.iter().any(|n| n.contains("win64")), "{names:?}");
    assert!(!root.join("fmu-aarch64").exists());
    // x86_64-linux only, in <out>3
    let one = entries(std::fs::read(root.join("fmu3").join("ServoLoop.fmu")).unwrap());
    let bins: Vec<_> = one
        .iter()
        .map(|e| e.0.as_str())
        .filter(|n| n.starts_with("binaries/"))
        .collect();
    assert_eq!(bins, ["binaries/x86_64-linux/ServoLoop.so"]);
}

/// A platform asked for without its toolchain: an error naming the platform and the
/// script, nothing built.
#[test]
fn a_missing_toolchain_asked_for_fails_naming_the_platform_and_the_script() {
    let root = scratch("selection-asked");
    let so = fake_lib(&root);
    let so_arg = format!("linux64={}", so.display());
    let out2 = root.join("fmu2").display().to_string();
    let r = build_fmu_without_cross_toolchain(&[
        "--out",
        &out2,
        "--lib",
        &so_arg,
        "--platforms",
        "linux64,win64",
    ]);
    let stderr = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success());
    assert!(
        stderr.contains("cannot build win64") && stderr.contains(TOOLCHAIN_SCRIPT),
        "{stderr}"
    );
    assert!(!root.join("fmu2").exists());
}

/// The aarch64 set in `arm_dir`: one archive whose name and binaries folder no x86_64
/// tool takes for its own, with the aarch64 library only.
fn assert_aarch64_set(arm_dir: &Path) {
    let arm_names: Vec<_> = std::fs::read_dir(arm_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(arm_names, ["ServoLoop-aarch64-linux.fmu"]);
    let arm = entries(std::fs::read(arm_dir.join("ServoLoop-aarch64-linux.fmu")).unwrap());
    let so_entry = arm
        .iter()
        .find(|e| e.0 == "binaries/aarch64-linux/ServoLoop.so")
        .expect("aarch64 .so in binaries/aarch64-linux");
    assert_eq!(so_entry.1, fake_elf(183));
    assert!(!arm
        .iter()
        .any(|e| e.0.contains("win64") || e.0.contains("linux64")));
}

/// The FMI 3.0 archive at `path`: all three libraries under their platform tuples, the
/// 3.0 description, the icon where 3.0 puts it, and the 3.0 documentation page.
fn assert_fmi3_archive_with_every_platform(path: &Path) {
    let v3 = entries(std::fs::read(path).unwrap());
    let bin = |name: &str| v3.iter().find(|e| e.0 == name).map(|e| e.1.clone());
    assert_eq!(
        bin("binaries/x86_64-linux/ServoLoop.so"),
        Some(fake_elf(62))
    );
    assert_eq!(
        bin("binaries/x86_64-windows/ServoLoop.dll"),
        Some(fake_pe(0x8664))
    );
    assert_eq!(
        bin("binaries/aarch64-linux/ServoLoop.so"),
        Some(fake_elf(183))
    );
    assert!(!v3.iter().any(|e| e.0.contains("linux64")));
    let md = String::from_utf8(bin("modelDescription.xml").unwrap()).unwrap();
    assert!(md.contains("fmiVersion=\"3.0\""), "{md:.300}");
    assert!(bin("terminalsAndIcons/icon.png").is_some() && bin("model.png").is_none());
    let page = String::from_utf8(bin("documentation/index.html").unwrap()).unwrap();
    // (the models' own documentation fragments may still name fmi2 functions)
    for needle in [
        "FMI 3.0 FMU",
        "instantiationToken",
        "fmi3GetFloat64",
        "eventIndicator[1]",
    ] {
        assert!(page.contains(needle), "{needle} not in the 3.0 page");
    }
}

/// A --lib counts as the platform's binary: the main set carries linux64 and win64,
/// aarch64 its own set, and FMI 3.0 one archive beside them with all three.
#[test]
fn given_libraries_count_as_their_platforms_binaries() {
    let root = scratch("selection-libs");
    let so = fake_lib(&root);
    let so_arg = format!("linux64={}", so.display());
    let dll_arg = format!("win64={}", fake_dll(&root).display());
    let arm_arg = format!("aarch64={}", fake_aarch64(&root).display());
    let out3 = root.join("all").display().to_string();
    let r = build_fmu_without_cross_toolchain(&[
        "--out",
        &out3,
        "--only",
        "ServoLoop",
        "--lib",
        &so_arg,
        "--lib",
        &dll_arg,
        "--lib",
        &arm_arg,
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let main: Vec<_> = entries(std::fs::read(root.join("all").join("ServoLoop.fmu")).unwrap())
        .into_iter()
        .map(|e| e.0)
        .collect();
    assert!(
        main.contains(&"binaries/win64/ServoLoop.dll".to_string()),
        "{main:?}"
    );
    assert_aarch64_set(&root.join("all-aarch64"));
    assert_fmi3_archive_with_every_platform(&root.join("all3").join("ServoLoop.fmu"));
    let stdout = String::from_utf8_lossy(&r.stdout);
    assert!(
        stdout.contains("x86_64-linux+x86_64-windows+aarch64-linux"),
        "{stdout}"
    );
}

#[test]
fn fmi3_archive_carries_every_platform_under_its_tuple_reproducibly() {
    let root = scratch("fmi3");
    let (so, dll, arm) = (fake_lib(&root), fake_dll(&root), fake_aarch64(&root));
    let icon = root.join("icon.png");
    std::fs::write(&icon, b"png").unwrap();
    let i = inputs3(EPOCH);
    // given in any order, packed in table order
    let libs = [(&AARCH64, arm), (&WIN64, dll), (&LINUX64, so)];
    let c = contents_for(FmiVersion::V3, &i, &libs, Some(&icon), EPOCH);
    let bytes = archive(&c).unwrap();
    let es = entries(bytes.clone());
    let names: Vec<_> = es.iter().map(|e| e.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "terminalsAndIcons/icon.png",
            "binaries/x86_64-linux/Toy.so",
            "binaries/x86_64-windows/Toy.dll",
            "binaries/aarch64-linux/Toy.so",
            "documentation/index.html",
            "documentation/model.html",
            "documentation/model.md",
        ]
    );
    assert_eq!(es[0].1, i.xml.as_bytes());
    assert_eq!(es[4].1, fake_elf(183));
    assert!(i
        .xml
        .contains("generationDateAndTime=\"2024-02-29T23:59:59Z\""));
    let again = archive(&contents_for(
        FmiVersion::V3,
        &inputs3(EPOCH),
        &libs,
        Some(&icon),
        EPOCH,
    ))
    .unwrap();
    assert!(bytes == again, "two builds differ");
    // the two Linux libraries cannot share an FMI 2.0 archive (the message says why)
    let c2 = contents_for(FmiVersion::V2, &i, &libs, None, EPOCH);
    let msg = archive(&c2).unwrap_err().to_string();
    assert!(msg.contains("binaries/linux64"), "{msg}");
}
