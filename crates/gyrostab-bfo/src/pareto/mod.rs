//! The Pareto-based solver: an external archive of non-dominated points,
//! health from non-domination rank.

mod archive;
pub(crate) mod sorting;

use crate::error::{BfoError, Result};
use crate::executor::{Executor, Serial};
use crate::feasibility::constrained_dominates;
use crate::foraging::{Colony, Forager, Point, Strategy};
use crate::observer::{NoObserver, Observer};
use crate::problem::Problem;
use crate::settings::{BfoSettings, MoveRule, Tumble, foraging_setters};
use crate::solution::{ParetoResult, Solution};
use archive::Archive;
use sorting::nondomination_ranks;

/// The unchecked parameters of a Pareto run; [`ParetoSettings::build`]
/// checks them into a [`ParetoBfo`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct ParetoSettings {
    /// Passino's parameters (swarming, the fitness-adaptive step and the
    /// target are scalar notions and are refused here).
    pub foraging: BfoSettings,
    /// Number of points the archive returns. At least 1.
    pub archive_capacity: usize,
    /// Whether a bacterium also takes a step that neither dominates nor is
    /// dominated by its current point, if the step entered the archive (it
    /// extends the known front); otherwise only dominating steps are taken.
    pub accept_nondominated: bool,
}

impl Default for ParetoSettings {
    /// See [`ParetoBfo`] for the defaults and why they differ from
    /// Passino's single-objective ones.
    fn default() -> Self {
        Self {
            foraging: BfoSettings {
                tumble: Tumble::Differential {
                    line_probability: 0.1,
                },
                moves: MoveRule::Greedy,
                ..BfoSettings::default()
            },
            archive_capacity: 100,
            accept_nondominated: true,
        }
    }
}

impl ParetoSettings {
    foraging_setters!(foraging);

    /// Sets the number of points the archive returns.
    pub fn archive_capacity(mut self, capacity: usize) -> Self {
        self.archive_capacity = capacity;
        self
    }

    /// Sets whether non-dominated steps that enter the archive are taken.
    pub fn accept_nondominated(mut self, yes: bool) -> Self {
        self.accept_nondominated = yes;
        self
    }

    /// Checks the settings.
    ///
    /// # Errors
    /// As [`BfoSettings::build`], plus [`BfoError::CountTooSmall`] for a
    /// zero archive capacity and [`BfoError::ConflictingSettings`] for
    /// swarming, a fitness-adaptive step or a target.
    pub fn build(self) -> Result<ParetoBfo> {
        self.foraging.check(false)?;
        if self.foraging.target.is_some() {
            return Err(BfoError::ConflictingSettings(
                "a target value needs a scalar objective: use it with Bfo, not ParetoBfo",
            ));
        }
        if self.archive_capacity < 1 {
            return Err(BfoError::CountTooSmall {
                name: "archive_capacity",
                value: self.archive_capacity,
                minimum: 1,
            });
        }
        Ok(ParetoBfo { settings: self })
    }
}

/// A Pareto-based bacterial foraging optimiser: Passino's chemotaxis,
/// reproduction and elimination–dispersal with Pareto dominance in place of
/// a scalar cost, after the archive-based MOBFO of Yang and Ji (2016).
///
/// - A step is taken if it *dominates* the bacterium's current point
///   (Deb's constrained dominance: feasibility first), or, with
///   [`ParetoSettings::accept_nondominated`], if neither point dominates
///   the other and the step entered the archive.
/// - Health is the non-domination rank of the bacterium's position in the
///   colony (0 for the colony's first front), accumulated over the
///   lifetime; ties go to the bacterium of larger crowding distance.
/// - Every valid evaluation is offered to an external archive of mutually
///   non-dominated points, truncated by NSGA-II's crowding distance (one
///   most-crowded point at a time) when it outgrows twice its capacity and
///   at the end of the run. The run returns the archive.
///
/// Defaults: Passino's S = 50, N_c, N_s, N_re, N_ed and P_ed, an archive of
/// 100, the differential tumble (Yang and Ji's one coordinate, a step scaled
/// by the gap to another bacterium which shrinks as the colony converges;
/// one tumble in ten along the whole line to the partner, so that fronts
/// oblique to the axes are followed too), greedy moves, and non-dominated
/// steps that extend the archive taken.
///
/// The ZDT1 front, 30 variables, in 25,000 evaluations:
/// ```
/// use gyrostab_bfo::{metrics, problems::Zdt, Lifetime, ParetoBfo};
///
/// let zdt1 = Zdt::zdt1(30)?;
/// let bfo = ParetoBfo::builder()
///     .max_evaluations(25_000)
///     .lifetime(Lifetime::BudgetShare)
///     .build()?;
/// let result = bfo.run(&zdt1, 7)?;
/// assert_eq!(result.archive.len(), 100);
/// let hv = metrics::hypervolume(&result.front(), &[1.1, 1.1])?;
/// // The exact front's hypervolume is 1.1² − 1/3 = 0.8767.
/// assert!(hv > 0.85, "{hv}");
/// # Ok::<(), gyrostab_bfo::BfoError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(try_from = "ParetoSettings", into = "ParetoSettings")
)]
pub struct ParetoBfo {
    settings: ParetoSettings,
}

#[cfg(feature = "serde")]
impl TryFrom<ParetoSettings> for ParetoBfo {
    type Error = BfoError;
    fn try_from(settings: ParetoSettings) -> Result<Self> {
        settings.build()
    }
}

impl From<ParetoBfo> for ParetoSettings {
    fn from(bfo: ParetoBfo) -> Self {
        bfo.settings
    }
}

impl ParetoBfo {
    /// Settings with the defaults above, to adjust and build.
    pub fn builder() -> ParetoSettings {
        ParetoSettings::default()
    }

    /// The checked settings.
    pub fn settings(&self) -> &ParetoSettings {
        &self.settings
    }

    /// Runs on `problem` from the random stream of `seed`; returns the
    /// archive.
    ///
    /// # Errors
    /// [`BfoError::ObjectiveCount`] for a problem with fewer than two
    /// objectives, [`BfoError::DimensionMismatch`] if its dimension and
    /// bounds disagree, [`BfoError::NoValidEvaluation`] if every evaluation
    /// was NaN.
    pub fn run<P: Problem + ?Sized>(&self, problem: &P, seed: u64) -> Result<ParetoResult> {
        self.run_with(problem, seed, &Serial, &mut NoObserver)
    }

    /// As [`ParetoBfo::run`], calling `observer` after every generation.
    ///
    /// # Errors
    /// As [`ParetoBfo::run`].
    pub fn run_observed<P: Problem + ?Sized, O: Observer + ?Sized>(
        &self,
        problem: &P,
        seed: u64,
        observer: &mut O,
    ) -> Result<ParetoResult> {
        self.run_with(problem, seed, &Serial, observer)
    }

    /// As [`ParetoBfo::run`], evaluating each stage on rayon's thread pool;
    /// bit-identical to the serial run.
    ///
    /// # Errors
    /// As [`ParetoBfo::run`].
    #[cfg(feature = "rayon")]
    pub fn run_parallel<P: Problem + Sync + ?Sized>(
        &self,
        problem: &P,
        seed: u64,
    ) -> Result<ParetoResult> {
        self.run_with(problem, seed, &crate::executor::Parallel, &mut NoObserver)
    }

    /// As [`ParetoBfo::run_parallel`], with an observer.
    ///
    /// # Errors
    /// As [`ParetoBfo::run`].
    #[cfg(feature = "rayon")]
    pub fn run_parallel_observed<P: Problem + Sync + ?Sized, O: Observer + ?Sized>(
        &self,
        problem: &P,
        seed: u64,
        observer: &mut O,
    ) -> Result<ParetoResult> {
        self.run_with(problem, seed, &crate::executor::Parallel, observer)
    }

    fn run_with<P, E, O>(
        &self,
        problem: &P,
        seed: u64,
        executor: &E,
        observer: &mut O,
    ) -> Result<ParetoResult>
    where
        P: Problem + ?Sized,
        E: Executor<P>,
        O: Observer + ?Sized,
    {
        let m = problem.objectives();
        if m < 2 {
            return Err(BfoError::ObjectiveCount {
                expected: "at least 2",
                actual: m,
            });
        }
        let strategy = Pareto {
            archive: Archive::new(self.settings.archive_capacity),
            objectives: m,
            accept_nondominated: self.settings.accept_nondominated,
        };
        let mut forager = Forager::new(&self.settings.foraging, problem, executor, strategy, seed)?;
        let summary = forager.run(observer);
        let archive = std::mem::replace(&mut forager.strategy.archive, Archive::new(0)).finish();
        if archive.is_empty() {
            return Err(BfoError::NoValidEvaluation {
                evaluations: summary.evaluations,
            });
        }
        Ok(ParetoResult {
            archive,
            evaluations: summary.evaluations,
            invalid_evaluations: summary.invalid_evaluations,
            generations: summary.generations,
            stop: summary.stop,
        })
    }
}

/// Constrained dominance, an archive, health the accumulated rank.
struct Pareto {
    archive: Archive,
    objectives: usize,
    accept_nondominated: bool,
}

impl Strategy for Pareto {
    #[inline]
    fn improves(&self, a: Point<'_>, b: Point<'_>, entered: bool) -> bool {
        constrained_dominates(a.objectives, a.violation, b.objectives, b.violation)
            || (self.accept_nondominated
                && entered
                && !constrained_dominates(b.objectives, b.violation, a.objectives, a.violation))
    }

    #[inline]
    fn offer(&mut self, x: &[f64], objectives: &[f64], violation: f64) -> bool {
        self.archive.offer(x, objectives, violation)
    }

    fn accumulate_health(&mut self, colony: &Colony, health: &mut [(f64, f64)]) {
        // Health: the non-domination rank accumulated over the lifetime;
        // ties (common once the colony sits on one front) go to the
        // bacterium in the sparser part of the colony's objective space,
        // NSGA-II's crowded comparison, by its latest crowding distance.
        let m = self.objectives;
        let ranks = nondomination_ranks(&colony.objectives, &colony.violation, m);
        let points: Vec<&[f64]> = (0..colony.size).map(|i| colony.objectives_of(i)).collect();
        let crowding = sorting::crowding_distances(&points);
        for ((h, rank), c) in health.iter_mut().zip(ranks).zip(crowding) {
            h.0 += rank as f64;
            h.1 = -c;
        }
    }

    fn target_reached(&self) -> bool {
        false
    }

    fn best(&self) -> Option<&Solution> {
        None
    }

    fn archive(&self) -> &[Solution] {
        self.archive.members()
    }
}
