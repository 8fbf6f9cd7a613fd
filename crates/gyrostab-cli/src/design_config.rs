//! The design file of `gyrostab optimize` and `gyrostab size`: a TOML
//! document describing the vessel, the gyro units, the limits, the design
//! seas, the reference design, the free variables and the study's budget,
//! resolved into a checked [`StabiliserProblem`] and [`DesignStudy`].
//!
//! Every section is optional: a missing one takes the built-in case of
//! [`gyrostab_design::presets`] (the 7.5 m stand-in, its double gyro as a
//! real rotor, Table 1's two North Atlantic seas), so a file needs to say
//! only what differs. Units sit in the key names (`max_precession_deg`,
//! `rotor_rpm`, `allowable_stress_mpa`); inside, everything is SI. Unknown
//! keys are refused. `examples/optimize.toml` at the top of the workspace
//! lists every key.

use gyrostab_design::{
    Design, DesignError, DesignSea, DesignSpace, DesignStudy, DesignStudyBuilder, Drive, Fidelity,
    InstallationSpace, Material, PrecessionLimit, SpeedObjective, StabiliserProblem, Variable,
    VariableRange, presets,
};
use gyrostab_gyro::{GyroError, RotorDimensions, STEEL_DENSITY, rpm_to_rad_per_s};
use serde::{Deserialize, Serialize};

use crate::config::{SeaConfig, SeaKind, VesselConfig, VesselPreset};
use crate::error::{FieldError, InputError};
use crate::scenario::{SeaSetup, resolve_sea, resolve_vessel};
use crate::source::{InputFile, Source};

/// The built-in study's colony size.
pub const DEFAULT_POPULATION: usize = 16;
/// The built-in study's evaluations per single-objective run when
/// screening in the frequency domain (the default): three runs for the
/// ideal point, the compromise and its restarts, the refinement.
pub const DEFAULT_EVALUATIONS_PER_RUN: usize = 2000;
/// The built-in study's compromise runs when screening, the best kept.
pub const DEFAULT_RESTARTS: usize = 8;
/// The built-in study's evaluations of the Pareto front when screening.
pub const DEFAULT_FRONT_EVALUATIONS: usize = 4000;
/// The same three in the time domain, where an evaluation costs some thirty
/// times more: a budget that finishes within a minute on two cores.
pub const TIME_DOMAIN_BUDGET: (usize, usize, usize) = (300, 1, 600);
/// The built-in study's archive capacity (designs on the front).
pub const DEFAULT_ARCHIVE: usize = 40;
/// The built-in study's weights of eq. 48 (reduction, mass, speed).
pub const DEFAULT_WEIGHTS: [f64; 3] = [0.6, 0.2, 0.2];
/// The built-in precession limit: at most 2 % of each record on the stops.
pub const DEFAULT_MAX_TIME_ON_STOPS: f64 = 0.02;
/// The built-in envelope constraint: at most 50 % growth of the
/// high-frequency envelope area over the reference design's.
pub const DEFAULT_ENVELOPE_GROWTH: f64 = 0.5;
/// The built-in end stops, degrees.
pub const DEFAULT_MAX_PRECESSION_DEG: f64 = 70.0;

/// A whole design file.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DesignConfig {
    /// Identical gyro units (an even number runs in counter-rotating
    /// pairs); default 2, the double gyro.
    pub units: Option<usize>,
    /// Frame inertia of each unit about its precession axis, kg m².
    pub frame_inertia_kg_m2: Option<f64>,
    /// End stops at ± this precession angle, degrees (default 70).
    pub max_precession_deg: Option<f64>,
    /// `time` (the nonlinear model) or `frequency` (linearised screening).
    pub fidelity: Option<FidelityName>,
    /// Duration of each design sea's record, s (default 150).
    pub duration_s: Option<f64>,
    /// RK4 step of the time-domain runs, s (default 0.01).
    pub step_s: Option<f64>,
    /// The vessel, as in the scenario file.
    pub vessel: Option<VesselConfig>,
    /// The rotor material.
    pub material: Option<MaterialConfig>,
    /// The space each unit may occupy.
    pub installation: Option<InstallationConfig>,
    /// The spin drive.
    pub drive: Option<DriveConfig>,
    /// Mass, reduction and precession limits.
    pub limits: Option<LimitsConfig>,
    /// The high-frequency envelope area.
    pub envelope: Option<EnvelopeConfig>,
    /// The third objective.
    pub objective: Option<ObjectiveConfig>,
    /// The design seas (`[[seas]]`).
    pub seas: Option<Vec<DesignSeaConfig>>,
    /// The reference (initial) design.
    pub reference: Option<ReferenceConfig>,
    /// Which variables are free, within which bounds.
    pub variables: Option<VariablesConfig>,
    /// The study's colony, budget, weights and seed.
    pub study: Option<StudyConfig>,
}

/// How designs are assessed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FidelityName {
    /// The nonlinear coupled model in time (RK4).
    Time,
    /// The linearised model in the sea's spectrum.
    Frequency,
}

impl From<FidelityName> for Fidelity {
    fn from(name: FidelityName) -> Self {
        match name {
            FidelityName::Time => Fidelity::TimeDomain,
            FidelityName::Frequency => Fidelity::FrequencyDomain,
        }
    }
}

/// `[material]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialConfig {
    /// Density, kg/m³ (default steel, 7850).
    pub density_kg_m3: Option<f64>,
    /// Poisson's ratio (default 0.3).
    pub poisson_ratio: Option<f64>,
    /// Allowable hoop stress, MPa (default 180).
    pub allowable_stress_mpa: Option<f64>,
}

/// `[installation]`: h_l × h_w × h_h of the paper's eq. 41.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct InstallationConfig {
    /// Length, m.
    pub length_m: f64,
    /// Width, m.
    pub width_m: f64,
    /// Height, m.
    pub height_m: f64,
}

/// `[drive]`: the speed limit Ω ≤ 9550 P/T of eq. 42.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DriveConfig {
    /// Rated power, kW.
    pub rated_power_kw: f64,
    /// Rated torque, N m.
    pub rated_torque_n_m: f64,
}

/// `[limits]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsConfig {
    /// Least total rotor mass of all units, kg.
    pub min_total_mass_kg: Option<f64>,
    /// Largest total rotor mass of all units, kg.
    pub max_total_mass_kg: Option<f64>,
    /// Least weighted roll reduction by std, a fraction.
    pub min_reduction: Option<f64>,
    /// Largest weighted roll reduction by std, a fraction.
    pub max_reduction: Option<f64>,
    /// Largest fraction of each record a unit may spend on its stops
    /// (default 0.02; 0 = never).
    pub max_time_on_stops: Option<f64>,
}

/// `[envelope]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeConfig {
    /// Cut-off of the high-frequency band, rad/s (default 3 × the natural
    /// roll frequency).
    pub cutoff_rad_s: Option<f64>,
    /// Allowed growth over the reference design's area (default 0.5;
    /// `none` in the file is not TOML: leave the key out and set
    /// `constrain = false` to only report the area).
    pub growth: Option<f64>,
    /// Whether the growth is a constraint (default true).
    pub constrain: Option<bool>,
}

/// The third objective's kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ThirdObjective {
    /// The rotor speed (the paper's eq. 40).
    Speed,
    /// The peak spin-up power of a constant-torque spin-up.
    SpinUpPower,
}

/// `[objective]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveConfig {
    /// `speed` (default) or `spin_up_power`.
    pub third: Option<ThirdObjective>,
    /// Spin-up time for `spin_up_power`, s.
    pub spin_up_time_s: Option<f64>,
}

/// One `[[seas]]` entry: a spectrum as in the scenario file's `[sea]`, with
/// a name and an occurrence weight.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DesignSeaConfig {
    /// Its name in tables (default `sea_N`).
    pub name: Option<String>,
    /// Occurrence weight (default 1; normalised over the seas).
    pub weight: Option<f64>,
    /// `bretschneider`, `jonswap` or `wmo`.
    pub kind: Option<SeaKind>,
    /// WMO sea state code (kind `wmo`).
    pub wmo_code: Option<u8>,
    /// Kind `wmo`: the fetch-limited short sea.
    pub fetch_limited: Option<bool>,
    /// Significant wave height Hs, m.
    pub significant_height_m: Option<f64>,
    /// Peak period Tp, s.
    pub peak_period_s: Option<f64>,
    /// Mean period T1, s (kind `bretschneider`).
    pub mean_period_s: Option<f64>,
    /// JONSWAP γ.
    pub gamma: Option<f64>,
    /// Seed of the random phases (default: the sea's position, 1, 2, …).
    pub seed: Option<u64>,
    /// Wave components (default 256).
    pub components: Option<usize>,
    /// Highest component frequency, rad/s (default 8).
    pub cutoff_rad_s: Option<f64>,
}

/// One `T` per decision variable, under its file key: the values of a
/// design (SI, the rotor speed in rpm) in `[reference]` and in the
/// reports, or each variable's range in `[variables]`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PerVariable<T> {
    /// Rim outer diameter D1, m.
    pub d1_m: T,
    /// Rim inner diameter D2, m.
    pub d2_m: T,
    /// Shaft diameter D3, m.
    pub d3_m: T,
    /// Rim axial length H1, m.
    pub h1_m: T,
    /// Shaft length H2, m.
    pub h2_m: T,
    /// End plate thickness H3, m.
    pub h3_m: T,
    /// Rotor speed, rpm.
    pub rotor_rpm: T,
    /// Precession damping C, N m s/rad.
    pub damping_n_m_s_per_rad: T,
}

impl<T> PerVariable<T> {
    /// The entry of `variable` (its key is [`variable_key`]).
    pub fn get(&self, variable: Variable) -> &T {
        match variable {
            Variable::D1 => &self.d1_m,
            Variable::D2 => &self.d2_m,
            Variable::D3 => &self.d3_m,
            Variable::H1 => &self.h1_m,
            Variable::H2 => &self.h2_m,
            Variable::H3 => &self.h3_m,
            Variable::RotorSpeed => &self.rotor_rpm,
            Variable::Damping => &self.damping_n_m_s_per_rad,
        }
    }
}

impl PerVariable<f64> {
    /// The values of `design`, the rotor speed in rpm.
    pub fn of(design: &Design) -> Self {
        Self {
            d1_m: design.dimensions.d1,
            d2_m: design.dimensions.d2,
            d3_m: design.dimensions.d3,
            h1_m: design.dimensions.h1,
            h2_m: design.dimensions.h2,
            h3_m: design.dimensions.h3,
            rotor_rpm: design.rotor_rpm(),
            damping_n_m_s_per_rad: design.damping,
        }
    }

    /// The design of these values, the rotor speed in rad/s.
    pub fn design(&self) -> Design {
        Design {
            dimensions: RotorDimensions {
                d1: self.d1_m,
                d2: self.d2_m,
                d3: self.d3_m,
                h1: self.h1_m,
                h2: self.h2_m,
                h3: self.h3_m,
            },
            spin_rate: rpm_to_rad_per_s(self.rotor_rpm),
            damping: self.damping_n_m_s_per_rad,
        }
    }
}

/// `[reference]`: the initial design (default the stand-in's rotor, see
/// [`presets::jh750_reference_design`]).
pub type ReferenceConfig = PerVariable<f64>;

/// A variable's setting: a fixed value, or `[lower, upper]`.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(untagged)]
pub enum RangeConfig {
    /// Fixed at this value.
    Fixed(f64),
    /// Free within these bounds.
    Free([f64; 2]),
}

/// `[variables]`: each variable fixed or free (default: every variable
/// free in [`presets::jh750_full_space`]'s bounds).
pub type VariablesConfig = PerVariable<Option<RangeConfig>>;

/// `[study]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StudyConfig {
    /// Bacteria in the colony (default 16).
    pub population: Option<usize>,
    /// Evaluations of each single-objective run (default 2000 screening,
    /// 300 in the time domain).
    pub evaluations_per_run: Option<usize>,
    /// Compromise runs from independent seeds, the best kept (default 8
    /// screening, 1 in the time domain).
    pub restarts: Option<usize>,
    /// Evaluations of the Pareto front (default 4000 screening, 600 in the
    /// time domain; 0 skips it).
    pub front_evaluations: Option<usize>,
    /// Designs kept on the front (default 40).
    pub archive: Option<usize>,
    /// Weights of eq. 48 (reduction, mass, speed), default [0.6, 0.2, 0.2].
    pub weights: Option<[f64; 3]>,
    /// The optimiser's seed (default 1).
    pub seed: Option<u64>,
}

/// The file key of a variable in `[variables]` and `[reference]`.
pub fn variable_key(variable: Variable) -> &'static str {
    match variable {
        Variable::D1 => "d1_m",
        Variable::D2 => "d2_m",
        Variable::D3 => "d3_m",
        Variable::H1 => "h1_m",
        Variable::H2 => "h2_m",
        Variable::H3 => "h3_m",
        Variable::RotorSpeed => "rotor_rpm",
        Variable::Damping => "damping_n_m_s_per_rad",
    }
}

impl InputFile for DesignConfig {
    const NAME: &'static str = "design";
}

/// A parsed design file with the text it came from.
pub type DesignSource = Source<DesignConfig>;

/// A [`DesignError`] of a setting, its library field translated into the
/// file's key by `keys` (the library's name, the file's dotted key);
/// `fallback` when no key matches.
fn design_error(error: &DesignError, keys: &[(&str, &str)], fallback: &str) -> FieldError {
    let field = match error {
        DesignError::InvalidSetting { field, .. } => Some(*field),
        DesignError::InvalidRange { variable, .. } => Some(*variable),
        _ => None,
    };
    let key = field
        .and_then(|field| keys.iter().find(|(library, _)| *library == field))
        .map_or(fallback, |(_, key)| *key);
    FieldError::new(key, error.to_string())
}

/// The checked problem, study settings and provenance of a design file.
#[derive(Debug, Clone)]
pub struct DesignCase {
    /// The problem, at the file's fidelity.
    pub problem: StabiliserProblem,
    /// The study settings as resolved (a command may override the budget
    /// or the seed).
    pub settings: StudySettings,
}

/// The resolved study settings, for reports and the size command.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StudySettings {
    /// Bacteria in the colony.
    pub population: usize,
    /// Evaluations of each single-objective run.
    pub evaluations_per_run: usize,
    /// Compromise runs, the best kept.
    pub restarts: usize,
    /// Evaluations of the Pareto front.
    pub front_evaluations: usize,
    /// Designs kept on the front.
    pub archive: usize,
    /// Weights of eq. 48.
    pub weights: [f64; 3],
    /// The optimiser's seed.
    pub seed: u64,
}

impl StudySettings {
    /// The study builder of these settings.
    pub fn builder(&self) -> DesignStudyBuilder {
        DesignStudy::builder()
            .population(self.population)
            .evaluations_per_run(self.evaluations_per_run)
            .restarts(self.restarts)
            .front_evaluations(self.front_evaluations)
            .archive(self.archive)
            .weights(self.weights)
            .seed(self.seed)
    }
}

/// Resolves `source` into a problem and study settings, assessed at the
/// file's `fidelity`, or at `default_fidelity` if the file does not say.
///
/// # Errors
/// An [`InputError`] placed at the key at fault.
pub fn resolve(
    source: &DesignSource,
    default_fidelity: Fidelity,
) -> Result<DesignCase, InputError> {
    let config = &source.config;
    let at = |error: FieldError| source.error(error);

    // The built-in case's vessel is the linear stand-in: with its hull's GZ
    // curve the boat capsizes without gyros in Table 1's sea state 1
    // (seed 1, at 19.1 s), where the reduction the study maximises is then
    // undefined (docs/design.md).
    let vessel = match config.vessel.as_ref() {
        Some(vessel) => resolve_vessel(Some(vessel)).map_err(at)?,
        None => crate::presets::vessel(VesselPreset::Jh750LinearStandIn),
    };
    let natural_period = vessel
        .natural_period()
        .map_err(|error| at(FieldError::new("vessel", error.to_string())))?;

    let reference = match &config.reference {
        None => presets::jh750_reference_design(),
        Some(r) => {
            if !(r.rotor_rpm.is_finite() && r.rotor_rpm > 0.0) {
                return Err(at(FieldError::new(
                    "reference.rotor_rpm",
                    format!("must be positive, got {}", r.rotor_rpm),
                )));
            }
            r.design()
        }
    };

    let space = resolve_space(config.variables.as_ref(), &reference).map_err(at)?;

    let material = match &config.material {
        None => None,
        Some(m) => {
            let stress = m
                .allowable_stress_mpa
                .unwrap_or(gyrostab_design::DEFAULT_ALLOWABLE_STRESS / 1e6);
            Some(
                Material::new(
                    m.density_kg_m3.unwrap_or(STEEL_DENSITY),
                    m.poisson_ratio.unwrap_or(0.3),
                    stress * 1e6,
                )
                .map_err(|error| {
                    at(design_error(
                        &error,
                        &[
                            ("density", "material.density_kg_m3"),
                            ("poisson_ratio", "material.poisson_ratio"),
                            ("allowable_stress", "material.allowable_stress_mpa"),
                        ],
                        "material",
                    ))
                })?,
            )
        }
    };
    let installation = match &config.installation {
        None => presets::jh750_installation(),
        Some(i) => InstallationSpace::new(i.length_m, i.width_m, i.height_m),
    }
    .map_err(|error| {
        at(design_error(
            &error,
            &[
                ("space_length", "installation.length_m"),
                ("space_width", "installation.width_m"),
                ("space_height", "installation.height_m"),
            ],
            "installation",
        ))
    })?;
    let drive = match &config.drive {
        None => presets::jh750_drive(),
        Some(d) => Drive::new(d.rated_power_kw * 1e3, d.rated_torque_n_m),
    }
    .map_err(|error| {
        at(design_error(
            &error,
            &[
                ("rated_power", "drive.rated_power_kw"),
                ("rated_torque", "drive.rated_torque_n_m"),
            ],
            "drive",
        ))
    })?;

    let limits = config.limits.clone().unwrap_or_default();
    let precession_limit = PrecessionLimit::time_on_stops(
        limits
            .max_time_on_stops
            .unwrap_or(DEFAULT_MAX_TIME_ON_STOPS),
    )
    .map_err(|error| {
        at(FieldError::new(
            "limits.max_time_on_stops",
            error.to_string(),
        ))
    })?;

    let max_precession_deg = config
        .max_precession_deg
        .unwrap_or(DEFAULT_MAX_PRECESSION_DEG);
    if !(max_precession_deg > 0.0 && max_precession_deg < 90.0) {
        return Err(at(FieldError::new(
            "max_precession_deg",
            format!("must lie strictly between 0 and 90 degrees, got {max_precession_deg}"),
        )));
    }

    let seas = resolve_seas(config.seas.as_deref(), natural_period).map_err(at)?;
    let sea_names: Vec<String> = seas.iter().map(|sea| sea.name().to_owned()).collect();

    let speed_objective = match &config.objective {
        None => SpeedObjective::RotorSpeed,
        Some(objective) => match (
            objective.third.unwrap_or(ThirdObjective::Speed),
            objective.spin_up_time_s,
        ) {
            (ThirdObjective::Speed, None) => SpeedObjective::RotorSpeed,
            (ThirdObjective::Speed, Some(_)) => {
                return Err(at(FieldError::new(
                    "objective.spin_up_time_s",
                    "applies only to `third = \"spin_up_power\"`",
                )));
            }
            (ThirdObjective::SpinUpPower, Some(spin_up_time)) => {
                SpeedObjective::SpinUpPower { spin_up_time }
            }
            (ThirdObjective::SpinUpPower, None) => {
                return Err(at(FieldError::new(
                    "objective.spin_up_time_s",
                    "is required with `third = \"spin_up_power\"`",
                )));
            }
        },
    };

    let envelope = config.envelope.clone().unwrap_or_default();
    let mut builder = StabiliserProblem::builder()
        .vessel(&vessel)
        .units(config.units.unwrap_or(2))
        .frame_inertia(
            config
                .frame_inertia_kg_m2
                .unwrap_or(presets::JH750_FRAME_INERTIA),
        )
        .max_precession_deg(max_precession_deg)
        .installation(installation)
        .drive(drive)
        .mass_range(limits.min_total_mass_kg, limits.max_total_mass_kg)
        .reduction_range(limits.min_reduction, limits.max_reduction)
        .precession_limit(precession_limit)
        .seas(seas)
        .speed_objective(speed_objective)
        .fidelity(config.fidelity.map_or(default_fidelity, Fidelity::from))
        .reference(reference)
        .space(space);
    if let Some(material) = material {
        builder = builder.material(material);
    }
    if let Some(duration) = config.duration_s {
        builder = builder.duration(duration);
    }
    if let Some(step) = config.step_s {
        builder = builder.step(step);
    }
    if let Some(cutoff) = envelope.cutoff_rad_s {
        builder = builder.envelope_cutoff(cutoff);
    }
    match (envelope.constrain.unwrap_or(true), envelope.growth) {
        (true, growth) => {
            builder = builder.envelope_growth(growth.unwrap_or(DEFAULT_ENVELOPE_GROWTH));
        }
        (false, None) => {}
        (false, Some(_)) => {
            return Err(at(FieldError::new(
                "envelope.growth",
                "applies only when the growth is constrained (`constrain = true`)",
            )));
        }
    }
    let problem = builder.build().map_err(|error| match &error {
        DesignError::InvalidReference(_) => at(FieldError::new("reference", error.to_string())),
        DesignError::CapsizesWithoutGyros { .. } => at(FieldError::new("seas", error.to_string())),
        // A sea reaching past the vessel's database: its own cut-off when
        // the file lists the seas, the built-in seas' otherwise.
        DesignError::CutoffAboveDatabase { sea, .. } => {
            let key = match (&config.seas, sea_names.iter().position(|name| name == sea)) {
                (Some(_), Some(index)) => format!("seas.{index}.cutoff_rad_s"),
                _ => "seas".to_owned(),
            };
            at(FieldError::new(key, error.to_string()))
        }
        // A unit the reference design and the frame make is out of range:
        // the frame's inertia if that is what the message names, else the
        // reference design's rotor, speed or damping.
        DesignError::Gyro(gyro) => {
            let key = match gyro {
                GyroError::OutOfRange {
                    field: "gimbal_inertia",
                    ..
                } if config.frame_inertia_kg_m2.is_some() => "frame_inertia_kg_m2",
                GyroError::OutOfRange {
                    field: "damping", ..
                } => "reference.damping_n_m_s_per_rad",
                GyroError::OutOfRange {
                    field: "spin_rate", ..
                } => "reference.rotor_rpm",
                _ => "reference",
            };
            at(FieldError::new(key, error.to_string()))
        }
        DesignError::Sim(_) => at(FieldError::new("step_s", error.to_string())),
        _ => at(design_error(
            &error,
            &[
                ("units", "units"),
                ("frame_inertia", "frame_inertia_kg_m2"),
                ("max_precession", "max_precession_deg"),
                ("min_mass", "limits.min_total_mass_kg"),
                ("max_mass", "limits.max_total_mass_kg"),
                ("min_reduction", "limits.min_reduction"),
                ("max_reduction", "limits.max_reduction"),
                ("envelope_growth", "envelope.growth"),
                ("envelope_cutoff", "envelope.cutoff_rad_s"),
                ("spin_up_time", "objective.spin_up_time_s"),
                ("duration", "duration_s"),
                ("step", "step_s"),
                ("reference rotor_speed", "reference.rotor_rpm"),
                ("reference damping", "reference.damping_n_m_s_per_rad"),
            ],
            "(document)",
        )),
    })?;

    let study = config.study.clone().unwrap_or_default();
    let (per_run, restarts, front) = match problem.fidelity() {
        Fidelity::FrequencyDomain => (
            DEFAULT_EVALUATIONS_PER_RUN,
            DEFAULT_RESTARTS,
            DEFAULT_FRONT_EVALUATIONS,
        ),
        Fidelity::TimeDomain => TIME_DOMAIN_BUDGET,
    };
    let settings = StudySettings {
        population: study.population.unwrap_or(DEFAULT_POPULATION),
        evaluations_per_run: study.evaluations_per_run.unwrap_or(per_run),
        restarts: study.restarts.unwrap_or(restarts),
        front_evaluations: study.front_evaluations.unwrap_or(front),
        archive: study.archive.unwrap_or(DEFAULT_ARCHIVE),
        weights: study.weights.unwrap_or(DEFAULT_WEIGHTS),
        seed: study.seed.unwrap_or(1),
    };
    // Check the study settings now, so that a bad one points at its line.
    settings.builder().build().map_err(|error| {
        at(FieldError::new(
            study_key(&error, &settings),
            error.to_string(),
        ))
    })?;
    Ok(DesignCase { problem, settings })
}

/// The `[study]` key a study error is most likely about.
fn study_key(error: &DesignError, settings: &StudySettings) -> &'static str {
    let text = error.to_string();
    if text.contains("weight") {
        "study.weights"
    } else if text.contains("population") {
        "study.population"
    } else if text.contains("archive") {
        "study.archive"
    } else if text.contains("restarts") {
        "study.restarts"
    } else if settings.evaluations_per_run < settings.population {
        "study.evaluations_per_run"
    } else {
        "study"
    }
}

/// The search space: the stand-in's full space around `reference`, each
/// variable the file names fixed or freed as it says.
fn resolve_space(
    variables: Option<&VariablesConfig>,
    reference: &Design,
) -> Result<DesignSpace, FieldError> {
    let defaults = presets::jh750_full_space()
        .build()
        .map_err(|error| FieldError::new("variables", error.to_string()))?;
    let mut builder = DesignSpace::fixed_at(*reference);
    for variable in Variable::ALL {
        let key = format!("variables.{}", variable_key(variable));
        let to_si = |value: f64| match variable {
            Variable::RotorSpeed => rpm_to_rad_per_s(value),
            _ => value,
        };
        match variables.and_then(|v| *v.get(variable)) {
            Some(RangeConfig::Fixed(value)) => {
                if !(value.is_finite() && value > 0.0) {
                    return Err(FieldError::new(
                        key,
                        format!("must be finite and positive, got {value}"),
                    ));
                }
                builder = builder.fix(variable, to_si(value));
            }
            Some(RangeConfig::Free([lower, upper])) => {
                if !(lower.is_finite() && upper.is_finite() && lower > 0.0 && lower < upper) {
                    return Err(FieldError::new(
                        key,
                        format!(
                            "must be [lower, upper] with 0 < lower < upper, got [{lower}, {upper}]"
                        ),
                    ));
                }
                builder = builder.free(variable, to_si(lower), to_si(upper));
            }
            None => match defaults.range(variable) {
                VariableRange::Free { lower, upper } => {
                    builder = builder.free(variable, lower, upper)
                }
                VariableRange::Fixed(_) => {}
            },
        }
    }
    builder
        .build()
        .map_err(|error| FieldError::new("variables", error.to_string()))
}

/// The design seas of `[[seas]]` (Table 1's two without any).
fn resolve_seas(
    seas: Option<&[DesignSeaConfig]>,
    natural_period: f64,
) -> Result<Vec<DesignSea>, FieldError> {
    let Some(seas) = seas else {
        return presets::table1_seas().map_err(|error| FieldError::new("seas", error.to_string()));
    };
    if seas.is_empty() {
        return Err(FieldError::new(
            "seas",
            "needs at least one `[[seas]]` entry",
        ));
    }
    seas.iter()
        .enumerate()
        .map(|(index, sea)| {
            let prefix = format!("seas.{index}");
            let kind = sea.kind.ok_or_else(|| {
                FieldError::new(
                    format!("{prefix}.kind"),
                    "is required: `bretschneider`, `jonswap` or `wmo`",
                )
            })?;
            if matches!(kind, SeaKind::Calm | SeaKind::Regular) {
                return Err(FieldError::new(
                    format!("{prefix}.kind"),
                    "a design sea is irregular: `bretschneider`, `jonswap` or `wmo`",
                ));
            }
            let scenario_sea = SeaConfig {
                kind: Some(kind),
                wmo_code: sea.wmo_code,
                fetch_limited: sea.fetch_limited,
                significant_height_m: sea.significant_height_m,
                peak_period_s: sea.peak_period_s,
                mean_period_s: sea.mean_period_s,
                gamma: sea.gamma,
                seed: Some(sea.seed.unwrap_or(index as u64 + 1)),
                components: sea.components,
                cutoff_rad_s: sea.cutoff_rad_s,
                ..SeaConfig::default()
            };
            let in_entry = |error: FieldError| {
                let key = error
                    .key
                    .strip_prefix("sea.")
                    .map_or_else(|| prefix.clone(), |rest| format!("{prefix}.{rest}"));
                FieldError::new(key, error.message)
            };
            let SeaSetup::Irregular(setup) =
                resolve_sea(Some(&scenario_sea), natural_period).map_err(in_entry)?
            else {
                return Err(FieldError::new(
                    format!("{prefix}.kind"),
                    "must be irregular",
                ));
            };
            let name = sea
                .name
                .clone()
                .unwrap_or_else(|| format!("sea_{}", index + 1));
            let mut design_sea = DesignSea::new(name, setup.spectrum)
                .seed(setup.seed)
                .resolution(setup.components, setup.cutoff)
                .map_err(|error| {
                    in_entry(design_error(
                        &error,
                        &[
                            ("components", "sea.components"),
                            ("cutoff", "sea.cutoff_rad_s"),
                        ],
                        "sea",
                    ))
                })?;
            if let Some(weight) = sea.weight {
                design_sea = design_sea.weight(weight).map_err(|error| {
                    FieldError::new(format!("{prefix}.weight"), error.to_string())
                })?;
            }
            Ok(design_sea)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::error::Position;

    #[test]
    fn the_built_in_case_is_the_presets() {
        let case = resolve(&DesignSource::built_in(), Fidelity::FrequencyDomain).unwrap();
        assert_eq!(case.problem.unit_count(), 2);
        assert_eq!(case.problem.fidelity(), Fidelity::FrequencyDomain);
        assert_eq!(case.problem.reference(), &presets::jh750_reference_design());
        assert_eq!(
            case.problem.space(),
            &presets::jh750_full_space().build().unwrap()
        );
        assert_eq!(
            case.problem.sea_names(),
            ["table1_sea_state_1", "table1_sea_state_2"]
        );
        assert!((case.problem.max_precession() - 70f64.to_radians()).abs() < 1e-12);
        assert_eq!(
            case.settings.evaluations_per_run,
            DEFAULT_EVALUATIONS_PER_RUN
        );
    }

    #[test]
    fn a_unit_out_of_range_is_blamed_on_the_key_that_made_it() {
        let key = |text: &str| {
            let source = DesignSource::parse(None, text.to_owned()).unwrap();
            resolve(&source, Fidelity::FrequencyDomain)
                .unwrap_err()
                .field
                .unwrap_or_default()
        };
        assert_eq!(key("frame_inertia_kg_m2 = 1e20\n"), "frame_inertia_kg_m2");
    }

    #[test]
    fn the_hull_stand_in_capsizes_without_gyros_in_the_7_s_sea() {
        // Why the built-in case takes the linear stand-in: the reduction is
        // undefined where the gyro-off boat capsizes.
        let text = "[vessel]\npreset = \"jh750_stand_in\"\n".to_owned();
        let source = DesignSource::parse(None, text).unwrap();
        let error = resolve(&source, Fidelity::FrequencyDomain).unwrap_err();
        assert_eq!(error.field.as_deref(), Some("seas"), "{error}");
        assert!(
            error.message.contains("table1_sea_state_1") && error.message.contains("capsizes"),
            "{error}"
        );
        let linear = "[vessel]\npreset = \"jh750_linear_stand_in\"\n".to_owned();
        let source = DesignSource::parse(None, linear).unwrap();
        assert!(resolve(&source, Fidelity::FrequencyDomain).is_ok());
    }

    #[test]
    fn a_bem_vessel_needs_design_seas_within_its_database() {
        // The built-in seas are cut off at 8 rad/s, the BEM stand-in's
        // database ends at 6.
        let text = "[vessel]\npreset = \"jh750_bem_stand_in\"\n".to_owned();
        let source = DesignSource::parse(None, text).unwrap();
        let error = resolve(&source, Fidelity::FrequencyDomain).unwrap_err();
        assert_eq!(error.field.as_deref(), Some("seas"), "{error}");
        assert!(
            error.message.contains("cutoff = 8 rad/s") && error.message.contains("database"),
            "{error}"
        );
        let sea = "[[seas]]\nkind = \"bretschneider\"\nsignificant_height_m = 0.5\n\
                   peak_period_s = 12\n";
        let text = format!(
            "[vessel]\npreset = \"jh750_bem_stand_in\"\n{sea}cutoff_rad_s = 6.5\n{sea}cutoff_rad_s = 6\n"
        );
        let source = DesignSource::parse(None, text).unwrap();
        let error = resolve(&source, Fidelity::FrequencyDomain).unwrap_err();
        assert_eq!(
            error.field.as_deref(),
            Some("seas.0.cutoff_rad_s"),
            "{error}"
        );
        let text = format!("[vessel]\npreset = \"jh750_bem_stand_in\"\n{sea}cutoff_rad_s = 6\n");
        let case = resolve(
            &DesignSource::parse(None, text).unwrap(),
            Fidelity::FrequencyDomain,
        )
        .unwrap();
        assert!(case.problem.vessel().hydrodynamics().is_some());
    }

    #[test]
    fn the_example_file_is_the_built_in_case() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/optimize.toml");
        let text = std::fs::read_to_string(&path).unwrap();
        let source = DesignSource::parse(Some(&path), text).unwrap();
        // `optimize`'s default fidelity, which the example's study settings
        // are written for.
        let example = resolve(&source, Fidelity::FrequencyDomain).unwrap();
        let built_in = resolve(&DesignSource::built_in(), Fidelity::FrequencyDomain).unwrap();
        assert_eq!(example.settings, built_in.settings);
        assert_eq!(example.problem.space(), built_in.problem.space());
        assert_eq!(example.problem.reference(), built_in.problem.reference());
        assert_eq!(example.problem.sea_names(), built_in.problem.sea_names());
        assert_eq!(
            example.problem.constraint_names(),
            built_in.problem.constraint_names()
        );
        let reference = built_in.problem.reference();
        let a = example.problem.assess(reference).unwrap();
        let b = built_in.problem.assess(reference).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn variables_are_fixed_or_freed_in_edge_units() {
        let text = "[variables]\nrotor_rpm = 5000\ndamping_n_m_s_per_rad = [10, 90]\n";
        let source = DesignSource::parse(None, text.to_owned()).unwrap();
        let space = resolve_space(
            source.config.variables.as_ref(),
            &presets::jh750_reference_design(),
        )
        .unwrap();
        assert_eq!(
            space.range(Variable::RotorSpeed),
            VariableRange::Fixed(rpm_to_rad_per_s(5000.0))
        );
        assert_eq!(
            space.range(Variable::Damping),
            VariableRange::Free {
                lower: 10.0,
                upper: 90.0
            }
        );
        assert_eq!(space.dimension(), 7);
    }

    #[test]
    fn bad_values_are_placed_at_their_line() {
        let text = "units = 2\n\n[[seas]]\nkind = \"bretschneider\"\nsignificant_height_m = 2.5\nmean_period_s = 7\n\n[[seas]]\nkind = \"bretschneider\"\nsignificant_height_m = 2.5\nmean_period_s = -12\n";
        let source = DesignSource::parse(Some(Path::new("d.toml")), text.to_owned()).unwrap();
        let error = resolve(&source, Fidelity::FrequencyDomain).unwrap_err();
        assert_eq!(error.field.as_deref(), Some("seas.1.mean_period_s"));
        assert_eq!(
            error.position,
            Some(Position {
                line: 11,
                column: 1
            })
        );

        let text = "[variables]\nd1_m = [0.5, 0.3]\n";
        let source = DesignSource::parse(Some(Path::new("d.toml")), text.to_owned()).unwrap();
        let error = resolve(&source, Fidelity::FrequencyDomain).unwrap_err();
        assert_eq!(error.field.as_deref(), Some("variables.d1_m"));
        assert_eq!(error.position, Some(Position { line: 2, column: 1 }));

        let text = "[drive]\nrated_power_kw = -4\nrated_torque_n_m = 4\n";
        let source = DesignSource::parse(Some(Path::new("d.toml")), text.to_owned()).unwrap();
        let error = resolve(&source, Fidelity::FrequencyDomain).unwrap_err();
        assert_eq!(error.field.as_deref(), Some("drive.rated_power_kw"));
        assert_eq!(error.position.map(|p| p.line), Some(2));
    }

    #[test]
    fn an_unknown_key_is_refused_at_its_line() {
        let text = "[study]\npopulation = 8\nbudget = 10\n";
        let error = DesignSource::parse(Some(Path::new("d.toml")), text.to_owned()).unwrap_err();
        assert_eq!(error.position.map(|p| p.line), Some(3));
        assert!(error.message.contains("budget"), "{}", error.message);
    }
}
