"""The batch solver's public face: N problems at once, degenerate ones flagged in a mask.

:func:`solve_three_views_batch` runs the kernel (:mod:`sixpoint.kernel`) in equal chunks of at
most :data:`CHUNK` problems, which stay in cache and bound the temporaries' memory, and collects
the certified real solutions, sorted by ``alpha`` and padded to three.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from ._small import largest_entry
from ._validation import _as_real_array
from .kernel import batch_cameras, invariants_of_points, kernel_layout, solve_kernel
from .routes import DEFAULT_METHOD, get_route

__all__ = ["CHUNK", "BatchSolutions", "solve_three_views_batch"]

#: Problems per kernel call.
CHUNK = 1 << 13


@dataclass(frozen=True)
class BatchSolutions:
    """Real solutions of N problems, padded to three.

    Attributes
    ----------
    invariants : ndarray, shape (N, 3, 3)
        ``(alpha, beta, gamma)`` of each real solution, sorted by ``alpha``; NaN rows pad the
        missing solutions.  A point 6 at infinity in the frame of points 1-5 (``T = 0``) has
        infinite invariants (+-inf by the sign of X, Y, Z).
    counts : ndarray of int, shape (N,)
        Number of real solutions (0 for a degenerate problem).
    degenerate : ndarray of bool, shape (N,)
        Problems that were not solved: non-finite input, a point at infinity, coincident
        points, three collinear basis points in a view, dependent views, a degenerate cubic,
        or no root that reprojects the six points
        (:data:`sixpoint.kernel.RESIDUAL_TOLERANCE`).
    residuals : ndarray, shape (N, 3)
        Each solution's certificate: the largest distance (input units, px for pixels) between
        an input point and its reprojection through the solution's cameras (NaN padded).
    points : ndarray, shape (N, 3, 4)
        Each solution's point 6, ``(X, Y, Z, T)`` with unit norm (NaN padded).
    cameras : ndarray, shape (N, 3, 3, 3, 4), or None
        Per solution, the three pixel cameras (NaN padded); only with ``return_cameras=True``.
    """

    invariants: np.ndarray
    counts: np.ndarray
    degenerate: np.ndarray
    residuals: np.ndarray
    points: np.ndarray
    cameras: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.counts)

    def __getitem__(self, index) -> "BatchSolutions":
        """The problems ``index`` (a slice, an index array or a mask) as a batch; an integer
        gives a batch of one.

        Examples
        --------
        >>> from sixpoint.simulation import random_problem
        >>> result = solve_three_views_batch(np.stack([random_problem(rng=s).views for s in range(4)]))
        >>> len(result[1:3]), len(result[2]), result[2].counts.tolist() == result.counts[2:3].tolist()
        (2, 1, True)
        """
        if isinstance(index, (int, np.integer)):
            index = slice(index, index + 1 if index != -1 else None)
        return BatchSolutions(*(None if field is None else field[index] for field in
                                (self.invariants, self.counts, self.degenerate, self.residuals,
                                 self.points, self.cameras)))

    def closest(self, reference) -> np.ndarray:
        """The invariants (N, 3) of each problem's real solution closest to ``reference`` --
        one (3,) for every problem or one per problem (N, 3) -- NaN where there is none.

        Examples
        --------
        >>> from sixpoint import space_invariants
        >>> from sixpoint.simulation import random_problem
        >>> problems = [random_problem(rng=s) for s in range(3)]
        >>> result = solve_three_views_batch(np.stack([p.views for p in problems]))
        >>> truth = np.array([space_invariants(p.points) for p in problems])
        >>> bool(np.allclose(result.closest(truth), truth, rtol=1e-9))
        True
        """
        reference = np.asarray(reference, dtype=float)
        reference = reference[:, None] if reference.ndim == 2 else reference
        distance = np.linalg.norm(self.invariants - reference, axis=-1)          # (N, 3)
        distance = np.where(np.isnan(distance), np.inf, distance)
        best = np.argmin(distance, axis=-1)
        closest = self.invariants[np.arange(len(best)), best]
        return np.where((self.counts > 0)[:, None], closest, np.nan)


def _threads(workers) -> int:
    """The number of threads for ``workers`` (a positive int, or -1 for every core)."""
    if isinstance(workers, (bool, np.bool_)) or not isinstance(workers, (int, np.integer)) \
            or not (workers >= 1 or workers == -1):
        raise ValueError(f"`workers` must be a positive integer or -1 (every core), got {workers!r}")
    return os.cpu_count() or 1 if workers == -1 else int(workers)


def _solve_chunk(views: np.ndarray, method: str, return_cameras: bool):
    usable = np.all(np.isfinite(views), axis=(1, 2, 3))                  # (n,)
    if views.shape[-1] == 3:
        usable &= ~np.any(np.all(views == 0, axis=3), axis=(1, 2))       # no (0, 0, 0) point
    if not np.all(usable):
        views = np.where(usable[:, None, None, None], views, 1.0)
    # the layout is passed on, not kept here: the kernel frees it once it has the canonical views
    result = solve_kernel(kernel_layout(views), method, complex_roots=False)
    with np.errstate(all="ignore"):
        return _collect(result, usable, return_cameras)


def _root_order(key):
    """The permutation (3, n) that sorts the three roots, axis 0 of ``key`` (3, n), ascending,
    by a three-comparator network (no per-problem sort calls; equal keys keep their order)."""
    key = key.copy()
    order = np.broadcast_to(np.arange(3)[:, None], key.shape).copy()
    for a, b in ((0, 1), (1, 2), (0, 1)):
        swap = key[b] < key[a]
        for array in (key, order):     # both sides are built before either is assigned
            array[a], array[b] = (np.where(swap, array[b], array[a]),
                                  np.where(swap, array[a], array[b]))
    return order


def _collect(result, usable, return_cameras):
    real = result["accepted"] & result["is_real"] & usable               # (3, n)
    point = result["points"].real                                        # (4, 3, n)
    with np.errstate(divide="ignore", invalid="ignore"):
        key = np.where(real, point[0] / point[3], np.inf)                 # alpha
    order = _root_order(np.where(np.isnan(key), np.inf, key))
    real = np.take_along_axis(real, order, axis=0)
    residual = np.where(real, np.take_along_axis(result["residual"], order, axis=0), np.nan)
    point = np.take_along_axis(point, order[None], axis=1)
    sign = np.where(largest_entry(point) < 0, -1.0, 1.0)                 # (3, n)
    cameras = None
    if return_cameras:           # from the sorted points (a camera depends on its point only)
        cameras = batch_cameras(np.where(real, point, 1.0), result["p5"], result["p6"],
                                result["inverse"], np.where(real, sign, np.nan))  # (n, R, V, 3, 4)
    point = np.where(real, point * sign, np.nan)
    invariants = invariants_of_points(point)                             # (3, 3, n)
    return (np.ascontiguousarray(np.transpose(invariants, (2, 1, 0))), real.sum(axis=0),
            result["degenerate"] | ~usable, np.ascontiguousarray(residual.T),
            np.ascontiguousarray(np.transpose(point, (2, 1, 0))), cameras)


def solve_three_views_batch(views, *, method: str = DEFAULT_METHOD,
                            return_cameras: bool = False, workers: int = 1) -> BatchSolutions:
    """Solve N six-point three-view problems at once (vectorised numpy).

    Same solutions as :func:`sixpoint.solve_three_views` (to rounding), but degenerate problems
    are flagged in ``degenerate`` instead of raising, so one bad problem does not stop the rest.

    Parameters
    ----------
    views : array_like, shape (N, 3, 6, 2) or (N, 3, 6, 3)
        N problems: six points in three images each, pixels or homogeneous.
    method : {"p5", "cubic"}
        The solver route, as in :func:`sixpoint.solve_three_views`.
    return_cameras : bool
        Also return the cameras of every solution.
    workers : int
        Threads solving chunks of :data:`CHUNK` problems at once (numpy releases the GIL in
        its loops); -1 uses every core, as in :mod:`scipy.fft`.  The results do not depend on
        it.

    Returns
    -------
    BatchSolutions

    Raises
    ------
    ValueError
        ``views`` is not of shape (N, 3, 6, 2|3), an unknown ``method``, or ``workers`` neither
        a positive integer nor -1.
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint import solve_three_views_batch, space_invariants
    >>> from sixpoint.simulation import random_problem
    >>> problems = [random_problem(rng=seed) for seed in range(4)]
    >>> views = np.stack([p.views for p in problems])
    >>> views[3, 0, 1] = views[3, 0, 0]                  # a degenerate problem: coincident points
    >>> result = solve_three_views_batch(views)
    >>> result.counts.tolist(), result.degenerate.tolist()
    ([3, 3, 3, 0], [False, False, False, True])
    >>> truth = space_invariants(problems[0].points)
    >>> bool(np.nanmin(np.linalg.norm(result.invariants[0] - truth, axis=-1)) < 1e-9)
    True
    """
    get_route(method)
    array = _as_real_array(views, "views", allow_nonfinite=True, copy=False)
    if array.ndim != 4 or array.shape[1:3] != (3, 6) or array.shape[3] not in (2, 3):
        raise ValueError(f"`views` must have shape (N, 3, 6, 2) or (N, 3, 6, 3), got {array.shape}")
    threads = _threads(workers)
    bounds = np.linspace(0, len(array), -(-len(array) // CHUNK) + 1).round().astype(int)
    chunks = [array[start:stop] for start, stop in zip(bounds[:-1], bounds[1:])]
    if threads > 1 and len(chunks) > 1:
        with ThreadPoolExecutor(min(threads, len(chunks))) as pool:
            parts = list(pool.map(lambda chunk: _solve_chunk(chunk, method, return_cameras),
                                  chunks))
    else:
        parts = [_solve_chunk(chunk, method, return_cameras) for chunk in chunks]
    parts = parts or [
        (np.empty((0, 3, 3)), np.empty(0, int), np.empty(0, bool), np.empty((0, 3)),
         np.empty((0, 3, 4)), np.empty((0, 3, 3, 3, 4)) if return_cameras else None)]
    invariants, counts, degenerate, residuals, points, cameras = (
        np.concatenate(x) if x[0] is not None else None for x in zip(*parts))
    return BatchSolutions(invariants, counts, degenerate, residuals, points, cameras)
