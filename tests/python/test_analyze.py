"""`sitstand.analyze()` against `sitstand analyze`: a recording's rises, legs, frames, files."""

import json

import pytest

import sitstand
from conftest import REPO, assert_frame_equals_csv, assert_no_python_objects, assert_same_files, cli_error, run_cli

FIXTURES = REPO / "tests" / "fixtures" / "recordings"


@pytest.mark.parametrize(
    "motion,grf,person",
    [
        ("opencap.mot", None, ["--height-m", "1.7", "--mass-kg", "70"]),
        ("legs_rise.mot", "legs_rise_grf.mot", []),
    ],
)
def test_a_recording_is_the_clis(tmp_path, motion, grf, person):
    args = ["--motion", FIXTURES / motion, *person, "--trials", "4"]
    if grf:
        args += ["--grf", FIXTURES / grf]
    run_cli("analyze", *args, "--out", tmp_path / "cli")
    kw = dict(zip([a.lstrip("-").replace("-", "_") for a in person[::2]], map(float, person[1::2])))
    a = sitstand.analyze(FIXTURES / motion, grf=None if grf is None else FIXTURES / grf, trials=4, **kw)
    assert a.recording == json.loads((tmp_path / "cli" / "recording.json").read_text())
    assert a.legs, "rises found"
    for rise, leg in a.legs:
        d = tmp_path / "cli" / f"rise_{rise}"
        assert_frame_equals_csv(a.frames(rise, leg), d / f"frames_{leg}.csv")
        assert a.rise(rise) == json.loads((d / "movement.json").read_text())
    assert_frame_equals_csv(a.kinematics, tmp_path / "cli" / "kinematics.csv")
    for df in [a.frames(), a.kinematics]:
        assert_no_python_objects(df)
    a.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", tmp_path / "cli")


def test_the_rises_are_the_clis_recordings_rows(tmp_path):
    run_cli("analyze", FIXTURES / "opencap.mot", "--height-m", "1.7", "--mass-kg", "70", "--trials", "0",
            "--no-figures", "--out", tmp_path / "cli")
    a = sitstand.analyze(FIXTURES / "opencap.mot", height_m=1.7, mass_kg=70, trials=0)
    assert_frame_equals_csv(a.rises, tmp_path / "cli" / "recordings.csv")
    assert len(a.rises) == len(a.legs)
    assert_no_python_objects(a.rises)


def test_recording_errors_name_the_file(tmp_path):
    bad = tmp_path / "bad.mot"
    bad.write_text("not a motion file\n")
    with pytest.raises(sitstand.InputError) as e:
        sitstand.analyze(bad)
    assert str(e.value) == cli_error("analyze", "--motion", bad, "--out", tmp_path / "o")
    with pytest.raises(sitstand.InputError, match="cannot read motion file"):
        sitstand.analyze(tmp_path / "missing.mot")
