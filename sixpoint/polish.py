"""Newton polishing of a solution on the original equations (4)-(6).

Each root from a route is refined by a few Newton steps on ``F_1 = F_2 = F_3 = 0`` (three
quadrics in P^3, written ``P^T Q_j P``), with the largest coordinate of ``P`` held at 1.
A step is kept only when it lowers the residual, so polishing never makes a root worse.
"""

from __future__ import annotations

import numpy as np

__all__ = ["quadric_matrices", "equation_residuals", "polish_point"]


def quadric_matrices(invariants) -> np.ndarray:
    """Symmetric (..., 4, 4) matrices of ``F_j`` for invariants (..., 6)."""
    i = np.asarray(invariants)
    q = np.zeros(i.shape[:-1] + (4, 4), dtype=i.dtype)
    for value, (a, b) in zip(np.moveaxis(i, -1, 0),
                             ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))):
        q[..., a, b] = q[..., b, a] = value / 2
    return q


def equation_residuals(point, invariants) -> np.ndarray:
    """``F_j(P)`` for a unit-norm point (4,) and invariants (V, 6) -> (V,)."""
    return np.einsum("i,jik,k->j", point, quadric_matrices(invariants), point)


def polish_point(point: np.ndarray, invariants: np.ndarray, iterations: int = 3) -> np.ndarray:
    """Newton-refine a (real or complex) point (4,) on the three equations; unit norm out."""
    quadrics = quadric_matrices(invariants)
    point = point / np.linalg.norm(point)
    best = np.linalg.norm(equation_residuals(point, invariants))
    for _ in range(iterations):
        k = int(np.argmax(np.abs(point)))
        free = [m for m in range(4) if m != k]
        scaled = point / point[k]
        residual = np.einsum("i,jik,k->j", scaled, quadrics, scaled)
        jacobian = 2 * (quadrics @ scaled)[:, free]
        try:
            step = np.linalg.solve(jacobian, residual)
        except np.linalg.LinAlgError:
            break
        candidate = scaled.copy()
        candidate[free] -= step
        candidate /= np.linalg.norm(candidate)
        value = np.linalg.norm(equation_residuals(candidate, invariants))
        if not value < best:
            break
        point, best = candidate, value
    return point
