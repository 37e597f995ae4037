//! The statistic qualifier of a blank, as in IEEE 1431-2004 5.3.2.1.1 "[maximum, 1σ, …]", 5.3.2.1.3
//! "[maximum spread, 1σ, …]" and 5.3.3.1.1 b) "[peak-to-peak, 1σ, …]".

use std::fmt;
use std::str::FromStr;

use super::error::QuantityError;
use super::suggest;

/// How a stated limit is to be read.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Statistic {
    Maximum,
    Minimum,
    Typical,
    Mean,
    OneSigma,
    TwoSigma,
    ThreeSigma,
    PeakToPeak,
    Rms,
    /// The largest difference between repeated measurements (5.3.2.1.3, 5.3.4.2).
    MaximumSpread,
}

/// Canonical spelling and the other accepted spellings, after normalization (lower case, blanks and
/// underscores as "-", "σ" as "sigma").
const SPELLINGS: [(Statistic, &str, &[&str]); 10] = [
    (Statistic::Maximum, "maximum", &["max"]),
    (Statistic::Minimum, "minimum", &["min"]),
    (Statistic::Typical, "typical", &["typ"]),
    (Statistic::Mean, "mean", &["average", "avg"]),
    (
        Statistic::OneSigma,
        "1-sigma",
        &["1sigma", "one-sigma", "sigma"],
    ),
    (Statistic::TwoSigma, "2-sigma", &["2sigma", "two-sigma"]),
    (Statistic::ThreeSigma, "3-sigma", &["3sigma", "three-sigma"]),
    (
        Statistic::PeakToPeak,
        "peak-to-peak",
        &["p-p", "pk-pk", "peak-peak", "ptp"],
    ),
    (Statistic::Rms, "rms", &["root-mean-square"]),
    (Statistic::MaximumSpread, "maximum-spread", &["max-spread"]),
];

impl Statistic {
    /// Parses "maximum", "1σ", "1 sigma", "1-sigma", "p-p", "peak to peak", "RMS", "maximum spread".
    pub fn parse(s: &str) -> Result<Statistic, QuantityError> {
        let key = normalize(s);
        SPELLINGS
            .iter()
            .find(|(_, canonical, aliases)| *canonical == key || aliases.contains(&key.as_str()))
            .map(|(stat, _, _)| *stat)
            .ok_or_else(|| QuantityError::UnknownStatistic {
                found: s.trim().to_string(),
                suggestion: suggest::closest(
                    &key,
                    SPELLINGS.iter().flat_map(|(_, canonical, aliases)| {
                        std::iter::once((*canonical, *canonical))
                            .chain(aliases.iter().map(|a| (*a, *canonical)))
                    }),
                ),
            })
    }

    /// The canonical ASCII spelling: "maximum", "1-sigma", "peak-to-peak", "rms", "maximum-spread".
    pub fn canonical(&self) -> &'static str {
        SPELLINGS
            .iter()
            .find(|(stat, _, _)| stat == self)
            .map_or("", |(_, canonical, _)| canonical)
    }

    /// Every statistic, in a fixed order.
    pub fn all() -> impl Iterator<Item = Statistic> {
        SPELLINGS.iter().map(|(stat, _, _)| *stat)
    }
}

/// Lower case; runs of blanks, underscores and hyphens as one "-"; "σ" as "sigma" ("1σ" → "1sigma",
/// "1 σ" → "1-sigma").
fn normalize(s: &str) -> String {
    let mut out = String::new();
    let mut pending_dash = false;
    for c in s.trim().chars() {
        if c.is_whitespace() || c == '_' || c == '-' {
            pending_dash = !out.is_empty();
            continue;
        }
        if pending_dash {
            out.push('-');
            pending_dash = false;
        }
        if c == 'σ' || c == 'Σ' {
            out.push_str("sigma");
        } else {
            out.extend(c.to_lowercase());
        }
    }
    out
}

impl fmt::Display for Statistic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.canonical())
    }
}

impl FromStr for Statistic {
    type Err = QuantityError;

    fn from_str(s: &str) -> Result<Statistic, QuantityError> {
        Statistic::parse(s)
    }
}
