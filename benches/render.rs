//! `cvgspec render` speed: all seven documents of one fully filled specification (every clause of
//! `cvgspec new`, every blank filled), and the render step alone after load and trace.
//!
//! Run: `cargo bench --bench render -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use cvgspec::render::{self, Format, Options};
use cvgspec::standard::{Blank, BlankKind, Clause};
use cvgspec::template::{self, Choices};

/// A value of the blank's kind (the same shapes as the integration tests' filler).
fn valid(c: &Clause, b: &Blank) -> Option<String> {
    if cvgspec::spec::is_computed(c, b) {
        return None;
    }
    let unit = b.units.first().map(String::as_str);
    let with_unit = |n: &str| unit.map_or(n.to_owned(), |u| format!("{n} {u}"));
    Some(match b.kind {
        BlankKind::Value => with_unit("0.30"),
        BlankKind::Range => with_unit("0.10 .. 1.50"),
        BlankKind::Tolerance => {
            match (unit, b.tolerance_units.first().map(String::as_str).or(unit)) {
                (Some(u), Some(t)) => format!("1.20 {u} ± 0.50 {t}"),
                _ => "1.20 ± 0.50".to_owned(),
            }
        }
        BlankKind::Statistic | BlankKind::Choice => b.choices.first()?.clone(),
        BlankKind::UnitChoice => b.choices.first().or(b.units.first())?.clone(),
        BlankKind::Text => format!("text of {}", c.id),
        BlankKind::DrawingReference => "drawing D-100, figure 1".to_owned(),
        BlankKind::ClauseReference => "5.2.3".to_owned(),
    })
}

fn bench(c: &mut Criterion) {
    let choices = Choices {
        mode: Some("force-rebalance".into()),
        output: Some("digital".into()),
        schema_path: "cvgspec.schema.json".into(),
    };
    let text = template::render(&choices, &valid);
    let options = Options {
        formats: vec![Format::Markdown, Format::Html, Format::Csv],
        draft: false,
        templates: None,
    };
    let loaded = cvgspec::spec::load("spec.yaml", text.as_bytes(), Default::default());
    let spec = loaded.spec.expect("the filled template loads");
    let (trace, _) = cvgspec::trace::trace(&spec);
    let size: usize = render::render(&spec, &trace, &options)
        .expect("renders")
        .files
        .iter()
        .map(|f| f.bytes.len())
        .sum();
    println!(
        "filled template: {} bytes of YAML, {size} bytes of documents",
        text.len()
    );
    c.bench_function("render 7 files (render only)", |b| {
        b.iter(|| render::render(black_box(&spec), &trace, &options).expect("renders"))
    });
    c.bench_function("load + trace + render 7 files", |b| {
        b.iter(|| {
            let loaded =
                cvgspec::spec::load("spec.yaml", black_box(text.as_bytes()), Default::default());
            let spec = loaded.spec.expect("loads");
            let (trace, _) = cvgspec::trace::trace(&spec);
            render::render(&spec, &trace, &options).expect("renders")
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
