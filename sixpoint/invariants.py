"""Invariants of six points in space and in an image, and the relation (3) between them.

Sec. II-III of Quan (1995).  In space, points 1-5 go to the canonical basis of P^3 and the
sixth point's coordinates ``(X, Y, Z, T)`` give the three absolute invariants
``alpha = X/T``, ``beta = Y/T``, ``gamma = Z/T``.  In an image, points 1-4 go to the canonical
basis of P^2; the images ``(u5, v5, w5)`` and ``(u6, v6, w6)`` of points 5 and 6 give the
relative invariants ``i1 .. i6`` of Sec. III-E, and the relation (3)

    i1 XY + i2 XZ + i3 XT + i4 YZ + i5 YT + i6 ZT = 0

ties the two together for any uncalibrated camera.
"""

from __future__ import annotations

import numpy as np

from ._validation import (
    RELATIVE_TOLERANCE,
    DegenerateConfigurationError,
    _as_real_array,
    as_point_stack,
    as_points,
    check_distinct,
    check_finite_points,
)
from ._small import largest_entry, norm_first, sum_first
from .collineations import plane_collineation_checked, space_collineation_checked

__all__ = [
    "space_canonical_point",
    "space_invariants",
    "image_basis_coordinates",
    "canonical_view",
    "point_from_relative_invariants",
    "normalize_relative_invariants",
    "image_invariants",
    "invariants_from_coordinates",
    "space_relative_invariants",
    "relation_residual",
    "view_invariants",
]


def space_canonical_point(X) -> np.ndarray:
    """Homogeneous coordinates ``(X, Y, Z, T)`` of point 6 in the frame of points 1-5.

    Parameters
    ----------
    X : array_like, shape (6, 3) or (6, 4)
        Six space points, Euclidean or homogeneous.

    Returns
    -------
    point : ndarray, shape (4,)
        Unit-norm homogeneous coordinates of point 6 after the space collineation.

    Raises
    ------
    DegenerateConfigurationError
        Four of points 1-5 coplanar, or two of the six points coincide.

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import paper_points
    >>> P = space_canonical_point(paper_points())
    >>> [round(float(v), 6) for v in P[:3] / P[3]]
    [0.526421, 1.880619, 0.745763]
    """
    points = as_points(X, "X", (3, 4), count=6)
    check_distinct(points, "X")
    point = space_collineation_checked(points[:5], "X") @ points[5]
    return point / np.linalg.norm(point)


def space_invariants(X) -> np.ndarray:
    """The three projective invariants of six points in space (Sec. II, III-A).

    Points 1-5 are sent to the canonical basis of P^3 by the space collineation of the
    Appendix; point 6 becomes ``(X, Y, Z, T)`` and the invariants are its non-homogeneous
    coordinates.

    Parameters
    ----------
    X : array_like, shape (6, 3) or (6, 4)
        Six space points, Euclidean or homogeneous.

    Returns
    -------
    invariants : ndarray, shape (3,)
        ``(alpha, beta, gamma) = (X/T, Y/T, Z/T)`` of point 6.

    Raises
    ------
    ValueError
        Wrong shape, NaN or infinity.
    TypeError
        Non-numeric input.
    DegenerateConfigurationError
        Four of points 1-5 are coplanar, two points coincide, or point 6 lies in the plane of
        points 1, 2, 3 (then ``T = 0`` and the invariants are infinite).

    References
    ----------
    Quan (1995), Sec. III-A and Appendix.

    Examples
    --------
    The six points of the paper's simulation (Sec. VI-A.1, cm):

    >>> from sixpoint import space_invariants
    >>> X = [[2, 0, 12], [0, 6, 0], [12, 0, 14], [0, 6, 6], [-1.5, 19.5, 0], [0, 12, 12]]
    >>> np.round(space_invariants(X), 6)
    array([0.526421, 1.880619, 0.745763])
    >>> space_invariants([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [0, 0, 1], [1, 2, 3]])
    Traceback (most recent call last):
    ...
    sixpoint.DegenerateConfigurationError: `X`: points 1, 2, 3, 4 are coplanar
    """
    point = space_canonical_point(X)
    if abs(point[3]) < RELATIVE_TOLERANCE:
        raise DegenerateConfigurationError(
            "`X`: point 6 lies in the plane of points 1, 2, 3, so T = 0 and X/T, Y/T, Z/T are "
            "infinite"
        )
    return point[:3] / point[3]


def image_basis_coordinates(x) -> tuple[np.ndarray, np.ndarray]:
    """Images of points 5 and 6 after the plane collineation of points 1-4 (Sec. III-B).

    Parameters
    ----------
    x : array_like, shape (6, 2) or (6, 3)
        Six image points, pixels or homogeneous.

    Returns
    -------
    p5, p6 : ndarray, shape (3,)
        ``(u5, v5, w5)`` and ``(u6, v6, w6)``, each of unit norm.

    Raises
    ------
    DegenerateConfigurationError
        Three of points 1-4 collinear, two points coincide, or a point at infinity.

    Examples
    --------
    >>> p5, p6 = image_basis_coordinates([[0, 0], [1, 0], [0, 1], [1, 1], [2, 3], [5, 1]])
    >>> p5.shape, bool(abs(np.linalg.norm(p6) - 1) < 1e-12)
    ((3,), True)
    """
    _, p5, p6 = canonical_view(as_points(x, "x", (2, 3), count=6), "x")
    return p5, p6


def canonical_view(points: np.ndarray, name: str):
    """``(A, p5, p6)``: the plane collineation of homogeneous ``points`` (6, 3) and the unit-norm
    canonical images of points 5 and 6; messages name ``name``.

    Examples
    --------
    >>> x = np.c_[[[0, 0], [1, 0], [0, 1], [1, 1], [2, 3], [5, 1]], np.ones(6)]
    >>> A, p5, p6 = canonical_view(x, "x")
    >>> q = A @ x[3]
    >>> np.round(q / q[0], 12) + 0.0
    array([1., 1., 1.])
    """
    check_finite_points(points, name)
    check_distinct(points, name)
    collineation = plane_collineation_checked(points[:4], name)
    transformed = points[4:] @ collineation.T
    transformed /= np.linalg.norm(transformed, axis=1, keepdims=True)
    return collineation, transformed[0], transformed[1]


def invariants_from_coordinates(p5, p6) -> np.ndarray:
    """Relative invariants ``i1 .. i6`` from ``(u5, v5, w5)`` and ``(u6, v6, w6)`` (Sec. III-E).

    Components first: ``p5`` and ``p6`` of shape (3, ...) give (6, ...), broadcasting over the
    trailing (batch) axes.

    Examples
    --------
    >>> i = invariants_from_coordinates([1.0, 2.0, 3.0], [4.0, 1.0, 2.0])
    >>> i.tolist(), float(i.sum())
    ([-2.0, 2.0, -1.0, -4.0, -4.0, 9.0], 0.0)
    """
    u5, v5, w5 = np.asarray(p5, dtype=float)
    u6, v6, w6 = np.asarray(p6, dtype=float)
    return np.stack([
        w6 * (u5 - v5),  # i1
        v6 * (w5 - u5),  # i2
        u5 * (v6 - w6),  # i3
        u6 * (v5 - w5),  # i4
        v5 * (w6 - u6),  # i5
        w5 * (u6 - v6),  # i6
    ])


def normalize_relative_invariants(invariants, signed: bool = True):
    """Scale relative invariants (6, ...) to unit norm with their largest-magnitude entry
    positive (only to unit norm with ``signed=False``, as the solver needs no sign); returns
    them and a mask (...) of the all-zero (undefined) ones.

    Examples
    --------
    >>> unit, zero = normalize_relative_invariants([[0.0, 0], [-3, 0], [0, 0], [0, 0], [0, 0], [4, 0]])
    >>> np.round(unit[:, 0], 6).tolist(), zero.tolist()
    ([0.0, -0.6, 0.0, 0.0, 0.0, 0.8], [False, True])
    """
    invariants = np.asarray(invariants, dtype=float)
    norm = norm_first(invariants)
    if signed:
        norm = np.where(largest_entry(invariants) < 0, -norm, norm)
    with np.errstate(divide="ignore", invalid="ignore"):
        unit = invariants / norm
    return unit, norm == 0


def _normalized(vector: np.ndarray) -> np.ndarray:
    unit, zero = normalize_relative_invariants(vector)
    if np.any(zero):
        raise DegenerateConfigurationError("all six relative invariants vanish")
    return unit


def image_invariants(x) -> np.ndarray:
    """The relative invariants ``i1 .. i6`` of six image points (Sec. III-B, III-E).

    Points 1-4 go to the canonical basis of P^2; with ``(u5, v5, w5)`` and ``(u6, v6, w6)`` the
    images of points 5 and 6, ``i1 = w6 (u5 - v5)``, ``i2 = v6 (w5 - u5)``,
    ``i3 = u5 (v6 - w6)``, ``i4 = u6 (v5 - w5)``, ``i5 = v5 (w6 - u6)``,
    ``i6 = w5 (u6 - v6)``.  They are defined up to a common factor and sum to zero.

    Parameters
    ----------
    x : array_like, shape (6, 2) or (6, 3)
        Six image points, pixels or homogeneous.

    Returns
    -------
    i : ndarray, shape (6,)
        ``i1 .. i6``, scaled to unit norm with the largest-magnitude entry positive.

    Raises
    ------
    ValueError
        Wrong shape, NaN or infinity.
    TypeError
        Non-numeric input.
    DegenerateConfigurationError
        Three of points 1-4 collinear, two points coincide, or a point at infinity.

    References
    ----------
    Quan (1995), Sec. III-E.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import image_invariants
    >>> x = [[0, 0], [1, 0], [0, 1], [1, 1], [2, 3], [5, 1]]
    >>> i = image_invariants(x)
    >>> bool(abs(i.sum()) < 1e-12)
    True
    >>> image_invariants([[0, 0], [1, 1], [2, 2], [1, 0], [2, 3], [5, 1]])
    Traceback (most recent call last):
    ...
    sixpoint.DegenerateConfigurationError: `x`: points 1, 2, 3 are collinear
    """
    p5, p6 = image_basis_coordinates(x)
    return _normalized(invariants_from_coordinates(p5, p6))


def space_relative_invariants(point) -> np.ndarray:
    """``I1 .. I6 = XY, XZ, XT, YZ, YT, ZT`` of a homogeneous point (..., 4) -> (..., 6).

    Examples
    --------
    >>> space_relative_invariants([1.0, 2.0, 3.0, 4.0]).tolist()
    [2.0, 3.0, 4.0, 6.0, 8.0, 12.0]
    """
    X, Y, Z, T = np.moveaxis(np.asarray(point, dtype=float), -1, 0)
    return np.stack([X * Y, X * Z, X * T, Y * Z, Y * T, Z * T], axis=-1)


def relation_residual(space_inv, image_inv):
    """Normalised residual of the invariant relation (3), ``sum_j i_j I_j``.

    Zero when the image could show the six-point set with space invariants ``space_inv``
    (Sec. III-E, first use: checking a model base against an image).  The value is the cosine
    of the angle between ``(i1 .. i6)`` and ``(I1 .. I6)``, so it lies in [-1, 1] and does not
    depend on the scale of either vector.

    Parameters
    ----------
    space_inv : array_like, shape (..., 3) or (..., 4)
        ``(alpha, beta, gamma)``, or homogeneous ``(X, Y, Z, T)``.
    image_inv : array_like, shape (..., 6)
        ``i1 .. i6`` of the image, e.g. from :func:`image_invariants`.

    Returns
    -------
    residual : float or ndarray, shape (...)
        The broadcast residuals.

    Raises
    ------
    ValueError
        Wrong trailing sizes, NaN or infinity, or a zero vector.

    References
    ----------
    Quan (1995), eq. (3).

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import relation_residual, space_invariants, image_invariants
    >>> X = np.array([[2, 0, 12], [0, 6, 0], [12, 0, 14], [0, 6, 6], [-1.5, 19.5, 0],
    ...               [0, 12, 12]])
    >>> P = np.array([[800., 0, 256, 0], [0, 800, 256, 0], [0, 0, 1, 100]])
    >>> x = (X @ P[:, :3].T + P[:, 3]); x = x[:, :2] / x[:, 2:]
    >>> abs(relation_residual(space_invariants(X), image_invariants(x))) < 1e-12
    True
    """
    space = _as_real_array(space_inv, "space_inv")
    image = _as_real_array(image_inv, "image_inv")
    if space.ndim == 0 or space.shape[-1] not in (3, 4):
        raise ValueError(f"`space_inv` must have shape (..., 3) or (..., 4), got {space.shape}")
    if image.ndim == 0 or image.shape[-1] != 6:
        raise ValueError(f"`image_inv` must have shape (..., 6), got {image.shape}")
    if space.shape[-1] == 3:
        space = np.concatenate([space, np.ones(space.shape[:-1] + (1,))], axis=-1)
    relative = space_relative_invariants(space)
    norms = np.linalg.norm(relative, axis=-1) * np.linalg.norm(image, axis=-1)
    if np.any(norms == 0):
        raise ValueError("`space_inv` or `image_inv` is a zero vector")
    residual = np.sum(relative * image, axis=-1) / norms
    return float(residual) if np.ndim(residual) == 0 else residual


_PAIRS = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))
_INDEX = {pair: m for m, pair in enumerate(_PAIRS)} | {pair[::-1]: m for m, pair in enumerate(_PAIRS)}


def point_from_relative_invariants(relative) -> np.ndarray:
    """The point ``(X, Y, Z, T)`` whose products ``XY, XZ, XT, YZ, YT, ZT`` are ``relative``.

    Inverse of :func:`space_relative_invariants` up to scale, for real or complex input with
    the components first, (6, ...) -> (4, ...).  The products fill the off-diagonal of the
    rank-one matrix ``P P^T``; each diagonal entry ``P_k^2`` is the least-squares value of its
    three expressions ``(P_k P_a)(P_k P_b) / (P_a P_b)`` (weighted by ``|P_a P_b|^2``, so the
    best-conditioned dominates and none is 0/0 unless all are), and the column ``k`` with the
    largest ``|P_k|`` gives ``P`` itself.

    Returns
    -------
    point : ndarray, shape (4, ...)
        Unit-norm, complex when ``relative`` is.

    Examples
    --------
    >>> P = np.array([1.0, 2.0, 3.0, 4.0])
    >>> Q = point_from_relative_invariants(space_relative_invariants(P))
    >>> bool(np.allclose(Q / Q[0], P))
    True
    """
    relative = np.asarray(relative)
    conj = np.conj if np.iscomplexobj(relative) else (lambda value: value)
    weights = [(r * conj(r)).real for r in relative]                          # |P_a P_b|^2
    squares, magnitude = [], []
    with np.errstate(divide="ignore", invalid="ignore"):
        for k in range(4):
            others = [(a, b) for a, b in _PAIRS if k not in (a, b)]
            numerator = sum_first([relative[_INDEX[k, a]] * relative[_INDEX[k, b]]
                                   * conj(relative[_INDEX[a, b]]) for a, b in others])
            square = numerator / sum_first([weights[_INDEX[a, b]] for a, b in others])  # P_k^2
            finite = np.isfinite(square)
            squares.append(np.where(finite, square, 0))
            magnitude.append(np.where(finite, np.abs(square), -1.0))
    del weights
    m0, m1, m2, m3 = magnitude
    top01, top23 = np.maximum(m0, m1), np.maximum(m2, m3)
    pick = [m0 >= np.maximum(m1, top23), (m1 > m0) & (m1 >= top23),        # the first k with
            (m2 > top01) & (m2 >= m3), m3 > np.maximum(top01, m2)]          # the largest P_k^2
    del magnitude, m0, m1, m2, m3, top01, top23
    point = np.empty((4,) + relative.shape[1:], dtype=np.result_type(relative, 1.0))
    for m in range(4):                                                       # its column
        point[m] = sum_first([pick[k] * (squares[k] if m == k else relative[_INDEX[m, k]])
                              for k in range(4)])
    point /= norm_first(point)
    return point


def view_invariants(views, name: str = "views"):
    """Collineations (V, 3, 3), canonical ``p5``, ``p6`` (V, 3) and invariants (V, 6) of
    views (V, 6, 2) pixels or (V, 6, 3) homogeneous; errors name the view and the points.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> collineations, p5, p6, invariants = view_invariants(random_problem(rng=0).views)
    >>> collineations.shape, invariants.shape
    ((3, 3, 3), (3, 6))
    """
    views = as_point_stack(views, name, (2, 3), count=6)
    canon = [canonical_view(view, f"{name}[{j}]") for j, view in enumerate(views)]
    collineations = np.array([c[0] for c in canon])
    p5 = np.array([c[1] for c in canon])
    p6 = np.array([c[2] for c in canon])
    invariants = _normalized(invariants_from_coordinates(p5.T, p6.T)).T
    return collineations, p5, p6, invariants
