"""The explorer notebook in a real browser (:mod:`sixpoint.study.explorer.browser`): JupyterLab on a free
local port, the notebook opened in headless Chromium, run all, the noise slider moved one step
(timed as the latency benchmark times it), and the explorer checked for exactly one figure, the
new solutions and no error.

Each step waits for the state it then asserts (the server answering, the kernel idle with every
cell executed, the new readout, the new text with one decoded figure of real size), and checks
that it stays so; the timeout only bounds the wait.  It needs Debian's ``chromium`` and
``chromium-driver`` packages (``.ci/run`` installs them when it runs as root); elsewhere it skips,
saying why.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from sixpoint.study.explorer.browser import (ExplorerPage, browser_binaries, chromium, jupyterlab,
                                    make_lab, one_cell_notebook, report_outputs)

CHECKOUT = Path(__file__).resolve().parents[1]
NOTEBOOK = CHECKOUT / "notebooks" / "06_explorer.ipynb"
REPORT = CHECKOUT / "notebooks" / "00_report.ipynb"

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
    moved, seconds, round_trip = page.timed_move(Keys.ARROW_RIGHT, first, readout="2.50")
    state = page.settled(moved)                        # one step: 1.5 -> 2.5 px
    page.driver.save_screenshot(str(tmp_path / "explorer.png"))
    assert len(moved["figures"]) == 1 and moved["figures"][0]["width"] > 500
    assert "alpha" in moved["text"] and "first-order sd" in moved["text"]
    assert seconds > 0 and round_trip > 0              # the page's clock saw key, figure, text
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


def test_painted_counts_from_the_key_to_the_frame_with_both():
    """The latency the benchmark reports: from the key down to the first frame painted with the
    output's figure and its text, whichever came later; figures or texts of other outputs, and
    frames painted before the key, are not counted."""
    output = {"text": "new first-order sd", "figures": [{"src": "9:new"}]}
    events = [{"kind": "figure", "t": 5.0, "value": "9:new"},        # before the key
              {"kind": "key", "t": 10.0, "value": None},
              {"kind": "text", "t": 40.0, "value": "old first-order sd"},
              {"kind": "figure", "t": 60.0, "value": "9:old"},
              {"kind": "figure", "t": 70.0, "value": "9:new"},
              {"kind": "text", "t": 90.0, "value": "new first-order sd"},
              {"kind": "figure", "t": 120.0, "value": "9:new"}]
    assert ExplorerPage.painted(events, output) == pytest.approx(0.080)
    assert ExplorerPage.painted(events[:5], output) is None             # no new text yet
    assert ExplorerPage.painted(events[2:], output) is None             # no key
    early_text = [events[1], {**events[5], "t": 20.0}, events[4]]
    assert ExplorerPage.painted(early_text, output) == pytest.approx(0.060)


def _until(page, condition):
    """The page's first state that meets ``condition`` (waited for; the timeout bounds it)."""
    return page.wait.until(lambda _: state if condition(state := page.state()) else None)


@needs_browser
def test_explorer_shows_an_error_and_clears_it(tmp_path):
    """An update that raises shows its traceback inside the explorer, in the page, and the next
    good update clears it (here ``explore`` is made to fail at 2.5 px)."""
    pytest.importorskip("jupyterlab")
    pytest.importorskip("selenium")
    from selenium.webdriver.common.keys import Keys

    path = one_cell_notebook(
        "import sixpoint.study.explorer.app as explorer\n"
        "good = explorer.explore\n"
        "def failing(noise, *args, **kwargs):\n"
        "    if noise == 2.5:\n"
        "        raise ZeroDivisionError('made to fail at 2.5 px')\n"
        "    return good(noise, *args, **kwargs)\n"
        "explorer.explore = failing\n"
        "explorer.widget()",
        tmp_path / "failing_explorer.ipynb")
    with jupyterlab(path, tmp_path / "lab") as url, chromium(tmp_path / "chromium") as driver:
        page = ExplorerPage(driver, url)
        first = page.run_all()
        page.press(Keys.ARROW_RIGHT)
        failed = _until(page, lambda s: s["errors"] and s["idle"] and s["readouts"][0] == "2.50")
        assert "made to fail at 2.5 px" in "".join(failed["errors"])
        assert driver.execute_script(                   # JupyterLab renders it as stderr
            "return document.querySelectorAll(\".sixpoint-explorer [data-mime-type="
            "'application/vnd.jupyter.stderr'], .sixpoint-explorer [data-mime-type="
            "'application/vnd.jupyter.error']\").length") == 1
        assert failed["outputs"] == [first]             # the last good update stays shown
        page.press(Keys.ARROW_LEFT)
        cleared = _until(page, lambda s: not s["errors"] and s["readouts"][0] == "1.50"
                         and page.shown(s))
        assert page.shown(cleared)["text"] == first["text"]


def _summary_lines():
    """The report's summary table as notebook 00 prints it (the README's table): its committed
    output, line by line."""
    import nbformat
    notebook = nbformat.read(REPORT, as_version=4)
    cell = next(c for c in notebook.cells if c.cell_type == "code"
                and "summary.readme_table(table)" in c.source)
    return "".join(o["text"] for o in cell.outputs if o.get("name") == "stdout").splitlines()


def _holds(output, lines):
    shown = [line.strip() for line in output.splitlines()]
    return all(line.strip() in shown for line in lines)


def test_the_summary_check_can_fail():
    """The state waited for below: every line of the summary table in one output; a table with
    a row missing or changed is not it."""
    lines = _summary_lines()
    assert lines[0].startswith("| the paper |") and any("| Table I |" in line for line in lines)
    assert _holds("\n".join(lines), lines)
    assert not _holds("\n".join(lines[:-1]), lines)
    assert not _holds("\n".join(lines).replace("| Table I |", "| Table 1 |"), lines)


@needs_browser
def test_make_lab_opens_the_report_with_its_summary_table(tmp_path):
    """`make lab` (the README's command), with --no-browser and the port and token this test
    sets, serves the report; Chromium opens it, and the rendered page shows the summary table
    line for line as notebook 00 printed it. Opening it leaves the checkout as it was."""
    pytest.importorskip("jupyterlab")
    pytest.importorskip("selenium")
    import subprocess

    from selenium.webdriver.support.ui import WebDriverWait

    from sixpoint.study.explorer.browser import TIMEOUT
    lines = _summary_lines()
    status = ["git", "status", "--porcelain", "--untracked-files=all"]
    before = subprocess.run(status, cwd=CHECKOUT, capture_output=True, text=True).stdout
    with make_lab(CHECKOUT, tmp_path / "lab") as url, \
            chromium(tmp_path / "chromium") as driver:
        driver.get(url)
        wait = WebDriverWait(driver, TIMEOUT, poll_frequency=0.2)

        def shown(_):
            state = report_outputs(driver)
            found = [o for o in state["outputs"] if _holds(o, lines)]
            return found if state["ready"] and found else None
        found = wait.until(shown)
        assert len(found) == 1
        assert "reproduced in part" in found[0]
        driver.save_screenshot(str(tmp_path / "report.png"))
    after = subprocess.run(status, cwd=CHECKOUT, capture_output=True, text=True).stdout
    assert after == before
