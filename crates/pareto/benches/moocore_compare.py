#!/usr/bin/env python3
"""Times firepath's hypervolume and IGD against moocore on the same point sets.

Run by hand (never in CI; it installs moocore and numpy from PyPI into a
virtual environment under /tmp):

    python3 crates/pareto/benches/moocore_compare.py

Steps: create /tmp/firepath-moocore-venv (if missing) and pip install moocore
numpy into it; build and run the `indicator_timing` example in release mode to
write the seeded point sets (200 points on the unit sphere in 3, 4, 5
objectives; 100 vs 10,000 points for IGD) as CSV; time firepath on those files
(`indicator_timing time`); time moocore on the same files with the same
protocol (thread CPU time, median of 5 batches, each >= 0.2 s; CPU time
because the machine is shared and wall time swings with its load), alternating the two tools for
3 rounds; print one table with both times, the ratio firepath / moocore and
both values.
"""

import os
import subprocess
import sys
import tempfile
from pathlib import Path

VENV = Path("/tmp/firepath-moocore-venv")
ROUNDS = 3
CRATE = Path(__file__).resolve().parent.parent
WORKSPACE = CRATE.parent.parent

MOOCORE_TIMER = r"""
import sys, time
import numpy as np
import moocore

def timed(f):
    value = f()
    per_call = []
    for _ in range(5):
        start = time.perf_counter()
        cpu_start = time.thread_time()
        reps = 0
        while reps < 3 or time.perf_counter() - start < 0.2:
            f()
            reps += 1
        per_call.append((time.thread_time() - cpu_start) / reps)
    per_call.sort()
    return per_call[2], value

d = sys.argv[1]
for m in (3, 4, 5):
    pts = np.loadtxt(f"{d}/hv_m{m}.csv", delimiter=",", ndmin=2)
    ref = np.full(m, 1.1)
    t, v = timed(lambda: moocore.hypervolume(pts, ref=ref))
    print(f"hv_m{m}\t{t!r}\t{float(v)!r}")
front = np.loadtxt(f"{d}/igd_front.csv", delimiter=",", ndmin=2)
reference = np.loadtxt(f"{d}/igd_reference.csv", delimiter=",", ndmin=2)
t, v = timed(lambda: moocore.igd(front, ref=reference))
print(f"igd_100_vs_10000\t{t!r}\t{float(v)!r}")
print(f"# moocore {moocore.__version__}, numpy {np.__version__}", file=sys.stderr)
"""


def run(cmd, **kw):
    shown = ["<moocore timer>" if "\n" in str(c) else str(c) for c in cmd]
    print("+", " ".join(shown), file=sys.stderr)
    return subprocess.run(cmd, check=True, text=True, **kw)


def parse(text):
    rows = {}
    for line in text.strip().splitlines():
        name, seconds, value = line.split("\t")
        rows[name] = (float(seconds), float(value))
    return rows


def main():
    python = VENV / "bin" / "python"
    if not python.exists():
        run([sys.executable, "-m", "venv", str(VENV)])
    run([str(python), "-m", "pip", "install", "--quiet", "moocore", "numpy"])

    example = ["cargo", "run", "--quiet", "--release", "-p", "pareto", "--example", "indicator_timing", "--"]
    rounds = []
    with tempfile.TemporaryDirectory(prefix="firepath-hv-sets-") as d:
        run(example + ["write", d], cwd=WORKSPACE)
        # Alternate the two tools ROUNDS times so that a change in machine
        # load hits both; report medians and the median per-round ratio.
        for _ in range(ROUNDS):
            ours = parse(run(example + ["time", d], cwd=WORKSPACE, capture_output=True).stdout)
            theirs_out = run([str(python), "-c", MOOCORE_TIMER, d], capture_output=True)
            sys.stderr.write(theirs_out.stderr)
            rounds.append((ours, parse(theirs_out.stdout)))

    def median(xs):
        xs = sorted(xs)
        return xs[len(xs) // 2]

    ours = {k: (median([r[0][k][0] for r in rounds]), rounds[0][0][k][1]) for k in rounds[0][0]}
    theirs = {k: (median([r[1][k][0] for r in rounds]), rounds[0][1][k][1]) for k in rounds[0][1]}
    ratios = {k: median([r[0][k][0] / r[1][k][0] for r in rounds]) for k in ours}

    print()
    print(f"firepath: `indicator_timing time DIR` (release); moocore: moocore.hypervolume(points, ref=r) / moocore.igd(front, ref=reference)")
    print(f"both: thread CPU time per call, median of 5 batches of >= 0.2 s each, same CSV files; {ROUNDS} alternating rounds, medians shown;"
          " ratio = median of per-round ratios, < 1 means firepath is faster")
    print(f"{'case':<18} {'firepath':>12} {'moocore':>12} {'ratio fp/mc':>12}  {'firepath value':>22} {'moocore value':>22} {'rel diff':>9}")
    for name, (t_ours, v_ours) in ours.items():
        t_theirs, v_theirs = theirs[name]
        rel = abs(v_ours - v_theirs) / abs(v_theirs) if v_theirs else abs(v_ours)
        print(
            f"{name:<18} {t_ours * 1e3:>10.4f}ms {t_theirs * 1e3:>10.4f}ms {ratios[name]:>12.3f}  "
            f"{v_ours:>22.17g} {v_theirs:>22.17g} {rel:>9.1e}"
        )


if __name__ == "__main__":
    os.environ.setdefault("PYTHONHASHSEED", "0")
    main()
