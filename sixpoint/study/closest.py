"""The paper's choice among several real solutions (Sec. VI-A.2): "the one that is the closest
to the ground truth value is selected", for one problem or a batch, with the number of real
solutions beside it; every room of the study reports its invariants this way.
"""

from __future__ import annotations

import numpy as np

from .._validation import DegenerateConfigurationError
from ..routes import DEFAULT_METHOD
from ..solve import closest_solution as _closest
from ..solve import solve_three_views

__all__ = ["closest_solution", "solve_closest", "closest_in_batch"]


def closest_solution(solutions, truth):
    """``(invariants, n_real)`` of the real solution closest to ``truth``; NaNs if none.

    Examples
    --------
    >>> from sixpoint import solve_three_views
    >>> from sixpoint.study.simulated.experiments import exact_views, ground_truth
    >>> views = exact_views()[:3]
    >>> invariants, count = closest_solution(solve_three_views(views), ground_truth())
    >>> np.round(invariants, 6).tolist(), count
    ([0.526421, 1.880619, 0.745763], 3)
    """
    if not solutions:
        return np.full(3, np.nan), 0
    best = _closest(solutions, truth)
    return best.invariants, len(solutions)


def solve_closest(views, truth, method=DEFAULT_METHOD):
    """:func:`closest_solution` of :func:`solve_three_views`; degenerate draws give NaNs, 0.

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import exact_views, ground_truth
    >>> invariants, count = solve_closest(exact_views()[:3], ground_truth())
    >>> np.round(invariants, 6).tolist(), count
    ([0.526421, 1.880619, 0.745763], 3)
    """
    try:
        return closest_solution(solve_three_views(views, method=method), truth)
    except DegenerateConfigurationError:
        return np.full(3, np.nan), 0


def closest_in_batch(result, truth):
    """Closest real invariants (N, 3) and counts (N,) from a :class:`BatchSolutions`.

    ``truth`` is one reference (3,) for every problem or one per problem (N, 3).

    Examples
    --------
    >>> from sixpoint import solve_three_views_batch
    >>> from sixpoint.study.simulated.experiments import exact_views, ground_truth
    >>> result = solve_three_views_batch(exact_views()[None, :3])
    >>> invariants, counts = closest_in_batch(result, ground_truth())
    >>> np.round(invariants, 6).tolist(), counts.tolist()
    ([[0.526421, 1.880619, 0.745763]], [3])
    """
    return result.closest(truth), result.counts
