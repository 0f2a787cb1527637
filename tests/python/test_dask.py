"""The issue's identity: a LocalCluster of 2 workers runs a 200-trial sensitivity analysis as 8
shards, and the merged result's files are byte-identical to `sitstand sensitivity --trials 200`."""

import pytest
from dask.distributed import Client, LocalCluster

import sitstand
from conftest import assert_same_files, run_cli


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
    assert len(workers) == 2
    assert sorted(s.range for s in shards) == [(a, a + 25) for a in range(0, 200, 25)]
    merged = sitstand.merge_sensitivity(shards)
    merged.write(tmp_path / "dask")
    assert_same_files(tmp_path / "dask", tmp_path / "cli")
