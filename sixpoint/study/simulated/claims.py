"""The claims of Sec. VI-A re-judged under a noise reading on a rig.

Notebooks 03, 04 and 07 judge the paper's claims under independent uniform noise on the first
guess of the rig.  :func:`claim_verdicts` judges the same claims from one Monte Carlo of the
paper's whole experiment (:func:`sixpoint.study.simulated.protocol.simulate`) under any reading on
any rig, so that each verdict can be stated under the reading the evidence supports beside
independent noise; :func:`claims_table` puts several readings side by side.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

from ...error_model import invariant_jacobian
from .experiments import NOISE_LEVELS, TABLE_I_TRIPLETS, ground_truth
from .noise_readings import TABLE_NOISE_TRIPLETS, noise_covariance
from .protocol import Reading, simulate, views_at

__all__ = ["CLAIMS", "claim_verdicts", "claims_table"]

#: The claims judged, in the paper's words, with where they stand.
CLAIMS = {
    "graceful": "Tables III-V: degradation with increasing pixel noise is graceful up to +-5.5 px "
                "(Sec. VI-A.3)",
    "true_found": "The real (true) solution is always present among the solutions (Sec. VI-A.2)",
    "uniqueness": "For the first and third triplet the solutions are always multiple; for the "
                  "second always unique up to +-3.5 px (Sec. VI-A.3)",
    "triplets_alike": "Comparing Tables III, IV and V, the difference of the accuracy is not "
                      "significant (Sec. VI-A.4)",
    "distance_helps": "Table I's triplets are in increasing camera distance; accuracy slightly "
                      "improves with it (Sec. VI-A.4)",
    "first_order": "This project's first-order error model predicts the spread at +-0.5 px "
                   "(not a claim of the paper)",
}


def _relative_error(values):
    truth = ground_truth()
    return np.linalg.norm(values - truth, axis=-1) / np.linalg.norm(truth)


def claim_verdicts(views, reading: Reading, draws=1000, rng=3, rig_label=None) -> pd.DataFrame:
    """Each claim of :data:`CLAIMS` judged from ``draws`` realisations under ``reading`` on exact
    ``views`` (9, 6, 2) of a labelled rig (``rig_label``: scaled to the reading's image scale;
    None: the views as given).  One row per claim: ``claim``, ``holds`` and ``evidence``.

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import exact_views
    >>> table = claim_verdicts(exact_views(), Reading(), draws=20)
    >>> table["claim"].tolist() == list(CLAIMS)
    True
    """
    if rig_label is not None:
        views = views_at(views, rig_label, reading.fill)
    views = np.asarray(views, float)
    sample = simulate(views, reading, draws, rng)
    noise = sample["noise"]                                        # (n, 3, 6, 3)
    error = _relative_error(noise)                                 # (n, 3, 6)
    median = np.nanmedian(error, axis=0)                           # (3, 6)
    rows = []

    graceful = bool(np.all(np.diff(median, axis=1) > -0.25 * median[:, 1:])
                    and np.all(median[:, -1] < 0.1))
    rows.append(("graceful", graceful, "median relative error per level, Tables III-V: "
                 + "; ".join(f"{','.join(map(str, t))}: " + ", ".join(f"{v:.3g}" for v in m)
                             for t, m in zip(TABLE_NOISE_TRIPLETS, median))))

    within = np.concatenate([_relative_error(sample["one"]).ravel(), error.ravel()]) < 0.1
    share = float(np.mean(within))
    rows.append(("true_found", share == 1.0, f"share of the problems of Tables I, III-V with a "
                 f"real solution within 10 % of the truth: {share:.4f}"))

    unique = sample["noise_unique"].mean(axis=0)                   # (3, 6)
    up_to = np.array(NOISE_LEVELS) <= 3.5
    holds = bool(np.all(unique[0] <= 0.05) and np.all(unique[2] <= 0.05)
                 and np.all(unique[1][up_to] >= 0.95))
    rows.append(("uniqueness", holds, "share unique per level (1,2,3 | 4,5,6 | 7,8,9): "
                 + " | ".join(", ".join(f"{v:.2f}" for v in u) for u in unique)))

    at = NOISE_LEVELS.index(1.5)
    groups = [g[~np.isnan(g)] for g in error[:, :, at].T]
    statistic, p = stats.kruskal(*groups)
    rows.append(("triplets_alike", bool(p > 0.05), f"Kruskal-Wallis over the three triplets' "
                 f"relative errors at +-1.5 px: p = {p:.3g} (medians "
                 + ", ".join(f"{np.median(g):.3g}" for g in groups) + ")"))

    one = np.nanmedian(_relative_error(sample["one"]), axis=0)     # (7,)
    rho = stats.spearmanr(np.arange(len(TABLE_I_TRIPLETS)), one).statistic
    rows.append(("distance_helps", bool(rho < -0.3), f"Spearman rank correlation of Table I's "
                 f"order with the median relative error: {rho:.2f} (helps: below -0.3); "
                 "medians " + ", ".join(f"{v:.3g}" for v in one)))

    rows.append(("first_order", *_first_order(views, reading, sample)))
    return pd.DataFrame([{"claim": c, "holds": h, "evidence": e} for c, h, e in rows])


def _first_order(views, reading, sample, level=0.5):
    """Predicted against Monte Carlo robust sd at +-0.5 px on Tables III-V's triplets, the
    Monte Carlo from ``sample`` (:func:`sixpoint.study.simulated.protocol.simulate`)."""
    covariance = noise_covariance(reading.noise())
    at = NOISE_LEVELS.index(level)
    ratios = []
    for i, t in enumerate(TABLE_NOISE_TRIPLETS):
        J = invariant_jacobian(views[[v - 1 for v in t]], ground_truth())
        predicted = np.sqrt(np.diag(J @ covariance @ J.T)) * level
        values = sample["noise"][:, i, at]
        robust = 1.4826 * np.nanmedian(np.abs(values - np.nanmedian(values, axis=0)), axis=0)
        ratios.append(predicted / robust)
    ratios = np.array(ratios)
    holds = bool(reading.rounding == "none" and np.all(np.abs(np.log(ratios)) < np.log(1.25)))
    note = "" if reading.rounding == "none" else " (rounding is not in the model)"
    return holds, ("predicted / Monte Carlo robust sd at +-0.5 px (alpha, beta, gamma per "
                   "triplet): " + " | ".join(", ".join(f"{v:.2f}" for v in r) for r in ratios)
                   + f"; holds within 25 %{note}")


def claims_table(readings: dict, draws=1000, rng=3) -> pd.DataFrame:
    """:func:`claim_verdicts` of several readings side by side: ``readings`` maps a label to
    ``(rig views, rig label, Reading)``; one row per claim and label.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig_fit import load_rigs
    >>> rigs = load_rigs()
    >>> t = claims_table({"plain": (rigs["in_view"], "in_view", Reading())}, draws=10)
    >>> t.columns.tolist()
    ['claim', 'reading', 'holds', 'evidence']
    """
    frames = []
    for label, (views, rig_label, reading) in readings.items():
        frame = claim_verdicts(views, reading, draws, rng, rig_label)
        frames.append(frame.assign(reading=label)[["claim", "reading", "holds", "evidence"]])
    return pd.concat(frames, ignore_index=True)
