"""The paper's Tables I-VI in their own layout, each printed row with the regenerated rows
beneath it (``python -m sixpoint reproduce --table NAME``).

Tables I-V: :func:`entry_records` gives one record per printed entry (the printed text with its
marks, the plain reading's median and central 95 % band from
:func:`sixpoint.study.simulated.entries.printed_entries`, what the entry reads, the band of the
readings not ruled out and the shared fit's difference in units of the printed rounding);
:func:`paper_grid` lays the records out as the paper prints the table; :func:`own_tests_lines`
puts the table's own tests above it (:func:`sixpoint.study.simulated.table_tests.table_tests`).
Table VI's records are made alike in :mod:`sixpoint.study.reproduce`.

What an entry reads (:data:`READS`): a band that holds the printed value but is wider than
:data:`TOO_WIDE` times the printed deviation from the truth (:func:`reference_deviation`) is
*too wide to inform*: it would hold an exact value as well as the printed one.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["TOO_WIDE", "READS", "READS_RULE", "COLUMNS", "reference_deviation", "reads",
           "errata", "entry_records", "paper_grid", "fit_grid", "own_tests_lines",
           "FIT_NOTE"]

#: A band that holds the printed value reads "too wide" when its width exceeds this many times
#: the printed deviation from the truth.
TOO_WIDE = 10
#: What one printed entry reads against a band, and what each word means.
READS = {
    "inside": "the band holds the printed value and is at most ten times as wide as the "
              "printed deviation from the truth",
    "OUTSIDE": "the printed value lies outside the band",
    "too wide": "the band holds the printed value but is wider than ten times the printed "
                "deviation from the truth: it would hold the exact value too, and says nothing",
}
#: The rule, in one line, as the layout states it.
READS_RULE = ("'too wide': the band holds the printed value but is wider than ten times the "
              "printed deviation from the truth (|value - truth| for alpha, beta, gamma and the "
              "mean; |d|, sigma or sigma/mean itself for the others; at least the printed "
              "rounding), so it would hold the exact value as well.")
#: The shared fit, as the layout says where it shows it (``tolerance``: the fit's largest residual
#: on what it saw, :func:`~sixpoint.study.simulated.entries.fit_tolerance`).
FIT_NOTE = ("Appendix (notebook 11), the shared fit: the rig and one noise pattern fitted "
            "together to Tables I, III and IV. Each number is its value minus the printed one, "
            "in units of the printed rounding (half a unit of the last printed digit; a "
            "spurious root of Table II: in % of the printed value). f: fitted (the fit saw it; "
            "it agrees within +-1), p: predicted (it agrees within the fit's largest residual "
            "on what it saw, {tolerance:.2g}, or a spurious root within 10 %).")
#: The paper's columns of Tables I and III-V (and VI), in order.
COLUMNS = ("alpha", "d1", "beta", "d2", "gamma", "d3")
_NAMES = ("alpha", "beta", "gamma")
_NUMBER = {"I": 1, "II": 2, "III": 3, "IV": 4, "V": 5, "VI": 6}


def reference_deviation(column, row, printed, truth, half_unit) -> float:
    """The printed deviation from the truth an entry's band is held to: ``|printed - truth|``
    for alpha, beta, gamma (any row but sigma and sigma/mean), ``|printed|`` for d, sigma and
    sigma/mean (their truth is 0); at least ``half_unit``, the printed rounding.

    ``truth`` maps alpha, beta and gamma to the ground truth.

    Examples
    --------
    >>> truth = {"alpha": 0.526421, "beta": 1.88062, "gamma": 0.745762}
    >>> round(reference_deviation("alpha", "+-0.5", 0.527054, truth, 5e-7), 6)
    0.000633
    >>> reference_deviation("d1", "+-0.5", 0.00063, truth, 5e-6)
    0.00063
    >>> reference_deviation("alpha", "sigma", 0.0048, truth, 5e-5)
    0.0048
    """
    if column in _NAMES and row not in ("sigma", "sigma/mean"):
        deviation = abs(printed - truth[column])
    else:
        deviation = abs(printed)
    return max(float(deviation), float(half_unit))


def reads(printed, low, high, reference) -> str:
    """What a printed entry reads against its band (a word of :data:`READS`); "-" where there
    is no band.

    Examples
    --------
    >>> reads(0.5, 0.4, 0.6, 0.05), reads(0.5, 0.0, 1.0, 0.05), reads(0.7, 0.4, 0.6, 0.05)
    ('inside', 'too wide', 'OUTSIDE')
    >>> reads(0.5, float("nan"), float("nan"), 0.05)
    '-'
    """
    if not (np.isfinite(low) and np.isfinite(high)):
        return "-"
    if not low <= printed <= high:
        return "OUTSIDE"
    return "too wide" if high - low > TOO_WIDE * reference else "inside"


def errata(name) -> dict:
    """The printed d of Table ``name`` (III-V) whose sign the printed values contradict
    (:func:`sixpoint.study.paper_tables.printed_difference_check`): ``(row, column) -> the d
    the printed values give``.

    Examples
    --------
    >>> errata("V")
    {('+-5.5', 'd1'): -0.025}
    >>> errata("I")
    {}
    """
    from ..paper_tables import printed_difference_check
    if name not in ("III", "IV", "V"):
        return {}
    check = printed_difference_check(_NUMBER[name])
    flipped = check[check["sign_flipped"]]
    return {(f"+-{float(r['row']):g}", r["d"]): float(f"{r['from_truth']:.2g}")
            for _, r in flipped.iterrows()}


def _marks(name) -> dict:
    """The asterisks the paper prints (one real solution): ``(row, column) -> True``."""
    from ..paper_tables import load_paper_table
    marks = {}
    if name == "I":
        table = load_paper_table(1).iloc[:7]
        for _, r in table.iterrows():
            for n in _NAMES:
                marks[(r["row"], n)] = bool(r[f"unique_{n}"])
    elif name in ("III", "IV", "V"):
        for _, r in load_paper_table(_NUMBER[name]).iterrows():
            for n in _NAMES:
                marks[(f"+-{float(r['noise']):g}", n)] = bool(r["unique"])
    return marks


def _text(value, half_unit) -> str:
    decimals = max(0, round(-np.log10(2 * half_unit)))
    return f"{value:.{decimals}f}"


def _number(value) -> str:
    return "-" if value is None or not np.isfinite(value) else f"{value + 0.0:.6g}"


def entry_records(name, entries) -> pd.DataFrame:
    """One record per printed entry of Table ``name`` (I-V), in the printed order.

    ``entries``: :func:`sixpoint.study.simulated.entries.printed_entries`.

    Returns
    -------
    pandas.DataFrame
        ``table``, ``row``, ``root`` (Table II), ``column``, ``printed`` (the text as printed,
        ``*`` where the paper prints an asterisk, ``!`` where it prints d with the wrong sign)
        and ``value``; ``plain_median``, ``plain_low``, ``plain_high``, ``plain_found`` and
        ``reads`` (:data:`READS`) against the plain reading's band; ``set_low``, ``set_high``,
        ``set_inside`` and ``set_reads`` against the envelope of the bands of the readings not
        ruled out; ``fit``, ``fit_role`` and ``fit_roundings`` (fit minus printed in units of
        the printed rounding); ``erratum`` (the d the printed values give, else NaN).

    Raises
    ------
    ValueError
        ``name`` is not one of Tables I-V.

    Examples
    --------
    >>> from sixpoint.study.simulated.entries import printed_entries
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> few = [("scan_best", Reading(views="shared"))]
    >>> records = entry_records("V", printed_entries(draws=40, members=few))
    >>> len(records), records.loc[records["erratum"].notna(), "printed"].tolist()
    (36, ['0.025!'])
    """
    from ..paper_tables import ground_truth
    from .entries import printed_values
    if name not in ("I", "II", "III", "IV", "V"):
        raise ValueError(f"`name` must be one of ['I', 'II', 'III', 'IV', 'V'], got {name!r}")
    half = printed_values()["half_unit"].to_numpy()
    table = entries.assign(half_unit=half)
    table = table[table["table"] == name]
    truth = dict(zip(_NAMES, ground_truth()))
    marks, wrong = _marks(name), errata(name)
    records = []
    for _, e in table.iterrows():
        key = (e["row"], e["column"])
        reference = reference_deviation(e["column"], e["row"], e["printed"], truth,
                                        e["half_unit"])
        text = _text(e["printed"], e["half_unit"])
        text += "*" if marks.get(key) else ""
        text += "!" if key in wrong else ""
        fit = float(e["fit"])
        records.append({
            "table": name, "row": e["row"], "root": e["root"], "column": e["column"],
            "printed": text, "value": e["printed"], "plain_median": e["plain_median"],
            "plain_low": e["plain_low"], "plain_high": e["plain_high"],
            "plain_found": e["plain_found"],
            "reads": reads(e["printed"], e["plain_low"], e["plain_high"], reference),
            "set_low": e["set_low"], "set_high": e["set_high"], "set_inside": e["set_inside"],
            "set_reads": reads(e["printed"], e["set_low"], e["set_high"], reference),
            "fit": fit, "fit_role": e["fit_role"],
            "fit_roundings": (float(f"{(fit - e['printed']) / e['half_unit']:.3g}")
                              if np.isfinite(fit) else np.nan),
            "erratum": wrong.get(key, np.nan)})
    return pd.DataFrame.from_records(records)


def _grid(header, rows) -> list:
    """Lines of a plain text table: the first column left-aligned, the others right-aligned,
    two spaces apart; a row of None is an empty line."""
    body = [r for r in rows if r is not None]
    widths = [max(len(str(c)) for c in column) for column in zip(header, *body)]

    def line(cells):
        return "  ".join(str(c).ljust(w) if i < 2 else str(c).rjust(w)
                         for i, (c, w) in enumerate(zip(cells, widths))).rstrip()
    return [line(header), line(["-" * w for w in widths])] + [
        "" if r is None else line(r) for r in rows]


def paper_grid(records, columns=COLUMNS, rows=("median", "2.5 %", "97.5 %", "reads"),
               label="row", prefix="plain_") -> list:
    """``records`` (:func:`entry_records`, or Table VI's alike) laid out as the paper
    prints the table: one printed row per printed row, in the printed order, ``columns`` across
    (an entry the paper leaves empty is blank), and under it the regenerated ``rows`` in the
    same columns: the median, the band's 2.5 % and 97.5 % points and what the entry reads.

    Examples
    --------
    >>> r = pd.DataFrame({"row": ["+-0.5", "+-0.5"], "root": ["", ""], "column": ["alpha", "d1"],
    ...                   "printed": ["0.527054", "0.00063"], "plain_median": [0.526, 0.0],
    ...                   "plain_low": [-0.6, -1.1], "plain_high": [0.6, 0.1],
    ...                   "reads": ["too wide", "too wide"]})
    >>> print("\\n".join(paper_grid(r, columns=("alpha", "d1"))))
    row                alpha        d1
    -----  -------  --------  --------
    +-0.5  printed  0.527054   0.00063
           median      0.526         0
           2.5 %        -0.6      -1.1
           97.5 %        0.6       0.1
           reads    too wide  too wide
    """
    source = {"median": f"{prefix}median", "2.5 %": f"{prefix}low", "97.5 %": f"{prefix}high",
              "reads": "reads", "held by": "set_inside"}
    keys = list(dict.fromkeys(zip(records["row"], records["root"])))
    by_key = {key: group.set_index("column") for key, group in
              records.groupby(["row", "root"], sort=False)}
    out = []
    for n, key in enumerate(keys):
        group = by_key[key]
        title = f"{key[0]} {key[1]}".strip()
        cell = lambda c, field: (group.loc[c, field] if c in group.index else "")
        out.append([title, "printed", *(cell(c, "printed") for c in columns)])
        for kind in rows:
            values = [cell(c, source[kind]) if cell(c, "reads") != "" else "" for c in columns]
            if kind in ("median", "2.5 %", "97.5 %"):
                values = [_number(v) if v != "" else "" for v in values]
            out.append(["", kind, *values])
        if n < len(keys) - 1:
            out.append(None)
    return _grid([label, "", *columns], out)


def fit_grid(records, columns=COLUMNS, label="row") -> list:
    """The shared fit's difference from each printed entry, in units of the printed rounding,
    in the paper's layout (each number followed by ``f``, fitted, or ``p``, predicted; a
    spurious root of Table II in % of the printed value).

    Examples
    --------
    >>> r = pd.DataFrame({"row": ["+-0.5"] * 2, "root": [""] * 2, "column": ["alpha", "d1"],
    ...                   "value": [0.527054, 0.00063], "fit": [0.527079, 0.00064],
    ...                   "fit_roundings": [50.0, 2.0], "fit_role": ["fitted"] * 2})
    >>> fit_grid(r, columns=("alpha", "d1"))[2].split()
    ['+-0.5', '+50', 'f', '+2.0', 'f']
    """
    keys = list(dict.fromkeys(zip(records["row"], records["root"])))
    by_key = {key: group.set_index("column") for key, group in
              records.groupby(["row", "root"], sort=False)}
    rows = []
    for key in keys:
        group = by_key[key]

        def cell(c):
            if c not in group.index or not np.isfinite(group.loc[c, "fit_roundings"]):
                return "" if c not in group.index else "-"
            x, role = group.loc[c, "fit_roundings"], group.loc[c, "fit_role"][0]
            if key[1].startswith("spurious"):         # the fit's rule there: within 10 %
                share = 100 * (group.loc[c, "fit"] / group.loc[c, "value"] - 1)
                return f"{share:+.0f} % {role}"
            return f"{x:+.0f} {role}" if abs(x) >= 9.5 else f"{x:+.1f} {role}"
        rows.append([f"{key[0]} {key[1]}".strip(), "", *(cell(c) for c in columns)])
    return _grid([label, "", *columns], rows)


def own_tests_lines(tests) -> list:
    """The table's own tests (:func:`sixpoint.study.simulated.table_tests.table_tests`) as
    lines: the statistic on the printed numbers, the plain reading's median and 95 % band, its p with the
    realisations and the smallest p they allow, and whether the plain reading fails it.

    Examples
    --------
    >>> t = pd.DataFrame({"words": ["its spread"], "printed": [0.0083], "median": [0.45],
    ...                   "low": [0.1], "high": [2.4], "p": [0.0198], "draws": [100],
    ...                   "smallest": [2 / 101], "p_rerun": [float("nan")],
    ...                   "draws_rerun": [float("nan")], "fails": [True]})
    >>> own_tests_lines(t)[2].split()[-3:]
    ['(100)', '0.0198', 'fails']
    """
    rows = []
    for _, t in tests.iterrows():
        rerun = ("" if not np.isfinite(t["p_rerun"]) else
                 f"{t['p_rerun']:.3g} ({int(t['draws_rerun'])})")
        rows.append([t["words"], f"{t['printed']:.3g}", f"{t['median']:.2g}",
                     f"{t['low']:.2g} to {t['high']:.2g}", f"{t['p']:.3g} ({int(t['draws'])})",
                     f"{t['smallest']:.3g}", *([rerun] if tests["p_rerun"].notna().any() else []),
                     "fails" if t["fails"] else "passes"])
    header = ["test", "printed", "median", "95 % band", "p (draws)", "lowest p",
              *(["rerun p"] if tests["p_rerun"].notna().any() else []), "plain"]
    widths = [max(len(str(c)) for c in column) for column in zip(header, *rows)]
    line = lambda cells: "  ".join(str(c).ljust(w) for c, w in zip(cells, widths)).rstrip()
    return [line(header), line(["-" * w for w in widths]), *(line(r) for r in rows)]
