"""The nine-view rig inferred from the paper's own fingerprints rather than assumed.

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
import json
import pathlib

import numpy as np
import pandas as pd

from ...batch import solve_three_views_batch
from ..paper_tables import DATA_DIR, UNIQUE, ground_truth, paper_points, printed_spurious
from .rig import load_rig_parameters, nine_view_rig
from ...simulation import project

__all__ = ["VARIANTS_FILE", "object_in_view_radius",
           "rig_parameters", "rig_views",
           "fingerprints", "scan", "sensitivity",
           "load_rigs", "variant_overrides", "load_pattern"]

_OBJECT_CM = 50.0
#: The rigs beside the first guess (``data/rig/parameters.json``), as overrides of it; generated
#: by :func:`sixpoint.study.simulated.variants.write_variants` from :func:`scan` and the committed
#: fits (checked by the tests).
VARIANTS_FILE = DATA_DIR / "rig" / "variants.json"
_FITTED_KEYS = ("focal_px", "radius_cm", "elevation_deg", "first_azimuth_deg", "direction")
#: The keys of a variant that describe it or its fitted noise, not the rig.
_NOT_RIG = ("description", "pattern_px", "independent_px")


def object_in_view_radius(focal_px: float, image_px: int = 512) -> float:
    """The smallest camera distance (cm) at which a 50 cm object fits in the image.

    Examples
    --------
    >>> round(object_in_view_radius(1100.0), 1)
    107.4
    """
    return _OBJECT_CM / 2 * focal_px / (image_px / 2)


def rig_parameters(**overrides) -> dict:
    """The committed rig's parameters with ``overrides`` (any key of
    ``data/rig/parameters.json``, and ``direction`` -1 to run the arc backwards), the direction
    folded into the azimuth steps: what :func:`sixpoint.study.simulated.rig.nine_view_rig` and
    :func:`sixpoint.study.simulated.rig.rig_centres` take.

    Examples
    --------
    >>> rig_parameters(direction=-1)["azimuth_steps_deg"][:2]
    [-11.0, -11.0]
    """
    parameters = {**load_rig_parameters(), **overrides}
    parameters.pop("label", None), parameters.pop("description", None)
    direction = parameters.pop("direction", 1)
    parameters["azimuth_steps_deg"] = [direction * s for s in parameters["azimuth_steps_deg"]]
    return parameters


def rig_views(**overrides) -> np.ndarray:
    """Exact views (9, 6, 2) of the six points through the committed rig with ``overrides``
    (:func:`rig_parameters`).

    Examples
    --------
    >>> rig_views().shape
    (9, 6, 2)
    """
    return project(nine_view_rig(rig_parameters(**overrides)), paper_points())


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
    keeps its projective invariants), so rigs that differ only in it tie.

    Examples
    --------
    >>> table = scan(focal_px=(1100.0,), fill=(1.0,), elevation_deg=(20.0,),
    ...              first_azimuth_deg=(-40.0, -165.0), direction=(1,))
    >>> table["first_azimuth_deg"].tolist()                   # the better of the two first
    [-165.0, -40.0]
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
    return table.sort_values(["score", "focal_px", "radius_cm"], kind="stable",
                             ignore_index=True)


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


def load_rigs(path=VARIANTS_FILE) -> dict:
    """Every labelled rig's exact views (9, 6, 2): the first guess and the variants.

    Examples
    --------
    >>> rigs = load_rigs()
    >>> list(rigs), rigs["guess_60cm"].shape
    (['guess_60cm', 'in_view', 'scan_best', 'centres_fit', 'forensic_fit', 'mixed_joint'], (9, 6, 2))
    """
    labels = [load_rig_parameters()["label"], *json.loads(pathlib.Path(path).read_text())]
    return {label: rig_views(**variant_overrides(label, path)) for label in labels}


def variant_overrides(label: str, path=VARIANTS_FILE) -> dict:
    """The overrides of the first guess's parameters that make the labelled rig (``{}`` for the
    guess itself).

    Examples
    --------
    >>> variant_overrides("in_view")
    {'radius_cm': 107.4}
    """
    variants = json.loads(pathlib.Path(path).read_text())
    if label == load_rig_parameters()["label"]:
        return {}
    if label not in variants:
        raise ValueError(f"`rig` must be one of {[load_rig_parameters()['label'], *variants]}, "
                         f"got {label!r}")
    return {k: v for k, v in variants[label].items() if k not in _NOT_RIG}


def load_pattern(label: str, path=VARIANTS_FILE) -> dict:
    """The noise fitted together with a labelled rig: ``pattern`` (6, 2), the offsets of the six
    points in pixels per unit of k at the rig's image scale (a 50 cm object across the image),
    shared by the nine views, and ``independent`` s, the size of each view's own part
    (view v at level k is its exact projection plus k (pattern + s Z_v), Z_v standard
    normal; 0 for the shared fit).

    Raises
    ------
    ValueError
        If ``label`` is not a labelled rig, or is one fitted without a pattern.

    Examples
    --------
    >>> fitted = load_pattern("mixed_joint")
    >>> fitted["pattern"].shape, fitted["independent"] > 0, load_pattern("forensic_fit")["independent"]
    ((6, 2), True, 0.0)
    >>> load_pattern("in_view")
    Traceback (most recent call last):
    ...
    ValueError: `label` 'in_view' is a rig fitted without a noise pattern; the rigs with one: ['forensic_fit', 'mixed_joint']
    """
    variants = json.loads(pathlib.Path(path).read_text())
    with_pattern = [name for name, v in variants.items() if "pattern_px" in v]
    if label not in variants and label != load_rig_parameters()["label"]:
        raise ValueError(f"`label` must be one of {[load_rig_parameters()['label'], *variants]}, "
                         f"got {label!r}")
    if label not in with_pattern:
        raise ValueError(f"`label` {label!r} is a rig fitted without a noise pattern; the rigs "
                         f"with one: {with_pattern}")
    return {"pattern": np.reshape(variants[label]["pattern_px"], (6, 2)),
            "independent": float(variants[label]["independent_px"])}
