"""Independent answers to the exercises' parts, from a problem's parameters alone.

Reads JSON lines {"model": "double" | "jerk" | "oscillator" | "crane", "params": {...}} on
stdin (the parameters GET /exercise/problem gives a student) and computes every part of
that model without bangbang's formulas:

* double: each two-arc schedule (u_max then u_min, or u_min then u_max) is solved for its
  durations from the two end conditions at 60 digits (general.py's bang_bang); the
  shortest is the answer. Its first arc of positive duration gives first_control, the
  end of that arc t_switch and switch_point (integrated from the start), the arcs of
  positive duration less one the switches.
* jerk: Ruckig (third order) gives the profile's shape (which of its seven phases last,
  with which jerk, and which limit each zero-jerk phase rides); the durations are then
  solved again at 50 digits by findroot from the end conditions (rest at the target) and
  the limits those phases ride (see solve_square). t_final is their sum, switches the phases less one. From
  rest the answer is also compared with jerk.py's textbook S-curve candidates.
* oscillator: oscillator.py's schedules (a first arc, arcs of pi/omega, a last arc), for
  each sign and each count of switches from 0 to past the state's radius over 2 u/omega^2,
  at 40 digits, with the grazing ones its scan misses (see grazing); the shortest gives
  t_final, and its switches strictly inside (0, t_final).
* crane: omega = sqrt(g/L). The least T of the symmetric + - + - move (u(T/2 + s) =
  -u(T/2 - s)), whose position condition fixes the first switch for each T: the first
  zero of its sway over T, scanned from the plain move's time and refined by findroot,
  then polished at 50 digits with crane.py's four end conditions (the matrix
  exponential, every switch free). residual_sway: the plain move (+a for T/2, -a for
  T/2, T = 2 sqrt(|x|/a)) integrated by the matrix exponential, and its sway amplitude
  sqrt(q^2 + (w/omega)^2) at the end.

Prints one JSON object {"cases", "failures", "answers": [one object per case, in order,
null where the oracle failed], "failing": [...], "s_curve_worst": ...}; exits 1 when any
case has no answer.
"""

import itertools
import json
import multiprocessing
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))

import mpmath  # noqa: E402
from mpmath import mpf  # noqa: E402

import crane as crane_oracle  # noqa: E402
import general  # noqa: E402
import jerk as jerk_oracle  # noqa: E402
import oscillator as oscillator_oracle  # noqa: E402
from ruckig_move import ruckig_trajectory  # noqa: E402

G = mpf("9.80665")


def double(p):
    mpmath.mp.dps = 60
    x0, v0, a = mpf(p["x0"]), mpf(p["v0"]), mpf(p["u_max"])
    b = -mpf(p["u_min"]) if p.get("u_min") is not None else a
    xt, vt = mpf(p.get("x_target", 0)), mpf(p.get("v_target", 0))
    best = None
    for u1, u2 in ((a, -b), (-b, a)):
        for t1, t2, peak in general.bang_bang(x0, v0, xt, vt, u1, u2):
            if best is None or t1 + t2 < best[0]:
                best = (t1 + t2, t1, t2, u1, u2, peak)
    if best is None:
        return None
    total, t1, t2, u1, u2, peak = best
    arcs = [(u, t) for u, t in ((u1, t1), (u2, t2)) if t > 0]
    out = {"t_final": float(total), "switches": len(arcs) - 1}
    if arcs:
        out["first_control"] = "+" if arcs[0][0] > 0 else "-"
    if len(arcs) == 2:
        out["t_switch"] = float(t1)
        out["switch_point"] = {"x": float(x0 + v0 * t1 + u1 * t1**2 / 2), "v": float(peak)}
    return out


def ruckig_profile(p):
    trajectory = ruckig_trajectory(
        (p["x0"], p["v0"], p.get("a0", 0.0)), (p.get("x_target", 0.0), 0.0), p["j_max"],
        p.get("a_max", 1e30), p.get("v_max", 1e30),
    )
    if trajectory is None:
        return None
    profile = trajectory.profiles[0][0]
    if any(t > 0 for t in profile.brake.t):
        return None  # a start outside the limits: not a shape solved here
    return trajectory.duration, profile


def solve_square(residuals, start, tolerance):
    """The durations that zero every residual, by findroot from start. When the shape has
    more conditions than durations (a start on a border between shapes, as a limit reached
    for an instant or a start on the braking curve), each square subset of them is solved
    in turn and the root kept only where every condition holds; None if none does."""
    count = len(start)
    conditions = len(residuals(*start))
    if conditions < count:
        return None
    for subset in itertools.combinations(range(conditions), count):
        def square(*ts):
            values = residuals(*ts)
            return [values[i] for i in subset]

        try:
            root = mpmath.findroot(square, start, tol=mpf(10) ** -40, maxsteps=50)
        except (ValueError, ZeroDivisionError):
            continue
        ts = [root[i] for i in range(count)] if count > 1 else [root]
        if max(abs(value) for value in residuals(*ts)) <= tolerance:
            return ts
    return None


def jerk(p):
    mpmath.mp.dps = 50
    found = ruckig_profile(p)
    if found is None:
        return None
    duration, profile = found
    jmax = mpf(p["j_max"])
    amax = mpf(p["a_max"]) if p.get("a_max") is not None else None
    vmax = mpf(p["v_max"]) if p.get("v_max") is not None else None
    # The phases that last, merged where the jerk stays the same; each zero-jerk phase
    # rides the acceleration limit (|a| at a_max) or cruises (a = 0, |v| at v_max).
    phases = []
    for k in range(7):
        t, j = profile.t[k], profile.j[k]
        if t <= 1e-12 * max(duration, 1.0):
            continue
        sign = 0 if j == 0 else (1 if j > 0 else -1)
        if phases and phases[-1]["sign"] == sign:
            phases[-1]["t"] += t
            continue
        a, v = profile.a[k], profile.v[k]
        ride = None
        # A zero-jerk first phase rides a limit the start already holds: nothing to solve.
        if sign == 0 and phases:
            if amax is not None and abs(a) > 0.5 * float(amax):
                ride = ("a", 1 if a > 0 else -1)
            else:
                ride = ("v", 1 if v > 0 else -1)
        phases.append({"sign": sign, "t": t, "ride": ride})
    x0, v0, a0 = mpf(p["x0"]), mpf(p["v0"]), mpf(p.get("a0", 0))
    xt = mpf(p.get("x_target", 0))

    def residuals(*ts):
        x, v, a = x0, v0, a0
        out = []
        for phase, t in zip(phases, ts):
            if phase["ride"] is not None:
                kind, s = phase["ride"]
                if kind == "a":
                    out.append(a - s * amax)
                else:
                    out += [a, v - s * vmax]
            j = phase["sign"] * jmax
            x, v, a = x + v * t + a * t**2 / 2 + j * t**3 / 6, v + a * t + j * t**2 / 2, a + j * t
        return out + [x - xt, v, a]

    start = [mpf(phase["t"]) for phase in phases]
    ts = solve_square(residuals, start, mpf(10) ** -30 * (1 + abs(x0) + abs(xt)))
    if ts is None or any(t < 0 for t in ts):
        return None
    total = sum(ts)
    out = {"t_final": float(total), "switches": len(phases) - 1,
           "ruckig_relative": abs(duration - float(total)) / float(total)}
    if p["v0"] == 0 and p.get("a0", 0) == 0:
        curve = jerk_oracle.s_curve_time(abs(xt - x0), jmax, amax, vmax)
        out["s_curve_relative"] = float(abs(curve - total) / total)
    return out


def grazing(x0, v0, w, umax, s, n):
    """The schedules of oscillator.py's form whose condition g(t1) = 0 has a double root
    (the last circle grazes the origin: a start on the border between two counts of
    switches), which its scan for sign changes does not see, or sees in floats only (a
    root on a grid point, whose last angle of pi it then misses by the float's error):
    each local minimum of g on the grid near 0 refined by findroot on g' at 40 digits,
    kept when g is 0 there."""
    (a11, a12), (a21, a22) = oscillator_oracle.middle_map(s, n, w, umax)[0]
    b = oscillator_oracle.middle_map(s, n, w, umax)[1]
    c = s * (-1) ** n * umax / w**2

    def before_last(t1):
        x, v = oscillator_oracle.flow((x0, v0), s * umax, w, t1)
        return (a11 * x + a12 * v + b[0], a21 * x + a22 * v + b[1])

    def g(t1):
        x, v = before_last(t1)
        return (x - c) ** 2 + (v / w) ** 2 - c**2

    grid = 4000
    top = float(mpmath.pi / w)
    fg = oscillator_oracle._float_g(float(x0), float(v0), float(w), float(umax), s, n)
    ts = [top * i / grid for i in range(grid + 1)]
    gs = [fg(t) for t in ts]
    scale = float(c**2)
    found = []
    for i in range(1, grid):
        if not (gs[i] <= gs[i - 1] and gs[i] <= gs[i + 1] and abs(gs[i]) < 1e-3 * scale):
            continue
        try:
            t1 = mpmath.findroot(lambda t: mpmath.diff(g, t), (mpf(ts[i - 1]), mpf(ts[i + 1])),
                                 solver="illinois")
        except (ValueError, ZeroDivisionError):
            continue
        if not (0 <= t1 <= mpmath.pi / w) or abs(g(t1)) > mpf(10) ** -20 * scale:
            continue
        x, v = before_last(t1)
        angle = (mpmath.atan2(v / w, x - c) - mpmath.atan2(0, -c)) % (2 * mpmath.pi)
        if angle <= mpmath.pi + mpf(10) ** -20:
            found.append((t1 + (n - 1) * mpmath.pi / w + min(angle, mpmath.pi) / w, t1))
    return found


def oscillator(p):
    mpmath.mp.dps = 40
    x0, v0, w, umax = (mpf(p[k]) for k in ("x0", "v0", "omega", "u_max"))
    radius = umax / w**2
    reach = mpmath.sqrt(x0**2 + (v0 / w) ** 2)
    best = None
    # No switch: the start's circle about (s u/omega^2, 0) passes through the origin.
    for s in (1, -1):
        c = s * radius
        if abs((x0 - c) ** 2 + (v0 / w) ** 2 - c**2) <= mpf(10) ** -30 * (1 + reach**2):
            angle = (mpmath.atan2(v0 / w, x0 - c) - mpmath.atan2(0, -c)) % (2 * mpmath.pi)
            if angle <= mpmath.pi + mpf(10) ** -25 and (best is None or angle / w < best[0]):
                best = (angle / w, mpf(0), 0)
    for s in (1, -1):
        for n in range(1, int(reach / (2 * radius)) + 5):
            found = oscillator_oracle.schedules(x0, v0, w, umax, s, n)
            for total, t1 in found + grazing(x0, v0, w, umax, s, n):
                if best is None or total < best[0]:
                    best = (total, t1, n)
    if best is None:
        return None
    total, t1, n = best
    times = [t1 + k * mpmath.pi / w for k in range(n)]
    margin = total * mpf(10) ** -14
    inside = [t for t in times if margin < t < total - margin]
    return {"t_final": float(total), "switches": len(inside)}


def crane(p):
    mpmath.mp.dps = 50
    x, a = mpf(p["x_target"]), mpf(p["a_max"])
    w = mpmath.sqrt(G / mpf(p["length"])) if p.get("length") is not None else mpf(p["omega"])
    sign = 1 if x > 0 else -1
    distance = abs(x)
    plain_half = mpmath.sqrt(distance / a)

    def first_switch(h):
        # p(T) = a (h^2 - 2 d^2) for + on [0, h - d], - on [h - d, h] and the mirror.
        return h - mpmath.sqrt(max(h**2 - distance / a, mpf(0)) / 2)

    def sway(h):
        # With u odd about T/2 = h, the residual swing is the integral of u sin(w (t - h)).
        s1 = first_switch(h)
        pieces = ((1, -h, s1 - h), (-1, s1 - h, mpf(0)))
        return 2 * sum(u * (mpmath.cos(w * lo) - mpmath.cos(w * hi)) / w for u, lo, hi in pieces)

    if abs(sway(plain_half)) <= mpf(10) ** -30 * a / w**3:
        total = 2 * plain_half
    else:
        step = mpmath.pi / w / 400
        lo = plain_half
        while True:
            hi = lo + step
            if sway(lo) * sway(hi) <= 0:
                break
            lo = hi
            if lo > plain_half + 8 * mpmath.pi / w:
                return None
        h = mpmath.findroot(sway, (lo, hi), solver="anderson")
        s1 = first_switch(h)

        def equations(a1, a2, a3, t):
            end = crane_oracle.end_state([a1, a2, a3], t, a, w, sign)
            return [end[0] - x, end[1], end[2], end[3]]

        root = mpmath.findroot(equations, [s1, h, 2 * h - s1, 2 * h], tol=mpf(10) ** -40,
                               maxsteps=60)
        total = root[3]
        if abs(total - 2 * h) > mpf(10) ** -20 * total:
            return None
    plain = 2 * plain_half
    end = crane_oracle.end_state([plain_half], plain, a, w, sign)
    residual = mpmath.sqrt(end[2] ** 2 + (end[3] / w) ** 2)
    return {"t_final": float(total), "residual_sway": float(residual)}


MODELS = {"double": double, "jerk": jerk, "oscillator": oscillator, "crane": crane}


def answer(case):
    try:
        return MODELS[case["model"]](case["params"])
    except (ValueError, ZeroDivisionError) as error:  # findroot's failures
        return {"error": str(error)}


def main():
    cases = [json.loads(line) for line in sys.stdin if line.strip()]
    with multiprocessing.Pool() as pool:
        answers = pool.map(answer, cases, chunksize=1)
    failing = [{"case": case, "answer": got} for case, got in zip(cases, answers)
               if got is None or "error" in got]
    answers = [None if got is None or "error" in got else got for got in answers]
    worst = lambda key: max((got.get(key, 0.0) for got in answers if got), default=0.0)
    print(json.dumps({"cases": len(cases), "failures": len(failing),
                      "s_curve_worst": worst("s_curve_relative"),
                      "ruckig_worst": worst("ruckig_relative"),
                      "answers": answers, "failing": failing[:20]}))
    sys.exit(1 if failing else 0)


if __name__ == "__main__":
    main()
