"""The generated cubic coefficients: regenerated identically, and checked numerically."""

import numpy as np
import pytest

from sixpoint.routes import cubic_coefficients, derive_cubic_coefficients as derive
from sixpoint.routes.quan_cubic import (h_coefficients, parasite_coefficients,
                                        resultant_coefficients)
from sixpoint.invariants import space_canonical_point
from sixpoint.simulation import random_problem
from sixpoint.invariants import view_invariants


def test_generated_module_is_up_to_date():
    assert derive.TARGET.read_text() == derive.generate_source()


def invariants_of(seed):
    problem = random_problem(rng=seed)
    _, _, _, i = view_invariants(problem.views)
    return i, space_canonical_point(problem.points)


@pytest.mark.parametrize("seed", range(10))
def test_cubic_is_deflated_resultant(seed):
    """a1..a4 times (x - 1) b(x) equals the numerically formed octic / (X T)."""
    i, _ = invariants_of(seed)
    e1, e2 = resultant_coefficients(i[0], i[1]), resultant_coefficients(i[1], i[2])
    c, d = h_coefficients(e1, e2)
    B = lambda e: np.array([e[0], e[2], e[6]])
    C = lambda e: np.array([e[3], e[4]])
    r = np.polysub(np.polymul(B(e1), C(e2)), np.polymul(B(e2), C(e1)))
    octic = np.polyadd(np.polymul(np.polymul(d, d), [1, 0]), np.polymul(c, r))
    a = cubic_coefficients.cubic_coefficients(i[0][:5], i[1][:5], i[2][:5])
    product = np.polymul(np.polymul(a, [1, -1]), parasite_coefficients(i[1]))
    np.testing.assert_allclose(product, octic, atol=1e-12 * np.abs(octic).max())


@pytest.mark.parametrize("seed", range(10))
def test_true_alpha_is_a_root(seed):
    i, point = invariants_of(seed)
    a = cubic_coefficients.cubic_coefficients(i[0][:5], i[1][:5], i[2][:5])
    alpha = point[0] / point[3]
    assert abs(np.polyval(a, alpha)) < 1e-10 * np.abs(a).max() * max(1, abs(alpha)) ** 3


def test_paper_c_d_match_the_derivation():
    rng = np.random.default_rng(0)
    e1, e2 = rng.normal(size=7), rng.normal(size=7)
    c, d = h_coefficients(e1, e2)
    c_ref, d_ref, _ = derive.h_coefficients(list(e1), list(e2), 0.0)
    np.testing.assert_allclose(c, c_ref, atol=1e-14)
    np.testing.assert_allclose(d, d_ref, atol=1e-14)


def test_printed_lists_disagree_where_recorded():
    report = derive.compare_with_paper()
    assert report[0].endswith("equals +-(our e6)")
    assert sum("is no coefficient" in line for line in report) == 4
    assert "derived b = [i1*i2, i1*i6 + i2*i5 - i3*i4, i5*i6]" in report[-1]


def test_resultant_coefficients_match_sympy():
    i = np.random.default_rng(1).normal(size=(2, 6))
    ours = resultant_coefficients(i[0], i[1])
    reference = derive.resultant_coefficients(list(i[0]), list(i[1]))
    np.testing.assert_allclose(ours, reference, atol=1e-14)
