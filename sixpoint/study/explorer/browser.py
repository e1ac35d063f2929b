"""The explorer notebook in a real browser: JupyterLab on a free local port and headless Chromium
driven by selenium.  The browser test (``tests/test_browser.py``) and the explorer's latency
benchmark drive the page through :class:`ExplorerPage`.

Every wait here waits for a state of the page (the server answering, the kernel idle, the
explorer -- the element of CSS class ``sixpoint-explorer`` -- showing its text and a decoded
figure); the timeout only bounds it.  :meth:`ExplorerPage.timed_move` also reads the page's own
clock, from a key going down to the frame painted with the new figure.  Needs the ``test``
extra (selenium) and Debian's ``chromium`` and ``chromium-driver``; ``SIXPOINT_CHROMIUM`` and
``SIXPOINT_CHROMEDRIVER`` name other binaries.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

__all__ = ["TIMEOUT", "browser_binaries", "one_cell_notebook", "jupyterlab", "make_lab",
           "chromium", "ExplorerPage", "REPORT_OUTPUTS", "report_outputs"]

#: Seconds that bound each wait (server, kernel, run-all, one update).
TIMEOUT = 240


def browser_binaries():
    """``(chromium, chromedriver)`` paths, either None where not found.

    Examples
    --------
    >>> len(browser_binaries())
    2
    """
    return (os.environ.get("SIXPOINT_CHROMIUM") or shutil.which("chromium"),
            os.environ.get("SIXPOINT_CHROMEDRIVER") or shutil.which("chromedriver"))


def one_cell_notebook(code, path):
    """Write a notebook of one code cell ``code`` for the Python 3 kernel to ``path``; returns
    the path (for :func:`jupyterlab`).

    Examples
    --------
    >>> import nbformat, pathlib, tempfile
    >>> path = one_cell_notebook("1 + 1", pathlib.Path(tempfile.mkdtemp()) / "one.ipynb")
    >>> nbformat.read(path, as_version=4).cells[0].source
    '1 + 1'
    """
    import nbformat

    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(code)])
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                       "language": "python"}
    nbformat.write(notebook, path)
    return path


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def jupyterlab(notebook, folder):
    """A JupyterLab server on a free port serving a copy of ``notebook``, with its configuration,
    runtime, data and workspace folders under ``folder`` and a user's inline backend
    (``MPLBACKEND`` unset); yields the notebook's URL once the server answers.

    Examples
    --------
    >>> with jupyterlab("notebooks/06_explorer.ipynb", "/tmp/lab") as url:   # doctest: +SKIP
    ...     print(url.split("?")[0])
    http://127.0.0.1:.../lab/tree/06_explorer.ipynb
    """
    folder = Path(folder)
    root = folder / "root"
    root.mkdir(parents=True, exist_ok=True)
    shutil.copy(notebook, root / Path(notebook).name)
    port, token = _free_port(), os.urandom(16).hex()
    command = [sys.executable, "-m", "jupyterlab", "--no-browser", "--allow-root",
               "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={port}",
               "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}",
               f"--ServerApp.root_dir={root}", "--LabApp.expose_app_in_browser=True"]
    with _server(command, folder, port, token, None):
        yield f"http://127.0.0.1:{port}/lab/tree/{Path(notebook).name}?token={token}"


@contextlib.contextmanager
def make_lab(checkout, folder):
    """``make lab`` in ``checkout``, as a reader runs it, with ``LAB_ARGS`` setting what a test
    needs: no browser of its own, a free local port, a token, and the page's app exposed to
    scripts; JupyterLab's configuration, runtime, data and workspace folders under ``folder``.
    Yields the report's URL once the server answers (``jupyter lab FILE`` serves the file's
    folder, ``notebooks/``); on leaving, the server's process group (make and JupyterLab) is
    ended.

    Examples
    --------
    >>> with make_lab(".", "/tmp/lab") as url:                  # doctest: +SKIP
    ...     print(url.split("?")[0])
    http://127.0.0.1:.../lab/tree/00_report.ipynb
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    port, token = _free_port(), os.urandom(16).hex()
    options = ["--no-browser", "--allow-root", "--ServerApp.ip=127.0.0.1",
               f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
               f"--IdentityProvider.token={token}", "--LabApp.expose_app_in_browser=True"]
    command = ["make", "--no-print-directory", "lab", f"LAB_ARGS={' '.join(options)}"]
    with _server(command, folder, port, token, Path(checkout)):
        yield f"http://127.0.0.1:{port}/lab/tree/00_report.ipynb?token={token}"


@contextlib.contextmanager
def _server(command, folder, port, token, cwd):
    """Run ``command`` (a JupyterLab server on ``port`` with ``token``) in its own process
    group, its Jupyter folders under ``folder``, a user's inline backend (``MPLBACKEND``
    unset); return once its API answers (the state waited for), end the group on leaving."""
    import signal

    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env.update({name: str(folder / sub) for name, sub in [
        ("JUPYTER_CONFIG_DIR", "config"), ("JUPYTER_RUNTIME_DIR", "runtime"),
        ("JUPYTER_DATA_DIR", "data"), ("JUPYTERLAB_WORKSPACES_DIR", "workspaces")]})
    log_path = folder / "server.log"
    with open(log_path, "w") as log:
        server = subprocess.Popen(command, env=env, cwd=cwd, stdout=log,
                                  stderr=subprocess.STDOUT, start_new_session=True)
        try:
            deadline = time.monotonic() + TIMEOUT
            while True:                      # the state waited for: the API answers
                if server.poll() is not None:
                    raise RuntimeError(f"JupyterLab exited:\n{log_path.read_text()}")
                try:
                    urllib.request.urlopen(
                        f"http://127.0.0.1:{port}/api/status?token={token}", timeout=5)
                    break
                except OSError:
                    if time.monotonic() > deadline:
                        raise TimeoutError(f"JupyterLab did not answer within {TIMEOUT} s:\n"
                                           f"{log_path.read_text()}") from None
                    time.sleep(0.2)
            yield
        finally:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(server.pid, signal.SIGTERM)
            try:
                server.wait(timeout=60)
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(server.pid, signal.SIGKILL)
                server.wait()


@contextlib.contextmanager
def chromium(folder, width=1400, height=2000):
    """Headless Chromium under ChromeDriver, its profile in ``folder``.

    Examples
    --------
    >>> with chromium("/tmp/profile") as driver:                # doctest: +SKIP
    ...     page = ExplorerPage(driver, url)
    ...     first = page.run_all()
    """
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    binary, driver_binary = browser_binaries()
    options = webdriver.ChromeOptions()
    options.binary_location = binary
    for flag in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--disable-quic", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync",
                 "--disable-renderer-backgrounding", "--disable-background-timer-throttling",
                 f"--window-size={width},{height}", f"--user-data-dir={folder}"]:
        options.add_argument(flag)
    driver = webdriver.Chrome(options=options, service=Service(driver_binary))
    driver.set_script_timeout(TIMEOUT)
    try:
        yield driver
    finally:
        driver.quit()


# One look at the page, taken in one script so that its parts agree: the kernel's state, each
# explorer's text and figures (decoded or not), the readouts, the images anywhere in the
# explorer's cell (a figure shown twice would be one more) and the error outputs.
_STATE = """
const app = window.jupyterapp;
const w = app && app.shell.currentWidget;
const k = w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
const explorers = Array.from(document.querySelectorAll('.jp-OutputArea-output .sixpoint-explorer'));
const cells = w && w.content && w.content.widgets ? w.content.widgets : [];
const code = cells.filter(c => c.model.type === 'code');
return {
  idle: !!k && k.connectionStatus === 'connected' && k.status === 'idle',
  executed: code.length > 0 && code.every(c => c.model.executionCount !== null),
  outputs: explorers.map(e => ({
    text: Array.from(e.querySelectorAll('.sixpoint-summary')).map(t => t.innerText).join(''),
    figures: Array.from(e.querySelectorAll('img')).map(i => ({
      decoded: i.complete && i.naturalWidth > 0, width: i.getBoundingClientRect().width,
      height: i.getBoundingClientRect().height, src: i.src.length + ':' + i.src.slice(-64)}))})),
  readouts: Array.from(document.querySelectorAll('.widget-readout')).map(r => r.innerText),
  images: explorers.length === 1 && explorers[0].closest('.jp-Cell')
    ? explorers[0].closest('.jp-Cell').querySelectorAll('.jp-OutputArea-output img').length : -1,
  errors: Array.from(document.querySelectorAll(
    "[data-mime-type='application/vnd.jupyter.stderr'], " +
    "[data-mime-type='application/vnd.jupyter.error']")).map(e => e.innerText)};
"""

# The page's own clock (performance.now(), ms), installed once and cleared at each call: when a
# key went down, and the first frame painted after each figure of the explorer decoded ('load')
# and after each change of its text, with the figure's source and the text then shown.  A
# callback of requestAnimationFrame runs before the next paint; a timeout set in it runs after.
_CLOCK = """
if (!window.__sixpointClock) {
  const clock = window.__sixpointClock = {events: []};
  const explorer = document.querySelector('.jp-OutputArea-output .sixpoint-explorer');
  const after_paint = (kind, read) => requestAnimationFrame(() => setTimeout(() =>
    clock.events.push({kind: kind, t: performance.now(), value: read()}), 0));
  document.addEventListener('keydown', () => clock.events.push(
    {kind: 'key', t: performance.now(), value: null}), true);
  explorer.addEventListener('load', e => {
    const i = e.target;
    if (i.tagName === 'IMG') after_paint('figure', () => i.src.length + ':' + i.src.slice(-64));
  }, true);
  const summary = () => Array.from(explorer.querySelectorAll('.sixpoint-summary'))
    .map(t => t.innerText).join('');
  new MutationObserver(() => after_paint('text', summary))
    .observe(explorer, {subtree: true, childList: true, characterData: true});
}
window.__sixpointClock.events = [];
"""


#: The text of every output shown in the notebook open in the page, and whether it has loaded
#: (its cells exist and none waits to be rendered).
REPORT_OUTPUTS = """
const app = window.jupyterapp;
const w = app && app.shell.currentWidget;
const ready = !!w && !!w.context && w.context.isReady && !!w.content && w.content.widgets
  && w.content.widgets.length > 0;
return {ready: !!ready,
        outputs: Array.from(document.querySelectorAll('.jp-OutputArea-output'))
          .map(o => o.innerText)};
"""


def report_outputs(driver):
    """The outputs of the notebook open in ``driver``'s page (:data:`REPORT_OUTPUTS`): a dict
    of ``ready`` and ``outputs``, the text of each output shown.

    Examples
    --------
    >>> with make_lab(".", "/tmp/lab") as url, chromium("/tmp/profile") as driver:  # doctest: +SKIP
    ...     driver.get(url)
    ...     sorted(report_outputs(driver))
    ['outputs', 'ready']
    """
    return driver.execute_script(REPORT_OUTPUTS)


class ExplorerPage:
    """The explorer notebook open in ``driver`` at ``url``: run it, move its noise slider, and
    wait for the explorer's output to show a given update in full (looking every ``poll``
    seconds)."""

    def __init__(self, driver, url, poll=0.1):
        from selenium.webdriver.support.ui import WebDriverWait

        self.driver = driver
        self.wait = WebDriverWait(driver, TIMEOUT, poll_frequency=poll)
        driver.get(url)
        self.wait.until(lambda d: self.state()["idle"])

    def state(self) -> dict:
        """The page's state now (see ``_STATE``)."""
        return self.driver.execute_script(_STATE)

    @staticmethod
    def shown(state, previous=None):
        """The explorer's output in ``state`` if it shows one update in full: one explorer
        with its printed solutions and exactly one decoded figure of real size, the kernel idle
        and every cell executed, and (given ``previous``, an earlier such output) both its text
        and its figure changed; otherwise None."""
        if not (state["idle"] and state["executed"] and len(state["outputs"]) == 1):
            return None
        output = state["outputs"][0]
        figures = output["figures"]
        if not ("first-order sd" in output["text"] and len(figures) == 1
                and figures[0]["decoded"] and figures[0]["width"] > 500
                and figures[0]["height"] > 100):
            return None
        if previous is not None and (output["text"] == previous["text"]
                                     or figures[0]["src"] == previous["figures"][0]["src"]):
            return None
        return output

    def run_all(self) -> dict:
        """Run every cell; the explorer's first output, once shown in full."""
        self.driver.execute_script(
            "window.jupyterapp.commands.execute('notebook:run-all-cells')")
        return self.wait.until(lambda d: self.shown(self.state()))

    def _focus(self, slider):
        """Slider number ``slider``'s handle, clicked (focused)."""
        from selenium.webdriver.common.by import By

        handle = self.driver.find_elements(By.CSS_SELECTOR, ".noUi-handle")[slider]
        handle.click()
        return handle

    def press(self, key, slider=0):
        """Focus slider number ``slider`` and press ``key`` (a selenium ``Keys`` value)."""
        self._focus(slider).send_keys(key)

    def timed_move(self, key, previous, readout=None, slider=0):
        """Press ``key`` on slider number ``slider`` and wait for the next output after
        ``previous`` (:meth:`wait_for_update`); returns ``(output, seconds, round_trip)``:
        ``seconds`` on the page's clock from the key going down to the first frame painted
        with both the output's figure decoded and its text shown, and ``round_trip`` on this
        process's clock from sending the key to seeing the output in full (which adds
        WebDriver's round trips, the polling and the kernel's turning idle)."""
        handle = self._focus(slider)
        self.driver.execute_script(_CLOCK)
        start = time.perf_counter()
        handle.send_keys(key)
        output = self.wait_for_update(previous, readout=readout, slider=slider)
        round_trip = time.perf_counter() - start

        def painted(_):                         # a tuple: 0.0 s would read as not yet
            seconds = self.painted(self.driver.execute_script(
                "return window.__sixpointClock.events"), output)
            return None if seconds is None else (seconds,)
        return output, self.wait.until(painted)[0], round_trip

    @staticmethod
    def painted(events, output):
        """Seconds from the first key down in ``events`` (the page's clock, ``_CLOCK``) to the
        first frame painted with both ``output``'s figure and its text, or None while either
        (or the key) is missing; a frame painted before the key is not counted."""
        key = next((e["t"] for e in events if e["kind"] == "key"), None)
        if key is None:
            return None
        first = [next((e["t"] for e in events if e["kind"] == kind and e["value"] == wanted
                       and e["t"] >= key), None)
                 for kind, wanted in (("figure", output["figures"][0]["src"]),
                                      ("text", output["text"]))]
        if None in first:
            return None
        return (max(first) - key) / 1000.0

    def wait_for_update(self, previous, readout=None, slider=0) -> dict:
        """The explorer's next output after ``previous``, once shown in full (and, given
        ``readout``, with slider number ``slider`` reading it)."""
        def updated(_):
            state = self.state()
            if readout is not None and state["readouts"][slider] != readout:
                return None
            return self.shown(state, previous)
        return self.wait.until(updated)

    def settled(self, output, seconds=1.0) -> dict:
        """The page's state after looking at it for ``seconds`` more, every look required to
        show ``output`` still -- the same text and figures in the one explorer: the check
        (not a wait) that nothing arrives once the update is complete, such as a second
        figure.  The kernel may turn busy meanwhile (widget messages); the output may not
        change."""
        end = time.monotonic() + seconds
        while True:
            state = self.state()
            now = state["outputs"][0] if len(state["outputs"]) == 1 else state["outputs"]
            assert now == output, f"the output changed after it was complete: {now} != {output}"
            if time.monotonic() > end:
                return state
            time.sleep(0.1)
