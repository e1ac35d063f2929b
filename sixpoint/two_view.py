"""Invariants from two views: Sturm's seven-point fundamental matrix.

The paper claims its three-view parametrisation is numerically better than Sturm's two-view
method.  The two-view route here: the seven-point F (up to three), canonical cameras
``P1 = [I | 0]``, ``P2 = [[e']_x F | e']``, triangulation of the six points, and the space
collineation.  F comes from :func:`seven_point_fundamental` (numpy: the null space of the 7 x 9
system and the cubic ``det(a F1 + (1 - a) F2) = 0``); the study compares it with OpenCV's
``findFundamentalMat(..., cv2.FM_7POINT)`` (:mod:`sixpoint.study.beyond.two_view_study`).
:func:`seven_point_fundamental_batch` and :func:`invariants_from_fundamental_batch` do the same
for N problems at once, up to three matrices per problem padded with NaN, degenerate problems
given NaN instead of an exception.
"""

from __future__ import annotations

import numpy as np

from ._validation import RELATIVE_TOLERANCE, _as_real_array
from .collineations import normalizing_similarity
from .epipolar import skew
from .invariants import space_invariants
from .reconstruction import reconstruct

__all__ = ["seven_point_fundamental", "invariants_from_fundamental",
           "seven_point_fundamental_batch", "invariants_from_fundamental_batch"]


def seven_point_fundamental(x1, x2) -> list[np.ndarray]:
    """All real fundamental matrices (unit norm, ``x2^T F x1 = 0``) of seven matches (7, 2).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=7, n_views=2)
    >>> matrices = seven_point_fundamental(*problem.views)
    >>> 1 <= len(matrices) <= 3, matrices[0].shape
    (True, (3, 3))
    """
    h1, h2 = (np.c_[x, np.ones(7)] for x in (np.asarray(x1, float), np.asarray(x2, float)))
    T1, T2 = normalizing_similarity(h1), normalizing_similarity(h2)
    a, b = h1 @ T1.T, h2 @ T2.T
    system = np.einsum("ni,nj->nij", b, a).reshape(7, 9)
    _, _, vt = np.linalg.svd(system)
    F1, F2 = vt[-1].reshape(3, 3), vt[-2].reshape(3, 3)
    # det(s F1 + (1 - s) F2) is a cubic in s: interpolate it at four points
    samples = np.array([-1.0, 0.0, 1.0, 2.0])
    values = [np.linalg.det(s * F1 + (1 - s) * F2) for s in samples]
    cubic = np.polyfit(samples, values, 3)
    matrices = []
    for root in np.roots(cubic):
        if abs(root.imag) > 1e-8 * max(1.0, abs(root)):
            continue
        F = T2.T @ (root.real * F1 + (1 - root.real) * F2) @ T1
        matrices.append(F / np.linalg.norm(F) * np.sign(F.flat[np.argmax(np.abs(F))]))
    return matrices


def invariants_from_fundamental(F, x1, x2) -> np.ndarray:
    """``(alpha, beta, gamma)`` of the first six matches, from F and canonical cameras.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint import space_invariants
    >>> problem = random_problem(rng=2, n_points=7, n_views=2)
    >>> truth = np.array(space_invariants(problem.points[:6]))
    >>> found = [invariants_from_fundamental(F, *problem.views)
    ...          for F in seven_point_fundamental(*problem.views)]
    >>> bool(min(np.linalg.norm(f - truth) for f in found) < 1e-6)
    True
    """
    _, _, vt = np.linalg.svd(F.T)
    epipole = vt[-1]                                    # F^T e' = 0
    cameras = np.array([np.eye(3, 4), np.c_[skew(epipole) @ F, epipole]])
    points = reconstruct(cameras, np.stack([np.asarray(x1)[:6], np.asarray(x2)[:6]]))
    return np.array(space_invariants(points))


def _matches(value, name, count):
    """``value`` as a finite (N, count, 2) array; the messages name ``name``."""
    array = _as_real_array(value, name)
    if array.ndim != 3 or array.shape[1:] != (count, 2):
        raise ValueError(f"`{name}` must have shape (N, {count}, 2), got {array.shape}")
    return array


def _similarities(points):
    """:func:`~sixpoint.collineations.normalizing_similarity` of N sets of finite points
    (N, n, d) at once: (N, d + 1, d + 1), NaN where every point of a set coincides."""
    n, d = len(points), points.shape[2]
    centroid = points.mean(axis=1)
    spread = np.mean(np.linalg.norm(points - centroid[:, None], axis=2), axis=1)
    spread = np.where(spread == 0, np.nan, spread)
    similarity = np.zeros((n, d + 1, d + 1))
    similarity[:, np.arange(d), np.arange(d)] = 1 / spread[:, None]
    similarity[:, :d, d] = -centroid / spread[:, None]
    similarity[:, d, d] = 1
    return similarity


def seven_point_fundamental_batch(x1, x2):
    """:func:`seven_point_fundamental` of N problems at once (vectorised numpy).

    Parameters
    ----------
    x1, x2 : array_like, shape (N, 7, 2)
        Seven matches in the first and the second view of each problem.

    Returns
    -------
    F : ndarray, shape (N, 3, 3, 3)
        Up to three fundamental matrices per problem (unit norm, ``x2^T F x1 = 0``, largest
        entry positive), in the order of :func:`seven_point_fundamental`, NaN past the last.
    real : ndarray of bool, shape (N, 3)
        Which of the three are matrices; none where a problem is degenerate (all seven points
        of a view coincide, or the cubic vanishes).

    Raises
    ------
    ValueError
        ``x1`` or ``x2`` not of shape (N, 7, 2), NaN or infinity, or shapes that disagree.
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> views = np.stack([random_problem(rng=r, n_points=7, n_views=2).views for r in range(3)])
    >>> F, real = seven_point_fundamental_batch(views[:, 0], views[:, 1])
    >>> F.shape, real.sum(axis=1).tolist() == [len(seven_point_fundamental(*v)) for v in views]
    ((3, 3, 3, 3), True)
    """
    x1, x2 = _matches(x1, "x1", 7), _matches(x2, "x2", 7)
    if x1.shape != x2.shape:
        raise ValueError(f"`x1` and `x2` must have the same shape, got {x1.shape} and {x2.shape}")
    n = len(x1)
    T1, T2 = _similarities(x1), _similarities(x2)
    ones = np.ones((n, 7, 1))
    a = np.concatenate([x1, ones], axis=2) @ np.swapaxes(T1, 1, 2)
    b = np.concatenate([x2, ones], axis=2) @ np.swapaxes(T2, 1, 2)
    usable = np.isfinite(a).all(axis=(1, 2)) & np.isfinite(b).all(axis=(1, 2))
    a, b = np.where(usable[:, None, None], a, 1.0), np.where(usable[:, None, None], b, 1.0)
    system = np.einsum("pni,pnj->pnij", b, a).reshape(n, 7, 9)
    _, _, vt = np.linalg.svd(system)
    F1, F2 = vt[:, -1].reshape(n, 3, 3), vt[:, -2].reshape(n, 3, 3)
    # det(s F1 + (1 - s) F2) is a cubic in s: interpolate it at four points, as the scalar route
    samples = np.array([-1.0, 0.0, 1.0, 2.0])
    values = np.linalg.det(samples[None, :, None, None] * F1[:, None]
                           + (1 - samples)[None, :, None, None] * F2[:, None])     # (N, 4)
    cubic = np.linalg.solve(np.vander(samples, 4), values.T).T                     # (N, 4)
    usable &= cubic[:, 0] != 0
    leading = np.where(usable, cubic[:, 0], 1.0)
    companion = np.zeros((n, 3, 3))
    companion[:, 0] = -cubic[:, 1:] / leading[:, None]
    companion[:, 1, 0] = companion[:, 2, 1] = 1.0
    roots = np.linalg.eigvals(companion)                                           # (N, 3)
    real = usable[:, None] & (np.abs(roots.imag) <= 1e-8 * np.maximum(1.0, np.abs(roots)))
    s = roots.real[:, :, None, None]
    F = (np.swapaxes(T2, 1, 2)[:, None] @ (s * F1[:, None] + (1 - s) * F2[:, None])
         @ T1[:, None])                                                            # (N, 3, 3, 3)
    flat = F.reshape(n, 3, 9)
    largest = np.take_along_axis(flat, np.argmax(np.abs(flat), axis=2)[..., None], axis=2)
    F = F / (np.linalg.norm(flat, axis=2) * np.sign(largest[..., 0]))[..., None, None]
    # real roots first, in the eigenvalues' order, as the scalar route lists them
    order = np.argsort(~real, axis=1, kind="stable")
    F = np.take_along_axis(F, order[:, :, None, None], axis=1)
    real = np.take_along_axis(real, order, axis=1)
    return np.where(real[:, :, None, None], F, np.nan), real


def _triangulate(cameras, views):
    """The linear triangulation of :func:`~sixpoint.reconstruction.reconstruct` for N problems at
    once: cameras (N, V, 3, 4), views (N, V, n, 2) -> unit homogeneous points (N, n, 4)."""
    cameras = cameras / np.max(np.abs(cameras), axis=(2, 3), keepdims=True)
    similarity = _similarities(views.reshape((-1,) + views.shape[2:])).reshape(
        views.shape[:2] + (3, 3))
    cameras = similarity @ cameras
    x = (np.concatenate([views, np.ones(views.shape[:-1] + (1,))], axis=-1)
         @ np.swapaxes(similarity, -1, -2))
    x = x[..., :2] / x[..., 2:]
    rows = [x[..., :1] * cameras[:, :, None, 2] - cameras[:, :, None, 0],
            x[..., 1:] * cameras[:, :, None, 2] - cameras[:, :, None, 1]]     # (N, V, n, 4)
    system = np.stack(rows, axis=2).reshape(views.shape[0], -1, views.shape[2], 4)
    system = np.swapaxes(system, 1, 2)                                     # (N, n, 2V, 4)
    system = system / np.linalg.norm(system, axis=3, keepdims=True)
    # a view whose points all coincide has no similarity: its points are not triangulated
    bad = ~np.isfinite(system).all(axis=(-2, -1))
    system[bad] = np.eye(*system.shape[-2:])
    points = np.linalg.svd(system)[2][..., -1, :]
    points[bad] = np.nan
    return points * np.sign(points[..., -1:] + (points[..., -1:] == 0))


def _space_invariants(points):
    """``(alpha, beta, gamma)`` (N, 3) of N sets of six homogeneous points (N, 6, 4) by the
    Appendix's collineation, as :func:`~sixpoint.invariants.space_invariants`; NaN where four
    of points 1-5 are coplanar or point 6 lies at infinity in the canonical frame."""
    similarity = _similarities(points[:, :5, :3] / points[:, :5, 3:])
    q = points[:, :5] @ np.swapaxes(similarity, 1, 2)
    q = q / np.linalg.norm(q, axis=2, keepdims=True)

    def delta(*quad):
        return np.linalg.det(q[:, [i - 1 for i in quad]])

    planar = np.zeros(len(points), bool)
    for quad in ((1, 2, 3, 4), (1, 2, 3, 5), (1, 2, 4, 5), (1, 3, 4, 5), (2, 3, 4, 5)):
        planar |= ~(np.abs(delta(*quad)) >= RELATIVE_TOLERANCE)
    inverse = np.stack([q[:, 0] * delta(5, 2, 3, 4)[:, None], q[:, 1] * delta(1, 5, 3, 4)[:, None],
                        q[:, 2] * delta(1, 2, 5, 4)[:, None], q[:, 3] * delta(1, 2, 3, 5)[:, None]],
                       axis=2)
    inverse[planar] = np.eye(4)
    point = np.linalg.solve(inverse, similarity @ points[:, 5, :, None])[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        invariants = point[:, :3] / point[:, 3:]
    bad = planar | ~np.isfinite(invariants).all(axis=1)
    return np.where(bad[:, None], np.nan, invariants)


def invariants_from_fundamental_batch(F, x1, x2) -> np.ndarray:
    """:func:`invariants_from_fundamental` of N problems at once (vectorised numpy).

    Parameters
    ----------
    F : array_like, shape (N, 3, 3)
        A fundamental matrix per problem (for instance one of
        :func:`seven_point_fundamental_batch`).
    x1, x2 : array_like, shape (N, n, 2), n >= 6
        The matches; the first six are the points whose invariants are returned.

    Returns
    -------
    invariants : ndarray, shape (N, 3)
        ``(alpha, beta, gamma)`` of each problem's first six points; NaN where ``F`` has NaN
        or the points are degenerate for the space collineation (four of points 1-5
        coplanar, point 6 in the plane of points 1, 2, 3), where the scalar route raises.

    Raises
    ------
    ValueError
        Shapes that disagree or fewer than six matches, NaN or infinity in ``x1`` or ``x2``.
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint import space_invariants
    >>> problem = random_problem(rng=2, n_points=7, n_views=2)
    >>> F, real = seven_point_fundamental_batch(*problem.views[:, None])
    >>> found = invariants_from_fundamental_batch(F[0], *np.repeat(problem.views[:, None], 3, 1))
    >>> truth = space_invariants(problem.points[:6])
    >>> bool(np.nanmin(np.linalg.norm(found - truth, axis=1)) < 1e-6)
    True
    """
    F = _as_real_array(F, "F", allow_nonfinite=True)
    x1, x2 = (_as_real_array(x, name) for x, name in ((x1, "x1"), (x2, "x2")))
    if F.ndim != 3 or F.shape[1:] != (3, 3):
        raise ValueError(f"`F` must have shape (N, 3, 3), got {F.shape}")
    for x, name in ((x1, "x1"), (x2, "x2")):
        if x.ndim != 3 or x.shape[0] != len(F) or x.shape[1] < 6 or x.shape[2] != 2:
            raise ValueError(f"`{name}` must have shape ({len(F)}, n, 2) with n >= 6, "
                             f"got {x.shape}")
    usable = np.isfinite(F).all(axis=(1, 2))
    F = np.where(usable[:, None, None], F, np.eye(3))
    epipole = np.linalg.svd(np.swapaxes(F, 1, 2))[2][:, -1]                # F^T e' = 0
    cross = np.zeros((len(F), 3, 3))
    cross[:, 0, 1], cross[:, 0, 2], cross[:, 1, 2] = -epipole[:, 2], epipole[:, 1], -epipole[:, 0]
    cross = cross - np.swapaxes(cross, 1, 2)
    cameras = np.stack([np.broadcast_to(np.eye(3, 4), (len(F), 3, 4)),
                        np.concatenate([cross @ F, epipole[:, :, None]], axis=2)], axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        points = _triangulate(cameras, np.stack([x1[:, :6], x2[:, :6]], axis=1))
        invariants = _space_invariants(points)
    return np.where(usable[:, None], invariants, np.nan)
