//! The `.fmu` archive: reproducible bytes, exact entries, safe names. Uses a fake library
//! file, so no cargo build is needed.

mod common;

use build_fmu::docs::index_html;
use build_fmu::package::{archive, check_entry_name, find_icon, package_fmu, FmuContents};
use build_fmu::{packaged_xml, time};
use common::{scratch, toy};
use std::io::{Cursor, Read};
use std::path::Path;

const FAKE_SO: &[u8] = b"\x7fELF fake shared object for the packaging tests\n";
const EPOCH: i64 = 1_709_251_199; // 2024-02-29T23:59:59Z

struct Inputs {
    xml: String,
    html: String,
}

fn inputs(epoch: i64) -> Inputs {
    let desc = toy();
    Inputs {
        xml: packaged_xml(&desc, epoch).unwrap(),
        html: index_html(&desc),
    }
}

fn contents<'a>(
    i: &'a Inputs,
    lib: &'a Path,
    icon: Option<&'a Path>,
    epoch: i64,
) -> FmuContents<'a> {
    FmuContents {
        model_identifier: "Toy",
        model_description_xml: &i.xml,
        documentation_html: &i.html,
        library: lib,
        icon,
        epoch,
    }
}

fn fake_lib(dir: &Path) -> std::path::PathBuf {
    let p = dir.join("libservo_fmu.so");
    std::fs::write(&p, FAKE_SO).unwrap();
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
    assert_eq!(es[1].1, FAKE_SO);
    assert_eq!(es[2].1, i.html.as_bytes());
    // the specification the pages cite travels with them
    assert_eq!(es[4].1, build_fmu::docs::MODEL_MD.as_bytes());
    let model_html = String::from_utf8(es[3].1.clone()).unwrap();
    assert!(model_html.contains("[M13]") && model_html.contains("<h1>"));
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
fn documentation_is_self_contained_and_escaped() {
    let desc = toy();
    let h = index_html(&desc);
    assert!(h.starts_with("<!DOCTYPE html>"));
    for v in &desc.variables {
        assert!(
            h.contains(&format!("<td class=\"mono\">{}</td>", v.meta.name)),
            "{}",
            v.meta.name
        );
    }
    assert!(h.contains("A toy &lt;gain&gt; &amp; &quot;friends&quot; &#39;quoted&#39;"));
    assert!(h.contains("Command &lt;u&gt; &amp; &quot;co&quot; &#39;x&#39; [M1]"));
    assert!(
        h.contains("<p>y = k&nbsp;u</p>"),
        "documentation_html is inserted as HTML"
    );
    for external in ["http:", "https:", "<link", "src=", "<script"] {
        assert!(!h.contains(external), "external asset {external}");
    }
    assert!(h.contains(&desc.guid));
}
