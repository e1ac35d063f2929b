"""The rules that turn evidence into a verdict word, one function each.

Every rule reads only evidence fixed before any printed number was looked at: the paper's own
printed numbers, and simulations under the text's plain reading on the rig set in advance.  What a
reading or rig chosen or fitted on the printed tables matches goes into a verdict's reason, never
into its word.  :data:`RULES` states each rule in one line, as the report shows it beside the
summary table; ``tests/test_verdicts.py`` feeds each rule constructed evidence and gets every word
of its vocabulary back.
"""

from __future__ import annotations

from .labels import CLAIM_VERDICTS, TABLE_VERDICTS

__all__ = ["ALPHA", "RULES", "method_verdict", "table_verdict", "claim_verdict"]

#: The level of every test behind a verdict.
ALPHA = 0.05

#: Each rule in one line: what it checks and the word each outcome gives.
RULES = {
    "the method": "reproduced if both routes recover the invariants of exact random problems "
                  "to 1e-8, not reproduced otherwise.",
    "a table": "the plain reading against the table's own tests at 5 %: reproduced if it "
               "passes every test, reproduced in part if some, not reproduced if none; not "
               "testable if the images are not public.",
    "a claim": "the claim's criterion on the printed numbers and under the simulations fixed "
               "in advance: holds if all show it, does not hold if none does, undetermined if "
               "they disagree; not testable if there is neither.",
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
