"""firepath: 3D UAV path planning for firefighting drones, from Python.

The same engine as the ``firepath`` command line (Rust, through PyO3):

>>> import firepath
>>> sc = firepath.Scenario.load("default")
>>> sc.uav_ids
['uav1', 'uav2']
>>> prob = sc.problem("uav1")
>>> prob.n_obj, len(prob.constraint_names) == prob.n_constr
(5, True)

* :class:`Scenario` — load a bundled scenario or a TOML file, ``plan()`` it like
  ``firepath plan``, get a UAV's path ``problem()`` for batch evaluation;
* :func:`minimize` — run any catalogue algorithm (:func:`algorithms`) on a firepath problem or a
  Python callable;
* :mod:`firepath.benchmarks` (UF, ZDT, DTLZ), :mod:`firepath.indicators` (HV, IGD, ...),
  :mod:`firepath.pymoo` (pymoo ``Problem`` adapters).

Errors carry firepath's one-line message: a bad value, an unknown name or a wrong array is a
``ValueError``; a missing scenario or DEM file a ``FileNotFoundError``.
"""

from firepath._native import (
    OptimizeResult,
    Plan,
    Problem,
    Scenario,
    UavResult,
    __version__,
    algorithms,
    minimize,
    scenario_names,
)
from firepath import benchmarks, indicators

__all__ = [
    "OptimizeResult",
    "Plan",
    "Problem",
    "Scenario",
    "UavResult",
    "__version__",
    "algorithms",
    "algorithm_names",
    "benchmarks",
    "indicators",
    "minimize",
    "scenario_names",
]


def algorithm_names():
    """The catalogue's algorithm names, in catalogue order.

    >>> "nsga2" in algorithm_names() and "pvde-mojs" in algorithm_names()
    True
    """
    return [a["name"] for a in algorithms()]
