"""The two layers: the solver library (``sixpoint`` outside ``sixpoint.study``) needs numpy and
scipy only and never imports the study; ``python -m sixpoint`` (``__main__``) joins them."""

import ast
import json
import pathlib
import subprocess
import sys

PACKAGE = pathlib.Path(__file__).resolve().parents[1] / "sixpoint"
#: Library modules with a tool of their own: the cubic's generator needs sympy (the ``derive``
#: extra), and runs only to regenerate ``cubic_coefficients.py``.
OWN_TOOLS = {"sixpoint.routes.derive_cubic_coefficients"}


def library_modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        relative = path.relative_to(PACKAGE.parent).with_suffix("")
        if relative.parts[1] == "study" or relative.name == "__main__":
            continue
        name = ".".join(relative.parts)
        yield path, name[:-len(".__init__")] if name.endswith(".__init__") else name


def imported_modules(path, name):
    """Absolute names of every module ``path`` (module ``name``) imports, at any depth."""
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            module = ".".join(base + ([node.module] if node.module else []))
            yield module
            yield from (f"{module}.{alias.name}" for alias in node.names)


def test_the_library_never_imports_the_study():
    offenders = [f"{name} imports {module}" for path, name in library_modules()
                 for module in imported_modules(path, name)
                 if module == "sixpoint.study" or module.startswith("sixpoint.study.")]
    assert not offenders, offenders


def test_the_direction_check_sees_relative_imports(tmp_path):
    """The check above would catch a library module importing the study (it can fail)."""
    path = tmp_path / "kernel.py"
    path.write_text("from ..study import experiments\nfrom ..study.plots import plot_rig\n")
    found = set(imported_modules(path, "sixpoint.robust.kernel"))
    assert "sixpoint.study.experiments" in found and "sixpoint.study.plots.plot_rig" in found


def test_the_library_needs_numpy_and_scipy_only():
    """Every library module imported in a fresh interpreter: neither pandas nor matplotlib (nor
    any other third-party package but numpy and scipy) is loaded."""
    names = [name for _, name in library_modules() if name not in OWN_TOOLS]
    code = ("import importlib, json, sys\n"
            f"for name in {names!r}: importlib.import_module(name)\n"
            "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))")
    loaded = set(json.loads(subprocess.run([sys.executable, "-c", code], capture_output=True,
                                           text=True, check=True).stdout))
    assert not loaded & {"pandas", "matplotlib", "ipywidgets", "tqdm", "cv2", "sympy"}
    third_party = {m for m in loaded if m not in sys.stdlib_module_names and not m.startswith("_")}
    assert third_party <= {"numpy", "scipy", "sixpoint"}, third_party - {"numpy", "scipy", "sixpoint"}


def test_the_wheel_ships_every_data_file():
    """``data/`` is the source of truth; the wheel carries it as ``sixpoint.study.data`` through
    the package-data globs of pyproject.toml, which must match every file the code may read."""
    import fnmatch
    import tomllib
    root = PACKAGE.parent
    config = tomllib.loads((root / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert config["package-dir"]["sixpoint.study.data"] == "data"
    globs = config["package-data"]["sixpoint.study.data"]
    files = [p.relative_to(root / "data").as_posix() for p in (root / "data").rglob("*")
             if p.is_file() and p.suffix != ".md" and p.name != "__init__.py"
             and "__pycache__" not in p.parts]
    assert files and all(any(fnmatch.fnmatch(f, g) and f.count("/") == g.count("/")
                             for g in globs) for f in files), files


def test_study_data_is_read_through_importlib_resources():
    from importlib.resources import files

    from sixpoint.study.simulated.rig import DATA_DIR
    assert DATA_DIR == files("sixpoint.study.data")
    assert (DATA_DIR / "six_points.csv").is_file()


def test_the_lock_pins_every_declared_dependency():
    """environment.txt (``make lock``) pins each direct dependency that pyproject.toml declares,
    at a version its declaration admits."""
    import re
    import tomllib
    from packaging.requirements import Requirement
    root = PACKAGE.parent
    project = tomllib.loads((root / "pyproject.toml").read_text())["project"]
    declared = [Requirement(r) for r in project["dependencies"]]
    declared += [Requirement(r) for extra in project["optional-dependencies"].values()
                 for r in extra if not r.startswith("sixpoint")]
    pins = {}
    for line in (root / "environment.txt").read_text().splitlines():
        if line and not line.startswith("#"):
            name, version = line.split("==")
            pins[re.sub(r"[-_.]+", "-", name).lower()] = version
    for requirement in declared:
        name = re.sub(r"[-_.]+", "-", requirement.name).lower()
        assert name in pins, f"{requirement.name} is declared but not pinned"
        assert requirement.specifier.contains(pins[name]), (requirement, pins[name])


#: The study's rooms, each allowed to import only the rooms listed for it: the paper's printed
#: facts and the notebooks' helpers at the ground, Sec. VI-A (simulated) and Sec. VI-B/VII
#: (real) on them side by side, what goes past the paper and the explorer above, and the
#: study's face (``reproduce``, the command) on top.
ROOMS = {
    "ground": set(),
    "simulated": {"ground"},
    "real": {"ground"},
    "beyond": {"ground", "simulated", "real"},
    "explorer": {"ground", "simulated"},
    "face": {"ground", "simulated", "real", "beyond", "explorer"},
}
GROUND = {"paper_tables", "report", "closest", "data"}


def room_of(name):
    parts = name.split(".")[2:]
    if not parts:
        return "face"
    if parts[0] in ROOMS:
        return parts[0]
    return "ground" if parts[0] in GROUND else "face"


def study_graph():
    """module -> the study's modules it imports (absolute names, at any depth)."""
    study = PACKAGE / "study"
    names = {}
    for path in sorted(study.rglob("*.py")):
        relative = path.relative_to(PACKAGE.parent).with_suffix("")
        name = ".".join(relative.parts)
        names[name[:-len(".__init__")] if name.endswith(".__init__") else name] = path
    graph = {}
    for name, path in names.items():
        found = set()
        for module in imported_modules(path, name):
            while module and module not in names:
                module = module.rpartition(".")[0]
            if module and module.startswith("sixpoint.study") and module != name:
                found.add(module)
        graph[name] = found
    return graph


def upward_imports(graph):
    return sorted(f"{a} ({room_of(a)}) imports {b} ({room_of(b)})" for a, targets in graph.items()
                  for b in targets if room_of(b) != room_of(a)
                  and room_of(b) not in ROOMS[room_of(a)])


def circles(graph):
    """Every module that lies on a cycle of imports (a package's face, an ``__init__`` that
    hands on its modules' names, counts as a module like any other)."""
    on_cycle = set()
    for start in graph:
        stack, seen = [start], set()
        while stack:
            node = stack.pop()
            for nxt in graph.get(node, ()):
                if nxt == start:
                    on_cycle.add(start)
                elif nxt not in seen and not (nxt.startswith(start + ".")
                                              or start.startswith(nxt + ".")):
                    seen.add(nxt)
                    stack.append(nxt)
    return sorted(on_cycle)


def test_the_study_rooms_import_only_the_rooms_below_them():
    assert not upward_imports(study_graph()), upward_imports(study_graph())


def test_no_circle_of_imports_in_the_study():
    assert not circles(study_graph()), circles(study_graph())


def test_the_room_checks_can_fail():
    """A ground module taking a room above it, and two modules importing each other, are found."""
    graph = {"sixpoint.study.paper_tables": {"sixpoint.study.real.real_data"},
             "sixpoint.study.real.real_data": {"sixpoint.study.paper_tables"},
             "sixpoint.study.simulated.rig": {"sixpoint.study.beyond.plots"}}
    assert len(upward_imports(graph)) == 2
    assert circles(graph) == ["sixpoint.study.paper_tables", "sixpoint.study.real.real_data"]


def test_the_study_top_level_stays_small():
    """At most eight modules at the study's top level; the rest live in the rooms."""
    top = [p.name for p in (PACKAGE / "study").glob("*.py")]
    assert len(top) <= 8, top


#: The fits of the rig and the noise (notebook 11's appendix); below them nothing reads them, so
#: the readers take only the committed rigs (``simulated.rig.load_rigs``).
FITS = "sixpoint.study.simulated.fit"
#: The study's face, which may quote the fits' committed results.
READS_THE_FITS = {"sixpoint.study.reproduce", "sixpoint.study.summary"}


def fit_readers(graph):
    return sorted(f"{a} imports {b}" for a, targets in graph.items() for b in targets
                  if (b == FITS or b.startswith(FITS + ".")) and a not in READS_THE_FITS
                  and not (a == FITS or a.startswith(FITS + ".")))


def test_only_the_fits_and_the_face_import_the_fits():
    assert not fit_readers(study_graph()), fit_readers(study_graph())


def test_the_fit_check_can_fail():
    graph = {"sixpoint.study.simulated.claims": {"sixpoint.study.simulated.fit.forensic"},
             "sixpoint.study.reproduce": {"sixpoint.study.simulated.fit.forensic"},
             "sixpoint.study.simulated.fit.variants": {"sixpoint.study.simulated.fit.grid"}}
    assert fit_readers(graph) == ["sixpoint.study.simulated.claims imports "
                                  "sixpoint.study.simulated.fit.forensic"]


def test_every_sub_package_is_in_the_wheel():
    """pyproject.toml lists its packages by name: a new sub-package left out of the list is
    missing from the wheel (``.ci/wheel-check`` would fail on its first import)."""
    import tomllib
    declared = set(tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text())
                   ["tool"]["setuptools"]["packages"])
    found = {".".join(p.parent.relative_to(PACKAGE.parent).parts)
             for p in PACKAGE.rglob("__init__.py")}
    assert found - declared == set(), found - declared
