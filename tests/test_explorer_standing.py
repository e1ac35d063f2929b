"""The explorer says, for the reading on screen, whether the printed tables rule it out and by
which of the tables' own tests (sixpoint.study.explorer.app.standing), reading membership from
figures/confidence_set.csv's ``member`` column: each of its words from constructed files, and
the two readings of the explorer's buttons from the committed ones."""

import pandas as pd
import pytest

from sixpoint.study.explorer.app import PLAIN_READING, STUDY_READING, standing
from sixpoint.study.simulated.protocol import FACTORS, Reading
from sixpoint.study.simulated.protocol.confidence import amplitude
from sixpoint.study.summary import TABLE_TESTS

TESTS = {"I": {"p_spread_I": "its spread"}, "V": {"p_linearity_V": "its linearity in k"}}
A = Reading("uniform", "half-width", "shared", "scaled", "none", "all", 1.0)
B = Reading("gaussian", "half-width", "shared", "scaled", "none", "all", 1.0)
C = Reading("signs", "width", "shared", "scaled", "none", "basis", 1.0)
D = Reading("uniform", "half-width", "independent", "scaled", "none", "all", 1.0)


def row(reading, rig="r", **p):
    base = {"p_spread_I": 0.5, "p_linearity_V": 0.5, "p_all": 0.5}
    return {"rig": rig, **reading.factors(), **base, **p}


@pytest.fixture
def files(tmp_path):
    search = pd.DataFrame([row(A), row(B, p_spread_I=0.0198, p_all=0.0198), row(C, p_all=0.3),
                           row(D, p_all=0.12, p_linearity_V=0.04)])
    search.to_csv(tmp_path / "noise_readings.csv", index=False)
    rerun = pd.DataFrame([row(D, p_all=0.03, p_linearity_V=0.02)]).assign(draws=300)
    rerun.to_csv(tmp_path / "noise_confidence.csv", index=False)
    members = pd.DataFrame([row(A), row(C, p_all=0.3)]).assign(draws=100)
    members["amplitude"] = amplitude(members).round(4)
    members["member"] = [True, False]
    members["standing"] = ["", "its rig's cameras are 2.5 degrees apart, not 10"]
    members.to_csv(tmp_path / "confidence_set.csv", index=False)
    return tmp_path


def test_every_word_from_constructed_files(files):
    said = {name: standing("r", reading, TESTS, files)
            for name, reading in (("A", A), ("B", B), ("C", C), ("D", D))}
    assert said["A"].startswith("Not ruled out: a member of the confidence set; the combined "
                                "test of every fingerprint gives p = 0.5 (100 realisations).")
    assert "It fails none of the tables' own tests (p >= 0.05, 100 realisations)." in said["A"]
    assert said["B"].startswith("Ruled out: the combined test of every fingerprint gives "
                                "p = 0.0198 (100 realisations), at most 0.05.")
    assert "fails (p < 0.05, 100 realisations): Table I, its spread (p = 0.0198)." in said["B"]
    assert said["C"].startswith("Set apart from the readings not ruled out (its rig's cameras "
                                "are 2.5 degrees apart, not 10)")
    assert said["D"].startswith("Ruled out: the combined test of every fingerprint gives "
                                "p = 0.03 (300 realisations)")        # the rerun decides
    assert "Table V, its linearity in k (p = 0.02)" in said["D"]
    other = standing("elsewhere", A, TESTS, files)
    assert other.startswith("Not judged: the crossed search does not hold this reading")


def test_an_alias_counts_as_its_member(files):
    """+-k read as the full width at image scale 0.5 draws the noise of +-k as the half-width
    at scale 1: the set lists one of them, and both are not ruled out."""
    alias = Reading("uniform", "width", "shared", "scaled", "none", "all", 0.5)
    search = pd.read_csv(files / "noise_readings.csv")
    pd.concat([search, pd.DataFrame([row(alias)])]).to_csv(files / "noise_readings.csv",
                                                            index=False)
    assert standing("r", alias, TESTS, files).startswith("Not ruled out: ")


def test_without_the_files_it_says_what_to_run(tmp_path):
    assert standing("r", A, TESTS, tmp_path).startswith("No verdict: noise_readings.csv is not "
                                                         "there")


def test_the_buttons_readings_as_the_committed_files_judge_them():
    """The study's reading is a member of the set, the plain one is not; the plain reading's
    failed tests are those p < 0.05 of its row (the committed figures/, no count hard-coded)."""
    from sixpoint.study.simulated.protocol import load_search
    from sixpoint.study.summary import plain_reading
    members = pd.read_csv(pytest.importorskip("sixpoint.study.report").FIGURES_DIR
                          / "confidence_set.csv")
    rig, levels = STUDY_READING
    mine = members[(members["rig"] == rig) & members["member"]]
    mine = mine[[all(r[f] == v for f, v in zip(FACTORS, levels)) for _, r in mine.iterrows()]]
    said = standing(rig, Reading(*levels), TABLE_TESTS)
    assert said.startswith("Not ruled out: ") == bool(len(mine))
    rig, levels = PLAIN_READING
    plain = standing(rig, Reading(*levels), TABLE_TESTS)
    assert plain.startswith("Ruled out: ")
    row = plain_reading(load_search())
    for table, tests in TABLE_TESTS.items():
        for column, words in tests.items():
            assert (f"Table {table}, {words} (p = " in plain) == (row[column] < 0.05)
