"""Newton polishing of a solution on the original equations (4)-(6).

Each root from a route is refined by a few Newton steps (vectorised over problems and roots) on
``F_1 = F_2 = F_3 = 0`` (three quadrics in P^3, written ``P^T Q_j P``).  A step is kept only
when it lowers the residual, so polishing never makes a root worse.  Arrays are components
first (:mod:`sixpoint._small`): points (4, R, ...), invariants (6, V, ...).
"""

from __future__ import annotations

import numpy as np

from ._small import dot, norm_first, solve3

__all__ = ["equation_residuals", "polish_points"]


def equation_residuals(points, invariants) -> np.ndarray:
    """``F_j(P)`` for points (4, R, ...) and invariants (6, V, ...) -> (V, R, ...).

    Examples
    --------
    >>> from sixpoint.invariants import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint.invariants import space_canonical_point
    >>> problem = random_problem(rng=0)
    >>> _, _, _, i = view_invariants(problem.views)
    >>> r = equation_residuals(space_canonical_point(problem.points)[:, None], i.T)
    >>> r.shape, bool(np.abs(r).max() < 1e-12)
    ((3, 1), True)
    """
    X, Y, Z, T = (points[k][None] for k in range(4))                  # (1, R, ...)
    i = [invariants[m][:, None] for m in range(6)]                     # (V, 1, ...)
    return i[0] * X * Y + i[1] * X * Z + i[2] * X * T + i[3] * Y * Z + i[4] * Y * T + i[5] * Z * T


def _jacobian(points, invariants):
    """``dF_j / dP`` (4, V, R, ...)."""
    X, Y, Z, T = (points[k][None] for k in range(4))
    i = [invariants[m][:, None] for m in range(6)]
    return np.stack([i[0] * Y + i[1] * Z + i[2] * T, i[0] * X + i[3] * Z + i[4] * T,
                     i[1] * X + i[3] * Y + i[5] * T, i[2] * X + i[4] * Y + i[5] * Z])


def polish_points(points: np.ndarray, invariants: np.ndarray, iterations: int = 3) -> np.ndarray:
    """Newton-refine points (4, R, ...) (real or complex) on the equations (6, V, ...).

    Each step is the minimum-norm solution of ``J d = F`` (``d = J^T (J J^T)^-1 F`` for three
    views, the pseudo-inverse for more), which moves the point across the equations and not
    along its own ray; a step is kept only where it lowers the residual.  Unit-norm points out.

    Examples
    --------
    >>> from sixpoint.invariants import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint.invariants import space_canonical_point
    >>> problem = random_problem(rng=0)
    >>> _, _, _, i = view_invariants(problem.views)
    >>> P = space_canonical_point(problem.points)
    >>> rough = P + 1e-6
    >>> better = polish_points(rough[:, None], i.T)[:, 0]
    >>> bool(np.linalg.norm(better - P) < 1e-3 * np.linalg.norm(rough / np.linalg.norm(rough) - P))
    True
    """
    points = points / norm_first(points)
    if iterations == 0:
        return points
    residual = equation_residuals(points, invariants)                  # (V, R, ...)
    best = norm_first(residual)
    for _ in range(iterations):
        jacobian = _jacobian(points, invariants)                       # (4, V, R, ...)
        if jacobian.shape[1] == 3:
            g = {(a, b): dot(jacobian[:, a], jacobian[:, b]) for a in range(3) for b in range(a, 3)}
            gram = np.stack([np.stack([g[min(a, b), max(a, b)] for b in range(3)])
                             for a in range(3)])                       # (3, 3, R, ...)
            y = solve3(gram, residual)
            step = jacobian[:, 0] * y[0] + jacobian[:, 1] * y[1] + jacobian[:, 2] * y[2]
        else:
            matrix = np.moveaxis(jacobian, (0, 1), (-1, -2))           # (R, ..., V, 4)
            rhs = np.moveaxis(residual, 0, -1)[..., None]
            step = np.moveaxis((np.linalg.pinv(matrix) @ rhs)[..., 0], -1, 0)
        candidate = points - step
        candidate = candidate / norm_first(candidate)
        candidate_residual = equation_residuals(candidate, invariants)
        value = norm_first(candidate_residual)
        better = value < best
        points = np.where(better, candidate, points)
        residual = np.where(better, candidate_residual, residual)
        best = np.where(better, value, best)
    return points
