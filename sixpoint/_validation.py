"""Input checks shared by every public function.

Every public function of :mod:`sixpoint` validates its arguments here on entry, so that bad
input gets one of three documented exceptions and never a silent NaN:

* :class:`TypeError` -- not numeric (strings, objects, complex numbers, booleans);
* :class:`ValueError` -- wrong shape, NaN or infinity, too few points or views;
* :class:`DegenerateConfigurationError` (a :class:`ValueError`) -- the geometry is degenerate:
  coincident points, three collinear image basis points, four coplanar space basis points, a
  point at infinity where a finite one is needed.

Messages name the argument in backticks and say what is wrong.
"""

from __future__ import annotations

import numpy as np

__all__ = ["DegenerateConfigurationError", "as_points", "as_point_stack", "RELATIVE_TOLERANCE",
           "MAX_COORDINATE"]

#: Relative size under which a determinant or a homogeneous coordinate counts as zero.
RELATIVE_TOLERANCE = 1e-10
#: The largest magnitude of a point coordinate accepted: products of a few coordinates (the
#: determinants, the cameras' norms) stay within the float range.
MAX_COORDINATE = 1e100


class DegenerateConfigurationError(ValueError):
    """The points are in a degenerate configuration for the requested computation.

    Raised for coincident points, three collinear points among an image's four basis points,
    four coplanar points among the five space basis points, a point at infinity where a finite
    point is needed, or a problem whose equations have no isolated solution.  It subclasses
    :class:`ValueError`, so ``except ValueError`` catches it too.
    """

    __module__ = "sixpoint"           # shown as it is imported: sixpoint.DegenerateConfigurationError


def _as_real_array(value, name: str, allow_nonfinite: bool = False,
                   copy: bool = True) -> np.ndarray:
    """``value`` as a float array (a new one unless ``copy=False`` and it is float already)."""
    try:
        array = np.asarray(value)
    except Exception as exc:  # ragged lists and the like
        raise ValueError(f"`{name}` could not be read as an array: {exc}") from None
    if array.dtype == object:
        raise ValueError(f"`{name}` is ragged or holds non-numbers; expected a numeric array")
    if array.dtype.kind == "b" or array.dtype.kind not in "iuf":
        raise TypeError(
            f"`{name}` must hold real numbers, got dtype {array.dtype}"
        )
    array = array.astype(float, copy=copy)
    if not allow_nonfinite and not np.all(np.isfinite(array)):
        raise ValueError(f"`{name}` contains NaN or infinity")
    return array


def as_points(value, name: str, dims: tuple[int, int], count: int | None = None,
              min_count: int | None = None) -> np.ndarray:
    """Return ``value`` as a float array of homogeneous points, shape (n, dims[1]).

    ``dims = (d, d + 1)``: Euclidean points with ``d`` coordinates get a trailing 1; homogeneous
    points with ``d + 1`` coordinates are kept as they are.
    """
    array = _as_real_array(value, name)
    euclid, homog = dims
    if array.ndim != 2 or array.shape[1] not in (euclid, homog):
        raise ValueError(
            f"`{name}` must have shape (n, {euclid}) or (n, {homog}), got {array.shape}"
        )
    n = array.shape[0]
    if count is not None and n != count:
        raise ValueError(f"`{name}` must hold exactly {count} points, got {n}")
    if min_count is not None and n < min_count:
        raise ValueError(f"`{name}` must hold at least {min_count} points, got {n}")
    largest = np.max(np.abs(array)) if array.size else 0.0
    if largest > MAX_COORDINATE:
        raise ValueError(f"`{name}` has a coordinate of magnitude {largest:.3g}, beyond the "
                         f"supported {MAX_COORDINATE:g}: rescale the points")
    if array.shape[1] == euclid:
        array = np.hstack([array, np.ones((n, 1))])
    scale = np.max(np.abs(array), axis=1)
    if np.any(scale == 0):
        raise ValueError(f"`{name}` contains an all-zero homogeneous point")
    return array


def as_point_stack(value, name: str, dims: tuple[int, int], count: int | None = None,
                   min_count: int | None = None, views: int | None = None,
                   min_views: int | None = None) -> np.ndarray:
    """Return ``value`` as homogeneous points of several views, shape (V, n, dims[1])."""
    array = _as_real_array(value, name)
    euclid, homog = dims
    if array.ndim != 3 or array.shape[2] not in (euclid, homog):
        raise ValueError(
            f"`{name}` must have shape (V, n, {euclid}) or (V, n, {homog}), got {array.shape}"
        )
    n_views = array.shape[0]
    if views is not None and n_views != views:
        raise ValueError(f"`{name}` must hold exactly {views} views, got {n_views}")
    if min_views is not None and n_views < min_views:
        raise ValueError(f"`{name}` must hold at least {min_views} views, got {n_views}")
    return np.stack([
        as_points(view, f"{name}[{k}]", dims, count=count, min_count=min_count)
        for k, view in enumerate(array)
    ]) if n_views else array


def check_distinct(points: np.ndarray, name: str) -> None:
    """Raise if two homogeneous points of ``points`` (n, d) coincide (up to scale)."""
    unit = points / np.linalg.norm(points, axis=1, keepdims=True)
    # the points coincide when the 2 x d matrix [p_a; p_b] has rank one: every 2 x 2 minor
    # p_a,i p_b,j - p_b,i p_a,j vanishes (all pairs at once; the first pair in order is named)
    products = unit[:, None, :, None] * unit[None, :, None, :]           # (n, n, d, d)
    cross = np.sqrt(np.sum((products - np.swapaxes(products, 2, 3)) ** 2, axis=(2, 3)))
    a, b = np.triu_indices(len(unit), 1)
    close = np.flatnonzero(cross[a, b] < RELATIVE_TOLERANCE ** 0.5 * 1e-2)
    if len(close):
        raise DegenerateConfigurationError(
            f"`{name}`: points {a[close[0]] + 1} and {b[close[0]] + 1} coincide")


def check_finite_points(points: np.ndarray, name: str) -> None:
    """Raise if a homogeneous point (last coordinate zero) lies at infinity."""
    w = points[:, -1]
    scale = np.max(np.abs(points[:, :-1]), axis=1)
    at_infinity = np.abs(w) <= RELATIVE_TOLERANCE * scale
    if np.any(at_infinity):
        k = int(np.flatnonzero(at_infinity)[0])
        raise DegenerateConfigurationError(
            f"`{name}`: point {k + 1} lies at infinity (its last homogeneous coordinate is 0)"
        )
