//! The shape of a specification document, derived from the catalog's YAML paths.
//!
//! The catalog gives every clause node and every blank a dot-separated path; a `0` segment marks a
//! list whose items all have the shape below it. This tree is what the loader walks, what the JSON
//! Schema describes and what `cvgspec new` writes, so all three agree by construction.

use std::sync::OnceLock;

use crate::standard::{Blank, Clause, Required, catalog};

/// Keys every clause node may carry besides its blanks.
pub const RESERVED_KEYS: [&str; 5] = ["applicable", "reason", "classes", "verifies", "remarks"];

/// Keys a test node (a 6.6 method) may carry besides the reserved ones: the writer's own procedure
/// for the test and whether it replaces the standard one.
pub const TEST_KEYS: [&str; 2] = ["procedure", "replaces_standard"];

/// Keys a node of optional blanks (see [`LayoutNode::is_optional_group`]) may carry besides them.
pub const GROUP_KEYS: [&str; 2] = ["applicable", "reason"];

/// The top-level key of the writer-added requirements and tests.
pub const ADDITIONAL_KEY: &str = "additional";

/// What a node of the layout is.
#[derive(Clone, Copy, Debug)]
pub enum Slot {
    /// Only holds other nodes (a section, a list, a list item).
    Structural,
    /// The node of a clause: present means the clause is included.
    Clause(&'static Clause),
    /// A blank to fill.
    Blank(&'static Clause, &'static Blank),
}

/// One node of the layout.
#[derive(Debug)]
pub struct LayoutNode {
    /// What the node is.
    pub slot: Slot,
    /// Named children, in catalog order.
    pub children: Vec<(String, LayoutNode)>,
    /// The shape of each item, when the node is a list.
    pub item: Option<Box<LayoutNode>>,
}

impl LayoutNode {
    fn new() -> LayoutNode {
        LayoutNode {
            slot: Slot::Structural,
            children: Vec::new(),
            item: None,
        }
    }

    /// The named child, if the layout has one.
    pub fn child(&self, key: &str) -> Option<&LayoutNode> {
        self.children.iter().find(|(k, _)| k == key).map(|(_, n)| n)
    }

    fn child_mut(&mut self, key: &str) -> &mut LayoutNode {
        let i = match self.children.iter().position(|(k, _)| k == key) {
            Some(i) => i,
            None => {
                self.children.push((key.to_owned(), LayoutNode::new()));
                self.children.len() - 1
            }
        };
        &mut self.children[i].1
    }

    fn descend(&mut self, path: &str) -> &mut LayoutNode {
        let mut node = self;
        for seg in path.split('.') {
            node = if seg == "0" {
                node.item.get_or_insert_with(|| Box::new(LayoutNode::new()))
            } else {
                node.child_mut(seg)
            };
        }
        node
    }

    /// The clause whose node this is, if any.
    pub fn clause(&self) -> Option<&'static Clause> {
        match self.slot {
            Slot::Clause(c) => Some(c),
            _ => None,
        }
    }

    /// Whether this structural node groups blanks the writer may leave out as a whole: every blank
    /// below it is `if-stated` and belongs to a clause with a node of its own (the trend of 5.3.3.1.1
    /// a)). Such a node may be absent, or carry `applicable: false` (and a `reason`) like a clause.
    pub fn is_optional_group(&self) -> bool {
        fn blanks_if_stated(n: &LayoutNode, found: &mut bool) -> bool {
            let own = match n.slot {
                Slot::Clause(_) => false,
                Slot::Blank(c, b) => {
                    *found = true;
                    b.required == Required::IfStated && c.path.is_some()
                }
                Slot::Structural => true,
            };
            own && n.item.is_none() && n.children.iter().all(|(_, c)| blanks_if_stated(c, found))
        }
        let mut found = false;
        matches!(self.slot, Slot::Structural) && blanks_if_stated(self, &mut found) && found
    }

    /// Whether a clause node lies at or below this node.
    pub fn holds_clause(&self) -> bool {
        matches!(self.slot, Slot::Clause(_))
            || self.children.iter().any(|(_, n)| n.holds_clause())
            || self.item.as_ref().is_some_and(|n| n.holds_clause())
    }
}

/// The layout of the whole document.
pub fn layout() -> &'static LayoutNode {
    static LAYOUT: OnceLock<LayoutNode> = OnceLock::new();
    LAYOUT.get_or_init(build)
}

fn build() -> LayoutNode {
    let mut root = LayoutNode::new();
    let cat = catalog();
    // Clause by clause in the standard's order, so that the layout (and the schema and template
    // made from it) follows the standard's numbering.
    for clause in &cat.clauses {
        if let Some(path) = &clause.path {
            let node = root.descend(path);
            if matches!(node.slot, Slot::Structural) {
                node.slot = Slot::Clause(clause);
            }
        }
        for blank in &clause.blanks {
            root.descend(&blank.path).slot = Slot::Blank(clause, blank);
        }
    }
    root
}

/// The clause that owns a concrete path (list indices allowed): the deepest clause node on the way.
pub fn clause_at(path: &str) -> Option<&'static Clause> {
    let mut node = layout();
    let mut found = None;
    for seg in path.split('.') {
        node = if seg.bytes().all(|b| b.is_ascii_digit()) {
            node.item.as_deref()?
        } else {
            node.child(seg)?
        };
        if let Some(c) = node.clause() {
            found = Some(c);
        }
    }
    found
}
