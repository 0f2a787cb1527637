# %% [markdown]
# # A sensitivity run on a Dask cluster
#
# 200 random parameter sets split into 8 shards of 25 trials, computed on a
# `dask.distributed.LocalCluster` of 2 worker processes, merged into exactly the single run:
# the files are byte-identical to `sitstand sensitivity --trials 200`. On a real cluster, replace
# `LocalCluster` by your scheduler's address (`Client("tcp://…")`, dask-jobqueue's
# `SLURMCluster`, …). Run as `python dask_sensitivity.py OUT_DIR`.

# %%
import sys
from pathlib import Path

from dask.distributed import Client, LocalCluster

import sitstand

TRIALS, SHARDS = 200, 8
out = Path(sys.argv[1] if len(sys.argv) > 1 else "dask_out")


def shard(start, stop):
    # Runs on a worker; the shard (a picklable SensitivityShard) travels back.
    return sitstand.sensitivity(TRIALS, trials_range=(start, stop))


if __name__ == "__main__":
    step = TRIALS // SHARDS
    ranges = [(a, min(a + step, TRIALS)) for a in range(0, TRIALS, step)]
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        futures = [client.submit(shard, a, b, pure=False) for a, b in ranges]
        shards = client.gather(futures)
    run = sitstand.merge_sensitivity(shards)
    run.write(out)
    j1 = run.summary["objectives"]["activation_squared"]
    print(f"{run.summary['trials']} trials in {len(shards)} shards; J1 slope median "
          f"{j1['slope_n_per_kg_per_deg']['median']:.3f} N/kg per deg; finding 1 in "
          f"{100 * j1['finding1_fraction']:.0f} % of trials; wrote {out}")
