//! The Rust side of the numba peers (`benches/python/numba_peers.py`): the
//! inputs and our results of the two benchmark cases, as JSON, so that the
//! numba versions run the same problems and are checked against our
//! integrators (serde_json writes each f64 in the shortest form that reads
//! back to the same bits).
//!
//! 1. The seed paper's four-state system ([`PaperRollSystem::stand_in_vessel`],
//!    moment by `sin` at every stage): its constants and `Rk4`'s final
//!    state after 15,000 steps of 0.01 s from rest, final state only and
//!    with every step stored.
//! 2. The 150 s double-gyro simulation of `benches/benches/sim.rs`: the roll
//!    model's and both units' parameters (everything `RollModel` and
//!    `GyroUnit::coupling` use: damping, restoring, wave moment, precession
//!    damping, spring, pendulum, end stops), the wave-slope table the
//!    integrator reads (checked here, sample by sample, against the
//!    simulation's own record), and `Simulation::run()`'s roll and
//!    precession series.
//!
//! Usage: `cargo run --release -p gyrostab-benches --bin numba_reference -- OUTPUT.json`
//! (the file is written whole or not at all).

use std::error::Error;
use std::path::{Path, PathBuf};

use gyrostab::gyro::GyroUnit;
use gyrostab::gyro::presets::jh750_stand_in_pair;
use gyrostab::hydro::Restoring;
use gyrostab::hydro::presets::jh750_linear_stand_in;
use gyrostab::ode::{Integrator, Output, Rk4, SVector, TimeSpan, Trajectory};
use gyrostab::sea::{IrregularWave, Jonswap};
use gyrostab::sim::{Sea, Simulation};
use gyrostab_benches::PaperRollSystem;
use serde_json::{Value, json};

const DURATION: f64 = 150.0;
const STEP: f64 = 0.01;
const COMPONENTS: usize = 256;
const CUTOFF: f64 = 8.0;
const SEED: u64 = 7;
const HS: f64 = 0.82;
const TP: f64 = 3.0;
const GAMMA: f64 = 3.3;

type BoxResult<T> = Result<T, Box<dyn Error>>;

/// The paper system's constants and our RK4's final state.
fn paper_system() -> BoxResult<Value> {
    let system = PaperRollSystem::stand_in_vessel();
    let span = TimeSpan::new(0.0, DURATION)?;
    let rk4 = Rk4::new(STEP)?;
    let final_only = rk4.solve(&system, span, SVector::zeros())?.y;
    let mut trajectory = Trajectory::with_capacity(15_001);
    rk4.integrate(
        &system,
        span,
        SVector::<f64, 4>::zeros(),
        Output::EveryStep,
        &mut trajectory,
        &[],
    )?;
    let stored_final = trajectory
        .states
        .last()
        .ok_or("the stored RK4 trajectory is empty")?;
    Ok(json!({
        "inertia": system.inertia,
        "c1": system.c1,
        "c3": system.c3,
        "k1": system.k1,
        "k3": system.k3,
        "k5": system.k5,
        "h0": system.h0,
        "gimbal_inertia": system.gimbal_inertia,
        "precession_damping": system.precession_damping,
        "moment_amplitude": system.moment_amplitude,
        "moment_frequency": system.moment_frequency,
        "step": STEP,
        "duration": DURATION,
        "steps": rk4.step_count(span),
        "final_state": final_only.as_slice(),
        "stored_points": trajectory.states.len(),
        "stored_final_state": stored_final.as_slice(),
    }))
}

/// One unit's parameters, as `GyroUnit::coupling` uses them.
fn unit_parameters<C>(unit: &GyroUnit<C>) -> Value {
    let stops = unit.end_stops().map(|stops| {
        json!({
            "max_angle": stops.max_angle(),
            "natural_frequency": stops.natural_frequency(),
            "damping_ratio": stops.damping_ratio(),
        })
    });
    json!({
        "angular_momentum": unit.angular_momentum(),
        "gimbal_inertia": unit.gimbal_inertia(),
        "damping": unit.damping(),
        "quadratic_damping": unit.quadratic_damping(),
        "spring": unit.spring(),
        "pendulum_moment": unit.pendulum_moment(),
        "end_stops": stops,
    })
}

/// The simulation's parameters, record and our series.
fn simulation() -> BoxResult<Value> {
    let vessel = jh750_linear_stand_in();
    let spectrum = Jonswap::new(HS, TP, GAMMA)?;
    let simulation = Simulation::builder()
        .vessel(&vessel)
        .double_gyro(jh750_stand_in_pair())
        .sea(Sea::irregular(spectrum, SEED, COMPONENTS, CUTOFF))
        .duration(DURATION)
        .rk4(STEP)
        .build()?;
    let roll = *simulation.roll_model();
    if roll.memory().is_some() {
        return Err("the numba peer has no radiation memory; the stand-in should have none".into());
    }
    let gm = match roll.restoring() {
        Restoring::Linear { gm } => gm,
        other => {
            return Err(format!("the numba peer assumes linear restoring, got {other:?}").into());
        }
    };
    // The record the simulation synthesises (`Sea::realise`: tabulated at
    // half the RK4 step), rebuilt here to hand its samples over, and
    // checked sample by sample against the simulation's own record.
    let table_step = 0.5 * STEP;
    let table = IrregularWave::builder(&spectrum)
        .seed(SEED)
        .duration(DURATION)
        .components(COMPONENTS)
        .cutoff(CUTOFF)
        .build_sampled(table_step)?;
    let record = simulation.record();
    for (index, &sample) in table.slope_samples().iter().enumerate() {
        let own = record.slope(index as f64 * table_step);
        if own.to_bits() != sample.to_bits() {
            return Err(format!(
                "wave_slope sample {index}: the rebuilt table has {sample}, the simulation's record {own}"
            )
            .into());
        }
    }
    let result = simulation.run()?;
    let series = &result.series;
    let damping = roll.damping();
    Ok(json!({
        "duration": DURATION,
        "step": STEP,
        "output_interval": simulation.output_interval(),
        "sea": {"spectrum": "JONSWAP", "hs": HS, "tp": TP, "gamma": GAMMA,
                "components": COMPONENTS, "cutoff": CUTOFF, "seed": SEED},
        "roll_model": {
            "total_inertia": roll.total_inertia(),
            "weight": roll.weight(),
            "metacentric_height": roll.metacentric_height(),
            "restoring_gm": gm,
            "wave_slope_coefficient": roll.wave_slope_coefficient(),
            "linear_damping": damping.linear(),
            "quadratic_damping": damping.quadratic(),
            "cubic_damping": damping.cubic(),
        },
        "units": simulation.units().iter().map(unit_parameters).collect::<Vec<_>>(),
        "table_step": table_step,
        "slope_samples": table.slope_samples(),
        "time": series.time,
        "roll": series.roll,
        "roll_rate": series.roll_rate,
        "precession": series.units.iter().map(|u| u.precession.clone()).collect::<Vec<_>>(),
        "precession_rate": series.units.iter().map(|u| u.precession_rate.clone()).collect::<Vec<_>>(),
        "roll_max_abs": result.metrics.roll.max_abs,
        "max_precession": result.metrics.max_precession,
    }))
}

/// Writes `text` to `path` through a temporary file beside it, so that a
/// failure leaves no half-written output.
fn write_whole(path: &Path, text: &str) -> BoxResult<()> {
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".partial");
    let temporary = PathBuf::from(temporary);
    std::fs::write(&temporary, text)
        .map_err(|error| format!("writing {}: {error}", temporary.display()))?;
    std::fs::rename(&temporary, path).map_err(|error| {
        let _ = std::fs::remove_file(&temporary);
        format!(
            "renaming {} to {}: {error}",
            temporary.display(),
            path.display()
        )
    })?;
    Ok(())
}

fn main() -> BoxResult<()> {
    let mut arguments = std::env::args_os().skip(1);
    let (Some(output), None) = (arguments.next(), arguments.next()) else {
        return Err(
            "usage: numba_reference OUTPUT.json (exactly one argument, the output path)".into(),
        );
    };
    let output = PathBuf::from(output);
    let document = json!({
        "paper_system": paper_system()?,
        "simulation": simulation()?,
    });
    write_whole(&output, &serde_json::to_string(&document)?)?;
    eprintln!("wrote {}", output.display());
    Ok(())
}
