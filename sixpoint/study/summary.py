"""The reproduction's answer, one row for every result of the paper, generated from the files that
decide each verdict.

:func:`summary_table` reads the tables the notebooks write under ``figures/`` and gives, for the
method, Tables I-VII and each claim of Sec. VI: what the paper prints or claims, what is
regenerated here, a verdict from the closed vocabularies of :mod:`.labels`, the reason in one
sentence and the notebook.  The verdict's rule for each row is written beside it, so that
``tests/test_summary.py`` can hold every verdict word to the numbers that decide it.
:func:`open_choices` says, for each choice the text leaves open, what the printed tables rule
out and what remains; :func:`discrepancies` lists what differs from the paper, largest first.
"""

from __future__ import annotations

import pathlib

import numpy as np
import pandas as pd

from .labels import (ALPHA, CLAIM_VERDICTS, RIGS, RULES, TABLE_VERDICTS,
                     claim_verdict, method_verdict, table_verdict)
from .simulated.printed_claims import printed_claims
from .simulated.protocol import PLAIN, SEARCH_DRAWS, p_floor

__all__ = ["PLAIN_ROW", "TABLE_TESTS", "plain_look", "summary_table", "readme_table", "readme_rules",
           "search_counts", "rig_table", "claims_by_rig", "open_choices",
           "discrepancies", "method_check", "identifiability", "printed_deviation_rms"]

COLUMNS = ["the paper", "prints or claims", "regenerated here", "verdict", "why", "notebook"]

#: The plain reading's row of ``figures/noise_readings.csv``: uniform noise in +-k (half-width
#: k), independent across views, one draw scaled by k, no rounding, every point, on the rig set
#: in advance at its own image scale.
PLAIN_ROW = {"rig": PLAIN[0], **PLAIN[1].factors()}

#: Each table's own tests in the crossed search (columns of ``noise_readings.csv``), in words.
#: The pattern of asterisks, over Tables I and III-V, is the evidence of the uniqueness claim
#: (Sec. VI-A.3) and is judged in that claim's row.
TABLE_TESTS = {
    "I": {"p_spread_I": "its spread", "p_offset_I": "its offset from the truth"},
    "II": {"p_agreement_II": "the spread of its true roots", "p_counts_II": "its root counts"},
    "III": {"p_linearity_III_IV": "its linearity in k",
            "p_magnitude_III_V": "the size of the deviations over Tables III-V"},
    "IV": {"p_linearity_III_IV": "its linearity in k",
           "p_magnitude_III_V": "the size of the deviations over Tables III-V"},
    "V": {"p_linearity_V": "its linearity in k",
          "p_magnitude_III_V": "the size of the deviations over Tables III-V"},
}

_PRINTS = {
    "I": "7 triplets of views at +-1.5 px: 21 values, their d, mean, sigma and sigma/mean "
         "(51 numbers)",
    "II": "every real root of 4 triplets at +-1.5 px: 4 true roots, 4 spurious ones "
          "(24 numbers)",
    "III": "triplet 1,2,3 at 6 levels k from +-0.5 to +-5.5 px: 18 values and their d",
    "IV": "triplet 4,5,6 at the same levels: 18 values and their d",
    "V": "triplet 7,8,9 at the same levels: 18 values and their d",
}

#: The column of ``claims_on_the_set.csv`` that says whether a claim holds under the plain reading.
PLAIN_CLAIM = "plain reading"

#: Each claim judged on the readings not ruled out: the section it stands in, and its words.
_CLAIM_SECTIONS = {"three_views_beat_two": "Sec. V-C"}
_CLAIMS = {
    "graceful": "degradation with the noise level is graceful up to +-5.5 px (Sec. VI-A.3)",
    "true_found": "the true solution is always among the real roots (Sec. VI-A.2)",
    "uniqueness": "triplets 1,2,3 and 7,8,9 always multiple, 4,5,6 unique up to +-3.5 px "
                  "(Sec. VI-A.3)",
    "triplets_alike": "the three triplets of Tables III-V are about equally accurate "
                      "(Sec. VI-A.4)",
    "distance_helps": "accuracy improves slightly with the camera distance, Table I "
                      "(Sec. VI-A.4)",
    "three_views_beat_two": "three views should be more stable than Sturm's two (Sec. V-C)",
}


def _read(directory, name):
    """``figures/NAME.csv`` of ``directory`` (None: the checkout's ``figures/``)."""
    from .report import FIGURES_DIR
    return pd.read_csv(pathlib.Path(FIGURES_DIR if directory is None else directory)
                       / f"{name}.csv")


def _fit_summary(directory):
    """The shared fit's summary (``forensic_fit_summary.csv``) as a Series by quantity."""
    fit = _read(directory, "forensic_fit_summary")
    return fit.set_index(fit.columns[0])["value"]


def _count(text):
    """``"k of n"`` -> (k, n)."""
    k, n = str(text).split(" of ")
    return int(k), int(n)


def _p(value, column, draws=SEARCH_DRAWS):
    """A Monte Carlo p in words; at its floor on ``draws`` realisations (:func:`p_floor` of the
    test ``column``), it says so."""
    if value > 1.01 * p_floor(column, draws):             # the files keep four decimals
        return f"p = {value:.2g}"
    return f"p = {value:.2g}, the lowest possible"


def _with_plain(search, levels) -> np.ndarray:
    """The rows of the crossed search that have every level of ``levels`` (factor -> level)."""
    mask = np.ones(len(search), bool)
    for key, value in levels.items():
        mask &= (search[key] == value).to_numpy()
    return mask


def plain_reading(search: pd.DataFrame) -> pd.Series:
    """The plain reading's row of the crossed search (:data:`PLAIN_ROW`).

    Raises
    ------
    ValueError
        ``search`` holds no such row, or more than one.
    """
    mask = _with_plain(search, PLAIN_ROW)
    if mask.sum() != 1:
        raise ValueError(f"`search` holds {int(mask.sum())} rows of the plain reading, not 1")
    return search[mask].iloc[0]


def plain_look(directory=None) -> tuple:
    """The plain reading's last look and its realisations: its row of the rerun
    (``noise_confidence.csv``, where the search judges it again on more realisations), else its
    row of the crossed search.  The tables' verdicts read this row.

    Examples
    --------
    >>> row, draws = plain_look()
    >>> row["rig"], row["levels"], draws
    ('guess_60cm', 'fresh', 1000)
    """
    rerun = _read(directory, "noise_confidence")
    mask = _with_plain(rerun, PLAIN_ROW)
    if mask.sum() == 1:
        row = rerun[mask].iloc[0]
        return row, int(row["draws"])
    return plain_reading(_read(directory, "noise_readings")), SEARCH_DRAWS


def method_check(problems: int = 200, rng: int = 0) -> dict:
    """Both routes on ``problems`` random exact problems: for the real solution closest to the
    true invariants, the largest certificate (px) and the largest relative error.

    Examples
    --------
    >>> check = method_check(problems=5)
    >>> bool(check["largest_residual_px"] < 1e-8), bool(check["largest_error"] < 1e-8)
    (True, True)
    """
    from ..batch import solve_three_views_batch
    from ..invariants import space_invariants
    from ..simulation import random_problem

    made = [random_problem(rng=rng + i) for i in range(problems)]
    views = np.stack([p.views for p in made])
    truth = np.stack([space_invariants(p.points) for p in made])[:, None, :]
    residual, error = 0.0, 0.0
    for method in ("p5", "cubic"):
        found = solve_three_views_batch(views, method=method)
        distance = np.max(np.abs(found.invariants - truth), axis=-1)
        best = np.nanargmin(np.where(np.isnan(distance), np.inf, distance), axis=1)
        rows = np.arange(problems)
        residual = max(residual, float(np.max(found.residuals[rows, best])))
        error = max(error, float(np.max(distance[rows, best] / np.max(np.abs(truth[:, 0]), -1))))
    return {"problems": problems, "largest_residual_px": residual, "largest_error": error}


def _table_rows(directory):
    plain, draws = plain_look(directory)
    entries = _read(directory, "printed_entries")
    members = _read(directory, "confidence_set")
    members = members[members["member"]]
    held = _read(directory, "forensic_held_out").set_index("held out")
    rows = []
    for table, tests in TABLE_TESTS.items():
        mine = entries[entries["table"] == table]
        p_values = {words: float(plain[c]) for c, words in tests.items()}
        column = {words: c for c, words in tests.items()}
        verdict = table_verdict(list(p_values.values()))
        passes = [w for w, p in p_values.items() if p >= ALPHA]
        fails = [w for w, p in p_values.items() if p < ALPHA]
        passing = members[np.all([members[c] >= ALPHA for c in tests], axis=0)]
        in_plain = int(mine["verdict"].isin(["inside both", "inside the plain band only"]).sum())
        regenerated = [f"the plain reading {'passes' if p >= ALPHA else 'fails'} {w}: "
                       f"{_p(p, column[w], draws)} ({draws} realisations)"
                       for w, p in p_values.items()]
        regenerated += [f"{in_plain} of {len(mine)} printed numbers in the plain reading's 95 % "
                        "band",
                        f"{len(passing)} of the {len(members)} readings not ruled out pass the "
                        "table's tests" + _on_rigs(passing)]
        regenerated += [f"the appendix's fit predicts {h[len(f'Table {table}, '):]}: hits "
                        f"{line['agree']}, misses {line['miss'].split(' of ')[0]}; "
                        f"{line['baseline']}: {line['baseline agrees']}; random patterns of the "
                        f"fit's size: p = {line['p random']:.2g}"
                        for h, line in held.iterrows() if h.startswith(f"Table {table},")]
        said = []
        if passes:
            said.append("passes " + " and ".join(f"{w} ({_p(p_values[w], column[w], draws)})"
                                                 for w in passes))
        if fails:
            said.append("fails " + " and ".join(
                f"{w} ({_p(p_values[w], column[w], draws)}"
                f"{_effect_size(column[w], plain, mine)})"
                for w in fails))
        why = f"On {draws} realisations the plain reading {' but '.join(said)}."
        rows.append({"the paper": f"Table {table}", "prints or claims": _PRINTS[table],
                     "regenerated here": "; ".join(regenerated), "verdict": verdict, "why": why,
                     "notebook": "02, 08, 10, 11" if table in ("I", "II") else "03, 08, 10, 11"})
    return rows


def _on_rigs(readings) -> str:
    """", on the grid-picked rig": the rigs ``readings`` sit on, in words (empty for none)."""
    rigs = list(dict.fromkeys(readings["rig"]))
    return f", on {' and '.join(RIGS[r] for r in rigs)}" if rigs else ""


def _effect_size(column, plain, entries) -> str:
    """How far the plain reading misses on the test ``column``, where one number says it:
    Table I's spread by its sigma/mean (the plain reading's median against the printed one,
    over the three invariants), and the size of the deviations over Tables III-V by the search's
    magnitude ratio."""
    if column == "p_spread_I":
        rows = entries[entries["row"] == "sigma/mean"]
        ratio = rows["plain_median"] / rows["printed"]
        return f"; sigma/mean {ratio.min():.0f} to {ratio.max():.0f} times the printed"
    if column == "p_magnitude_III_V":
        return f"; {plain['magnitude_ratio']:.0f} times the printed ones"
    return ""


def _method_row():
    check = method_check()
    exact = check["largest_residual_px"] < 1e-8 and check["largest_error"] < 1e-8
    return {"the paper": "Sec. II-V, the method",
            "prints or claims": "invariants, cameras and reconstruction from 6 points in 3 views",
            "regenerated here": f"two routes on {check['problems']} exact random problems: "
                                "certificates and relative errors below 1e-8",
            "verdict": method_verdict(exact),
            "why": "Both routes recover the invariants exactly; each erratum found in the text is "
                   "checked by a test."
            if exact else "A route fails on exact data.",
            "notebook": "01"}


def _table_six_row(directory):
    def span(name, column):
        counts = [_count(v) for v in _read(directory, name)[column]]
        return f"{min(counts)[0]} to {max(counts)[0]} of {counts[0][1]}"

    inside = "entries inside the 95 % band"
    exact, measured = span("table6_band_verdicts", inside), span("table6_measurement_verdicts",
                                                                  inside)
    d = span("table6_measurement_verdicts", "d (from the mean of the first 11 rows) inside")
    stars = span("table6_measurement_verdicts", "asterisks matched")
    return {"the paper": "Table VI",
            "prints or claims": "13 triplets of a real 24-view sequence: 39 values, mean, sigma",
            "regenerated here": f"simulated sequences built to the text: {exact} values in the "
                                f"95 % band, {measured} with a +-2 mm error in the ground truth; "
                                f"with it, d {d}, asterisks {stars}",
            "verdict": table_verdict(None),
            "why": f"The images are not public; simulated sequences built to the text hold "
                   f"{exact} values in their 95 % bands, {measured} with a +-2 mm error in the "
                   "ground truth.",
            "notebook": "09"}


def _table_seven_row(directory):
    paper = _read(directory, "table7_paper_errors")
    ours = _read(directory, "table7_reference_rules")
    return {"the paper": "Table VII",
            "prints or claims": "7 six-point sets of a wooden house: known against computed",
            "regenerated here": "the same test on two public sequences: median relative error "
                                f"{100 * ours['median_rel_error'].min():.2g} to "
                                f"{100 * ours['median_rel_error'].max():.2g} %, depending on the "
                                "five reference points chosen (the paper's "
                                f"{100 * paper['rel_error'].min():.2g} to "
                                f"{100 * paper['rel_error'].max():.2g} %)",
            "verdict": table_verdict(None),
            "why": "The wooden-house images are not public; on public images the median error is "
                   f"{100 * ours['median_rel_error'].min():.2g} to "
                   f"{100 * ours['median_rel_error'].max():.2g} %, the paper's at most "
                   f"{100 * paper['rel_error'].max():.2g} %.",
            "notebook": "05"}


def _reconstruction_row(directory):
    real = _read(directory, "reconstruction_real")
    median = real["reproj_median_px"]
    return {"the paper": "Sec. VI-C, projective reconstruction",
            "prints or claims": "a figure: every tracked point of the wooden house from one "
                                "six-point set",
            "regenerated here": f"{len(real)} image triplets of two public sequences: median "
                                f"reprojection error {median.min():.2g} to {median.max():.2g} px "
                                "by triplet",
            "verdict": table_verdict(None),
            "why": "The wooden house is not public; on public images the median reprojection "
                   f"error is {median.min():.2g} to {median.max():.2g} px by triplet.",
            "notebook": "05"}


def _plain_claims(directory) -> dict:
    """Whether each claim of Sec. V-C and VI-A holds under the plain reading, from
    ``claims_on_the_set.csv``'s column :data:`PLAIN_CLAIM` ("True (0.44)": the word, then the
    number behind it)."""
    column = _read(directory, "claims_on_the_set").set_index("claim")[PLAIN_CLAIM]
    return {claim: str(text).split(" ")[0] == "True" for claim, text in column.items()}


def _claim_rows(directory):
    on_set = _read(directory, "claims_on_the_set").set_index("claim")
    printed = printed_claims().set_index("claim")
    plain = _plain_claims(directory)
    rows = []
    for claim, words in _CLAIMS.items():
        shown = printed.loc[claim]
        verdict = claim_verdict(shown["printed"], [plain[claim]])
        k, n = _count(on_set.loc[claim, "members it holds under"])
        alone = [rig for rig in RIGS if f"without {rig}" in on_set
                 and _count(str(on_set.loc[claim, f"without {rig}"]).split(":")[0])[1] == 0]
        on_print = ("The paper prints no number for it" if shown["printed"] is None else
                    f"The printed numbers {'show' if shown['printed'] else 'do not show'} it "
                    f"({shown['number']})")
        why = (f"{on_print}; the plain reading {'shows' if plain[claim] else 'does not show'} "
               f"it; {k} of the {n} readings not ruled out do"
               + "".join(f", and all {n} sit on {RIGS[rig]}" for rig in alone) + ".")
        section = _CLAIM_SECTIONS.get(claim, "Sec. VI-A")
        rows.append({"the paper": f"{section} claim", "prints or claims": words,
                     "regenerated here": f"on the printed numbers: {shown['criterion']}; the same "
                                         "criterion under the plain reading and under each "
                                         "reading not ruled out",
                     "verdict": verdict, "why": why,
                     "notebook": "03, 10" if claim != "three_views_beat_two" else "07, 10"})
    return rows


#: The simulations of the real sequence fixed in advance (``figures/table6_claims.csv``'s
#: readings): independent noise only.  The detector's shared pattern came after the search of
#: Tables I-V had favoured shared patterns, and the other two are that search's choices.
TABLE_SIX_FIXED = ("independent",)


def _table_six_claims(directory):
    """Sec. VI-B's claims on the real sequence, judged by :func:`~.labels.claim_verdict` on
    the printed Table VI (whether it is consistent with the claim) and on the simulated
    sequences fixed in advance (:data:`TABLE_SIX_FIXED`); the readings chosen on Tables I-V go
    into the reason."""
    claims = _read(directory, "table6_claims")
    rows = []
    for claim, group in claims.groupby("claim", sort=False):
        printed = group["printed"].iloc[0]
        printed = None if pd.isna(printed) else str(printed) == "True"
        shows = group["simulated"].astype(str).eq("True")
        fixed = group["reading"].isin(TABLE_SIX_FIXED).to_numpy()
        verdict = claim_verdict(printed, shows[fixed].tolist())
        on_print = ("The paper prints no number for it" if printed is None else
                    f"The printed Table VI {'shows' if printed else 'does not show'} it")
        simulated = ("the simulated sequence with independent noise "
                     f"{'shows' if shows[fixed].all() else 'does not show'} it"
                     if fixed.sum() == 1 else f"{int(shows[fixed].sum())} of the "
                     f"{int(fixed.sum())} simulated sequences fixed in advance do")
        why = (f"{on_print}; {simulated}; {int(shows[~fixed].sum())} of the "
               f"{int((~fixed).sum())} chosen after the search of Tables I-V do.")
        rows.append({"the paper": "Sec. VI-B claim", "prints or claims": f"{claim} (Sec. VI-B)",
                     "regenerated here": "judged on the printed Table VI and on the simulated "
                                         "sequence", "verdict": verdict, "why": why,
                     "notebook": "09"})
    return rows


def summary_table(directory=None) -> pd.DataFrame:
    """Every result of the paper, one row each: :data:`COLUMNS`.

    ``directory`` holds the deciding files (default ``figures/`` of the checkout).

    Examples
    --------
    >>> table = summary_table()
    >>> bool(table["verdict"].isin(TABLE_VERDICTS + CLAIM_VERDICTS).all())
    True
    >>> table.loc[table["the paper"] == "Table VII", "verdict"].item()
    'not testable'
    """
    rows = [_method_row(), *_table_rows(directory), _table_six_row(directory),
            _table_seven_row(directory), _reconstruction_row(directory),
            *_claim_rows(directory), *_table_six_claims(directory)]
    table = pd.DataFrame(rows, columns=COLUMNS)
    tables = ~table["the paper"].str.contains("claim")
    assert table.loc[tables, "verdict"].isin(TABLE_VERDICTS).all()
    assert table.loc[~tables, "verdict"].isin(CLAIM_VERDICTS).all()
    return table


def readme_table(table: pd.DataFrame) -> str:
    """The summary as the README shows it: the paper, the verdict and the reason, one line each.

    Examples
    --------
    >>> row = pd.DataFrame([["Table VII", "p", "r", "not testable", "Why.", "05"]],
    ...                    columns=COLUMNS)
    >>> print(readme_table(row))
    | the paper | verdict | why | notebook |
    |---|---|---|---|
    | Table VII | not testable | Why. | 05 |
    """
    lines = ["| the paper | verdict | why | notebook |", "|---|---|---|---|"]
    for _, r in table.iterrows():
        paper = r["the paper"] if "claim" not in r["the paper"] else \
            f"claim: {r['prints or claims']}"
        lines.append(f"| {paper} | {r['verdict']} | {r['why']} | {r['notebook']} |")
    return "\n".join(lines)


def readme_rules() -> str:
    """Each verdict's rule in one line (:data:`~.labels.RULES`), as the README and the report
    show them beside the summary table.

    Examples
    --------
    >>> print(readme_rules().splitlines()[0])
    - The method: reproduced if both routes recover the invariants of exact random problems to 1e-8, not reproduced otherwise.
    """
    return "\n".join(f"- {what[0].upper()}{what[1:]}: {rule}" for what, rule in RULES.items())


def search_counts(directory=None) -> pd.Series:
    """The crossed search in numbers: the readings crossed and the distinct ones, the
    realisations behind each p, the readings not ruled out and the rigs they sit on.

    Examples
    --------
    >>> counts = search_counts()
    >>> counts["realisations per reading"]
    100
    """
    search, rerun = _read(directory, "noise_readings"), _read(directory, "noise_confidence")
    levels, members = _read(directory, "confidence_levels"), _read(directory, "confidence_set")
    kept = members["member"]
    return pd.Series({
        "readings crossed": len(search),
        "distinct readings (rescalings merged)": int(levels.loc[levels["factor"] == "rig",
                                                                "tried"].sum()),
        "realisations per reading": SEARCH_DRAWS,
        "realisations in the reruns of readings near 5 %": " or ".join(
            str(d) for d in sorted(set(rerun["draws"]) | set(members["draws"]) - {SEARCH_DRAWS})),
        "readings not ruled out": int(kept.sum()),
        "rigs they sit on": "; ".join(RIGS[r] for r in dict.fromkeys(members.loc[kept, "rig"])),
        "not ruled out but on rigs outside the text (set apart)": int(
            (members["not ruled out"] & ~kept).sum()),
    })


def rig_table(directory=None) -> pd.DataFrame:
    """Every rig of the study against the text's constraints (``rig_standing.csv``, notebook
    08), in the reader's names: the angle successive camera centres subtend at the object, the
    six points' extent in the image, whether the rig is inside the text and why not.

    Examples
    --------
    >>> rig_table().loc["the rig set in advance", "inside the text"]
    'yes'
    """
    rigs = _read(directory, "rig_standing")
    table = pd.DataFrame({
        "intervals (deg)": [f"{a:g} to {b:g}" for a, b in
                            zip(rigs["smallest interval (deg)"], rigs["largest interval (deg)"])],
        "points at image scale 1 (px)": rigs["points at fill 1 (px)"],
        "inside the text": rigs["inside the text"],
        "why": rigs["why"]}).set_axis(rigs["name"], axis=0)
    table.index.name = "rig"
    return table


def claims_by_rig(directory=None) -> pd.DataFrame:
    """Each claim of Sec. V-C and VI-A on the printed numbers, under the plain reading, under
    the readings not ruled out, without each rig whose standing is in doubt and with the
    readings set apart on rigs outside the text (``claims_on_the_set.csv``, notebook 10).

    Examples
    --------
    >>> table = claims_by_rig()
    >>> table.loc["graceful", "on the printed numbers"]
    'no'
    """
    on_set = _read(directory, "claims_on_the_set").set_index("claim")
    printed = printed_claims().set_index("claim")["printed"]
    words = {True: "yes", False: "no", None: "not printed"}
    table = pd.DataFrame({"criterion": on_set["criterion"],
                          "on the printed numbers": [words[printed[c]] for c in on_set.index],
                          "under the plain reading": [
                              f"{'yes' if w == 'True' else 'no'} {n}" for w, n in
                              (str(v).split(" ", 1) for v in on_set[PLAIN_CLAIM])],
                          "readings not ruled out": on_set["members it holds under"]},
                         index=on_set.index)
    for column in on_set.columns:
        if column.startswith(("without ", "with the readings")):
            rig = column.removeprefix("without ")
            table[f"without {RIGS[rig]}" if rig in RIGS else column] = [
                str(v).split(":")[0] for v in on_set[column]]
    return table


#: Each factor of the crossed search (the columns of ``noise_readings.csv``), and its levels,
#: in words.
FACTOR_WORDS = {
    "rig": ("the rig", {}),
    "distribution": ("the noise distribution", {"signs": "random signs +-1"}),
    "width": ("what +-k means", {"half-width": "k is the half-width",
                                 "width": "k is the full width"}),
    "views": ("noise shared by the nine views", {"independent": "not shared",
                                                   "mixed-50": "half shared, half independent",
                                                   "mixed-90": "90 % shared",
                                                   "shared": "wholly shared"}),
    "levels": ("across the levels k", {"scaled": "one draw, scaled by k",
                                       "fresh": "a fresh draw per level"}),
    "rounding": ("rounding to whole pixels", {"none": "no rounding", "before": "before the noise",
                                              "after": "after the noise"}),
    "points": ("the points perturbed", {"all": "all six", "sixth": "the sixth only",
                                        "basis": "the five basis points"}),
    "fill": ("image scale (share of the image a 50 cm object fills)", {}),
}


def open_choices(directory=None) -> pd.DataFrame:
    """For each choice the text leaves open: how many levels were tried, the levels the printed
    tables rule out at 5 % (no reading not ruled out has them) and those that remain, each with
    the number of readings not ruled out that have it.

    Examples
    --------
    >>> table = open_choices()
    >>> table.loc["across the levels k", "ruled out"]
    'a fresh draw per level'
    >>> int(table["tried"].prod()) == search_counts()["readings crossed"]
    True
    """
    search = _read(directory, "noise_readings")
    members = _read(directory, "confidence_set")
    members = members[members["member"]]
    out = {}
    for factor, (name, words) in FACTOR_WORDS.items():
        tried = list(dict.fromkeys(search[factor]))
        held = members[factor].value_counts()
        said = {v: RIGS.get(v, words.get(v, f"{v:g}" if isinstance(v, float) else v))
                for v in tried}
        out[name] = {"tried": len(tried),
                     "ruled out": "; ".join(said[v] for v in tried if v not in held) or "nothing",
                     "remain": "; ".join(f"{said[v]} ({held[v]})" for v in tried if v in held)}
    return pd.DataFrame(out).T


def discrepancies(directory=None) -> pd.DataFrame:
    """What differs between the paper and this study, the widest first: by the number of printed
    entries it touches, then by its size.  Each row says the cause where one is known.

    Examples
    --------
    >>> table = discrepancies()
    >>> int(table["printed entries"].iloc[0]) >= int(table["printed entries"].iloc[-1])
    True
    """
    from . import paper_tables
    search = _read(directory, "noise_readings")
    plain, _ = plain_look(directory)
    noise = _with_plain(search, {k: v for k, v in PLAIN_ROW.items()
                                 if k not in ("rig", "fill", "width")})
    low, high = search.loc[noise, "magnitude_ratio"].agg(["min", "max"])
    fit = _fit_summary(directory)
    held = _read(directory, "forensic_held_out").set_index("held out")
    six = paper_tables.table_six_statistics_check()
    table7, paper7 = _read(directory, "table7_reference_rules"), _read(directory, "table7_paper_errors")
    flipped = [(n, r) for n in (1, 3, 4, 5) for r in paper_tables.printed_difference_check(n)
               .query("sign_flipped")["row"]]
    v_agree, v_n = _count(held.loc["Table V, every value", "agree"])
    v_base, _ = _count(held.loc["Table V, every value", "baseline agrees"])
    s_agree, s_n = _count(held.loc["Table II, the spurious roots", "agree"])
    rows = [
        ("Tables III-V under the plain reading: deviations from the truth", 54,
         f"{plain['magnitude_ratio']:.0f} times the printed ones (median of the realisations); "
         f"independent uniform noise on every point, on any rig, image scale and meaning of +-k "
         f"tried, {low:.2g} to {high:.2g} times",
         "the unstated rig and noise: independent noise on every point passes on no rig"),
        ("Tables III-V: the d columns", 54, "differences from the truth, not from the mean",
         "erratum of the captions"),
        ("Tables I, III, IV fitted by a rig and one shared pattern: residuals", 51,
         f"rms {float(fit['rms_residual']):.2g}, about {fit['rms_over_rounding']} times the "
         "printed rounding",
         "unknown: ideal cameras against the paper's nine real ones, or noise not wholly shared; "
         "the printed numbers cannot tell them apart"),
        ("Table V, predicted by that fit", v_n,
         f"{v_agree} of {v_n} values within the fit's largest residual, {v_n - v_agree} missed "
         f"(the truth: {v_base}; random patterns of the fit's size: p = "
         f"{float(held.loc['Table V, every value', 'p random']):.2g})",
         "unknown; the fit never saw Table V"),
        ("Table II's spurious roots, predicted by that fit", s_n,
         f"{s_agree} of {s_n} within 10 %", "unknown; the fit never saw Table II"),
        ("Table VI: mean and sigma", 6,
         f"they are the first 11 rows' mean and sigma; over all 13 rows, sigma of alpha is "
         f"{six.loc['sd of all 13 rows', 'alpha'] / six.loc['printed sigma', 'alpha']:.1f} "
         "times the printed",
         "inferred: the printed values match the first 11 rows; the text does not say the last "
         "two were left out"),
        ("Table VII's analogue on public images: relative error", 21,
         f"median {100 * table7['median_rel_error'].min():.2g} to "
         f"{100 * table7['median_rel_error'].max():.2g} % by the reference points chosen; the "
         f"paper's {100 * paper7['rel_error'].min():.2g} to {100 * paper7['rel_error'].max():.2g} %",
         "unknown: other images and other reference points; the wooden house is not public"),
        ("the sign of a printed d", len(flipped),
         "; ".join(f"Table {['', 'I', '', 'III', 'IV', 'V'][n]} "
                   + (f"triplet {r}" if n == 1 else f"at +-{r} px") for n, r in flipped),
         "erratum (sign)"),
        ("typos", 2, "Table II prints -013.899986 for -13.899986; Table VI's triplet "
         "'16, 19, 2' is 16, 19, 22", "erratum (typo)"),
        ("formulas, no printed entry", 0, "the upper bound of Cauchy's theorem; the linear "
         "five-view solution", "erratum of the text (notebook 01)"),
    ]
    table = pd.DataFrame(rows, columns=["what differs", "printed entries", "size", "cause"])
    return table.sort_values("printed entries", ascending=False, kind="stable").reset_index(
        drop=True)


def printed_deviation_rms() -> float:
    """The rms deviation from the truth of the 51 printed values the shared fit sees: Tables III
    and IV whole, and Table I's rows that are not also rows of them (1,2,3 and 4,5,6 are).

    Examples
    --------
    >>> round(printed_deviation_rms(), 3)
    0.021
    """
    from .paper_tables import ground_truth, load_paper_table
    names = ["alpha", "beta", "gamma"]
    one = load_paper_table(1)
    one = one[one["row"].str.match(r"^\d") & ~one["row"].isin(["1,2,3", "4,5,6"])]
    values = np.concatenate([one[names].to_numpy(float),
                             *(load_paper_table(n)[names].to_numpy(float) for n in (3, 4))])
    assert values.size == 51, values.size
    return float(np.sqrt(np.mean((values - ground_truth()) ** 2)))


def identifiability(directory=None) -> pd.DataFrame:
    """What the printed numbers can identify, in words that follow from the numbers of
    ``fit_identifiability.csv`` (the spectra), ``fit_identifiability_bounds.csv`` (the moves off
    the bounds) and ``forensic_fit_summary.csv``: the parameters a bound fixes and how the fitted
    values move off it, the directions the printed numbers pin within the uncertainty the fit's
    residual leaves, those that move nothing, where the points fall, and the independent numbers
    each printed series of Tables III-V carries above the noise floor.

    Examples
    --------
    >>> table = identifiability()
    >>> table.loc["directions the printed numbers pin", "value"]
    '11 of 16'
    >>> table.loc["Table III: independent numbers above the noise", "value"]
    '1 of 3'
    """
    spectra = _read(directory, "fit_identifiability")
    moves = _read(directory, "fit_identifiability_bounds")
    fit = _fit_summary(directory)
    rms = float(fit["rms_residual"])
    jacobian = spectra[spectra["spectrum"] == "Jacobian of the fitted values"]
    above = jacobian["above level"].astype(str) == "True"
    moving = jacobian["uncertainty"].notna()
    pinned = int((above & moving).sum())
    loose = jacobian.loc[moving & ~above, "uncertainty"]
    null = jacobian.loc[~moving, "direction"].value_counts(sort=False)
    steps = moves[moves["move"].str.contains("step")]
    flat = steps[steps["largest change per unit"] == 0]
    tied = steps["move"].str.split(" down| up").str[0].str.count("step")
    kink = ("a null direction: " + "; ".join(flat["move"]) if len(flat) else
            "a kink, not a null direction: " + "; ".join(
                f"{n} step{'s' if n > 1 else ''} moved, {c:.2g} per {u}" for n, c, u in
                zip(tied, steps["largest change per unit"], steps["unit"])))
    bounds = str(fit.get("on_bounds", "none"))
    reach, width = float(fit["largest_pixel_px"]), int(float(fit["image_px"]))
    rows = {"parameters fixed by a bound":
            (f"{int(float(fit['parameters'])) - len(jacobian)} of {int(float(fit['parameters']))}"
             f": {bounds}", "the bound sets them, not the printed numbers"),
            "the steps tied on their bound":
            (kink if len(steps) > 1 else "no tie", "each allowed move off the bound, one-sided; "
             "the largest change of a fitted value"),
            "directions the printed numbers pin":
            (f"{pinned} of {int(moving.sum())}",
             f"the uncertainty the rms residual {rms:.2g} leaves along each is below "
             f"{float(jacobian['level'].iloc[0]) / rms:g} cm, degree or px"
             + (f"; the others leave {loose.min():.2g} to {loose.max():.2g}" if len(loose)
                else "")),
            "directions that move none": ("; ".join(f"{d}: {n}" for d, n in null.items())
                                          or "none", "changes below the rounding"),
            "the fit's rms residual": (f"{rms:.2g}",
                                       f"{100 * rms / printed_deviation_rms():.0f} % of the "
                                       f"printed deviations' rms, {fit['rms_over_rounding']} "
                                       "times their rounding"),
            "the points in the image":
            (f"out to {reach:g} px in a {width} px image" if reach > width else
             f"inside the {width} px image",
             "the fitted rig is outside the text's constraints" if reach > width else
             "the text's constraint holds")}
    for table in ("III", "IV", "V"):
        series = spectra[spectra["spectrum"] == f"Table {table}"]
        count = int((series["above level"].astype(str) == "True").sum())
        rows[f"Table {table}: independent numbers above the noise"] = (
            f"{count} of {len(series)}",
            f"singular values of its 6 levels x 3 deviations above "
            f"{float(series['level'].iloc[0]):.2g}, the median largest of independent noise at "
            "the fit's rms")
    return pd.DataFrame(rows, index=["value", "what"]).T
