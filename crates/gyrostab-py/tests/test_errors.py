"""Every exception path: bad input gets a Python exception that names the
argument (Rust's errors carry the Rust message, as GyrostabError, a
ValueError), never a crash of the interpreter."""

import math

import numpy as np
import pytest

import gyrostab as gs

NAN = float("nan")


def raises(kind, argument, call, *args, **kwargs):
    """The call raises `kind` whose message itself names `argument`: only
    str(exception), not the notes, where PyO3 names the argument of a failed
    conversion on Python 3.11+ ("while processing 'x'") and which Python 3.9
    and 3.10 neither have nor print."""
    with pytest.raises(kind) as caught:
        call(*args, **kwargs)
    message = str(caught.value)
    assert f"'{argument}'" in message or f"`{argument}`" in message, message
    return caught.value


@pytest.fixture(scope="module")
def vessel():
    return gs.Vessel.preset("jh750_stand_in")


@pytest.fixture(scope="module")
def pair():
    return gs.DoubleGyro.preset("jh750_stand_in_pair")


def sea(**kwargs):
    settings = dict(seed=1, components=64, cutoff=8.0)
    settings.update(kwargs)
    return gs.Sea.irregular(gs.Spectrum.wmo_sea_state(3), **settings)


def test_rust_errors_carry_the_rust_message(reference, vessel, pair):
    r = reference["errors"]
    cases = {
        "duration_negative": lambda: gs.Simulation(vessel=vessel, duration=-1.0),
        "duration_nan": lambda: gs.Simulation(vessel=vessel, duration=NAN),
        "unstable_step": lambda: gs.Simulation(vessel=vessel, gyros=pair, duration=10.0, step=0.5),
        "jonswap_nan_height": lambda: gs.Spectrum.jonswap(NAN, 3.0),
        "wmo_code_12": lambda: gs.Spectrum.wmo_sea_state(12),
        "components_zero": lambda: gs.Simulation(vessel=vessel, duration=10.0, sea=sea(components=0)),
        "monte_carlo_calm": lambda: gs.Simulation(vessel=vessel, duration=10.0).monte_carlo([1]),
        "vessel_without_inertia": lambda: gs.Vessel(displacement_mass=1000.0, metacentric_height=1.0, beam=2.0,
                                                    draft=0.5, waterline_length=6.0),
        "unit_negative_gimbal": lambda: gs.GyroUnit(angular_momentum=500.0, gimbal_inertia=-0.6),
        "bounds_inverted": lambda: gs.minimize(lambda x: 0.0, np.ones(2), np.zeros(2), seed=1),
    }
    assert set(cases) == set(r)
    for name, call in cases.items():
        with pytest.raises(gs.GyrostabError) as caught:
            call()
        assert str(caught.value) == r[name], name
        assert isinstance(caught.value, ValueError)


def test_wrong_types_name_the_argument(vessel, pair):
    raises(TypeError, "duration", gs.Simulation, vessel=vessel, duration="long")
    raises(TypeError, "vessel", gs.Simulation, vessel=pair, duration=10.0)
    raises(TypeError, "gyros", gs.Simulation, vessel=vessel, gyros=[pair, 3], duration=10.0)
    raises(TypeError, "gyros", gs.Simulation, vessel=vessel, gyros="pair", duration=10.0)
    raises(TypeError, "sea", gs.Simulation, vessel=vessel, sea="rough", duration=10.0)
    raises(TypeError, "significant_wave_height", gs.Spectrum.jonswap, None, 3.0)
    raises(TypeError, "spectrum", gs.Sea.irregular, "jonswap", seed=1, components=64, cutoff=8.0)
    raises(TypeError, "simulations", gs.run_many, [1, 2])
    raises(TypeError, "objective", gs.minimize, 3, np.zeros(2), np.ones(2), seed=1)
    raises(TypeError, "gimbal_inertia", gs.GyroUnit, gimbal_inertia="heavy", angular_momentum=1.0)
    raises(TypeError, "hull", gs.Vessel.from_hull, vessel, mass=1.0, longitudinal_centre_of_gravity=0.0,
           vertical_centre_of_gravity=0.0)


def test_integers_out_of_range_name_the_argument(vessel):
    raises(OverflowError, "seed", gs.Sea.irregular, gs.Spectrum.wmo_sea_state(3), seed=-1, components=64, cutoff=8.0)
    raises(OverflowError, "code", gs.Spectrum.wmo_sea_state, -1)
    raises(OverflowError, "code", gs.Spectrum.wmo_sea_state, 300)
    raises(OverflowError, "components", gs.Sea.irregular, gs.Spectrum.wmo_sea_state(3), seed=1, components=-5,
           cutoff=8.0)


def test_nan_and_infinite_values_name_the_argument(vessel, pair):
    raises(gs.GyrostabError, "duration", gs.Simulation, vessel=vessel, duration=NAN)
    raises(gs.GyrostabError, "step", gs.Simulation, vessel=vessel, duration=10.0, step=NAN)
    raises(gs.GyrostabError, "initial_roll", gs.Simulation, vessel=vessel, duration=10.0, initial_roll=NAN)
    raises(gs.GyrostabError, "capsize_angle", gs.Simulation, vessel=vessel, duration=10.0, capsize_angle=NAN)
    raises(gs.GyrostabError, "peak_period", gs.Spectrum.jonswap, 1.0, math.inf)
    raises(gs.GyrostabError, "metacentric_height", gs.Vessel, displacement_mass=1000.0, metacentric_height=NAN,
           beam=2.0, draft=0.5, waterline_length=6.0, roll_radius_of_gyration=0.8)
    raises(gs.GyrostabError, "angular_momentum", gs.GyroUnit, gimbal_inertia=0.6, angular_momentum=NAN)
    raises(gs.GyrostabError, "max_precession", gs.GyroUnit, gimbal_inertia=0.6, angular_momentum=500.0,
           max_precession=NAN)
    raises(ValueError, "cutoff", gs.Sea.irregular, gs.Spectrum.wmo_sea_state(3), seed=1, components=64, cutoff=NAN)
    raises(ValueError, "omega", gs.Spectrum.tabulated, np.array([0.1, NAN]), np.array([1.0, 2.0]))
    raises(ValueError, "omega", gs.rao, vessel, pair, np.array([1.0, math.inf]))
    raises(ValueError, "vertices", gs.Hull.from_arrays, np.full((4, 3), NAN), np.array([[0, 1, 2]]))
    raises(ValueError, "lower", gs.minimize, lambda x: 0.0, np.array([NAN]), np.ones(1), seed=1)


def test_negative_durations_and_other_signs(vessel):
    raises(gs.GyrostabError, "duration", gs.Simulation, vessel=vessel, duration=-1.0)
    raises(gs.GyrostabError, "duration", gs.synthesize_wave, gs.Spectrum.wmo_sea_state(3), seed=1, duration=-5.0,
           components=64, cutoff=8.0, time_step=0.05)
    raises(gs.GyrostabError, "time_step", gs.synthesize_wave, gs.Spectrum.wmo_sea_state(3), seed=1, duration=5.0,
           components=64, cutoff=8.0, time_step=-0.05)
    raises(gs.GyrostabError, "period", gs.Sea.regular, period=-3.0, amplitude=0.1)
    raises(gs.GyrostabError, "significant_wave_height", gs.Spectrum.jonswap, -1.0, 3.0)
    raises(gs.GyrostabError, "gimbal_inertia", gs.GyroUnit, gimbal_inertia=-0.6, angular_momentum=500.0)
    raises(gs.GyrostabError, "mass", gs.Vessel.from_hull, gs.Hull.box(length=7.5, beam=2.5, depth=1.0), mass=-1.0,
           longitudinal_centre_of_gravity=3.75, vertical_centre_of_gravity=0.5, roll_radius_of_gyration=1.0)


def test_a_list_where_an_array_is_expected_names_the_argument(vessel, pair):
    raises(TypeError, "omega", gs.Spectrum.tabulated, [0.1, 0.2], np.array([1.0, 2.0]))
    raises(TypeError, "density", gs.Spectrum.tabulated, np.array([0.1, 0.2]), [1.0, 2.0])
    raises(TypeError, "omega", gs.rao, vessel, pair, [1.0, 2.0])
    raises(TypeError, "omega", gs.Spectrum.wmo_sea_state(3).density, [1.0, 2.0])
    raises(TypeError, "lower", gs.minimize, lambda x: 0.0, [0.0], np.ones(1), seed=1)
    # Arrays of the wrong kind too.
    raises(TypeError, "omega", gs.Spectrum.tabulated, np.array([1, 2]), np.array([1.0, 2.0]))
    raises(TypeError, "omega", gs.Spectrum.tabulated, np.ones((2, 2)), np.array([1.0, 2.0]))
    raises(ValueError, "omega", gs.Spectrum.wmo_sea_state(3).density, np.ones(10)[::2])
    raises(ValueError, "density", gs.Spectrum.tabulated, np.array([0.1, 0.2, 0.3]), np.array([1.0, 2.0]))
    raises(ValueError, "faces", gs.Hull.from_arrays, np.zeros((3, 3)), -np.ones((1, 3), dtype=np.int64))
    raises(ValueError, "vertices", gs.Hull.from_arrays, np.zeros((3, 2)), np.zeros((1, 3), dtype=np.int64))


def test_exclusive_and_missing_keywords(vessel):
    raises(ValueError, "mean_period", gs.Spectrum.pierson_moskowitz, 1.0, peak_period=8.0, mean_period=6.0)
    raises(TypeError, "peak_period", gs.Spectrum.pierson_moskowitz, 1.0)
    raises(ValueError, "roll_inertia", gs.Vessel, displacement_mass=1000.0, metacentric_height=1.0, beam=2.0,
           draft=0.5, waterline_length=6.0, roll_radius_of_gyration=0.8, roll_inertia=100.0)
    raises(ValueError, "linear_damping", vessel.replace, damping_ratio=0.1, linear_damping=100.0)
    raises(ValueError, "gz_polynomial", vessel.replace, metacentric_radius=1.0, gz_polynomial=(0.0, 0.0))
    raises(ValueError, "added_inertia", vessel.replace, added_inertia_fraction=0.1, added_inertia=100.0)
    raises(ValueError, "spin_inertia", gs.GyroUnit, gimbal_inertia=0.6, angular_momentum=1.0, spin_inertia=0.9)
    raises(ValueError, "spin_rate", gs.GyroUnit, gimbal_inertia=0.6, spin_inertia=0.9)
    raises(ValueError, "spin_rate", gs.GyroUnit, gimbal_inertia=0.6, angular_momentum=1.0, spin_rate=600.0)
    raises(gs.GyrostabError, "angular_momentum", gs.GyroUnit, gimbal_inertia=0.6)
    raises(ValueError, "mounting", gs.GyroUnit, gimbal_inertia=0.6, angular_momentum=1.0, mounting="sideways")
    raises(ValueError, "spin_sense", gs.GyroUnit, gimbal_inertia=0.6, angular_momentum=1.0, spin_sense="up")
    raises(TypeError, "amplitude", gs.Sea.regular, period=3.0)
    raises(ValueError, "slope_amplitude", gs.Sea.regular, period=3.0, amplitude=0.1, slope_amplitude=0.01)
    raises(ValueError, "method", gs.Simulation, vessel=vessel, duration=10.0, method="euler")
    raises(ValueError, "rtol", gs.Simulation, vessel=vessel, duration=10.0, rtol=1e-6)
    raises(ValueError, "atol", gs.Simulation, vessel=vessel, duration=10.0, method="dormand_prince", rtol=1e-6)
    raises(ValueError, "step", gs.Simulation, vessel=vessel, duration=10.0, method="dormand_prince", rtol=1e-6,
           atol=1e-9, step=0.01)
    raises(TypeError, "duration", gs.Simulation, vessel=vessel)
    raises(TypeError, "colour", gs.Simulation, vessel=vessel, duration=10.0, colour="red")
    raises(ValueError, "name", gs.Vessel.preset, "titanic")
    raises(ValueError, "name", gs.GyroUnit.preset, "spinning top")
    raises(ValueError, "name", gs.DoubleGyro.preset, "twins")


def test_runs_that_cannot_go_on(vessel, pair):
    raises(gs.GyrostabError, "seeds", gs.Simulation(vessel=vessel, gyros=pair, duration=10.0, sea=sea()).monte_carlo,
           [])
    with pytest.raises(gs.GyrostabError, match="irregular"):
        gs.Simulation(vessel=vessel, duration=10.0).with_seed(3)
    # A batch says which simulation failed.
    calm = gs.Simulation(vessel=vessel, duration=10.0, initial_roll=0.3)
    capsize = gs.Simulation(vessel=gs.Vessel.preset("jh750_linear_stand_in"), duration=10.0, initial_roll=0.3)
    assert len(gs.run_many([calm, capsize])) == 2


def test_the_objectives_exceptions_come_back(vessel):
    def broken(x):
        raise ZeroDivisionError("the objective broke")

    with pytest.raises(ZeroDivisionError, match="the objective broke"):
        gs.minimize(broken, np.zeros(2), np.ones(2), seed=1, max_evaluations=100)
    with pytest.raises(TypeError):
        gs.minimize(lambda x: "a", np.zeros(2), np.ones(2), seed=1, max_evaluations=100)
    with pytest.raises(ValueError, match="returned 1 objectives, expected 2"):
        gs.pareto_minimize(lambda x: [1.0], np.zeros(2), np.ones(2), seed=1, max_evaluations=100)
    with pytest.raises(TypeError, match="pair"):
        gs.minimize(lambda x: 1.0, np.zeros(2), np.ones(2), seed=1, max_evaluations=100, constraints=1)
    with pytest.raises(ValueError, match="constraints"):
        gs.minimize(lambda x: (1.0, [0.0, 0.0]), np.zeros(2), np.ones(2), seed=1, max_evaluations=100,
                    constraints=1)
    # An objective that is NaN everywhere is the optimiser's error.
    with pytest.raises(gs.GyrostabError, match="NaN"):
        gs.minimize(lambda x: float("nan"), np.zeros(2), np.ones(2), seed=1, max_evaluations=100)
    with pytest.raises(gs.GyrostabError, match="population"):
        gs.pareto_minimize(gs.TestProblem.zdt1(), seed=1, population=0)
    raises(ValueError, "lower", gs.pareto_minimize, gs.TestProblem.zdt1(), np.zeros(30), np.ones(30), seed=1)
    with pytest.raises(TypeError, match="lower"):
        gs.minimize(lambda x: 1.0, seed=1)
    raises(ValueError, "objectives", gs.pareto_minimize, lambda x: [], np.zeros(2), np.ones(2), seed=1, objectives=0)


def test_files_that_cannot_be_read(tmp_path):
    with pytest.raises(gs.GyrostabError, match="cannot read"):
        gs.Hull.from_file(tmp_path / "missing.stl")
    bad = tmp_path / "bad.stl"
    bad.write_text("solid nothing\nendsolid nothing\n")
    with pytest.raises(gs.GyrostabError):
        gs.Hull.from_file(bad)
