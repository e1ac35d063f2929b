import numpy as np
import pytest

from sixpoint import solve_five_views, solve_many_views, space_invariants
from sixpoint.five_views import linear_relative_invariants
from sixpoint.simulation import random_problem
from sixpoint.invariants import view_invariants


@pytest.mark.parametrize("n_views", [5, 9])
def test_exact_recovery(n_views):
    for seed in range(30):
        problem = random_problem(rng=seed, n_views=n_views)
        solution = solve_five_views(problem.views)
        np.testing.assert_allclose(solution.invariants, space_invariants(problem.points),
                                   rtol=1e-8)
        assert solution.cameras.shape == (n_views, 3, 4)


def test_erratum_plain_null_space_is_trivial():
    # the paper's "linear solution ignoring the quadrics" returns (1, ..., 1) for five views
    problem = random_problem(rng=1, n_views=5)
    _, _, _, invariants = view_invariants(problem.views)
    _, singular, vt = np.linalg.svd(invariants)
    assert singular[-1] < 1e-12  # rank 4, never 5: the null space is a pencil
    null = vt[-2:]
    ones = np.ones(6) / np.sqrt(6)
    assert np.linalg.norm(null.T @ (null @ ones) - ones) < 1e-10  # 1 lies in it


def test_four_views_suffice_for_the_corrected_method():
    problem = random_problem(rng=2, n_views=4)
    _, _, _, invariants = view_invariants(problem.views)
    I = linear_relative_invariants(invariants)
    np.testing.assert_allclose(I[[1, 3, 1]] / I[[5, 5, 2]], space_invariants(problem.points),
                               rtol=1e-8)


def test_too_few_views():
    with pytest.raises(ValueError, match="at least 4 views"):
        solve_many_views(random_problem(rng=0, n_views=3).views)


def test_four_views_suffice_and_the_old_name_remains():
    """The linear method needs four views (the paper says five); ``solve_five_views`` is the
    earlier name of ``solve_many_views``."""
    problem = random_problem(rng=6, n_views=4)
    np.testing.assert_allclose(solve_many_views(problem.views).invariants,
                               space_invariants(problem.points), rtol=1e-8)
    assert solve_five_views is solve_many_views
