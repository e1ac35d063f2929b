"""Camera matrices from a solution (Sec. V-A).

In the canonical frames -- points 1-5 at the basis of P^3, image points 1-4 at the basis of
P^2 -- the camera of image j is

    C^(j) = [[c11, 0, 0, 1], [0, c22, 0, 1], [0, 0, c33, 1]],
    c11 = u5 k - 1,  c22 = v5 k - 1,  c33 = w5 k - 1,

with ``k`` fixed by the sixth point.  The paper gives ``k`` by either of two ratios (equal by
relation (3)); :func:`camera_scale` takes the least-squares value of all three equations
``(k s + g) x p6 = 0``, which equals both when they are defined and stays defined when one of
them is 0/0.  The camera in pixels is ``A^-1 C`` with ``A`` the plane collineation.
"""

from __future__ import annotations

import numpy as np

from ._small import norm_first, sum_first

__all__ = ["camera_scale", "paper_camera_scales", "canonical_camera", "pixel_camera"]


def camera_scale(point, p5, p6):
    """``k^(j)`` for solutions ``point`` (4, ...) and canonical images ``p5``, ``p6`` (3, ...).

    The least-squares value of ``(k s + g) x p6 = 0`` with ``C P = k s + g``; plain (not
    conjugated) products, so exact for complex roots too.  Components first; broadcasts
    over the trailing axes.

    Examples
    --------
    >>> from sixpoint.invariants import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0)
    >>> _, p5, p6, _ = view_invariants(problem.views)
    >>> from sixpoint.invariants import space_canonical_point
    >>> k = camera_scale(space_canonical_point(problem.points)[:, None], p5.T, p6.T)
    >>> k.shape
    (3,)
    """
    point, p5, p6 = (np.asarray(v) for v in (point, p5, p6))
    X, Y, Z, T = point[0], point[1], point[2], point[3]
    u5, v5, w5 = p5[0], p5[1], p5[2]
    u6, v6, w6 = p6[0], p6[1], p6[2]
    # component by component, so that no stacked temporaries are made (the kernel's hot path)
    s0, s1, s2 = X * u5, Y * v5, Z * w5                               # s = xyz * p5
    g0, g1, g2 = T - X, T - Y, T - Z                                  # g = t - xyz
    a0, a1, a2 = s1 * w6 - s2 * v6, s2 * u6 - s0 * w6, s0 * v6 - s1 * u6   # a = s x p6
    b0, b1, b2 = g1 * w6 - g2 * v6, g2 * u6 - g0 * w6, g0 * v6 - g1 * u6   # b = g x p6
    with np.errstate(divide="ignore", invalid="ignore"):
        return -(a0 * b0 + a1 * b1 + a2 * b2) / (a0 * a0 + a1 * a1 + a2 * a2)


def paper_camera_scales(invariants, p5, p6):
    """The paper's two expressions for ``k^(j)`` (Sec. V-A), from ``(alpha, beta, gamma)``.

    Examples
    --------
    >>> from sixpoint.invariants import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint.invariants import space_canonical_point
    >>> problem = random_problem(rng=0)
    >>> _, p5, p6, _ = view_invariants(problem.views)
    >>> P = space_canonical_point(problem.points)
    >>> first, second = paper_camera_scales(P[:3] / P[3], p5[0], p6[0])
    >>> bool(np.isclose(first, second) and np.isclose(first, camera_scale(P, p5[0], p6[0])))
    True
    """
    alpha, beta, gamma = invariants
    u5, v5, w5 = p5
    u6, v6, w6 = p6
    first = ((u6 - w6) + w6 * alpha - u6 * gamma) / (u5 * w6 * alpha - u6 * w5 * gamma)
    second = ((u6 - v6) + v6 * alpha - u6 * beta) / (u5 * v6 * alpha - u6 * v5 * beta)
    return first, second


def canonical_camera(k, p5) -> np.ndarray:
    """``C^(j)`` (3, 4, ...) of Sec. V-A from ``k`` (...) and ``(u5, v5, w5)`` (3, ...).

    Examples
    --------
    >>> C = canonical_camera(2.0, [1.0, 1.0, 1.0])
    >>> C.tolist()
    [[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]]
    >>> (C @ np.ones(4)).tolist()                     # point 5 goes to k (u5, v5, w5)
    [2.0, 2.0, 2.0]
    """
    diagonal = np.asarray(p5) * np.asarray(k) - 1                 # c11, c22, c33
    camera = np.zeros((3, 4) + diagonal.shape[1:], dtype=diagonal.dtype)
    for m in range(3):
        camera[m, m] = diagonal[m]
    camera[:, 3] = 1
    return camera


def pixel_camera(camera, inverse_collineation) -> np.ndarray:
    """The camera in the image's own coordinates, ``A^-1 C`` (3, 4, ...), unit Frobenius norm.

    ``camera`` (3, 4, ...); ``inverse_collineation`` (3, 3, ...) is the Appendix's ``A^-1`` of
    the image (components first, batch trailing).

    Examples
    --------
    >>> P = pixel_camera(canonical_camera(2.0, [1.0, 1.0, 1.0]), 2 * np.eye(3))
    >>> round(float(np.linalg.norm(P)), 12)
    1.0
    """
    inverse, camera = np.asarray(inverse_collineation), np.asarray(camera)
    pixel = sum_first([inverse[:, m, None] * camera[m][None] for m in range(3)])  # (3, 4, ...)
    return pixel / norm_first(pixel.reshape((12,) + pixel.shape[2:]))
