"""Self-calibration from three projective cameras (Sec. V-D), by the absolute dual quadric.

The paper states that a camera can be self-calibrated from six points in three images (its
cameras then being known up to a collineation).  Implemented here for a camera with constant
intrinsics under the assumptions **zero skew, unit aspect ratio and known principal point**
(a camera with an unknown focal length): after moving the principal point to the origin, the
dual image of the absolute conic ``w* = P Q* P^T`` is ``diag(f^2, f^2, 1)`` for every view, which
gives four *linear* equations per view in the ten entries of the absolute dual quadric ``Q*``
(``w12 = w13 = w23 = 0``, ``w11 = w22``).  Three views give 12 equations for the 9 degrees of
freedom of ``Q*``: the minimal data suffice.  The absolute dual quadric is chosen over the Kruppa
equations because it is linear under these assumptions and gives the metric upgrade directly
(``Q* = H diag(1, 1, 1, 0) H^T``).

With a fully unknown constant K (five parameters) three views still give six Kruppa equations in
theory, but no linear method exists: that case is not implemented.  Critical motions (e.g. all
rotations about one axis, as on an orbital rig) leave the linear system a null space of
dimension two or more: the focal length is then not determined, and :func:`self_calibrate` raises
instead of returning a value picked by rounding.  The singular values are returned otherwise,
so that a caller can see how close to critical the data are.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validation import DegenerateConfigurationError, _as_real_array
from .reconstruction import check_cameras

__all__ = ["CRITICAL_TOLERANCE", "SelfCalibration", "self_calibrate", "reference_calibration",
           "metric_points"]

_PAIRS = [(i, j) for i in range(4) for j in range(i, 4)]
#: Singular values of the linear system below this, relative to the largest, count as zero.
CRITICAL_TOLERANCE = 1e-8


def _symmetric(q):
    Q = np.zeros((4, 4))
    for value, (i, j) in zip(q, _PAIRS):
        Q[i, j] = Q[j, i] = value
    return Q


def _quadratic_row(a, b):
    """Coefficients of ``a^T Q b`` in the ten entries of symmetric Q."""
    return np.array([a[i] * b[j] + (a[j] * b[i] if i != j else 0) for i, j in _PAIRS])


@dataclass(frozen=True)
class SelfCalibration:
    """The result of :func:`self_calibrate`.

    Attributes
    ----------
    K : ndarray, shape (3, 3)
    focal : float
        Pixels.
    rectification : ndarray, shape (4, 4)
        H: the metric cameras are ``P @ H``.
    quadric : ndarray, shape (4, 4)
        The absolute dual quadric Q*.
    singular_values : ndarray
        Of the linear system, to see how close to critical the data are.
    """

    K: np.ndarray
    focal: float
    rectification: np.ndarray
    quadric: np.ndarray
    singular_values: np.ndarray


def self_calibrate(cameras, principal_point, scale=1000.0) -> SelfCalibration:
    """Constant K with zero skew, unit aspect ratio and known principal point, from V >= 3
    projective cameras (any frame, e.g. ``Solution.cameras``).

    Parameters
    ----------
    cameras : array_like, shape (V, 3, 4)
    principal_point : (2,) pixels
    scale : float
        A rough focal length (px) for conditioning only.

    Returns
    -------
    SelfCalibration

    Raises
    ------
    ValueError
        Fewer than 3 cameras, a rank-deficient camera, NaN or infinity, a ``principal_point``
        that is not 2 finite numbers, or ``scale`` not positive.
    TypeError
        Non-numeric input.
    DegenerateConfigurationError
        A critical motion (the linear system's two smallest singular values are both below
        ``CRITICAL_TOLERANCE`` of the largest), or the estimated absolute conic is not
        positive (noise, or a near-critical motion).

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import solve_three_views
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=5)                        # focal 800 px, centre (256, 256)
    >>> calibrations = [self_calibrate(s.cameras, (256, 256))
    ...                 for s in solve_three_views(problem.views)]
    >>> bool(min(abs(c.focal - 800) for c in calibrations) < 1e-6 * 800)
    True
    >>> orbit = np.array([[[np.cos(a), 0, np.sin(a), 0], [0, 1, 0, 0], [-np.sin(a), 0, np.cos(a), 5]]
    ...                   for a in (0.0, 0.4, 0.9)])         # rotations about one axis: critical
    >>> self_calibrate(np.einsum("ij,vjk->vik", np.diag([800, 800, 1.0]), orbit), (0, 0))
    Traceback (most recent call last):
    ...
    sixpoint.DegenerateConfigurationError: `cameras`: a critical motion for self-calibration: the linear system has a 2-dimensional null space (singular values below 1e-08 of the largest), so the focal length is not determined
    """
    cameras = check_cameras(cameras, views=3)
    principal_point = _as_real_array(principal_point, "principal_point")
    if principal_point.shape != (2,):
        raise ValueError(f"`principal_point` must be 2 numbers (u, v), got shape "
                         f"{principal_point.shape}")
    if not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"`scale` must be a positive number, got {scale!r}")
    T = np.array([[1 / scale, 0, -principal_point[0] / scale],
                  [0, 1 / scale, -principal_point[1] / scale], [0, 0, 1.0]])
    normal = np.einsum("ij,vjk->vik", T, cameras)
    normal /= np.linalg.norm(normal, axis=(1, 2), keepdims=True)
    rows = []
    for P in normal:
        p1, p2, p3 = P
        rows += [_quadratic_row(p1, p2), _quadratic_row(p1, p3), _quadratic_row(p2, p3),
                 _quadratic_row(p1, p1) - _quadratic_row(p2, p2)]
    system = np.array(rows)
    _, singular, vt = np.linalg.svd(system)
    null = system.shape[1] - int(np.sum(singular >= CRITICAL_TOLERANCE * singular[0]))
    if null >= 2:
        raise DegenerateConfigurationError(
            f"`cameras`: a critical motion for self-calibration: the linear system has a {null}-"
            f"dimensional null space (singular values below {CRITICAL_TOLERANCE:g} of the "
            "largest), so the focal length is not determined")
    Q = _symmetric(vt[-1])
    values, vectors = np.linalg.eigh(Q)
    if np.sum(values > 0) < np.sum(values < 0):    # Q* is positive semi-definite up to sign
        values, vectors = -values[::-1], vectors[:, ::-1]
    order = np.argsort(-values)
    values, vectors = values[order], vectors[:, order]
    values[3] = 0.0                                # enforce rank 3
    Q = (vectors * values) @ vectors.T
    omegas = np.einsum("vij,jk,vlk->vil", normal, Q, normal)
    with np.errstate(divide="ignore", invalid="ignore"):
        omegas = omegas / omegas[:, 2:, 2:]
        squared = float(np.mean((omegas[:, 0, 0] + omegas[:, 1, 1]) / 2))
    if not (np.isfinite(squared) and squared > 0):
        raise DegenerateConfigurationError(
            "`cameras`: the estimated dual image of the absolute conic is not positive "
            "(too much noise, or a critical motion): no focal length")
    focal = float(np.sqrt(squared) * scale)
    H = vectors @ np.diag(np.r_[np.sqrt(np.abs(values[:3])), 1.0])
    K = np.array([[focal, 0, principal_point[0]], [0, focal, principal_point[1]], [0, 0, 1.0]])
    return SelfCalibration(K=K, focal=focal, rectification=H, quadric=Q,
                           singular_values=singular)


def reference_calibration(camera) -> np.ndarray:
    """K (3, 3) of a given camera matrix (RQ decomposition, positive diagonal, K[2, 2] = 1).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> np.round(reference_calibration(random_problem(rng=0).cameras[0]), 6) + 0.0
    array([[800.,   0., 256.],
           [  0., 800., 256.],
           [  0.,   0.,   1.]])
    """
    from scipy.linalg import rq
    K, R = rq(np.asarray(camera, dtype=float)[:, :3])
    signs = np.diag(np.sign(np.diag(K)))
    K = K @ signs
    return K / K[2, 2]


def metric_points(points, rectification) -> np.ndarray:
    """Upgrade projective points (n, 4) to the metric frame: ``X_m = H^-1 X`` (Euclidean
    (n, 3), up to one similarity), with ``H`` the ``rectification`` of :func:`self_calibrate`
    (the metric cameras are ``P @ H``).

    Examples
    --------
    >>> metric_points([[1.0, 2.0, 3.0, 2.0]], np.eye(4)).tolist()
    [[0.5, 1.0, 1.5]]
    """
    metric = np.asarray(points, dtype=float) @ np.linalg.inv(rectification).T
    return metric[:, :3] / metric[:, 3:]
