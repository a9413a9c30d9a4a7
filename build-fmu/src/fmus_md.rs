//! docs/fmus.md, generated from the variable tables (`build-fmu --write-docs docs/fmus.md`;
//! a test fails when the committed file differs): the archives and platforms, per FMU its
//! default experiment, sign conventions and capacity ([`crate::conventions`]) and every
//! variable with its value reference, units, start value and range.

use crate::conventions;
use crate::describe::{fmt_real, variability_name};
use crate::docs::{start_text, variable_rows, xml_names};
use crate::package::{sibling_dir, FMI3_SET, PLATFORMS};
use crate::version::FmiVersion;
use servo_model::fmus::FmuDescriptor;
use std::collections::HashSet;
use std::fmt::Write;
use std::path::Path;

/// The command that writes the file.
pub const COMMAND: &str = "cargo run -p build-fmu -- --write-docs docs/fmus.md";

/// What the tables cannot say: how the FMUs couple and what a master may rely on.
const COUPLING: &str = "\
## Coupling plant, controller and a load in co-simulation
- Plant outputs `x`, `v`, `a`, `PL` -> controller inputs `x_meas`, `v_meas`, `a_meas`, `PL_meas`;
  controller `u` -> plant `u`. The plant has no direct feedthrough from `u` to its outputs; the
  controller has direct feedthrough from its inputs to `u`; `ModelStructure` says so exactly, so
  masters can order the calls without assuming an algebraic loop.
- A third-party load model (for example a mass-spring-damper, a crane or a press FMU from another
  tool) takes the plant's `x`, `v` and returns the force `F_load` (the sign convention below: a
  positive force opposes positive motion). This is the force-out, position-and-velocity-in pattern
  of hydraulic actuator co-simulation (the OSP LinearMechanicalPort: force + linear velocity).

## Behaviour a master relies on
- The controller's `u` is a direct-feedthrough output: after new inputs are set it is recomputed
  from them when read (lazily, once per change). A Co-Simulation step integrates the weights over
  the step with the inputs and `u` held, matching the zero-order hold of model.md 3.3.
- Any communication step h > 0 works (`canHandleVariableCommunicationStepSize`); the FMU sub-steps
  internally with `solver.step` (an integer number of sub-steps plus a shorter last one) and counts
  time without drift.
- FMU state get/set and serialization are supported, with pointer-free, versioned, checked byte
  images; reset returns exactly to the state after instantiation.
- A barrier crossing or a non-finite value stops the step with Discard, marks the instance
  terminated with its last successful time, and logs time, index, z_i and k_ai, so masters stop
  cleanly with a readable reason.
- Every Real and Integer parameter declares a finite range (`min`/`max` below). A value outside is
  refused when set (Error, nothing set), at the exit of initialization and when a state is loaded,
  with a message naming the variable, its value reference, the value and the range. The ranges
  refuse values no hydraulic drive can have, not unusual designs; relations between parameters
  (`A stroke < V01`, `Pr < Ps`, `c_i - |a_i| - D_i > 0`, `W3(0) >= m_f3`, at most 256 nodes) are
  checked at the exit of initialization.
";

/// Inline markdown of a note for a markdown file: `$formula$` as a code span.
fn md_note(note: &str) -> String {
    let mut out = String::new();
    for (i, part) in note.split('$').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "`{part}`");
        } else {
            out.push_str(part);
        }
    }
    out
}

/// A table cell: no `|` and no line break.
fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

fn num(x: Option<f64>) -> String {
    x.map(|x| fmt_real(x).unwrap_or_else(|e| e))
        .unwrap_or_default()
}

fn archives() -> String {
    let out = Path::new("target").join("fmu");
    let mut s = String::from("| archive | FMI | binaries |\n|---|---|---|\n");
    let mut sets: Vec<(String, Vec<String>)> = Vec::new();
    for p in PLATFORMS {
        let file = format!(
            "{}/<modelIdentifier>{}.fmu",
            p.set_dir(&out).display(),
            p.fmi2_file_suffix
        );
        let bin = format!(
            "`{}` ({})",
            p.entry_name("<modelIdentifier>", FmiVersion::V2),
            p.name
        );
        match sets.iter_mut().find(|(f, _)| *f == file) {
            Some((_, b)) => b.push(bin),
            None => sets.push((file, vec![bin])),
        }
    }
    for (file, bins) in sets {
        let _ = writeln!(s, "| `{file}` | 2.0 | {} |", bins.join(", "));
    }
    let bins: Vec<String> = PLATFORMS
        .iter()
        .map(|p| format!("`{}`", p.entry_name("<modelIdentifier>", FmiVersion::V3)))
        .collect();
    let _ = writeln!(
        s,
        "| `{}/<modelIdentifier>.fmu` | 3.0 | {} |",
        sibling_dir(&out, FMI3_SET).display(),
        bins.join(", ")
    );
    s
}

/// One model's section: `desc` is its full interface (the tables, FMI 3.0's token),
/// `v2` its default FMI 2.0 archive's (its GUID and Model Exchange state vector).
fn model_section(desc: &FmuDescriptor, v2: &FmuDescriptor, s: &mut String) {
    let info = &desc.info;
    let de = &info.default_experiment;
    let (n2, n_all) = (v2.me.states.len(), desc.me.states.len());
    let states = if n2 == n_all {
        format!("{n2} continuous states")
    } else {
        format!(
            "{n2} continuous states in the FMI 2.0 archive (what the default configuration integrates, \
             with one-node networks; an archive built with `build-fmu --grid G1xG2xG3` holds \
             those of its grid, the FMI 3.0 archive those of its structural grid)"
        )
    };
    let _ = writeln!(
        s,
        "\n## {}\n\n{}.\n\nDefault experiment: {} .. {} s, communication step {} s. GUID \
         (FMI 2.0) `{}`, instantiationToken (FMI 3.0) `{}`. Model Exchange: {states} and {} \
         event indicators.\n",
        info.model_identifier,
        info.description.trim_end_matches('.'),
        num(Some(de.start_time)),
        num(Some(de.stop_time)),
        num(Some(de.step_size)),
        v2.guid,
        desc.guid,
        desc.me.event_indicators.len(),
    );
    let notes = conventions::notes(desc);
    if !notes.is_empty() {
        let _ = writeln!(s, "### Signs and capacity\n");
        for n in notes {
            let _ = writeln!(s, "- {}", md_note(&n));
        }
        s.push('\n');
    }
    let _ = writeln!(
        s,
        "### Variables\n\n| vr | name | causality | variability | type | unit | display unit | \
         start | min | max | description |\n|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for row in variable_rows(desc, &HashSet::new(), FmiVersion::V2) {
        let v = row.first;
        let m = &v.meta;
        let (causality, ty) = xml_names(desc, v, FmiVersion::V2);
        let _ = writeln!(
            s,
            "| {} | `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            row.vrs(),
            row.label(),
            causality,
            variability_name(m.variability),
            ty,
            m.unit.unwrap_or(""),
            m.display_unit.unwrap_or(""),
            cell(&start_text(v)),
            num(m.min),
            num(m.max),
            cell(&row.description()),
        );
    }
}

/// The text of docs/fmus.md for the described models (the registry's, in its order:
/// [`crate::describe_entry`] of each entry of `servo_model::fmus::MODELS`).
/// docs/fmus.md from the full descriptors `descs` and, in the same order, those of the
/// default FMI 2.0 archives `v2`.
pub fn fmus_md(descs: &[FmuDescriptor], v2: &[FmuDescriptor]) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        "# The FMUs and their interfaces\n\n<!-- Generated from the variable tables by `{COMMAND}`; \
         a test fails when this file differs. Edit build-fmu/src/fmus_md.rs or the tables, not \
         this file. -->\n\n{n} FMUs come out of one library, each as an FMI 2.0 archive \
         (Co-Simulation and Model Exchange in one) and an FMI 3.0 archive (the same); the model \
         is picked by its GUID (FMI 3.0: instantiation token). Equation numbers [Mn] are those \
         of [model.md](model.md); every archive carries that specification and a page with the \
         tables below (`documentation/index.html`).\n\n",
        n = descs.len()
    );
    s.push_str("| modelIdentifier | what it is | default experiment |\n|---|---|---|\n");
    for d in descs {
        let de = &d.info.default_experiment;
        let _ = writeln!(
            s,
            "| [`{id}`](#{anchor}) | {what} | {t0} .. {t1} s, step {dt} s |",
            id = d.info.model_identifier,
            anchor = d.info.model_identifier.to_lowercase(),
            what = cell(d.info.description),
            t0 = num(Some(de.start_time)),
            t1 = num(Some(de.stop_time)),
            dt = num(Some(de.step_size)),
        );
    }
    let _ = write!(
        s,
        "\nArchives (`build-fmu`; a platform is built where its toolchain is installed):\n\n{}\n{}\n\
         Names: variables carry the names an engineer expects, in SI units with display units \
         (mm, bar, L/min ...); each description says which equation defines it. Parameters group \
         by component (`cylinder.A`, `valve.Kf`, `oil.Bv`, `supply.Ps`). Arrays of elements \
         with one description (the network weights) are one row below, with their first and \
         last value reference.\n",
        archives(),
        COUPLING
    );
    for (d, d2) in descs.iter().zip(v2) {
        model_section(d, d2, &mut s);
    }
    s
}
