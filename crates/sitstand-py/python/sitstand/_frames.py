"""Columns from the native module → pandas DataFrames, without a Python object per value.

Each column arrives as ``(name, kind, values, extra)``: ``values`` is a numpy array that owns the
Rust vector (no copy). ``float`` columns are ``float64`` with NaN for a missing value; ``int`` and
``bool`` columns are ``int64``/``bool`` arrays, or pandas' nullable ``Int64``/``boolean`` arrays
when a value is missing (``extra`` is then the missing-value mask); ``category`` columns are
``pandas.Categorical`` from int32 codes (−1 missing) and the categories in ``extra``.
"""

from __future__ import annotations

from typing import Any, List, Tuple

import pandas as pd


def frame(columns: List[Tuple[str, str, Any, Any]]) -> pd.DataFrame:
    """The DataFrame of a native table's columns (names as in the CSV file)."""
    data = {}
    for name, kind, values, extra in columns:
        if kind == "float":
            data[name] = values
        elif kind == "int":
            data[name] = values if extra is None else pd.arrays.IntegerArray(values, extra)
        elif kind == "bool":
            data[name] = values if extra is None else pd.arrays.BooleanArray(values, extra)
        elif kind == "category":
            data[name] = pd.Categorical.from_codes(values, categories=list(extra))
        else:  # pragma: no cover - the native module writes only these kinds
            raise TypeError(f"column {name!r}: unknown kind {kind!r}")
    return pd.DataFrame(data, copy=False)
