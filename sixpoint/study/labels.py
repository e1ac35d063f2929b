"""The words the reader sees: what each labelled rig is, and the closed vocabularies of the
verdicts.

The files keep their short keys (``data/rig/variants.json``, ``figures/noise_readings.csv``);
reader-facing text (the report, the README, ``python -m sixpoint reproduce``) names a rig by what
it is, from :data:`RIGS`.
"""

from __future__ import annotations

__all__ = ["RIGS", "RIG_DESCRIPTIONS", "SET_IN_ADVANCE", "rig_name", "TABLE_VERDICTS",
           "CLAIM_VERDICTS", "PLAIN_READING"]

#: Rig key -> the rig's one short name for readers, used by every notebook and the report.
RIGS = {
    "guess_60cm": "the rig set in advance",
    "in_view": "the rig set in advance, moved back",
    "scan_best": "the grid-picked rig",
    "forensic_fit": "the fit's rig",
}

#: Rig key -> what the rig is, in one sentence (where a name is first used).
RIG_DESCRIPTIONS = {
    "guess_60cm": "set by hand before any printed number was looked at: nine views about 10 "
                  "degrees apart on a 60 cm circle (data/rig/parameters.json)",
    "in_view": "the rig set in advance moved back to 107.4 cm, the smallest distance at which "
               "a 50 cm object fits the 512 px image",
    "scan_best": "the rig of a grid of rigs that best reproduces Table II's spurious roots and "
                 "the asterisks, noise-free",
    "forensic_fit": "the rig fitted together with one noise pattern to Tables I, III and IV "
                    "(notebook 11)",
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
    >>> rig_name("scan_best")
    'the grid-picked rig'
    >>> rig_name("nowhere")
    Traceback (most recent call last):
    ...
    ValueError: `key` 'nowhere' is not a labelled rig; the rigs: ['guess_60cm', 'in_view', 'scan_best', 'forensic_fit']
    """
    if key not in RIGS:
        raise ValueError(f"`key` {key!r} is not a labelled rig; the rigs: {list(RIGS)}")
    return RIGS[key]
