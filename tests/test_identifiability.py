"""What the printed numbers identify at the shared fit's optimum (notebook 11's appendix), and
that what is printed of it depends on no tie, no column order and no last bit."""

import json
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from sixpoint.study.report import FIGURES_DIR
from sixpoint.study.simulated.fit import forensic, identifiability as idf


@pytest.fixture(scope="module")
def best():
    return forensic.load_fit().iloc[0]


@pytest.fixture(scope="module")
def table(best):
    return idf.identifiability_table(best)


def test_the_committed_tables_are_the_codes(table, best):
    """The committed files are what the code prints now, digit for digit."""
    committed = (FIGURES_DIR / "fit_identifiability.csv").read_text()
    assert committed == table.set_index(["spectrum", "n"]).round(12).to_csv()
    committed = (FIGURES_DIR / "fit_identifiability_bounds.csv").read_text()
    assert committed == idf.bound_moves(best).set_index("move").round(12).to_csv()


def test_the_parameters_on_a_bound_leave_the_jacobian_and_move_the_fit_one_sided(best):
    """The radius (50 cm) and the three tied steps (13 degrees) are fixed by their bounds; every
    one-sided move off them changes the fitted values (a kink, not a null direction), by more
    for two steps than for one."""
    assert forensic.on_bounds(best) == {"radius_cm": "low", "step_a_deg": "high",
                                        "step_b_deg": "high", "step_c_deg": "high"}
    names = [idf.parameter_names()[i] for i in idf.free_parameters(best)]
    assert not {"radius_cm", *idf._STEPS} & set(names) and len(names) == 18
    moves = idf.bound_moves(best).set_index("move")["largest change per unit"]
    assert (moves > 1e-5).all()
    one, two = moves["step_c_deg down from 13"], moves["step_b_deg, step_c_deg down from 13"]
    assert 3e-4 < one < 5e-4 and 1.5e-3 < two < 2.1e-3


def test_a_common_translation_of_the_pattern_is_the_only_null_direction(best, table):
    jacobian = idf.fitted_jacobian(best)
    names = [idf.parameter_names()[i] for i in idf.free_parameters(best)]
    translation = np.array([1.0 if n.startswith("point") and n.endswith("x") else 0.0
                            for n in names])
    one_point = np.array([1.0 if n == "point 1 x" else 0.0 for n in names])
    scale = np.linalg.norm(jacobian, 2)
    assert np.linalg.norm(jacobian @ translation) < 1e-7 * scale
    assert np.linalg.norm(jacobian @ one_point) > 1e-3 * scale      # the check can fail
    rows = table[table["spectrum"] == "Jacobian of the fitted values"]
    null = rows[rows["singular value"].isna()]
    assert null["direction"].tolist() == ["a common translation of the pattern"] * 2
    # a null space that is not the translation is not called one
    assert idf._null_words(np.eye(len(names))[:2], names) == "not explained"


def test_pinned_means_the_residual_leaves_less_than_one_unit(table):
    rows = table[table["spectrum"] == "Jacobian of the fitted values"].dropna(
        subset=["uncertainty"])
    assert (rows["above level"] == (rows["uncertainty"] < idf.PINNED_WITHIN)).all()
    assert int(rows["above level"].sum()) == 11 and len(rows) == 16


def test_the_noise_floor_counts_a_smooth_series_as_two_and_fresh_draws_as_three():
    """A series d(k) = k a + k^2 b has two singular values above the floor of noise at 4.5e-4;
    fresh draws per level fill all three; Table III's second value lies below the floor."""
    floor = float(np.median(idf.noise_floor(4.5e-4, draws=999)))
    k = np.array([0.5, 1.5, 2.5, 3.5, 4.5, 5.5])[:, None]
    smooth = k * np.array([0.01, -0.02, 0.003]) + k ** 2 * np.array([1e-3, 2e-3, -3e-3])
    fresh = np.random.default_rng(0).normal(0, 0.02, (6, 3))
    for series, rank in ((smooth, 2), (fresh, 3)):
        assert int(np.sum(np.linalg.svd(series, compute_uv=False) > floor)) == rank
    assert idf.printed_rank(3)["singular value"].iloc[1] < floor < \
        idf.printed_rank(4)["singular value"].iloc[1]


def test_tied_components_are_all_listed_in_one_order():
    """Notebook 11's direction 13 listed one of three steps with equal components, picked by the
    last bits: every tied component is listed, in the parameters' order, whatever the order of
    the columns."""
    names = ["point 5 y", "point 6 x", "step_a_deg", "step_b_deg", "step_c_deg", "point 1 x"]
    vector = np.array([0.47, -0.37, 0.33, 0.33, 0.33, 0.1])
    words = idf.direction_words(vector, names)
    assert words == ("point 5 y +0.47, point 6 x -0.37, step_a_deg +0.33, step_b_deg +0.33, "
                     "step_c_deg +0.33")
    rng = np.random.default_rng(0)
    for _ in range(5):
        order = rng.permutation(len(names))
        assert idf.direction_words(-vector[order], [names[j] for j in order]) == words
    # a component that only nearly ties, differing in the third decimal, is listed too
    assert "step_c_deg" in idf.direction_words(vector + [0, 0, 0, 0, -0.004, 0], names)


def test_the_jacobian_rows_do_not_depend_on_the_order_of_the_columns(best):
    jacobian = idf.fitted_jacobian(best)
    names = [idf.parameter_names()[i] for i in idf.free_parameters(best)]
    rms = forensic.fit_summary(best)["rms_residual"]
    rows = pd.DataFrame(idf.jacobian_rows(jacobian, names, rms))
    order = np.random.default_rng(1).permutation(len(names))
    moved = pd.DataFrame(idf.jacobian_rows(jacobian[:, order], [names[j] for j in order], rms))
    pd.testing.assert_frame_equal(rows, moved)


def _nudged(best, ulps=4):
    """``best`` with every rig parameter and pattern offset moved by ``ulps`` units in the last
    place, alternately up and down."""
    row = best.copy()
    for j, name in enumerate(forensic.PARAMETERS):
        value = float(row[name])
        for _ in range(ulps):
            value = np.nextafter(value, np.inf if j % 2 else -np.inf)
        row[name] = value
    pattern = np.asarray(row["pattern"], float)
    for _ in range(ulps):
        pattern = np.nextafter(pattern, np.where(np.arange(12) % 2, np.inf, -np.inf))
    row["pattern"] = list(pattern)
    return row


def test_the_printed_tables_do_not_move_with_the_last_bits(best, table):
    """The fit moved by a few ulps prints the same tables: nothing printed rests on a tie."""
    nudged = _nudged(best)
    assert not np.array_equal(forensic._x(nudged), forensic._x(best))
    pd.testing.assert_frame_equal(idf.identifiability_table(nudged), table)
    pd.testing.assert_frame_equal(idf.bound_moves(nudged), idf.bound_moves(best))
    pd.testing.assert_frame_equal(forensic.held_out_verdicts(nudged, draws=199),
                                  forensic.held_out_verdicts(best, draws=199))


_PRINT = """
import sys
from sixpoint.study.simulated.fit import forensic, identifiability as idf
best = forensic.load_fit().iloc[0]
sys.stdout.write(idf.identifiability_table(best).to_csv() + idf.bound_moves(best).to_csv()
                 + forensic.held_out_verdicts(best, draws=199).to_csv())
"""


def _x86_v3():
    from numpy._core._multiarray_umath import __cpu_features__
    return bool(__cpu_features__.get("X86_V3"))


@pytest.mark.skipif(not _x86_v3(), reason="numpy runs its baseline loops only here")
def test_the_printed_tables_are_the_same_under_numpys_baseline_loops():
    """numpy's X86_V3 (AVX2) loops and its baseline loops print the same tables; under the old
    listing of the three largest components, direction 13 named a different step under each."""
    runs = []
    for disabled in ("", "X86_V3 X86_V4 AVX512_ICL AVX512_SPR"):
        env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": disabled}
        done = subprocess.run([sys.executable, "-c", _PRINT], env=env, capture_output=True,
                              text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        runs.append(done.stdout)
    check = subprocess.run([sys.executable, "-c", "import numpy, json; from numpy._core."
                            "_multiarray_umath import __cpu_features__ as f; "
                            "print(json.dumps(f['X86_V3']))"],
                           env={**os.environ, "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4"},
                           capture_output=True, text=True, timeout=60)
    assert json.loads(check.stdout) is False                        # the loops did change
    assert runs[0] == runs[1]
