"""The function behind the interactive explorer notebook (ipywidgets call it; tests too)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..error_model import first_order_sd
from .experiments import closest_in_batch, ground_truth, paper_noise, paper_points
from ..batch import solve_three_views_batch
from ..solve import solve_three_views

__all__ = ["Exploration", "explore", "widget"]


@dataclass(frozen=True)
class Exploration:
    """What :func:`explore` shows: ``solutions`` (DataFrame of the real solutions of one noisy
    draw), ``first_order_sd`` (3,) at the exact views, ``monte_carlo`` (DataFrame of the closest
    solution per draw, or None) and ``figure`` (or None)."""

    solutions: pd.DataFrame
    first_order_sd: np.ndarray
    monte_carlo: pd.DataFrame | None
    figure: object | None


def explore(noise=1.5, triplet=(1, 2, 3), protocol="one_draw", radius_cm=None, focal_px=None,
            draws=300, rng=0, plot=True, rig="guess_60cm"):
    """Solve one configuration of the nine-view study and report it.

    Parameters
    ----------
    noise : float
        The noise level k (px).
    triplet : tuple of 3 ints
        Views 1-9.
    protocol : str
        ``"one_draw"`` (one uniform draw scaled by k, seed 1995, the stand-in for the paper's
        unknown draw), ``"monte-carlo"`` (``draws``
        independent uniform draws), or a noise reading of notebook 08 (a key of
        :data:`sixpoint.study.noise_readings.READINGS`: one realisation shown, ``draws`` in the
        Monte Carlo).
    radius_cm, focal_px : float, optional
        Override the rig's distance and focal length.
    rig : str
        A labelled rig of ``data/rig/`` (:func:`sixpoint.study.rig_fit.load_rigs`).
    plot : bool
        Also return a figure: the rig in 3-D with the triplet highlighted, the three images with
        the six points and their noisy positions, and the solutions beside the truth with the
        first-order +-sd.

    Returns
    -------
    Exploration

    Examples
    --------
    >>> out = explore(noise=0.5, triplet=(4, 5, 6), plot=False)
    >>> out.first_order_sd.shape, out.figure is None
    ((3,), True)
    >>> explore(noise=1.5, protocol="shared_scaled", draws=20, plot=False).monte_carlo.shape
    (20, 4)
    """
    from .noise_readings import READINGS
    from .rig_fit import rig_views, variant_overrides

    if protocol not in ("one_draw", "monte-carlo", *READINGS):
        raise ValueError(f"`protocol` must be 'one_draw', 'monte-carlo' or a noise reading "
                         f"{sorted(READINGS)}, got {protocol!r}")
    overrides = variant_overrides(rig)
    if radius_cm is not None:
        overrides["radius_cm"] = float(radius_cm)
    if focal_px is not None:
        overrides["focal_px"] = float(focal_px)
    views = rig_views(**overrides)
    index = [v - 1 for v in triplet]
    truth = ground_truth()
    exact = views[index]
    if protocol in READINGS:
        reading = READINGS[protocol]
        unit = reading.unit(np.random.default_rng(rng), draws, len(views))[:, index]
        noisy_draws = reading.perturb(exact, unit, noise)
        noisy = noisy_draws[0]
    else:
        noisy = exact + noise * paper_noise()[index]
        noisy_draws = exact + np.random.default_rng(rng).uniform(-noise, noise, (draws, 3, 6, 2))
    solutions = pd.DataFrame([{"alpha": s.invariants[0], "beta": s.invariants[1],
                               "gamma": s.invariants[2]} for s in solve_three_views(noisy)])
    monte_carlo = None
    if protocol != "one_draw":
        inv, counts = closest_in_batch(solve_three_views_batch(noisy_draws), truth)
        monte_carlo = pd.DataFrame(inv, columns=["alpha", "beta", "gamma"]).assign(n_real=counts)
    predicted = (_reading_sd(exact, truth, noise, protocol) if protocol in READINGS
                 else first_order_sd(exact, truth, noise))
    figure = _figure(overrides, index, exact, noisy, solutions, monte_carlo, predicted,
                     truth) if plot else None
    return Exploration(solutions, predicted, monte_carlo, figure)


def _reading_sd(views, truth, noise, reading):
    from ..error_model import invariant_jacobian
    from .noise_readings import noise_covariance
    J = invariant_jacobian(views, truth)
    return np.sqrt(np.diag(J @ noise_covariance(reading) @ J.T)) * noise


def _figure(overrides, index, exact, noisy, solutions, monte_carlo, predicted, truth):
    import matplotlib.pyplot as plt

    from .rig import load_rig_parameters, rig_centres

    parameters = {**load_rig_parameters(), **overrides}
    parameters["azimuth_steps_deg"] = [parameters.pop("direction", 1) * step
                                       for step in parameters["azimuth_steps_deg"]]
    figure = plt.figure(figsize=(12, 3.4))
    ax = figure.add_subplot(1, 5, 1, projection="3d")
    centres, points = rig_centres(parameters), paper_points()
    ax.scatter(*points.T, color="k", s=8)
    chosen = np.isin(np.arange(9), index)
    ax.scatter(*centres[~chosen].T, color="0.7", marker="^")
    ax.scatter(*centres[chosen].T, color="tab:red", marker="^")
    ax.set_title("rig (triplet in red)", fontsize=9)
    ax.set_xticks([]), ax.set_yticks([]), ax.set_zticks([])
    for k in range(3):
        image = figure.add_subplot(1, 5, k + 2)
        image.scatter(*exact[k].T, color="k", s=12, label="exact")
        image.scatter(*noisy[k].T, color="tab:red", s=12, marker="x", label="noisy")
        for p, (x, y) in enumerate(exact[k], start=1):
            image.annotate(str(p), (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
        image.set_title(f"view {index[k] + 1}", fontsize=9)
        image.invert_yaxis()
        image.set_aspect("equal", adjustable="datalim")
        image.tick_params(labelsize=7)
    image.legend(fontsize=7)
    ax = figure.add_subplot(1, 5, 5)
    names = ["alpha", "beta", "gamma"]
    if monte_carlo is not None:
        ax.boxplot([monte_carlo[n].dropna() - truth[k] for k, n in enumerate(names)],
                   showfliers=False)
    ax.errorbar(np.arange(1, 4), np.zeros(3), yerr=predicted, fmt="none", color="tab:red",
                capsize=6, label="first-order +-sd")
    if len(solutions):
        ax.plot(np.arange(1, 4), solutions.to_numpy().T - truth[:, None], "o", color="0.6",
                markersize=4)
        best = np.argmin(np.linalg.norm(solutions.to_numpy() - truth, axis=1))
        ax.plot(np.arange(1, 4), solutions.loc[best].to_numpy() - truth, "ko",
                label="closest solution")
    ax.set_xticks([1, 2, 3], names)
    ax.set_ylabel("computed - truth", fontsize=8)
    ax.legend(fontsize=7)
    figure.tight_layout()
    plt.close(figure)                 # shown once, by whoever displays it
    return figure


def widget():
    """The explorer's controls (ipywidgets) around :func:`explore`: the noise level on the paper's
    levels, the triplet, every protocol and noise reading, the labelled rig, and its distance and
    focal length (0: the rig's own).  Each update prints the solutions and the first-order sd and
    shows the figure once.

    Examples
    --------
    >>> import contextlib, io
    >>> with contextlib.redirect_stdout(io.StringIO()):      # it runs one update at once
    ...     controls = widget()
    >>> [c.description for c in controls.children[:4]]
    ['noise', 'triplet', 'protocol', 'rig']
    >>> controls.children[0].min, controls.children[0].max, controls.children[0].step
    (0.5, 5.5, 1.0)
    """
    import ipywidgets as widgets
    from IPython.display import display

    from .noise_readings import READINGS
    from .rig_fit import load_rigs

    def show(noise, triplet, protocol, rig, radius_cm, focal_px):
        result = explore(noise, tuple(int(v) for v in triplet.split(",")), protocol,
                         radius_cm or None, focal_px or None, rig=rig)
        print(result.solutions.round(6).to_string())
        print("first-order sd:", result.first_order_sd.round(4))
        display(result.figure)

    return widgets.interactive(
        show, noise=widgets.FloatSlider(value=1.5, min=0.5, max=5.5, step=1.0),
        triplet=["1,2,3", "4,5,6", "7,8,9", "1,5,9"],
        protocol=["one_draw", "monte-carlo", *READINGS], rig=list(load_rigs()),
        radius_cm=widgets.FloatSlider(value=0, min=0, max=500, step=10),
        focal_px=widgets.FloatSlider(value=0, min=0, max=3500, step=100))
