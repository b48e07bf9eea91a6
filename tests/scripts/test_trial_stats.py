"""Checks scripts/trial_stats.py on cases worked by hand (run by ctest as scripts.pytest)."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import trial_stats  # noqa: E402


def test_ranks_share_ties():
    assert trial_stats._ranks([10, 20, 20, 30]) == [1.0, 2.5, 2.5, 4.0]


def test_separated_samples_differ_significantly():
    # U = 0 of 64; z = (32 - 0.5) / sqrt(8 * 8 * 17 / 12) = 3.308; p = erfc(z / sqrt 2) = 0.00094.
    u, p = trial_stats.mann_whitney(list(range(1, 9)), list(range(9, 17)))
    assert u == 0.0
    assert abs(p - 0.00094) < 0.00002


def test_identical_samples_do_not():
    u, p = trial_stats.mann_whitney([5.0] * 10, [5.0] * 10)
    assert p == 1.0


def test_a_trial_that_never_got_there_ranks_last():
    # Every run of b failed (infinity): a is faster, as far apart as separated samples are.
    _, p_failed = trial_stats.mann_whitney([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0], [math.inf] * 8)
    assert p_failed < 0.001


def test_the_mean_lies_in_its_interval_and_the_interval_narrows_with_trials():
    few = [10.0, 14.0, 9.0, 13.0, 11.0]
    low, high = trial_stats.mean_ci(few)
    assert low < sum(few) / len(few) < high
    many_low, many_high = trial_stats.mean_ci(few * 8)
    assert many_high - many_low < high - low
    assert trial_stats.mean_ci([3.0]) is None
    assert trial_stats.mean_ci(few) == trial_stats.mean_ci(few)  # seeded


def test_trials_needed_grows_as_the_difference_shrinks():
    # Means 10 and 12, standard deviations 2: n = 2 * ((1.96 + 0.84) * 2 / 2)^2 = 15.7, so 16 a side.
    a = [8.0, 10.0, 12.0, 8.0, 10.0, 12.0]
    b = [10.0, 12.0, 14.0, 10.0, 12.0, 14.0]
    needed = trial_stats.trials_needed(a, b)
    pooled = math.sqrt(sum((x - 10.0) ** 2 for x in a) / (len(a) - 1))
    assert needed == math.ceil(2 * ((1.959964 + 0.841621) * pooled / 2.0) ** 2)
    assert trial_stats.trials_needed(a, [x + 0.5 for x in a]) > needed
    assert trial_stats.trials_needed(a, a) is None
