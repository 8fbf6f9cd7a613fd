//! Property-based fuzzing of the command's inputs: random scenario files,
//! design files and command lines, drawn from the keys and options that
//! `docs/cli.md` documents, with values from their plausible ranges, the
//! ends of `f64` and `i64`, wrong types, long strings and broken TOML.
//!
//! What every input must give (the command's contract): a result or a
//! clear error — exit 0, exit 1 for a run that failed, exit 2 for bad input
//! with one `error:` line naming the key or option — never a panic, a
//! signal or a hang, never an error message of unbounded length, and no
//! non-finite number printed as a result (JSON has no NaN: `serde_json`
//! writes `null`, so a `null` where the documentation promises a number is
//! one).
//!
//! The properties are deterministic (a fixed seed each), so CI repeats
//! them. `GYROSTAB_FUZZ_CASES` sets the cases per property (default
//! [`DEFAULT_CASES`]); `GYROSTAB_FUZZ_CASES=2000` makes a longer search,
//! and `GYROSTAB_FUZZ_SEED=N` a search of other inputs. Each property
//! prints a tally of its outcomes (`-- --nocapture` shows it).
//! Inputs that are valid but expensive — days of simulated time, a million
//! wave components, a full design study — are left out of the generators:
//! this harness checks what is refused and how, not how fast valid work
//! runs. Each in-process case and each run of the binary has a deadline
//! ([`DEADLINE`]); passing it fails the case as a hang.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::fmt;
use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::thread;
use std::time::{Duration, Instant};

use gyrostab_cli::config::ConfigSource;
use gyrostab_cli::design_config::{DesignSource, resolve};
use gyrostab_cli::error::{FieldError, InputError};
use gyrostab_cli::scenario::{Scenario, SeaSetup};
use gyrostab_design::Fidelity;
use gyrostab_sim::Method;
use proptest::prelude::*;
use proptest::strategy::Union;
use proptest::test_runner::{
    Config, FileFailurePersistence, RngAlgorithm, RngSeed, TestCaseError, TestRunner,
};
use serde_json::Value as Json;

// ------------------------------------------------------------- settings

/// Cases per property without `GYROSTAB_FUZZ_CASES`.
const DEFAULT_CASES: u32 = 64;

/// The longest an in-process case or a run of the binary may take. The
/// libraries bound their own work (some 1e9 wave-component evaluations to
/// sample a sea, 1e8 RK4 steps a run); the cases the harness runs stay far
/// below that, but resolving a file may sample a sea at the bound, tens of
/// seconds in a debug build. Passing the deadline is a hang.
const DEADLINE: Duration = Duration::from_secs(60);

/// The longest error message accepted, characters. Keys and messages are
/// clipped before they are echoed (a value of megabytes is not repeated);
/// the file name, position and key around them stay short.
const MAX_MESSAGE_CHARS: usize = 1500;

/// Where proptest keeps the seeds of failures it found (replayed first).
const REGRESSIONS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../tests/cli/fuzz.proptest-regressions"
);

/// The cases per property.
fn cases() -> u32 {
    std::env::var("GYROSTAB_FUZZ_CASES")
        .ok()
        .and_then(|text| text.trim().parse().ok())
        .filter(|&cases: &u32| cases > 0)
        .unwrap_or(DEFAULT_CASES)
}

/// The property's own seed, moved by `GYROSTAB_FUZZ_SEED` (default 0) to
/// search other inputs.
fn seed(own: u64) -> u64 {
    let offset = std::env::var("GYROSTAB_FUZZ_SEED")
        .ok()
        .and_then(|text| text.trim().parse::<u64>().ok())
        .unwrap_or(0);
    own.wrapping_add(offset)
}

/// A deterministic runner of `cases` cases from `seed`.
fn runner(seed: u64, cases: u32) -> TestRunner {
    TestRunner::new(Config {
        cases,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(self::seed(seed)),
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(REGRESSIONS))),
        source_file: None,
        // A failing case is shrunk, but a hang costs a deadline per try.
        max_shrink_iters: 200,
        max_shrink_time: 120_000,
        ..Config::default()
    })
}

/// Runs `property` over `strategy`, panicking with proptest's report (the
/// minimal failing input) if it fails; prints the tally of outcomes.
fn check<S: Strategy>(
    name: &str,
    seed: u64,
    strategy: S,
    property: impl Fn(S::Value, &Tally) -> Result<(), TestCaseError>,
) where
    S::Value: fmt::Debug,
{
    let tally = Tally::default();
    let started = Instant::now();
    let cases = cases();
    let result = runner(seed, cases).run(&strategy, |value| property(value, &tally));
    eprintln!(
        "{name}: {cases} cases in {:.1} s; {}",
        started.elapsed().as_secs_f64(),
        tally.summary()
    );
    if let Err(error) = result {
        panic!("{name}: {error}");
    }
}

/// How often each outcome occurred (shrinking counts too), and the
/// slowest case.
#[derive(Default)]
struct Tally {
    counts: RefCell<BTreeMap<String, usize>>,
    slowest: RefCell<Option<(Duration, String)>>,
}

impl Tally {
    fn add(&self, outcome: impl Into<String>) {
        *self.counts.borrow_mut().entry(outcome.into()).or_default() += 1;
    }

    fn count(&self, outcome: &str) -> usize {
        self.counts.borrow().get(outcome).copied().unwrap_or(0)
    }

    /// Notes a case's time, keeping the slowest.
    fn timed(&self, elapsed: Duration, what: impl FnOnce() -> String) {
        let mut slowest = self.slowest.borrow_mut();
        if slowest.as_ref().is_none_or(|(time, _)| elapsed > *time) {
            *slowest = Some((elapsed, what()));
        }
    }

    fn summary(&self) -> String {
        let counts = self.counts.borrow();
        let mut text = counts
            .iter()
            .map(|(outcome, count)| format!("{outcome} {count}"))
            .collect::<Vec<_>>()
            .join(", ");
        if let Some((time, command_line)) = self.slowest.borrow().as_ref() {
            text.push_str(&format!(
                "; slowest {:.2} s: {command_line}",
                time.as_secs_f64()
            ));
        }
        text
    }
}

fn fail(message: impl Into<String>) -> TestCaseError {
    TestCaseError::fail(message.into())
}

/// Runs `work` on its own thread: its value, or a failure if it panicked
/// or gave no answer within [`DEADLINE`] (then the thread is left behind).
fn within_deadline<T: Send + 'static>(
    what: &str,
    work: impl FnOnce() -> T + Send + 'static,
) -> Result<T, TestCaseError> {
    let (sender, receiver) = mpsc::channel();
    let worker = thread::spawn(move || {
        let _ = sender.send(work());
    });
    match receiver.recv_timeout(DEADLINE) {
        Ok(value) => {
            let _ = worker.join();
            Ok(value)
        }
        Err(RecvTimeoutError::Timeout) => Err(fail(format!(
            "{what}: no answer within {} s (a hang)",
            DEADLINE.as_secs()
        ))),
        Err(RecvTimeoutError::Disconnected) => {
            let payload = worker.join().err();
            let message = payload
                .as_ref()
                .and_then(|payload| {
                    payload
                        .downcast_ref::<String>()
                        .cloned()
                        .or_else(|| payload.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                })
                .unwrap_or_else(|| "(no message)".to_owned());
            Err(fail(format!("{what} panicked: {message}")))
        }
    }
}

// ----------------------------------------------------------- TOML values

/// A TOML value as it is written in a file, including some that are not
/// valid TOML at all (`Raw`).
#[derive(Debug, Clone)]
enum Value {
    Float(f64),
    /// Written in decimal; outside `i64` it is a TOML error.
    Int(i128),
    Bool(bool),
    Str(String),
    Array(Vec<Value>),
    Inline(Vec<(String, Value)>),
    /// A token written as is: `nan`, `1e400`, a date, broken syntax.
    Raw(&'static str),
}

impl Value {
    fn render(&self) -> String {
        match self {
            Value::Float(x) => float_literal(*x),
            Value::Int(n) => n.to_string(),
            Value::Bool(b) => b.to_string(),
            Value::Str(text) => quoted(text),
            Value::Array(items) => format!(
                "[{}]",
                items
                    .iter()
                    .map(Value::render)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Value::Inline(entries) => format!(
                "{{ {} }}",
                entries
                    .iter()
                    .map(|(key, value)| format!("{} = {}", key_literal(key), value.render()))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            Value::Raw(token) => (*token).to_owned(),
        }
    }
}

/// A float as TOML writes it (`nan`, `-inf`, `1e300`, `-0.0`, `5e-324`).
fn float_literal(x: f64) -> String {
    if x.is_nan() {
        if x.is_sign_negative() { "-nan" } else { "nan" }.to_owned()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.to_owned()
    } else {
        // Rust's shortest round-trip form always has a `.` or an exponent.
        format!("{x:?}")
    }
}

/// A TOML basic string.
fn quoted(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", u32::from(c))),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A key, bare if it can be.
fn key_literal(key: &str) -> String {
    let bare = !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if bare { key.to_owned() } else { quoted(key) }
}

/// The ends of `f64`: zeros, the smallest and largest magnitudes,
/// subnormals, NaN and the infinities, and a few plain wrong numbers.
const EXTREME_FLOATS: [f64; 21] = [
    0.0,
    -0.0,
    1e-300,
    -1e-300,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-310,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::EPSILON,
    -1.0,
    1e20,
    -1e20,
    4.5e15,
];

/// Integers at and past the ends of `i64` (TOML's range), of `u64`, of the
/// small unsigned types, and large counts.
const EXTREME_INTS: [i128; 16] = [
    0,
    1,
    -1,
    i64::MAX as i128,
    i64::MIN as i128,
    i64::MAX as i128 + 1,
    i64::MIN as i128 - 1,
    u64::MAX as i128,
    (1 << 53) + 1,
    255,
    256,
    -256,
    1 << 21,
    u32::MAX as i128 + 1,
    1 << 40,
    -(1 << 40),
];

/// Tokens written as they are: special floats in other spellings, numbers
/// TOML cannot hold, other types, and broken syntax.
const RAW_TOKENS: [&str; 40] = [
    "nan",
    "+nan",
    "-nan",
    "+inf",
    "-inf",
    "1e400",
    "-1e400",
    "1e-400",
    "0x7FFFFFFFFFFFFFFF",
    "0o17",
    "0b1",
    "1_000",
    "1979-05-27T07:32:00Z",
    "1979-05-27",
    "07:32:00",
    "[]",
    "{}",
    "\"\"",
    "'literal'",
    "[[1], [2.5]]",
    "[1, \"two\"]",
    "9223372036854775808",
    "-9223372036854775809",
    "1.",
    ".5",
    "1e",
    "--1",
    "",
    "=",
    "[",
    "\"unterminated",
    "tru",
    "NaN",
    "Inf",
    "0.0e0",
    "+0.0",
    "1__0",
    "{ a = 1, a = 2 }",
    "\"\"\"multi\nline\"\"\"",
    "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10]",
];

fn short_string() -> BoxedStrategy<String> {
    prop_oneof![
        3 => "[a-z_]{0,16}",
        1 => "\\PC{0,24}",
        1 => prop::sample::select(vec![
            "", " ", "rk4 ", "RK4", "Jonswap", "none", "null", "true", "1.5", "nan", "\u{0}",
            "\u{feff}", "é", "\u{1F30A}",
        ])
        .prop_map(str::to_owned),
    ]
    .boxed()
}

/// Strings of up to 6000 characters (the error messages must not echo
/// them whole).
fn long_string() -> BoxedStrategy<String> {
    (
        1usize..6000,
        prop::sample::select(vec!['9', 'x', 'é', '\u{1F30A}', '"', '\\', '\n']),
    )
        .prop_map(|(length, c)| std::iter::repeat_n(c, length).collect())
        .boxed()
}

/// A value of any type or none, mostly wrong for the key it is given to.
fn wild() -> BoxedStrategy<Value> {
    let scalar = prop_oneof![
        prop::sample::select(EXTREME_FLOATS.to_vec()).prop_map(Value::Float),
        prop::sample::select(EXTREME_INTS.to_vec()).prop_map(Value::Int),
        any::<bool>().prop_map(Value::Bool),
        short_string().prop_map(Value::Str),
    ];
    prop_oneof![
        5 => prop::sample::select(EXTREME_FLOATS.to_vec()).prop_map(Value::Float),
        2 => (prop::num::f64::POSITIVE
            | prop::num::f64::NEGATIVE
            | prop::num::f64::NORMAL
            | prop::num::f64::SUBNORMAL
            | prop::num::f64::ZERO)
            .prop_map(Value::Float),
        3 => prop::sample::select(EXTREME_INTS.to_vec()).prop_map(Value::Int),
        1 => any::<i64>().prop_map(|n| Value::Int(n.into())),
        1 => any::<bool>().prop_map(Value::Bool),
        2 => short_string().prop_map(Value::Str),
        1 => long_string().prop_map(Value::Str),
        1 => prop::collection::vec(scalar.clone(), 0..4).prop_map(Value::Array),
        1 => prop::collection::vec(("[a-z_]{1,8}", scalar), 0..3).prop_map(Value::Inline),
        3 => prop::sample::select(RAW_TOKENS.to_vec()).prop_map(Value::Raw),
    ]
    .boxed()
}

// --------------------------------------------------------------- keys

/// How a key's plausible values are drawn.
#[derive(Debug, Clone, Copy)]
enum Plausible {
    /// A real number near `[lower, upper]`.
    Real(f64, f64),
    /// An integer near `[lower, upper]`.
    Count(i64, i64),
    Flag,
    /// One of the names.
    Choice(&'static [&'static str]),
    /// A variable's setting: a number, or `[lower, upper]` in the range.
    Range(f64, f64),
    /// Three weights, mostly summing to 1.
    Weights,
    /// A name.
    Name,
}

/// A documented key: its name, plausible values and how often a document
/// sets it.
#[derive(Debug, Clone, Copy)]
struct Key {
    name: &'static str,
    plausible: Plausible,
    presence: f64,
}

const fn key(name: &'static str, plausible: Plausible, presence: f64) -> Key {
    Key {
        name,
        plausible,
        presence,
    }
}

use Plausible::{Choice, Count, Flag, Name, Range, Real, Weights};

/// The scenario file's top-level keys.
const SCENARIO_TOP: &[Key] = &[
    key("duration_s", Real(0.5, 60.0), 0.4),
    key("output_interval_s", Real(0.001, 1.0), 0.15),
    key("capsize_angle_deg", Real(0.0, 180.0), 0.15),
    key("initial_roll_deg", Real(-60.0, 60.0), 0.2),
    key("initial_roll_rate_deg_s", Real(-600.0, 600.0), 0.1),
];

/// `[integrator]`.
const INTEGRATOR: &[Key] = &[
    key("method", Choice(&["rk4", "dormand_prince"]), 0.6),
    key("step_s", Real(1e-4, 0.1), 0.5),
    key("rtol", Real(1e-12, 1e-2), 0.25),
    key("atol", Real(1e-14, 1e-2), 0.25),
];

/// `[vessel]`, shared by the scenario and the design file.
const VESSEL: &[Key] = &[
    key(
        "preset",
        Choice(&["jh750_stand_in", "townsend_shenoi_4m", "seebar"]),
        0.8,
    ),
    key("displacement_kg", Real(1.0, 1e9), 0.1),
    key("metacentric_height_m", Real(-0.5, 10.0), 0.1),
    key("beam_m", Real(0.1, 60.0), 0.08),
    key("draft_m", Real(0.05, 20.0), 0.08),
    key("waterline_length_m", Real(0.5, 400.0), 0.08),
    key("roll_radius_of_gyration_m", Real(0.05, 30.0), 0.08),
    key("roll_inertia_kg_m2", Real(1.0, 1e10), 0.05),
    key("natural_roll_period_s", Real(0.3, 100.0), 0.08),
    key("added_inertia_fraction", Real(0.0, 2.0), 0.08),
    key("added_inertia_kg_m2", Real(0.0, 1e9), 0.05),
    key("damping_ratio", Real(0.0, 1.0), 0.08),
    key("linear_damping_n_m_s_per_rad", Real(0.0, 1e8), 0.05),
    key("quadratic_damping_n_m_s2_per_rad2", Real(0.0, 1e8), 0.05),
    key("cubic_damping_n_m_s3_per_rad3", Real(0.0, 1e8), 0.05),
    key("gz_cubic_m", Real(-10.0, 10.0), 0.05),
    key("gz_quintic_m", Real(-10.0, 10.0), 0.05),
    key("wall_sided_bm_m", Real(0.0, 50.0), 0.05),
    key("wave_slope_coefficient", Real(0.0, 2.0), 0.08),
    key("water_density_kg_m3", Real(900.0, 1100.0), 0.05),
];

/// `[gyros]`.
const GYROS: &[Key] = &[
    key(
        "preset",
        Choice(&["none", "jh750_stand_in_pair", "townsend_shenoi", "seebar"]),
        0.8,
    ),
    key("arrangement", Choice(&["single", "double"]), 0.15),
    key("count", Count(0, 9), 0.15),
    key("mounting", Choice(&["single_gimbal", "turntable"]), 0.15),
    key("rotor_rpm", Real(100.0, 100_000.0), 0.2),
    key("spin_inertia_kg_m2", Real(0.01, 1e4), 0.1),
    key("angular_momentum_n_m_s", Real(1.0, 1e8), 0.08),
    key("gimbal_inertia_kg_m2", Real(1e-4, 1e7), 0.1),
    key("frame_inertia_kg_m2", Real(1e-4, 1e4), 0.05),
    key("damping_n_m_s_per_rad", Real(0.0, 1e9), 0.2),
    key("quadratic_damping_n_m_s2_per_rad2", Real(0.0, 1e9), 0.08),
    key("spring_n_m_per_rad", Real(0.0, 1e9), 0.08),
    key("pendulum_moment_n_m", Real(0.0, 1e9), 0.08),
    key("max_precession_deg", Real(0.0, 90.0), 0.15),
];

/// `[gyros.rotor]` (its six dimensions are required in the section).
const ROTOR: &[Key] = &[
    key("rim_outer_diameter_m", Real(0.1, 2.0), 0.95),
    key("rim_inner_diameter_m", Real(0.05, 1.9), 0.95),
    key("shaft_diameter_m", Real(0.01, 0.3), 0.95),
    key("rim_length_m", Real(0.01, 0.5), 0.95),
    key("shaft_length_m", Real(0.05, 1.0), 0.95),
    key("plate_thickness_m", Real(0.002, 0.1), 0.95),
    key("density_kg_m3", Real(1000.0, 20_000.0), 0.3),
];

/// The documented kinds of `[sea]`.
const SEA_KINDS: &[&str] = &["calm", "regular", "bretschneider", "jonswap", "wmo"];

/// The keys of `[sea]` (and of a design's `[[seas]]` entry but `kind`);
/// the presence is replaced by the kind's table ([`sea_presence`]).
const SEA: &[Key] = &[
    key("kind", Choice(SEA_KINDS), 0.95),
    key("wmo_code", Count(0, 9), 0.0),
    key("fetch_limited", Flag, 0.0),
    key("significant_height_m", Real(0.05, 8.0), 0.0),
    key("peak_period_s", Real(2.0, 20.0), 0.0),
    key("mean_period_s", Real(2.0, 20.0), 0.0),
    key("gamma", Real(1.0, 20.0), 0.0),
    key("amplitude_m", Real(0.01, 5.0), 0.0),
    key("slope_amplitude_deg", Real(0.0, 90.0), 0.0),
    key("period_s", Real(1.0, 30.0), 0.0),
    key("seed", Count(0, i64::MAX), 0.0),
    key("components", Count(1, 1024), 0.0),
    key("cutoff_rad_s", Real(2.0, 40.0), 0.0),
];

/// How often a `[sea]` of `kind` (an index into [`SEA_KINDS`], or past its
/// end for a kind that does not exist) sets `key`: often if it applies
/// (almost always if required), rarely if not.
fn sea_presence(kind: usize, key: &str) -> f64 {
    let synthesis = ["seed", "components", "cutoff_rad_s"];
    let (required, optional): (&[&str], &[&str]) = match kind {
        0 => (&[], &[]),
        1 => (&["period_s"], &["amplitude_m", "slope_amplitude_deg"]),
        2 => (
            &["significant_height_m"],
            &["peak_period_s", "mean_period_s"],
        ),
        3 => (&["significant_height_m", "peak_period_s"], &["gamma"]),
        4 => (&["wmo_code"], &["fetch_limited", "peak_period_s", "gamma"]),
        _ => (&[], &["significant_height_m", "peak_period_s"]),
    };
    if key == "kind" {
        0.95
    } else if required.contains(&key) {
        0.9
    } else if optional.contains(&key) || (matches!(kind, 2..=4) && synthesis.contains(&key)) {
        0.4
    } else {
        0.03
    }
}

/// The design file's top-level keys (short records: each resolution
/// runs the reference design in every design sea).
const DESIGN_TOP: &[Key] = &[
    key("units", Count(0, 9), 0.2),
    key("frame_inertia_kg_m2", Real(0.0, 10.0), 0.15),
    key("max_precession_deg", Real(0.0, 90.0), 0.15),
    key("fidelity", Choice(&["time", "frequency"]), 0.3),
    key("duration_s", Real(2.0, 30.0), 0.3),
    key("step_s", Real(0.005, 0.05), 0.2),
];

/// `[material]`.
const MATERIAL: &[Key] = &[
    key("density_kg_m3", Real(1000.0, 20_000.0), 0.6),
    key("poisson_ratio", Real(0.0, 0.5), 0.5),
    key("allowable_stress_mpa", Real(1.0, 2000.0), 0.5),
];

/// `[installation]` (all three required in the section).
const INSTALLATION: &[Key] = &[
    key("length_m", Real(0.1, 2.0), 0.95),
    key("width_m", Real(0.1, 2.0), 0.95),
    key("height_m", Real(0.1, 2.0), 0.95),
];

/// `[drive]` (both required in the section).
const DRIVE: &[Key] = &[
    key("rated_power_kw", Real(0.1, 100.0), 0.95),
    key("rated_torque_n_m", Real(0.1, 100.0), 0.95),
];

/// `[limits]`.
const LIMITS: &[Key] = &[
    key("min_total_mass_kg", Real(0.0, 1000.0), 0.3),
    key("max_total_mass_kg", Real(0.0, 1000.0), 0.3),
    key("min_reduction", Real(0.0, 1.0), 0.3),
    key("max_reduction", Real(0.0, 1.0), 0.3),
    key("max_time_on_stops", Real(0.0, 1.0), 0.3),
];

/// `[envelope]`.
const ENVELOPE: &[Key] = &[
    key("cutoff_rad_s", Real(0.1, 50.0), 0.4),
    key("growth", Real(0.0, 5.0), 0.4),
    key("constrain", Flag, 0.4),
];

/// `[objective]`.
const OBJECTIVE: &[Key] = &[
    key("third", Choice(&["speed", "spin_up_power"]), 0.8),
    key("spin_up_time_s", Real(1.0, 3600.0), 0.5),
];

/// A design sea's own keys; the spectrum's are [`SEA`]'s.
const DESIGN_SEA: &[Key] = &[key("name", Name, 0.4), key("weight", Real(0.0, 10.0), 0.4)];

/// `[reference]` (all eight required in the section).
const REFERENCE: &[Key] = &[
    key("d1_m", Real(0.1, 1.0), 0.95),
    key("d2_m", Real(0.05, 0.9), 0.95),
    key("d3_m", Real(0.01, 0.2), 0.95),
    key("h1_m", Real(0.01, 0.3), 0.95),
    key("h2_m", Real(0.05, 0.5), 0.95),
    key("h3_m", Real(0.002, 0.05), 0.95),
    key("rotor_rpm", Real(100.0, 20_000.0), 0.95),
    key("damping_n_m_s_per_rad", Real(1.0, 1000.0), 0.95),
];

/// `[variables]`: each a number or `[lower, upper]`.
const VARIABLES: &[Key] = &[
    key("d1_m", Range(0.1, 1.0), 0.3),
    key("d2_m", Range(0.05, 0.9), 0.3),
    key("d3_m", Range(0.01, 0.2), 0.3),
    key("h1_m", Range(0.01, 0.3), 0.3),
    key("h2_m", Range(0.05, 0.5), 0.3),
    key("h3_m", Range(0.002, 0.05), 0.3),
    key("rotor_rpm", Range(100.0, 20_000.0), 0.3),
    key("damping_n_m_s_per_rad", Range(1.0, 1000.0), 0.3),
];

/// `[study]`.
const STUDY: &[Key] = &[
    key("population", Count(1, 64), 0.4),
    key("evaluations_per_run", Count(0, 5000), 0.4),
    key("restarts", Count(0, 10), 0.4),
    key("front_evaluations", Count(0, 5000), 0.4),
    key("archive", Count(0, 100), 0.4),
    key("weights", Weights, 0.4),
    key("seed", Count(0, i64::MAX), 0.4),
];

/// Keys that are not documented anywhere: typos, other cases, empty,
/// quoted dots, control characters.
const UNKNOWN_KEYS: [&str; 12] = [
    "metacentric_heigth_m",
    "duration",
    "Duration_s",
    "x",
    "",
    "sea",
    "rotor",
    "preset ",
    "ключ",
    "a.b",
    "\u{0}",
    "kind2",
];

/// The plausible values of a key.
fn plausible(plausible: Plausible) -> BoxedStrategy<Value> {
    match plausible {
        Real(lower, upper) => {
            let width = upper - lower;
            let mut arms: Vec<(u32, BoxedStrategy<Value>)> = vec![
                (6, (lower..=upper).prop_map(Value::Float).boxed()),
                (
                    1,
                    prop::sample::select(vec![lower, upper])
                        .prop_map(Value::Float)
                        .boxed(),
                ),
                (
                    1,
                    prop::sample::select(vec![lower - 1e-3 * width, upper + 1e-3 * width])
                        .prop_map(Value::Float)
                        .boxed(),
                ),
            ];
            if lower > 0.0 && upper / lower > 100.0 {
                arms.push((
                    4,
                    (lower.ln()..=upper.ln())
                        .prop_map(|ln| Value::Float(ln.exp()))
                        .boxed(),
                ));
            }
            let (first, last) = (lower.ceil(), upper.floor());
            if first <= last && last < 1e15 {
                // TOML integers are accepted where a real is expected.
                arms.push((
                    1,
                    (first as i64..=last as i64)
                        .prop_map(|n| Value::Int(n.into()))
                        .boxed(),
                ));
            }
            Union::new_weighted(arms).boxed()
        }
        Count(lower, upper) => prop_oneof![
            6 => (lower..=upper).prop_map(|n| Value::Int(n.into())),
            1 => prop::sample::select(vec![i128::from(lower) - 1, i128::from(upper) + 1])
                .prop_map(Value::Int),
        ]
        .boxed(),
        Flag => any::<bool>().prop_map(Value::Bool).boxed(),
        Choice(names) => prop_oneof![
            12 => prop::sample::select(names).prop_map(|name| Value::Str(name.to_owned())),
            1 => prop::sample::select(names).prop_map(|name| Value::Str(name.to_uppercase())),
            1 => prop::sample::select(names).prop_map(|name| Value::Str(format!(" {name}"))),
        ]
        .boxed(),
        Range(lower, upper) => {
            let inside = move || (lower..=upper).prop_map(Value::Float);
            prop_oneof![
                4 => (lower..=upper, lower..=upper).prop_map(|(a, b)| {
                    Value::Array(vec![Value::Float(a.min(b)), Value::Float(a.max(b))])
                }),
                2 => inside(),
                1 => (lower..=upper, lower..=upper)
                    .prop_map(|(a, b)| Value::Array(vec![Value::Float(a), Value::Float(b)])),
                1 => prop::collection::vec(inside(), 0..4).prop_map(Value::Array),
            ]
            .boxed()
        }
        Weights => prop_oneof![
            2 => Just(Value::Array(vec![
                Value::Float(0.6),
                Value::Float(0.2),
                Value::Float(0.2),
            ])),
            3 => (0.0..1.0f64, 0.0..1.0f64, 0.01..1.0f64).prop_map(|(a, b, c)| {
                let sum = a + b + c;
                Value::Array(vec![
                    Value::Float(a / sum),
                    Value::Float(b / sum),
                    Value::Float(c / sum),
                ])
            }),
            1 => prop::collection::vec((-1.0..2.0f64).prop_map(Value::Float), 0..5)
                .prop_map(Value::Array),
        ]
        .boxed(),
        Name => prop_oneof![
            3 => "[a-z0-9_ ]{0,12}".prop_map(Value::Str),
            1 => long_string().prop_map(Value::Str),
        ]
        .boxed(),
    }
}

/// One key of a document: a plausible and a wild value, and a roll of the
/// dice that picks one of them against the document's chaos.
#[derive(Debug, Clone)]
struct Entry {
    key: String,
    good: Value,
    bad: Value,
    roll: u8,
}

impl Entry {
    fn value(&self, chaos: u8) -> &Value {
        if self.roll < chaos {
            &self.bad
        } else {
            &self.good
        }
    }
}

fn entry(
    name: &'static str,
    good: BoxedStrategy<Value>,
    presence: f64,
) -> BoxedStrategy<Option<Entry>> {
    prop::option::weighted(
        presence,
        (good, wild(), any::<u8>()).prop_map(move |(good, bad, roll)| Entry {
            key: name.to_owned(),
            good,
            bad,
            roll,
        }),
    )
    .boxed()
}

/// The keys of a section, each present at its key's rate.
fn entries(keys: &'static [Key]) -> BoxedStrategy<Vec<Option<Entry>>> {
    keys.iter()
        .map(|key| entry(key.name, plausible(key.plausible), key.presence))
        .collect::<Vec<_>>()
        .boxed()
}

/// A sea section's keys: the kind first (an index into [`SEA_KINDS`], or
/// past its end for a kind that does not exist), then the keys at that
/// kind's rates ([`sea_presence`]).
fn sea_entries(kind: BoxedStrategy<usize>) -> BoxedStrategy<Vec<Option<Entry>>> {
    kind.prop_flat_map(|kind| {
        SEA.iter()
            .map(|key| {
                let good = if key.name == "kind" {
                    match SEA_KINDS.get(kind) {
                        Some(name) => Just(Value::Str((*name).to_owned())).boxed(),
                        None => short_string().prop_map(Value::Str).boxed(),
                    }
                } else {
                    plausible(key.plausible)
                };
                entry(key.name, good, sea_presence(kind, key.name))
            })
            .collect::<Vec<_>>()
    })
    .boxed()
}

/// Rarely, a few undocumented keys: each (a section's index, key, value).
fn unknown_entries(sections: usize) -> BoxedStrategy<Vec<(usize, String, Value)>> {
    let key = prop_oneof![
        prop::sample::select(UNKNOWN_KEYS.to_vec()).prop_map(str::to_owned),
        "[a-z_]{1,20}",
    ];
    prop_oneof![
        14 => Just(Vec::new()),
        1 => prop::collection::vec((0..sections, key, wild()), 1..=2),
    ]
    .boxed()
}

/// How often a document's keys take their wild value, out of 256.
fn chaos() -> BoxedStrategy<u8> {
    prop_oneof![5 => Just(0u8), 3 => Just(6), 2 => Just(24), 1 => Just(128)].boxed()
}

/// A change to the text after rendering: broken structure, other line
/// ends, a byte-order mark.
#[derive(Debug, Clone)]
enum Mutation {
    None,
    /// Cut the text at this fraction (of `u16::MAX`) of its length.
    Truncate(u16),
    /// Write a line twice (a duplicate key or table).
    DuplicateLine(u16),
    /// Insert a line of broken or conflicting TOML.
    InsertLine(u16, &'static str),
    Crlf,
    ByteOrderMark,
}

const GARBAGE_LINES: [&str; 16] = [
    "[",
    "]]",
    "= 1",
    "key",
    "a.b.c = 1",
    "[vessel]",
    "[sea.extra]",
    "[[sea]]",
    "x = \u{0}",
    "\"unterminated = 1",
    "duration_s = 1\nduration_s = 2",
    "[gyros.rotor.deeper]",
    "# a comment ✓",
    "sea = 3",
    "vessel.beam_m = 2.0",
    "[[seas]]\nkind = \"wmo\"\nwmo_code = 3",
];

fn mutation() -> BoxedStrategy<Mutation> {
    prop_oneof![
        40 => Just(Mutation::None),
        1 => any::<u16>().prop_map(Mutation::Truncate),
        1 => any::<u16>().prop_map(Mutation::DuplicateLine),
        2 => (any::<u16>(), prop::sample::select(GARBAGE_LINES.to_vec()))
            .prop_map(|(at, line)| Mutation::InsertLine(at, line)),
        1 => Just(Mutation::Crlf),
        1 => Just(Mutation::ByteOrderMark),
    ]
    .boxed()
}

fn mutated(text: String, mutation: &Mutation) -> String {
    let index = |fraction: u16, length: usize| fraction as usize * length / (u16::MAX as usize + 1);
    match mutation {
        Mutation::None => text,
        Mutation::Truncate(fraction) => {
            let mut end = index(*fraction, text.len());
            while !text.is_char_boundary(end) {
                end -= 1;
            }
            text[..end].to_owned()
        }
        Mutation::DuplicateLine(at) => {
            let mut lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let at = index(*at, lines.len());
                lines.insert(at, lines[at]);
            }
            lines.join("\n") + "\n"
        }
        Mutation::InsertLine(at, line) => {
            let mut lines: Vec<&str> = text.lines().collect();
            let at = index(*at, lines.len() + 1);
            lines.insert(at, line);
            lines.join("\n") + "\n"
        }
        Mutation::Crlf => text.replace('\n', "\r\n"),
        Mutation::ByteOrderMark => format!("\u{feff}{text}"),
    }
}

/// A generated input file: its text, printed as it is.
#[derive(Clone)]
struct Document(String);

impl fmt::Debug for Document {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "\n----- document -----\n{}\n--------------------",
            self.0
        )
    }
}

/// Writes `header` and its entries (at `chaos`) to `out`.
fn render_section(out: &mut String, header: Option<&str>, entries: &[Option<Entry>], chaos: u8) {
    if let Some(header) = header {
        out.push_str(header);
        out.push('\n');
    }
    for entry in entries.iter().flatten() {
        out.push_str(&format!(
            "{} = {}\n",
            key_literal(&entry.key),
            entry.value(chaos).render()
        ));
    }
}

/// Writes the undocumented keys of section `index` to `out`.
fn render_unknown(out: &mut String, unknown: &[(usize, String, Value)], index: usize) {
    for (_, key, value) in unknown.iter().filter(|(section, ..)| *section == index) {
        out.push_str(&format!("{} = {}\n", key_literal(key), value.render()));
    }
}

// ------------------------------------------------------- scenario files

/// A scenario file: random subsets of the documented keys of every
/// section, each sea kind's keys, undocumented keys and broken structure.
fn scenario_document() -> impl Strategy<Value = Document> {
    (
        chaos(),
        entries(SCENARIO_TOP),
        prop::option::weighted(0.4, entries(INTEGRATOR)),
        prop::option::weighted(0.5, entries(VESSEL)),
        prop::option::weighted(0.5, entries(GYROS)),
        prop::option::weighted(0.15, entries(ROTOR)),
        prop::option::weighted(
            0.7,
            sea_entries(prop_oneof![6 => 0..5usize, 1 => Just(5)].boxed()),
        ),
        unknown_entries(7),
        mutation(),
    )
        .prop_map(
            |(chaos, top, integrator, vessel, gyros, rotor, sea, unknown, mutation)| {
                let mut text = String::new();
                render_section(&mut text, None, &top, chaos);
                render_unknown(&mut text, &unknown, 0);
                let sections = [
                    ("[integrator]", integrator),
                    ("[vessel]", vessel),
                    ("[gyros]", gyros),
                    ("[gyros.rotor]", rotor),
                    ("[sea]", sea),
                ];
                for (index, (header, entries)) in sections.into_iter().enumerate() {
                    if let Some(entries) = entries {
                        render_section(&mut text, Some(header), &entries, chaos);
                        render_unknown(&mut text, &unknown, index + 1);
                    }
                }
                if unknown.iter().any(|(section, ..)| *section == 6) {
                    text.push_str("[unknown_section]\n");
                    render_unknown(&mut text, &unknown, 6);
                }
                Document(mutated(text, &mutation))
            },
        )
}

/// Every key and section the scenario file documents, dotted.
fn scenario_keys() -> Vec<String> {
    let mut keys: Vec<String> = ["integrator", "vessel", "gyros", "gyros.rotor", "sea"]
        .map(str::to_owned)
        .to_vec();
    for (prefix, section) in [
        ("", SCENARIO_TOP),
        ("integrator.", INTEGRATOR),
        ("vessel.", VESSEL),
        ("gyros.", GYROS),
        ("gyros.rotor.", ROTOR),
        ("sea.", SEA),
    ] {
        keys.extend(section.iter().map(|key| format!("{prefix}{}", key.name)));
    }
    keys
}

/// Checks a refusal of the parser of `text`: a key (or `(document)` for
/// text that is not TOML), a position, a short message.
fn check_parse_error(text: &str, error: &InputError) -> Result<String, TestCaseError> {
    let Some(position) = error.position else {
        return Err(fail(format!("a parse error has no line: {error}")));
    };
    let field = error.field.clone().unwrap_or_default();
    // The empty key `"" = …` is named as it is written: by nothing.
    let empty_key_there = || {
        text.lines().nth(position.line - 1).is_some_and(|line| {
            line.chars()
                .skip(position.column - 1)
                .collect::<String>()
                .starts_with("\"\"")
        })
    };
    if field.trim().is_empty() && !(field.is_empty() && empty_key_there()) {
        return Err(fail(format!("a parse error names no key: {error}")));
    }
    check_message(&error.to_string(), &error.message)?;
    Ok(field)
}

/// Checks a refusal of a value: a documented key, a short message.
fn check_field_error(error: &FieldError, documented: &[String]) -> Result<(), TestCaseError> {
    if !documented.contains(&error.key) {
        return Err(fail(format!(
            "the error names `{}`, not a documented key: {error}",
            error.key
        )));
    }
    check_message(&error.to_string(), &error.message)
}

fn check_message(text: &str, message: &str) -> Result<(), TestCaseError> {
    if message.trim().is_empty() {
        return Err(fail(format!("an error without a message: {text}")));
    }
    let length = text.chars().count();
    if length > MAX_MESSAGE_CHARS {
        return Err(fail(format!(
            "an error message of {length} characters (at most {MAX_MESSAGE_CHARS}): {}…",
            text.chars().take(300).collect::<String>()
        )));
    }
    Ok(())
}

/// What the library made of a scenario file.
enum Resolution {
    /// Refused while parsing, resolving or building: the key.
    Refused(&'static str, String),
    /// A checked simulation could be built.
    Built(Box<Scenario>),
}

/// Parses, resolves and builds (without running) `text` in-process.
fn resolve_scenario(text: &str) -> Result<Resolution, TestCaseError> {
    let path = Path::new("scenario.toml");
    let source = match ConfigSource::parse(Some(path), text.to_owned()) {
        Ok(source) => source,
        Err(error) => {
            return Ok(Resolution::Refused(
                "parse",
                check_parse_error(text, &error)?,
            ));
        }
    };
    let documented = scenario_keys();
    let refused = |stage, error: FieldError| -> Result<Resolution, TestCaseError> {
        check_field_error(&error, &documented)?;
        // Placing the error in the file must work for any key.
        let placed = source.error(error.clone());
        check_message(&placed.to_string(), &placed.message)?;
        if placed.position.is_none() {
            return Err(fail(format!("an error of a file has no line: {placed}")));
        }
        Ok(Resolution::Refused(stage, error.key))
    };
    let scenario = match Scenario::from_config("scenario", &source.config) {
        Ok(scenario) => scenario,
        Err(error) => return refused("resolve", error),
    };
    match scenario.simulation() {
        Ok(_) => Ok(Resolution::Built(Box::new(scenario))),
        Err(error) => refused("build", error),
    }
}

/// The work of running `scenario` twice, in wave-component steps: the runs
/// of the harness stay well below a second.
fn run_cost(scenario: &Scenario) -> f64 {
    let steps = match scenario.method {
        Method::Rk4 { step } => scenario.duration / step,
        // Adaptive steps: a few per hundredth of a second at most for
        // these tolerances and systems.
        Method::DormandPrince { .. } => scenario.duration / 0.002,
    };
    let components = match &scenario.sea {
        SeaSetup::Irregular(setup) => setup.components as f64,
        _ => 1.0,
    };
    2.0 * steps * (components + 10.0 * (1 + scenario.gyros.units.len()) as f64)
}

/// The most work an end-to-end run may ask ([`run_cost`]): the built-in
/// scenario's two runs cost about 8e6.
const MAX_RUN_COST: f64 = 2e7;

/// Whether a `null` at `path` of a JSON `document` is one the
/// documentation allows (docs/cli.md).
type NullPolicy = fn(&Json, &str) -> bool;

/// A scenario's (`simulate`): the sea's fields that do not apply, the
/// speed of gyros given by h0, the ratio without yaw torque, the times of
/// capsizes that did not happen, the capsize angle of a GZ curve that
/// never vanishes and the data's end of a closed-form GZ law; and the
/// damping of gyros that are not there (a run without gyros, which
/// docs/cli.md does not say).
fn scenario_nulls(document: &Json, path: &str) -> bool {
    const NULLABLE: [&str; 16] = [
        "scenarios[].sea.wmo_code",
        "scenarios[].sea.condition",
        "scenarios[].sea.significant_height_m",
        "scenarios[].sea.peak_period_s",
        "scenarios[].sea.gamma",
        "scenarios[].sea.amplitude_m",
        "scenarios[].sea.period_s",
        "scenarios[].sea.seed",
        "scenarios[].sea.components",
        "scenarios[].sea.cutoff_rad_s",
        "scenarios[].rotor_rpm",
        "scenarios[].yaw_torque_sum_ratio",
        "scenarios[].capsize_time_s_off",
        "scenarios[].capsize_time_s_on",
        "scenarios[].capsize_angle_deg",
        "scenarios[].gz_data_max_deg",
    ];
    let without_gyros = || {
        document["scenarios"]
            .as_array()
            .is_some_and(|all| all.iter().all(|s| s["gyro_units"].as_u64() == Some(0)))
    };
    NULLABLE.contains(&path) || (path == "scenarios[].damping_n_m_s_per_rad" && without_gyros())
}

/// `sweep`'s: the speed of gyros given by h0.
fn sweep_nulls(_: &Json, path: &str) -> bool {
    path == "rows[].rotor_rpm"
}

/// `spectrum`'s: γ of a spectrum that is not JONSWAP.
fn spectrum_nulls(document: &Json, path: &str) -> bool {
    path == "gamma" && document["spectrum"] != "jonswap"
}

/// A design report's (under `report`): the maximum, the significant
/// amplitude and the envelope area that the frequency domain does not give.
fn design_report_nulls(document: &Json, report: &str, path: &str) -> bool {
    let Some(field) = path
        .strip_prefix(report)
        .and_then(|rest| rest.strip_prefix(".seas[]."))
    else {
        return false;
    };
    document[report]["fidelity"] == "frequency"
        && ["reduction_max", "reduction_significant", "envelope_area"].contains(&field)
}

/// `optimize`'s: the screened reports', and the paper's figures beside
/// seas that are not Table 1's.
fn optimize_nulls(document: &Json, path: &str) -> bool {
    path == "table2[].paper"
        || design_report_nulls(document, "initial", path)
        || design_report_nulls(document, "optimised", path)
}

/// `size`'s: the screened design's report.
fn size_nulls(document: &Json, path: &str) -> bool {
    design_report_nulls(document, "design", path)
}

/// Resolving every scenario file in-process either builds a simulation or
/// refuses it naming a documented key, without a panic; a sample of both
/// is run through the command, which must agree (exit 2 naming the same
/// key, or a run: exit 0 with a complete JSON document, or 1).
#[test]
fn scenario_files_resolve_or_name_the_key() {
    let end_to_end_budget = cases() as usize;
    check(
        "scenario files",
        0x5CE7_A210,
        scenario_document(),
        |Document(text), tally| {
            let started = Instant::now();
            let resolution = {
                let text = text.clone();
                within_deadline("resolving the scenario", move || resolve_scenario(&text))??
            };
            tally.timed(started.elapsed(), || format!("resolving {text:?}"));
            let runs = tally.count("e2e");
            match resolution {
                Resolution::Refused(stage, key) => {
                    tally.add(format!("refused at {stage}"));
                    // Every fourth refusal is also made by the command.
                    if tally.count("refused at parse")
                        + tally.count("refused at resolve")
                        + tally.count("refused at build")
                        > 4 * tally.count("e2e refused")
                        && runs < end_to_end_budget
                    {
                        tally.add("e2e");
                        tally.add("e2e refused");
                        let run = run_file_command("simulate", &text)?;
                        tally.timed(run.elapsed, || run.command_line.clone());
                        run.expect_refusal(Some(&key))?;
                    }
                }
                Resolution::Built(scenario) => {
                    tally.add("built");
                    // The command runs a short record unless the file sets
                    // its own duration.
                    let sets_duration = ConfigSource::parse(None, text.clone())
                        .is_ok_and(|source| source.config.duration_s.is_some());
                    let run_text = if sets_duration {
                        text.clone()
                    } else {
                        // Before the first line, after a byte-order mark.
                        let (mark, rest) = match text.strip_prefix('\u{feff}') {
                            Some(rest) => ("\u{feff}", rest),
                            None => ("", text.as_str()),
                        };
                        format!("{mark}duration_s = 5\n{rest}")
                    };
                    let scenario = if sets_duration {
                        scenario
                    } else {
                        let run_text = run_text.clone();
                        match within_deadline("resolving the scenario", move || {
                            resolve_scenario(&run_text)
                        })?? {
                            Resolution::Built(scenario) => scenario,
                            // A record too short for the file's output
                            // interval, say.
                            Resolution::Refused(..) => {
                                tally.add("built, refused when shortened");
                                return Ok(());
                            }
                        }
                    };
                    if run_cost(&scenario) > MAX_RUN_COST || runs >= end_to_end_budget {
                        tally.add("built, not run");
                        return Ok(());
                    }
                    tally.add("e2e");
                    let run = run_file_command("simulate", &run_text)?;
                    tally.timed(run.elapsed, || run.command_line.clone());
                    let code = run.expect_result(scenario_nulls)?;
                    tally.add(if code == 1 {
                        format!("e2e exit 1 ({})", run.cause())
                    } else {
                        format!("e2e exit {code}")
                    });
                    if code == 0 {
                        let summary = &run.json()?["scenarios"][0];
                        let duration = summary["duration_s"].as_f64().unwrap_or(f64::NAN);
                        if (duration - scenario.duration).abs() > 1e-9 * scenario.duration {
                            return Err(fail(format!(
                                "the run reports duration_s {duration}, the file {}",
                                scenario.duration
                            )));
                        }
                        if summary["gyro_units"].as_u64() != Some(scenario.gyros.units.len() as u64)
                        {
                            return Err(fail(format!(
                                "the run reports {} units, the file {}",
                                summary["gyro_units"],
                                scenario.gyros.units.len()
                            )));
                        }
                    }
                }
            }
            Ok(())
        },
    );
}

// --------------------------------------------------------- design files

/// A design file: random subsets of every section's documented keys, up to
/// three design seas of any kind, undocumented keys and broken structure.
fn design_document() -> impl Strategy<Value = Document> {
    // Mostly the irregular kinds a design sea takes.
    let kind = prop_oneof![12 => 2..5usize, 2 => 0..2usize, 1 => Just(5)].boxed();
    let design_sea = (entries(DESIGN_SEA), sea_entries(kind));
    let seas = prop_oneof![
        4 => Just(None),
        1 => Just(Some(Vec::new())),
        6 => prop::collection::vec(design_sea, 1..=3).prop_map(Some),
    ];
    let sections = (
        prop::option::weighted(0.2, entries(MATERIAL)),
        prop::option::weighted(0.15, entries(INSTALLATION)),
        prop::option::weighted(0.15, entries(DRIVE)),
        prop::option::weighted(0.2, entries(LIMITS)),
        prop::option::weighted(0.2, entries(ENVELOPE)),
        prop::option::weighted(0.15, entries(OBJECTIVE)),
        prop::option::weighted(0.2, entries(REFERENCE)),
        prop::option::weighted(0.3, entries(VARIABLES)),
        prop::option::weighted(0.3, entries(STUDY)),
    );
    (
        chaos(),
        entries(DESIGN_TOP),
        prop::option::weighted(0.3, entries(VESSEL)),
        sections,
        seas,
        unknown_entries(12),
        mutation(),
    )
        .prop_map(|(chaos, top, vessel, sections, seas, unknown, mutation)| {
            let mut text = String::new();
            render_section(&mut text, None, &top, chaos);
            render_unknown(&mut text, &unknown, 0);
            if matches!(&seas, Some(seas) if seas.is_empty()) {
                text.push_str("seas = []\n");
            }
            let (
                material,
                installation,
                drive,
                limits,
                envelope,
                objective,
                reference,
                variables,
                study,
            ) = sections;
            let named = [
                ("[vessel]", vessel),
                ("[material]", material),
                ("[installation]", installation),
                ("[drive]", drive),
                ("[limits]", limits),
                ("[envelope]", envelope),
                ("[objective]", objective),
                ("[reference]", reference),
                ("[variables]", variables),
                ("[study]", study),
            ];
            for (index, (header, entries)) in named.into_iter().enumerate() {
                if let Some(entries) = entries {
                    render_section(&mut text, Some(header), &entries, chaos);
                    render_unknown(&mut text, &unknown, index + 1);
                }
            }
            for (own, spectrum) in seas.into_iter().flatten() {
                // A design sea's `kind` is required; its other spectrum
                // keys are the scenario sea's.
                render_section(&mut text, Some("[[seas]]"), &own, chaos);
                render_section(&mut text, None, &spectrum, chaos);
                render_unknown(&mut text, &unknown, 11);
            }
            Document(mutated(text, &mutation))
        })
}

/// Whether `key` is one the design file documents (`seas.N.…` for the
/// N-th design sea), or one of its sections.
fn is_design_key(key: &str) -> bool {
    let parts: Vec<&str> = key.split('.').collect();
    let in_section = |keys: &[Key], name: &str| keys.iter().any(|key| key.name == name);
    match parts.as_slice() {
        [name] => {
            in_section(DESIGN_TOP, name)
                || [
                    "vessel",
                    "material",
                    "installation",
                    "drive",
                    "limits",
                    "envelope",
                    "objective",
                    "seas",
                    "reference",
                    "variables",
                    "study",
                ]
                .contains(name)
        }
        ["seas", index] => index.parse::<usize>().is_ok(),
        ["seas", index, name] => {
            index.parse::<usize>().is_ok()
                && (in_section(DESIGN_SEA, name) || in_section(SEA, name))
        }
        [section, name] => {
            let keys = match *section {
                "vessel" => VESSEL,
                "material" => MATERIAL,
                "installation" => INSTALLATION,
                "drive" => DRIVE,
                "limits" => LIMITS,
                "envelope" => ENVELOPE,
                "objective" => OBJECTIVE,
                "reference" => REFERENCE,
                "variables" => VARIABLES,
                "study" => STUDY,
                _ => return false,
            };
            in_section(keys, name)
        }
        _ => false,
    }
}

/// Resolves `text` into a design problem and study settings in-process
/// (which also runs the reference design in each sea, but no study).
fn resolve_design(text: &str) -> Result<&'static str, TestCaseError> {
    let source = match DesignSource::parse(Some(Path::new("design.toml")), text.to_owned()) {
        Ok(source) => source,
        Err(error) => {
            check_parse_error(text, &error)?;
            return Ok("refused at parse");
        }
    };
    match resolve(&source, Fidelity::FrequencyDomain) {
        Ok(_) => Ok("resolved"),
        Err(error) => {
            let field = error.field.clone().unwrap_or_default();
            if !is_design_key(&field) {
                return Err(fail(format!(
                    "the error names `{field}`, not a documented key: {error}"
                )));
            }
            if error.position.is_none() {
                return Err(fail(format!("an error of a file has no line: {error}")));
            }
            check_message(&error.to_string(), &error.message)?;
            Ok("refused at resolve")
        }
    }
}

/// Resolving every design file in-process gives a problem and study
/// settings or an error naming a documented key, without a panic.
#[test]
fn design_files_resolve_or_name_the_key() {
    check(
        "design files",
        0xDE51_6A00,
        design_document(),
        |Document(text), tally| {
            let started = Instant::now();
            let outcome = {
                let text = text.clone();
                within_deadline("resolving the design file", move || resolve_design(&text))??
            };
            tally.timed(started.elapsed(), || format!("resolving {text:?}"));
            tally.add(outcome);
            Ok(())
        },
    );
}

// ------------------------------------------------------- the binary

/// A finished (or killed) run of the binary.
struct Run {
    command_line: String,
    elapsed: Duration,
    status: Option<i32>,
    signal: Option<i32>,
    timed_out: bool,
    stdout: String,
    stderr: String,
    /// Regular files left in the run's folder besides the inputs.
    written: Vec<String>,
}

/// Runs `gyrostab args…` in a fresh folder holding `files`, killed after
/// [`DEADLINE`].
fn run_binary<N: AsRef<str>, C: AsRef<[u8]>>(
    args: &[String],
    files: &[(N, C)],
) -> Result<Run, TestCaseError> {
    let folder =
        tempfile::tempdir().map_err(|error| fail(format!("no temporary folder: {error}")))?;
    for (name, content) in files {
        let name = name.as_ref();
        std::fs::write(folder.path().join(name), content)
            .map_err(|error| fail(format!("cannot write {name}: {error}")))?;
    }
    let command_line = format!("gyrostab {}", shell_words(args));
    let spawn = || {
        Command::new(env!("CARGO_BIN_EXE_gyrostab"))
            .args(args)
            .current_dir(folder.path())
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
    };
    // Another build may be replacing the binary for a moment.
    let mut attempts = 0;
    let mut child = loop {
        match spawn() {
            Ok(child) => break child,
            Err(error) if attempts < 100 => {
                attempts += 1;
                let _ = error;
                thread::sleep(Duration::from_millis(100));
            }
            Err(error) => return Err(fail(format!("cannot start {command_line}: {error}"))),
        }
    };
    let drain = |stream: Option<Box<dyn Read + Send>>| {
        thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut stream) = stream {
                let _ = stream.read_to_end(&mut bytes);
            }
            String::from_utf8_lossy(&bytes).into_owned()
        })
    };
    let stdout = drain(
        child
            .stdout
            .take()
            .map(|s| Box::new(s) as Box<dyn Read + Send>),
    );
    let stderr = drain(
        child
            .stderr
            .take()
            .map(|s| Box::new(s) as Box<dyn Read + Send>),
    );
    let started = Instant::now();
    let mut timed_out = false;
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break status,
            Ok(None) if started.elapsed() > DEADLINE => {
                timed_out = true;
                let _ = child.kill();
                break child
                    .wait()
                    .map_err(|error| fail(format!("cannot wait for {command_line}: {error}")))?;
            }
            Ok(None) => thread::sleep(Duration::from_millis(5)),
            Err(error) => return Err(fail(format!("cannot wait for {command_line}: {error}"))),
        }
    };
    let stdout = stdout.join().unwrap_or_default();
    let stderr = stderr.join().unwrap_or_default();
    let mut written = Vec::new();
    list_files(folder.path(), folder.path(), &mut written);
    written.retain(|name| !files.iter().any(|(input, _)| input.as_ref() == name));
    #[cfg(unix)]
    let signal = std::os::unix::process::ExitStatusExt::signal(&status);
    #[cfg(not(unix))]
    let signal = None;
    Ok(Run {
        command_line,
        elapsed: started.elapsed(),
        status: status.code(),
        signal,
        timed_out,
        stdout,
        stderr,
        written,
    })
}

fn list_files(root: &Path, folder: &Path, out: &mut Vec<String>) {
    let Ok(entries) = std::fs::read_dir(folder) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            list_files(root, &path, out);
        } else if let Ok(relative) = path.strip_prefix(root) {
            out.push(relative.display().to_string());
        }
    }
}

fn shell_words(args: &[String]) -> String {
    args.iter()
        .map(|arg| {
            if !arg.is_empty()
                && arg
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || "-_.,=/+".contains(c))
            {
                arg.clone()
            } else {
                format!("'{}'", arg.replace('\'', "'\\''"))
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// Runs `command --config input.toml --json` on `text`.
fn run_file_command(command: &str, text: &str) -> Result<Run, TestCaseError> {
    let args = [command, "--config", "input.toml", "--json"].map(str::to_owned);
    run_binary(&args, &[("input.toml", text)])
}

impl Run {
    fn describe(&self) -> String {
        let clip = |text: &str| -> String {
            if text.chars().count() > 2000 {
                text.chars().take(2000).collect::<String>() + "…"
            } else {
                text.to_owned()
            }
        };
        format!(
            "{}\n  exit {:?}, signal {:?}{}\n  stderr: {}\n  stdout: {}",
            self.command_line,
            self.status,
            self.signal,
            if self.timed_out {
                format!(", killed after {} s", DEADLINE.as_secs())
            } else {
                String::new()
            },
            clip(&self.stderr),
            clip(&self.stdout)
        )
    }

    /// The exit code, if it is 0, 1 or 2 (a panic exits 101).
    fn code(&self) -> Result<i32, TestCaseError> {
        if self.timed_out {
            return Err(fail(format!("a hang: {}", self.describe())));
        }
        match self.status {
            Some(code @ 0..=2) => Ok(code),
            _ => Err(fail(format!(
                "an exit code other than 0, 1, 2: {}",
                self.describe()
            ))),
        }
    }

    /// What the `error:` line names: the key in backticks, or `(usage)`
    /// for clap's refusals of the command line.
    fn named(&self) -> Option<String> {
        let line = *self.error_lines().first()?;
        let mut parts = line.split('`');
        match (parts.next(), parts.next()) {
            (Some(_), Some(key)) if line.matches('`').count() >= 2 => Some(format!("`{key}`")),
            _ => Some("(usage)".to_owned()),
        }
    }

    /// The cause a failed run gives (the last part of its `error:` line),
    /// its figures left out, to count the kinds of failure.
    fn cause(&self) -> String {
        let line = self.error_lines().first().copied().unwrap_or_default();
        let cause = line.rsplit(": ").next().unwrap_or_default();
        cause
            .chars()
            .take(60)
            .map(|c| if c.is_ascii_digit() { '#' } else { c })
            .collect()
    }

    fn error_lines(&self) -> Vec<&str> {
        self.stderr
            .lines()
            .filter(|line| line.starts_with("error:"))
            .collect()
    }

    /// Checks a refusal: exit 2, nothing on standard output and no files,
    /// one `error:` line naming `key` (or some key, option or argument).
    fn expect_refusal(&self, key: Option<&str>) -> Result<(), TestCaseError> {
        let code = self.code()?;
        if code != 2 {
            return Err(fail(format!(
                "expected a refusal (exit 2): {}",
                self.describe()
            )));
        }
        self.check_refusal(key)
    }

    fn check_refusal(&self, key: Option<&str>) -> Result<(), TestCaseError> {
        let lines = self.error_lines();
        let [line] = lines.as_slice() else {
            return Err(fail(format!(
                "exit 2 without exactly one `error:` line: {}",
                self.describe()
            )));
        };
        let names = match key {
            Some(key) => line.contains(&format!("`{key}`")),
            // A field in backticks, or clap's quoted option or argument
            // (clap lists missing options on the lines after).
            None => {
                let from_line = &self.stderr[self.stderr.find(line).unwrap_or(0)..];
                line.contains('`') || line.contains('\'') || from_line.contains("  --")
            }
        };
        if !names {
            return Err(fail(format!(
                "the error does not name {}: {}",
                key.map_or("a key or option".to_owned(), |key| format!("`{key}`")),
                self.describe()
            )));
        }
        check_message(line, line)?;
        self.check_no_output()
    }

    fn check_no_output(&self) -> Result<(), TestCaseError> {
        if !self.stdout.is_empty() || !self.written.is_empty() {
            return Err(fail(format!(
                "a failed command printed or wrote results (files {:?}): {}",
                self.written,
                self.describe()
            )));
        }
        Ok(())
    }

    /// Checks any outcome: exit 2 as a refusal, 1 as a failed run (one
    /// `error:` line, no results), 0 as results in which every number is
    /// finite (with `--json`, no `null` but where `nullable` allows one).
    fn expect_result(&self, nullable: NullPolicy) -> Result<i32, TestCaseError> {
        let code = self.code()?;
        match code {
            2 => self.check_refusal(None)?,
            1 => {
                let lines = self.error_lines();
                if lines.len() != 1 {
                    return Err(fail(format!(
                        "exit 1 without exactly one `error:` line: {}",
                        self.describe()
                    )));
                }
                // A file that cannot be written leaves the ones before it
                // (docs/cli.md); a failed run leaves nothing.
                if !lines[0].starts_with("error: cannot write") {
                    self.check_no_output()?;
                }
            }
            _ => {
                let help = self.command_line.contains("--help");
                if self.command_line.contains("--json") && !help {
                    let document = self.json()?;
                    let mut nulls = Vec::new();
                    find_nulls(&document, "", &mut nulls);
                    nulls.retain(|path| !nullable(&document, path));
                    if !nulls.is_empty() {
                        return Err(fail(format!(
                            "null (a non-finite or missing number) at {nulls:?}: {}",
                            self.describe()
                        )));
                    }
                } else if let Some(token) = non_finite_token(&self.stdout) {
                    return Err(fail(format!(
                        "`{token}` printed as a result: {}",
                        self.describe()
                    )));
                }
            }
        }
        Ok(code)
    }

    fn json(&self) -> Result<Json, TestCaseError> {
        serde_json::from_str(&self.stdout).map_err(|error| {
            fail(format!(
                "standard output is not one JSON document ({error}): {}",
                self.describe()
            ))
        })
    }
}

/// The paths of the `null`s in `value` (array elements as `[]`).
fn find_nulls(value: &Json, path: &str, out: &mut Vec<String>) {
    match value {
        Json::Null => out.push(path.to_owned()),
        Json::Array(items) => {
            for item in items {
                find_nulls(item, &format!("{path}[]"), out);
            }
        }
        Json::Object(fields) => {
            for (name, field) in fields {
                let inner = if path.is_empty() {
                    name.clone()
                } else {
                    format!("{path}.{name}")
                };
                find_nulls(field, &inner, out);
            }
        }
        _ => {}
    }
}

/// A word of `text` that spells a non-finite number, if any.
fn non_finite_token(text: &str) -> Option<String> {
    text.split(|c: char| !c.is_alphanumeric())
        .find(|word| ["nan", "inf", "infinity"].contains(&word.to_ascii_lowercase().as_str()))
        .map(str::to_owned)
}

// ------------------------------------------------------- command lines

/// An input file of a command line's folder: its name and text.
type InputText = (&'static str, &'static str);

/// A `--config FILE` option (or none) and the files it needs.
type ConfigOption = (Vec<String>, Vec<InputText>);

/// A command line and the files its folder holds.
#[derive(Clone)]
struct CommandLine {
    args: Vec<String>,
    files: Vec<InputText>,
}

impl fmt::Debug for CommandLine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "gyrostab {}", shell_words(&self.args))?;
        for (name, _) in &self.files {
            write!(f, " [{name}]")?;
        }
        Ok(())
    }
}

/// A short irregular-sea scenario: every accepted command line on it
/// finishes quickly.
const SHORT_SCENARIO: InputText = (
    "short.toml",
    "duration_s = 2.0\n\n[sea]\nkind = \"wmo\"\nwmo_code = 3\ncomponents = 64\n",
);

/// A calm-water decay (no random phases: `--seed` does not apply).
const CALM_SCENARIO: InputText = (
    "calm.toml",
    "duration_s = 2.0\ninitial_roll_deg = 5.0\n\n[sea]\nkind = \"calm\"\n",
);

/// A design case small enough to optimise in a fraction of a second: one
/// short sea, a colony of four, a tiny budget, no front.
const SMALL_DESIGN: InputText = (
    "design.toml",
    "duration_s = 5.0\n\n[[seas]]\nkind = \"bretschneider\"\nsignificant_height_m = 1.0\n\
     peak_period_s = 4.0\ncomponents = 64\n\n[study]\npopulation = 4\nevaluations_per_run = 16\n\
     restarts = 1\nfront_evaluations = 0\narchive = 4\n",
);

/// Texts of real numbers: plausible ones, and the spellings of the ends of
/// `f64`, of non-finite numbers and of no number.
fn real_text(lower: f64, upper: f64) -> BoxedStrategy<String> {
    prop_oneof![
        3 => (lower..=upper).prop_map(|x| format!("{x}")),
        2 => prop::sample::select(vec![
            "0", "-0", "nan", "NaN", "-nan", "inf", "-inf", "infinity", "+inf", "1e400",
            "-1e400", "1e-400", "1e300", "-1e300", "1e-300", "5e-324", "2.2250738585072014e-308",
            "1.7976931348623157e308", "-1", "abc", "", " 2", "0x10", "1e", ".", "1.5.2",
        ])
        .prop_map(str::to_owned),
    ]
    .boxed()
}

/// Texts of counts: `small` (valid and cheap) ones, the ends of `u64`,
/// past them, negative and not numbers.
fn count_text(small: std::ops::RangeInclusive<u64>) -> BoxedStrategy<String> {
    prop_oneof![
        2 => small.prop_map(|n| n.to_string()),
        2 => prop::sample::select(vec![
            "0", "1000001", "5000001", "18446744073709551615", "18446744073709551614",
            "18446744073709551616", "99999999999999999999999", "-1", "", "abc", "1e3", "+2",
            " 2", "0x10",
        ])
        .prop_map(str::to_owned),
    ]
    .boxed()
}

/// Texts of a seed: any `u64`, or not one.
fn seed_text() -> BoxedStrategy<String> {
    prop_oneof![
        3 => any::<u64>().prop_map(|n| n.to_string()),
        1 => count_text(0..=3),
    ]
    .boxed()
}

/// `values` joined by commas, as a list option takes them.
fn list_text(item: BoxedStrategy<String>) -> BoxedStrategy<String> {
    prop::collection::vec(item, 1..=3)
        .prop_map(|items| items.join(","))
        .boxed()
}

/// `option value` with probability `p`.
fn maybe(p: f64, option: &'static str, value: BoxedStrategy<String>) -> BoxedStrategy<Vec<String>> {
    if p >= 1.0 {
        return value
            .prop_map(move |value| vec![option.to_owned(), value])
            .boxed();
    }
    prop::option::weighted(p, value)
        .prop_map(move |value| match value {
            Some(value) => vec![option.to_owned(), value],
            None => Vec::new(),
        })
        .boxed()
}

/// `flag` with probability `p`.
fn flag(p: f64, flag: &'static str) -> BoxedStrategy<Vec<String>> {
    prop::bool::weighted(p)
        .prop_map(move |on| {
            if on {
                vec![flag.to_owned()]
            } else {
                Vec::new()
            }
        })
        .boxed()
}

/// Rarely: help, an unknown option, a stray argument, an option without
/// its value.
fn extra() -> BoxedStrategy<Vec<String>> {
    prop_oneof![
        40 => Just(Vec::new()),
        1 => Just(vec!["--help".to_owned()]),
        1 => Just(vec!["--bogus".to_owned()]),
        1 => Just(vec!["stray".to_owned()]),
        1 => Just(vec!["--json=false".to_owned()]),
        1 => Just(vec!["--config".to_owned()]),
    ]
    .boxed()
}

/// The output options every command but `size` takes: `--json` mostly, a
/// CSV folder sometimes.
fn report_options() -> BoxedStrategy<Vec<String>> {
    (
        flag(0.8, "--json"),
        maybe(0.1, "--csv", Just("csv".to_owned()).boxed()),
    )
        .prop_map(|(json, csv)| [json, csv].concat())
        .boxed()
}

/// A scenario file option: the short one, the calm one, or none (the
/// built-in scenario), at these weights.
fn scenario_option(short: u32, calm: u32, none: u32) -> BoxedStrategy<ConfigOption> {
    let with = |file: InputText| (vec!["--config".to_owned(), file.0.to_owned()], vec![file]);
    prop_oneof![
        short => Just(with(SHORT_SCENARIO)),
        calm => Just(with(CALM_SCENARIO)),
        none => Just((Vec::new(), Vec::new())),
    ]
    .boxed()
}

fn command_line(
    command: &'static str,
    parts: Vec<BoxedStrategy<Vec<String>>>,
    files: BoxedStrategy<ConfigOption>,
) -> BoxedStrategy<CommandLine> {
    (files, parts)
        .prop_map(move |((config, files), parts)| {
            let mut args = vec![command.to_owned()];
            args.extend(config);
            args.extend(parts.into_iter().flatten());
            CommandLine { args, files }
        })
        .boxed()
}

/// `sweep` over few points and seeds (many are refused): short runs.
fn sweep_line() -> BoxedStrategy<CommandLine> {
    let sea_state = prop_oneof![
        4 => (1u8..=5).prop_map(|code| code.to_string()),
        1 => prop::sample::select(vec!["0", "6", "8", "9", "255", "256", "-1", "x", ""])
            .prop_map(str::to_owned),
    ]
    .boxed();
    command_line(
        "sweep",
        vec![
            maybe(0.7, "--seeds", count_text(1..=3)),
            maybe(0.5, "--rpm", list_text(real_text(100.0, 20_000.0))),
            maybe(0.4, "--damping", list_text(real_text(0.0, 500.0))),
            // Without `--sea-states`, all five.
            maybe(0.85, "--sea-states", list_text(sea_state)),
            flag(0.3, "--fetch-limited"),
            report_options(),
            maybe(0.05, "--out", Just("plots".to_owned()).boxed()),
            extra(),
        ],
        scenario_option(17, 2, 1),
    )
}

/// `spectrum` by height and period, by sea state, from a file, or from
/// clashing options.
fn spectrum_line() -> BoxedStrategy<CommandLine> {
    let sea_state = prop_oneof![
        3 => (1u8..=8).prop_map(|code| code.to_string()),
        1 => prop::sample::select(vec!["0", "9", "255", "256", "-1", "x", ""])
            .prop_map(str::to_owned),
    ]
    .boxed();
    let by_height = (
        maybe(0.95, "--hs", real_text(0.05, 8.0)),
        maybe(0.95, "--tp", real_text(2.0, 20.0)),
        maybe(0.5, "--gamma", real_text(1.0, 20.0)),
    )
        .prop_map(|(hs, tp, gamma)| [hs, tp, gamma].concat());
    let by_state = (
        maybe(1.0, "--sea-state", sea_state.clone()),
        flag(0.3, "--fetch-limited"),
    )
        .prop_map(|(state, fetch)| [state, fetch].concat());
    let clash = (
        maybe(0.5, "--hs", real_text(0.05, 8.0)),
        maybe(0.5, "--tp", real_text(2.0, 20.0)),
        maybe(0.5, "--gamma", real_text(1.0, 20.0)),
        maybe(0.5, "--sea-state", sea_state),
        flag(0.5, "--fetch-limited"),
    )
        .prop_map(|(hs, tp, gamma, state, fetch)| [hs, tp, gamma, state, fetch].concat());
    let mode = prop_oneof![
        4 => by_height,
        3 => by_state,
        1 => Just(Vec::new()),
        2 => clash,
    ]
    .boxed();
    let plots = prop_oneof![
        6 => Just(vec!["--no-plots".to_owned()]),
        1 => Just(vec!["--out".to_owned(), "plots".to_owned()]),
    ]
    .boxed();
    command_line(
        "spectrum",
        vec![
            mode,
            maybe(0.4, "--cutoff", real_text(1.0, 60.0)),
            plots,
            report_options(),
            extra(),
        ],
        scenario_option(2, 1, 7),
    )
}

/// `simulate` of a short file or the built-in scenario with any seed.
fn simulate_line() -> BoxedStrategy<CommandLine> {
    command_line(
        "simulate",
        vec![
            maybe(0.7, "--seed", seed_text()),
            report_options(),
            maybe(0.05, "--out", Just("plots".to_owned()).boxed()),
            extra(),
        ],
        scenario_option(14, 3, 3),
    )
}

/// The small design file, always: the built-in case is a real study.
fn design_option() -> BoxedStrategy<ConfigOption> {
    Just((
        vec!["--config".to_owned(), SMALL_DESIGN.0.to_owned()],
        vec![SMALL_DESIGN],
    ))
    .boxed()
}

/// `optimize` of the small design with budgets that are tiny or refused.
fn optimize_line() -> BoxedStrategy<CommandLine> {
    let plots = prop_oneof![
        9 => Just(vec!["--no-plots".to_owned()]),
        1 => Just(vec!["--out".to_owned(), "plots".to_owned()]),
    ]
    .boxed();
    command_line(
        "optimize",
        vec![
            maybe(0.5, "--seed", seed_text()),
            maybe(0.8, "--evaluations", count_text(1..=48)),
            plots,
            report_options(),
            extra(),
        ],
        design_option(),
    )
}

/// `size` of the small design with any target and budgets that are tiny
/// or refused.
fn size_line() -> BoxedStrategy<CommandLine> {
    command_line(
        "size",
        vec![
            maybe(0.8, "--target", real_text(0.05, 0.95)),
            maybe(0.9, "--evaluations", count_text(1..=64)),
            maybe(0.5, "--seed", seed_text()),
            flag(0.8, "--json"),
            extra(),
        ],
        design_option(),
    )
}

/// Runs a command line as a subprocess: it exits 0, 1 or 2 within the
/// deadline, as [`Run::expect_result`] checks.
fn command_property(
    nullable: NullPolicy,
) -> impl Fn(CommandLine, &Tally) -> Result<(), TestCaseError> {
    move |line, tally| {
        let run = run_binary(&line.args, &line.files)?;
        tally.timed(run.elapsed, || run.command_line.clone());
        let code = run.expect_result(nullable)?;
        tally.add(match (code, run.named()) {
            (2, Some(named)) => format!("exit 2 {named}"),
            (1, _) => format!("exit 1 ({})", run.cause()),
            _ => format!("exit {code}"),
        });
        Ok(())
    }
}

#[test]
fn sweep_options_give_a_result_or_name_the_option() {
    check(
        "sweep options",
        0x5EE9_0001,
        sweep_line(),
        command_property(sweep_nulls),
    );
}

#[test]
fn spectrum_options_give_a_result_or_name_the_option() {
    check(
        "spectrum options",
        0x5EC7_0002,
        spectrum_line(),
        command_property(spectrum_nulls),
    );
}

#[test]
fn simulate_options_give_a_result_or_name_the_option() {
    check(
        "simulate options",
        0x5107_0003,
        simulate_line(),
        command_property(scenario_nulls),
    );
}

#[test]
fn optimize_options_give_a_result_or_name_the_option() {
    check(
        "optimize options",
        0x0971_0004,
        optimize_line(),
        command_property(optimize_nulls),
    );
}

#[test]
fn size_options_give_a_result_or_name_the_option() {
    check(
        "size options",
        0x5123_0005,
        size_line(),
        command_property(size_nulls),
    );
}

// ------------------------------------------------------ hydrodynamics

/// The built-in boat's WAMIT files, as Capytaine's exporter wrote them
/// (the radiating mode first): one base the corruptions start from.
const JH750_FILES: [&str; 3] = [
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../gyrostab-hydro/data/jh750/jh750.1"
    )),
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../gyrostab-hydro/data/jh750/jh750.3"
    )),
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../gyrostab-hydro/data/jh750/jh750.hst"
    )),
];

/// The extensions of a database's files, in the order of [`JH750_FILES`].
const WAMIT_EXTENSIONS: [&str; 3] = [".1", ".3", ".hst"];

/// The name (without extension) the case's files are written under.
const WAMIT_BASE: &str = "boat";

/// A small database of plausible coefficients (non-dimensional, as the
/// files hold them): A44 = a∞ + c/(1 + ω²), B̄44 = b ω e^{−ω/2}, or, when
/// `constant`, A44 = a∞ and B44 = 0 at every period (no memory to fit).
#[derive(Debug, Clone)]
struct SmallDatabase {
    /// Periods, s, in the order written (not sorted).
    periods: Vec<f64>,
    /// Sway beside roll (the coupled pair), or roll alone.
    sway: bool,
    added_infinite: f64,
    added_rise: f64,
    damping_scale: f64,
    constant: bool,
    /// The PER = −1 and PER = 0 rows.
    limit_rows: (bool, bool),
    headings_deg: Vec<f64>,
    /// Roll excitation scale, non-dimensional.
    excitation_scale: f64,
    stiffness: f64,
    /// Numbers run together where a sign separates them (fixed-width
    /// Fortran columns), else tab- and space-separated.
    run_together: bool,
}

impl SmallDatabase {
    fn added(&self, omega: f64) -> f64 {
        if self.constant {
            self.added_infinite
        } else {
            self.added_infinite + self.added_rise / (1.0 + omega * omega)
        }
    }

    fn damping(&self, omega: f64) -> f64 {
        if self.constant {
            0.0
        } else {
            self.damping_scale * omega * (-omega / 2.0).exp()
        }
    }

    /// One row of numbers, the integers among them as integers.
    fn row(&self, numbers: &[f64], integers: &[usize]) -> String {
        let mut line = String::new();
        for (column, value) in numbers.iter().enumerate() {
            let text = if integers.contains(&column) {
                format!("{value:>5}")
            } else {
                format!("{value:.7E}")
            };
            if column > 0 && !(self.run_together && text.starts_with('-')) {
                line.push_str(if column % 2 == 0 { "\t" } else { "  " });
            }
            line.push_str(&text);
        }
        line.push('\n');
        line
    }

    /// The `.1`, `.3` and `.hst` texts.
    fn files(&self) -> [String; 3] {
        let modes: &[f64] = if self.sway { &[2.0, 4.0] } else { &[4.0] };
        // The sway entries of the pair, relative to roll's.
        // (Modes are whole numbers, 2 or 4.)
        let is_roll = |mode: f64| (mode - 4.0).abs() < 0.5;
        let share = |i: f64, j: f64| match (is_roll(i), is_roll(j)) {
            (true, true) => 1.0,
            (false, false) => 3.0,
            _ => -0.4,
        };
        let mut radiation = String::new();
        let limits = [
            (self.limit_rows.0, -1.0, self.added(0.0)),
            (self.limit_rows.1, 0.0, self.added_infinite),
        ];
        for (present, period, added) in limits {
            for &i in modes.iter().filter(|_| present) {
                for &j in modes {
                    radiation += &self.row(&[period, i, j, share(i, j) * added], &[1, 2]);
                }
            }
        }
        for &period in &self.periods {
            let omega = std::f64::consts::TAU / period;
            for &i in modes {
                for &j in modes {
                    let (a, b) = (self.added(omega), self.damping(omega));
                    radiation +=
                        &self.row(&[period, i, j, share(i, j) * a, share(i, j) * b], &[2, 1]);
                }
            }
        }
        let mut excitation = String::new();
        for &heading in &self.headings_deg {
            for &period in &self.periods {
                let omega = std::f64::consts::TAU / period;
                for &mode in modes {
                    let size = self.excitation_scale
                        * share(mode, 4.0).abs()
                        * heading.to_radians().sin().abs().max(1e-3)
                        / (1.0 + omega * omega);
                    let phase: f64 = 90.0 - 10.0 * omega;
                    let (re, im) = (
                        size * phase.to_radians().cos(),
                        size * phase.to_radians().sin(),
                    );
                    excitation += &self.row(&[period, heading, mode, size, phase, re, im], &[2]);
                }
            }
        }
        let stiffness = self.row(&[3.0, 3.0, 4.0 * self.stiffness], &[0, 1])
            + &self.row(&[4.0, 4.0, self.stiffness], &[0, 1]);
        [radiation, excitation, stiffness]
    }
}

fn small_database() -> impl Strategy<Value = SmallDatabase> {
    let periods = (
        prop_oneof![8 => 6usize..=16, 1 => 1usize..=5],
        0.6f64..3.0,
        4.0f64..40.0,
        any::<bool>(),
    )
        .prop_map(|(count, shortest, longest, reversed)| {
            let mut periods: Vec<f64> = (0..count)
                .map(|k| {
                    let fraction = k as f64 / (count.max(2) - 1) as f64;
                    shortest * (longest / shortest).powf(fraction)
                })
                .collect();
            if reversed {
                periods.reverse();
            }
            periods
        });
    let headings = prop::sample::subsequence(
        vec![0.0, 30.0, 45.0, 60.0, 90.0, 120.0, 150.0, 180.0],
        1..=5,
    );
    (
        periods,
        any::<bool>(),
        (
            0.02f64..2.0,
            0.0f64..1.0,
            0.0f64..0.5,
            prop::bool::weighted(0.1),
        ),
        (prop::bool::weighted(0.8), prop::bool::weighted(0.8)),
        headings,
        0.01f64..2.0,
        0.01f64..5.0,
        prop::bool::weighted(0.3),
    )
        .prop_map(
            |(
                periods,
                sway,
                (added_infinite, added_rise, damping_scale, constant),
                limit_rows,
                headings_deg,
                excitation_scale,
                stiffness,
                run_together,
            )| SmallDatabase {
                periods,
                sway,
                added_infinite,
                added_rise,
                damping_scale,
                constant,
                limit_rows,
                headings_deg,
                excitation_scale,
                stiffness,
                run_together,
            },
        )
}

/// What a case's files start from.
#[derive(Debug, Clone)]
enum WamitBase {
    /// The built-in boat's files.
    BuiltIn,
    Small(SmallDatabase),
}

/// Tokens that replace a number: the non-finite spellings, the ends of
/// `f64`, numbers past them, wrong modes and periods, no number.
const WAMIT_TOKENS: [&str; 30] = [
    "nan",
    "NaN",
    "-nan",
    "inf",
    "-Infinity",
    "1e308",
    "-1e308",
    "1.7976931348623157E+308",
    "1D+300",
    "-9.9e307",
    "1e400",
    "1e-320",
    "5e-324",
    "0",
    "-0",
    "-1",
    "-1.0",
    "0.0",
    "4.5",
    "99",
    "100",
    "3",
    "7",
    "1e15",
    "x",
    "--1",
    "1.0.0",
    "0x10",
    "1e",
    "+",
];

/// A corruption of one file.
#[derive(Debug, Clone)]
enum Corruption {
    /// The line cut after some of its characters.
    TruncateLine(prop::sample::Index, prop::sample::Index),
    /// A number replaced by one of [`WAMIT_TOKENS`].
    ReplaceToken(prop::sample::Index, prop::sample::Index, &'static str),
    /// A column dropped from a line.
    DropToken(prop::sample::Index, prop::sample::Index),
    /// A column added to a line.
    AddToken(prop::sample::Index, &'static str),
    DeleteLine(prop::sample::Index),
    DuplicateLine(prop::sample::Index),
    SwapLines(prop::sample::Index, prop::sample::Index),
    /// Every row of one period (or, in a `.hst`, of one `I`) deleted.
    DeletePeriod(prop::sample::Index),
    /// Bytes inserted anywhere: invalid UTF-8, NUL, control characters.
    Junk(prop::sample::Index, Vec<u8>),
    /// The file cut at a byte.
    TruncateFile(prop::sample::Index),
    Empty,
    /// Windows line ends.
    CrLf,
    /// Every number multiplied by a huge or tiny factor (written as a new
    /// exponent).
    Exponent(i32),
}

fn corruption() -> impl Strategy<Value = Corruption> {
    use prop::sample::Index;
    prop_oneof![
        3 => (any::<Index>(), any::<Index>()).prop_map(|(l, k)| Corruption::TruncateLine(l, k)),
        6 => (any::<Index>(), any::<Index>(), prop::sample::select(WAMIT_TOKENS.to_vec()))
            .prop_map(|(l, t, w)| Corruption::ReplaceToken(l, t, w)),
        2 => (any::<Index>(), any::<Index>()).prop_map(|(l, t)| Corruption::DropToken(l, t)),
        2 => (any::<Index>(), prop::sample::select(WAMIT_TOKENS.to_vec()))
            .prop_map(|(l, w)| Corruption::AddToken(l, w)),
        2 => any::<Index>().prop_map(Corruption::DeleteLine),
        2 => any::<Index>().prop_map(Corruption::DuplicateLine),
        1 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Corruption::SwapLines(a, b)),
        3 => any::<Index>().prop_map(Corruption::DeletePeriod),
        2 => (any::<Index>(), prop::collection::vec(any::<u8>(), 1..16))
            .prop_map(|(at, bytes)| Corruption::Junk(at, bytes)),
        1 => any::<Index>().prop_map(Corruption::TruncateFile),
        1 => Just(Corruption::Empty),
        1 => Just(Corruption::CrLf),
        1 => prop::sample::select(vec![-330, -300, -30, 30, 300, 330]).prop_map(Corruption::Exponent),
    ]
}

/// The spans of a line's whitespace-separated tokens.
fn token_spans(line: &[u8]) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut start = None;
    for (index, byte) in line.iter().enumerate() {
        match (byte.is_ascii_whitespace(), start) {
            (false, None) => start = Some(index),
            (true, Some(from)) => {
                spans.push((from, index));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(from) = start {
        spans.push((from, line.len()));
    }
    spans
}

impl Corruption {
    fn apply(&self, content: &mut Vec<u8>) {
        let mut lines: Vec<Vec<u8>> = content.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
        // The lines that hold something (the last, after the final line
        // end, is empty).
        let filled: Vec<usize> = (0..lines.len())
            .filter(|&k| !token_spans(&lines[k]).is_empty())
            .collect();
        let pick = |index: &prop::sample::Index| {
            (!filled.is_empty()).then(|| filled[index.index(filled.len())])
        };
        match self {
            Corruption::TruncateLine(line, keep) => {
                if let Some(k) = pick(line) {
                    let length = keep.index(lines[k].len().max(1));
                    lines[k].truncate(length);
                }
            }
            Corruption::ReplaceToken(line, token, with) => {
                if let Some(k) = pick(line) {
                    let spans = token_spans(&lines[k]);
                    let (from, to) = spans[token.index(spans.len())];
                    lines[k].splice(from..to, with.bytes());
                }
            }
            Corruption::DropToken(line, token) => {
                if let Some(k) = pick(line) {
                    let spans = token_spans(&lines[k]);
                    let (from, to) = spans[token.index(spans.len())];
                    lines[k].drain(from..to);
                }
            }
            Corruption::AddToken(line, with) => {
                if let Some(k) = pick(line) {
                    lines[k].push(b' ');
                    lines[k].extend(with.bytes());
                }
            }
            Corruption::DeleteLine(line) => {
                if let Some(k) = pick(line) {
                    lines.remove(k);
                }
            }
            Corruption::DuplicateLine(line) => {
                if let Some(k) = pick(line) {
                    let copy = lines[k].clone();
                    lines.insert(k + 1, copy);
                }
            }
            Corruption::SwapLines(a, b) => {
                if let (Some(a), Some(b)) = (pick(a), pick(b)) {
                    lines.swap(a, b);
                }
            }
            Corruption::DeletePeriod(which) => {
                let first = |line: &Vec<u8>| {
                    token_spans(line)
                        .first()
                        .map(|&(from, to)| line[from..to].to_vec())
                };
                let mut periods: Vec<Vec<u8>> = Vec::new();
                for line in &lines {
                    if let Some(period) = first(line) {
                        if !periods.contains(&period) {
                            periods.push(period);
                        }
                    }
                }
                if !periods.is_empty() {
                    let period = periods[which.index(periods.len())].clone();
                    lines.retain(|line| first(line).as_ref() != Some(&period));
                }
            }
            Corruption::Junk(at, bytes) => {
                let mut joined = lines.join(&b'\n');
                let position = at.index(joined.len() + 1);
                joined.splice(position..position, bytes.iter().copied());
                *content = joined;
                return;
            }
            Corruption::TruncateFile(at) => {
                let mut joined = lines.join(&b'\n');
                joined.truncate(at.index(joined.len().max(1)));
                *content = joined;
                return;
            }
            Corruption::Empty => lines.clear(),
            Corruption::CrLf => {
                for line in &mut lines {
                    line.push(b'\r');
                }
            }
            Corruption::Exponent(shift) => {
                for line in &mut lines {
                    let mut out = Vec::with_capacity(line.len() + 16);
                    for (column, &(from, to)) in token_spans(line).iter().enumerate() {
                        if column > 0 {
                            out.push(b' ');
                        }
                        let token = &line[from..to];
                        // The integer columns (modes) are left alone.
                        if token.contains(&b'.') {
                            out.extend(token);
                            out.extend(format!("E{shift}").bytes());
                        } else {
                            out.extend(token);
                        }
                    }
                    *line = out;
                }
            }
        }
        *content = lines.join(&b'\n');
    }
}

/// A `hydrodynamics` command line and the WAMIT files of its folder.
#[derive(Clone)]
struct HydrodynamicsCase {
    args: Vec<String>,
    base: WamitBase,
    /// Which of `.1`, `.3`, `.hst` are written.
    present: [bool; 3],
    /// Per file (an index of [`WAMIT_EXTENSIONS`]), what was done to it.
    corruptions: Vec<(usize, Corruption)>,
}

impl fmt::Debug for HydrodynamicsCase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "gyrostab {}", shell_words(&self.args))?;
        for (present, extension) in self.present.iter().zip(WAMIT_EXTENSIONS) {
            if *present {
                write!(f, " [{WAMIT_BASE}{extension}]")?;
            }
        }
        write!(f, " from {:?}", self.base)?;
        for (file, corruption) in &self.corruptions {
            write!(
                f,
                "; {WAMIT_BASE}{}: {corruption:?}",
                WAMIT_EXTENSIONS[*file]
            )?;
        }
        Ok(())
    }
}

impl HydrodynamicsCase {
    /// The files written, corrupted.
    fn files(&self) -> Vec<(String, Vec<u8>)> {
        let texts = match &self.base {
            WamitBase::BuiltIn => JH750_FILES.map(str::to_owned),
            WamitBase::Small(database) => database.files(),
        };
        texts
            .into_iter()
            .enumerate()
            .filter(|(index, _)| self.present[*index])
            .map(|(index, text)| {
                let mut content = text.into_bytes();
                for (_, corruption) in self.corruptions.iter().filter(|(file, _)| *file == index) {
                    corruption.apply(&mut content);
                }
                (format!("{WAMIT_BASE}{}", WAMIT_EXTENSIONS[index]), content)
            })
            .collect()
    }

    fn corrupted(&self) -> bool {
        self.corruptions.iter().any(|(file, _)| self.present[*file])
    }
}

/// `hydrodynamics` of a random, often corrupted, WAMIT file set, with
/// random options.
fn hydrodynamics_case() -> impl Strategy<Value = HydrodynamicsCase> {
    let base = prop_oneof![
        1 => Just(WamitBase::BuiltIn),
        2 => small_database().prop_map(WamitBase::Small),
    ];
    let present = (
        prop::bool::weighted(0.95),
        prop::bool::weighted(0.7),
        prop::bool::weighted(0.7),
    )
        .prop_map(|(radiation, excitation, stiffness)| [radiation, excitation, stiffness]);
    let corruptions = prop_oneof![
        1 => Just(Vec::new()),
        4 => prop::collection::vec((0usize..3, corruption()), 1..=3),
    ];
    let database = prop_oneof![
        40 => Just(WAMIT_BASE.to_owned()),
        1 => Just("missing".to_owned()),
        1 => Just(format!("{WAMIT_BASE}.1")),
        1 => Just(".".to_owned()),
        1 => Just(String::new()),
    ]
    .boxed();
    let plots = prop_oneof![
        9 => Just(vec!["--no-plots".to_owned()]),
        1 => Just(vec!["--out".to_owned(), "plots".to_owned()]),
    ]
    .boxed();
    let options = vec![
        maybe(0.95, "--database", database),
        flag(0.5, "--radiating-mode-first"),
        maybe(0.2, "--ulen", real_text(0.2, 5.0)),
        maybe(0.1, "--density", real_text(900.0, 1100.0)),
        maybe(0.1, "--gravity", real_text(9.0, 10.0)),
        maybe(0.2, "--max-order", count_text(2..=10)),
        maybe(0.2, "--tolerance", real_text(0.001, 0.3)),
        plots,
        report_options(),
        extra(),
    ];
    (base, present, corruptions, options).prop_map(|(base, present, corruptions, options)| {
        let mut args = vec!["hydrodynamics".to_owned()];
        args.extend(options.into_iter().flatten());
        HydrodynamicsCase {
            args,
            base,
            present,
            corruptions,
        }
    })
}

/// `hydrodynamics`'s: what the database does not hold (A44(0), A44(∞),
/// C44, the excitation, beam seas outside its headings), and the fit or
/// the constant coefficients, one of which is there.
fn hydrodynamics_nulls(document: &Json, path: &str) -> bool {
    let no_fit = document["fit"].is_null();
    match path {
        "added_inertia_zero_kg_m2"
        | "added_inertia_infinite_kg_m2"
        | "roll_stiffness_n_m_per_rad"
        | "excitation"
        | "frequencies[].beam_excitation_n_m_per_m"
        | "frequencies[].beam_excitation_phase_deg" => true,
        "fit" => !document["constant_coefficients"].is_null(),
        "constant_coefficients" => !no_fit,
        "retardation[].model_n_m_per_rad" => no_fit,
        _ => false,
    }
}

/// Every `hydrodynamics` command line on every WAMIT file set gives the
/// tables or an error naming the option, or the file and its line, and
/// writes nothing when it refuses.
#[test]
fn hydrodynamics_files_and_options_give_a_result_or_name_the_file() {
    check(
        "hydrodynamics",
        0x4D7D_0006,
        hydrodynamics_case(),
        |case, tally| {
            let files = case.files();
            let run = run_binary(&case.args, &files)?;
            tally.timed(run.elapsed, || format!("{case:?}"));
            let code = run.expect_result(hydrodynamics_nulls)?;
            let line = run
                .error_lines()
                .first()
                .copied()
                .unwrap_or_default()
                .to_owned();
            // A file's error names the file, and its line when one line is
            // at fault.
            let names_file = WAMIT_EXTENSIONS
                .iter()
                .any(|extension| line.contains(&format!("{WAMIT_BASE}{extension}")));
            let outcome = match code {
                2 if names_file => {
                    let at_line = if line.contains(", line ") {
                        "line"
                    } else {
                        "file"
                    };
                    format!("exit 2 {at_line}: {}", run.cause())
                }
                2 => format!(
                    "exit 2 {}: {}",
                    run.named().unwrap_or_default(),
                    run.cause()
                ),
                1 => format!("exit 1 ({})", run.cause()),
                _ if case.corrupted() => "exit 0 corrupted".to_owned(),
                _ => "exit 0".to_owned(),
            };
            tally.add(outcome);
            Ok(())
        },
    );
}
