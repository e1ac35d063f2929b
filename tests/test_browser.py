"""The explorer notebook in a real browser: JupyterLab on a free local port, the notebook opened in
headless Chromium (driven by selenium), run all, the noise slider moved one step, and the widget's
output checked for exactly one figure, the new solutions and no error.

It needs Debian's ``chromium`` and ``chromium-driver`` packages (``.ci/run`` installs them when it
runs as root); elsewhere it skips, saying why.  Set ``SIXPOINT_CHROMIUM`` and
``SIXPOINT_CHROMEDRIVER`` to use other binaries.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

NOTEBOOK = Path(__file__).resolve().parents[1] / "notebooks" / "06_explorer.ipynb"
CHROMIUM = os.environ.get("SIXPOINT_CHROMIUM") or shutil.which("chromium")
CHROMEDRIVER = os.environ.get("SIXPOINT_CHROMEDRIVER") or shutil.which("chromedriver")
#: Seconds allowed for the server, the kernel, run-all and one update.
TIMEOUT = 180

pytestmark = pytest.mark.skipif(
    not (CHROMIUM and CHROMEDRIVER),
    reason="browser test: needs Chromium and ChromeDriver (Debian: apt-get install chromium "
           "chromium-driver; or set SIXPOINT_CHROMIUM and SIXPOINT_CHROMEDRIVER)")

# The widget's output area, its figures, and any error or stderr output in the page.
OUTPUT = ".jp-OutputArea-output .widget-output"
ERRORS = ("[data-mime-type='application/vnd.jupyter.stderr'], "
          "[data-mime-type='application/vnd.jupyter.error']")


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def jupyterlab(tmp_path):
    """A JupyterLab server on a free port serving a copy of the explorer notebook, with its own
    configuration, runtime and workspace folders; yields its URL of the notebook."""
    pytest.importorskip("jupyterlab")
    root = tmp_path / "root"
    root.mkdir()
    shutil.copy(NOTEBOOK, root / NOTEBOOK.name)
    port, token = _free_port(), os.urandom(16).hex()
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}   # a user's inline backend
    env.update({name: str(tmp_path / folder) for name, folder in [
        ("JUPYTER_CONFIG_DIR", "config"), ("JUPYTER_RUNTIME_DIR", "runtime"),
        ("JUPYTER_DATA_DIR", "data"), ("JUPYTERLAB_WORKSPACES_DIR", "workspaces")]})
    log = open(tmp_path / "server.log", "w")
    server = subprocess.Popen(
        [sys.executable, "-m", "jupyterlab", "--no-browser", "--allow-root",
         "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
         f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}",
         "--LabApp.expose_app_in_browser=True"],
        env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + TIMEOUT
        while True:
            assert server.poll() is None, (tmp_path / "server.log").read_text()
            try:
                urllib.request.urlopen(f"http://127.0.0.1:{port}/api/status?token={token}",
                                       timeout=5)
                break
            except OSError:
                assert time.monotonic() < deadline, "JupyterLab did not start"
                time.sleep(0.5)
        yield f"http://127.0.0.1:{port}/lab/tree/{NOTEBOOK.name}?token={token}"
    finally:
        server.terminate()
        server.wait(timeout=30)
        log.close()


@pytest.fixture
def browser(tmp_path):
    webdriver = pytest.importorskip("selenium.webdriver")
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--disable-quic", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--window-size=1400,2000",
                 f"--user-data-dir={tmp_path / 'chromium'}"]:
        options.add_argument(flag)
    driver = webdriver.Chrome(options=options, service=Service(CHROMEDRIVER))
    try:
        yield driver
    finally:
        driver.quit()


KERNEL_IDLE = """
const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
const k = w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
return !!k && k.connectionStatus === 'connected' && k.status === 'idle';"""


def test_explorer_runs_in_jupyterlab(jupyterlab, browser, tmp_path):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import WebDriverWait

    wait = WebDriverWait(browser, TIMEOUT, poll_frequency=0.25)
    browser.get(jupyterlab)
    wait.until(lambda d: d.execute_script(KERNEL_IDLE))
    browser.execute_script("window.jupyterapp.commands.execute('notebook:run-all-cells')")

    def output(d):
        outputs = d.find_elements(By.CSS_SELECTOR, OUTPUT)
        return outputs[0] if len(outputs) == 1 and "first-order sd" in outputs[0].text else None

    first = wait.until(output).text
    wait.until(lambda d: d.execute_script(KERNEL_IDLE))
    readouts = browser.find_elements(By.CSS_SELECTOR, ".widget-readout")
    assert readouts[0].text == "1.50"
    handle = browser.find_elements(By.CSS_SELECTOR, ".noUi-handle")[0]
    handle.click()
    handle.send_keys(Keys.ARROW_RIGHT)                      # one step: 1.5 -> 2.5 px
    wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, ".widget-readout")[0].text == "2.50")
    moved = wait.until(lambda d: output(d) is not None and output(d).text != first
                       and d.execute_script(KERNEL_IDLE) and output(d))
    browser.save_screenshot(str(tmp_path / "explorer.png"))
    figures = moved.find_elements(By.CSS_SELECTOR, "img")
    assert len(figures) == 1, f"{len(figures)} figures in the widget's output"
    assert figures[0].size["width"] > 500 and figures[0].size["height"] > 100
    assert "alpha" in moved.text and "first-order sd" in moved.text
    errors = [e.text for e in browser.find_elements(By.CSS_SELECTOR, ERRORS)]
    assert not errors, errors
    assert len(browser.find_elements(By.CSS_SELECTOR, ".jp-OutputArea-output img")) == 1
