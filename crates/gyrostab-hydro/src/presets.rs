//! Built-in vessels. Every number, with its source or the assumption behind
//! it, is listed in the workspace's `docs/vessels.md`; the short version is
//! on each function.

use std::sync::OnceLock;

use gyrostab_hull::{Fluid, HardChineHull, Hull, Hydrostatics, TrimMode};
use nalgebra::Point3;

use crate::database::HydrodynamicDatabase;
use crate::error::Result;
use crate::hydrodynamics::Hydrodynamics;
use crate::loaded_hull::{LoadedHull, LoadingCondition};
use crate::radiation::RadiationFitSettings;
use crate::vessel::Vessel;
use crate::wamit::{self, WamitScaling};

/// Feet to metres (international foot).
const FOOT: f64 = 0.3048;

/// The 7.5 m stand-in's displacement, kg (DESIGN.md, assumed).
pub const JH750_DISPLACEMENT: f64 = 3000.0;

/// The 7.5 m stand-in's GM, m (DESIGN.md, assumed): its KG is set to give
/// it.
pub const JH750_METACENTRIC_HEIGHT: f64 = 1.0;

/// The 7.5 m stand-in's hull at its loading: the default hard-chine
/// workboat of `gyrostab-hull` ([`HardChineHull::default`]: L 7.5 m, B
/// 2.5 m, depth 1.15 m, deadrise 18°, chine beam 2.1 m, transom at 0.9 of
/// the beam) at its default mesh, displacing [`JH750_DISPLACEMENT`] in sea
/// water, its centre of gravity over the level waterline's centre of
/// buoyancy (so that it floats on an even keel) at KG = KM_T −
/// [`JH750_METACENTRIC_HEIGHT`] = 0.638 m (0.55 of the depth). Computed
/// once per process (about 2,400 panels, 181 equilibria), then cloned.
///
/// ```
/// use gyrostab_hydro::presets;
/// let loaded = presets::jh750_stand_in_hull();
/// let kg = loaded.loading().vertical_centre_of_gravity;
/// assert!((kg - 0.6376).abs() < 1e-4);
/// assert!((loaded.metacentric_height() - 1.0).abs() < 1e-9);
/// assert!((loaded.upright().draught - 0.4456).abs() < 1e-4);
/// // A real curve: 0.417 m at 48.5°, vanishing at 100.4°.
/// let properties = &loaded.gz_curve().properties;
/// assert!((properties.max_righting_lever - 0.417).abs() < 5e-4);
/// assert!((properties.angle_of_max_righting_lever.to_degrees() - 48.53).abs() < 0.01);
/// assert!((properties.angle_of_vanishing_stability.unwrap().to_degrees() - 100.37).abs() < 0.01);
/// assert!(loaded.imo_criteria()?.passed());
/// # Ok::<(), gyrostab_hydro::HydroError>(())
/// ```
pub fn jh750_stand_in_hull() -> LoadedHull {
    static LOADED: OnceLock<LoadedHull> = OnceLock::new();
    LOADED
        .get_or_init(|| compute_jh750_hull().expect("the stand-in's hull floats at its loading"))
        .clone()
}

fn compute_jh750_hull() -> Result<LoadedHull> {
    let shape = HardChineHull::default();
    let hull = Hull::new(shape.mesh()?)?;
    // The level waterline at the displacement (a fixed trim ignores the
    // centre of gravity but for the check that it lies in the hull).
    let inside = Point3::new(0.5 * shape.length(), 0.0, 0.5 * shape.depth());
    let level = Hydrostatics::at_displacement(
        &hull,
        JH750_DISPLACEMENT,
        inside,
        TrimMode::Fixed(0.0),
        Fluid::SEA_WATER,
    )?;
    let loading = LoadingCondition {
        mass: JH750_DISPLACEMENT,
        longitudinal_centre_of_gravity: level.centre_of_buoyancy.x,
        vertical_centre_of_gravity: level.transverse_metacentre_height - JH750_METACENTRIC_HEIGHT,
    };
    LoadedHull::compute(&hull, loading, Fluid::SEA_WATER)
}

/// DESIGN.md's stand-in for the paper's 7.5 m unmanned boat JH-750, whose
/// particulars the paper does not publish, as a real hull: the hard-chine
/// workboat of [`jh750_stand_in_hull`] at 3000 kg with GM 1.0 m, its GZ
/// curve to 180° as the restoring law (maximum 0.417 m at 48.5°,
/// vanishing at 100.4°: the simulation's capsize angle), beam, draught and length
/// from its waterplane (2.149 m, 0.446 m, 7.477 m). As before, assumed:
/// k_xx = 1.0 m (0.4 of the 2.5 m beam overall), A44 = 0.2 I44, ζ = 0.05,
/// r = 1 (the paper's eq. 25 has no r). Its natural period is unchanged,
/// since GM and the inertia are; the linear version is
/// [`jh750_linear_stand_in`].
///
/// ```
/// use gyrostab_hydro::presets;
/// let boat = presets::jh750_stand_in();
/// // About 2.2 s, as DESIGN.md says; the IMO formula gives 2.07 s.
/// let period = boat.natural_period()?;
/// assert!((period - 2.198).abs() < 5e-4);
/// assert!((boat.imo_roll_period()? / period - 0.94).abs() < 0.01);
/// let capsize = boat.restoring().angle_of_vanishing_stability().unwrap();
/// assert!((capsize.to_degrees() - 100.37).abs() < 0.01);
/// # Ok::<(), gyrostab_hydro::HydroError>(())
/// ```
pub fn jh750_stand_in() -> Vessel {
    jh750_stand_in_hull()
        .vessel_builder()
        .roll_radius_of_gyration(0.4 * 2.5)
        .added_inertia_fraction(0.2)
        .damping_ratio(0.05)
        .build()
        .expect("the stand-in's particulars are valid")
}

/// The 7.5 m stand-in's hydrodynamics: the boundary-element database of
/// its hull in sway and roll about G (Capytaine 3.0, 53 frequencies from
/// 0.1 to 6 rad/s with the zero- and infinite-frequency added inertia,
/// headings 0–180° every 30°; `data/jh750/`, made by
/// `scripts/capytaine_database.py`), read from its WAMIT files and its roll
/// radiation memory fitted (order 6, within 1.3 % over the band, passive).
/// Parsed and fitted once per process, then cloned.
///
/// ```
/// use gyrostab_hydro::presets;
/// let hydrodynamics = presets::jh750_hydrodynamics();
/// assert!((hydrodynamics.added_inertia_infinite() - 747.2).abs() < 0.1);
/// let fit = hydrodynamics.fit().unwrap();
/// assert!(fit.error < 0.02 && fit.passive);
/// ```
pub fn jh750_hydrodynamics() -> Hydrodynamics {
    static HYDRODYNAMICS: OnceLock<Hydrodynamics> = OnceLock::new();
    HYDRODYNAMICS
        .get_or_init(|| {
            compute_jh750_hydrodynamics().expect("the committed database reads and fits")
        })
        .clone()
}

fn compute_jh750_hydrodynamics() -> Result<Hydrodynamics> {
    let scaling = WamitScaling {
        // Capytaine's exporter: ULEN 1 m, the radiating mode first.
        radiating_mode_first: true,
        ..WamitScaling::default()
    };
    let radiation = wamit::parse_radiation(
        include_str!("../data/jh750/jh750.1"),
        "data/jh750/jh750.1",
        scaling,
    )?;
    let excitation = wamit::parse_excitation(
        include_str!("../data/jh750/jh750.3"),
        "data/jh750/jh750.3",
        scaling,
    )?;
    let roll_stiffness = wamit::parse_roll_stiffness(
        include_str!("../data/jh750/jh750.hst"),
        "data/jh750/jh750.hst",
        scaling,
    )?;
    let database = HydrodynamicDatabase {
        radiation,
        excitation: Some(excitation),
        roll_stiffness: Some(roll_stiffness),
        density: scaling.density,
        gravity: scaling.gravity,
    };
    Hydrodynamics::new(database, RadiationFitSettings::default())
}

/// The 7.5 m stand-in with its hull's hydrodynamics: [`jh750_stand_in`]'s
/// hull, GZ curve and k_xx = 1.0 m, with A44(∞) = 747 kg m² and the
/// radiation memory of [`jh750_hydrodynamics`] instead of A44 = 0.2 I44,
/// the wave moment from the hull's excitation transfer function at beam
/// seas instead of Δ·GM·α, and a viscous damping of ζ = 0.02 on top of the
/// radiation damping (assumed, for a hard-chine hull without bilge keels:
/// the component method's regressions do not cover this hull).
///
/// ```
/// use gyrostab_hydro::presets;
/// let boat = presets::jh750_bem_stand_in();
/// assert!(boat.hydrodynamics().is_some());
/// assert!(boat.roll_model().memory().is_some());
/// // The heavier added inertia lengthens the natural period.
/// assert!(boat.natural_period()? > presets::jh750_stand_in().natural_period()?);
/// # Ok::<(), gyrostab_hydro::HydroError>(())
/// ```
pub fn jh750_bem_stand_in() -> Vessel {
    jh750_stand_in_hull()
        .vessel_builder()
        .roll_radius_of_gyration(0.4 * 2.5)
        .hydrodynamics(jh750_hydrodynamics())
        .damping_ratio(0.02)
        .build()
        .expect("the stand-in's particulars are valid")
}

/// [`jh750_hydrodynamics`] for the hull free to sway: the sway equation
/// eliminated frequency by frequency
/// ([`HydrodynamicDatabase::free_to_sway`], at the stand-in's 3000 kg), so
/// that roll carries the sway's reaction in its added inertia, damping and
/// wave moment; the memory fitted to those (order 4, within 0.8 %; not
/// passive: its damping dips to −2.5 N m s/rad near 0.7 rad/s, 0.2 % of
/// its peak, far below the boat's viscous damping, so the roll damping
/// stays positive). Computed once per process, then cloned.
///
/// ```
/// use gyrostab_hydro::presets;
/// let held = presets::jh750_hydrodynamics();
/// let free = presets::jh750_hydrodynamics_free_to_sway();
/// // Free to sway, the hull rolls with less added inertia.
/// assert!(free.added_inertia_infinite() < held.added_inertia_infinite());
/// let fit = free.fit().unwrap();
/// assert!(fit.error < 0.02 && !fit.passive);
/// ```
pub fn jh750_hydrodynamics_free_to_sway() -> Hydrodynamics {
    static HYDRODYNAMICS: OnceLock<Hydrodynamics> = OnceLock::new();
    HYDRODYNAMICS
        .get_or_init(|| {
            let held = jh750_hydrodynamics();
            let mass = jh750_stand_in_hull().loading().mass;
            held.database()
                .free_to_sway(mass)
                .and_then(|free| Hydrodynamics::new(free, RadiationFitSettings::default()))
                .expect("the committed database eliminates its sway and fits")
        })
        .clone()
}

/// [`jh750_bem_stand_in`] free to sway, as a floating boat is: its
/// hydrodynamics are [`jh750_hydrodynamics_free_to_sway`]'s, everything
/// else the same (`"jh750_bem_free_sway_stand_in"` in a scenario file).
///
/// ```
/// use gyrostab_hydro::presets;
/// let free = presets::jh750_bem_free_sway_stand_in();
/// let held = presets::jh750_bem_stand_in();
/// // Less added inertia: a shorter roll period than held in sway.
/// assert!(free.natural_period()? < held.natural_period()?);
/// # Ok::<(), gyrostab_hydro::HydroError>(())
/// ```
pub fn jh750_bem_free_sway_stand_in() -> Vessel {
    jh750_stand_in_hull()
        .vessel_builder()
        .roll_radius_of_gyration(0.4 * 2.5)
        .hydrodynamics(jh750_hydrodynamics_free_to_sway())
        .damping_ratio(0.02)
        .build()
        .expect("the stand-in's particulars are valid")
}

/// The 7.5 m stand-in as it was before it had a hull, kept for comparison:
/// L 7.5 m, B 2.5 m, d 0.45 m, 3000 kg, GM 1.0 m, k_xx = 0.4 B,
/// A44 = 0.2 I44, ζ = 0.05, linear GZ (it cannot capsize), r = 1. All
/// assumed.
///
/// ```
/// use gyrostab_hydro::presets;
/// let boat = presets::jh750_linear_stand_in();
/// // About 2.2 s, as DESIGN.md says; the IMO formula gives 2.49 s.
/// let period = boat.natural_period()?;
/// assert!((period - 2.198).abs() < 5e-4);
/// assert!((boat.imo_roll_period()? / period - 1.13).abs() < 0.01);
/// assert_eq!(boat.restoring().angle_of_vanishing_stability(), None);
/// # Ok::<(), gyrostab_hydro::HydroError>(())
/// ```
pub fn jh750_linear_stand_in() -> Vessel {
    Vessel::builder()
        .displacement_mass(JH750_DISPLACEMENT)
        .metacentric_height(JH750_METACENTRIC_HEIGHT)
        .beam(2.5)
        .draft(0.45)
        .waterline_length(7.5)
        .roll_radius_of_gyration(0.4 * 2.5)
        .added_inertia_fraction(0.2)
        .damping_ratio(0.05)
        .build()
        .expect("the stand-in's particulars are valid")
}

/// The Townsend–Shenoi 4 m gyrostabiliser test boat: about 500 kg,
/// GM ≈ 0.25 m and a natural roll period of 2.38 s as published; the total
/// roll inertia follows from these. Assumed: A44 = 0.2 I44, a beam of
/// 1.35 m (so that k_xx = 0.4 B, DESIGN.md's rule), draught 0.25 m,
/// ζ = 0.05, linear GZ, r = 1. Its flywheel (h0 ≈ 555 N m s at 6000 rpm)
/// is in `gyrostab-gyro`'s presets.
pub fn townsend_shenoi_4m() -> Vessel {
    Vessel::builder()
        .displacement_mass(500.0)
        .metacentric_height(0.25)
        .beam(1.35)
        .draft(0.25)
        .waterline_length(4.0)
        .natural_roll_period(2.38)
        .added_inertia_fraction(0.2)
        .damping_ratio(0.05)
        .build()
        .expect("the test boat's particulars are valid")
}

/// Schlick's torpedo boat *Seebär* (trials on the Elbe, 1906; reported by
/// W. H. White to the Institution of Naval Architects, 1907, and in
/// *Nature* 75, 11 April 1907, p. 561): 116 ft long, 11.7 ft beam, 3.4 ft
/// draught, 56 tons, GM 1.643 ft, period of a double roll 4.136 s.
/// Assumed: 56 t metric (a long ton would add 1.6 %), A44 = 0.2 I44 (the
/// measured period fixes only the total), ζ = 0.05, linear GZ, r = 1.
pub fn seebar() -> Vessel {
    Vessel::builder()
        .displacement_mass(56_000.0)
        .metacentric_height(1.643 * FOOT)
        .beam(11.7 * FOOT)
        .draft(3.4 * FOOT)
        .waterline_length(116.0 * FOOT)
        .natural_roll_period(4.136)
        .added_inertia_fraction(0.2)
        .damping_ratio(0.05)
        .build()
        .expect("Seebär's particulars are valid")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_reproduce_their_published_periods() {
        assert!((townsend_shenoi_4m().natural_period().unwrap() - 2.38).abs() < 1e-12);
        assert!((seebar().natural_period().unwrap() - 4.136).abs() < 1e-12);
    }

    #[test]
    fn imo_estimate_is_a_fair_cross_check() {
        // The formula is for ships: within 15 % on all three (figures in
        // docs/vessels.md).
        for vessel in [
            jh750_stand_in(),
            jh750_linear_stand_in(),
            townsend_shenoi_4m(),
            seebar(),
        ] {
            let ratio = vessel.imo_roll_period().unwrap() / vessel.natural_period().unwrap();
            assert!((0.85..1.15).contains(&ratio), "{ratio}");
        }
    }

    #[test]
    fn seebar_radius_of_gyration_is_plausible() {
        // DESIGN.md: 0.35–0.45 B for small craft; the measured period gives
        // about 0.37 B (dry, after the assumed 20 % added inertia).
        let ship = seebar();
        let ratio = ship.roll_radius_of_gyration() / ship.beam();
        assert!((0.35..0.45).contains(&ratio), "{ratio}");
    }

    #[test]
    fn stand_in_matches_design_figures() {
        for boat in [jh750_stand_in(), jh750_linear_stand_in()] {
            assert!((boat.displacement_mass() - 3000.0).abs() < 1e-12);
            assert!((boat.metacentric_height() - 1.0).abs() < 1e-9);
            assert!((boat.total_roll_inertia() - 3600.0).abs() < 1e-9);
            assert!((boat.damping_ratio().unwrap() - 0.05).abs() < 1e-12);
        }
        // The two differ in their GZ curve only at large angles: at 2°
        // by 0.3 % (the hull's curve softens, the wall-sided formula of
        // its upright BM would stiffen it).
        let (hull, linear) = (jh750_stand_in(), jh750_linear_stand_in());
        let small = 2f64.to_radians();
        let ratio = hull.restoring().gz(small) / linear.restoring().gz(small);
        assert!((ratio - 1.0).abs() < 5e-3, "{ratio}");
    }

    #[test]
    fn the_stand_in_hull_is_credible_and_passes_the_imo_criteria() {
        let loaded = jh750_stand_in_hull();
        let shape = HardChineHull::default();
        let kg = loaded.loading().vertical_centre_of_gravity;
        // KG above the waterline, at 0.5–0.7 of the depth (small craft).
        assert!(kg > loaded.upright().draught);
        let fraction = kg / shape.depth();
        assert!((0.5..0.7).contains(&fraction), "{fraction}");
        // Level: free trim finds no trim with LCG over the level LCB.
        assert!(loaded.upright().position.trim().abs() < 1e-9);
        // GM from the upright hydrostatics, KM − KG, and the curve's slope.
        let hydrostatic = loaded.upright().metacentric_heights(kg).unwrap().transverse;
        assert!((hydrostatic - JH750_METACENTRIC_HEIGHT).abs() < 1e-9);
        assert!((loaded.restoring().upright_slope() - hydrostatic).abs() < 1e-9);
        // The interpolant's vanishing angle and maximum agree with the
        // hull's own refinement by further equilibria.
        let properties = &loaded.gz_curve().properties;
        let law = loaded.restoring();
        let vanishing = law.angle_of_vanishing_stability().unwrap();
        assert!((vanishing - properties.angle_of_vanishing_stability.unwrap()).abs() < 1e-4);
        let (_, max) = law.max_gz().unwrap();
        assert!((max - properties.max_righting_lever).abs() < 1e-5);
        let imo = loaded.imo_criteria().unwrap();
        assert!(imo.passed(), "{imo:?}");
        // The curve to 180°, where GZ is zero again.
        assert!(law.covers(std::f64::consts::PI));
        assert!(law.gz(std::f64::consts::PI).abs() < 1e-6);
    }
}
