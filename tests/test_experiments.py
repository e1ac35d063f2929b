import numpy as np
import pytest

from sixpoint.study import paper_tables
from sixpoint.study.real import real_data
from sixpoint.study.simulated import experiments
from sixpoint.error_model import first_order_sd
from sixpoint.study.simulated.rig import RIG_CAMERAS, format_rig, nine_view_rig


class TestRig:
    def test_committed_matrices_are_generated(self):
        assert RIG_CAMERAS.read_text() == format_rig(nine_view_rig())

    def test_points_inside_images(self):
        views = experiments.exact_views()
        assert views.shape == (9, 6, 2)
        assert views.min() > 0 and views.max() < 512

    def test_intervals_shrink(self):
        spreads = [experiments.triplet_spread_deg(t) for t in ((1, 2, 3), (4, 5, 6), (7, 8, 9))]
        assert spreads[0] > spreads[1] > spreads[2]


class TestTables:
    def test_noise_free_tables_recover_truth(self):
        table = experiments.noise_table((1, 2, 3), draw=np.zeros((9, 6, 2)))
        np.testing.assert_allclose(table[["d1", "d2", "d3"]].to_numpy(), 0, atol=1e-9)

    def test_paper_protocol_is_one_draw(self):
        # Table I rows {1,2,3} and {4,5,6} equal the +-1.5 rows of Tables III and IV
        one = experiments.table_one()
        for label, triplet in (("1,2,3", (1, 2, 3)), ("4,5,6", (4, 5, 6))):
            row = experiments.noise_table(triplet).set_index("noise").loc[1.5]
            np.testing.assert_allclose(one.loc[label, ["alpha", "beta", "gamma"]].astype(float),
                                       row[["alpha", "beta", "gamma"]].astype(float))

    def test_table_one_layout(self):
        table = experiments.table_one()
        assert list(table.index[-4:]) == ["mean", "sigma", "sigma/mean", "ground truth"]
        assert list(table.columns[:6]) == ["alpha", "d1", "beta", "d2", "gamma", "d3"]
        np.testing.assert_allclose(table.loc["1,2,3", "d1"],
                                   table.loc["1,2,3", "alpha"] - table.loc["mean", "alpha"])

    def test_table_two_marks_one_closest_per_triplet(self):
        table = experiments.table_two()
        assert (table.groupby("triplet")["closest"].sum() == 1).all()

    def test_monte_carlo_is_seeded(self):
        a = experiments.monte_carlo_table((4, 5, 6), levels=(1.0,), draws=20, rng=5)
        b = experiments.monte_carlo_table((4, 5, 6), levels=(1.0,), draws=20, rng=5)
        assert a.equals(b)
        other = experiments.monte_carlo_table((4, 5, 6), levels=(1.0,), draws=20, rng=6)
        assert not a.equals(other)                  # the seed, not the clock, sets the draws


class TestPaperTables:
    @pytest.mark.parametrize("number, rows", [(1, 11), (2, 8), (3, 6), (4, 6), (5, 6), (6, 17), (7, 7)])
    def test_transcriptions_load(self, number, rows):
        assert len(paper_tables.load_paper_table(number)) == rows

    def test_finds_the_two_sign_errata(self):
        flipped = []
        for n in (1, 3, 4, 5):
            check = paper_tables.printed_difference_check(n)
            flipped += [(n, r) for r in check.loc[check.sign_flipped, "row"]]
        assert flipped == [(1, "1,4,8"), (5, 5.5)]

    def test_table_six_statistics_leave_out_the_last_two_rows(self):
        """Erratum: Table VI's printed mean and sigma are those of its first 11 rows; the two
        rows at camera distance 2 are left out, which the text does not say."""
        check = paper_tables.table_six_statistics_check()
        np.testing.assert_allclose(check.loc["mean of the first 11 rows"],
                                   check.loc["printed mean"], atol=5e-7)
        assert not np.allclose(check.loc["mean of all 13 rows"], check.loc["printed mean"],
                               rtol=0.01)
        np.testing.assert_allclose(check.loc["sd of the first 11 rows"],
                                   check.loc["printed sigma"], rtol=0.05)
        assert check.loc["sd of all 13 rows", "alpha"] > 2 * check.loc["printed sigma", "alpha"]

    def test_tables_3_to_5_measure_from_truth(self):
        for n in (3, 4):
            assert set(paper_tables.printed_difference_check(n)["matches"]) == {"truth"}

    def test_scaling_fit(self):
        k = np.array([0.5, 1.5, 2.5, 3.5])
        assert paper_tables.scaling_fit(k, 0.01 * k - 0.001 * k ** 2)["r2_quadratic"] > 0.999999
        noisy = paper_tables.scaling_fit(k, np.array([0.01, -0.02, 0.005, -0.01]))
        assert noisy["sign_changes"] == 3 and noisy["r2_quadratic"] < 0.9


def test_first_order_model_matches_monte_carlo():
    truth = experiments.ground_truth()
    views = experiments.exact_views()[:3]
    predicted = first_order_sd(views, truth, 0.05)
    inv, _ = experiments.monte_carlo(views, truth, 0.05, 200, rng=0)
    measured = np.std(inv, axis=0, ddof=1)
    np.testing.assert_allclose(measured, predicted, rtol=0.3)


def test_six_points_file_is_the_papers():
    from conftest import PAPER_POINTS
    np.testing.assert_array_equal(experiments.paper_points(), PAPER_POINTS)


def test_batched_jacobian_agrees_with_scalar_central_differences():
    """The error model's Jacobian (72 perturbed problems in one batch call) against the same
    central differences taken by 72 scalar solves, to 1e-6 relative."""
    from sixpoint import closest_solution, solve_three_views
    from sixpoint.error_model import invariant_jacobian
    views = experiments.exact_views()[:3]
    truth = experiments.ground_truth()
    step = 1e-5
    scalar = np.empty((3, views.size))
    for k in range(views.size):
        delta = np.zeros(views.size)
        delta[k] = step
        delta = delta.reshape(views.shape)
        plus = closest_solution(solve_three_views(views + delta), truth).invariants
        minus = closest_solution(solve_three_views(views - delta), truth).invariants
        scalar[:, k] = (plus - minus) / (2 * step)
    batched = invariant_jacobian(views, truth, step=step)
    np.testing.assert_allclose(batched, scalar, rtol=1e-6, atol=1e-6 * np.abs(scalar).max())


def test_angle_error_stays_finite_near_the_plane_at_infinity():
    """Near T = 0 the invariants blow up and so does their relative error; the angle between
    the homogeneous points does not: +-100 are the same point nearly at infinity."""
    from sixpoint.study.real.real_data import angle_error
    known, computed = np.array([100.0, 0.0, 0.0]), np.array([-100.0, 0.0, 0.0])
    assert np.linalg.norm(computed - known) / np.linalg.norm(known) == 2.0
    assert angle_error(known, computed) < 1.2
    assert angle_error([0.5, 1.0, 2.0], [0.5, 1.0, 2.0]) == 0.0


def test_the_papers_table_seven_errors():
    errors = real_data.table_seven_errors()
    assert len(errors) == 7 and errors["rel_error"].max() < 0.1
    assert errors["angle_deg"].median() < 1.0
