//! Ship, gyros and sea coupled into one simulation: time series, roll
//! metrics, roll reduction and the linearised frequency response.

mod eigen;
mod ensemble;
mod error;
pub mod frequency;
pub mod limits;
mod metrics;
mod model;
mod monte_carlo;
mod result;
mod sea;
mod simulation;
mod simulator;
mod stability;

pub use ensemble::{Ensemble, LANES, Trigonometry};
pub use error::{Result, SimError};
pub use metrics::{
    RollReduction, SignalStatistics, Spread, half_cycle_amplitudes, reduction,
    significant_amplitude,
};
pub use model::{SharedController, Unit, shared_unit};
pub use monte_carlo::{MonteCarloSummary, SeedOutcome, monte_carlo};
pub use result::{
    AxisTorque, Capsize, PrecessionUse, RunMetrics, RunResult, TimeSeries, UnitSeries,
};
pub use sea::{IrregularSea, Sea, SharedSpectrum};
pub use simulation::{
    Comparison, DEFAULT_STEP, MAX_UNITS, Method, Simulation, SimulationBuilder, WaveExcitationModel,
};
pub use simulator::Simulator;
pub use stability::rk4_largest_stable_step;
