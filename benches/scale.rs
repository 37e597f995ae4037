//! Linear cost of `check` in the number of writer-added items: N requirements and N tests (1–3
//! `verifies:` links each, every requirement verified) for N = 1000, 2000, 5000 and 10 000, the
//! shape of the reqtools workload (../shared/bench/reqtools/gen.py through to_cvgspec.py: ~280
//! characters of statement per requirement, ~510 of procedure per test). Times the whole check
//! (load, trace, every analytic rule) and the trace alone on the loaded specification.
//!
//! Run: `cargo bench --locked --bench scale -- --warm-up-time 1 --measurement-time 5`

use std::fmt::Write;
use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use cvgspec::check::{self, Options};
use cvgspec::spec::Limits;

/// splitmix64: a fixed, seeded sequence, so every run checks the same workload.
struct Seq(u64);

impl Seq {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

const CHARACTERISTICS: [(&str, &str); 6] = [
    ("Bias magnitude", "deg/h"),
    ("Angle random walk", "deg/sqrt(h)"),
    ("Scale factor linearity", "ppm"),
    ("Input rate range", "deg/s"),
    ("Bandwidth", "Hz"),
    ("Warm-up time", "s"),
];

/// The workload as one specification of writer-added items, as to_cvgspec.py writes it.
fn workload(n: usize) -> String {
    let mut seq = Seq(1431);
    let width = n.to_string().len().max(4);
    let mut s = String::from(
        "document:\n  title: Benchmark workload\n  specification_number: BENCH-1\n  revision: A\n  date: 2026-12-18\ngyro:\n  mode: open-loop\n  output: analog\nadditional:\n  requirements:\n",
    );
    for i in 1..=n {
        let (name, unit) = CHARACTERISTICS[i % CHARACTERISTICS.len()];
        let value = 1 + seq.below(500);
        let _ = write!(
            s,
            "    - id: REQ-{i:0width$}\n      title: \"{name}, item {i}\"\n      statement: |-\n        The {} of the gyro shall not exceed {value} {unit} at temperature point {} and in operating mode {}, with a tolerance of ±{} {unit}.\n        The value is the worst case over the unit population, evaluated as stated in clause 6.{}.{}. Compliance is shown by the test.\n",
            name.to_lowercase(),
            1 + seq.below(7),
            1 + seq.below(6),
            value / 10 + 1,
            1 + seq.below(9),
            1 + seq.below(12),
        );
    }
    // The first link of test i walks a permutation of the requirements, so each is verified.
    let mut perm: Vec<usize> = (1..=n).collect();
    for i in (1..n).rev() {
        perm.swap(i, seq.below(i + 1));
    }
    s.push_str("  tests:\n");
    for (i, &first) in perm.iter().enumerate() {
        let mut links = vec![first];
        let want = 1 + seq.below(3);
        while links.len() < want.min(n) {
            let r = 1 + seq.below(n);
            if !links.contains(&r) {
                links.push(r);
            }
        }
        let verifies: Vec<String> = links.iter().map(|r| format!("REQ-{r:0width$}")).collect();
        let _ = write!(
            s,
            "    - id: TST-{:0width$}\n      title: \"Scale factor test {}\"\n      procedure: |-\n        Mount the gyro on the rate table with its input axis vertical.\n        Apply input rates in {} equal steps over the full input range, in both directions.\n        Warm up for {} min at nominal supply voltage before the first step.\n        Record the output at each rate for 10 s after it settles.\n        Fit the scale factor by least squares and compute the linearity and asymmetry residuals.\n        Pass if {} meet their stated limits.\n      verifies: [{}]\n      classes: [qualification]\n",
            i + 1,
            i + 1,
            5 + seq.below(20),
            5 + seq.below(25),
            verifies.join(", "),
            verifies.join(", "),
        );
    }
    s
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("scale");
    group.sample_size(10);
    for n in [1000, 2000, 5000, 10_000] {
        let bytes = workload(n).into_bytes();
        let options = Options {
            limits: Limits::with_max_bytes(bytes.len()),
            ..Options::default()
        };
        let report = check::check("workload.yaml", &bytes, options);
        let errors = report
            .diagnostics
            .iter()
            .filter(|d| d.severity == cvgspec::diagnostic::Severity::Error)
            .count();
        assert_eq!(errors, 0, "the workload checks clean");
        let added = report
            .trace
            .iter()
            .filter(|e| e.status == cvgspec::trace::Status::WriterAdded && !e.tests.is_empty())
            .count();
        assert_eq!(
            added, n,
            "one verified matrix row per writer-added requirement"
        );
        println!("{n}+{n}: {} bytes", bytes.len());
        group.throughput(Throughput::Elements(2 * n as u64));
        let label = format!("{n}+{n}");
        group.bench_with_input(BenchmarkId::new("check", &label), &bytes, |b, bytes| {
            b.iter(|| check::check("workload.yaml", black_box(bytes), options))
        });
        let spec = cvgspec::spec::load("workload.yaml", &bytes, options.limits)
            .spec
            .expect("the workload loads");
        group.bench_with_input(BenchmarkId::new("trace", &label), &spec, |b, spec| {
            b.iter(|| cvgspec::trace::trace(black_box(spec)))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
