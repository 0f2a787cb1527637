"""`sitstand.reproduce()` against `sitstand reproduce`: the summary, the movements table, the
comparison, the figures and the written files."""

import json
import pickle

import pandas as pd
import pytest

import sitstand
from conftest import assert_frame_equals_csv, assert_no_python_objects, assert_same_files, run_cli, tree


@pytest.fixture(scope="module")
def study():
    return sitstand.reproduce()


@pytest.fixture(scope="module")
def cli_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    run_cli("reproduce", "--out", out)
    return out


def test_the_papers_study_adopts_the_movements_the_cli_adopts(study, cli_out):
    summary = json.loads((cli_out / "summary.json").read_text())
    assert study.summary == summary
    assert study.summary["movements_adopted"] == summary["movements_adopted"]


def test_movements_is_movements_csv(study, cli_out):
    df = study.movements
    assert_frame_equals_csv(df, cli_out / "movements.csv")
    assert df["hip_x_cm"].dtype == "float64"
    assert df["adopted"].dtype == bool
    assert str(df["feasible_activation_squared"].dtype) == "boolean"  # missing where rejected
    assert str(df["reject_reason"].dtype) == "category"
    assert_no_python_objects(df)


def test_comparison_is_comparison_json(study, cli_out):
    records = json.loads((cli_out / "comparison.json").read_text())
    assert study.comparison_records == records
    df = study.comparison
    assert len(df) == sum(len(r["sitstand"]) for r in records)
    first = records[0]
    row = df.iloc[0]
    assert (row["key"], row["paper"], row["column"]) == (first["key"], first["paper"], first["sitstand"][0]["column"])


def test_write_gives_the_clis_files_byte_for_byte(study, cli_out, tmp_path):
    paths = study.write(tmp_path / "py")
    assert sorted(paths) == sorted(tree(cli_out))
    assert_same_files(tmp_path / "py", cli_out)


def test_figures_are_the_written_svgs(study, cli_out):
    figs = study.figures()
    svgs = {p[len("figures/"):-4]: b for p, b in tree(cli_out).items() if p.endswith(".svg")}
    assert sorted(figs) == sorted(svgs)
    for name, svg in figs.items():
        assert svg.encode() == svgs[name], name


def test_featured_movements_come_frame_by_frame(study):
    normal = study.featured("normal")
    assert len(normal) > 100 and list(normal.columns)[:2] == ["time_s", "hip_flexion_deg"]
    assert normal["time_s"].iloc[0] == 0.0
    j2 = study.featured("min_hjcf", "J2")
    assert list(j2.columns) == list(normal.columns)
    with pytest.raises(sitstand.ArgumentError, match="allowed: normal, min_hjcf, max_hjcf"):
        study.featured("nope")


def test_a_study_pickles_and_writes_the_same_files_after(study, cli_out, tmp_path):
    back = pickle.loads(pickle.dumps(study))
    assert back.summary == study.summary
    pd.testing.assert_frame_equal(back.movements, study.movements)
    back.write(tmp_path / "unpickled")
    assert_same_files(tmp_path / "unpickled", cli_out)


def test_a_scenario_runs_as_the_cli_runs_its_file(tmp_path):
    toml = "[postures]\nhip_x_step_cm = 4\ntrunk_step_deg = 4\n[body]\nmass_kg = 60\n"
    (tmp_path / "s.toml").write_text(toml)
    run_cli("reproduce", "--config", tmp_path / "s.toml", "--out", tmp_path / "cli")
    s = sitstand.Scenario.from_toml(tmp_path / "s.toml")
    st = sitstand.reproduce(s)
    assert st.summary == json.loads((tmp_path / "cli" / "summary.json").read_text())
    st.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", tmp_path / "cli")
