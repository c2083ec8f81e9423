"""bangbang's many-axes solve beside Ruckig's, on the same random inputs, in one run.

Draws N (default 100000) six-axis third-order rest-to-rest problems (x0 and x_target in
[-10, 10], v_max in [0.5, 5], a_max in [0.5, 10], j_max in [1, 100], per axis), writes
them to a file, times bangbang on them with `cargo bench --bench axes_timing`, then
Ruckig (PyPI `ruckig`, its C++ through the Python binding) on the same problems:

* the mean: one pass over all inputs, each `calculate` timed with perf_counter_ns, less
  the binding's per-call cost, measured as the mean of a trivial bound call
  (`trajectory.duration`, a property read through the binding) timed the same way;
* each input's least of 5 calls, less that cost: the median, the 99th percentile and the
  worst.

The sums of the two sets of durations are printed side by side (the oracle tests compare
them case by case). Prints both timings and the ratios as JSON.

    python3 bench/axes_vs_ruckig.py [N] [time|phase]
"""

import json
import os
import random
import subprocess
import sys
import tempfile
import time

from ruckig import InputParameter, Result, Ruckig, Synchronization, Trajectory

DOFS = 6


def draw(rng):
    return [
        (rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(0.5, 5), rng.uniform(0.5, 10), rng.uniform(1, 100))
        for _ in range(DOFS)
    ]


def ruckig_input(axes, sync):
    inp = InputParameter(DOFS)
    inp.current_position = [a[0] for a in axes]
    inp.current_velocity = [0.0] * DOFS
    inp.current_acceleration = [0.0] * DOFS
    inp.target_position = [a[1] for a in axes]
    inp.target_velocity = [0.0] * DOFS
    inp.target_acceleration = [0.0] * DOFS
    inp.max_velocity = [a[2] for a in axes]
    inp.max_acceleration = [a[3] for a in axes]
    inp.max_jerk = [a[4] for a in axes]
    inp.synchronization = Synchronization.Phase if sync == "phase" else Synchronization.Time
    return inp


def time_ruckig(problems, sync):
    otg = Ruckig(DOFS)
    trajectory = Trajectory(DOFS)
    inputs = [ruckig_input(axes, sync) for axes in problems]
    clock = time.perf_counter_ns
    # The binding's cost of one call and its timing, from a trivial bound call.
    trivial = []
    for _ in range(len(inputs)):
        start = clock()
        trajectory.duration
        trivial.append(clock() - start)
    overhead = sum(trivial) / len(trivial)
    total, durations, failed = 0, [], 0
    for inp in inputs:
        start = clock()
        result = otg.calculate(inp, trajectory)
        total += clock() - start
        if result != Result.Working:
            failed += 1
        durations.append(trajectory.duration)
    each = []
    for inp in inputs:
        best = min(_timed(otg, inp, trajectory, clock) for _ in range(5))
        each.append(best - overhead)
    each.sort()
    return {
        "mean_ns": total / len(inputs) - overhead,
        "median_ns": each[len(each) // 2],
        "p99_ns": each[len(each) * 99 // 100 - 1],
        "worst_ns": each[-1],
        "binding_overhead_ns": overhead,
        "failed": failed,
    }, durations


def _timed(otg, inp, trajectory, clock):
    start = clock()
    otg.calculate(inp, trajectory)
    return clock() - start


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    sync = sys.argv[2] if len(sys.argv) > 2 else "time"
    rng = random.Random(28)
    problems = [draw(rng) for _ in range(n)]
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as file:
        for axes in problems:
            file.write(" ".join(repr(value) for axis in axes for value in axis) + "\n")
        path = file.name
    output = subprocess.run(
        ["cargo", "bench", "-q", "--bench", "axes_timing", "--", path, sync],
        cwd=root, check=True, capture_output=True, text=True,
    ).stdout
    os.unlink(path)
    ours = json.loads(output.strip().splitlines()[-1])
    theirs, durations = time_ruckig(problems, sync)
    report = {
        "inputs": n,
        "synchronization": sync,
        "bangbang": ours,
        "ruckig": theirs,
        "mean_ratio_bangbang_over_ruckig": ours["mean_ns"] / theirs["mean_ns"],
        "bangbang_worst_over_its_mean": ours["worst_ns"] / ours["mean_ns"],
        "ruckig_worst_over_its_mean": theirs["worst_ns"] / theirs["mean_ns"],
        "checksums": {"bangbang": ours["checksum"], "ruckig": sum(durations)},
    }
    print(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
