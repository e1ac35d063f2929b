"""Synthetic problems: random points, cameras looking at them, exact projections.

The problem generator used by the tests and the benchmarks (in the spirit of PoseLib's
``benchmark/problem_generator.h``).  All randomness goes through an ``rng`` argument.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Problem", "look_at_camera", "project", "random_problem", "intrinsics"]


@dataclass(frozen=True)
class Problem:
    """Six (or more) points, their cameras and exact images."""

    points: np.ndarray   # (n, 3) Euclidean
    cameras: np.ndarray  # (V, 3, 4)
    views: np.ndarray    # (V, n, 2) pixels


def intrinsics(focal: float = 800.0, size: int = 512) -> np.ndarray:
    """A (3, 3) calibration matrix: square pixels, zero skew, principal point at the centre.

    Examples
    --------
    >>> intrinsics(1000.0, 640).tolist()
    [[1000.0, 0.0, 320.0], [0.0, 1000.0, 320.0], [0.0, 0.0, 1.0]]
    """
    return np.array([[focal, 0, size / 2], [0, focal, size / 2], [0, 0, 1.0]])


def look_at_camera(centre, target, up=(0.0, 0.0, 1.0), calibration=None) -> np.ndarray:
    """A (3, 4) camera at ``centre`` looking at ``target``, image y-axis down.

    Examples
    --------
    >>> P = look_at_camera([0.0, -5.0, 0.0], [0.0, 0.0, 0.0])
    >>> x = P @ np.array([0.0, 0.0, 0.0, 1.0])
    >>> np.round(x[:2] / x[2], 9) + 0.0                 # the target is at the principal point
    array([256., 256.])
    """
    centre = np.asarray(centre, dtype=float)
    forward = np.asarray(target, dtype=float) - centre
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(up, dtype=float))
    if np.linalg.norm(right) < 1e-9:
        right = np.cross(forward, [1.0, 0.0, 0.0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    rotation = np.array([right, down, forward])
    K = intrinsics() if calibration is None else np.asarray(calibration, dtype=float)
    return K @ np.hstack([rotation, -rotation @ centre[:, None]])


def project(cameras, points) -> np.ndarray:
    """Pixels (V, n, 2) of points (n, 3) or homogeneous (n, 4) through cameras (V, 3, 4).

    Examples
    --------
    >>> project(np.eye(3, 4)[None], [[1.0, 2.0, 4.0]]).tolist()
    [[[0.25, 0.5]]]
    """
    points = np.asarray(points, dtype=float)
    if points.shape[-1] == 3:
        points = np.concatenate([points, np.ones(points.shape[:-1] + (1,))], axis=-1)
    image = np.einsum("vij,nj->vni", np.asarray(cameras, dtype=float), points)
    return image[..., :2] / image[..., 2:]


def random_problem(rng=None, n_points: int = 6, n_views: int = 3, distance: float = 6.0) -> Problem:
    """A generic problem: points uniform in [-1, 1]^3, cameras on a sphere looking at 0.

    Parameters
    ----------
    rng : None, int or numpy.random.Generator
        Seed or generator, passed to :func:`numpy.random.default_rng`.
    n_points, n_views : int
    distance : float
        Radius of the sphere of camera centres.

    Examples
    --------
    >>> problem = random_problem(rng=0)
    >>> problem.views.shape, problem.cameras.shape
    ((3, 6, 2), (3, 3, 4))
    """
    rng = np.random.default_rng(rng)
    points = rng.uniform(-1, 1, (n_points, 3))
    cameras = []
    for _ in range(n_views):
        direction = rng.normal(size=3)
        centre = distance * direction / np.linalg.norm(direction)
        cameras.append(look_at_camera(centre, rng.normal(scale=0.1, size=3),
                                      up=rng.normal(size=3)))
    cameras = np.array(cameras)
    return Problem(points, cameras, project(cameras, points))
