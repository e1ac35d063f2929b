"""The self-calibration of :mod:`sixpoint.self_calibration` against image noise."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..._validation import DegenerateConfigurationError
from ...invariants import space_invariants
from ...self_calibration import self_calibrate
from ...simulation import random_problem
from ...solve import closest_solution, solve_three_views

__all__ = ["noise_study"]


def noise_study(levels=(0.0, 0.1, 0.5, 1.0), problems=100, rng=0):
    """Median relative focal-length error of :func:`self_calibrate` on random generic problems
    (six points, three cameras, focal 800 px, principal point known), against uniform noise;
    the solution closest to the truth is used.

    Examples
    --------
    >>> noise_study(levels=(0.0,), problems=3).loc[0, "within_5pct"]
    np.float64(1.0)
    """
    generator = np.random.default_rng(rng)
    records = []
    for noise in levels:
        errors = []
        for _ in range(problems):
            problem = random_problem(rng=generator)
            views = problem.views + generator.uniform(-noise, noise, problem.views.shape)
            truth = np.array(space_invariants(problem.points))
            try:
                solution = closest_solution(solve_three_views(views), truth)
            except ValueError:
                continue
            try:
                focal = self_calibrate(solution.cameras, (256, 256)).focal
            except DegenerateConfigurationError:
                focal = np.inf                       # counted as a failure
            errors.append(abs(focal - 800) / 800)
        errors = np.array(errors)
        records.append({"noise": noise, "median_rel_focal_error": float(np.median(errors)),
                        "within_5pct": float(np.mean(errors < 0.05)),
                        "failed": float(np.mean(~np.isfinite(errors)))})
    return pd.DataFrame.from_records(records)
