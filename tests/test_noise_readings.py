import json

import numpy as np
import pytest

from sixpoint.study.simulated import rig
from sixpoint.study.simulated.fit import grid, variants
from sixpoint.study.simulated.noise_readings import READINGS, noise_covariance


def unit(name, draws=2000, seed=0):
    return READINGS[name].unit(np.random.default_rng(seed), draws)


def test_each_reading_draws_what_it_says():
    shared = unit("shared_scaled", 50)
    assert np.all(shared == shared[:, :1])                       # the same pattern in every view
    independent = unit("independent_scaled", 50)
    assert not np.allclose(independent[:, 0], independent[:, 1])
    assert np.abs(unit("half_width_scaled")).max() <= 0.5
    assert np.all(np.abs(unit("signs_scaled", 50)) == 1)
    sixth = unit("sixth_point_scaled", 50)
    assert np.all(sixth[:, :, :5] == 0) and np.all(sixth[:, :, 5] != 0)
    basis = unit("basis_points_scaled", 50)
    assert np.all(basis[:, :, 5] == 0) and np.all(basis[:, :, :5] != 0)
    mixture = unit("mixture_50_scaled")
    assert np.abs(mixture).max() <= 1


def test_rounding_readings_give_whole_pixels():
    exact = np.random.default_rng(1).uniform(0, 512, (9, 6, 2))
    after = READINGS["round_after_scaled"]
    noisy = after.perturb(exact, after.unit(np.random.default_rng(0), 3), 1.5)
    assert np.all(noisy == np.round(noisy))
    before = READINGS["round_before_scaled"]
    u = before.unit(np.random.default_rng(0), 3)
    np.testing.assert_allclose(before.perturb(exact, u, 1.5) - np.round(exact), 1.5 * u)


@pytest.mark.parametrize("name", sorted(READINGS))
def test_covariance_is_that_of_the_draws(name):
    samples = unit(name, 20000)[:, :3].reshape(20000, -1)
    empirical = np.cov(samples, rowvar=False)
    np.testing.assert_allclose(empirical, noise_covariance(name), atol=0.03)


def test_committed_rig_variants_are_in_step_with_the_scan(tmp_path):
    path = tmp_path / "variants.json"
    variants.write_variants(path)
    assert json.loads(path.read_text()) == json.loads(rig.VARIANTS_FILE.read_text())


def test_fingerprints_do_not_see_the_focal_length():
    """Noise-free invariants are projective: the image scale changes nothing."""
    a = grid.fingerprints(rig.rig_views(focal_px=1100.0)[None])
    b = grid.fingerprints(rig.rig_views(focal_px=1600.0)[None])
    assert a.loc[0, "unique_mismatches"] == b.loc[0, "unique_mismatches"]
    assert a.loc[0, "spurious_error"] == pytest.approx(b.loc[0, "spurious_error"], rel=1e-6)


def test_object_in_view_constraint():
    radius = rig.object_in_view_radius(1100.0)
    views = rig.rig_views(radius_cm=radius)
    # a 50 cm object at that distance spans the 512 px image: 1100 * 50 / radius
    assert 1100.0 * 50 / radius == pytest.approx(512)
    assert np.all((views > 0) & (views < 512))
