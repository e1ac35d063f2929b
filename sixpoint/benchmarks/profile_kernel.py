"""Where the batch solver's time goes: the marginal cost of each kernel stage.

Each stage in turn is replaced by a stand-in that returns its result for the chunk without
computing it (the first call's result, cached by input shape), and the drop in time per solve is
its cost, measured alternately with the whole solve (best of ``--repeat`` each).  The stages overlap
in their use of the cache, so the costs need not add up to the total.  One core, N = 10^5 generic
problems, and glibc told to keep freed memory (:data:`ALLOCATOR`; the script restarts itself with
it), so that page faults, which a stand-in's cached arrays would change, are left out.  The
line-level view came from line_profiler, which is not a dependency of the project.

    python -m sixpoint.benchmarks.profile_kernel [--problems 100000]
"""

import argparse
import time

import sixpoint.batch as batch
import sixpoint.kernel as kernel
from sixpoint.benchmarks import ONE_CORE, restart_with
from sixpoint.benchmarks.speed import generic_views
from sixpoint.routes import p5_pencil

STAGES = [  # (name, module, attribute)
    ("kernel_layout", batch, "kernel_layout"),
    ("canonical_views (Appendix)", kernel, "canonical_views"),
    ("invariants_from_coordinates", kernel, "invariants_from_coordinates"),
    ("normalize_relative_invariants", kernel, "normalize_relative_invariants"),
    ("pencil_cubic (route p5)", p5_pencil, "pencil_cubic"),
    ("homogeneous_cubic_roots", kernel, "homogeneous_cubic_roots"),
    ("pencil_points (route p5)", p5_pencil, "pencil_points"),
    ("reprojection_residuals (certificates)", kernel, "reprojection_residuals"),
    ("_collect (sort, outputs)", batch, "_collect"),
]


def per_solve(views):
    start = time.perf_counter()
    batch.solve_three_views_batch(views)
    return (time.perf_counter() - start) / len(views) * 1e6


def stand_in(function):
    cache = {}

    def cached(*args, **kwargs):
        key = tuple(getattr(a, "shape", None) for a in args)
        if key not in cache:
            cache[key] = function(*args, **kwargs)
        return cache[key]
    return cached


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=100_000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)
    views = generic_views(args.problems)
    batch.solve_three_views_batch(views[:1000])
    rows, totals = [], []
    for name, module, attribute in STAGES:
        # the stage's cost: the whole solve against the solve with the stage stood in for,
        # alternated so that the machine's drift falls on both alike; the best of each
        original, replaced = getattr(module, attribute), stand_in(getattr(module, attribute))
        whole, without = [], []
        try:
            for _ in range(args.repeat):
                whole.append(per_solve(views))
                setattr(module, attribute, replaced)
                without.append(per_solve(views))
                setattr(module, attribute, original)
        finally:
            setattr(module, attribute, original)
        totals.append(min(whole))
        rows.append((name, min(whole) - min(without)))
    total = min(totals)
    print(f"{args.problems} problems, default route: {total:.3f} us per solve")
    print("| stage | us per solve | share |\n|---|---|---|")
    for name, cost in rows:
        print(f"| {name} | {cost:.3f} | {cost / total:.0%} |")

#: glibc keeps freed memory instead of returning it to the system: without it the page faults of
#: fresh temporaries depend on the order of allocations, which a stand-in changes
ALLOCATOR = "glibc.malloc.mmap_threshold=100000000:glibc.malloc.trim_threshold=1000000000"

if __name__ == "__main__":
    restart_with(__spec__.name, {**ONE_CORE, "GLIBC_TUNABLES": ALLOCATOR})
    print(f"GLIBC_TUNABLES={ALLOCATOR}")
    main()
