//! Many simulations of one model structure run together, four to an
//! ensemble, one run per SIMD lane ([`EnsembleRk4`]): the seeds of a Monte
//! Carlo run, the points of a sweep, the candidates of an optimiser.
//!
//! Runs share an ensemble when they integrate the same equations with
//! different numbers: RK4 with the same step, duration, output grid, initial
//! state and capsize angle, the same roll model (without a radiation memory),
//! a tabulated irregular record each (its own seed allowed), and the same
//! shape of passive gyro units (none, one to four units, or a
//! counter-rotating pair folded into one, [`crate::model::FoldedPair`]), each
//! lane with its own unit parameters. Any other run goes through
//! [`Simulation::run`] unchanged, so [`Ensemble::run`] takes any list.
//!
//! A lane computes its run with the arithmetic of the one-run path, operation
//! for operation, except for cos β and sin β of the gyro units, which come
//! from a vector polynomial ([`wide`]'s `sin_cos`, Cephes coefficients,
//! within an ulp or two of the library's) unless [`Trigonometry::Library`]
//! is chosen, in which case every series and metric is the one-run path's
//! bit for bit (the tests show both). A lane never reads another's numbers:
//! a run's result does not depend on which runs share its ensemble, nor on
//! how many threads ran the ensembles.

use gyrostab_gyro::{GyroUnit, Passive};
use gyrostab_hydro::{Restoring, RollModel};
use gyrostab_ode::{
    Direction, EnsembleRk4, EnsembleSystem, Event, Lanes, Output, SVector, Stop, TimeSpan,
    ZeroCrossing,
};
use gyrostab_sea::{SampledWave, WaveExcitation};
use wide::f64x4;

use crate::error::{Result, SimError};
use crate::metrics::RollReduction;
use crate::model::{Unit, as_passive, foldable_pair};
use crate::result::{AxisTorque, Capsize, RunResult, TimeSeries, UnitSeries};
use crate::simulation::{Comparison, Method, Simulation};

/// Runs per ensemble (one `f64x4` of each state component).
pub const LANES: usize = 4;

/// Most unfolded units a run may have to go into an ensemble.
const MAX_LANE_UNITS: usize = 4;

/// Where a lane's cos β and sin β come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Trigonometry {
    /// A vector polynomial for the four lanes at once (the fast default):
    /// results within round-off of the one-run path's.
    #[default]
    Vector,
    /// The standard library's, lane by lane: results the one-run path's bit
    /// for bit, at the cost of four scalar calls per unit and stage.
    Library,
}

/// Runs simulations in lanes where they share a model structure.
///
/// ```
/// use gyrostab_gyro::presets::jh750_stand_in_pair;
/// use gyrostab_hydro::presets::jh750_stand_in;
/// use gyrostab_sea::Jonswap;
/// use gyrostab_sim::{Ensemble, Sea, Simulation};
///
/// let base = Simulation::builder()
///     .vessel(&jh750_stand_in())
///     .double_gyro(jh750_stand_in_pair())
///     .sea(Sea::irregular(Jonswap::new(0.5, 3.0, 3.3)?, 0, 128, 8.0))
///     .duration(60.0)
///     .build()?;
/// let seeds: Vec<Simulation> = (1..=5).map(|seed| base.with_seed(seed)).collect::<Result<_, _>>()?;
/// let results = Ensemble::new().run(&seeds);
/// for (simulation, result) in seeds.iter().zip(results) {
///     let (lane, alone) = (result?.metrics.roll, simulation.run()?.metrics.roll);
///     assert!((lane.standard_deviation - alone.standard_deviation).abs()
///         <= 1e-9 * alone.standard_deviation);
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Ensemble {
    trigonometry: Trigonometry,
}

/// One run to do: a simulation with its units, or with none (gyros off).
#[derive(Clone, Copy)]
struct Job<'a> {
    simulation: &'a Simulation,
    units: &'a [Unit],
}

/// The equations' shape, which lanes of one ensemble must share.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Shape {
    /// This many units, each with its own state pair.
    Units(usize),
    /// A counter-rotating pair folded into its first unit.
    Folded,
}

impl Ensemble {
    /// The default ensemble ([`Trigonometry::Vector`]).
    pub fn new() -> Self {
        Self::default()
    }

    /// Where cos β and sin β come from.
    pub fn trigonometry(mut self, trigonometry: Trigonometry) -> Self {
        self.trigonometry = trigonometry;
        self
    }

    /// Runs every simulation with its gyros ([`Simulation::run`] of each),
    /// results in the order given.
    pub fn run(&self, simulations: &[Simulation]) -> Vec<Result<RunResult>> {
        let jobs: Vec<Job> = simulations
            .iter()
            .map(|simulation| Job {
                simulation,
                units: simulation.units(),
            })
            .collect();
        self.run_jobs(&jobs)
    }

    /// Runs every simulation gyro-off and gyro-on and computes the roll
    /// reduction ([`Simulation::compare`] of each), in the order given.
    pub fn compare(&self, simulations: &[Simulation]) -> Vec<Result<Comparison>> {
        let jobs: Vec<Job> = simulations
            .iter()
            .flat_map(|simulation| {
                [
                    Job {
                        simulation,
                        units: &[],
                    },
                    Job {
                        simulation,
                        units: simulation.units(),
                    },
                ]
            })
            .collect();
        let mut results = self.run_jobs(&jobs).into_iter();
        simulations
            .iter()
            .map(|_| {
                let (off, on) = (results.next(), results.next());
                let (off, on) = (off.expect("an off run")?, on.expect("an on run")?);
                let reduction = RollReduction::between(&off.metrics.roll, &on.metrics.roll)
                    .unwrap_or(RollReduction {
                        by_standard_deviation: 0.0,
                        by_maximum: 0.0,
                        by_significant_amplitude: 0.0,
                    });
                Ok(Comparison { off, on, reduction })
            })
            .collect()
    }

    fn run_jobs(&self, jobs: &[Job]) -> Vec<Result<RunResult>> {
        // Groups of compatible jobs, in order of first appearance; a job
        // that fits no ensemble runs alone.
        let mut groups: Vec<(Shape, Vec<usize>)> = Vec::new();
        let mut alone: Vec<usize> = Vec::new();
        for (index, job) in jobs.iter().enumerate() {
            let Some(shape) = lane_shape(job) else {
                alone.push(index);
                continue;
            };
            match groups
                .iter_mut()
                .find(|(group_shape, members)| {
                    *group_shape == shape && compatible(&jobs[members[0]], job)
                })
                .map(|(_, members)| members)
            {
                Some(members) => members.push(index),
                None => groups.push((shape, vec![index])),
            }
        }
        let mut chunks: Vec<(Shape, Vec<usize>)> = Vec::new();
        for (shape, members) in groups {
            for chunk in members.chunks(LANES) {
                chunks.push((shape, chunk.to_vec()));
            }
        }
        let run_chunk =
            |(shape, members): &(Shape, Vec<usize>)| -> Vec<(usize, Result<RunResult>)> {
                // A short chunk fills its empty lanes with copies of its first
                // run, whose results are dropped.
                let lanes: [Job; LANES] =
                    std::array::from_fn(|lane| jobs[members[lane.min(members.len() - 1)]]);
                let results = self.run_lanes(*shape, &lanes);
                members.iter().copied().zip(results).collect()
            };
        let run_alone =
            |index: &usize| -> (usize, Result<RunResult>) { (*index, jobs[*index].run()) };
        #[cfg(feature = "rayon")]
        let (in_lanes, by_themselves): (Vec<_>, Vec<_>) = {
            use rayon::prelude::*;
            rayon::join(
                || chunks.par_iter().map(run_chunk).collect(),
                || alone.par_iter().map(run_alone).collect(),
            )
        };
        #[cfg(not(feature = "rayon"))]
        let (in_lanes, by_themselves): (Vec<_>, Vec<_>) = (
            chunks.iter().map(run_chunk).collect(),
            alone.iter().map(run_alone).collect(),
        );
        let mut results: Vec<Option<Result<RunResult>>> = (0..jobs.len()).map(|_| None).collect();
        for (index, result) in in_lanes.into_iter().flatten().chain(by_themselves) {
            results[index] = Some(result);
        }
        results
            .into_iter()
            .map(|result| result.expect("every job run"))
            .collect()
    }

    fn run_lanes(&self, shape: Shape, jobs: &[Job; LANES]) -> [Result<RunResult>; LANES] {
        match shape {
            Shape::Folded => self.integrate::<1, 4>(jobs, true),
            Shape::Units(0) => self.integrate::<0, 2>(jobs, false),
            Shape::Units(1) => self.integrate::<1, 4>(jobs, false),
            Shape::Units(2) => self.integrate::<2, 6>(jobs, false),
            Shape::Units(3) => self.integrate::<3, 8>(jobs, false),
            Shape::Units(4) => self.integrate::<4, 10>(jobs, false),
            Shape::Units(_) => jobs.map(|job| job.run()),
        }
    }

    /// Integrates four jobs of `U` lane units (`N` = 2 + 2U states) and
    /// assembles each lane's result as the one-run path does.
    fn integrate<const U: usize, const N: usize>(
        &self,
        jobs: &[Job; LANES],
        folded: bool,
    ) -> [Result<RunResult>; LANES] {
        debug_assert_eq!(N, 2 + 2 * U);
        let first = jobs[0].simulation;
        let Method::Rk4 { step } = first.method() else {
            unreachable!("only RK4 runs go into lanes")
        };
        let passive: [Vec<GyroUnit<Passive>>; LANES] = jobs.map(|job| {
            let units = as_passive(job.units).expect("passive units in lanes");
            if folded { units[..1].to_vec() } else { units }
        });
        let tables: [&SampledWave; LANES] =
            jobs.map(|job| job.simulation.table().expect("a tabulated record in lanes"));
        let model = LaneModel::<U>::new(
            first.roll_model(),
            &passive,
            tables,
            folded,
            self.trigonometry,
        );
        let [roll, roll_rate] = first.initial_state();
        let mut y0 = [[0.0; LANES]; N];
        y0[0] = [roll; LANES];
        y0[1] = [roll_rate; LANES];
        let interval = first.output_interval();
        let points = (first.duration() / interval) as usize + 2;
        let mut series: [TimeSeries; LANES] = std::array::from_fn(|_| TimeSeries {
            time: Vec::with_capacity(points),
            wave_slope: Vec::new(),
            wave_moment: Vec::new(),
            roll: Vec::with_capacity(points),
            roll_rate: Vec::with_capacity(points),
            units: (0..U)
                .map(|_| UnitSeries {
                    precession: Vec::with_capacity(points),
                    precession_rate: Vec::with_capacity(points),
                    torque: Vec::new(),
                    damper_power: Vec::new(),
                })
                .collect(),
            total_torque: Vec::new(),
        });
        let mut record = |lane: usize, t: f64, y: &SVector<f64, N>| {
            let series = &mut series[lane];
            series.time.push(t);
            series.roll.push(y[0]);
            series.roll_rate.push(y[1]);
            for (index, unit_series) in series.units.iter_mut().enumerate() {
                unit_series.precession.push(y[2 + 2 * index]);
                unit_series.precession_rate.push(y[3 + 2 * index]);
            }
        };
        let capsize_angle = first.capsize_setting();
        let capsize_event = capsize_angle.map(|angle| {
            ZeroCrossing::new(move |_t, y: &SVector<f64, N>| y[0].abs() - angle)
                .direction(Direction::Rising)
        });
        let events: Vec<&dyn Event<N>> = capsize_event
            .as_ref()
            .map(|event| event as &dyn Event<N>)
            .into_iter()
            .collect();
        let outcomes = match (
            EnsembleRk4::new(step),
            TimeSpan::new(0.0, first.duration()),
            Output::grid(interval),
        ) {
            (Ok(rk4), Ok(span), Ok(output)) => {
                rk4.integrate(&model, span, y0, output, &mut record, &events)
            }
            // Settings a built simulation has already checked; should one
            // fail, each run reports it alone.
            _ => return jobs.map(|job| job.run()),
        };
        let mut lane = 0;
        outcomes.map(|outcome| {
            let (job, units, series) = (
                jobs[lane],
                &passive[lane],
                std::mem::take(&mut series[lane]),
            );
            lane += 1;
            let outcome = match outcome {
                Ok(outcome) => outcome,
                // A failed lane is run alone again, for the one-run path's
                // exact diagnosis of where it failed.
                Err(_) => return job.run(),
            };
            let capsize = match (outcome.stop, capsize_angle) {
                (Stop::TerminalEvent { .. }, Some(angle)) => Some(Capsize {
                    time: outcome.t,
                    angle,
                }),
                _ => None,
            };
            let table = job.simulation.table().expect("a tabulated record in lanes");
            let result = assemble(job, units, folded, table, series, capsize);
            match result.metrics.first_non_finite() {
                Some(figure) => Err(SimError::NonFiniteResult { figure }),
                None => Ok(result),
            }
        })
    }
}

impl Job<'_> {
    /// The one-run path.
    fn run(&self) -> Result<RunResult> {
        if self.units.is_empty() {
            self.simulation.run_gyros_off()
        } else {
            self.simulation.run()
        }
    }
}

/// The shape a job takes in lanes, if it can go into one.
fn lane_shape(job: &Job) -> Option<Shape> {
    let simulation = job.simulation;
    if !matches!(simulation.method(), Method::Rk4 { .. })
        || simulation.roll_model().memory().is_some()
        || simulation.table().is_none()
    {
        return None;
    }
    as_passive(job.units)?;
    if foldable_pair(job.units).is_some() {
        return Some(Shape::Folded);
    }
    (job.units.len() <= MAX_LANE_UNITS).then_some(Shape::Units(job.units.len()))
}

/// Whether two jobs of one shape integrate the same equations on the same
/// grid (their numbers apart).
fn compatible(a: &Job, b: &Job) -> bool {
    let (a, b) = (a.simulation, b.simulation);
    let same = |x: f64, y: f64| x.to_bits() == y.to_bits();
    let step = |simulation: &Simulation| match simulation.method() {
        Method::Rk4 { step } => step,
        Method::DormandPrince { .. } => f64::NAN,
    };
    same(step(a), step(b))
        && same(a.duration(), b.duration())
        && same(a.output_interval(), b.output_interval())
        && a.initial_state().map(f64::to_bits) == b.initial_state().map(f64::to_bits)
        && a.capsize_setting().map(f64::to_bits) == b.capsize_setting().map(f64::to_bits)
        && a.roll_model() == b.roll_model()
}

/// One unit's coefficients in the four lanes.
#[derive(Clone, Copy)]
struct LaneUnit {
    angular_momentum: f64x4,
    negative_angular_momentum: f64x4,
    inverse_gimbal_inertia: f64x4,
    damping: f64x4,
    quadratic_damping: f64x4,
    spring: f64x4,
    pendulum_moment: f64x4,
    /// β_max, +∞ without stops.
    stop_angle: f64x4,
    stop_stiffness: f64x4,
    stop_damping: f64x4,
}

impl LaneUnit {
    /// The coefficients of `units[lane]` (as [`GyroUnit`] computes them).
    fn new(units: [&GyroUnit<Passive>; LANES]) -> Self {
        let lanes = |value: fn(&GyroUnit<Passive>) -> f64| f64x4::new(units.map(value));
        Self {
            angular_momentum: lanes(|unit| unit.angular_momentum()),
            negative_angular_momentum: lanes(|unit| -unit.angular_momentum()),
            inverse_gimbal_inertia: lanes(|unit| 1.0 / unit.gimbal_inertia()),
            damping: lanes(|unit| unit.damping()),
            quadratic_damping: lanes(|unit| unit.quadratic_damping()),
            spring: lanes(|unit| unit.spring()),
            pendulum_moment: lanes(|unit| unit.pendulum_moment()),
            stop_angle: lanes(|unit| {
                unit.end_stops()
                    .map_or(f64::INFINITY, |stops| stops.max_angle())
            }),
            // The end-stop law's stiffness J ω² and damping 2 ζ J ω.
            stop_stiffness: lanes(|unit| {
                unit.end_stops().map_or(0.0, |stops| {
                    unit.gimbal_inertia() * stops.natural_frequency() * stops.natural_frequency()
                })
            }),
            stop_damping: lanes(|unit| {
                unit.end_stops().map_or(0.0, |stops| {
                    2.0 * stops.damping_ratio() * unit.gimbal_inertia() * stops.natural_frequency()
                })
            }),
        }
    }
}

/// How a lane evaluates GZ(φ) (as [`Restoring::gz`] does).
#[derive(Clone, Copy)]
enum LaneRestoring {
    /// GM φ.
    Linear(f64),
    /// φ (g1 + φ² (g3 + φ² g5)).
    Polynomial([f64; 3]),
    /// Any other law, lane by lane.
    Other,
}

/// The coupled roll and gyro equations ([`crate::model::CoupledModel`],
/// [`crate::model::FoldedPair`]) in four lanes: states (φ, φ', β₁, β₁', …).
struct LaneModel<'a, const U: usize> {
    roll: RollModel,
    /// Δ·GM·r, so that the wave moment is `(Δ·GM·r)·α` as
    /// [`RollModel::wave_moment`] computes it.
    moment_per_slope: f64,
    inverse_total_inertia: f64,
    /// The righting arm law, vectorised where it is linear or a polynomial.
    restoring: LaneRestoring,
    units: [LaneUnit; U],
    tables: [&'a SampledWave; LANES],
    folded: bool,
    trigonometry: Trigonometry,
}

impl<'a, const U: usize> LaneModel<'a, U> {
    fn new(
        roll: &RollModel,
        units: &[Vec<GyroUnit<Passive>>; LANES],
        tables: [&'a SampledWave; LANES],
        folded: bool,
        trigonometry: Trigonometry,
    ) -> Self {
        Self {
            roll: *roll,
            moment_per_slope: roll.weight()
                * roll.metacentric_height()
                * roll.wave_slope_coefficient(),
            inverse_total_inertia: 1.0 / roll.total_inertia(),
            restoring: match roll.restoring() {
                Restoring::Linear { gm } => LaneRestoring::Linear(gm),
                Restoring::Polynomial(p) => LaneRestoring::Polynomial([p.g1(), p.g3(), p.g5()]),
                _ => LaneRestoring::Other,
            },
            units: std::array::from_fn(|index| {
                LaneUnit::new(std::array::from_fn(|lane| &units[lane][index]))
            }),
            tables,
            folded,
            trigonometry,
        }
    }

    #[inline(always)]
    fn sin_cos(&self, beta: f64x4) -> (f64x4, f64x4) {
        match self.trigonometry {
            Trigonometry::Vector => beta.sin_cos(),
            Trigonometry::Library => {
                let beta = beta.to_array();
                (
                    f64x4::new(beta.map(f64::sin)),
                    f64x4::new(beta.map(f64::cos)),
                )
            }
        }
    }
}

impl<const U: usize, const N: usize> EnsembleSystem<N, LANES> for LaneModel<'_, U> {
    #[inline(always)]
    fn rhs(&self, t: f64, y: &Lanes<N, LANES>, dy: &mut Lanes<N, LANES>) {
        let zero = f64x4::ZERO;
        let roll = f64x4::new(y[0]);
        let roll_rate = f64x4::new(y[1]);
        let [a, b, c, d] = self.tables;
        let slope = f64x4::new([a.slope(t), b.slope(t), c.slope(t), d.slope(t)]);
        let mut moment = f64x4::splat(self.moment_per_slope) * slope;
        for (index, unit) in self.units.iter().enumerate() {
            let beta = f64x4::new(y[2 + 2 * index]);
            let beta_rate = f64x4::new(y[3 + 2 * index]);
            // GyroUnit::coupling and precession_torque, operation for
            // operation.
            let (sin_beta, cos_beta) = self.sin_cos(beta);
            let gyroscopic = unit.angular_momentum * roll_rate * cos_beta;
            let pendulum = unit
                .pendulum_moment
                .simd_eq(zero)
                .select(zero, unit.pendulum_moment * sin_beta);
            let passive = -beta_rate * (unit.damping + unit.quadratic_damping * beta_rate.abs())
                - unit.spring * beta;
            // The end stops' contact law: zero inside ±β_max.
            let excess = beta.abs() - unit.stop_angle;
            let sign = f64x4::ONE.copysign(beta);
            let contact =
                (unit.stop_stiffness * excess + unit.stop_damping * beta_rate * sign).max(zero);
            let stops = excess.simd_le(zero).select(zero, -sign * contact);
            // The passive controller's torque, zero, added as the one-run
            // path adds it.
            let torque = passive + stops + zero;
            let acceleration = (gyroscopic - pendulum + torque) * unit.inverse_gimbal_inertia;
            let roll_torque = unit.negative_angular_momentum * beta_rate * cos_beta;
            moment += roll_torque;
            if self.folded {
                moment += roll_torque;
            }
            dy[2 + 2 * index] = beta_rate.to_array();
            dy[3 + 2 * index] = acceleration.to_array();
        }
        // RollModel::roll_acceleration: (M − B(φ') − Δ·GZ(φ)) / (I44 + A44).
        let damping = self.roll.damping();
        let damping_moment = roll_rate
            * (f64x4::splat(damping.linear())
                + f64x4::splat(damping.quadratic()) * roll_rate.abs()
                + f64x4::splat(damping.cubic()) * roll_rate * roll_rate);
        let restoring_moment = match self.restoring {
            LaneRestoring::Linear(gm) => {
                f64x4::splat(self.roll.weight()) * (f64x4::splat(gm) * roll)
            }
            LaneRestoring::Polynomial([g1, g3, g5]) => {
                let phi2 = roll * roll;
                let gz =
                    roll * (f64x4::splat(g1) + phi2 * (f64x4::splat(g3) + phi2 * f64x4::splat(g5)));
                f64x4::splat(self.roll.weight()) * gz
            }
            LaneRestoring::Other => {
                f64x4::new(roll.to_array().map(|phi| self.roll.restoring_moment(phi)))
            }
        };
        dy[0] = y[1];
        dy[1] = ((moment - damping_moment - restoring_moment)
            * f64x4::splat(self.inverse_total_inertia))
        .to_array();
    }
}

/// One lane's result, assembled from its recorded states as
/// [`Simulation::run`] assembles its own: the wave slope and moment, each
/// unit's hull torque and damper power (a folded pair's twin mirrored), the
/// total torque and the metrics.
fn assemble(
    job: Job,
    units: &[GyroUnit<Passive>],
    folded: bool,
    table: &SampledWave,
    mut series: TimeSeries,
    capsize: Option<Capsize>,
) -> RunResult {
    let roll = job.simulation.roll_model();
    series.wave_slope = series.time.iter().map(|&t| table.slope(t)).collect();
    series.wave_moment = series
        .wave_slope
        .iter()
        .map(|&slope| roll.wave_moment(slope))
        .collect();
    for (unit, unit_series) in units.iter().zip(&mut series.units) {
        unit_series.torque = series
            .time
            .iter()
            .zip(&series.roll_rate)
            .zip(
                unit_series
                    .precession
                    .iter()
                    .zip(&unit_series.precession_rate),
            )
            .map(|((&t, &roll_rate), (&beta, &beta_rate))| {
                let torque = unit.hull_torque(roll_rate, beta, beta_rate, t);
                AxisTorque {
                    roll: torque.roll,
                    pitch: torque.pitch,
                    yaw: torque.yaw,
                }
            })
            .collect();
        unit_series.damper_power = unit_series
            .precession_rate
            .iter()
            .map(|&rate| unit.damper_power(rate))
            .collect();
    }
    if folded {
        let first = &series.units[0];
        let twin = UnitSeries {
            precession: first.precession.iter().map(|beta| -beta).collect(),
            precession_rate: first.precession_rate.iter().map(|rate| -rate).collect(),
            torque: first
                .torque
                .iter()
                .map(|torque| AxisTorque {
                    roll: torque.roll,
                    pitch: -torque.pitch,
                    yaw: -torque.yaw,
                })
                .collect(),
            damper_power: first.damper_power.clone(),
        };
        series.units.push(twin);
    }
    series.total_torque = (0..series.time.len())
        .map(|k| {
            let mut total = AxisTorque::default();
            for unit_series in &series.units {
                let torque = unit_series.torque[k];
                total.roll += torque.roll;
                total.pitch += torque.pitch;
                total.yaw += torque.yaw;
            }
            total
        })
        .collect();
    let stops: Vec<Option<f64>> = job
        .units
        .iter()
        .map(|unit| unit.end_stops().map(|stops| stops.max_angle()))
        .collect();
    RunResult::from_series(series, &stops, job.simulation.output_interval(), capsize)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Sea;
    use gyrostab_gyro::presets::{jh750_stand_in_pair, jh750_stand_in_unit};
    use gyrostab_hydro::presets::jh750_stand_in;
    use gyrostab_sea::Jonswap;

    /// The 7.5 m stand-in with its double gyro (stops at 70°) in a sea
    /// steep enough for some seeds to reach the stops, 60 s, capsizing at
    /// `capsize` rad if given.
    fn double_gyro(seed: u64, damping: f64, capsize: Option<f64>) -> Simulation {
        let pair = gyrostab_gyro::DoubleGyro::new(
            jh750_stand_in_pair().into_units()[0]
                .with_damping(damping)
                .unwrap(),
        );
        let mut builder = Simulation::builder()
            .vessel(&jh750_stand_in())
            .double_gyro(pair)
            .sea(Sea::irregular(
                Jonswap::new(0.9, 3.2, 3.3).unwrap(),
                seed,
                128,
                8.0,
            ))
            .duration(60.0);
        if let Some(angle) = capsize {
            builder = builder.capsize_angle(angle);
        }
        builder.build().unwrap()
    }

    /// A mix of shapes: folded pairs with their own damping and seeds, one
    /// unit, and runs stopped by a (deliberately low) capsize angle.
    fn mixed() -> Vec<Simulation> {
        let mut simulations: Vec<Simulation> = (1..=6)
            .map(|seed| double_gyro(seed, 35.0 + 5.0 * seed as f64, None))
            .collect();
        simulations.push(
            Simulation::builder()
                .vessel(&jh750_stand_in())
                .unit(jh750_stand_in_unit())
                .sea(Sea::irregular(
                    Jonswap::new(0.9, 3.2, 3.3).unwrap(),
                    11,
                    128,
                    8.0,
                ))
                .duration(60.0)
                .build()
                .unwrap(),
        );
        simulations.extend((20..23).map(|seed| double_gyro(seed, 40.0, Some(0.12))));
        simulations
    }

    /// The relative difference of two series, largest over the samples,
    /// against the series' largest magnitude.
    fn series_difference(a: &[f64], b: &[f64]) -> f64 {
        assert_eq!(a.len(), b.len());
        let scale = b
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        a.iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
            / scale
    }

    /// The largest relative differences between a lane's result and the
    /// one-run path's, over every series and over the metrics; the grid,
    /// the capsize and the shape of the result must be the same exactly.
    fn differences(lane: &RunResult, alone: &RunResult) -> (f64, f64) {
        assert_eq!(lane.series.time, alone.series.time);
        assert_eq!(lane.series.units.len(), alone.series.units.len());
        assert_eq!(
            lane.metrics.capsize.is_some(),
            alone.metrics.capsize.is_some()
        );
        let mut pairs = vec![
            (lane.series.roll.clone(), alone.series.roll.clone()),
            (
                lane.series.roll_rate.clone(),
                alone.series.roll_rate.clone(),
            ),
            (
                lane.series.wave_slope.clone(),
                alone.series.wave_slope.clone(),
            ),
            (
                lane.series.wave_moment.clone(),
                alone.series.wave_moment.clone(),
            ),
        ];
        let roll_torque = |r: &RunResult| r.series.total_torque.iter().map(|t| t.roll).collect();
        pairs.push((roll_torque(lane), roll_torque(alone)));
        for (a, b) in lane.series.units.iter().zip(&alone.series.units) {
            pairs.push((a.precession.clone(), b.precession.clone()));
            pairs.push((a.precession_rate.clone(), b.precession_rate.clone()));
            pairs.push((a.damper_power.clone(), b.damper_power.clone()));
            let yaw = |u: &UnitSeries| u.torque.iter().map(|t| t.yaw).collect();
            pairs.push((yaw(a), yaw(b)));
        }
        let series = pairs
            .iter()
            .map(|(a, b)| series_difference(a, b))
            .fold(0.0, f64::max);
        let metrics = |r: &RunResult| {
            let m = &r.metrics;
            let mut values = vec![
                m.roll.standard_deviation,
                m.roll.max_abs,
                m.roll.significant_amplitude,
                m.roll.mean,
                m.max_precession,
                m.max_total_roll_torque,
                m.max_unit_yaw_torque,
            ];
            for unit in &m.precession {
                values.extend([
                    unit.max_precession,
                    unit.time_on_stops,
                    unit.mean_damper_power,
                ]);
            }
            values.extend(m.capsize.map(|c| c.time));
            values
        };
        let metric = metrics(lane)
            .into_iter()
            .zip(metrics(alone))
            .map(|(a, b)| (a - b).abs() / b.abs().max(f64::MIN_POSITIVE))
            .fold(0.0, f64::max);
        (series, metric)
    }

    /// Every lane's result, gyros off and on, is its run's alone to
    /// round-off (the vector polynomial's cos β within an ulp or two of the
    /// library's; the one-run path may itself fuse its multiply-adds), for
    /// runs stopped by a capsize and runs on the end stops.
    #[test]
    fn lanes_are_the_one_run_path_to_round_off() {
        let simulations = mixed();
        for trigonometry in [Trigonometry::Vector, Trigonometry::Library] {
            let comparisons = Ensemble::new()
                .trigonometry(trigonometry)
                .compare(&simulations);
            let (mut capsized, mut on_stops) = (0, 0);
            let (mut worst_series, mut worst_metric) = (0.0f64, 0.0f64);
            for (simulation, comparison) in simulations.iter().zip(comparisons) {
                let comparison = comparison.unwrap();
                let alone = simulation.compare().unwrap();
                for (lane, alone) in [(&comparison.off, &alone.off), (&comparison.on, &alone.on)] {
                    let (series, metric) = differences(lane, alone);
                    worst_series = worst_series.max(series);
                    worst_metric = worst_metric.max(metric);
                }
                let reduction = (comparison.reduction.by_standard_deviation
                    - alone.reduction.by_standard_deviation)
                    .abs();
                worst_metric = worst_metric.max(reduction);
                capsized += usize::from(comparison.on.metrics.capsize.is_some());
                on_stops += usize::from(
                    comparison
                        .on
                        .metrics
                        .precession
                        .iter()
                        .any(|unit| unit.time_on_stops > 0.0),
                );
            }
            println!(
                "{trigonometry:?}: largest relative difference of a series {worst_series:.2e}, of a metric {worst_metric:.2e}"
            );
            assert!(worst_series <= 1e-9, "{trigonometry:?}: {worst_series}");
            assert!(worst_metric <= 1e-9, "{trigonometry:?}: {worst_metric}");
            // The cases the test is for are there.
            assert!(
                capsized > 0 && on_stops > 0,
                "{capsized} capsized, {on_stops} on stops"
            );
        }
    }

    /// A run's lane result does not depend on which runs share its
    /// ensemble nor on where it sits in it.
    #[test]
    fn a_run_ignores_its_neighbours() {
        let simulations = mixed();
        let ensemble = Ensemble::new();
        let all = ensemble.run(&simulations);
        let reordered: Vec<Simulation> = [5, 9, 0, 2, 7]
            .iter()
            .map(|&index| simulations[index].clone())
            .collect();
        let some = ensemble.run(&reordered);
        for (position, &index) in [5, 9, 0, 2, 7].iter().enumerate() {
            let (a, b) = (
                all[index].as_ref().unwrap(),
                some[position].as_ref().unwrap(),
            );
            assert_eq!(a, b, "run {index}");
        }
        // And alone in its ensemble.
        let single = ensemble.run(&simulations[3..4]);
        assert_eq!(single[0].as_ref().unwrap(), all[3].as_ref().unwrap());
    }

    /// Runs that fit no ensemble (adaptive method, regular sea) run alone,
    /// in their place in the list.
    #[test]
    fn other_runs_go_through_the_one_run_path() {
        let regular = Simulation::builder()
            .vessel(&jh750_stand_in())
            .double_gyro(jh750_stand_in_pair())
            .sea(Sea::Regular(
                gyrostab_sea::RegularWave::new(0.3, 3.0).unwrap(),
            ))
            .duration(30.0)
            .build()
            .unwrap();
        let adaptive = Simulation::builder()
            .vessel(&jh750_stand_in())
            .double_gyro(jh750_stand_in_pair())
            .sea(Sea::irregular(
                Jonswap::new(0.5, 3.0, 3.3).unwrap(),
                3,
                64,
                8.0,
            ))
            .dormand_prince(1e-6, 1e-9)
            .duration(30.0)
            .build()
            .unwrap();
        let simulations = vec![regular, double_gyro(4, 60.0, None), adaptive];
        let results = Ensemble::new().run(&simulations);
        assert_eq!(results[0].as_ref().unwrap(), &simulations[0].run().unwrap());
        assert_eq!(results[2].as_ref().unwrap(), &simulations[2].run().unwrap());
        assert!(results[1].is_ok());
    }
}
