//! A front-door [`Table`] handed to Python as columns: `(name, kind, values, extra)` with
//! `values` a numpy array that owns the column's vector (no copy, no Python object per value).
//! `kind`: `"float"` (NaN missing), `"int"` and `"bool"` (`extra`: the missing-value mask, or
//! `None` when nothing is missing), `"category"` (`values`: int32 codes, −1 missing; `extra`: the
//! categories). `sitstand._frames` builds the DataFrame.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyList, PyTuple};
use sitstand::api::{Table, Values};

fn mask<'py, T: Copy + Default + numpy::Element>(
    py: Python<'py>,
    v: &[Option<T>],
) -> (Vec<T>, Option<Bound<'py, PyArray1<bool>>>) {
    let values = v.iter().map(|x| x.unwrap_or_default()).collect();
    let missing = v.iter().any(|x| x.is_none());
    let m = missing.then(|| PyArray1::from_vec(py, v.iter().map(|x| x.is_none()).collect()));
    (values, m)
}

/// The table's columns as Python tuples (the table is consumed: its vectors become arrays).
pub fn columns<'py>(py: Python<'py>, table: Table) -> PyResult<Bound<'py, PyList>> {
    let out = PyList::empty(py);
    for c in table.columns {
        let item: Bound<'py, PyTuple> = match c.values {
            Values::Float(v) => {
                (c.name, "float", PyArray1::from_vec(py, v), py.None()).into_pyobject(py)?
            }
            Values::Int(v) => {
                let (values, m) = mask(py, &v);
                (c.name, "int", PyArray1::from_vec(py, values), m).into_pyobject(py)?
            }
            Values::Bool(v) => {
                let (values, m) = mask(py, &v);
                (c.name, "bool", PyArray1::from_vec(py, values), m).into_pyobject(py)?
            }
            Values::Category { codes, categories } => (
                c.name,
                "category",
                PyArray1::from_vec(py, codes),
                categories,
            )
                .into_pyobject(py)?,
        };
        out.append(item)?;
    }
    Ok(out)
}
