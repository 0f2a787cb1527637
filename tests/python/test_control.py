"""Long calls: progress callbacks (plain and tqdm), Ctrl-C (KeyboardInterrupt, nothing
produced), the GIL released while they run, and exceptions raised by a callback."""

import subprocess
import sys
import textwrap
import threading
import time

import pytest
from tqdm import tqdm

import sitstand


def test_progress_counts_to_the_total_without_going_back():
    seen = []
    sitstand.sensitivity(40, progress=lambda done, total: seen.append((done, total)))
    assert seen, "progress was reported"
    assert seen[-1] == (40, 40)
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:]))
    assert {t for _, t in seen} == {40}


@pytest.mark.parametrize("call", ["reproduce", "sweep", "advise"])
def test_every_long_call_reports_progress_to_its_end(call):
    seen = []
    p = lambda d, t: seen.append((d, t))
    if call == "reproduce":
        sitstand.reproduce(progress=p)
    elif call == "sweep":
        sitstand.sweep({"movement.duration_s": (1.5, 2.5, 0.5)}, progress=p)
    else:
        sitstand.advise(progress=p)
    assert seen and seen[-1][0] == seen[-1][1]


def test_a_tqdm_bar_follows_the_run():
    with tqdm(disable=False, file=open("/dev/null", "w")) as bar:
        sitstand.sensitivity(20, progress=bar)
        assert (bar.n, bar.total) == (20, 20)


def test_an_exception_in_the_callback_stops_the_run():
    def fail(done, total):
        raise RuntimeError("stop here")

    t0 = time.monotonic()
    with pytest.raises(RuntimeError, match="stop here"):
        sitstand.sensitivity(2000, progress=fail)
    assert time.monotonic() - t0 < 10


def test_the_gil_is_released_while_a_call_runs():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=count)
    t.start()
    t0 = time.monotonic()
    sitstand.sensitivity(60)
    elapsed = time.monotonic() - t0
    stop.set()
    t.join()
    during = [x for x in ticks if t0 <= x <= t0 + elapsed]
    # A thread waiting on the GIL would tick at most every switch interval of a busy holder;
    # here it ticks freely (≥ a third of the 5 ms ticks the run's duration allows).
    assert len(during) >= elapsed / 0.005 / 3, (len(during), elapsed)


CTRL_C = textwrap.dedent(
    """
    import os, signal, threading, time, sitstand
    # Python's own Ctrl-C handler, as in a terminal; a process started from a background job
    # inherits SIGINT ignored, and then Python installs none.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    t0 = time.monotonic()
    try:
        sitstand.sensitivity(100000)
    except KeyboardInterrupt:
        print("interrupted after %.2f s" % (time.monotonic() - t0))
    else:
        print("finished")
    """
)


def test_ctrl_c_raises_keyboard_interrupt_promptly():
    p = subprocess.run([sys.executable, "-c", CTRL_C], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    out = p.stdout.strip()
    assert out.startswith("interrupted after"), out
    assert float(out.split()[2]) < 5.0, out


CTRL_C_WRITE = textwrap.dedent(
    """
    import os, signal, sys, threading, sitstand
    out = sys.argv[1]
    signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal (see CTRL_C)
    threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    try:
        sitstand.sensitivity(100000).write(out)
    except KeyboardInterrupt:
        print("interrupted", os.path.exists(out))
    """
)


def test_an_interrupted_run_writes_nothing(tmp_path):
    out = tmp_path / "never"
    p = subprocess.run([sys.executable, "-c", CTRL_C_WRITE, str(out)], capture_output=True, text=True, timeout=120)
    assert p.stdout.strip() == "interrupted False", p.stderr
