import math

import numpy as np
import pytest

import firepath
from firepath import benchmarks, indicators


def test_catalogue_lists_every_algorithm_with_its_parameters():
    cat = firepath.algorithms()
    names = [a["name"] for a in cat]
    for expected in ("pvde-mojs", "mojs", "mopso", "nsga2", "js"):
        assert expected in names
    assert len(set(names)) == len(names)
    js = next(a for a in cat if a["name"] == "js")
    assert js["objectives"] == "single"
    nsga2 = next(a for a in cat if a["name"] == "nsga2")
    assert nsga2["objectives"] == "multi"
    assert any(p["name"] == "population_size" and p["default"] == "100" for p in nsga2["parameters"])
    assert firepath.algorithm_names() == names


def test_unknown_algorithm_is_a_value_error_with_did_you_mean():
    with pytest.raises(ValueError, match="nsga2"):
        firepath.minimize(benchmarks.get("ZDT1"), algorithm="nsga-2", evaluations=200)


def test_hypervolume_and_igd_known_values():
    F = np.array([[1.0, 3.0], [2.0, 2.0], [3.0, 1.0], [5.0, 0.0]])
    assert indicators.hypervolume(F, [4.0, 4.0]) == 6.0
    R = np.array([[0.0, 1.0], [1.0, 0.0]])
    assert indicators.igd([[0.0, 0.0]], R) == 1.0
    assert indicators.igd(R, R) == 0.0
    # normalised by the front itself: each corner covers 1.1 x 0.1, union 1.1^2 - 1
    assert math.isclose(indicators.normalized_hypervolume(R, R), 0.21, abs_tol=1e-12)
    # zero range is taken as 1: a point worse in the degenerate objective scores less
    ref = [[0.0, 5.0], [1.0, 5.0]]
    assert indicators.normalized_hypervolume([[0.5, 5.2]], ref) < indicators.normalized_hypervolume(
        [[0.5, 5.0]], ref
    )


def test_indicator_bad_input_is_a_value_error():
    with pytest.raises(ValueError, match="columns"):
        indicators.hypervolume([[1.0, 2.0, 3.0]], [4.0, 4.0])
    with pytest.raises(ValueError, match="finite"):
        indicators.igd([[np.nan, 1.0]], [[0.0, 1.0]])
    with pytest.raises(ValueError, match="dtype"):
        indicators.igd([["a", "b"]], [[0.0, 1.0]])


def test_benchmarks_evaluate_on_their_pareto_sets():
    zdt1 = benchmarks.get("zdt1")
    assert (zdt1.n_var, zdt1.n_obj, zdt1.n_constr) == (30, 2, 0)
    X = np.zeros((5, 30))
    X[:, 0] = np.linspace(0, 1, 5)
    F = zdt1.evaluate(X)["F"]
    np.testing.assert_allclose(F[:, 0], X[:, 0])
    np.testing.assert_allclose(F[:, 1], 1 - np.sqrt(X[:, 0]), atol=1e-15)
    # UF1's Pareto set: x_j = sin(6 pi x_1 + j pi / n)
    uf1 = benchmarks.get("UF1")
    n = uf1.n_var
    x1 = np.linspace(0.05, 0.95, 7)
    j = np.arange(2, n + 1)
    X = np.column_stack([x1, np.sin(6 * np.pi * x1[:, None] + j * np.pi / n)])
    F = uf1.evaluate(X)["F"]
    np.testing.assert_allclose(F[:, 1], 1 - np.sqrt(F[:, 0]), atol=1e-12)
    front = uf1.reference_front()
    assert front.shape == (1000, 2)
    lower, upper = uf1.bounds
    assert lower[0] == 0.0 and upper[0] == 1.0 and lower[1] == -1.0
    assert benchmarks.get("DTLZ2:5").n_obj == 5
    assert "UF10" in benchmarks.names()


def test_benchmark_bad_input():
    with pytest.raises(ValueError, match="unknown benchmark problem"):
        benchmarks.get("UF11")
    uf1 = benchmarks.get("UF1")
    with pytest.raises(ValueError, match="expected 30 columns"):
        uf1.evaluate(np.zeros((3, 29)))
    with pytest.raises(ValueError, match="row 1, column 2 is NaN"):
        X = np.zeros((3, 30))
        X[1, 2] = np.nan
        uf1.evaluate(X)
    with pytest.raises(ValueError, match="3-D"):
        uf1.evaluate(np.zeros((2, 3, 30)))
    with pytest.raises(ValueError, match="dtype"):
        uf1.evaluate(np.array([["x"] * 30]))
    # integer arrays and one row as a vector are fine
    assert uf1.evaluate(np.zeros(30, dtype=np.int64))["F"].shape == (1, 2)


def test_empty_front_has_zero_hypervolume():
    assert indicators.hypervolume([], [1.0, 1.0]) == 0.0
    assert indicators.hypervolume(np.zeros((0, 2)), [1.0, 1.0]) == 0.0
    assert indicators.normalized_hypervolume([], [[0.0, 1.0], [1.0, 0.0]]) == 0.0
