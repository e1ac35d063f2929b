"""The words of ``summary.identifiability()`` follow from the numbers in ``figures/``: inputs
constructed to say otherwise turn every one of them."""

import shutil

import pandas as pd
import pytest

from sixpoint.study import summary
from sixpoint.study.report import FIGURES_DIR

NAMES = ("fit_identifiability", "fit_identifiability_bounds", "forensic_fit_summary")


@pytest.fixture
def figures(tmp_path):
    for name in NAMES:
        shutil.copy(FIGURES_DIR / f"{name}.csv", tmp_path)
    return tmp_path


def _edit(folder, name, change, **read):
    frame = pd.read_csv(folder / f"{name}.csv", **read)
    change(frame)
    frame.to_csv(folder / f"{name}.csv", index=bool(read))


def test_the_committed_words(figures):
    words = summary.identifiability(figures)["value"]
    assert words["parameters fixed by a bound"].startswith("4 of 22: radius_cm on its lower")
    assert words["the steps tied on their bound"].startswith("a kink, not a null direction: "
                                                             "1 step moved, 0.00039 per degree")
    assert words["directions the printed numbers pin"] == "11 of 16"
    assert words["directions that move none"] == "a common translation of the pattern: 2"
    assert words["the points in the image"] == "out to 534.6 px in a 512 px image"
    assert [words[f"Table {t}: independent numbers above the noise"]
            for t in ("III", "IV", "V")] == ["1 of 3", "2 of 3", "3 of 3"]


def test_every_word_turns_with_its_numbers(figures):
    def spectra(frame):
        jacobian = frame["spectrum"] == "Jacobian of the fitted values"
        loose = jacobian & (frame["uncertainty"] > 1)
        frame.loc[loose, ["uncertainty", "above level"]] = [0.5, True]
        second = (frame["spectrum"] == "Table III") & (frame["n"] == 2)
        frame.loc[second, "above level"] = True

    def moves(frame):
        frame.loc[frame["move"] == "step_b_deg, step_c_deg down from 13",
                  "largest change per unit"] = 0.0

    def fit(frame):
        frame.loc["largest_pixel_px", "value"] = "500.0"

    _edit(figures, "fit_identifiability", spectra)
    _edit(figures, "fit_identifiability_bounds", moves)
    _edit(figures, "forensic_fit_summary", fit, index_col=0)
    table = summary.identifiability(figures)
    words = table["value"]
    assert words["directions the printed numbers pin"] == "16 of 16"
    assert "the others" not in table.loc["directions the printed numbers pin", "what"]
    assert words["the steps tied on their bound"] == ("a null direction: step_b_deg, step_c_deg "
                                                      "down from 13")
    assert words["the points in the image"] == "inside the 512 px image"
    assert table.loc["the points in the image", "what"] == "the text's constraint holds"
    assert words["Table III: independent numbers above the noise"] == "2 of 3"
