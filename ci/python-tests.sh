#!/usr/bin/env bash
# The Python package's tests (issue 12 item 7): builds `firepath` (python/, PyO3 + maturin)
# into a venv this script creates, finds or builds the `firepath` binary the CLI-parity tests
# compare with, and runs pytest (python/tests: the API, the pymoo adapter, the doctests and the
# tutorials in docs/tutorials). The last part of the README's test command.
#
#   FIREPATH_PY_PROFILE  cargo profile of the extension (default `dev`: the quickest to compile;
#                        not `test`, which cargo builds with the test harness and no module
#                        entry point; `release` for benchmarks)
#   FIREPATH_VENV        the venv (default $CARGO_TARGET_DIR/python-venv, else target/python-venv)
#   FIREPATH_BIN         the CLI to compare with (default: built here — under CI with
#                        `cargo nextest run --workspace --no-run`, exactly the build of the
#                        README's test command that ran before, so it costs nothing extra;
#                        otherwise `cargo build -p firepath`)
#   extra arguments go to pytest.
set -euo pipefail
cd "$(dirname "$0")/.."

target="${CARGO_TARGET_DIR:-$PWD/target}"
profile="${FIREPATH_PY_PROFILE:-dev}"
venv="${FIREPATH_VENV:-$target/python-venv}"
case "$profile" in
  test | dev) out_dir=debug ;;
  *) out_dir="$profile" ;;
esac

if [[ ! -x "$venv/bin/python" ]]; then
  echo "== python venv $venv"
  python3 -m venv "$venv"
fi
echo "== pip install maturin pytest numpy pymoo"
"$venv/bin/python" -m pip install -q --disable-pip-version-check maturin pytest numpy pymoo

if [[ -z "${FIREPATH_BIN:-}" ]]; then
  if [[ -n "${CI:-}" ]] && cargo nextest --version >/dev/null 2>&1; then
    echo "== cargo nextest run --workspace --no-run (the README's test build; gives the CLI)"
    cargo nextest run --workspace --no-run
    export FIREPATH_BIN="$target/debug/firepath"
  else
    echo "== cargo build --profile $profile -p firepath (the CLI the parity tests compare with)"
    cargo build --profile "$profile" -p firepath
    export FIREPATH_BIN="$target/$out_dir/firepath"
  fi
fi

echo "== maturin develop --profile $profile (python/)"
(cd python && VIRTUAL_ENV="$venv" PATH="$venv/bin:$PATH" \
  "$venv/bin/maturin" develop --quiet --profile "$profile")

echo "== pytest python/tests"
"$venv/bin/python" -m pytest -q python/tests "$@"
