//! `gyrostab optimize`: the design study of a design file (or the built-in
//! case) — the paper's ideal-point compromise (eq. 47–48) and the Pareto
//! front — printed as the paper's Table 2 beside its numbers, with the
//! chosen design, its time-domain verification, and files: the front, the
//! convergence curve and the roll of the initial and optimised designs
//! (the paper's Fig. 6).

use std::path::Path;

use gyrostab_design::{
    Assessment, DesignError, Fidelity, Progress, StabiliserProblem, Stage, StudyResult,
};
use gyrostab_sim::RunResult;
use serde::Serialize;

use crate::cli::OptimizeArgs;
use crate::commands::{CommandOutput, add_figure, file_list, files_note, json_text};
use crate::design_config::{DesignSource, StudySettings, resolve};
use crate::design_report::{
    DesignReport, VariablesReport, constraint_note, design_table, fidelity_name, seas_table,
};
use crate::error::{CliError, FieldError};
use crate::output::OutputFiles;
use crate::plot::{Figure, Line, PALETTE, Panel};
use crate::progress;
use crate::report::table::{Align, Table, number};

/// The paper's Table 2 (section 5.2) for its two design seas, Table 1's
/// Hs 2.5 m with mean periods 7 s and 12 s: fitness, anti-rolling
/// efficiency (percent) and high-frequency band envelope area, initial and
/// optimised.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperTable2 {
    /// The sea state's number in the paper.
    pub sea_state: u8,
    /// Fitness of the initial design (the paper's measure; higher is
    /// better).
    pub initial_fitness: f64,
    /// Fitness of the optimised design.
    pub optimised_fitness: f64,
    /// Anti-rolling efficiency of the initial design, percent.
    pub initial_efficiency: f64,
    /// Anti-rolling efficiency of the optimised design, percent.
    pub optimised_efficiency: f64,
    /// High-frequency band envelope area, initial (the paper's unit-less
    /// figure).
    pub initial_envelope_area: f64,
    /// High-frequency band envelope area, optimised.
    pub optimised_envelope_area: f64,
}

/// The paper's Table 2.
pub const PAPER_TABLE_2: [PaperTable2; 2] = [
    PaperTable2 {
        sea_state: 1,
        initial_fitness: 0.8875,
        optimised_fitness: 4.8228,
        initial_efficiency: 91.0,
        optimised_efficiency: 97.56,
        initial_envelope_area: 3644.22,
        optimised_envelope_area: 3738.85,
    },
    PaperTable2 {
        sea_state: 2,
        initial_fitness: 1.022,
        optimised_fitness: 4.932,
        initial_efficiency: 88.24,
        optimised_efficiency: 98.33,
        initial_envelope_area: 178.74,
        optimised_envelope_area: 398.34,
    },
];

/// One column pair of our Table 2: a design sea, initial and optimised,
/// both assessed in the time domain.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table2Row {
    /// The sea's name.
    pub sea: String,
    /// Roll reduction by std of the initial design, percent.
    pub initial_reduction_std: f64,
    /// Roll reduction by std of the optimised design, percent.
    pub optimised_reduction_std: f64,
    /// High-frequency envelope area of the initial design, N m s.
    pub initial_envelope_area: Option<f64>,
    /// High-frequency envelope area of the optimised design, N m s.
    pub optimised_envelope_area: Option<f64>,
    /// The paper's figures for this sea, when the seas are Table 1's.
    pub paper: Option<PaperTable2>,
}

/// One design of the Pareto front.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrontDesign {
    /// The variables (rotor speed in rpm).
    pub variables: VariablesReport,
    /// Mass of all rotors, kg.
    pub total_mass_kg: f64,
    /// Weighted roll reduction by std at the study's fidelity, percent.
    pub reduction_std: f64,
    /// The objectives.
    pub objectives: [f64; 3],
    /// The constraints at the study's fidelity.
    pub constraints: Vec<crate::design_report::ConstraintReport>,
    /// Weighted roll reduction by std in the time domain, percent.
    pub verified_reduction_std: f64,
    /// The constraints in the time domain.
    pub verified_constraints: Vec<crate::design_report::ConstraintReport>,
}

/// One point of the compromise run's convergence.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ConvergenceRow {
    /// Evaluations of the compromise run (and its refinement) so far.
    pub evaluations: usize,
    /// The best feasible weighted distance to the ideal point (eq. 48).
    pub distance: f64,
}

/// The JSON document of `optimize`.
#[derive(Debug, Serialize)]
struct OptimizeDocument<'a> {
    command: &'static str,
    version: &'static str,
    fidelity: &'static str,
    study: StudySettings,
    evaluations: usize,
    invalid_evaluations: usize,
    seas: Vec<&'a str>,
    objective_names: [&'static str; 3],
    constraint_names: &'a [&'static str],
    ideal_point: [f64; 3],
    initial_fitness: f64,
    optimised_fitness: f64,
    table2: &'a [Table2Row],
    initial: DesignReport,
    optimised: DesignReport,
    initial_verified: DesignReport,
    optimised_verified: DesignReport,
    front: &'a [FrontDesign],
    front_rejected: usize,
    convergence: &'a [ConvergenceRow],
    files: Vec<String>,
}

/// A stage's label on the progress bar.
fn stage_label(stage: Stage, names: &[&str; 3]) -> String {
    match stage {
        Stage::IdealPoint { objective } => format!(
            "ideal point: {}",
            names.get(objective).copied().unwrap_or("objective")
        ),
        Stage::Compromise => "compromise (eq. 48)".to_owned(),
        Stage::Front => "Pareto front".to_owned(),
        Stage::Refinement => "refining the compromise".to_owned(),
    }
}

/// Runs the study of `problem` with `settings`, a progress bar fed by the
/// study's observer.
///
/// # Errors
/// [`CliError::Run`] if no feasible design was found or a run failed.
pub fn run_study(
    problem: &StabiliserProblem,
    settings: &StudySettings,
) -> Result<StudyResult, CliError> {
    let study = settings
        .builder()
        .build()
        .map_err(|error| CliError::from(FieldError::new("--evaluations", error.to_string())))?;
    let bar = progress::bar_with_eta(study.budget() as u64, "design study");
    let names = problem.objective_names();
    let mut last_stage = None;
    let result = study.run(problem, &mut |progress: &Progress| {
        if last_stage != Some(progress.stage) {
            last_stage = Some(progress.stage);
            bar.set_message(stage_label(progress.stage, &names));
        }
        bar.set_position(progress.evaluations as u64);
    });
    bar.finish_and_clear();
    // No feasible design (DesignError::NoFeasibleDesign) is a failed run,
    // not bad input: exit 1 with the library's advice.
    result.map_err(|error| CliError::run("the design study failed", error))
}

/// Runs the command.
///
/// # Errors
/// [`CliError::Input`] for a bad file or option, [`CliError::Run`] for a
/// failed study or output.
pub fn run(args: &OptimizeArgs) -> Result<CommandOutput, CliError> {
    let source = DesignSource::load_or_built_in(args.config.as_deref())?;
    let case = resolve(&source, Fidelity::FrequencyDomain)?;
    let mut settings = case.settings;
    if let Some(seed) = args.seed {
        settings.seed = seed;
    }
    if let Some(evaluations) = args.evaluations {
        settings.evaluations_per_run = evaluations;
    }
    let problem = &case.problem;
    let result = run_study(problem, &settings)?;
    let paper_seas = source.config.seas.is_none();

    let displacement = problem.displacement_mass();
    let report = |assessment: &Assessment| DesignReport::of(assessment, displacement);
    let initial = report(&result.initial);
    let optimised = report(&result.compromise);
    let initial_verified = report(&result.verified[0]);
    let optimised_verified = report(&result.verified[1]);
    let table2: Vec<Table2Row> = initial_verified
        .seas
        .iter()
        .zip(&optimised_verified.seas)
        .enumerate()
        .map(|(index, (before, after))| Table2Row {
            sea: before.name.clone(),
            initial_reduction_std: before.reduction_std,
            optimised_reduction_std: after.reduction_std,
            initial_envelope_area: before.envelope_area,
            optimised_envelope_area: after.envelope_area,
            paper: paper_seas
                .then(|| PAPER_TABLE_2.get(index).copied())
                .flatten(),
        })
        .collect();
    let front: Vec<FrontDesign> = result
        .front
        .iter()
        .zip(&result.front_verified)
        .map(|(assessed, verified)| {
            let a = report(assessed);
            let v = report(verified);
            FrontDesign {
                variables: a.variables,
                total_mass_kg: a.derived.total_mass_kg,
                reduction_std: a.reduction_std,
                objectives: a.objectives,
                constraints: a.constraints,
                verified_reduction_std: v.reduction_std,
                verified_constraints: v.constraints,
            }
        })
        .collect();
    let convergence: Vec<ConvergenceRow> = result
        .convergence
        .iter()
        .map(|point| ConvergenceRow {
            evaluations: point.evaluations,
            distance: point.distance,
        })
        .collect();

    let mut files = OutputFiles::new();
    if let Some(directory) = &args.report.csv {
        files.add(
            directory.join("pareto_front.csv"),
            front_csv(&front, problem)?,
        );
        files.add(
            directory.join("convergence.csv"),
            convergence_csv(&convergence)?,
        );
    }
    if !args.no_plots {
        add_plots(
            &mut files,
            &args.out,
            problem,
            &result,
            &front,
            &convergence,
        )?;
    }

    let stdout = if args.report.json {
        json_text(&OptimizeDocument {
            command: "optimize",
            version: env!("CARGO_PKG_VERSION"),
            fidelity: fidelity_name(problem.fidelity()),
            study: settings,
            evaluations: result.evaluations,
            invalid_evaluations: result.invalid_evaluations,
            seas: problem.sea_names(),
            objective_names: problem.objective_names(),
            constraint_names: problem.constraint_names(),
            ideal_point: result.ideal,
            initial_fitness: result.initial_distance,
            optimised_fitness: result.compromise_distance,
            table2: &table2,
            initial,
            optimised,
            initial_verified,
            optimised_verified,
            front: &front,
            front_rejected: result.front_rejected,
            convergence: &convergence,
            files: file_list(&files),
        })?
    } else {
        let mut text = human_report(
            &source,
            problem,
            &settings,
            &result,
            &table2,
            [&initial, &optimised, &initial_verified, &optimised_verified],
            front.len(),
        );
        text.push_str(&files_note(&files));
        text
    };
    Ok(CommandOutput { stdout, files })
}

fn front_csv(front: &[FrontDesign], problem: &StabiliserProblem) -> Result<Vec<u8>, CliError> {
    let failed = |error: csv::Error| CliError::run("cannot write pareto_front.csv", error);
    let mut writer = csv::Writer::from_writer(Vec::new());
    let objectives = problem.objective_names();
    let mut header = vec![
        "d1_m",
        "d2_m",
        "d3_m",
        "h1_m",
        "h2_m",
        "h3_m",
        "rotor_rpm",
        "damping_n_m_s_per_rad",
        "total_mass_kg",
        "reduction_std",
    ];
    header.extend(objectives);
    header.push("verified_reduction_std");
    writer.write_record(&header).map_err(failed)?;
    for design in front {
        let v = &design.variables;
        let mut row = vec![
            v.d1_m,
            v.d2_m,
            v.d3_m,
            v.h1_m,
            v.h2_m,
            v.h3_m,
            v.rotor_rpm,
            v.damping_n_m_s_per_rad,
            design.total_mass_kg,
            design.reduction_std,
        ];
        row.extend(design.objectives);
        row.push(design.verified_reduction_std);
        writer
            .write_record(row.iter().map(|value| value.to_string()))
            .map_err(failed)?;
    }
    writer
        .into_inner()
        .map_err(|error| CliError::run("cannot write pareto_front.csv", error))
}

fn convergence_csv(convergence: &[ConvergenceRow]) -> Result<Vec<u8>, CliError> {
    let failed = |error: csv::Error| CliError::run("cannot write convergence.csv", error);
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer
        .write_record(["evaluations", "distance"])
        .map_err(failed)?;
    for point in convergence {
        writer
            .write_record([point.evaluations.to_string(), point.distance.to_string()])
            .map_err(failed)?;
    }
    writer
        .into_inner()
        .map_err(|error| CliError::run("cannot write convergence.csv", error))
}

fn roll_points(run: &RunResult) -> Vec<(f64, f64)> {
    run.series
        .time
        .iter()
        .zip(&run.series.roll)
        .map(|(&t, &roll)| (t, roll.to_degrees()))
        .collect()
}

fn add_plots(
    files: &mut OutputFiles,
    directory: &Path,
    problem: &StabiliserProblem,
    result: &StudyResult,
    front: &[FrontDesign],
    convergence: &[ConvergenceRow],
) -> Result<(), CliError> {
    let scatter = |label: &str, points: Vec<(f64, f64)>, color| Line {
        label: Some(label.to_owned()),
        points,
        color,
        markers: true,
    };
    let point_of = |a: &Assessment| vec![(a.total_mass, 100.0 * a.reduction)];
    let mut lines = Vec::new();
    if !front.is_empty() {
        lines.push(scatter(
            "Pareto front (time domain)",
            front
                .iter()
                .map(|d| (d.total_mass_kg, d.verified_reduction_std))
                .collect(),
            PALETTE[0],
        ));
    }
    lines.push(scatter(
        "initial",
        point_of(&result.verified[0]),
        PALETTE[1],
    ));
    lines.push(scatter(
        "optimised",
        point_of(&result.verified[1]),
        PALETTE[2],
    ));
    let pareto = Figure {
        title: "Pareto front: rotor mass against roll reduction".to_owned(),
        x_label: "total rotor mass [kg]".to_owned(),
        panels: vec![Panel {
            y_label: "roll reduction by std [%]".to_owned(),
            lines,
            guides: Vec::new(),
            y_range: None,
        }],
        width: 1000,
        panel_height: 500,
    };
    add_figure(files, directory, "pareto_front", &pareto)?;

    let curve = Figure {
        title: "Convergence of the compromise and its refinement (eq. 48)".to_owned(),
        x_label: "evaluations".to_owned(),
        panels: vec![Panel {
            y_label: "weighted distance to the ideal point".to_owned(),
            lines: vec![Line {
                label: None,
                points: convergence
                    .iter()
                    .map(|p| (p.evaluations as f64, p.distance))
                    .collect(),
                color: PALETTE[0],
                markers: false,
            }],
            guides: Vec::new(),
            y_range: None,
        }],
        width: 1000,
        panel_height: 400,
    };
    add_figure(files, directory, "convergence", &curve)?;

    // The paper's Fig. 6: the second design sea (sea state 2), or the only one.
    let sea = problem.sea_names().len().min(2) - 1;
    let failed = |error: DesignError| CliError::run("the roll comparison run failed", error);
    let off = problem.simulate_gyros_off(sea).map_err(failed)?;
    let before = problem
        .simulate(&result.initial.design, sea)
        .map_err(failed)?;
    let after = problem
        .simulate(&result.compromise.design, sea)
        .map_err(failed)?;
    let line = |label: &str, run: &RunResult, color| Line {
        label: Some(label.to_owned()),
        points: roll_points(run),
        color,
        markers: false,
    };
    let roll = Figure {
        title: format!(
            "Roll in {}: gyros off, initial and optimised design",
            problem.sea_names()[sea]
        ),
        x_label: "time [s]".to_owned(),
        panels: vec![Panel {
            y_label: "roll [°]".to_owned(),
            lines: vec![
                line("gyros off", &off, PALETTE[0]),
                line("initial design", &before, PALETTE[1]),
                line("optimised design", &after, PALETTE[2]),
            ],
            guides: vec![0.0],
            y_range: None,
        }],
        width: 1200,
        panel_height: 500,
    };
    add_figure(files, directory, "roll_initial_vs_optimised", &roll)
}

fn human_report(
    source: &DesignSource,
    problem: &StabiliserProblem,
    settings: &StudySettings,
    result: &StudyResult,
    table2: &[Table2Row],
    [initial, optimised, initial_verified, optimised_verified]: [&DesignReport; 4],
    front_len: usize,
) -> String {
    let mut text = String::new();
    let origin = source.path.as_ref().map_or_else(
        || "built-in case".to_owned(),
        |path| path.display().to_string(),
    );
    text.push_str(&format!(
        "design study ({origin}): {} units, {} design seas, {} domain; {} evaluations ({} invalid), population {}, {} per run, front {}, seed {}\n\n",
        problem.unit_count(),
        problem.sea_names().len(),
        fidelity_name(problem.fidelity()),
        result.evaluations,
        result.invalid_evaluations,
        settings.population,
        settings.evaluations_per_run,
        settings.front_evaluations,
        settings.seed,
    ));

    text.push_str("Table 2 (time domain; the paper's figures in brackets)\n");
    let mut headers = vec![("".to_owned(), Align::Left)];
    for row in table2 {
        headers.push((format!("{} initial", row.sea), Align::Right));
        headers.push((format!("{} optimised", row.sea), Align::Right));
    }
    let mut table = Table::new(headers);
    // Each row holds the initial and the optimised design's figure per sea,
    // each followed by the paper's when there is one.
    let push_pair = |cells: &mut Vec<String>,
                     [initial, optimised]: [String; 2],
                     paper: Option<[f64; 2]>,
                     decimals: usize| {
        for (ours, theirs) in [(initial, 0), (optimised, 1)] {
            cells.push(match paper {
                Some(paper) => format!("{ours} ({})", number(Some(paper[theirs]), decimals)),
                None => ours,
            });
        }
    };
    let mut fitness = vec!["Fitness (distance, eq. 48)".to_owned()];
    let mut efficiency = vec!["Anti-rolling efficiency [%]".to_owned()];
    let mut envelope = vec!["HF band envelope area [N m s]".to_owned()];
    for row in table2 {
        let paper = row.paper;
        push_pair(
            &mut fitness,
            [
                number(Some(result.initial_distance), 4),
                number(Some(result.compromise_distance), 4),
            ],
            paper.map(|p| [p.initial_fitness, p.optimised_fitness]),
            4,
        );
        push_pair(
            &mut efficiency,
            [
                number(Some(row.initial_reduction_std), 2),
                number(Some(row.optimised_reduction_std), 2),
            ],
            paper.map(|p| [p.initial_efficiency, p.optimised_efficiency]),
            2,
        );
        push_pair(
            &mut envelope,
            [
                number(row.initial_envelope_area, 1),
                number(row.optimised_envelope_area, 1),
            ],
            paper.map(|p| [p.initial_envelope_area, p.optimised_envelope_area]),
            2,
        );
    }
    table.push(fitness);
    table.push(efficiency);
    table.push(envelope);
    text.push_str(&table.render());
    text.push_str(
        "Note: our fitness is the eq. 48 weighted distance of the design's objectives to the ideal point, one value for the design over all seas (lower is better); the paper's is a per-sea score where higher is better. Efficiency is the roll reduction by standard deviation; the envelope area is that of the units' roll torque above the cut-off, in N m s.\n\n",
    );

    text.push_str(&format!(
        "ideal point ({}): {:.4}, {:.4}, {:.4}\n\n",
        problem.objective_names().join(", "),
        result.ideal[0],
        result.ideal[1],
        result.ideal[2]
    ));
    text.push_str(&format!(
        "chosen design (the compromise), beside the initial one (assessed in the {} domain):\n",
        fidelity_name(problem.fidelity())
    ));
    text.push_str(&design_table(&[
        ("initial", initial),
        ("optimised", optimised),
    ]));
    text.push_str(&format!(
        "weighted roll reduction by std: initial {:.2} %, optimised {:.2} %\ninitial: {}\noptimised: {}\n\n",
        initial.reduction_std,
        optimised.reduction_std,
        constraint_note(initial),
        constraint_note(optimised)
    ));
    text.push_str("time-domain verification:\n");
    text.push_str(&seas_table(&[
        ("initial", initial_verified),
        ("optimised", optimised_verified),
    ]));
    text.push_str(&format!(
        "weighted: initial {:.2} %, optimised {:.2} %; max precession initial {:.1}°, optimised {:.1}°; optimised in the time domain: {}\n",
        initial_verified.reduction_std,
        optimised_verified.reduction_std,
        initial_verified.max_precession_deg,
        optimised_verified.max_precession_deg,
        constraint_note(optimised_verified)
    ));
    text.push_str(&format!(
        "\nPareto front: {front_len} designs (every one feasible in both domains; {} rejected by the time-domain check)\n",
        result.front_rejected
    ));
    text
}
