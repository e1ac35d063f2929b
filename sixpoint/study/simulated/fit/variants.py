"""The labelled rigs of ``data/rig/variants.json``, generated: each the first guess's parameters
overridden by a scan or a committed fit, the fitted patterns beside their rigs.

:mod:`.rig_fit` reads the file (:func:`.rig_fit.load_rigs`, :func:`.rig_fit.load_pattern`); this
module writes it from the fits above it (:mod:`.rig_centres`, :mod:`.forensic`,
:mod:`.mixed_joint`), so that the readers below need none of them.
"""

from __future__ import annotations

import json
import pathlib

from . import forensic, mixed_joint, rig_centres
from .rig import load_rig_parameters
from .rig_fit import _FITTED_KEYS, VARIANTS_FILE, object_in_view_radius, scan

__all__ = ["variant_parameters", "write_variants"]


def variant_parameters() -> dict:
    """The rigs beside the first guess: ``in_view`` (the guess moved back until a 50 cm object
    fits in the image), ``scan_best`` (the best of :func:`.rig_fit.scan`), ``centres_fit`` (the
    camera centres fitted to Table II and the uniqueness facts, :mod:`.rig_centres`),
    ``forensic_fit`` (the rig fitted together with one shared noise pattern to Tables I, III
    and IV, :mod:`.forensic`) and ``mixed_joint`` (the rig fitted
    together with a shared pattern and the size of an independent part per view, by the mixed
    model's likelihood, :mod:`.mixed_joint`), as labelled overrides; the
    two fitted with a pattern carry it (``pattern_px``, :func:`.rig_fit.load_pattern`).

    Examples
    --------
    >>> sorted(variant_parameters())
    ['centres_fit', 'forensic_fit', 'in_view', 'mixed_joint', 'scan_best']
    """
    guess = load_rig_parameters()
    best = scan().iloc[0]
    shared, joint = forensic.load_fit().iloc[0], mixed_joint.load_joint().iloc[0]
    return {
        "in_view": {"description": "the first guess at the smallest distance at which a 50 cm "
                    "object fits in the 512 px image",
                    "radius_cm": round(object_in_view_radius(guess["focal_px"]), 1)},
        "scan_best": {"description": "the rig of sixpoint.study.simulated.rig_fit.scan's grid that best "
                      "reproduces the asterisks and Table II's spurious roots (noise-free)",
                      **{k: (int(best[k]) if k == "direction" else float(best[k]))
                         for k in _FITTED_KEYS}},
        "centres_fit": {"description": "the camera centres fitted by least squares to Table II's "
                        "spurious roots and the uniqueness facts, within the text's constraints "
                        "(sixpoint.study.simulated.rig_centres; a 50 cm object fills the image)",
                        **rig_centres.rig_overrides(rig_centres.load_fit().iloc[0])},
        "forensic_fit": {"description": "the rig fitted together with one noise pattern shared by "
                         "the nine views and scaled by k to Tables I, III and IV, within the "
                         "text's bounds (sixpoint.study.simulated.forensic; the circle tilted, "
                         "its normal the cameras' up; a 50 cm object fills the image)",
                         **forensic.rig_overrides(shared),
                         **_fitted_pattern(shared, 0.0)},
        "mixed_joint": {"description": "the rig fitted together with one noise pattern shared by "
                        "the nine views and the size of an independent part per view, both "
                        "scaled by k, by the mixed model's likelihood of Tables I, III and IV, "
                        "within the text's bounds (sixpoint.study.simulated.mixed_joint's best "
                        "run; a 50 cm object fills the image)",
                        **forensic.rig_overrides(joint),
                        **_fitted_pattern(joint, float(joint["s"]))},
    }


def _fitted_pattern(row, s):
    return {"pattern_px": [round(float(v), 6) for v in row["pattern"]],
            "independent_px": round(s, 6)}


def write_variants(path=VARIANTS_FILE) -> None:
    """Regenerate ``data/rig/variants.json`` from :func:`variant_parameters`.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "variants.json"
    >>> write_variants(path)
    >>> path.read_text() == VARIANTS_FILE.read_text()
    True
    """
    pathlib.Path(path).write_text(json.dumps(variant_parameters(), indent=2) + "\n")
