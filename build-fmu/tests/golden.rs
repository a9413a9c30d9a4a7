//! The committed `modelDescription/<modelIdentifier>.xml` files are exactly what the
//! generator produces for `servo_model::fmus::MODELS`, and every generated XML parses back
//! with the GUID the binary checks.

mod common;

use build_fmu::describe::parse_xml;
use build_fmu::{committed_xml_dir, describe_entry2, golden_xml, packaged_xml};
use servo_model::fmus::{find_by_guid, MODELS};
use std::path::Path;

const REGENERATE: &str = "cargo run -p build-fmu -- --write-xml modelDescription";

/// Compares generated XML with a committed file; the error names the first differing
/// line and the command that regenerates the file.
fn compare_golden(path: &Path, generated: &str) -> Result<(), String> {
    let committed = std::fs::read_to_string(path).map_err(|e| {
        format!(
            "{} cannot be read ({e}); generate it with: {REGENERATE}",
            path.display()
        )
    })?;
    if committed == generated {
        return Ok(());
    }
    let (mut c, mut g) = (committed.lines(), generated.lines());
    let mut line = 1;
    let hint = loop {
        match (c.next(), g.next()) {
            (Some(a), Some(b)) if a == b => line += 1,
            (a, b) => {
                break format!(
                    "first difference at line {line}:\n  committed: {}\n  generated: {}",
                    a.unwrap_or("<end of file>"),
                    b.unwrap_or("<end of file>")
                )
            }
        }
    };
    Err(format!(
        "{} is out of date: the variable table changed.\n{hint}\nIf the change is intended, \
         regenerate with: {REGENERATE} (and review the diff; the GUID changes with the interface)",
        path.display()
    ))
}

#[test]
fn committed_model_descriptions_are_up_to_date() {
    let dir = committed_xml_dir();
    let mut failures = Vec::new();
    for entry in MODELS {
        let desc = describe_entry2(entry).unwrap_or_else(|e| panic!("{e}"));
        let xml = golden_xml(&desc).unwrap_or_else(|e| panic!("{e}"));
        let path = dir.join(format!("{}.xml", entry.model_identifier));
        if let Err(e) = compare_golden(&path, &xml) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n\n"));
}

#[test]
fn no_orphan_committed_files() {
    let dir = committed_xml_dir();
    let Ok(rd) = std::fs::read_dir(&dir) else {
        assert!(
            MODELS.is_empty(),
            "{} is missing; run {REGENERATE}",
            dir.display()
        );
        return;
    };
    for f in rd {
        let name = f.unwrap().file_name().to_string_lossy().into_owned();
        let Some(id) = name.strip_suffix(".xml") else {
            continue;
        };
        assert!(
            MODELS.iter().any(|m| m.model_identifier == id),
            "modelDescription/{name} belongs to no model in servo_model::fmus::MODELS; delete it"
        );
    }
}

/// The FMI 2.0 archives: a model with networks is sized for its default grid (the plant's
/// states and three weights, at most 10 states), its GUID names that archive (and finds its
/// model), and other grids give their own archive, identifier and GUID.
#[test]
fn fmi2_archives_hold_the_states_their_grid_integrates() {
    for entry in MODELS {
        let desc = describe_entry2(entry).unwrap_or_else(|e| panic!("{e}"));
        let md = parse_xml(&golden_xml(&desc).unwrap()).unwrap();
        let states = md
            .model_variables
            .variables
            .iter()
            .filter(|v| v.real.as_ref().is_some_and(|r| r.derivative.is_some()))
            .count();
        assert!(states <= 10, "{}: {states} states", entry.model_identifier);
        assert_eq!(states, desc.me.states.len());
        let found = find_by_guid(&md.guid).expect("the archive's GUID is known");
        assert_eq!(found.model_identifier, entry.model_identifier);
        assert_eq!(found.new_model().me_grid().is_some(), entry.has_grid());
        if !entry.has_grid() {
            assert_eq!(md.guid, entry.guid());
            continue;
        }
        assert_ne!(md.guid, entry.guid(), "{}", entry.model_identifier);
        let sized = entry.sized([3, 3, 1]).expect("a 3 x 3 x 1 archive");
        let d = describe_entry2(sized).unwrap();
        let md3 = parse_xml(&golden_xml(&d).unwrap()).unwrap();
        let n = md3
            .model_variables
            .variables
            .iter()
            .filter(|v| v.real.as_ref().is_some_and(|r| r.derivative.is_some()))
            .count();
        assert_eq!(n, states - 3 + 27, "{}", entry.model_identifier);
        assert_eq!(
            md3.co_simulation.model_identifier,
            format!("{}_3x3x1", entry.model_identifier)
        );
        assert_ne!(md3.guid, md.guid);
        assert!(std::ptr::eq(find_by_guid(&md3.guid).unwrap(), sized));
        assert!(entry.sized([16, 16, 2]).is_none());
        // a GUID with another grid in its tail belongs to no archive
        let forged = format!("{}002001}}", &md3.guid[..md3.guid.len() - 7]);
        assert!(find_by_guid(&forged).is_none(), "{forged}");
    }
}

#[test]
fn generated_xml_parses_back_with_the_registry_guid() {
    for entry in MODELS {
        let desc = describe_entry2(entry).unwrap_or_else(|e| panic!("{e}"));
        for xml in [golden_xml(&desc).unwrap(), packaged_xml(&desc, 0).unwrap()] {
            let md = parse_xml(&xml).unwrap_or_else(|e| panic!("{}: {e}", entry.model_identifier));
            assert_eq!(md.guid, desc.guid, "{}", entry.model_identifier);
            assert_eq!(md.co_simulation.model_identifier, entry.model_identifier);
            let found = find_by_guid(&md.guid).map(|e| e.model_identifier);
            assert_eq!(found, Some(entry.model_identifier));
            assert_eq!(md.model_variables.variables.len(), desc.variables.len());
        }
    }
}

#[test]
fn golden_comparison_detects_a_change() {
    // The comparison itself, on the toy model (works while MODELS is still empty).
    let dir = common::scratch("golden");
    let path = dir.join("Toy.xml");
    let xml = golden_xml(&common::toy()).unwrap();
    std::fs::write(&path, &xml).unwrap();
    assert_eq!(compare_golden(&path, &xml), Ok(()));
    let changed = xml.replacen("description=\"State x\"", "description=\"State X\"", 1);
    assert_ne!(changed, xml);
    let err = compare_golden(&path, &changed).unwrap_err();
    assert!(err.contains("State x") && err.contains("State X"), "{err}");
    assert!(err.contains(REGENERATE), "{err}");
    let err = compare_golden(&dir.join("Missing.xml"), &xml).unwrap_err();
    assert!(
        err.contains("Missing.xml") && err.contains(REGENERATE),
        "{err}"
    );
}
