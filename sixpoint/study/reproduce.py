"""Regenerate the tables and figures without Jupyter (``python -m sixpoint reproduce``).

Each entry of :data:`TABLES` calls the same package functions as the notebooks, with the same
parameters and seeds, and writes to the directory the caller names (default ``figures/`` in a
checkout, see :func:`sixpoint.study.report.default_output`).

Tables I-V come under one of two :data:`READINGS`: ``fit`` (the default), the study's answer --
every printed entry beside the value of the rig and the shared noise pattern fitted together to
Tables I, III and IV (:mod:`sixpoint.study.simulated.fit.forensic`, notebook 10; Tables II and V
and the asterisks are its predictions) -- written as ``tableN_fit``; and ``plain``, the text's
plain reading (independent U(-k, k) on every coordinate, one draw scaled by k, on the first
guess of the rig ``guess_60cm``), written as ``tableN_ours`` as notebooks 02 and 03 write it.
"""

from __future__ import annotations

import pathlib
import sys

__all__ = ["TABLES", "READINGS", "reproduce"]

#: The readings Tables I-V can be regenerated under, and what each is.
READINGS = {
    "fit": "the rig and one noise pattern shared by the nine views, scaled by k, fitted together "
           "to Tables I, III and IV (notebook 10); each printed entry beside the fit's value",
    "plain": "independent U(-k, k) on every coordinate, one draw scaled by k, on the first guess "
             "of the rig guess_60cm (notebooks 02, 03)",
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
