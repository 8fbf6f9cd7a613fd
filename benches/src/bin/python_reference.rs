//! The Rust side of the Python bindings' comparisons: runs a fixed set of
//! cases through the Rust API and prints their inputs and results as JSON,
//! which `crates/gyrostab-py/tests` compares with the same cases run from
//! Python, bit for bit (serde_json writes each f64 in the shortest form
//! that reads back to the same bits).
//!
//! Usage: `cargo run --release -p gyrostab-benches --bin python_reference > reference.json`

use gyrostab::bfo::problems::Zdt;
use gyrostab::bfo::{Bfo, Bounds, FnProblem, ParetoBfo, metrics::hypervolume};
use gyrostab::gyro::{DoubleGyro, GyroUnit, presets as gyros};
use gyrostab::hull::{BoxHull, Hull};
use gyrostab::hydro::{LoadingCondition, Vessel, presets as vessels};
use gyrostab::prelude::*;
use gyrostab::sea::{IrregularWave, TabulatedSpectrum};
use gyrostab::sim::frequency::{LinearisedSystem, predict_in_sea};
use serde_json::{Value, json};

fn moments(spectrum: &dyn gyrostab::sea::Spectrum) -> gyrostab::Result<Value> {
    let m = SpectralMoments::of(spectrum)?;
    Ok(json!({
        "m_minus1": m.m_minus1, "m0": m.m0, "m1": m.m1, "m2": m.m2, "m4": m.m4,
        "significant_wave_height": m.significant_wave_height(),
        "mean_period": m.mean_period(),
        "zero_crossing_period": m.zero_crossing_period(),
    }))
}

fn run(result: &gyrostab::sim::RunResult) -> Value {
    json!({
        "roll": result.series.roll,
        "roll_rate": result.series.roll_rate,
        "wave_slope": result.series.wave_slope,
        "precession": result.series.units.iter().map(|u| u.precession.clone()).collect::<Vec<_>>(),
        "total_roll_torque": result.series.total_torque.iter().map(|t| t.roll).collect::<Vec<_>>(),
        "roll_std": result.metrics.roll.standard_deviation,
        "roll_max": result.metrics.roll.max_abs,
        "roll_significant": result.metrics.roll.significant_amplitude,
        "max_precession": result.metrics.max_precession,
        "max_total_pitch_torque": result.metrics.max_total_pitch_torque,
        "capsize": result.metrics.capsize.map(|c| [c.time, c.angle]),
    })
}

fn main() -> gyrostab::Result<()> {
    let omegas: Vec<f64> = (1..=30).map(|i| 0.1 * f64::from(i)).collect();

    // Spectra and moments.
    let jonswap = Jonswap::new(2.5, 9.0, 3.3)?;
    let pm_tz = PiersonMoskowitz::from_hs_tz(1.5, 6.0)?;
    let wmo3 = WmoSeaState::from_code(3)?.spectrum()?;
    let table: Vec<(f64, f64)> = (0..60)
        .map(|i| {
            let f = 0.03 + 0.005 * f64::from(i);
            (f, 2.0 * (-((f - 0.15) / 0.04).powi(2)).exp())
        })
        .collect();
    let tabulated = TabulatedSpectrum::from_hz(&table)?;
    let spectra = json!({
        "omega": omegas,
        "jonswap_density": omegas.iter().map(|&w| jonswap.density(w)).collect::<Vec<_>>(),
        "jonswap_moments": moments(&jonswap)?,
        "pm_tz_moments": moments(&pm_tz)?,
        "wmo3_moments": moments(&wmo3)?,
        "table_hz": table.iter().map(|p| [p.0, p.1]).collect::<Vec<_>>(),
        "tabulated_moments": moments(&tabulated)?,
        "tabulated_density": omegas.iter().map(|&w| tabulated.density(w)).collect::<Vec<_>>(),
        "wmo3_rms_slope": gyrostab::sea::rms_slope(wmo3, 4.0)?,
    });

    // Wave synthesis.
    let sampled = IrregularWave::builder(&wmo3)
        .seed(5)
        .duration(60.0)
        .components(128)
        .cutoff(6.0)
        .build_sampled(0.05)?;
    let synthesis = json!({
        "elevation": sampled.elevation_samples(),
        "slope": sampled.slope_samples(),
    });

    // The stand-in with its pair in sea state 3.
    let sea3 = Sea::irregular(wmo3, 7, 256, 8.0);
    let preset = Simulation::builder()
        .vessel(&vessels::jh750_stand_in())
        .double_gyro(gyros::jh750_stand_in_pair())
        .sea(sea3.clone())
        .duration(60.0)
        .build()?
        .compare()?;
    let compare = json!({
        "off": run(&preset.off),
        "on": run(&preset.on),
        "reduction": [
            preset.reduction.by_standard_deviation,
            preset.reduction.by_maximum,
            preset.reduction.by_significant_amplitude,
        ],
    });

    // Particulars and a unit given one by one; a regular sea; Dormand-Prince.
    let vessel = Vessel::builder()
        .displacement_mass(3000.0)
        .metacentric_height(1.0)
        .beam(2.5)
        .draft(0.45)
        .waterline_length(7.5)
        .roll_radius_of_gyration(1.0)
        .added_inertia_fraction(0.2)
        .damping_ratio(0.05)
        .gz_polynomial(-0.3, 0.05)
        .build()?;
    let unit = GyroUnit::builder()
        .spin_inertia(0.9, 628.0)
        .gimbal_inertia(0.6)
        .damping(62.0)
        .max_precession(1.2)
        .build()?;
    let custom = Simulation::builder()
        .vessel(&vessel)
        .unit(unit)
        .sea(Sea::Regular(RegularWave::new(0.2, 3.0)?))
        .duration(30.0)
        .dormand_prince(1e-8, 1e-10)
        .output_interval(0.05)
        .build()?
        .run()?;
    let custom = json!({
        "natural_period": vessel.natural_period()?,
        "run": run(&custom),
    });

    // A vessel from a box hull.
    let hull = Hull::new(BoxHull::new(7.5, 2.5, 1.0)?.mesh(20, 6, 4)?)?;
    let loading = LoadingCondition {
        mass: 7.5 * 2.5 * 0.4 * 1025.0,
        longitudinal_centre_of_gravity: 3.75,
        vertical_centre_of_gravity: 0.6,
    };
    let boxed = Vessel::from_hull(&hull, loading)?
        .roll_radius_of_gyration(1.0)
        .damping_ratio(0.05)
        .build()?;
    let boxed_run = Simulation::builder()
        .vessel(&boxed)
        .double_gyro(gyros::jh750_stand_in_pair())
        .sea(sea3)
        .duration(30.0)
        .build()?
        .run()?;
    let heels: Vec<f64> = (0..=40).map(|i| 0.04 * f64::from(i)).collect();
    let gz_of = |v: &Vessel| {
        heels
            .iter()
            .map(|&p| v.restoring().gz(p))
            .collect::<Vec<_>>()
    };
    let from_hull = json!({
        "heel": heels,
        "righting_lever": gz_of(&boxed),
        "stand_in_righting_lever": gz_of(&vessels::jh750_stand_in()),
        "metacentric_height": boxed.metacentric_height(),
        "natural_period": boxed.natural_period()?,
        "beam": boxed.beam(),
        "draft": boxed.draft(),
        "run": run(&boxed_run),
    });

    // Frequency domain.
    let linear = vessels::jh750_linear_stand_in().roll_model();
    let pair = gyros::jh750_stand_in_pair();
    let rao_on = LinearisedSystem::new(&linear, pair.units())?.rao(&omegas);
    let rao_off = LinearisedSystem::new::<gyrostab::gyro::Passive>(&linear, &[])?.rao(&omegas);
    let prediction = predict_in_sea(
        &vessels::jh750_stand_in().roll_model(),
        pair.units(),
        &WmoSeaState::from_code(3)?.spectrum()?,
        4.0,
    )?;
    let frequency = json!({
        "rao_on": rao_on,
        "rao_off": rao_off,
        "predict_off_roll_std": prediction.off.roll_std,
        "predict_on_roll_std": prediction.on.roll_std,
        "predict_on_precession_std": prediction.on.precession_std,
        "predict_reduction": prediction.reduction(),
    });

    // Monte Carlo over seeds.
    let short = Simulation::builder()
        .vessel(&vessels::jh750_stand_in())
        .double_gyro(DoubleGyro::new(gyros::jh750_stand_in_unit()))
        .sea(Sea::irregular(Jonswap::new(0.3, 3.0, 3.3)?, 0, 128, 8.0))
        .duration(60.0)
        .build()?;
    let summary = monte_carlo(&short, 1..=4)?;
    let monte_carlo = json!({
        "reduction_std_mean": summary.reduction_std.mean,
        "reduction_std_lower_95": summary.reduction_std.lower_95,
        "roll_std_on": summary.seeds.iter().map(|s| s.roll_std_on).collect::<Vec<_>>(),
        "max_precession": summary.seeds.iter().map(|s| s.max_precession).collect::<Vec<_>>(),
    });

    // The optimiser: ZDT1 at 25,000 evaluations, and a sphere.
    let zdt1 = Zdt::zdt1(30)?;
    let pareto = ParetoBfo::builder()
        .max_evaluations(25_000)
        .build()?
        .run(&zdt1, 0)?;
    let sphere = FnProblem::new(Bounds::uniform(3, -5.0, 5.0)?, |x: &[f64]| {
        x.iter().map(|v| v * v).sum()
    });
    let best = Bfo::builder()
        .max_evaluations(5_000)
        .build()?
        .run(&sphere, 3)?;
    let bfo = json!({
        "zdt1_seed0_hypervolume": hypervolume(&pareto.front(), &[1.1, 1.1])?,
        "zdt1_seed0_front": pareto.front(),
        "zdt1_seed0_evaluations": pareto.evaluations,
        "sphere_seed3_value": best.best.value(),
        "sphere_seed3_x": best.best.x,
        "sphere_seed3_evaluations": best.evaluations,
    });

    // Sizing, as the facade's example: screened in the frequency domain,
    // checked in the time domain.
    let problem = gyrostab::design::StabiliserProblem::builder()
        .vessel(&vessels::jh750_linear_stand_in())
        .frame_inertia(gyrostab::design::presets::JH750_FRAME_INERTIA)
        .seas(gyrostab::design::presets::table1_seas()?)
        .precession_limit(gyrostab::design::PrecessionLimit::time_on_stops(0.02)?)
        .reference(gyrostab::design::presets::jh750_reference_design())
        .space(gyrostab::design::presets::jh750_full_space().build()?)
        .fidelity(gyrostab::design::Fidelity::FrequencyDomain)
        .build()?;
    let reference_design = problem.assess(problem.reference())?;
    let sizing = gyrostab::design::size(
        &problem,
        0.5,
        gyrostab::design::SizingSettings {
            evaluations: 800,
            ..Default::default()
        },
    )?;
    let design = json!({
        "reference_reduction": reference_design.reduction,
        "reference_total_mass": reference_design.total_mass,
        "sizing_total_mass": sizing.design.total_mass,
        "sizing_reduction": sizing.design.reduction,
        "sizing_verified_reduction": sizing.verified.reduction,
        "sizing_spin_rate": sizing.design.design.spin_rate,
        "sizing_damping": sizing.design.design.damping,
        "sizing_evaluations": sizing.evaluations,
    });

    // The BEM stand-in, held in sway and free to sway, with its pair in sea
    // state 3 cut off at its database's 6 rad/s (radiation memory and the
    // hull's excitation).
    let wmo3_bem = WmoSeaState::from_code(3)?.spectrum()?;
    let mut bem = serde_json::Map::new();
    for (name, vessel) in [
        ("held", vessels::jh750_bem_stand_in()),
        ("free", vessels::jh750_bem_free_sway_stand_in()),
    ] {
        let comparison = Simulation::builder()
            .vessel(&vessel)
            .double_gyro(gyros::jh750_stand_in_pair())
            .sea(Sea::irregular(wmo3_bem, 7, 256, 6.0))
            .duration(30.0)
            .build()?
            .compare()?;
        bem.insert(
            name.to_owned(),
            json!({"off": run(&comparison.off), "on": run(&comparison.on)}),
        );
    }

    // Errors: the message each bad input gets from the Rust API.
    let message = |result: Result<(), gyrostab::Error>| result.err().map(|e| e.to_string());
    let stand_in = vessels::jh750_stand_in();
    let errors = json!({
        "duration_negative": message(Simulation::builder().vessel(&stand_in).duration(-1.0).build().map(drop).map_err(Into::into)),
        "duration_nan": message(Simulation::builder().vessel(&stand_in).duration(f64::NAN).build().map(drop).map_err(Into::into)),
        "unstable_step": message(Simulation::builder().vessel(&stand_in).double_gyro(gyros::jh750_stand_in_pair()).duration(10.0).rk4(0.5).build().map(drop).map_err(Into::into)),
        "jonswap_nan_height": message(Jonswap::new(f64::NAN, 3.0, 3.3).map(drop).map_err(Into::into)),
        "wmo_code_12": message(WmoSeaState::from_code(12).map(drop).map_err(Into::into)),
        "components_zero": message(Simulation::builder().vessel(&stand_in).sea(Sea::irregular(WmoSeaState::from_code(3)?.spectrum()?, 1, 0, 8.0)).duration(10.0).build().map(drop).map_err(Into::into)),
        "monte_carlo_calm": message(Simulation::builder().vessel(&stand_in).duration(10.0).build().and_then(|s| gyrostab::sim::monte_carlo(&s, [1])).map(drop).map_err(Into::into)),
        "vessel_without_inertia": message(Vessel::builder().displacement_mass(1000.0).metacentric_height(1.0).beam(2.0).draft(0.5).waterline_length(6.0).build().map(drop).map_err(Into::into)),
        "unit_negative_gimbal": message(GyroUnit::builder().angular_momentum(500.0).gimbal_inertia(-0.6).build().map(drop).map_err(Into::into)),
        "bounds_inverted": message(Bounds::new(vec![1.0, 1.0], vec![0.0, 0.0]).map(drop).map_err(Into::into)),
    });

    let reference = json!({
        "errors": errors,
        "spectra": spectra,
        "synthesis": synthesis,
        "compare": compare,
        "custom": custom,
        "from_hull": from_hull,
        "frequency": frequency,
        "monte_carlo": monte_carlo,
        "bfo": bfo,
        "design": design,
        "bem": bem,
    });
    println!("{reference}");
    Ok(())
}
