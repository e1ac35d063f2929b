"""Every printed entry of Tables I-V beside the plain reading's band, the set's bands and the fit
(sixpoint.study.simulated.entries)."""

import numpy as np
import pandas as pd
import pytest

from sixpoint.study.paper_tables import ground_truth, load_paper_table
from sixpoint.study.simulated import entries
from sixpoint.study.simulated.protocol import Reading, entry_bands, simulate, views_at
from sixpoint.study.simulated.rig import load_rigs

SHARED = Reading("uniform", "half-width", "shared", "scaled", "none", "all", 1.0)
FEW = [("scan_best", SHARED), ("forensic_fit", SHARED)]


@pytest.fixture(scope="module")
def table():
    return entries.printed_entries(draws=200, members=FEW)


def test_every_printed_entry_has_a_row():
    printed = entries.printed_values()
    for number, name in ((1, "I"), (3, "III"), (4, "IV"), (5, "V")):
        paper = load_paper_table(number)
        mine = printed[printed["table"] == name]
        columns = ["alpha", "d1", "beta", "d2", "gamma", "d3"]
        expected = paper.iloc[:7 if number == 1 else 6][columns].astype(float).to_numpy().ravel()
        assert np.allclose(mine["printed"].to_numpy()[:expected.size], expected)
    one = printed[printed["table"] == "I"].set_index(["row", "column"])["printed"]
    assert one[("sigma", "beta")] == 0.0090 and one[("sigma/mean", "gamma")] == 0.013
    assert one[("mean", "alpha")] == 0.519924
    two = printed[printed["table"] == "II"]
    assert sorted(two["printed"]) == sorted(load_paper_table(2)[["alpha", "beta", "gamma"]]
                                            .astype(float).to_numpy().ravel())
    assert two["root"].value_counts().to_dict() == {"true": 12, "spurious 1": 6,
                                                    "spurious 2": 6}


def test_simulate_keeps_every_root_of_table_two():
    views = views_at(load_rigs()["guess_60cm"], "guess_60cm", 1.0)
    sample = simulate(views, entries.PLAIN, draws=30)
    roots = sample["two_roots"]
    assert roots.shape == (30, 4, 3, 3)
    counts = np.isfinite(roots[..., 0]).sum(axis=-1)
    assert np.array_equal(counts, sample["two_counts"])
    distance = np.linalg.norm(roots - ground_truth(), axis=-1)
    best = np.nanargmin(np.where(np.isnan(distance), np.inf, distance), axis=-1)
    closest = np.take_along_axis(roots, best[..., None, None], axis=2)[:, :, 0]
    assert np.allclose(closest, sample["two"], equal_nan=True)


def test_value_bands_are_entry_bands():
    """The alpha, beta, gamma rows band the same realisations as protocol.entry_bands."""
    rigs = load_rigs()
    mine = entries.reading_bands(rigs["scan_best"], "scan_best", SHARED, draws=200, rng=5)
    theirs = entry_bands(rigs["scan_best"], "scan_best", SHARED, draws=200, rng=5)
    values = mine[mine["column"].isin(["alpha", "beta", "gamma"])
                  & mine["root"].isin(["", "true"])
                  & ~mine["row"].isin(["mean", "sigma", "sigma/mean"])]
    assert len(values) == len(theirs)
    width = theirs["high"] - theirs["low"]
    unit = 10.0 ** (np.floor(np.log10(width)) - 1)
    assert np.all(np.abs(values["low"].to_numpy() - theirs["low"].to_numpy()) <= unit * 0.51)
    assert np.all(np.abs(values["high"].to_numpy() - theirs["high"].to_numpy()) <= unit * 0.51)


def test_derived_rows_follow_the_paper_definitions():
    """Table I's d from the mean of the seven, sigma with ddof 1; Tables III-V's d from the
    truth: on the printed values themselves, the derived rows give the printed ones (the
    printed sigma/mean is the printed, rounded sigma over the mean: within 2 %)."""
    one = load_paper_table(1).iloc[:7][["alpha", "beta", "gamma"]].astype(float).to_numpy()
    noise = np.stack([load_paper_table(n)[["alpha", "beta", "gamma"]].to_numpy(float)
                      for n in (3, 4, 5)])
    derived = entries._derived(one, noise, ground_truth())
    printed = entries.printed_values().set_index(["table", "row", "column"])
    for j, name in enumerate(("alpha", "beta", "gamma")):
        for row in ("mean", "sigma", "sigma/mean"):
            p = printed.loc[("I", row, name)]
            slack = 0.02 * p["printed"] if row == "sigma/mean" else 0.0
            assert abs(derived[row][j] - p["printed"]) <= p["half_unit"] * 1.01 + slack
    d = printed.loc[("III", "+-2.5", "d3")]
    assert abs(derived["noise_d"][0, 2, 2] - d["printed"]) <= d["half_unit"]


def test_columns_vocabulary_and_counts(table):
    assert table.columns.tolist() == list(entries.COLUMNS)
    assert table.groupby("table", sort=False).size().to_dict() == {
        "I": 51, "II": 24, "III": 36, "IV": 36, "V": 36}
    assert set(table["verdict"]) <= set(entries.VERDICTS)
    assert set(table["fit_role"]) <= {"fitted", "predicted", ""}
    assert set(table.loc[table["table"].isin(["III", "IV"]), "fit_role"]) == {"fitted"}
    assert set(table.loc[table["table"] == "V", "fit_role"]) == {"predicted"}
    assert table["set_inside"].str.fullmatch(r"\d+ of 2").all()
    inside = (table["plain_low"] <= table["printed"]) & (table["printed"] <= table["plain_high"])
    assert (inside == table["verdict"].isin(["inside both", "inside the plain band only"])).all()
    assert (table["set_low"] <= table["set_high"]).all()


def test_same_seed_same_table(table):
    again = entries.printed_entries(draws=200, members=FEW)
    pd.testing.assert_frame_equal(table, again)


def test_summary_counts(table):
    summary = entries.entries_summary(table)
    assert summary["table"].tolist() == ["I", "II", "III", "IV", "V"]
    five = summary.set_index("table").loc["V"]
    assert five["fit: fitted, within the printed rounding"] == "-"
    n = int((table["table"] == "V").sum())
    assert five["fit: predicted, within its agreement rule"].endswith(f"of {n}")


def test_verdict_words_are_the_documented_ones():
    assert entries._verdict(True, 0) == "inside the plain band only"
    assert entries._verdict(False, 3) == "inside the set only"
    assert {entries._verdict(p, k) for p in (True, False) for k in (0, 1)} == set(entries.VERDICTS)


def test_fit_values_are_the_fits_own_predictions():
    """The committed rig and pattern give the values the fit itself predicts."""
    from sixpoint.study.simulated.fit import forensic
    best = forensic.load_fit().iloc[0]
    theirs = forensic.predictions(best)
    mine = entries.fit_values()
    values = mine[mine["column"].isin(["alpha", "beta", "gamma"])
                  & ~mine["row"].isin(["mean", "sigma", "sigma/mean"])]
    for (table, row, column, root), fit in zip(
            values[["table", "row", "column", "root"]].itertuples(index=False), values["fit"]):
        rank = {"": 1, "true": 1}.get(root)
        pick = theirs[(theirs["table"] == table) & (theirs["row"] == row)
                      & (theirs["invariant"] == column)]
        if rank is None:
            continue                                          # spurious: matched differently
        assert abs(pick[pick["root"] == rank]["predicted"].iloc[0] - fit) < 1e-5
    summary = forensic.fit_summary(best, theirs)
    assert abs(entries.fit_tolerance(mine) - summary["largest_residual"]) < 1e-5


def test_the_figure_renders_every_entry(table):
    import matplotlib
    matplotlib.use("Agg")
    from sixpoint.study.simulated.plots import plot_printed_entries
    figure = plot_printed_entries(table)
    axes = figure.axes
    assert [ax.get_title() for ax in axes] == ["Table I (51 entries)", "Table II (24 entries)",
                                               "Table III (36 entries)", "Table IV (36 entries)",
                                               "Table V (36 entries)"]
    assert sum(len(ax.get_yticklabels()) for ax in axes) == len(table)
    figure.canvas.draw()
    names = [t.get_text() for t in figure.legends[0].get_texts()]
    assert "shared fit, fitted" in names and "shared fit, predicted" in names
