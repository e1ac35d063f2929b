"""The mixed model fitted jointly: the rig, the shared pattern and the size of the independent
part together, by the model's Monte Carlo likelihood of the 51 printed values it sees.

:mod:`.mixed_fit` judges the mixed model (view v at level k is its exact projection plus
k (P + s Z_v)) with the rig and the pattern held at the shared fit's (:mod:`.forensic`), which
minimise the squared residuals of a model without an independent part.  Here all 23
parameters -- the 10 of the rig, the 12 of P and log10 s -- maximise the mixed model's own
synthetic log-likelihood (:func:`.mixed_fit.synthetic_loglik`, on :func:`.mixed_fit.summary_scale`)
of the 51 printed values of Tables I, III and IV:

- the same realisations Z at every parameter value (common random numbers, seed
  :data:`FIT_RNG`), so that the objective is a deterministic function of the parameters and a
  derivative-free search (Powell's method, within the text's bounds) can follow it;
- a realisation in which some fitted problem has no real solution is one the printed tables
  rule out: the likelihood is multiplied by the share of realisations without one;
- the images' overflow penalised as in the shared fit (:func:`.forensic.residuals`'s last 9
  terms, half their squares subtracted).

The fit never sees Table V, Table II or any asterisk: :func:`.mixed_fit.held_out_on_the_set` at the
joint fit tests them, as at the shared fit.  The likelihood the search maximises is checked on
fresh realisations (seed :data:`CHECK_RNG`): a fit that exploits its own draws does not hold
there.
"""

from __future__ import annotations

import json
import pathlib
import sys

import numpy as np
import pandas as pd
from scipy.optimize import minimize

from ..paper_tables import DATA_DIR
from .fit.forensic import (_HIGH, _LOW, _PATTERN_BOUND, PARAMETERS, _fitted_list, _in_image,
                       _overflow, _row, _split, _x, exact_views, load_fit, printed_fitted)
from .mixed_fit import (LIKELIHOOD_DRAWS, TEST_DRAWS, _realisations, _solved, goodness_of_fit,
                        held_out_on_the_set, likelihood_profile, set_verdicts, size_set,
                        summary_scale, synthetic_loglik)

__all__ = ["JOINT_FILE", "FIT_RNG", "CHECK_RNG", "S_BOUNDS", "JOINT_SETTINGS", "SEARCH_SCALES",
           "loglik", "joint_fit", "s_profile", "write_joint", "load_joint", "load_profile",
           "runs_table", "compare", "parameters_moved", "judge", "summary", "profile_verdicts",
           "main"]

#: Where :func:`write_joint` keeps the joint fit.
JOINT_FILE = DATA_DIR / "rig" / "mixed_fit.json"
#: The seed of the realisations the search uses (the likelihood profile of :mod:`.mixed_fit`
#: uses 0 too, so that the start is its optimum).
FIT_RNG = 0
#: The seed of the fresh realisations the fit is checked on.
CHECK_RNG = 7
#: The range of the independent part's size s (px per unit of k), as :data:`.mixed_fit.S_GRID`.
S_BOUNDS = (1e-3, 1.0)
#: The search: Powell's method from the shared fit (its best ``starts`` optima under the text's
#: bounds), each with the s of largest likelihood on the grid, at most ``max_evaluations``
#: likelihoods each; the best ``restarted`` runs restarted from their optima (Powell's
#: directions reset, the same budget) until a restart gains less than ``restart_gain`` in
#: log-likelihood or ``max_restarts`` are done; then the best run's rig and pattern fitted again
#: with s held at each of ``profile_sizes``, sizes the calibrated test of the fitted values allows.
JOINT_SETTINGS = {"starts": 5, "max_evaluations": 6000, "draws": LIKELIHOOD_DRAWS,
                  "restarted": 2, "restart_gain": 0.5, "max_restarts": 3,
                  "profile_sizes": (0.0562, 0.1)}


#: The search's unit along each parameter: 0.2 cm or degree for the rig, 0.05 px for the
#: pattern, 0.01 in log10 s -- about where the likelihood falls by one from the shared fit --
#: so that each line search of Powell's method starts at the scale of the likelihood's peak.
SEARCH_SCALES = np.r_[np.full(10, 0.2), np.full(12, 0.05), 0.01]
#: Outside the bounds the parameters are clipped to them and the excess penalised, by this much
#: per squared search unit: the line searches stay continuous.
_OUTSIDE = 100.0


def loglik(x, s, direction, draws=LIKELIHOOD_DRAWS, rng=FIT_RNG, z=None) -> dict:
    """The objective of the joint fit at rig and pattern ``x`` (22,) and size ``s``: the
    synthetic log-likelihood of the 51 printed values (``synthetic``), the log of the share of
    realisations in which every fitted problem has a real solution (``complete``), the overflow
    penalty (``overflow``, half the squared overflow terms of :func:`.forensic.residuals`) and
    their sum ``total`` = synthetic + complete - overflow, on ``draws`` realisations of seed
    ``rng`` (or the given ``z``).

    Examples
    --------
    >>> best = load_fit().iloc[0]
    >>> out = loglik(_x(best), 0.03, int(best["direction"]), draws=200)
    >>> sorted(out), bool(np.isfinite(out["total"]))
    (['complete', 'overflow', 'synthetic', 'total'], True)
    """
    if not s > 0:
        raise ValueError(f"`s` must be positive, got {s}")
    theta, pattern = _split(x)
    views = exact_views(theta, direction)
    z = _realisations(draws, rng) if z is None else z
    closest, _ = _solved(views, pattern, s, z, _fitted_list())
    sample = summary_scale(closest).reshape(len(z), -1)
    share = float(np.mean(~np.isnan(sample).any(axis=1)))
    complete = float(np.log(share)) if share > 0 else float("-inf")
    synthetic = synthetic_loglik(sample, summary_scale(printed_fitted()).ravel())
    overflow = float(0.5 * np.sum(_in_image(views) ** 2))
    return {"synthetic": synthetic, "complete": complete, "overflow": overflow,
            "total": float(synthetic + complete - overflow)}


def _bounds():
    low = np.r_[_LOW, np.full(12, -_PATTERN_BOUND), np.log10(S_BOUNDS[0])]
    high = np.r_[_HIGH, np.full(12, _PATTERN_BOUND), np.log10(S_BOUNDS[1])]
    return low, high


def joint_fit(start, s0, max_evaluations=3000, draws=LIKELIHOOD_DRAWS, rng=FIT_RNG,
              progress=None, hold_s=False) -> pd.Series:
    """The rig, the pattern and s maximising :func:`loglik` from ``start`` (a row of
    :func:`.forensic.load_fit`) and size ``s0``, by Powell's method within the text's bounds
    (:data:`.forensic.TEXT_BOUNDS`, the pattern within +-100 px, s within :data:`S_BOUNDS`), on
    ``draws`` realisations of seed ``rng`` throughout, in units of :data:`SEARCH_SCALES`.
    Returns a row as
    :func:`.forensic.load_fit`'s with ``s``, ``loglik`` (the maximum), ``start_loglik``,
    ``evaluations``, ``status`` (scipy's: 0 when it converged on its tolerances, 1 when it
    stopped on ``max_evaluations``) and ``gain_last_fifth`` (how much the likelihood rose in the
    last fifth of the evaluations: a search stopped on its budget that still climbs has not
    converged); ``progress`` receives the number of evaluations and the best total so far after
    each evaluation.  With ``hold_s`` the size stays at ``s0`` and only the rig and the pattern
    are fitted (a point of the likelihood's profile in s).

    Examples
    --------
    >>> best = load_fit().iloc[0]
    >>> row = joint_fit(best, 0.03, max_evaluations=30, draws=100)
    >>> bool(row["loglik"] >= row["start_loglik"]), int(row["direction"])
    (True, -1)
    """
    direction = int(start["direction"])
    z = _realisations(draws, rng)
    low, high = _bounds()
    y0 = np.clip(np.r_[_x(start), np.log10(s0)], low, high)
    # the best point evaluated, whatever the search returns when it stops on its budget
    best = {"value": -np.inf, "y": y0, "calls": 0, "history": []}

    free = np.arange(len(y0)) < (len(y0) - 1 if hold_s else len(y0))

    def objective(u):
        wanted = y0.copy()
        wanted[free] += SEARCH_SCALES[free] * u
        y = np.clip(wanted, low, high)
        value = loglik(y[:-1], 10 ** y[-1], direction, z=z)["total"]
        best["calls"] += 1
        if value > best["value"]:
            best.update(value=value, y=y)
            best["history"].append((best["calls"], value))
        if progress is not None:
            progress(best["calls"], best["value"])
        excess = np.sum(((wanted - y) / SEARCH_SCALES)[free] ** 2)
        return (-value if np.isfinite(value) else 1e12) + _OUTSIDE * excess

    start_value = -objective(np.zeros(free.sum()))
    solution = minimize(objective, np.zeros(free.sum()), method="Powell",
                        options={"maxfev": max_evaluations, "xtol": 1e-3, "ftol": 1e-7})
    y = best["y"]
    four_fifths = max([v for n, v in best["history"] if n <= 0.8 * best["calls"]],
                      default=start_value)
    return pd.Series(_row(y[:-1], direction, float("nan"), s=float(10 ** y[-1]),
                          loglik=float(best["value"]), start_loglik=float(start_value),
                          gain_last_fifth=float(best["value"] - four_fifths),
                          evaluations=int(best["calls"]), status=int(solution.status)))


def s_profile(run, sizes=JOINT_SETTINGS["profile_sizes"], max_evaluations=3000,
              draws=LIKELIHOOD_DRAWS, progress=None, report=None) -> pd.DataFrame:
    """The likelihood's profile in s about a joint fit ``run``: at each size of ``sizes`` the
    rig and the pattern fitted again from the run's with s held (:func:`joint_fit`'s
    ``hold_s``), one row per size as :func:`joint_fit` returns them; ``progress`` is
    :func:`joint_fit`'s, ``report`` receives each row.

    Examples
    --------
    >>> table = s_profile(load_joint().iloc[0], sizes=(0.1,), max_evaluations=5, draws=100)
    >>> table["s"].tolist(), bool(table["loglik"].iloc[0] >= table["start_loglik"].iloc[0])
    ([0.1], True)
    """
    settings = {"max_evaluations": max_evaluations, "draws": draws}
    return pd.DataFrame(_map([("profile", run, settings, s) for s in sizes], 1, None, report,
                             progress)).reset_index(drop=True)


def write_joint(settings=None, path=JOINT_FILE, progress=None, report=None, step=None,
                workers=1):
    """Run :func:`joint_fit` from each of the shared fit's best ``starts`` optima (the s of
    largest likelihood on :data:`.mixed_fit.S_GRID` at each), restart the best ``restarted``
    of them (:data:`JOINT_SETTINGS`), then :func:`s_profile` of the best run at
    ``profile_sizes``, and write every run, best first, the profile and the settings to
    ``data/rig/mixed_fit.json``.  ``progress`` wraps the starts, ``report`` receives each
    run's row, ``step`` is :func:`joint_fit`'s ``progress``.  With ``workers`` > 1 the runs,
    the restarts, then the profile's points, go to that many processes (each run's result is
    the same as in one process; ``step`` is then not called).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "joint.json"
    >>> write_joint({"starts": 1, "max_evaluations": 2, "draws": 100}, path)   # doctest: +SKIP
    """
    settings = {**JOINT_SETTINGS, **(settings or {})}
    if workers < 1:
        raise ValueError(f"`workers` must be at least 1, got {workers}")
    starts = load_fit().iloc[:settings["starts"]]
    plan = [row for _, row in starts.iterrows()]
    tasks = [("start", start, settings) for start in plan]
    rows = _map(tasks, workers, progress, report, step)
    _finish(pd.DataFrame(rows), settings, path, report, step, workers)


def _finish(runs, settings, path, report, step, workers):
    """:func:`write_joint` from its first runs (``runs``, in any order) on: the restarts, the
    profile, the file."""
    table = runs.sort_values("loglik", ascending=False, ignore_index=True)
    table["restarts"], table["restart_gain"] = 0, float("nan")
    chosen = min(settings["restarted"], len(table))
    again = _map([("restart", table.iloc[i], settings) for i in range(chosen)],
                 workers, None, report, step)
    table = pd.concat([pd.DataFrame(again), table.iloc[chosen:]], ignore_index=True)
    table = table.sort_values("loglik", ascending=False, ignore_index=True)
    profile = pd.DataFrame(_map([("profile", table.iloc[0], settings, s)
                                 for s in settings["profile_sizes"]], workers, None, report, step))
    pathlib.Path(path).write_text(json.dumps({"settings": settings, "fit_rng": FIT_RNG,
                                              "runs": _records(table),
                                              "profile": _records(profile)}, indent=1) + "\n")


def _map(tasks, workers, progress, report, step):
    """:func:`_run` of each task, in order, in this process or in ``workers`` processes."""
    if workers == 1:
        rows = []
        for task in (tasks if progress is None else progress(tasks)):
            rows.append(_run(*task, step=step))
            if report is not None:
                report(rows[-1])
        return rows
    import concurrent.futures
    import multiprocessing
    with concurrent.futures.ProcessPoolExecutor(
            min(workers, len(tasks)), mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = [pool.submit(_run, *task) for task in tasks]
        for future in (concurrent.futures.as_completed(futures) if progress is None
                       else progress(concurrent.futures.as_completed(futures))):
            if report is not None:
                report(future.result())
        return [future.result() for future in futures]


def _run(kind, start, settings, held_s=None, step=None):
    """One task of :func:`write_joint`: a run from ``start`` (a shared optimum) at the s of
    largest likelihood on the grid (``kind`` "start"), the run ``start`` restarted
    (:func:`_restarted`, "restart"), or a profile point about it with s held at ``held_s``
    ("profile")."""
    if kind == "restart":
        return _restarted(start, settings, step)
    if kind == "profile":
        return joint_fit(start, held_s, settings["max_evaluations"], settings["draws"],
                         progress=step, hold_s=True)
    profile = likelihood_profile(start, draws=settings["draws"], rng=FIT_RNG)
    s0 = float(profile.loc[profile["loglik"].idxmax(), "s"])
    row = joint_fit(start, s0, settings["max_evaluations"], settings["draws"], progress=step)
    row["start_cost"] = float(start["cost"])
    return row


def _restarted(run, settings, step=None):
    """``run`` restarted from its optimum, at most ``max_restarts`` times, until a restart gains
    less than ``restart_gain``: the last optimum, with the first run's start (``start_cost``,
    ``start_loglik``), every evaluation counted, the number of restarts and the last one's gain
    (``restart_gain``; a search that still gains when restarted has not converged)."""
    row = run
    for n in range(1, settings["max_restarts"] + 1):
        again = joint_fit(row, float(row["s"]), settings["max_evaluations"], settings["draws"],
                          progress=step)
        # no gain where both are -inf (no realisation complete at either point)
        gain = (0.0 if again["loglik"] == row["loglik"]
                else float(again["loglik"] - row["loglik"]))
        again["evaluations"] = int(row["evaluations"] + again["evaluations"])
        again["start_loglik"], again["start_cost"] = run["start_loglik"], run["start_cost"]
        again["restarts"], again["restart_gain"] = n, gain
        row = again
        if gain < settings["restart_gain"]:
            break
    return row


def _records(table):
    """Rows as JSON records: integers where they count, ``None`` (null) for a missing float."""
    def value(k, v):
        if isinstance(v, list):
            return v
        if k in ("direction", "evaluations", "status", "restarts"):
            return int(v)
        return None if np.isnan(v) else float(v)
    return [{k: value(k, v) for k, v in row.items() if k != "cost"}
            for _, row in table.iterrows()]


def load_profile(path=JOINT_FILE) -> pd.DataFrame:
    """The committed :func:`s_profile` of the best run (rows as :func:`load_joint`'s).

    Examples
    --------
    >>> load_profile()["s"].tolist()
    [0.0562, 0.1]
    """
    return pd.DataFrame.from_records(json.loads(pathlib.Path(path).read_text())["profile"])


def profile_verdicts(profile, run, draws=TEST_DRAWS) -> pd.DataFrame:
    """Each point of the profile (:func:`load_profile`) beside the run it profiles: its s, its
    likelihood and how far below the run's it lies, how far below it the run's own rig and
    pattern lie at that s (on the search's realisations), the calibrated p of the fitted values at
    that s (:func:`.mixed_fit.goodness_of_fit`) and the held-out entries' combined p
    (:func:`.mixed_fit.held_out_on_the_set`).

    Examples
    --------
    >>> table = profile_verdicts(load_profile().iloc[:1], load_joint().iloc[0], draws=20)
    >>> table.columns.tolist()[:3]
    ['s', 'loglik', 'below the run']
    """
    rows = []
    for n, point in pd.concat([run.to_frame().T, profile], ignore_index=True).iterrows():
        s = float(point["s"])
        tests = _tests_at_own_size(point, draws)
        # the first row is the run itself: 0 by definition (recomputed, a likelihood moves by
        # about 1e-6 with the numeric back-end, and the sign of a zero with it)
        below_held = 0.0 if n == 0 else float(
            run["loglik"] - loglik(_x(run), s, int(run["direction"]), LIKELIHOOD_DRAWS,
                                   FIT_RNG)["total"])
        rows.append({"s": s, "loglik": float(point["loglik"]),
                     "below the run": float(run["loglik"] - point["loglik"]),
                     "below the run, its rig and pattern held": below_held,
                     "fitted values p": tests["p_fitted"], "held-out p": tests["p_held_out"],
                     "held out compatible": tests["compatible"]})
    return pd.DataFrame.from_records(rows)


def runs_table(runs) -> pd.DataFrame:
    """The runs of :func:`load_joint` as notebook 10 shows them: the cost of the shared optimum
    each started from, the likelihood there and at the run's optimum, how much it rose in the
    last fifth of its evaluations, its s, scipy's status, and what its last restart gained
    ("not restarted" for the runs that were not).

    Examples
    --------
    >>> runs_table(load_joint()).columns.tolist()[-1]
    'last restart gained'
    """
    columns = ["start_cost", "start_loglik", "loglik", "gain_last_fifth", "s", "status"]
    table = runs[columns].round(3)
    gained = runs["restart_gain"].round(3).astype(object)
    return table.assign(**{"last restart gained": gained.where(runs["restarts"] > 0,
                                                                "not restarted")})


def load_joint(path=JOINT_FILE) -> pd.DataFrame:
    """The committed runs of :func:`write_joint`, best first: the rig (:data:`.forensic.PARAMETERS`),
    ``pattern``, ``direction``, ``s``, ``loglik`` and how the search went.

    Examples
    --------
    >>> table = load_joint()
    >>> bool(table["loglik"].is_monotonic_decreasing), len(table.iloc[0]["pattern"])
    (True, 12)
    """
    runs = json.loads(pathlib.Path(path).read_text())["runs"]
    return pd.DataFrame.from_records(runs)


def compare(shared, joint, s_shared, draws=LIKELIHOOD_DRAWS) -> pd.DataFrame:
    """The shared fit's rig and pattern at its size ``s_shared`` beside the joint fit: the
    likelihood on the realisations the search used (seed :data:`FIT_RNG`) and on fresh ones
    (seed :data:`CHECK_RNG`), each term of :func:`loglik`, and the parameters fitted.

    Examples
    --------
    >>> best = load_fit().iloc[0]
    >>> table = compare(best, load_joint().iloc[0], 0.0316, draws=200)
    >>> table.index.tolist()[:3]
    ['s', 'parameters', 'printed values fitted']
    """
    columns = {}
    for name, row, s, free in (("shared rig and pattern, s fitted", shared, s_shared, 1),
                               ("all fitted jointly", joint, float(joint["s"]),
                                len(PARAMETERS) + 13)):
        direction = int(row["direction"])
        on_fit = loglik(_x(row), s, direction, draws, FIT_RNG)
        fresh = loglik(_x(row), s, direction, draws, CHECK_RNG)
        columns[name] = {"s": s, "parameters": len(PARAMETERS) + 13,
                         "printed values fitted": int(printed_fitted().size),
                         "parameters fitted to the likelihood": free,
                         "log-likelihood (search's draws)": on_fit["total"],
                         "log-likelihood (fresh draws)": fresh["total"],
                         "of which synthetic (fresh)": fresh["synthetic"],
                         "of which complete (fresh)": fresh["complete"],
                         "of which overflow (fresh)": -fresh["overflow"]}
    return pd.DataFrame(columns)


def parameters_moved(shared, joint, s_shared) -> pd.DataFrame:
    """The shared fit's rig, pattern and size ``s_shared`` beside the joint fit's: each rig
    parameter, the pattern's rms and largest component (px per unit of k), how far each
    pattern's largest change from the shared fit's is (0 for the shared fit itself), the
    largest image under a U(-1, 1) draw could hold the pattern (as
    :func:`.forensic.fit_summary`'s ``fill_for_unit_uniform``), how far the six points fall
    outside the 512 px image at most, and s.

    Examples
    --------
    >>> best = load_fit().iloc[0]
    >>> table = parameters_moved(best, load_joint().iloc[0], 0.0316)
    >>> table.columns.tolist(), table.index[-1]
    (['shared fit', 'joint fit'], 's (px per unit of k)')
    """
    rows = {}
    patterns = [np.asarray(r["pattern"], float) for r in (shared, joint)]
    for name, row, pattern, s in (("shared fit", shared, patterns[0], s_shared),
                                  ("joint fit", joint, patterns[1], float(joint["s"]))):
        rows[name] = {**{p: float(row[p]) for p in PARAMETERS},
                      "pattern rms (px per unit of k)": float(np.sqrt(np.mean(pattern ** 2))),
                      "pattern's largest component": float(np.max(np.abs(pattern))),
                      "largest change of a component": float(np.max(np.abs(pattern
                                                                           - patterns[0]))),
                      "fill for a unit uniform": min(1.0, 1.0 / float(np.max(np.abs(pattern)))),
                      "largest overflow (px)": float(np.max(_overflow(exact_views(
                          _split(_x(row))[0], int(row["direction"]))))),
                      "s (px per unit of k)": s}
    return pd.DataFrame(rows)


def judge(joint, draws=TEST_DRAWS) -> dict:
    """The joint fit judged as :mod:`.mixed_fit` judges the shared fit's rig and pattern: the
    calibrated two-sided test on the fitted values at every size of :data:`.mixed_fit.S_GRID`
    (``test``) and its set of sizes not rejected (``sizes``); under every size of that set the
    held-out entries' bands (``bands``), their combined p (``combined``) and each entry's
    verdict on the set (``verdicts``) -- empty frames where no size is left; and both tests at
    the run's own s (``own``, :func:`_tests_at_own_size`).

    Examples
    --------
    >>> out = judge(load_joint().iloc[0], draws=20)                  # doctest: +SKIP
    >>> sorted(out)                                                  # doctest: +SKIP
    ['bands', 'combined', 'own', 'sizes', 'test', 'verdicts']
    """
    test = goodness_of_fit(joint, draws=draws)
    sizes = size_set(test)
    own = _tests_at_own_size(joint, draws)
    if not sizes["members"]:
        empty = pd.DataFrame()
        return {"test": test, "sizes": sizes, "bands": empty, "combined": empty,
                "verdicts": empty, "own": own}
    bands, combined = held_out_on_the_set(joint, sizes["members"], draws=draws)
    return {"test": test, "sizes": sizes, "bands": bands, "combined": combined,
            "verdicts": set_verdicts(bands), "own": own}


def _tests_at_own_size(point, draws):
    """Both tests at the s of ``point`` (a run or a profile point): the fitted values'
    calibrated p (``p_fitted``), the held-out entries' combined p (``p_held_out``) and whether
    they are compatible (``compatible``)."""
    s = float(point["s"])
    combined = held_out_on_the_set(point, [s], draws=draws)[1].iloc[0]
    return {"p_fitted": float(goodness_of_fit(point, grid=(s,), draws=draws)["p_all"].iloc[0]),
            "p_held_out": float(combined["p_held_out"]),
            "compatible": bool(combined["compatible"])}


def summary(runs, judged) -> pd.DataFrame:
    """One row per run of :func:`write_joint` (``runs``, best first) with its :func:`judge`
    (``judged``, in the same order): the shared optimum it started from (its cost), the
    likelihood reached and its s, both tests at that s (the fitted values' p, the held-out
    entries' combined p), the sizes of the grid the fitted values do not reject, and those at
    which the held-out entries together are compatible (combined p above 0.05), with the
    largest combined p.

    Examples
    --------
    >>> runs = pd.DataFrame({"start_cost": [10.0], "loglik": [50.0], "s": [0.03]})
    >>> judged = [{"sizes": {"range": (0.01, 0.1)}, "own": {"p_fitted": 0.4, "p_held_out": 0.01},
    ...            "combined": pd.DataFrame({"s": [0.01, 0.1], "p_held_out": [0.001, 0.3],
    ...                                      "compatible": [False, True]})}]
    >>> row = summary(runs, judged).iloc[0]
    >>> float(row["held-out p at s"]), row["held out compatible at s"]
    (0.01, '0.1')
    """
    rows = []
    for (_, run), out in zip(runs.iterrows(), judged):
        combined = out["combined"]
        passing = combined[combined["compatible"]]["s"].tolist() if len(combined) else []
        rows.append({"start's cost": float(run["start_cost"]), "loglik": float(run["loglik"]),
                     "s": float(run["s"]), "fitted p at s": out["own"]["p_fitted"],
                     "held-out p at s": out["own"]["p_held_out"],
                     "fitted values: sizes not rejected": out["sizes"]["range"],
                     "held out compatible at s": (", ".join(f"{v:g}" for v in passing)
                                                  or "none"),
                     "largest held-out p": (float(combined["p_held_out"].max())
                                            if len(combined) else float("nan"))})
    return pd.DataFrame.from_records(rows)


def main(argv=None) -> int:
    """``python -m sixpoint.study.simulated.mixed_joint [--starts K] [--evaluations N]
    [--workers W]``: the joint fit and its profile in s, written to ``data/rig/mixed_fit.json``
    (about 9 minutes a run, a restart or a profile point on one core; the runs, the restarts,
    then the profile's points, in ``W`` processes).

    Examples
    --------
    >>> main(["--starts", "0"])
    Traceback (most recent call last):
    SystemExit: --starts, --evaluations and --workers must be at least 1
    """
    import argparse

    from tqdm.auto import tqdm
    parser = argparse.ArgumentParser(prog="python -m sixpoint.study.simulated.mixed_joint",
                                     description="The mixed model fitted jointly.")
    parser.add_argument("--starts", type=int, default=JOINT_SETTINGS["starts"])
    parser.add_argument("--evaluations", type=int, default=JOINT_SETTINGS["max_evaluations"])
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_args(argv)
    if args.starts < 1 or args.evaluations < 1 or args.workers < 1:
        raise SystemExit("--starts, --evaluations and --workers must be at least 1")
    # at most: every start, every restart of the runs restarted, every profile point
    runs = (args.starts + JOINT_SETTINGS["restarted"] * JOINT_SETTINGS["max_restarts"]
            + len(JOINT_SETTINGS["profile_sizes"]))
    bar = tqdm(total=args.evaluations * runs, desc="likelihoods (at most)", file=sys.stderr)
    done = {"before": 0}

    def step(calls, best):
        bar.n = done["before"] + calls
        bar.set_postfix(loglik=f"{best:.2f}", refresh=False)
        bar.refresh()

    def report(row):
        done["before"] = min(done["before"] + int(row["evaluations"]), bar.total)
        bar.n = done["before"]
        bar.refresh()
        tqdm.write(f"loglik {row['loglik']:.3f} from {row['start_loglik']:.3f}, "
                   f"s {row['s']:.4g}, status {row['status']}", file=sys.stderr)

    write_joint({"starts": args.starts, "max_evaluations": args.evaluations},
                report=report, step=step if args.workers == 1 else None, workers=args.workers)
    bar.close()
    print(f"wrote {JOINT_FILE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
