"""Small helpers for the notebooks: the version record of their first cell."""

from __future__ import annotations

import importlib
import platform

__all__ = ["version_record"]

PACKAGES = ("sixpoint", "numpy", "scipy", "sympy", "pandas", "matplotlib")


def version_record(packages=PACKAGES) -> None:
    """Print the versions a notebook ran with (Python as major.minor)."""
    versions = {"python": ".".join(platform.python_version_tuple()[:2])}
    for name in packages:
        try:
            versions[name] = importlib.import_module(name).__version__
        except ImportError:
            versions[name] = "not installed"
    print("  ".join(f"{k} {v}" for k, v in versions.items()))
