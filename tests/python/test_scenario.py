"""`sitstand.Scenario`: the default, TOML files and text, overrides, and errors exactly as the
command line's."""

import pickle

import pytest

import sitstand
from conftest import assert_same_files, cli_error, run_cli


def test_the_default_is_the_clis_effective_scenario():
    s = sitstand.Scenario.default()
    assert s.get("body.mass_kg") == 73.8
    assert "[postures]" in sitstand.DEFAULT_TOML


def test_the_paper_calibrated_preset_is_the_clis(tmp_path):
    """`Scenario.default(preset=...)` is `--preset`: the same scenario and, through a movement
    and an advice, the same files, labelled as calibrated."""
    cal = sitstand.Scenario.default(preset="paper-calibrated")
    assert cal.preset == "paper-calibrated" and sitstand.Scenario.default().preset == "literature"
    assert cal.get("muscles.force_length.width") == 0.8
    assert sitstand.Scenario.default(preset="literature") == sitstand.Scenario.default()
    assert cal == sitstand.Scenario.from_toml('preset = "paper-calibrated"\n')
    sitstand.movement_results(16, 17, scenario=cal).write(tmp_path / "py")
    run_cli("movement", "--hip-x-cm", "16", "--trunk-deg", "17", "--preset", "paper-calibrated",
            "--out", tmp_path / "cli")
    assert_same_files(tmp_path / "py", tmp_path / "cli")
    assert "PAPER-CALIBRATED" in (tmp_path / "py" / "figures" / "fig6_movement.svg").read_text()
    sitstand.advise(scenario=cal, trials=0).write(tmp_path / "py_advice")
    run_cli("advise", "--preset", "paper-calibrated", "--trials", "0", "--out", tmp_path / "cli_advice")
    assert_same_files(tmp_path / "py_advice", tmp_path / "cli_advice")


def test_an_unknown_preset_names_the_argument_and_the_allowed_names():
    with pytest.raises(sitstand.ArgumentError, match=r"preset: unknown preset 'paper'|preset: unknown preset \"paper\""):
        sitstand.Scenario.default(preset="paper")
    with pytest.raises(ValueError, match="literature, paper-calibrated"):
        sitstand.Scenario.default(preset="paper")


def test_from_toml_reads_a_path_or_text_and_round_trips(tmp_path):
    (tmp_path / "a.toml").write_text("[chair]\nseat_height_m = 0.45\n")
    by_path = sitstand.Scenario.from_toml(tmp_path / "a.toml")
    by_str_path = sitstand.Scenario.from_toml(str(tmp_path / "a.toml"))
    by_text = sitstand.Scenario.from_toml("[chair]\nseat_height_m = 0.45\n")
    assert by_path == by_str_path == by_text
    assert by_path.get("chair.seat_height_m") == 0.45
    assert sitstand.Scenario.from_toml(by_path.to_toml()) == by_path
    assert by_path != sitstand.Scenario.default()


def test_with_replaces_values_by_dotted_key():
    s = sitstand.Scenario.default().with_(**{"body.mass_kg": 60, "chair.seat_height_m": 0.45})
    assert (s.get("body.mass_kg"), s.get("chair.seat_height_m")) == (60.0, 0.45)
    j2 = s.with_(**{"optimisation.objectives": ["stress_squared"]})
    assert "objectives = [\"stress_squared\"]" in j2.to_toml()
    assert sitstand.Scenario.default().with_() == sitstand.Scenario.default()
    assert s.digest != sitstand.Scenario.default().digest
    assert s.with_(**{"sensitivity.trials": 50}).study_digest == s.study_digest


@pytest.mark.parametrize(
    "toml",
    [
        "[body]\nheight_m = 9.0\n",
        "[body]\nno_such_key = 1\n",
        "[chair]\nseat_height_m = \"high\"\n",
        "this is not toml",
    ],
)
def test_config_errors_are_value_errors_with_the_clis_message(tmp_path, toml):
    path = tmp_path / "bad.toml"
    path.write_text(toml)
    with pytest.raises(sitstand.ConfigError) as e:
        sitstand.Scenario.from_toml(path)
    assert isinstance(e.value, ValueError) and isinstance(e.value, sitstand.InputError)
    assert str(e.value) == cli_error("reproduce", "--config", path, "--out", tmp_path / "o")


def test_an_out_of_range_override_names_the_key_and_the_range(tmp_path):
    with pytest.raises(sitstand.ConfigError) as e:
        sitstand.Scenario.default().with_(**{"body.height_m": 9.0})
    (tmp_path / "h.toml").write_text("[body]\nheight_m = 9.0\n")
    assert str(e.value) == cli_error("reproduce", "--config", tmp_path / "h.toml", "--out", tmp_path / "o")
    assert "body.height_m" in str(e.value) and "allowed" in str(e.value)
    with pytest.raises(sitstand.ConfigError, match="optimisation.objectives"):
        sitstand.Scenario.default().with_(**{"optimisation.objectives": 3})
    with pytest.raises(sitstand.ConfigError, match="unknown configuration key 'chair.height'"):
        sitstand.Scenario.default().with_(**{"chair.height": 1.0})


def test_a_missing_file_is_a_config_error_naming_it(tmp_path):
    with pytest.raises(sitstand.ConfigError, match="cannot read configuration file"):
        sitstand.Scenario.from_toml(tmp_path / "missing.toml")


def test_scenarios_pickle():
    s = sitstand.Scenario.default().with_(**{"body.mass_kg": 61.5})
    assert pickle.loads(pickle.dumps(s)) == s
