"""Accuracy of the two solver routes on random generic noise-free problems (issue: solver core).

For each route prints: the median and 99.9th percentile of the worst reprojection error over
all returned real roots (px), the median relative error of the true invariants, and the share
of problems where the true solution is missing (relative error above 1e-6).

    python benchmarks/accuracy.py [--problems 100000] [--workers 2]
"""

from __future__ import annotations

import argparse
import multiprocessing

import numpy as np

from sixpoint import DegenerateConfigurationError, solve_three_views, space_invariants
from sixpoint.solve import METHODS
from sixpoint.simulation import random_problem

MISSING = 1e-6


def measure(seed: int):
    problem = random_problem(rng=seed)
    truth = np.array(space_invariants(problem.points))
    out = []
    for method in sorted(METHODS):
        try:
            solutions = solve_three_views(problem.views, method=method)
        except DegenerateConfigurationError:
            out.append((np.inf, np.inf))
            continue
        worst = 0.0
        best = np.inf
        for s in solutions:
            x = np.einsum("vij,nj->vni", s.cameras, s.points)
            worst = max(worst, np.abs(x[..., :2] / x[..., 2:] - problem.views).max())
            best = min(best, np.linalg.norm(s.invariants - truth) / np.linalg.norm(truth))
        out.append((worst, best))
    return out


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=100_000)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    with multiprocessing.Pool(args.workers) as pool:
        results = np.array(pool.map(measure, range(args.problems), chunksize=500))
    print(f"{args.problems} random generic noise-free problems (seeds 0..{args.problems - 1})")
    print("| route | median worst reproj. (px) | 99.9th pct worst reproj. (px) "
          "| median rel. error of true invariants | true solution missing |")
    print("|---|---|---|---|---|")
    for k, method in enumerate(sorted(METHODS)):
        worst, best = results[:, k, 0], results[:, k, 1]
        print(f"| {method} | {np.median(worst):.1e} | {np.percentile(worst, 99.9):.1e} "
              f"| {np.median(best):.1e} | {100 * np.mean(best > MISSING):.3f} % |")


if __name__ == "__main__":
    main()
