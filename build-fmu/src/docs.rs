//! `documentation/`: self-contained pages per FMU (inline CSS, no external assets, no
//! script): `index.html` with the model's description, its documentation fragment, the sign
//! conventions and capacity ([`crate::conventions`]) and its variables; `model.html`, the
//! specification docs/model.md rendered ([`crate::markdown`]) with its equations typeset as
//! MathML ([`crate::mathml`]); and `model.md` itself. Every link resolves inside the archive.

use crate::conventions;
use crate::describe::{causality_name, fmt_real, type_name, variability_name};
use crate::describe3::event_indicator_name;
use crate::markdown::{self, equation_html, labelled_equations, EqLine, Links};
use crate::mathml::to_mathml;
use crate::version::FmiVersion;
use servo_model::dyn_model::TrailingVrs;
use servo_model::fmus::{FmuDescriptor, VarDescription};
use servo_model::variables::{effective_initial, Initial, Value, VarType};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::sync::OnceLock;

pub use crate::markdown::escape_html;

const STYLE: &str = "\
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;margin:2em auto;max-width:70em;padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.6em;margin-bottom:.2em}h2{font-size:1.25em;margin-top:1.6em;border-bottom:1px solid #ccc}
.meta{color:#555;font-size:.9em}code,.mono{font-family:ui-monospace,Menlo,Consolas,monospace}
table{border-collapse:collapse;width:100%;font-size:.9em}th,td{border:1px solid #ccc;padding:.25em .5em;text-align:left;vertical-align:top}
th{background:#f2f2f2}tr:nth-child(even) td{background:#fafafa}td.num{text-align:right;white-space:nowrap}
.eq{margin:.6em 0 .8em 1em}.eqrow{display:flex;align-items:baseline;gap:.8em;margin:.15em 0}
.eqno{min-width:3.2em;color:#555;font-size:.9em}math{font-size:1.1em}
.notes p{margin:.4em 0}
";

fn num(x: Option<f64>) -> String {
    match x {
        Some(x) => fmt_real(x).unwrap_or_else(|e| e),
        None => String::new(),
    }
}

/// docs/model.md, the specification the equation numbers [Mn] refer to (shipped in every
/// FMU as `documentation/model.md` and `documentation/model.html`).
pub const MODEL_MD: &str = include_str!("../../docs/model.md");

/// The labelled equations of model.md.
fn equations() -> &'static BTreeMap<String, Vec<EqLine>> {
    static EQ: OnceLock<BTreeMap<String, Vec<EqLine>>> = OnceLock::new();
    EQ.get_or_init(|| labelled_equations(MODEL_MD))
}

/// Links from the FMU's own page: equations live in model.html.
fn page_links() -> Links<'static> {
    Links {
        equations_page: "model.html",
        labels: equations(),
    }
}

/// The files of `documentation/` for one FMU of version `fmi`: (name, bytes), `index.html`
/// first.
pub fn documentation(desc: &FmuDescriptor, fmi: FmiVersion) -> Vec<(String, Vec<u8>)> {
    vec![
        ("index.html".into(), index_html_for(desc, fmi).into_bytes()),
        ("model.html".into(), model_html().into_bytes()),
        ("model.md".into(), MODEL_MD.as_bytes().to_vec()),
    ]
}

/// The equation labels a documentation fragment includes (`[[M2 M5]]`).
fn fragment_refs(fragment: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = fragment;
    while let Some(i) = rest.find("[[") {
        let after = &rest[i + 2..];
        let end = after.find("]]").unwrap_or(after.len());
        out.extend(after[..end].split_whitespace().map(String::from));
        rest = &after[end.min(after.len())..];
    }
    out
}

/// Checks that a model's documentation fragment can be expanded: every equation it
/// includes is a labelled equation of model.md, every `$` formula is closed.
pub fn check(desc: &FmuDescriptor) -> Result<(), String> {
    let frag = desc.info.documentation_html;
    let missing: Vec<_> = fragment_refs(frag)
        .into_iter()
        .filter(|k| !equations().contains_key(k))
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "{}: the documentation includes {} which docs/model.md does not label",
            desc.info.model_identifier,
            missing.join(", ")
        ));
    }
    if !frag.matches('$').count().is_multiple_of(2) {
        return Err(format!(
            "{}: an unclosed $ formula in the documentation",
            desc.info.model_identifier
        ));
    }
    Ok(())
}

/// `[Mn]` in HTML text as links to model.html (labels model.md does not have stay text).
fn link_labels(html: &str) -> String {
    let mut out = String::with_capacity(html.len());
    let mut rest = html;
    while let Some(i) = rest.find("[M") {
        out.push_str(&rest[..i]);
        let r = &rest[i..];
        let n = r[2..].chars().take_while(|c| c.is_ascii_digit()).count();
        if n > 0 && r[2 + n..].starts_with(']') {
            let label = &r[1..2 + n];
            if equations().contains_key(label) {
                let _ = write!(out, "<a href=\"model.html#{label}\">[{label}]</a>");
            } else {
                out.push_str(&r[..3 + n]);
            }
            rest = &r[3 + n..];
        } else {
            out.push_str("[M");
            rest = &r[2..];
        }
    }
    out.push_str(rest);
    out
}

/// A documentation fragment expanded: `[[M2 M5]]` paragraphs as display equations,
/// `$...$` as inline MathML, `[Mn]` as links to model.html.
pub fn expand_fragment(fragment: &str) -> String {
    let mut out = String::new();
    for line in fragment.lines() {
        let t = line.trim();
        if let Some(inner) = t.strip_prefix("[[").and_then(|r| r.strip_suffix("]]")) {
            let lines: Vec<EqLine> = inner
                .split_whitespace()
                .filter_map(|k| equations().get(k))
                .flatten()
                .cloned()
                .collect();
            out.push_str(&equation_html(&lines, Some("model.html")));
            continue;
        }
        let mut l = String::new();
        for (i, part) in line.split('$').enumerate() {
            if i % 2 == 1 {
                l.push_str(&to_mathml(part, false));
            } else {
                l.push_str(&link_labels(part));
            }
        }
        out.push_str(&l);
        out.push('\n');
    }
    out
}

/// A fragment split into (everything else, the body of its `<h2>Events</h2>` section).
fn split_events(fragment: &str) -> (String, Option<String>) {
    const H: &str = "<h2>Events</h2>";
    let Some(i) = fragment.find(H) else {
        return (fragment.to_string(), None);
    };
    let after = &fragment[i + H.len()..];
    let end = after.find("<h2>").unwrap_or(after.len());
    (
        format!("{}{}", &fragment[..i], &after[end..]),
        Some(after[..end].to_string()),
    )
}

/// The names the page uses for one FMI version's functions and fields.
struct Api {
    version: &'static str,
    instantiate: &'static str,
    token: &'static str,
    get_real: &'static str,
    set_real: &'static str,
    set_states: &'static str,
    directional: &'static str,
    exit_init: &'static str,
    discrete: &'static str,
}

impl Api {
    fn of(fmi: FmiVersion) -> &'static Api {
        match fmi {
            FmiVersion::V2 => &API2,
            FmiVersion::V3 => &API3,
        }
    }
}

const API2: Api = Api {
    version: "FMI 2.0",
    instantiate: "<code>fmuType</code> of <code>fmi2Instantiate</code> picks the interface",
    token: "GUID",
    get_real: "fmi2GetReal",
    set_real: "fmi2SetReal",
    set_states: "fmi2SetContinuousStates",
    directional: "fmi2GetDirectionalDerivative",
    exit_init: "fmi2ExitInitializationMode",
    discrete: "fmi2NewDiscreteStates",
};

const API3: Api = Api {
    version: "FMI 3.0",
    instantiate: "<code>fmi3InstantiateModelExchange</code> or \
                  <code>fmi3InstantiateCoSimulation</code> picks the interface",
    token: "instantiationToken",
    get_real: "fmi3GetFloat64",
    set_real: "fmi3SetFloat64",
    set_states: "fmi3SetContinuousStates",
    directional: "fmi3GetDirectionalDerivative",
    exit_init: "fmi3ExitInitializationMode",
    discrete: "fmi3UpdateDiscreteStates",
};

/// The FMI 2.0 page for one FMU ([`index_html_for`]).
pub fn index_html(desc: &FmuDescriptor) -> String {
    index_html_for(desc, FmiVersion::V2)
}

/// One row of the variable table: a variable, or a run of array elements
/// (`weights.W1[1..256]`) with the same metadata.
pub struct Row<'a> {
    pub first: &'a VarDescription,
    /// How many consecutive elements (value references `first.vr ..`) the row stands for.
    pub count: usize,
    /// An FMI 3.0 array variable (one value reference for all its elements).
    pub array: Option<&'a servo_model::arrays::ArrayVar>,
}

impl Row<'_> {
    /// `name`, or `name[1..n]` for a run (`der(weights.W1[1..256])`), or the FMI 3.0
    /// array's name.
    pub fn label(&self) -> String {
        if let Some(a) = self.array {
            return a.name.to_string();
        }
        let n = self.first.meta.name;
        match (self.count, n.split_once('[')) {
            (1, _) | (_, None) => n.to_string(),
            (c, Some((base, rest))) => {
                let after = rest.split_once(']').map_or("", |(_, a)| a);
                format!("{base}[1..{c}]{after}")
            }
        }
    }

    /// The description; of a run, the first element's with its index as the range
    /// (`weight 1 of network 1` -> `weight 1..256 of network 1`).
    pub fn description(&self) -> String {
        if let Some(a) = self.array {
            return format!("{} (array of {} elements)", a.description, self.count);
        }
        let d = self.first.meta.description;
        if self.count == 1 {
            return d.to_string();
        }
        let range = format!("1..{}", self.count);
        if d.contains("[1]") {
            d.replacen("[1]", &format!("[{range}]"), 1)
        } else if d.contains(" 1 ") {
            d.replacen(" 1 ", &format!(" {range} "), 1)
        } else {
            format!("{d} (elements 1..{})", self.count)
        }
    }

    /// `vr`, or `first..last` for a run.
    pub fn vrs(&self) -> String {
        match self.count {
            _ if self.array.is_some() => self.first.vr.to_string(),
            1 => self.first.vr.to_string(),
            c => format!("{}..{}", self.first.vr, self.first.vr + c as u32 - 1),
        }
    }
}

/// The variables as table rows, array elements `X[1]`, `X[2]`, ... of equal metadata
/// folded into one row; `skip` leaves out value references listed elsewhere. FMI 3.0: the
/// rows of an array of the array view are that one array variable.
pub fn variable_rows<'a>(
    desc: &'a FmuDescriptor,
    skip: &std::collections::HashSet<u32>,
    fmi: FmiVersion,
) -> Vec<Row<'a>> {
    let mut rows: Vec<Row<'a>> = Vec::new();
    for v in desc.variables.iter().filter(|v| !skip.contains(&v.vr)) {
        if fmi == FmiVersion::V3 {
            let arrays = &desc.arrays.arrays;
            if arrays.iter().any(|a| a.inner_element(v.vr).is_some()) {
                continue;
            }
            if let Some(a) = arrays.iter().find(|a| a.vr == v.vr) {
                rows.push(Row {
                    first: v,
                    count: a.capacity as usize,
                    array: Some(a),
                });
                continue;
            }
        }
        let base = |name: &str| name.split_once('[').map(|(b, _)| b.to_string());
        if let Some(last) = rows.last_mut() {
            let f = last.first;
            let (a, b) = (&f.meta, &v.meta);
            let same = base(a.name).is_some()
                && base(a.name) == base(b.name)
                && (a.causality, a.variability, a.unit) == (b.causality, b.variability, b.unit)
                && f.var_type == v.var_type
                && f.vr + last.count as u32 == v.vr;
            if same {
                last.count += 1;
                continue;
            }
        }
        rows.push(Row {
            first: v,
            count: 1,
            array: None,
        });
    }
    rows
}

/// The start column: the value, `(calculated)`, or empty.
pub fn start_text(v: &VarDescription) -> String {
    match v.start {
        Some(Value::Real(x)) => num(Some(x)),
        Some(Value::Integer(i)) => i.to_string(),
        Some(Value::Boolean(b)) => b.to_string(),
        None => match effective_initial(&v.meta) {
            Some(Initial::Calculated) => "(calculated)".into(),
            _ => String::new(),
        },
    }
}

/// (causality, type) as the version's XML names them.
pub fn xml_names(
    desc: &FmuDescriptor,
    v: &VarDescription,
    fmi: FmiVersion,
) -> (&'static str, &'static str) {
    let causality = causality_name(v.meta.causality);
    match fmi {
        FmiVersion::V2 => (causality, type_name(v.var_type)),
        FmiVersion::V3 if desc.arrays.structural.contains(&v.vr) => {
            ("structuralParameter", "UInt64")
        }
        FmiVersion::V3 => (
            causality,
            match v.var_type {
                VarType::Real => "Float64",
                VarType::Integer => "Int32",
                VarType::Boolean => "Boolean",
            },
        ),
    }
}

/// The page for one FMU of FMI version `fmi`. The model's documentation fragment is
/// inserted as HTML with its markers expanded ([`expand_fragment`]); every other text is
/// escaped.
pub fn index_html_for(desc: &FmuDescriptor, fmi: FmiVersion) -> String {
    let api = Api::of(fmi);
    let info = &desc.info;
    let de = &info.default_experiment;
    let e = escape_html;
    let (fragment, events) = split_events(info.documentation_html);
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{name}</title>\n<style>\n{STYLE}</style>\n</head>\n<body>\n\
         <h1>{name}</h1>\n\
         <p class=\"meta\">{fmi} FMU <code>{id}</code> for Model Exchange and Co-Simulation \
         (one binary, {instantiate}), \
         version {ver}, {token} <code>{guid}</code>, generated by servo-fmu build-fmu {tool}. \
         License: {lic}.</p>\n\
         <p>{desc}</p>\n<p>Contents: <a href=\"#conventions\">signs and capacity</a>, \
         <a href=\"#variables\">variables</a>{me}. Equation numbers [Mn] refer to the \
         specification shipped with this \
         FMU: <a href=\"model.html\">model.html</a> (its source: \
         <a href=\"model.md\">model.md</a>).</p>\n<section>\n{doc}\n</section>\n\
         <h2>Default experiment</h2>\n<p>Start time {t0} s, stop time {t1} s, \
         communication step size {dt} s{tol}.</p>\n",
        name = e(info.model_name),
        fmi = api.version,
        instantiate = api.instantiate,
        token = api.token,
        id = e(info.model_identifier),
        ver = e(servo_model::VERSION),
        guid = e(&desc.guid),
        tool = e(env!("CARGO_PKG_VERSION")),
        lic = e(servo_model::LICENSE),
        desc = e(info.description),
        me = if desc.me.states.is_empty() {
            ""
        } else {
            ", <a href=\"#model-exchange\">Model Exchange and events</a>"
        },
        doc = expand_fragment(&fragment),
        t0 = num(Some(de.start_time)),
        t1 = num(Some(de.stop_time)),
        dt = num(Some(de.step_size)),
        tol = de
            .tolerance
            .map(|t| format!(", tolerance {}", num(Some(t))))
            .unwrap_or_default(),
    );
    h.push_str("<h2 id=\"conventions\">Signs and capacity</h2>\n<div class=\"notes\">\n");
    let notes = conventions::notes(desc);
    if notes.is_empty() {
        h.push_str("<p>This FMU has no hydraulic inputs or outputs.</p>\n");
    }
    for n in notes {
        let _ = writeln!(h, "<p>{}</p>", markdown::inline(&n, &page_links()));
    }
    h.push_str("</div>\n");
    let _ = write!(
        h,
        "<h2 id=\"variables\">Variables</h2>\n<p>Value references (vr) are those of \
         <code>modelDescription.xml</code>; units are SI, the display unit is what a tool shows \
         (the table of units is in the XML). Start values are the defaults.</p>\n<table>\n\
         <thead><tr><th>vr</th><th>Name</th><th>Causality</th><th>Variability</th><th>Type</th>\
         <th>Unit</th><th>Display unit</th><th>Start</th><th>Min</th><th>Max</th>\
         <th>Description</th></tr></thead>\n<tbody>\n"
    );
    let me_rows: std::collections::HashSet<u32> = desc
        .me
        .states
        .iter()
        .flat_map(|s| [s.state_vr, s.derivative_vr])
        .collect();
    for row in variable_rows(desc, &me_rows, fmi) {
        let v = row.first;
        let m = &v.meta;
        let (causality, ty) = xml_names(desc, v, fmi);
        let _ = writeln!(
            h,
            "<tr><td class=\"num\">{}</td><td class=\"mono\">{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>\
             <td class=\"num\">{}</td><td>{}</td></tr>",
            row.vrs(),
            e(&row.label()),
            causality,
            variability_name(m.variability),
            ty,
            e(m.unit.unwrap_or("")),
            e(m.display_unit.unwrap_or("")),
            e(&start_text(v)),
            num(m.min),
            num(m.max),
            link_labels(&e(&row.description())),
        );
    }
    h.push_str("</tbody>\n</table>\n");
    model_exchange_section(desc, fmi, events.as_deref(), &mut h);
    h.push_str("</body>\n</html>\n");
    h
}

/// The name of a state without its array index (`weights.W1[3]` -> `weights.W1`).
fn group_name(name: &str) -> &str {
    name.split('[').next().unwrap_or(name)
}

/// The Model Exchange section: continuous states (arrays of weights as one row each),
/// their derivatives, nominal values, the event indicators and the event rules.
fn model_exchange_section(
    desc: &FmuDescriptor,
    fmi: FmiVersion,
    events: Option<&str>,
    h: &mut String,
) {
    let api = Api::of(fmi);
    if desc.me.states.is_empty() {
        return;
    }
    model_exchange_intro(desc, api, h);
    states_table(desc, h);
    event_indicators_table(desc, h);
    if fmi == FmiVersion::V3 {
        fmi3_time_and_indicator_variables(desc, api, h);
        h.push_str(&arrays_html(desc));
    }
    event_rules(api, events, h);
}

/// The opening paragraph of the Model Exchange section: how many states and event
/// indicators, how the derivatives and the Jacobian are computed and which functions read
/// and set them.
fn model_exchange_intro(desc: &FmuDescriptor, api: &Api, h: &mut String) {
    let me = &desc.me;
    let _ = write!(
        h,
        "<h2 id=\"model-exchange\">Model Exchange</h2>\n<p>{n} continuous states (those this \
         archive's network grid integrates; a configuration that needs more nodes is refused at \
         <code>{exit_init}</code> with the archive to take instead), \
         {m} event indicators (each crosses zero at its event, such as a barrier, a state constraint, a \
         saturation, a valve edge; a constraint crossing ends the simulation with the reason). The derivatives are the model's own right-hand sides, the \
         functions the Co-Simulation step integrates; in Model Exchange the command u of [M13] \
         follows the states continuously (no zero-order hold). The state variables and the \
         derivative variables <code>der(...)</code> (value references below) can be read with \
         <code>{get_real}</code>; the states are set with <code>{set_states}</code> (and, in \
         Continuous-Time Mode, by value reference with <code>{set_real}</code>). \
         <code>{directional}</code> gives the exact Jacobian of the state \
         derivatives and the outputs with respect to the states and the Real inputs (Model \
         Exchange) and of the outputs with respect to the inputs (Co-Simulation, 0 where an output \
         has no direct feedthrough), from the same equations by forward-mode dual numbers \
         (no finite differences); in Initialization Mode it gives the Jacobian of the initial \
         unknowns with respect to the Real inputs.</p>\n",
        n = me.states.len(),
        m = me.event_indicators.len(),
        get_real = api.get_real,
        set_states = api.set_states,
        set_real = api.set_real,
        directional = api.directional,
        exit_init = api.exit_init,
    );
}

/// The variable of a state or derivative, by value reference (a sized FMI 2.0 archive lists
/// only some of the ME rows).
fn state_variable(desc: &FmuDescriptor, vr: u32) -> &VarDescription {
    desc.variables
        .iter()
        .find(|v| v.vr == vr)
        .expect("a state's variable is described")
}

/// The states table: one row per scalar state, one per array of weights (consecutive
/// states `g[1]`, `g[2]`, ... as `g[1..n]`).
fn states_table(desc: &FmuDescriptor, h: &mut String) {
    let me = &desc.me;
    let e = escape_html;
    let var = |vr: u32| state_variable(desc, vr);
    h.push_str(
        "<h3>States</h3>\n<table>\n<thead><tr><th>Index</th><th>State</th><th>Value references \
         (state, derivative)</th><th>Unit</th><th>Nominal</th><th>Description</th></tr></thead>\n<tbody>\n",
    );
    let mut k = 0;
    while k < me.states.len() {
        let s = &me.states[k];
        let v = var(s.state_vr);
        let g = group_name(v.meta.name);
        let mut end = k + 1;
        if g != v.meta.name {
            while end < me.states.len() && group_name(var(me.states[end].state_vr).meta.name) == g {
                end += 1;
            }
        }
        let last = &me.states[end - 1];
        let (label, vrs, index) = if end - k > 1 {
            (
                format!("{g}[1..{}]", end - k),
                format!(
                    "{}..{}, {}..{}",
                    s.state_vr, last.state_vr, s.derivative_vr, last.derivative_vr
                ),
                format!("{}..{}", k + 1, end),
            )
        } else {
            (
                v.meta.name.to_string(),
                format!("{}, {}", s.state_vr, s.derivative_vr),
                (k + 1).to_string(),
            )
        };
        let _ = writeln!(
            h,
            "<tr><td class=\"num\">{index}</td><td class=\"mono\">{}</td><td class=\"num\">{vrs}</td>\
             <td>{}</td><td class=\"num\">{}</td><td>{}</td></tr>",
            e(&label),
            e(v.meta.unit.unwrap_or("")),
            num(Some(s.nominal)),
            e(v.meta.description),
        );
        k = end;
    }
    h.push_str("</tbody>\n</table>\n");
}

/// The table of the event indicators, 1-based as in the standard's vector.
fn event_indicators_table(desc: &FmuDescriptor, h: &mut String) {
    let me = &desc.me;
    let e = escape_html;
    h.push_str(
        "<h3>Event indicators</h3>\n<table>\n<thead><tr><th>Index</th>\
                <th>Indicator (a zero crossing is an event)</th></tr></thead>\n<tbody>\n",
    );
    for (i, d) in me.event_indicators.iter().enumerate() {
        let _ = writeln!(
            h,
            "<tr><td class=\"num\">{}</td><td>{}</td></tr>",
            i + 1,
            e(d)
        );
    }
    h.push_str("</tbody>\n</table>\n");
}

/// FMI 3.0: the time and the event indicators are variables too (at the trailing value
/// references after the table's rows).
fn fmi3_time_and_indicator_variables(desc: &FmuDescriptor, api: &Api, h: &mut String) {
    let me = &desc.me;
    let e = escape_html;
    let tv = desc.trailing_vrs();
    let _ = writeln!(
        h,
        "<p>FMI 3.0 lists the time and the event indicators as variables too: \
         <code>{}</code> at value reference {}, indicator i as <code>{}</code> .. \
         <code>{}</code> at value references {} .. {} (read with <code>{}</code>).</p>",
        TrailingVrs::TIME_NAME,
        tv.time,
        e(&event_indicator_name(0)),
        e(&event_indicator_name(
            me.event_indicators.len().saturating_sub(1)
        )),
        tv.first_event_indicator,
        tv.first_event_indicator + tv.event_indicators.saturating_sub(1),
        api.get_real,
    );
}

/// The Events subsection: the model's event rules (its documentation fragment's events
/// part), or a sentence that it has none.
fn event_rules(api: &Api, events: Option<&str>, h: &mut String) {
    let _ = writeln!(
        h,
        "<h3 id=\"events\">Events</h3>\n<p>At an event (<code>{}</code>) the model applies \
         the rules below.</p>",
        api.discrete
    );
    match events {
        Some(ev) => h.push_str(&expand_fragment(ev)),
        None => h.push_str("<p>This model has no event rules of its own.</p>\n"),
    }
}

/// FMI 3.0: the arrays of the model's array view and the structural parameters that size
/// them (nothing for a model without arrays).
fn arrays_html(desc: &FmuDescriptor) -> String {
    use servo_model::arrays::Extent;
    let l = &desc.arrays;
    if l.arrays.is_empty() {
        return String::new();
    }
    let e = escape_html;
    let name = |vr: u32| {
        desc.variables
            .iter()
            .find(|v| v.vr == vr)
            .map_or("?", |v| v.meta.name)
    };
    let grid: Vec<&str> = l.structural.iter().map(|&v| name(v)).collect();
    let mut h = String::new();
    let _ = write!(
        h,
        "<h3>Arrays and structural parameters (FMI 3.0)</h3>\n<p>The structural parameters \
         <code>{}</code> (<code>UInt64</code>, settable in Configuration Mode only: \
         <code>fmi3EnterConfigurationMode</code> from Instantiated, \
         <code>fmi3ExitConfigurationMode</code> checks that each array fits) size the weight \
         arrays; the Model Exchange state vector holds the listed states only (the plant's, \
         then 3 x nodes weights). Where the table above numbers scalars, FMI 3.0 has one \
         array at the value reference of element 1 (arrays are transferred in row-major \
         order; the other elements' value references are not variables in FMI 3.0):</p>\n\
         <table>\n<thead><tr><th>Array</th><th>Value reference</th><th>Shape</th>\
         <th>Elements (the table's rows)</th><th>Description</th></tr></thead>\n<tbody>\n",
        e(&grid.join(", "))
    );
    for a in &l.arrays {
        let shape = match a.extent {
            Extent::Fixed(n) => format!("[{n}]"),
            Extent::Structural(d) => d.iter().map(|&v| format!("[{}]", name(v))).collect(),
        };
        let _ = writeln!(
            h,
            "<tr><td class=\"mono\">{}</td><td class=\"num\">{}</td><td class=\"mono\">{}</td>\
             <td class=\"mono\">{} .. {}</td><td>{}</td></tr>",
            e(a.name),
            a.vr,
            e(&shape),
            e(name(a.vr)),
            e(name(a.vr + a.capacity - 1)),
            e(a.description)
        );
    }
    h.push_str("</tbody>\n</table>\n");
    h
}

/// `documentation/model.html`: model.md as a self-contained page, its markdown rendered and
/// its equations typeset as MathML, each labelled equation with the anchor `#Mn`.
pub fn model_html() -> String {
    let links = Links {
        equations_page: "",
        labels: equations(),
    };
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>servo-fmu model specification</title>\n<style>\n{STYLE}</style>\n</head>\n\
         <body>\n<p class=\"meta\">The specification the FMU's documentation cites; its \
         source is <a href=\"model.md\">model.md</a>. Back to the \
         <a href=\"index.html\">FMU's page</a>.</p>\n{}</body>\n</html>\n",
        markdown::to_html(MODEL_MD, &links, 0)
    )
}
