"""``reproduce --table I`` ... ``VII`` in the paper's layout (sixpoint.study.reproduce.layout,
sixpoint.study.simulated.side_by_side): every printed entry in its printed row and column, the
regenerated rows beneath, the table's own tests at the top with p recomputed from the plain
reading's realisations, the rule for a band too wide to inform, the paper's erratum flagged,
and a checkout left clean."""

import pathlib
import re
import shutil
import subprocess

import numpy as np
import pandas as pd
import pytest

from sixpoint.study import reproduce
from sixpoint.study.paper_tables import PAPER_DIR
from sixpoint.study.simulated import entries as en
from sixpoint.study.simulated import side_by_side as sb
from sixpoint.study.simulated.protocol import Reading

SHARED = Reading("uniform", "half-width", "shared", "scaled", "none", "all", 1.0)
# the fit's rig at image scale 0.5, where it keeps the text's constraints
FEW = (("scan_best", SHARED),
       ("forensic_fit", Reading("uniform", "half-width", "shared", "scaled", "none", "all", 0.5)))
CHECKOUT = pathlib.Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def table():
    return en.printed_entries(draws=100, members=FEW)


def grid(lines, label):
    """The paper grid after the header line starting with ``label``: the column names and
    {(row, kind): cells}, each line cut at the columns its dashed line marks; a blank cell is
    ``""`` and the grid ends at the first line that is not one of its rows."""
    start = next(i for i, line in enumerate(lines) if line.split()[:1] == [label])
    spans = [m.span() for m in re.finditer(r"-+", lines[start + 1])]
    cut = lambda line: [line[a:b].strip() for a, b in spans]
    columns = cut(lines[start])[2:]
    cells, row = {}, None
    for line in lines[start + 2:]:
        if not line.strip():
            continue
        parts = cut(line.ljust(spans[-1][1]))
        if parts[1] not in ("printed", "median", "2.5 %", "97.5 %", "reads"):
            break
        row = parts[0] or row
        cells[(row, parts[1])] = [c for c in parts[2:]]
    return columns, cells


@pytest.mark.parametrize("name,number", [("I", 1), ("III", 3), ("IV", 4), ("V", 5)])
def test_every_printed_entry_stands_in_its_row_and_column(table, name, number):
    tests = reproduce.own_tests(name)
    lines = reproduce.paper_layout(name, table, FEW, tests=tests)
    label = "row" if number == 1 else "noise"
    columns, cells = grid(lines, label)
    assert columns == list(sb.COLUMNS)
    printed = pd.read_csv(PAPER_DIR / f"table{number}.csv", comment="#", dtype=str)
    key = "row" if number == 1 else "noise"
    for _, row in printed[printed[key] != "ground truth"].iterrows():
        label = row[key] if number == 1 else f"+-{float(row[key]):g}"
        shown = cells[(label, "printed")]
        texts = [row[c] if isinstance(row[c], str) else "" for c in sb.COLUMNS]
        assert [s.rstrip("*!") for s in shown] == texts, label
        for kind in ("median", "2.5 %", "97.5 %", "reads"):     # beneath each printed entry
            assert [c != "" for c in cells[(label, kind)]] == [t != "" for t in texts]
        assert set(cells[(label, "reads")]) - {""} <= set(sb.READS)


def test_table_two_lists_every_root_in_the_printed_order(table):
    lines = reproduce.paper_layout("II", table, FEW, tests=reproduce.own_tests("II"))
    columns, cells = grid(lines, "triplet")
    assert columns == ["alpha", "beta", "gamma"]
    rows = [row for row, kind in cells if kind == "printed"]
    assert rows == ["4,6,7 spurious 1", "4,6,7 true", "4,6,7 spurious 2", "4,5,6 true",
                    "5,6,7 spurious 1", "5,6,7 true", "5,6,7 spurious 2", "4,5,7 true"]
    assert cells[("5,6,7 spurious 2", "printed")][-1] == "-13.899986"


def test_the_tests_at_the_top_are_the_search_s_and_recomputed(table):
    """Each table's tests: the p the crossed search wrote for the plain reading, recomputed from
    its realisations simulated again; the statistic on the printed numbers outside the plain
    band where the p is at its lowest; the lines name the realisations and the lowest p."""
    for name in ("I", "II", "III", "IV", "V"):
        tests = reproduce.own_tests(name)
        assert np.allclose(tests["recomputed"], tests["p"], atol=5e-5), name
        assert (tests["p"] >= tests["smallest"] - 5e-5).all()
        lowest = tests[np.isclose(tests["p"], tests["smallest"], atol=5e-5)]
        assert ((lowest["printed"] < lowest["low"]) | (lowest["printed"] > lowest["high"])).all()
        lines = reproduce.paper_layout(name, table, FEW, tests=tests)
        said = "\n".join(lines[:40])
        assert "The table's own tests" in said and "(100)" in said and "lowest p" in said
        assert "1000 realisations" in said and "100 realisations of the crossed search" in said
        for words in tests["words"]:
            assert words in said


def test_a_band_too_wide_says_so_and_the_rule_can_give_every_word():
    assert sb.reads(0.5, 0.49, 0.51, 0.01) == "inside"
    assert sb.reads(0.5, 0.3, 0.7, 0.01) == "too wide"
    assert sb.reads(0.8, 0.3, 0.7, 0.01) == "OUTSIDE"
    truth = {"alpha": 0.5, "beta": 1.0, "gamma": 2.0}
    assert sb.reference_deviation("alpha", "+-0.5", 0.5, truth, 5e-7) == 5e-7   # the rounding
    assert sb.reference_deviation("d2", "+-0.5", -0.003, truth, 5e-5) == 0.003


def test_table_three_reads_too_wide_where_the_long_form_reads_inside(table):
    """The issue's measurement: every entry of Table III read 'inside both'; the plain band
    (-0.6 to 0.6 for alpha at +-0.5 px) is wider than ten times the printed deviation."""
    records = sb.entry_records("III", en.printed_entries(draws=100, members=FEW[:1]))
    inside = records["plain_low"].le(records["value"]) & records["value"].le(records["plain_high"])
    assert (records.loc[inside, "reads"] == "too wide").all()
    assert (records["reads"] != "inside").all()


def test_the_erratum_is_flagged_where_it_prints(table):
    records = sb.entry_records("V", table)
    flagged = records[records["printed"].str.endswith("!")]
    assert flagged[["row", "column", "printed"]].values.tolist() == [["+-5.5", "d1", "0.025!"]]
    assert flagged["erratum"].tolist() == [-0.025]
    lines = reproduce.paper_layout("V", table, FEW, tests=reproduce.own_tests("V"))
    assert any(line.startswith("! Erratum: at +-5.5 the paper prints d1 = 0.025") for line in lines)
    other = reproduce.paper_layout("III", table, FEW, tests=reproduce.own_tests("III"))
    assert not any("Erratum" in line for line in other)


def test_the_fit_is_the_appendix_in_units_of_the_printed_rounding(table):
    records = sb.entry_records("III", table)
    row = records[(records["row"] == "+-0.5") & (records["column"] == "alpha")].iloc[0]
    assert row["fit_roundings"] == pytest.approx((row["fit"] - row["value"]) / 5e-7, rel=1e-2)
    lines = reproduce.paper_layout("III", table, FEW, tests=reproduce.own_tests("III"))
    text = " ".join(lines)
    assert "Appendix (notebook 11), the shared fit" in text and "study's answer" not in text
    assert lines.index(next(l for l in lines if l.startswith("Appendix"))) > \
        lines.index(next(l for l in lines if l.startswith("noise ")))


def test_tables_six_and_seven_in_the_paper_s_layout():
    lines = reproduce.table_six_paper_layout(draws=100)
    columns, cells = grid(lines, "triplet")
    assert columns == ["dist", *sb.COLUMNS]
    assert cells[("16,19,22", "printed")][:2] == ["3", "2.497743*"]
    assert [k for k in cells if k[1] == "printed"][-3:] == [("mean", "printed"),
                                                            ("sigma", "printed"),
                                                            ("sigma/mean", "printed")]
    seven = reproduce.table_seven_layout()
    assert any("1.714522, 12.729020, 0.995141" in line for line in seven)   # as printed


def test_it_writes_what_it_prints(tmp_path, table):
    lines = reproduce.paper_layout("IV", table, FEW, tests=reproduce.own_tests("IV"))
    records = sb.entry_records("IV", table)
    paths = reproduce.write_layout("IV", lines, records, tmp_path, reproduce.own_tests("IV"))
    assert [p.name for p in paths] == ["table4.md", "table4.csv", "table4_tests.csv"]
    assert "\n".join(lines) in paths[0].read_text()
    written = pd.read_csv(paths[1])
    assert len(written) == 36 and set(written["reads"]) <= set(sb.READS)


def _status(where=CHECKOUT):
    return subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=where,
                          capture_output=True, text=True, check=True).stdout


@pytest.mark.skipif(shutil.which("git") is None or not (CHECKOUT / ".git").exists(),
                    reason="needs a git checkout")
def test_the_command_leaves_the_checkout_clean(capsys):
    """Run as a reader runs it (no --out): the files go to build/tables/, which git ignores, and
    `git status` is what it was."""
    from sixpoint.cli import main
    from sixpoint.study.commands import add_reproduce
    before = _status()
    assert main(["reproduce", "--table", "VII", "--quiet"], extensions=[add_reproduce]) == 0
    out = capsys.readouterr().out
    assert _status() == before
    target = CHECKOUT / "build" / "tables"
    assert f"Files written to {target} (git ignores build/):" in out
    assert (target / "table7.md").is_file() and (target / "table7.csv").is_file()
    ignored = subprocess.run(["git", "check-ignore", "-q", str(target / "table7.md")],
                             cwd=CHECKOUT)
    assert ignored.returncode == 0


@pytest.mark.skipif(shutil.which("git") is None, reason="needs git")
def test_the_clean_check_can_fail(tmp_path):
    """The status compared above changes when a file lands untracked in figures/ (in a
    repository of its own, with the checkout's .gitignore), and not when it lands in build/."""
    subprocess.run(["git", "init", "-q", str(tmp_path)], check=True)
    shutil.copy(CHECKOUT / ".gitignore", tmp_path / ".gitignore")
    before = _status(tmp_path)
    (tmp_path / "build" / "tables").mkdir(parents=True)
    (tmp_path / "build" / "tables" / "table3.md").write_text("a\n")
    assert _status(tmp_path) == before
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / "table3_fit.md").write_text("a\n")
    assert _status(tmp_path) != before
