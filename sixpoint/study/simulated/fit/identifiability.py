"""What the printed numbers can identify, measured at the shared fit's optimum; no model is fitted.

Three measurements are set side by side.

- :func:`bound_moves`: the rig parameters on a bound of the text (:func:`.forensic.on_bounds`)
  are fixed by it, not by the printed numbers.  Each is moved into the allowed region, one side
  only, and the change of the fitted values is measured.  The three steps are sorted
  (:func:`.rig.interval_steps`), so where they tie on their bound the allowed moves are the
  smallest step alone, the two smaller together and all three together: a kink, not a flat
  direction, and no central difference applies.
- :func:`jacobian_spectrum`: the Jacobian of the 51 fitted values with respect to the other
  parameters, in their own units (cm, degrees, px), by central differences.  Along singular
  direction i the fit's rms residual leaves an uncertainty ``rms / s_i`` (the first-order
  standard error of least squares under independent errors of that size).  A direction is
  *pinned* when that uncertainty is below :data:`PINNED_WITHIN` (one cm, degree or pixel).  A
  direction whose singular value is below :data:`RANK_TOLERANCE` of the largest changes no
  fitted value (rounding); each is named by what it is.
- :func:`printed_rank`: the printed deviations from the truth of one of Tables III, IV and V,
  a 6 levels x 3 invariants matrix.  Its singular values are compared with the noise floor
  (:func:`noise_floor`): the median largest singular value of a 6 x 3 matrix of independent
  normal noise at the fit's rms residual.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...paper_tables import NOISE_LEVELS, ground_truth, load_paper_table
from ...report import significant
from . import forensic

__all__ = ["STEP", "RANK_TOLERANCE", "PINNED_WITHIN", "NOISE_DRAWS", "UNITS",
           "parameter_names", "parameter_scale", "free_parameters", "fitted_jacobian",
           "jacobian_spectrum", "jacobian_rows", "direction_words", "bound_moves", "null_directions",
           "noise_floor", "printed_rank", "identifiability_table", "identifiability_summary",
           "plot_spectra"]

#: The differences' step, as a share of each rig parameter's text-bound width, in px for an
#: offset of the pattern.
STEP = 1e-5
#: A singular value below this share of the largest is rounding: the spectrum has a gap there
#: (the smallest value above it is about 6e-5 of the largest, those below it about 5e-9).
RANK_TOLERANCE = 1e-7
#: A direction is pinned when the fit's rms residual leaves it an uncertainty below this, in
#: the parameters' own units (1 cm, 1 degree, 1 px per unit of k).
PINNED_WITHIN = 1.0
#: Draws of independent noise behind :func:`noise_floor`.
NOISE_DRAWS = 9999
#: Each parameter's unit (the rig's, :data:`.forensic.PARAMETERS`, then the pattern's offsets).
UNITS = ("cm", "cm", "cm", "cm", "degree", "degree", "degree", "degree", "degree", "degree") \
    + ("px",) * 12
_NAMES = ("alpha", "beta", "gamma")
_STEPS = ("step_a_deg", "step_b_deg", "step_c_deg")
_JACOBIAN = "Jacobian of the fitted values"


def parameter_names() -> list:
    """The 22 parameters: the rig's (:data:`.forensic.PARAMETERS`), then the pattern's offsets.

    Examples
    --------
    >>> names = parameter_names()
    >>> len(names), names[10], names[-1]
    (22, 'point 1 x', 'point 6 y')
    """
    return list(forensic.PARAMETERS) + [f"point {i // 2 + 1} {'xy'[i % 2]}" for i in range(12)]


def parameter_scale() -> np.ndarray:
    """The differences' scale of each parameter (22,): a rig parameter's text-bound width, one
    pixel for an offset of the pattern.

    Examples
    --------
    >>> scale = parameter_scale()
    >>> scale.shape, float(scale[-1])
    ((22,), 1.0)
    """
    return np.r_[forensic._HIGH - forensic._LOW, np.ones(12)]


def free_parameters(best) -> list:
    """Indices of the parameters of ``best`` that sit on no bound of the text (the others are
    fixed by their bound, :func:`bound_moves`).

    Examples
    --------
    >>> [parameter_names()[i] for i in free_parameters(forensic.load_fit().iloc[0])][:4]
    ['target_x_cm', 'target_y_cm', 'target_z_cm', 'tilt_deg']
    """
    fixed = forensic.on_bounds(best)
    return [i for i, name in enumerate(parameter_names()) if name not in fixed]


def _values(best):
    x, direction = forensic._x(best), int(best["direction"])
    return x, (lambda points: forensic.residuals(points, direction)[..., :51] * forensic._UNIT)


def fitted_jacobian(best, step=STEP) -> np.ndarray:
    """The Jacobian (51, F) of the fitted values with respect to the F free parameters of
    ``best`` (:func:`free_parameters`), each in its own unit (:data:`UNITS`), by central
    differences.

    Examples
    --------
    >>> fitted_jacobian(forensic.load_fit().iloc[0]).shape
    (51, 18)
    """
    x, values = _values(best)
    free = free_parameters(best)
    h = step * parameter_scale()[free]
    moves = np.zeros((len(free), x.size))
    moves[np.arange(len(free)), free] = h
    found = values(np.vstack([x + moves, x - moves]))
    return ((found[:len(free)] - found[len(free):]) / (2 * h[:, None])).T


def jacobian_spectrum(best, step=STEP):
    """The singular values (F,) of :func:`fitted_jacobian` (value per unit of parameter) and the
    right singular vectors (F, F), rows in the same order.

    Examples
    --------
    >>> values, directions = jacobian_spectrum(forensic.load_fit().iloc[0])
    >>> int(np.sum(values > RANK_TOLERANCE * values[0])), directions.shape
    (16, (18, 18))
    """
    _, values, directions = np.linalg.svd(fitted_jacobian(best, step))
    return values, directions


def direction_words(vector, names, largest=3) -> str:
    """The parameters that weigh most in a unit ``vector`` (F,) over ``names`` (F,), in words.

    Components are rounded to two decimals first; every component whose rounded size equals
    that of the ``largest``-th is listed too, so that a tie is never broken by the last bits.
    Equal sizes are listed in the order of :func:`parameter_names` (other names by name).  The sign of the vector
    (which a singular value decomposition leaves free) makes the first listed component
    positive.

    Examples
    --------
    >>> direction_words(np.array([0.1, -0.6, 0.33, 0.33, 0.33]), list("abcde"))
    'b +0.60, c -0.33, d -0.33, e -0.33'
    >>> direction_words(np.array([0.1, -0.6, 0.33, 0.33, 0.33])[::-1], list("edcba"))
    'b +0.60, c -0.33, d -0.33, e -0.33'
    """
    vector = np.asarray(vector, float)
    if vector.shape != (len(names),):
        raise ValueError(f"`vector` must have shape ({len(names)},), got {vector.shape}")
    canonical = parameter_names()
    rank = [canonical.index(n) if n in canonical else len(canonical) for n in names]
    size = np.round(np.abs(vector), 2)
    order = sorted(range(len(names)), key=lambda j: (-size[j], rank[j], names[j]))
    cut = size[order[min(largest, len(names)) - 1]]
    listed = [j for j in order if size[j] >= cut]
    sign = 1.0 if vector[listed[0]] > 0 else -1.0
    return ", ".join(f"{names[j]} {sign * vector[j]:+.2f}" for j in listed)


def _one_sided(values, x, move, h):
    """The one-sided derivative along ``move`` (second order, from ``x`` inward)."""
    return (-3 * values(x) + 4 * values(x + h * move) - values(x + 2 * h * move)) / (2 * h)


def bound_moves(best, step=STEP) -> pd.DataFrame:
    """Each parameter of ``best`` on a bound of the text moved inward, one side only: the
    largest change of a fitted value per unit moved (a one-sided derivative, the rest held).
    Steps tied on their bound move as the sorting allows: the innermost alone, then two, then
    all the tied ones together.  None of these changes is zero: a kink, not a null direction.

    Examples
    --------
    >>> table = bound_moves(forensic.load_fit().iloc[0])
    >>> table["move"].tolist()
    ['radius_cm up from 50', 'step_c_deg down from 13', 'step_b_deg, step_c_deg down from 13', 'step_a_deg, step_b_deg, step_c_deg down from 13']
    """
    x, values = _values(best)
    names = parameter_names()
    fixed = forensic.on_bounds(best)
    widths = parameter_scale()
    moves = []
    for name, side in fixed.items():
        if name in _STEPS:
            continue
        i = names.index(name)
        moves.append(([name], side, np.eye(x.size)[i] * (1.0 if side == "low" else -1.0)))
    for side in ("high", "low"):
        tied = [s for s in _STEPS if fixed.get(s) == side]
        # sorted steps: those on the upper bound are the largest, those on the lower the smallest;
        # a move keeps the order by moving the innermost j of them together
        ordered = tied[::-1] if side == "high" else tied
        for j in range(1, len(tied) + 1):
            group = sorted(ordered[:j], key=_STEPS.index)
            move = np.zeros(x.size)
            move[[names.index(s) for s in group]] = -1.0 if side == "high" else 1.0
            moves.append((group, side, move))
    rows = []
    for group, side, move in moves:
        i = names.index(group[0])
        bound = (forensic._LOW if side == "low" else forensic._HIGH)[i]
        change = float(np.max(np.abs(_one_sided(values, x, move, step * widths[i]))))
        rows.append({"move": f"{', '.join(group)} {'up' if side == 'low' else 'down'} from "
                             f"{bound:g}",
                     "bound": f"{'lower' if side == 'low' else 'upper'}, {bound:g} "
                              f"{UNITS[i] + 's' if UNITS[i] == 'degree' else UNITS[i]}",
                     "largest change per unit": float(significant(change)),
                     "unit": UNITS[i]})
    return pd.DataFrame.from_records(rows)


def null_directions(best, shift_px=1.0) -> pd.DataFrame:
    """The pattern moved as a whole, beside one point moved alone, with the largest change each
    makes to a fitted value (in the value's own units) when moved by ``shift_px``.

    A common translation of the pattern moves all six points of every view alike.  That is a
    translation of each image, which keeps every projective invariant, so it changes nothing.

    Examples
    --------
    >>> table = null_directions(forensic.load_fit().iloc[0])
    >>> float(table.loc["pattern moved by 1 px in x", "largest change"])
    0.0
    >>> bool(table.loc["point 1 alone moved by 1 px in x", "largest change"] > 1e-3)
    True
    """
    x, values = _values(best)
    moves = {"pattern moved by 1 px in x": np.r_[np.zeros(10), np.tile([1.0, 0.0], 6)],
             "pattern moved by 1 px in y": np.r_[np.zeros(10), np.tile([0.0, 1.0], 6)],
             "point 1 alone moved by 1 px in x": np.eye(22)[10]}
    base = values(x)
    change = {name: float(np.max(np.abs(values(x + shift_px * move) - base)))
              for name, move in moves.items()}
    # changes below 1e-12 are rounding: shown as 0, the rest to two significant digits
    return pd.DataFrame({"largest change": {n: float(significant(c)) if c > 1e-12 else 0.0
                                            for n, c in change.items()}})


def noise_floor(rms, draws=NOISE_DRAWS, rng=0) -> np.ndarray:
    """The largest singular value (draws,) of each of ``draws`` 6 levels x 3 invariants matrices
    of independent normal noise of standard deviation ``rms``: what a series carrying no signal
    reaches at that level.

    Examples
    --------
    >>> floor = noise_floor(4.5e-4, draws=999)
    >>> floor.shape, 1e-3 < float(np.median(floor)) < 2e-3
    ((999,), True)
    """
    if not rms > 0:
        raise ValueError(f"`rms` must be positive, got {rms}")
    if int(draws) < 1:
        raise ValueError(f"`draws` must be at least 1, got {draws}")
    noise = np.random.default_rng(rng).normal(0.0, rms, (int(draws), len(NOISE_LEVELS), 3))
    return np.linalg.svd(noise, compute_uv=False)[:, 0]


def printed_rank(number: int) -> pd.DataFrame:
    """The singular values (3,) of Table ``number``'s printed deviations from the truth, a
    6 levels x 3 invariants matrix.

    Examples
    --------
    >>> values = printed_rank(3)["singular value"]
    >>> len(values), bool(values.is_monotonic_decreasing)
    (3, True)
    """
    printed = load_paper_table(number)[list(_NAMES)].astype(float).to_numpy()
    if len(printed) != len(NOISE_LEVELS):
        raise ValueError(f"`number` {number} is not a table of the {len(NOISE_LEVELS)} levels")
    values = np.linalg.svd(printed - ground_truth(), compute_uv=False)
    return pd.DataFrame({"singular value": values}, index=pd.RangeIndex(1, 4, name="n"))


def _null_words(null, names):
    """Words for the null space spanned by the rows of ``null`` (m, F): what it holds, never a
    basis vector of it (a basis inside a degenerate space is not determined)."""
    pattern = [j for j, n in enumerate(names) if n.startswith("point ")]
    translation = np.zeros((2, len(names)))
    for j in pattern:
        translation[0 if names[j].endswith("x") else 1, j] = 1.0
    if len(null) != 2 or not np.all(np.any(translation, axis=1)):
        return "not explained"
    translation /= np.linalg.norm(translation, axis=1, keepdims=True)
    inside = np.linalg.norm(null @ translation.T, axis=0)         # each translation's share
    if np.all(inside > 0.99):
        return "a common translation of the pattern"
    return "not explained"


def jacobian_rows(jacobian, names, rms) -> list:
    """The Jacobian's rows of :func:`identifiability_table` from a Jacobian (51, F) over
    parameters ``names`` (F,) and the fit's rms residual: what is printed depends on neither
    the order of the columns nor a choice inside a degenerate space.

    Examples
    --------
    >>> names = ["point 1 x", "point 2 x", "point 3 x", "point 4 x"]
    >>> rows = jacobian_rows(np.diag([3.0, 1e-3, 1e-4, 0.0]), names, 6e-4)
    >>> [(r["uncertainty"], r["above level"]) for r in rows]
    [(0.0002, True), (0.6, True), (6.0, False), (nan, False)]
    >>> rows[-1]["direction"]
    'not explained'
    """
    jacobian = np.asarray(jacobian, float)
    if jacobian.ndim != 2 or jacobian.shape[1] != len(names):
        raise ValueError(f"`jacobian` must have shape (M, {len(names)}), got {jacobian.shape}")
    _, values, directions = np.linalg.svd(jacobian, full_matrices=False)
    level = rms / PINNED_WITHIN
    rounding = values <= RANK_TOLERANCE * values[0]
    null = _null_words(directions[rounding], names)
    records = []
    for n, (value, vector, zero) in enumerate(zip(values, directions, rounding), start=1):
        records.append({"spectrum": _JACOBIAN, "n": n,
                        "singular value": np.nan if zero else float(significant(value)),
                        "level": float(significant(level)), "above level": bool(value > level),
                        "uncertainty": np.nan if zero else float(significant(rms / value)),
                        "direction": null if zero else direction_words(vector, names),
                        "p noise": np.nan})
    return records


def identifiability_table(best, draws=NOISE_DRAWS, rng=0) -> pd.DataFrame:
    """One row per singular value: the Jacobian's over the free parameters (value per unit of
    parameter, with the uncertainty ``rms / s`` the fit's rms residual leaves along it and the
    parameters that weigh most) and the 3 of each of Tables III, IV and V.  ``level`` is the
    fit's rms residual over :data:`PINNED_WITHIN` for the Jacobian (``above level``: pinned) and
    the noise floor's median for a printed series, ``p noise`` the share of noise draws whose
    largest singular value reaches the value, (r + 1) / (draws + 1).  Directions below
    :data:`RANK_TOLERANCE` are rounding: no value, and words for the space they span.

    Examples
    --------
    >>> table = identifiability_table(forensic.load_fit().iloc[0], draws=999)
    >>> table.groupby("spectrum")["above level"].sum().to_dict()
    {'Jacobian of the fitted values': 11, 'Table III': 1, 'Table IV': 2, 'Table V': 3}
    """
    names = [parameter_names()[i] for i in free_parameters(best)]
    rms = forensic.fit_summary(best)["rms_residual"]
    records = jacobian_rows(fitted_jacobian(best), names, rms)
    floor = noise_floor(rms, draws, rng)
    for number, table in ((3, "Table III"), (4, "Table IV"), (5, "Table V")):
        for n, value in printed_rank(number)["singular value"].items():
            records.append({"spectrum": table, "n": n,
                            "singular value": float(significant(value)),
                            "level": float(significant(np.median(floor))),
                            "above level": bool(value > np.median(floor)),
                            "uncertainty": np.nan, "direction": "",
                            "p noise": (int(np.sum(floor >= value)) + 1) / (len(floor) + 1)})
    return pd.DataFrame.from_records(records)


def identifiability_summary(best, table=None, moves=None) -> dict:
    """The counts the appendix states: parameters, those fixed by a bound, the free ones, the
    null directions, the directions pinned within :data:`PINNED_WITHIN` and the largest
    uncertainty left, the fit's rms residual, the noise floor and each printed series' number
    of singular values above it, and how far the points leave the image.

    Examples
    --------
    >>> summary = identifiability_summary(forensic.load_fit().iloc[0])
    >>> summary["fixed by a bound"], summary["pinned directions"], summary["Table III above the noise"]
    (4, 11, 1)
    """
    table = identifiability_table(best) if table is None else table
    moves = bound_moves(best) if moves is None else moves
    jacobian = table[table["spectrum"] == _JACOBIAN]
    moving = jacobian[jacobian["singular value"].notna()]
    fixed = forensic.on_bounds(best)
    counts = {"parameters": len(parameter_names()),
              "fixed by a bound": len(fixed),
              "on a bound": forensic._bounds_words(fixed),
              "free parameters": len(jacobian),
              "null directions": int(jacobian["singular value"].isna().sum()),
              "null directions are": "; ".join(jacobian.loc[jacobian["singular value"].isna(),
                                                            "direction"].unique()),
              "directions that move the fitted values": len(moving),
              "pinned directions": int(moving["above level"].sum()),
              "pinned within": f"{PINNED_WITHIN:g} cm, degree or px",
              "largest uncertainty": _two(moving["uncertainty"].max()),
              "fit's rms residual": _two(forensic.fit_summary(best)["rms_residual"]),
              "noise floor": _two(table[table["spectrum"] == "Table III"]["level"].iloc[0])}
    for move, change in zip(moves["move"], moves["largest change per unit"]):
        counts[f"{move}: largest change per unit"] = _two(change)
    for name in ("Table III", "Table IV", "Table V"):
        counts[f"{name} above the noise"] = int(table[table["spectrum"] == name]
                                                ["above level"].sum())
    checked = forensic.what_was_checked(best)
    counts["largest pixel coordinate"] = float(significant(checked["largest pixel coordinate"], 4))
    counts["image width px"] = forensic._IMAGE_PX
    return counts


def _two(value):
    """``value`` to two significant digits, as the float that prints them."""
    return float(f"{float(value):.2g}")


def plot_spectra(table, moves=None):
    """The appendix's figure: left, the uncertainty the fit's rms residual leaves along each
    direction of the free parameters, with the line below which a direction is pinned (the
    null directions have none and are not drawn); right, each printed series' singular values
    with the noise floor.  Titles give the counts the table holds.

    ``table``: :func:`identifiability_table`; ``moves``: :func:`bound_moves` (its parameters
    are named in the left title).

    Examples
    --------
    >>> import pandas as pd
    >>> table = pd.DataFrame({"spectrum": [_JACOBIAN] * 3 + ["Table III"], "n": [1, 2, 3, 1],
    ...                       "singular value": [1.0, 1e-4, float("nan"), 0.07],
    ...                       "level": [4.5e-4, 4.5e-4, 4.5e-4, 1.5e-3],
    ...                       "above level": [True, False, False, True],
    ...                       "uncertainty": [4.5e-4, 4.5, float("nan"), float("nan")]})
    >>> figure = plot_spectra(table)
    >>> [ax.get_yscale() for ax in figure.axes], figure.axes[0].get_title()
    (['log', 'log'], '3 free parameters: 1 of 2 directions pinned, 1 null')
    """
    import matplotlib.pyplot as plt

    figure, (left, right) = plt.subplots(1, 2, figsize=(10, 3.6))
    jacobian = table[table["spectrum"] == _JACOBIAN]
    moving = jacobian[jacobian["uncertainty"].notna()]
    pinned = moving[moving["above level"].astype(bool)]
    loose = moving[~moving["above level"].astype(bool)]
    left.semilogy(pinned["n"], pinned["uncertainty"], "o", markersize=4,
                  label=f"pinned (below {PINNED_WITHIN:g} cm, degree or px)")
    left.semilogy(loose["n"], loose["uncertainty"], "o", markersize=4, mfc="none",
                  color="tab:red", label="not pinned")
    left.axhline(PINNED_WITHIN, color="grey", lw=0.8, ls="--")
    left.set_xlabel("direction (largest singular value first)")
    left.set_ylabel("uncertainty left by the rms residual")
    fixed = ("" if moves is None or not len(moves) else
             f" (and {len(parameter_names()) - len(jacobian)} fixed by a bound)")
    left.set_title(_free_title(jacobian) + fixed, fontsize=9)
    left.legend(fontsize=7)
    floor = None
    for name, series in table[table["spectrum"] != _JACOBIAN].groupby("spectrum"):
        above = int(series["above level"].astype(bool).sum())
        right.semilogy(series["n"], series["singular value"], "o-", markersize=4,
                       label=f"{name}: {above} above")
        floor = float(series["level"].iloc[0])
    if floor is not None:
        right.axhline(floor, color="grey", lw=0.8, ls="--",
                      label="noise at the fit's rms (median largest)")
    right.set_xticks([1, 2, 3])
    right.set_xlabel("singular value number")
    right.set_ylabel("singular value")
    right.set_title("Printed deviations, 6 levels x 3 invariants", fontsize=9)
    right.legend(fontsize=7)
    figure.tight_layout()
    return figure


def _free_title(jacobian):
    """The left panel's title: the free parameters, the directions pinned, the null ones."""
    moving = jacobian["uncertainty"].notna()
    pinned = int((jacobian["above level"].astype(bool) & moving).sum())
    return (f"{len(jacobian)} free parameters: {pinned} of {int(moving.sum())} directions "
            f"pinned, {int((~moving).sum())} null")
