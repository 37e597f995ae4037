//! The committed JSON Schema is current, and every example validates against it.

use super::common;

use super::common::{examples, root};

#[test]
fn committed_schema_is_current() {
    let committed = std::fs::read_to_string(root().join("schemas/cvgspec.schema.json"))
        .expect("schemas/cvgspec.schema.json is committed");
    let current = cvgspec::schema::schema_text();
    assert!(
        committed == current,
        "schemas/cvgspec.schema.json is stale: run `cargo run -- schema > schemas/cvgspec.schema.json`"
    );
}

#[test]
fn schema_prints_the_same_as_the_library() {
    let run = common::cvgspec(&["schema"]);
    assert_eq!(run.code, 0);
    assert_eq!(run.stdout, cvgspec::schema::schema_text());
}

#[test]
fn examples_validate_against_the_schema_and_name_it() {
    let schema = cvgspec::schema::schema();
    let validator =
        jsonschema::validator_for(&schema).expect("the schema is a valid draft 2020-12 schema");
    for p in examples() {
        let text = std::fs::read_to_string(&p).unwrap();
        assert!(
            text.starts_with("# yaml-language-server: $schema=../schemas/cvgspec.schema.json"),
            "{} names the schema on its first line",
            p.display()
        );
        let value: serde_json::Value = serde_saphyr::from_str(&text).expect("example is YAML");
        let errors: Vec<String> = validator
            .iter_errors(&value)
            .map(|e| format!("{} at {}", e, e.instance_path()))
            .collect();
        assert!(errors.is_empty(), "{}: {errors:#?}", p.display());
    }
}

#[test]
fn schema_rejects_an_unknown_key() {
    let schema = cvgspec::schema::schema();
    let validator = jsonschema::validator_for(&schema).unwrap();
    let bad = serde_json::json!({"requirements": {"no_such_clause": {}}});
    assert!(!validator.is_valid(&bad));
    let good = serde_json::json!({"requirements": {"input_rate_limits": null}});
    assert!(
        validator.is_valid(&good),
        "{:?}",
        validator
            .iter_errors(&good)
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
    );
}
