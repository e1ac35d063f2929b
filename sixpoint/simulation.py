"""Synthetic problems: random points, cameras looking at them, exact projections.

The problem generator used by the tests and the benchmarks (in the spirit of PoseLib's
``benchmark/problem_generator.h``).  All randomness goes through an ``rng`` argument.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Problem", "look_at_camera", "project", "random_problem", "intrinsics", "DEGENERACIES",
           "degenerate_problem", "degenerate_scenes"]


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


#: The kinds of degenerate scene made by :func:`degenerate_problem`, with the number of points
#: each names (indices into points 1-6, 1-based).
DEGENERACIES = {
    "coplanar": 4,      # four of points 1-5 in one plane
    "collinear": 3,     # three of points 1-5 on one line
    "on_line": 2,       # point 6 on the line through two of points 1-5
    "on_plane": 3,      # point 6 in the plane through three of points 1-5
    "coincident": 2,    # two of the six points coincide
    "one_centre": 0,    # the three cameras share one centre
    "equal_views": 0,   # views 1 and 2 are the same image
}


def _unit(rng, size=3):
    direction = rng.normal(size=size)
    return direction / np.linalg.norm(direction)


def degenerate_problem(kind: str, which=(), offset: float = 0.0, rng=None) -> Problem:
    """A scene built degenerate in 3-D (then moved ``offset`` away from it) and projected.

    Starts from :func:`random_problem` and moves points or cameras onto the degenerate locus.
    ``offset`` > 0 moves the last named point (or the cameras) that far off it, in scene units
    (the points span about 2), which makes a near-degenerate scene.

    Parameters
    ----------
    kind : str
        A key of :data:`DEGENERACIES`.
    which : tuple of int
        The 1-based points it names (of points 1-5; 1-6 for ``coincident``), as many as
        ``DEGENERACIES[kind]`` (the last one moves):
        e.g. ``("coplanar", (1, 2, 3, 4))``, ``("on_plane", (1, 2, 3))`` (point 6 moves).
    offset : float
        Distance from the degenerate locus.
    rng : None, int or numpy.random.Generator

    Examples
    --------
    >>> p = degenerate_problem("coplanar", (1, 2, 3, 4), rng=0)
    >>> bool(abs(np.linalg.det(np.c_[p.points[:4], np.ones(4)])) < 1e-12)
    True
    >>> degenerate_problem("coplanar", (1, 2, 3), rng=0)
    Traceback (most recent call last):
    ...
    ValueError: `which` must name 4 of points 1-5 for kind 'coplanar', got (1, 2, 3)
    """
    if kind not in DEGENERACIES:
        raise ValueError(f"`kind` must be one of {sorted(DEGENERACIES)}, got {kind!r}")
    which = tuple(int(k) for k in which)
    size = DEGENERACIES[kind]
    last = 6 if kind == "coincident" else 5
    names = which + ((6,) if kind in ("on_line", "on_plane") else ())
    if (len(which) != size or len(set(which)) != size
            or not all(1 <= k <= last for k in which)):
        raise ValueError(f"`which` must name {size} of points 1-{last} for kind {kind!r}, "
                         f"got {which}")
    rng = np.random.default_rng(rng)
    base = random_problem(rng)
    points, cameras = base.points.copy(), base.cameras.copy()
    index = [k - 1 for k in names]
    if kind in ("coplanar", "collinear", "on_line", "on_plane"):
        anchors, moved = points[index[:-1]], index[-1]
        weights = rng.uniform(-0.5, 1.5, len(anchors) - 1)
        points[moved] = anchors[0] + weights @ (anchors[1:] - anchors[0])
        points[moved] += offset * _unit(rng)
    elif kind == "coincident":
        points[index[1]] = points[index[0]] + offset * _unit(rng)
    elif kind == "one_centre":
        centre = -np.linalg.solve(cameras[0][:, :3], cameras[0][:, 3])
        for j in (1, 2):
            target = rng.normal(scale=0.3, size=3)
            shifted = centre + offset * _unit(rng)
            cameras[j] = look_at_camera(shifted, target, up=rng.normal(size=3))
    else:  # equal_views
        centre = -np.linalg.solve(cameras[0][:, :3], cameras[0][:, 3])
        rotation_part = np.linalg.solve(intrinsics(), cameras[0])[:, :3]
        moved = centre + offset * _unit(rng)
        cameras[1] = intrinsics() @ np.hstack([rotation_part, -rotation_part @ moved[:, None]])
    return Problem(points, cameras, project(cameras, points))


def degenerate_scenes(offset: float = 0.0, rng=0):
    """Every degenerate scene of :data:`DEGENERACIES`: ``(label, Problem)`` pairs.

    All subsets of the points each kind names (5 coplanar quadruples, 10 collinear triples,
    10 lines and 10 planes for point 6, 15 coincident pairs) and the two camera degeneracies,
    each ``offset`` away from the degenerate locus.

    Examples
    --------
    >>> scenes = list(degenerate_scenes())
    >>> len(scenes), scenes[0][0]
    (52, 'coplanar 1,2,3,4')
    """
    import itertools

    generator = np.random.default_rng(rng)
    for kind, size in DEGENERACIES.items():
        pool = range(1, 7) if kind == "coincident" else range(1, 6)
        for which in (itertools.combinations(pool, size) if size else [()]):
            label = f"{kind} {','.join(map(str, which))}".strip()
            yield label, degenerate_problem(kind, which, offset, generator.spawn(1)[0])
