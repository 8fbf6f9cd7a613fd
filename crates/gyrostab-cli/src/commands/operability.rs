//! `gyrostab operability`: the share of the time a vessel's roll meets its
//! criteria over a wave climate and an operational profile, gyros off and
//! on; the time domain's check of the cells at the boundary; and, with a
//! target, the lightest catalogue unit that reaches it.

use std::path::{Path, PathBuf};

use gyrostab_operability::{
    Catalogue, Crests, Criterion, Operability, OperabilityError, OperabilityResult,
    OperationalProfile, PeriodKind, Quantity, ScatterDiagram, SpectrumFamily, TimeDomainReport,
    TimeDomainSettings, UnitAssumptions, UnitChoice, choose_unit, criteria,
};
use gyrostab_sea::CosineSpreading;
use serde::{Deserialize, Serialize};

use crate::cli::OperabilityArgs;
use crate::commands::{CommandOutput, add_figure, file_list, files_note, json_text};
use crate::config::{GyroPreset, VesselPreset};
use crate::error::{CliError, FieldError, InputError};
use crate::output::OutputFiles;
use crate::plot::{Figure, HeatMap, HeatPanel, Line, PALETTE, Panel, PolarCurve, PolarFigure};
use crate::source::{InputFile, Source, read_limited};

/// The profile file.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperabilityConfig {
    /// The vessel.
    #[serde(default)]
    pub vessel: VesselSection,
    /// The gyros.
    #[serde(default)]
    pub gyros: GyroSection,
    /// The wave climate.
    #[serde(default)]
    pub climate: ClimateSection,
    /// Headings and speeds.
    pub profile: Option<ProfileSection>,
    /// The criteria (default: NORDFORSK's 4° RMS roll and 2 % on the stops).
    pub criteria: Option<Vec<CriterionSection>>,
    /// The time-domain checks.
    #[serde(default)]
    pub time_domain: TimeDomainSection,
    /// The unit choice.
    pub choice: Option<ChoiceSection>,
}

impl InputFile for OperabilityConfig {
    const NAME: &'static str = "operability profile";

    fn resolve_paths(&mut self, folder: &Path) {
        for path in [
            self.climate.file.as_mut(),
            self.choice.as_mut().and_then(|c| c.catalogue.as_mut()),
        ]
        .into_iter()
        .flatten()
        {
            if path.is_relative() {
                *path = folder.join(&*path);
            }
        }
    }
}

/// `[vessel]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VesselSection {
    /// A built-in vessel.
    pub preset: VesselPreset,
}

impl Default for VesselSection {
    fn default() -> Self {
        Self {
            preset: VesselPreset::Jh750StandIn,
        }
    }
}

/// `[gyros]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GyroSection {
    /// A built-in gyro set.
    pub preset: GyroPreset,
}

impl Default for GyroSection {
    fn default() -> Self {
        Self {
            preset: GyroPreset::Jh750StandInPair,
        }
    }
}

/// `[climate]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClimateSection {
    /// A scatter-diagram CSV file; the built-in North Atlantic (Bales
    /// 1983) without one.
    pub file: Option<PathBuf>,
    /// `bretschneider` (default) or `jonswap`.
    pub spectrum: Option<String>,
    /// JONSWAP's γ (default 3.3).
    pub gamma: Option<f64>,
    /// Cos-2s spreading exponent; long-crested without one.
    pub spreading_exponent: Option<f64>,
    /// Wave-slope cut-off, rad/s (default 8).
    pub cutoff_rad_s: Option<f64>,
}

/// `[profile]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileSection {
    /// Relative headings, degrees (0 following, 90 beam, 180 head seas).
    pub headings_deg: Vec<f64>,
    /// Their weights (default equal).
    pub heading_weights: Option<Vec<f64>>,
    /// Speeds, m/s.
    pub speeds_m_s: Vec<f64>,
    /// Their weights (default equal).
    pub speed_weights: Option<Vec<f64>>,
}

/// `[[criteria]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriterionSection {
    /// A name for the report.
    pub name: String,
    /// `roll_rms`, `roll_significant_amplitude`, `roll_acceleration_rms`,
    /// `lateral_acceleration_rms`, `vertical_acceleration_rms`,
    /// `precession_on_stops`.
    pub quantity: String,
    /// The limit.
    pub limit: f64,
    /// Its unit (required).
    pub unit: Option<String>,
    /// Height of the point above the roll axis, m (lateral acceleration).
    pub height_m: Option<f64>,
    /// Transverse offset of the point, m (vertical acceleration).
    pub offset_m: Option<f64>,
    /// Where the limit comes from.
    pub source: Option<String>,
}

/// `[time_domain]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeDomainSection {
    /// Run the checks (default true).
    pub enabled: bool,
    /// Seeds per case.
    pub seeds: u64,
    /// Simulated time per run, s.
    pub duration_s: f64,
    /// Most cases checked.
    pub max_cases: usize,
}

impl Default for TimeDomainSection {
    fn default() -> Self {
        let defaults = TimeDomainSettings::default();
        Self {
            enabled: true,
            seeds: defaults.seeds,
            duration_s: defaults.duration,
            max_cases: defaults.max_cases,
        }
    }
}

/// `[choice]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChoiceSection {
    /// Target operability gyros on, %.
    pub target_percent: f64,
    /// A catalogue CSV file replacing the built-in one.
    pub catalogue: Option<PathBuf>,
}

fn default_profile() -> ProfileSection {
    ProfileSection {
        headings_deg: (0..7).map(|i| 30.0 * f64::from(i)).collect(),
        heading_weights: None,
        speeds_m_s: vec![0.0, 2.5, 5.0],
        speed_weights: None,
    }
}

/// The operability error of a library call, as a field error of `key`.
fn field(key: &str, error: &OperabilityError) -> FieldError {
    FieldError::new(key, error.to_string())
}

fn build(source: &Source<OperabilityConfig>) -> Result<(Operability, String), CliError> {
    let config = &source.config;
    let here =
        |key: &str, error: &OperabilityError| CliError::Input(source.error(field(key, error)));
    let vessel = crate::presets::vessel(config.vessel.preset);
    let units: Vec<gyrostab_gyro::GyroUnit> = match config.gyros.preset {
        GyroPreset::None => Vec::new(),
        GyroPreset::Jh750StandInPair => {
            let [a, b] = gyrostab_gyro::presets::jh750_stand_in_pair().into_units();
            vec![a, b]
        }
        GyroPreset::TownsendShenoi => vec![gyrostab_gyro::presets::townsend_shenoi_flywheel()],
        GyroPreset::Seebar => vec![gyrostab_gyro::presets::seebar_flywheel()],
    };
    let climate = match &config.climate.file {
        None => ScatterDiagram::north_atlantic_bales_1983(),
        Some(path) => {
            let text = read_limited(path, "scatter diagram")?;
            ScatterDiagram::from_csv(&text, &path.display().to_string()).map_err(|error| {
                CliError::Input(InputError {
                    file: None,
                    position: None,
                    field: None,
                    message: error.to_string(),
                })
            })?
        }
    };
    let family = match config.climate.spectrum.as_deref() {
        None | Some("bretschneider") => SpectrumFamily::Bretschneider,
        Some("jonswap") => SpectrumFamily::Jonswap {
            gamma: config.climate.gamma.unwrap_or(3.3),
        },
        Some(other) => {
            return Err(CliError::Input(source.error(FieldError::new(
                "climate.spectrum",
                format!("must be `bretschneider` or `jonswap`, got `{other}`"),
            ))));
        }
    };
    let profile_section = config.profile.clone().unwrap_or_else(default_profile);
    let weights =
        |key: &str, given: &Option<Vec<f64>>, count: usize| -> Result<Vec<f64>, CliError> {
            match given {
                None => Ok(vec![1.0; count]),
                Some(w) if w.len() == count => Ok(w.clone()),
                Some(w) => Err(CliError::Input(source.error(FieldError::new(
                    key,
                    format!(
                        "{} weights for {count} values: give one weight per value",
                        w.len()
                    ),
                )))),
            }
        };
    let heading_weights = weights(
        "profile.heading_weights",
        &profile_section.heading_weights,
        profile_section.headings_deg.len(),
    )?;
    let speed_weights = weights(
        "profile.speed_weights",
        &profile_section.speed_weights,
        profile_section.speeds_m_s.len(),
    )?;
    let headings: Vec<(f64, f64)> = profile_section
        .headings_deg
        .iter()
        .copied()
        .zip(heading_weights)
        .collect();
    let speeds: Vec<(f64, f64)> = profile_section
        .speeds_m_s
        .iter()
        .copied()
        .zip(speed_weights)
        .collect();
    let profile = OperationalProfile::from_degrees(&headings, &speeds)
        .map_err(|error| here("profile", &error))?;
    let criteria = match &config.criteria {
        None => vec![
            criteria::nordforsk_fast_small_craft_roll(),
            criteria::precession_on_stops(0.02).map_err(|e| here("criteria", &e))?,
        ],
        Some(list) if list.is_empty() => {
            return Err(CliError::Input(source.error(FieldError::new(
                "criteria",
                "is empty: give at least one [[criteria]] table",
            ))));
        }
        Some(list) => list
            .iter()
            .enumerate()
            .map(|(i, c)| {
                criterion(c).map_err(|e| {
                    CliError::Input(
                        source.error(FieldError::new(format!("criteria.{i}.{}", e.0), e.1)),
                    )
                })
            })
            .collect::<Result<Vec<_>, _>>()?,
    };
    let mut builder = Operability::builder()
        .vessel(&vessel)
        .units(units)
        .climate(climate)
        .profile(profile)
        .criteria(criteria)
        .spectrum(family);
    if let Some(s) = config.climate.spreading_exponent {
        let spreading =
            CosineSpreading::new(s).map_err(|e| here("climate.spreading_exponent", &e.into()))?;
        builder = builder.spreading(spreading);
    }
    if let Some(cutoff) = config.climate.cutoff_rad_s {
        builder = builder.cutoff(cutoff);
    }
    let analysis = builder.build().map_err(|e| here("climate", &e))?;
    let vessel_name = serde_json::to_value(config.vessel.preset)
        .ok()
        .and_then(|v| v.as_str().map(str::to_owned))
        .unwrap_or_else(|| format!("{:?}", config.vessel.preset));
    Ok((analysis, vessel_name))
}

/// A criterion from its table; the error's key under the table and message.
fn criterion(section: &CriterionSection) -> Result<Criterion, (&'static str, String)> {
    let quantity = match section.quantity.as_str() {
        "roll_rms" => Quantity::RollRms,
        "roll_significant_amplitude" => Quantity::RollSignificantAmplitude,
        "roll_acceleration_rms" => Quantity::RollAccelerationRms,
        "lateral_acceleration_rms" => Quantity::LateralAccelerationRms {
            height: section.height_m.ok_or((
                "height_m",
                "a lateral acceleration needs the point's height above the roll axis, m".to_owned(),
            ))?,
        },
        "vertical_acceleration_rms" => Quantity::VerticalAccelerationRms {
            offset: section.offset_m.ok_or((
                "offset_m",
                "a vertical acceleration needs the point's offset from the centreline, m"
                    .to_owned(),
            ))?,
        },
        "precession_on_stops" => Quantity::PrecessionOnStops,
        other => {
            return Err((
                "quantity",
                format!(
                    "`{other}` is not one of roll_rms, roll_significant_amplitude, roll_acceleration_rms, lateral_acceleration_rms, vertical_acceleration_rms, precession_on_stops"
                ),
            ));
        }
    };
    Criterion::from_value_and_unit(
        section.name.clone(),
        quantity,
        section.limit,
        section.unit.as_deref(),
        section.source.clone().unwrap_or_else(|| "user".to_owned()),
    )
    .map_err(|e| {
        let key = if matches!(e, OperabilityError::MissingUnit { .. }) {
            "unit"
        } else {
            "limit"
        };
        (key, e.to_string())
    })
}

/// The built-in case: `examples/operability.toml`, the commented profile
/// shipped with the project (one source for the example and the default).
pub const BUILT_IN_PROFILE: &str = include_str!("../../../../examples/operability.toml");

/// The built-in case parsed.
///
/// # Errors
/// Never for the shipped file (a test parses it).
pub fn built_in() -> Result<Source<OperabilityConfig>, InputError> {
    Source::parse(None, BUILT_IN_PROFILE.to_owned())
}

/// The JSON document.
#[derive(Debug, Serialize)]
struct Document {
    command: &'static str,
    version: &'static str,
    vessel: String,
    climate: String,
    climate_source: String,
    /// `"hull_excitation_database"` or `"slope_model"`.
    wave_moment: &'static str,
    cutoff_rad_s: f64,
    headings_deg: Vec<f64>,
    speeds_m_s: Vec<f64>,
    criteria: Vec<CriterionReport>,
    operability_off: f64,
    operability_on: f64,
    by_heading_speed: Vec<Vec<[f64; 2]>>,
    limiting_hs_m: Vec<LimitReport>,
    time_domain: Option<Vec<CheckReport>>,
    boundary_cases: Option<usize>,
    choice: Option<ChoiceReport>,
    files: Vec<String>,
}

#[derive(Debug, Serialize)]
struct CriterionReport {
    name: String,
    quantity: &'static str,
    limit_si: f64,
    si_unit: &'static str,
    source: String,
}

#[derive(Debug, Serialize)]
struct LimitReport {
    heading_deg: f64,
    speed_m_s: f64,
    period_s: f64,
    off: Option<f64>,
    on: Option<f64>,
}

#[derive(Debug, Serialize)]
struct CheckReport {
    hs_m: f64,
    period_s: f64,
    heading_deg: f64,
    speed_m_s: f64,
    roll_std_frequency_deg: [f64; 2],
    roll_std_time_deg: [f64; 2],
    operable_frequency: [bool; 2],
    operable_time: [bool; 2],
    capsizes: [u64; 2],
}

#[derive(Debug, Serialize)]
struct ChoiceReport {
    target_percent: f64,
    operability_off_percent: f64,
    chosen: Option<String>,
    options: Vec<(String, usize, f64, f64, f64)>,
    skipped: Vec<(String, &'static str)>,
    rule_of_thumb_n_m_s: [f64; 2],
}

/// Limiting heights above this are shown as none, m.
const MAX_SHOWN_HS: f64 = 100.0;

fn finite(value: f64) -> Option<f64> {
    (value < MAX_SHOWN_HS).then_some(value)
}

/// Runs the command.
///
/// # Errors
/// [`CliError::Input`] for a bad file, [`CliError::Run`] if a run fails.
pub fn run(args: &OperabilityArgs) -> Result<CommandOutput, CliError> {
    let source = match args.config.as_deref() {
        Some(path) => Source::<OperabilityConfig>::load(path)?,
        None => built_in()?,
    };
    let (analysis, vessel_name) = build(&source)?;
    let result = analysis
        .frequency_domain()
        .map_err(|e| CliError::run("the frequency-domain analysis failed", e))?;
    let time_section = &source.config.time_domain;
    let report = if time_section.enabled && !args.no_time_domain {
        let settings = TimeDomainSettings {
            seeds: time_section.seeds,
            duration: time_section.duration_s,
            max_cases: time_section.max_cases,
            ..Default::default()
        };
        Some(
            analysis
                .check_in_time_domain(&result, &settings)
                .map_err(|e| CliError::run("the time-domain checks failed", e))?,
        )
    } else {
        None
    };
    let choice = match &source.config.choice {
        None => None,
        Some(section) => {
            let catalogue = match &section.catalogue {
                None => Catalogue::built_in(),
                Some(path) => {
                    let text = read_limited(path, "catalogue")?;
                    Catalogue::from_csv(&text, &path.display().to_string()).map_err(|e| {
                        CliError::Input(InputError {
                            file: None,
                            position: None,
                            field: None,
                            message: e.to_string(),
                        })
                    })?
                }
            };
            Some((
                choose_unit(
                    &analysis,
                    &catalogue,
                    section.target_percent / 100.0,
                    UnitAssumptions::default(),
                )
                .map_err(|e| CliError::Input(source.error(field("choice.target_percent", &e))))?,
                catalogue,
            ))
        }
    };
    let mut files = OutputFiles::new();
    if let Some(folder) = &args.report.csv {
        files.add(
            folder.join("operability_cases.csv"),
            cases_csv(&analysis, &result).into_bytes(),
        );
        files.add(
            folder.join("limiting_hs.csv"),
            limits_csv(&analysis, &result).into_bytes(),
        );
    }
    if !args.no_plots {
        add_figure(
            &mut files,
            &args.out,
            "operability_by_heading",
            &heading_figure(&analysis, &result),
        )?;
        add_figure(
            &mut files,
            &args.out,
            "limiting_hs",
            &limit_figure(&analysis, &result),
        )?;
        add_figure(
            &mut files,
            &args.out,
            "roll_over_climate",
            &climate_figure(&analysis, &result),
        )?;
    }
    let stdout = if args.report.json {
        json_text(&document(
            &analysis,
            &result,
            report.as_ref(),
            choice.as_ref(),
            vessel_name,
            &files,
        ))?
    } else {
        let mut text = text_report(
            &analysis,
            &result,
            report.as_ref(),
            choice.as_ref(),
            &vessel_name,
        );
        text.push_str(&files_note(&files));
        text
    };
    Ok(CommandOutput { stdout, files })
}

/// A heading in degrees as the user wrote it: degrees → radians → degrees
/// leaves 29.999999999999996 for 30; rounded to 10⁻⁹ degree.
fn heading_deg(analysis: &Operability, h: usize) -> f64 {
    (analysis.profile().headings()[h].angle.to_degrees() * 1e9).round() / 1e9
}

fn speed(analysis: &Operability, s: usize) -> f64 {
    analysis.profile().speeds()[s].speed
}

fn document(
    analysis: &Operability,
    result: &OperabilityResult,
    report: Option<&TimeDomainReport>,
    choice: Option<&(UnitChoice, Catalogue)>,
    vessel: String,
    files: &OutputFiles,
) -> Document {
    let climate = analysis.climate();
    Document {
        command: "operability",
        version: env!("CARGO_PKG_VERSION"),
        vessel,
        climate: climate.name().to_owned(),
        climate_source: climate.source().to_owned(),
        wave_moment: if analysis.excitation().is_some() {
            "hull_excitation_database"
        } else {
            "slope_model"
        },
        cutoff_rad_s: analysis.cutoff(),
        headings_deg: (0..analysis.profile().headings().len())
            .map(|h| heading_deg(analysis, h))
            .collect(),
        speeds_m_s: (0..analysis.profile().speeds().len())
            .map(|s| speed(analysis, s))
            .collect(),
        criteria: analysis
            .criteria()
            .iter()
            .map(|c| CriterionReport {
                name: c.name.clone(),
                quantity: c.quantity.key(),
                limit_si: c.limit,
                si_unit: c.quantity.si_unit(),
                source: c.source.clone(),
            })
            .collect(),
        operability_off: result.overall.off,
        operability_on: result.overall.on,
        by_heading_speed: result
            .by_heading_speed
            .iter()
            .map(|row| row.iter().map(|v| [v.off, v.on]).collect())
            .collect(),
        limiting_hs_m: result
            .limiting
            .iter()
            .map(|l| LimitReport {
                heading_deg: heading_deg(analysis, l.heading),
                speed_m_s: speed(analysis, l.speed),
                period_s: l.period,
                off: finite(l.hs.off),
                on: finite(l.hs.on),
            })
            .collect(),
        boundary_cases: report.map(|r| r.boundary_cases),
        time_domain: report.map(|r| {
            r.checks
                .iter()
                .map(|c| CheckReport {
                    hs_m: c.case.cell.hs,
                    period_s: c.case.cell.period,
                    heading_deg: heading_deg(analysis, c.case.heading),
                    speed_m_s: speed(analysis, c.case.speed),
                    roll_std_frequency_deg: [
                        c.case.off.roll_std.to_degrees(),
                        c.case.on.roll_std.to_degrees(),
                    ],
                    roll_std_time_deg: [c.off.roll_std.to_degrees(), c.on.roll_std.to_degrees()],
                    operable_frequency: [c.case.off.operable, c.case.on.operable],
                    operable_time: [c.off.operable, c.on.operable],
                    capsizes: [c.capsizes.0, c.capsizes.1],
                })
                .collect()
        }),
        choice: choice.map(|(choice, catalogue)| {
            let name = |i: usize| {
                let u = &catalogue.units()[i];
                format!("{} {}", u.maker, u.model)
            };
            ChoiceReport {
                target_percent: 100.0 * choice.target,
                operability_off_percent: 100.0 * choice.gyros_off,
                chosen: choice.chosen.map(|i| {
                    let o = &choice.options[i];
                    format!("{} × {}", o.count, name(o.index))
                }),
                options: choice
                    .options
                    .iter()
                    .map(|o| {
                        (
                            name(o.index),
                            o.count,
                            o.weight,
                            o.angular_momentum,
                            100.0 * o.operability,
                        )
                    })
                    .collect(),
                skipped: choice
                    .skipped
                    .iter()
                    .map(|&(i, why)| (name(i), why))
                    .collect(),
                rule_of_thumb_n_m_s: [choice.rule_of_thumb.0, choice.rule_of_thumb.1],
            }
        }),
        files: file_list(files),
    }
}

fn text_report(
    analysis: &Operability,
    result: &OperabilityResult,
    report: Option<&TimeDomainReport>,
    choice: Option<&(UnitChoice, Catalogue)>,
    vessel: &str,
) -> String {
    let mut t = String::new();
    let climate = analysis.climate();
    t.push_str(&format!(
        "operability of {vessel} with {} gyro unit{} over {} ({} cells; source: {})\n",
        analysis.units().len(),
        if analysis.units().len() == 1 { "" } else { "s" },
        climate.name(),
        climate.cells().count(),
        climate.source()
    ));
    t.push_str(&format!(
        "spectrum {:?}, {}, cut-off {:.4} rad/s; one-DOF roll, heading through the encounter frequency and {}\n",
        analysis.spectrum_family(),
        match analysis.crests() {
            Crests::Long => "long-crested".to_owned(),
            Crests::Short(s) => format!("short-crested cos-2s, s = {}", s.exponent()),
        },
        analysis.cutoff(),
        if analysis.excitation().is_some() {
            "the wave moment of the hull's excitation database X44(omega, heading) (zero-speed BEM)"
        } else {
            "the wave slope across the hull (slope model)"
        }
    ));
    t.push_str("criteria:\n");
    for c in analysis.criteria() {
        let (factor, unit) = c.display_factor();
        t.push_str(&format!(
            "  {:<44} {} <= {:.3} {unit}  ({})\n",
            c.name,
            c.quantity.key(),
            c.limit * factor,
            c.source
        ));
    }
    t.push_str(&format!(
        "\noperability: {:.1} % gyros off, {:.1} % gyros on (frequency domain)\n\n",
        100.0 * result.overall.off,
        100.0 * result.overall.on
    ));
    t.push_str("operability off / on, % (rows: heading, columns: speed)\n");
    t.push_str(&format!("{:>12}", "heading deg"));
    for s in 0..analysis.profile().speeds().len() {
        t.push_str(&format!("{:>16}", format!("{:.1} m/s", speed(analysis, s))));
    }
    t.push('\n');
    for (h, row) in result.by_heading_speed.iter().enumerate() {
        t.push_str(&format!("{:>12.0}", heading_deg(analysis, h)));
        for v in row {
            t.push_str(&format!(
                "{:>16}",
                format!("{:.1} / {:.1}", 100.0 * v.off, 100.0 * v.on)
            ));
        }
        t.push('\n');
    }
    let kind = climate.period_kind().symbol();
    // Above 100 m nothing in the climate limits (long-crested head and
    // following seas do not roll this one-DOF model at all).
    let fmt = |v: f64| {
        if v < MAX_SHOWN_HS {
            format!("{v:.2}")
        } else {
            "-".to_owned()
        }
    };
    for s in 0..analysis.profile().speeds().len() {
        t.push_str(&format!(
            "\nlimiting Hs, m, off / on, at {:.1} m/s (rows: heading, columns: {kind}, s)\n",
            speed(analysis, s)
        ));
        t.push_str(&format!("{:>12}", "heading deg"));
        for p in climate.periods() {
            t.push_str(&format!("{:>14}", format!("{p}")));
        }
        t.push('\n');
        for h in 0..analysis.profile().headings().len() {
            t.push_str(&format!("{:>12.0}", heading_deg(analysis, h)));
            for l in result
                .limiting
                .iter()
                .filter(|l| l.heading == h && l.speed == s)
            {
                t.push_str(&format!(
                    "{:>14}",
                    format!("{} / {}", fmt(l.hs.off), fmt(l.hs.on))
                ));
            }
            t.push('\n');
        }
    }
    match report {
        None => t.push_str("\ntime-domain checks: not run\n"),
        Some(report) => {
            t.push_str(&format!(
                "\ntime-domain checks of {} of the {} boundary cases ({} seeds of {} s each, full nonlinear model):\n",
                report.checks.len(),
                report.boundary_cases,
                report.settings.seeds,
                report.settings.duration
            ));
            t.push_str("    Hs m   T s  hdg  U m/s   σφ off freq/time deg   σφ on freq/time deg   verdict off   verdict on\n");
            let verdict = |f: bool, d: bool| match (f, d) {
                (true, true) => "ok/ok".to_owned(),
                (false, false) => "no/no".to_owned(),
                (f, _) => format!(
                    "{}/{} DIFFER",
                    if f { "ok" } else { "no" },
                    if f { "no" } else { "ok" }
                ),
            };
            for c in &report.checks {
                t.push_str(&format!(
                    "  {:>6.2} {:>5.1} {:>4.0} {:>6.1}   {:>9.2} / {:<9.2}   {:>8.2} / {:<8.2}   {:<13} {}{}\n",
                    c.case.cell.hs,
                    c.case.cell.period,
                    heading_deg(analysis, c.case.heading),
                    speed(analysis, c.case.speed),
                    c.case.off.roll_std.to_degrees(),
                    c.off.roll_std.to_degrees(),
                    c.case.on.roll_std.to_degrees(),
                    c.on.roll_std.to_degrees(),
                    verdict(c.case.off.operable, c.off.operable),
                    verdict(c.case.on.operable, c.on.operable),
                    if c.capsizes.0 + c.capsizes.1 > 0 {
                        format!("  capsized in {} / {} seeds (off / on)", c.capsizes.0, c.capsizes.1)
                    } else {
                        String::new()
                    }
                ));
            }
            let differ = report.disagreements().count();
            t.push_str(&format!(
                "{differ} of {} checked cases differ in verdict between the frequency and the time domain{}\n",
                report.checks.len(),
                if differ > 0 { " (the time domain's nonlinear model is the judge)" } else { "" }
            ));
        }
    }
    if let Some((choice, catalogue)) = choice {
        t.push_str(&format!(
            "\nunit choice for {:.0} % operability gyros on (gyros off {:.1} %); passive stand-ins of each unit's published h0 (assumed J = {:.2e} s × h0, stops ±{:.0}°, damping by the presets' rule):\n",
            100.0 * choice.target,
            100.0 * choice.gyros_off,
            choice.assumptions.gimbal_inertia_per_angular_momentum,
            choice.assumptions.max_precession.to_degrees()
        ));
        for (i, o) in choice.options.iter().enumerate() {
            let u = &catalogue.units()[o.index];
            t.push_str(&format!(
                "  {} {} {} × {} {}: {:.0} kg, {:.0} N m s, operability {:.1} %\n",
                if Some(i) == choice.chosen { "->" } else { "  " },
                o.count,
                u.maker,
                u.model,
                u.vessel_range
                    .as_deref()
                    .map(|r| format!("({r})"))
                    .unwrap_or_default(),
                o.weight,
                o.angular_momentum,
                100.0 * o.operability
            ));
        }
        for &(i, why) in &choice.skipped {
            let u = &catalogue.units()[i];
            t.push_str(&format!(
                "     {} {}: not evaluated, {why}\n",
                u.maker, u.model
            ));
        }
        if choice.chosen.is_none() {
            t.push_str("  no catalogue unit or pair reaches the target\n");
        }
        t.push_str(&format!(
            "  rule of thumb 0.3–0.45 N m s per kg of displacement: {:.0}–{:.0} N m s (`gyrostab size` gives the project's own sizing for a roll-reduction target)\n",
            choice.rule_of_thumb.0, choice.rule_of_thumb.1
        ));
    }
    t
}

fn cases_csv(analysis: &Operability, result: &OperabilityResult) -> String {
    let mut s = format!(
        "hs_m,{}_s,heading_deg,speed_m_s,share,roll_std_off_deg,roll_std_on_deg,precession_std_on_deg,operable_off,operable_on\n",
        analysis.climate().period_kind().symbol()
    );
    for c in &result.cases {
        s.push_str(&format!(
            "{},{},{},{},{:e},{:.6},{:.6},{:.6},{},{}\n",
            c.cell.hs,
            c.cell.period,
            heading_deg(analysis, c.heading),
            speed(analysis, c.speed),
            c.share,
            c.off.roll_std.to_degrees(),
            c.on.roll_std.to_degrees(),
            c.on.precession_std.to_degrees(),
            c.off.operable,
            c.on.operable
        ));
    }
    s
}

fn limits_csv(analysis: &Operability, result: &OperabilityResult) -> String {
    let mut s = format!(
        "heading_deg,speed_m_s,{}_s,limiting_hs_off_m,limiting_hs_on_m\n",
        analysis.climate().period_kind().symbol()
    );
    let v = |x: f64| {
        if x < MAX_SHOWN_HS {
            format!("{x:.6}")
        } else {
            String::new()
        }
    };
    for l in &result.limiting {
        s.push_str(&format!(
            "{},{},{},{},{}\n",
            heading_deg(analysis, l.heading),
            speed(analysis, l.speed),
            l.period,
            v(l.hs.off),
            v(l.hs.on)
        ));
    }
    s
}

fn line(label: String, points: Vec<(f64, f64)>, color: usize, markers: bool) -> Line {
    Line {
        label: Some(label),
        points,
        color: PALETTE[color % PALETTE.len()],
        markers,
    }
}

/// Operability per heading as the seakeeping polar: one closed curve per
/// speed, gyros off dashed, gyros on solid, in the speed's colour; the
/// first speed widest, so that speeds with the same operability (common:
/// the values step with the climate's cells) all show.
fn heading_figure(analysis: &Operability, result: &OperabilityResult) -> PolarFigure {
    let mut figure = PolarFigure::new(
        format!(
            "Operability per heading and speed: {:.1} % gyros off, {:.1} % on",
            100.0 * result.overall.off,
            100.0 * result.overall.on
        ),
        "operability, % of the time",
    );
    let speeds = analysis.profile().speeds().len();
    for s in 0..speeds {
        for on in [false, true] {
            let points = (0..analysis.profile().headings().len())
                .map(|h| {
                    let v = result.by_heading_speed[h][s];
                    (
                        heading_deg(analysis, h),
                        100.0 * if on { v.on } else { v.off },
                    )
                })
                .collect();
            figure.curves.push(PolarCurve {
                label: format!(
                    "{:.1} m/s gyros {}",
                    speed(analysis, s),
                    if on { "on" } else { "off" }
                ),
                points,
                color: PALETTE[s % PALETTE.len()],
                dashed: !on,
                stroke: 2 + 2 * (speeds - 1 - s).min(3) as u32,
            });
        }
    }
    figure
}

/// Limiting Hs shown at most, m: a heading that barely rolls the vessel
/// (near head or following seas) can have a limit far above any sea, and
/// would flatten the other headings' lines.
const PLOT_HS_CAP: f64 = 20.0;

/// Limiting Hs against period, one line per heading: a pair of panels,
/// gyros off above gyros on, for every speed of the profile in its order,
/// all on one y range so that panels compare by eye.
fn limit_figure(analysis: &Operability, result: &OperabilityResult) -> Figure {
    let speeds = analysis.profile().speeds().len();
    let mut panels = Vec::new();
    let mut top: f64 = 0.0;
    for s in 0..speeds {
        for on in [false, true] {
            let mut lines = Vec::new();
            for h in 0..analysis.profile().headings().len() {
                let points: Vec<(f64, f64)> = result
                    .limiting
                    .iter()
                    .filter(|l| l.heading == h && l.speed == s)
                    .map(|l| (l.period, if on { l.hs.on } else { l.hs.off }))
                    .filter(|p| p.1 < MAX_SHOWN_HS)
                    .map(|(t, hs)| (t, hs.min(PLOT_HS_CAP)))
                    .collect();
                top = points.iter().fold(top, |top, p| top.max(p.1));
                if !points.is_empty() {
                    lines.push(line(
                        format!("{:.0}°", heading_deg(analysis, h)),
                        points,
                        h,
                        false,
                    ));
                }
            }
            panels.push(Panel {
                y_label: format!(
                    "Hs at {:.1} m/s, gyros {}, m",
                    speed(analysis, s),
                    if on { "on" } else { "off" }
                ),
                lines,
                guides: vec![],
                y_range: None,
            });
        }
    }
    let range = (0.0, if top > 0.0 { 1.05 * top } else { 1.0 });
    for panel in &mut panels {
        panel.y_range = Some(range);
    }
    Figure {
        title: format!(
            "Limiting significant wave height per heading, period and speed (capped at {PLOT_HS_CAP:.0} m)"
        ),
        x_label: period_axis(analysis.climate().period_kind()),
        panels,
        width: 900,
        // Two panels per speed: shorter ones keep three speeds' figure
        // within a screen's scroll or two.
        panel_height: if speeds > 1 { 260 } else { 320 },
    }
}

/// The axis label of a scatter diagram's periods: "Tp, s", "Tz, s", "T1, s".
fn period_axis(kind: PeriodKind) -> String {
    let symbol = kind.symbol();
    let mut letters = symbol.chars();
    match letters.next() {
        Some(first) => format!("{}{}, s", first.to_ascii_uppercase(), letters.as_str()),
        None => "period, s".into(),
    }
}

/// A bin centre as a short label: 0.875 → "0.88", 5.5 → "5.5", 3 → "3".
fn bin_label(value: f64) -> String {
    let text = format!("{value:.2}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// The RMS roll limit a cell's roll is held to, deg: the tightest RMS roll
/// criterion, or a significant amplitude's limit over 2 (2 σ_φ, see
/// [`Quantity::RollSignificantAmplitude`]); `None` without a roll criterion.
fn roll_rms_limit_deg(analysis: &Operability) -> Option<f64> {
    analysis
        .criteria()
        .iter()
        .filter_map(|c| match c.quantity {
            Quantity::RollRms => Some(c.limit),
            Quantity::RollSignificantAmplitude => Some(0.5 * c.limit),
            _ => None,
        })
        .map(f64::to_degrees)
        .reduce(f64::min)
}

/// Profile-weighted RMS roll of each cell of the scatter diagram as a heat
/// map (Hs rows × period columns), gyros off and on side by side; cells
/// over the roll limit outlined, cells the diagram does not hold blank.
fn climate_figure(analysis: &Operability, result: &OperabilityResult) -> HeatMap {
    let climate = analysis.climate();
    let limit = roll_rms_limit_deg(analysis);
    let mut panels = Vec::new();
    for on in [false, true] {
        let mut values = vec![vec![None; climate.periods().len()]; climate.heights().len()];
        let mut marked = vec![vec![false; climate.periods().len()]; climate.heights().len()];
        for cell in climate.cells() {
            let mut variance = 0.0;
            let mut weight = 0.0;
            for c in result.cases.iter().filter(|c| c.cell == cell) {
                let share = analysis.profile().share(c.heading, c.speed);
                let s = if on { c.on.roll_std } else { c.off.roll_std };
                variance += share * s * s;
                weight += share;
            }
            if weight > 0.0 {
                let rms_deg = (variance / weight).sqrt().to_degrees();
                values[cell.row][cell.column] = Some(rms_deg);
                marked[cell.row][cell.column] = limit.is_some_and(|limit| rms_deg > limit);
            }
        }
        panels.push(HeatPanel {
            caption: format!("gyros {}", if on { "on" } else { "off" }),
            values,
            marked,
        });
    }
    let map = HeatMap::new(
        "RMS roll over the scatter diagram (weighted over the profile's headings and speeds)",
        climate.heights().iter().map(|&hs| bin_label(hs)).collect(),
        climate.periods().iter().map(|&t| bin_label(t)).collect(),
    );
    HeatMap {
        row_label: "Hs, m".into(),
        column_label: period_axis(climate.period_kind()),
        panels,
        scale_label: "RMS roll, deg".into(),
        mark_note: match limit {
            Some(limit) => format!(
                "outlined: the profile-weighted RMS roll above the {limit:.1}° limit \
                 (a cell inside it may still fail at some headings)"
            ),
            None => "no roll criterion: no cell outlined".into(),
        },
        show_values: climate.periods().len() <= 12,
        ..map
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Source<OperabilityConfig>, InputError> {
        Source::parse(Some(Path::new("profile.toml")), text.to_owned())
    }

    #[test]
    fn operability_figure_labels_are_short_and_capitalised() {
        assert_eq!(bin_label(0.875), "0.88");
        assert_eq!(bin_label(5.5), "5.5");
        assert_eq!(bin_label(3.0), "3");
        assert_eq!(bin_label(10.0), "10");
        assert_eq!(period_axis(PeriodKind::Peak), "Tp, s");
        assert_eq!(period_axis(PeriodKind::ZeroCrossing), "Tz, s");
    }

    #[test]
    fn operability_figures_of_the_built_in_case_show_every_cell_and_speed() {
        let (analysis, _) = build(&built_in().unwrap()).unwrap();
        let result = analysis.frequency_domain().unwrap();
        let polar = heading_figure(&analysis, &result);
        assert_eq!(polar.curves.len(), 2 * analysis.profile().speeds().len());
        let svg = polar.to_svg().unwrap();
        assert!(svg.contains("2.5 m/s gyros on") && svg.contains("90° beam"));
        let map = climate_figure(&analysis, &result);
        let filled: usize = map.panels[0].values.iter().flatten().flatten().count();
        assert_eq!(filled, analysis.climate().cells().count());
        // The 4° RMS criterion: a cell is outlined exactly when its
        // profile-averaged roll is above it, and the gyros outline fewer.
        let limit = roll_rms_limit_deg(&analysis).unwrap();
        assert!((limit - 4.0).abs() < 1e-9, "{limit}");
        for panel in &map.panels {
            for (values, marks) in panel.values.iter().zip(&panel.marked) {
                for (value, &marked) in values.iter().zip(marks) {
                    assert_eq!(marked, value.is_some_and(|v| v > limit));
                }
            }
        }
        let count = |p: &HeatPanel| p.marked.iter().flatten().filter(|&&m| m).count();
        assert!(count(&map.panels[1]) < count(&map.panels[0]));
        let svg = map.to_svg().unwrap();
        assert!(svg.contains("gyros off") && svg.contains("Tp, s") && svg.contains("4.0°"));
    }

    #[test]
    fn operability_limiting_hs_figure_and_table_cover_every_speed() {
        let (analysis, _) = build(&built_in().unwrap()).unwrap();
        let result = analysis.frequency_domain().unwrap();
        let speeds = analysis.profile().speeds().len();
        assert!(speeds > 1, "the built-in profile has several speeds");
        let figure = limit_figure(&analysis, &result);
        assert_eq!(figure.panels.len(), 2 * speeds);
        let headings = analysis.profile().headings().len();
        for (index, panel) in figure.panels.iter().enumerate() {
            let (s, on) = (index / 2, index % 2 == 1);
            let label = format!(
                "{:.1} m/s, gyros {}",
                speed(&analysis, s),
                if on { "on" } else { "off" }
            );
            assert!(panel.y_label.contains(&label), "{}", panel.y_label);
            // Each line is one heading's limits at this speed, read back
            // from the result by heading label (those shown: finite ones).
            for line in &panel.lines {
                let h = (0..headings)
                    .find(|&h| {
                        line.label.as_deref()
                            == Some(&*format!("{:.0}°", heading_deg(&analysis, h)))
                    })
                    .unwrap();
                let expected: Vec<(f64, f64)> = result
                    .limiting
                    .iter()
                    .filter(|l| l.heading == h && l.speed == s)
                    .map(|l| (l.period, if on { l.hs.on } else { l.hs.off }))
                    .filter(|p| p.1 < MAX_SHOWN_HS)
                    .map(|(t, hs)| (t, hs.min(PLOT_HS_CAP)))
                    .collect();
                assert_eq!(line.points, expected);
            }
            // Beam seas roll the vessel at every speed: a line at least.
            assert!(!panel.lines.is_empty());
        }
        // One y range for all panels, holding every point.
        let range = figure.panels[0].y_range.unwrap();
        for panel in &figure.panels {
            assert_eq!(panel.y_range, Some(range));
            for point in panel.lines.iter().flat_map(|l| &l.points) {
                assert!(point.1 >= range.0 && point.1 <= range.1, "{point:?}");
            }
        }
        let svg = figure.to_svg().unwrap();
        let text = text_report(&analysis, &result, None, None, "stand-in");
        for s in 0..speeds {
            let at = format!("{:.1} m/s", speed(&analysis, s));
            assert!(svg.contains(&format!("Hs at {at}, gyros on")), "{at}");
            assert!(
                text.contains(&format!("limiting Hs, m, off / on, at {at} ")),
                "{text}"
            );
        }
        // Each speed's table: a row per heading with a value per period.
        let tables = text.split("limiting Hs, m, off / on, at ").skip(1);
        assert_eq!(tables.clone().count(), speeds);
        for table in tables {
            let rows: Vec<&str> = table.lines().skip(2).take(headings).collect();
            for row in rows {
                assert_eq!(
                    row.matches(" / ").count(),
                    analysis.climate().periods().len(),
                    "{row}"
                );
            }
        }
    }

    #[test]
    fn operability_criterion_without_unit_is_located() {
        let text = "[[criteria]]\nname = \"roll\"\nquantity = \"roll_rms\"\nlimit = 4.0\n";
        let source = parse(text).unwrap();
        let error = build(&source).unwrap_err().to_string();
        assert!(error.starts_with("profile.toml:1:"), "{error}");
        assert!(
            error.contains("criteria.0.unit") && error.contains("deg"),
            "{error}"
        );
    }

    #[test]
    fn operability_empty_profile_is_refused() {
        let text = "[profile]\nheadings_deg = []\nspeeds_m_s = [0.0]\n";
        let source = parse(text).unwrap();
        let error = build(&source).unwrap_err().to_string();
        assert!(
            error.contains("profile") && error.contains("empty"),
            "{error}"
        );
    }

    #[test]
    fn operability_negative_count_is_located() {
        let directory = tempfile::tempdir().unwrap();
        let csv = directory.path().join("area.csv");
        std::fs::write(&csv, "hs_m/tz_s,5.5\n1.0,-3\n").unwrap();
        let text = format!("[climate]\nfile = \"{}\"\n", csv.display());
        let source = parse(&text).unwrap();
        let error = build(&source).unwrap_err().to_string();
        assert!(
            error.contains("area.csv:2") && error.contains("-3"),
            "{error}"
        );
    }

    #[test]
    fn operability_built_in_case_runs_in_the_frequency_domain() {
        let source = built_in().unwrap();
        let (analysis, _) = build(&source).unwrap();
        let result = analysis.frequency_domain().unwrap();
        assert!(result.overall.on >= result.overall.off);
        let text = text_report(&analysis, &result, None, None, "stand-in");
        assert!(text.contains("operability:"), "{text}");
        let csv = cases_csv(&analysis, &result);
        assert_eq!(csv.lines().count(), 1 + result.cases.len());
    }

    #[test]
    fn operability_of_the_bem_boat_takes_its_database_and_refuses_a_cut_off_above_it() {
        let text = "[vessel]\npreset = \"jh750_bem_stand_in\"\n";
        let (analysis, _) = build(&parse(text).unwrap()).unwrap();
        assert!(analysis.excitation().is_some());
        let result = analysis.frequency_domain().unwrap();
        let report = text_report(&analysis, &result, None, None, "bem");
        assert!(report.contains("excitation database"), "{report}");
        let above = "[vessel]\npreset = \"jh750_bem_stand_in\"\n[climate]\ncutoff_rad_s = 8.0\n";
        let error = build(&parse(above).unwrap()).unwrap_err().to_string();
        assert!(
            error.starts_with("profile.toml:")
                && error.contains("cutoff")
                && error.contains("database"),
            "{error}"
        );
    }
}
