//! Turns the catalog's YAML data (src/standard/data) into JSON once, at build time: the program then
//! reads the standard's data with serde_json, about a tenth of the cost of parsing the YAML at every
//! start (BENCHMARKS.md, "The catalog at start-up"). The YAML stays the maintained source; its
//! syntax errors stop the build here with their line and column, and its structure is checked, as
//! before, when the program (and its tests) build the catalog from it.

use std::{env, fs, path::Path};

const FILES: [&str; 9] = [
    "part1",
    "part2",
    "project",
    "annex_c",
    "lists",
    "notes",
    "trace",
    "references",
    "procedures",
];

fn main() {
    let out = env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    for name in FILES {
        let source = format!("src/standard/data/{name}.yaml");
        println!("cargo::rerun-if-changed={source}");
        let text = fs::read_to_string(&source).unwrap_or_else(|e| panic!("{source}: {e}"));
        let value: serde_json::Value =
            serde_saphyr::from_str(&text).unwrap_or_else(|e| panic!("{source}: {e}"));
        let json = serde_json::to_string(&value).expect("a YAML value prints as JSON");
        fs::write(Path::new(&out).join(format!("{name}.json")), json)
            .unwrap_or_else(|e| panic!("writing {name}.json: {e}"));
    }
    println!("cargo::rerun-if-changed=build.rs");
}
