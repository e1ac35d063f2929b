"""The study's subcommand of ``python -m sixpoint``: ``reproduce``."""

from __future__ import annotations

import pathlib
import sys

__all__ = ["add_reproduce"]


def _reproduce(args) -> int:
    from .reproduce import READINGS, TABLES, reproduce
    names = list(TABLES) if args.table == "all" else [args.table]
    if any(name in ("I", "II", "III", "IV", "V") for name in names):
        print(f"reading {args.reading}: {READINGS[args.reading]}")
    written = reproduce(names, progress=not args.quiet, out=args.out, reading=args.reading)
    for path in written:
        print(f"wrote {path}")
        if path.suffix == ".md" and not args.quiet:
            lines = path.read_text().splitlines()
            print("\n".join("  " + line for line in lines[:7])
                  + (f"\n  ... ({len(lines) - 7} more rows)" if len(lines) > 7 else ""))
    if not written:
        print("wrote nothing", file=sys.stderr)
    return 0


def add_reproduce(commands) -> None:
    """Add ``reproduce [--table NAME] [--reading fit|plain] [--out DIR] [--quiet]`` to the
    subparsers ``commands``.

    Examples
    --------
    >>> from sixpoint.cli import build_parser
    >>> args = build_parser([add_reproduce]).parse_args(["reproduce", "--table", "I", "--out", "x"])
    >>> args.table, str(args.out)
    ('I', 'x')
    """
    from .reproduce import READINGS, TABLES
    reproduce = commands.add_parser(
        "reproduce", help="regenerate the paper's tables and figures (default: figures/)")
    reproduce.add_argument("--table", choices=["all", *TABLES], default="all")
    reproduce.add_argument("--reading", choices=list(READINGS), default="fit",
                           help="Tables I-V under the study's fit (default: each printed entry "
                                "beside the fitted rig and pattern's value) or the plain reading "
                                "(independent noise on the first guess of the rig)")
    reproduce.add_argument("--out", type=pathlib.Path, default=None,
                           help="directory for the tables and figures (default: figures/ of the "
                                "checkout, else ./figures)")
    reproduce.add_argument("--quiet", action="store_true", help="no progress output")
    reproduce.set_defaults(run=_reproduce)
