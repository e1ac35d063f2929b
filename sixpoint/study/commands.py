"""The study's subcommand of ``python -m sixpoint``: ``reproduce``."""

from __future__ import annotations

import pathlib
import sys

__all__ = ["add_reproduce", "table_help"]

_PAPER = ("I", "II", "III", "IV", "V")


def _reproduce(args) -> int:
    from .reproduce import READINGS, TABLES, layout, reproduce
    names = list(TABLES) if args.table == "all" else [args.table]
    entries = None
    for name in names:
        if name in _PAPER and entries is None:
            from .simulated.entries import printed_entries
            try:
                entries = printed_entries()
            except FileNotFoundError as missing:
                print(_NO_SEARCH.format(missing=missing.filename), file=sys.stderr)
                entries = False
        lines = layout(name, entries) if entries is not False or name not in _PAPER else []
        if lines:
            print("\n".join(lines + _verdict(name)) + "\n")
    if any(name in _PAPER for name in names):
        import textwrap
        print("\n".join(textwrap.wrap(f"Files written under reading {args.reading}: "
                                       f"{READINGS[args.reading]}.", 104,
                                       subsequent_indent="  ")))
    written = reproduce(names, progress=not args.quiet, out=args.out, reading=args.reading)
    shown = {name for name in names if name in (*_PAPER, "VI", "VII")}
    for path in written:
        print(f"wrote {path}")
        if path.suffix == ".md" and not args.quiet and not shown:
            lines = path.read_text().splitlines()
            print("\n".join("  " + line for line in lines[:7])
                  + (f"\n  ... ({len(lines) - 7} more rows)" if len(lines) > 7 else ""))
    if not written:
        print("wrote nothing", file=sys.stderr)
    return 0


#: What ``reproduce`` says where the crossed search's files are not there (outside a checkout).
_NO_SEARCH = ("The table's layout beside its bands needs the readings not ruled out, from the "
              "crossed search's files ({missing} is not there). Run `python -m "
              "sixpoint.study.simulated.protocol` first (a few minutes on two cores; it writes "
              "figures/ here), or `make reproduce` in a checkout. The regenerated files are "
              "written all the same.")


def _verdict(name) -> list:
    """The table's verdict and its reason, from the report's summary of the files under
    ``figures/`` (notebook 00); a line saying so where those files are not there."""
    import textwrap

    from .summary import summary_table
    if name not in (*_PAPER, "VI", "VII"):
        return []
    try:
        row = summary_table().set_index("the paper").loc[f"Table {name}"]
    except FileNotFoundError:
        return ["Verdict: needs the files of `make reproduce` under figures/."]
    return textwrap.wrap(f"Verdict on Table {name}: {row['verdict']}. {row['why']}", 104,
                         subsequent_indent="  ")


def table_help() -> str:
    """What each entry of ``--table`` is, one line each (the paper's tables from their
    captions).

    Examples
    --------
    >>> table_help().splitlines()[1].startswith("  I ")
    True
    """
    import textwrap

    from .reproduce import TABLES, TITLES
    lines = ["tables (--table NAME):"]
    for name in TABLES:
        text = TITLES[name] if name in ("monte-carlo", "distance") else \
            f"Table {name}: {TITLES[name]}"
        lines += textwrap.wrap(text, 96,
                               initial_indent=f"  {name:<12}", subsequent_indent=" " * 14)
    lines += ["", "Tables I-VII are printed in the paper's layout, each printed entry beside "
                  "what the study",
              "regenerates; the files go under figures/ (or --out)."]
    return "\n".join(lines)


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
    import argparse
    import textwrap

    from .reproduce import READINGS, TABLES
    reproduce = commands.add_parser(
        "reproduce", help="print the paper's tables beside the regenerated ones, and write "
                          "them (default: figures/)",
        description="\n".join(textwrap.wrap(
            "Print each of the paper's tables in its own layout: every printed entry beside the "
            "plain reading's band, the band of the readings not ruled out, the shared fit's "
            "value and a verdict. Then write the regenerated tables and figures.", 96)),
        epilog=table_help(), formatter_class=argparse.RawDescriptionHelpFormatter)
    reproduce.add_argument("--table", choices=["all", *TABLES], default="all",
                           help="one table (see below), or all")
    reproduce.add_argument("--reading", choices=list(READINGS), default="fit",
                           help="the files written for Tables I-V: under the study's fit "
                                "(default: each printed entry beside the fitted rig and "
                                "pattern's value) or the plain reading (independent noise on "
                                "the rig set in advance)")
    reproduce.add_argument("--out", type=pathlib.Path, default=None,
                           help="directory for the tables and figures (default: figures/ of the "
                                "checkout, else ./figures)")
    reproduce.add_argument("--quiet", action="store_true", help="no progress output")
    reproduce.set_defaults(run=_reproduce)
