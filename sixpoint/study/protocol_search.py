"""The noise protocol and image scale of Sec. VI-A searched with every factor crossed, and the
printed Tables I-V tested two-sided against each reading.

The text fixes only "uniform noise of +-k" on "all images points" of 512-pixel images of a
rig calibrated on "a known object of about 50 cm".  Every choice it leaves open is a factor
(:data:`FACTORS`), and the search crosses them all: the distribution, whether +-k is the
half-width or the width, the coupling across the nine views (independent, a mixture, one
shared pattern), the coupling across levels (one draw scaled by k, or fresh draws), rounding to
whole pixels, the points perturbed, and the image scale (the share of the image's width that a
50 cm object takes, which the invariants do not see but pixel noise does), on every labelled
rig.

Each reading is tested by Monte Carlo against fingerprints of the printed tables
(:data:`FINGERPRINTS`), every test two-sided (a reading too quiet is as incompatible as one too
noisy), with p = (r + 1) / (n + 1).  The fingerprints fall in two sets: the reading is chosen on
the *selection* set (Tables I, III and IV) and checked on the *validation* set (Tables II and V
and the asterisks), which played no part in the choice; each set's fingerprints are combined by
their smallest p, calibrated by the same Monte Carlo (:func:`combined_p`).  Every reading tried
stays in the table, and the number tried stands beside the best.
"""

from __future__ import annotations

import functools
import itertools
import pathlib
import sys
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..batch import solve_three_views_batch
from .experiments import NOISE_LEVELS, TABLE_I_TRIPLETS, TABLE_II_TRIPLETS, ground_truth
from .noise_readings import NoiseReading, TABLE_NOISE_TRIPLETS, _experiment_problems
from .paper_tables import load_paper_table

__all__ = ["FACTORS", "FINGERPRINTS", "SELECTION", "VALIDATION", "SEARCH_DRAWS", "SEARCH_SEED",
           "SEARCH_FILE", "Reading", "crossed_readings", "scaled_views", "views_at", "simulate",
           "simulate_many", "paper_fingerprints", "two_sided_p", "combined_p", "judge_reading",
           "search", "summary_by_rig", "passing_levels", "best_readings", "FAMILIES", "choose", "validate", "judged_readings", "independent_counterpart",
           "entry_bands", "entry_verdicts", "search_verdict", "load_search", "format_search",
           "main"]

#: The factors the text leaves open and the levels tried for each (crossed).
FACTORS = {
    "distribution": ("uniform", "gaussian", "signs"),
    "width": ("half-width", "width"),
    "views": ("independent", "mixed-50", "mixed-90", "shared"),
    "levels": ("scaled", "fresh"),
    "rounding": ("none", "before", "after"),
    "points": ("all", "sixth", "basis"),
    "fill": (1.0, 0.5, 0.25),
}
_SHARED = {"independent": 0.0, "mixed-50": 0.5, "mixed-90": 0.9, "shared": 1.0}
_POINTS = {"all": (1, 2, 3, 4, 5, 6), "sixth": (6,), "basis": (1, 2, 3, 4, 5)}
_TABLE_I_LEVEL = 1.5
_OBJECT_CM, _IMAGE_PX = 50.0, 512

#: Each fingerprint of the printed tables, its set, and what it measures.
FINGERPRINTS = {
    "linearity_III_IV": ("selection", "log10 of the mean (1 - R^2) of d = b k through the origin, "
                         "Tables III-IV's six series"),
    "spread_I": ("selection", "log10 of the geometric mean of Table I's sigma/mean"),
    "offset_I": ("selection", "log10 of the relative distance of Table I's mean from the truth"),
    "magnitude_III_V": ("selection", "log10 of the geometric mean |computed - truth| over the 54 "
                        "entries of Tables III-V"),
    "linearity_V": ("validation", "log10 of the mean (1 - R^2), Table V's three series"),
    "agreement_II": ("validation", "log10 of the geometric mean sd of Table II's four true roots"),
    "asterisks": ("validation", "the printed unique/multiple pattern of Tables I, III-V "
                  "(its Monte Carlo log-likelihood)"),
    "counts_II": ("validation", "Table II's numbers of real roots 3, 1, 3, 1 (log-likelihood)"),
}
#: Realisations per reading in the full search, and its seed (the validation uses others).
SEARCH_DRAWS, SEARCH_SEED = 100, 0
SELECTION = tuple(k for k, (s, _) in FINGERPRINTS.items() if s == "selection")
VALIDATION = tuple(k for k, (s, _) in FINGERPRINTS.items() if s == "validation")


@dataclass(frozen=True)
class Reading:
    """One reading: a level of every factor of :data:`FACTORS`.

    Examples
    --------
    >>> r = Reading("uniform", "width", "shared", "scaled", "none", "all", 0.5)
    >>> r.name, r.noise().width, r.noise().shared
    ('uniform/width/shared/scaled/none/all/fill 0.5', 0.5, 1.0)
    """

    distribution: str = "uniform"
    width: str = "half-width"
    views: str = "independent"
    levels: str = "fresh"
    rounding: str = "none"
    points: str = "all"
    fill: float = 1.0

    def __post_init__(self):
        for factor, levels in FACTORS.items():
            if getattr(self, factor) not in levels:
                raise ValueError(f"`{factor}` must be one of {list(levels)}, "
                                 f"got {getattr(self, factor)!r}")

    @property
    def name(self) -> str:
        return "/".join([self.distribution, self.width, self.views, self.levels, self.rounding,
                         self.points, f"fill {self.fill:g}"])

    def noise(self) -> NoiseReading:
        """The :class:`sixpoint.study.noise_readings.NoiseReading` that draws its noise."""
        return NoiseReading(self.name, self.name, self.distribution,
                            1.0 if self.width == "half-width" else 0.5, _SHARED[self.views],
                            self.levels == "scaled", _POINTS[self.points],
                            None if self.rounding == "none" else self.rounding)

    def factors(self) -> dict:
        return {factor: getattr(self, factor) for factor in FACTORS}


def crossed_readings() -> list:
    """Every combination of the factors' levels (:data:`FACTORS`).

    Examples
    --------
    >>> len(crossed_readings())
    1296
    """
    return [Reading(*levels) for levels in itertools.product(*FACTORS.values())]


def scaled_views(views, fill, radius_cm, focal_px, centre=_IMAGE_PX / 2) -> np.ndarray:
    """``views`` (9, 6, 2) of a rig at ``radius_cm`` with ``focal_px``, rescaled about the image
    centre so that a 50 cm object at the rig's distance spans ``fill`` of the 512 px image.

    Examples
    --------
    >>> v = np.full((9, 6, 2), 356.0)
    >>> scaled_views(v, 0.5, 100.0, 1024.0)[0, 0].tolist()   # 1024 px focal: 50 cm = 512 px
    [306.0, 306.0]
    """
    scale = fill * _IMAGE_PX * radius_cm / (_OBJECT_CM * focal_px)
    return centre + scale * (np.asarray(views, dtype=float) - centre)


def simulate(views, reading, draws=200, rng=0, workers=1) -> dict:
    """``draws`` realisations of Tables I-V under ``reading`` on exact ``views`` (9, 6, 2) at the
    reading's scale (the views are taken as they are; see :func:`scaled_views`).

    Returns a dict of arrays over the realisations: ``one`` (draws, 7, 3) and ``two`` (draws, 4, 3)
    closest solutions, ``two_counts`` (draws, 4), ``noise`` (draws, 3, 6, 3) and
    ``noise_unique`` (draws, 3, 6), ``one_unique`` (draws, 7).

    Examples
    --------
    >>> from sixpoint.study.experiments import exact_views
    >>> out = simulate(exact_views(), Reading(), draws=3)
    >>> out["noise"].shape, out["two_counts"].shape
    ((3, 3, 6, 3), (3, 4))
    """
    return simulate_many([views], [reading], draws, rng, workers)[0]


def simulate_many(views, readings, draws=200, rng=0, workers=1) -> list:
    """:func:`simulate` of each ``(views[i], readings[i])``, every problem of them all solved in
    one batch call (threads over its chunks with ``workers``); each reading draws from its own
    generator seeded ``rng`` (common random numbers across readings).

    Examples
    --------
    >>> from sixpoint.study.experiments import exact_views
    >>> a, b = simulate_many([exact_views()] * 2, [Reading(), Reading(views="shared")], draws=4)
    >>> a["one"].shape, bool(np.all(a["noise"][:, :, 0] != b["noise"][:, :, 0]))
    ((4, 7, 3), True)
    """
    blocks, labels = [], None
    for view, reading in zip(views, readings):
        noise = reading.noise() if isinstance(reading, Reading) else reading
        problems, labels = _experiment_problems(np.asarray(view, float), noise,
                                                np.random.default_rng(rng), draws)
        blocks.append(problems)
    problems = np.stack(blocks)                                        # (G, draws, P, 3, 6, 2)
    result = solve_three_views_batch(problems.reshape((-1,) + problems.shape[3:]),
                                     workers=workers)
    shape = problems.shape[:3]
    closest = result.closest(_truth()).reshape(shape + (3,))
    counts = result.counts.reshape(shape)
    index = {label: j for j, label in enumerate(labels)}
    one = [index["one_two", t, _TABLE_I_LEVEL] for t in TABLE_I_TRIPLETS]
    two = [index["one_two", t, _TABLE_I_LEVEL] for t in TABLE_II_TRIPLETS]
    noise_index = np.array([[index["noise", t, k] for k in NOISE_LEVELS]
                            for t in TABLE_NOISE_TRIPLETS])
    return [{"one": c[:, one], "one_unique": n[:, one] == 1, "two": c[:, two],
             "two_counts": n[:, two], "noise": c[:, noise_index],
             "noise_unique": n[:, noise_index] == 1} for c, n in zip(closest, counts)]


def _log_nonlinearity(deviation):
    """log10 of the mean (1 - R^2) of ``d = b k`` over the series (..., series, levels)."""
    k = np.asarray(NOISE_LEVELS, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        squares = np.sum(deviation ** 2, axis=-1)
        r2 = (deviation @ k) ** 2 / ((k @ k) * squares)
        r2 = np.where(squares < len(k) * _FLOOR ** 2, 1.0, r2)    # exact to rounding: linear
        return np.log10(np.mean(np.clip(1 - r2, 1e-12, None), axis=-1))


@functools.cache
def _asterisk_mask():
    """Which entries of Table I (rows with consistent asterisks) carry an asterisk, and those
    of Tables III-V: (7,) valid mask, (7,) printed, (3, 6) printed."""
    one = load_paper_table(1).iloc[:7]
    marks = one[["unique_alpha", "unique_beta", "unique_gamma"]].astype(bool).to_numpy()
    consistent = marks.all(axis=1) | ~marks.any(axis=1)
    noise = np.stack([load_paper_table(n)["unique"].astype(bool).to_numpy() for n in (3, 4, 5)])
    return consistent, marks.all(axis=1), noise


@functools.cache
def _printed_tables():
    names = ["alpha", "beta", "gamma"]
    one = load_paper_table(1).iloc[:7][names].astype(float).to_numpy()
    two_table = load_paper_table(2)
    two = two_table.loc[[1, 3, 5, 7], names].astype(float).to_numpy()     # bold in the paper
    counts = np.array([np.sum(two_table["triplet"] == ",".join(map(str, t)))
                       for t in TABLE_II_TRIPLETS])
    noise = np.stack([load_paper_table(n)[names].astype(float).to_numpy() for n in (3, 4, 5)])
    consistent, one_unique, noise_unique = _asterisk_mask()
    return {"one": one, "one_unique": one_unique, "two": two, "two_counts": counts,
            "noise": noise, "noise_unique": noise_unique}


#: Deviations and spreads below this are taken as this: a realisation whose noise cancels
#: exactly (discrete readings can leave a problem unperturbed) is exact to rounding, and the
#: logarithm of a rounding error is no fingerprint (it differs from one machine to another).
_FLOOR = 1e-9


def _log10(x):
    return np.log10(np.maximum(x, _FLOOR))


@functools.cache
def _truth():
    return ground_truth()


def _statistics(tables) -> dict:
    """The continuous fingerprints of one or many realisations (leading axes kept)."""
    truth = _truth()
    one, two, noise = (np.asarray(tables[k], float) for k in ("one", "two", "noise"))
    deviation = noise - truth                                            # (..., 3, 6, 3)
    mean = one.mean(axis=-2)
    with np.errstate(divide="ignore", invalid="ignore"):
        spread = np.mean(_log10(np.abs(one.std(axis=-2, ddof=1) / mean)), axis=-1)
        offset = _log10(np.linalg.norm(mean - truth, axis=-1) / np.linalg.norm(truth))
        agreement = np.mean(_log10(two.std(axis=-2, ddof=1)), axis=-1)
        magnitude = np.mean(_log10(np.abs(deviation)), axis=(-3, -2, -1))
    series = np.swapaxes(deviation, -1, -2)                            # (..., 3, 3, 6)
    return {"linearity_III_IV": _log_nonlinearity(series[..., :2, :, :].reshape(
                series.shape[:-3] + (6, 6))),
            "spread_I": spread, "offset_I": offset, "magnitude_III_V": magnitude,
            "linearity_V": _log_nonlinearity(series[..., 2, :, :]),
            "agreement_II": agreement}


@functools.cache
def _paper_fingerprints() -> dict:
    return {k: float(v) for k, v in _statistics(_printed_tables()).items()}


def paper_fingerprints() -> dict:
    """The continuous fingerprints of the printed tables (:data:`FINGERPRINTS`).

    Examples
    --------
    >>> f = paper_fingerprints()
    >>> round(float(f["spread_I"]), 3), round(float(f["magnitude_III_V"]), 2)
    (-2.083, -1.97)
    """
    return dict(_paper_fingerprints())


def two_sided_p(sample, observed) -> float:
    """Monte Carlo two-sided p-value: ``min(1, 2 min(P(X <= x), P(X >= x)))`` with each tail
    counted as (r + 1) / (n + 1).  A realisation whose value is NaN (no real solution where the
    fingerprint needs one, unlike the paper) stays in n but is never counted as extreme.

    Examples
    --------
    >>> two_sided_p(np.arange(99.0), 98.0)        # the largest of 100: 2 * 2 / 100
    0.04
    >>> two_sided_p(np.arange(99.0), 49.0)
    1.0
    >>> two_sided_p(np.full(99, np.nan), 0.0)     # no realisation like the paper
    0.02
    """
    sample = np.asarray(sample, float)
    n = len(sample)
    low = (np.sum(sample <= observed) + 1) / (n + 1)
    high = (np.sum(sample >= observed) + 1) / (n + 1)
    return float(min(1.0, 2 * min(low, high)))


def _own_two_sided(sample):
    """Each realisation's two-sided p against the others (n,) by the same rule; NaN where its
    own value is NaN."""
    sample = np.asarray(sample, float)
    n = len(sample)
    finite = ~np.isnan(sample)
    values = np.sort(sample[finite])
    p = np.full(sample.shape, np.nan)
    x = sample[finite]
    low = np.searchsorted(values, x, side="right") / n                  # itself counts as +1
    high = (len(values) - np.searchsorted(values, x, side="left")) / n
    p[finite] = np.minimum(1.0, 2 * np.minimum(low, high))
    return p


def _pattern_loglik(sample, observed):
    """Log-likelihood of each realisation's pattern (n, J) of categorical entries and of the
    observed pattern (J,), under the realisations' own frequencies (add-half smoothing)."""
    sample, observed = np.asarray(sample), np.asarray(observed)
    n, J = sample.shape
    categories = np.unique(np.concatenate([sample.ravel(), observed]))
    frequency = np.stack([(np.sum(sample == c, axis=0) + 0.5) / (n + 0.5 * len(categories))
                          for c in categories])                          # (C, J)
    log_frequency = np.log(frequency)
    own = log_frequency[np.searchsorted(categories, sample), np.arange(J)].sum(axis=1)
    paper = log_frequency[np.searchsorted(categories, observed), np.arange(J)].sum()
    return own, float(paper)


def _pattern_p(own, observed):
    """p = (#{realisations at most as likely as the paper} + 1) / (n + 1), and each
    realisation's own p against the others."""
    n = len(own)
    p = (np.sum(own <= observed) + 1) / (n + 1)
    ranks = np.searchsorted(np.sort(own), own, side="right") / n
    return float(p), ranks


def combined_p(own_p, observed_p) -> float:
    """The smallest of a set's p-values, calibrated by the Monte Carlo: the share (r + 1) / (n + 1)
    of realisations whose own smallest p (``own_p`` (n, F), each against the others) is at
    most the paper's (``observed_p`` (F,)); a realisation with a NaN p is never counted.

    Examples
    --------
    >>> own = np.array([[0.5, 0.9], [0.02, 0.6], [0.8, 0.04], [0.3, np.nan]])
    >>> combined_p(own, [0.04, 0.7])          # realisations 2 and 3 as extreme: 3 / 5
    0.6
    """
    own = np.asarray(own_p, float)
    counted = ~np.isnan(own).any(axis=1)
    smallest = own[counted].min(axis=1) if counted.any() else np.array([])
    observed = float(np.min(observed_p))
    return float((np.sum(smallest <= observed) + 1) / (len(own) + 1))


def judge_reading(sample: dict) -> dict:
    """Every fingerprint's two-sided p of the printed tables against ``sample``
    (:func:`simulate`), the two sets' calibrated combined p, and the Monte Carlo median of the
    magnitude ratio (printed |d| against simulated, geometric mean over Tables III-V).

    Examples
    --------
    >>> from sixpoint.study.experiments import exact_views
    >>> result = judge_reading(simulate(exact_views(), Reading(), draws=20))
    >>> sorted(k for k in result if k.startswith("p_"))[:3]
    ['p_agreement_II', 'p_asterisks', 'p_counts_II']
    """
    paper = paper_fingerprints()
    printed = _printed_tables()
    statistics = _statistics(sample)
    p, own = {}, {}
    for name, values in statistics.items():
        p[name] = two_sided_p(values, paper[name])
        own[name] = _own_two_sided(values)
    consistent, _, _ = _asterisk_mask()
    pattern = np.concatenate([sample["one_unique"][:, consistent],
                              sample["noise_unique"].reshape(len(sample["one"]), -1)], axis=1)
    observed = np.concatenate([printed["one_unique"][consistent], printed["noise_unique"].ravel()])
    own_ll, observed_ll = _pattern_loglik(pattern.astype(int), observed.astype(int))
    p["asterisks"], own["asterisks"] = _pattern_p(own_ll, observed_ll)
    own_ll, observed_ll = _pattern_loglik(sample["two_counts"], printed["two_counts"])
    p["counts_II"], own["counts_II"] = _pattern_p(own_ll, observed_ll)
    result = {f"p_{name}": p[name] for name in FINGERPRINTS}
    for label, names in (("selection", SELECTION), ("validation", VALIDATION)):
        result[f"p_{label}"] = combined_p(np.column_stack([own[n] for n in names]),
                                          [p[n] for n in names])
    magnitude = statistics["magnitude_III_V"]
    result["magnitude_ratio"] = (float(10 ** (np.nanmedian(magnitude) - paper["magnitude_III_V"]))
                                 if (~np.isnan(magnitude)).any() else float("nan"))
    result["missing"] = float(np.mean(np.isnan(sample["noise"]).any(axis=(1, 2, 3))))
    return result


def views_at(rig_views_, rig_label, fill) -> np.ndarray:
    """A labelled rig's exact views (9, 6, 2) at image scale ``fill`` (see :func:`scaled_views`).

    Examples
    --------
    >>> from sixpoint.study.rig_fit import load_rigs
    >>> v = views_at(load_rigs()["in_view"], "in_view", 0.5)
    >>> bool(np.ptp(v) < np.ptp(load_rigs()["in_view"]))
    True
    """
    return scaled_views(rig_views_, fill, *_rig_scale(rig_label))


@functools.cache
def _rig_scale(label):
    from .rig_fit import rig_parameters, variant_overrides
    parameters = rig_parameters(**variant_overrides(label))
    return parameters["radius_cm"], parameters["focal_px"]


def search(rigs: dict, readings=None, draws=200, rng=0, workers=1, progress=None):
    """:func:`judge_reading` of every reading (default :func:`crossed_readings`) on every rig
    (label -> exact views (9, 6, 2) at the rig's own focal length): one row per reading and
    rig, with a column per factor, every p and the magnitude ratio; ``progress`` optionally
    wraps the groups of readings solved together (a progress bar).

    Examples
    --------
    >>> from sixpoint.study.rig_fit import load_rigs
    >>> table = search({"in_view": load_rigs()["in_view"]}, [Reading()], draws=10)
    >>> table.loc[0, "rig"], table.loc[0, "distribution"], float(table.loc[0, "fill"])
    ('in_view', 'uniform', 1.0)
    """
    readings = crossed_readings() if readings is None else list(readings)
    pairs = [(label, reading) for label in rigs for reading in readings]
    return _judged(pairs, rigs, draws, rng, workers, progress=progress)


def _judged(pairs, rigs, draws, rng, workers, group=16, progress=None):
    """Judge ``pairs`` of (rig label, reading), ``group`` readings solved per batch call;
    ``progress`` optionally wraps the groups (a progress bar)."""
    records = []
    starts = range(0, len(pairs), group)
    for start in (starts if progress is None else progress(starts)):
        chunk = pairs[start:start + group]
        views = []
        for label, reading in chunk:
            views.append(views_at(rigs[label], label, reading.fill))
        samples = simulate_many(views, [reading for _, reading in chunk], draws, rng, workers)
        records += [{"rig": label, **reading.factors(), **judge_reading(sample)}
                    for (label, reading), sample in zip(chunk, samples)]
    return pd.DataFrame.from_records(records)


def summary_by_rig(table: pd.DataFrame, alpha=0.05) -> pd.DataFrame:
    """Per rig: readings tried, those the selection fingerprints do not reject at ``alpha``
    (two-sided, calibrated), the largest selection p, and those also not rejected by the
    validation fingerprints (on the search's own realisations).

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["a", "a", "b"], "p_selection": [0.5, 0.01, 0.2],
    ...                   "p_validation": [0.01, 0.3, 0.4]})
    >>> summary_by_rig(t).to_dict("records")[0]
    {'rig': 'a', 'readings': 2, 'selection p > 0.05': 1, 'largest selection p': 0.5, 'both p > 0.05': 0}
    """
    rows = []
    for rig, rows_ in table.groupby("rig", sort=False):
        kept = rows_["p_selection"] > alpha
        rows.append({"rig": rig, "readings": len(rows_), f"selection p > {alpha:g}": int(kept.sum()),
                     "largest selection p": float(rows_["p_selection"].max()),
                     f"both p > {alpha:g}": int((kept & (rows_["p_validation"] > alpha)).sum())})
    return pd.DataFrame.from_records(rows)


def passing_levels(table: pd.DataFrame, alpha=0.05) -> pd.DataFrame:
    """For each level of each factor (and rig): the readings tried and those the selection
    fingerprints do not reject at ``alpha``.

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["a", "b"], **{f: [v[0], v[-1]] for f, v in FACTORS.items()},
    ...                   "p_selection": [0.2, 0.01]})
    >>> passing_levels(t).to_dict("records")[0]
    {'factor': 'rig', 'level': 'a', 'tried': 1, 'selection p > 0.05': 1}
    """
    rows = []
    for factor in ("rig", *FACTORS):
        levels = list(dict.fromkeys(table[factor])) if factor == "rig" else FACTORS[factor]
        for level in levels:
            chosen = table[table[factor] == level]
            rows.append({"factor": factor, "level": level, "tried": int(len(chosen)),
                         f"selection p > {alpha:g}": int((chosen["p_selection"] > alpha).sum())})
    return pd.DataFrame.from_records(rows)


def best_readings(table: pd.DataFrame, n=5) -> pd.DataFrame:
    """The ``n`` rows of :func:`search` with the largest selection p (ties: the magnitude
    ratio nearest 1), chosen on the selection fingerprints only.

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["a", "b", "c"], "p_selection": [0.2, 0.6, 0.6],
    ...                   "magnitude_ratio": [1.0, 3.0, 1.1]})
    >>> best_readings(t, 2)["rig"].tolist()
    ['c', 'b']
    """
    key = pd.DataFrame({"p": table["p_selection"],
                        "ratio": -np.abs(np.log(table["magnitude_ratio"]))})
    order = key.sort_values(["p", "ratio"], ascending=False, kind="stable").index[:n]
    return table.loc[order]


def _reading_of(row) -> Reading:
    return Reading(*(row[f] for f in FACTORS))


def validate(rows: pd.DataFrame, rigs: dict, draws=1000, rng=1, workers=1) -> pd.DataFrame:
    """The rows of :func:`search` tested again on ``draws`` fresh realisations (seed ``rng``,
    not the search's): every p, both sets' combined p and the magnitude ratio.

    Examples
    --------
    >>> from sixpoint.study.rig_fit import load_rigs
    >>> rows = pd.DataFrame([{"rig": "in_view", **Reading().factors()}])
    >>> validate(rows, load_rigs(), draws=10)["p_validation"].between(0, 1).all()
    np.True_
    """
    pairs = [(row["rig"], _reading_of(row)) for _, row in rows.iterrows()]
    judged = _judged(pairs, rigs, draws, rng, workers)
    for column in ("family", "tried"):
        if column in rows:
            judged[column] = rows[column].to_numpy()
    return judged


def judged_readings(validated: pd.DataFrame) -> dict:
    """The readings every printed number and claim is judged under: the best of each family of
    :func:`choose` (first rows of :func:`validate`'s table) and independent noise (the plain
    reading, :func:`independent_counterpart`) on the first one's rig and image scale; label ->
    ``(rig label, Reading)``.

    Examples
    --------
    >>> v = pd.DataFrame([{"rig": "r", **Reading(views="shared").factors(), "family": "every reading"}])
    >>> list(judged_readings(v))
    ['every reading', 'independent']
    """
    judged = {}
    for family, rows in validated.groupby("family", sort=False):
        judged[family] = (rows.iloc[0]["rig"], _reading_of(rows.iloc[0]))
    rig, first = next(iter(judged.values()))
    judged["independent"] = (rig, independent_counterpart(first))
    return judged


def independent_counterpart(reading: Reading) -> Reading:
    """The plain reading of the text at the same image scale: independent U(-k, k) on every
    coordinate of every point, a fresh draw per level, nothing rounded.

    Examples
    --------
    >>> independent_counterpart(Reading("signs", "width", "shared", "scaled", "after", "sixth",
    ...                                 0.5)).name
    'uniform/half-width/independent/fresh/none/all/fill 0.5'
    """
    return Reading(fill=reading.fill)


def entry_bands(rig_views_, rig_label, reading, draws=1000, rng=2, workers=1) -> pd.DataFrame:
    """Every printed entry of Tables I-V beside the central 95 % Monte Carlo band of the same
    entry under ``reading`` on the rig: one row per entry (table, row, invariant, printed,
    low, high, inside; ``printed_abs``, ``abs_low``, ``abs_high`` the same for
    ``|value - truth|``) and, for entries that carry the uniqueness, the printed asterisk and
    the Monte Carlo share unique.

    Examples
    --------
    >>> from sixpoint.study.rig_fit import load_rigs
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


#: The families a best is chosen in: every reading tried, and those that keep the text's
#: "All images points are perturbed" (Sec. VI-A.2).
FAMILIES = {"every reading": None, "all points perturbed": ("points", "all")}


def choose(table: pd.DataFrame, n=5) -> pd.DataFrame:
    """The ``n`` best rows of each family of :data:`FAMILIES` on the selection fingerprints
    (:func:`best_readings`), with a ``family`` column and ``tried`` (the family's size).

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["a", "b"], "points": ["sixth", "all"],
    ...                   "p_selection": [0.9, 0.4], "magnitude_ratio": [1.0, 2.0]})
    >>> choose(t, 1)[["family", "rig", "tried"]].values.tolist()
    [['every reading', 'a', 2], ['all points perturbed', 'b', 1]]
    """
    frames = []
    for family, condition in FAMILIES.items():
        rows = table if condition is None else table[table[condition[0]] == condition[1]]
        frames.append(best_readings(rows, n).assign(family=family, tried=len(rows)))
    return pd.concat(frames, ignore_index=True)


def search_verdict(table: pd.DataFrame, validated: pd.DataFrame, alpha=0.05) -> str:
    """The search's verdict in words: how many readings were tried, how many the selection
    fingerprints do not reject, and per family the best one with its selection p on fresh
    realisations and its held-out validation.

    ``validated``: :func:`validate` of :func:`choose` (its ``family`` and ``tried`` columns).

    Examples
    --------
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
    name = min(names, key=lambda n: row[f"p_{n}"])
    return f"{name} (p = {row[f'p_{name}']:.3f})"


#: Where :func:`main` writes the search and the notebook reads it.
SEARCH_FILE = "noise_readings.csv"


def load_search(directory=None) -> pd.DataFrame:
    """The search's table as :func:`main` wrote it (``figures/noise_readings.csv``).

    Examples
    --------
    >>> table = load_search()
    >>> {"rig", "p_selection", "p_validation", *FACTORS} <= set(table.columns)
    True
    """
    from .report import FIGURES_DIR
    directory = FIGURES_DIR if directory is None else directory
    return pd.read_csv(pathlib.Path(directory) / SEARCH_FILE)


def format_search(table: pd.DataFrame) -> str:
    """The table as CSV with the digits the Monte Carlo determines: p-values (counts over
    ``n + 1``) to 4 decimals, ratios to 4 significant digits.

    Examples
    --------
    >>> t = pd.DataFrame({"rig": ["r"], "p_selection": [1 / 3], "magnitude_ratio": [2.345678]})
    >>> format_search(t).splitlines()[1]
    'r,0.3333,2.346'
    """
    out = table.copy()
    for column in out.columns:
        if column.startswith("p_") or column == "missing":
            out[column] = out[column].map(lambda v: f"{v:.4f}")
        elif column == "magnitude_ratio":
            out[column] = out[column].map(lambda v: f"{v:.4g}")
    return out.to_csv(index=False, lineterminator="\n")


def main(argv=None) -> int:
    """``python -m sixpoint.study.protocol_search [--draws N] [--out DIR]``: the full crossed
    search on every labelled rig, written to ``DIR/noise_readings.csv`` (``make reproduce``
    runs it before the notebooks), with a progress bar on standard error.

    Examples
    --------
    >>> main(["--draws", "0"])
    Traceback (most recent call last):
    ...
    SystemExit: --draws must be at least 10
    """
    import argparse

    from .report import FIGURES_DIR
    from .rig_fit import load_rigs

    parser = argparse.ArgumentParser(prog="python -m sixpoint.study.protocol_search",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--draws", type=int, default=SEARCH_DRAWS)
    parser.add_argument("--out", type=pathlib.Path, default=FIGURES_DIR)
    parser.add_argument("--workers", type=int, default=-1)
    args = parser.parse_args(argv)
    if args.draws < 10:
        raise SystemExit("--draws must be at least 10")
    from tqdm.auto import tqdm
    table = search(load_rigs(), draws=args.draws, rng=SEARCH_SEED, workers=args.workers,
                   progress=lambda groups: tqdm(groups, desc="groups of 16 readings",
                                                file=sys.stderr,
                                                mininterval=0.1 if sys.stderr.isatty() else 10))
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / SEARCH_FILE).write_text(format_search(table))
    print(f"{len(table)} readings x rigs written to {args.out / SEARCH_FILE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
