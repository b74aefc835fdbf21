"""Ctrl-C stops a Rust-side run or plan (issue 12: the executor's cancel token).

A timer thread sends SIGINT to this process while `minimize` or `Scenario.plan` works with the
GIL released; Python's handler raises KeyboardInterrupt on the main thread, which cancels the
run at the engine's next safe point. Without the wiring the call would run to its (huge) budget.
"""

import os
import signal
import threading
import time

import pytest

import firepath
from firepath import benchmarks


def _interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.skipif(os.name != "posix", reason="SIGINT by os.kill needs POSIX")
def test_ctrl_c_cancels_a_rust_run_and_the_next_run_is_unaffected():
    uf1 = benchmarks.get("UF1")
    before = firepath.minimize(uf1, algorithm="nsga2", evaluations=800, seed=3)
    timer = _interrupt_after(0.5)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        # about 10^9 evaluations: minutes of work without the interrupt
        firepath.minimize(uf1, algorithm="nsga2", evaluations=1_000_000_000, seed=3)
    timer.join()
    assert time.monotonic() - started < 30
    after = firepath.minimize(uf1, algorithm="nsga2", evaluations=800, seed=3)
    assert (before.F == after.F).all() and after.evaluations == 800


@pytest.mark.skipif(os.name != "posix", reason="SIGINT by os.kill needs POSIX")
def test_ctrl_c_cancels_a_python_callable_run():
    def f(x):
        return [x[0], 1.0 - x[0]]

    timer = _interrupt_after(0.5)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        firepath.minimize(f, ([0.0, 0.0], [1.0, 1.0]), 2, evaluations=1_000_000_000)
    timer.join()
    assert time.monotonic() - started < 30


@pytest.mark.skipif(os.name != "posix", reason="SIGINT by os.kill needs POSIX")
def test_ctrl_c_cancels_a_plan():
    sc = firepath.Scenario.load("default")
    timer = _interrupt_after(0.5)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sc.plan(evaluations=1_000_000_000, threads=1)
    timer.join()
    assert time.monotonic() - started < 30
