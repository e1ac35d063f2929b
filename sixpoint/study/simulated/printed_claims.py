"""The claims of Sec. VI-A judged on the paper's own printed numbers.

A claim of the text is a statement about the experiment the paper ran, and its printed tables are
that experiment's only record.  :func:`printed_claims` applies to the printed values the same
criteria of practical size that :func:`~.claims.practical_verdicts` applies to a simulated
experiment (:data:`~.claims.PRACTICAL`), so that a claim can fail on the paper's own numbers.
Where the paper prints no number for a claim, its row says so.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

from ..paper_tables import NOISE_LEVELS, ground_truth, load_paper_table
from .claims import NOTICED, PLAIN, PRACTICAL, practical_verdicts

__all__ = ["PRINTED_CRITERIA", "printed_claims", "claims_printed_and_plain"]

#: The criterion applied to the printed values for each claim, in words.
PRINTED_CRITERIA = {
    "graceful": "the printed relative error of Tables III-V grows with the level, no error "
                "above 1.25 times the next level's, and stays below 10 % at +-5.5 px",
    "true_found": "every printed value of Tables I and III-V lies within 10 % of the truth",
    "uniqueness": "the asterisks: none on 1,2,3 and 7,8,9, every level of 4,5,6 up to +-3.5 px",
    "triplets_alike": f"the three printed relative errors at +-1.5 px within a factor {NOTICED:g}",
    "distance_helps": "Spearman correlation of Table I's order with the printed relative error "
                      "below -0.3",
    "three_views_beat_two": "the paper prints no numbers of Sturm's two-view method",
}

_NAMES = ["alpha", "beta", "gamma"]



def _relative_error(table: pd.DataFrame) -> np.ndarray:
    truth = ground_truth()
    return np.linalg.norm(table[_NAMES].to_numpy(float) - truth, axis=1) / np.linalg.norm(truth)


def printed_claims() -> pd.DataFrame:
    """Each claim judged on the printed Tables I and III-V: one row per claim with ``claim``,
    ``criterion``, ``printed`` (True or False; None where the paper prints no number for it)
    and ``number`` (the number the criterion reads, in words).

    Examples
    --------
    >>> table = printed_claims().set_index("claim")
    >>> table.loc["uniqueness", "printed"], table.loc["three_views_beat_two", "printed"]
    (True, None)
    """
    one = load_paper_table(1)
    one = one[one["row"].str.match(r"^\d")]
    noise = [load_paper_table(n) for n in (3, 4, 5)]
    error = np.array([_relative_error(t) for t in noise])                  # (3 triplets, 6 levels)
    graceful = bool(np.all(np.diff(error, axis=1) > -0.25 * error[:, 1:])
                    and np.all(error[:, -1] < 0.1))
    every = np.concatenate([_relative_error(one), error.ravel()])
    up_to = np.array(NOISE_LEVELS) <= 3.5
    stars = [t["unique"].astype(str).eq("True").to_numpy() for t in noise]
    unique = bool(not stars[0].any() and not stars[2].any() and stars[1][up_to].all())
    at = NOISE_LEVELS.index(1.5)
    factor = float(error[:, at].max() / error[:, at].min())
    rho = float(stats.spearmanr(np.arange(len(one)), _relative_error(one)).statistic)
    ratio = error[:, :-1] / error[:, 1:]
    at_fall = np.unravel_index(np.argmax(ratio), ratio.shape)
    names = ("III", "IV", "V")
    rows = [("graceful", graceful, f"Table {names[at_fall[0]]}'s error at "
             f"+-{NOISE_LEVELS[at_fall[1]]} px is {ratio[at_fall]:.2g} times that at "
             f"+-{NOISE_LEVELS[at_fall[1] + 1]} px, at most 1.25 allowed"),
            ("true_found", bool(np.all(every < 0.1)),
             f"largest relative error {every.max():.2g}, below 0.1 needed"),
            ("uniqueness", unique, f"asterisks on 1,2,3: {int(stars[0].sum())}, on 7,8,9: "
             f"{int(stars[2].sum())}, on 4,5,6 up to +-3.5 px: {int(stars[1][up_to].sum())} of "
             f"{int(up_to.sum())}"),
            ("triplets_alike", factor <= NOTICED, f"largest over smallest relative error at "
             f"+-1.5 px {factor:.2g}, at most {NOTICED:g}"),
            ("distance_helps", rho < -0.3, f"Spearman {rho:.2f}, below -0.3 needed"),
            ("three_views_beat_two", None, "not printed")]
    return pd.DataFrame([{"claim": c, "criterion": PRINTED_CRITERIA[c], "printed": p,
                          "number": n} for c, p, n in rows])


def claims_printed_and_plain(draws=1000, rng=3) -> pd.DataFrame:
    """Each claim of :data:`~.claims.PRACTICAL` on the printed numbers (:func:`printed_claims`)
    and under the plain reading (:data:`~.claims.PLAIN`, ``draws`` realisations of the whole experiment),
    with the criterion of each: one row per claim.

    Examples
    --------
    >>> table = claims_printed_and_plain(draws=20)
    >>> table.columns.tolist()
    ['claim', 'on the printed numbers', 'printed', 'under the plain reading', 'plain reading']
    """
    from .rig import load_rigs
    rig, reading = PLAIN
    plain = practical_verdicts(load_rigs()[rig], reading, draws, rng, rig)
    printed = printed_claims().set_index("claim")
    return pd.DataFrame([{"claim": claim, "on the printed numbers": printed.loc[claim, "number"],
                          "printed": printed.loc[claim, "printed"],
                          "under the plain reading": f"{plain[claim][1]:.2g}",
                          "plain reading": plain[claim][0]} for claim in PRACTICAL])
