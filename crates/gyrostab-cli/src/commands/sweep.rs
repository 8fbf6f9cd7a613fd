//! `gyrostab sweep`: one scenario's vessel and gyros over WMO sea states,
//! optionally over rotor speeds and dampings, each point over seeds; all
//! runs in parallel (rayon), four to an ensemble of SIMD lanes where they
//! share a model structure, the results in a fixed order and independent
//! of the thread count and of the grouping, since every run is independent
//! and seeded.

use gyrostab_sim::{Ensemble, Spread};
use rayon::prelude::*;
use serde::Serialize;

use crate::cli::SweepArgs;
use crate::commands::simulate::{method_label, scenario_name, with_seed};
use crate::commands::{
    CommandOutput, add_figure, add_series_csv, build, file_list, files_note, json_text,
};
use crate::config::{Config, ConfigSource, GyroConfig, GyroPreset, SeaConfig, SeaKind};
use crate::error::{CliError, FieldError};
use crate::figures::sweep_figure;
use crate::output::OutputFiles;
use crate::progress;
use crate::report::table::{Align, Table, number};
use crate::scenario::{DEFAULT_SEED, Scenario, SeaSetup};
use crate::summary::ScenarioSummary;

/// Most seeds per point of a sweep.
pub const MAX_SEEDS: u64 = 10_000;
/// Most runs (points × seeds) of a sweep: at a few milliseconds each,
/// minutes of work.
pub const MAX_SWEEP_RUNS: u64 = 100_000;

/// `value` as a point name writes it: plainly (`62`, `4000`), or in
/// scientific notation when the plain form would be long (`1e-300`, not
/// three hundred digits: file names have a length limit).
fn short_number(value: f64) -> String {
    let plain = value.to_string();
    if plain.len() <= 12 {
        plain
    } else {
        format!("{value:e}")
    }
}

/// Runs built and run together, a batch at a time (a multiple of the
/// ensemble's lanes and of the two cores' work).
const SWEEP_BATCH: usize = 64;

/// Most CSV a sweep may hold before writing it, bytes (1 GiB).
pub const MAX_SWEEP_CSV_BYTES: f64 = 1024.0 * 1024.0 * 1024.0;
/// Characters a CSV value takes, separator included (a generous
/// estimate: shortest round-trip floats are at most 24).
const CSV_BYTES_PER_VALUE: f64 = 20.0;

/// One point of the sweep: the summaries of its seeds, condensed.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRow {
    /// The point's name.
    pub name: String,
    /// WMO sea state code.
    pub sea_state: u8,
    /// `open_ocean` or `fetch_limited`.
    pub condition: &'static str,
    /// Whether the fetch-limited period was raised to the steepness limit.
    pub steepness_limited: bool,
    /// Significant wave height, m.
    pub significant_height_m: Option<f64>,
    /// Peak period, s.
    pub peak_period_s: Option<f64>,
    /// Rotor speed, rpm.
    pub rotor_rpm: Option<f64>,
    /// Linear precession damping of each unit, N m s/rad.
    pub damping_n_m_s_per_rad: Option<f64>,
    /// Number of seeds.
    pub seeds: u64,
    /// The seeds' mean of the gyro-off roll standard deviation, degrees.
    pub roll_std_deg_off: f64,
    /// The seeds' mean of the gyro-on roll standard deviation, degrees.
    pub roll_std_deg_on: f64,
    /// The seeds' mean of the gyro-off maximum roll, degrees.
    pub roll_max_deg_off: f64,
    /// The seeds' mean of the gyro-on maximum roll, degrees.
    pub roll_max_deg_on: f64,
    /// The seeds' mean reduction by standard deviation, percent.
    pub reduction_std: f64,
    /// 2.5 % quantile of the seeds' reductions by standard deviation.
    pub reduction_std_lower_95: f64,
    /// 97.5 % quantile of the seeds' reductions by standard deviation.
    pub reduction_std_upper_95: f64,
    /// The seeds' mean reduction by maximum, percent.
    pub reduction_max: f64,
    /// 2.5 % quantile of the seeds' reductions by maximum.
    pub reduction_max_lower_95: f64,
    /// 97.5 % quantile of the seeds' reductions by maximum.
    pub reduction_max_upper_95: f64,
    /// The seeds' mean reduction by significant amplitude, percent.
    pub reduction_significant: f64,
    /// Largest precession angle over all seeds, degrees.
    pub max_precession_deg: f64,
    /// The seeds' mean time on the stops, s.
    pub time_on_stops_s: f64,
    /// Largest |Σ yaw torque| over all seeds, N m.
    pub max_yaw_torque_sum_n_m: f64,
    /// Whether any seed's run capsized.
    pub capsized: bool,
    /// Whether any seed's roll went past the GZ curve's data.
    pub roll_beyond_gz_data: bool,
    /// The last heel of the vessel's tabulated GZ curve, degrees (none for
    /// a closed-form law).
    pub gz_data_max_deg: Option<f64>,
}

#[derive(Debug, Serialize)]
struct SweepDocument {
    command: &'static str,
    version: &'static str,
    duration_s: f64,
    integrator: String,
    rows: Vec<SweepRow>,
    files: Vec<String>,
}

/// Checks a list option: every value finite and above `minimum` (or at
/// least it, if `inclusive`).
fn check_list(
    option: &str,
    values: &[f64],
    minimum: f64,
    inclusive: bool,
) -> Result<(), FieldError> {
    for &value in values {
        let ok = value.is_finite() && (value > minimum || (inclusive && value >= minimum));
        if !ok {
            return Err(FieldError::new(
                option,
                format!(
                    "every value must be {} {minimum}, got {value}",
                    if inclusive { "at least" } else { "above" }
                ),
            ));
        }
    }
    Ok(())
}

/// One point's scenario file: the file's, with the sea and gyro settings of
/// the point.
fn point_config(
    base: &Config,
    code: u8,
    fetch_limited: bool,
    rpm: Option<f64>,
    damping: Option<f64>,
) -> Config {
    let mut config = base.clone();
    let old_sea = base.sea.clone().unwrap_or_default();
    config.sea = Some(SeaConfig {
        kind: Some(SeaKind::Wmo),
        wmo_code: Some(code),
        fetch_limited: Some(fetch_limited),
        seed: old_sea.seed,
        components: old_sea.components,
        cutoff_rad_s: old_sea.cutoff_rad_s,
        gamma: old_sea.gamma,
        ..SeaConfig::default()
    });
    if rpm.is_some() || damping.is_some() {
        let mut gyros = base.gyros.clone().unwrap_or(GyroConfig {
            preset: Some(GyroPreset::Jh750StandInPair),
            ..GyroConfig::default()
        });
        if rpm.is_some() {
            gyros.rotor_rpm = rpm;
        }
        if damping.is_some() {
            gyros.damping_n_m_s_per_rad = damping;
        }
        config.gyros = Some(gyros);
    }
    config
}

fn condense(point: &Scenario, summaries: &[ScenarioSummary]) -> Result<SweepRow, CliError> {
    let spread = |values: Vec<f64>| {
        Spread::of(&values).ok_or_else(|| {
            CliError::Run(format!(
                "point `{}`: a run gave a non-finite figure",
                point.name
            ))
        })
    };
    let collect = |field: fn(&ScenarioSummary) -> f64| summaries.iter().map(field).collect();
    let mean = |field: fn(&ScenarioSummary) -> f64| -> Result<f64, CliError> {
        Ok(spread(collect(field))?.mean)
    };
    let by_std = spread(collect(|s| s.reduction_std))?;
    let by_max = spread(collect(|s| s.reduction_max))?;
    let first = summaries
        .first()
        .ok_or_else(|| CliError::Run(format!("point `{}` has no runs", point.name)))?;
    Ok(SweepRow {
        name: point.name.clone(),
        sea_state: first.sea.wmo_code.unwrap_or(0),
        condition: first.sea.condition.unwrap_or("open_ocean"),
        steepness_limited: first.sea.steepness_limited,
        significant_height_m: first.sea.significant_height_m,
        peak_period_s: first.sea.peak_period_s,
        rotor_rpm: first.rotor_rpm,
        damping_n_m_s_per_rad: first.damping_n_m_s_per_rad,
        seeds: summaries.len() as u64,
        roll_std_deg_off: mean(|s| s.roll_std_deg_off)?,
        roll_std_deg_on: mean(|s| s.roll_std_deg_on)?,
        roll_max_deg_off: mean(|s| s.roll_max_deg_off)?,
        roll_max_deg_on: mean(|s| s.roll_max_deg_on)?,
        reduction_std: by_std.mean,
        reduction_std_lower_95: by_std.lower_95,
        reduction_std_upper_95: by_std.upper_95,
        reduction_max: by_max.mean,
        reduction_max_lower_95: by_max.lower_95,
        reduction_max_upper_95: by_max.upper_95,
        reduction_significant: mean(|s| s.reduction_significant)?,
        max_precession_deg: summaries
            .iter()
            .fold(0.0, |m, s| s.max_precession_deg.max(m)),
        time_on_stops_s: mean(|s| s.time_on_stops_s)?,
        max_yaw_torque_sum_n_m: summaries
            .iter()
            .fold(0.0, |m, s| s.max_yaw_torque_sum_n_m.max(m)),
        capsized: summaries.iter().any(|s| s.capsized),
        roll_beyond_gz_data: summaries
            .iter()
            .any(|s| s.roll_beyond_gz_data_off || s.roll_beyond_gz_data_on),
        gz_data_max_deg: first.gz_data_max_deg,
    })
}

/// Runs the command.
///
/// # Errors
/// [`CliError::Input`] for a bad file or option, [`CliError::Run`] for a
/// failed run.
pub fn run(args: &SweepArgs) -> Result<CommandOutput, CliError> {
    let source = ConfigSource::load_or_built_in(args.config.as_deref())?;
    check_list("--rpm", &args.rpm, 0.0, false)?;
    check_list("--damping", &args.damping, 0.0, true)?;
    if args.seeds == 0 || args.seeds > MAX_SEEDS {
        return Err(FieldError::new(
            "--seeds",
            format!("must lie in 1..={MAX_SEEDS}, got {}", args.seeds),
        )
        .into());
    }
    if args.sea_states.is_empty() {
        return Err(FieldError::new("--sea-states", "needs at least one code").into());
    }
    let name = scenario_name(args.config.as_deref());
    let options = |values: &[f64]| -> Vec<Option<f64>> {
        if values.is_empty() {
            vec![None]
        } else {
            values.iter().copied().map(Some).collect()
        }
    };
    let mut points = Vec::new();
    for &code in &args.sea_states {
        for rpm in options(&args.rpm) {
            for damping in options(&args.damping) {
                let config = point_config(&source.config, code, args.fetch_limited, rpm, damping);
                let mut point_name = format!("{name}-ss{code}");
                if let Some(rpm) = rpm {
                    point_name.push_str(&format!("-{}rpm", short_number(rpm)));
                }
                if let Some(damping) = damping {
                    point_name.push_str(&format!("-C{}", short_number(damping)));
                }
                let scenario = Scenario::from_config(point_name, &config).map_err(|error| {
                    // A setting the options replaced is the options' fault.
                    match error.key.as_str() {
                        "sea.wmo_code" => {
                            CliError::from(FieldError::new("--sea-states", error.message))
                        }
                        "gyros.rotor_rpm" if rpm.is_some() => {
                            CliError::from(FieldError::new("--rpm", error.message))
                        }
                        "gyros.damping_n_m_s_per_rad" if damping.is_some() => {
                            CliError::from(FieldError::new("--damping", error.message))
                        }
                        _ => CliError::Input(source.error(error)),
                    }
                })?;
                points.push(scenario);
            }
        }
    }
    let first_seed = match points.first().map(|point| &point.sea) {
        Some(SeaSetup::Irregular(sea)) => sea.seed,
        _ => DEFAULT_SEED,
    };
    // The seeds are the file's and the ones after it: the last must exist.
    let last_seed = first_seed.checked_add(args.seeds - 1).ok_or_else(|| {
        CliError::from(FieldError::new(
            "--seeds",
            format!(
                "{} seeds from the first seed {first_seed} run past the largest seed, {}",
                args.seeds,
                u64::MAX
            ),
        ))
    })?;
    let runs = (points.len() as u64).saturating_mul(args.seeds);
    if runs > MAX_SWEEP_RUNS {
        return Err(FieldError::new(
            "--seeds",
            format!(
                "{} points × {} seeds = {runs} runs, more than the {MAX_SWEEP_RUNS} a sweep may take",
                points.len(),
                args.seeds
            ),
        )
        .into());
    }
    if args.report.csv.is_some() {
        // Every run's CSV is held until all have succeeded (files are
        // written whole or not at all): bound what that holds.
        let bytes: f64 = points
            .iter()
            .map(|point| {
                let interval = point.output_interval.unwrap_or(match point.method {
                    gyrostab_sim::Method::Rk4 { step } => step,
                    gyrostab_sim::Method::DormandPrince { .. } => gyrostab_sim::DEFAULT_STEP,
                });
                let samples = point.duration / interval + 1.0;
                let columns = 8.0 + 6.0 * point.gyros.units.len() as f64;
                2.0 * samples * columns * CSV_BYTES_PER_VALUE * args.seeds as f64
            })
            .sum();
        if bytes > MAX_SWEEP_CSV_BYTES {
            return Err(FieldError::new(
                "--csv",
                format!(
                    "the sweep's time series would be about {:.0} MiB of CSV, more than the {:.0} MiB it may hold (fewer seeds or points, or a longer output interval)",
                    bytes / (1024.0 * 1024.0),
                    MAX_SWEEP_CSV_BYTES / (1024.0 * 1024.0)
                ),
            )
            .into());
        }
    }
    let mut jobs = Vec::new();
    for (index, point) in points.iter().enumerate() {
        for seed in first_seed..=last_seed {
            let mut scenario = with_seed(point.clone(), seed)?;
            if args.seeds > 1 {
                scenario.name = format!("{}-seed{seed}", point.name);
            }
            jobs.push((index, scenario));
        }
    }
    let bar = progress::bar(jobs.len() as u64, "sweep");
    let at_point = |error: CliError, scenario: &Scenario| match error {
        // Say which point of the sweep a setting failed at.
        CliError::Input(mut input) => {
            input.message = format!("{} (at point `{}`)", input.message, scenario.name);
            CliError::Input(input)
        }
        other => other,
    };
    // The runs share a model structure (one vessel and gyro layout, other
    // seeds, speeds, dampings and seas): four to an ensemble of lanes, each
    // run's result the one it has alone, to round-off. A batch at a time, so
    // that only a batch's records and series are held.
    let mut results: Vec<Result<(usize, ScenarioSummary, OutputFiles), CliError>> =
        Vec::with_capacity(jobs.len());
    for batch in jobs.chunks(SWEEP_BATCH) {
        let simulations = batch
            .par_iter()
            .map(|(_, scenario)| {
                build(scenario, &source).map_err(|error| at_point(error, scenario))
            })
            .collect::<Result<Vec<_>, CliError>>()?;
        let comparisons = Ensemble::new().compare(&simulations);
        drop(simulations);
        results.par_extend(batch.par_iter().zip(comparisons).map(
            |((index, scenario), comparison)| {
                let comparison = comparison.map_err(|error| {
                    CliError::run(format!("scenario `{}` failed", scenario.name), error)
                })?;
                let mut files = OutputFiles::new();
                if let Some(directory) = &args.report.csv {
                    add_series_csv(&mut files, directory, &scenario.name, &comparison)?;
                }
                bar.inc(1);
                Ok((*index, ScenarioSummary::new(scenario, &comparison), files))
            },
        ));
    }
    bar.finish_and_clear();
    let mut per_point: Vec<Vec<ScenarioSummary>> = vec![Vec::new(); points.len()];
    let mut files = OutputFiles::new();
    for result in results {
        let (index, summary, run_files) = result?;
        per_point[index].push(summary);
        files.extend(run_files);
    }
    let rows = points
        .iter()
        .zip(&per_point)
        .map(|(point, summaries)| condense(point, summaries))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(directory) = &args.out {
        let figure = sweep_figure(
            &format!(
                "{name}: roll reduction over sea states ({}, {} seed{})",
                if args.fetch_limited {
                    "fetch-limited short seas"
                } else {
                    "open ocean"
                },
                args.seeds,
                if args.seeds == 1 { "" } else { "s" }
            ),
            reduction_lines(&rows),
        );
        add_figure(&mut files, directory, &format!("{name}-sweep"), &figure)?;
    }
    let base = Scenario::from_config(name.clone(), &source.config)
        .map_err(|error| CliError::Input(source.error(error)))?;
    let stdout = if args.report.json {
        json_text(&SweepDocument {
            command: "sweep",
            version: env!("CARGO_PKG_VERSION"),
            duration_s: base.duration,
            integrator: method_label(base.method),
            rows,
            files: file_list(&files),
        })?
    } else {
        let mut text = human_report(&base, args, &rows);
        text.push_str(&files_note(&files));
        text
    };
    Ok(CommandOutput { stdout, files })
}

/// One line per gyro setting: reduction by std against sea state.
fn reduction_lines(rows: &[SweepRow]) -> Vec<(String, Vec<(f64, f64)>)> {
    let mut lines: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for row in rows {
        let label = format!(
            "{} rpm, C {} N m s/rad",
            number(row.rotor_rpm, 0),
            number(row.damping_n_m_s_per_rad, 1)
        );
        let point = (f64::from(row.sea_state), row.reduction_std);
        match lines.iter_mut().find(|(existing, _)| *existing == label) {
            Some((_, points)) => points.push(point),
            None => lines.push((label, vec![point])),
        }
    }
    for (_, points) in &mut lines {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    lines
}

fn human_report(base: &Scenario, args: &SweepArgs, rows: &[SweepRow]) -> String {
    let mut text = format!(
        "sweep of {} over WMO sea states ({}), {} seed{} per point\n  gyros   {}{}\n  run     {} s, {}\n\n",
        base.name,
        if args.fetch_limited {
            "fetch-limited short seas"
        } else {
            "open ocean"
        },
        args.seeds,
        if args.seeds == 1 { "" } else { "s" },
        base.gyros.label(),
        match (args.rpm.is_empty(), args.damping.is_empty()) {
            (true, true) => "",
            (false, true) => " (rotor speed swept)",
            (true, false) => " (damping swept)",
            (false, false) => " (rotor speed and damping swept)",
        },
        base.duration,
        method_label(base.method),
    );
    let interval = args.seeds > 1;
    let mut table = Table::new([
        ("ss", Align::Right),
        ("Hs m", Align::Right),
        ("Tp s", Align::Right),
        ("rpm", Align::Right),
        ("C", Align::Right),
        ("std off°", Align::Right),
        ("std on°", Align::Right),
        ("red. std %", Align::Right),
        ("95 % interval", Align::Right),
        ("red. max %", Align::Right),
        ("red. 1/3 %", Align::Right),
        ("β max°", Align::Right),
        ("stops s", Align::Right),
        ("capsized", Align::Left),
    ]);
    for row in rows {
        table.push([
            format!(
                "{}{}",
                row.sea_state,
                if row.steepness_limited { "*" } else { "" }
            ),
            number(row.significant_height_m, 2),
            number(row.peak_period_s, 2),
            number(row.rotor_rpm, 0),
            number(row.damping_n_m_s_per_rad, 1),
            number(Some(row.roll_std_deg_off), 3),
            number(Some(row.roll_std_deg_on), 3),
            number(Some(row.reduction_std), 1),
            if interval {
                format!(
                    "{:.1} – {:.1}",
                    row.reduction_std_lower_95, row.reduction_std_upper_95
                )
            } else {
                "–".to_owned()
            },
            number(Some(row.reduction_max), 1),
            number(Some(row.reduction_significant), 1),
            number(Some(row.max_precession_deg), 1),
            number(Some(row.time_on_stops_s), 2),
            format!(
                "{}{}",
                if row.capsized { "yes" } else { "no" },
                if row.roll_beyond_gz_data { " †" } else { "" }
            ),
        ]);
    }
    text.push_str(&table.render());
    if let Some(row) = rows.iter().find(|row| row.roll_beyond_gz_data) {
        text.push_str(&crate::summary::beyond_data_note(row.gz_data_max_deg));
    }
    if rows.iter().any(|row| row.capsized) {
        text.push_str(
            "a capsized run's record ends at the capsize: the means over seeds with one compare \
             records of different lengths\n",
        );
    }
    if rows.iter().any(|row| row.steepness_limited) {
        text.push_str("* steepness-limited peak period (Hs/λp = 1/15)\n");
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn option_lists_are_checked() {
        assert!(check_list("--rpm", &[1000.0, 6000.0], 0.0, false).is_ok());
        assert_eq!(
            check_list("--rpm", &[1000.0, 0.0], 0.0, false)
                .unwrap_err()
                .key,
            "--rpm"
        );
        assert!(check_list("--damping", &[0.0], 0.0, true).is_ok());
        assert!(check_list("--damping", &[f64::NAN], 0.0, true).is_err());
    }

    #[test]
    fn a_point_keeps_the_files_synthesis_settings() {
        let base = Config {
            sea: Some(SeaConfig {
                kind: Some(SeaKind::Jonswap),
                gamma: Some(3.3),
                significant_height_m: Some(1.0),
                peak_period_s: Some(3.0),
                seed: Some(9),
                components: Some(100),
                ..SeaConfig::default()
            }),
            ..Config::default()
        };
        let point = point_config(&base, 4, true, Some(3000.0), None);
        let sea = point.sea.unwrap();
        assert_eq!(sea.kind, Some(SeaKind::Wmo));
        // γ stays: a JONSWAP file sweeps JONSWAP seas.
        assert_eq!(sea.gamma, Some(3.3));
        assert_eq!(
            (sea.wmo_code, sea.seed, sea.components),
            (Some(4), Some(9), Some(100))
        );
        assert_eq!(sea.significant_height_m, None);
        let gyros = point.gyros.unwrap();
        assert_eq!(gyros.preset, Some(GyroPreset::Jh750StandInPair));
        assert_eq!(gyros.rotor_rpm, Some(3000.0));
    }
}

#[cfg(test)]
mod point_name_tests {
    use super::short_number;

    #[test]
    fn point_names_write_numbers_short() {
        assert_eq!(short_number(62.0), "62");
        assert_eq!(short_number(4000.0), "4000");
        assert_eq!(short_number(0.5), "0.5");
        assert_eq!(short_number(1e-300), "1e-300");
        assert_eq!(short_number(1e300), "1e300");
    }
}
