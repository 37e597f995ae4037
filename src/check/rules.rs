//! The registry of diagnostic codes: each code's family, default severity and what it means. Codes
//! are stable: tools and CI configurations match on them.

use crate::diagnostic::{Diagnostic, Severity};
use crate::spec::{Need, Spec};
use crate::standard::{Condition, Required};

/// One rule.
#[derive(Clone, Copy, Debug)]
pub struct Rule {
    /// The stable code.
    pub code: &'static str,
    /// Its default severity.
    pub severity: Severity,
    /// The clauses it enforces ("" where it is about the file format).
    pub clauses: &'static str,
    /// What it finds, in one line.
    pub summary: &'static str,
}

const fn rule(
    code: &'static str,
    severity: Severity,
    clauses: &'static str,
    summary: &'static str,
) -> Rule {
    Rule {
        code,
        severity,
        clauses,
        summary,
    }
}

use Severity::{Error, Warning};

/// Every code cvgspec emits.
pub const RULES: &[Rule] = &[
    rule("yaml/syntax", Error, "", "the file is not well-formed YAML"),
    rule("yaml/not-utf8", Error, "", "the file is not UTF-8 text"),
    rule(
        "yaml/empty-document",
        Error,
        "",
        "the file holds no YAML document",
    ),
    rule(
        "yaml/too-large",
        Error,
        "",
        "the file exceeds the loader's size limit",
    ),
    rule(
        "yaml/budget",
        Error,
        "",
        "nesting, node count or alias expansion exceeds the loader's budget",
    ),
    rule(
        "yaml/duplicate-key",
        Error,
        "",
        "a mapping has the same key twice",
    ),
    rule(
        "yaml/multiple-documents",
        Error,
        "",
        "the file holds more than one YAML document",
    ),
    rule(
        "schema/not-a-mapping",
        Error,
        "",
        "the document is not a mapping of sections",
    ),
    rule(
        "schema/unknown-key",
        Error,
        "",
        "a key that is no clause, blank or reserved key at its place",
    ),
    rule(
        "schema/missing-key",
        Error,
        "5.2.3",
        "a writer-added item lacks a required field",
    ),
    rule(
        "schema/wrong-type",
        Error,
        "",
        "a value of the wrong kind (a list where a mapping belongs, text where a value belongs)",
    ),
    rule(
        "schema/bad-choice",
        Error,
        "",
        "a value that is not one of the blank's alternatives",
    ),
    rule(
        "schema/not-in-standard-list",
        Warning,
        "",
        "a statistic or choice outside the standard's alternatives, accepted where the standard leaves the list open",
    ),
    rule(
        "schema/computed-blank",
        Warning,
        "",
        "a clause cross-reference written by hand; cvgspec fills these from the trace",
    ),
    rule(
        "schema/not-applicable-without-reason",
        Error,
        "",
        "a clause marked not applicable without a reason",
    ),
    rule(
        "schema/empty-blank",
        Error,
        "",
        "with --release: an empty blank of an included, applicable clause that the catalog's `required` asks for",
    ),
    rule(
        "unit/unknown",
        Error,
        "",
        "a unit cvgspec does not know (with a did-you-mean)",
    ),
    rule(
        "unit/missing",
        Error,
        "",
        "a number without the unit its blank needs",
    ),
    rule(
        "unit/wrong-dimension",
        Error,
        "",
        "a unit of the wrong kind for its blank",
    ),
    rule(
        "unit/not-in-standard-list",
        Warning,
        "",
        "a unit of the right kind that the standard does not list for this blank",
    ),
    rule("unit/not-finite", Error, "", "NaN or infinity"),
    rule(
        "unit/reversed-range",
        Error,
        "",
        "a range whose low end exceeds its high end",
    ),
    rule(
        "unit/negative-tolerance",
        Error,
        "",
        "a tolerance below zero",
    ),
    rule(
        "unit/syntax",
        Error,
        "",
        "a value that cannot be read as a quantity, range or tolerance",
    ),
    rule(
        "limits/conflicting-limit",
        Error,
        "5.3",
        "a qualified value gives its limit twice: `value` and `maximum` or `minimum`",
    ),
    rule(
        "limits/bound-against-sentence",
        Error,
        "5.3",
        "a `maximum` where the clause's sentence states a lower bound, or a `minimum` where it states an upper bound",
    ),
    rule(
        "limits/typical-beyond-limit",
        Warning,
        "5.3",
        "a typical value beyond the limit stated beside it",
    ),
    rule(
        "limits/typical-only",
        Warning,
        "5.3",
        "with --release: a requirement stated by a typical value only, with no limit a gyro shall meet",
    ),
    rule(
        "limits/conflicting-statistic",
        Error,
        "5.3",
        "the statistic of a qualified value differs from the clause's statistic blank",
    ),
    rule(
        "decision/missing-guard-band",
        Error,
        "ISO/IEC 17025 7.1.3",
        "guarded acceptance without its guard band",
    ),
    rule(
        "decision/guard-band-without-guarded",
        Error,
        "ISO/IEC 17025 7.1.3",
        "a guard band given with simple acceptance",
    ),
    rule(
        "decision/negative-guard-band",
        Error,
        "ISO/IEC 17025 7.1.3",
        "a negative guard band",
    ),
    rule(
        "decision/guard-band-exceeds-limit",
        Error,
        "ISO/IEC 17025 7.1.3",
        "a guard band not smaller than the limit it narrows (100 % or more, or at least the limit's size)",
    ),
    rule(
        "decision/guard-band-unit",
        Error,
        "ISO/IEC 17025 7.1.3",
        "a guard band in a unit of another kind than its limit, or an absolute guard band for every requirement",
    ),
    rule(
        "trace/test-without-requirement",
        Error,
        "6.6",
        "an included test that verifies no stated requirement",
    ),
    rule(
        "trace/unknown-link",
        Error,
        "",
        "a `verifies:` link to something that is not a requirement",
    ),
    rule(
        "trace/link-to-test",
        Error,
        "",
        "a `verifies:` link to a test",
    ),
    rule(
        "trace/self-link",
        Error,
        "",
        "an item that lists itself in `verifies:`",
    ),
    rule(
        "trace/duplicate-id",
        Error,
        "",
        "a writer-added id used twice or equal to a clause number",
    ),
    rule(
        "trace/invalid-id",
        Error,
        "5.2.3",
        "a writer-added id that is not a letter followed by letters, digits, `.`, `_` or `-`",
    ),
    rule(
        "trace/unlinked-test",
        Error,
        "6.6",
        "a writer-added test without `verifies:`",
    ),
    rule(
        "trace/requirement-not-verified",
        Warning,
        "Annex C",
        "a stated requirement that no included test verifies",
    ),
    rule(
        "trace/not-in-acceptance-class",
        Warning,
        "6.2.1",
        "a usual acceptance test that is not in the acceptance class",
    ),
    rule(
        "consistency/resonator-run-down",
        Error,
        "5.3.8, 5.3.12.1, 12.14, B.7",
        "a run-down time longer than the stated Q and drive frequency allow (a warning when the 12.14 threshold is assumed)",
    ),
    rule(
        "consistency/resonator-bandwidth",
        Error,
        "5.3.11, 5.3.12, B.25",
        "an open-loop bandwidth beyond what the stated split and damping give",
    ),
    rule(
        "consistency/resonator-power-interrupt",
        Error,
        "5.3.7.3, 5.3.8, 12.13.3, 12.14, B.7",
        "a power interruption long enough for the free vibration to decay below the run-down threshold, so the stored angle is lost (a warning when the threshold is assumed)",
    ),
    rule(
        "consistency/resonator-angle-storage",
        Error,
        "5.3.7.3, 5.3.12.1, 5.3.12.2, 12.13.3, B.7",
        "a whole-angle power-interrupt angle error below the drift the stated frequency split gives the free wave over the interruption",
    ),
    rule(
        "consistency/resonator-damping-bias",
        Error,
        "5.3.3.1.1, 5.3.3.1, B.15, B.7",
        "a bias limit below the drift from the stated damping mismatch (an error in uncompensated whole angle; a warning where it depends on the damping axis or on compensation)",
    ),
    rule(
        "consistency/scale-factor-budget",
        Error,
        "5.3.2, 5.3, 5.3.2.2.1, 5.3.2.2.2, 5.3.2.1.1",
        "the scale factor tolerance is smaller than the linear sum of its temperature, acceleration and linearity terms (warning where the temperature term is extrapolated)",
    ),
    rule(
        "consistency/bias-budget",
        Error,
        "5.3.3.1.1, 5.3, 5.3.3.1.2.a, 5.3.3.1.2.b, 5.3.3.1.2.d, 5.6.4.5",
        "the bias limit is smaller than DT·ΔT over the operating range (over its own temperature condition where the limit states one) plus Da·a plus the ramp term at the steepest operating thermal shock (warning where ΔT is taken from the 5.3.2.2.1 reference)",
    ),
    rule(
        "consistency/reference-outside-range",
        Error,
        "5.3.2.2.1",
        "the reference temperature lies outside its temperature range",
    ),
    rule(
        "consistency/linearity-exceeds-tolerance",
        Error,
        "5.3.2.1.1, 5.3.2",
        "the linearity error exceeds the scale factor tolerance",
    ),
    rule(
        "consistency/angle-storage-order",
        Error,
        "5.3.7.1, 5.3.7.2",
        "the normal-operation stored angle is not below the over-range angle storage",
    ),
    rule(
        "consistency/turn-on-after-warm-up",
        Error,
        "5.3.6.1, 5.3.6.2",
        "the turn-on time is longer than the warm-up time",
    ),
    rule(
        "consistency/operating-outside-survival",
        Error,
        "5.6.4.4, 5.6.3.1",
        "the operating temperature range is not within a storage or survival temperature range",
    ),
    rule(
        "consistency/thermal-shock-outside-survival",
        Error,
        "5.6.4.5, 5.6.4.4",
        "the thermal shock limits reach beyond a survival temperature range",
    ),
    rule(
        "consistency/test-temperature-outside-range",
        Error,
        "12.9.3.2.1, 5.3.2.2.1, 12.11.3.3.1, 5.3.3.1.2.b",
        "a test temperature lies outside the range the test verifies",
    ),
    rule(
        "consistency/data-rate-below-nyquist",
        Error,
        "5.3.11",
        "the output data rate is below twice the bandwidth",
    ),
    rule(
        "consistency/output-capacity",
        Error,
        "5.3.1, 5.3.2, 5.5.6",
        "an input rate limit exceeds what the output can express: analog swing × scale factor, digital word range × LSB (an angle word: per output interval), maximum pulse rate × angle per pulse",
    ),
    rule(
        "consistency/quantization-below-lsb",
        Error,
        "5.3.3.2.e, 5.3.2, 8.3",
        "a quantization coefficient Q smaller than the LSB angle / √12 of an angle output",
    ),
    rule(
        "consistency/random-drift-coherence",
        Error,
        "5.3.3.2.a, 5.3.11",
        "N disagrees with a stated rate noise density (√PSD = 60·N, two-sided) or rate σ in the bandwidth (60·N·√(2B); a warning, the bandwidth assumed noise-equivalent)",
    ),
    rule(
        "consistency/restated-value",
        Error,
        "5.3.6.1, 12.5.3, 5.4.5, 12.3.3, 5.5.8, 12.2.1.3, 5.5.9, 12.2.3.3",
        "a procedure restates a requirement's condition (turn-on input rate, leak test pressure and temperature, insulation and dielectric test voltage, frequency and time) with a value outside the requirement's",
    ),
    rule(
        "testability/drift-earth-rate",
        Error,
        "12.11.3.1, 5.3.3.1.1",
        "the earth rate left by the orientation tolerance is not small against the bias limit (r > 2 error, r > 1.25 warning)",
    ),
    rule(
        "testability/drift-bias-wander",
        Error,
        "5.3.3.1.1, 12.11.3.1, 12.11.4.1.1, 5.3.3.2.c, 5.3.3.2.d",
        "the run mean that 12.11.4.1.1 takes as the bias moves by more than the bias limit allows for a gyro at the K and R limits (1.645·K·√(T/3) + R·T/2; r > 2 error, r > 1.25 warning)",
    ),
    rule(
        "testability/drift-record-length",
        Error,
        "12.11.3.1, 12.11.4.1.2, 5.3.3.2.a, 5.3.3.2.b, 5.3.3.2.c",
        "the record length and sample interval do not resolve N, B or K at its limit (Allan deviation confidence; r > 2 error, r > 1.25 warning)",
    ),
    rule(
        "testability/drift-sample-rate",
        Warning,
        "12.11.3.1, 5.3.11",
        "the drift sample rate is below twice the bandwidth (assumed the highest frequency of interest)",
    ),
    rule(
        "testability/misalignment-fixture",
        Error,
        "12.12.3.1, 5.3.4.1, 11.1.2.2",
        "mounting and fixture alignment do not resolve the misalignment limit (r > 2 error, r > 1.25 warning)",
    ),
    rule(
        "testability/reliability-hours",
        Error,
        "6.4.2",
        "units × hours per unit fall short of the combined hours",
    ),
    rule(
        "testability/reliability-demonstration",
        Error,
        "6.4.2, 5.8.2, 12.19",
        "the combined hours cannot demonstrate the MTBF at the stated confidence even with no failure (warning at an assumed 90 %)",
    ),
    rule(
        "testability/input-rate-limits-not-tested",
        Error,
        "12.10.3, 5.3.1, 12.9.3.1",
        "the tabulated rates of the input rate limits test do not include an input rate limit",
    ),
    rule(
        "testability/scale-factor-temperature-span",
        Error,
        "12.9.3.2.1, 5.3.2.2.1, 12.9.4.3.1",
        "the scale factor test temperatures do not reach both ends of the 5.3.2.2.1 temperature range",
    ),
    rule(
        "testability/scale-factor-tilt-acceleration",
        Error,
        "12.9.3.2.2, 5.3.2.2.2, 12.9.4.3.2",
        "the tilts do not reach the 5.3.2.2.2 acceleration along and across the input axis (a warning beyond 1 g: a centrifuge is needed)",
    ),
    rule(
        "testability/scale-factor-table",
        Error,
        "12.9.3.1, 5.3.2, 5.3.2.1.1, 5.3.2.1.2, X.11.table_rate_accuracy",
        "table rate accuracy (and δ²/2 of the alignment) does not resolve the scale factor tolerance, linearity or asymmetry limit (r > 2 error, r > 1.25 warning; linearity and asymmetry always warnings, independent settings assumed)",
    ),
    rule(
        "testability/scale-factor-noise",
        Error,
        "12.9.3.1, 5.3.2.1.1, 5.3.2.1.2, 5.3.3.2.a",
        "gyro noise (N/√T over the revolutions at a rate, 95 %) and the LSB of an angle output do not resolve the linearity or asymmetry limit (r > 2 error, r > 1.25 warning)",
    ),
    rule(
        "testability/linearity-asymmetry",
        Warning,
        "5.3.2.1.1, 5.3.2.1.2, 12.9.3.1, 12.9.4.1, 12.9.4.2.1",
        "a gyro at the asymmetry limit exceeds the linearity error of output through the 12.9.4.1 line over the tabulated rates, whose intercept takes the mean of the even term (A/2)·S·abs(Ω) (r > 1.25; a warning, one line over both directions assumed)",
    ),
    rule(
        "testability/transfer-function-frequencies",
        Error,
        "12.15.3, 5.3.11, X.12.15.frequencies",
        "the transfer function test frequencies stop at or below the bandwidth",
    ),
    rule(
        "testability/turn-on-table-rate",
        Error,
        "12.5.3, 5.3.1",
        "the turn-on test table rate lies beyond the input rate limits",
    ),
    rule(
        "testability/turn-on-tolerance",
        Error,
        "12.5.4, 5.3.6.1",
        "the turn-on indicated rate tolerance differs from the 5.3.6.1 output accuracy",
    ),
    rule(
        "testability/simulated-resolution",
        Error,
        "5.3.3.2.a, 5.3.3.2.b, 5.3.3.2.c, 5.3.3.2.d, 5.3.3.2.e, 12.11.3.1, 12.11.4.1.2, 5.3.3.1.1, 12.11.4.1.1, 12.11.3.2, 12.11.4.2, 5.3.3.1.2.b, 12.11.3.3.1, 12.11.4.3.1, 5.3.3.1.2.d, 12.11.3.3.2, 12.11.4.3.2, 5.3.2, 5.3.2.1.1, 5.3.2.1.2, 12.9.3.1, 12.9.4.1, 12.9.4.2.1, 12.9.4.2.2, 5.3.2.2.1, 12.9.3.2.1, 12.9.4.3.1, 5.3.2.2.2, 12.9.3.2.2, 12.9.4.3.2, 5.3.4.1, 12.12.3.1, 12.12.4.1, 5.3.4.2, 12.12.3.2, 12.12.4.2, 5.3.1, 12.10.3, 12.10.4, 5.3.6.1, 12.5.3, 12.5.4",
        "with --simulate: devices at 0.5, 0.8, 1.25 and 2 × a limit, simulated through the procedure that verifies it, do not pass and fail with 95 % (r > 2 error, r > 1.25 warning)",
    ),
];

/// The rule of a code.
pub fn rule_of(code: &str) -> Option<&'static Rule> {
    RULES.iter().find(|r| r.code == code)
}

/// `--release`: an empty blank of an included, applicable clause is an error where the catalog's
/// `required` says a release needs it (see [`crate::spec::Spec::release_needs`]): always, each blank
/// of an "and/or" group none of which is filled, a blank of a feature the
/// writer states, or a blank whose condition on the mode, the output or the stated requirements
/// holds. The project parameters under `project` are `if-stated`: the standard asks for none of them.
pub fn empty_blanks(spec: &Spec) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for e in &spec.empty {
        let applicable = crate::spec::layout::clause_at(&e.path)
            .and_then(|c| spec.clauses.get(&c.id))
            .is_none_or(|n| n.applicable);
        let Some(need) = applicable.then(|| spec.release_needs(e)).flatten() else {
            continue;
        };
        let units = if e.blank.units.is_empty() {
            String::new()
        } else {
            format!(" [{}]", e.blank.units.join(", "))
        };
        let what = format!(
            "{} {}: {}{units} is empty",
            e.clause.id, e.clause.title, e.blank.name
        );
        let message = match need {
            Need::Always => format!(
                "{what}; a release fills every blank the standard asks for in an included clause (or marks the clause `applicable: false` with a reason)"
            ),
            Need::OneOf(group) => format!(
                "{what}, as is every blank of its \"and/or\" group ({}); a release states at least one of them",
                group.join(", ")
            ),
            Need::Stated(stated) => format!(
                "{what}; it belongs with {}, which the specification states, so a release fills it too (or leaves that group out)",
                stated.join(", ")
            ),
            Need::When { decided } => {
                format!(
                    "{what}; {}",
                    condition_phrase(spec, &e.blank.required, decided)
                )
            }
        };
        out.push(
            Diagnostic::error("schema/empty-blank", message)
                .clauses([e.clause.id.clone()])
                .at(e.path.clone(), e.location),
        );
    }
    out
}

/// Why a `when:` blank is needed, in the finding's words.
fn condition_phrase(spec: &Spec, required: &Required, decided: bool) -> String {
    let choices = |c: &[String]| c.join(" or ");
    match required {
        Required::When(Condition::Is { path, choices: c }) if decided => format!(
            "a release fills it where {path} is {}, as it is here",
            choices(c)
        ),
        Required::When(Condition::Is { path, choices: c }) => format!(
            "a release fills it where {path} is {}; {path} is not stated, so it is needed (state {path} to decide)",
            choices(c)
        ),
        Required::When(Condition::IsNot { path, choices: c }) if decided => format!(
            "a release fills it unless {path} is {}, and here it is {}",
            choices(c),
            spec.text_at(path).unwrap_or_default()
        ),
        Required::When(Condition::IsNot { path, choices: c }) => format!(
            "a release fills it unless {path} is {}; {path} is not stated, so it is needed (state {path} to decide)",
            choices(c)
        ),
        Required::When(Condition::Stated(ids)) => format!(
            "the specification states {}, which this test judges, so a release fills it",
            ids.iter()
                .filter(|id| spec.includes(id))
                .cloned()
                .collect::<Vec<_>>()
                .join(", ")
        ),
        _ => "a release fills it".to_owned(),
    }
}
