"""Invariants from two views: Sturm's seven-point fundamental matrix.

The paper claims its three-view parametrisation is numerically better than Sturm's two-view
method.  The two-view route here: the seven-point F (up to three), canonical cameras
``P1 = [I | 0]``, ``P2 = [[e']_x F | e']``, triangulation of the six points, and the space
collineation.  F comes from :func:`seven_point_fundamental` (numpy: the null space of the 7 x 9
system and the cubic ``det(a F1 + (1 - a) F2) = 0``); the study compares it with OpenCV's
``findFundamentalMat(..., cv2.FM_7POINT)`` (:mod:`sixpoint.study.beyond.two_view_study`).
"""

from __future__ import annotations

import numpy as np

from .collineations import normalizing_similarity
from .epipolar import skew
from .invariants import space_invariants
from .reconstruction import reconstruct

__all__ = ["seven_point_fundamental", "invariants_from_fundamental"]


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
