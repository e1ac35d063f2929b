"""The linear solution from many views (the remark of Sec. IV-E).

Stacking relation (3) of V views gives ``M I = 0`` with ``M`` (V, 6).  The paper says that with
five views "a linear solution for the ratios I1 : ... : I6 is possible while ignoring the
quadratic constraints".  Erratum: every row of ``M`` sums to zero, so ``(1, ..., 1)`` solves
``M I = 0`` for any number of views, and for exact data the null space is the pencil spanned by
``1`` and the true ``I`` -- never a single point.  Ignoring both quadrics therefore cannot work.
What does work, linearly: restrict ``I`` to the complement of ``1`` (least squares over all
views gives one direction ``n``, from V >= 4 views), write ``I = a 1 + n`` and fix ``a`` from the
quadrics, each of which is *linear* in ``a`` because ``Q_k(1) = 0``.
"""

from __future__ import annotations

import numpy as np

from ._small import largest_entry
from ._validation import as_point_stack
from .invariants import point_from_relative_invariants
from .kernel import (cameras_from_points, canonical_views, invariants_of_points, kernel_layout,
                    reprojection_residuals)
from .polish import polish_points
from .routes.p5_pencil import QUADRICS, complement_of_ones
from .invariants import view_invariants
from .solve import Solution, canonical_points

__all__ = ["linear_relative_invariants", "solve_many_views", "solve_five_views"]

_COMPLEMENT = complement_of_ones()


def linear_relative_invariants(invariants) -> np.ndarray:
    """``I1 .. I6`` (6,) from the invariants (V, 6) of V >= 4 views, linearly (see above).

    Examples
    --------
    >>> from sixpoint.invariants import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint import space_invariants
    >>> problem = random_problem(rng=2, n_views=4)
    >>> _, _, _, i = view_invariants(problem.views)
    >>> I = linear_relative_invariants(i)
    >>> bool(np.allclose(I[[1, 3, 1]] / I[[5, 5, 2]], space_invariants(problem.points)))
    True
    """
    invariants = np.asarray(invariants, dtype=float)
    _, _, vt = np.linalg.svd(invariants @ _COMPLEMENT)
    n = _COMPLEMENT @ vt[-1]
    quadric = np.einsum("i,kij,j->k", n, QUADRICS, n)          # Q_k(n)
    polar = np.einsum("i,kij,j->k", np.ones(6), QUADRICS, n)   # B_k(1, n)
    a = -(polar @ quadric) / (2 * polar @ polar)               # least squares over k = 1, 2
    return a + n


def solve_many_views(views) -> Solution:
    """Invariants of six points from V >= 4 views by the linear method of Sec. IV-E.

    Parameters
    ----------
    views : array_like, shape (V, 6, 2) or (V, 6, 3)
        The six points in V >= 5 images.

    Returns
    -------
    solution : Solution
        The unique solution; ``cameras`` has shape (V, 3, 4).  With more than the minimal
        data its ``residual`` (the largest reprojection error of the six points) measures the
        fit, not rounding: noisy views are not reprojected exactly.

    Raises
    ------
    ValueError
        Wrong shape, fewer than four views, NaN or infinity.
    TypeError
        Non-numeric input.
    DegenerateConfigurationError
        Coincident points, collinear basis points or a point at infinity in a view.

    References
    ----------
    Quan (1995), Sec. IV-E (with the correction in this module's docstring).

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import solve_many_views, space_invariants
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=4, n_views=4)
    >>> solution = solve_many_views(problem.views)
    >>> bool(np.allclose(solution.invariants, space_invariants(problem.points), rtol=1e-9))
    True
    """

    stack = as_point_stack(views, "views", (2, 3), count=6, min_views=4)
    _, _, _, invariants = view_invariants(stack)     # raises, naming the view and the points
    point = point_from_relative_invariants(linear_relative_invariants(invariants)).real
    point = polish_points(point[:, None], invariants.T)[:, 0]
    point = point * np.sign(largest_entry(point))
    layout = kernel_layout(stack[None])[..., 0]                             # (6, 3, V)
    p5, p6, inverse, _ = canonical_views(layout)
    cameras = cameras_from_points(point[:, None], p5, p6, inverse)          # (3, 4, 1, V)
    residual = reprojection_residuals(point[:, None], p5, p6, inverse,
                                      layout[:, :2] / layout[:, 2:])
    return Solution(invariants_of_points(point), point,
                    np.transpose(cameras[:, :, 0], (2, 0, 1)), canonical_points(point), True,
                    "linear", float(residual[0]))


#: The earlier name: the paper speaks of five views, the linear method needs four.
solve_five_views = solve_many_views
