"""Studies beyond the paper: refined invariants on real data, and choosing among
multiple solutions with a seventh point or a fourth view."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .._validation import DegenerateConfigurationError
from ..invariants import space_invariants
from ..reconstruction import reconstruct, reprojection_errors
from ..simulation import random_problem
from ..solve import solve_three_views
from ..robust.bundle import bundle_adjust
from ..robust.ransac import ransac_three_views

__all__ = ["robust_fit", "robust_invariants_table", "choose_by_seventh_point", "choose_by_fourth_view",
           "disambiguation_study"]


def robust_fit(sequence, views, threshold=1.0, rng=0):
    """RANSAC then bundle adjustment of the inliers, for all points seen in ``views``.

    Returns ``(tracks, RansacResult, BundleResult)``.

    Examples
    --------
    >>> from sixpoint.study.real_data import simulated_sequence
    >>> tracks, found, refined = robust_fit(simulated_sequence(n_points=30), (0, 1, 2), threshold=2.0)
    >>> tracks.shape, bool(refined.rms_after < 1.0)
    ((3, 30, 2), True)
    """
    tracks = sequence.tracks(views)
    found = ransac_three_views(tracks, threshold=threshold, rng=rng)
    refined = bundle_adjust(found.cameras, found.points[found.inliers], tracks[:, found.inliers])
    return tracks, found, refined


def robust_invariants_table(sequence, views, table, threshold=1.0, rng=0, fit=None):
    """For the six-point sets of a Table VII analogue (``table`` from
    :func:`sixpoint.study.real_data.table_seven`, its reference points in ``reference``), the
    invariants from the RANSAC + bundle-adjusted reconstruction beside the minimal solution's.

    The six points of each set are triangulated with the refined cameras (inliers or not).
    ``fit``: a :func:`robust_fit` result to reuse (else one is made with ``threshold``, ``rng``).
    Returns ``(summary dict, per-set DataFrame)``.

    Examples
    --------
    >>> from sixpoint.study.real_data import simulated_sequence, table_seven
    >>> sequence = simulated_sequence(n_points=30, noise=0.2)
    >>> table = table_seven(sequence, (0, 1, 2), [0, 1, 2, 3, 4])
    >>> summary, per_set = robust_invariants_table(sequence, (0, 1, 2), table, threshold=2.0)
    >>> summary["sets"], bool(summary["rms_after_px"] < 0.3)
    (25, True)
    """
    indices = sequence.seen_in(views)
    tracks, found, refined = robust_fit(sequence, views, threshold, rng) if fit is None else fit
    inliers = found.inliers
    records = []
    reference = table.attrs["reference"]
    for _, row in table.iterrows():
        six = list(reference) + [int(row["sixth"])]
        points = reconstruct(refined.cameras, sequence.tracks(views, six))
        try:
            inv = np.array(space_invariants(points))
        except DegenerateConfigurationError:
            continue
        known = row[["alpha", "beta", "gamma"]].to_numpy(float)
        records.append({"sixth": int(row["sixth"]), "minimal_rel_error": row["rel_error"],
                        "refined_rel_error": float(np.linalg.norm(inv - known) / np.linalg.norm(known))})
    per_set = pd.DataFrame.from_records(records)
    summary = {"points": len(indices), "inliers": int(inliers.sum()), "samples": found.iterations,
               "rms_before_px": refined.rms_before, "rms_after_px": refined.rms_after,
               "sets": len(per_set),
               "median_minimal_rel_error": float(per_set["minimal_rel_error"].median()),
               "median_refined_rel_error": float(per_set["refined_rel_error"].median())}
    return summary, per_set


def choose_by_seventh_point(solutions, seventh):
    """Index of the solution whose cameras reproject a seventh point (3, 2) best.

    Examples
    --------
    >>> from sixpoint import solve_three_views
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=7)
    >>> solutions = solve_three_views(problem.views[:, :6])
    >>> k = choose_by_seventh_point(solutions, problem.views[:, 6])
    >>> from sixpoint import space_invariants
    >>> bool(np.allclose(solutions[k].invariants, space_invariants(problem.points[:6])))
    True
    """
    errors = []
    for s in solutions:
        X = reconstruct(s.cameras, seventh[:, None, :])
        errors.append(reprojection_errors(s.cameras, X, seventh[:, None, :]).max())
    return int(np.argmin(errors))


def _resection_residual(points, pixels):
    """Smallest singular value of the 12 x 12 DLT system of six points: zero when a camera
    maps the six points exactly to ``pixels`` (6, 2)."""
    from ..collineations import normalizing_similarity
    homogeneous = np.c_[pixels, np.ones(6)]
    x = homogeneous @ normalizing_similarity(homogeneous).T
    X = points / np.linalg.norm(points, axis=1, keepdims=True)
    zero = np.zeros_like(X)
    rows = np.vstack([np.hstack([zero, -X * x[:, 2:], X * x[:, 1:2]]),
                      np.hstack([X * x[:, 2:], zero, -X * x[:, :1]])])
    rows /= np.linalg.norm(rows, axis=1, keepdims=True)
    return np.linalg.svd(rows, compute_uv=False)[-1]


def choose_by_fourth_view(solutions, fourth):
    """Index of the solution whose six points are most consistent with a fourth view
    (6, 2): the smallest DLT resection residual.

    Examples
    --------
    >>> from sixpoint import solve_three_views, space_invariants
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_views=4)
    >>> solutions = solve_three_views(problem.views[:3])
    >>> k = choose_by_fourth_view(solutions, problem.views[3])
    >>> bool(np.allclose(solutions[k].invariants, space_invariants(problem.points)))
    True
    """
    return int(np.argmin([_resection_residual(s.points.real, fourth) for s in solutions]))


def disambiguation_study(noise_levels=(0.0, 0.5, 1.0, 2.0), problems=300, rng=0) -> pd.DataFrame:
    """How often a seventh point or a fourth view picks the right one of several solutions.

    Random problems with seven points and four views; noise uniform +-k px; only problems with
    more than one real solution count.  "Right" is the solution closest to the truth.

    Examples
    --------
    >>> table = disambiguation_study(noise_levels=(0.0,), problems=10, rng=0)
    >>> float(table.loc[0, "right_share_seventh_point"])
    1.0
    """
    generator = np.random.default_rng(rng)
    records = []
    for noise in noise_levels:
        hits = {"seventh point": 0, "fourth view": 0}
        counted = 0
        for _ in range(problems):
            problem = random_problem(rng=generator, n_points=7, n_views=4)
            views = problem.views + generator.uniform(-noise, noise, problem.views.shape)
            try:
                solutions = solve_three_views(views[:3, :6])
            except DegenerateConfigurationError:
                continue
            if len(solutions) < 2:
                continue
            truth = np.array(space_invariants(problem.points[:6]))
            right = int(np.argmin([np.linalg.norm(s.invariants - truth) for s in solutions]))
            counted += 1
            hits["seventh point"] += choose_by_seventh_point(solutions, views[:3, 6]) == right
            hits["fourth view"] += choose_by_fourth_view(solutions, views[3, :6]) == right
        records.append({"noise": noise, "problems_with_several": counted,
                        **{f"right_share_{k.replace(' ', '_')}": v / max(counted, 1)
                           for k, v in hits.items()}})
    return pd.DataFrame.from_records(records)
