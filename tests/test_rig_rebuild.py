"""Every rig a verdict uses is rebuilt by code in the repository and compared with
data/rig/variants.json: the grid-picked rig by the grid scan itself, the others from the
committed fits they come from, and the fit's rig's first stage from its own start (reduced: one
start of the 48 the full fit refines)."""

import json
import math

import numpy as np
import pytest

from sixpoint.study.simulated import rig
from sixpoint.study.simulated.rig_standing import REBUILT_BY

VARIANTS = json.loads(rig.VARIANTS_FILE.read_text())


def test_every_rig_names_its_rebuild():
    assert set(REBUILT_BY) == set(rig.load_rigs())
    assert not {"mixed_joint", "centres_fit"} & set(VARIANTS)


def test_the_rig_moved_back_is_rebuilt():
    guess = rig.load_rig_parameters()
    assert VARIANTS["in_view"]["radius_cm"] == round(rig.object_in_view_radius(guess["focal_px"]), 1)


def test_the_grid_picked_rig_is_rebuilt_by_the_scan():
    from sixpoint.study.simulated.fit import grid
    best = grid.scan().iloc[0]
    entry = VARIANTS["scan_best"]
    for key in ("focal_px", "radius_cm", "elevation_deg", "first_azimuth_deg", "direction"):
        assert float(best[key]) == pytest.approx(entry[key]), key


def test_the_fitted_rig_is_its_committed_fit():
    from sixpoint.study.simulated.fit import forensic
    shared = forensic.load_fit().iloc[0]
    entry = {k: v for k, v in VARIANTS["forensic_fit"].items()
             if k not in ("description", "pattern_px", "independent_px")}
    assert entry == forensic.rig_overrides(shared)
    np.testing.assert_allclose(VARIANTS["forensic_fit"]["pattern_px"], shared["pattern"], atol=1e-6)


def test_the_fits_first_stage_is_rebuilt_from_its_start():
    """The committed fit's best first-stage row (before convergence) rebuilt from its own start:
    the same scrambled Sobol draw scored to first order, the start of the same rank refined with
    the committed settings. It lands on the same rig, within 0.2 cm and 0.2 degrees, at a cost
    within 1 % of the committed one."""
    from scipy.stats import qmc
    from sixpoint.study.simulated.fit import forensic as fo
    committed = json.loads(fo.FIT_FILE.read_text())
    settings = committed["settings"]
    rows = [r for r in committed["optima"] if r["bounds"] == "text"
            and r.get("start_cost") is not None and not math.isnan(r["start_cost"])]
    first = min(rows, key=lambda r: r["cost"])
    direction = first["direction"]
    ranked = sorted((r for r in rows if r["direction"] == direction), key=lambda r: r["start_cost"])
    rank = next(i for i, r in enumerate(ranked) if r is first)
    sampler = qmc.Sobol(len(fo.PARAMETERS), scramble=True, seed=settings["rng"] + (direction < 0))
    thetas = qmc.scale(sampler.random(settings["samples"]), fo._LOW, fo._HIGH)
    scored = [fo._linear_patterns(thetas[chunk], direction)
              for chunk in np.array_split(np.arange(settings["samples"]),
                                          max(1, settings["samples"] // 256))]
    patterns = np.concatenate([p for p, _ in scored])
    cost = np.concatenate([c for _, c in scored])
    m = np.argsort(cost)[rank]
    assert cost[m] == pytest.approx(first["start_cost"], rel=1e-6)
    x, refined = fo._refine(np.r_[thetas[m], patterns[m]], direction, (fo._LOW, fo._HIGH),
                            settings["max_nfev"])
    assert refined == pytest.approx(first["cost"], rel=0.01)
    np.testing.assert_allclose(x[:10], [first[p] for p in fo.PARAMETERS], atol=0.2)
