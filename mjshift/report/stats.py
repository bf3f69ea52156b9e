"""Recovery statistics as in the paper: means with 99 % bootstrap CIs, and rank-sum tests with Bonferroni correction.

Plain functions on numpy arrays. A sample is a 1-D array of independent runs' values (e.g. final relative
displacement, dimensionless); NaN marks a run with no value. Empty samples give NaN results, never errors.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats

CONFIDENCE = 0.99
"""The paper's confidence level for the bootstrapped intervals."""
ALPHA = 0.01
"""The paper's significance level, applied to Bonferroni-corrected p-values."""
N_RESAMPLES = 9999
"""Bootstrap resamples per interval (scipy's default)."""
_MAX_RESAMPLED_VALUES = 4_000_000
"""Cap on resamples x runs x columns held at once while bootstrapping (about 32 MB of floats)."""


@dataclass(frozen=True)
class MeanCI:
    """Sample mean with a bootstrap confidence interval.

    Attributes:
      mean: the sample mean (NaN if n = 0).
      low, high: the interval's ends (NaN if n < 2; equal to the mean if all values are equal).
      n: number of values used.
    """

    mean: float
    low: float
    high: float
    n: int


@dataclass(frozen=True)
class ColumnsCI:
    """Per-column means with bootstrap CIs, e.g. one column per generation.

    Attributes:
      mean, low, high: (g,) as in MeanCI, per column.
      n: (g,) int number of non-NaN values per column.
    """

    mean: np.ndarray
    low: np.ndarray
    high: np.ndarray
    n: np.ndarray


def mean_ci_columns(values: np.ndarray, confidence: float = CONFIDENCE, n_resamples: int = N_RESAMPLES,
                    seed: int = 0) -> ColumnsCI:
    """Mean and percentile-bootstrap CI of the mean of each column, ignoring NaN.

    Columns with the same set of non-NaN rows are resampled together (scipy.stats.bootstrap along axis 0), so a
    curve of many generations costs about one bootstrap per distinct set of runs present. The percentile method is
    used because it is defined for samples with all values equal (BCa is not), which curves often contain.

    Args:
      values: (n_runs, g) values, NaN where a run has no value.
      confidence: two-sided confidence level, e.g. 0.99.
      n_resamples: bootstrap resamples.
      seed: seeds numpy's default_rng; the same seed and values give the same intervals.

    Returns:
      ColumnsCI of (g,) arrays.

    Raises:
      ValueError: if values is not 2-D or confidence is not in (0, 1).
    """
    values = np.asarray(values, dtype=float)
    if values.ndim != 2:
        raise ValueError(f"values must be 2-D (n_runs, g), got shape {values.shape}")
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must lie in (0, 1), got {confidence}")
    present = ~np.isnan(values)
    n = present.sum(axis=0)
    mean = np.full(values.shape[1], np.nan)
    low, high = mean.copy(), mean.copy()
    masks, column_group = np.unique(present.T, axis=0, return_inverse=True)
    rng = np.random.default_rng(seed)
    for group, rows in enumerate(masks):
        if rows.sum() == 0:
            continue
        columns = np.flatnonzero(column_group.ravel() == group)
        sample = values[np.ix_(rows, columns)]
        mean[columns] = sample.mean(axis=0)
        if rows.sum() < 2:
            continue
        batch = max(1, _MAX_RESAMPLED_VALUES // sample.size)
        result = stats.bootstrap((sample,), np.mean, axis=0, confidence_level=confidence, n_resamples=n_resamples,
                                 method="percentile", batch=batch, rng=rng)
        low[columns] = result.confidence_interval.low
        high[columns] = result.confidence_interval.high
        constant = np.all(sample == sample[0], axis=0)  # an exact interval, free of rounding in the mean
        low[columns[constant]] = high[columns[constant]] = sample[0, constant]
    return ColumnsCI(mean, low, high, n)


def mean_ci(values, confidence: float = CONFIDENCE, n_resamples: int = N_RESAMPLES, seed: int = 0) -> MeanCI:
    """Mean and percentile-bootstrap CI of the mean of one sample, ignoring NaN (see mean_ci_columns).

    Args:
      values: (n,) sample values.

    Returns:
      MeanCI; NaN mean for an empty sample, NaN interval for fewer than two values.
    """
    values = np.asarray(values, dtype=float).ravel()
    columns = mean_ci_columns(values[:, None], confidence, n_resamples, seed)
    return MeanCI(float(columns.mean[0]), float(columns.low[0]), float(columns.high[0]), int(columns.n[0]))


@dataclass(frozen=True)
class RankSum:
    """A two-sided Wilcoxon-Mann-Whitney rank-sum test of samples a and b.

    Attributes:
      u: U of sample a: the number of pairs (a_i, b_j) with a_i > b_j, ties counting one half.
      p: two-sided p-value (scipy's default method: exact for small samples without ties, else normal
        approximation with continuity correction).
      n_a, n_b: sample sizes used (NaN removed).
    """

    u: float
    p: float
    n_a: int
    n_b: int


def rank_sum(a, b) -> RankSum:
    """Two-sided Mann-Whitney U test (scipy.stats.mannwhitneyu) of a against b, ignoring NaN.

    Returns:
      RankSum; u and p are NaN if either sample is empty.
    """
    a, b = _clean(a), _clean(b)
    if len(a) == 0 or len(b) == 0:
        return RankSum(np.nan, np.nan, len(a), len(b))
    result = stats.mannwhitneyu(a, b, alternative="two-sided")
    return RankSum(float(result.statistic), float(result.pvalue), len(a), len(b))


def bonferroni(p, n_comparisons: int):
    """Bonferroni-corrected p-value(s): min(1, p * n_comparisons); NaN stays NaN.

    Args:
      p: a p-value or an array of them.
      n_comparisons: the family size (the paper: 9, one per damage scenario).

    Raises:
      ValueError: if n_comparisons < 1.
    """
    if n_comparisons < 1:
        raise ValueError(f"n_comparisons must be >= 1, got {n_comparisons}")
    corrected = np.minimum(1.0, np.asarray(p, dtype=float) * n_comparisons)
    return float(corrected) if corrected.ndim == 0 else corrected


def rank_biserial(test: RankSum) -> float:
    """Rank-biserial correlation 2 U / (n_a n_b) - 1, in [-1, 1]: +1 when every a beats every b; NaN if empty."""
    if test.n_a == 0 or test.n_b == 0:
        return np.nan
    return 2.0 * test.u / (test.n_a * test.n_b) - 1.0


def hodges_lehmann(a, b) -> float:
    """Hodges-Lehmann shift of a over b: the median of all differences a_i - b_j (units of the samples); NaN if
    either sample is empty."""
    a, b = _clean(a), _clean(b)
    if len(a) == 0 or len(b) == 0:
        return np.nan
    return float(np.median(a[:, None] - b[None, :]))


@dataclass(frozen=True)
class Comparison:
    """Sample a against sample b, as the paper compares shapeshifting with controller readaptation.

    Attributes:
      names: (name of a, name of b), e.g. ("shape", "control").
      test: the rank-sum test.
      p_corrected: Bonferroni-corrected p.
      rank_biserial: effect size in [-1, 1], positive when a tends to be larger.
      shift: Hodges-Lehmann shift of a over b.
      winner: names[0] or names[1] when p_corrected < alpha (the one with the larger values), "neither" when not
        significant, "n/a" when a sample is empty.
    """

    names: tuple[str, str]
    test: RankSum
    p_corrected: float
    rank_biserial: float
    shift: float
    winner: str


def compare(a, b, names: tuple[str, str], n_comparisons: int, alpha: float = ALPHA) -> Comparison:
    """Rank-sum test of a against b with Bonferroni correction, effect sizes and the winner at alpha.

    Args:
      a, b: (n_a,), (n_b,) samples; NaN ignored.
      names: labels of a and b.
      n_comparisons: Bonferroni family size.
      alpha: significance level for the corrected p.

    Returns:
      Comparison (see its attributes).
    """
    test = rank_sum(a, b)
    p_corrected = bonferroni(test.p, n_comparisons)
    if np.isnan(test.p):
        winner = "n/a"
    elif p_corrected < alpha:  # significance implies U differs from its null mean n_a n_b / 2
        winner = names[0] if test.u > test.n_a * test.n_b / 2 else names[1]
    else:
        winner = "neither"
    return Comparison(tuple(names), test, p_corrected, rank_biserial(test), hodges_lehmann(a, b), winner)


def _clean(sample) -> np.ndarray:
    sample = np.asarray(sample, dtype=float).ravel()
    return sample[~np.isnan(sample)]
