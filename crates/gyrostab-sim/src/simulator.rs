//! The memory of repeated runs: a [`Simulator`] keeps the series of its
//! last run and lends them to the next, so that a sweep, a Monte Carlo or
//! an optimiser's time-domain assessments take no fresh memory run after
//! run.

use crate::result::{RunMetrics, RunResult, TimeSeries, UnitSeries};

/// Kept memory for repeated runs: the time series of the last run (and the
/// unit series a run with fewer units did not use). Run a
/// [`Simulation`](crate::Simulation) in it with
/// [`Simulation::run_in`](crate::Simulation::run_in) or
/// [`Simulation::run_gyros_off_in`](crate::Simulation::run_gyros_off_in):
/// the result is borrowed from the simulator until its next run, and it is
/// the result of [`Simulation::run`](crate::Simulation::run), bit for bit,
/// whatever ran in the simulator before (another length, seed, sea or
/// number of units). [`Simulation::reseed`](crate::Simulation::reseed)
/// keeps the wave table's memory the same way. One simulator per thread.
///
/// ```
/// use gyrostab_gyro::presets::jh750_stand_in_pair;
/// use gyrostab_hydro::presets::jh750_stand_in;
/// use gyrostab_sea::Jonswap;
/// use gyrostab_sim::{Sea, Simulation, Simulator};
///
/// let mut simulation = Simulation::builder()
///     .vessel(&jh750_stand_in())
///     .double_gyro(jh750_stand_in_pair())
///     .sea(Sea::irregular(Jonswap::new(0.5, 3.0, 3.3)?, 1, 128, 8.0))
///     .duration(60.0)
///     .build()?;
/// let mut simulator = Simulator::new();
/// let mut reductions = Vec::new();
/// for seed in 1..=4 {
///     // The record of each seed in the same table, the runs in the same series.
///     simulation.reseed(seed)?;
///     let off = simulation.run_gyros_off_in(&mut simulator)?.metrics.roll.standard_deviation;
///     let on = simulation.run_in(&mut simulator)?.metrics.roll.standard_deviation;
///     reductions.push(1.0 - on / off);
/// }
/// // Each run is the one a fresh simulation gives.
/// let fresh = Simulation::builder()
///     .vessel(&jh750_stand_in())
///     .double_gyro(jh750_stand_in_pair())
///     .sea(Sea::irregular(Jonswap::new(0.5, 3.0, 3.3)?, 4, 128, 8.0))
///     .duration(60.0)
///     .build()?
///     .run()?;
/// assert_eq!(simulation.run_in(&mut simulator)?, &fresh);
/// // Less roll with the gyros in every record, and each record its own.
/// assert!(reductions.iter().all(|&reduction| reduction > 0.0));
/// assert!((reductions[0] - reductions[1]).abs() > 1e-6);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Simulator {
    result: RunResult,
    spare_units: Vec<UnitSeries>,
}

impl Default for Simulator {
    fn default() -> Self {
        Self::new()
    }
}

impl Simulator {
    /// A simulator holding no memory yet (its first run takes it).
    pub fn new() -> Self {
        Self {
            result: RunResult {
                series: TimeSeries::default(),
                metrics: RunMetrics::none(),
            },
            spare_units: Vec::new(),
        }
    }

    /// The last result and the spare unit series, for a run to fill.
    pub(crate) fn parts(&mut self) -> (&mut RunResult, &mut Vec<UnitSeries>) {
        (&mut self.result, &mut self.spare_units)
    }

    /// The last result, by value (the simulator's memory goes with it).
    pub(crate) fn into_result(self) -> RunResult {
        self.result
    }
}
