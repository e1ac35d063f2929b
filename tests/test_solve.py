import itertools

import numpy as np
import pytest

from sixpoint import DegenerateConfigurationError, solve_three_views, space_invariants
from sixpoint.cameras import camera_scale, paper_camera_scales
from sixpoint.invariants import space_canonical_point
from sixpoint.simulation import random_problem
from sixpoint.invariants import view_invariants
from sixpoint.routes import ROUTES as METHODS

from conftest import same_point

METHOD_NAMES = sorted(METHODS)
SEEDS = range(200)


def reprojection(solution, views):
    projected = np.einsum("vij,nj->vni", solution.cameras, solution.points)
    projected = projected[..., :2] / projected[..., 2:]
    return np.abs(projected - views).max()


@pytest.mark.parametrize("method", METHOD_NAMES)
class TestSolveThreeViews:
    def test_smoke(self, method):
        solutions = solve_three_views(random_problem(rng=0).views, method=method)
        assert 1 <= len(solutions) <= 3
        s = solutions[0]
        assert s.invariants.shape == (3,) and s.point.shape == (4,)
        assert s.cameras.shape == (3, 3, 4) and s.points.shape == (6, 4)
        assert s.is_real and s.method == method

    def test_true_solution_always_found(self, method):
        for seed in SEEDS:
            problem = random_problem(rng=seed)
            truth = space_canonical_point(problem.points)
            solutions = solve_three_views(problem.views, method=method)
            assert any(same_point(s.point, truth, 1e-8) for s in solutions), seed

    def test_every_solution_reprojects(self, method):
        for seed in SEEDS:
            problem = random_problem(rng=seed)
            for s in solve_three_views(problem.views, method=method):
                assert reprojection(s, problem.views) < 1e-7, seed

    def test_complex_roots_complete_three(self, method):
        counts = set()
        for seed in range(40):
            solutions = solve_three_views(random_problem(rng=seed).views, method=method,
                                          return_complex=True)
            assert len(solutions) == 3
            reals = sum(s.is_real for s in solutions)
            counts.add(reals)
            for s in solutions[reals:]:
                assert np.iscomplexobj(s.point) and not s.is_real
        assert counts == {1, 3}  # both cases occur among generic problems

    def test_view_permutation_invariance(self, method):
        problem = random_problem(rng=7)
        reference = sorted(tuple(np.round(s.invariants, 8))
                           for s in solve_three_views(problem.views, method=method))
        for order in itertools.permutations(range(3)):
            got = sorted(tuple(np.round(s.invariants, 8))
                         for s in solve_three_views(problem.views[list(order)], method=method))
            np.testing.assert_allclose(got, reference, rtol=1e-7)

    def test_identical_views_are_degenerate(self, method):
        views = random_problem(rng=3).views
        with pytest.raises(DegenerateConfigurationError, match="linearly dependent"):
            solve_three_views(np.stack([views[0], views[0], views[1]]), method=method)

    def test_collinear_basis_points_in_a_view(self, method):
        views = random_problem(rng=3).views.copy()
        views[1, 3] = 0.5 * views[1, 0] + 0.5 * views[1, 2]
        with pytest.raises(DegenerateConfigurationError, match=r"`views\[1\]`: points 1, 3, 4"):
            solve_three_views(views, method=method)


def test_routes_agree():
    for seed in SEEDS:
        views = random_problem(rng=seed).views
        a, b = (solve_three_views(views, method=m) for m in METHOD_NAMES)
        assert len(a) == len(b), seed
        for x, y in zip(a, b):
            assert same_point(x.point, y.point, 1e-8), seed


def test_paper_camera_scales_agree_with_least_squares():
    problem = random_problem(rng=11)
    _, p5, p6, _ = view_invariants(problem.views)
    point = space_canonical_point(problem.points)
    alpha_beta_gamma = point[:3] / point[3]
    for j in range(3):
        first, second = paper_camera_scales(alpha_beta_gamma, p5[j], p6[j])
        k = camera_scale(point, p5[j], p6[j])
        np.testing.assert_allclose([first, second], [k, k], rtol=1e-9)


@pytest.mark.parametrize("views, error, match", [
    (np.ones((2, 6, 2)), ValueError, "exactly 3 views"),
    (np.ones((3, 5, 2)), ValueError, "exactly 6 points"),
    (np.ones((3, 6)), ValueError, r"shape \(V, n, 2\)"),
    (np.full((3, 6, 2), np.nan), ValueError, "NaN"),
    (np.full((3, 6, 2), "x"), TypeError, "real numbers"),
])
def test_bad_shapes(views, error, match):
    with pytest.raises(error, match=match):
        solve_three_views(views)


def test_unknown_method():
    with pytest.raises(ValueError, match="`method` must be one of"):
        solve_three_views(random_problem(rng=0).views, method="maple")


def test_coincident_points_in_a_view():
    views = random_problem(rng=5).views.copy()
    views[2, 5] = views[2, 4]
    with pytest.raises(DegenerateConfigurationError, match="points 5 and 6 coincide"):
        solve_three_views(views)


def test_paper_points_exact():
    from conftest import PAPER_POINTS
    from sixpoint.simulation import look_at_camera, project
    centres = [(80, -20, 30), (85, 0, 25), (80, 25, 35)]
    cameras = np.array([look_at_camera(c, (3, 8, 7)) for c in centres])
    truth = space_invariants(PAPER_POINTS)
    solutions = solve_three_views(project(cameras, PAPER_POINTS))
    assert any(np.allclose(s.invariants, truth, rtol=1e-10) for s in solutions)


@pytest.mark.parametrize("pair", [(a, b) for a in range(6) for b in range(a + 1, 6)])
def test_every_coincident_pair_is_degenerate(pair):
    """Exact coincidences of any two of the six points, in the scalar and the batch solver
    (the batch kernel finds those of two basis points as a zero basis triangle)."""
    from sixpoint import solve_three_views_batch
    a, b = pair
    views = random_problem(rng=5).views.copy()
    views[1, b] = views[1, a]
    with pytest.raises(DegenerateConfigurationError, match=f"points {a + 1} and {b + 1} coincide"):
        solve_three_views(views)
    result = solve_three_views_batch(views[None])
    assert result.degenerate.tolist() == [True] and result.counts.tolist() == [0]
