"""Timing of the Python bindings (crates/gyrostab-py), beside their peers run
in the same sitting.

1. The BFO from Python on ZDT1 (30 variables) at 25,000 evaluations, the
   objective a Python function, against pymoo's NSGA-II (population 100,
   the same budget; bfo_peers.nsga2_run) and against the Rust problem
   driven from Python (gyrostab.TestProblem.zdt1). Each run's hypervolume
   (reference point [1.1, 1.1]) is checked equal, bit for bit, to the Rust
   problem's run with the same seed.
2. 1,000 simulations from Python in one call: gyrostab.run_many over 1,000
   built simulations (gyros on), and Simulation.monte_carlo over 1,000
   seeds (gyros off and on); the Rust side is the criterion bench
   benches/benches/python_batch.rs (same simulations), run just before.

Usage: python python_bindings.py [bfo|batch|all|run_many] [repeats]
(run_many: gyrostab.run_many alone, appended to the results' list
"run_many_interleaved", for a sitting that alternates it with the Rust
bench: see docs/benchmarks.md)
(needs gyrostab and, for the peer, pymoo; writes results/python_bindings.json)
"""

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

import gyrostab as gs

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
sys.path.insert(0, str(HERE))


def zdt1(x):
    """ZDT1 as gyrostab_bfo's Zdt computes it (the tail summed in order)."""
    n = len(x)
    tail = 0.0
    for v in x[1:]:
        tail += v
    f1 = x[0]
    g = 1.0 + 9.0 * tail / (n - 1)
    return [f1, g * (1.0 - math.sqrt(f1 / g))]


def timed(call, repeats):
    seconds, value = [], None
    for i in range(repeats):
        start = time.perf_counter()
        value = call(i)
        seconds.append(time.perf_counter() - start)
    return {"seconds": seconds, "median_seconds": statistics.median(seconds)}, value


def bfo(repeats):
    lower, upper = np.zeros(30), np.ones(30)
    python_hv, rust_hv = [], []

    def python_run(seed):
        result = gs.pareto_minimize(zdt1, lower, upper, seed=seed, max_evaluations=25_000)
        python_hv.append(gs.hypervolume(result.front, [1.1, 1.1]))

    def rust_run(seed):
        result = gs.pareto_minimize(gs.TestProblem.zdt1(30), seed=seed, max_evaluations=25_000)
        rust_hv.append(gs.hypervolume(result.front, [1.1, 1.1]))

    python_time, _ = timed(python_run, repeats)
    rust_time, _ = timed(rust_run, repeats)
    row = {
        "gyrostab_python_objective": python_time,
        "gyrostab_rust_problem_from_python": rust_time,
        "hypervolumes_python_objective": python_hv,
        "hypervolumes_rust_problem": rust_hv,
        "hypervolumes_equal_bit_for_bit": [a.hex() == b.hex() for a, b in zip(python_hv, rust_hv)],
    }
    try:
        from bfo_peers import nsga2_run
        from pymoo.indicators.hv import HV

        hv = HV(ref_point=np.array([1.1, 1.1]))
        pymoo_hv = []

        def pymoo_run(seed):
            pymoo_hv.append(float(hv(nsga2_run("zdt1", seed).F)))

        row["pymoo_nsga2"], _ = timed(pymoo_run, repeats)
        row["pymoo_version"] = version("pymoo")
        row["hypervolumes_pymoo"] = pymoo_hv
    except ImportError as missing:
        print(f"pymoo not timed: {missing}")
    return row


def batch_simulation():
    return gs.Simulation(
        vessel=gs.Vessel.preset("jh750_stand_in"),
        gyros=gs.DoubleGyro.preset("jh750_stand_in_pair"),
        sea=gs.Sea.irregular(gs.Spectrum.wmo_sea_state(3), seed=0, components=256, cutoff=8.0),
        duration=60.0,
    )


def run_many(repeats):
    """run_many alone, for a sitting that interleaves it with the Rust bench
    (the first call, which starts the thread pool, is not timed)."""
    simulations = [batch_simulation().with_seed(s) for s in range(1_000)]
    gs.run_many(simulations[:4])
    row, metrics = timed(lambda _: gs.run_many(simulations), repeats)
    row["runs"] = len(metrics)
    row["load_average"] = os.getloadavg()
    return row


def batch(repeats):
    base = batch_simulation()
    simulations = [base.with_seed(s) for s in range(1_000)]
    run_many, metrics = timed(lambda _: gs.run_many(simulations), repeats)
    monte_carlo, summary = timed(lambda _: base.monte_carlo(range(1_000)), repeats)
    return {
        "run_many_1000": run_many,
        "monte_carlo_1000_seeds": monte_carlo,
        "runs": len(metrics),
        "reduction_std_mean": summary.reduction_std.mean,
    }


def main():
    what = sys.argv[1] if len(sys.argv) > 1 else "all"
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / "python_bindings.json"
    results = json.loads(out.read_text()) if out.exists() else {}
    results["meta"] = {
        "python": platform.python_version(),
        "gyrostab": gs.__version__,
        "numpy": np.__version__,
        "machine": platform.processor() or platform.machine(),
        "repeats": repeats,
    }
    if what in ("bfo", "all"):
        results["bfo_zdt1_25000"] = bfo(repeats)
        print(json.dumps(results["bfo_zdt1_25000"], indent=1))
    if what in ("batch", "all"):
        results["batch"] = batch(repeats)
        print(json.dumps(results["batch"], indent=1))
    if what == "run_many":
        results.setdefault("run_many_interleaved", []).append(run_many(repeats))
        print(json.dumps(results["run_many_interleaved"][-1], indent=1))
    out.write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
