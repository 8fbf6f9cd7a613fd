//! The subcommands. Each computes everything first — runs, tables, JSON,
//! file contents — and returns it; [`crate::run`] then writes the files
//! and prints, so a failed run leaves no output behind.

pub mod hydrodynamics;
pub mod hydrostatics;
pub mod operability;
pub mod optimize;
pub mod reproduce;
pub mod simulate;
pub mod size;
pub mod spectrum;
pub mod sweep;

use std::path::Path;

use gyrostab_sim::{Comparison, Simulation};
use serde::Serialize;

use crate::config::ConfigSource;
use crate::error::CliError;
use crate::figures::comparison_figure;
use crate::output::OutputFiles;
use crate::report::series_csv::series_csv;
use crate::scenario::Scenario;

/// What a command produced: the text for standard output and the files to
/// write.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct CommandOutput {
    /// Printed on standard output after the files are written.
    pub stdout: String,
    /// The files.
    pub files: OutputFiles,
}

/// Builds the simulation of `scenario`, its errors placed in `source`.
///
/// # Errors
/// [`CliError::Input`] naming the key at fault.
pub fn build(scenario: &Scenario, source: &ConfigSource) -> Result<Simulation, CliError> {
    scenario
        .simulation()
        .map_err(|error| CliError::Input(source.error(error)))
}

/// Builds and runs `scenario` gyros off and on.
///
/// # Errors
/// [`CliError::Input`] for a bad setting, [`CliError::Run`] if the
/// integration fails.
pub fn compare(scenario: &Scenario, source: &ConfigSource) -> Result<Comparison, CliError> {
    build(scenario, source)?
        .compare()
        .map_err(|error| CliError::run(format!("scenario `{}` failed", scenario.name), error))
}

/// The end-stop angle of the scenario's first unit, degrees.
pub fn stops_deg(scenario: &Scenario) -> Option<f64> {
    scenario
        .gyros
        .units
        .first()
        .and_then(|unit| unit.end_stops())
        .map(|stops| stops.max_angle().to_degrees())
}

/// Adds `NAME.png` and `NAME.svg` of the comparison's figure to `files`.
///
/// # Errors
/// [`CliError::Run`] if drawing fails.
pub fn add_plots(
    files: &mut OutputFiles,
    directory: &Path,
    scenario: &Scenario,
    title: &str,
    comparison: &Comparison,
) -> Result<(), CliError> {
    let figure = comparison_figure(title, comparison, stops_deg(scenario));
    add_figure(files, directory, &scenario.name, &figure)
}

/// Adds `NAME.png` and `NAME.svg` of `figure` (any kind of figure: panels,
/// polar, heat map) to `files`.
///
/// # Errors
/// [`CliError::Run`] if drawing fails.
pub fn add_figure(
    files: &mut OutputFiles,
    directory: &Path,
    name: &str,
    figure: &impl crate::plot::Render,
) -> Result<(), CliError> {
    let failed = |error: String| CliError::run(format!("cannot draw the plot of `{name}`"), error);
    files.add(
        directory.join(format!("{name}.png")),
        figure.to_png().map_err(failed)?,
    );
    files.add(
        directory.join(format!("{name}.svg")),
        figure.to_svg().map_err(failed)?.into_bytes(),
    );
    Ok(())
}

/// Adds `NAME_off.csv` and `NAME_on.csv` (the two runs' time series) to
/// `files`.
///
/// # Errors
/// [`CliError::Run`] if the CSV cannot be made.
pub fn add_series_csv(
    files: &mut OutputFiles,
    directory: &Path,
    name: &str,
    comparison: &Comparison,
) -> Result<(), CliError> {
    for (suffix, run) in [("off", &comparison.off), ("on", &comparison.on)] {
        let bytes = series_csv(&run.series).map_err(|error| {
            CliError::run(format!("cannot write the series of `{name}`"), error)
        })?;
        files.add(directory.join(format!("{name}_{suffix}.csv")), bytes);
    }
    Ok(())
}

/// `value` as pretty JSON text with a final newline.
///
/// # Errors
/// [`CliError::Run`] if serialisation fails.
pub fn json_text(value: &impl Serialize) -> Result<String, CliError> {
    let mut text = serde_json::to_string_pretty(value)
        .map_err(|error| CliError::run("cannot write the JSON document", error))?;
    text.push('\n');
    Ok(text)
}

/// The file list of a JSON document: the paths as strings.
pub fn file_list(files: &OutputFiles) -> Vec<String> {
    files
        .paths()
        .iter()
        .map(|path| path.display().to_string())
        .collect()
}

/// A human line listing the written files' folders, or nothing.
pub fn files_note(files: &OutputFiles) -> String {
    if files.is_empty() {
        return String::new();
    }
    let mut folders: Vec<String> = Vec::new();
    for path in files.paths() {
        let folder = path
            .parent()
            .map_or_else(|| ".".to_owned(), |p| p.display().to_string());
        if !folders.contains(&folder) {
            folders.push(folder);
        }
    }
    format!(
        "\nwrote {} file{} into {}\n",
        files.paths().len(),
        if files.paths().len() == 1 { "" } else { "s" },
        folders.join(", ")
    )
}
