//! Many independent runs of one system advanced together, one run per lane:
//! a fixed-step RK4 over a structure of arrays, `[[f64; L]; N]` (component
//! by component, each holding the `L` runs' values side by side), so that
//! every stage's arithmetic is the same operation on `L` numbers at once and
//! compiles to vector instructions.
//!
//! Every lane follows exactly the arithmetic of [`Rk4`](crate::Rk4) on its
//! own run: the same step times, the same stage formulas in the same order,
//! the same output grid and the same event location. A lane never reads
//! another lane's numbers, so a run's result does not depend on which runs
//! share its ensemble. A lane whose terminal event fires, or whose step
//! fails, is retired (its state frozen, nothing more reported for it) and
//! the others go on; the integration ends when every lane has.

// Lane-indexed loops over the structure of arrays are the point here: the
// index is the lane, shared by several arrays, and the compiler vectorises
// the fixed-length loops.
#![allow(clippy::needless_range_loop)]

use nalgebra::SVector;

use crate::error::{OdeError, Result, check_step, check_tolerance};
use crate::event::{Event, EventHit, locate_crossing};
use crate::outcome::{Outcome, Stats, Stop};
use crate::span::{Output, TimeSpan};

/// Relative slack when deciding whether a grid time falls on a step's end
/// (the value [`Rk4`](crate::Rk4)'s output uses).
const GRID_SLACK: f64 = 1e-9;

/// The state of `L` runs of an `N`-component system: component `i` of lane
/// `l` is `y[i][l]`.
pub type Lanes<const N: usize, const L: usize> = [[f64; L]; N];

/// A system of `N` first-order ODEs evaluated for `L` independent runs at
/// once (the runs share the time, not the parameters: each lane may carry its
/// own coefficients and forcing).
///
/// For a lane's result to be its run's alone, `rhs` must compute lane `l` of
/// `dy` from lane `l` of `y` only.
pub trait EnsembleSystem<const N: usize, const L: usize> {
    /// Writes `f(t, y)` of every lane into `dy` (every component).
    fn rhs(&self, t: f64, y: &Lanes<N, L>, dy: &mut Lanes<N, L>);
}

/// Is shown each lane's solution at the output times, as
/// [`Observer`](crate::Observer) is shown one run's.
pub trait LaneObserver<const N: usize> {
    /// Lane `lane` is at `y` at time `t`.
    fn observe(&mut self, lane: usize, t: f64, y: &SVector<f64, N>);
}

impl<const N: usize, F: FnMut(usize, f64, &SVector<f64, N>)> LaneObserver<N> for F {
    #[inline]
    fn observe(&mut self, lane: usize, t: f64, y: &SVector<f64, N>) {
        self(lane, t, y)
    }
}

/// Classic RK4 with a fixed step over `L` lanes, the lane-wise twin of
/// [`Rk4`](crate::Rk4): its step, event tolerance and step limit mean the
/// same.
///
/// # Example
/// Four decays `y' = −k y` with their own rates, one per lane, each stopped
/// when it falls through ½:
/// ```
/// use gyrostab_ode::{
///     Direction, EnsembleRk4, EnsembleSystem, Lanes, Output, SVector, Stop, TimeSpan,
///     ZeroCrossing,
/// };
///
/// struct Decays([f64; 4]);
/// impl EnsembleSystem<1, 4> for Decays {
///     fn rhs(&self, _t: f64, y: &Lanes<1, 4>, dy: &mut Lanes<1, 4>) {
///         for lane in 0..4 {
///             dy[0][lane] = -self.0[lane] * y[0][lane];
///         }
///     }
/// }
///
/// let rates = [0.5, 1.0, 2.0, 0.1];
/// let half = ZeroCrossing::new(|_t, y: &SVector<f64, 1>| y[0] - 0.5).direction(Direction::Falling);
/// let outcomes = EnsembleRk4::new(0.01)?.integrate(
///     &Decays(rates),
///     TimeSpan::new(0.0, 3.0)?,
///     [[1.0; 4]],
///     Output::None,
///     &mut |_lane: usize, _t: f64, _y: &SVector<f64, 1>| {},
///     &[&half],
/// );
/// for (rate, outcome) in rates.iter().zip(outcomes) {
///     let outcome = outcome?;
///     let expected = 2f64.ln() / rate;
///     if expected < 3.0 {
///         assert_eq!(outcome.stop, Stop::TerminalEvent { index: 0 });
///         assert!((outcome.t - expected).abs() < 1e-8);
///     } else {
///         assert_eq!(outcome.stop, Stop::Completed);
///         assert!((outcome.y[0] - (-rate * 3.0f64).exp()).abs() < 1e-10);
///     }
/// }
/// # Ok::<(), gyrostab_ode::OdeError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnsembleRk4 {
    step: f64,
    event_tolerance: f64,
    max_steps: usize,
}

/// What is known of one lane during an integration.
struct LaneState<const N: usize> {
    /// Still being advanced.
    active: bool,
    /// Last value of each event function.
    previous_values: Vec<f64>,
    hits: Vec<EventHit<N>>,
    stats: Stats,
    /// How it ended, once retired.
    end: Option<Result<Outcome<N>>>,
}

impl EnsembleRk4 {
    /// RK4 with step `step` in every lane; an error unless it is positive and
    /// finite.
    pub fn new(step: f64) -> Result<Self> {
        Ok(Self {
            step: check_step("step", step)?,
            event_tolerance: crate::Rk4::DEFAULT_EVENT_TOLERANCE,
            max_steps: crate::Rk4::DEFAULT_MAX_STEPS,
        })
    }

    /// Sets the tolerance, in time, to which events are located.
    pub fn with_event_tolerance(mut self, tolerance: f64) -> Result<Self> {
        self.event_tolerance = check_tolerance("event_tolerance", tolerance)?;
        Ok(self)
    }

    /// The fixed step.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// Integrates every lane of `system` from `y0` over `span`, showing
    /// `observer` each lane's solution at the times `output` selects, with
    /// the same `events` watched in every lane. Returns each lane's outcome
    /// (or its error), in lane order.
    pub fn integrate<const N: usize, const L: usize, S, O>(
        &self,
        system: &S,
        span: TimeSpan,
        y0: Lanes<N, L>,
        output: Output,
        observer: &mut O,
        events: &[&dyn Event<N>],
    ) -> [Result<Outcome<N>>; L]
    where
        S: EnsembleSystem<N, L> + ?Sized,
        O: LaneObserver<N> + ?Sized,
    {
        let steps = crate::Rk4::new(self.step)
            .map(|rk4| rk4.step_count(span))
            .unwrap_or(1);
        let mut lanes: [LaneState<N>; L] = std::array::from_fn(|lane| {
            let y = lane_of(&y0, lane);
            let mut state = LaneState {
                active: true,
                previous_values: Vec::with_capacity(events.len()),
                hits: Vec::new(),
                stats: Stats::default(),
                end: None,
            };
            let start = check_finite_initial(&y)
                .and_then(|()| {
                    if steps > self.max_steps {
                        Err(OdeError::StepCountExceeded {
                            max_steps: self.max_steps,
                            t: span.t0(),
                        })
                    } else {
                        Ok(())
                    }
                })
                .and_then(|()| {
                    for (index, event) in events.iter().enumerate() {
                        let value = event_value(*event, index, span.t0(), &y)?;
                        state.previous_values.push(value);
                    }
                    Ok(())
                });
            match start {
                Ok(()) => observer.observe(lane, span.t0(), &y),
                Err(error) => retire(&mut state, Err(error)),
            }
            state
        });
        let mut next_grid_index: u64 = 1;
        let mut t = span.t0();
        let mut y = y0;
        let mut k1 = [[0.0; L]; N];
        let mut active = [false; L];
        for (flag, state) in active.iter_mut().zip(&lanes) {
            *flag = state.active;
        }
        let mut after = vec![0.0; events.len()];
        for index in 1..=steps {
            if !active.iter().any(|&active| active) {
                break;
            }
            let t_next = if index == steps {
                span.t_end()
            } else {
                span.t0() + index as f64 * self.step
            };
            let h = t_next - t;
            system.rhs(t, &y, &mut k1);
            let y_next = rk4_lanes(system, t, &y, &k1, h);
            // The common step, kept to a few tests: every lane finite, no
            // event crossed, the output on the step's end.
            let all_finite = y_next
                .iter()
                .all(|component| component.iter().all(|v| v.is_finite()));
            let mut stop_times = [t_next; L];
            let mut terminal: [Option<EventHit<N>>; L] = [None; L];
            for lane in 0..L {
                if !active[lane] {
                    continue;
                }
                let state = &mut lanes[lane];
                state.stats.rhs_evaluations += 4;
                let y_end = lane_of(&y_next, lane);
                if !all_finite && let Some(component) = y_end.iter().position(|v| !v.is_finite()) {
                    let error = OdeError::NonFiniteState {
                        t: t_next,
                        component,
                        value: y_end[component],
                    };
                    retire(state, Err(error));
                    active[lane] = false;
                    continue;
                }
                state.stats.accepted_steps += 1;
                if events.is_empty() {
                    continue;
                }
                // Each event's value at the step's end; located (as
                // [`Rk4`](crate::Rk4)'s driver locates it) only when one
                // changed sign.
                let mut crossed = false;
                let mut failed = None;
                for (event_index, event) in events.iter().enumerate() {
                    match event_value(*event, event_index, t_next, &y_end) {
                        Ok(value) => {
                            after[event_index] = value;
                            crossed |= event
                                .direction()
                                .is_crossing(state.previous_values[event_index], value);
                        }
                        Err(error) => failed = Some(error),
                    }
                }
                if let Some(error) = failed {
                    retire(state, Err(error));
                    active[lane] = false;
                    continue;
                }
                if !crossed {
                    state.previous_values.copy_from_slice(&after);
                    continue;
                }
                let mut evaluations = 0;
                let mut interpolate = |time: f64| -> Result<SVector<f64, N>> {
                    evaluations += 3;
                    Ok(lane_of(&rk4_lanes(system, t, &y, &k1, time - t), lane))
                };
                match locate_events(
                    events,
                    &mut state.previous_values,
                    &after,
                    &mut state.hits,
                    (t, t_next, &y_end),
                    self.event_tolerance,
                    &mut interpolate,
                ) {
                    Ok(Some(hit)) => {
                        stop_times[lane] = hit.t;
                        terminal[lane] = Some(hit);
                    }
                    Ok(None) => {}
                    Err(error) => {
                        retire(state, Err(error));
                        active[lane] = false;
                    }
                }
                state.stats.rhs_evaluations += evaluations;
            }
            // Output: the grid times this step covers, for every lane still
            // active (a lane stopped by an event only up to its stop).
            match output {
                Output::None => {}
                Output::EveryStep => {
                    for lane in 0..L {
                        if !active[lane] {
                            continue;
                        }
                        match &terminal[lane] {
                            Some(hit) => observer.observe(lane, hit.t, &hit.y),
                            None => observer.observe(lane, t_next, &lane_of(&y_next, lane)),
                        }
                    }
                }
                Output::Grid { interval } => {
                    let slack = GRID_SLACK * h;
                    let any_terminal = terminal.iter().any(Option::is_some);
                    loop {
                        let grid_time = span.t0() + next_grid_index as f64 * interval;
                        let on_step_end = (grid_time - t_next).abs() <= slack;
                        let mut wanted = [false; L];
                        let mut inside = false;
                        for lane in 0..L {
                            wanted[lane] = active[lane]
                                && if terminal[lane].is_some() {
                                    grid_time <= stop_times[lane]
                                } else {
                                    on_step_end || grid_time <= t_next
                                };
                            inside |= wanted[lane] && (terminal[lane].is_some() || !on_step_end);
                        }
                        if !wanted.iter().any(|&wanted| wanted) {
                            break;
                        }
                        if on_step_end && !any_terminal {
                            for lane in 0..L {
                                if wanted[lane] {
                                    observer.observe(lane, grid_time, &lane_of(&y_next, lane));
                                }
                            }
                        } else {
                            // Interpolated for every lane at once, unless
                            // the time is the step's end.
                            let interpolated =
                                inside.then(|| rk4_lanes(system, t, &y, &k1, grid_time - t));
                            for lane in 0..L {
                                if !wanted[lane] {
                                    continue;
                                }
                                let state = if terminal[lane].is_none() && on_step_end {
                                    lane_of(&y_next, lane)
                                } else {
                                    lanes[lane].stats.rhs_evaluations += 3;
                                    lane_of(interpolated.as_ref().unwrap_or(&y_next), lane)
                                };
                                observer.observe(lane, grid_time, &state);
                            }
                        }
                        next_grid_index += 1;
                    }
                }
            }
            for lane in 0..L {
                if let Some(hit) = terminal[lane].take() {
                    let state = &mut lanes[lane];
                    if active[lane] {
                        let outcome = Outcome {
                            t: hit.t,
                            y: hit.y,
                            stop: Stop::TerminalEvent { index: hit.index },
                            events: std::mem::take(&mut state.hits),
                            stats: state.stats,
                        };
                        retire(state, Ok(outcome));
                        active[lane] = false;
                    }
                }
            }
            // Retired lanes keep their last state: frozen, finite, unread.
            for (component, next) in y.iter_mut().zip(&y_next) {
                for lane in 0..L {
                    if active[lane] {
                        component[lane] = next[lane];
                    }
                }
            }
            t = t_next;
        }
        std::array::from_fn(|lane| {
            let state = &mut lanes[lane];
            state.end.take().unwrap_or_else(|| {
                Ok(Outcome {
                    t,
                    y: lane_of(&y, lane),
                    stop: Stop::Completed,
                    events: std::mem::take(&mut state.hits),
                    stats: state.stats,
                })
            })
        })
    }
}

/// Marks a lane finished with `end`.
fn retire<const N: usize>(state: &mut LaneState<N>, end: Result<Outcome<N>>) {
    state.active = false;
    state.end = Some(end);
}

/// Lane `lane` of `y` as one run's state.
#[inline]
pub fn lane_of<const N: usize, const L: usize>(y: &Lanes<N, L>, lane: usize) -> SVector<f64, N> {
    SVector::from_fn(|component, _| y[component][lane])
}

/// One RK4 step of length `h` from `(t, y)` in every lane, whose first stage
/// `k1` is known: [`Rk4`](crate::Rk4)'s formulas, operation for operation.
#[inline(always)]
fn rk4_lanes<const N: usize, const L: usize, S: EnsembleSystem<N, L> + ?Sized>(
    system: &S,
    t: f64,
    y: &Lanes<N, L>,
    k1: &Lanes<N, L>,
    h: f64,
) -> Lanes<N, L> {
    let half = 0.5 * h;
    let mut stage = [[0.0; L]; N];
    let mut k2 = [[0.0; L]; N];
    let mut k3 = [[0.0; L]; N];
    let mut k4 = [[0.0; L]; N];
    axpy(&mut stage, y, k1, half);
    system.rhs(t + half, &stage, &mut k2);
    axpy(&mut stage, y, &k2, half);
    system.rhs(t + half, &stage, &mut k3);
    axpy(&mut stage, y, &k3, h);
    system.rhs(t + h, &stage, &mut k4);
    let sixth = h / 6.0;
    let mut next = [[0.0; L]; N];
    for i in 0..N {
        for l in 0..L {
            next[i][l] = y[i][l] + (k1[i][l] + (k2[i][l] + k3[i][l]) * 2.0 + k4[i][l]) * sixth;
        }
    }
    next
}

/// `out = y + k·c`, lane by lane.
#[inline(always)]
fn axpy<const N: usize, const L: usize>(
    out: &mut Lanes<N, L>,
    y: &Lanes<N, L>,
    k: &Lanes<N, L>,
    c: f64,
) {
    for i in 0..N {
        for l in 0..L {
            out[i][l] = y[i][l] + k[i][l] * c;
        }
    }
}

fn check_finite_initial<const N: usize>(y: &SVector<f64, N>) -> Result<()> {
    match y.iter().position(|v| !v.is_finite()) {
        Some(component) => Err(OdeError::NonFiniteInitialState {
            component,
            value: y[component],
        }),
        None => Ok(()),
    }
}

fn event_value<const N: usize>(
    event: &dyn Event<N>,
    index: usize,
    t: f64,
    y: &SVector<f64, N>,
) -> Result<f64> {
    let value = event.value(t, y);
    if value.is_finite() {
        Ok(value)
    } else {
        Err(OdeError::NonFiniteEvent { index, t, value })
    }
}

/// One lane's events over the step `(t_start, t_end, y_end)`, whose values
/// at the step's end are `after_values`, as [`Rk4`](crate::Rk4)'s driver
/// locates them; returns the terminal hit.
fn locate_events<const N: usize>(
    events: &[&dyn Event<N>],
    previous_values: &mut [f64],
    after_values: &[f64],
    hits: &mut Vec<EventHit<N>>,
    (t_start, t_end, y_end): (f64, f64, &SVector<f64, N>),
    tolerance: f64,
    interpolate: &mut impl FnMut(f64) -> Result<SVector<f64, N>>,
) -> Result<Option<EventHit<N>>> {
    let first_new = hits.len();
    for (index, event) in events.iter().enumerate() {
        let before = previous_values[index];
        let after = after_values[index];
        previous_values[index] = after;
        if !event.direction().is_crossing(before, after) {
            continue;
        }
        let t = locate_crossing(t_start, before, t_end, after, tolerance, |t| {
            let y = interpolate(t)?;
            event_value(*event, index, t, &y)
        })?;
        let y = if t >= t_end { *y_end } else { interpolate(t)? };
        hits.push(EventHit {
            index,
            t,
            y,
            terminal: event.is_terminal(),
        });
    }
    let new_hits = &mut hits[first_new..];
    new_hits.sort_by(|a, b| a.t.total_cmp(&b.t));
    if let Some(position) = new_hits.iter().position(|hit| hit.terminal) {
        hits.truncate(first_new + position + 1);
        return Ok(hits.last().copied());
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Direction, Integrator, Rk4, Trajectory, ZeroCrossing};

    /// Damped Duffing oscillators x'' + c x' + x + b x³ = a cos(ω t), with
    /// each lane's own (c, b, a, ω).
    struct Duffing<const L: usize> {
        lanes: [[f64; 4]; L],
    }

    fn duffing(p: [f64; 4], t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        let [c, b, a, omega] = p;
        SVector::from([
            y[1],
            -c * y[1] - y[0] - b * y[0] * y[0] * y[0] + a * (omega * t).cos(),
        ])
    }

    impl<const L: usize> EnsembleSystem<2, L> for Duffing<L> {
        fn rhs(&self, t: f64, y: &Lanes<2, L>, dy: &mut Lanes<2, L>) {
            for l in 0..L {
                let d = duffing(self.lanes[l], t, &lane_of(y, l));
                dy[0][l] = d[0];
                dy[1][l] = d[1];
            }
        }
    }

    const PARAMETERS: [[f64; 4]; 4] = [
        [0.1, 1.0, 0.8, 1.2],
        [0.3, 0.5, 2.5, 0.9],
        [0.05, 2.0, 1.5, 1.4],
        [0.5, 0.0, 0.2, 1.0],
    ];

    fn escape() -> ZeroCrossing<impl Fn(f64, &SVector<f64, 2>) -> f64 + Copy> {
        ZeroCrossing::new(|_t, y: &SVector<f64, 2>| y[0].abs() - 1.2).direction(Direction::Rising)
    }

    /// Lane by lane, the ensemble gives the one-run RK4's grid output, stop
    /// and final state, with an event that stops some lanes and a grid that
    /// is not a multiple of the step. The lanes use RK4's formulas in two
    /// roundings each; the one-run path may fuse its multiply-adds where the
    /// CPU has them, so the states agree to round-off (bit for bit on the
    /// portable path), the grid times and stops exactly.
    #[test]
    fn each_lane_is_its_own_rk4_run() {
        let span = TimeSpan::new(0.0, 30.0).unwrap();
        let output = Output::grid(0.025).unwrap();
        let event = escape();
        let mut recorded: Vec<Vec<(f64, SVector<f64, 2>)>> = vec![Vec::new(); 4];
        let outcomes = EnsembleRk4::new(0.01).unwrap().integrate(
            &Duffing { lanes: PARAMETERS },
            span,
            [[0.1, -0.2, 0.0, 1.0], [0.0, 0.1, 0.0, -0.5]],
            output,
            &mut |lane: usize, t: f64, y: &SVector<f64, 2>| recorded[lane].push((t, *y)),
            &[&event],
        );
        let mut stopped = 0;
        for (lane, outcome) in outcomes.into_iter().enumerate() {
            let p = PARAMETERS[lane];
            let system = move |t: f64, y: &SVector<f64, 2>, dy: &mut SVector<f64, 2>| {
                *dy = duffing(p, t, y);
            };
            let y0 = SVector::from([[0.1, -0.2, 0.0, 1.0][lane], [0.0, 0.1, 0.0, -0.5][lane]]);
            let mut alone = Trajectory::default();
            let expected = Rk4::new(0.01)
                .unwrap()
                .portable()
                .integrate(&system, span, y0, output, &mut alone, &[&event])
                .unwrap();
            let outcome = outcome.unwrap();
            let close = |a: &SVector<f64, 2>, b: &SVector<f64, 2>| {
                (a - b).amax() <= 1e-12 * b.amax().max(1.0)
            };
            assert_eq!(outcome.stop, expected.stop, "lane {lane}");
            assert!((outcome.t - expected.t).abs() <= 1e-11, "lane {lane}");
            assert!(close(&outcome.y, &expected.y), "lane {lane}");
            assert_eq!(outcome.events.len(), expected.events.len(), "lane {lane}");
            assert_eq!(recorded[lane].len(), alone.len(), "lane {lane}");
            for ((t, y), (t_alone, y_alone)) in recorded[lane]
                .iter()
                .zip(alone.times.iter().zip(&alone.states))
            {
                assert_eq!(t.to_bits(), t_alone.to_bits());
                assert!(close(y, y_alone), "lane {lane} at {t}");
            }
            if outcome.stop != Stop::Completed {
                stopped += 1;
            }
        }
        // The test means something only if some lanes stop and some do not.
        assert!(stopped > 0 && stopped < 4, "{stopped} lanes stopped");
    }

    /// A lane's result does not depend on its neighbours: lane 0 of a
    /// two-lane ensemble equals lane 2 of the four-lane one.
    #[test]
    fn a_lane_ignores_its_neighbours() {
        let span = TimeSpan::new(0.0, 20.0).unwrap();
        let event = escape();
        let run = |lanes: &[[f64; 4]]| -> Vec<Outcome<2>> {
            let mut parameters = [PARAMETERS[0]; 2];
            parameters.copy_from_slice(lanes);
            EnsembleRk4::new(0.02)
                .unwrap()
                .integrate(
                    &Duffing { lanes: parameters },
                    span,
                    [[0.3; 2], [0.0; 2]],
                    Output::None,
                    &mut |_: usize, _: f64, _: &SVector<f64, 2>| {},
                    &[&event],
                )
                .into_iter()
                .map(|outcome| outcome.unwrap())
                .collect()
        };
        let a = run(&[PARAMETERS[2], PARAMETERS[0]]);
        let b = run(&[PARAMETERS[2], PARAMETERS[1]]);
        assert_eq!(a[0], b[0]);
        assert_ne!(a[1], b[1]);
    }

    /// A lane that fails is reported as failed; the others finish.
    #[test]
    fn a_failing_lane_is_retired_alone() {
        struct Blows;
        impl EnsembleSystem<1, 2> for Blows {
            fn rhs(&self, t: f64, y: &Lanes<1, 2>, dy: &mut Lanes<1, 2>) {
                dy[0][0] = -y[0][0];
                dy[0][1] = if t > 0.5 { f64::NAN } else { 1.0 };
            }
        }
        let [good, bad] = EnsembleRk4::new(0.1).unwrap().integrate(
            &Blows,
            TimeSpan::new(0.0, 1.0).unwrap(),
            [[1.0, 0.0]],
            Output::None,
            &mut |_: usize, _: f64, _: &SVector<f64, 1>| {},
            &[],
        );
        let good = good.unwrap();
        assert_eq!(good.stop, Stop::Completed);
        assert!((good.y[0] - (-1.0f64).exp()).abs() < 1e-6);
        assert!(matches!(bad, Err(OdeError::NonFiniteState { .. })));
    }
}
