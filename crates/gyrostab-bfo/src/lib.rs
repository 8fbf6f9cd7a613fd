//! Bacterial foraging optimisation (Passino 2002), single- and
//! multi-objective, with test problems and quality metrics.
//!
//! A general optimiser with no domain knowledge. The problem is a trait the
//! user implements, [`Problem`]: a box of [`Bounds`], one or more
//! objectives written into an output slice, inequality constraints
//! `g(x) ≤ 0`; a closure is enough for one objective. The solvers are
//! structs built from checked settings with Passino's defaults:
//!
//! - [`Bfo`]: one objective under constraints, every operator of Passino's
//!   algorithm — chemotaxis (a tumble, then a swim of up to N_s steps while
//!   improving), swarming (cell-to-cell attraction and repulsion),
//!   reproduction (the healthier half splits), elimination–dispersal with
//!   probability P_ed — with a fixed, a linearly decreasing (Niu et al.
//!   2010) or a fitness-adaptive (Dasgupta et al. 2009) step;
//! - [`ParetoBfo`]: several objectives, Pareto dominance in place of a
//!   scalar cost, health from non-domination rank and an external archive
//!   truncated by crowding distance, which the run returns;
//! - [`IdealPointMethod`]: the seed paper's eq. 47–48, the weighted distance
//!   to the ideal point formed by single-objective optima.
//!
//! Constraints are handled by Deb's feasibility rules ([`feasibility`]):
//! no penalty weight to tune. A step leaving the box is clamped or
//! reflected ([`BoundHandling`]). An objective returning NaN makes its point
//! infeasible; such evaluations are counted and never reported as a best
//! value. A run stops on an evaluation budget — the evaluation is the unit
//! of every budget — or a target value, and an [`Observer`] sees every
//! generation. With the `rayon` feature, `run_parallel` evaluates each stage
//! of the colony on a thread pool, bit-identical to the serial run for the
//! same seed; with `serde`, settings and results serialise.
//!
//! [`problems`] holds Sphere, Rastrigin, Rosenbrock, Ackley, Griewank, ZDT1–4,
//! ZDT6, DTLZ1 and DTLZ2 with their optima and fronts; [`metrics`] holds
//! hypervolume (exact in 2-D and 3-D), IGD, IGD+ and spread.
//!
//! # Passino's symbols
//!
//! | Passino (2002) | seed paper | here |
//! | --- | --- | --- |
//! | S, number of bacteria | N_p | [`BfoSettings::population`] |
//! | N_c, chemotactic steps | N_c | [`BfoSettings::chemotactic_steps`] |
//! | N_s, swim length | N_ϵ | [`BfoSettings::swim_length`] |
//! | N_re, reproduction steps | N_r | [`BfoSettings::reproduction_steps`] |
//! | N_ed, elimination–dispersal events | N_ed | [`BfoSettings::elimination_steps`] |
//! | p_ed | P_ed (P_ad) | [`BfoSettings::elimination_probability`] |
//! | C(i), run length unit | C(i) | [`BfoSettings::step`], in box widths |
//! | Δ(i), tumble direction | Δ(i) | [`Tumble`] |
//! | J_cc, cell-to-cell term | — | [`Swarming`] |
//! | J_health, accumulated cost | — | health, see [`Bfo`] |
//!
//! # Examples
//!
//! Rastrigin in five variables:
//! ```
//! use gyrostab_bfo::{problems::Rastrigin, Bfo, MoveRule, Tumble};
//! let tumble = Tumble::Differential { line_probability: 0.3 };
//! let bfo = Bfo::builder().population(20).tumble(tumble).moves(MoveRule::Greedy).max_evaluations(20_000).build()?;
//! let result = bfo.run(&Rastrigin::new(5)?, 1)?;
//! assert!(result.best.value() < 1e-6, "{}", result.best.value());
//! # Ok::<(), gyrostab_bfo::BfoError>(())
//! ```
//!
//! The ZDT1 front in 30 variables, with its hypervolume against the exact
//! front's (1.1² − 1/3):
//! ```
//! use gyrostab_bfo::{metrics, problems::Zdt, Lifetime, ParetoBfo};
//!
//! let zdt1 = Zdt::zdt1(30)?;
//! let bfo = ParetoBfo::builder()
//!     .max_evaluations(25_000)
//!     .lifetime(Lifetime::BudgetShare)
//!     .build()?;
//! let front = bfo.run(&zdt1, 1)?.front();
//! let hv = metrics::hypervolume(&front, &[1.1, 1.1])?;
//! assert!(hv > 0.97 * zdt1.front_hypervolume([1.1, 1.1]), "{hv}");
//! let igd = metrics::igd(&front, &zdt1.pareto_front(1000))?;
//! assert!(igd < 0.01, "{igd}");
//! # Ok::<(), gyrostab_bfo::BfoError>(())
//! ```
//!
//! A constrained problem: minimise `(x − 2)² + (y − 1)²` subject to
//! `x² ≤ y` and `x + y ≤ 2`. The unconstrained minimum (2, 1) is infeasible;
//! the constrained one is (1, 1), on both constraints.
//! ```
//! use gyrostab_bfo::{Bfo, Bounds, MoveRule, Problem, StepSize, Tumble};
//!
//! struct Constrained {
//!     bounds: Bounds,
//! }
//!
//! impl Problem for Constrained {
//!     fn bounds(&self) -> &Bounds {
//!         &self.bounds
//!     }
//!     fn constraints(&self) -> usize {
//!         2
//!     }
//!     fn evaluate(&self, x: &[f64], f: &mut [f64], g: &mut [f64]) {
//!         f[0] = (x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2);
//!         g[0] = x[0] * x[0] - x[1]; // x² − y ≤ 0
//!         g[1] = x[0] + x[1] - 2.0; //  x + y − 2 ≤ 0
//!     }
//! }
//!
//! let problem = Constrained { bounds: Bounds::uniform(2, -3.0, 3.0)? };
//! let bfo = Bfo::builder()
//!     .population(20)
//!     .tumble(Tumble::Differential { line_probability: 0.3 })
//!     .moves(MoveRule::Greedy)
//!     .step(StepSize::Constant(0.01))
//!     .max_evaluations(10_000)
//!     .build()?;
//! let result = bfo.run(&problem, 5)?;
//! assert!(result.best.feasible());
//! assert!((result.best.x[0] - 1.0).abs() < 1e-3 && (result.best.x[1] - 1.0).abs() < 1e-3);
//! assert!((result.best.value() - 1.0).abs() < 1e-3);
//! # Ok::<(), gyrostab_bfo::BfoError>(())
//! ```

mod bounds;
mod error;
mod executor;
pub mod feasibility;
mod foraging;
mod ideal_point;
pub mod metrics;
mod observer;
mod pareto;
mod problem;
pub mod problems;
mod settings;
mod single;
mod solution;

pub use bounds::{BoundHandling, Bounds};
pub use error::{BfoError, Result};
pub use ideal_point::{IdealPointMethod, IdealPointResult, Weights};
pub use observer::{Control, Generation, NoObserver, Observer};
pub use pareto::{ParetoBfo, ParetoSettings};
pub use problem::{FnProblem, Problem, SingleObjective};
pub use settings::{BfoSettings, Lifetime, MoveRule, StepSize, Swarming, Tumble};
pub use single::Bfo;
pub use solution::{BfoResult, ParetoResult, Solution, Stop};
