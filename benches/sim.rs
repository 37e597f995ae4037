//! Simulation throughput per noise term and for the full model, its scaling with threads, and the
//! Monte Carlo table of N, B, K fit error against record length with the cost of each record.
//!
//! `cargo bench --locked --bench sim` runs the criterion groups and then prints the Monte Carlo
//! table (skipped under `--test`/`--list`).

use std::hint::black_box;
use std::time::Instant;

use criterion::{BenchmarkId, Criterion, Throughput};
use cvgspec::analysis::allan::{TauSet, overlapping_allan_variance};
use cvgspec::analysis::allan_fit::{fit_drift_coefficients, fit_selected_coefficients};
use cvgspec::analysis::confidence::NoiseType;
use cvgspec::model::{Coefficients, Markov, NoiseCoefficients, OutputType};
use cvgspec::sim::{Conditions, Orientation, Quantization, Scene, Simulation};
use rayon::prelude::*;

const SAMPLES: usize = 1_000_000;
const DEG: f64 = std::f64::consts::PI / 180.0;
const HOUR: f64 = 3600.0;

fn simulation(noise: NoiseCoefficients, bias: f64, samples: usize, rate_hz: f64) -> Simulation {
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    c.noise = noise;
    c.bias = bias;
    Simulation::new(
        &c,
        &Scene::Drift {
            orientation: Orientation::IraUp,
            duration: samples as f64 / rate_hz,
        },
        &Conditions::default(),
        rate_hz,
        Quantization::WhiteAngleNoise,
    )
    .expect("valid benchmark simulation")
}

/// Runs one trial, folding the rates into a sum so nothing is stored.
fn run(sim: &Simulation, trial: u64) -> f64 {
    let mut acc = 0.0;
    sim.run(42, trial, 8192, |c| {
        acc += c.iter().map(|s| s.rate).sum::<f64>();
        Ok::<(), ()>(())
    })
    .expect("benchmark run");
    acc
}

/// A tactical-grade device: N = 0.15 °/√h, B = 0.5 °/h, K = 0.01 (°/h)/√h, Q = 1 µrad, bias 1 °/h.
fn full() -> NoiseCoefficients {
    NoiseCoefficients {
        n: 0.15 * DEG / HOUR.sqrt(),
        b: 0.5 * DEG / HOUR,
        k: 0.01 * DEG / HOUR / HOUR.sqrt(),
        q: 1e-6,
        ..Default::default()
    }
}

fn throughput(c: &mut Criterion) {
    let f = full();
    let cases: Vec<(&str, NoiseCoefficients, f64)> = vec![
        (
            "N",
            NoiseCoefficients {
                n: f.n,
                ..Default::default()
            },
            0.0,
        ),
        (
            "B",
            NoiseCoefficients {
                b: f.b,
                ..Default::default()
            },
            0.0,
        ),
        (
            "K",
            NoiseCoefficients {
                k: f.k,
                ..Default::default()
            },
            0.0,
        ),
        (
            "Q",
            NoiseCoefficients {
                q: f.q,
                ..Default::default()
            },
            0.0,
        ),
        (
            "Markov",
            NoiseCoefficients {
                markov: vec![Markov {
                    qc: 1e-6,
                    tc: 100.0,
                }],
                ..Default::default()
            },
            0.0,
        ),
        ("N+B+K+Q+bias", f.clone(), DEG / HOUR),
        // the run itself (model output and sample records) with no random drift
        ("bias only", NoiseCoefficients::default(), DEG / HOUR),
    ];
    let mut g = c.benchmark_group("simulate_1e6_samples");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    g.sample_size(10);
    for (name, noise, bias) in cases {
        let sim = simulation(noise, bias, SAMPLES, 100.0);
        g.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(run(&sim, 0)))
        });
    }
    // Kasdin's flicker instead of the default Markov sum; the filter's length trades the plateau's
    // τ range (m ≤ L/64) for speed.
    let b_only = NoiseCoefficients {
        b: f.b,
        ..Default::default()
    };
    for (name, noise, bias, length) in [
        ("B Kasdin, L=2^20", b_only.clone(), 0.0, 1usize << 20),
        ("B Kasdin, L=2^16", b_only, 0.0, 1 << 16),
        (
            "N+B+K+Q+bias Kasdin, L=2^20",
            f.clone(),
            DEG / HOUR,
            1 << 20,
        ),
        (
            "N+B+K+Q+bias Kasdin, L=2^16",
            f.clone(),
            DEG / HOUR,
            1 << 16,
        ),
    ] {
        let sim = simulation(noise, bias, SAMPLES, 100.0)
            .with_flicker_filter_length(length)
            .expect("filter length");
        g.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| black_box(run(&sim, 0)))
        });
    }
    g.finish();
}

/// The floor under every noise term: one ChaCha8 stream's standard normal deviates.
fn deviates(c: &mut Criterion) {
    use rand_distr::{Distribution, StandardNormal};
    let mut g = c.benchmark_group("chacha8_standard_normal_1e6");
    g.throughput(Throughput::Elements(SAMPLES as u64));
    g.sample_size(10);
    g.bench_function("ziggurat", |b| {
        b.iter(|| {
            let mut rng =
                cvgspec::sim::rng::generator(1, 0, cvgspec::sim::rng::Stream::AngleRandomWalk);
            let mut acc = 0.0f64;
            for _ in 0..SAMPLES {
                let v: f64 = StandardNormal.sample(&mut rng);
                acc += v;
            }
            black_box(acc)
        })
    });
    g.finish();
}

fn thread_scaling(c: &mut Criterion) {
    let trials = 8u64;
    let sim = simulation(full(), DEG / HOUR, SAMPLES, 100.0);
    let mut g = c.benchmark_group("simulate_8_trials_of_1e6_full_model");
    g.throughput(Throughput::Elements(trials * SAMPLES as u64));
    g.sample_size(10);
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool");
        g.bench_function(BenchmarkId::new("threads", threads), |b| {
            b.iter(|| {
                pool.install(|| {
                    black_box(
                        (0..trials)
                            .into_par_iter()
                            .map(|t| run(&sim, t))
                            .sum::<f64>(),
                    )
                })
            })
        });
    }
    g.finish();
}

/// The Monte Carlo table: fit error of N, B, K against record length (10 Hz, 20 trials each), with
/// the time to simulate and to reduce one record.
fn monte_carlo_table() {
    let rate_hz = 10.0;
    // N dominates below ~80 s, the bias instability plateau spans ~80 s to ~5000 s, K beyond.
    let truth = NoiseCoefficients {
        n: 0.05 * DEG / HOUR.sqrt(),
        b: 0.5 * DEG / HOUR,
        k: 0.5 * DEG / HOUR / HOUR.sqrt(),
        ..Default::default()
    };
    let trials = 20u64;
    println!();
    println!(
        "Monte Carlo: N = 0.05 deg/sqrt(h), B = 0.5 deg/h, K = 0.5 (deg/h)/sqrt(h), 10 Hz, {trials} trials per length"
    );
    println!(
        "fit: cvgspec::analysis reweighted NNLS of N, B, K, Q (R held at 0) on octave taus; last column: all five fitted; error = fitted/true - 1 (mean ± rms over trials)"
    );
    println!();
    println!(
        "| record | samples | simulate (s/record) | ADEV+fit (s/record) | N error mean / rms | B error mean / rms | K error mean / rms | K error, R also fitted |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for hours in [1.0, 4.0, 16.0, 64.0] {
        let samples = (hours * HOUR * rate_hz) as usize;
        let sim = simulation(truth.clone(), 0.0, samples, rate_hz);
        let (mut t_sim, mut t_fit) = (0.0, 0.0);
        let mut errs = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
        for trial in 0..trials {
            let start = Instant::now();
            let rates = sim.rates(1, trial).expect("simulation");
            t_sim += start.elapsed().as_secs_f64();
            let start = Instant::now();
            let av =
                overlapping_allan_variance(&rates, 1.0 / rate_hz, &TauSet::Octave).expect("adev");
            // a stationary drift run: R held at zero
            let fit = fit_selected_coefficients(
                &av,
                &[
                    NoiseType::AngleRandomWalk,
                    NoiseType::BiasInstability,
                    NoiseType::RateRandomWalk,
                    NoiseType::Quantization,
                ],
            )
            .expect("fit");
            t_fit += start.elapsed().as_secs_f64();
            let five = fit_drift_coefficients(&av).expect("fit");
            errs[0].push(fit.fit.n / truth.n - 1.0);
            errs[1].push(fit.fit.b / truth.b - 1.0);
            errs[2].push(fit.fit.k / truth.k - 1.0);
            errs[3].push(five.fit.k / truth.k - 1.0);
        }
        let stat = |v: &[f64]| {
            let n = v.len() as f64;
            let mean = v.iter().sum::<f64>() / n;
            let rms = (v.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
            format!("{:+.1} % / {:.1} %", 100.0 * mean, 100.0 * rms)
        };
        println!(
            "| {hours} h | {samples} | {:.4} | {:.4} | {} | {} | {} | {} |",
            t_sim / trials as f64,
            t_fit / trials as f64,
            stat(&errs[0]),
            stat(&errs[1]),
            stat(&errs[2]),
            stat(&errs[3])
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let listing = args.iter().any(|a| a == "--list" || a == "--test");
    let mut c = Criterion::default().configure_from_args();
    deviates(&mut c);
    throughput(&mut c);
    thread_scaling(&mut c);
    c.final_summary();
    if !listing {
        monte_carlo_table();
    }
}
