"""The simulation study of Sec. VI-A: noise protocols, Tables I-V and the distance study.

Two noise protocols, both seeded through ``rng``:

* ``"one_draw"`` -- one uniform draw ``U`` in [-1, 1] for all 9 x 6 x 2 image coordinates, scaled by
  the noise level ``k`` (noise = ``k U``).  Tables I and II (at +-1.5) then share their rows
  {1,2,3} and {4,5,6} with the +-1.5 rows of Tables III and IV, as the paper's printed tables do.
* ``"monte-carlo"`` -- ``draws`` independent uniform draws of +-k px per table cell.

When several real solutions occur, the one closest to the ground truth (Euclidean distance of
``(alpha, beta, gamma)``) is reported, as in the paper, with the number of real solutions.
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from ..closest import closest_in_batch, closest_solution, solve_closest
from ..paper_tables import (NOISE_LEVELS, SIX_POINTS_FILE, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS,
                           ground_truth, paper_points)
from .rig import load_rig_parameters, read_rig, rig_centres
from ...simulation import project
from ...batch import solve_three_views_batch
from ...solve import solve_three_views
from ...routes import DEFAULT_METHOD

__all__ = ["SIX_POINTS_FILE", "TABLE_I_TRIPLETS", "TABLE_II_TRIPLETS", "NOISE_LEVELS",
           "paper_points", "ground_truth", "exact_views", "paper_noise", "closest_solution",
           "solve_closest", "closest_in_batch", "table_one", "table_two", "noise_table", "monte_carlo",
           "monte_carlo_table", "triplet_spread_deg", "distance_study"]

#: Seed of the one-draw protocol (the stand-in for the paper's unknown draw) used by the notebooks.
PAPER_SEED = 1995


def exact_views(cameras=None) -> np.ndarray:
    """Noise-free images (9, 6, 2) of the six points through the rig.

    Examples
    --------
    >>> exact_views().shape
    (9, 6, 2)
    """
    return project(read_rig() if cameras is None else cameras, paper_points())


def paper_noise(rng=PAPER_SEED, shape=(9, 6, 2)) -> np.ndarray:
    """The one-draw protocol's unit draw ``U``, uniform in [-1, 1]; noise is ``k U``.

    Examples
    --------
    >>> U = paper_noise()
    >>> U.shape, bool(np.abs(U).max() <= 1)
    ((9, 6, 2), True)
    """
    return np.random.default_rng(rng).uniform(-1.0, 1.0, shape)


def _paper_protocol_views(noise, draw=None, views=None) -> np.ndarray:
    """The nine noisy views of the one-draw protocol: exact views + ``noise`` times one draw."""
    exact = exact_views() if views is None else views
    return exact + noise * (paper_noise() if draw is None else draw)


def _label(triplet) -> str:
    return ",".join(str(v) for v in triplet)


def table_one(noise=1.5, draw=None, views=None, triplets=TABLE_I_TRIPLETS) -> pd.DataFrame:
    """Table I: each triplet at +-``noise`` px, ``d_i`` from the mean, summary rows.

    Columns alpha, d1, beta, d2, gamma, d3, unique, n_real; rows the triplets, then mean,
    sigma (sample, ddof=1), sigma/mean and ground truth.

    Examples
    --------
    >>> table = table_one(noise=0.0)
    >>> table.index[-1], bool(np.allclose(table.iloc[:7]["alpha"].astype(float), ground_truth()[0]))
    ('ground truth', True)
    """
    truth = ground_truth()
    noisy = _paper_protocol_views(noise, draw, views)
    rows = {}
    for t in triplets:
        inv, n = solve_closest(noisy[[v - 1 for v in t]], truth)
        rows[_label(t)] = (*inv, n == 1, n)
    frame = pd.DataFrame.from_dict(rows, orient="index",
                                   columns=["alpha", "beta", "gamma", "unique", "n_real"])
    values = frame[["alpha", "beta", "gamma"]].astype(float)
    mean, sd = values.mean(), values.std(ddof=1)
    for k, name in enumerate(["alpha", "beta", "gamma"], start=1):
        frame.insert(frame.columns.get_loc(name) + 1, f"d{k}", values[name] - mean[name])
    summary = pd.DataFrame([mean, sd, sd / mean, pd.Series(truth, index=mean.index)],
                           index=["mean", "sigma", "sigma/mean", "ground truth"])
    return pd.concat([frame, summary])


def table_two(noise=1.5, draw=None, views=None, triplets=TABLE_II_TRIPLETS) -> pd.DataFrame:
    """Table II: every real solution for each triplet; ``closest`` marks the reported one.

    Examples
    --------
    >>> table = table_two(noise=0.0, triplets=((4, 5, 6),))
    >>> int(table["closest"].sum()), table.columns.tolist()[:4]
    (1, ['triplet', 'alpha', 'beta', 'gamma'])
    """
    truth = ground_truth()
    noisy = _paper_protocol_views(noise, draw, views)
    records = []
    for t in triplets:
        solutions = solve_three_views(noisy[[v - 1 for v in t]])
        _, n = closest_solution(solutions, truth)
        best = min(range(len(solutions)),
                   key=lambda k: np.linalg.norm(solutions[k].invariants - truth))
        for k, s in enumerate(solutions):
            records.append({"triplet": _label(t), "alpha": s.invariants[0],
                            "beta": s.invariants[1], "gamma": s.invariants[2],
                            "closest": k == best, "n_real": n})
    return pd.DataFrame.from_records(records)


def noise_table(triplet, levels=NOISE_LEVELS, draw=None, views=None) -> pd.DataFrame:
    """Tables III-V, one-draw protocol: one draw scaled by each level; ``d_i`` from the truth.

    Examples
    --------
    >>> table = noise_table((1, 2, 3), levels=(0.0, 0.5))
    >>> table["noise"].tolist(), bool(abs(table.loc[0, "d1"]) < 1e-9)
    ([0.0, 0.5], True)
    """
    truth = ground_truth()
    exact = (exact_views() if views is None else views)[[v - 1 for v in triplet]]
    unit = (paper_noise() if draw is None else draw)[[v - 1 for v in triplet]]
    records = []
    for k in levels:
        inv, n = solve_closest(exact + k * unit, truth)
        records.append({"noise": k, "alpha": inv[0], "d1": inv[0] - truth[0],
                        "beta": inv[1], "d2": inv[1] - truth[1],
                        "gamma": inv[2], "d3": inv[2] - truth[2],
                        "unique": n == 1, "n_real": n})
    return pd.DataFrame.from_records(records)


def monte_carlo(views, truth, noise, draws, rng, method=DEFAULT_METHOD):
    """Closest invariants (draws, 3) and real-solution counts (draws,) under +-``noise`` px.

    All draws are solved at once by :func:`sixpoint.solve_three_views_batch`; degenerate
    draws give NaN and count 0.

    Examples
    --------
    >>> invariants, counts = monte_carlo(exact_views()[:3], ground_truth(), 0.5, 20, rng=0)
    >>> invariants.shape, counts.shape
    ((20, 3), (20,))
    """
    rng = np.random.default_rng(rng)
    views = np.asarray(views, dtype=float)
    noisy = views + rng.uniform(-noise, noise, (draws,) + views.shape)
    return closest_in_batch(solve_three_views_batch(noisy, method=method), truth)


def monte_carlo_table(triplet, levels=NOISE_LEVELS, draws=1000, rng=0) -> pd.DataFrame:
    """Monte Carlo protocol for one triplet: per level mean, sd and percentiles of the errors.

    Columns per invariant ``x``: ``x_mean``, ``x_sd``, ``x_p05``, ``x_p50``, ``x_p95`` of the
    closest solution; ``unique_share`` the share of draws with one real solution, and
    ``found_share`` the share whose closest solution is within 10 % (relative) of the truth.

    Examples
    --------
    >>> table = monte_carlo_table((4, 5, 6), levels=(1.0,), draws=20, rng=0)
    >>> len(table), "alpha_p50" in table and "unique_share" in table
    (1, True)
    """
    truth = ground_truth()
    views = exact_views()[[v - 1 for v in triplet]]
    rngs = np.random.default_rng(rng).spawn(len(levels))
    records = []
    for k, generator in zip(levels, rngs):
        inv, counts = monte_carlo(views, truth, k, draws, generator)
        record = {"noise": k}
        for j, name in enumerate(("alpha", "beta", "gamma")):
            x = inv[:, j]
            record.update({f"{name}_mean": np.nanmean(x), f"{name}_sd": np.nanstd(x, ddof=1),
                           f"{name}_p05": np.nanpercentile(x, 5),
                           f"{name}_p50": np.nanpercentile(x, 50),
                           f"{name}_p95": np.nanpercentile(x, 95)})
        relative = np.linalg.norm(inv - truth, axis=1) / np.linalg.norm(truth)
        record["unique_share"] = float(np.mean(counts == 1))
        record["found_share"] = float(np.mean(relative < 0.1))
        records.append(record)
    return pd.DataFrame.from_records(records)


def triplet_spread_deg(triplet, parameters=None) -> float:
    """Camera distance of a triplet: the largest angle (deg) between two of its centres,
    seen from the rig's target, rounded to 1e-9 deg so that triplets of equal spread tie
    exactly on every machine.

    Examples
    --------
    >>> round(triplet_spread_deg((1, 2, 3)), 1), round(triplet_spread_deg((7, 8, 9)), 1)
    (20.7, 16.9)
    """
    parameters = load_rig_parameters() if parameters is None else parameters
    rays = rig_centres(parameters)[[v - 1 for v in triplet]] - np.asarray(parameters["target_cm"])
    rays /= np.linalg.norm(rays, axis=1, keepdims=True)
    return round(float(max(np.degrees(np.arccos(np.clip(rays[a] @ rays[b], -1, 1)))
                           for a, b in itertools.combinations(range(3), 2))), 9)


def distance_study(noise=1.5, draws=100, rng=0, progress=None) -> pd.DataFrame:
    """Sec. VI-A.4 over all 84 triplets of the nine views: error against camera distance.

    One row per triplet: ``spread_deg``, the median relative error of the closest solution
    over ``draws`` Monte Carlo draws at +-``noise`` px, and the share of unique solutions.
    ``progress``: optional wrapper of the loop over triplets (e.g. a progress bar).

    Examples
    --------
    >>> study = distance_study(draws=2, rng=0)
    >>> len(study), study.columns.tolist()
    (84, ['triplet', 'spread_deg', 'median_rel_error', 'unique_share'])
    """
    truth = ground_truth()
    views = exact_views()
    triplets = list(itertools.combinations(range(1, 10), 3))
    rngs = np.random.default_rng(rng).spawn(len(triplets))
    records = []
    pairs = list(zip(triplets, rngs))
    for t, generator in (pairs if progress is None else progress(pairs)):
        inv, counts = monte_carlo(views[[v - 1 for v in t]], truth, noise, draws, generator)
        relative = np.linalg.norm(inv - truth, axis=1) / np.linalg.norm(truth)
        records.append({"triplet": _label(t), "spread_deg": triplet_spread_deg(t),
                        "median_rel_error": float(np.nanmedian(relative)),
                        "unique_share": float(np.mean(counts == 1))})
    return pd.DataFrame.from_records(records)


def rig_family_scan(configurations, triplets=((1, 2, 3), (4, 5, 6), (7, 8, 9)), noise=1.5,
                    draws=100, rng=0) -> pd.DataFrame:
    """Median absolute errors at +-``noise`` px over a family of rigs.

    ``configurations``: dicts of rig parameters overriding the committed ones (e.g. radius,
    focal length, elevation).  One row per configuration and triplet, with the mean image
    span of the six points (px).
    """
    from .rig import nine_view_rig

    truth = ground_truth()
    base = load_rig_parameters()
    records = []
    generator = np.random.default_rng(rng)
    for overrides in configurations:
        parameters = {**base, **overrides}
        views = project(nine_view_rig(parameters), paper_points())
        span = float(np.mean(views.max(axis=1) - views.min(axis=1)))
        for t in triplets:
            inv, counts = monte_carlo(views[[v - 1 for v in t]], truth, noise, draws,
                                      generator.spawn(1)[0])
            error = np.nanmedian(np.abs(inv - truth), axis=0)
            records.append({**overrides, "span_px": span, "triplet": _label(t),
                            "alpha_err": error[0], "beta_err": error[1], "gamma_err": error[2],
                            "unique_share": float(np.mean(counts == 1))})
    return pd.DataFrame.from_records(records)


def verdict(holds: bool, statement: str, evidence: str, condition: str | None = None) -> str:
    """A claim's verdict line: "holds", "does not hold" or "holds only if ...", with numbers."""
    word = "holds" if holds else ("holds only if " + condition if condition else "does not hold")
    return f"{statement}: {word} -- {evidence}"
