"""The report's summary: every verdict word in step with the files that decide it, and the
README's table in step with the summary."""

import pathlib
import shutil

import pandas as pd
import pytest

from sixpoint.study import summary
from sixpoint.study.labels import CLAIM_VERDICTS, SET_IN_ADVANCE, TABLE_VERDICTS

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


def test_the_reason_says_the_rigs_were_chosen_on_the_tables(table):
    """Tables I-V are reproduced in part only on rigs chosen on the printed tables: no reading
    not ruled out sits on a rig set in advance, and the reasons (or the README) say so."""
    members = pd.read_csv(FIGURES / "confidence_set.csv")
    assert not members.loc[members["member"], "rig"].isin(SET_IN_ADVANCE).any()
    for number in ("I", "II", "III", "IV", "V"):
        row = table[table["the paper"] == f"Table {number}"].iloc[0]
        assert row["verdict"] == "reproduced in part"
        if number in ("I", "III", "IV"):
            assert "rigs chosen on the printed tables" in row["why"]
    assert "most sit on rigs chosen on table ii" in (ROOT / "README.md").read_text().lower().replace(
        "\n", " ")


@pytest.fixture
def figures_copy(tmp_path):
    for name in ("noise_readings", "printed_entries", "confidence_set", "forensic_held_out",
                 "forensic_fit_summary", "claims_on_the_set", "table6_measurement_verdicts",
                 "table6_claims", "table7_paper_errors", "table7_reference_rules",
                 "reconstruction_real", "confidence_levels"):
        shutil.copy(FIGURES / f"{name}.csv", tmp_path)
    return tmp_path


def test_a_table_becomes_reproduced_when_the_plain_reading_passes(figures_copy):
    """The rule can fail the other way: raise the plain reading's p for Table III's tests and
    put every value in its band, and the verdict moves to 'reproduced'."""
    search = pd.read_csv(figures_copy / "noise_readings.csv")
    plain = summary.plain_reading(search).name
    for column in summary.TABLE_TESTS["III"]:
        search.loc[plain, column] = 0.5
    search.to_csv(figures_copy / "noise_readings.csv", index=False)
    entries = pd.read_csv(figures_copy / "printed_entries.csv", index_col=0)
    entries.loc[entries["table"] == "III", "verdict"] = "inside both"
    entries.to_csv(figures_copy / "printed_entries.csv")
    moved = summary.summary_table(figures_copy).set_index("the paper")
    assert moved.loc["Table III", "verdict"] == "reproduced"
    assert moved.loc["Table I", "verdict"] == "reproduced in part"


def test_a_table_is_not_reproduced_when_no_reading_that_remains_passes_its_tests(figures_copy):
    members = pd.read_csv(figures_copy / "confidence_set.csv", index_col=0)
    members["p_linearity_V"] = 0.01
    members.to_csv(figures_copy / "confidence_set.csv")
    moved = summary.summary_table(figures_copy).set_index("the paper")
    assert moved.loc["Table V", "verdict"] == "not reproduced"
    assert moved.loc["Table IV", "verdict"] == "reproduced in part"


def test_a_claim_holds_when_every_reading_not_ruled_out_agrees(figures_copy):
    claims = pd.read_csv(figures_copy / "claims_on_the_set.csv")
    claims.loc[claims["claim"] == "graceful", "members it holds under"] = "22 of 22"
    claims.loc[claims["claim"] == "true_found", "members it holds under"] = "0 of 22"
    claims.to_csv(figures_copy / "claims_on_the_set.csv", index=False)
    moved = summary.summary_table(figures_copy)
    verdicts = dict(zip(moved["prints or claims"], moved["verdict"]))
    assert verdicts[summary._CLAIMS["graceful"]] == "holds"
    assert verdicts[summary._CLAIMS["true_found"]] == "does not hold"
    assert verdicts[summary._CLAIMS["uniqueness"]] == "undetermined"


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
