//! Readers of gyro data files: CSV with a header row, and raw little-endian f64/f32 sample files. Every
//! defect is a located error (line and column, or sample index), never a poisoned number, and a sample
//! budget bounds what a file may make the program allocate.

pub mod csv;
pub mod raw;

use std::fmt;

/// The default sample budget: 2·10⁸ samples (1.6 GB as f64, 0.8 GB as f32).
pub const DEFAULT_SAMPLE_BUDGET: usize = 200_000_000;

/// Samples as read: f32 files stay f32 so long records take half the memory.
#[derive(Clone, Debug, PartialEq)]
pub enum Samples {
    F64(Vec<f64>),
    F32(Vec<f32>),
}

impl Samples {
    pub fn len(&self) -> usize {
        match self {
            Samples::F64(v) => v.len(),
            Samples::F32(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The samples as f64, each multiplied by `factor` (a unit conversion to SI).
    pub fn to_f64_scaled(&self, factor: f64) -> Vec<f64> {
        match self {
            Samples::F64(v) => v.iter().map(|x| x * factor).collect(),
            Samples::F32(v) => v.iter().map(|&x| f64::from(x) * factor).collect(),
        }
    }
}

/// A defect in a data file.
#[derive(Clone, Debug, PartialEq)]
pub enum DataError {
    /// The CSV file has no header line.
    NoHeader,
    /// A requested column is not in the header.
    MissingColumn {
        name: String,
        available: Vec<String>,
    },
    /// No column was named and the file does not have exactly one numeric column.
    NoSampleColumn { numeric: Vec<String> },
    /// A cell is empty or the line has too few cells.
    MissingCell { line: usize, column: String },
    /// A cell is not a number.
    NotANumber {
        line: usize,
        column: String,
        found: String,
    },
    /// A cell is NaN or infinite.
    NonFiniteCell {
        line: usize,
        column: String,
        found: String,
    },
    /// A raw sample is NaN or infinite.
    NonFiniteSample { index: usize },
    /// A raw file's length is not a whole number of samples.
    TruncatedSample { bytes: u64, width: usize },
    /// The file holds more samples than the budget.
    TooManySamples { found: u64, budget: usize },
    /// The time column's step at this line differs from the record's median step by more than 1 %.
    TimeGap {
        line: usize,
        step_s: f64,
        expected_s: f64,
    },
    /// The time column does not increase, so no sample rate follows.
    NoSampleRate,
}

impl fmt::Display for DataError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DataError::NoHeader => write!(f, "the CSV file is empty: it needs a header line"),
            DataError::MissingColumn { name, available } => write!(
                f,
                "there is no column `{name}`; the header has: {}",
                available.join(", ")
            ),
            DataError::NoSampleColumn { numeric } if numeric.is_empty() => write!(
                f,
                "no column `rate` and no numeric column: name one with --column"
            ),
            DataError::NoSampleColumn { numeric } => write!(
                f,
                "no column `rate` and several numeric columns ({}): name one with --column",
                numeric.join(", ")
            ),
            DataError::MissingCell { line, column } => {
                write!(f, "line {line}, column `{column}`: the cell is empty")
            }
            DataError::NotANumber {
                line,
                column,
                found,
            } => write!(
                f,
                "line {line}, column `{column}`: `{found}` is not a number"
            ),
            DataError::NonFiniteCell {
                line,
                column,
                found,
            } => write!(
                f,
                "line {line}, column `{column}`: `{found}` is not a finite number"
            ),
            DataError::NonFiniteSample { index } => {
                write!(f, "sample {index} is not a finite number")
            }
            DataError::TruncatedSample { bytes, width } => write!(
                f,
                "the file has {bytes} bytes, not a whole number of {width}-byte samples"
            ),
            DataError::TooManySamples { found, budget } => write!(
                f,
                "the file holds {found} samples, more than the budget of {budget} (raise it with --max-samples)"
            ),
            DataError::TimeGap {
                line,
                step_s,
                expected_s,
            } => write!(
                f,
                "line {line}, column `time_s`: a time step of {step_s} s where the record's step is {expected_s} s (a gap in the record)"
            ),
            DataError::NoSampleRate => write!(
                f,
                "the `time_s` column does not increase, so it gives no sample rate: pass --sample-rate"
            ),
        }
    }
}

impl std::error::Error for DataError {}

/// The sample rate (Hz) of uniformly spaced times, from their mean step; a step more than 1 % off the
/// median step is a gap (the median, unlike the mean, is not moved by the gap itself).
/// `lines[i]` is the file line of `times[i]`, for the error.
pub fn sample_rate_from_times(times: &[f64], lines: &[usize]) -> Result<f64, DataError> {
    if times.len() < 2 {
        return Err(DataError::NoSampleRate);
    }
    let span = times[times.len() - 1] - times[0];
    let step = span / (times.len() - 1) as f64;
    if step.is_nan() || step <= 0.0 {
        return Err(DataError::NoSampleRate);
    }
    let mut steps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    for (i, w) in times.windows(2).enumerate() {
        let d = w[1] - w[0];
        if (d - median).abs() > 0.01 * median {
            return Err(DataError::TimeGap {
                line: lines.get(i + 1).copied().unwrap_or(0),
                step_s: d,
                expected_s: median,
            });
        }
    }
    Ok(1.0 / step)
}
