//! Operability: the frequency-domain analysis of a scatter diagram the size
//! of the IACS Rec. 34 North Atlantic table (17 heights × 16 zero-crossing
//! periods, every cell occupied that is not too steep to exist) × 7
//! headings × 3 speeds, gyros off and on, for the 7.5 m stand-in with its
//! double gyro, its wave moment by the slope model and (the BEM stand-in)
//! from its hull database; beside them the peer, the simulation layer's
//! adaptive quadrature of the response spectrum (`predict_in_sea`, beam
//! seas at rest only), on the same cells at one heading and speed. And the
//! time-domain check of one boundary case: 16 seeds of 600 s, gyros off and
//! on, on the rayon pool.

use criterion::{Criterion, criterion_group, criterion_main};
use gyrostab::gyro::presets as gyros;
use gyrostab::hydro::Vessel;
use gyrostab::hydro::presets as vessels;
use gyrostab::operability::{
    Operability, OperationalProfile, PeriodKind, ScatterDiagram, TimeDomainSettings, criteria,
};
use gyrostab::sea::{CosineSpreading, PiersonMoskowitz, peak_to_zero_crossing_period_ratio};
use gyrostab::sim::frequency::predict_in_sea;
use std::hint::black_box;
use std::time::Duration;

/// A table of the IACS diagram's layout: Hs 0.5–16.5 m, Tz 1.5–16.5 s.
fn iacs_sized_table() -> ScatterDiagram {
    let heights: Vec<f64> = (0..17).map(|i| 0.5 + i as f64).collect();
    let periods: Vec<f64> = (0..16).map(|j| 1.5 + j as f64).collect();
    // Every cell occupied but those too steep to exist (the sea layer
    // refuses them; the real table has no counts there either).
    let counts: Vec<Vec<f64>> = heights
        .iter()
        .map(|&hs| {
            periods
                .iter()
                .map(|&tz| {
                    let tp = tz * peak_to_zero_crossing_period_ratio();
                    if PiersonMoskowitz::from_hs_tp(hs, tp).is_ok() {
                        1.0
                    } else {
                        0.0
                    }
                })
                .collect()
        })
        .collect();
    ScatterDiagram::new(
        "IACS-sized",
        "benchmark",
        PeriodKind::ZeroCrossing,
        heights,
        periods,
        &counts,
    )
    .unwrap()
}

/// The analysis of the bench's table for `vessel`: the stand-in (the slope
/// model's wave moment) or the BEM stand-in (its Capytaine database's
/// X₄₄(ω, β), up to the database's 6 rad/s).
fn analysis(vessel: &Vessel) -> Operability {
    Operability::builder()
        .vessel(vessel)
        .double_gyro(gyros::jh750_stand_in_pair())
        .climate(iacs_sized_table())
        .profile(OperationalProfile::all_headings(&[0.0, 2.5, 5.0]).unwrap())
        .criterion(criteria::nordforsk_fast_small_craft_roll())
        .criterion(criteria::precession_on_stops(0.02).unwrap())
        .spreading(CosineSpreading::new(10.0).unwrap())
        .build()
        .unwrap()
}

fn frequency_domain(c: &mut Criterion) {
    let slope = analysis(&vessels::jh750_stand_in());
    let database = analysis(&vessels::jh750_bem_stand_in());
    let mut group = c.benchmark_group("operability_frequency_domain");
    group.sample_size(20);
    group.bench_function("iacs_sized_x_7_headings_x_3_speeds", |b| {
        b.iter(|| black_box(slope.frequency_domain().unwrap()))
    });
    group.bench_function("iacs_sized_x_7_headings_x_3_speeds_hull_database", |b| {
        b.iter(|| black_box(database.frequency_domain().unwrap()))
    });
    // The peer: one adaptive response-spectrum quadrature per cell, gyros
    // off and on, beam seas at rest (all it covers).
    let roll = vessels::jh750_stand_in().roll_model();
    let pair = gyros::jh750_stand_in_pair();
    let table = iacs_sized_table();
    group.bench_function("peer_adaptive_same_cells_1_heading", |b| {
        b.iter(|| {
            let mut total = 0.0;
            for cell in table.cells() {
                let sea = PiersonMoskowitz::from_hs_tp(
                    cell.hs,
                    cell.period * peak_to_zero_crossing_period_ratio(),
                )
                .unwrap();
                total += predict_in_sea(&roll, pair.units(), &sea, 8.0)
                    .unwrap()
                    .on
                    .roll_std;
            }
            black_box(total)
        })
    });
    group.finish();
}

fn time_domain_case(c: &mut Criterion) {
    let analysis = Operability::builder()
        .vessel(&vessels::jh750_stand_in())
        .double_gyro(gyros::jh750_stand_in_pair())
        .climate(ScatterDiagram::north_atlantic_bales_1983())
        .profile(OperationalProfile::all_headings(&[0.0, 2.5, 5.0]).unwrap())
        .criterion(criteria::nordforsk_fast_small_craft_roll())
        .criterion(criteria::precession_on_stops(0.02).unwrap())
        .spreading(CosineSpreading::new(10.0).unwrap())
        .build()
        .unwrap();
    let result = analysis.frequency_domain().unwrap();
    let case = analysis.boundary_cases(&result).into_iter().next().unwrap();
    let settings = TimeDomainSettings::default();
    let mut group = c.benchmark_group("operability_time_domain");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(30));
    group.bench_function("one_case_16_seeds_600_s_off_and_on", |b| {
        b.iter(|| black_box(analysis.check_case(&case, &settings).unwrap()))
    });
    group.finish();
}

criterion_group!(benches, frequency_domain, time_domain_case);
criterion_main!(benches);
