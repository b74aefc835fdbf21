"""Issue 12 goal: `prob.evaluate` on a (10,000 x n_var) batch reaches at least 0.8x the
throughput of the Rust `evaluate_batch` on the same machine, both measured in this one run.

    python python/bench/throughput.py [--scenario default] [--uav uav1] [--rows 10000] [--repeats 7]

The Rust side is `Problem._rust_evaluate_batch_seconds`: `moo::executor::evaluate_batch` alone,
timed in Rust on rows converted before the clock starts. The Python side is the whole
`prob.evaluate(X)` call as a user makes it (numpy in, checks, conversion, GIL release, numpy
out). Both use rayon's global pool (all cores). Prints medians and the ratio; exits 1 when the
ratio is below 0.8. Then, for information, a whole NSGA-II run on ZDT1 in Rust and on the same
function written in Python (one callback per evaluation).
"""

import argparse
import statistics
import sys
import time

import numpy as np

import firepath


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default="default")
    ap.add_argument("--uav", default="uav1")
    ap.add_argument("--rows", type=int, default=10_000)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--run-evaluations", type=int, default=20_000)
    args = ap.parse_args()

    prob = firepath.Scenario.load(args.scenario).problem(args.uav)
    lower, upper = prob.bounds
    X = np.random.default_rng(12).uniform(lower, upper, size=(args.rows, prob.n_var))
    prob.evaluate(X[:100])  # warm the pool

    rust = prob._rust_evaluate_batch_seconds(X, args.repeats)
    py = []
    for _ in range(args.repeats):
        t = time.perf_counter()
        prob.evaluate(X)
        py.append(time.perf_counter() - t)
    # interleave a second round so that machine-load drift hits both sides alike
    rust += prob._rust_evaluate_batch_seconds(X, args.repeats)
    for _ in range(args.repeats):
        t = time.perf_counter()
        prob.evaluate(X)
        py.append(time.perf_counter() - t)

    r, p = statistics.median(rust), statistics.median(py)
    ratio = r / p
    print(f"batch {args.rows} x {prob.n_var} ({args.scenario}/{args.uav}), {2 * args.repeats} runs each")
    print(f"rust evaluate_batch : median {r * 1e3:8.2f} ms  ({args.rows / r:10.0f} evaluations/s)")
    print(f"python prob.evaluate: median {p * 1e3:8.2f} ms  ({args.rows / p:10.0f} evaluations/s)")
    print(f"throughput ratio python/rust = {ratio:.3f} (goal >= 0.8)")

    # For information (no goal): a whole run on a Python-defined problem, where every
    # evaluation calls back into Python, against the same problem in Rust.
    zdt1 = firepath.benchmarks.get("ZDT1")

    def zdt1_py(x):
        g = 1.0 + 9.0 * x[1:].sum() / (len(x) - 1)
        return (x[0], g * (1.0 - np.sqrt(x[0] / g)))

    runs = {}
    for label, problem, extra in (
        ("rust ZDT1      ", zdt1, {}),
        ("python callable", zdt1_py, {"bounds": zdt1.bounds, "n_obj": 2}),
    ):
        t = time.perf_counter()
        firepath.minimize(problem, algorithm="nsga2", evaluations=args.run_evaluations, seed=1, threads=1, **extra)
        runs[label] = time.perf_counter() - t
        print(f"minimize nsga2, {args.run_evaluations} evaluations, {label}: {runs[label]:.3f} s")
    return 0 if ratio >= 0.8 else 1


if __name__ == "__main__":
    sys.exit(main())
