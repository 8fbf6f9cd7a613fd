//! The design layer's error type.

use thiserror::Error;

/// What can go wrong when a design problem is set up or solved.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DesignError {
    /// A setting is out of its range.
    #[error("{field} = {value}: must be {expected}")]
    InvalidSetting {
        /// The setting's name.
        field: &'static str,
        /// The value given.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// A free variable's range is empty or not finite.
    #[error("{variable}: the range [{lower}, {upper}] must be finite with lower < upper")]
    InvalidRange {
        /// The variable's name.
        variable: &'static str,
        /// The lower bound given.
        lower: f64,
        /// The upper bound given.
        upper: f64,
    },
    /// No decision variable is free.
    #[error("no decision variable is free: free at least one (damping, rotor_speed, d1, …)")]
    NothingFree,
    /// No design sea was given.
    #[error("the design needs at least one design sea")]
    NoDesignSea,
    /// The reference design is not a valid stabiliser.
    #[error("the reference design is not a valid rotor: {0}")]
    InvalidReference(#[source] gyrostab_gyro::GyroError),
    /// A design sea in which the vessel capsizes without gyros: the roll
    /// reduction is undefined there.
    #[error(
        "design sea `{sea}`: the vessel capsizes with the gyros off at t = {time} s, so its roll reduction is undefined; choose a milder sea"
    )]
    CapsizesWithoutGyros {
        /// The sea's name.
        sea: String,
        /// Time of the capsize, s.
        time: f64,
    },
    /// A design sea reaching above the highest frequency of the vessel's
    /// hydrodynamic database: the hull's excitation is not known there.
    #[error(
        "design sea `{sea}`: cutoff = {cutoff} rad/s is above the highest frequency of the vessel's hydrodynamic database, {highest} rad/s (the hull's excitation is not known above it); set the sea's cutoff at most that"
    )]
    CutoffAboveDatabase {
        /// The sea's name.
        sea: String,
        /// The sea's cut-off, rad/s.
        cutoff: f64,
        /// The database's highest frequency, rad/s.
        highest: f64,
    },
    /// No feasible design was found within the budget.
    #[error(
        "no design met every constraint within the budget (least total violation {violation}); widen the bounds or relax the limits"
    )]
    NoFeasibleDesign {
        /// The least total constraint violation found.
        violation: f64,
    },
    /// A gyro setting was refused.
    #[error(transparent)]
    Gyro(#[from] gyrostab_gyro::GyroError),
    /// A simulation failed or was refused.
    #[error(transparent)]
    Sim(#[from] gyrostab_sim::SimError),
    /// A sea setting was refused.
    #[error(transparent)]
    Sea(#[from] gyrostab_sea::SeaError),
    /// The optimiser refused its settings or failed.
    #[error(transparent)]
    Bfo(#[from] gyrostab_bfo::BfoError),
}

/// The design layer's result type.
pub type Result<T> = std::result::Result<T, DesignError>;

/// `value` if it is finite and positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DesignError::InvalidSetting {
            field,
            value,
            expected: "finite and positive",
        })
    }
}

/// `value` if it is finite and not negative.
pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(DesignError::InvalidSetting {
            field,
            value,
            expected: "finite and not negative",
        })
    }
}
