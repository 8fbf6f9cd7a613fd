"""numba peers of the ODE and simulation benchmarks, beside the criterion
benches of the same problems (benches/benches/ode.rs and sim.rs).

Set-up (a virtual environment outside the repository):

    python -m venv numba-venv
    numba-venv/bin/pip install numba numpy scipy

Usage, in one sitting with criterion (docs/benchmarks.md, "numba"):

    cargo run --release -p gyrostab-benches --bin numba_reference -- target/numba_reference.json
    python benches/python/numba_peers.py target/numba_reference.json \
        [--repeats N] [--criterion target/criterion] [--no-write]

The Rust binary `numba_reference` writes the problems' inputs and our
results: the seed paper's four-state system (PaperRollSystem::stand_in_vessel)
with gyrostab's RK4 final state, and the 150 s double-gyro simulation's roll
model, both units, the wave-slope table the integrator reads and
Simulation::run()'s series. This script

1. integrates the paper's four states (eq. 30-31 with k3, `math.sin` forcing
   at every stage, `math.cos(beta)`) by RK4 under @njit, 15,000 steps of
   0.01 s from rest, final state only and every step stored, written as a
   Python user of the field would write it; with SciPy's solve_ivp(RK45)
   and a pure-Python RK4 for context; and compares the final state with
   gyrostab's RK4;
2. integrates the simulation's coupled equations (RollModel's roll equation,
   GyroUnit::coupling's precession equation with its damping, spring,
   pendulum and end stops) by RK4 under @njit on the same table, storing
   the states every 0.01 s: both units as six states, and the pair folded
   into four (as Simulation::run integrates it); and compares the roll
   series with gyrostab's;
3. times each numba function as the median of many calls after a warm-up
   call (the first call, which compiles, reported separately) and writes
   results/numba_peers.json with the machine, the versions, the load
   average and, given --criterion, criterion's medians of the same cases
   from the directory of that sitting and the ratios ours / numba.
"""

import argparse
import json
import math
import os
import platform
import statistics
import sys
import time
from importlib.metadata import version
from pathlib import Path

import numpy as np
from numba import njit

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "numba_peers.json"

# criterion's cases (group, function) of the same problems.
CRITERION_CASES = {
    "rk4_final_state": ("rk4_paper_system_150s_h0.01", "gyrostab_final_state"),
    "rk4_every_step_stored": ("rk4_paper_system_150s_h0.01", "gyrostab_every_step_stored"),
    "rk4_ode_solvers": ("rk4_paper_system_150s_h0.01", "ode_solvers_rk4"),
    "sim_build_and_run": (
        "sim_150s_double_gyro_rk4_0.01_256_components",
        "gyrostab_build_and_run",
    ),
    "sim_ode_solvers": (
        "sim_150s_double_gyro_rk4_0.01_256_components",
        "ode_solvers_rk4_same_equations",
    ),
}


# --- 1. The seed paper's four states ----------------------------------------


@njit
def paper_rhs(t, phi, dphi, beta, dbeta, I, c1, c3, k1, k3, k5, h0, J, C, M0, w):
    """Eq. 30-31: the double gyro folded into 2 h0, M(t) = M0 sin(w t)."""
    M = M0 * math.sin(w * t)
    cb = math.cos(beta)
    ddphi = (
        -c1 * dphi
        - c3 * dphi**3
        - k1 * phi
        - k3 * phi**3
        - k5 * phi**5
        - 2.0 * h0 * dbeta * cb / I
        + M / I
    )
    ddbeta = (h0 * dphi * cb - C * dbeta) / J
    return dphi, ddphi, dbeta, ddbeta


@njit
def paper_rk4_final(h, n, I, c1, c3, k1, k3, k5, h0, J, C, M0, w):
    """RK4 from rest, n steps of h; the final state."""
    p = (I, c1, c3, k1, k3, k5, h0, J, C, M0, w)
    y0 = y1 = y2 = y3 = 0.0
    for i in range(n):
        t = i * h
        a0, a1, a2, a3 = paper_rhs(t, y0, y1, y2, y3, *p)
        b0, b1, b2, b3 = paper_rhs(
            t + 0.5 * h, y0 + 0.5 * h * a0, y1 + 0.5 * h * a1, y2 + 0.5 * h * a2, y3 + 0.5 * h * a3, *p
        )
        c0, c1_, c2, c3_ = paper_rhs(
            t + 0.5 * h, y0 + 0.5 * h * b0, y1 + 0.5 * h * b1, y2 + 0.5 * h * b2, y3 + 0.5 * h * b3, *p
        )
        d0, d1, d2, d3 = paper_rhs(t + h, y0 + h * c0, y1 + h * c1_, y2 + h * c2, y3 + h * c3_, *p)
        y0 += h / 6.0 * (a0 + 2.0 * b0 + 2.0 * c0 + d0)
        y1 += h / 6.0 * (a1 + 2.0 * b1 + 2.0 * c1_ + d1)
        y2 += h / 6.0 * (a2 + 2.0 * b2 + 2.0 * c2 + d2)
        y3 += h / 6.0 * (a3 + 2.0 * b3 + 2.0 * c3_ + d3)
    return np.array([y0, y1, y2, y3])


@njit
def paper_rk4_stored(h, n, I, c1, c3, k1, k3, k5, h0, J, C, M0, w):
    """The same RK4, every step stored: an (n + 1) x 4 array."""
    p = (I, c1, c3, k1, k3, k5, h0, J, C, M0, w)
    out = np.empty((n + 1, 4))
    y0 = y1 = y2 = y3 = 0.0
    out[0, :] = 0.0
    for i in range(n):
        t = i * h
        a0, a1, a2, a3 = paper_rhs(t, y0, y1, y2, y3, *p)
        b0, b1, b2, b3 = paper_rhs(
            t + 0.5 * h, y0 + 0.5 * h * a0, y1 + 0.5 * h * a1, y2 + 0.5 * h * a2, y3 + 0.5 * h * a3, *p
        )
        c0, c1_, c2, c3_ = paper_rhs(
            t + 0.5 * h, y0 + 0.5 * h * b0, y1 + 0.5 * h * b1, y2 + 0.5 * h * b2, y3 + 0.5 * h * b3, *p
        )
        d0, d1, d2, d3 = paper_rhs(t + h, y0 + h * c0, y1 + h * c1_, y2 + h * c2, y3 + h * c3_, *p)
        y0 += h / 6.0 * (a0 + 2.0 * b0 + 2.0 * c0 + d0)
        y1 += h / 6.0 * (a1 + 2.0 * b1 + 2.0 * c1_ + d1)
        y2 += h / 6.0 * (a2 + 2.0 * b2 + 2.0 * c2 + d2)
        y3 += h / 6.0 * (a3 + 2.0 * b3 + 2.0 * c3_ + d3)
        out[i + 1, 0] = y0
        out[i + 1, 1] = y1
        out[i + 1, 2] = y2
        out[i + 1, 3] = y3
    return out


def paper_rk4_constants_frozen(constants):
    """The final-state RK4 with the constants as module-level globals, as a
    script would often hold them: numba freezes globals into the compiled
    code, so LLVM sees the values (and the zero k3, k5, c3)."""
    I, c1, c3, k1, k3, k5, h0, J, C, M0, w = constants

    @njit
    def rhs(t, phi, dphi, beta, dbeta):
        M = M0 * math.sin(w * t)
        cb = math.cos(beta)
        ddphi = (
            -c1 * dphi
            - c3 * dphi**3
            - k1 * phi
            - k3 * phi**3
            - k5 * phi**5
            - 2.0 * h0 * dbeta * cb / I
            + M / I
        )
        return dphi, ddphi, dbeta, (h0 * dphi * cb - C * dbeta) / J

    @njit
    def final(h, n):
        y0 = y1 = y2 = y3 = 0.0
        for i in range(n):
            t = i * h
            a0, a1, a2, a3 = rhs(t, y0, y1, y2, y3)
            b0, b1, b2, b3 = rhs(t + 0.5 * h, y0 + 0.5 * h * a0, y1 + 0.5 * h * a1, y2 + 0.5 * h * a2, y3 + 0.5 * h * a3)
            e0, e1, e2, e3 = rhs(t + 0.5 * h, y0 + 0.5 * h * b0, y1 + 0.5 * h * b1, y2 + 0.5 * h * b2, y3 + 0.5 * h * b3)
            d0, d1, d2, d3 = rhs(t + h, y0 + h * e0, y1 + h * e1, y2 + h * e2, y3 + h * e3)
            y0 += h / 6.0 * (a0 + 2.0 * b0 + 2.0 * e0 + d0)
            y1 += h / 6.0 * (a1 + 2.0 * b1 + 2.0 * e1 + d1)
            y2 += h / 6.0 * (a2 + 2.0 * b2 + 2.0 * e2 + d2)
            y3 += h / 6.0 * (a3 + 2.0 * b3 + 2.0 * e3 + d3)
        return np.array([y0, y1, y2, y3])

    return final


def paper_python_rk4(h, n, constants):
    """The same RK4 in pure Python (context only)."""
    I, c1, c3, k1, k3, k5, h0, J, C, M0, w = constants

    def rhs(t, y):
        phi, dphi, beta, dbeta = y
        M = M0 * math.sin(w * t)
        cb = math.cos(beta)
        ddphi = -c1 * dphi - c3 * dphi**3 - k1 * phi - k3 * phi**3 - k5 * phi**5 - 2.0 * h0 * dbeta * cb / I + M / I
        return (dphi, ddphi, dbeta, (h0 * dphi * cb - C * dbeta) / J)

    y = (0.0, 0.0, 0.0, 0.0)
    for i in range(n):
        t = i * h
        a = rhs(t, y)
        b = rhs(t + 0.5 * h, tuple(v + 0.5 * h * k for v, k in zip(y, a)))
        c = rhs(t + 0.5 * h, tuple(v + 0.5 * h * k for v, k in zip(y, b)))
        d = rhs(t + h, tuple(v + h * k for v, k in zip(y, c)))
        y = tuple(v + h / 6.0 * (p + 2.0 * q + 2.0 * r + s) for v, p, q, r, s in zip(y, a, b, c, d))
    return np.array(y)


def paper_scipy_rk45(duration, constants, rtol=1e-8, atol=1e-10):
    """SciPy's solve_ivp(RK45) at the DP5(4) bench's tolerances (context)."""
    from scipy.integrate import solve_ivp

    I, c1, c3, k1, k3, k5, h0, J, C, M0, w = constants

    def rhs(t, y):
        phi, dphi, beta, dbeta = y
        M = M0 * math.sin(w * t)
        cb = math.cos(beta)
        ddphi = -c1 * dphi - c3 * dphi**3 - k1 * phi - k3 * phi**3 - k5 * phi**5 - 2.0 * h0 * dbeta * cb / I + M / I
        return [dphi, ddphi, dbeta, (h0 * dphi * cb - C * dbeta) / J]

    solution = solve_ivp(rhs, (0.0, duration), [0.0, 0.0, 0.0, 0.0], method="RK45", rtol=rtol, atol=atol)
    return solution


# --- 2. The 150 s double-gyro simulation ------------------------------------
#
# The roll equation of gyrostab-hydro's RollModel (linear restoring, as the
# 7.5 m linear stand-in has), each unit's precession equation as
# gyrostab-gyro's GyroUnit::coupling writes it, and the wave slope read
# from the table at the nearest sample (every RK4 stage time is a sample:
# the table is at half the step):
#
#   (I44 + A44) phi'' = Delta GM r alpha(t) - B(phi') - Delta GM phi + sum_i (-h0_i beta_i' cos beta_i)
#   J_i beta_i'' = h0_i phi' cos beta_i - Hc_i sin beta_i - beta_i' (C_i + C2_i |beta_i'|) - K_i beta_i
#                  + stop_i(beta_i, beta_i')
#   B(phi') = phi' (B1 + B2 |phi'| + B3 phi'^2)
#   stop(beta, beta') = -sign(beta) max(0, k d + c sign(beta) beta'), d = |beta| - beta_max > 0,
#                       k = J w_s^2, c = 2 zeta_s J w_s (0 inside the stops)
#
# The operations are in gyrostab's order, with its reciprocals of the
# inertias, so the agreement is at round-off.


@njit
def coupled_rhs(t, y, dy, roll, units, slope, inverse_table_step):
    """The coupled right-hand side of 2 + 2n states into dy. roll holds
    (1/(I44+A44), weight, GM (wave moment), r, GM (restoring), B1, B2, B3);
    each row of units (h0, 1/J, C, C2, K, Hc, has stops, beta_max, k, c)."""
    inverse_inertia, weight, gm_wave, r, gm, b1, b2, b3 = roll
    phi, dphi = y[0], y[1]
    n = int(t * inverse_table_step + 0.5)
    moment = weight * gm_wave * r * slope[n]
    for i in range(units.shape[0]):
        h0, inverse_j, c, c2, k, hc, has_stops, beta_max, k_stop, c_stop = units[i]
        beta, dbeta = y[2 + 2 * i], y[3 + 2 * i]
        cb = math.cos(beta)
        gyroscopic = h0 * dphi * cb
        pendulum = 0.0 if hc == 0.0 else hc * math.sin(beta)
        passive = -dbeta * (c + c2 * abs(dbeta)) - k * beta
        stops = 0.0
        if has_stops != 0.0:
            excess = abs(beta) - beta_max
            if excess > 0.0:
                sign = math.copysign(1.0, beta)
                contact = max(k_stop * excess + c_stop * dbeta * sign, 0.0)
                stops = -sign * contact
        torque = passive + stops
        dy[2 + 2 * i] = dbeta
        dy[3 + 2 * i] = (gyroscopic - pendulum + torque) * inverse_j
        moment += -h0 * dbeta * cb
    damping = dphi * (b1 + b2 * abs(dphi) + b3 * dphi * dphi)
    dy[0] = dphi
    dy[1] = (moment - damping - weight * (gm * phi)) * inverse_inertia


@njit
def simulate(h, n, roll, units, slope, inverse_table_step):
    """RK4 of the coupled model from rest, n steps of h, the states stored
    every step: an (n + 1) x (2 + 2 units) array."""
    m = 2 + 2 * units.shape[0]
    out = np.empty((n + 1, m))
    y = np.zeros(m)
    k1 = np.empty(m)
    k2 = np.empty(m)
    k3 = np.empty(m)
    k4 = np.empty(m)
    stage = np.empty(m)
    out[0, :] = y
    t = 0.0
    for i in range(1, n + 1):
        t_next = i * h
        step = t_next - t
        half = 0.5 * step
        coupled_rhs(t, y, k1, roll, units, slope, inverse_table_step)
        for j in range(m):
            stage[j] = y[j] + k1[j] * half
        coupled_rhs(t + half, stage, k2, roll, units, slope, inverse_table_step)
        for j in range(m):
            stage[j] = y[j] + k2[j] * half
        coupled_rhs(t + half, stage, k3, roll, units, slope, inverse_table_step)
        for j in range(m):
            stage[j] = y[j] + k3[j] * step
        coupled_rhs(t + step, stage, k4, roll, units, slope, inverse_table_step)
        sixth = step / 6.0
        for j in range(m):
            y[j] = y[j] + (k1[j] + (k2[j] + k3[j]) * 2.0 + k4[j]) * sixth
            out[i, j] = y[j]
        t = t_next
    return out


@njit
def folded_rhs(t, phi, dphi, beta, dbeta, roll, unit, slope, inverse_table_step):
    """The counter-rotating pair folded into its first unit (beta_2 = -beta_1,
    the twin's roll torque added a second time): the seed paper's eq. 31,
    as Simulation::run integrates the pair."""
    inverse_inertia, weight, gm_wave, r, gm, b1, b2, b3 = roll
    h0, inverse_j, c, c2, k, hc, has_stops, beta_max, k_stop, c_stop = unit
    n = int(t * inverse_table_step + 0.5)
    moment = weight * gm_wave * r * slope[n]
    cb = math.cos(beta)
    pendulum = 0.0 if hc == 0.0 else hc * math.sin(beta)
    torque = -dbeta * (c + c2 * abs(dbeta)) - k * beta
    if has_stops != 0.0:
        excess = abs(beta) - beta_max
        if excess > 0.0:
            sign = math.copysign(1.0, beta)
            torque += -sign * max(k_stop * excess + c_stop * dbeta * sign, 0.0)
    ddbeta = (h0 * dphi * cb - pendulum + torque) * inverse_j
    roll_torque = -h0 * dbeta * cb
    moment += roll_torque
    moment += roll_torque
    ddphi = (moment - dphi * (b1 + b2 * abs(dphi) + b3 * dphi * dphi) - weight * (gm * phi)) * inverse_inertia
    return dphi, ddphi, dbeta, ddbeta


@njit
def simulate_folded(h, n, roll, unit, slope, inverse_table_step):
    """RK4 of the folded pair from rest, the four states stored every step."""
    out = np.empty((n + 1, 4))
    out[0, :] = 0.0
    y0 = y1 = y2 = y3 = 0.0
    t = 0.0
    p = (roll, unit, slope, inverse_table_step)
    for i in range(1, n + 1):
        t_next = i * h
        s = t_next - t
        q = 0.5 * s
        a0, a1, a2, a3 = folded_rhs(t, y0, y1, y2, y3, *p)
        b0, b1, b2, b3 = folded_rhs(t + q, y0 + a0 * q, y1 + a1 * q, y2 + a2 * q, y3 + a3 * q, *p)
        c0, c1, c2, c3 = folded_rhs(t + q, y0 + b0 * q, y1 + b1 * q, y2 + b2 * q, y3 + b3 * q, *p)
        d0, d1, d2, d3 = folded_rhs(t + s, y0 + c0 * s, y1 + c1 * s, y2 + c2 * s, y3 + c3 * s, *p)
        sixth = s / 6.0
        y0 = y0 + (a0 + (b0 + c0) * 2.0 + d0) * sixth
        y1 = y1 + (a1 + (b1 + c1) * 2.0 + d1) * sixth
        y2 = y2 + (a2 + (b2 + c2) * 2.0 + d2) * sixth
        y3 = y3 + (a3 + (b3 + c3) * 2.0 + d3) * sixth
        out[i, 0] = y0
        out[i, 1] = y1
        out[i, 2] = y2
        out[i, 3] = y3
        t = t_next
    return out


def simulation_inputs(reference):
    """The roll model and units as the numba functions take them."""
    model = reference["roll_model"]
    roll = np.array(
        [
            1.0 / model["total_inertia"],
            model["weight"],
            model["metacentric_height"],
            model["wave_slope_coefficient"],
            model["restoring_gm"],
            model["linear_damping"],
            model["quadratic_damping"],
            model["cubic_damping"],
        ]
    )
    rows = []
    for unit in reference["units"]:
        j = unit["gimbal_inertia"]
        stops = unit["end_stops"]
        if stops is None:
            stop_row = [0.0, 0.0, 0.0, 0.0]
        else:
            w = stops["natural_frequency"]
            # gyrostab-gyro's StopLaw: k = J w^2, c = 2 zeta J w, in its order.
            stop_row = [1.0, stops["max_angle"], j * w * w, 2.0 * stops["damping_ratio"] * j * w]
        rows.append(
            [
                unit["angular_momentum"],
                1.0 / j,
                unit["damping"],
                unit["quadratic_damping"],
                unit["spring"],
                unit["pendulum_moment"],
                *stop_row,
            ]
        )
    units = np.array(rows)
    slope = np.array(reference["slope_samples"])
    return roll, units, slope, 1.0 / reference["table_step"]


# --- 3. Timing ---------------------------------------------------------------


def timed(call, repeats):
    """The first call (numba compiles on it) and the median of `repeats`
    calls after it, in seconds."""
    start = time.perf_counter()
    value = call()
    first = time.perf_counter() - start
    seconds = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        seconds.append(time.perf_counter() - start)
    return value, {
        "first_call_seconds": first,
        "repeats": repeats,
        "median_seconds": statistics.median(seconds),
        "min_seconds": min(seconds),
        "max_seconds": max(seconds),
    }


def machine():
    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo") as info:
            for line in info:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {
        "cpu": cpu,
        "logical_cpus": os.cpu_count(),
        "system": f"{platform.system()} {platform.machine()}",
        "python": platform.python_version(),
        "numba": version("numba"),
        "llvmlite": version("llvmlite"),
        "numpy": version("numpy"),
        "scipy": version("scipy"),
    }


def criterion_median(directory, group, function):
    """criterion's median (s) of one case from `directory` and the estimate's
    age (s), or (None, None)."""
    path = Path(directory) / group / function / "new" / "estimates.json"
    try:
        with open(path) as file:
            median = json.load(file)["median"]["point_estimate"] * 1e-9
        return median, time.time() - path.stat().st_mtime
    except (OSError, KeyError, ValueError):
        return None, None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("reference", help="the JSON written by the numba_reference binary")
    parser.add_argument("--repeats", type=int, default=200, help="timed calls per numba case (default 200)")
    parser.add_argument("--criterion", help="criterion's output directory of the same sitting (target/criterion)")
    parser.add_argument("--no-write", action="store_true", help="print only; leave results/numba_peers.json")
    args = parser.parse_args()
    if args.repeats < 1:
        parser.error(f"--repeats must be at least 1, got {args.repeats}")
    with open(args.reference) as file:
        reference = json.load(file)
    load_before = os.getloadavg()

    # 1. The paper's four states.
    paper = reference["paper_system"]
    constants = tuple(
        paper[key]
        for key in (
            "inertia", "c1", "c3", "k1", "k3", "k5", "h0",
            "gimbal_inertia", "precession_damping", "moment_amplitude", "moment_frequency",
        )
    )
    h, n = paper["step"], paper["steps"]
    ours = np.array(paper["final_state"])
    final, t_final = timed(lambda: paper_rk4_final(h, n, *constants), args.repeats)
    stored, t_stored = timed(lambda: paper_rk4_stored(h, n, *constants), args.repeats)
    frozen_rk4 = paper_rk4_constants_frozen(constants)
    frozen, t_frozen = timed(lambda: frozen_rk4(h, n), args.repeats)
    python_final, t_python = timed(lambda: paper_python_rk4(h, n, constants), 5)
    scipy_solution, t_scipy = timed(lambda: paper_scipy_rk45(paper["duration"], constants), 3)
    scale = np.abs(ours).max()
    paper_checks = {
        "gyrostab_rk4_final_state": ours.tolist(),
        "gyrostab_rk4_stored_final_state": paper["stored_final_state"],
        "numba_final_state": final.tolist(),
        "numba_stored_final_state": stored[-1].tolist(),
        "numba_constants_frozen_final_state": frozen.tolist(),
        "pure_python_final_state": python_final.tolist(),
        "scipy_rk45_final_state": scipy_solution.y[:, -1].tolist(),
        "scipy_rk45_steps": int(scipy_solution.t.size - 1),
        "scipy_rk45_rhs_evaluations": int(scipy_solution.nfev),
        "max_abs_difference_numba_vs_gyrostab": float(np.abs(final - ours).max()),
        "max_abs_difference_numba_stored_vs_gyrostab": float(np.abs(stored[-1] - ours).max()),
        "max_abs_difference_numba_frozen_vs_gyrostab": float(np.abs(frozen - ours).max()),
        "max_abs_difference_pure_python_vs_gyrostab": float(np.abs(python_final - ours).max()),
        "max_abs_difference_scipy_rk45_vs_gyrostab": float(np.abs(scipy_solution.y[:, -1] - ours).max()),
    }
    print("paper four-state RK4, 15,000 steps of 0.01 s, final state (phi, phi', beta, beta'):")
    print(f"  gyrostab Rk4         {ours.tolist()}")
    print(f"  numba                {final.tolist()}")
    print(f"  numba, stored        {stored[-1].tolist()}")
    print(f"  numba, constants frozen {frozen.tolist()}")
    print(f"  pure Python          {python_final.tolist()}")
    print(f"  SciPy RK45 (1e-8)    {scipy_solution.y[:, -1].tolist()}")
    print(
        "  max |numba - gyrostab| = {:.3e} (state scale {:.3e})".format(
            paper_checks["max_abs_difference_numba_vs_gyrostab"], scale
        )
    )
    paper_ok = max(
        paper_checks["max_abs_difference_numba_vs_gyrostab"],
        paper_checks["max_abs_difference_numba_stored_vs_gyrostab"],
        paper_checks["max_abs_difference_numba_frozen_vs_gyrostab"],
    ) <= 1e-9 * max(scale, 1.0)

    # 2. The simulation.
    sim = reference["simulation"]
    roll, units, slope, inverse_table_step = simulation_inputs(sim)
    steps = round(sim["duration"] / sim["step"])
    if abs(steps * sim["step"] - sim["duration"]) > 1e-9 or abs(sim["output_interval"] - sim["step"]) > 1e-15:
        sys.exit("the numba simulation assumes a whole number of steps and output at every step")
    ours_roll = np.array(sim["roll"])
    states, t_sim = timed(
        lambda: simulate(sim["step"], steps, roll, units, slope, inverse_table_step), args.repeats
    )
    folded, t_folded = timed(
        lambda: simulate_folded(sim["step"], steps, roll, units[0], slope, inverse_table_step), args.repeats
    )
    if ours_roll.size != states.shape[0]:
        sys.exit(f"gyrostab recorded {ours_roll.size} roll points, numba {states.shape[0]}")
    ours_beta = np.array(sim["precession"][0])
    sim_checks = {
        "points": int(ours_roll.size),
        "max_abs_roll_rad": float(np.abs(ours_roll).max()),
        "max_abs_roll_difference_rad": float(np.abs(states[:, 0] - ours_roll).max()),
        "max_abs_roll_difference_folded_rad": float(np.abs(folded[:, 0] - ours_roll).max()),
        "max_abs_precession_difference_rad": float(np.abs(states[:, 2] - ours_beta).max()),
        "twin_mirrors_first_unit": bool(np.array_equal(states[:, 4], -states[:, 2])),
        "max_abs_precession_rad": float(np.abs(states[:, 2]).max()),
        "end_stop_rad": sim["units"][0]["end_stops"]["max_angle"] if sim["units"][0]["end_stops"] else None,
    }
    print("150 s double-gyro simulation, RK4 0.01 s, states every 0.01 s:")
    print(f"  max |roll| {sim_checks['max_abs_roll_rad']:.6f} rad, max |beta| {sim_checks['max_abs_precession_rad']:.6f} rad")
    if sim_checks["max_abs_roll_rad"] > math.radians(20.0):
        # The linear stand-in's restoring and damping hold for small angles.
        print("  (the roll is outside the linear stand-in's validity, about 20 deg: this is a speed case, not a prediction)")
    sim_checks["roll_outside_linear_validity"] = bool(sim_checks["max_abs_roll_rad"] > math.radians(20.0))
    print(f"  max |roll numba (6 states) - roll gyrostab| = {sim_checks['max_abs_roll_difference_rad']:.3e} rad")
    print(f"  max |roll numba (folded)   - roll gyrostab| = {sim_checks['max_abs_roll_difference_folded_rad']:.3e} rad")
    sim_ok = max(sim_checks["max_abs_roll_difference_rad"], sim_checks["max_abs_roll_difference_folded_rad"]) < 1e-9

    timings = {
        "rk4_numba_final_state": t_final,
        "rk4_numba_every_step_stored": t_stored,
        "rk4_numba_constants_frozen_final_state": t_frozen,
        "rk4_pure_python_final_state": t_python,
        "rk45_scipy_solve_ivp_rtol1e-8_atol1e-10": t_scipy,
        "sim_numba_six_states_stored": t_sim,
        "sim_numba_folded_stored": t_folded,
    }
    print("timings (median after the first call; first call includes compilation):")
    for name, t in timings.items():
        print(f"  {name:45s} {t['median_seconds'] * 1e3:9.3f} ms   first call {t['first_call_seconds'] * 1e3:9.1f} ms")

    ratios = {}
    criterion = {}
    if args.criterion:
        for key, (group, function) in CRITERION_CASES.items():
            criterion[key], age = criterion_median(args.criterion, group, function)
            # A ratio is only meaningful against a run of the same sitting.
            if age is not None and age > 3600.0:
                print(f"  warning: criterion's {group}/{function} is {age / 60.0:.0f} min old, not of this sitting")
        pairs = {
            "rk4_final_state_vs_numba": ("rk4_final_state", "rk4_numba_final_state"),
            "rk4_final_state_vs_numba_constants_frozen": ("rk4_final_state", "rk4_numba_constants_frozen_final_state"),
            "rk4_every_step_stored_vs_numba_stored": ("rk4_every_step_stored", "rk4_numba_every_step_stored"),
            "sim_build_and_run_vs_numba_six_states": ("sim_build_and_run", "sim_numba_six_states_stored"),
            "sim_build_and_run_vs_numba_folded": ("sim_build_and_run", "sim_numba_folded_stored"),
        }
        print("ratios ours / numba (criterion medians of this sitting):")
        for name, (ours_key, numba_key) in pairs.items():
            if criterion[ours_key] is None:
                print(f"  {name}: no criterion estimate found in {args.criterion}")
                continue
            ratios[name] = criterion[ours_key] / timings[numba_key]["median_seconds"]
            print(
                f"  {name:45s} {criterion[ours_key] * 1e3:8.3f} ms / "
                f"{timings[numba_key]['median_seconds'] * 1e3:8.3f} ms = {ratios[name]:.3f}"
            )

    load_after = os.getloadavg()
    document = {
        "machine": machine(),
        "load_average_before": list(load_before),
        "load_average_after": list(load_after),
        "paper_system": {"checks": paper_checks, "agrees": bool(paper_ok)},
        "simulation": {"checks": sim_checks, "agrees": bool(sim_ok)},
        "timings": timings,
        "criterion_median_seconds": criterion,
        "ratios_ours_over_numba": ratios,
    }
    if not args.no_write:
        RESULTS.parent.mkdir(exist_ok=True)
        partial = RESULTS.with_suffix(".json.partial")
        with open(partial, "w") as file:
            json.dump(document, file, indent=1)
            file.write("\n")
        os.replace(partial, RESULTS)
        print(f"wrote {RESULTS.relative_to(HERE.parent.parent)}")
    if not (paper_ok and sim_ok):
        sys.exit("numba's results do not agree with gyrostab's (see above)")


if __name__ == "__main__":
    main()
