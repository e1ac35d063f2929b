"""Choosing the order of the six points (the paper's closing remark: the invariants depend on
which points form the basis).

:func:`best_basis_order` predicts, for candidate orderings, the relative standard deviation of
the invariants under unit pixel noise with the first-order error model (central differences over
the 36 image coordinates, all candidates solved at once by the batch solver) and returns the
ordering with the smallest prediction.
"""

from __future__ import annotations

import numpy as np

from .batch import solve_three_views_batch
from .invariants import space_invariants

__all__ = ["candidate_orders", "predicted_relative_sd", "best_basis_order"]


def candidate_orders() -> np.ndarray:
    """30 orderings (30, 6): each point as the sixth, the other five in the five rotations.
    The first is the default order ``0, 1, 2, 3, 4, 5``.

    Examples
    --------
    >>> orders = candidate_orders()
    >>> orders.shape, orders[0].tolist(), orders[5].tolist()
    ((30, 6), [0, 1, 2, 3, 4, 5], [1, 2, 3, 4, 5, 0])
    """
    orders = []
    for sixth in (5, 0, 1, 2, 3, 4):
        rest = [p for p in range(6) if p != sixth]
        for shift in range(5):
            orders.append(rest[shift:] + rest[:shift] + [sixth])
    return np.array(orders)


def predicted_relative_sd(views, orders, references, step=1e-5) -> np.ndarray:
    """First-order ``|sd| / |invariants|`` (len(orders),) at +-1 px uniform noise.

    ``views`` (3, 6, 2); ``references`` (len(orders), 3): for each ordering, the invariants of the
    solution to follow (e.g. from known 3-D points, or a reconstruction with more points).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint import space_invariants
    >>> problem = random_problem(rng=4)
    >>> orders = candidate_orders()[:2]
    >>> references = [space_invariants(problem.points[o]) for o in orders]
    >>> predicted_relative_sd(problem.views, orders, references).shape
    (2,)
    """
    views = np.asarray(views, dtype=float)
    orders = np.asarray(orders)
    deltas = np.zeros((72,) + views.shape)
    for k in range(36):
        deltas[2 * k].reshape(-1)[k] = step
        deltas[2 * k + 1].reshape(-1)[k] = -step
    # the perturbation is applied in the original point order, then reordered
    base = views[None] + deltas                                        # (72, 3, 6, 2)
    batch = base[:, :, orders].transpose(2, 0, 1, 3, 4).reshape(-1, 3, 6, 2)  # (O * 72, ...)
    result = solve_three_views_batch(batch)
    references = np.repeat(np.asarray(references, dtype=float), 72, axis=0)
    inv = result.closest(references).reshape(len(orders), 36, 2, 3)
    jacobian = (inv[:, :, 0] - inv[:, :, 1]) / (2 * step)              # (O, 36, 3)
    sd = np.sqrt(np.sum(jacobian ** 2, axis=1) / 3)                    # variance 1/3 per coord
    return np.linalg.norm(sd, axis=1) / np.linalg.norm(np.asarray(references[::72]), axis=1)


def best_basis_order(views, points, orders=None):
    """The ordering of the six points with the best predicted conditioning.

    Parameters
    ----------
    views : array_like, shape (3, 6, 2)
    points : array_like, shape (6, 3) or (6, 4)
        The six points in any projective frame (known 3-D points, or a reconstruction from more
        points): they tell which root to follow for each ordering.
    orders : array_like, shape (k, 6), optional
        Candidates (default :func:`candidate_orders`).

    Returns
    -------
    order : ndarray of int, shape (6,)
    predictions : ndarray, shape (k,)
        Predicted relative sd of every candidate (the first is the default order ``0..5``).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=4)
    >>> order, predictions = best_basis_order(problem.views, problem.points)
    >>> bool(predictions.min() <= predictions[0]), len(predictions)
    (True, 30)
    """
    orders = candidate_orders() if orders is None else np.asarray(orders)
    points = np.asarray(points, dtype=float)
    references = np.array([space_invariants(points[o]) for o in orders])
    predictions = predicted_relative_sd(views, orders, references)
    return orders[int(np.argmin(predictions))], predictions
