"""Epipoles and fundamental matrices from three cameras (Sec. V-C).

``e_ji = C^(j) ker(C^(i))`` is the epipole in image j of camera i, and
``F_ji = [e_ji]_x C^(j) C^(i)+`` the fundamental matrix with ``x_j^T F_ji x_i = 0``.  The paper
writes ``(C^(i)_{3x3})^-1`` for the pseudo-inverse, valid for its canonical cameras
(``e_ji = (1 - h1, 1 - h2, 1 - h3)``, see :func:`canonical_fundamental_matrix`).
"""

from __future__ import annotations

import numpy as np

from .reconstruction import check_cameras

__all__ = ["camera_centre", "epipole", "fundamental_matrix", "canonical_fundamental_matrix",
           "skew"]


def skew(v) -> np.ndarray:
    """The (3, 3) cross-product matrix ``[v]_x`` of a (3,) vector.

    Examples
    --------
    >>> skew([1.0, 2.0, 3.0]) @ np.array([4.0, 5.0, 6.0])
    array([-3.,  6., -3.])
    """
    v = np.asarray(v)
    x, y, z = v
    return np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]], dtype=np.result_type(v.dtype, float))


def camera_centre(camera) -> np.ndarray:
    """Homogeneous centre (4,) of a (3, 4) camera, its kernel, unit norm.

    Examples
    --------
    >>> c = camera_centre(np.c_[np.eye(3), [-1.0, -2.0, -3.0]])
    >>> np.round(c / c[3], 12) + 0.0
    array([1., 2., 3., 1.])
    """
    _, _, vt = np.linalg.svd(np.asarray(camera))
    centre = vt[-1]
    return centre * np.sign(centre[np.argmax(np.abs(centre))])


def _check_pair(cameras, i, j):
    cams = check_cameras(cameras, views=2)
    for name, index in (("i", i), ("j", j)):
        if not isinstance(index, (int, np.integer)) or not 0 <= index < len(cams):
            raise ValueError(f"`{name}` must be a camera index in [0, {len(cams)}), got {index!r}")
    if i == j:
        raise ValueError("`i` and `j` must differ")
    return cams


def epipole(cameras, i: int, j: int) -> np.ndarray:
    """Epipole ``e_ji``: the image of camera i's centre in view j.

    Parameters
    ----------
    cameras : array_like, shape (V, 3, 4)
    i, j : int
        Distinct camera indices (from 0).

    Returns
    -------
    e : ndarray, shape (3,)
        Homogeneous, unit norm (its last coordinate is 0 when the epipole is at infinity).

    Raises
    ------
    ValueError
        Bad shapes or indices, a rank-deficient camera, or coincident centres.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import epipole
    >>> from sixpoint.simulation import random_problem
    >>> P = random_problem(rng=2).cameras
    >>> e = epipole(P, 0, 1)
    >>> F = fundamental_matrix(P, 0, 1)
    >>> bool(np.allclose(e @ F, 0, atol=1e-9))
    True
    """
    cams = _check_pair(cameras, i, j)
    e = cams[j] @ camera_centre(cams[i])
    norm = np.linalg.norm(e)
    if norm <= 1e-12 * np.linalg.norm(cams[j]):
        raise ValueError(f"cameras {i} and {j} have the same centre: no epipolar geometry")
    return e / norm


def fundamental_matrix(cameras, i: int, j: int) -> np.ndarray:
    """Fundamental matrix ``F`` with ``x_j^T F x_i = 0`` for cameras i and j (Sec. V-C).

    Parameters
    ----------
    cameras : array_like, shape (V, 3, 4)
    i, j : int
        Distinct camera indices (from 0).

    Returns
    -------
    F : ndarray, shape (3, 3)
        Rank 2, unit Frobenius norm.

    Raises
    ------
    ValueError
        Bad shapes or indices, a rank-deficient camera, or coincident centres.

    References
    ----------
    Quan (1995), Sec. V-C; Hartley and Zisserman, Multiple View Geometry, eq. (9.1).

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import fundamental_matrix
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=3)
    >>> F = fundamental_matrix(problem.cameras, 0, 2)
    >>> xi = np.c_[problem.views[0], np.ones(6)]; xj = np.c_[problem.views[2], np.ones(6)]
    >>> bool(np.allclose(np.einsum("ni,ij,nj->n", xj, F, xi), 0, atol=1e-6))
    True
    """
    cams = _check_pair(cameras, i, j)
    e = epipole(cams, i, j)
    F = skew(e) @ cams[j] @ np.linalg.pinv(cams[i])
    return F / np.linalg.norm(F)


def canonical_fundamental_matrix(c_i, c_j) -> np.ndarray:
    """``F_ji`` of Sec. V-C for canonical cameras given by their diagonals (c11, c22, c33).

    The paper's closed form, with ``h_k = c_kk^(j) / c_kk^(i)``; ``x_j^T F x_i = 0`` holds for
    the canonical image coordinates (checked in the tests against
    :func:`fundamental_matrix`).

    Examples
    --------
    >>> F = canonical_fundamental_matrix([1.0, 2.0, 3.0], [2.0, 3.0, 5.0])
    >>> F.shape, bool(abs(np.linalg.det(F)) < 1e-12)
    ((3, 3), True)
    """
    h1, h2, h3 = np.asarray(c_j) / np.asarray(c_i)
    return np.array([
        [0, -h2 * (h3 - 1), h3 * (h2 - 1)],
        [h1 * (h3 - 1), 0, -h3 * (h1 - 1)],
        [-h1 * (h2 - 1), h2 * (h1 - 1), 0],
    ])
