"""Independent check of bangbang's harmonic-oscillator answers at 40 digits (mpmath).

Reads JSON lines {"x0", "v0", "omega", "u_max", "t_final", "switch_times"} on stdin. For
each, and for each sign s of the first control and each count N of switches in a window
around the answer's (the window is the only thing taken from the answer), the schedule
"s for t1, then N - 1 arcs of pi/omega alternating, then a last arc" is integrated with
the textbook solution of x'' + omega^2 x = u; the first arc's duration t1 in
[0, pi/omega] is found by scanning and refining (findroot) the condition that the last
arc's circle passes through the origin, and the last arc's duration is the angle to the
origin, which must be within [0, pi]. The shortest such schedule must agree with
bangbang's t_final to 1e-12 relative and its switch times to 1e-12 * t_final.

Prints one JSON object (counts, worst errors, failures); exits 1 on any disagreement.
"""

import json
import multiprocessing
import sys

import mpmath
from mpmath import mpf

from tally import Tally

mpmath.mp.dps = 40


def flow(state, u, w, t):
    x, v = state
    c = u / w**2
    return (c + (x - c) * mpmath.cos(w * t) + v / w * mpmath.sin(w * t),
            -(x - c) * w * mpmath.sin(w * t) + v * mpmath.cos(w * t))


def middle_map(s, n, w, umax):
    """The affine map of the N - 1 arcs of pi/omega after the first, as (A, b)."""
    half = mpmath.pi / w

    def run(state):
        for k in range(1, n):
            state = flow(state, s * (-1) ** k * umax, w, half)
        return state

    b = run((mpf(0), mpf(0)))
    e1 = run((mpf(1), mpf(0)))
    e2 = run((mpf(0), mpf(1)))
    return ((e1[0] - b[0], e2[0] - b[0]), (e1[1] - b[1], e2[1] - b[1])), b


def _float_g(x0, v0, w, umax, s, n):
    """g in floats, for the scan."""
    import math

    def fflow(state, u, t):
        x, v = state
        c = u / w**2
        return (c + (x - c) * math.cos(w * t) + v / w * math.sin(w * t),
                -(x - c) * w * math.sin(w * t) + v * math.cos(w * t))

    c_last = s * (-1) ** n * umax / w**2

    def g(t1):
        state = fflow((x0, v0), s * umax, t1)
        for k in range(1, n):
            state = fflow(state, s * (-1) ** k * umax, math.pi / w)
        x, v = state
        return (x - c_last) ** 2 + (v / w) ** 2 - c_last**2

    return g


def schedules(x0, v0, w, umax, s, n):
    (a11, a12), (a21, a22) = middle_map(s, n, w, umax)[0]
    b = middle_map(s, n, w, umax)[1]
    u_last = s * (-1) ** n * umax
    c = u_last / w**2

    def before_last(t1):
        x, v = flow((x0, v0), s * umax, w, t1)
        return (a11 * x + a12 * v + b[0], a21 * x + a22 * v + b[1])

    def g(t1):
        x, v = before_last(t1)
        return (x - c) ** 2 + (v / w) ** 2 - c**2

    # The scan runs in floats on a fine grid (two roots can lie close together where
    # the circle grazes the origin); each bracketed root is refined at 40 digits.
    found = []
    grid = 4000
    top = mpmath.pi / w
    fg = _float_g(float(x0), float(v0), float(w), float(umax), s, n)
    ts = [float(top) * i / grid for i in range(grid + 1)]
    gs = [fg(t) for t in ts]
    for i in range(grid):
        roots = []
        if gs[i] == 0:
            roots.append(mpf(ts[i]))
        elif gs[i] * gs[i + 1] < 0:
            roots.append(mpmath.findroot(g, (mpf(ts[i]), mpf(ts[i + 1])), solver="illinois"))
        for t1 in roots:
            x, v = before_last(t1)
            # Clockwise angle about (c, 0) from the state to the origin.
            start = mpmath.atan2(v / w, x - c)
            end = mpmath.atan2(0, -c)
            angle = (start - end) % (2 * mpmath.pi)
            if angle > mpmath.pi + mpf(10) ** -25:
                continue
            found.append((t1 + (n - 1) * mpmath.pi / w + angle / w, t1))
    return found


def best_schedule(case):
    """The least-time schedule found by the search, (total, t1, n), or None."""
    x0, v0, w, umax = (mpf(case[k]) for k in ("x0", "v0", "omega", "u_max"))
    k = len(case["switch_times"])
    best = None
    for s in (1, -1):
        for n in range(max(1, k - 1), k + 2):
            for total, t1 in schedules(x0, v0, w, umax, s, n):
                if best is None or total < best[0]:
                    best = (total, t1, n)
    return best


def main():
    tally = Tally()
    all_cases = [json.loads(line) for line in sys.stdin if line.strip()]
    # The 40-digit search is the cost: one process per core, the cases in their order.
    with multiprocessing.Pool() as pool:
        bests = pool.map(best_schedule, all_cases, chunksize=4)
    for case, best in zip(all_cases, bests):
        w = mpf(case["omega"])
        k = len(case["switch_times"])
        tally.cases += 1
        if best is None:
            tally.fail({"case": case, "why": "no schedule found"})
            continue
        total, t1, n = best
        want = [t1 + j * mpmath.pi / w for j in range(n)]
        want = [t for t in want if t > total * mpf(10) ** -14 and total - t > total * mpf(10) ** -14]
        ok = tally.t_final_agrees(abs(mpf(case["t_final"]) - total) / total) and len(want) == k
        if len(want) == k:
            ok = tally.switches_agree(case["switch_times"], want, total) and ok
        if not ok:
            tally.fail({"case": case, "oracle_t_final": float(total), "oracle_switches": len(want)})
    tally.report()


if __name__ == "__main__":
    main()
