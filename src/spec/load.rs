//! Reading a specification's bytes into a located YAML tree, within explicit budgets.
//!
//! serde-saphyr is the parser because its values keep their source positions through
//! deserialization (serde_yaml, besides being unmaintained, loses them), and because it counts
//! budgets (depth, nodes, aliases) while it parses, so a hostile file is refused by counting, not by
//! a timer.

use serde_saphyr::{Budget, DuplicateKeyPolicy, Options};

use super::node::{Node, Value, location_of};
use crate::diagnostic::{Diagnostic, Location};

/// The limits the loader enforces. Each is a count, so the same file is always accepted or refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest file accepted, in bytes.
    pub max_bytes: usize,
    /// Deepest nesting of mappings and lists.
    pub max_depth: usize,
    /// Most YAML nodes in one document (alias expansions included).
    pub max_nodes: usize,
    /// Most alias references (`*name`).
    pub max_aliases: usize,
}

impl Default for Limits {
    /// Generous for any real specification (the largest example is a few hundred lines) and far
    /// below what could exhaust this machine.
    fn default() -> Limits {
        Limits {
            max_bytes: 4 * 1024 * 1024,
            max_depth: 64,
            max_nodes: 200_000,
            max_aliases: 1_000,
        }
    }
}

impl Limits {
    /// The budgets for files up to `max_bytes` (`--max-bytes`): the size and scalar-text budgets
    /// become `max_bytes`, and the node budget grows with them in the default's proportion (one node
    /// per 20.97 bytes, 200,000 nodes per 4 MiB; never below the default), so a larger file of the
    /// same shape fits while memory stays bounded by the size the user accepted. Depth and alias
    /// budgets do not depend on size and stay.
    pub fn with_max_bytes(max_bytes: usize) -> Limits {
        let default = Limits::default();
        let scaled = (max_bytes as u128 * default.max_nodes as u128 / default.max_bytes as u128)
            .min(usize::MAX as u128) as usize;
        Limits {
            max_bytes,
            max_nodes: scaled.max(default.max_nodes),
            ..default
        }
    }
}

/// Decodes and parses a file's bytes. Returns the root node, or the diagnostics that prevented it.
pub fn parse(bytes: &[u8], limits: Limits) -> Result<(String, Node), Box<Diagnostic>> {
    if bytes.len() > limits.max_bytes {
        return Err(Box::new(Diagnostic::error(
            "yaml/too-large",
            format!(
                "the file has {} bytes; the loader accepts at most {} bytes (a specification is far smaller; --max-bytes raises the limit)",
                bytes.len(),
                limits.max_bytes
            ),
        )
        .at_location(Location {
            line: 1,
            column: 1,
            byte_start: 0,
            byte_len: 1,
        })));
    }
    if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
        return Err(Box::new(
            Diagnostic::error(
                "yaml/not-utf8",
                "the file is UTF-16 (it starts with a UTF-16 byte-order mark); save it as UTF-8",
            )
            .at_location(start()),
        ));
    }
    let text = match std::str::from_utf8(bytes) {
        Ok(t) => t.to_owned(),
        Err(e) => {
            let good = &bytes[..e.valid_up_to()];
            let good = std::str::from_utf8(good).unwrap_or_default();
            let line = good.matches('\n').count() + 1;
            let column = good.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            return Err(Box::new(Diagnostic::error(
                "yaml/not-utf8",
                format!(
                    "the file is not valid UTF-8 (byte {} cannot start or continue a character)",
                    e.valid_up_to()
                ),
            )
            .at_location(Location {
                line,
                column,
                byte_start: e.valid_up_to(),
                byte_len: 1,
            })));
        }
    };
    let node = parse_text(&text, limits)?;
    Ok((text, node))
}

fn start() -> Location {
    Location {
        line: 1,
        column: 1,
        byte_start: 0,
        byte_len: 1,
    }
}

fn options(limits: Limits) -> Options {
    let mut budget = Budget::default();
    budget.max_depth = limits.max_depth;
    budget.max_nodes = limits.max_nodes;
    budget.max_aliases = limits.max_aliases;
    budget.max_anchors = limits.max_aliases;
    budget.max_documents = 1;
    budget.max_total_scalar_bytes = limits.max_bytes;
    let mut options = Options::default();
    options.budget = Some(budget);
    options.duplicate_keys = DuplicateKeyPolicy::Error;
    options.strict_booleans = true;
    // Alias expansion is bounded by the default node budget whatever --max-bytes allows: a larger
    // file needs more nodes written out, never more replayed.
    options.alias_limits.max_total_replayed_events = Limits::default().max_nodes;
    options
}

fn parse_text(text: &str, limits: Limits) -> Result<Node, Box<Diagnostic>> {
    if text.trim().is_empty() || only_comments(text) {
        return Err(Box::new(Diagnostic::error(
            "yaml/empty-document",
            "the file holds no YAML document; a specification is a mapping with sections such as `document` and `requirements`",
        )
        .at_location(start())));
    }
    let mut node: Node = serde_saphyr::from_str_with_options(text, options(limits))
        .map_err(|e| yaml_error(&e, limits))?;
    restore_number_text(&mut node, text);
    Ok(node)
}

fn only_comments(text: &str) -> bool {
    text.lines().all(|l| {
        let l = l.trim();
        l.is_empty() || l.starts_with('#') || l == "---" || l == "..."
    })
}

/// Numbers keep the writer's digits: serde hands over an f64, the source keeps the text.
fn restore_number_text(node: &mut Node, text: &str) {
    match &mut node.value {
        Value::Number(_, t) => {
            let loc = node.location;
            if let Some(src) = text.get(loc.byte_start..loc.byte_start + loc.byte_len) {
                let src = src.trim();
                if !src.is_empty() && !src.contains(['\n', '#', '*', '&']) {
                    *t = src.to_owned();
                }
            }
        }
        Value::Seq(items) => items.iter_mut().for_each(|n| restore_number_text(n, text)),
        Value::Map(entries) => entries
            .iter_mut()
            .for_each(|(_, n)| restore_number_text(n, text)),
        _ => {}
    }
}

fn yaml_error(e: &serde_saphyr::Error, limits: Limits) -> Box<Diagnostic> {
    let location = e
        .location()
        .map(|l| location_of(&l))
        .filter(|l| l.line > 0)
        .unwrap_or_else(start);
    let budget = budget_message(e, limits);
    let message = first_line(&e.to_string());
    let code = match e {
        _ if budget.is_some() => "yaml/budget",
        serde_saphyr::Error::Budget { .. }
        | serde_saphyr::Error::AliasReplayLimitExceeded { .. }
        | serde_saphyr::Error::AliasExpansionLimitExceeded { .. }
        | serde_saphyr::Error::AliasReplayStackDepthExceeded { .. } => "yaml/budget",
        serde_saphyr::Error::DuplicateMappingKey { .. } => "yaml/duplicate-key",
        serde_saphyr::Error::MultipleDocuments { .. } => "yaml/multiple-documents",
        // Some errors arrive wrapped (with a snippet or a path); their text still names the cause.
        _ if message.contains("limit exceeded") || message.contains("budget") => "yaml/budget",
        _ if message.contains("duplicate mapping key") => "yaml/duplicate-key",
        // The parser refuses `.nan`, `.inf` and overflowing literals such as `1e400` itself.
        _ if message.contains("non-finite float") => "unit/not-finite",
        _ => "yaml/syntax",
    };
    Box::new(Diagnostic::error(code, budget.unwrap_or(message)).at_location(location))
}

/// A budget breach in words that name the limit: `--max-bytes` raises the size-bound ones (nodes,
/// scalar bytes); depth and aliases have no option.
fn budget_message(e: &serde_saphyr::Error, limits: Limits) -> Option<String> {
    use serde_saphyr::budget::BudgetBreach as B;
    let mut e = e;
    while let serde_saphyr::Error::WithSnippet { error, .. }
    | serde_saphyr::Error::AliasError { error, .. } = e
    {
        e = error;
    }
    const NO_OPTION: &str = "no option raises it";
    const RAISE: &str = "--max-bytes raises it";
    let (what, remedy) = match e {
        serde_saphyr::Error::Budget { breach, .. } => match breach {
            B::Depth { .. } => (
                format!("nesting deeper than {} levels", limits.max_depth),
                NO_OPTION,
            ),
            B::Nodes { .. } => (format!("more than {} YAML nodes", limits.max_nodes), RAISE),
            B::Aliases { .. } => (
                format!("more than {} aliases", limits.max_aliases),
                NO_OPTION,
            ),
            B::Anchors { .. } => (
                format!("more than {} anchors", limits.max_aliases),
                NO_OPTION,
            ),
            B::ScalarBytes { .. } => (
                format!("more than {} bytes of scalars", limits.max_bytes),
                RAISE,
            ),
            _ => return None,
        },
        serde_saphyr::Error::AliasReplayLimitExceeded { .. } => (
            format!(
                "aliases that expand to more than {} YAML nodes",
                Limits::default().max_nodes
            ),
            NO_OPTION,
        ),
        // The parser's own guard against deep flow collections, met before the depth budget.
        _ if e.to_string().contains("recursion limit exceeded") => (
            format!(
                "nesting deeper than the YAML parser allows (the loader allows {} levels)",
                limits.max_depth
            ),
            NO_OPTION,
        ),
        _ => return None,
    };
    Some(format!(
        "the document has {what}: over the loader's limit (a specification needs far less; {remedy})"
    ))
}

/// serde-saphyr's messages carry their own "error: line x column y:" prefix, a snippet and hints
/// about its options; our renderer prints the location, so keep only the cause.
fn first_line(s: &str) -> String {
    let mut line = s.lines().next().unwrap_or(s).trim();
    if let Some(rest) = line.strip_prefix("error: ") {
        line = rest;
    }
    if line.starts_with("line ")
        && let Some(i) = line.find(": ")
    {
        line = &line[i + 2..];
    }
    if let Some(i) = line.find(" at line ") {
        line = &line[..i];
    }
    if let Some(i) = line.find(", set DuplicateKeyPolicy") {
        line = &line[..i];
    }
    line.to_owned()
}

#[cfg(test)]
mod tests {
    use super::Limits;

    #[test]
    fn max_bytes_scales_the_node_budget_and_never_lowers_it() {
        // 8 MiB is twice the default 4 MiB: twice the default 200,000 nodes.
        let twice = Limits::with_max_bytes(8 * 1024 * 1024);
        assert_eq!(twice.max_bytes, 8_388_608);
        assert_eq!(twice.max_nodes, 400_000);
        assert_eq!((twice.max_depth, twice.max_aliases), (64, 1_000));
        let small = Limits::with_max_bytes(1_000);
        assert_eq!((small.max_bytes, small.max_nodes), (1_000, 200_000));
        assert_eq!(Limits::with_max_bytes(4 * 1024 * 1024), Limits::default());
    }
}
