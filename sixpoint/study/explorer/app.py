"""The function behind the interactive explorer notebook (ipywidgets call it; tests too).

:func:`explore` solves one configuration of the nine-view study under a noise protocol (a
reading of :mod:`sixpoint.study.simulated.protocol`, given by its factors, or the one-draw
protocol) and reports the solutions of one noisy draw, the first-order sd, a Monte Carlo of
the closest solution and, where Tables III-V print an entry for the triplet and level, the
printed value beside the Monte Carlo's 95 % band.  :class:`ExplorerFigure` draws it: built
once with a fixed layout and updated in place, its PNG blitted (what an update does not change
drawn once and cached, what it changes drawn over it), so that a slider's update costs a
fraction of a full draw.
"""

from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ...batch import solve_three_views_batch
from ...error_model import first_order_sd
from ...solve import solve_three_views
from ..simulated.experiments import NOISE_LEVELS, closest_in_batch, ground_truth, paper_noise
from ..simulated.protocol import PLAIN as _PLAIN

__all__ = ["STUDY_READING", "PLAIN_READING", "Exploration", "explore", "printed_entry",
           "ExplorerFigure", "summary", "standing", "buttons_standing", "widget",
           "OFFSET_MAGNIFICATION"]

#: The image panels draw each point's offset (noisy - exact) magnified by this factor.
OFFSET_MAGNIFICATION = 20.0
_NAMES = ("alpha", "beta", "gamma")


@dataclass(frozen=True)
class Exploration:
    """What :func:`explore` shows: ``solutions`` (DataFrame of the real solutions of one noisy
    draw), ``first_order_sd`` (3,) at the exact views, ``monte_carlo`` (DataFrame of the closest
    solution per draw, or None), ``exact`` and ``noisy`` views (3, 6, 2), ``centres`` (9, 3) of
    the rig with ``triplet``, ``printed`` (the printed table entry, see :func:`printed_entry`,
    or None) and ``figure`` (or None)."""

    solutions: pd.DataFrame
    first_order_sd: np.ndarray
    monte_carlo: pd.DataFrame | None
    figure: object | None
    exact: np.ndarray | None = None
    noisy: np.ndarray | None = None
    centres: np.ndarray | None = None
    triplet: tuple = (1, 2, 3)
    printed: dict | None = None


def printed_entry(triplet, noise):
    """The entry Tables III-V print for ``triplet`` at ``noise`` (None where they print none):
    ``{"table": "III", "value": (alpha, beta, gamma), "unique": bool}``.

    Examples
    --------
    >>> printed_entry((4, 5, 6), 1.5)["value"]
    (0.516476, 1.899056, 0.747555)
    >>> printed_entry((1, 5, 9), 1.5) is None
    True
    """
    from ..simulated.noise_readings import TABLE_NOISE_TRIPLETS
    from ..paper_tables import load_paper_table

    triplet = tuple(triplet)
    if triplet not in TABLE_NOISE_TRIPLETS or float(noise) not in NOISE_LEVELS:
        return None
    number = TABLE_NOISE_TRIPLETS.index(triplet)
    row = load_paper_table(3 + number).set_index("noise").loc[float(noise)]
    return {"table": ("III", "IV", "V")[number],
            "value": tuple(float(row[n]) for n in _NAMES), "unique": bool(row["unique"])}


def explore(noise=1.5, triplet=(1, 2, 3), protocol="one_draw", radius_cm=None, focal_px=None,
            draws=300, rng=0, plot=True, rig="guess_60cm", reading=None):
    """Solve one configuration of the nine-view study and report it.

    Parameters
    ----------
    noise : float
        The noise level k (px).
    triplet : tuple of 3 ints
        Views 1-9.
    protocol : str
        Used when ``reading`` is None: ``"one_draw"`` (one uniform draw scaled by k, seed 1995,
        the stand-in for the paper's unknown draw), ``"monte-carlo"`` (``draws`` independent
        uniform draws), or a named reading of :data:`sixpoint.study.simulated.noise_readings.READINGS`.
    reading : sixpoint.study.simulated.protocol.Reading, optional
        A reading given by its factors, at its image scale (``fill``) on the rig: one
        realisation shown, ``draws`` in the Monte Carlo.
    radius_cm, focal_px : float, optional
        Override the rig's distance and focal length.
    rig : str
        A labelled rig of ``data/rig/`` (:func:`sixpoint.study.simulated.rig.load_rigs`).
    plot : bool
        Also return a figure (:class:`ExplorerFigure`'s matplotlib figure).

    Returns
    -------
    Exploration

    Raises
    ------
    ValueError
        An unknown ``protocol``.

    Examples
    --------
    >>> out = explore(noise=0.5, triplet=(4, 5, 6), plot=False)
    >>> out.first_order_sd.shape, out.figure is None, out.printed["table"]
    ((3,), True, 'IV')
    >>> explore(noise=1.5, protocol="shared_scaled", draws=20, plot=False).monte_carlo.shape
    (20, 4)
    """
    from ..simulated.noise_readings import READINGS
    from ..simulated.rig import rig_centres
    from ..simulated.rig import rig_parameters, rig_views, variant_overrides

    if reading is None and protocol not in ("one_draw", "monte-carlo", *READINGS):
        raise ValueError(f"`protocol` must be 'one_draw', 'monte-carlo' or a noise reading "
                         f"{sorted(READINGS)}, got {protocol!r}")
    overrides = variant_overrides(rig)
    if radius_cm is not None:
        overrides["radius_cm"] = float(radius_cm)
    if focal_px is not None:
        overrides["focal_px"] = float(focal_px)
    parameters = rig_parameters(**overrides)
    views = rig_views(**overrides)
    if reading is not None:
        from ..simulated.protocol import scaled_views
        views = scaled_views(views, reading.fill, parameters["radius_cm"],
                             parameters["focal_px"])
    index = [v - 1 for v in triplet]
    truth = ground_truth()
    exact = views[index]
    noise_model = reading.noise() if reading is not None else READINGS.get(protocol)
    if noise_model is not None:
        unit = noise_model.unit(np.random.default_rng(rng), draws, len(views))[:, index]
        noisy_draws = noise_model.perturb(exact, unit, noise)
        noisy = noisy_draws[0]
    else:
        noisy = exact + noise * paper_noise()[index]
        noisy_draws = exact + np.random.default_rng(rng).uniform(-noise, noise, (draws, 3, 6, 2))
    solutions = pd.DataFrame([dict(zip(_NAMES, s.invariants)) for s in solve_three_views(noisy)],
                             columns=list(_NAMES))
    monte_carlo = None
    if reading is not None or protocol != "one_draw":
        inv, counts = closest_in_batch(solve_three_views_batch(noisy_draws), truth)
        monte_carlo = pd.DataFrame(inv, columns=list(_NAMES)).assign(n_real=counts)
    predicted = (_reading_sd(exact, truth, noise, noise_model) if noise_model is not None
                 else first_order_sd(exact, truth, noise))
    result = Exploration(solutions, predicted, monte_carlo, None, exact, noisy,
                         rig_centres(parameters), tuple(triplet), printed_entry(triplet, noise))
    if plot:
        figure = ExplorerFigure()
        figure.update(result)
        result = Exploration(**{**result.__dict__, "figure": figure.figure})
    return result


def _reading_sd(views, truth, noise, reading):
    from ...error_model import invariant_jacobian
    from ..simulated.noise_readings import noise_covariance
    J = invariant_jacobian(views, truth)
    return np.sqrt(np.diag(J @ noise_covariance(reading) @ J.T)) * noise


class ExplorerFigure:
    """The explorer's figure, built once with a fixed layout and updated in place: the rig seen
    from above with the triplet, the three images with the exact points and each point's
    offset magnified :data:`OFFSET_MAGNIFICATION` times, and the solutions (computed - truth)
    beside the first-order +-sd, the Monte Carlo's 95 % band and the printed entry.

    Examples
    --------
    >>> figure = ExplorerFigure()
    >>> figure.update(explore(noise=1.5, triplet=(4, 5, 6), protocol="monte-carlo", draws=30,
    ...                       plot=False))
    >>> figure.png()[:4]
    b'\\x89PNG'
    """

    def __init__(self):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.figure = Figure(figsize=(11, 2.9), dpi=72)
        self.canvas = FigureCanvasAgg(self.figure)
        self.figure.subplots_adjust(left=0.03, right=0.99, bottom=0.14, top=0.86, wspace=0.32)
        axes = self.figure.subplots(1, 5)
        self.rig, self.images, self.result = axes[0], axes[1:4], axes[4]
        self.rig.set_title("rig from above (triplet in red)", fontsize=8)
        self.all_centres, = self.rig.plot([], [], "^", color="0.7", markersize=5)
        self.chosen, = self.rig.plot([], [], "^", color="tab:red", markersize=6)
        self.rig.set_aspect("equal", adjustable="datalim")
        self.exact_points, self.offsets = [], []
        for image in self.images:
            points, = image.plot([], [], "k.", markersize=5)
            self.exact_points.append(points)
            self.offsets.append(image.quiver(np.zeros(6), np.zeros(6), np.zeros(6), np.zeros(6),
                                             angles="xy", scale_units="xy", scale=1,
                                             color="tab:red", width=0.012))
            image.invert_yaxis()
            image.set_aspect("equal", adjustable="box")
        for ax in (self.rig, *self.images):     # pixel and cm ticks say nothing here, and
            ax.set_xticks([])                   # their labels cost half of each redraw
            ax.set_yticks([])
        self.result.tick_params(labelsize=6)
        self.result.set_xticks([1, 2, 3], list(_NAMES), fontsize=7)
        self.result.axhline(0.0, color="0.8", lw=0.8)
        self.sd = self.result.errorbar([1, 2, 3], [0, 0, 0], yerr=[0, 0, 0], fmt="none",
                                       color="tab:red", capsize=5, label="first-order +-sd")
        self.band = self.result.errorbar([1.2, 2.2, 3.2], [0, 0, 0], yerr=[0, 0, 0], fmt="none",
                                         color="tab:blue", capsize=3, label="Monte Carlo 95 %")
        self.all_solutions, = self.result.plot([], [], "o", color="0.6", markersize=3)
        self.closest, = self.result.plot([], [], "ko", markersize=4, label="closest solution")
        self.printed, = self.result.plot([], [], "*", color="tab:orange", markersize=9,
                                         label="printed")
        self.result.legend(fontsize=5, loc="upper left")
        self.result.set_title("computed - truth", fontsize=8)
        # What an update changes is drawn over a cached background of the rest (frames,
        # titles, legend, the x ticks): the data and the result's y axis, whose ticks follow
        # its limits.  Saving the figure (savefig) draws everything as usual.
        self._moving = [self.all_centres, self.chosen, *self.exact_points, *self.offsets,
                        *self._errorbar_artists(self.sd), *self._errorbar_artists(self.band),
                        self.all_solutions, self.closest, self.printed, self.result.yaxis]
        for artist in self._moving:
            artist.set_animated(True)
        self._background, self._background_key = None, None

    @staticmethod
    def _errorbar_artists(container):
        _, caps, bars = container
        return [*caps, *bars]

    @staticmethod
    def _set_errorbar(container, x, centre, low, high):
        _, caps, (bars,) = container
        segments = [[(xi, lo), (xi, hi)] for xi, lo, hi in zip(x, low, high)]
        bars.set_segments(segments)
        for cap, ys in zip(caps, (low, high)):
            cap.set_data(x, ys)

    def update(self, result: Exploration) -> None:
        """Show ``result`` (:func:`explore`)."""
        truth = ground_truth()
        index = [v - 1 for v in result.triplet]
        centres = result.centres
        self.all_centres.set_data(centres[:, 0], centres[:, 1])
        self.chosen.set_data(centres[index, 0], centres[index, 1])
        self.rig.relim()
        self.rig.autoscale_view()
        for k, image in enumerate(self.images):
            exact, noisy = result.exact[k], result.noisy[k]
            self.exact_points[k].set_data(exact[:, 0], exact[:, 1])
            self.offsets[k].set_offsets(exact)
            self.offsets[k].set_UVC(*(OFFSET_MAGNIFICATION * (noisy - exact)).T)
            span = np.ptp(exact, axis=0).max()
            centre = exact.mean(axis=0)
            image.set_xlim(centre[0] - 0.75 * span, centre[0] + 0.75 * span)
            image.set_ylim(centre[1] + 0.75 * span, centre[1] - 0.75 * span)
            image.set_title(f"view {index[k] + 1} (offsets x{OFFSET_MAGNIFICATION:g})", fontsize=8)
        sd = np.asarray(result.first_order_sd)
        self._set_errorbar(self.sd, [1, 2, 3], [0, 0, 0], -sd, sd)
        values = [[], [], []]
        if result.monte_carlo is not None:
            sample = result.monte_carlo[list(_NAMES)].to_numpy() - truth
            low, high = np.nanpercentile(sample, [2.5, 97.5], axis=0)
            values = [low, high]
            self._set_errorbar(self.band, [1.2, 2.2, 3.2], [0, 0, 0], low, high)
        else:
            self._set_errorbar(self.band, [1.2, 2.2, 3.2], [0, 0, 0], [0, 0, 0], [0, 0, 0])
        found = result.solutions.to_numpy() - truth
        self.all_solutions.set_data(np.tile([1, 2, 3], len(found)), found.ravel())
        if len(found):
            best = found[np.argmin(np.linalg.norm(found, axis=1))]
            self.closest.set_data([1, 2, 3], best)
        else:
            best = np.zeros(3)
            self.closest.set_data([], [])
        if result.printed is not None:
            printed = np.array(result.printed["value"]) - truth
            self.printed.set_data([0.8, 1.8, 2.8], printed)
        else:
            printed = np.zeros(3)
            self.printed.set_data([], [])
        spread = np.concatenate([np.ravel(v) for v in values] + [sd, -sd, best, printed])
        spread = spread[np.isfinite(spread)]
        limit = 1.15 * max(np.abs(spread).max() if len(spread) else 1e-3, 1e-6)
        self.result.set_ylim(-limit, limit)
        self.result.set_xlim(0.5, 3.5)

    def png(self) -> bytes:
        """The figure as PNG, as the widget shows it: the background (everything an update
        does not change) drawn once per set of titles and axes' boxes and cached, what an
        update changes drawn over it (blitting), no tight bounding box (the layout is fixed),
        fast compression.  Up to the order in which overlapping lines and frames are drawn, the
        pixels are those of ``figure.savefig``.
        """
        from PIL import Image

        for ax in self.figure.axes:               # as Axes.draw does: limits (rig) or box
            ax.apply_aspect()                       # (images) to the equal aspect
        key = tuple((ax.get_title(), tuple(ax.get_position().bounds)) for ax in self.figure.axes)
        if key != self._background_key:
            self.canvas.draw()                  # every artist but the moving ones
            self._background = self.canvas.copy_from_bbox(self.figure.bbox)
            self._background_key = key
        else:
            self.canvas.restore_region(self._background)
        renderer = self.canvas.get_renderer()
        for artist in self._moving:
            artist.draw(renderer)
        buffer = io.BytesIO()
        Image.fromarray(np.asarray(self.canvas.buffer_rgba())).save(
            buffer, format="png", compress_level=1)
        return buffer.getvalue()


def summary(result: Exploration) -> str:
    """What the widget prints for ``result``: the solutions, the first-order sd and, where
    Tables III-V print the entry and a Monte Carlo ran, the printed value beside its band.

    Examples
    --------
    >>> print(summary(explore(noise=0.5, triplet=(1, 5, 9), plot=False)).splitlines()[-1][:15])
    first-order sd:
    """
    lines = [result.solutions.round(6).to_string(),
             f"first-order sd: {np.round(result.first_order_sd, 4)}"]
    if result.printed is not None and result.monte_carlo is not None:
        sample = result.monte_carlo[list(_NAMES)].to_numpy()
        low, high = np.nanpercentile(sample, [2.5, 97.5], axis=0)
        inside = [bool(lo <= v <= hi) for v, lo, hi in zip(result.printed["value"], low, high)]
        lines += [f"{'Table ' + result.printed['table'] + ' prints:':<24} "
                  f"{result.printed['value']}",
                  f"Monte Carlo's 95 % band: {np.round(low, 4).tolist()} to "
                  f"{np.round(high, 4).tolist()}",
                  f"{'inside:':<24} {inside}"]
    return "\n".join(lines)


#: Columns of ``figures/confidence_set.csv`` that, where present, say why a reading the
#: combined test does not reject is not counted among the readings not ruled out (its rig's
#: standing against the text).
STANDING_COLUMNS = ("standing", "rig_standing", "reason")


def _figures(directory, name):
    """``name`` under ``directory`` (default the checkout's ``figures/``), or None."""
    import pathlib

    from ..report import FIGURES_DIR
    path = pathlib.Path(FIGURES_DIR if directory is None else directory) / name
    return pd.read_csv(path) if path.is_file() else None


def _matching(table, row):
    """The rows of ``table`` with every level of ``row`` (column -> level)."""
    mask = np.ones(len(table), bool)
    for key, value in row.items():
        mask &= (table[key] == value).to_numpy()
    return table[mask]


def standing(rig, reading, tests=None, directory=None) -> str:
    """Whether the printed tables rule out ``reading`` on ``rig``, in the report's words, and
    by which of the tables' own tests.

    The reading is *not ruled out* where it is a member of the confidence set
    (``figures/confidence_set.csv``, its ``member`` column; aliases, the same noise relative to
    the image, count as one); *ruled out* where the combined test rejects it; a reading the set
    lists but does not count (a column of :data:`STANDING_COLUMNS` says why) is said to be set
    apart.  The tables' own tests that reject it are those of ``tests`` (table -> {column of
    the search: words}, the report's :data:`sixpoint.study.summary.TABLE_TESTS`; default every
    fingerprint by its name) with p < 0.05, on the 300-realisation rerun
    (``noise_confidence.csv``) where it was judged again, else on the crossed search's 100.

    Examples
    --------
    >>> from sixpoint.study.simulated.protocol import Reading
    >>> standing("guess_60cm", Reading(levels="scaled"), {"I": {"p_spread_I": "its spread"}})[:59]
    'Ruled out: the combined test of every fingerprint gives p ='
    >>> standing("scan_best", Reading("gaussian", "width", "shared", "scaled", "none", "basis",
    ...                               1.0))[:15]
    'Not ruled out: '
    """
    from ..simulated.protocol.confidence import CONFIDENCE_FILE, amplitude
    from ..simulated.protocol.fingerprints import FINGERPRINTS
    from ..simulated.protocol.search import SEARCH_DRAWS, SEARCH_FILE
    if tests is None:
        tests = {"": {f"p_{name}": name.replace("_", " ") for name in FINGERPRINTS}}
    row = {"rig": rig, **reading.factors()}
    search = _figures(directory, SEARCH_FILE)
    if search is None:
        return f"No verdict: {SEARCH_FILE} is not there (run `make reproduce`)."
    look = _matching(search, row)
    if not len(look):
        return ("Not judged: the crossed search does not hold this reading on this rig, so the "
                "tables neither rule it out nor keep it.")
    look, draws = look.iloc[0], SEARCH_DRAWS
    rerun = _figures(directory, CONFIDENCE_FILE)
    again = _matching(rerun, row) if rerun is not None else []
    if len(again):
        look = again.sort_values("draws", kind="stable").iloc[-1]
        draws = int(look["draws"])
    members = _figures(directory, "confidence_set.csv")
    entry = None
    if members is not None:
        key = {k: v for k, v in row.items() if k not in ("width", "fill")} \
            if reading.rounding == "none" else row
        listed = _matching(members, key)
        if reading.rounding == "none" and len(listed):
            mine = float(amplitude(pd.DataFrame([row])).iloc[0])
            listed = listed[np.isclose(listed["amplitude"], mine, rtol=1e-3)]   # 4 digits
        entry = listed.iloc[0] if len(listed) else None
    p_all = float(entry["p_all"]) if entry is not None else float(look["p_all"])
    p_draws = int(entry["draws"]) if entry is not None and "draws" in entry else draws
    combined = (f"the combined test of every fingerprint gives p = {p_all:.3g} ({p_draws} "
                "realisations)")
    if entry is not None and bool(entry["member"]):
        words = f"Not ruled out: a member of the confidence set; {combined}."
    elif entry is not None:
        reason = next((str(entry[c]) for c in STANDING_COLUMNS if c in entry.index
                       and isinstance(entry[c], str) and entry[c]), "")
        words = ("Set apart from the readings not ruled out" + (f" ({reason})" if reason else "")
                 + f"; {combined}.")
    elif p_all <= 0.05:
        words = f"Ruled out: {combined}, at most 0.05."
    else:
        words = f"Not among the readings not ruled out: the confidence set does not list it; {combined}."
    failed = [(table, text, float(look[column])) for table, own in tests.items()
              for column, text in own.items() if column in look.index
              and float(look[column]) < 0.05]
    if failed:
        words += (f" The tables' own tests it fails (p < 0.05, {draws} realisations): "
                  + "; ".join(f"{'Table ' + t + ', ' if t else ''}{text} (p = {p:.3g})"
                              for t, text, p in failed) + ".")
    else:
        words += f" It fails none of the tables' own tests (p >= 0.05, {draws} realisations)."
    return words


#: Where the explorer opens: the member of notebook 10's confidence set with the largest p
#: (one reading the printed tables do not reject; the set holds others), as (rig, Reading
#: arguments).  A test keeps it in step with ``figures/confidence_set.csv``.
STUDY_READING = ("scan_best", ("gaussian", "width", "shared", "scaled", "none", "basis", 1.0))
#: The plain reading of the text, one click away (:data:`~..simulated.protocol.PLAIN`):
#: independent U(-k, k) on every coordinate of every point, drawn afresh at each level, on the
#: rig set in advance.
PLAIN_READING = (_PLAIN[0], tuple(_PLAIN[1].factors().values()))


def buttons_standing(tests=None, directory=None) -> str:
    """How many readings are not ruled out (the ``member`` column of
    ``figures/confidence_set.csv``) of the distinct readings the crossed search tried, and
    :func:`standing` of the readings of the explorer's two buttons (:data:`STUDY_READING`,
    :data:`PLAIN_READING`), one line each.

    Examples
    --------
    >>> print(buttons_standing().splitlines()[2][:47])
    the plain reading on guess_60cm: Ruled out: the
    """
    from ..simulated.protocol import Reading, load_search
    from ..simulated.protocol.confidence import distinct_readings
    members = _figures(directory, "confidence_set.csv")
    tried = len(distinct_readings(load_search(directory)))
    lines = [f"{int(members['member'].sum())} readings not ruled out, of {tried} distinct "
             "readings tried"]
    for name, (rig, levels) in (("the study's reading", STUDY_READING),
                                ("the plain reading", PLAIN_READING)):
        lines.append(f"{name} on {rig}: {standing(rig, Reading(*levels), tests, directory)}")
    return "\n".join(lines)


def widget(tests=None):
    """The explorer's controls (ipywidgets) around :func:`explore`: the noise level on the paper's
    levels, the triplet, the labelled rig, and each factor of the noise protocol
    (:data:`sixpoint.study.simulated.protocol.FACTORS`: distribution, +-k as half-width or width,
    coupling across the nine views, rounding, points perturbed, image scale; the coupling
    across levels does not show at one level).  Each change of a control updates, in place,
    the figure (an ``Image`` widget holding :meth:`ExplorerFigure.png`, sent as binary) and
    the text beneath it (the solutions, the first-order sd and, where Tables III-V print the
    entry, the printed value beside the Monte Carlo's band); an update that raises shows its
    traceback beneath them, until the next update succeeds.  It opens on the study's reading
    (:data:`STUDY_READING`); two buttons after the controls set the study's reading or the
    plain one (:data:`PLAIN_READING`).

    Returns
    -------
    ipywidgets.VBox
        The controls, the figure, the text and the error output (CSS class
        ``sixpoint-explorer``; the figure ``sixpoint-figure``, the text ``sixpoint-summary``).

    Examples
    --------
    >>> box = widget()                                 # it shows the first update at once
    >>> controls, figure, text, errors = box.children
    >>> [c.description for c in controls.children[:4]]
    ['noise', 'triplet', 'rig', 'distribution']
    >>> noise = controls.children[0]
    >>> noise.min, noise.max, noise.step, bytes(figure.value[:4])
    (0.5, 5.5, 1.0, b'\\x89PNG')
    >>> noise.value = 2.5                              # a move updates the text in place
    >>> "first-order sd" in text.value and errors.outputs == ()
    True
    >>> "Not ruled out: " in text.value                # the study's reading, said to be so
    True
    >>> values = {c.description: c.value for c in controls.children[:-2]}
    >>> values["rig"], values["views"]                 # it opens on the study's reading
    ('scan_best', 'shared')
    >>> controls.children[-1].click()                  # the plain reading, one click away
    >>> values = {c.description: c.value for c in controls.children[:-2]}
    >>> values["rig"], values["views"], values["distribution"]
    ('guess_60cm', 'independent', 'uniform')
    >>> "Ruled out: " in text.value                    # the plain reading, said to be so
    True
    """
    import html

    import ipywidgets as widgets

    from ..simulated.protocol import FACTORS, Reading
    from ..simulated.rig import load_rigs

    factors = ("distribution", "width", "views", "rounding", "points", "fill")
    controls = [widgets.FloatSlider(value=1.5, min=0.5, max=5.5, step=1.0, description="noise"),
                widgets.Dropdown(options=["1,2,3", "4,5,6", "7,8,9", "1,5,9"],
                                 description="triplet"),
                widgets.Dropdown(options=list(load_rigs()), description="rig"),
                *(widgets.Dropdown(options=list(FACTORS[f]), description=f) for f in factors)]
    buttons = [widgets.Button(description=label) for label in ("the study's reading",
                                                                  "the plain reading")]
    figure = ExplorerFigure()
    width, height = (figure.figure.get_size_inches() * figure.figure.dpi).round().astype(int)
    image = widgets.Image(format="png", layout=widgets.Layout(width=f"{width}px",
                                                              height=f"{height}px"))
    text = widgets.HTML()
    errors = widgets.Output()
    image.add_class("sixpoint-figure")
    text.add_class("sixpoint-summary")

    failed = []                                 # whether the error output shows a traceback

    def update(_=None):
        values = {c.description: c.value for c in controls}
        try:
            reading = Reading(*(values[f] for f in factors[:3]), "scaled",
                              *(values[f] for f in factors[3:]))
            result = explore(values["noise"], tuple(int(v) for v in values["triplet"].split(",")),
                             rig=values["rig"], reading=reading, plot=False)
            figure.update(result)
            image.value = figure.png()
            said = standing(values["rig"], reading, tests)
            text.value = (f"<p class='sixpoint-standing'>{html.escape(said)}</p>"
                          f"<pre>{html.escape(summary(result))}</pre>")
        except Exception:
            errors.outputs, failed[:] = (), [True]
            with errors:                        # shows the traceback in the widget (IPython)
                raise
        else:
            if failed:
                errors.outputs, failed[:] = (), []

    held = []                                   # a button's several changes: one update

    def observed(change):
        if not held:
            update(change)

    def choose(rig_reading):
        rig, levels = rig_reading
        chosen = {"rig": rig, **dict(zip(FACTORS, levels))}
        held.append(True)
        try:
            for control in controls[2:]:
                control.value = chosen[control.description]
        finally:
            held.pop()
        update()

    for control in controls:
        control.observe(observed, names="value")
    buttons[0].on_click(lambda _: choose(STUDY_READING))
    buttons[1].on_click(lambda _: choose(PLAIN_READING))
    choose(STUDY_READING)
    for control in controls + buttons:          # three columns that share the cell's width
        control.layout.width = "95%"
    box = widgets.VBox([widgets.GridBox(controls + buttons, layout=widgets.Layout(
        grid_template_columns="repeat(3, minmax(0, 1fr))")), image, text, errors])
    box.add_class("sixpoint-explorer")
    return box
