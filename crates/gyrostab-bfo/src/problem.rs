//! The problem a user hands to the optimisers.

use crate::bounds::Bounds;
use crate::error::{BfoError, Result};

/// An optimisation problem: minimise one or more objectives over a box,
/// subject to inequality constraints `g_k(x) ≤ 0`.
///
/// The optimisers call [`Problem::evaluate`] once per candidate and count
/// those calls: the evaluation is the unit of every budget. An objective
/// that comes back NaN or infinite, or a constraint that comes back NaN,
/// marks the candidate *invalid*: it is treated as infeasible with an
/// infinite violation, counted in the result, and never reported as a best
/// value or archived beside valid points.
///
/// ```
/// use gyrostab_bfo::{Bounds, Problem};
///
/// /// Minimise x² + y² subject to x + y ≥ 1, written g = 1 − x − y ≤ 0.
/// struct Disk {
///     bounds: Bounds,
/// }
///
/// impl Problem for Disk {
///     fn bounds(&self) -> &Bounds {
///         &self.bounds
///     }
///     fn constraints(&self) -> usize {
///         1
///     }
///     fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) {
///         objectives[0] = x[0] * x[0] + x[1] * x[1];
///         constraints[0] = 1.0 - x[0] - x[1];
///     }
/// }
///
/// let disk = Disk { bounds: Bounds::uniform(2, -2.0, 2.0)? };
/// let (mut f, mut g) = ([0.0], [0.0]);
/// disk.evaluate(&[0.5, 0.5], &mut f, &mut g);
/// assert!((f[0] - 0.5).abs() < 1e-15 && g[0].abs() < 1e-15);
/// # Ok::<(), gyrostab_bfo::BfoError>(())
/// ```
pub trait Problem {
    /// The search box.
    fn bounds(&self) -> &Bounds;

    /// Number of decision variables; must equal `bounds().dimension()`
    /// (the solvers check it).
    fn dimension(&self) -> usize {
        self.bounds().dimension()
    }

    /// Number of objectives, all minimised. One by default.
    fn objectives(&self) -> usize {
        1
    }

    /// Number of inequality constraints `g_k(x) ≤ 0`. None by default.
    fn constraints(&self) -> usize {
        0
    }

    /// Writes the objectives of `x` into `objectives` (length
    /// [`Problem::objectives`]) and the constraint values into `constraints`
    /// (length [`Problem::constraints`]; positive means violated).
    fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]);
}

impl<P: Problem + ?Sized> Problem for &P {
    fn bounds(&self) -> &Bounds {
        (**self).bounds()
    }
    fn dimension(&self) -> usize {
        (**self).dimension()
    }
    fn objectives(&self) -> usize {
        (**self).objectives()
    }
    fn constraints(&self) -> usize {
        (**self).constraints()
    }
    fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) {
        (**self).evaluate(x, objectives, constraints)
    }
}

/// A single-objective, unconstrained problem from a closure `f(x) -> f64`.
///
/// ```
/// use gyrostab_bfo::{Bounds, FnProblem, Problem};
/// let p = FnProblem::new(Bounds::uniform(3, -1.0, 1.0)?, |x: &[f64]| x.iter().sum());
/// let mut f = [0.0];
/// p.evaluate(&[0.1, 0.2, 0.3], &mut f, &mut []);
/// assert!((f[0] - 0.6).abs() < 1e-15);
/// # Ok::<(), gyrostab_bfo::BfoError>(())
/// ```
#[derive(Debug, Clone)]
pub struct FnProblem<F> {
    bounds: Bounds,
    function: F,
}

impl<F: Fn(&[f64]) -> f64> FnProblem<F> {
    /// Wraps `function` over `bounds`.
    pub fn new(bounds: Bounds, function: F) -> Self {
        Self { bounds, function }
    }
}

impl<F: Fn(&[f64]) -> f64> Problem for FnProblem<F> {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64], objectives: &mut [f64], _constraints: &mut [f64]) {
        objectives[0] = (self.function)(x);
    }
}

/// Total constraint violation `Σ max(0, g_k)` of one evaluation, and
/// whether the evaluation is invalid (an objective NaN or infinite, or a
/// constraint NaN). An invalid evaluation gets an infinite violation, so
/// that Deb's feasibility rules rank it below every valid point.
pub(crate) fn assess(objectives: &[f64], constraints: &[f64]) -> (f64, bool) {
    let invalid =
        objectives.iter().any(|f| !f.is_finite()) || constraints.iter().any(|g| g.is_nan());
    if invalid {
        return (f64::INFINITY, true);
    }
    // A fold from +0.0: an empty f64 sum is −0.0.
    let violation = constraints.iter().fold(0.0, |total, g| total + g.max(0.0));
    (violation, false)
}

/// One objective of a multi-objective problem, seen as a single-objective
/// problem with the same bounds and constraints (the ideal-point method
/// solves each in turn; a user may minimise one objective the same way).
///
/// ```
/// use gyrostab_bfo::{problems::Zdt, Problem, SingleObjective};
/// let zdt1 = Zdt::zdt1(3)?;
/// let second = SingleObjective::new(&zdt1, 1)?;
/// let (mut all, mut one) = ([0.0; 2], [0.0]);
/// zdt1.evaluate(&[0.2, 0.5, 0.5], &mut all, &mut []);
/// second.evaluate(&[0.2, 0.5, 0.5], &mut one, &mut []);
/// assert_eq!(one[0].to_bits(), all[1].to_bits());
/// assert!(SingleObjective::new(&zdt1, 2).is_err());
/// # Ok::<(), gyrostab_bfo::BfoError>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct SingleObjective<'a, P: ?Sized> {
    problem: &'a P,
    objective: usize,
}

impl<'a, P: Problem + ?Sized> SingleObjective<'a, P> {
    /// Objective `objective` (from 0) of `problem`.
    ///
    /// # Errors
    /// [`BfoError::InvalidSetting`] naming `objective` if the problem has
    /// no such objective.
    pub fn new(problem: &'a P, objective: usize) -> Result<Self> {
        if objective >= problem.objectives() {
            return Err(BfoError::InvalidSetting {
                name: "objective",
                value: objective as f64,
                expected: "an index below the problem's number of objectives",
            });
        }
        Ok(Self { problem, objective })
    }

    /// Unchecked, for callers that loop over the problem's own objectives.
    pub(crate) fn of(problem: &'a P, objective: usize) -> Self {
        Self { problem, objective }
    }
}

impl<P: Problem + ?Sized> Problem for SingleObjective<'_, P> {
    fn bounds(&self) -> &Bounds {
        self.problem.bounds()
    }
    fn dimension(&self) -> usize {
        self.problem.dimension()
    }
    fn constraints(&self) -> usize {
        self.problem.constraints()
    }
    fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) {
        with_scratch(self.problem.objectives(), |all| {
            self.problem.evaluate(x, all, constraints);
            objectives[0] = all[self.objective];
        });
    }
}

/// Calls `f` with a zeroed scratch slice of length `n`, on the stack for
/// the usual few objectives.
pub(crate) fn with_scratch<R>(n: usize, f: impl FnOnce(&mut [f64]) -> R) -> R {
    const STACK: usize = 8;
    if n <= STACK {
        let mut buffer = [0.0; STACK];
        f(&mut buffer[..n])
    } else {
        let mut buffer = vec![0.0; n];
        f(&mut buffer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn violation_sums_positive_parts() {
        assert_eq!(assess(&[1.0], &[-1.0, 0.5, 2.0]), (2.5, false));
        assert_eq!(assess(&[1.0], &[]), (0.0, false));
        assert_eq!(assess(&[1.0], &[f64::NEG_INFINITY]), (0.0, false));
        assert_eq!(assess(&[1.0], &[f64::INFINITY]), (f64::INFINITY, false));
    }

    #[test]
    fn nan_or_infinite_objective_and_nan_constraint_are_invalid() {
        assert_eq!(assess(&[f64::NAN], &[]), (f64::INFINITY, true));
        assert_eq!(assess(&[0.0, f64::INFINITY], &[]), (f64::INFINITY, true));
        assert_eq!(assess(&[0.0], &[f64::NAN]), (f64::INFINITY, true));
    }
}
