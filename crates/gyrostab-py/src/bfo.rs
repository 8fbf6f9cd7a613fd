//! The bacterial foraging optimiser (`gyrostab::bfo`) with a Python
//! objective, or one of the Rust test problems, and its quality metrics.

use std::sync::Mutex;

use gyrostab::bfo::problems::{Dtlz, Zdt};
use gyrostab::bfo::{
    Bfo, BfoResult as RustBfoResult, Bounds, Control, Generation, ParetoBfo,
    ParetoResult as RustParetoResult, Problem, Stop,
};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use crate::arg;
use crate::error::{bad_argument, to_py};

/// A Rust test problem (ZDT, DTLZ), evaluated without calling Python.
///
/// >>> import gyrostab as gs
/// >>> zdt1 = gs.TestProblem.zdt1()
/// >>> zdt1.dimension, zdt1.objectives
/// (30, 2)
#[pyclass(frozen, module = "gyrostab")]
pub struct TestProblem {
    inner: Box<dyn Problem + Send + Sync>,
    name: String,
}

#[pymethods]
impl TestProblem {
    /// ZDT1 with ``variables`` variables (default 30) on [0, 1].
    #[staticmethod]
    #[pyo3(signature = (variables = 30))]
    fn zdt1(#[pyo3(from_py_with = arg::variables)] variables: usize) -> PyResult<Self> {
        Ok(Self {
            inner: Box::new(Zdt::zdt1(variables).map_err(to_py)?),
            name: format!("TestProblem.zdt1({variables})"),
        })
    }
    /// ZDT2 with ``variables`` variables (default 30) on [0, 1].
    #[staticmethod]
    #[pyo3(signature = (variables = 30))]
    fn zdt2(#[pyo3(from_py_with = arg::variables)] variables: usize) -> PyResult<Self> {
        Ok(Self {
            inner: Box::new(Zdt::zdt2(variables).map_err(to_py)?),
            name: format!("TestProblem.zdt2({variables})"),
        })
    }
    /// ZDT3 with ``variables`` variables (default 30) on [0, 1].
    #[staticmethod]
    #[pyo3(signature = (variables = 30))]
    fn zdt3(#[pyo3(from_py_with = arg::variables)] variables: usize) -> PyResult<Self> {
        Ok(Self {
            inner: Box::new(Zdt::zdt3(variables).map_err(to_py)?),
            name: format!("TestProblem.zdt3({variables})"),
        })
    }
    /// DTLZ2 with ``objectives`` objectives and ``variables`` variables.
    #[staticmethod]
    #[pyo3(signature = (objectives = 3, variables = 12))]
    fn dtlz2(
        #[pyo3(from_py_with = arg::objectives)] objectives: usize,
        #[pyo3(from_py_with = arg::variables)] variables: usize,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: Box::new(Dtlz::dtlz2(objectives, variables).map_err(to_py)?),
            name: format!("TestProblem.dtlz2({objectives}, {variables})"),
        })
    }
    /// Number of variables.
    #[getter]
    fn dimension(&self) -> usize {
        self.inner.dimension()
    }
    /// Number of objectives.
    #[getter]
    fn objectives(&self) -> usize {
        self.inner.objectives()
    }
    /// The box's lower bounds.
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.bounds().lower().to_vec().into_pyarray(py)
    }
    /// The box's upper bounds.
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.bounds().upper().to_vec().into_pyarray(py)
    }
    /// The objectives at one point ``x``.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = arg::x)] x: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = crate::sea::finite_slice("x", &x)?;
        if x.len() != self.inner.dimension() {
            return Err(bad_argument(
                "x",
                format!(
                    "has {} elements, the problem {}",
                    x.len(),
                    self.inner.dimension()
                ),
            ));
        }
        let mut objectives = vec![0.0; self.inner.objectives()];
        let mut constraints = vec![0.0; self.inner.constraints()];
        self.inner.evaluate(x, &mut objectives, &mut constraints);
        Ok(objectives.into_pyarray(py))
    }
    fn __repr__(&self) -> String {
        self.name.clone()
    }
}

/// What a Python objective returned: a float, or a sequence or array of
/// floats, or an (objectives, constraints) pair.
#[derive(FromPyObject)]
enum Values<'py> {
    Float(f64),
    Array(PyReadonlyArray1<'py, f64>),
    List(Vec<f64>),
}

impl Values<'_> {
    fn write(&self, into: &mut [f64], what: &str) -> Result<(), String> {
        let values: &[f64] = match self {
            Values::Float(v) => std::slice::from_ref(v),
            Values::Array(a) => a.as_slice().map_err(|e| e.to_string())?,
            Values::List(v) => v,
        };
        if values.len() != into.len() {
            return Err(format!(
                "the objective returned {} {what}, expected {}",
                values.len(),
                into.len()
            ));
        }
        into.copy_from_slice(values);
        Ok(())
    }
}

/// A problem whose objective is a Python callable: ``f(x) -> objectives``
/// or, with constraints, ``f(x) -> (objectives, constraints)`` (g ≤ 0
/// feasible). The first exception it raises ends the run and is raised
/// again once the optimiser has returned.
struct PythonProblem {
    bounds: Bounds,
    objectives: usize,
    constraints: usize,
    function: Py<PyAny>,
    error: Mutex<Option<PyErr>>,
}

impl PythonProblem {
    fn failed(&self) -> bool {
        self.error.lock().map(|e| e.is_some()).unwrap_or(true)
    }

    fn call(
        &self,
        py: Python<'_>,
        x: &[f64],
        objectives: &mut [f64],
        constraints: &mut [f64],
    ) -> PyResult<()> {
        let point = PyArray1::from_slice(py, x);
        let value = self.function.call1(py, (point,))?;
        let value = value.bind(py);
        let result = if self.constraints == 0 {
            value
                .extract::<Values<'_>>()?
                .write(objectives, "objectives")
        } else {
            let (f, g): (Values<'_>, Values<'_>) = value.extract().map_err(|_| {
                pyo3::exceptions::PyTypeError::new_err(
                    "with constraints the objective must return a pair (objectives, constraints)",
                )
            })?;
            f.write(objectives, "objectives")
                .and_then(|()| g.write(constraints, "constraints"))
        };
        result.map_err(pyo3::exceptions::PyValueError::new_err)
    }
}

impl Problem for PythonProblem {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn objectives(&self) -> usize {
        self.objectives
    }
    fn constraints(&self) -> usize {
        self.constraints
    }
    fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) {
        if self.failed() {
            objectives.fill(f64::NAN);
            return;
        }
        // The optimiser runs with the interpreter released; each evaluation
        // attaches to call the objective.
        let outcome = Python::attach(|py| self.call(py, x, objectives, constraints));
        if let Err(error) = outcome {
            objectives.fill(f64::NAN);
            if let Ok(mut slot) = self.error.lock() {
                slot.get_or_insert(error);
            }
        }
    }
}

fn bounds_of(
    lower: PyReadonlyArray1<'_, f64>,
    upper: PyReadonlyArray1<'_, f64>,
) -> PyResult<Bounds> {
    let lower = crate::sea::finite_slice("lower", &lower)?.to_vec();
    let upper = crate::sea::finite_slice("upper", &upper)?.to_vec();
    Bounds::new(lower, upper).map_err(to_py)
}

/// The problem of a call: a Rust test problem, or a Python callable with
/// its box.
enum Objective {
    Rust(Py<TestProblem>),
    Python(PythonProblem),
}

impl Objective {
    fn of(
        objective: &Bound<'_, PyAny>,
        lower: Option<PyReadonlyArray1<'_, f64>>,
        upper: Option<PyReadonlyArray1<'_, f64>>,
        objectives: usize,
        constraints: usize,
    ) -> PyResult<Self> {
        if let Ok(problem) = objective.cast::<TestProblem>() {
            if lower.is_some() || upper.is_some() {
                return Err(bad_argument("lower", "a TestProblem brings its own bounds"));
            }
            return Ok(Objective::Rust(problem.clone().unbind()));
        }
        if !objective.is_callable() {
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "argument 'objective': must be callable or a TestProblem, not {}",
                objective.get_type().name()?
            )));
        }
        let (Some(lower), Some(upper)) = (lower, upper) else {
            return Err(pyo3::exceptions::PyTypeError::new_err(
                "a Python objective needs the box: 'lower' and 'upper' arrays",
            ));
        };
        Ok(Objective::Python(PythonProblem {
            bounds: bounds_of(lower, upper)?,
            objectives,
            constraints,
            function: objective.clone().unbind(),
            error: Mutex::new(None),
        }))
    }

    fn problem(&self) -> &(dyn Problem + Sync) {
        match self {
            Objective::Rust(p) => p.get().inner.as_ref(),
            Objective::Python(p) => p,
        }
    }

    /// Raises the objective's first exception, if it raised one.
    fn raise(self) -> PyResult<()> {
        match self {
            Objective::Python(p) => match p.error.into_inner() {
                Ok(Some(error)) => Err(error),
                _ => Ok(()),
            },
            Objective::Rust(_) => Ok(()),
        }
    }
}

/// Stops the run as soon as a Python objective has raised.
fn stop_on_error(objective: &Objective) -> impl FnMut(&Generation<'_>) -> Control + '_ {
    move |_| match objective {
        Objective::Python(p) if p.failed() => Control::Stop,
        _ => Control::Continue,
    }
}

fn stop_name(stop: Stop) -> &'static str {
    match stop {
        Stop::Budget => "budget",
        Stop::Target => "target",
        Stop::Completed => "completed",
        Stop::Observer => "observer",
    }
}

/// The outcome of a single-objective run.
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct BfoResult {
    /// The best point.
    pub x: Py<PyArray1<f64>>,
    /// Its objective value.
    pub value: f64,
    /// Its total constraint violation (0: feasible).
    pub violation: f64,
    /// Evaluations made.
    pub evaluations: usize,
    /// Evaluations whose objective was NaN or infinite.
    pub invalid_evaluations: usize,
    /// Chemotactic generations completed.
    pub generations: usize,
    /// Why the run ended: "budget", "target", "completed" or "observer".
    pub stop: &'static str,
}

/// The outcome of a multi-objective run: the archive of non-dominated
/// points, sorted by the first objective.
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct ParetoResult {
    /// The archive's points (k × n).
    pub x: Py<PyArray2<f64>>,
    /// Their objective vectors (k × m): the front.
    pub front: Py<PyArray2<f64>>,
    /// Their constraint violations (k).
    pub violation: Py<PyArray1<f64>>,
    /// Evaluations made.
    pub evaluations: usize,
    /// Evaluations whose objectives were NaN or infinite.
    pub invalid_evaluations: usize,
    /// Chemotactic generations completed.
    pub generations: usize,
    /// Why the run ended.
    pub stop: &'static str,
}

fn matrix(py: Python<'_>, rows: Vec<Vec<f64>>, columns: usize) -> PyResult<Py<PyArray2<f64>>> {
    let count = rows.len();
    let flat: Vec<f64> = rows.into_iter().flatten().collect();
    Ok(flat.into_pyarray(py).reshape([count, columns])?.unbind())
}

/// Minimises ``objective`` — a Python callable ``f(x: ndarray) -> float``
/// over the box [``lower``, ``upper``], or a ``TestProblem`` — by
/// bacterial foraging with Passino's defaults (``population`` 50, …),
/// within ``max_evaluations``. The same seed gives the same result, bit for
/// bit. With ``constraints`` = k > 0 the callable returns ``(f, g)`` with
/// k constraint values, g ≤ 0 feasible.
///
/// >>> import numpy as np, gyrostab as gs
/// >>> result = gs.minimize(lambda x: float(np.sum((x - 0.5) ** 2)), np.zeros(3), np.ones(3),
/// ...     seed=1, max_evaluations=5000)
/// >>> result.value < 1e-3
/// True
#[pyfunction]
#[pyo3(signature = (
    objective, lower = None, upper = None, *, seed, max_evaluations = None, population = None,
    constraints = 0, target = None
))]
#[allow(clippy::too_many_arguments)]
fn minimize(
    py: Python<'_>,
    objective: &Bound<'_, PyAny>,
    #[pyo3(from_py_with = arg::lower)] lower: Option<PyReadonlyArray1<'_, f64>>,
    #[pyo3(from_py_with = arg::upper)] upper: Option<PyReadonlyArray1<'_, f64>>,
    #[pyo3(from_py_with = arg::seed)] seed: u64,
    #[pyo3(from_py_with = arg::max_evaluations)] max_evaluations: Option<usize>,
    #[pyo3(from_py_with = arg::population)] population: Option<usize>,
    #[pyo3(from_py_with = arg::constraints)] constraints: usize,
    #[pyo3(from_py_with = arg::target)] target: Option<f64>,
) -> PyResult<BfoResult> {
    let objective = Objective::of(objective, lower, upper, 1, constraints)?;
    let mut settings = Bfo::builder();
    if let Some(evaluations) = max_evaluations {
        settings = settings.max_evaluations(evaluations);
    }
    if let Some(population) = population {
        settings = settings.population(population);
    }
    if let Some(target) = target {
        settings = settings.target(target);
    }
    let solver = settings.build().map_err(to_py)?;
    let result: gyrostab::bfo::Result<RustBfoResult> = py.detach(|| {
        let mut observer = stop_on_error(&objective);
        solver.run_observed(objective.problem(), seed, &mut observer)
    });
    objective.raise()?;
    let result = result.map_err(to_py)?;
    Ok(BfoResult {
        value: result.best.value(),
        violation: result.best.violation,
        x: result.best.x.into_pyarray(py).unbind(),
        evaluations: result.evaluations,
        invalid_evaluations: result.invalid_evaluations,
        generations: result.generations,
        stop: stop_name(result.stop),
    })
}

/// Minimises several objectives at once by Pareto bacterial foraging
/// (``ParetoBfo`` with its defaults: population 50, archive of 100, …):
/// ``objective`` is a callable ``f(x: ndarray) -> sequence of floats``
/// (``objectives`` of them) over [``lower``, ``upper``], or a
/// ``TestProblem``. The same seed gives the same front, bit for bit.
///
/// >>> import gyrostab as gs
/// >>> result = gs.pareto_minimize(gs.TestProblem.zdt1(), seed=0, max_evaluations=25_000)
/// >>> hv = gs.hypervolume(result.front, [1.1, 1.1])
/// >>> 0.86 < hv < 0.88
/// True
#[pyfunction]
#[pyo3(signature = (
    objective, lower = None, upper = None, *, seed, objectives = 2, max_evaluations = None,
    population = None, archive_capacity = None, constraints = 0
))]
#[allow(clippy::too_many_arguments)]
fn pareto_minimize(
    py: Python<'_>,
    objective: &Bound<'_, PyAny>,
    #[pyo3(from_py_with = arg::lower)] lower: Option<PyReadonlyArray1<'_, f64>>,
    #[pyo3(from_py_with = arg::upper)] upper: Option<PyReadonlyArray1<'_, f64>>,
    #[pyo3(from_py_with = arg::seed)] seed: u64,
    #[pyo3(from_py_with = arg::objectives)] objectives: usize,
    #[pyo3(from_py_with = arg::max_evaluations)] max_evaluations: Option<usize>,
    #[pyo3(from_py_with = arg::population)] population: Option<usize>,
    #[pyo3(from_py_with = arg::archive_capacity)] archive_capacity: Option<usize>,
    #[pyo3(from_py_with = arg::constraints)] constraints: usize,
) -> PyResult<ParetoResult> {
    if objectives == 0 {
        return Err(bad_argument("objectives", "must be at least 1"));
    }
    let objective = Objective::of(objective, lower, upper, objectives, constraints)?;
    let mut settings = ParetoBfo::builder();
    if let Some(evaluations) = max_evaluations {
        settings = settings.max_evaluations(evaluations);
    }
    if let Some(population) = population {
        settings = settings.population(population);
    }
    if let Some(capacity) = archive_capacity {
        settings = settings.archive_capacity(capacity);
    }
    let solver = settings.build().map_err(to_py)?;
    let result: gyrostab::bfo::Result<RustParetoResult> = py.detach(|| {
        let mut observer = stop_on_error(&objective);
        solver.run_observed(objective.problem(), seed, &mut observer)
    });
    let (dimension, count) = {
        let p = objective.problem();
        (p.dimension(), p.objectives())
    };
    objective.raise()?;
    let result = result.map_err(to_py)?;
    let violation: Vec<f64> = result.archive.iter().map(|s| s.violation).collect();
    let front = result.front();
    let x: Vec<Vec<f64>> = result.archive.into_iter().map(|s| s.x).collect();
    Ok(ParetoResult {
        x: matrix(py, x, dimension)?,
        front: matrix(py, front, count)?,
        violation: violation.into_pyarray(py).unbind(),
        evaluations: result.evaluations,
        invalid_evaluations: result.invalid_evaluations,
        generations: result.generations,
        stop: stop_name(result.stop),
    })
}

/// The hypervolume dominated by ``points`` (k × m, minimisation) up to
/// ``reference`` (m), exact.
///
/// >>> import numpy as np, gyrostab as gs
/// >>> gs.hypervolume(np.array([[0.0, 1.0], [1.0, 0.0]]), [2.0, 2.0])
/// 3.0
#[pyfunction]
fn hypervolume(
    #[pyo3(from_py_with = arg::points)] points: PyReadonlyArray2<'_, f64>,
    #[pyo3(from_py_with = arg::reference)] reference: Vec<f64>,
) -> PyResult<f64> {
    let points = points.as_array();
    let rows: Vec<Vec<f64>> = points.rows().into_iter().map(|r| r.to_vec()).collect();
    gyrostab::bfo::metrics::hypervolume(&rows, &reference).map_err(to_py)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<TestProblem>()?;
    m.add_class::<BfoResult>()?;
    m.add_class::<ParetoResult>()?;
    m.add_function(wrap_pyfunction!(minimize, m)?)?;
    m.add_function(wrap_pyfunction!(pareto_minimize, m)?)?;
    m.add_function(wrap_pyfunction!(hypervolume, m)?)?;
    Ok(())
}
