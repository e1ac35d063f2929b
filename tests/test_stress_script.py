"""tests/stress/under_load.py: it runs the command the given number of times, counts the
failures, and leaves no busy process behind, even when it is terminated."""

import os
import pathlib
import signal
import subprocess
import sys
import time

SCRIPT = pathlib.Path(__file__).parent / "stress" / "under_load.py"


def run(*command, repeat=2):
    return subprocess.run([sys.executable, str(SCRIPT), "--repeat", str(repeat), "--hogs", "1",
                           "--", *command], capture_output=True, text=True)


def hog_pids(text):
    line = next(line for line in text.splitlines() if "busy processes" in line)
    return [int(p) for p in line.split("[")[1].split("]")[0].split(",")]


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie is gone for this purpose: read its state
    status = pathlib.Path(f"/proc/{pid}/status")
    return status.exists() and "zombie" not in status.read_text()


def test_counts_passes_and_failures():
    ok = run(sys.executable, "-c", "pass")
    assert ok.returncode == 0 and ok.stdout.splitlines()[-1] == "2 passed, 0 failed"
    bad = run(sys.executable, "-c", "raise SystemExit(3)", repeat=1)
    assert bad.returncode == 1 and bad.stdout.splitlines()[-1] == "0 passed, 1 failed"
    assert not any(alive(p) for p in hog_pids(ok.stdout) + hog_pids(bad.stdout))


def test_terminated_leaves_no_busy_process(tmp_path):
    log = open(tmp_path / "log", "w")
    wrapper = subprocess.Popen([sys.executable, str(SCRIPT), "--repeat", "1", "--hogs", "1",
                                "--", sys.executable, "-c", "import time; time.sleep(60)"],
                               stdout=log, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + 60
    while "busy processes" not in (tmp_path / "log").read_text():     # the hog has started
        assert time.monotonic() < deadline and wrapper.poll() is None
        time.sleep(0.05)
    pids = hog_pids((tmp_path / "log").read_text())
    wrapper.send_signal(signal.SIGTERM)
    assert wrapper.wait(timeout=60) == 128 + signal.SIGTERM
    log.close()
    assert not any(alive(p) for p in pids)
