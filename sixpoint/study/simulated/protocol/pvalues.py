"""The Monte Carlo tests of a reading: each fingerprint's p = (r + 1) / (n + 1), and a set's
p-values combined by their smallest, calibrated by the same Monte Carlo (:func:`combined_p`).

Each test can reject a reading too quiet as well as one too noisy, but they count their tails
differently, so their floors on n realisations differ (:data:`P_FLOORS`):

- the six statistics of a number (``p_linearity_III_IV``, ``p_spread_I``, ``p_offset_I``,
  ``p_magnitude_III_V``, ``p_linearity_V``, ``p_agreement_II``) are two-sided,
  2 min(P(X <= x), P(X >= x)) with each tail (r + 1) / (n + 1) (:func:`two_sided_p`): their
  floor is 2 / (n + 1), 0.0198 on 100 realisations, 0.0066 on 300, 0.0020 on 1000;
- the two patterns (``p_asterisks``, ``p_counts_II``) are judged by their likelihood: the share
  of realisations at most as likely as the paper's pattern, (r + 1) / (n + 1), one tail of the
  likelihood, which a pattern too regular or too irregular both reach: floor 1 / (n + 1),
  0.0099 on 100, 0.0033 on 300, 0.0010 on 1000;
- the combined p (``p_selection``, ``p_validation``, ``p_all``) is the share of realisations
  whose own smallest p is at most the paper's, (r + 1) / (n + 1): floor 1 / (n + 1).
"""

from __future__ import annotations

import numpy as np

from .fingerprints import (FINGERPRINTS, SELECTION, VALIDATION, _asterisk_mask, _printed_tables,
                           _statistics, paper_fingerprints)

__all__ = ["two_sided_p", "combined_p", "judge_reading", "P_FLOORS", "p_floor"]

#: Each p column's smallest value on n realisations, as (count of the paper itself) / (n + 1).
P_FLOORS = {**{f"p_{name}": 2 for name in ("linearity_III_IV", "spread_I", "offset_I",
                                           "magnitude_III_V", "linearity_V", "agreement_II")},
            **{f"p_{name}": 1 for name in ("asterisks", "counts_II", "selection", "validation",
                                           "all")}}


def p_floor(column: str, draws: int) -> float:
    """The smallest p the test of ``column`` (a p column of the search) reaches on ``draws``
    realisations: 2 / (draws + 1) for the two-sided statistics, 1 / (draws + 1) for the
    patterns and the combined p (:data:`P_FLOORS`).

    Raises
    ------
    ValueError
        ``column`` is not a p column of the search.

    Examples
    --------
    >>> round(p_floor("p_spread_I", 100), 4), round(p_floor("p_all", 100), 4)
    (0.0198, 0.0099)
    >>> round(p_floor("p_spread_I", 300), 4)
    0.0066
    """
    if column not in P_FLOORS:
        raise ValueError(f"`column` must be one of {list(P_FLOORS)}, got {column!r}")
    return P_FLOORS[column] / (draws + 1)


def two_sided_p(sample, observed) -> float:
    """Monte Carlo two-sided p-value: ``min(1, 2 min(P(X <= x), P(X >= x)))`` with each tail
    counted as (r + 1) / (n + 1).  A realisation whose value is NaN (no real solution where the
    fingerprint needs one, unlike the paper) stays in n but is never counted as extreme.

    Examples
    --------
    >>> two_sided_p(np.arange(99.0), 98.0)        # the largest of 100: 2 * 2 / 100
    0.04
    >>> two_sided_p(np.arange(99.0), 49.0)
    1.0
    >>> two_sided_p(np.full(99, np.nan), 0.0)     # no realisation like the paper
    0.02
    """
    sample = np.asarray(sample, float)
    n = len(sample)
    low = (np.sum(sample <= observed) + 1) / (n + 1)
    high = (np.sum(sample >= observed) + 1) / (n + 1)
    return float(min(1.0, 2 * min(low, high)))


def _own_two_sided(sample):
    """Each realisation's two-sided p against the others (n,) by the same rule; NaN where its
    own value is NaN."""
    sample = np.asarray(sample, float)
    n = len(sample)
    finite = ~np.isnan(sample)
    values = np.sort(sample[finite])
    p = np.full(sample.shape, np.nan)
    x = sample[finite]
    low = np.searchsorted(values, x, side="right") / n                  # itself counts as +1
    high = (len(values) - np.searchsorted(values, x, side="left")) / n
    p[finite] = np.minimum(1.0, 2 * np.minimum(low, high))
    return p


def pattern_logliks(sample, printed=None) -> dict:
    """The two patterns' log-likelihoods, ``name -> (per realisation (draws,), printed)``: the
    asterisks of Tables I (its rows with consistent asterisks) and III-V, and Table II's root
    counts, each judged against the realisations of ``sample`` (:func:`~.readings.simulate`);
    ``printed`` defaults to the printed tables.

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import exact_views
    >>> from sixpoint.study.simulated.protocol import Reading, simulate
    >>> own, observed = pattern_logliks(simulate(exact_views(), Reading(), draws=5))["asterisks"]
    >>> own.shape
    (5,)
    """
    printed = _printed_tables() if printed is None else printed
    consistent, _, _ = _asterisk_mask()
    pattern = np.concatenate([sample["one_unique"][:, consistent],
                              sample["noise_unique"].reshape(len(sample["one"]), -1)], axis=1)
    observed = np.concatenate([printed["one_unique"][consistent], printed["noise_unique"].ravel()])
    return {"asterisks": _pattern_loglik(pattern.astype(int), observed.astype(int)),
            "counts_II": _pattern_loglik(sample["two_counts"], printed["two_counts"])}


def _pattern_loglik(sample, observed):
    """Log-likelihood of each realisation's pattern (n, J) of categorical entries and of the
    observed pattern (J,), under the realisations' own frequencies (add-half smoothing)."""
    sample, observed = np.asarray(sample), np.asarray(observed)
    n, J = sample.shape
    categories = np.unique(np.concatenate([sample.ravel(), observed]))
    frequency = np.stack([(np.sum(sample == c, axis=0) + 0.5) / (n + 0.5 * len(categories))
                          for c in categories])                          # (C, J)
    log_frequency = np.log(frequency)
    own = log_frequency[np.searchsorted(categories, sample), np.arange(J)].sum(axis=1)
    paper = log_frequency[np.searchsorted(categories, observed), np.arange(J)].sum()
    return own, float(paper)


def _pattern_p(own, observed):
    """p = (#{realisations at most as likely as the paper} + 1) / (n + 1), and each
    realisation's own p against the others."""
    n = len(own)
    p = (np.sum(own <= observed) + 1) / (n + 1)
    ranks = np.searchsorted(np.sort(own), own, side="right") / n
    return float(p), ranks


def combined_p(own_p, observed_p) -> float:
    """The smallest of a set's p-values, calibrated by the Monte Carlo: the share (r + 1) / (n + 1)
    of realisations whose own smallest p (``own_p`` (n, F), each against the others) is at
    most the paper's (``observed_p`` (F,)); a realisation with a NaN p is never counted.

    Examples
    --------
    >>> own = np.array([[0.5, 0.9], [0.02, 0.6], [0.8, 0.04], [0.3, np.nan]])
    >>> combined_p(own, [0.04, 0.7])          # realisations 2 and 3 as extreme: 3 / 5
    0.6
    """
    own = np.asarray(own_p, float)
    counted = ~np.isnan(own).any(axis=1)
    smallest = own[counted].min(axis=1) if counted.any() else np.array([])
    observed = float(np.min(observed_p))
    return float((np.sum(smallest <= observed) + 1) / (len(own) + 1))


def judge_reading(sample: dict) -> dict:
    """Every fingerprint's two-sided p of the printed tables against ``sample``
    (:func:`simulate`), the two sets' calibrated combined p and that of all fingerprints together
    (``p_all``), and the Monte Carlo median of the
    magnitude ratio (printed |d| against simulated, geometric mean over Tables III-V).

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import exact_views
    >>> from sixpoint.study.simulated.protocol import Reading, simulate
    >>> result = judge_reading(simulate(exact_views(), Reading(), draws=20))
    >>> sorted(k for k in result if k.startswith("p_"))[:3]
    ['p_agreement_II', 'p_all', 'p_asterisks']
    """
    paper = paper_fingerprints()
    printed = _printed_tables()
    statistics = _statistics(sample)
    p, own = {}, {}
    for name, values in statistics.items():
        p[name] = two_sided_p(values, paper[name])
        own[name] = _own_two_sided(values)
    for name, (own_ll, observed_ll) in pattern_logliks(sample, printed).items():
        p[name], own[name] = _pattern_p(own_ll, observed_ll)
    result = {f"p_{name}": p[name] for name in FINGERPRINTS}
    for label, names in (("selection", SELECTION), ("validation", VALIDATION),
                         ("all", tuple(FINGERPRINTS))):
        result[f"p_{label}"] = combined_p(np.column_stack([own[n] for n in names]),
                                          [p[n] for n in names])
    magnitude = statistics["magnitude_III_V"]
    result["magnitude_ratio"] = (float(10 ** (np.nanmedian(magnitude) - paper["magnitude_III_V"]))
                                 if (~np.isnan(magnitude)).any() else float("nan"))
    result["missing"] = float(np.mean(np.isnan(sample["noise"]).any(axis=(1, 2, 3))))
    return result
