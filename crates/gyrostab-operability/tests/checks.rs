//! The checks of the operability analysis that could fail: the frequency
//! domain against the time domain over 16 seeds, and operability never
//! falling as the gyros are made stronger.

use gyrostab_gyro::{DoubleGyro, GyroUnit, presets as gyros, rpm_to_rad_per_s};
use gyrostab_hydro::presets as vessels;
use gyrostab_operability::{
    Criterion, Operability, OperationalProfile, PeriodKind, Quantity, ScatterDiagram,
    TimeDomainSettings, criteria,
};
use gyrostab_sea::CosineSpreading;

fn stand_in(climate: ScatterDiagram, profile: OperationalProfile) -> Operability {
    Operability::builder()
        .vessel(&vessels::jh750_linear_stand_in())
        .double_gyro(gyros::jh750_stand_in_pair())
        .climate(climate)
        .profile(profile)
        .criterion(criteria::nordforsk_fast_small_craft_roll())
        .criterion(criteria::precession_on_stops(0.02).unwrap())
        .spreading(CosineSpreading::new(10.0).unwrap())
        .build()
        .unwrap()
}

/// σ_φ of the frequency domain within 5 % of the time domain's over 16
/// seeds, gyros off and on, in seas where the precession stays off its
/// stops: beam seas at rest, and quartering and bow seas under way
/// (encounter frequency and spreading as the time domain's synthesis has
/// them).
#[test]
fn frequency_domain_matches_time_domain_over_16_seeds() {
    let climate = ScatterDiagram::single_cell(0.15, 3.5, PeriodKind::ZeroCrossing).unwrap();
    let profile = OperationalProfile::from_degrees(
        &[(90.0, 1.0), (45.0, 1.0), (135.0, 1.0)],
        &[(0.0, 1.0), (4.0, 1.0)],
    )
    .unwrap();
    let analysis = stand_in(climate, profile);
    let result = analysis.frequency_domain().unwrap();
    let settings = TimeDomainSettings {
        seeds: 16,
        duration: 300.0,
        settle: 30.0,
        ..Default::default()
    };
    // Beam seas at rest, quartering and bow seas at 4 m/s.
    let picked = result
        .cases
        .iter()
        .filter(|c| (c.heading, c.speed) == (0, 0) || (c.heading > 0 && c.speed == 1));
    for case in picked {
        // Off the stops: β within ±70° at 3.5 σ_β or more.
        assert!(case.on.precession_std < 20f64.to_radians(), "{:?}", case.on);
        let check = analysis.check_case(case, &settings).unwrap();
        let (off, on) = check.roll_difference;
        println!(
            "heading {} speed {}: σφ off {:.3}° (time {:.3}°, {:+.2} %), on {:.3}° (time {:.3}°, {:+.2} %)",
            case.heading,
            case.speed,
            case.off.roll_std.to_degrees(),
            check.off.roll_std.to_degrees(),
            100.0 * off,
            case.on.roll_std.to_degrees(),
            check.on.roll_std.to_degrees(),
            100.0 * on
        );
        assert!(off.abs() < 0.05, "gyros off: {:+.2} %", 100.0 * off);
        assert!(on.abs() < 0.05, "gyros on: {:+.2} %", 100.0 * on);
        assert_eq!(check.capsizes, (0, 0));
    }
}

fn pair_of(h0_scale: f64) -> DoubleGyro {
    let unit = GyroUnit::builder()
        .spin_inertia(0.9, h0_scale * rpm_to_rad_per_s(6000.0))
        .gimbal_inertia(0.6)
        .damping(62.0)
        .max_precession_deg(70.0)
        .build()
        .unwrap();
    DoubleGyro::new(unit)
}

/// With the stops out of reach (no criterion on them), a stronger gyro —
/// more angular momentum, the same gimbal and damper — never lowers the
/// operability, over the whole Bales North Atlantic and all headings.
#[test]
fn operability_never_falls_as_the_gyro_gets_stronger() {
    let base = Operability::builder()
        .vessel(&vessels::jh750_linear_stand_in())
        .climate(ScatterDiagram::north_atlantic_bales_1983())
        .profile(OperationalProfile::all_headings(&[0.0, 2.5, 5.0]).unwrap())
        .criterion(Criterion::new("roll", Quantity::RollRms, 2f64.to_radians(), "test").unwrap())
        .criterion(
            Criterion::new(
                "lateral at 2 m",
                Quantity::LateralAccelerationRms { height: 2.0 },
                0.05 * 9.806_65,
                "test",
            )
            .unwrap(),
        )
        .spreading(CosineSpreading::new(10.0).unwrap())
        .build()
        .unwrap();
    let mut previous = base.frequency_domain().unwrap().overall.on;
    let mut scales = Vec::new();
    for step in 1..=40 {
        let scale = 0.1 * step as f64;
        let pair = pair_of(scale);
        let [a, b] = pair.into_units();
        let on = base
            .with_units(vec![a, b])
            .unwrap()
            .frequency_domain()
            .unwrap()
            .overall
            .on;
        scales.push((scale, on));
        assert!(
            on >= previous - 1e-12,
            "operability fell from {previous} to {on} at h0 × {scale}: {scales:?}"
        );
        previous = on;
    }
    // And it does rise: the strongest pair does better than none.
    assert!(previous > base.frequency_domain().unwrap().overall.off);
}

/// The built-in boat with its BEM database: the wave moment from
/// X₄₄(ω, β), long-crested, against the time domain's transfer excitation
/// at the same heading over 16 seeds (a sea mild enough for the hull's GZ
/// to stay linear), long- and short-crested, and not the slope model's
/// answer.
#[test]
fn a_hull_database_drives_both_domains_alike_at_every_heading() {
    let vessel = vessels::jh750_bem_stand_in();
    let climate = ScatterDiagram::single_cell(0.03, 2.5, PeriodKind::ZeroCrossing).unwrap();
    let profile =
        OperationalProfile::from_degrees(&[(90.0, 1.0), (60.0, 1.0), (150.0, 1.0)], &[(0.0, 1.0)])
            .unwrap();
    let build = |slope: bool| {
        let mut builder = Operability::builder()
            .vessel(&vessel)
            .double_gyro(gyros::jh750_stand_in_pair())
            .climate(climate.clone())
            .profile(profile.clone())
            .criterion(criteria::nordforsk_fast_small_craft_roll());
        if slope {
            builder = builder.slope_model();
        }
        builder.build().unwrap()
    };
    let analysis = build(false);
    assert!(analysis.excitation().is_some());
    // The database stops at 6 rad/s: so does the default cut-off.
    assert!(
        (analysis.cutoff() / 6.0 - 1.0).abs() < 1e-5,
        "{}",
        analysis.cutoff()
    );
    let result = analysis.frequency_domain().unwrap();
    let slope = build(true).frequency_domain().unwrap();
    let settings = TimeDomainSettings {
        seeds: 16,
        duration: 200.0,
        settle: 30.0,
        ..Default::default()
    };
    for (case, slope_case) in result.cases.iter().zip(&slope.cases) {
        let check = analysis.check_case(case, &settings).unwrap();
        let (off, on) = check.roll_difference;
        println!(
            "heading {}: σφ off {:.4}° (time {:+.2} %, slope model {:.4}°), on {:.4}° (time {:+.2} %)",
            case.heading,
            case.off.roll_std.to_degrees(),
            100.0 * off,
            slope_case.off.roll_std.to_degrees(),
            case.on.roll_std.to_degrees(),
            100.0 * on
        );
        assert!(off.abs() < 0.05 && on.abs() < 0.05, "{off} {on}");
        assert!((slope_case.off.roll_std / case.off.roll_std - 1.0).abs() > 0.05);
    }
    // Short-crested on the hull database: the time domain takes the
    // spreading's share of |X44|² as the synthesis takes a spread slope's.
    let spread = Operability::builder()
        .vessel(&vessel)
        .double_gyro(gyros::jh750_stand_in_pair())
        .climate(climate)
        .profile(profile)
        .criterion(criteria::nordforsk_fast_small_craft_roll())
        .spreading(CosineSpreading::new(4.0).unwrap())
        .build()
        .unwrap();
    for case in spread.frequency_domain().unwrap().cases {
        let check = spread.check_case(&case, &settings).unwrap();
        let (off, on) = check.roll_difference;
        println!(
            "short-crested, heading {}: σφ off {:.4}° ({:+.2} %), on {:.4}° ({:+.2} %)",
            case.heading,
            case.off.roll_std.to_degrees(),
            100.0 * off,
            case.on.roll_std.to_degrees(),
            100.0 * on
        );
        assert!(off.abs() < 0.05 && on.abs() < 0.05, "{off} {on}");
    }
    // A cut-off above the database is refused, named.
    let too_high = Operability::builder()
        .vessel(&vessel)
        .climate(ScatterDiagram::single_cell(0.5, 3.0, PeriodKind::ZeroCrossing).unwrap())
        .profile(OperationalProfile::from_degrees(&[(90.0, 1.0)], &[(0.0, 1.0)]).unwrap())
        .criterion(criteria::nordforsk_fast_small_craft_roll())
        .cutoff(8.0)
        .build()
        .unwrap_err();
    assert!(too_high.to_string().contains("cutoff"), "{too_high}");
}
