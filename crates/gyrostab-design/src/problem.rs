//! The stabiliser design problem (the paper's eq. 37–44, done on a real
//! rotor): a vessel, its gyro units, the design seas and the limits, and
//! how one design is assessed.

use gyrostab_bfo::{Bounds, Problem};
use gyrostab_gyro::{GyroUnit, Rotor};
use gyrostab_hydro::{RollModel, Vessel};
use gyrostab_sim::frequency::{
    CUTOFF_SLACK, FrequencyResponse, HullMomentSpectrum, ResponseStatistics, excitation_of,
};
use gyrostab_sim::{
    Ensemble, LANES, RunResult, Sea, SimError, Simulation, Unit, WaveExcitationModel, shared_unit,
};

use crate::assessment::{Assessment, Constraint, RotorProperties, SeaPerformance};
use crate::envelope::EnvelopeAnalyser;
use crate::error::{DesignError, Result, non_negative, positive};
use crate::limits::{Drive, InstallationSpace, Material, PrecessionLimit};
use crate::seas::DesignSea;
use crate::variables::{Design, DesignSpace, NESTING_GAP};

/// How a design's roll is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Fidelity {
    /// The nonlinear coupled model integrated in time (RK4) over each
    /// design sea's fixed-seed record: end stops, cos β and the vessel's
    /// nonlinearity included.
    #[default]
    TimeDomain,
    /// The linearised model's roll standard deviation in each sea's
    /// spectrum ([`FrequencyResponse`]): some thirty times cheaper, blind
    /// to the stops — fast screening, to be checked in the time domain.
    /// A vessel with a hydrodynamic database brings A44(ω) and B44(ω)
    /// (its radiation memory) and its excitation X44(ω, β) at beam seas,
    /// as [`gyrostab_sim::frequency::predict_vessel_in_sea`] takes them.
    FrequencyDomain,
}

/// The third objective.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum SpeedObjective {
    /// f3 = Ω, the rotor speed (the paper's eq. 40).
    #[default]
    RotorSpeed,
    /// f3 = the peak spin-up power n·I_spin·Ω²/t_s of a constant-torque
    /// spin-up to Ω in `spin_up_time` seconds (the drive's rating).
    SpinUpPower {
        /// Time to reach full speed, s.
        spin_up_time: f64,
    },
}

/// Duration of each design sea's record unless set, s (the paper's 150 s).
pub const DEFAULT_DURATION: f64 = 150.0;

/// Allowable stress of the default steel rotor's parts, Pa: about half the
/// yield stress of a structural steel (S355), a usual margin for rotating
/// parts.
pub const DEFAULT_ALLOWABLE_STRESS: f64 = 180e6;

/// The design problem: minimise (1 − S, rotor mass, rotor speed) over the
/// free variables of a [`DesignSpace`], under the constraints listed by
/// [`StabiliserProblem::constraint_names`] (each g ≤ 0).
///
/// - S is the roll reduction by standard deviation (eq. 36),
///   1 − σ_on/σ_off, averaged over the design seas with their occurrence
///   weights; σ_off is computed once.
/// - The mass and the speed (or spin-up power) enter relative to the
///   reference design's, so all three objectives are of order one and the
///   ideal-point distance of eq. 48 weighs them evenly.
/// - Every unit is the same design; an even number of units runs in
///   counter-rotating pairs (the paper's double gyro).
/// - Mass, spin inertia, h0 and J come from the rotor's geometry
///   ([`Rotor`]), never set by hand: J is the rotor's transverse inertia
///   plus the frame's.
/// - The vessel goes into every run whole, as
///   [`Simulation::builder`]`().vessel(..)` takes it: a vessel with a
///   hydrodynamic database (e.g.
///   `gyrostab_hydro::presets::jh750_bem_stand_in`) keeps its radiation
///   memory (A44(ω), B44(ω)) and its wave excitation X44(ω, β), in both
///   fidelities. The design seas are long-crested beam seas (β = 90°),
///   the heading the simulation layer gives a database's excitation; each
///   sea's cut-off must lie within the database's frequencies.
///
/// ```no_run
/// use gyrostab_design::{DesignSea, DesignSpace, Fidelity, StabiliserProblem, Variable, presets};
/// use gyrostab_sea::PiersonMoskowitz;
///
/// let reference = presets::jh750_reference_design();
/// let problem = StabiliserProblem::builder()
///     .vessel(&gyrostab_hydro::presets::jh750_linear_stand_in())
///     .units(2)
///     .frame_inertia(presets::JH750_FRAME_INERTIA)
///     .sea(DesignSea::new("na_7s", PiersonMoskowitz::from_hs_t1(2.5, 7.0)?))
///     .reference(reference)
///     .space(DesignSpace::fixed_at(reference).free(Variable::Damping, 5.0, 70.0).build()?)
///     .fidelity(Fidelity::FrequencyDomain)
///     .build()?;
/// let assessment = problem.assess(&reference)?;
/// // The reference's thin end plates carry the rim's pull above the
/// // allowable stress, and its light damping lets the precession reach
/// // the stops in the 7 s sea.
/// let violated: Vec<_> = assessment.violated().map(|c| c.name).collect();
/// assert_eq!(violated, ["rotor_stress", "precession_within_limit"]);
/// assert_eq!(assessment.rotor.stress.governing(), gyrostab_gyro::StressedPart::Plates);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct StabiliserProblem {
    /// The vessel, its hydrodynamic database (if any) included.
    vessel: Vessel,
    /// The vessel's roll model (its radiation memory included).
    roll: RollModel,
    displacement_mass: f64,
    units: usize,
    frame_inertia: f64,
    max_precession: f64,
    material: Material,
    installation: Option<InstallationSpace>,
    drive: Option<Drive>,
    mass_range: [Option<f64>; 2],
    reduction_range: [Option<f64>; 2],
    precession_limit: PrecessionLimit,
    envelope_cutoff: f64,
    envelope_growth: Option<f64>,
    seas: Vec<SeaCase>,
    duration: f64,
    fidelity: Fidelity,
    speed_objective: SpeedObjective,
    space: DesignSpace,
    reference: Design,
    reference_mass: f64,
    reference_speed_measure: f64,
    constraint_names: Vec<&'static str>,
}

/// One design sea, ready to assess designs in.
#[derive(Debug, Clone)]
struct SeaCase {
    sea: DesignSea,
    /// Occurrence weight normalised over the problem's seas.
    weight: f64,
    /// The sea's simulation (with the reference units, replaced per design).
    simulation: Simulation,
    /// Gyros-off roll statistics in the time domain, rad.
    off_std: f64,
    off_max: f64,
    off_significant: f64,
    /// Gyros-off roll standard deviation in the frequency domain, rad.
    off_std_frequency: f64,
    /// The reference design's high-frequency envelope area, N m s.
    reference_envelope: f64,
    /// The area below which no growth counts: 1 % of the reference total
    /// roll torque's mean |τ| over the record, N m s.
    envelope_floor: f64,
    /// The envelope area's transforms, planned once for the record length.
    envelope: EnvelopeAnalyser,
}

/// Settings of a [`StabiliserProblem`], checked by
/// [`StabiliserProblemBuilder::build`].
#[derive(Debug, Clone)]
pub struct StabiliserProblemBuilder {
    vessel: Option<Vessel>,
    units: usize,
    frame_inertia: f64,
    max_precession: f64,
    material: Option<Material>,
    installation: Option<InstallationSpace>,
    drive: Option<Drive>,
    mass_range: [Option<f64>; 2],
    reduction_range: [Option<f64>; 2],
    precession_limit: PrecessionLimit,
    envelope_cutoff: Option<f64>,
    envelope_growth: Option<f64>,
    seas: Vec<DesignSea>,
    duration: f64,
    step: f64,
    fidelity: Fidelity,
    speed_objective: SpeedObjective,
    space: Option<DesignSpace>,
    reference: Option<Design>,
}

impl Default for StabiliserProblemBuilder {
    fn default() -> Self {
        Self {
            vessel: None,
            units: 2,
            frame_inertia: 0.0,
            max_precession: 70f64.to_radians(),
            material: None,
            installation: None,
            drive: None,
            mass_range: [None, None],
            reduction_range: [None, None],
            precession_limit: PrecessionLimit::within_stops(),
            envelope_cutoff: None,
            envelope_growth: None,
            seas: Vec::new(),
            duration: DEFAULT_DURATION,
            step: gyrostab_sim::DEFAULT_STEP,
            fidelity: Fidelity::TimeDomain,
            speed_objective: SpeedObjective::RotorSpeed,
            space: None,
            reference: None,
        }
    }
}

impl StabiliserProblemBuilder {
    /// The vessel (required), with its hydrodynamic database if it has
    /// one: its radiation memory and its excitation transfer function (at
    /// beam seas) then act in both fidelities, as in the simulation
    /// layer's runs of the vessel.
    pub fn vessel(mut self, vessel: &Vessel) -> Self {
        self.vessel = Some(vessel.clone());
        self
    }

    /// Number of identical units, 1 to [`gyrostab_sim::MAX_UNITS`]
    /// (default 2, a counter-rotating pair).
    pub fn units(mut self, units: usize) -> Self {
        self.units = units;
        self
    }

    /// Inertia of each unit's frame about its precession axis, kg m²
    /// (default 0): J = this + the rotor's transverse inertia.
    pub fn frame_inertia(mut self, frame_inertia: f64) -> Self {
        self.frame_inertia = frame_inertia;
        self
    }

    /// The end stops ±β_max, rad (default 70°).
    pub fn max_precession(mut self, max_precession: f64) -> Self {
        self.max_precession = max_precession;
        self
    }

    /// The end stops ±β_max given in degrees (the edge unit).
    pub fn max_precession_deg(self, max_precession_deg: f64) -> Self {
        self.max_precession(max_precession_deg.to_radians())
    }

    /// The rotor's material (default steel, allowable stress
    /// [`DEFAULT_ALLOWABLE_STRESS`]).
    pub fn material(mut self, material: Material) -> Self {
        self.material = Some(material);
        self
    }

    /// The installation space (default none).
    pub fn installation(mut self, space: InstallationSpace) -> Self {
        self.installation = Some(space);
        self
    }

    /// The spin drive (default none).
    pub fn drive(mut self, drive: Drive) -> Self {
        self.drive = Some(drive);
        self
    }

    /// Bounds on the total rotor mass of all units, kg (eq. 43's a8, a9;
    /// either may be `None`).
    pub fn mass_range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.mass_range = [min, max];
        self
    }

    /// Bounds on the weighted roll reduction S, as a fraction (eq. 43's
    /// a10, a11; either may be `None`).
    pub fn reduction_range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.reduction_range = [min, max];
        self
    }

    /// How much the precession may use its stops (default: never).
    pub fn precession_limit(mut self, limit: PrecessionLimit) -> Self {
        self.precession_limit = limit;
        self
    }

    /// The cut-off of the high-frequency envelope area, rad/s (default:
    /// three times the vessel's natural roll frequency).
    pub fn envelope_cutoff(mut self, cutoff: f64) -> Self {
        self.envelope_cutoff = Some(cutoff);
        self
    }

    /// Keep the high-frequency envelope area within (1 + `growth`) times
    /// the reference design's in every sea (time domain only; default: no
    /// such constraint, the area is only reported).
    pub fn envelope_growth(mut self, growth: f64) -> Self {
        self.envelope_growth = Some(growth);
        self
    }

    /// Adds a design sea (at least one is required).
    pub fn sea(mut self, sea: DesignSea) -> Self {
        self.seas.push(sea);
        self
    }

    /// Adds design seas.
    pub fn seas(mut self, seas: impl IntoIterator<Item = DesignSea>) -> Self {
        self.seas.extend(seas);
        self
    }

    /// Duration of each sea's record, s (default [`DEFAULT_DURATION`]).
    pub fn duration(mut self, duration: f64) -> Self {
        self.duration = duration;
        self
    }

    /// The RK4 step of the time-domain runs, s (default 0.01).
    pub fn step(mut self, step: f64) -> Self {
        self.step = step;
        self
    }

    /// How designs are assessed (default time domain).
    pub fn fidelity(mut self, fidelity: Fidelity) -> Self {
        self.fidelity = fidelity;
        self
    }

    /// The third objective (default the rotor speed).
    pub fn speed_objective(mut self, objective: SpeedObjective) -> Self {
        self.speed_objective = objective;
        self
    }

    /// The search space (required).
    pub fn space(mut self, space: DesignSpace) -> Self {
        self.space = Some(space);
        self
    }

    /// The reference (initial) design: the objectives are relative to it,
    /// the envelope growth is measured from it (required).
    pub fn reference(mut self, design: Design) -> Self {
        self.reference = Some(design);
        self
    }

    /// Checks everything, synthesises each sea's record and runs it with
    /// the gyros off.
    ///
    /// # Errors
    /// [`DesignError::InvalidSetting`] naming a missing or bad setting,
    /// [`DesignError::NoDesignSea`], [`DesignError::InvalidReference`] if
    /// the reference is not a rotor, [`DesignError::CapsizesWithoutGyros`],
    /// [`DesignError::CutoffAboveDatabase`] for a sea reaching above the
    /// vessel's hydrodynamic database, and the simulation layer's errors
    /// (a step too large for the reference units, a bad sea).
    pub fn build(self) -> Result<StabiliserProblem> {
        let missing = |field| DesignError::InvalidSetting {
            field,
            value: f64::NAN,
            expected: "set",
        };
        let vessel = self.vessel.ok_or(missing("vessel"))?;
        let space = self.space.ok_or(missing("space"))?;
        let reference = self.reference.ok_or(missing("reference"))?;
        if self.units == 0 || self.units > gyrostab_sim::MAX_UNITS {
            return Err(DesignError::InvalidSetting {
                field: "units",
                value: self.units as f64,
                expected: "between 1 and 8",
            });
        }
        if self.seas.is_empty() {
            return Err(DesignError::NoDesignSea);
        }
        let frame_inertia = non_negative("frame_inertia", self.frame_inertia)?;
        let max_precession = positive("max_precession", self.max_precession)?;
        let material = match self.material {
            Some(material) => material,
            None => Material::steel(DEFAULT_ALLOWABLE_STRESS)?,
        };
        for (field, bound) in [
            ("min_mass", self.mass_range[0]),
            ("max_mass", self.mass_range[1]),
        ] {
            if let Some(value) = bound {
                positive(field, value)?;
            }
        }
        check_reduction_range(self.reduction_range)?;
        if let Some(growth) = self.envelope_growth {
            non_negative("envelope_growth", growth)?;
        }
        if let SpeedObjective::SpinUpPower { spin_up_time } = self.speed_objective {
            positive("spin_up_time", spin_up_time)?;
        }
        let duration = positive("duration", self.duration)?;
        let step = positive("step", self.step)?;
        // The hull's excitation is known up to the database's highest
        // frequency (the simulation layer refuses a record reaching past
        // it): name the sea here rather than leave a bare `cutoff`.
        if let Some(highest) = database_highest_frequency(&vessel) {
            if let Some(sea) = self
                .seas
                .iter()
                .find(|sea| sea.cutoff() > highest * (1.0 + CUTOFF_SLACK))
            {
                return Err(DesignError::CutoffAboveDatabase {
                    sea: sea.name().to_owned(),
                    cutoff: sea.cutoff(),
                    highest,
                });
            }
        }
        let roll = vessel.roll_model();
        let envelope_cutoff = match self.envelope_cutoff {
            Some(cutoff) => positive("envelope_cutoff", cutoff)?,
            None => {
                3.0 * roll
                    .natural_frequency()
                    .map_err(|_| missing("envelope_cutoff"))?
            }
        };
        let reference_rotor = Rotor::new(reference.dimensions, material.density())
            .map_err(DesignError::InvalidReference)?;
        positive("reference rotor_speed", reference.spin_rate)?;
        positive("reference damping", reference.damping)?;

        let total_weight: f64 = self.seas.iter().map(DesignSea::occurrence_weight).sum();
        let mut problem = StabiliserProblem {
            displacement_mass: vessel.displacement_mass(),
            vessel,
            roll,
            units: self.units,
            frame_inertia,
            max_precession,
            material,
            installation: self.installation,
            drive: self.drive,
            mass_range: self.mass_range,
            reduction_range: self.reduction_range,
            precession_limit: self.precession_limit,
            envelope_cutoff,
            envelope_growth: self.envelope_growth,
            seas: Vec::with_capacity(self.seas.len()),
            duration,
            fidelity: self.fidelity,
            speed_objective: self.speed_objective,
            space,
            reference,
            reference_mass: self.units as f64 * reference_rotor.mass(),
            reference_speed_measure: 1.0,
            constraint_names: Vec::new(),
        };
        problem.reference_speed_measure =
            problem.speed_measure(&reference_rotor, reference.spin_rate);
        let reference_units = problem.units_of(&reference, &reference_rotor)?;
        for sea in self.seas {
            // The vessel whole (not its roll model alone, which would take
            // the slope model's wave moment): with a database, its
            // excitation at beam seas; without, exactly the roll model's
            // run.
            let simulation = Simulation::builder()
                .vessel(&problem.vessel)
                .sea(Sea::Irregular(gyrostab_sim::IrregularSea {
                    spectrum: sea.spectrum().clone(),
                    seed: sea.phase_seed(),
                    components: sea.components(),
                    cutoff: sea.cutoff(),
                }))
                .duration(duration)
                .rk4(step)
                .build()?
                .with_units(reference_units.clone())?;
            let off = simulation.run_gyros_off()?;
            if let Some(capsize) = off.metrics.capsize {
                return Err(DesignError::CapsizesWithoutGyros {
                    sea: sea.name().to_owned(),
                    time: capsize.time,
                });
            }
            let off_std_frequency = problem.frequency_statistics(&sea, &[])?.roll_std;
            let on = simulation.run()?;
            let torque: Vec<f64> = on.series.total_torque.iter().map(|t| t.roll).collect();
            let interval = simulation.output_interval();
            let envelope = EnvelopeAnalyser::new(torque.len(), interval, envelope_cutoff)?;
            let reference_envelope = envelope.area(&torque)?;
            let mean_torque =
                torque.iter().map(|t| t.abs()).sum::<f64>() / torque.len().max(1) as f64;
            problem.seas.push(SeaCase {
                weight: sea.occurrence_weight() / total_weight,
                sea,
                simulation,
                off_std: off.metrics.roll.standard_deviation,
                off_max: off.metrics.roll.max_abs,
                off_significant: off.metrics.roll.significant_amplitude,
                off_std_frequency,
                reference_envelope,
                envelope_floor: 0.01 * mean_torque * duration,
                envelope,
            });
        }
        problem.constraint_names = problem.active_constraints();
        Ok(problem)
    }
}

impl StabiliserProblem {
    /// Settings with their defaults.
    pub fn builder() -> StabiliserProblemBuilder {
        StabiliserProblemBuilder::default()
    }

    /// The same problem assessed at another fidelity.
    pub fn with_fidelity(&self, fidelity: Fidelity) -> Self {
        let mut problem = self.clone();
        problem.fidelity = fidelity;
        problem.constraint_names = problem.active_constraints();
        problem
    }

    /// The same problem over another search space.
    pub fn with_space(&self, space: DesignSpace) -> Self {
        Self {
            space,
            ..self.clone()
        }
    }

    /// The same problem with other bounds on the weighted roll reduction.
    ///
    /// # Errors
    /// [`DesignError::InvalidSetting`] for a bound that is not a finite
    /// fraction below 1.
    pub fn with_reduction_range(&self, min: Option<f64>, max: Option<f64>) -> Result<Self> {
        check_reduction_range([min, max])?;
        let mut problem = self.clone();
        problem.reduction_range = [min, max];
        problem.constraint_names = problem.active_constraints();
        Ok(problem)
    }

    /// The bounds on the weighted roll reduction, [min, max] (fractions).
    pub fn reduction_range(&self) -> [Option<f64>; 2] {
        self.reduction_range
    }

    /// How designs are assessed.
    pub fn fidelity(&self) -> Fidelity {
        self.fidelity
    }

    /// The search space.
    pub fn space(&self) -> &DesignSpace {
        &self.space
    }

    /// The reference (initial) design.
    pub fn reference(&self) -> &Design {
        &self.reference
    }

    /// Number of units.
    pub fn unit_count(&self) -> usize {
        self.units
    }

    /// The vessel, its hydrodynamic database (if any) included.
    pub fn vessel(&self) -> &Vessel {
        &self.vessel
    }

    /// The vessel's displacement, kg.
    pub fn displacement_mass(&self) -> f64 {
        self.displacement_mass
    }

    /// The end stops β_max, rad.
    pub fn max_precession(&self) -> f64 {
        self.max_precession
    }

    /// The envelope area's cut-off, rad/s.
    pub fn envelope_cutoff(&self) -> f64 {
        self.envelope_cutoff
    }

    /// The design seas' names, in order.
    pub fn sea_names(&self) -> Vec<&str> {
        self.seas.iter().map(|case| case.sea.name()).collect()
    }

    /// The design seas, in order.
    pub fn seas(&self) -> impl Iterator<Item = &DesignSea> {
        self.seas.iter().map(|case| &case.sea)
    }

    /// The objectives' names: `["one_minus_reduction",
    /// "relative_mass", "relative_speed"]` (or `"relative_spin_up_power"`).
    pub fn objective_names(&self) -> [&'static str; 3] {
        [
            "one_minus_reduction",
            "relative_mass",
            match self.speed_objective {
                SpeedObjective::RotorSpeed => "relative_speed",
                SpeedObjective::SpinUpPower { .. } => "relative_spin_up_power",
            },
        ]
    }

    /// The names of the constraints g ≤ 0, in the order of an
    /// [`Assessment`]'s and of [`Problem::evaluate`]'s output.
    pub fn constraint_names(&self) -> &[&'static str] {
        &self.constraint_names
    }

    /// The gyro units of a design (a real rotor; see [`Design`]).
    ///
    /// # Errors
    /// [`DesignError::Gyro`] if the design is not a rotor or a unit
    /// setting is refused.
    pub fn units_for(&self, design: &Design) -> Result<Vec<Unit>> {
        let rotor = Rotor::new(design.dimensions, self.material.density())?;
        self.units_of(design, &rotor)
    }

    /// The design run in the time domain in design sea `sea` (an index
    /// into [`StabiliserProblem::sea_names`]), gyros on.
    ///
    /// # Errors
    /// [`DesignError::InvalidSetting`] for a sea index out of range, and as
    /// [`StabiliserProblem::units_for`] and [`Simulation::run`].
    pub fn simulate(&self, design: &Design, sea: usize) -> Result<RunResult> {
        let case = self.case(sea)?;
        Ok(self.simulation_for(case, &self.units_for(design)?)?.run()?)
    }

    /// The vessel alone in design sea `sea`.
    ///
    /// # Errors
    /// As [`StabiliserProblem::simulate`].
    pub fn simulate_gyros_off(&self, sea: usize) -> Result<RunResult> {
        Ok(self.case(sea)?.simulation.run_gyros_off()?)
    }

    /// The design an optimiser's vector `x` (the free values, in
    /// design-vector order) stands for: decoded, its rotor's nesting
    /// restored ([`Design::repaired`]) and clamped into the box. Every
    /// point of the box thus names a real rotor, and an optimum lying on
    /// D2 → D1 or H2 = H1 is a whole region of the box rather than a thin
    /// diagonal the optimiser's steps would rarely hit.
    pub fn design_of(&self, x: &[f64]) -> Design {
        self.space.clamp(&self.space.decode(x).repaired())
    }

    /// Assesses `design` at the problem's fidelity.
    ///
    /// # Errors
    /// As [`StabiliserProblem::assess_at`].
    pub fn assess(&self, design: &Design) -> Result<Assessment> {
        self.assess_at(design, self.fidelity)
    }

    /// Assesses `design` at `fidelity`: derived quantities, per-sea roll,
    /// objectives and constraints. A design whose dimensions do not make a
    /// rotor is assessed on the nearest rotor, and its ordering constraints
    /// say by how much it misses.
    ///
    /// # Errors
    /// A simulation refused or failed (e.g. a damping so high that the
    /// RK4 step is unstable), a linearisation that does not converge.
    pub fn assess_at(&self, design: &Design, fidelity: Fidelity) -> Result<Assessment> {
        let evaluated = design.repaired();
        let rotor = Rotor::new(evaluated.dimensions, self.material.density())?;
        let units = self.units_of(&evaluated, &rotor)?;
        let properties = self.rotor_properties(&rotor, &evaluated, &units)?;
        let mut seas = Vec::with_capacity(self.seas.len());
        match fidelity {
            Fidelity::TimeDomain => {
                let simulations = self
                    .seas
                    .iter()
                    .map(|case| self.simulation_for(case, &units))
                    .collect::<Result<Vec<_>>>()?;
                // With at least a full ensemble of seas, the design in every
                // sea at once, in lanes (gyrostab_sim::Ensemble: each run
                // the one it is alone, to round-off). With fewer, lanes
                // would sit empty: the lanes run no faster per run than
                // the one-run path yet (docs/benchmarks.md), so the seas
                // run one by one. A vessel with a radiation memory never
                // goes in lanes (their state holds no memory states): its
                // seas run one by one too. The choice depends only on the
                // problem, so a design's figures do not depend on what
                // else runs.
                let runs: Vec<_> = if simulations.len() >= LANES && self.roll.memory().is_none() {
                    Ensemble::new().run(&simulations)
                } else {
                    simulations
                        .iter()
                        .map(|simulation| simulation.run())
                        .collect()
                };
                for (case, run) in self.seas.iter().zip(runs) {
                    seas.push(self.time_domain(case, &run?)?);
                }
            }
            Fidelity::FrequencyDomain => {
                for case in &self.seas {
                    seas.push(self.frequency_domain(case, &units)?);
                }
            }
        }
        let reduction: f64 = self
            .seas
            .iter()
            .zip(&seas)
            .map(|(case, performance)| case.weight * performance.reduction)
            .sum();
        let total_mass = self.units as f64 * properties.mass;
        let speed_measure = self.speed_measure(&rotor, evaluated.spin_rate);
        let objectives = [
            1.0 - reduction,
            total_mass / self.reference_mass,
            speed_measure / self.reference_speed_measure,
        ];
        let constraints =
            self.constraint_values(design, &properties, total_mass, reduction, &seas, fidelity);
        Ok(Assessment {
            design: *design,
            fidelity,
            units: self.units,
            rotor: properties,
            total_mass,
            total_angular_momentum: self.units as f64 * properties.angular_momentum,
            seas,
            reduction,
            objectives,
            constraints,
        })
    }

    fn case(&self, sea: usize) -> Result<&SeaCase> {
        self.seas.get(sea).ok_or(DesignError::InvalidSetting {
            field: "sea",
            value: sea as f64,
            expected: "an index of a design sea",
        })
    }

    fn units_of(&self, design: &Design, rotor: &Rotor) -> Result<Vec<Unit>> {
        let unit = GyroUnit::builder()
            .rotor(*rotor, design.spin_rate)
            .frame_inertia(self.frame_inertia)
            .damping(design.damping)
            .max_precession(self.max_precession)
            .build()?;
        // Counter-rotating pairs: every second unit is its predecessor's twin.
        Ok((0..self.units)
            .map(|k| {
                if k % 2 == 0 {
                    shared_unit(unit)
                } else {
                    shared_unit(unit.counter_rotating())
                }
            })
            .collect())
    }

    fn rotor_properties(
        &self,
        rotor: &Rotor,
        design: &Design,
        units: &[Unit],
    ) -> Result<RotorProperties> {
        let stress = rotor.check_stress(
            design.spin_rate,
            self.material.poisson_ratio(),
            self.material.allowable_stress(),
        )?;
        Ok(RotorProperties {
            mass: rotor.mass(),
            spin_inertia: rotor.spin_inertia(),
            transverse_inertia: rotor.transverse_inertia(),
            gimbal_inertia: units[0].gimbal_inertia(),
            angular_momentum: rotor.angular_momentum(design.spin_rate),
            rim_speed: rotor.rim_speed(design.spin_rate),
            hoop_stress: stress.rim,
            stress,
            stress_utilisation: stress.utilisation(),
            spin_energy: rotor.spin_energy(design.spin_rate),
        })
    }

    /// Ω, or the peak spin-up power of all units.
    fn speed_measure(&self, rotor: &Rotor, spin_rate: f64) -> f64 {
        match self.speed_objective {
            SpeedObjective::RotorSpeed => spin_rate,
            SpeedObjective::SpinUpPower { spin_up_time } => {
                self.units as f64 * rotor.spin_inertia() * spin_rate * spin_rate / spin_up_time
            }
        }
    }

    /// The sea's simulation with `units` aboard.
    fn simulation_for(&self, case: &SeaCase, units: &[Unit]) -> Result<Simulation> {
        Ok(match case.simulation.with_units(units.to_vec()) {
            Ok(simulation) => simulation,
            // A unit stiffer than RK4 can carry at the design step (a high
            // C/J): this design alone is integrated at the largest whole
            // fraction of the step that is safe, on the same wave record.
            Err(SimError::UnstableStep {
                step,
                largest_safe_step,
                ..
            }) => {
                let divisions = (step / largest_safe_step).ceil().max(2.0);
                Simulation::builder()
                    .vessel(&self.vessel)
                    .sea(case.simulation.sea().clone())
                    .duration(self.duration)
                    .rk4(step / divisions)
                    .output_interval(case.simulation.output_interval())
                    .build()?
                    .with_units(units.to_vec())?
            }
            Err(error) => return Err(error.into()),
        })
    }

    /// The performance in `case`'s sea of the design whose run is `run`.
    fn time_domain(&self, case: &SeaCase, run: &RunResult) -> Result<SeaPerformance> {
        let metrics = &run.metrics;
        let torque: Vec<f64> = run.series.total_torque.iter().map(|t| t.roll).collect();
        // A run cut short by a capsize has a shorter record than planned.
        let envelope = if torque.len() == case.envelope.length() {
            case.envelope.area(&torque)?
        } else {
            EnvelopeAnalyser::new(
                torque.len(),
                case.simulation.output_interval(),
                self.envelope_cutoff,
            )?
            .area(&torque)?
        };
        let time_on_stops = metrics
            .precession
            .iter()
            .map(|p| p.time_on_stops)
            .fold(0.0, f64::max)
            / self.duration;
        let ratio = |on: f64, off: f64| if off > 0.0 { 1.0 - on / off } else { 0.0 };
        Ok(SeaPerformance {
            name: case.sea.name().to_owned(),
            weight: case.weight,
            roll_std_off: case.off_std,
            roll_std_on: metrics.roll.standard_deviation,
            reduction: ratio(metrics.roll.standard_deviation, case.off_std),
            reduction_by_maximum: Some(ratio(metrics.roll.max_abs, case.off_max)),
            reduction_by_significant: Some(ratio(
                metrics.roll.significant_amplitude,
                case.off_significant,
            )),
            max_precession: metrics.max_precession,
            time_on_stops,
            envelope_area: Some(envelope),
            reference_envelope_area: case.reference_envelope,
            capsized: metrics.capsize.is_some(),
        })
    }

    /// The linearised roll in `sea` with `units` (none: gyros off). The
    /// wave moment is the database's X44(ω, 90°) when the vessel has one,
    /// |X44|² S_ζ below the sea's cut-off, as the time domain's record
    /// takes it; the slope model's Δ·GM·r·α otherwise. The radiation
    /// memory is in the roll model either way.
    fn frequency_statistics(&self, sea: &DesignSea, units: &[Unit]) -> Result<ResponseStatistics> {
        let response = if units.is_empty() {
            FrequencyResponse::without_gyros(&self.roll)?
        } else {
            FrequencyResponse::new(&self.roll, units)?
        };
        let elevation = sea.spectrum().as_ref();
        Ok(match database_excitation(&self.vessel) {
            None => response.in_sea(elevation, sea.cutoff())?,
            Some(excitation) => response.in_moment_spectrum(&HullMomentSpectrum::new(
                elevation,
                excitation,
                BEAM_SEAS,
                sea.cutoff(),
            )?)?,
        })
    }

    fn frequency_domain(&self, case: &SeaCase, units: &[Unit]) -> Result<SeaPerformance> {
        let statistics = self.frequency_statistics(&case.sea, units)?;
        let mut max_precession: f64 = 0.0;
        let mut time_on_stops: f64 = 0.0;
        for (&sigma, &rate) in statistics
            .precession_std
            .iter()
            .zip(&statistics.precession_rate_std)
        {
            max_precession = max_precession.max(expected_maximum(sigma, rate, self.duration));
            if sigma > 0.0 {
                // A Gaussian β spends the fraction erfc(β_max / (√2 σ_β))
                // beyond ±β_max.
                time_on_stops = time_on_stops.max(libm::erfc(
                    self.max_precession / (std::f64::consts::SQRT_2 * sigma),
                ));
            }
        }
        let off = case.off_std_frequency;
        Ok(SeaPerformance {
            name: case.sea.name().to_owned(),
            weight: case.weight,
            roll_std_off: off,
            roll_std_on: statistics.roll_std,
            reduction: if off > 0.0 {
                1.0 - statistics.roll_std / off
            } else {
                0.0
            },
            reduction_by_maximum: None,
            reduction_by_significant: None,
            max_precession,
            time_on_stops,
            envelope_area: None,
            reference_envelope_area: case.reference_envelope,
            capsized: false,
        })
    }

    /// The constraints applied at `fidelity`, in order: the one list both
    /// the names and the values follow.
    fn constraint_kinds(&self, fidelity: Fidelity) -> Vec<ConstraintKind> {
        use ConstraintKind::*;
        let mut kinds = vec![
            RimInnerBelowOuterDiameter,
            ShaftBelowRimInnerDiameter,
            PlatesWithinRimLength,
            RimWithinShaftLength,
            RotorStressLimit,
        ];
        if self.installation.is_some() {
            kinds.extend([DiameterFitsSpace, LengthFitsSpace]);
        }
        if self.drive.is_some() {
            kinds.push(SpeedWithinDrive);
        }
        if self.mass_range[0].is_some() {
            kinds.push(MinMass);
        }
        if self.mass_range[1].is_some() {
            kinds.push(MaxMass);
        }
        if self.reduction_range[0].is_some() {
            kinds.push(MinReduction);
        }
        if self.reduction_range[1].is_some() {
            kinds.push(MaxReduction);
        }
        kinds.push(PrecessionWithinLimit);
        if fidelity == Fidelity::TimeDomain {
            kinds.push(NoCapsize);
            if self.envelope_growth.is_some() {
                kinds.push(EnvelopeGrowth);
            }
        }
        kinds
    }

    /// The names of the constraints at the problem's own fidelity.
    fn active_constraints(&self) -> Vec<&'static str> {
        self.constraint_kinds(self.fidelity)
            .into_iter()
            .map(ConstraintKind::name)
            .collect()
    }

    /// The constraint values g ≤ 0 at `fidelity`, on the design as given
    /// (`design`, not its repaired form).
    fn constraint_values(
        &self,
        design: &Design,
        properties: &RotorProperties,
        total_mass: f64,
        reduction: f64,
        seas: &[SeaPerformance],
        fidelity: Fidelity,
    ) -> Vec<Constraint> {
        let d = &design.dimensions;
        let worst = |g: &dyn Fn(usize, &SeaPerformance) -> f64| {
            seas.iter()
                .enumerate()
                .map(|(k, sea)| g(k, sea))
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let bound =
            |value: Option<f64>| value.expect("a bound's constraint is listed only when set");
        self.constraint_kinds(fidelity)
            .into_iter()
            .map(|kind| {
                use ConstraintKind::*;
                let value = match kind {
                    RimInnerBelowOuterDiameter => d.d2 / d.d1 - (1.0 - NESTING_GAP),
                    ShaftBelowRimInnerDiameter => d.d3 / d.d2 - (1.0 - NESTING_GAP),
                    PlatesWithinRimLength => 2.0 * d.h3 / d.h1 - 1.0,
                    RimWithinShaftLength => d.h1 / d.h2 - 1.0,
                    RotorStressLimit => properties.stress_utilisation - 1.0,
                    DiameterFitsSpace | LengthFitsSpace => {
                        let side = self
                            .installation
                            .expect("listed only with an installation space")
                            .smallest_side();
                        let length = if kind == DiameterFitsSpace {
                            d.d1
                        } else {
                            d.h2
                        };
                        length / side - 1.0
                    }
                    SpeedWithinDrive => {
                        let drive = self.drive.expect("listed only with a drive");
                        design.spin_rate / drive.max_spin_rate() - 1.0
                    }
                    MinMass => 1.0 - total_mass / bound(self.mass_range[0]),
                    MaxMass => total_mass / bound(self.mass_range[1]) - 1.0,
                    MinReduction => bound(self.reduction_range[0]) - reduction,
                    MaxReduction => reduction - bound(self.reduction_range[1]),
                    PrecessionWithinLimit => {
                        let limit = self.precession_limit.max_time_on_stops();
                        worst(&|_, sea| {
                            if limit > 0.0 {
                                sea.time_on_stops - limit
                            } else {
                                sea.max_precession / self.max_precession - 1.0
                            }
                        })
                    }
                    NoCapsize => {
                        if seas.iter().any(|sea| sea.capsized) {
                            1.0
                        } else {
                            -1.0
                        }
                    }
                    EnvelopeGrowth => {
                        let growth = bound(self.envelope_growth);
                        worst(&|k, sea| {
                            let case = &self.seas[k];
                            let allowed =
                                (1.0 + growth) * case.reference_envelope + case.envelope_floor;
                            sea.envelope_area.unwrap_or(0.0) / allowed - 1.0
                        })
                    }
                };
                Constraint {
                    name: kind.name(),
                    value,
                }
            })
            .collect()
    }
}

/// One constraint a [`StabiliserProblem`] may apply (see `docs/design.md`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ConstraintKind {
    RimInnerBelowOuterDiameter,
    ShaftBelowRimInnerDiameter,
    PlatesWithinRimLength,
    RimWithinShaftLength,
    RotorStressLimit,
    DiameterFitsSpace,
    LengthFitsSpace,
    SpeedWithinDrive,
    MinMass,
    MaxMass,
    MinReduction,
    MaxReduction,
    PrecessionWithinLimit,
    NoCapsize,
    EnvelopeGrowth,
}

impl ConstraintKind {
    /// The name reports and [`StabiliserProblem::constraint_names`] use.
    fn name(self) -> &'static str {
        match self {
            Self::RimInnerBelowOuterDiameter => "rim_inner_below_outer_diameter",
            Self::ShaftBelowRimInnerDiameter => "shaft_below_rim_inner_diameter",
            Self::PlatesWithinRimLength => "plates_within_rim_length",
            Self::RimWithinShaftLength => "rim_within_shaft_length",
            Self::RotorStressLimit => "rotor_stress",
            Self::DiameterFitsSpace => "diameter_fits_space",
            Self::LengthFitsSpace => "length_fits_space",
            Self::SpeedWithinDrive => "speed_within_drive",
            Self::MinMass => "min_mass",
            Self::MaxMass => "max_mass",
            Self::MinReduction => "min_reduction",
            Self::MaxReduction => "max_reduction",
            Self::PrecessionWithinLimit => "precession_within_limit",
            Self::NoCapsize => "no_capsize",
            Self::EnvelopeGrowth => "envelope_growth",
        }
    }
}

/// The WAMIT heading of the design seas, rad: beam seas from starboard,
/// the heading `Simulation::builder().vessel(..)` gives a database's
/// excitation (a design sea has no heading of its own).
const BEAM_SEAS: f64 = std::f64::consts::FRAC_PI_2;

/// The vessel's excitation database where the time domain's default
/// (`WaveExcitationModel::Automatic`) takes it: the simulation layer's own
/// rule, so that both fidelities choose the same wave moment.
fn database_excitation(vessel: &Vessel) -> Option<&gyrostab_hydro::ExcitationCoefficients> {
    // `Automatic` never fails: it falls back to the slope model.
    excitation_of(vessel, WaveExcitationModel::Automatic)
        .ok()
        .flatten()
}

/// The highest frequency of the vessel's excitation database, rad/s.
fn database_highest_frequency(vessel: &Vessel) -> Option<f64> {
    database_excitation(vessel).and_then(|excitation| excitation.frequencies().last().copied())
}

/// The bounds on the weighted reduction, if set, must be finite fractions
/// below 1.
fn check_reduction_range([min, max]: [Option<f64>; 2]) -> Result<()> {
    for (field, bound) in [("min_reduction", min), ("max_reduction", max)] {
        if let Some(value) = bound
            && !(value.is_finite() && value < 1.0)
        {
            return Err(DesignError::InvalidSetting {
                field,
                value,
                expected: "a finite fraction below 1",
            });
        }
    }
    Ok(())
}

/// The expected largest |β| of a Gaussian narrow-band precession of
/// standard deviation `sigma` and rate standard deviation `rate` over
/// `duration`: σ √(2 ln N), N = duration / T_z the number of cycles, T_z =
/// 2π σ/σ' (Rice) — the mode of the largest of N Rayleigh peaks (Longuet-
/// Higgins, "On the statistical distribution of the heights of sea waves",
/// J. Marine Research 11, 1952). At least √2 σ, for records of fewer than
/// e cycles.
fn expected_maximum(sigma: f64, rate: f64, duration: f64) -> f64 {
    if sigma <= 0.0 || rate <= 0.0 {
        return 0.0;
    }
    let cycles = duration * rate / (std::f64::consts::TAU * sigma);
    sigma * (2.0 * cycles.max(std::f64::consts::E).ln()).sqrt()
}

impl Problem for StabiliserProblem {
    fn bounds(&self) -> &Bounds {
        self.space.bounds()
    }

    fn objectives(&self) -> usize {
        3
    }

    fn constraints(&self) -> usize {
        self.constraint_names.len()
    }

    /// Assesses [`StabiliserProblem::design_of`] `x`. A design that cannot be
    /// simulated (a refused step, a failed run) comes back NaN: the
    /// optimiser counts it invalid and never reports it.
    fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) {
        match self.assess(&self.design_of(x)) {
            Ok(assessment) => {
                objectives.copy_from_slice(&assessment.objectives);
                for (slot, constraint) in constraints.iter_mut().zip(&assessment.constraints) {
                    *slot = constraint.value;
                }
            }
            Err(_) => {
                objectives.fill(f64::NAN);
                constraints.fill(f64::NAN);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;
    use gyrostab_gyro::{RotorDimensions, STEEL_DENSITY, STEEL_POISSON_RATIO, StressedPart};
    use gyrostab_sea::PiersonMoskowitz;

    fn stress_constraint(assessment: &Assessment) -> f64 {
        assessment
            .constraints
            .iter()
            .find(|c| c.name == "rotor_stress")
            .expect("the stress constraint is always applied")
            .value
    }

    #[test]
    fn the_stress_constraint_is_the_governing_parts_utilisation() {
        let reference = presets::jh750_reference_design();
        let problem = StabiliserProblem::builder()
            .vessel(&gyrostab_hydro::presets::jh750_linear_stand_in())
            .frame_inertia(presets::JH750_FRAME_INERTIA)
            .sea(DesignSea::new(
                "na_7s",
                PiersonMoskowitz::from_hs_t1(2.5, 7.0).unwrap(),
            ))
            .reference(reference)
            .space(
                DesignSpace::fixed_at(reference)
                    .free(crate::Variable::Damping, 5.0, 200.0)
                    .build()
                    .unwrap(),
            )
            .fidelity(Fidelity::FrequencyDomain)
            .build()
            .unwrap();
        assert!(problem.constraint_names().contains(&"rotor_stress"));
        // The reference rotor (thin 12 mm plates) and one whose plates are
        // as thick as the rim allows on a radially thin rim.
        let thick_plates = Design {
            dimensions: RotorDimensions {
                d2: 0.36,
                h3: 0.038,
                ..reference.dimensions
            },
            ..reference
        };
        for (design, governing) in [
            (reference, StressedPart::Plates),
            (thick_plates, StressedPart::Rim),
        ] {
            let assessment = problem.assess(&design).unwrap();
            let rotor = Rotor::new(design.dimensions, STEEL_DENSITY).unwrap();
            let omega = design.spin_rate;
            let nu = STEEL_POISSON_RATIO;
            let parts = [
                rotor.rim_hoop_stress(omega, nu).unwrap(),
                rotor.plate_bore_stress(omega, nu).unwrap(),
                rotor.shaft_centre_stress(omega, nu).unwrap(),
            ];
            let largest = parts.into_iter().fold(0.0, f64::max);
            let stress = assessment.rotor.stress;
            assert_eq!(stress.governing(), governing);
            assert!((stress.governing_stress() - largest).abs() < 1e-9 * largest);
            let expected = largest / DEFAULT_ALLOWABLE_STRESS - 1.0;
            assert!((stress_constraint(&assessment) - expected).abs() < 1e-12);
            // The rim's own figure stays available.
            assert!((assessment.rotor.hoop_stress - parts[0]).abs() < 1e-9 * parts[0]);
        }
        let reference = problem.assess(&reference).unwrap();
        assert!(stress_constraint(&reference) > 0.0 && reference.rotor.hoop_stress < 180e6);
        // As the type's example says.
        let violated: Vec<_> = reference.violated().map(|c| c.name).collect();
        assert_eq!(violated, ["rotor_stress", "precession_within_limit"]);
        // The built-in study's optimum under the rim-only check (Table 2 of
        // docs/validation.md before this check): its rim passed at 131 MPa,
        // its 5 mm plates carry 286 MPa.
        let rim_only_optimum = Design {
            dimensions: RotorDimensions {
                d1: 0.4499,
                d2: 0.4165,
                d3: 0.030,
                h1: 0.0955,
                h2: 0.0955,
                h3: 0.005,
            },
            spin_rate: gyrostab_gyro::rpm_to_rad_per_s(5548.0),
            damping: 129.2,
        };
        let stress = problem.assess(&rim_only_optimum).unwrap().rotor.stress;
        assert!((stress.rim / 1e6 - 130.7).abs() < 0.1, "{}", stress.rim);
        assert!(
            (stress.plates / 1e6 - 286.4).abs() < 0.1,
            "{}",
            stress.plates
        );
    }
}
