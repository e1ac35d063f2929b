"""Fingerprints of the printed Tables I-V (:data:`FINGERPRINTS`): statistics that a reading's
Monte Carlo must reproduce, computed alike on the printed tables and on each realisation, in
two sets: the *selection* set (Tables I, III and IV) and the *validation* set (Tables II and V
and the asterisks)."""

from __future__ import annotations

import functools

import numpy as np

from ...paper_tables import NOISE_LEVELS, TABLE_II_TRIPLETS, load_paper_table
from .readings import _truth

__all__ = ["paper_fingerprints", "FINGERPRINTS", "SELECTION", "VALIDATION"]

#: Each fingerprint of the printed tables, its set, and what it measures.
FINGERPRINTS = {
    "linearity_III_IV": ("selection", "log10 of the mean (1 - R^2) of d = b k through the origin, "
                         "Tables III-IV's six series"),
    "spread_I": ("selection", "log10 of the geometric mean of Table I's sigma/mean"),
    "offset_I": ("selection", "log10 of the relative distance of Table I's mean from the truth"),
    "magnitude_III_V": ("selection", "log10 of the geometric mean |computed - truth| over the 54 "
                        "entries of Tables III-V"),
    "linearity_V": ("validation", "log10 of the mean (1 - R^2), Table V's three series"),
    "agreement_II": ("validation", "log10 of the geometric mean sd of Table II's four true roots"),
    "asterisks": ("validation", "the printed unique/multiple pattern of Tables I, III-V "
                  "(its Monte Carlo log-likelihood)"),
    "counts_II": ("validation", "Table II's numbers of real roots 3, 1, 3, 1 (log-likelihood)"),
}
SELECTION = tuple(k for k, (s, _) in FINGERPRINTS.items() if s == "selection")
VALIDATION = tuple(k for k, (s, _) in FINGERPRINTS.items() if s == "validation")


def _log_nonlinearity(deviation):
    """log10 of the mean (1 - R^2) of ``d = b k`` over the series (..., series, levels)."""
    k = np.asarray(NOISE_LEVELS, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        squares = np.sum(deviation ** 2, axis=-1)
        r2 = (deviation @ k) ** 2 / ((k @ k) * squares)
        r2 = np.where(squares < len(k) * _FLOOR ** 2, 1.0, r2)    # exact to rounding: linear
        return np.log10(np.mean(np.clip(1 - r2, 1e-12, None), axis=-1))


@functools.cache
def _asterisk_mask():
    """Which entries of Table I (rows with consistent asterisks) carry an asterisk, and those
    of Tables III-V: (7,) valid mask, (7,) printed, (3, 6) printed."""
    one = load_paper_table(1).iloc[:7]
    marks = one[["unique_alpha", "unique_beta", "unique_gamma"]].astype(bool).to_numpy()
    consistent = marks.all(axis=1) | ~marks.any(axis=1)
    noise = np.stack([load_paper_table(n)["unique"].astype(bool).to_numpy() for n in (3, 4, 5)])
    return consistent, marks.all(axis=1), noise


@functools.cache
def _printed_tables():
    names = ["alpha", "beta", "gamma"]
    one = load_paper_table(1).iloc[:7][names].astype(float).to_numpy()
    two_table = load_paper_table(2)
    two = two_table.loc[[1, 3, 5, 7], names].astype(float).to_numpy()     # bold in the paper
    counts = np.array([np.sum(two_table["triplet"] == ",".join(map(str, t)))
                       for t in TABLE_II_TRIPLETS])
    noise = np.stack([load_paper_table(n)[names].astype(float).to_numpy() for n in (3, 4, 5)])
    consistent, one_unique, noise_unique = _asterisk_mask()
    return {"one": one, "one_unique": one_unique, "two": two, "two_counts": counts,
            "noise": noise, "noise_unique": noise_unique}


#: Deviations and spreads below this are taken as this: a realisation whose noise cancels
#: exactly (discrete readings can leave a problem unperturbed) is exact to rounding, and the
#: logarithm of a rounding error is no fingerprint (it differs from one machine to another).
_FLOOR = 1e-9


def _log10(x):
    return np.log10(np.maximum(x, _FLOOR))


def _statistics(tables) -> dict:
    """The continuous fingerprints of one or many realisations (leading axes kept)."""
    truth = _truth()
    one, two, noise = (np.asarray(tables[k], float) for k in ("one", "two", "noise"))
    deviation = noise - truth                                            # (..., 3, 6, 3)
    mean = one.mean(axis=-2)
    with np.errstate(divide="ignore", invalid="ignore"):
        spread = np.mean(_log10(np.abs(one.std(axis=-2, ddof=1) / mean)), axis=-1)
        offset = _log10(np.linalg.norm(mean - truth, axis=-1) / np.linalg.norm(truth))
        agreement = np.mean(_log10(two.std(axis=-2, ddof=1)), axis=-1)
        magnitude = np.mean(_log10(np.abs(deviation)), axis=(-3, -2, -1))
    series = np.swapaxes(deviation, -1, -2)                            # (..., 3, 3, 6)
    return {"linearity_III_IV": _log_nonlinearity(series[..., :2, :, :].reshape(
                series.shape[:-3] + (6, 6))),
            "spread_I": spread, "offset_I": offset, "magnitude_III_V": magnitude,
            "linearity_V": _log_nonlinearity(series[..., 2, :, :]),
            "agreement_II": agreement}


@functools.cache
def _paper_fingerprints() -> dict:
    return {k: float(v) for k, v in _statistics(_printed_tables()).items()}


def paper_fingerprints() -> dict:
    """The continuous fingerprints of the printed tables (:data:`FINGERPRINTS`).

    Examples
    --------
    >>> f = paper_fingerprints()
    >>> round(float(f["spread_I"]), 3), round(float(f["magnitude_III_V"]), 2)
    (-2.083, -1.97)
    """
    return dict(_paper_fingerprints())
