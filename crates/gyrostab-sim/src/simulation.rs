//! The simulation: a vessel, its gyro units and a sea, checked when built,
//! run with the gyros on or off.

use gyrostab_gyro::{DoubleGyro, GyroUnit, Passive, PrecessionController};
use gyrostab_hydro::{RadiationMemory, RollModel, Vessel};
use gyrostab_ode::{
    Direction, DormandPrince, Event, Integrator, OdeSystem, Output, Rk4, SVector, Stop, TimeSpan,
    ZeroCrossing,
};
use gyrostab_sea::WaveExcitation;

use crate::error::{Result, SimError};
use crate::frequency::LinearisedSystem;
use crate::limits::{self, within};
use crate::metrics::RollReduction;
use crate::model::{CoupledModel, FoldedPair, Unit, as_passive, foldable_pair, shared_unit};
use crate::result::{AxisTorque, Capsize, RunMetrics, RunResult, TimeSeries, UnitSeries};
use crate::sea::{Record, Sea, TransferExcitation};
use crate::simulator::Simulator;
use crate::stability::rk4_largest_stable_step;

/// Most gyro units one simulation takes (the state has 2 + 2n components,
/// fixed at compile time for speed).
pub const MAX_UNITS: usize = 8;

/// The seed paper's fixed step, s.
pub const DEFAULT_STEP: f64 = 0.01;

/// Fraction of the largest stable RK4 step reported as the safe one.
const STEP_SAFETY: f64 = 0.9;

/// How the coupled equations are integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Method {
    /// Classic RK4 with a fixed step (s), as the seed paper.
    Rk4 {
        /// The step, s.
        step: f64,
    },
    /// Adaptive Dormand–Prince 5(4).
    DormandPrince {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
    },
}

impl Default for Method {
    fn default() -> Self {
        Method::Rk4 { step: DEFAULT_STEP }
    }
}

/// Unchecked settings of a [`Simulation`]; [`build`](Self::build) checks
/// them. A vessel and a duration are required; the sea defaults to calm, the
/// method to RK4 at 0.01 s, the output grid to the RK4 step (0.01 s for the
/// adaptive method).
#[derive(Debug, Clone, Default)]
pub struct SimulationBuilder {
    roll: Option<RollModel>,
    transfer: Option<TransferExcitation>,
    excitation: WaveExcitationModel,
    units: Vec<Unit>,
    sea: Sea,
    duration: Option<f64>,
    method: Method,
    output_interval: Option<f64>,
    capsize_angle: Option<f64>,
    initial_roll: f64,
    initial_roll_rate: f64,
}

impl SimulationBuilder {
    /// The vessel (its roll model, and its hydrodynamic database's wave
    /// excitation if it has one).
    pub fn vessel(mut self, vessel: &Vessel) -> Self {
        let roll = vessel.roll_model();
        self.transfer = vessel
            .shared_hydrodynamics()
            .filter(|hydrodynamics| hydrodynamics.excitation().is_some())
            .map(|hydrodynamics| TransferExcitation {
                hydrodynamics,
                heading: std::f64::consts::FRAC_PI_2,
                moment_per_slope: roll.wave_moment(1.0),
            });
        self.roll = Some(roll);
        self
    }

    /// The roll model directly (for users who have only the paper's
    /// normalised coefficients, say): the wave moment is the slope
    /// model's.
    pub fn roll_model(mut self, roll: RollModel) -> Self {
        self.roll = Some(roll);
        self.transfer = None;
        self
    }

    /// How the waves excite the roll (default:
    /// [`WaveExcitationModel::Automatic`]).
    pub fn wave_excitation(mut self, model: WaveExcitationModel) -> Self {
        self.excitation = model;
        self
    }

    /// Adds one gyro unit, with whatever controller it carries.
    pub fn unit<C>(mut self, unit: GyroUnit<C>) -> Self
    where
        C: PrecessionController + Clone + Send + Sync + 'static,
    {
        self.units.push(shared_unit(unit));
        self
    }

    /// Adds both units of a counter-rotating pair.
    pub fn double_gyro<C>(self, pair: DoubleGyro<C>) -> Self
    where
        C: PrecessionController + Clone + Send + Sync + 'static,
    {
        let [first, second] = pair.into_units();
        self.unit(first).unit(second)
    }

    /// The sea (default: calm).
    pub fn sea(mut self, sea: Sea) -> Self {
        self.sea = sea;
        self
    }

    /// Simulated time, s.
    pub fn duration(mut self, duration: f64) -> Self {
        self.duration = Some(duration);
        self
    }

    /// RK4 with a fixed step, s (the default, at 0.01 s).
    pub fn rk4(mut self, step: f64) -> Self {
        self.method = Method::Rk4 { step };
        self
    }

    /// Adaptive Dormand–Prince 5(4) with these tolerances.
    pub fn dormand_prince(mut self, rtol: f64, atol: f64) -> Self {
        self.method = Method::DormandPrince { rtol, atol };
        self
    }

    /// The integration method.
    pub fn method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }

    /// Spacing of the recorded series, s.
    pub fn output_interval(mut self, interval: f64) -> Self {
        self.output_interval = Some(interval);
        self
    }

    /// The roll angle (rad) at which the run stops as a capsize. Default: the
    /// restoring law's angle of vanishing stability, if it has one.
    pub fn capsize_angle(mut self, angle: f64) -> Self {
        self.capsize_angle = Some(angle);
        self
    }

    /// Initial roll angle (rad) and rate (rad/s); default upright at rest.
    pub fn initial_roll(mut self, angle: f64, rate: f64) -> Self {
        self.initial_roll = angle;
        self.initial_roll_rate = rate;
        self
    }

    /// Checks every setting, synthesises the sea, and checks that an RK4
    /// step is stable for every linearised mode (free precession and on the
    /// end stops).
    pub fn build(self) -> Result<Simulation> {
        let roll = self.roll.ok_or(SimError::Missing("vessel"))?;
        let duration = self.duration.ok_or(SimError::Missing("duration"))?;
        within(
            "duration",
            duration,
            limits::MIN_DURATION,
            limits::MAX_DURATION,
        )?;
        if self.units.len() > MAX_UNITS {
            return Err(SimError::TooManyUnits {
                count: self.units.len(),
                max: MAX_UNITS,
            });
        }
        let fixed_step = match self.method {
            Method::Rk4 { step } => {
                positive("step", step)?;
                within("step", step, 0.0, limits::MAX_STEP)?;
                Some(step)
            }
            Method::DormandPrince { rtol, atol } => {
                within("rtol", rtol, limits::MIN_RTOL, limits::MAX_RTOL)?;
                within("atol", atol, limits::MIN_ATOL, limits::MAX_ATOL)?;
                None
            }
        };
        let output_interval = self
            .output_interval
            .unwrap_or(fixed_step.unwrap_or(DEFAULT_STEP));
        positive("output_interval", output_interval)?;
        limits::check_grid(duration, output_interval, fixed_step, self.units.len())?;
        within(
            "initial_roll",
            self.initial_roll,
            -std::f64::consts::PI,
            std::f64::consts::PI,
        )?;
        within(
            "initial_roll_rate",
            self.initial_roll_rate,
            -limits::MAX_INITIAL_ROLL_RATE,
            limits::MAX_INITIAL_ROLL_RATE,
        )?;
        let capsize_angle = match self.capsize_angle {
            Some(angle) => {
                if !(angle > 0.0 && angle <= std::f64::consts::PI) {
                    return Err(SimError::InvalidSetting {
                        name: "capsize_angle",
                        value: angle,
                        expected: "an angle in (0, π] rad",
                    });
                }
                Some(angle)
            }
            None => roll.restoring().angle_of_vanishing_stability(),
        };
        if let Some(angle) = capsize_angle
            && self.initial_roll.abs() >= angle
        {
            // The capsize event fires on the roll rising through the angle:
            // a start past it would never see one.
            return Err(SimError::InvalidSetting {
                name: "initial_roll",
                value: self.initial_roll,
                expected: "an angle inside the capsize angle (the vessel would start capsized)",
            });
        }
        match fixed_step {
            Some(step) => check_rk4_step(&roll, &self.units, step)?,
            None => limits::check_adaptive_stiffness(&roll, &self.units, duration)?,
        }
        let transfer = match self.excitation {
            WaveExcitationModel::Automatic => self.transfer,
            WaveExcitationModel::Slope => None,
            WaveExcitationModel::Transfer => Some(
                self.transfer
                    .ok_or(SimError::Missing("a vessel with an excitation database"))?,
            ),
        };
        let record = self.sea.realise(duration, fixed_step, transfer.as_ref())?;
        Ok(Simulation {
            roll,
            transfer,
            units: self.units,
            sea: self.sea,
            record,
            duration,
            method: self.method,
            output_interval,
            capsize_angle,
            initial_state: [self.initial_roll, self.initial_roll_rate],
        })
    }
}

fn positive(name: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SimError::InvalidSetting {
            name,
            value,
            expected: "a positive, finite number",
        })
    }
}

/// Refuses an RK4 step beyond the stability bound of the system
/// linearised about upright ([`LinearisedSystem`], controller gains
/// included), the tighter of free precession and every unit in contact
/// with its end stop (the stop's spring and damper engaged: the stiffest
/// the system gets).
fn check_rk4_step(roll: &RollModel, units: &[Unit], step: f64) -> Result<()> {
    // The quadratic damper is not in the linearised system: judged at the
    // reference precession rate, its rate C2 β'/J must be inside RK4's
    // real-axis bound too.
    if let Some((unit, rate, limits::Stiffness::QuadraticDamping)) =
        limits::stiffest_unit(roll, units)
        && rate * step > limits::RK4_REAL_BOUND
    {
        let bound = limits::RK4_REAL_BOUND / rate;
        return Err(SimError::UnstableStep {
            step,
            largest_stable_step: bound,
            largest_safe_step: STEP_SAFETY * bound,
            mode: "quadratic precession damping at 1 rad/s",
            stiffest: (unit, limits::Stiffness::QuadraticDamping),
        });
    }
    let free = LinearisedSystem::new(roll, units)?;
    let on_stops = free.with_gyros(
        free.gyros()
            .iter()
            .zip(units)
            .map(|(gyro, unit)| match unit.end_stops() {
                Some(stops) => {
                    let omega = stops.natural_frequency();
                    let j = unit.gimbal_inertia();
                    gyro.restrained(2.0 * stops.damping_ratio() * omega * j, j * omega * omega)
                }
                None => *gyro,
            })
            .collect(),
    );
    let mut tightest: Option<(f64, &'static str)> = None;
    for (system, mode) in [
        (free, "coupled roll and precession modes"),
        (on_stops, "precession modes on the end stops"),
    ] {
        if let Some(bound) = rk4_largest_stable_step(&system.state_matrix())? {
            if tightest.is_none_or(|(least, _)| bound < least) {
                tightest = Some((bound, mode));
            }
        }
    }
    match tightest {
        Some((bound, mode)) if step > bound => Err(SimError::UnstableStep {
            step,
            largest_stable_step: bound,
            largest_safe_step: STEP_SAFETY * bound,
            mode,
            stiffest: limits::stiffest_unit(roll, units)
                .map_or((0, limits::Stiffness::Damping), |(unit, _, cause)| {
                    (unit, cause)
                }),
        }),
        _ => Ok(()),
    }
}

/// How the waves excite the roll.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WaveExcitationModel {
    /// The hull's excitation transfer function when the vessel has a
    /// hydrodynamic database with excitation, the slope model otherwise.
    #[default]
    Automatic,
    /// The slope model Δ·GM·r·α (DESIGN.md's, the seed paper's eq. 7).
    Slope,
    /// The excitation transfer function of the vessel's database, at beam
    /// seas (β = 90°), component by component: an error without one.
    Transfer,
}

/// A checked simulation of a vessel with gyro units in a sea.
///
/// ```
/// use gyrostab_gyro::presets::jh750_stand_in_pair;
/// use gyrostab_hydro::presets::jh750_stand_in;
/// use gyrostab_sea::Jonswap;
/// use gyrostab_sim::{Sea, Simulation};
///
/// // The 7.5 m stand-in with its double gyro in a short, steep sea.
/// let simulation = Simulation::builder()
///     .vessel(&jh750_stand_in())
///     .double_gyro(jh750_stand_in_pair())
///     .sea(Sea::irregular(Jonswap::new(0.5, 3.0, 3.3)?, 7, 256, 8.0))
///     .duration(150.0)
///     .build()?;
/// let comparison = simulation.compare()?;
/// assert!(comparison.reduction.by_standard_deviation > 0.5);
/// // Less roll with the gyros, by every measure.
/// let (off, on) = (&comparison.off.metrics.roll, &comparison.on.metrics.roll);
/// assert!(on.max_abs < off.max_abs && on.significant_amplitude < off.significant_amplitude);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone)]
pub struct Simulation {
    roll: RollModel,
    transfer: Option<TransferExcitation>,
    units: Vec<Unit>,
    sea: Sea,
    record: Record,
    duration: f64,
    method: Method,
    output_interval: f64,
    capsize_angle: Option<f64>,
    initial_state: [f64; 2],
}

impl std::fmt::Debug for Simulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("roll", &self.roll)
            .field("units", &self.units.len())
            .field("sea", &self.sea)
            .field("duration", &self.duration)
            .field("method", &self.method)
            .field("output_interval", &self.output_interval)
            .field("capsize_angle", &self.capsize_angle)
            .finish_non_exhaustive()
    }
}

/// A gyro-off and a gyro-on run in the same sea, and the roll reduction.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Comparison {
    /// The vessel alone (the seed paper's 0 rpm).
    pub off: RunResult,
    /// With the gyros.
    pub on: RunResult,
    /// Roll reduction by standard deviation, maximum and significant
    /// amplitude (all zero if the gyro-off roll is identically zero).
    pub reduction: RollReduction,
}

impl Simulation {
    /// Settings with their defaults.
    pub fn builder() -> SimulationBuilder {
        SimulationBuilder::default()
    }

    /// The roll model.
    pub fn roll_model(&self) -> &RollModel {
        &self.roll
    }

    /// The gyro units.
    pub fn units(&self) -> &[Unit] {
        &self.units
    }

    /// The sea as described.
    pub fn sea(&self) -> &Sea {
        &self.sea
    }

    /// The record the integrator reads.
    pub fn record(&self) -> &dyn WaveExcitation {
        self.record.excitation()
    }

    /// Simulated time, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The integration method.
    pub fn method(&self) -> Method {
        self.method
    }

    /// Output spacing, s.
    pub fn output_interval(&self) -> f64 {
        self.output_interval
    }

    /// The same simulation in the same sea with another seed (an irregular
    /// sea only).
    pub fn with_seed(&self, seed: u64) -> Result<Self> {
        let sea = self.sea.with_seed(seed)?;
        let fixed_step = match self.method {
            Method::Rk4 { step } => Some(step),
            Method::DormandPrince { .. } => None,
        };
        let record = sea.realise(self.duration, fixed_step, self.transfer.as_ref())?;
        Ok(Self {
            sea,
            record,
            ..self.clone()
        })
    }

    /// This simulation in another record of its sea, seed `seed` (an
    /// irregular sea only): the same as [`with_seed`](Self::with_seed), bit
    /// for bit, but the record is synthesised into the memory of the
    /// current one, when no clone shares it, and the spectrum's cells are
    /// not integrated again ([`gyrostab_sea::SampledWave::reseed`]). With
    /// [`run_in`](Self::run_in), a loop over seeds takes no fresh memory
    /// after its first run.
    ///
    /// # Errors
    /// [`SimError::NotIrregular`] for any other sea; as
    /// [`SimulationBuilder::build`] for the record.
    pub fn reseed(&mut self, seed: u64) -> Result<()> {
        let sea = self.sea.with_seed(seed)?;
        if let Record::Table(table) = &mut self.record
            && let Some(table) = std::sync::Arc::get_mut(table)
            && table.reseed(seed)?
        {
            self.sea = sea;
            return Ok(());
        }
        let fixed_step = match self.method {
            Method::Rk4 { step } => Some(step),
            Method::DormandPrince { .. } => None,
        };
        self.record = sea.realise(self.duration, fixed_step, self.transfer.as_ref())?;
        self.sea = sea;
        Ok(())
    }

    /// The same simulation with other gyro units (checked again).
    pub fn with_units(&self, units: Vec<Unit>) -> Result<Self> {
        if units.len() > MAX_UNITS {
            return Err(SimError::TooManyUnits {
                count: units.len(),
                max: MAX_UNITS,
            });
        }
        match self.method {
            Method::Rk4 { step } => check_rk4_step(&self.roll, &units, step)?,
            Method::DormandPrince { .. } => {
                limits::check_adaptive_stiffness(&self.roll, &units, self.duration)?;
            }
        }
        limits::check_grid(
            self.duration,
            self.output_interval,
            match self.method {
                Method::Rk4 { step } => Some(step),
                Method::DormandPrince { .. } => None,
            },
            units.len(),
        )?;
        Ok(Self {
            units,
            ..self.clone()
        })
    }

    /// Runs with the gyros.
    pub fn run(&self) -> Result<RunResult> {
        let mut simulator = Simulator::new();
        self.run_in(&mut simulator)?;
        Ok(simulator.into_result())
    }

    /// Runs the vessel alone in the same sea.
    pub fn run_gyros_off(&self) -> Result<RunResult> {
        let mut simulator = Simulator::new();
        self.run_gyros_off_in(&mut simulator)?;
        Ok(simulator.into_result())
    }

    /// Runs with the gyros, the series written into `simulator`'s memory
    /// (see [`Simulator`]): the same result as [`run`](Self::run), bit for
    /// bit, whatever `simulator` ran before.
    ///
    /// # Errors
    /// As [`run`](Self::run).
    pub fn run_in<'s>(&self, simulator: &'s mut Simulator) -> Result<&'s RunResult> {
        self.run_with(&self.units, simulator)
    }

    /// Runs the vessel alone in the same sea, the series written into
    /// `simulator`'s memory: the same result as
    /// [`run_gyros_off`](Self::run_gyros_off), bit for bit.
    ///
    /// # Errors
    /// As [`run`](Self::run).
    pub fn run_gyros_off_in<'s>(&self, simulator: &'s mut Simulator) -> Result<&'s RunResult> {
        self.run_with(&[], simulator)
    }

    /// Runs gyro-off and gyro-on and computes the roll reduction.
    pub fn compare(&self) -> Result<Comparison> {
        let off = self.run_gyros_off()?;
        let on = self.run()?;
        let reduction =
            RollReduction::between(&off.metrics.roll, &on.metrics.roll).unwrap_or(RollReduction {
                by_standard_deviation: 0.0,
                by_maximum: 0.0,
                by_significant_amplitude: 0.0,
            });
        Ok(Comparison { off, on, reduction })
    }

    fn run_with<'s>(&self, units: &[Unit], simulator: &'s mut Simulator) -> Result<&'s RunResult> {
        // Every unit series the simulator holds is lent to the run; those
        // it does not use are kept aside for the next.
        let (result, spare_units) = simulator.parts();
        result.series.units.append(spare_units);
        let capsize = self.integrate_units(units, &mut result.series)?;
        spare_units.extend(
            result
                .series
                .units
                .drain(units.len().min(result.series.units.len())..),
        );
        self.finish(&mut result.series);
        result.metrics = self.metrics(&result.series, units, capsize);
        match result.metrics.first_non_finite() {
            Some(figure) => Err(SimError::NonFiniteResult { figure }),
            None => Ok(result),
        }
    }

    /// Integrates with `units` into `series` (its memory reused) and
    /// derives every series but the total torque.
    fn integrate_units(&self, units: &[Unit], series: &mut TimeSeries) -> Result<Option<Capsize>> {
        match self.method {
            Method::Rk4 { step } => {
                let rk4 = Rk4::new(step)?;
                // Fast paths, each computing the same numbers as the general
                // one: a counter-rotating pair folded into one unit (RK4
                // only: an adaptive method's error norm would weigh the
                // folded states differently and choose other steps), passive
                // units without a dynamic call, the table read directly.
                match (foldable_pair(units), &self.record) {
                    (Some(unit), Record::Table(table)) => {
                        self.run_folded(&rk4, unit, table.as_ref(), series)
                    }
                    (Some(unit), Record::Other(record)) => {
                        self.run_folded(&rk4, unit, record.as_ref(), series)
                    }
                    (None, record) => match (as_passive(units), record) {
                        (Some(passive), Record::Table(table)) => {
                            self.run_units(&rk4, &passive, table.as_ref(), series)
                        }
                        (Some(passive), Record::Other(record)) => {
                            self.run_units(&rk4, &passive, record.as_ref(), series)
                        }
                        (None, Record::Table(table)) => {
                            self.run_units(&rk4, units, table.as_ref(), series)
                        }
                        (None, Record::Other(record)) => {
                            self.run_units(&rk4, units, record.as_ref(), series)
                        }
                    },
                }
            }
            Method::DormandPrince { rtol, atol } => {
                let solver = DormandPrince::builder()
                    .rtol(rtol)
                    .atol(atol)
                    .max_steps(limits::MAX_ADAPTIVE_STEPS)
                    .build()?;
                self.run_units(&solver, units, self.record.excitation(), series)
            }
        }
    }

    /// Runs `units` (the simulation's units, possibly as another controller
    /// type computing the same torques), one state pair each.
    fn run_units<I, C, W>(
        &self,
        integrator: &I,
        units: &[GyroUnit<C>],
        sea: &W,
        series: &mut TimeSeries,
    ) -> Result<Option<Capsize>>
    where
        I: Integrator,
        C: PrecessionController,
        W: WaveExcitation + ?Sized,
    {
        let model = CoupledModel {
            roll: self.roll,
            units,
            sea,
        };
        macro_rules! dispatch {
            ($($count:literal => $states:literal),*) => {
                match units.len() {
                    $($count => self.integrate::<$states, _, _>(integrator, &model, units.len(), series)?,)*
                    count => return Err(SimError::TooManyUnits { count, max: MAX_UNITS }),
                }
            };
        }
        // With a radiation memory, its states follow, padded to the most
        // a model has (`MAX_MEMORY_STATES` = 10).
        let capsize = if self.roll.memory().is_some() {
            dispatch!(0 => 12, 1 => 14, 2 => 16, 3 => 18, 4 => 20, 5 => 22, 6 => 24, 7 => 26, 8 => 28)
        } else {
            dispatch!(0 => 2, 1 => 4, 2 => 6, 3 => 8, 4 => 10, 5 => 12, 6 => 14, 7 => 16, 8 => 18)
        };
        self.derive_series(series, units, sea);
        Ok(capsize)
    }

    /// Runs a counter-rotating pair folded into its first unit
    /// ([`FoldedPair`]) and reports both units, the twin's series mirrored:
    /// β₂ = −β₁, β₂' = −β₁', the same roll torque and damper power, pitch
    /// and yaw torques of opposite sign.
    fn run_folded<W: WaveExcitation + ?Sized>(
        &self,
        rk4: &Rk4,
        unit: GyroUnit<Passive>,
        sea: &W,
        series: &mut TimeSeries,
    ) -> Result<Option<Capsize>> {
        // The memory's states follow the four, exactly as many as it has.
        let memory = self
            .roll
            .memory()
            .copied()
            .unwrap_or_else(RadiationMemory::none);
        let model = FoldedPair {
            roll: self.roll,
            unit,
            sea,
            memory,
        };
        // Both units' series stay allocated: the twin's are filled below.
        series.units.resize_with(2, UnitSeries::default);
        let capsize = match memory.states() {
            0 => self.integrate::<4, _, _>(rk4, &model, 1, series)?,
            2 => self.integrate::<6, _, _>(rk4, &model, 1, series)?,
            4 => self.integrate::<8, _, _>(rk4, &model, 1, series)?,
            6 => self.integrate::<10, _, _>(rk4, &model, 1, series)?,
            8 => self.integrate::<12, _, _>(rk4, &model, 1, series)?,
            _ => self.integrate::<{ 4 + gyrostab_hydro::MAX_MEMORY_STATES }, _, _>(
                rk4, &model, 1, series,
            )?,
        };
        self.derive_series(series, std::slice::from_ref(&unit), sea);
        let (first, twin) = series.units.split_at_mut(1);
        let (first, twin) = (&first[0], &mut twin[0]);
        twin.precession.clear();
        twin.precession
            .extend(first.precession.iter().map(|beta| -beta));
        twin.precession_rate.clear();
        twin.precession_rate
            .extend(first.precession_rate.iter().map(|rate| -rate));
        twin.torque.clear();
        twin.torque
            .extend(first.torque.iter().map(|torque| AxisTorque {
                roll: torque.roll,
                pitch: -torque.pitch,
                yaw: -torque.yaw,
            }));
        twin.damper_power.clear();
        twin.damper_power.extend_from_slice(&first.damper_power);
        Ok(capsize)
    }

    /// Integrates `model` and records time, roll, roll rate and the
    /// precession states of its first `units` units on the output grid.
    fn integrate<const N: usize, I, M>(
        &self,
        integrator: &I,
        model: &M,
        units: usize,
        series: &mut TimeSeries,
    ) -> Result<Option<Capsize>>
    where
        I: Integrator,
        M: OdeSystem<N>,
    {
        let span = TimeSpan::new(0.0, self.duration)?;
        let output = Output::grid(self.output_interval)?;
        let mut y0 = SVector::<f64, N>::zeros();
        y0[0] = self.initial_state[0];
        y0[1] = self.initial_state[1];
        let points = (self.duration / self.output_interval) as usize + 2;
        // The series' memory is kept from the last run: cleared, never
        // freed (a unit count that shrinks frees the extra units' series).
        if series.units.len() < units {
            series.units.resize_with(units, UnitSeries::default);
        }
        for values in [&mut series.time, &mut series.roll, &mut series.roll_rate] {
            values.clear();
            values.reserve(points);
        }
        for unit_series in series.units.iter_mut().take(units) {
            unit_series.precession.clear();
            unit_series.precession.reserve(points);
            unit_series.precession_rate.clear();
            unit_series.precession_rate.reserve(points);
        }
        // Only the states during the run; everything derived from them is
        // computed after it, in plain loops.
        let mut record = |t: f64, y: &SVector<f64, N>| {
            series.time.push(t);
            series.roll.push(y[0]);
            series.roll_rate.push(y[1]);
            for (index, unit_series) in series.units.iter_mut().take(units).enumerate() {
                unit_series.precession.push(y[2 + 2 * index]);
                unit_series.precession_rate.push(y[3 + 2 * index]);
            }
        };
        let capsize_event = self.capsize_angle.map(|angle| {
            ZeroCrossing::new(move |_t, y: &SVector<f64, N>| y[0].abs() - angle)
                .direction(Direction::Rising)
        });
        let events: Vec<&dyn Event<N>> = capsize_event
            .as_ref()
            .map(|event| event as &dyn Event<N>)
            .into_iter()
            .collect();
        let outcome = integrator.integrate(model, span, y0, output, &mut record, &events)?;
        let capsize = match (outcome.stop, self.capsize_angle) {
            (Stop::TerminalEvent { .. }, Some(angle)) => Some(Capsize {
                time: outcome.t,
                angle,
            }),
            _ => None,
        };
        Ok(capsize)
    }

    /// Fills in what follows from the recorded states: the wave slope and
    /// moment, and each unit's hull torque and damper power.
    fn derive_series<C, W>(&self, series: &mut TimeSeries, units: &[GyroUnit<C>], sea: &W)
    where
        C: PrecessionController,
        W: WaveExcitation + ?Sized,
    {
        series.wave_slope.clear();
        series
            .wave_slope
            .extend(series.time.iter().map(|&t| sea.slope(t)));
        series.wave_moment.clear();
        series.wave_moment.extend(
            series
                .wave_slope
                .iter()
                .map(|&slope| self.roll.wave_moment(slope)),
        );
        for (unit, unit_series) in units.iter().zip(&mut series.units) {
            unit_series.torque.clear();
            unit_series.torque.extend(
                series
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
                    }),
            );
            unit_series.damper_power.clear();
            unit_series.damper_power.extend(
                unit_series
                    .precession_rate
                    .iter()
                    .map(|&rate| unit.damper_power(rate)),
            );
        }
    }

    /// Sums the units' torques into `series.total_torque`.
    fn finish(&self, series: &mut TimeSeries) {
        series.total_torque.clear();
        series.total_torque.extend((0..series.time.len()).map(|k| {
            let mut total = AxisTorque::default();
            for unit_series in &series.units {
                let torque = unit_series.torque[k];
                total.roll += torque.roll;
                total.pitch += torque.pitch;
                total.yaw += torque.yaw;
            }
            total
        }));
    }

    /// The metrics of a finished run's `series`.
    fn metrics(&self, series: &TimeSeries, units: &[Unit], capsize: Option<Capsize>) -> RunMetrics {
        let stops: Vec<Option<f64>> = units
            .iter()
            .map(|unit| unit.end_stops().map(|stops| stops.max_angle()))
            .collect();
        RunMetrics::of(series, &stops, self.output_interval, capsize)
    }
}

/// What the lanes of an [`Ensemble`](crate::Ensemble) read of a simulation
/// beside its public accessors.
impl Simulation {
    /// The capsize angle the run stops at, if any, rad.
    pub(crate) fn capsize_setting(&self) -> Option<f64> {
        self.capsize_angle
    }

    /// Initial roll angle (rad) and rate (rad/s).
    pub(crate) fn initial_state(&self) -> [f64; 2] {
        self.initial_state
    }

    /// The record as a table, when it is one.
    pub(crate) fn table(&self) -> Option<&gyrostab_sea::SampledWave> {
        match &self.record {
            Record::Table(table) => Some(table.as_ref()),
            Record::Other(_) => None,
        }
    }
}
