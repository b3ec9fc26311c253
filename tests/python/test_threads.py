"""Runs release the GIL; Ctrl-C stops a run cleanly."""

import os
import signal
import subprocess
import sys
import threading
import time
import _thread

import pytest

import intgrl
from conftest import SINE

# Long runs of the thesis model (DELT 1E-4, interpreted), few output points:
# LONG is 400,000 steps (about half a second), ENDLESS a hundred times more.
LONG = {"K1": 30, "FINTIM": 40.0, "PRDEL": 0.1, "OUTDEL": 0.1}
ENDLESS = {"FINTIM": 4000.0, "PRDEL": 10.0, "OUTDEL": 10.0}


def timed_run(model, out):
    start = time.perf_counter()
    model.run(set=LONG, vars=["TH"], tier="interp")
    out.append(time.perf_counter() - start)


def test_python_runs_while_a_model_runs(sine_model):
    # With the GIL held by the run, the loop below could not advance.
    done = []
    worker = threading.Thread(target=timed_run, args=(sine_model, done))
    worker.start()
    spins = 0
    while worker.is_alive():
        spins += 1
    worker.join()
    assert spins > 10000


def two_threads(model):
    """(wall seconds, process CPU seconds) of two runs on two threads."""
    both = []
    threads = [threading.Thread(target=timed_run, args=(model, both)) for _ in range(2)]
    cpu, start = time.process_time(), time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return time.perf_counter() - start, time.process_time() - cpu


def test_a_short_run_finishes_inside_a_long_one(sine_model):
    # Runs are not serialised (by the GIL or by a lock in the engine): a
    # short run started while a long one is under way finishes before it.
    # Independent of how loaded the machine is.
    long_done, short_done = threading.Event(), threading.Event()
    order = []

    def long_run():
        sine_model.run(set={"FINTIM": 200.0, "PRDEL": 10.0, "OUTDEL": 10.0}, tier="interp")
        order.append("long")
        long_done.set()

    def short_run():
        sine_model.run(set={"K1": 30})
        order.append("short")
        short_done.set()

    first = threading.Thread(target=long_run)
    first.start()
    time.sleep(0.05)
    second = threading.Thread(target=short_run)
    second.start()
    second.join()
    first.join()
    assert order == ["short", "long"]


@pytest.mark.skipif(os.cpu_count() < 2, reason="needs two cores")
def test_two_threads_take_about_the_time_of_one(sine_model):
    # Serialised by a GIL, two runs take twice the time of one and never use
    # more than one core at once. The machine is shared (other builds take
    # cores), so either sign of parallelism passes, on any of three tries:
    # the wall time well under twice one run's, or more than 1.3 cores used;
    # when other work holds the cores, the timing says nothing and is skipped.
    load = os.getloadavg()[0]
    if load > os.cpu_count() - 0.5:
        pytest.skip(f"load average {load:.1f} on {os.cpu_count()} cores: no core is free to time")
    seen = []
    for _ in range(3):
        one = []
        timed_run(sine_model, one)
        wall, cpu = two_threads(sine_model)
        seen.append((round(one[0], 3), round(wall, 3), round(cpu / wall, 2)))
        if wall < 1.7 * one[0] or cpu / wall > 1.3:
            return
    pytest.fail(f"no parallelism seen: (one run s, two threads s, cores used) = {seen}")


def test_keyboard_interrupt_stops_a_run_and_the_model_runs_again(sine_model):
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        sine_model.run(set=ENDLESS, tier="interp")
    assert time.perf_counter() - start < 5.0
    r = sine_model.run(set={"K1": 30})
    assert len(r.time) == 1001


def test_sigint_to_a_python_process_ends_its_run():
    code = ("import intgrl, sys; m = intgrl.load(sys.argv[1]); print('ready', flush=True); "
            f"m.run(set={ENDLESS!r}, tier='interp')")
    env = dict(os.environ)
    child = subprocess.Popen([sys.executable, "-c", code, str(SINE)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, env=env, text=True)
    assert child.stdout.readline().strip() == "ready"
    time.sleep(0.3)
    child.send_signal(signal.SIGINT)
    try:
        _, err = child.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        child.kill()
        raise
    assert child.returncode != 0 and "KeyboardInterrupt" in err


def test_keyboard_interrupt_stops_a_sweep(sine_model):
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        sine_model.sweep(grid={"MU": [0.1, 0.2, 0.3, 0.4]}, metrics={"E": "max(TH)"}, set=ENDLESS,
                         jobs=2, tier="interp")
    assert time.perf_counter() - start < 5.0
