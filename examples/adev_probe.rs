use cvgspec::analysis::allan::{TauSet, overlapping_allan_variance};
use std::time::Instant;
fn cpu() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}
fn main() {
    let m: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(10_000_000);
    let reps: usize = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(20);
    let mut x = 12345u64;
    let mut walk = 0.0;
    let rate: Vec<f64> = (0..m)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let u = (x >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            walk += 1e-3 * u;
            10.0 + u + walk
        })
        .collect();
    let mut best = f64::INFINITY;
    let mut best_cpu = f64::INFINITY;
    let mut check = 0.0;
    for _ in 0..reps {
        let t = Instant::now();
        let c = cpu();
        let a = overlapping_allan_variance(&rate, 0.01, &TauSet::Octave).unwrap();
        best = best.min(t.elapsed().as_secs_f64());
        best_cpu = best_cpu.min(cpu() - c);
        check = a.points.iter().map(|p| p.avar).sum::<f64>();
        std::hint::black_box(&a);
    }
    println!(
        "M={m} best wall {:.1} ms cpu {:.1} ms  check {check:.17e}",
        best * 1e3,
        best_cpu * 1e3
    );
}
