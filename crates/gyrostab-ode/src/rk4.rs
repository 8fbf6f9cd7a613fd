//! The classic fourth-order Runge–Kutta method with a fixed step.

use nalgebra::SVector;

use crate::driver::{AcceptedStep, Driver, check_initial_state, evaluate};
use crate::error::{OdeError, Result, check_step, check_tolerance};
use crate::event::Event;
use crate::integrator::Integrator;
use crate::observer::Observer;
use crate::outcome::{Outcome, Stats, Stop};
use crate::span::{Output, TimeSpan};
use crate::system::OdeSystem;

/// Classic RK4 (Kutta 1901; Hairer, Nørsett & Wanner, *Solving ODEs I*,
/// table II.1.2) with a fixed step `h`.
///
/// This is the method of the seed paper's eq. 26–27 and 32–33 written
/// correctly: every stage uses its own predecessor, and the fourth stage
/// takes a full step `h`.
///
/// The last step is shortened to end exactly on `t_end`. Output times and
/// events inside a step are evaluated by an RK4 step of the needed length
/// from the step's start, which keeps them fourth-order accurate.
///
/// On x86-64 CPUs with AVX2 and FMA (detected at run time, no compiler flag
/// needed) the integration loop, and the right-hand side inlined into it, is
/// compiled for those instructions and combines the stages with fused
/// multiply-adds; elsewhere, or with [`Rk4::portable`], it runs the portable
/// code of the build target. The two agree to round-off, and each gives the
/// same bits on every run.
///
/// # Example
/// ```
/// use gyrostab_ode::{Integrator, Rk4, SVector, TimeSpan};
///
/// // y' = -y, y(0) = 1: y(1) = 1/e.
/// let decay = |_t: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>| dy[0] = -y[0];
/// let outcome = Rk4::new(0.01)?.solve(&decay, TimeSpan::new(0.0, 1.0)?, SVector::from([1.0]))?;
/// assert!((outcome.y[0] - (-1.0f64).exp()).abs() < 1e-9);
/// assert_eq!(outcome.stats.accepted_steps, 100);
/// # Ok::<(), gyrostab_ode::OdeError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rk4 {
    step: f64,
    event_tolerance: f64,
    max_steps: usize,
    portable: bool,
}

impl Rk4 {
    /// Default limit on the number of steps of one integration.
    pub const DEFAULT_MAX_STEPS: usize = 100_000_000;
    /// Default tolerance, in time, of event location.
    pub const DEFAULT_EVENT_TOLERANCE: f64 = 1e-12;

    /// RK4 with step `step`; an error unless it is positive and finite.
    pub fn new(step: f64) -> Result<Self> {
        Ok(Self {
            step: check_step("step", step)?,
            event_tolerance: Self::DEFAULT_EVENT_TOLERANCE,
            max_steps: Self::DEFAULT_MAX_STEPS,
            portable: false,
        })
    }

    /// Keeps to the portable instructions of the build target, never the
    /// fused multiply-adds chosen at run time (see [`Rk4::uses_fused_arithmetic`]):
    /// the same results on every machine of the target architecture, not
    /// only on the same machine.
    pub fn portable(mut self) -> Self {
        self.portable = true;
        self
    }

    /// Whether this integrator's steps run on this machine with fused
    /// multiply-adds and 256-bit vectors (x86-64 with AVX2 and FMA, detected at
    /// run time), or on the portable path. The two agree to round-off; each
    /// is deterministic on its own.
    pub fn uses_fused_arithmetic(&self) -> bool {
        !self.portable && fused_arithmetic_available()
    }

    /// Sets the tolerance, in time, to which events are located.
    pub fn with_event_tolerance(mut self, tolerance: f64) -> Result<Self> {
        self.event_tolerance = check_tolerance("event_tolerance", tolerance)?;
        Ok(self)
    }

    /// Sets the largest number of steps one integration may take.
    pub fn with_max_steps(mut self, max_steps: usize) -> Result<Self> {
        if max_steps == 0 {
            return Err(OdeError::InvalidSetting {
                name: "max_steps",
                value: 0.0,
                expected: "at least 1",
            });
        }
        self.max_steps = max_steps;
        Ok(self)
    }

    /// The fixed step.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// Number of steps this integrator takes over `span`, the last one
    /// shortened to end on `t_end`.
    pub fn step_count(&self, span: TimeSpan) -> usize {
        // A span that is a whole number of steps up to round-off takes that
        // number, not one more sliver step.
        let ratio = span.duration() / self.step;
        ((ratio * (1.0 - 1e-12)).ceil() as usize).max(1)
    }
}

/// A stage evaluation of [`rk4_step`]: the right-hand side, checked (any
/// closure) or not ([`Unchecked`]).
trait Stage<const N: usize> {
    /// `f(t, y)`, or the error of a failed check.
    fn at(&mut self, t: f64, y: &SVector<f64, N>) -> Result<SVector<f64, N>>;
}

impl<const N: usize, F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>>> Stage<N> for F {
    #[inline(always)]
    fn at(&mut self, t: f64, y: &SVector<f64, N>) -> Result<SVector<f64, N>> {
        self(t, y)
    }
}

/// The unchecked right-hand side as a stage of the hot loop, always
/// inlined: a closure called for three stages is often kept out of line
/// when the right-hand side is large (a coupled simulation's), and its call
/// and spills then cost as much as the arithmetic (about 20 % of a 150 s
/// double-gyro simulation). Written out instead as bare calls in one
/// function, the stages let the compiler hoist a small system's time-only
/// work (the three `sin(ωt)` of a step) ahead of them, and that step took
/// about 10 % longer; through this method it keeps the order of the stages.
struct Unchecked<'a, S: ?Sized>(&'a S);

impl<const N: usize, S: OdeSystem<N> + ?Sized> Stage<N> for Unchecked<'_, S> {
    #[inline(always)]
    fn at(&mut self, t: f64, y: &SVector<f64, N>) -> Result<SVector<f64, N>> {
        Ok(unchecked(self.0, t, y))
    }
}

/// How a step combines its stages: `y + h·k` in two roundings, or in one
/// (a fused multiply-add, where the CPU has it).
pub(crate) trait Arithmetic {
    /// `y + h·k`, component by component.
    fn add_scaled<const N: usize>(
        y: &SVector<f64, N>,
        h: f64,
        k: &SVector<f64, N>,
    ) -> SVector<f64, N>;
}

/// The portable path: a multiplication, then an addition.
pub(crate) struct Separate;

impl Arithmetic for Separate {
    #[inline(always)]
    fn add_scaled<const N: usize>(
        y: &SVector<f64, N>,
        h: f64,
        k: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        y + k * h
    }
}

/// The fast path: one fused multiply-add per component. Only instantiated
/// inside a function compiled for FMA; elsewhere `mul_add` would be a call
/// into a software fallback.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(crate) struct Fused;

impl Arithmetic for Fused {
    #[inline(always)]
    fn add_scaled<const N: usize>(
        y: &SVector<f64, N>,
        h: f64,
        k: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        SVector::from_fn(|index, _| k[index].mul_add(h, y[index]))
    }
}

/// One RK4 step of length `h` from `(t, y)` whose first stage `k1` is known.
/// `evaluate` is the right-hand side, checked or not.
#[inline(always)]
fn rk4_step<const N: usize, A: Arithmetic>(
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    mut evaluate: impl Stage<N>,
) -> Result<SVector<f64, N>> {
    let half = 0.5 * h;
    let k2 = evaluate.at(t + half, &A::add_scaled(y, half, k1))?;
    let k3 = evaluate.at(t + half, &A::add_scaled(y, half, &k2))?;
    let k4 = evaluate.at(t + h, &A::add_scaled(y, h, &k3))?;
    let middle = A::add_scaled(k1, 2.0, &(k2 + k3));
    Ok(A::add_scaled(y, h / 6.0, &(middle + k4)))
}

/// Whether this machine runs the fused path: x86-64 with AVX2 and FMA
/// (detected once and cached by the standard library).
pub(crate) fn fused_arithmetic_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The right-hand side without the finiteness check, for the hot loop: a
/// non-finite stage always makes the step's result non-finite, which is
/// checked once per step.
#[inline(always)]
fn unchecked<const N: usize, S: OdeSystem<N> + ?Sized>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
) -> SVector<f64, N> {
    let mut dy = SVector::<f64, N>::zeros();
    system.rhs(t, y, &mut dy);
    dy
}

/// Redoes a step whose result was not finite with every stage checked, to
/// name the time and component where the right-hand side failed; if every
/// stage was finite, the state itself overflowed.
#[cold]
fn diagnose<const N: usize, S: OdeSystem<N> + ?Sized>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    h: f64,
    y_next: &SVector<f64, N>,
) -> OdeError {
    let mut evaluations = 0;
    let checked =
        |time: f64, state: &SVector<f64, N>| match state.iter().position(|v| !v.is_finite()) {
            Some(component) => Err(OdeError::NonFiniteState {
                t: time,
                component,
                value: state[component],
            }),
            None => evaluate(system, time, state, &mut evaluations),
        };
    let mut checked = checked;
    let failure = checked(t, y).and_then(|k1| rk4_step::<N, Separate>(t, y, &k1, h, &mut checked));
    match failure {
        Err(error) => error,
        Ok(_) => {
            let component = y_next.iter().position(|v| !v.is_finite()).unwrap_or(0);
            OdeError::NonFiniteState {
                t: t + h,
                component,
                value: y_next[component],
            }
        }
    }
}

impl Integrator for Rk4 {
    fn integrate<const N: usize, S, O>(
        &self,
        system: &S,
        span: TimeSpan,
        y0: SVector<f64, N>,
        output: Output,
        observer: &mut O,
        events: &[&dyn Event<N>],
    ) -> Result<Outcome<N>>
    where
        S: OdeSystem<N> + ?Sized,
        O: Observer<N> + ?Sized,
    {
        #[cfg(target_arch = "x86_64")]
        if self.uses_fused_arithmetic() {
            // SAFETY: AVX2 and FMA were detected on this CPU just now.
            return unsafe { integrate_fused(self, system, span, y0, output, observer, events) };
        }
        integrate_steps::<N, S, O, Separate>(self, system, span, y0, output, observer, events)
    }
}

/// [`integrate_steps`] compiled for AVX2 and FMA: the right-hand side, which
/// is generic and inlined into the loop, is compiled with them too.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn integrate_fused<const N: usize, S, O>(
    rk4: &Rk4,
    system: &S,
    span: TimeSpan,
    y0: SVector<f64, N>,
    output: Output,
    observer: &mut O,
    events: &[&dyn Event<N>],
) -> Result<Outcome<N>>
where
    S: OdeSystem<N> + ?Sized,
    O: Observer<N> + ?Sized,
{
    integrate_steps::<N, S, O, Fused>(rk4, system, span, y0, output, observer, events)
}

/// The integration loop, for either arithmetic.
#[inline(always)]
fn integrate_steps<const N: usize, S, O, A>(
    rk4: &Rk4,
    system: &S,
    span: TimeSpan,
    y0: SVector<f64, N>,
    output: Output,
    observer: &mut O,
    events: &[&dyn Event<N>],
) -> Result<Outcome<N>>
where
    S: OdeSystem<N> + ?Sized,
    O: Observer<N> + ?Sized,
    A: Arithmetic,
{
    check_initial_state(&y0)?;
    let steps = rk4.step_count(span);
    if steps > rk4.max_steps {
        return Err(OdeError::StepCountExceeded {
            max_steps: rk4.max_steps,
            t: span.t0(),
        });
    }
    let mut stats = Stats::default();
    let mut driver = Driver::start(span, &y0, output, observer, events, rk4.event_tolerance)?;
    let mut t = span.t0();
    let mut y = y0;
    for index in 1..=steps {
        let t_next = if index == steps {
            span.t_end()
        } else {
            span.t0() + index as f64 * rk4.step
        };
        let h = t_next - t;
        let k1 = unchecked(system, t, &y);
        let y_next = rk4_step::<N, A>(t, &y, &k1, h, Unchecked(system))?;
        stats.rhs_evaluations += 4;
        if !y_next.iter().all(|v| v.is_finite()) {
            return Err(diagnose(system, t, &y, h, &y_next));
        }
        stats.accepted_steps += 1;
        let step = AcceptedStep {
            t_start: t,
            t_end: t_next,
            y_end: y_next,
        };
        let evaluations = &mut stats.rhs_evaluations;
        let terminal = driver.on_step(&step, |time| {
            rk4_step::<N, A>(
                t,
                &y,
                &k1,
                time - t,
                |stage_time: f64, state: &SVector<f64, N>| {
                    evaluate(system, stage_time, state, evaluations)
                },
            )
        })?;
        if let Some(hit) = terminal {
            return Ok(Outcome {
                t: hit.t,
                y: hit.y,
                stop: Stop::TerminalEvent { index: hit.index },
                events: driver.hits,
                stats,
            });
        }
        t = t_next;
        y = y_next;
    }
    Ok(Outcome {
        t,
        y,
        stop: Stop::Completed,
        events: driver.hits,
        stats,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_steps() {
        for bad in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                Rk4::new(bad),
                Err(OdeError::InvalidStep { name: "step", .. })
            ));
        }
        assert!(Rk4::new(0.1).unwrap().with_max_steps(0).is_err());
        assert!(Rk4::new(0.1).unwrap().with_event_tolerance(-1.0).is_err());
    }

    #[test]
    fn step_count_is_exact_for_whole_spans() {
        let rk4 = Rk4::new(0.01).unwrap();
        assert_eq!(rk4.step_count(TimeSpan::new(0.0, 150.0).unwrap()), 15_000);
        assert_eq!(rk4.step_count(TimeSpan::new(0.0, 150.005).unwrap()), 15_001);
        assert_eq!(rk4.step_count(TimeSpan::new(0.0, 0.001).unwrap()), 1);
    }

    #[test]
    fn step_limit_is_an_error() {
        let rk4 = Rk4::new(1e-3).unwrap().with_max_steps(10).unwrap();
        let decay = |_t: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>| dy[0] = -y[0];
        let result = rk4.solve(
            &decay,
            TimeSpan::new(0.0, 1.0).unwrap(),
            SVector::from([1.0]),
        );
        assert!(matches!(
            result,
            Err(OdeError::StepCountExceeded { max_steps: 10, .. })
        ));
    }

    /// The seed paper's roll system with a double gyro (eq. 30–31), driven
    /// by a regular moment: non-linear through `cos β`, and long enough for
    /// round-off to accumulate.
    fn paper_system(t: f64, y: &SVector<f64, 4>, dy: &mut SVector<f64, 4>) {
        let cos_precession = y[2].cos();
        dy[0] = y[1];
        dy[1] = -0.286 * y[1] - 8.17 * y[0] + 1.47 * (2.86 * t).sin()
            - 2.0 * 565.0 * y[3] * cos_precession / 3600.0;
        dy[2] = y[3];
        dy[3] = (565.0 * y[1] * cos_precession - 50.0 * y[3]) / 0.6;
    }

    #[test]
    fn fused_and_portable_paths_agree_to_round_off() {
        let span = TimeSpan::new(0.0, 150.0).unwrap();
        let fast = Rk4::new(0.01).unwrap();
        let portable = fast.portable();
        assert!(!portable.uses_fused_arithmetic());
        let mut fast_trajectory = crate::Trajectory::default();
        let mut portable_trajectory = crate::Trajectory::default();
        let y0 = SVector::from([0.1, 0.0, 0.0, 0.0]);
        for (rk4, trajectory) in [
            (fast, &mut fast_trajectory),
            (portable, &mut portable_trajectory),
        ] {
            rk4.integrate(&paper_system, span, y0, Output::EveryStep, trajectory, &[])
                .unwrap();
        }
        assert_eq!(fast_trajectory.len(), 15_001);
        let mut largest = 0.0_f64;
        for (a, b) in fast_trajectory
            .states
            .iter()
            .zip(portable_trajectory.states.iter())
        {
            for (x, y) in a.iter().zip(b.iter()) {
                largest = largest.max((x - y).abs() / (1e-3 + y.abs()));
            }
        }
        // Round-off: each step rounds once less on the fused path; over
        // 15,000 steps of a damped system that stays near 1e-13.
        assert!(largest < 1e-11, "paths differ by {largest:e}");
        if fast.uses_fused_arithmetic() {
            // The fast path really is another computation, not the same one.
            assert!(largest > 0.0, "fused path gave the portable bits");
        }
    }

    #[test]
    fn each_path_repeats_its_own_bits() {
        let span = TimeSpan::new(0.0, 30.0).unwrap();
        let y0 = SVector::from([0.1, 0.0, 0.0, 0.0]);
        for rk4 in [Rk4::new(0.01).unwrap(), Rk4::new(0.01).unwrap().portable()] {
            let first = rk4.solve(&paper_system, span, y0).unwrap().y;
            let second = rk4.solve(&paper_system, span, y0).unwrap().y;
            assert_eq!(first.map(f64::to_bits), second.map(f64::to_bits));
        }
    }
}
