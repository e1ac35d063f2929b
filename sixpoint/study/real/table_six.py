"""Table VI like for like: a simulated sequence built to the paper's own numbers.

Sec. VI-B: 24 images of an object of two cubes that "spans about 30 cm in space and is placed in
about two m from the camera", "taken every one or two degrees", of which "only a small portion,
approximately 1/4 of the original 512x512 images" is used; the six points are corners of the
two cubes; Table VI prints, per triplet, its "camera dist." (about the rotation angle in degrees
between its views) and the computed invariants, against the ground truth (3.155082, 1.357450,
0.073426).  Here:

* :func:`six_points`: five corners of two cubes (15 and 10 cm, side by side, about 30 cm in all)
  as the basis, and the sixth point placed through the Appendix's collineation so that the
  invariants are exactly the printed ground truth (:func:`choose_basis` picks the five corners
  that put it nearest to a corner of the cubes);
* :func:`azimuths`: the 24 viewing directions on a circle of 2 m, their steps fitted by bounded
  linear least squares to the printed camera distances (each triplet's mean step between its
  views), within 0.5-2 degrees, with a weak pull towards 1.5 degrees that makes the fit unique;
* :data:`PORTIONS`: the image the object fills, read as a quarter of the area (256 px across)
  or a quarter of the width (128 px across);
* :func:`table_bands`: every printed entry beside its central 95 % Monte Carlo band under a
  noise reading (:class:`sixpoint.study.simulated.protocol.Reading` at +-1 px by default: "the
  precision of points location can not be considered as subpixel"), and
  :func:`claim_verdicts`: the claims of Sec. VI-B.
"""

from __future__ import annotations

import functools
import itertools

import numpy as np
import pandas as pd
from scipy import optimize, stats

from ...batch import solve_three_views_batch
from ...collineations import space_collineation
from ...simulation import look_at_camera, project
from ..paper_tables import load_paper_table

__all__ = ["PAPER_TRUTH", "TRIPLETS", "PORTIONS", "cube_corners", "choose_basis", "six_points",
           "azimuths", "distance_residuals", "views", "simulate", "table_bands", "band_verdicts",
           "claim_verdicts", "error_bands", "DISTANCE_ONE", "MEASUREMENT_CM"]

#: Table VI's printed ground truth.
PAPER_TRUTH = np.array([3.155082, 1.357450, 0.073426])
#: The printed triplets (views from 1); the printed "16, 19, 2" is read as 16, 19, 22.
TRIPLETS = ((1, 12, 23), (2, 13, 24), (1, 7, 13), (14, 19, 24), (1, 5, 9), (13, 17, 21),
            (14, 18, 22), (2, 5, 8), (3, 6, 9), (14, 17, 20), (16, 19, 22), (1, 3, 5),
            (15, 17, 19))
#: Triplets at camera distance 1 ("too bad to be useful", not printed).
DISTANCE_ONE = ((1, 2, 3), (10, 11, 12), (20, 21, 22))
#: Readings of "approximately 1/4 of the original 512x512 images": the object's span in pixels.
PORTIONS = {"quarter of the area": 256.0, "quarter of the width": 128.0}
_RADIUS_CM, _ELEVATION_DEG, _OBJECT_CM = 200.0, 20.0, 30.0


def cube_corners() -> np.ndarray:
    """The 16 corners (16, 3) of the two cubes (cm): a 15 cm cube at the origin and a 10 cm cube
    beside it, turned 30 degrees about the vertical (aligned cubes give special invariants).

    Examples
    --------
    >>> corners = cube_corners()
    >>> corners.shape, round(float(np.ptp(corners[:, 0])), 1)
    ((16, 3), 30.0)
    """
    big = np.array(list(itertools.product((0.0, 15.0), repeat=3)))
    c, s = np.cos(np.radians(30.0)), np.sin(np.radians(30.0))
    small = np.array(list(itertools.product((0.0, 10.0), repeat=3)))
    turned = np.column_stack([c * small[:, 0] - s * small[:, 1], s * small[:, 0] + c * small[:, 1],
                              small[:, 2]])
    turned += np.array([30.0 - turned[:, 0].max(), 2.0, 0.0])
    return np.vstack([big, turned])


@functools.cache
def choose_basis(truth=tuple(PAPER_TRUTH)) -> tuple:
    """The ordered five corners (indices into :func:`cube_corners`, three of one cube and two
    of the other or the reverse) whose collineation puts the point of invariants ``truth``
    nearest to one of the other corners; bases with four nearly coplanar corners are skipped.

    For corners ``P_1..P_5`` (homogeneous), the Appendix's collineation has
    ``A^-1 = [l_1 P_1, .., l_4 P_4]`` with ``(l_1, .., l_4)`` solving ``sum l_i P_i = P_5``, so
    the point of invariants ``(alpha, beta, gamma)`` is ``sum l_i (alpha, beta, gamma, 1)_i P_i``:
    every ordered basis at once.

    Examples
    --------
    >>> choose_basis()
    (5, 8, 13, 4, 6)
    """
    corners = cube_corners()
    homogeneous = np.column_stack([corners, np.ones(len(corners))])
    orders = np.array([order for chosen in itertools.combinations(range(16), 5)
                       if sum(i < 8 for i in chosen) in (2, 3)
                       for order in itertools.permutations(chosen)])
    P = homogeneous[orders]                                           # (N, 5, 4)
    first = np.swapaxes(P[:, :4], 1, 2)                               # columns P_1..P_4
    volume = np.abs(np.linalg.det(first)) / np.prod(np.linalg.norm(P[:, :4], axis=2), axis=1)
    quads = [(0, 1, 2, 4), (0, 1, 3, 4), (0, 2, 3, 4), (1, 2, 3, 4)]
    for quad in quads:
        volume = np.minimum(volume, np.abs(np.linalg.det(P[:, list(quad)]))
                            / np.prod(np.linalg.norm(P[:, list(quad)], axis=2), axis=1))
    usable = volume > 1e-6
    orders, P, first = orders[usable], P[usable], first[usable]
    weights = np.linalg.solve(first, P[:, 4][..., None])[..., 0]       # (N, 4)
    point = np.einsum("nk,nkc->nc", weights * np.append(truth, 1.0), P[:, :4])
    finite = np.abs(point[:, 3]) > 1e-9
    euclidean = point[:, :3] / np.where(finite, point[:, 3], 1.0)[:, None]
    distance = np.linalg.norm(corners[None] - euclidean[:, None], axis=2)   # (N, 16)
    distance[np.arange(len(orders))[:, None], orders] = np.inf            # not a basis corner
    nearest = np.where(finite, distance.min(axis=1), np.inf)
    return tuple(int(i) for i in orders[np.argmin(nearest)])


def six_points(truth=PAPER_TRUTH) -> np.ndarray:
    """The six points (6, 3), cm: the five basis corners of :func:`choose_basis` and the sixth
    placed so that the invariants are exactly ``truth``.

    Examples
    --------
    >>> from sixpoint import space_invariants
    >>> np.round(space_invariants(six_points()), 6).tolist()
    [3.155082, 1.35745, 0.073426]
    """
    basis = cube_corners()[list(choose_basis(tuple(truth)))]
    point = np.linalg.solve(space_collineation(basis), np.append(truth, 1.0))
    return np.vstack([basis, point[:3] / point[3]])


def _printed():
    table = load_paper_table(6)
    return table[pd.to_numeric(table["camera_distance"], errors="coerce").notna()]


#: Weight of the pull of every step towards 1.5 degrees, which makes the fit unique (23 steps
#: against 13 printed distances) and so the same on every machine.
_STEP_PRIOR = 1e-2


@functools.cache
def _fitted_steps():
    """The 23 steps (degrees) by bounded linear least squares: each printed triplet's mean
    step between its views against its camera distance, plus a weak pull towards 1.5 degrees;
    rounded to 1e-6 degrees."""
    distances = _printed()["camera_distance"].astype(float).to_numpy()
    A = np.zeros((len(TRIPLETS), 23))
    for row, t in enumerate(TRIPLETS):
        A[row, t[0] - 1:t[2] - 1] = 0.5                  # (angle[t3] - angle[t1]) / 2
    system = np.vstack([A, _STEP_PRIOR * np.eye(23)])
    target = np.concatenate([distances, np.full(23, _STEP_PRIOR * 1.5)])
    steps = np.round(optimize.lsq_linear(system, target, bounds=(0.5, 2.0), tol=1e-12).x, 6)
    return tuple(steps), tuple(A @ steps - distances)


def azimuths() -> np.ndarray:
    """The 24 azimuths (deg) whose steps (0.5-2 degrees) best fit the printed camera
    distances, each triplet's mean step between its views (see :func:`distance_residuals`).

    Examples
    --------
    >>> a = azimuths()
    >>> a.shape, bool(np.all(np.diff(a) >= 0.5 - 1e-9))
    ((24,), True)
    """
    steps, _ = _fitted_steps()
    return np.concatenate([[0.0], np.cumsum(steps)])


def distance_residuals() -> pd.DataFrame:
    """Per printed triplet: the printed camera distance and the fitted rig's (degrees).

    Examples
    --------
    >>> distance_residuals().columns.tolist()
    ['triplet', 'printed', 'fitted']
    """
    _, residuals = _fitted_steps()
    printed = _printed()["camera_distance"].astype(float).to_numpy()
    return pd.DataFrame({"triplet": [",".join(map(str, t)) for t in TRIPLETS],
                         "printed": printed, "fitted": printed + np.array(residuals)})


def _cameras(portion):
    """The 24 cameras (24, 3, 4): from 2 m, 20 degrees up, every camera looking at the
    object's centre, with the focal length at which its 30 cm span fills :data:`PORTIONS`'s
    pixels."""
    target = cube_corners().mean(axis=0)
    focal = PORTIONS[portion] * _RADIUS_CM / _OBJECT_CM
    K = np.array([[focal, 0, 256.0], [0, focal, 256.0], [0, 0, 1.0]])
    azimuth, elevation = np.radians(azimuths() - 90.0), np.radians(_ELEVATION_DEG)
    centres = target + _RADIUS_CM * np.column_stack([
        np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
        np.full_like(azimuth, np.sin(elevation))])
    return np.array([look_at_camera(c, target, calibration=K) for c in centres])


def views(portion="quarter of the area") -> np.ndarray:
    """Exact views (24, 6, 2) of :func:`six_points` from 2 m, 20 degrees up, every camera
    looking at the object's centre, with the focal length at which its 30 cm span fills
    :data:`PORTIONS`'s pixels.

    Examples
    --------
    >>> v = views()
    >>> v.shape, bool(np.ptp(v[0], axis=0).max() < 256)
    ((24, 6, 2), True)
    """
    # rounded to 1e-9 px: the projection's last bits differ between numeric back-ends, and
    # the near-degenerate triplets of a short arc amplify them
    return np.round(project(_cameras(portion), six_points()), 9)


#: The text's estimate of the cubes' measurement error (Sec. VI-B: "+-2 mm"), cm.
MEASUREMENT_CM = 0.2


def _measured_views(portion, draws, rng):
    """Exact views (draws, 24, 6, 2) of the six points as they may really be when the printed
    ground truth comes from coordinates measured to +-``MEASUREMENT_CM``: each coordinate of
    each point moved by U(-0.2, 0.2) cm, one draw per realisation."""
    offsets = rng.uniform(-MEASUREMENT_CM, MEASUREMENT_CM, (draws, 6, 3))
    points = np.concatenate([six_points() + offsets, np.ones((draws, 6, 1))], axis=-1)
    image = np.einsum("vij,dpj->dvpi", _cameras(portion), points)
    return np.round(image[..., :2] / image[..., 2:], 9)


def simulate(reading, portion="quarter of the area", level=1.0, draws=1000, rng=0,
             triplets=TRIPLETS, measurement=False) -> dict:
    """``draws`` realisations of Table VI's rows under ``reading`` at +-``level`` px: the
    closest solution per row (draws, rows, 3) and whether it was unique (draws, rows).  With
    ``measurement`` the ground truth's own error is drawn too: the points the images see
    differ from the measured ones by up to +-2 mm per coordinate (:data:`MEASUREMENT_CM`),
    while the invariants are still compared with the printed ground truth.

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> simulate(Reading(), draws=3)["closest"].shape
    (3, 13, 3)
    >>> simulate(Reading(), draws=3, measurement=True)["closest"].shape
    (3, 13, 3)
    """
    noise = reading.noise()
    generator = np.random.default_rng(rng)
    exact = views(portion)
    unit = noise.unit(generator, draws, len(exact))
    if measurement:
        measured = _measured_views(portion, draws, generator)
        base = np.round(measured) if noise.rounding == "before" else measured
        noisy = base + level * unit
        noisy = np.round(noisy) if noise.rounding == "after" else noisy
    else:
        noisy = noise.perturb(exact, unit, level)
    problems = np.stack([noisy[:, [v - 1 for v in t]] for t in triplets], axis=1)
    result = solve_three_views_batch(problems.reshape(-1, 3, 6, 2))
    closest = result.closest(PAPER_TRUTH).reshape(draws, len(triplets), 3)
    return {"closest": closest, "unique": (result.counts == 1).reshape(draws, len(triplets))}


def table_bands(reading, portion="quarter of the area", level=1.0, draws=1000, rng=0,
                measurement=False):
    """Every printed entry of Table VI beside its central 95 % Monte Carlo band: one row per
    triplet and invariant (printed, low, high, inside, the share unique and the printed
    asterisk), and its d as the paper prints it -- the difference from the mean of the first
    11 rows, as Table VI's printed mean is (:func:`sixpoint.study.paper_tables.table_six_statistics_check`)
    -- beside the band of the same difference (``printed_d``, ``d_low``, ``d_high``,
    ``d_inside``).  ``measurement`` draws the ground truth's own +-2 mm error too
    (:func:`simulate`).

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> bands = table_bands(Reading(), draws=20)
    >>> len(bands), bool(bands["d_inside"].dtype == bool)
    (39, True)
    """
    sample = simulate(reading, portion, level, draws, rng, measurement=measurement)
    printed = _printed()
    values = printed[["alpha", "beta", "gamma"]].astype(float).to_numpy()
    printed_d = values - values[:11].mean(axis=0)
    d = sample["closest"] - np.nanmean(sample["closest"][:, :11], axis=1, keepdims=True)
    rows = []
    for i, (t, (_, row)) in enumerate(zip(TRIPLETS, printed.iterrows())):
        low, high = np.nanpercentile(sample["closest"][:, i], [2.5, 97.5], axis=0)
        d_low, d_high = np.nanpercentile(d[:, i], [2.5, 97.5], axis=0)
        for j, name in enumerate(("alpha", "beta", "gamma")):
            value = float(row[name])
            rows.append({"triplet": ",".join(map(str, t)), "invariant": name, "printed": value,
                         "low": low[j], "high": high[j], "inside": bool(low[j] <= value <= high[j]),
                         "printed_unique": bool(row[f"unique_{name}"]),
                         "share_unique": float(np.mean(sample["unique"][:, i])),
                         "printed_d": printed_d[i, j], "d_low": d_low[j], "d_high": d_high[j],
                         "d_inside": bool(d_low[j] <= printed_d[i, j] <= d_high[j])})
    return pd.DataFrame.from_records(rows)


def band_verdicts(bands: dict) -> pd.DataFrame:
    """Per labelled :func:`table_bands`: printed entries inside their band and asterisks
    matched (per triplet whose three asterisks agree).

    Examples
    --------
    >>> b = pd.DataFrame({"triplet": ["1,2,3"] * 3, "inside": [True, True, False],
    ...                   "printed_unique": [True] * 3, "share_unique": [0.9] * 3})
    >>> band_verdicts({"r": b}).iloc[0].tolist()
    ['r', '2 of 3', '1 of 1']
    """
    records = []
    for label, frame in bands.items():
        marks = frame.groupby("triplet", sort=False).agg(
            printed=("printed_unique", lambda v: v.all() if v.all() or not v.any() else None),
            share=("share_unique", "first")).dropna()
        matched = int(np.sum((marks["share"] > 0.5) == marks["printed"].astype(bool)))
        record = {"reading": label,
                  "entries inside the 95 % band": f"{int(frame['inside'].sum())} of {len(frame)}",
                  "asterisks matched": f"{matched} of {len(marks)}"}
        if "d_inside" in frame:
            record["d (from the mean of the first 11 rows) inside"] = (
                f"{int(frame['d_inside'].sum())} of {len(frame)}")
        records.append(record)
    return pd.DataFrame.from_records(records)


def _relative_errors(closest):
    with np.errstate(invalid="ignore"):
        return np.abs(closest - PAPER_TRUTH) / np.abs(PAPER_TRUTH)


def claim_verdicts(reading, portion="quarter of the area", level=1.0, draws=1000,
                   rng=0) -> pd.DataFrame:
    """The claims of Sec. VI-B judged from ``draws`` realisations under ``reading``, and on the
    printed table itself: one row per claim with ``simulated`` and ``printed`` verdicts.
    The paper explains two of them (the largest distance not the best, distance 2 degraded) by
    corners that are not the same physical point from view to view; no reading here models
    that, and the simulated verdicts say what the readings without it give.

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> claim_verdicts(Reading(), draws=20)["claim"].tolist()[0]
    'globally the results degrade by decreasing the distance between camera positions'
    """
    sample = simulate(reading, portion, level, draws, rng, TRIPLETS + DISTANCE_ONE)
    errors = np.nanmedian(np.linalg.norm(sample["closest"] - PAPER_TRUTH, axis=-1), axis=0)
    relative = np.nanmedian(_relative_errors(sample["closest"]), axis=0)      # (rows, 3)
    printed = _printed()
    distance = printed["camera_distance"].astype(float).to_numpy()
    printed_values = printed[["alpha", "beta", "gamma"]].astype(float).to_numpy()
    printed_errors = np.linalg.norm(printed_values - PAPER_TRUTH, axis=-1)
    printed_relative = _relative_errors(printed_values)
    n = len(TRIPLETS)

    def degrade(err):
        rho = stats.spearmanr(distance, err[:n]).statistic
        return rho < -0.3, f"Spearman of distance and error {rho:.1f} (holds: below -0.3)"

    def largest_not_best(err):
        far = distance == distance.max()
        ratio = np.min(err[:n][far]) / np.min(err[:n][~far])
        return ratio > 1.1, (f"smallest error at the largest distance / smallest elsewhere: "
                             f"{ratio:.1f} (holds: above 1.1)")

    def two_degraded(err):
        two = distance == 2
        worse = np.min(err[:n][two]) / np.median(err[:n][~two])
        last = err[n - 1] / np.max(err[:n - 1])
        return worse > 1.1 and last > 1.1, (
            f"distance 2 rows' smaller error / median elsewhere: {worse:.1f}; last row / largest "
            f"other: {last:.1f} (holds: both above 1.1)")

    def gamma_worse(rel):
        ratio = np.nanmedian(rel[:n, 2]) / np.nanmedian(rel[:n, 0])
        return ratio > 1, f"median relative error of gamma / of alpha: {ratio:.2g}"

    rows = []
    for claim, test, simulated, paper in (
            ("globally the results degrade by decreasing the distance between camera positions",
             degrade, errors, printed_errors),
            ("the results from the largest distance do not give the best ones",
             largest_not_best, errors, printed_errors),
            ("at distance 2 the results are considerably degraded, especially the last row",
             two_degraded, errors, printed_errors),
            ("gamma has the larger relative error", gamma_worse, relative, printed_relative)):
        (s_holds, s_evidence), (p_holds, p_evidence) = test(simulated), test(paper)
        rows.append({"claim": claim, "simulated": bool(s_holds), "simulated evidence": s_evidence,
                     "printed": bool(p_holds), "printed evidence": p_evidence})
    one = float(np.nanmedian(relative[n:]))
    rows.append({"claim": "at distance 1 the results are too bad to be useful",
                 "simulated": one > 0.5, "simulated evidence": f"median relative error {one:.2g} "
                 f"over {DISTANCE_ONE} (holds: above 0.5)", "printed": None,
                 "printed evidence": "not printed"})
    return pd.DataFrame.from_records(rows)


def error_bands(reading, portion="quarter of the area", level=1.0, draws=1000,
                rng=0) -> pd.DataFrame:
    """Per printed triplet: its camera distance, the printed error ``|computed - truth|``
    (Euclidean over alpha, beta, gamma) and the Monte Carlo median and central 95 % band of the
    same error under ``reading``.

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> error_bands(Reading(), draws=20).columns.tolist()
    ['triplet', 'camera_distance', 'printed_error', 'median', 'low', 'high']
    """
    sample = simulate(reading, portion, level, draws, rng)
    error = np.linalg.norm(sample["closest"] - PAPER_TRUTH, axis=-1)
    printed = _printed()
    values = printed[["alpha", "beta", "gamma"]].astype(float).to_numpy()
    low, median, high = np.nanpercentile(error, [2.5, 50, 97.5], axis=0)
    return pd.DataFrame({"triplet": [",".join(map(str, t)) for t in TRIPLETS],
                         "camera_distance": printed["camera_distance"].astype(float).to_numpy(),
                         "printed_error": np.linalg.norm(values - PAPER_TRUTH, axis=1),
                         "median": median, "low": low, "high": high})
