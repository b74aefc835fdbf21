"""The tutorials (docs/tutorials/*.md: every ```python block, in order, in one namespace) and the
package's doctests run here, so neither can go stale."""

import doctest
import pathlib
import re

import pytest

import firepath
import firepath.benchmarks
import firepath.indicators

REPO = pathlib.Path(__file__).resolve().parents[2]
TUTORIALS = sorted((REPO / "docs" / "tutorials").glob("python-*.md"))
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)


def test_there_is_a_python_tutorial():
    assert TUTORIALS, "docs/tutorials/python-*.md"


@pytest.mark.parametrize("page", TUTORIALS, ids=lambda p: p.name)
def test_tutorial_runs(page, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    blocks = BLOCK.findall(page.read_text())
    assert blocks, f"{page.name} has no python block"
    namespace = {"__name__": "__tutorial__"}
    for i, code in enumerate(blocks, 1):
        exec(compile(code, f"{page.name} block {i}", "exec"), namespace)


@pytest.mark.parametrize("module", [firepath, firepath.benchmarks, firepath.indicators])
def test_doctests(module):
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0 and result.failed == 0
