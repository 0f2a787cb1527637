"""`sitstand.advise_from_motion()` against `sitstand advise --from-motion`, and the pickling of the
recording results (`Analysis`, `MotionAdvice`): restored, they write the same files."""

import json
import pickle

import pytest

import sitstand
from conftest import REPO, assert_frame_equals_csv, assert_no_python_objects, assert_same_files, cli_error, run_cli, tree

FIXTURES = REPO / "tests" / "fixtures" / "recordings"
TRIALS = ["--trials", "5"]


def check_rises(a, from_motion):
    """The rises table holds from_motion.json's rises, row by row, in its units."""
    rises = from_motion["rises"]
    df = a.rises
    assert len(df) == len(rises) > 0
    assert_no_python_objects(df)
    for (_, row), r in zip(df.iterrows(), rises):
        assert (row["rise"], row["leg"]) == (r["rise"], r["leg"])
        for k, v in r["measured"].items():
            assert row[f"seat_off_{k}"] == v, k
        for col, key in [("peak_hjcf_n", "measured_peak_hjcf_n"), ("ankles_forward_cm", "ankles_forward_cm"),
                         ("trunk_more_deg", "trunk_more_deg"), ("peak_hjcf_change_n", "peak_hjcf_change_n")]:
            assert (row[col] == r[key]) if r[key] is not None else row[col] != row[col], col


@pytest.mark.parametrize(
    "motion,person,kw",
    [
        ("opencap.mot", ["--height-m", "1.7", "--mass-kg", "70"], dict(height_m=1.7, mass_kg=70)),
        ("legs_rise.mot", ["--max-hip-flexion-deg", "95", "--strength", "hip_extensors=0.8"],
         dict(max_hip_flexion_deg=95, strength={"hip_extensors": 0.8})),
        ("legs_timeline.mot", ["--grf", FIXTURES / "legs_timeline_grf.mot"], dict(grf=FIXTURES / "legs_timeline_grf.mot")),
        ("opencap.mot", ["--height-m", "1.7", "--mass-kg", "70", "--from-s", "5.6", "--to-s", "7.15"],
         dict(height_m=1.7, mass_kg=70, from_s=5.6, to_s=7.15)),
    ],
)
def test_advice_from_a_motion_is_the_clis(tmp_path, motion, person, kw):
    path = FIXTURES / motion
    out = run_cli("advise", "--from-motion", path, *person, *TRIALS, "--out", tmp_path / "cli").stdout
    a = sitstand.advise_from_motion(path, trials=5, **kw)
    cli = tmp_path / "cli"
    assert a.from_motion == json.loads((cli / "from_motion.json").read_text())
    assert a.advice == json.loads((cli / "advice.json").read_text())
    assert out.splitlines()[1:] == a.summary, "the printed lines after the seat's"
    check_rises(a, a.from_motion)
    assert a.advised is not None and list(a.advised.columns)[0] == "time_s"
    assert_no_python_objects(a.advised)
    assert a.scenario.get("chair.seat_height_m") == pytest.approx(a.from_motion["seat_height_m"])
    figures = a.figures()
    assert sorted(figures) == sorted(p.stem for p in (cli / "figures").glob("*.svg"))
    for name, svg in figures.items():
        assert svg.encode() == (cli / "figures" / f"{name}.svg").read_bytes(), name
    a.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", cli)


def test_a_scaled_model_gives_the_person(tmp_path):
    """`model=` is `--model`: sitstand's own export of a 1.60 m, 56 kg person is that body."""
    (tmp_path / "person.toml").write_text("[body]\nheight_m = 1.6\nmass_kg = 56.0\n")
    run_cli("export-opensim", "--hip-x-cm", "15", "--trunk-deg", "20", "--config", tmp_path / "person.toml",
            "--out", tmp_path / "export")
    motion, model = tmp_path / "export" / "motion.mot", tmp_path / "export" / "model.osim"
    run_cli("advise", "--from-motion", motion, "--model", model, *TRIALS, "--out", tmp_path / "cli")
    a = sitstand.advise_from_motion(motion, model=model, trials=5)
    assert a.scenario.get("body.mass_kg") == pytest.approx(56.0)
    a.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", tmp_path / "cli")
    assert json.loads((tmp_path / "py" / "manifest.json").read_text())["request"]["model"] == str(model)


def test_the_default_interval_is_the_clis(tmp_path):
    """Without `trials`, the command line's default interval (100 sets), and `trials=0` none —
    for `advise` as for `advise_from_motion` (regression: `advise()` had no interval unless
    `trials` was given)."""
    path = FIXTURES / "legs_rise.mot"
    run_cli("advise", "--from-motion", path, "--out", tmp_path / "cli")
    sitstand.advise_from_motion(path).write(tmp_path / "py")
    assert_same_files(tmp_path / "py", tmp_path / "cli")
    run_cli("advise", "--out", tmp_path / "cli_advise")
    a = sitstand.advise()
    assert a.advice == json.loads((tmp_path / "cli_advise" / "advice.json").read_text())
    assert a.advice["movement"]["interval"]["trials"] == 100
    assert sitstand.advise(trials=0).advice["movement"]["interval"] is None


def test_errors_are_the_clis(tmp_path):
    bad = tmp_path / "bad.mot"
    bad.write_text("not a motion file\n")
    with pytest.raises(sitstand.InputError) as e:
        sitstand.advise_from_motion(bad)
    assert str(e.value) == cli_error("advise", "--from-motion", bad, "--out", tmp_path / "o")
    with pytest.raises(sitstand.InputError) as e:
        sitstand.advise_from_motion(tmp_path / "missing.mot")
    # The CLI's message after the argument's name (the CLI names the file alone).
    cli = cli_error("advise", "--from-motion", tmp_path / "missing.mot", "--out", tmp_path / "o")
    assert str(e.value) == f"motion: {cli}"
    with pytest.raises(sitstand.InputError) as e:
        sitstand.advise_from_motion(FIXTURES / "legs_rise.mot", model=tmp_path / "missing.osim")
    assert "missing.osim" in str(e.value)
    with pytest.raises(sitstand.ArgumentError) as e:
        sitstand.advise_from_motion(FIXTURES / "legs_rise.mot", from_s=float("nan"))
    cli = cli_error("advise", "--from-motion", FIXTURES / "legs_rise.mot", "--from-s", "NaN", "--out", tmp_path / "o")
    assert str(e.value) == cli.replace("--from-s", "from_s", 1)
    assert not (tmp_path / "o").exists()


def test_a_pickled_motion_advice_writes_the_same_files(tmp_path):
    a = sitstand.advise_from_motion(FIXTURES / "opencap.mot", height_m=1.7, mass_kg=70, trials=5)
    back = pickle.loads(pickle.dumps(a))
    assert back.from_motion == a.from_motion
    a.write(tmp_path / "a")
    back.write(tmp_path / "b")
    assert tree(tmp_path / "a") == tree(tmp_path / "b")


@pytest.mark.parametrize(
    "motion,grf,kw",
    [
        ("opencap.mot", None, dict(height_m=1.7, mass_kg=70)),
        ("legs_rise.mot", "legs_rise_grf.mot", {}),
        ("rajagopal2016.mot", None, dict(from_s=0.5, to_s=3.0)),
    ],
)
def test_a_pickled_analysis_writes_the_same_files(tmp_path, motion, grf, kw):
    """Every part of a recording's results travels (kinematics, filter, force plates, the paper's
    map, intervals): the restored analysis writes the CLI's files, figures included."""
    args = ["--motion", FIXTURES / motion, "--trials", "4", "--out", tmp_path / "cli"]
    for k, v in kw.items():
        args += [f"--{k.replace('_', '-')}", str(v)]
    if grf:
        args += ["--grf", FIXTURES / grf]
    run_cli("analyze", *args)
    a = sitstand.analyze(FIXTURES / motion, grf=None if grf is None else FIXTURES / grf, trials=4, **kw)
    back = pickle.loads(pickle.dumps(a))
    assert back.recording == a.recording
    assert back.legs == a.legs and back.warnings == a.warnings
    assert_frame_equals_csv(back.kinematics, tmp_path / "cli" / "kinematics.csv")
    back.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", tmp_path / "cli")
    back.write(tmp_path / "py_no_figures", figures=False)
    assert not any(p.startswith("rise_1/figures") for p in tree(tmp_path / "py_no_figures"))


def test_a_corrupt_pickle_is_an_error_not_a_crash():
    state = pickle.dumps(sitstand.analyze(FIXTURES / "legs_rise.mot", trials=0))
    with pytest.raises(ValueError, match="not a pickled sitstand recording analysis"):
        sitstand._native.AnalysisHandle._from_state(b"\x93\x01\x02")
    assert len(state) > 1000
