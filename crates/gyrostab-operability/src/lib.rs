//! Seakeeping operability of a vessel with and without its gyrostabilisers:
//! over the seas where it works, at its speeds and headings, the share of
//! the time every motion criterion holds — and which commercial unit it
//! needs.
//!
//! # What it holds
//! - [`ScatterDiagram`]: a wave climate (Hs × Tz, Tp or T1, with
//!   occurrences), from CSV or built in; [`SpectrumFamily`]: the spectrum
//!   of each cell; long- or short-crested ([`Crests`]).
//! - [`OperationalProfile`]: headings relative to the waves, speeds, and
//!   their weights.
//! - [`Criterion`]: limits on roll, roll acceleration, accelerations at a
//!   point and the gyro's time on its stops, in SI inside, with units at
//!   the edge ([`Criterion::from_value_and_unit`]).
//! - [`Operability`]: the frequency-domain analysis of every cell, heading
//!   and speed, gyros off and on ([`Operability::frequency_domain`]), and
//!   the time-domain check of the cells at the boundary of operability
//!   ([`Operability::check_in_time_domain`]).
//! - [`Catalogue`]: commercial gyrostabilisers from their specification
//!   sheets, each number with its source; [`choose_unit`] the lightest unit
//!   or pair that reaches a target operability.
//!
//! # Model and its limits
//! The roll is the one-degree-of-freedom model of `gyrostab-sim`, driven by
//! the wave slope across the ship: heading enters through the encounter
//! frequency and the share of the slope acting across the hull (sin²μ
//! long-crested, the cos-2s spreading's share short-crested). In
//! long-crested head or following seas it therefore does not roll at all;
//! sway, yaw, heave and pitch are not modelled, so accelerations are the
//! roll's part only. The frequency domain is the linearisation about
//! upright (GM, not the GZ curve; no end stops); the time domain runs the
//! full nonlinear model and is the judge where they disagree.
//!
//! # Example
//! ```
//! use gyrostab_operability::{criteria, Operability, OperationalProfile, ScatterDiagram};
//! use gyrostab_sea::CosineSpreading;
//!
//! let analysis = Operability::builder()
//!     .vessel(&gyrostab_hydro::presets::jh750_linear_stand_in())
//!     .double_gyro(gyrostab_gyro::presets::jh750_stand_in_pair())
//!     .climate(ScatterDiagram::north_atlantic_bales_1983())
//!     .profile(OperationalProfile::all_headings(&[0.0, 2.5, 5.0])?)
//!     .criterion(criteria::nordforsk_fast_small_craft_roll())
//!     .criterion(criteria::precession_on_stops(0.02)?)
//!     .spreading(CosineSpreading::new(10.0)?)
//!     .build()?;
//! let result = analysis.frequency_domain()?;
//! println!("operability {:.1} % gyros off, {:.1} % on", 100.0 * result.overall.off, 100.0 * result.overall.on);
//! assert!(result.overall.on >= result.overall.off);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod analysis;
mod catalogue;
mod climate;
pub mod criteria;
mod error;
mod profile;
mod response;
mod time_domain;

pub use analysis::{
    Case, CaseValues, DEFAULT_CUTOFF, LimitingHeight, OffOn, Operability, OperabilityBuilder,
    OperabilityResult,
};
pub use catalogue::{
    BUILT_IN_CATALOGUE, Catalogue, CatalogueUnit, UnitAssumptions, UnitChoice, UnitOption,
    choose_unit,
};
pub use climate::{Cell, PeriodKind, ScatterDiagram, SpectrumFamily};
pub use criteria::{Criterion, Quantity};
pub use error::{Location, OperabilityError, Result};
pub use profile::{Heading, OperationalProfile, Speed};
pub use response::{
    Crests, DEFAULT_PANELS, LOWEST_FREQUENCY, Moments, NodeExcitation, ResponseTable, WaveGrid,
};
pub use time_domain::{CaseCheck, TimeDomainReport, TimeDomainSettings};
