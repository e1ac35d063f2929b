"""``python -m sixpoint reproduce --table I`` ... ``VII`` print the paper's tables in their own
layout (sixpoint.study.reproduce.layout)."""

import re

import pandas as pd
import pytest

from sixpoint.study import reproduce
from sixpoint.study.paper_tables import PAPER_DIR
from sixpoint.study.simulated import entries as en
from sixpoint.study.simulated.protocol import Reading

SHARED = Reading("uniform", "half-width", "shared", "scaled", "none", "all", 1.0)
# the fit's rig at image scale 0.5, where it keeps the text's constraints
FEW = (("scan_best", SHARED),
       ("forensic_fit", Reading("uniform", "half-width", "shared", "scaled", "none", "all", 0.5)))
WIDTH = 120                      # the long form (--long); a terminal of 120 columns


@pytest.fixture(scope="module")
def table():
    return en.printed_entries(draws=100, members=FEW)


def grid_rows(lines):
    """The rows of the first grid after the header line 'row ...': (row label, cells)."""
    start = next(i for i, line in enumerate(lines) if line.startswith("row "))
    header = lines[start]
    starts = [m.start() for m in re.finditer(r"(?<=  )\S|^\S", header)]
    rows, label = [], None
    for line in lines[start + 2:]:
        if not line.strip():
            break
        cells = [line[a:b].strip() for a, b in zip(starts, starts[1:] + [None])]
        label = cells[0] or label
        rows.append((label, cells))
    return header, rows


@pytest.mark.parametrize("name,number", [("I", 1), ("III", 3), ("IV", 4), ("V", 5)])
def test_every_printed_entry_appears_in_its_row(table, name, number):
    lines = reproduce.table_layout(name, table, FEW)
    header, rows = grid_rows(lines)
    printed = pd.read_csv(PAPER_DIR / f"table{number}.csv", comment="#", dtype=str)
    key = "row" if number == 1 else "noise"
    seen = {(label, cells[1]): cells[2] for label, cells in rows}
    data = printed[~printed[key].isin(["ground truth"])]
    for _, row in data.iterrows():
        label = row[key] if number == 1 else f"+-{float(row[key]):g}"
        for column in ("alpha", "d1", "beta", "d2", "gamma", "d3"):
            text = row[column]
            if isinstance(text, str):
                assert seen[(label, column)] == text, (label, column)
    assert len(rows) == int((table["table"] == name).sum())


def test_table_one_has_its_summary_rows(table):
    lines = reproduce.table_layout("I", table, FEW)
    _, rows = grid_rows(lines)
    labels = [label for label, _ in rows]
    for row, printed in (("mean", "0.519924"), ("sigma", "0.0048"), ("sigma/mean", "0.0092")):
        assert labels.count(row) == 3
        assert any(label == row and cells[2] == printed for label, cells in rows)
    assert sum(1 for _, cells in rows if cells[1].startswith("d")) == 21


def test_table_two_prints_every_root_true_and_spurious(table):
    _, rows = grid_rows(reproduce.table_layout("II", table, FEW))
    labels = {label for label, _ in rows}
    assert {"4,6,7 true", "4,6,7 spurious 1", "4,6,7 spurious 2", "5,6,7 spurious 2",
            "4,5,7 true"} <= labels
    assert any(cells[2] == "-13.899986" for _, cells in rows)


@pytest.mark.parametrize("name", ["I", "II", "III", "IV", "V"])
def test_verdicts_are_words_of_the_vocabulary_and_lines_are_short(table, name):
    lines = reproduce.table_layout(name, table, FEW)
    header, rows = grid_rows(lines)
    assert header.split()[-1] == "verdict"
    assert {cells[-1] for _, cells in rows} <= set(en.VERDICTS)
    assert max(len(line) for line in lines) < WIDTH
    assert lines[0].startswith(f"Table {name}: ")
    said = " ".join(lines[:12])
    assert "The plain reading:" in said and "The readings not ruled out: 2" in said
    assert "scan_best" not in " ".join(lines)                     # rigs named in words


def test_the_fit_is_marked_fitted_or_predicted(table):
    lines = reproduce.table_layout("V", table, FEW)
    start = lines.index("Each printed entry beside the shared fit's value (notebook 11's appendix):")
    _, rows = grid_rows(lines[start + 1:])
    assert {cells[4] for _, cells in rows} == {"predicted"}
    lines = reproduce.table_layout("IV", table, FEW)
    start = lines.index("Each printed entry beside the shared fit's value (notebook 11's appendix):")
    _, rows = grid_rows(lines[start + 1:])
    assert {cells[4] for _, cells in rows} == {"fitted"}


def test_a_verdict_outside_the_vocabulary_is_caught(table):
    """The check above can fail: a made-up word in the verdict column is found."""
    broken = table.copy()
    broken.loc[0, "verdict"] = "roughly fine"
    _, rows = grid_rows(reproduce.table_layout("I", broken, FEW))
    assert not {cells[-1] for _, cells in rows} <= set(en.VERDICTS)


def test_table_six_layout():
    lines = reproduce.table_six_layout(draws=100)
    header, rows = grid_rows(lines)
    assert {cells[-1] for _, cells in rows} <= set(reproduce.TABLE_SIX_VERDICTS)
    assert len(rows) == 13 * 6 + 9
    assert any(label == "16,19,22" and cells[2] == "2.497743" for label, cells in rows)
    assert max(len(line) for line in lines) < WIDTH


def test_table_seven_layout_prints_the_papers_sets():
    lines = reproduce.table_seven_layout()
    assert sum(1 for line in lines if re.match(r"\d+(,\d+){5} ", line)) == 7
    assert any("0.581565, 0.925869, 0.143597 *" in line for line in lines)
    assert max(len(line) for line in lines) < WIDTH


def test_reading_words_name_rigs_in_words():
    words = reproduce.reading_words(FEW)
    assert "the rig set in advance" in words[0]
    assert words[1].startswith("The readings not ruled out: 2, each on its own rig: 1 on the "
                               "grid-picked rig")
    assert "fitted for Tables I, III and IV, and predicted for Tables II and V" in words[2]


def test_table_seven_says_the_analogue_is_skipped_without_the_data(monkeypatch):
    monkeypatch.delenv("SIXPOINT_VGG_DATA", raising=False)
    from sixpoint import vgg
    try:
        vgg.load_sequence("model_house")
    except vgg.VGGDataMissing:
        pass
    else:
        pytest.skip("the VGG sequences are found without SIXPOINT_VGG_DATA")
    text = " ".join(reproduce.table_seven_layout())
    assert "The study's analogue is skipped" in text


def test_the_layout_ends_with_the_reports_verdict():
    """Each table's layout closes on its verdict from the report's summary (figures/summary.csv
    decides it), so the command and the README cannot disagree."""
    from sixpoint.study.commands import _verdict
    from sixpoint.study.summary import summary_table
    table = summary_table().set_index("the paper")
    for name in ("I", "V", "VII"):
        said = " ".join(_verdict(name))
        assert said.startswith(f"Verdict on Table {name}: {table.loc[f'Table {name}', 'verdict']}.")
    assert _verdict("monte-carlo") == []


def test_without_the_crossed_search_it_says_what_to_run_and_still_writes(monkeypatch, tmp_path,
                                                                         capsys):
    """Outside a checkout (an installed wheel) there is no figures/noise_readings.csv: the
    command says which file is missing and what to run, prints no half-filled layout, and
    still writes the regenerated table."""
    from sixpoint.cli import main
    from sixpoint.study import report
    from sixpoint.study.commands import add_reproduce
    monkeypatch.setattr(report, "FIGURES_DIR", tmp_path / "figures")
    en.set_members.cache_clear()                      # the members are read once per process
    try:
        assert main(["reproduce", "--table", "III", "--out", str(tmp_path / "out"), "--quiet"],
                    extensions=[add_reproduce]) == 0
    finally:
        en.set_members.cache_clear()
    said = capsys.readouterr()
    assert "noise_readings.csv is not there" in said.err
    assert "python -m sixpoint.study.simulated.protocol" in said.err
    assert "Each printed entry beside" not in said.out and "Table III as printed" not in said.out
    assert (tmp_path / "out" / "table3_ours.csv").stat().st_size > 0
