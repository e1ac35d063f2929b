"""The rig's camera centres fitted to the paper's own roots (Table II) and uniqueness facts.

Image invariants are preserved by any homography of the image, so noise-free only the camera
*centres* relative to the six points enter the fingerprints (focal length and orientation do
not).  The text constrains the centres: nine positions on one arc about the calibration object,
"spaced at 10 degree intervals", the intervals among views 1-3 slightly bigger than among 4-6
and those bigger than among 7-9.  The parameters (:data:`PARAMETERS`) are the arc's centre
(``target``), radius, elevation, first azimuth and direction, and the three groups' steps
(sorted, so that ``s1 >= s2 >= s3``; the steps between groups are the means of their
neighbours), with bounds (:data:`BOUNDS`) that keep "about 10 degrees" to 7-13 degrees.

:func:`residuals` compares a rig with

* Table II's four printed spurious roots (triplets 4,6,7 and 5,6,7), component by component on
  an ``asinh`` scale (linear near 0, logarithmic for the large ones);
* the ten uniqueness facts of :data:`sixpoint.study.paper_tables.UNIQUE`, as a hinge on a signed
  margin: the spurious pair's imaginary part (positive: one real root) or minus half their
  distance (negative: three real roots), so that the fit can move across the double root;
  each fact weighed by the printed marks it governs
  (:func:`sixpoint.study.paper_tables.governed_entries`: {7,8,9} multiple states six rows of
  Table V, a Table I row one);

and the fit adds the text's "object in front of the camera": the six points inside the 512 px
image when a 50 cm object at the arc's radius fills it (:func:`in_image_overflow`).

:func:`fit` scores many rigs drawn within the bounds and refines the best with
:func:`scipy.optimize.least_squares`, each direction of the arc; :func:`profiles` re-fits with
one parameter held at a time.
"""

from __future__ import annotations

import functools
import json
import pathlib
import sys

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from ....kernel import invariants_of_points, kernel_layout, solve_kernel
from ..rig import interval_steps
from ...paper_tables import (DATA_DIR, SPURIOUS_TRIPLETS, UNIQUE, governed_entries,
                            ground_truth, paper_points, printed_spurious)

__all__ = ["PARAMETERS", "BOUNDS", "MARGIN", "UNIQUENESS_WEIGHT", "centres",
           "residuals", "fit", "profiles", "describe", "rig_overrides", "spurious_table",
           "RELAXED_BOUNDS", "FIT_FILE", "PROFILES_FILE", "FIT_SETTINGS", "write_fit", "load_fit", "load_profiles",
           "identifiability", "seen_from_the_object", "focal_range", "in_image_overflow", "IN_IMAGE_WEIGHT", "PROFILE_STEPS", "improved_profiles", "refine_committed", "main"]

#: The fitted parameters, in order.
PARAMETERS = ("target_x_cm", "target_y_cm", "target_z_cm", "radius_cm", "elevation_deg",
              "first_azimuth_deg", "step_a_deg", "step_b_deg", "step_c_deg")
#: Their bounds: the arc's centre within 15 cm of the six points' box, a radius from 50 cm (a
#: camera outside a 50 cm object about the arc's centre) to 6 m, an elevation of -30 to 80
#: degrees, the azimuth on the whole circle, and three "about 10 degree" steps between 7 and 13
#: degrees, the largest taken by views 1-3 and the smallest by views 7-9.
BOUNDS = (np.array([-16.5, -15.0, -15.0, 50.0, -30.0, -180.0, 7.0, 7.0, 7.0]),
          np.array([27.0, 34.5, 29.0, 600.0, 80.0, 180.0, 13.0, 13.0, 13.0]))
#: The bounds with the text's constraints relaxed, to see which of them bind: the arc's centre
#: within 30 cm of the box, a radius from 40 cm, an elevation of -80 to 80 degrees, steps of 4
#: to 16 degrees.
RELAXED_BOUNDS = (np.array([-31.5, -30.0, -30.0, 40.0, -80.0, -180.0, 4.0, 4.0, 4.0]),
                  np.array([42.0, 49.5, 44.0, 600.0, 80.0, 180.0, 16.0, 16.0, 16.0]))
#: The uniqueness hinge's margin, in the signed margin's units (asinh of invariants): a
#: triplet counts as agreeing once it is this far on the right side of the double root.
MARGIN = 0.05
#: Weight of each printed uniqueness mark against a spurious-root component; a fact's residual
#: is weighed by this times the square root of the marks it governs (so that its square counts
#: once per mark).
UNIQUENESS_WEIGHT = 3.0
#: Weight of each view's in-image residual (:func:`in_image_overflow`): the six points lie in
#: the 512 px image when the calibration object fills it.
IN_IMAGE_WEIGHT = 10.0
_TRIPLETS = tuple(UNIQUE)
_HINGE_WEIGHTS = UNIQUENESS_WEIGHT * np.sqrt([governed_entries()[t] for t in _TRIPLETS])


def _steps(theta):
    """The eight azimuth steps (..., 8) of the three step parameters (:func:`.rig.interval_steps`)."""
    return interval_steps(theta[..., 6:9])


def centres(theta, direction=1) -> np.ndarray:
    """Camera centres (..., 9, 3) of parameters ``theta`` (..., 9) (:data:`PARAMETERS`).

    Examples
    --------
    >>> theta = np.array([3.0, 9.0, 7.0, 100.0, 0.0, 0.0, 10.0, 10.0, 10.0])
    >>> np.round(centres(theta)[[0, 1], :2], 2).tolist()
    [[103.0, 9.0], [101.48, 26.36]]
    """
    theta = np.asarray(theta, float)
    azimuth = np.radians(theta[..., 5, None] + direction * np.concatenate(
        [np.zeros(theta.shape[:-1] + (1,)), np.cumsum(_steps(theta), axis=-1)], axis=-1))
    elevation = np.radians(theta[..., 4, None])
    radius = theta[..., 3, None]
    offset = np.stack([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
                       np.broadcast_to(np.sin(elevation), azimuth.shape)], axis=-1)
    return theta[..., None, :3] + radius[..., None] * offset


@functools.cache
def _targets():
    printed = printed_spurious()
    return np.arcsinh(np.stack([printed[t] for t in SPURIOUS_TRIPLETS]))        # (2, 2, 3)


def _fingerprints(views_batch):
    """Per rig (M, 9, 6, 2): the spurious roots' invariants (M, 2, 2, 3) on the asinh scale
    (real parts), the signed margins (M, 10) and whether each triplet has one real root."""
    views_batch = np.asarray(views_batch, float)
    M = len(views_batch)
    problems = np.stack([views_batch[:, [v - 1 for v in t]] for t in _TRIPLETS], axis=1)
    out = solve_kernel(kernel_layout(problems.reshape(-1, 3, 6, 2)), complex_roots=True)
    invariants = np.moveaxis(invariants_of_points(out["points"]), -1, 0)      # (N, 3 comp, 3)
    invariants = np.swapaxes(invariants, 1, 2)                                # (N, root, comp)
    real = out["is_real"].T                                                  # (N, 3)
    truth = ground_truth()
    distance = np.linalg.norm(np.where(np.isfinite(invariants), invariants.real, 1e9) - truth,
                              axis=-1)
    order = np.argsort(distance, axis=1)                                       # true root first
    others = np.take_along_axis(invariants, order[:, 1:, None], axis=1)      # (N, 2, 3)
    others_real = np.take_along_axis(real, order[:, 1:], axis=1)
    scaled = np.arcsinh(others.real)
    pair_complex = ~others_real.all(axis=1)
    imaginary = np.linalg.norm(np.arcsinh(np.abs(others.imag[:, 0])), axis=-1)
    separation = np.linalg.norm(scaled[:, 0] - scaled[:, 1], axis=-1) / 2
    margin = np.where(pair_complex, imaginary, -separation)
    margin = np.where(out["degenerate"], np.nan, margin).reshape(M, len(_TRIPLETS))
    index = [_TRIPLETS.index(t) for t in SPURIOUS_TRIPLETS]
    spurious = scaled.reshape(M, len(_TRIPLETS), 2, 3)[:, index]
    return spurious, margin


def residuals(views_batch) -> np.ndarray:
    """Residuals (M, 22) of rigs given by their exact views (M, 9, 6, 2): Table II's spurious
    roots (12, asinh scale, the better pairing of computed and printed roots per triplet) and the
    ten uniqueness hinges (weighted by :data:`UNIQUENESS_WEIGHT` and the marks each governs).

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import rig_views
    >>> residuals(rig_views()[None]).shape
    (1, 22)
    """
    spurious, margin = _fingerprints(views_batch)
    target = _targets()                                                      # (2, 2, 3)
    straight = spurious - target
    swapped = spurious[:, :, ::-1] - target
    better = np.where((np.sum(straight ** 2, axis=(2, 3)) <= np.sum(swapped ** 2, axis=(2, 3)))
                      [:, :, None, None], straight, swapped)
    unique = np.array([UNIQUE[t] for t in _TRIPLETS])
    hinge = np.where(unique, np.maximum(0.0, MARGIN - margin), np.maximum(0.0, margin + MARGIN))
    out = np.concatenate([better.reshape(len(better), -1), _HINGE_WEIGHTS * hinge], axis=1)
    return np.where(np.isfinite(out), out, 1e3)


def _look_at_views(thetas, direction, focal=1000.0):
    """Views (M, 9, 6, 2) of rigs ``thetas`` (M, 9), each camera looking at the arc's centre with
    the image's y axis down and focal length ``focal`` (scalar or (M,)); noise-free invariants
    depend on the centres only.  A point behind a camera gets NaN."""
    thetas = np.asarray(thetas, float)
    focal = np.broadcast_to(np.asarray(focal, float), thetas.shape[:1])[:, None, None, None]
    c = centres(thetas, direction)                                         # (M, 9, 3)
    forward = thetas[:, None, :3] - c
    forward /= np.linalg.norm(forward, axis=-1, keepdims=True)
    right = np.cross(forward, np.array([0.0, 0.0, 1.0]))
    right /= np.linalg.norm(right, axis=-1, keepdims=True)
    down = np.cross(forward, right)
    relative = paper_points()[None, None] - c[:, :, None]                  # (M, 9, 6, 3)
    depth = np.einsum("mvpk,mvk->mvp", relative, forward)
    depth = np.where(depth > 0, depth, np.nan)
    x = np.einsum("mvpk,mvk->mvp", relative, right) / depth
    y = np.einsum("mvpk,mvk->mvp", relative, down) / depth
    return 256.0 + focal * np.stack([x, y], axis=-1)


def in_image_overflow(thetas, direction=1) -> np.ndarray:
    """Per rig (M, 9) and view, how far (in image widths) the six points fall outside the
    512 px image when a 50 cm object at the arc's radius fills it (0: all inside; 1 for a point
    behind the camera).

    Examples
    --------
    >>> theta = np.array([3.0, 9.0, 7.0, 100.0, 20.0, -40.0, 10.0, 10.0, 9.5])
    >>> float(in_image_overflow(theta[None]).max())
    0.0
    """
    thetas = np.asarray(thetas, float)
    pixels = _look_at_views(thetas, direction, focal=512 * thetas[:, 3] / 50.0)
    outside = np.maximum(0.0, np.abs(pixels - 256.0) - 256.0) / 512.0
    return np.where(np.isnan(outside), 1.0, outside).max(axis=(2, 3))


def _batch_residuals(thetas, direction):
    thetas = np.asarray(thetas, float)
    return np.concatenate([residuals(_look_at_views(thetas, direction)),
                           IN_IMAGE_WEIGHT * in_image_overflow(thetas, direction)], axis=1)


def _solve(start, direction, fixed=None, max_nfev=200, bounds=BOUNDS):
    """One least-squares fit from ``start``; ``fixed`` = (index, value) holds one parameter."""
    lower, upper = bounds
    free = np.ones(len(PARAMETERS), bool)
    if fixed is not None:
        free[fixed[0]] = False
    def full(x):
        theta = np.array(start, float)
        theta[free] = x
        if fixed is not None:
            theta[fixed[0]] = fixed[1]
        return theta

    def fun(x):
        return _batch_residuals([full(x)], direction)[0]

    def jac(x):
        h = 1e-6 * np.maximum(1.0, np.abs(x))
        thetas = [full(x)] + [full(x + h[j] * np.eye(len(x))[j]) for j in range(len(x))]
        r = _batch_residuals(thetas, direction)
        return ((r[1:] - r[0]) / h[:, None]).T

    x0 = np.clip(np.asarray(start, float)[free], lower[free], upper[free])
    result = least_squares(fun, x0, jac=jac, bounds=(lower[free], upper[free]), method="trf",
                           max_nfev=max_nfev, x_scale="jac")
    return full(result.x), float(2 * result.cost)


def fit(samples=20000, starts=12, rng=0, directions=(1, -1), max_nfev=200,
        bounds=BOUNDS) -> pd.DataFrame:
    """Least-squares fits of the rig: ``samples`` rigs drawn uniformly within ``bounds`` for
    each direction are scored in batches, and the ``starts`` best of each direction are
    refined by :func:`scipy.optimize.least_squares`.  One row per refined fit (parameters,
    ``direction``, ``cost`` the sum of squared residuals, ``unique_mismatches``), best first.

    Examples
    --------
    >>> table = fit(samples=50, starts=1, directions=(1,), max_nfev=3)
    >>> table.columns.tolist()[-3:]
    ['direction', 'cost', 'unique_mismatches']
    """
    generator = np.random.default_rng(rng)
    lower, upper = bounds
    records = []
    for direction in directions:
        thetas = generator.uniform(lower, upper, (samples, len(PARAMETERS)))
        cost = np.concatenate([np.sum(_batch_residuals(chunk, direction) ** 2, axis=1)
                               for chunk in np.array_split(thetas, max(1, samples // 2000))])
        for start in thetas[np.argsort(cost, kind="stable")[:starts]]:
            theta, cost = _solve(start, direction, max_nfev=max_nfev, bounds=bounds)
            records.append(_fit_row(theta, direction, cost))
    table = pd.DataFrame.from_records(records)
    return table.sort_values("cost", kind="stable", ignore_index=True)


def _fit_row(theta, direction, cost):
    """One fit as a record: the parameters, direction, cost and mismatched uniqueness facts."""
    return {**dict(zip(PARAMETERS, theta)), "direction": direction, "cost": cost,
            "unique_mismatches": _mismatches(theta, direction)}


def _mismatches(theta, direction):
    _, margin = _fingerprints(_look_at_views(theta[None], direction))
    unique = np.array([UNIQUE[t] for t in _TRIPLETS])
    return int(np.sum((margin[0] > 0) != unique))


def _theta(row):
    return np.array([row[p] for p in PARAMETERS], float)


#: Where :func:`profiles` holds each parameter: the optimum moved by these fractions of the
#: parameter's bounded range (clipped to the bounds).
PROFILE_STEPS = (-0.2, -0.1, -0.05, -0.02, 0.0, 0.02, 0.05, 0.1, 0.2)


def profiles(best, steps=PROFILE_STEPS, max_nfev=100) -> pd.DataFrame:
    """The profile of each parameter: held at the optimum moved by ``steps`` (fractions of its
    bounded range), the others re-fitted from ``best`` (a row of :func:`fit`); one row per
    parameter and value with the cost.  A flat profile is a parameter the printed roots do not
    determine.  The ``at_*`` columns hold the re-fitted parameters.

    Examples
    --------
    >>> profiles(load_fit().iloc[0], steps=(0.0, 0.1), max_nfev=2).groupby("parameter").size().max()
    np.int64(2)
    """
    theta, direction = _theta(best), int(best["direction"])
    lower, upper = BOUNDS
    records = []
    for j, name in enumerate(PARAMETERS):
        values = np.unique(np.clip(theta[j] + np.asarray(steps) * (upper[j] - lower[j]),
                                   lower[j], upper[j]))
        for value in values:
            refitted, cost = _solve(theta, direction, fixed=(j, value), max_nfev=max_nfev)
            records.append({"parameter": name, "value": float(value), "cost": cost,
                            **{f"at_{p}": float(v) for p, v in zip(PARAMETERS, refitted)}})
    return pd.DataFrame.from_records(records)


def describe(best) -> pd.DataFrame:
    """The fitted rig's residuals: each printed spurious root beside the fitted rig's, and each
    uniqueness fact with the rig's number of real roots.

    Examples
    --------
    >>> describe(load_fit().iloc[0])["printed fact"].str.startswith("spurious").sum()
    np.int64(4)
    """
    theta, direction = _theta(best), int(best["direction"])
    spurious, margin = _fingerprints(_look_at_views(theta[None], direction))
    printed = printed_spurious()
    rows = []
    for i, t in enumerate(SPURIOUS_TRIPLETS):
        fitted = np.sinh(spurious[0, i])
        straight = np.sum((np.arcsinh(fitted) - np.arcsinh(printed[t])) ** 2)
        swapped = np.sum((np.arcsinh(fitted[::-1]) - np.arcsinh(printed[t])) ** 2)
        fitted = fitted if straight <= swapped else fitted[::-1]
        for k in range(2):
            rows.append({"printed fact": f"spurious root {k + 1} of {','.join(map(str, t))}",
                         "printed": ", ".join(f"{v:.3f}" for v in printed[t][k]),
                         "fitted": ", ".join(f"{v:.3f}" for v in fitted[k]),
                         "agrees": bool(np.all(np.abs(np.arcsinh(fitted[k])
                                                      - np.arcsinh(printed[t][k])) < 0.25))})
    overflow = float(in_image_overflow(theta[None], direction).max())
    rows.append({"printed fact": "six points in the 512 px image (50 cm object filling it)",
                 "printed": "yes (the text)", "fitted": "yes" if overflow == 0 else
                 f"no, {overflow:.2f} image widths outside", "agrees": overflow == 0})
    for j, t in enumerate(_TRIPLETS):
        rows.append({"printed fact": f"uniqueness of {','.join(map(str, t))}",
                     "printed": "one real root" if UNIQUE[t] else "three real roots",
                     "fitted": "one real root" if margin[0, j] > 0 else "three real roots",
                     "agrees": bool((margin[0, j] > 0) == UNIQUE[t])})
    return pd.DataFrame.from_records(rows)


def rig_overrides(best) -> dict:
    """The fitted rig as overrides of ``data/rig/parameters.json`` (a labelled rig of
    ``data/rig/variants.json``): the arc's centre, radius, elevation, azimuths and direction, and
    the focal length at which a 50 cm object at that radius fills the 512 px image.

    Examples
    --------
    >>> best = {**dict(zip(PARAMETERS, [3.0, 9.0, 7.0, 100.0, 20.0, -40.0, 10.0, 10.0, 9.5])),
    ...         "direction": 1}
    >>> rig_overrides(best)["azimuth_steps_deg"]
    [10.0, 10.0, 10.0, 10.0, 10.0, 9.75, 9.5, 9.5]
    """
    theta = _theta(best)
    return {"target_cm": [round(float(v), 6) for v in theta[:3]],
            "radius_cm": round(float(theta[3]), 6),
            "elevation_deg": round(float(theta[4]), 6),
            "first_azimuth_deg": round(float(theta[5]), 6),
            "azimuth_steps_deg": [round(float(v), 6) for v in _steps(theta)],
            "direction": int(best["direction"]),
            "focal_px": round(512 * float(theta[3]) / 50.0, 2)}


def spurious_table(rig_views_, samples: dict) -> pd.DataFrame:
    """Table II's printed spurious roots beside their central 95 % Monte Carlo bands under each
    reading on the rig (``samples`` maps a label to noisy views (draws, 9, 6, 2)): how far one
    noisy draw can move them, and so how much the printed roots can constrain the rig.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import rig_views
    >>> v = rig_views()
    >>> noisy = v + np.random.default_rng(0).uniform(-1, 1, (20,) + v.shape)
    >>> spurious_table(v, {"independent": noisy})["reading"].unique().tolist()
    ['noise-free', 'independent']
    """
    printed = printed_spurious()
    rows = []
    for label, batch in {"noise-free": np.asarray(rig_views_)[None], **samples}.items():
        spurious, margin = _fingerprints(batch)
        values = np.sinh(spurious)                                       # (n, 2, 2, 3)
        for i, t in enumerate(SPURIOUS_TRIPLETS):
            three_real = margin[:, _TRIPLETS.index(t)] < 0
            for k in range(2):
                by_alpha = np.argsort(values[:, i, :, 0], axis=1)[..., None]
                ordered = np.take_along_axis(values[:, i], by_alpha, axis=1)   # as printed
                target = printed[t][np.argsort(printed[t][:, 0])][k]
                low, high = np.nanpercentile(ordered[:, k], [2.5, 97.5], axis=0)
                rows.append({"reading": label, "root": f"{','.join(map(str, t))} #{k + 1}",
                             "printed alpha, beta, gamma": ", ".join(f"{v:.2f}" for v in target),
                             "band low": ", ".join(f"{v:.2f}" for v in low),
                             "band high": ", ".join(f"{v:.2f}" for v in high),
                             "inside": bool(np.all((low <= target) & (target <= high))),
                             "share with three real roots": float(np.mean(three_real))})
    return pd.DataFrame.from_records(rows)


#: The committed fit (generated by :func:`write_fit`, ``python -m sixpoint.study.simulated.fit.rig_centres``).
FIT_FILE = DATA_DIR / "rig" / "centres_fit.json"
PROFILES_FILE = DATA_DIR / "rig" / "centres_profiles.csv"
#: The fit's settings: rigs scored per direction, refined starts per direction, seed.
FIT_SETTINGS = {"samples": 60000, "starts": 16, "rng": 0}


def write_fit(settings=None, fit_path=FIT_FILE, profiles_path=PROFILES_FILE):
    """Run :func:`fit` with ``settings`` (default :data:`FIT_SETTINGS`) within the text's
    :data:`BOUNDS` and within :data:`RELAXED_BOUNDS` (with the text's optimum among the relaxed
    fit's starts, so that widening the bounds never raises the best cost), and write the optima
    (best first) and the profiles of the first's best (:func:`improved_profiles`).  Takes
    about twenty minutes.

    Examples
    --------
    >>> write_fit({"samples": 40, "starts": 1, "rng": 0}, "/tmp/f.json", "/tmp/p.csv")  # doctest: +SKIP
    """
    settings = dict(FIT_SETTINGS if settings is None else settings)
    text = {"settings": settings, "parameters": list(PARAMETERS)}
    for label, bounds in (("text", BOUNDS), ("relaxed", RELAXED_BOUNDS)):
        optima = fit(**settings, bounds=bounds)
        if label == "text":
            optima, table = improved_profiles(optima)
            text_best = optima.iloc[0]
        else:
            optima = _widened(optima, text_best)
        text[label] = {
            "bounds": [list(map(float, b)) for b in bounds],
            "optima": _records(optima)}
    pathlib.Path(fit_path).write_text(json.dumps(text, indent=1) + "\n")
    pathlib.Path(profiles_path).write_text(table.round(6).to_csv(index=False,
                                                                  lineterminator="\n"))


def _widened(optima, start):
    """``optima`` (a fit within :data:`RELAXED_BOUNDS`) with one more fit refined from
    ``start`` (the text's optimum, inside the relaxed bounds), best first."""
    direction = int(start["direction"])
    theta, cost = _solve(_theta(start), direction, bounds=RELAXED_BOUNDS)
    return pd.concat([pd.DataFrame([_fit_row(theta, direction, cost)]), optima], ignore_index=True).sort_values(
        "cost", kind="stable", ignore_index=True)


def _records(optima):
    """The optima as JSON records: integers for the direction and the mismatch count, six
    decimals for the rest."""
    return [{k: (int(v) if k in ("direction", "unique_mismatches") else round(float(v), 6))
             for k, v in row.items()} for row in optima.to_dict("records")]


def improved_profiles(optima, rounds=5):
    """The profiles of the best of ``optima`` (:func:`fit`); where a profile's re-fit finds a
    lower cost, the fit is refined afresh from there, that optimum joins the table, and the
    profiles are taken again (at most ``rounds`` times).  Returns (optima, profiles).

    Examples
    --------
    >>> optima, table = improved_profiles(load_fit().head(1), rounds=0)   # doctest: +SKIP
    """
    for _ in range(rounds):
        best = optima.iloc[0]
        table = profiles(best)
        lowest = table.loc[table["cost"].idxmin()]
        if lowest["cost"] >= best["cost"] * (1 - 1e-4):
            return optima, table
        direction = int(best["direction"])
        start = np.array([lowest[f"at_{p}"] for p in PARAMETERS])
        theta, cost = _solve(start, direction)
        row = _fit_row(theta, direction, cost)
        optima = pd.concat([pd.DataFrame([row]), optima], ignore_index=True)
        optima = optima.sort_values("cost", kind="stable", ignore_index=True)
    return optima, profiles(optima.iloc[0])


def refine_committed(fit_path=FIT_FILE, profiles_path=PROFILES_FILE) -> None:
    """:func:`improved_profiles` of the committed fit (a minute or two instead of the whole
    fit): the optima within the text's bounds and the profiles, rewritten, and the relaxed
    optima with a fit from the text's optimum among them.

    Examples
    --------
    >>> refine_committed("/tmp/f.json", "/tmp/p.csv")             # doctest: +SKIP
    """
    text = json.loads(pathlib.Path(fit_path).read_text())
    optima, table = improved_profiles(load_fit(fit_path))
    text["text"]["optima"] = _records(optima)
    text["relaxed"]["optima"] = _records(_widened(load_fit(fit_path, bounds="relaxed"),
                                                  optima.iloc[0]))
    pathlib.Path(fit_path).write_text(json.dumps(text, indent=1) + "\n")
    pathlib.Path(profiles_path).write_text(table.round(6).to_csv(index=False,
                                                                  lineterminator="\n"))


def load_fit(path=FIT_FILE, bounds="text") -> pd.DataFrame:
    """The committed fit's optima within the text's bounds (``"text"``) or the relaxed ones
    (``"relaxed"``), best first (the table :func:`fit` returns).

    Examples
    --------
    >>> optima = load_fit()
    >>> optima.columns.tolist()[-3:], bool(optima["cost"].is_monotonic_increasing)
    (['direction', 'cost', 'unique_mismatches'], True)
    """
    return pd.DataFrame.from_records(json.loads(pathlib.Path(path).read_text())[bounds]["optima"])


def load_profiles(path=PROFILES_FILE) -> pd.DataFrame:
    """The committed profiles of the best fit (the table :func:`profiles` returns).

    Examples
    --------
    >>> sorted(load_profiles()["parameter"].unique()) == sorted(PARAMETERS)
    True
    """
    return pd.read_csv(path)


def identifiability(table: pd.DataFrame, best_cost: float, factor=1.1) -> pd.DataFrame:
    """Per parameter, the range of its profile whose cost stays within ``factor`` times the
    best cost: a parameter the printed roots determine has a narrow range; one whose range
    reaches a bound is limited by the text's constraint, not by the roots.

    Examples
    --------
    >>> t = pd.DataFrame({"parameter": ["a"] * 3, "value": [0.0, 1.0, 2.0],
    ...                   "cost": [5.0, 1.0, 1.05]})
    >>> identifiability(t, 1.0).to_dict("records")[0]
    {'parameter': 'a', 'low': 1.0, 'high': 2.0, 'grid points within': 2}
    """
    rows = []
    for name, profile in table.groupby("parameter", sort=False):
        near = profile[profile["cost"] <= factor * best_cost]
        rows.append({"parameter": name, "low": float(near["value"].min()),
                     "high": float(near["value"].max()), "grid points within": len(near)})
    return pd.DataFrame.from_records(rows)


def seen_from_the_object(best) -> np.ndarray:
    """The angles (8,) in degrees between successive camera centres of ``best`` (a row of
    :func:`load_fit`) as seen from the arc's centre: the text's "spaced at 10 degree intervals
    around the calibration object".  The fit's steps are azimuth steps; at an elevation e a
    step s subtends arccos(sin^2 e + cos^2 e cos s).

    Examples
    --------
    >>> row = dict(zip(PARAMETERS, [0.0, 0.0, 0.0, 100.0, 0.0, 0.0, 10.0, 10.0, 10.0]))
    >>> np.round(seen_from_the_object(row | {"direction": 1}), 6).tolist()[:2]
    [10.0, 10.0]
    """
    theta = np.array([best[p] for p in PARAMETERS], float)
    seen = centres(theta, int(best["direction"])) - theta[:3]
    seen /= np.linalg.norm(seen, axis=1, keepdims=True)
    cosine = np.clip(np.sum(seen[1:] * seen[:-1], axis=1), -1.0, 1.0)
    return np.degrees(np.arccos(cosine))


def focal_range(best) -> dict:
    """The focal lengths (px) at which the fitted rig sees what the text says: ``object_fits``,
    the largest at which a 50 cm object at the arc's radius fits in the 512 px image, and
    ``points_fit``, the largest at which the six points all lie in the image.

    Examples
    --------
    >>> best = {**dict(zip(PARAMETERS, [3.0, 9.0, 7.0, 100.0, 20.0, -40.0, 10.0, 10.0, 9.5])),
    ...         "direction": 1}
    >>> focal_range(best)["object_fits"]
    1024.0
    """
    theta = _theta(best)
    pixels = _look_at_views(theta[None], int(best["direction"]), focal=1000.0)
    reach = np.nanmax(np.abs(pixels - 256.0))
    return {"object_fits": round(512 * float(theta[3]) / 50.0, 1),
            "points_fit": round(1000.0 * 256.0 / float(reach), 1)}


def main(argv=None) -> int:
    """``python -m sixpoint.study.simulated.fit.rig_centres [--refine]``: regenerate the committed fit and
    profiles (``--refine``: only :func:`refine_committed`).

    Examples
    --------
    >>> main(["--refine"])                                       # doctest: +SKIP
    """
    argv = sys.argv[1:] if argv is None else argv
    refine_committed() if "--refine" in argv else write_fit()
    print(f"written: {FIT_FILE} and {PROFILES_FILE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
