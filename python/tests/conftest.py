"""Shared fixtures: the `firepath` binary the CLI-parity tests compare with.

FIREPATH_BIN names it (ci/python-tests.sh builds it); otherwise target/{release,debug}/firepath
under CARGO_TARGET_DIR or the repository. Without it the CLI tests skip, except under CI
(env CI set), where they fail.
"""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def _candidates():
    if os.environ.get("FIREPATH_BIN"):
        yield pathlib.Path(os.environ["FIREPATH_BIN"])
        return
    roots = [pathlib.Path(os.environ["CARGO_TARGET_DIR"])] if os.environ.get("CARGO_TARGET_DIR") else []
    roots.append(REPO / "target")
    for root in roots:
        for profile in ("release", "debug"):
            yield root / profile / "firepath"


@pytest.fixture(scope="session")
def firepath_bin():
    for c in _candidates():
        if c.is_file() and os.access(c, os.X_OK):
            return c
    message = "no firepath binary: build it (cargo build --release -p firepath) or set FIREPATH_BIN"
    if os.environ.get("CI"):
        pytest.fail(message)
    pytest.skip(message)


@pytest.fixture(scope="session")
def run_cli(firepath_bin):
    def run(*args, cwd=None):
        p = subprocess.run(
            [str(firepath_bin), *map(str, args)], capture_output=True, text=True, cwd=cwd
        )
        assert p.returncode == 0, f"firepath {' '.join(map(str, args))} failed:\n{p.stderr}"
        return p

    return run
