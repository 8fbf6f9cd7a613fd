//! Gyro units and counter-rotating pairs (`gyrostab::gyro`), passive
//! (damper, spring, pendulum, end stops).

use gyrostab::gyro::{self, DoubleGyro as RustPair, GyroUnit as RustUnit, Mounting, SpinSense};
use pyo3::prelude::*;

use crate::arg;
use crate::error::{at_most_one, bad_argument, to_py};

/// One gyroscopic stabiliser unit: a spinning rotor in a gimbal that
/// precesses against a damper.
///
/// The spin: ``angular_momentum`` h0 (N m s), or ``spin_inertia`` (kg m²)
/// with ``spin_rate`` (rad/s). Required too: ``gimbal_inertia`` J about
/// the precession axis (kg m²). Optional, with the Rust defaults:
/// ``damping`` C (N m s/rad, 0), ``quadratic_damping`` C2 of C2|β'|β'
/// (N m s²/rad², 0), ``spring`` K (N m/rad, 0), ``pendulum_moment`` Hc
/// (N m, 0), ``max_precession`` end stops at ±β_max (rad; none),
/// ``mounting`` (``"single_gimbal"`` or ``"turntable"``) and
/// ``spin_sense`` (``"positive"`` or ``"negative"``).
///
/// >>> import math, gyrostab as gs
/// >>> unit = gs.GyroUnit(spin_inertia=0.9, spin_rate=6000 * math.pi / 30,
/// ...     gimbal_inertia=0.6, damping=62.0, max_precession=math.radians(70))
/// >>> round(unit.angular_momentum, 2)
/// 565.49
#[pyclass(frozen, module = "gyrostab")]
#[derive(Clone)]
pub struct GyroUnit {
    pub(crate) inner: RustUnit,
}

/// A built-in value by name.
type Preset<T> = (&'static str, fn() -> T);

const UNIT_PRESETS: [Preset<RustUnit>; 3] = [
    ("jh750_stand_in_unit", gyro::presets::jh750_stand_in_unit),
    (
        "townsend_shenoi_flywheel",
        gyro::presets::townsend_shenoi_flywheel,
    ),
    ("seebar_flywheel", gyro::presets::seebar_flywheel),
];

fn names<T>(presets: &[(&str, T)]) -> String {
    presets
        .iter()
        .map(|(n, _)| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ")
}

#[pymethods]
impl GyroUnit {
    #[new]
    #[pyo3(signature = (
        *, gimbal_inertia, angular_momentum = None, spin_inertia = None, spin_rate = None,
        damping = 0.0, quadratic_damping = 0.0, spring = 0.0, pendulum_moment = 0.0,
        max_precession = None, mounting = "single_gimbal", spin_sense = "positive"
    ))]
    #[allow(clippy::too_many_arguments)]
    fn py_new(
        #[pyo3(from_py_with = arg::gimbal_inertia)] gimbal_inertia: f64,
        #[pyo3(from_py_with = arg::angular_momentum)] angular_momentum: Option<f64>,
        #[pyo3(from_py_with = arg::spin_inertia)] spin_inertia: Option<f64>,
        #[pyo3(from_py_with = arg::spin_rate)] spin_rate: Option<f64>,
        #[pyo3(from_py_with = arg::damping)] damping: f64,
        #[pyo3(from_py_with = arg::quadratic_damping)] quadratic_damping: f64,
        #[pyo3(from_py_with = arg::spring)] spring: f64,
        #[pyo3(from_py_with = arg::pendulum_moment)] pendulum_moment: f64,
        #[pyo3(from_py_with = arg::max_precession)] max_precession: Option<f64>,
        #[pyo3(from_py_with = arg::mounting)] mounting: &'static str,
        #[pyo3(from_py_with = arg::spin_sense)] spin_sense: &'static str,
    ) -> PyResult<Self> {
        at_most_one(
            &["angular_momentum", "spin_inertia"],
            &[angular_momentum.is_some(), spin_inertia.is_some()],
        )?;
        let mut b = RustUnit::builder()
            .gimbal_inertia(gimbal_inertia)
            .damping(damping)
            .quadratic_damping(quadratic_damping)
            .spring(spring)
            .pendulum_moment(pendulum_moment)
            .mounting(match mounting {
                "single_gimbal" => Mounting::SingleGimbal,
                "turntable" => Mounting::Turntable,
                other => {
                    return Err(bad_argument(
                        "mounting",
                        format!("must be 'single_gimbal' or 'turntable', got {other:?}"),
                    ));
                }
            })
            .spin_sense(match spin_sense {
                "positive" => SpinSense::Positive,
                "negative" => SpinSense::Negative,
                other => {
                    return Err(bad_argument(
                        "spin_sense",
                        format!("must be 'positive' or 'negative', got {other:?}"),
                    ));
                }
            });
        match (angular_momentum, spin_inertia, spin_rate) {
            (Some(h0), None, None) => b = b.angular_momentum(h0),
            (None, Some(inertia), Some(rate)) => b = b.spin_inertia(inertia, rate),
            (Some(_), None, Some(_)) => {
                return Err(bad_argument(
                    "spin_rate",
                    "goes with 'spin_inertia', not with 'angular_momentum'",
                ));
            }
            (None, Some(_), None) => {
                return Err(bad_argument("spin_rate", "is needed with 'spin_inertia'"));
            }
            _ => {}
        }
        if let Some(beta_max) = max_precession {
            b = b.max_precession(beta_max);
        }
        Ok(Self {
            inner: b.build().map_err(to_py)?,
        })
    }

    /// A built-in unit by name: ``"jh750_stand_in_unit"``,
    /// ``"townsend_shenoi_flywheel"``, ``"seebar_flywheel"``.
    #[staticmethod]
    fn preset(#[pyo3(from_py_with = arg::name)] name: String) -> PyResult<Self> {
        let (_, make) = UNIT_PRESETS
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| {
                bad_argument(
                    "name",
                    format!(
                        "no gyro unit preset '{name}' (the presets: {})",
                        names(&UNIT_PRESETS)
                    ),
                )
            })?;
        Ok(Self { inner: make() })
    }

    /// The names ``GyroUnit.preset`` takes.
    #[staticmethod]
    fn presets() -> Vec<&'static str> {
        UNIT_PRESETS.iter().map(|(n, _)| *n).collect()
    }

    /// The same unit with another linear damping C, N m s/rad.
    fn with_damping(&self, #[pyo3(from_py_with = arg::damping)] damping: f64) -> PyResult<Self> {
        Ok(Self {
            inner: self.inner.with_damping(damping).map_err(to_py)?,
        })
    }

    /// The counter-rotating twin (spin sense reversed).
    fn counter_rotating(&self) -> Self {
        Self {
            inner: self.inner.counter_rotating(),
        }
    }

    /// Spin angular momentum h0 (signed by the spin sense), N m s.
    #[getter]
    fn angular_momentum(&self) -> f64 {
        self.inner.angular_momentum()
    }
    /// Gimbal inertia J, kg m².
    #[getter]
    fn gimbal_inertia(&self) -> f64 {
        self.inner.gimbal_inertia()
    }
    /// Linear precession damping C, N m s/rad.
    #[getter]
    fn damping(&self) -> f64 {
        self.inner.damping()
    }
    /// Quadratic precession damping C2, N m s²/rad².
    #[getter]
    fn quadratic_damping(&self) -> f64 {
        self.inner.quadratic_damping()
    }
    /// Centring spring K, N m/rad.
    #[getter]
    fn spring(&self) -> f64 {
        self.inner.spring()
    }
    /// Pendulum moment Hc, N m.
    #[getter]
    fn pendulum_moment(&self) -> f64 {
        self.inner.pendulum_moment()
    }
    /// End-stop angle β_max, rad (None: an unlimited gimbal).
    #[getter]
    fn max_precession(&self) -> Option<f64> {
        self.inner.end_stops().map(|s| s.max_angle())
    }
    /// ``"single_gimbal"`` or ``"turntable"``.
    #[getter]
    fn mounting(&self) -> &'static str {
        match self.inner.mounting() {
            Mounting::SingleGimbal => "single_gimbal",
            Mounting::Turntable => "turntable",
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "GyroUnit(angular_momentum={}, gimbal_inertia={}, damping={}, max_precession={:?})",
            self.inner.angular_momentum(),
            self.inner.gimbal_inertia(),
            self.inner.damping(),
            self.inner.end_stops().map(|s| s.max_angle())
        )
    }
}

/// Two units spinning and precessing in opposite senses: their roll
/// torques add, their pitch (or yaw) torques cancel.
///
/// >>> import gyrostab as gs
/// >>> pair = gs.DoubleGyro.preset("jh750_stand_in_pair")
/// >>> [round(u.angular_momentum, 2) for u in pair.units]
/// [565.49, -565.49]
#[pyclass(frozen, module = "gyrostab")]
#[derive(Clone)]
pub struct DoubleGyro {
    pub(crate) inner: RustPair,
}

const PAIR_PRESETS: [Preset<RustPair>; 1] =
    [("jh750_stand_in_pair", gyro::presets::jh750_stand_in_pair)];

#[pymethods]
impl DoubleGyro {
    /// The pair of ``unit`` and its counter-rotating twin.
    #[new]
    fn py_new(#[pyo3(from_py_with = arg::unit)] unit: PyRef<'_, GyroUnit>) -> Self {
        Self {
            inner: RustPair::new(unit.inner),
        }
    }

    /// A built-in pair by name: ``"jh750_stand_in_pair"``.
    #[staticmethod]
    fn preset(#[pyo3(from_py_with = arg::name)] name: String) -> PyResult<Self> {
        let (_, make) = PAIR_PRESETS
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| {
                bad_argument(
                    "name",
                    format!(
                        "no double gyro preset '{name}' (the presets: {})",
                        names(&PAIR_PRESETS)
                    ),
                )
            })?;
        Ok(Self { inner: make() })
    }

    /// The names ``DoubleGyro.preset`` takes.
    #[staticmethod]
    fn presets() -> Vec<&'static str> {
        PAIR_PRESETS.iter().map(|(n, _)| *n).collect()
    }

    /// The two units.
    #[getter]
    fn units(&self) -> (GyroUnit, GyroUnit) {
        let [a, b] = *self.inner.units();
        (GyroUnit { inner: a }, GyroUnit { inner: b })
    }

    fn __repr__(&self) -> String {
        format!("DoubleGyro({})", self.units().0.__repr__())
    }
}

/// The gyros of a simulation: a unit, a pair, or a list of units and pairs.
pub fn units_of(gyros: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<RustUnit>> {
    let Some(gyros) = gyros else {
        return Ok(Vec::new());
    };
    if gyros.is_none() {
        return Ok(Vec::new());
    }
    let mut units = Vec::new();
    let mut push = |item: &Bound<'_, PyAny>, index: Option<usize>| -> PyResult<()> {
        if let Ok(unit) = item.cast::<GyroUnit>() {
            units.push(unit.get().inner);
        } else if let Ok(pair) = item.cast::<DoubleGyro>() {
            units.extend(pair.get().inner.units().iter().copied());
        } else {
            let place = index.map_or(String::new(), |i| format!(" element {i}"));
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "argument 'gyros':{place} must be a GyroUnit or a DoubleGyro, not {}",
                item.get_type().name()?
            )));
        }
        Ok(())
    };
    if gyros.is_instance_of::<pyo3::types::PyList>()
        || gyros.is_instance_of::<pyo3::types::PyTuple>()
    {
        for (i, item) in gyros.try_iter()?.enumerate() {
            push(&item?, Some(i))?;
        }
    } else {
        push(gyros, None)?;
    }
    Ok(units)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<GyroUnit>()?;
    m.add_class::<DoubleGyro>()?;
    Ok(())
}
