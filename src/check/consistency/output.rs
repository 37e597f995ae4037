//! Output capacity: the input rate limits fit the output, and the output data rate carries the
//! bandwidth.

use super::read::{cite, count, input_rate_limits, locate, quantity, range, scale_factor, show};
use crate::diagnostic::Diagnostic;
use crate::quantity::{Dimension, Unit, format_shortest, format_sig};
use crate::spec::{Filled, Spec};

/// 5.3.11 with the project bandwidth and data rate: sampling theorem, the data rate at least twice
/// the bandwidth.
pub fn data_rate(spec: &Spec) -> Vec<Diagnostic> {
    let (Some((bf, bandwidth)), Some((rf, rate))) = (
        quantity(spec, "X.5.3.11.bandwidth", "bandwidth"),
        quantity(spec, "X.5.5.6.data_rate", "data rate"),
    ) else {
        return Vec::new();
    };
    if rate.si() >= 2.0 * bandwidth.si() {
        return Vec::new();
    }
    let d = Diagnostic::error(
        "consistency/data-rate-below-nyquist",
        format!(
            "output data rate {rate} {} is below twice the bandwidth {bandwidth} {}: 2 × {bandwidth} = {}",
            cite(rf),
            cite(bf),
            show(2.0 * bandwidth.si(), &rate.unit)
        ),
    )
    .clauses(["5.3.11", "X.5.3.11.bandwidth", "X.5.5.6.data_rate"]);
    vec![locate(d, rf, &[(bf, "bandwidth")])]
}

/// One output's capacity: the largest rate it can express (rad/s), how that follows from the stated
/// values, and where they were stated.
struct Capacity<'a> {
    rate: f64,
    arithmetic: String,
    clauses: Vec<&'static str>,
    from: Vec<(&'a Filled, &'static str)>,
}

/// 5.3.1: every input rate limit within what the output can express (error otherwise: the gyro
/// cannot report the rates it is specified to measure).
fn over_capacity(spec: &Spec, capacity: Option<Capacity>) -> Vec<Diagnostic> {
    let Some(c) = capacity else {
        return Vec::new();
    };
    input_rate_limits(spec)
        .into_iter()
        .filter(|(_, q)| q.si().abs() > c.rate)
        .map(|(f, q)| {
            let d = Diagnostic::error(
                "consistency/output-capacity",
                format!(
                    "input rate limit {q} {} exceeds what the {} = {}",
                    cite(f),
                    c.arithmetic,
                    show(c.rate, &q.unit)
                ),
            )
            .clauses(std::iter::once("5.3.1").chain(c.clauses.iter().copied()));
            locate(d, f, &c.from)
        })
        .collect()
}

/// The unit dimension of a scale factor per output unit.
fn per(numerator: Dimension, output: Dimension) -> Option<Dimension> {
    numerator.checked_div(output)
}

/// 8.3 analog form: the larger swing end times the scale factor covers every input rate limit.
pub fn analog_swing(spec: &Spec) -> Vec<Diagnostic> {
    if spec.text_at("gyro.output") != Some("analog") {
        return Vec::new();
    }
    let capacity = (|| {
        let (sw_f, swing) = range(spec, "X.5.5.6.output_swing", "output swing")?;
        let volt = Unit::parse("V").ok()?.dimension();
        let (sf_f, sf) = scale_factor(spec, per(Dimension::ANGULAR_RATE, volt))?;
        let volts = swing.low.si().abs().max(swing.high.si().abs());
        Some(Capacity {
            rate: volts * sf.si_difference().abs(),
            arithmetic: format!(
                "analog output can express: swing {swing} {} × scale factor {sf} {}",
                cite(sw_f),
                cite(sf_f)
            ),
            clauses: vec!["5.3.2", "X.5.5.6.output_swing"],
            from: vec![(sw_f, "output swing"), (sf_f, "5.3.2 scale factor")],
        })
    })();
    over_capacity(spec, capacity)
}

/// The largest magnitude of a signed word of `bits` (two's complement): 2^(bits−1) − 1 LSB.
fn word_range(bits: f64) -> Option<f64> {
    ((2.0..=64.0).contains(&bits) && bits.fract() == 0.0).then(|| 2f64.powf(bits - 1.0) - 1.0)
}

/// 8.3 digital form: a rate word holds at most (2^(w−1) − 1) LSB, so the word range times the LSB
/// rate covers every input rate limit. An angle word (whole angle, S0 in angle per LSB) is read as
/// the change of the accumulated angle per output interval, which must stay within the signed word
/// range for the reader to unwrap it: (2^(w−1) − 1) LSB × S0 × data rate.
pub fn digital_word(spec: &Spec) -> Vec<Diagnostic> {
    if spec.text_at("gyro.output") != Some("digital") {
        return Vec::new();
    }
    let capacity = (|| {
        let (wf, bits) = count(spec, "X.5.5.6.word_length", "word length")?;
        let lsb = word_range(bits)?;
        let exponent = format_shortest(bits - 1.0);
        if let Some((sf_f, sf)) = scale_factor(spec, per(Dimension::ANGULAR_RATE, Dimension::COUNT))
        {
            return Some(Capacity {
                rate: lsb * sf.si_difference().abs(),
                arithmetic: format!(
                    "{}-bit digital rate word {} can express: (2^{exponent} − 1) LSB × scale factor {sf} {}",
                    format_shortest(bits),
                    cite(wf),
                    cite(sf_f)
                ),
                clauses: vec!["5.3.2", "X.5.5.6.word_length"],
                from: vec![(wf, "word length"), (sf_f, "5.3.2 scale factor")],
            });
        }
        let (sf_f, sf) = scale_factor(spec, per(Dimension::ANGLE, Dimension::COUNT))?;
        let (rf, rate) = quantity(spec, "X.5.5.6.data_rate", "data rate")?;
        Some(Capacity {
            rate: lsb * sf.si_difference().abs() * rate.si(),
            arithmetic: format!(
                "{}-bit angle word {} can carry from one output sample to the next: (2^{exponent} − 1) LSB × scale factor {sf} {} × data rate {rate} {}",
                format_shortest(bits),
                cite(wf),
                cite(sf_f),
                cite(rf)
            ),
            clauses: vec!["5.3.2", "X.5.5.6.word_length", "X.5.5.6.data_rate"],
            from: vec![
                (wf, "word length"),
                (sf_f, "5.3.2 scale factor"),
                (rf, "data rate"),
            ],
        })
    })();
    over_capacity(spec, capacity)
}

/// 8.3 frequency and incremental-angle (pulse) forms: the pulse rate is at most 1/T for the shortest
/// waveform period T of 5.5.6 (Figure 2), so 1/T times the angle per pulse covers every input rate
/// limit. A frequency scale factor in (deg/s)/Hz is that angle per pulse.
pub fn pulse_rate(spec: &Spec) -> Vec<Diagnostic> {
    let output = spec.text_at("gyro.output");
    if !matches!(output, Some("frequency" | "incremental-angle")) {
        return Vec::new();
    }
    let capacity = (|| {
        let (tf, period) = quantity(spec, "5.5.6", "T waveform period minimum")?;
        let t = period.si_difference();
        if t <= 0.0 {
            return None;
        }
        let per_pulse = if output == Some("frequency") {
            Some(Dimension::ANGLE)
        } else {
            per(Dimension::ANGLE, Dimension::COUNT)
        };
        let (sf_f, sf) = scale_factor(spec, per_pulse)?;
        Some(Capacity {
            rate: sf.si_difference().abs() / t,
            arithmetic: format!(
                "pulse output can express: maximum pulse rate 1/T = 1/{period} {} = {} Hz × angle per pulse {sf} {}",
                cite(tf),
                format_sig(1.0 / t, 3),
                cite(sf_f)
            ),
            clauses: vec!["5.3.2", "5.5.6"],
            from: vec![
                (tf, "5.5.6 T waveform period minimum"),
                (sf_f, "5.3.2 scale factor"),
            ],
        })
    })();
    over_capacity(spec, capacity)
}
