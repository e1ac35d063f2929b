"""Robust estimation, the two-view route, self-calibration and the basis order."""

import numpy as np
import pytest

from sixpoint import DegenerateConfigurationError, solve_three_views, space_invariants
from sixpoint.basis_order import best_basis_order, candidate_orders
from sixpoint.reconstruction import reprojection_errors
from sixpoint.robust import bundle_adjust, ransac_three_views
from sixpoint.robust.ransac import required_iterations
from sixpoint.study.beyond.robust_studies import choose_by_fourth_view, choose_by_seventh_point
from sixpoint.self_calibration import reference_calibration, self_calibrate
from sixpoint.solve import closest_solution
from sixpoint.simulation import project, random_problem
from sixpoint.study.beyond.two_view_study import opencv_seven_point
from sixpoint.two_view import (invariants_from_fundamental, invariants_from_fundamental_batch,
                               seven_point_fundamental, seven_point_fundamental_batch)


def noisy_problem(seed, n_points=40, noise=0.3, outliers=0):
    problem = random_problem(rng=seed, n_points=n_points)
    rng = np.random.default_rng(seed)
    tracks = problem.views + rng.uniform(-noise, noise, problem.views.shape)
    tracks[:, :outliers] += rng.uniform(-50, 50, (3, outliers, 2))
    return problem, tracks


class TestRansac:
    def test_finds_the_outliers(self):
        _, tracks = noisy_problem(1, outliers=10)
        result = ransac_three_views(tracks, threshold=2.0, rng=0)
        assert not result.inliers[:10].any() and result.inliers[10:].mean() > 0.9

    def test_seeded(self):
        _, tracks = noisy_problem(2, outliers=5)
        a, b = (ransac_three_views(tracks, threshold=2.0, rng=3) for _ in range(2))
        assert np.array_equal(a.sample, b.sample) and a.iterations == b.iterations

    def test_adaptive_stopping(self):
        assert required_iterations(1.0, 0.99) == 1.0
        assert required_iterations(0.5, 0.99) == pytest.approx(np.log(0.01) / np.log(1 - 0.5 ** 6))
        _, tracks = noisy_problem(3)
        assert ransac_three_views(tracks, threshold=2.0, rng=0, max_iterations=500).iterations < 20

    def test_too_few_points(self):
        with pytest.raises(ValueError, match="at least 6 points"):
            ransac_three_views(np.ones((3, 5, 2)))


class TestBundleAdjust:
    def test_exact_data_stays_exact(self):
        problem = random_problem(rng=4, n_points=20)
        X = np.c_[problem.points, np.ones(20)]
        result = bundle_adjust(problem.cameras, X, problem.views)
        assert result.rms_before < 1e-9 and result.rms_after < 1e-9

    def test_converges_in_few_evaluations(self):
        """From RANSAC's cameras, Gauss-Newton's few steps: 10-29 evaluations on these twelve
        problems (a gauge held too long, or held by an entry that barely moves with camera 2's
        scale, crawls: 13-242)."""
        for seed in range(12):
            problem = random_problem(rng=seed, n_points=60)
            tracks = problem.views + np.random.default_rng(seed).normal(0, 0.5,
                                                                       problem.views.shape)
            found = ransac_three_views(tracks, threshold=2.0, rng=0)
            result = bundle_adjust(found.cameras, found.points, tracks)
            assert result.converged and result.evaluations <= 40, (seed, result.evaluations)

    def test_reduces_error_to_the_noise_level(self):
        problem, tracks = noisy_problem(5, n_points=60, noise=0.5)
        found = ransac_three_views(tracks, threshold=3.0, rng=0)
        result = bundle_adjust(found.cameras, found.points, tracks)
        assert result.rms_after < result.rms_before
        assert result.rms_after < 0.5 * np.sqrt(2 / 3)  # the noise's own 2-D RMS (uniform +-0.5)

    def test_reports_its_evaluations(self):
        _, tracks = noisy_problem(5, n_points=60, noise=0.5)
        found = ransac_three_views(tracks, threshold=3.0, rng=0)
        capped = bundle_adjust(found.cameras, found.points, tracks, max_nfev=3)
        assert 0 < capped.evaluations <= 4 and "maximum number" in capped.message
        assert bundle_adjust(found.cameras, found.points, tracks, max_nfev=10).evaluations > 4

    def test_converges_and_robust_losses_beat_outliers(self):
        problem, tracks = noisy_problem(6, n_points=40, noise=0.5, outliers=3)
        found = ransac_three_views(tracks, threshold=2.0, rng=0)
        plain = bundle_adjust(found.cameras, found.points, tracks)
        assert plain.message.startswith("converged") and plain.evaluations < 100
        cauchy = bundle_adjust(found.cameras, found.points, tracks, loss="cauchy", f_scale=1.0)
        errors = [np.median(reprojection_errors(r.cameras, r.points, tracks))
                  for r in (plain, cauchy)]
        assert errors[1] < errors[0]                  # the outliers pull the plain fit away

    def test_unknown_loss(self):
        _, tracks = noisy_problem(6)
        found = ransac_three_views(tracks, threshold=2.0, rng=0)
        with pytest.raises(ValueError, match="`loss`"):
            bundle_adjust(found.cameras, found.points, tracks, loss="l7")
        with pytest.raises(ValueError, match="`max_nfev`"):
            bundle_adjust(found.cameras, found.points, tracks, max_nfev=0)

    @staticmethod
    def robust_cost(cameras, points, tracks, loss):
        from sixpoint.robust.bundle import _LOSSES
        y = np.einsum("vij,nj->vni", cameras, points)
        return 0.5 * float(np.sum(_LOSSES[loss][0]((y[..., :2] / y[..., 2:] - tracks) ** 2)))

    @pytest.mark.parametrize("loss", ["linear", "huber", "soft_l1"])
    def test_reaches_scipy_minimum(self, loss):
        """The reference: SciPy's least_squares (trf, dense) on all camera and point entries,
        from the same start (one fixed gauge alone can stop short of it)."""
        from scipy.optimize import least_squares
        _, tracks = noisy_problem(6, outliers=3, noise=0.5)
        found = ransac_three_views(tracks, threshold=2.0, rng=0)
        V, n = tracks.shape[:2]

        def residuals(x):
            y = np.einsum("vij,nj->vni", x[:12 * V].reshape(V, 3, 4), x[12 * V:].reshape(n, 4))
            return (y[..., :2] / y[..., 2:] - tracks).ravel()
        start = np.concatenate([found.cameras.ravel(), found.points.ravel()])
        reference = least_squares(residuals, start, loss=loss, ftol=1e-15, xtol=1e-15,
                                  gtol=1e-15, max_nfev=2000)
        result = bundle_adjust(found.cameras, found.points, tracks, loss=loss)
        assert result.message.startswith("converged")
        assert self.robust_cost(result.cameras, result.points, tracks, loss) <= \
            reference.cost * (1 + 1e-9)

    def test_jacobian_against_central_differences(self, monkeypatch):
        import sixpoint.robust.bundle as bundle
        captured = {}

        def capture(linearise, x, *_):
            captured.update(linearise=linearise, x=x)
            return x, "captured", 0, 0.0, 1e-3
        monkeypatch.setattr(bundle, "_levenberg_marquardt", capture)
        _, tracks = noisy_problem(1, n_points=12)
        found = ransac_three_views(tracks, threshold=3.0, rng=0)
        bundle_adjust(found.cameras, found.points, tracks)
        linearise, x = captured["linearise"], captured["x"]
        _, camera_part, point_part = linearise(x)
        # the differences' error falls as h^2 (6e-5, 6e-7, 6e-9 of the largest entry for
        # h = 1e-6, 1e-7, 1e-8)
        n_cam, h = camera_part.shape[-1], 1e-8
        for k in range(len(x)):
            step = np.zeros_like(x)
            step[k] = h
            numeric = (linearise(x + step)[0] - linearise(x - step)[0]) / (2 * h)
            if k < n_cam:
                analytic = camera_part[..., k]
            else:
                point, coordinate = divmod(k - n_cam, 3)
                analytic = np.zeros_like(numeric)
                analytic[:, point] = point_part[:, point, :, coordinate]
            assert np.abs(numeric - analytic).max() <= 1e-6 * np.abs(numeric).max(), k


class TestDisambiguation:
    def test_noise_free_choice_is_right(self):
        for seed in range(20):
            problem = random_problem(rng=seed, n_points=7, n_views=4)
            solutions = solve_three_views(problem.views[:3, :6])
            if len(solutions) < 2:
                continue
            truth = space_invariants(problem.points[:6])
            right = int(np.argmin([np.linalg.norm(s.invariants - truth) for s in solutions]))
            assert choose_by_seventh_point(solutions, problem.views[:3, 6]) == right
            assert choose_by_fourth_view(solutions, problem.views[3, :6]) == right


class TestTwoView:
    def test_numpy_matches_opencv(self):
        # OpenCV's FM_7POINT leaves epipolar distances of 1e-5 to 3e-3 px on exact data (ours:
        # ~1e-13, test below), so the two agree to about 1e-4 in F
        for seed in range(20):
            problem = random_problem(rng=seed, n_points=7, n_views=2)
            ours = seven_point_fundamental(*problem.views)
            theirs = opencv_seven_point(*problem.views)
            assert len(ours) == len(theirs), seed
            for F in ours:
                assert min(np.linalg.norm(F - G) for G in theirs) < 1e-4, seed

    @staticmethod
    def epipolar_distance(F, problem):
        x1, x2 = (np.c_[v, np.ones(7)] for v in problem.views)
        lines = x1 @ F.T
        return np.max(np.abs(np.sum(x2 * lines, axis=1)) / np.linalg.norm(lines[:, :2], axis=1))

    def test_accuracy_against_opencv(self):
        for seed in range(10):
            problem = random_problem(rng=seed, n_points=7, n_views=2)
            assert max(self.epipolar_distance(F, problem)
                       for F in seven_point_fundamental(*problem.views)) < 1e-9
            assert max(self.epipolar_distance(F, problem)
                       for F in opencv_seven_point(*problem.views)) < 1e-2

    def test_epipolar_constraint(self):
        problem = random_problem(rng=1, n_points=7, n_views=2)
        for F in seven_point_fundamental(*problem.views):
            r = np.einsum("ni,ij,nj->n", np.c_[problem.views[1], np.ones(7)], F,
                          np.c_[problem.views[0], np.ones(7)])
            assert np.abs(r).max() < 1e-8

    def test_true_invariants_among_the_two_view_solutions(self):
        problem = random_problem(rng=2, n_points=7, n_views=2)
        truth = np.array(space_invariants(problem.points[:6]))
        found = [invariants_from_fundamental(F, *problem.views)
                 for F in seven_point_fundamental(*problem.views)]
        assert min(np.linalg.norm(f - truth) / np.linalg.norm(truth) for f in found) < 1e-7


class TestTwoViewBatch:
    """The batched two-view route against the scalar one, problem by problem."""

    @staticmethod
    def noisy_views(count, noise=0.5, seed=0):
        rng = np.random.default_rng(seed)
        views = np.stack([random_problem(rng=r, n_points=7, n_views=2).views
                          for r in range(count)])
        return views + rng.uniform(-noise, noise, views.shape)

    def test_the_same_matrices_and_invariants_as_the_scalar_route(self):
        views = self.noisy_views(200)
        F, real = seven_point_fundamental_batch(views[:, 0], views[:, 1])
        found = invariants_from_fundamental_batch(
            F.reshape(-1, 3, 3), *(np.repeat(views[:, v], 3, axis=0) for v in (0, 1)))
        found = found.reshape(-1, 3, 3)
        raised = 0
        for i, (x1, x2) in enumerate(views):
            matrices = seven_point_fundamental(x1, x2)
            assert real[i].sum() == len(matrices) and not real[i, len(matrices):].any(), i
            assert np.isnan(F[i, len(matrices):]).all() and np.isnan(found[i, len(matrices):]).all()
            for j, matrix in enumerate(matrices):
                np.testing.assert_allclose(F[i, j], matrix, atol=1e-11)
                try:
                    scalar = invariants_from_fundamental(matrix, x1, x2)
                except DegenerateConfigurationError:
                    raised += 1
                    assert np.isnan(found[i, j]).all(), (i, j)
                    continue
                # the triangulation of noisy matches is ill-conditioned: relative 1e-7
                np.testing.assert_allclose(found[i, j], scalar, rtol=1e-7, atol=1e-7)
        assert raised < 10

    def test_a_view_whose_points_coincide_has_no_matrix_and_the_rest_are_solved(self):
        views = self.noisy_views(3)
        views[1, 1] = [100.0, 50.0]
        with pytest.raises(DegenerateConfigurationError):
            seven_point_fundamental(*views[1])
        F, real = seven_point_fundamental_batch(views[:, 0], views[:, 1])
        assert real.sum(axis=1)[1] == 0 and real[[0, 2]].any(axis=1).all()
        found = invariants_from_fundamental_batch(F[:, 0], views[:, 0], views[:, 1])
        assert np.isnan(found[1]).all() and np.isfinite(found[[0, 2]]).all()

    def test_coplanar_basis_points_give_nan_where_the_scalar_route_raises(self):
        problem = random_problem(rng=4, n_points=7, n_views=2)
        points = problem.points.copy()
        points[3] = points[0] + 0.3 * (points[1] - points[0]) + 0.6 * (points[2] - points[0])
        views = project(problem.cameras, points)
        F, real = seven_point_fundamental_batch(views[None, 0], views[None, 1])
        raised = 0
        for matrix in F[0, real[0]]:
            try:
                invariants_from_fundamental(matrix, *views)
            except DegenerateConfigurationError as error:
                assert "coplanar" in str(error)
                raised += 1
                assert np.isnan(invariants_from_fundamental_batch(matrix[None],
                                                                  *views[:, None])).all()
        assert raised >= 1          # the true matrix reconstructs points 1-4 on a plane

    @pytest.mark.parametrize("x1, x2, message", [
        (np.zeros((2, 6, 2)), np.zeros((2, 6, 2)), r"`x1` must have shape \(N, 7, 2\)"),
        (np.zeros((2, 7, 2)), np.zeros((3, 7, 2)), "`x1` and `x2` must have the same shape"),
        (np.full((1, 7, 2), np.nan), np.zeros((1, 7, 2)), "x1"),
    ])
    def test_bad_matches_name_the_argument(self, x1, x2, message):
        with pytest.raises(ValueError, match=message):
            seven_point_fundamental_batch(x1, x2)

    def test_bad_shapes_of_the_invariants_name_the_argument(self):
        with pytest.raises(ValueError, match="`F` must have shape"):
            invariants_from_fundamental_batch(np.eye(3), np.zeros((1, 7, 2)), np.zeros((1, 7, 2)))
        with pytest.raises(ValueError, match=r"`x2` must have shape \(1, n, 2\) with n >= 6"):
            invariants_from_fundamental_batch(np.eye(3)[None], np.zeros((1, 7, 2)),
                                              np.zeros((1, 5, 2)))


class TestSelfCalibration:
    def test_exact_data_give_the_focal_length(self):
        for seed in range(10):
            problem = random_problem(rng=seed)
            truth = space_invariants(problem.points)
            best = closest_solution(solve_three_views(problem.views), truth)
            result = self_calibrate(best.cameras, (256, 256))
            assert abs(result.focal - 800) < 1e-6 * 800, seed
            metric = np.einsum("vij,jk->vik", best.cameras, result.rectification)
            K = reference_calibration(metric[0])
            np.testing.assert_allclose(K, result.K, rtol=1e-5, atol=1e-3)

    def test_reference_calibration(self):
        K = reference_calibration(random_problem(rng=0).cameras[1])
        np.testing.assert_allclose(K, [[800, 0, 256], [0, 800, 256], [0, 0, 1]], atol=1e-8)

    def test_critical_orbital_rig_raises(self):
        """The nine-view rig's cameras orbit one axis: two null vectors, no focal length."""
        from sixpoint.study.simulated import experiments
        views = experiments.exact_views()[[0, 4, 8]]
        rig = closest_solution(solve_three_views(views), experiments.ground_truth())
        with pytest.raises(DegenerateConfigurationError, match="2-dimensional null space"):
            self_calibrate(rig.cameras, (256, 256))

    def test_not_positive_raises(self):
        cameras = np.random.default_rng(1).normal(size=(3, 3, 4))   # not from any real camera
        with pytest.raises(DegenerateConfigurationError, match="not positive"):
            self_calibrate(cameras, (0, 0))

    def test_identical_cameras_are_critical(self):
        cameras = np.tile(np.eye(3, 4), (3, 1, 1))
        with pytest.raises(DegenerateConfigurationError, match="critical motion"):
            self_calibrate(cameras, (0, 0))


class TestBasisOrder:
    def test_candidates(self):
        orders = candidate_orders()
        assert orders.shape == (30, 6) and np.array_equal(orders[0], np.arange(6))
        assert all(sorted(o) == list(range(6)) for o in orders)

    def test_prediction_of_default_matches_error_model(self):
        from sixpoint.error_model import first_order_sd
        problem = random_problem(rng=7)
        _, predictions = best_basis_order(problem.views, problem.points)
        truth = np.array(space_invariants(problem.points))
        direct = np.linalg.norm(first_order_sd(problem.views, truth, 1.0)) / np.linalg.norm(truth)
        assert predictions[0] == pytest.approx(direct, rel=1e-4)


def test_metric_upgrade_recovers_shape():
    """Projective reconstruction -> metric with the self-calibrated H: the true points up to a
    similarity (all distance ratios equal)."""
    from sixpoint import reconstruct
    from sixpoint.self_calibration import metric_points
    problem = random_problem(rng=3, n_points=25)
    truth = space_invariants(problem.points[:6])
    best = closest_solution(solve_three_views(problem.views[:, :6]), truth)
    H = self_calibrate(best.cameras, (256, 256)).rectification
    metric = metric_points(reconstruct(best.cameras, problem.views), H)
    a, b = np.triu_indices(25, 1)
    ratio = (np.linalg.norm(metric[a] - metric[b], axis=1)
             / np.linalg.norm(problem.points[a] - problem.points[b], axis=1))
    assert np.ptp(ratio) < 1e-6 * ratio.mean()


class TestFitThreeViews:
    def test_recovers_the_inliers_plain_ransac_misses(self):
        """LO-RANSAC: on noisy tracks with outliers, the final inliers hold every point the true
        cameras explain, where the minimal model's consensus misses some."""
        from sixpoint.robust import fit_three_views
        from sixpoint.robust.ransac import score
        problem, tracks = noisy_problem(11, n_points=60, noise=0.8, outliers=6)
        _, truth = score(problem.cameras, tracks, 2.0)
        plain = ransac_three_views(tracks, threshold=2.0, rng=0)
        fit = fit_three_views(tracks, threshold=2.0, rng=0)
        assert (fit.inliers & truth).sum() >= 0.97 * truth.sum()
        assert (fit.inliers & truth).sum() >= (plain.inliers & truth).sum()
        assert fit.rms < 1.0 and fit.points.shape == (60, 4) and fit.iterations >= 100

    def test_validates_its_input(self):
        from sixpoint.robust import fit_three_views
        _, tracks = noisy_problem(1, n_points=12)
        with pytest.raises(ValueError, match="`threshold`"):
            fit_three_views(tracks, threshold=0)
        with pytest.raises(ValueError, match="at least 6 points"):
            fit_three_views(tracks[:, :5])
