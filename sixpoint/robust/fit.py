"""Robust three-view fitting that recovers the full inlier set: LO-RANSAC, then refinement.

The minimal solution from six noisy points is a rough model, so its consensus misses inliers.
:func:`fit_three_views` follows LO-RANSAC (Chum, Matas and Kittler, "Locally optimized RANSAC",
DAGM 2003), as PoseLib and COLMAP do: whenever a sample's model beats every earlier sample's,
it is re-fitted on its inliers (:func:`sixpoint.robust.bundle_adjust`) and every point
re-classified, repeated while the inlier set grows; the adaptive stopping rule then uses the
optimised count.  At the end the best model is adjusted on its inliers and the points
re-classified with the adjusted cameras, until the inlier set no longer changes.

The minimal models are scored with the linear triangulation (fast); the optimised ones with the
refined triangulation (``reconstruct(..., refine=True)``), whose errors do not depend on the
cameras' projective frame, which the linear triangulation's do, by up to pixels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import DegenerateConfigurationError
from ..reconstruction import reconstruct, reprojection_errors
from ..routes import DEFAULT_METHOD
from .bundle import bundle_adjust
from .ransac import _hypotheses, _pixels, largest_errors, required_iterations

__all__ = ["RobustFit", "fit_three_views"]

#: Evaluations of each local optimisation's adjustment (the final one runs to convergence);
#: an adjustment from a minimal model converges in 10-30.
LOCAL_EVALUATIONS = 20
#: Rounds of adjustment and re-classification at most, in each local optimisation and at the end.
ROUNDS = 10
#: The local optimisation's thresholds, in units of the inlier threshold.
SCHEDULE = (3.0, 2.0, 1.5, 1.0)


@dataclass(frozen=True)
class RobustFit:
    """Outcome of :func:`fit_three_views`.

    Attributes
    ----------
    cameras : ndarray, shape (3, 3, 4)
        The final cameras (projective frame of the adjustment).
    points : ndarray, shape (n, 4)
        All points: the inliers as adjusted, the others triangulated with the final cameras.
    inliers : ndarray of bool, shape (n,)
        Classified with the final cameras.
    rms : float
        Inlier reprojection RMS (px).
    iterations : int
        Samples drawn.
    """

    cameras: np.ndarray
    points: np.ndarray
    inliers: np.ndarray
    rms: float
    iterations: int


def _errors(cameras, pixels):
    """Each point's largest reprojection error (px), triangulated optimally: the linear
    triangulation depends on the cameras' projective frame, by up to pixels."""
    return largest_errors(cameras, pixels, refine=True)[1]


def _adjust(cameras, pixels, chosen, max_nfev):
    subset = pixels[:, chosen]
    with np.errstate(all="ignore"):
        start = reconstruct(cameras, subset)
    return bundle_adjust(cameras, start, subset, max_nfev=max_nfev)


def _local_optimisation(cameras, pixels, threshold):
    """Re-fit a new best model on the points within a shrinking threshold (:data:`SCHEDULE`
    times ``threshold``, after Chum et al.'s iterative scheme), keeping each re-fit whose inlier
    set (at ``threshold``) is larger, while the set grows: ``(cameras, inliers)``."""
    errors = _errors(cameras, pixels)
    inliers = errors < threshold
    for _ in range(ROUNDS):
        grown = False
        for factor in SCHEDULE:
            chosen = errors < factor * threshold
            if chosen.sum() < 6:
                continue
            adjusted = _adjust(cameras, pixels, chosen, LOCAL_EVALUATIONS)
            new_errors = _errors(adjusted.cameras, pixels)
            new = new_errors < threshold
            if new.sum() > inliers.sum():
                cameras, inliers, errors, grown = adjusted.cameras, new, new_errors, True
        if not grown:
            break
    return cameras, inliers


def _final(cameras, pixels, inliers, threshold):
    """Adjust on the inliers and re-classify with the adjusted cameras until the set is the one
    adjusted on, keeping the adjusted model that classifies the most points as inliers:
    ``(cameras, inliers, adjusted inlier points or None)``.  (Re-classifying by triangulation
    with the adjusted cameras can drift towards smaller sets; the largest set met is kept.)"""
    best = (cameras, inliers, None)
    for _ in range(ROUNDS):
        if inliers.sum() < 6:
            break
        adjusted = _adjust(cameras, pixels, inliers, 2000)
        new = _errors(adjusted.cameras, pixels) < threshold
        settled = np.array_equal(new, inliers)
        if new.sum() >= best[1].sum():
            best = (adjusted.cameras, new, adjusted.points if settled else None)
        if settled:
            break
        cameras, inliers = adjusted.cameras, new
    return best


def fit_three_views(tracks, threshold=1.0, confidence=0.999, max_iterations=2000, rng=None,
                    method=DEFAULT_METHOD, batch=16, min_iterations=100) -> RobustFit:
    """Robust cameras and points of three views from n >= 6 point tracks (LO-RANSAC).

    Parameters
    ----------
    tracks : array_like, shape (3, n, 2) or (3, n, 3)
        The n points in the three views, pixels or homogeneous.
    threshold : float
        Inlier threshold on the largest reprojection error over the views (px).
    confidence : float
        Probability of having drawn one all-inlier sample, for the adaptive stopping rule.
    max_iterations, min_iterations : int
        Bounds on the samples drawn; the adaptive rule stops in between (a minimal model from
        noisy points explains fewer points than the all-inlier sample it came from, so the rule
        alone stops early on small sets).
    rng : None, int or numpy.random.Generator
    method : {"p5", "cubic"}
        The solver route of the minimal samples.
    batch : int
        Samples solved together by the batch solver.

    Returns
    -------
    RobustFit

    Raises
    ------
    ValueError
        Fewer than six points, bad shapes, NaN, a track at infinity.
    DegenerateConfigurationError
        No sample gave a solution.

    References
    ----------
    O. Chum, J. Matas and J. Kittler, "Locally optimized RANSAC", DAGM 2003.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=40)
    >>> tracks = problem.views + np.random.default_rng(1).uniform(-0.3, 0.3, problem.views.shape)
    >>> tracks[:, :8] += np.random.default_rng(2).uniform(-40, 40, (3, 8, 2))   # 8 outliers
    >>> fit = fit_three_views(tracks, threshold=1.0, rng=0)
    >>> int(fit.inliers.sum()), bool(fit.inliers[:8].any()), bool(fit.rms < 0.3)
    (32, False, True)
    """
    if not (np.isfinite(threshold) and threshold > 0):
        raise ValueError(f"`threshold` must be a positive number, got {threshold!r}")
    pixels = _pixels(tracks)
    n = pixels.shape[1]
    best, best_count, needed = None, -1, float(max_iterations)
    best_minimal = -1
    iteration = 0
    for iteration, _, candidates in _hypotheses(pixels, np.random.default_rng(rng), method,
                                                batch, max_iterations):
        for cameras in candidates:
            # a minimal model is scored with the linear triangulation (fast); each one that
            # beats every minimal model so far is optimised locally and then scored with the
            # refined triangulation (an optimised count is higher than any minimal one, so
            # comparing with it alone would stop the local optimisation after the first)
            inliers = largest_errors(cameras, pixels)[1] < threshold
            if int(inliers.sum()) <= best_minimal:
                continue
            best_minimal = int(inliers.sum())
            cameras, inliers = _local_optimisation(cameras, pixels, threshold)
            if int(inliers.sum()) > best_count:
                best, best_count = (cameras, inliers), int(inliers.sum())
                needed = required_iterations(best_count / n, confidence)
        if iteration >= min(max(needed, min_iterations), max_iterations):
            break
    if best is None:
        raise DegenerateConfigurationError("`tracks`: no six-point sample gave a solution")
    cameras, inliers, adjusted = _final(best[0], pixels, best[1], threshold)
    with np.errstate(all="ignore"):
        points = reconstruct(cameras, pixels, refine=True)
    if adjusted is not None:
        points[inliers] = adjusted
    rms = float(np.sqrt(np.mean(reprojection_errors(cameras, points[inliers],
                                                    pixels[:, inliers]) ** 2)))
    return RobustFit(cameras, points, inliers, rms, iteration)
