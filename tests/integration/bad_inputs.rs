//! The bad-input corpus (tests/bad-inputs/, format in tests/integration/bad_corpus.rs): every case
//! gives its expected exit code and diagnostic codes, never a panic (exit 101) or a signal, never a
//! hang, and leaves its input unchanged.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use super::bad_corpus::{cases, codes_of, dir};
use super::common::root;

/// Long enough for a debug build on a loaded two-core machine to refuse any case (each is refused
/// by a budget that counts, within a second on release); short enough that a hang fails the test
/// instead of stalling CI.
const HANG: Duration = Duration::from_secs(120);

struct Outcome {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// Runs the binary, killing it (and failing) if it outlives `HANG`.
fn run(args: &[&str]) -> Outcome {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cvgspec"))
        .args(args)
        .current_dir(root())
        .env("NO_COLOR", "1")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    // Read the pipes on threads so a large output cannot block the child.
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = Vec::new();
        std::io::Read::read_to_end(&mut out, &mut s).unwrap();
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = Vec::new();
        std::io::Read::read_to_end(&mut err, &mut s).unwrap();
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > HANG {
            let _ = child.kill();
            let _ = child.wait();
            panic!("cvgspec {args:?} still ran after {HANG:?}: a hang");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        assert_eq!(status.signal(), None, "cvgspec {args:?} died of a signal");
    }
    Outcome {
        code: status.code(),
        stdout: String::from_utf8_lossy(&t_out.join().unwrap()).into_owned(),
        stderr: String::from_utf8_lossy(&t_err.join().unwrap()).into_owned(),
    }
}

/// A cheap fingerprint of a file's bytes (FNV-1a) and its length, to prove it unchanged.
fn fingerprint(path: &Path) -> Option<(u64, usize)> {
    let bytes = std::fs::read(path).ok()?;
    let h = bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    Some((h, bytes.len()))
}

#[test]
fn every_bad_input_gives_its_exit_code_and_codes() {
    let tmp = tempfile::tempdir().unwrap();
    let mut failures = Vec::new();
    let all = cases();
    assert!(all.len() >= 35, "the corpus lost cases: {}", all.len());
    for case in &all {
        let path = case.path(tmp.path());
        let before = fingerprint(&path);
        let p = path.to_string_lossy().into_owned();
        let out = run(&case.args(&p));
        assert_ne!(
            out.code,
            Some(101),
            "{}: internal error: {}",
            case.file,
            out.stderr
        );
        assert!(
            !out.stderr.contains("panicked") && !out.stderr.contains("RUST_BACKTRACE"),
            "{}: {}",
            case.file,
            out.stderr
        );
        let mut problems = Vec::new();
        if out.code != Some(case.exit) {
            problems.push(format!("exit {:?}, expected {}", out.code, case.exit));
        }
        if case.has_codes() && out.code != Some(2) {
            let codes = codes_of(&out.stdout);
            if codes != case.codes {
                problems.push(format!("codes {codes:?}, expected {:?}", case.codes));
            }
        }
        if let Some(m) = &case.message
            && !out.stdout.contains(m.as_str())
            && !out.stderr.contains(m.as_str())
        {
            let all = format!("{}{}", out.stdout, out.stderr);
            let head: String = all.chars().take(400).collect();
            problems.push(format!("no `{m}` in the output: {head}"));
        }
        if fingerprint(&path) != before {
            problems.push("the input changed".to_owned());
        }
        if !problems.is_empty() {
            failures.push(format!("{}: {}", case.file, problems.join("; ")));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every file of the directory is a case, so none is committed and forgotten.
#[test]
fn every_corpus_file_is_listed() {
    let listed: BTreeSet<String> = cases().into_iter().map(|c| c.file).collect();
    for e in std::fs::read_dir(dir()).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        if name != "cases.txt" {
            assert!(listed.contains(&name), "{name} is not in cases.txt");
        }
    }
}

/// A path that cannot be read and a bad argument exit 2, with a message and no output.
#[test]
fn unreadable_path_and_bad_arguments_exit_2() {
    let missing = run(&["check", "tests/bad-inputs/no-such-file.yaml"]);
    assert_eq!(missing.code, Some(2));
    assert!(missing.stderr.contains("cannot read"), "{}", missing.stderr);
    let dir = run(&["check", "tests/bad-inputs"]);
    assert_eq!(dir.code, Some(2), "{}", dir.stderr);
    let data = run(&["analyze", "allan", "tests/bad-inputs/no-such.csv"]);
    assert_eq!(data.code, Some(2), "{}", data.stderr);
    let bad = run(&["check", "--format", "xml", "x.yaml"]);
    assert_eq!(bad.code, Some(2));
    assert!(bad.stdout.is_empty());
}

/// An output that cannot be written (its directory is a regular file, which stops root too) is
/// exit 2 with the path in the message, and nothing is left behind.
#[test]
fn an_unwritable_output_exits_2_and_leaves_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let blocker = tmp.path().join("file");
    std::fs::write(&blocker, "not a directory").unwrap();
    let under = blocker.join("out");
    let u = under.to_string_lossy().into_owned();
    let render = run(&["render", "examples/tactical-mems-digital.yaml", "--out", &u]);
    assert_eq!(render.code, Some(2), "{}", render.stderr);
    assert!(render.stderr.contains(&u), "{}", render.stderr);
    let csv = blocker.join("record.csv");
    let c = csv.to_string_lossy().into_owned();
    let simulate = run(&[
        "simulate",
        "--noise",
        "N=0.1 deg/sqrt(h)",
        "--duration",
        "1 s",
        "--sample-rate",
        "10",
        "-o",
        &c,
    ]);
    assert_eq!(simulate.code, Some(2), "{}", simulate.stderr);
    let left: Vec<_> = std::fs::read_dir(tmp.path()).unwrap().collect();
    assert_eq!(left.len(), 1, "only the blocking file remains");
    assert_eq!(std::fs::read(&blocker).unwrap(), b"not a directory");
}
