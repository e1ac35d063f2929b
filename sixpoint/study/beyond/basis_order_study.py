"""The best basis order (:mod:`sixpoint.basis_order`) tested: on the paper's simulated rig by
Monte Carlo, and on real data against the given 3-D points."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...basis_order import best_basis_order
from ...invariants import space_invariants
from ..simulated.experiments import exact_views, monte_carlo, paper_points
from ..real.real_data import choose_reference_points, table_seven

__all__ = ["simulated_basis_order", "real_basis_order"]


def simulated_basis_order(triplets=((1, 2, 3), (4, 5, 6), (7, 8, 9)), noise=1.5, draws=500,
                          rng=0) -> pd.DataFrame:
    """Per triplet of the rig: the best order, its predicted relative sd against the default
    order's, and the Monte Carlo median relative error of the closest solution in both orders.

    Examples
    --------
    >>> simulated_basis_order(triplets=((1, 2, 3),), draws=10).columns.tolist()[:2]
    ['best_order', 'predicted_default']
    """
    rows = []
    views, X = exact_views(), paper_points()
    for t in triplets:
        v = views[[a - 1 for a in t]]
        order, predictions = best_basis_order(v, X)
        row = {"triplet": t, "best_order": order.tolist(), "predicted_default": predictions[0],
               "predicted_best": predictions.min()}
        for label, o in (("default", np.arange(6)), ("best", order)):
            truth = space_invariants(X[o])
            inv, _ = monte_carlo(v[:, o], truth, noise, draws, rng)
            row[f"mc_median_rel_error_{label}"] = (np.nanmedian(np.linalg.norm(inv - truth, axis=1))
                                                   / np.linalg.norm(truth))
        rows.append(row)
    return pd.DataFrame(rows).set_index("triplet")


def real_basis_order(sequence, views, every=20) -> pd.DataFrame:
    """Every ``every``-th set of the Table VII analogue: its relative error in the default
    order and in the best order (the invariants compared with those of the given 3-D points).

    Examples
    --------
    >>> from sixpoint.study.real.real_data import simulated_sequence
    >>> sequence = simulated_sequence(n_points=12, rng=1)
    >>> real_basis_order(sequence, (0, 1, 2), every=5).columns.tolist()
    ['set', 'default_rel_error', 'best_order_rel_error']
    """
    table = table_seven(sequence, views, choose_reference_points(sequence, views)).iloc[::every]
    errors = []
    for _, row in table.iterrows():
        six = table.attrs["reference"] + [int(row["sixth"])]
        order, _ = best_basis_order(sequence.tracks(views, six), sequence.points[six])
        ordered = [six[k] for k in order]
        best = table_seven(sequence, views, ordered[:5]).set_index("sixth").loc[ordered[5],
                                                                                "rel_error"]
        errors.append({"set": six, "default_rel_error": row["rel_error"],
                       "best_order_rel_error": best})
    return pd.DataFrame(errors)
