//! `gyrostab reproduce`: the seed paper's experiments on the 7.5 m boat with
//! the double gyro at 6000 rpm — WMO sea states 1–5 at the paper's middle
//! heights (section 4) and Table 1's two North Atlantic sea states — each
//! in the open ocean's reading and as a fetch-limited short sea, gyros off
//! and on, beside the paper's figures.

use gyrostab::sea::PaperSeaState;
use rayon::prelude::*;
use serde::Serialize;

use crate::cli::ReproduceArgs;
use crate::commands::simulate::method_label;
use crate::commands::{
    CommandOutput, add_plots, add_series_csv, build, file_list, files_note, json_text,
};
use crate::config::{Config, ConfigSource, VesselConfig, VesselPreset};
use crate::error::CliError;
use crate::output::OutputFiles;
use crate::paper::{PaperExperiment, SECTION_4, TABLE_1};
use crate::progress;
use crate::report::table::{Align, Table, number, scientific};
use crate::scenario::{IrregularSetup, Scenario, SeaSetup};
use crate::seas::{
    Condition, FETCH_LIMITED_GAMMA, NamedSpectrum, fetch_limited_peak_period, wmo_sea,
};
use crate::summary::{ScenarioSummary, beyond_data_note, roll_max_cell};

/// One of our runs of one of the paper's experiments.
#[derive(Debug, Clone)]
struct Experiment {
    paper: PaperExperiment,
    condition: Condition,
    scenario: Scenario,
}

/// A finished experiment, as reported.
#[derive(Debug, Clone, Serialize)]
struct ExperimentReport {
    /// The paper's experiment: `ss1` … `ss5`, `table1-ss1`, `table1-ss2`.
    experiment: &'static str,
    /// `open_ocean` or `fetch_limited`.
    condition: &'static str,
    #[serde(flatten)]
    summary: ScenarioSummary,
    /// The paper's figures for this experiment.
    paper: PaperExperiment,
}

/// Which reading of one experiment is closer to the paper's.
#[derive(Debug, Clone, Serialize)]
struct Closer {
    experiment: &'static str,
    paper_reduction_max: f64,
    open_ocean_reduction_max: f64,
    fetch_limited_reduction_max: f64,
    /// Whether a run of the open-ocean reading capsized (its reductions
    /// then compare records of different lengths).
    open_ocean_capsized: bool,
    /// Whether a run of the fetch-limited reading capsized.
    fetch_limited_capsized: bool,
    /// The condition whose reduction by maximum is nearer the paper's,
    /// among those without a capsize (none if both capsized).
    closer_by_reduction: Option<&'static str>,
    paper_roll_max_deg_off: f64,
    open_ocean_roll_max_deg_off: f64,
    fetch_limited_roll_max_deg_off: f64,
    /// The condition whose gyro-off maximum roll is nearer the paper's (by
    /// ratio; a capsized run counts at its capsize angle, which it passed;
    /// none if both capsized).
    closer_by_roll_off: Option<&'static str>,
    paper_wave_slope_max_deg: Option<f64>,
    open_ocean_wave_slope_max_deg: f64,
    fetch_limited_wave_slope_max_deg: f64,
    /// The condition whose largest wave slope is nearer the paper's (by
    /// ratio; section 4 only: Table 1 gives no slope).
    closer_by_wave_slope: Option<&'static str>,
}

#[derive(Debug, Serialize)]
struct VesselReport {
    preset: &'static str,
    displacement_kg: f64,
    metacentric_height_m: f64,
    beam_m: f64,
    natural_roll_period_s: f64,
    /// The GZ curve's largest lever, m, and its heel, degrees (none for a
    /// curve without a maximum).
    max_righting_lever_m: Option<f64>,
    angle_of_max_righting_lever_deg: Option<f64>,
    /// Where the GZ curve vanishes, degrees: the capsize angle.
    angle_of_vanishing_stability_deg: Option<f64>,
}

#[derive(Debug, Serialize)]
struct GyroReport {
    label: String,
    units: usize,
    rotor_rpm: Option<f64>,
    angular_momentum_n_m_s: Option<f64>,
    damping_n_m_s_per_rad: Option<f64>,
    max_precession_deg: Option<f64>,
}

#[derive(Debug, Serialize)]
struct ReproduceDocument {
    command: &'static str,
    version: &'static str,
    vessel: VesselReport,
    gyros: GyroReport,
    duration_s: f64,
    integrator: String,
    scenarios: Vec<ExperimentReport>,
    closer: Vec<Closer>,
    files: Vec<String>,
}

/// The highest frequency of the base vessel's excitation database, rad/s.
fn database_highest_frequency(base: &Scenario) -> Option<f64> {
    let excitation = base.vessel.hydrodynamics()?.excitation()?;
    excitation.frequencies().last().copied()
}

/// The base scenario: the built-in one (the 7.5 m stand-in with its double
/// gyro at 6000 rpm, 150 s, RK4 at 0.01 s), in a sea set per experiment.
fn experiments(
    seed: u64,
    vessel: Option<VesselPreset>,
) -> Result<(Scenario, Vec<Experiment>), CliError> {
    let config = Config {
        vessel: vessel.map(|preset| VesselConfig {
            preset: Some(preset),
            ..VesselConfig::default()
        }),
        ..Config::default()
    };
    let mut base = Scenario::from_config("base", &config)?;
    let SeaSetup::Irregular(mut base_sea) = base.sea else {
        return Err(CliError::Run(
            "the built-in scenario lost its irregular sea".to_owned(),
        ));
    };
    // A hull database knows its excitation up to its highest frequency:
    // the seas stop there.
    if let Some(highest) = database_highest_frequency(&base) {
        base_sea.cutoff = base_sea.cutoff.min(highest);
        base.sea = SeaSetup::Irregular(base_sea);
    }
    let natural_period = base.natural_period();
    let sea_error = |error| CliError::run("cannot make the paper's sea", error);
    let mut list = Vec::new();
    let mut push = |paper: PaperExperiment,
                    condition: Condition,
                    spectrum: NamedSpectrum,
                    wmo_code: Option<u8>,
                    steepness_limited: bool| {
        let mut scenario = base.clone();
        scenario.name = format!("{}-{}", paper.label, condition.short_name());
        scenario.sea = SeaSetup::Irregular(IrregularSetup {
            spectrum,
            seed,
            wmo_code,
            condition: Some(condition),
            steepness_limited,
            ..base_sea
        });
        list.push(Experiment {
            paper,
            condition,
            scenario,
        });
    };
    for (code, paper) in (1u8..).zip(SECTION_4) {
        for condition in [Condition::OpenOcean, Condition::FetchLimited] {
            let reading =
                wmo_sea(code, condition, natural_period, None, None).map_err(sea_error)?;
            push(
                paper,
                condition,
                reading.spectrum,
                Some(code),
                reading.steepness_limited,
            );
        }
    }
    for (state, paper) in [PaperSeaState::One, PaperSeaState::Two]
        .into_iter()
        .zip(TABLE_1)
    {
        let hs = state.significant_wave_height();
        // The paper's "average period" as the mean period T1, in the
        // spectrum that takes it (as `PaperSeaState::spectrum`).
        let open = NamedSpectrum::bretschneider_by_mean_period(hs, state.mean_period())
            .map_err(sea_error)?;
        push(paper, Condition::OpenOcean, open, None, false);
        let period = fetch_limited_peak_period(hs, natural_period);
        let short = NamedSpectrum::jonswap(hs, period.peak_period, FETCH_LIMITED_GAMMA)
            .map_err(sea_error)?;
        push(
            paper,
            Condition::FetchLimited,
            short,
            None,
            period.steepness_limited,
        );
    }
    Ok((base, list))
}

/// Runs the command.
///
/// # Errors
/// [`CliError::Run`] if a run or a plot fails.
pub fn run(args: &ReproduceArgs) -> Result<CommandOutput, CliError> {
    let (base, experiments) = experiments(args.seed, args.vessel)?;
    let source = ConfigSource::built_in();
    let bar = progress::bar(experiments.len() as u64, "reproduce");
    // Each experiment is independent: run them in parallel, keep only the
    // summary and the file contents (not the series), in order.
    let results: Vec<Result<(ExperimentReport, OutputFiles), CliError>> = experiments
        .par_iter()
        .map(|experiment| {
            let simulation = build(&experiment.scenario, &source)?;
            let comparison = simulation.compare().map_err(|error| {
                CliError::run(
                    format!("scenario `{}` failed", experiment.scenario.name),
                    error,
                )
            })?;
            let summary =
                ScenarioSummary::new(&experiment.scenario, &comparison).with_whole_sea(&simulation);
            let mut files = OutputFiles::new();
            if !args.no_plots {
                let sea = match &experiment.scenario.sea {
                    SeaSetup::Irregular(sea) => sea.spectrum.label(),
                    other => other.label(),
                };
                let title = format!(
                    "{}: {sea} — paper ({}): {}",
                    experiment.scenario.name,
                    experiment.paper.source,
                    paper_summary(&experiment.paper)
                );
                add_plots(
                    &mut files,
                    &args.out,
                    &experiment.scenario,
                    &title,
                    &comparison,
                )?;
            }
            if let Some(directory) = &args.report.csv {
                add_series_csv(
                    &mut files,
                    directory,
                    &experiment.scenario.name,
                    &comparison,
                )?;
            }
            bar.inc(1);
            Ok((
                ExperimentReport {
                    experiment: experiment.paper.label,
                    condition: experiment.condition.name(),
                    summary,
                    paper: experiment.paper,
                },
                files,
            ))
        })
        .collect();
    bar.finish_and_clear();
    let mut reports = Vec::with_capacity(results.len());
    let mut files = OutputFiles::new();
    for result in results {
        let (report, experiment_files) = result?;
        reports.push(report);
        files.extend(experiment_files);
    }
    let closer = closeness(&reports);
    let stdout = if args.report.json {
        json_text(&ReproduceDocument {
            command: "reproduce",
            version: env!("CARGO_PKG_VERSION"),
            vessel: VesselReport {
                preset: "jh750_stand_in",
                displacement_kg: base.vessel.displacement_mass(),
                metacentric_height_m: base.vessel.metacentric_height(),
                beam_m: base.vessel.beam(),
                natural_roll_period_s: base.natural_period(),
                max_righting_lever_m: base.vessel.restoring().max_gz().map(|(_, gz)| gz),
                angle_of_max_righting_lever_deg: base
                    .vessel
                    .restoring()
                    .max_gz()
                    .map(|(angle, _)| angle.to_degrees()),
                angle_of_vanishing_stability_deg: base
                    .vessel
                    .restoring()
                    .angle_of_vanishing_stability()
                    .map(f64::to_degrees),
            },
            gyros: GyroReport {
                label: base.gyros.label(),
                units: base.gyros.units.len(),
                rotor_rpm: base.gyros.rotor_rpm,
                angular_momentum_n_m_s: base
                    .gyros
                    .units
                    .first()
                    .map(|unit| unit.angular_momentum().abs()),
                damping_n_m_s_per_rad: base.gyros.damping,
                max_precession_deg: crate::commands::stops_deg(&base),
            },
            duration_s: base.duration,
            integrator: method_label(base.method),
            scenarios: reports,
            closer,
            files: file_list(&files),
        })?
    } else {
        let mut text = human_report(&base, args.seed, &reports, &closer);
        text.push_str(&files_note(&files));
        text
    };
    Ok(CommandOutput { stdout, files })
}

fn paper_summary(paper: &PaperExperiment) -> String {
    match paper.roll_max_deg_on {
        Some(on) => format!(
            "roll {}° → {}°, {} %",
            paper.roll_max_deg_off, on, paper.reduction_max
        ),
        None => format!("roll {}°, no reduction", paper.roll_max_deg_off),
    }
}

/// For each experiment, which reading is nearer the paper: by reduction
/// (absolute difference, percentage points) and by gyro-off roll (ratio).
fn closeness(reports: &[ExperimentReport]) -> Vec<Closer> {
    let mut closer = Vec::new();
    for paper in SECTION_4.iter().chain(&TABLE_1) {
        let find = |condition: Condition| {
            reports
                .iter()
                .find(|r| r.experiment == paper.label && r.condition == condition.name())
        };
        let (Some(open), Some(short)) = (find(Condition::OpenOcean), find(Condition::FetchLimited))
        else {
            continue;
        };
        let pick = |open_distance: f64, short_distance: f64| {
            if short_distance < open_distance {
                Condition::FetchLimited.name()
            } else {
                Condition::OpenOcean.name()
            }
        };
        let reduction_distance = |ours: f64| (ours - paper.reduction_max).abs();
        // A capsized run passed its capsize angle: that is its least roll.
        let off_roll =
            |summary: &ScenarioSummary| match (summary.capsized_off, summary.capsize_angle_deg) {
                (true, Some(angle)) => angle,
                _ => summary.roll_max_deg_off,
            };
        let roll_distance = |ours: f64| (ours / paper.roll_max_deg_off).ln().abs();
        closer.push(Closer {
            experiment: paper.label,
            paper_reduction_max: paper.reduction_max,
            open_ocean_reduction_max: open.summary.reduction_max,
            fetch_limited_reduction_max: short.summary.reduction_max,
            open_ocean_capsized: open.summary.capsized,
            fetch_limited_capsized: short.summary.capsized,
            closer_by_reduction: match (open.summary.comparable(), short.summary.comparable()) {
                (true, true) => Some(pick(
                    reduction_distance(open.summary.reduction_max),
                    reduction_distance(short.summary.reduction_max),
                )),
                (true, false) => Some(Condition::OpenOcean.name()),
                (false, true) => Some(Condition::FetchLimited.name()),
                (false, false) => None,
            },
            paper_roll_max_deg_off: paper.roll_max_deg_off,
            open_ocean_roll_max_deg_off: open.summary.roll_max_deg_off,
            fetch_limited_roll_max_deg_off: short.summary.roll_max_deg_off,
            closer_by_roll_off: match (open.summary.capsized_off, short.summary.capsized_off) {
                (true, true) => None,
                _ => Some(pick(
                    roll_distance(off_roll(&open.summary)),
                    roll_distance(off_roll(&short.summary)),
                )),
            },
            paper_wave_slope_max_deg: paper.wave_slope_max_deg,
            open_ocean_wave_slope_max_deg: open.summary.wave_slope_max_deg,
            fetch_limited_wave_slope_max_deg: short.summary.wave_slope_max_deg,
            closer_by_wave_slope: paper.wave_slope_max_deg.map(|slope| {
                let distance = |ours: f64| (ours / slope).ln().abs();
                pick(
                    distance(open.summary.wave_slope_max_deg),
                    distance(short.summary.wave_slope_max_deg),
                )
            }),
        });
    }
    closer
}

fn human_report(
    base: &Scenario,
    seed: u64,
    reports: &[ExperimentReport],
    closer: &[Closer],
) -> String {
    let mut text = String::new();
    text.push_str(
        "The seed paper's experiments (section 4: WMO sea states 1–5 at their middle heights; \
         Table 1: North Atlantic sea states 1 and 2)\n",
    );
    text.push_str(&format!(
        "  vessel  7.5 m stand-in (assumed particulars: the paper gives none){}: {:.0} kg, GM {:.3} m, \
         natural roll period {:.3} s\n",
        if base.vessel.hydrodynamics().is_some() {
            ", with its hull's boundary-element hydrodynamics (radiation memory, wave moment \
             from the excitation database)"
        } else {
            ""
        },
        base.vessel.displacement_mass(),
        base.vessel.metacentric_height(),
        base.natural_period()
    ));
    let restoring = base.vessel.restoring();
    match (restoring.tabulated(), restoring.max_gz()) {
        (Some(curve), Some((angle, lever))) => text.push_str(&format!(
            "  GZ      its hard-chine hull's, to {:.0}°: largest {:.3} m at {:.1}°, vanishing at {} \
             (the capsize angle)\n",
            curve.max_angle().to_degrees(),
            lever,
            angle.to_degrees(),
            restoring
                .angle_of_vanishing_stability()
                .map_or_else(|| "none".to_owned(), |a| format!("{:.1}°", a.to_degrees())),
        )),
        _ => text.push_str("  GZ      linear (GM φ): no angle of vanishing stability, no capsize\n"),
    }
    text.push_str(&format!("  gyros   {}\n", base.gyros.label()));
    if let SeaSetup::Irregular(sea) = &base.sea {
        text.push_str(&format!(
            "  run     {} s, {}, seed {seed}, {} wave components up to {:.4} rad/s{}\n",
            base.duration,
            method_label(base.method),
            sea.components,
            sea.cutoff,
            if database_highest_frequency(base).is_some() {
                " (the hull database's highest frequency: the excitation is not known above it)"
            } else {
                ""
            }
        ));
    }
    text.push_str(
        "  seas    open: Bretschneider, North Atlantic most probable Tp (Table 1: mean period T1 \
         as published); short: fetch-limited JONSWAP γ 3.3,\n          Tp = max(1.1 × roll \
         period, steepness limit √(2π·15·Hs/g)), * = steepness-limited\n\n",
    );
    text.push_str("Ours beside the paper's (maxima in degrees; reductions in percent; the paper's reductions are by maximum)\n");
    let mut table = Table::new([
        ("run", Align::Left),
        ("Hs m", Align::Right),
        ("Tp s", Align::Right),
        ("slope max", Align::Right),
        ("paper", Align::Right),
        ("off max", Align::Right),
        ("paper", Align::Right),
        ("on max", Align::Right),
        ("paper", Align::Right),
        ("red. max", Align::Right),
        ("paper", Align::Right),
        ("red. std", Align::Right),
        ("red. 1/3", Align::Right),
        ("β max", Align::Right),
        ("on stops s", Align::Right),
        ("capsize s off / on", Align::Right),
    ]);
    for report in reports {
        let summary = &report.summary;
        let mark = if summary.sea.steepness_limited {
            "*"
        } else {
            ""
        };
        // A capsized record ends at the capsize: no reduction compares it.
        let reduction =
            |value: f64, decimals: usize| number(summary.comparable().then_some(value), decimals);
        table.push([
            format!("{}{mark}", summary.name),
            number(summary.sea.significant_height_m, 2),
            number(summary.sea.peak_period_s, 2),
            number(Some(summary.wave_slope_max_deg), 2),
            number(report.paper.wave_slope_max_deg, 0),
            roll_max_cell(
                summary.roll_max_deg_off,
                2,
                summary.capsized_off,
                summary.roll_beyond_gz_data_off,
            ),
            number(Some(report.paper.roll_max_deg_off), 1),
            roll_max_cell(
                summary.roll_max_deg_on,
                2,
                summary.capsized_on,
                summary.roll_beyond_gz_data_on,
            ),
            report
                .paper
                .roll_max_deg_on
                .map_or_else(|| "–".to_owned(), |on| number(Some(on), 1)),
            reduction(summary.reduction_max, 1),
            if report.paper.roll_max_deg_on.is_none() {
                "none".to_owned()
            } else {
                number(Some(report.paper.reduction_max), 2)
            },
            reduction(summary.reduction_std, 1),
            reduction(summary.reduction_significant, 1),
            number(Some(summary.max_precession_deg), 1),
            number(Some(summary.time_on_stops_s), 2),
            format!(
                "{} / {}",
                number(summary.capsize_time_s_off, 1),
                number(summary.capsize_time_s_on, 1)
            ),
        ]);
    }
    text.push_str(&table.render());
    if database_highest_frequency(base).is_some() {
        text.push_str(
            "slope max: the equivalent slope M_exc/(Δ·GM) of the hull's excitation database, \
             not the sea's surface slope (the paper's column is the surface slope)\n",
        );
    }
    if reports.iter().any(|r| r.summary.capsized) {
        text.push_str(&format!(
            "capsized: the roll passed the capsize angle ({}°) and the run stopped there; a capsized \
             run's record is shorter, so no reduction is given (the wave slope is the whole sea's)\n",
            number(reports[0].summary.capsize_angle_deg, 1)
        ));
    }
    if let Some(report) = reports
        .iter()
        .find(|r| r.summary.roll_beyond_gz_data_off || r.summary.roll_beyond_gz_data_on)
    {
        text.push_str(&beyond_data_note(report.summary.gz_data_max_deg));
    }

    text.push_str(
        "\nWhich reading is closer to the paper: by its largest wave slope (ratio), its gyro-off \
         maximum roll (ratio), its reduction by maximum (percentage points)\n",
    );
    let mut table = Table::new([
        ("experiment", Align::Left),
        ("paper slope°", Align::Right),
        ("open", Align::Right),
        ("short", Align::Right),
        ("closer", Align::Left),
        ("paper off°", Align::Right),
        ("open", Align::Right),
        ("short", Align::Right),
        ("closer", Align::Left),
        ("paper red.", Align::Right),
        ("open", Align::Right),
        ("short", Align::Right),
        ("closer", Align::Left),
    ]);
    let short_name = |condition: &str| {
        if condition == Condition::FetchLimited.name() {
            "short"
        } else {
            "open"
        }
    };
    let capsized_off = |experiment: &str, condition: Condition| {
        reports.iter().any(|r| {
            r.experiment == experiment && r.condition == condition.name() && r.summary.capsized_off
        })
    };
    for entry in closer {
        let roll = |value: f64, condition: Condition| {
            if capsized_off(entry.experiment, condition) {
                "capsized".to_owned()
            } else {
                number(Some(value), 2)
            }
        };
        let reduction = |value: f64, capsized: bool| number((!capsized).then_some(value), 1);
        table.push([
            entry.experiment.to_owned(),
            number(entry.paper_wave_slope_max_deg, 0),
            number(Some(entry.open_ocean_wave_slope_max_deg), 2),
            number(Some(entry.fetch_limited_wave_slope_max_deg), 2),
            entry
                .closer_by_wave_slope
                .map_or("–", short_name)
                .to_owned(),
            number(Some(entry.paper_roll_max_deg_off), 1),
            roll(entry.open_ocean_roll_max_deg_off, Condition::OpenOcean),
            roll(
                entry.fetch_limited_roll_max_deg_off,
                Condition::FetchLimited,
            ),
            entry.closer_by_roll_off.map_or("–", short_name).to_owned(),
            number(Some(entry.paper_reduction_max), 2),
            reduction(entry.open_ocean_reduction_max, entry.open_ocean_capsized),
            reduction(
                entry.fetch_limited_reduction_max,
                entry.fetch_limited_capsized,
            ),
            entry.closer_by_reduction.map_or("–", short_name).to_owned(),
        ]);
    }
    text.push_str(&table.render());
    text.push_str(
        "(a capsized gyro-off roll counts at the capsize angle, which it passed, and two are not \
         compared; a reading with a capsize has no reduction)\n",
    );
    if base
        .vessel
        .restoring()
        .angle_of_vanishing_stability()
        .is_none()
    {
        text.push_str(
            "note: this vessel's GZ curve never vanishes: it cannot capsize, and rolls past about \
             30° are beyond what a linear GZ describes\n",
        );
    }

    text.push_str("\nThe double gyro's summed torques (the pair's yaw and pitch cancel)\n");
    let mut table = Table::new([
        ("run", Align::Left),
        ("max |Σ roll| N m", Align::Right),
        ("max |Σ yaw| N m", Align::Right),
        ("max unit yaw N m", Align::Right),
        ("Σ yaw / unit yaw", Align::Right),
        ("max |Σ pitch| N m", Align::Right),
        ("capsized", Align::Left),
    ]);
    for report in reports {
        let summary = &report.summary;
        table.push([
            summary.name.clone(),
            number(Some(summary.max_roll_torque_n_m), 0),
            scientific(Some(summary.max_yaw_torque_sum_n_m)),
            number(Some(summary.max_unit_yaw_torque_n_m), 1),
            scientific(summary.yaw_torque_sum_ratio),
            scientific(Some(summary.max_pitch_torque_sum_n_m)),
            if summary.capsized { "yes" } else { "no" }.to_owned(),
        ]);
    }
    text.push_str(&table.render());
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bem_boat_runs_the_same_experiments_cut_off_at_its_database() {
        let (base, list) = experiments(1, Some(VesselPreset::Jh750BemStandIn)).unwrap();
        assert_eq!(list.len(), 14);
        let highest = database_highest_frequency(&base).unwrap();
        for experiment in &list {
            let SeaSetup::Irregular(sea) = &experiment.scenario.sea else {
                panic!("irregular")
            };
            assert!(sea.cutoff <= highest, "{}", sea.cutoff);
        }
        // The built-in boat has no database, and keeps its 8 rad/s.
        let (plain, _) = experiments(1, None).unwrap();
        assert!(database_highest_frequency(&plain).is_none());
        let SeaSetup::Irregular(sea) = &plain.sea else {
            panic!("irregular")
        };
        assert!((sea.cutoff - 8.0).abs() < 1e-12);
    }

    #[test]
    fn fourteen_runs_with_the_papers_heights() {
        let (base, list) = experiments(1, None).unwrap();
        assert_eq!(list.len(), 14);
        assert_eq!(base.gyros.rotor_rpm, Some(6000.0));
        let heights: Vec<f64> = list
            .iter()
            .step_by(2)
            .map(|e| match &e.scenario.sea {
                SeaSetup::Irregular(sea) => sea.spectrum.significant_wave_height(),
                _ => f64::NAN,
            })
            .collect();
        assert_eq!(heights, [0.05, 0.25, 0.82, 1.9, 3.2, 2.5, 2.5]);
        // Table 1's open seas are the library's reading of the paper's sea states.
        for (experiment, state) in list[10..]
            .iter()
            .step_by(2)
            .zip([PaperSeaState::One, PaperSeaState::Two])
        {
            let SeaSetup::Irregular(sea) = &experiment.scenario.sea else {
                panic!("irregular")
            };
            assert_eq!(
                sea.spectrum.shape,
                crate::seas::SpectrumShape::Bretschneider(state.spectrum().unwrap())
            );
        }
        let names: Vec<&str> = list.iter().map(|e| e.scenario.name.as_str()).collect();
        assert_eq!(names[0], "ss1-open");
        assert_eq!(names[13], "table1-ss2-short");
        // Sea states 3–5 and Table 1's short seas are steepness-limited.
        let limited: Vec<bool> = list
            .iter()
            .map(|e| match &e.scenario.sea {
                SeaSetup::Irregular(sea) => sea.steepness_limited,
                _ => false,
            })
            .collect();
        assert_eq!(
            limited,
            [
                false, false, false, false, false, true, false, true, false, true, false, true,
                false, true
            ]
        );
    }
}
