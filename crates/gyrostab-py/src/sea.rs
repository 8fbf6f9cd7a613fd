//! Wave spectra, their moments, wave synthesis and the sea a simulation
//! runs in (`gyrostab::sea`, `gyrostab::sim::Sea`).

use std::sync::Arc;

use gyrostab::sea::{
    FrequencyRange, IrregularWave, Jonswap, PiersonMoskowitz, RegularWave, SlopeSpectrum,
    SpectralMoments as RustMoments, Spectrum as _, TabulatedSpectrum, WmoSeaState,
};
use gyrostab::sim::{Sea as RustSea, SharedSpectrum};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;

use crate::arg;
use crate::error::{all_finite, at_most_one, bad_argument, finite, to_py};

/// A float array handed to Python.
type Array<'py> = Bound<'py, PyArray1<f64>>;

/// A float or a one-dimensional float array, for functions of frequency.
#[derive(FromPyObject)]
pub enum FloatOrArray<'py> {
    /// One value.
    Float(f64),
    /// Many values.
    Array(PyReadonlyArray1<'py, f64>),
}

/// A wave elevation spectrum S(ω), m² s/rad, over ω in rad/s.
///
/// Made by one of the static constructors: ``Spectrum.jonswap``,
/// ``Spectrum.pierson_moskowitz``, ``Spectrum.ittc_1978``,
/// ``Spectrum.wmo_sea_state``, ``Spectrum.tabulated``, ``Spectrum.from_hz``.
///
/// >>> import gyrostab as gs
/// >>> sea = gs.Spectrum.jonswap(significant_wave_height=2.5, peak_period=9.0)
/// >>> round(sea.moments().significant_wave_height, 2)
/// 2.5
#[pyclass(frozen, module = "gyrostab")]
#[derive(Clone)]
pub struct Spectrum {
    pub(crate) inner: SharedSpectrum,
    description: String,
}

impl Spectrum {
    fn new(
        inner: impl gyrostab::sea::Spectrum + Send + Sync + 'static,
        description: String,
    ) -> Self {
        Self {
            inner: Arc::new(inner),
            description,
        }
    }
}

/// The spectral moments of a spectrum over a frequency band, and the
/// periods and bandwidths they give.
#[pyclass(frozen, get_all, module = "gyrostab")]
#[derive(Clone)]
pub struct SpectralMoments {
    /// Lower end of the band, rad/s.
    pub low: f64,
    /// Upper end of the band, rad/s (inf: unbounded).
    pub high: f64,
    /// m₋₁ = ∫ ω⁻¹ S dω, m² s.
    pub m_minus1: f64,
    /// m0 = ∫ S dω, the variance, m².
    pub m0: f64,
    /// m1 = ∫ ω S dω, m²/s.
    pub m1: f64,
    /// m2 = ∫ ω² S dω, m²/s².
    pub m2: f64,
    /// m4 = ∫ ω⁴ S dω, m²/s⁴, None where it diverges.
    pub m4: Option<f64>,
    /// Hm0 = 4 √m0, m.
    pub significant_wave_height: f64,
    /// T1 = 2π m0/m1, s.
    pub mean_period: f64,
    /// Tz = 2π √(m0/m2), s.
    pub zero_crossing_period: f64,
    /// Te = 2π m₋₁/m0, s.
    pub energy_period: f64,
    /// Tc = 2π √(m2/m4), s, None without m4.
    pub crest_period: Option<f64>,
    /// Longuet-Higgins' ν = √(m0 m2/m1² − 1).
    pub spectral_bandwidth_nu: f64,
    /// Cartwright and Longuet-Higgins' ε, None without m4.
    pub spectral_bandwidth_epsilon: Option<f64>,
}

impl From<RustMoments> for SpectralMoments {
    fn from(m: RustMoments) -> Self {
        Self {
            low: m.range.low(),
            high: m.range.high(),
            m_minus1: m.m_minus1,
            m0: m.m0,
            m1: m.m1,
            m2: m.m2,
            m4: m.m4,
            significant_wave_height: m.significant_wave_height(),
            mean_period: m.mean_period(),
            zero_crossing_period: m.zero_crossing_period(),
            energy_period: m.energy_period(),
            crest_period: m.crest_period(),
            spectral_bandwidth_nu: m.spectral_bandwidth_nu(),
            spectral_bandwidth_epsilon: m.spectral_bandwidth_epsilon(),
        }
    }
}

#[pymethods]
impl SpectralMoments {
    fn __repr__(&self) -> String {
        format!(
            "SpectralMoments(m0={}, Hm0={:.4} m, T1={:.4} s, Tz={:.4} s)",
            self.m0, self.significant_wave_height, self.mean_period, self.zero_crossing_period
        )
    }
}

/// A frequency band from optional ends (0 and unbounded by default).
pub fn band(low: Option<f64>, high: Option<f64>) -> PyResult<FrequencyRange> {
    match (low, high) {
        (None, None) => Ok(FrequencyRange::all()),
        (low, high) => {
            FrequencyRange::new(low.unwrap_or(0.0), high.unwrap_or(f64::INFINITY)).map_err(to_py)
        }
    }
}

/// A one-dimensional float array argument as a slice, every element finite.
pub fn finite_slice<'a>(name: &str, array: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    let values = array
        .as_slice()
        .map_err(|_| bad_argument(name, "must be a contiguous one-dimensional float64 array"))?;
    all_finite(name, values)?;
    Ok(values)
}

#[pymethods]
impl Spectrum {
    /// JONSWAP in the DNV-RP-C205 form: significant wave height (m), peak
    /// period (s), peak enhancement γ (default 3.3; 1 is Pierson–Moskowitz).
    ///
    /// >>> import gyrostab as gs
    /// >>> s = gs.Spectrum.jonswap(significant_wave_height=0.5, peak_period=3.0)
    /// >>> s.density(2.0) > 0
    /// True
    #[staticmethod]
    #[pyo3(signature = (significant_wave_height, peak_period, peak_enhancement = 3.3))]
    fn jonswap(
        #[pyo3(from_py_with = arg::significant_wave_height)] significant_wave_height: f64,
        #[pyo3(from_py_with = arg::peak_period)] peak_period: f64,
        #[pyo3(from_py_with = arg::peak_enhancement)] peak_enhancement: f64,
    ) -> PyResult<Self> {
        let spectrum =
            Jonswap::new(significant_wave_height, peak_period, peak_enhancement).map_err(to_py)?;
        Ok(Self::new(
            spectrum,
            format!(
                "Spectrum.jonswap(significant_wave_height={significant_wave_height}, peak_period={peak_period}, peak_enhancement={peak_enhancement})"
            ),
        ))
    }

    /// Pierson–Moskowitz (Bretschneider, modified PM) from the significant
    /// wave height (m) and exactly one of the peak, mean (T1) or
    /// zero-crossing period (s).
    ///
    /// >>> import gyrostab as gs
    /// >>> s = gs.Spectrum.pierson_moskowitz(significant_wave_height=0.82, peak_period=8.8)
    /// >>> round(s.moments().significant_wave_height, 3)
    /// 0.82
    #[staticmethod]
    #[pyo3(signature = (significant_wave_height, *, peak_period = None, mean_period = None, zero_crossing_period = None))]
    fn pierson_moskowitz(
        #[pyo3(from_py_with = arg::significant_wave_height)] significant_wave_height: f64,
        #[pyo3(from_py_with = arg::peak_period)] peak_period: Option<f64>,
        #[pyo3(from_py_with = arg::mean_period)] mean_period: Option<f64>,
        #[pyo3(from_py_with = arg::zero_crossing_period)] zero_crossing_period: Option<f64>,
    ) -> PyResult<Self> {
        let names = ["peak_period", "mean_period", "zero_crossing_period"];
        at_most_one(
            &names,
            &[
                peak_period.is_some(),
                mean_period.is_some(),
                zero_crossing_period.is_some(),
            ],
        )?;
        let hs = significant_wave_height;
        let (spectrum, which, period) = match (peak_period, mean_period, zero_crossing_period) {
            (Some(tp), _, _) => (PiersonMoskowitz::from_hs_tp(hs, tp), names[0], tp),
            (_, Some(t1), _) => (PiersonMoskowitz::from_hs_t1(hs, t1), names[1], t1),
            (_, _, Some(tz)) => (PiersonMoskowitz::from_hs_tz(hs, tz), names[2], tz),
            _ => {
                return Err(pyo3::exceptions::PyTypeError::new_err(
                    "pierson_moskowitz() needs one of 'peak_period', 'mean_period' or 'zero_crossing_period'",
                ));
            }
        };
        Ok(Self::new(
            spectrum.map_err(to_py)?,
            format!("Spectrum.pierson_moskowitz(significant_wave_height={hs}, {which}={period})"),
        ))
    }

    /// The ITTC 1978 two-parameter spectrum from the significant wave height
    /// (m) and mean period T1 (s).
    #[staticmethod]
    fn ittc_1978(
        #[pyo3(from_py_with = arg::significant_wave_height)] significant_wave_height: f64,
        #[pyo3(from_py_with = arg::mean_period)] mean_period: f64,
    ) -> PyResult<Self> {
        Ok(Self::new(
            PiersonMoskowitz::ittc_1978(significant_wave_height, mean_period).map_err(to_py)?,
            format!(
                "Spectrum.ittc_1978(significant_wave_height={significant_wave_height}, mean_period={mean_period})"
            ),
        ))
    }

    /// The Bretschneider spectrum of a WMO sea state code: the seed paper's
    /// middle height and the North Atlantic's most probable peak period.
    ///
    /// >>> import gyrostab as gs
    /// >>> round(gs.Spectrum.wmo_sea_state(3).moments().significant_wave_height, 2)
    /// 0.82
    #[staticmethod]
    fn wmo_sea_state(#[pyo3(from_py_with = arg::code)] code: u8) -> PyResult<Self> {
        let state = WmoSeaState::from_code(code).map_err(to_py)?;
        Ok(Self::new(
            state.spectrum().map_err(to_py)?,
            format!("Spectrum.wmo_sea_state({code})"),
        ))
    }

    /// A tabulated spectrum: ``omega`` (rad/s, increasing) and ``density``
    /// (m² s/rad), interpolated linearly, zero outside the table.
    ///
    /// >>> import numpy as np, gyrostab as gs
    /// >>> w = np.linspace(0.2, 3.0, 50)
    /// >>> s = gs.Spectrum.tabulated(w, np.exp(-(w - 1.0) ** 2))
    /// >>> bool(s.density(1.0) > 0.99)
    /// True
    #[staticmethod]
    fn tabulated(
        #[pyo3(from_py_with = arg::omega)] omega: PyReadonlyArray1<'_, f64>,
        #[pyo3(from_py_with = arg::density)] density: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        let points = pairs("omega", &omega, "density", &density)?;
        Ok(Self::new(
            TabulatedSpectrum::new(&points).map_err(to_py)?,
            format!("Spectrum.tabulated(<{} points>)", points.len()),
        ))
    }

    /// A tabulated spectrum given per hertz, as MHKiT and most measured
    /// spectra are: ``frequency_hz`` (Hz, increasing) and ``density_hz``
    /// (m²/Hz), converted to rad/s.
    #[staticmethod]
    fn from_hz(
        #[pyo3(from_py_with = arg::frequency_hz)] frequency_hz: PyReadonlyArray1<'_, f64>,
        #[pyo3(from_py_with = arg::density_hz)] density_hz: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Self> {
        let points = pairs("frequency_hz", &frequency_hz, "density_hz", &density_hz)?;
        Ok(Self::new(
            TabulatedSpectrum::from_hz(&points).map_err(to_py)?,
            format!("Spectrum.from_hz(<{} points>)", points.len()),
        ))
    }

    /// S(ω), m² s/rad, at one frequency or an array of them (rad/s).
    fn density<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = arg::omega)] omega: FloatOrArray<'py>,
    ) -> PyResult<Py<PyAny>> {
        Ok(match omega {
            FloatOrArray::Float(w) => self.inner.density(w).into_pyobject(py)?.into_any().unbind(),
            FloatOrArray::Array(w) => {
                let w = w
                    .as_slice()
                    .map_err(|_| bad_argument("omega", "must be a contiguous float64 array"))?;
                let values: Vec<f64> = w.iter().map(|&w| self.inner.density(w)).collect();
                values.into_pyarray(py).into_any().unbind()
            }
        })
    }

    /// The spectral moment of ``order`` (-1, 0, 1, 2, 4, …) over the band
    /// [low, high] rad/s (default: all frequencies).
    #[pyo3(signature = (order, *, low = None, high = None))]
    fn moment(
        &self,
        py: Python<'_>,
        #[pyo3(from_py_with = arg::order)] order: i32,
        #[pyo3(from_py_with = arg::low)] low: Option<f64>,
        #[pyo3(from_py_with = arg::high)] high: Option<f64>,
    ) -> PyResult<f64> {
        let range = band(low, high)?;
        let inner = self.inner.clone();
        py.detach(move || inner.moment(order, range)).map_err(to_py)
    }

    /// The moments m₋₁ … m4 over [low, high] rad/s (default: all
    /// frequencies) and the periods they give.
    #[pyo3(signature = (*, low = None, high = None))]
    fn moments(
        &self,
        py: Python<'_>,
        #[pyo3(from_py_with = arg::low)] low: Option<f64>,
        #[pyo3(from_py_with = arg::high)] high: Option<f64>,
    ) -> PyResult<SpectralMoments> {
        let range = band(low, high)?;
        let inner = self.inner.clone();
        py.detach(move || RustMoments::over(inner.as_ref(), range))
            .map(SpectralMoments::from)
            .map_err(to_py)
    }

    /// The root-mean-square wave slope (rad) of the deep-water slope
    /// spectrum ω⁴/g² S(ω) cut off at ``cutoff`` rad/s (its variance grows
    /// without bound with the cut-off: it is always explicit).
    fn rms_slope(
        &self,
        py: Python<'_>,
        #[pyo3(from_py_with = arg::cutoff)] cutoff: f64,
    ) -> PyResult<f64> {
        let inner = self.inner.clone();
        py.detach(move || SlopeSpectrum::new(inner, cutoff)?.rms_slope())
            .map_err(to_py)
    }

    fn __repr__(&self) -> String {
        self.description.clone()
    }
}

fn pairs(
    x_name: &str,
    x: &PyReadonlyArray1<'_, f64>,
    y_name: &str,
    y: &PyReadonlyArray1<'_, f64>,
) -> PyResult<Vec<(f64, f64)>> {
    let (x, y) = (finite_slice(x_name, x)?, finite_slice(y_name, y)?);
    if x.len() != y.len() {
        return Err(bad_argument(
            y_name,
            format!(
                "has {} elements, '{x_name}' has {}: they must match",
                y.len(),
                x.len()
            ),
        ));
    }
    Ok(x.iter().copied().zip(y.iter().copied()).collect())
}

/// A synthesised irregular wave record on a uniform time grid: time (s),
/// elevation ζ (m) and beam-sea wave slope α (rad), as numpy arrays.
///
/// The record is the seeded sum of ``components`` linear waves of the
/// spectrum below ``cutoff`` rad/s (deterministic amplitudes, random
/// phases), tabulated every ``time_step`` s by one inverse FFT — the very
/// record a simulation with RK4 at twice that step reads.
///
/// >>> import gyrostab as gs
/// >>> t, eta, slope = gs.synthesize_wave(gs.Spectrum.wmo_sea_state(3), seed=1,
/// ...     duration=100.0, components=256, cutoff=8.0, time_step=0.05)
/// >>> len(t) == len(eta) == len(slope)
/// True
#[pyfunction]
#[pyo3(signature = (spectrum, *, seed, duration, components, cutoff, time_step))]
fn synthesize_wave<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = arg::spectrum)] spectrum: PyRef<'_, Spectrum>,
    #[pyo3(from_py_with = arg::seed)] seed: u64,
    #[pyo3(from_py_with = arg::duration)] duration: f64,
    #[pyo3(from_py_with = arg::components)] components: usize,
    #[pyo3(from_py_with = arg::cutoff)] cutoff: f64,
    #[pyo3(from_py_with = arg::time_step)] time_step: f64,
) -> PyResult<(Array<'py>, Array<'py>, Array<'py>)> {
    let inner = spectrum.inner.clone();
    let (time, elevation, slope) = py
        .detach(move || {
            let sampled = IrregularWave::builder(inner.as_ref())
                .seed(seed)
                .duration(duration)
                .components(components)
                .cutoff(cutoff)
                .build_sampled(time_step)?;
            let step = sampled.time_step();
            let time: Vec<f64> = (0..sampled.len()).map(|i| i as f64 * step).collect();
            Ok::<_, gyrostab::sea::SeaError>((
                time,
                sampled.elevation_samples().to_vec(),
                sampled.slope_samples().to_vec(),
            ))
        })
        .map_err(to_py)?;
    Ok((
        time.into_pyarray(py),
        elevation.into_pyarray(py),
        slope.into_pyarray(py),
    ))
}

/// The excitation of a simulation: calm water, a regular wave or an
/// irregular sea of a spectrum.
///
/// >>> import gyrostab as gs
/// >>> sea = gs.Sea.irregular(gs.Spectrum.wmo_sea_state(3), seed=1, components=256, cutoff=8.0)
/// >>> sea.seed
/// 1
#[pyclass(frozen, module = "gyrostab")]
#[derive(Clone)]
pub struct Sea {
    pub(crate) inner: RustSea,
    description: String,
}

#[pymethods]
impl Sea {
    /// Calm water: a free decay from an initial heel.
    #[staticmethod]
    fn calm() -> Self {
        Self {
            inner: RustSea::Calm,
            description: "Sea.calm()".into(),
        }
    }

    /// A regular beam-sea wave of ``amplitude`` (m) or ``slope_amplitude``
    /// (rad) — exactly one — and ``period`` (s), deep water.
    #[staticmethod]
    #[pyo3(signature = (*, period, amplitude = None, slope_amplitude = None))]
    fn regular(
        #[pyo3(from_py_with = arg::period)] period: f64,
        #[pyo3(from_py_with = arg::amplitude)] amplitude: Option<f64>,
        #[pyo3(from_py_with = arg::slope_amplitude)] slope_amplitude: Option<f64>,
    ) -> PyResult<Self> {
        at_most_one(
            &["amplitude", "slope_amplitude"],
            &[amplitude.is_some(), slope_amplitude.is_some()],
        )?;
        let (wave, description) = match (amplitude, slope_amplitude) {
            (Some(a), _) => (
                RegularWave::new(a, period),
                format!("Sea.regular(period={period}, amplitude={a})"),
            ),
            (_, Some(s)) => (
                RegularWave::from_slope_amplitude(s, period),
                format!("Sea.regular(period={period}, slope_amplitude={s})"),
            ),
            _ => {
                return Err(pyo3::exceptions::PyTypeError::new_err(
                    "regular() needs 'amplitude' or 'slope_amplitude'",
                ));
            }
        };
        Ok(Self {
            inner: RustSea::Regular(wave.map_err(to_py)?),
            description,
        })
    }

    /// An irregular sea of ``spectrum``: ``components`` waves below
    /// ``cutoff`` rad/s with phases drawn from ``seed`` (the same seed gives
    /// the same sea, bit for bit). Checked when a ``Simulation`` is built.
    #[staticmethod]
    #[pyo3(signature = (spectrum, *, seed, components, cutoff))]
    fn irregular(
        #[pyo3(from_py_with = arg::spectrum)] spectrum: PyRef<'_, Spectrum>,
        #[pyo3(from_py_with = arg::seed)] seed: u64,
        #[pyo3(from_py_with = arg::components)] components: usize,
        #[pyo3(from_py_with = arg::cutoff)] cutoff: f64,
    ) -> PyResult<Self> {
        finite("cutoff", cutoff)?;
        Ok(Self {
            inner: RustSea::Irregular(gyrostab::sim::IrregularSea {
                spectrum: spectrum.inner.clone(),
                seed,
                components,
                cutoff,
            }),
            description: format!(
                "Sea.irregular({}, seed={seed}, components={components}, cutoff={cutoff})",
                spectrum.description
            ),
        })
    }

    /// The same sea with another seed (an irregular sea only).
    fn with_seed(&self, #[pyo3(from_py_with = arg::seed)] seed: u64) -> PyResult<Self> {
        Ok(Self {
            inner: self.inner.with_seed(seed).map_err(to_py)?,
            description: format!("{}.with_seed({seed})", self.description),
        })
    }

    /// The seed of an irregular sea, None for the others.
    #[getter]
    fn seed(&self) -> Option<u64> {
        match &self.inner {
            RustSea::Irregular(sea) => Some(sea.seed),
            _ => None,
        }
    }

    fn __repr__(&self) -> String {
        self.description.clone()
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Spectrum>()?;
    m.add_class::<SpectralMoments>()?;
    m.add_class::<Sea>()?;
    m.add_function(wrap_pyfunction!(synthesize_wave, m)?)?;
    Ok(())
}
