"""Explicit small-vector algebra, components on the LEADING axis.

The solver's kernel keeps every small structure (a point's coordinates, a view's invariants, a
3 x 3 matrix) on the leading axes and the batch -- roots, views, problems -- on the trailing
ones, so that each component is a contiguous row over the batch and every operation below
runs on whole rows.  A single vector or matrix is the batch of no problems.
"""

from __future__ import annotations

import numpy as np


def cross(a, b):
    """Cross products of (3, ...) arrays."""
    a0, a1, a2 = a[0], a[1], a[2]
    b0, b1, b2 = b[0], b[1], b[2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def dot(a, b):
    """Inner products over the leading axis, without conjugation."""
    return sum_first(a * b)


def solve3(matrix, rhs):
    """Solve (3, 3, ...) systems for (3, ...) right-hand sides by Cramer's rule; 0 where
    singular or not finite."""
    r0, r1, r2 = matrix[0], matrix[1], matrix[2]
    c0, c1, c2 = cross(r1, r2), cross(r2, r0), cross(r0, r1)   # columns of the adjugate
    det = dot(r0, c0)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = (c0 * rhs[0] + c1 * rhs[1] + c2 * rhs[2]) / det
    return np.where(np.isfinite(x).all(axis=0), x, 0)


def sum_first(a):
    """Sum over the short leading axis, row by row (an array, or a sequence of arrays); unlike
    the built-in ``sum`` no pass adds the start value 0."""
    total = a[0]
    for item in a[1:]:
        total = total + item
    return total


def norm_first(a):
    """Euclidean norms over the leading axis (real or complex)."""
    squares = a.real ** 2 + a.imag ** 2 if np.iscomplexobj(a) else a * a
    return np.sqrt(sum_first(squares))


def largest_entry(a):
    """The entry of largest modulus along the leading axis (the first of equals), (...)."""
    largest = a[0]
    for item in a[1:]:
        largest = np.where(np.abs(item) > np.abs(largest), item, largest)
    return largest
