//! One 150 s irregular-sea simulation of the 7.5 m stand-in with its double
//! gyro (RK4 at 0.01 s, 256 wave components), wave synthesis included,
//! beside the same run for a new seed in a simulator that keeps its memory
//! and the same coupled equations handed to `ode_solvers`' RK4; and a
//! sweep of 5 sea states × 20 seeds.

use criterion::{Criterion, criterion_group, criterion_main};
use gyrostab::gyro::presets::jh750_stand_in_pair;
use gyrostab::hydro::presets::jh750_linear_stand_in;
use gyrostab::sea::{IrregularWave, Jonswap, PiersonMoskowitz};
use gyrostab::sim::{Sea, Simulation, Simulator, monte_carlo};
use std::hint::black_box;

const DURATION: f64 = 150.0;
const STEP: f64 = 0.01;
const COMPONENTS: usize = 256;
const CUTOFF: f64 = 8.0;

type PeerState = ode_solvers::Vector6<f64>;

fn single_run(c: &mut Criterion) {
    // The linear stand-in: the figures in docs/benchmarks.md were measured
    // on it (the hull stand-in's tabulated GZ is another restoring law).
    let vessel = jh750_linear_stand_in();
    let spectrum = Jonswap::new(0.82, 3.0, 3.3).unwrap();
    let mut group = c.benchmark_group("sim_150s_double_gyro_rk4_0.01_256_components");
    group.bench_function("gyrostab_build_and_run", |b| {
        b.iter(|| {
            Simulation::builder()
                .vessel(&vessel)
                .double_gyro(jh750_stand_in_pair())
                .sea(Sea::irregular(spectrum, black_box(7), COMPONENTS, CUTOFF))
                .duration(DURATION)
                .build()
                .unwrap()
                .run()
                .unwrap()
                .metrics
                .roll
        })
    });
    // The same run for a new seed in a simulation and a simulator that keep
    // their memory: the record synthesised into the table of the last one
    // (the spectrum's cells not integrated again: their energies do not
    // depend on the seed), the series written into the last run's. The
    // step check and the spectrum's scan, done once by `build`, are the
    // only work left out (0.02 ms).
    group.bench_function("gyrostab_reseed_and_run_in_simulator", |b| {
        let mut simulation = Simulation::builder()
            .vessel(&vessel)
            .double_gyro(jh750_stand_in_pair())
            .sea(Sea::irregular(spectrum, 7, COMPONENTS, CUTOFF))
            .duration(DURATION)
            .build()
            .unwrap();
        let mut simulator = Simulator::new();
        b.iter(|| {
            simulation.reseed(black_box(7)).unwrap();
            simulation.run_in(&mut simulator).unwrap().metrics.roll
        })
    });
    // The peer: the same record synthesised the same way, the same roll and
    // gyro equations, integrated by `ode_solvers::Rk4` (which stores every
    // step, as our run does on its 0.01 s grid). Its stage times accumulate
    // round-off and drift off the table's grid, where the record would sum
    // 256 sines; the peer therefore reads the nearest table sample.
    group.bench_function("ode_solvers_rk4_same_equations", |b| {
        let roll = vessel.roll_model();
        let units = jh750_stand_in_pair().into_units();
        b.iter(|| {
            let record = IrregularWave::builder(&spectrum)
                .seed(black_box(7))
                .duration(DURATION)
                .components(COMPONENTS)
                .cutoff(CUTOFF)
                .build_sampled(0.5 * STEP)
                .unwrap();
            let system = Coupled {
                roll,
                units: &units,
                slope: record.slope_samples(),
                inverse_step: 2.0 / STEP,
            };
            let mut stepper =
                ode_solvers::Rk4::new(system, 0.0, PeerState::zeros(), DURATION, STEP);
            stepper.integrate().unwrap();
            stepper.y_out().len()
        })
    });
    group.finish();
}

struct Coupled<'a> {
    roll: gyrostab::hydro::RollModel,
    units: &'a [gyrostab::gyro::GyroUnit; 2],
    slope: &'a [f64],
    inverse_step: f64,
}

impl ode_solvers::System<f64, PeerState> for Coupled<'_> {
    fn system(&self, t: f64, y: &PeerState, dy: &mut PeerState) {
        let sample = ((t * self.inverse_step + 0.5) as usize).min(self.slope.len() - 1);
        let mut moment = self.roll.wave_moment(self.slope[sample]);
        for (index, unit) in self.units.iter().enumerate() {
            let (beta, beta_rate) = (y[2 + 2 * index], y[3 + 2 * index]);
            let (acceleration, roll_torque) = unit.coupling(y[1], beta, beta_rate, t);
            moment += roll_torque;
            dy[2 + 2 * index] = beta_rate;
            dy[3 + 2 * index] = acceleration;
        }
        dy[0] = y[1];
        dy[1] = self.roll.roll_acceleration(y[0], y[1], moment);
    }
}

fn sweep(c: &mut Criterion) {
    let vessel = jh750_linear_stand_in();
    // The seed paper's sea states 1–5 at their middle heights, with the
    // North Atlantic's most probable modal periods (7.5 s where the table
    // has none, as for sea state 1).
    let simulations: Vec<Simulation> = [
        (0.05, 7.5),
        (0.25, 7.5),
        (0.82, 7.5),
        (1.9, 8.8),
        (3.2, 9.7),
    ]
    .into_iter()
    .map(|(hs, tp)| {
        Simulation::builder()
            .vessel(&vessel)
            .double_gyro(jh750_stand_in_pair())
            .sea(Sea::irregular(
                PiersonMoskowitz::from_hs_tp(hs, tp).unwrap(),
                0,
                COMPONENTS,
                CUTOFF,
            ))
            .duration(DURATION)
            .build()
            .unwrap()
    })
    .collect();
    let mut group = c.benchmark_group("sweep_5_sea_states_x_20_seeds_off_and_on");
    group.sample_size(10);
    group.bench_function("gyrostab_monte_carlo", |b| {
        b.iter(|| {
            simulations
                .iter()
                .map(|simulation| monte_carlo(simulation, 1..=20).unwrap().reduction_std.mean)
                .sum::<f64>()
        })
    });
    group.finish();
}

criterion_group!(benches, single_run, sweep);
criterion_main!(benches);
