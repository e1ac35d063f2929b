"""Figures of the studies beyond the paper: bundle adjustment, two views against three (matplotlib; the backend is the caller's: inline in the
notebooks, ``MPLBACKEND=Agg`` under ``make``)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np


__all__ = ["plot_residuals", "plot_two_view"]


def plot_residuals(residuals: dict):
    """Histograms of reprojection residuals (px) after bundle adjustment.

    Examples
    --------
    >>> len(plot_residuals({"toy": np.linspace(0.0, 1.0, 5)}).axes[0].patches)
    1
    """
    figure, ax = plt.subplots(figsize=(5.5, 3.5))
    for label, values in residuals.items():
        ax.hist(values, bins=np.linspace(0, 2, 41), histtype="step", density=True, label=label)
    ax.set_xlabel("reprojection error after bundle adjustment (px)")
    ax.legend(fontsize=7)
    return figure


def plot_two_view(comparison):
    """Median relative error of the invariants against noise: three views vs two views.

    Examples
    --------
    >>> import pandas as pd
    >>> comparison = pd.DataFrame({"noise": [0.5, 1.5]} | {
    ...     f"{c}_median_rel_error": [0.01, 0.03]
    ...     for c in ("three_views", "two_views_numpy", "two_views_opencv")})
    >>> len(plot_two_view(comparison).axes[0].lines)
    3
    """
    figure, ax = plt.subplots(figsize=(5, 3.5))
    for column, label, style in (("three_views", "three views, six points", "o-"),
                                 ("two_views_numpy", "two views, seven points (numpy)", "s--"),
                                 ("two_views_opencv", "two views, seven points (OpenCV)", "x:")):
        ax.plot(comparison["noise"], comparison[f"{column}_median_rel_error"], style, label=label)
    ax.set_xlabel("uniform noise +-k (px)")
    ax.set_ylabel("median relative error")
    ax.legend(fontsize=7)
    return figure
