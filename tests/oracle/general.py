"""Independent checks of bangbang's general double-integrator answers.

Reads JSON lines {"problem": {...}, "t_final": T, "arcs": [...]} on stdin and checks each answer
two ways, neither of which uses bangbang's formulas:

1. mpmath at 60 digits: every schedule shape a time-optimal answer can take (two full-effort
   arcs of either sign order, or push/brake to a velocity limit, coast, and the other control,
   after braking into the limits when the start is outside them) is solved for its durations
   from the two end conditions (velocity and position), the admissible ones (durations >= 0,
   limits held) are kept, and the shortest is the minimum time. bangbang's t_final must agree
   to 1e-12 relative.
2. Ruckig (second order: max_jerk = inf), where it answers: agreement to 1e-8 relative is
   counted and reported (Ruckig itself is accurate to about 1e-8).

Prints one JSON object: counts, the worst relative errors, and the failing cases (at most 20).
Exits 1 when any answer disagrees with the mpmath minimum.
"""

import json
import math
import sys

import mpmath
from mpmath import mpf

from ruckig_move import ruckig_duration

mpmath.mp.dps = 60


def bang_bang(x0, v0, xt, vt, u1, u2):
    """Durations (t1, t2) >= 0 of u1 then u2 from (x0, v0) to (xt, vt), all solutions."""
    # v: v0 + u1 t1 + u2 t2 = vt  ->  t2 = (vt - v0 - u1 t1) / u2
    # x: x0 + v0 t1 + u1 t1^2/2 + (v0 + u1 t1) t2 + u2 t2^2 / 2 = xt
    # In velocities: with p = v0 + u1 t1 (the switch velocity),
    #   (p^2 - v0^2)/(2 u1) + (vt^2 - p^2)/(2 u2) = xt - x0, a quadratic in p.
    coefficient = 1 / (2 * u1) - 1 / (2 * u2)
    rhs = xt - x0 + v0 ** 2 / (2 * u1) - vt ** 2 / (2 * u2)
    out = []
    if coefficient == 0:
        return out
    square = rhs / coefficient
    if square < 0:
        return out
    for p in (mpmath.sqrt(square), -mpmath.sqrt(square)):
        t1 = (p - v0) / u1
        t2 = (vt - p) / u2
        if t1 >= 0 and t2 >= 0:
            out.append((t1, t2, p))
    return out


def minimum_time(x0, v0, xt, vt, a, b, limits):
    """The shortest admissible schedule, by enumeration; None if none is found."""
    prefix = mpf(0)
    if limits is not None:
        v_min, v_max = limits
        if v0 > v_max:
            t = (v0 - v_max) / b
            x0 = x0 + (v0 ** 2 - v_max ** 2) / (2 * b)
            v0, prefix = v_max, t
        elif v0 < v_min:
            t = (v_min - v0) / a
            x0 = x0 + (v_min ** 2 - v0 ** 2) / (2 * a)
            v0, prefix = v_min, t
    if x0 == xt and v0 == vt:
        return prefix
    best = None
    for u1, u2 in ((a, -b), (-b, a)):
        for t1, t2, peak in bang_bang(x0, v0, xt, vt, u1, u2):
            if limits is not None and not (limits[0] <= peak <= limits[1]):
                continue
            total = t1 + t2
            best = total if best is None else min(best, total)
    if limits is not None:
        for limit, u1, u2 in ((limits[1], a, -b), (limits[0], -b, a)):
            t1 = (limit - v0) / u1
            t3 = (vt - limit) / u2
            if t1 < 0 or t3 < 0:
                continue
            distance = (limit ** 2 - v0 ** 2) / (2 * u1) + (vt ** 2 - limit ** 2) / (2 * u2)
            coast = (xt - x0 - distance) / limit
            if coast < 0:
                continue
            total = t1 + coast + t3
            best = total if best is None else min(best, total)
    return None if best is None else prefix + best


def near_curve(p):
    """Whether the start is within 1e-9 (relative) of the switching curve through the
    target, for a moving target (where the time to go is discontinuous)."""
    x0, v0, xt, vt = (mpf(p[k]) for k in ("x0", "v0", "x_target", "v_target"))
    a, b = mpf(p["u_max"]), -mpf(p["u_min"])
    if vt == 0:
        return False
    gamma = xt - (v0 ** 2 - vt ** 2) / (2 * b) if v0 >= vt else xt + (v0 ** 2 - vt ** 2) / (2 * a)
    scale = max(abs(x0), abs(xt), v0 ** 2 / min(a, b), vt ** 2 / min(a, b))
    return abs(x0 - gamma) <= mpf("1e-9") * scale


INPUTS = ("x0", "v0", "u_max", "u_min", "x_target", "v_target", "v_max", "v_min")


def inputs(p):
    return {name: p.get(name) for name in INPUTS}


def ruckig_time(p):
    limited = p.get("v_max") is not None
    return ruckig_duration(
        (p["x0"], p["v0"], 0.0), (p["x_target"], p["v_target"]), math.inf,
        p["u_max"], p["v_max"] if limited else 1e30,
        min_acceleration=p["u_min"], min_velocity=p["v_min"] if limited else None,
    )


def main():
    cases = failures = 0
    worst_case = None
    worst = 0.0
    ruckig = {"agree": 0, "differ": 0, "refused": 0, "missing": 0}
    ruckig_worst = 0.0
    bad = []
    differ = []
    refused = []
    reasons = {}
    for line in sys.stdin:
        if not line.strip():
            continue
        case = json.loads(line)
        p = case["problem"]
        limits = None
        if p.get("v_max") is not None:
            limits = (mpf(p["v_min"]), mpf(p["v_max"]))
        expected = minimum_time(
            mpf(p["x0"]), mpf(p["v0"]), mpf(p["x_target"]), mpf(p["v_target"]),
            mpf(p["u_max"]), -mpf(p["u_min"]), limits,
        )
        cases += 1
        got = mpf(case["t_final"])
        if expected is None:
            failures += 1
            bad.append({"problem": p, "t_final": case["t_final"], "oracle": None})
            continue
        scale = max(abs(expected), mpf("1e-300"))
        error = float(abs(got - expected) / scale)
        if error > worst:
            worst, worst_case = error, {"problem": inputs(p), "t_final": case["t_final"],
                                        "oracle": mpmath.nstr(expected, 25),
                                        "profile": p.get("profile")}
        if error > 1e-12:
            failures += 1
            if len(bad) < 20:
                bad.append({"problem": inputs(p), "t_final": case["t_final"],
                            "oracle": mpmath.nstr(expected, 20), "relative_error": error})
        other = ruckig_time(p)
        if other == "missing":
            ruckig["missing"] += 1
        elif other is None:
            ruckig["refused"] += 1
            if len(refused) < 10:
                refused.append({"problem": inputs(p), "bangbang": case["t_final"]})
        else:
            relative = float(abs(mpf(other) - expected) / scale)
            ruckig_worst = max(ruckig_worst, relative)
            if relative <= 1e-8 or abs(mpf(other) - expected) <= 1e-12:
                ruckig["agree"] += 1
            else:
                ruckig["differ"] += 1
                reason = "other"
                if near_curve(p):
                    reason = ("start within 1e-9 of the curve through a moving target, where "
                              "the time to go jumps: ruckig takes the short side")
                elif expected == 0:
                    reason = "start equals target: ruckig moves anyway"
                elif relative <= 1e-6:
                    reason = "within 1e-6 (ruckig's own tolerance)"
                reasons[reason] = reasons.get(reason, 0) + 1
                if len(differ) < 10:
                    differ.append({"problem": inputs(p), "bangbang": case["t_final"],
                                   "ruckig": other, "oracle": mpmath.nstr(expected, 20),
                                   "reason": reason})
    print(json.dumps({
        "cases": cases, "failures": failures, "worst_relative_error": worst, "worst_case": worst_case,
        "ruckig": ruckig, "ruckig_worst_relative_error": ruckig_worst,
        "failing": bad, "ruckig_differ_reasons": reasons, "ruckig_differs": differ, "ruckig_refused": refused,
    }, indent=1))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
