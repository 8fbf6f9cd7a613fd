//! The scenario file: a TOML document describing one vessel, its gyros, a
//! sea and how long and how to integrate. Units sit in the key names
//! (`duration_s`, `rotor_rpm`, `max_precession_deg`); inside, everything is
//! SI. Unknown keys are refused, so that a typo is an error, not a silently
//! ignored setting.
//!
//! Every section is optional: a missing section takes the built-in
//! scenario's (the 7.5 m stand-in with its double gyro in WMO sea state 3),
//! so a file needs to say only what differs. `examples/simulate.toml` at the
//! top of the workspace lists every key with its meaning.

use serde::{Deserialize, Serialize};

use crate::source::{InputFile, Source};

/// A whole scenario file.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Simulated time, s (default 150, the paper's).
    pub duration_s: Option<f64>,
    /// Spacing of the recorded series, s (default: the RK4 step).
    pub output_interval_s: Option<f64>,
    /// Roll angle counted as a capsize, degrees (default: the vessel's
    /// angle of vanishing stability, none for a linear GZ curve).
    pub capsize_angle_deg: Option<f64>,
    /// Initial heel, degrees (default 0).
    pub initial_roll_deg: Option<f64>,
    /// Initial roll rate, degrees per second (default 0).
    pub initial_roll_rate_deg_s: Option<f64>,
    /// How to integrate.
    pub integrator: Option<IntegratorConfig>,
    /// The vessel.
    pub vessel: Option<VesselConfig>,
    /// The gyro units.
    pub gyros: Option<GyroConfig>,
    /// The sea.
    pub sea: Option<SeaConfig>,
}

/// Which integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum IntegratorMethod {
    /// Classic RK4 with a fixed step (the paper's).
    Rk4,
    /// Adaptive Dormand–Prince 5(4).
    DormandPrince,
}

/// `[integrator]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorConfig {
    /// `rk4` (default) or `dormand_prince`.
    pub method: Option<IntegratorMethod>,
    /// RK4 step, s (default 0.01).
    pub step_s: Option<f64>,
    /// Dormand–Prince relative tolerance (default 1e-8).
    pub rtol: Option<f64>,
    /// Dormand–Prince absolute tolerance (default 1e-10).
    pub atol: Option<f64>,
}

/// The built-in vessels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum VesselPreset {
    /// The stand-in for the paper's 7.5 m unmanned boat: the hard-chine
    /// workboat hull at 3000 kg with GM 1 m, its GZ curve computed.
    Jh750StandIn,
    /// The same boat's former linear version (GZ = GM φ, no capsize), kept
    /// for comparison.
    Jh750LinearStandIn,
    /// The hull stand-in with its boundary-element hydrodynamics (A44(∞),
    /// radiation memory, the hull's wave excitation, viscous ζ = 0.02):
    /// `"jh750_bem_stand_in"`.
    Jh750BemStandIn,
    /// The same boat free to sway, as it floats: the sway equation
    /// eliminated from its database (`"jh750_bem_free_sway_stand_in"`).
    Jh750BemFreeSwayStandIn,
    /// The Townsend–Shenoi 4 m test boat (`"townsend_shenoi_4m"`, as the
    /// documentation names it; the digit-joined `"townsend_shenoi4m"` of
    /// earlier versions is still read).
    #[serde(rename = "townsend_shenoi_4m", alias = "townsend_shenoi4m")]
    TownsendShenoi4m,
    /// Schlick's torpedo boat Seebär (1906).
    Seebar,
}

/// `[vessel]`: a preset, explicit particulars, or a preset with some of
/// them replaced.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct VesselConfig {
    /// Start from this vessel; the keys below replace its values.
    pub preset: Option<VesselPreset>,
    /// Displacement mass, kg.
    pub displacement_kg: Option<f64>,
    /// Transverse metacentric height GM, m.
    pub metacentric_height_m: Option<f64>,
    /// Waterline beam, m.
    pub beam_m: Option<f64>,
    /// Mean draught, m.
    pub draft_m: Option<f64>,
    /// Waterline length, m.
    pub waterline_length_m: Option<f64>,
    /// Dry roll radius of gyration, m (one of the three inertia keys).
    pub roll_radius_of_gyration_m: Option<f64>,
    /// Dry roll inertia I44, kg m².
    pub roll_inertia_kg_m2: Option<f64>,
    /// Measured natural roll period, s (fixes I44 + A44).
    pub natural_roll_period_s: Option<f64>,
    /// Added roll inertia as a fraction of I44 (one of the two).
    pub added_inertia_fraction: Option<f64>,
    /// Added roll inertia A44, kg m².
    pub added_inertia_kg_m2: Option<f64>,
    /// Linear roll damping as a fraction of critical (one of the two).
    pub damping_ratio: Option<f64>,
    /// Linear roll damping B1, N m s/rad.
    pub linear_damping_n_m_s_per_rad: Option<f64>,
    /// Quadratic roll damping B2 of B2 |φ'| φ', N m s²/rad².
    pub quadratic_damping_n_m_s2_per_rad2: Option<f64>,
    /// Cubic roll damping B3 of B3 φ'³, N m s³/rad³.
    pub cubic_damping_n_m_s3_per_rad3: Option<f64>,
    /// Cubic GZ coefficient g3 of GZ = GM φ + g3 φ³ + g5 φ⁵, m/rad³.
    pub gz_cubic_m: Option<f64>,
    /// Quintic GZ coefficient g5, m/rad⁵.
    pub gz_quintic_m: Option<f64>,
    /// Wall-sided GZ with this metacentric radius BM, m (instead of g3/g5).
    pub wall_sided_bm_m: Option<f64>,
    /// Effective wave slope coefficient r (0 < r ≤ 2).
    pub wave_slope_coefficient: Option<f64>,
    /// Water density, kg/m³.
    pub water_density_kg_m3: Option<f64>,
    /// A closed hull mesh (STL, `.gdf`, `.mar`; a relative path is read
    /// from the scenario file's folder): GM, the main dimensions and the
    /// GZ curve then come from the hull at `displacement_kg`, `kg_m` and
    /// `lcg_m`, instead of the keys that give them.
    pub hull_file: Option<std::path::PathBuf>,
    /// Height of the centre of gravity above the hull's baseline, m (with
    /// `hull_file`).
    pub kg_m: Option<f64>,
    /// Longitudinal centre of gravity in the hull's axes, m (with
    /// `hull_file`; default: the level hull's centre of buoyancy, no trim).
    pub lcg_m: Option<f64>,
}

/// The built-in gyro sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum GyroPreset {
    /// No gyros (the comparison's gyro-on run equals the gyro-off one).
    None,
    /// The 7.5 m stand-in's double gyro: 2 × 0.9 kg m² at 6000 rpm.
    Jh750StandInPair,
    /// The Townsend–Shenoi test boat's single flywheel.
    TownsendShenoi,
    /// Schlick's Seebär flywheel.
    Seebar,
}

/// Single units or counter-rotating pairs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Arrangement {
    /// `count` identical units, all spinning the same way.
    Single,
    /// `count` counter-rotating, counter-precessing pairs.
    Double,
}

/// How a unit's gimbal is mounted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MountingName {
    /// Spin axis vertical, precession athwartships.
    SingleGimbal,
    /// Spin axis athwartships, precession about the vertical.
    Turntable,
}

/// `[gyros]`: a preset, explicit units, or a preset with some values
/// replaced.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct GyroConfig {
    /// Start from this gyro set; the keys below replace its values.
    pub preset: Option<GyroPreset>,
    /// `single` or `double` (a counter-rotating pair).
    pub arrangement: Option<Arrangement>,
    /// Number of units (single) or pairs (double), default 1.
    pub count: Option<usize>,
    /// `single_gimbal` (default) or `turntable`.
    pub mounting: Option<MountingName>,
    /// Rotor speed, rpm.
    pub rotor_rpm: Option<f64>,
    /// Rotor spin inertia, kg m² (one of the three spin keys).
    pub spin_inertia_kg_m2: Option<f64>,
    /// Spin angular momentum h0, N m s (then no `rotor_rpm`).
    pub angular_momentum_n_m_s: Option<f64>,
    /// Rotor geometry (steel unless told otherwise).
    pub rotor: Option<RotorConfig>,
    /// Gimbal inertia J about the precession axis, rotor included, kg m².
    pub gimbal_inertia_kg_m2: Option<f64>,
    /// Frame inertia about the precession axis, kg m²: J adds the rotor's
    /// transverse inertia (needs `[gyros.rotor]`).
    pub frame_inertia_kg_m2: Option<f64>,
    /// Linear precession damping C, N m s/rad.
    pub damping_n_m_s_per_rad: Option<f64>,
    /// Quadratic (orifice) precession damping C2, N m s²/rad².
    pub quadratic_damping_n_m_s2_per_rad2: Option<f64>,
    /// Centring spring on the precession axis, N m/rad.
    pub spring_n_m_per_rad: Option<f64>,
    /// Pendulum moment H_c = m g l of the gimbal, N m.
    pub pendulum_moment_n_m: Option<f64>,
    /// End stops at ± this precession angle, degrees (0 < β_max < 90).
    pub max_precession_deg: Option<f64>,
}

/// `[gyros.rotor]`: the rotor as a solid of revolution (the paper's
/// eq. 38 made exact): a rim, two end plates, a shaft.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RotorConfig {
    /// Rim outer diameter D1, m.
    pub rim_outer_diameter_m: f64,
    /// Rim inner diameter D2, m.
    pub rim_inner_diameter_m: f64,
    /// Shaft diameter D3, m.
    pub shaft_diameter_m: f64,
    /// Rim axial length H1, m.
    pub rim_length_m: f64,
    /// Shaft length H2, m.
    pub shaft_length_m: f64,
    /// Thickness of each end plate H3, m.
    pub plate_thickness_m: f64,
    /// Material density, kg/m³ (default steel, 7850).
    pub density_kg_m3: Option<f64>,
}

/// The kinds of sea.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeaKind {
    /// Calm water: a free decay from `initial_roll_deg`.
    Calm,
    /// A regular beam-sea wave.
    Regular,
    /// The two-parameter Pierson–Moskowitz (Bretschneider, ITTC) spectrum.
    Bretschneider,
    /// The JONSWAP spectrum (DNV-RP-C205 form).
    Jonswap,
    /// A WMO sea state code: the paper's middle Hs of the code.
    Wmo,
}

/// `[sea]`.
#[derive(Debug, Clone, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SeaConfig {
    /// What kind of sea (required in a `[sea]` section).
    pub kind: Option<SeaKind>,
    /// WMO sea state code 1–5 (kind `wmo`).
    pub wmo_code: Option<u8>,
    /// Kind `wmo`: a fetch-limited short sea (JONSWAP with the peak period
    /// of the vessel's roll, limited by steepness) instead of the open
    /// ocean's (Bretschneider, North Atlantic most probable period).
    pub fetch_limited: Option<bool>,
    /// Significant wave height Hs, m.
    pub significant_height_m: Option<f64>,
    /// Peak (modal) period Tp, s.
    pub peak_period_s: Option<f64>,
    /// Mean period T1, s (kind `bretschneider`, instead of the peak period).
    pub mean_period_s: Option<f64>,
    /// JONSWAP peak enhancement γ (default 3.3).
    pub gamma: Option<f64>,
    /// Regular wave: elevation amplitude, m (one of the two amplitudes).
    pub amplitude_m: Option<f64>,
    /// Regular wave: wave slope amplitude, degrees.
    pub slope_amplitude_deg: Option<f64>,
    /// Regular wave: period, s.
    pub period_s: Option<f64>,
    /// Seed of the random phases (default 1).
    pub seed: Option<u64>,
    /// Number of wave components (default 256).
    pub components: Option<usize>,
    /// Highest component frequency, rad/s (default 8): the wave slope's
    /// variance grows with it, so it is always explicit.
    pub cutoff_rad_s: Option<f64>,
}

impl InputFile for Config {
    const NAME: &'static str = "scenario";

    /// A relative `vessel.hull_file` is the scenario file's neighbour.
    fn resolve_paths(&mut self, folder: &std::path::Path) {
        if let Some(path) = self
            .vessel
            .as_mut()
            .and_then(|vessel| vessel.hull_file.as_mut())
            && path.is_relative()
        {
            *path = folder.join(&*path);
        }
    }
}

/// A parsed scenario file with the text it came from, to point errors at
/// their lines.
pub type ConfigSource = Source<Config>;

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::error::{FieldError, Position};

    #[test]
    fn a_full_file_parses() {
        let text = r#"
duration_s = 100
[integrator]
method = "rk4"
step_s = 0.005
[vessel]
preset = "jh750_stand_in"
metacentric_height_m = 0.8
[gyros]
preset = "jh750_stand_in_pair"
rotor_rpm = 5000
[gyros.rotor]
rim_outer_diameter_m = 0.4
rim_inner_diameter_m = 0.3
shaft_diameter_m = 0.04
rim_length_m = 0.08
shaft_length_m = 0.12
plate_thickness_m = 0.012
[sea]
kind = "jonswap"
significant_height_m = 1.0
peak_period_s = 3
"#;
        let source = ConfigSource::parse(None, text.to_owned()).unwrap();
        let config = source.config;
        // Integers are accepted where a real number is expected.
        assert_eq!(config.duration_s, Some(100.0));
        assert_eq!(config.sea.as_ref().unwrap().peak_period_s, Some(3.0));
        assert_eq!(
            config.vessel.unwrap().preset,
            Some(VesselPreset::Jh750StandIn)
        );
        assert_eq!(
            config.gyros.unwrap().rotor.unwrap().rim_length_m.to_bits(),
            0.08f64.to_bits()
        );
    }

    #[test]
    fn an_unknown_key_is_refused_at_its_line() {
        let text = "duration_s = 150\n\n[sea]\nkind = \"wmo\"\nwmo_cod = 3\n";
        let error = ConfigSource::parse(Some(Path::new("s.toml")), text.to_owned()).unwrap_err();
        assert_eq!(error.position, Some(Position { line: 5, column: 1 }));
        assert!(error.message.contains("wmo_cod"), "{}", error.message);
        assert!(error.to_string().starts_with("s.toml:5:1: "), "{error}");
    }

    #[test]
    fn a_wrong_type_names_the_key_line_and_column() {
        let text = "[sea]\nkind = \"jonswap\"\npeak_period_s = \"long\"\n";
        let error = ConfigSource::parse(Some(Path::new("s.toml")), text.to_owned()).unwrap_err();
        assert_eq!(
            error.position,
            Some(Position {
                line: 3,
                column: 17
            })
        );
        assert_eq!(error.field.as_deref(), Some("sea.peak_period_s"));
        let bad_kind = "[sea]\nkind = \"choppy\"\n";
        let error = ConfigSource::parse(None, bad_kind.to_owned()).unwrap_err();
        assert_eq!(error.field.as_deref(), Some("sea.kind"));
        assert!(error.message.contains("jonswap"), "{}", error.message);
    }

    #[test]
    fn a_syntax_error_has_its_line() {
        let text = "duration_s = 150\n[sea\nkind = \"calm\"\n";
        let error = ConfigSource::parse(None, text.to_owned()).unwrap_err();
        assert_eq!(error.position.map(|p| p.line), Some(2));
    }

    #[test]
    fn field_errors_are_placed_at_their_key_or_section() {
        let text = "[sea]\nkind = \"jonswap\"\npeak_period_s = -3\n";
        let source = ConfigSource::parse(Some(Path::new("s.toml")), text.to_owned()).unwrap();
        let at_key = source.error(FieldError::new("sea.peak_period_s", "must be positive"));
        assert_eq!(at_key.position, Some(Position { line: 3, column: 1 }));
        let at_section = source.error(FieldError::new("sea.gamma", "bad"));
        assert_eq!(at_section.position, Some(Position { line: 1, column: 2 }));
    }

    #[test]
    fn a_missing_file_is_an_input_error_naming_it() {
        let error = ConfigSource::load(Path::new("no/such/file.toml")).unwrap_err();
        assert!(
            error.to_string().starts_with("no/such/file.toml: "),
            "{error}"
        );
    }
}
