"""Six points in three views: every solution, with its cameras (Sec. IV-V)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._small import largest_entry
from ._validation import RELATIVE_TOLERANCE, DegenerateConfigurationError, as_point_stack
from .kernel import (REAL_TOLERANCE, RESIDUAL_TOLERANCE, cameras_from_points, invariants_of_points,
                     kernel_layout, solve_kernel)
from .routes import DEFAULT_METHOD, get_route
from .invariants import view_invariants

__all__ = ["Solution", "DEFAULT_METHOD", "REAL_TOLERANCE", "solve_three_views", "closest_solution",
           "view_invariants", "canonical_points"]


@dataclass(frozen=True)
class Solution:
    """One solution of the six-point three-view problem.

    Attributes
    ----------
    invariants : ndarray, shape (3,)
        ``(alpha, beta, gamma) = (X/T, Y/T, Z/T)`` of point 6 in the frame of points 1-5;
        +-inf (the sign of X, Y, Z) when point 6 is at infinity in that frame (``T = 0``: in
        the plane of points 1, 2, 3).
    point : ndarray, shape (4,)
        Homogeneous ``(X, Y, Z, T)``, unit norm.
    cameras : ndarray, shape (3, 3, 4)
        Each view's projection matrix in that image's own coordinates, acting on the canonical
        space frame (points 1-5 at the standard basis and ``(1, 1, 1, 1)``).
    points : ndarray, shape (6, 4)
        The six points in that frame.
    is_real : bool
        False for a complex root (returned only with ``return_complex=True``); its arrays are
        then complex.
    method : str
        The route that found it.
    residual : float
        Its certificate: the largest distance (in the input's units, px for pixels) between an
        input point and its reprojection through ``cameras``.  A returned solution's residual
        is at most :data:`sixpoint.kernel.RESIDUAL_TOLERANCE` times the largest absolute input
        coordinate.
    """

    invariants: np.ndarray
    point: np.ndarray
    cameras: np.ndarray
    points: np.ndarray
    is_real: bool
    method: str
    residual: float


def canonical_points(point) -> np.ndarray:
    """The six points (6, 4) of the canonical frame, the sixth being ``point`` (4,).

    Examples
    --------
    >>> canonical_points([2.0, 3.0, 4.0, 1.0])[4:].tolist()
    [[1.0, 1.0, 1.0, 1.0], [2.0, 3.0, 4.0, 1.0]]
    """
    point = np.asarray(point)
    basis = np.vstack([np.eye(4), np.ones((1, 4))]).astype(point.dtype)
    return np.vstack([basis, point[None]])


def _check_independent(invariants: np.ndarray, name: str) -> None:
    singular = np.linalg.svd(invariants, compute_uv=False)
    if singular[-1] < RELATIVE_TOLERANCE * singular[0]:
        raise DegenerateConfigurationError(
            f"`{name}`: the views' invariant relations (3) are linearly dependent (two views "
            "seen from the same centre, or a critical configuration); the solutions form a "
            "continuum"
        )


def solve_three_views(views, *, method: str = DEFAULT_METHOD,
                      return_complex: bool = False) -> list[Solution]:
    """Invariants and cameras from six points seen in three uncalibrated views.

    Each view's points 1-4 go to the canonical basis of P^2 (plane collineation), giving the
    relative invariants of relation (3); the three relations are solved for ``X : Y : Z : T``
    of point 6 in the frame of points 1-5 (at most three solutions), the paper's route polishes
    each root by Newton steps on (4)-(6) (as the route says, :data:`sixpoint.routes.ROUTES`), and the cameras
    follow by Sec. V-A.

    Parameters
    ----------
    views : array_like, shape (3, 6, 2) or (3, 6, 3)
        The same six points in three images, pixels or homogeneous.
    method : {"p5", "cubic"}
        ``"cubic"``: the paper's route (resultants, cubic (9) in X/T, then (10) and (4));
        ``"p5"``: the P^5 pencil of the remark in Sec. IV-E.  See README for their accuracy.
    return_complex : bool
        Also return complex roots (``Solution.is_real`` False).

    Returns
    -------
    solutions : list of Solution
        One per real solution (never more than three), sorted by ``alpha``; complex ones
        after them when requested.  Only roots whose cameras reproject the six points (see
        ``Solution.residual``) are solutions; a root at one of points 1-5 is none, and a
        repeated root is returned once.

    Raises
    ------
    ValueError
        Wrong shape, NaN or infinity, not three views of six points, unknown ``method``.
    TypeError
        Non-numeric input.
    DegenerateConfigurationError
        Coincident points, three collinear points among an image's points 1-4, a point at
        infinity, views whose relations (3) are dependent, or no real root that reprojects the
        six points (e.g. four of points 1-5 coplanar in space).

    References
    ----------
    Quan (1995), Sec. IV-D (algorithm) and V-A (cameras).

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import solve_three_views, space_invariants
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0)
    >>> solutions = solve_three_views(problem.views)
    >>> truth = space_invariants(problem.points)
    >>> any(np.allclose(s.invariants, truth, rtol=1e-9) for s in solutions)
    True
    >>> solve_three_views(problem.views[:2])
    Traceback (most recent call last):
    ...
    ValueError: `views` must hold exactly 3 views, got 2
    """
    get_route(method)
    stack = as_point_stack(views, "views", (2, 3), count=6, views=3)
    result = solve_kernel(kernel_layout(stack[None]), method)
    if result["degenerate"][0]:
        # the detailed checks name the view and the points; they run only when needed
        _, _, _, invariants = view_invariants(stack)
        _check_independent(invariants, "views")
        real = result["is_real"][:, 0] & result["finite"][:, 0]
        if np.any(real):
            raise DegenerateConfigurationError(
                "`views`: no root of the cubic is a solution: the smallest reprojection "
                f"residual is {np.min(result['residual'][real, 0]):.2e}, the tolerance "
                f"{RESIDUAL_TOLERANCE * result['scale'][0]:.2e} (a degenerate configuration, "
                "e.g. four of points 1-5 coplanar in space)")
        raise DegenerateConfigurationError("`views`: the cubic of the problem is degenerate")
    keep = [r for r in range(3) if result["accepted"][r, 0]
            and (result["is_real"][r, 0] or return_complex)]
    solutions = []
    for r in keep:
        is_real = bool(result["is_real"][r, 0])
        point = result["points"][:, r, 0]
        camera = np.transpose(cameras_from_points(
            result["points"][:, r:r + 1], result["p5"], result["p6"], result["inverse"]
        )[:, :, 0, :, 0], (2, 0, 1))                                            # (V, 3, 4)
        if is_real:
            point, camera = point.real, camera.real
            sign = np.sign(largest_entry(point))
            point, camera = point * sign, camera * sign
        solutions.append(Solution(invariants_of_points(point), point, camera,
                                  canonical_points(point), is_real, method,
                                  float(result["residual"][r, 0])))
    solutions.sort(key=lambda s: (not s.is_real, float(np.real(s.invariants[0]))))
    return solutions


def closest_solution(solutions, reference):
    """The solution whose invariants are closest to ``reference`` (Euclidean distance): the
    paper's choice among several (Sec. VI-A.2).  For a batch, :meth:`BatchSolutions.closest`.

    Parameters
    ----------
    solutions : list of Solution
    reference : array_like, shape (3,)

    Returns
    -------
    Solution or None
        None when ``solutions`` is empty.

    Examples
    --------
    >>> from sixpoint import space_invariants
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0)
    >>> best = closest_solution(solve_three_views(problem.views), space_invariants(problem.points))
    >>> bool(np.allclose(best.invariants, space_invariants(problem.points), rtol=1e-9))
    True
    >>> closest_solution([], [0.0, 0.0, 0.0]) is None
    True
    """
    reference = np.asarray(reference, dtype=float)
    if not solutions:
        return None
    return min(solutions, key=lambda s: float(np.linalg.norm(s.invariants - reference)))
