"""Newton polishing of a solution on the original equations (4)-(6).

Each root from a route is refined by a few Newton steps (vectorised over problems and roots) on ``F_1 = F_2 = F_3 = 0`` (three
quadrics in P^3, written ``P^T Q_j P``), with the largest coordinate of ``P`` held at 1.
A step is kept only when it lowers the residual, so polishing never makes a root worse.
"""

from __future__ import annotations

import numpy as np

from ._small import norm_last, solve3, sum_last

__all__ = ["equation_residuals", "polish_points"]


def equation_residuals(points, invariants) -> np.ndarray:
    """``F_j(P)`` for points (..., R, 4) and invariants (..., V, 6) -> (..., R, V).

    Examples
    --------
    >>> from sixpoint.solve import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint.invariants import space_canonical_point
    >>> problem = random_problem(rng=0)
    >>> _, _, _, i = view_invariants(problem.views)
    >>> r = equation_residuals(space_canonical_point(problem.points)[None], i)
    >>> r.shape, bool(np.abs(r).max() < 1e-12)
    ((1, 3), True)
    """
    X, Y, Z, T = (points[..., :, None, k] for k in range(4))          # (..., R, 1)
    i = [invariants[..., None, :, m] for m in range(6)]                # (..., 1, V)
    return i[0] * X * Y + i[1] * X * Z + i[2] * X * T + i[3] * Y * Z + i[4] * Y * T + i[5] * Z * T


def _jacobian(points, invariants):
    """``dF_j / dP`` (..., R, V, 4)."""
    X, Y, Z, T = (points[..., :, None, k] for k in range(4))
    i = [invariants[..., None, :, m] for m in range(6)]
    return np.stack([i[0] * Y + i[1] * Z + i[2] * T, i[0] * X + i[3] * Z + i[4] * T,
                     i[1] * X + i[3] * Y + i[5] * T, i[2] * X + i[4] * Y + i[5] * Z], axis=-1)


def polish_points(points: np.ndarray, invariants: np.ndarray, iterations: int = 3) -> np.ndarray:
    """Newton-refine points (..., R, 4) (real or complex) on the equations (..., V, 6).

    Each step is the minimum-norm solution of ``J d = F`` (``d = J^T (J J^T)^-1 F`` for three
    views, the pseudo-inverse for more), which moves the point across the equations and not
    along its own ray; a step is kept only where it lowers the residual.  Unit-norm points out.

    Examples
    --------
    >>> from sixpoint.solve import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint.invariants import space_canonical_point
    >>> problem = random_problem(rng=0)
    >>> _, _, _, i = view_invariants(problem.views)
    >>> P = space_canonical_point(problem.points)
    >>> rough = P + 1e-6
    >>> better = polish_points(rough[None], i)[0]
    >>> bool(np.linalg.norm(better - P) < 1e-3 * np.linalg.norm(rough / np.linalg.norm(rough) - P))
    True
    """
    points = points / norm_last(points, keepdims=True)
    residual = equation_residuals(points, invariants)
    best = norm_last(residual)
    for _ in range(iterations):
        jacobian = _jacobian(points, invariants)                       # (..., R, V, 4)
        if jacobian.shape[-2] == 3:
            gram = sum_last(jacobian[..., :, None, :] * jacobian[..., None, :, :])
            y = solve3(gram, residual)
            step = (jacobian[..., 0, :] * y[..., 0, None] + jacobian[..., 1, :] * y[..., 1, None]
                    + jacobian[..., 2, :] * y[..., 2, None])
        else:
            step = (np.linalg.pinv(jacobian) @ residual[..., None])[..., 0]
        candidate = points - step
        candidate = candidate / norm_last(candidate, keepdims=True)
        candidate_residual = equation_residuals(candidate, invariants)
        value = norm_last(candidate_residual)
        better = (value < best)[..., None]
        points = np.where(better, candidate, points)
        residual = np.where(better, candidate_residual, residual)
        best = np.where(better[..., 0], value, best)
    return points
