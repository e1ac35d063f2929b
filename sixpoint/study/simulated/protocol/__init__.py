"""The noise protocol and image scale of Sec. VI-A searched with every factor crossed, and the
printed Tables I-V tested two-sided against each reading.

The text fixes only "uniform noise of +-k" on "all images points" of 512-pixel images of a
rig calibrated on "a known object of about 50 cm".  Every choice it leaves open is a factor
(:data:`FACTORS`), and the search crosses them all: the distribution, whether +-k is the
half-width or the width, the coupling across the nine views (independent, a mixture, one
shared pattern), the coupling across levels (one draw scaled by k, or fresh draws), rounding to
whole pixels, the points perturbed, and the image scale (the share of the image's width that a
50 cm object takes, which the invariants do not see but pixel noise does), on every labelled
rig.

Each reading is tested by Monte Carlo against fingerprints of the printed tables
(:data:`FINGERPRINTS`), every test two-sided (a reading too quiet is as incompatible as one too
noisy), with p = (r + 1) / (n + 1); the floor on n realisations is 2 / (n + 1) for a
statistic's two tails and 1 / (n + 1) for a pattern's likelihood and a combined p
(:data:`P_FLOORS`).  The fingerprints fall in two sets: the reading is chosen on the
*selection* set (Tables I, III and IV) and checked on the *validation* set (Tables II and V
and the asterisks), which played no part in the choice; each set's fingerprints are combined by
their smallest p, calibrated by the same Monte Carlo (:func:`combined_p`).  Every reading tried
stays in the table, and the number tried stands beside the best.

The modules: :mod:`.readings` (the factors, a reading, the experiment simulated),
:mod:`.fingerprints`, :mod:`.pvalues` (the tests), :mod:`.search` (the crossed search, the
choice, its validation; ``python -m sixpoint.study.simulated.protocol`` runs it) and
:mod:`.verdict`, and :mod:`.confidence` (the set of readings not rejected).
"""

from .readings import (Reading, PLAIN, crossed_readings, scaled_views, views_at, simulate,
                       simulate_many, FACTORS)
from .fingerprints import (paper_fingerprints, FINGERPRINTS, SELECTION, VALIDATION)
from .pvalues import (two_sided_p, combined_p, judge_reading, P_FLOORS, p_floor)
from .search import (SEARCH_DRAWS, SEARCH_SEED, search, summary_by_rig, passing_levels,
                     best_readings, validate, judged_readings, independent_counterpart, choose,
                     load_search, format_search, FAMILIES, SEARCH_FILE)
from .verdict import (entry_bands, entry_verdicts, search_verdict)
from .confidence import (ALPHA, amplitude, distinct_readings, confirm, confidence_set,
                         excluded_levels, set_summary, plain_look)
from .command import main

__all__ = [
    "Reading", "PLAIN", "crossed_readings", "scaled_views", "views_at", "simulate", "simulate_many",
    "FACTORS", "paper_fingerprints", "FINGERPRINTS", "SELECTION", "VALIDATION", "two_sided_p",
    "combined_p", "judge_reading", "P_FLOORS", "p_floor", "SEARCH_DRAWS", "SEARCH_SEED", "search",
    "summary_by_rig", "passing_levels", "best_readings", "validate", "judged_readings", "independent_counterpart",
    "choose", "load_search", "format_search", "main", "FAMILIES", "SEARCH_FILE", "entry_bands",
    "entry_verdicts", "search_verdict", "ALPHA", "amplitude", "distinct_readings", "confirm",
    "confidence_set", "excluded_levels", "set_summary", "plain_look"]
