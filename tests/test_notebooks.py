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


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_cells_are_thin(path):
    for c in json.loads(path.read_text())["cells"]:
        if c["cell_type"] == "code":
            lines = "".join(c["source"]).splitlines()
            assert len(lines) <= 15, f"a {len(lines)}-line cell belongs in the package"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_no_stderr_output(path):
    for c in json.loads(path.read_text())["cells"]:
        for output in c.get("outputs", []):
            assert output.get("name") != "stderr", "a warning was printed into the notebook"
