"""First-order error model: the Jacobian of the invariants with respect to the 36 image
coordinates, propagated for uniform noise.

For noise uniform in [-k, k] on every coordinate (variance ``k^2 / 3``), the covariance of a
solution's ``(alpha, beta, gamma)`` is ``J J^T k^2 / 3`` to first order, with ``J`` (3, 36) the
derivative of the solution at the given views.  ``J`` is taken by central differences,
following the root closest to the reference solution.
"""

from __future__ import annotations

import numpy as np

from .solve import closest_solution, solve_three_views
from .routes import DEFAULT_METHOD

__all__ = ["invariant_jacobian", "first_order_covariance", "first_order_sd"]


def _follow(views, reference, method):
    solutions = solve_three_views(views, method=method)
    return closest_solution(solutions, reference).invariants


def invariant_jacobian(views, invariants, step=1e-5, method=DEFAULT_METHOD) -> np.ndarray:
    """``d(alpha, beta, gamma) / d(image coordinates)``, shape (3, 36), for views (3, 6, 2).

    ``invariants`` (3,) picks the solution to differentiate (the closest root is followed).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint import space_invariants
    >>> problem = random_problem(rng=0)
    >>> invariant_jacobian(problem.views, space_invariants(problem.points)).shape
    (3, 36)
    """
    views = np.asarray(views, dtype=float)
    reference = np.asarray(invariants, dtype=float)
    jacobian = np.empty((3, views.size))
    for k in range(views.size):
        delta = np.zeros(views.size)
        delta[k] = step
        delta = delta.reshape(views.shape)
        jacobian[:, k] = (_follow(views + delta, reference, method)
                          - _follow(views - delta, reference, method)) / (2 * step)
    return jacobian


def first_order_covariance(views, invariants, noise, method=DEFAULT_METHOD) -> np.ndarray:
    """Covariance (3, 3) of the invariants under uniform noise of +-``noise`` px.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint import space_invariants
    >>> problem = random_problem(rng=0)
    >>> C = first_order_covariance(problem.views, space_invariants(problem.points), 1.0)
    >>> C.shape, bool(np.allclose(C, C.T))
    ((3, 3), True)
    """
    J = invariant_jacobian(views, invariants, method=method)
    return J @ J.T * noise ** 2 / 3


def first_order_sd(views, invariants, noise, method=DEFAULT_METHOD) -> np.ndarray:
    """Predicted standard deviations (3,) of ``(alpha, beta, gamma)`` at +-``noise`` px.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint import space_invariants
    >>> problem = random_problem(rng=0)
    >>> sd1 = first_order_sd(problem.views, space_invariants(problem.points), 1.0)
    >>> sd2 = first_order_sd(problem.views, space_invariants(problem.points), 2.0)
    >>> bool(np.allclose(sd2, 2 * sd1, rtol=1e-4))                 # linear in the noise
    True
    """
    return np.sqrt(np.diag(first_order_covariance(views, invariants, noise, method)))
