//! A gyro record from a CSV file: the rate channel, and when asked the time channel (which must
//! increase and gives the sample rate) and the frame counter (which finds dropped and repeated
//! frames), read in one streamed pass that keeps one f64 per row of each numeric channel used.

use std::ops::Range;

use super::csv::{CsvRows, Row};
use super::frames::{FrameCounter, GapPolicy, Step};
use super::time::{LineMap, sample_rate};
use super::{DataError, ReadError};
use crate::quantity::{Dimension, Unit};

/// Which channels of the file make the record.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RecordSpec {
    /// The rate channel; `None` takes `rate`, else the only numeric column other than the time and
    /// frame channels (judged by the first row).
    pub rate: Option<String>,
    /// Read the time channel (the named column, else `time_s` or `time`) and take the sample rate
    /// from it.
    pub time: Option<Option<String>>,
    /// The frame counter channel, if the file has one to check.
    pub frames: Option<FrameCounter>,
}

/// The time channel as read, in s.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeChannel {
    /// Its column label.
    pub column: String,
    /// The times, s (one per row of the record, filled rows interpolated).
    pub times: Vec<f64>,
}

/// The rate channel and what came with it.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    /// The samples in the file's unit.
    pub rate: Vec<f64>,
    /// The rate column's label.
    pub rate_column: String,
    /// The unit in the rate column's header, if written.
    pub unit: Option<String>,
    /// The time channel, when asked for.
    pub time: Option<TimeChannel>,
    /// Gap-free stretches of the record (one for a record without gaps).
    pub segments: Vec<Range<usize>>,
    /// Frames filled by interpolation.
    pub filled: u64,
    /// Repeated frames dropped.
    pub repeated: u64,
    /// Row → file line.
    pub lines: LineMap,
}

impl Record {
    /// Reads the record `spec` names from `rows`.
    pub fn read(mut rows: CsvRows, spec: &RecordSpec) -> Result<Record, ReadError> {
        let header = rows.header().clone();
        let time = match &spec.time {
            None => None,
            Some(Some(name)) => Some(header.index(name)?),
            Some(None) => Some(
                header
                    .find("time_s")
                    .or_else(|| header.find("time"))
                    .ok_or_else(|| header.index("time_s").unwrap_err())?,
            ),
        };
        let time_factor = match time {
            Some(i) => unit_factor(&header.columns()[i], Dimension::TIME)?,
            None => 1.0,
        };
        let frame = spec
            .frames
            .as_ref()
            .map(|f| header.index(&f.column))
            .transpose()?;
        let rate = match &spec.rate {
            Some(name) => header.index(name)?,
            None => match header.find("rate") {
                Some(i) => i,
                None => {
                    let first = rows.first()?;
                    let numeric: Vec<usize> = (0..header.len())
                        .filter(|&i| {
                            Some(i) != time
                                && Some(i) != frame
                                && !matches!(header.columns()[i].name.as_str(), "time_s" | "time")
                                && first.as_ref().is_some_and(|r| r.is_number(i))
                        })
                        .collect();
                    match numeric.as_slice() {
                        [only] => *only,
                        _ => {
                            return Err(ReadError::Data(DataError::NoSampleColumn {
                                numeric: numeric
                                    .iter()
                                    .map(|&i| header.columns()[i].label.clone())
                                    .collect(),
                            }));
                        }
                    }
                }
            },
        };
        let column = &header.columns()[rate];
        let mut reader = Reader {
            record: Record {
                rate: Vec::new(),
                rate_column: column.label.clone(),
                unit: column.unit.clone(),
                time: time.map(|i| TimeChannel {
                    column: header.columns()[i].label.clone(),
                    times: Vec::new(),
                }),
                segments: Vec::new(),
                filled: 0,
                repeated: 0,
                lines: LineMap::default(),
            },
            rate,
            time,
            time_factor,
            frames: spec.frames.as_ref().zip(frame),
            previous_frame: None,
            segment_start: 0,
            budget: rows.budget(),
        };
        while let Some(row) = rows.next_row()? {
            reader.row(&row)?;
        }
        Ok(reader.finish())
    }

    /// The sample rate (Hz) from the time channel, over the gap-free segments.
    pub fn sample_rate(&self) -> Option<Result<f64, DataError>> {
        self.time
            .as_ref()
            .map(|t| sample_rate(&t.times, &self.segments, &self.lines, &t.column))
    }
}

/// The SI factor of a column's header unit (1 without one: the channel's SI unit).
fn unit_factor(column: &super::header::Column, dimension: Dimension) -> Result<f64, DataError> {
    match &column.unit {
        None => Ok(1.0),
        Some(u) => Unit::parse_for(u, dimension)
            .map(|u| u.si_factor())
            .map_err(|e| DataError::BadUnit {
                column: column.label.clone(),
                unit: u.clone(),
                message: e.to_string(),
            }),
    }
}

/// The state of one streamed read.
struct Reader<'a> {
    record: Record,
    rate: usize,
    time: Option<usize>,
    time_factor: f64,
    frames: Option<(&'a FrameCounter, usize)>,
    previous_frame: Option<u64>,
    segment_start: usize,
    budget: usize,
}

impl Reader<'_> {
    fn row(&mut self, row: &Row<'_>) -> Result<(), DataError> {
        let line = row.line();
        let rate = row.number(self.rate)?;
        let time = match self.time {
            Some(i) => Some(row.number(i)? * self.time_factor),
            None => None,
        };
        if let Some((counter, i)) = self.frames {
            let found = counter.parse(row.text(i)?, line)?;
            if let Some(previous) = self.previous_frame.replace(found) {
                let step = counter.step(previous, found, line)?;
                match (step, counter.policy) {
                    (Step::Next, _) => {}
                    (_, GapPolicy::Error) => {
                        return Err(counter.gap_error(step, previous, found, line));
                    }
                    (Step::Repeat, _) => {
                        self.record.repeated += 1;
                        return Ok(());
                    }
                    (Step::Dropped(_), GapPolicy::Split) => self.cut(),
                    (Step::Dropped(k), GapPolicy::Fill) => self.fill(k, rate, time, line)?,
                }
            }
        }
        if let (Some(t), Some(ch)) = (time, &self.record.time)
            && let Some(&previous) = ch.times.last()
            && t <= previous
        {
            return Err(DataError::TimeNotIncreasing {
                line,
                column: ch.column.clone(),
                previous,
                found: t,
            });
        }
        self.push(rate, time);
        self.record.lines.push(line);
        Ok(())
    }

    fn push(&mut self, rate: f64, time: Option<f64>) {
        self.record.rate.push(rate);
        if let (Some(t), Some(ch)) = (time, self.record.time.as_mut()) {
            ch.times.push(t);
        }
    }

    /// Ends the current segment before the next row.
    fn cut(&mut self) {
        let end = self.record.rate.len();
        if end > self.segment_start {
            self.record.segments.push(self.segment_start..end);
        }
        self.segment_start = end;
    }

    /// `k` rows between the last row and (`rate`, `time`), interpolated linearly.
    fn fill(&mut self, k: u64, rate: f64, time: Option<f64>, line: u64) -> Result<(), DataError> {
        let have = self.record.rate.len() as u64;
        if k > (self.budget as u64).saturating_sub(have) || k > (1 << 32) {
            return Err(DataError::TooManySamples {
                found: have + k,
                budget: self.budget.min(1 << 32),
            });
        }
        let r0 = *self.record.rate.last().unwrap_or(&rate);
        let t0 = self
            .record
            .time
            .as_ref()
            .and_then(|c| c.times.last().copied());
        for j in 1..=k {
            let f = j as f64 / (k + 1) as f64;
            let t = time.zip(t0).map(|(t, t0)| t0 + (t - t0) * f);
            self.push(r0 + (rate - r0) * f, t);
        }
        self.record.lines.push_filled(k as usize, line);
        self.record.filled += k;
        Ok(())
    }

    fn finish(mut self) -> Record {
        self.cut();
        self.record
    }
}

#[cfg(test)]
mod tests {
    use super::super::csv::CsvOptions;
    use super::*;

    fn read(text: &'static str, spec: &RecordSpec) -> Result<Record, DataError> {
        let rows = CsvRows::new(text.as_bytes(), CsvOptions::new(1000)).map_err(|e| match e {
            ReadError::Data(d) => d,
            ReadError::Io(e) => panic!("{e}"),
        })?;
        Record::read(rows, spec).map_err(|e| match e {
            ReadError::Data(d) => d,
            ReadError::Io(e) => panic!("{e}"),
        })
    }

    fn frames(policy: GapPolicy) -> RecordSpec {
        RecordSpec {
            rate: None,
            time: Some(None),
            frames: Some(FrameCounter {
                column: "frame".into(),
                modulus: Some(8),
                policy,
            }),
        }
    }

    const GAPPY: &str = "frame,time [ms],gyro [deg/s],status\n6,0,1,ok\n7,10,2,ok\n# resync\n2,40,5,ok\n2,40,5,dup\n3,50,6,ok\n";

    #[test]
    fn picks_channels_and_units() {
        let r = read(
            "time [ms],gyro [deg/s],temp [degC]\n0,1,20\n10,2,20\n",
            &RecordSpec {
                rate: Some("gyro".into()),
                time: Some(None),
                frames: None,
            },
        )
        .unwrap();
        assert_eq!(r.rate, [1.0, 2.0]);
        assert_eq!(r.unit.as_deref(), Some("deg/s"));
        assert_eq!(r.time.as_ref().unwrap().times, [0.0, 0.01]);
        assert!((r.sample_rate().unwrap().unwrap() - 100.0).abs() < 1e-9);
        let r = read("time_s,omega\n0,1\n", &RecordSpec::default()).unwrap();
        assert_eq!(r.rate_column, "omega");
        assert!(matches!(
            read("a,b\n0,1\n", &RecordSpec::default()),
            Err(DataError::NoSampleColumn { .. })
        ));
        assert!(matches!(
            read(
                "time [furlong],rate\n0,1\n",
                &RecordSpec {
                    time: Some(None),
                    ..Default::default()
                }
            ),
            Err(DataError::BadUnit { .. })
        ));
    }

    #[test]
    fn time_must_increase() {
        assert_eq!(
            read(
                "time_s,rate\n0,1\n0.1,1\n0.1,1\n",
                &RecordSpec {
                    time: Some(None),
                    ..Default::default()
                }
            ),
            Err(DataError::TimeNotIncreasing {
                line: 4,
                column: "time_s".into(),
                previous: 0.1,
                found: 0.1
            })
        );
    }

    #[test]
    fn frame_gaps_error_split_or_fill() {
        // 7 → 2 modulo 8 drops frames 0 and 1, on line 5
        assert_eq!(
            read(GAPPY, &frames(GapPolicy::Error)),
            Err(DataError::FramesDropped {
                line: 5,
                column: "frame".into(),
                previous: 7,
                found: 2,
                dropped: 2
            })
        );
        let split = read(GAPPY, &frames(GapPolicy::Split)).unwrap();
        assert_eq!(split.rate, [1.0, 2.0, 5.0, 6.0]);
        assert_eq!(split.segments, [0..2, 2..4]);
        assert_eq!(split.repeated, 1);
        assert!((split.sample_rate().unwrap().unwrap() - 100.0).abs() < 1e-9);
        let fill = read(GAPPY, &frames(GapPolicy::Fill)).unwrap();
        assert_eq!(fill.rate, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        // interpolated times: within an ulp or two of the 10 ms grid
        let times = &fill.time.as_ref().unwrap().times;
        for (t, want) in times.iter().zip([0.0, 0.01, 0.02, 0.03, 0.04, 0.05]) {
            assert!((t - want).abs() <= 4.0 * f64::EPSILON * 0.05, "{times:?}");
        }
        assert_eq!((fill.filled, fill.repeated), (2, 1));
        assert_eq!(fill.segments, vec![0..6]);
        let lines: Vec<u64> = (0..6).map(|r| fill.lines.line(r)).collect();
        assert_eq!(lines, [2, 3, 5, 5, 5, 7]);
        assert!(matches!(
            read(
                "frame,rate\n1,0\n1,0\n",
                &RecordSpec {
                    frames: Some(FrameCounter {
                        column: "frame".into(),
                        modulus: None,
                        policy: GapPolicy::Error
                    }),
                    ..Default::default()
                }
            ),
            Err(DataError::FrameRepeated {
                line: 3,
                value: 1,
                ..
            })
        ));
    }
}
