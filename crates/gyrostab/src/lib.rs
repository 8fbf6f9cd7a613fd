//! Gyroscopic roll stabilisers for ships: simulation and design.
//!
//! A ship's roll in a real sea with one or several gyros aboard, how much
//! roll they remove, and an optimiser that chooses the rotor, its speed and
//! its precession damping. This facade re-exports the focused layers of the
//! workspace under short names, one feature each (all on by default), so that
//! a program can depend on one crate, or on one layer alone:
//!
//! | module | crate | feature | what it holds |
//! | --- | --- | --- | --- |
//! | [`ode`] | `gyrostab-ode` | `ode` | RK4 and Dormand–Prince 5(4) integrators |
//! | [`bfo`] | `gyrostab-bfo` | `bfo` | bacterial foraging optimisation |
//! | [`sea`] | `gyrostab-sea` | `sea` | wave spectra and irregular seas |
//! | [`hull`] | `gyrostab-hull` | `hull` | hull meshes, hydrostatics, the GZ curve |
//! | [`hydro`] | `gyrostab-hydro` | `hydro` | the ship's roll |
//! | [`gyro`] | `gyrostab-gyro` | `gyro` | the gyroscopic stabilisers |
//! | [`sim`] | `gyrostab-sim` | `sim` | ship, gyros and sea coupled |
//! | [`design`] | `gyrostab-design` | `design` | the stabiliser design problem |
//! | [`operability`] | `gyrostab-operability` | `operability` | operability over a wave climate, unit choice |
//!
//! # Example
//! The built-in 7.5 m vessel with its double gyro in WMO sea state 3 (the
//! seed paper's middle height, 0.82 m, and the North Atlantic's most
//! probable peak period):
//! ```
//! use gyrostab::prelude::*;
//!
//! let sea_state = WmoSeaState::from_code(3)?;
//! let simulation = Simulation::builder()
//!     .vessel(&hydro::presets::jh750_stand_in())
//!     .double_gyro(gyro::presets::jh750_stand_in_pair())
//!     .sea(Sea::irregular(sea_state.spectrum()?, 1, 256, 8.0))
//!     .duration(150.0)
//!     .build()?;
//! let reduction = simulation.compare()?.reduction;
//! println!("roll reduction by standard deviation: {:.1} %", 100.0 * reduction.by_standard_deviation);
//! assert!(reduction.by_standard_deviation > 0.5);
//! # Ok::<(), gyrostab::Error>(())
//! ```
//!
//! Sizing: the lightest rotor pair that takes out half of the roll in the
//! paper's Table 1 seas with the precession off its stops, screened in the
//! frequency domain and checked in the time domain:
//! ```
//! use gyrostab::design::{presets, size, Fidelity, PrecessionLimit, SizingSettings, StabiliserProblem};
//!
//! let problem = StabiliserProblem::builder()
//!     .vessel(&gyrostab::hydro::presets::jh750_linear_stand_in())
//!     .frame_inertia(presets::JH750_FRAME_INERTIA)
//!     .seas(presets::table1_seas()?)
//!     .precession_limit(PrecessionLimit::time_on_stops(0.02)?)
//!     .reference(presets::jh750_reference_design())
//!     .space(presets::jh750_full_space().build()?)
//!     .fidelity(Fidelity::FrequencyDomain)
//!     .build()?;
//! let sizing = size(&problem, 0.5, SizingSettings { evaluations: 800, ..Default::default() })?;
//! println!(
//!     "{:.1} kg of rotors, {:.2} N m s of h0 per kg of displacement (rule of thumb 0.3–0.45)",
//!     sizing.design.total_mass,
//!     sizing.angular_momentum_per_displacement()
//! );
//! assert!(sizing.design.reduction >= 0.5 && sizing.design.feasible());
//! # Ok::<(), gyrostab::Error>(())
//! ```

#[cfg(feature = "bfo")]
pub use gyrostab_bfo as bfo;
#[cfg(feature = "design")]
pub use gyrostab_design as design;
#[cfg(feature = "gyro")]
pub use gyrostab_gyro as gyro;
#[cfg(feature = "hull")]
pub use gyrostab_hull as hull;
#[cfg(feature = "hydro")]
pub use gyrostab_hydro as hydro;
#[cfg(feature = "ode")]
pub use gyrostab_ode as ode;
#[cfg(feature = "operability")]
pub use gyrostab_operability as operability;
#[cfg(feature = "sea")]
pub use gyrostab_sea as sea;
#[cfg(feature = "sim")]
pub use gyrostab_sim as sim;

/// Any error of the layers this facade re-exports, so that a program can
/// use `?` across layers with one error type.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// From the integrators.
    #[cfg(feature = "ode")]
    #[error(transparent)]
    Ode(#[from] gyrostab_ode::OdeError),
    /// From the optimiser.
    #[cfg(feature = "bfo")]
    #[error(transparent)]
    Bfo(#[from] gyrostab_bfo::BfoError),
    /// From the wave layer.
    #[cfg(feature = "sea")]
    #[error(transparent)]
    Sea(#[from] gyrostab_sea::SeaError),
    /// From the hull layer.
    #[cfg(feature = "hull")]
    #[error(transparent)]
    Hull(#[from] gyrostab_hull::HullError),
    /// From the ship layer.
    #[cfg(feature = "hydro")]
    #[error(transparent)]
    Hydro(#[from] gyrostab_hydro::HydroError),
    /// From the gyro layer.
    #[cfg(feature = "gyro")]
    #[error(transparent)]
    Gyro(#[from] gyrostab_gyro::GyroError),
    /// From the simulation.
    #[cfg(feature = "sim")]
    #[error(transparent)]
    Sim(#[from] gyrostab_sim::SimError),
    /// From the design layer.
    #[cfg(feature = "design")]
    #[error(transparent)]
    Design(#[from] gyrostab_design::DesignError),
    /// From the operability layer.
    #[cfg(feature = "operability")]
    #[error(transparent)]
    Operability(#[from] gyrostab_operability::OperabilityError),
}

/// Result alias with the facade's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// The types most programs need, and the layer modules, in one `use`.
pub mod prelude {
    #[cfg(feature = "design")]
    pub use crate::design::{
        self, Design, DesignSea, DesignSpace, DesignStudy, Fidelity, StabiliserProblem, Variable,
        size,
    };
    #[cfg(feature = "gyro")]
    pub use crate::gyro::{self, DoubleGyro, GyroUnit, Rotor, RotorDimensions};
    #[cfg(feature = "hydro")]
    pub use crate::hydro::{self, Vessel};
    #[cfg(feature = "ode")]
    pub use crate::ode::{DormandPrince, Integrator, OdeSystem, Rk4, SVector, TimeSpan};
    #[cfg(feature = "sea")]
    pub use crate::sea::{
        self, Jonswap, PaperSeaState, PiersonMoskowitz, RegularWave, SpectralMoments, Spectrum,
        WaveExcitation, WmoSeaState,
    };
    #[cfg(feature = "sim")]
    pub use crate::sim::{self, Comparison, Sea, Simulation, Simulator, monte_carlo};
}
