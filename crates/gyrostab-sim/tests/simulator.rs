//! A simulator's kept memory changes no result: a run in a reused
//! simulator, and a reseeded simulation, give what a fresh one gives, bit
//! for bit, whatever ran before (another length, seed, sea, method or
//! number of units).

use gyrostab_gyro::presets::{jh750_stand_in_pair, jh750_stand_in_unit};
use gyrostab_hydro::presets::{jh750_bem_stand_in, jh750_stand_in};
use gyrostab_sea::{Jonswap, RegularWave};
use gyrostab_sim::{RunResult, Sea, SimError, Simulation, Simulator};

fn jonswap(hs: f64, tp: f64, seed: u64, cutoff: f64) -> Sea {
    Sea::irregular(Jonswap::new(hs, tp, 3.3).unwrap(), seed, 128, cutoff)
}

fn pair_in(sea: Sea, duration: f64) -> Simulation {
    Simulation::builder()
        .vessel(&jh750_stand_in())
        .double_gyro(jh750_stand_in_pair())
        .sea(sea)
        .duration(duration)
        .build()
        .unwrap()
}

/// Every series and metric, bit for bit (`PartialEq` of f64 would let
/// 0.0 equal −0.0).
fn assert_same_bits(a: &RunResult, b: &RunResult, what: &str) {
    assert_eq!(format!("{a:?}"), format!("{b:?}"), "{what}");
    let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.series.roll), bits(&b.series.roll), "{what}");
    assert_eq!(
        bits(&a.series.wave_slope),
        bits(&b.series.wave_slope),
        "{what}"
    );
}

#[test]
fn a_reused_simulator_gives_the_fresh_result_whatever_ran_before() {
    let one_unit = Simulation::builder()
        .vessel(&jh750_stand_in())
        .unit(jh750_stand_in_unit())
        .sea(jonswap(0.8, 3.0, 4, 8.0))
        .duration(40.0)
        .build()
        .unwrap();
    let three_units = one_unit
        .with_units(vec![one_unit.units()[0].clone(); 3])
        .unwrap();
    let regular = Simulation::builder()
        .vessel(&jh750_stand_in())
        .double_gyro(jh750_stand_in_pair())
        .sea(Sea::Regular(RegularWave::new(0.3, 2.8).unwrap()))
        .duration(30.0)
        .build()
        .unwrap();
    let adaptive = Simulation::builder()
        .vessel(&jh750_stand_in())
        .double_gyro(jh750_stand_in_pair())
        .sea(jonswap(0.5, 3.0, 2, 8.0))
        .duration(20.0)
        .dormand_prince(1e-8, 1e-10)
        .build()
        .unwrap();
    // A vessel with a radiation memory and the hull's excitation.
    let memory = Simulation::builder()
        .vessel(&jh750_bem_stand_in())
        .double_gyro(jh750_stand_in_pair())
        .sea(jonswap(1.0, 3.0, 6, 5.0))
        .duration(50.0)
        .build()
        .unwrap();
    let runs = [
        ("long pair", pair_in(jonswap(0.8, 3.0, 1, 8.0), 120.0)),
        (
            "short pair, rough",
            pair_in(jonswap(3.2, 4.0, 9, 8.0), 30.0),
        ),
        ("one unit", one_unit),
        ("three units", three_units),
        ("regular", regular),
        ("adaptive", adaptive),
        ("memory", memory),
    ];
    let fresh: Vec<(RunResult, RunResult)> = runs
        .iter()
        .map(|(_, simulation)| {
            (
                simulation.run_gyros_off().unwrap(),
                simulation.run().unwrap(),
            )
        })
        .collect();
    let mut simulator = Simulator::new();
    // Forwards and backwards, so that each run follows a longer and a
    // shorter one, with more and fewer units.
    let order: Vec<usize> = (0..runs.len()).chain((0..runs.len()).rev()).collect();
    for index in order {
        let (name, simulation) = &runs[index];
        let on = simulation.run_in(&mut simulator).unwrap();
        assert_same_bits(on, &fresh[index].1, name);
        let off = simulation.run_gyros_off_in(&mut simulator).unwrap();
        assert_same_bits(off, &fresh[index].0, name);
    }
}

#[test]
fn a_reseeded_simulation_is_the_simulation_built_with_that_seed() {
    let mut simulator = Simulator::new();
    for (hs, tp, cutoff, vessel) in [
        (0.8, 3.0, 8.0, jh750_stand_in()),
        (1.0, 3.0, 5.0, jh750_bem_stand_in()),
    ] {
        let built = |seed: u64| {
            Simulation::builder()
                .vessel(&vessel)
                .double_gyro(jh750_stand_in_pair())
                .sea(jonswap(hs, tp, seed, cutoff))
                .duration(60.0)
                .build()
                .unwrap()
        };
        let mut simulation = built(1);
        // The first reseed of a clone shares its table and builds a new one;
        // the later ones reuse it.
        let shared = simulation.clone();
        for seed in [2, 3, 1, 40] {
            simulation.reseed(seed).unwrap();
            let expected = built(seed).run().unwrap();
            assert_same_bits(
                simulation.run_in(&mut simulator).unwrap(),
                &expected,
                "reseeded",
            );
            assert_same_bits(
                &simulation.with_seed(seed).unwrap().run().unwrap(),
                &expected,
                "with_seed",
            );
        }
        // The clone kept its own record.
        assert_same_bits(&shared.run().unwrap(), &built(1).run().unwrap(), "clone");
    }
    let mut calm = Simulation::builder()
        .vessel(&jh750_stand_in())
        .duration(10.0)
        .initial_roll(0.1, 0.0)
        .build()
        .unwrap();
    assert!(matches!(calm.reseed(3), Err(SimError::NotIrregular)));
}
