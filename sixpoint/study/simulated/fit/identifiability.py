"""What the printed numbers can identify, measured at the shared fit's optimum; no model is fitted.

Two counts are set side by side.

- :func:`jacobian_spectrum`: the Jacobian of the 51 fitted residuals with respect to the fit's 22
  parameters (the rig's 10, the pattern's 12), by central differences in scaled parameters.
  Its singular values, divided by the largest, say how many parameter directions the fitted
  values pin down.  A direction whose singular value is below :data:`RANK_TOLERANCE` changes no
  fitted value to first order.
- :func:`printed_rank`: the printed deviations from the truth of one of Tables III, IV and V,
  a 6 levels x 3 invariants matrix.  Its singular values above the fit's rms residual say how
  many independent numbers the series carries at the level the fit reaches.

The parameters are scaled so that the numbers compare: each rig parameter in units of the width
of its text bound (:data:`.forensic.TEXT_BOUNDS`), each pattern offset in pixels.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...paper_tables import NOISE_LEVELS, ground_truth, load_paper_table
from ...report import significant
from . import forensic

__all__ = ["STEP", "RANK_TOLERANCE", "parameter_names", "parameter_scale", "fitted_jacobian",
           "jacobian_spectrum", "null_directions", "printed_rank", "identifiability_table",
           "identifiability_summary"]

#: The central differences' step, in scaled parameters.
STEP = 1e-5
#: A singular value below this share of the largest counts as zero.  The spectrum has a gap
#: there: the smallest value above it is about 1e-5, the largest below it about 1e-9, and the
#: values below it shrink as :data:`STEP` grows (rounding, not signal).
RANK_TOLERANCE = 1e-7
_NAMES = ("alpha", "beta", "gamma")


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
    """The unit of each parameter (22,): a rig parameter's text-bound width, one pixel for an
    offset of the pattern.

    Examples
    --------
    >>> scale = parameter_scale()
    >>> scale.shape, float(scale[-1])
    ((22,), 1.0)
    """
    return np.r_[forensic._HIGH - forensic._LOW, np.ones(12)]


def fitted_jacobian(best, step=STEP) -> np.ndarray:
    """The Jacobian (51, 22) of the fitted residuals (units of 1e-3) with respect to the scaled
    parameters at ``best`` (a row of :func:`.forensic.load_fit`), by central differences.

    Examples
    --------
    >>> fitted_jacobian(forensic.load_fit().iloc[0]).shape
    (51, 22)
    """
    x, direction = forensic._x(best), int(best["direction"])
    h = step * parameter_scale()
    points = np.vstack([x + np.diag(h), x - np.diag(h)])
    values = forensic.residuals(points, direction)[:, :51]
    return ((values[:22] - values[22:]) / (2 * step)).T


def jacobian_spectrum(best, step=STEP):
    """The singular values of :func:`fitted_jacobian` divided by the largest (22,), and the right
    singular vectors (22, 22), rows in the same order.

    Examples
    --------
    >>> relative, directions = jacobian_spectrum(forensic.load_fit().iloc[0])
    >>> float(relative[0]), int(np.sum(relative > RANK_TOLERANCE))
    (1.0, 18)
    """
    _, values, directions = np.linalg.svd(fitted_jacobian(best, step))
    return values / values[0], directions


def null_directions(best, shift_px=1.0) -> pd.DataFrame:
    """The parameter directions that change no fitted value, each with the largest change it
    makes to a fitted value (in the value's own units) when moved by ``shift_px``.

    A common translation of the pattern moves all six points of every view alike.  That is a
    translation of each image, which keeps every projective invariant, so it changes nothing.
    For comparison, the same shift of one point alone (point 1, x) is shown.

    Examples
    --------
    >>> table = null_directions(forensic.load_fit().iloc[0])
    >>> float(table.loc["pattern moved by 1 px in x", "largest change"])
    0.0
    >>> bool(table.loc["point 1 alone moved by 1 px in x", "largest change"] > 1e-3)
    True
    """
    x, direction = forensic._x(best), int(best["direction"])
    moves = {"pattern moved by 1 px in x": np.r_[np.zeros(10), np.tile([1.0, 0.0], 6)],
             "pattern moved by 1 px in y": np.r_[np.zeros(10), np.tile([0.0, 1.0], 6)],
             "point 1 alone moved by 1 px in x": np.eye(22)[10]}
    base = forensic.residuals(x, direction)[:51]
    change = {name: float(np.max(np.abs(forensic.residuals(x + shift_px * move, direction)[:51]
                                        - base))) * forensic._UNIT
              for name, move in moves.items()}
    # changes below 1e-12 are rounding: shown as 0, the rest to two significant digits
    return pd.DataFrame({"largest change": {n: float(significant(c)) if c > 1e-12 else 0.0
                                            for n, c in change.items()}})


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
    assert len(printed) == len(NOISE_LEVELS)
    values = np.linalg.svd(printed - ground_truth(), compute_uv=False)
    return pd.DataFrame({"singular value": values}, index=pd.RangeIndex(1, 4, name="n"))


def _direction_words(vector, names, largest=3):
    order = np.argsort(-np.abs(vector))[:largest]
    return ", ".join(f"{names[j]} {vector[j]:+.2f}" for j in order)


def identifiability_table(best) -> pd.DataFrame:
    """Both spectra in one table, one row per singular value: the Jacobian's 22 (relative to the
    largest, with the parameters that weigh most in the direction) and the 3 of each of Tables
    III, IV and V (absolute).  ``above level`` compares with :data:`RANK_TOLERANCE` for the
    Jacobian and with the fit's rms residual for a printed series.  Values are given to two
    significant digits; a Jacobian value below the tolerance is rounding and is left blank.

    Examples
    --------
    >>> table = identifiability_table(forensic.load_fit().iloc[0])
    >>> table.groupby("spectrum")["above level"].sum().to_dict()
    {'Jacobian of the fitted values': 18, 'Table III': 2, 'Table IV': 2, 'Table V': 3}
    """
    relative, directions = jacobian_spectrum(best)
    names = parameter_names()
    records = []
    for n, (value, vector) in enumerate(zip(relative, directions), start=1):
        above = bool(value > RANK_TOLERANCE)
        sign = np.sign(vector[np.argmax(np.abs(vector))])
        records.append({"spectrum": "Jacobian of the fitted values", "n": n,
                        "singular value": float(significant(value)) if above else np.nan,
                        "level": RANK_TOLERANCE, "above level": above,
                        "direction": _direction_words(sign * vector, names) if above else
                        _null_words(vector, names)})
    level = forensic.fit_summary(best)["rms_residual"]
    for number, table in ((3, "Table III"), (4, "Table IV"), (5, "Table V")):
        for n, value in printed_rank(number)["singular value"].items():
            records.append({"spectrum": table, "n": n,
                            "singular value": float(significant(value)),
                            "level": float(f"{level:.2g}"), "above level": bool(value > level),
                            "direction": ""})
    return pd.DataFrame.from_records(records)


def _null_words(vector, names):
    pattern, steps = np.abs(vector[10:]), np.abs(vector[7:10])
    if np.sum(pattern ** 2) > 0.99:
        return "a common translation of the pattern"
    if np.sum(steps ** 2) > 0.99:
        return "the three steps against each other (all on their 13 degree bound)"
    return "mixed"


def identifiability_summary(best) -> dict:
    """The counts the appendix states: parameters, identified directions at the optimum, the
    null directions by kind, the step sizes at the optimum, the fit's rms residual and each
    printed series' number of singular values above it.

    Examples
    --------
    >>> summary = identifiability_summary(forensic.load_fit().iloc[0])
    >>> summary["identified directions"], summary["Table III above the residual"]
    (18, 2)
    """
    table = identifiability_table(best)
    jacobian = table[table["spectrum"] == "Jacobian of the fitted values"]
    null = jacobian[~jacobian["above level"]]["direction"]
    counts = {"parameters": len(jacobian),
              "identified directions": int(jacobian["above level"].sum()),
              "null: common translation of the pattern":
                  int(null.str.startswith("a common translation").sum()),
              "null: steps tied on their bound": int(null.str.startswith("the three steps").sum()),
              "steps at the optimum (deg)": [round(float(best[p]), 3)
                                             for p in ("step_a_deg", "step_b_deg", "step_c_deg")],
              "smallest identified singular value":
                  float(jacobian[jacobian["above level"]]["singular value"].min()),
              "fit's rms residual": float(table[table["spectrum"] == "Table III"]["level"].iloc[0])}
    for name in ("Table III", "Table IV", "Table V"):
        counts[f"{name} above the residual"] = int(table[table["spectrum"] == name]
                                                   ["above level"].sum())
    return counts
