"""The solver's kernel: many problems at once, no Python loop over problems.

This is the one formulation of the solver: :func:`sixpoint.solve_three_views` runs it on a
batch of one and :func:`sixpoint.solve_three_views_batch` (:mod:`sixpoint.batch`) on N.  Per problem and view, the canonical coordinates of points 5 and 6 come from the
Appendix's determinants in closed form; the route (:mod:`sixpoint.routes.p5_pencil` or
:mod:`sixpoint.routes.quan_cubic`) gives a binary cubic and a back-substitution; the cubic's
roots come in closed form (:mod:`sixpoint.routes.homogeneous_cubic`), Newton steps polish them as
the route says (:data:`sixpoint.routes.ROUTES`), and every root gets its certificate; the cameras
follow by Sec. V-A.  Arrays are components first and problems last (:mod:`sixpoint._small`), and large
batches are processed in chunks that stay in cache, which also bounds the temporaries' memory.
"""

from __future__ import annotations

import numpy as np

from ._validation import RELATIVE_TOLERANCE
from ._small import dot, norm_first, sum_first
from .cameras import camera_scale, canonical_camera, pixel_camera
from .invariants import invariants_from_coordinates, normalize_relative_invariants
from .polish import polish_points
from .routes import DEFAULT_METHOD, get_route
from .routes.homogeneous_cubic import homogeneous_cubic_roots

__all__ = ["REAL_TOLERANCE", "RESIDUAL_TOLERANCE", "BASE_POINT_TOLERANCE", "DUPLICATE_TOLERANCE",
           "INFINITY_TOLERANCE", "COLUMN_TOLERANCE", "solve_kernel", "kernel_layout",
           "cameras_from_points", "batch_cameras", "canonical_views", "reprojection_residuals",
           "invariants_of_points"]

#: A root counts as real when its imaginary part is below this, relative to its modulus.
REAL_TOLERANCE = 1e-8
#: A root is a solution only when its cameras reproject the six input points within this
#: fraction of the image scale (the largest absolute input coordinate of the problem): its
#: backward error.  Generic problems stay far below it (``benchmarks/accuracy.py``); a solution
#: beside a nearly degenerate camera (its columns near zero in one view) reprojects with its
#: rounding amplified up to about 1e9 times, into 1e-8 to 1e-4; the tolerance lies where such
#: solutions are rare, so that a verdict does not turn on the last bits of a root
#: (``tests/test_certificates.py``), and far below the residuals of roots that are none.
RESIDUAL_TOLERANCE = 1e-6
#: A root this close (unit vectors, up to sign) to one of the quadrics' five base points -- the
#: basis of P^3 and (1, 1, 1, 1), the images of points 1-5 -- is no solution: it puts point 6 on
#: one of points 1-5.
BASE_POINT_TOLERANCE = 1e-9
#: Two real roots this close (unit vectors, up to sign) are one solution, returned once (the
#: one of smaller residual): a double root splits by about the square root of the rounding.
DUPLICATE_TOLERANCE = 1e-6
#: A root whose |T| (unit vector) is at most this is a point 6 at infinity in the frame of
#: points 1-5 (in the plane of points 1, 2, 3): T is set to 0 and its invariants are infinite.
INFINITY_TOLERANCE = 1e-13
#: A camera column ``c_mm = u_m k - 1`` (Sec. V-A) at most this fraction of ``|u_m k| + 1`` (the
#: size of the terms that cancel in it) vanishes: the root puts the camera's centre on reference
#: point m, which the camera then does not image, so the root is no solution.  Exact zeros come
#: out of the cancellation as anything up to about 1e-13, columns of solutions above 1e-9.
COLUMN_TOLERANCE = 1e-11


def _det2(x, y, a, b, c):
    """``det[(x, y, 1)_a; (x, y, 1)_b; (x, y, 1)_c]`` for points indexed along axis 0."""
    return (x[b] - x[a]) * (y[c] - y[a]) - (x[c] - x[a]) * (y[b] - y[a])


def canonical_views(points: np.ndarray):
    """Closed-form plane collineations of points 1-4, components first.

    ``points`` (6, 3, ...): six homogeneous image points per view (the trailing axes are the
    batch, e.g. views and problems).  Returns ``p5``, ``p6`` (3, ...) the canonical coordinates
    (up to scale), ``inverse`` (3, 3, ...) the Appendix's ``A^-1`` in the caller's coordinates,
    and ``bad`` (...) flags: a point at infinity, two
    coincident points, or three collinear basis points.

    Examples
    --------
    >>> x = np.c_[[[0, 0], [1, 0], [0, 1], [1, 1], [2, 3], [5, 1]], np.ones(6)]
    >>> p5, p6, inverse, bad = canonical_views(x)
    >>> bool(bad), np.round(inverse @ [1.0, 1.0, 1.0] / (inverse @ [1.0, 1.0, 1.0])[2], 12) + 0.0
    (False, array([1., 1., 1.]))
    """
    x, y, w = points[:, 0], points[:, 1], points[:, 2]                     # (6, ...)
    if np.all(w == 1):                                                     # pixels: finite
        at_infinity = np.zeros(w.shape[1:], dtype=bool)
    else:
        at_infinity = np.any(np.abs(w) <= RELATIVE_TOLERANCE
                             * np.maximum(np.abs(x), np.abs(y)), axis=0)
        safe_w = np.where(w != 0, w, 1.0)
        x, y = x / safe_w, y / safe_w                                      # Euclidean
    # normalised frame (centroid at 0, RMS distance 1) for the determinants' conditioning
    nx, ny = x - sum_first(x) / 6, y - sum_first(y) / 6
    radius = nx * nx + ny * ny
    spread = sum_first(radius) / 6
    scale = np.where(spread > 0, 1 / np.sqrt(spread), 1.0)
    nx *= scale
    ny *= scale
    # coincident points: the pairs with point 5 or 6 (two coincident basis points make a zero
    # basis triangle, flagged below as collinear)
    dx, dy = nx[:4] - nx[4], ny[:4] - ny[4]
    closest = np.min(dx * dx + dy * dy, axis=0)
    dx, dy = nx[:5] - nx[5], ny[:5] - ny[5]
    closest = np.minimum(closest, np.min(dx * dx + dy * dy, axis=0))
    del dx, dy
    coincident = closest < 1e-14
    radius *= scale * scale
    radius += 1                                                            # |(nx, ny, 1)|^2
    l1, l2, l3 = _det2(nx, ny, 3, 1, 2), _det2(nx, ny, 0, 3, 2), _det2(nx, ny, 0, 1, 3)
    l0 = _det2(nx, ny, 0, 1, 2)                                            # Δ123
    # three collinear basis points: a determinant of unit rows below the tolerance
    unit = [d * d / (radius[i] * radius[j] * radius[k]) for d, (i, j, k) in
            ((l0, (0, 1, 2)), (l3, (0, 1, 3)), (l2, (0, 2, 3)), (l1, (1, 2, 3)))]
    collinear = np.minimum(np.minimum(unit[0], unit[1]), np.minimum(unit[2], unit[3])) \
        < RELATIVE_TOLERANCE ** 2
    # Appendix: point p -> (Δp23 / Δ423, Δ1p3 / Δ143, Δ12p / Δ124), here times Δ423 Δ143 Δ124
    m1, m2, m3 = l2 * l3, l1 * l3, l1 * l2
    p5, p6 = (np.stack([_det2(nx, ny, p, 1, 2) * m1, _det2(nx, ny, 0, p, 2) * m2,
                        _det2(nx, ny, 0, 1, p) * m3]) for p in (4, 5))
    # Appendix: A^-1 = (q1 Δ423, q2 Δ143, q3 Δ124); the normalising similarity cancels into a
    # common factor, so q_k are the caller's Euclidean points
    ones = np.ones_like(x[0])
    inverse = np.stack([np.stack([x[k] * l, y[k] * l, ones * l], axis=0)
                        for k, l in enumerate((l1, l2, l3))], axis=1)
    return p5, p6, inverse, at_infinity | coincident | collinear


def cameras_from_points(points, p5, p6, inverse) -> np.ndarray:
    """Pixel cameras (3, 4, R, V, ...) of solutions ``points`` (4, R, ...) (Sec. V-A).

    ``p5``, ``p6`` (3, V, ...): canonical images per view; ``inverse`` (3, 3, V, ...): each
    view's ``A^-1``.  Components first, as in :func:`solve_kernel`.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> views = random_problem(rng=0).views
    >>> out = solve_kernel(kernel_layout(views[None]))
    >>> cameras_from_points(out["points"].real, out["p5"], out["p6"], out["inverse"]).shape
    (3, 4, 3, 3, 1)
    """
    points = points[:, :, None]                                       # (4, R, 1, ...)
    p5, p6, inverse = p5[:, None], p6[:, None], inverse[:, :, None]   # (3, 1, V, ...)
    return pixel_camera(canonical_camera(camera_scale(points, p5, p6), p5), inverse)


def batch_cameras(points, p5, p6, inverse, sign) -> np.ndarray:
    """The batch's cameras (n, R, V, 3, 4) of roots ``points`` (4, R, n), each of unit Frobenius
    norm times ``sign`` (R, n) (NaN where ``sign`` is NaN): :func:`cameras_from_points` written
    for the camera's structure and into the batch's layout.

    ``A^-1 C`` has the columns ``c_mm`` times column m of ``A^-1`` and ``A^-1 (1, 1, 1)``, so
    the root enters only through the three ``c_mm``; the norm is
    ``sum_m c_mm^2 |A^-1_m|^2 + |A^-1 (1, 1, 1)|^2``.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> views = random_problem(rng=0).views
    >>> out = solve_kernel(kernel_layout(views[None]))
    >>> points = out["points"].real
    >>> fast = batch_cameras(points, out["p5"], out["p6"], out["inverse"], np.ones((3, 1)))
    >>> plain = cameras_from_points(points, out["p5"], out["p6"], out["inverse"])
    >>> fast.shape, bool(np.allclose(fast, np.transpose(plain, (4, 2, 3, 0, 1)), atol=1e-14))
    ((1, 3, 3, 3, 4), True)
    """
    k = camera_scale(points[:, :, None], p5[:, None], p6[:, None])      # (R, V, n)
    diagonal = [p5[m][None] * k - 1 for m in range(3)]                 # c_mm, (R, V, n)
    columns = [inverse[:, m][:, None] for m in range(3)]                # (3, 1, V, n)
    fourth = (inverse[:, 0] + inverse[:, 1] + inverse[:, 2])[:, None]   # (3, 1, V, n)
    squared = sum_first(fourth * fourth)
    for m in range(3):
        squared = squared + diagonal[m] * diagonal[m] * sum_first(columns[m] * columns[m])
    scale = sign[:, None] / np.sqrt(squared)                            # (R, V, n)
    R, V, n = k.shape
    out = np.empty((n, R, V, 3, 4))
    view = out.transpose(3, 4, 1, 2, 0)                                 # (3, 4, R, V, n)
    for m in range(3):
        view[:, m] = columns[m] * (diagonal[m] * scale)
    view[:, 3] = fourth * scale
    return out


def kernel_layout(views) -> np.ndarray:
    """Problems ``views`` (N, V, 6, 2|3) as the kernel's contiguous (6, 3, V, N) array.

    Examples
    --------
    >>> kernel_layout(np.zeros((10, 3, 6, 2))).shape
    (6, 3, 3, 10)
    """
    views = np.asarray(views, dtype=float)
    layout = np.empty((6, 3) + views.shape[1::-1])
    layout[:, :views.shape[-1]] = np.transpose(views, (2, 3, 1, 0))
    if views.shape[-1] == 2:
        layout[:, 2] = 1.0
    return layout


def solve_kernel(points: np.ndarray, method: str = DEFAULT_METHOD,
                 complex_roots: bool = True) -> dict:
    """All three roots of problems ``points`` (6, 3, 3, N), homogeneous and finite, certified.

    The kernel's arrays are components first, batch last (see :mod:`sixpoint._small`):
    ``points[k, c, v, n]`` is coordinate ``c`` of point ``k`` in view ``v`` of problem ``n``
    (:func:`kernel_layout` makes it from the usual (N, 3, 6, 2|3)).  With
    ``complex_roots=False`` only the real roots are back-substituted and polished (the batch
    solver's case); the complex ones come back as a finite stand-in.  Real roots are always
    computed in real arithmetic, complex ones in complex arithmetic.

    Every root gets its certificate, ``residual``: the largest distance between an input point
    and its reprojection through the root's cameras (:func:`reprojection_residuals`).  ``accepted`` keeps the
    roots that are solutions: residual at most :data:`RESIDUAL_TOLERANCE` times the problem's
    ``scale`` (its largest absolute input coordinate), not at a base point of the quadrics
    (:data:`BASE_POINT_TOLERANCE`), real ones not repeating an earlier root
    (:data:`DUPLICATE_TOLERANCE`); a problem is ``degenerate`` when no real root is accepted.

    Returns a dict of arrays: ``points`` (4, 3, N) the roots, unit norm, with ``T = 0`` at
    infinity (real with ``complex_roots=False``), ``is_real`` (3, N), ``accepted`` (3, N),
    ``residual`` (3, N) in the input's units (inf where a projection vanishes), ``scale`` (N,),
    ``degenerate`` (N,), ``invariants`` (6, 3, N), ``p5``, ``p6`` (3, 3, N) and ``inverse``
    (3, 3, 3, N); :func:`cameras_from_points` gives the cameras.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> views = random_problem(rng=0).views
    >>> out = solve_kernel(kernel_layout(views[None]))
    >>> out["points"].shape, out["accepted"].T.tolist(), out["degenerate"].tolist()
    ((4, 3, 1), [[True, True, True]], [False])
    >>> bool(np.all(out["residual"] < 1e-9 * out["scale"]))
    True
    """
    with np.errstate(all="ignore"):  # degenerate problems are flagged, not warned about
        image = points[:, :2] / points[:, 2:]                         # (6, 2, V, N) Euclidean
        p5, p6, inverse, bad = canonical_views(points)                # (3, V, N), (V, N)
    del points                         # freed here when the caller passed a temporary
    result = _kernel(p5, p6, inverse, bad, method, complex_roots)
    _certify(result, image, complex_roots)
    return result


_PLACEHOLDER = (np.eye(3, 6) + 0.1).T[..., None]   # invariants that keep degenerate rows finite


def _independent_volume(invariants):
    """``sigma_1 sigma_2 sigma_3`` of the three unit rows (6, 3, N), by modified Gram-Schmidt:
    accurate to rounding, unlike the determinant of their Gram matrix."""
    r0, r1, r2 = invariants[:, 0], invariants[:, 1], invariants[:, 2]
    r1 = r1 - dot(r0, r1) * r0
    n1 = norm_first(r1)
    q1 = r1 / np.where(n1 > 0, n1, 1.0)
    r2 = r2 - dot(r0, r2) * r0
    r2 = r2 - dot(q1, r2) * q1
    return n1 * norm_first(r2)


@np.errstate(all="ignore")
def _kernel(p5, p6, inverse, bad, method, complex_roots):
    invariants, zero = normalize_relative_invariants(invariants_from_coordinates(p5, p6),
                                                     signed=False)
    dependent = ~(_independent_volume(invariants) >= RELATIVE_TOLERANCE)   # NaN: dependent
    degenerate = np.any(bad | zero, axis=0) | dependent
    invariants = np.where(degenerate, _PLACEHOLDER, invariants)
    route = get_route(method)
    cubic, back_substitute = route.build(invariants)
    roots, valid = homogeneous_cubic_roots(cubic, route.newton_steps)     # (2, 3, N)
    is_real = np.all(np.abs(roots.imag) <= REAL_TOLERANCE, axis=0)    # (3, N)
    # the real roots in real arithmetic (the others get a stand-in), so that a real root is the
    # same whether or not the complex ones are asked for
    found = back_substitute(np.where(is_real, roots.real, 1.0))            # (4, 3, N)
    if route.polish_steps:
        found = polish_points(found, invariants, route.polish_steps)
    if complex_roots and not np.all(is_real):
        complex_found = back_substitute(np.where(is_real, 1.0 + 0j, roots))
        if route.polish_steps:
            complex_found = polish_points(complex_found, invariants, route.polish_steps)
        found = np.where(is_real, found, complex_found)
    finite = np.all(np.isfinite(found), axis=0)
    found = np.where(finite, found, 1.0)                  # non-finite roots are not accepted
    degenerate |= ~valid
    return {"points": found, "is_real": is_real & ~degenerate, "finite": finite,
            "degenerate": degenerate, "invariants": invariants, "p5": p5, "p6": p6,
            "inverse": inverse}


def _squared_image_distance(projected, image):
    """Squared distance (...) between homogeneous image points (3 arrays) and Euclidean ones
    (2, ...); of the modulus for complex points; NaN or inf where the projection vanishes."""
    reciprocal = 1 / projected[2]
    du = projected[0] * reciprocal - image[0]
    dv = projected[1] * reciprocal - image[1]
    if np.iscomplexobj(du):
        du, dv = np.abs(du), np.abs(dv)
    return du * du + dv * dv


def _apply(matrix, vector):
    """``matrix @ vector`` for (3, 3, ...) and 3 arrays, as 3 arrays (batch axes broadcast)."""
    return [matrix[i, 0] * vector[0] + matrix[i, 1] * vector[1] + matrix[i, 2] * vector[2]
            for i in range(3)]


def reprojection_residuals(points, p5, p6, inverse, image):
    """Largest distance (R, ...) between the six input points and their reprojections.

    The cameras of roots ``points`` (4, R, ...) are ``A^-1 C`` (Sec. V-A) per view, with the
    canonical images ``p5``, ``p6`` (3, V, ...), the Appendix's ``inverse`` ``A^-1``
    (3, 3, V, ...) and the input points ``image`` (6, 2, V, ...), Euclidean.  Points 1-3 are
    imaged by one column of the camera each, ``c_mm`` times a column of ``A^-1``, exact to
    rounding unless ``c_mm`` vanishes (:data:`COLUMN_TOLERANCE`; then inf); point 4 by
    ``A^-1 (1, 1, 1)``; points 5 and 6 by ``A^-1 (C X)``.  Complex roots give the modulus of
    the complex distance.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> layout = kernel_layout(random_problem(rng=0).views[None])
    >>> out = solve_kernel(layout)
    >>> residual = reprojection_residuals(out["points"], out["p5"], out["p6"], out["inverse"],
    ...                                   layout[:, :2])
    >>> residual.shape, bool(residual.max() < 1e-9)
    ((3, 1), True)
    """
    X, Y, Z, T = (points[k][:, None] for k in range(4))             # (R, 1, ...)
    u5, v5, w5 = (p5[m][None] for m in range(3))                     # (1, V, ...)
    inverse = inverse[:, :, None]                                    # (3, 3, 1, V, ...)
    with np.errstate(all="ignore"):
        k = camera_scale(points[:, :, None], p5[:, None], p6[:, None])   # (R, V, ...)
        diagonal = [u5 * k - 1, v5 * k - 1, w5 * k - 1]             # C's c_mm, (R, V, ...)
        fourth = _squared_image_distance(
            [inverse[i, 0] + inverse[i, 1] + inverse[i, 2] for i in range(3)], image[3])
        worst = np.maximum(
            _squared_image_distance(_apply(inverse, [c + 1 for c in diagonal]), image[4]),
            _squared_image_distance(_apply(inverse, [diagonal[0] * X + T, diagonal[1] * Y + T,
                                                     diagonal[2] * Z + T]), image[5]))
        worst = np.maximum(worst, fourth)
        vanishing = np.zeros(worst.shape, bool)
        for c, u in zip(diagonal, (u5, v5, w5)):
            vanishing |= np.abs(c) <= COLUMN_TOLERANCE * (np.abs(u * k) + 1)
        worst[vanishing] = np.inf
        worst = np.sqrt(np.max(worst, axis=1))                         # over the views
    return np.where(np.isnan(worst), np.inf, worst)


def _distance_up_to_sign(a, b):
    """``min |a -+ b|`` over the leading axis for real unit vectors (4, ...)."""
    return np.minimum(norm_first(a - b), norm_first(a + b))


def _base_point_distance(points):
    """Distance (R, ...) of roots (4, R, ...) (unit norm, real or complex, up to a scalar) to the
    nearest base point of the quadrics: the basis of P^3 and (1, 1, 1, 1) / 2."""
    square = np.abs(points) ** 2
    to_basis = np.sqrt(np.minimum(                 # the three smallest squares, summed directly
        np.minimum(square[1] + square[2] + square[3], square[0] + square[2] + square[3]),
        np.minimum(square[0] + square[1] + square[3], square[0] + square[1] + square[2])))
    total = sum_first(points)                                # aligns the phase with (1,1,1,1)
    with np.errstate(divide="ignore", invalid="ignore"):
        aligned = points * (np.conj(total) / np.abs(total))
    return np.minimum(to_basis, np.where(total != 0, norm_first(aligned - 0.5), np.inf))


def _certify(result, image, complex_roots):
    """Add residuals and the accepted roots to the kernel's ``result`` (in place)."""
    points = result["points"]
    at_infinity = np.abs(points[3]) <= INFINITY_TOLERANCE
    points[3] = np.where(at_infinity, 0, points[3])
    residual = reprojection_residuals(points, result["p5"], result["p6"], result["inverse"],
                                      image)                                # (3, N)
    scale = np.max(np.abs(image).reshape(-1, image.shape[-1]), axis=0)      # (N,)
    usable = result["finite"] & (result["is_real"] | complex_roots)
    accepted = (usable & (residual <= RESIDUAL_TOLERANCE * scale)
                & (_base_point_distance(points) > BASE_POINT_TOLERANCE) & ~result["degenerate"])
    real_points, real = points.real, result["is_real"]
    for a, b in ((0, 1), (0, 2), (1, 2)):           # a repeated real root is returned once
        same = (_distance_up_to_sign(real_points[:, a], real_points[:, b]) <= DUPLICATE_TOLERANCE)
        same &= accepted[a] & accepted[b] & real[a] & real[b]
        first_better = residual[a] <= residual[b]
        accepted[b] &= ~(same & first_better)
        accepted[a] &= ~(same & ~first_better)
    result["degenerate"] = result["degenerate"] | ~np.any(accepted & real, axis=0)
    result.update(residual=residual, accepted=accepted, scale=scale)


def invariants_of_points(points):
    """``(X/T, Y/T, Z/T)`` (3, ...) of points (4, ...): +-inf (the sign of X, Y, Z) where
    ``T = 0``, the point at infinity.

    Examples
    --------
    >>> invariants_of_points(np.array([[1.0, 2.0], [-2.0, 0.0], [3.0, 1.0], [2.0, 0.0]])).T.tolist()
    [[0.5, -1.0, 1.5], [inf, inf, inf]]
    """
    xyz, t = points[:3], points[3]
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = xyz / np.where(t == 0, 1, t)
    return np.where(t == 0, np.copysign(np.inf, xyz.real), ratio)


