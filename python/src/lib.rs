//! `firepath._native`: the PyO3 layer of the Python package `firepath` (issue #12 item 7;
//! `architecture.md`, "front ends": the CLI, Python and a server are thin layers over
//! `planner` and `moo`).
//!
//! Everything here converts: numpy arrays ⇄ `Vec<Vec<f64>>`, firepath's errors ⇄ Python
//! exceptions (a bad value, an unknown name or a wrong array is a `ValueError`, a missing
//! scenario or DEM file a `FileNotFoundError`, always with firepath's one-line message), and
//! releases the GIL around Rust-side work (batch evaluation, runs of Rust problems, plans).
//! A Python callable in `minimize` re-acquires it for each evaluation. Runs and plans are
//! interruptible: Ctrl-C (any exception a signal handler raises) cancels them at the engine's
//! next safe point through a `moo::CancelToken` ([`interruptible`]). The Python modules in
//! `python/firepath/` (the public API, pymoo adapter, type stubs) sit on top.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use moo::algorithms::registry::{self, AlgorithmOptions, Objectives};
use moo::{
    Bounds, CancelToken, Evaluation, Executor, MooError, Problem, RunResult, StopReason,
    Termination,
};
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use uav::scenario::{Scenario as RustScenario, ScenarioError};

// ---------------------------------------------------------------------------------------------
// Interrupts

/// How often the calling thread runs Python's signal handlers while Rust works.
const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// Runs `work` on a helper thread with the GIL released while the calling thread runs Python's
/// signal handlers every [`SIGNAL_POLL`] (they only run on the main thread, and only with the
/// GIL held). When a handler raises — Ctrl-C's `KeyboardInterrupt` — `token` is cancelled; the
/// executor and the planner stop at their next safe point, and that exception is raised once
/// the work has returned. The result does not depend on the polling (same bits as without it).
fn interruptible<T: Send>(
    py: Python<'_>,
    token: &CancelToken,
    work: impl FnOnce() -> T + Send,
) -> PyResult<T> {
    std::thread::scope(|scope| {
        let (done_tx, mut done_rx) = std::sync::mpsc::channel::<()>();
        let handle = scope.spawn(move || {
            let value = work();
            let _ = done_tx.send(());
            value
        });
        let mut raised: Option<PyErr> = None;
        loop {
            let (status, rx) = py.detach(move || (done_rx.recv_timeout(SIGNAL_POLL), done_rx));
            done_rx = rx;
            if !matches!(status, Err(std::sync::mpsc::RecvTimeoutError::Timeout)) {
                break;
            }
            if raised.is_none() {
                if let Err(e) = py.check_signals() {
                    token.cancel();
                    raised = Some(e);
                }
            }
        }
        let value = py
            .detach(move || handle.join())
            .map_err(|_| PyRuntimeError::new_err("firepath: the work thread panicked"))?;
        match raised {
            Some(e) => Err(e),
            None => Ok(value),
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Errors

fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

fn is_not_found(problem: &str) -> bool {
    problem.contains("does not exist") || problem.contains("not found")
}

fn scenario_err(e: ScenarioError) -> PyErr {
    let message = e.to_string();
    match &e {
        ScenarioError::Io { error, .. } if error.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(message)
        }
        ScenarioError::Io { .. } => PyOSError::new_err(message),
        ScenarioError::BadPath { problem, .. } if is_not_found(problem) => {
            PyFileNotFoundError::new_err(message)
        }
        ScenarioError::DemMissing { .. } => PyFileNotFoundError::new_err(message),
        ScenarioError::UnknownScenario { name, .. } if looks_like_a_path(name) => {
            PyFileNotFoundError::new_err(message)
        }
        _ => value_error(message),
    }
}

/// A scenario argument meant as a file (a bundled name has no dot or slash).
fn looks_like_a_path(name: &str) -> bool {
    name.ends_with(".toml") || name.contains('/') || name.contains(std::path::MAIN_SEPARATOR)
}

fn plan_err(e: planner::PlanError) -> PyErr {
    use planner::PlanError as E;
    let message = e.to_string();
    match e {
        E::Scenario(s) => scenario_err(s),
        E::DemMissing { ref problem, .. } if is_not_found(problem) => {
            PyFileNotFoundError::new_err(message)
        }
        E::PlanFolder { ref path, .. } if !path.exists() => PyFileNotFoundError::new_err(message),
        E::Io { .. } => PyOSError::new_err(message),
        _ => value_error(message),
    }
}

fn moo_err(e: MooError) -> PyErr {
    value_error(e.to_string())
}

// ---------------------------------------------------------------------------------------------
// Arrays

/// `x` as a float64 matrix with `n_cols` columns (any count when `None`): a numpy array or
/// anything `numpy.asarray` takes; a 1-D input of length `n_cols` is one row. Wrong shapes,
/// non-numeric dtypes and non-finite values are a `ValueError` naming `what`.
fn matrix(
    py: Python<'_>,
    x: &Bound<'_, PyAny>,
    n_cols: Option<usize>,
    what: &str,
) -> PyResult<Vec<Vec<f64>>> {
    let np = py.import("numpy")?;
    let raw = np
        .call_method1("asarray", (x,))
        .map_err(|e| value_error(format!("{what}: cannot read as a numeric array: {e}")))?;
    let kind: String = raw.getattr("dtype")?.getattr("kind")?.extract()?;
    if !matches!(kind.as_str(), "f" | "i" | "u" | "b") {
        let dtype = raw.getattr("dtype")?.str()?.to_string();
        return Err(value_error(format!(
            "{what}: dtype {dtype}: expected a real (float or integer) array"
        )));
    }
    let array = np
        .call_method1("ascontiguousarray", (raw, "float64"))?
        .cast_into::<PyArray2<f64>>()
        .or_else(|_| -> PyResult<_> {
            // 1-D: one point
            let a = np.call_method1("ascontiguousarray", (x, "float64"))?;
            let ndim: usize = a.getattr("ndim")?.extract()?;
            if ndim == 1 {
                let n: usize = a.getattr("size")?.extract()?;
                // An empty vector is no row at all (an empty front).
                let shape = if n == 0 {
                    (0, n_cols.unwrap_or(0))
                } else {
                    (1, n)
                };
                Ok(a.call_method1("reshape", shape)?
                    .cast_into::<PyArray2<f64>>()?)
            } else {
                Err(value_error(format!(
                    "{what}: a {ndim}-D array: expected a 2-D array (rows × {})",
                    n_cols.map_or("objectives".to_string(), |n| format!("{n} columns"))
                )))
            }
        })
        .map_err(|e: PyErr| {
            if e.is_instance_of::<PyValueError>(py) {
                e
            } else {
                value_error(format!("{what}: expected a 2-D real array: {e}"))
            }
        })?;
    let shape = array.shape().to_vec();
    if let Some(n) = n_cols {
        if shape[1] != n {
            return Err(value_error(format!(
                "{what}: shape ({}, {}): expected {n} columns",
                shape[0], shape[1]
            )));
        }
    }
    let ro = array.readonly();
    let view = ro.as_array();
    let mut rows = Vec::with_capacity(shape[0]);
    for (i, row) in view.outer_iter().enumerate() {
        if let Some((j, v)) = row.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(value_error(format!(
                "{what}: row {i}, column {j} is {v}: expected finite values"
            )));
        }
        rows.push(row.to_vec());
    }
    Ok(rows)
}

fn vector(py: Python<'_>, x: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    // Fast paths (a callable's return value, once per evaluation): a float64 vector, or a list
    // or tuple of numbers.
    let fast = if let Ok(a) = x.cast::<PyArray1<f64>>() {
        a.readonly().as_slice().ok().map(<[f64]>::to_vec)
    } else if x.is_instance_of::<PyList>() || x.is_instance_of::<PyTuple>() {
        x.extract::<Vec<f64>>().ok()
    } else {
        None
    };
    if let Some(v) = fast {
        if let Some((j, bad)) = v.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(value_error(format!(
                "{what}: value {j} is {bad}: expected finite values"
            )));
        }
        return Ok(v);
    }
    let rows = matrix(py, x, None, what)?;
    match rows.len() {
        1 => Ok(rows.into_iter().next().unwrap_or_default()),
        n => Err(value_error(format!(
            "{what}: {n} rows: expected one vector"
        ))),
    }
}

/// Rows of equal length `n_cols` as a (rows, n_cols) array.
fn to_array2<'py>(
    py: Python<'py>,
    rows: impl Iterator<Item = &'py [f64]>,
    n_cols: usize,
) -> Bound<'py, PyArray2<f64>> {
    let mut flat = Vec::new();
    let mut n = 0;
    for r in rows {
        flat.extend_from_slice(r);
        n += 1;
    }
    let a = Array2::from_shape_vec((n, n_cols), flat).unwrap_or_else(|_| Array2::zeros((0, 0)));
    PyArray2::from_owned_array(py, a)
}

fn owned_array2<'py>(
    py: Python<'py>,
    rows: &[Vec<f64>],
    n_cols: usize,
) -> Bound<'py, PyArray2<f64>> {
    let mut flat = Vec::with_capacity(rows.len() * n_cols);
    for r in rows {
        flat.extend_from_slice(r);
    }
    let a = Array2::from_shape_vec((rows.len(), n_cols), flat)
        .unwrap_or_else(|_| Array2::zeros((0, n_cols)));
    PyArray2::from_owned_array(py, a)
}

// ---------------------------------------------------------------------------------------------
// The algorithm catalogue

/// The algorithm catalogue: one dict per algorithm (`name`, `summary`, `objectives` =
/// "single" | "multi", `parameters` = list of {name, default, meaning}), in catalogue order.
#[pyfunction]
fn algorithms(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for d in registry::CATALOGUE {
        let item = PyDict::new(py);
        item.set_item("name", d.name)?;
        item.set_item("summary", d.summary)?;
        item.set_item(
            "objectives",
            match d.objectives {
                Objectives::Single => "single",
                Objectives::Multi => "multi",
            },
        )?;
        let params = PyList::empty(py);
        for p in d.parameters {
            let q = PyDict::new(py);
            q.set_item("name", p.name)?;
            q.set_item("default", p.default)?;
            q.set_item("meaning", p.meaning)?;
            params.append(q)?;
        }
        item.set_item("parameters", params)?;
        list.append(item)?;
    }
    Ok(list)
}

/// The bundled scenario names.
#[pyfunction]
fn scenario_names() -> Vec<&'static str> {
    uav::scenario::bundled::NAMES.to_vec()
}

/// The benchmark problem names (UF1–UF10, ZDT, DTLZ; DTLZ takes `:M`).
#[pyfunction]
fn benchmark_names() -> Vec<&'static str> {
    benchmarks::names()
}

/// The seed `firepath bench --seed BASE` gives run `run` of `problem` (lab campaigns).
#[pyfunction]
fn campaign_seed(base_seed: u64, problem: &str, run: usize) -> u64 {
    lab::campaign::run_seed(base_seed, problem, run)
}

// ---------------------------------------------------------------------------------------------
// Problems

/// A firepath problem evaluated in Rust: a benchmark or a UAV's path problem.
#[pyclass(module = "firepath._native", name = "Problem", frozen)]
struct PyProblem {
    inner: Arc<dyn Problem + Send + Sync>,
    objective_names: Vec<String>,
    reference_front_size: Option<usize>,
}

impl PyProblem {
    fn of_path(problem: uav::PathProblem) -> Self {
        let objective_names = problem
            .objective_names()
            .iter()
            .map(|s| s.to_string())
            .collect();
        Self {
            inner: Arc::new(problem),
            objective_names,
            reference_front_size: None,
        }
    }

    fn of_benchmark(b: benchmarks::Benchmark) -> Self {
        let objective_names = (1..=b.n_obj()).map(|k| format!("f{k}")).collect();
        Self {
            reference_front_size: Some(b.natural_front_size()),
            inner: Arc::new(b),
            objective_names,
        }
    }

    fn batch(&self, py: Python<'_>, x: &Bound<'_, PyAny>) -> PyResult<Vec<Vec<f64>>> {
        matrix(py, x, Some(self.inner.n_var()), "X")
    }
}

fn evaluate_in(
    problem: &dyn Problem,
    batch: Vec<Vec<f64>>,
    threads: Option<usize>,
) -> Result<Vec<moo::Solution>, MooError> {
    match threads {
        None => moo::executor::evaluate_batch(problem, batch),
        Some(0) => Err(MooError::InvalidParameter {
            algorithm: "evaluate".into(),
            name: "threads".into(),
            value: "0".into(),
            expected: "at least 1 thread".into(),
        }),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| MooError::InvalidParameter {
                algorithm: "evaluate".into(),
                name: "threads".into(),
                value: n.to_string(),
                expected: format!("a thread pool that can be built ({e})"),
            })?
            .install(|| moo::executor::evaluate_batch(problem, batch)),
    }
}

#[pymethods]
impl PyProblem {
    /// Problem name (`UF1`, `uav1`, …).
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }
    /// Number of decision variables.
    #[getter]
    fn n_var(&self) -> usize {
        self.inner.n_var()
    }
    /// Number of objectives.
    #[getter]
    fn n_obj(&self) -> usize {
        self.inner.n_obj()
    }
    /// Number of constraint groups.
    #[getter]
    fn n_constr(&self) -> usize {
        self.inner.n_constraints()
    }
    /// Names of the constraint groups (columns of `G`).
    #[getter]
    fn constraint_names(&self) -> Vec<String> {
        self.inner.constraint_names().to_vec()
    }
    /// Names of the objectives (columns of `F`).
    #[getter]
    fn objective_names(&self) -> Vec<String> {
        self.objective_names.clone()
    }
    /// `(lower, upper)`: two float64 arrays of length `n_var`.
    #[getter]
    fn bounds<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let b = self.inner.bounds();
        (
            PyArray1::from_slice(py, b.lower()),
            PyArray1::from_slice(py, b.upper()),
        )
    }

    /// Evaluates the rows of `X` (N × n_var; one row may be given as a vector) in parallel with
    /// the GIL released: `{"F": (N, n_obj), "G": (N, n_constr), "CV": (N,)}`, `G` the
    /// non-negative violation amount of each constraint group (0: satisfied) and `CV` their sum.
    #[pyo3(signature = (x, threads = None))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let batch = self.batch(py, x)?;
        let problem = self.inner.clone();
        let solutions = py
            .detach(|| evaluate_in(problem.as_ref(), batch, threads))
            .map_err(moo_err)?;
        let out = PyDict::new(py);
        let (m, k) = (self.inner.n_obj(), self.inner.n_constraints());
        out.set_item(
            "F",
            to_array2(py, solutions.iter().map(|s| s.objectives.as_slice()), m),
        )?;
        out.set_item(
            "G",
            to_array2(py, solutions.iter().map(|s| s.constraints.as_slice()), k),
        )?;
        let cv: Vec<f64> = solutions.iter().map(|s| s.violation).collect();
        out.set_item("CV", PyArray1::from_vec(py, cv))?;
        Ok(out)
    }

    /// `n` points of the true Pareto front (benchmarks only; `None`: the standard sample size),
    /// as an (n, n_obj) array; `None` for problems without a known front.
    #[pyo3(signature = (n = None))]
    fn reference_front<'py>(
        &self,
        py: Python<'py>,
        n: Option<usize>,
    ) -> Option<Bound<'py, PyArray2<f64>>> {
        let n = n.or(self.reference_front_size)?;
        let front = self.inner.reference_front(n)?;
        Some(owned_array2(py, &front, self.inner.n_obj()))
    }

    /// The initial solutions the problem offers, best first, as a (k, n_var) array (k may be
    /// 0): for a UAV, paths from the scenario's seeding (`graph`: a Theta* search around the
    /// threats; what firepath's optimizers start from). Useful as part of another optimizer's
    /// initial population.
    fn seeds<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let problem = self.inner.clone();
        let seeds = py.detach(|| problem.seeds());
        owned_array2(py, &seeds, self.inner.n_var())
    }

    /// Seconds the Rust `evaluate_batch` alone takes on `X` (the GIL released; the rows are
    /// converted before the clock starts): the baseline of `python/bench/throughput.py`.
    #[pyo3(signature = (x, repeats = 1))]
    fn _rust_evaluate_batch_seconds(
        &self,
        py: Python<'_>,
        x: &Bound<'_, PyAny>,
        repeats: usize,
    ) -> PyResult<Vec<f64>> {
        let batch = self.batch(py, x)?;
        let problem = self.inner.clone();
        py.detach(|| {
            (0..repeats.max(1))
                .map(|_| {
                    let b = batch.clone();
                    let t = Instant::now();
                    let r = moo::executor::evaluate_batch(problem.as_ref(), b);
                    let s = t.elapsed().as_secs_f64();
                    r.map(|_| s)
                })
                .collect::<Result<Vec<f64>, MooError>>()
        })
        .map_err(moo_err)
    }

    fn __repr__(&self) -> String {
        format!(
            "Problem({:?}, n_var={}, n_obj={}, n_constr={})",
            self.inner.name(),
            self.inner.n_var(),
            self.inner.n_obj(),
            self.inner.n_constraints()
        )
    }
}

/// The benchmark problem `name` (`UF1`…`UF10`, `ZDT1`…`ZDT6`, `DTLZ1`…`DTLZ4`, `DTLZ2:5`),
/// case-insensitive, with `n_var` variables (its standard dimension when `None`).
#[pyfunction]
#[pyo3(signature = (name, n_var = None))]
fn benchmark(name: &str, n_var: Option<usize>) -> PyResult<PyProblem> {
    let b = benchmarks::lookup(name, n_var).map_err(|e| value_error(e.to_string()))?;
    Ok(PyProblem::of_benchmark(b))
}

// ---------------------------------------------------------------------------------------------
// A Python-defined problem

/// A problem whose objectives come from a Python callable `f(x) -> F` or `(F, G)` (x: a
/// float64 vector of length n_var; F: n_obj values; G: n_constr non-negative violation amounts).
struct CallableProblem {
    name: String,
    function: Py<PyAny>,
    bounds: Bounds,
    n_obj: usize,
    constraint_names: Vec<String>,
    /// The first error the callable raised (or a wrong return); the run stops with it.
    error: Mutex<Option<PyErr>>,
}

impl CallableProblem {
    fn call(&self, py: Python<'_>, x: &[f64], out: &mut Evaluation) -> PyResult<()> {
        let arg = PyArray1::from_slice(py, x);
        let result = self.function.bind(py).call1((arg,))?;
        let k = self.constraint_names.len();
        let (f, g) = if k > 0 {
            let t = result.cast::<PyTuple>().map_err(|_| {
                value_error(format!(
                    "{}: the function must return (F, G) for a problem with n_constr = {k}",
                    self.name
                ))
            })?;
            if t.len() != 2 {
                return Err(value_error(format!(
                    "{}: the function returned a {}-tuple: expected (F, G)",
                    self.name,
                    t.len()
                )));
            }
            (t.get_item(0)?, Some(t.get_item(1)?))
        } else {
            (result, None)
        };
        let f = vector(py, &f, &format!("{}: F", self.name))?;
        if f.len() != self.n_obj {
            return Err(value_error(format!(
                "{}: F has {} values: expected n_obj = {}",
                self.name,
                f.len(),
                self.n_obj
            )));
        }
        out.objectives.copy_from_slice(&f);
        if let Some(g) = g {
            let g = vector(py, &g, &format!("{}: G", self.name))?;
            if g.len() != k {
                return Err(value_error(format!(
                    "{}: G has {} values: expected n_constr = {k}",
                    self.name,
                    g.len()
                )));
            }
            if let Some((j, v)) = g.iter().enumerate().find(|(_, v)| **v < 0.0) {
                return Err(value_error(format!(
                    "{}: G[{j}] = {v}: expected a non-negative violation amount (0: satisfied)",
                    self.name
                )));
            }
            out.constraints.copy_from_slice(&g);
        }
        Ok(())
    }
}

impl Problem for CallableProblem {
    fn name(&self) -> &str {
        &self.name
    }
    fn n_obj(&self) -> usize {
        self.n_obj
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn constraint_names(&self) -> &[String] {
        &self.constraint_names
    }
    fn evaluate(&self, x: &[f64], out: &mut Evaluation) {
        let stored = |e: PyErr| {
            let mut slot = self.error.lock().unwrap_or_else(|p| p.into_inner());
            if slot.is_none() {
                *slot = Some(e);
            }
        };
        if self
            .error
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .is_some()
        {
            out.objectives.fill(f64::NAN);
            return;
        }
        if let Err(e) = Python::attach(|py| self.call(py, x, out)) {
            stored(e);
            // evaluate_checked turns the NaN into an error that ends the run.
            out.objectives.fill(f64::NAN);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Runs

/// The result of `minimize`: the final Pareto set (distinct objective vectors, archive order).
#[pyclass(module = "firepath._native", name = "OptimizeResult", frozen)]
struct OptimizeResult {
    /// Decision vectors, (k, n_var).
    #[pyo3(get, name = "X")]
    x: Py<PyArray2<f64>>,
    /// Objectives, (k, n_obj).
    #[pyo3(get, name = "F")]
    f: Py<PyArray2<f64>>,
    /// Constraint-group violation amounts, (k, n_constr).
    #[pyo3(get, name = "G")]
    g: Py<PyArray2<f64>>,
    /// Total violation, (k,).
    #[pyo3(get, name = "CV")]
    cv: Py<PyArray1<f64>>,
    /// Algorithm name.
    #[pyo3(get)]
    algorithm: String,
    /// Problem name.
    #[pyo3(get)]
    problem: String,
    /// Run seed.
    #[pyo3(get)]
    seed: u64,
    /// Evaluations spent.
    #[pyo3(get)]
    evaluations: usize,
    /// Main-loop iterations completed.
    #[pyo3(get)]
    iterations: usize,
    /// Why the run stopped: max_iterations, max_evaluations, wall_time, cancelled.
    #[pyo3(get)]
    stopped_by: String,
    /// Wall time of the run, seconds.
    #[pyo3(get)]
    elapsed_s: f64,
}

#[pymethods]
impl OptimizeResult {
    fn __repr__(&self) -> String {
        format!(
            "OptimizeResult(algorithm={:?}, problem={:?}, seed={}, evaluations={}, points={})",
            self.algorithm,
            self.problem,
            self.seed,
            self.evaluations,
            Python::attach(|py| self.f.bind(py).shape()[0])
        )
    }
}

fn stop_name(r: StopReason) -> &'static str {
    match r {
        StopReason::MaxIterations => "max_iterations",
        StopReason::MaxEvaluations => "max_evaluations",
        StopReason::WallTime => "wall_time",
        StopReason::Cancelled => "cancelled",
        StopReason::Observer => "observer",
    }
}

fn result_of(
    py: Python<'_>,
    r: &RunResult,
    n_var: usize,
    n_obj: usize,
    k: usize,
) -> OptimizeResult {
    let set = &r.pareto_set;
    OptimizeResult {
        x: to_array2(py, set.iter().map(|s| s.x.as_slice()), n_var).unbind(),
        f: to_array2(py, set.iter().map(|s| s.objectives.as_slice()), n_obj).unbind(),
        g: to_array2(py, set.iter().map(|s| s.constraints.as_slice()), k).unbind(),
        cv: PyArray1::from_vec(py, set.iter().map(|s| s.violation).collect()).unbind(),
        algorithm: r.algorithm.clone(),
        problem: r.problem.clone(),
        seed: r.seed,
        evaluations: r.evaluations,
        iterations: r.iterations,
        stopped_by: stop_name(r.stopped_by).to_string(),
        elapsed_s: r.elapsed.as_secs_f64(),
    }
}

/// The run settings `minimize` passes to the executor.
struct RunSettings {
    algorithm: String,
    options: AlgorithmOptions,
    termination: Termination,
    seed: u64,
    threads: Option<usize>,
}

fn run_on(
    problem: &dyn Problem,
    s: &RunSettings,
    cancel: &CancelToken,
) -> Result<RunResult, MooError> {
    let algorithm = registry::by_name(&s.algorithm, &s.options)?;
    Executor::new(problem, algorithm)
        .seed(s.seed)
        .threads(s.threads)
        .termination(s.termination.clone())
        .cancel_on(cancel.clone())
        .run()
}

/// Minimizes `problem` with a catalogue algorithm. `problem` is a firepath `Problem` (a
/// benchmark or a UAV path problem: run in Rust with the GIL released) or a Python callable
/// `f(x) -> F` (or `(F, G)` when `n_constr > 0`), which then needs `bounds = (lower, upper)`
/// and `n_obj`. Same seed, same result bit for bit (and the same as `firepath bench` for a
/// benchmark at population 100 and `evaluations` evaluations, given the campaign's seed).
#[pyfunction]
#[pyo3(signature = (problem, bounds = None, n_obj = None, *, algorithm = "nsga2", evaluations = None, iterations = None, seed = 1, population = 100, archive_size = None, n_constr = 0, threads = None, name = "python"))]
#[allow(clippy::too_many_arguments)]
fn minimize(
    py: Python<'_>,
    problem: &Bound<'_, PyAny>,
    bounds: Option<&Bound<'_, PyAny>>,
    n_obj: Option<usize>,
    algorithm: &str,
    evaluations: Option<usize>,
    iterations: Option<usize>,
    seed: u64,
    population: usize,
    archive_size: Option<usize>,
    n_constr: usize,
    threads: Option<usize>,
    name: &str,
) -> PyResult<OptimizeResult> {
    registry::lookup(algorithm).map_err(moo_err)?;
    let termination = match (evaluations, iterations) {
        (Some(_), Some(_)) => {
            return Err(value_error(
                "pass evaluations or iterations, not both".to_string(),
            ))
        }
        (Some(0), None) => return Err(value_error("evaluations = 0: expected at least 1")),
        (None, Some(0)) => return Err(value_error("iterations = 0: expected at least 1")),
        (Some(e), None) => Termination::MaxEvaluations(e),
        (None, Some(t)) => Termination::MaxIterations(t),
        (None, None) => Termination::MaxEvaluations(5000),
    };
    if population == 0 {
        return Err(value_error(
            "population = 0: expected at least 1 individual",
        ));
    }
    let mut options = AlgorithmOptions {
        population,
        ..AlgorithmOptions::default()
    };
    if archive_size.is_some() {
        options.archive_capacity = archive_size;
    }
    let settings = RunSettings {
        algorithm: algorithm.to_string(),
        options,
        termination,
        seed,
        threads,
    };
    if let Ok(p) = problem.cast::<PyProblem>() {
        let p = p.get();
        if bounds.is_some() || n_obj.is_some() {
            return Err(value_error(
                "bounds and n_obj come from the firepath Problem; pass neither".to_string(),
            ));
        }
        let inner = p.inner.clone();
        let token = CancelToken::new();
        let run = interruptible(py, &token, || run_on(inner.as_ref(), &settings, &token))?
            .map_err(moo_err)?;
        return Ok(result_of(
            py,
            &run,
            inner.n_var(),
            inner.n_obj(),
            inner.n_constraints(),
        ));
    }
    if !problem.is_callable() {
        return Err(value_error(format!(
            "problem: {}: expected a firepath Problem or a callable f(x) -> F",
            problem.get_type().name()?
        )));
    }
    let Some(bounds) = bounds else {
        return Err(value_error(
            "bounds: missing: a callable problem needs bounds = (lower, upper)".to_string(),
        ));
    };
    let Some(n_obj) = n_obj.filter(|&m| m > 0) else {
        return Err(value_error(
            "n_obj: missing or 0: a callable problem needs its objective count".to_string(),
        ));
    };
    let (lower, upper): (Bound<'_, PyAny>, Bound<'_, PyAny>) = bounds
        .extract()
        .map_err(|_| value_error("bounds: expected a pair (lower, upper)".to_string()))?;
    let lower = vector(py, &lower, "bounds lower")?;
    let upper = vector(py, &upper, "bounds upper")?;
    let bounds = Bounds::new(lower, upper).map_err(moo_err)?;
    let n_var = bounds.len();
    let callable = CallableProblem {
        name: name.to_string(),
        function: problem.clone().unbind(),
        bounds,
        n_obj,
        constraint_names: (0..n_constr).map(|j| format!("g{}", j + 1)).collect(),
        error: Mutex::new(None),
    };
    // One evaluation thread: each call holds the GIL anyway (the result does not depend on it).
    let settings = RunSettings {
        threads: Some(settings.threads.unwrap_or(1)),
        ..settings
    };
    let token = CancelToken::new();
    let run = interruptible(py, &token, || run_on(&callable, &settings, &token))?;
    if let Some(e) = callable
        .error
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .take()
    {
        return Err(e);
    }
    let run = run.map_err(moo_err)?;
    Ok(result_of(py, &run, n_var, n_obj, n_constr))
}

// ---------------------------------------------------------------------------------------------
// Indicators

fn indicator_err(e: pareto::indicators::IndicatorError) -> PyErr {
    value_error(e.to_string())
}

/// Exact hypervolume of `F` (k × M) with respect to the reference point `ref` (M,).
#[pyfunction]
#[pyo3(name = "hypervolume")]
fn py_hypervolume(py: Python<'_>, f: &Bound<'_, PyAny>, r: &Bound<'_, PyAny>) -> PyResult<f64> {
    let r = vector(py, r, "ref")?;
    let f = matrix(py, f, Some(r.len()), "F")?;
    py.detach(|| pareto::indicators::try_hypervolume(&f, &r))
        .map_err(indicator_err)
}

/// Hypervolume of `F` normalised by the ideal and nadir points of `reference` (reference point
/// 1.1 in every objective; a zero range is taken as 1): the one rule of `plan`, `bench` and
/// `--compare` (`pareto::indicators::normalized_hv`).
#[pyfunction]
fn normalized_hypervolume(
    py: Python<'_>,
    f: &Bound<'_, PyAny>,
    reference: &Bound<'_, PyAny>,
) -> PyResult<f64> {
    let reference = matrix(py, reference, None, "reference")?;
    let m = reference.first().map(Vec::len);
    let f = matrix(py, f, m, "F")?;
    Ok(py.detach(|| pareto::indicators::normalized_hypervolume(&f, &reference)))
}

macro_rules! distance_indicator {
    ($name:ident, $try:path, $doc:literal) => {
        #[doc = $doc]
        #[pyfunction]
        fn $name(py: Python<'_>, f: &Bound<'_, PyAny>, r: &Bound<'_, PyAny>) -> PyResult<f64> {
            let r = matrix(py, r, None, "R")?;
            let m = r.first().map(Vec::len);
            let f = matrix(py, f, m, "F")?;
            py.detach(|| $try(&f, &r)).map_err(indicator_err)
        }
    };
}

distance_indicator!(
    igd,
    pareto::indicators::try_igd,
    "Inverted generational distance of `F` to the reference set `R`."
);
distance_indicator!(
    igd_plus,
    pareto::indicators::try_igd_plus,
    "IGD+ (Ishibuchi et al. 2015) of `F` to the reference set `R`."
);
distance_indicator!(
    gd,
    pareto::indicators::try_gd,
    "Generational distance of `F` to the reference set `R`."
);
distance_indicator!(
    gd_plus,
    pareto::indicators::try_gd_plus,
    "GD+ of `F` to the reference set `R`."
);

// ---------------------------------------------------------------------------------------------
// Scenarios and plans

/// A scenario loaded as `firepath plan` loads it (a bundled name or a TOML file; `dem`
/// replaces its terrain, else `FIREPATH_DEM` for scenarios whose terrain is a file).
#[pyclass(module = "firepath._native", name = "Scenario", frozen)]
struct PyScenario {
    request: planner::PlanRequest,
    scenario: RustScenario,
}

fn path_arg(p: Option<&Bound<'_, PyAny>>, what: &str) -> PyResult<Option<PathBuf>> {
    p.map(|p| {
        p.extract::<PathBuf>()
            .map_err(|_| value_error(format!("{what}: expected a path (str or os.PathLike)")))
    })
    .transpose()
}

#[pymethods]
impl PyScenario {
    /// Loads a scenario: a bundled name (`firepath.scenario_names()`) or a scenario file.
    #[staticmethod]
    #[pyo3(signature = (name, dem = None, nodata = None, band = None))]
    fn load(
        py: Python<'_>,
        name: &Bound<'_, PyAny>,
        dem: Option<&Bound<'_, PyAny>>,
        nodata: Option<&str>,
        band: Option<usize>,
    ) -> PyResult<Self> {
        let name: PathBuf = name.extract().map_err(|_| {
            value_error("name: expected a bundled scenario name or a path".to_string())
        })?;
        let mut request = planner::PlanRequest::new(name.to_string_lossy().into_owned());
        request.dem = path_arg(dem, "dem")?;
        request.nodata = nodata
            .map(|s| {
                s.parse::<terrain::NodataRule>().map_err(|_| {
                    value_error(format!("nodata {s:?}: expected fill, no-fly or error"))
                })
            })
            .transpose()?;
        request.band = band;
        let r = request.clone();
        let scenario = py.detach(move || r.load()).map_err(plan_err)?;
        Ok(Self { request, scenario })
    }

    /// The scenario's name.
    #[getter]
    fn name(&self) -> String {
        self.scenario.name.clone()
    }

    /// The UAV ids in priority order.
    #[getter]
    fn uav_ids(&self) -> Vec<String> {
        self.scenario.uavs.iter().map(|u| u.id.clone()).collect()
    }

    /// True when exports can place the scenario on the globe.
    #[getter]
    fn is_geographic(&self) -> bool {
        self.scenario.is_geographic()
    }

    /// The scenario's `[optimizer]` defaults: algorithm, seed, population.
    #[getter]
    fn optimizer<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let o = &self.scenario.optimizer;
        let d = PyDict::new(py);
        d.set_item("algorithm", &o.algorithm)?;
        d.set_item("seed", o.seed)?;
        d.set_item("population", o.population)?;
        d.set_item("seeding", o.seeding.name())?;
        Ok(d)
    }

    /// The path problem of UAV `uav_id` (default: the first). A later UAV keeps away from the
    /// earlier UAVs' chosen paths only when `plan` gives them: a `Plan` or a `firepath plan`
    /// output folder; without it the separation constraint is not evaluated (a warning says
    /// so, like `firepath evaluate`'s note).
    #[pyo3(signature = (uav_id = None, plan = None))]
    fn problem(
        &self,
        py: Python<'_>,
        uav_id: Option<&str>,
        plan: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyProblem> {
        let s = &self.scenario;
        let uav = match uav_id {
            Some(id) => s.uav(id).map_err(scenario_err)?,
            None => &s.uavs[0],
        };
        let before: Vec<&str> = s
            .uavs
            .iter()
            .take_while(|u| u.id != uav.id)
            .map(|u| u.id.as_str())
            .collect();
        let earlier = match plan {
            Some(p) if p.is_instance_of::<PyPlan>() => {
                let p = p.cast::<PyPlan>()?.get();
                p.outcome
                    .uavs
                    .iter()
                    .take_while(|u| u.id != uav.id)
                    .map(|u| u.path.clone())
                    .collect()
            }
            Some(p) => {
                let dir = path_arg(Some(p), "plan")?.unwrap_or_default();
                planner::earlier_paths(s, &uav.id, &dir).map_err(plan_err)?
            }
            None => {
                if !before.is_empty() {
                    let warnings = py.import("warnings")?;
                    warnings.call_method1(
                        "warn",
                        (format!(
                            "separation against the earlier UAVs ({}) is not evaluated; pass \
                             plan= (a Plan or a `firepath plan` output folder of this scenario) \
                             to evaluate it",
                            before.join(", ")
                        ),),
                    )?;
                }
                Vec::new()
            }
        };
        let problem = uav::scenario::report::problem_against(s, uav, earlier)
            .map_err(scenario_err)?
            .with_seeding(s.optimizer.seeding);
        Ok(PyProblem::of_path(problem))
    }

    /// Plans the fleet as `firepath plan` does (`None`: the scenario's or the CLI's default),
    /// with the GIL released. `select`: weighted, topsis or knee; `seeding`: graph, line or none.
    #[pyo3(signature = (algorithm = None, seed = None, evaluations = None, threads = None, *, population = None, iterations = None, select = None, seeding = None, allow_infeasible = false))]
    #[allow(clippy::too_many_arguments)]
    fn plan(
        &self,
        py: Python<'_>,
        algorithm: Option<String>,
        seed: Option<u64>,
        evaluations: Option<usize>,
        threads: Option<usize>,
        population: Option<usize>,
        iterations: Option<usize>,
        select: Option<&str>,
        seeding: Option<&str>,
        allow_infeasible: bool,
    ) -> PyResult<PyPlan> {
        let mut request = self.request.clone();
        if let Some(a) = &algorithm {
            registry::lookup(a).map_err(|e| value_error(format!("algorithm: {e}")))?;
        }
        request.algorithm = algorithm;
        request.seed = seed;
        request.evaluations = evaluations;
        request.iterations = iterations;
        request.threads = threads;
        request.population = population;
        request.allow_infeasible = allow_infeasible;
        if let Some(s) = select {
            request.select = s.parse().map_err(|_| {
                value_error(format!("select {s:?}: expected weighted, topsis or knee"))
            })?;
        }
        if let Some(m) = seeding {
            request.seeding = Some(uav::SeedingMode::parse(m).ok_or_else(|| {
                value_error(format!("seeding {m:?}: expected graph, line or none"))
            })?);
        }
        let token = CancelToken::new();
        request.cancel = Some(token.clone());
        let settings = request.settings_on(&self.scenario);
        let resolved = planner::ResolvedPlan::new(self.scenario.clone(), settings, &request)
            .map_err(plan_err)?;
        let outcome = interruptible(py, &token, || resolved.run(&mut planner::NoObserver))?
            .map_err(plan_err)?;
        PyPlan::new(py, outcome)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, uavs={:?})",
            self.scenario.name,
            self.uav_ids()
        )
    }
}

/// One UAV's results of a plan.
#[pyclass(module = "firepath._native", name = "UavResult", frozen, get_all)]
struct PyUav {
    /// The UAV's id.
    id: String,
    /// The seed of its run.
    seed: u64,
    /// The whole Pareto set's objectives, (k, M), rows in `front.csv` order.
    objectives: Py<PyArray2<f64>>,
    /// Total constraint violation of each member, (k,).
    violation: Py<PyArray1<f64>>,
    /// Each member's violation amount per constraint group, (k, n_constr).
    constraints: Py<PyArray2<f64>>,
    /// Each member's decision vector, (k, n_var).
    x: Py<PyArray2<f64>>,
    /// Each member's path: (n_nodes + 2, 4) arrays of x, y (model frame, m), z (absolute
    /// altitude, m) and t (s).
    paths: Py<PyList>,
    /// Index of the chosen member (a row of `objectives`).
    chosen: usize,
    /// True when the chosen path violates no constraint.
    feasible: bool,
    /// Objective names (columns of `objectives`).
    objective_names: Vec<String>,
    /// Constraint-group names (columns of `constraints`).
    constraint_names: Vec<String>,
    /// The UAV's problem as the fleet planned it (earlier UAVs' paths included).
    problem: Py<PyProblem>,
}

#[pymethods]
impl PyUav {
    /// The chosen member's path, (n_nodes + 2, 4).
    #[getter]
    fn chosen_path<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.paths.bind(py).get_item(self.chosen)
    }

    fn __repr__(&self) -> String {
        format!(
            "UavResult({:?}, chosen={}, feasible={})",
            self.id, self.chosen, self.feasible
        )
    }
}

/// A planned fleet (`Scenario.plan`).
#[pyclass(module = "firepath._native", name = "Plan", frozen)]
struct PyPlan {
    outcome: planner::PlanOutcome,
    uavs: Vec<Py<PyUav>>,
}

impl PyPlan {
    fn new(py: Python<'_>, outcome: planner::PlanOutcome) -> PyResult<Self> {
        let mut uavs = Vec::with_capacity(outcome.uavs.len());
        for u in &outcome.uavs {
            let m = u.problem.n_obj();
            let k = u.problem.n_constraints();
            let set = &u.run.pareto_set;
            let paths = PyList::empty(py);
            for e in &u.members {
                let rows: Vec<Vec<f64>> = e
                    .points
                    .iter()
                    .map(|p| vec![p.x, p.y, p.z_abs_m, p.t_s])
                    .collect();
                paths.append(owned_array2(py, &rows, 4))?;
            }
            let uav = PyUav {
                id: u.id.clone(),
                seed: u.seed,
                objectives: to_array2(py, u.members.iter().map(|e| e.objectives.as_slice()), m)
                    .unbind(),
                violation: PyArray1::from_vec(py, u.members.iter().map(|e| e.violation).collect())
                    .unbind(),
                constraints: to_array2(py, set.iter().map(|s| s.constraints.as_slice()), k)
                    .unbind(),
                x: to_array2(py, set.iter().map(|s| s.x.as_slice()), u.problem.n_var()).unbind(),
                paths: paths.unbind(),
                chosen: u.chosen,
                feasible: u.is_feasible(),
                objective_names: u
                    .problem
                    .objective_names()
                    .iter()
                    .map(|s| s.to_string())
                    .collect(),
                constraint_names: u.problem.constraint_names().to_vec(),
                problem: Py::new(py, PyProblem::of_path(u.problem.clone()))?,
            };
            uavs.push(Py::new(py, uav)?);
        }
        Ok(Self { outcome, uavs })
    }
}

#[pymethods]
impl PyPlan {
    /// Per UAV, in priority order.
    #[getter]
    fn uavs(&self, py: Python<'_>) -> Vec<Py<PyUav>> {
        self.uavs.iter().map(|u| u.clone_ref(py)).collect()
    }

    /// The settings as run.json records them.
    #[getter]
    fn settings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let text = serde_json::to_string(&self.outcome.settings)
            .map_err(|e| value_error(format!("settings: {e}")))?;
        py.import("json")?.call_method1("loads", (text,))
    }

    /// The `firepath plan` command line that reruns this plan.
    #[getter]
    fn rerun(&self) -> String {
        self.outcome.settings.command_line()
    }

    /// Every pair's closest approach: list of dicts (first, second, min_distance, required,
    /// satisfied).
    #[getter]
    fn pairs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for q in &self.outcome.pairs {
            let d = PyDict::new(py);
            d.set_item("first", &q.first)?;
            d.set_item("second", &q.second)?;
            d.set_item("min_distance", q.min_distance)?;
            d.set_item("required", q.required)?;
            d.set_item("satisfied", q.is_satisfied())?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// The summary `firepath plan` prints (settings line, per-UAV table, timings, notes).
    fn summary(&self) -> String {
        self.outcome.summary(std::time::Duration::ZERO)
    }

    /// Writes the same files as `firepath plan` into `dir` (created; each file written
    /// atomically): `figures` = "svg" (the CLI's default), "png" or "none". Returns the
    /// relative paths written.
    #[pyo3(signature = (dir, figures = "svg"))]
    fn write(
        &self,
        py: Python<'_>,
        dir: &Bound<'_, PyAny>,
        figures: &str,
    ) -> PyResult<Vec<String>> {
        let dir = path_arg(Some(dir), "dir")?.unwrap_or_default();
        let figures = match figures {
            "svg" => planner::Figures::Svg,
            "png" => planner::Figures::Png,
            "none" => planner::Figures::None,
            other => {
                return Err(value_error(format!(
                    "figures {other:?}: expected svg, png or none"
                )))
            }
        };
        let outcome = &self.outcome;
        py.detach(|| {
            std::fs::create_dir_all(&dir).map_err(|source| planner::PlanError::Io {
                path: dir.clone(),
                what: "create the output folder",
                source,
            })?;
            let files = outcome.artefacts(figures)?;
            planner::write_artefacts(&dir, &files)?;
            Ok(files.iter().map(|f| f.path.display().to_string()).collect())
        })
        .map_err(plan_err)
    }

    fn __repr__(&self) -> String {
        format!(
            "Plan({:?}, algorithm={:?}, seed={}, uavs={})",
            self.outcome.scenario.name,
            self.outcome.settings.algorithm,
            self.outcome.settings.seed,
            self.outcome.uavs.len()
        )
    }
}

// ---------------------------------------------------------------------------------------------

/// The native part of the `firepath` package (import `firepath`, not this).
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(algorithms, m)?)?;
    m.add_function(wrap_pyfunction!(scenario_names, m)?)?;
    m.add_function(wrap_pyfunction!(benchmark_names, m)?)?;
    m.add_function(wrap_pyfunction!(campaign_seed, m)?)?;
    m.add_function(wrap_pyfunction!(benchmark, m)?)?;
    m.add_function(wrap_pyfunction!(minimize, m)?)?;
    m.add_function(wrap_pyfunction!(py_hypervolume, m)?)?;
    m.add_function(wrap_pyfunction!(normalized_hypervolume, m)?)?;
    m.add_function(wrap_pyfunction!(igd, m)?)?;
    m.add_function(wrap_pyfunction!(igd_plus, m)?)?;
    m.add_function(wrap_pyfunction!(gd, m)?)?;
    m.add_function(wrap_pyfunction!(gd_plus, m)?)?;
    m.add_class::<PyProblem>()?;
    m.add_class::<PyScenario>()?;
    m.add_class::<PyPlan>()?;
    m.add_class::<PyUav>()?;
    m.add_class::<OptimizeResult>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
