"""Projective bundle adjustment of three (or more) cameras and n points.

Minimises the reprojection error (px) over all cameras and points with
:func:`scipy.optimize.least_squares` (``trf``, sparse Jacobian pattern, robust loss available).

The projective gauge (15 degrees of freedom) is fixed explicitly: the frame is changed so that
camera 1 is ``[I | 0]`` and held; camera 2 has five entries held (the row of its largest
fourth-column entry and one entry of another row: scale, and the four-parameter family
``H = [[I, 0], [v^T, l]]`` that keeps camera 1 at ``[I | 0]``); camera 3 has its largest entry
held (scale); each point has its largest coordinate held (scale).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares
from scipy.sparse import lil_matrix

from ..epipolar import camera_centre
from ..reconstruction import reprojection_errors

__all__ = ["BundleResult", "bundle_adjust"]


@dataclass(frozen=True)
class BundleResult:
    """Refined ``cameras`` (V, 3, 4) and ``points`` (n, 4) (in the gauge frame), the RMS
    reprojection error before and after (px), the optimiser's status message and its number of
    residual evaluations."""

    cameras: np.ndarray
    points: np.ndarray
    rms_before: float
    rms_after: float
    message: str
    evaluations: int = 0


def _gauge_frame(cameras):
    """H with cameras[0] @ H = [I | 0]."""
    first = cameras[0]
    H = np.linalg.inv(np.vstack([first, camera_centre(first)]))
    return H / np.linalg.norm(H)


def _rms(cameras, points, tracks):
    return float(np.sqrt(np.mean(reprojection_errors(cameras, points, tracks) ** 2)))


def bundle_adjust(cameras, points, tracks, loss="linear", f_scale=1.0, max_nfev=500) -> BundleResult:
    """Refine cameras and points on the reprojection error.

    Parameters
    ----------
    cameras : array_like, shape (V, 3, 4), V >= 2
    points : array_like, shape (n, 4)
        Homogeneous points, e.g. from :func:`sixpoint.reconstruct`.
    tracks : array_like, shape (V, n, 2)
        Their pixels.
    loss : str
        ``scipy.optimize.least_squares`` loss ("linear", "huber", "soft_l1", "cauchy", ...).
    f_scale : float
        Inlier scale of the robust loss (px).

    Returns
    -------
    BundleResult

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint.robust import ransac_three_views
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=3, n_points=30)
    >>> tracks = problem.views + np.random.default_rng(0).uniform(-1, 1, problem.views.shape)
    >>> found = ransac_three_views(tracks, threshold=3.0, rng=0)
    >>> result = bundle_adjust(found.cameras, found.points, tracks)
    >>> bool(result.rms_after < result.rms_before)
    True
    """
    cameras = np.asarray(cameras, dtype=float)
    points = np.asarray(points, dtype=float)
    tracks = np.asarray(tracks, dtype=float)[..., :2]
    V, n = tracks.shape[:2]
    rms_before = _rms(cameras, points, tracks)
    H = _gauge_frame(cameras)
    cams = cameras @ H
    cams = cams / np.linalg.norm(cams, axis=(1, 2), keepdims=True)
    pts = points @ np.linalg.inv(H).T
    pts = pts / np.linalg.norm(pts, axis=1, keepdims=True)
    # which entries are free
    free_cam = np.ones((V, 3, 4), bool)
    free_cam[0] = False
    row = int(np.argmax(np.abs(cams[1, :, 3])))
    other = (row + 1) % 3
    free_cam[1, row, :] = False
    free_cam[1, other, 0] = False
    if V > 2:
        for v in range(2, V):
            free_cam[v].flat[np.argmax(np.abs(cams[v]))] = False
    held_point = np.argmax(np.abs(pts), axis=1)
    free_pt = np.ones((n, 4), bool)
    free_pt[np.arange(n), held_point] = False
    n_cam = int(free_cam.sum())

    def unpack(x):
        c = cams.copy()
        c[free_cam] = x[:n_cam]
        p = pts.copy()
        p[free_pt] = x[n_cam:]
        return c, p

    def residuals(x):
        c, p = unpack(x)
        projected = np.einsum("vij,nj->vni", c, p)
        return (projected[..., :2] / projected[..., 2:] - tracks).ravel()

    sparsity = lil_matrix((V * n * 2, n_cam + 3 * n), dtype=int)
    offsets = np.concatenate([[0], np.cumsum(free_cam.reshape(V, -1).sum(axis=1))])
    for v in range(V):
        columns = np.arange(offsets[v], offsets[v + 1])
        rows = (v * n + np.arange(n)) * 2
        for r in (0, 1):
            for col in columns:
                sparsity[rows + r, col] = 1
        for k in range(3):
            sparsity[rows, n_cam + 3 * np.arange(n) + k] = 1
            sparsity[rows + 1, n_cam + 3 * np.arange(n) + k] = 1
    x0 = np.concatenate([cams[free_cam], pts[free_pt]])
    solution = least_squares(residuals, x0, jac_sparsity=sparsity, method="trf", loss=loss,
                             f_scale=f_scale, x_scale="jac", max_nfev=max_nfev)
    c, p = unpack(solution.x)
    refined_cams = c @ np.linalg.inv(H)
    refined_pts = p @ H.T
    refined_cams /= np.linalg.norm(refined_cams, axis=(1, 2), keepdims=True)
    refined_pts /= np.linalg.norm(refined_pts, axis=1, keepdims=True)
    return BundleResult(refined_cams, refined_pts, rms_before,
                        _rms(refined_cams, refined_pts, tracks), solution.message,
                        int(solution.nfev))
