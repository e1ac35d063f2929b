"""Regenerate the tables and figures without Jupyter (``python -m sixpoint reproduce``).

Each entry of :data:`TABLES` calls the same package functions as the notebooks, with the same
parameters and seeds, and writes to the directory the caller names (default ``figures/`` in a
checkout, see :func:`sixpoint.study.report.default_output`).

Tables I-V come under one of two :data:`READINGS`: ``fit`` (the default), the study's answer --
every printed entry beside the value of the rig and the shared noise pattern fitted together to
Tables I, III and IV (:mod:`sixpoint.study.simulated.fit.forensic`, notebook 11; Tables II and V
and the asterisks are its predictions) -- written as ``tableN_fit``; and ``plain``, the text's
plain reading (independent U(-k, k) on every coordinate, one draw scaled by k, on the rig set
in advance, ``guess_60cm``), written as ``tableN_ours`` as notebooks 02 and 03 write it.

:func:`layout` gives what ``python -m sixpoint reproduce --table NAME`` prints for each of the
paper's Tables I-VII: the table in its own layout, every printed entry beside the plain
reading's band, the band of the readings not ruled out and the shared fit's value
(:mod:`sixpoint.study.simulated.entries`), with a verdict.
"""

from __future__ import annotations

import pathlib
import sys

__all__ = ["TABLES", "READINGS", "reproduce", "TITLES", "TABLE_SIX_VERDICTS", "reading_words",
           "table_layout", "table_six_layout", "table_seven_layout", "layout"]

#: The readings Tables I-V can be regenerated under, and what each is.
READINGS = {
    "fit": "the rig and one noise pattern shared by the nine views, scaled by k, fitted together "
           "to Tables I, III and IV (notebook 11); each printed entry beside the fit's value",
    "plain": "independent U(-k, k) on every coordinate, one draw scaled by k, on the rig set in "
             "advance (notebooks 02, 03)",
}


def _fit_table(number):
    def run(bar, out):
        from .report import save_table
        from .simulated.fit import forensic
        predicted = forensic.predictions(forensic.load_fit().iloc[0])
        table = predicted[predicted["table"] == number].drop(columns="table")
        save_table(table.reset_index(drop=True), f"table{_NUMBER[number]}_fit", digits=6,
                   directory=out)
    return run


_NUMBER = {"I": 1, "II": 2, "III": 3, "IV": 4, "V": 5}


def _table_one(bar, out):
    from .simulated.experiments import table_one
    from .report import save_table
    save_table(table_one(), "table1_ours", directory=out)


def _table_two(bar, out):
    from .simulated.experiments import table_two
    from .report import save_table
    save_table(table_two(), "table2_ours", directory=out)


def _noise_table(triplet, number):
    def run(bar, out):
        from .simulated.experiments import noise_table
        from .report import save_table
        save_table(noise_table(triplet), f"table{number}_ours", directory=out)
    return run


def _monte_carlo(bar, out):
    from .simulated.experiments import monte_carlo_table
    from .report import save_table
    triplets = {"1,2,3": (1, 2, 3), "4,5,6": (4, 5, 6), "7,8,9": (7, 8, 9)}
    for k, (label, t) in enumerate(bar(list(triplets.items()), "Monte Carlo, Tables III-V")):
        save_table(monte_carlo_table(t, draws=1000, rng=k), f"monte_carlo_{label.replace(',', '')}",
                   digits=5, directory=out)


def _distance(bar, out):
    from .simulated.experiments import distance_study
    from .simulated.plots import plot_distance
    from .report import save_figure, save_table
    study = distance_study(noise=1.5, draws=100, rng=7, progress=lambda it: bar(it, "84 triplets"))
    save_table(study, "distance_study", digits=5, directory=out)
    save_figure(plot_distance(study), "distance", directory=out)


def _table_six(bar, out):
    from .real import table_six
    from .report import save_table
    from .simulated.protocol import Reading
    save_table(table_six.table_bands(Reading(), "quarter of the area"), "table6_ours", digits=4,
               directory=out)


def _table_seven(bar, out):
    from .. import vgg
    from .real import real_data
    from .report import save_table
    try:
        sequences = {n: vgg.load_sequence(n) for n in ("merton_college_I", "model_house")}
    except vgg.VGGDataMissing as exc:
        sys.stderr.write(f"Table VII skipped: {exc}\n")
        return
    cases = [("merton_college_I", (0, 1, 2)), ("model_house", (0, 1, 2)),
             ("model_house", (0, 2, 4)), ("model_house", (2, 4, 6))]
    for name, views in bar(cases, "Table VII analogues"):
        reference = real_data.choose_reference_points(sequences[name], views)
        save_table(real_data.table_seven(sequences[name], views, reference),
                   f"table7_{name}_{''.join(map(str, views))}", digits=6, directory=out)


#: Table name -> function writing it (and its figure) under figures/ (Tables I-V under the
#: plain reading; :data:`FIT_TABLES` under the fit).
TABLES = {
    "I": _table_one, "II": _table_two,
    "III": _noise_table((1, 2, 3), 3), "IV": _noise_table((4, 5, 6), 4),
    "V": _noise_table((7, 8, 9), 5), "monte-carlo": _monte_carlo, "distance": _distance,
    "VI": _table_six, "VII": _table_seven,
}
FIT_TABLES = {name: _fit_table(name) for name in _NUMBER}


def reproduce(names, progress: bool = True, out=None, reading: str = "fit") -> list:
    """Regenerate the named tables (keys of :data:`TABLES`) under ``out`` (default
    :func:`~sixpoint.study.report.default_output`), Tables I-V under ``reading`` (a key of
    :data:`READINGS`), with tqdm progress bars on stderr; returns the paths written.

    Raises
    ------
    ValueError
        ``reading`` is not one of :data:`READINGS`.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> out = pathlib.Path(tempfile.mkdtemp())
    >>> [p.name for p in reproduce(["III"], progress=False, out=out)]
    ['table3_fit.csv', 'table3_fit.md']
    >>> [p.name for p in reproduce(["III"], progress=False, out=out, reading="plain")]
    ['table3_ours.csv', 'table3_ours.md']
    """
    if reading not in READINGS:
        raise ValueError(f"`reading` must be one of {list(READINGS)}, got {reading!r}")
    from tqdm import tqdm

    from .report import default_output

    out = pathlib.Path(default_output() if out is None else out)
    out.mkdir(parents=True, exist_ok=True)
    before = {p: p.stat().st_mtime_ns for p in out.iterdir()}
    bar = lambda iterable, label: tqdm(iterable, desc=label, disable=not progress,
                                       file=sys.stderr, leave=False)
    for name in names:
        (FIT_TABLES if reading == "fit" and name in FIT_TABLES else TABLES)[name](bar, out)
    return sorted(p for p in out.iterdir() if before.get(p) != p.stat().st_mtime_ns)


# --- The paper's tables in their own layout (``python -m sixpoint reproduce --table I``) ---

#: What each of the paper's tables is, in one line (from its caption), and the other entries.
TITLES = {
    "I": "invariants from seven triplets of the nine simulated views at +-1.5 px; d: each value "
         "minus the mean of the seven; their mean, sigma and sigma/mean",
    "II": "every real solution, true and spurious, of four triplets of simulated views at "
          "+-1.5 px",
    "III": "simulated views 1, 2, 3 at pixel errors +-0.5 to +-5.5 px; d: each value minus the "
           "ground truth",
    "IV": "simulated views 4, 5, 6 at pixel errors +-0.5 to +-5.5 px; d: each value minus the "
          "ground truth",
    "V": "simulated views 7, 8, 9 at pixel errors +-0.5 to +-5.5 px; d: each value minus the "
         "ground truth",
    "VI": "invariants from the real sequence of 24 images, 13 triplets at camera distances 2 "
          "to 12; d, mean, sigma and sigma/mean",
    "VII": "known against computed invariants of seven six-point sets of the wooden house, "
           "from three images",
    "monte-carlo": "Tables III-V as 1000 independent draws per cell (notebook 03)",
    "distance": "the error against the distance between views, 84 triplets (notebook 04)",
}

#: Table VI's verdict on one printed entry: it has one band, that of the plain reading.
TABLE_SIX_VERDICTS = {
    "inside the band": "the printed value lies inside the plain reading's 95 % band",
    "outside the band": "the printed value lies outside the plain reading's 95 % band",
}

#: Table VI's plain reading, in words.
TABLE_SIX_READING = ("independent uniform noise in +-1 px on every coordinate, on a simulated "
                     "sequence built to the paper's numbers (the object fills a quarter of the "
                     "image's area)")
_WIDTH = 104


def _wrap(text, indent="  "):
    import textwrap
    return textwrap.wrap(text, _WIDTH, initial_indent=indent, subsequent_indent=indent + "  ")


def _number(value) -> str:
    import math
    return "-" if value is None or (isinstance(value, float) and math.isnan(value)) \
        else f"{value + 0.0:.6g}"


def _printed_text(value, half_unit) -> str:
    import math
    decimals = max(0, round(-math.log10(2 * half_unit)))
    return f"{value:.{decimals}f}"


def _grid(header, rows) -> list:
    """Lines of a plain text table: columns left-aligned, two spaces apart."""
    widths = [max(len(str(c)) for c in column) for column in zip(header, *rows)]
    line = lambda cells: "  ".join(str(c).ljust(w) for c, w in zip(cells, widths)).rstrip()
    return [line(header), line(["-" * w for w in widths]), *(line(r) for r in rows)]


def reading_words(members) -> list:
    """Which readings the bands of Tables I-V use, in words: the plain reading, the readings
    not ruled out with their rigs, and the shared fit.

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> words = reading_words([("scan_best", Reading()), ("scan_best", Reading(views="shared"))])
    >>> words[0][:20], words[1][:40]
    ('The plain reading: i', 'The readings not ruled out: 2, each on i')
    """
    from collections import Counter

    from .labels import PLAIN_READING, rig_name
    rigs = Counter(rig for rig, _ in members)
    return [f"The plain reading: {PLAIN_READING}.",
            f"The readings not ruled out: {len(members)}, each on its own rig: "
            + "; ".join(f"{n} on {rig_name(rig)}" for rig, n in rigs.items()) + ".",
            f"The shared fit: {rig_name('forensic_fit')}. Its values are fitted for Tables I, "
            "III and IV, and predicted for Tables II and V."]


def table_layout(name, entries=None, members=None) -> list:
    """Table ``name`` (I-V) in the paper's layout, as lines under about 110 columns: its rows
    in the paper's order (Table I's mean, sigma and sigma/mean rows too), each printed entry
    beside the plain reading's median and 95 % band, the envelope of the bands of the readings
    not ruled out, how many of them hold it, and the verdict; then each entry beside the
    shared fit's value, fitted or predicted.

    ``entries``: :func:`sixpoint.study.simulated.entries.printed_entries` (computed if
    omitted, with ``members``).

    Raises
    ------
    ValueError
        ``name`` is not one of Tables I-V.

    Examples
    --------
    >>> table_layout("VIII")
    Traceback (most recent call last):
    ...
    ValueError: `name` must be one of ['I', 'II', 'III', 'IV', 'V'], got 'VIII'
    """
    if name not in _NUMBER:
        raise ValueError(f"`name` must be one of {list(_NUMBER)}, got {name!r}")
    from .simulated import entries as en
    members = en.set_members() if members is None else tuple(members)
    entries = en.printed_entries(members=members) if entries is None else entries
    half = en.printed_values()["half_unit"].to_numpy()
    table = entries.assign(half_unit=half)
    table = table[table["table"] == name]
    lines = _wrap(f"Table {name}: {TITLES[name]}.", "")
    lines += ["Readings used:"] + [w for words in reading_words(members) for w in _wrap(words)]
    rows, fits, previous, partial = [], [], None, {}
    for _, e in table.iterrows():
        key = f"{e['row']} {e['root']}".strip()
        label = key if key != previous else ""
        previous = key
        printed = _printed_text(e["printed"], e["half_unit"])
        if e["plain_found"] < 1:
            partial[e["row"]] = e["plain_found"]
        rows.append([label, e["column"], printed, _number(e["plain_median"]),
                     f"{_number(e['plain_low'])} to {_number(e['plain_high'])}",
                     f"{_number(e['set_low'])} to {_number(e['set_high'])}", e["set_inside"],
                     e["verdict"]])
        agrees = {True: "yes", False: "no", None: "-"}[e["fit_agrees"]]
        fits.append([label, e["column"], printed, _number(e["fit"]), e["fit_role"] or "-",
                     agrees])
    lines += ["", "Each printed entry beside its central 95 % bands (1000 realisations each):"]
    lines += _grid(["row", "column", "printed", "median", "plain band", "set's band", "held by",
                    "verdict"], rows)
    notes = ("The median and the plain band are the plain reading's. The set's band spans the "
             "bands of every reading not ruled out; 'held by' counts those bands that hold the "
             "printed value.")
    if partial:
        notes += (" A spurious root needs three real roots; its bands are over the realisations "
                  "that have them (under the plain reading: " + ", ".join(
                      f"{share:.0%} for {row}" for row, share in partial.items()) + ").")
    lines += [""] + _wrap(notes, "") + _wrap("Verdicts: " + "; ".join(
        f"'{w}': {m}" for w, m in en.VERDICTS.items()) + ".", "")
    tolerance = en.fit_tolerance()
    lines += ["", "Each printed entry beside the shared fit's value:"]
    lines += _grid(["row", "column", "printed", "fit", "fitted or predicted", "agrees"], fits)
    lines += [""] + _wrap(f"A fitted value agrees when it lies within the printed rounding. A "
                          f"predicted value agrees when it lies within {tolerance:.2g} of the "
                          "printed one (the fit's largest residual on what it saw), a spurious "
                          "root within 10 %.", "")
    return lines


def table_six_layout(draws=1000, rng=0) -> list:
    """Table VI in the paper's layout: every printed entry of the real sequence (the 13
    triplets' alpha, beta, gamma and d, and the mean, sigma and sigma/mean of the first 11
    rows, as printed) beside its 95 % band under the plain reading of a simulated sequence
    built to the paper's numbers, with a verdict of :data:`TABLE_SIX_VERDICTS`.

    Examples
    --------
    >>> lines = table_six_layout(draws=40)
    >>> lines[0].startswith("Table VI:"), any(line.startswith("mean") for line in lines)
    (True, True)
    """
    import pandas as pd

    from .paper_tables import PAPER_DIR
    from .real import table_six
    from .simulated.entries import band
    from .simulated.protocol import Reading
    closest = table_six.simulate(Reading(), "quarter of the area", draws=draws,
                                 rng=rng)["closest"]                       # (draws, 13, 3)
    printed = pd.read_csv(PAPER_DIR / "table6.csv", comment="#", dtype=str).set_index("triplet")
    first = closest[:, :11]
    mean = first.mean(axis=1)
    sigma = first.std(axis=1, ddof=1)
    values = {"d": closest - mean[:, None], "mean": mean, "sigma": sigma, "sigma/mean":
              sigma / mean}
    names = ("alpha", "beta", "gamma")
    rows = []

    def add(label, column, text, sample):
        median, low, high, _ = band(sample)
        verdict = "inside the band" if low <= float(text) <= high else "outside the band"
        rows.append([label, column, text, _number(median), f"{_number(low)} to "
                     f"{_number(high)}", verdict])

    for i, t in enumerate(table_six.TRIPLETS):
        label = ",".join(map(str, t))
        for j, name in enumerate(names):
            add(label if j == 0 else "", name, printed.loc[label, name], closest[:, i, j])
            add("", f"d{j + 1}", printed.loc[label, f"d{j + 1}"], values["d"][:, i, j])
    for row in ("mean", "sigma", "sigma/mean"):
        for j, name in enumerate(names):
            add(row if j == 0 else "", name, printed.loc[row, name], values[row][:, j])
    truth = printed.loc["ground truth", list(names)].tolist()
    lines = [*_wrap(f"Table VI: {TITLES['VI']}.", ""), "Readings used:",
             *_wrap(f"The plain reading: {TABLE_SIX_READING}; {draws} realisations."),
             *_wrap("d is each value minus the mean of the first 11 rows, and the mean and "
                    "sigma are of those rows, as the printed ones are (the text does not say "
                    "the last two rows were left out)."),
             f"  Ground truth, as printed: {', '.join(truth)}.", ""]
    lines += _grid(["row", "column", "printed", "median", "95 % band", "verdict"], rows)
    lines += ["", *_wrap("Verdicts: " + "; ".join(f"'{w}': {m}" for w, m in
                                                 TABLE_SIX_VERDICTS.items()) + ".", "")]
    counts = pd.Series([r[-1] for r in rows]).value_counts().reindex(
        list(TABLE_SIX_VERDICTS), fill_value=0)
    lines.append(f"{counts['inside the band']} of {len(rows)} printed entries lie inside the "
                 "plain reading's band.")
    return lines


def table_seven_layout() -> list:
    """Table VII in the paper's layout: each printed six-point set's known and computed
    invariants with the paper's own error; then the study's analogue on the public VGG
    sequences (``SIXPOINT_VGG_DATA``), or a line saying it was skipped.

    Examples
    --------
    >>> table_seven_layout()[0].startswith("Table VII:")
    True
    """
    import numpy as np

    from .. import vgg
    from .paper_tables import load_paper_table
    from .real import real_data
    paper = load_paper_table(7)
    errors = real_data.table_seven_errors()
    rows = []
    for (_, p), (_, e) in zip(paper.iterrows(), errors.iterrows()):
        known = ", ".join(f"{p[f'known_{n}']:.6g}" for n in ("alpha", "beta", "gamma"))
        computed = ", ".join(f"{p[f'computed_{n}']:.6g}" for n in ("alpha", "beta", "gamma"))
        rows.append([p["set"], known, computed + (" *" if p["computed_unique"] else ""),
                     f"{e['rel_error']:.3f}", f"{e['angle_deg']:.2f}"])
    lines = [*_wrap(f"Table VII: {TITLES['VII']}.", ""), "",
             "The paper's sets (* one real solution):"]
    lines += _grid(["set", "known alpha, beta, gamma", "computed alpha, beta, gamma",
                    "relative error", "angle (deg)"], rows)
    lines += ["", f"The paper's median relative error: {np.median(errors['rel_error']):.3f} "
                  f"over {len(errors)} sets."]
    try:
        sequences = {n: vgg.load_sequence(n) for n in ("merton_college_I", "model_house")}
    except vgg.VGGDataMissing as exc:
        return lines + ["", *_wrap("The study's analogue is skipped: the VGG sequences are not "
                                   f"found ({exc}).", "")]
    cases = [("merton_college_I", (0, 1, 2)), ("model_house", (0, 1, 2)),
             ("model_house", (0, 2, 4)), ("model_house", (2, 4, 6))]
    analogue = []
    for name, views in cases:
        reference = real_data.choose_reference_points(sequences[name], views)
        summary = real_data.summarize(real_data.table_seven(sequences[name], views, reference))
        analogue.append([name.replace("_", " "), ", ".join(str(v + 1) for v in views),
                         str(summary["sets"]), f"{summary['median_rel_error']:.3f}",
                         f"{summary['within_10pct']:.0%}", f"{summary['median_angle_deg']:.2f}",
                         f"{summary['unique_share']:.0%}"])
    lines += ["", *_wrap("The study's analogue: the public VGG sequences, each other tracked "
                         "point as the sixth, its known invariants from the published 3-D "
                         "points (the wooden house's images are not public):", "")]
    lines += _grid(["sequence", "views", "sets", "median relative error", "within 10 %",
                    "median angle (deg)", "one real solution"], analogue)
    return lines


def layout(name, entries=None, members=None) -> list:
    """The lines ``reproduce --table NAME`` prints for one of the paper's tables (I-VII);
    empty for the other entries of :data:`TABLES`.

    Examples
    --------
    >>> layout("monte-carlo")
    []
    """
    if name in _NUMBER:
        return table_layout(name, entries, members)
    if name == "VI":
        return table_six_layout()
    if name == "VII":
        return table_seven_layout()
    return []
