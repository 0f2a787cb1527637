"""`.write(dir)` follows the command line's result-folder policy (docs/reliability.md): the folder
whole with its manifest, a re-run replaced, another run's results only with `overwrite=True`,
files sitstand did not write never."""

import json

import pytest

import sitstand
from conftest import cli_error, run_cli, tree


def manifest(dir):
    return json.loads((dir / "manifest.json").read_text())


def test_a_folder_holds_one_run_named_by_its_manifest(tmp_path):
    a = tmp_path / "a"
    m = sitstand.movement_results(14, 11)
    written = m.write(a)
    assert "manifest.json" in written and "frames.csv" in written
    got = manifest(a)
    assert got["command"] == "movement" and got["request"]["hip_x_cm"] == 14
    assert sorted(f["path"] for f in got["files"]) == sorted(p for p in tree(a) if p != "manifest.json")
    m.write(a)  # the same run again: replaced without asking
    other = sitstand.movement_results(15, 11)
    with pytest.raises(sitstand.InputError, match=r"holds another run's results .*overwrite=True"):
        other.write(a)
    assert manifest(a)["request"]["hip_x_cm"] == 14, "the refused write changed the folder"
    # The command line refuses the same folder for the same reason.
    assert "give --overwrite to replace them" in cli_error(
        "movement", "--hip-x-cm", "15", "--trunk-deg", "11", "--out", a)
    other.write(a, overwrite=True)
    assert manifest(a)["request"]["hip_x_cm"] == 15
    run_cli("movement", "--hip-x-cm", "15", "--trunk-deg", "11", "--out", tmp_path / "cli")
    assert tree(a) == tree(tmp_path / "cli")


def test_files_sitstand_did_not_write_are_never_replaced(tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep me")
    with pytest.raises(sitstand.InputError, match="did not write"):
        sitstand.movement_results(14, 11).write(mine, overwrite=True)
    assert tree(mine) == {"notes.txt": b"keep me"}


def test_a_file_in_the_way_is_an_input_error_naming_it(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(sitstand.InputError, match="not a folder"):
        sitstand.movement_results(14, 11).write(tmp_path / "f")
