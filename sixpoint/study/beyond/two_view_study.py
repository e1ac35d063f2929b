"""The paper's claim against Sturm's two views: the same draws through both parametrisations,
with OpenCV's seven-point solver as an independent peer of :mod:`sixpoint.two_view`."""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.stats import binomtest

from ..._validation import DegenerateConfigurationError
from ...batch import solve_three_views_batch
from ...simulation import project
from ...two_view import (invariants_from_fundamental, invariants_from_fundamental_batch,
                         seven_point_fundamental_batch)
from ..simulated.experiments import closest_in_batch, ground_truth, paper_points, verdict
from ..simulated.rig import read_rig

__all__ = ["EXTRA_POINT", "opencv_seven_point", "two_view_comparison", "two_view_comparison_under",
           "comparison_verdict", "comparison_table", "SET_CRITERION", "set_verdicts"]

#: The seventh point of the two-view route (cm), inside the six points' volume.
EXTRA_POINT = np.array([5.0, 9.0, 5.0])


def opencv_seven_point(x1, x2) -> list[np.ndarray]:
    """The same through OpenCV's ``findFundamentalMat(..., cv2.FM_7POINT)`` (unit norm).

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0, n_points=7, n_views=2)
    >>> from sixpoint.two_view import seven_point_fundamental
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


def _two_view_closest(noisy, truth):
    """The two-view route's invariants closest to ``truth`` for each of N problems (N, 2, 7, 2),
    every problem at once (:func:`sixpoint.two_view.seven_point_fundamental_batch`); NaN where
    no fundamental matrix gives invariants."""
    x1, x2 = noisy[:, 0], noisy[:, 1]
    F, _ = seven_point_fundamental_batch(x1, x2)
    found = invariants_from_fundamental_batch(F.reshape(-1, 3, 3), np.repeat(x1, 3, axis=0),
                                              np.repeat(x2, 3, axis=0)).reshape(len(noisy), 3, 3)
    distance = np.nan_to_num(np.linalg.norm(found - truth, axis=2), nan=np.inf)
    closest = found[np.arange(len(noisy)), np.argmin(distance, axis=1)]
    return np.where(np.isinf(distance.min(axis=1))[:, None], np.nan, closest)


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
    points7 = np.vstack([paper_points(), EXTRA_POINT])
    cameras = read_rig()[[v - 1 for v in triplet]]
    exact7 = project(cameras, points7)
    generator = np.random.default_rng(rng)
    return pd.DataFrame.from_records([
        _level_record(noise, exact7[None] + generator.uniform(-noise, noise,
                                                              (draws,) + exact7.shape))
        for noise in levels])


def two_view_comparison_under(rig_label, reading, triplet=(1, 2, 3), levels=(0.5, 1.5, 3.5),
                              draws=300, rng=0, seventh="as_sixth", peer=False):
    """:func:`two_view_comparison` under a noise reading on a labelled rig: the seven points
    projected by the rig ``rig_label`` (:func:`sixpoint.study.simulated.rig.load_rigs`) at the
    reading's image scale, and perturbed by ``reading``
    (:class:`sixpoint.study.simulated.protocol.Reading`), one unit draw scaled by each level or a
    fresh one per level as the reading says.  A reading does not say what happens to a
    seventh point: ``seventh="as_sixth"`` perturbs it as the sixth point
    (:meth:`~sixpoint.study.simulated.noise_readings.NoiseReading.unit`), ``"exact"`` leaves it exact.
    Both routes see the same noise on the six points, whichever ``seventh``.  With ``peer``,
    OpenCV's seven-point solver runs beside this project's as in :func:`two_view_comparison`
    (notebook 07 shows that the two agree; without it, half the time).

    Raises
    ------
    ValueError
        An unknown ``seventh``.

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> table = two_view_comparison_under("in_view", Reading(views="shared"), levels=(0.0,),
    ...                                   draws=3)
    >>> float(table.loc[0, "two_views_numpy_median_rel_error"]) < 1e-6
    True
    """
    from ..simulated.protocol import views_at
    from ..simulated.rig import nine_view_rig
    from ..simulated.rig import rig_parameters, variant_overrides

    points7 = np.vstack([paper_points(), EXTRA_POINT])
    cameras = nine_view_rig(rig_parameters(**variant_overrides(rig_label)))
    exact7 = views_at(project(cameras, points7), rig_label, reading.fill)[[v - 1 for v in triplet]]
    if seventh not in ("as_sixth", "exact"):
        raise ValueError(f"`seventh` must be 'as_sixth' or 'exact', got {seventh!r}")
    noise_model = reading.noise()
    generator = np.random.default_rng(rng)

    def unit():
        drawn = noise_model.unit(generator, draws, len(triplet), points=len(points7))
        if seventh == "exact":
            drawn[:, :, 6] = 0.0
        return drawn

    scaled = unit()
    records = []
    for noise in levels:
        drawn = scaled if noise_model.scaled else unit()
        records.append(_level_record(noise, noise_model.perturb(exact7, drawn, noise), peer))
    return pd.DataFrame.from_records(records)


def _level_record(noise, noisy, peer=True):
    """One level's row of :func:`two_view_comparison` from ``noisy`` views (draws, 3, 7, 2);
    without ``peer``, no OpenCV columns."""
    truth = ground_truth()
    draws = len(noisy)
    three, _ = closest_in_batch(solve_three_views_batch(noisy[:, :, :6]), truth)
    two_numpy = _two_view_closest(noisy[:, :2], truth)
    two_cv, differences = [], []
    for d in range(draws if peer else 0):
        x1, x2 = noisy[d, 0], noisy[d, 1]
        candidates = []
        for F in opencv_seven_point(x1, x2):
            try:
                candidates.append(invariants_from_fundamental(F, x1, x2))
            except DegenerateConfigurationError:
                pass
        two_cv.append(_closest(candidates, truth))
        differences.append(np.linalg.norm(two_numpy[d] - two_cv[-1]) / np.linalg.norm(truth))
    record = {"noise": noise}
    errors = {}
    routes = [("three_views", three), ("two_views_numpy", two_numpy)]
    if peer:
        routes.append(("two_views_opencv", np.array(two_cv)))
    for name, values in routes:
        relative = np.linalg.norm(values - truth, axis=1) / np.linalg.norm(truth)
        errors[name] = relative = np.where(np.isnan(relative), np.inf, relative)
        record[f"{name}_median_rel_error"] = float(np.median(relative))
        record[f"{name}_within_10pct"] = float(np.mean(relative < 0.1))
    # paired comparison on the same draws, with a two-sided sign test
    wins = int(np.sum(errors["three_views"] < errors["two_views_numpy"]))
    ties = int(np.sum(errors["three_views"] == errors["two_views_numpy"]))
    record["three_views_win_share"] = wins / (draws - ties)
    record["sign_test_p"] = float(binomtest(wins, draws - ties).pvalue)
    if peer:
        record["numpy_opencv_median_difference"] = float(np.nanmedian(differences))
        record["numpy_opencv_within_1e-6"] = float(np.mean(np.array(differences) < 1e-6))
    return record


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
    holds, condition = _judgement(comparison)
    levels = [(k, round(w, 3), float(f"{p:.1e}")) for k, w, p in
              zip(comparison["noise"], comparison["three_views_win_share"],
                  comparison["sign_test_p"])]
    return verdict(holds, "Three views are more accurate than Sturm's two views",
                   "paired share of draws won by three views (sign-test p) per noise level: "
                   + str(levels), condition)


def _judgement(comparison):
    """(holds at every level, the condition "the noise is at least ..." or None)."""
    better = ((comparison["three_views_win_share"] > 0.5)
              & (comparison["sign_test_p"] < 0.01)).to_numpy()
    tail = better.any() and better[np.argmax(better):].all()
    condition = (f"the noise is at least +-{comparison['noise'][np.argmax(better)]} px"
                 if tail else None)
    return bool(better.all()), condition


def comparison_table(comparisons: dict) -> pd.DataFrame:
    """Several comparisons (label or tuple of labels -> :func:`two_view_comparison` frame) in one
    table, indexed by the labels and the noise level: the median relative errors of the three
    routes, the share within 10 % of three and two views, the paired share won by three views,
    its sign-test p (as text, two digits) and :func:`comparison_verdict`'s verdict per
    comparison.

    Examples
    --------
    >>> c = pd.DataFrame({"noise": [0.5], "three_views_median_rel_error": [0.01],
    ...                   "two_views_numpy_median_rel_error": [0.02],
    ...                   "two_views_opencv_median_rel_error": [0.02],
    ...                   "three_views_within_10pct": [1.0], "two_views_numpy_within_10pct": [0.9],
    ...                   "three_views_win_share": [0.8], "sign_test_p": [1.234e-20]})
    >>> comparison_table({("shared", "exact"): c}).iloc[0][["sign-test p", "verdict"]].tolist()
    ['1.2e-20', 'holds']
    """
    columns = {"three_views_median_rel_error": "three views: median rel. error",
               "two_views_numpy_median_rel_error": "two views: median rel. error",
               "two_views_opencv_median_rel_error": "two views (OpenCV): median rel. error",
               "three_views_within_10pct": "three views: within 10 %",
               "two_views_numpy_within_10pct": "two views: within 10 %",
               "three_views_win_share": "share won by three views"}
    frames = []
    for label, comparison in comparisons.items():
        present = [c for c in columns if c in comparison]     # the peer's, when it ran
        frame = comparison.set_index("noise")[present].rename(columns=columns)
        frame["sign-test p"] = [f"{p:.1e}" for p in comparison["sign_test_p"]]
        holds, condition = _judgement(comparison)
        frame["verdict"] = ("holds" if holds else f"holds only if {condition}" if condition
                            else "does not hold")
        frames.append(frame)
    names = ["reading", "seventh"] if isinstance(next(iter(comparisons)), tuple) else ["label"]
    return pd.concat(frames, keys=list(comparisons), names=names)


#: The criterion of "three views are more accurate than Sturm's two" under a member of the
#: confidence set (:func:`set_verdicts`).
SET_CRITERION = ("three views win more than half the paired draws (sign-test p < 0.01) at "
                 "+-0.5, 1.5 and 3.5 px, the seventh point perturbed as the sixth and exact")


def set_verdicts(members: pd.DataFrame, draws=100, rng=0, progress=None) -> pd.DataFrame:
    """The claim "three views are more accurate than Sturm's two" judged under every member of
    a confidence set (``members``: rows with a rig and every factor of
    :data:`sixpoint.study.simulated.protocol.FACTORS`), on its rig, by
    :func:`two_view_comparison_under` with ``draws`` paired draws per level and each choice of
    the seventh point: one row as :func:`sixpoint.study.simulated.claims.set_verdicts` writes
    them (the criterion :data:`SET_CRITERION`, how many members it holds under, the smallest
    share won by three views, and which members show it -- "some" where they disagree).

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> members = pd.DataFrame([{"rig": "in_view", **Reading(views="shared").factors()}])
    >>> set_verdicts(members, draws=10).columns.tolist()
    ['claim', 'criterion', 'members it holds under', 'number behind it', 'shown by']
    """
    from ..simulated.claims import set_row
    from ..simulated.protocol import FACTORS, Reading

    rows = [row for _, row in members.iterrows()]
    holds, shares = [], []
    for row in (rows if progress is None else progress(rows)):
        reading = Reading(*(row[f] for f in FACTORS))
        comparisons = [two_view_comparison_under(row["rig"], reading, draws=draws, rng=rng,
                                                 seventh=seventh)
                       for seventh in ("as_sixth", "exact")]
        holds.append(all(_judgement(c)[0] for c in comparisons))
        shares.append(min(float(c["three_views_win_share"].min()) for c in comparisons))
    return pd.DataFrame([set_row("three_views_beat_two", SET_CRITERION, holds, shares)])
