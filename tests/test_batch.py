import numpy as np
import pytest

from sixpoint import solve_three_views, solve_three_views_batch
from sixpoint.routes import ROUTES
from sixpoint.simulation import random_problem


def batch_of(seeds, noise=0.0):
    rng = np.random.default_rng(0)
    views = np.stack([random_problem(rng=s).views for s in seeds])
    return views + rng.uniform(-noise, noise, views.shape)


@pytest.mark.parametrize("method", sorted(ROUTES))
class TestSolveThreeViewsBatch:
    def test_shapes(self, method):
        result = solve_three_views_batch(batch_of(range(5)), method=method, return_cameras=True)
        assert result.invariants.shape == (5, 3, 3)
        assert result.counts.shape == result.degenerate.shape == (5,)
        assert result.cameras.shape == (5, 3, 3, 3, 4)

    @pytest.mark.parametrize("noise", [0.0, 1.0])
    def test_same_as_scalar(self, method, noise):
        views = batch_of(range(100), noise)
        result = solve_three_views_batch(views, method=method, return_cameras=True)
        for n, v in enumerate(views):
            scalar = solve_three_views(v, method=method)
            assert result.counts[n] == len(scalar)
            for k, s in enumerate(scalar):
                np.testing.assert_allclose(result.invariants[n, k], s.invariants, rtol=1e-9,
                                           atol=1e-12)
                c, d = result.cameras[n, k], s.cameras
                assert min(np.abs(c - d).max(), np.abs(c + d).max()) < 1e-9
            assert np.all(np.isnan(result.invariants[n, len(scalar):]))

    def test_sorted_by_alpha_then_padding(self, method):
        result = solve_three_views_batch(batch_of(range(200), 1.0), method=method)
        for row, count in zip(result.invariants, result.counts):
            assert np.all(np.diff(row[:count, 0]) >= 0)
            assert np.all(np.isfinite(row[:count])) and np.all(np.isnan(row[count:]))

    def test_homogeneous_input_like_pixels(self, method):
        """Scaled homogeneous points take the kernel's general path (w != 1): same results."""
        views = batch_of(range(30), 0.5)
        weights = np.random.default_rng(1).uniform(0.2, 5.0, views.shape[:-1] + (1,))
        homogeneous = np.concatenate([views, np.ones(weights.shape)], axis=-1) * weights
        pixels = solve_three_views_batch(views, method=method, return_cameras=True)
        scaled = solve_three_views_batch(homogeneous, method=method, return_cameras=True)
        np.testing.assert_array_equal(pixels.counts, scaled.counts)
        np.testing.assert_allclose(scaled.invariants, pixels.invariants, rtol=1e-9, atol=1e-12,
                                   equal_nan=True)
        np.testing.assert_allclose(scaled.cameras, pixels.cameras, atol=1e-9, equal_nan=True)

    def test_degenerate_flagged_not_raised(self, method):
        views = batch_of(range(6))
        views[1, 0, 1] = views[1, 0, 0]                       # coincident points
        views[2, 1, 2] = 0.5 * (views[2, 1, 0] + views[2, 1, 1])   # collinear basis
        views[3, 2, 4] = np.nan                               # NaN
        views[4, 1] = views[4, 0]                             # two identical views
        before = views.copy()
        result = solve_three_views_batch(views, method=method)
        np.testing.assert_array_equal(views, before)          # the input is not modified
        assert result.degenerate.tolist() == [False, True, True, True, True, False]
        assert result.counts[[1, 2, 3, 4]].tolist() == [0, 0, 0, 0]
        assert np.all(np.isnan(result.invariants[[1, 2, 3, 4]]))
        assert result.counts[0] >= 1 and result.counts[5] >= 1


def test_zero_homogeneous_point_flagged_and_input_kept():
    views = batch_of(range(3))
    views = np.concatenate([views, np.ones(views.shape[:-1] + (1,))], axis=-1)
    views[1, 2, 5] = 0.0                                      # (0, 0, 0): no point at all
    before = views.copy()
    result = solve_three_views_batch(views)
    assert result.degenerate.tolist() == [False, True, False]
    np.testing.assert_array_equal(views, before)


def test_empty_batch():
    result = solve_three_views_batch(np.empty((0, 3, 6, 2)))
    assert result.invariants.shape == (0, 3, 3) and result.counts.shape == (0,)


@pytest.mark.parametrize("views, error, match", [
    (np.ones((2, 3, 6)), ValueError, r"shape \(N, 3, 6, 2\)"),
    (np.ones((2, 2, 6, 2)), ValueError, r"shape \(N, 3, 6, 2\)"),
    (np.full((2, 3, 6, 2), "a"), TypeError, "real numbers"),
])
def test_bad_input(views, error, match):
    with pytest.raises(error, match=match):
        solve_three_views_batch(views)


def test_unknown_method():
    with pytest.raises(ValueError, match="`method`"):
        solve_three_views_batch(batch_of([0]), method="maple")


def test_chunks_do_not_change_results(monkeypatch):
    import sixpoint.batch as batch
    views = batch_of(range(20), 0.5)
    whole = solve_three_views_batch(views)
    monkeypatch.setattr(batch, "CHUNK", 7)
    chunked = solve_three_views_batch(views)
    np.testing.assert_array_equal(whole.counts, chunked.counts)
    np.testing.assert_allclose(whole.invariants, chunked.invariants, equal_nan=True)


@pytest.mark.parametrize("workers", [2, -1])
def test_workers_give_identical_results(monkeypatch, workers):
    import sixpoint.batch as batch
    monkeypatch.setattr(batch, "CHUNK", 16)                  # several chunks for the threads
    views = batch_of(range(100), 0.5)
    one = solve_three_views_batch(views, return_cameras=True)
    many = solve_three_views_batch(views, return_cameras=True, workers=workers)
    for field in ("invariants", "counts", "degenerate", "residuals", "points", "cameras"):
        np.testing.assert_array_equal(getattr(one, field), getattr(many, field))


@pytest.mark.parametrize("workers", [0, -2, 1.5, True, "2"])
def test_bad_workers(workers):
    with pytest.raises(ValueError, match="`workers`"):
        solve_three_views_batch(batch_of([0]), workers=workers)
