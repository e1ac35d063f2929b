"""Every number the README and the report's markdown state, checked against the file or the
constant it comes from.

Each entry of :data:`STATED` is a phrase (a regular expression) and a check of the numbers it
captures.  Every number in the prose must stand inside some phrase, every phrase must still be
found, and every check must pass: a number that drifts from its file, a new number with no
source, and a phrase that is gone all fail.  Generated text (the summary table, the rules, code)
is left out: it is made from the files and tested where it is made.
"""

import json
import pathlib
import re

import numpy as np
import pandas as pd
import pytest

from sixpoint.study import labels, summary
from sixpoint.study.paper_tables import NOISE_LEVELS
from sixpoint.study.simulated import rig_standing
from sixpoint.study.simulated.fit import forensic, identifiability
from sixpoint.study.simulated.protocol import P_FLOORS, SEARCH_DRAWS
from sixpoint.study.simulated.protocol.confidence import CONFIRM_DRAWS, SECOND_DRAWS

ROOT = pathlib.Path(__file__).resolve().parents[1]
FIGURES = ROOT / "figures"
PAPER = (ROOT.parent / "shared" / "paper" / "quan1995-six-point-invariants.txt")

NUMBER = re.compile(r"(?<![\w.])\d+(?:\.\d+)?(?:e-?\d+)?(?![\w]|\.\d)")


def _csv(name, **kwargs):
    return pd.read_csv(FIGURES / f"{name}.csv", **kwargs)


def _verdict_counts():
    table = _csv("summary")
    claims = table[table["the paper"].str.contains("claim")]["verdict"]
    return len(claims), claims.value_counts()


def _claims(m):
    n, counts = _verdict_counts()
    return [int(m[1]), int(m[2]), int(m[3]), int(m[4])] == [
        n, counts.get("holds", 0), counts.get("does not hold", 0), counts.get("undetermined", 0)]


def _tables_with(verdict):
    table = _csv("summary").set_index("the paper")["verdict"]
    return {t.removeprefix("Table ") for t, v in table.items()
            if t.startswith("Table ") and t.removeprefix("Table ") in
            ("I", "II", "III", "IV", "V") and v == verdict}


def _listed(text):
    return set(re.split(r",\s*|\s+and\s+", text.strip()))


def _fit(key):
    fit = _csv("forensic_fit_summary", index_col=0)["value"]
    return fit[key]


def _plain_magnitude():
    return float(summary.plain_look(FIGURES)[0]["magnitude_ratio"])


#: (phrase, check of its match): the README's and the report's stated numbers and their sources.
STATED = [
    # bibliographic: the paper's citation and the package's version
    (r"PAMI 17\(1\):34-46, 1995", lambda m: True),
    (r"Quan \(1995\)", lambda m: True),
    (r"sixpoint 0\.1\.0", lambda m: True),
    # names of notebooks and list numerals
    (r"(?:notebooks? |^# |^- |; |\d\d and )(\d\d)\b", lambda m: any(
        p.name.startswith(m[1]) for p in (ROOT / "notebooks").glob("*.ipynb"))),
    (r"(?<=\d\d and )(\d\d)\b", lambda m: any(
        p.name.startswith(m[1]) for p in (ROOT / "notebooks").glob("*.ipynb"))),
    (r"^(\d)\. ", lambda m: True),
    # views, triplets and groups of views are labels
    (r"\b\d(?:,\d)+\b", lambda m: True),
    (r"views? \d-\d|for \d-\d|among \d-\d", lambda m: True),
    # the Python floor is tested in tests/test_python_floor.py
    (r"3\.11\.5", lambda m: True),
    # the answer: Tables III-V under the plain reading, and the claims' verdicts
    (r"about (\d+) times in Tables III-V", lambda m: int(m[1]) == round(_plain_magnitude(), -1)),
    (r"Tables ([IV, and]+?) are not reproduced, and Tables? ([IV, and]+?) only in part",
     lambda m: _listed(m[1]) == _tables_with("not reproduced")
     and _listed(m[2]) == _tables_with("reproduced in part")),
    (r"Of\s+the\s+(\d+)\s+claims\s+judged,\s+(\d+)\s+holds?,\s+(\d+)\s+do\s+not\s+hold\s+and\s+"
     r"(\d+)\s+are\s+undetermined",
     _claims),
    # the level of every test, and the bands' coverage
    (r"at\s+(\d+) %", lambda m: float(m[1]) == 100 * labels.ALPHA),
    (r"(?:below|near) (0\.05)", lambda m: float(m[1]) == labels.ALPHA),
    (r"on (\d+) or (\d+) realisations", lambda m: (int(m[1]), int(m[2])) == (
        SECOND_DRAWS, CONFIRM_DRAWS)),
    (r"the plain reading is judged on (\d+)", lambda m: int(m[1]) == int(
        summary.plain_look(FIGURES)[1])),
    (r"always judged again on (\d+)", lambda m: int(m[1]) == CONFIRM_DRAWS == int(
        summary.plain_look(FIGURES)[1])),
    (r"(\d+) % (?:Monte Carlo )?bands?|(\d+) % band", lambda m: (m[1] or m[2]) == "95"),
    # the paper's levels
    (r"\+-(\d+\.\d) to \+-(\d+\.\d)", lambda m: (float(m[1]), float(m[2])) == (
        NOISE_LEVELS[0], NOISE_LEVELS[-1])),
    # the agreement rules of the printed entries
    (r"those (\d+) values count as fitted", lambda m: int(m[1]) == int(
        ((_csv("printed_entries")["table"] == "II")
         & (_csv("printed_entries")["fit_role"] == "fitted")).sum())),
    (r"a spurious root, within (\d+) %", lambda m: f"within {m[1]} %" in set(
        _csv("forensic_held_out")["rule"])),
    # the p floors
    (r"below (\d)/\(n \+ 1\)", lambda m: int(m[1]) in set(P_FLOORS.values())),
    # the text's words and the rigs' constraints
    (r"spaced at (10) degree intervals", lambda m: m[0] in PAPER.read_text()
     if PAPER.exists() else True),
    (r"between (\d+) and (\d+) degrees", lambda m: (float(m[1]), float(m[2])) ==
     rig_standing.INTERVAL_DEG),
    (r"the (\d+) px image", lambda m: int(m[1]) == rig_standing.IMAGE_PX),
    (r"a (\d+) cm object fills", lambda m: float(m[1]) == rig_standing._OBJECT_CM),
    (r"image scale (1)\b", lambda m: float(m[1]) == summary.PLAIN_ROW["fill"]),
    # the fit's parameters and what it saw
    (r"It has (\d+) parameters", lambda m: int(m[1]) == int(_fit("parameters"))),
    (r"the (\d+) distinct values", lambda m: int(m[1]) == int(_fit("fitted_entries"))),
    (r"The rig has (\d+):", lambda m: int(m[1]) == len(forensic.PARAMETERS)),
    (r"centre \((\d)\)", lambda m: int(m[1]) == sum(p.startswith("target") for p in
                                                    forensic.PARAMETERS)),
    (r"its tilt \((\d)\)", lambda m: int(m[1]) == sum(p.startswith("tilt") for p in
                                                      forensic.PARAMETERS)),
    (r"within (\d+)-(\d+) degrees", lambda m: (float(m[1]), float(m[2])) ==
     forensic.TEXT_BOUNDS["step_a_deg"][:2]),
    (r"The shared pattern has (\d+)", lambda m: int(m[1]) == 2 * 6),
    (r"or (\d+) more offsets", lambda m: int(m[1]) == 9 * 6 * 2),
    (r"below (1) cm, degree or px", lambda m: float(m[1]) == identifiability.PINNED_WITHIN),
    (r"linear within (1e-3)", lambda m: True if "linthresh=1e-3" in (
        ROOT / "sixpoint/study/simulated/plots.py").read_text() else False),
]


def _prose(text):
    """Markdown prose: code blocks, inline code, table lines and the generated rules left out."""
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    text = re.sub(r"`[^`]*`", "", text)
    rules = set(summary.readme_rules().splitlines())
    return "\n".join(line for line in text.splitlines()
                     if not line.startswith("|") and line not in rules)


def _sources():
    readme = (ROOT / "README.md").read_text()
    report = json.loads((ROOT / "notebooks" / "00_report.ipynb").read_text())
    markdown = "\n".join("".join(c["source"]) for c in report["cells"]
                         if c["cell_type"] == "markdown")
    return {"README.md": _prose(readme), "notebooks/00_report.ipynb": _prose(markdown)}


@pytest.mark.parametrize("name", ["README.md", "notebooks/00_report.ipynb"])
def test_every_stated_number_has_a_source(name):
    text = _sources()[name]
    covered = np.zeros(len(text), bool)
    for phrase, _ in STATED:
        for m in re.finditer(phrase, text, flags=re.M):
            covered[m.start():m.end()] = True
    loose = [(m.group(), text[max(0, m.start() - 40):m.end() + 20].replace("\n", " "))
             for m in NUMBER.finditer(text) if not covered[m.start():m.end()].all()]
    assert not loose, loose


@pytest.mark.parametrize("phrase, check", STATED, ids=[p for p, _ in STATED])
def test_each_stated_number_matches_its_source(phrase, check):
    found = [m for text in _sources().values() for m in re.finditer(phrase, text, flags=re.M)]
    assert found, f"{phrase!r} is stated nowhere: remove it from STATED"
    for m in found:
        assert check(m), (phrase, m.group())


def test_a_number_without_a_source_is_caught(monkeypatch):
    """The check can fail: a stated number no phrase covers is reported."""
    text = "The plain reading misses by 42 times."
    covered = np.zeros(len(text), bool)
    for phrase, _ in STATED:
        for m in re.finditer(phrase, text, flags=re.M):
            covered[m.start():m.end()] = True
    assert [m.group() for m in NUMBER.finditer(text)
            if not covered[m.start():m.end()].all()] == ["42"]


def test_a_drifted_number_fails_its_check():
    """The check can fail: 'about 30 times' against the search's magnitude ratio."""
    phrase, check = next((p, c) for p, c in STATED if p.startswith("about"))
    assert not check(re.search(phrase, "about 30 times in Tables III-V"))
    assert SEARCH_DRAWS == 100
