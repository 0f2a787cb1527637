"""`sitstand.Scenario`: the default, TOML files and text, overrides, and errors exactly as the
command line's."""

import pickle

import pytest

import sitstand
from conftest import cli_error, run_cli


def test_the_default_is_the_clis_effective_scenario():
    s = sitstand.Scenario.default()
    assert s.get("body.mass_kg") == 73.8
    assert "[postures]" in sitstand.DEFAULT_TOML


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
