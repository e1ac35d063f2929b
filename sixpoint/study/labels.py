"""The words the reader sees: what each labelled rig is, and the closed vocabularies of the
verdicts.

The files keep their short keys (``data/rig/variants.json``, ``figures/noise_readings.csv``);
reader-facing text (the report, the README, ``python -m sixpoint reproduce``) names a rig by what
it is, from :data:`RIGS`.
"""

from __future__ import annotations

__all__ = ["RIGS", "SET_IN_ADVANCE", "rig_name", "TABLE_VERDICTS", "CLAIM_VERDICTS",
           "PLAIN_READING"]

#: Rig key -> what the rig is, in words a reader of the paper follows without a glossary.
RIGS = {
    "guess_60cm": "the rig set in advance",
    "in_view": "the rig set in advance, moved back until the object fits the image",
    "scan_best": "the rig picked from a grid on Table II and the asterisks",
    "centres_fit": "the rig fitted to Table II and the asterisks",
    "forensic_fit": "the rig fitted to Tables I, III and IV with one shared pattern",
    "mixed_joint": "the rig fitted to Tables I, III and IV with a shared and a per-view part",
}

#: The rigs fixed before any printed number was looked at; every other rig was chosen or fitted
#: on the printed tables, so a reading that passes on it has been helped by that choice.
SET_IN_ADVANCE = ("guess_60cm", "in_view")

#: The text's plain reading of its noise protocol, in words.
PLAIN_READING = ("independent uniform noise in +-k px on every coordinate of every point, one "
                 "draw per view scaled by k, on the rig set in advance")

#: A printed table, or the method: how much of it this study regenerates.
TABLE_VERDICTS = ("reproduced", "reproduced in part", "not reproduced", "not testable")

#: A claim of the paper's text: what the evidence says of it.
CLAIM_VERDICTS = ("holds", "does not hold", "undetermined", "not testable")


def rig_name(key: str) -> str:
    """What the rig labelled ``key`` is, in words.

    Raises
    ------
    ValueError
        ``key`` is not a labelled rig.

    Examples
    --------
    >>> rig_name("centres_fit")
    'the rig fitted to Table II and the asterisks'
    >>> rig_name("nowhere")
    Traceback (most recent call last):
    ...
    ValueError: `key` 'nowhere' is not a labelled rig; the rigs: ['guess_60cm', 'in_view', 'scan_best', 'centres_fit', 'forensic_fit', 'mixed_joint']
    """
    if key not in RIGS:
        raise ValueError(f"`key` {key!r} is not a labelled rig; the rigs: {list(RIGS)}")
    return RIGS[key]
