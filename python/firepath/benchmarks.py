"""Benchmark problems: CEC 2009 UF1–UF10, ZDT1–ZDT4 and ZDT6, DTLZ1–DTLZ4 (``DTLZ2:5`` for
five objectives), evaluated in Rust (``crates/benchmarks``; ``algorithms.md`` §6).

>>> import numpy as np
>>> from firepath import benchmarks
>>> uf1 = benchmarks.get("UF1")
>>> uf1.n_var, uf1.n_obj
(30, 2)
>>> out = uf1.evaluate(np.full((4, 30), 0.5))
>>> out["F"].shape
(4, 2)
"""

from firepath._native import benchmark as _benchmark
from firepath._native import benchmark_names as _names
from firepath._native import campaign_seed

__all__ = ["get", "names", "campaign_seed"]


def get(name, n_var=None):
    """The benchmark problem ``name`` (case-insensitive) as a :class:`firepath.Problem`.

    ``n_var`` overrides the standard dimension. An unknown name is a ``ValueError`` listing
    the known ones.
    """
    return _benchmark(name, n_var)


def names():
    """The registered names: UF1–UF10, ZDT1–ZDT4, ZDT6, DTLZ1–DTLZ4."""
    return list(_names())
