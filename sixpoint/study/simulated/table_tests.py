"""A printed table's own tests, statistic by statistic: the statistic on the printed numbers,
the same statistic over a reading's realisations (median and central 95 % band), and the p the
crossed search wrote for the reading.

The tests are fingerprints of :mod:`.protocol.fingerprints`; the caller names a table's (the
report's :data:`sixpoint.study.summary.TABLE_TESTS`).  The reading's realisations are those of
the crossed search (:data:`~.protocol.search.SEARCH_DRAWS` realisations, seed
:data:`~.protocol.search.SEARCH_SEED`), simulated again here, so that the p recomputed from
them is the p in ``figures/noise_readings.csv`` (a test checks it).
"""

from __future__ import annotations

import functools

import numpy as np
import pandas as pd

__all__ = ["STATISTICS", "ONE_SIDED", "smallest_p", "plain_sample", "statistics",
           "table_tests"]

#: Each fingerprint as the layout shows it: what the number is, and whether it is shown as
#: 10 to the fingerprint (the fingerprint is a log10) or as it is (a log-likelihood).
STATISTICS = {
    "spread_I": ("geometric mean of Table I's sigma/mean", True),
    "offset_I": ("distance of Table I's mean from the truth, relative to the truth", True),
    "agreement_II": ("geometric mean sd of Table II's four true roots", True),
    "counts_II": ("log-likelihood of the root counts 3, 1, 3, 1", False),
    "linearity_III_IV": ("mean 1 - R^2 of d = b k through the origin, Tables III and IV's six "
                         "series", True),
    "linearity_V": ("mean 1 - R^2 of d = b k through the origin, Table V's three series", True),
    "magnitude_III_V": ("geometric mean |computed - truth| over the 54 entries of Tables III-V",
                        True),
}
#: Tests whose p counts one tail, the realisations at most as likely as the paper (a pattern's
#: log-likelihood); the others count both tails.
ONE_SIDED = ("counts_II", "asterisks")


def smallest_p(test, draws) -> float:
    """The smallest p ``draws`` realisations allow: 2 / (draws + 1) for a two-sided test, 1 /
    (draws + 1) for a one-sided one (:data:`ONE_SIDED`).

    Examples
    --------
    >>> round(smallest_p("spread_I", 100), 4), round(smallest_p("counts_II", 100), 4)
    (0.0198, 0.0099)
    """
    return (1.0 if test in ONE_SIDED else 2.0) / (draws + 1)


def _row_key(row) -> tuple:
    return tuple(sorted(row.items()))


def plain_sample(row, draws=None, rng=None) -> dict:
    """The realisations of the reading ``row`` (the search's factor -> level, ``rig``
    included; e.g. :data:`sixpoint.study.summary.PLAIN_ROW`) as the crossed search drew them
    (default its draws and seed), from :func:`~.protocol.simulate`.

    Examples
    --------
    >>> row = {"rig": "guess_60cm", "distribution": "uniform", "width": "half-width",
    ...        "views": "independent", "levels": "scaled", "rounding": "none", "points": "all",
    ...        "fill": 1.0}
    >>> plain_sample(row, draws=5)["one"].shape
    (5, 7, 3)
    """
    return _sample(_row_key(row), draws, rng)


@functools.cache
def _sample(key, draws, rng):
    from .protocol import Reading, simulate, views_at
    from .protocol.search import SEARCH_DRAWS, SEARCH_SEED
    from .rig import load_rigs
    row = dict(key)
    factors = [row[f] for f in ("distribution", "width", "views", "levels", "rounding",
                                "points", "fill")]
    rig = row["rig"]
    views = views_at(load_rigs()[rig], rig, row["fill"])
    return simulate(views, Reading(*factors), SEARCH_DRAWS if draws is None else draws,
                    SEARCH_SEED if rng is None else rng)


def statistics(sample) -> tuple:
    """``(printed, realisations)``: each fingerprint of :data:`STATISTICS` on the printed
    tables (float) and on every realisation of ``sample`` (:func:`~.protocol.simulate`) (draws,),
    as the tests compute them (log10 where :data:`STATISTICS` says so).

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import exact_views
    >>> from sixpoint.study.simulated.protocol import Reading, simulate
    >>> printed, values = statistics(simulate(exact_views(), Reading(), draws=5))
    >>> round(10 ** printed["spread_I"], 5), values["counts_II"].shape
    (0.00827, (5,))
    """
    from .protocol.fingerprints import _statistics, paper_fingerprints
    from .protocol.pvalues import pattern_logliks
    printed = {k: v for k, v in paper_fingerprints().items() if k in STATISTICS}
    values = {k: np.asarray(v, float) for k, v in _statistics(sample).items() if k in STATISTICS}
    own, observed = pattern_logliks(sample)["counts_II"]
    printed["counts_II"], values["counts_II"] = observed, np.asarray(own, float)
    return printed, values


def _two_digits(values):
    """Median, 2.5 % and 97.5 % points of ``values`` (NaN left out), each to two significant
    digits (the digits 100 realisations determine).

    >>> _two_digits(np.append(np.linspace(0.0, 1000.0, 1001), np.nan))
    (500.0, 25.0, 980.0)
    """
    finite = np.asarray(values, float)
    finite = finite[np.isfinite(finite)]
    if finite.size == 0:
        return np.nan, np.nan, np.nan
    median, low, high = np.percentile(finite, [50, 2.5, 97.5])
    return tuple(float(f"{v:.2g}") for v in (median, low, high))


def _shown(test, value):
    return 10.0 ** value if STATISTICS[test][1] else value


def _row_of(table, row):
    """The one row of ``table`` with every level of ``row`` (factor -> level), or None."""
    mask = np.ones(len(table), bool)
    for key, value in row.items():
        mask &= (table[key] == value).to_numpy()
    return table[mask].iloc[0] if mask.sum() == 1 else None


def table_tests(tests, row, search=None, rerun=None, sample=None) -> pd.DataFrame:
    """One table's own tests under the reading ``row``: one row per test of ``tests``.

    Parameters
    ----------
    tests : dict
        Column of the search (``p_spread_I``, ...) -> the report's words for it (one table's
        entry of :data:`sixpoint.study.summary.TABLE_TESTS`).
    row : dict
        The reading, as factor -> level with ``rig`` (:data:`sixpoint.study.summary.PLAIN_ROW`).
    search, rerun : pandas.DataFrame, optional
        The crossed search (``figures/noise_readings.csv``) and its rerun
        (``noise_confidence.csv``); read from ``figures/`` when omitted.
    sample : dict, optional
        The reading's realisations (default :func:`plain_sample` of ``row``).

    Returns
    -------
    pandas.DataFrame
        ``test`` (the column of the search), ``words``, ``statistic`` (what it is),
        ``printed`` (on the printed numbers), ``median``, ``low``, ``high`` (over the
        reading's realisations), ``p`` and ``draws`` (the search's p for the reading and its
        realisations), ``smallest`` (the smallest p they allow), ``recomputed`` (the p of the
        realisations simulated here), ``p_rerun`` and ``draws_rerun`` (the rerun's, NaN where
        the reading was not judged again) and ``fails`` (the last look's p below 0.05: the
        rerun's where there is one).

    Raises
    ------
    ValueError
        A test is not one of :data:`STATISTICS`, or the search holds the reading not once.

    Examples
    --------
    >>> table_tests({"p_all": "all of them"}, {})
    Traceback (most recent call last):
    ...
    ValueError: `tests` must be p_ and a fingerprint of STATISTICS, got ['p_all']
    """
    from .protocol import ALPHA, load_search
    from .protocol.confidence import CONFIDENCE_FILE
    from .protocol.pvalues import two_sided_p
    if not all(c.removeprefix("p_") in STATISTICS for c in tests):
        raise ValueError(f"`tests` must be p_ and a fingerprint of STATISTICS, got "
                         f"{list(tests)}")
    search = load_search() if search is None else search
    if rerun is None:
        try:
            rerun = load_search(name=CONFIDENCE_FILE)
        except FileNotFoundError:
            rerun = None
    reading = _row_of(search, row)
    if reading is None:
        raise ValueError("`search` must hold the reading `row` once")
    again = _row_of(rerun, row) if rerun is not None else None
    sample = plain_sample(row) if sample is None else sample
    printed, values = statistics(sample)
    draws = len(sample["one"])
    records = []
    for column, words in tests.items():
        test = column.removeprefix("p_")
        shown = _shown(test, values[test])
        median, low, high = _two_digits(shown)
        recomputed = (two_sided_p(values[test], printed[test]) if test not in ONE_SIDED else
                      float((np.sum(values[test] <= printed[test]) + 1) / (draws + 1)))
        p = float(reading[column])
        records.append({
            "test": column, "words": words, "statistic": STATISTICS[test][0],
            "printed": float(f"{_shown(test, printed[test]):.3g}"), "median": median,
            "low": low, "high": high, "p": p, "draws": draws,
            "smallest": smallest_p(test, draws), "recomputed": recomputed,
            "p_rerun": float(again[column]) if again is not None else np.nan,
            "draws_rerun": int(again["draws"]) if again is not None else np.nan,
            "fails": bool((float(again[column]) if again is not None else p) < ALPHA)})
    return pd.DataFrame.from_records(records)
