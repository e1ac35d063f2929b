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
