"""The labelled rigs of ``data/rig/variants.json``, generated: each the first guess's parameters
overridden by the grid scan or a committed fit, the fitted patterns beside their rigs.

:mod:`sixpoint.study.simulated.rig` reads the file (``load_rigs``, ``load_pattern``).
This module writes it from the fits beside it (:mod:`.grid`, :mod:`.forensic`), so that the
readers need none of them.
"""

from __future__ import annotations

import json
import pathlib

from ..rig import _FITTED_KEYS, VARIANTS_FILE, load_rig_parameters, object_in_view_radius
from . import forensic
from .grid import scan

__all__ = ["variant_parameters", "write_variants"]


def variant_parameters() -> dict:
    """The rigs beside the first guess, as labelled overrides of it.

    ``in_view`` is the guess moved back until a 50 cm object fits in the image.  ``scan_best``
    is the best rig of :func:`.grid.scan`.  ``forensic_fit`` is the rig fitted with one shared
    noise pattern to Tables I, III and IV (:mod:`.forensic`), and carries the pattern
    (``pattern_px``).

    Examples
    --------
    >>> sorted(variant_parameters())
    ['forensic_fit', 'in_view', 'scan_best']
    """
    guess = load_rig_parameters()
    best = scan().iloc[0]
    shared = forensic.load_fit().iloc[0]
    return {
        "in_view": {"description": "the first guess at the smallest distance at which a 50 cm "
                    "object fits in the 512 px image",
                    "radius_cm": round(object_in_view_radius(guess["focal_px"]), 1)},
        "scan_best": {"description": "the rig of sixpoint.study.simulated.fit.grid.scan's grid "
                      "that best reproduces the asterisks and Table II's spurious roots "
                      "(noise-free)",
                      **{k: (int(best[k]) if k == "direction" else float(best[k]))
                         for k in _FITTED_KEYS}},
        "forensic_fit": {"description": "the rig fitted together with one noise pattern shared by "
                         "the nine views and scaled by k to Tables I, III and IV, within the "
                         "text's bounds (sixpoint.study.simulated.fit.forensic; the circle "
                         "tilted, its normal the cameras' up; a 50 cm object fills the image)",
                         **forensic.rig_overrides(shared),
                         **_fitted_pattern(shared, 0.0)},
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
