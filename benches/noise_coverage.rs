//! Bias and coverage of the noise identification (`cvgspec::analysis::random_drift`, the path of
//! `analyze allan` and the drift bench) over many seeded records of known coefficients: the cases of
//! issue #16's table, each at 100 Hz, plus the tactical gyro through a 10 Hz and a 30 Hz 5.3.11
//! bandwidth (second-order low pass, ζ = 1/√2, `simulate --filter`).
//!
//! `cargo bench --locked --bench noise_coverage` prints the table (markdown). `NOISE_SEEDS` sets the
//! seeds per case (default 200), `NOISE_CASES` a semicolon-separated subset of case names. Each seed is
//! one record (seed s, trial 0), reduced three times: with the true terms fixed (`--terms`), which measures
//! the estimator and its intervals, and with the default selection, which counts the absent terms it
//! fits and the present ones it drops, and once more by generalized least squares with the true
//! terms (`--method gls`). Per coefficient: mean of fitted/true with the standard error
//! of that mean, and the seeds whose 95 % interval held the truth.

use std::time::Instant;

use cvgspec::analysis::allan::{TauSet, overlapping_allan_variance_owned};
use cvgspec::analysis::allan_fit::DriftCoefficients;
use cvgspec::analysis::confidence::NoiseType;
use cvgspec::analysis::random_drift::{
    Method, NoiseIdentification, NoiseIdentifier, NoiseOptions, TermChoice,
};
use cvgspec::model::{Bandwidth, Coefficients, NoiseCoefficients, OutputType};
use cvgspec::sim::{Conditions, FlickerMethod, Orientation, Quantization, Scene, Simulation};
use rayon::prelude::*;

const DEG: f64 = std::f64::consts::PI / 180.0;
const HOUR: f64 = 3600.0;
const RATE_HZ: f64 = 100.0;

struct Case {
    name: &'static str,
    noise: NoiseCoefficients,
    hours: f64,
    flicker: FlickerMethod,
    filter: Option<f64>,
}

/// The tactical example's limits (examples/tactical-mems-digital.yaml): N = 0.15 °/√h, B = 0.8 °/h,
/// K = 3 (°/h)/√h; the navigation example's: N = 0.0007 °/√h, B = 0.003 °/h.
fn cases() -> Vec<Case> {
    let n = 0.15 * DEG / HOUR.sqrt();
    let b = 0.8 * DEG / HOUR;
    let k = 3.0 * DEG / HOUR / HOUR.sqrt();
    let noise = |n, b, k| NoiseCoefficients {
        n,
        b,
        k,
        ..Default::default()
    };
    let case = |name, noise, hours, flicker, filter| Case {
        name,
        noise,
        hours,
        flicker,
        filter,
    };
    use FlickerMethod::{Kasdin, MarkovSum};
    vec![
        case("N only, 2 h", noise(n, 0.0, 0.0), 2.0, MarkovSum, None),
        case(
            "B only, 2 h (markov)",
            noise(0.0, b, 0.0),
            2.0,
            MarkovSum,
            None,
        ),
        case(
            "B only, 2 h (kasdin)",
            noise(0.0, b, 0.0),
            2.0,
            Kasdin,
            None,
        ),
        case("K only, 2 h", noise(0.0, 0.0, k), 2.0, MarkovSum, None),
        case("tactical N+B+K, 2 h", noise(n, b, k), 2.0, MarkovSum, None),
        case(
            "tactical N+B+K, 12 h",
            noise(n, b, k),
            12.0,
            MarkovSum,
            None,
        ),
        case(
            "navigation N+B, 12 h",
            noise(0.0007 * DEG / HOUR.sqrt(), 0.003 * DEG / HOUR, 0.0),
            12.0,
            MarkovSum,
            None,
        ),
        case(
            "tactical, 2 h, 10 Hz",
            noise(n, b, k),
            2.0,
            MarkovSum,
            Some(10.0),
        ),
        case(
            "tactical, 2 h, 30 Hz",
            noise(n, b, k),
            2.0,
            MarkovSum,
            Some(30.0),
        ),
    ]
}

const SYMBOLS: [(NoiseType, &str); 3] = [
    (NoiseType::AngleRandomWalk, "N"),
    (NoiseType::BiasInstability, "B"),
    (NoiseType::RateRandomWalk, "K"),
];

fn value(c: &DriftCoefficients, t: NoiseType) -> f64 {
    match t {
        NoiseType::AngleRandomWalk => c.n,
        NoiseType::BiasInstability => c.b,
        NoiseType::RateRandomWalk => c.k,
        NoiseType::RateRamp => c.r,
        NoiseType::Quantization => c.q,
    }
}

fn slot(t: NoiseType) -> usize {
    match t {
        NoiseType::AngleRandomWalk => 0,
        NoiseType::BiasInstability => 1,
        NoiseType::RateRandomWalk => 2,
        NoiseType::RateRamp => 3,
        NoiseType::Quantization => 4,
    }
}

/// One seed's outcome.
#[derive(Default)]
struct Outcome {
    /// fitted/true and interval held, per true term (fixed terms)
    fixed: Vec<(f64, bool)>,
    /// the same by generalized least squares
    gls: Vec<(f64, bool)>,
    /// the selection fitted an absent term, per term N, B, K
    spurious: [bool; 5],
    /// the selection dropped a present term
    missed: [bool; 5],
    /// interval held under the selection (a dropped term misses)
    selected_cover: Vec<bool>,
    sim_s: f64,
    fit_s: f64,
}

fn run_case(case: &Case, seeds: u64) -> String {
    let samples = (case.hours * HOUR * RATE_HZ) as usize;
    let mut c = Coefficients::ideal(OutputType::Rate, 1.0);
    c.noise = case.noise.clone();
    c.bandwidth = case.filter.map(|f| Bandwidth {
        natural_frequency: f,
        damping: std::f64::consts::FRAC_1_SQRT_2,
    });
    let sim = Simulation::new(
        &c,
        &Scene::Drift {
            orientation: Orientation::IraUp,
            duration: samples as f64 / RATE_HZ,
        },
        &Conditions::default(),
        RATE_HZ,
        Quantization::WhiteAngleNoise,
    )
    .and_then(|s| s.with_flicker(case.flicker))
    .expect("valid simulation");
    let truth = DriftCoefficients {
        n: case.noise.n,
        b: case.noise.b,
        k: case.noise.k,
        r: 0.0,
        q: 0.0,
    };
    let present: Vec<NoiseType> = SYMBOLS
        .iter()
        .map(|s| s.0)
        .filter(|t| value(&truth, *t) > 0.0)
        .collect();
    let mut fixed_options = NoiseOptions::new(false, false);
    fixed_options.terms = TermChoice::Fixed(present.clone());
    fixed_options.bandwidth = case.filter;
    let mut select_options = NoiseOptions::new(false, false);
    select_options.bandwidth = case.filter;
    let mut gls_options = fixed_options.clone();
    gls_options.method = Method::Gls;
    let gls = NoiseIdentifier::new(gls_options);
    let fixed = NoiseIdentifier::new(fixed_options);
    let select = NoiseIdentifier::new(select_options);
    let outcomes: Vec<Outcome> = (0..seeds)
        .into_par_iter()
        .map(|seed| {
            let start = Instant::now();
            let rates = sim.rates(seed, 0).expect("simulation");
            let sim_s = start.elapsed().as_secs_f64();
            let start = Instant::now();
            let avar = overlapping_allan_variance_owned(rates, 1.0 / RATE_HZ, &TauSet::Octave)
                .expect("allan variance");
            let f = fixed.identify(&avar).expect("fixed fit");
            let fit_s = start.elapsed().as_secs_f64();
            let s = select.identify(&avar).expect("selection");
            let g = gls.identify(&avar).expect("generalized least squares");
            let mut o = Outcome {
                sim_s,
                fit_s,
                ..Default::default()
            };
            for &t in &present {
                let v = value(&truth, t);
                let held = |id: &NoiseIdentification| {
                    id.intervals[slot(t)].is_some_and(|(lo, hi)| lo <= v && v <= hi)
                };
                o.fixed.push((value(&f.fit, t) / v, held(&f)));
                o.gls.push((value(&g.fit, t) / v, held(&g)));
                o.selected_cover.push(held(&s));
            }
            for (t, _) in SYMBOLS {
                let fitted = value(&s.fit, t) > 0.0;
                let there = value(&truth, t) > 0.0;
                o.spurious[slot(t)] = fitted && !there;
                o.missed[slot(t)] = !fitted && there;
            }
            o
        })
        .collect();
    let n = outcomes.len() as f64;
    let mut cells = Vec::new();
    for (t, sym) in SYMBOLS {
        let Some(i) = present.iter().position(|p| *p == t) else {
            cells.push("—".to_owned());
            continue;
        };
        let ratios: Vec<f64> = outcomes.iter().map(|o| o.fixed[i].0).collect();
        let mean = ratios.iter().sum::<f64>() / n;
        let sd = (ratios.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        let covered = outcomes.iter().filter(|o| o.fixed[i].1).count();
        let selected = outcomes.iter().filter(|o| o.selected_cover[i]).count();
        let gls_mean = outcomes.iter().map(|o| o.gls[i].0).sum::<f64>() / n;
        let gls_covered = outcomes.iter().filter(|o| o.gls[i].1).count();
        cells.push(format!(
            "{sym} {mean:.3} ± {:.3}, {covered}/{} (sel. {selected}; gls {gls_mean:.3}, {gls_covered})",
            sd / n.sqrt(),
            outcomes.len()
        ));
    }
    let count = |f: &dyn Fn(&Outcome) -> bool| outcomes.iter().filter(|o| f(o)).count();
    let mut spurious = Vec::new();
    let mut missed = Vec::new();
    for (t, sym) in SYMBOLS {
        let sp = count(&|o| o.spurious[slot(t)]);
        if value(&truth, t) == 0.0 {
            spurious.push(format!("{sym} {sp}"));
        }
        let mi = count(&|o| o.missed[slot(t)]);
        if value(&truth, t) > 0.0 {
            missed.push(format!("{sym} {mi}"));
        }
    }
    let sim_s = outcomes.iter().map(|o| o.sim_s).sum::<f64>() / n;
    let fit_s = outcomes.iter().map(|o| o.fit_s).sum::<f64>() / n;
    format!(
        "| {} | {} | {} | {} | {} | {} | {:.3} / {:.3} |",
        case.name,
        cells[0],
        cells[1],
        cells[2],
        if spurious.is_empty() {
            "—".to_owned()
        } else {
            spurious.join(", ")
        },
        missed.join(", "),
        sim_s,
        fit_s
    )
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--test" || a == "--list") {
        return;
    }
    let seeds: u64 = std::env::var("NOISE_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    let only: Option<Vec<String>> = std::env::var("NOISE_CASES")
        .ok()
        .map(|s| s.split(';').map(|c| c.trim().to_owned()).collect());
    println!(
        "noise identification over {seeds} seeds per case, 100 Hz; cell: fitted/true mean ± its standard error, seeds whose 95 % interval held the truth with the true terms fixed (and with the default selection; and by generalized least squares, true terms fixed: mean, seeds held)"
    );
    println!();
    println!(
        "| case | N | B | K | absent terms fitted (selection) | present terms dropped (selection) | simulate / ADEV + fit (s per record) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for case in cases() {
        if only
            .as_ref()
            .is_some_and(|o| !o.iter().any(|n| n == case.name))
        {
            continue;
        }
        println!("{}", run_case(&case, seeds));
    }
}
