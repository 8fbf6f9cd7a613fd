//! Monte Carlo over wave seeds: the same vessel, gyros and sea spectrum in
//! many independent records, summarised with a mean and a 95 % interval.
//!
//! Each seed's run is deterministic and the summary is taken in seed order,
//! so the result does not depend on how many threads ran it (with the
//! `rayon` feature the seeds run in parallel).

use crate::error::{Result, SimError};
use crate::metrics::Spread;
use crate::simulation::{Comparison, Simulation};

/// The figures of one seed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SeedOutcome {
    /// The wave seed.
    pub seed: u64,
    /// Roll standard deviation with the gyros off, rad.
    pub roll_std_off: f64,
    /// Roll standard deviation with the gyros on, rad.
    pub roll_std_on: f64,
    /// Roll reduction by standard deviation.
    pub reduction_std: f64,
    /// Roll reduction by maximum.
    pub reduction_max: f64,
    /// Roll reduction by significant amplitude.
    pub reduction_significant: f64,
    /// Largest precession angle of any unit, rad.
    pub max_precession: f64,
    /// Whether either run capsized.
    pub capsized: bool,
}

impl SeedOutcome {
    fn of(seed: u64, comparison: &Comparison) -> Self {
        Self {
            seed,
            roll_std_off: comparison.off.metrics.roll.standard_deviation,
            roll_std_on: comparison.on.metrics.roll.standard_deviation,
            reduction_std: comparison.reduction.by_standard_deviation,
            reduction_max: comparison.reduction.by_maximum,
            reduction_significant: comparison.reduction.by_significant_amplitude,
            max_precession: comparison.on.metrics.max_precession,
            capsized: comparison.off.metrics.capsize.is_some()
                || comparison.on.metrics.capsize.is_some(),
        }
    }
}

/// The summary of a Monte Carlo run.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MonteCarloSummary {
    /// Every seed's figures, in seed order.
    pub seeds: Vec<SeedOutcome>,
    /// Roll standard deviation with the gyros off, rad.
    pub roll_std_off: Spread,
    /// Roll standard deviation with the gyros on, rad.
    pub roll_std_on: Spread,
    /// Roll reduction by standard deviation.
    pub reduction_std: Spread,
    /// Roll reduction by maximum.
    pub reduction_max: Spread,
    /// Roll reduction by significant amplitude.
    pub reduction_significant: Spread,
    /// Largest precession angle, rad.
    pub max_precession: Spread,
    /// How many seeds capsized (either run).
    pub capsized: usize,
}

/// Runs `simulation` (which must have an irregular sea) for every seed in
/// `seeds`, gyro-off and gyro-on.
///
/// ```
/// use gyrostab_gyro::presets::jh750_stand_in_pair;
/// use gyrostab_hydro::presets::jh750_stand_in;
/// use gyrostab_sea::Jonswap;
/// use gyrostab_sim::{Sea, Simulation, monte_carlo};
///
/// let simulation = Simulation::builder()
///     .vessel(&jh750_stand_in())
///     .double_gyro(jh750_stand_in_pair())
///     .sea(Sea::irregular(Jonswap::new(0.3, 3.0, 3.3)?, 0, 128, 8.0))
///     .duration(100.0)
///     .build()?;
/// let summary = monte_carlo(&simulation, 1..=8)?;
/// assert_eq!(summary.seeds.len(), 8);
/// assert!(summary.reduction_std.lower_95 <= summary.reduction_std.mean);
/// assert!(summary.reduction_std.mean > 0.5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn monte_carlo(
    simulation: &Simulation,
    seeds: impl IntoIterator<Item = u64>,
) -> Result<MonteCarloSummary> {
    let seeds: Vec<u64> = seeds.into_iter().collect();
    if seeds.is_empty() {
        return Err(SimError::InvalidSetting {
            name: "seeds",
            value: 0.0,
            expected: "at least one seed",
        });
    }
    let run = |seed: &u64| -> Result<SeedOutcome> {
        let comparison = simulation.with_seed(*seed)?.compare()?;
        Ok(SeedOutcome::of(*seed, &comparison))
    };
    #[cfg(feature = "rayon")]
    let outcomes: Result<Vec<SeedOutcome>> = {
        use rayon::prelude::*;
        seeds.par_iter().map(run).collect()
    };
    #[cfg(not(feature = "rayon"))]
    let outcomes: Result<Vec<SeedOutcome>> = seeds.iter().map(run).collect();
    let outcomes = outcomes?;
    let spread = |value: fn(&SeedOutcome) -> f64| {
        let values: Vec<f64> = outcomes.iter().map(value).collect();
        // Every value is a finite metric of a finished run, and there is at
        // least one seed.
        Spread::of(&values).expect("finite values of at least one seed")
    };
    Ok(MonteCarloSummary {
        roll_std_off: spread(|o| o.roll_std_off),
        roll_std_on: spread(|o| o.roll_std_on),
        reduction_std: spread(|o| o.reduction_std),
        reduction_max: spread(|o| o.reduction_max),
        reduction_significant: spread(|o| o.reduction_significant),
        max_precession: spread(|o| o.max_precession),
        capsized: outcomes.iter().filter(|o| o.capsized).count(),
        seeds: outcomes,
    })
}
