"""The readings of the noise protocol: every factor the text leaves open (:data:`FACTORS`) and
its levels, a :class:`Reading` (one level of each), the image scale, and the whole experiment of
Tables I-V simulated under a reading (:func:`simulate`).

The text fixes only "uniform noise of +-k" on "all images points" of 512-pixel images of a
rig calibrated on "a known object of about 50 cm".  The factors: the distribution, whether +-k
is the half-width or the width, the coupling across the nine views (independent, a mixture,
one shared pattern), the coupling across levels (one draw scaled by k, or fresh draws),
rounding to whole pixels, the points perturbed, and the image scale (the share of the image's
width that a 50 cm object takes, which the invariants do not see but pixel noise does).
"""

from __future__ import annotations

import functools
import itertools
from dataclasses import dataclass

import numpy as np

from ....batch import solve_three_views_batch
from ...paper_tables import NOISE_LEVELS, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS, ground_truth
from ..noise_readings import NoiseReading, TABLE_NOISE_TRIPLETS, _experiment_problems

__all__ = ["Reading", "PLAIN", "crossed_readings", "scaled_views", "views_at", "simulate", "simulate_many", "FACTORS"]

#: The factors the text leaves open and the levels tried for each (crossed).
FACTORS = {
    "distribution": ("uniform", "gaussian", "signs"),
    "width": ("half-width", "width"),
    "views": ("independent", "mixed-50", "mixed-90", "shared"),
    "levels": ("scaled", "fresh"),
    "rounding": ("none", "before", "after"),
    "points": ("all", "sixth", "basis"),
    "fill": (1.0, 0.5, 0.25),
}
_SHARED = {"independent": 0.0, "mixed-50": 0.5, "mixed-90": 0.9, "shared": 1.0}
_POINTS = {"all": (1, 2, 3, 4, 5, 6), "sixth": (6,), "basis": (1, 2, 3, 4, 5)}
_TABLE_I_LEVEL = 1.5
_OBJECT_CM, _IMAGE_PX = 50.0, 512


@dataclass(frozen=True)
class Reading:
    """One reading: a level of every factor of :data:`FACTORS`.

    Examples
    --------
    >>> r = Reading("uniform", "width", "shared", "scaled", "none", "all", 0.5)
    >>> r.name, r.noise().width, r.noise().shared
    ('uniform/width/shared/scaled/none/all/fill 0.5', 0.5, 1.0)
    """

    distribution: str = "uniform"
    width: str = "half-width"
    views: str = "independent"
    levels: str = "fresh"
    rounding: str = "none"
    points: str = "all"
    fill: float = 1.0

    def __post_init__(self):
        for factor, levels in FACTORS.items():
            if getattr(self, factor) not in levels:
                raise ValueError(f"`{factor}` must be one of {list(levels)}, "
                                 f"got {getattr(self, factor)!r}")

    @property
    def name(self) -> str:
        return "/".join([self.distribution, self.width, self.views, self.levels, self.rounding,
                         self.points, f"fill {self.fill:g}"])

    def noise(self) -> NoiseReading:
        """The :class:`sixpoint.study.simulated.noise_readings.NoiseReading` that draws its noise."""
        return NoiseReading(self.name, self.name, self.distribution,
                            1.0 if self.width == "half-width" else 0.5, _SHARED[self.views],
                            self.levels == "scaled", _POINTS[self.points],
                            None if self.rounding == "none" else self.rounding)

    def factors(self) -> dict:
        return {factor: getattr(self, factor) for factor in FACTORS}


#: The text's plain reading and its rig: uniform noise in +-k (half-width k), independent across
#: views, points and levels (a fresh draw at each level), no rounding, every point, image scale 1,
#: on the rig set in advance.  Each of these is the text's word or the default where it is
#: silent; none is read off the printed tables.
PLAIN = ("guess_60cm", Reading())


def crossed_readings() -> list:
    """Every combination of the factors' levels (:data:`FACTORS`).

    Examples
    --------
    >>> len(crossed_readings())
    1296
    """
    return [Reading(*levels) for levels in itertools.product(*FACTORS.values())]


def scaled_views(views, fill, radius_cm, focal_px, centre=_IMAGE_PX / 2) -> np.ndarray:
    """``views`` (9, 6, 2) of a rig at ``radius_cm`` with ``focal_px``, rescaled about the image
    centre so that a 50 cm object at the rig's distance spans ``fill`` of the 512 px image.

    Examples
    --------
    >>> v = np.full((9, 6, 2), 356.0)
    >>> scaled_views(v, 0.5, 100.0, 1024.0)[0, 0].tolist()   # 1024 px focal: 50 cm = 512 px
    [306.0, 306.0]
    """
    scale = fill * _IMAGE_PX * radius_cm / (_OBJECT_CM * focal_px)
    return centre + scale * (np.asarray(views, dtype=float) - centre)


def views_at(rig_views_, rig_label, fill) -> np.ndarray:
    """A labelled rig's exact views (9, 6, 2) at image scale ``fill`` (see :func:`scaled_views`).

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> v = views_at(load_rigs()["in_view"], "in_view", 0.5)
    >>> bool(np.ptp(v) < np.ptp(load_rigs()["in_view"]))
    True
    """
    return scaled_views(rig_views_, fill, *_rig_scale(rig_label))


@functools.cache
def _rig_scale(label):
    from ..rig import rig_parameters, variant_overrides
    parameters = rig_parameters(**variant_overrides(label))
    return parameters["radius_cm"], parameters["focal_px"]


def simulate(views, reading, draws=200, rng=0, workers=1) -> dict:
    """``draws`` realisations of Tables I-V under ``reading`` on exact ``views`` (9, 6, 2) at the
    reading's scale (the views are taken as they are; see :func:`scaled_views`).

    Returns a dict of arrays over the realisations: ``one`` (draws, 7, 3) and ``two`` (draws, 4, 3)
    closest solutions, ``two_counts`` (draws, 4), ``two_roots`` (draws, 4, 3, 3) every real
    root of Table II's triplets (sorted by alpha, NaN padded), ``noise`` (draws, 3, 6, 3) and
    ``noise_unique`` (draws, 3, 6), ``one_unique`` (draws, 7).

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import exact_views
    >>> out = simulate(exact_views(), Reading(), draws=3)
    >>> out["noise"].shape, out["two_counts"].shape
    ((3, 3, 6, 3), (3, 4))
    """
    return simulate_many([views], [reading], draws, rng, workers)[0]


def simulate_many(views, readings, draws=200, rng=0, workers=1) -> list:
    """:func:`simulate` of each ``(views[i], readings[i])``, every problem of them all solved in
    one batch call (threads over its chunks with ``workers``); each reading draws from its own
    generator seeded ``rng`` (common random numbers across readings).

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import exact_views
    >>> a, b = simulate_many([exact_views()] * 2, [Reading(), Reading(views="shared")], draws=4)
    >>> a["one"].shape, bool(np.all(a["noise"][:, :, 0] != b["noise"][:, :, 0]))
    ((4, 7, 3), True)
    """
    blocks, labels = [], None
    for view, reading in zip(views, readings):
        noise = reading.noise() if isinstance(reading, Reading) else reading
        problems, labels = _experiment_problems(np.asarray(view, float), noise,
                                                np.random.default_rng(rng), draws)
        blocks.append(problems)
    problems = np.stack(blocks)                                        # (G, draws, P, 3, 6, 2)
    result = solve_three_views_batch(problems.reshape((-1,) + problems.shape[3:]),
                                     workers=workers)
    shape = problems.shape[:3]
    closest = result.closest(_truth()).reshape(shape + (3,))
    roots = result.invariants.reshape(shape + (3, 3))
    counts = result.counts.reshape(shape)
    index = {label: j for j, label in enumerate(labels)}
    one = [index["one_two", t, _TABLE_I_LEVEL] for t in TABLE_I_TRIPLETS]
    two = [index["one_two", t, _TABLE_I_LEVEL] for t in TABLE_II_TRIPLETS]
    noise_index = np.array([[index["noise", t, k] for k in NOISE_LEVELS]
                            for t in TABLE_NOISE_TRIPLETS])
    return [{"one": c[:, one], "one_unique": n[:, one] == 1, "two": c[:, two],
             "two_counts": n[:, two], "two_roots": r[:, two], "noise": c[:, noise_index],
             "noise_unique": n[:, noise_index] == 1} for c, n, r in zip(closest, counts, roots)]


@functools.cache
def _truth():
    return ground_truth()
