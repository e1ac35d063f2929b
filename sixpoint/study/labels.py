"""The words the reader sees: what each labelled rig is, the closed vocabularies of the verdicts,
and the rules that choose a verdict's word.

Every rule reads only evidence fixed before any printed number was looked at: the paper's own
printed numbers, and simulations under the text's plain reading on the rig set in advance.  What
a reading or rig chosen or fitted on the printed tables matches goes into a verdict's reason,
never into its word.  :data:`RULES` states each rule in one line, as the report shows it beside
the summary table; ``tests/test_verdicts.py`` feeds each rule constructed evidence and gets every
word of its vocabulary back.

The files keep their short keys (``data/rig/variants.json``, ``figures/noise_readings.csv``);
reader-facing text (the report, the README, ``python -m sixpoint reproduce``) names a rig by what
it is, from :data:`RIGS`.
"""

from __future__ import annotations

__all__ = ["RIGS", "RIG_DESCRIPTIONS", "SET_IN_ADVANCE", "rig_name", "TABLE_VERDICTS",
           "CLAIM_VERDICTS", "PLAIN_READING", "ALPHA", "RULES", "method_verdict", "table_verdict",
           "claim_verdict"]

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
PLAIN_READING = ("independent uniform noise in +-k px on every coordinate of every point, "
                 "drawn afresh at each level, on the rig set in advance")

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


#: The level of every test behind a verdict.
ALPHA = 0.05

#: Each rule in one line: what it checks and the word each outcome gives.
RULES = {
    "the method": "reproduced if both routes recover the invariants of exact random problems "
                  "to 1e-8, not reproduced otherwise.",
    "a table": "the plain reading against the table's own tests at 5 %: reproduced if it "
               "passes every one, reproduced in part if some, not reproduced if none; not "
               "testable if the images are not public.",
    "a claim": "its criterion checked on the printed numbers and under each simulation fixed "
               "in advance: holds if every check shows it, does not hold if none does, "
               "undetermined if they disagree; not testable if there is no check.",
}


def method_verdict(exact: bool) -> str:
    """The method's verdict: ``exact`` is whether both routes recover the invariants of exact
    problems.

    Examples
    --------
    >>> method_verdict(True), method_verdict(False)
    ('reproduced', 'not reproduced')
    """
    return "reproduced" if exact else "not reproduced"


def table_verdict(p_values) -> str:
    """A printed table's verdict from the plain reading's p-values on the table's own tests
    (``None``: the table cannot be regenerated, its images not being public).

    Raises
    ------
    ValueError
        ``p_values`` is empty, or holds a value outside [0, 1].

    Examples
    --------
    >>> table_verdict([0.5, 0.3]), table_verdict([0.5, 0.02]), table_verdict([0.01, 0.02])
    ('reproduced', 'reproduced in part', 'not reproduced')
    >>> table_verdict(None)
    'not testable'
    """
    if p_values is None:
        return TABLE_VERDICTS[3]
    p_values = [float(p) for p in p_values]
    if not p_values or any(not 0 <= p <= 1 for p in p_values):
        raise ValueError(f"`p_values` must hold at least one p in [0, 1], got {p_values}")
    passed = sum(p >= ALPHA for p in p_values)
    return TABLE_VERDICTS[0 if passed == len(p_values) else 1 if passed else 2]


def claim_verdict(printed, simulated=()) -> str:
    """A claim's verdict from whether its criterion holds on the printed numbers (``printed``:
    True, False, or None where the paper prints no number for it) and under each simulation fixed
    in advance (``simulated``: booleans).

    Examples
    --------
    >>> claim_verdict(True, [True]), claim_verdict(False, [False]), claim_verdict(True, [False])
    ('holds', 'does not hold', 'undetermined')
    >>> claim_verdict(None, [])
    'not testable'
    """
    evidence = ([] if printed is None else [bool(printed)]) + [bool(s) for s in simulated]
    if not evidence:
        return CLAIM_VERDICTS[3]
    return CLAIM_VERDICTS[0 if all(evidence) else 1 if not any(evidence) else 2]
