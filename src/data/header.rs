//! The header row of a data file: one cell per column, a name optionally followed by its unit in
//! square brackets (`rate [deg/s]`, `temperature [degC]`), as test stations label their channels.

use super::DataError;

/// One column of the header.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Column {
    /// The name, without the unit (`rate`).
    pub name: String,
    /// The unit written in brackets, if any (`deg/s`).
    pub unit: Option<String>,
    /// The cell as written (`rate [deg/s]`).
    pub label: String,
}

impl Column {
    /// Splits a header cell into name and unit: `rate [deg/s]` → `rate`, `deg/s`.
    pub fn parse(cell: &str) -> Column {
        let label = cell.trim().to_string();
        if let Some(open) = label.rfind('[')
            && label.ends_with(']')
        {
            let name = label[..open].trim();
            let unit = label[open + 1..label.len() - 1].trim();
            if !name.is_empty() && !unit.is_empty() {
                return Column {
                    name: name.to_string(),
                    unit: Some(unit.to_string()),
                    label,
                };
            }
        }
        Column {
            name: label.clone(),
            unit: None,
            label,
        }
    }
}

/// The columns of a header row; two columns of one name are an error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Header {
    columns: Vec<Column>,
}

impl Header {
    /// The header of the cells `cells`.
    pub fn new<'a>(cells: impl IntoIterator<Item = &'a str>) -> Result<Header, DataError> {
        let columns: Vec<Column> = cells.into_iter().map(Column::parse).collect();
        for (i, c) in columns.iter().enumerate() {
            if columns[..i].iter().any(|d| d.name == c.name) {
                return Err(DataError::DuplicateColumn {
                    name: c.name.clone(),
                });
            }
        }
        Ok(Header { columns })
    }

    /// The columns in file order.
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// The index of the column called `name` (its name alone or its whole label).
    pub fn find(&self, name: &str) -> Option<usize> {
        let name = name.trim();
        self.columns
            .iter()
            .position(|c| c.name == name || c.label == name)
    }

    /// [`Header::find`], or the error listing the header.
    pub fn index(&self, name: &str) -> Result<usize, DataError> {
        self.find(name).ok_or_else(|| DataError::MissingColumn {
            name: name.to_string(),
            available: self.columns.iter().map(|c| c.label.clone()).collect(),
        })
    }

    /// The number of columns.
    pub fn len(&self) -> usize {
        self.columns.len()
    }

    /// True for a header of no column.
    pub fn is_empty(&self) -> bool {
        self.columns.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_units_from_names() {
        let c = Column::parse(" rate [deg/s] ");
        assert_eq!(
            (c.name.as_str(), c.unit.as_deref()),
            ("rate", Some("deg/s"))
        );
        let c = Column::parse("time_s");
        assert_eq!((c.name.as_str(), c.unit), ("time_s", None));
        let c = Column::parse("[x]");
        assert_eq!((c.name.as_str(), c.unit), ("[x]", None));
        let h = Header::new(["time [s]", "rate [(deg/h)/sqrt(h)]"]).unwrap();
        assert_eq!(h.find("rate"), Some(1));
        assert_eq!(h.find("time [s]"), Some(0));
        assert_eq!(h.columns()[1].unit.as_deref(), Some("(deg/h)/sqrt(h)"));
        assert!(matches!(
            Header::new(["a [V]", "a"]),
            Err(DataError::DuplicateColumn { .. })
        ));
    }
}
