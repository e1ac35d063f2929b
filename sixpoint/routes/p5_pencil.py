"""The second route: the P^5 form of the remark in Sec. IV-E.

The unknowns are the relative invariants ``I = (XY, XZ, XT, YZ, YT, ZT)`` in P^5, constrained
by the three linear equations ``i^(j) . I = 0`` (one per image) and the two quadrics
``Q1 = I1 I6 - I2 I5 = 0`` and ``Q2 = I1 I6 - I3 I4 = 0``.  The linear equations leave a plane
of P^5, spanned by the known solution ``1 = (1, ..., 1)`` and two directions ``n1``, ``n2``
orthogonal to it.  On a line through ``1``, ``I = a 1 + q`` with ``q = m1 n1 + m2 n2``, and
since ``Q_k(1) = 0``,

    Q_k(a 1 + q) = 2 a B_k(1, q) + Q_k(q)        (B_k the polar bilinear form)

is linear in ``a``.  Eliminating ``a`` between k = 1, 2 leaves the binary cubic

    Q_1(q) B_2(1, q) - Q_2(q) B_1(1, q) = 0      in (m1 : m2),

whose three roots are the three solutions; ``a`` then follows linearly.  No resultant and no
symbolic coefficient is needed, which makes this route an independent check on the paper's.
"""

from __future__ import annotations

import numpy as np

from .._small import norm_first, sum_first
from ..invariants import point_from_relative_invariants

__all__ = ["QUADRICS", "complement_of_ones", "pencil_cubic", "pencil_points", "route"]

# Q1 = I1 I6 - I2 I5 and Q2 = I1 I6 - I3 I4 as symmetric 6 x 6 matrices (Q(I) = I^T S I)
QUADRICS = np.zeros((2, 6, 6))
for _k, (_a, _b) in enumerate(((1, 4), (2, 3))):
    QUADRICS[_k, 0, 5] = QUADRICS[_k, 5, 0] = 0.5
    QUADRICS[_k, _a, _b] = QUADRICS[_k, _b, _a] = -0.5


def complement_of_ones() -> np.ndarray:
    """Orthonormal basis (6, 5) of the hyperplane orthogonal to ``(1, ..., 1)``.

    Examples
    --------
    >>> U = complement_of_ones()
    >>> U.shape, bool(np.allclose(U.T @ U, np.eye(5))), bool(np.allclose(U.T @ np.ones(6), 0))
    ((6, 5), True, True)
    """
    q, _ = np.linalg.qr(np.column_stack([np.ones(6), np.eye(6)[:, :5]]))
    return q[:, 1:]


_COMPLEMENT = complement_of_ones()


def _quadric_forms(u, v):
    """The polar forms ``(B_1(u, v), B_2(u, v))`` of Q1 = I1 I6 - I2 I5, Q2 = I1 I6 - I3 I4,
    for u, v (6, ...)."""
    common = u[0] * v[5] + u[5] * v[0]
    return (0.5 * (common - u[1] * v[4] - u[4] * v[1]),
            0.5 * (common - u[2] * v[3] - u[3] * v[2]))


def _polar_with_ones(v):
    """``(B_1(1, v), B_2(1, v))`` for v (6, ...)."""
    return 0.5 * (v[0] + v[5] - v[1] - v[4]), 0.5 * (v[0] + v[5] - v[2] - v[3])


def _apply_reflector(v, beta, block):
    """``(I - beta v v^T) block`` for reflectors v (m, ...), beta (...) and blocks (m, c, ...)."""
    return block - v[:, None] * (beta * sum_first(v[:, None] * block))[None]


def _null_space_3x5(columns: np.ndarray) -> np.ndarray:
    """Orthonormal null spaces (5, 2, ...) of 3 x 5 matrices given transposed, as (5, 3, ...),
    by Householder QR (the last two columns of Q)."""
    a = np.array(columns, dtype=float)
    reflectors = []
    for k in range(3):
        x = a[k:, k]
        norm = norm_first(x)
        v = x.copy()
        v[0] += np.where(x[0] >= 0, norm, -norm)                 # x - alpha e1
        with np.errstate(divide="ignore"):                      # 2 / |v|^2, 0 for x = 0
            beta = np.where(norm > 0, 1 / (norm * (norm + np.abs(x[0]))), 0.0)
        if k < 2:
            a[k:, k + 1:] = _apply_reflector(v, beta, a[k:, k + 1:])
        reflectors.append((v, beta))
    basis = np.zeros((5, 2) + columns.shape[2:])
    basis[3, 0] = basis[4, 1] = 1.0
    for k in (2, 1, 0):
        basis[k:] = _apply_reflector(*reflectors[k], basis[k:])
    return basis


def pencil_cubic(invariants: np.ndarray):
    """The binary cubic in ``(m1 : m2)`` and the pencil directions.

    ``invariants`` : (6, 3, ...) (components, views, batch) -> coefficients (4, ...) of
    ``m1^3, m1^2 m2, m1 m2^2, m2^3`` and the directions ``n1, n2`` as (6, 2, ...).

    Examples
    --------
    >>> from sixpoint.invariants import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0)
    >>> _, _, _, i = view_invariants(problem.views)
    >>> cubic, directions = pencil_cubic(i.T)
    >>> cubic.shape, directions.shape
    ((4,), (6, 2))
    """
    batch = invariants.shape[2:]
    reduced = np.tensordot(_COMPLEMENT.T, invariants, axes=1)           # (5, 3, ...)
    null = _null_space_3x5(reduced).reshape(5, -1)                       # (5, 2 ...)
    directions = (_COMPLEMENT @ null).reshape((6, 2) + batch)
    n1, n2 = directions[:, 0], directions[:, 1]
    g11, g12, g22 = _quadric_forms(n1, n1), _quadric_forms(n1, n2), _quadric_forms(n2, n2)
    l1, l2 = _polar_with_ones(n1), _polar_with_ones(n2)
    cubic = 0.0
    for k, sign in ((0, 1.0), (1, -1.0)):
        # Q_k(q) B_other(1, q): (g11 m1^2 + 2 g12 m1 m2 + g22 m2^2)(l1 m1 + l2 m2)
        a11, a12, a22 = g11[k], g12[k], g22[k]
        b1, b2 = l1[1 - k], l2[1 - k]
        cubic = cubic + sign * np.stack([a11 * b1, a11 * b2 + 2 * a12 * b1,
                                         2 * a12 * b2 + a22 * b1, a22 * b2])
    return cubic, directions


def pencil_points(roots: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """Points ``(X, Y, Z, T)`` (4, 3, ...) for the cubic's roots (2, 3, ...).

    Examples
    --------
    >>> from sixpoint.invariants import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint.routes.homogeneous_cubic import homogeneous_cubic_roots
    >>> problem = random_problem(rng=0)
    >>> _, _, _, i = view_invariants(problem.views)
    >>> cubic, directions = pencil_cubic(i.T)
    >>> pencil_points(homogeneous_cubic_roots(cubic)[0], directions).shape
    (4, 3)
    """
    q = roots[0][None] * directions[:, 0, None] + roots[1][None] * directions[:, 1, None]
    quadric = _quadric_forms(q, q)                                        # Q_k(q), (3, ...)
    polar = _polar_with_ones(q)                                           # B_k(1, q)
    first = np.abs(polar[0]) >= np.abs(polar[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        a = -np.where(first, quadric[0], quadric[1]) / (2 * np.where(first, polar[0], polar[1]))
    del quadric, polar, first                                             # bound the memory
    q += a                                  # the relative invariants a (1, ..., 1) + q
    del a
    return point_from_relative_invariants(q)


def route(invariants: np.ndarray):
    """``(cubic coefficients (4, ...), back-substitution)`` of this route for (6, 3, ...).

    Examples
    --------
    >>> from sixpoint.invariants import view_invariants
    >>> from sixpoint.simulation import random_problem
    >>> from sixpoint.routes.homogeneous_cubic import homogeneous_cubic_roots
    >>> from sixpoint.invariants import space_canonical_point
    >>> problem = random_problem(rng=0)
    >>> _, _, _, i = view_invariants(problem.views)
    >>> cubic, back = route(i.T)
    >>> points = back(homogeneous_cubic_roots(cubic)[0])
    >>> truth = space_canonical_point(problem.points)
    >>> bool(min(np.linalg.norm(p / p[3] - truth / truth[3]) for p in points.T.real) < 1e-8)
    True
    """
    cubic, directions = pencil_cubic(invariants)
    return cubic, lambda roots: pencil_points(roots, directions)
