//! Throughput of many 150 s double-gyro runs (the 7.5 m linear stand-in, its
//! counter-rotating pair with end stops at ±70°, RK4 at 0.01 s, 256 wave
//! components, every series recorded, metrics included): eight seeds run
//! one by one through `Simulation::run`, beside the same eight runs through
//! the ensemble, four to a vector of lanes. One thread each, so the ratio is
//! runs per second per core. The sea is steep enough for the gyros to reach
//! their stops.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use gyrostab::gyro::presets::jh750_stand_in_pair;
use gyrostab::hydro::presets::jh750_linear_stand_in;
use gyrostab::sea::Jonswap;
use gyrostab::sim::{Ensemble, Sea, Simulation, Trigonometry};
use std::hint::black_box;

const RUNS: u64 = 8;

fn simulations() -> Vec<Simulation> {
    let base = Simulation::builder()
        .vessel(&jh750_linear_stand_in())
        .double_gyro(jh750_stand_in_pair())
        .sea(Sea::irregular(
            Jonswap::new(0.82, 3.0, 3.3).unwrap(),
            0,
            256,
            8.0,
        ))
        .duration(150.0)
        .build()
        .unwrap();
    (1..=RUNS)
        .map(|seed| base.with_seed(seed).unwrap())
        .collect()
}

fn throughput(c: &mut Criterion) {
    let simulations = simulations();
    let on_stops = simulations
        .iter()
        .filter(|simulation| {
            let result = simulation.run().unwrap();
            result.metrics.precession[0].time_on_stops > 0.0
        })
        .count();
    assert!(on_stops > 0, "no run reaches the stops");
    // The ensemble runs on one thread, as the one-run loop does.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut group = c.benchmark_group("ensemble_8_runs_150s_double_gyro_with_stops");
    group.throughput(Throughput::Elements(RUNS));
    group.sample_size(20);
    group.bench_function("one_run_path", |b| {
        b.iter(|| {
            black_box(&simulations)
                .iter()
                .map(|simulation| simulation.run().unwrap().metrics.roll.standard_deviation)
                .sum::<f64>()
        })
    });
    for (name, trigonometry) in [
        ("ensemble_vector_trigonometry", Trigonometry::Vector),
        ("ensemble_library_trigonometry", Trigonometry::Library),
    ] {
        let ensemble = Ensemble::new().trigonometry(trigonometry);
        group.bench_function(name, |b| {
            b.iter(|| {
                pool.install(|| {
                    ensemble
                        .run(black_box(&simulations))
                        .into_iter()
                        .map(|result| result.unwrap().metrics.roll.standard_deviation)
                        .sum::<f64>()
                })
            })
        });
    }
    group.finish();
}

criterion_group!(benches, throughput);
criterion_main!(benches);
