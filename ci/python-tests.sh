#!/usr/bin/env bash
# The Python package's tests (issue 12 item 7): builds `firepath` (python/, PyO3 + maturin)
# into a venv this script creates, builds the `firepath` binary the CLI-parity tests compare
# with, and runs pytest (python/tests: the API, the pymoo adapter, the doctests and the
# tutorials in docs/tutorials). Called by .ci/run before the README's test command.
#
#   FIREPATH_PY_PROFILE  cargo profile of both builds (default `test`: the profile of the
#                        README's test command, so its dependencies are built once for both;
#                        `release` for benchmarks)
#   FIREPATH_VENV        the venv (default $CARGO_TARGET_DIR/python-venv, else target/python-venv)
#   extra arguments go to pytest.
set -euo pipefail
cd "$(dirname "$0")/.."

target="${CARGO_TARGET_DIR:-$PWD/target}"
profile="${FIREPATH_PY_PROFILE:-test}"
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

echo "== cargo build --profile $profile -p firepath (the CLI the parity tests compare with)"
cargo build --profile "$profile" -p firepath

echo "== maturin develop --profile $profile (python/)"
(cd python && VIRTUAL_ENV="$venv" PATH="$venv/bin:$PATH" \
  "$venv/bin/maturin" develop --quiet --profile "$profile")

echo "== pytest python/tests"
FIREPATH_BIN="$target/$out_dir/firepath" "$venv/bin/python" -m pytest -q python/tests "$@"
