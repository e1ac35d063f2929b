"""Figures of the simulation study of Sec. VI-A: the rig, Tables I-V and their readings (matplotlib; the backend is the caller's: inline in the
notebooks, ``MPLBACKEND=Agg`` under ``make``)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .experiments import ground_truth, paper_points
from .rig import load_rig_parameters, rig_centres
from ..report import significant

__all__ = ["plot_rig", "plot_noise_sweep", "plot_unique_share", "plot_distance", "plot_search", "plot_entry_bands", "plot_profiles",
           "plot_printed_entries"]

NAMES = ("alpha", "beta", "gamma")


def plot_rig(parameters=None):
    """The nine camera centres, their viewing directions and the six points, in 3-D.

    Examples
    --------
    >>> plot_rig().axes[0].get_title()
    'Simulated nine-view rig and the six points'
    """
    parameters = load_rig_parameters() if parameters is None else parameters
    centres = rig_centres(parameters)
    target = np.asarray(parameters["target_cm"])
    figure = plt.figure(figsize=(6, 5))
    ax = figure.add_subplot(projection="3d")
    points = paper_points()
    ax.scatter(*points.T, color="k")
    for k, p in enumerate(points, start=1):
        ax.text(*p, f" {k}")
    ax.scatter(*centres.T, color="tab:blue", marker="^")
    for v, c in enumerate(centres, start=1):
        ax.plot(*np.c_[c, c + 0.15 * (target - c)], color="tab:blue")
        ax.text(*c, f" {v}", color="tab:blue")
    ax.set_xlabel("x (cm)"), ax.set_ylabel("y (cm)"), ax.set_zlabel("z (cm)")
    ax.set_title("Simulated nine-view rig and the six points")
    return figure


def plot_noise_sweep(ours: dict, paper: dict, monte_carlo: dict):
    """Error of each invariant against noise for each triplet: the paper's printed values,
    our one-draw-protocol row, and the Monte Carlo 5-95 % band and median.

    Examples
    --------
    >>> from sixpoint.study.simulated.experiments import noise_table, monte_carlo_table
    >>> from sixpoint.study.paper_tables import load_paper_table
    >>> ours = {"1,2,3": noise_table((1, 2, 3), levels=(0.5, 1.5))}
    >>> mc = {"1,2,3": monte_carlo_table((1, 2, 3), levels=(0.5, 1.5), draws=10)}
    >>> len(plot_noise_sweep(ours, {"1,2,3": load_paper_table(3)}, mc).axes)
    3
    """
    truth = ground_truth()
    figure, axes = plt.subplots(3, len(ours), figsize=(4 * len(ours), 8), sharex=True,
                                squeeze=False)
    for col, label in enumerate(ours):
        for row, name in enumerate(NAMES):
            ax = axes[row, col]
            mc = monte_carlo[label]
            ax.fill_between(mc["noise"], mc[f"{name}_p05"] - truth[row],
                            mc[f"{name}_p95"] - truth[row], alpha=0.25, label="Monte Carlo 5-95 %")
            ax.plot(mc["noise"], mc[f"{name}_p50"] - truth[row], "-", label="Monte Carlo median")
            ax.plot(ours[label]["noise"], ours[label][name] - truth[row], "o-",
                    label="ours, one draw scaled")
            ax.plot(paper[label]["noise"], paper[label][name] - truth[row], "ks--",
                    label="paper (printed)")
            ax.axhline(0, color="grey", lw=0.5)
            ax.set_title(f"{{{label}}}: {name} - truth")
            if row == 2:
                ax.set_xlabel("uniform noise +-k (px)")
    axes[0, 0].legend(fontsize=7)
    figure.tight_layout()
    return figure


def plot_unique_share(monte_carlo: dict):
    """Share of draws with a unique real solution against noise, per triplet.

    Examples
    --------
    >>> import pandas as pd
    >>> figure = plot_unique_share({"1,2,3": pd.DataFrame({"noise": [0.5, 1.5], "unique_share": [0.1, 0.2]})})
    >>> figure.axes[0].get_ylabel()
    'share with one real solution'
    """
    figure, ax = plt.subplots(figsize=(5, 3.5))
    for label, mc in monte_carlo.items():
        ax.plot(mc["noise"], mc["unique_share"], "o-", label=f"{{{label}}}")
    ax.set_xlabel("uniform noise +-k (px)")
    ax.set_ylabel("share with one real solution")
    ax.set_ylim(0, 1)
    ax.legend()
    return figure


def plot_distance(study):
    """Median relative error against the triplet's camera spread, all 84 triplets.

    Examples
    --------
    >>> import pandas as pd
    >>> study = pd.DataFrame({"spread_deg": [10, 20], "median_rel_error": [0.1, 0.05], "unique_share": [0, 1]})
    >>> plot_distance(study).axes[0].get_yscale()
    'log'
    """
    figure, ax = plt.subplots(figsize=(5, 3.5))
    sc = ax.scatter(study["spread_deg"], study["median_rel_error"], c=study["unique_share"],
                    cmap="viridis", vmin=0, vmax=1)
    figure.colorbar(sc, label="share unique")
    ax.set_yscale("log")
    ax.set_xlabel("largest angle between the triplet's cameras (deg)")
    ax.set_ylabel("median relative error of (alpha, beta, gamma)")
    return figure


def plot_search(table, alpha=0.05):
    """The crossed search at a glance: for each level of each factor (and each rig), the share
    of readings the selection fingerprints do not reject at ``alpha``, and the largest
    selection p.

    ``table``: :func:`sixpoint.study.simulated.protocol.search`.

    Examples
    --------
    >>> import pandas as pd
    >>> from sixpoint.study.simulated.protocol import FACTORS
    >>> t = pd.DataFrame({"rig": ["r", "s"], **{f: [v[0], v[-1]] for f, v in FACTORS.items()},
    ...                   "p_selection": [0.2, 0.01]})
    >>> len(plot_search(t).axes)
    8
    """
    from .protocol import FACTORS

    factors = ["rig", *FACTORS]
    figure, axes = plt.subplots(2, 4, figsize=(13, 5.5))
    for ax, factor in zip(axes.ravel(), factors):
        levels = list(dict.fromkeys(table[factor])) if factor == "rig" else list(FACTORS[factor])
        groups = [table[table[factor] == level]["p_selection"] for level in levels]
        share = [float(np.mean(g > alpha)) if len(g) else 0.0 for g in groups]
        best = [float(g.max()) if len(g) else 0.0 for g in groups]
        y = np.arange(len(levels))
        ax.barh(y, share, color="tab:blue", label=f"share with p > {alpha:g}")
        ax.plot(best, y, "k|", markersize=12, label="largest p")
        ax.set_yticks(y, [str(level) for level in levels], fontsize=8)
        ax.set_xlim(0, 1)
        ax.invert_yaxis()
        ax.set_title(factor, fontsize=9)
        ax.tick_params(axis="x", labelsize=7)
    axes.ravel()[0].legend(fontsize=7, loc="lower right")
    figure.suptitle(f"{len(table)} readings x rigs: the selection fingerprints (Tables I, III, "
                    "IV), two-sided", fontsize=10)
    figure.tight_layout()
    return figure


def plot_entry_bands(bands: dict):
    """log |computed - truth| against the noise level for Tables III-V: the printed values as
    points over each reading's central 95 % Monte Carlo band.

    ``bands`` maps a label to :func:`sixpoint.study.simulated.protocol.entry_bands`.

    Examples
    --------
    >>> import pandas as pd
    >>> rows = [{"table": t, "row": f"+-{k}", "invariant": n, "printed": 0.5, "abs_low": 1e-3,
    ...          "abs_high": 1e-1, "printed_abs": 1e-2} for t in ("III", "IV", "V")
    ...         for k in (0.5, 1.5) for n in NAMES]
    >>> len(plot_entry_bands({"r": pd.DataFrame(rows)}).axes)
    9
    """
    figure, axes = plt.subplots(3, 3, figsize=(11, 8), sharex=True)
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
    for r, table in enumerate(("III", "IV", "V")):
        for c, name in enumerate(NAMES):
            ax = axes[r, c]
            for (label, frame), colour in zip(bands.items(), colours):
                rows = frame[(frame["table"] == table) & (frame["invariant"] == name)]
                k = rows["row"].str.replace("+-", "", regex=False).astype(float)
                ax.fill_between(k, significant(rows["abs_low"]), significant(rows["abs_high"]),
                                color=colour, alpha=0.25, label=label)
                printed = rows["printed_abs"]
            ax.plot(k, printed, "ko", markersize=4, label="printed")
            ax.set_yscale("log")
            ax.set_title(f"Table {table}, {name}", fontsize=9)
            ax.tick_params(labelsize=7)
            if c == 0:
                ax.set_ylabel("|computed - truth|", fontsize=8)
            if r == 2:
                ax.set_xlabel("noise level k (px)", fontsize=8)
    axes[0, 0].legend(fontsize=7)
    figure.tight_layout()
    return figure


def plot_profiles(profiles, best=None):
    """Each fitted rig parameter's profile: the cost (sum of squared residuals) with the
    parameter held at each value and the others re-fitted; ``best`` (a row of the fit) marks
    the optimum.

    ``profiles``: :func:`sixpoint.study.simulated.fit.forensic.profiles`.

    Examples
    --------
    >>> import pandas as pd
    >>> t = pd.DataFrame({"parameter": ["a", "a", "b", "b"], "value": [0, 1, 0, 1],
    ...                   "cost": [3.0, 2.0, 5.0, 2.0]})
    >>> len(plot_profiles(t).axes)
    2
    """
    names = list(dict.fromkeys(profiles["parameter"]))
    columns = min(len(names), 5)
    rows = -(-len(names) // columns)
    figure, axes = plt.subplots(rows, columns, figsize=(2.6 * columns, 2.3 * rows),
                                squeeze=False)
    for ax, name in zip(axes.ravel(), names):
        profile = profiles[profiles["parameter"] == name]
        ax.plot(profile["value"], profile["cost"], "o-", markersize=3)
        if best is not None:
            ax.plot([best[name]], [best["cost"]], "r*", markersize=9)
        ax.set_yscale("log")
        ax.set_title(name, fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in axes.ravel()[len(names):]:
        ax.remove()
    figure.suptitle("Profiles of the rig fit (cost with one parameter held)", fontsize=10)
    figure.tight_layout()
    return figure


#: Tick-label colour of an entry by its verdict (:data:`sixpoint.study.simulated.entries.VERDICTS`).
_VERDICT_COLOURS = {"inside both": "black", "inside the set only": "tab:blue",
                    "inside the plain band only": "0.45", "outside both": "tab:red"}


def plot_printed_entries(entries):
    """Every printed entry of Tables I-V beside what is regenerated, one panel per table: per
    entry, the plain reading's 95 % band (grey), the envelope of the bands of the readings not
    ruled out (blue) and the shared fit's value (filled: fitted; open: predicted), each drawn
    as its difference from the printed value, so that a band holds the printed value where it
    crosses the black line.  The scale is linear within 1e-3 of it and logarithmic beyond.
    Tick labels are coloured by verdict (black: inside both; blue: inside the set only; grey:
    inside the plain band only; red: outside both).

    ``entries``: :func:`sixpoint.study.simulated.entries.printed_entries`.

    Examples
    --------
    >>> import pandas as pd
    >>> e = pd.DataFrame({"table": ["I", "I", "V"], "row": ["1,2,3", "mean", "+-0.5"],
    ...                   "column": ["alpha", "alpha", "d1"], "root": ["", "", ""],
    ...                   "printed": [0.5, 0.52, 0.01], "plain_low": [0.4, 0.5, -0.1],
    ...                   "plain_high": [0.6, 0.53, 0.0], "set_low": [0.45, 0.51, -0.05],
    ...                   "set_high": [0.55, 0.53, 0.05], "fit": [0.5001, 0.52, float("nan")],
    ...                   "fit_role": ["fitted", "fitted", ""],
    ...                   "verdict": ["inside both", "inside both", "inside the set only"]})
    >>> [ax.get_title() for ax in plot_printed_entries(e).axes]
    ['Table I (2 entries)', 'Table V (1 entries)']
    """
    tables = list(dict.fromkeys(entries["table"]))
    longest = max(int((entries["table"] == t).sum()) for t in tables)
    figure, axes = plt.subplots(1, len(tables), figsize=(3.2 * len(tables), 1.9 + 0.13 * longest),
                                squeeze=False)
    for ax, table in zip(axes[0], tables):
        rows = entries[entries["table"] == table].reset_index(drop=True)
        y = np.arange(len(rows))
        printed = rows["printed"].to_numpy(float)
        ax.hlines(y - 0.17, rows["plain_low"] - printed, rows["plain_high"] - printed,
                  color="0.65", linewidth=2.5, label="plain reading, 95 % band")
        ax.hlines(y + 0.17, rows["set_low"] - printed, rows["set_high"] - printed,
                  color="tab:blue", linewidth=2.5, label="readings not ruled out, their bands")
        for role, style in (("fitted", {"color": "tab:orange"}),
                            ("predicted", {"markerfacecolor": "none",
                                           "markeredgecolor": "tab:red"})):
            chosen = (rows["fit_role"] == role).to_numpy()
            ax.plot(rows["fit"].to_numpy(float)[chosen] - printed[chosen], y[chosen], "o",
                    markersize=3.5, linestyle="none", label=f"shared fit, {role}", **style)
        ax.axvline(0.0, color="black", linewidth=0.8)
        ax.set_xscale("symlog", linthresh=1e-3, linscale=0.5)
        ticks = [-100.0, -1.0, -0.01, 0.0, 0.01, 1.0, 100.0]
        ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
        ax.set_xlim(-1e3, 1e3)
        labels = [" ".join(part for part in (r["row"], r["root"], r["column"]) if part)
                  for _, r in rows.iterrows()]
        ax.set_yticks(y, labels, fontsize=5.5)
        for tick, verdict in zip(ax.get_yticklabels(), rows["verdict"]):
            tick.set_color(_VERDICT_COLOURS.get(verdict, "black"))
        ax.set_ylim(len(rows) - 0.5, -0.5)
        ax.tick_params(axis="x", labelsize=6)
        ax.set_title(f"Table {table} ({len(rows)} entries)", fontsize=9)
        ax.set_xlabel("value minus the printed value", fontsize=7)
    handles, names = axes[0, 0].get_legend_handles_labels()
    figure.legend(handles, names, loc="lower center", ncol=4, fontsize=7, frameon=False)
    figure.suptitle("Every printed entry of Tables I-V beside what is regenerated "
                    "(a band holds the printed value where it crosses the black line)",
                    fontsize=10)
    figure.tight_layout(rect=(0, 0.035, 1, 1))
    return figure
