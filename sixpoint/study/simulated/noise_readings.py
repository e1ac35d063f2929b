"""Named readings of the paper's noise protocol, the problems they make, and their covariance.

Sec. VI-A says only that the image points "are perturbed by varying levels of noise of uniform
distribution", "a uniform noise of +-1.5 pixels", "All images points are perturbed".  A
:class:`NoiseReading` fixes one answer to each question the text leaves open (the distribution,
+-k as half-width or width, the nine images' perturbations independent or shared, rounding, the
points perturbed, a fresh draw per level or one scaled draw).  :data:`READINGS` names thirteen
of them, each one factor away from independent uniform noise (the explorer offers them);
:mod:`sixpoint.study.simulated.protocol` crosses every factor and tests the printed tables against
each reading, building the paper's whole experiment from a reading with the problems made here;
:func:`noise_covariance` is a reading's covariance for the first-order error model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .experiments import NOISE_LEVELS, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS

__all__ = ["NoiseReading", "READINGS", "TABLE_NOISE_TRIPLETS", "noise_covariance"]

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

    def unit(self, rng, draws: int, views: int = 9, points: int = 6) -> np.ndarray:
        """Unit perturbations (draws, views, points, 2), to be multiplied by the level k.  A
        point beyond the six (the two-view route's seventh) is perturbed as the sixth is: it
        is not a basis point either."""
        def sample(shape):
            if self.distribution == "uniform":
                return rng.uniform(-1.0, 1.0, shape)
            if self.distribution == "gaussian":
                return rng.normal(0.0, 1.0, shape)
            return rng.choice([-1.0, 1.0], shape)

        independent = sample((draws, views, points, 2))
        pattern = sample((draws, 1, points, 2))
        mixed = self.shared * pattern + (1 - self.shared) * independent
        mask = np.zeros((1, 1, points, 1))
        mask[:, :, [p - 1 for p in self.points]] = 1.0
        if 6 in self.points:
            mask[:, :, 6:] = 1.0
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
