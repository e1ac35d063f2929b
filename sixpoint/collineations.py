"""The two collineations of the paper's Appendix.

``plane_collineation`` sends four image points to the canonical projective basis of P^2,
``space_collineation`` sends five space points to the canonical basis of P^3.  Both follow the
Appendix: its closed form gives the inverse collineation column by column (a point of the
basis times a determinant), and the collineation is its numerical inverse ("by LU
decomposition", as the Appendix suggests).  For numerical conditioning the points are first
moved to their centroid and scaled to unit mean distance (Hartley's normalisation); that
similarity is folded into the returned matrix, so the result still acts on the caller's
coordinates.

References
----------
L. Quan, "Invariants of six points and projective reconstruction from three uncalibrated
images", IEEE PAMI 17(1), 1995, Appendix.
"""

from __future__ import annotations

import numpy as np

from ._validation import (
    RELATIVE_TOLERANCE,
    DegenerateConfigurationError,
    as_points,
    check_distinct,
    check_finite_points,
)

__all__ = ["plane_collineation", "space_collineation", "normalizing_similarity"]


def normalizing_similarity(points: np.ndarray) -> np.ndarray:
    """Similarity moving finite homogeneous ``points`` (n, d+1) to centroid 0, mean distance 1.

    Returns the (d+1, d+1) matrix.  Used for conditioning only.

    Examples
    --------
    >>> S = normalizing_similarity(np.array([[0.0, 0, 1], [2, 0, 1], [0, 2, 1], [2, 2, 1]]))
    >>> y = np.array([[0.0, 0, 1], [2, 2, 1]]) @ S.T
    >>> np.round(y[:, :2], 6) + 0.0
    array([[-0.707107, -0.707107],
           [ 0.707107,  0.707107]])
    """
    euclid = points[:, :-1] / points[:, -1:]
    centroid = euclid.mean(axis=0)
    spread = np.mean(np.linalg.norm(euclid - centroid, axis=1))
    if spread == 0:
        raise DegenerateConfigurationError("all points coincide")
    d = euclid.shape[1]
    similarity = np.eye(d + 1)
    similarity[:d, :d] /= spread
    similarity[:d, d] = -centroid / spread
    return similarity


def _unit_rows(points: np.ndarray) -> np.ndarray:
    return points / np.linalg.norm(points, axis=1, keepdims=True)


def plane_collineation(points) -> np.ndarray:
    """Plane collineation sending four image points to the canonical basis of P^2.

    The returned ``A`` satisfies ``A @ p_i ~ e_i`` for ``e_1 = (1,0,0)``, ``e_2 = (0,1,0)``,
    ``e_3 = (0,0,1)`` and ``e_4 = (1,1,1)`` (equality up to a non-zero factor).

    Parameters
    ----------
    points : array_like, shape (4, 2) or (4, 3)
        Four image points, Euclidean pixels or homogeneous.

    Returns
    -------
    A : ndarray, shape (3, 3)
        The collineation, scaled to unit Frobenius norm.

    Raises
    ------
    ValueError
        Wrong shape, NaN or infinity.
    TypeError
        Non-numeric input.
    DegenerateConfigurationError
        Three of the four points are collinear, two coincide, or one is at infinity.

    References
    ----------
    Quan (1995), Appendix, "Plane collineation".

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import plane_collineation
    >>> p = np.array([[0., 0.], [4., 0.], [0., 3.], [1., 1.]])
    >>> A = plane_collineation(p)
    >>> q = A @ np.array([1., 1., 1.])          # the fourth point
    >>> np.round(q / q[0], 12) + 0.0
    array([1., 1., 1.])
    >>> plane_collineation([[0., 0.], [1., 1.], [2., 2.], [0., 1.]])
    Traceback (most recent call last):
    ...
    sixpoint.DegenerateConfigurationError: `points`: points 1, 2, 3 are collinear
    """
    return plane_collineation_checked(as_points(points, "points", (2, 3), count=4), "points")


def plane_collineation_checked(p: np.ndarray, name: str) -> np.ndarray:
    """:func:`plane_collineation` of homogeneous (4, 3) points; messages name ``name``."""
    check_finite_points(p, name)
    check_distinct(p, name)
    similarity = normalizing_similarity(p)
    q = _unit_rows(p @ similarity.T)

    def delta(i, j, k):  # Δ_ijk of the Appendix, points numbered from 1
        return np.linalg.det(np.array([q[i - 1], q[j - 1], q[k - 1]]))

    for triple in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)):
        if abs(delta(*triple)) < RELATIVE_TOLERANCE:
            raise DegenerateConfigurationError(
                f"`{name}`: points " + "{}, {}, {} are collinear".format(*triple)
            )
    # Appendix: A^{-1} = (p_1 Δ423, p_2 Δ143, p_3 Δ124) in columns
    inverse = np.column_stack([q[0] * delta(4, 2, 3), q[1] * delta(1, 4, 3), q[2] * delta(1, 2, 4)])
    collineation = np.linalg.solve(inverse, similarity)
    return collineation / np.linalg.norm(collineation)


def space_collineation(points) -> np.ndarray:
    """Space collineation sending five space points to the canonical basis of P^3.

    The returned ``A`` satisfies ``A @ P_i ~ e_i`` for the standard basis ``e_1 .. e_4`` and
    ``e_5 = (1,1,1,1)``.

    Parameters
    ----------
    points : array_like, shape (5, 3) or (5, 4)
        Five space points, Euclidean or homogeneous.

    Returns
    -------
    A : ndarray, shape (4, 4)
        The collineation, scaled to unit Frobenius norm.

    Raises
    ------
    ValueError
        Wrong shape, NaN or infinity.
    TypeError
        Non-numeric input.
    DegenerateConfigurationError
        Four of the five points are coplanar, two coincide, or one is at infinity.

    References
    ----------
    Quan (1995), Appendix, "Space collineation".

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import space_collineation
    >>> P = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], float)
    >>> A = space_collineation(P)
    >>> q = A @ np.array([1., 1., 1., 1.])      # the fifth point
    >>> np.round(q / q[0], 12) + 0.0
    array([1., 1., 1., 1.])
    >>> space_collineation([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1]])
    Traceback (most recent call last):
    ...
    sixpoint.DegenerateConfigurationError: `points`: points 1, 2, 3, 4 are coplanar
    """
    return space_collineation_checked(as_points(points, "points", (3, 4), count=5), "points")


def space_collineation_checked(p: np.ndarray, name: str) -> np.ndarray:
    """:func:`space_collineation` of homogeneous (5, 4) points; messages name ``name``."""
    check_finite_points(p, name)
    check_distinct(p, name)
    similarity = normalizing_similarity(p)
    q = _unit_rows(p @ similarity.T)

    def delta(i, j, k, m):  # Δ_ijkl of the Appendix
        return np.linalg.det(np.array([q[i - 1], q[j - 1], q[k - 1], q[m - 1]]))

    for quad in ((1, 2, 3, 4), (1, 2, 3, 5), (1, 2, 4, 5), (1, 3, 4, 5), (2, 3, 4, 5)):
        if abs(delta(*quad)) < RELATIVE_TOLERANCE:
            raise DegenerateConfigurationError(
                f"`{name}`: points " + "{}, {}, {}, {} are coplanar".format(*quad)
            )
    # Appendix: A^{-1} = (p_1 Δ5234, p_2 Δ1534, p_3 Δ1254, p_4 Δ1235) in columns
    inverse = np.column_stack([
        q[0] * delta(5, 2, 3, 4), q[1] * delta(1, 5, 3, 4),
        q[2] * delta(1, 2, 5, 4), q[3] * delta(1, 2, 3, 5),
    ])
    collineation = np.linalg.solve(inverse, similarity)
    return collineation / np.linalg.norm(collineation)
