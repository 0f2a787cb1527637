"""`sitstand.movement()` against `sitstand movement`: frames, movement.json, files, errors."""

import json
import pickle

import numpy as np
import pandas as pd
import pytest

import sitstand
from conftest import (
    assert_frame_equals_csv,
    assert_no_python_objects,
    assert_same_files,
    cli_error,
    run_cli,
)


@pytest.mark.parametrize("objective,flag", [("activation_squared", "activation-squared"), ("J2", "stress-squared")])
@pytest.mark.parametrize("hip_x_cm,trunk_deg", [(14, 11), (18, 67), (-3.5, 40)])
def test_frames_are_frames_csv(tmp_path, hip_x_cm, trunk_deg, objective, flag):
    out = tmp_path / "cli"
    run_cli("movement", "--hip-x-cm", hip_x_cm, "--trunk-deg", trunk_deg, "--objective", flag, "--out", out)
    frames = sitstand.movement(hip_x_cm, trunk_deg, objective=objective)
    assert_frame_equals_csv(frames, out / "frames.csv")
    assert_no_python_objects(frames)
    assert frames.attrs["movement"] == json.loads((out / "movement.json").read_text())
    m = sitstand.movement_results(hip_x_cm, trunk_deg, objective=objective)
    assert m.info == frames.attrs["movement"]
    assert m.body == json.loads((out / "body.json").read_text())
    m.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", out)
    figs = m.figures()
    assert sorted(figs) == ["fig4_kinematics", "fig6_movement"]
    assert figs["fig6_movement"].encode() == (out / "figures" / "fig6_movement.svg").read_bytes()


def test_frames_columns_are_typed():
    f = sitstand.movement(18, 67)  # unsolvable frames: unmet joint and moment present
    assert f["feasible"].dtype == bool and not f["feasible"].all()
    assert str(f["unmet_joint"].dtype) == "category"
    assert set(f["unmet_joint"].dropna()) <= {"hip", "knee", "ankle"}
    assert np.isnan(f.loc[f["feasible"], "unmet_moment_nm"]).all()
    assert (f["time_s"].diff().dropna().round(12) == 0.01).all()


def test_both_objectives_in_one_call_match_one_call_each():
    both = sitstand.movement_results(14, 11, objective=["J1", "J2"])
    assert both.objectives == ["activation_squared", "stress_squared"]
    pd.testing.assert_frame_equal(both.frames_of("J2"), sitstand.movement(14, 11, "stress_squared"))
    pd.testing.assert_frame_equal(both.frames, sitstand.movement(14, 11))


def test_out_of_range_arguments_raise_the_clis_message_with_the_keyword(tmp_path):
    with pytest.raises(sitstand.ArgumentError) as e:
        sitstand.movement(500, 11)
    assert isinstance(e.value, ValueError)
    assert str(e.value) == "hip_x_cm 500 is out of range; allowed: [-100, 200]"
    cli = cli_error("movement", "--hip-x-cm", "500", "--trunk-deg", "11", "--out", tmp_path)
    assert cli == "--hip-x-cm " + str(e.value)[len("hip_x_cm "):]
    with pytest.raises(sitstand.ArgumentError, match="trunk_deg 1000 is out of range; allowed: \\[-90, 120\\]"):
        sitstand.movement(14, 1000)
    with pytest.raises(sitstand.ArgumentError, match="'J3' is not an objective"):
        sitstand.movement(14, 11, objective="J3")


def test_an_unreachable_posture_is_an_input_error_as_on_the_cli(tmp_path):
    with pytest.raises(sitstand.InputError) as e:
        sitstand.movement(150, 11)
    assert str(e.value) == cli_error("movement", "--hip-x-cm", "150", "--trunk-deg", "11", "--out", tmp_path)


def test_a_movement_pickles():
    m = sitstand.movement_results(14, 11)
    back = pickle.loads(pickle.dumps(m))
    pd.testing.assert_frame_equal(back.frames, m.frames)
    assert back.info == m.info
