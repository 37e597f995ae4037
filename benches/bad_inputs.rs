//! The bad-input corpus of tests/bad-inputs/ (the same cases as the test, read through
//! tests/integration/bad_corpus.rs), run through the release binary: the time of each case
//! (criterion, process start to exit, output discarded) and its peak resident memory (the child's
//! `ru_maxrss` from `wait4`), against the targets of 2 s and 1 GB per case.
//!
//! Run: `cargo bench --locked --bench bad_inputs -- --warm-up-time 1 --measurement-time 2`
//! (the peak-memory table is printed after the criterion groups).

#[path = "../tests/integration/bad_corpus.rs"]
mod bad_corpus;

use std::io::Read;
use std::process::{Command, Stdio};

use criterion::{Criterion, criterion_group, criterion_main};

/// One run of the binary: its exit code, stdout, and peak resident set in bytes.
struct Run {
    exit: i32,
    stdout: String,
    peak_bytes: u64,
}

/// Runs the binary once and reaps it with `wait4` for its peak resident set. Linux records a
/// child's peak at exec from the memory it leaves, which for a spawned child is this process's own,
/// so the peaks are measured before the benchmark has grown (see `bad_inputs`).
#[expect(
    clippy::zombie_processes,
    reason = "the child is reaped by wait4, which also gives its peak memory"
)]
fn run(args: &[&str]) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cvgspec"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("the binary runs");
    let mut out = child.stdout.take().expect("piped stdout");
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        out.read_to_end(&mut s).expect("stdout reads");
        s
    });
    let pid = libc::pid_t::try_from(child.id()).expect("a pid fits pid_t");
    let mut status: libc::c_int = 0;
    // SAFETY: `rusage` is plain old data that wait4 fills; `pid` is our own unwaited child, so
    // wait4 reaps exactly it (std's `Child` is then dropped without waiting again).
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let reaped = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(reaped, pid, "wait4 failed");
    assert!(libc::WIFEXITED(status), "cvgspec {args:?} died of a signal");
    let stdout = String::from_utf8_lossy(&reader.join().expect("reader")).into_owned();
    Run {
        exit: libc::WEXITSTATUS(status),
        stdout,
        // Linux reports ru_maxrss in KiB.
        peak_bytes: u64::try_from(usage.ru_maxrss).unwrap_or(0) * 1024,
    }
}

/// One run straight from this process, for the time.
fn time(args: &[&str]) -> Option<i32> {
    Command::new(env!("CARGO_BIN_EXE_cvgspec"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .expect("the binary runs")
        .code()
}

fn bad_inputs(c: &mut Criterion) {
    let tmp = tempfile::tempdir().expect("a temporary directory");
    let cases: Vec<_> = bad_corpus::cases()
        .into_iter()
        .map(|case| {
            let path = case.path(tmp.path()).to_string_lossy().into_owned();
            (case, path)
        })
        .collect();
    // Every peak first, while this process is still small (its own few MB are the floor of every
    // figure); each case must also still behave as the test expects, or its figures mean nothing.
    let mut peaks = Vec::new();
    for (case, path) in &cases {
        let first = run(&case.args(path));
        assert_eq!(first.exit, case.exit, "{}: exit code", case.file);
        if case.has_codes() {
            assert_eq!(
                bad_corpus::codes_of(&first.stdout),
                case.codes,
                "{}: codes",
                case.file
            );
            if let Some(m) = &case.message {
                assert!(first.stdout.contains(m.as_str()), "{}: no `{m}`", case.file);
            }
        }
        let bytes = std::fs::metadata(path).map_or(0, |m| m.len());
        peaks.push((case.file.clone(), bytes, first.peak_bytes));
    }
    let mut group = c.benchmark_group("bad_inputs");
    group.sample_size(10);
    for (case, path) in &cases {
        let args = case.args(path);
        group.bench_function(&case.file, |b| b.iter(|| time(&args)));
    }
    group.finish();
    println!("\n| case | input bytes | peak resident memory |");
    println!("|---|---|---|");
    for (file, bytes, peak) in peaks {
        println!("| {file} | {bytes} | {:.1} MiB |", peak as f64 / 1048576.0);
    }
}

criterion_group!(benches, bad_inputs);
criterion_main!(benches);
