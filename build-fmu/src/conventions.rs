//! What a user asks first about an FMU's variables, computed from its variable table and
//! default start values: the sign conventions (load force, pressures, flows, measurements)
//! and the actuator's capacity (largest force, no-load flow at full opening, command range).
//!
//! Each note is one paragraph of inline markdown: `code`, `**bold**`, `$formula$` in
//! model.md's notation ([`crate::mathml`]) and `[Mn]` references; [`crate::docs`] renders it
//! as HTML, [`crate::fmus_md`] as markdown.

use servo_model::fmus::FmuDescriptor;
use servo_model::variables::{Causality, Value};

/// A number with 3 significant digits; integers from 1 000 up with thin-space thousands.
pub fn figure(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1000.0..1e7).contains(&a) && (x.round() - x).abs() < 0.05 * a.max(1.0) / 1000.0 {
        let digits = format!("{:.0}", a);
        let mut o = String::new();
        for (i, c) in digits.chars().enumerate() {
            if i > 0 && (digits.len() - i) % 3 == 0 {
                o.push(' ');
            }
            o.push(c);
        }
        return if x < 0.0 { format!("-{o}") } else { o };
    }
    if (0.01..1000.0).contains(&a) {
        let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.decimals$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        return s;
    }
    let s = format!("{x:.2e}");
    // 2.24e-4 rather than 2.24e-4 with trailing zeros of the mantissa
    match s.split_once('e') {
        Some((m, e)) => {
            let m = if m.contains('.') {
                m.trim_end_matches('0').trim_end_matches('.')
            } else {
                m
            };
            format!("{m}e{e}")
        }
        None => s,
    }
}

/// Looks up variables of one FMU by name.
pub struct Vars<'a>(pub &'a FmuDescriptor);

impl Vars<'_> {
    /// The value reference of a variable.
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.0
            .variables
            .iter()
            .find(|v| v.meta.name == name)
            .map(|v| v.vr)
    }

    /// The default start value of a Real variable.
    pub fn start(&self, name: &str) -> Option<f64> {
        self.0
            .variables
            .iter()
            .find(|v| v.meta.name == name)
            .and_then(|v| match v.start {
                Some(Value::Real(x)) => Some(x),
                _ => None,
            })
    }

    fn has(&self, name: &str, causality: Causality) -> bool {
        self.0
            .variables
            .iter()
            .any(|v| v.meta.name == name && v.meta.causality == causality)
    }

    /// `` `name` (vr N) `` for a variable the FMU has.
    fn named(&self, name: &str) -> String {
        match self.vr(name) {
            Some(vr) => format!("`{name}` (vr {vr})"),
            None => format!("`{name}`"),
        }
    }
}

/// The actuator's capacity for the default parameters: (largest force [N], no-load flow at
/// full opening [m3/s] and piston speed [m/s] if the command saturates, command limit [V]).
pub struct Capacity {
    pub force: f64,
    pub no_load: Option<(f64, f64)>,
    pub u_max: f64,
}

/// [`Capacity`] of an FMU with a cylinder ([M1]: force A PL with PL at most Ps - Pr; [M2]:
/// at PL = 0 and full opening, P1 = P2 = (Ps + Pr)/2 and Q1 = Kf u_max sqrt((Ps - Pr)/2)).
pub fn capacity(desc: &FmuDescriptor) -> Option<Capacity> {
    let v = Vars(desc);
    let area = v.start("cylinder.A")?;
    let ps = v.start("supply.Ps")?;
    let pr = v.start("supply.Pr").unwrap_or(0.0);
    let u_max = v.start("valve.u_max").unwrap_or(0.0);
    let no_load = v.start("valve.Kf").filter(|_| u_max > 0.0).map(|kf| {
        let q = kf * u_max * ((ps - pr) / 2.0).max(0.0).sqrt();
        (q, q / area)
    });
    Some(Capacity {
        force: area * (ps - pr),
        no_load,
        u_max,
    })
}

/// The notes for one FMU, in the order a user needs them (empty for a model with none of
/// these variables).
pub fn notes(desc: &FmuDescriptor) -> Vec<String> {
    let v = Vars(desc);
    let mut out = Vec::new();
    if v.has("F_load", Causality::Input) {
        out.push(format!(
            "**Load force.** {} [N] enters [M1] as the load force d, $m x'' = A PL - b x' - d$: \
             a positive value opposes positive motion (it pushes the rod toward negative x). \
             Position, velocity, acceleration and PL are positive in the same direction.",
            v.named("F_load")
        ));
    }
    if v.vr("P1").is_some() {
        out.push(
            "**Pressures.** `P1`, `P2` are absolute chamber pressures in Pa (the model is valid \
             for Pr <= P <= Ps and warns outside); $PL = P1 - P2$, positive PL pushes toward \
             positive x."
                .to_string(),
        );
    } else if v.vr("PL").is_some() {
        out.push(format!(
            "**Pressures.** {} is the load pressure of [M1] in Pa; positive PL pushes toward \
             positive x.",
            v.named("PL")
        ));
    }
    if v.vr("Q1").is_some() {
        out.push(format!(
            "**Flows.** {} flows into chamber 1 and {} out of chamber 2 [M2], in m3/s; both are \
             positive for u > 0, which opens P to A and B to T and drives positive motion.",
            v.named("Q1"),
            v.named("Q2")
        ));
    }
    if v.has("Q_error", Causality::Input) {
        out.push(format!(
            "**Flow error.** {} adds to the flow error w of [M4], [M5]: a positive value lowers \
             $PL'$, against positive motion.",
            v.named("Q_error")
        ));
    }
    if v.has("x_meas", Causality::Input) {
        out.push(format!(
            "**Measurements and command.** {}, {}, {}, {} follow the plant's convention \
             (positive x where positive PL pushes); u > 0 commands positive motion.",
            v.named("x_meas"),
            v.named("v_meas"),
            v.named("a_meas"),
            v.named("PL_meas")
        ));
    }
    if let Some(c) = capacity(desc) {
        let mut s = format!(
            "**Capacity (default parameters).** Largest force $A (Ps - Pr)$ = {} N (at \
             PL = Ps - Pr, [M1]); a load beyond it saturates the valve whatever the command.",
            figure(c.force)
        );
        if let Some((q, speed)) = c.no_load {
            s.push_str(&format!(
                " No-load flow at full opening $Kf u_max sqrt((Ps - Pr)/2)$ = {} m3/s ({} L/min, \
                 [M2] with P1 = P2 = (Ps + Pr)/2), a piston speed of {} m/s.",
                figure(q),
                figure(q * 60_000.0),
                figure(speed)
            ));
        }
        out.push(s);
    }
    for (name, what) in [("valve.u_max", "valve"), ("command.u_max", "controller")] {
        let Some(u) = v.start(name) else { continue };
        out.push(if u > 0.0 {
            format!(
                "**Command range ({what}).** $|u| <= u_max$ with {} = {} V; 0 means no \
                 saturation.",
                v.named(name),
                figure(u)
            )
        } else {
            format!(
                "**Command range ({what}).** Unbounded by default ({} = 0, no saturation).",
                v.named(name)
            )
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::figure;

    #[test]
    fn figures() {
        assert_eq!(figure(1400.0), "1 400");
        assert_eq!(figure(2.2449944e-4), "2.24e-4");
        assert_eq!(figure(13.4699), "13.5");
        assert_eq!(figure(1.1224972), "1.12");
        assert_eq!(figure(10.0), "10");
        assert_eq!(figure(0.0), "0");
    }
}
