"""Quality indicators of a front ``F`` (k × M, minimised), computed in Rust (``crates/pareto``;
``algorithms.md`` §6).

>>> from firepath import indicators
>>> F = [[1.0, 3.0], [2.0, 2.0], [3.0, 1.0]]
>>> indicators.hypervolume(F, [4.0, 4.0])
6.0
>>> indicators.igd(F, F)
0.0
"""

from firepath._native import gd, gd_plus, igd, igd_plus, normalized_hypervolume
from firepath._native import hypervolume

__all__ = ["hypervolume", "normalized_hypervolume", "igd", "igd_plus", "gd", "gd_plus"]
