//! `cvgspec check` speed on each example: the whole default check (load, trace, every rule), and the
//! analytic `consistency/…` rules and `testability/…` rules each alone on the loaded specification. The issue
//! asks that a default check stays in the milliseconds.
//!
//! Run: `cargo bench --bench checks -- --warm-up-time 1 --measurement-time 3`

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use cvgspec::check::{self, Options, consistency, testability};

/// Every example specification, sorted by name.
fn examples() -> Vec<(String, Vec<u8>)> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("examples/ exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).expect("readable example"))
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    for (name, bytes) in examples() {
        let report = check::check(&name, &bytes, Options::default());
        let loaded = cvgspec::spec::load(&name, &bytes, Default::default());
        let spec = loaded.spec.expect("the example loads");
        let rules = consistency::check(&spec).len() + testability::check(&spec).len();
        println!(
            "{name}: {} bytes, {} findings in all, {rules} of them consistency/testability",
            bytes.len(),
            report.diagnostics.len()
        );
        c.bench_function(&format!("check/{name}"), |b| {
            b.iter(|| check::check(&name, black_box(&bytes), Options::default()))
        });
        c.bench_function(&format!("consistency/{name}"), |b| {
            b.iter(|| consistency::check(black_box(&spec)))
        });
        c.bench_function(&format!("testability/{name}"), |b| {
            b.iter(|| testability::check(black_box(&spec)))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
