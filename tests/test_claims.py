"""The claims of Sec. VI-A judged from one Monte Carlo under a reading."""

import numpy as np

from sixpoint.study.simulated import claims
from sixpoint.study.simulated.experiments import exact_views
from sixpoint.study.simulated.protocol import Reading


def test_quiet_shared_noise_degrades_gracefully_and_finds_the_truth():
    """Scaled by 1/50 (fill 0.02 at the first guess's own scale is not a rig's; the views are
    taken as given and the noise is tiny against them), every claim that rests on accuracy
    holds: the verdicts can say yes."""
    views = 256 + 50.0 * (exact_views() - 256)
    table = claims.claim_verdicts(views, Reading(views="shared", levels="scaled"), draws=100)
    verdict = dict(zip(table["claim"], table["holds"]))
    assert verdict["graceful"] and verdict["true_found"] and verdict["first_order"]


def test_independent_noise_on_the_guess_loses_the_truth():
    """Under independent noise on the first guess the true solution is not always found: the
    verdicts can say no."""
    table = claims.claim_verdicts(exact_views(), Reading(), draws=100)
    verdict = dict(zip(table["claim"], table["holds"]))
    assert not verdict["true_found"] and not verdict["triplets_alike"]
    assert table["evidence"].str.len().min() > 20


def test_rounding_is_outside_the_first_order_model():
    table = claims.claim_verdicts(exact_views(), Reading(rounding="after"), draws=20)
    row = table.set_index("claim").loc["first_order"]
    assert not row["holds"] and "rounding is not in the model" in row["evidence"]
    assert np.isin(table["holds"], [True, False]).all()


def test_practical_criteria_tell_the_readings_apart():
    """Under independent noise on the first guess an experiment of the paper's size almost never
    finds the true solution every time; under one shared, scaled pattern it often does."""
    from sixpoint.study.simulated.protocol import Reading
    from sixpoint.study.simulated.rig import load_rigs
    rigs = load_rigs()
    plain = claims.practical_verdicts(rigs["guess_60cm"], Reading(), draws=200,
                                      rig_label="guess_60cm")
    shared = claims.practical_verdicts(rigs["scan_best"], Reading("gaussian", "width", "shared",
                                       "scaled", "none", "basis", 1.0), draws=200,
                                       rig_label="scan_best")
    assert not plain["true_found"][0] and plain["true_found"][1] < claims.SHOWN
    assert shared["true_found"][0] and shared["uniqueness"][0]
    assert claims.PAPER_PROBLEMS == 23


def test_a_claim_is_undetermined_where_the_members_disagree():
    import pandas as pd
    from sixpoint.study.simulated.protocol import FACTORS, Reading
    from sixpoint.study.simulated.rig import load_rigs
    members = pd.DataFrame([{"rig": "guess_60cm", **Reading().factors()},
                            {"rig": "scan_best", **dict(zip(FACTORS, ("gaussian", "width", "shared",
                             "scaled", "none", "basis", 1.0)))}])
    table = claims.set_verdicts(members, load_rigs(), draws=200).set_index("claim")
    assert table.loc["true_found", "shown by"] == "some"
    assert table.loc["true_found", "members it holds under"] == "1 of 2"
