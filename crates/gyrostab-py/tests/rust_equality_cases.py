"""The bindings give the Rust API's numbers, bit for bit, for the same inputs
(see conftest.py for where the Rust numbers come from).

Run by test_rust_equality.py in a fresh interpreter, in this file's order,
which is the order in which the Rust program runs the same cases: the wave
synthesis caches its FFT plans for the life of the process, and a plan made
after other lengths were planned can differ from a fresh one at round-off
(see test_fft_plan_history in test_rust_equality.py), so both sides start
fresh and plan the same lengths in the same order."""

import math

import numpy as np

import gyrostab as gs
from conftest import assert_bits


def moments_match(moments, expected):
    for name in ("m_minus1", "m0", "m1", "m2", "m4", "significant_wave_height", "mean_period",
                 "zero_crossing_period"):
        assert_bits(getattr(moments, name), expected[name])


def test_spectra_densities_and_moments(reference):
    r = reference["spectra"]
    omega = np.array(r["omega"])
    jonswap = gs.Spectrum.jonswap(significant_wave_height=2.5, peak_period=9.0, peak_enhancement=3.3)
    assert_bits(jonswap.density(omega), r["jonswap_density"])
    assert_bits([jonswap.density(float(w)) for w in omega], r["jonswap_density"])
    moments_match(jonswap.moments(), r["jonswap_moments"])
    moments_match(gs.Spectrum.pierson_moskowitz(1.5, zero_crossing_period=6.0).moments(), r["pm_tz_moments"])
    moments_match(gs.Spectrum.wmo_sea_state(3).moments(), r["wmo3_moments"])
    assert_bits(gs.Spectrum.wmo_sea_state(3).rms_slope(4.0), r["wmo3_rms_slope"])


def test_a_tabulated_spectrum_per_hertz(reference):
    r = reference["spectra"]
    table = np.array(r["table_hz"])
    spectrum = gs.Spectrum.from_hz(table[:, 0].copy(), table[:, 1].copy())
    moments_match(spectrum.moments(), r["tabulated_moments"])
    assert_bits(spectrum.density(np.array(r["omega"])), r["tabulated_density"])


def test_wave_synthesis(reference):
    r = reference["synthesis"]
    t, elevation, slope = gs.synthesize_wave(
        gs.Spectrum.wmo_sea_state(3), seed=5, duration=60.0, components=128, cutoff=6.0, time_step=0.05
    )
    assert_bits(elevation, r["elevation"])
    assert_bits(slope, r["slope"])
    assert_bits(t, np.arange(len(t)) * 0.05)


def run_matches(run, expected):
    assert_bits(run.roll, expected["roll"])
    assert_bits(run.roll_rate, expected["roll_rate"])
    assert_bits(run.wave_slope, expected["wave_slope"])
    assert len(run.precession) == len(expected["precession"])
    for mine, theirs in zip(run.precession, expected["precession"]):
        assert_bits(mine, theirs)
    assert_bits(run.total_torque[:, 0], expected["total_roll_torque"])
    m = run.metrics
    assert_bits(m.roll.standard_deviation, expected["roll_std"])
    assert_bits(m.roll.max_abs, expected["roll_max"])
    assert_bits(m.roll.significant_amplitude, expected["roll_significant"])
    assert_bits(m.max_precession, expected["max_precession"])
    assert_bits(m.max_total_pitch_torque, expected["max_total_pitch_torque"])
    if expected["capsize"] is None:
        assert m.capsize is None
    else:
        assert_bits([m.capsize.time, m.capsize.angle], expected["capsize"])


def sea_state_3(seed=7):
    return gs.Sea.irregular(gs.Spectrum.wmo_sea_state(3), seed=seed, components=256, cutoff=8.0)


def test_the_stand_in_with_its_pair_compared(reference):
    r = reference["compare"]
    sim = gs.Simulation(
        vessel=gs.Vessel.preset("jh750_stand_in"),
        gyros=gs.DoubleGyro.preset("jh750_stand_in_pair"),
        sea=sea_state_3(),
        duration=60.0,
    )
    comparison = sim.compare()
    run_matches(comparison.off, r["off"])
    run_matches(comparison.on, r["on"])
    red = comparison.reduction
    assert_bits([red.by_standard_deviation, red.by_maximum, red.by_significant_amplitude], r["reduction"])
    # The pair given as its two units, or as a list, is the same simulation.
    pair = gs.DoubleGyro.preset("jh750_stand_in_pair")
    again = gs.Simulation(vessel=gs.Vessel.preset("jh750_stand_in"), gyros=list(pair.units),
                          sea=sea_state_3(), duration=60.0).run()
    run_matches(again, r["on"])


def test_particulars_and_a_unit_given_one_by_one(reference):
    r = reference["custom"]
    vessel = gs.Vessel(
        displacement_mass=3000.0, metacentric_height=1.0, beam=2.5, draft=0.45, waterline_length=7.5,
        roll_radius_of_gyration=1.0, added_inertia_fraction=0.2, damping_ratio=0.05,
        gz_polynomial=(-0.3, 0.05),
    )
    assert_bits(vessel.natural_period(), r["natural_period"])
    unit = gs.GyroUnit(spin_inertia=0.9, spin_rate=628.0, gimbal_inertia=0.6, damping=62.0, max_precession=1.2)
    run = gs.Simulation(
        vessel=vessel, gyros=unit, sea=gs.Sea.regular(amplitude=0.2, period=3.0), duration=30.0,
        method="dormand_prince", rtol=1e-8, atol=1e-10, output_interval=0.05,
    ).run()
    run_matches(run, r["run"])


def test_a_vessel_from_a_box_hull(reference):
    r = reference["from_hull"]
    hull = gs.Hull.box(length=7.5, beam=2.5, depth=1.0, along_length=20, across_beam=6, up_depth=4)
    vessel = gs.Vessel.from_hull(
        hull, mass=7.5 * 2.5 * 0.4 * 1025.0, longitudinal_centre_of_gravity=3.75,
        vertical_centre_of_gravity=0.6, roll_radius_of_gyration=1.0, damping_ratio=0.05,
    )
    for name in ("metacentric_height", "beam", "draft"):
        assert_bits(getattr(vessel, name), r[name])
    assert_bits(vessel.natural_period(), r["natural_period"])
    run = gs.Simulation(vessel=vessel, gyros=gs.DoubleGyro.preset("jh750_stand_in_pair"), sea=sea_state_3(),
                        duration=30.0).run()
    run_matches(run, r["run"])


def test_the_frequency_domain(reference):
    r = reference["frequency"]
    omega = np.array(reference["spectra"]["omega"])
    linear = gs.Vessel.preset("jh750_linear_stand_in")
    pair = gs.DoubleGyro.preset("jh750_stand_in_pair")
    assert_bits(gs.rao(linear, pair, omega), r["rao_on"])
    assert_bits(gs.rao(linear, None, omega), r["rao_off"])
    prediction = gs.predict_in_sea(gs.Vessel.preset("jh750_stand_in"), pair, gs.Spectrum.wmo_sea_state(3),
                                   cutoff=4.0)
    assert_bits(prediction.off.roll_std, r["predict_off_roll_std"])
    assert_bits(prediction.on.roll_std, r["predict_on_roll_std"])
    assert_bits(prediction.on.precession_std, r["predict_on_precession_std"])
    assert_bits(prediction.reduction, r["predict_reduction"])
    # The simulation's own RAO is the same linearisation.
    sim = gs.Simulation(vessel=linear, gyros=pair, duration=10.0)
    assert_bits(sim.rao(omega), r["rao_on"])


def test_monte_carlo_over_seeds(reference):
    r = reference["monte_carlo"]
    sim = gs.Simulation(
        vessel=gs.Vessel.preset("jh750_stand_in"),
        gyros=gs.DoubleGyro(gs.GyroUnit.preset("jh750_stand_in_unit")),
        sea=gs.Sea.irregular(gs.Spectrum.jonswap(0.3, 3.0, 3.3), seed=0, components=128, cutoff=8.0),
        duration=60.0,
    )
    summary = sim.monte_carlo([1, 2, 3, 4])
    assert_bits(summary.reduction_std.mean, r["reduction_std_mean"])
    assert_bits(summary.reduction_std.lower_95, r["reduction_std_lower_95"])
    assert_bits([s.roll_std_on for s in summary.seeds], r["roll_std_on"])
    assert_bits([s.max_precession for s in summary.seeds], r["max_precession"])
    # One call over many simulations gives the same numbers as one by one.
    batch = gs.compare_many([sim.with_seed(s) for s in (1, 2, 3, 4)])
    assert_bits([c.on.roll.standard_deviation for c in batch], r["roll_std_on"])
    singles = gs.run_many([sim.with_seed(s) for s in (1, 2, 3, 4)])
    assert_bits([m.roll.standard_deviation for m in singles], r["roll_std_on"])


def zdt1(x):
    # The formula of gyrostab_bfo's Zdt, summed in the same order.
    n = len(x)
    tail = 0.0
    for v in x[1:]:
        tail += v
    f1 = x[0]
    g = 1.0 + 9.0 * tail / (n - 1)
    return [f1, g * (1.0 - math.sqrt(f1 / g))]


def test_the_optimiser_on_zdt1_from_a_python_objective(reference):
    r = reference["bfo"]
    result = gs.pareto_minimize(zdt1, np.zeros(30), np.ones(30), seed=0, max_evaluations=25_000)
    assert result.evaluations == r["zdt1_seed0_evaluations"]
    assert_bits(gs.hypervolume(result.front, [1.1, 1.1]), r["zdt1_seed0_hypervolume"])
    assert_bits(result.front, r["zdt1_seed0_front"])
    # The Rust problem through the bindings: the same front again.
    rust = gs.pareto_minimize(gs.TestProblem.zdt1(30), seed=0, max_evaluations=25_000)
    assert_bits(rust.front, r["zdt1_seed0_front"])


def test_the_single_objective_optimiser(reference):
    r = reference["bfo"]

    def sphere(x):
        total = 0.0
        for v in x:
            total += v * v
        return total

    result = gs.minimize(sphere, np.full(3, -5.0), np.full(3, 5.0), seed=3, max_evaluations=5_000)
    assert result.evaluations == r["sphere_seed3_evaluations"]
    assert_bits(result.value, r["sphere_seed3_value"])
    assert_bits(result.x, r["sphere_seed3_x"])


def test_sizing_a_stabiliser(reference):
    r = reference["design"]
    problem = gs.DesignProblem(gs.Vessel.preset("jh750_linear_stand_in"), fidelity="frequency_domain",
                               max_time_on_stops=0.02)
    ref = problem.assess_reference()
    assert_bits([ref.reduction, ref.total_mass], [r["reference_reduction"], r["reference_total_mass"]])
    sizing = problem.size(0.5, evaluations=800)
    assert sizing.evaluations == r["sizing_evaluations"]
    design, verified = sizing.design, sizing.verified
    assert_bits(
        [design.total_mass, design.reduction, verified.reduction, design.spin_rate, design.damping],
        [r["sizing_total_mass"], r["sizing_reduction"], r["sizing_verified_reduction"], r["sizing_spin_rate"],
         r["sizing_damping"]],
    )


def test_the_bem_stand_in_held_and_free_to_sway(reference):
    # Last: the Rust program runs this case after every other one.
    r = reference["bem"]
    for name, preset in (("held", "jh750_bem_stand_in"), ("free", "jh750_bem_free_sway_stand_in")):
        sim = gs.Simulation(
            vessel=gs.Vessel.preset(preset),
            gyros=gs.DoubleGyro.preset("jh750_stand_in_pair"),
            sea=gs.Sea.irregular(gs.Spectrum.wmo_sea_state(3), seed=7, components=256, cutoff=6.0),
            duration=30.0,
        )
        comparison = sim.compare()
        run_matches(comparison.off, r[name]["off"])
        run_matches(comparison.on, r[name]["on"])
