"""The study's subcommand of ``python -m sixpoint``: ``reproduce``."""

from __future__ import annotations

import pathlib
import sys

__all__ = ["add_reproduce", "table_help"]

_PAPER = ("I", "II", "III", "IV", "V")


def _reproduce(args) -> int:
    import textwrap

    from .reproduce import (READINGS, TABLES, default_tables, layout, layout_records,
                            reproduce, write_layout)
    names = list(TABLES) if args.table == "all" else [args.table]
    out = default_tables() if args.out is None else args.out
    entries, written = None, []
    for name in names:
        if name in _PAPER and entries is None:
            from .simulated.entries import printed_entries
            try:
                entries = printed_entries()
            except FileNotFoundError as missing:
                print(_NO_SEARCH.format(missing=missing.filename), file=sys.stderr)
                entries = False
        if name not in _SHOWN or (name in _PAPER and entries is False):
            continue
        tests = None
        if name in _PAPER:
            from .reproduce import own_tests
            tests = own_tests(name)
        lines = layout(name, entries if name in _PAPER else None, long=args.long,
                       verdict=_verdict(name), tests=tests)
        print("\n".join(lines) + "\n")
        records = layout_records(name, entries if name in _PAPER else None)
        row = _summary_row(name)
        records["table_verdict"] = "" if row is None else row["verdict"]
        written += write_layout(name, lines, records, out, tests)
    shown = set(written)
    written += [p for p in reproduce(names, progress=not args.quiet, out=out,
                                     reading=args.reading) if p not in shown]
    if not written:
        print("wrote nothing", file=sys.stderr)
        return 0
    print(f"Files written to {out}" + (" (git ignores build/)" if out == default_tables()
                                       else "") + ":")
    for path in written:
        what = ""
        if path in shown:
            what = ("the table's own tests" if path.stem.endswith("_tests") else
                    "as printed above" if path.suffix == ".md" else
                    "one row per printed entry" + (", with what it reads" if name_of(path)
                                                   != "VII" else ", with the paper's errors"))
        elif path.stem.endswith("_fit"):
            what = "the shared fit's values, notebook 11's appendix"
        elif path.stem.endswith("_ours"):
            what = "regenerated under the plain reading, as the notebooks write it"
        else:
            what = "regenerated, as the notebooks write it"
        print(f"  {path}" + (f"  ({what})" if what else ""))
        if path.suffix == ".md" and path not in shown and not args.quiet and not \
                any(n in _SHOWN for n in names):
            lines = path.read_text().splitlines()
            print("\n".join("    " + line for line in lines[:7])
                  + (f"\n    ... ({len(lines) - 7} more rows)" if len(lines) > 7 else ""))
    if any(name in _PAPER for name in names):
        print("\n".join(textwrap.wrap(f"The regenerated Tables I-V are under reading "
                                       f"{args.reading}: {READINGS[args.reading]}.", 104,
                                       subsequent_indent="  ")))
    return 0


_SHOWN = (*_PAPER, "VI", "VII")


def name_of(path) -> str:
    """The table a file written for ``--table`` holds (``table7.csv`` -> ``VII``)."""
    number = int(path.stem.removeprefix("table").split("_")[0])
    return ("I", "II", "III", "IV", "V", "VI", "VII")[number - 1]


#: What ``reproduce`` says where the crossed search's files are not there (outside a checkout).
_NO_SEARCH = ("The table's layout beside its bands needs the readings not ruled out, from the "
              "crossed search's files ({missing} is not there). Run `python -m "
              "sixpoint.study.simulated.protocol` first (a few minutes on two cores; it writes "
              "figures/ here), or `make reproduce` in a checkout. The regenerated files are "
              "written all the same.")


def _summary_row(name):
    """Table ``name``'s row of the report's summary (notebook 00), or None where the files
    under ``figures/`` it reads are not there."""
    from .summary import summary_table
    try:
        return summary_table().set_index("the paper").loc[f"Table {name}"]
    except FileNotFoundError:
        return None


def _verdict(name) -> list:
    """The table's verdict and its reason, from the report's summary of the files under
    ``figures/`` (notebook 00); a line saying so where those files are not there."""
    import textwrap

    if name not in (*_PAPER, "VI", "VII"):
        return []
    row = _summary_row(name)
    if row is None:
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
    lines += ["", "Tables I-VII are printed in the paper's layout, each printed row with what "
                  "the study",
              "regenerates beneath it; the files go to build/tables/ (or --out)."]
    return "\n".join(lines)


def add_reproduce(commands) -> None:
    """Add ``reproduce [--table NAME] [--long] [--reading plain|fit] [--out DIR] [--quiet]`` to the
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
            "Print each of the paper's tables in its own layout: the table's own tests at the "
            "top, then each printed row with the plain reading's median and 95 % band beneath "
            "it and what each entry reads, then the shared fit's differences (notebook 11's "
            "appendix). Write what was printed, and the regenerated tables and figures.", 96)),
        epilog=table_help(), formatter_class=argparse.RawDescriptionHelpFormatter)
    reproduce.add_argument("--table", choices=["all", *TABLES], default="all",
                           help="one table (see below), or all")
    reproduce.add_argument("--reading", choices=list(READINGS), default="plain",
                           help="the regenerated Tables I-V written beside the layout: under "
                                "the text's plain reading (default: independent noise on the "
                                "rig set in advance) or the shared fit's values (notebook 11's "
                                "appendix)")
    reproduce.add_argument("--long", action="store_true",
                           help="the long form: one line per printed entry, with the band of "
                                "the readings not ruled out and the shared fit's value")
    reproduce.add_argument("--out", type=pathlib.Path, default=None,
                           help="directory for the tables and figures (default: build/tables/ "
                                "of the checkout, which git ignores, else ./build/tables)")
    reproduce.add_argument("--quiet", action="store_true", help="no progress output")
    reproduce.set_defaults(run=_reproduce)
