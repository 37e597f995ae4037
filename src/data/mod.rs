//! Readers of gyro data files as test stations write them: CSV or TSV with a header row (quoted
//! cells, `;`, tab or `,` between cells, `#` comment lines, units in the header as `rate [deg/s]`,
//! several named channels, a decimal point or, when told, a decimal comma), and raw little-endian
//! f64/f32 sample files at a stated rate, memory-mapped. Every defect is a located error (line and
//! column, or sample index), never a poisoned number, and a sample budget bounds what a file may make
//! the program allocate.
//!
//! Memory: a CSV is streamed row by row and keeps one f64 per row of each numeric channel used (plus
//! the comment and gap positions); a raw file is mapped, not read into memory.

pub mod csv;
pub mod frames;
pub mod header;
pub mod number;
pub mod raw;
pub mod record;
pub mod time;

use std::fmt;

pub use frames::GapPolicy;
pub use number::Decimal;

/// The default sample budget: 2·10⁸ samples (1.6 GB as f64, 0.8 GB as f32).
pub const DEFAULT_SAMPLE_BUDGET: usize = 200_000_000;

/// A defect in a data file.
#[derive(Clone, Debug, PartialEq)]
pub enum DataError {
    /// The CSV file has no header line.
    NoHeader,
    /// Two header cells name the same column.
    DuplicateColumn { name: String },
    /// A requested column is not in the header.
    MissingColumn {
        name: String,
        available: Vec<String>,
    },
    /// No column was named and the file does not have exactly one numeric column.
    NoSampleColumn { numeric: Vec<String> },
    /// A line is not valid CSV (bad UTF-8, a quote left open).
    Syntax { line: u64, message: String },
    /// A row has more cells than the header.
    ExtraCells {
        line: u64,
        found: usize,
        expected: usize,
        /// The cells look like numbers written with a decimal comma.
        decimal_comma: bool,
    },
    /// A cell is empty or the line has too few cells.
    MissingCell { line: u64, column: String },
    /// A cell is not a number.
    NotANumber {
        line: u64,
        column: String,
        found: String,
    },
    /// A number written with a decimal comma where a decimal point is read.
    DecimalComma {
        line: u64,
        column: String,
        found: String,
    },
    /// A number written with a thousands separator.
    ThousandsSeparator {
        line: u64,
        column: String,
        found: String,
    },
    /// A header's unit is not a unit of the channel's quantity.
    BadUnit {
        column: String,
        unit: String,
        message: String,
    },
    /// A cell is NaN or infinite.
    NonFiniteCell {
        line: u64,
        column: String,
        found: String,
    },
    /// A raw sample is NaN or infinite.
    NonFiniteSample { index: usize },
    /// A raw file's length is not a whole number of samples.
    TruncatedSample { bytes: u64, width: usize },
    /// The file holds more samples than the budget.
    TooManySamples { found: u64, budget: usize },
    /// The time channel does not increase at this line.
    TimeNotIncreasing {
        line: u64,
        column: String,
        previous: f64,
        found: f64,
    },
    /// The time channel's step at this line differs from the record's median step by more than 1 %.
    TimeGap {
        line: u64,
        column: String,
        step_s: f64,
        expected_s: f64,
    },
    /// The time channel has fewer than two samples, so no sample rate follows.
    NoSampleRate { column: String },
    /// A frame counter cell is not a whole number in range.
    BadFrameCounter {
        line: u64,
        column: String,
        found: String,
    },
    /// The frame counter skips frames (dropped frames) at this line.
    FramesDropped {
        line: u64,
        column: String,
        previous: u64,
        found: u64,
        dropped: u64,
    },
    /// The frame counter repeats the previous frame at this line.
    FrameRepeated {
        line: u64,
        column: String,
        value: u64,
    },
    /// The frame counter goes back (and no modulus says it wrapped).
    FrameBackwards {
        line: u64,
        column: String,
        previous: u64,
        found: u64,
    },
}

impl fmt::Display for DataError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DataError::NoHeader => write!(f, "the CSV file is empty: it needs a header line"),
            DataError::DuplicateColumn { name } => {
                write!(f, "the header names the column `{name}` twice")
            }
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
            DataError::Syntax { line, message } => write!(f, "line {line}: {message}"),
            DataError::ExtraCells {
                line,
                found,
                expected,
                decimal_comma,
            } => {
                write!(
                    f,
                    "line {line}: {found} cells where the header has {expected}"
                )?;
                if *decimal_comma {
                    write!(
                        f,
                        " (numbers with a decimal comma? separate the cells with `;` or a tab and pass --decimal ,)"
                    )?;
                }
                Ok(())
            }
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
            DataError::DecimalComma {
                line,
                column,
                found,
            } => write!(
                f,
                "line {line}, column `{column}`: `{found}` has a decimal comma where a decimal point is expected (pass --decimal , to read it)"
            ),
            DataError::ThousandsSeparator {
                line,
                column,
                found,
            } => write!(
                f,
                "line {line}, column `{column}`: `{found}` has a thousands separator; write the number without one"
            ),
            DataError::BadUnit {
                column,
                unit,
                message,
            } => write!(f, "column `{column}`: unit `{unit}`: {message}"),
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
            DataError::TimeNotIncreasing {
                line,
                column,
                previous,
                found,
            } => write!(
                f,
                "line {line}, column `{column}`: time {found} s after {previous} s: the time channel must increase"
            ),
            DataError::TimeGap {
                line,
                column,
                step_s,
                expected_s,
            } => write!(
                f,
                "line {line}, column `{column}`: a time step of {step_s} s where the record's step is {expected_s} s (a gap in the record)"
            ),
            DataError::NoSampleRate { column } => write!(
                f,
                "the `{column}` column has fewer than two times, so it gives no sample rate: pass --sample-rate"
            ),
            DataError::BadFrameCounter {
                line,
                column,
                found,
            } => write!(
                f,
                "line {line}, column `{column}`: `{found}` is not a frame count (a whole number from 0, below --frame-modulus)"
            ),
            DataError::FramesDropped {
                line,
                column,
                previous,
                found,
                dropped,
            } => write!(
                f,
                "line {line}, column `{column}`: frame {found} follows frame {previous}: {dropped} frame(s) dropped (pass --gaps split or --gaps fill to read on)"
            ),
            DataError::FrameRepeated {
                line,
                column,
                value,
            } => write!(
                f,
                "line {line}, column `{column}`: frame {value} repeats the previous frame (pass --gaps split or --gaps fill to drop repeats)"
            ),
            DataError::FrameBackwards {
                line,
                column,
                previous,
                found,
            } => write!(
                f,
                "line {line}, column `{column}`: frame {found} follows frame {previous}: the counter goes back (if it wraps, pass --frame-modulus)"
            ),
        }
    }
}

impl std::error::Error for DataError {}

/// A data file that could not be read (exit 2) or holds bad data (exit 1).
#[derive(Debug)]
pub enum ReadError {
    Io(std::io::Error),
    Data(DataError),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::Io(e) => write!(f, "{e}"),
            ReadError::Data(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ReadError {}

impl From<DataError> for ReadError {
    fn from(e: DataError) -> ReadError {
        ReadError::Data(e)
    }
}

impl From<std::io::Error> for ReadError {
    fn from(e: std::io::Error) -> ReadError {
        ReadError::Io(e)
    }
}
