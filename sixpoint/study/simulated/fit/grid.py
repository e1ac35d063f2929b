"""The nine-view rig picked from a grid on Table II and the asterisks, noise-free.

Sec. VI-A.1 fixes only nine positions about 10 degrees apart around a calibration object, the
intervals shrinking from views 1-3 to 7-9 (the step pattern of ``data/rig/parameters.json``).
Focal length, distance, elevation, and where on the circle the arc lies and which way it runs
are free, bound by one constraint: "a known object of about 50 cm" was in view, so a 50 cm
object must fit in the 512-pixel image (``radius >= 25 f / 256``).  :func:`scan` tries every
combination on a grid; :func:`fingerprints` scores each rig against what the printed tables
say about the geometry, independently of any noise reading: which triplets have a unique real
solution (the asterisks of Tables I, II and IV, noise-free here) and the spurious roots of
Table II (triplets 4,6,7 and 5,6,7).
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from ....batch import solve_three_views_batch
from ...paper_tables import UNIQUE, ground_truth, printed_spurious
from ...report import significant
from ..rig import object_in_view_radius, rig_views

__all__ = ["fingerprints", "scan", "sensitivity"]


def fingerprints(views_batch) -> pd.DataFrame:
    """Score rigs given as their exact views (R, 9, 6, 2): ``unique_mismatches`` (of the ten
    triplets in :data:`UNIQUE`), ``spurious_error`` (median relative distance of Table II's four
    printed spurious roots to the nearest computed spurious root of their triplet; inf when the
    triplet has a single real root) and ``in_image`` (every point inside the 512 px image).

    Examples
    --------
    >>> scores = fingerprints(rig_views()[None])
    >>> scores.columns.tolist()
    ['unique_mismatches', 'spurious_error', 'in_image']
    """
    views_batch = np.asarray(views_batch, dtype=float)
    truth = ground_truth()
    triplets = list(UNIQUE)
    problems = np.stack([views_batch[:, [v - 1 for v in t]] for t in triplets], axis=1)
    result = solve_three_views_batch(problems.reshape((-1, 3, 6, 2)))
    counts = result.counts.reshape(len(views_batch), len(triplets))
    invariants = result.invariants.reshape(len(views_batch), len(triplets), 3, 3)
    expected = np.array([UNIQUE[t] for t in triplets])
    mismatches = np.sum((counts == 1) != expected, axis=1)
    errors = []
    for t, printed in printed_spurious().items():
        roots = invariants[:, triplets.index(t)]                              # (R, 3, 3)
        true_root = np.nanargmin(np.where(np.isnan(roots[..., 0]), np.inf,
                                          np.linalg.norm(roots - truth, axis=-1)), axis=1)
        spurious = np.where((np.arange(3) == true_root[:, None])[..., None], np.nan, roots)
        for root in printed:
            distance = np.linalg.norm(spurious - root, axis=-1) / np.linalg.norm(root)
            errors.append(np.min(np.where(np.isnan(distance), np.inf, distance), axis=1))
    in_image = np.all((views_batch >= 0) & (views_batch <= 512), axis=(1, 2, 3))
    return pd.DataFrame({"unique_mismatches": mismatches,
                         "spurious_error": np.median(np.array(errors), axis=0),
                         "in_image": in_image})


def scan(focal_px=(800.0, 1100.0, 1600.0, 2400.0), fill=(1.0, 0.75, 0.5),
         elevation_deg=(0.0, 10.0, 20.0, 30.0, 45.0), first_azimuth_deg=tuple(range(-180, 180, 15)),
         direction=(1, -1), progress=None) -> pd.DataFrame:
    """Every rig of the grid, scored by :func:`fingerprints`, best first.

    ``fill`` is the share of the image's width a 50 cm object takes (1: it just fits), which
    with the focal length sets the distance.  Rigs are ranked by ``score``, the share of the
    ten triplets whose uniqueness disagrees with the asterisks plus ``spurious_error`` (equal
    weights, both fractions); rigs with a point outside the image are dropped.  Noise-free
    fingerprints do not depend on the focal length at a given distance (scaling an image
    keeps its projective invariants), so rigs that differ only in it tie; tied rigs are listed
    by focal length.

    Examples
    --------
    >>> table = scan(focal_px=(1100.0,), fill=(1.0,), elevation_deg=(20.0,),
    ...              first_azimuth_deg=(-40.0, -165.0), direction=(1,))
    >>> table["first_azimuth_deg"].tolist()                   # the better of the two first
    [-165.0, -40.0]
    >>> tied = scan(focal_px=(1600.0, 800.0), fill=(1.0, 0.5), elevation_deg=(10.0,),
    ...             first_azimuth_deg=(-165.0,), direction=(1,))
    >>> tied.loc[tied["radius_cm"] == 156.2, "focal_px"].tolist()   # the same distance: a tie
    [800.0, 1600.0]
    """
    grid = list(itertools.product(focal_px, fill, elevation_deg, first_azimuth_deg, direction))
    records, views = [], []
    for f, share, elevation, azimuth, sign in (grid if progress is None else progress(grid)):
        radius = object_in_view_radius(f) / share
        records.append({"focal_px": f, "radius_cm": round(radius, 1), "elevation_deg": elevation,
                        "first_azimuth_deg": float(azimuth), "direction": sign})
        views.append(rig_views(focal_px=f, radius_cm=radius, elevation_deg=elevation,
                               first_azimuth_deg=float(azimuth), direction=sign))
    table = pd.concat([pd.DataFrame.from_records(records), fingerprints(np.stack(views))], axis=1)
    table = table[table["in_image"]].drop(columns="in_image")
    table["score"] = table["unique_mismatches"] / len(UNIQUE) + table["spurious_error"]
    # rigs that tie in exact arithmetic differ in the last bits of their scores: ranked on the
    # score's first nine digits, a tie is broken by the focal length, not by rounding
    order = table.assign(rank=significant(table["score"].to_numpy(), 9))
    order = order.sort_values(["rank", "focal_px", "radius_cm"], kind="stable")
    return table.loc[order.index].reset_index(drop=True)


def sensitivity(best: dict, azimuth_step=5.0, focal_factor=1.15, elevation_step=5.0):
    """The fingerprints of ``best`` (a row of :func:`scan`) and of its neighbours, one
    parameter moved at a time: how well the fit determines the rig.

    Examples
    --------
    >>> best = {"focal_px": 1100.0, "radius_cm": 107.4, "elevation_deg": 20.0,
    ...         "first_azimuth_deg": -40.0, "direction": 1}
    >>> sensitivity(best)["change"].tolist()[:3]
    ['best', 'azimuth -5 deg', 'elevation -5 deg']
    """
    moves = [("best", {})]
    for sign in (-1, 1):
        moves += [(f"azimuth {sign * azimuth_step:+g} deg",
                   {"first_azimuth_deg": best["first_azimuth_deg"] + sign * azimuth_step}),
                  (f"elevation {sign * elevation_step:+g} deg",
                   {"elevation_deg": best["elevation_deg"] + sign * elevation_step}),
                  (f"focal x {focal_factor ** sign:.3g}",
                   {"focal_px": best["focal_px"] * focal_factor ** sign,
                    "radius_cm": best["radius_cm"] * focal_factor ** sign})]
    parameters = {k: best[k] for k in ("focal_px", "radius_cm", "elevation_deg",
                                       "first_azimuth_deg", "direction")}
    views = np.stack([rig_views(**{**parameters, **change}) for _, change in moves])
    table = fingerprints(views)
    table.insert(0, "change", [name for name, _ in moves])
    return table
