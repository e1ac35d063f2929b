"""Robust fitting on real tracks against the given cameras: ``python -m sixpoint.study.beyond.robust_benchmark``.

For Merton College I (views 1-3) and every triplet of Model House views with at least 30 common
points, and a few seeds: the points the given (ground-truth) cameras explain within the
threshold (each optimally triangulated with them, as the fit classifies its own), the inliers
of :func:`sixpoint.robust.fit_three_views` and of plain
:func:`sixpoint.robust.ransac_three_views`, the share of the given inliers each recovers,
the fit's inlier RMS beside the given cameras' RMS on the same inliers, and the seconds taken.
The goal: at least 97 % recovered and an RMS at most the given cameras', on every row.

    python -m sixpoint.study.beyond.robust_benchmark [--threshold 2.0] [--seeds 0 1 2] [--every 1]
"""

from __future__ import annotations

import argparse
import itertools
import time

import numpy as np
import pandas as pd

from ... import vgg
from ...robust import fit_three_views, ransac_three_views
from .robust_studies import given_inliers, inlier_rms

__all__ = ["RMS_SLACK", "triplets", "benchmark", "real_cases", "table"]

#: Slack (px) of "an RMS at most the given cameras'": both are rounding noise on exact data.
RMS_SLACK = 1e-6


def triplets(sequence, minimum=30):
    """The view triplets of ``sequence`` with at least ``minimum`` common points.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint.vgg import Sequence
    >>> from sixpoint.simulation import random_problem
    >>> p = random_problem(rng=0, n_points=40, n_views=4)
    >>> s = Sequence("toy", p.cameras, list(p.views), np.tile(np.arange(40)[:, None], (1, 4)), p.points)
    >>> len(triplets(s))
    4
    """
    return [t for t in itertools.combinations(range(len(sequence.cameras)), 3)
            if len(sequence.seen_in(t)) >= minimum]


def benchmark(cases, threshold=2.0, seeds=(0, 1, 2), progress=False):
    """One row per ``(sequence, triplet)`` of ``cases`` and seed: see the module docstring
    (``progress``: a tqdm bar on stderr, one step per case).

    Examples
    --------
    >>> from sixpoint.study.real.real_data import simulated_sequence
    >>> rows = benchmark([(simulated_sequence(n_points=30, noise=0.0), (0, 1, 2))], seeds=(0,))
    >>> rows[0]["recovered"], rows[0]["met"]
    (1.0, True)
    """
    from tqdm import tqdm

    rows = []
    for sequence, views in tqdm(cases, desc="triplets", disable=not progress, leave=False):
        tracks, given = sequence.tracks(views), given_inliers(sequence, views, threshold)
        for seed in seeds:
            start = time.perf_counter()
            fit = fit_three_views(tracks, threshold=threshold, rng=seed)
            seconds = time.perf_counter() - start
            plain = ransac_three_views(tracks, threshold=threshold, rng=seed)
            recovered = float((fit.inliers & given).sum() / max(given.sum(), 1))
            given_rms = inlier_rms(sequence.cameras[list(views)], tracks[:, fit.inliers])
            rows.append({"sequence": sequence.name, "triplet": views, "points": tracks.shape[1],
                         "seed": seed, "given_inliers": int(given.sum()),
                         "ransac_inliers": int(plain.inliers.sum()),
                         "ransac_recovered": float((plain.inliers & given).sum()
                                                   / max(given.sum(), 1)),
                         "inliers": int(fit.inliers.sum()), "recovered": recovered,
                         "rms": fit.rms, "given_rms": given_rms, "seconds": seconds,
                         "met": recovered >= 0.97 and fit.rms <= given_rms + RMS_SLACK})
    return rows


def real_cases(merton, house, every=1):
    """The ``cases`` of :func:`benchmark`: ``merton`` (views 1-3) and every ``every``-th triplet
    of ``house`` views with at least 30 common points (the loaded VGG sequences).

    Examples
    --------
    >>> from sixpoint.study.real.real_data import simulated_sequence
    >>> toy = simulated_sequence(n_points=30)
    >>> [views for _, views in real_cases(toy, toy)]
    [(0, 1, 2), (0, 1, 2)]
    """
    return [(merton, (0, 1, 2))] + [(house, t) for t in triplets(house)[::every]]


def table(rows):
    """The rows of :func:`benchmark` as a DataFrame without the seconds (which depend on the
    machine): one row per sequence, triplet and seed.

    Examples
    --------
    >>> from sixpoint.study.real.real_data import simulated_sequence
    >>> rows = benchmark([(simulated_sequence(n_points=30, noise=0.0), (0, 1, 2))], seeds=(0,))
    >>> table(rows)[["given_inliers", "inliers", "recovered", "met"]].to_numpy().tolist()
    [[30, 30, 1.0, True]]
    """
    frame = pd.DataFrame.from_records(rows).drop(columns="seconds")
    frame["triplet"] = frame["triplet"].map(lambda t: ",".join(map(str, t)))
    return frame.set_index(["sequence", "triplet", "seed"])


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threshold", type=float, default=2.0)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--every", type=int, default=1, help="every k-th Model House triplet")
    args = parser.parse_args(argv)
    merton, house = vgg.load_sequence("merton_college_I"), vgg.load_sequence("model_house")
    rows = benchmark(real_cases(merton, house, args.every), args.threshold, tuple(args.seeds),
                     progress=True)
    print(f"threshold {args.threshold} px, seeds {args.seeds}")
    print("| sequence | triplet | points | seed | given inliers | RANSAC (recovered) "
          "| fit_three_views (recovered) | RMS fit | RMS given | s | goal met |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['sequence']} | {','.join(map(str, r['triplet']))} | {r['points']} "
              f"| {r['seed']} | {r['given_inliers']} | {r['ransac_inliers']} "
              f"({r['ransac_recovered']:.2f}) | {r['inliers']} ({r['recovered']:.2f}) "
              f"| {r['rms']:.3f} | {r['given_rms']:.3f} | {r['seconds']:.1f} "
              f"| {'yes' if r['met'] else 'no'} |")
    recovered = np.array([r["recovered"] for r in rows])
    plain = np.array([r["ransac_recovered"] for r in rows])
    print(f"\nrows meeting the goal: {sum(r['met'] for r in rows)} of {len(rows)}; recovered "
          f"share of the given inliers: fit_three_views min {recovered.min():.2f}, median "
          f"{np.median(recovered):.2f}; plain RANSAC min {plain.min():.2f}, median "
          f"{np.median(plain):.2f}; rows with RMS at most the given cameras': "
          f"{sum(r['rms'] <= r['given_rms'] + RMS_SLACK for r in rows)} of {len(rows)}")


if __name__ == "__main__":
    main()
