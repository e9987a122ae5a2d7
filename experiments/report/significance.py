"""The statistics of the claims check and the tables, all from scipy: one-sided tests, Holm's
correction, Wilson intervals, Student t intervals, and Hodges-Lehmann ratios; Newcombe's interval
of a difference of success rates from statsmodels.

Censoring: a trial that found no solution within its budget has an unknown time beyond the
budget, so it ranks as +inf (slower than every solved trial); never are times compared over
solved runs alone. The same holds for cost: a run without a path ranks behind every path."""

import math

import numpy as np
from scipy import stats
from statsmodels.stats.proportion import confint_proportions_2indep

ALPHA = 0.05     # one-sided, after Holm's correction over both directions of every cell of a report
MIN_TRIALS = 10  # per arm; fewer gives "inconclusive (too few trials)"


def wilson95(solved, runs):
    """95 % Wilson score interval of a success rate, as (low, high); nan for no runs."""
    if runs == 0:
        return (math.nan, math.nan)
    ci = stats.binomtest(solved, runs).proportion_ci(confidence_level=0.95, method="wilson")
    return (ci.low, ci.high)


def success_difference(solved_a, runs_a, solved_b, runs_b):
    """a's success rate minus b's, as (estimate, low, high): Newcombe's hybrid score interval
    (95 %), which stays inside [-1, 1] and is sound at 0 and 100 %; nan for an empty arm."""
    if runs_a == 0 or runs_b == 0:
        return (math.nan, math.nan, math.nan)
    low, high = confint_proportions_2indep(solved_a, runs_a, solved_b, runs_b, method="newcomb", compare="diff")
    return (solved_a / runs_a - solved_b / runs_b, float(low), float(high))


def mean_ci95(values):
    """Half-width of the 95 % Student t interval of the mean; nan below two values."""
    n = len(values)
    if n < 2:
        return math.nan
    return stats.t.ppf(0.975, n - 1) * stats.tstd(values) / math.sqrt(n)


def censored(values_or_none):
    """Solved values as they are, unsolved (None) as +inf."""
    return [math.inf if v is None else v for v in values_or_none]


def less_p(a, b):
    """One-sided Mann-Whitney U p-value for "a tends to be smaller than b" (inf allowed)."""
    if all(math.isinf(x) for x in a + b):
        return 1.0
    # inf ties with inf and ranks above every finite value, as censoring wants.
    big = 1e300
    return float(stats.mannwhitneyu([min(x, big) for x in a], [min(x, big) for x in b],
                                    alternative="less", method="auto").pvalue)


def success_greater_p(solved_a, runs_a, solved_b, runs_b):
    """One-sided Fisher exact p-value for "a's success rate exceeds b's"."""
    table = [[solved_a, runs_a - solved_a], [solved_b, runs_b - solved_b]]
    return float(stats.fisher_exact(table, alternative="greater")[1])


def rate_below_p(solved, runs, threshold):
    """One-sided exact binomial p-value for "the success rate is below threshold"."""
    return float(stats.binomtest(solved, runs, threshold, alternative="less").pvalue)


def rate_above_p(solved, runs, threshold):
    return float(stats.binomtest(solved, runs, threshold, alternative="greater").pvalue)


def holm(pvalues):
    """Holm's step-down adjusted p-values, in the input order."""
    order = sorted(range(len(pvalues)), key=lambda i: pvalues[i])
    adjusted = [1.0] * len(pvalues)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(pvalues) - rank) * pvalues[i]))
        adjusted[i] = running
    return adjusted


def hodges_lehmann_ratio(a, b):
    """How many times b's values a's are, as (estimate, low, high): the Hodges-Lehmann shift of
    the log values (the median of all pairwise log ratios) and its 95 % interval, the order
    statistics the Mann-Whitney test's normal approximation puts at the 2.5 % and 97.5 % points
    (Moses' interval). +inf values (unsolved runs) stay +inf, so a ratio against one is 0 and a
    ratio of two is 1 (a tie); nan for an empty arm."""
    if not a or not b:
        return (math.nan, math.nan, math.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        log_a = np.log(np.asarray(a, dtype=float))
        log_b = np.log(np.asarray(b, dtype=float))
        d = (log_a[:, None] - log_b[None, :]).ravel()
    d[np.isnan(d)] = 0.0  # inf - inf: two unsolved runs tie
    d.sort()
    n, m = len(a), len(b)
    # Moses: the bounds are the C-th smallest and C-th largest differences (1-based), C the
    # Mann-Whitney count at the 2.5 % point.
    k = math.floor(n * m / 2.0 - stats.norm.ppf(0.975) * math.sqrt(n * m * (n + m + 1) / 12.0))
    low, high = (d[k - 1], d[n * m - k]) if k >= 1 else (-math.inf, math.inf)
    return tuple(float(np.exp(x)) for x in (np.median(d), low, high))


def cmh_greater_p(tables):
    """One-sided Cochran-Mantel-Haenszel p-value for "a's success rate exceeds b's" over strata
    (worlds), each (solved_a, runs_a, solved_b, runs_b): the sum of a's successes against its
    expectation given each stratum's margins, normal approximation. 1.0 when no stratum varies."""
    excess, variance = 0.0, 0.0
    for solved_a, runs_a, solved_b, runs_b in tables:
        n = runs_a + runs_b
        solved = solved_a + solved_b
        if n < 2:
            continue
        excess += solved_a - runs_a * solved / n
        variance += runs_a * runs_b * solved * (n - solved) / (n * n * (n - 1))
    if variance <= 0.0:
        return 1.0
    return float(stats.norm.sf(excess / math.sqrt(variance)))


def stratified_less_p(strata):
    """One-sided van Elteren p-value for "a tends to be smaller than b" over strata (worlds),
    each (a values, b values), inf allowed (censored): per stratum the Mann-Whitney count of
    pairs a < b (ties 1/2) against its null mean and tie-corrected variance, weighted by
    1 / (n + 1), normal approximation. 1.0 when no stratum has variance."""
    excess, variance = 0.0, 0.0
    for a, b in strata:
        n_a, n_b = len(a), len(b)
        n = n_a + n_b
        if n_a == 0 or n_b == 0 or n < 2:
            continue
        ranks = stats.rankdata([min(x, 1e300) for x in a + b])
        u_less = n_a * n_b + n_a * (n_a + 1) / 2.0 - float(sum(ranks[:n_a]))  # pairs a < b, ties 1/2
        _, counts = np.unique(ranks, return_counts=True)
        ties = float(sum(t ** 3 - t for t in counts))
        var = n_a * n_b / 12.0 * ((n + 1) - ties / (n * (n - 1)))
        weight = 1.0 / (n + 1)
        excess += weight * (u_less - n_a * n_b / 2.0)
        variance += weight * weight * var
    if variance <= 0.0:
        return 1.0
    return float(stats.norm.sf(excess / math.sqrt(variance)))
