//! CSV data files: a header line of column names, then one row per sample or measurement, cells
//! separated by commas. Lines starting with `#` are comments. Columns are parsed on demand, so a file
//! with text columns (`direction`) and numeric ones is read once.

use super::DataError;

/// A parsed CSV file: its header and its data lines (borrowed from the text).
#[derive(Clone, Debug)]
pub struct CsvTable<'a> {
    headers: Vec<String>,
    rows: Vec<(usize, &'a str)>,
}

/// Splits `text` into header and rows; more than `budget` rows is an error.
pub fn parse_csv(text: &str, budget: usize) -> Result<CsvTable<'_>, DataError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim_start().starts_with('#'));
    let (_, header) = lines.next().ok_or(DataError::NoHeader)?;
    if header.trim().is_empty() {
        return Err(DataError::NoHeader);
    }
    let headers = header.split(',').map(|h| h.trim().to_string()).collect();
    let mut rows = Vec::new();
    for row in lines {
        if rows.len() == budget {
            return Err(DataError::TooManySamples {
                found: budget as u64 + 1,
                budget,
            });
        }
        rows.push(row);
    }
    Ok(CsvTable { headers, rows })
}

impl<'a> CsvTable<'a> {
    pub fn headers(&self) -> &[String] {
        &self.headers
    }

    /// Number of data rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The file line number of each data row.
    pub fn lines(&self) -> Vec<usize> {
        self.rows.iter().map(|(l, _)| *l).collect()
    }

    pub fn has_column(&self, name: &str) -> bool {
        self.headers.iter().any(|h| h == name)
    }

    fn index(&self, name: &str) -> Result<usize, DataError> {
        self.headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| DataError::MissingColumn {
                name: name.to_string(),
                available: self.headers.clone(),
            })
    }

    /// The trimmed, non-empty cells of a column.
    pub fn texts(&self, name: &str) -> Result<Vec<&'a str>, DataError> {
        let idx = self.index(name)?;
        self.rows
            .iter()
            .map(|&(line, row)| {
                row.split(',')
                    .nth(idx)
                    .map(str::trim)
                    .filter(|c| !c.is_empty())
                    .ok_or_else(|| DataError::MissingCell {
                        line,
                        column: name.to_string(),
                    })
            })
            .collect()
    }

    /// The finite numbers of a column.
    pub fn numbers(&self, name: &str) -> Result<Vec<f64>, DataError> {
        let cells = self.texts(name)?;
        cells
            .iter()
            .zip(&self.rows)
            .map(|(cell, &(line, _))| match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(DataError::NonFiniteCell {
                    line,
                    column: name.to_string(),
                    found: cell.to_string(),
                }),
                Err(_) => Err(DataError::NotANumber {
                    line,
                    column: name.to_string(),
                    found: cell.to_string(),
                }),
            })
            .collect()
    }

    /// The column holding the samples: `explicit` if given, else `rate`, else the only numeric
    /// column other than `time_s` (judged by the first data row).
    pub fn sample_column(&self, explicit: Option<&str>) -> Result<String, DataError> {
        if let Some(name) = explicit {
            self.index(name)?;
            return Ok(name.to_string());
        }
        if self.has_column("rate") {
            return Ok("rate".to_string());
        }
        let first: Vec<&str> = self
            .rows
            .first()
            .map(|(_, r)| r.split(',').map(str::trim).collect())
            .unwrap_or_default();
        let numeric: Vec<String> = self
            .headers
            .iter()
            .enumerate()
            .filter(|(i, h)| {
                *h != "time_s" && first.get(*i).is_some_and(|c| c.parse::<f64>().is_ok())
            })
            .map(|(_, h)| h.clone())
            .collect();
        match numeric.as_slice() {
            [only] => Ok(only.clone()),
            _ => Err(DataError::NoSampleColumn { numeric }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locates_bad_cells() {
        let text = "time_s,rate,direction\n0,1.5,+\n0.1,,-\n0.2,abc,+\n0.3,NaN,+\n";
        let t = parse_csv(text, 100).unwrap();
        assert_eq!(t.len(), 4);
        assert_eq!(
            t.numbers("rate"),
            Err(DataError::MissingCell {
                line: 3,
                column: "rate".into()
            })
        );
        let t = parse_csv("rate\n1\nabc\n", 100).unwrap();
        assert!(matches!(
            t.numbers("rate"),
            Err(DataError::NotANumber { line: 3, .. })
        ));
        let t = parse_csv("rate\n1\nnan\n", 100).unwrap();
        assert!(matches!(
            t.numbers("rate"),
            Err(DataError::NonFiniteCell { line: 3, .. })
        ));
        assert!(matches!(
            t.numbers("x"),
            Err(DataError::MissingColumn { .. })
        ));
        assert!(matches!(
            parse_csv("rate\n1\n2\n", 1),
            Err(DataError::TooManySamples { .. })
        ));
    }

    #[test]
    fn picks_the_sample_column() {
        let t = parse_csv("time_s,omega\n0,1\n", 10).unwrap();
        assert_eq!(t.sample_column(None).unwrap(), "omega");
        let t = parse_csv("a,b\n0,1\n", 10).unwrap();
        assert!(matches!(
            t.sample_column(None),
            Err(DataError::NoSampleColumn { .. })
        ));
        assert_eq!(t.sample_column(Some("b")).unwrap(), "b");
    }

    #[test]
    fn time_gaps_are_located() {
        let times = [0.0, 0.01, 0.02, 0.05, 0.06];
        let lines = [2, 3, 4, 5, 6];
        assert!(matches!(
            super::super::sample_rate_from_times(&times, &lines),
            Err(DataError::TimeGap { line: 5, .. })
        ));
        let ok = super::super::sample_rate_from_times(&[0.0, 0.01, 0.02], &[2, 3, 4]).unwrap();
        assert!((ok - 100.0).abs() < 1e-9);
    }
}
