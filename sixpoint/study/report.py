"""Small helpers for the notebooks: the version record of their first cell."""

from __future__ import annotations

import importlib
import pathlib
import platform

import numpy as np

__all__ = ["significant", "version_record", "default_output", "save_table", "save_figure", "tidy_notebook"]

PACKAGES = ("sixpoint", "numpy", "scipy", "sympy", "pandas", "matplotlib")


def significant(values, digits=2):
    """``values`` rounded to ``digits`` significant digits: Monte Carlo bands are drawn to the
    digits the computation determines, so that a realisation classified differently by another
    numeric back-end does not move a pixel.

    Examples
    --------
    >>> significant([0.012345, 123.4, 0.0]).tolist()
    [0.012, 120.0, 0.0]
    """
    values = np.asarray(values, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = 10.0 ** (np.floor(np.log10(np.abs(values))) - digits + 1)
        return np.where(np.isfinite(scale) & (scale > 0), np.round(values / scale) * scale,
                        values)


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


def default_output():
    """Where tables and figures go when the caller names no directory: ``figures/`` of the
    checkout this package runs from, else ``figures/`` in the working directory.

    Examples
    --------
    >>> default_output().name
    'figures'
    """
    checkout = pathlib.Path(__file__).resolve().parents[2]
    if (checkout / "pyproject.toml").is_file() and (checkout / "notebooks").is_dir():
        return checkout / "figures"
    return pathlib.Path.cwd() / "figures"


FIGURES_DIR = default_output()


def save_table(frame, name: str, digits: int = 6, directory=None):
    """Write ``frame`` to ``figures/NAME.csv`` and ``figures/NAME.md``; return it rounded.

    Examples
    --------
    >>> import pathlib, tempfile, pandas as pd
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> save_table(pd.DataFrame({"x": [1 / 3]}), "t", digits=3, directory=folder)["x"].tolist()
    [0.333]
    >>> sorted(p.name for p in folder.iterdir())
    ['t.csv', 't.md']
    """
    directory = FIGURES_DIR if directory is None else directory
    directory.mkdir(parents=True, exist_ok=True)
    rounded = frame.round(digits)
    rounded.to_csv(directory / f"{name}.csv")
    (directory / f"{name}.md").write_text(rounded.to_markdown() + "\n")
    return rounded


def save_figure(figure, name: str, directory=None) -> None:
    """Write a matplotlib figure to ``figures/NAME.png`` (fixed metadata, reproducible) and, in
    a notebook, show that file; the figure is closed, so that an inline backend does not show it
    a second time.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import matplotlib.pyplot as plt
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> save_figure(plt.figure(), "empty", directory=folder)
    >>> [p.name for p in folder.iterdir()]
    ['empty.png']
    """
    import matplotlib.pyplot as plt

    directory = FIGURES_DIR if directory is None else pathlib.Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{name}.png"
    figure.savefig(path, dpi=110, bbox_inches="tight", metadata={"Software": None})
    plt.close(figure)
    if _in_notebook():
        from IPython.display import Image, display
        display(Image(filename=str(path)))


def _in_notebook() -> bool:
    try:
        from IPython import get_ipython
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"


def tidy_notebook(path) -> bool:
    """Make an executed notebook reproducible byte for byte: merge consecutive stream outputs of
    the same stream (their split depends on timing) and drop the stored widget state and
    widget views (random model ids; the widget cells are nbval-skip).  Returns True if changed.

    Examples
    --------
    >>> import json, pathlib, tempfile
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "n.ipynb"
    >>> chunks = [{"output_type": "stream", "name": "stdout", "text": [t]} for t in ("a\\n", "b\\n")]
    >>> _ = path.write_text(json.dumps({"cells": [{"cell_type": "code", "outputs": chunks}],
    ...                                 "metadata": {}, "nbformat": 4, "nbformat_minor": 5}))
    >>> tidy_notebook(path), json.loads(path.read_text())["cells"][0]["outputs"][0]["text"]
    (True, ['a\\n', 'b\\n'])
    >>> tidy_notebook(path)
    False
    """
    import json
    import pathlib

    path = pathlib.Path(path)
    original = path.read_text()
    notebook = json.loads(original)
    notebook.get("metadata", {}).pop("widgets", None)
    for cell in notebook["cells"]:
        merged = []
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            if "application/vnd.jupyter.widget-view+json" in data:
                continue
            if (merged and output.get("output_type") == "stream"
                    and merged[-1].get("output_type") == "stream"
                    and merged[-1].get("name") == output.get("name")):
                merged[-1]["text"] = "".join(merged[-1]["text"]) + "".join(output["text"])
                continue
            merged.append(output)
        if "outputs" in cell:
            for output in merged:
                if output.get("output_type") == "stream" and isinstance(output["text"], str):
                    output["text"] = output["text"].splitlines(keepends=True)
            cell["outputs"] = merged
    text = json.dumps(notebook, indent=1, sort_keys=True, ensure_ascii=False) + "\n"  # as nbformat
    if text != original:
        path.write_text(text)
        return True
    return False
