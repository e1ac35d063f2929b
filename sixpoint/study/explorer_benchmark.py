"""The explorer's responsiveness: ``python -m sixpoint.study.explorer_benchmark [--browser]``.

In process: the seconds of one update as the widget makes it -- :func:`sixpoint.study.explorer.explore`
under a reading (300 Monte Carlo draws), the figure updated in place and encoded as PNG -- and,
for comparison, the figure built afresh.  With ``--browser``: what a user waits for, the
seconds from a key press on the noise slider to the new figure shown in full in JupyterLab in
headless Chromium (:mod:`sixpoint.study.browser`), over ``--moves`` moves; the goal is a median
of at most 0.2 s.  Prints the machine's processor and core count beside the numbers.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import platform
import tempfile
import time

import numpy as np

from .explorer import ExplorerFigure, explore

__all__ = ["update_seconds", "browser_latency", "machine"]

NOTEBOOK = pathlib.Path(__file__).resolve().parents[2] / "notebooks" / "06_explorer.ipynb"


def update_seconds(repeat=10, fresh=False, **settings) -> np.ndarray:
    """Seconds of ``repeat`` updates (after one warm-up) of :func:`explore` with ``settings``,
    the figure updated in place and encoded as PNG as the widget does (``fresh``: a new
    figure each time).

    Examples
    --------
    >>> update_seconds(repeat=2).shape
    (2,)
    """
    figure = ExplorerFigure()

    def update():
        result = explore(plot=False, **settings)
        target = ExplorerFigure() if fresh else figure
        target.update(result)
        target.png()

    update()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        update()
        times.append(time.perf_counter() - start)
    return np.array(times)


def browser_latency(moves=6, notebook=NOTEBOOK) -> np.ndarray:
    """Seconds from each key press on the explorer's noise slider (right, left, right, ...) to
    the new output shown in full (text and one decoded figure) in JupyterLab in headless
    Chromium; needs the ``test`` extra and Debian's chromium and chromium-driver.

    Examples
    --------
    >>> browser_latency(moves=5)                                   # doctest: +SKIP
    array([0.17, 0.15, ...])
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
                start = time.perf_counter()
                page.press(key)
                previous = page.wait_for_update(previous, readout=readout)
                times.append(time.perf_counter() - start)
                page.settled(previous, seconds=0.5)
    return np.array(times)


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
    args = parser.parse_args(argv)
    from .protocol_search import Reading
    print(f"machine: {machine()}")
    print("| update | min (s) | median (s) |\n|---|---|---|")
    shared = {"reading": Reading(views="shared")}
    for label, settings, fresh in (("in process: explore + figure in place + PNG", shared, False),
                                   ("in process: explore + a new figure + PNG", shared, True),
                                   ("in process: explore alone (plot=False)", None, None)):
        if settings is None:
            times = []
            for _ in range(args.repeat):
                start = time.perf_counter()
                explore(plot=False, **shared)
                times.append(time.perf_counter() - start)
            seconds = np.array(times)
        else:
            seconds = update_seconds(args.repeat, fresh, **settings)
        print(f"| {label} | {seconds.min():.3f} | {np.median(seconds):.3f} |")
    if args.browser:
        seconds = browser_latency(args.moves)
        print(f"| browser: key press to new figure, {args.moves} moves | {seconds.min():.3f} | "
              f"{np.median(seconds):.3f} (largest {seconds.max():.3f}; goal: median <= 0.2) |")


if __name__ == "__main__":
    main()
