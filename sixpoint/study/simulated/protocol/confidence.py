"""The readings not ruled out: every (rig, reading) that the combined, calibrated test over all
fingerprints does not reject, on a rig inside the text's constraints.

With one set of printed tables and a grid of candidate readings, the answer is the set of
readings not rejected at 5 %, not the single best.  A reading the test rejects is ruled out at
5 % on its rig; the set itself has no stated coverage, since most of its rigs were chosen or
fitted on the same printed tables.  Each reading's ``p_all`` is the smallest p of all eight
fingerprints, calibrated by the same Monte Carlo (:func:`~.pvalues.combined_p`).  A reading
on a rig outside the text's constraints at its image scale
(:func:`~sixpoint.study.simulated.rig_standing.inside_the_text`) is never a member: it is
reported apart (``rig inside the text`` False).  Readings that cannot be told apart are one:
without rounding, +-k read as the full width at image scale f is +-k as the half-width at 2f,
so the width and the image scale enter as one *amplitude* (the noise's sd relative to the
image scale, in pixels of an image a 50 cm object fills), and aliased rows are kept once.
Rows whose p lies near the threshold are judged again on fresh realisations (:func:`confirm`),
each look's verdict its own, and every p carries its Monte Carlo standard error.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..rig_standing import inside_the_text
from .readings import FACTORS, PLAIN
from .search import _judged, _pairs

__all__ = ["ALPHA", "CONFIRM_DRAWS", "CONFIRM_RANGE", "SECOND_DRAWS", "CONFIDENCE_FILE",
           "amplitude", "borderline", "distinct_readings", "confirm", "confidence_set",
           "excluded_levels", "set_summary", "plain_look"]

ALPHA = 0.05
#: Realisations of the last look, and the range of first-look p that goes to it directly:
#: from 4 of 100 realisations as extreme as the paper to 0.2.
CONFIRM_DRAWS, CONFIRM_RANGE = 1000, (0.035, 0.2)
#: Realisations of the intermediate look, for first-look p below the range but within two
#: Monte Carlo standard errors of :data:`ALPHA` (3 of 100 as extreme as the paper); those
#: still within two standard errors after it go on to :data:`CONFIRM_DRAWS`.
SECOND_DRAWS = 300
#: Where the search writes the rows judged again (beside ``noise_readings.csv``).
CONFIDENCE_FILE = "noise_confidence.csv"
_UNIT_SD = {"uniform": 1 / np.sqrt(3), "gaussian": 1.0, "signs": 1.0}
#: What names a reading on a rig: the rig and a level of every factor.
_KEY = ["rig", *FACTORS]


def amplitude(table: pd.DataFrame) -> pd.Series:
    """The noise's sd relative to the image scale, per unit of k: the unit draw's sd, times 1
    for +-k as the half-width and 1/2 as the width, divided by the image scale ``fill``.

    Examples
    --------
    >>> t = pd.DataFrame({"distribution": ["uniform", "uniform"], "width": ["width", "half-width"],
    ...                   "fill": [0.5, 1.0]})
    >>> np.round(amplitude(t), 4).tolist()                 # aliases: the same amplitude
    [0.5774, 0.5774]
    """
    width = np.where(table["width"] == "half-width", 1.0, 0.5)
    sd = table["distribution"].map(_UNIT_SD).to_numpy(float)
    return pd.Series(np.round(sd * width / table["fill"].to_numpy(float), 6), index=table.index,
                     name="amplitude")


def distinct_readings(table: pd.DataFrame) -> pd.DataFrame:
    """The rows of :func:`~.search.search` with aliases kept once: rows without rounding that
    share the rig, the amplitude and every other factor draw the same noise relative to the
    image, so the first of them stands for all (an ``amplitude`` column is added).  Its
    ``rig inside the text`` column says whether the reading, at one of its aliases' image
    scales, keeps the text's constraints on the rig
    (:func:`~sixpoint.study.simulated.rig_standing.inside_the_text`): the aliases give the same
    p, and the points stay inside the image at the smaller scale.

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["forensic_fit"] * 2, "distribution": ["uniform"] * 2,
    ...                   "width": ["half-width", "width"], "views": ["shared"] * 2,
    ...                   "levels": ["scaled"] * 2, "rounding": ["none"] * 2,
    ...                   "points": ["all"] * 2, "fill": [1.0, 0.5]})
    >>> kept = distinct_readings(t)
    >>> len(kept), float(kept.loc[0, "fill"]), bool(kept.loc[0, "rig inside the text"])
    (1, 1.0, True)
    """
    table = table.assign(amplitude=amplitude(table))
    inside = pd.Series([inside_the_text(rig, fill) for rig, fill in zip(table["rig"], table["fill"])],
                       index=table.index)
    key = ["rig", "amplitude"] + [f for f in FACTORS if f not in ("width", "fill")]
    rounded = table["rounding"] != "none"
    group = table[key].astype(str).agg("/".join, axis=1).where(~rounded, table.index.astype(str))
    table = table.assign(**{"rig inside the text": inside.groupby(group).transform("any")})
    kept = table[rounded | ~table.duplicated(key)]
    return kept.reset_index(drop=True)


def borderline(p, draws, alpha=ALPHA):
    """Whether Monte Carlo p-values ``p`` on ``draws`` realisations lie within two standard
    errors, ``sqrt(p (1 - p) / (draws + 1))``, of ``alpha``.

    Examples
    --------
    >>> borderline(np.array([2, 3, 10]) / 101, 100).tolist()    # 2 of 100 is clear, 3 is not
    [False, True, True]
    """
    p = np.asarray(p, float)
    return _within_two(p, _standard_error(p, draws), alpha)


def _standard_error(p, draws):
    """The Monte Carlo standard error of p-values ``p`` on ``draws`` realisations."""
    return np.sqrt(p * (1 - p) / (np.asarray(draws, float) + 1))


def _within_two(p, se, alpha):
    return np.abs(p - alpha) <= 2 * se


def confirm(table: pd.DataFrame, rigs: dict, draws=CONFIRM_DRAWS, rng=3, workers=1,
            progress=None, first_draws=100, second_draws=SECOND_DRAWS) -> pd.DataFrame:
    """The rows near the threshold judged again on fresh realisations, each look's verdict its
    own: rows whose first-look ``p_all`` (on ``first_draws``) lies in :data:`CONFIRM_RANGE` on
    ``draws`` (seed ``rng``); rows below the range but :func:`borderline` on ``second_draws``
    (seed ``rng + 1``), and those of them still borderline on ``draws`` (seed ``rng``).
    Returns each such row's last look, with its ``draws``.

    A reading is judged on its last look.  Under the true reading each look's p is uniform, so
    it is rejected with probability about 2/101 (a first look at 1-2 of 100) plus 0.05 times
    the chance of a later look (about 0.18): near 0.03, so the looks together keep the test's
    level below 5 %.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> from sixpoint.study.simulated.protocol import Reading, search
    >>> first = search({"in_view": load_rigs()["in_view"]}, [Reading()], draws=10).assign(p_all=0.1)
    >>> again = confirm(first, load_rigs(), draws=20)
    >>> len(again), float(again.loc[0, "fill"]), int(again.loc[0, "draws"])
    (1, 1.0, 20)
    """
    low, high = CONFIRM_RANGE
    p = table["p_all"].to_numpy(float)
    direct = (p >= low) & (p <= high)
    below = (p < low) & borderline(p, first_draws)
    looks = []
    if below.any():
        second = _judged(_pairs(table[below]), rigs, second_draws, rng + 1, workers,
                         progress=progress).assign(draws=second_draws)
        again = borderline(second["p_all"], second_draws)
        looks.append(second[~again])
        direct = direct | _rows_in(table, second[again])
    if direct.any():
        looks.append(_judged(_pairs(table[direct]), rigs, draws, rng, workers,
                             progress=progress).assign(draws=draws))
    if not looks:
        return table.iloc[:0].assign(draws=pd.Series(dtype=int))
    out = pd.concat(looks, ignore_index=True)
    order = pd.MultiIndex.from_frame(table[_KEY]).get_indexer(pd.MultiIndex.from_frame(out[_KEY]))
    return out.iloc[np.argsort(order, kind="stable")].reset_index(drop=True)


def plain_look(rerun: pd.DataFrame, rigs: dict, draws=CONFIRM_DRAWS, rng=3, workers=1,
               plain=PLAIN) -> pd.DataFrame:
    """``rerun`` (rows of :func:`confirm`) with the plain reading (``plain``: rig label and
    :class:`~.readings.Reading`) judged on ``draws`` realisations (seed ``rng``) in place of any
    look it had.  The tables' verdicts read the plain reading's p-values, so they carry the Monte
    Carlo error of ``draws`` realisations, not of the search's first look.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> again = plain_look(pd.DataFrame(columns=_KEY), load_rigs(), draws=20)
    >>> again.loc[0, "rig"], int(again.loc[0, "draws"])
    ('guess_60cm', 20)
    """
    rig, reading = plain
    look = _judged([(rig, reading)], rigs, draws, rng, workers).assign(draws=draws)
    kept = rerun[~_rows_in(rerun, look)] if len(rerun) else rerun
    frames = [f for f in (kept, look) if len(f)]
    return pd.concat(frames, ignore_index=True)


def _rows_in(table, rows):
    """Which rows of ``table`` (rig and factors) are among ``rows``."""
    return pd.MultiIndex.from_frame(table[_KEY]).isin(pd.MultiIndex.from_frame(rows[_KEY]))


def confidence_set(table: pd.DataFrame, confirmed: pd.DataFrame | None = None,
                   draws=100, alpha=ALPHA) -> pd.DataFrame:
    """Every distinct (rig, reading) with its final ``p_all`` (the second look's where there is
    one), the realisations it rests on, its Monte Carlo standard error, ``not ruled out``
    (not rejected at ``alpha``), ``rig inside the text`` (:func:`distinct_readings`) and
    ``member``: not ruled out on a rig inside the text.  A reading not ruled out on a rig
    outside the text is never a member; it is counted apart (:func:`set_summary`).

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["scan_best", "scan_best", "forensic_fit"],
    ...                   "distribution": ["uniform"] * 3, "width": ["half-width"] * 3,
    ...                   "views": ["shared", "independent", "shared"], "levels": ["scaled"] * 3,
    ...                   "rounding": ["none"] * 3, "points": ["all"] * 3, "fill": [1.0] * 3,
    ...                   "p_all": [0.3, 0.01, 0.4]})
    >>> confidence_set(t)[["not ruled out", "member"]].values.tolist()
    [[True, True], [False, False], [True, False]]
    """
    out = distinct_readings(table)
    out["draws"] = draws
    if confirmed is not None and len(confirmed):
        again = confirmed.set_index(_KEY)
        index = pd.MultiIndex.from_frame(out[_KEY])
        found = index.isin(again.index)
        out.loc[found, "p_all"] = again["p_all"].reindex(index[found]).to_numpy()
        out.loc[found, "draws"] = (again["draws"].reindex(index[found]).to_numpy()
                                   if "draws" in again else CONFIRM_DRAWS)
    p = out["p_all"].to_numpy(float)
    out["p_all_se"] = _standard_error(p, out["draws"].to_numpy(float))
    out["not ruled out"] = out["p_all"] > alpha
    out["member"] = out["not ruled out"] & out["rig inside the text"]
    return out


def excluded_levels(members: pd.DataFrame) -> pd.DataFrame:
    """For each level of each factor (the rig and the amplitude too): the distinct readings
    tried and the members of the set (``members``: :func:`confidence_set`); a level with none
    is ``excluded``: every reading with it is ruled out at 5 % on its rig, or sits on a rig
    outside the text.

    Examples
    --------
    >>> s = pd.DataFrame({"rig": ["a", "b"], "views": ["shared", "independent"],
    ...                   "member": [True, False], "amplitude": [1.0, 1.0]})
    >>> excluded_levels(s)[["factor", "level", "excluded"]].values.tolist()[:2]
    [['rig', 'a', False], ['rig', 'b', True]]
    """
    rows = []
    for factor in ("rig", "amplitude", *[f for f in FACTORS if f not in ("width", "fill")]):
        if factor not in members:
            continue
        for level in dict.fromkeys(members[factor]):
            chosen = members[members[factor] == level]
            kept = int(chosen["member"].sum())
            rows.append({"factor": factor, "level": level, "tried": int(len(chosen)),
                         "members": kept, "excluded": kept == 0})
    return pd.DataFrame.from_records(rows)


def set_summary(members: pd.DataFrame, alpha=ALPHA) -> dict:
    """The set in numbers: distinct readings tried, members, how many of them lie within two
    Monte Carlo standard errors of the threshold (the count's uncertainty), and the readings
    not ruled out on rigs outside the text (never members; counted apart, where the table has
    the column).

    Examples
    --------
    >>> s = pd.DataFrame({"member": [True, False, True, False], "p_all": [0.5, 0.01, 0.055, 0.3],
    ...                   "p_all_se": [0.02, 0.01, 0.007, 0.05],
    ...                   "not ruled out": [True, False, True, True]})
    >>> set_summary(s)
    {'tried': 4, 'members': 2, 'borderline': 1, 'not ruled out, on rigs outside the text': 1}
    """
    kept = members["member"]
    near = _within_two(members["p_all"], members["p_all_se"], alpha)
    summary = {"tried": int(len(members)), "members": int(kept.sum()),
               "borderline": int(near.sum())}
    if "not ruled out" in members:
        summary["not ruled out, on rigs outside the text"] = int(
            (members["not ruled out"] & ~kept).sum())
    return summary
