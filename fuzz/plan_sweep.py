#!/usr/bin/env python3
"""Mutation sweep of `firepath plan` end to end (issue #6): every number of the bundled
`default` scenario is replaced, one at a time, by each of a list of hostile values, and the
whole pipeline (validation, problem building, optimization, outputs and figures) must end
with exit code 0, or 2 and exactly one error line; never a panic, another code or a hang.

    cargo build -p firepath && python3 fuzz/plan_sweep.py [path/to/firepath]

The fuzz targets exercise the parsers; this exercises what comes after them.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "target/debug/firepath")
BASE = open(os.path.join(ROOT, "crates/uav/scenarios/default.toml")).read()
VALUES = ["0", "-1", "1e-300", "1e300", "nan", "inf", "-inf", "1e9", "999999999", "0.5",
          "-0.0", "18446744073709551615", "1e15"]
NUMBER = re.compile(r"(?<![\w.])(-?\d+(?:\.\d+)?(?:e-?\d+)?)(?![\w.])")


def main():
    lines = BASE.split("\n")
    sites = [(i, m.start(), m.end()) for i, line in enumerate(lines)
             if "=" in line and not line.strip().startswith("#")
             for m in NUMBER.finditer(line) if m.start() > line.index("=")]
    work = tempfile.mkdtemp(prefix="plan-sweep-")
    scenario, out = os.path.join(work, "s.toml"), os.path.join(work, "out")
    runs, bad = 0, []
    for (i, a, b) in sites:
        for v in VALUES:
            mutated = list(lines)
            mutated[i] = lines[i][:a] + v + lines[i][b:]
            with open(scenario, "w") as f:
                f.write("\n".join(mutated))
            started = time.time()
            try:
                r = subprocess.run([BINARY, "plan", scenario, "--out", out, "--figures", "svg",
                                    "--population", "8", "--iterations", "2"],
                                   capture_output=True, text=True, timeout=60)
            except subprocess.TimeoutExpired:
                bad.append(("timeout", mutated[i].strip()))
                continue
            runs += 1
            shutil.rmtree(out, ignore_errors=True)
            errors = [x for x in r.stderr.splitlines() if x and not x.startswith(("uav1:", "uav2:"))]
            if ("panicked" in r.stderr or r.returncode not in (0, 2)
                    or (r.returncode == 2 and len(errors) != 1) or time.time() - started > 20):
                bad.append((r.returncode, mutated[i].strip(), r.stderr[-300:]))
    shutil.rmtree(work, ignore_errors=True)
    print(f"{runs} runs over {len(sites)} numbers x {len(VALUES)} values, {len(bad)} bad")
    for b in bad:
        print(b)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
