//! `cvgspec new`: a fill-in specification with every clause of the catalog present and every blank
//! empty, each commented with its clause, its units and what to state there.

use crate::spec::layout::{LayoutNode, Slot, layout};
use crate::standard::{Blank, BlankKind, Clause, Required, catalog};

/// Supplies a blank's value as YAML text; `None` leaves it empty.
pub type Filler<'a> = dyn Fn(&Clause, &Blank) -> Option<String> + 'a;

/// What the writer chose on the command line.
#[derive(Clone, Debug, Default)]
pub struct Choices {
    /// Operating mode (`gyro.mode`).
    pub mode: Option<String>,
    /// Output type (`gyro.output`).
    pub output: Option<String>,
    /// Path of the JSON Schema for the editor comment.
    pub schema_path: String,
}

/// Writes the template. `fill` may supply values (a test fills every blank this way).
pub fn render(choices: &Choices, fill: &Filler) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "# yaml-language-server: $schema={}\n",
        choices.schema_path
    ));
    out.push_str(&format!(
        "# A CVG specification to {}, written by `cvgspec new`.\n",
        catalog().standard
    ));
    out.push_str("# Every clause is present and every blank empty. Fill the blanks, delete the clauses that\n");
    out.push_str("# you do not specify, or keep them with `applicable: false` and a `reason`.\n");
    out.push_str("# `cvgspec check FILE` checks a draft; `cvgspec check --release FILE` needs every blank filled\n");
    out.push_str("# that the standard asks for: a comment \"(release needs it: …)\" marks the others (one-of: at\n");
    out.push_str("# least one of the group; if-stated: only with the rest of its group; when: only where it holds).\n");
    let w = Writer { choices, fill };
    for (key, child) in &layout().children {
        w.node(&mut out, key, child, 0, false);
    }
    out
}

struct Writer<'a> {
    choices: &'a Choices,
    fill: &'a Filler<'a>,
}

/// Quotes text for YAML where a plain scalar would be misread.
fn yaml_text(s: &str) -> String {
    let plain = !s.is_empty()
        && !s.starts_with([
            '-', '?', ':', ',', '[', ']', '{', '}', '#', '&', '*', '!', '|', '>', '\'', '"', '%',
            '@', '`', ' ',
        ])
        && !s.contains(": ")
        && !s.contains(" #")
        && !s.ends_with(' ')
        && !matches!(s, "true" | "false" | "null" | "~");
    if plain {
        s.to_owned()
    } else {
        format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
    }
}

fn blank_comment(c: &Clause, b: &Blank) -> String {
    let kind = match b.kind {
        BlankKind::Value => "value",
        BlankKind::Range => "range low .. high",
        BlankKind::Tolerance => "nominal ± tolerance",
        BlankKind::Statistic => "statistic",
        BlankKind::UnitChoice => "unit",
        BlankKind::Choice => "one of",
        BlankKind::Text => "text",
        BlankKind::DrawingReference => "drawing / figure reference",
        BlankKind::ClauseReference => "clause reference",
    };
    let mut s = format!("{} {}: {kind}", c.id, b.name);
    if crate::spec::is_computed(c, b) {
        s.push_str(" (cvgspec fills it from the trace; leave empty)");
    }
    let list: Vec<&str> = b
        .units
        .iter()
        .chain(b.choices.iter())
        .map(String::as_str)
        .collect();
    if !list.is_empty() {
        s.push_str(&format!(
            " [{}{}]",
            list.join(", "),
            if b.open_unit { ", …" } else { "" }
        ));
    }
    if !b.tolerance_units.is_empty() {
        s.push_str(&format!(" ± [{}]", b.tolerance_units.join(", ")));
    }
    if b.required != Required::Always && !crate::spec::is_computed(c, b) {
        s.push_str(&format!(" (release needs it: {})", b.required));
    }
    if c.path.is_none() && !c.summary.is_empty() {
        s.push_str(&format!(" — {}", c.summary));
    }
    s
}

impl Writer<'_> {
    fn value_of(&self, c: &Clause, b: &Blank) -> Option<String> {
        if crate::spec::is_computed(c, b) {
            return None;
        }
        match b.path.as_str() {
            "gyro.mode" if self.choices.mode.is_some() => self.choices.mode.clone(),
            "gyro.output" if self.choices.output.is_some() => self.choices.output.clone(),
            _ => (self.fill)(c, b),
        }
    }

    /// Writes `key:` and what is below it. `item` marks the first key of a list item (`- key:`).
    fn node(&self, out: &mut String, key: &str, node: &LayoutNode, depth: usize, item: bool) {
        let indent = if item {
            format!("{}- ", "  ".repeat(depth.saturating_sub(1)))
        } else {
            "  ".repeat(depth)
        };
        match node.slot {
            Slot::Blank(c, b) => {
                let value = self.value_of(c, b).map(|v| format!(" {}", yaml_text(&v)));
                out.push_str(&format!(
                    "{indent}{key}:{}  # {}\n",
                    value.unwrap_or_default(),
                    blank_comment(c, b)
                ));
                return;
            }
            Slot::Clause(c) => {
                let summary = if c.summary.is_empty() {
                    String::new()
                } else {
                    format!(": {}", c.summary)
                };
                out.push_str(&format!(
                    "{indent}{key}:  # {} {}{summary}\n",
                    c.id, c.title
                ));
                if crate::spec::is_test_clause(c) && c.procedure.is_some() {
                    let class = if catalog().acceptance_tests.contains(&c.id) {
                        "acceptance"
                    } else {
                        "qualification"
                    };
                    out.push_str(&format!(
                        "{}classes: [{class}]  # 6.1 test classes\n",
                        "  ".repeat(depth + 1)
                    ));
                }
            }
            Slot::Structural => out.push_str(&format!("{indent}{key}:\n")),
        }
        if let Some(it) = &node.item {
            if let Slot::Blank(c, b) = it.slot {
                let value = self
                    .value_of(c, b)
                    .map(|v| yaml_text(&v))
                    .unwrap_or_default();
                out.push_str(&format!(
                    "{}- {value}  # {}\n",
                    "  ".repeat(depth + 1),
                    blank_comment(c, b)
                ));
                return;
            }
            let mut first = true;
            for (k, child) in &it.children {
                self.node(out, k, child, depth + 2, first);
                first = false;
            }
            return;
        }
        for (k, child) in &node.children {
            self.node(out, k, child, depth + 1, false);
        }
    }
}
