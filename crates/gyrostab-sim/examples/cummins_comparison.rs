//! The 7.5 m hull stand-in three ways, in three short beam seas, gyros off
//! and on: with the assumed constant coefficients (A44 = 0.2 I44, ζ = 0.05,
//! the slope model's wave moment), with its BEM database's radiation memory
//! under the slope model, with the memory and the hull's excitation
//! transfer function, and the same free to sway (the sway equation
//! eliminated from the database). The figures of docs/validation.md's "Hydrodynamics
//! from the hull".
//!
//! ```sh
//! cargo run --release -p gyrostab-sim --example cummins_comparison
//! ```

use gyrostab_gyro::presets::jh750_stand_in_pair;
use gyrostab_hydro::Vessel;
use gyrostab_hydro::presets::{jh750_bem_free_sway_stand_in, jh750_bem_stand_in, jh750_stand_in};
use gyrostab_sea::Jonswap;
use gyrostab_sim::frequency::LinearisedSystem;
use gyrostab_sim::{Sea, Simulation, WaveExcitationModel};

fn roll_mode(vessel: &Vessel) -> (f64, f64) {
    let system = LinearisedSystem::without_gyros(&vessel.roll_model()).expect("stable upright");
    // The roll mode: the complex pole nearest the undamped frequency.
    let target = vessel
        .roll_model()
        .natural_frequency()
        .expect("stable upright");
    let pole = system
        .poles()
        .expect("poles")
        .into_iter()
        .filter(|p| p.im > 0.0)
        .min_by(|a, b| {
            (a.norm() - target)
                .abs()
                .total_cmp(&(b.norm() - target).abs())
        })
        .expect("a roll mode");
    (std::f64::consts::TAU / pole.im, -pole.re / pole.norm())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let constant = jh750_stand_in();
    let bem = jh750_bem_stand_in();
    let free = jh750_bem_free_sway_stand_in();
    let hydrodynamics = bem
        .hydrodynamics()
        .expect("the BEM stand-in has a database");
    let fit = hydrodynamics.fit().expect("a memory model");
    println!(
        "A44(inf) {:.1} kg m2 (assumed 0.2 I44: {:.1}); memory order {}, fit error {:.2} %, passive {}",
        hydrodynamics.added_inertia_infinite(),
        constant.added_inertia(),
        fit.order,
        100.0 * fit.error,
        fit.passive
    );
    let free_hydrodynamics = free.hydrodynamics().expect("a database");
    let free_fit = free_hydrodynamics.fit().expect("a memory model");
    println!(
        "free to sway: A44(inf) {:.1} kg m2; memory order {}, fit error {:.2} %, passive {}",
        free_hydrodynamics.added_inertia_infinite(),
        free_fit.order,
        100.0 * free_fit.error,
        free_fit.passive
    );
    for (name, vessel) in [
        ("constant", &constant),
        ("BEM", &bem),
        ("BEM free to sway", &free),
    ] {
        let (period, zeta) = roll_mode(vessel);
        println!("{name}: damped roll period {period:.3} s, roll-mode damping ratio {zeta:.4}");
    }
    println!();
    println!("| sea (JONSWAP, γ 3.3) | model | roll std off (deg) | on (deg) | reduction |");
    println!("| --- | --- | --- | --- | --- |");
    let cases = [
        (
            "constant coefficients, slope",
            &constant,
            WaveExcitationModel::Slope,
        ),
        ("BEM memory, slope", &bem, WaveExcitationModel::Slope),
        (
            "BEM memory, hull transfer",
            &bem,
            WaveExcitationModel::Transfer,
        ),
        (
            "BEM free to sway, hull transfer",
            &free,
            WaveExcitationModel::Transfer,
        ),
    ];
    for (hs, tp) in [(0.3, 2.5), (0.5, 3.0), (1.0, 4.0)] {
        for (label, vessel, excitation) in cases {
            let simulation = Simulation::builder()
                .vessel(vessel)
                .double_gyro(jh750_stand_in_pair())
                .sea(Sea::irregular(Jonswap::new(hs, tp, 3.3)?, 1, 256, 6.0))
                .wave_excitation(excitation)
                .duration(600.0)
                .build()?;
            let comparison = simulation.compare()?;
            let capsized = |run: &gyrostab_sim::RunResult| run.metrics.capsize.is_some();
            let figure = |run: &gyrostab_sim::RunResult| {
                let std = run.metrics.roll.standard_deviation.to_degrees();
                match &run.metrics.capsize {
                    Some(capsize) => format!("{std:.2}, capsized at {:.0} s", capsize.time),
                    None => format!("{std:.2}"),
                }
            };
            // A reduction between runs cut short by a capsize is no figure.
            let reduction = if capsized(&comparison.off) || capsized(&comparison.on) {
                "undefined (capsize)".to_owned()
            } else {
                format!(
                    "{:.1} %",
                    100.0 * comparison.reduction.by_standard_deviation
                )
            };
            println!(
                "| Hs {hs} m, Tp {tp} s | {label} | {} | {} | {reduction} |",
                figure(&comparison.off),
                figure(&comparison.on),
            );
        }
    }
    Ok(())
}
