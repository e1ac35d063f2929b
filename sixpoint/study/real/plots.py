"""Figures of the real-image study of Sec. VI-B and VII: Tables VI and VII, the reconstructions (matplotlib; the backend is the caller's: inline in the
notebooks, ``MPLBACKEND=Agg`` under ``make``)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..report import significant

__all__ = ["plot_reconstruction", "plot_model_check", "plot_epipolar_lines", "plot_table_six", "plot_table_seven"]

NAMES = ("alpha", "beta", "gamma")


def plot_reconstruction(study, title=""):
    """Fig. 3 style: rectified projective reconstruction (stars) against the given 3-D points
    (dots), in two orthogonal projections.

    Examples
    --------
    >>> points = np.random.default_rng(0).normal(size=(10, 3))
    >>> figure = plot_reconstruction({"given": points, "rectified": points + 0.01}, "toy")
    >>> len(figure.axes)
    2
    """
    figure, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    for ax, (a, b) in zip(axes, ((0, 2), (0, 1))):
        ax.plot(study["given"][:, a], study["given"][:, b], ".", color="0.5", label="given 3-D points")
        ax.plot(study["rectified"][:, a], study["rectified"][:, b], "*", ms=4, color="tab:red",
                label="ours, rectified from three views")
        ax.set_xlabel("xyz"[a]), ax.set_ylabel("xyz"[b]), ax.set_aspect("equal", "datalim")
    axes[0].legend(fontsize=8)
    figure.suptitle(title)
    return figure


def plot_model_check(checks: dict):
    """Histograms of |relation (3) residual| for true and random six-point sets.

    Examples
    --------
    >>> import pandas as pd
    >>> table = pd.DataFrame({"kind": ["true", "random"], "residual": [1e-6, 0.1]})
    >>> len(plot_model_check({"toy": table}).axes[0].patches)
    2
    """
    figure, ax = plt.subplots(figsize=(6, 3.5))
    bins = np.logspace(-7, 0, 50)
    for label, table in checks.items():
        for kind, style in (("true", "-"), ("random", "--")):
            values = table.loc[table["kind"] == kind, "residual"]
            ax.hist(values, bins=bins, histtype="step", ls=style, density=True,
                    label=f"{label}: {kind} sets")
    ax.set_xscale("log")
    ax.set_xlabel("|normalised residual of relation (3)|")
    ax.legend(fontsize=7)
    return figure


def plot_epipolar_lines(points_i, points_j, F, size, count=12):
    """Epipolar lines in view j of ``count`` points of view i (F with x_j^T F x_i = 0).

    Examples
    --------
    >>> F = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])   # a pure x shift
    >>> points = np.array([[10.0, 20.0], [30.0, 40.0], [50.0, 60.0]])
    >>> len(plot_epipolar_lines(points, points + [5.0, 0.0], F, (100, 100), count=3).axes[0].lines)
    6
    """
    figure, ax = plt.subplots(figsize=(5, 4))
    pick = np.linspace(0, len(points_i) - 1, count).astype(int)
    lines = np.c_[points_i[pick], np.ones(count)] @ F.T
    xs = np.array([0.0, size[0]])
    for (a, b, c), p in zip(lines, points_j[pick]):
        ax.plot(xs, -(a * xs + c) / b, lw=0.7)
        ax.plot(*p, "k.")
    ax.set_xlim(0, size[0]), ax.set_ylim(size[1], 0)
    ax.set_title("epipolar lines from six-point cameras, and the matching corners")
    return figure


def plot_table_six(bands: dict):
    """Table VI's error against camera distance: the printed rows as points over each
    reading's Monte Carlo median and central 95 % band.

    ``bands`` maps a label to :func:`sixpoint.study.real.table_six.error_bands`.

    Examples
    --------
    >>> import pandas as pd
    >>> b = pd.DataFrame({"triplet": ["a", "b"], "camera_distance": [2.0, 12.0],
    ...                   "printed_error": [0.5, 0.05], "median": [1.0, 0.5], "low": [0.1, 0.05],
    ...                   "high": [5.0, 2.0]})
    >>> plot_table_six({"r": b}).axes[0].get_xlabel()
    'camera distance (about degrees)'
    """
    figure, ax = plt.subplots(figsize=(7, 4.2))
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]
    for k, ((label, frame), colour) in enumerate(zip(bands.items(), colours)):
        x = frame["camera_distance"] + 0.12 * (k - (len(bands) - 1) / 2)
        median, low, high = (significant(frame[c]) for c in ("median", "low", "high"))
        ax.errorbar(x, median, yerr=[median - low, high - median],
                    fmt="s", color=colour, markersize=4, capsize=2, alpha=0.8, label=label)
    first = next(iter(bands.values()))
    ax.plot(first["camera_distance"], first["printed_error"], "ko", markersize=6,
            label="printed")
    ax.set_yscale("log")
    ax.set_xlabel("camera distance (about degrees)")
    ax.set_ylabel("|computed - truth| (alpha, beta, gamma)")
    ax.set_title("Table VI: printed errors and each reading's median and 95 % band", fontsize=9)
    ax.legend(fontsize=7)
    figure.tight_layout()
    return figure


def plot_table_seven(tables: dict, paper):
    """Known against computed invariants for every set of six points: each labelled Table VII
    analogue (``tables``: :func:`sixpoint.study.real.real_data.table_seven`) and the paper's seven
    sets (``paper``: its printed Table VII), on a symmetric-log scale.

    Examples
    --------
    >>> from sixpoint.study.paper_tables import load_paper_table
    >>> import pandas as pd
    >>> t = pd.DataFrame({"alpha": [0.5], "beta": [1.0], "gamma": [2.0], "computed_alpha": [0.6],
    ...                   "computed_beta": [1.1], "computed_gamma": [1.9]})
    >>> len(plot_table_seven({"t": t}, load_paper_table(7)).axes)
    3
    """
    figure, axes = plt.subplots(1, 3, figsize=(12, 4))
    for ax, name in zip(axes, NAMES):
        for label, table in tables.items():
            ax.plot(table[name], table[f"computed_{name}"], ".", markersize=3, alpha=0.5,
                    label=label)
        ax.plot(paper[f"known_{name}"], paper[f"computed_{name}"], "ko", markersize=5,
                label="paper (wooden house)")
        low = min(ax.get_xlim()[0], ax.get_ylim()[0])
        high = max(ax.get_xlim()[1], ax.get_ylim()[1])
        ax.plot([low, high], [low, high], "k-", lw=0.6)
        ax.set_xscale("symlog", linthresh=1.0)
        ax.set_yscale("symlog", linthresh=1.0)
        ax.set_xlabel(f"known {name}", fontsize=8)
        ax.set_ylabel(f"computed {name}", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0].legend(fontsize=6, markerscale=2)
    figure.suptitle("Table VII: known against computed invariants, every set of six points",
                    fontsize=10)
    figure.tight_layout()
    return figure
