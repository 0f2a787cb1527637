"""The examples in examples/python run as written (the figures they draw are checked to exist)."""

import os
import subprocess
import sys

import pytest

from conftest import REPO

EXAMPLES = REPO / "examples" / "python"


@pytest.mark.parametrize(
    "script,made",
    [
        ("fig5.py", ["fig5a.png"]),
        ("seat_height_sweep.py", ["seat_height_sweep.png", "files/sweep.csv"]),
        ("dask_sensitivity.py", ["sensitivity.json", "trials.csv", "movements_uncertainty.csv"]),
    ],
)
def test_an_example_runs(tmp_path, script, made):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run(
        [sys.executable, str(EXAMPLES / script), str(tmp_path / "out")],
        capture_output=True, text=True, timeout=900, env=env, cwd=tmp_path,
    )
    assert p.returncode == 0, p.stdout + p.stderr
    for f in made:
        assert (tmp_path / "out" / f).is_file(), f
