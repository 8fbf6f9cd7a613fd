//! The coupled simulation (`gyrostab::sim`): runs, comparisons, Monte Carlo
//! over seeds and batches of runs on the Rust thread pool, with numpy
//! series handed back without a copy.

use gyrostab::sim::{
    self, Capsize as RustCapsize, MonteCarloSummary as RustSummary, PrecessionUse as RustUse,
    RollReduction as RustReduction, RunMetrics as RustMetrics, RunResult as RustRun,
    SeedOutcome as RustOutcome, SignalStatistics as RustStatistics, Simulation as RustSimulation,
    Spread as RustSpread,
};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;

use crate::arg;
use crate::error::{bad_argument, to_py};
use crate::gyro::units_of;
use crate::sea::Sea;
use crate::vessel::Vessel;

/// Mean, standard deviation, RMS, largest magnitude and significant (mean
/// of the 1/3 highest half-cycle) amplitude of a series.
#[pyclass(frozen, get_all, module = "gyrostab")]
#[derive(Clone)]
pub struct SignalStatistics {
    /// Mean.
    pub mean: f64,
    /// Standard deviation (population).
    pub standard_deviation: f64,
    /// Root mean square.
    pub rms: f64,
    /// Largest magnitude.
    pub max_abs: f64,
    /// Significant amplitude: the mean of the highest third of the
    /// half-cycle amplitudes.
    pub significant_amplitude: f64,
}

impl From<&RustStatistics> for SignalStatistics {
    fn from(s: &RustStatistics) -> Self {
        Self {
            mean: s.mean,
            standard_deviation: s.standard_deviation,
            rms: s.rms,
            max_abs: s.max_abs,
            significant_amplitude: s.significant_amplitude,
        }
    }
}

/// How a unit used its precession range.
#[pyclass(frozen, get_all, module = "gyrostab")]
#[derive(Clone)]
pub struct PrecessionUse {
    /// Largest |β|, rad.
    pub max_precession: f64,
    /// Share of the time on the end stops.
    pub time_on_stops: f64,
    /// Mean power into the damper, W.
    pub mean_damper_power: f64,
}

/// A capsize: the time (s) and roll angle (rad) at which the run stopped.
#[pyclass(frozen, get_all, module = "gyrostab")]
#[derive(Clone)]
pub struct Capsize {
    /// Time, s.
    pub time: f64,
    /// Roll angle, rad.
    pub angle: f64,
}

/// The figures of one run.
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct RunMetrics {
    /// Statistics of the roll angle, rad.
    pub roll: Py<SignalStatistics>,
    /// Statistics of the wave slope, rad.
    pub wave_slope: Py<SignalStatistics>,
    /// Each unit's use of its precession range.
    pub precession: Vec<Py<PrecessionUse>>,
    /// Largest |β| of any unit, rad.
    pub max_precession: f64,
    /// Largest total roll torque of the units, N m.
    pub max_total_roll_torque: f64,
    /// Largest total pitch torque of the units, N m.
    pub max_total_pitch_torque: f64,
    /// Largest total yaw torque of the units, N m.
    pub max_total_yaw_torque: f64,
    /// Largest yaw torque of any one unit, N m.
    pub max_unit_yaw_torque: f64,
    /// The capsize, None if the vessel stayed up.
    pub capsize: Option<Py<Capsize>>,
}

fn metrics(py: Python<'_>, m: &RustMetrics) -> PyResult<RunMetrics> {
    Ok(RunMetrics {
        roll: Py::new(py, SignalStatistics::from(&m.roll))?,
        wave_slope: Py::new(py, SignalStatistics::from(&m.wave_slope))?,
        precession: m
            .precession
            .iter()
            .map(|u: &RustUse| {
                Py::new(
                    py,
                    PrecessionUse {
                        max_precession: u.max_precession,
                        time_on_stops: u.time_on_stops,
                        mean_damper_power: u.mean_damper_power,
                    },
                )
            })
            .collect::<PyResult<_>>()?,
        max_precession: m.max_precession,
        max_total_roll_torque: m.max_total_roll_torque,
        max_total_pitch_torque: m.max_total_pitch_torque,
        max_total_yaw_torque: m.max_total_yaw_torque,
        max_unit_yaw_torque: m.max_unit_yaw_torque,
        capsize: m
            .capsize
            .map(|c: RustCapsize| {
                Py::new(
                    py,
                    Capsize {
                        time: c.time,
                        angle: c.angle,
                    },
                )
            })
            .transpose()?,
    })
}

#[pymethods]
impl RunMetrics {
    fn __repr__(&self, py: Python<'_>) -> String {
        let roll = self.roll.get();
        let _ = py;
        format!(
            "RunMetrics(roll std={:.6} rad, roll max={:.6} rad, max_precession={:.4} rad, capsized={})",
            roll.standard_deviation,
            roll.max_abs,
            self.max_precession,
            if self.capsize.is_some() {
                "True"
            } else {
                "False"
            }
        )
    }
}

/// The series and metrics of one run. Every series is a numpy array whose
/// memory is the Rust vector the run filled (no copy): ``time`` (s),
/// ``wave_slope`` α (rad), ``wave_moment`` (N m), ``roll`` φ (rad),
/// ``roll_rate`` (rad/s), and per unit ``precession`` β (rad),
/// ``precession_rate`` (rad/s) and ``damper_power`` (W); the torques are
/// n × 3 arrays of roll, pitch and yaw (N m).
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct RunResult {
    /// Output times, s.
    pub time: Py<PyArray1<f64>>,
    /// Wave slope α, rad.
    pub wave_slope: Py<PyArray1<f64>>,
    /// Wave moment Δ GM r α, N m.
    pub wave_moment: Py<PyArray1<f64>>,
    /// Roll angle φ, rad.
    pub roll: Py<PyArray1<f64>>,
    /// Roll rate, rad/s.
    pub roll_rate: Py<PyArray1<f64>>,
    /// Each unit's precession angle β, rad.
    pub precession: Vec<Py<PyArray1<f64>>>,
    /// Each unit's precession rate, rad/s.
    pub precession_rate: Vec<Py<PyArray1<f64>>>,
    /// Each unit's damper power, W.
    pub damper_power: Vec<Py<PyArray1<f64>>>,
    /// Each unit's torque on the hull (n × 3: roll, pitch, yaw), N m.
    pub unit_torque: Vec<Py<PyArray2<f64>>>,
    /// The units' total torque on the hull (n × 3: roll, pitch, yaw), N m.
    pub total_torque: Py<PyArray2<f64>>,
    /// The run's figures.
    pub metrics: Py<RunMetrics>,
}

fn torque_array(py: Python<'_>, torque: &[sim::AxisTorque]) -> PyResult<Py<PyArray2<f64>>> {
    let flat: Vec<f64> = torque
        .iter()
        .flat_map(|t| [t.roll, t.pitch, t.yaw])
        .collect();
    Ok(flat.into_pyarray(py).reshape([torque.len(), 3])?.unbind())
}

fn run_result(py: Python<'_>, run: RustRun) -> PyResult<RunResult> {
    let metrics = Py::new(py, metrics(py, &run.metrics)?)?;
    let series = run.series;
    let total_torque = torque_array(py, &series.total_torque)?;
    let mut precession = Vec::new();
    let mut precession_rate = Vec::new();
    let mut damper_power = Vec::new();
    let mut unit_torque = Vec::new();
    for unit in series.units {
        unit_torque.push(torque_array(py, &unit.torque)?);
        precession.push(unit.precession.into_pyarray(py).unbind());
        precession_rate.push(unit.precession_rate.into_pyarray(py).unbind());
        damper_power.push(unit.damper_power.into_pyarray(py).unbind());
    }
    Ok(RunResult {
        time: series.time.into_pyarray(py).unbind(),
        wave_slope: series.wave_slope.into_pyarray(py).unbind(),
        wave_moment: series.wave_moment.into_pyarray(py).unbind(),
        roll: series.roll.into_pyarray(py).unbind(),
        roll_rate: series.roll_rate.into_pyarray(py).unbind(),
        precession,
        precession_rate,
        damper_power,
        unit_torque,
        total_torque,
        metrics,
    })
}

#[pymethods]
impl RunResult {
    fn __len__(&self, py: Python<'_>) -> usize {
        numpy::PyUntypedArrayMethods::len(self.time.bind(py))
    }
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "RunResult(<{} points, {} units>, {})",
            numpy::PyUntypedArrayMethods::len(self.time.bind(py)),
            self.precession.len(),
            self.metrics.get().__repr__(py)
        )
    }
}

/// Roll reduction 1 − on/off by standard deviation, maximum and significant
/// amplitude.
#[pyclass(frozen, get_all, module = "gyrostab")]
#[derive(Clone)]
pub struct RollReduction {
    /// By standard deviation (the seed paper's eq. 36).
    pub by_standard_deviation: f64,
    /// By the largest amplitude (the paper's Table 1).
    pub by_maximum: f64,
    /// By the significant amplitude.
    pub by_significant_amplitude: f64,
}

impl From<&RustReduction> for RollReduction {
    fn from(r: &RustReduction) -> Self {
        Self {
            by_standard_deviation: r.by_standard_deviation,
            by_maximum: r.by_maximum,
            by_significant_amplitude: r.by_significant_amplitude,
        }
    }
}

#[pymethods]
impl RollReduction {
    fn __repr__(&self) -> String {
        format!(
            "RollReduction(by_standard_deviation={}, by_maximum={}, by_significant_amplitude={})",
            self.by_standard_deviation, self.by_maximum, self.by_significant_amplitude
        )
    }
}

/// A gyro-off and a gyro-on run in the same sea, and the roll reduction.
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct Comparison {
    /// The vessel alone.
    pub off: Py<RunResult>,
    /// With the gyros.
    pub on: Py<RunResult>,
    /// The roll reduction.
    pub reduction: Py<RollReduction>,
}

/// The figures of a comparison, without the series (what a batch keeps).
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct ComparisonMetrics {
    /// The vessel alone.
    pub off: Py<RunMetrics>,
    /// With the gyros.
    pub on: Py<RunMetrics>,
    /// The roll reduction.
    pub reduction: Py<RollReduction>,
}

/// The spread of one figure over the seeds of a Monte Carlo run.
#[pyclass(frozen, get_all, module = "gyrostab")]
#[derive(Clone)]
pub struct Spread {
    /// Mean over the seeds.
    pub mean: f64,
    /// Sample standard deviation over the seeds.
    pub standard_deviation: f64,
    /// Lower end of the 95 % confidence interval of the mean.
    pub lower_95: f64,
    /// Upper end of the 95 % confidence interval of the mean.
    pub upper_95: f64,
    /// Number of seeds.
    pub count: usize,
}

impl From<&RustSpread> for Spread {
    fn from(s: &RustSpread) -> Self {
        Self {
            mean: s.mean,
            standard_deviation: s.standard_deviation,
            lower_95: s.lower_95,
            upper_95: s.upper_95,
            count: s.count,
        }
    }
}

/// One seed of a Monte Carlo run.
#[pyclass(frozen, get_all, module = "gyrostab")]
#[derive(Clone)]
pub struct SeedOutcome {
    /// The seed.
    pub seed: u64,
    /// Roll standard deviation without gyros, rad.
    pub roll_std_off: f64,
    /// Roll standard deviation with gyros, rad.
    pub roll_std_on: f64,
    /// Roll reduction by standard deviation.
    pub reduction_std: f64,
    /// Roll reduction by maximum.
    pub reduction_max: f64,
    /// Roll reduction by significant amplitude.
    pub reduction_significant: f64,
    /// Largest precession, rad.
    pub max_precession: f64,
    /// Whether either run capsized.
    pub capsized: bool,
}

impl From<&RustOutcome> for SeedOutcome {
    fn from(o: &RustOutcome) -> Self {
        Self {
            seed: o.seed,
            roll_std_off: o.roll_std_off,
            roll_std_on: o.roll_std_on,
            reduction_std: o.reduction_std,
            reduction_max: o.reduction_max,
            reduction_significant: o.reduction_significant,
            max_precession: o.max_precession,
            capsized: o.capsized,
        }
    }
}

/// A Monte Carlo run over seeds: every seed's outcome and the spread of
/// each figure.
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct MonteCarloSummary {
    /// Each seed's outcome, in the order given.
    pub seeds: Vec<SeedOutcome>,
    /// Roll std without gyros, rad.
    pub roll_std_off: Spread,
    /// Roll std with gyros, rad.
    pub roll_std_on: Spread,
    /// Reduction by standard deviation.
    pub reduction_std: Spread,
    /// Reduction by maximum.
    pub reduction_max: Spread,
    /// Reduction by significant amplitude.
    pub reduction_significant: Spread,
    /// Largest precession, rad.
    pub max_precession: Spread,
    /// Seeds with a capsize.
    pub capsized: usize,
}

impl From<&RustSummary> for MonteCarloSummary {
    fn from(s: &RustSummary) -> Self {
        Self {
            seeds: s.seeds.iter().map(SeedOutcome::from).collect(),
            roll_std_off: (&s.roll_std_off).into(),
            roll_std_on: (&s.roll_std_on).into(),
            reduction_std: (&s.reduction_std).into(),
            reduction_max: (&s.reduction_max).into(),
            reduction_significant: (&s.reduction_significant).into(),
            max_precession: (&s.max_precession).into(),
            capsized: s.capsized,
        }
    }
}

/// A checked simulation of a vessel with gyro units in a sea: built (and
/// its sea synthesised) once, run gyros on, off, or both.
///
/// ``vessel`` and ``duration`` (s) are required; ``gyros`` is a
/// ``GyroUnit``, a ``DoubleGyro`` or a list of them (default none);
/// ``sea`` defaults to calm water. The integrator is RK4 at ``step`` s
/// (default 0.01, the seed paper's), or ``method="dormand_prince"`` with
/// ``rtol`` and ``atol``. ``output_interval`` (s) defaults to the RK4
/// step; ``capsize_angle`` (rad) to the restoring law's angle of vanishing
/// stability; ``initial_roll`` (rad) and ``initial_roll_rate`` (rad/s) to
/// upright at rest.
///
/// >>> import gyrostab as gs
/// >>> sim = gs.Simulation(vessel=gs.Vessel.preset("jh750_stand_in"),
/// ...     gyros=gs.DoubleGyro.preset("jh750_stand_in_pair"),
/// ...     sea=gs.Sea.irregular(gs.Spectrum.wmo_sea_state(3), seed=1, components=256, cutoff=8.0),
/// ...     duration=150.0)
/// >>> comparison = sim.compare()
/// >>> comparison.reduction.by_standard_deviation > 0.5
/// True
/// >>> comparison.on.roll.shape
/// (15001,)
#[pyclass(frozen, module = "gyrostab")]
#[derive(Clone)]
pub struct Simulation {
    pub(crate) inner: RustSimulation,
}

#[pymethods]
impl Simulation {
    #[new]
    #[pyo3(signature = (
        *, vessel, duration, gyros = None, sea = None, step = None, method = "rk4",
        rtol = None, atol = None, output_interval = None, capsize_angle = None,
        initial_roll = 0.0, initial_roll_rate = 0.0
    ))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        py: Python<'_>,
        #[pyo3(from_py_with = arg::vessel)] vessel: PyRef<'_, Vessel>,
        #[pyo3(from_py_with = arg::duration)] duration: f64,
        gyros: Option<&Bound<'_, PyAny>>,
        #[pyo3(from_py_with = arg::sea)] sea: Option<PyRef<'_, Sea>>,
        #[pyo3(from_py_with = arg::step)] step: Option<f64>,
        #[pyo3(from_py_with = arg::method)] method: &'static str,
        #[pyo3(from_py_with = arg::rtol)] rtol: Option<f64>,
        #[pyo3(from_py_with = arg::atol)] atol: Option<f64>,
        #[pyo3(from_py_with = arg::output_interval)] output_interval: Option<f64>,
        #[pyo3(from_py_with = arg::capsize_angle)] capsize_angle: Option<f64>,
        #[pyo3(from_py_with = arg::initial_roll)] initial_roll: f64,
        #[pyo3(from_py_with = arg::initial_roll_rate)] initial_roll_rate: f64,
    ) -> PyResult<Self> {
        let mut b = RustSimulation::builder()
            .vessel(&vessel.inner)
            .duration(duration)
            .initial_roll(initial_roll, initial_roll_rate);
        for unit in units_of(gyros)? {
            b = b.unit(unit);
        }
        if let Some(sea) = sea {
            b = b.sea(sea.inner.clone());
        }
        match method {
            "rk4" => {
                if rtol.is_some() || atol.is_some() {
                    return Err(bad_argument(
                        "rtol",
                        "'rtol' and 'atol' go with method='dormand_prince', not 'rk4'",
                    ));
                }
                if let Some(step) = step {
                    b = b.rk4(step);
                }
            }
            "dormand_prince" => {
                if step.is_some() {
                    return Err(bad_argument(
                        "step",
                        "goes with method='rk4' (the adaptive method chooses its steps)",
                    ));
                }
                match (rtol, atol) {
                    (Some(rtol), Some(atol)) => b = b.dormand_prince(rtol, atol),
                    _ => {
                        return Err(bad_argument(
                            if rtol.is_none() { "rtol" } else { "atol" },
                            "method='dormand_prince' needs both 'rtol' and 'atol'",
                        ));
                    }
                }
            }
            other => {
                return Err(bad_argument(
                    "method",
                    format!("must be 'rk4' or 'dormand_prince', got {other:?}"),
                ));
            }
        }
        if let Some(interval) = output_interval {
            b = b.output_interval(interval);
        }
        if let Some(angle) = capsize_angle {
            b = b.capsize_angle(angle);
        }
        Ok(Self {
            inner: py.detach(move || b.build()).map_err(to_py)?,
        })
    }

    /// Runs with the gyros.
    fn run(&self, py: Python<'_>) -> PyResult<RunResult> {
        let run = py.detach(|| self.inner.run()).map_err(to_py)?;
        run_result(py, run)
    }

    /// Runs the vessel alone in the same sea.
    fn run_gyros_off(&self, py: Python<'_>) -> PyResult<RunResult> {
        let run = py.detach(|| self.inner.run_gyros_off()).map_err(to_py)?;
        run_result(py, run)
    }

    /// Runs gyros off and on and computes the roll reduction.
    fn compare(&self, py: Python<'_>) -> PyResult<Comparison> {
        let c = py.detach(|| self.inner.compare()).map_err(to_py)?;
        Ok(Comparison {
            off: Py::new(py, run_result(py, c.off)?)?,
            on: Py::new(py, run_result(py, c.on)?)?,
            reduction: Py::new(py, RollReduction::from(&c.reduction))?,
        })
    }

    /// The same simulation in the same sea with another seed (an irregular
    /// sea only).
    fn with_seed(
        &self,
        py: Python<'_>,
        #[pyo3(from_py_with = arg::seed)] seed: u64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: py.detach(|| self.inner.with_seed(seed)).map_err(to_py)?,
        })
    }

    /// Gyro-off and gyro-on runs for every seed (an irregular sea only), in
    /// parallel on the Rust thread pool; the result does not depend on the
    /// number of threads.
    ///
    /// >>> import gyrostab as gs
    /// >>> sim = gs.Simulation(vessel=gs.Vessel.preset("jh750_stand_in"),
    /// ...     gyros=gs.DoubleGyro.preset("jh750_stand_in_pair"),
    /// ...     sea=gs.Sea.irregular(gs.Spectrum.jonswap(0.3, 3.0), seed=0, components=128, cutoff=8.0),
    /// ...     duration=100.0)
    /// >>> summary = sim.monte_carlo(range(1, 9))
    /// >>> len(summary.seeds), summary.reduction_std.mean > 0.5
    /// (8, True)
    fn monte_carlo(
        &self,
        py: Python<'_>,
        #[pyo3(from_py_with = arg::seeds)] seeds: Vec<u64>,
    ) -> PyResult<MonteCarloSummary> {
        let summary = py
            .detach(|| sim::monte_carlo(&self.inner, seeds))
            .map_err(to_py)?;
        Ok(MonteCarloSummary::from(&summary))
    }

    /// The roll RAO |φ/α| (rad per rad of wave slope) of the linearised
    /// vessel with these gyros at frequencies ``omega`` (rad/s).
    fn rao<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = arg::omega)] omega: numpy::PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let omega = crate::sea::finite_slice("omega", &omega)?;
        let roll = self.inner.roll_model();
        let units = self.inner.units();
        let rao = py
            .detach(|| {
                gyrostab::sim::frequency::LinearisedSystem::new(roll, units).map(|s| s.rao(omega))
            })
            .map_err(to_py)?;
        Ok(rao.into_pyarray(py))
    }

    /// Simulated time, s.
    #[getter]
    fn duration(&self) -> f64 {
        self.inner.duration()
    }

    /// Output spacing, s.
    #[getter]
    fn output_interval(&self) -> f64 {
        self.inner.output_interval()
    }

    /// Number of gyro units.
    #[getter]
    fn unit_count(&self) -> usize {
        self.inner.units().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Simulation(<{} units>, duration={}, {:?})",
            self.inner.units().len(),
            self.inner.duration(),
            self.inner.method()
        )
    }
}

fn batch<T: Send>(
    py: Python<'_>,
    simulations: &[PyRef<'_, Simulation>],
    run: impl Fn(&RustSimulation) -> gyrostab::sim::Result<T> + Sync,
) -> PyResult<Vec<T>> {
    // Borrowed, not cloned: the classes are frozen, so the Rust
    // simulations can be shared with the pool while the `PyRef`s hold them.
    let simulations: Vec<&RustSimulation> = simulations.iter().map(|s| &s.inner).collect();
    py.detach(|| {
        simulations
            .par_iter()
            .enumerate()
            .map(|(i, s)| run(s).map_err(|e| (i, e)))
            .collect::<Result<Vec<T>, _>>()
    })
    .map_err(|(i, e)| to_py(format!("simulations[{i}]: {e}")))
}

/// Runs every simulation with its gyros (``gyros_on=True``) or without, in
/// parallel on the Rust thread pool, and returns each run's metrics (the
/// series are not kept). The same numbers as ``Simulation.run`` one by one.
#[pyfunction]
#[pyo3(signature = (simulations, *, gyros_on = true))]
fn run_many(
    py: Python<'_>,
    #[pyo3(from_py_with = arg::simulations)] simulations: Vec<PyRef<'_, Simulation>>,
    #[pyo3(from_py_with = arg::gyros_on)] gyros_on: bool,
) -> PyResult<Vec<RunMetrics>> {
    let runs = batch(py, &simulations, |s| {
        if gyros_on { s.run() } else { s.run_gyros_off() }.map(|r| r.metrics)
    })?;
    runs.iter().map(|m| metrics(py, m)).collect()
}

/// Compares every simulation gyros off and on, in parallel on the Rust
/// thread pool, and returns each comparison's metrics and reduction (the
/// series are not kept). The same numbers as ``Simulation.compare`` one by
/// one.
///
/// >>> import gyrostab as gs
/// >>> base = gs.Simulation(vessel=gs.Vessel.preset("jh750_stand_in"),
/// ...     gyros=gs.DoubleGyro.preset("jh750_stand_in_pair"),
/// ...     sea=gs.Sea.irregular(gs.Spectrum.wmo_sea_state(3), seed=1, components=256, cutoff=8.0),
/// ...     duration=60.0)
/// >>> results = gs.compare_many([base.with_seed(s) for s in range(4)])
/// >>> len(results)
/// 4
#[pyfunction]
fn compare_many(
    py: Python<'_>,
    #[pyo3(from_py_with = arg::simulations)] simulations: Vec<PyRef<'_, Simulation>>,
) -> PyResult<Vec<ComparisonMetrics>> {
    let runs = batch(py, &simulations, |s| {
        s.compare()
            .map(|c| (c.off.metrics, c.on.metrics, c.reduction))
    })?;
    runs.iter()
        .map(|(off, on, reduction)| {
            Ok(ComparisonMetrics {
                off: Py::new(py, metrics(py, off)?)?,
                on: Py::new(py, metrics(py, on)?)?,
                reduction: Py::new(py, RollReduction::from(reduction))?,
            })
        })
        .collect()
}

/// The linearised roll's standard deviations in a sea, gyros off and on.
#[pyclass(frozen, get_all, module = "gyrostab")]
#[derive(Clone)]
pub struct ResponseStatistics {
    /// Standard deviation of the excitation (wave slope), rad.
    pub excitation_std: f64,
    /// Roll standard deviation, rad.
    pub roll_std: f64,
    /// Roll-rate standard deviation, rad/s.
    pub roll_rate_std: f64,
    /// Each unit's precession standard deviation, rad.
    pub precession_std: Vec<f64>,
    /// Each unit's precession-rate standard deviation, rad/s.
    pub precession_rate_std: Vec<f64>,
    /// The equivalent linear roll damping used, N m s/rad.
    pub roll_damping: f64,
    /// Each unit's equivalent linear precession damping, N m s/rad.
    pub precession_damping: Vec<f64>,
}

impl From<&gyrostab::sim::frequency::ResponseStatistics> for ResponseStatistics {
    fn from(s: &gyrostab::sim::frequency::ResponseStatistics) -> Self {
        Self {
            excitation_std: s.excitation_std,
            roll_std: s.roll_std,
            roll_rate_std: s.roll_rate_std,
            precession_std: s.precession_std.clone(),
            precession_rate_std: s.precession_rate_std.clone(),
            roll_damping: s.roll_damping,
            precession_damping: s.precession_damping.clone(),
        }
    }
}

/// The frequency-domain prediction of a vessel's roll in a sea, gyros off
/// and on, with the reduction by standard deviation.
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct RollPrediction {
    /// Without gyros.
    pub off: ResponseStatistics,
    /// With gyros.
    pub on: ResponseStatistics,
    /// 1 − σ_on/σ_off.
    pub reduction: f64,
}

/// The roll of ``vessel`` with ``gyros`` in the sea of elevation spectrum
/// ``spectrum``, its slope cut off at ``cutoff`` rad/s, predicted in the
/// frequency domain (the model linearised about upright, nonlinear damping
/// by its equivalent linear value).
///
/// >>> import gyrostab as gs
/// >>> p = gs.predict_in_sea(gs.Vessel.preset("jh750_stand_in"),
/// ...     gs.DoubleGyro.preset("jh750_stand_in_pair"), gs.Spectrum.wmo_sea_state(3), cutoff=4.0)
/// >>> p.on.roll_std < p.off.roll_std
/// True
#[pyfunction]
#[pyo3(signature = (vessel, gyros, spectrum, *, cutoff))]
fn predict_in_sea(
    py: Python<'_>,
    #[pyo3(from_py_with = arg::vessel)] vessel: PyRef<'_, Vessel>,
    gyros: &Bound<'_, PyAny>,
    #[pyo3(from_py_with = arg::spectrum)] spectrum: PyRef<'_, crate::sea::Spectrum>,
    #[pyo3(from_py_with = arg::cutoff)] cutoff: f64,
) -> PyResult<RollPrediction> {
    let units = units_of(Some(gyros))?;
    let roll = vessel.inner.roll_model();
    let elevation = spectrum.inner.clone();
    let p = py
        .detach(|| {
            gyrostab::sim::frequency::predict_in_sea(&roll, &units, elevation.as_ref(), cutoff)
        })
        .map_err(to_py)?;
    Ok(RollPrediction {
        off: (&p.off).into(),
        on: (&p.on).into(),
        reduction: p.reduction(),
    })
}

/// The roll RAO |φ/α| (rad per rad of wave slope) of the linearised
/// ``vessel`` with ``gyros`` (None: without) at frequencies ``omega``
/// (rad/s).
///
/// >>> import numpy as np, gyrostab as gs
/// >>> w = np.linspace(0.5, 5.0, 10)
/// >>> boat = gs.Vessel.preset("jh750_linear_stand_in")
/// >>> on = gs.rao(boat, gs.DoubleGyro.preset("jh750_stand_in_pair"), w)
/// >>> bool((on < gs.rao(boat, None, w)).any())
/// True
#[pyfunction]
fn rao<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = arg::vessel)] vessel: PyRef<'_, Vessel>,
    gyros: Option<&Bound<'_, PyAny>>,
    #[pyo3(from_py_with = arg::omega)] omega: numpy::PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let omega = crate::sea::finite_slice("omega", &omega)?;
    let units = units_of(gyros)?;
    let roll = vessel.inner.roll_model();
    let rao = py
        .detach(|| {
            gyrostab::sim::frequency::LinearisedSystem::new(&roll, &units).map(|s| s.rao(omega))
        })
        .map_err(to_py)?;
    Ok(rao.into_pyarray(py))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Simulation>()?;
    m.add_class::<RunResult>()?;
    m.add_class::<RunMetrics>()?;
    m.add_class::<SignalStatistics>()?;
    m.add_class::<PrecessionUse>()?;
    m.add_class::<Capsize>()?;
    m.add_class::<Comparison>()?;
    m.add_class::<ComparisonMetrics>()?;
    m.add_class::<RollReduction>()?;
    m.add_class::<MonteCarloSummary>()?;
    m.add_class::<SeedOutcome>()?;
    m.add_class::<Spread>()?;
    m.add_class::<ResponseStatistics>()?;
    m.add_class::<RollPrediction>()?;
    m.add_function(wrap_pyfunction!(run_many, m)?)?;
    m.add_function(wrap_pyfunction!(compare_many, m)?)?;
    m.add_function(wrap_pyfunction!(predict_in_sea, m)?)?;
    m.add_function(wrap_pyfunction!(rao, m)?)?;
    Ok(())
}
