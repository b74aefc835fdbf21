import numpy as np
import pytest

pytest.importorskip("pymoo")

from pymoo.algorithms.moo.nsga2 import NSGA2  # noqa: E402
from pymoo.optimize import minimize  # noqa: E402

import firepath  # noqa: E402
from firepath.pymoo import BenchmarkProblem, UavProblem  # noqa: E402


def test_pymoo_nsga2_on_a_uav_problem():
    sc = firepath.Scenario.load("default")
    problem = UavProblem(sc, "uav1")
    assert problem.n_obj == 5 and problem.n_ieq_constr == len(sc.problem("uav1").constraint_names)
    seeds = sc.problem("uav1").seeds()
    assert 0 < len(seeds) < 20 and seeds.shape[1] == problem.n_var
    lower, upper = problem.xl, problem.xu
    start = np.vstack([seeds, np.random.default_rng(0).uniform(lower, upper, (20 - len(seeds), problem.n_var))])
    res = minimize(problem, NSGA2(pop_size=20, sampling=start), ("n_gen", 5), seed=1, verbose=False)
    assert res.F is not None, "the seeded start holds feasible paths"
    F, X = np.atleast_2d(res.F), np.atleast_2d(res.X)
    assert F.shape[1] == 5 and X.shape[1] == problem.n_var
    out = sc.problem("uav1").evaluate(X)
    np.testing.assert_array_equal(out["F"], F)
    assert np.all(out["CV"] == 0)
    again = minimize(UavProblem("default", "uav1"), NSGA2(pop_size=20, sampling=start), ("n_gen", 5), seed=1)
    np.testing.assert_array_equal(np.atleast_2d(again.F), F)


def test_pymoo_on_a_benchmark_with_its_front():
    problem = BenchmarkProblem("ZDT1")
    res = minimize(problem, NSGA2(pop_size=40), ("n_gen", 30), seed=2)
    front = problem.pareto_front()
    assert front.shape[1] == 2
    igd = firepath.indicators.igd(res.F, front)
    assert 0 < igd < 1.0
