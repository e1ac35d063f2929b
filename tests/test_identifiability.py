"""What the printed numbers identify at the shared fit's optimum (notebook 11's appendix)."""

import numpy as np
import pandas as pd

from sixpoint.study.report import FIGURES_DIR
from sixpoint.study.simulated.fit import forensic, identifiability as idf


def test_the_committed_table_is_in_step_with_the_code():
    committed = pd.read_csv(FIGURES_DIR / "fit_identifiability.csv")
    computed = idf.identifiability_table(forensic.load_fit().iloc[0])
    assert (committed.groupby("spectrum")["above level"].sum().to_dict()
            == computed.groupby("spectrum")["above level"].sum().to_dict())
    np.testing.assert_allclose(committed["singular value"], computed["singular value"],
                               rtol=0.06)


def test_a_common_translation_of_the_pattern_is_a_null_direction():
    best = forensic.load_fit().iloc[0]
    jacobian = idf.fitted_jacobian(best)
    translation = np.r_[np.zeros(10), np.tile([1.0, 0.0], 6)] / idf.parameter_scale()
    one_point = np.eye(22)[10] / idf.parameter_scale()
    scale = np.linalg.norm(jacobian, 2)
    assert np.linalg.norm(jacobian @ translation) < 1e-7 * scale
    assert np.linalg.norm(jacobian @ one_point) > 1e-3 * scale      # the check can fail
    _, directions = idf.jacobian_spectrum(best)
    null = directions[np.sum(idf.jacobian_spectrum(best)[0] > idf.RANK_TOLERANCE):]
    # the translation lies in the span of the null directions found
    unit = translation / np.linalg.norm(translation)
    assert np.linalg.norm(null.T @ (null @ unit)) > 0.99


def test_a_smooth_series_has_rank_two_and_fresh_draws_do_not():
    """A series d(k) = k a + k^2 b has two singular values; fresh draws per level fill all
    three."""
    k = np.array([0.5, 1.5, 2.5, 3.5, 4.5, 5.5])[:, None]
    smooth = k * np.array([0.01, -0.02, 0.003]) + k ** 2 * np.array([1e-4, 2e-4, -3e-4])
    fresh = np.random.default_rng(0).normal(0, 0.02, (6, 3))
    for series, rank in ((smooth, 2), (fresh, 3)):
        assert int(np.sum(np.linalg.svd(series, compute_uv=False) > 4.5e-4)) == rank
