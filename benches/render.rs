//! `cvgspec render` speed: all seven documents of one fully filled specification (every clause of
//! `cvgspec new`, every blank filled), the render step alone after load and trace, and a folder of
//! 100 specifications (load, trace and render each, as a script over a folder would).
//!
//! Run: `cargo bench --bench render -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use cvgspec::render::{self, Format, Options};
use cvgspec::standard::{Blank, BlankKind, Clause};
use cvgspec::template::{self, Choices};
use rayon::prelude::*;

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
    if cpu_time().is_some() {
        c.bench_function("render 7 files (render only), CPU time", |b| {
            b.iter_custom(|iters| {
                on_cpu(|| {
                    for _ in 0..iters {
                        black_box(
                            render::render(black_box(&spec), &trace, &options).expect("renders"),
                        );
                    }
                })
            })
        });
    }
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

/// A folder of 100 specifications in memory: the three examples, each copied 33 or 34 times with
/// its specification number made unique (`CVG-TAC-0490` → `CVG-TAC-0490-017`), so every copy is
/// a distinct document of the example's size and shape.
fn folder() -> Vec<String> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut examples: Vec<std::path::PathBuf> = std::fs::read_dir(&dir)
        .expect("examples/ exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    examples.sort();
    let texts: Vec<String> = examples
        .iter()
        .map(|p| std::fs::read_to_string(p).expect("example reads"))
        .collect();
    (0..100)
        .map(|i| {
            let text = &texts[i % texts.len()];
            let (head, tail) = text
                .split_once("specification_number:")
                .expect("every example states its specification number");
            let (number, rest) = tail.split_once('\n').expect("a line");
            format!(
                "{head}specification_number:{}-{i:03}\n{rest}",
                number.trim_end()
            )
        })
        .collect()
}

/// Loads, traces and renders one specification; the bytes of its documents.
fn load_and_render(text: &str, options: &Options) -> usize {
    let loaded = cvgspec::spec::load("spec.yaml", black_box(text.as_bytes()), Default::default());
    let spec = loaded.spec.expect("an example loads");
    let (trace, _) = cvgspec::trace::trace(&spec);
    let rendered = render::render(&spec, &trace, options).expect("renders");
    rendered.files.iter().map(|f| f.bytes.len()).sum()
}

fn bench_folder(c: &mut Criterion) {
    let specs = folder();
    let options = Options {
        formats: vec![Format::Markdown, Format::Html, Format::Csv],
        draft: false,
        templates: None,
    };
    let mut group = c.benchmark_group("folder");
    group.sample_size(10);
    group.bench_function("load + trace + render 7 files, 100 specifications", |b| {
        b.iter(|| {
            specs
                .iter()
                .map(|t| load_and_render(t, &options))
                .sum::<usize>()
        })
    });
    // What `cvgspec render A.yaml B.yaml … --out DIR` does: the specifications in parallel.
    group.bench_function(
        "load + trace + render 7 files, 100 specifications, in parallel",
        |b| {
            b.iter(|| {
                specs
                    .par_iter()
                    .map(|t| load_and_render(t, &options))
                    .sum::<usize>()
            })
        },
    );
    if cpu_time().is_some() {
        group.bench_function(
            "load + trace + render 7 files, 100 specifications, CPU time",
            |b| {
                b.iter_custom(|iters| {
                    on_cpu(|| {
                        for _ in 0..iters {
                            for text in &specs {
                                black_box(load_and_render(text, &options));
                            }
                        }
                    })
                })
            },
        );
        let loaded: Vec<_> = specs
            .iter()
            .map(|text| {
                let spec = cvgspec::spec::load("spec.yaml", text.as_bytes(), Default::default())
                    .spec
                    .expect("an example loads");
                let (trace, _) = cvgspec::trace::trace(&spec);
                (spec, trace)
            })
            .collect();
        group.bench_function("render 7 files only, 100 specifications, CPU time", |b| {
            b.iter_custom(|iters| {
                on_cpu(|| {
                    for _ in 0..iters {
                        for (spec, trace) in &loaded {
                            black_box(render::render(spec, trace, &options).expect("renders"));
                        }
                    }
                })
            })
        });
    }
    group.finish();
}

/// The time this thread has spent on a CPU (Linux `/proc/thread-self/schedstat`, first field, in
/// nanoseconds). On a shared machine the wall-clock figures above include the time other jobs held
/// the cores; this one does not, so it shows what the work itself costs.
fn cpu_time() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// The CPU time `work` took on this thread.
fn on_cpu(work: impl FnOnce()) -> std::time::Duration {
    let start = cpu_time().unwrap_or(0);
    work();
    std::time::Duration::from_nanos(cpu_time().unwrap_or(start).saturating_sub(start))
}

criterion_group!(benches, bench, bench_folder);
criterion_main!(benches);
