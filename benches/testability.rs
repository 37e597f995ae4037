//! `check --simulate` speed against error: the virtual test bench of the navigation HRG example (its
//! 100 h drift run, rate table and misalignment run) at a few trial counts. For each count it prints
//! the largest standard error √(p(1 − p)/n) of any pass probability and each requirement's
//! resolution factor, then times the bench.
//!
//! Run: `cargo bench --locked --bench testability -- --warm-up-time 1 --measurement-time 10`

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use cvgspec::check::simulate::{self, Settings};

const EXAMPLE: &str = "examples/navigation-hrg-whole-angle.yaml";
const TRIALS: [u32; 3] = [10, 25, 50];

fn bench(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(EXAMPLE);
    let bytes = std::fs::read(&path).expect("the example is readable");
    let spec = cvgspec::spec::load(EXAMPLE, &bytes, Default::default())
        .spec
        .expect("the example binds");
    let mut group = c.benchmark_group("check --simulate (navigation HRG)");
    group.sample_size(10);
    group.warm_up_time(Duration::from_secs(1));
    for trials in TRIALS {
        let settings = Settings {
            trials,
            ..Settings::default()
        };
        let report = simulate::bench(&spec, settings);
        let se = report
            .results
            .iter()
            .flat_map(|r| r.std_error.iter().copied())
            .fold(0.0, f64::max);
        let factors: Vec<String> = report
            .results
            .iter()
            .map(|r| {
                format!(
                    "{} {}",
                    r.symbol,
                    r.resolution_factor
                        .map_or_else(|| "> 2".to_owned(), |r| format!("{r:.2}"))
                )
            })
            .collect();
        println!(
            "{trials} trials per fraction: largest standard error {se:.3}; r: {}",
            factors.join(", ")
        );
        group.bench_with_input(BenchmarkId::from_parameter(trials), &settings, |b, s| {
            b.iter(|| simulate::bench(black_box(&spec), *s))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
