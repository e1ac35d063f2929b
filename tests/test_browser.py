"""The explorer notebook in a real browser (:mod:`sixpoint.study.browser`): JupyterLab on a free
local port, the notebook opened in headless Chromium, run all, the noise slider moved one step,
and the widget's output checked for exactly one figure, the new solutions and no error.

Each step waits for the state it then asserts (the server answering, the kernel idle with every
cell executed, the new readout, the new text with one decoded figure of real size), and checks
that it stays so; the timeout only bounds the wait.  It needs Debian's ``chromium`` and
``chromium-driver`` packages (``.ci/run`` installs them when it runs as root); elsewhere it skips,
saying why.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from sixpoint.study.browser import ExplorerPage, browser_binaries, chromium, jupyterlab

NOTEBOOK = Path(__file__).resolve().parents[1] / "notebooks" / "06_explorer.ipynb"

needs_browser = pytest.mark.skipif(
    not all(browser_binaries()),
    reason="browser test: needs Chromium and ChromeDriver (Debian: apt-get install chromium "
           "chromium-driver; or set SIXPOINT_CHROMIUM and SIXPOINT_CHROMEDRIVER)")


@pytest.fixture
def page(tmp_path):
    pytest.importorskip("jupyterlab")
    pytest.importorskip("selenium")
    with jupyterlab(NOTEBOOK, tmp_path / "lab") as url, chromium(tmp_path / "chromium") as driver:
        yield ExplorerPage(driver, url)


@needs_browser
def test_explorer_runs_in_jupyterlab(page, tmp_path):
    from selenium.webdriver.common.keys import Keys

    first = page.run_all()
    assert page.state()["readouts"][0] == "1.50"
    page.settled(first)
    page.press(Keys.ARROW_RIGHT)                       # one step: 1.5 -> 2.5 px
    moved = page.wait_for_update(first, readout="2.50")
    state = page.settled(moved)
    page.driver.save_screenshot(str(tmp_path / "explorer.png"))
    assert len(moved["figures"]) == 1 and moved["figures"][0]["width"] > 500
    assert "alpha" in moved["text"] and "first-order sd" in moved["text"]
    assert not state["errors"], state["errors"]
    assert state["images"] == 1, f"{state['images']} figures in the widget's cell"


def test_shown_requires_one_decoded_figure_and_a_change():
    """The state the test waits for: text alone, a figure not yet decoded, two figures or an
    unchanged output are not an update shown in full."""
    figure = {"decoded": True, "width": 900, "height": 200, "src": "1:a"}
    output = {"text": "alpha ... first-order sd", "figures": [figure]}
    state = {"idle": True, "executed": True, "outputs": [output]}
    assert ExplorerPage.shown(state) == output
    assert ExplorerPage.shown({**state, "idle": False}) is None
    assert ExplorerPage.shown({**state, "outputs": [{**output, "figures": []}]}) is None
    assert ExplorerPage.shown({**state, "outputs": [
        {**output, "figures": [{**figure, "decoded": False}]}]}) is None
    assert ExplorerPage.shown({**state, "outputs": [
        {**output, "figures": [figure, figure]}]}) is None
    assert ExplorerPage.shown(state, previous=output) is None
    changed = {"text": "new text first-order sd", "figures": [{**figure, "src": "2:b"}]}
    assert ExplorerPage.shown({**state, "outputs": [changed]}, previous=output) == changed
    assert ExplorerPage.shown({**state, "outputs": [{**changed, "figures": [figure]}]},
                              previous=output) is None
