"""The paper's claim against Sturm's two views: the same draws through both parametrisations,
with OpenCV's seven-point solver as an independent peer of :mod:`sixpoint.two_view`."""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.stats import binomtest

from .._validation import DegenerateConfigurationError
from ..batch import solve_three_views_batch
from ..simulation import project
from ..two_view import invariants_from_fundamental, seven_point_fundamental
from .experiments import closest_in_batch, ground_truth, paper_points, verdict
from .rig import read_rig

__all__ = ["EXTRA_POINT", "opencv_seven_point", "two_view_comparison", "comparison_verdict"]

#: The seventh point of the two-view route (cm), inside the six points' volume.
EXTRA_POINT = np.array([5.0, 9.0, 5.0])


def opencv_seven_point(x1, x2) -> list[np.ndarray]:
    """The same through OpenCV's ``findFundamentalMat(..., cv2.FM_7POINT)`` (unit norm).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=7, n_views=2)
    >>> len(opencv_seven_point(*problem.views)) == len(seven_point_fundamental(*problem.views))
    True
    """
    import cv2
    F, _ = cv2.findFundamentalMat(np.asarray(x1, np.float64), np.asarray(x2, np.float64),
                                  cv2.FM_7POINT)
    if F is None:
        return []
    return [m / np.linalg.norm(m) * np.sign(m.flat[np.argmax(np.abs(m))])
            for m in F.reshape(-1, 3, 3)]


def _closest(candidates, truth):
    if not candidates:
        return np.full(3, np.nan)
    return min(candidates, key=lambda v: np.linalg.norm(v - truth))


def two_view_comparison(triplet=(1, 2, 3), levels=(0.5, 1.5, 3.5), draws=300, rng=0):
    """Invariants of the paper's six points from two views (seven points) and from three views
    (six points), over the same rig, noise levels and draws.

    The two views are the triplet's first two; the noise on the six points in those views is
    the same draw for both routes.  Per level: the median relative error of the closest
    solution and the share within 10 %, for three views, two views (numpy) and two views
    (OpenCV); the paired share of draws in which three views beat two views and its two-sided
    sign-test p-value; and how far apart the numpy and OpenCV routes' closest invariants are
    (median relative difference, share below 1e-6).

    Examples
    --------
    >>> table = two_view_comparison(levels=(0.0,), draws=3)
    >>> float(table.loc[0, "three_views_median_rel_error"]) < 1e-9
    True
    """
    truth = ground_truth()
    points7 = np.vstack([paper_points(), EXTRA_POINT])
    cameras = read_rig()[[v - 1 for v in triplet]]
    exact7 = project(cameras, points7)
    generator = np.random.default_rng(rng)
    records = []
    for noise in levels:
        noisy = exact7[None] + generator.uniform(-noise, noise, (draws,) + exact7.shape)
        three, _ = closest_in_batch(solve_three_views_batch(noisy[:, :, :6]), truth)
        two_numpy, two_cv, differences = [], [], []
        for d in range(draws):
            x1, x2 = noisy[d, 0], noisy[d, 1]
            ours, theirs = seven_point_fundamental(x1, x2), opencv_seven_point(x1, x2)
            for Fs, out in ((ours, two_numpy), (theirs, two_cv)):
                candidates = []
                for F in Fs:
                    try:
                        candidates.append(invariants_from_fundamental(F, x1, x2))
                    except DegenerateConfigurationError:
                        pass
                out.append(_closest(candidates, truth))
            differences.append(np.linalg.norm(two_numpy[-1] - two_cv[-1]) / np.linalg.norm(truth))
        record = {"noise": noise}
        errors = {}
        for name, values in (("three_views", three), ("two_views_numpy", np.array(two_numpy)),
                             ("two_views_opencv", np.array(two_cv))):
            relative = np.linalg.norm(values - truth, axis=1) / np.linalg.norm(truth)
            errors[name] = relative = np.where(np.isnan(relative), np.inf, relative)
            record[f"{name}_median_rel_error"] = float(np.median(relative))
            record[f"{name}_within_10pct"] = float(np.mean(relative < 0.1))
        # paired comparison on the same draws, with a two-sided sign test
        wins = int(np.sum(errors["three_views"] < errors["two_views_numpy"]))
        ties = int(np.sum(errors["three_views"] == errors["two_views_numpy"]))
        record["three_views_win_share"] = wins / (draws - ties)
        record["sign_test_p"] = float(binomtest(wins, draws - ties).pvalue)
        record["numpy_opencv_median_difference"] = float(np.nanmedian(differences))
        record["numpy_opencv_within_1e-6"] = float(np.mean(np.array(differences) < 1e-6))
        records.append(record)
    return pd.DataFrame.from_records(records)


def comparison_verdict(comparison) -> str:
    """The verdict on "three views are more accurate than Sturm's two" from
    :func:`two_view_comparison`: holds at a level when three views win more than half the
    paired draws with a sign-test p below 0.01; "holds only if" the noise is above the first
    such level when every larger level holds too.

    Examples
    --------
    >>> import pandas as pd
    >>> c = pd.DataFrame({"noise": [0.5, 3.5], "three_views_win_share": [0.4, 0.7],
    ...                   "sign_test_p": [0.02, 1e-6]})
    >>> comparison_verdict(c)[:77]
    "Three views are more accurate than Sturm's two views: holds only if the noise"
    """
    better = ((comparison["three_views_win_share"] > 0.5)
              & (comparison["sign_test_p"] < 0.01)).to_numpy()
    tail = better.any() and better[np.argmax(better):].all()
    condition = (f"the noise is at least +-{comparison['noise'][np.argmax(better)]} px"
                 if tail else None)
    levels = [(k, round(w, 3), float(f"{p:.1e}")) for k, w, p in
              zip(comparison["noise"], comparison["three_views_win_share"],
                  comparison["sign_test_p"])]
    return verdict(bool(better.all()), "Three views are more accurate than Sturm's two views",
                   "paired share of draws won by three views (sign-test p) per noise level: "
                   + str(levels), condition)
