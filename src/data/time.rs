//! The time channel of a record: it must increase, and its steps give the sample rate. A step more
//! than 1 % off the median step is a gap (the median, unlike the mean, is not moved by the gap
//! itself). Also the map from a record's rows back to the file's lines, kept as the few places where
//! rows and lines part (comments, blank lines, filled frames), not one number per row.

use std::ops::Range;

use super::DataError;

/// Row index → file line, as breakpoints `(row, line, advancing)`: from `row` on, row r is on line
/// `line + (r − row)` if `advancing`, else on `line` (filled rows share the line of the frame after
/// the gap).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LineMap {
    breaks: Vec<(usize, u64, bool)>,
    rows: usize,
}

impl LineMap {
    /// Row `self.rows` is on `line`.
    pub fn push(&mut self, line: u64) {
        let row = self.rows;
        if self.breaks.last().is_none_or(|_| self.line(row) != line) {
            self.breaks.push((row, line, true));
        }
        self.rows += 1;
    }

    /// The next `count` rows are filled at `line` (the line of the frame that ends the gap).
    pub fn push_filled(&mut self, count: usize, line: u64) {
        if count > 0 {
            self.breaks.push((self.rows, line, false));
            self.rows += count;
        }
    }

    /// The file line of row `row`.
    pub fn line(&self, row: usize) -> u64 {
        let i = self.breaks.partition_point(|b| b.0 <= row);
        match i.checked_sub(1).map(|i| self.breaks[i]) {
            Some((start, line, true)) => line + (row - start) as u64,
            Some((_, line, false)) => line,
            None => 0,
        }
    }
}

/// The sample rate (Hz) of the times `times` (s, increasing), over the gap-free `segments`: the
/// number of steps within segments over their total span. `lines` locates a gap.
pub fn sample_rate(
    times: &[f64],
    segments: &[Range<usize>],
    lines: &LineMap,
    column: &str,
) -> Result<f64, DataError> {
    let steps = || {
        segments
            .iter()
            .flat_map(|s| (s.start + 1..s.end).map(|i| (i, times[i] - times[i - 1])))
    };
    let count = steps().count();
    if count == 0 {
        return Err(DataError::NoSampleRate {
            column: column.to_string(),
        });
    }
    let median = lower_median(|| steps().map(|s| s.1), count);
    if let Some((i, d)) = steps().find(|&(_, d)| (d - median).abs() > 0.01 * median) {
        return Err(DataError::TimeGap {
            line: lines.line(i),
            column: column.to_string(),
            step_s: d,
            expected_s: median,
        });
    }
    let span: f64 = segments
        .iter()
        .filter(|s| s.len() > 1)
        .map(|s| times[s.end - 1] - times[s.start])
        .sum();
    Ok(count as f64 / span)
}

/// The element of rank ⌊count/2⌋ (from 0) of `count` positive finite values, found by bisection on
/// their bit patterns (ordered like the values for positive floats): at most 64 passes over the
/// values and no copy of them.
fn lower_median<I: Iterator<Item = f64>>(values: impl Fn() -> I, count: usize) -> f64 {
    let rank = count / 2;
    let (mut lo, mut hi) = values().fold((u64::MAX, 0u64), |(lo, hi), v| {
        let b = v.to_bits();
        (lo.min(b), hi.max(b))
    });
    // invariant: fewer than rank + 1 values lie below lo, at least rank + 1 at or below hi
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        let at_or_below = values().filter(|v| v.to_bits() <= mid).count();
        if at_or_below > rank {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    f64::from_bits(lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(n: usize, first: u64) -> LineMap {
        let mut m = LineMap::default();
        for i in 0..n {
            m.push(first + i as u64);
        }
        m
    }

    #[test]
    fn maps_rows_to_lines() {
        let mut m = LineMap::default();
        m.push(2);
        m.push(3);
        m.push(5); // a comment on line 4
        m.push_filled(2, 6);
        m.push(6);
        m.push(7);
        let got: Vec<u64> = (0..7).map(|r| m.line(r)).collect();
        assert_eq!(got, [2, 3, 5, 6, 6, 6, 7]);
        assert!(m.breaks.len() <= 4);
    }

    #[test]
    fn median_by_bisection() {
        let v = [0.3, 0.1, 0.2, 0.5, 0.4];
        assert_eq!(lower_median(|| v.iter().copied(), 5), 0.3);
        let v = [2.0, 1.0, 1.0, 2.0];
        assert_eq!(lower_median(|| v.iter().copied(), 4), 2.0);
    }

    #[test]
    fn time_gaps_are_located() {
        let times = [0.0, 0.01, 0.02, 0.05, 0.06];
        let m = lines(5, 2);
        assert!(matches!(
            sample_rate(&times, std::slice::from_ref(&(0..5)), &m, "time_s"),
            Err(DataError::TimeGap { line: 5, .. })
        ));
        // split at the gap, the two pieces give the rate
        let r = sample_rate(&times, &[0..3, 3..5], &m, "time_s").unwrap();
        assert!((r - 100.0).abs() < 1e-9, "{r}");
        assert!(matches!(
            sample_rate(&[0.0], std::slice::from_ref(&(0..1)), &m, "t"),
            Err(DataError::NoSampleRate { .. })
        ));
    }
}
