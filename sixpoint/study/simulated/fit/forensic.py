"""The rig and one noise pattern fitted together to every printed entry of Tables I, III and IV,
and the entries the fit never saw predicted from it, each beside a baseline that needs no fit.

Suppose one perturbation pattern is shared by the nine images and scaled by the noise level k.
Then the printed Tables I, III and IV are a deterministic function of the nine camera centres
and of that pattern: views + k P, with P the same 6 x 2 pixel offsets in every image.  Least
squares then asks whether some rig and some pattern give the printed numbers (:func:`fit`); no
Monte Carlo is needed.  Everything not fitted -- Table II's roots and root counts, Table V, every
asterisk -- tests the answer (:func:`predictions`, :func:`held_out_verdicts`).  What the printed
numbers can identify at the optimum is measured in :mod:`.identifiability`.

The rig follows the text of Sec. VI-A.1, each bound beside its words (:data:`TEXT_BOUNDS`):

* "The camera is then moved through nine different viewing positions, spaced at 10 degree
  intervals around the calibration object": nine centres on a circle about the object (a great
  circle of the sphere of radius ``radius_cm`` about the arc's centre, its plane at any tilt), so
  the angle between successive views *as seen from the object* is the step itself, bounded to
  7-13 degrees ("about 10");
* "The intervals between the first three views are slightly bigger than the second three views,
  and the second three views bigger than the third three ones": three steps, sorted, the largest
  between views 1-3 and the smallest between 7-9, the steps between groups the means of their
  neighbours;
* "placing a known object of about 50 cm^3 in front of the camera": every camera looks at the
  arc's centre, within 15 cm of the six points' box, from outside a 50 cm object (radius at
  least 50 cm), and the six points lie inside the 512 px image when a 50 cm object fills it.

The pattern is fitted in pixels at that image scale (a 50 cm object across the 512 px image);
at image scale ``fill`` the same invariants take ``fill`` times the pattern, so a pattern drawn
from U(-1, 1) per unit of k is plausible at ``fill = 1`` when every component is within +-1.
"""

from __future__ import annotations

import functools
import json
import pathlib
import sys

import numpy as np
import pandas as pd
from scipy.optimize import least_squares
from scipy.stats import qmc

from ....batch import solve_three_views_batch
from ...report import significant
from ..rig import interval_steps
from ...paper_tables import (DATA_DIR, NOISE_LEVELS, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS,
                            ground_truth, load_paper_table, paper_points)

__all__ = ["PARAMETERS", "TEXT_BOUNDS", "RELAXED_BOUNDS", "PRINTED_ROUNDING", "FIT_FILE",
           "PROFILES_FILE", "FIT_SETTINGS", "CONVERGED_MARGIN", "CONVERGE_ROUNDS", "centres",
           "exact_views", "fitted_problems", "printed_fitted", "residuals", "fit", "profiles",
           "converge", "on_bounds", "predictions", "rig_overrides", "write_fit", "load_fit",
           "load_convergence", "load_profiles", "pattern_table", "fit_summary", "fit_summary_table",
           "held_out_verdicts", "BASELINES", "HELD_OUT_GROUPS", "VALUE_GROUPS", "SPURIOUS_SHARE",
           "RANDOM_DRAWS", "held_out_hits", "random_patterns", "what_was_checked", "main"]

#: The rig's parameters, in order (the direction of travel along the arc is fitted both ways).
PARAMETERS = ("target_x_cm", "target_y_cm", "target_z_cm", "radius_cm", "tilt_deg",
              "tilt_azimuth_deg", "first_angle_deg", "step_a_deg", "step_b_deg", "step_c_deg")
#: Each parameter's bounds and the words of the text (Sec. VI-A.1) that set them.
TEXT_BOUNDS = {
    "target_x_cm": (-16.5, 27.0, "the object is 'in front of the camera': the arc's centre "
                    "within 15 cm of the six points' box"),
    "target_y_cm": (-15.0, 34.5, "likewise"),
    "target_z_cm": (-15.0, 29.0, "likewise"),
    "radius_cm": (50.0, 600.0, "'a known object of about 50 cm^3': the cameras outside it; "
                  "at most 6 m"),
    "tilt_deg": (0.0, 90.0, "the text does not say in which plane the camera moved: any tilt"),
    "tilt_azimuth_deg": (-180.0, 180.0, "any direction of tilt"),
    "first_angle_deg": (-180.0, 180.0, "anywhere on the circle"),
    "step_a_deg": (7.0, 13.0, "'spaced at 10 degree intervals around the calibration object', "
                   "seen from the object; the largest step between views 1-3"),
    "step_b_deg": (7.0, 13.0, "'the second three views bigger than the third three ones'"),
    "step_c_deg": (7.0, 13.0, "the smallest step, between views 7-9"),
}
_LOW = np.array([b[0] for b in TEXT_BOUNDS.values()])
_HIGH = np.array([b[1] for b in TEXT_BOUNDS.values()])
#: The text's bounds relaxed, to check the search: a wider box for the arc's centre, radius
#: from 40 cm, steps of 4 to 16 degrees.  The best cost found within them is never higher.
RELAXED_BOUNDS = (np.array([-31.5, -30.0, -30.0, 40.0, 0.0, -180.0, -180.0, 4.0, 4.0, 4.0]),
                  np.array([42.0, 49.5, 44.0, 600.0, 90.0, 180.0, 180.0, 16.0, 16.0, 16.0]))
#: Half a unit of the printed tables' last digit: the residual a perfect fit would leave.
PRINTED_ROUNDING = 5e-7
_OBJECT_CM, _IMAGE_PX = 50.0, 512
#: Residuals are fitted in units of 1e-3 (the printed deviations' order).
_UNIT = 1e-3
#: Residual of an entry whose problem has no real solution (a draw the paper could not print).
_MISSING = 50.0
_IN_IMAGE_WEIGHT = 10.0
_PATTERN = 12
#: The pattern's components are bounded only to keep the search finite (px per unit of k).
_PATTERN_BOUND = 100.0
#: Weight of the pattern's squared pixels in the first-order scoring of sampled rigs.
_RIDGE = 1.0
FIT_FILE = DATA_DIR / "rig" / "forensic_fit.json"
PROFILES_FILE = DATA_DIR / "rig" / "forensic_profiles.csv"
#: The committed fit's settings (``python -m sixpoint.study.simulated.fit.forensic``).
FIT_SETTINGS = {"samples": 4096, "starts": 24, "rng": 0, "max_nfev": 150}


def _steps(theta):
    """The eight steps (..., 8) of the three step parameters (:func:`.rig.interval_steps`)."""
    return interval_steps(theta[..., 7:10])


def _frame(theta):
    """The circle's normal ``n`` and the two unit vectors of its plane (..., 3) each."""
    t, a = np.radians(theta[..., 4]), np.radians(theta[..., 5])
    n = np.stack([np.sin(t) * np.cos(a), np.sin(t) * np.sin(a), np.cos(t)], axis=-1)
    e1 = np.stack([np.cos(t) * np.cos(a), np.cos(t) * np.sin(a), -np.sin(t)], axis=-1)
    e2 = np.stack([-np.sin(a), np.cos(a), np.zeros_like(a)], axis=-1)
    return n, e1, e2


def centres(theta, direction=1) -> np.ndarray:
    """Camera centres (..., 9, 3) of parameters ``theta`` (..., 10) (:data:`PARAMETERS`).

    Examples
    --------
    >>> theta = np.array([0.0, 0.0, 0.0, 100.0, 0.0, 0.0, 0.0, 10.0, 10.0, 10.0])
    >>> c = centres(theta)
    >>> np.round(c[1], 2).tolist()                   # a horizontal circle, 10 degrees on
    [98.48, 17.36, 0.0]
    >>> angle = np.degrees(np.arccos(np.sum(c[0] * c[1]) / 100.0 ** 2))
    >>> round(float(angle), 6)                       # as seen from the object
    10.0
    """
    theta = np.asarray(theta, float)
    angle = np.radians(theta[..., 6, None] + direction * np.concatenate(
        [np.zeros(theta.shape[:-1] + (1,)), np.cumsum(_steps(theta), axis=-1)], axis=-1))
    _, e1, e2 = _frame(theta)
    offset = np.cos(angle)[..., None] * e1[..., None, :] + np.sin(angle)[..., None] * e2[..., None, :]
    return theta[..., None, :3] + theta[..., 3, None, None] * offset


def exact_views(theta, direction=1) -> np.ndarray:
    """Views (..., 9, 6, 2) of the six points: each camera looks at the arc's centre, its image
    level with the circle's plane, its focal length such that a 50 cm object at the radius
    fills the 512 px image.  A point behind a camera gets NaN.

    Examples
    --------
    >>> theta = np.array([5.0, 9.0, 7.0, 100.0, 0.0, 0.0, 0.0, 10.0, 10.0, 10.0])
    >>> views = exact_views(theta)
    >>> views.shape, bool(np.all((views > 0) & (views < 512)))
    ((9, 6, 2), True)
    """
    theta = np.asarray(theta, float)
    n, _, _ = _frame(theta)
    c = centres(theta, direction)                                          # (..., 9, 3)
    forward = theta[..., None, :3] - c
    forward = forward / np.linalg.norm(forward, axis=-1, keepdims=True)
    right = np.cross(forward, n[..., None, :])
    right = right / np.linalg.norm(right, axis=-1, keepdims=True)
    down = np.cross(forward, right)
    relative = paper_points() - c[..., :, None, :]                          # (..., 9, 6, 3)
    depth = np.einsum("...vpk,...vk->...vp", relative, forward)
    depth = np.where(depth > 0, depth, np.nan)
    focal = _IMAGE_PX * theta[..., 3] / _OBJECT_CM
    x = np.einsum("...vpk,...vk->...vp", relative, right) / depth
    y = np.einsum("...vpk,...vk->...vp", relative, down) / depth
    return _IMAGE_PX / 2 + focal[..., None, None, None] * np.stack([x, y], axis=-1)


def _fitted_list():
    """The problems whose printed values are fitted, as (table, row, triplet, k): Table III
    (views 1,2,3) and IV (4,5,6) at every level, Table I's other five triplets at +-1.5 (its
    rows 1,2,3 and 4,5,6 are Tables III and IV's +-1.5 rows)."""
    rows = [("III", f"+-{k}", (1, 2, 3), k) for k in NOISE_LEVELS]
    rows += [("IV", f"+-{k}", (4, 5, 6), k) for k in NOISE_LEVELS]
    rows += [("I", ",".join(map(str, t)), t, 1.5) for t in TABLE_I_TRIPLETS
             if t not in ((1, 2, 3), (4, 5, 6))]
    return rows


def _held_out_list():
    """The problems the fit never sees: Table V (views 7,8,9) at every level and Table II's
    other triplets at +-1.5 (its 4,5,6 is a fitted problem, whose root count is held out)."""
    rows = [("V", f"+-{k}", (7, 8, 9), k) for k in NOISE_LEVELS]
    rows += [("II", ",".join(map(str, t)), t, 1.5) for t in TABLE_II_TRIPLETS if t != (4, 5, 6)]
    return rows


def fitted_problems() -> pd.DataFrame:
    """The fitted problems: table, row, triplet, k (17 rows, 51 printed values).

    Examples
    --------
    >>> table = fitted_problems()
    >>> len(table), table["table"].value_counts().to_dict()
    (17, {'III': 6, 'IV': 6, 'I': 5})
    """
    return pd.DataFrame(_fitted_list(), columns=["table", "row", "triplet", "k"])


@functools.cache
def _printed():
    names = ["alpha", "beta", "gamma"]
    one = load_paper_table(1).iloc[:7]
    one = {",".join(map(str, t)): r for t, r in zip(TABLE_I_TRIPLETS,
                                                    one[names].astype(float).to_numpy())}
    noise = {n: load_paper_table(i)[names].astype(float).to_numpy()
             for n, i in (("III", 3), ("IV", 4), ("V", 5))}
    return one, noise


def printed_fitted() -> np.ndarray:
    """The 51 printed values the fit sees (17, 3), in the order of :func:`fitted_problems`.

    Examples
    --------
    >>> printed_fitted()[0].tolist()                 # Table III at +-0.5
    [0.527054, 1.879408, 0.751121]
    """
    one, noise = _printed()
    rows = []
    for table, row, _, k in _fitted_list():
        rows.append(one[row] if table == "I" else noise[table][NOISE_LEVELS.index(k)])
    return np.array(rows)


def _problems(views, pattern, rows):
    """Problems (..., P, 3, 6, 2) of ``rows`` from views (..., 9, 6, 2) and patterns (..., 6, 2)."""
    noisy = [views[..., [v - 1 for v in t], :, :] + k * pattern[..., None, :, :]
             for _, _, t, k in rows]
    return np.stack(noisy, axis=-4)


def _split(x):
    x = np.asarray(x, float)
    return x[..., :10], x[..., 10:].reshape(x.shape[:-1] + (6, 2))


def _overflow(views):
    """How far each view's points lie outside the 512 px image (..., 9), 0 inside."""
    outside = np.maximum(0.0, -views) + np.maximum(0.0, views - _IMAGE_PX)
    return np.nan_to_num(np.sqrt(np.sum(outside ** 2, axis=(-2, -1))), nan=_IMAGE_PX)


def _in_image(views):
    """The in-image terms of :func:`residuals` (..., 9): each view's overflow, weighted."""
    return _IN_IMAGE_WEIGHT * _overflow(views) / _IMAGE_PX


def residuals(x, direction=1) -> np.ndarray:
    """The residuals (..., 60) of parameters ``x`` (..., 22) -- the rig (:data:`PARAMETERS`) then
    the pattern's 12 pixel offsets (points 1-6, x and y): 51 of the fitted entries (computed
    minus printed, in units of 1e-3; the real root closest to the ground truth, as the paper
    chooses) and 9 of the images' overflow (the six points inside the 512 px image).

    Examples
    --------
    >>> x = np.r_[5.0, 9.0, 7.0, 100.0, 0.0, 0.0, 0.0, 10.0, 10.0, 10.0, np.zeros(12)]
    >>> r = residuals(x)
    >>> r.shape, bool(np.allclose(r[:51], ((ground_truth() - printed_fitted()) / 1e-3).ravel()))
    ((60,), True)
    """
    theta, pattern = _split(x)
    views = exact_views(theta, direction)
    problems = _problems(views, pattern, _fitted_list())
    shape = problems.shape[:-3]
    result = solve_three_views_batch(problems.reshape((-1, 3, 6, 2)))
    closest = result.closest(ground_truth()).reshape(shape + (3,))
    entries = np.nan_to_num((closest - printed_fitted()) / _UNIT, nan=_MISSING)
    return np.concatenate([entries.reshape(shape[:-1] + (-1,)), _in_image(views)], axis=-1)


def _jacobian(x, direction, step=1e-6):
    """Forward differences of :func:`residuals`, every column in one batch call."""
    x = np.asarray(x, float)
    h = step * np.maximum(1.0, np.abs(x))
    points = np.vstack([x, x + np.diag(h)])
    values = residuals(points, direction)
    return ((values[1:] - values[0]) / h[:, None]).T


def _refine(x0, direction, bounds, max_nfev, fixed=None, full_output=False):
    """Least squares from ``x0``; ``fixed`` (index, value) holds one rig parameter; the
    parameters and the cost (and the solver's status with ``full_output``)."""
    low = np.r_[bounds[0], np.full(_PATTERN, -_PATTERN_BOUND)]
    high = np.r_[bounds[1], np.full(_PATTERN, _PATTERN_BOUND)]
    free = np.ones(len(x0), bool)
    x0 = np.clip(np.asarray(x0, float), low + 1e-9 * (high - low), high - 1e-9 * (high - low))
    if fixed is not None:
        free[fixed[0]] = False
        x0[fixed[0]] = fixed[1]

    def full(z):
        x = x0.copy()
        x[free] = z
        return x

    solution = least_squares(lambda z: residuals(full(z), direction), x0[free],
                             jac=lambda z: _jacobian(full(z), direction)[:, free],
                             bounds=(low[free], high[free]), max_nfev=max_nfev, x_scale="jac")
    x = full(solution.x)
    cost = float(np.sum(residuals(x, direction) ** 2))
    return (x, cost, int(solution.status)) if full_output else (x, cost)


def _linear_patterns(thetas, direction, step=0.05):
    """For rigs ``thetas`` (M, 10): the pattern (M, 12) that best fits the printed deviations to
    first order (d = k J P, J by central differences) and its cost."""
    views = exact_views(thetas, direction)                                 # (M, 9, 6, 2)
    rows = _fitted_list()
    base = np.broadcast_to(np.zeros((6, 2)), thetas.shape[:1] + (6, 2))
    delta = np.eye(_PATTERN).reshape(_PATTERN, 6, 2) * step
    patterns = np.concatenate([base[:, None] + delta, base[:, None] - delta], axis=1)
    unit_rows = [(a, b, t, 1.0) for a, b, t, _ in rows]
    problems = _problems(views[:, None], patterns, unit_rows)              # (M, 24, 17, ...)
    result = solve_three_views_batch(problems.reshape((-1, 3, 6, 2)))
    values = result.closest(ground_truth()).reshape(problems.shape[:3] + (3,))
    jac = (values[:, :_PATTERN] - values[:, _PATTERN:]) / (2 * step)        # (M, 12, 17, 3)
    k = np.array([r[3] for r in rows])
    design = (jac * k[None, None, :, None]).reshape(len(thetas), _PATTERN, -1)
    design = np.swapaxes(design, 1, 2)                                     # (M, 51, 12)
    target = (printed_fitted() - ground_truth()).ravel() / _UNIT
    design = np.nan_to_num(design / _UNIT, nan=0.0)
    usable = np.all(np.isfinite(values), axis=(1, 2, 3))
    # ridge: the pattern's squared pixels join the cost, so that a near-degenerate design
    # does not buy a fit with an implausible pattern
    normal = np.swapaxes(design, 1, 2) @ design + _RIDGE * np.eye(_PATTERN)
    out = np.linalg.solve(normal, (np.swapaxes(design, 1, 2) @ target)[..., None])[..., 0]
    cost = np.sum((np.einsum("mij,mj->mi", design, out) - target) ** 2, axis=1)
    cost = np.where(usable, cost + _RIDGE * np.sum(out ** 2, axis=1), np.inf)
    return out, cost


def _row(x, direction, cost, **extra):
    """One fit as a record: the rig parameters, the pattern (a list), direction and cost."""
    return {**dict(zip(PARAMETERS, x[:10])), "pattern": list(map(float, x[10:])),
            "direction": int(direction), "cost": float(cost), **extra}


def fit(samples=4096, starts=24, rng=0, max_nfev=150, bounds=None, extra_starts=(),
        progress=None) -> pd.DataFrame:
    """The rig and the pattern fitted together, from many starts: ``samples`` rigs drawn within
    ``bounds`` (default the text's, :data:`TEXT_BOUNDS`) by a scrambled Sobol sequence, each
    direction of travel, scored with the pattern that fits them to first order; the ``starts``
    best of each direction (and ``extra_starts``, rows of an earlier fit) refined by least
    squares over all 22 parameters.  One row per refined start, best first: the parameters,
    ``direction``, ``cost`` (the sum of squared residuals, entries in units of 1e-3) and
    ``start_cost``.

    Examples
    --------
    >>> table = fit(samples=32, starts=1, max_nfev=3)
    >>> len(table), bool(table["cost"].is_monotonic_increasing)
    (2, True)
    """
    bounds = (_LOW, _HIGH) if bounds is None else bounds
    records = []
    plan = []
    for direction in (1, -1):
        sampler = qmc.Sobol(len(PARAMETERS), scramble=True, seed=rng + (direction < 0))
        thetas = qmc.scale(sampler.random(samples), *bounds)
        patterns, cost = [], []
        for chunk in np.array_split(np.arange(samples), max(1, samples // 256)):
            p, c = _linear_patterns(thetas[chunk], direction)
            patterns.append(p), cost.append(c)
        patterns, cost = np.concatenate(patterns), np.concatenate(cost)
        for m in np.argsort(cost)[:starts]:
            plan.append((np.r_[thetas[m], patterns[m]], direction, float(cost[m])))
    for row in extra_starts:
        plan.append((np.array([row[p] for p in PARAMETERS] + list(row["pattern"])),
                     int(row["direction"]), float("nan")))
    for x0, direction, start_cost in (plan if progress is None else progress(plan)):
        x, cost = _refine(x0, direction, bounds, max_nfev)
        records.append(_row(x, direction, cost, start_cost=start_cost))
    return pd.DataFrame.from_records(records).sort_values("cost", ignore_index=True)


def _x(row):
    return np.array([row[p] for p in PARAMETERS] + list(row["pattern"]), float)


#: Steps of each profile, as fractions of the parameter's range within the text's bounds.
PROFILE_STEPS = (-0.1, -0.05, -0.02, -0.01, 0.0, 0.01, 0.02, 0.05, 0.1)


def profiles(best, steps=PROFILE_STEPS, max_nfev=40, bounds=None) -> pd.DataFrame:
    """Each rig parameter held at values about the best fit (``steps`` of its range within the
    text's bounds, clipped to ``bounds``, default the text's), everything else re-fitted: one
    row per parameter and value, with the cost and the re-fitted parameters (``x``).

    Examples
    --------
    >>> best = load_fit().iloc[0]
    >>> table = profiles(best, steps=(0.0,), max_nfev=1)
    >>> len(table), bool(np.all(table["cost"] <= best["cost"] * (1 + 1e-6)))
    (10, True)
    """
    low, high = (_LOW, _HIGH) if bounds is None else bounds
    x, direction = _x(best), int(best["direction"])
    rows = []
    for i, name in enumerate(PARAMETERS):
        for s in steps:
            value = float(np.clip(x[i] + s * (_HIGH[i] - _LOW[i]), low[i], high[i]))
            z, cost = _refine(x, direction, (low, high), max_nfev, fixed=(i, value))
            rows.append({"parameter": name, "step": s, "value": value, "cost": cost, "x": z})
    return pd.DataFrame.from_records(rows)


#: What :func:`converge` takes as no better: a cost within this relative margin of the optimum
#: (0.1 % of the cost moves the rms residual by 0.05 %, far below the Monte Carlo spread of an
#: entry, which is of the size of the printed deviations).
CONVERGED_MARGIN = 1e-3
#: The rounds of :func:`converge` at most.
CONVERGE_ROUNDS = 10


def converge(best, bounds=None, rounds=CONVERGE_ROUNDS, max_nfev=2000, profile_nfev=100,
             progress=None):
    """The convergence check of a fit: refine ``best`` (a row of :func:`fit`) until the solver
    stops on its own tolerance, then profile every rig parameter (:func:`profiles`); while a
    profile point costs less than the optimum (by more than :data:`CONVERGED_MARGIN`), refine
    again from the cheapest one and profile again, at most ``rounds`` times.  Returns the
    optimum (a row, with ``rounds`` and ``converged``), its profiles, and the history (one row
    per round: the refined cost, the solver's status, the profiles' smallest cost and where).

    Examples
    --------
    >>> best = load_fit().iloc[0]
    >>> row, table, history = converge(best, rounds=1, max_nfev=1, profile_nfev=1,
    ...                                progress=None)                     # doctest: +SKIP
    """
    bounds = (_LOW, _HIGH) if bounds is None else bounds
    direction = int(best["direction"])
    x, history = _x(best), []
    for round_ in range(1, rounds + 1):
        x, cost, status = _refine(x, direction, bounds, max_nfev, full_output=True)
        row = pd.Series(_row(x, direction, cost))
        table = profiles(row, max_nfev=profile_nfev, bounds=bounds)
        lowest = table.loc[table["cost"].idxmin()]
        history.append({"round": round_, "cost": cost, "status": status,
                        "profiles_lowest": float(lowest["cost"]),
                        "lowest_at": f"{lowest['parameter']} {lowest['step']:+g}"})
        if progress is not None:
            progress(history[-1])
        converged = bool(lowest["cost"] >= cost * (1 - CONVERGED_MARGIN))
        if converged or round_ == rounds:
            break
        x = np.asarray(lowest["x"], float)
    best = pd.Series(_row(x, direction, cost, rounds=round_, converged=converged))
    return best, table, pd.DataFrame.from_records(history)


def on_bounds(best, bounds="text", tolerance=1e-3) -> dict:
    """The rig parameters of ``best`` that sit on a bound of ``bounds`` ("text" for
    :data:`TEXT_BOUNDS`, "relaxed" for :data:`RELAXED_BOUNDS`), within ``tolerance`` of the
    bound's range: parameter -> "low" or "high"; the two angles about the circle (a full turn)
    have no bound.  An optimum on a bound is the bound's, not the data's: the printed tables
    would be fitted better beyond it.

    Examples
    --------
    >>> row = dict(zip(PARAMETERS, _LOW)) | {"step_c_deg": 13.0}
    >>> sorted(on_bounds(row).items())[:2]
    [('radius_cm', 'low'), ('step_a_deg', 'low')]
    >>> on_bounds(row)["step_c_deg"]
    'high'
    """
    if bounds not in ("text", "relaxed"):
        raise ValueError(f"`bounds` must be 'text' or 'relaxed', got {bounds!r}")
    low, high = (_LOW, _HIGH) if bounds == "text" else RELAXED_BOUNDS
    out = {}
    for i, name in enumerate(PARAMETERS):
        margin = tolerance * (high[i] - low[i])
        if name in ("tilt_azimuth_deg", "first_angle_deg"):
            continue
        if best[name] <= low[i] + margin:
            out[name] = "low"
        elif best[name] >= high[i] - margin:
            out[name] = "high"
    return out


def _evaluate(best):
    """Every problem of the experiment under the fit: fitted and held-out rows with the
    BatchSolutions of each."""
    theta, pattern = _split(_x(best))
    views = exact_views(theta, int(best["direction"]))
    rows = _fitted_list() + _held_out_list()
    result = solve_three_views_batch(_problems(views, pattern, rows).reshape((-1, 3, 6, 2)))
    return rows, result


def predictions(best) -> pd.DataFrame:
    """Every printed entry of Tables I-V beside the fit's value: one row per entry (table, row,
    invariant, printed, predicted, difference, ``fitted``), with the printed and predicted
    asterisk (one real root) and root count; Table II's spurious roots are rows of their own
    (``root`` 2, 3), matched to the nearest predicted spurious root.

    Examples
    --------
    >>> table = predictions(load_fit().iloc[0])
    >>> sorted(table["table"].unique()), int(table["fitted"].sum())
    (['I', 'II', 'III', 'IV', 'V'], 57)
    """
    rows, result = _evaluate(best)
    truth = ground_truth()
    index = {(t, k): i for i, (_, _, t, k) in enumerate(rows)}
    closest = result.closest(truth)
    one, noise = _printed()
    marks_one = load_paper_table(1).iloc[:7][["unique_alpha", "unique_beta", "unique_gamma"]]
    marks_one = marks_one.astype(bool).to_numpy()
    table_two = load_paper_table(2)
    names = ("alpha", "beta", "gamma")
    records = []

    def add(table, row, t, k, printed, marks, fitted, root=1, values=None):
        i = index[(t, k)]
        values = closest[i] if values is None else values
        for j, name in enumerate(names):
            records.append({"table": table, "row": row, "root": root, "invariant": name,
                            "printed": printed[j], "predicted": values[j],
                            "difference": values[j] - printed[j], "fitted": fitted,
                            "printed_unique": None if marks is None else bool(marks[j]),
                            "predicted_unique": bool(result.counts[i] == 1),
                            "predicted_count": int(result.counts[i])})

    for r, t in enumerate(TABLE_I_TRIPLETS):
        add("I", ",".join(map(str, t)), t, 1.5, one[",".join(map(str, t))], marks_one[r], True)
    for n, (table, t) in enumerate((("III", (1, 2, 3)), ("IV", (4, 5, 6)), ("V", (7, 8, 9)))):
        marks = load_paper_table(3 + n)["unique"].astype(bool).to_numpy()
        for m, k in enumerate(NOISE_LEVELS):
            add(table, f"+-{k}", t, k, noise[table][m], [marks[m]] * 3, table != "V")
    for t in TABLE_II_TRIPLETS:
        label = ",".join(map(str, t))
        printed = table_two[table_two["triplet"] == label][list(names)].astype(float).to_numpy()
        order = np.argsort(np.linalg.norm(printed - truth, axis=1))
        i = index[(t, 1.5)]
        roots = result.invariants[i][~np.isnan(result.invariants[i][:, 0])]
        own = np.argmin(np.linalg.norm(roots - truth, axis=1)) if len(roots) else None
        spurious = [r for j, r in enumerate(roots) if j != own]
        for rank, p in enumerate(printed[order], start=1):
            if rank == 1:
                values = closest[i]
            elif spurious:
                values = min(spurious, key=lambda r: np.linalg.norm(r - p))
            else:
                values = np.full(3, np.nan)
            add("II", label, t, 1.5, p, [len(printed) == 1] * 3, False, rank, values)
    return pd.DataFrame.from_records(records)


def rig_overrides(best) -> dict:
    """The labelled rig's overrides of the first guess (``data/rig/parameters.json``) that make
    the fitted rig: centre, radius, the circle's tilt (its normal is the cameras' up), the
    steps as seen from the object, the focal length at which a 50 cm object fills the image.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import rig_views
    >>> best = load_fit().iloc[0]
    >>> views = rig_views(**rig_overrides(best))
    >>> theta = _x(best)[:10]
    >>> bool(np.allclose(views, exact_views(theta, int(best["direction"])), atol=1e-6))
    True
    """
    theta = _x(best)[:10]
    n, _, _ = _frame(theta)
    steps = _steps(theta)
    return {"target_cm": [round(float(v), 6) for v in theta[:3]],
            "radius_cm": round(float(theta[3]), 6), "elevation_deg": 0.0,
            "tilt_deg": round(float(theta[4]), 6), "tilt_azimuth_deg": round(float(theta[5]), 6),
            "first_azimuth_deg": round(float(theta[6]), 6),
            "azimuth_steps_deg": [round(float(s), 6) for s in steps],
            "direction": int(best["direction"]), "up": [float(v) for v in n],
            "focal_px": round(float(_IMAGE_PX * theta[3] / _OBJECT_CM), 6)}


def pattern_table(best) -> pd.DataFrame:
    """The fitted pattern in pixels per unit of k at the fit's image scale (a 50 cm object
    across the image): one row per point, its x and y offsets.  At image scale ``fill`` the
    same invariants take ``fill`` times these offsets (:func:`fit_summary` gives the largest
    ``fill`` at which U(-1, 1) could have drawn them).

    Examples
    --------
    >>> pattern_table(load_fit().iloc[0]).columns.tolist()
    ['point', 'x_px', 'y_px']
    """
    pattern = np.asarray(best["pattern"], float).reshape(6, 2)
    return pd.DataFrame({"point": np.arange(1, 7), "x_px": pattern[:, 0], "y_px": pattern[:, 1]})


def fit_summary(best, predicted=None) -> dict:
    """What the fit reaches, in numbers: the fitted entries' residuals beside the printed
    rounding (``rms_over_rounding``, to two digits), the pattern's size with the image scale
    at which U(-1, 1) could have drawn it, the bounds of the text the rig sits on
    (:func:`on_bounds`), how far its points reach in the 512 px image and whether the rig keeps
    the text's constraints (every bound, and the points inside the image).  What the fit
    predicts for the entries it never saw: :func:`held_out_verdicts`.

    Examples
    --------
    >>> s = fit_summary(load_fit().iloc[0])
    >>> sorted(s)[:3]
    ['fill_for_unit_uniform', 'fitted_entries', 'held_out_entries']
    >>> s["on_bounds"]
    'radius_cm on its lower bound, 50 cm; step_a_deg, step_b_deg, step_c_deg on their upper bound, 13 degrees'
    >>> s["largest_pixel_px"], s["image_px"], s["inside_the_text_constraints"]
    (534.6, 512, False)
    """
    predicted = predictions(best) if predicted is None else predicted
    fitted = predicted[predicted["fitted"]].drop_duplicates(["table", "row", "invariant"])
    fitted = fitted[~((fitted["table"] == "I") & fitted["row"].isin(["1,2,3", "4,5,6"]))]
    held = predicted[~predicted["fitted"]]
    largest = float(np.max(np.abs(np.asarray(best["pattern"], float))))
    rms = float(np.sqrt(np.mean(fitted["difference"] ** 2)))
    views = exact_views(_x(best)[:10], int(best["direction"]))
    reach = float(np.nanmax(np.abs(views - _IMAGE_PX / 2))) + _IMAGE_PX / 2
    return {"parameters": len(PARAMETERS) + _PATTERN, "fitted_entries": int(len(fitted)),
            "rms_residual": rms,
            "largest_residual": float(np.max(np.abs(fitted["difference"]))),
            "printed_rounding": PRINTED_ROUNDING,
            "rms_over_rounding": int(significant(rms / PRINTED_ROUNDING)),
            "largest_pattern_px": largest, "fill_for_unit_uniform": min(1.0, 1.0 / largest),
            "held_out_entries": int(len(held)),
            "held_out_median_abs_difference": float(np.nanmedian(np.abs(held["difference"]))),
            "on_bounds": _bounds_words(on_bounds(best)),
            "largest_pixel_px": float(significant(reach, 4)), "image_px": _IMAGE_PX,
            "inside_the_text_constraints": bool(np.all(np.isfinite(views))
                                                and _overflow(views).max() == 0)}


def _bounds_words(bounds):
    """``on_bounds``'s answer in words, parameters grouped by bound."""
    groups = {}
    for name, side in bounds.items():
        i = PARAMETERS.index(name)
        value = (_LOW if side == "low" else _HIGH)[i]
        unit = "cm" if name.endswith("_cm") else "degrees"
        groups.setdefault((side, f"{value:g} {unit}"), []).append(name)
    return "; ".join(f"{', '.join(names)} on {'its' if len(names) == 1 else 'their'} "
                     f"{'lower' if side == 'low' else 'upper'} bound, {value}"
                     for (side, value), names in groups.items()) or "none"


def fit_summary_table(best, predicted=None) -> pd.Series:
    """:func:`fit_summary` as the digits it determines: a value to two significant digits, the
    largest pixel coordinate to four, counts, words and flags as they are.

    Examples
    --------
    >>> table = fit_summary_table(load_fit().iloc[0])
    >>> table[["rms_residual", "rms_over_rounding", "largest_pixel_px"]].tolist()
    ['0.00045', '890', '534.6']
    """
    summary = fit_summary(best, predicted)
    return pd.Series({k: (f"{v:.4g}" if k == "largest_pixel_px" else f"{v:.2g}"
                          if isinstance(v, float) else str(v)) for k, v in summary.items()},
                     name="value")


def _records(table):
    return [{k: (v if isinstance(v, (list, str)) else int(v) if k == "direction" else float(v))
             for k, v in row.items() if k in (*PARAMETERS, "pattern", "direction", "cost",
                                               "start_cost", "bounds")}
            for _, row in table.iterrows()]


def write_fit(settings=None, fit_path=FIT_FILE, profiles_path=PROFILES_FILE, progress=None,
              report=None, rounds=CONVERGE_ROUNDS):
    """Run :func:`fit` under the text's bounds and take its best to convergence
    (:func:`converge`); run :func:`fit` again under :data:`RELAXED_BOUNDS` with that optimum
    among its starts and take its best to convergence too.  Write the optima (both sets of
    bounds, the converged ones first) and each convergence history to
    ``data/rig/forensic_fit.json``, and the converged text optimum's profiles beside it.
    ``progress`` wraps each fit's starts (as :func:`fit`'s), ``report`` receives each round of
    the convergence.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> write_fit({"samples": 8, "starts": 1, "max_nfev": 1}, folder / "fit.json",
    ...           folder / "profiles.csv", rounds=1)                 # doctest: +SKIP
    """
    settings = {**FIT_SETTINGS, **(settings or {})}
    say = (lambda record: None) if report is None else report
    optima, convergence = [], {}
    text_best = None
    for name, bounds in (("text", (_LOW, _HIGH)), ("relaxed", RELAXED_BOUNDS)):
        starts = [] if text_best is None else [text_best]
        table = fit(**settings, bounds=bounds, extra_starts=starts, progress=progress)
        best, profile, history = converge(table.iloc[0], bounds=bounds, rounds=rounds,
                                          progress=lambda h, n=name: say({"bounds": n, **h}))
        optima += _records(pd.concat([best.to_frame().T, table]).assign(bounds=name))
        convergence[name] = {"converged": bool(best["converged"]),
                             "rounds": int(best["rounds"]),
                             "history": history.to_dict("records")}
        if name == "text":
            text_best, text_profile = best, profile
    pathlib.Path(fit_path).write_text(json.dumps(
        {"settings": settings, "converged_margin": CONVERGED_MARGIN, "convergence": convergence,
         "optima": optima}, indent=1) + "\n")
    text_profile.drop(columns="x").to_csv(profiles_path, index=False, float_format="%.6g",
                                          lineterminator="\n")


def load_convergence(path=FIT_FILE) -> dict:
    """The convergence histories of :func:`write_fit`, by bounds ("text", "relaxed").

    Examples
    --------
    >>> sorted(load_convergence())
    ['relaxed', 'text']
    """
    return json.loads(pathlib.Path(path).read_text())["convergence"]


def load_fit(path=FIT_FILE, bounds="text") -> pd.DataFrame:
    """The committed optima of :func:`write_fit` under ``bounds`` ("text" or "relaxed"), best
    first.

    Examples
    --------
    >>> table = load_fit()
    >>> bool(table["cost"].is_monotonic_increasing), len(table.iloc[0]["pattern"])
    (True, 12)
    """
    optima = pd.DataFrame.from_records(json.loads(pathlib.Path(path).read_text())["optima"])
    return optima[optima["bounds"] == bounds].sort_values("cost", ignore_index=True)


def load_profiles(path=PROFILES_FILE) -> pd.DataFrame:
    """The committed profiles of :func:`write_fit`.

    Examples
    --------
    >>> sorted(load_profiles()["parameter"].unique()) == sorted(PARAMETERS)
    True
    """
    return pd.read_csv(path)


def main(argv=None) -> int:
    """``python -m sixpoint.study.simulated.fit.forensic [--samples N] [--starts K]``: the fit,
    its relaxed check, their convergence and the profiles, written to ``data/rig/`` (about 25
    minutes on one core).

    Examples
    --------
    >>> main(["--samples", "0"])
    Traceback (most recent call last):
    SystemExit: --samples and --starts must be at least 1
    """
    import argparse

    from tqdm.auto import tqdm
    parser = argparse.ArgumentParser(prog="python -m sixpoint.study.simulated.fit.forensic",
                                     description="The rig and the pattern fitted together.")
    parser.add_argument("--samples", type=int, default=FIT_SETTINGS["samples"])
    parser.add_argument("--starts", type=int, default=FIT_SETTINGS["starts"])
    args = parser.parse_args(argv)
    if args.samples < 1 or args.starts < 1:
        raise SystemExit("--samples and --starts must be at least 1")
    write_fit({"samples": args.samples, "starts": args.starts},
              progress=lambda plan: tqdm(plan, desc="starts refined", file=sys.stderr),
              report=lambda record: tqdm.write(str(record), file=sys.stderr))
    print(f"wrote {FIT_FILE} and {PROFILES_FILE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())


def what_was_checked(best) -> dict:
    """What the fit's optimum ``best`` does with the text's in-image constraint, and how its
    residuals compare with the printed deviations: the cost, the part of it that is the
    penalty for points outside the image, the largest pixel coordinate (the image is 512 px),
    and the fitted values' rms residual as a share of the rms of their printed deviations from
    the truth.

    Examples
    --------
    >>> checked = what_was_checked(load_fit().iloc[0])
    >>> bool(checked["largest pixel coordinate"] > _IMAGE_PX), bool(checked["overflow penalty"] > 0)
    (True, True)
    """
    x, direction = _x(best), int(best["direction"])
    r = residuals(x, direction)
    views = exact_views(x[:10], direction)
    deviations = printed_fitted() - ground_truth()
    return {"cost": float(np.sum(r ** 2)), "overflow penalty": float(np.sum(r[51:] ** 2)),
            "largest pixel coordinate": float(np.nanmax(views)),
            "smallest pixel coordinate": float(np.nanmin(views)),
            "rms residual": float(np.sqrt(np.mean(r[:51] ** 2))) * _UNIT,
            "rms printed deviation": float(np.sqrt(np.mean(deviations ** 2))),
            "residual share of the deviations": float(np.sqrt(np.mean(r[:51] ** 2)) * _UNIT
                                                      / np.sqrt(np.mean(deviations ** 2)))}


#: The predictions that need no fit, beside each held-out group of :func:`held_out_verdicts`.
BASELINES = {
    "V": ("the truth", "Table IV's printed value at the same level"),
    "II": "Table I's printed row 4,5,6 (fitted; it shares two views with each triplet)",
    "spurious": "no prediction",
    "counts": "one real root (as Table I marks 4,5,6)",
    "asterisks": "no asterisk",
}
#: The held-out groups of :func:`held_out_verdicts`, in order.
HELD_OUT_GROUPS = ("Table V, every value", "Table II, the true roots (4,6,7 5,6,7 4,5,7)",
                   "Table II, the spurious roots", "Table II, the number of real roots",
                   "asterisks of Tables I, III, IV", "asterisks of Table V")
#: The groups whose values are judged against a tolerance (the others by a relative or an
#: exact rule that no tolerance moves).
VALUE_GROUPS = HELD_OUT_GROUPS[:2]
#: A spurious root agrees when every component lies within this share of the printed one.
SPURIOUS_SHARE = 0.1
#: Random patterns drawn for the no-fit baseline of :func:`held_out_verdicts`.
RANDOM_DRAWS = 999


def _printed_held_out():
    """What the held-out groups compare with, as arrays: Table V (6, 3), Table II's true roots
    (3, 3) and its spurious roots (4, 3) with their triplets, its root counts (4,), the printed
    asterisks of Tables I, III, IV (18,) and V (6,), and the rows each group reads."""
    truth = ground_truth()
    one, noise = _printed()
    two = load_paper_table(2)
    names = ["alpha", "beta", "gamma"]
    true, spurious, spurious_of, counts = [], [], [], []
    for t in TABLE_II_TRIPLETS:
        label = ",".join(map(str, t))
        printed = two[two["triplet"] == label][names].astype(float).to_numpy()
        printed = printed[np.argsort(np.linalg.norm(printed - truth, axis=1), kind="stable")]
        counts.append(len(printed))
        if t != (4, 5, 6):
            true.append(printed[0])
        spurious += list(printed[1:])
        spurious_of += [t] * (len(printed) - 1)
    marks_one = load_paper_table(1).iloc[:len(TABLE_I_TRIPLETS)]["unique_alpha"].astype(bool)
    stars = [bool(m) for t, m in zip(TABLE_I_TRIPLETS, marks_one) if t != (1, 3, 5)]
    stars += [bool(m) for n in (3, 4) for m in load_paper_table(n)["unique"]]
    return {"V": noise["V"], "true": np.array(true), "spurious": np.array(spurious),
            "spurious_of": spurious_of, "counts": np.array(counts),
            "stars": np.array(stars), "stars_V": load_paper_table(5)["unique"].to_numpy(bool)}


def held_out_hits(best, patterns=None, tolerance=None) -> dict:
    """Which held-out entries the fitted rig of ``best`` predicts with each of ``patterns``
    (N, 6, 2; default the fitted pattern, N = 1), by the rules of :func:`held_out_verdicts`:
    group name (:data:`HELD_OUT_GROUPS`) -> hits (N, entries), and ``"errors"`` -> the value
    groups' absolute errors (N, entries) with ``"relative"`` the spurious roots' (N, 12).
    ``tolerance`` defaults to the fit's largest residual on the fitted values.

    Examples
    --------
    >>> best = load_fit().iloc[0]
    >>> hits = held_out_hits(best)
    >>> [int(hits[g].sum()) for g in HELD_OUT_GROUPS]
    [3, 9, 0, 2, 12, 6]
    """
    theta, fitted = _split(_x(best))
    patterns = fitted[None] if patterns is None else np.asarray(patterns, float)
    if patterns.ndim != 3 or patterns.shape[1:] != (6, 2):
        raise ValueError(f"`patterns` must have shape (N, 6, 2), got {patterns.shape}")
    if tolerance is None:
        tolerance = max(PRINTED_ROUNDING, fit_summary(best)["largest_residual"])
    views = exact_views(theta, int(best["direction"]))
    rows = _fitted_list() + _held_out_list()
    index = {(t, k): i for i, (_, _, t, k) in enumerate(rows)}
    result = solve_three_views_batch(_problems(views, patterns, rows).reshape((-1, 3, 6, 2)))
    n, truth = len(patterns), ground_truth()
    closest = result.closest(truth).reshape(n, len(rows), 3)
    roots = result.invariants.reshape(n, len(rows), 3, 3)
    counts = result.counts.reshape(n, len(rows))
    printed = _printed_held_out()
    five = closest[:, [index[((7, 8, 9), k)] for k in NOISE_LEVELS]]
    errors_v = np.abs(five - printed["V"]).reshape(n, -1)
    true_rows = [index[(t, 1.5)] for t in TABLE_II_TRIPLETS if t != (4, 5, 6)]
    errors_ii = np.abs(closest[:, true_rows] - printed["true"]).reshape(n, -1)
    # a predicted spurious root: a real root other than the one closest to the truth, the
    # nearest of them to the printed root
    relative = []
    for p, t in zip(printed["spurious"], printed["spurious_of"]):
        candidates = roots[:, index[(t, 1.5)]]                                # (N, 3, 3)
        distance = np.linalg.norm(candidates - truth, axis=-1)
        distance = np.where(np.isnan(distance), np.inf, distance)
        own = np.argmin(distance, axis=1)
        to_p = np.linalg.norm(candidates - p, axis=-1)
        to_p = np.where(np.isnan(to_p) | (np.arange(3) == own[:, None]), np.inf, to_p)
        pick = np.take_along_axis(candidates, np.argmin(to_p, axis=1)[:, None, None], 1)[:, 0]
        pick = np.where(np.isfinite(np.min(to_p, axis=1))[:, None], pick, np.nan)
        relative.append(np.abs(pick - p) / np.abs(p))
    relative = np.nan_to_num(np.concatenate(relative, axis=1), nan=np.inf)
    unique = counts == 1
    stars = [index[(t, 1.5)] for t in TABLE_I_TRIPLETS if t != (1, 3, 5)]
    stars += [index[(t, k)] for t in ((1, 2, 3), (4, 5, 6)) for k in NOISE_LEVELS]
    return {HELD_OUT_GROUPS[0]: errors_v <= tolerance,
            HELD_OUT_GROUPS[1]: errors_ii <= tolerance,
            HELD_OUT_GROUPS[2]: relative <= SPURIOUS_SHARE,
            HELD_OUT_GROUPS[3]: counts[:, [index[(t, 1.5)] for t in TABLE_II_TRIPLETS]]
            == printed["counts"],
            HELD_OUT_GROUPS[4]: unique[:, stars] == printed["stars"],
            HELD_OUT_GROUPS[5]: unique[:, [index[((7, 8, 9), k)] for k in NOISE_LEVELS]]
            == printed["stars_V"],
            "errors": {HELD_OUT_GROUPS[0]: errors_v, HELD_OUT_GROUPS[1]: errors_ii},
            "relative": relative}


def random_patterns(best, draws=RANDOM_DRAWS, rng=0) -> np.ndarray:
    """``draws`` patterns (draws, 6, 2) in random directions, each the size (Frobenius norm) of
    the fitted pattern of ``best``: the baseline that keeps the fitted rig and fits no pattern.

    Examples
    --------
    >>> best = load_fit().iloc[0]
    >>> drawn = random_patterns(best, draws=3)
    >>> drawn.shape, bool(np.allclose(np.linalg.norm(drawn, axis=(1, 2)),
    ...                               np.linalg.norm(best["pattern"])))
    ((3, 6, 2), True)
    """
    if int(draws) < 1:
        raise ValueError(f"`draws` must be at least 1, got {draws}")
    drawn = np.random.default_rng(rng).standard_normal((int(draws), 6, 2))
    size = np.linalg.norm(np.asarray(best["pattern"], float))
    return drawn * (size / np.linalg.norm(drawn, axis=(1, 2), keepdims=True))


def _baseline_hits(tolerance):
    """The printed or fixed baselines' hits (:data:`BASELINES`), group -> (names, hits)."""
    truth = ground_truth()
    one, noise = _printed()
    printed = _printed_held_out()
    v = {BASELINES["V"][0]: (np.abs(printed["V"] - truth) <= tolerance).ravel(),
         BASELINES["V"][1]: (np.abs(printed["V"] - noise["IV"]) <= tolerance).ravel()}
    most = max(int(h.sum()) for h in v.values())
    names = [name for name, h in v.items() if int(h.sum()) == most]
    return {HELD_OUT_GROUPS[0]: (" or ".join(names), v[names[0]]),
            HELD_OUT_GROUPS[1]: (BASELINES["II"],
                                 (np.abs(printed["true"] - one["4,5,6"]) <= tolerance).ravel()),
            HELD_OUT_GROUPS[2]: (BASELINES["spurious"], np.zeros(3 * len(printed["spurious"]),
                                                                 bool)),
            HELD_OUT_GROUPS[3]: (BASELINES["counts"], printed["counts"] == 1),
            HELD_OUT_GROUPS[4]: (BASELINES["asterisks"], ~printed["stars"]),
            HELD_OUT_GROUPS[5]: (BASELINES["asterisks"], ~printed["stars_V"])}


def _of(hits):
    return f"{int(np.sum(hits))} of {int(np.size(hits))}"


def held_out_verdicts(best, draws=RANDOM_DRAWS, rng=0) -> pd.DataFrame:
    """What the fit ``best`` predicts for what it never saw, group by group, as hits and
    misses, each beside two baselines that fit no pattern, judged by the same rule.

    A value (Table V, Table II's true roots) is a hit when it lies within the fit's largest
    residual on the fitted values of the printed one (``agree``, ``miss``), or within its rms
    residual (the columns ``... at the rms``).  A spurious root is a hit when every component
    lies within 10 % of the printed one, an asterisk or a root count when it is the same.
    ``median error`` is the group's median absolute error, ``error / rms`` the same over the
    fit's rms residual on the values it saw.

    The baselines: first a printed or fixed prediction (:data:`BASELINES`): for Table II's true
    roots Table I's printed row 4,5,6, a fitted triplet that shares two views with each; for
    Table V the better of the truth and Table IV's printed value at the same level (both named
    when they tie); one real root for the counts; no asterisk; no prediction of a spurious root.
    Then ``draws`` random patterns of the fitted pattern's size on the fitted rig
    (:func:`random_patterns`): ``random median`` hits, ``random as many`` the draws with at
    least the fit's hits, and ``p random`` = (that + 1) / (draws + 1), the share of random
    patterns doing as well as the fit.  ``fit beats baseline`` is True when the fit has more
    hits than the printed or fixed baseline.

    Examples
    --------
    >>> table = held_out_verdicts(load_fit().iloc[0], draws=19)
    >>> table.columns.tolist()[:6]
    ['held out', 'rule', 'agree', 'miss', 'baseline', 'baseline agrees']
    >>> table.set_index("held out")["fit beats baseline"].tolist()
    [True, True, False, False, False, False]
    """
    summary = fit_summary(best)
    rms, largest = summary["rms_residual"], max(PRINTED_ROUNDING, summary["largest_residual"])
    drawn = random_patterns(best, draws, rng)
    fit, random = held_out_hits(best, tolerance=largest), held_out_hits(best, drawn, largest)
    fit_rms, random_rms = held_out_hits(best, tolerance=rms), held_out_hits(best, drawn, rms)
    base, base_rms = _baseline_hits(largest), _baseline_hits(rms)
    records = []
    for group in HELD_OUT_GROUPS:
        hits, others = fit[group][0], random[group].sum(axis=1)
        as_many = int(np.sum(others >= hits.sum()))
        value = group in VALUE_GROUPS
        rule = (f"within {largest:.1e}" if value else
                f"within {100 * SPURIOUS_SHARE:.0f} %" if group == HELD_OUT_GROUPS[2] else "the same")
        error = (float(np.median(fit["errors"][group])) if value else np.nan)
        record = {"held out": group, "rule": rule, "agree": _of(hits), "miss": _of(~hits),
                  "baseline": base[group][0], "baseline agrees": _of(base[group][1]),
                  "random median": float(np.median(others)),
                  "random as many": f"{as_many} of {len(drawn)}",
                  "p random": (as_many + 1) / (len(drawn) + 1),
                  "fit beats baseline": bool(hits.sum() > base[group][1].sum()),
                  "median error": float(significant(error)) if value else np.nan,
                  "error / rms": float(significant(error / rms)) if value else np.nan,
                  "rule at the rms": f"within {rms:.1e}" if value else "",
                  "agree at the rms": _of(fit_rms[group][0]) if value else "",
                  "baseline agrees at the rms": _of(base_rms[group][1]) if value else "",
                  "p random at the rms":
                      (int(np.sum(random_rms[group].sum(axis=1) >= fit_rms[group][0].sum()))
                       + 1) / (len(drawn) + 1) if value else np.nan}
        records.append(record)
    return pd.DataFrame.from_records(records)
