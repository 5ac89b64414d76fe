#!/usr/bin/env python3
"""Checks of studies/scripts/report.py's statistics (ctest studies:report:statistics).

cv_interval: the 90 % normal-theory interval of a coefficient of variation, from χ² quantiles by the
Wilson–Hilferty approximation, against the tabulated quantiles (χ²₀.₉₅ and χ²₀.₀₅ for 6 and 13
degrees of freedom: 12.592 / 1.635 and 22.362 / 5.892), to 1 % — the accuracy claimed in its
docstring; and the coefficient of variation itself against a hand-computed value."""
import math
import os
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "studies", "scripts"))
import report  # noqa: E402

failures = []


def close(name, got, want, rel):
    if not abs(got - want) <= rel * abs(want):
        failures.append("%s: %.6g, expected %.6g (±%.1f %%)" % (name, got, want, 100 * rel))


values7 = [18.40, 18.97, 20.20, 21.89, 25.04, 25.55, 25.56]
m = sum(values7) / 7
s = math.sqrt(sum((v - m) ** 2 for v in values7) / 6)
close("coefficient_of_variation", report.coefficient_of_variation(values7), s / m, 1e-12)
for n, hi95, lo05 in ((7, 12.592, 1.635), (14, 22.362, 5.892)):
    vals = values7 if n == 7 else values7 + [v * 1.1 for v in values7]
    cv = report.coefficient_of_variation(vals)
    lo, hi = report.cv_interval(vals)
    close("cv_interval lower, n = %d" % n, lo / cv, math.sqrt((n - 1) / hi95), 0.01)
    close("cv_interval upper, n = %d" % n, hi / cv, math.sqrt((n - 1) / lo05), 0.01)
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("report statistics: ok")
