//! ADEV at octave τ (12.11.4.1.2 b)): time per call for 1e6 and 1e7 f64 samples and 1e8 f32 samples
//! (400 MB instead of 800), and, printed beside it, the largest relative error against a double-double evaluation of the definition (streamed, so
//! it needs no copy of the record).
//!
//! The f64 records are also timed through the owned form, which turns a record the caller hands over
//! into its work buffer (the copy it is handed is made outside the timing).
//!
//! Run: `cargo bench --bench allan -- --warm-up-time 1 --measurement-time 3`
//! One core: `RAYON_NUM_THREADS=1 cargo bench --bench allan -- ...`

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{
    BatchSize, BenchmarkGroup, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main,
};
use cvgspec::analysis::Sample;
use cvgspec::analysis::allan::{
    TauSet, overlapping_allan_variance, overlapping_allan_variance_owned,
};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[path = "../tests/integration/analysis_support/mod.rs"]
mod analysis_support;
use analysis_support::streamed_avar;

/// White noise plus a random walk and a bias, so every τ has structure.
fn record(m: usize) -> impl Iterator<Item = f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut walk = 0.0f64;
    (0..m).map(move |_| {
        let a: f64 = rng.random::<f64>() - 0.5;
        walk += 1e-3 * (rng.random::<f64>() - 0.5);
        10.0 + a + walk
    })
}

fn run<T: Sample>(group: &mut BenchmarkGroup<'_, WallTime>, rate: &[T], label: &str) {
    let m = rate.len();
    let avar = overlapping_allan_variance(rate, 0.01, &TauSet::Octave).unwrap();
    // the reference costs ~30 ns per sample per τ: every τ up to 1e7, three τ at 1e8
    let checked: Vec<_> = if m <= 10_000_000 {
        avar.points.iter().collect()
    } else {
        let l = avar.points.len();
        vec![&avar.points[0], &avar.points[l / 2], &avar.points[l - 1]]
    };
    let max_err = checked
        .iter()
        .map(|p| {
            let r = streamed_avar(rate, p.n);
            ((p.avar - r) / r).abs()
        })
        .fold(0.0f64, f64::max);
    // single calls with a pause between them, as a program analysing one record makes them
    let mut single: Vec<f64> = (0..11)
        .map(|_| {
            let start = std::time::Instant::now();
            black_box(overlapping_allan_variance(black_box(rate), 0.01, &TauSet::Octave).unwrap());
            let t = start.elapsed().as_secs_f64();
            std::thread::sleep(std::time::Duration::from_millis(50));
            t
        })
        .collect();
    single.sort_by(f64::total_cmp);
    println!(
        "adev_octave {label}: {} tau, max relative error vs double-double {max_err:.2e} ({} tau checked); 11 single calls: best {:.1} ms, median {:.1} ms",
        avar.points.len(),
        checked.len(),
        single[0] * 1e3,
        single[5] * 1e3
    );
    group.throughput(Throughput::Elements(m as u64));
    group.bench_with_input(BenchmarkId::from_parameter(label), rate, |bch, r| {
        bch.iter(|| overlapping_allan_variance(black_box(r), 0.01, &TauSet::Octave).unwrap())
    });
}

/// The owned form on a copy of the record made outside the timing, as a program hands over the record
/// it has read; its result must have the borrowing form's bits, so its error is the same.
fn run_owned(group: &mut BenchmarkGroup<'_, WallTime>, rate: &[f64], label: &str) {
    let borrowed = overlapping_allan_variance(rate, 0.01, &TauSet::Octave).unwrap();
    let mut single: Vec<f64> = (0..11)
        .map(|_| {
            let record = rate.to_vec();
            std::thread::sleep(std::time::Duration::from_millis(50));
            let start = std::time::Instant::now();
            let owned = overlapping_allan_variance_owned(black_box(record), 0.01, &TauSet::Octave);
            let t = start.elapsed().as_secs_f64();
            assert_eq!(
                owned.unwrap(),
                borrowed,
                "the owned form must give the borrowing form's bits"
            );
            t
        })
        .collect();
    single.sort_by(f64::total_cmp);
    println!(
        "adev_octave_owned {label}: same bits as the borrowing form; 11 single calls: best {:.1} ms, median {:.1} ms",
        single[0] * 1e3,
        single[5] * 1e3
    );
    group.throughput(Throughput::Elements(rate.len() as u64));
    group.bench_with_input(BenchmarkId::new("owned", label), rate, |bch, r| {
        bch.iter_batched(
            || r.to_vec(),
            |record| overlapping_allan_variance_owned(record, 0.01, &TauSet::Octave).unwrap(),
            BatchSize::PerIteration,
        )
    });
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("adev_octave");
    // ten samples per size: the machine is shared, and the spread is reported
    group.sample_size(10);
    for m in [1_000_000usize, 10_000_000] {
        let rate: Vec<f64> = record(m).collect();
        run(&mut group, &rate, &format!("{m}_f64"));
        run_owned(&mut group, &rate, &format!("{m}_f64"));
    }
    let rate: Vec<f32> = record(100_000_000).map(|v| v as f32).collect();
    run(&mut group, &rate, "100000000_f32");
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
