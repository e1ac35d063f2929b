"""Every labelled rig measured against the text of Sec. VI-A.1, by one function.

The text says of the rig: the camera "moved through nine different viewing positions, spaced at
10 degree intervals around the calibration object.  The intervals between the first three views
are slightly bigger than the second three views, and the second three views bigger than the
third three ones"; the object is "about 50 cm^3".  Sec. VI-A does not give the images' size;
the study takes the real sequence's 512 x 512 (Sec. VI-B).  The constraints read
from it, each with its tolerance and the reason for it (:data:`CONSTRAINTS`):

- each interval, the angle two successive camera centres subtend at the object, lies in
  :data:`INTERVAL_DEG` (5 to 15 degrees): "10 degree" is one number given to one significant
  figure, and every angle from 5 to 15 degrees is 10 degrees at that precision.  The fits'
  narrower bounds, 7 to 13 degrees, leave every rig's standing as it is (the fit's rig sits on
  their 13 degree bound);
- the three groups of intervals in the text's order: the mean interval among views 1-3 at
  least that among views 4-6, and that at least the one among views 7-9.  "Slightly bigger" is
  read as "not smaller": at one significant figure a slight difference cannot be told from
  none, so equal groups are allowed (and said in the reason);
- the six points inside the 512 x 512 image at the image scale ``fill`` of the reading (the
  share of the image's width that a 50 cm object takes): a point outside the image is not
  measured;
- the 50 cm object in the image: at image scale ``fill`` it spans ``fill * 512`` px, inside the
  image for every scale the search uses (``fill`` at most 1).  The rig's own focal length and
  distance put it at ``50 focal / radius`` px, which the search rescales; that size is reported,
  not judged.

:func:`rig_standing` gives the table (``figures/rig_standing.csv``), :func:`inside_the_text`
the standing of a (rig, image scale) pair, which the readings not ruled out use.
"""

from __future__ import annotations

import functools

import numpy as np
import pandas as pd

from .rig import load_rigs, rig_centres, rig_parameters, variant_overrides

__all__ = ["INTERVAL_DEG", "IMAGE_PX", "FILLS", "CONSTRAINTS", "REBUILT_BY", "IN_DOUBT",
           "intervals_deg", "points_extent", "rig_standing", "inside_the_text"]

#: The range an interval seen from the object may take: "10 degree" at one significant figure.
INTERVAL_DEG = (5.0, 15.0)
#: The image's width and height, px.  Sec. VI-A does not state the simulated images' size; the
#: study takes the 512 x 512 of the real sequence (Sec. VI-B: "the original 512x512 images").
IMAGE_PX = 512
#: The image scales the crossed search uses (:data:`~.protocol.FACTORS` ``fill``).
FILLS = (1.0, 0.5, 0.25)
_OBJECT_CM = 50.0

#: The constraints the text allows, each with its tolerance and the reason for it.
CONSTRAINTS = {
    "intervals": f"each angle two successive camera centres subtend at the object within "
                 f"{INTERVAL_DEG[0]:g} to {INTERVAL_DEG[1]:g} degrees: the text's '10 degree "
                 "intervals' to one significant figure",
    "order": "the mean interval among views 1-3 at least that among 4-6, and that at least the "
             "one among 7-9: 'slightly bigger' read as 'not smaller', since at one significant "
             "figure a slight difference cannot be told from none",
    "points": f"the six points inside the {IMAGE_PX} x {IMAGE_PX} image at the reading's image "
              "scale: a point outside the image is not measured",
    "object": f"a 50 cm object at image scale fill spans fill x {IMAGE_PX} px, inside the image "
              "for every scale the search uses (fill at most 1)",
}

#: How each labelled rig is rebuilt by code in the repository.
REBUILT_BY = {
    "guess_60cm": "data/rig/parameters.json, set by hand before any printed number was "
                  "looked at; rig.write_rig writes its cameras",
    "in_view": "rig.object_in_view_radius of the rig set in advance (fit.variants)",
    "scan_best": "fit.grid.scan, the grid's best rig (fit.variants)",
    "forensic_fit": "python -m sixpoint.study.simulated.fit.forensic (data/rig/forensic_fit.json)",
}


#: The rigs whose standing is in doubt: chosen or fitted on the printed tables (the grid's pick on
#: Table II and the asterisks, the rig fitted with a pattern to Tables I, III and IV).  Each claim
#: is reported with and without the readings on each of them.
IN_DOUBT = ("scan_best", "forensic_fit")


@functools.cache
def _parameters(label):
    return rig_parameters(**variant_overrides(label))


def intervals_deg(label: str) -> np.ndarray:
    """The eight angles (8,), degrees, that successive camera centres of the labelled rig
    subtend at the object (the rig's target): cos t = (a . b) / (|a| |b|), a and b the two
    centres relative to the target.  On a circle at elevation e with azimuth step s this is
    cos t = sin^2 e + cos^2 e cos s.

    Examples
    --------
    >>> np.round(intervals_deg("guess_60cm"), 2).tolist()[:3]
    [10.33, 10.33, 9.87]
    """
    parameters = _parameters(label)
    c = rig_centres(parameters) - np.asarray(parameters["target_cm"], float)
    cosine = np.sum(c[1:] * c[:-1], axis=1) / (np.linalg.norm(c[1:], axis=1)
                                               * np.linalg.norm(c[:-1], axis=1))
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))


def points_extent(label: str, fill: float) -> tuple:
    """The smallest and largest image coordinate (px) of the six points over the nine views of
    the labelled rig at image scale ``fill``: the rig's views rescaled about the image centre
    so that a 50 cm object at the rig's distance spans ``fill`` of the image, as the search
    draws them (:func:`~.protocol.views_at`).

    Examples
    --------
    >>> [round(v, 1) for v in points_extent("forensic_fit", 1.0)]
    [77.0, 534.6]
    """
    parameters = _parameters(label)
    views = load_rigs()[label]
    scale = fill * IMAGE_PX * parameters["radius_cm"] / (_OBJECT_CM * parameters["focal_px"])
    scaled = IMAGE_PX / 2 + scale * (np.asarray(views, float) - IMAGE_PX / 2)
    return float(scaled.min()), float(scaled.max())


def _group_means(angles):
    """The mean interval among views 1-3, 4-6 and 7-9 (steps 1-2, 4-5, 7-8)."""
    return angles[[0, 1]].mean(), angles[[3, 4]].mean(), angles[[6, 7]].mean()


@functools.cache
def _standing(label):
    """(geometry inside, its reason, {fill: (low, high, inside)}) of a labelled rig."""
    angles = intervals_deg(label)
    low, high = INTERVAL_DEG
    reasons = []
    if angles.min() < low or angles.max() > high:
        reasons.append(f"intervals {angles.min():.1f}-{angles.max():.1f} degrees, outside "
                       f"{low:g}-{high:g}")
    first, second, third = _group_means(angles)
    if not (first >= second - 1e-6 and second >= third - 1e-6):
        reasons.append(f"groups {first:.1f}, {second:.1f}, {third:.1f} degrees, not in the "
                       "text's order")
    geometry = not reasons
    fills = {}
    for fill in FILLS:
        lo, hi = points_extent(label, fill)
        fills[fill] = (lo, hi, bool(lo >= 0.0 and hi <= IMAGE_PX))
    return geometry, reasons, fills


def inside_the_text(label: str, fill: float) -> bool:
    """Whether a reading on the labelled rig at image scale ``fill`` keeps every constraint of
    :data:`CONSTRAINTS`: the rig's intervals and their order, and the six points inside the
    image at that scale.

    Raises
    ------
    ValueError
        ``fill`` is not an image scale of the search (:data:`FILLS`).

    Examples
    --------
    >>> inside_the_text("guess_60cm", 1.0), inside_the_text("guess_60cm", 0.25)
    (True, True)
    >>> inside_the_text("forensic_fit", 1.0), inside_the_text("forensic_fit", 0.5)
    (False, True)
    """
    fill = float(fill)
    if fill not in FILLS:
        raise ValueError(f"`fill` must be one of {list(FILLS)}, got {fill!r}")
    geometry, _, fills = _standing(label)
    return geometry and fills[fill][2]


def rig_standing(labels=None, names=None) -> pd.DataFrame:
    """Every labelled rig (default: those of ``data/rig/variants.json`` and the rig set in
    advance) against the text: its reader's name (``names``, key -> name, where given), the
    smallest and largest interval seen from the object and the three groups' means (degrees),
    the six points' extent at each image scale of the search (px), the 50 cm object's size at
    the rig's own focal length and distance (px), whether it stands inside the text (and at
    which scales) with the reason, and how it is rebuilt.

    Examples
    --------
    >>> table = rig_standing()
    >>> table.loc["forensic_fit", "inside the text"], table.loc["scan_best", "inside the text"]
    ('at fill 0.5, 0.25', 'yes')
    """
    labels = list(load_rigs()) if labels is None else list(labels)
    rows = []
    for label in labels:
        angles = intervals_deg(label)
        geometry, reasons, fills = _standing(label)
        parameters = _parameters(label)
        first, second, third = _group_means(angles)
        row = {"rig": label, **({} if names is None else {"name": names[label]}),
               "smallest interval (deg)": round(float(angles.min()), 1),
               "largest interval (deg)": round(float(angles.max()), 1),
               "groups 1-3, 4-6, 7-9 (deg)": f"{first:.1f}, {second:.1f}, {third:.1f}"}
        for fill, (lo, hi, _) in fills.items():
            row[f"points at fill {fill:g} (px)"] = f"{lo:.1f} to {hi:.1f}"
        row["object at the rig's own scale (px)"] = round(
            _OBJECT_CM * parameters["focal_px"] / parameters["radius_cm"], 1)
        inside = [fill for fill, (_, _, ok) in fills.items() if geometry and ok]
        outside = [f"{fill:g}" for fill, (lo, hi, ok) in fills.items() if not ok]
        why = list(reasons)
        if outside:
            worst = min(lo for lo, _, ok in fills.values() if not ok)
            most = max(hi for _, hi, ok in fills.values() if not ok)
            why.append(f"points {worst:.1f} to {most:.1f} px at fill {', '.join(outside)}, "
                       f"outside the {IMAGE_PX} px image")
        if geometry and abs(first - second) < 0.05 and abs(second - third) < 0.05:
            why.append(f"kept, but only at the limit: the three groups equal ({first:.1f} degrees), "
                       "none 'slightly bigger'")
        row["inside the text"] = ("yes" if len(inside) == len(FILLS)
                                  else f"at fill {', '.join(f'{f:g}' for f in inside)}"
                                  if inside else "no")
        row["why"] = "; ".join(why) if why else "every constraint kept"
        row["rebuilt by"] = REBUILT_BY.get(label, "nothing in the repository")
        rows.append(row)
    return pd.DataFrame.from_records(rows).set_index("rig")
