//! A table of typed columns: what a CSV file of sitstand holds before it is written. Each CSV
//! writer builds a [`Table`] row by row from typed [`Cell`]s and writes it with
//! [`Table::to_csv`]; the Python package hands the same columns to pandas (numbers as arrays, text
//! as categories), so a DataFrame and its CSV file have one definition: the same names, the same
//! values.
//!
//! Cells are written as [`crate::csv_format`] writes them: numbers as the shortest text that reads
//! back to the same value, a missing value (NaN, `None`) as an empty cell, booleans as
//! `true`/`false`.

use crate::csv_format::{csv_bytes, num};

/// One cell of a row, typed; the missing value of each type is an empty cell.
///
/// ```
/// use sitstand::table::Cell;
///
/// assert_eq!(Cell::from(0.5).text(), "0.5");
/// assert_eq!(Cell::from(f64::NAN).text(), "");
/// assert_eq!(Cell::from(Some(3usize)).text(), "3");
/// assert_eq!(Cell::from("").text(), ""); // empty text is missing
/// assert_eq!(Cell::from(true).text(), "true");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// A number; NaN is missing.
    Num(f64),
    /// A count or index.
    Int(Option<i64>),
    Bool(Option<bool>),
    /// Text from a small set of values (keys, names); empty text is missing.
    Text(Option<String>),
}

impl Cell {
    /// The cell as written to CSV.
    pub fn text(&self) -> String {
        match self {
            Cell::Num(v) => num(*v),
            Cell::Int(v) => v.map_or(String::new(), |v| v.to_string()),
            Cell::Bool(v) => v.map_or(String::new(), |v| v.to_string()),
            Cell::Text(v) => v.clone().unwrap_or_default(),
        }
    }

    /// A missing number.
    pub const NO_NUMBER: Cell = Cell::Num(f64::NAN);
    /// A missing count.
    pub const NO_INT: Cell = Cell::Int(None);
    /// A missing boolean.
    pub const NO_BOOL: Cell = Cell::Bool(None);
    /// Missing text.
    pub const NO_TEXT: Cell = Cell::Text(None);
}

impl From<f64> for Cell {
    fn from(v: f64) -> Cell {
        Cell::Num(v)
    }
}

impl From<Option<f64>> for Cell {
    fn from(v: Option<f64>) -> Cell {
        Cell::Num(v.unwrap_or(f64::NAN))
    }
}

impl From<bool> for Cell {
    fn from(v: bool) -> Cell {
        Cell::Bool(Some(v))
    }
}

impl From<Option<bool>> for Cell {
    fn from(v: Option<bool>) -> Cell {
        Cell::Bool(v)
    }
}

macro_rules! int_cell {
    ($($t:ty),*) => {$(
        impl From<$t> for Cell {
            fn from(v: $t) -> Cell {
                Cell::Int(Some(v as i64))
            }
        }
        impl From<Option<$t>> for Cell {
            fn from(v: Option<$t>) -> Cell {
                Cell::Int(v.map(|v| v as i64))
            }
        }
    )*};
}
int_cell!(usize, u32, u64, i64);

impl From<&str> for Cell {
    fn from(v: &str) -> Cell {
        Cell::Text((!v.is_empty()).then(|| v.to_string()))
    }
}

impl From<String> for Cell {
    fn from(v: String) -> Cell {
        Cell::Text((!v.is_empty()).then_some(v))
    }
}

impl From<Option<&str>> for Cell {
    fn from(v: Option<&str>) -> Cell {
        v.map_or(Cell::NO_TEXT, Cell::from)
    }
}

/// The values of one column.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// Numbers; NaN is missing.
    Float(Vec<f64>),
    /// Counts; `None` is missing.
    Int(Vec<Option<i64>>),
    Bool(Vec<Option<bool>>),
    /// Text as codes into `categories` (in order of first appearance); −1 is missing.
    Category {
        codes: Vec<i32>,
        categories: Vec<String>,
    },
}

impl Values {
    fn empty_like(cell: &Cell) -> Values {
        match cell {
            Cell::Num(_) => Values::Float(Vec::new()),
            Cell::Int(_) => Values::Int(Vec::new()),
            Cell::Bool(_) => Values::Bool(Vec::new()),
            Cell::Text(_) => Values::Category {
                codes: Vec::new(),
                categories: Vec::new(),
            },
        }
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        match self {
            Values::Float(v) => v.len(),
            Values::Int(v) => v.len(),
            Values::Bool(v) => v.len(),
            Values::Category { codes, .. } => codes.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Appends `cell`; panics when its type is not the column's (a writer's programming error).
    fn push(&mut self, cell: Cell, name: &str) {
        match (self, cell) {
            (Values::Float(v), Cell::Num(x)) => v.push(x),
            (Values::Int(v), Cell::Int(x)) => v.push(x),
            (Values::Bool(v), Cell::Bool(x)) => v.push(x),
            (Values::Category { codes, categories }, Cell::Text(x)) => codes.push(match x {
                None => -1,
                Some(t) => match categories.iter().position(|c| *c == t) {
                    Some(i) => i as i32,
                    None => {
                        categories.push(t);
                        categories.len() as i32 - 1
                    }
                },
            }),
            (_, cell) => panic!("column '{name}': a {cell:?} cell in a column of another type"),
        }
    }

    /// Value `i` as a cell.
    pub fn cell(&self, i: usize) -> Cell {
        match self {
            Values::Float(v) => Cell::Num(v[i]),
            Values::Int(v) => Cell::Int(v[i]),
            Values::Bool(v) => Cell::Bool(v[i]),
            Values::Category { codes, categories } => {
                Cell::Text((codes[i] >= 0).then(|| categories[codes[i] as usize].clone()))
            }
        }
    }
}

/// One named column.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// As in the CSV header: the quantity and its unit (`hip_flexion_deg`).
    pub name: String,
    pub values: Values,
}

/// Typed columns of equal length.
///
/// ```
/// use sitstand::table::{Cell, Table, Values};
///
/// let header = ["time_s", "feasible", "unmet_joint"].map(String::from).to_vec();
/// let rows = vec![
///     vec![Cell::from(0.0), Cell::from(true), Cell::NO_TEXT],
///     vec![Cell::from(0.01), Cell::from(false), Cell::from("hip")],
/// ];
/// let t = Table::from_rows(header, rows);
/// assert_eq!(t.rows(), 2);
/// assert_eq!(t.column("time_s").unwrap().values, Values::Float(vec![0.0, 0.01]));
/// assert_eq!(
///     String::from_utf8(t.to_csv()).unwrap(),
///     "time_s,feasible,unmet_joint\n0,true,\n0.01,false,hip\n"
/// );
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    pub columns: Vec<Column>,
    rows: usize,
}

impl Table {
    /// The table of `rows` under `header`; each column takes the type of its first row's cell
    /// (a table without rows has numeric columns). Panics when a row's length differs from the
    /// header's or a cell's type from its column's (a writer's programming error).
    pub fn from_rows(header: Vec<String>, rows: impl IntoIterator<Item = Vec<Cell>>) -> Table {
        let mut columns: Option<Vec<Column>> = None;
        let mut n = 0;
        for row in rows {
            assert_eq!(row.len(), header.len(), "row {n}: cells and header differ");
            let cols = columns.get_or_insert_with(|| {
                header
                    .iter()
                    .zip(&row)
                    .map(|(name, cell)| Column {
                        name: name.clone(),
                        values: Values::empty_like(cell),
                    })
                    .collect()
            });
            for (c, cell) in cols.iter_mut().zip(row) {
                c.values.push(cell, &c.name);
            }
            n += 1;
        }
        let columns = columns.unwrap_or_else(|| {
            header
                .into_iter()
                .map(|name| Column {
                    name,
                    values: Values::Float(Vec::new()),
                })
                .collect()
        });
        Table { columns, rows: n }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&Column> {
        self.columns.iter().find(|c| c.name == name)
    }

    /// Column names, in order.
    pub fn names(&self) -> Vec<&str> {
        self.columns.iter().map(|c| c.name.as_str()).collect()
    }

    /// The CSV file: the header, then one line per row.
    pub fn to_csv(&self) -> Vec<u8> {
        let header: Vec<String> = self.columns.iter().map(|c| c.name.clone()).collect();
        let rows = (0..self.rows).map(|i| {
            self.columns
                .iter()
                .map(|c| c.values.cell(i).text())
                .collect::<Vec<_>>()
        });
        csv_bytes(&header, rows)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_are_interned_in_order_of_first_appearance() {
        let t = Table::from_rows(
            vec!["k".into()],
            ["b", "", "a", "b"].map(|s| vec![Cell::from(s)]),
        );
        assert_eq!(
            t.columns[0].values,
            Values::Category {
                codes: vec![0, -1, 1, 0],
                categories: vec!["b".into(), "a".into()],
            }
        );
        // A record of one empty field is quoted (the csv crate's rule), so it is not a blank line.
        assert_eq!(String::from_utf8(t.to_csv()).unwrap(), "k\nb\n\"\"\na\nb\n");
    }

    #[test]
    fn no_rows_still_write_the_header() {
        let t = Table::from_rows(vec!["a".into(), "b".into()], Vec::new());
        assert_eq!(t.to_csv(), b"a,b\n");
        assert_eq!(t.rows(), 0);
    }

    #[test]
    #[should_panic(expected = "column 'x'")]
    fn a_cell_of_another_type_is_a_writer_bug() {
        Table::from_rows(
            vec!["x".into()],
            vec![vec![Cell::from(1.0)], vec![Cell::from(true)]],
        );
    }
}
