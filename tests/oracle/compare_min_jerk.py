"""An independent check of bangbang's minimum-jerk schedule (/compare's min_jerk).

Reads JSON lines {"problem": {x0, v0, u_max, u_min, x_target}, "duration": T,
"min_jerk": <the API's min_jerk object>} on stdin. Nothing here uses bangbang's formulas.

Where the API says the schedule fits (it sent columns):

* a discretized problem, solved with scipy: u continuous and piecewise linear on N equal
  steps with u(0) = u(T) = 0, v(T) = 0 and x(T) = x_target imposed exactly (the integrals
  of a piecewise-linear u are exact: v(T) = v0 + sum h (u_k + u_k+1)/2 and
  x(T) = x0 + v0 T + sum h [u_k (A/2 - h/6) + u_k+1 (A/2 - h/3)], A = T - t_k), and the cost
  sum ((u_k+1 - u_k)/h)^2 h, which is the exact int u'^2 dt of that u. It is a QP with
  equality constraints only, solved as its KKT linear system (scipy.sparse.linalg.spsolve).
  It is a Ritz (P1 finite-element) method: every discrete u is an admissible continuous
  control, so its cost is an UPPER bound on the least one, and it converges at order 2 in h
  (cost and nodal values; the continuous optimum u is a cubic, the nodes of the P1 solution
  are off by O(h^2) through the multipliers). So the problem is solved at N and 2N steps
  and Richardson-extrapolated, R = (4 F(2N) - F(N)) / 3, which removes the h^2 term.
  Tolerances, relative to the quantity's scale (jerk_cost for itself, the peak |u| for u and
  peak_u): the API's value must not be above the discrete cost (the Ritz bound, less
  1e-9 of rounding: the KKT matrix's condition grows as N^2, about 1e7 here), and must agree
  with R to RICHARDSON_TOL = 1e-7, well above the O(h^4) remainder (h/T = 1/2000, so about
  1e-13 times the constants) and the solve's rounding. The raw 2N solution must already
  agree to ORDER_TOL = 20 (h/T)^2, the h^2 term's size with a generous constant, and the
  observed order log2((F(N) - F(2N)) / (F(2N) - api)) is reported. The API's u column is
  taken at the grid's nodes (samples - 1 divides N). peak_u is compared with the largest
  |u| of the 2N solution at its nodes (O(h^2): the node error, and the max between nodes,
  |u''| h^2 / 8) to ORDER_TOL, and to RICHARDSON_TOL with the vertex of the parabola through
  the three extrapolated nodes around the largest (the vertex is off by O(h^3) of the peak).

Where the API says it does not fit (no columns, a least_duration):

* the quintic is derived here, in mpmath at 40 digits, from its six boundary conditions
  (x, v and u at both ends) by a linear solve: u(tau) = D P(tau) s^2 + v0 Q(tau) s with
  s = 1/T, D = x_target - x0, tau = t/T. Whether it fits at T: its extremes (the roots of
  du/dtau in (0, 1)) against the bounds. The fitting durations are a union of intervals
  whose ends are where an interior extreme touches a bound: du/dtau = 0 and u = c
  (c = u_max or u_min). Eliminating s (s = -v0 Q'/(D P')) leaves one polynomial in tau,
  v0^2 (P Q'^2 - Q Q' P') - c D P'^2 = 0 (degree 7); its roots in (0, 1) give every
  candidate end (v0 = 0 and D = 0 apart: there P' = 0 or Q' = 0 and s follows from u = c).
  Between consecutive candidates the answer is the same throughout, so one evaluation in
  each gap decides the set exactly, and the least fitting duration is a candidate: no scan,
  no bracket assumed. The API's least_duration must agree to LEAST_TOL = 1e-10 relative
  (it bisects to adjacent doubles; its fit test rounds u, which moves a crossing by a few
  units of 1e-16 times the crossing's condition), and the requested duration must not fit.

Prints one JSON object (counts, worst errors, failures) and exits 1 on any failure.
"""

import json
import math
import sys

import mpmath as mp
import numpy as np
import scipy.sparse as sparse
from scipy.sparse.linalg import spsolve

STEPS = 2000
RICHARDSON_TOL = 1e-7
ORDER_TOL = 20.0 / STEPS**2
LEAST_TOL = 1e-10
mp.mp.dps = 40


# --- the discretized problem -------------------------------------------------------------


def discrete_min_jerk(x0, v0, target, T, n):
    """The least sum ((u_k+1 - u_k)/h)^2 h over nodal u (u_0 = u_n = 0) meeting the end exactly.

    Returns (the interior nodes' u with the zero ends, the cost, the constraint residual).
    """
    h = T / n
    m = n - 1  # the interior unknowns u_1 .. u_n-1
    # Hessian of the cost (2/h times the second-difference matrix).
    main = np.full(m, 4.0 / h)
    off = np.full(m - 1, -2.0 / h)
    hess = sparse.diags([off, main, off], [-1, 0, 1], format="csc")
    # Each interior node k belongs to the steps k-1 (as their right end) and k (left end).
    k = np.arange(1, n)
    t = k * h
    row_v = np.full(m, h)
    # Step j = k - 1, A = T - t_(k-1): coefficient (A/2 - h/3); step j = k, A = T - t_k: (A/2 - h/6).
    row_x = h * (((T - (t - h)) / 2 - h / 3) + ((T - t) / 2 - h / 6))
    constraints = sparse.csc_matrix(np.vstack([row_v, row_x]))
    rhs_c = np.array([-v0, target - x0 - v0 * T])
    kkt = sparse.bmat([[hess, constraints.T], [constraints, None]], format="csc")
    rhs = np.concatenate([np.zeros(m), rhs_c])
    solution = spsolve(kkt, rhs)
    u = np.concatenate([[0.0], solution[:m], [0.0]])
    cost = float(np.sum(np.diff(u) ** 2) / h)
    residual = float(np.max(np.abs(constraints @ solution[:m] - rhs_c)))
    return u, cost, residual


def energy_of(u, T):
    """The exact int u^2 dt of the piecewise-linear u."""
    h = T / (len(u) - 1)
    a, b = u[:-1], u[1:]
    return float(np.sum(h * (a * a + a * b + b * b) / 3))


# --- the quintic in mpmath ---------------------------------------------------------------


def poly_add(p, q):
    size = max(len(p), len(q))
    return [(p[i] if i < len(p) else 0) + (q[i] if i < len(q) else 0) for i in range(size)]


def poly_scale(p, c):
    return [c * a for a in p]


def poly_mul(p, q):
    out = [mp.mpf(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return out


def poly_deriv(p):
    return [i * p[i] for i in range(1, len(p))] or [mp.mpf(0)]


def poly_eval(p, x):
    return mp.polyval(list(reversed(p)), x)


def roots_in_unit(p):
    """The real roots of p (ascending coefficients) strictly inside (0, 1)."""
    p = list(p)
    while p and p[-1] == 0:
        p.pop()
    if len(p) < 2:
        return []
    found = mp.polyroots(list(reversed(p)), maxsteps=400, extraprec=400)
    if not isinstance(found, list):
        found = [found]
    scale = max(abs(a) for a in p)
    out = []
    for r in found:
        if abs(mp.im(r)) < mp.mpf(10) ** -25 * max(1, abs(r)):
            x = mp.re(r)
            if 0 < x < 1:
                out.append(x)
    del scale
    return sorted(out)


def second_derivative_of_quintic(rhs):
    """x(tau) = sum c_k tau^k with x, x', x'' at tau = 0 and 1 given (rhs); returns x''."""
    rows = []
    for tau, order in ((0, 0), (0, 1), (0, 2), (1, 0), (1, 1), (1, 2)):
        row = []
        for k in range(6):
            coefficient = mp.mpf(1)
            for j in range(order):
                coefficient *= k - j
            power = k - order
            row.append(coefficient * (mp.mpf(tau) ** power if power > 0 else (1 if power == 0 else 0)))
        rows.append(row)
    c = mp.lu_solve(mp.matrix(rows), mp.matrix([mp.mpf(r) for r in rhs]))
    return poly_deriv(poly_deriv([c[k] for k in range(6)]))


# u T^2 = D P(tau) + (v0 T) Q(tau): P for a unit move from rest, Q for a unit start velocity.
P = second_derivative_of_quintic([0, 0, 0, 1, 0, 0])
Q = second_derivative_of_quintic([0, 1, 0, 0, 0, 0])
DP, DQ = poly_deriv(P), poly_deriv(Q)


def u_poly(d, v0, T):
    s = 1 / mp.mpf(T)
    return poly_add(poly_scale(P, d * s * s), poly_scale(Q, v0 * s))


def u_extremes(d, v0, T):
    u = u_poly(d, v0, T)
    values = [mp.mpf(0)] + [poly_eval(u, tau) for tau in roots_in_unit(poly_deriv(u))]
    return min(values), max(values)


def fits(d, v0, T, u_min, u_max):
    low, high = u_extremes(d, v0, T)
    return low >= u_min and high <= u_max


def touching_durations(d, v0, u_min, u_max):
    """Every T at which an interior extreme of u is exactly at a bound."""
    out = []
    for c in (u_max, u_min):
        if v0 == 0:
            for tau in roots_in_unit(DP):
                t2 = d * poly_eval(P, tau) / c
                if t2 > 0:
                    out.append(mp.sqrt(t2))
        elif d == 0:
            for tau in roots_in_unit(DQ):
                t = v0 * poly_eval(Q, tau) / c
                if t > 0:
                    out.append(t)
        else:
            lhs = poly_scale(
                poly_add(poly_mul(P, poly_mul(DQ, DQ)), poly_scale(poly_mul(Q, poly_mul(DQ, DP)), -1)),
                v0 * v0,
            )
            poly = poly_add(lhs, poly_scale(poly_mul(DP, DP), -c * d))
            for tau in roots_in_unit(poly):
                denominator = d * poly_eval(DP, tau)
                if denominator == 0:
                    continue
                s = -v0 * poly_eval(DQ, tau) / denominator
                if s > 0:
                    out.append(1 / s)
    return sorted(set(out))


def least_fitting_duration(d, v0, u_min, u_max):
    """The least T > 0 at which the quintic fits, decided between consecutive candidates."""
    candidates = touching_durations(d, v0, u_min, u_max)
    if not candidates:
        return None
    ends = candidates + [2 * candidates[-1]]
    for i, c in enumerate(candidates):
        if fits(d, v0, (c + ends[i + 1]) / 2, u_min, u_max):
            return c
    return None


# --- the comparison ---------------------------------------------------------------------


def check_fitting(case, report):
    p = case["problem"]
    T = case["duration"]
    api = case["min_jerk"]
    x0, v0, target = p["x0"], p["v0"], p["x_target"]
    coarse, cost_n, res_n = discrete_min_jerk(x0, v0, target, T, STEPS // 2)
    fine, cost_2n, res_2n = discrete_min_jerk(x0, v0, target, T, STEPS)
    problems = []
    scale_x = abs(target - x0) + abs(v0) * T + 1.0
    if max(res_n, res_2n) > 1e-9 * scale_x:
        problems.append(f"the discrete end conditions are off by {max(res_n, res_2n)}")

    jerk = api["jerk_cost"]
    richardson = (4 * cost_2n - cost_n) / 3
    if jerk > cost_2n * (1 + 1e-9) + 1e-300:
        problems.append(f"jerk_cost {jerk} above the discrete (Ritz) bound {cost_2n}")
    rel_r = abs(jerk - richardson) / jerk
    rel_2n = abs(jerk - cost_2n) / jerk
    if rel_r > RICHARDSON_TOL:
        problems.append(f"jerk_cost {jerk} vs extrapolated {richardson} ({rel_r:.2e})")
    if rel_2n > ORDER_TOL:
        problems.append(f"jerk_cost {jerk} vs {cost_2n} at 2N ({rel_2n:.2e})")
    if cost_2n - jerk > 0 and cost_n - cost_2n > 0:
        order = math.log2((cost_n - cost_2n) / (cost_2n - jerk) + 1)
        report["orders"].append(order)
    report["worst_jerk_richardson"] = max(report["worst_jerk_richardson"], rel_r)
    report["worst_jerk_2n"] = max(report["worst_jerk_2n"], rel_2n)

    peak = api["peak_u"]
    # The API's samples are nodes of both grids.
    t_api = np.asarray(api["t"])
    u_api = np.asarray(api["u"])
    every = STEPS // (len(t_api) - 1)
    u_fine = fine[::every]
    u_coarse = coarse[:: every // 2]
    u_rich = (4 * u_fine - u_coarse) / 3
    nodes_ok = np.max(np.abs(t_api - np.arange(len(t_api)) * (T / (len(t_api) - 1)))) <= 1e-12 * T
    if not nodes_ok:
        problems.append("the API's t column is not evenly spaced")
    err_u_r = float(np.max(np.abs(u_api - u_rich))) / peak
    err_u_2n = float(np.max(np.abs(u_api - u_fine))) / peak
    if err_u_r > RICHARDSON_TOL:
        problems.append(f"u column vs extrapolated: {err_u_r:.2e} of the peak")
    if err_u_2n > ORDER_TOL:
        problems.append(f"u column vs 2N: {err_u_2n:.2e} of the peak")
    report["worst_u_richardson"] = max(report["worst_u_richardson"], err_u_r)
    report["worst_u_2n"] = max(report["worst_u_2n"], err_u_2n)

    # The nodal max jumps as the grid moves under the peak, so it is not extrapolated:
    # the vertex of the parabola through the extrapolated nodes around the largest |u|.
    nodal = (4 * fine[::2] - coarse) / 3
    k = int(np.argmax(np.abs(nodal)))
    k = min(max(k, 1), len(nodal) - 2)
    left, mid, right = np.abs(nodal[k - 1 : k + 2])
    curvature = left - 2 * mid + right
    peak_rich = mid - (right - left) ** 2 / (8 * curvature) if curvature < 0 else mid
    peak_fine = float(np.max(np.abs(fine)))
    err_peak = abs(peak - peak_rich) / peak
    if err_peak > RICHARDSON_TOL or abs(peak - peak_fine) / peak > ORDER_TOL:
        problems.append(f"peak_u {peak} vs {peak_fine} at 2N, {peak_rich} extrapolated")
    report["worst_peak_richardson"] = max(report["worst_peak_richardson"], err_peak)

    energy = api["energy"]
    energy_rich = (4 * energy_of(fine, T) - energy_of(coarse, T)) / 3
    err_energy = abs(energy - energy_rich) / energy
    if err_energy > RICHARDSON_TOL:
        problems.append(f"energy {energy} vs extrapolated {energy_rich}")
    report["worst_energy_richardson"] = max(report["worst_energy_richardson"], err_energy)

    # The fit itself, decided in mpmath.
    d = mp.mpf(target) - mp.mpf(x0)
    if not fits(d, mp.mpf(v0), mp.mpf(T), mp.mpf(p["u_min"]), mp.mpf(p["u_max"])):
        low, high = u_extremes(d, mp.mpf(v0), mp.mpf(T))
        slack = 1e-12 * max(p["u_max"], -p["u_min"])
        if float(low) < p["u_min"] - slack or float(high) > p["u_max"] + slack:
            problems.append(f"columns sent but u spans [{float(low)}, {float(high)}]")
    report["checked_fitting"] += 1
    return problems


def check_not_fitting(case, report):
    p = case["problem"]
    T = case["duration"]
    api = case["min_jerk"]
    d = mp.mpf(p["x_target"]) - mp.mpf(p["x0"])
    v0 = mp.mpf(p["v0"])
    u_min, u_max = mp.mpf(p["u_min"]), mp.mpf(p["u_max"])
    problems = []
    if fits(d, v0, mp.mpf(T), u_min, u_max):
        low, high = u_extremes(d, v0, mp.mpf(T))
        slack = 1e-12 * max(p["u_max"], -p["u_min"])
        if float(low) > p["u_min"] + slack and float(high) < p["u_max"] - slack:
            problems.append(f"no columns, but the quintic fits: u spans [{float(low)}, {float(high)}]")
    least = least_fitting_duration(d, v0, u_min, u_max)
    theirs = api.get("least_duration")
    if least is None or theirs is None:
        problems.append(f"least_duration: ours {least}, the API's {theirs}")
    else:
        rel = abs(theirs - float(least)) / float(least)
        report["worst_least_duration"] = max(report["worst_least_duration"], rel)
        if rel > LEAST_TOL:
            problems.append(f"least_duration {theirs}, the least fitting duration is {mp.nstr(least, 20)} ({rel:.2e})")
        if p["v0"] != 0:
            report["checked_least_moving"] += 1
    report["checked_not_fitting"] += 1
    return problems


def main():
    report = {"cases": 0, "checked_fitting": 0, "checked_not_fitting": 0, "checked_least_moving": 0,
              "worst_jerk_richardson": 0.0, "worst_jerk_2n": 0.0, "worst_u_richardson": 0.0,
              "worst_u_2n": 0.0, "worst_peak_richardson": 0.0, "worst_energy_richardson": 0.0,
              "worst_least_duration": 0.0, "orders": [], "failures": [], "failure_count": 0}
    for line in sys.stdin:
        if not line.strip():
            continue
        case = json.loads(line)
        report["cases"] += 1
        if "u" in case["min_jerk"]:
            problems = check_fitting(case, report)
        else:
            problems = check_not_fitting(case, report)
        if problems:
            report["failure_count"] += 1
            if len(report["failures"]) < 20:
                report["failures"].append({"problems": problems, "problem": case["problem"],
                                           "duration": case["duration"]})
    orders = report.pop("orders")
    report["observed_order"] = [min(orders), float(np.median(orders))] if orders else None
    print(json.dumps(report))
    sys.exit(1 if report["failure_count"] else 0)


if __name__ == "__main__":
    main()
