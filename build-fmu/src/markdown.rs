//! The markdown of docs/model.md as HTML: the subset that file uses (headings, paragraphs,
//! lists, code spans, `**bold**`, `*italic*`, fenced blocks) plus its equation blocks
//! (fences with the info string `eq`, one equation line per line, typeset by
//! [`crate::mathml`]). An equation line may start with its label `[Mn]`; the label becomes
//! the anchor `#Mn`, and `[Mn]` in prose becomes a link to it.

use crate::mathml::to_mathml;
use std::collections::BTreeMap;
use std::fmt::Write;

/// Escapes text for HTML element content and attribute values.
pub fn escape_html(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// One line of an equation block: its label (`M2`, if the line starts with `[M2]`), its
/// indentation in characters and its notation.
#[derive(Debug, Clone, PartialEq)]
pub struct EqLine {
    pub label: Option<String>,
    pub indent: usize,
    pub text: String,
}

/// `[Mn]` at the start of `s`: (label, rest).
fn leading_label(s: &str) -> Option<(String, &str)> {
    let rest = s.strip_prefix("[M")?;
    let n = rest.chars().take_while(|c| c.is_ascii_digit()).count();
    let after = rest[n..].strip_prefix(']')?;
    (n > 0).then(|| (format!("M{}", &rest[..n]), after))
}

fn eq_line(line: &str) -> EqLine {
    let indent = line.chars().take_while(|&c| c == ' ').count();
    let t = line.trim();
    match leading_label(t) {
        Some((label, rest)) => EqLine {
            label: Some(label),
            indent,
            text: rest.trim().to_string(),
        },
        None => EqLine {
            label: None,
            indent,
            text: t.to_string(),
        },
    }
}

/// Every equation block of `md`, in order.
pub fn equation_blocks(md: &str) -> Vec<Vec<EqLine>> {
    let mut blocks = Vec::new();
    let mut cur: Option<Vec<EqLine>> = None;
    for line in md.lines() {
        let fence = line.trim_start().strip_prefix("```");
        match (&mut cur, fence) {
            (None, Some(info)) if info.trim() == "eq" => cur = Some(Vec::new()),
            (Some(_), Some(_)) => blocks.extend(cur.take()),
            (Some(b), None) if !line.trim().is_empty() => b.push(eq_line(line)),
            _ => {}
        }
    }
    blocks
}

/// The labelled equations of `md`: label -> the lines from the labelled one up to the next
/// label or the end of its block (its continuation lines).
pub fn labelled_equations(md: &str) -> BTreeMap<String, Vec<EqLine>> {
    let mut out: BTreeMap<String, Vec<EqLine>> = BTreeMap::new();
    for block in equation_blocks(md) {
        let mut label: Option<String> = None;
        for l in block {
            if let Some(new) = &l.label {
                label = Some(new.clone());
            }
            if let Some(k) = &label {
                out.entry(k.clone()).or_default().push(l);
            }
        }
    }
    out
}

/// Equation lines as HTML: one row each, label at the left, continuation lines indented.
/// `link_to`: `None` gives each label its `id` (the page that holds the equations), else the
/// label links to it on that page.
pub fn equation_html(lines: &[EqLine], link_to: Option<&str>) -> String {
    let base = lines.iter().map(|l| l.indent).min().unwrap_or(0);
    let mut h = String::from("<div class=\"eq\">\n");
    for l in lines {
        let label = match (&l.label, link_to) {
            (Some(k), None) => format!("<span class=\"eqno\" id=\"{k}\">[{k}]</span>"),
            (Some(k), Some(page)) => format!("<a class=\"eqno\" href=\"{page}#{k}\">[{k}]</a>"),
            (None, _) => "<span class=\"eqno\"></span>".to_string(),
        };
        // a continuation line's indentation beyond a label's width
        let pad = l.indent.saturating_sub(base).saturating_sub(6);
        let _ = writeln!(
            h,
            "<div class=\"eqrow\">{label}<span class=\"eqbody\" style=\"padding-left:{pad}ch\">{}</span></div>",
            to_mathml(&l.text, false)
        );
    }
    h.push_str("</div>\n");
    h
}

/// How `[Mn]` references and markdown links in prose become links.
pub struct Links<'a> {
    /// The page that holds the equation anchors (`""`: this page, `"model.html"`).
    pub equations_page: &'a str,
    /// The labels that exist (others stay text).
    pub labels: &'a BTreeMap<String, Vec<EqLine>>,
}

impl Links<'_> {
    fn equation(&self, label: &str) -> Option<String> {
        self.labels
            .contains_key(label)
            .then(|| format!("{}#{label}", self.equations_page))
    }
}

/// Inline markdown of one paragraph: code spans, `**bold**`, `*italic*`, `$formula$`
/// (inline MathML), `[text](target)` (as text: the files model.md names are not in an
/// FMU) and `[Mn]` links.
pub fn inline(s: &str, links: &Links<'_>) -> String {
    let mut out = String::new();
    let mut rest = s;
    let mut bold = false;
    let mut italic = false;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix('`') {
            if let Some(end) = r.find('`') {
                let _ = write!(out, "<code>{}</code>", escape_html(&r[..end]));
                rest = &r[end + 1..];
                continue;
            }
        }
        if let Some(r) = rest.strip_prefix('$') {
            if let Some(end) = r.find('$') {
                out.push_str(&crate::mathml::to_mathml(&r[..end], false));
                rest = &r[end + 1..];
                continue;
            }
        }
        if let Some(r) = rest.strip_prefix("**") {
            out.push_str(if bold { "</strong>" } else { "<strong>" });
            bold = !bold;
            rest = r;
            continue;
        }
        if let Some(r) = rest.strip_prefix('*') {
            let opens = !italic && r.starts_with(|c: char| !c.is_whitespace());
            if italic || (opens && r.contains('*')) {
                out.push_str(if italic { "</em>" } else { "<em>" });
                italic = !italic;
                rest = r;
                continue;
            }
        }
        if let Some((label, r)) = leading_label(rest) {
            match links.equation(&label) {
                Some(href) => {
                    let _ = write!(out, "<a href=\"{href}\">[{label}]</a>");
                }
                None => {
                    let _ = write!(out, "[{label}]");
                }
            }
            rest = r;
            continue;
        }
        if let Some(r) = rest.strip_prefix('[') {
            if let Some((text, after)) = r.split_once("](") {
                if let Some(end) = after.find(')') {
                    if !text.contains('[') {
                        out.push_str(&inline(text, links));
                        rest = &after[end + 1..];
                        continue;
                    }
                }
            }
        }
        let c = rest.chars().next().unwrap_or(' ');
        out.push_str(&escape_html(&c.to_string()));
        rest = &rest[c.len_utf8()..];
    }
    if italic {
        out.push_str("</em>");
    }
    if bold {
        out.push_str("</strong>");
    }
    out
}

/// A heading's anchor: lowercase letters, digits and `-`.
pub fn slug(s: &str) -> String {
    let mut o = String::new();
    for c in s.chars() {
        if c.is_ascii_alphanumeric() {
            o.push(c.to_ascii_lowercase());
        } else if !o.ends_with('-') && !o.is_empty() {
            o.push('-');
        }
    }
    o.trim_end_matches('-').to_string()
}

#[derive(PartialEq)]
enum Block {
    None,
    Para,
    List,
}

/// The markdown `md` as an HTML fragment. Headings start at `<h{1 + shift}>`.
pub fn to_html(md: &str, links: &Links<'_>, shift: usize) -> String {
    let mut h = String::new();
    let mut para: Vec<String> = Vec::new();
    let mut item: Vec<String> = Vec::new();
    let mut block = Block::None;
    let mut fence: Option<(bool, Vec<&str>)> = None; // (is eq, lines)
    let flush_item = |item: &mut Vec<String>, h: &mut String| {
        if !item.is_empty() {
            let _ = writeln!(h, "<li>{}</li>", inline(&item.join(" "), links));
            item.clear();
        }
    };
    let close =
        |block: &mut Block, para: &mut Vec<String>, item: &mut Vec<String>, h: &mut String| {
            match block {
                Block::Para => {
                    let _ = writeln!(h, "<p>{}</p>", inline(&para.join(" "), links));
                    para.clear();
                }
                Block::List => {
                    flush_item(item, h);
                    h.push_str("</ul>\n");
                }
                Block::None => {}
            }
            *block = Block::None;
        };
    for line in md.lines() {
        let trimmed = line.trim_start();
        if let Some((is_eq, lines)) = &mut fence {
            if trimmed.starts_with("```") {
                if *is_eq {
                    let eq: Vec<EqLine> = lines
                        .iter()
                        .filter(|l| !l.trim().is_empty())
                        .map(|l| eq_line(l))
                        .collect();
                    let page = Some(links.equations_page).filter(|p| !p.is_empty());
                    h.push_str(&equation_html(&eq, page));
                } else {
                    let _ = writeln!(
                        h,
                        "<pre><code>{}</code></pre>",
                        escape_html(&lines.join("\n"))
                    );
                }
                fence = None;
            } else {
                lines.push(line);
            }
            continue;
        }
        if let Some(info) = trimmed.strip_prefix("```") {
            close(&mut block, &mut para, &mut item, &mut h);
            fence = Some((info.trim() == "eq", Vec::new()));
            continue;
        }
        let level = line.chars().take_while(|&c| c == '#').count();
        if (1..=6).contains(&level) && line[level..].starts_with(' ') {
            close(&mut block, &mut para, &mut item, &mut h);
            let text = line[level..].trim();
            let n = (level + shift).min(6);
            let _ = writeln!(
                h,
                "<h{n} id=\"{}\">{}</h{n}>",
                slug(text),
                inline(text, links)
            );
            continue;
        }
        if line.trim().is_empty() {
            close(&mut block, &mut para, &mut item, &mut h);
            continue;
        }
        if let Some(text) = line.strip_prefix("- ") {
            if block != Block::List {
                close(&mut block, &mut para, &mut item, &mut h);
                h.push_str("<ul>\n");
                block = Block::List;
            }
            flush_item(&mut item, &mut h);
            item.push(text.trim().to_string());
            continue;
        }
        match block {
            Block::List if line.starts_with("  ") => item.push(line.trim().to_string()),
            Block::Para => para.push(line.trim().to_string()),
            _ => {
                close(&mut block, &mut para, &mut item, &mut h);
                block = Block::Para;
                para.push(line.trim().to_string());
            }
        }
    }
    close(&mut block, &mut para, &mut item, &mut h);
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD: &str = "# Title\n\nSome **bold** and `a*b` and *it* [M1].\n\n```eq\n[M1]  x' = v\n      v' = a\n[M2]  y = 2\n```\n\n- one\n  more\n- two [x](../a.md)\n";

    #[test]
    fn renders_the_subset() {
        let labels = labelled_equations(MD);
        assert_eq!(labels.keys().collect::<Vec<_>>(), ["M1", "M2"]);
        assert_eq!(labels["M1"].len(), 2, "the continuation line belongs to M1");
        let links = Links {
            equations_page: "",
            labels: &labels,
        };
        let h = to_html(MD, &links, 0);
        assert!(h.contains("<h1 id=\"title\">Title</h1>"), "{h}");
        assert!(
            h.contains("<strong>bold</strong>") && h.contains("<code>a*b</code>"),
            "{h}"
        );
        assert!(
            h.contains("<em>it</em>") && h.contains("<a href=\"#M1\">[M1]</a>"),
            "{h}"
        );
        assert!(
            h.contains("id=\"M1\"") && h.matches("<math").count() == 3,
            "{h}"
        );
        assert!(
            h.contains("<li>one more</li>") && h.contains("<li>two x</li>"),
            "{h}"
        );
        for raw in ["**", "`", "```", "../a.md"] {
            assert!(!h.contains(raw), "{raw} left in {h}");
        }
        // from another page, the labels link there and carry no anchors
        let other = Links {
            equations_page: "model.html",
            labels: &labels,
        };
        let h = inline("see [M2] and [M9]", &other);
        assert_eq!(h, "see <a href=\"model.html#M2\">[M2]</a> and [M9]");
    }
}
