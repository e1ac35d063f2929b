"""The explorer's responsiveness: ``python -m sixpoint.study.explorer.benchmark [--browser]``.

In process: the seconds of one update as the widget makes it -- :func:`sixpoint.study.explorer.app.explore`
under a reading (300 Monte Carlo draws), the figure updated in place and its PNG blitted
(:meth:`~sixpoint.study.explorer.app.ExplorerFigure.png`) -- beside the same with the PNG from
``savefig`` and with the figure built afresh.  With ``--browser``: what a user waits for, the
seconds from a key press on the noise slider to the new figure painted in JupyterLab in
headless Chromium (:mod:`sixpoint.study.explorer.browser`), over ``--moves`` moves in each of
``--rounds`` rounds, for the explorer and two stand-ins for what it replaced
(:data:`VARIANTS`), alternated; the goal is a median of at most 0.2 s.  Prints the machine's
processor and core count beside the numbers.
"""

from __future__ import annotations

import argparse
import io
import os
import pathlib
import platform
import tempfile
import time

import numpy as np

from .app import ExplorerFigure, explore

__all__ = ["update_seconds", "browser_latency", "browser_comparison", "machine", "VARIANTS"]

NOTEBOOK = pathlib.Path(__file__).resolve().parents[2] / "notebooks" / "06_explorer.ipynb"


def update_seconds(repeat=10, fresh=False, encode="blit", **settings) -> np.ndarray:
    """Seconds of ``repeat`` updates (after one warm-up) of :func:`explore` with ``settings``,
    the figure updated in place (``fresh``: a new figure each time) and encoded as PNG,
    blitted as the widget does (``encode="blit"``) or by ``savefig`` (``"savefig"``).

    Examples
    --------
    >>> update_seconds(repeat=2).shape
    (2,)
    """
    if encode not in ("blit", "savefig"):
        raise ValueError(f"`encode` must be 'blit' or 'savefig', got {encode!r}")
    figure = ExplorerFigure()

    def update():
        result = explore(plot=False, **settings)
        target = ExplorerFigure() if fresh else figure
        target.update(result)
        if encode == "blit":
            target.png()
        else:
            target.figure.savefig(io.BytesIO(), format="png")

    update()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        update()
        times.append(time.perf_counter() - start)
    return np.array(times)


# The browser's variants, each a notebook of one cell showing an explorer with the noise slider
# first: the explorer itself, and two stand-ins for what it replaced (ipywidgets.interactive
# printing into an Output widget and displaying the PNG there), with the figure encoded
# by savefig (as before) or blitted (ExplorerFigure.png), under the explorer's default reading.
_STAND_IN = """\
import io
import ipywidgets as widgets
from IPython.display import Image, display
from sixpoint.study.explorer.app import ExplorerFigure, explore, summary
from sixpoint.study.simulated.protocol import Reading
from sixpoint.study.simulated.rig import load_rigs
figure = ExplorerFigure()
def show(noise):
    result = explore(noise, (1, 2, 3), rig=next(iter(load_rigs())),
                     reading=Reading(levels="scaled"), plot=False)
    print(summary(result))
    figure.update(result)
    {encode}
    display(Image(png))
box = widgets.interactive(show, noise=widgets.FloatSlider(value=1.5, min=0.5, max=5.5, step=1.0))
box.add_class("sixpoint-explorer")
box.children[-1].add_class("sixpoint-summary")
box
"""
VARIANTS = {
    "explorer: Image and HTML widgets, blitted figure":
        "from sixpoint.study.explorer.app import widget\nwidget()",
    "interactive, Output widget, blitted figure":
        _STAND_IN.format(encode="png = figure.png()"),
    "interactive, Output widget, savefig (the explorer before)":
        _STAND_IN.format(encode="buffer = io.BytesIO(); figure.figure.savefig(buffer, "
                                "format='png'); png = buffer.getvalue()"),
}


def browser_latency(moves=6, notebook=NOTEBOOK) -> np.ndarray:
    """The explorer's latency in JupyterLab in headless Chromium over ``moves`` key presses on
    its noise slider (right, left, right, ...): an array (moves, 2) of seconds, on the page's
    clock from the key going down to the first frame painted with the new figure decoded and
    the new text shown, and on this process's clock from sending the key to seeing that
    output (:meth:`sixpoint.study.explorer.browser.ExplorerPage.timed_move`).  Needs the ``test``
    extra and Debian's chromium and chromium-driver.

    Examples
    --------
    >>> browser_latency(moves=5)[:, 0]                              # doctest: +SKIP
    array([0.07, 0.06, ...])
    """
    from selenium.webdriver.common.keys import Keys

    from .browser import ExplorerPage, chromium, jupyterlab

    with tempfile.TemporaryDirectory() as folder:
        folder = pathlib.Path(folder)
        with jupyterlab(notebook, folder / "lab") as url, chromium(folder / "chromium") as driver:
            page = ExplorerPage(driver, url, poll=0.005)
            previous = page.run_all()
            page.settled(previous)
            times = []
            for move in range(moves):
                key, readout = ((Keys.ARROW_RIGHT, "2.50") if move % 2 == 0
                                else (Keys.ARROW_LEFT, "1.50"))
                previous, seconds, round_trip = page.timed_move(key, previous, readout=readout)
                times.append((seconds, round_trip))
                page.settled(previous, seconds=0.5)
    return np.array(times)


def browser_comparison(moves=6, rounds=2, variants=None) -> dict:
    """:func:`browser_latency` of each of ``variants`` (names of :data:`VARIANTS`, all by
    default), alternated over ``rounds`` rounds: ``{name: array (rounds * moves, 2)}``.

    Examples
    --------
    >>> browser_comparison(moves=5, rounds=1)                       # doctest: +SKIP
    {'explorer: Image and HTML widgets, blitted figure': array([[0.07, 0.12], ...
    """
    from .browser import one_cell_notebook

    names = list(VARIANTS) if variants is None else list(variants)
    results = {name: [] for name in names}
    with tempfile.TemporaryDirectory() as folder:
        paths = {name: one_cell_notebook(VARIANTS[name],
                                         pathlib.Path(folder) / f"variant_{number}.ipynb")
                 for number, name in enumerate(names)}
        for _ in range(rounds):
            for name in names:
                results[name].append(browser_latency(moves, paths[name]))
    return {name: np.concatenate(times) for name, times in results.items()}


def machine() -> str:
    """The processor and the number of cores, for the record.

    Examples
    --------
    >>> "cores" in machine()
    True
    """
    model = platform.processor() or platform.machine()
    cpuinfo = pathlib.Path("/proc/cpuinfo")
    if cpuinfo.exists():
        for line in cpuinfo.read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    return f"{model}, {os.cpu_count()} cores"


def main(argv=None) -> None:
    import matplotlib
    matplotlib.use("Agg")                   # a script: no window
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--browser", action="store_true", help="also time the browser")
    parser.add_argument("--moves", type=int, default=6)
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args(argv)
    from ..simulated.protocol import Reading
    print(f"machine: {machine()}")
    print("| update | min (s) | median (s) |\n|---|---|---|")
    shared = {"reading": Reading(views="shared")}
    for label, settings, fresh, encode in (
            ("in process: explore + figure in place + blitted PNG", shared, False, "blit"),
            ("in process: explore + figure in place + savefig PNG", shared, False, "savefig"),
            ("in process: explore + a new figure + savefig PNG", shared, True, "savefig"),
            ("in process: explore alone (plot=False)", None, None, None)):
        if settings is None:
            times = []
            for _ in range(args.repeat):
                start = time.perf_counter()
                explore(plot=False, **shared)
                times.append(time.perf_counter() - start)
            seconds = np.array(times)
        else:
            seconds = update_seconds(args.repeat, fresh, encode, **settings)
        print(f"| {label} | {seconds.min():.3f} | {np.median(seconds):.3f} |")
    if args.browser:
        print(f"\nbrowser, {args.moves} moves x {args.rounds} rounds, variants alternated:\n"
              "| variant | key down to the new figure painted: min / median / largest (s) | "
              "round trip through WebDriver: min / median (s) |\n|---|---|---|")
        for name, seconds in browser_comparison(args.moves, args.rounds).items():
            page, trip = seconds[:, 0], seconds[:, 1]
            print(f"| {name} | {page.min():.3f} / {np.median(page):.3f} / {page.max():.3f} | "
                  f"{trip.min():.3f} / {np.median(trip):.3f} |")
        print("goal: a median of at most 0.2 s from the key going down to the new figure")


if __name__ == "__main__":
    main()
