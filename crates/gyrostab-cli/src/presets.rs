//! The built-in vessels and gyro sets of the scenario file, by name.
//!
//! A vessel preset is the library's vessel; a file's explicit keys then go
//! through the vessel builder on top of it. A gyro preset is expanded into
//! the scenario file's own keys — rotor speed, spin inertia (or rotor
//! geometry), gimbal inertia, damping, stops — read back from the
//! library's unit, so that a file can change one of them (a sweep over rotor
//! speed needs exactly that) and the rest stays the preset's.

use gyrostab::gyro::{GyroUnit, Mounting, presets as gyro_presets, rpm_to_rad_per_s};
use gyrostab::hydro::{Vessel, presets as hydro_presets};

use crate::config::{Arrangement, GyroConfig, GyroPreset, MountingName, RotorConfig, VesselPreset};

/// The library's vessel of a preset name.
pub fn vessel(preset: VesselPreset) -> Vessel {
    match preset {
        VesselPreset::Jh750StandIn => hydro_presets::jh750_stand_in(),
        VesselPreset::Jh750LinearStandIn => hydro_presets::jh750_linear_stand_in(),
        VesselPreset::Jh750BemStandIn => hydro_presets::jh750_bem_stand_in(),
        VesselPreset::Jh750BemFreeSwayStandIn => hydro_presets::jh750_bem_free_sway_stand_in(),
        VesselPreset::TownsendShenoi4m => hydro_presets::townsend_shenoi_4m(),
        VesselPreset::Seebar => hydro_presets::seebar(),
    }
}

/// The rated rotor speed of a gyro preset, rpm, as its documentation in
/// `gyrostab-gyro` gives it (the unit itself stores only h0 = I_spin Ω).
fn rated_rpm(preset: GyroPreset) -> Option<f64> {
    match preset {
        GyroPreset::None => None,
        GyroPreset::Jh750StandInPair | GyroPreset::TownsendShenoi => Some(6000.0),
        GyroPreset::Seebar => Some(1600.0),
    }
}

/// The gyro preset written out as scenario-file keys (`None` for
/// [`GyroPreset::None`]).
pub fn gyro_config(preset: GyroPreset) -> Option<GyroConfig> {
    let (unit, arrangement): (GyroUnit, Arrangement) = match preset {
        GyroPreset::None => return None,
        GyroPreset::Jh750StandInPair => (gyro_presets::jh750_stand_in_unit(), Arrangement::Double),
        GyroPreset::TownsendShenoi => (
            gyro_presets::townsend_shenoi_flywheel(),
            Arrangement::Single,
        ),
        GyroPreset::Seebar => (gyro_presets::seebar_flywheel(), Arrangement::Single),
    };
    let rpm = rated_rpm(preset)?;
    let mut config = GyroConfig {
        preset: None,
        arrangement: Some(arrangement),
        count: Some(1),
        mounting: Some(match unit.mounting() {
            Mounting::SingleGimbal => MountingName::SingleGimbal,
            Mounting::Turntable => MountingName::Turntable,
        }),
        rotor_rpm: Some(rpm),
        damping_n_m_s_per_rad: Some(unit.damping()),
        quadratic_damping_n_m_s2_per_rad2: Some(unit.quadratic_damping()),
        spring_n_m_per_rad: Some(unit.spring()),
        pendulum_moment_n_m: Some(unit.pendulum_moment()),
        max_precession_deg: unit.end_stops().map(|stops| stops.max_angle().to_degrees()),
        ..GyroConfig::default()
    };
    if preset == GyroPreset::Seebar {
        // Seebär's flywheel is built from its rotor's geometry: keep it, so
        // that J keeps the rotor's transverse inertia at any speed.
        let rotor = gyro_presets::seebar_rotor();
        let dimensions = rotor.dimensions();
        config.rotor = Some(RotorConfig {
            rim_outer_diameter_m: dimensions.d1,
            rim_inner_diameter_m: dimensions.d2,
            shaft_diameter_m: dimensions.d3,
            rim_length_m: dimensions.h1,
            shaft_length_m: dimensions.h2,
            plate_thickness_m: dimensions.h3,
            density_kg_m3: Some(rotor.density()),
        });
        config.frame_inertia_kg_m2 = Some(unit.gimbal_inertia() - rotor.transverse_inertia());
    } else {
        config.spin_inertia_kg_m2 = Some(unit.angular_momentum().abs() / rpm_to_rad_per_s(rpm));
        config.gimbal_inertia_kg_m2 = Some(unit.gimbal_inertia());
    }
    Some(config)
}

/// `explicit` laid over the preset's keys: each group of alternatives (the
/// spin: inertia, angular momentum or rotor, with the speed; the gimbal:
/// total or frame inertia) comes whole from the file if the file sets any
/// of it (a speed alone keeps the preset's rotor).
pub fn merge_gyro_config(explicit: &GyroConfig) -> GyroConfig {
    let Some(base) = explicit.preset.and_then(gyro_config) else {
        return explicit.clone();
    };
    let spin_given = explicit.spin_inertia_kg_m2.is_some()
        || explicit.angular_momentum_n_m_s.is_some()
        || explicit.rotor.is_some();
    let gimbal_given =
        explicit.gimbal_inertia_kg_m2.is_some() || explicit.frame_inertia_kg_m2.is_some();
    let (spin, gimbal) = (
        if spin_given { explicit } else { &base },
        if gimbal_given { explicit } else { &base },
    );
    GyroConfig {
        preset: explicit.preset,
        arrangement: explicit.arrangement.or(base.arrangement),
        count: explicit.count.or(base.count),
        mounting: explicit.mounting.or(base.mounting),
        // A speed belongs to the spin it turns: a file giving h0 itself does
        // not inherit the preset's rpm.
        rotor_rpm: explicit
            .rotor_rpm
            .or(if spin_given { None } else { base.rotor_rpm }),
        spin_inertia_kg_m2: spin.spin_inertia_kg_m2,
        angular_momentum_n_m_s: spin.angular_momentum_n_m_s,
        rotor: spin.rotor,
        gimbal_inertia_kg_m2: gimbal.gimbal_inertia_kg_m2,
        frame_inertia_kg_m2: gimbal.frame_inertia_kg_m2,
        damping_n_m_s_per_rad: explicit
            .damping_n_m_s_per_rad
            .or(base.damping_n_m_s_per_rad),
        quadratic_damping_n_m_s2_per_rad2: explicit
            .quadratic_damping_n_m_s2_per_rad2
            .or(base.quadratic_damping_n_m_s2_per_rad2),
        spring_n_m_per_rad: explicit.spring_n_m_per_rad.or(base.spring_n_m_per_rad),
        pendulum_moment_n_m: explicit.pendulum_moment_n_m.or(base.pendulum_moment_n_m),
        max_precession_deg: explicit.max_precession_deg.or(base.max_precession_deg),
    }
}
