"""Regenerate the tables and figures without Jupyter (``python -m sixpoint reproduce``).

Each entry of :data:`TABLES` calls the same package functions as the notebooks, with the same
parameters and seeds, and writes to ``figures/``.
"""

from __future__ import annotations

import sys

__all__ = ["TABLES", "progress_bar", "reproduce"]


def progress_bar(iterable, label: str, enabled: bool = True):
    """Yield from ``iterable``, drawing a text progress bar on stderr.

    Examples
    --------
    >>> list(progress_bar(range(3), "counting", enabled=False))
    [0, 1, 2]
    """
    items = list(iterable)
    for k, item in enumerate(items, start=1):
        if enabled:
            filled = int(30 * k / len(items))
            sys.stderr.write(f"\r{label:<28} [{'#' * filled}{'.' * (30 - filled)}] {k}/{len(items)}")
            sys.stderr.flush()
        yield item
    if enabled:
        sys.stderr.write("\n")


def _table_one(bar):
    from .experiments import table_one
    from .report import save_table
    save_table(table_one(), "table1_ours")


def _table_two(bar):
    from .experiments import table_two
    from .report import save_table
    save_table(table_two(), "table2_ours")


def _noise_table(triplet, number):
    def run(bar):
        from .experiments import noise_table
        from .report import save_table
        save_table(noise_table(triplet), f"table{number}_ours")
    return run


def _monte_carlo(bar):
    from .experiments import monte_carlo_table
    from .report import save_table
    triplets = {"1,2,3": (1, 2, 3), "4,5,6": (4, 5, 6), "7,8,9": (7, 8, 9)}
    for k, (label, t) in enumerate(bar(list(triplets.items()), "Monte Carlo, Tables III-V")):
        save_table(monte_carlo_table(t, draws=1000, rng=k), f"monte_carlo_{label.replace(',', '')}",
                   digits=5)


def _distance(bar):
    from .experiments import distance_study
    from .plots import plot_distance
    from .report import save_figure, save_table
    study = distance_study(noise=1.5, draws=100, rng=7, progress=lambda it: bar(it, "84 triplets"))
    save_table(study, "distance_study", digits=5)
    save_figure(plot_distance(study), "distance")


def _table_six(bar):
    from .report import save_table
    from .sequence_study import table_six
    save_table(table_six(noise=1.0), "table6_ours", digits=4)


def _table_seven(bar):
    from . import real_data, vgg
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
                   f"table7_{name}_{''.join(map(str, views))}", digits=6)


#: Table name -> function writing it (and its figure) under figures/.
TABLES = {
    "I": _table_one, "II": _table_two,
    "III": _noise_table((1, 2, 3), 3), "IV": _noise_table((4, 5, 6), 4),
    "V": _noise_table((7, 8, 9), 5), "monte-carlo": _monte_carlo, "distance": _distance,
    "VI": _table_six, "VII": _table_seven,
}


def reproduce(names, progress: bool = True) -> None:
    """Regenerate the named tables (keys of :data:`TABLES`), with progress bars on stderr.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import sixpoint.report as report
    >>> saved, report.FIGURES_DIR = report.FIGURES_DIR, pathlib.Path(tempfile.mkdtemp())
    >>> reproduce(["III"], progress=False)
    >>> sorted(p.name for p in report.FIGURES_DIR.iterdir())
    ['table3_ours.csv', 'table3_ours.md']
    >>> report.FIGURES_DIR = saved
    """
    enabled = progress
    bar = lambda iterable, label: progress_bar(iterable, label, enabled)
    for name in names:
        if enabled:
            sys.stderr.write(f"Table {name}\n")
        TABLES[name](bar)
