"""pymoo adapters: a firepath problem as a ``pymoo.core.problem.Problem``.

``UavProblem(scenario, "uav1")`` is a UAV's path problem: ``F`` its objectives, ``G`` its
constraint groups' violation amounts (``<= 0`` is satisfied, as pymoo wants: firepath's
amounts are 0 when satisfied and positive otherwise). The whole population is evaluated in one
call, in parallel in Rust. Needs ``pip install pymoo`` (the ``pymoo`` extra).
"""

import numpy as np
from pymoo.core.problem import Problem as _PymooProblem

import firepath

__all__ = ["FirepathProblem", "UavProblem", "BenchmarkProblem"]


class FirepathProblem(_PymooProblem):
    """Any :class:`firepath.Problem` (benchmark or path problem) as a pymoo problem."""

    def __init__(self, problem, **kwargs):
        self.firepath_problem = problem
        lower, upper = problem.bounds
        super().__init__(
            n_var=problem.n_var,
            n_obj=problem.n_obj,
            n_ieq_constr=problem.n_constr,
            xl=np.asarray(lower),
            xu=np.asarray(upper),
            **kwargs,
        )

    def _evaluate(self, x, out, *args, **kwargs):
        r = self.firepath_problem.evaluate(x)
        out["F"] = r["F"]
        if self.n_ieq_constr > 0:
            out["G"] = r["G"]


class UavProblem(FirepathProblem):
    """UAV ``uav_id`` of ``scenario`` (a :class:`firepath.Scenario` or a name/path to load).

    ``plan`` (a :class:`firepath.Plan` or a ``firepath plan`` folder) gives the earlier UAVs'
    chosen paths, so that separation is evaluated (see :meth:`firepath.Scenario.problem`).
    """

    def __init__(self, scenario, uav_id=None, plan=None, **kwargs):
        if not isinstance(scenario, firepath.Scenario):
            scenario = firepath.Scenario.load(scenario)
        self.scenario = scenario
        super().__init__(scenario.problem(uav_id, plan), **kwargs)


class BenchmarkProblem(FirepathProblem):
    """A firepath benchmark (``"UF1"``, ``"DTLZ2:5"``, ...) as a pymoo problem."""

    def __init__(self, name, n_var=None, **kwargs):
        super().__init__(firepath.benchmarks.get(name, n_var), **kwargs)

    def _calc_pareto_front(self, n_pareto_points=100):
        return self.firepath_problem.reference_front(n_pareto_points)
