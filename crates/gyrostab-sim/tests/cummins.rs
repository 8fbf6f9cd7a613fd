//! The Cummins equation in the simulation: radiation memory states and the
//! excitation transfer function, checked against the constant-coefficient
//! model they must reduce to, the frequency domain, a decay, and the slope
//! model they generalise.

use gyrostab_gyro::presets::jh750_stand_in_pair;
use gyrostab_hydro::{
    ExcitationCoefficients, HydrodynamicDatabase, Hydrodynamics, RadiationCoefficients,
    RadiationFitSettings, RadiationMemory, Vessel, presets,
};
use gyrostab_sea::{Jonswap, RegularWave};
use gyrostab_sim::frequency::LinearisedSystem;
use gyrostab_sim::{Sea, Simulation, WaveExcitationModel};
use nalgebra::{Complex, Matrix2, Vector2};

const GRAVITY: f64 = 9.80665;

fn roll(value: f64) -> Matrix2<f64> {
    Matrix2::new(0.0, 0.0, 0.0, value)
}

fn frequencies() -> Vec<f64> {
    (2..=160).map(|k| 0.05 * f64::from(k)).collect()
}

/// A database whose roll radiation is exactly `memory` above A(∞), or
/// constant `damping` without one; excitation if given.
fn database(
    infinite: f64,
    memory: Option<&RadiationMemory>,
    damping: f64,
    excitation: Option<ExcitationCoefficients>,
) -> HydrodynamicDatabase {
    let omegas = frequencies();
    let added = omegas
        .iter()
        .map(|&w| roll(infinite + memory.map_or(0.0, |m| m.added_inertia_above_infinite(w))))
        .collect();
    let radiation_damping = omegas
        .iter()
        .map(|&w| roll(memory.map_or(damping, |m| m.damping(w))))
        .collect();
    let radiation = RadiationCoefficients::new(omegas, added, radiation_damping)
        .unwrap()
        .with_added_mass_infinite(roll(infinite))
        .unwrap();
    HydrodynamicDatabase {
        radiation,
        excitation,
        roll_stiffness: None,
        density: 1025.0,
        gravity: GRAVITY,
    }
}

/// A memory of about the stand-in's roll frequency: B(3 rad/s) = 500
/// N m s/rad, A(0) − A(∞) = 167 kg m².
fn memory() -> RadiationMemory {
    RadiationMemory::from_blocks(&[[9.0, 3.0, 0.0, 1500.0]]).unwrap()
}

fn with_hydrodynamics(database: HydrodynamicDatabase) -> Vessel {
    let boat = presets::jh750_linear_stand_in();
    let hydrodynamics = Hydrodynamics::new(database, RadiationFitSettings::default()).unwrap();
    boat.to_builder()
        .hydrodynamics(hydrodynamics)
        .build()
        .unwrap()
}

fn irregular() -> Sea {
    Sea::irregular(Jonswap::new(0.5, 3.0, 3.3).unwrap(), 4, 256, 8.0)
}

#[test]
fn constant_coefficients_reduce_exactly_to_the_constant_model() {
    let boat = presets::jh750_linear_stand_in();
    let (added, extra) = (boat.added_inertia(), 300.0);
    let cummins = with_hydrodynamics(database(added, None, extra, None));
    assert!(cummins.roll_model().memory().is_none());
    let constant = boat
        .to_builder()
        .linear_damping(boat.damping().linear() + extra)
        .build()
        .unwrap();
    let run = |vessel: &Vessel| {
        Simulation::builder()
            .vessel(vessel)
            .double_gyro(jh750_stand_in_pair())
            .sea(irregular())
            .duration(60.0)
            .build()
            .unwrap()
            .compare()
            .unwrap()
    };
    let (a, b) = (run(&cummins), run(&constant));
    let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.on.series.roll), bits(&b.on.series.roll));
    assert_eq!(bits(&a.off.series.roll), bits(&b.off.series.roll));
}

#[test]
fn regular_wave_roll_meets_the_frequency_domain_with_the_memory_on() {
    let vessel = with_hydrodynamics(database(600.0, Some(&memory()), 0.0, None));
    let slope_amplitude = 0.001;
    for gyros in [false, true] {
        let mut worst: f64 = 0.0;
        for k in 0..10 {
            let omega = 1.5 + 0.33 * f64::from(k);
            let period = std::f64::consts::TAU / omega;
            let wave = RegularWave::from_slope_amplitude(slope_amplitude, period).unwrap();
            let mut builder = Simulation::builder()
                .vessel(&vessel)
                .sea(Sea::Regular(wave))
                .duration(150.0);
            if gyros {
                builder = builder.double_gyro(jh750_stand_in_pair());
            }
            let simulation = builder.build().unwrap();
            let run = simulation.run().unwrap();
            // The steady amplitude over the last 30 s.
            let start = run.series.time.iter().position(|&t| t >= 120.0).unwrap();
            let simulated = run.series.roll[start..]
                .iter()
                .fold(0.0_f64, |m, v| m.max(v.abs()));
            let system = if gyros {
                LinearisedSystem::new(simulation.roll_model(), simulation.units()).unwrap()
            } else {
                LinearisedSystem::without_gyros(simulation.roll_model()).unwrap()
            };
            assert!(system.memory().is_some());
            let predicted = system.roll_per_slope(omega).norm() * slope_amplitude;
            let error = (simulated / predicted - 1.0).abs();
            worst = worst.max(error);
            assert!(
                error < 0.02,
                "gyros {gyros}, ω = {omega}: {simulated} vs {predicted}"
            );
        }
        // Far inside the 2 % the issue asks: both are the same linear model.
        assert!(worst < 0.005, "gyros {gyros}: worst {worst}");
    }
}

#[test]
fn a_decay_recovers_the_damping_of_the_linearised_system() {
    let vessel = with_hydrodynamics(database(600.0, Some(&memory()), 0.0, None));
    let simulation = Simulation::builder()
        .vessel(&vessel)
        .initial_roll(0.05, 0.0)
        .duration(40.0)
        .build()
        .unwrap();
    let run = simulation.run_gyros_off().unwrap();
    let roll = &run.series.roll;
    let peaks: Vec<f64> = (1..roll.len() - 1)
        .filter(|&i| roll[i] > roll[i - 1] && roll[i] >= roll[i + 1] && roll[i] > 0.0)
        .map(|i| roll[i])
        .collect();
    // The memory's own modes die out in the first cycles; the roll mode
    // then decays alone.
    let (first, last, cycles) = (peaks[3], peaks[9], 6.0);
    let decrement: f64 = (first / last).ln() / cycles;
    let zeta = decrement / (4.0 * std::f64::consts::PI.powi(2) + decrement * decrement).sqrt();
    let system = LinearisedSystem::without_gyros(simulation.roll_model()).unwrap();
    let roll_pole = system
        .poles()
        .unwrap()
        .into_iter()
        .filter(|p| p.im > 0.0)
        .min_by(|a, b| (a.norm() - 2.86).abs().total_cmp(&(b.norm() - 2.86).abs()))
        .unwrap();
    let expected = -roll_pole.re / roll_pole.norm();
    // Radiation damping on top of the viscous ζ = 0.05.
    assert!(expected > 0.06, "{expected}");
    assert!(
        (zeta / expected - 1.0).abs() < 0.01,
        "decay {zeta} vs pole {expected}"
    );
}

/// `boat` with the memory above and an excitation database holding the
/// long-wave Froude–Krylov moment X(ω, 90°) = −i Δ·GM·k: the slope model's
/// moment (r = 1) as a transfer function.
fn froude_krylov_vessel(boat: &Vessel) -> Vessel {
    let moment_per_slope = boat.displacement_weight() * boat.metacentric_height();
    let omegas = frequencies();
    let force = omegas
        .iter()
        .map(|&w| {
            let k = w * w / GRAVITY;
            Vector2::new(
                Complex::new(0.0, 0.0),
                Complex::new(0.0, -moment_per_slope * k),
            )
        })
        .collect();
    let excitation =
        ExcitationCoefficients::new(omegas, vec![std::f64::consts::FRAC_PI_2], force).unwrap();
    with_hydrodynamics(database(600.0, Some(&memory()), 0.0, Some(excitation)))
}

#[test]
fn the_froude_krylov_transfer_function_is_the_slope_model() {
    // X(ω, 90°) = −i Δ·GM·k: the slope model's moment, as a transfer
    // function (r = 1).
    let boat = presets::jh750_linear_stand_in();
    let vessel = froude_krylov_vessel(&boat);
    let run = |model: WaveExcitationModel| {
        Simulation::builder()
            .vessel(&vessel)
            .double_gyro(jh750_stand_in_pair())
            .sea(irregular())
            .wave_excitation(model)
            .duration(100.0)
            .build()
            .unwrap()
            .run()
            .unwrap()
    };
    let (transfer, slope) = (
        run(WaveExcitationModel::Transfer),
        run(WaveExcitationModel::Slope),
    );
    let scale = slope.metrics.roll.max_abs;
    let worst = transfer
        .series
        .roll
        .iter()
        .zip(&slope.series.roll)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    // The only difference: X is interpolated linearly between database
    // frequencies 0.05 rad/s apart, while k ∝ ω² curves (a relative error
    // up to Δω²/(4ω²), 1e-4 at 2.5 rad/s).
    assert!(worst < 5e-4 * scale, "{worst} of {scale}");
    assert!(worst > 0.0);
    // A vessel without an excitation database cannot take the transfer
    // function.
    let plain = Simulation::builder()
        .vessel(&boat)
        .sea(irregular())
        .wave_excitation(WaveExcitationModel::Transfer)
        .duration(10.0)
        .build();
    assert!(plain.is_err());
}

#[test]
fn the_built_in_boat_meets_its_database_rao_gyros_off_and_on() {
    // Regular beam waves on the stand-in with its BEM database, against
    // the frequency-domain RAO from the database directly: at each ω,
    // (C44 − ω²(I44 + A44(ω)) + iω(B_visc + B44(ω)) + gyros)⁻¹ X44(ω, 90°).
    // Held in sway (the roll–roll entries alone) and free to sway (the
    // sway eliminated, whose roll meets the coupled 2 × 2 solution of the
    // database: gyrostab-hydro's free_sway tests).
    use gyrostab_sim::frequency::LinearGyro;
    for vessel in [
        presets::jh750_bem_stand_in(),
        presets::jh750_bem_free_sway_stand_in(),
    ] {
        let hydrodynamics = vessel.hydrodynamics().unwrap().clone();
        let amplitude = 0.005;
        for gyros in [false, true] {
            let mut worst: f64 = 0.0;
            for k in 0..10 {
                let omega = 1.5 + 0.33 * f64::from(k);
                let wave = RegularWave::new(amplitude, std::f64::consts::TAU / omega).unwrap();
                let mut builder = Simulation::builder()
                    .vessel(&vessel)
                    .sea(Sea::Regular(wave))
                    .duration(150.0);
                if gyros {
                    builder = builder.double_gyro(jh750_stand_in_pair());
                }
                let simulation = builder.build().unwrap();
                let run = simulation.run().unwrap();
                let start = run.series.time.iter().position(|&t| t >= 120.0).unwrap();
                let simulated = run.series.roll[start..]
                    .iter()
                    .fold(0.0_f64, |m, v| m.max(v.abs()));
                let linear_gyros: Vec<LinearGyro> = if gyros {
                    simulation
                        .units()
                        .iter()
                        .map(|unit| LinearGyro::from_unit(unit).unwrap())
                        .collect()
                } else {
                    Vec::new()
                };
                let system = LinearisedSystem::from_parts(
                    vessel.roll_inertia() + hydrodynamics.added_inertia(omega).unwrap(),
                    vessel.damping().linear() + hydrodynamics.radiation_damping(omega).unwrap(),
                    simulation.roll_model().upright_stiffness(),
                    1.0,
                    linear_gyros,
                )
                .unwrap();
                let excitation = hydrodynamics
                    .roll_excitation(omega, std::f64::consts::FRAC_PI_2)
                    .unwrap();
                let predicted = (system.roll_per_moment(omega) * excitation).norm() * amplitude;
                let error = (simulated / predicted - 1.0).abs();
                worst = worst.max(error);
                assert!(
                    error < 0.02,
                    "gyros {gyros}, ω = {omega}: {simulated} vs {predicted}"
                );
            }
            eprintln!("gyros {gyros}: worst relative difference {worst:.4}");
        }
    }
}

/// σ of the roll over `seeds` time-domain runs of `duration`, pooled.
fn pooled_roll_std(simulation: &Simulation, seeds: u64, gyros: bool) -> f64 {
    let mut sum_of_squares = 0.0;
    let mut count = 0usize;
    for seed in 0..seeds {
        let run = simulation.with_seed(seed).unwrap();
        let result = if gyros {
            run.run().unwrap()
        } else {
            run.run_gyros_off().unwrap()
        };
        // The first 30 s are the start-up transient.
        let start = result.series.time.iter().position(|&t| t >= 30.0).unwrap();
        for roll in &result.series.roll[start..] {
            sum_of_squares += roll * roll;
            count += 1;
        }
    }
    (sum_of_squares / count as f64).sqrt()
}

#[test]
fn the_frequency_domain_takes_the_hulls_excitation_as_the_time_domain_does() {
    use gyrostab_sim::frequency::predict_vessel_in_sea;
    // The built-in boat with its BEM database in a mild beam sea (σ_φ about
    // 0.8°: the roll stays on the linear part of the hull's GZ and the
    // precession far from the stops; at Hs 0.15 m, σ_φ 4.4°, the time
    // domain rolls 7 % more than the linear prediction): the
    // frequency-domain σ from S_M = |X44|² S_ζ against 16 seeds of the
    // time domain's transfer excitation.
    let vessel = presets::jh750_bem_stand_in();
    let sea = Jonswap::new(0.03, 3.0, 3.3).unwrap();
    let cutoff = 6.0;
    let pair = jh750_stand_in_pair();
    let prediction = predict_vessel_in_sea(
        &vessel,
        pair.units(),
        &sea,
        cutoff,
        WaveExcitationModel::Automatic,
    )
    .unwrap();
    let simulation = Simulation::builder()
        .vessel(&vessel)
        .double_gyro(pair)
        .sea(Sea::irregular(sea, 0, 256, cutoff))
        .duration(180.0)
        .build()
        .unwrap();
    for (gyros, predicted) in [
        (false, prediction.off.roll_std),
        (true, prediction.on.roll_std),
    ] {
        let simulated = pooled_roll_std(&simulation, 16, gyros);
        let error = simulated / predicted - 1.0;
        eprintln!(
            "gyros {gyros}: σ_φ time {:.4}°, frequency {:.4}°, {:+.2} %",
            simulated.to_degrees(),
            predicted.to_degrees(),
            100.0 * error
        );
        assert!(
            error.abs() < 0.05,
            "gyros {gyros}: {simulated} vs {predicted}"
        );
    }
    // The slope model predicts another roll for this hull: the database's
    // excitation is not Δ·GM·k.
    let slope = predict_vessel_in_sea(
        &vessel,
        jh750_stand_in_pair().units(),
        &sea,
        cutoff,
        WaveExcitationModel::Slope,
    )
    .unwrap();
    assert!((slope.off.roll_std / prediction.off.roll_std - 1.0).abs() > 0.05);
}

#[test]
fn the_froude_krylov_moment_spectrum_is_the_slope_spectrum() {
    use gyrostab_sim::frequency::predict_vessel_in_sea;
    // X(ω, 90°) = −i Δ·GM·k as a database: the frequency domain's moment
    // spectrum |X|² S_ζ is the slope model's (Δ·GM)² k² S_ζ, up to the
    // linear interpolation of k ∝ ω² between database frequencies.
    let boat = presets::jh750_linear_stand_in();
    let vessel = froude_krylov_vessel(&boat);
    let sea = Jonswap::new(0.5, 3.0, 3.3).unwrap();
    let pair = jh750_stand_in_pair();
    let predict = |model| predict_vessel_in_sea(&vessel, pair.units(), &sea, 8.0, model).unwrap();
    let (transfer, slope) = (
        predict(WaveExcitationModel::Transfer),
        predict(WaveExcitationModel::Slope),
    );
    for (a, b) in [
        (transfer.off.roll_std, slope.off.roll_std),
        (transfer.on.roll_std, slope.on.roll_std),
        (transfer.on.precession_std[0], slope.on.precession_std[0]),
    ] {
        assert!((a / b - 1.0).abs() < 2e-4, "{a} vs {b}");
    }
    // Above the database's highest frequency the excitation is unknown.
    let refused = predict_vessel_in_sea(
        &vessel,
        pair.units(),
        &sea,
        9.0,
        WaveExcitationModel::Transfer,
    );
    assert!(refused.is_err_and(|error| error.to_string().contains("cutoff")));
    // Without a database the transfer model is refused, named.
    let plain = predict_vessel_in_sea(
        &boat,
        pair.units(),
        &sea,
        8.0,
        WaveExcitationModel::Transfer,
    );
    assert!(plain.is_err_and(|error| error.to_string().contains("excitation")));
}
