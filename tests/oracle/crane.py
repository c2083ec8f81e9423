"""Independent checks of bangbang's swing-free crane answers.

Reads JSON lines {"x_target", "a_max", "omega", "t_final", "switch_times"} on stdin.
Each answer is checked two ways, neither of which uses bangbang's formulas:

1. mpmath at 50 digits: the four equations p(T) = x_target, v(T) = q(T) = w(T) = 0 for
   the schedule + - + - (mirrored for a move backwards) with free switch times s1, s2,
   s3 and T, each arc integrated by the matrix exponential of the 5-state system
   (p, v, q, w, u), solved by findroot from the answer rounded to 6 digits (the answer is
   only the starting point). T and the switches must agree to 1e-12 relative. A
   one-switch answer is checked as the plain move: T = 2*sqrt(|x|/a) and no sway left.
2. A brute-force linear-programming bound (scipy HiGHS): the control piecewise constant
   on 400 steps, |u| <= a_max, the end state exactly the target. At 0.999*T no such
   control exists (nothing, backing up first included, beats the answer by 0.1%), and at
   T*(1 + 4/400) one does (the answer is not a bound the discretization cannot reach).

Prints one JSON object (counts, worst errors, failures); exits 1 on any disagreement.
"""

import json
import sys

import mpmath
import numpy as np
from mpmath import mpf
from scipy.optimize import linprog

from tally import Tally

mpmath.mp.dps = 50


def flow(state, u, w, t):
    a = mpmath.matrix(5, 5)
    a[0, 1] = 1
    a[1, 4] = 1
    a[2, 3] = 1
    a[3, 2] = -w**2
    a[3, 4] = -1
    vec = mpmath.matrix([state[0], state[1], state[2], state[3], u])
    out = mpmath.expm(a * t) * vec
    return [out[0], out[1], out[2], out[3]]


def end_state(times, total, a, w, sign):
    edges = [mpf(0)] + list(times) + [total]
    state = [mpf(0)] * 4
    for k in range(len(edges) - 1):
        u = sign * a * (1 if k % 2 == 0 else -1)
        state = flow(state, u, w, edges[k + 1] - edges[k])
    return state


def lp_feasible(total, x, a, w, steps=400):
    dt = total / steps
    t0 = np.arange(steps) * dt
    t1 = t0 + dt
    # Final state as a linear function of the step controls, integrated exactly.
    p = ((total - t0) ** 2 - (total - t1) ** 2) / 2
    v = np.full(steps, dt)
    # q(T) = -(1/w) * int u sin(w (T - s)) ds ; w(T) = -int u cos(w (T - s)) ds
    q = -(np.cos(w * (total - t0)) - np.cos(w * (total - t1))) / w**2
    qd = -(np.sin(w * (total - t0)) - np.sin(w * (total - t1))) / w
    res = linprog(np.zeros(steps), A_eq=np.vstack([p, v, q, qd]),
                  b_eq=np.array([x, 0.0, 0.0, 0.0]), bounds=[(-a, a)] * steps,
                  method="highs")
    return res.status == 0


def main():
    tally = Tally()
    for line in sys.stdin:
        if not line.strip():
            continue
        case = json.loads(line)
        tally.cases += 1
        x, a, w = mpf(case["x_target"]), mpf(case["a_max"]), mpf(case["omega"])
        sign = 1 if x > 0 else -1
        T = mpf(case["t_final"])
        switches = [mpf(s) for s in case["switch_times"]]
        ok = True
        why = ""
        if len(switches) == 1:
            want_t = 2 * mpmath.sqrt(abs(x) / a)
            end = end_state([want_t / 2], want_t, a, w, sign)
            sway = mpmath.sqrt(end[2] ** 2 + (end[3] / w) ** 2)
            ok = tally.t_final_agrees(abs(T - want_t) / want_t) and sway <= mpf("1e-9") * a / w**2
            why = "one switch: plain move"
        else:
            def equations(s1, s2, s3, total):
                end = end_state([s1, s2, s3], total, a, w, sign)
                return [end[0] - x, end[1], end[2], end[3]]

            start = [mpf(float("%.6g" % float(s))) for s in switches + [T]]
            try:
                root = mpmath.findroot(equations, start, tol=mpf(10) ** -40, maxsteps=60)
                root = [root[i] for i in range(4)]
                t_ok = tally.t_final_agrees(abs(root[3] - T) / T)
                ok = tally.switches_agree(switches, root[:3], T) and t_ok
                why = "50 digits"
            except (ZeroDivisionError, ValueError) as exc:
                ok = False
                why = "findroot: %s" % exc
        xf, af, wf, tf = float(x), float(a), float(w), float(T)
        if ok:
            if lp_feasible(tf * 0.999, xf, af, wf):
                ok, why = False, "the LP beats the answer by 0.1%"
            elif not lp_feasible(tf * (1 + 4 / 400), xf, af, wf):
                ok, why = False, "the LP finds no control even at T(1 + 1%)"
        if not ok:
            tally.fail({"case": case, "why": why})
    tally.report()


if __name__ == "__main__":
    main()
