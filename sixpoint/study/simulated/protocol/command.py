"""``python -m sixpoint.study.simulated.protocol``: the crossed search and the second look at
the readings near the threshold, written under ``figures/``."""

from __future__ import annotations

import argparse
import pathlib
import sys

from ...report import FIGURES_DIR
from ..rig import load_rigs
from .confidence import CONFIDENCE_FILE, CONFIRM_DRAWS, confirm, distinct_readings, plain_look
from .search import SEARCH_DRAWS, SEARCH_FILE, SEARCH_SEED, format_search, search

__all__ = ["main"]


def main(argv=None) -> int:
    """``python -m sixpoint.study.simulated.protocol [--draws N] [--out DIR]``: the full crossed
    search on every labelled rig, written to ``DIR/noise_readings.csv``, and the readings whose
    ``p_all`` lies near the threshold judged again on 300 and 1000 realisations, with the plain
    reading on 1000 (``DIR/noise_confidence.csv``, :func:`.confidence.confirm`,
    :func:`.confidence.plain_look`); ``make reproduce`` runs it
    before the notebooks that read it, with a progress bar on standard error.

    Examples
    --------
    >>> main(["--draws", "0"])
    Traceback (most recent call last):
    ...
    SystemExit: --draws must be at least 10
    """

    parser = argparse.ArgumentParser(prog="python -m sixpoint.study.simulated.protocol",
                                     description="The crossed search of the noise protocol.")
    parser.add_argument("--draws", type=int, default=SEARCH_DRAWS)
    parser.add_argument("--out", type=pathlib.Path, default=FIGURES_DIR)
    parser.add_argument("--workers", type=int, default=-1)
    args = parser.parse_args(argv)
    if args.draws < 10:
        raise SystemExit("--draws must be at least 10")
    from tqdm.auto import tqdm
    table = search(load_rigs(), draws=args.draws, rng=SEARCH_SEED, workers=args.workers,
                   progress=lambda groups: tqdm(groups, desc="groups of 16 readings",
                                                file=sys.stderr,
                                                mininterval=0.1 if sys.stderr.isatty() else 10))
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / SEARCH_FILE).write_text(format_search(table))
    print(f"{len(table)} readings x rigs written to {args.out / SEARCH_FILE}")
    again = confirm(distinct_readings(table), load_rigs(), workers=args.workers,
                    draws=max(args.draws, CONFIRM_DRAWS), first_draws=args.draws,
                    progress=lambda groups: tqdm(groups, desc="near the threshold, again",
                                                 file=sys.stderr,
                                                 mininterval=0.1 if sys.stderr.isatty() else 10))
    again = plain_look(again, load_rigs(), draws=max(args.draws, CONFIRM_DRAWS),
                       workers=args.workers)
    (args.out / CONFIDENCE_FILE).write_text(format_search(again))
    print(f"{len(again)} readings near the threshold judged again, written to "
          f"{args.out / CONFIDENCE_FILE}")
    return 0
