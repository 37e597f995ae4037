//! The bad-input corpus (tests/bad-inputs/): every case gives its expected exit code and diagnostic
//! codes, never a panic (exit 101) or a signal, never a hang, and leaves its input unchanged.
//!
//! tests/bad-inputs/cases.txt lists the cases, one a line:
//! `FILE COMMAND EXIT CODES [MESSAGE…]`, where FILE is a file of the directory or `gen:NAME` (a large
//! input generated here, into a temporary directory, rather than committed), COMMAND is `check`,
//! `check-release` or `allan` (`cvgspec analyze allan --sample-rate 100`), CODES the comma-separated
//! diagnostic codes of `check --format json` (as a set; `-` for none or for `analyze`), and MESSAGE a
//! fragment the output must contain.

use std::collections::BTreeSet;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use super::common::root;

/// Long enough for a debug build on a loaded two-core machine to refuse any case (each is refused
/// by a budget that counts, within a second on release); short enough that a hang fails the test
/// instead of stalling CI.
const HANG: Duration = Duration::from_secs(120);

struct Case {
    file: String,
    command: String,
    exit: i32,
    codes: BTreeSet<String>,
    message: Option<String>,
}

fn cases() -> Vec<Case> {
    let text = std::fs::read_to_string(dir().join("cases.txt")).expect("cases.txt exists");
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| {
            let mut words = l.split_whitespace();
            let mut next = || words.next().unwrap_or_else(|| panic!("short line: {l}"));
            let file = next().to_owned();
            let command = next().to_owned();
            let exit = next()
                .parse()
                .unwrap_or_else(|_| panic!("bad exit code: {l}"));
            let codes = match next() {
                "-" => BTreeSet::new(),
                c => c.split(',').map(str::to_owned).collect(),
            };
            let rest: Vec<&str> = words.collect();
            Case {
                file,
                command,
                exit,
                codes,
                message: (!rest.is_empty()).then(|| rest.join(" ")),
            }
        })
        .collect()
}

fn dir() -> PathBuf {
    root().join("tests/bad-inputs")
}

/// The large inputs, generated rather than committed.
fn generate(name: &str, tmp: &Path) -> PathBuf {
    let path = tmp.join(format!("{name}.yaml"));
    let mut f = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
    match name {
        // 50 MB: a valid document padded with a long comment.
        "50mb" => {
            f.write_all(b"document:\n  title: big\n").unwrap();
            let line = [b'#'; 1023];
            for _ in 0..50 * 1024 {
                f.write_all(&line).unwrap();
                f.write_all(b"\n").unwrap();
            }
        }
        // 1,000,000 items in one flow list (2 MB: under the byte limit, so the node budget refuses it).
        "million-items" => {
            f.write_all(b"document:\n  title: [").unwrap();
            for i in 0..1_000_000 {
                f.write_all(if i == 0 { b"1" } else { b",1" }).unwrap();
            }
            f.write_all(b"]\n").unwrap();
        }
        // 1,000,000 items as a top-level block list, one a line (4 MB: just under the byte limit).
        "million-lines" => {
            for _ in 0..1_000_000 {
                f.write_all(b"- 1\n").unwrap();
            }
        }
        // 10,000 levels of flow lists.
        "deep-flow" => {
            f.write_all(b"a: ").unwrap();
            f.write_all(&[b'['; 10_000]).unwrap();
            f.write_all(&[b']'; 10_000]).unwrap();
            f.write_all(b"\n").unwrap();
        }
        // 10,000 levels of flow mappings (block mappings that deep would need 50 MB of indentation).
        "deep-map" => {
            f.write_all(b"a: ").unwrap();
            for _ in 0..10_000 {
                f.write_all(b"{k: ").unwrap();
            }
            f.write_all(b"1").unwrap();
            f.write_all(&[b'}'; 10_000]).unwrap();
            f.write_all(b"\n").unwrap();
        }
        // Billion laughs: 10 levels of 10 aliases each, 10¹⁰ strings if expanded.
        "laughs" => {
            f.write_all(b"a0: &a0 [lol,lol,lol,lol,lol,lol,lol,lol,lol,lol]\n")
                .unwrap();
            for i in 1..10 {
                let p = i - 1;
                let refs = vec![format!("*a{p}"); 10].join(",");
                writeln!(f, "a{i}: &a{i} [{refs}]").unwrap();
            }
        }
        _ => panic!("unknown generated case {name}"),
    }
    f.flush().unwrap();
    path
}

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

fn codes_of(stdout: &str) -> BTreeSet<String> {
    let v: serde_json::Value = serde_json::from_str(stdout)
        .unwrap_or_else(|e| panic!("check --format json printed no JSON ({e}): {stdout}"));
    v["files"]
        .as_array()
        .expect("files")
        .iter()
        .flat_map(|f| f["diagnostics"].as_array().expect("diagnostics"))
        .map(|d| d["code"].as_str().expect("code").to_owned())
        .collect()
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
        let path = match case.file.strip_prefix("gen:") {
            Some(name) => generate(name, tmp.path()),
            None => dir().join(&case.file),
        };
        let before = fingerprint(&path);
        let p = path.to_string_lossy().into_owned();
        let args: Vec<&str> = match case.command.as_str() {
            "check" => vec!["check", "--format", "json", &p],
            "check-release" => vec!["check", "--release", "--format", "json", &p],
            "allan" => vec!["analyze", "allan", "--sample-rate", "100", &p],
            other => panic!("unknown command {other}"),
        };
        let out = run(&args);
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
        if case.command.starts_with("check") && out.code != Some(2) {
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
