"""Studies beyond the paper: invariants from a robust fit on real data, and choosing among
multiple solutions with a seventh point or a fourth view."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..._validation import DegenerateConfigurationError
from ...invariants import space_invariants
from ...reconstruction import reconstruct, reprojection_errors
from ...simulation import random_problem
from ...solve import solve_three_views
from ...robust.fit import fit_three_views
from ...robust.ransac import score

__all__ = ["robust_fit", "given_inliers", "inlier_rms", "robust_invariants_table", "choose_by_seventh_point", "choose_by_fourth_view",
           "disambiguation_study"]


def robust_fit(sequence, views, threshold=1.0, rng=0):
    """:func:`sixpoint.robust.fit_three_views` (LO-RANSAC, then bundle adjustment and
    re-classification) on all points seen in ``views``, and the points the given cameras explain
    within the same threshold (optimally triangulated with them).

    Returns ``(tracks, RobustFit, given_inliers)``.

    Examples
    --------
    >>> from sixpoint.study.real.real_data import simulated_sequence
    >>> tracks, fit, given = robust_fit(simulated_sequence(n_points=30), (0, 1, 2), threshold=2.0)
    >>> tracks.shape, bool(fit.rms < 1.0), int((fit.inliers & given).sum()) == int(given.sum())
    ((3, 30, 2), True, True)
    """
    tracks = sequence.tracks(views)
    return tracks, fit_three_views(tracks, threshold=threshold, rng=rng), \
        given_inliers(sequence, views, threshold)


def given_inliers(sequence, views, threshold):
    """The points seen in ``views`` that the given cameras explain within ``threshold`` px
    (largest reprojection error over the views, each point optimally triangulated with them).

    Examples
    --------
    >>> from sixpoint.study.real.real_data import simulated_sequence
    >>> int(given_inliers(simulated_sequence(n_points=30), (0, 1, 2), 2.0).sum())
    30
    """
    return score(sequence.cameras[list(views)], sequence.tracks(views), threshold, refine=True)[1]


def inlier_rms(cameras, tracks):
    """Reprojection RMS (px) of ``tracks`` (3, n, 2) through ``cameras`` (3, 3, 4), each point
    optimally triangulated with them.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=10)
    >>> bool(inlier_rms(problem.cameras, problem.views) < 1e-9)
    True
    """
    with np.errstate(all="ignore"):
        points = reconstruct(cameras, tracks, refine=True)
    return float(np.sqrt(np.mean(reprojection_errors(cameras, points, tracks) ** 2)))


def robust_invariants_table(sequence, views, table, threshold=1.0, rng=0, fit=None):
    """For the six-point sets of a Table VII analogue (``table`` from
    :func:`sixpoint.study.real.real_data.table_seven`, its reference points in ``reference``), the
    invariants from the robust fit's cameras beside the minimal solution's.

    The six points of each set are triangulated with the fitted cameras (inliers or not).
    ``fit``: a :func:`robust_fit` result to reuse (else one is made with ``threshold``, ``rng``).
    Returns ``(summary dict, per-set DataFrame)``: the points, the fit's inliers, the given
    cameras' inliers and the share of them the fit recovers, the inlier RMS (px) of the fit and
    of the given cameras on the same inliers, and the median relative errors.

    Examples
    --------
    >>> from sixpoint.study.real.real_data import simulated_sequence, table_seven
    >>> sequence = simulated_sequence(n_points=30, noise=0.2)
    >>> table = table_seven(sequence, (0, 1, 2), [0, 1, 2, 3, 4])
    >>> summary, per_set = robust_invariants_table(sequence, (0, 1, 2), table, threshold=2.0)
    >>> summary["sets"], bool(summary["rms_px"] < 0.3), summary["recovered"]
    (25, True, 1.0)
    """
    indices = sequence.seen_in(views)
    tracks, found, given = robust_fit(sequence, views, threshold, rng) if fit is None else fit
    records = []
    reference = table.attrs["reference"]
    for _, row in table.iterrows():
        six = list(reference) + [int(row["sixth"])]
        points = reconstruct(found.cameras, sequence.tracks(views, six), refine=True)
        try:
            inv = np.array(space_invariants(points))
        except DegenerateConfigurationError:
            continue
        known = row[["alpha", "beta", "gamma"]].to_numpy(float)
        records.append({"sixth": int(row["sixth"]), "minimal_rel_error": row["rel_error"],
                        "refined_rel_error": float(np.linalg.norm(inv - known) / np.linalg.norm(known))})
    per_set = pd.DataFrame.from_records(records)
    given_rms = inlier_rms(sequence.cameras[list(views)], tracks[:, found.inliers])
    summary = {"points": len(indices), "inliers": int(found.inliers.sum()),
               "given_inliers": int(given.sum()),
               "recovered": float((found.inliers & given).sum() / max(int(given.sum()), 1)),
               "rms_px": found.rms, "given_rms_px": given_rms,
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
    from ...collineations import normalizing_similarity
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
