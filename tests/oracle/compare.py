"""Independent bounds on bangbang's minimum fuel and minimum energy at a fixed duration.

Reads JSON lines {"problem": {x0, v0, u_max, u_min, x_target}, "duration": T,
"fuel": F, "energy": E} on stdin, where F is bangbang's least fuel (its min_fuel schedule)
and E its least energy (its min_energy schedule), and brackets the true optima between two
numbers computed here, neither with bangbang's formulas:

* an UPPER bound from a discretized problem: u piecewise constant on N equal steps, the double
  integrator discretized exactly (x_N = x0 + v0 T + sum_k u_k h (T - (k + 1/2) h),
  v_N = v0 + sum_k u_k h). Every such u is admissible in continuous time, so the discrete
  optimum is at least the continuous one. Fuel: a linear program (u = u+ - u-, scipy's
  linprog with HiGHS). Energy: a quadratic program (scipy's SLSQP with exact gradients).
* a LOWER bound from weak duality in continuous time: for the constraints
  int u dt = -v0 and int (T - t) u dt = d - v0 T, every multiplier pair (l1, l2) gives
  g(l) = l . r - int_0^T psi(l1 + l2 (T - t)) dt <= the optimum, with
  psi(s) = max over u in [u_min, u_max] of (s u - |u|) for fuel and (s u - u^2) for energy.
  The integrand is piecewise linear (fuel) or piecewise quadratic (energy) in t, so it is
  integrated exactly (Simpson's rule between its breakpoints). The multipliers come from the
  LP's marginals (fuel) or from maximising g with BFGS (energy); any multipliers give a valid
  bound, a good optimiser only makes it tight.

bangbang's value must lie in [lower - tol, upper + tol]. tol: 1e-9 of the criterion's scale
below (the lower bound is rigorous up to the rounding of its integral); above, 1e-6 of the
scale, the solvers' feasibility tolerance (HiGHS's primal feasibility tolerance is 1e-7; SLSQP
stops at ftol 1e-12 and its constraint residuals are checked here). The scale is
u_max' * T for fuel and u_max'^2 * T for energy, u_max' = max(u_max, -u_min). The gap
upper - lower is the discretization error (plus the dual optimiser's); it is reported, and must
be below GAP (relative to the scale) for the case to count as a check at all.

Prints one JSON object (counts, worst gaps, failures) and exits 1 on any failure.
"""

import json
import math
import sys

import numpy as np
from scipy.optimize import linprog, minimize

STEPS = 400
QP_STEPS = 60
GAP = 0.02


def rows(T, n):
    h = T / n
    mid = (np.arange(n) + 0.5) * h
    return h, np.vstack([np.full(n, h), h * (T - mid)])


def pieces(l1, l2, T, levels):
    """[0, T] split where s(t) = l1 + l2 (T - t) crosses any of the levels."""
    cuts = {0.0, T}
    if l2 != 0:
        for level in levels:
            t = T - (level - l1) / l2
            if 0 < t < T:
                cuts.add(t)
    cuts = sorted(cuts)
    return list(zip(cuts[:-1], cuts[1:]))


def simpson(f, lo, hi):
    return (hi - lo) / 6 * (f(lo) + 4 * f((lo + hi) / 2) + f(hi))


def fuel_dual(lam, T, r, a, b):
    l1, l2 = lam
    s = lambda t: l1 + l2 * (T - t)
    psi = lambda t: a * max(s(t) - 1, 0) + b * max(-s(t) - 1, 0)
    integral = sum(simpson(psi, lo, hi) for lo, hi in pieces(l1, l2, T, (1, -1)))
    return l1 * r[0] + l2 * r[1] - integral


def energy_dual(lam, T, r, a, b):
    """g(l) and its gradient (r minus the constraints' values at the minimising u)."""
    l1, l2 = lam
    s = lambda t: l1 + l2 * (T - t)
    u = lambda t: min(max(s(t) / 2, -b), a)
    phi = lambda t: s(t) * u(t) - u(t) ** 2
    parts = pieces(l1, l2, T, (2 * a, -2 * b))
    integral = sum(simpson(phi, lo, hi) for lo, hi in parts)
    used = [
        sum(simpson(u, lo, hi) for lo, hi in parts),
        sum(simpson(lambda t: (T - t) * u(t), lo, hi) for lo, hi in parts),
    ]
    value = l1 * r[0] + l2 * r[1] - integral
    return value, np.array([r[0] - used[0], r[1] - used[1]])


def fuel_bounds(T, r, a, b):
    h, A = rows(T, STEPS)
    n = STEPS
    res = linprog(
        c=np.full(2 * n, h),
        A_eq=np.hstack([A, -A]),
        b_eq=r,
        bounds=[(0, a)] * n + [(0, b)] * n,
        method="highs",
    )
    if res.status != 0:
        return None
    lam = np.asarray(res.eqlin.marginals)
    lower = max(fuel_dual(lam, T, r, a, b), fuel_dual(-lam, T, r, a, b))
    # Climb further from the LP's multipliers (any point is a valid bound).
    climb = minimize(lambda l: -fuel_dual(l, T, r, a, b), lam, method="Nelder-Mead",
                     options={"xatol": 1e-12, "fatol": 1e-14, "maxiter": 4000})
    lower = max(lower, -climb.fun)
    return res.fun, lower


def energy_bounds(T, r, a, b, d, v0):
    h, A = rows(T, QP_STEPS)
    n = QP_STEPS
    # A start for both optimisers: the unsaturated textbook cubic, clipped.
    c1 = (6 * d - 4 * v0 * T) / T ** 2
    c2 = (6 * v0 * T - 12 * d) / T ** 3
    mid = (np.arange(n) + 0.5) * h
    guess = np.clip(c1 + c2 * mid, -b, a)
    res = minimize(
        lambda u: (h * u @ u, 2 * h * u),
        guess,
        jac=True,
        method="SLSQP",
        bounds=[(-b, a)] * n,
        constraints=[{"type": "eq", "fun": lambda u: A @ u - r, "jac": lambda u: A}],
        options={"ftol": 1e-14, "maxiter": 1000},
    )
    residual = float(np.max(np.abs(A @ res.x - r))) if res.success else math.inf
    upper = res.fun if res.success and residual <= 1e-9 * (abs(r[0]) + abs(r[1]) + a * T * T) else None
    lam0 = np.array([2 * (c1 + c2 * T), -2 * c2])
    climb = minimize(lambda l: tuple(-x for x in energy_dual(l, T, r, a, b)), lam0, jac=True,
                     method="BFGS", options={"gtol": 1e-13, "maxiter": 2000})
    lower = max(energy_dual(lam0, T, r, a, b)[0], -climb.fun)
    return upper, lower, residual


def main():
    report = {"cases": 0, "checked_fuel": 0, "checked_energy": 0, "skipped": 0,
              "worst_fuel_gap": 0.0, "worst_energy_gap": 0.0, "failures": []}
    for line in sys.stdin:
        if not line.strip():
            continue
        case = json.loads(line)
        report["cases"] += 1
        p = case["problem"]
        T = case["duration"]
        a, b = p["u_max"], -p["u_min"]
        v0 = p["v0"]
        d = p["x_target"] - p["x0"]
        r = np.array([-v0, d - v0 * T])
        u = max(a, b)
        for name, scale, bounds in (
            ("fuel", u * T, lambda: fuel_bounds(T, r, a, b)),
            ("energy", u * u * T, lambda: energy_bounds(T, r, a, b, d, v0)[:2]),
        ):
            ours = case[name]
            got = bounds()
            if got is None or got[0] is None:
                report["skipped"] += 1
                continue
            upper, lower = got
            gap = (upper - lower) / scale
            ok = lower - 1e-9 * scale <= ours <= upper + 1e-6 * scale
            if gap > GAP:
                ok = False
            report[f"worst_{name}_gap"] = max(report[f"worst_{name}_gap"], gap)
            report[f"checked_{name}"] += 1
            if not ok and len(report["failures"]) < 20:
                report["failures"].append({"criterion": name, "ours": ours, "lower": lower,
                                           "upper": upper, "gap": gap, "case": case})
            elif not ok:
                report["failures"].append(None)
    failures = len(report["failures"])
    report["failures"] = [f for f in report["failures"] if f is not None]
    report["failure_count"] = failures
    print(json.dumps(report))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
