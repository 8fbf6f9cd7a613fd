//! `gyrostab hydrodynamics`: a hydrodynamic database of roll — the added
//! inertia A44(ω) and radiation damping B44(ω) over frequency, the wave
//! excitation per heading, and the radiation-memory model fitted to it
//! (Perez & Fossen 2009, frequency-domain identification) — as tables, JSON,
//! CSV and plots, with the fitted model's retardation function beside the
//! one computed directly from B44(ω).

use std::f64::consts::{FRAC_PI_2, TAU};

use gyrostab::hydro::wamit::{self, WamitScaling};
use gyrostab::hydro::{
    HydroError, Hydrodynamics, ROLL, RadiationFitSettings, presets, retardation_from_damping,
};
use plotters::style::RGBColor;
use serde::Serialize;

use crate::cli::HydrodynamicsArgs;
use crate::commands::{CommandOutput, add_figure, file_list, files_note, json_text};
use crate::error::{CliError, FieldError, InputError};
use crate::output::OutputFiles;
use crate::plot::{Figure, Line, PALETTE, Panel};
use crate::report::table::{Align, Table, number};

/// Where the built-in database comes from, as the text and JSON say it.
pub const BUILT_IN_SOURCE: &str = "the built-in 7.5 m boat's database (Capytaine 3.0, \
    crates/gyrostab-hydro/data/jh750, radiating mode first)";
/// The retardation function is tabulated and plotted from 0 to this time, s.
const RETARDATION_END: f64 = 10.0;
/// Its time step, s.
const RETARDATION_STEP: f64 = 0.02;
/// Points of the fitted model's curves in the plot of A44 and B44.
const MODEL_CURVE_POINTS: usize = 400;
/// The beam-sea heading of the per-frequency table, rad (WAMIT's β: waves
/// travelling towards port).
const BEAM_SEAS: f64 = FRAC_PI_2;

/// The JSON document of `hydrodynamics`.
#[derive(Debug, Serialize)]
struct HydrodynamicsDocument {
    command: &'static str,
    version: &'static str,
    source: String,
    built_in: bool,
    scaling: Scaling,
    frequency_count: usize,
    frequency_min_rad_s: f64,
    frequency_max_rad_s: f64,
    headings_deg: Vec<f64>,
    added_inertia_zero_kg_m2: Option<f64>,
    added_inertia_infinite_kg_m2: Option<f64>,
    roll_stiffness_n_m_per_rad: Option<f64>,
    frequencies: Vec<FrequencyRow>,
    fit: Option<FitBlock>,
    constant_coefficients: Option<ConstantCoefficients>,
    excitation: Option<Excitation>,
    retardation: Vec<RetardationRow>,
    files: Vec<String>,
}

/// How the files were made dimensional.
#[derive(Debug, Serialize)]
struct Scaling {
    ulen_m: f64,
    density_kg_m3: f64,
    gravity_m_s2: f64,
    radiating_mode_first: bool,
}

/// One database frequency: the database's roll coefficients, the fitted
/// model's, and the beam-sea excitation (`null` without one).
#[derive(Debug, Serialize)]
struct FrequencyRow {
    omega_rad_s: f64,
    period_s: f64,
    added_inertia_kg_m2: f64,
    damping_n_m_s_per_rad: f64,
    model_added_inertia_kg_m2: f64,
    model_damping_n_m_s_per_rad: f64,
    beam_excitation_n_m_per_m: Option<f64>,
    beam_excitation_phase_deg: Option<f64>,
}

/// The radiation-memory fit.
#[derive(Debug, Serialize)]
struct FitBlock {
    order: usize,
    added_inertia_infinite_kg_m2: f64,
    infinite_added_inertia_estimated: bool,
    band_rad_s: [f64; 2],
    error: f64,
    added_inertia_error: f64,
    damping_error: f64,
    tolerance: f64,
    within_tolerance: bool,
    passive: bool,
    errors_by_order: Vec<OrderError>,
    blocks: Vec<MemoryBlock>,
}

/// The fit error of one order tried.
#[derive(Debug, Serialize)]
struct OrderError {
    order: usize,
    error: f64,
}

/// One second-order block (c₁ s + c₀)/(s² + q₁ s + q₀) of K̂(s).
#[derive(Debug, Serialize)]
struct MemoryBlock {
    q0_per_s2: f64,
    q1_per_s: f64,
    c0_n_m_per_rad_s: f64,
    c1_n_m_per_rad: f64,
}

/// Coefficients that do not depend on frequency: no memory is fitted.
#[derive(Debug, Serialize)]
struct ConstantCoefficients {
    added_inertia_kg_m2: f64,
    damping_n_m_s_per_rad: f64,
}

/// The roll excitation per heading, at the excitation's own frequencies.
#[derive(Debug, Serialize)]
struct Excitation {
    frequencies_rad_s: Vec<f64>,
    headings: Vec<HeadingRow>,
}

/// The roll moment per metre of wave amplitude at one heading.
#[derive(Debug, Serialize)]
struct HeadingRow {
    heading_deg: f64,
    magnitude_n_m_per_m: Vec<f64>,
    phase_deg: Vec<f64>,
}

/// The retardation function at one time.
#[derive(Debug, Serialize)]
struct RetardationRow {
    t_s: f64,
    from_damping_n_m_per_rad: f64,
    model_n_m_per_rad: Option<f64>,
}

fn positive(key: &'static str, value: f64) -> Result<f64, CliError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(FieldError::new(key, format!("must be a positive number, got {value}")).into())
    }
}

/// A database that cannot be read or fitted, as bad input of
/// `--database`: the reader's message names the file and the line.
fn refused(error: HydroError) -> CliError {
    CliError::Input(InputError::option(FieldError::new(
        "--database",
        error.to_string(),
    )))
}

/// Runs the command.
///
/// # Errors
/// [`CliError::Input`] for a bad option or a database file that is
/// missing, malformed or cannot be fitted (naming the file and line),
/// [`CliError::Run`] if a plot cannot be drawn.
pub fn run(args: &HydrodynamicsArgs) -> Result<CommandOutput, CliError> {
    let max_order = args.max_order;
    if !(2..=gyrostab::hydro::MAX_MEMORY_STATES).contains(&max_order) || max_order % 2 != 0 {
        return Err(FieldError::new(
            "--max-order",
            format!(
                "must be an even order from 2 to {}, got {max_order}",
                gyrostab::hydro::MAX_MEMORY_STATES
            ),
        )
        .into());
    }
    let tolerance = positive("--tolerance", args.tolerance)?;
    let settings = RadiationFitSettings {
        max_order,
        tolerance,
        ..RadiationFitSettings::default()
    };
    let (source, scaling, hydrodynamics) = match &args.database {
        Some(base) => {
            let scaling = WamitScaling {
                length: positive("--ulen", args.ulen)?,
                density: positive("--density", args.density)?,
                gravity: positive("--gravity", args.gravity)?,
                radiating_mode_first: args.radiating_mode_first,
            };
            let database = wamit::read_database(base, scaling).map_err(refused)?;
            let hydrodynamics = Hydrodynamics::new(database, settings).map_err(refused)?;
            // The files read: the reader takes `.3` and `.hst` if they exist.
            let read: Vec<&str> = [".1", ".3", ".hst"]
                .into_iter()
                .filter(|extension| {
                    let mut name = base.as_os_str().to_owned();
                    name.push(extension);
                    std::path::Path::new(&name).exists()
                })
                .collect();
            (
                format!("{} ({})", base.display(), read.join(", ")),
                scaling,
                hydrodynamics,
            )
        }
        None => {
            let preset = presets::jh750_hydrodynamics();
            let hydrodynamics = if settings == RadiationFitSettings::default() {
                preset
            } else {
                Hydrodynamics::new(preset.database().clone(), settings).map_err(refused)?
            };
            // As the preset reads its files: Capytaine's exporter, ULEN 1 m.
            let scaling = WamitScaling {
                radiating_mode_first: true,
                density: hydrodynamics.database().density,
                gravity: hydrodynamics.database().gravity,
                ..WamitScaling::default()
            };
            (BUILT_IN_SOURCE.to_owned(), scaling, hydrodynamics)
        }
    };
    // Free to sway: the sway eliminated, the memory fitted afresh to the
    // effective roll coefficients.
    let (source, hydrodynamics) = match args.free_to_sway {
        None => (source, hydrodynamics),
        Some(mass) => {
            let mass = positive("--free-to-sway", mass)?;
            let sway_refused = |error: HydroError| {
                CliError::Input(InputError::option(FieldError::new(
                    "--free-to-sway",
                    error.to_string(),
                )))
            };
            let free = hydrodynamics
                .database()
                .free_to_sway(mass)
                .map_err(sway_refused)?;
            let hydrodynamics = Hydrodynamics::new(free, settings).map_err(sway_refused)?;
            (
                format!("{source}, free to sway at {mass} kg (sway eliminated)"),
                hydrodynamics,
            )
        }
    };
    let document = document(args, source, scaling, &hydrodynamics);

    let mut files = OutputFiles::new();
    if !args.no_plots {
        add_figure(
            &mut files,
            &args.out,
            "added_inertia_damping",
            &coefficients_figure(&document, &hydrodynamics),
        )?;
        if let Some(figure) = excitation_figure(&document) {
            add_figure(&mut files, &args.out, "excitation", &figure)?;
        }
        add_figure(
            &mut files,
            &args.out,
            "retardation",
            &retardation_figure(&document),
        )?;
    }
    if let Some(directory) = &args.report.csv {
        files.add(
            directory.join("frequencies.csv"),
            frequencies_csv(&document)?,
        );
        if let Some(excitation) = &document.excitation {
            files.add(
                directory.join("excitation.csv"),
                excitation_csv(excitation)?,
            );
        }
        files.add(
            directory.join("retardation.csv"),
            retardation_csv(&document)?,
        );
    }
    let stdout = if args.report.json {
        json_text(&HydrodynamicsDocument {
            files: file_list(&files),
            ..document
        })?
    } else {
        let mut text = human_report(&document);
        text.push_str(&files_note(&files));
        text
    };
    Ok(CommandOutput { stdout, files })
}

/// The fitted model's A44(ω), kg m²: A44(∞) plus Im K̂(jω)/ω, or the
/// constant added inertia without a memory.
fn model_added_inertia(hydrodynamics: &Hydrodynamics, omega: f64) -> f64 {
    match hydrodynamics.fit() {
        Some(fit) => fit.added_inertia_infinite + fit.memory.added_inertia_above_infinite(omega),
        None => hydrodynamics.added_inertia_infinite(),
    }
}

/// The fitted model's B44(ω) = Re K̂(jω), N m s/rad, or the constant
/// damping without a memory.
fn model_damping(hydrodynamics: &Hydrodynamics, omega: f64) -> f64 {
    match hydrodynamics.fit() {
        Some(fit) => fit.memory.damping(omega),
        None => hydrodynamics.constant_damping(),
    }
}

fn document(
    args: &HydrodynamicsArgs,
    source: String,
    scaling: WamitScaling,
    hydrodynamics: &Hydrodynamics,
) -> HydrodynamicsDocument {
    let database = hydrodynamics.database();
    let radiation = &database.radiation;
    let (low, high) = radiation.band();
    let frequencies = radiation
        .frequencies()
        .iter()
        .zip(radiation.added_mass().iter().zip(radiation.damping()))
        .map(|(&omega, (added, damping))| {
            // Beam seas may lie outside a database's headings, or it may
            // have no excitation: then `null`.
            let beam = hydrodynamics.roll_excitation(omega, BEAM_SEAS).ok();
            FrequencyRow {
                omega_rad_s: omega,
                period_s: TAU / omega,
                added_inertia_kg_m2: added[(ROLL, ROLL)],
                damping_n_m_s_per_rad: damping[(ROLL, ROLL)],
                model_added_inertia_kg_m2: model_added_inertia(hydrodynamics, omega),
                model_damping_n_m_s_per_rad: model_damping(hydrodynamics, omega),
                beam_excitation_n_m_per_m: beam.map(|x| x.norm()),
                beam_excitation_phase_deg: beam.map(|x| x.arg().to_degrees()),
            }
        })
        .collect();
    let fit = hydrodynamics.fit().map(|fit| FitBlock {
        order: fit.order,
        added_inertia_infinite_kg_m2: fit.added_inertia_infinite,
        infinite_added_inertia_estimated: fit.infinite_added_inertia_estimated,
        band_rad_s: [fit.band.0, fit.band.1],
        error: fit.error,
        added_inertia_error: fit.added_inertia_error,
        damping_error: fit.damping_error,
        tolerance: args.tolerance,
        within_tolerance: fit.error <= args.tolerance,
        passive: fit.passive,
        errors_by_order: fit
            .errors_by_order
            .iter()
            .map(|&(order, error)| OrderError { order, error })
            .collect(),
        blocks: fit
            .memory
            .blocks()
            .iter()
            .map(|&[q0, q1, c0, c1]| MemoryBlock {
                q0_per_s2: q0,
                q1_per_s: q1,
                c0_n_m_per_rad_s: c0,
                c1_n_m_per_rad: c1,
            })
            .collect(),
    });
    let constant_coefficients = hydrodynamics.fit().is_none().then(|| ConstantCoefficients {
        added_inertia_kg_m2: hydrodynamics.added_inertia_infinite(),
        damping_n_m_s_per_rad: hydrodynamics.constant_damping(),
    });
    let excitation = hydrodynamics.excitation().map(|excitation| {
        let count = excitation.frequencies().len();
        Excitation {
            frequencies_rad_s: excitation.frequencies().to_vec(),
            headings: excitation
                .headings()
                .iter()
                .enumerate()
                .map(|(index, heading)| {
                    let values: Vec<_> = (0..count)
                        .map(|k| excitation.value(index, k)[ROLL])
                        .collect();
                    HeadingRow {
                        heading_deg: heading.to_degrees(),
                        magnitude_n_m_per_m: values.iter().map(|x| x.norm()).collect(),
                        phase_deg: values.iter().map(|x| x.arg().to_degrees()).collect(),
                    }
                })
                .collect(),
        }
    });
    let memory = hydrodynamics.memory();
    let steps = (RETARDATION_END / RETARDATION_STEP).round() as usize;
    let retardation = (0..=steps)
        .map(|k| {
            let t = RETARDATION_STEP * k as f64;
            RetardationRow {
                t_s: t,
                from_damping_n_m_per_rad: retardation_from_damping(radiation, t, true),
                model_n_m_per_rad: memory.map(|memory| memory.impulse_response(t)),
            }
        })
        .collect();
    HydrodynamicsDocument {
        command: "hydrodynamics",
        version: env!("CARGO_PKG_VERSION"),
        source,
        built_in: args.database.is_none(),
        scaling: Scaling {
            ulen_m: scaling.length,
            density_kg_m3: scaling.density,
            gravity_m_s2: scaling.gravity,
            radiating_mode_first: scaling.radiating_mode_first,
        },
        frequency_count: radiation.frequencies().len(),
        frequency_min_rad_s: low,
        frequency_max_rad_s: high,
        headings_deg: hydrodynamics
            .excitation()
            .map(|excitation| {
                excitation
                    .headings()
                    .iter()
                    .map(|heading| heading.to_degrees())
                    .collect()
            })
            .unwrap_or_default(),
        added_inertia_zero_kg_m2: radiation.added_mass_zero().map(|a| a[(ROLL, ROLL)]),
        added_inertia_infinite_kg_m2: radiation.added_mass_infinite().map(|a| a[(ROLL, ROLL)]),
        roll_stiffness_n_m_per_rad: database.roll_stiffness,
        frequencies,
        fit,
        constant_coefficients,
        excitation,
        retardation,
        files: Vec::new(),
    }
}

fn percent(fraction: f64) -> String {
    format!("{:.2} %", 100.0 * fraction)
}

fn human_report(document: &HydrodynamicsDocument) -> String {
    let mut text = format!(
        "hydrodynamic database: {}{}\n",
        document.source,
        if document.built_in {
            "; give `--database BASE` for another"
        } else {
            ""
        }
    );
    let (first, last) = (document.frequency_min_rad_s, document.frequency_max_rad_s);
    text.push_str(&format!(
        "  {} frequencies {:.3}–{:.3} rad/s (periods {:.2}–{:.2} s)\n",
        document.frequency_count,
        first,
        last,
        TAU / last,
        TAU / first
    ));
    if document.headings_deg.is_empty() {
        text.push_str("  no excitation (no .3 file)\n");
    } else {
        let headings: Vec<String> = document
            .headings_deg
            .iter()
            .map(|h| format!("{h:.0}"))
            .collect();
        text.push_str(&format!(
            "  {} headings {}° (WAMIT's β, the waves' direction of travel from the bow: 0 following, 90 beam, 180 head)\n",
            document.headings_deg.len(),
            headings.join(", ")
        ));
    }
    let value = |value: Option<f64>, decimals: usize, unit: &str| {
        value.map_or_else(
            || "not given".to_owned(),
            |v| format!("{v:.decimals$} {unit}"),
        )
    };
    text.push_str(&format!(
        "  A44(0) {}, A44(∞) {}, C44 {} (hydrostatic, the .hst's)\n",
        value(document.added_inertia_zero_kg_m2, 1, "kg m²"),
        value(document.added_inertia_infinite_kg_m2, 1, "kg m²"),
        value(document.roll_stiffness_n_m_per_rad, 0, "N m/rad"),
    ));
    let scaling = &document.scaling;
    text.push_str(&format!(
        "  ULEN {} m, water {} kg/m³, g {} m/s²{}\n\n",
        scaling.ulen_m,
        scaling.density_kg_m3,
        scaling.gravity_m_s2,
        if scaling.radiating_mode_first {
            ", .1 with the radiating mode first"
        } else {
            ""
        }
    ));

    text.push_str(
        "roll per frequency: the database and the fitted model; the excitation at beam seas (β = 90°), per metre of wave amplitude, phase in WAMIT's e^{iωt} convention\n",
    );
    let mut rows = Table::new([
        ("ω rad/s", Align::Right),
        ("T s", Align::Right),
        ("A44 kg m²", Align::Right),
        ("B44 N m s/rad", Align::Right),
        ("model A44", Align::Right),
        ("model B44", Align::Right),
        ("|X44| 90° N m/m", Align::Right),
        ("phase 90° deg", Align::Right),
    ]);
    for row in &document.frequencies {
        rows.push([
            number(Some(row.omega_rad_s), 3),
            number(Some(row.period_s), 2),
            number(Some(row.added_inertia_kg_m2), 1),
            number(Some(row.damping_n_m_s_per_rad), 1),
            number(Some(row.model_added_inertia_kg_m2), 1),
            number(Some(row.model_damping_n_m_s_per_rad), 1),
            number(row.beam_excitation_n_m_per_m, 1),
            number(row.beam_excitation_phase_deg, 1),
        ]);
    }
    text.push_str(&rows.render());

    text.push('\n');
    match (&document.fit, &document.constant_coefficients) {
        (Some(fit), _) => {
            text.push_str(&format!(
                "radiation memory: K̂(s) fitted in the frequency domain (Perez & Fossen 2009) over {:.3}–{:.3} rad/s, A44(∞) {:.1} kg m²{}\n",
                fit.band_rad_s[0],
                fit.band_rad_s[1],
                fit.added_inertia_infinite_kg_m2,
                if fit.infinite_added_inertia_estimated {
                    " (ESTIMATED: the highest frequency's A44, the database has no PER = 0 row)"
                } else {
                    ""
                }
            ));
            text.push_str(&format!(
                "  order {} ({} blocks; {}), fit error {} (A44 {}, B44 {} of its largest), {}, {}\n",
                fit.order,
                fit.blocks.len(),
                // The fit's choice, as the library makes it.
                match (fit.within_tolerance, fit.passive) {
                    (true, true) => "the lowest passive order within the tolerance",
                    (true, false) => "the lowest order within the tolerance, none passive",
                    (false, _) => "the smallest error of the orders tried",
                },
                percent(fit.error),
                percent(fit.added_inertia_error),
                percent(fit.damping_error),
                if fit.within_tolerance {
                    format!("within the {} tolerance", percent(fit.tolerance))
                } else {
                    format!(
                        "ABOVE THE {} TOLERANCE (the best order tried)",
                        percent(fit.tolerance)
                    )
                },
                if fit.passive {
                    "passive"
                } else {
                    "NOT PASSIVE (Re K̂(jω) < 0 somewhere: the model can create energy)"
                }
            ));
            let orders: Vec<String> = fit
                .errors_by_order
                .iter()
                .map(|entry| format!("{}: {}", entry.order, percent(entry.error)))
                .collect();
            text.push_str(&format!("  error by order tried: {}\n", orders.join(", ")));
        }
        (None, Some(constant)) => text.push_str(&format!(
            "radiation memory: none needed, the coefficients do not depend on frequency (A44 {:.1} kg m², B44 {:.1} N m s/rad)\n",
            constant.added_inertia_kg_m2, constant.damping_n_m_s_per_rad
        )),
        (None, None) => {}
    }

    if let Some(excitation) = &document.excitation {
        text.push_str("\n|X44| roll moment per metre of wave amplitude, N m/m, per heading β\n");
        let mut columns = vec![("ω rad/s".to_owned(), Align::Right)];
        columns.extend(
            excitation
                .headings
                .iter()
                .map(|heading| (format!("{:.0}°", heading.heading_deg), Align::Right)),
        );
        let mut table = Table::new(columns);
        for (index, omega) in excitation.frequencies_rad_s.iter().enumerate() {
            let mut cells = vec![number(Some(*omega), 3)];
            cells.extend(
                excitation
                    .headings
                    .iter()
                    .map(|heading| number(Some(heading.magnitude_n_m_per_m[index]), 1)),
            );
            table.push(cells);
        }
        text.push_str(&table.render());
    }
    text
}

/// A44(ω) and B44(ω): the database's points and the fitted model's curves.
fn coefficients_figure(document: &HydrodynamicsDocument, hydrodynamics: &Hydrodynamics) -> Figure {
    let (first, last) = (document.frequency_min_rad_s, document.frequency_max_rad_s);
    let grid: Vec<f64> = (0..MODEL_CURVE_POINTS)
        .map(|k| first + (last - first) * k as f64 / (MODEL_CURVE_POINTS - 1) as f64)
        .collect();
    let database = |value: fn(&FrequencyRow) -> f64| -> Vec<(f64, f64)> {
        document
            .frequencies
            .iter()
            .map(|row| (row.omega_rad_s, value(row)))
            .collect()
    };
    let model = |value: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
        grid.iter().map(|&omega| (omega, value(omega))).collect()
    };
    let label = match &document.fit {
        Some(fit) => format!(
            "fitted model, order {}{}",
            fit.order,
            if fit.passive { "" } else { " (NOT PASSIVE)" }
        ),
        None => "constant coefficients".to_owned(),
    };
    let infinite = document
        .fit
        .as_ref()
        .map(|fit| fit.added_inertia_infinite_kg_m2)
        .or(document.added_inertia_infinite_kg_m2);
    Figure {
        title: format!(
            "Roll added inertia and radiation damping: {}",
            short_source(document)
        ),
        x_label: "frequency ω [rad/s]".to_owned(),
        panels: vec![
            Panel {
                y_label: "A44 [kg m²]".to_owned(),
                lines: vec![
                    Line {
                        label: Some("database".to_owned()),
                        points: database(|row| row.added_inertia_kg_m2),
                        color: PALETTE[0],
                        markers: true,
                    },
                    Line {
                        label: Some(label.clone()),
                        points: model(&|omega| model_added_inertia(hydrodynamics, omega)),
                        color: PALETTE[1],
                        markers: false,
                    },
                ],
                // A44(∞), dashed.
                guides: infinite.into_iter().collect(),
                y_range: None,
            },
            Panel {
                y_label: "B44 [N m s/rad]".to_owned(),
                lines: vec![
                    Line {
                        label: Some("database".to_owned()),
                        points: database(|row| row.damping_n_m_s_per_rad),
                        color: PALETTE[0],
                        markers: true,
                    },
                    Line {
                        label: Some(label),
                        points: model(&|omega| model_damping(hydrodynamics, omega)),
                        color: PALETTE[1],
                        markers: false,
                    },
                ],
                guides: vec![0.0],
                y_range: None,
            },
        ],
        width: 1000,
        panel_height: 360,
    }
}

/// |X44(ω)| for every heading; none without excitation.
fn excitation_figure(document: &HydrodynamicsDocument) -> Option<Figure> {
    let excitation = document.excitation.as_ref()?;
    let lines = excitation
        .headings
        .iter()
        .enumerate()
        .map(|(index, heading)| Line {
            label: Some(format!("β = {:.0}°", heading.heading_deg)),
            points: excitation
                .frequencies_rad_s
                .iter()
                .copied()
                .zip(heading.magnitude_n_m_per_m.iter().copied())
                .collect(),
            color: heading_color(index),
            markers: false,
        })
        .collect();
    Some(Figure {
        title: format!(
            "Roll excitation per metre of wave amplitude (β: 0° following, 90° beam, 180° head): {}",
            short_source(document)
        ),
        x_label: "frequency ω [rad/s]".to_owned(),
        panels: vec![Panel {
            y_label: "|X44| [N m/m]".to_owned(),
            lines,
            guides: vec![0.0],
            y_range: None,
        }],
        width: 1000,
        panel_height: 440,
    })
}

/// K(t) from B44(ω) with its high-frequency tail beside the fitted model's
/// impulse response, and their difference.
fn retardation_figure(document: &HydrodynamicsDocument) -> Figure {
    let direct: Vec<(f64, f64)> = document
        .retardation
        .iter()
        .map(|row| (row.t_s, row.from_damping_n_m_per_rad))
        .collect();
    let mut panels = vec![Panel {
        y_label: "K(t) [N m/rad]".to_owned(),
        lines: vec![Line {
            // The plots' font has no integral sign.
            label: Some("K(t) from B44(ω): (2/π) × its cosine transform, with the tail".to_owned()),
            points: direct,
            color: PALETTE[0],
            markers: false,
        }],
        guides: vec![0.0],
        y_range: None,
    }];
    let model: Vec<(f64, f64)> = document
        .retardation
        .iter()
        .filter_map(|row| row.model_n_m_per_rad.map(|k| (row.t_s, k)))
        .collect();
    if !model.is_empty() {
        let difference = document
            .retardation
            .iter()
            .filter_map(|row| {
                row.model_n_m_per_rad
                    .map(|k| (row.t_s, k - row.from_damping_n_m_per_rad))
            })
            .collect();
        panels[0].lines.push(Line {
            label: Some("fitted model's impulse response".to_owned()),
            points: model,
            color: PALETTE[1],
            markers: false,
        });
        panels.push(Panel {
            y_label: "model − direct [N m/rad]".to_owned(),
            lines: vec![Line {
                label: None,
                points: difference,
                color: PALETTE[2],
                markers: false,
            }],
            guides: vec![0.0],
            y_range: None,
        });
    }
    Figure {
        title: format!("Roll retardation function: {}", short_source(document)),
        x_label: "time t [s]".to_owned(),
        panels,
        width: 1000,
        panel_height: 340,
    }
}

/// The source for a plot title.
fn short_source(document: &HydrodynamicsDocument) -> String {
    if document.built_in {
        "the built-in 7.5 m boat".to_owned()
    } else {
        document.source.clone()
    }
}

/// The colour of the `index`-th heading: the palette, then five more
/// distinct ones (a database has seven headings from following to head seas
/// every 30°), then again from the start.
fn heading_color(index: usize) -> RGBColor {
    const MORE: [RGBColor; 5] = [
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
    ];
    let colors: Vec<RGBColor> = PALETTE.iter().chain(&MORE).copied().collect();
    colors[index % colors.len()]
}

fn csv_bytes(
    context: &'static str,
    header: &[&str],
    rows: impl Iterator<Item = Vec<String>>,
) -> Result<Vec<u8>, CliError> {
    let failed = |error: csv::Error| CliError::run(context, error);
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(header).map_err(failed)?;
    for row in rows {
        writer.write_record(row).map_err(failed)?;
    }
    writer
        .into_inner()
        .map_err(|error| CliError::run(context, error))
}

fn optional(value: Option<f64>) -> String {
    value.map(|v| v.to_string()).unwrap_or_default()
}

fn frequencies_csv(document: &HydrodynamicsDocument) -> Result<Vec<u8>, CliError> {
    csv_bytes(
        "cannot write the per-frequency CSV",
        &[
            "omega_rad_s",
            "period_s",
            "added_inertia_kg_m2",
            "damping_n_m_s_per_rad",
            "model_added_inertia_kg_m2",
            "model_damping_n_m_s_per_rad",
            "beam_excitation_n_m_per_m",
            "beam_excitation_phase_deg",
        ],
        document.frequencies.iter().map(|row| {
            vec![
                row.omega_rad_s.to_string(),
                row.period_s.to_string(),
                row.added_inertia_kg_m2.to_string(),
                row.damping_n_m_s_per_rad.to_string(),
                row.model_added_inertia_kg_m2.to_string(),
                row.model_damping_n_m_s_per_rad.to_string(),
                optional(row.beam_excitation_n_m_per_m),
                optional(row.beam_excitation_phase_deg),
            ]
        }),
    )
}

fn excitation_csv(excitation: &Excitation) -> Result<Vec<u8>, CliError> {
    csv_bytes(
        "cannot write the excitation CSV",
        &[
            "heading_deg",
            "omega_rad_s",
            "period_s",
            "roll_moment_n_m_per_m",
            "phase_deg",
        ],
        excitation.headings.iter().flat_map(|heading| {
            excitation
                .frequencies_rad_s
                .iter()
                .enumerate()
                .map(move |(index, omega)| {
                    vec![
                        heading.heading_deg.to_string(),
                        omega.to_string(),
                        (TAU / omega).to_string(),
                        heading.magnitude_n_m_per_m[index].to_string(),
                        heading.phase_deg[index].to_string(),
                    ]
                })
        }),
    )
}

fn retardation_csv(document: &HydrodynamicsDocument) -> Result<Vec<u8>, CliError> {
    csv_bytes(
        "cannot write the retardation CSV",
        &["t_s", "from_damping_n_m_per_rad", "model_n_m_per_rad"],
        document.retardation.iter().map(|row| {
            vec![
                row.t_s.to_string(),
                row.from_damping_n_m_per_rad.to_string(),
                optional(row.model_n_m_per_rad),
            ]
        }),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{Cli, Command};
    use clap::Parser;
    use serde_json::Value;

    fn args(extra: &[&str]) -> HydrodynamicsArgs {
        let mut line = vec!["gyrostab", "hydrodynamics"];
        line.extend_from_slice(extra);
        match Cli::try_parse_from(line).unwrap().command {
            Command::Hydrodynamics(args) => args,
            _ => unreachable!("the hydrodynamics command"),
        }
    }

    fn json(extra: &[&str]) -> Value {
        let mut line = vec!["--json", "--no-plots"];
        line.extend_from_slice(extra);
        let output = run(&args(&line)).unwrap();
        serde_json::from_str(&output.stdout).unwrap()
    }

    fn refusal(extra: &[&str]) -> (String, String) {
        let mut line = vec!["--no-plots"];
        line.extend_from_slice(extra);
        match run(&args(&line)) {
            Err(CliError::Input(error)) => (error.field.unwrap_or_default(), error.message),
            other => panic!("expected bad input, got {other:?}"),
        }
    }

    /// Whether a number read from a file is `expected` (a mode or a
    /// heading written as an integer, a period as written).
    fn is(value: f64, expected: f64) -> bool {
        (value - expected).abs() < 1e-9 * expected.abs().max(1.0)
    }

    fn data_file(name: &str) -> String {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../gyrostab-hydro/data/jh750")
            .join(name);
        std::fs::read_to_string(path).unwrap()
    }

    /// The numbers of the built-in `.1` file's rows of `period` (−1, 0 or a
    /// wave period, s) and roll–roll (4 4).
    fn roll_row(text: &str, period: f64) -> Vec<f64> {
        text.lines()
            .map(|line| {
                line.split_whitespace()
                    .map(|field| field.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
            .find(|numbers| {
                (numbers[0] - period).abs() < 1e-6 * period.abs().max(1.0)
                    && is(numbers[1], 4.0)
                    && is(numbers[2], 4.0)
            })
            .unwrap()
    }

    #[test]
    fn the_built_in_database_is_shown_with_its_files_numbers() {
        let output = run(&args(&["--no-plots"])).unwrap();
        let text = &output.stdout;
        let radiation = data_file("jh750.1");
        // A44(∞) = ρ Ā44(∞) L⁵ with ULEN 1 m and ρ = 1025 kg/m³.
        let infinite = 1025.0 * roll_row(&radiation, 0.0)[3];
        assert!((infinite - 747.2).abs() < 0.1, "{infinite}");
        assert!(
            text.contains(&format!("A44(∞) {infinite:.1} kg m²")),
            "{text}"
        );
        let zero = 1025.0 * roll_row(&radiation, -1.0)[3];
        assert!(text.contains(&format!("A44(0) {zero:.1} kg m²")), "{text}");
        assert!(text.contains("the built-in 7.5 m boat"), "{text}");
        let fit = presets::jh750_hydrodynamics().fit().unwrap().clone();
        assert!(
            text.contains(&format!("order {} ({} blocks;", fit.order, fit.order / 2)),
            "{text}"
        );
        assert!(text.contains("passive"));
        assert!(!text.contains("NOT PASSIVE"));
        assert!(text.contains(&format!("fit error {}", percent(fit.error))));
        // The per-heading table has a column per heading, 0 to 180°.
        for heading in ["0°", "30°", "90°", "150°", "180°"] {
            assert!(text.contains(heading), "{heading}");
        }
    }

    #[test]
    fn the_hull_free_to_sway_is_shown_with_its_effective_roll() {
        let held = json(&[]);
        let free = json(&["--free-to-sway", "3000"]);
        assert!(
            free["source"]
                .as_str()
                .unwrap()
                .contains("free to sway at 3000 kg"),
            "{}",
            free["source"]
        );
        let infinite =
            |document: &Value| document["added_inertia_infinite_kg_m2"].as_f64().unwrap();
        // The library's elimination, through the command.
        let expected = presets::jh750_hydrodynamics_free_to_sway().added_inertia_infinite();
        assert!((infinite(&free) - expected).abs() <= 1e-9 * expected);
        assert!(infinite(&free) < infinite(&held));
        for bad in [
            "--free-to-sway=0",
            "--free-to-sway=-3000",
            "--free-to-sway=nan",
        ] {
            let (field, message) = refusal(&[bad]);
            assert_eq!(field, "--free-to-sway", "{message}");
        }
    }

    #[test]
    fn the_json_holds_the_database_the_model_and_the_excitation() {
        let document = json(&[]);
        assert_eq!(document["command"], "hydrodynamics");
        assert_eq!(document["built_in"], Value::Bool(true));
        let rows = document["frequencies"].as_array().unwrap();
        assert_eq!(
            rows.len(),
            document["frequency_count"].as_u64().unwrap() as usize
        );
        // The first wave period of the `.1` file is its first row's ω:
        // ω = 2π/PER, A = ρ Ā, B = ρ ω B̄.
        let radiation = data_file("jh750.1");
        let first_period = radiation
            .lines()
            .map(|line| {
                line.split_whitespace()
                    .next()
                    .unwrap()
                    .parse::<f64>()
                    .unwrap()
            })
            .find(|&period| period > 0.0)
            .unwrap();
        let numbers = roll_row(&radiation, first_period);
        let omega = TAU / first_period;
        let row = rows
            .iter()
            .find(|row| (row["omega_rad_s"].as_f64().unwrap() - omega).abs() < 1e-9)
            .unwrap();
        let close = |value: &Value, expected: f64| {
            let value = value.as_f64().unwrap();
            assert!(
                (value - expected).abs() <= 1e-9 * expected.abs(),
                "{value} vs {expected}"
            );
        };
        close(&row["added_inertia_kg_m2"], 1025.0 * numbers[3]);
        close(&row["damping_n_m_s_per_rad"], 1025.0 * omega * numbers[4]);
        close(&row["period_s"], first_period);
        // The model's columns meet the fit errors it reports.
        let fit = &document["fit"];
        let added_error = fit["added_inertia_error"].as_f64().unwrap();
        let damping_error = fit["damping_error"].as_f64().unwrap();
        let largest_damping = rows
            .iter()
            .map(|row| row["damping_n_m_s_per_rad"].as_f64().unwrap())
            .fold(0.0, f64::max);
        for row in rows {
            let get = |key: &str| row[key].as_f64().unwrap();
            let a = get("added_inertia_kg_m2");
            let b = get("damping_n_m_s_per_rad");
            assert!(
                (get("model_added_inertia_kg_m2") - a).abs() <= (added_error + 1e-12) * a.abs()
            );
            assert!(
                (get("model_damping_n_m_s_per_rad") - b).abs()
                    <= (damping_error + 1e-12) * largest_damping
            );
        }
        let order = fit["order"].as_u64().unwrap() as usize;
        assert_eq!(fit["blocks"].as_array().unwrap().len(), order / 2);
        assert!(fit["blocks"][0]["q0_per_s2"].as_f64().unwrap() > 0.0);
        assert!(fit["errors_by_order"].as_array().unwrap().len() >= order / 2);
        assert!(document["constant_coefficients"].is_null());
        // Beam-sea excitation: the `.3` row at 90°, roll, first period, is
        // |X̄| ρ g L³.
        let excitation = data_file("jh750.3");
        let beam = excitation
            .lines()
            .map(|line| {
                line.split_whitespace()
                    .map(|field| field.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
            .find(|n| is(n[0], first_period) && is(n[1], 90.0) && is(n[2], 4.0))
            .unwrap();
        let gravity = gyrostab::hydro::STANDARD_GRAVITY;
        let magnitude = row["beam_excitation_n_m_per_m"].as_f64().unwrap();
        assert!(
            (magnitude - beam[3] * 1025.0 * gravity).abs() < 1e-4 * magnitude,
            "{magnitude} vs {}",
            beam[3] * 1025.0 * gravity
        );
        let phase = row["beam_excitation_phase_deg"].as_f64().unwrap();
        assert!((phase - beam[4]).abs() < 1e-2, "{phase} vs {}", beam[4]);
        let headings = document["excitation"]["headings"].as_array().unwrap();
        assert_eq!(
            headings.len(),
            document["headings_deg"].as_array().unwrap().len()
        );
        let retardation = document["retardation"].as_array().unwrap();
        assert_eq!(retardation.len(), 501);
        assert!(retardation[0]["model_n_m_per_rad"].is_f64());
    }

    #[test]
    fn the_built_in_files_read_with_the_option_give_the_built_in_document() {
        let base = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../gyrostab-hydro/data/jh750/jh750")
            .display()
            .to_string();
        let mut read = json(&["--database", &base, "--radiating-mode-first"]);
        let mut built_in = json(&[]);
        assert_eq!(read["source"], format!("{base} (.1, .3, .hst)"));
        assert_eq!(read["built_in"], Value::Bool(false));
        for document in [&mut read, &mut built_in] {
            let object = document.as_object_mut().unwrap();
            object.remove("source");
            object.remove("built_in");
        }
        assert_eq!(read, built_in);
    }

    #[test]
    fn csv_and_plots_are_files_to_write() {
        let directory = tempfile::tempdir().unwrap();
        let csv = directory.path().join("csv");
        let out = directory.path().join("plots");
        let output = run(&args(&[
            "--csv",
            csv.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]))
        .unwrap();
        let paths = output.files.paths();
        for name in ["frequencies.csv", "excitation.csv", "retardation.csv"] {
            assert!(paths.contains(&csv.join(name)), "{name}");
        }
        for name in ["added_inertia_damping", "excitation", "retardation"] {
            for extension in ["png", "svg"] {
                assert!(paths.contains(&out.join(format!("{name}.{extension}"))));
            }
        }
        // Nothing is written before the command returns.
        assert!(!csv.exists() && !out.exists());
        output.files.write().unwrap();
        let text = std::fs::read_to_string(csv.join("excitation.csv")).unwrap();
        let document = json(&[]);
        let expected = document["excitation"]["headings"].as_array().unwrap().len()
            * document["excitation"]["frequencies_rad_s"]
                .as_array()
                .unwrap()
                .len();
        assert_eq!(text.lines().count(), 1 + expected);
        assert!(text.starts_with("heading_deg,omega_rad_s"));
    }

    /// Writes `lines` as `boat.1` into `directory` and returns the base.
    fn write_radiation(directory: &std::path::Path, lines: &str) -> String {
        let base = directory.join("boat");
        std::fs::write(directory.join("boat.1"), lines).unwrap();
        base.display().to_string()
    }

    #[test]
    fn a_database_file_is_read_with_its_scaling() {
        let directory = tempfile::tempdir().unwrap();
        // Eight periods of a roll-only `.1`; Ā44 = 0.3 everywhere and at
        // infinite frequency, B̄44 = 0: coefficients that do not depend on
        // frequency, exactly.
        let mut text = String::from("  0.0  4  4  0.3\n");
        for k in 1..=8 {
            let omega = 0.5 * f64::from(k);
            text.push_str(&format!("{}  4  4  0.3  0.0\n", TAU / omega));
        }
        let base = write_radiation(directory.path(), &text);
        let (density, ulen) = (1000.0, 2.0_f64);
        let document = json(&["--database", &base, "--density", "1000", "--ulen", "2"]);
        assert_eq!(document["built_in"], Value::Bool(false));
        // Rotation–rotation: A = ρ Ā L⁵, B = ρ ω B̄ L⁵.
        let a = density * 0.3 * ulen.powi(5);
        let rows = document["frequencies"].as_array().unwrap();
        assert_eq!(rows.len(), 8);
        for row in rows {
            let get = |key: &str| row[key].as_f64().unwrap();
            assert!((get("added_inertia_kg_m2") - a).abs() < 1e-9 * a);
            assert!((get("model_added_inertia_kg_m2") - a).abs() < 1e-9 * a);
            assert!(get("damping_n_m_s_per_rad").abs() < 1e-12);
            assert!(get("model_damping_n_m_s_per_rad").abs() < 1e-12);
            assert!(row["beam_excitation_n_m_per_m"].is_null());
        }
        // Constant coefficients need no memory.
        assert!(document["fit"].is_null());
        let constant = &document["constant_coefficients"];
        assert!((constant["added_inertia_kg_m2"].as_f64().unwrap() - a).abs() < 1e-9 * a);
        assert!(document["retardation"][0]["model_n_m_per_rad"].is_null());
        assert!(document["excitation"].is_null());
        let text = run(&args(&["--no-plots", "--database", &base]))
            .unwrap()
            .stdout;
        assert!(text.contains("none needed"), "{text}");
        assert!(text.contains(&format!("{base} (.1)")), "{text}");
        assert!(text.contains("no excitation"), "{text}");
    }

    /// A roll-only `.1` (ULEN 1, ρ 1025) of a known second-order memory
    /// K(s) = 300 s/(s² + 2 s + 9) over A44(∞) = 400 kg m² at 0.1–6 rad/s,
    /// with or without its PER = 0 row.
    fn known_memory_file(directory: &std::path::Path, with_infinite: bool) -> (String, Vec<f64>) {
        let truth =
            gyrostab::hydro::RadiationMemory::from_blocks(&[[9.0, 2.0, 0.0, 300.0]]).unwrap();
        let density = 1025.0;
        let mut text = String::new();
        if with_infinite {
            text.push_str(&format!("0.0 4 4 {:e}\n", 400.0 / density));
        }
        let frequencies: Vec<f64> = (1..=60).map(|k| 0.1 * f64::from(k)).collect();
        for &omega in &frequencies {
            let added = 400.0 + truth.added_inertia_above_infinite(omega);
            let damping = truth.damping(omega);
            text.push_str(&format!(
                "{:e} 4 4 {:e} {:e}\n",
                TAU / omega,
                added / density,
                damping / (density * omega)
            ));
        }
        (write_radiation(directory, &text), frequencies)
    }

    #[test]
    fn a_known_memory_is_recovered_through_the_command() {
        let directory = tempfile::tempdir().unwrap();
        let (base, frequencies) = known_memory_file(directory.path(), true);
        let document = json(&["--database", &base]);
        let fit = &document["fit"];
        assert_eq!(fit["order"], 2);
        assert!(fit["error"].as_f64().unwrap() < 1e-6, "{fit}");
        assert_eq!(fit["infinite_added_inertia_estimated"], Value::Bool(false));
        // The model's columns are the known K(jω)'s.
        let truth =
            gyrostab::hydro::RadiationMemory::from_blocks(&[[9.0, 2.0, 0.0, 300.0]]).unwrap();
        let rows = document["frequencies"].as_array().unwrap();
        assert_eq!(rows.len(), frequencies.len());
        for row in rows {
            let omega = row["omega_rad_s"].as_f64().unwrap();
            let added = row["model_added_inertia_kg_m2"].as_f64().unwrap();
            let damping = row["model_damping_n_m_s_per_rad"].as_f64().unwrap();
            let expected = 400.0 + truth.added_inertia_above_infinite(omega);
            assert!(
                (added - expected).abs() < 1e-5 * expected,
                "{added} vs {expected}"
            );
            assert!((damping - truth.damping(omega)).abs() < 1e-5 * 150.0);
        }
        // Its impulse response: c₁ e^{−t} (cos √8 t − sin √8 t / √8).
        let retardation = document["retardation"].as_array().unwrap();
        for row in retardation.iter().step_by(50) {
            let t = row["t_s"].as_f64().unwrap();
            let root = 8.0_f64.sqrt();
            let expected = 300.0 * (-t).exp() * ((root * t).cos() - (root * t).sin() / root);
            let model = row["model_n_m_per_rad"].as_f64().unwrap();
            assert!(
                (model - expected).abs() < 1e-3 * 300.0,
                "{t}: {model} vs {expected}"
            );
        }
    }

    #[test]
    fn an_estimated_infinite_added_inertia_is_flagged() {
        let directory = tempfile::tempdir().unwrap();
        let (base, _) = known_memory_file(directory.path(), false);
        let document = json(&["--database", &base]);
        assert_eq!(
            document["fit"]["infinite_added_inertia_estimated"],
            Value::Bool(true)
        );
        assert!(document["added_inertia_infinite_kg_m2"].is_null());
        let text = run(&args(&["--no-plots", "--database", &base]))
            .unwrap()
            .stdout;
        assert!(text.contains("ESTIMATED"), "{text}");
        assert!(text.contains("A44(∞) not given"), "{text}");
    }

    #[test]
    fn a_malformed_database_file_is_refused_with_its_file_and_line() {
        let directory = tempfile::tempdir().unwrap();
        let base = write_radiation(
            directory.path(),
            "  0.0  4  4  0.3\n  6.28  4  4  0.3  0.1\n  3.14  4  4  zero  0.1\n",
        );
        let (key, message) = refusal(&["--database", &base]);
        assert_eq!(key, "--database");
        let file = directory.path().join("boat.1").display().to_string();
        assert!(message.contains(&format!("{file}, line 3")), "{message}");
    }

    #[test]
    fn a_missing_database_file_is_named() {
        let directory = tempfile::tempdir().unwrap();
        let base = directory.path().join("nothing").display().to_string();
        let (key, message) = refusal(&["--database", &base]);
        assert_eq!(key, "--database");
        assert!(message.contains(&format!("{base}.1")), "{message}");
    }

    #[test]
    fn bad_options_are_named() {
        assert_eq!(refusal(&["--max-order", "7"]).0, "--max-order");
        assert_eq!(refusal(&["--max-order", "12"]).0, "--max-order");
        assert_eq!(refusal(&["--tolerance", "0"]).0, "--tolerance");
        assert_eq!(refusal(&["--tolerance", "NaN"]).0, "--tolerance");
        assert_eq!(refusal(&["--database", "boat", "--ulen=-1"]).0, "--ulen");
        // The scaling belongs to a database file: a usage error without one.
        assert!(Cli::try_parse_from(["gyrostab", "hydrodynamics", "--ulen", "2"]).is_err());
    }

    #[test]
    fn a_lower_maximum_order_refits_the_built_in_database() {
        let document = json(&["--max-order", "2", "--tolerance", "0.5"]);
        let fit = &document["fit"];
        assert_eq!(fit["order"], 2);
        assert_eq!(fit["errors_by_order"].as_array().unwrap().len(), 1);
        let within = fit["error"].as_f64().unwrap() <= 0.5;
        assert_eq!(fit["within_tolerance"], Value::Bool(within));
    }
}
