//! The seed paper's multi-objective method: distance to the ideal point.
//!
//! First each objective f_j is minimised alone (under the constraints); its
//! optimum f_j* is a coordinate of the ideal point (eq. 47 measures the
//! squared distance `[f_j(x) − f_j*]²` of each objective to it). Then the
//! weighted Euclidean distance to the ideal point,
//!
//! ```text
//! F(x) = { Σ_j α_j [f_j(x) − f_j*]² }^{1/2},   Σ_j α_j = 1,   (eq. 48)
//! ```
//!
//! is minimised by the same solver. The objectives enter in their own
//! units, as in the paper: scale them to comparable magnitudes first if
//! they are not.

use crate::error::{BfoError, Result};
use crate::executor::{Executor, Serial};
use crate::observer::Observer;
use crate::problem::{Problem, SingleObjective, with_scratch};
use crate::single::Bfo;
use crate::solution::Solution;

/// Weights α_j of eq. 48: finite, non-negative, summing to 1 (within 1e-9).
///
/// ```
/// use gyrostab_bfo::{BfoError, Weights};
/// assert!(Weights::new(vec![0.5, 0.3, 0.2]).is_ok());
/// assert!(matches!(Weights::new(vec![0.5, 0.6]), Err(BfoError::WeightsDoNotSumToOne { .. })));
/// assert!(matches!(Weights::new(vec![1.5, -0.5]), Err(BfoError::InvalidWeight { index: 1, .. })));
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "Vec<f64>", into = "Vec<f64>"))]
pub struct Weights(Vec<f64>);

impl Weights {
    /// Checks the weights.
    ///
    /// # Errors
    /// [`BfoError::InvalidWeight`] for a negative or non-finite weight,
    /// [`BfoError::WeightsDoNotSumToOne`] otherwise if they do not sum to 1.
    pub fn new(weights: Vec<f64>) -> Result<Self> {
        for (index, &value) in weights.iter().enumerate() {
            if !(value >= 0.0 && value.is_finite()) {
                return Err(BfoError::InvalidWeight { index, value });
            }
        }
        let sum: f64 = weights.iter().sum();
        if (sum - 1.0).abs() > 1e-9 {
            return Err(BfoError::WeightsDoNotSumToOne { sum });
        }
        Ok(Self(weights))
    }

    /// The weights.
    pub fn as_slice(&self) -> &[f64] {
        &self.0
    }

    /// The weighted distance of eq. 48 of the objectives `objectives` to
    /// the ideal point `ideal`, { Σ_j α_j [f_j − f_j*]² }^{1/2} (the three
    /// slices of one length).
    ///
    /// ```
    /// use gyrostab_bfo::Weights;
    /// let weights = Weights::new(vec![0.25, 0.75])?;
    /// // √(0.25·(3 − 1)² + 0.75·(6 − 0)²) = √28.
    /// assert!((weights.distance(&[3.0, 6.0], &[1.0, 0.0]) - 28f64.sqrt()).abs() < 1e-15);
    /// # Ok::<(), gyrostab_bfo::BfoError>(())
    /// ```
    pub fn distance(&self, objectives: &[f64], ideal: &[f64]) -> f64 {
        objectives
            .iter()
            .zip(ideal)
            .zip(&self.0)
            .map(|((f, f_star), alpha)| alpha * (f - f_star) * (f - f_star))
            .sum::<f64>()
            .sqrt()
    }
}

impl TryFrom<Vec<f64>> for Weights {
    type Error = BfoError;
    fn try_from(weights: Vec<f64>) -> Result<Self> {
        Self::new(weights)
    }
}

impl From<Weights> for Vec<f64> {
    fn from(weights: Weights) -> Self {
        weights.0
    }
}

/// The outcome of the ideal-point method.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct IdealPointResult {
    /// The ideal point f* (one optimum per objective).
    pub ideal: Vec<f64>,
    /// The single-objective optima that gave the ideal point (empty when
    /// the ideal point was given).
    pub single_objective_optima: Vec<Solution>,
    /// The compromise: the minimiser of eq. 48, with all its objectives.
    pub compromise: Solution,
    /// Its weighted distance F to the ideal point (eq. 48).
    pub distance: f64,
    /// Evaluations of the problem in all runs (one more than the runs'
    /// sum: the compromise is evaluated once more for all its objectives).
    pub evaluations: usize,
    /// Invalid (NaN) evaluations in all runs.
    pub invalid_evaluations: usize,
}

/// The ideal-point method of eq. 47–48 with a [`Bfo`] solver, whose
/// settings (budget included) apply to each of the M + 1 runs.
///
/// Two objectives of one variable, `f1 = x²` and `f2 = (x − 2)²`: the ideal
/// point is (0, 0), and with weights (½, ½) the compromise is x = 1.
/// ```
/// use gyrostab_bfo::{Bfo, Bounds, IdealPointMethod, MoveRule, Problem, StepSize, Weights};
///
/// struct TwoParabolas(Bounds);
/// impl Problem for TwoParabolas {
///     fn bounds(&self) -> &Bounds { &self.0 }
///     fn objectives(&self) -> usize { 2 }
///     fn evaluate(&self, x: &[f64], f: &mut [f64], _g: &mut [f64]) {
///         f[0] = x[0] * x[0];
///         f[1] = (x[0] - 2.0) * (x[0] - 2.0);
///     }
/// }
///
/// let solver = Bfo::builder()
///     .population(10)
///     .moves(MoveRule::Greedy)
///     .step(StepSize::LinearDecreasing { start: 0.05, end: 1e-4 })
///     .max_evaluations(2_000)
///     .build()?;
/// let method = IdealPointMethod::new(solver, Weights::new(vec![0.5, 0.5])?);
/// let result = method.run(&TwoParabolas(Bounds::uniform(1, -5.0, 5.0)?), 3)?;
/// assert!(result.ideal.iter().all(|f| f.abs() < 1e-4));
/// assert!((result.compromise.x[0] - 1.0).abs() < 1e-2);
/// # Ok::<(), gyrostab_bfo::BfoError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct IdealPointMethod {
    solver: Bfo,
    weights: Weights,
    ideal: Option<Vec<f64>>,
}

impl IdealPointMethod {
    /// The method with this solver and these weights.
    pub fn new(solver: Bfo, weights: Weights) -> Self {
        Self {
            solver,
            weights,
            ideal: None,
        }
    }

    /// Uses a known ideal point instead of computing it.
    ///
    /// # Errors
    /// [`BfoError::NonFinitePoint`] for a NaN or infinite coordinate,
    /// [`BfoError::DimensionMismatch`] if its length differs from the weights'.
    pub fn with_ideal_point(mut self, ideal: Vec<f64>) -> Result<Self> {
        if ideal.len() != self.weights.0.len() {
            return Err(BfoError::DimensionMismatch {
                name: "ideal point",
                expected: self.weights.0.len(),
                actual: ideal.len(),
            });
        }
        if ideal.iter().any(|v| !v.is_finite()) {
            return Err(BfoError::NonFinitePoint {
                metric: "ideal point",
                point: 0,
            });
        }
        self.ideal = Some(ideal);
        Ok(self)
    }

    /// Runs the method; run `j` (objective `j`, then the compromise last)
    /// draws from a seed derived from `seed` and `j`.
    ///
    /// # Errors
    /// [`BfoError::DimensionMismatch`] if the weights do not match the
    /// problem's objectives, and the errors of [`Bfo::run`].
    pub fn run<P: Problem + ?Sized>(&self, problem: &P, seed: u64) -> Result<IdealPointResult> {
        self.run_with(problem, seed, &Serial, |p, s| self.solver.run(p, s))
    }

    /// The number of solver runs for `objectives` objectives: one per
    /// objective (none when the ideal point was given), then the compromise.
    pub fn runs(&self, objectives: usize) -> usize {
        if self.ideal.is_some() {
            1
        } else {
            objectives + 1
        }
    }

    /// As [`IdealPointMethod::run`], calling `observer` after every
    /// chemotactic generation of every run. [`Generation::index`] starts
    /// again from 1 at each run, in the order of [`IdealPointMethod::runs`]:
    /// objective 0, 1, …, then the compromise; stopping ends only the
    /// current run.
    ///
    /// [`Generation::index`]: crate::Generation::index
    ///
    /// # Errors
    /// As [`IdealPointMethod::run`].
    pub fn run_observed<P: Problem + ?Sized, O: Observer + ?Sized>(
        &self,
        problem: &P,
        seed: u64,
        observer: &mut O,
    ) -> Result<IdealPointResult> {
        let observer = std::cell::RefCell::new(observer);
        self.run_with(problem, seed, &Serial, |p, s| {
            self.solver.run_observed(p, s, &mut **observer.borrow_mut())
        })
    }

    /// As [`IdealPointMethod::run`], each run evaluating on rayon's thread
    /// pool; bit-identical to the serial method.
    ///
    /// # Errors
    /// As [`IdealPointMethod::run`].
    #[cfg(feature = "rayon")]
    pub fn run_parallel<P: Problem + Sync + ?Sized>(
        &self,
        problem: &P,
        seed: u64,
    ) -> Result<IdealPointResult> {
        self.run_with(problem, seed, &crate::executor::Parallel, |p, s| {
            self.solver.run_parallel(p, s)
        })
    }

    /// As [`IdealPointMethod::run_observed`], each run evaluating on rayon's
    /// thread pool; bit-identical to the serial method.
    ///
    /// # Errors
    /// As [`IdealPointMethod::run`].
    #[cfg(feature = "rayon")]
    pub fn run_parallel_observed<P: Problem + Sync + ?Sized, O: Observer + ?Sized>(
        &self,
        problem: &P,
        seed: u64,
        observer: &mut O,
    ) -> Result<IdealPointResult> {
        let observer = std::cell::RefCell::new(observer);
        self.run_with(problem, seed, &crate::executor::Parallel, |p, s| {
            self.solver
                .run_parallel_observed(p, s, &mut **observer.borrow_mut())
        })
    }

    fn run_with<P, E>(
        &self,
        problem: &P,
        seed: u64,
        executor: &E,
        solve: impl Fn(&Adapter<'_, P>, u64) -> Result<crate::solution::BfoResult>,
    ) -> Result<IdealPointResult>
    where
        P: Problem + ?Sized,
        E: Executor<P>,
    {
        let m = problem.objectives();
        let weights = self.weights.as_slice();
        if weights.len() != m {
            return Err(BfoError::DimensionMismatch {
                name: "weights",
                expected: m,
                actual: weights.len(),
            });
        }
        let run_seed = |j: usize| seed ^ (j as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        let mut evaluations = 0;
        let mut invalid_evaluations = 0;
        let mut optima = Vec::new();
        let ideal = match &self.ideal {
            Some(ideal) => ideal.clone(),
            None => {
                let mut ideal = Vec::with_capacity(m);
                for objective in 0..m {
                    let single = Adapter::Single(SingleObjective::of(problem, objective));
                    let result = solve(&single, run_seed(objective))?;
                    evaluations += result.evaluations;
                    invalid_evaluations += result.invalid_evaluations;
                    ideal.push(result.best.value());
                    optima.push(result.best);
                }
                ideal
            }
        };
        let distance_problem = Adapter::Distance(WeightedDistance {
            problem,
            ideal: &ideal,
            weights: &self.weights,
        });
        let result = solve(&distance_problem, run_seed(m))?;
        evaluations += result.evaluations + 1;
        invalid_evaluations += result.invalid_evaluations;
        // Evaluate the compromise once more for all its objectives.
        let mut objectives = vec![0.0; m];
        let mut constraints = vec![0.0; problem.constraints()];
        executor.evaluate(
            problem,
            problem.dimension(),
            &result.best.x,
            &mut objectives,
            &mut constraints,
        );
        let (violation, _) = crate::problem::assess(&objectives, &constraints);
        let distance = result.best.value();
        Ok(IdealPointResult {
            ideal,
            single_objective_optima: optima,
            compromise: Solution {
                x: result.best.x,
                objectives,
                violation,
            },
            distance,
            evaluations,
            invalid_evaluations,
        })
    }
}

/// The weighted distance of eq. 48 as a single-objective problem.
pub(crate) struct WeightedDistance<'a, P: ?Sized> {
    problem: &'a P,
    ideal: &'a [f64],
    weights: &'a Weights,
}

impl<P: Problem + ?Sized> Problem for WeightedDistance<'_, P> {
    fn bounds(&self) -> &crate::Bounds {
        self.problem.bounds()
    }
    fn dimension(&self) -> usize {
        self.problem.dimension()
    }
    fn constraints(&self) -> usize {
        self.problem.constraints()
    }
    fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) {
        with_scratch(self.problem.objectives(), |f| {
            self.problem.evaluate(x, f, constraints);
            objectives[0] = self.weights.distance(f, self.ideal);
        });
    }
}

/// The two derived problems behind one type, so both can go to the same
/// solver call.
pub(crate) enum Adapter<'a, P: ?Sized> {
    Single(SingleObjective<'a, P>),
    Distance(WeightedDistance<'a, P>),
}

impl<P: Problem + ?Sized> Problem for Adapter<'_, P> {
    fn bounds(&self) -> &crate::Bounds {
        match self {
            Adapter::Single(p) => p.bounds(),
            Adapter::Distance(p) => p.bounds(),
        }
    }
    fn dimension(&self) -> usize {
        match self {
            Adapter::Single(p) => p.dimension(),
            Adapter::Distance(p) => p.dimension(),
        }
    }
    fn constraints(&self) -> usize {
        match self {
            Adapter::Single(p) => p.constraints(),
            Adapter::Distance(p) => p.constraints(),
        }
    }
    fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) {
        match self {
            Adapter::Single(p) => p.evaluate(x, objectives, constraints),
            Adapter::Distance(p) => p.evaluate(x, objectives, constraints),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Bounds;

    #[test]
    fn weights_must_sum_to_one() {
        assert_eq!(
            Weights::new(vec![0.2, 0.2]),
            Err(BfoError::WeightsDoNotSumToOne { sum: 0.4 })
        );
        assert!(Weights::new(vec![f64::NAN, 1.0]).is_err());
        assert!(Weights::new(vec![1.0 / 3.0; 3]).is_ok());
    }

    #[test]
    fn weighted_distance_matches_eq_48() {
        struct Two(Bounds);
        impl Problem for Two {
            fn bounds(&self) -> &Bounds {
                &self.0
            }
            fn objectives(&self) -> usize {
                2
            }
            fn evaluate(&self, x: &[f64], f: &mut [f64], _g: &mut [f64]) {
                f[0] = x[0];
                f[1] = 2.0 * x[0];
            }
        }
        let p = Two(Bounds::uniform(1, 0.0, 10.0).unwrap());
        let weights = Weights::new(vec![0.25, 0.75]).unwrap();
        let d = WeightedDistance {
            problem: &p,
            ideal: &[1.0, 0.0],
            weights: &weights,
        };
        let mut f = [0.0];
        d.evaluate(&[3.0], &mut f, &mut []);
        // √(0.25·(3 − 1)² + 0.75·(6 − 0)²) = √(1 + 27) = √28.
        assert!((f[0] - 28.0_f64.sqrt()).abs() < 1e-15);
    }
    #[test]
    fn the_observer_sees_every_generation_of_every_run() {
        struct TwoParabolas(Bounds);
        impl Problem for TwoParabolas {
            fn bounds(&self) -> &Bounds {
                &self.0
            }
            fn objectives(&self) -> usize {
                2
            }
            fn evaluate(&self, x: &[f64], f: &mut [f64], _g: &mut [f64]) {
                f[0] = x[0] * x[0];
                f[1] = (x[0] - 2.0) * (x[0] - 2.0);
            }
        }
        let problem = TwoParabolas(Bounds::uniform(1, -5.0, 5.0).unwrap());
        let solver = Bfo::builder()
            .population(6)
            .max_evaluations(600)
            .build()
            .unwrap();
        let method = IdealPointMethod::new(solver, Weights::new(vec![0.5, 0.5]).unwrap());
        let mut starts = 0;
        let mut last_evaluations = Vec::new();
        let mut previous = 0;
        let observed = method
            .run_observed(&problem, 4, &mut |g: &crate::Generation<'_>| {
                if g.index == 1 {
                    starts += 1;
                    if previous > 0 {
                        last_evaluations.push(previous);
                    }
                }
                previous = g.evaluations;
                crate::Control::Continue
            })
            .unwrap();
        last_evaluations.push(previous);
        assert_eq!(starts, method.runs(2));
        // The runs' evaluations, plus the compromise's extra evaluation.
        let total: usize = last_evaluations.iter().sum();
        assert_eq!(total + 1, observed.evaluations);
        // Observing changes nothing.
        assert_eq!(observed, method.run(&problem, 4).unwrap());
    }
}
