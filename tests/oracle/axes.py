"""Independent checks of bangbang's many-axes answers.

Reads JSON lines, one case each: {order (2 or 3), requested, synchronization (the one
used), duration (or null), t_final, axes: [{x0, v0, x_target, v_target, v_max, v_min,
a_max, a_min, j_max (each null when absent), v_cap, a_cap, t_min, blocked, arcs:
[{control, t_start, t_end, start: [x, v, a], end: [x, v, a]}]}]}, and checks each:

1. The arcs, integrated again at 40 digits from the axis's start with only each arc's
   control (the acceleration in second order, the jerk in third) and duration: each
   arc's reported start and end states, the target reached at the end (x, v and, in
   third order, a = 0), contiguous times, every axis ending at t_final (time and phase),
   and the limits along every arc (the velocity's turning points inside the arcs
   included).
2. Phase: every axis's displacement is its component of the move's direction times one
   common distance, at every arc's end.
3. Ruckig on the same inputs (absent limits given as v_cap / a_cap, 100 times what
   bangbang's profiles reach): with Synchronization.Time, the duration (with
   minimum_duration when a duration is asked); with None, each axis's own least time;
   with Phase, a one-axis Ruckig along the straight line with each limit the tightest of
   the axes' limits scaled to it. Each must agree to 1e-9 relative. Ruckig's own
   multi-axis Phase is also run and its path sampled: where it is not straight (it fell
   back to time synchronization) the case is counted.

States are held to 1e-12 of their scale plus what the arcs' absolute times allow: 16
rounding units of t_end times the state's rate of change (a short arc late in a long
synchronized move has its duration only to a rounding unit of t_end).

Prints one JSON object of counts and worst errors; exits 1 on any disagreement.
"""

import json
import math
import sys

import mpmath
from mpmath import mpf
from ruckig import InputParameter, Result, Ruckig, RuckigError, Synchronization, Trajectory

mpmath.mp.dps = 40
TOL = 1e-12
RUCKIG_TOL = 1e-9
SYNC = {"time": Synchronization.Time, "phase": Synchronization.Phase, "none": Synchronization.No}


def limits(axis):
    v_max = axis["v_max"] if axis["v_max"] is not None else axis["v_cap"]
    v_min = axis["v_min"] if axis["v_min"] is not None else -v_max
    a_max = axis["a_max"] if axis["a_max"] is not None else axis["a_cap"]
    a_min = axis["a_min"] if axis["a_min"] is not None else -a_max
    j_max = axis["j_max"] if axis["j_max"] is not None else math.inf
    return v_max, v_min, a_max, a_min, j_max


def integrate(case, axis, worst, failures):
    """Integrates the arcs; returns the states at every arc's end."""
    order = case["order"]
    x, v, a = mpf(axis["x0"]), mpf(axis["v0"]), mpf(0)
    arcs = axis["arcs"]
    t_end = arcs[-1]["t_end"] if arcs else 0.0
    peak_v = max([abs(v)] + [abs(mpf(arc["end"][1])) for arc in arcs] + [abs(mpf(axis["v_target"]))])
    peak_a = max([mpf(0)] + [abs(mpf(arc["end"][2])) + abs(mpf(arc["start"][2])) for arc in arcs])
    x_scale = max(abs(mpf(axis["x0"])), abs(mpf(axis["x_target"])), peak_v * t_end, mpf(1e-300))
    v_scale = max(peak_v, mpf(1e-300))
    a_scale = max(peak_a, mpf(1e-300))
    v_max, v_min, a_max, a_min, _ = (mpf(value) if value is not None else None for value in limits(axis))
    ends, t = [], mpf(0)

    # The arcs carry absolute times: a short arc late in a long move has its duration to
    # a rounding unit of t_end, so each state may be off by that times its rate of change.
    rounding = 16 * 2.0 ** -52 * mpf(t_end)
    j_scale = max([mpf(0)] + [abs(mpf(arc["control"])) for arc in arcs]) if order == 3 else a_scale
    rates = {"x": v_scale, "v": a_scale, "a": j_scale}

    def check(what, got, want, scale):
        error = max(abs(mpf(got) - want) - rounding * rates[what[-1]], 0) / scale
        worst[what] = max(worst.get(what, 0.0), float(error))
        if error > TOL:
            failures.append({"what": what, "got": float(got), "want": float(want), "error": float(error),
                             "order": order, "sync": case["synchronization"],
                             "axis": {k: value for k, value in axis.items() if k != "arcs"}, "arcs": arcs})

    def within(what, value, lo, hi, scale):
        over = max(value - hi, lo - value, 0) / scale
        if over > TOL:
            failures.append({"what": what, "value": float(value), "limits": [float(lo), float(hi)]})

    for arc in arcs:
        if arc["t_start"] != float(t) and abs(mpf(arc["t_start"]) - t) > TOL * max(t_end, 1e-300):
            failures.append({"what": "contiguous", "arc": arc})
        duration = mpf(arc["t_end"]) - mpf(arc["t_start"])
        if order == 2:
            a, j = mpf(arc["control"]), mpf(0)
        else:
            j = mpf(arc["control"])
        for got, want, scale, what in zip(arc["start"], (x, v, a), (x_scale, v_scale, a_scale), "xva"):
            check("start " + what, got, want, scale)
        within("a", a, a_min, a_max, a_scale)
        if j != 0 and 0 < -a / j < duration:
            tau = -a / j
            within("v", v + a * tau + j * tau ** 2 / 2, v_min, v_max, v_scale)
        x = x + duration * (v + duration * (a / 2 + j * duration / 6))
        v = v + duration * (a + j * duration / 2)
        a = a + j * duration
        t = mpf(arc["t_end"])
        within("v", v, v_min, v_max, v_scale)
        within("a", a, a_min, a_max, a_scale)
        for got, want, scale, what in zip(arc["end"], (x, v, a), (x_scale, v_scale, a_scale), "xva"):
            check("end " + what, got, want, scale)
        ends.append(x)
    check("target x", x, mpf(axis["x_target"]), x_scale)
    check("target v", v, mpf(axis["v_target"]), v_scale)
    if order == 3:
        check("target a", a, mpf(0), a_scale)
    return ends, t_end


def ruckig(axes, order, sync, min_duration=None, velocities=True):
    n = len(axes)
    inp = InputParameter(n)
    inp.current_position = [a["x0"] for a in axes]
    inp.current_velocity = [a["v0"] for a in axes]
    inp.current_acceleration = [0.0] * n
    inp.target_position = [a["x_target"] for a in axes]
    inp.target_velocity = [a["v_target"] for a in axes]
    inp.target_acceleration = [0.0] * n
    lims = [limits(a) for a in axes]
    inp.max_velocity = [l[0] for l in lims]
    inp.min_velocity = [l[1] for l in lims]
    inp.max_acceleration = [l[2] for l in lims]
    inp.min_acceleration = [l[3] for l in lims]
    inp.max_jerk = [l[4] if order == 3 else math.inf for l in lims]
    inp.synchronization = SYNC[sync]
    if min_duration is not None:
        inp.minimum_duration = min_duration
    trajectory = Trajectory(n)
    try:
        result = Ruckig(n).calculate(inp, trajectory)
    except (RuckigError, ValueError) as error:
        # Ruckig raises on a failed step, and its binding on a result code its enum lacks
        # (-101, a duration past its cap).
        result = f"error: {str(error).strip().splitlines()[0]}"
    return result, trajectory


def line_axis(axes):
    """The one-axis problem along the straight line, limits scaled to it."""
    moves = [a["x_target"] - a["x0"] for a in axes]
    reference = next((v for v in (moves, [a["v0"] for a in axes], [a["v_target"] for a in axes]) if any(v)), None)
    norm = math.sqrt(sum(c * c for c in reference))
    direction = [c / norm for c in reference]
    dot = lambda vector: sum(c * d for c, d in zip(vector, direction))
    line = {"x0": 0.0, "x_target": dot(moves), "v0": dot([a["v0"] for a in axes]),
            "v_target": dot([a["v_target"] for a in axes]), "v_cap": 0, "a_cap": 0}
    v_hi = a_hi = j = math.inf
    v_lo = a_lo = -math.inf
    for axis, d in zip(axes, direction):
        if d == 0:
            continue
        v_max, v_min, a_max, a_min, j_max = limits(axis)
        lo_v, hi_v = sorted((v_max / d, v_min / d))
        lo_a, hi_a = sorted((a_max / d, a_min / d))
        v_hi, v_lo, a_hi, a_lo = min(v_hi, hi_v), max(v_lo, lo_v), min(a_hi, hi_a), max(a_lo, lo_a)
        j = min(j, j_max / abs(d))
    line.update({"v_max": v_hi, "v_min": v_lo, "a_max": a_hi, "a_min": a_lo, "j_max": j})
    line["v0"] = min(max(line["v0"], v_lo), v_hi)
    line["v_target"] = min(max(line["v_target"], v_lo), v_hi)
    return line, direction


def proportional(axes, ends_of, direction, failures):
    """Each axis's displacement at every arc end is its direction component times one s."""
    ref = max(range(len(axes)), key=lambda k: abs(direction[k]))
    scale = max(abs(mpf(a["x_target"]) - mpf(a["x0"])) for a in axes) or mpf(1)
    for i, x_ref in enumerate(ends_of[ref]):
        s = (x_ref - mpf(axes[ref]["x0"])) / mpf(direction[ref])
        for k, axis in enumerate(axes):
            off = abs(ends_of[k][i] - mpf(axis["x0"]) - mpf(direction[k]) * s) / scale
            if off > 1e-11:
                failures.append({"what": "phase proportional", "axis": k, "arc": i, "off": float(off)})


def curved(trajectory, axes, direction):
    """Whether Ruckig's multi-axis path leaves the straight line."""
    scale = max(abs(a["x_target"] - a["x0"]) for a in axes) or 1.0
    for i in range(1, 20):
        position, _, _ = trajectory.at_time(trajectory.duration * i / 20)
        offsets = [p - a["x0"] for p, a in zip(position, axes)]
        s = sum(o * d for o, d in zip(offsets, direction))
        if max(abs(o - s * d) for o, d in zip(offsets, direction)) > 1e-6 * scale:
            return True
    return False


def compare(name, ours, theirs, stats, failures, case):
    error = abs(ours - theirs) / max(abs(theirs), 1e-300)
    stats["worst"][name] = max(stats["worst"].get(name, 0.0), error)
    if error <= RUCKIG_TOL:
        stats["agree"][name] = stats["agree"].get(name, 0) + 1
    else:
        stats["disagree"] += 1
        failures.append({"what": "ruckig " + name, "ours": ours, "ruckig": theirs, "case": case})


def check_ruckig(case, stats, failures):
    if case.get("ruckig_issue"):
        # A case Ruckig is reported to fail on: bangbang's answer is held to the checks
        # above; Ruckig's result is recorded.
        result, trajectory = ruckig(case["axes"], case["order"], case["synchronization"], case["duration"])
        working = result == Result.Working
        stats["issues"].append({"issue": case["ruckig_issue"], "sync": case["synchronization"],
                                "ruckig": str(result), "ruckig_duration": trajectory.duration if working else None,
                                "bangbang": case["t_final"]})
        if working:
            compare("issues", case["t_final"], trajectory.duration, stats, failures, case)
        return
    order, axes, used = case["order"], case["axes"], case["synchronization"]
    key = str(order)
    duration = case["duration"]
    if used == "none":
        result, trajectory = ruckig(axes, order, "time")
        if result != Result.Working:
            stats["failed"].append({"result": str(result), "case": case})
            return
        for axis, theirs in zip(axes, trajectory.independent_min_durations):
            compare("none" + key, axis["t_min"], theirs, stats, failures, case)
        return
    if used == "phase":
        line, direction = line_axis(axes)
        result, trajectory = ruckig([line], order, "time", duration)
        if result == Result.Working:
            compare(("duration" if duration else "phase") + key, case["t_final"], trajectory.duration, stats, failures, case)
        else:
            stats["failed"].append({"result": str(result), "case": case})
        result, trajectory = ruckig(axes, order, "phase", duration)
        if result == Result.Working and order == 3 and case["requested"] == "phase":
            stats["ruckig_phase"]["cases"] += 1
            stats["ruckig_phase"]["curved"] += curved(trajectory, axes, direction)
        return
    result, trajectory = ruckig(axes, order, "time", duration)
    if result != Result.Working:
        stats["failed"].append({"result": str(result), "case": case})
        return
    compare(("duration" if duration else "time") + key, case["t_final"], trajectory.duration, stats, failures, case)
    if not duration and case["t_final"] > max(axis["t_min"] for axis in axes):
        stats["past_a_blocked_span"] += 1


def main():
    worst, failures = {}, []
    stats = {"agree": {}, "disagree": 0, "worst": {}, "failed": [], "ruckig_phase": {"cases": 0, "curved": 0},
             "past_a_blocked_span": 0, "issues": []}
    cases = 0
    for line in sys.stdin:
        if not line.strip():
            continue
        case = json.loads(line)
        cases += 1
        ends_of = []
        for axis in case["axes"]:
            ends, t_end = integrate(case, axis, worst, failures)
            ends_of.append(ends)
            if case["synchronization"] != "none" and axis["arcs"] and t_end != case["t_final"]:
                failures.append({"what": "ends at t_final", "t_end": t_end, "t_final": case["t_final"]})
        if case["synchronization"] == "phase" and any(ends_of):
            proportional(case["axes"], ends_of, line_axis(case["axes"])[1], failures)
        check_ruckig(case, stats, failures)
    failed = stats.pop("failed")
    stats["failed"] = len(failed)
    report = {"cases": cases, "worst": worst, "ruckig": stats, "ruckig_failed": failed[:5], "failures": failures[:10],
              "failure_count": len(failures)}
    print(json.dumps(report, indent=1, default=str))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
