"""Explicit small-vector algebra over leading axes (faster than np.cross / einsum there)."""

from __future__ import annotations

import numpy as np


def cross(a, b):
    """Cross products of (..., 3) arrays."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def det3(a, b, c):
    """``det[a; b; c]`` of (..., 3) rows."""
    return (a[..., 0] * (b[..., 1] * c[..., 2] - b[..., 2] * c[..., 1])
            + a[..., 1] * (b[..., 2] * c[..., 0] - b[..., 0] * c[..., 2])
            + a[..., 2] * (b[..., 0] * c[..., 1] - b[..., 1] * c[..., 0]))


def dot(a, b):
    """Inner products over the last axis, without conjugation."""
    return sum_last(a * b)


def solve3(matrix, rhs):
    """Solve (..., 3, 3) systems by Cramer's rule; 0 where singular or not finite."""
    r0, r1, r2 = matrix[..., 0, :], matrix[..., 1, :], matrix[..., 2, :]
    c0, c1, c2 = cross(r1, r2), cross(r2, r0), cross(r0, r1)   # columns of the adjugate
    det = dot(r0, c0)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = (c0 * rhs[..., 0:1] + c1 * rhs[..., 1:2] + c2 * rhs[..., 2:3]) / det[..., None]
    return np.where(np.isfinite(x).all(axis=-1, keepdims=True), x, 0)


def sum_last(a):
    """Sum over a short last axis, unrolled (numpy's reduce is slow on axes of length 3-6)."""
    total = a[..., 0]
    for k in range(1, a.shape[-1]):
        total = total + a[..., k]
    return total


def norm_last(a, keepdims=False):
    """Euclidean norms over a short last axis."""
    squares = a.real ** 2 + a.imag ** 2 if np.iscomplexobj(a) else a * a
    result = np.sqrt(sum_last(squares))
    return result[..., None] if keepdims else result
