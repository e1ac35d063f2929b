"""The two-view comparison under a noise reading: the seventh point's noise and the pairing."""

import numpy as np
import pytest

from sixpoint.study.simulated.noise_readings import NoiseReading
from sixpoint.study.simulated.protocol import Reading
from sixpoint.study.beyond.two_view_study import two_view_comparison_under


@pytest.mark.parametrize("points, perturbed", [((1, 2, 3, 4, 5, 6), [0, 1, 2, 3, 4, 5, 6]),
                                                ((6,), [5, 6]), ((1, 2, 3, 4, 5), [0, 1, 2, 3, 4])])
def test_seventh_point_perturbed_as_the_sixth(points, perturbed):
    unit = NoiseReading("r", "r", points=points).unit(np.random.default_rng(0), 5, 3, points=7)
    assert unit.shape == (5, 3, 7, 2)
    moved = np.flatnonzero(np.abs(unit).sum(axis=(0, 1, 3)) > 0)
    assert moved.tolist() == perturbed


def test_six_points_draw_as_before():
    """points=6 (the default) draws exactly what every other study has drawn."""
    reading = NoiseReading("r", "r", shared=0.5, points=(6,))
    a = reading.unit(np.random.default_rng(7), 4, 9)
    b = reading.unit(np.random.default_rng(7), 4, 9, points=6)
    np.testing.assert_array_equal(a, b)


def test_both_routes_see_the_same_six_points_whatever_the_seventh():
    reading = Reading(views="shared", levels="scaled")
    kwargs = dict(levels=(1.5,), draws=40, rng=2)
    as_sixth = two_view_comparison_under("in_view", reading, **kwargs)
    exact = two_view_comparison_under("in_view", reading, seventh="exact", **kwargs)
    assert (as_sixth["three_views_median_rel_error"].tolist()
            == exact["three_views_median_rel_error"].tolist())
    assert (as_sixth["two_views_numpy_median_rel_error"].tolist()
            != exact["two_views_numpy_median_rel_error"].tolist())
    with pytest.raises(ValueError, match="`seventh`"):
        two_view_comparison_under("in_view", reading, seventh="missing", **kwargs)


def test_table_states_each_comparisons_verdict():
    import pandas as pd

    from sixpoint.study.beyond.two_view_study import comparison_table
    base = {"three_views_median_rel_error": [0.01, 0.02], "two_views_numpy_median_rel_error":
            [0.01, 0.05], "two_views_opencv_median_rel_error": [0.01, 0.05],
            "three_views_within_10pct": [1.0, 1.0], "two_views_numpy_within_10pct": [1.0, 0.8]}
    only_high = pd.DataFrame({"noise": [0.5, 3.5], **base, "three_views_win_share": [0.45, 0.8],
                              "sign_test_p": [0.3, 1e-9]})
    never = only_high.assign(three_views_win_share=[0.45, 0.4], sign_test_p=[0.3, 0.02])
    table = comparison_table({"a": only_high, "b": never})
    assert table.xs("a")["verdict"].unique().tolist() == [
        "holds only if the noise is at least +-3.5 px"]
    assert table.xs("b")["verdict"].unique().tolist() == ["does not hold"]
    assert table.xs("a")["sign-test p"].tolist() == ["3.0e-01", "1.0e-09"]


def test_the_peer_adds_its_columns_and_changes_nothing_else():
    reading = Reading(views="mixed-50", levels="scaled")
    kwargs = dict(levels=(1.5,), draws=30, rng=4)
    alone = two_view_comparison_under("in_view", reading, **kwargs)
    beside = two_view_comparison_under("in_view", reading, peer=True, **kwargs)
    assert "two_views_opencv_median_rel_error" not in alone
    assert beside["numpy_opencv_median_difference"].iloc[0] < 1e-4       # the two solvers agree
    assert beside[alone.columns].equals(alone)


def test_members_that_disagree_leave_the_claim_undetermined():
    """Under a shared pattern on the sixth point three views win; with every point perturbed
    they do not (notebook 08): a set holding both is undetermined."""
    import pandas as pd

    from sixpoint.study.beyond.two_view_study import set_verdicts
    from sixpoint.study.simulated.protocol import Reading
    shared = {"rig": "scan_best",
              **Reading(views="shared", levels="scaled", points="sixth").factors()}
    every_point = {"rig": "scan_best",
                   **Reading(views="shared", levels="scaled", points="all").factors()}
    row = set_verdicts(pd.DataFrame([shared, every_point]), draws=100).iloc[0]
    assert row["members it holds under"] == "1 of 2" and row["shown by"] == "some"
