"""Accuracy of the two solver routes on random generic noise-free problems.

For each route prints: the median and 99.9th percentile of the worst reprojection error over
all returned real roots (px), the same for the true root alone, the median relative error of
the true invariants, and the share of problems where the true solution is missing (relative
error above 1e-6).  Then the certificates: the largest residual of a returned root relative to
the image scale, against the tolerance ``sixpoint.kernel.RESIDUAL_TOLERANCE``; how many generic
problems are flagged; how many true roots the route finds but the certificate rejects.  A second table explains the tail: the worst roots are spurious solutions
whose camera centre nearly coincides with one of the six points, so that ``|P X| / (|P| |X|)``
is small and any double-precision evaluation of ``P X`` loses digits; the point that carries the
largest error is counted (almost always 5 or 6, whose images are sums of P's columns).  Uses the
batch solver, which is the same formulation as the scalar one (tested to agree).

    python -m sixpoint.benchmarks.accuracy [--problems 100000]
"""

from __future__ import annotations

import argparse

import numpy as np

from sixpoint import solve_three_views_batch, space_invariants
from sixpoint.kernel import RESIDUAL_TOLERANCE, kernel_layout, solve_kernel
from sixpoint.routes import ROUTES
from sixpoint.simulation import random_problem
from sixpoint.solve import canonical_points

MISSING = 1e-6


def problems(count: int):
    generated = [random_problem(rng=seed) for seed in range(count)]
    views = np.stack([p.views for p in generated])
    truth = np.array([space_invariants(p.points) for p in generated])
    return views, truth


def measure(views, truth, method):
    result = solve_three_views_batch(views, method=method, return_cameras=True)
    inv = result.invariants                                                  # (N, 3, 3)
    points = result.points
    basis = canonical_points(np.zeros(4))[:5]                               # points 1-5
    frame = np.concatenate([np.broadcast_to(basis, inv.shape[:2] + (5, 4)), points[..., None, :]],
                           axis=-2)                                          # (N, 3, 6, 4)
    x = np.einsum("nrvij,nrpj->nrvpi", result.cameras, frame)
    scale = np.linalg.norm(result.cameras, axis=(-2, -1))[..., None] * np.linalg.norm(
        frame, axis=-1)[:, :, None, :]
    conditioning = np.min((np.linalg.norm(x, axis=-1) / scale).reshape(len(x), 3, -1), -1)
    per_point = np.abs(x[..., :2] / x[..., 2:] - views[:, None]).max(axis=(2, 4))  # (N, 3, 6)
    error = per_point.max(axis=2)                                                  # (N, 3)
    relative = np.linalg.norm(inv - truth[:, None], axis=-1) / np.linalg.norm(truth, axis=-1)[:, None]
    best = np.nanargmin(np.where(np.isnan(relative), np.inf, relative), axis=1)
    rows = np.arange(len(views))
    worst_root = np.nanargmax(np.where(np.isnan(error), -1, error), axis=1)
    worst_point = np.argmax(np.nan_to_num(per_point[rows, worst_root], nan=-1.0), axis=1)
    scale = np.abs(views).max(axis=(1, 2, 3))
    return {"worst": np.nanmax(error, axis=1), "true": error[rows, best],
            "relative": relative[rows, best], "conditioning": conditioning[rows, worst_root],
            "worst_point": worst_point + 1, "flagged": int(result.degenerate.sum()),
            "certificate": np.nanmax(result.residuals / scale[:, None]),
            "lost": lost_to_certificate(views, truth, method, relative[rows, best])}


def lost_to_certificate(views, truth, method, returned_relative):
    """Problems whose true root is among the route's real roots but not returned."""
    lost = 0
    for start in range(0, len(views), 8192):
        chunk = slice(start, start + 8192)
        raw = solve_kernel(kernel_layout(views[chunk]), method, complex_roots=False)
        real = raw["is_real"] & raw["finite"]                                # (3, n)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = raw["points"][:3] / raw["points"][3]                       # (3, 3, n)
        t = truth[chunk].T[:, None]
        relative = np.linalg.norm(inv - t, axis=0) / np.linalg.norm(t, axis=0)
        found = np.any(real & (relative <= MISSING), axis=0)
        lost += int(np.sum(found & ~(returned_relative[chunk] <= MISSING)))
    return lost
    # (padding rows are NaN throughout; nan-aware reductions skip them)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=100_000)
    args = parser.parse_args(argv)
    views, truth = problems(args.problems)
    print(f"{args.problems} random generic noise-free problems (seeds 0..{args.problems - 1})")
    print("| route | median worst reproj. (px) | 99.9th pct worst reproj. (px) "
          "| 99.9th pct, true root only (px) | median rel. error of true invariants "
          "| true solution missing |")
    print("|---|---|---|---|---|---|")
    results = {}
    for method in sorted(ROUTES):
        r = results[method] = measure(views, truth, method)
        missing = ~(r["relative"] <= MISSING)
        print(f"| {method} | {np.median(r['worst']):.1e} | {np.percentile(r['worst'], 99.9):.1e} "
              f"| {np.percentile(r['true'], 99.9):.1e} | {np.median(r['relative']):.1e} "
              f"| {100 * np.mean(missing):.3f} % |")
    print()
    print(f"Certificates (tolerance {RESIDUAL_TOLERANCE:g} of the image scale, the largest "
          "absolute input coordinate)")
    print("| route | largest residual of a returned root / scale | generic problems flagged "
          "| true roots lost to the tolerance |\n|---|---|---|---|")
    for method in sorted(ROUTES):
        r = results[method]
        print(f"| {method} | {r['certificate']:.1e} | {r['flagged']} | {r['lost']} |")
    print()
    print("Tail of the default route (p5): problems whose worst root exceeds 1e-9 px, against the "
          "projection conditioning min |P X| / (|P| |X|) of that root")
    r = results["p5"]
    tail = r["worst"] > 1e-9
    print(f"| | problems | median conditioning |\n|---|---|---|\n"
          f"| worst root > 1e-9 px | {tail.sum()} | {np.median(r['conditioning'][tail]):.1e} |\n"
          f"| worst root <= 1e-9 px | {(~tail).sum()} | {np.median(r['conditioning'][~tail]):.1e} |")
    points = np.bincount(r["worst_point"][tail], minlength=7)[1:]
    print("Point with the largest error in those problems (points 1-4 are the basis, each imaged "
          "by one column of P; points 5 and 6 by sums of columns): "
          + ", ".join(f"point {k + 1}: {count}" for k, count in enumerate(points)))


if __name__ == "__main__":
    main()
