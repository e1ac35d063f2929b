"""The rig's camera centres fitted to Table II and the uniqueness facts: the residuals, the
committed fit in step with the code, its profiles, and the labelled rig made from it."""

import numpy as np
import pytest

from sixpoint.study import paper_tables
from sixpoint.study.simulated import rig as rig_registry
from sixpoint.study.simulated.fit import rig_centres as rc

THETA = np.array([3.0, 9.0, 7.0, 100.0, 20.0, -40.0, 10.0, 10.0, 9.5])


def test_noise_free_residuals_see_only_the_centres():
    """The look-at views the fit uses and the labelled rig's pixel views, at two focal
    lengths, give the same residuals: only the centres enter."""
    overrides = rc.rig_overrides({**dict(zip(rc.PARAMETERS, THETA)), "direction": 1})
    a = rc.residuals(rig_registry.rig_views(**overrides)[None])
    b = rc.residuals(rc._look_at_views(THETA[None], 1))
    c = rc.residuals(rig_registry.rig_views(**{**overrides, "focal_px": 300.0})[None])
    np.testing.assert_allclose(a, b, atol=1e-8)
    np.testing.assert_allclose(a, c, atol=1e-8)


def test_steps_are_sorted_and_shrink():
    steps = rc._steps(np.array([3.0, 9.0, 7.0, 100.0, 20.0, -40.0, 8.0, 12.0, 10.0]))
    assert steps.tolist() == [12.0, 12.0, 11.0, 10.0, 10.0, 9.0, 8.0, 8.0]


def test_in_image_overflow():
    assert rc.in_image_overflow(THETA[None]).max() == 0.0
    close = THETA.copy()
    close[:3] = [40.0, 40.0, 40.0]                  # the arc's centre far from the six points
    close[3] = 50.0
    assert rc.in_image_overflow(close[None]).max() > 0.0


def test_uniqueness_hinge_counts_mismatches():
    """The first guess of the rig has three real roots in every triplet: the three triplets
    the paper prints as unique give positive hinges, the others none."""
    views = rig_registry.rig_views()
    spurious, margin = rc._fingerprints(views[None])
    unique = np.array([paper_tables.UNIQUE[t] for t in rc._TRIPLETS])
    assert np.all(margin[0] < 0)
    hinge = rc.residuals(views[None])[0, 12:]
    assert np.all(hinge[unique] > 0) and np.all(hinge[~unique] == 0)


def test_each_uniqueness_fact_weighs_as_the_marks_it_governs():
    """A fact's squared residual counts once per printed mark it governs: the hinge of
    {1,2,3} (Table I's row and Table III's six) weighs seven times that of a Table I row."""
    views = rig_registry.rig_views()
    _, margin = rc._fingerprints(views[None])
    unique = np.array([paper_tables.UNIQUE[t] for t in rc._TRIPLETS])
    raw = np.where(unique, np.maximum(0.0, rc.MARGIN - margin[0]),
                   np.maximum(0.0, margin[0] + rc.MARGIN))
    governed = np.array([paper_tables.governed_entries()[t] for t in rc._TRIPLETS])
    hinge = rc.residuals(views[None])[0, 12:]
    np.testing.assert_allclose(hinge ** 2, rc.UNIQUENESS_WEIGHT ** 2 * governed * raw ** 2)
    assert sum(governed) == 25 and governed[rc._TRIPLETS.index((7, 8, 9))] == 6


def test_committed_fit_is_in_step():
    """The stored best's cost is what the code computes, it is a local optimum (a further
    refinement lowers it by less than 0.1 %), and it lies within the text's bounds."""
    optima = rc.load_fit()
    assert optima["cost"].is_monotonic_increasing
    best = optima.iloc[0]
    theta, direction = rc._theta(best), int(best["direction"])
    lower, upper = rc.BOUNDS
    assert np.all(theta >= lower - 1e-6) and np.all(theta <= upper + 1e-6)
    cost = float(np.sum(rc._batch_residuals(theta[None], direction) ** 2))
    assert cost == pytest.approx(best["cost"], rel=1e-4)
    _, refined = rc._solve(theta, direction, max_nfev=30)
    assert refined >= best["cost"] * (1 - 1e-3)
    assert rc._mismatches(theta, direction) == best["unique_mismatches"]


def test_committed_profiles_have_their_minimum_at_the_optimum():
    profiles, best = rc.load_profiles(), rc.load_fit().iloc[0]
    assert sorted(profiles["parameter"].unique()) == sorted(rc.PARAMETERS)
    assert profiles["cost"].min() >= best["cost"] * (1 - 1e-3)
    for name, profile in profiles.groupby("parameter"):
        at = profile.loc[(profile["value"] - best[name]).abs().idxmin()]
        assert at["cost"] == pytest.approx(best["cost"], rel=1e-3), name


def test_labelled_rig_is_the_fit():
    """The ``centres_fit`` rig of data/rig/variants.json has the fitted centres."""
    best = rc.load_fit().iloc[0]
    theta, direction = rc._theta(best), int(best["direction"])
    views = rig_registry.load_rigs()["centres_fit"]
    np.testing.assert_allclose(rc.residuals(views[None]),
                               rc.residuals(rc._look_at_views(theta[None], direction)), atol=1e-3)


def test_describe_agrees_with_the_count():
    best = rc.load_fit().iloc[0]
    table = rc.describe(best)
    facts = table[table["printed fact"].str.startswith("uniqueness")]
    assert (~facts["agrees"]).sum() == best["unique_mismatches"]


def test_widening_the_bounds_never_raises_the_best_cost():
    text, relaxed = rc.load_fit(), rc.load_fit(bounds="relaxed")
    assert relaxed["cost"].iloc[0] <= text["cost"].iloc[0] * (1 + 1e-9)
    assert np.all(rc.RELAXED_BOUNDS[0] <= rc.BOUNDS[0])
    assert np.all(rc.BOUNDS[1] <= rc.RELAXED_BOUNDS[1])


@pytest.mark.parametrize("bounds", ["text", "relaxed"])
def test_the_committed_optima_are_optima_of_the_current_code(bounds):
    """Least squares from each committed optimum, under the code as it is now, lowers its cost
    by less than the forensic fit's convergence margin (0.1 %)."""
    from sixpoint.study.simulated.fit import forensic
    best = rc.load_fit(bounds=bounds).iloc[0]
    box = rc.BOUNDS if bounds == "text" else rc.RELAXED_BOUNDS
    _, cost = rc._solve(rc._theta(best), int(best["direction"]), max_nfev=40, bounds=box)
    assert cost >= best["cost"] * (1 - forensic.CONVERGED_MARGIN)


def test_the_angles_seen_from_the_object_follow_the_elevation():
    """A step s at elevation e subtends arccos(sin^2 e + cos^2 e cos s) at the object: the
    committed rig's 13 degree azimuth steps at 78.9 degrees are 2.5 degrees apart, far from the
    text's 10; on a horizontal circle the step is the angle itself."""
    from sixpoint.study.simulated.fit import rig_centres as rc
    best = rc.load_fit().iloc[0]
    e, s = np.radians(best["elevation_deg"]), np.radians(rc.interval_steps(
        np.array([best["step_a_deg"], best["step_b_deg"], best["step_c_deg"]])))
    expected = np.degrees(np.arccos(np.sin(e) ** 2 + np.cos(e) ** 2 * np.cos(s)))
    np.testing.assert_allclose(rc.seen_from_the_object(best), expected, atol=1e-9)
    assert np.all(rc.seen_from_the_object(best) < 3.0)
    flat = best.copy()
    flat["elevation_deg"] = 0.0
    np.testing.assert_allclose(rc.seen_from_the_object(flat), np.degrees(s), atol=1e-9)
