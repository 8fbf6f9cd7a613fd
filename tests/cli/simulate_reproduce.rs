//! End-to-end tests: they run the built `gyrostab` binary as a user would
//! and read its exit code, standard output and files.

use std::path::{Path, PathBuf};

use serde_json::Value;

#[path = "common.rs"]
mod common;

use common::{entries, gyrostab, run_in, stderr, stdout_json, write};

fn repository_file(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

/// The per-scenario fields the JSON output promises (docs/cli.md).
const STABLE_FIELDS: [&str; 7] = [
    "roll_std_deg_off",
    "roll_std_deg_on",
    "reduction_std",
    "reduction_max",
    "reduction_significant",
    "max_precession_deg",
    "capsized",
];

fn assert_stable_fields(scenario: &Value) {
    for field in STABLE_FIELDS {
        let value = &scenario[field];
        if field == "capsized" {
            assert!(value.is_boolean(), "{field}: {value}");
        } else {
            assert!(
                value.as_f64().is_some_and(f64::is_finite),
                "{field}: {value}"
            );
        }
    }
}

/// A single run's reduction is restated from the two standard deviations
/// it comes from.
fn assert_reduction_identity(scenario: &Value) {
    let (off, on) = (
        scenario["roll_std_deg_off"].as_f64().unwrap(),
        scenario["roll_std_deg_on"].as_f64().unwrap(),
    );
    let reduction = scenario["reduction_std"].as_f64().unwrap();
    assert!(
        (reduction - 100.0 * (off - on) / off).abs() < 1e-9,
        "{reduction}"
    );
}

#[test]
fn default_simulate_prints_one_json_document_with_the_stable_fields() {
    let directory = tempfile::tempdir().unwrap();
    let output = run_in(directory.path(), &["simulate", "--json"]);
    let document = stdout_json(&output);
    assert_eq!(document["command"], "simulate");
    let scenarios = document["scenarios"].as_array().unwrap();
    assert_eq!(scenarios.len(), 1);
    let scenario = &scenarios[0];
    assert_stable_fields(scenario);
    assert_reduction_identity(scenario);
    assert_eq!(scenario["name"], "default");
    assert_eq!(scenario["sea"]["wmo_code"], 3);
    assert_eq!(scenario["gyro_units"], 2);
    assert_eq!(scenario["capsized"], false);
    // The double gyro takes out most of the roll in sea state 3.
    let reduction = scenario["reduction_std"].as_f64().unwrap();
    assert!(reduction > 50.0 && reduction < 95.0, "{reduction}");
    // No progress bar or other noise when standard output is not a terminal.
    assert_eq!(stderr(&output), "");
    // Nothing written without --csv or --out.
    assert_eq!(document["files"].as_array().unwrap().len(), 0);
    assert_eq!(std::fs::read_dir(directory.path()).unwrap().count(), 0);
}

#[test]
fn the_example_config_is_the_built_in_scenario() {
    let directory = tempfile::tempdir().unwrap();
    let example = repository_file("examples/simulate.toml");
    let from_file = stdout_json(&run_in(
        directory.path(),
        &["simulate", "--json", "--config", example.to_str().unwrap()],
    ));
    let built_in = stdout_json(&run_in(directory.path(), &["simulate", "--json"]));
    let mut file_scenario = from_file["scenarios"][0].clone();
    file_scenario["name"] = built_in["scenarios"][0]["name"].clone();
    assert_eq!(file_scenario, built_in["scenarios"][0]);
}

#[test]
fn reproduce_json_holds_every_experiment_and_writes_the_plots() {
    let directory = tempfile::tempdir().unwrap();
    let plots = directory.path().join("plots");
    let output = run_in(
        directory.path(),
        &["reproduce", "--json", "--out", plots.to_str().unwrap()],
    );
    let document = stdout_json(&output);
    assert_eq!(document["command"], "reproduce");
    let scenarios = document["scenarios"].as_array().unwrap();
    // Sea states 1–5 and Table 1's two, each open-ocean and fetch-limited.
    assert_eq!(scenarios.len(), 14);
    for scenario in scenarios {
        assert_stable_fields(scenario);
        assert_reduction_identity(scenario);
        assert!(scenario["paper"]["roll_max_deg_off"].is_number());
        // The pair's yaw torques cancel to round-off in every scenario.
        let ratio = scenario["yaw_torque_sum_ratio"].as_f64().unwrap();
        assert!(ratio <= 1e-12, "{}: {ratio}", scenario["name"]);
    }
    let experiments: Vec<&str> = scenarios
        .iter()
        .map(|s| s["experiment"].as_str().unwrap())
        .collect();
    assert_eq!(experiments[0], "ss1");
    assert_eq!(experiments[13], "table1-ss2");
    assert_eq!(document["closer"].as_array().unwrap().len(), 7);
    assert_eq!(document["gyros"]["rotor_rpm"], 6000.0);
    // A PNG and an SVG per scenario, complete.
    let files = document["files"].as_array().unwrap();
    assert_eq!(files.len(), 28);
    for file in files {
        let path = directory.path().join(file.as_str().unwrap());
        let bytes = std::fs::read(&path).unwrap();
        if path.extension().unwrap() == "png" {
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", path.display());
        } else {
            let text = String::from_utf8(bytes).unwrap();
            assert!(text.starts_with("<svg") && text.trim_end().ends_with("</svg>"));
        }
    }
}

#[test]
fn a_malformed_config_exits_2_naming_the_file_line_and_field() {
    let directory = tempfile::tempdir().unwrap();
    let cases = [
        // A TOML syntax error on line 3.
        (
            "duration_s = 150\n\n[sea\nkind = \"calm\"\n",
            "scenario.toml:3:",
            None,
        ),
        // A value of the wrong type on line 4, column 17.
        (
            "duration_s = 150\n[sea]\nkind = \"jonswap\"\npeak_period_s = \"long\"\n",
            "scenario.toml:4:17:",
            Some("`sea.peak_period_s`"),
        ),
        // An unknown key on line 3.
        (
            "[vessel]\npreset = \"jh750_stand_in\"\nmetacentric_heigth_m = 1.2\n",
            "scenario.toml:3:1:",
            Some("metacentric_heigth_m"),
        ),
        // A value the vessel refuses, on line 3.
        (
            "[vessel]\npreset = \"jh750_stand_in\"\nmetacentric_height_m = -1.0\n",
            "scenario.toml:3:1:",
            Some("`vessel.metacentric_height_m`"),
        ),
        // An RK4 step too large for the damper, on line 2.
        (
            "[integrator]\nstep_s = 0.5\n",
            "scenario.toml:2:1:",
            Some("largest stable step"),
        ),
    ];
    for (text, location, field) in cases {
        let config = write(directory.path(), "scenario.toml", text);
        let output = run_in(
            directory.path(),
            &["simulate", "--config", config.to_str().unwrap()],
        );
        assert_eq!(output.status.code(), Some(2), "{text}");
        let message = stderr(&output);
        assert!(message.contains(location), "{text}: {message}");
        if let Some(field) = field {
            assert!(message.contains(field), "{text}: {message}");
        }
        assert!(output.stdout.is_empty());
    }
}

#[test]
fn a_missing_file_exits_2_naming_it() {
    let directory = tempfile::tempdir().unwrap();
    for command in ["simulate", "sweep", "spectrum"] {
        let output = run_in(
            directory.path(),
            &[command, "--config", "no-such-file.toml"],
        );
        assert_eq!(output.status.code(), Some(2), "{command}");
        assert!(
            stderr(&output).contains("no-such-file.toml"),
            "{}",
            stderr(&output)
        );
    }
}

#[test]
fn bad_options_exit_2() {
    let directory = tempfile::tempdir().unwrap();
    for args in [
        &["simulate", "--no-such-option"][..],
        &["sweep", "--rpm", "0"][..],
        &["sweep", "--sea-states", "9"][..],
        &["spectrum", "--hs=-1", "--tp", "8", "--no-plots"][..],
    ] {
        let output = run_in(directory.path(), args);
        assert_eq!(
            output.status.code(),
            Some(2),
            "{args:?}: {}",
            stderr(&output)
        );
    }
}

#[test]
fn no_partial_output_file_is_left_behind() {
    let directory = tempfile::tempdir().unwrap();
    let csv = directory.path().join("series");

    // Bad input: nothing is written at all.
    let config = write(directory.path(), "scenario.toml", "duration_s = -1\n");
    let output = run_in(
        directory.path(),
        &[
            "simulate",
            "--config",
            config.to_str().unwrap(),
            "--csv",
            csv.to_str().unwrap(),
        ],
    );
    assert_eq!(output.status.code(), Some(2));
    assert!(!csv.exists());

    // A file that cannot be written (a folder stands where it should go):
    // exit 1, the files before it complete, no temporary file left.
    std::fs::create_dir_all(csv.join("default_on.csv")).unwrap();
    let output = run_in(
        directory.path(),
        &["simulate", "--csv", csv.to_str().unwrap()],
    );
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("default_on.csv"),
        "{}",
        stderr(&output)
    );
    assert_eq!(entries(&csv), ["default_off.csv", "default_on.csv"]);
    let mut reader = csv_reader(&csv.join("default_off.csv"));
    // 150 s at 0.01 s, both ends included.
    assert_eq!(reader.records().count(), 15_001);

    // And written whole when nothing is in the way.
    std::fs::remove_dir_all(csv.join("default_on.csv")).unwrap();
    let output = run_in(
        directory.path(),
        &["simulate", "--csv", csv.to_str().unwrap()],
    );
    assert!(output.status.success());
    assert_eq!(entries(&csv), ["default_off.csv", "default_on.csv"]);
    assert_eq!(
        csv_reader(&csv.join("default_on.csv")).records().count(),
        15_001
    );
}

fn csv_reader(path: &Path) -> csv::Reader<std::fs::File> {
    csv::Reader::from_path(path).unwrap()
}

#[test]
fn sweep_is_deterministic_whatever_the_thread_count() {
    let directory = tempfile::tempdir().unwrap();
    let args = [
        "sweep",
        "--json",
        "--sea-states",
        "2,4",
        "--damping",
        "30,60",
        "--seeds",
        "2",
    ];
    let run_with_threads = |threads: &str| {
        gyrostab()
            .args(args)
            .current_dir(directory.path())
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap()
    };
    let one = run_with_threads("1");
    let two = run_with_threads("2");
    let document = stdout_json(&one);
    assert_eq!(one.stdout, two.stdout);
    let rows = document["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for row in rows {
        assert_stable_fields(row);
        assert_eq!(row["seeds"], 2);
        let (low, mean, high) = (
            row["reduction_std_lower_95"].as_f64().unwrap(),
            row["reduction_std"].as_f64().unwrap(),
            row["reduction_std_upper_95"].as_f64().unwrap(),
        );
        assert!(low <= mean && mean <= high);
    }
    assert_eq!(rows[0]["sea_state"], 2);
    assert_eq!(rows[3]["damping_n_m_s_per_rad"], 60.0);
}

#[test]
fn spectrum_reports_the_moments_of_the_spectrum_asked_for() {
    let directory = tempfile::tempdir().unwrap();
    let output = run_in(
        directory.path(),
        &[
            "spectrum",
            "--json",
            "--hs",
            "2",
            "--tp",
            "8",
            "--gamma",
            "3.3",
            "--no-plots",
        ],
    );
    let document = stdout_json(&output);
    assert_eq!(document["spectrum"], "jonswap");
    let hs = document["significant_height_m"].as_f64().unwrap();
    let tp = document["peak_period_s"].as_f64().unwrap();
    assert!((hs - 2.0).abs() < 1e-3, "{hs}");
    assert!((tp - 8.0).abs() < 1e-3, "{tp}");
    // JONSWAP γ 3.3: T1 ≈ 0.834 Tp, Tz ≈ 0.777 Tp (DNV-RP-C205's fitted
    // period ratios).
    let t1 = document["mean_period_s"].as_f64().unwrap();
    let tz = document["zero_crossing_period_s"].as_f64().unwrap();
    assert!((t1 / tp - 0.834).abs() < 0.005, "{t1}");
    assert!((tz / tp - 0.777).abs() < 0.005, "{tz}");
    assert!(entries(directory.path()).is_empty());
}
