//! 12.15 transfer function test against 5.3.11: the table oscillation frequencies reach past the
//! bandwidth, where the limit figure's gain and phase bounds bite.

use crate::check::consistency::read::{cite, locate, quantity, range};
use crate::diagnostic::Diagnostic;
use crate::spec::Spec;

/// The highest 12.15.3 test frequency (X.12.15.frequencies) above the bandwidth (X.5.3.11.bandwidth).
pub fn frequencies(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((ff, band)), Some((bf, bandwidth))) = (
        range(spec, "X.12.15.frequencies", "test frequency range"),
        quantity(spec, "X.5.3.11.bandwidth", "bandwidth"),
    ) else {
        return Vec::new();
    };
    if band.high.si() > bandwidth.si() {
        return Vec::new();
    }
    let d = Diagnostic::error(
        "testability/transfer-function-frequencies",
        format!(
            "the 12.15.3 test frequencies {band} {} stop at or below the bandwidth {bandwidth} {}: the test shows nothing of the response at the bandwidth and beyond ({} ≤ {bandwidth})",
            cite(ff),
            cite(bf),
            band.high,
        ),
    )
    .clauses(["12.15.3", "5.3.11", "X.12.15.frequencies", "X.5.3.11.bandwidth"]);
    vec![locate(d, ff, &[(bf, "bandwidth")])]
}
