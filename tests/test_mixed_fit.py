"""The mixed model: the forensic fit's shared pattern plus an independent part per view."""

import numpy as np
import pytest

from sixpoint.study.simulated.fit import forensic
from sixpoint.study.simulated import mixed_fit as mixed


@pytest.fixture(scope="module")
def best():
    return forensic.load_fit().iloc[0]


def test_without_an_independent_part_the_model_is_the_shared_fit(best):
    computed = mixed.simulate(best, 0.0, draws=1)["fitted"][0]
    r = forensic.residuals(forensic._x(best), int(best["direction"]))[:51].reshape(17, 3)
    np.testing.assert_allclose(computed, forensic.printed_fitted() + 1e-3 * r, atol=1e-9)


def test_the_test_is_two_sided(best):
    """Too small an independent part leaves the shared fit's residuals far outside the draws'
    spread; too large a part makes the tables far noisier than printed; between lies a size
    that is not rejected."""
    table = mixed.goodness_of_fit(best, grid=(0.001, 0.03, 1.0), draws=300)
    quiet, middle, noisy = table.to_dict("records")
    assert quiet["p_all"] < 0.05 and quiet["p_values"] < 0.05
    assert noisy["p_all"] < 0.05 and noisy["p_magnitude"] < 0.05
    assert middle["p_all"] > 0.05
    assert mixed.size_set(table)["members"] == [0.03]


def test_held_out_entries_are_never_fitted():
    fitted = {(t, k) for _, _, t, k in forensic._fitted_list()}
    held_out = {(t, k) for _, _, t, k in forensic._held_out_list()}
    assert not fitted & held_out
    printed = mixed._held_out_printed()
    assert printed.shape == (len(held_out), 3)
    assert not np.isin(np.round(printed, 6), np.round(forensic.printed_fitted(), 6)).any()


def test_a_printed_state_never_drawn_gets_the_floor(best):
    """At s = 0 every realisation is the shared fit: a printed fact it does not show has p
    1 / (n + 1), one it shows has p 1."""
    bands = mixed.held_out_bands(best, 0.0, draws=9)
    states = bands[bands["entry"].isin(["asterisk", "root count"])]
    assert set(np.round(states["p"], 9)) <= {0.1, 1.0}
    assert set(states["share"]) <= {0.0, 1.0}


def test_a_negative_size_is_refused(best):
    with pytest.raises(ValueError, match="`s`"):
        mixed.simulate(best, -0.1)


# The mixed model fitted jointly (rig, pattern and s by the model's likelihood)

from sixpoint.study.simulated import mixed_joint  # noqa: E402


def test_the_committed_joint_fit_reproduces_its_likelihood():
    """The stored optimum's likelihood, recomputed on the search's realisations: the code and
    the committed fit have not drifted apart (to 1e-5: the second numeric back-end of CI moves
    it by 1.4e-6)."""
    row = mixed_joint.load_joint().iloc[0]
    draws = mixed_joint.json.loads(mixed_joint.JOINT_FILE.read_text())["settings"]["draws"]
    again = mixed_joint.loglik(forensic._x(row), row["s"], int(row["direction"]), draws=draws)
    assert again["total"] == pytest.approx(row["loglik"], abs=1e-5)


def test_the_joint_fit_returns_the_best_point_it_evaluated(best):
    """Powell's method stopped on its budget can return a point worse than one it evaluated;
    the fit returns the best, never below its start."""
    row = mixed_joint.joint_fit(best, 0.0422, max_evaluations=40, draws=200)
    again = mixed_joint.loglik(forensic._x(row), row["s"], int(row["direction"]), draws=200)
    assert row["loglik"] >= row["start_loglik"]
    assert again["total"] == pytest.approx(row["loglik"], abs=1e-9)


def test_a_restart_resumes_from_the_run_and_stops_on_its_gain(best):
    """A restart begins at the run's optimum (its likelihood, on the same realisations), never
    ends below it, counts every evaluation, and stops at the first restart that gains less than
    ``restart_gain`` or after ``max_restarts``."""
    run = mixed_joint.joint_fit(best, 0.0422, max_evaluations=20, draws=100)
    run["start_cost"] = float(best["cost"])
    settings = {"max_evaluations": 20, "draws": 100, "max_restarts": 2}
    once = mixed_joint._restarted(run, {**settings, "restart_gain": np.inf})
    twice = mixed_joint._restarted(run, {**settings, "restart_gain": -np.inf})
    assert once["restarts"] == 1 and twice["restarts"] == 2
    assert run["loglik"] <= once["loglik"] <= twice["loglik"]
    assert once["restart_gain"] == pytest.approx(once["loglik"] - run["loglik"], abs=1e-12)
    assert once["evaluations"] > run["evaluations"]
    assert once["start_loglik"] == run["start_loglik"]
    resumed = mixed_joint.joint_fit(run, run["s"], max_evaluations=1, draws=100)
    assert resumed["start_loglik"] == pytest.approx(run["loglik"], abs=1e-9)


def test_the_committed_runs_restarted_gained_less_than_the_tolerance_or_ran_out():
    """The restarted runs of the committed fit end on a restart that gained less than
    ``restart_gain``, or on the last restart allowed (then the file says how much it gained)."""
    settings = mixed_joint.json.loads(mixed_joint.JOINT_FILE.read_text())["settings"]
    runs = mixed_joint.load_joint()
    restarted = runs[runs["restarts"] > 0]
    assert len(restarted) == settings["restarted"]
    assert ((restarted["restart_gain"] < settings["restart_gain"])
            | (restarted["restarts"] == settings["max_restarts"])).all()
    assert runs.loc[runs["restarts"] == 0, "restart_gain"].isna().all()


def test_the_likelihood_refuses_a_size_that_is_not_positive(best):
    with pytest.raises(ValueError, match="`s`"):
        mixed_joint.loglik(forensic._x(best), 0.0, int(best["direction"]), draws=10)


def test_no_size_left_gives_empty_held_out_frames(monkeypatch):
    """Where the calibrated test rejects every size, nothing is held out under the set."""
    import pandas as pd

    rejected = pd.DataFrame({"s": [0.01, 0.1], "p_values": 0.001, "p_magnitude": 0.001,
                             "p_all": 0.001, "magnitude_ratio": 1.0})
    monkeypatch.setattr(mixed_joint, "goodness_of_fit", lambda joint, draws, grid=None: rejected)
    out = mixed_joint.judge(mixed_joint.load_joint().iloc[0], draws=50)
    assert out["sizes"]["members"] == [] and out["bands"].empty and out["verdicts"].empty
    assert 0 < out["own"]["p_held_out"] <= 1 and out["own"]["p_fitted"] == 0.001


def test_the_committed_profile_holds_its_sizes_and_reproduces_its_likelihoods():
    """Each profile point sits at its size, below the run it profiles, and its likelihood is the
    code's on the search's realisations."""
    run = mixed_joint.load_joint().iloc[0]
    profile = mixed_joint.load_profile()
    sizes = mixed_joint.json.loads(mixed_joint.JOINT_FILE.read_text())["settings"]["profile_sizes"]
    assert profile["s"].tolist() == sizes
    assert (profile["loglik"] < run["loglik"]).all()
    for _, point in profile.iterrows():
        again = mixed_joint.loglik(forensic._x(point), point["s"], int(point["direction"]))
        assert again["total"] == pytest.approx(point["loglik"], abs=1e-5)


def test_holding_s_fits_the_rig_and_the_pattern_only(best):
    row = mixed_joint.joint_fit(best, 0.05, max_evaluations=30, draws=100, hold_s=True)
    assert row["s"] == pytest.approx(0.05, rel=1e-12)
    assert not np.allclose(forensic._x(row), forensic._x(best))


@pytest.mark.parametrize("label", ["forensic_fit", "mixed_joint"])
def test_a_fitted_rig_is_labelled_with_its_pattern(label):
    """``load_rigs`` and ``load_pattern`` give back the fit: its views, its pattern, its s."""
    from sixpoint.study.simulated import rig as rig_fit
    row = forensic.load_fit().iloc[0] if label == "forensic_fit" else mixed_joint.load_joint().iloc[0]
    exact = forensic.exact_views(forensic._x(row)[:10], int(row["direction"]))
    np.testing.assert_allclose(rig_fit.load_rigs()[label], exact, atol=1e-4)
    fitted = rig_fit.load_pattern(label)
    np.testing.assert_allclose(fitted["pattern"].ravel(), row["pattern"], atol=1e-6)
    assert fitted["independent"] == pytest.approx(row["s"] if label == "mixed_joint" else 0.0,
                                                  abs=1e-6)


def test_a_rig_without_a_pattern_says_so():
    from sixpoint.study.simulated import rig as rig_fit
    with pytest.raises(ValueError, match="without a noise pattern"):
        rig_fit.load_pattern("guess_60cm")
    with pytest.raises(ValueError, match="`label` must be one of"):
        rig_fit.load_pattern("nowhere")


def test_the_joint_fit_in_processes_is_the_same_fit(tmp_path):
    """``workers`` only spreads the runs and the profile's points over processes: the written
    fit is the same, byte for byte."""
    settings = {"starts": 2, "max_evaluations": 3, "draws": 50, "profile_sizes": (0.1,)}
    mixed_joint.write_joint(settings, tmp_path / "one.json")
    mixed_joint.write_joint(settings, tmp_path / "two.json", workers=2)
    assert (tmp_path / "one.json").read_text() == (tmp_path / "two.json").read_text()
    with pytest.raises(ValueError, match="`workers`"):
        mixed_joint.write_joint(settings, tmp_path / "none.json", workers=0)
