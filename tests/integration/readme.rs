//! README.md's table of diagnostic codes is the registry's: same codes, severities, clauses and
//! summaries, in the same order. Run with `CVGSPEC_BLESS=1` to rewrite the table from the registry.

use cvgspec::check::rules::RULES;

use super::common::root;

const BEGIN: &str = "<!-- codes:begin -->\n";
const END: &str = "<!-- codes:end -->";

fn table() -> String {
    let mut s = String::from("| code | severity | clauses | what it finds |\n|---|---|---|---|\n");
    for r in RULES {
        let clauses = if r.clauses.is_empty() {
            "—"
        } else {
            r.clauses
        };
        s.push_str(&format!(
            "| `{}` | {} | {} | {} |\n",
            r.code,
            r.severity.as_str(),
            clauses,
            r.summary.replace('|', "\\|")
        ));
    }
    s
}

#[test]
fn readme_code_table_is_the_registry() {
    let path = root().join("README.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let start = text.find(BEGIN).expect("README has the codes:begin marker") + BEGIN.len();
    let end = text.find(END).expect("README has the codes:end marker");
    let expected = table();
    if std::env::var_os("CVGSPEC_BLESS").is_some() {
        let new = format!("{}{}{}", &text[..start], expected, &text[end..]);
        std::fs::write(&path, new).unwrap();
        return;
    }
    assert_eq!(
        &text[start..end],
        expected,
        "README.md's code table differs from the registry; rerun with CVGSPEC_BLESS=1"
    );
}
