"""`sitstand.sweep()` and `sitstand.advise()` against the command line; sweep shards."""

import json
import pickle

import pytest

import sitstand
from conftest import assert_frame_equals_csv, assert_same_files, cli_error, run_cli

SEATS = "chair.seat_height_m=0.40:0.50:0.05"


def test_a_sweep_is_the_clis(tmp_path):
    run_cli("sweep", "--param", SEATS, "--quiet", "--out", tmp_path / "cli")
    for params in [{"chair.seat_height_m": (0.40, 0.50, 0.05)}, {"chair.seat_height_m": "0.40:0.50:0.05"}, [SEATS]]:
        s = sitstand.sweep(params)
        assert s.result == json.loads((tmp_path / "cli" / "sweep.json").read_text())
        assert_frame_equals_csv(s.table, tmp_path / "cli" / "sweep.csv")
    s.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", tmp_path / "cli")
    assert sorted(s.figures()) == sorted(p.stem for p in (tmp_path / "cli" / "figures").glob("*.svg"))
    assert pickle.loads(pickle.dumps(s)) == s


def test_sweep_shards_merge_into_the_single_sweep(tmp_path):
    params = {"body.mass_kg": (60, 80, 20)}
    single = sitstand.sweep(params, trials=6)
    parts = [sitstand.sweep(params, trials=6, trials_range=r) for r in [(2, 6), (0, 2)]]
    parts = [pickle.loads(pickle.dumps(p)) for p in parts]
    assert sitstand.merge_sweep(parts) == single
    run_cli("sweep", "--param", "body.mass_kg=60:80:20", "--trials", "6", "--quiet", "--out", tmp_path / "cli")
    sitstand.merge_sweep(parts).write(tmp_path / "py")
    assert_same_files(tmp_path / "py", tmp_path / "cli")


def test_sweep_errors_are_the_clis(tmp_path):
    with pytest.raises(sitstand.InputError) as e:
        sitstand.sweep({"chair.height": (1, 2, 1)})
    assert str(e.value) == cli_error("sweep", "--param", "chair.height=1:2:1", "--out", tmp_path)
    with pytest.raises(sitstand.ArgumentError, match="expected \\(FROM, TO, STEP\\)"):
        sitstand.sweep({"chair.seat_height_m": (1, 2)})


def test_advice_is_the_clis(tmp_path):
    args = ["--height-m", "1.6", "--mass-kg", "90", "--strength", "hip_extensors=0.7", "--trials", "5"]
    run_cli("advise", *args, "--out", tmp_path / "cli")
    a = sitstand.advise(height_m=1.6, mass_kg=90, strength={"hip_extensors": 0.7}, trials=5)
    assert a.advice == json.loads((tmp_path / "cli" / "advice.json").read_text())
    assert a.summary == a.advice["summary"] and len(a.summary) > 1
    assert a.advised is not None and list(a.advised.columns)[0] == "time_s"
    assert a.scenario.get("body.mass_kg") == 90
    a.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", tmp_path / "cli")
    back = pickle.loads(pickle.dumps(a))
    assert back.advice == a.advice


def test_advice_errors_name_the_argument(tmp_path):
    with pytest.raises(sitstand.ArgumentError, match="unknown group 'arms'; allowed: all"):
        sitstand.advise(strength={"arms": 0.5})
    with pytest.raises(sitstand.ArgumentError) as e:
        sitstand.advise(fine_step_cm=0)
    assert cli_error("advise", "--fine-step-cm", "0", "--out", tmp_path) == "--fine-step-cm" + str(e.value)[len("fine_step_cm"):]


def test_muscles_is_the_clis():
    m = sitstand.muscles()
    assert m.report == json.loads(run_cli("muscles", "--json").stdout)
    assert str(m) == run_cli("muscles").stdout
    assert len(m.groups) == len(m.report["groups"])
