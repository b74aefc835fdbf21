#!/usr/bin/env bash
# Speed comparison (issue #4): one whole PVDE-MOJS run at the 2025 paper's
# budget on UF1 (N = 100, T = 50, ~5,100 evaluations) against pygmo's
# NSGA-II on the same problem and budget (cec2009(prob_id=1, dim=30),
# nsga2(gen=50), population 100), both timed in-process, same script, same
# machine, one after the other. Prints the ratio firepath / pygmo
# (goal: <= 0.5). A benchmark, not a test: never run it in CI (it installs
# pygmo from PyPI into a throwaway venv in /tmp).
#
# Usage: benches/compare_pygmo/run.sh [REPETITIONS]   (default 50)
# Env:   VENV (default /tmp/firepath-pygmo-venv),
#        CARGO_TARGET_DIR (default /work/target-bench if /work exists, else target)
set -euo pipefail

REPS="${1:-50}"
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
VENV="${VENV:-/tmp/firepath-pygmo-venv}"
if [[ -z "${CARGO_TARGET_DIR:-}" ]]; then
  if [[ -d /work ]]; then export CARGO_TARGET_DIR=/work/target-bench; else export CARGO_TARGET_DIR="$ROOT/target"; fi
fi

if [[ ! -x "$VENV/bin/python" ]]; then
  python3 -m venv "$VENV"
fi
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check pygmo

(cd "$ROOT" && cargo build --release --quiet -p lab --example paper_run_time)
RUST_BIN="$CARGO_TARGET_DIR/release/examples/paper_run_time"

echo "== firepath (Rust): pvde-mojs, paper budget, UF1, $REPS runs =="
rust_out="$("$RUST_BIN" UF1 pvde-mojs "$REPS" paper)"
echo "$rust_out" | grep -v '^median_ms='
echo "== firepath (Rust): nsga2, paper budget, UF1, $REPS runs (same-algorithm reference) =="
rust_nsga_out="$("$RUST_BIN" UF1 nsga2 "$REPS" paper)"
echo "$rust_nsga_out" | grep -v '^median_ms='
echo "== firepath (Rust): js-moead, paper budget (N = 100, exactly 5,100 evaluations), UF1, $REPS runs =="
rust_js_out="$("$RUST_BIN" UF1 js-moead "$REPS" 5100)"
echo "$rust_js_out" | grep -v '^median_ms='
echo "== pygmo: nsga2(gen=50), population 100, cec2009 UF1, $REPS runs =="
py_out="$(OMP_NUM_THREADS=1 "$VENV/bin/python" "$HERE/time_pygmo.py" "$REPS" 1)"
echo "$py_out" | grep -v '^median_ms='

rust_ms="$(echo "$rust_out" | sed -n 's/^median_ms=//p')"
rust_nsga_ms="$(echo "$rust_nsga_out" | sed -n 's/^median_ms=//p')"
rust_js_ms="$(echo "$rust_js_out" | sed -n 's/^median_ms=//p')"
py_ms="$(echo "$py_out" | sed -n 's/^median_ms=//p')"
python3 - "$rust_ms" "$rust_nsga_ms" "$py_ms" "$rust_js_ms" <<'PY'
import sys
rust, rust_nsga, py, rust_js = map(float, sys.argv[1:5])
print(f"ratio firepath pvde-mojs / pygmo nsga2 (median wall time): {rust / py:.3f}  (goal <= 0.5: {'met' if rust / py <= 0.5 else 'NOT met'})")
print(f"ratio firepath nsga2 / pygmo nsga2 (median wall time): {rust_nsga / py:.3f}")
print(f"ratio firepath js-moead / pygmo nsga2 (median wall time): {rust_js / py:.3f}  (issue 13 goal <= 0.5: {'met' if rust_js / py <= 0.5 else 'NOT met'})")
PY
