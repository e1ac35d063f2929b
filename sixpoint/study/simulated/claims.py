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
from .protocol import PLAIN as _PLAIN, Reading, simulate, views_at

__all__ = ["CLAIMS", "PAPER_PROBLEMS", "SHOWN", "NOTICED", "PRACTICAL", "claim_verdicts",
           "claims_table", "practical_verdicts", "set_verdicts", "set_row", "PLAIN",
           "combined_row"]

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
    >>> from sixpoint.study.simulated.rig import load_rigs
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


#: An experiment of the paper's size: the distinct problems of Tables I, III-V (Table I's rows
#: 1,2,3 and 4,5,6 are rows of Tables III and IV).
PAPER_PROBLEMS = len(TABLE_I_TRIPLETS) - 2 + len(TABLE_NOISE_TRIPLETS) * len(NOISE_LEVELS)
#: The criteria of practical size: a printed observation ("always", "never") is compatible with
#: a reading when an experiment of the paper's size shows it with probability at least
#: ``SHOWN``; two triplets' accuracies differ noticeably when their median relative errors
#: differ by more than a factor ``NOTICED``.
SHOWN, NOTICED = 0.05, 2.0
#: The claims judged with those criteria, each with its criterion in words.
PRACTICAL = {
    "graceful": "the median relative error grows with the level, by no more than a quarter "
                "backwards, and stays below 10 % at +-5.5 px",
    "true_found": f"an experiment of the paper's size ({PAPER_PROBLEMS} problems) finds a real "
                  f"solution within 10 % of the truth in every problem with probability at "
                  f"least {SHOWN}",
    "uniqueness": f"an experiment of the paper's size shows 1,2,3 and 7,8,9 multiple at every "
                  f"level and 4,5,6 unique up to +-3.5 px with probability at least {SHOWN}",
    "triplets_alike": f"the three triplets' median relative errors at +-1.5 px within a factor "
                      f"{NOTICED:g} (a difference a reader of Tables III-V would notice)",
    "distance_helps": "Spearman correlation of Table I's order with the median relative error "
                      "below -0.3",
}


def practical_verdicts(views, reading: Reading, draws=1000, rng=3, rig_label=None) -> dict:
    """Each claim of :data:`PRACTICAL` judged with its criterion of practical size from
    ``draws`` realisations of the whole experiment under ``reading`` (as :func:`claim_verdicts`):
    claim -> (holds, the number behind it).

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> result = practical_verdicts(load_rigs()["in_view"], Reading(), draws=20, rig_label="in_view")
    >>> sorted(result) == sorted(PRACTICAL)
    True
    """
    if rig_label is not None:
        views = views_at(views, rig_label, reading.fill)
    sample = simulate(np.asarray(views, float), reading, draws, rng)
    error = _relative_error(sample["noise"])                       # (n, 3, 6)
    median = np.nanmedian(error, axis=0)
    graceful = bool(np.all(np.diff(median, axis=1) > -0.25 * median[:, 1:])
                    and np.all(median[:, -1] < 0.1))
    one = _relative_error(sample["one"])                            # (n, 7)
    distinct = [i for i, t in enumerate(TABLE_I_TRIPLETS) if t not in TABLE_NOISE_TRIPLETS]
    found = np.concatenate([one[:, distinct], error.reshape(len(error), -1)], axis=1) < 0.1
    every = float(np.mean(np.all(found, axis=1)))
    unique = sample["noise_unique"]                                 # (n, 3, 6)
    up_to = np.array(NOISE_LEVELS) <= 3.5
    pattern = float(np.mean(~unique[:, 0].any(axis=1) & ~unique[:, 2].any(axis=1)
                            & unique[:, 1][:, up_to].all(axis=1)))
    at = NOISE_LEVELS.index(1.5)
    medians = np.nanmedian(error[:, :, at], axis=0)
    factor = float(np.max(medians) / np.min(medians))
    rho = float(stats.spearmanr(np.arange(len(TABLE_I_TRIPLETS)),
                                np.nanmedian(one, axis=0)).statistic)
    return {"graceful": (graceful, float(median[:, -1].max())),
            "true_found": (every >= SHOWN, every), "uniqueness": (pattern >= SHOWN, pattern),
            "triplets_alike": (factor <= NOTICED, factor),
            "distance_helps": (rho < -0.3, rho)}


def set_verdicts(readings: pd.DataFrame, rigs: dict, draws=1000, rng=3,
                 plain=None) -> pd.DataFrame:
    """Each claim of :data:`PRACTICAL` judged under every reading not ruled out (``readings``:
    rows of :func:`~.protocol.confidence_set` with a rig and every factor; those whose
    ``member`` is False sit on a rig outside the text) on its rig, and under the plain reading
    (``plain``: ``(rig label, Reading)``, default :data:`PLAIN`): one row per claim as
    :func:`set_row` writes it.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> members = pd.DataFrame([{"rig": "in_view", **Reading().factors()}])
    >>> table = set_verdicts(members, load_rigs(), draws=20)
    >>> table["claim"].tolist() == list(PRACTICAL), "plain reading" in table
    (True, True)
    """
    from .protocol import FACTORS
    results = [practical_verdicts(rigs[row["rig"]], Reading(*(row[f] for f in FACTORS)), draws,
                                  rng, row["rig"]) for _, row in readings.iterrows()]
    rig, reading = PLAIN if plain is None else plain
    plain_result = practical_verdicts(rigs[rig], reading, draws, rng, rig)
    members = (readings["member"].to_numpy(bool) if "member" in readings
               else np.ones(len(readings), bool))
    rows = []
    for claim, criterion in PRACTICAL.items():
        rows.append(set_row(claim, criterion, [r[claim][0] for r in results],
                            [r[claim][1] for r in results], rigs=readings["rig"].tolist(),
                            members=members, plain=plain_result[claim]))
    return pd.DataFrame.from_records(rows)


#: The plain reading of the text and its rig, judged beside the set (:data:`.protocol.PLAIN`).
PLAIN = _PLAIN


def _verdict(holds) -> str:
    """Which readings show the claim: "all" when every entry of ``holds`` does, "none" when
    none does, "some" when they disagree, "no reading" when there is no entry.  These are
    counts, not verdicts: a verdict reads only evidence fixed in advance
    (:func:`sixpoint.study.labels.claim_verdict`)."""
    if not len(holds):
        return "no reading"
    return "all" if holds.all() else "none" if not holds.any() else "some"


def set_row(claim, criterion, holds, numbers, rigs=None, members=None, plain=None) -> dict:
    """One claim's row of :func:`set_verdicts` from whether it holds under each reading not
    ruled out (``holds``) and the number behind it under each (``numbers``).

    ``members`` (default all) marks the readings on rigs inside the text; ``shown by`` says
    which of them show the claim: "all", "none" or "some".  With ``rigs`` (each reading's rig)
    the row also gives the same count without each rig whose standing is in doubt
    (:data:`.rig_standing.IN_DOUBT`), and with the readings on rigs outside the text added; with ``plain`` ((holds, number) under
    the plain reading) the claim's outcome there.

    Examples
    --------
    >>> set_row("c", "a criterion", [True, False], [0.2, 0.05])["shown by"]
    'some'
    >>> row = set_row("c", "a criterion", [True, False, False], [0.2, 0.05, 0.01],
    ...               rigs=["scan_best", "forensic_fit", "forensic_fit"],
    ...               members=[True, True, False], plain=(False, 0.003))
    >>> row["members it holds under"], row["without scan_best"], row["without forensic_fit"]
    ('1 of 2', '0 of 1: none', '1 of 1: all')
    >>> row["with the readings on rigs outside the text"], row["plain reading"]
    ('1 of 3: some', 'False (0.003)')
    """
    from .rig_standing import IN_DOUBT
    holds, numbers = np.asarray(holds, bool), np.asarray(numbers, float)
    members = np.ones(len(holds), bool) if members is None else np.asarray(members, bool)
    kept, values = holds[members], numbers[members]
    row = {"claim": claim, "criterion": criterion,
           "members it holds under": f"{int(kept.sum())} of {len(kept)}",
           "number behind it": (f"{np.min(values):.2g} to {np.max(values):.2g}" if len(values)
                                else "-"),
           "shown by": _verdict(kept)}
    if rigs is not None:
        rigs = np.asarray(rigs, object)
        for rig in IN_DOUBT:
            without = holds[members & (rigs != rig)]
            row[f"without {rig}"] = f"{int(without.sum())} of {len(without)}: {_verdict(without)}"
        row["with the readings on rigs outside the text"] = (
            f"{int(holds.sum())} of {len(holds)}: {_verdict(holds)}")
    if plain is not None:
        row["plain reading"] = f"{bool(plain[0])} ({plain[1]:.2g})"
    return row


def combined_row(single: pd.DataFrame, readings: pd.DataFrame, plain: pd.DataFrame) -> dict:
    """One claim's row of :func:`set_row` from rows judged one reading at a time (``single``:
    one row per reading of ``readings``, in order, each as :func:`set_row` writes it for that
    reading alone) and the row of the plain reading (``plain``, one row): whether it holds
    under each and the number behind it, as those rows print it.

    Examples
    --------
    >>> single = pd.DataFrame([set_row("c", "a criterion", [h], [v])
    ...                        for h, v in ((True, 0.8), (False, 0.1))])
    >>> readings = pd.DataFrame({"rig": ["scan_best", "forensic_fit"], "member": [True, False]})
    >>> plain = pd.DataFrame([set_row("c", "a criterion", [False], [0.0])])
    >>> row = combined_row(single, readings, plain)
    >>> row["members it holds under"], row["with the readings on rigs outside the text"]
    ('1 of 1', '1 of 2: some')
    """
    def number(text):
        return float(str(text).split(" to ")[0])

    holds = (single["shown by"] == "all").to_numpy()
    first = single.iloc[0]
    members = (readings["member"].to_numpy(bool) if "member" in readings
               else np.ones(len(readings), bool))
    return set_row(first["claim"], first["criterion"], holds,
                   [number(v) for v in single["number behind it"]],
                   rigs=readings["rig"].tolist(), members=members,
                   plain=(plain.iloc[0]["shown by"] == "all",
                          number(plain.iloc[0]["number behind it"])))
