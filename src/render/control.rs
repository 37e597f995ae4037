//! Document control: the identification of the documents (clause 9's blanks and the project's
//! `document.*` parameters), the revision record, the approvals and the markings every page
//! carries.

use super::model::{Approval, Control, Revision};
use super::sections::Stated;
use super::typeset;
use crate::spec::Spec;
use crate::standard::catalog;

/// The control block of the documents of `spec`; `part` names the format line ("Part I"). The
/// specification's block (`placeholders` given) shows a placeholder for an empty title, revision or
/// date of a draft, counted once; the other documents repeat the identification without them.
pub fn control(spec: &Spec, part: &str, placeholders: Option<&Stated<'_>>) -> Control {
    let text = |path: &str| spec.text_at(path).unwrap_or_default().trim().to_owned();
    let revisions: Vec<Revision> = indexed(spec, "document.revisions")
        .into_iter()
        .map(|i| {
            let at = |k: &str| text(&format!("document.revisions.{i}.{k}"));
            Revision {
                letter: at("letter"),
                date: at("date"),
                description: at("description"),
                approved_by: at("approved_by"),
            }
        })
        .collect();
    let approvals: Vec<Approval> = indexed(spec, "document.approvals")
        .into_iter()
        .map(|i| Approval {
            role: text(&format!("document.approvals.{i}.role")),
            name: text(&format!("document.approvals.{i}.name")),
        })
        .collect();
    // The existing `revision` stays the current letter; without it, the record's last entry is.
    let mut revision = text("document.revision");
    if revision.is_empty()
        && let Some(last) = revisions.last()
    {
        revision = last.letter.clone();
    }
    let mut date = text("document.date");
    if date.is_empty()
        && let Some(last) = revisions.last()
    {
        date = last.date.clone();
    }
    let number = text("document.specification_number");
    let standard = catalog().standard.replace("IEEE ", "IEEE Std ");
    let mut identification = vec![
        ("Specification number".to_owned(), number.clone()),
        ("Revision".to_owned(), revision.clone()),
        ("Date".to_owned(), date.clone()),
    ];
    for (label, path) in [
        ("Model", "document.model_number"),
        ("Manufacturer", "document.manufacturer"),
        ("Operating mode", "gyro.mode"),
        ("Output type", "gyro.output"),
    ] {
        let v = text(path);
        if !v.is_empty() {
            let v = if path.starts_with("gyro.") {
                typeset::enumeration(&v)
            } else {
                v
            };
            identification.push((label.to_owned(), v));
        }
    }
    identification.push(("Format".to_owned(), format!("{standard}, {part}")));
    if let Some(stated) = placeholders {
        for (label, id) in [
            ("Title", "X.document.title"),
            ("Revision", "X.document.revision"),
            ("Date", "X.document.date"),
        ] {
            for e in stated.empty(id) {
                let text = stated.placeholder_text(e.blank, e.clause);
                match identification.iter_mut().find(|(l, _)| l == label) {
                    Some(row) => row.1 = text,
                    None => identification.insert(0, (label.to_owned(), text)),
                }
            }
        }
    }
    Control {
        identification,
        number,
        revision,
        date,
        revisions,
        approvals,
        markings: markings(spec),
    }
}

/// The markings, in the order they print: distribution, export control, proprietary notice.
fn markings(spec: &Spec) -> Vec<String> {
    let text = |path: &str| spec.text_at(path).unwrap_or_default().trim().to_owned();
    let mut out = Vec::new();
    let distribution = text("document.markings.distribution");
    if !distribution.is_empty() {
        out.push(distribution);
    }
    let classification = text("document.markings.export_classification");
    match text("document.markings.export_control").as_str() {
        "itar" => out.push(format!(
            "Export controlled: ITAR{}",
            if classification.is_empty() {
                String::new()
            } else {
                format!(", USML {classification}")
            }
        )),
        "ear" => out.push(format!(
            "Export controlled: EAR{}",
            if classification.is_empty() {
                String::new()
            } else {
                format!(", ECCN {classification}")
            }
        )),
        "none" => out.push("Not export controlled".to_owned()),
        _ => {}
    }
    let proprietary = text("document.markings.proprietary");
    if !proprietary.is_empty() {
        out.push(proprietary);
    }
    out
}

/// The list indices the document fills below `list` ("document.revisions.0.letter" → 0), in order.
fn indexed(spec: &Spec, list: &str) -> Vec<usize> {
    let prefix = format!("{list}.");
    let mut out: Vec<usize> = spec
        .values
        .iter()
        .filter_map(|f| f.path.strip_prefix(&prefix))
        .filter_map(|rest| rest.split('.').next()?.parse().ok())
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}
