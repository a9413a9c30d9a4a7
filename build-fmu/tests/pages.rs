//! The documentation inside each archive: self-contained, escaped pages that answer a
//! user's first questions, each FMU's own events, and docs/fmus.md generated from the same
//! tables.

mod common;

use build_fmu::docs::{documentation, index_html};
use build_fmu::package::FmiVersion;
use common::toy;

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
    // a [Mn] of a description links to the equation in model.html
    assert!(h.contains(
        "Command &lt;u&gt; &amp; &quot;co&quot; &#39;x&#39; <a href=\"model.html#M1\">[M1]</a>"
    ));
    assert!(
        h.contains("<p>y = k&nbsp;u</p>"),
        "documentation_html is inserted as HTML"
    );
    for external in ["http:", "https:", "<link", "src=", "<script"] {
        assert!(!h.contains(external), "external asset {external}");
    }
    assert!(h.contains(&desc.guid));
}

/// The real FMUs' pages: the value reference of every variable (not a row index), both
/// versions; the sign conventions and the capacity computed from the defaults; equations
/// typeset (MathML, no raw notation markers); links only to files the archive carries.
#[test]
fn fmu_pages_answer_the_first_questions() {
    use build_fmu::conventions::{capacity, figure};
    use servo_model::fmus::MODELS;
    for e in MODELS {
        let desc = (e.describe)();
        build_fmu::docs::check(&desc).unwrap();
        for fmi in [FmiVersion::V2, FmiVersion::V3] {
            let files = documentation(&desc, fmi);
            let names: Vec<_> = files.iter().map(|(n, _)| n.as_str()).collect();
            assert_eq!(names, ["index.html", "model.html", "model.md"]);
            let h = String::from_utf8(files[0].1.clone()).unwrap();
            let id = e.model_identifier;
            assert!(
                h.contains("<th>vr</th>") && h.contains("<th>Display unit</th>"),
                "{id}"
            );
            // a variable whose vr differs from its 1-based row number shows its vr
            let x = desc
                .variables
                .iter()
                .find(|v| v.vr >= 3 && v.meta.causality != servo_model::variables::Causality::Local)
                .unwrap();
            let cell = format!(
                "<tr><td class=\"num\">{}</td><td class=\"mono\">{}</td>",
                x.vr, x.meta.name
            );
            assert!(h.contains(&cell), "{id}: {cell}");
            assert!(h.contains("<math"), "{id}: no MathML");
            for raw in ["[[", "$", "**", "`", "<pre>"] {
                assert!(!h.contains(raw), "{id} {fmi:?}: raw {raw:?} left");
            }
            for href in h.split("href=\"").skip(1) {
                let target = &href[..href.find('"').unwrap()];
                let file = target.split('#').next().unwrap();
                assert!(
                    file.is_empty() || names.contains(&file),
                    "{id}: link {target} leaves the archive"
                );
            }
            assert!(!h.contains("This preset is a starting point"));
            if let Some(c) = capacity(&desc) {
                // the figure follows the defaults (A (Ps - Pr)), not a literal
                let want = format!("= {} N", figure(c.force));
                assert!(h.contains(&want), "{id}: {want}");
                assert!(h.contains("No-load flow at full opening"), "{id}");
            }
            if desc.variables.iter().any(|v| v.meta.name == "F_load") {
                assert!(
                    h.contains("a positive value opposes positive motion"),
                    "{id}"
                );
            }
        }
        // the model page: markdown rendered, every labelled equation typeset with its anchor
        let m = String::from_utf8(documentation(&desc, FmiVersion::V2)[1].1.clone()).unwrap();
        for k in 1..=14 {
            assert!(m.contains(&format!("id=\"M{k}\"")), "M{k} has no anchor");
        }
        for raw in [
            "**",
            "`",
            "```",
            "<pre>",
            "../paper.md",
            "split_pair.rs",
            "README",
        ] {
            assert!(!m.contains(raw), "model.html: raw {raw:?}");
        }
    }
    // the physical plant's figures ([M1], [M2] with the physical preset of model.md 4.2)
    let hs = MODELS
        .iter()
        .find(|e| e.model_identifier == "HydraulicServo")
        .map(|e| (e.describe)())
        .unwrap();
    let c = capacity(&hs).unwrap();
    assert!((c.force - 1400.0).abs() < 1e-9, "{}", c.force);
    let (q, speed) = c.no_load.unwrap();
    assert!(
        (q - 1.2e-8 * 10.0 * 3.5e6f64.sqrt()).abs() < 1e-15 && (speed - q / 2e-4).abs() < 1e-12
    );
}

/// Each FMU's Events section is its own: the plant's names the stroke end and no
/// controller rule, the controller's the barriers and the W3 floor.
#[test]
fn each_fmu_describes_its_own_events() {
    use servo_model::fmus::MODELS;
    let page = |id: &str| {
        let e = MODELS.iter().find(|e| e.model_identifier == id).unwrap();
        let h = index_html(&(e.describe)());
        let i = h.find("<h3 id=\"events\">").expect("an Events section");
        h[i..].to_string()
    };
    let plant = page("HydraulicServo");
    assert!(
        plant.contains("stroke end") && !plant.contains("W3"),
        "{plant}"
    );
    let ctrl = page("TvblfController");
    assert!(ctrl.contains("W3 floor") && ctrl.contains("barrier") && !ctrl.contains("stroke end"));
    let both = page("ServoLoop");
    assert!(both.contains("stroke end") && both.contains("W3 floor"));
}

/// docs/fmus.md is what `build-fmu --write-docs` writes from the variable tables.
#[test]
fn docs_fmus_md_is_generated_from_the_tables() {
    let path = build_fmu::workspace_root().join("docs").join("fmus.md");
    let committed = std::fs::read_to_string(&path).unwrap();
    let descs: Vec<_> = servo_model::fmus::MODELS
        .iter()
        .map(|e| build_fmu::describe_entry(e).unwrap())
        .collect();
    let v2: Vec<_> = servo_model::fmus::MODELS
        .iter()
        .map(|e| build_fmu::describe_entry2(e).unwrap())
        .collect();
    let generated = build_fmu::fmus_md::fmus_md(&descs, &v2);
    assert!(
        committed == generated,
        "{} is stale: run `{}`",
        path.display(),
        build_fmu::fmus_md::COMMAND
    );
    for needle in [
        "| vr |",
        "1 400 N",
        "opposes positive motion",
        "aarch64-linux",
    ] {
        assert!(generated.contains(needle), "{needle}");
    }
    assert!(!generated.contains("Four FMI 2.0 Co-Simulation FMUs"));
}
