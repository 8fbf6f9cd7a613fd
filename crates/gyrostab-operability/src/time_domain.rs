//! The time-domain check of the frequency domain: the cases at the
//! boundary of operability re-run with the full nonlinear simulation over
//! several seeds, and where the two disagree.

use std::sync::Arc;

use gyrostab_sea::{IrregularWave, WaveExcitation};
use gyrostab_sim::frequency::roll_excitation;
use gyrostab_sim::{DEFAULT_STEP, RunResult, Sea, Simulation};

use crate::analysis::{Case, CaseValues, Operability, OperabilityResult};
use crate::criteria::Quantity;
use crate::error::{OperabilityError, Result, positive};
use crate::response::{Crests, Directions};

/// How the time-domain checks run.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct TimeDomainSettings {
    /// Seeds per case (seeds 1..=n).
    pub seeds: u64,
    /// Simulated time per run, s.
    pub duration: f64,
    /// Start-up time left out of the statistics, s (the roll builds up from
    /// rest over a few decay times).
    pub settle: f64,
    /// Wave components per record.
    pub components: usize,
    /// RK4 step, s.
    pub step: f64,
    /// Most boundary cases checked (the most frequent first).
    pub max_cases: usize,
}

impl Default for TimeDomainSettings {
    /// 16 seeds of 600 s (60 s left out), 512 components, RK4 at 0.01 s,
    /// at most 24 cases.
    fn default() -> Self {
        Self {
            seeds: 16,
            duration: 600.0,
            settle: 60.0,
            components: 512,
            step: DEFAULT_STEP,
            max_cases: 24,
        }
    }
}

impl TimeDomainSettings {
    fn check(&self) -> Result<()> {
        if self.seeds == 0 || self.seeds > 10_000 {
            return Err(OperabilityError::InvalidSetting {
                name: "seeds".into(),
                value: self.seeds as f64,
                expected: "between 1 and 10,000",
            });
        }
        positive("duration", self.duration)?;
        positive("step", self.step)?;
        if !(self.settle.is_finite() && self.settle >= 0.0 && self.settle < self.duration) {
            return Err(OperabilityError::InvalidSetting {
                name: "settle".into(),
                value: self.settle,
                expected: "at least 0 and shorter than the duration",
            });
        }
        Ok(())
    }
}

/// One case checked in the time domain.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CaseCheck {
    /// The case as the frequency domain gave it.
    pub case: Case,
    /// The time domain's statistics over the seeds (variances averaged),
    /// gyros off.
    pub off: CaseValues,
    /// Gyros on.
    pub on: CaseValues,
    /// Seeds in which the vessel capsized, off and on.
    pub capsizes: (u64, u64),
    /// σ_φ time / frequency − 1, off and on.
    pub roll_difference: (f64, f64),
    /// Whether the two domains give the same verdict, off and on.
    pub agrees: (bool, bool),
}

/// The time-domain checks of a frequency-domain result.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct TimeDomainReport {
    /// The settings used.
    pub settings: TimeDomainSettings,
    /// Boundary cases found (before the `max_cases` limit).
    pub boundary_cases: usize,
    /// The cases checked.
    pub checks: Vec<CaseCheck>,
}

impl TimeDomainReport {
    /// The checks whose verdicts differ between the domains.
    pub fn disagreements(&self) -> impl Iterator<Item = &CaseCheck> {
        self.checks.iter().filter(|c| !(c.agrees.0 && c.agrees.1))
    }
}

/// Per-seed statistics of one run (after the settling time).
#[derive(Debug, Clone, Copy, Default)]
struct RunStatistics {
    roll_variance: f64,
    rate_variance: f64,
    acceleration_variance: f64,
    /// E[φ φ''] and so on for the lateral acceleration at a height.
    roll_acceleration_covariance: f64,
    precession_variance: f64,
    on_stops: f64,
    capsized: bool,
}

fn statistics(run: &RunResult, settle: f64, stops: &[Option<f64>]) -> RunStatistics {
    let series = &run.series;
    let start = series
        .time
        .iter()
        .position(|&t| t >= settle)
        .unwrap_or(series.len());
    let n = series.len();
    let mut stats = RunStatistics {
        capsized: run.metrics.capsize.is_some(),
        ..Default::default()
    };
    if n < start + 3 {
        return stats;
    }
    // Roll acceleration by central differences of the recorded roll rate.
    let mut count = 0.0;
    let mut on_stops = vec![0.0; stops.len()];
    let mut beta_variance = vec![0.0; stops.len()];
    for k in start.max(1)..n - 1 {
        let phi = series.roll[k];
        let rate = series.roll_rate[k];
        let dt = series.time[k + 1] - series.time[k - 1];
        let acceleration = (series.roll_rate[k + 1] - series.roll_rate[k - 1]) / dt;
        stats.roll_variance += phi * phi;
        stats.rate_variance += rate * rate;
        stats.acceleration_variance += acceleration * acceleration;
        stats.roll_acceleration_covariance += phi * acceleration;
        for (u, unit) in series.units.iter().enumerate() {
            let beta = unit.precession[k];
            beta_variance[u] += beta * beta;
            if let Some(max) = stops[u]
                && beta.abs() >= max * (1.0 - 1e-9)
            {
                on_stops[u] += 1.0;
            }
        }
        count += 1.0;
    }
    stats.roll_variance /= count;
    stats.rate_variance /= count;
    stats.acceleration_variance /= count;
    stats.roll_acceleration_covariance /= count;
    stats.precession_variance = beta_variance.iter().fold(0.0_f64, |a, &b| a.max(b / count));
    stats.on_stops = on_stops.iter().fold(0.0_f64, |a, &b| a.max(b / count));
    stats
}

impl Operability {
    /// The cases at the boundary of operability: in each period column,
    /// heading and speed, the highest cell that passes and the lowest that
    /// fails, gyros off or on; most frequent first.
    pub fn boundary_cases(&self, result: &OperabilityResult) -> Vec<Case> {
        let mut picked: Vec<&Case> = Vec::new();
        let mut groups: std::collections::BTreeMap<(usize, usize, usize), Vec<&Case>> =
            std::collections::BTreeMap::new();
        for case in &result.cases {
            groups
                .entry((case.cell.column, case.heading, case.speed))
                .or_default()
                .push(case);
        }
        for cases in groups.values_mut() {
            cases.sort_by(|a, b| a.cell.hs.total_cmp(&b.cell.hs));
            for pair in cases.windows(2) {
                let off = pair[0].off.operable != pair[1].off.operable;
                let on = pair[0].on.operable != pair[1].on.operable;
                if off || on {
                    for case in pair {
                        if !picked.iter().any(|p| std::ptr::eq(*p, *case)) {
                            picked.push(case);
                        }
                    }
                }
            }
        }
        let mut picked: Vec<Case> = picked.into_iter().cloned().collect();
        picked.sort_by(|a, b| b.share.total_cmp(&a.share));
        picked
    }

    /// The time-domain check of one case over `settings.seeds` seeds:
    /// variances averaged over the seeds, the share on the stops averaged,
    /// a capsize in any seed failing every criterion.
    ///
    /// # Errors
    /// [`OperabilityError::Sim`] / [`OperabilityError::Sea`] if a run is
    /// refused; [`OperabilityError::InvalidSetting`] for bad settings.
    pub fn check_case(&self, case: &Case, settings: &TimeDomainSettings) -> Result<CaseCheck> {
        settings.check()?;

        let heading = self.profile().headings()[case.heading].angle;
        let speed = self.profile().speeds()[case.speed].speed;
        let spectrum = self.spectrum_family().spectrum(
            case.cell.hs,
            case.cell.period,
            self.climate().period_kind(),
        )?;
        let stops: Vec<Option<f64>> = self
            .units()
            .iter()
            .map(|u| u.end_stops().map(|s| s.max_angle()))
            .collect();
        let run_seed = |seed: u64| -> Result<(RunStatistics, RunStatistics)> {
            let mut builder = IrregularWave::builder(spectrum.as_ref())
                .seed(seed)
                .duration(settings.duration)
                .components(settings.components)
                .cutoff(self.cutoff())
                .speed(speed)
                .relative_heading(heading);
            if let Crests::Short(spreading) = self.crests() {
                builder = builder.spreading(spreading);
            }
            let record: Arc<dyn WaveExcitation> = match self.excitation() {
                None => Arc::new(builder.build_sampled(0.5 * settings.step)?),
                Some(excitation) => {
                    // The hull's moment as an equivalent slope, X(ω, μ)/(Δ·GM·r),
                    // as the simulation layer's transfer excitation has it.
                    // Short-crested, as the synthesis treats a spread slope (the
                    // mean direction's phase, the spreading's share of the
                    // variance): the modulus √E(ω, μ) of the frequency domain.
                    // Every component lies below the cut-off, which the
                    // builder checked against the database.
                    let moment_per_slope = self.roll_model().wave_moment(1.0);
                    let directions = Directions::new(heading, self.crests());
                    let nan = gyrostab_sim::frequency::Complex::new(f64::NAN, f64::NAN);
                    let response = |c: &gyrostab_sea::WaveComponent| {
                        let moment = match self.crests() {
                            Crests::Long => roll_excitation(excitation, c.frequency, heading).ok(),
                            Crests::Short(_) => directions
                                .energy(excitation, c.frequency)
                                .ok()
                                .map(|energy| {
                                    gyrostab_sim::frequency::Complex::new(0.0, -energy.sqrt())
                                }),
                        };
                        moment.map_or(nan, |moment| moment / moment_per_slope)
                    };
                    Arc::new(
                        builder.build_sampled_with_slope_response(0.5 * settings.step, response)?,
                    )
                }
            };
            let mut simulation = Simulation::builder()
                .roll_model(*self.roll_model())
                .sea(Sea::Record(record))
                .duration(settings.duration)
                .rk4(settings.step);
            for unit in self.units() {
                simulation = simulation.unit(*unit);
            }
            let comparison = simulation.build()?.compare()?;
            Ok((
                statistics(&comparison.off, settings.settle, &[]),
                statistics(&comparison.on, settings.settle, &stops),
            ))
        };
        let seeds: Vec<u64> = (1..=settings.seeds).collect();
        #[cfg(feature = "rayon")]
        let runs: Vec<Result<(RunStatistics, RunStatistics)>> = {
            use rayon::prelude::*;
            seeds.par_iter().map(|&s| run_seed(s)).collect()
        };
        #[cfg(not(feature = "rayon"))]
        let runs: Vec<Result<(RunStatistics, RunStatistics)>> =
            seeds.iter().map(|&s| run_seed(s)).collect();
        let mut off_runs = Vec::with_capacity(runs.len());
        let mut on_runs = Vec::with_capacity(runs.len());
        for run in runs {
            let (off, on) = run?;
            off_runs.push(off);
            on_runs.push(on);
        }
        let off = self.time_domain_values(&off_runs);
        let on = self.time_domain_values(&on_runs);
        let capsizes = (
            off_runs.iter().filter(|r| r.capsized).count() as u64,
            on_runs.iter().filter(|r| r.capsized).count() as u64,
        );
        Ok(CaseCheck {
            roll_difference: (
                off.roll_std / case.off.roll_std - 1.0,
                on.roll_std / case.on.roll_std - 1.0,
            ),
            agrees: (
                off.operable == case.off.operable,
                on.operable == case.on.operable,
            ),
            case: case.clone(),
            off,
            on,
            capsizes,
        })
    }

    fn time_domain_values(&self, runs: &[RunStatistics]) -> CaseValues {
        let n = runs.len() as f64;
        let mean = |f: fn(&RunStatistics) -> f64| runs.iter().map(f).sum::<f64>() / n;
        let m0 = mean(|r| r.roll_variance);
        let m2 = mean(|r| r.rate_variance);
        let m4 = mean(|r| r.acceleration_variance);
        let covariance = mean(|r| r.roll_acceleration_covariance);
        let on_stops = mean(|r| r.on_stops);
        let capsized = runs.iter().any(|r| r.capsized);
        let g = gyrostab_sea::GRAVITY;
        let values: Vec<f64> = self
            .criteria()
            .iter()
            .map(|c| match c.quantity {
                Quantity::RollRms => m0.sqrt(),
                Quantity::RollSignificantAmplitude => 2.0 * m0.sqrt(),
                Quantity::RollAccelerationRms => m4.sqrt(),
                // (g φ − z φ'')² averaged: E[φ φ''] = −m2 for a stationary
                // process, measured here rather than assumed.
                Quantity::LateralAccelerationRms { height } => {
                    (g * g * m0 - 2.0 * g * height * covariance + height * height * m4)
                        .max(0.0)
                        .sqrt()
                }
                Quantity::VerticalAccelerationRms { offset } => offset.abs() * m4.sqrt(),
                Quantity::PrecessionOnStops => on_stops,
            })
            .collect();
        let holds: Vec<bool> = values
            .iter()
            .zip(self.criteria())
            .map(|(&v, c)| !capsized && v <= c.limit)
            .collect();
        CaseValues {
            roll_std: m0.sqrt(),
            roll_rate_std: m2.sqrt(),
            roll_acceleration_std: m4.sqrt(),
            precession_std: mean(|r| r.precession_variance).sqrt(),
            operable: holds.iter().all(|&h| h),
            values,
            holds,
        }
    }

    /// Checks the boundary cases of `result` in the time domain.
    ///
    /// # Errors
    /// As [`Operability::check_case`].
    pub fn check_in_time_domain(
        &self,
        result: &OperabilityResult,
        settings: &TimeDomainSettings,
    ) -> Result<TimeDomainReport> {
        settings.check()?;
        let boundary = self.boundary_cases(result);
        let checks = boundary
            .iter()
            .take(settings.max_cases)
            .map(|case| self.check_case(case, settings))
            .collect::<Result<Vec<_>>>()?;
        Ok(TimeDomainReport {
            settings: *settings,
            boundary_cases: boundary.len(),
            checks,
        })
    }
}
