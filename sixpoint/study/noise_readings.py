"""Named readings of the paper's noise protocol, their covariance, and single realisations.

Sec. VI-A says only that the image points "are perturbed by varying levels of noise of uniform
distribution", "a uniform noise of +-1.5 pixels", "All images points are perturbed".  A
:class:`NoiseReading` fixes one answer to each question the text leaves open (the distribution,
+-k as half-width or width, the nine images' perturbations independent or shared, rounding, the
points perturbed, a fresh draw per level or one scaled draw).  :data:`READINGS` names thirteen
of them, each one factor away from independent uniform noise (the explorer offers them);
:mod:`sixpoint.study.protocol_search` crosses every factor and tests the printed tables against
each reading.  Here: :func:`realisations` of the paper's whole experiment, the first-order
covariance of a reading (:func:`noise_covariance`, :func:`first_order_table`), and one
realisation of the tables beside the printed ones (:func:`noise_tables`, :func:`tables_beside`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..batch import solve_three_views_batch
from .experiments import (NOISE_LEVELS, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS, closest_in_batch,
                          exact_views, ground_truth)
from .paper_tables import load_paper_table

__all__ = ["NoiseReading", "READINGS", "TABLE_NOISE_TRIPLETS", "realisations", "noise_covariance",
           "first_order_table", "noise_tables", "tables_beside"]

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
#: project's one-draw protocol, ``independent_fresh`` its Monte Carlo.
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
            records.append({"reading": getattr(name, "name", name),
                            "triplet": ",".join(map(str, t)),
                            **{f"predicted_sd_{n}": v for n, v in zip("abg", predicted)},
                            **{f"mc_sd_{n}": v for n, v in zip("abg", robust)}})
    return pd.DataFrame.from_records(records)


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


def tables_beside(readings_and_rigs, rigs: dict, rng=0) -> dict:
    """Tables I-V regenerated under each ``(reading, rig)`` pair, beside the printed ones: a
    dict of frames keyed by table (I-V); columns ``(source, value)``, Table II's rows
    ``(source, row)`` (its number of solutions varies).

    Examples
    --------
    >>> from sixpoint.study.rig_fit import rig_views
    >>> frames = tables_beside([("shared_scaled", "guess")], {"guess": rig_views()})
    >>> frames["III"].columns.get_level_values(0).unique().tolist()
    ['paper', 'shared_scaled / guess']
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
