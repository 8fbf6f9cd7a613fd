//! Integrators for the small, fixed-size ODE systems of ship-roll simulation.
//!
//! The problem is a trait the user implements, [`OdeSystem`], writing the
//! right-hand side of `y' = f(t, y)` into a caller-provided buffer; states are
//! nalgebra [`SVector`]s, so no integrator allocates per step. The solvers
//! are small settings structs behind one trait, [`Integrator`]:
//!
//! - [`Rk4`]: the classic fourth-order Runge–Kutta method with a fixed step
//!   (the seed paper's method, its printed typos corrected);
//! - [`DormandPrince`]: adaptive Dormand–Prince 5(4) with PI step-size
//!   control, automatic initial step and fourth-order dense output.
//!
//! What the caller sees is kept apart from the solver: an [`Observer`] is
//! shown the solution at the times an [`Output`] selects (every step, or a
//! fixed grid such as every 0.01 s, interpolated inside steps), and
//! [`Event`]s — sign changes of a function g(t, y), terminal or not — are
//! located on the continuous extension to a set tolerance. Every failure is
//! an [`OdeError`]: a bad setting, a right-hand side returning NaN (with its
//! time and component), a step limit. A NaN trajectory is never returned as
//! a success.
//!
//! # Example
//! A damped oscillator `x'' + 2ζω x' + ω² x = 0`, sampled every 0.1 s, and
//! stopped when `x` first falls through zero:
//! ```
//! use gyrostab_ode::{
//!     Direction, DormandPrince, Integrator, Output, SVector, Stop, TimeSpan, Trajectory,
//!     ZeroCrossing,
//! };
//!
//! let (omega, zeta) = (2.0_f64, 0.1_f64);
//! let oscillator = move |_t: f64, y: &SVector<f64, 2>, dy: &mut SVector<f64, 2>| {
//!     dy[0] = y[1];
//!     dy[1] = -2.0 * zeta * omega * y[1] - omega * omega * y[0];
//! };
//! let first_zero = ZeroCrossing::new(|_t, y: &SVector<f64, 2>| y[0]).direction(Direction::Falling);
//!
//! let solver = DormandPrince::builder().rtol(1e-10).atol(1e-12).build()?;
//! let mut samples = Trajectory::default();
//! let outcome = solver.integrate(
//!     &oscillator,
//!     TimeSpan::new(0.0, 10.0)?,
//!     SVector::from([1.0, 0.0]),
//!     Output::grid(0.1)?,
//!     &mut samples,
//!     &[&first_zero],
//! )?;
//!
//! // x(t) = e^(−ζωt) (cos ω_d t + ζ/√(1−ζ²) sin ω_d t) first vanishes at
//! // ω_d t = π − atan(√(1−ζ²)/ζ)... written out: tan(ω_d t) = −√(1−ζ²)/ζ.
//! let omega_d = omega * (1.0 - zeta * zeta).sqrt();
//! let expected = (std::f64::consts::PI - ((1.0 - zeta * zeta).sqrt() / zeta).atan()) / omega_d;
//! assert_eq!(outcome.stop, Stop::TerminalEvent { index: 0 });
//! assert!((outcome.t - expected).abs() < 1e-9);
//! assert_eq!(samples.len(), 1 + (expected / 0.1) as usize);
//! # Ok::<(), gyrostab_ode::OdeError>(())
//! ```

mod dopri;
mod driver;
mod ensemble;
mod error;
mod event;
mod integrator;
mod observer;
mod outcome;
mod rk4;
mod span;
mod system;

pub use dopri::{DormandPrince, DormandPrinceBuilder};
pub use ensemble::{EnsembleRk4, EnsembleSystem, LaneObserver, Lanes, lane_of};
pub use error::{OdeError, Result};
pub use event::{Direction, Event, EventHit, ZeroCrossing};
pub use integrator::Integrator;
pub use nalgebra::SVector;
pub use observer::{Observer, Trajectory};
pub use outcome::{Outcome, Stats, Stop};
pub use rk4::Rk4;
pub use span::{Output, TimeSpan};
pub use system::OdeSystem;
