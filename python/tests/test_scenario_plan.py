import csv
import json
import warnings

import numpy as np
import pytest

import firepath

SMALL = dict(seed=7, evaluations=120, population=12)


def bits(a):
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


@pytest.fixture(scope="module")
def default():
    return firepath.Scenario.load("default")


@pytest.fixture(scope="module")
def plan(default):
    return default.plan(**SMALL)


def test_scenario_load_and_problem_shapes(default):
    assert default.name == "default"
    assert default.uav_ids == ["uav1", "uav2"]
    assert "default" in firepath.scenario_names()
    p = default.problem("uav1")
    assert p.n_obj == 5 and p.n_var % 3 == 0
    assert len(p.constraint_names) == p.n_constr > 0
    lower, upper = p.bounds
    assert lower.shape == upper.shape == (p.n_var,) and np.all(lower < upper)
    X = np.random.default_rng(1).uniform(lower, upper, size=(64, p.n_var))
    out = p.evaluate(X)
    assert out["F"].shape == (64, 5) and out["G"].shape == (64, p.n_constr)
    np.testing.assert_array_equal(out["CV"], out["G"].sum(axis=1))
    assert np.all(out["G"] >= 0)
    # row by row gives the same bits, and so does one thread
    one = np.vstack([p.evaluate(x)["F"] for x in X[:8]])
    np.testing.assert_array_equal(bits(one), bits(out["F"][:8]))
    np.testing.assert_array_equal(bits(p.evaluate(X, threads=1)["F"]), bits(out["F"]))


def test_bad_scenarios_and_arrays(default, tmp_path):
    with pytest.raises(ValueError, match="unknown scenario `no-such-scenario`"):
        firepath.Scenario.load("no-such-scenario")
    with pytest.raises(FileNotFoundError, match="missing.toml"):
        firepath.Scenario.load(tmp_path / "missing.toml")
    with pytest.raises(FileNotFoundError, match="nowhere.tif"):
        firepath.Scenario.load("default", dem=tmp_path / "nowhere.tif")
    bad = tmp_path / "bad.toml"
    bad.write_text((firepath_bundled_default_text() or "").replace("population", "populaton", 1))
    with pytest.raises(ValueError, match="bad.toml"):
        firepath.Scenario.load(bad)
    with pytest.raises(ValueError, match="no UAV with id `uav9`"):
        default.problem("uav9")
    p = default.problem("uav1")
    with pytest.raises(ValueError, match=f"expected {p.n_var} columns"):
        p.evaluate(np.zeros((2, p.n_var + 1)))
    X = np.zeros((2, p.n_var))
    X[0, 3] = np.inf
    with pytest.raises(ValueError, match="row 0, column 3 is inf"):
        p.evaluate(X)
    with pytest.raises(ValueError, match="--evaluations 0"):
        default.plan(evaluations=0)
    with pytest.raises(ValueError, match="did you mean `mopso`"):
        default.plan(algorithm="mopsoo")
    with pytest.raises(ValueError, match="select"):
        default.plan(select="best")


def firepath_bundled_default_text():
    """The bundled default scenario's TOML, as a file to damage (from the repository)."""
    import pathlib

    repo = pathlib.Path(__file__).resolve().parents[2]
    for p in (repo / "crates" / "uav" / "scenarios").glob("default.toml"):
        return p.read_text()
    return None


def test_plan_shapes_and_same_seed_same_bits(default, plan):
    assert len(plan.uavs) == 2 and len(plan.pairs) == 1
    for u in plan.uavs:
        k = u.objectives.shape[0]
        assert u.objectives.shape == (k, 5) and u.violation.shape == (k,) and k > 0
        assert u.x.shape == (k, u.problem.n_var) and len(u.paths) == k
        assert 0 <= u.chosen < k
        assert u.chosen_path.shape[1] == 4
        # the objectives are the problem's own on the decision vectors
        np.testing.assert_array_equal(bits(u.problem.evaluate(u.x)["F"]), bits(u.objectives))
    again = default.plan(threads=1, **SMALL)
    for a, b in zip(plan.uavs, again.uavs):
        np.testing.assert_array_equal(bits(a.objectives), bits(b.objectives))
        np.testing.assert_array_equal(bits(a.x), bits(b.x))
        assert a.chosen == b.chosen
    assert "firepath plan default" in plan.rerun and "--seed 7" in plan.rerun
    assert plan.settings["population"] == 12
    assert "uav1" in plan.summary()


def test_later_uav_problem_warns_without_plan_and_sees_separation_with_it(default, plan):
    with pytest.warns(UserWarning, match="separation against the earlier UAVs \\(uav1\\)"):
        alone = default.problem("uav2")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with_plan = default.problem("uav2", plan=plan)
        default.problem("uav1")
    u2 = plan.uavs[1]
    # with the earlier path, the fleet's own problem's values come back
    np.testing.assert_array_equal(
        bits(with_plan.evaluate(u2.x)["CV"]), bits(u2.problem.evaluate(u2.x)["CV"])
    )
    assert alone.n_var == with_plan.n_var


def _scrub(manifest):
    manifest.pop("created_utc")
    manifest.pop("timings_s")
    for u in manifest["uavs"]:
        u.pop("optimization_s")
    return manifest


def test_plan_matches_firepath_plan_bit_for_bit(plan, run_cli, tmp_path):
    cli = tmp_path / "cli"
    run_cli(
        "plan", "default", "--seed", 7, "--evaluations", 120, "--population", 12,
        "--figures", "none", "--out", cli,
    )
    py = tmp_path / "py"
    written = plan.write(py, figures="none")
    assert written[-1] == "run.json"
    cli_files = sorted(p.relative_to(cli).as_posix() for p in cli.rglob("*") if p.is_file())
    assert cli_files == sorted(written)
    for name in written:
        a, b = (cli / name).read_bytes(), (py / name).read_bytes()
        if name == "run.json":
            assert _scrub(json.loads(a)) == _scrub(json.loads(b))
        else:
            assert a == b, name
    for u in plan.uavs:
        with open(cli / u.id / "front.csv") as f:
            rows = list(csv.DictReader(f))
        front = np.array([[float(r[n]) for n in u.objective_names] for r in rows])
        np.testing.assert_array_equal(bits(front), bits(u.objectives))


def test_write_with_figures(plan, tmp_path):
    written = plan.write(tmp_path / "out")
    assert "report.html" in written and any(w.endswith(".svg") for w in written)
    with pytest.raises(ValueError, match="figures"):
        plan.write(tmp_path / "x", figures="gif")
