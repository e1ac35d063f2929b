"""RANSAC over six-point samples of three views (after Schaffalitzky, Zisserman, Hartley and
Torr, "A six point solution for structure and motion", ECCV 2000).

generate: the minimal solver on random six-point samples (a batch at a time, through the batch
solver) gives up to three camera triplets per sample;
score: every point is triangulated with each triplet (:func:`sixpoint.reconstruct`) and counted
as an inlier when its largest reprojection error over the three views is below ``threshold``;
refine: the best triplet is re-estimated from its inliers by :func:`bundle_adjust`.

Stopping rule: the standard adaptive count ``log(1 - confidence) / log(1 - w^6)`` with ``w`` the
best inlier ratio so far, capped by ``max_iterations``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import DegenerateConfigurationError, as_point_stack
from ..reconstruction import reconstruct, reprojection_errors
from ..batch import solve_three_views_batch
from ..routes import DEFAULT_METHOD

__all__ = ["RansacResult", "ransac_three_views", "required_iterations", "score", "largest_errors"]


@dataclass(frozen=True)
class RansacResult:
    """Outcome of :func:`ransac_three_views`.

    Attributes
    ----------
    cameras : ndarray, shape (3, 3, 4)
        The best minimal solution's cameras.
    points : ndarray, shape (n, 4)
        All points triangulated with them.
    inliers : ndarray of bool, shape (n,)
    sample : ndarray of int, shape (6,)
        The six points of the best sample.
    iterations : int
        Samples drawn.
    """

    cameras: np.ndarray
    points: np.ndarray
    inliers: np.ndarray
    sample: np.ndarray
    iterations: int


def required_iterations(inlier_ratio: float, confidence: float, sample_size: int = 6) -> float:
    """Samples needed to draw one all-inlier sample with probability ``confidence``.

    Examples
    --------
    >>> round(required_iterations(0.5, 0.99))
    292
    >>> required_iterations(1.0, 0.99)
    1.0
    """
    good = inlier_ratio ** sample_size
    if good <= 0:
        return np.inf
    if good >= 1:
        return 1.0
    return float(np.log(1 - confidence) / np.log(1 - good))


def ransac_three_views(tracks, threshold=1.0, confidence=0.999, max_iterations=2000, rng=None,
                       method=DEFAULT_METHOD, batch=16) -> RansacResult:
    """Robust cameras of three views from n >= 6 point tracks.

    Parameters
    ----------
    tracks : array_like, shape (3, n, 2)
        Pixels of n points in the three views.
    threshold : float
        Inlier threshold on the largest reprojection error over the views (px).
    confidence : float
        Probability of having drawn one all-inlier sample, for the adaptive stopping rule.
    max_iterations : int
    rng : None, int or numpy.random.Generator
        Seed or generator (:func:`numpy.random.default_rng`).
    method : {"p5", "cubic"}
    batch : int
        Samples drawn and solved together (:func:`sixpoint.solve_three_views_batch`); the
        stopping rule is still checked after every sample.

    Returns
    -------
    RansacResult

    Raises
    ------
    ValueError
        Fewer than six points, bad shapes, NaN.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=40)
    >>> tracks = problem.views + np.random.default_rng(1).uniform(-0.3, 0.3, problem.views.shape)
    >>> tracks[:, :8] += np.random.default_rng(2).uniform(-40, 40, (3, 8, 2))   # 8 outliers
    >>> result = ransac_three_views(tracks, threshold=2.0, rng=0)
    >>> int(result.inliers.sum()), bool(result.inliers[:8].any())
    (32, False)
    """
    pixels = _pixels(tracks)
    best, best_count, needed = None, -1, float(max_iterations)
    for iteration, sample, candidates in _hypotheses(pixels, np.random.default_rng(rng), method,
                                                     batch, max_iterations):
        for cameras in candidates:              # score: every real solution by consensus
            points, inliers = score(cameras, pixels, threshold)
            count = int(inliers.sum())
            if count > best_count:
                best_count = count
                best = RansacResult(cameras, points, inliers, np.sort(sample), iteration)
                needed = required_iterations(count / pixels.shape[1], confidence)
        if iteration >= min(needed, max_iterations):
            break
    if best is None:
        raise DegenerateConfigurationError("`tracks`: no six-point sample gave a solution")
    return RansacResult(best.cameras, best.points, best.inliers, best.sample, iteration)


def _pixels(tracks) -> np.ndarray:
    views = as_point_stack(tracks, "tracks", (2, 3), min_count=6, views=3)
    if np.any(np.abs(views[..., 2]) <= 1e-12 * np.abs(views).max(axis=-1)):
        raise ValueError("`tracks` contains a point at infinity")
    return views[..., :2] / views[..., 2:]


def _hypotheses(pixels, rng, method, batch, max_iterations):
    """generate: ``(iteration, sample, cameras (R, 3, 3, 4))`` per random six-point sample, the
    samples solved ``batch`` at a time by the batch solver."""
    n, iteration = pixels.shape[1], 0
    while iteration < max_iterations:
        size = int(min(batch, max_iterations - iteration))
        samples = np.array([rng.choice(n, 6, replace=False) for _ in range(size)])
        solved = solve_three_views_batch(pixels[:, samples].transpose(1, 0, 2, 3), method=method,
                                         return_cameras=True)
        for k, sample in enumerate(samples):
            iteration += 1
            yield iteration, sample, solved.cameras[k, :solved.counts[k]]


def score(cameras, pixels, threshold, refine=False):
    """All points (n, 4) triangulated with ``cameras`` (3, 3, 4) (refined when ``refine``), and
    the inliers (n,): the points whose largest reprojection error over the views is below
    ``threshold`` (px).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=10)
    >>> points, inliers = score(problem.cameras, problem.views, 1.0)
    >>> points.shape, int(inliers.sum())
    ((10, 4), 10)
    """
    points, error = largest_errors(cameras, pixels, refine)
    return points, error < threshold


def largest_errors(cameras, pixels, refine=False):
    """All points (n, 4) triangulated with ``cameras`` (3, 3, 4) (refined on the reprojection
    error when ``refine``: see :func:`sixpoint.reconstruction.reconstruct`), and each one's
    largest reprojection error (n,) over the views (px); inf where it is not finite.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=10)
    >>> _, error = largest_errors(problem.cameras, problem.views)
    >>> bool(error.max() < 1e-9)
    True
    """
    with np.errstate(all="ignore"):
        points = reconstruct(cameras, pixels, refine=refine)
        error = reprojection_errors(cameras, points, pixels).max(axis=0)
    return points, np.where(np.isfinite(error), error, np.inf)
