//! Clauses 11 and 12 as procedures a technician can run: the setup (equipment, mounting, the
//! standard test conditions of 11.1), the numbered steps, the data to record and the reduction of
//! the results of each clause, from `procedures.yaml`, with every blank filled in place by its
//! typeset value, every "clause ___" by the clause it names (`references`), list blanks as tables
//! and the equations 12.9.4.1, 12.11.4.1.2 and 12.12.4.1 give. The acceptance sentence of a
//! results clause stays with `sections` (the judged-requirement sentence).

use std::collections::BTreeMap;

use super::equation;
use super::model::{self, Block, Inline, Row, Table};
use super::references;
use super::sections::{Stated, capital, merge};
use super::test_procedure::serving_test;
use crate::spec::Spec;
use crate::standard::procedures::{
    ClauseText, ResultsEquation, Step, TextPart, list_segment, names,
};
use crate::standard::{Blank, Clause, catalog};

/// Whether `procedures.yaml` gives the clause's procedure text (the clause then prints it instead
/// of its list of values).
pub fn has_text(id: &str) -> bool {
    catalog().procedures.clauses.contains_key(id)
}

/// The procedure blocks of a clause; None when `procedures.yaml` has no entry for it. A clause whose
/// blanks repeat under several test methods (the 12.17 outline) prints once per included method.
pub fn blocks(stated: &Stated<'_>, c: &Clause) -> Option<Vec<Block>> {
    let entry = catalog().procedures.clauses.get(&c.id)?;
    let spec = stated.spec();
    let mut serving: Vec<&'static Clause> = Vec::new();
    for b in &c.blanks {
        if let Some(t) = serving_test(c, b)
            && spec.includes(&t.id)
            && !serving.iter().any(|s| s.id == t.id)
        {
            serving.push(t);
        }
    }
    if serving.is_empty() {
        return Some(match replaced_by(spec, &c.id, None) {
            Some(t) => vec![replaced(t)],
            None => entry_blocks(stated, c, entry, None),
        });
    }
    let mut out = Vec::new();
    for t in serving {
        out.push(Block::paragraph(vec![
            Inline::text("For "),
            Inline::Ref(model::clause_ref(&t.id)),
            Inline::text(format!(" {}:", t.title)),
        ]));
        match replaced_by(spec, &c.id, Some(t)) {
            Some(by) => out.push(replaced(by)),
            None => out.extend(entry_blocks(stated, c, entry, Some(t))),
        }
    }
    Some(out)
}

/// The test whose writer's procedure replaces the standard one for clause `id`: a test node with
/// `replaces_standard: true` whose clause-12 procedure is `id` or encloses it (for a clause of the
/// 12.17 outline, only the method it is printed for).
fn replaced_by(spec: &Spec, id: &str, serving: Option<&Clause>) -> Option<&'static Clause> {
    spec.clauses
        .values()
        .filter(|n| n.replaces_standard && n.procedure.is_some())
        .filter(|n| serving.is_none_or(|s| s.id == n.clause.id))
        .filter(|n| {
            n.clause
                .procedure
                .as_deref()
                .is_some_and(|p| id == p || id.starts_with(&format!("{p}.")))
        })
        .map(|n| n.clause)
        .next()
}

fn replaced(t: &Clause) -> Block {
    Block::paragraph(vec![
        Inline::text("The writer's own procedure for "),
        Inline::Ref(model::clause_ref(&t.id)),
        Inline::text(format!(
            " {} replaces the standard steps here (see its procedure clause).",
            t.title
        )),
    ])
}

/// The writer's own procedures for the tests that clause `id` carries out, each with whether it
/// runs beside the standard one or replaces it.
pub fn writer_procedures(stated: &Stated<'_>, id: &str) -> Vec<Block> {
    let mut out = Vec::new();
    for t in catalog().tests_of(id) {
        let Some(node) = stated.spec().clauses.get(&t.id) else {
            continue;
        };
        let Some(text) = node.procedure.as_deref().filter(|p| !p.trim().is_empty()) else {
            continue;
        };
        let how = if node.replaces_standard {
            " (replaces the standard procedure of this clause):"
        } else {
            " (run beside the standard procedure of this clause):"
        };
        out.push(Block::paragraph(vec![
            Inline::Strong(vec![Inline::text("Writer's procedure for ")]),
            Inline::Ref(model::clause_ref(&t.id)),
            Inline::text(format!(" {}{how}", t.title)),
        ]));
        out.push(Block::Writer {
            field: "procedure".to_owned(),
            blocks: super::writer_text::blocks(text),
        });
    }
    out
}

fn label(s: &str) -> Block {
    Block::paragraph(vec![Inline::Strong(vec![Inline::text(s)])])
}

fn bullets(items: Vec<Vec<Block>>, ordered: bool) -> Block {
    Block::List { ordered, items }
}

fn entry_blocks(
    stated: &Stated<'_>,
    c: &Clause,
    entry: &ClauseText,
    serving: Option<&Clause>,
) -> Vec<Block> {
    let shared = &catalog().procedures;
    let fill = |t: &[TextPart]| fill(stated, &c.id, t, serving);
    let mut out: Vec<Block> = entry
        .text
        .iter()
        .map(|t| Block::paragraph(fill(t)))
        .collect();
    if !entry.equipment.is_empty() {
        out.push(Block::paragraph(fill(&shared.equipment_lead)));
        out.push(bullets(
            entry
                .equipment
                .iter()
                .map(|t| vec![Block::paragraph(fill(t))])
                .collect(),
            false,
        ));
    }
    let mut setup: Vec<Vec<Block>> = entry
        .setup
        .iter()
        .map(|t| vec![Block::paragraph(fill(t))])
        .collect();
    if entry.conditions {
        setup.push(vec![Block::paragraph(fill(&shared.conditions))]);
    }
    if !setup.is_empty() {
        out.push(label("Setup"));
        out.push(bullets(setup, false));
    }
    if !entry.steps.is_empty() {
        out.push(label("Steps"));
        out.push(steps(stated, c, &entry.steps, serving));
    }
    if !entry.record.is_empty() {
        out.push(label("Data to record"));
        out.push(bullets(
            entry
                .record
                .iter()
                .map(|t| vec![Block::paragraph(fill(t))])
                .collect(),
            false,
        ));
    }
    if !entry.compute.is_empty() {
        out.push(label("Computation of the results"));
        out.push(steps(stated, c, &entry.compute, serving));
    }
    if let Some(which) = entry.equation {
        out.extend(equation::results(which).into_iter().map(Block::Equation));
        out.push(Block::words(symbols(which)));
    }
    out
}

/// What the symbols of a results equation stand for.
fn symbols(which: ResultsEquation) -> &'static str {
    match which {
        ResultsEquation::LeastSquares => {
            "Here Ωi is the input rate of measurement i, Oi its output less the zero-rate output, n the number of measurements, S the scale factor (the slope), b the intercept and εi the residual of measurement i, which 12.9.4.2.1 judges."
        }
        ResultsEquation::AllanVariance => {
            "Here θk is the angle the rate output integrates to through sample k, T0 the sample interval (1/T0 the sample rate), M the number of samples (MT0 the record length), n = 1, 2, … below (M − 1)/2 the samples per cluster and τ the cluster time; R is the rate ramp, K the rate random walk, B the bias instability, N the angle random walk and Q the quantization noise."
        }
        ResultsEquation::Misalignment => {
            "Here Ωpos and Ωneg are the gyro outputs at positive and negative table rate, S the scale factor of 12.9.4.1 (output per unit input rate), θ̇ the table rate, δ1 the misalignment in the first orientation, δ2 that with the gyro turned 90° and α the misalignment of the IA to the IRA."
        }
    }
}

fn steps(stated: &Stated<'_>, c: &Clause, list: &[Step], serving: Option<&Clause>) -> Block {
    let items = list
        .iter()
        .map(|s| {
            let mut blocks = vec![Block::paragraph(fill(stated, &c.id, &s.text, serving))];
            match s.table.as_deref().map(|k| (k, k.split_once(':'))) {
                Some((_, Some((id, key)))) => blocks.extend(span_table(stated, id, key, &s.record)),
                Some((key, None)) => blocks.push(table(stated, c, key, &s.record, serving)),
                None => {}
            }
            blocks
        })
        .collect();
    bullets(items, true)
}

/// Whether a blank serves the method the text is printed for (a blank with one copy serves all).
fn serves(clause: &Clause, b: &Blank, serving: Option<&Clause>) -> bool {
    match (serving, serving_test(clause, b)) {
        (Some(t), Some(s)) => s.id == t.id,
        _ => true,
    }
}

/// The list `key` of the clause as a table: a numbered row per item, a column per blank of the
/// item, then the `record` columns left empty for the readings.
fn table(
    stated: &Stated<'_>,
    c: &Clause,
    key: &str,
    record: &[String],
    serving: Option<&Clause>,
) -> Block {
    let cols: Vec<(&Blank, usize)> = c
        .blanks
        .iter()
        .filter(|b| serves(c, b, serving))
        .filter_map(|b| list_segment(&b.path, key).map(|i| (b, i)))
        .collect();
    let mut rows: BTreeMap<usize, Vec<Option<Inline>>> = BTreeMap::new();
    let mut put = |blank: &Blank, path: &str, value: Inline| {
        if let Some(col) = cols.iter().position(|(b, _)| std::ptr::eq(*b, blank))
            && let Some(item) = path
                .split('.')
                .nth(cols[col].1)
                .and_then(|s| s.parse::<usize>().ok())
        {
            rows.entry(item).or_insert_with(|| vec![None; cols.len()])[col] = Some(value);
        }
    };
    for f in stated.filled(&c.id) {
        put(f.blank, &f.path, Inline::value(f.blank, &f.value));
    }
    for e in stated.empty(&c.id) {
        if cols.iter().any(|(b, _)| std::ptr::eq(*b, e.blank)) {
            put(
                e.blank,
                &e.path,
                Inline::Placeholder(stated.placeholder_text(e.blank, c)),
            );
        }
    }
    let mut header = vec!["No.".to_owned()];
    header.extend(cols.iter().map(|(b, _)| capital(&b.name)));
    header.extend(record.iter().cloned());
    let rows = rows
        .into_values()
        .enumerate()
        .map(|(n, cells)| {
            let mut out = vec![vec![Inline::text((n + 1).to_string())]];
            out.extend(cells.into_iter().map(|v| match v {
                Some(v) => vec![v],
                None => vec![Inline::text("(not stated)")],
            }));
            out.extend(record.iter().map(|_| Vec::new()));
            Row {
                anchor: None,
                cells: out,
            }
        })
        .collect();
    Block::Table(Table { header, rows })
}

/// The span of a range blank of clause `id` as a table of test points, one row per value of the
/// 1-2-5 series inside it with both ends, and the `record` columns left empty; nothing when the
/// range is not stated or does not lie above zero (the frequencies of X.12.15.frequencies).
fn span_table(stated: &Stated<'_>, id: &str, key: &str, record: &[String]) -> Option<Block> {
    let range = stated.filled(id).iter().find_map(|f| match &f.value {
        crate::spec::BlankValue::Range(r) if names(&f.blank.path, key) => Some(r),
        _ => None,
    })?;
    let (low, high) = (range.low.number.value, range.high.number.value);
    if !(low > 0.0 && high > low && range.low.unit == range.high.unit) {
        return None;
    }
    let unit = range.high.unit.unicode();
    let mut points = vec![super::typeset::quantity(&range.low)];
    let mut decade = low.log10().floor() as i32;
    while 10f64.powi(decade) <= high {
        for m in [1.0, 2.0, 5.0] {
            let v = m * 10f64.powi(decade);
            if v > low * (1.0 + 1e-9) && v < high * (1.0 - 1e-9) {
                let digits = usize::try_from(-decade).unwrap_or(0);
                points.push(format!("{v:.digits$} {unit}"));
            }
        }
        decade += 1;
    }
    points.push(super::typeset::quantity(&range.high));
    let mut header = vec!["No.".to_owned(), "Test point".to_owned()];
    header.extend(record.iter().cloned());
    let rows = points
        .into_iter()
        .enumerate()
        .map(|(n, v)| {
            let mut cells = vec![
                vec![Inline::text((n + 1).to_string())],
                vec![Inline::Value(v)],
            ];
            cells.extend(record.iter().map(|_| Vec::new()));
            Row {
                anchor: None,
                cells,
            }
        })
        .collect();
    Some(Block::Table(Table { header, rows }))
}

/// A text with its values in place; an optional part none of whose values is stated is left out,
/// a value that is not stated elsewhere reads "(not stated)".
fn fill(
    stated: &Stated<'_>,
    home: &str,
    text: &[TextPart],
    serving: Option<&Clause>,
) -> Vec<Inline> {
    let mut out: Vec<Inline> = Vec::new();
    for part in text {
        match part {
            TextPart::Words(w) => words(&mut out, w),
            TextPart::Value { clause, key } => match value(stated, home, clause, key, serving) {
                Some(v) => out.extend(v),
                None => out.push(Inline::text("(not stated)")),
            },
            TextPart::Optional(group) => {
                let parts: Vec<Result<&str, Option<Vec<Inline>>>> = group
                    .iter()
                    .map(|p| match p {
                        TextPart::Words(w) => Ok(w.as_str()),
                        TextPart::Value { clause, key } => {
                            Err(value(stated, home, clause, key, serving))
                        }
                        TextPart::Optional(_) => Ok(""),
                    })
                    .collect();
                if parts.iter().any(|p| matches!(p, Err(Some(_)))) {
                    for p in parts {
                        match p {
                            Ok(w) => words(&mut out, w),
                            Err(Some(v)) => out.extend(v),
                            Err(None) => out.push(Inline::text("(not stated)")),
                        }
                    }
                }
            }
        }
    }
    merge(out)
}

/// Appends words; a full stop that ends a written value is not doubled by the text's own, nor
/// kept before the text's closing bracket or comma.
fn words(out: &mut Vec<Inline>, w: &str) {
    let mut w = w;
    if let Some(Inline::Written(v)) = out.last_mut()
        && v.trim_end().ends_with('.')
    {
        if let Some(rest) = w.strip_prefix('.') {
            w = rest;
        } else if w.starts_with([')', ',', ';', ':']) {
            let kept = v.trim_end().trim_end_matches('.').len();
            v.truncate(kept);
        }
    }
    if !w.is_empty() {
        out.push(Inline::text(w));
    }
}

/// The value of the blanks of `clause` named `key`: typeset, every item of a list joined, a
/// clause reference as the clause it names; None when nothing is stated. An empty blank shows its
/// placeholder only in its own clause (`home`): a shared text such as the 11.1 conditions, printed
/// in every setup, leaves it out instead of repeating it.
fn value(
    stated: &Stated<'_>,
    home: &str,
    clause: &str,
    key: &str,
    serving: Option<&Clause>,
) -> Option<Vec<Inline>> {
    let c = catalog().clause(clause)?;
    let blanks: Vec<&Blank> = c
        .blanks
        .iter()
        .filter(|b| names(&b.path, key) && serves(c, b, serving))
        .collect();
    if let Some(reference) = blanks.iter().find_map(|b| b.refers.as_ref()) {
        let owner = blanks.first().and_then(|b| serving_test(c, b));
        let resolved = references::resolve(stated.spec(), reference, owner);
        return Some(references::targets(&resolved));
    }
    let mut items: Vec<Inline> = Vec::new();
    for f in stated.filled(clause) {
        if blanks.iter().any(|b| std::ptr::eq(*b, f.blank)) {
            items.push(Inline::value(f.blank, &f.value));
        }
    }
    for e in stated.empty(clause).iter().filter(|_| clause == home) {
        if blanks.iter().any(|b| std::ptr::eq(*b, e.blank)) {
            items.push(Inline::Placeholder(stated.placeholder_text(e.blank, c)));
        }
    }
    (!items.is_empty()).then(|| references::list(items.into_iter()))
}
