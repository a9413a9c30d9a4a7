//! The rules a model description must follow before it is written: names, value
//! references, types, causality and variability, start values, ranges, units,
//! dependencies (each message names the variable and the rule).

use super::*;

/// Is `s` a C identifier (the rule for `modelIdentifier`)?
pub fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c == '_' || c.is_ascii_alphabetic())
        && chars.all(|c| c == '_' || c.is_ascii_alphanumeric())
}

/// Checks a name against FMI 2.0's `structured` naming convention (without quoted
/// names): `identifier` or `der(identifier[,n])`, where identifier =
/// `b-name[indices] { "." b-name[indices] }`.
pub fn is_structured_name(name: &str) -> bool {
    fn b_name(s: &[u8], i: &mut usize) -> bool {
        if *i < s.len() && (s[*i] == b'_' || s[*i].is_ascii_alphabetic()) {
            *i += 1;
            while *i < s.len() && (s[*i] == b'_' || s[*i].is_ascii_alphanumeric()) {
                *i += 1;
            }
            true
        } else {
            false
        }
    }
    fn uint(s: &[u8], i: &mut usize) -> bool {
        let start = *i;
        while *i < s.len() && s[*i].is_ascii_digit() {
            *i += 1;
        }
        *i > start
    }
    fn identifier(s: &[u8], i: &mut usize) -> bool {
        loop {
            if !b_name(s, i) {
                return false;
            }
            if *i < s.len() && s[*i] == b'[' {
                *i += 1;
                loop {
                    if !uint(s, i) {
                        return false;
                    }
                    match s.get(*i) {
                        Some(b',') => *i += 1,
                        Some(b']') => {
                            *i += 1;
                            break;
                        }
                        _ => return false,
                    }
                }
            }
            if *i < s.len() && s[*i] == b'.' {
                *i += 1;
            } else {
                return true;
            }
        }
    }
    let s = name.as_bytes();
    let mut i = 0;
    if let Some(rest) = name.strip_prefix("der(") {
        let r = rest.as_bytes();
        if !identifier(r, &mut i) {
            return false;
        }
        if r.get(i) == Some(&b',') {
            i += 1;
            if !uint(r, &mut i) {
                return false;
            }
        }
        return r.get(i) == Some(&b')') && i + 1 == r.len();
    }
    identifier(s, &mut i) && i == s.len()
}

/// Checks the (causality, variability, initial) combination against FMI 2.0's table.
fn check_combo(v: &VarDescription) -> std::result::Result<(), String> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    let m = &v.meta;
    if matches!(m.causality, C::Input | C::Independent) {
        if let Some(i) = m.initial {
            return Err(format!(
                "causality=\"{}\" must not have an initial attribute (it has initial=\"{}\")",
                causality_str(m.causality),
                initial_str(i)
            ));
        }
    }
    if v.var_type != VarType::Real && m.variability == V::Continuous {
        return Err(format!(
            "a {} variable cannot be variability=\"continuous\" (use discrete, fixed, tunable or constant)",
            type_name(v.var_type)
        ));
    }
    let legal_initials: &[I] = match (m.variability, m.causality) {
        (V::Constant, C::Output | C::Local) => &[I::Exact],
        (V::Fixed | V::Tunable, C::Parameter) => &[I::Exact],
        (V::Fixed | V::Tunable, C::CalculatedParameter | C::Local) => &[I::Calculated, I::Approx],
        (V::Discrete | V::Continuous, C::Input) => &[],
        (V::Discrete | V::Continuous, C::Output | C::Local) => {
            &[I::Calculated, I::Exact, I::Approx]
        }
        (V::Continuous, C::Independent) => &[],
        _ => {
            return Err(format!(
                "causality=\"{}\" with variability=\"{}\" is not a legal FMI 2.0 combination",
                causality_str(m.causality),
                variability_str(m.variability)
            ))
        }
    };
    match effective_initial(m) {
        None if legal_initials.is_empty() => Ok(()),
        Some(i) if legal_initials.contains(&i) => Ok(()),
        other => Err(format!(
            "initial=\"{}\" is not allowed for causality=\"{}\", variability=\"{}\"",
            other.map(initial_str).unwrap_or("(none)"),
            causality_str(m.causality),
            variability_str(m.variability)
        )),
    }
}

/// Does FMI 2.0 require a start value for this variable?
fn start_required(v: &VarDescription) -> bool {
    v.meta.causality == Causality::Input
        || matches!(
            effective_initial(&v.meta),
            Some(Initial::Exact) | Some(Initial::Approx)
        )
}

/// All problems of one model, in table order. Empty = valid.
pub fn validate(desc: &FmuDescriptor) -> Vec<String> {
    let mut p = Vec::new();
    validate_header(desc, &mut p);
    let mut seen = Seen::default();
    for v in &desc.variables {
        check_variable(v, &mut seen, &mut p);
    }
    let independents = seen.independents;
    if independents > 1 {
        p.push(format!(
            "{independents} variables have causality=\"independent\" (at most one allowed)"
        ));
    }
    // Output dependencies refer to inputs (checked once all names are known).
    for v in &desc.variables {
        if v.meta.causality != Causality::Output {
            continue;
        }
        if let Dependencies::On(deps) = v.meta.dependencies {
            for d in deps {
                match desc.variables.iter().find(|w| w.meta.name == *d) {
                    None => p.push(format!(
                        "variable {:?}: depends on {d:?}, which is not a variable",
                        v.meta.name
                    )),
                    Some(w) if w.meta.causality != Causality::Input => p.push(format!(
                        "variable {:?}: depends on {d:?}, which is causality=\"{}\", not an input",
                        v.meta.name,
                        causality_str(w.meta.causality)
                    )),
                    Some(_) => {}
                }
            }
        }
    }
    p
}

/// The header's rules: identifier, names, GUID, default experiment.
fn validate_header(desc: &FmuDescriptor, p: &mut Vec<String>) {
    let info = &desc.info;
    if !is_c_identifier(info.model_identifier) {
        p.push(format!(
            "modelIdentifier {:?} is not a C identifier",
            info.model_identifier
        ));
    }
    if info.model_name.trim().is_empty() {
        p.push("modelName is empty".into());
    }
    if info.description.trim().is_empty() {
        p.push("model description is empty".into());
    }
    if desc.guid.trim().is_empty() || desc.guid.chars().any(|c| c.is_whitespace()) {
        p.push(format!("guid {:?} is empty or has whitespace", desc.guid));
    }
    let de = &info.default_experiment;
    let finite = [
        de.start_time,
        de.stop_time,
        de.step_size,
        de.tolerance.unwrap_or(1.0),
    ]
    .iter()
    .all(|x| x.is_finite());
    if !finite
        || de.stop_time <= de.start_time
        || de.step_size <= 0.0
        || de.step_size > de.stop_time - de.start_time
        || de.tolerance.is_some_and(|t| t <= 0.0)
    {
        p.push(format!(
            "DefaultExperiment {de:?} must have finite values, startTime < stopTime, \
             0 < stepSize <= stopTime - startTime and tolerance > 0"
        ));
    }
}

/// What the variables checked so far used: names, (type, value reference) pairs, and
/// how many are independent.
#[derive(Default)]
struct Seen<'a> {
    names: HashMap<&'a str, usize>,
    vrs: HashSet<(u8, u32)>,
    independents: usize,
}

/// One variable's rules (name, value reference, type, causality and variability, start,
/// range, unit, dependencies).
fn check_variable<'a>(v: &'a VarDescription, seen: &mut Seen<'a>, p: &mut Vec<String>) {
    let who = format!("variable {:?}", v.meta.name);
    check_identity(v, &who, seen, p);
    let start_f64 = check_start(v, &who, p);
    check_range(v, &who, start_f64, p);
    check_unit(v, &who, p);
    check_dependencies(v, &who, p);
}

/// Name, value reference, description, causality/variability/initial combination, and
/// the type of the independent variable.
fn check_identity<'a>(v: &'a VarDescription, who: &str, seen: &mut Seen<'a>, p: &mut Vec<String>) {
    let (names, vrs, independents) = (&mut seen.names, &mut seen.vrs, &mut seen.independents);
    let m = &v.meta;
    if let Some(first) = names.insert(m.name, v.vr as usize) {
        p.push(format!(
            "{who}: duplicate name (also valueReference {first})"
        ));
    }
    if !is_structured_name(m.name) {
        p.push(format!(
            "{who}: not a valid structured FMI name (identifiers separated by '.', \
                 optional [indices], or der(...))"
        ));
    }
    let type_space = match v.var_type {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
    };
    if !vrs.insert((type_space, v.vr)) {
        p.push(format!("{who}: valueReference {} used twice", v.vr));
    }
    if m.description.trim().is_empty() {
        p.push(format!("{who}: description is empty"));
    } else if m.description.chars().any(|c| c.is_control()) {
        p.push(format!(
            "{who}: description contains a control character (newline, tab, ...)"
        ));
    }
    if let Err(e) = check_combo(v) {
        p.push(format!("{who}: {e}"));
    }
    if m.causality == Causality::Independent {
        *independents += 1;
        if v.var_type != VarType::Real {
            p.push(format!("{who}: the independent variable must be Real"));
        }
    }
}

/// The start value: present exactly when required, finite, of the variable's type.
/// Returns it as a number (Real or Integer) for the range check.
fn check_start(v: &VarDescription, who: &str, p: &mut Vec<String>) -> Option<f64> {
    match (start_required(v), v.start) {
        (true, None) => p.push(format!("{who}: a start value is required but missing")),
        (false, Some(_)) => p.push(format!(
            "{who}: has a start value but must not (initial calculated or independent)"
        )),
        _ => {}
    }
    let start_f64 = match v.start {
        Some(Value::Real(x)) => {
            if !x.is_finite() {
                p.push(format!("{who}: start value {x} is not finite"));
            }
            Some(x)
        }
        Some(Value::Integer(i)) => Some(f64::from(i)),
        Some(Value::Boolean(_)) | None => None,
    };
    if let Some(start) = v.start {
        let matches = matches!(
            (start, v.var_type),
            (Value::Real(_), VarType::Real)
                | (Value::Integer(_), VarType::Integer)
                | (Value::Boolean(_), VarType::Boolean)
        );
        if !matches {
            p.push(format!("{who}: start value {start:?} has the wrong type"));
        }
    }
    start_f64
}

/// min and max: allowed for the type, finite, ordered, and around the start value.
fn check_range(v: &VarDescription, who: &str, start_f64: Option<f64>, p: &mut Vec<String>) {
    let m = &v.meta;
    for (what, bound) in [("min", m.min), ("max", m.max)] {
        let Some(b) = bound else { continue };
        match v.var_type {
            VarType::Boolean => p.push(format!("{who}: a Boolean cannot have {what}")),
            VarType::Integer if b.fract() != 0.0 || b.abs() > f64::from(i32::MAX) => {
                p.push(format!("{who}: {what} = {b} is not a 32-bit integer"))
            }
            _ if !b.is_finite() => p.push(format!(
                "{who}: {what} = {b} is not finite (omit it instead)"
            )),
            _ => {}
        }
    }
    if let (Some(lo), Some(hi)) = (m.min, m.max) {
        if lo > hi {
            p.push(format!("{who}: min = {lo} > max = {hi}"));
        }
    }
    if let Some(s) = start_f64 {
        if m.min.is_some_and(|lo| s < lo) || m.max.is_some_and(|hi| s > hi) {
            p.push(format!(
                "{who}: start = {s} is outside [min, max] = [{}, {}]",
                m.min.map_or("-".into(), |x| x.to_string()),
                m.max.map_or("-".into(), |x| x.to_string())
            ));
        }
    }
}

/// unit and displayUnit: on Reals only, known to the unit table, a display unit of the unit.
fn check_unit(v: &VarDescription, who: &str, p: &mut Vec<String>) {
    let m = &v.meta;
    match (m.unit, m.display_unit) {
        (Some(u), _) if v.var_type != VarType::Real => p.push(format!(
            "{who}: unit {u:?} on a {} variable (FMI 2.0 has units on Reals only)",
            type_name(v.var_type)
        )),
        (None, Some(du)) => p.push(format!("{who}: displayUnit {du:?} without a unit")),
        (Some(u), du) => match units::lookup(u) {
            None => p.push(format!(
                "{who}: unknown unit {u:?}: add it to the unit table in build-fmu/src/units.rs"
            )),
            Some(def) => {
                if let Some(du) = du {
                    if !def.display.iter().any(|d| d.name == du) {
                        let known: Vec<_> = def.display.iter().map(|d| d.name).collect();
                        p.push(format!(
                            "{who}: displayUnit {du:?} is not a display unit of {u:?} \
                                 (known: {known:?}; add it in build-fmu/src/units.rs)"
                        ));
                    }
                }
            }
        },
        (None, None) => {}
    }
}

/// Dependencies: stated by every output, and by outputs only.
fn check_dependencies(v: &VarDescription, who: &str, p: &mut Vec<String>) {
    let m = &v.meta;
    match (m.causality, m.dependencies) {
        (Causality::Output, Dependencies::NotApplicable) => p.push(format!(
            "{who}: an output must state its direct dependencies \
                 (Dependencies::None or Dependencies::On(&[inputs]))"
        )),
        (Causality::Output, _) | (_, Dependencies::NotApplicable) => {}
        (c, _) => p.push(format!(
            "{who}: dependencies are only for outputs (this is causality=\"{}\")",
            causality_str(c)
        )),
    }
}
