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

from ..invariants import point_from_relative_invariants
from .homogeneous_cubic import homogeneous_cubic_roots

__all__ = ["QUADRICS", "complement_of_ones", "pencil_cubic", "solve_p5_pencil"]

# Q1 = I1 I6 - I2 I5 and Q2 = I1 I6 - I3 I4 as symmetric 6 x 6 matrices (Q(I) = I^T S I)
QUADRICS = np.zeros((2, 6, 6))
for _k, (_a, _b) in enumerate(((1, 4), (2, 3))):
    QUADRICS[_k, 0, 5] = QUADRICS[_k, 5, 0] = 0.5
    QUADRICS[_k, _a, _b] = QUADRICS[_k, _b, _a] = -0.5


def complement_of_ones() -> np.ndarray:
    """Orthonormal basis (6, 5) of the hyperplane orthogonal to ``(1, ..., 1)``."""
    q, _ = np.linalg.qr(np.column_stack([np.ones(6), np.eye(6)[:, :5]]))
    return q[:, 1:]


_COMPLEMENT = complement_of_ones()


def pencil_cubic(invariants: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The binary cubic in ``(m1 : m2)`` and the basis ``(n1, n2)``.

    ``invariants`` : (3, 6) -> coefficients (4,) of ``m1^3, m1^2 m2, m1 m2^2, m2^3`` and the
    directions (6, 2).
    """
    reduced = invariants @ _COMPLEMENT                  # (3, 5): rows i^(j) restricted to 1-perp
    _, _, vt = np.linalg.svd(reduced)
    directions = _COMPLEMENT @ vt[3:].T                 # (6, 2): n1, n2
    forms = directions.T @ QUADRICS @ directions        # (2, 2, 2): Q_k(q) as forms in m
    polar = np.ones(6) @ QUADRICS @ directions          # (2, 2):    B_k(1, q) as forms in m
    cubic = np.zeros(4)
    for k, sign in ((0, 1.0), (1, -1.0)):
        g, l = forms[k], polar[1 - k]
        # (g11 m1^2 + 2 g12 m1 m2 + g22 m2^2)(l1 m1 + l2 m2)
        cubic += sign * np.array([
            g[0, 0] * l[0],
            g[0, 0] * l[1] + 2 * g[0, 1] * l[0],
            2 * g[0, 1] * l[1] + g[1, 1] * l[0],
            g[1, 1] * l[1],
        ])
    return cubic, directions


def solve_p5_pencil(invariants: np.ndarray) -> np.ndarray:
    """All solutions ``(X, Y, Z, T)`` (complex, up to three) by the P^5 route.

    ``invariants`` : (3, 6) relative invariants of the three images -> (r, 4) complex points.
    """
    cubic, directions = pencil_cubic(invariants)
    points = []
    for m in homogeneous_cubic_roots(cubic):
        q = directions @ m
        quadric = np.einsum("i,kij,j->k", q, QUADRICS, q)          # Q_k(q)
        polar = np.einsum("i,kij,j->k", np.ones(6), QUADRICS, q)   # B_k(1, q)
        k = int(np.argmax(np.abs(polar)))
        a = -quadric[k] / (2 * polar[k])
        points.append(point_from_relative_invariants(a + q))
    return np.array(points, dtype=complex).reshape(-1, 4)
