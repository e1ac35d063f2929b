"""Every labelled rig measured against the text (rig_standing), and the readings not ruled out
kept apart where their rig lies outside it."""

import numpy as np
import pandas as pd
import pytest

from sixpoint.study.labels import RIGS
from sixpoint.study.report import FIGURES_DIR
from sixpoint.study.simulated import protocol as ps, rig_standing as rs
from sixpoint.study.simulated.rig_standing import IN_DOUBT
from sixpoint.study.simulated.rig import load_rigs, rig_views


def test_the_interval_is_the_angle_at_the_object_on_a_circle(monkeypatch):
    """On a circle at elevation e, azimuth step s: cos t = sin^2 e + cos^2 e cos s; the rig
    set in advance (e = 20, steps 11 ... 9), and its steps on a level circle (e = 0: t = s)."""
    steps = np.radians([11, 11, 10.5, 10, 10, 9.5, 9, 9])

    def expected(e):
        e = np.radians(e)
        return np.degrees(np.arccos(np.sin(e) ** 2 + np.cos(e) ** 2 * np.cos(steps)))

    np.testing.assert_allclose(rs.intervals_deg("guess_60cm"), expected(20.0), atol=1e-4)
    level = {**rs._parameters("guess_60cm"), "elevation_deg": 0.0}
    monkeypatch.setattr(rs, "_parameters", lambda label: level)
    np.testing.assert_allclose(rs.intervals_deg("guess_60cm"), expected(0.0), atol=1e-4)
    np.testing.assert_allclose(expected(0.0), np.degrees(steps))


def test_the_extent_is_that_of_the_views_the_search_draws():
    for label in load_rigs():
        for fill in rs.FILLS:
            views = ps.views_at(load_rigs()[label], label, fill)
            assert rs.points_extent(label, fill) == pytest.approx((views.min(), views.max()))


def test_the_standing_of_every_rig():
    """The numbers of issue 39: the rigs set in advance and the grid-picked rig 8.5-10.3
    degrees, inside; the fit's rig 13.0 with its points to 534.6 px at fill 1, outside there
    and inside at the smaller scales."""
    table = rs.rig_standing(names=RIGS)
    assert list(table.index) == list(load_rigs())
    for label in ("guess_60cm", "in_view", "scan_best"):
        assert (table.loc[label, "smallest interval (deg)"],
                table.loc[label, "largest interval (deg)"]) == (8.5, 10.3)
        assert table.loc[label, "inside the text"] == "yes"
    assert table.loc["forensic_fit", "smallest interval (deg)"] == 13.0
    assert table.loc["forensic_fit", "points at fill 1 (px)"].endswith("534.6")
    assert table.loc["forensic_fit", "inside the text"] == "at fill 0.5, 0.25"
    assert set(table["name"]) == {RIGS[r] for r in table.index}


def test_each_constraint_can_fail(monkeypatch):
    """Narrow the interval range past the rig set in advance, or reverse its steps: it falls
    outside; a fill whose points leave the image is outside."""
    assert rs.inside_the_text("guess_60cm", 1.0)
    rs._standing.cache_clear()
    monkeypatch.setattr(rs, "INTERVAL_DEG", (9.0, 15.0))
    assert not rs.inside_the_text("guess_60cm", 1.0)
    rs._standing.cache_clear()
    monkeypatch.undo()
    angles = rs.intervals_deg("guess_60cm")
    monkeypatch.setattr(rs, "intervals_deg", lambda label: angles[::-1])
    rs._standing.cache_clear()
    assert not rs.inside_the_text("guess_60cm", 1.0)
    monkeypatch.undo()
    rs._standing.cache_clear()
    assert not rs.inside_the_text("forensic_fit", 1.0) and rs.inside_the_text("forensic_fit", 0.5)
    with pytest.raises(ValueError, match="`fill` must be one of"):
        rs.inside_the_text("guess_60cm", 0.3)


def test_the_rigs_in_doubt_are_those_chosen_or_fitted_on_the_tables():
    from sixpoint.study.labels import SET_IN_ADVANCE
    assert set(IN_DOUBT) | set(SET_IN_ADVANCE) == set(load_rigs())
    assert not set(IN_DOUBT) & set(SET_IN_ADVANCE)


def test_no_member_sits_on_a_rig_outside_the_text():
    """A reading not ruled out on a rig outside the text at its image scale (the fit's rig at
    fill 1, rounded, so no alias at a smaller scale) is counted apart, never a member; the
    committed set's members all keep the text's constraints."""
    factors = {"distribution": "uniform", "width": "half-width", "views": "shared",
               "levels": "scaled", "rounding": "after", "points": "all", "fill": 1.0}
    t = pd.DataFrame([{"rig": rig, **factors, "p_all": 0.5} for rig in ("forensic_fit", "scan_best")])
    marked = ps.confidence_set(t)
    assert marked["not ruled out"].all() and marked["member"].tolist() == [False, True]
    assert ps.set_summary(marked)["not ruled out, on rigs outside the text"] == 1
    members = ps.confidence_set(ps.load_search(), ps.load_search(name=ps.confidence.CONFIDENCE_FILE))
    kept = members[members["member"]]
    assert len(kept) and all(rs.inside_the_text(r, f) or not a for r, f, a in
                             zip(kept["rig"], kept["fill"], kept["rounding"] != "none"))
    apart = members[members["not ruled out"] & ~members["member"]]
    assert not apart["rig inside the text"].any()
    summary = ps.set_summary(members)
    assert summary["not ruled out, on rigs outside the text"] == len(apart)
    committed = pd.read_csv(FIGURES_DIR / "confidence_set.csv", index_col=0)
    assert int(committed["member"].sum()) == summary["members"]
    assert int((~committed["member"]).sum()) == len(apart)


def test_the_committed_standing_table_is_the_codes():
    committed = pd.read_csv(FIGURES_DIR / "rig_standing.csv", index_col=0)
    again = rs.rig_standing()
    assert committed.index.tolist() == again.index.tolist()
    assert committed["inside the text"].tolist() == again["inside the text"].tolist()
    np.testing.assert_allclose(committed["smallest interval (deg)"], again["smallest interval (deg)"])


def test_the_views_of_a_rig_do_not_depend_on_the_standing():
    """Measuring a rig leaves its views as the search draws them."""
    before = load_rigs()["guess_60cm"].copy()
    rs.rig_standing()
    np.testing.assert_array_equal(load_rigs()["guess_60cm"], before)
    np.testing.assert_array_equal(before, rig_views())


def test_the_claims_count_the_readings_with_and_without_each_rig_in_doubt():
    """claims_on_the_set.csv counts, for every claim, the members of confidence_set.csv, those
    left without each rig in doubt, all readings not ruled out, and gives the plain reading's
    outcome with its number."""
    readings = pd.read_csv(FIGURES_DIR / "confidence_set.csv", index_col=0)
    members = readings[readings["member"]]
    on_set = pd.read_csv(FIGURES_DIR / "claims_on_the_set.csv")
    for _, row in on_set.iterrows():
        assert row["members it holds under"].endswith(f" of {len(members)}")
        for rig in IN_DOUBT:
            left = int((members["rig"] != rig).sum())
            assert row[f"without {rig}"].split(":")[0].endswith(f" of {left}"), (row["claim"], rig)
        assert row["with the readings on rigs outside the text"].split(":")[0].endswith(
            f" of {len(readings)}")
        assert row["plain reading"].split(" ")[0] in ("True", "False")
