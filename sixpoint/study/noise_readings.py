"""Every reading of the paper's noise protocol, and how compatible the printed tables are with it.

Sec. VI-A says only that the image points "are perturbed by varying levels of noise of uniform
distribution", "a uniform noise of +-1.5 pixels", "All images points are perturbed".  It leaves
open whether the nine images' perturbations are independent or shared, whether +-k is the
half-width or the width, whether coordinates were rounded, whether every point was perturbed, and
whether each level of Tables III-V is a fresh draw or one draw scaled by the level.  Each
:class:`NoiseReading` fixes one answer; :func:`realisations` runs the paper's whole experiment
(Tables I, II and III-V) under it many times, and :func:`compatibility` compares the printed
tables with those realisations: for each fingerprint the share of realisations at least as
extreme as the paper (a Monte Carlo p-value), and the overall magnitude of the deviations.

The readings are chosen from the text, never by their fit: every one tried stays in the table.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..batch import solve_three_views_batch
from .experiments import (NOISE_LEVELS, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS, closest_in_batch,
                          exact_views, ground_truth)
from .paper_tables import load_paper_table

__all__ = ["NoiseReading", "READINGS", "TABLE_NOISE_TRIPLETS", "realisations", "statistics",
           "paper_statistics", "compatibility", "compatibility_table", "noise_covariance",
           "first_order_table", "most_compatible", "noise_tables", "verdict", "tables_beside"]

#: The triplets of Tables III, IV and V.
TABLE_NOISE_TRIPLETS = ((1, 2, 3), (4, 5, 6), (7, 8, 9))
_TABLE_I_LEVEL = 1.5


@dataclass(frozen=True)
class NoiseReading:
    """One reading of the noise protocol.

    Attributes
    ----------
    name, description : str
    distribution : {"uniform", "gaussian", "signs"}
        ``uniform``: U(-w, w); ``gaussian``: N(0, w^2); ``signs``: exactly +-w.
    width : float
        ``w`` in units of the printed level k (1: +-k is the half-width; 0.5: +-k the width).
    shared : float
        Weight of one perturbation pattern common to all nine images (1: the same offsets on
        the same point in every view; 0: independent views); the pattern and the independent
        part are mixed as ``shared * S + (1 - shared) * I``, so no offset exceeds ``w``.
    scaled : bool
        One unit draw for the whole experiment, scaled by each level (True), or a fresh draw
        for each level of Tables III-V (False).  Table I and II use the +-1.5 draw either way,
        as the printed tables share those rows.
    points : tuple of int
        The 1-based points perturbed.
    rounding : {None, "before", "after"}
        Whole-pixel rounding of the exact projections before the noise, or of the noisy ones.
    """

    name: str
    description: str
    distribution: str = "uniform"
    width: float = 1.0
    shared: float = 0.0
    scaled: bool = True
    points: tuple = (1, 2, 3, 4, 5, 6)
    rounding: str | None = None

    def unit(self, rng, draws: int, views: int = 9) -> np.ndarray:
        """Unit perturbations (draws, views, 6, 2), to be multiplied by the level k."""
        def sample(shape):
            if self.distribution == "uniform":
                return rng.uniform(-1.0, 1.0, shape)
            if self.distribution == "gaussian":
                return rng.normal(0.0, 1.0, shape)
            return rng.choice([-1.0, 1.0], shape)

        independent = sample((draws, views, 6, 2))
        pattern = sample((draws, 1, 6, 2))
        mixed = self.shared * pattern + (1 - self.shared) * independent
        mask = np.zeros((1, 1, 6, 1))
        mask[:, :, [p - 1 for p in self.points]] = 1.0
        return self.width * mixed * mask

    def perturb(self, exact: np.ndarray, unit: np.ndarray, level: float) -> np.ndarray:
        """Noisy views: ``exact`` (views, 6, 2) and ``unit`` (draws, views, 6, 2) at ``level``."""
        base = np.round(exact) if self.rounding == "before" else exact
        noisy = base[None] + level * unit
        return np.round(noisy) if self.rounding == "after" else noisy


#: The readings the text allows (see the module docstring); ``independent_scaled`` is this
#: project's earlier "paper" protocol, ``independent_fresh`` its Monte Carlo.
READINGS = {r.name: r for r in (
    NoiseReading("independent_fresh", "U(-k, k) on every coordinate, independent views, a fresh "
                 "draw per level", scaled=False),
    NoiseReading("independent_scaled", "U(-k, k), independent views, one draw scaled by k"),
    NoiseReading("half_width_scaled", "U(-k/2, k/2): +-k read as the width", width=0.5),
    NoiseReading("gaussian_scaled", "N(0, k^2), independent views, one draw scaled by k",
                 distribution="gaussian"),
    NoiseReading("signs_scaled", "exactly +-k with random signs, one draw scaled by k",
                 distribution="signs"),
    NoiseReading("round_before_scaled", "exact projections rounded to whole pixels, then "
                 "U(-k, k)", rounding="before"),
    NoiseReading("round_after_scaled", "U(-k, k), then rounded to whole pixels",
                 rounding="after"),
    NoiseReading("sixth_point_scaled", "U(-k, k) on point 6 only (points 1-5 exact)",
                 points=(6,)),
    NoiseReading("basis_points_scaled", "U(-k, k) on points 1-5 only (point 6 exact)",
                 points=(1, 2, 3, 4, 5)),
    NoiseReading("shared_scaled", "one U(-k, k) pattern added to the same point in all nine "
                 "images, scaled by k", shared=1.0),
    NoiseReading("shared_fresh", "one U(-k, k) pattern shared by the nine images, a fresh "
                 "pattern per level", shared=1.0, scaled=False),
    NoiseReading("mixture_90_scaled", "0.9 shared pattern + 0.1 independent, scaled by k",
                 shared=0.9),
    NoiseReading("mixture_50_scaled", "0.5 shared pattern + 0.5 independent, scaled by k",
                 shared=0.5),
)}


def _experiment_problems(views, reading, rng, draws):
    """The problems of ``draws`` realisations: (draws, P, 3, 6, 2) and their labels (P,)."""
    table_one_two = tuple(dict.fromkeys(TABLE_I_TRIPLETS + TABLE_II_TRIPLETS))
    levels = NOISE_LEVELS
    unit = reading.unit(rng, draws, len(views))
    fresh = None if reading.scaled else [reading.unit(rng, draws, len(views)) for _ in levels]
    at = {k: (unit if reading.scaled else fresh[i]) for i, k in enumerate(levels)}
    problems, labels = [], []
    noisy = reading.perturb(views, at[_TABLE_I_LEVEL], _TABLE_I_LEVEL)
    for t in table_one_two:
        problems.append(noisy[:, [v - 1 for v in t]])
        labels.append(("one_two", t, _TABLE_I_LEVEL))
    for k in levels:
        noisy = reading.perturb(views, at[k], k)
        for t in TABLE_NOISE_TRIPLETS:
            problems.append(noisy[:, [v - 1 for v in t]])
            labels.append(("noise", t, k))
    return np.stack(problems, axis=1), labels


def realisations(reading, draws=300, rng=0, views=None, truth=None) -> dict:
    """The paper's experiment ``draws`` times under ``reading``: the closest real solution of
    every problem, keyed by ``(kind, triplet, level)`` -> (draws, 3), and the counts.

    Examples
    --------
    >>> out = realisations(READINGS["independent_scaled"], draws=4)
    >>> out["closest"][("noise", (1, 2, 3), 0.5)].shape
    (4, 3)
    """
    reading = READINGS[reading] if isinstance(reading, str) else reading
    views = exact_views() if views is None else views
    truth = ground_truth() if truth is None else np.asarray(truth)
    problems, labels = _experiment_problems(views, reading, np.random.default_rng(rng), draws)
    result = solve_three_views_batch(problems.reshape((-1,) + problems.shape[2:]))
    closest, counts = closest_in_batch(result, truth)
    closest = closest.reshape(draws, len(labels), 3)
    counts = counts.reshape(draws, len(labels))
    return {"closest": {label: closest[:, j] for j, label in enumerate(labels)},
            "counts": {label: counts[:, j] for j, label in enumerate(labels)}}


def _r2_through_origin(levels, d):
    """Uncentred R^2 of ``d = b k`` (over the last axis)."""
    k = np.asarray(levels, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return (d @ k) ** 2 / ((k @ k) * np.sum(d * d, axis=-1))


def statistics(tables: dict, truth) -> dict:
    """The fingerprints of one or many realisations of the tables.

    ``tables`` maps ``"one"`` (..., 7, 3) Table I's closest solutions, ``"two"`` (..., 4, 3) Table
    II's, ``"noise"`` (..., 3, 6, 3) Tables III-V's (table, level, invariant).  Returns
    ``linearity`` (..., 2, 3) the through-origin R^2 of Tables III-IV's deviations, ``spread``
    (...) the geometric mean of Table I's sigma/mean, ``offset`` (...) the relative distance of
    Table I's mean from the truth, ``table_two`` (...) the geometric mean of the four true roots'
    standard deviations, and ``deviation`` (..., 3, 6, 3) Tables III-V minus the truth.

    Examples
    --------
    >>> from sixpoint.study.experiments import ground_truth
    >>> truth = ground_truth()
    >>> s = statistics({"one": np.tile(truth, (7, 1)) + np.arange(7)[:, None] * 1e-3,
    ...                 "two": np.tile(truth, (4, 1)) + np.arange(4)[:, None] * 1e-3,
    ...                 "noise": truth + np.array(NOISE_LEVELS)[:, None] * 1e-3 * np.ones((3, 6, 3))},
    ...                truth)
    >>> np.round(s["linearity"], 6).tolist()[0]                  # exactly linear in k
    [1.0, 1.0, 1.0]
    """
    truth = np.asarray(truth, dtype=float)
    one, two, noise = (np.asarray(tables[key], dtype=float) for key in ("one", "two", "noise"))
    deviation = noise - truth
    mean = one.mean(axis=-2)
    spread = np.exp(np.mean(np.log(np.abs(one.std(axis=-2, ddof=1) / mean)), axis=-1))
    offset = np.linalg.norm(mean - truth, axis=-1) / np.linalg.norm(truth)
    table_two = np.exp(np.mean(np.log(two.std(axis=-2, ddof=1)), axis=-1))
    linearity = _r2_through_origin(NOISE_LEVELS, np.swapaxes(deviation[..., :2, :, :], -1, -2))
    return {"linearity": linearity, "spread": spread, "offset": offset, "table_two": table_two,
            "deviation": deviation}


def paper_statistics() -> dict:
    """:func:`statistics` of the printed tables (Table II: the four bold, true-root rows).

    Examples
    --------
    >>> s = paper_statistics()
    >>> round(float(s["spread"]), 4), s["linearity"].shape
    (0.0083, (2, 3))
    """
    names = ["alpha", "beta", "gamma"]
    one = load_paper_table(1).iloc[:7][names].astype(float).to_numpy()
    two = load_paper_table(2)
    true_rows = two.loc[[1, 3, 5, 7], names].astype(float).to_numpy()   # bold in the paper
    noise = np.stack([load_paper_table(n)[names].astype(float).to_numpy() for n in (3, 4, 5)])
    return statistics({"one": one, "two": true_rows, "noise": noise}, ground_truth())


def _simulated_tables(out) -> dict:
    closest = out["closest"]
    return {"one": np.stack([closest["one_two", t, _TABLE_I_LEVEL] for t in TABLE_I_TRIPLETS], -2),
            "two": np.stack([closest["one_two", t, _TABLE_I_LEVEL] for t in TABLE_II_TRIPLETS], -2),
            "noise": np.stack([np.stack([closest["noise", t, k] for k in NOISE_LEVELS], -2)
                               for t in TABLE_NOISE_TRIPLETS], -3)}


def compatibility(reading, draws=300, rng=0, views=None) -> dict:
    """How compatible the printed Tables I-V are with ``reading``.

    Each ``p_*`` is the share of ``draws`` realisations at least as extreme as the paper:
    ``p_linearity``, every one of Tables III-IV's six series at least as linear in k (through-
    origin R^2); ``p_table_one_spread``, Table I's spread across triplets at most the paper's;
    ``p_table_one_offset``, its mean at most as far from the truth; ``p_table_two``, the four
    true roots of Table II agreeing at least as closely.  ``geomean_ratio`` is the geometric
    mean over the 54 entries of Tables III-V of (median |d| over the draws) / |d printed|.
    Realisations without a solution in some problem count as not extreme.

    Examples
    --------
    >>> c = compatibility("independent_fresh", draws=20)
    >>> sorted(c)
    ['geomean_ratio', 'p_linearity', 'p_table_one_offset', 'p_table_one_spread', 'p_table_two']
    """
    out = realisations(reading, draws, rng, views)
    simulated = statistics(_simulated_tables(out), ground_truth())
    paper = paper_statistics()
    linear = np.all(simulated["linearity"] >= paper["linearity"], axis=(-2, -1))
    ratio = np.nanmedian(np.abs(simulated["deviation"]), axis=0) / np.abs(paper["deviation"])
    return {"geomean_ratio": float(np.exp(np.mean(np.log(ratio)))),
            "p_linearity": float(np.mean(linear)),
            "p_table_one_spread": float(np.mean(simulated["spread"] <= paper["spread"])),
            "p_table_one_offset": float(np.mean(simulated["offset"] <= paper["offset"])),
            "p_table_two": float(np.mean(simulated["table_two"] <= paper["table_two"]))}


def compatibility_table(rigs: dict, readings=None, draws=300, rng=0, progress=None):
    """:func:`compatibility` of every reading on every rig: one row per reading and rig.

    ``rigs`` maps a rig label to its exact views (9, 6, 2); ``progress`` optionally wraps the
    loop (a progress bar).  Columns: ``reading``, ``rig``, ``geomean_ratio``, ``p_linearity``,
    ``p_table_one_spread``, ``p_table_one_offset``, ``p_table_two``.

    Examples
    --------
    >>> from sixpoint.study.rig_fit import rig_views
    >>> table = compatibility_table({"today": rig_views()}, readings=["shared_scaled"], draws=5)
    >>> table[["reading", "rig"]].values.tolist()
    [['shared_scaled', 'today']]
    """
    readings = list(READINGS) if readings is None else list(readings)
    pairs = [(name, label) for label in rigs for name in readings]
    records = []
    for name, label in (pairs if progress is None else progress(pairs)):
        records.append({"reading": name, "rig": label,
                        **compatibility(name, draws, rng, rigs[label])})
    return pd.DataFrame.from_records(records)


def noise_covariance(reading, views: int = 3) -> np.ndarray:
    """Covariance (views*12, views*12) of the unit perturbation of ``views`` images under
    ``reading`` (rounding left out), in the order of ``views.ravel()``; times k^2 at level k.

    Examples
    --------
    >>> C = noise_covariance("shared_scaled")
    >>> C.shape, round(float(C[0, 0]), 4), round(float(C[0, 12]), 4)   # same point, other view
    ((36, 36), 0.3333, 0.3333)
    """
    reading = READINGS[reading] if isinstance(reading, str) else reading
    variance = {"uniform": 1 / 3, "gaussian": 1.0, "signs": 1.0}[reading.distribution]
    variance *= reading.width ** 2
    perturbed = np.zeros((6, 2))
    perturbed[[p - 1 for p in reading.points]] = 1.0
    on = np.tile(perturbed.ravel(), views)                                 # (views*12,)
    same_coordinate = np.tile(np.eye(12), (views, views))
    s, i = reading.shared, 1 - reading.shared
    covariance = variance * (s * s * same_coordinate + i * i * np.eye(12 * views))
    return covariance * np.outer(on, on)


def first_order_table(views=None, readings=None, level=1.5, draws=300, rng=0,
                      triplets=TABLE_NOISE_TRIPLETS) -> pd.DataFrame:
    """The first-order error model under each reading, against its Monte Carlo.

    Predicted standard deviations of ``(alpha, beta, gamma)`` are ``sqrt(diag(J C J^T)) k``,
    with ``J`` the invariants' Jacobian (:func:`sixpoint.error_model.invariant_jacobian`) and
    ``C`` the reading's unit covariance (:func:`noise_covariance`, rounding left out); the
    Monte Carlo value is the robust sd (1.4826 MAD) of the closest solution over ``draws``.

    Examples
    --------
    >>> table = first_order_table(readings=["shared_scaled"], draws=20, triplets=((1, 2, 3),))
    >>> table.columns.tolist()[:3]
    ['reading', 'triplet', 'predicted_sd_a']
    """
    from ..error_model import invariant_jacobian

    views = exact_views() if views is None else views
    readings = list(READINGS) if readings is None else list(readings)
    truth = ground_truth()
    jacobians = {t: invariant_jacobian(views[[v - 1 for v in t]], truth) for t in triplets}
    records = []
    for name in readings:
        covariance = noise_covariance(name)
        out = realisations(name, draws, rng, views)["closest"]
        for t in triplets:
            J = jacobians[t]
            predicted = np.sqrt(np.diag(J @ covariance @ J.T)) * level
            sample = out["noise", t, level]
            robust = 1.4826 * np.nanmedian(np.abs(sample - np.nanmedian(sample, axis=0)), axis=0)
            records.append({"reading": name, "triplet": ",".join(map(str, t)),
                            **{f"predicted_sd_{n}": v for n, v in zip("abg", predicted)},
                            **{f"mc_sd_{n}": v for n, v in zip("abg", robust)}})
    return pd.DataFrame.from_records(records)


def most_compatible(table: pd.DataFrame) -> pd.Series:
    """The row of :func:`compatibility_table` with the largest smallest p-value (ties: the
    geometric-mean ratio nearest 1).

    Examples
    --------
    >>> t = pd.DataFrame({"reading": ["a", "b"], "rig": ["r", "r"], "geomean_ratio": [3.0, 9.0],
    ...                   "p_linearity": [0.2, 0.0], "p_table_one_spread": [0.5, 0.9],
    ...                   "p_table_one_offset": [0.1, 0.3], "p_table_two": [0.3, 0.4]})
    >>> most_compatible(t)["reading"]
    'a'
    """
    p = table[["p_linearity", "p_table_one_spread", "p_table_one_offset", "p_table_two"]]
    key = pd.DataFrame({"p": p.min(axis=1), "ratio": -np.abs(np.log(table["geomean_ratio"]))})
    return table.loc[key.sort_values(["p", "ratio"], ascending=False, kind="stable").index[0]]


def noise_tables(reading, views=None, rng=0) -> dict:
    """One realisation of Tables I and III-V under ``reading`` (closest solutions), as frames
    with the printed tables' columns (Table I: alpha, beta, gamma per triplet; Table II: every
    real solution of its four triplets; Tables III-V: noise, alpha, d1, beta, d2, gamma, d3,
    unique).

    Examples
    --------
    >>> tables = noise_tables("shared_scaled")
    >>> sorted(tables), tables["III"]["noise"].tolist()
    (['I', 'II', 'III', 'IV', 'V'], [0.5, 1.5, 2.5, 3.5, 4.5, 5.5])
    """
    out = realisations(reading, 1, rng, views)
    truth = ground_truth()
    names = ["alpha", "beta", "gamma"]
    one = pd.DataFrame([out["closest"]["one_two", t, _TABLE_I_LEVEL][0] for t in TABLE_I_TRIPLETS],
                       index=[",".join(map(str, t)) for t in TABLE_I_TRIPLETS], columns=names)
    tables = {"I": one, "II": _table_two(reading, views, rng)}
    for number, t in zip(("III", "IV", "V"), TABLE_NOISE_TRIPLETS):
        rows = []
        for k in NOISE_LEVELS:
            value = out["closest"]["noise", t, k][0]
            rows.append({"noise": k, "alpha": value[0], "d1": value[0] - truth[0],
                         "beta": value[1], "d2": value[1] - truth[1], "gamma": value[2],
                         "d3": value[2] - truth[2],
                         "unique": bool(out["counts"]["noise", t, k][0] == 1)})
        tables[number] = pd.DataFrame.from_records(rows)
    return tables


def _table_two(reading, views, rng) -> pd.DataFrame:
    """Every real solution of Table II's triplets in the first realisation's +-1.5 draw."""
    reading = READINGS[reading] if isinstance(reading, str) else reading
    views = exact_views() if views is None else views
    unit = reading.unit(np.random.default_rng(rng), 1, len(views))  # the realisation's first draw
    noisy = reading.perturb(views, unit, _TABLE_I_LEVEL)[0]
    result = solve_three_views_batch(np.stack([noisy[[v - 1 for v in t]]
                                               for t in TABLE_II_TRIPLETS]))
    rows = [(",".join(map(str, t)), *result.invariants[j, r])
            for j, t in enumerate(TABLE_II_TRIPLETS) for r in range(result.counts[j])]
    return pd.DataFrame(rows, columns=["triplet", "alpha", "beta", "gamma"])


def verdict(table: pd.DataFrame) -> str:
    """One sentence naming the most compatible reading and rig, with its probabilities and the
    magnitude it reaches (and whether any reading reaches the paper's).

    Examples
    --------
    >>> t = pd.DataFrame({"reading": ["shared_scaled"], "rig": ["today"], "geomean_ratio": [2.0],
    ...                   "p_linearity": [0.2], "p_table_one_spread": [0.5],
    ...                   "p_table_one_offset": [0.1], "p_table_two": [0.3]})
    >>> verdict(t)[:75]
    "The printed Tables I-V are most compatible with the reading 'shared_scaled'"
    """
    best = most_compatible(table)
    closest = table.loc[np.abs(np.log(table["geomean_ratio"])).idxmin()]
    magnitude = ("no reading reaches the paper's magnitude: the closest, "
                 f"{closest['reading']} on rig {closest['rig']}, still gives deviations "
                 f"{closest['geomean_ratio']:.2f} times the printed ones"
                 if closest["geomean_ratio"] > 1.5 else
                 f"{closest['reading']} on rig {closest['rig']} reaches the paper's magnitude "
                 f"(ratio {closest['geomean_ratio']:.2f})")
    others = table[(table["reading"] != best["reading"])]
    others_p = others[["p_linearity", "p_table_one_spread", "p_table_one_offset",
                       "p_table_two"]].min(axis=1).max()
    return (f"The printed Tables I-V are most compatible with the reading {best['reading']!r} "
            f"({READINGS[best['reading']].description}) on rig {best['rig']!r}: p = "
            f"{best['p_linearity']:.2f} (linearity of Tables III-IV), "
            f"{best['p_table_one_spread']:.2f} (Table I's spread), "
            f"{best['p_table_one_offset']:.2f} (Table I's offset), {best['p_table_two']:.2f} "
            f"(Table II's agreement); every other reading has a smallest p of at most "
            f"{others_p:.2f}; {magnitude}.")


def tables_beside(readings_and_rigs, rigs: dict, rng=0) -> dict:
    """Tables I-V regenerated under each ``(reading, rig)`` pair, beside the printed ones: a
    dict of frames keyed by table (I-V); columns ``(source, value)``, Table II's rows
    ``(source, row)`` (its number of solutions varies).

    Examples
    --------
    >>> from sixpoint.study.rig_fit import rig_views
    >>> frames = tables_beside([("shared_scaled", "today")], {"today": rig_views()})
    >>> frames["III"].columns.get_level_values(0).unique().tolist()
    ['paper', 'shared_scaled / today']
    """
    printed = {"I": load_paper_table(1).iloc[:7].set_index("row")[["alpha", "beta", "gamma"]]
               .astype(float),
               **{number: load_paper_table(n).drop(columns="unique") for number, n in
                  (("III", 3), ("IV", 4), ("V", 5))}}
    made = {f"{reading} / {rig}": noise_tables(reading, rigs[rig], rng)
            for reading, rig in readings_and_rigs}
    frames = {}
    for number in ("I", "III", "IV", "V"):
        parts = {"paper": printed[number]} | {
            label: (tables[number] if number == "I" else tables[number].drop(columns="unique"))
            for label, tables in made.items()}
        if number != "I":
            parts = {label: frame.set_index("noise") for label, frame in parts.items()}
        frames[number] = pd.concat(parts, axis=1)
    frames["II"] = pd.concat({"paper": load_paper_table(2)} | {
        label: tables["II"] for label, tables in made.items()}, names=["source", "row"])
    return dict(sorted(frames.items(), key=lambda item: ["I", "II", "III", "IV", "V"].index(item[0])))
