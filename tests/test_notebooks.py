"""Notebook hygiene: nbval compares outputs, so every notebook must carry them."""

import json
import pathlib

import pytest

NOTEBOOKS = sorted(pathlib.Path(__file__).parents[1].joinpath("notebooks").glob("*.ipynb"))


def test_there_are_notebooks():
    assert NOTEBOOKS


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_outputs_committed(path):
    cells = [c for c in json.loads(path.read_text())["cells"] if c["cell_type"] == "code"]
    assert cells, "no code cells"
    missing = [k for k, c in enumerate(cells) if c["execution_count"] is None]
    assert not missing, f"code cells {missing} were never executed"
    assert any(c["outputs"] for c in cells), "no outputs stored: nbval would compare nothing"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_first_cell_records_versions(path):
    cells = [c for c in json.loads(path.read_text())["cells"] if c["cell_type"] == "code"]
    assert "version_record()" in "".join(cells[0]["source"])


#: A code cell longer than this belongs in the package (long lines count too).
MAX_LINES, MAX_CHARACTERS = 15, 700


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_cells_are_thin(path):
    for c in json.loads(path.read_text())["cells"]:
        if c["cell_type"] == "code":
            source = "".join(c["source"])
            assert len(source.splitlines()) <= MAX_LINES, f"a long cell belongs in the package:\n{source}"
            assert len(source) <= MAX_CHARACTERS, f"a long cell belongs in the package:\n{source}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_figures_are_shown_not_only_saved(path):
    cells = [c for c in json.loads(path.read_text())["cells"] if c["cell_type"] == "code"]
    for c in cells:
        if "save_figure(" in "".join(c["source"]):
            assert any("image/png" in o.get("data", {}) for o in c["outputs"]), \
                "".join(c["source"])


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_stderr_output(path):
    for c in json.loads(path.read_text())["cells"]:
        for output in c.get("outputs", []):
            assert output.get("name") != "stderr", "a warning was printed into the notebook"
