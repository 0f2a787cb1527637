"""The Python package's tests: every call against the command line's files for the same inputs,
generated in the same run (the CLI binary: $SITSTAND_BIN, default target/release/sitstand).

Run by scripts/test.sh against the wheel installed in a fresh virtual environment (never the
source tree: tests/python/test_install.py checks where `sitstand` was imported from)."""

import csv
import io
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

REPO = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("SITSTAND_BIN", REPO / "target" / "release" / "sitstand"))


def run_cli(*args, cwd=None, check=True):
    """Runs the sitstand binary; returns the completed process."""
    p = subprocess.run([str(BIN), *map(str, args)], cwd=cwd, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"sitstand {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}")
    return p


def cli_error(*args, cwd=None):
    """The CLI's error message (without `sitstand: error: `) for a run that must exit 2."""
    p = run_cli(*args, cwd=cwd, check=False)
    assert p.returncode == 2, p.stderr
    tag = "sitstand: error: "
    rest = p.stderr[p.stderr.index(tag) + len(tag):]
    assert rest.endswith("\n")
    return rest[:-1]  # the line end the CLI adds


def tree(dir):
    """Every file under `dir`: relative path → bytes."""
    dir = Path(dir)
    return {str(p.relative_to(dir)): p.read_bytes() for p in sorted(dir.rglob("*")) if p.is_file()}


def assert_same_files(a, b):
    ta, tb = tree(a), tree(b)
    assert sorted(ta) == sorted(tb)
    for name in ta:
        assert ta[name] == tb[name], f"{name} differs"


def read_csv(path):
    """A CSV the CLI wrote, every cell as text (empty = missing)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def _cell(v):
    """A DataFrame value as the CSV writes it (the shortest round-trip text; empty if missing)."""
    if v is None or v is pd.NA or (isinstance(v, float) and np.isnan(v)):
        return ""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return None  # compared as numbers
    return str(v)


def assert_frame_equals_csv(df, path):
    """`df` has the CSV's columns in order and its values: numbers equal to the number the CSV's
    text reads back to (the CSV writes each number's shortest round-trip text), text, booleans
    and counts as written, missing values where cells are empty."""
    header, rows = read_csv(path)
    assert list(df.columns) == header
    assert len(df) == len(rows)
    for j, name in enumerate(header):
        col = df[name]
        cells = [r[j] for r in rows]
        if pd.api.types.is_float_dtype(col.dtype):
            expected = np.array([float(c) if c != "" else np.nan for c in cells])
            got = col.to_numpy(dtype=float)
            same = (got == expected) | (np.isnan(got) & np.isnan(expected))
            assert same.all(), f"column {name}: first difference at row {int(np.argmin(same))}"
        else:
            got = [_cell(v) for v in col.tolist()]
            assert got == cells, f"column {name}"


def assert_no_python_objects(df):
    """Frame data held in numpy/pandas arrays, not one Python object per value."""
    for name in df.columns:
        dt = df[name].dtype
        assert dt != object, f"column {name} holds Python objects"


@pytest.fixture(scope="session")
def cli_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("cli")
