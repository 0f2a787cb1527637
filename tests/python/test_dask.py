"""The issue's identity: a LocalCluster of 2 workers runs a 200-trial sensitivity analysis as 8
shards, and the merged result's files are byte-identical to `sitstand sensitivity --trials 200`.
Recordings travel too: an analysis and an advice from a motion computed on the workers write the
command line's files."""

import pytest
from dask.distributed import Client, LocalCluster

import sitstand
from conftest import REPO, assert_same_files, run_cli

RECORDING = REPO / "tests" / "fixtures" / "recordings" / "legs_rise.mot"


def test_eight_dask_shards_merge_into_the_clis_200_trial_run(tmp_path):
    run_cli("sensitivity", "--trials", "200", "--quiet", "--out", tmp_path / "cli")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        # The task is sitstand's own function (importable on every worker).
        futures = [
            client.submit(sitstand.sensitivity, 200, trials_range=(a, a + 25), pure=False)
            for a in range(0, 200, 25)
        ]
        shards = client.gather(futures)
        workers = set(client.run(lambda: 1))
        analysis = client.submit(sitstand.analyze, RECORDING, trials=3, pure=False).result()
        advice = client.submit(sitstand.advise_from_motion, RECORDING, trials=3, pure=False).result()
    assert len(workers) == 2
    assert sorted(s.range for s in shards) == [(a, a + 25) for a in range(0, 200, 25)]
    merged = sitstand.merge_sensitivity(shards)
    merged.write(tmp_path / "dask")
    assert_same_files(tmp_path / "dask", tmp_path / "cli")
    run_cli("analyze", "--motion", RECORDING, "--trials", "3", "--out", tmp_path / "cli_analysis")
    analysis.write(tmp_path / "dask_analysis")
    assert_same_files(tmp_path / "dask_analysis", tmp_path / "cli_analysis")
    run_cli("advise", "--from-motion", RECORDING, "--trials", "3", "--out", tmp_path / "cli_advice")
    advice.write(tmp_path / "dask_advice")
    assert_same_files(tmp_path / "dask_advice", tmp_path / "cli_advice")
