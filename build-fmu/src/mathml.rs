//! The plain-text equation notation of docs/model.md, typeset as MathML (which browsers
//! render with no script and no network).
//!
//! The notation is what model.md's equation blocks are written in:
//! - names: `x`, `PL`, `Kf`, `x1`, `W3j`, `k_a2`, `k_{ai}`, `tau_v`; a name of letters then
//!   digits or of two letters is a base with a subscript (`x1` = x₁, `PL` = P_L, `Ve` =
//!   V_e), Greek names (`alpha1`, `Theta3`, `rho12`) become Greek letters, `gbar` is g with
//!   a bar, other words of three or more letters (`with`, `else`) are text;
//! - primes `x''`, superscripts `^2`, `^T`, `^-t`, `^{-t}`, `^(n)`, after a name or a
//!   parenthesised group;
//! - `sqrt(...)` as a radical, `sin`, `atan`, `exp`, `sgn`, `max`, ... upright, `sum_k`;
//! - numbers `40`, `0.5`, `1e-6` (as 10⁻⁶), `2e8` (as 2·10⁸); `inf` is ∞;
//! - operators `= + - / , ; : < > <= >= ~ -> <- | ||`; `"text"` is text;
//! - a single space between two terms is a product (a thin space), two or more spaces
//!   separate equations on one line (a wide space).

use std::fmt::Write;

/// Greek letter names and their characters.
const GREEK: &[(&str, char)] = &[
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ε'),
    ("zeta", 'ζ'),
    ("eta", 'η'),
    ("theta", 'θ'),
    ("kappa", 'κ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("nu", 'ν'),
    ("xi", 'ξ'),
    ("pi", 'π'),
    ("rho", 'ρ'),
    ("sigma", 'σ'),
    ("tau", 'τ'),
    ("phi", 'φ'),
    ("chi", 'χ'),
    ("psi", 'ψ'),
    ("omega", 'ω'),
    ("Gamma", 'Γ'),
    ("Delta", 'Δ'),
    ("Theta", 'Θ'),
    ("Lambda", 'Λ'),
    ("Sigma", 'Σ'),
    ("Phi", 'Φ'),
    ("Psi", 'Ψ'),
    ("Omega", 'Ω'),
];

/// Functions set upright.
const FUNCTIONS: &[&str] = &[
    "sin", "cos", "tan", "atan", "exp", "ln", "log", "sgn", "max", "min", "sup", "sat",
];

/// Two-letter words that are text, not a base with a subscript.
const WORDS2: &[&str] = &[
    "an", "as", "at", "be", "by", "if", "in", "is", "it", "no", "of", "on", "or", "to",
];

fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '&' => o.push_str("&amp;"),
            '"' => o.push_str("&quot;"),
            c => o.push(c),
        }
    }
    o
}

fn mi(s: &str) -> String {
    format!("<mi>{}</mi>", esc(s))
}

fn mo(s: &str) -> String {
    format!("<mo>{}</mo>", esc(s))
}

fn mn(s: &str) -> String {
    format!("<mn>{}</mn>", esc(s))
}

/// A subscript's text in one row: digits as numbers, a run of three or more letters as one
/// (upright) word (`u_max`, `w_amp`), shorter runs as single letters (`k_ai`, `W3j`).
fn sub_row(s: &str) -> String {
    let mut o = String::from("<mrow>");
    let chars: Vec<char> = s.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let digit = chars[i].is_ascii_digit();
        let n = chars[i..]
            .iter()
            .take_while(|c| c.is_ascii_digit() == digit)
            .count();
        let run: String = chars[i..i + n].iter().collect();
        if digit {
            o.push_str(&mn(&run));
        } else if n >= 3 {
            o.push_str(&mi(&run));
        } else {
            for c in run.chars() {
                o.push_str(&mi(&c.to_string()));
            }
        }
        i += n;
    }
    o.push_str("</mrow>");
    o
}

fn greek(name: &str) -> Option<char> {
    GREEK.iter().find(|(n, _)| *n == name).map(|(_, c)| *c)
}

/// A token of the notation.
#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Word(String),
    Num(String),
    Op(String),
    Open(char),
    Close(char),
    Text(String),
    /// `_` and what it subscripts (a braced group is kept raw).
    Sub(String),
    /// `^` and its raw argument.
    Sup(String),
    Primes(usize),
    /// Whitespace: its width in spaces.
    Space(usize),
}

/// At `c[*i] == '{'`: the text up to the matching `}`, and `*i` after it.
fn braced(c: &[char], i: &mut usize) -> String {
    let mut depth = 0;
    let start = *i + 1;
    while *i < c.len() {
        match c[*i] {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    break;
                }
            }
            _ => {}
        }
        *i += 1;
    }
    let end = (*i).min(c.len());
    *i += 1;
    c[start..end].iter().collect()
}

/// At the start of a number: the index after it (digits, a point, an exponent).
fn number_end(c: &[char], i: usize) -> usize {
    let mut j = i;
    while j < c.len() && (c[j].is_ascii_digit() || c[j] == '.') {
        j += 1;
    }
    // an exponent: e or E, optional sign, digits
    if j < c.len() && (c[j] == 'e' || c[j] == 'E') {
        let mut k = j + 1;
        if k < c.len() && (c[k] == '-' || c[k] == '+') {
            k += 1;
        }
        if k < c.len() && c[k].is_ascii_digit() {
            while k < c.len() && c[k].is_ascii_digit() {
                k += 1;
            }
            j = k;
        }
    }
    j
}

/// After a `^`: its raw argument (`{...}` without braces, `(...)` with parentheses, or a
/// signed word), and `*i` after it.
fn superscript(c: &[char], i: &mut usize) -> String {
    if c.get(*i) == Some(&'{') {
        return braced(c, i);
    }
    let start = *i;
    if c.get(*i) == Some(&'(') {
        let mut depth = 0;
        while *i < c.len() {
            match c[*i] {
                '(' => depth += 1,
                ')' => {
                    depth -= 1;
                    if depth == 0 {
                        *i += 1;
                        break;
                    }
                }
                _ => {}
            }
            *i += 1;
        }
    } else {
        if c.get(*i) == Some(&'-') {
            *i += 1;
        }
        while *i < c.len() && (c[*i].is_ascii_alphanumeric() || c[*i] == '.') {
            *i += 1;
        }
    }
    c[start..*i].iter().collect()
}

fn lex(s: &str) -> Vec<Tok> {
    let c: Vec<char> = s.chars().collect();
    let mut i = 0;
    let mut out = Vec::new();
    while i < c.len() {
        let ch = c[i];
        if ch == ' ' {
            let n = c[i..].iter().take_while(|&&x| x == ' ').count();
            out.push(Tok::Space(n));
            i += n;
        } else if ch.is_ascii_alphabetic() {
            let n = c[i..]
                .iter()
                .take_while(|x| x.is_ascii_alphanumeric())
                .count();
            out.push(Tok::Word(c[i..i + n].iter().collect()));
            i += n;
        } else if ch.is_ascii_digit()
            || (ch == '.' && c.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let j = number_end(&c, i);
            out.push(Tok::Num(c[i..j].iter().collect()));
            i = j;
        } else if ch == '_' {
            i += 1;
            if c.get(i) == Some(&'{') {
                out.push(Tok::Sub(braced(&c, &mut i)));
            } else {
                let n = c[i..]
                    .iter()
                    .take_while(|x| x.is_ascii_alphanumeric())
                    .count();
                out.push(Tok::Sub(c[i..i + n].iter().collect()));
                i += n;
            }
        } else if ch == '^' {
            i += 1;
            out.push(Tok::Sup(superscript(&c, &mut i)));
        } else if ch == '\'' {
            let n = c[i..].iter().take_while(|&&x| x == '\'').count();
            out.push(Tok::Primes(n));
            i += n;
        } else if ch == '"' {
            let n = c[i + 1..].iter().take_while(|&&x| x != '"').count();
            out.push(Tok::Text(c[i + 1..i + 1 + n].iter().collect()));
            i += n + 2;
        } else if "([{".contains(ch) {
            out.push(Tok::Open(ch));
            i += 1;
        } else if ")]}".contains(ch) {
            out.push(Tok::Close(ch));
            i += 1;
        } else {
            let two: String = c[i..(i + 2).min(c.len())].iter().collect();
            let op = match two.as_str() {
                "<=" | ">=" | "->" | "<-" | "||" | "!=" => two,
                _ => ch.to_string(),
            };
            i += op.chars().count();
            out.push(Tok::Op(op));
        }
    }
    out
}

/// A name as MathML, without its scripts: (base, subscript from the name itself).
fn name(w: &str) -> (String, Option<String>, bool) {
    // the bool: the word is prose (text), not a symbol
    if w == "inf" {
        return (mi("∞"), None, false);
    }
    if w == "sum" {
        return (mo("∑"), None, false);
    }
    if FUNCTIONS.contains(&w) || w == "sqrt" {
        return (mi(w), None, false);
    }
    if let Some(g) = greek(w) {
        return (mi(&g.to_string()), None, false);
    }
    let (letters, rest) = w.split_at(w.find(|c: char| c.is_ascii_digit()).unwrap_or(w.len()));
    if let Some(g) = greek(letters) {
        let rest = (!rest.is_empty()).then(|| sub_row(rest));
        return (mi(&g.to_string()), rest, false);
    }
    if let Some(stem) = letters.strip_suffix("bar").filter(|s| s.len() == 1) {
        let base = format!("<mover accent=\"true\">{}{}</mover>", mi(stem), mo("¯"));
        let rest = (!rest.is_empty()).then(|| sub_row(rest));
        return (base, rest, false);
    }
    if w.len() == 1 {
        return (mi(w), None, false);
    }
    if !rest.is_empty() && !letters.is_empty() {
        // x1, W3j, V01, f1n: the leading letters, the rest as subscript
        if letters.len() == 1 {
            return (mi(letters), Some(sub_row(rest)), false);
        }
    }
    if rest.is_empty() && w.len() == 2 && !WORDS2.contains(&w) {
        // PL, Ps, Kf, Ve, yd: a base and a one-letter subscript
        return (mi(&w[..1]), Some(sub_row(&w[1..])), false);
    }
    (format!("<mtext>{}</mtext>", esc(w)), None, true)
}

/// Primes as a postfix operator after the (scripted) base: the prime glyphs are raised
/// already, and a superscript would shrink them to dots.
fn primes(n: usize) -> String {
    let p = match n {
        1 => "′".to_string(),
        2 => "″".to_string(),
        3 => "‴".to_string(),
        n => "′".repeat(n),
    };
    format!("<mo form=\"postfix\" lspace=\"0\" rspace=\"0.05em\">{p}</mo>")
}

fn number(s: &str) -> String {
    let Some(epos) = s.find(['e', 'E']) else {
        return mn(s);
    };
    let (mant, exp) = (&s[..epos], &s[epos + 1..]);
    let exp = exp.trim_start_matches('+').replace('-', "−");
    let pow = format!("<msup>{}{}</msup>", mn("10"), mn(&exp));
    if mant == "1" {
        pow
    } else {
        format!("<mrow>{}{}{pow}</mrow>", mn(mant), mo("·"))
    }
}

/// Wraps `base` with its scripts.
fn scripted(base: String, sub: Option<String>, sup: Option<String>) -> String {
    match (sub, sup) {
        (None, None) => base,
        (Some(b), None) => format!("<msub>{base}{b}</msub>"),
        (None, Some(p)) => format!("<msup>{base}{p}</msup>"),
        (Some(b), Some(p)) => format!("<msubsup>{base}{b}{p}</msubsup>"),
    }
}

fn op(o: &str) -> String {
    let s = match o {
        "-" => "−",
        "<=" => "≤",
        ">=" => "≥",
        "->" => "→",
        "<-" => "←",
        "!=" => "≠",
        "~" => "≈",
        "*" => "·",
        "||" => "‖",
        o => o,
    };
    match o {
        "|" | "||" => format!(
            "<mo fence=\"true\" stretchy=\"false\" lspace=\"0.05em\" rspace=\"0.05em\">{s}</mo>"
        ),
        "/" => format!("<mo stretchy=\"false\">{s}</mo>"),
        _ => mo(s),
    }
}

struct Parser {
    toks: Vec<Tok>,
    i: usize,
}

impl Parser {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.i)
    }

    /// Subscript, superscript and primes following an atom: (subscript, superscript,
    /// primes to append after the scripted atom).
    fn scripts(&mut self, mut sub: Option<String>) -> (Option<String>, Option<String>, String) {
        let mut sup: Vec<String> = Vec::new();
        let mut after = String::new();
        loop {
            match self.peek().cloned() {
                Some(Tok::Sub(s)) if sub.is_none() => {
                    self.i += 1;
                    // k_a2, V_I1: one flat subscript; k_{a,i}: parsed
                    sub = Some(if s.chars().all(|c| c.is_ascii_alphanumeric()) {
                        sub_row(&s)
                    } else {
                        to_mathml_row(&s)
                    });
                }
                Some(Tok::Primes(n)) => {
                    self.i += 1;
                    after.push_str(&primes(n));
                }
                Some(Tok::Sup(s)) => {
                    self.i += 1;
                    sup.push(to_mathml_row(&s));
                }
                _ => break,
            }
        }
        let sup = match sup.len() {
            0 => None,
            1 => sup.pop(),
            _ => Some(format!("<mrow>{}</mrow>", sup.concat())),
        };
        (sub, sup, after)
    }

    /// Parses up to the closing `close` (consumed) or the end.
    fn seq(&mut self, close: Option<char>) -> String {
        let mut out = String::new();
        let mut prev_term = false;
        while let Some(t) = self.peek().cloned() {
            self.i += 1;
            match t {
                Tok::Close(c) if Some(c) == close => break,
                Tok::Space(n) => {
                    let next_term = matches!(
                        self.peek(),
                        Some(Tok::Word(_) | Tok::Num(_) | Tok::Open(_) | Tok::Text(_))
                    );
                    if n >= 2 {
                        out.push_str("<mspace width=\"1.2em\"/>");
                    } else if prev_term && next_term {
                        out.push_str("<mspace width=\"0.2em\"/>");
                    }
                    continue;
                }
                Tok::Word(w) if w == "sqrt" && self.peek() == Some(&Tok::Open('(')) => {
                    self.i += 1;
                    let inner = self.seq(Some(')'));
                    let (sub, sup, p) = self.scripts(None);
                    out.push_str(&scripted(format!("<msqrt>{inner}</msqrt>"), sub, sup));
                    out.push_str(&p);
                }
                Tok::Word(w) => {
                    let (base, sub, text) = name(&w);
                    if text {
                        out.push_str(&base);
                    } else {
                        let (sub, sup, p) = self.scripts(sub);
                        out.push_str(&scripted(base, sub, sup));
                        out.push_str(&p);
                    }
                }
                Tok::Num(n) => {
                    let (sub, sup, p) = self.scripts(None);
                    out.push_str(&scripted(number(&n), sub, sup));
                    out.push_str(&p);
                }
                Tok::Open(o) => {
                    let close = match o {
                        '(' => ')',
                        '[' => ']',
                        _ => '}',
                    };
                    let inner = self.seq(Some(close));
                    let group = if o == '{' {
                        format!("<mrow>{inner}</mrow>")
                    } else {
                        // not stretchy: the notation has no fractions to grow around
                        format!(
                            "<mrow><mo stretchy=\"false\">{o}</mo>{inner}\
                             <mo stretchy=\"false\">{close}</mo></mrow>"
                        )
                    };
                    let (sub, sup, p) = self.scripts(None);
                    out.push_str(&scripted(group, sub, sup));
                    out.push_str(&p);
                }
                Tok::Close(c) => out.push_str(&mo(&c.to_string())),
                Tok::Text(s) => {
                    let _ = write!(out, "<mtext>{}</mtext>", esc(&s));
                }
                Tok::Op(o) => {
                    // a sign where no term precedes: a prefix operator (no binary spacing)
                    if (o == "-" || o == "+") && !prev_term {
                        let sign = if o == "-" { "−" } else { "+" };
                        let _ = write!(
                            out,
                            "<mo form=\"prefix\" lspace=\"0\" rspace=\"0\">{sign}</mo>"
                        );
                    } else {
                        out.push_str(&op(&o));
                    }
                    prev_term = false;
                    continue;
                }
                Tok::Sub(s) => out.push_str(&format!("<msub><mrow/>{}</msub>", to_mathml_row(&s))),
                Tok::Sup(s) => out.push_str(&format!("<msup><mrow/>{}</msup>", to_mathml_row(&s))),
                Tok::Primes(n) => out.push_str(&primes(n)),
            }
            prev_term = true;
        }
        out
    }
}

/// The notation `s` as the children of one `<mrow>`.
pub fn to_mathml_row(s: &str) -> String {
    let mut p = Parser { toks: lex(s), i: 0 };
    let mut out = String::from("<mrow>");
    while p.i < p.toks.len() {
        out.push_str(&p.seq(None));
    }
    out.push_str("</mrow>");
    out
}

/// The notation `s` as one `<math>` element (`display="block"` for a display equation).
pub fn to_mathml(s: &str, block: bool) -> String {
    format!(
        "<math xmlns=\"http://www.w3.org/1998/Math/MathML\"{}>{}</math>",
        if block { " display=\"block\"" } else { "" },
        to_mathml_row(s.trim())
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_scripts_and_operators() {
        let m = to_mathml_row("m x'' = A PL - b x' - d");
        assert!(
            m.contains("<mi>x</mi><mo form=\"postfix\" lspace=\"0\" rspace=\"0.05em\">″</mo>"),
            "{m}"
        );
        assert!(
            m.contains("<msub><mi>P</mi><mrow><mi>L</mi></mrow></msub>"),
            "{m}"
        );
        assert!(m.contains("<mo>−</mo>") && m.contains("<mo>=</mo>"), "{m}");
        let m = to_mathml_row("rho12 = (k_a2^2 - z2^2)/(k_a1^2 - z1^2)");
        assert!(
            m.contains("<msub><mi>ρ</mi><mrow><mn>12</mn></mrow></msub>"),
            "{m}"
        );
        assert!(
            m.contains("<msubsup><mi>k</mi><mrow><mi>a</mi><mn>2</mn></mrow>"),
            "{m}"
        );
        let m = to_mathml_row("Q1 = Kf u sqrt(Ps - P1)");
        assert!(m.contains("<msqrt>") && m.contains("</msqrt>"), "{m}");
        let m = to_mathml_row("yd = Ad atan(sin(wd t)) (1 - e^{-t})");
        assert!(
            m.contains("<mi>atan</mi>") && m.contains("<msup><mi>e</mi>"),
            "{m}"
        );
        let m = to_mathml_row("gbar_i' = r_i r_i'/gbar_i,  x <= 1e-6 W3^T");
        assert!(
            m.contains("<mover accent=\"true\"><mi>g</mi><mo>¯</mo></mover>"),
            "{m}"
        );
        assert!(m.contains("<mo>≤</mo>") && m.contains("<mn>−6</mn>"), "{m}");
        assert!(
            m.contains("<mspace width=\"1.2em\"/>"),
            "two spaces separate: {m}"
        );
        assert!(
            m.contains(
                "<msubsup><mi>W</mi><mrow><mn>3</mn></mrow><mrow><mi>T</mi></mrow></msubsup>"
            ),
            "{m}"
        );
        // prose words stay text; nothing of the notation is left raw
        let m = to_mathml_row("u >= 0: Q1 = 1, \"else\" with");
        assert!(
            m.contains("<mtext>else</mtext>") && m.contains("<mtext>with</mtext>"),
            "{m}"
        );
        for raw in ["^", "_", "sqrt(", "''", "<="] {
            let body: String = to_mathml_row("k_a1^2 x'' sqrt(y) <= 2")
                .replace("<mo>", "")
                .replace("</mo>", "");
            assert!(!body.contains(raw), "{raw} in {body}");
        }
    }

    #[test]
    fn brackets_balance_and_escape() {
        let m = to_mathml("|u| <= u_max, a < b & c", true);
        assert!(m.starts_with("<math") && m.ends_with("</math>"));
        assert!(m.contains("&lt;") && m.contains("&amp;"), "{m}");
        assert_eq!(
            m.matches("<mrow>").count(),
            m.matches("</mrow>").count(),
            "{m}"
        );
        let m = to_mathml_row("(a (b) [c]");
        assert_eq!(
            m.matches("<mrow>").count(),
            m.matches("</mrow>").count(),
            "{m}"
        );
    }
}
