"""The forensic fit (rig and shared pattern fitted together) and the confidence set."""

import numpy as np
import pandas as pd
import pytest

from sixpoint.study.simulated.fit import forensic
from sixpoint.study.simulated import protocol as ps


def test_steps_are_the_angles_seen_from_the_object_in_the_texts_order():
    rng = np.random.default_rng(0)
    theta = np.r_[rng.uniform(-5, 5, 3), 80.0, 35.0, 20.0, -40.0, 8.0, 12.5, 10.0]
    c = forensic.centres(theta, direction=-1) - theta[:3]
    cosine = np.sum(c[1:] * c[:-1], axis=1) / np.linalg.norm(c[1:], axis=1) ** 2
    angles = np.degrees(np.arccos(np.clip(cosine, -1, 1)))
    np.testing.assert_allclose(angles, [12.5, 12.5, 11.25, 10, 10, 9, 8, 8], atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(c, axis=1), 80.0)


def test_the_committed_fit_is_in_step_with_the_code():
    best = forensic.load_fit().iloc[0]
    cost = float(np.sum(forensic.residuals(forensic._x(best), int(best["direction"])) ** 2))
    assert cost == pytest.approx(best["cost"], rel=1e-6)


def test_widening_the_bounds_never_raises_the_best_cost():
    text, relaxed = forensic.load_fit(), forensic.load_fit(bounds="relaxed")
    assert relaxed["cost"].iloc[0] <= text["cost"].iloc[0] * (1 + 1e-9)
    low, high = forensic.RELAXED_BOUNDS
    assert np.all(low <= forensic._LOW) and np.all(forensic._HIGH <= high)


def test_the_fit_stays_within_the_texts_bounds_and_profiles_every_parameter():
    best = forensic.load_fit().iloc[0]
    x = forensic._x(best)[:10]
    assert np.all(x >= forensic._LOW - 1e-9) and np.all(x <= forensic._HIGH + 1e-9)
    profiles = forensic.load_profiles()
    assert set(profiles["parameter"]) == set(forensic.PARAMETERS)


def test_the_committed_fit_has_converged():
    """No profile point of the committed optimum costs less than it (beyond the margin), and
    the history says so: the convergence check is the profiles, not the solver's status."""
    best = forensic.load_fit().iloc[0]
    profiles = forensic.load_profiles()
    assert profiles["cost"].min() >= best["cost"] * (1 - forensic.CONVERGED_MARGIN)
    history = forensic.load_convergence()
    for bounds in ("text", "relaxed"):
        assert history[bounds]["converged"]
        last = history[bounds]["history"][-1]
        assert last["profiles_lowest"] >= last["cost"] * (1 - forensic.CONVERGED_MARGIN)
    assert history["text"]["history"][-1]["cost"] == pytest.approx(best["cost"], rel=1e-9)


@pytest.mark.parametrize("bounds", ["text", "relaxed"])
def test_the_committed_optima_are_optima_of_the_current_code(bounds):
    """Least squares from each committed optimum, under the code as it is now, lowers its cost
    by less than the convergence margin: the optima stand whatever starts found them."""
    best = forensic.load_fit(bounds=bounds).iloc[0]
    box = (forensic._LOW, forensic._HIGH) if bounds == "text" else forensic.RELAXED_BOUNDS
    _, cost = forensic._refine(forensic._x(best), int(best["direction"]), box, max_nfev=40)
    assert cost >= best["cost"] * (1 - forensic.CONVERGED_MARGIN)


def test_a_pattern_of_zeros_leaves_the_ground_truth():
    """With no noise every fitted entry is the ground truth: the residuals are printed - truth."""
    x = np.r_[forensic._x(forensic.load_fit().iloc[0])[:10], np.zeros(12)]
    r = forensic.residuals(x)[:51].reshape(17, 3) * 1e-3
    np.testing.assert_allclose(r, forensic.ground_truth() - forensic.printed_fitted(), atol=1e-9)


def test_held_out_rows_are_never_fitted():
    predicted = forensic.predictions(forensic.load_fit().iloc[0])
    assert not predicted[predicted["table"].isin(["II", "V"])]["fitted"].any()
    assert predicted[predicted["table"].isin(["III", "IV"])]["fitted"].all()


def test_aliases_are_kept_once():
    table = ps.load_search()
    distinct = ps.distinct_readings(table)
    assert (distinct.groupby("rig").size() == 1152).all()
    assert "p_all" in table


def test_the_confidence_set_uses_the_last_look_near_the_threshold():
    """Every reading near the threshold after the first look has a later one, and the set takes
    its p and its realisations from it: those in CONFIRM_RANGE on CONFIRM_DRAWS, those below it
    within two standard errors on SECOND_DRAWS, or on CONFIRM_DRAWS when still near after it."""
    conf = ps.confidence
    table = ps.load_search()
    confirmed = ps.load_search(name=conf.CONFIDENCE_FILE)
    members = ps.confidence_set(table, confirmed)
    key = ["rig", *ps.FACTORS]
    again = members.set_index(key).loc[confirmed.set_index(key).index]
    np.testing.assert_array_equal(again["p_all"], confirmed["p_all"])
    np.testing.assert_array_equal(again["draws"], confirmed["draws"])
    first = ps.distinct_readings(table).set_index(key)["p_all"]
    low, high = conf.CONFIRM_RANGE
    near = ((first >= low) & (first <= high)) | ((first < low) & conf.borderline(first, 100))
    assert set(first.index[near]) == set(confirmed.set_index(key).index)
    in_range = first.loc[confirmed.set_index(key).index].between(low, high).to_numpy()
    assert (confirmed["draws"][in_range] == conf.CONFIRM_DRAWS).all()
    second = confirmed[confirmed["draws"] == conf.SECOND_DRAWS]
    assert len(second) and not conf.borderline(second["p_all"], conf.SECOND_DRAWS).any()


def test_a_reading_still_near_the_threshold_goes_on_to_the_last_look(monkeypatch):
    """The looks in order, with the judge replaced by p-values given per look (the seed tells
    the looks apart): clear on the first look -> no other; near below the range -> the second;
    near after the second -> the last; in the range -> the last directly."""
    conf = ps.confidence
    p_by_look = {conf.SECOND_DRAWS: {"a": 0.01, "b": 0.04}, conf.CONFIRM_DRAWS: {"b": 0.06, "c": 0.2}}

    def judged(pairs, rigs, draws, rng, workers, progress=None):
        return pd.DataFrame([{"rig": rig, **reading.factors(), "p_all": p_by_look[draws][rig]}
                             for rig, reading in pairs])

    monkeypatch.setattr(conf, "_judged", judged)
    first = pd.DataFrame([{"rig": rig, **ps.Reading().factors(), "p_all": p}
                          for rig, p in (("a", 3 / 101), ("b", 3 / 101), ("c", 0.1), ("d", 1 / 101))])
    looks = conf.confirm(first, {})
    assert looks[["rig", "draws", "p_all"]].values.tolist() == [
        ["a", conf.SECOND_DRAWS, 0.01], ["b", conf.CONFIRM_DRAWS, 0.06], ["c", conf.CONFIRM_DRAWS, 0.2]]


def test_the_explorer_opens_on_the_sets_most_compatible_member():
    """STUDY_READING is the member of the confidence set with the largest p (it must move with
    the set), and the plain reading is the text's."""
    from sixpoint.study.explorer.app import PLAIN_READING, STUDY_READING
    members = ps.confidence_set(ps.load_search(), ps.load_search(name=ps.confidence.CONFIDENCE_FILE))
    top = members[members["member"]].sort_values("p_all", ascending=False, kind="stable").iloc[0]
    rig, levels = STUDY_READING
    assert (top["rig"], *(top[f] for f in ps.FACTORS)) == (rig, *levels)
    assert PLAIN_READING == ("guess_60cm", tuple(getattr(ps.Reading(), f) for f in ps.FACTORS))


def test_each_held_out_group_has_a_baseline_under_the_same_rule():
    """Table II's true roots: the printed row 4,5,6 of Table I agrees on 7 of the 9 values
    within the fit's tolerance (gamma of 4,6,7 and 5,6,7 miss), the fit on all 9."""
    best = forensic.load_fit().iloc[0]
    table = forensic.held_out_verdicts(best, draws=19).set_index("held out")
    row = table.loc["Table II, the true roots (4,6,7 5,6,7 4,5,7)"]
    assert (row["agree"], row["miss"], row["baseline agrees"], row["fit beats baseline"]) == (
        "9 of 9", "0 of 9", "7 of 9", True)
    from sixpoint.study.paper_tables import load_paper_table
    printed = load_paper_table(2)
    tolerance = float(row["rule"].split()[-1])
    shared = np.array(forensic._printed()[0]["4,5,6"])
    roots = printed[printed["triplet"].isin(["4,6,7", "5,6,7", "4,5,7"])]
    roots = roots[np.linalg.norm(roots[["alpha", "beta", "gamma"]] - shared, axis=1) < 0.1]
    hits = np.abs(roots[["alpha", "beta", "gamma"]].to_numpy() - shared) <= tolerance
    assert f"{int(hits.sum())} of {hits.size}" == row["baseline agrees"]
    # a baseline as good as the fit is not beaten
    assert not table.loc["asterisks of Table V", "fit beats baseline"]


def test_the_held_out_hits_are_those_of_the_predictions_table():
    """The batched hits of the fitted pattern count what :func:`forensic.predictions` shows,
    group by group, under the rules in words."""
    best = forensic.load_fit().iloc[0]
    p = forensic.predictions(best)
    tolerance = forensic.fit_summary(best, p)["largest_residual"]
    hits = forensic.held_out_hits(best)
    two = p[p["table"] == "II"]
    true = two[(two["root"] == 1) & (two["row"] != "4,5,6")]
    spurious = two[two["root"] > 1]
    relative = (np.abs(spurious["difference"]) / np.abs(spurious["printed"])).fillna(np.inf)
    counts = two.drop_duplicates("row")
    printed_counts = two.groupby("row", sort=False)["root"].max()
    stars = p[p["table"].isin(["I", "III", "IV"]) & p["printed_unique"].notna()
              & ~((p["table"] == "I") & (p["row"] == "1,3,5"))].drop_duplicates(["table", "row"])
    five = p[p["table"] == "V"]
    expected = {
        "Table V, every value": int((np.abs(five["difference"]) <= tolerance).sum()),
        "Table II, the true roots (4,6,7 5,6,7 4,5,7)":
            int((np.abs(true["difference"]) <= tolerance).sum()),
        "Table II, the spurious roots": int((relative <= 0.1).sum()),
        "Table II, the number of real roots":
            int((counts["predicted_count"].to_numpy()
                 == printed_counts[counts["row"]].to_numpy()).sum()),
        "asterisks of Tables I, III, IV":
            int((stars["printed_unique"].astype(bool) == stars["predicted_unique"]).sum()),
        "asterisks of Table V": int((five.drop_duplicates("row")["printed_unique"].astype(bool)
                                     == five.drop_duplicates("row")["predicted_unique"]).sum()),
    }
    assert {g: int(hits[g].sum()) for g in forensic.HELD_OUT_GROUPS} == expected
    assert [hits[g].size for g in forensic.HELD_OUT_GROUPS] == [18, 9, 12, 4, 18, 6]


def test_the_random_pattern_baseline_can_match_the_fit_and_its_p_is_a_share():
    """Random patterns the fitted pattern itself reach every hit of the fit: then every draw
    counts and p is 1; drawn at random they reach Table V's 3 hits in none of 999 draws."""
    best = forensic.load_fit().iloc[0]
    fitted = np.asarray(best["pattern"], float).reshape(1, 6, 2)
    same = forensic.held_out_hits(best, np.repeat(fitted, 3, axis=0))
    own = forensic.held_out_hits(best)
    for group in forensic.HELD_OUT_GROUPS:
        np.testing.assert_array_equal(same[group], np.repeat(own[group], 3, axis=0))
    zero = forensic.held_out_hits(best, np.zeros((1, 6, 2)))
    assert int(zero["Table V, every value"].sum()) == 0          # no pattern: the truth, 0 hits
    table = forensic.held_out_verdicts(best).set_index("held out")
    row = table.loc["Table V, every value"]
    assert (row["agree"], row["miss"], row["random as many"]) == ("3 of 18", "15 of 18",
                                                                  "0 of 999")
    assert row["p random"] == pytest.approx(1 / 1000)
    spurious = table.loc["Table II, the spurious roots"]
    assert spurious["random as many"] == "999 of 999" and spurious["p random"] == 1.0
    with pytest.raises(ValueError, match="patterns"):
        forensic.held_out_hits(best, np.zeros((6, 2)))


def test_the_committed_held_out_table_is_the_codes():
    from sixpoint.study.report import FIGURES_DIR
    best = forensic.load_fit().iloc[0]
    committed = (FIGURES_DIR / "forensic_held_out.csv").read_text()
    assert committed == forensic.held_out_verdicts(best).round(6).to_csv()


def test_the_fit_summary_says_where_the_rig_leaves_the_texts_constraints():
    """The fitted rig: four bounds and points outside the image; a rig inside every bound with
    its points in the image is said to keep the constraints."""
    best = forensic.load_fit().iloc[0]
    summary = forensic.fit_summary(best)
    assert summary["on_bounds"].startswith("radius_cm on its lower bound, 50 cm")
    assert (summary["largest_pixel_px"], summary["inside_the_text_constraints"]) == (534.6, False)
    inside = best.copy()
    for name, value in zip(forensic.PARAMETERS, [5.0, 9.0, 7.0, 100.0, 10.0, 0.0, 0.0, 10.0, 10.0,
                                                 10.0]):
        inside[name] = value
    other = forensic.fit_summary(inside)
    assert other["on_bounds"] == "none" and other["inside_the_text_constraints"]
    assert other["largest_pixel_px"] < 512
    assert forensic.fit_summary_table(best)["rms_over_rounding"] == "890"
