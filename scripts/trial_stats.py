"""How sure a benchmark's numbers are: confidence intervals, rank tests between planners, and trials needed.

Pure Python (no SciPy on the machine), deterministic: the bootstrap draws from its own seeded generator.
report.py uses it for every table; tests/scripts/test_trial_stats.py checks it against hand-worked cases.
"""
import math
import random
import statistics

CONFIDENCE = 0.95
BOOTSTRAP_RESAMPLES = 4000


def mean_ci(values, confidence=CONFIDENCE, resamples=BOOTSTRAP_RESAMPLES, seed=1):
    """The percentile-bootstrap confidence interval of the mean of `values`: (low, high), or None below 2 values.

    Percentile bootstrap rather than a t interval: times to a coverage level are skewed and bounded below, and the
    bootstrap does not assume them normal. Seeded, so a table is the same every time it is made from the same runs.
    """
    if len(values) < 2:
        return None
    rng = random.Random(seed)
    n = len(values)
    means = sorted(sum(rng.choices(values, k=n)) / n for _ in range(resamples))
    tail = (1.0 - confidence) / 2.0
    return means[int(tail * resamples)], means[min(resamples - 1, int((1.0 - tail) * resamples))]


def _ranks(values):
    """Average ranks (1-based), ties sharing the mean of their ranks."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return ranks


def mann_whitney(a, b):
    """Two-sided Mann-Whitney U test of `a` against `b`: (U of a, p value).

    The normal approximation with the tie correction and a continuity correction (good from about 8 values a side,
    which every table here has). Values may be math.inf: a trial that never reached the level ranks behind every
    trial that did, and ties with the others that did not.
    """
    n1, n2 = len(a), len(b)
    if n1 == 0 or n2 == 0:
        return None, None
    ranks = _ranks(list(a) + list(b))
    u1 = sum(ranks[:n1]) - n1 * (n1 + 1) / 2.0
    mean_u = n1 * n2 / 2.0
    n = n1 + n2
    counts = {}
    for value in list(a) + list(b):
        counts[value] = counts.get(value, 0) + 1
    ties = sum(t**3 - t for t in counts.values())
    variance = n1 * n2 / 12.0 * ((n + 1) - ties / (n * (n - 1))) if n > 1 else 0.0
    if variance <= 0.0:
        return u1, 1.0
    z = (abs(u1 - mean_u) - 0.5) / math.sqrt(variance)
    return u1, min(1.0, math.erfc(max(z, 0.0) / math.sqrt(2.0)))


# The fewest values a side with which a two-sided rank test can give p < 0.05 at all (4 against 4: 2 / C(8, 4)).
MIN_TRIALS_FOR_SIGNIFICANCE = 4


def trials_needed(a, b, power=0.8, alpha=0.05):
    """Trials per planner that a two-sided test at `alpha` needs to see the observed difference of means with
    `power`, from the pooled standard deviation (normal approximation), and never fewer than a rank test needs to
    reach p < 0.05 at all; None when the means are equal or a side has fewer than 2 finite values."""
    a = [v for v in a if math.isfinite(v)]
    b = [v for v in b if math.isfinite(v)]
    if len(a) < 2 or len(b) < 2:
        return None
    difference = abs(statistics.mean(a) - statistics.mean(b))
    pooled = math.sqrt(
        ((len(a) - 1) * statistics.variance(a) + (len(b) - 1) * statistics.variance(b)) / (len(a) + len(b) - 2)
    )
    if difference == 0.0:
        return None
    if pooled == 0.0:
        return MIN_TRIALS_FOR_SIGNIFICANCE
    z_alpha = statistics.NormalDist().inv_cdf(1.0 - alpha / 2.0)
    z_power = statistics.NormalDist().inv_cdf(power)
    return max(MIN_TRIALS_FOR_SIGNIFICANCE, math.ceil(2.0 * ((z_alpha + z_power) * pooled / difference) ** 2))
