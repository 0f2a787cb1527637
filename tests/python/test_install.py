"""The package under test is the installed wheel, not the source tree."""

import sys
from pathlib import Path

import sitstand
from conftest import REPO


def test_sitstand_is_imported_from_the_installed_wheel():
    where = Path(sitstand.__file__).resolve()
    assert "site-packages" in where.parts, where
    assert REPO / "crates" not in where.parents, where
    assert Path(sitstand._native.__file__).name.startswith("_native")
    assert Path(sys.prefix) in where.parents


def test_the_wheel_ships_its_stubs_and_marker():
    pkg = Path(sitstand.__file__).parent
    for f in ["py.typed", "_native.pyi", "_api.py", "_results.py", "_frames.py", "_progress.py"]:
        assert (pkg / f).is_file(), f


def test_the_version_is_the_libraries():
    cargo = (REPO / "Cargo.toml").read_text()
    line = [l for l in cargo.splitlines() if l.startswith("version = ")][0]
    assert sitstand.__version__ == line.split('"')[1]
