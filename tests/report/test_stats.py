"""Statistics against hand-computed cases."""

from math import comb

import numpy as np
import pytest

from mjshift.report.stats import bonferroni, compare, hodges_lehmann, mean_ci, mean_ci_columns, rank_biserial, rank_sum


def test_rank_sum_on_a_tiny_sample_by_hand():
    """a = (3, 4, 5) beats b = (1, 2) in all 6 pairs; of the C(5, 2) = 10 equally likely rankings, U = 6 and U = 0
    are the two as extreme, so the two-sided exact p is 2/10."""
    test = rank_sum([3, 4, 5], [1, 2])
    assert (test.u, test.n_a, test.n_b) == (6.0, 3, 2)
    assert test.p == pytest.approx(0.2)
    assert rank_sum([1, 2], [3, 4, 5]).u == 0.0


def test_rank_sum_counts_ties_as_one_half():
    """a = (1, 2, 2), b = (2, 3): only the two (2, 2) pairs are not lost, each counting 1/2, so U = 1; U_a + U_b =
    n_a n_b."""
    assert rank_sum([1, 2, 2], [2, 3]).u == 1.0
    assert rank_sum([2, 3], [1, 2, 2]).u == 5.0


def test_rank_sum_ignores_nan_and_gives_nan_for_an_empty_sample():
    assert rank_sum([3, np.nan, 4, 5], [1, 2]).u == 6.0
    empty = rank_sum([], [1, 2])
    assert np.isnan(empty.u) and np.isnan(empty.p) and (empty.n_a, empty.n_b) == (0, 2)


def test_bonferroni_multiplies_by_the_family_size_and_caps_at_one():
    assert bonferroni(0.001, 9) == pytest.approx(0.009)
    assert bonferroni(0.2, 9) == 1.0
    assert np.isnan(bonferroni(np.nan, 9))
    np.testing.assert_allclose(bonferroni([0.001, 0.5], 9), [0.009, 1.0])
    with pytest.raises(ValueError, match="n_comparisons"):
        bonferroni(0.1, 0)


def test_effect_sizes_by_hand():
    """Differences a_i - b_j of (3, 4, 5) and (1, 2): 2, 1, 3, 2, 4, 3, median 2.5."""
    assert hodges_lehmann([3, 4, 5], [1, 2]) == 2.5
    assert rank_biserial(rank_sum([3, 4, 5], [1, 2])) == 1.0
    assert rank_biserial(rank_sum([1, 2], [3, 4, 5])) == -1.0
    assert rank_biserial(rank_sum([1, 2], [1, 2])) == 0.0
    assert np.isnan(hodges_lehmann([], [1.0]))


def test_compare_winner_needs_the_corrected_p():
    """Two separated samples of 8: exact two-sided p = 2 / C(16, 8); times 9 it is still below 0.01. Of 5: p =
    2 / C(10, 5) = 0.0079 passes 0.01 alone but not after the factor 9."""
    high, low = np.arange(10, 18), np.arange(8)
    result = compare(high, low, ("shape", "control"), n_comparisons=9)
    assert result.test.u == 64.0
    assert result.p_corrected == pytest.approx(9 * 2 / comb(16, 8))
    assert result.winner == "shape"
    assert compare(low, high, ("shape", "control"), 9).winner == "control"
    five = compare(high[:5], low[:5], ("shape", "control"), 9)
    assert five.test.p == pytest.approx(2 / comb(10, 5)) and five.test.p < 0.01
    assert five.p_corrected == pytest.approx(9 * 2 / comb(10, 5)) and five.winner == "neither"
    assert compare(low, low, ("shape", "control"), 9).winner == "neither"
    assert compare([], low, ("shape", "control"), 9).winner == "n/a"


def test_bootstrap_of_two_values_by_hand():
    """Resampling (0, 1) gives means 0, 1/2, 1 with probabilities 1/4, 1/2, 1/4: the 99 % interval is [0, 1]."""
    result = mean_ci([0.0, 1.0], n_resamples=2000, seed=1)
    assert (result.mean, result.low, result.high, result.n) == (0.5, 0.0, 1.0, 2)


def test_bootstrap_contains_the_mean_and_shrinks_with_n():
    rng = np.random.default_rng(3)
    widths = []
    for n in (10, 100, 1000):
        sample = rng.normal(1.0, 0.2, n)
        result = mean_ci(sample, n_resamples=500, seed=0)
        assert result.low < result.mean < result.high
        assert result.mean == pytest.approx(sample.mean())
        widths.append(result.high - result.low)
    assert widths[0] > widths[1] > widths[2]
    assert widths[2] < 0.05  # about 2 * 2.58 * 0.2 / sqrt(1000) = 0.033


def test_bootstrap_is_reproducible_with_its_seed():
    sample = np.random.default_rng(4).normal(size=15)
    assert mean_ci(sample, n_resamples=300, seed=7) == mean_ci(sample, n_resamples=300, seed=7)
    assert mean_ci(sample, n_resamples=300, seed=7) != mean_ci(sample, n_resamples=300, seed=8)


def test_bootstrap_edge_cases():
    assert mean_ci([2.0, 2.0, 2.0]).low == mean_ci([2.0, 2.0, 2.0]).high == 2.0
    one = mean_ci([3.0])
    assert one.mean == 3.0 and np.isnan(one.low) and np.isnan(one.high) and one.n == 1
    assert np.isnan(mean_ci([]).mean) and mean_ci([]).n == 0
    with pytest.raises(ValueError, match="confidence"):
        mean_ci([1.0, 2.0], confidence=99)


def test_columns_use_only_the_runs_present():
    """Three runs; the third stops after two generations and the first starts late."""
    values = np.array([[np.nan, 2.0, 4.0], [1.0, 3.0, 5.0], [3.0, 4.0, np.nan]])
    result = mean_ci_columns(values, n_resamples=200)
    np.testing.assert_allclose(result.mean, [2.0, 3.0, 4.5])
    np.testing.assert_array_equal(result.n, [2, 3, 2])
    assert np.all(result.low <= result.mean) and np.all(result.mean <= result.high)
    with pytest.raises(ValueError, match="2-D"):
        mean_ci_columns(np.ones(3))
