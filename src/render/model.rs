//! The document model: one format-neutral tree per document (the specification, the test
//! procedure, the compliance matrix). The builders (`specification`, `test_procedure`,
//! `compliance`) decide every word once; the printers (`markdown`, `html`, `csv`) only lay the
//! tree out in their format and never derive content of their own.

use serde::Serialize;

/// Which of the three documents a tree is; a cross-reference names the document its target is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    /// Part I: clauses 3 to 8.
    Specification,
    /// Part II: clauses 9 to 12.
    TestProcedure,
    /// Annex C: the compliance matrix.
    ComplianceMatrix,
}

impl Kind {
    /// The file stem of the document ("specification", "test-procedure", "compliance-matrix").
    pub fn stem(self) -> &'static str {
        match self {
            Kind::Specification => "specification",
            Kind::TestProcedure => "test-procedure",
            Kind::ComplianceMatrix => "compliance-matrix",
        }
    }

    /// The document a clause of the catalog is printed in: clauses 9 to 12 in the test
    /// procedure, everything else (3 to 8, writer-added requirements) in the specification.
    pub fn of_clause(id: &str) -> Kind {
        let head = id.split('.').next().unwrap_or("");
        match head.parse::<u32>() {
            Ok(9..=12) => Kind::TestProcedure,
            _ => Kind::Specification,
        }
    }
}

/// One document.
#[derive(Clone, Debug, Serialize)]
pub struct Document {
    /// Which document this is.
    pub kind: Kind,
    /// The title printed first ("… : test procedure").
    pub title: String,
    /// Identification, revisions, approvals and markings.
    pub control: Control,
    /// True for a `--draft` render: every page is marked DRAFT.
    pub draft: bool,
    /// True when the body is wide (the matrix): printed on landscape pages.
    pub landscape: bool,
    /// The clauses, in document order; each holds its subclauses.
    pub clauses: Vec<Clause>,
}

/// The document-control block: what identifies the document and what every page carries.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Control {
    /// Label and value rows of the identification table (number, revision, date, format, …).
    pub identification: Vec<(String, String)>,
    /// The specification number (clause 9).
    pub number: String,
    /// The latest revision letter.
    pub revision: String,
    /// The issue date of that revision.
    pub date: String,
    /// The revision record, oldest first.
    pub revisions: Vec<Revision>,
    /// Approval roles with their names; signatures are left to be signed.
    pub approvals: Vec<Approval>,
    /// Markings printed on every page (distribution, export control, proprietary notice).
    pub markings: Vec<String>,
}

/// One entry of the revision record.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Revision {
    /// The revision letter.
    pub letter: String,
    /// Its date.
    pub date: String,
    /// What changed.
    pub description: String,
    /// Who approved it.
    pub approved_by: String,
}

/// One approval of the document.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Approval {
    /// The role ("Prepared", "Approved, quality assurance").
    pub role: String,
    /// The person.
    pub name: String,
}

/// A clause of a document with its content and subclauses.
#[derive(Clone, Debug, Serialize)]
pub struct Clause {
    /// The catalog id ("5.3.3.1.2.a") or the writer's id.
    pub id: String,
    /// The number as printed ("5.3.3.1.2 a)").
    pub number: String,
    /// The title.
    pub title: String,
    /// The anchor a link to the clause uses ("clause-5-3-3-1-2-a").
    pub anchor: String,
    /// False when the clause (or an enclosing one) does not apply.
    pub applicable: bool,
    /// The content, in reading order.
    pub blocks: Vec<Block>,
    /// The subclauses.
    pub children: Vec<Clause>,
}

/// A block of content.
#[derive(Clone, Debug, Serialize)]
#[serde(tag = "block", rename_all = "kebab-case")]
pub enum Block {
    /// A paragraph.
    Paragraph {
        /// Its inline content.
        inlines: Vec<Inline>,
    },
    /// A bulleted or numbered list.
    List {
        /// Numbered when true.
        ordered: bool,
        /// Each item's blocks.
        items: Vec<Vec<Block>>,
    },
    /// A table.
    Table(Table),
    /// An equation with its symbols explained.
    Equation(Equation),
    /// Text the writer wrote, kept as the writer structured it.
    Writer {
        /// Where it came from ("remarks", "reason", "statement", "procedure").
        field: String,
        /// Its blocks.
        blocks: Vec<Block>,
    },
    /// The statement that the clause does not apply, with the writer's reason.
    NotApplicable {
        /// The reason's blocks (empty when none was given).
        reason: Vec<Block>,
    },
}

/// Inline content.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "inline", content = "content", rename_all = "kebab-case")]
pub enum Inline {
    /// Plain words.
    Text(String),
    /// A filled value, typeset.
    Value(String),
    /// A filled value the writer typed as free text (a text or drawing-reference blank), kept as
    /// written.
    Written(String),
    /// A visible placeholder for an empty blank of a draft.
    Placeholder(String),
    /// A reference to a clause.
    Ref(Ref),
    /// Emphasis.
    Emphasis(Vec<Inline>),
    /// Strong emphasis.
    Strong(Vec<Inline>),
    /// Code or a literal the writer marked.
    Code(String),
}

/// A reference to a clause of one of the three documents.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Ref {
    /// The document the target is printed in.
    pub document: Kind,
    /// The anchor of the target.
    pub anchor: String,
    /// The text shown ("5.3.3.1.2 a)").
    pub text: String,
}

/// A table: a header row and body rows of cells.
#[derive(Clone, Debug, Serialize)]
pub struct Table {
    /// The column headings.
    pub header: Vec<String>,
    /// The body rows; each cell is inline content.
    pub rows: Vec<Row>,
}

/// A body row of a table.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The anchor of the row, where links point at it (the matrix rows).
    pub anchor: Option<String>,
    /// The cells.
    pub cells: Vec<Vec<Inline>>,
}

/// An equation: its typeset form in MathML presentation markup for HTML and a linear text form
/// for Markdown, with the symbols it uses.
#[derive(Clone, Debug, Serialize)]
pub struct Equation {
    /// The equation in linear text ("Vo = [I + D]·[1 + 10⁻⁶·εK]⁻¹·S0⁻¹").
    pub text: String,
    /// The same as MathML presentation markup (the `<math>` element's content).
    pub mathml: String,
}

impl Inline {
    /// Plain words.
    pub fn text(s: impl Into<String>) -> Inline {
        Inline::Text(s.into())
    }

    /// A filled blank's value: typeset, or as written where the blank is free text.
    pub fn value(blank: &crate::standard::Blank, v: &crate::spec::BlankValue) -> Inline {
        use crate::standard::BlankKind;
        match blank.kind {
            BlankKind::Text | BlankKind::DrawingReference => {
                Inline::Written(super::typeset::value(blank, v))
            }
            _ => Inline::Value(super::typeset::value(blank, v)),
        }
    }
}

impl Block {
    /// A paragraph of inline content.
    pub fn paragraph(inlines: Vec<Inline>) -> Block {
        Block::Paragraph { inlines }
    }

    /// A paragraph of plain words.
    pub fn words(s: impl Into<String>) -> Block {
        Block::Paragraph {
            inlines: vec![Inline::text(s)],
        }
    }
}

/// The anchor of a clause id: "clause-" and the id with dots as dashes ("5.3.3.1.2.a" →
/// "clause-5-3-3-1-2-a"); a writer-added id keeps its own characters where they are safe in a URL
/// fragment.
pub fn anchor(id: &str) -> String {
    let mut out = String::with_capacity(id.len() + 7);
    out.push_str("clause-");
    out.extend(id.chars().map(|c| {
        if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
            c.to_ascii_lowercase()
        } else {
            '-'
        }
    }));
    out
}

/// The clause number as printed: a lettered item's letter follows its clause ("5.3.3.1.2 a)").
pub fn number(id: &str) -> String {
    match id.rsplit_once('.') {
        Some((head, letter))
            if letter.len() == 1
                && letter.as_bytes()[0].is_ascii_lowercase()
                && head.starts_with(|c: char| c.is_ascii_digit()) =>
        {
            format!("{head} {letter})")
        }
        _ => id.to_owned(),
    }
}

/// A reference to a catalog clause or writer-added item, in the document that prints it.
pub fn clause_ref(id: &str) -> Ref {
    Ref {
        document: Kind::of_clause(id),
        anchor: anchor(id),
        text: number(id),
    }
}

/// Calls `f` on every clause of the tree, parents before children.
pub fn walk<'a>(clauses: &'a [Clause], f: &mut impl FnMut(&'a Clause)) {
    for c in clauses {
        f(c);
        walk(&c.children, f);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn anchors_and_numbers_come_from_the_id() {
        assert_eq!(anchor("5.3.3.1.2.a"), "clause-5-3-3-1-2-a");
        assert_eq!(number("5.3.3.1.2.a"), "5.3.3.1.2 a)");
        assert_eq!(number("12.9.4.1"), "12.9.4.1");
        assert_eq!(number("X.5.1.mode"), "X.5.1.mode");
        assert_eq!(anchor("REQ-7.b"), "clause-req-7-b");
    }

    #[test]
    fn clauses_nine_to_twelve_are_in_the_test_procedure() {
        assert_eq!(Kind::of_clause("12.9.4.1"), Kind::TestProcedure);
        assert_eq!(Kind::of_clause("11.1.2.2"), Kind::TestProcedure);
        assert_eq!(Kind::of_clause("5.3.1"), Kind::Specification);
        assert_eq!(Kind::of_clause("REQ-1"), Kind::Specification);
    }
}
