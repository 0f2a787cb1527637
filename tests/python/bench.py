"""Speed of the Python package against the command line (figures in BENCHMARKS.md).

    tests/python/run.sh --co -q >/dev/null   # builds and installs the wheel (target/py-wheel-venv)
    target/py-wheel-venv/bin/python tests/python/bench.py [ROUNDS]

1. reproduce: the CLI's `sitstand reproduce --out DIR` (a process: compute, figures, files) against
   `sitstand.reproduce().write(DIR)` in one Python process (the same work), and the computation
   alone (the CLI's own "solved … in X s" against `sitstand.reproduce()`). Rounds alternate.
2. movement frames: `sitstand.movement(14, 11)` split into the Rust call and the DataFrame
   (numpy arrays that take over the Rust vectors: no per-value copy), beside building the same
   DataFrame from Python lists (what a per-element conversion costs).
3. Dask: a 200-trial sensitivity run as 8 shards on a LocalCluster of 2 workers, merged, against
   `sitstand sensitivity --trials 200`.
"""

import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

import sitstand

REPO = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("SITSTAND_BIN", REPO / "target" / "release" / "sitstand"))
ROUNDS = int(sys.argv[1]) if len(sys.argv) > 1 else 7


def cli(*args):
    t0 = time.perf_counter()
    p = subprocess.run([str(BIN), *args], capture_output=True, text=True, check=True)
    return time.perf_counter() - t0, p


def med(xs):
    return statistics.median(xs)


def reproduce(tmp):
    sitstand.reproduce()  # warm the pool and the page cache
    cli("reproduce", "--out", str(tmp / "warm"))
    cli_wall, cli_compute, py_wall, py_compute = [], [], [], []
    for i in range(ROUNDS):
        wall, p = cli("reproduce", "--out", str(tmp / f"cli{i}"))
        cli_wall.append(wall)
        cli_compute.append(float(re.search(r"frame problems in ([0-9.]+) s", p.stderr).group(1)))
        t0 = time.perf_counter()
        study = sitstand.reproduce()
        t1 = time.perf_counter()
        study.write(tmp / f"py{i}")
        t2 = time.perf_counter()
        py_compute.append(t1 - t0)
        py_wall.append(t2 - t0)
    print(f"reproduce, {ROUNDS} alternating rounds (median [min, max]):")
    for name, xs in [
        ("CLI `sitstand reproduce --out DIR` (process wall)", cli_wall),
        ("Python `reproduce().write(DIR)`", py_wall),
        ("CLI computation (its 'solved … in')", cli_compute),
        ("Python `reproduce()`", py_compute),
    ]:
        print(f"  {name:<52} {med(xs):.3f} s [{min(xs):.3f}, {max(xs):.3f}]")
    print(f"  ratio Python/CLI, same work (files written): {med(py_wall) / med(cli_wall):.3f}")
    print(f"  ratio Python/CLI, computation:               {med(py_compute) / med(cli_compute):.3f}")


def frames():
    from sitstand._frames import frame

    n = 200
    m = sitstand.movement_results(14, 11)
    t_call, t_native, t_frame = [], [], []
    for _ in range(n):
        t0 = time.perf_counter()
        m = sitstand.movement_results(14, 11)
        t1 = time.perf_counter()
        native = m._h.frames(0)
        t2 = time.perf_counter()
        df = frame(native)
        t3 = time.perf_counter()
        t_call.append(t1 - t0)
        t_native.append(t2 - t1)
        t_frame.append(t3 - t2)
    floats = [(name, v) for name, kind, v, _ in native if kind == "float"]
    shared = sum(np.shares_memory(df[name].to_numpy(), v) for name, v in floats)
    owner = floats[0][1].base
    print(f"movement(14, 11): {len(df)} frames × {df.shape[1]} columns, {n} calls (median):")
    print(f"  Rust call (run_movement, GIL released)            {1e3 * med(t_call):.3f} ms")
    print(f"  the frames table as numpy columns (Rust → numpy)  {1e3 * med(t_native):.3f} ms")
    print(f"  DataFrame from those columns                      {1e3 * med(t_frame):.3f} ms")
    print(f"  float columns sharing memory with the Rust vectors: {shared} of {len(floats)}"
          f" (owner {type(owner).__name__})")
    study = sitstand.reproduce()
    for label, get in [("movement frames", lambda: m._h.frames(0)),
                       ("study movements", lambda: study._h.movements())]:
        native = get()
        lists = [(name, kind, v.tolist(), e) for name, kind, v, e in native]
        t_arrays, t_lists = [], []
        for _ in range(50):
            cols = get()
            t0 = time.perf_counter()
            frame(cols)
            t_arrays.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            # What a binding handing Python objects costs on top: each value converted back.
            frame([(name, kind, np.array(v), e) for name, kind, v, e in lists])
            t_lists.append(time.perf_counter() - t0)
        rows = len(native[0][2])
        print(f"  {label} ({rows} rows × {len(native)} columns): DataFrame from the arrays "
              f"{1e3 * med(t_arrays):.3f} ms, from per-value Python lists {1e3 * med(t_lists):.3f} ms")


def dask_shards(tmp):
    from dask.distributed import Client, LocalCluster

    cli("sensitivity", "--trials", "200", "--quiet", "--out", str(tmp / "warm_s"))
    t_cli, _ = cli("sensitivity", "--trials", "200", "--quiet", "--out", str(tmp / "s_cli"))
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        client.submit(sitstand.sensitivity, 200, trials_range=(0, 1), pure=False).result()  # warm
        t0 = time.perf_counter()
        futures = [client.submit(sitstand.sensitivity, 200, trials_range=(a, a + 25), pure=False)
                   for a in range(0, 200, 25)]
        shards = client.gather(futures)
        t1 = time.perf_counter()
        run = sitstand.merge_sensitivity(shards)
        t2 = time.perf_counter()
    run.write(tmp / "s_dask")
    same = all((tmp / "s_cli" / f).read_bytes() == (tmp / "s_dask" / f).read_bytes()
               for f in ["sensitivity.json", "trials.csv", "movements_uncertainty.csv"])
    print("sensitivity, 200 trials:")
    print(f"  CLI `sitstand sensitivity --trials 200` (wall)  {t_cli:.2f} s")
    print(f"  Dask, 8 shards on 2 workers (compute + gather)  {t1 - t0:.2f} s")
    print(f"  merge_sensitivity                               {t2 - t1:.2f} s")
    print(f"  merged files byte-identical to the CLI's: {same}")


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        reproduce(tmp)
        frames()
        dask_shards(tmp)
