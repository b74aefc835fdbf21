#!/usr/bin/env python3
"""pymoo peers on firepath's UAV campaign problems (issue #13 goals; not part of CI).

Runs pymoo's AGE-MOEA2, U-NSGA-III, NSGA-III and SMS-EMOA on the lab's UAV problems
(`uav:SCENARIO/UAV`, the earlier UAVs frozen exactly as in a `firepath bench` campaign) and
writes their final fronts into a campaign folder as external fronts
(`DIR/data/pymoo-<algorithm>/<problem>/{FUN,CV,RUN}<run>.{csv,json}`), so that rerunning the
same `firepath bench` command afterwards normalises every front — firepath's and pymoo's —
against one union reference and puts pymoo's columns into `tables.md`.

Evaluation goes through `cargo run --release -p lab --example uav_peer_problem` (one process
per problem, batches over stdin); all runs of a problem step together (pymoo's ask/tell), so one
batch per generation serves every run.

    python3 -m venv /tmp/venv && /tmp/venv/bin/pip install pymoo==0.6.2
    /tmp/venv/bin/python scripts/pymoo_uav_peers.py --out DIR --problems uav:default/uav1 \
        --runs 10 --evaluations 5100 [--seeding none|line|graph] [--algorithms agemoea2,unsga3]

With `--seeding line|graph` the peers are seeded as firepath's executor seeds its algorithms:
the problem's seeds (best first, at most 10 % of N) replace the last members of a uniform
random initial population (pymoo's `sampling=`), so seeded is compared with seeded; `--seeding
none` (default) gives pymoo's own random initial population.
"""

import argparse
import functools
import json
import os
import subprocess
import sys
import time

import numpy as np


def dir_name(problem):
    out = []
    for c in problem:
        if c in "/\\":
            out.append("+")
        elif c.isascii() and (c.isalnum() or c in "._+-"):
            out.append(c)
        else:
            out.append("_")
    return "".join(out)


class Served:
    """A UAV problem served by the lab example."""

    def __init__(self, name, seeding, exe):
        cmd = exe + [name, seeding]
        self.proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                                     bufsize=1 << 20)
        self.info = json.loads(self.proc.stdout.readline())
        self.n_obj = self.info["n_obj"]

    def evaluate(self, X):
        lines = [str(len(X))] + [",".join(repr(float(v)) for v in row) for row in X]
        self.proc.stdin.write("\n".join(lines) + "\n")
        self.proc.stdin.flush()
        rows = [self.proc.stdout.readline() for _ in range(len(X))]
        A = np.array([[float(v) for v in r.split(",")] for r in rows])
        return A[:, : self.n_obj], A[:, self.n_obj:]

    def close(self):
        self.proc.stdin.write("\n")
        self.proc.stdin.flush()
        self.proc.wait()


@functools.lru_cache(maxsize=None)
def reference_directions(n_obj):
    """100 Riesz s-energy directions (pymoo's choice for any M; computed once, it is slow)."""
    from pymoo.util.ref_dirs import get_reference_directions

    return get_reference_directions("energy", n_obj, 100, seed=1)


def make(name, n_obj, sampling):
    from pymoo.operators.sampling.rnd import FloatRandomSampling

    ref = reference_directions(n_obj)
    kw = {"pop_size": 100, "sampling": FloatRandomSampling() if sampling is None else sampling}
    if name == "agemoea2":
        from pymoo.algorithms.moo.age2 import AGEMOEA2
        return AGEMOEA2(**kw)
    if name == "unsga3":
        from pymoo.algorithms.moo.unsga3 import UNSGA3
        return UNSGA3(ref_dirs=ref, **kw)
    if name == "nsga3":
        from pymoo.algorithms.moo.nsga3 import NSGA3
        return NSGA3(ref_dirs=ref, **kw)
    if name == "smsemoa":
        from pymoo.algorithms.moo.sms import SMSEMOA
        return SMSEMOA(**kw)
    raise SystemExit(f"unknown algorithm {name!r}: expected agemoea2, unsga3, nsga3, smsemoa")


def write_atomic(path, text):
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + f".{os.getpid()}.tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--problems", required=True)
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--evaluations", type=int, default=5100)
    ap.add_argument("--seeding", default="none")
    ap.add_argument("--algorithms", default="agemoea2,unsga3,nsga3,smsemoa")
    ap.add_argument("--exe", default=None, help="the uav_peer_problem binary (default: cargo run)")
    args = ap.parse_args()
    from pymoo.core.problem import Problem
    from pymoo.problems.static import StaticProblem

    exe = [args.exe] if args.exe else ["cargo", "run", "-q", "--release", "-p", "lab",
                                       "--example", "uav_peer_problem", "--"]
    for pname in args.problems.split(","):
        served = Served(pname, args.seeding, exe)
        info = served.info
        xl, xu = np.array(info["lower"]), np.array(info["upper"])
        problem = Problem(n_var=info["n_var"], n_obj=info["n_obj"],
                          n_ieq_constr=len(info["constraints"]), xl=xl, xu=xu)
        runs = []
        for a in args.algorithms.split(","):
            for r in range(args.runs):
                sampling = None
                seeds = np.array(info.get("seeds") or [], dtype=float).reshape(-1, len(xl))
                if len(seeds):
                    rng = np.random.default_rng(r + 1)
                    sampling = xl + rng.random((100, len(xl))) * (xu - xl)
                    k = min(len(seeds), 10)
                    sampling[100 - k:] = np.clip(seeds[:k], xl, xu)
                alg = make(a, info["n_obj"], sampling)
                alg.setup(problem, termination=("n_eval", args.evaluations), seed=r + 1,
                          verbose=False)
                runs.append({"alg": a, "run": r, "seed": r + 1, "algorithm": alg, "seconds": 0.0,
                             "evals": 0})
        started = time.time()
        while True:
            live = [x for x in runs
                    if x["evals"] < args.evaluations and x["algorithm"].has_next()]
            if not live:
                break
            pops, blocks = [], []
            for x in live:
                t = time.time()
                pop = x["algorithm"].ask()
                x["seconds"] += time.time() - t
                # never past the budget: a last generation is cut to what is left
                left = args.evaluations - x["evals"]
                if len(pop) > left:
                    pop = pop[:left]
                pops.append(pop)
                blocks.append(pop.get("X"))
            sizes = [len(b) for b in blocks]
            F, G = served.evaluate(np.vstack(blocks))
            at = 0
            for x, pop, k in zip(live, pops, sizes):
                t = time.time()
                # the algorithm's own evaluator, so its n_eval (and termination) counts them
                x["algorithm"].evaluator.eval(
                    StaticProblem(problem, F=F[at:at + k], G=G[at:at + k]), pop)
                x["algorithm"].tell(infills=pop)
                x["seconds"] += time.time() - t
                x["evals"] += k
                at += k
        served.close()
        for x in runs:
            res = x["algorithm"].result()
            opt = x["algorithm"].opt
            F = opt.get("F")
            CV = opt.get("CV").reshape(-1)
            d = os.path.join(args.out, "data", "pymoo-" + x["alg"], dir_name(pname))
            os.makedirs(d, exist_ok=True)
            write_atomic(os.path.join(d, f"FUN{x['run']}.csv"),
                         "".join(",".join(repr(float(v)) for v in row) + "\n" for row in F))
            write_atomic(os.path.join(d, f"CV{x['run']}.csv"),
                         "".join(repr(max(0.0, float(v))) + "\n" for v in CV))
            record = {"algorithm": "pymoo-" + x["alg"], "problem": pname, "run": x["run"],
                      "seed": x["seed"], "evaluations": x["evals"], "seconds": x["seconds"],
                      "points": int(len(F)), "igd": None, "igd_plus": None, "hv": None,
                      "spacing": None, "feasible_points": int((CV <= 0).sum())}
            write_atomic(os.path.join(d, f"RUN{x['run']}.json"), json.dumps(record, indent=2) + "\n")
        print(f"{pname}: {len(runs)} pymoo runs in {time.time() - started:.1f} s "
              f"(pymoo's own time {sum(x['seconds'] for x in runs):.1f} s)", file=sys.stderr)


if __name__ == "__main__":
    main()
