"""`sitstand.sensitivity()` against `sitstand sensitivity`, shards and their merge, pickling."""

import json
import pickle

import pandas as pd
import pytest

import sitstand
from conftest import assert_frame_equals_csv, assert_no_python_objects, assert_same_files, cli_error, run_cli

TRIALS, SEED = 24, 11


@pytest.fixture(scope="module")
def cli_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("sensitivity")
    run_cli("sensitivity", "--trials", TRIALS, "--seed", SEED, "--quiet", "--out", out)
    return out


@pytest.fixture(scope="module")
def run():
    return sitstand.sensitivity(TRIALS, SEED)


def test_results_are_the_clis_files(run, cli_out, tmp_path):
    assert run.summary == json.loads((cli_out / "sensitivity.json").read_text())
    assert_frame_equals_csv(run.trials, cli_out / "trials.csv")
    assert_frame_equals_csv(run.movements, cli_out / "movements_uncertainty.csv")
    assert_no_python_objects(run.trials)
    run.write(tmp_path / "py")
    assert_same_files(tmp_path / "py", cli_out)


def test_shards_merge_into_exactly_the_single_run(run, cli_out, tmp_path):
    shards = [sitstand.sensitivity(TRIALS, SEED, trials_range=r) for r in [(16, 24), (0, 5), (5, 16)]]
    assert [s.range for s in shards] == [(16, 24), (0, 5), (5, 16)]
    merged = sitstand.merge_sensitivity(shards)
    assert merged == run
    merged.write(tmp_path / "merged")
    assert_same_files(tmp_path / "merged", cli_out)


def test_python_and_cli_shards_mix(run, tmp_path):
    run_cli("sensitivity", "--trials", TRIALS, "--seed", SEED, "--trials-range", "0..10", "--quiet", "--out", tmp_path / "a")
    b = sitstand.sensitivity(TRIALS, SEED, trials_range=(10, TRIALS))
    b.write(tmp_path / "b")
    assert sitstand.merge_sensitivity([tmp_path / "a", str(tmp_path / "b" / "sensitivity_shard.json")]) == run
    assert sitstand.merge_sensitivity([tmp_path / "a", b]) == run
    run_cli("merge-sensitivity", tmp_path / "b", tmp_path / "a", "--out", tmp_path / "cli_merged")
    run.write(tmp_path / "single")
    assert_same_files(tmp_path / "cli_merged", tmp_path / "single")


def test_bad_shard_sets_raise_argument_errors():
    a = sitstand.sensitivity(TRIALS, SEED, trials_range=(0, 10))
    with pytest.raises(sitstand.ArgumentError, match="trials 10..24 are in no shard"):
        sitstand.merge_sensitivity([a])
    with pytest.raises(sitstand.ArgumentError, match="more than one shard"):
        sitstand.merge_sensitivity([a, sitstand.sensitivity(TRIALS, SEED, trials_range=(5, 24))])
    other = sitstand.sensitivity(TRIALS, SEED + 1, trials_range=(10, 24))
    with pytest.raises(sitstand.ArgumentError, match="of another run"):
        sitstand.merge_sensitivity([a, other])
    with pytest.raises(sitstand.ArgumentError, match="no shards to merge"):
        sitstand.merge_sensitivity([])


def test_range_errors_match_the_cli(tmp_path):
    with pytest.raises(sitstand.ArgumentError) as e:
        sitstand.sensitivity(20, trials_range=(10, 30))
    cli = cli_error("sensitivity", "--trials", "20", "--trials-range", "10..30", "--out", tmp_path)
    assert cli == "--" + str(e.value).replace("_", "-", 1)
    with pytest.raises(sitstand.ArgumentError, match="is empty"):
        sitstand.sensitivity(20, trials_range=(5, 5))
    with pytest.raises(sitstand.ArgumentError, match="not \\(start, stop\\)"):
        sitstand.sensitivity(20, trials_range=5)
    with pytest.raises(sitstand.ArgumentError, match="trials"):
        sitstand.sensitivity(0)


def test_results_and_shards_pickle(run):
    back = pickle.loads(pickle.dumps(run))
    assert back == run
    pd.testing.assert_frame_equal(back.movements, run.movements)
    shard = sitstand.sensitivity(TRIALS, SEED, trials_range=(0, 3))
    assert pickle.loads(pickle.dumps(shard)).range == (0, 3)
