"""The explorer's responsiveness: ``python -m sixpoint.study.explorer_benchmark``.

Times one update of :func:`sixpoint.study.explorer.explore` at the widget's default settings
(noise 1.5 px, triplet 1,2,3, the paper's draw, rig ``guess_60cm``, with its figure), best and median
of ``--repeat`` runs, against the goal of 0.3 s; and the same under a Monte Carlo protocol.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from .explorer import explore

__all__ = ["update_seconds"]


def update_seconds(repeat=10, **settings) -> np.ndarray:
    """Seconds of ``repeat`` updates of :func:`explore` with ``settings`` (after one warm-up),
    each with its figure drawn, as a notebook shows it.

    Examples
    --------
    >>> update_seconds(repeat=2, plot=False).shape
    (2,)
    """
    def update():
        result = explore(**settings)
        if result.figure is not None:
            result.figure.canvas.draw()

    update()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        update()
        times.append(time.perf_counter() - start)
    return np.array(times)


def main(argv=None) -> None:
    import matplotlib
    matplotlib.use("Agg")                   # a script: no window
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    args = parser.parse_args(argv)
    print("| update | min (s) | median (s) | goal | met |\n|---|---|---|---|---|")
    for label, settings in (("default (paper draw, figure)", {}),
                            ("Monte Carlo, 300 draws, figure", {"protocol": "monte-carlo"}),
                            ("shared_scaled reading, 300 draws, figure",
                             {"protocol": "shared_scaled"})):
        seconds = update_seconds(args.repeat, **settings)
        print(f"| {label} | {seconds.min():.3f} | {np.median(seconds):.3f} | <= 0.3 "
              f"| {'yes' if seconds.min() <= 0.3 else 'no'} |")


if __name__ == "__main__":
    main()
