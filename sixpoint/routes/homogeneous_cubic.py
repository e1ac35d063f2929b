"""Roots of a binary cubic ``a1 x^3 + a2 x^2 t + a3 x t^2 + a4 t^3``, as homogeneous pairs.

Both solver routes end in such a cubic.  Following Sec. IV-B of the paper, the root is sought
in ``x/t`` or in its reciprocal ``t/x``, whichever Cauchy's bound says has the smaller moduli.
The paper prints the bounds as ``(1 + max(|a2|,|a4|)/|a1|)^-1 < |x/t| < 1 + max(|a1|,|a3|)/|a4|``
-- an erratum: Cauchy's theorem for ``a1 z^3 + a2 z^2 + a3 z + a4`` gives

    |a4| / (|a4| + max(|a1|, |a2|, |a3|))  <  |z|  <  1 + max(|a2|, |a3|, |a4|) / |a1|,

and the printed upper bound fails, e.g., for the roots 100, 1, 1 (it gives 3.01).  The roots
themselves come from :func:`numpy.roots` (eigenvalues of the companion matrix).
"""

from __future__ import annotations

import numpy as np

__all__ = ["cauchy_bounds", "homogeneous_cubic_roots"]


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


def homogeneous_cubic_roots(coefficients) -> np.ndarray:
    """Roots ``(x, t)`` of a binary cubic, each scaled so that ``max(|x|, |t|) = 1``.

    Parameters
    ----------
    coefficients : array_like, shape (4,)
        ``a1 .. a4`` of ``a1 x^3 + a2 x^2 t + a3 x t^2 + a4 t^3``.

    Returns
    -------
    roots : ndarray of complex, shape (r, 2)
        ``r <= 3`` roots; fewer when the cubic degenerates (all coefficients zero gives none).

    Examples
    --------
    >>> roots = homogeneous_cubic_roots(np.poly([2.0, -1.0, 0.5]))
    >>> np.sort((roots[:, 0] / roots[:, 1]).real).round(12) + 0.0
    array([-1. ,  0.5,  2. ])
    """
    a = np.asarray(coefficients, dtype=complex if np.iscomplexobj(coefficients) else float)
    magnitude = np.abs(a)
    if magnitude.max() == 0:
        return np.empty((0, 2), dtype=complex)
    # Cauchy's upper bounds on |x/t| and on |t/x|; solve in the variable with smaller moduli
    bound_x = np.inf if magnitude[0] == 0 else 1 + magnitude[1:].max() / magnitude[0]
    bound_t = np.inf if magnitude[3] == 0 else 1 + magnitude[:3].max() / magnitude[3]
    if bound_x <= bound_t:
        z = np.roots(a)
        pairs = np.column_stack([z, np.ones_like(z)])
    else:
        z = np.roots(a[::-1])
        pairs = np.column_stack([np.ones_like(z), z])
    pairs = pairs.astype(complex)
    if len(pairs):
        pairs /= np.max(np.abs(pairs), axis=1, keepdims=True)
    return pairs
