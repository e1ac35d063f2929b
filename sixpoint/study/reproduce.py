"""Regenerate the tables and figures without Jupyter (``python -m sixpoint reproduce``).

Each entry of :data:`TABLES` calls the same package functions as the notebooks, with the same
parameters and seeds, and writes to the directory the caller names (default
:func:`default_tables`, ``build/tables/``, which git ignores).

Tables I-V come under one of two :data:`READINGS`: ``plain`` (the default), the text's plain
reading (independent U(-k, k) on every coordinate, one draw scaled by k, on the rig set in
advance, ``guess_60cm``), written as ``tableN_ours`` as notebooks 02 and 03 write it; and
``fit``, the values of notebook 11's appendix -- the rig and one noise pattern fitted together
to Tables I, III and IV (:mod:`sixpoint.study.simulated.fit.forensic`; Tables II and V and the
asterisks are its predictions) -- written as ``tableN_fit``.  Its values say how far one
pattern fitted to the printed numbers reaches, not what the paper did.

:func:`layout` gives what ``python -m sixpoint reproduce --table NAME`` prints for each of the
paper's Tables I-VII: the table's own tests at the top, then the table in the paper's layout
with the plain reading's median and band beneath each printed row
(:mod:`sixpoint.study.simulated.side_by_side`), then the shared fit's differences as the
appendix's;
:func:`table_layout` is the long form, one line per printed entry (``--long``).
:func:`write_layout` writes what was printed.
"""

from __future__ import annotations

import functools
import pathlib
import sys

__all__ = ["TABLES", "READINGS", "reproduce", "default_tables", "TITLES", "TABLE_SIX_VERDICTS",
           "reading_words", "table_layout", "paper_layout", "table_six_layout",
           "table_seven_layout", "layout", "layout_records", "write_layout", "BAND_DRAWS",
           "own_tests", "table_six_records", "table_six_paper_layout"]

#: Realisations behind each entry's band
#: (:func:`~sixpoint.study.simulated.entries.printed_entries`).
BAND_DRAWS = 1000


def default_tables():
    """Where ``reproduce`` writes when the caller names no directory: ``build/tables/`` of the
    checkout this package runs from (git ignores ``build/``), else of the working directory.

    Examples
    --------
    >>> default_tables().parts[-2:]
    ('build', 'tables')
    """
    checkout = pathlib.Path(__file__).resolve().parents[2]
    if (checkout / "pyproject.toml").is_file() and (checkout / "notebooks").is_dir():
        return checkout / "build" / "tables"
    return pathlib.Path.cwd() / "build" / "tables"

#: The readings Tables I-V can be regenerated under, and what each is.
READINGS = {
    "plain": "the text's plain reading: independent U(-k, k) on every coordinate, one draw "
             "scaled by k, on the rig set in advance (notebooks 02, 03)",
    "fit": "notebook 11's appendix: the rig and one noise pattern shared by the nine views, "
           "scaled by k, fitted together to Tables I, III and IV (a fit to the printed "
           "numbers, not a reading of the text); each printed entry beside the fit's value",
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


def reproduce(names, progress: bool = True, out=None, reading: str = "plain") -> list:
    """Regenerate the named tables (keys of :data:`TABLES`) under ``out`` (default
    :func:`default_tables`), Tables I-V under ``reading`` (a key of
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
    ['table3_ours.csv', 'table3_ours.md']
    >>> [p.name for p in reproduce(["III"], progress=False, out=out, reading="fit")]
    ['table3_fit.csv', 'table3_fit.md']
    """
    if reading not in READINGS:
        raise ValueError(f"`reading` must be one of {list(READINGS)}, got {reading!r}")
    from tqdm import tqdm

    out = pathlib.Path(default_tables() if out is None else out)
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


def _table_entries(name, entries, members):
    """``(members, entries)`` for Table ``name``: the readings not ruled out and the printed
    entries beside their bands (each computed where omitted)."""
    if name not in _NUMBER:
        raise ValueError(f"`name` must be one of {list(_NUMBER)}, got {name!r}")
    from .simulated import entries as en
    members = en.set_members() if members is None else tuple(members)
    return members, (en.printed_entries(members=members) if entries is None else entries)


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
    members, entries = _table_entries(name, entries, members)
    from .simulated import entries as en
    half = en.printed_values()["half_unit"].to_numpy()
    table = entries.assign(half_unit=half)
    table = table[table["table"] == name]
    lines = _wrap(f"Table {name}: {TITLES[name]}.", "")
    lines += ["Readings used:"] + [w for words in reading_words(members) for w in _wrap(words)]
    from .simulated import side_by_side as sb
    records = sb.entry_records(name, entries)
    rows, fits, previous, partial = [], [], None, {}
    for (_, e), (_, r) in zip(table.iterrows(), records.iterrows()):
        key = f"{e['row']} {e['root']}".strip()
        label = key if key != previous else ""
        previous = key
        printed = _printed_text(e["printed"], e["half_unit"])
        if e["plain_found"] < 1:
            partial[e["row"]] = e["plain_found"]
        rows.append([label, e["column"], printed, _number(e["plain_median"]),
                     f"{_number(e['plain_low'])} to {_number(e['plain_high'])}", r["reads"],
                     f"{_number(e['set_low'])} to {_number(e['set_high'])}", e["set_inside"],
                     e["verdict"]])
        agrees = {True: "yes", False: "no", None: "-"}[e["fit_agrees"]]
        roundings = (e["fit"] - e["printed"]) / e["half_unit"]
        fits.append([label, e["column"], printed, _number(e["fit"]), e["fit_role"] or "-",
                     agrees, "-" if not roundings == roundings else f"{roundings:+.3g}"])
    lines += ["", "Each printed entry beside its central 95 % bands (1000 realisations each):"]
    lines += _grid(["row", "column", "printed", "median", "plain band", "reads", "set's band",
                    "held by", "verdict"], rows)
    notes = ("The median and the plain band are the plain reading's. The set's band spans the "
             "bands of every reading not ruled out; 'held by' counts those bands that hold the "
             "printed value. 'reads': the printed value against the plain band; "
             + sb.READS_RULE)
    if partial:
        notes += (" A spurious root needs three real roots; its bands are over the realisations "
                  "that have them (under the plain reading: " + ", ".join(
                      f"{share:.0%} for {row}" for row, share in partial.items()) + ").")
    lines += [""] + _wrap(notes, "") + _wrap("Verdicts: " + "; ".join(
        f"'{w}': {m}" for w, m in en.VERDICTS.items()) + ".", "")
    tolerance = en.fit_tolerance()
    lines += ["", "Each printed entry beside the shared fit's value (notebook 11's appendix):"]
    lines += _grid(["row", "column", "printed", "fit", "fitted or predicted", "agrees",
                    "fit - printed, in roundings"], fits)
    lines += [""] + _wrap(f"The printed rounding is half a unit of the last printed digit. A "
                          f"fitted value agrees when it lies within it. A "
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
    from .real import real_data
    import pandas as pd

    from .paper_tables import PAPER_DIR
    paper = pd.read_csv(PAPER_DIR / "table7.csv", comment="#", dtype=str)     # as printed
    errors = real_data.table_seven_errors()
    rows = []
    for (_, p), (_, e) in zip(paper.iterrows(), errors.iterrows()):
        known = ", ".join(p[f"known_{n}"] for n in ("alpha", "beta", "gamma"))
        computed = ", ".join(p[f"computed_{n}"] for n in ("alpha", "beta", "gamma"))
        rows.append([p["set"], known, computed + (" *" if p["computed_unique"] == "True" else ""),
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


def _readings_lines(members, tests_draws, rerun_draws) -> list:
    """Which readings stand behind the bands and the tests, and how many realisations each."""
    from .labels import PLAIN_READING
    words = reading_words(members)
    lines = ["Readings used:",
             *_wrap(f"The plain reading: {PLAIN_READING}. Its band for each printed entry: the "
                    f"central 95 % of {BAND_DRAWS} realisations; its tests: {tests_draws} "
                    "realisations of the crossed search"
                    + (f" ({rerun_draws} in its rerun)." if rerun_draws else
                       " (the plain reading is not in the 300-realisation rerun).")),
             *_wrap(words[1][:-1] + f"; their bands: {BAND_DRAWS} realisations each "
                    "(--long shows them).")]
    return lines


def paper_layout(name, entries=None, members=None, tests=None, verdict=()) -> list:
    """Table ``name`` (I-V) as ``reproduce --table NAME`` prints it: the table's own tests at
    the top (:func:`~sixpoint.study.simulated.side_by_side.own_tests_lines`) with ``verdict``
    (lines), then the table in the paper's layout, each printed row with the plain reading's
    median, band and what each entry reads beneath it
    (:func:`~sixpoint.study.simulated.side_by_side.paper_grid`), the
    rule for each word, the paper's errata where it prints them, and last the shared fit's
    differences as notebook 11's appendix.

    ``entries``: :func:`sixpoint.study.simulated.entries.printed_entries` (computed if omitted,
    with ``members``); ``tests``: :func:`own_tests` of the table
    (computed if omitted).

    Raises
    ------
    ValueError
        ``name`` is not one of Tables I-V.

    Examples
    --------
    >>> paper_layout("VI")
    Traceback (most recent call last):
    ...
    ValueError: `name` must be one of ['I', 'II', 'III', 'IV', 'V'], got 'VI'
    """
    members, entries = _table_entries(name, entries, members)
    from .simulated import entries as en
    from .simulated import side_by_side as sb
    tests = own_tests(name) if tests is None else tests
    records = sb.entry_records(name, entries)
    rerun = tests["draws_rerun"].dropna()
    lines = _wrap(f"Table {name}: {TITLES[name]}.", "")
    lines += _readings_lines(members, int(tests["draws"].iloc[0]),
                             int(rerun.iloc[0]) if len(rerun) else None)
    lines += ["", "The table's own tests: each statistic on the printed numbers and under the "
                  "plain reading:"]
    lines += ["  " + line for line in sb.own_tests_lines(tests)]
    lines += _wrap("printed: the statistic on the printed numbers; median and 95 % band: the "
                   f"same statistic over the plain reading's {int(tests['draws'].iloc[0])} "
                   "realisations; p: two-sided Monte Carlo, (r + 1) / (n + 1) per tail (a "
                   "pattern's log-likelihood: one tail); lowest p: the smallest p that many "
                   "realisations allow; plain: whether the plain reading passes or fails it.")
    for w, statistic in zip(tests["words"], tests["statistic"]):
        lines += _wrap(f"{w}: {statistic}.")
    failed, passed = tests[tests["fails"]], tests[~tests["fails"]]
    lines += _wrap("Each test is judged on the plain reading's last look (the rerun's p where "
                   "there is one) at 5 %; the verdict is reproduced if it passes every test, "
                   "reproduced in part if some, not reproduced if none. Here it "
                   + (f"fails {' and '.join(failed['words'])}" if len(failed) else "fails none")
                   + (f" and passes {' and '.join(passed['words'])}." if len(passed) else
                      " and passes none."), "")
    lines += list(verdict)
    columns = ("alpha", "beta", "gamma") if name == "II" else sb.COLUMNS
    label = "triplet" if name == "II" else ("noise" if name in ("III", "IV", "V") else "row")
    lines += [""] + _wrap(f"Table {name} as printed; beneath each row the plain reading's median "
                          f"and central 95 % band ({BAND_DRAWS} realisations), and what each "
                          "entry reads:", "")
    lines += sb.paper_grid(records, columns=columns, label=label)
    notes = ["'inside', 'OUTSIDE': the printed value against the plain reading's band. "
             + sb.READS_RULE]
    if name == "I":
        notes.append("* the paper prints an asterisk (one real solution). The paper's ground "
                     "truth: " + ", ".join(_truth()) + ".")
    elif name == "II":
        partial = records[records["plain_found"] < 1].groupby("row")["plain_found"].first()
        notes.append("Each triplet's roots in the printed order, the true one marked. A "
                     "spurious root needs three real roots: its band is over the realisations "
                     "that have them (" + ", ".join(f"{share:.0%} for {row}"
                                                   for row, share in partial.items()) + ").")
    else:
        notes.append("* the paper prints an asterisk (one real solution). d: each value minus "
                     "the ground truth " + ", ".join(_truth()) + ".")
    for _, r in records[records["erratum"].notna()].iterrows():
        notes.append(f"! Erratum: at {r['row']} the paper prints {r['column']} = "
                     f"{r['printed'][:-1]}; "
                     f"its own printed values give {r['erratum']:+.2g} (the sign is wrong; "
                     "paper_tables.printed_difference_check).")
    for note in notes:
        lines += _wrap(note, "")
    lines += ["", *_wrap(sb.FIT_NOTE.format(tolerance=en.fit_tolerance()), "")]
    lines += sb.fit_grid(records, columns=columns, label=label)
    return lines


def _truth():
    """The ground truth as Table I prints it (text)."""
    import pandas as pd

    from .paper_tables import PAPER_DIR
    row = pd.read_csv(PAPER_DIR / "table1.csv", comment="#", dtype=str).set_index("row").loc[
        "ground truth"]
    return [row[n] for n in ("alpha", "beta", "gamma")]


def table_six_paper_layout(draws=BAND_DRAWS, rng=0, verdict=()) -> list:
    """Table VI in the paper's layout: each printed row (triplet, camera distance and alpha,
    d1, beta, d2, gamma, d3; the mean, sigma and sigma/mean of the first 11 rows) with the plain
    reading's median, band and what each entry reads beneath it
    (:func:`table_six_records`).

    Examples
    --------
    >>> lines = table_six_paper_layout(draws=40)
    >>> lines[0].startswith("Table VI:"), any(line.startswith("sigma/mean") for line in lines)
    (True, True)
    """
    from .simulated import side_by_side as sb
    from .paper_tables import PAPER_DIR
    records = table_six_records_with_distance(draws, rng)
    printed = pd_read(PAPER_DIR / "table6.csv")
    truth = printed.loc["ground truth", ["alpha", "beta", "gamma"]].tolist()
    lines = [*_wrap(f"Table VI: {TITLES['VI']}.", ""), "Readings used:",
             *_wrap(f"The plain reading: {TABLE_SIX_READING}; the band of each printed entry: "
                    f"the central 95 % of {draws} realisations."),
             *_wrap("d is each value minus the mean of the first 11 rows, and the mean and "
                    "sigma are of those rows, as the printed ones are (the text does not say "
                    "the last two rows were left out)."), *verdict, "",
             *_wrap("Table VI as printed; beneath each row the plain reading's median and "
                    "central 95 % band, and what each entry reads:", "")]
    lines += sb.paper_grid(records, columns=("dist", *sb.COLUMNS), label="triplet")
    lines += _wrap("dist: the printed camera distance. * the paper prints an asterisk (one real "
                   f"solution). Ground truth, as printed: {', '.join(truth)}. "
                   "'inside', 'OUTSIDE': the printed value against the band. " + sb.READS_RULE,
                   "")
    return lines


def pd_read(path):
    import pandas as pd
    return pd.read_csv(path, comment="#", dtype=str).set_index("triplet")


def table_six_records_with_distance(draws=BAND_DRAWS, rng=0):
    """:func:`table_six_records` with each triplet's printed camera distance as a column
    ``dist`` (printed only)."""
    import pandas as pd

    from .paper_tables import PAPER_DIR
    records = table_six_records(draws, rng)
    printed = pd_read(PAPER_DIR / "table6.csv")
    extra = [{"table": "VI", "row": t, "root": "", "column": "dist",
              "printed": printed.loc[t, "camera_distance"], "value": float(
                  printed.loc[t, "camera_distance"]), "plain_median": None,
              "plain_low": None, "plain_high": None, "reads": ""}
             for t in dict.fromkeys(records["row"]) if t in printed.index
             and t not in ("mean", "sigma", "sigma/mean")]
    out = pd.concat([pd.DataFrame.from_records(extra), records], ignore_index=True)
    order = {row: i for i, row in enumerate(dict.fromkeys(records["row"]))}
    out["_order"] = out["row"].map(order)
    out = out.sort_values("_order", kind="stable").drop(columns="_order")
    return out.reset_index(drop=True)


def table_six_records(draws=BAND_DRAWS, rng=0):
    """A copy of :func:`_table_six_records` (computed once per ``draws`` and ``rng``).

    Examples
    --------
    >>> table_six_records(draws=40)["table"].unique().tolist()
    ['VI']
    """
    return _table_six_records(draws, rng).copy()


@functools.cache
def _table_six_records(draws, rng):
    """Every printed entry of Table VI (13 triplets' alpha, d1, beta, d2, gamma, d3; the mean,
    sigma and sigma/mean of the first 11 rows, as printed) beside its 95 % band under Table VI's
    plain reading (independent U(-1, 1) px on a simulated sequence built to the paper's
    numbers, the object filling a quarter of the image's area), with what it reads
    (:data:`~sixpoint.study.simulated.side_by_side.READS`); the columns of
    :func:`~sixpoint.study.simulated.side_by_side.entry_records` that apply.

    Examples
    --------
    >>> six = _table_six_records(40, 0)
    >>> from sixpoint.study.simulated.side_by_side import READS
    >>> len(six), set(six["reads"]) <= set(READS)
    (87, True)
    """
    import pandas as pd

    from .paper_tables import PAPER_DIR
    from .real import table_six
    from .simulated.entries import _half_unit, band
    from .simulated.protocol import Reading
    from .simulated.side_by_side import reads, reference_deviation
    closest = table_six.simulate(Reading(), "quarter of the area", draws=draws,
                                 rng=rng)["closest"]                       # (draws, 13, 3)
    printed = pd.read_csv(PAPER_DIR / "table6.csv", comment="#", dtype=str).set_index("triplet")
    first = closest[:, :11]
    mean = first.mean(axis=1)
    sigma = first.std(axis=1, ddof=1)
    values = {"d": closest - mean[:, None], "mean": mean, "sigma": sigma,
              "sigma/mean": sigma / mean}
    names = ("alpha", "beta", "gamma")
    truth = dict(zip(names, table_six.PAPER_TRUTH))
    records = []

    def add(row, column, text, sample, mark=False):
        median, low, high, _ = band(sample)
        value, half = float(text), _half_unit(text)
        reference = reference_deviation(column, row, value, truth, half)
        records.append({"table": "VI", "row": row, "root": "", "column": column,
                        "printed": text + ("*" if mark else ""), "value": value,
                        "plain_median": median, "plain_low": low, "plain_high": high,
                        "reads": reads(value, low, high, reference)})

    for i, t in enumerate(table_six.TRIPLETS):
        label = ",".join(map(str, t))
        row = printed.loc[label]
        for j, name in enumerate(names):
            add(label, name, row[name], closest[:, i, j], row[f"unique_{name}"] == "True")
            add(label, f"d{j + 1}", row[f"d{j + 1}"], values["d"][:, i, j])
    for summary in ("mean", "sigma", "sigma/mean"):
        for j, name in enumerate(names):
            add(summary, name, printed.loc[summary, name], values[summary][:, j])
    return pd.DataFrame.from_records(records)


def own_tests(name):
    """Table ``name``'s own tests (I-V, :data:`sixpoint.study.summary.TABLE_TESTS`) under the
    plain reading (:data:`sixpoint.study.summary.PLAIN_ROW`), from the crossed search's files
    (:func:`sixpoint.study.simulated.table_tests.table_tests`).

    Examples
    --------
    >>> tests = own_tests("I")
    >>> tests["test"].tolist(), bool((tests["p"] == tests["recomputed"].round(4)).all())
    (['p_spread_I', 'p_offset_I'], True)
    """
    from .simulated.table_tests import table_tests
    from .summary import PLAIN_ROW, TABLE_TESTS
    return table_tests(TABLE_TESTS[name], PLAIN_ROW)


def layout_records(name, entries=None, members=None):
    """What ``reproduce --table NAME`` writes as CSV: one record per printed entry of Tables
    I-V (:func:`~sixpoint.study.simulated.side_by_side.entry_records`) or VI, and Table VII's
    printed sets
    with the paper's own errors.

    Examples
    --------
    >>> layout_records("VII")[["set", "rel_error"]].shape
    (7, 2)
    """
    from .simulated import side_by_side as sb
    if name in _NUMBER:
        from .simulated import entries as en
        members = en.set_members() if members is None else tuple(members)
        entries = en.printed_entries(members=members) if entries is None else entries
        return sb.entry_records(name, entries)
    if name == "VI":
        return table_six_records_with_distance()
    if name == "VII":
        from .paper_tables import load_paper_table
        from .real import real_data
        errors = real_data.table_seven_errors()
        return load_paper_table(7).assign(rel_error=errors["rel_error"].round(6).to_numpy(),
                                          angle_deg=errors["angle_deg"].round(4).to_numpy())
    raise ValueError(f"`name` must be one of Tables I-VII, got {name!r}")


def write_layout(name, lines, records, out, tests=None) -> list:
    """Write what ``reproduce --table NAME`` printed: ``tableN.md`` (the printed lines),
    ``tableN.csv`` (``records``, one row per printed entry with what it reads) and, for Tables
    I-V, ``tableN_tests.csv`` (the table's own tests) under ``out``; returns the paths.

    Examples
    --------
    >>> import pathlib, tempfile, pandas as pd
    >>> out = pathlib.Path(tempfile.mkdtemp())
    >>> [p.name for p in write_layout("VII", ["Table VII: ..."], pd.DataFrame({"a": [1]}), out)]
    ['table7.md', 'table7.csv']
    """
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    number = {"VI": 6, "VII": 7, **_NUMBER}[name]
    paths = [out / f"table{number}.md", out / f"table{number}.csv"]
    paths[0].write_text(f"# Table {name} beside what the study regenerates\n\n"
                        "Written by `python -m sixpoint reproduce --table " + name + "`.\n\n"
                        "```text\n" + "\n".join(lines) + "\n```\n")
    records.to_csv(paths[1], index=False)
    if tests is not None:
        paths.append(out / f"table{number}_tests.csv")
        tests.to_csv(paths[2], index=False)
    return paths


def layout(name, entries=None, members=None, long=False, verdict=(), tests=None) -> list:
    """The lines ``reproduce --table NAME`` prints for one of the paper's tables (I-VII): the
    paper's layout (:func:`paper_layout`, :func:`table_six_paper_layout`,
    :func:`table_seven_layout`), or with ``long`` the long form, one line per printed entry
    (:func:`table_layout`, :func:`table_six_layout`); ``verdict`` (lines) goes under the
    tests, or at the end of the long form.  Empty for the other entries of :data:`TABLES`.

    Examples
    --------
    >>> layout("monte-carlo")
    []
    """
    verdict = list(verdict)
    if long:
        lines = {"VI": table_six_layout, "VII": table_seven_layout}.get(
            name, lambda: table_layout(name, entries, members) if name in _NUMBER else [])()
        return lines + verdict if lines else []
    if name in _NUMBER:
        return paper_layout(name, entries, members, tests=tests, verdict=verdict)
    if name == "VI":
        return table_six_paper_layout(verdict=verdict)
    if name == "VII":
        return table_seven_layout() + ([""] + verdict if verdict else [])
    return []
