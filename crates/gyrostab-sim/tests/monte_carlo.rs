//! Monte Carlo over seeds: the summary equals the seeds run one by one, and
//! does not depend on the number of threads.

use gyrostab_gyro::presets::jh750_stand_in_pair;
use gyrostab_hydro::presets::jh750_stand_in;
use gyrostab_sea::Jonswap;
use gyrostab_sim::{Sea, SimError, Simulation, Spread, monte_carlo};

fn simulation() -> Simulation {
    Simulation::builder()
        .vessel(&jh750_stand_in())
        .double_gyro(jh750_stand_in_pair())
        .sea(Sea::irregular(
            Jonswap::new(0.4, 2.8, 3.3).unwrap(),
            0,
            128,
            8.0,
        ))
        .duration(60.0)
        .build()
        .unwrap()
}

#[test]
fn summary_is_the_seeds_run_one_by_one() {
    let simulation = simulation();
    let summary = monte_carlo(&simulation, 10..16).unwrap();
    let reductions: Vec<f64> = (10..16)
        .map(|seed| {
            simulation
                .with_seed(seed)
                .unwrap()
                .compare()
                .unwrap()
                .reduction
                .by_standard_deviation
        })
        .collect();
    let seeds: Vec<u64> = summary.seeds.iter().map(|s| s.seed).collect();
    assert_eq!(seeds, (10..16).collect::<Vec<_>>());
    let from_summary: Vec<f64> = summary.seeds.iter().map(|s| s.reduction_std).collect();
    assert_eq!(from_summary, reductions);
    assert_eq!(summary.reduction_std, Spread::of(&reductions).unwrap());
    // Different seeds give different records.
    assert!(summary.reduction_std.standard_deviation > 0.0);
}

#[test]
fn thread_count_does_not_change_the_result() {
    let simulation = simulation();
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| monte_carlo(&simulation, 0..8).unwrap())
    };
    assert_eq!(run(1), run(2));
    assert_eq!(run(1), run(3));
}

#[test]
fn no_seed_is_an_error() {
    assert!(matches!(
        monte_carlo(&simulation(), std::iter::empty()),
        Err(SimError::InvalidSetting { name: "seeds", .. })
    ));
}
