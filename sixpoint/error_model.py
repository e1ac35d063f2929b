"""First-order error model: the Jacobian of the invariants with respect to the 36 image
coordinates, propagated for uniform noise.

For noise uniform in [-k, k] on every coordinate (variance ``k^2 / 3``), the covariance of a
solution's ``(alpha, beta, gamma)`` is ``J J^T k^2 / 3`` to first order, with ``J`` (3, 36) the
derivative of the solution at the given views.  ``J`` is taken by central differences,
following the root closest to the reference solution, all perturbed problems in one batch call.
"""

from __future__ import annotations

import numpy as np

from ._validation import DegenerateConfigurationError
from .batch import solve_three_views_batch
from .routes import DEFAULT_METHOD

__all__ = ["invariant_jacobian", "first_order_covariance", "first_order_sd"]


def invariant_jacobian(views, invariants, step=1e-5, method=DEFAULT_METHOD) -> np.ndarray:
    """``d(alpha, beta, gamma) / d(image coordinates)``, shape (3, 36), for views (3, 6, 2).

    Central differences: the 72 perturbed problems are solved in one batch call
    (:func:`sixpoint.solve_three_views_batch`), and ``invariants`` (3,) picks the solution to
    differentiate (the closest root of each perturbed problem is followed).

    Raises
    ------
    DegenerateConfigurationError
        A perturbed problem has no solution (the views are at a degenerate configuration).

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
    size = views.size
    deltas = np.zeros((size, 2, size))
    deltas[np.arange(size), 0, np.arange(size)] = step
    deltas[np.arange(size), 1, np.arange(size)] = -step
    perturbed = views[None] + deltas.reshape((2 * size,) + views.shape)
    closest = solve_three_views_batch(perturbed, method=method).closest(reference)
    if np.isnan(closest).any():
        raise DegenerateConfigurationError(
            "`views`: a perturbed problem has no solution; the Jacobian is not defined here")
    closest = closest.reshape(size, 2, 3)
    return ((closest[:, 0] - closest[:, 1]) / (2 * step)).T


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
