//! The bad-input corpus of tests/bad-inputs/, shared by the test (tests/integration/bad_inputs.rs)
//! and the benchmark (benches/bad_inputs.rs) so both run exactly the same cases.
//!
//! tests/bad-inputs/cases.txt lists the cases, one a line:
//! `FILE COMMAND EXIT CODES [MESSAGE…]`, where FILE is a file of the directory or `gen:NAME` (a large
//! input generated here rather than committed), COMMAND is `check`, `check-release`, `allan`
//! (`cvgspec analyze allan --sample-rate 100`), `allan-time` (the rate from the file's time
//! channel) or `allan-frames` (`allan` checking the `frame` counter channel), CODES the comma-separated diagnostic codes of
//! `check --format json` (as a set; `-` for none or for `analyze`), and MESSAGE a fragment the
//! output must contain.

use std::collections::BTreeSet;
use std::io::Write;
use std::path::{Path, PathBuf};

/// One line of cases.txt.
pub struct Case {
    pub file: String,
    pub command: String,
    pub exit: i32,
    pub codes: BTreeSet<String>,
    pub message: Option<String>,
}

impl Case {
    /// The input's path: the committed file, or the generated one written into `tmp`.
    pub fn path(&self, tmp: &Path) -> PathBuf {
        match self.file.strip_prefix("gen:") {
            Some(name) => {
                let path = tmp.join(format!("{name}.yaml"));
                let mut f = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
                generate(name, &mut f);
                f.flush().unwrap();
                path
            }
            None => dir().join(&self.file),
        }
    }

    /// The command line that runs the case on `path`.
    pub fn args<'a>(&self, path: &'a str) -> Vec<&'a str> {
        match self.command.as_str() {
            "check" => vec!["check", "--format", "json", path],
            "check-release" => vec!["check", "--release", "--format", "json", path],
            "allan" => vec!["analyze", "allan", "--sample-rate", "100", path],
            "allan-time" => vec!["analyze", "allan", path],
            "allan-frames" => vec![
                "analyze",
                "allan",
                "--sample-rate",
                "100",
                "--frame-counter",
                "frame",
                path,
            ],
            other => panic!("unknown command {other} in cases.txt"),
        }
    }

    /// Whether the case reports `check` diagnostics as JSON on stdout.
    pub fn has_codes(&self) -> bool {
        self.command.starts_with("check")
    }
}

/// tests/bad-inputs.
pub fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad-inputs")
}

/// Every case of cases.txt, in its order.
pub fn cases() -> Vec<Case> {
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

/// The diagnostic codes of a `check --format json` output, as a set.
pub fn codes_of(stdout: &str) -> BTreeSet<String> {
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

/// Writes the large input `gen:NAME`.
fn generate(name: &str, f: &mut impl Write) {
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
}
