import io
import inspect
import pathlib

import numpy as np
import pytest

import sixpoint
from sixpoint.study.explorer.app import explore


class TestExplore:
    def test_paper_protocol(self):
        out = explore(noise=0.5, triplet=(4, 5, 6), plot=False)
        assert out.monte_carlo is None and out.figure is None
        assert 1 <= len(out.solutions) <= 3 and out.first_order_sd.shape == (3,)

    def test_monte_carlo_and_figure(self):
        out = explore(noise=1.0, protocol="monte-carlo", draws=50, rng=1)
        assert out.monte_carlo.shape == (50, 4) and out.figure is not None

    def test_rig_override_changes_sensitivity(self):
        near = explore(noise=1.0, radius_cm=40, plot=False).first_order_sd
        far = explore(noise=1.0, radius_cm=200, plot=False).first_order_sd
        assert not np.allclose(near, far)

    def test_bad_protocol(self):
        with pytest.raises(ValueError, match="`protocol`"):
            explore(protocol="bootstrap")


@pytest.mark.parametrize("name", sixpoint.__all__)
def test_public_api_documented_with_examples(name):
    obj = getattr(sixpoint, name)
    doc = inspect.getdoc(obj) or ""
    if inspect.isfunction(obj):
        for section in ("Parameters", "Returns", "Examples"):
            assert section in doc, f"{name} lacks a {section} section"
        assert ">>>" in doc
    else:
        assert doc, f"{name} has no docstring"


def _module_functions():
    import importlib
    import pkgutil
    skip = ("__main__", "derive_cubic_coefficients", "cubic_coefficients", "_validation")
    for info in pkgutil.walk_packages(sixpoint.__path__, "sixpoint."):
        if info.name.split(".")[-1] in skip:
            continue
        module = importlib.import_module(info.name)
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if inspect.isfunction(obj) and obj.__module__ == module.__name__:
                yield f"{info.name}.{name}", obj


UNDOCUMENTED_BY_EXAMPLE = {"sixpoint.cli.main"}  # documented by the module docstring and README


@pytest.mark.parametrize("name, function", list(_module_functions()), ids=lambda x: x if isinstance(x, str) else "")
def test_every_module_function_has_a_runnable_example(name, function):
    if name in UNDOCUMENTED_BY_EXAMPLE:
        pytest.skip("documented elsewhere")
    assert ">>>" in (function.__doc__ or ""), f"{name} has no Examples section"


class TestExplorerFigure:
    def test_updated_in_place(self):
        """Updates change the artists' data, not the figure: the same axes and artists, and
        each image panel's offsets drawn magnified."""
        from sixpoint.study.explorer.app import OFFSET_MAGNIFICATION, ExplorerFigure
        from sixpoint.study.simulated.protocol import Reading
        figure = ExplorerFigure()
        first = explore(noise=0.5, triplet=(1, 2, 3), reading=Reading(), draws=20, plot=False)
        figure.update(first)
        artists = [len(ax.get_children()) for ax in figure.figure.axes]
        second = explore(noise=4.5, triplet=(4, 5, 6), reading=Reading(views="shared"), draws=20,
                         plot=False)
        figure.update(second)
        assert [len(ax.get_children()) for ax in figure.figure.axes] == artists
        quiver = figure.offsets[0]
        np.testing.assert_allclose(np.column_stack([quiver.U, quiver.V]),
                                   OFFSET_MAGNIFICATION * (second.noisy[0] - second.exact[0]))
        assert figure.png()[:4] == b"\x89PNG"

    def test_printed_entry_beside_the_band(self):
        from sixpoint.study.explorer.app import summary
        from sixpoint.study.simulated.protocol import Reading
        out = explore(noise=2.5, triplet=(7, 8, 9), reading=Reading(views="shared"), draws=50,
                      plot=False)
        assert out.printed["table"] == "V" and len(out.printed["value"]) == 3
        assert "Table V prints" in summary(out) and "inside:" in summary(out)
        assert explore(noise=2.5, triplet=(1, 5, 9), plot=False).printed is None

    def test_blitted_png_is_a_fresh_figures(self):
        """The widget's PNG after a sequence of updates (new titles, the same titles, a new
        rig) is byte for byte that of a fresh figure showing the last one: the cached
        background follows the titles and the axes' boxes, and every moving artist is
        redrawn."""
        from sixpoint.study.explorer.app import ExplorerFigure
        from sixpoint.study.simulated.protocol import Reading
        sequence = [explore(noise=0.5, triplet=(1, 2, 3), reading=Reading(), draws=20,
                            plot=False),
                    explore(noise=4.5, triplet=(7, 8, 9), reading=Reading(views="shared"),
                            draws=20, plot=False),
                    explore(noise=2.5, triplet=(7, 8, 9), reading=Reading(views="shared"),
                            draws=20, plot=False),
                    explore(noise=2.5, triplet=(7, 8, 9), rig="forensic_fit",
                            reading=Reading(views="shared"), draws=20, plot=False)]
        figure = ExplorerFigure()
        for result in sequence:
            figure.update(result)
            shown = figure.png()
            fresh = ExplorerFigure()
            fresh.update(result)
            assert shown == fresh.png()

    def test_blitted_png_draws_what_savefig_draws(self):
        """Blitting draws the moving artists over the rest; up to the order of overlapping
        lines and frames its pixels are those of savefig (under 0.5 % of them differ)."""
        from PIL import Image

        from sixpoint.study.explorer.app import ExplorerFigure
        from sixpoint.study.simulated.protocol import Reading
        figure = ExplorerFigure()
        for noise, triplet in ((0.5, (1, 2, 3)), (4.5, (4, 5, 6))):
            figure.update(explore(noise=noise, triplet=triplet, reading=Reading(views="shared"),
                                  draws=50, plot=False))
            blitted = np.asarray(Image.open(io.BytesIO(figure.png())).convert("RGBA"), int)
            buffer = io.BytesIO()
            figure.figure.savefig(buffer, format="png")
            saved = np.asarray(Image.open(buffer).convert("RGBA"), int)
            assert blitted.shape == saved.shape
            assert (np.abs(blitted - saved).max(axis=2) > 0).mean() < 0.005


class TestWidget:
    def test_a_move_updates_figure_and_text_in_place(self):
        from sixpoint.study.explorer.app import widget
        box = widget()
        controls, figure, text, errors = box.children
        before = (bytes(figure.value), text.value)
        controls.children[0].value = 3.5
        assert bytes(figure.value) != before[0] and text.value != before[1]
        assert "first-order sd" in text.value and errors.outputs == ()
        assert "sixpoint-explorer" in box._dom_classes

    def test_an_update_that_raises_is_not_swallowed(self, monkeypatch):
        """Outside IPython the error propagates (in a kernel the Output widget shows its
        traceback); after an error, a good update clears the error output."""
        import sixpoint.study.explorer.app as explorer
        box = explorer.widget()
        controls, figure, text, errors = box.children
        good = explorer.explore
        monkeypatch.setattr(explorer, "explore", lambda *a, **k: 1 / 0)
        with pytest.raises(ZeroDivisionError):
            controls.children[0].value = 2.5
        monkeypatch.setattr(explorer, "explore", good)
        errors.append_stderr("the traceback of an earlier update\n")
        controls.children[0].value = 4.5
        assert errors.outputs == () and "first-order sd" in text.value


@pytest.mark.parametrize("name", ["explorer: Image and HTML widgets, blitted figure",
                                  "interactive, Output widget, blitted figure",
                                  "interactive, Output widget, savefig (the explorer before)"])
def test_benchmark_variants_build_an_explorer_the_harness_finds(name, capsys):
    """Each notebook the browser benchmark times builds, in a kernel's namespace, a widget with
    the classes the harness looks for and the noise slider first."""
    import ipywidgets as widgets

    from sixpoint.study.explorer.benchmark import VARIANTS
    *body, last = VARIANTS[name].strip().splitlines()
    namespace = {}
    exec("\n".join(body), namespace)
    box = eval(last, namespace)
    assert "sixpoint-explorer" in box._dom_classes
    summaries = [w for w in box.children if "sixpoint-summary" in w._dom_classes]
    controls = box.children[0].children if hasattr(box.children[0], "children") else box.children
    assert len(summaries) == 1 and isinstance(controls[0], widgets.FloatSlider)
    controls[0].value = 2.5
    assert "first-order sd" in capsys.readouterr().out or "first-order sd" in summaries[0].value


def test_the_readme_stays_a_front_door():
    """At most 120 lines; every notebook its summary table names, and every file it names in
    backticks, exists (tests/test_summary.py keeps the table's words in step with figures/)."""
    import re
    root = pathlib.Path(__file__).resolve().parents[1]
    text = (root / "README.md").read_text()
    assert len(text.splitlines()) <= 120
    numbers = {n for line in text.splitlines() if line.startswith("| ")
               for n in re.findall(r"\b\d\d\b", line.split("|")[-2])}
    notebooks = {p.name[:2] for p in (root / "notebooks").glob("*.ipynb")}
    assert numbers and numbers <= notebooks, numbers - notebooks
    for name in re.findall(r"`((?:notebooks|figures|data|tests)/[^`*]+)`", text):
        assert (root / name).exists(), name
