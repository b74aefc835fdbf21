"""Type stubs of firepath's native module (PyO3). Arrays are float64 numpy arrays."""

import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Matrix = npt.NDArray[np.float64]
Vector = npt.NDArray[np.float64]
PathLike = Union[str, "os.PathLike[str]"]

__version__: str

def algorithms() -> List[Dict[str, Any]]:
    """The algorithm catalogue: name, summary, objectives ("single"/"multi"), parameters."""

def scenario_names() -> List[str]:
    """The bundled scenario names."""

def benchmark_names() -> List[str]: ...
def campaign_seed(base_seed: int, problem: str, run: int) -> int:
    """The seed `firepath bench --seed BASE` gives run `run` of `problem`."""

def benchmark(name: str, n_var: Optional[int] = None) -> Problem: ...

class Problem:
    """A problem evaluated in Rust: a benchmark or a UAV's path problem."""

    @property
    def name(self) -> str: ...
    @property
    def n_var(self) -> int: ...
    @property
    def n_obj(self) -> int: ...
    @property
    def n_constr(self) -> int: ...
    @property
    def constraint_names(self) -> List[str]: ...
    @property
    def objective_names(self) -> List[str]: ...
    @property
    def bounds(self) -> Tuple[Vector, Vector]:
        """(lower, upper), each of length n_var."""
    def evaluate(self, x: ArrayLike, threads: Optional[int] = None) -> Dict[str, Matrix]:
        """X (N, n_var) -> {"F": (N, n_obj), "G": (N, n_constr), "CV": (N,)}; GIL released."""
    def reference_front(self, n: Optional[int] = None) -> Optional[Matrix]: ...
    def seeds(self) -> Matrix:
        """Initial solutions the problem offers (UAV: the scenario's seeding), (k, n_var)."""
    def _rust_evaluate_batch_seconds(self, x: ArrayLike, repeats: int = 1) -> List[float]: ...

class OptimizeResult:
    """The final Pareto set of a run (distinct objective vectors, archive order)."""

    X: Matrix
    F: Matrix
    G: Matrix
    CV: Vector
    algorithm: str
    problem: str
    seed: int
    evaluations: int
    iterations: int
    stopped_by: str
    elapsed_s: float

def minimize(
    problem: Union[Problem, Callable[[Vector], Any]],
    bounds: Optional[Tuple[ArrayLike, ArrayLike]] = None,
    n_obj: Optional[int] = None,
    *,
    algorithm: str = "nsga2",
    evaluations: Optional[int] = None,
    iterations: Optional[int] = None,
    seed: int = 1,
    population: int = 100,
    archive_size: Optional[int] = None,
    n_constr: int = 0,
    threads: Optional[int] = None,
    name: str = "python",
) -> OptimizeResult:
    """Minimizes a firepath Problem or a Python callable f(x) -> F (or (F, G)).

    Default budget: 5000 evaluations. Same seed, same result bit for bit."""

def hypervolume(F: ArrayLike, ref: ArrayLike) -> float: ...
def normalized_hypervolume(F: ArrayLike, reference: ArrayLike) -> float: ...
def igd(F: ArrayLike, R: ArrayLike) -> float: ...
def igd_plus(F: ArrayLike, R: ArrayLike) -> float: ...
def gd(F: ArrayLike, R: ArrayLike) -> float: ...
def gd_plus(F: ArrayLike, R: ArrayLike) -> float: ...

class Scenario:
    """A scenario loaded as `firepath plan` loads it."""

    @staticmethod
    def load(
        name: PathLike,
        dem: Optional[PathLike] = None,
        nodata: Optional[str] = None,
        band: Optional[int] = None,
    ) -> Scenario: ...
    @property
    def name(self) -> str: ...
    @property
    def uav_ids(self) -> List[str]: ...
    @property
    def is_geographic(self) -> bool: ...
    @property
    def optimizer(self) -> Dict[str, Any]: ...
    def problem(
        self, uav_id: Optional[str] = None, plan: Union[Plan, PathLike, None] = None
    ) -> Problem: ...
    def plan(
        self,
        algorithm: Optional[str] = None,
        seed: Optional[int] = None,
        evaluations: Optional[int] = None,
        threads: Optional[int] = None,
        *,
        population: Optional[int] = None,
        iterations: Optional[int] = None,
        select: Optional[str] = None,
        seeding: Optional[str] = None,
        allow_infeasible: bool = False,
    ) -> Plan: ...

class UavResult:
    id: str
    seed: int
    objectives: Matrix
    """(k, M): the whole Pareto set, rows in front.csv order."""
    violation: Vector
    constraints: Matrix
    x: Matrix
    paths: List[Matrix]
    """Per member: (n_nodes + 2, 4) columns x, y, z (absolute altitude), t."""
    chosen: int
    feasible: bool
    objective_names: List[str]
    constraint_names: List[str]
    problem: Problem
    @property
    def chosen_path(self) -> Matrix: ...

class Plan:
    @property
    def uavs(self) -> List[UavResult]: ...
    @property
    def settings(self) -> Dict[str, Any]: ...
    @property
    def rerun(self) -> str: ...
    @property
    def pairs(self) -> List[Dict[str, Any]]: ...
    def summary(self) -> str: ...
    def write(self, dir: PathLike, figures: str = "svg") -> List[str]:
        """The same files as `firepath plan` (figures: svg, png or none)."""
