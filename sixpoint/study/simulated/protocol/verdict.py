"""The verdicts under a judged reading: every printed entry of Tables I-V beside its 95 % Monte
Carlo band, the asterisks matched, and the search's verdict in words."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...paper_tables import NOISE_LEVELS, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS
from .fingerprints import VALIDATION, _asterisk_mask, _printed_tables
from .readings import _truth, crossed_readings, simulate, views_at
from .search import _reading_of

__all__ = ["entry_bands", "entry_verdicts", "search_verdict"]

def entry_bands(rig_views_, rig_label, reading, draws=1000, rng=2, workers=1) -> pd.DataFrame:
    """Every printed entry of Tables I-V beside the central 95 % Monte Carlo band of the same
    entry under ``reading`` on the rig: one row per entry (table, row, invariant, printed,
    low, high, inside; ``printed_abs``, ``abs_low``, ``abs_high`` the same for
    ``|value - truth|``) and, for entries that carry the uniqueness, the printed asterisk and
    the Monte Carlo share unique.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> bands = entry_bands(load_rigs()["in_view"], "in_view", Reading(), draws=20)
    >>> bands.groupby("table").size().to_dict()
    {'I': 21, 'II': 12, 'III': 18, 'IV': 18, 'V': 18}
    """
    views = views_at(rig_views_, rig_label, reading.fill)
    sample = simulate(views, reading, draws, rng, workers)
    printed = _printed_tables()
    names = ("alpha", "beta", "gamma")
    rows = []

    truth = _truth()

    def add(table, row, values, printed_values, unique=None, printed_unique=None):
        low, high = np.nanpercentile(values, [2.5, 97.5], axis=0)
        abs_low, abs_high = np.nanpercentile(np.abs(values - truth), [2.5, 97.5], axis=0)
        for j, name in enumerate(names):
            rows.append({"table": table, "row": row, "invariant": name,
                         "printed": printed_values[j], "low": low[j], "high": high[j],
                         "inside": bool(low[j] <= printed_values[j] <= high[j]),
                         "printed_abs": abs(printed_values[j] - truth[j]),
                         "abs_low": abs_low[j], "abs_high": abs_high[j],
                         "printed_unique": printed_unique,
                         "share_unique": None if unique is None else float(np.mean(unique))})

    consistent, _, _ = _asterisk_mask()
    for i, t in enumerate(TABLE_I_TRIPLETS):
        add("I", ",".join(map(str, t)), sample["one"][:, i], printed["one"][i],
            sample["one_unique"][:, i] if consistent[i] else None,
            bool(printed["one_unique"][i]) if consistent[i] else None)
    for i, t in enumerate(TABLE_II_TRIPLETS):
        add("II", ",".join(map(str, t)), sample["two"][:, i], printed["two"][i])
    for n, number in enumerate(("III", "IV", "V")):
        for m, k in enumerate(NOISE_LEVELS):
            add(number, f"+-{k}", sample["noise"][:, n, m], printed["noise"][n, m],
                sample["noise_unique"][:, n, m], bool(printed["noise_unique"][n, m]))
    return pd.DataFrame.from_records(rows)


def entry_verdicts(bands: dict) -> pd.DataFrame:
    """Per table and reading: printed entries inside their 95 % band ("k of n"), and asterisks
    matched (per row: the printed mark, or its absence, agrees with the outcome the Monte Carlo
    makes more likely).

    ``bands`` maps a label to :func:`entry_bands`.

    Examples
    --------
    >>> b = pd.DataFrame({"table": ["I", "I"], "row": ["1,2,3", "4,5,6"], "inside": [True, False],
    ...                   "printed_unique": [True, None], "share_unique": [0.7, None]})
    >>> entry_verdicts({"r": b}).iloc[0].tolist()
    ['r', 'I', '1 of 2', '1 of 1']
    """
    records = []
    for label, frame in bands.items():
        for table, rows in frame.groupby("table", sort=False):
            marked = rows.dropna(subset=["share_unique"]).drop_duplicates("row")   # per row
            matched = np.sum((marked["share_unique"] > 0.5) == marked["printed_unique"].astype(bool))
            records.append({"reading": label, "table": table,
                            "entries inside the 95 % band":
                                f"{int(rows['inside'].sum())} of {len(rows)}",
                            "asterisks matched": (f"{int(matched)} of {len(marked)}"
                                                  if len(marked) else "-")})
    return pd.DataFrame.from_records(records)


def search_verdict(table: pd.DataFrame, validated: pd.DataFrame, alpha=0.05) -> str:
    """The search's verdict in words: how many readings were tried, how many the selection
    fingerprints do not reject, and per family the best one with its selection p on fresh
    realisations and its held-out validation.

    ``validated``: :func:`validate` of :func:`choose` (its ``family`` and ``tried`` columns).

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import FACTORS
    >>> t = pd.DataFrame({"rig": ["a", "a"], **{f: [v[0]] * 2 for f, v in FACTORS.items()},
    ...                   "p_selection": [0.5, 0.01], "magnitude_ratio": [1.2, 9.0]})
    >>> v = t.iloc[:1].assign(p_selection=0.4, p_validation=0.3, family="every reading",
    ...                       tried=2)
    >>> search_verdict(t, v)[:48]
    '2 readings x rigs tried (1296 crossed readings x'
    """
    passed = table[table["p_selection"] > alpha]
    sentences = [f"{len(table)} readings x rigs tried ({len(crossed_readings())} crossed readings x "
                 f"{table['rig'].nunique()} rigs); {len(passed)} are not rejected by the "
                 f"selection fingerprints (Tables I, III, IV; two-sided, calibrated) at {alpha:g}."]
    for family, rows in validated.groupby("family", sort=False):
        best = rows.iloc[0]
        held = "passes" if best["p_validation"] > alpha else "fails"
        sentences.append(
            f"Best of {family} ({int(best['tried'])} tried): {_reading_of(best).name} on rig "
            f"{best['rig']!r}, selection p = {best['p_selection']:.3f} on fresh realisations "
            f"(magnitude ratio {best['magnitude_ratio']:.2f}); it {held} the held-out "
            f"validation (Tables II, V and the asterisks): p = {best['p_validation']:.3f}"
            + ("." if held == "passes" else
               f", smallest there {_weakest(best, VALIDATION)}."))
    return " ".join(sentences)


def _weakest(row, names):
    """The test of ``names`` with the smallest p in ``row``, every one of them where several
    share it (at the floor of the realisations they often do).

    >>> _weakest({"p_a": 0.001, "p_b": 0.001, "p_c": 0.2}, ["a", "b", "c"])
    'a and b (p = 0.001)'
    """
    low = min(row[f"p_{n}"] for n in names)
    tied = [n for n in names if row[f"p_{n}"] == low]
    return f"{' and '.join(tied)} (p = {low:.3f})"
