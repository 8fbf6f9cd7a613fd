//! The operability layer's error type.

use thiserror::Error;

/// Where in a data file a value was found: the file's name, its 1-based
/// line and the column's name (or number).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The file (or source) name.
    pub source: String,
    /// 1-based line.
    pub line: usize,
    /// The column: its header or its 1-based number.
    pub column: String,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}, column `{}`", self.source, self.line, self.column)
    }
}

/// Everything that can go wrong when an operability analysis is set up or
/// run.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum OperabilityError {
    /// A setting outside its allowed range.
    #[error("`{name}` = {value}: must be {expected}")]
    InvalidSetting {
        /// Which setting.
        name: String,
        /// The value given.
        value: f64,
        /// What it must satisfy.
        expected: &'static str,
    },
    /// A required part was not given.
    #[error("the operability analysis needs `{0}`; set it on the builder")]
    Missing(&'static str),
    /// A list that must not be empty is.
    #[error("`{0}` is empty: give at least one entry")]
    Empty(&'static str),
    /// A bad value in a data file, with where it is.
    #[error("{location}: {message}")]
    Data {
        /// Where.
        location: Location,
        /// What is wrong.
        message: String,
    },
    /// A file that does not parse, with where.
    #[error("{source_name}:{line}: {message}")]
    Parse {
        /// The file.
        source_name: String,
        /// 1-based line (0 when unknown).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A scatter diagram whose occurrences do not add up to the total it
    /// declares.
    #[error(
        "{source_name}: the occurrences add up to {sum}, not to the declared total {declared}; correct the table or its `# total:` line"
    )]
    DoesNotAddUp {
        /// The file.
        source_name: String,
        /// Their sum.
        sum: f64,
        /// The declared total.
        declared: f64,
    },
    /// A criterion's limit without a unit, or with one its quantity does
    /// not take.
    #[error(
        "criterion `{criterion}`: the {quantity} limit needs a unit ({accepted}){}",
        match found { Some(unit) => format!(", not `{unit}`"), None => String::from(", and none was given") }
    )]
    MissingUnit {
        /// The criterion's name.
        criterion: String,
        /// Its quantity.
        quantity: &'static str,
        /// The unit given, if any.
        found: Option<String>,
        /// The units accepted.
        accepted: String,
    },
    /// The frequency domain here needs a linear damping law.
    #[error(
        "the operability's frequency domain scales each cell's response with Hs, which needs linear damping: {0} is nonlinear"
    )]
    NonlinearDamping(&'static str),
    /// A climate cell whose sea the spectrum family refuses.
    #[error("the climate's cell Hs {hs} m, {kind} {period} s: {reason}")]
    Cell {
        /// Its height, m.
        hs: f64,
        /// Its period, s.
        period: f64,
        /// The period's symbol.
        kind: &'static str,
        /// Why.
        reason: String,
    },
    /// From the wave layer.
    #[error(transparent)]
    Sea(#[from] gyrostab_sea::SeaError),
    /// From the ship layer.
    #[error(transparent)]
    Hydro(#[from] gyrostab_hydro::HydroError),
    /// From the gyro layer.
    #[error(transparent)]
    Gyro(#[from] gyrostab_gyro::GyroError),
    /// From the simulation.
    #[error(transparent)]
    Sim(#[from] gyrostab_sim::SimError),
}

/// Result alias with [`OperabilityError`].
pub type Result<T> = std::result::Result<T, OperabilityError>;

/// A finite value within `[low, high]`, or an error naming it.
pub(crate) fn within(
    name: &str,
    value: f64,
    low: f64,
    high: f64,
    expected: &'static str,
) -> Result<f64> {
    if value.is_finite() && value >= low && value <= high {
        Ok(value)
    } else {
        Err(OperabilityError::InvalidSetting {
            name: name.to_string(),
            value,
            expected,
        })
    }
}

/// A finite positive value, or an error naming it.
pub(crate) fn positive(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(OperabilityError::InvalidSetting {
            name: name.to_string(),
            value,
            expected: "finite and > 0",
        })
    }
}
