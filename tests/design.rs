//! The design layer against things that could prove it wrong: a dense grid
//! search, Pareto dominance checked pair by pair, every reported design's
//! constraints re-checked from scratch, and the optimum's spread over
//! optimiser seeds.

use gyrostab::bfo::{Bfo, Lifetime, MoveRule, SingleObjective, StepSize, Tumble};
use gyrostab::design::{
    DEFAULT_ALLOWABLE_STRESS, Design, DesignSpace, DesignStudy, Fidelity, Material,
    PrecessionLimit, StabiliserProblem, Variable, presets,
};
use gyrostab::hydro::presets::jh750_linear_stand_in;

/// The allowable stress of the runs that keep the reference rotor, Pa:
/// its thin end plates, loaded by the rim's pull, need more than the
/// default 180 MPa, and these runs are about the damping alone.
const FIXED_ROTOR_ALLOWABLE_STRESS: f64 = 250e6;

/// The built-in case over `space`, at `fidelity`, in the given Table 1
/// seas (by index), with the default steel.
fn problem(space: DesignSpace, fidelity: Fidelity, seas: &[usize]) -> StabiliserProblem {
    problem_in(space, fidelity, seas, DEFAULT_ALLOWABLE_STRESS)
}

/// As [`problem`], in a steel of the given allowable stress (Pa).
fn problem_in(
    space: DesignSpace,
    fidelity: Fidelity,
    seas: &[usize],
    allowable_stress: f64,
) -> StabiliserProblem {
    let all = presets::table1_seas().unwrap();
    StabiliserProblem::builder()
        .vessel(&jh750_linear_stand_in())
        .frame_inertia(presets::JH750_FRAME_INERTIA)
        .material(Material::steel(allowable_stress).unwrap())
        .seas(seas.iter().map(|&k| all[k].clone()))
        .reference(presets::jh750_reference_design())
        .installation(presets::jh750_installation().unwrap())
        .drive(presets::jh750_drive().unwrap())
        .precession_limit(PrecessionLimit::time_on_stops(0.02).unwrap())
        .space(space)
        .fidelity(fidelity)
        .build()
        .unwrap()
}

fn damping_only(lower: f64, upper: f64) -> DesignSpace {
    DesignSpace::fixed_at(presets::jh750_reference_design())
        .free(Variable::Damping, lower, upper)
        .build()
        .unwrap()
}

/// The best feasible 1 − S over a uniform grid of C.
fn grid_optimum(problem: &StabiliserProblem, lower: f64, upper: f64, points: usize) -> (f64, f64) {
    let mut best = (f64::NAN, f64::INFINITY);
    for k in 0..points {
        let damping = lower + (upper - lower) * k as f64 / (points - 1) as f64;
        let design = Design {
            damping,
            ..presets::jh750_reference_design()
        };
        let assessment = problem.assess(&design).unwrap();
        if assessment.feasible() && assessment.objectives[0] < best.1 {
            best = (damping, assessment.objectives[0]);
        }
    }
    best
}

fn bfo_optimum(problem: &StabiliserProblem, evaluations: usize) -> (f64, f64) {
    let solver = Bfo::builder()
        .population(8)
        .tumble(Tumble::Differential {
            line_probability: 0.3,
        })
        .moves(MoveRule::Greedy)
        .step(StepSize::LinearDecreasing {
            start: 0.05,
            end: 1e-4,
        })
        .lifetime(Lifetime::BudgetShare)
        .max_evaluations(evaluations)
        .build()
        .unwrap();
    // 1 − S alone: the one objective that moves when only C is free.
    let one_minus_reduction = SingleObjective::new(problem, 0).unwrap();
    let result = solver.run(&one_minus_reduction, 7).unwrap();
    assert!(result.best.feasible());
    (result.best.x[0], result.best.value())
}

#[test]
fn with_only_damping_free_bfo_matches_a_dense_grid_in_the_frequency_domain() {
    let problem = problem_in(
        damping_only(5.0, 200.0),
        Fidelity::FrequencyDomain,
        &[0, 1],
        FIXED_ROTOR_ALLOWABLE_STRESS,
    );
    let (grid_damping, grid_best) = grid_optimum(&problem, 5.0, 200.0, 1951);
    let (bfo_damping, bfo_best) = bfo_optimum(&problem, 300);
    println!(
        "grid: C = {grid_damping:.2}, 1 − S = {grid_best:.5}; BFO: C = {bfo_damping:.2}, 1 − S = {bfo_best:.5}"
    );
    assert!(
        (bfo_best - grid_best).abs() <= 0.01 * grid_best,
        "BFO {bfo_best} vs grid {grid_best}"
    );
}

#[test]
fn with_only_damping_free_bfo_matches_a_dense_grid_in_the_time_domain() {
    // One sea keeps the grid affordable in a debug build. It is milder
    // than Table 1's so that the precession stays off its stops: each
    // impact on a stop moves the record's roll a little, and the objective
    // is then ragged on scales finer than any affordable grid (in Table 1's
    // 12 s sea, BFO finds C = 16.57 with 1 − S 1.8 % below the best of a
    // 0.5 N m s/rad grid).
    let mild = gyrostab::design::DesignSea::new(
        "mild",
        gyrostab::sea::PiersonMoskowitz::from_hs_t1(1.0, 7.0).unwrap(),
    );
    let problem = StabiliserProblem::builder()
        .vessel(&jh750_linear_stand_in())
        .frame_inertia(presets::JH750_FRAME_INERTIA)
        .material(Material::steel(FIXED_ROTOR_ALLOWABLE_STRESS).unwrap())
        .sea(mild)
        .reference(presets::jh750_reference_design())
        .space(damping_only(5.0, 120.0))
        .build()
        .unwrap();
    let reference = problem.assess(problem.reference()).unwrap();
    assert!(reference.max_precession() < problem.max_precession());
    let (grid_damping, grid_best) = grid_optimum(&problem, 5.0, 120.0, 231);
    let (bfo_damping, bfo_best) = bfo_optimum(&problem, 160);
    println!(
        "grid: C = {grid_damping:.2}, 1 − S = {grid_best:.5}; BFO: C = {bfo_damping:.2}, 1 − S = {bfo_best:.5}"
    );
    assert!(
        (bfo_best - grid_best).abs() <= 0.01 * grid_best,
        "BFO {bfo_best} vs grid {grid_best}"
    );
}

/// Whether `a` dominates `b` (minimisation).
fn dominates(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

#[test]
fn the_reported_front_is_non_dominated_and_every_design_meets_every_constraint() {
    let space = presets::jh750_full_space().build().unwrap();
    let screened = problem(space.clone(), Fidelity::FrequencyDomain, &[0, 1]);
    let study = DesignStudy::builder()
        .evaluations_per_run(150)
        .front_evaluations(600)
        .seed(5)
        .build()
        .unwrap();
    let result = study.run(&screened, &mut |_| {}).unwrap();
    assert!(result.front.len() >= 5, "{} designs", result.front.len());
    for (i, a) in result.front.iter().enumerate() {
        for (j, b) in result.front.iter().enumerate() {
            assert!(
                i == j || !dominates(&a.objectives, &b.objectives),
                "front design {i} dominates {j}"
            );
        }
    }
    // From scratch: a new problem, built again, assesses every reported
    // design (the front, the compromise) at both fidelities.
    let fresh_screen = problem(space.clone(), Fidelity::FrequencyDomain, &[0, 1]);
    let fresh_time = problem(space.clone(), Fidelity::TimeDomain, &[0, 1]);
    let reported = result
        .front
        .iter()
        .map(|a| a.design)
        .chain([result.compromise.design]);
    for design in reported {
        assert!(space.contains(&design), "{design:?} leaves the box");
        for fresh in [&fresh_screen, &fresh_time] {
            let again = fresh.assess(&design).unwrap();
            let violated: Vec<_> = again.violated().map(|c| c.name).collect();
            assert!(violated.is_empty(), "{design:?} violates {violated:?}");
        }
        // Derived quantities come from the geometry, not from settings.
        let rotor =
            gyrostab::gyro::Rotor::new(design.dimensions, gyrostab::gyro::STEEL_DENSITY).unwrap();
        let again = fresh_screen.assess(&design).unwrap();
        assert!((again.total_mass - 2.0 * rotor.mass()).abs() < 1e-9 * again.total_mass);
        assert!(
            (again.rotor.angular_momentum - rotor.spin_inertia() * design.spin_rate).abs()
                < 1e-9 * again.rotor.angular_momentum
        );
        assert!(
            (again.rotor.gimbal_inertia
                - rotor.transverse_inertia()
                - presets::JH750_FRAME_INERTIA)
                .abs()
                < 1e-12
        );
        // Every part within the allowable stress, from the geometry.
        let stress = rotor
            .check_stress(
                design.spin_rate,
                gyrostab::gyro::STEEL_POISSON_RATIO,
                DEFAULT_ALLOWABLE_STRESS,
            )
            .unwrap();
        assert!(stress.is_acceptable(), "{design:?}: {stress:?}");
        assert_eq!(again.rotor.stress, stress);
    }
}

#[test]
fn the_chosen_design_varies_little_over_optimiser_seeds() {
    // Every variable free. The rotor's shape gives eq. 48 two basins (a
    // thick short rim, a thin long one) and one compromise run finds the
    // better only about two times in five, and the reduction's own optimum
    // (the ideal point's f1*) lies on the stress limit, which one run
    // misses about one time in five: the study keeps the best of eight of
    // each. What it minimises, the distance, then agrees closely over
    // seeds. Within the basin the distance is flat along the trade-off
    // between reduction and mass, so the chosen reduction still moves by
    // a couple of points with the seed.
    let space = presets::jh750_full_space().build().unwrap();
    let screened = problem(space, Fidelity::FrequencyDomain, &[0, 1]);
    let mut distances = Vec::new();
    let mut reductions = Vec::new();
    let mut verified = Vec::new();
    for seed in 1..=5 {
        let study = DesignStudy::builder()
            .evaluations_per_run(2000)
            .restarts(8)
            .front_evaluations(0)
            .seed(seed)
            .build()
            .unwrap();
        let result = study.run(&screened, &mut |_| {}).unwrap();
        distances.push(result.compromise_distance);
        reductions.push(result.compromise.reduction);
        verified.push(result.verified[1].reduction);
    }
    let spread = |values: &[f64]| {
        values.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - values.iter().copied().fold(f64::INFINITY, f64::min)
    };
    println!(
        "compromise distances over 5 seeds: {distances:?} (spread {:.5}); reductions: screened {reductions:?} (spread {:.4}), time domain {verified:?} (spread {:.4})",
        spread(&distances),
        spread(&reductions),
        spread(&verified)
    );
    assert!(spread(&distances) < 0.005 * distances[0], "{distances:?}");
    assert!(spread(&reductions) < 0.03, "{reductions:?}");
    assert!(spread(&verified) < 0.03, "{verified:?}");
}

/// The Table 1 seas cut off at `cutoff` (rad/s), 256 components each.
fn table1_seas_cut_at(cutoff: f64) -> Vec<gyrostab::design::DesignSea> {
    presets::table1_seas()
        .unwrap()
        .into_iter()
        .map(|sea| sea.resolution(256, cutoff).unwrap())
        .collect()
}

/// The built-in case's settings on `vessel`, in `seas`, at `fidelity`,
/// damping alone free, over `duration` seconds.
fn problem_on(
    vessel: &gyrostab::hydro::Vessel,
    seas: Vec<gyrostab::design::DesignSea>,
    fidelity: Fidelity,
    duration: f64,
) -> Result<StabiliserProblem, gyrostab::design::DesignError> {
    StabiliserProblem::builder()
        .vessel(vessel)
        .frame_inertia(presets::JH750_FRAME_INERTIA)
        .material(Material::steel(FIXED_ROTOR_ALLOWABLE_STRESS).unwrap())
        .seas(seas)
        .reference(presets::jh750_reference_design())
        .installation(presets::jh750_installation().unwrap())
        .drive(presets::jh750_drive().unwrap())
        .precession_limit(PrecessionLimit::time_on_stops(0.02).unwrap())
        .space(damping_only(20e3, 400e3))
        .duration(duration)
        .fidelity(fidelity)
        .build()
}

/// The highest frequency of the BEM stand-in's database, rad/s.
const BEM_HIGHEST_FREQUENCY: f64 = 6.0;

#[test]
fn a_design_study_on_a_bem_vessel_takes_its_database_in_the_frequency_domain() {
    use gyrostab::hydro::presets::jh750_bem_stand_in;
    use gyrostab::sim::WaveExcitationModel;
    use gyrostab::sim::frequency::predict_vessel_in_sea;

    let vessel = jh750_bem_stand_in();
    // Table 1's first sea (Hs 2.5 m, T1 7 s) capsizes the BEM stand-in
    // without gyros at 51 s (the build refuses that, as it should): a 1 m
    // sea of that period instead, and Table 1's second.
    let small = gyrostab::sea::PiersonMoskowitz::from_hs_t1(1.0, 7.0).unwrap();
    let seas = vec![
        gyrostab::design::DesignSea::new("small_7s", small)
            .resolution(256, BEM_HIGHEST_FREQUENCY)
            .unwrap(),
        table1_seas_cut_at(BEM_HIGHEST_FREQUENCY).swap_remove(1),
    ];
    let problem = problem_on(&vessel, seas.clone(), Fidelity::FrequencyDomain, 150.0).unwrap();
    let reference = presets::jh750_reference_design();
    let assessment = problem.assess(&reference).unwrap();
    let units = problem.units_for(&reference).unwrap();
    for (sea, performance) in seas.iter().zip(&assessment.seas) {
        // The simulation layer's own prediction for the vessel, database
        // excitation and radiation memory included.
        let expected = predict_vessel_in_sea(
            &vessel,
            &units,
            sea.spectrum().as_ref(),
            BEM_HIGHEST_FREQUENCY,
            WaveExcitationModel::Automatic,
        )
        .unwrap();
        approx::assert_relative_eq!(
            performance.roll_std_off,
            expected.off.roll_std,
            max_relative = 1e-12
        );
        approx::assert_relative_eq!(
            performance.roll_std_on,
            expected.on.roll_std,
            max_relative = 1e-12
        );
        // And not the slope model's moment: the hull's excitation is a
        // different wave moment, by more than a few per cent here.
        let slope = predict_vessel_in_sea(
            &vessel,
            &units,
            sea.spectrum().as_ref(),
            BEM_HIGHEST_FREQUENCY,
            WaveExcitationModel::Slope,
        )
        .unwrap();
        let difference = (slope.off.roll_std / expected.off.roll_std - 1.0).abs();
        eprintln!("{}: slope/database {difference}", sea.name());
        assert!(
            difference > 0.05,
            "{}: database {} rad vs slope {} rad",
            sea.name(),
            expected.off.roll_std,
            slope.off.roll_std
        );
    }
}

#[test]
fn a_design_study_on_a_bem_vessel_agrees_between_time_and_frequency_domains() {
    use gyrostab::hydro::presets::jh750_bem_stand_in;

    let vessel = jh750_bem_stand_in();
    // Table 1's second sea's shape at Hs 0.5 m (σ_φ ≈ 1°, on the linear
    // part of the GZ curve: at 4.5° the time domain rolls some 8 % more
    // than the linearised model) on eight phase seeds, 1800 s each. At ζ = 0.02
    // the roll is narrow-banded: its correlation time is some 1/(ζ ω_n) ≈
    // 55 s, so one record holds ≈ 33 independent samples and its standard
    // deviation scatters by ≈ 1/√(2·33) ≈ 12 %; the mean variance of eight
    // by ≈ 4 %. The tolerance, 10 %, is some 2.5 of those.
    let mild = gyrostab::sea::PiersonMoskowitz::from_hs_t1(0.5, 12.0).unwrap();
    let sea = gyrostab::design::DesignSea::new("mild_12s", mild)
        .resolution(256, BEM_HIGHEST_FREQUENCY)
        .unwrap();
    let seas: Vec<_> = (1..=8).map(|seed| sea.clone().seed(seed)).collect();
    let reference = presets::jh750_reference_design();
    let assess = |fidelity| {
        problem_on(&vessel, seas.clone(), fidelity, 1800.0)
            .unwrap()
            .assess(&reference)
            .unwrap()
            .seas
    };
    let rms =
        |values: Vec<f64>| (values.iter().map(|v| v * v).sum::<f64>() / values.len() as f64).sqrt();
    let time = assess(Fidelity::TimeDomain);
    let frequency = assess(Fidelity::FrequencyDomain);
    let off_time = rms(time.iter().map(|s| s.roll_std_off).collect());
    let on_time = rms(time.iter().map(|s| s.roll_std_on).collect());
    // The spectrum's figure is the same on every seed.
    let (off_frequency, on_frequency) = (frequency[0].roll_std_off, frequency[0].roll_std_on);
    eprintln!(
        "off: time {off_time} frequency {off_frequency}; on: time {on_time} frequency {on_frequency}"
    );
    approx::assert_relative_eq!(off_time, off_frequency, max_relative = 0.03);
    approx::assert_relative_eq!(on_time, on_frequency, max_relative = 0.03);
}

#[test]
fn a_design_study_on_a_vessel_without_database_runs_its_roll_model_bit_for_bit() {
    use gyrostab::sim::{IrregularSea, Sea, Simulation};

    let vessel = jh750_linear_stand_in();
    let seas = presets::table1_seas().unwrap();
    let problem = problem_on(&vessel, seas.clone(), Fidelity::TimeDomain, 150.0).unwrap();
    let reference = presets::jh750_reference_design();
    let run = problem.simulate(&reference, 0).unwrap();
    let direct = Simulation::builder()
        .roll_model(vessel.roll_model())
        .sea(Sea::Irregular(IrregularSea {
            spectrum: seas[0].spectrum().clone(),
            seed: seas[0].phase_seed(),
            components: seas[0].components(),
            cutoff: seas[0].cutoff(),
        }))
        .duration(150.0)
        .build()
        .unwrap()
        .with_units(problem.units_for(&reference).unwrap())
        .unwrap()
        .run()
        .unwrap();
    assert_eq!(run.series.roll, direct.series.roll);
    assert_eq!(run.series.wave_moment, direct.series.wave_moment);
}

#[test]
fn a_design_sea_above_the_vessels_database_is_refused_by_name() {
    use gyrostab::design::DesignError;
    use gyrostab::hydro::presets::jh750_bem_stand_in;

    // The default cut-off, 8 rad/s, passes the database's 6 rad/s.
    let error = problem_on(
        &jh750_bem_stand_in(),
        presets::table1_seas().unwrap(),
        Fidelity::FrequencyDomain,
        150.0,
    )
    .unwrap_err();
    match &error {
        DesignError::CutoffAboveDatabase {
            sea,
            cutoff,
            highest,
        } => {
            assert_eq!(sea, presets::table1_seas().unwrap()[0].name());
            assert_eq!(cutoff.to_bits(), 8.0_f64.to_bits());
            // The database's highest frequency, 2π over its shortest
            // period, is 6 rad/s to its file's rounding.
            approx::assert_relative_eq!(*highest, BEM_HIGHEST_FREQUENCY, max_relative = 1e-5);
        }
        other => panic!("expected CutoffAboveDatabase, got {other}"),
    }
    assert!(error.to_string().contains("cutoff = 8 rad/s"), "{error}");
}
