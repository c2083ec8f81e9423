"""The tally of an oracle script that holds bangbang's t_final and switch times to 1e-12.

Counts the cases and the failures, keeps the worst relative errors and the first 20 failing
cases, and reports them as one JSON object on stdout, exiting 1 on any failure.
"""

import json
import sys

from mpmath import mpf

TOLERANCE = mpf("1e-12")


class Tally:
    def __init__(self):
        self.cases = self.failures = 0
        self.worst_t = self.worst_switch = mpf(0)
        self.failed = []

    def t_final_agrees(self, error):
        """Whether the relative error of t_final is within the tolerance; keeps the worst."""
        self.worst_t = max(self.worst_t, error)
        return error <= TOLERANCE

    def switches_agree(self, got, want, total):
        """Whether each switch time of got is within the tolerance of want's, relative to
        the total time; keeps the worst."""
        ok = True
        for ours, theirs in zip(got, want):
            error = abs(mpf(ours) - theirs) / total
            self.worst_switch = max(self.worst_switch, error)
            ok = ok and error <= TOLERANCE
        return ok

    def fail(self, record):
        self.failures += 1
        if len(self.failed) < 20:
            self.failed.append(record)

    def report(self):
        print(json.dumps({"cases": self.cases, "failures": self.failures,
                          "worst_t_final_error": float(self.worst_t),
                          "worst_switch_error": float(self.worst_switch),
                          "failed": self.failed}))
        sys.exit(1 if self.failures else 0)
