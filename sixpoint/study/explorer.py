"""The function behind the interactive explorer notebook (ipywidgets call it; tests too)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..error_model import first_order_sd
from .experiments import closest_in_batch, ground_truth, paper_noise, paper_points
from ..batch import solve_three_views_batch
from .rig import load_rig_parameters, nine_view_rig
from ..simulation import project
from ..solve import solve_three_views

__all__ = ["Exploration", "explore"]


@dataclass(frozen=True)
class Exploration:
    """What :func:`explore` shows: ``solutions`` (DataFrame of the real solutions of one noisy
    draw), ``first_order_sd`` (3,) at the exact views, ``monte_carlo`` (DataFrame of the closest
    solution per draw, or None) and ``figure`` (or None)."""

    solutions: pd.DataFrame
    first_order_sd: np.ndarray
    monte_carlo: pd.DataFrame | None
    figure: object | None


def explore(noise=1.5, triplet=(1, 2, 3), protocol="paper", radius_cm=None, focal_px=None,
            draws=300, rng=0, plot=True):
    """Solve one configuration of the nine-view study and report it.

    Parameters
    ----------
    noise : float
        Uniform noise +-``noise`` px.
    triplet : tuple of 3 ints
        Views 1-9.
    protocol : {"paper", "monte-carlo"}
        One scaled draw (seed 1995) or ``draws`` independent draws.
    radius_cm, focal_px : float, optional
        Override the rig's distance and focal length.
    plot : bool
        Also return a matplotlib figure of the errors.

    Returns
    -------
    Exploration

    Examples
    --------
    >>> out = explore(noise=0.5, triplet=(4, 5, 6), plot=False)
    >>> out.first_order_sd.shape, out.figure is None
    ((3,), True)
    """
    if protocol not in ("paper", "monte-carlo"):
        raise ValueError(f"`protocol` must be 'paper' or 'monte-carlo', got {protocol!r}")
    parameters = load_rig_parameters()
    if radius_cm is not None:
        parameters["radius_cm"] = float(radius_cm)
    if focal_px is not None:
        parameters["focal_px"] = float(focal_px)
    views = project(nine_view_rig(parameters), paper_points())
    index = [v - 1 for v in triplet]
    truth = ground_truth()
    noisy = views[index] + noise * paper_noise()[index]
    solutions = pd.DataFrame([{"alpha": s.invariants[0], "beta": s.invariants[1],
                               "gamma": s.invariants[2]} for s in solve_three_views(noisy)])
    monte_carlo = None
    if protocol == "monte-carlo":
        generator = np.random.default_rng(rng)
        draws_views = views[index] + generator.uniform(-noise, noise, (draws, 3, 6, 2))
        inv, counts = closest_in_batch(solve_three_views_batch(draws_views), truth)
        monte_carlo = pd.DataFrame(inv, columns=["alpha", "beta", "gamma"]).assign(n_real=counts)
    predicted = first_order_sd(views[index], truth, noise)
    figure = None
    if plot:
        import matplotlib.pyplot as plt
        figure, ax = plt.subplots(figsize=(5, 3))
        names = ["alpha", "beta", "gamma"]
        if monte_carlo is not None:
            ax.boxplot([monte_carlo[n] - truth[k] for k, n in enumerate(names)], showfliers=False)
        ax.errorbar(np.arange(1, 4), np.zeros(3), yerr=predicted, fmt="none", color="tab:red",
                    capsize=6, label="first-order +-sd")
        if len(solutions):
            ax.plot(np.arange(1, 4), solutions.loc[
                np.argmin(np.linalg.norm(solutions.to_numpy() - truth, axis=1))].to_numpy() - truth,
                "ko", label="closest solution, one draw")
        ax.set_xticks([1, 2, 3], names)
        ax.set_ylabel("computed - truth")
        ax.legend(fontsize=7)
    return Exploration(solutions, predicted, monte_carlo, figure)
