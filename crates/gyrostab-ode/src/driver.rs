//! What every integrator does after an accepted step: locate events, then
//! report the output times the step covers. Shared by RK4 and DP5(4), which
//! differ only in how they produce the step and its continuous extension.

use nalgebra::SVector;

use crate::error::{OdeError, Result};
use crate::event::{Event, EventHit, locate_crossing};
use crate::observer::Observer;
use crate::span::{Output, TimeSpan};

/// Relative slack when deciding whether a grid time falls on a step's end.
const GRID_SLACK: f64 = 1e-9;

/// Output and event bookkeeping of one integration.
pub(crate) struct Driver<'a, const N: usize, O: ?Sized> {
    span: TimeSpan,
    output: Output,
    observer: &'a mut O,
    events: &'a [&'a dyn Event<N>],
    /// Last value of each event function (allocated once per integration,
    /// and not at all when there are no events).
    previous_values: Vec<f64>,
    /// Index of the next grid time to report.
    next_grid_index: u64,
    event_tolerance: f64,
    /// Located events, in time order.
    pub(crate) hits: Vec<EventHit<N>>,
}

/// A step as the driver sees it: its ends and a way to evaluate the solution
/// anywhere inside it.
pub(crate) struct AcceptedStep<const N: usize> {
    pub(crate) t_start: f64,
    pub(crate) t_end: f64,
    pub(crate) y_end: SVector<f64, N>,
}

impl<'a, const N: usize, O: Observer<N> + ?Sized> Driver<'a, N, O> {
    /// Shows the observer the initial state and records the initial event
    /// values.
    pub(crate) fn start(
        span: TimeSpan,
        y0: &SVector<f64, N>,
        output: Output,
        observer: &'a mut O,
        events: &'a [&'a dyn Event<N>],
        event_tolerance: f64,
    ) -> Result<Self> {
        let mut previous_values = Vec::with_capacity(events.len());
        for (index, event) in events.iter().enumerate() {
            previous_values.push(event_value(*event, index, span.t0(), y0)?);
        }
        observer.observe(span.t0(), y0);
        Ok(Self {
            span,
            output,
            observer,
            events,
            previous_values,
            next_grid_index: 1,
            event_tolerance,
            hits: Vec::new(),
        })
    }

    /// Handles one accepted step. `interpolate(t)` evaluates the solution at
    /// any `t` inside the step. Returns the terminal event, if one fired, as
    /// `(index, t, y)`; the integration then ends there.
    #[inline]
    pub(crate) fn on_step(
        &mut self,
        step: &AcceptedStep<N>,
        mut interpolate: impl FnMut(f64) -> Result<SVector<f64, N>>,
    ) -> Result<Option<EventHit<N>>> {
        // Nothing to locate or report: the common case of a final-state
        // solve, kept to one test in the integration loop.
        if self.events.is_empty() && self.output == Output::None {
            return Ok(None);
        }
        let terminal = self.locate_events(step, &mut interpolate)?;
        let stop_time = terminal.as_ref().map_or(step.t_end, |hit| hit.t);
        self.report(step, stop_time, terminal.as_ref(), &mut interpolate)?;
        Ok(terminal)
    }

    #[inline]
    fn locate_events(
        &mut self,
        step: &AcceptedStep<N>,
        interpolate: &mut impl FnMut(f64) -> Result<SVector<f64, N>>,
    ) -> Result<Option<EventHit<N>>> {
        if self.events.is_empty() {
            return Ok(None);
        }
        let first_new = self.hits.len();
        for (index, event) in self.events.iter().enumerate() {
            let before = self.previous_values[index];
            let after = event_value(*event, index, step.t_end, &step.y_end)?;
            self.previous_values[index] = after;
            if !event.direction().is_crossing(before, after) {
                continue;
            }
            let t = locate_crossing(
                step.t_start,
                before,
                step.t_end,
                after,
                self.event_tolerance,
                |t| {
                    let y = interpolate(t)?;
                    event_value(*event, index, t, &y)
                },
            )?;
            let y = if t >= step.t_end {
                step.y_end
            } else {
                interpolate(t)?
            };
            self.hits.push(EventHit {
                index,
                t,
                y,
                terminal: event.is_terminal(),
            });
        }
        let new_hits = &mut self.hits[first_new..];
        new_hits.sort_by(|a, b| a.t.total_cmp(&b.t));
        if let Some(position) = new_hits.iter().position(|hit| hit.terminal) {
            // Events after the first terminal one never happen.
            self.hits.truncate(first_new + position + 1);
            return Ok(self.hits.last().copied());
        }
        Ok(None)
    }

    #[inline]
    fn report(
        &mut self,
        step: &AcceptedStep<N>,
        stop_time: f64,
        terminal: Option<&EventHit<N>>,
        interpolate: &mut impl FnMut(f64) -> Result<SVector<f64, N>>,
    ) -> Result<()> {
        match self.output {
            Output::None => {}
            Output::EveryStep => match terminal {
                Some(hit) => self.observer.observe(hit.t, &hit.y),
                None => self.observer.observe(step.t_end, &step.y_end),
            },
            Output::Grid { interval } => {
                let slack = GRID_SLACK * (step.t_end - step.t_start);
                loop {
                    // Multiplying, not accumulating, keeps grid times exact.
                    let t = self.span.t0() + self.next_grid_index as f64 * interval;
                    let on_step_end = terminal.is_none() && (t - step.t_end).abs() <= slack;
                    if !on_step_end && t > stop_time {
                        break;
                    }
                    let y = if on_step_end {
                        step.y_end
                    } else {
                        interpolate(t)?
                    };
                    self.observer.observe(t, &y);
                    self.next_grid_index += 1;
                }
            }
        }
        Ok(())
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

/// Checks the initial state.
pub(crate) fn check_initial_state<const N: usize>(y0: &SVector<f64, N>) -> Result<()> {
    match y0.iter().position(|v| !v.is_finite()) {
        Some(component) => Err(OdeError::NonFiniteInitialState {
            component,
            value: y0[component],
        }),
        None => Ok(()),
    }
}

/// Evaluates the right-hand side and checks its result.
#[inline(always)]
pub(crate) fn evaluate<const N: usize, S: crate::OdeSystem<N> + ?Sized>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    evaluations: &mut usize,
) -> Result<SVector<f64, N>> {
    let mut dy = SVector::<f64, N>::zeros();
    system.rhs(t, y, &mut dy);
    *evaluations += 1;
    for component in 0..N {
        if !dy[component].is_finite() {
            return Err(OdeError::NonFiniteDerivative {
                t,
                component,
                value: dy[component],
            });
        }
    }
    Ok(dy)
}
