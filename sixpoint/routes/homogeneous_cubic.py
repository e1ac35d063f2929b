"""Roots of binary cubics ``a1 x^3 + a2 x^2 t + a3 x t^2 + a4 t^3``, vectorised.

Both solver routes end in such a cubic.  Following Sec. IV-B of the paper, each root is sought
in ``x/t`` or in its reciprocal ``t/x``, whichever Cauchy's bound says has the smaller moduli.
The paper prints the bounds as ``(1 + max(|a2|,|a4|)/|a1|)^-1 < |x/t| < 1 + max(|a1|,|a3|)/|a4|``
-- an erratum: Cauchy's theorem for ``a1 z^3 + a2 z^2 + a3 z + a4`` gives

    |a4| / (|a4| + max(|a1|, |a2|, |a3|))  <  |z|  <  1 + max(|a2|, |a3|, |a4|) / |a1|,

and the printed upper bound fails, e.g., for the roots 100, 1, 1 (it gives 3.01).

The roots come in closed form (Cardano, in complex arithmetic, the cube root chosen for
stability), then two Newton steps on the cubic; for the batch solver this replaces the
companion-matrix eigenvalues of :func:`numpy.roots`, which cost several microseconds per
problem.
"""

from __future__ import annotations

import numpy as np

__all__ = ["cauchy_bounds", "homogeneous_cubic_roots"]

_OMEGA = np.exp(2j * np.pi / 3) ** np.arange(3)  # cube roots of unity


def cauchy_bounds(coefficients) -> tuple[float, float]:
    """Cauchy's lower and upper bounds on the root moduli of ``a1 z^3 + a2 z^2 + a3 z + a4``.

    Parameters
    ----------
    coefficients : array_like, shape (4,)
        ``a1 .. a4``, highest power first; ``a1`` and ``a4`` must be non-zero.

    Returns
    -------
    lower, upper : float

    Examples
    --------
    >>> lower, upper = cauchy_bounds(np.poly([100.0, 1.0, 1.0]))
    >>> bool(lower < 1 < 100 < upper)
    True
    """
    a = np.abs(np.asarray(coefficients, dtype=float))
    upper = 1 + a[1:].max() / a[0]
    lower = a[3] / (a[3] + a[:3].max())
    return float(lower), float(upper)


def homogeneous_cubic_roots(coefficients, newton_steps: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """The three roots ``(x, t)`` of binary cubics, each scaled to ``max(|x|, |t|) = 1``.

    Parameters
    ----------
    coefficients : array_like, shape (4, ...)
        ``a1 .. a4`` of ``a1 x^3 + a2 x^2 t + a3 x t^2 + a4 t^3`` (real); the trailing axes
        are the batch.
    newton_steps : int
        Newton steps on the monic cubic after the closed form.

    Returns
    -------
    roots : ndarray of complex, shape (2, 3, ...)
        ``x`` and ``t`` of the three roots, with multiplicity.
    valid : ndarray of bool, shape (...)
        False where ``a1 = a4 = 0`` (roots at 0 and infinity both; the cubic is degenerate for
        the solvers) or a coefficient is not finite.

    Examples
    --------
    >>> roots, valid = homogeneous_cubic_roots(np.poly([2.0, -1.0, 0.5]))
    >>> np.sort((roots[0] / roots[1]).real).round(12) + 0.0, bool(valid)
    (array([-1. ,  0.5,  2. ]), True)
    """
    a = np.asarray(coefficients, dtype=float)
    magnitude = np.abs(a)
    with np.errstate(divide="ignore", invalid="ignore"):
        bound_x = 1 + np.maximum(np.maximum(magnitude[1], magnitude[2]), magnitude[3]) / magnitude[0]
        bound_t = 1 + np.maximum(np.maximum(magnitude[0], magnitude[1]), magnitude[2]) / magnitude[3]
    flip = bound_t < bound_x                                  # solve in t/x instead of x/t
    ordered = np.where(flip, a[::-1], a)
    valid = np.isfinite(a).all(axis=0) & (ordered[0] != 0)
    lead = np.where(valid, ordered[0], 1.0)
    b, c, d = (ordered[k] / lead for k in (1, 2, 3))          # z^3 + b z^2 + c z + d
    p = c - b * b / 3
    q = 2 * b * b * b / 27 - b * c / 3 + d
    root = np.sqrt(np.asarray(q * q / 4 + p * p * p / 27, dtype=complex))
    w = -q / 2 + np.where(q <= 0, root, -root)   # the larger of -q/2 +- root (no cancellation)
    modulus, angle = np.cbrt(np.abs(w)), np.angle(w) / 3
    u = np.empty(w.shape, dtype=complex)               # the principal cube root, in polar form
    u.real, u.imag = modulus * np.cos(angle), modulus * np.sin(angle)
    u = _OMEGA.reshape((3,) + (1,) * u.ndim) * u              # (3, ...) cube roots
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(u != 0, u - p / (3 * u), 0)
    z = t - b / 3
    for _ in range(newton_steps):                             # Newton on the monic cubic
        value = ((z + b) * z + c) * z + d
        slope = (3 * z + 2 * b) * z + c
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(slope != 0, value / slope, 0)
        z = z - step
    scale = 1 / np.maximum(np.abs(z), 1)                      # to max(|x|, |t|) = 1
    z, scale = z * scale, scale + 0j
    pairs = np.where(flip, np.stack([scale, z]), np.stack([z, scale]))
    return np.where(valid, pairs, np.nan), valid
