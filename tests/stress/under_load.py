"""Run a command repeatedly while every core is kept busy by another process.

    python tests/stress/under_load.py --repeat 10 -- .venv/bin/python -m pytest tests/test_browser.py

One busy-looping Python process per core (``os.cpu_count()``, or ``--hogs``) is started before
the first run and killed by its own pid after the last, whatever happens (an exception, Ctrl-C,
SIGTERM or SIGHUP).  Prints one line per run
and ``N passed, N failed`` at the end; exits non-zero if any run failed.
"""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import time


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=10)
    parser.add_argument("--hogs", type=int, default=os.cpu_count() or 1,
                        help="busy processes (default: one per core)")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("give the command to run after --")
    # a SIGTERM (or SIGHUP) ends the runs through the ``finally`` below, so that no busy process
    # outlives this script
    for signum in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, lambda number, frame: sys.exit(128 + number))
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
            for _ in range(args.hogs)]
    passed = failed = 0
    try:
        print(f"{len(hogs)} busy processes (pids {[h.pid for h in hogs]}); running "
              f"{' '.join(command)!r} {args.repeat} times", flush=True)
        for run in range(1, args.repeat + 1):
            start = time.monotonic()
            code = subprocess.run(command).returncode
            passed, failed = passed + (code == 0), failed + (code != 0)
            print(f"run {run}: exit {code} in {time.monotonic() - start:.0f} s", flush=True)
    finally:
        for hog in hogs:
            hog.kill()
        for hog in hogs:
            hog.wait()
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
