"""The Python the README promises: pyproject's requires-python, the Makefile's floor and the lock
in environment.txt agree, and the Makefile refuses an older interpreter in one line."""

import importlib.metadata
import os
import pathlib
import re
import shutil
import subprocess
import tomllib

import pytest
from packaging.specifiers import SpecifierSet

ROOT = pathlib.Path(__file__).resolve().parents[1]


def floor():
    return re.search(r"^PYTHON_FLOOR := (\S+)$", (ROOT / "Makefile").read_text(), re.M).group(1)


def test_floor_is_the_declared_one():
    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"]
    assert declared == f">={floor()}"
    assert f"`python3` ({floor()} or newer)" in (ROOT / "README.md").read_text()


def test_every_locked_package_installs_on_the_floor():
    """Each pinned distribution's own Requires-Python admits the floor (numpy 2.4 and pandas 3
    need 3.11, soupsieve 4.1 needs 3.11.5: an older floor fails here)."""
    pins = [line.split("==")[0] for line in (ROOT / "environment.txt").read_text().splitlines()
            if "==" in line and not line.startswith("#")]
    oldest = floor()
    refused = []
    for name in pins:
        requires = importlib.metadata.metadata(name).get("Requires-Python")
        if requires and oldest not in SpecifierSet(requires):
            refused.append(f"{name} (Requires-Python {requires})")
    assert not refused, refused


def _outside_make():
    """The environment without what a calling make passes down (``make stress`` runs ``make
    test`` inside make, whose flags would turn on "Entering directory" lines)."""
    return {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}


@pytest.mark.skipif(shutil.which("make") is None, reason="needs make")
@pytest.mark.parametrize("version", ["3.10.14", "3.11.4", "2.7.18"])
def test_makefile_refuses_an_older_python(tmp_path, version):
    fake = tmp_path / "python3"
    fake.write_text(f"#!/bin/sh\necho {version}\n")
    fake.chmod(0o755)
    venv = tmp_path / "venv"
    run = subprocess.run(["make", "-s", "--no-print-directory", "-C", str(ROOT), "setup",
                          f"PYTHON={fake}", f"VENV={venv}"], capture_output=True, text=True,
                         env=_outside_make())
    assert run.returncode != 0
    assert run.stdout.startswith(f"sixpoint needs Python {floor()} or newer; {fake} is Python "
                                 f"{version} ")
    assert len(run.stdout.splitlines()) == 1
    assert not venv.exists()


@pytest.mark.skipif(shutil.which("make") is None, reason="needs make")
def test_makefile_accepts_the_floor(tmp_path):
    """The same check lets the floor itself through (it stops later, at the fake's venv)."""
    fake = tmp_path / "python3"
    fake.write_text(f"#!/bin/sh\necho {floor()}\n")
    fake.chmod(0o755)
    run = subprocess.run(["make", "-s", "-n", "-C", str(ROOT), "setup", f"PYTHON={fake}",
                          f"VENV={tmp_path / 'venv'}"], capture_output=True, text=True,
                         env=_outside_make())
    assert run.returncode == 0
    real = subprocess.run(["make", "-s", "-C", str(ROOT), "setup", f"PYTHON={fake}",
                           f"VENV={tmp_path / 'venv'}"], capture_output=True, text=True,
                          env=_outside_make())
    assert "needs Python" not in real.stdout
