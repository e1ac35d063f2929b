import numpy as np
import pytest

from sixpoint import epipole, fundamental_matrix, reconstruct, solve_three_views
from sixpoint.epipolar import canonical_fundamental_matrix, skew
from sixpoint.reconstruction import reprojection_errors
from sixpoint.simulation import project, random_problem


def homogeneous(x):
    return np.c_[x, np.ones(len(x))]


class TestReconstruct:
    def test_reprojects_true_cameras(self):
        problem = random_problem(rng=0, n_points=30, n_views=4)
        X = reconstruct(problem.cameras, problem.views)
        assert X.shape == (30, 4)
        assert reprojection_errors(problem.cameras, X, problem.views).max() < 1e-8

    def test_from_six_point_cameras(self):
        # Sec. V-B: cameras from six points, then any further point
        problem = random_problem(rng=1, n_points=40)
        for solution in solve_three_views(problem.views[:, :6]):
            X = reconstruct(solution.cameras, problem.views)
            errors = reprojection_errors(solution.cameras, X, problem.views)
            assert errors[:, :6].max() < 1e-7
        truth = [s for s in solve_three_views(problem.views[:, :6])
                 if reprojection_errors(s.cameras, reconstruct(s.cameras, problem.views),
                                        problem.views).max() < 1e-6]
        assert len(truth) >= 1

    def test_single_point(self):
        problem = random_problem(rng=2, n_points=1, n_views=2)
        X = reconstruct(problem.cameras, problem.views)
        assert reprojection_errors(problem.cameras, X, problem.views).max() < 1e-8

    @pytest.mark.parametrize("cameras, tracks, match", [
        (np.ones((2, 3, 3)), np.ones((2, 4, 2)), r"shape \(V, 3, 4\)"),
        (np.ones((2, 3, 4)), np.ones((2, 4, 2)), "rank below 3"),
        (np.tile(np.eye(3, 4), (2, 1, 1)), np.ones((3, 4, 2)), "exactly 2 views"),
        (np.tile(np.eye(3, 4), (2, 1, 1)), np.full((2, 4, 2), np.nan), "NaN"),
    ])
    def test_errors(self, cameras, tracks, match):
        with pytest.raises(ValueError, match=match):
            reconstruct(cameras, tracks)


    def test_refined_is_independent_of_the_projective_frame(self):
        """The linear solution moves with the cameras' frame (here by up to pixels); the refined
        one is the frame-free minimum of the reprojection error, below the linear cost."""
        problem = random_problem(rng=0, n_points=200)
        rng = np.random.default_rng(0)
        tracks = problem.views + rng.normal(0, 1, problem.views.shape)
        H = rng.normal(size=(4, 4))

        def errors(cameras, refine):
            return reprojection_errors(cameras, reconstruct(cameras, tracks, refine=refine),
                                       tracks)
        linear, refined = errors(problem.cameras, False), errors(problem.cameras, True)
        assert np.abs(errors(problem.cameras @ H, False) - linear).max() > 0.1
        assert np.abs(errors(problem.cameras @ H, True) - refined).max() < 1e-5
        assert np.all((refined ** 2).sum(axis=0) <= (linear ** 2).sum(axis=0) * (1 + 1e-12))
        assert (refined ** 2).sum() < 0.99 * (linear ** 2).sum()

    def test_refined_keeps_exact_points(self):
        problem = random_problem(rng=1, n_points=20)
        X = reconstruct(problem.cameras, problem.views, refine=True)
        assert reprojection_errors(problem.cameras, X, problem.views).max() < 1e-8


class TestFundamentalMatrix:
    def test_holds_on_extra_points(self):
        problem = random_problem(rng=3, n_points=50)
        solution = solve_three_views(problem.views[:, :6])
        for s in solution:
            for i, j in ((0, 1), (1, 2), (0, 2), (2, 0)):
                F = fundamental_matrix(s.cameras, i, j)
                assert abs(np.linalg.det(F)) < 1e-12
                r = np.einsum("ni,ij,nj->n", homogeneous(problem.views[j, :6]), F,
                              homogeneous(problem.views[i, :6]))
                assert np.abs(r).max() < 1e-8

    def test_matches_true_cameras(self):
        problem = random_problem(rng=4, n_points=6)
        true_F = fundamental_matrix(problem.cameras, 0, 1)
        found = [fundamental_matrix(s.cameras, 0, 1) for s in solve_three_views(problem.views)]
        assert min(min(np.linalg.norm(F - true_F), np.linalg.norm(F + true_F))
                   for F in found) < 1e-8

    def test_epipoles_are_null_vectors(self):
        P = random_problem(rng=5).cameras
        F = fundamental_matrix(P, 0, 1)
        assert np.abs(epipole(P, 0, 1) @ F).max() < 1e-10
        assert np.abs(F @ epipole(P, 1, 0)).max() < 1e-10

    def test_paper_closed_form(self):
        # Sec. V-C: F_ji for the canonical cameras C = [diag(c) | 1]
        rng = np.random.default_rng(6)
        c_i, c_j = rng.normal(size=3), rng.normal(size=3)
        cams = np.array([np.c_[np.diag(c), np.ones(3)] for c in (c_i, c_j)])
        e = cams[1] @ np.r_[-1 / c_i, 1]  # C_j ker(C_i)
        np.testing.assert_allclose(e / e[0], (1 - c_j / c_i) / (1 - c_j[0] / c_i[0]))
        F = canonical_fundamental_matrix(c_i, c_j)
        G = fundamental_matrix(cams, 0, 1)
        F, G = F / np.linalg.norm(F), G / np.linalg.norm(G)
        assert min(np.linalg.norm(F - G), np.linalg.norm(F + G)) < 1e-10

    def test_errors(self):
        P = random_problem(rng=5).cameras
        with pytest.raises(ValueError, match="`i` and `j` must differ"):
            fundamental_matrix(P, 1, 1)
        with pytest.raises(ValueError, match="`j` must be a camera index"):
            epipole(P, 0, 3)
        with pytest.raises(ValueError, match="same centre"):
            epipole(np.stack([P[0], 2 * P[0]]), 0, 1)

    def test_skew(self):
        v, w = np.array([1.0, 2, 3]), np.array([-2.0, 0.5, 4])
        np.testing.assert_allclose(skew(v) @ w, np.cross(v, w))


@pytest.mark.parametrize("scale", [1e154, 1e-200, 1e300, 1e-300])
def test_reconstruct_is_independent_of_the_cameras_scale(scale):
    """Cameras scaled by 1e154 gave points with 192 px error and an overflow warning, by 1e-200
    a LinAlgError; the cameras are scaled to largest entry 1 first (warnings are errors here)."""
    problem = random_problem(rng=1, n_points=10)
    X = reconstruct(problem.cameras * scale, problem.views)
    assert np.abs(project(problem.cameras, X) - problem.views).max() < 1e-9


def test_reconstruct_refuses_an_all_zero_camera():
    problem = random_problem(rng=1, n_points=10)
    cameras = problem.cameras.copy()
    cameras[1] = 0
    with pytest.raises(ValueError, match=r"`cameras\[1\]` is all zero"):
        reconstruct(cameras, problem.views)


def test_coordinates_beyond_the_float_range_of_products_are_refused():
    from sixpoint import solve_three_views
    problem = random_problem(rng=1)
    with pytest.raises(ValueError, match=r"`views\[0\]` has a coordinate of magnitude .* beyond"):
        solve_three_views(problem.views * 1e300)
