//! The command line: subcommands and their options (clap).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

/// Gyroscopic roll stabilisers: how much roll does this gyro take out, in
/// this sea?
#[derive(Debug, Parser)]
#[command(name = "gyrostab", version)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// The seed paper's experiments on the 7.5 m boat with its double gyro
    /// at 6000 rpm, beside the paper's numbers, with plots.
    Reproduce(ReproduceArgs),
    /// One scenario (a TOML file, or the built-in one), gyros off and on.
    Simulate(SimulateArgs),
    /// A scenario over sea states, rotor speeds and dampings, in parallel.
    Sweep(SweepArgs),
    /// A wave spectrum's moments and periods, and a plot.
    Spectrum(SpectrumArgs),
    /// Optimise the stabiliser (rotor geometry, speed, precession damping)
    /// for a vessel and its design seas: the paper's Table 2, the chosen
    /// design and the Pareto front.
    Optimize(OptimizeArgs),
    /// The lightest rotor that reaches a target roll reduction, beside the
    /// rule of thumb of commercial units.
    Size(SizeArgs),
    /// A hull's upright hydrostatics, hydrostatic table, large-angle GZ
    /// curve and IMO 2008 IS Code criteria at a loading condition, with a
    /// plot of the curve.
    Hydrostatics(HydrostaticsArgs),
    /// A hydrodynamic database of roll (WAMIT files, or the built-in
    /// boat's): A44(ω), B44(ω), the excitation RAO per heading and the
    /// fitted radiation-memory model, with plots.
    Hydrodynamics(HydrodynamicsArgs),
    /// The share of the time the roll meets its criteria over a wave
    /// climate, headings and speeds, gyros off and on, with the time
    /// domain's check of the boundary cells and, with a target, the
    /// lightest catalogue unit.
    Operability(OperabilityArgs),
}

/// `gyrostab operability`.
#[derive(Debug, Clone, Args)]
pub struct OperabilityArgs {
    /// The profile file (TOML); the built-in case (the 7.5 m stand-in in
    /// the North Atlantic) without one.
    #[arg(long, short, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// How results are printed (`--csv DIR`: every case and the limiting
    /// Hs as CSV).
    #[command(flatten)]
    pub report: ReportArgs,
    /// Folder for the plots (PNG and SVG).
    #[arg(long, value_name = "DIR", value_parser = utf8_folder, default_value = "out/operability")]
    pub out: PathBuf,
    /// Write no plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Skip the time-domain checks (frequency domain only).
    #[arg(long)]
    pub no_time_domain: bool,
}

/// How the hull may trim as it heels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TrimArg {
    /// Free trim: LCB stays under LCG at every heel (as stability programs
    /// compute it).
    Free,
    /// Level: the trim stays zero.
    Level,
}

/// `gyrostab hydrostatics`.
#[derive(Debug, Clone, Args)]
pub struct HydrostaticsArgs {
    /// A closed hull mesh: STL (ASCII or binary), WAMIT `.gdf` or Nemoh
    /// `.mar`/`.dat` (metres, x forward, y to port, z up from the
    /// baseline); the built-in 7.5 m hard-chine hull without one.
    #[arg(long, value_name = "FILE")]
    pub hull: Option<PathBuf>,
    /// Displacement mass, kg (the built-in hull: 3000).
    #[arg(long, value_name = "KG", conflicts_with = "draught")]
    pub mass: Option<f64>,
    /// Or the level draught, m above the baseline, whose displacement is
    /// the mass.
    #[arg(long, value_name = "M")]
    pub draught: Option<f64>,
    /// Longitudinal centre of gravity, m (default: the level hull's LCB,
    /// so no trim).
    #[arg(long, value_name = "M")]
    pub lcg: Option<f64>,
    /// Vertical centre of gravity KG above the baseline, m (the built-in
    /// hull: the KG giving GM_T 1.0 m).
    #[arg(long, value_name = "M")]
    pub kg: Option<f64>,
    /// How the hull trims as it heels.
    #[arg(long, value_enum, default_value_t = TrimArg::Free)]
    pub trim: TrimArg,
    /// The GZ curve's last heel, degrees (40 to 180, at 1° steps).
    #[arg(long, value_name = "DEG", default_value_t = 180.0)]
    pub max_heel_deg: f64,
    /// A downflooding point `X,Y,Z` (m, body axes); repeat for more.
    #[arg(long, value_name = "X,Y,Z", value_delimiter = ',', num_args = 3, action = clap::ArgAction::Append, allow_negative_numbers = true)]
    pub downflooding: Vec<f64>,
    /// Water density, kg/m³.
    #[arg(long, value_name = "KG_M3", default_value_t = 1025.0)]
    pub water_density: f64,
    /// How results are printed (`--csv DIR`: the GZ curve and the
    /// hydrostatic table as CSV).
    #[command(flatten)]
    pub report: ReportArgs,
    /// Folder for the plot of the GZ curve (PNG and SVG).
    #[arg(long, value_name = "DIR", value_parser = utf8_folder, default_value = "out/hydrostatics")]
    pub out: PathBuf,
    /// Write no plot.
    #[arg(long)]
    pub no_plots: bool,
}

/// `gyrostab hydrodynamics`.
#[derive(Debug, Clone, Args)]
pub struct HydrodynamicsArgs {
    /// A WAMIT-format database: the path without its extension, reading
    /// `BASE.1` (added mass and damping, required), `BASE.3` (excitation)
    /// and `BASE.hst` (stiffness) if they exist; the built-in 7.5 m boat's
    /// Capytaine database without one. Files written by Capytaine's
    /// `export_dataset(..., format="wamit")` need `--radiating-mode-first`.
    #[arg(long, value_name = "BASE")]
    pub database: Option<PathBuf>,
    /// The files' length scale ULEN, m.
    #[arg(long, value_name = "M", default_value_t = 1.0, requires = "database")]
    pub ulen: f64,
    /// The water density the files are non-dimensional with, kg/m³.
    #[arg(long, value_name = "KG_M3", default_value_t = gyrostab::hydro::SEA_WATER_DENSITY, requires = "database")]
    pub density: f64,
    /// The gravity the files are non-dimensional with, m/s².
    #[arg(long, value_name = "M_S2", default_value_t = gyrostab::hydro::STANDARD_GRAVITY, requires = "database")]
    pub gravity: f64,
    /// The `.1` file's `I` is the radiating mode and `J` the influenced
    /// one (Capytaine 3.0's exporter), the transpose of WAMIT's own order.
    #[arg(long, requires = "database")]
    pub radiating_mode_first: bool,
    /// Highest order of the radiation-memory fit (even, 2 to 10).
    #[arg(long, value_name = "N", default_value_t = gyrostab::hydro::RadiationFitSettings::default().max_order)]
    pub max_order: usize,
    /// Show the roll of the hull free to sway: the database's sway
    /// equation eliminated with this displacement mass, kg (the database's
    /// reference point must be the centre of gravity, as the built-in one's
    /// is); without it, the roll–roll entries alone (the hull held in sway).
    #[arg(long, value_name = "KG")]
    pub free_to_sway: Option<f64>,
    /// Largest fit error accepted, a fraction: the lowest passive order
    /// within it is chosen.
    #[arg(long, value_name = "F", default_value_t = gyrostab::hydro::RadiationFitSettings::default().tolerance)]
    pub tolerance: f64,
    /// How results are printed (`--csv DIR`: the per-frequency table, the
    /// excitation per heading and the retardation function as CSV).
    #[command(flatten)]
    pub report: ReportArgs,
    /// Folder for the plots (PNG and SVG).
    #[arg(long, value_name = "DIR", value_parser = utf8_folder, default_value = "out/hydrodynamics")]
    pub out: PathBuf,
    /// Write no plots.
    #[arg(long)]
    pub no_plots: bool,
}

/// An output folder, which must be UTF-8: its files are listed by name in
/// the JSON output, and a name JSON cannot hold would list paths that do
/// not exist. clap refuses a non-UTF-8 argument to a `&str` parser with
/// exit code 2.
fn utf8_folder(folder: &str) -> Result<PathBuf, String> {
    if folder.is_empty() {
        return Err("the folder name is empty".to_owned());
    }
    Ok(PathBuf::from(folder))
}

/// How results are printed.
#[derive(Debug, Clone, Args)]
pub struct ReportArgs {
    /// Print one JSON document on standard output instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Write the time series (for `spectrum`: the spectrum) as CSV files
    /// into this folder.
    #[arg(long, value_name = "DIR", value_parser = utf8_folder)]
    pub csv: Option<PathBuf>,
}

/// `gyrostab reproduce`.
#[derive(Debug, Clone, Args)]
pub struct ReproduceArgs {
    /// How results are printed.
    #[command(flatten)]
    pub report: ReportArgs,
    /// Folder for the plots (PNG and SVG).
    #[arg(long, value_name = "DIR", value_parser = utf8_folder, default_value = "out/reproduce")]
    pub out: PathBuf,
    /// Write no plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Seed of the random wave phases.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The vessel preset the experiments run on (default `jh750_stand_in`;
    /// `jh750_bem_stand_in` for the hull's boundary-element
    /// hydrodynamics, its seas then cut off where its database ends).
    #[arg(long, value_name = "PRESET", value_parser = vessel_preset)]
    pub vessel: Option<crate::config::VesselPreset>,
}

/// A vessel preset by the name the files use (`jh750_bem_stand_in`).
fn vessel_preset(name: &str) -> Result<crate::config::VesselPreset, String> {
    use serde::Deserialize;
    use serde::de::value::{Error, StrDeserializer};
    crate::config::VesselPreset::deserialize(StrDeserializer::<Error>::new(name))
        .map_err(|error| error.to_string())
}

/// `gyrostab simulate`.
#[derive(Debug, Clone, Args)]
pub struct SimulateArgs {
    /// The scenario file (TOML); the built-in scenario without one.
    #[arg(long, short, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// How results are printed.
    #[command(flatten)]
    pub report: ReportArgs,
    /// Folder for a plot of the runs (PNG and SVG); none without it.
    #[arg(long, value_name = "DIR", value_parser = utf8_folder)]
    pub out: Option<PathBuf>,
    /// Seed of the random wave phases, replacing the file's.
    #[arg(long)]
    pub seed: Option<u64>,
}

/// `gyrostab sweep`.
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// The scenario file whose vessel, gyros and run settings are swept
    /// (its sea's seed, components, cut-off and JONSWAP γ are kept, its
    /// height and period replaced by the sea state's); the built-in
    /// scenario without one.
    #[arg(long, short, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// How results are printed.
    #[command(flatten)]
    pub report: ReportArgs,
    /// Folder for a plot of the reductions (PNG and SVG); none without it.
    #[arg(long, value_name = "DIR", value_parser = utf8_folder)]
    pub out: Option<PathBuf>,
    /// WMO sea state codes, comma-separated.
    #[arg(
        long,
        value_name = "CODES",
        value_delimiter = ',',
        default_value = "1,2,3,4,5"
    )]
    pub sea_states: Vec<u8>,
    /// Fetch-limited short seas (JONSWAP near the roll period) instead of
    /// the open ocean's.
    #[arg(long)]
    pub fetch_limited: bool,
    /// Rotor speeds, rpm, comma-separated (default: the file's).
    #[arg(long, value_name = "RPM", value_delimiter = ',')]
    pub rpm: Vec<f64>,
    /// Precession dampings C, N m s/rad, comma-separated (default: the
    /// file's).
    #[arg(long, value_name = "C", value_delimiter = ',')]
    pub damping: Vec<f64>,
    /// Seeds per point (the file's seed and the ones after it); more than
    /// one gives a mean and a 95 % interval.
    #[arg(long, default_value_t = 1)]
    pub seeds: u64,
}

/// `gyrostab spectrum`.
#[derive(Debug, Clone, Args)]
pub struct SpectrumArgs {
    /// A scenario file whose `[sea]` gives the spectrum.
    #[arg(long, short, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// How results are printed.
    #[command(flatten)]
    pub report: ReportArgs,
    /// A WMO sea state code (the paper's middle Hs).
    #[arg(long, value_name = "CODE", conflicts_with_all = ["config", "hs"])]
    pub sea_state: Option<u8>,
    /// With `--sea-state`: the fetch-limited short sea of the built-in
    /// vessel instead of the open ocean's.
    #[arg(long, requires = "sea_state")]
    pub fetch_limited: bool,
    /// Significant wave height, m (with `--tp`).
    #[arg(long, value_name = "M", requires = "tp", conflicts_with = "config")]
    pub hs: Option<f64>,
    /// Peak period, s (with `--hs`).
    #[arg(long, value_name = "S", requires = "hs")]
    pub tp: Option<f64>,
    /// JONSWAP γ (with `--hs` and `--tp`; without it, Bretschneider).
    #[arg(long, requires = "hs")]
    pub gamma: Option<f64>,
    /// Cut-off frequency of the slope spectrum, rad/s (default: the
    /// file's, or 8).
    #[arg(long, value_name = "RAD_S")]
    pub cutoff: Option<f64>,
    /// Folder for the plot (PNG and SVG).
    #[arg(long, value_name = "DIR", value_parser = utf8_folder, default_value = "out/spectrum")]
    pub out: PathBuf,
    /// Write no plot.
    #[arg(long)]
    pub no_plots: bool,
}

/// `gyrostab optimize`.
#[derive(Debug, Clone, Args)]
pub struct OptimizeArgs {
    /// The design file (TOML); the built-in case without one.
    #[arg(long, short, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// How results are printed (`--csv DIR`: the front and the
    /// convergence curve as CSV).
    #[command(flatten)]
    pub report: ReportArgs,
    /// Folder for the plots (PNG and SVG).
    #[arg(long, value_name = "DIR", value_parser = utf8_folder, default_value = "out/optimize")]
    pub out: PathBuf,
    /// Write no plots.
    #[arg(long)]
    pub no_plots: bool,
    /// The optimiser's seed, replacing the file's.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Evaluations of each single-objective run, replacing the file's.
    #[arg(long, value_name = "N")]
    pub evaluations: Option<usize>,
}

/// `gyrostab size`.
#[derive(Debug, Clone, Args)]
pub struct SizeArgs {
    /// The design file (TOML); the built-in case without one (searched in
    /// the frequency domain unless the file sets `fidelity`).
    #[arg(long, short, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// The roll reduction by std to reach, a fraction.
    #[arg(long, value_name = "FRACTION", default_value_t = 0.5)]
    pub target: f64,
    /// Print one JSON document on standard output instead of tables.
    #[arg(long)]
    pub json: bool,
    /// The optimiser's seed, replacing the file's.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Evaluations of the search (default 1500).
    #[arg(long, value_name = "N")]
    pub evaluations: Option<usize>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn reproduce_takes_a_vessel_preset_by_its_file_name() {
        let cli = Cli::try_parse_from(["gyrostab", "reproduce", "--vessel", "jh750_bem_stand_in"])
            .unwrap();
        let Command::Reproduce(args) = cli.command else {
            panic!("not reproduce");
        };
        assert_eq!(
            args.vessel,
            Some(crate::config::VesselPreset::Jh750BemStandIn)
        );
        let error = Cli::try_parse_from(["gyrostab", "reproduce", "--vessel", "jh751"])
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("jh751") && error.contains("jh750_bem_stand_in"),
            "{error}"
        );
    }

    #[test]
    fn lists_are_comma_separated() {
        let cli = Cli::try_parse_from([
            "gyrostab",
            "sweep",
            "--sea-states",
            "2,4",
            "--rpm",
            "4000,6000",
        ])
        .unwrap();
        let Command::Sweep(args) = cli.command else {
            panic!("sweep")
        };
        assert_eq!(args.sea_states, [2, 4]);
        assert_eq!(args.rpm, [4000.0, 6000.0]);
        assert!(args.damping.is_empty());
        assert_eq!(args.seeds, 1);
    }

    #[cfg(unix)]
    #[test]
    fn a_folder_name_that_is_not_utf8_is_a_usage_error() {
        use std::ffi::OsString;
        use std::os::unix::ffi::OsStringExt;
        let folder = OsString::from_vec(vec![b'o', 0xff, b'u', b't']);
        for command in ["reproduce", "simulate", "spectrum"] {
            let error = Cli::try_parse_from([
                OsString::from("gyrostab"),
                OsString::from(command),
                OsString::from("--out"),
                folder.clone(),
            ])
            .unwrap_err();
            assert_eq!(error.exit_code(), 2, "{command}");
        }
        let error = Cli::try_parse_from([
            OsString::from("gyrostab"),
            OsString::from("simulate"),
            OsString::from("--csv"),
            folder,
        ])
        .unwrap_err();
        assert_eq!(error.exit_code(), 2);
    }
}
