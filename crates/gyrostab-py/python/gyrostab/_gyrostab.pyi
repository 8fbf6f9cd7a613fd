"""Type stubs of gyrostab's compiled core (SI units throughout: m, kg, s, rad,
N m). Every class and function is documented, with examples, in its
docstring."""

from collections.abc import Callable, Iterable, Sequence
from os import PathLike
from typing import Literal, Optional, Union, overload

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
GyroLike = Union["GyroUnit", "DoubleGyro", Sequence[Union["GyroUnit", "DoubleGyro"]]]

class GyrostabError(ValueError):
    """An error of the Rust core, with its message (naming the argument and
    the value)."""

# Spectra and seas

class SpectralMoments:
    low: float
    high: float
    m_minus1: float
    m0: float
    m1: float
    m2: float
    m4: Optional[float]
    significant_wave_height: float
    mean_period: float
    zero_crossing_period: float
    energy_period: float
    crest_period: Optional[float]
    spectral_bandwidth_nu: float
    spectral_bandwidth_epsilon: Optional[float]

class Spectrum:
    @staticmethod
    def jonswap(significant_wave_height: float, peak_period: float, peak_enhancement: float = 3.3) -> Spectrum: ...
    @staticmethod
    def pierson_moskowitz(
        significant_wave_height: float,
        *,
        peak_period: Optional[float] = None,
        mean_period: Optional[float] = None,
        zero_crossing_period: Optional[float] = None,
    ) -> Spectrum: ...
    @staticmethod
    def ittc_1978(significant_wave_height: float, mean_period: float) -> Spectrum: ...
    @staticmethod
    def wmo_sea_state(code: int) -> Spectrum: ...
    @staticmethod
    def tabulated(omega: FloatArray, density: FloatArray) -> Spectrum: ...
    @staticmethod
    def from_hz(frequency_hz: FloatArray, density_hz: FloatArray) -> Spectrum: ...
    @overload
    def density(self, omega: float) -> float: ...
    @overload
    def density(self, omega: FloatArray) -> FloatArray: ...
    def moment(self, order: int, *, low: Optional[float] = None, high: Optional[float] = None) -> float: ...
    def moments(self, *, low: Optional[float] = None, high: Optional[float] = None) -> SpectralMoments: ...
    def rms_slope(self, cutoff: float) -> float: ...

class Sea:
    @staticmethod
    def calm() -> Sea: ...
    @staticmethod
    def regular(*, period: float, amplitude: Optional[float] = None, slope_amplitude: Optional[float] = None) -> Sea: ...
    @staticmethod
    def irregular(spectrum: Spectrum, *, seed: int, components: int, cutoff: float) -> Sea: ...
    def with_seed(self, seed: int) -> Sea: ...
    @property
    def seed(self) -> Optional[int]: ...

def synthesize_wave(
    spectrum: Spectrum, *, seed: int, duration: float, components: int, cutoff: float, time_step: float
) -> tuple[FloatArray, FloatArray, FloatArray]: ...

# Vessels and hulls

class Hull:
    @staticmethod
    def from_file(path: Union[str, PathLike[str]]) -> Hull: ...
    @staticmethod
    def from_arrays(vertices: FloatArray, faces: npt.NDArray[np.int64]) -> Hull: ...
    @staticmethod
    def box(
        *, length: float, beam: float, depth: float, along_length: int = 20, across_beam: int = 6, up_depth: int = 4
    ) -> Hull: ...
    @staticmethod
    def wigley(
        *, length: float, beam: float, draught: float, depth: float, stations: int = 40, waterlines: int = 16
    ) -> Hull: ...
    @property
    def enclosed_volume(self) -> float: ...
    @property
    def triangles(self) -> int: ...
    def gz_curve(
        self, *, mass: float, longitudinal_centre_of_gravity: float, vertical_centre_of_gravity: float
    ) -> tuple[float, FloatArray, FloatArray]: ...

class Vessel:
    def __init__(
        self,
        *,
        displacement_mass: float,
        metacentric_height: float,
        beam: float,
        draft: float,
        waterline_length: float,
        roll_radius_of_gyration: Optional[float] = None,
        roll_inertia: Optional[float] = None,
        natural_roll_period: Optional[float] = None,
        added_inertia_fraction: Optional[float] = None,
        added_inertia: Optional[float] = None,
        damping_ratio: Optional[float] = None,
        linear_damping: Optional[float] = None,
        quadratic_damping: Optional[float] = None,
        cubic_damping: Optional[float] = None,
        metacentric_radius: Optional[float] = None,
        gz_polynomial: Optional[tuple[float, float]] = None,
        wave_slope_coefficient: Optional[float] = None,
        water_density: Optional[float] = None,
        gravity: Optional[float] = None,
        allow_unstable: Optional[bool] = None,
    ) -> None: ...
    @staticmethod
    def preset(
        name: Literal[
            "jh750_stand_in",
            "jh750_linear_stand_in",
            "jh750_bem_stand_in",
            "jh750_bem_free_sway_stand_in",
            "townsend_shenoi_4m",
            "seebar",
        ],
    ) -> Vessel: ...
    @staticmethod
    def presets() -> list[str]: ...
    @staticmethod
    def from_hull(
        hull: Hull,
        *,
        mass: float,
        longitudinal_centre_of_gravity: float,
        vertical_centre_of_gravity: float,
        roll_radius_of_gyration: Optional[float] = None,
        roll_inertia: Optional[float] = None,
        natural_roll_period: Optional[float] = None,
        added_inertia_fraction: Optional[float] = None,
        added_inertia: Optional[float] = None,
        damping_ratio: Optional[float] = None,
        linear_damping: Optional[float] = None,
        quadratic_damping: Optional[float] = None,
        cubic_damping: Optional[float] = None,
        wave_slope_coefficient: Optional[float] = None,
        allow_unstable: Optional[bool] = None,
    ) -> Vessel: ...
    def replace(
        self,
        *,
        displacement_mass: Optional[float] = None,
        metacentric_height: Optional[float] = None,
        beam: Optional[float] = None,
        draft: Optional[float] = None,
        waterline_length: Optional[float] = None,
        roll_radius_of_gyration: Optional[float] = None,
        roll_inertia: Optional[float] = None,
        natural_roll_period: Optional[float] = None,
        added_inertia_fraction: Optional[float] = None,
        added_inertia: Optional[float] = None,
        damping_ratio: Optional[float] = None,
        linear_damping: Optional[float] = None,
        quadratic_damping: Optional[float] = None,
        cubic_damping: Optional[float] = None,
        metacentric_radius: Optional[float] = None,
        gz_polynomial: Optional[tuple[float, float]] = None,
        wave_slope_coefficient: Optional[float] = None,
        water_density: Optional[float] = None,
        gravity: Optional[float] = None,
        allow_unstable: Optional[bool] = None,
    ) -> Vessel: ...
    @property
    def displacement_mass(self) -> float: ...
    @property
    def displacement_weight(self) -> float: ...
    @property
    def metacentric_height(self) -> float: ...
    @property
    def beam(self) -> float: ...
    @property
    def draft(self) -> float: ...
    @property
    def waterline_length(self) -> float: ...
    @property
    def roll_inertia(self) -> float: ...
    @property
    def added_inertia(self) -> float: ...
    @property
    def total_roll_inertia(self) -> float: ...
    @property
    def wave_slope_coefficient(self) -> float: ...
    @property
    def angle_of_vanishing_stability(self) -> Optional[float]: ...
    def natural_period(self) -> float: ...
    def damping_ratio(self) -> float: ...
    def imo_roll_period(self) -> float: ...
    @overload
    def righting_lever(self, heel: float) -> float: ...
    @overload
    def righting_lever(self, heel: FloatArray) -> FloatArray: ...

# Gyros

class GyroUnit:
    def __init__(
        self,
        *,
        gimbal_inertia: float,
        angular_momentum: Optional[float] = None,
        spin_inertia: Optional[float] = None,
        spin_rate: Optional[float] = None,
        damping: float = 0.0,
        quadratic_damping: float = 0.0,
        spring: float = 0.0,
        pendulum_moment: float = 0.0,
        max_precession: Optional[float] = None,
        mounting: Literal["single_gimbal", "turntable"] = "single_gimbal",
        spin_sense: Literal["positive", "negative"] = "positive",
    ) -> None: ...
    @staticmethod
    def preset(name: Literal["jh750_stand_in_unit", "townsend_shenoi_flywheel", "seebar_flywheel"]) -> GyroUnit: ...
    @staticmethod
    def presets() -> list[str]: ...
    def with_damping(self, damping: float) -> GyroUnit: ...
    def counter_rotating(self) -> GyroUnit: ...
    @property
    def angular_momentum(self) -> float: ...
    @property
    def gimbal_inertia(self) -> float: ...
    @property
    def damping(self) -> float: ...
    @property
    def quadratic_damping(self) -> float: ...
    @property
    def spring(self) -> float: ...
    @property
    def pendulum_moment(self) -> float: ...
    @property
    def max_precession(self) -> Optional[float]: ...
    @property
    def mounting(self) -> str: ...

class DoubleGyro:
    def __init__(self, unit: GyroUnit) -> None: ...
    @staticmethod
    def preset(name: Literal["jh750_stand_in_pair"]) -> DoubleGyro: ...
    @staticmethod
    def presets() -> list[str]: ...
    @property
    def units(self) -> tuple[GyroUnit, GyroUnit]: ...

# Simulation

class SignalStatistics:
    mean: float
    standard_deviation: float
    rms: float
    max_abs: float
    significant_amplitude: float

class PrecessionUse:
    max_precession: float
    time_on_stops: float
    mean_damper_power: float

class Capsize:
    time: float
    angle: float

class RunMetrics:
    roll: SignalStatistics
    wave_slope: SignalStatistics
    precession: list[PrecessionUse]
    max_precession: float
    max_total_roll_torque: float
    max_total_pitch_torque: float
    max_total_yaw_torque: float
    max_unit_yaw_torque: float
    capsize: Optional[Capsize]

class RunResult:
    time: FloatArray
    wave_slope: FloatArray
    wave_moment: FloatArray
    roll: FloatArray
    roll_rate: FloatArray
    precession: list[FloatArray]
    precession_rate: list[FloatArray]
    damper_power: list[FloatArray]
    unit_torque: list[FloatArray]
    total_torque: FloatArray
    metrics: RunMetrics
    def __len__(self) -> int: ...

class RollReduction:
    by_standard_deviation: float
    by_maximum: float
    by_significant_amplitude: float

class Comparison:
    off: RunResult
    on: RunResult
    reduction: RollReduction

class ComparisonMetrics:
    off: RunMetrics
    on: RunMetrics
    reduction: RollReduction

class Spread:
    mean: float
    standard_deviation: float
    lower_95: float
    upper_95: float
    count: int

class SeedOutcome:
    seed: int
    roll_std_off: float
    roll_std_on: float
    reduction_std: float
    reduction_max: float
    reduction_significant: float
    max_precession: float
    capsized: bool

class MonteCarloSummary:
    seeds: list[SeedOutcome]
    roll_std_off: Spread
    roll_std_on: Spread
    reduction_std: Spread
    reduction_max: Spread
    reduction_significant: Spread
    max_precession: Spread
    capsized: int

class Simulation:
    def __init__(
        self,
        *,
        vessel: Vessel,
        duration: float,
        gyros: Optional[GyroLike] = None,
        sea: Optional[Sea] = None,
        step: Optional[float] = None,
        method: Literal["rk4", "dormand_prince"] = "rk4",
        rtol: Optional[float] = None,
        atol: Optional[float] = None,
        output_interval: Optional[float] = None,
        capsize_angle: Optional[float] = None,
        initial_roll: float = 0.0,
        initial_roll_rate: float = 0.0,
    ) -> None: ...
    def run(self) -> RunResult: ...
    def run_gyros_off(self) -> RunResult: ...
    def compare(self) -> Comparison: ...
    def with_seed(self, seed: int) -> Simulation: ...
    def monte_carlo(self, seeds: Iterable[int]) -> MonteCarloSummary: ...
    def rao(self, omega: FloatArray) -> FloatArray: ...
    @property
    def duration(self) -> float: ...
    @property
    def output_interval(self) -> float: ...
    @property
    def unit_count(self) -> int: ...

def run_many(simulations: Sequence[Simulation], *, gyros_on: bool = True) -> list[RunMetrics]: ...
def compare_many(simulations: Sequence[Simulation]) -> list[ComparisonMetrics]: ...

# Frequency domain

class ResponseStatistics:
    excitation_std: float
    roll_std: float
    roll_rate_std: float
    precession_std: list[float]
    precession_rate_std: list[float]
    roll_damping: float
    precession_damping: list[float]

class RollPrediction:
    off: ResponseStatistics
    on: ResponseStatistics
    reduction: float

def predict_in_sea(vessel: Vessel, gyros: GyroLike, spectrum: Spectrum, *, cutoff: float) -> RollPrediction: ...
def rao(vessel: Vessel, gyros: Optional[GyroLike], omega: FloatArray) -> FloatArray: ...

# The optimiser

class TestProblem:
    @staticmethod
    def zdt1(variables: int = 30) -> TestProblem: ...
    @staticmethod
    def zdt2(variables: int = 30) -> TestProblem: ...
    @staticmethod
    def zdt3(variables: int = 30) -> TestProblem: ...
    @staticmethod
    def dtlz2(objectives: int = 3, variables: int = 12) -> TestProblem: ...
    @property
    def dimension(self) -> int: ...
    @property
    def objectives(self) -> int: ...
    @property
    def lower(self) -> FloatArray: ...
    @property
    def upper(self) -> FloatArray: ...
    def evaluate(self, x: FloatArray) -> FloatArray: ...

class BfoResult:
    x: FloatArray
    value: float
    violation: float
    evaluations: int
    invalid_evaluations: int
    generations: int
    stop: str

class ParetoResult:
    x: FloatArray
    front: FloatArray
    violation: FloatArray
    evaluations: int
    invalid_evaluations: int
    generations: int
    stop: str

Objective = Callable[[FloatArray], object]

def minimize(
    objective: Union[Objective, TestProblem],
    lower: Optional[FloatArray] = None,
    upper: Optional[FloatArray] = None,
    *,
    seed: int,
    max_evaluations: Optional[int] = None,
    population: Optional[int] = None,
    constraints: int = 0,
    target: Optional[float] = None,
) -> BfoResult: ...
def pareto_minimize(
    objective: Union[Objective, TestProblem],
    lower: Optional[FloatArray] = None,
    upper: Optional[FloatArray] = None,
    *,
    seed: int,
    objectives: int = 2,
    max_evaluations: Optional[int] = None,
    population: Optional[int] = None,
    archive_capacity: Optional[int] = None,
    constraints: int = 0,
) -> ParetoResult: ...
def hypervolume(points: FloatArray, reference: Sequence[float]) -> float: ...

# The design problem

class Assessment:
    dimensions: list[float]
    spin_rate: float
    damping: float
    fidelity: str
    units: int
    rotor_mass: float
    angular_momentum: float
    total_mass: float
    total_angular_momentum: float
    reduction: float
    sea_reductions: list[tuple[str, float]]
    objectives: list[float]
    constraints: list[tuple[str, float]]
    feasible: bool

class Sizing:
    target: float
    screened_target: float
    rounds: int
    design: Assessment
    verified: Assessment
    angular_momentum_per_displacement: float
    rule_of_thumb: list[float]
    verified_feasible: bool
    evaluations: int

class DesignProblem:
    def __init__(
        self,
        vessel: Vessel,
        *,
        seas: Optional[Sequence[tuple[str, Spectrum]]] = None,
        fidelity: Literal["time_domain", "frequency_domain"] = "time_domain",
        max_time_on_stops: Optional[float] = None,
    ) -> None: ...
    def assess_reference(self) -> Assessment: ...
    def size(
        self,
        target: float,
        *,
        evaluations: Optional[int] = None,
        population: Optional[int] = None,
        seed: Optional[int] = None,
    ) -> Sizing: ...
    @property
    def sea_names(self) -> list[str]: ...
