"""Every printed entry of Tables I-V beside what the study regenerates.

One row per printed number: Table I's values, its d columns and its mean, sigma and sigma/mean
rows; every root Table II prints, true and spurious; every level of Tables III-V with its d
columns.  Beside each printed number stand three things:

* the central 95 % Monte Carlo band under the plain reading (:data:`PLAIN`, on the rig set in
  advance), with its median;
* the envelope of the 95 % bands of every reading not ruled out (the members of the
  confidence set, each on its own rig), and how many of those bands hold the printed number;
* the value of the rig and the noise pattern fitted together to Tables I, III and IV
  (notebook 11; its rig and pattern as committed in the rig registry), said to be fitted where
  the fit saw the entry and predicted where it did not.

Each entry gets one word of :data:`VERDICTS`.  A band is for one entry alone.  The readings are
ruled out by tests on all entries together (notebook 08), so an entry inside the plain band does
not say the plain reading passes.

Bands are rounded to two significant digits of their width, the digits a thousand realisations
determine, and every rounded number is the float its decimal text reads: the output is the same
on every machine and numeric back-end.
"""

from __future__ import annotations

import functools

import numpy as np
import pandas as pd

from ..paper_tables import (NOISE_LEVELS, PAPER_DIR, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS,
                            ground_truth)
from .protocol import PLAIN as _PLAIN, Reading, simulate, views_at

__all__ = ["PLAIN", "PLAIN_RIG", "VERDICTS", "COLUMNS", "printed_values", "entry_samples",
           "band", "reading_bands", "set_members", "FIT_RIG", "fit_values", "fit_tolerance",
           "printed_entries", "entries_summary"]

#: The plain reading of the text and its rig (:data:`.protocol.PLAIN`): independent U(-k, k)
#: on every coordinate of every point, a fresh draw at each level, at the search's image scale 1
#: (a 50 cm object fills the image), on the rig set in advance.
PLAIN_RIG, PLAIN = _PLAIN

#: The verdict on one printed entry, and what each word means.
VERDICTS = {
    "inside both": "the printed value lies inside the plain reading's 95 % band and inside "
                   "the band of at least one reading not ruled out",
    "inside the set only": "outside the plain reading's band, inside the band of at least one "
                           "reading not ruled out",
    "inside the plain band only": "inside the plain reading's band, outside the band of every "
                                  "reading not ruled out",
    "outside both": "outside the plain reading's band and outside every band of the readings "
                    "not ruled out",
}

#: The columns of :func:`printed_entries`, in order.
COLUMNS = ("table", "row", "column", "root", "printed", "plain_median", "plain_low",
           "plain_high", "plain_found", "set_low", "set_high", "set_inside", "fit", "fit_role",
           "fit_agrees", "verdict")

_NAMES = ("alpha", "beta", "gamma")
_D = {"alpha": "d1", "beta": "d2", "gamma": "d3"}
_NOISE_TABLES = ("III", "IV", "V")
_SUMMARY_ROWS = ("mean", "sigma", "sigma/mean")
#: The agreement rule for a predicted spurious root (as the fit's own held-out verdicts).
_SPURIOUS_TOLERANCE = 0.1
#: Half a unit of the sixth decimal, the precision Tables I-V print their values to.
_PRINTED_ROUNDING = 5e-7


def _label(triplet) -> str:
    return ",".join(map(str, triplet))


def _half_unit(text: str) -> float:
    """Half a unit of the last printed digit of ``text``.

    >>> _half_unit("0.0083"), _half_unit("-13.899986")
    (5e-05, 5e-07)
    """
    decimals = len(text.split(".")[1]) if "." in text else 0
    return 0.5 * 10.0 ** -decimals


def printed_values() -> pd.DataFrame:
    """Every printed entry of Tables I-V: table, row, column (``alpha``, ``d1``, ...), root
    (Table II: ``true``, ``spurious 1``, ``spurious 2`` in the printed order; empty
    elsewhere), the printed value and ``half_unit``, half a unit of its last printed digit.

    Table I's ground-truth row is left out: it is exact, not a measurement.

    Examples
    --------
    >>> printed = printed_values()
    >>> printed.groupby("table", sort=False).size().to_dict()
    {'I': 51, 'II': 24, 'III': 36, 'IV': 36, 'V': 36}
    >>> printed.iloc[1][["row", "column"]].tolist(), printed.iloc[1]["half_unit"]
    (['1,2,3', 'd1'], np.float64(5e-05))
    """
    records = []

    def add(table, row, column, text, root=""):
        records.append({"table": table, "row": row, "column": column, "root": root,
                        "printed": float(text), "half_unit": _half_unit(text)})

    one = pd.read_csv(PAPER_DIR / "table1.csv", comment="#", dtype=str).set_index("row")
    for t in TABLE_I_TRIPLETS:
        for name in _NAMES:
            add("I", _label(t), name, one.loc[_label(t), name])
            add("I", _label(t), _D[name], one.loc[_label(t), _D[name]])
    for row in _SUMMARY_ROWS:
        for name in _NAMES:
            add("I", row, name, one.loc[row, name])
    two = pd.read_csv(PAPER_DIR / "table2.csv", comment="#", dtype=str)
    truth = ground_truth()
    for t in TABLE_II_TRIPLETS:
        rows = two[two["triplet"] == _label(t)]
        values = rows[list(_NAMES)].astype(float).to_numpy()
        true = int(np.argmin(np.linalg.norm(values - truth, axis=1)))
        spurious = 0
        for i, (_, row) in enumerate(rows.iterrows()):
            if i == true:
                root = "true"
            else:
                spurious += 1
                root = f"spurious {spurious}"
            for name in _NAMES:
                add("II", _label(t), name, row[name], root)
    for number, table in zip((3, 4, 5), _NOISE_TABLES):
        printed = pd.read_csv(PAPER_DIR / f"table{number}.csv", comment="#", dtype=str)
        for _, row in printed.iterrows():
            for name in _NAMES:
                add(table, f"+-{float(row['noise']):g}", name, row[name])
                add(table, f"+-{float(row['noise']):g}", _D[name], row[_D[name]])
    return pd.DataFrame.from_records(records)


def _derived(one, noise, truth):
    """Per realisation: Table I's d, mean, sigma and sigma/mean, Tables III-V's d.

    ``one`` (..., 7, 3) Table I's values, ``noise`` (..., 3, 6, 3) Tables III-V's.
    """
    mean = one.mean(axis=-2)
    sigma = one.std(axis=-2, ddof=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = sigma / mean
    return {"one_d": one - mean[..., None, :], "mean": mean, "sigma": sigma,
            "sigma/mean": ratio, "noise_d": noise - truth}


def entry_samples(sample: dict) -> dict:
    """The realisations of every printed entry that :func:`~.protocol.entry_bands` does not
    band: ``(table, row, column, root) -> (draws,)`` values, from one :func:`~.protocol.simulate`
    output.  Table I's d is the value minus the mean of the seven triplets, as printed; the d of
    Tables III-V is the value minus the truth, as printed.  A spurious root of Table II is the
    realisation's other real roots, in increasing alpha as printed; NaN where the realisation
    has fewer than three real roots.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> views = views_at(load_rigs()["guess_60cm"], "guess_60cm", PLAIN.fill)
    >>> samples = entry_samples(simulate(views, PLAIN, draws=5))
    >>> samples[("I", "sigma", "beta", "")].shape, len(samples)
    ((5,), 108)
    """
    truth = ground_truth()
    derived = _derived(sample["one"], sample["noise"], truth)
    out = {}
    for i, t in enumerate(TABLE_I_TRIPLETS):
        for j, name in enumerate(_NAMES):
            out[("I", _label(t), _D[name], "")] = derived["one_d"][:, i, j]
    for row in _SUMMARY_ROWS:
        for j, name in enumerate(_NAMES):
            out[("I", row, name, "")] = derived[row][:, j]
    roots = sample["two_roots"]                                       # (draws, 4, 3, 3)
    distance = np.linalg.norm(roots - truth, axis=-1)
    distance = np.where(np.isnan(distance), np.inf, distance)
    closest = np.argmin(distance, axis=-1)                            # (draws, 4)
    three = np.all(np.isfinite(roots[..., 0]), axis=-1)               # three real roots
    for i, t in enumerate(TABLE_II_TRIPLETS):
        others = [[r for r in range(3) if r != c] for c in closest[:, i]]
        others = np.take_along_axis(roots[:, i], np.array(others)[..., None], axis=1)
        for k in range(2):
            values = np.where(three[:, i, None], others[:, k], np.nan)
            for j, name in enumerate(_NAMES):
                out[("II", _label(t), name, f"spurious {k + 1}")] = values[:, j]
    for n, table in enumerate(_NOISE_TABLES):
        for m, level in enumerate(NOISE_LEVELS):
            for j, name in enumerate(_NAMES):
                out[(table, f"+-{level:g}", _D[name], "")] = derived["noise_d"][:, n, m, j]
    return out


def _unit(spread):
    """The rounding unit of a quantity with ``spread``: two significant digits of it."""
    return 10.0 ** (np.floor(np.log10(spread)) - 1)


def band(values):
    """Median, 2.5 % and 97.5 % points and the share found of one entry's realisations
    (NaN where a realisation does not give the entry).

    The band's edges are rounded to two significant digits of its width; the median to the
    decade of its Monte Carlo standard error (from the interquartile range), so that each
    keeps the digits the realisations determine and no more.

    >>> band(np.linspace(0.0, 1.0, 1001))
    (0.5, 0.02, 0.98, 1.0)
    """
    values = np.asarray(values, float)
    finite = values[np.isfinite(values)]
    found = float(finite.size / values.size)
    if finite.size == 0:
        return np.nan, np.nan, np.nan, found
    low, q25, median, q75, high = np.percentile(finite, [2.5, 25, 50, 75, 97.5])
    if not high > low:
        return (*(float(f"{v:.6g}") for v in (median, low, high)), found)
    unit = _unit(high - low)
    se = 1.2533 * (q75 - q25) / 1.349 / np.sqrt(finite.size)
    middle = 10.0 ** np.floor(np.log10(se)) if se > 0 else unit
    return _decimal(median, middle), _decimal(low, unit), _decimal(high, unit), found


def _decimal(value, unit) -> float:
    """``value`` rounded to a multiple of ``unit`` (a power of ten), as the float its decimal
    text reads: the same bits on every machine.

    >>> _decimal(0.1 + 0.2, 0.1), _decimal(1234.5, 100.0)
    (0.3, 1200.0)
    """
    decimals = max(0, int(-np.floor(np.log10(unit) + 1e-9)))
    return float(f"{np.round(value / unit) * unit:.{decimals}f}")


def reading_bands(rig_views_, rig_label, reading, draws=1000, rng=2) -> pd.DataFrame:
    """Every printed entry's central 95 % Monte Carlo band under ``reading`` on the rig: the
    rows of :func:`printed_values` with ``median``, ``low``, ``high`` (rounded to two
    significant digits of the band's width) and ``found``, the share of realisations that give
    the entry (below 1 for a spurious root, which needs three real roots).

    One :func:`~.protocol.simulate` call gives every row.  The alpha, beta and gamma rows are
    the bands of :func:`~.protocol.entry_bands` of the same realisations (the tests keep the
    two in step); the d, mean, sigma and spurious rows come from :func:`entry_samples`.

    Raises
    ------
    ValueError
        ``draws`` is below 40, too few for a 95 % band.

    Examples
    --------
    >>> from sixpoint.study.simulated.rig import load_rigs
    >>> bands = reading_bands(load_rigs()["guess_60cm"], "guess_60cm", PLAIN, draws=40)
    >>> len(bands), bool((bands["low"] <= bands["high"]).all())
    (183, True)
    >>> reading_bands(None, "guess_60cm", PLAIN, draws=10)
    Traceback (most recent call last):
    ...
    ValueError: `draws` must be at least 40 for a 95 % band, got 10
    """
    if draws < 40:
        raise ValueError(f"`draws` must be at least 40 for a 95 % band, got {draws}")
    printed = printed_values()
    views = views_at(rig_views_, rig_label, reading.fill)
    sample = simulate(views, reading, draws, rng)
    values = entry_samples(sample)
    for i, t in enumerate(TABLE_I_TRIPLETS):
        for j, name in enumerate(_NAMES):
            values[("I", _label(t), name, "")] = sample["one"][:, i, j]
    for i, t in enumerate(TABLE_II_TRIPLETS):
        for j, name in enumerate(_NAMES):
            values[("II", _label(t), name, "true")] = sample["two"][:, i, j]
    for n, table in enumerate(_NOISE_TABLES):
        for m, level in enumerate(NOISE_LEVELS):
            for j, name in enumerate(_NAMES):
                values[(table, f"+-{level:g}", name, "")] = sample["noise"][:, n, m, j]
    bands = [band(values[key]) for key in
             zip(printed["table"], printed["row"], printed["column"], printed["root"])]
    out = printed.assign(**dict(zip(("median", "low", "high", "found"), np.array(bands).T)))
    return out[["table", "row", "column", "root", "printed", "half_unit", "median", "low",
                "high", "found"]]


@functools.cache
def set_members() -> tuple:
    """The readings not ruled out: the members of the confidence set (notebook 10), each as
    ``(rig key, Reading)``, in the set's order; members on a rig no longer labelled
    (:func:`~sixpoint.study.simulated.rig.load_rigs`) are left out.

    Examples
    --------
    >>> members = set_members()
    >>> len(members) > 0, isinstance(members[0][1], Reading)
    (True, True)
    """
    from . import protocol as ps
    from .rig import load_rigs
    table = ps.confidence_set(ps.load_search(), ps.load_search(name=ps.confidence.CONFIDENCE_FILE))
    table = table[table["member"] & table["rig"].isin(list(load_rigs()))]
    return tuple((row["rig"], Reading(*(row[f] for f in ps.FACTORS)))
                 for _, row in table.iterrows())


#: The rig fitted together with one noise pattern to Tables I, III and IV, as committed in the
#: rig registry (:func:`~sixpoint.study.simulated.rig.load_pattern`).
FIT_RIG = "forensic_fit"


def _fit_solutions():
    """The shared fit's experiment: every triplet of Tables I-V at its level, solved on the
    fitted rig's exact views plus k times the fitted pattern.  Returns (problem key -> index,
    BatchSolutions)."""
    from ...batch import solve_three_views_batch
    from .rig import load_pattern, load_rigs
    views = load_rigs()[FIT_RIG]
    pattern = load_pattern(FIT_RIG)["pattern"]
    keys = [("I", t, 1.5) for t in TABLE_I_TRIPLETS]
    keys += [("II", t, 1.5) for t in TABLE_II_TRIPLETS]
    keys += [(table, t, k) for table, t in zip(_NOISE_TABLES, ((1, 2, 3), (4, 5, 6), (7, 8, 9)))
             for k in NOISE_LEVELS]
    problems = np.stack([views[[v - 1 for v in t]] + k * pattern for _, t, k in keys])
    return {key: i for i, key in enumerate(keys)}, solve_three_views_batch(problems)


def fit_values() -> pd.DataFrame:
    """The shared fit's value of every printed entry (the rows of :func:`printed_values` with
    ``fit`` and ``fit_role``): ``fitted`` for Tables I, III and IV, which it saw (and Table
    II's row 4,5,6, which is Table I's), ``predicted`` for Tables II and V; the d, mean and
    sigma rows computed from its values as the paper computes them from its own.  Where the
    fit has three real roots, its two spurious ones stand beside the printed two in increasing
    alpha, as the Monte Carlo bands order them.

    The fit is the committed rig and pattern of :data:`FIT_RIG` (``data/rig/variants.json``,
    written from ``data/rig/forensic_fit.json``); the tests check its values against the
    fit's own predictions.

    Examples
    --------
    >>> fit = fit_values()
    >>> fit.groupby("fit_role").size().to_dict()
    {'fitted': 126, 'predicted': 57}
    """
    index, result = _fit_solutions()
    truth = ground_truth()
    closest = result.closest(truth)
    printed = printed_values()
    value = {}
    for (table, t, k), i in index.items():
        row = _label(t) if table in ("I", "II") else f"+-{k:g}"
        for j, name in enumerate(_NAMES):
            value[(table, row, name, "" if table != "II" else "true")] = closest[i, j]
    one = np.array([[value[("I", _label(t), name, "")] for name in _NAMES]
                    for t in TABLE_I_TRIPLETS])
    noise = np.array([[[value[(table, f"+-{k:g}", name, "")] for name in _NAMES]
                       for k in NOISE_LEVELS] for table in _NOISE_TABLES])
    derived = _derived(one, noise, truth)
    for i, t in enumerate(TABLE_I_TRIPLETS):
        for j, name in enumerate(_NAMES):
            value[("I", _label(t), _D[name], "")] = derived["one_d"][i, j]
    for row in _SUMMARY_ROWS:
        for j, name in enumerate(_NAMES):
            value[("I", row, name, "")] = derived[row][j]
    for n, table in enumerate(_NOISE_TABLES):
        for m, k in enumerate(NOISE_LEVELS):
            for j, name in enumerate(_NAMES):
                value[(table, f"+-{k:g}", _D[name], "")] = derived["noise_d"][n, m, j]
    for t in TABLE_II_TRIPLETS:
        i = index[("II", t, 1.5)]
        if result.counts[i] == 3:                     # the other two roots, by alpha
            others = [r for r in result.invariants[i] if not np.array_equal(r, closest[i])]
            for k, root in enumerate(others[:2]):
                for j, name in enumerate(_NAMES):
                    value[("II", _label(t), name, f"spurious {k + 1}")] = root[j]
    keys = zip(printed["table"], printed["row"], printed["column"], printed["root"])
    fit = np.array([value.get(key, np.nan) for key in keys], float)
    seen = printed["table"].isin(["I", "III", "IV"]) | ((printed["table"] == "II")
                                                        & (printed["row"] == "4,5,6"))
    role = np.where(np.isnan(fit), "", np.where(seen, "fitted", "predicted"))
    fit = [float(f"{v:.7g}") for v in fit]                   # the same bits on every machine
    return printed.assign(fit=fit, fit_role=role)


def fit_tolerance(fit=None) -> float:
    """The shared fit's own accuracy: its largest residual on the 51 printed values it saw
    (Table I's seven triplets and Tables III and IV's levels; the rows they share counted
    once), or the printed rounding, if larger.  A predicted value agrees with the printed one
    within it (the rule of the fit's own held-out verdicts).

    Examples
    --------
    >>> round(fit_tolerance(), 4)
    0.0022
    """
    fit = fit_values() if fit is None else fit
    seen = fit[(fit["fit_role"] == "fitted") & fit["column"].isin(_NAMES)
               & (fit["table"] != "II") & ~fit["row"].isin(_SUMMARY_ROWS)]
    seen = seen[~((seen["table"] == "I") & seen["row"].isin(["1,2,3", "4,5,6"]))]
    return max(_PRINTED_ROUNDING, float(np.max(np.abs(seen["fit"] - seen["printed"]))))


def _verdict(plain_inside, set_count):
    if plain_inside:
        return "inside both" if set_count else "inside the plain band only"
    return "inside the set only" if set_count else "outside both"


def _agrees(row, tolerance):
    """Fitted: within the printed rounding.  Predicted: within the fit's own accuracy on what it
    saw (or the printed rounding, if larger); a spurious root within 10 % of its printed value
    (the rules of the fit's own held-out verdicts, notebook 11)."""
    if row["fit_role"] == "":
        return None
    difference = abs(row["fit"] - row["printed"])
    if row["fit_role"] == "fitted":
        return bool(difference <= row["half_unit"])
    if row["root"].startswith("spurious"):
        return bool(difference <= _SPURIOUS_TOLERANCE * abs(row["printed"]))
    return bool(difference <= max(tolerance, row["half_unit"]))


def printed_entries(draws=1000, rng=2, members=None) -> pd.DataFrame:
    """Every printed entry of Tables I-V beside the plain reading's band, the band of the
    readings not ruled out and the shared fit's value, with a verdict (:data:`COLUMNS`).

    Parameters
    ----------
    draws : int
        Monte Carlo realisations per reading (at least 40).
    rng : int
        Seed of every reading's realisations (common random numbers across readings).
    members : sequence of (rig key, Reading), optional
        The readings not ruled out; default :func:`set_members`.

    Returns
    -------
    pandas.DataFrame
        One row per printed entry: ``table``, ``row``, ``column`` (``alpha``, ``d1``, ...),
        ``root`` (Table II), ``printed``; ``plain_median``, ``plain_low``, ``plain_high`` the
        plain reading's median and 95 % band, ``plain_found`` the share of its realisations
        that give the entry; ``set_low``, ``set_high`` the envelope of the members' bands and
        ``set_inside`` how many of them hold the printed value ("k of n"); ``fit``, the shared
        fit's value, ``fit_role`` (``fitted``, ``predicted`` or empty) and ``fit_agrees``
        (fitted: within the printed rounding; predicted: within the fit's own accuracy, a
        spurious root within 10 %); ``verdict``, a word of :data:`VERDICTS`.

    Raises
    ------
    ValueError
        ``draws`` is below 40, or ``members`` is empty.

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> few = [("scan_best", Reading("uniform", "half-width", "shared", "scaled", "none",
    ...                              "all", 1.0))]
    >>> entries = printed_entries(draws=40, members=few)
    >>> entries.columns.tolist() == list(COLUMNS), len(entries)
    (True, 183)
    >>> set(entries["verdict"]) <= set(VERDICTS)
    True
    >>> printed_entries(draws=40, members=[])
    Traceback (most recent call last):
    ...
    ValueError: `members` must hold at least one (rig, reading); got none
    """
    from .rig import load_rigs
    members = set_members() if members is None else tuple(members)
    if not members:
        raise ValueError("`members` must hold at least one (rig, reading); got none")
    rigs = load_rigs()
    plain = reading_bands(rigs[PLAIN_RIG], PLAIN_RIG, PLAIN, draws, rng)
    member_bands = [reading_bands(rigs[rig], rig, reading, draws, rng)
                    for rig, reading in members]
    lows = np.array([b["low"].to_numpy(float) for b in member_bands])
    highs = np.array([b["high"].to_numpy(float) for b in member_bands])
    printed = plain["printed"].to_numpy(float)
    with np.errstate(invalid="ignore"):
        holds = (lows <= printed) & (printed <= highs)
        plain_inside = (plain["low"] <= plain["printed"]) & (plain["printed"] <= plain["high"])
    fit = fit_values()
    tolerance = fit_tolerance(fit)
    out = plain.rename(columns={"median": "plain_median", "low": "plain_low",
                                "high": "plain_high", "found": "plain_found"})
    out["set_low"] = np.where(np.all(np.isnan(lows), axis=0), np.nan,
                              np.nanmin(np.where(np.isnan(lows), np.inf, lows), axis=0))
    out["set_high"] = np.where(np.all(np.isnan(highs), axis=0), np.nan,
                               np.nanmax(np.where(np.isnan(highs), -np.inf, highs), axis=0))
    counts = holds.sum(axis=0)
    out["set_inside"] = [f"{int(k)} of {len(members)}" for k in counts]
    out["fit"] = fit["fit"].to_numpy()
    out["fit_role"] = fit["fit_role"].to_numpy()
    out["fit_agrees"] = [_agrees(row, tolerance) for _, row in out.iterrows()]
    out["verdict"] = [_verdict(p, k) for p, k in zip(plain_inside, counts)]
    return out[list(COLUMNS)].reset_index(drop=True)


def entries_summary(entries: pd.DataFrame) -> pd.DataFrame:
    """Per table: printed entries inside the plain reading's band, inside the band of at
    least one reading not ruled out, and the shared fit's agreement (fitted entries within the
    printed rounding, predicted entries within the fit's agreement rule), each "k of n".

    Examples
    --------
    >>> e = pd.DataFrame({"table": ["I", "I", "V"], "verdict": ["inside both", "outside both",
    ...                   "inside the set only"], "fit_role": ["fitted", "fitted", "predicted"],
    ...                   "fit_agrees": [True, False, False]})
    >>> entries_summary(e).iloc[0].tolist()
    ['I', '1 of 2', '1 of 2', '1 of 2', '-']
    """
    records = []
    for table, rows in entries.groupby("table", sort=False):
        plain = rows["verdict"].isin(["inside both", "inside the plain band only"])
        in_set = rows["verdict"].isin(["inside both", "inside the set only"])
        record = {"table": table, "inside the plain band": f"{int(plain.sum())} of {len(rows)}",
                  "inside a band of a reading not ruled out": f"{int(in_set.sum())} of {len(rows)}"}
        for role, label in (("fitted", "fit: fitted, within the printed rounding"),
                            ("predicted", "fit: predicted, within its agreement rule")):
            some = rows[rows["fit_role"] == role]
            record[label] = (f"{int(some['fit_agrees'].astype(bool).sum())} of {len(some)}"
                             if len(some) else "-")
        records.append(record)
    return pd.DataFrame.from_records(records)
