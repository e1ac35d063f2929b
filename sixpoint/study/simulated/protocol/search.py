"""The crossed search: every reading (:func:`~.readings.crossed_readings`) on every labelled rig
judged two-sided (:func:`~.pvalues.judge_reading`); the best chosen on the selection set and
checked on fresh realisations against the validation set.  Every reading tried stays in the
table (``figures/noise_readings.csv``, written by ``python -m sixpoint.study.simulated.protocol``),
and the number tried stands beside the best."""

from __future__ import annotations

import pathlib

import numpy as np
import pandas as pd

from .readings import FACTORS, Reading, crossed_readings, simulate_many, views_at
from .pvalues import judge_reading

__all__ = ["SEARCH_DRAWS", "SEARCH_SEED", "search", "summary_by_rig", "passing_levels", "best_readings", "validate", "judged_readings", "independent_counterpart", "choose", "load_search", "format_search", "FAMILIES", "SEARCH_FILE"]

#: Realisations per reading in the full search, and its seed (the validation uses others).
SEARCH_DRAWS, SEARCH_SEED = 100, 0


def search(rigs: dict, readings=None, draws=200, rng=0, workers=1, progress=None):
    """:func:`judge_reading` of every reading (default :func:`crossed_readings`) on every rig
    (label -> exact views (9, 6, 2) at the rig's own focal length): one row per reading and
    rig, with a column per factor, every p and the magnitude ratio; ``progress`` optionally
    wraps the groups of readings solved together (a progress bar).

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> table = search({"in_view": load_rigs()["in_view"]}, [Reading()], draws=10)
    >>> table.loc[0, "rig"], table.loc[0, "distribution"], float(table.loc[0, "fill"])
    ('in_view', 'uniform', 1.0)
    """
    readings = crossed_readings() if readings is None else list(readings)
    pairs = [(label, reading) for label in rigs for reading in readings]
    return _judged(pairs, rigs, draws, rng, workers, progress=progress)


def _judged(pairs, rigs, draws, rng, workers, group=16, progress=None):
    """Judge ``pairs`` of (rig label, reading), ``group`` readings solved per batch call;
    ``progress`` optionally wraps the groups (a progress bar).  Aliases (:func:`_alias`) draw
    the same noise relative to the image from the same seed: each is solved once and its row
    repeated for the others."""
    keys = [_alias(label, reading) for label, reading in pairs]
    first, distinct = {}, []
    for key, pair in zip(keys, pairs):
        if key not in first:
            first[key] = len(distinct)
            distinct.append(pair)
    judged = []
    starts = range(0, len(distinct), group)
    for start in (starts if progress is None else progress(starts)):
        chunk = distinct[start:start + group]
        views = [views_at(rigs[label], label, reading.fill) for label, reading in chunk]
        samples = simulate_many(views, [reading for _, reading in chunk], draws, rng, workers)
        judged += [judge_reading(sample) for sample in samples]
    return pd.DataFrame.from_records([{"rig": label, **reading.factors(), **judged[first[key]]}
                                      for key, (label, reading) in zip(keys, pairs)])


def _alias(label, reading):
    """What a reading's realisations depend on: without rounding, +-k as the full width at
    image scale f draws the same noise relative to the image as +-k as the half-width at 2f."""
    if reading.rounding != "none":
        return label, reading
    relative = (1.0 if reading.width == "half-width" else 0.5) / reading.fill
    return (label, reading.distribution, reading.views, reading.levels, reading.points,
            round(relative, 9))


def summary_by_rig(table: pd.DataFrame, alpha=0.05) -> pd.DataFrame:
    """Per rig: readings tried, those the selection fingerprints do not reject at ``alpha``
    (two-sided, calibrated), the largest selection p, and those also not rejected by the
    validation fingerprints (on the search's own realisations).

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["a", "a", "b"], "p_selection": [0.5, 0.01, 0.2],
    ...                   "p_validation": [0.01, 0.3, 0.4]})
    >>> summary_by_rig(t).to_dict("records")[0]
    {'rig': 'a', 'readings': 2, 'selection p > 0.05': 1, 'largest selection p': 0.5, 'both p > 0.05': 0}
    """
    rows = []
    for rig, rows_ in table.groupby("rig", sort=False):
        kept = rows_["p_selection"] > alpha
        rows.append({"rig": rig, "readings": len(rows_), f"selection p > {alpha:g}": int(kept.sum()),
                     "largest selection p": float(rows_["p_selection"].max()),
                     f"both p > {alpha:g}": int((kept & (rows_["p_validation"] > alpha)).sum())})
    return pd.DataFrame.from_records(rows)


def passing_levels(table: pd.DataFrame, alpha=0.05) -> pd.DataFrame:
    """For each level of each factor (and rig): the readings tried and those the selection
    fingerprints do not reject at ``alpha``.

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["a", "b"], **{f: [v[0], v[-1]] for f, v in FACTORS.items()},
    ...                   "p_selection": [0.2, 0.01]})
    >>> passing_levels(t).to_dict("records")[0]
    {'factor': 'rig', 'level': 'a', 'tried': 1, 'selection p > 0.05': 1}
    """
    rows = []
    for factor in ("rig", *FACTORS):
        levels = list(dict.fromkeys(table[factor])) if factor == "rig" else FACTORS[factor]
        for level in levels:
            chosen = table[table[factor] == level]
            rows.append({"factor": factor, "level": level, "tried": int(len(chosen)),
                         f"selection p > {alpha:g}": int((chosen["p_selection"] > alpha).sum())})
    return pd.DataFrame.from_records(rows)


def best_readings(table: pd.DataFrame, n=5) -> pd.DataFrame:
    """The ``n`` rows of :func:`search` with the largest selection p (ties: the magnitude
    ratio nearest 1), chosen on the selection fingerprints only.

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["a", "b", "c"], "p_selection": [0.2, 0.6, 0.6],
    ...                   "magnitude_ratio": [1.0, 3.0, 1.1]})
    >>> best_readings(t, 2)["rig"].tolist()
    ['c', 'b']
    """
    key = pd.DataFrame({"p": table["p_selection"],
                        "ratio": -np.abs(np.log(table["magnitude_ratio"]))})
    order = key.sort_values(["p", "ratio"], ascending=False, kind="stable").index[:n]
    return table.loc[order]


def _reading_of(row) -> Reading:
    return Reading(*(row[f] for f in FACTORS))


def _pairs(rows: pd.DataFrame) -> list:
    """The (rig label, :class:`Reading`) of each row of a table of :func:`search`."""
    return [(row["rig"], _reading_of(row)) for _, row in rows.iterrows()]


def validate(rows: pd.DataFrame, rigs: dict, draws=1000, rng=1, workers=1) -> pd.DataFrame:
    """The rows of :func:`search` tested again on ``draws`` fresh realisations (seed ``rng``,
    not the search's): every p, both sets' combined p and the magnitude ratio.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> rows = pd.DataFrame([{"rig": "in_view", **Reading().factors()}])
    >>> validate(rows, load_rigs(), draws=10)["p_validation"].between(0, 1).all()
    np.True_
    """
    judged = _judged(_pairs(rows), rigs, draws, rng, workers)
    for column in ("family", "tried"):
        if column in rows:
            judged[column] = rows[column].to_numpy()
    return judged


def judged_readings(validated: pd.DataFrame) -> dict:
    """The readings every printed number and claim is judged under: the best of each family of
    :func:`choose` (first rows of :func:`validate`'s table) and independent noise (the plain
    reading, :func:`independent_counterpart`) on the first one's rig and image scale; label ->
    ``(rig label, Reading)``.

    Examples
    --------
    >>> v = pd.DataFrame([{"rig": "r", **Reading(views="shared").factors(), "family": "every reading"}])
    >>> list(judged_readings(v))
    ['every reading', 'independent']
    """
    judged = {}
    for family, rows in validated.groupby("family", sort=False):
        judged[family] = (rows.iloc[0]["rig"], _reading_of(rows.iloc[0]))
    rig, first = next(iter(judged.values()))
    judged["independent"] = (rig, independent_counterpart(first))
    return judged


def independent_counterpart(reading: Reading) -> Reading:
    """The plain reading of the text at the same image scale: independent U(-k, k) on every
    coordinate of every point, a fresh draw per level, nothing rounded.

    Examples
    --------
    >>> independent_counterpart(Reading("signs", "width", "shared", "scaled", "after", "sixth",
    ...                                 0.5)).name
    'uniform/half-width/independent/fresh/none/all/fill 0.5'
    """
    return Reading(fill=reading.fill)


#: The families a best is chosen in: every reading tried, and those that keep the text's
#: "All images points are perturbed" (Sec. VI-A.2).
FAMILIES = {"every reading": None, "all points perturbed": ("points", "all")}


def choose(table: pd.DataFrame, n=5) -> pd.DataFrame:
    """The ``n`` best rows of each family of :data:`FAMILIES` on the selection fingerprints
    (:func:`best_readings`), with a ``family`` column and ``tried`` (the family's size).

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["a", "b"], "points": ["sixth", "all"],
    ...                   "p_selection": [0.9, 0.4], "magnitude_ratio": [1.0, 2.0]})
    >>> choose(t, 1)[["family", "rig", "tried"]].values.tolist()
    [['every reading', 'a', 2], ['all points perturbed', 'b', 1]]
    """
    frames = []
    for family, condition in FAMILIES.items():
        rows = table if condition is None else table[table[condition[0]] == condition[1]]
        frames.append(best_readings(rows, n).assign(family=family, tried=len(rows)))
    return pd.concat(frames, ignore_index=True)


#: Where :func:`.command.main` writes the search and the notebook reads it.
SEARCH_FILE = "noise_readings.csv"


def load_search(directory=None, name=SEARCH_FILE) -> pd.DataFrame:
    """The search's table as :func:`.command.main` wrote it (``figures/noise_readings.csv``; ``name``
    another of its files, ``noise_confidence.csv``).

    Examples
    --------
    >>> table = load_search()
    >>> {"rig", "p_selection", "p_validation", *FACTORS} <= set(table.columns)
    True
    """
    from ...report import FIGURES_DIR
    directory = FIGURES_DIR if directory is None else directory
    return pd.read_csv(pathlib.Path(directory) / name)


def format_search(table: pd.DataFrame) -> str:
    """The table as CSV with the digits the Monte Carlo determines: p-values (counts over
    ``n + 1``) to 4 decimals, ratios to 4 significant digits.

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["r"], "p_selection": [1 / 3], "magnitude_ratio": [2.345678]})
    >>> format_search(t).splitlines()[1]
    'r,0.3333,2.346'
    """
    out = table.copy()
    for column in out.columns:
        if column.startswith("p_") or column == "missing":
            out[column] = out[column].map(lambda v: f"{v:.4f}")
        elif column == "magnitude_ratio":
            out[column] = out[column].map(lambda v: f"{v:.4g}")
    return out.to_csv(index=False, lineterminator="\n")
