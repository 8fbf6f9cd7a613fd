//! The ship's roll: inertia with added inertia, GM, nonlinear restoring (GZ),
//! damping and the wave excitation moment from wave slope.
//!
//! One vessel, one degree of freedom (beam seas), as DESIGN.md writes it:
//!
//! ```text
//! (I44 + A44) φ'' + B1 φ' + B2 |φ'| φ' + B3 φ'³ + Δ·GZ(φ) = Δ·GM·r·α(t) + M_gyro
//! ```
//!
//! - [`Vessel`] (built by [`Vessel::builder`]) holds the physical inputs —
//!   displacement, GM, inertia or radius of gyration, added inertia, beam,
//!   draught, length, damping, restoring law — checks them, and gives the
//!   natural roll period beside the IMO estimate;
//! - [`Restoring`] is the righting arm law: linear, wall-sided, an
//!   [`OddPolynomial`] g1 φ + g3 φ³ + g5 φ⁵ (typically fitted by least
//!   squares to a [`GzTable`]), or a computed GZ curve interpolated by a
//!   [`GzInterpolant`];
//! - [`LoadedHull`] is a hull of `gyrostab-hull` at a
//!   [`LoadingCondition`]: its upright hydrostatics and GZ curve to 180°,
//!   and from them a vessel's particulars and restoring law
//!   ([`Vessel::from_hull`]);
//! - [`RollDamping`] is B1 φ' + B2 |φ'| φ' + B3 φ'³, with its equivalent
//!   linear value at an amplitude and frequency;
//! - [`RollModel`] is the equation itself, `Copy`, for a simulation to call
//!   in its hot loop: [`RollModel::roll_acceleration`] takes (φ, φ', the sum
//!   of external moments) — wave moment from [`RollModel::wave_moment`] plus
//!   the gyros' torques;
//! - [`NormalisedRoll`] is the paper's eq. 25 form (c1, c3, k1, k3, k5), both
//!   ways;
//! - [`presets`] holds the documented vessels: the 7.5 m stand-in from its
//!   hard-chine hull (and its former linear version), two more from
//!   published particulars.
//!
//! # Example
//! A gyro-free roll decay of the linear 7.5 m stand-in, integrated with
//! `gyrostab-ode`: after one natural period the roll amplitude has decayed
//! by the logarithmic decrement of ζ = 0.05.
//! ```
//! use gyrostab_hydro::presets;
//! use gyrostab_ode::{DormandPrince, Integrator, SVector, TimeSpan};
//!
//! let model = presets::jh750_linear_stand_in().roll_model();
//! let period = model.natural_period()?;
//! let solver = DormandPrince::builder().rtol(1e-11).atol(1e-13).build()?;
//! let start = SVector::from([0.1, 0.0]);
//! let end = solver.solve(&model.with_excitation(|_| 0.0), TimeSpan::new(0.0, period)?, start)?;
//! // Damped period is T/√(1−ζ²): after T the angle is close to a peak.
//! let zeta: f64 = 0.05;
//! let decay = (-zeta * 2.0 * std::f64::consts::PI).exp();
//! assert!((end.y[0] / 0.1 - decay).abs() < 0.01);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod damping;
mod database;
mod error;
mod free_sway;
mod gz_interpolant;
mod gz_table;
mod hydrodynamics;
mod loaded_hull;
pub mod presets;
mod radiation;
mod restoring;
mod roll;
mod vessel;
pub mod viscous_damping;
pub mod wamit;

pub use damping::RollDamping;
pub use database::{
    ExcitationCoefficients, HydrodynamicDatabase, ROLL, RadiationCoefficients, SWAY,
};
pub use error::{HydroError, Result};
pub use gz_interpolant::GzInterpolant;
pub use gz_table::{GzFit, GzTable};
pub use hydrodynamics::Hydrodynamics;
pub use loaded_hull::{LoadedHull, LoadingCondition};
pub use radiation::{
    MAX_MEMORY_BLOCKS, MAX_MEMORY_STATES, RadiationFit, RadiationFitSettings, RadiationMemory,
    retardation_from_damping,
};
pub use restoring::{OddPolynomial, Restoring};
pub use roll::{NormalisedRoll, RollModel, RollOde};
pub use vessel::{
    AddedInertia, RestoringLaw, RollInertia, SEA_WATER_DENSITY, STANDARD_GRAVITY, Vessel,
    VesselBuilder,
};
pub use viscous_damping::{
    BilgeKeels, ComponentMethod, ComponentMethodBuilder, DampingComponent, ValidityViolation,
    ViscousRollDamping,
};
