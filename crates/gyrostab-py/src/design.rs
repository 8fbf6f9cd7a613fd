//! The stabiliser design problem (`gyrostab::design`): a problem over the
//! stand-in's design space in a vessel's seas, the assessment of a design
//! and the sizing of the lightest rotor pair for a roll reduction.

use gyrostab::design::{
    Assessment as RustAssessment, DesignSea, Fidelity, PrecessionLimit, SizingSettings,
    StabiliserProblem, presets, size,
};
use pyo3::prelude::*;

use crate::arg;
use crate::error::{bad_argument, to_py};
use crate::sea::Spectrum;
use crate::vessel::Vessel;

/// One design's figures: its variables, rotor, mass, reduction and
/// constraints.
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct Assessment {
    /// Rotor dimensions D1, D2, D3, H1, H2, H3, m.
    pub dimensions: [f64; 6],
    /// Spin rate Ω, rad/s.
    pub spin_rate: f64,
    /// Precession damping C of each unit, N m s/rad.
    pub damping: f64,
    /// "time_domain" or "frequency_domain".
    pub fidelity: &'static str,
    /// Number of units.
    pub units: usize,
    /// One rotor's mass, kg.
    pub rotor_mass: f64,
    /// One rotor's angular momentum, N m s.
    pub angular_momentum: f64,
    /// All rotors' mass, kg.
    pub total_mass: f64,
    /// All rotors' angular momentum, N m s.
    pub total_angular_momentum: f64,
    /// Weighted roll reduction by standard deviation over the seas.
    pub reduction: f64,
    /// Each sea's name and reduction.
    pub sea_reductions: Vec<(String, f64)>,
    /// The three objectives (minimised).
    pub objectives: [f64; 3],
    /// Each constraint's name and value (≤ 0 met).
    pub constraints: Vec<(&'static str, f64)>,
    /// Whether every constraint is met.
    pub feasible: bool,
}

impl From<&RustAssessment> for Assessment {
    fn from(a: &RustAssessment) -> Self {
        let d = a.design.dimensions;
        Self {
            dimensions: [d.d1, d.d2, d.d3, d.h1, d.h2, d.h3],
            spin_rate: a.design.spin_rate,
            damping: a.design.damping,
            fidelity: fidelity_name(a.fidelity),
            units: a.units,
            rotor_mass: a.rotor.mass,
            angular_momentum: a.rotor.angular_momentum,
            total_mass: a.total_mass,
            total_angular_momentum: a.total_angular_momentum,
            reduction: a.reduction,
            sea_reductions: a
                .seas
                .iter()
                .map(|s| (s.name.clone(), s.reduction))
                .collect(),
            objectives: a.objectives,
            constraints: a.constraints.iter().map(|c| (c.name, c.value)).collect(),
            feasible: a.feasible(),
        }
    }
}

#[pymethods]
impl Assessment {
    fn __repr__(&self) -> String {
        format!(
            "Assessment(total_mass={:.2} kg, reduction={:.4}, spin_rate={:.1} rad/s, damping={:.1}, feasible={})",
            self.total_mass,
            self.reduction,
            self.spin_rate,
            self.damping,
            if self.feasible { "True" } else { "False" }
        )
    }
}

fn fidelity_name(fidelity: Fidelity) -> &'static str {
    match fidelity {
        Fidelity::TimeDomain => "time_domain",
        Fidelity::FrequencyDomain => "frequency_domain",
    }
}

/// The stabiliser design problem for ``vessel``: the stand-in's design
/// space and reference design (rotor geometry, speed and damping of a
/// counter-rotating pair, frame inertia 0.124 kg m²), in ``seas`` — a list
/// of ``(name, Spectrum)`` pairs, or None for the seed paper's Table 1 seas
/// — at ``fidelity`` ``"time_domain"`` (the default, RK4 runs) or
/// ``"frequency_domain"`` (the linearised screening), with the precession
/// allowed on its stops for ``max_time_on_stops`` of the time (None: the
/// Rust default).
///
/// >>> import gyrostab as gs
/// >>> problem = gs.DesignProblem(gs.Vessel.preset("jh750_linear_stand_in"),
/// ...     fidelity="frequency_domain", max_time_on_stops=0.02)
/// >>> problem.assess_reference().reduction > 0.5
/// True
#[pyclass(frozen, module = "gyrostab")]
pub struct DesignProblem {
    inner: StabiliserProblem,
}

#[pymethods]
impl DesignProblem {
    #[new]
    #[pyo3(signature = (vessel, *, seas = None, fidelity = "time_domain", max_time_on_stops = None))]
    fn py_new(
        py: Python<'_>,
        #[pyo3(from_py_with = arg::vessel)] vessel: PyRef<'_, Vessel>,
        #[pyo3(from_py_with = arg::seas)] seas: Option<Vec<(String, PyRef<'_, Spectrum>)>>,
        #[pyo3(from_py_with = arg::fidelity)] fidelity: &'static str,
        #[pyo3(from_py_with = arg::max_time_on_stops)] max_time_on_stops: Option<f64>,
    ) -> PyResult<Self> {
        let fidelity = match fidelity {
            "time_domain" => Fidelity::TimeDomain,
            "frequency_domain" => Fidelity::FrequencyDomain,
            other => {
                return Err(bad_argument(
                    "fidelity",
                    format!("must be 'time_domain' or 'frequency_domain', got {other:?}"),
                ));
            }
        };
        let seas: Vec<DesignSea> = match seas {
            Some(seas) => seas
                .into_iter()
                .map(|(name, spectrum)| DesignSea::shared(name, spectrum.inner.clone()))
                .collect(),
            None => presets::table1_seas().map_err(to_py)?,
        };
        let mut builder = StabiliserProblem::builder()
            .vessel(&vessel.inner)
            .frame_inertia(presets::JH750_FRAME_INERTIA)
            .seas(seas)
            .reference(presets::jh750_reference_design())
            .space(presets::jh750_full_space().build().map_err(to_py)?)
            .fidelity(fidelity);
        if let Some(fraction) = max_time_on_stops {
            builder =
                builder.precession_limit(PrecessionLimit::time_on_stops(fraction).map_err(to_py)?);
        }
        Ok(Self {
            inner: py.detach(move || builder.build()).map_err(to_py)?,
        })
    }

    /// The reference design (the stand-in's pair) assessed.
    fn assess_reference(&self, py: Python<'_>) -> PyResult<Assessment> {
        let a = py
            .detach(|| self.inner.assess(self.inner.reference()))
            .map_err(to_py)?;
        Ok(Assessment::from(&a))
    }

    /// The lightest design whose weighted roll reduction reaches ``target``
    /// (0 to 1), every constraint met, searched at the problem's fidelity
    /// by a BFO run of ``evaluations`` (``population`` bacteria, ``seed``)
    /// and verified in the time domain.
    #[pyo3(signature = (target, *, evaluations = None, population = None, seed = None))]
    fn size(
        &self,
        py: Python<'_>,
        #[pyo3(from_py_with = arg::target)] target: f64,
        #[pyo3(from_py_with = arg::evaluations)] evaluations: Option<usize>,
        #[pyo3(from_py_with = arg::population)] population: Option<usize>,
        #[pyo3(from_py_with = arg::seed)] seed: Option<u64>,
    ) -> PyResult<Sizing> {
        let defaults = SizingSettings::default();
        let settings = SizingSettings {
            evaluations: evaluations.unwrap_or(defaults.evaluations),
            population: population.unwrap_or(defaults.population),
            seed: seed.unwrap_or(defaults.seed),
        };
        let sizing = py
            .detach(|| size(&self.inner, target, settings))
            .map_err(to_py)?;
        Ok(Sizing {
            target: sizing.target,
            screened_target: sizing.screened_target,
            rounds: sizing.rounds,
            angular_momentum_per_displacement: sizing.angular_momentum_per_displacement(),
            rule_of_thumb: sizing.rule_of_thumb,
            verified_feasible: sizing.verified_feasible(),
            evaluations: sizing.evaluations,
            design: Py::new(py, Assessment::from(&sizing.design))?,
            verified: Py::new(py, Assessment::from(&sizing.verified))?,
        })
    }

    /// The names of the design seas.
    #[getter]
    fn sea_names(&self) -> Vec<String> {
        self.inner
            .sea_names()
            .into_iter()
            .map(str::to_owned)
            .collect()
    }
}

/// The outcome of sizing: the lightest design found and its time-domain
/// check.
#[pyclass(frozen, get_all, module = "gyrostab")]
pub struct Sizing {
    /// The roll reduction asked for.
    pub target: f64,
    /// The target of the last search (raised by any shortfall found in the
    /// time domain).
    pub screened_target: f64,
    /// Searches made.
    pub rounds: usize,
    /// The design found, at the problem's fidelity.
    pub design: Py<Assessment>,
    /// The same design assessed in the time domain.
    pub verified: Py<Assessment>,
    /// Angular momentum per kg of displacement, N m s/kg.
    pub angular_momentum_per_displacement: f64,
    /// The rule of thumb's range of the total angular momentum for this
    /// displacement (0.3–0.45 N m s per kg), N m s.
    pub rule_of_thumb: [f64; 2],
    /// Whether the time-domain check met every constraint and the target.
    pub verified_feasible: bool,
    /// Evaluations made.
    pub evaluations: usize,
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<DesignProblem>()?;
    m.add_class::<Assessment>()?;
    m.add_class::<Sizing>()?;
    Ok(())
}
