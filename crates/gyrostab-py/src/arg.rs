//! Argument conversion that names the argument in the exception's message.
//!
//! PyO3 names the argument of a failed conversion only in an exception
//! note ("while processing 'x'"), which Python 3.9 and 3.10 neither have
//! nor print. Every argument that can fail conversion is therefore taken
//! with `#[pyo3(from_py_with = arg::NAME)]`, whose extractor puts
//! "argument 'NAME': " in front of the message itself, keeping the
//! exception's type (TypeError, OverflowError, ValueError), so that every
//! Python shows which argument was wrong.

use pyo3::exceptions::{PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;

/// Converts the argument `name`; a failure's message starts with
/// "argument 'name': " and the original exception is its cause.
pub fn extract<'a, 'py, T>(value: &'a Bound<'py, PyAny>, name: &str) -> PyResult<T>
where
    T: FromPyObject<'a, 'py>,
    T::Error: Into<PyErr>,
{
    value
        .extract::<T>()
        .map_err(|error| named(value.py(), name, error.into()))
}

/// The same error with the argument's name in its message.
fn named(py: Python<'_>, name: &str, error: PyErr) -> PyErr {
    let message = format!("argument '{name}': {}", error.value(py));
    // The conversions raise these three; any other kind keeps its own
    // message (its constructor may need more than a string) and gains
    // the name as a TypeError whose cause it is.
    let renamed = if error.is_instance_of::<PyOverflowError>(py) {
        PyOverflowError::new_err(message)
    } else if error.is_instance_of::<PyValueError>(py) {
        PyValueError::new_err(message)
    } else {
        PyTypeError::new_err(message)
    };
    renamed.set_cause(py, Some(error));
    renamed
}

/// A string argument that must be one of `choices`, as the matching
/// `&'static str` (so that a literal can be its default).
pub fn choice(
    value: &Bound<'_, PyAny>,
    name: &str,
    choices: &[&'static str],
) -> PyResult<&'static str> {
    let text: String = extract(value, name)?;
    choices.iter().copied().find(|c| *c == text).ok_or_else(|| {
        let listed: Vec<String> = choices.iter().map(|c| format!("'{c}'")).collect();
        PyValueError::new_err(format!(
            "argument '{name}': must be {}, got {text:?}",
            listed.join(" or ")
        ))
    })
}

/// One extractor per argument name, each [`extract`] with its name.
macro_rules! named_arguments {
    ($($name:ident)*) => {$(
        #[doc = concat!("The argument `", stringify!($name), "`, converted by [`extract`].")]
        pub fn $name<'a, 'py, T>(value: &'a Bound<'py, PyAny>) -> PyResult<T>
        where
            T: FromPyObject<'a, 'py>,
            T::Error: Into<PyErr>,
        {
            extract(value, stringify!($name))
        }
    )*};
}

/// One extractor per string argument with fixed choices, each [`choice`].
macro_rules! choice_arguments {
    ($($name:ident: [$($choice:literal),+])*) => {$(
        #[doc = concat!("The argument `", stringify!($name), "`, one of ", $("`", $choice, "` ",)+ "(by [`choice`]).")]
        pub fn $name(value: &Bound<'_, PyAny>) -> PyResult<&'static str> {
            choice(value, stringify!($name), &[$($choice),+])
        }
    )*};
}

named_arguments! {
    across_beam added_inertia added_inertia_fraction allow_unstable along_length amplitude
    angular_momentum archive_capacity atol beam capsize_angle code components constraints
    cubic_damping cutoff damping damping_ratio density density_hz depth displacement_mass
    draft draught duration evaluations faces frequency_hz gimbal_inertia gravity gyros_on
    gz_polynomial heel high hull initial_roll initial_roll_rate length linear_damping
    longitudinal_centre_of_gravity low lower mass max_evaluations max_precession
    max_time_on_stops mean_period metacentric_height metacentric_radius name
    natural_roll_period objectives omega order output_interval path peak_enhancement
    peak_period pendulum_moment period points population quadratic_damping reference
    roll_inertia roll_radius_of_gyration rtol sea seas seed seeds significant_wave_height
    simulations slope_amplitude spectrum spin_inertia spin_rate spring stations step target
    time_step unit up_depth upper variables vertical_centre_of_gravity vertices vessel
    water_density waterline_length waterlines wave_slope_coefficient x zero_crossing_period
}

choice_arguments! {
    method: ["rk4", "dormand_prince"]
    fidelity: ["time_domain", "frequency_domain"]
    mounting: ["single_gimbal", "turntable"]
    spin_sense: ["positive", "negative"]
}
