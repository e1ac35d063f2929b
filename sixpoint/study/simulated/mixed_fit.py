"""The next model the evidence allows: the forensic fit's shared pattern plus an independent part
per view, judged by its Monte Carlo likelihood and by a calibrated two-sided test.

A fully shared pattern leaves residuals about a thousand times the printed rounding
(:mod:`.forensic`), so the printed tables are not *exactly* views + k P.  The next model adds to
each view its own offsets: view v at level k is its exact projection plus k (P + s Z_v), Z_v
drawn N(0, 1) per coordinate, one draw per view for every level (scaled with k, like the
pattern).  The printed entries are then a random draw, and the model has one parameter more
than the shared fit's 22, against the same 51 printed values.

Two questions are asked of each size s on a grid, the same realisations Z at every s (common
random numbers):

- the Monte Carlo (synthetic) likelihood of the 51 printed values -- the normal density with
  the mean and covariance of simulated experiments (Wood 2010) -- on the entries' deviations
  from the truth put on an arcsinh scale (linear below 1e-3, logarithmic above), where the
  draws are near normal; on the raw scale a few wild draws inflate the covariance;
- a calibrated two-sided test of the same values (each value's p and the magnitude's, combined
  by their smallest), whose not-rejected sizes are the confidence set for s.

What the model predicts for the entries the fit never saw (Table V, Table II's true roots and
root counts, every asterisk) is then a Monte Carlo band under each s of the set, and each
printed value gets its two-sided p and a verdict on the set (:func:`held_out_on_the_set`).

Here the rig and the pattern are the shared fit's: the likelihood and the test are conditional on
them.  :mod:`.mixed_joint` fits them together with s by the same likelihood, and judges the
result with these functions.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...batch import solve_three_views_batch
from ..paper_tables import ground_truth, load_paper_table
from .fit.forensic import (PARAMETERS, _fitted_list, _held_out_list, _split, _x, exact_views,
                       printed_fitted)
from .protocol.pvalues import _own_two_sided, combined_p, two_sided_p

__all__ = ["S_GRID", "LIKELIHOOD_DRAWS", "TEST_DRAWS", "simulate", "summary_scale",
           "synthetic_loglik", "likelihood_profile", "independent_part", "goodness_of_fit",
           "size_set", "held_out_bands", "held_out_summary", "held_out_on_the_set",
           "set_verdicts"]

#: The sizes s of the independent part tried (pixels per unit of k at the fit's image scale):
#: from 1e-3, where the model is the shared fit, to 1, beyond the printed magnitude.
S_GRID = tuple(float(f"{v:.3g}") for v in np.geomspace(1e-3, 1.0, 25))
#: Realisations per value of s for the likelihood (the covariance of 51 entries needs many
#: times 51).
LIKELIHOOD_DRAWS = 2000
#: Realisations per value of s for the calibrated test and the held-out bands.
TEST_DRAWS = 1000
_UNIT = 1e-3
_CHI2_95_HALF = 1.92


def simulate(best, s, draws=LIKELIHOOD_DRAWS, rng=0, workers=1) -> dict:
    """``draws`` realisations of the experiment under the mixed model: the fit ``best`` (a row of
    :func:`.forensic.load_fit`) with an independent part of size ``s`` per view.  Returns
    ``fitted`` (draws, 17, 3) and ``held_out`` (draws, 9, 3), the closest solutions of the
    fitted and held-out problems (as :func:`.forensic.fitted_problems` and Table V then Table
    II's other triplets), and their root counts ``fitted_counts`` (draws, 17) and
    ``held_out_counts`` (draws, 9).

    Examples
    --------
    >>> from sixpoint.study.simulated.fit.forensic import load_fit
    >>> out = simulate(load_fit().iloc[0], 0.0, draws=2)
    >>> out["fitted"].shape, bool(np.allclose(out["fitted"][0], out["fitted"][1]))
    ((2, 17, 3), True)
    """
    if s < 0:
        raise ValueError(f"`s` must be at least 0, got {s}")
    if draws < 1:
        raise ValueError(f"`draws` must be at least 1, got {draws}")
    theta, pattern = _split(_x(best))
    views = exact_views(theta, int(best["direction"]))
    closest, counts = _solved(views, pattern, s, _realisations(draws, rng),
                              _fitted_list() + _held_out_list(), workers)
    f = len(_fitted_list())
    return {"fitted": closest[:, :f], "held_out": closest[:, f:],
            "fitted_counts": counts[:, :f], "held_out_counts": counts[:, f:]}


def _realisations(draws, rng):
    """The independent part's unit draws Z (draws, 9, 6, 2) of seed ``rng``."""
    return np.random.default_rng(rng).standard_normal((draws, 9, 6, 2))


def _solved(views, pattern, s, z, rows, workers=1):
    """The problems ``rows`` ((table, row, triplet, k)) under the mixed model, exact views
    (9, 6, 2) plus k (pattern + s z) for each realisation of ``z`` (draws, 9, 6, 2): their
    closest solutions (draws, R, 3) and root counts (draws, R)."""
    offsets = pattern + s * z                                           # (draws, 9, 6, 2)
    problems = np.stack([views[[v - 1 for v in t]] + k * offsets[:, [v - 1 for v in t]]
                         for _, _, t, k in rows], axis=1)               # (draws, R, 3, 6, 2)
    result = solve_three_views_batch(problems.reshape((-1, 3, 6, 2)), workers=workers)
    return (result.closest(ground_truth()).reshape((len(z), len(rows), 3)),
            result.counts.reshape((len(z), len(rows))))


def summary_scale(values):
    """The entries' deviations from the truth (invariants last, (..., 3)) on the scale the
    likelihood uses: arcsinh(d / 1e-3), linear below 1e-3 and logarithmic above.

    Examples
    --------
    >>> truth = ground_truth()
    >>> np.round(summary_scale(truth + [1e-4, 0.0, -1.0]), 3).tolist()
    [0.1, 0.0, -7.601]
    """
    return np.arcsinh((np.asarray(values, float) - ground_truth()) / _UNIT)


def synthetic_loglik(sample, observed) -> float:
    """The synthetic log-likelihood of ``observed`` (J,) under realisations ``sample`` (n, J):
    the normal log-density with their mean and covariance (realisations with a NaN dropped);
    -inf when fewer than J + 2 realisations remain or the covariance is singular.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> sample = rng.standard_normal((4000, 2))
    >>> round(synthetic_loglik(sample, [0.0, 0.0]), 1)         # log(1 / 2 pi)
    -1.8
    """
    sample = np.asarray(sample, float)
    observed = np.asarray(observed, float)
    sample = sample[~np.isnan(sample).any(axis=1)]
    n, j = sample.shape
    if n < j + 2:
        return float("-inf")
    mean = sample.mean(axis=0)
    covariance = np.cov(sample, rowvar=False)
    try:
        factor = np.linalg.cholesky(covariance)
    except np.linalg.LinAlgError:
        return float("-inf")
    r = np.linalg.solve(factor, observed - mean)
    return float(-0.5 * r @ r - np.sum(np.log(np.diag(factor))) - 0.5 * j * np.log(2 * np.pi))


def likelihood_profile(best, grid=S_GRID, draws=LIKELIHOOD_DRAWS, rng=0, workers=1,
                       progress=None) -> pd.DataFrame:
    """The synthetic log-likelihood of the 51 printed values of Tables I, III and IV (on
    :func:`summary_scale`) at each size ``s`` of ``grid``, the same realisations at every s: one
    row per s with ``loglik`` and ``missing`` (the share of realisations with no real solution
    in some fitted problem, dropped).

    Examples
    --------
    >>> from sixpoint.study.simulated.fit.forensic import load_fit
    >>> table = likelihood_profile(load_fit().iloc[0], grid=(0.1,), draws=60)
    >>> table.columns.tolist()
    ['s', 'loglik', 'missing']
    """
    observed = summary_scale(printed_fitted()).ravel()
    rows = []
    for s in (grid if progress is None else progress(grid)):
        sample = summary_scale(simulate(best, s, draws, rng, workers)["fitted"]).reshape(draws, -1)
        rows.append({"s": float(s), "loglik": synthetic_loglik(sample, observed),
                     "missing": float(np.mean(np.isnan(sample).any(axis=1)))})
    return pd.DataFrame.from_records(rows)


def independent_part(profile: pd.DataFrame) -> dict:
    """The size of the independent part the printed values favour: the grid's s of largest
    likelihood and the grid's range within 1.92 of it (the likelihood-ratio interval at 95 %),
    with the parameters and printed values the model is fitted with.

    Examples
    --------
    >>> t = pd.DataFrame({"s": [0.1, 0.2, 0.4], "loglik": [-10.0, -8.0, -9.5]})
    >>> independent_part(t)["s"], independent_part(t)["interval"]
    (0.2, (0.2, 0.4))
    """
    best = profile.loc[profile["loglik"].idxmax()]
    inside = profile[profile["loglik"] >= best["loglik"] - _CHI2_95_HALF]
    return {"s": float(best["s"]), "interval": (float(inside["s"].min()), float(inside["s"].max())),
            "loglik": float(best["loglik"]), "parameters": len(PARAMETERS) + 12 + 1,
            "printed_values": int(printed_fitted().size)}


def goodness_of_fit(best, grid=S_GRID, draws=TEST_DRAWS, rng=2, workers=1,
                    progress=None) -> pd.DataFrame:
    """The mixed model tested at each size ``s`` of ``grid`` against the 51 printed values it
    is fitted to, two-sided, on ``draws`` realisations (seed ``rng``, not the likelihood's):
    each value's p, and the magnitude's (the geometric mean of the 51 |computed - truth|: a
    model far noisier than the printed tables is rejected even where each value alone lies in
    its band), combined by their smallest, calibrated by the same Monte Carlo
    (:func:`.protocol.pvalues.combined_p`).  One row per s: ``p_values`` (the values' combined
    p), ``p_magnitude``, ``p_all`` and the realisations' median magnitude beside the printed
    one (``magnitude_ratio``, printed over simulated).

    Examples
    --------
    >>> from sixpoint.study.simulated.fit.forensic import load_fit
    >>> table = goodness_of_fit(load_fit().iloc[0], grid=(0.1,), draws=20)
    >>> table.columns.tolist()
    ['s', 'p_values', 'p_magnitude', 'p_all', 'magnitude_ratio']
    """
    truth = ground_truth()
    observed = printed_fitted().ravel()
    printed_magnitude = np.mean(np.log10(np.abs(printed_fitted() - truth)))
    rows = []
    for s in (grid if progress is None else progress(grid)):
        sample = simulate(best, s, draws, rng, workers)["fitted"]
        magnitude = np.mean(np.log10(np.abs(sample - truth)), axis=(1, 2))
        sample = sample.reshape(draws, -1)
        p = np.array([two_sided_p(sample[:, j], observed[j]) for j in range(sample.shape[1])])
        own = np.column_stack([_own_two_sided(sample[:, j]) for j in range(sample.shape[1])])
        p_magnitude = two_sided_p(magnitude, printed_magnitude)
        own_magnitude = _own_two_sided(magnitude)
        rows.append({"s": float(s), "p_values": combined_p(own, p),
                     "p_magnitude": p_magnitude,
                     "p_all": combined_p(np.column_stack([own, own_magnitude]),
                                         np.r_[p, p_magnitude]),
                     "magnitude_ratio": float(10 ** (printed_magnitude
                                                     - np.nanmedian(magnitude)))})
    return pd.DataFrame.from_records(rows)


def _held_out_printed():
    """The printed held-out values in the order of :func:`simulate`'s ``held_out`` (9, 3)."""
    names = ["alpha", "beta", "gamma"]
    five = load_paper_table(5)
    two = load_paper_table(2)
    truth = ground_truth()
    values = [five[names].astype(float).to_numpy()]
    for _, label, _, _ in _held_out_list()[len(five):]:
        roots = two[two["triplet"] == label][names].astype(float).to_numpy()
        values.append(roots[np.argmin(np.linalg.norm(roots - truth, axis=1))][None])
    return np.concatenate(values)


def _printed_states():
    """The printed discrete facts the fit never saw, as (table, row, entry, shown, problem,
    count, equal): ``problem`` indexes the fitted then held-out problems of :func:`simulate`,
    and the fact holds in a realisation when its root count equals ``count`` (``equal``) or
    differs from it.  Asterisks (one real root) of Tables I, III, IV and V, Table I's row
    1,3,5 left out (gamma alone starred cannot be the count of one problem); Table II's root
    counts (its row 4,5,6 is Table IV's +-1.5 problem)."""
    rows = _fitted_list() + _held_out_list()
    index = {(t, k): i for i, (_, _, t, k) in enumerate(rows)}
    one = load_paper_table(1).iloc[:7]
    marks = {"I": dict(zip(one["row"], one["unique_alpha"].astype(bool)))}
    for n, table in ((3, "III"), (4, "IV"), (5, "V")):
        printed = load_paper_table(n)
        marks[table] = {f"+-{k:g}": bool(u) for k, u in zip(printed["noise"], printed["unique"])}
    states = []
    for i, (table, row, t, k) in enumerate(rows):
        if table in marks and row in marks[table] and row != "1,3,5":
            unique = marks[table][row]
            states.append((table, row, "asterisk", "unique" if unique else "multiple", i, 1,
                           unique))
    counts = load_paper_table(2)["triplet"].value_counts()
    for label in dict.fromkeys(load_paper_table(2)["triplet"]):
        t = tuple(int(v) for v in label.split(","))
        states.append(("II", label, "root count", f"{counts[label]} roots",
                       index[(t, 1.5)], int(counts[label]), True))
    return states


def _held_out_judged(sample, draws):
    """The held-out records of one simulated sample, each realisation's own p for every entry
    (draws, E), and the printed entries' p (E,)."""
    printed = _held_out_printed()
    records, own, observed = [], [], []
    for i, (table, row, _, _) in enumerate(_held_out_list()):
        for j, name in enumerate(("alpha", "beta", "gamma")):
            values = sample["held_out"][:, i, j]
            low, middle, high = np.nanpercentile(values, [2.5, 50, 97.5])
            p = two_sided_p(values, printed[i, j])
            records.append({"table": table, "row": row, "entry": "value" if table == "V"
                            else "true root", "shown": name, "printed": printed[i, j],
                            "median": middle, "low": low, "high": high, "share": np.nan,
                            "p": p, "compatible": p > 0.05})
            own.append(_own_two_sided(values)), observed.append(p)
    counts = np.concatenate([sample["fitted_counts"], sample["held_out_counts"]], axis=1)
    for table, row, entry, shown, problem, count, equal in _printed_states():
        holds = (counts[:, problem] == count) == equal
        p = float((np.sum(holds) + 1) / (draws + 1))
        records.append({"table": table, "row": row, "entry": entry, "shown": shown,
                        "printed": np.nan, "median": np.nan, "low": np.nan, "high": np.nan,
                        "share": float(np.mean(holds)), "p": p, "compatible": p > 0.05})
        # a realisation's own p: the share of realisations in its own state
        own.append(np.where(holds, np.mean(holds), 1 - np.mean(holds))), observed.append(p)
    return pd.DataFrame.from_records(records), np.column_stack(own), np.array(observed)


def held_out_bands(best, s, draws=TEST_DRAWS, rng=1, workers=1) -> pd.DataFrame:
    """Everything the fit never saw, under the mixed model of size ``s``: each held-out value
    (Table V, Table II's true roots) with the Monte Carlo median and 95 % band of ``draws``
    fresh realisations (seed ``rng``, not the likelihood's) and its two-sided p; each printed
    asterisk and root count with the share of realisations that show it and p = (r + 1) /
    (n + 1) of that share; a verdict at 5 % for each.

    Examples
    --------
    >>> from sixpoint.study.simulated.fit.forensic import load_fit
    >>> table = held_out_bands(load_fit().iloc[0], 0.1, draws=20)
    >>> sorted(table["entry"].unique())
    ['asterisk', 'root count', 'true root', 'value']
    """
    return _held_out_judged(simulate(best, s, draws, rng, workers), draws)[0]


def size_set(table: pd.DataFrame, level=0.05) -> dict:
    """The sizes s that :func:`goodness_of_fit` does not reject at ``level`` (``p_all`` above
    it): the confidence set for s, its range, and the sizes rejected below and above it.

    Examples
    --------
    >>> t = pd.DataFrame({"s": [0.001, 0.01, 0.1, 1.0], "p_all": [0.001, 0.3, 0.2, 0.001]})
    >>> size_set(t)
    {'members': [0.01, 0.1], 'range': (0.01, 0.1), 'rejected below': 1, 'rejected above': 1}
    """
    member = table["p_all"] > level
    members = table.loc[member, "s"].astype(float).tolist()
    if not members:
        return {"members": [], "range": None, "rejected below": int((~member).sum()),
                "rejected above": 0}
    low, high = min(members), max(members)
    return {"members": members, "range": (low, high),
            "rejected below": int(((~member) & (table["s"] < low)).sum()),
            "rejected above": int(((~member) & (table["s"] > high)).sum())}


def held_out_on_the_set(best, sizes, draws=TEST_DRAWS, rng=1, workers=1):
    """:func:`held_out_bands` under every size of ``sizes`` (the members of :func:`size_set`),
    with a column ``s``, and for each size the calibrated combined p of all held-out entries
    together (their smallest p against the realisations' own, as the fit's test): returns the
    bands and a table (s, p_held_out, compatible, entries).

    Examples
    --------
    >>> from sixpoint.study.simulated.fit.forensic import load_fit
    >>> bands, combined = held_out_on_the_set(load_fit().iloc[0], [0.05], draws=20)
    >>> combined.columns.tolist()
    ['s', 'p_held_out', 'compatible', 'entries']
    """
    bands, combined = [], []
    for s in sizes:
        table, own, observed = _held_out_judged(simulate(best, s, draws, rng, workers), draws)
        bands.append(table.assign(s=float(s)))
        p = combined_p(own, observed)
        combined.append({"s": float(s), "p_held_out": p, "compatible": p > 0.05,
                         "entries": len(observed)})
    return pd.concat(bands, ignore_index=True), pd.DataFrame.from_records(combined)


def set_verdicts(bands: pd.DataFrame) -> pd.DataFrame:
    """Each held-out entry of :func:`held_out_on_the_set` judged on the set of sizes:
    ``compatible`` where it is compatible under every size, ``incompatible`` under none,
    ``undetermined`` where the sizes disagree; with its smallest and largest p.

    Examples
    --------
    >>> t = pd.DataFrame({"table": ["V"] * 4, "row": ["+-1", "+-1", "+-2", "+-2"],
    ...                   "entry": ["value"] * 4, "shown": ["alpha"] * 4,
    ...                   "p": [0.3, 0.01, 0.2, 0.4], "compatible": [True, False, True, True]})
    >>> set_verdicts(t)["verdict"].tolist()
    ['undetermined', 'compatible']
    """
    keys = ["table", "row", "entry", "shown"]
    grouped = bands.groupby(keys, sort=False)
    table = grouped.agg(p_smallest=("p", "min"), p_largest=("p", "max"),
                        under=("compatible", "sum"), sizes=("compatible", "size")).reset_index()
    table["verdict"] = np.where(table["under"] == table["sizes"], "compatible",
                                np.where(table["under"] == 0, "incompatible", "undetermined"))
    return table.drop(columns=["under", "sizes"])


def held_out_summary(table: pd.DataFrame) -> pd.DataFrame:
    """Held-out entries group by group: from :func:`held_out_bands`, how many printed entries
    lie within their band (p > 0.05) beside how many a true model would leave out by chance (5 %
    of them); from :func:`set_verdicts`, how many are compatible, incompatible and undetermined
    on the set.

    Examples
    --------
    >>> t = pd.DataFrame({"table": ["V", "V"], "entry": ["value", "value"],
    ...                   "compatible": [True, False]})
    >>> held_out_summary(t).to_dict("records")
    [{'held out': 'Table V, values', 'compatible at 5 %': '1 of 2', 'expected out by chance': 0.1}]
    >>> t = pd.DataFrame({"table": ["V", "V"], "entry": ["value", "value"],
    ...                   "verdict": ["compatible", "undetermined"]})
    >>> held_out_summary(t).to_dict("records")     # doctest: +NORMALIZE_WHITESPACE
    [{'held out': 'Table V, values', 'compatible': '1 of 2', 'incompatible': '0 of 2',
      'undetermined': '1 of 2'}]
    """
    rows = []
    for (table_, entry), group in table.groupby(["table", "entry"], sort=False):
        row = {"held out": f"Table {table_}, {entry}s"}
        n = len(group)
        if "verdict" in group:
            for verdict in ("compatible", "incompatible", "undetermined"):
                row[verdict] = f"{int((group['verdict'] == verdict).sum())} of {n}"
        else:
            row["compatible at 5 %"] = f"{int(group['compatible'].sum())} of {n}"
            row["expected out by chance"] = round(0.05 * n, 2)
        rows.append(row)
    return pd.DataFrame.from_records(rows)
