"""What the paper prints, where every room of the study can take it: its six points and their
ground truth (Sec. VI-A.1), its triplets and noise levels, its Tables I-VII (transcribed in
``data/paper/``), the facts they state about the rig (which triplets have one real root, the
spurious roots of Table II), and checks on them (the errata).
"""

from __future__ import annotations

from importlib.resources import files

import numpy as np
import pandas as pd

from ..invariants import space_invariants

__all__ = ["DATA_DIR", "PAPER_DIR", "SIX_POINTS_FILE", "TABLE_I_TRIPLETS", "TABLE_II_TRIPLETS",
           "NOISE_LEVELS", "UNIQUE", "SPURIOUS_TRIPLETS", "governed_entries", "paper_points", "ground_truth",
           "load_paper_table", "printed_spurious", "printed_difference_check", "scaling_fit",
           "table_six_statistics_check"]

#: The study's data, through importlib.resources: the top-level ``data/`` in a checkout, the
#: package ``sixpoint.study.data`` in a wheel.
DATA_DIR = files("sixpoint.study.data")
PAPER_DIR = DATA_DIR / "paper"
#: The six points of Sec. VI-A.1 (cm), as printed.
SIX_POINTS_FILE = DATA_DIR / "six_points.csv"
TABLE_I_TRIPLETS = ((1, 2, 3), (4, 5, 6), (1, 3, 5), (5, 7, 9), (1, 4, 8), (2, 5, 8), (1, 5, 9))
TABLE_II_TRIPLETS = ((4, 6, 7), (4, 5, 6), (5, 6, 7), (4, 5, 7))
NOISE_LEVELS = (0.5, 1.5, 2.5, 3.5, 4.5, 5.5)
#: Triplets whose uniqueness the printed tables state: True where every printed value carries
#: an asterisk (Tables I, II; Table IV's {4,5,6} up to +-3.5 px), False where none does.
UNIQUE = {(4, 5, 6): True, (5, 7, 9): True, (4, 5, 7): True, (1, 2, 3): False,
          (1, 4, 8): False, (2, 5, 8): False, (1, 5, 9): False, (4, 6, 7): False,
          (5, 6, 7): False, (7, 8, 9): False}


def governed_entries() -> dict:
    """How many printed marks each uniqueness fact of :data:`UNIQUE` governs: the marks (an
    asterisk or its absence, a root count) that state the triplet's fact as :data:`UNIQUE`
    does -- Table I's row (the alpha mark; row 1,3,5 stars gamma alone and states no fact),
    every row of Tables III, IV and V for their triplets, and Table II's root count for the
    triplets no other table shows.  A fit of the rig weighs each fact by them.

    Examples
    --------
    >>> governed = governed_entries()
    >>> governed[(1, 2, 3)], governed[(4, 5, 6)], governed[(7, 8, 9)], governed[(4, 6, 7)]
    (7, 5, 6, 1)
    """
    marks = []
    one = load_paper_table(1).iloc[:len(TABLE_I_TRIPLETS)]
    for t, unique in zip(TABLE_I_TRIPLETS, one["unique_alpha"].astype(bool)):
        if t != (1, 3, 5):
            marks.append((t, bool(unique)))
    for n, t in ((3, (1, 2, 3)), (4, (4, 5, 6)), (5, (7, 8, 9))):
        marks += [(t, bool(u)) for u in load_paper_table(n)["unique"]]
    shown = {t for t, _ in marks}
    counts = load_paper_table(2)["triplet"].value_counts()
    for label, count in counts.items():
        t = tuple(int(v) for v in label.split(","))
        if t not in shown:
            marks.append((t, count == 1))
    return {t: sum(1 for m, u in marks if m == t and u == UNIQUE[t]) for t in UNIQUE}


#: Triplets whose spurious roots Table II prints.
SPURIOUS_TRIPLETS = ((4, 6, 7), (5, 6, 7))


def paper_points() -> np.ndarray:
    """The six points (6, 3) of Sec. VI-A.1, in cm, from ``data/six_points.csv``.

    Examples
    --------
    >>> paper_points()[5].tolist()
    [0.0, 12.0, 12.0]
    """
    return np.loadtxt(SIX_POINTS_FILE, delimiter=",", comments="#", skiprows=2)


def ground_truth() -> np.ndarray:
    """``(alpha, beta, gamma)`` of the paper's six points (3,).

    Examples
    --------
    >>> np.round(ground_truth(), 6).tolist()
    [0.526421, 1.880619, 0.745763]
    """
    return np.array(space_invariants(paper_points()))


def load_paper_table(number: int) -> pd.DataFrame:
    """Table ``number`` (1-5) as printed in the paper.

    Examples
    --------
    >>> load_paper_table(3)["noise"].tolist()
    [0.5, 1.5, 2.5, 3.5, 4.5, 5.5]
    """
    return pd.read_csv(PAPER_DIR / f"table{number}.csv", comment="#")



def printed_spurious() -> dict:
    """Table II's spurious roots: triplet -> (2, 3), the two printed roots that are not the
    true one (the true one is the closest to the ground truth).

    Examples
    --------
    >>> np.round(printed_spurious()[(4, 6, 7)][0], 3).tolist()
    [-3.78, 0.425, -1.588]
    """
    table = load_paper_table(2)
    truth = ground_truth()
    roots = {}
    for t in SPURIOUS_TRIPLETS:
        rows = table[table["triplet"] == ",".join(map(str, t))][["alpha", "beta", "gamma"]]
        values = rows.astype(float).to_numpy()
        roots[t] = values[np.argsort(np.linalg.norm(values - truth, axis=1))[1:]]  # not the true
    return roots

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

