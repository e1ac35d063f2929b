"""Benchmarks of the solver library, run as ``python -m sixpoint.benchmarks.NAME``:
``accuracy`` (both routes on 10^5 generic problems, with the certificates), ``speed`` (against
OpenCV's seven-point solver measured in the same run) and ``profile_kernel`` (each kernel
stage's marginal cost).  ``make benchmark`` runs all three."""
