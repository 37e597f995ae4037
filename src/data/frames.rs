//! A frame counter channel: the gyro word's sequence number, one more per frame (modulo its range
//! when it wraps). A jump is a dropped stretch of frames, an equal count a repeated frame, anything
//! else a counter that goes back. What a record does with them is its [`GapPolicy`].

use super::DataError;

/// What to do where frames are dropped or repeated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GapPolicy {
    /// The first gap is an error naming its line.
    #[default]
    Error,
    /// The record is cut into gap-free segments at each dropped stretch; repeated frames are dropped.
    Split,
    /// Dropped frames are filled by linear interpolation between their neighbours; repeated frames
    /// are dropped.
    Fill,
}

/// The frame counter channel of a record.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FrameCounter {
    /// Its column.
    pub column: String,
    /// The count after which it wraps to 0 (65536 for a 16-bit counter), if it wraps.
    pub modulus: Option<u64>,
    /// What to do at a gap.
    pub policy: GapPolicy,
}

/// How one frame follows the previous one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// The next frame.
    Next,
    /// The same frame again.
    Repeat,
    /// `k` frames are missing before this one.
    Dropped(u64),
}

impl FrameCounter {
    /// The count in `cell` at `line`: a whole number from 0, below the modulus.
    pub fn parse(&self, cell: &str, line: u64) -> Result<u64, DataError> {
        let bad = || DataError::BadFrameCounter {
            line,
            column: self.column.clone(),
            found: cell.to_string(),
        };
        // counters are written as integers, sometimes as `12.0` by a float formatter
        let v = match cell.parse::<u64>() {
            Ok(v) => v,
            Err(_) => match cell.parse::<f64>() {
                Ok(f) if f >= 0.0 && f.fract() == 0.0 && f < 2f64.powi(53) => f as u64,
                _ => return Err(bad()),
            },
        };
        if self.modulus.is_some_and(|m| v >= m) {
            return Err(bad());
        }
        Ok(v)
    }

    /// How `found` follows `previous` at `line`; a counter that goes back is an error.
    pub fn step(&self, previous: u64, found: u64, line: u64) -> Result<Step, DataError> {
        let ahead = match self.modulus {
            Some(m) => (found + m - previous) % m,
            None if found >= previous => found - previous,
            None => {
                return Err(DataError::FrameBackwards {
                    line,
                    column: self.column.clone(),
                    previous,
                    found,
                });
            }
        };
        Ok(match ahead {
            0 => Step::Repeat,
            1 => Step::Next,
            k => Step::Dropped(k - 1),
        })
    }

    /// The error of a gap (a repeat or a dropped stretch) under [`GapPolicy::Error`].
    pub fn gap_error(&self, step: Step, previous: u64, found: u64, line: u64) -> DataError {
        match step {
            Step::Repeat => DataError::FrameRepeated {
                line,
                column: self.column.clone(),
                value: found,
            },
            Step::Next | Step::Dropped(_) => DataError::FramesDropped {
                line,
                column: self.column.clone(),
                previous,
                found,
                dropped: match step {
                    Step::Dropped(k) => k,
                    _ => 0,
                },
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn counter(modulus: Option<u64>) -> FrameCounter {
        FrameCounter {
            column: "frame".into(),
            modulus,
            policy: GapPolicy::Error,
        }
    }

    #[test]
    fn steps_wrap_and_gaps() {
        let c = counter(Some(65536));
        assert_eq!(c.step(65535, 0, 9), Ok(Step::Next));
        assert_eq!(c.step(65534, 1, 9), Ok(Step::Dropped(2)));
        assert_eq!(c.step(7, 7, 9), Ok(Step::Repeat));
        // a wrapping counter cannot go back: 5 after 7 is 65533 frames dropped
        assert_eq!(c.step(7, 5, 9), Ok(Step::Dropped(65533)));
        let c = counter(None);
        assert_eq!(c.step(3, 4, 2), Ok(Step::Next));
        assert_eq!(c.step(3, 6, 2), Ok(Step::Dropped(2)));
        assert!(matches!(
            c.step(3, 2, 5),
            Err(DataError::FrameBackwards { line: 5, .. })
        ));
        assert_eq!(c.parse("12", 1), Ok(12));
        assert_eq!(c.parse("12.0", 1), Ok(12));
        assert!(c.parse("-1", 1).is_err());
        assert!(c.parse("1.5", 1).is_err());
        assert!(counter(Some(16)).parse("16", 1).is_err());
    }
}
