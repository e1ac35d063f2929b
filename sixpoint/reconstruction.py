"""Projective reconstruction of n points from V >= 2 cameras (Sec. V-B).

Each view gives the two linear equations ``x (P^3 . X) - P^1 . X = 0`` and
``y (P^3 . X) - P^2 . X = 0`` (the paper writes them for the canonical cameras of Sec. V-A); the
point is the least-squares solution of the 2V homogeneous equations, i.e. the right singular
vector of the smallest singular value.  Image coordinates are first normalised per view
(centroid 0, unit mean distance) and each row scaled to unit norm, for conditioning.
"""

from __future__ import annotations

import numpy as np

from ._validation import _as_real_array, as_point_stack
from .collineations import normalizing_similarity

__all__ = ["reconstruct", "reprojection_errors", "check_cameras"]


def check_cameras(cameras, name: str = "cameras", views: int | None = None) -> np.ndarray:
    """Validate a (V, 3, 4) stack of finite rank-3 cameras; returns them each scaled to largest
    entry 1 (a projective camera's scale is free), so that no product over- or underflows.

    Examples
    --------
    >>> check_cameras(np.ones((2, 3, 4)))
    Traceback (most recent call last):
    ...
    ValueError: `cameras[0]` has rank below 3
    """
    array = _as_real_array(cameras, name)
    if array.ndim != 3 or array.shape[1:] != (3, 4):
        raise ValueError(f"`{name}` must have shape (V, 3, 4), got {array.shape}")
    if views is not None and array.shape[0] < views:
        raise ValueError(f"`{name}` must hold at least {views} cameras, got {array.shape[0]}")
    largest = np.max(np.abs(array), axis=(1, 2), keepdims=True) if array.size else 1.0
    if np.any(largest == 0):
        raise ValueError(f"`{name}[{int(np.flatnonzero(largest == 0)[0])}]` is all zero")
    array = array / largest
    for j, camera in enumerate(array):
        singular = np.linalg.svd(camera, compute_uv=False)
        if singular[-1] <= 1e-12 * singular[0]:
            raise ValueError(f"`{name}[{j}]` has rank below 3")
    return array


def reconstruct(cameras, tracks, refine: bool = False) -> np.ndarray:
    """Triangulate n points seen in V >= 2 views by linear least squares, optionally refined on
    the reprojection error.

    Parameters
    ----------
    cameras : array_like, shape (V, 3, 4)
        Projection matrices (any projective frame, e.g. ``Solution.cameras``).
    tracks : array_like, shape (V, n, 2) or (V, n, 3)
        The n points in each view, pixels or homogeneous, in the cameras' image coordinates.
    refine : bool
        Refine each point by Levenberg-Marquardt on its sum of squared reprojection errors (px),
        the cameras held (:data:`REFINE_ITERATIONS` steps at most).  The linear solution depends
        on the cameras' projective frame; the refined one does not, up to the tolerance.

    Returns
    -------
    points : ndarray, shape (n, 4)
        Homogeneous points, unit norm, in the cameras' space frame.

    Raises
    ------
    ValueError
        Shapes that disagree, fewer than 2 views, a rank-deficient or all-zero camera, NaN or
        infinity, a point at infinity in ``tracks``.
    TypeError
        Non-numeric input.

    References
    ----------
    Quan (1995), Sec. V-B; Hartley and Zisserman, Multiple View Geometry, Sec. 12.2.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import reconstruct
    >>> from sixpoint.simulation import random_problem, project
    >>> problem = random_problem(rng=1)
    >>> X = reconstruct(problem.cameras, problem.views)
    >>> bool(np.allclose(project(problem.cameras, X), problem.views, atol=1e-8))
    True
    >>> reconstruct(problem.cameras[:1], problem.views[:1])
    Traceback (most recent call last):
    ...
    ValueError: `cameras` must hold at least 2 cameras, got 1
    """
    cams = check_cameras(cameras, views=2)                  # each scaled to largest entry 1
    stack = as_point_stack(tracks, "tracks", (2, 3), min_count=1, views=len(cams))
    rows = []
    for camera, view in zip(cams, stack):
        if np.any(np.abs(view[:, 2]) <= 1e-12 * np.abs(view).max(axis=1)):
            raise ValueError("`tracks` contains a point at infinity")
        similarity = normalizing_similarity(view) if len(view) > 1 else np.eye(3)
        camera = similarity @ camera
        x = view @ similarity.T
        x = x[:, :2] / x[:, 2:]
        rows.append(x[:, :1] * camera[2] - camera[0])   # (n, 4)
        rows.append(x[:, 1:] * camera[2] - camera[1])
    system = np.stack(rows, axis=1)                      # (n, 2V, 4)
    system /= np.linalg.norm(system, axis=2, keepdims=True)
    try:
        _, _, vt = np.linalg.svd(system)
    except np.linalg.LinAlgError:                        # not expected after the scaling
        raise ValueError("`tracks`: the triangulation's least-squares problem could not be "
                         "solved (SVD did not converge)") from None
    points = vt[:, -1, :]
    if refine:
        with np.errstate(all="ignore"):
            points = _refine(cams, points, stack[..., :2] / stack[..., 2:])
    return points * np.sign(points[:, -1:] + (points[:, -1:] == 0))



def reprojection_errors(cameras, points, tracks) -> np.ndarray:
    """Pixel distance (V, n) between ``tracks`` (V, n, 2) and the projected ``points`` (n, 4).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=10)
    >>> X = np.c_[problem.points, np.ones(10)]
    >>> e = reprojection_errors(problem.cameras, X, problem.views)
    >>> e.shape, bool(e.max() < 1e-9)
    ((3, 10), True)
    """
    projected = np.einsum("vij,nj->vni", np.asarray(cameras), np.asarray(points))
    projected = projected[..., :2] / projected[..., 2:]
    return np.linalg.norm(projected - np.asarray(tracks)[..., :2], axis=-1)


#: Levenberg-Marquardt steps at most of ``reconstruct(..., refine=True)``.
REFINE_ITERATIONS = 30


def _refine(cameras, points, pixels):
    """Each point (n, 4) moved to a minimum of its sum of squared reprojection errors through
    ``cameras`` (V, 3, 4) to ``pixels`` (V, n, 2): Levenberg-Marquardt on its three coordinates
    other than the largest (held at 1: the homogeneous scale is not a parameter), a damping per
    point, the points not yet settled at once.  A point whose cost is not finite is left as
    it is."""
    def linearise(X, x):
        y = np.einsum("vij,nj->vni", cameras, X)                          # (V, m, 3)
        image = y[..., :2] / y[..., 2:]
        r = image - x                                                     # (V, m, 2)
        J = (cameras[:, None, :2] - image[..., None] * cameras[:, None, 2:]) / y[..., 2:, None]
        return np.einsum("vnr,vnr->n", r, r), r, J                       # J: (V, m, 2, 4)

    n = len(points)
    held = np.argmax(np.abs(points), axis=1)
    X = points / points[np.arange(n), held][:, None]
    free = np.argsort(np.arange(4)[None] == held[:, None], axis=1, kind="stable")[:, :3]
    cost, r, J = linearise(X, pixels)
    damping = np.full(n, 1e-3)
    active = np.flatnonzero(np.isfinite(cost))
    for _ in range(REFINE_ITERATIONS):
        if not active.size:
            break
        f = free[active]
        Jf = np.take_along_axis(J[:, active], f[None, :, None, :], axis=-1)   # (V, m, 2, 3)
        A = np.einsum("vnrk,vnrl->nkl", Jf, Jf)
        g = np.einsum("vnrk,vnr->nk", Jf, r[:, active])
        A_damped = A + (damping[active, None] * np.einsum("nkk->nk", A))[..., None] * np.eye(3)
        try:
            step = -np.linalg.solve(A_damped, g[..., None])[..., 0]
        except np.linalg.LinAlgError:                                      # a singular point
            break
        candidate = X[active].copy()
        np.put_along_axis(candidate, f, np.take_along_axis(candidate, f, axis=1) + step, axis=1)
        new_cost, new_r, new_J = linearise(candidate, pixels[:, active])
        better = np.isfinite(new_cost) & (new_cost < cost[active])
        # settled: a step that gains at most 1e-12 of the cost, or is predicted to gain 1e-15
        settled = ((better & (cost[active] - new_cost <= 1e-12 * cost[active]))
                   | (-np.einsum("nk,nk->n", g, step) <= 1e-15 * cost[active]))
        moved = active[better]
        X[moved], cost[moved] = candidate[better], new_cost[better]
        r[:, moved], J[:, moved] = new_r[:, better], new_J[:, better]
        damping[active] = np.where(better, np.maximum(damping[active] / 3, 1e-12),
                                   damping[active] * 4)
        active = active[~settled & (damping[active] < 1e12) & (cost[active] > 0)]
    return X / np.linalg.norm(X, axis=1, keepdims=True)
