//! CSV and TSV data files, read through the `csv` crate: a header row (see [`super::header`]), then
//! one row per sample or measurement. Cells may be quoted; the separator is `,`, `;` or a tab (given,
//! or taken from the header line: a tab if it has one, else `;` if it has one, else `,`); lines
//! starting with `#` are comments and blank lines are skipped. Rows are streamed: one row is in
//! memory at a time, and the caller keeps what it needs of it.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::io::Read;
use std::rc::Rc;

use super::header::Header;
use super::number::{CellFault, Decimal, parse_number};
use super::{DataError, ReadError};

/// How to read a CSV file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CsvOptions {
    /// The cell separator; `None` takes it from the header line.
    pub delimiter: Option<u8>,
    /// The decimal separator of the numbers.
    pub decimal: Decimal,
    /// The most data rows to read.
    pub budget: usize,
}

impl CsvOptions {
    /// Comma-separated (or as the header line shows), decimal point, at most `budget` rows.
    pub fn new(budget: usize) -> CsvOptions {
        CsvOptions {
            delimiter: None,
            decimal: Decimal::Point,
            budget,
        }
    }
}

/// Bytes read ahead to find the header line for the separator.
const SNIFF: usize = 1 << 16;

/// The separator of the first line that is neither blank nor a comment: a tab if it has one, else `;`
/// if it has one, else `,` (quoted text ignored).
pub fn sniff_delimiter(head: &[u8]) -> u8 {
    let line = head
        .split(|&b| b == b'\n')
        .map(|l| l.strip_prefix(b"\xef\xbb\xbf").unwrap_or(l))
        .find(|l| {
            let t = l.trim_ascii();
            !t.is_empty() && !t.starts_with(b"#")
        })
        .unwrap_or_default();
    let mut quoted = false;
    let (mut tabs, mut semicolons) = (0, 0);
    for &b in line {
        match b {
            b'"' => quoted = !quoted,
            b'\t' if !quoted => tabs += 1,
            b';' if !quoted => semicolons += 1,
            _ => {}
        }
    }
    if tabs > 0 {
        b'\t'
    } else if semicolons > 0 {
        b';'
    } else {
        b','
    }
}

/// Bytes of recently read input kept to turn a record's byte offset into its line (the `csv`
/// crate's own line count skips comment and blank lines); well above the parser's 8 KiB buffer.
const KEPT: usize = 1 << 18;

/// The file lines of the bytes a [`Lines`] reader has passed on: the chunks still kept, and a cursor
/// that moves forward only, as record offsets do.
#[derive(Default)]
struct LineIndex {
    /// (offset of the chunk's first byte, the chunk).
    chunks: VecDeque<(u64, Vec<u8>)>,
    kept: usize,
    end: u64,
    /// Byte offset and the number of newlines before it.
    cursor: (u64, u64),
}

impl LineIndex {
    fn push(&mut self, bytes: &[u8]) {
        self.chunks.push_back((self.end, bytes.to_vec()));
        self.end += bytes.len() as u64;
        self.kept += bytes.len();
        while self.kept > KEPT && self.chunks.len() > 2 {
            if let Some((_, c)) = self.chunks.pop_front() {
                self.kept -= c.len();
            }
        }
    }

    /// The byte at `offset`, if still kept.
    fn byte(&self, offset: u64) -> Option<u8> {
        let i = self
            .chunks
            .partition_point(|c| c.0 <= offset)
            .checked_sub(1)?;
        let (start, chunk) = &self.chunks[i];
        chunk.get((offset - start) as usize).copied()
    }

    /// The line (from 1) of the first data line at or after byte `offset`: the `csv` crate places a
    /// record where its reading began, before the comment and blank lines it skipped.
    fn record_line(&mut self, mut offset: u64) -> u64 {
        loop {
            let mut end = offset;
            while let Some(b) = self.byte(end) {
                if b == b'\n' {
                    break;
                }
                end += 1;
            }
            let first = self.byte(offset);
            let blank = end == offset || (end == offset + 1 && first == Some(b'\r'));
            if (blank || first == Some(b'#')) && self.byte(end).is_some() {
                offset = end + 1;
            } else {
                return self.line(offset);
            }
        }
    }

    /// The line (from 1) of byte `offset`, at or after the cursor.
    fn line(&mut self, offset: u64) -> u64 {
        let (mut at, mut newlines) = self.cursor;
        for (start, chunk) in &self.chunks {
            let chunk_end = start + chunk.len() as u64;
            if chunk_end <= at || *start >= offset {
                continue;
            }
            let from = (at.max(*start) - start) as usize;
            let to = (offset.min(chunk_end) - start) as usize;
            newlines += chunk[from..to].iter().filter(|&&b| b == b'\n').count() as u64;
            at = offset.min(chunk_end);
        }
        self.cursor = (at, newlines);
        newlines + 1
    }
}

/// A reader that records what it passes on in a [`LineIndex`].
struct Lines<R> {
    inner: R,
    index: Rc<RefCell<LineIndex>>,
}

impl<R: Read> Read for Lines<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.index.borrow_mut().push(&buf[..n]);
        Ok(n)
    }
}

/// A CSV file being read row by row.
pub struct CsvRows {
    reader: csv::Reader<Box<dyn Read>>,
    index: Rc<RefCell<LineIndex>>,
    /// The line of the current record.
    line: u64,
    header: Header,
    record: csv::ByteRecord,
    /// The first data row, read ahead by [`CsvRows::first`].
    held: bool,
    delimiter: u8,
    decimal: Decimal,
    rows: usize,
    budget: usize,
}

/// One data row: its line in the file and its cells.
pub struct Row<'a> {
    line: u64,
    record: &'a csv::ByteRecord,
    header: &'a Header,
    decimal: Decimal,
}

impl CsvRows {
    /// Reads the header of `source`; `options.delimiter` (or the header line) gives the separator.
    pub fn new(mut source: impl Read + 'static, options: CsvOptions) -> Result<CsvRows, ReadError> {
        let mut head = Vec::with_capacity(SNIFF);
        (&mut source).take(SNIFF as u64).read_to_end(&mut head)?;
        let delimiter = options.delimiter.unwrap_or_else(|| sniff_delimiter(&head));
        if delimiter == b',' && options.decimal == Decimal::Comma {
            return Err(ReadError::Data(DataError::Syntax {
                line: 1,
                message: "the cells are separated by `,`, which cannot also be the decimal separator: pass --delimiter ';' (or tab)".to_string(),
            }));
        }
        let index = Rc::new(RefCell::new(LineIndex::default()));
        let chained: Box<dyn Read> = Box::new(Lines {
            inner: std::io::Cursor::new(head).chain(source),
            index: Rc::clone(&index),
        });
        let mut reader = csv::ReaderBuilder::new()
            .delimiter(delimiter)
            .comment(Some(b'#'))
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(chained);
        let cells = reader
            .byte_headers()
            .map_err(|e| csv_error(e, &index, 1))?
            .clone();
        if cells.iter().all(|c| c.is_empty()) {
            return Err(ReadError::Data(DataError::NoHeader));
        }
        let line = index
            .borrow_mut()
            .record_line(cells.position().map_or(0, |p| p.byte()));
        let texts = cells
            .iter()
            .map(|c| std::str::from_utf8(c).map_err(|_| not_utf8(line)))
            .collect::<Result<Vec<_>, _>>()?;
        let header = Header::new(texts)?;
        Ok(CsvRows {
            reader,
            index,
            line,
            header,
            record: csv::ByteRecord::new(),
            held: false,
            delimiter,
            decimal: options.decimal,
            rows: 0,
            budget: options.budget,
        })
    }

    /// Opens the file at `path`.
    pub fn open(path: &std::path::Path, options: CsvOptions) -> Result<CsvRows, ReadError> {
        CsvRows::new(std::fs::File::open(path)?, options)
    }

    /// The header row.
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// The most data rows a record read from this file may hold.
    pub fn budget(&self) -> usize {
        self.budget
    }

    /// The separator in use.
    pub fn delimiter(&self) -> u8 {
        self.delimiter
    }

    /// The first data row, without consuming it (the next [`CsvRows::next_row`] returns it again).
    pub fn first(&mut self) -> Result<Option<Row<'_>>, DataError> {
        if !self.held {
            if self.rows > 0 || !self.advance()? {
                return Ok(None);
            }
            self.held = true;
        }
        Ok(Some(self.row()))
    }

    /// The next data row, or `None` at the end of the file.
    pub fn next_row(&mut self) -> Result<Option<Row<'_>>, DataError> {
        if self.held {
            self.held = false;
            return Ok(Some(self.row()));
        }
        if !self.advance()? {
            return Ok(None);
        }
        Ok(Some(self.row()))
    }

    /// Reads the next record into `self.record`, checking the budget and the cell count.
    fn advance(&mut self) -> Result<bool, DataError> {
        let line = self.line;
        if !self
            .reader
            .read_byte_record(&mut self.record)
            .map_err(|e| match csv_error(e, &self.index, line) {
                ReadError::Data(d) => d,
                ReadError::Io(e) => DataError::Syntax {
                    line,
                    message: e.to_string(),
                },
            })?
        {
            return Ok(false);
        }
        let byte = self.record.position().map_or(0, |p| p.byte());
        self.line = self.index.borrow_mut().record_line(byte);
        if self.rows == self.budget {
            return Err(DataError::TooManySamples {
                found: self.budget as u64 + 1,
                budget: self.budget,
            });
        }
        self.rows += 1;
        let expected = self.header.len();
        let found = self.record.len();
        if found > expected && self.record.iter().skip(expected).any(|c| !c.is_empty()) {
            let decimal_comma = self.delimiter == b','
                && self.record.iter().all(|c| {
                    !c.is_empty()
                        && c.iter()
                            .all(|b| b.is_ascii_digit() || matches!(b, b'+' | b'-' | b'e' | b'E'))
                });
            return Err(DataError::ExtraCells {
                line: self.line(),
                found,
                expected,
                decimal_comma,
            });
        }
        Ok(true)
    }

    fn line(&self) -> u64 {
        self.line
    }

    fn row(&self) -> Row<'_> {
        Row {
            line: self.line(),
            record: &self.record,
            header: &self.header,
            decimal: self.decimal,
        }
    }
}

fn not_utf8(line: u64) -> ReadError {
    ReadError::Data(DataError::Syntax {
        line,
        message: "the line is not valid UTF-8".to_string(),
    })
}

/// A `csv` crate error as a located data error (or the I/O error under it).
fn csv_error(e: csv::Error, index: &RefCell<LineIndex>, line: u64) -> ReadError {
    let at = e
        .position()
        .map_or(line, |p| index.borrow_mut().line(p.byte()));
    match e.into_kind() {
        csv::ErrorKind::Io(io) => ReadError::Io(io),
        csv::ErrorKind::Utf8 { .. } => not_utf8(at),
        other => ReadError::Data(DataError::Syntax {
            line: at,
            message: format!("{other:?}"),
        }),
    }
}

impl<'a> Row<'a> {
    /// The line of the file the row starts on.
    pub fn line(&self) -> u64 {
        self.line
    }

    /// The cell of column `index` as text (empty when the row is short).
    pub fn cell(&self, index: usize) -> Result<&'a str, DataError> {
        let bytes = self.record.get(index).unwrap_or_default();
        std::str::from_utf8(bytes).map_err(|_| DataError::Syntax {
            line: self.line,
            message: format!(
                "column `{}`: the cell is not valid UTF-8",
                self.header.columns()[index].label
            ),
        })
    }

    /// The non-empty text of column `index`.
    pub fn text(&self, index: usize) -> Result<&'a str, DataError> {
        let cell = self.cell(index)?;
        if cell.is_empty() {
            return Err(DataError::MissingCell {
                line: self.line,
                column: self.header.columns()[index].label.clone(),
            });
        }
        Ok(cell)
    }

    /// The finite number in column `index`.
    pub fn number(&self, index: usize) -> Result<f64, DataError> {
        let cell = self.cell(index)?;
        parse_number(cell, self.decimal)
            .map_err(|f| f.locate(self.line, &self.header.columns()[index].label, cell))
    }

    /// Whether column `index` holds a number in this row.
    pub fn is_number(&self, index: usize) -> bool {
        self.cell(index)
            .is_ok_and(|c| parse_number(c, self.decimal).is_ok() || is_non_finite(c))
    }
}

fn is_non_finite(cell: &str) -> bool {
    parse_number(cell, Decimal::Point) == Err(CellFault::NonFinite)
}

/// A column request of [`read_table`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Number,
    Text,
}

/// The columns of a small table (a scale-factor or misalignment run), read whole.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// The numeric columns in the order requested.
    pub numbers: Vec<Vec<f64>>,
    /// The text columns in the order requested.
    pub texts: Vec<Vec<String>>,
    /// The file line of each row.
    pub lines: Vec<u64>,
}

/// Reads the columns `wanted` (name, kind; a name with `optional` true may be absent and then reads
/// as an empty column) of every row.
pub fn read_table(mut rows: CsvRows, wanted: &[(&str, Kind, bool)]) -> Result<Table, DataError> {
    let mut picks = Vec::new();
    for &(name, kind, optional) in wanted {
        match rows.header().find(name) {
            Some(i) => picks.push(Some((i, kind))),
            None if optional => picks.push(None),
            None => return Err(rows.header().index(name).unwrap_err()),
        }
    }
    let mut t = Table::default();
    let count = |k| wanted.iter().filter(|w| w.1 == k).count();
    t.numbers = vec![Vec::new(); count(Kind::Number)];
    t.texts = vec![Vec::new(); count(Kind::Text)];
    while let Some(row) = rows.next_row()? {
        t.lines.push(row.line());
        let (mut n, mut s) = (0, 0);
        for (pick, want) in picks.iter().zip(wanted) {
            match (pick, want.1) {
                (Some((i, _)), Kind::Number) => t.numbers[n].push(row.number(*i)?),
                (Some((i, _)), Kind::Text) => t.texts[s].push(row.text(*i)?.to_string()),
                (None, _) => {}
            }
            match want.1 {
                Kind::Number => n += 1,
                Kind::Text => s += 1,
            }
        }
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(text: &'static str, options: CsvOptions) -> CsvRows {
        match CsvRows::new(text.as_bytes(), options) {
            Ok(r) => r,
            Err(e) => panic!("{e}"),
        }
    }

    fn column(text: &'static str, options: CsvOptions, name: &str) -> Result<Vec<f64>, DataError> {
        let mut r = rows(text, options);
        let i = r.header().index(name)?;
        let mut out = Vec::new();
        while let Some(row) = r.next_row()? {
            out.push(row.number(i)?);
        }
        Ok(out)
    }

    #[test]
    fn reads_quotes_separators_comments_and_units() {
        let o = CsvOptions::new(100);
        let text = "# station 3\n\"time [s]\",\"rate [deg/s]\",note\n0,\"1.5\",\"a, b\"\n# pause\n0.1,2.5,\"say \"\"hi\"\"\"\n";
        let mut r = rows(text, o);
        assert_eq!(r.header().columns()[1].unit.as_deref(), Some("deg/s"));
        let row = r.next_row().unwrap().unwrap();
        assert_eq!(
            (row.line(), row.number(1), row.text(2)),
            (3, Ok(1.5), Ok("a, b"))
        );
        let row = r.next_row().unwrap().unwrap();
        assert_eq!((row.line(), row.text(2)), (5, Ok("say \"hi\"")));
        assert_eq!(
            column("t\trate\n0\t1\n1\t-2e-3\n", o, "rate"),
            Ok(vec![1.0, -2e-3])
        );
        let comma = CsvOptions {
            decimal: Decimal::Comma,
            ..o
        };
        assert_eq!(
            column("t;rate\n0;1,25\n1;-0,5\n", comma, "rate"),
            Ok(vec![1.25, -0.5])
        );
        assert_eq!(column("\u{feff}rate\n3\n", o, "rate"), Ok(vec![3.0]));
    }

    #[test]
    fn a_decimal_comma_is_a_located_error_with_its_fix() {
        let o = CsvOptions::new(100);
        assert_eq!(
            column("rate\n1.5\n1,5\n", o, "rate"),
            Err(DataError::ExtraCells {
                line: 3,
                found: 2,
                expected: 1,
                decimal_comma: true
            })
        );
        assert!(matches!(
            column("t;rate\n0;1,5\n", o, "rate"),
            Err(DataError::DecimalComma { line: 2, .. })
        ));
        assert!(matches!(
            column("t;rate\n0;\"1,234.5\"\n", o, "rate"),
            Err(DataError::ThousandsSeparator { line: 2, .. })
        ));
        let comma = CsvOptions {
            decimal: Decimal::Comma,
            ..o
        };
        assert!(matches!(
            CsvRows::new("a,b\n".as_bytes(), comma),
            Err(ReadError::Data(DataError::Syntax { line: 1, .. }))
        ));
    }

    #[test]
    fn locates_bad_cells_and_rows() {
        let o = CsvOptions::new(100);
        assert_eq!(
            column("time_s,rate\n0,1\n\n0.2,\n", o, "rate"),
            Err(DataError::MissingCell {
                line: 4,
                column: "rate".into()
            })
        );
        assert!(matches!(
            column("rate\n1\nabc\n", o, "rate"),
            Err(DataError::NotANumber { line: 3, .. })
        ));
        assert!(matches!(
            column("rate\n1\nnan\n", o, "rate"),
            Err(DataError::NonFiniteCell { line: 3, .. })
        ));
        assert!(matches!(
            column("rate\n1\n", o, "x"),
            Err(DataError::MissingColumn { .. })
        ));
        assert!(matches!(
            column("rate\n1\n2\n", CsvOptions::new(1), "rate"),
            Err(DataError::TooManySamples { .. })
        ));
        // a quote left open takes the lines after it into its cell, which is then no number
        assert!(matches!(
            column("rate\n0\n\"1\n2\n", o, "rate"),
            Err(DataError::NotANumber { line: 3, .. })
        ));
        // a trailing separator is not an extra cell
        assert_eq!(column("a,rate\n0,1,\n", o, "rate"), Ok(vec![1.0]));
        assert!(matches!(
            CsvRows::new("\n# only a comment\n".as_bytes(), o),
            Err(ReadError::Data(DataError::NoHeader))
        ));
    }

    #[test]
    fn reads_tables_of_text_and_numbers() {
        let r = rows(
            "position,direction,output\n0,+,1.5\n90,-,2\n",
            CsvOptions::new(10),
        );
        let t = read_table(
            r,
            &[
                ("position", Kind::Text, false),
                ("segment", Kind::Text, true),
                ("output", Kind::Number, false),
            ],
        )
        .unwrap();
        assert_eq!(t.texts[0], ["0", "90"]);
        assert!(t.texts[1].is_empty());
        assert_eq!(t.numbers[0], [1.5, 2.0]);
        assert_eq!(t.lines, [2, 3]);
    }
}
