"""Speed of the six-point solver against a peer measured in the same run.

One core (the script restarts itself with the thread counts pinned to 1).  Prints microseconds per solve for
the scalar call and for the batch solver at N = 10^3 .. 10^6, the peer -- OpenCV's
``findFundamentalMat(..., cv2.FM_7POINT)`` per call on seven points, the two-view minimal
solver -- and the ratios, plus the peak memory per problem of the batch (tracemalloc).  Each time is
the best of ``--repeat`` runs; the peer's runs alternate with the batch's (two calls each, the
second warm), so that both see the machine in the same state, and its best run is the one compared.

At N <= 10^4 the time per solve is higher: a few hundred numpy calls per chunk, and the page
faults of freshly mapped temporaries (glibc returns freed memory to the system between calls;
``GLIBC_TUNABLES=glibc.malloc.mmap_threshold=100000000:glibc.malloc.trim_threshold=1000000000``
keeps it, as ``profile_kernel`` does).  Times vary by about 10 % between runs on a quiet host, and
much more on a shared one: compare ratios from one run, not times from two.

    python -m sixpoint.benchmarks.speed [--max-n 1000000] [--repeat 5]
"""

import argparse
import time
import tracemalloc

import numpy as np

from sixpoint import solve_three_views, solve_three_views_batch
from sixpoint.benchmarks import ONE_CORE, restart_with
from sixpoint.simulation import random_problem


def best_time(function, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def generic_views(count, rng=0):
    """``count`` problems: a pool of generic problems, tiled, with a little noise each."""
    rng = np.random.default_rng(rng)
    pool = np.stack([random_problem(rng=s).views for s in range(1000)])
    views = pool[np.arange(count) % len(pool)]
    return views + rng.uniform(-0.5, 0.5, views.shape)


class Peer:
    """OpenCV's seven-point solver on ``calls`` problems, timed whenever asked; ``best`` is the
    fastest run so far (us per call), so that runs between the batch timings share the machine's
    state with them."""

    def __init__(self, calls=2000):
        import cv2
        problems = [random_problem(rng=s, n_points=7, n_views=2) for s in range(calls)]
        pairs = [(p.views[0].astype(np.float64), p.views[1].astype(np.float64)) for p in problems]
        self.run = lambda: [cv2.findFundamentalMat(a, b, cv2.FM_7POINT) for a, b in pairs]
        self.calls, self.version, self.best = calls, cv2.__version__, np.inf
        self.run()

    def time(self, repeat=1):
        self.best = min(self.best, best_time(self.run, repeat) / self.calls * 1e6)
        return self.best


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=10 ** 6)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--scaling-n", type=int, default=2 * 10 ** 5)
    args = parser.parse_args(argv)
    try:
        from threadpoolctl import threadpool_info
        threads = {i["internal_api"]: i["num_threads"] for i in threadpool_info()}
    except ImportError:
        threads = "threadpoolctl not installed; thread variables set to 1"
    print(f"threads: {threads}")
    peer = Peer()
    peer.time(args.repeat)
    scalar_views = generic_views(300)
    solve_three_views(scalar_views[0])
    scalar = best_time(lambda: [solve_three_views(v) for v in scalar_views], args.repeat)
    scalar = scalar / len(scalar_views) * 1e6
    rows = [("solve_three_views (scalar)", 1, scalar, "-")]
    n = 1000
    while n <= args.max_n:
        views = generic_views(n)
        solve_three_views_batch(views[:10])
        times = []
        # the batch and the peer in turn; the batch twice, the second call warm
        for _ in range(args.repeat):
            times.append(best_time(lambda: solve_three_views_batch(views), 2))
            peer.time()
        tracemalloc.start()
        solve_three_views_batch(views)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        rows.append(("solve_three_views_batch", n, min(times) / n * 1e6, f"{peak / n:.0f}"))
        n *= 10
    print(f"peer: OpenCV {peer.version} findFundamentalMat(FM_7POINT), 7 points, per call "
          "(the best of its runs, which alternate with the batch's)")
    print("| solver | N | us per solve | peer / this | peak memory per problem (B) |")
    print("|---|---|---|---|---|")
    print(f"| OpenCV FM_7POINT (peer) | 1 | {peer.best:.2f} | 1.00 | - |")
    for name, count, per_solve, memory in rows:
        digits = 1 if count == 1 else 3
        print(f"| {name} | {count} | {per_solve:.{digits}f} | {peer.best / per_solve:.3g} "
              f"| {memory} |")


    print()
    print(scaling_and_overheads(args.scaling_n, args.repeat))


def scaling_and_overheads(n, repeat):
    """The batch's thread scaling (``workers``), the cost of ``return_cameras`` and the error
    model's batched Jacobian against 72 scalar solves, alternated and beside their goals."""
    from sixpoint import closest_solution
    from sixpoint.error_model import invariant_jacobian

    views = generic_views(n)
    one, two = (solve_three_views_batch(views, workers=w) for w in (1, 2))
    identical = all(np.array_equal(getattr(one, f), getattr(two, f), equal_nan=True)
                    for f in ("invariants", "counts", "residuals"))
    timed = {"workers=1": [], "workers=2": [], "cameras": [], "no cameras": []}
    for _ in range(repeat):
        timed["workers=1"].append(best_time(lambda: solve_three_views_batch(views), 1))
        timed["workers=2"].append(best_time(lambda: solve_three_views_batch(views, workers=2), 1))
        timed["no cameras"].append(best_time(lambda: solve_three_views_batch(views[:10 ** 5]), 1))
        timed["cameras"].append(best_time(
            lambda: solve_three_views_batch(views[:10 ** 5], return_cameras=True), 1))
    problem = random_problem(rng=0)
    truth = closest_solution(solve_three_views(problem.views), np.zeros(3)).invariants

    def scalar_jacobian(step=1e-5):
        for k in range(36):
            delta = np.zeros(36)
            delta[k] = step
            for sign in (1, -1):
                closest_solution(solve_three_views(problem.views + sign * delta.reshape(3, 6, 2)),
                                 truth)
    batched, scalar = [], []
    for _ in range(repeat):
        batched.append(best_time(lambda: invariant_jacobian(problem.views, truth), 3))
        scalar.append(best_time(scalar_jacobian, 1))
    speedup = min(timed["workers=1"]) / min(timed["workers=2"])
    overhead = min(timed["cameras"]) / min(timed["no cameras"])
    return "\n".join([
        "| measure | min | median | goal | met |", "|---|---|---|---|---|",
        f"| workers=2 / workers=1 speed-up, N = {n} (results identical: {identical}) "
        f"| {speedup:.2f}x | {np.median(timed['workers=1']) / np.median(timed['workers=2']):.2f}x "
        f"| >= 1.7x | {'yes' if speedup >= 1.7 else 'no'} |",
        f"| return_cameras=True / False, N = 10^5 | {overhead:.2f}x "
        f"| {np.median(timed['cameras']) / np.median(timed['no cameras']):.2f}x | <= 1.5x "
        f"| {'yes' if overhead <= 1.5 else 'no'} |",
        f"| error-model Jacobian, batched (ms) | {min(batched) * 1e3:.2f} "
        f"| {np.median(batched) * 1e3:.2f} | | |",
        f"| error-model Jacobian, 72 scalar solves (ms) | {min(scalar) * 1e3:.1f} "
        f"| {np.median(scalar) * 1e3:.1f} | | |",
        f"| speed-up | {min(scalar) / min(batched):.0f}x "
        f"| {np.median(scalar) / np.median(batched):.0f}x | >= 20x "
        f"| {'yes' if min(scalar) / min(batched) >= 20 else 'no'} |"])


if __name__ == "__main__":
    restart_with(__spec__.name, ONE_CORE)
    main()
