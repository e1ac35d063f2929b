"""The paper's printed Tables I-V (transcribed in ``data/paper/``) and checks on them."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .rig import DATA_DIR

__all__ = ["load_paper_table", "printed_difference_check", "scaling_fit",
           "table_six_statistics_check",
           "table_seven_errors"]

PAPER_DIR = DATA_DIR / "paper"


def load_paper_table(number: int) -> pd.DataFrame:
    """Table ``number`` (1-5) as printed in the paper.

    Examples
    --------
    >>> load_paper_table(3)["noise"].tolist()
    [0.5, 1.5, 2.5, 3.5, 4.5, 5.5]
    """
    return pd.read_csv(PAPER_DIR / f"table{number}.csv", comment="#")


def printed_difference_check(number: int) -> pd.DataFrame:
    """Recompute each printed ``d_i`` from the printed values, against the table's mean and
    against the printed ground truth; ``matches`` says which reference reproduces it (to the
    printed precision, 2 significant digits), ``sign_flipped`` flags an entry that matches
    only with the opposite sign.

    Examples
    --------
    >>> check = printed_difference_check(5)
    >>> check.loc[check["sign_flipped"], ["row", "d", "printed"]].values.tolist()
    [[5.5, 'd1', 0.025]]
    """
    table = load_paper_table(number)
    truth = load_paper_table(1).set_index("row").loc["ground truth", ["alpha", "beta", "gamma"]]
    data = table[pd.to_numeric(table["d1"], errors="coerce").notna()]
    mean = data[["alpha", "beta", "gamma"]].astype(float).mean()
    records = []
    for _, row in data.iterrows():
        for k, name in enumerate(("alpha", "beta", "gamma"), start=1):
            printed = float(row[f"d{k}"])
            tolerance = 0.06 * abs(printed) + 6e-5
            from_mean = float(row[name]) - mean[name]
            from_truth = float(row[name]) - float(truth[name])
            matches = [label for label, value in (("mean", from_mean), ("truth", from_truth))
                       if abs(value - printed) <= tolerance]
            flipped = [label for label, value in (("mean", from_mean), ("truth", from_truth))
                       if abs(value + printed) <= tolerance]
            records.append({"row": row.iloc[0], "d": f"d{k}", "printed": printed,
                            "from_mean": round(from_mean, 6), "from_truth": round(from_truth, 6),
                            "matches": ",".join(matches) or "-",
                            "sign_flipped": bool(flipped and not matches)})
    return pd.DataFrame.from_records(records)


def scaling_fit(noise, deviation) -> dict:
    """How well ``deviation(noise)`` follows one draw scaled by ``noise``.

    Fits ``d = a k`` and ``d = a k + b k^2`` (through the origin, as ``k U`` scaling implies)
    and returns the coefficients of determination and the share of sign changes along k.

    Examples
    --------
    >>> fit = scaling_fit([0.5, 1.5, 2.5], [0.01, 0.03, 0.05])
    >>> round(fit["r2_linear"], 12), fit["sign_changes"]
    (1.0, 0)
    """
    k = np.asarray(noise, dtype=float)
    d = np.asarray(deviation, dtype=float)
    total = np.sum(d ** 2)
    r2 = {}
    for name, design in (("linear", k[:, None]), ("quadratic", np.column_stack([k, k ** 2]))):
        coefficients, *_ = np.linalg.lstsq(design, d, rcond=None)
        r2[name] = 1 - np.sum((d - design @ coefficients) ** 2) / total
    signs = np.sign(d)
    return {"r2_linear": float(r2["linear"]), "r2_quadratic": float(r2["quadratic"]),
            "sign_changes": int(np.sum(signs[1:] != signs[:-1]))}


def table_six_statistics_check() -> pd.DataFrame:
    """Table VI's printed mean and sigma against the statistics of its rows: of all 13, and of
    the first 11 (the camera distances above 2).  The printed ones are those of the first 11;
    the text does not say that the last two rows (distance 2) were left out -- an erratum.

    Examples
    --------
    >>> check = table_six_statistics_check()
    >>> check.loc["printed mean"].round(6).tolist()
    [3.088353, 1.336426, 0.057904]
    >>> check.loc["mean of the first 11 rows"].round(6).tolist()
    [3.088353, 1.336426, 0.057904]
    >>> check.loc["mean of all 13 rows"].round(3).tolist()
    [3.405, 1.353, 0.144]
    """
    table = load_paper_table(6).set_index("triplet")
    names = ["alpha", "beta", "gamma"]
    rows = table[pd.to_numeric(table["camera_distance"], errors="coerce").notna()][names]
    rows = rows.astype(float)
    first = rows.iloc[:11]
    return pd.DataFrame({"printed mean": table.loc["mean", names].astype(float),
                         "mean of the first 11 rows": first.mean(),
                         "mean of all 13 rows": rows.mean(),
                         "printed sigma": table.loc["sigma", names].astype(float),
                         "sd of the first 11 rows": first.std(ddof=1),
                         "sd of all 13 rows": rows.std(ddof=1)}).T


def table_seven_errors() -> pd.DataFrame:
    """The paper's own errors in Table VII: per set, the relative error of the computed
    invariants against the known ones (``|computed - known| / |known|``, as this project
    measures its Table VII analogue) and the angle between their homogeneous points (degrees,
    :func:`sixpoint.study.real_data.angle_error`).

    Examples
    --------
    >>> errors = table_seven_errors()
    >>> len(errors), round(float(errors["rel_error"].median()), 3)
    (7, 0.025)
    """
    from .real_data import angle_error

    table = load_paper_table(7)
    known = table[["known_alpha", "known_beta", "known_gamma"]].astype(float).to_numpy()
    computed = table[["computed_alpha", "computed_beta", "computed_gamma"]].astype(float).to_numpy()
    return pd.DataFrame({"set": table["set"],
                         "rel_error": np.linalg.norm(computed - known, axis=1)
                         / np.linalg.norm(known, axis=1),
                         "angle_deg": angle_error(known, computed),
                         "unique": table["computed_unique"].astype(bool)})
