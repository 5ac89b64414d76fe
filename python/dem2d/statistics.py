"""Statistics of a few values (peaks of seeds, stresses at equal Δw): the coefficient of variation
with its interval, the standard error of a mean, and the range pure noise gives.
"""
import math


def coefficient_of_variation(values):
    """Sample standard deviation (n − 1) over the mean; 0 for a single value."""
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / max(1, len(values) - 1)) / m


def cv_interval(values):
    """90 % interval of the coefficient of variation of the population `values` come from, by
    normal theory: (n − 1) s²/σ² is χ² with n − 1 degrees of freedom, so σ lies in
    s·√((n − 1)/χ²(0.95)) … s·√((n − 1)/χ²(0.05)); the quantiles by Wilson and Hilferty's cube-root
    approximation (within 1 % of the tables from 3 degrees of freedom on), the mean taken as exact
    (its own error is a factor 1/√n smaller). With seven values the interval is wide (0.69 … 1.92 ×
    the sample's value): seven samples say little about the scatter of the population."""
    n = len(values)
    cv = coefficient_of_variation(values)
    k = n - 1

    def chi2(z):
        return k * (1.0 - 2.0 / (9.0 * k) + z * math.sqrt(2.0 / (9.0 * k))) ** 3

    z95 = 1.6448536
    return cv * math.sqrt(k / chi2(z95)), cv * math.sqrt(k / chi2(-z95))


def standard_error_of_mean(values):
    """s / √n with the sample standard deviation s (n − 1); needs two values or more."""
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1) / len(values))


def mean_range_of_normals(k, samples, rng):
    """Mean of max − min of k independent standard normal values, by `samples` draws from rng
    (a random.Random): the spread k equal curves show from unit noise alone (≈ 2.53 for k = 6)."""
    return sum(max(z) - min(z) for z in ([rng.gauss(0.0, 1.0) for _ in range(k)]
                                          for _ in range(samples))) / samples
