"""Table VI like for like: the six points carry the printed ground truth, the sequence fits the
printed camera distances, and the bands and claims are computed from it."""

import numpy as np

from sixpoint import space_invariants
from sixpoint.study.real import table_six
from sixpoint.study.simulated.protocol import Reading


def test_six_points_have_the_printed_ground_truth():
    points = table_six.six_points()
    np.testing.assert_allclose(space_invariants(points), table_six.PAPER_TRUTH, rtol=1e-12)
    corners = table_six.cube_corners()
    basis = list(table_six.choose_basis())
    np.testing.assert_array_equal(points[:5], corners[basis])
    assert np.ptp(corners, axis=0).max() == 30.0                  # "spans about 30 cm"
    others = np.delete(corners, basis, axis=0)
    assert np.min(np.linalg.norm(others - points[5], axis=1)) < 0.5   # near a corner (cm)


def test_sequence_fits_the_printed_distances():
    steps = np.diff(table_six.azimuths())
    assert np.all((steps >= 0.5 - 1e-9) & (steps <= 2 + 1e-9))
    residuals = table_six.distance_residuals()
    assert np.abs(residuals["fitted"] - residuals["printed"]).max() < 0.6
    views = table_six.views("quarter of the width")
    assert np.all((views > 0) & (views < 512))
    wide = table_six.views("quarter of the area")
    assert np.ptp(wide[0], axis=0).max() > 1.9 * np.ptp(views[0], axis=0).max()


def test_noise_free_rows_are_the_truth():
    """Noise-free, every row gives the ground truth: to 1e-5, since the views are rounded to
    1e-9 px and the shortest arcs amplify that by about 1e4 (a conditioning the test shows)."""
    sample = table_six.simulate(Reading(), level=0.0, draws=2)
    np.testing.assert_allclose(sample["closest"], np.broadcast_to(
        table_six.PAPER_TRUTH, sample["closest"].shape), rtol=1e-5)


def test_bands_and_claims():
    bands = table_six.table_bands(Reading(views="shared"), draws=100)
    assert len(bands) == 39 and bands["inside"].dtype == bool
    verdict = table_six.band_verdicts({"shared": bands}).iloc[0]
    assert verdict["entries inside the 95 % band"].endswith("of 39")
    claims = table_six.claim_verdicts(Reading(views="shared"), draws=100)
    printed = dict(zip(claims["claim"], claims["printed"]))
    # on the printed table itself: errors fall with distance, distance 2 is worst, gamma worst
    assert printed["globally the results degrade by decreasing the distance between camera "
                   "positions"]
    assert printed["gamma has the larger relative error"]
