"""The crossed search of the noise protocol: the factors, the two-sided Monte Carlo tests, the
calibrated combination, and the committed search table in step with the code."""

import numpy as np
import pandas as pd
import pytest

from sixpoint.study.simulated import protocol as ps
from sixpoint.study.simulated.experiments import exact_views
from sixpoint.study.simulated.rig import load_rigs


def test_every_factor_is_crossed():
    readings = ps.crossed_readings()
    assert len(readings) == np.prod([len(v) for v in ps.FACTORS.values()])
    assert len({r.name for r in readings}) == len(readings)
    for factor, levels in ps.FACTORS.items():
        assert {getattr(r, factor) for r in readings} == set(levels)


def test_reading_checks_its_factors():
    with pytest.raises(ValueError, match="`views` must be one of"):
        ps.Reading(views="partly")


def test_noise_of_a_reading_is_what_its_factors_say():
    rng = np.random.default_rng(0)
    shared = ps.Reading(views="shared", width="width", points="sixth").noise().unit(rng, 20)
    assert np.all(shared == shared[:, :1]) and np.abs(shared).max() <= 0.5
    assert np.all(shared[:, :, :5] == 0)
    independent = ps.Reading(distribution="signs").noise().unit(rng, 20)
    assert np.all(np.abs(independent) == 1) and not np.allclose(independent[:, 0],
                                                                  independent[:, 1])


def test_paper_fingerprints_are_those_of_the_printed_tables():
    from sixpoint.study.paper_tables import load_paper_table
    f = ps.paper_fingerprints()
    printed = load_paper_table(1).set_index("row").loc["sigma/mean", ["alpha", "beta", "gamma"]]
    assert 10 ** f["spread_I"] == pytest.approx(np.exp(np.mean(np.log(printed.astype(float)))),
                                                rel=0.05)
    assert f["linearity_V"] > f["linearity_III_IV"]          # Table V is the least linear
    tables = ps.fingerprints._printed_tables()
    assert tables["two_counts"].tolist() == [3, 1, 3, 1]
    assert tables["noise_unique"].sum(axis=1).tolist() == [0, 4, 0]


def test_two_sided_p_is_two_sided():
    sample = np.arange(1000.0)
    assert ps.two_sided_p(sample, -5.0) == ps.two_sided_p(sample, 1005.0) == 2 / 1001
    assert ps.two_sided_p(sample, 499.5) == 1.0
    # a reading too quiet (every realisation below the paper) is as incompatible as too noisy
    assert ps.two_sided_p(sample - 2000, 0.0) == ps.two_sided_p(sample + 2000, 0.0)


def test_two_sided_p_is_uniform_under_the_null():
    """Drawn from the same distribution as the sample, the paper's p is (nearly) uniform: the
    test rejects at 5 % about 5 % of the time."""
    rng = np.random.default_rng(3)
    p = np.array([ps.two_sided_p(rng.normal(size=199), rng.normal()) for _ in range(2000)])
    assert 0.035 < np.mean(p <= 0.05) < 0.07


def test_combined_p_is_calibrated():
    """The smallest of three p-values is not a p-value; calibrated by the Monte Carlo it is."""
    rng = np.random.default_rng(4)
    combined = []
    for _ in range(400):
        sample = rng.normal(size=(199, 3))
        observed = rng.normal(size=3)
        own = np.column_stack([ps.pvalues._own_two_sided(sample[:, j]) for j in range(3)])
        combined.append(ps.combined_p(own, [ps.two_sided_p(sample[:, j], observed[j])
                                            for j in range(3)]))
    combined = np.array(combined)
    assert 0.025 < np.mean(combined <= 0.05) < 0.08
    raw = [min(ps.two_sided_p(rng.normal(size=199), rng.normal()) for _ in range(3))
           for _ in range(400)]
    assert np.mean(np.array(raw) <= 0.05) > 0.1          # uncalibrated, it rejects too often


def test_noiseless_reading_is_rejected():
    """Too quiet is incompatible: realisations a hundred thousand times quieter than the paper
    put every continuous fingerprint far below the printed one, and the two-sided tests reject
    what the one-sided ones (at least as good as the paper) would accept."""
    from sixpoint.study.simulated.experiments import ground_truth
    sample = ps.simulate(exact_views(), ps.Reading(levels="scaled"), draws=50)
    rng = np.random.default_rng(5)
    for key in ("one", "two", "noise"):
        sample[key] = ground_truth() + 1e-7 * rng.normal(size=sample[key].shape)
    result = ps.judge_reading(sample)
    assert result["p_spread_I"] < 0.05 and result["p_magnitude_III_V"] < 0.05
    assert result["p_agreement_II"] < 0.05 and result["p_selection"] < 0.05


def test_width_and_image_scale_are_one_factor_without_rounding():
    """Nothing rounded, +-k read as the width on an image at half the scale is +-k read as the
    half-width at full scale (the same noise relative to the image): the invariants do not see
    the image's scale, and the common random numbers make the two readings' tests equal."""
    rigs = load_rigs()
    a = ps.search({"in_view": rigs["in_view"]}, [ps.Reading(width="width", fill=0.5)], draws=20)
    b = ps.search({"in_view": rigs["in_view"]}, [ps.Reading(width="half-width", fill=1.0)],
                  draws=20)
    columns = [c for c in a.columns if c.startswith("p_")]
    np.testing.assert_allclose(a[columns].to_numpy(float), b[columns].to_numpy(float))


def test_committed_search_is_in_step():
    """Rows of figures/noise_readings.csv recomputed: the committed table is the code's."""
    table = ps.load_search()
    assert len(table) == len(ps.crossed_readings()) * len(load_rigs())
    rows = table.iloc[[0, 777, 2024, len(table) - 1]]
    again = ps.validate(rows, load_rigs(), draws=ps.SEARCH_DRAWS, rng=ps.SEARCH_SEED)
    expected = pd.read_csv(__import__("io").StringIO(ps.format_search(again)))
    pd.testing.assert_frame_equal(expected.reset_index(drop=True),
                                  rows.reset_index(drop=True), check_dtype=False)


def test_aliases_are_solved_once_and_give_the_same_row(monkeypatch):
    """+-k as the width at image scale 0.5 is +-k/2 as the half-width at 1 (no rounding): one
    solve, the same row; with rounding to whole pixels they differ, and both are solved."""
    import importlib
    search_module = importlib.import_module("sixpoint.study.simulated.protocol.search")
    solved = []
    real = search_module.simulate_many

    def counting(views, readings, *args, **kwargs):
        solved.extend(readings)
        return real(views, readings, *args, **kwargs)

    monkeypatch.setattr(search_module, "simulate_many", counting)
    rigs = {"in_view": load_rigs()["in_view"]}
    readings = [ps.Reading(width="half-width", fill=1.0), ps.Reading(width="width", fill=0.5),
                ps.Reading(width="half-width", fill=1.0, rounding="after"),
                ps.Reading(width="width", fill=0.5, rounding="after")]
    table = ps.search(rigs, readings, draws=10)
    assert len(table) == 4 and len(solved) == 3
    stats = [c for c in table.columns if c.startswith("p_") or c == "magnitude_ratio"]
    assert table.loc[0, stats].tolist() == table.loc[1, stats].tolist()
    direct = ps.search(rigs, [readings[1]], draws=10)       # solved on its own: the same, to rounding
    np.testing.assert_allclose(direct.loc[0, stats].to_numpy(float),
                               table.loc[1, stats].to_numpy(float), rtol=1e-9)
    assert table.loc[2, stats].tolist() != table.loc[3, stats].tolist()


def test_every_p_column_keeps_its_floor_and_the_search_reaches_it():
    """The smallest p of each column on n realisations is its floor: 2 / (n + 1) for the
    two-sided statistics, 1 / (n + 1) for the patterns and the combined p. Every committed p
    is at least its floor, and the 100-realisation search reaches each floor."""
    table = ps.load_search()
    again = ps.load_search(name=ps.confidence.CONFIDENCE_FILE)
    for column in ps.P_FLOORS:
        assert table[column].min() == pytest.approx(ps.p_floor(column, ps.SEARCH_DRAWS), abs=1e-4)
        floors = again["draws"].map(lambda n: ps.p_floor(column, n))
        assert (again[column] >= floors - 1e-4).all(), column
    assert ps.p_floor("p_spread_I", 100) == 2 * ps.p_floor("p_asterisks", 100)
    with pytest.raises(ValueError, match="`column` must be one of"):
        ps.p_floor("p_nothing", 100)
    # a pattern's p is one tail of its likelihood: the paper's pattern least likely of all
    own = np.log(np.linspace(0.1, 0.9, 100))
    assert ps.pvalues._pattern_p(own, -10.0)[0] == pytest.approx(1 / 101)
