"""The vectorised six-point solver: many problems at once, no Python loop over problems.

This is the one formulation of the solver: :func:`sixpoint.solve_three_views` runs it on a
batch of one.  Per problem and view, the canonical coordinates of points 5 and 6 come from the
Appendix's determinants in closed form; the route (:mod:`sixpoint.routes.p5_pencil` or
:mod:`sixpoint.routes.quan_cubic`) gives a binary cubic and a back-substitution; the cubic's
roots come in closed form (:mod:`sixpoint.routes.homogeneous_cubic`); Newton steps polish each
root (:mod:`sixpoint.polish`); the cameras follow by Sec. V-A.  Large batches are processed in
chunks, which bounds the memory of the temporaries.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validation import RELATIVE_TOLERANCE, _as_real_array
from ._small import det3 as _det3, norm_last
from .cameras import camera_scale, canonical_camera, pixel_camera
from .invariants import invariants_from_coordinates, normalize_relative_invariants
from .polish import polish_points
from .routes import p5_pencil, quan_cubic
from .routes.homogeneous_cubic import homogeneous_cubic_roots

__all__ = ["ROUTES", "DEFAULT_METHOD", "REAL_TOLERANCE", "BatchSolutions",
           "solve_three_views_batch", "solve_kernel", "cameras_from_points",
           "canonical_views"]

#: The solver routes: the paper's cubic (Sec. IV-B/C) and the P^5 pencil (Sec. IV-E).
ROUTES = {"cubic": quan_cubic.route, "p5": p5_pencil.route}
#: The default route, the more accurate on ``benchmarks/accuracy.py`` (see README).
DEFAULT_METHOD = "p5"
#: A root counts as real when its imaginary part is below this, relative to its modulus.
REAL_TOLERANCE = 1e-8
_CHUNK = 1 << 15


def canonical_views(points: np.ndarray, with_inverse: bool = True):
    """Closed-form plane collineations of points 1-4 for points (..., 6, 3) per view.

    Returns ``p5``, ``p6`` (..., 3) unit-norm canonical coordinates, ``inverse`` (..., 3, 3)
    the Appendix's ``A^-1`` in the caller's coordinates (None unless ``with_inverse``), and
    ``bad`` (...) flags: a point at
    infinity, two coincident points, or three collinear basis points.

    Examples
    --------
    >>> x = np.c_[[[0, 0], [1, 0], [0, 1], [1, 1], [2, 3], [5, 1]], np.ones(6)]
    >>> p5, p6, inverse, bad = canonical_views(x)
    >>> bool(bad), np.round(inverse @ [1.0, 1.0, 1.0] / (inverse @ [1.0, 1.0, 1.0])[2], 12) + 0.0
    (False, array([1., 1., 1.]))
    """
    w = points[..., 2]
    scale = np.max(np.abs(points[..., :2]), axis=-1)
    at_infinity = np.any(np.abs(w) <= RELATIVE_TOLERANCE * scale, axis=-1)
    safe_w = np.where(np.abs(w) > 0, w, 1.0)
    euclid = points[..., :2] / safe_w[..., None]
    centroid = sum(euclid[..., k, :] for k in range(6))[..., None, :] / 6
    spread = sum(norm_last(euclid[..., k, :] - centroid[..., 0, :]) for k in range(6)) / 6
    spread = np.where(spread > 0, spread, 1.0)
    normal = np.concatenate([(euclid - centroid) / spread[..., None, None],
                             np.ones(euclid.shape[:-1] + (1,))], axis=-1)
    unit = normal / norm_last(normal, keepdims=True)
    closest = np.full(points.shape[:-2], np.inf)
    for a in range(6):
        for b in range(a + 1, 6):
            gap = normal[..., a, :2] - normal[..., b, :2]
            closest = np.minimum(closest, gap[..., 0] ** 2 + gap[..., 1] ** 2)
    coincident = closest < 1e-14
    q1, q2, q3, q4, p5, p6 = (unit[..., k, :] for k in range(6))
    collinear = np.min(np.abs(np.stack([_det3(q1, q2, q3), _det3(q1, q2, q4),
                                        _det3(q1, q3, q4), _det3(q2, q3, q4)])), axis=0)
    collinear = collinear < RELATIVE_TOLERANCE
    l1, l2, l3 = _det3(q4, q2, q3), _det3(q1, q4, q3), _det3(q1, q2, q4)  # Δ423, Δ143, Δ124
    with np.errstate(divide="ignore", invalid="ignore"):
        canonical = [np.stack([_det3(p, q2, q3) / l1, _det3(q1, p, q3) / l2,
                               _det3(q1, q2, p) / l3], axis=-1) for p in (p5, p6)]
    canonical = [c / norm_last(c, keepdims=True) for c in canonical]
    inverse = None
    if with_inverse:
        # Appendix: A^-1 = (q1 Δ423, q2 Δ143, q3 Δ124) in the normalised frame, then undo it
        inverse = np.stack([q1 * l1[..., None], q2 * l2[..., None], q3 * l3[..., None]], -1)
        undo = np.zeros(points.shape[:-2] + (3, 3))
        undo[..., 0, 0] = undo[..., 1, 1] = spread
        undo[..., :2, 2] = centroid[..., 0, :]
        undo[..., 2, 2] = 1.0
        inverse = undo @ inverse
    return canonical[0], canonical[1], inverse, at_infinity | coincident | collinear


def cameras_from_points(points, p5, p6, inverse) -> np.ndarray:
    """Pixel cameras (..., R, 3, 3, 4) of solutions ``points`` (..., R, 4) (Sec. V-A).

    ``p5``, ``p6`` (..., 3, 3): canonical images per view; ``inverse`` (..., 3, 3, 3): each
    view's ``A^-1``.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> views = random_problem(rng=0).views
    >>> out = solve_kernel(np.concatenate([views, np.ones((3, 6, 1))], axis=-1)[None])
    >>> cameras_from_points(out["points"].real, out["p5"], out["p6"], out["inverse"]).shape
    (1, 3, 3, 3, 4)
    """
    points = points[..., :, None, :]                                  # (..., R, 1, 4)
    p5, p6 = p5[..., None, :, :], p6[..., None, :, :]                 # (..., 1, 3, 3)
    k = camera_scale(points, p5, p6)                                  # (..., R, 3)
    return pixel_camera(canonical_camera(k, p5), inverse[..., None, :, :, :])


def solve_kernel(points: np.ndarray, method: str = DEFAULT_METHOD,
                 complex_roots: bool = True, with_inverse: bool = True) -> dict:
    """All three roots of problems ``points`` (N, 3, 6, 3), homogeneous and finite.

    With ``complex_roots=False`` only the real roots are polished (in real arithmetic, the
    batch solver's case); the complex ones are returned unpolished.

    Returns a dict of arrays: ``points`` (N, 3, 4) polished roots (complex), ``is_real``
    (N, 3), ``degenerate`` (N,), ``invariants`` (N, 3, 6), ``p5``, ``p6`` (N, 3, 3) and
    ``inverse`` (N, 3, 3, 3).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> views = random_problem(rng=0).views
    >>> out = solve_kernel(np.concatenate([views, np.ones((3, 6, 1))], axis=-1)[None])
    >>> out["points"].shape, out["is_real"].tolist(), out["degenerate"].tolist()
    ((1, 3, 4), [[True, True, True]], [False])
    """
    with np.errstate(all="ignore"):  # degenerate problems are flagged, not warned about
        return _kernel(points, method, complex_roots, with_inverse)


def _kernel(points, method, complex_roots, with_inverse):
    p5, p6, inverse, bad = canonical_views(points, with_inverse)
    invariants, zero = normalize_relative_invariants(invariants_from_coordinates(p5, p6))
    gram = invariants @ np.swapaxes(invariants, -1, -2)
    dependent = np.linalg.det(gram) < RELATIVE_TOLERANCE ** 2 * np.trace(gram, axis1=-2,
                                                                          axis2=-1) ** 3
    degenerate = np.any(bad | zero, axis=-1) | dependent
    invariants = np.where(degenerate[:, None, None], np.eye(3, 6) + 0.1, invariants)
    cubic, back_substitute = ROUTES[method](invariants)
    roots, valid = homogeneous_cubic_roots(cubic)
    found = back_substitute(roots)
    magnitude = np.max(np.abs(found), axis=-1)
    is_real = np.all(np.abs(found.imag) <= REAL_TOLERANCE * magnitude[..., None], axis=-1)
    if complex_roots:
        polished = polish_points(np.where(is_real[..., None], found.real + 0j, found),
                                 invariants)
    else:
        polished = polish_points(np.where(is_real[..., None], found.real, 1.0), invariants)
    degenerate |= ~valid | ~np.all(np.isfinite(polished), axis=(-2, -1))
    return {"points": polished, "is_real": is_real & ~degenerate[:, None],
            "degenerate": degenerate, "invariants": invariants, "p5": p5, "p6": p6,
            "inverse": inverse}


@dataclass(frozen=True)
class BatchSolutions:
    """Real solutions of N problems, padded to three.

    Attributes
    ----------
    invariants : ndarray, shape (N, 3, 3)
        ``(alpha, beta, gamma)`` of each real solution, sorted by ``alpha``; NaN rows pad the
        missing solutions.
    counts : ndarray of int, shape (N,)
        Number of real solutions (0 for a degenerate problem).
    degenerate : ndarray of bool, shape (N,)
        Problems that were not solved: non-finite input, a point at infinity, coincident
        points, three collinear basis points in a view, dependent views, or a degenerate cubic.
    cameras : ndarray, shape (N, 3, 3, 3, 4), or None
        Per solution, the three pixel cameras (NaN padded); only with ``return_cameras=True``.
    """

    invariants: np.ndarray
    counts: np.ndarray
    degenerate: np.ndarray
    cameras: np.ndarray | None = None


def _solve_chunk(views: np.ndarray, method: str, return_cameras: bool):
    finite = np.all(np.isfinite(views), axis=(1, 2, 3))
    points = np.where(finite[:, None, None, None], views, 1.0)
    if points.shape[-1] == 2:
        points = np.concatenate([points, np.ones(points.shape[:-1] + (1,))], axis=-1)
    zero = np.all(points == 0, axis=-1).any(axis=(1, 2))
    points = np.where(zero[:, None, None, None], 1.0, points)
    result = solve_kernel(points, method, complex_roots=False, with_inverse=return_cameras)
    with np.errstate(all="ignore"):
        return _collect(result, finite & ~zero, return_cameras)


def _collect(result, usable, return_cameras):
    real = result["is_real"] & usable[:, None]
    point = result["points"].real
    point = point * np.where(np.take_along_axis(
        point, np.argmax(np.abs(point), -1)[..., None], -1) < 0, -1.0, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        invariants = np.where(real[..., None], point[..., :3] / point[..., 3:], np.nan)
    order = np.argsort(np.where(real, invariants[..., 0], np.inf), axis=-1, kind="stable")
    invariants = np.take_along_axis(invariants, order[..., None], 1)
    cameras = None
    if return_cameras:
        cameras = cameras_from_points(point, result["p5"], result["p6"], result["inverse"])
        cameras = np.where(real[..., None, None, None], cameras, np.nan)
        cameras = np.take_along_axis(cameras, order[..., None, None, None], 1)
    return invariants, real.sum(axis=-1), result["degenerate"] | ~usable, cameras


def solve_three_views_batch(views, *, method: str = DEFAULT_METHOD,
                            return_cameras: bool = False) -> BatchSolutions:
    """Solve N six-point three-view problems at once (vectorised numpy).

    Same solutions as :func:`sixpoint.solve_three_views` (to rounding), but degenerate problems
    are flagged in ``degenerate`` instead of raising, so one bad problem does not stop the rest.

    Parameters
    ----------
    views : array_like, shape (N, 3, 6, 2) or (N, 3, 6, 3)
        N problems: six points in three images each, pixels or homogeneous.
    method : {"p5", "cubic"}
        The solver route, as in :func:`sixpoint.solve_three_views`.
    return_cameras : bool
        Also return the cameras of every solution.

    Returns
    -------
    BatchSolutions

    Raises
    ------
    ValueError
        ``views`` is not of shape (N, 3, 6, 2|3), or an unknown ``method``.
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import solve_three_views_batch, space_invariants
    >>> from sixpoint.simulation import random_problem
    >>> problems = [random_problem(rng=seed) for seed in range(4)]
    >>> views = np.stack([p.views for p in problems])
    >>> views[3, 0, 1] = views[3, 0, 0]                  # a degenerate problem: coincident points
    >>> result = solve_three_views_batch(views)
    >>> result.counts.tolist(), result.degenerate.tolist()
    ([3, 3, 3, 0], [False, False, False, True])
    >>> truth = space_invariants(problems[0].points)
    >>> bool(np.nanmin(np.linalg.norm(result.invariants[0] - truth, axis=-1)) < 1e-9)
    True
    """
    if method not in ROUTES:
        raise ValueError(f"`method` must be one of {sorted(ROUTES)}, got {method!r}")
    array = _as_real_array(views, "views", allow_nonfinite=True)
    if array.ndim != 4 or array.shape[1:3] != (3, 6) or array.shape[3] not in (2, 3):
        raise ValueError(f"`views` must have shape (N, 3, 6, 2) or (N, 3, 6, 3), got {array.shape}")
    parts = [_solve_chunk(array[start:start + _CHUNK], method, return_cameras)
             for start in range(0, len(array), _CHUNK)] or [
        (np.empty((0, 3, 3)), np.empty(0, int), np.empty(0, bool),
         np.empty((0, 3, 3, 3, 4)) if return_cameras else None)]
    invariants, counts, degenerate, cameras = (
        np.concatenate(x) if x[0] is not None else None for x in zip(*parts))
    return BatchSolutions(invariants, counts, degenerate, cameras)
