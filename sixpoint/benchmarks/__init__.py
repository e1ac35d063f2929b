"""Benchmarks of the solver library, run as ``python -m sixpoint.benchmarks.NAME``:
``accuracy`` (both routes on 10^5 generic problems, with the certificates), ``speed`` (against
OpenCV's seven-point solver measured in the same run) and ``profile_kernel`` (each kernel
stage's marginal cost).  ``make benchmark`` runs all three."""

import os
import sys

#: One core: the thread counts of the BLAS and OpenMP pools.
ONE_CORE = {name: "1" for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}


def restart_with(module: str, environment: dict) -> None:
    """Restart ``python -m module`` with ``environment`` unless it is already in force (thread
    pools and glibc read theirs once, when numpy or the process starts, which ``-m`` has
    already done by the time a benchmark module runs)."""
    if any(os.environ.get(name) != value for name, value in environment.items()):
        os.environ.update(environment)
        os.execv(sys.executable, [sys.executable, "-m", module] + sys.argv[1:])
