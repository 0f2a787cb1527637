#!/usr/bin/env python3
"""A bounded load test of `sitstand serve` on loopback (Python's standard library only).

Starts its own server (`sitstand serve --port 0`, on 127.0.0.1), runs each profile — CLIENTS
threads for SECONDS, each a client sending requests one after another (closed loop) or one every
PACE seconds (a person changing a field) — samples the server's resident memory, prints the
latency figures and fails when a request errs or the memory grows. Every request goes to
127.0.0.1 only, and every loop stops by itself.

    scripts/loadtest.py [--bin target/release/sitstand] [--clients 20] [--seconds 30]
                        [--profile NAME ...] [--json FILE]

Profiles (BENCHMARKS.md lists their figures):
  advice-paced     advice, every request different (no cache), one per client every 3 s
  study-paced      the coarse-grid study, every request different, one per client every 3 s
  mixed-paced      both at once (10 clients each), as the CI stage runs it
  advice-closed    advice, every request different, back to back (the cores' throughput)
  study-closed     the coarse-grid study, every request different, back to back
  study-full-same  the paper-grid study, all clients the same request (the cache)
"""
import argparse
import http.client
import itertools
import json
import os
import re
import statistics
import subprocess
import sys
import threading
import time

PROFILES = {
    # name: (kind, pace_s or None for closed loop, distinct inputs?, cache on?)
    "advice-paced": (["advice"], 3.0, True, False),
    "study-paced": (["study"], 3.0, True, False),
    "mixed-paced": (["advice", "study"], 3.0, True, False),
    "advice-closed": (["advice"], None, True, False),
    "study-closed": (["study"], None, True, False),
    "study-full-same": (["study-full"], None, False, True),
}


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def body(kind, i, distinct):
    # Distinct inputs defeat the cache: masses 50.000, 50.001, … kg (same cost per request).
    mass = round(50 + 0.001 * i, 3) if distinct else 70.0
    if kind == "advice":
        return "/api/advice", {"mass_kg": mass, "trials": 10}
    if kind == "study":
        return "/api/study", {"mass_kg": mass, "grid": "coarse"}
    return "/api/study", {"mass_kg": mass}


def cpu_s(pid):
    """Processor time (user + system, every thread) the process has used so far, s."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def load_average():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def percentile(xs, q):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    k = (len(xs) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


def run_profile(binary, name, clients, seconds):
    kinds, pace, distinct, cache = PROFILES[name]
    args = [binary, "serve", "--port", "0", "--bind", "127.0.0.1"]
    if not cache:
        args += ["--cache-mb", "0"]
    server = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = server.stdout.readline()
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        if not m:
            raise SystemExit(f"no URL from sitstand serve: {line!r}")
        port = int(m.group(1))
        counter = itertools.count()
        lock = threading.Lock()
        results = []  # (kind, status, seconds)
        stop_at = time.monotonic() + seconds

        def client(c):
            kind = kinds[c % len(kinds)]
            conn = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
            next_at = time.monotonic() + (pace * c / clients if pace else 0.0)
            while True:
                if pace:
                    delay = next_at - time.monotonic()
                    if delay > 0:
                        time.sleep(delay)
                    next_at += pace
                if time.monotonic() >= stop_at:
                    break
                path, payload = body(kind, next(counter), distinct)
                data = json.dumps(payload).encode()
                t0 = time.perf_counter()
                try:
                    conn.request("POST", path, data, {"Content-Type": "application/json"})
                    r = conn.getresponse()
                    r.read()
                    status = r.status
                except (OSError, http.client.HTTPException) as e:
                    status = f"{type(e).__name__}"
                    conn.close()
                    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
                dt = time.perf_counter() - t0
                with lock:
                    results.append((kind, status, dt))
            conn.close()

        memory = []
        sampling = threading.Event()

        def sample():
            while not sampling.is_set():
                memory.append((time.monotonic(), rss_kb(server.pid)))
                time.sleep(0.25)

        sampler = threading.Thread(target=sample)
        sampler.start()
        threads = [threading.Thread(target=client, args=(c,)) for c in range(clients)]
        t_start = time.monotonic()
        cpu_start, load_start = cpu_s(server.pid), load_average()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        elapsed = time.monotonic() - t_start
        cpu_used, load_end = cpu_s(server.pid) - cpu_start, load_average()
        sampling.set()
        sampler.join()
    finally:
        server.send_signal(2)
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
    # The server's processor time per answer (every thread): what bounds how many answers the
    # cores give per second, whatever else the machine runs (the load averages say how much).
    out = {"profile": name, "clients": clients, "seconds": round(elapsed, 1), "pace_s": pace,
           "server_cpu_ms_per_request": round(1000 * cpu_used / max(len(results), 1), 1),
           "load_average": [load_start, load_end], "kinds": {}}
    for kind in kinds:
        rs = [r for r in results if r[0] == kind]
        ok = [r[2] for r in rs if r[1] == 200]
        out["kinds"][kind] = {
            "requests": len(rs),
            "ok": len(ok),
            "errors": sorted({str(r[1]) for r in rs if r[1] != 200}),
            "error_count": len(rs) - len(ok),
            "per_s": round(len(rs) / elapsed, 2),
            "p50_ms": round(1000 * percentile(ok, 0.50), 1),
            "p95_ms": round(1000 * percentile(ok, 0.95), 1),
            "p99_ms": round(1000 * percentile(ok, 0.99), 1),
            "max_ms": round(1000 * max(ok), 1) if ok else None,
        }
    # Memory: the largest RSS of each third of the run.
    thirds = [[], [], []]
    for t, kb in memory:
        thirds[min(2, int(3 * (t - t_start) / max(elapsed, 1e-9)))].append(kb)
    peaks = [max(x) if x else 0 for x in thirds]
    out["rss_mb"] = {"first_third_max": round(peaks[0] / 1024, 1),
                     "middle_third_max": round(peaks[1] / 1024, 1),
                     "last_third_max": round(peaks[2] / 1024, 1)}
    # Flat: the last third holds no more than the first third plus 25 % and 16 MB.
    out["memory_flat"] = peaks[2] <= peaks[0] * 1.25 + 16 * 1024
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bin", default=os.path.join(os.path.dirname(__file__), "..", "target", "release", "sitstand"))
    p.add_argument("--clients", type=int, default=20)
    p.add_argument("--seconds", type=float, default=30.0)
    p.add_argument("--profile", action="append", choices=sorted(PROFILES))
    p.add_argument("--json", help="write the figures to this file")
    a = p.parse_args()
    if not (1 <= a.clients <= 200 and 1 <= a.seconds <= 600):
        raise SystemExit("--clients 1..200, --seconds 1..600")
    failed = False
    figures = []
    for name in a.profile or ["mixed-paced"]:
        r = run_profile(a.bin, name, a.clients, a.seconds)
        figures.append(r)
        print(f"{name}: {a.clients} clients for {r['seconds']} s"
              + (f", one request per client every {r['pace_s']} s" if r["pace_s"] else ", back to back"))
        for kind, k in r["kinds"].items():
            print(f"  {kind:10} {k['requests']:5} requests ({k['per_s']}/s), {k['error_count']} errors; "
                  f"latency p50 {k['p50_ms']} ms, p95 {k['p95_ms']} ms, p99 {k['p99_ms']} ms, max {k['max_ms']} ms")
            if k["error_count"] or k["ok"] == 0:
                print(f"  FAILED: {kind} errors {k['errors']}")
                failed = True
        print(f"  server processor time {r['server_cpu_ms_per_request']} ms per request; "
              f"load average {r['load_average'][0]:.2f} at the start, {r['load_average'][1]:.2f} at the end")
        m = r["rss_mb"]
        print(f"  server memory (RSS, max per third): {m['first_third_max']} / {m['middle_third_max']} / "
              f"{m['last_third_max']} MB — {'flat' if r['memory_flat'] else 'GROWING'}")
        failed |= not r["memory_flat"]
    if a.json:
        with open(a.json, "w") as f:
            json.dump(figures, f, indent=2)
    if failed:
        sys.exit(1)
    print(f"{len(figures)} passed, 0 failed")


if __name__ == "__main__":
    main()
