import numpy as np
import pytest

import firepath
from firepath import benchmarks


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize("algorithm", ["nsga2", "pvde-mojs", "mopso", "moead"])
def test_same_seed_same_bits_other_seed_other_front(algorithm):
    uf1 = benchmarks.get("UF1")
    a = firepath.minimize(uf1, algorithm=algorithm, evaluations=1000, seed=11)
    b = firepath.minimize(uf1, algorithm=algorithm, evaluations=1000, seed=11, threads=1)
    c = firepath.minimize(uf1, algorithm=algorithm, evaluations=1000, seed=12)
    assert a.evaluations == 1000 and a.algorithm == algorithm and a.problem == "UF1"
    assert a.F.shape[1] == 2 and a.X.shape == (a.F.shape[0], 30) and a.F.shape[0] > 0
    np.testing.assert_array_equal(bits(a.F), bits(b.F))
    np.testing.assert_array_equal(bits(a.X), bits(b.X))
    assert a.F.shape != c.F.shape or not np.array_equal(a.F, c.F)


def test_uf1_run_matches_firepath_bench_bit_for_bit(run_cli, tmp_path):
    out = tmp_path / "campaign"
    run_cli(
        "bench", "--problems", "UF1", "--algorithms", "nsga2,pvde-mojs", "--runs", "1",
        "--evaluations", "1500", "--seed", "5", "--out", out, "--jobs", "1",
    )
    uf1 = benchmarks.get("UF1")
    seed = benchmarks.campaign_seed(5, "UF1", 0)
    for algorithm in ("nsga2", "pvde-mojs"):
        r = firepath.minimize(uf1, algorithm=algorithm, evaluations=1500, seed=seed)
        fun = np.loadtxt(out / "data" / algorithm / "UF1" / "FUN0.csv", delimiter=",", ndmin=2)
        var = np.loadtxt(out / "data" / algorithm / "UF1" / "VAR0.csv", delimiter=",", ndmin=2)
        np.testing.assert_array_equal(bits(r.F), bits(fun))
        np.testing.assert_array_equal(bits(r.X), bits(var))


def test_python_callable_gives_the_same_run_as_the_rust_problem():
    zdt1 = benchmarks.get("ZDT1")
    rust = firepath.minimize(zdt1, algorithm="nsga2", evaluations=600, seed=3)
    calls = []

    def f(x):
        calls.append(1)
        assert x.dtype == np.float64 and x.shape == (30,)
        return zdt1.evaluate(x)["F"][0]

    py = firepath.minimize(f, zdt1.bounds, 2, algorithm="nsga2", evaluations=600, seed=3)
    assert len(calls) == 600
    np.testing.assert_array_equal(bits(rust.F), bits(py.F))
    np.testing.assert_array_equal(bits(rust.X), bits(py.X))


def test_python_callable_with_constraints():
    # minimise (x0, x1) on [0, 1]^2 subject to x0 + x1 >= 1: the front is x0 + x1 = 1
    def f(x):
        return x, [max(0.0, 1.0 - x[0] - x[1])]

    r = firepath.minimize(
        f, ([0.0, 0.0], [1.0, 1.0]), 2, n_constr=1, algorithm="nsga2", evaluations=3000, seed=2
    )
    assert r.G.shape == (r.F.shape[0], 1)
    feasible = r.CV == 0
    assert feasible.sum() >= 5
    np.testing.assert_allclose(r.F[feasible].sum(axis=1), 1.0, atol=0.05)


def test_callable_errors_reach_python():
    def boom(x):
        raise KeyError("from the objective")

    with pytest.raises(KeyError, match="from the objective"):
        firepath.minimize(boom, ([0.0], [1.0]), 2, evaluations=200)
    with pytest.raises(ValueError, match="F has 3 values: expected n_obj = 2"):
        firepath.minimize(lambda x: [1.0, 2.0, 3.0], ([0.0], [1.0]), 2, evaluations=200)
    with pytest.raises(ValueError, match="finite"):
        firepath.minimize(lambda x: [np.nan, 1.0], ([0.0], [1.0]), 2, evaluations=200)
    with pytest.raises(ValueError, match="bounds"):
        firepath.minimize(lambda x: [0.0, 0.0], None, 2)
    with pytest.raises(ValueError, match="evaluations = 0"):
        firepath.minimize(benchmarks.get("ZDT1"), evaluations=0)
    with pytest.raises(ValueError, match="lower"):
        firepath.minimize(lambda x: [0.0, 0.0], ([1.0], [0.0]), 2, evaluations=200)
