import numpy as np
import pytest
from hypothesis import assume, given, strategies as st

from sixpoint import (DegenerateConfigurationError, image_invariants, plane_collineation,
                      relation_residual, space_collineation, space_invariants)
from sixpoint.simulation import random_problem

from conftest import PAPER_POINTS, random_collineation


class TestSpaceInvariants:
    def test_paper_ground_truth(self):
        # Sec. VI-A.1; the tables print (0.526421, 1.880620, 0.745762), the issue and the
        # exact value round to (0.526421, 1.880619, 0.745763)
        np.testing.assert_allclose(space_invariants(PAPER_POINTS),
                                   (0.526421, 1.880619, 0.745763), atol=6e-7)

    def test_homogeneous_input_same(self):
        homogeneous = np.c_[PAPER_POINTS, np.ones(6)] * 3.0
        np.testing.assert_allclose(space_invariants(homogeneous), space_invariants(PAPER_POINTS))

    @given(st.integers(0, 2**32 - 1))
    def test_invariant_under_collineation(self, seed):
        rng = np.random.default_rng(seed)
        X = rng.uniform(-1, 1, (6, 3))
        H = random_collineation(rng, 4)
        Y = np.c_[X, np.ones(6)] @ H.T
        if np.min(np.abs(Y[:, 3])) < 0.05 * np.abs(Y).max():
            return  # the collineation sent a point too close to infinity for a Euclidean frame
        np.testing.assert_allclose(space_invariants(Y), space_invariants(X), rtol=1e-8, atol=1e-9)

    def test_collineation_maps_basis(self):
        A = space_collineation(PAPER_POINTS[:5])
        images = np.c_[PAPER_POINTS[:5], np.ones(5)] @ A.T
        expected = np.vstack([np.eye(4), np.ones(4)])
        for got, want in zip(images, expected):
            np.testing.assert_allclose(got / got[np.argmax(np.abs(got))], want, atol=1e-12)


class TestImageInvariants:
    def test_sum_zero_and_unit_norm(self, rng):
        i = image_invariants(rng.uniform(0, 512, (6, 2)))
        assert abs(i.sum()) < 1e-12
        assert abs(np.linalg.norm(i) - 1) < 1e-12

    @given(st.integers(0, 2**32 - 1))
    def test_invariant_under_collineation(self, seed):
        rng = np.random.default_rng(seed)
        x = rng.uniform(-1, 1, (6, 2))
        H = random_collineation(rng, 3)
        y = np.c_[x, np.ones(6)] @ H.T
        assume(np.min(np.abs(y[:, 2])) >= 0.05 * np.abs(y).max())   # no point near infinity
        np.testing.assert_allclose(image_invariants(y), image_invariants(x), atol=1e-8)

    def test_plane_collineation_maps_basis(self, rng):
        p = rng.uniform(0, 512, (4, 2))
        images = np.c_[p, np.ones(4)] @ plane_collineation(p).T
        expected = np.vstack([np.eye(3), np.ones(3)])
        for got, want in zip(images, expected):
            np.testing.assert_allclose(got / got[np.argmax(np.abs(got))], want, atol=1e-12)

    def test_equation_2_holds_for_any_camera(self, rng):
        # relation (3) holds for every camera: the residual is rounding only
        problem = random_problem(rng=rng, n_views=5)
        for view in problem.views:
            assert abs(relation_residual(space_invariants(problem.points),
                                         image_invariants(view))) < 1e-10


class TestRelationResidual:
    def test_detects_a_different_point_set(self, rng):
        problem = random_problem(rng=rng)
        other = rng.uniform(-1, 1, (6, 3))
        residual = relation_residual(space_invariants(other), image_invariants(problem.views[0]))
        assert abs(residual) > 1e-4

    def test_broadcasts(self, rng):
        problem = random_problem(rng=rng)
        image = np.array([image_invariants(v) for v in problem.views])
        out = relation_residual(np.tile(space_invariants(problem.points), (3, 1)), image)
        assert out.shape == (3,) and np.all(np.abs(out) < 1e-10)

    @pytest.mark.parametrize("space, image, match", [
        (np.ones(2), np.ones(6), "space_inv"),
        (np.ones(3), np.ones(5), "image_inv"),
        (np.array([np.nan, 1, 1]), np.ones(6), "NaN"),
        (np.ones(3), np.zeros(6), "zero vector"),
    ])
    def test_errors(self, space, image, match):
        with pytest.raises(ValueError, match=match):
            relation_residual(space, image)


class TestBadInput:
    @pytest.mark.parametrize("value, error, match", [
        (np.ones((5, 3)), ValueError, "exactly 6 points"),
        (np.ones((6, 5)), ValueError, r"shape \(n, 3\) or \(n, 4\)"),
        (np.full((6, 3), np.nan), ValueError, "NaN"),
        (np.full((6, 3), np.inf), ValueError, "NaN or infinity"),
        (np.array([["a"] * 3] * 6), TypeError, "real numbers"),
        (np.ones((6, 3), dtype=bool), TypeError, "real numbers"),
        (np.ones((6, 3)) * 1j, TypeError, "real numbers"),
        ([[1, 2, 3], [1, 2]], ValueError, "`X`"),
    ])
    def test_space_input(self, value, error, match):
        with pytest.raises(error, match=match):
            space_invariants(value)

    def test_four_coplanar_basis_points(self):
        X = PAPER_POINTS.copy()
        X[3] = (X[0] + X[1] + X[2]) / 3  # point 4 in the plane of 1, 2, 3
        with pytest.raises(DegenerateConfigurationError, match="points 1, 2, 3, 4 are coplanar"):
            space_invariants(X)

    def test_coincident_space_points(self):
        X = PAPER_POINTS.copy()
        X[5] = X[2]
        with pytest.raises(DegenerateConfigurationError, match="points 3 and 6 coincide"):
            space_invariants(X)

    def test_sixth_point_in_plane_123(self):
        X = PAPER_POINTS.copy()
        X[5] = 0.3 * X[0] + 0.3 * X[1] + 0.4 * X[2]
        with pytest.raises(DegenerateConfigurationError, match="T = 0"):
            space_invariants(X)

    def test_space_point_at_infinity(self):
        X = np.c_[PAPER_POINTS, np.ones(6)]
        X[1, 3] = 0
        with pytest.raises(DegenerateConfigurationError, match="point 2 lies at infinity"):
            space_invariants(X)

    def test_three_collinear_image_basis_points(self, rng):
        x = rng.uniform(0, 512, (6, 2))
        x[2] = 0.25 * x[0] + 0.75 * x[1]
        with pytest.raises(DegenerateConfigurationError, match="points 1, 2, 3 are collinear"):
            image_invariants(x)

    def test_coincident_image_points(self, rng):
        x = rng.uniform(0, 512, (6, 2))
        x[4] = x[1]
        with pytest.raises(DegenerateConfigurationError, match="points 2 and 5 coincide"):
            image_invariants(x)

    def test_image_point_at_infinity(self, rng):
        x = np.c_[rng.uniform(0, 512, (6, 2)), np.ones(6)]
        x[5, 2] = 0
        with pytest.raises(DegenerateConfigurationError, match="point 6 lies at infinity"):
            image_invariants(x)

    def test_image_shapes(self):
        with pytest.raises(ValueError, match=r"`x` must have shape"):
            image_invariants(np.ones((6, 4)))
        with pytest.raises(ValueError, match="exactly 6 points"):
            image_invariants(np.ones((7, 2)))
        with pytest.raises(ValueError, match="all-zero"):
            image_invariants(np.zeros((6, 3)))

    def test_plane_collineation_errors(self):
        with pytest.raises(ValueError, match="exactly 4 points"):
            plane_collineation(np.ones((3, 2)))
        with pytest.raises(DegenerateConfigurationError, match="collinear"):
            plane_collineation([[0, 0], [1, 0], [2, 0], [0, 1]])
