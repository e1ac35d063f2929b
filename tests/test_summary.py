"""The report's summary: every verdict word in step with the files that decide it, and the
README's table in step with the summary."""

import pathlib
import shutil

import pandas as pd
import pytest

from sixpoint.study import summary
from sixpoint.study import labels as verdicts
from sixpoint.study.labels import CLAIM_VERDICTS, TABLE_VERDICTS

ROOT = pathlib.Path(__file__).resolve().parents[1]
FIGURES = ROOT / "figures"


@pytest.fixture(scope="module")
def table():
    return summary.summary_table(FIGURES)


def test_the_committed_summary_is_what_the_files_decide(table):
    committed = pd.read_csv(FIGURES / "summary.csv", index_col=0).fillna("")
    pd.testing.assert_frame_equal(committed.astype(str), table.astype(str))


def test_the_readme_leads_with_the_summary(table):
    readme = (ROOT / "README.md").read_text()
    assert summary.readme_table(table) in readme
    first_table = readme.index("| the paper |")
    assert readme.index("## Two commands") > first_table
    assert len(readme.splitlines()) <= 120


def test_every_verdict_is_a_word_of_its_vocabulary(table):
    claims = table["the paper"].str.contains("claim")
    assert table.loc[~claims, "verdict"].isin(TABLE_VERDICTS).all()
    assert table.loc[claims, "verdict"].isin(CLAIM_VERDICTS).all()
    assert set(table["the paper"]) >= {"Sec. II-V, the method", *(f"Table {n}" for n in
                                       ("I", "II", "III", "IV", "V", "VI", "VII"))}


def test_the_table_verdicts_read_the_plain_reading_only(table):
    """Tables I-V: each verdict is the rule of :func:`verdicts.table_verdict` on the plain
    reading's p-values for the table's own tests, as the committed search has them."""
    plain = summary.plain_reading(pd.read_csv(FIGURES / "noise_readings.csv"))
    for number, tests in summary.TABLE_TESTS.items():
        row = table[table["the paper"] == f"Table {number}"].iloc[0]
        assert row["verdict"] == verdicts.table_verdict([plain[c] for c in tests])


@pytest.fixture
def figures_copy(tmp_path):
    for name in ("noise_readings", "printed_entries", "confidence_set", "forensic_held_out",
                 "forensic_fit_summary", "claims_on_the_set", "table6_measurement_verdicts",
                 "table6_claims", "table7_paper_errors", "table7_reference_rules",
                 "reconstruction_real", "confidence_levels", "claims_printed_and_plain",
                 "two_view_comparison", "table6_band_verdicts", "noise_confidence"):
        shutil.copy(FIGURES / f"{name}.csv", tmp_path)
    return tmp_path


def _with_plain_p(figures_copy, columns, p):
    """The plain reading's last look (its row of the rerun) with the p of ``columns`` set to
    ``p``; the summary the files then decide."""
    rerun = pd.read_csv(figures_copy / "noise_confidence.csv")
    plain = summary._with_plain(rerun, summary.PLAIN_ROW)
    assert plain.sum() == 1
    rerun.loc[plain, list(columns)] = p
    rerun.to_csv(figures_copy / "noise_confidence.csv", index=False)
    return summary.summary_table(figures_copy).set_index("the paper")


def test_a_table_becomes_reproduced_when_the_plain_reading_passes(figures_copy):
    """The rule can fail the other way: raise the plain reading's p for Table III's tests and
    the verdict moves to 'reproduced'; Table I's stays."""
    moved = _with_plain_p(figures_copy, summary.TABLE_TESTS["III"], 0.5)
    assert moved.loc["Table III", "verdict"] == "reproduced"
    assert moved.loc["Table I", "verdict"] == "not reproduced"


def test_a_table_is_reproduced_in_part_or_not_as_its_tests_pass(figures_copy):
    """One of Table V's two tests passing gives 'reproduced in part'; Table II's two failing
    give 'not reproduced'."""
    moved = _with_plain_p(figures_copy, ["p_linearity_V"], 0.5)
    assert moved.loc["Table V", "verdict"] == "reproduced in part"
    moved = _with_plain_p(figures_copy, summary.TABLE_TESTS["II"], 0.01)
    assert moved.loc["Table II", "verdict"] == "not reproduced"


def test_no_verdict_word_moves_with_the_readings_not_ruled_out(figures_copy, table):
    """The readings not ruled out were selected on the printed tables: they stand in the
    reasons, never in the words. Make every one fail every test, or drop all but one, and no
    verdict word moves."""
    members = pd.read_csv(figures_copy / "confidence_set.csv", index_col=0)
    tests = sorted({c for t in summary.TABLE_TESTS.values() for c in t})
    for changed in (members.assign(**{c: 0.001 for c in tests}), members.iloc[:1]):
        changed.to_csv(figures_copy / "confidence_set.csv")
        moved = summary.summary_table(figures_copy)
        assert moved["verdict"].tolist() == table["verdict"].tolist()


def test_a_claim_moves_with_the_printed_numbers_and_the_plain_reading(figures_copy):
    """Set the plain reading's outcome to what the printed numbers show, and the claim's
    verdict follows the printed numbers: 'holds' or 'does not hold' in place of 'undetermined'."""
    on_set = pd.read_csv(figures_copy / "claims_on_the_set.csv")
    printed = summary.printed_claims().set_index("claim")["printed"]
    for claim in ("graceful", "true_found"):
        on_set.loc[on_set["claim"] == claim, summary.PLAIN_CLAIM] = f"{printed[claim]} (0)"
    on_set.to_csv(figures_copy / "claims_on_the_set.csv", index=False)
    moved = summary.summary_table(figures_copy)
    verdicts_ = dict(zip(moved["prints or claims"], moved["verdict"]))
    assert verdicts_[summary._CLAIMS["graceful"]] == "does not hold"      # printed: no
    assert verdicts_[summary._CLAIMS["true_found"]] == "holds"            # printed: yes
    assert verdicts_[summary._CLAIMS["uniqueness"]] == "undetermined"


def test_the_plain_reading_is_one_row_of_the_search():
    search = pd.read_csv(FIGURES / "noise_readings.csv")
    assert summary.plain_reading(search)["rig"] == "guess_60cm"
    with pytest.raises(ValueError, match="`search` holds 0 rows"):
        summary.plain_reading(search[search["rig"] != "guess_60cm"])


@pytest.mark.parametrize("name, make", [("open_choices", summary.open_choices),
                                        ("discrepancies", summary.discrepancies)])
def test_the_report_tables_are_in_step(name, make):
    committed = pd.read_csv(FIGURES / f"{name}.csv", index_col=0).fillna("")
    made = make(FIGURES).fillna("")
    assert committed.astype(str).values.tolist() == made.astype(str).values.tolist()


def test_the_plain_reading_says_the_same_of_each_claim_in_notebooks_03_and_10():
    """Notebook 03 (claims_printed_and_plain) and notebook 10 (claims_on_the_set) judge each
    claim under the plain reading with the same criterion: one voice."""
    three = pd.read_csv(FIGURES / "claims_printed_and_plain.csv").set_index("claim")
    ten = pd.read_csv(FIGURES / "claims_on_the_set.csv").set_index("claim")[summary.PLAIN_CLAIM]
    for claim, row in three.iterrows():
        word, number = ten[claim].split(" ", 1)
        assert word == str(row["plain reading"]), claim
        assert float(number.strip("()")) == float(row["under the plain reading"]), claim
