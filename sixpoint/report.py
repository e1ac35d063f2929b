"""Small helpers for the notebooks: the version record of their first cell."""

from __future__ import annotations

import importlib
import platform

__all__ = ["version_record"]

PACKAGES = ("sixpoint", "numpy", "scipy", "sympy", "pandas", "matplotlib")


def version_record(packages=PACKAGES) -> None:
    """Print the versions a notebook ran with (Python as major.minor).

    Examples
    --------
    >>> version_record(("numpy",))  # doctest: +ELLIPSIS
    python 3... numpy ...
    """
    versions = {"python": ".".join(platform.python_version_tuple()[:2])}
    for name in packages:
        try:
            versions[name] = importlib.import_module(name).__version__
        except ImportError:
            versions[name] = "not installed"
    print("  ".join(f"{k} {v}" for k, v in versions.items()))


FIGURES_DIR = __import__("pathlib").Path(__file__).resolve().parents[1] / "figures"


def save_table(frame, name: str, digits: int = 6, directory=None):
    """Write ``frame`` to ``figures/NAME.csv`` and ``figures/NAME.md``; return it rounded."""
    directory = FIGURES_DIR if directory is None else directory
    directory.mkdir(parents=True, exist_ok=True)
    rounded = frame.round(digits)
    rounded.to_csv(directory / f"{name}.csv")
    (directory / f"{name}.md").write_text(rounded.to_markdown() + "\n")
    return rounded


def save_figure(figure, name: str, directory=None) -> None:
    """Write a matplotlib figure to ``figures/NAME.png`` (fixed metadata, reproducible)."""
    directory = FIGURES_DIR if directory is None else directory
    directory.mkdir(parents=True, exist_ok=True)
    figure.savefig(directory / f"{name}.png", dpi=110, bbox_inches="tight",
                   metadata={"Software": None})
