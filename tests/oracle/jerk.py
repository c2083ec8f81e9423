"""Independent checks of bangbang's jerk-limited answers.

Reads JSON lines {"problem": {x0, v0, a0, j_max, x_target, a_max, v_max}, "t_final": T,
"peak_a": .., "peak_v": ..} on stdin and checks each answer two ways, neither of which uses
bangbang's formulas:

1. mpmath at 50 digits.
   * From rest (the S-curve): the textbook candidates, each with its admissibility
     condition: neither limit reached (T = 4*cbrt(d/(2J))), only a_max reached (the
     constant-acceleration time tc solved by findroot from d = a(tj+tc)(2tj+tc)), v_max
     reached without a_max (T = d/v + 2*sqrt(v/J)) or with it (T = d/v + v/a + a/J). The
     shortest admissible one must agree with bangbang's t_final to 1e-12 relative.
   * From a moving start without limits: parametrised by the first arc's duration t1
     (not by the acceleration at the switch, as bangbang is), the remaining (-s, s) pair
     to rest in a and v is solved in closed form for each t1, and the position residual is
     scanned over t1 in [0, 3T] in floats and every sign change refined by mpmath's
     findroot at 50 digits; the shortest admissible schedule over both signs s must agree
     to 1e-11 relative (the scan's bound uses bangbang's T only as a search window).
2. Ruckig (third order), where it answers: agreement to 1e-9 relative is counted and
   reported, with the reasons for differences. Moving starts with limits (level 3) have
   no mpmath check here; they are compared with Ruckig alone and counted apart. Where bangbang has no limit Ruckig gets a
   limit 100 times the path's peak, which therefore cannot bind.

Prints one JSON object: counts, the worst relative errors, and the failing cases (at most
20). Exits 1 when any answer disagrees with mpmath.
"""

import json
import math
import multiprocessing
import sys

import mpmath
from mpmath import mpf

from ruckig_move import ruckig_duration

mpmath.mp.dps = 50


def s_curve_time(d, j, a, v):
    """The minimum time from rest to rest over d >= 0 with optional limits a, v."""
    d, j = mpf(d), mpf(j)
    if d == 0:
        return mpf(0)
    candidates = []
    # Neither limit reached: the peaks are a_p = J*tj, v_p = J*tj^2.
    tj = mpmath.cbrt(d / (2 * j))
    if (a is None or j * tj <= a) and (v is None or j * tj ** 2 <= v):
        candidates.append(4 * tj)
    if a is not None:
        a = mpf(a)
        tj = a / j
        if 2 * a * tj ** 2 <= d:
            tc = mpmath.findroot(lambda c: a * (tj + c) * (2 * tj + c) - d, d / a)
            if tc >= 0 and (v is None or a * (tj + tc) <= v):
                candidates.append(4 * tj + 2 * tc)
    if v is not None:
        v = mpf(v)
        # Cruise at v; the ramp to v with or without reaching a.
        if a is None or v * j <= a ** 2:
            ramp = 2 * mpmath.sqrt(v / j)  # duration of the ramp, covering v*ramp/2
            if d >= v * ramp:
                candidates.append(d / v + ramp)
        if a is not None and v * j >= a ** 2:
            if d >= v * (v / a + a / j):
                candidates.append(d / v + v / a + a / j)
    return min(candidates) if candidates else None


def moving_time(x0, v0, a0, j, xt, t_hint):
    """The minimum time from (x0, v0, a0) to rest at xt under |jerk| <= j, no limits."""
    best = None
    for s in (1, -1):
        def tail(t1, m):
            # After t1 under s*j, the pair (-s*j for t2, s*j for t3) to a = v = 0.
            J = s * j
            a1 = a0 + J * t1
            v1 = v0 + a0 * t1 + J * t1 * t1 / 2
            x1 = x0 + v0 * t1 + a0 * t1 * t1 / 2 + J * t1 ** 3 / 6
            # a: a1 - J t2 + J t3 = 0  ->  t2 = t3 + a1/J.
            # v: v1 + a1 t2 - J t2^2/2 + (a1 - J t2) t3 + J t3^2/2 = 0, with a1 - J t2 = -J t3:
            #    v1 + a1 t2 - J t2^2/2 - J t3^2/2 = 0.
            k = a1 / J
            # t2 = t3 + k: v1 + a1 (t3 + k) - J (t3 + k)^2/2 - J t3^2/2 = 0
            #   -J t3^2 + (a1 - J k) t3 + v1 + a1 k - J k^2/2 = 0; a1 - J k = 0.
            rhs = (v1 + a1 * k - J * k * k / 2) / J
            if rhs < 0:
                return None
            t3 = m.sqrt(rhs)
            t2 = t3 + k
            if t2 < 0:
                return None
            # Position after the pair.
            x2 = x1 + v1 * t2 + a1 * t2 ** 2 / 2 - J * t2 ** 3 / 6
            v2 = v1 + a1 * t2 - J * t2 ** 2 / 2
            a2 = a1 - J * t2
            x3 = x2 + v2 * t3 + a2 * t3 ** 2 / 2 + J * t3 ** 3 / 6
            return x3 - xt, t2, t3

        window = 3 * t_hint + 1e-300
        steps = 600
        previous = None
        for i in range(steps + 1):
            t1 = window * i / steps
            here = tail(t1, math)
            if here is None:
                previous = None
                outside = t1
                continue
            if previous is None and i > 0:
                # The admissible t1 begin between the last sample outside and this one: a
                # root near that edge is found from the edge itself.
                lo, hi = outside, t1
                for _ in range(80):
                    mid = (lo + hi) / 2
                    if tail(mid, math) is None:
                        lo = mid
                    else:
                        hi = mid
                previous = (hi, tail(hi, math)[0])
            if here[0] == 0 or (previous is not None and (previous[1] < 0) != (here[0] < 0)):
                lo = mpf(previous[0]) if previous is not None else mpf(t1)
                hi = mpf(t1)
                f = lambda t: tail(t, mpmath)[0] if tail(t, mpmath) is not None else mpf(0)
                try:
                    root = mpmath.findroot(f, (lo, hi), solver="anderson") if lo != hi else hi
                except (ValueError, ZeroDivisionError):
                    root = None
                if root is not None and root >= 0:
                    got = tail(root, mpmath)
                    scale = max(abs(mpf(x0)), abs(mpf(xt)), j * mpf(t_hint) ** 3, mpf(1e-300))
                    if got is not None and abs(got[0]) <= mpf(10) ** -30 * scale:
                        total = root + got[1] + got[2]
                        best = total if best is None or total < best else best
            previous = (t1, here[0])
        if t_hint == 0:
            best = mpf(0)
    return best


def ruckig_time(p, peak_a, peak_v):
    return ruckig_duration(
        (p["x0"], p["v0"], p["a0"]), (p["x_target"], 0.0), p["j_max"],
        p["a_max"] if p["a_max"] is not None else 100 * max(peak_a, 1e-300),
        p["v_max"] if p["v_max"] is not None else 100 * max(peak_v, 1e-300),
    )


def classify(p, ours, other):
    """Why bangbang and Ruckig differ on a case with limits and a moving start."""
    outside = ((p["a_max"] is not None and abs(p["a0"]) > p["a_max"])
               or (p["v_max"] is not None and abs(p["v0"]) > p["v_max"]))
    where = "start outside the limits (braked)" if outside else "start inside the limits"
    faster = "bangbang faster" if ours < other else "Ruckig faster"
    return f"{faster}, {where}"


def oracle_time(case):
    """The independent answer for a case of level 1 or 2 (None for level 3, which has no
    closed form and is compared with Ruckig alone). Run on every core (main)."""
    p = case["problem"]
    at_rest = p["v0"] == 0 and p["a0"] == 0
    limited = p["a_max"] is not None or p["v_max"] is not None
    if limited and not at_rest:
        return None
    if at_rest:
        return s_curve_time(abs(p["x_target"] - p["x0"]), p["j_max"], p["a_max"], p["v_max"])
    return moving_time(mpf(p["x0"]), mpf(p["v0"]), mpf(p["a0"]), mpf(p["j_max"]),
                       mpf(p["x_target"]), case["t_final"])


def main():
    all_cases = [json.loads(line) for line in sys.stdin if line.strip()]
    # The 50-digit root finding is the oracle's cost: one process per core, the cases in
    # their order, so the report is the same as from one process.
    with multiprocessing.Pool() as pool:
        oracle_times = pool.map(oracle_time, all_cases, chunksize=16)
    cases = failures = 0
    worst = 0.0
    bad = []
    ruckig = {"agree": 0, "differ": 0, "refused": 0, "missing": 0}
    ruckig_worst = 0.0
    reasons = {}
    differ = []
    refused = []
    level3 = {"cases": 0, "agree": 0, "differ": 0, "ruckig_faster": 0, "refused": 0,
              "worst_relative_difference": 0.0, "reasons": {}, "differs": []}
    for case, oracle in zip(all_cases, oracle_times):
        p = case["problem"]
        ours = case["t_final"]
        at_rest = p["v0"] == 0 and p["a0"] == 0
        limited = p["a_max"] is not None or p["v_max"] is not None
        other = ruckig_time(p, case["peak_a"], case["peak_v"])
        if limited and not at_rest:
            # Level 3: no closed form to hold it to; Ruckig is the reference, counted.
            level3["cases"] += 1
            if other == "missing":
                ruckig["missing"] += 1
            elif other is None:
                level3["refused"] += 1
                reason = ("duration above Ruckig's 7.6e3 s cap" if ours > 7.6e3
                          else "Ruckig reports an error")
                level3["reasons"][reason] = level3["reasons"].get(reason, 0) + 1
                if len(level3["differs"]) < 12:
                    level3["differs"].append({"problem": p, "ours": ours, "ruckig": None})
            else:
                r = abs(other - ours) / max(ours, other, 1e-300)
                level3["worst_relative_difference"] = max(level3["worst_relative_difference"], r)
                if r <= 1e-9:
                    level3["agree"] += 1
                else:
                    level3["differ"] += 1
                    if other < ours:
                        level3["ruckig_faster"] += 1
                    reason = classify(p, ours, other)
                    level3["reasons"][reason] = level3["reasons"].get(reason, 0) + 1
                    if len(level3["differs"]) < 12:
                        level3["differs"].append({"problem": p, "ours": ours, "ruckig": other})
            continue
        cases += 1
        expected = oracle
        tolerance = 1e-12 if at_rest else 1e-11
        if expected is None:
            relative = math.inf
        elif expected == 0:
            relative = 0.0 if ours == 0 else math.inf
        else:
            relative = float(abs(mpf(ours) - expected) / expected)
        worst = max(worst, relative) if math.isfinite(relative) else worst
        if not relative <= tolerance:
            failures += 1
            if len(bad) < 20:
                bad.append({"problem": p, "t_final": ours,
                            "oracle": None if expected is None else mpmath.nstr(expected, 20)})
        if other == "missing":
            ruckig["missing"] += 1
        elif other is None:
            ruckig["refused"] += 1
            reason = "duration above Ruckig's 7.6e3 s cap" if ours > 7.6e3 else "Ruckig reports an error"
            reasons[reason] = reasons.get(reason, 0) + 1
            if len(refused) < 10:
                refused.append({"problem": p, "ours": ours})
        else:
            r = abs(other - ours) / max(ours, 1e-300) if ours else abs(other)
            ruckig_worst = max(ruckig_worst, r)
            if r <= 1e-9:
                ruckig["agree"] += 1
            else:
                ruckig["differ"] += 1
                reason = "within 1e-8 (Ruckig's own tolerance)" if r <= 1e-8 else "larger"
                reasons[reason] = reasons.get(reason, 0) + 1
                if len(differ) < 10:
                    differ.append({"problem": p, "ours": ours, "ruckig": other})
    print(json.dumps({
        "cases": cases + level3["cases"], "failures": failures, "worst_relative_error": worst,
        "ruckig": ruckig, "ruckig_worst_relative_error": ruckig_worst,
        "ruckig_differ_reasons": reasons, "ruckig_differs": differ, "ruckig_refused": refused,
        "level3": level3, "failing": bad,
    }, indent=1))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
