"""Command line: ``python -m sixpoint solve FILE`` (the study adds ``reproduce``).

Input files for ``solve`` hold three views of six points:

* JSON: ``{"views": [[[x, y], ... six points], [...], [...]]}`` (pixels; ``[x, y, w]`` homogeneous
  also accepted);
* CSV: a header ``view,point,x,y`` and 18 rows, views 1-3 and points 1-6 in any order; as a
  spreadsheet exports it: a UTF-8 byte-order mark, trailing empty columns and ``#`` comment
  lines are accepted.

``-`` reads standard input.  Files are UTF-8 text of at most :data:`MAX_INPUT_BYTES` bytes, and
every number must be finite.  Every user error (a missing, unreadable or oversized file, bad
JSON or CSV, a number that is not finite, a duplicated key, wrong counts, degenerate points)
prints one line naming the file and the key or line, and exits with code 2.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import pathlib
import stat
import sys

import numpy as np

from .routes import DEFAULT_METHOD, ROUTES

__all__ = ["MAX_INPUT_BYTES", "FORMATS", "InputError", "read_views", "build_parser", "main"]


#: The largest input file read, in bytes (a valid file is a few hundred bytes); checked before
#: reading a regular file, and by a bounded read of standard input.
MAX_INPUT_BYTES = 1 << 20


class InputError(Exception):
    """A problem with the user's input file; the message names the file and where."""


def _read_bytes(path) -> bytes:
    """The file's bytes (``-``: standard input), refusing what is not a readable regular file
    or is larger than :data:`MAX_INPUT_BYTES`."""
    if str(path) == "-":
        data = sys.stdin.buffer.read(MAX_INPUT_BYTES + 1)
    else:
        try:
            status = path.stat()
        except FileNotFoundError:
            raise InputError(f"{path}: no such file") from None
        except OSError as exc:
            raise InputError(f"{path}: cannot be read ({exc.strerror or exc})") from None
        if stat.S_ISDIR(status.st_mode):
            raise InputError(f"{path}: is a directory, not a file")
        if not stat.S_ISREG(status.st_mode):
            raise InputError(f"{path}: is not a regular file (a FIFO, socket or device); "
                             "use - to read standard input")
        if status.st_size > MAX_INPUT_BYTES:
            raise InputError(f"{path}: {status.st_size} bytes, larger than the limit of "
                             f"{MAX_INPUT_BYTES} bytes")
        try:
            with open(path, "rb") as handle:
                data = handle.read(MAX_INPUT_BYTES + 1)
        except PermissionError:
            raise InputError(f"{path}: cannot be read (permission denied)") from None
        except OSError as exc:
            raise InputError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if len(data) > MAX_INPUT_BYTES:
        raise InputError(f"{path}: larger than the limit of {MAX_INPUT_BYTES} bytes")
    return data


def _decode(path, data: bytes) -> str:
    """UTF-8 text without a byte-order mark; binary, UTF-16 and other encodings refused."""
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise InputError(f"{path}: is UTF-16 text; save it as UTF-8")
    if b"\x00" in data:
        raise InputError(f"{path}: is a binary file, not JSON or CSV text")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"{path}: is not UTF-8 text (byte 0x{data[exc.start]:02x} at offset "
                         f"{exc.start}); save it as UTF-8") from None
    return text[1:] if text.startswith("\ufeff") else text


def _number(path, where: str, text: str) -> float:
    """A finite float from ``text``, else an error naming ``where``."""
    try:
        value = float(text)
    except (ValueError, OverflowError):
        raise InputError(f"{path}: {where}: {_shorten(text)!r} is not a number") from None
    if not math.isfinite(value):
        raise InputError(f"{path}: {where}: {_shorten(text)!r} is not a finite number "
                         "(NaN, infinity, or beyond the float range)")
    return value


def _shorten(text: str, limit: int = 24) -> str:
    return text if len(text) <= limit else text[:limit] + f"... ({len(text)} characters)"


def _read_json(path, text: str) -> np.ndarray:
    def constant(name):
        raise InputError(f"{path}: {name} is not a finite number")

    def unique_keys(pairs):
        keys = [key for key, _ in pairs]
        for key in keys:
            if keys.count(key) > 1:
                raise InputError(f"{path}: key {key!r}: given twice")
        return dict(pairs)

    def number(text):
        return _number(path, "a number", text)

    try:
        document = json.loads(text, parse_constant=constant, parse_float=number,
                              parse_int=number, object_pairs_hook=unique_keys)
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: line {exc.lineno}: invalid JSON ({exc.msg})") from None
    except RecursionError:
        raise InputError(f"{path}: JSON nested too deeply") from None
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
                    or not all(isinstance(c, float) for c in point)):
                raise InputError(f"{path}: key 'views[{v}][{p}]': expected [x, y] or [x, y, w] numbers")
    widths = {len(point) for view in views for point in view}
    if len(widths) > 1:
        raise InputError(f"{path}: key 'views': mixes [x, y] and [x, y, w] points")
    return np.array(views, dtype=float)


def _read_csv(path, text: str) -> np.ndarray:
    lines = [(number, line) for number, line in enumerate(text.splitlines(), start=1)
             if line.strip() and not line.lstrip().startswith("#")]
    rows = [(number, _trim(row)) for (number, _), row in
            zip(lines, csv.reader([line for _, line in lines]))]
    if not rows or [h.strip().lower() for h in rows[0][1]] != ["view", "point", "x", "y"]:
        line = rows[0][0] if rows else 1
        raise InputError(f"{path}: line {line}: expected the header view,point,x,y")
    views = np.zeros((3, 6, 2))
    given = np.zeros((3, 6), dtype=bool)
    for number, row in rows[1:]:
        if len(row) != 4:
            raise InputError(f"{path}: line {number}: expected 4 fields, got {len(row)}")
        try:
            view, point = int(row[0]), int(row[1])
        except ValueError:
            raise InputError(f"{path}: line {number}: view and point must be integers, x and y "
                             "numbers") from None
        x = _number(path, f"line {number}: x", row[2].strip())
        y = _number(path, f"line {number}: y", row[3].strip())
        if not (1 <= view <= 3 and 1 <= point <= 6):
            raise InputError(f"{path}: line {number}: view must be 1-3 and point 1-6")
        if given[view - 1, point - 1]:
            raise InputError(f"{path}: line {number}: view {view} point {point} given twice")
        views[view - 1, point - 1] = x, y
        given[view - 1, point - 1] = True
    missing = np.argwhere(~given)
    if len(missing):
        v, p = missing[0] + 1
        raise InputError(f"{path}: view {v} point {p} is missing ({len(missing)} of 18 missing)")
    return views


def _trim(row: list) -> list:
    """A CSV row without trailing empty cells (spreadsheet exports pad rows)."""
    while row and not row[-1].strip():
        row = row[:-1]
    return row


def read_views(path) -> np.ndarray:
    """Read three views of six points (3, 6, 2|3) from a JSON or CSV file (see module doc).

    ``path`` ``-`` reads standard input (JSON when it starts with ``{``, else CSV).  Every
    problem with the file raises :class:`InputError` naming the file and where: a missing,
    unreadable or non-regular file, one larger than :data:`MAX_INPUT_BYTES`, text that is not
    UTF-8 (a UTF-8 byte-order mark is accepted), invalid JSON or CSV, a duplicated key, a
    number that is not finite, wrong counts.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "views.csv"
    >>> rows = [f"{v},{p},{100 * p + v},{50 * p * p - v}" for v in (1, 2, 3) for p in range(1, 7)]
    >>> _ = path.write_text("\\n".join(["view,point,x,y"] + rows))
    >>> read_views(path).shape
    (3, 6, 2)
    """
    path = pathlib.Path(path) if str(path) != "-" else "-"
    suffix = "" if path == "-" else path.suffix.lower()
    if path != "-" and suffix not in (".json", ".csv"):
        raise InputError(f"{path}: unknown format {suffix!r} (use .json or .csv)")
    text = _decode(path, _read_bytes(path))
    if path == "-":
        suffix = ".json" if text.lstrip().startswith("{") else ".csv"
    try:
        return _read_json(path, text) if suffix == ".json" else _read_csv(path, text)
    except InputError:
        raise
    except Exception as exc:  # a reader's unforeseen failure is still the file's problem
        raise InputError(f"{path}: could not be read ({type(exc).__name__}: {exc})") from None


def _solve(args) -> int:
    from . import DegenerateConfigurationError, solve_three_views
    views = read_views(args.file)
    try:
        solutions = solve_three_views(views, method=args.method)
    except DegenerateConfigurationError as exc:
        raise InputError(f"{args.file}: degenerate configuration: {exc}") from None
    except ValueError as exc:            # e.g. an all-zero homogeneous point
        raise InputError(f"{args.file}: {exc}") from None
    if args.json:
        def number(value):                  # JSON has no infinity: null for a point at infinity
            return float(value) if np.isfinite(value) else None
        print(json.dumps({
            "file": str(args.file), "method": args.method, "count": len(solutions),
            "unique": len(solutions) == 1,
            "solutions": [{"alpha": number(s.invariants[0]), "beta": number(s.invariants[1]),
                           "gamma": number(s.invariants[2]), "point": s.point.tolist(),
                           "residual_px": s.residual,
                           **({"cameras": s.cameras.tolist()} if args.cameras else {})}
                          for s in solutions]}, indent=2, allow_nan=False))
        return 0
    print(f"{args.file}: {len(solutions)} real solution{'s' if len(solutions) != 1 else ''}"
          + (" (unique)" if len(solutions) == 1 else "") + f", method {args.method}")
    for k, s in enumerate(solutions, start=1):
        alpha, beta, gamma = s.invariants
        print(f"  solution {k}: alpha = {alpha:.9g}  beta = {beta:.9g}  gamma = {gamma:.9g}")
        if args.points:
            print("    point (X, Y, Z, T) = (" + ", ".join(f"{x:.9g}" for x in s.point)
                  + f"), reprojection residual {s.residual:.1e} px")
        if args.cameras:
            for j, camera in enumerate(s.cameras, start=1):
                print(f"    camera {j}:")
                for row in camera:
                    print("      " + "  ".join(f"{x: .9e}" for x in row))
    return 0


def build_parser(extensions=()) -> argparse.ArgumentParser:
    """The ``python -m sixpoint`` parser: ``solve``, and each of ``extensions`` -- callables
    that add a subcommand to the subparsers (the study adds ``reproduce``).

    Examples
    --------
    >>> build_parser().parse_args(["solve", "f.json", "--method", "cubic"]).method
    'cubic'
    """
    parser = argparse.ArgumentParser(
        prog="python -m sixpoint",
        description="Invariants of six points from three uncalibrated views (Quan 1995).")
    commands = parser.add_subparsers(dest="command", required=True)
    solve = commands.add_parser(
        "solve", help="solve a six-point three-view problem from a file",
        formatter_class=argparse.RawDescriptionHelpFormatter, description=FORMATS)
    solve.add_argument("file", help="JSON or CSV file, or - for standard input")
    solve.add_argument("--cameras", action="store_true", help="also print the camera matrices")
    solve.add_argument("--points", action="store_true",
                       help="also print each solution's point (X, Y, Z, T) and residual")
    solve.add_argument("--json", action="store_true", help="machine-readable output")
    solve.add_argument("--method", choices=sorted(ROUTES), default=DEFAULT_METHOD,
                       help=f"solver route (default {DEFAULT_METHOD})")
    solve.set_defaults(run=_solve)
    for extend in extensions:
        extend(commands)
    return parser


#: The input formats, as ``solve --help`` states them.
FORMATS = """input formats:
  JSON  {"views": [view1, view2, view3]}, each view six [x, y] pixels (or [x, y, w]);
        numbers finite, keys not repeated.
  CSV   header view,point,x,y, then 18 rows (views 1-3, points 1-6, any order);
        a UTF-8 byte-order mark, trailing empty columns and # comment lines are fine.
files are UTF-8 text of at most 1 MiB; a bad file prints one line and exits with code 2."""


def main(argv=None, extensions=()) -> int:
    """Run the command line; returns the exit code (2 for a bad input file)."""
    args = build_parser(extensions).parse_args(argv)
    try:
        return args.run(args)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
