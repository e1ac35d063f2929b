"""Command line: ``python -m sixpoint solve FILE`` and ``python -m sixpoint reproduce``.

Input files for ``solve`` hold three views of six points:

* JSON: ``{"views": [[[x, y], ... six points], [...], [...]]}`` (pixels; ``[x, y, w]`` homogeneous
  also accepted);
* CSV: a header ``view,point,x,y`` and 18 rows, views 1-3 and points 1-6 in any order.

User errors (a missing file, bad JSON or CSV, wrong counts, degenerate points) print one line
naming the file and the key or line, and exit with code 2.
"""

from __future__ import annotations

import argparse
import csv
import json
import pathlib
import sys

import numpy as np

__all__ = ["InputError", "read_views", "main"]


class InputError(Exception):
    """A problem with the user's input file; the message names the file and where."""


def _read_json(path: pathlib.Path) -> np.ndarray:
    try:
        document = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: line {exc.lineno}: invalid JSON ({exc.msg})") from None
    if not isinstance(document, dict) or "views" not in document:
        raise InputError(f"{path}: key 'views': missing (expected {{\"views\": [view1, view2, view3]}})")
    views = document["views"]
    if not isinstance(views, list) or len(views) != 3:
        raise InputError(f"{path}: key 'views': expected a list of 3 views")
    for v, view in enumerate(views):
        if not isinstance(view, list) or len(view) != 6:
            raise InputError(f"{path}: key 'views[{v}]': expected a list of 6 points")
        for p, point in enumerate(view):
            if (not isinstance(point, list) or len(point) not in (2, 3)
                    or not all(isinstance(c, (int, float)) and not isinstance(c, bool)
                               for c in point)):
                raise InputError(f"{path}: key 'views[{v}][{p}]': expected [x, y] or [x, y, w] numbers")
    widths = {len(point) for view in views for point in view}
    if len(widths) > 1:
        raise InputError(f"{path}: key 'views': mixes [x, y] and [x, y, w] points")
    return np.array(views, dtype=float)


def _read_csv(path: pathlib.Path) -> np.ndarray:
    rows = list(csv.reader(path.read_text().splitlines()))
    if not rows or [h.strip().lower() for h in rows[0]] != ["view", "point", "x", "y"]:
        raise InputError(f"{path}: line 1: expected the header view,point,x,y")
    views = np.full((3, 6, 2), np.nan)
    for number, row in enumerate(rows[1:], start=2):
        if not row or all(not cell.strip() for cell in row):
            continue
        if len(row) != 4:
            raise InputError(f"{path}: line {number}: expected 4 fields, got {len(row)}")
        try:
            view, point = int(row[0]), int(row[1])
            x, y = float(row[2]), float(row[3])
        except ValueError:
            raise InputError(f"{path}: line {number}: view and point must be integers, x and y "
                             "numbers") from None
        if not (1 <= view <= 3 and 1 <= point <= 6):
            raise InputError(f"{path}: line {number}: view must be 1-3 and point 1-6")
        if not np.isnan(views[view - 1, point - 1, 0]):
            raise InputError(f"{path}: line {number}: view {view} point {point} given twice")
        views[view - 1, point - 1] = x, y
    missing = np.argwhere(np.isnan(views[..., 0]))
    if len(missing):
        v, p = missing[0] + 1
        raise InputError(f"{path}: view {v} point {p} is missing ({len(missing)} of 18 missing)")
    return views


def read_views(path) -> np.ndarray:
    """Read three views of six points (3, 6, 2|3) from a JSON or CSV file (see module doc).

    Examples
    --------
    >>> import pathlib
    >>> views = read_views(pathlib.Path(__file__).parents[1] / "data/examples/paper_points_views123.csv")
    >>> views.shape
    (3, 6, 2)
    """
    path = pathlib.Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix == ".json":
        return _read_json(path)
    if suffix == ".csv":
        return _read_csv(path)
    raise InputError(f"{path}: unknown format {suffix!r} (use .json or .csv)")


def _solve(args) -> int:
    from . import DegenerateConfigurationError, solve_three_views
    views = read_views(args.file)
    try:
        solutions = solve_three_views(views, method=args.method)
    except DegenerateConfigurationError as exc:
        raise InputError(f"{args.file}: degenerate configuration: {exc}") from None
    if args.json:
        print(json.dumps({
            "file": str(args.file), "method": args.method, "count": len(solutions),
            "unique": len(solutions) == 1,
            "solutions": [{"alpha": s.invariants[0], "beta": s.invariants[1],
                           "gamma": s.invariants[2],
                           **({"cameras": s.cameras.tolist()} if args.cameras else {})}
                          for s in solutions]}, indent=2))
        return 0
    print(f"{args.file}: {len(solutions)} real solution{'s' if len(solutions) != 1 else ''}"
          + (" (unique)" if len(solutions) == 1 else "") + f", method {args.method}")
    for k, s in enumerate(solutions, start=1):
        alpha, beta, gamma = s.invariants
        print(f"  solution {k}: alpha = {alpha:.9g}  beta = {beta:.9g}  gamma = {gamma:.9g}")
        if args.cameras:
            for j, camera in enumerate(s.cameras, start=1):
                print(f"    camera {j}:")
                for row in camera:
                    print("      " + "  ".join(f"{x: .9e}" for x in row))
    return 0


def _reproduce(args) -> int:
    from .reproduce import TABLES, reproduce
    names = list(TABLES) if args.table == "all" else [args.table]
    reproduce(names, progress=not args.quiet)
    return 0


def build_parser() -> argparse.ArgumentParser:
    from .reproduce import TABLES
    parser = argparse.ArgumentParser(
        prog="python -m sixpoint",
        description="Invariants of six points from three uncalibrated views (Quan 1995).")
    commands = parser.add_subparsers(dest="command", required=True)
    solve = commands.add_parser("solve", help="solve a six-point three-view problem from a file")
    solve.add_argument("file", type=pathlib.Path, help="JSON or CSV file (see README)")
    solve.add_argument("--cameras", action="store_true", help="also print the camera matrices")
    solve.add_argument("--json", action="store_true", help="machine-readable output")
    solve.add_argument("--method", choices=("p5", "cubic"), default="p5",
                       help="solver route (default p5)")
    solve.set_defaults(run=_solve)
    reproduce = commands.add_parser("reproduce", help="regenerate tables and figures in figures/")
    reproduce.add_argument("--table", choices=["all", *TABLES], default="all")
    reproduce.add_argument("--quiet", action="store_true", help="no progress output")
    reproduce.set_defaults(run=_reproduce)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
