"""Loader for the Oxford VGG multi-view sequences (Model House, Merton College I).

The data are not in this repository: they are read from the folder named by the environment
variable ``SIXPOINT_VGG_DATA`` (see ``data/README.md``), laid out as

    $SIXPOINT_VGG_DATA/model_house/house.00N.P, house.00N.corners, house.nview-corners, house.p3d
    $SIXPOINT_VGG_DATA/merton_college_I/00N.P, 00N.corners, nview-corners, p3d

Formats (the VGG README files): ``*.P`` a 3x4 camera matrix; ``*.corners`` one ``x y`` corner
per line; ``nview-corners`` one row per 3-D point with, per view, the index of its corner in
that view's file or ``*`` when not seen; ``p3d`` one ``x y z`` point per line, in the row order
of ``nview-corners``.

Every file read is listed with its size and SHA-256 in the manifest ``vgg_manifest.csv`` beside
this module; :func:`load_sequence` checks the files against it on first use
(:func:`verify_sequence`), so that a truncated or edited copy is named instead of read.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.resources
import os
import pathlib
from dataclasses import dataclass

import numpy as np

__all__ = ["ENVIRONMENT_VARIABLE", "SEQUENCES", "VGGDataMissing", "VGGDataCorrupt",
           "data_directory", "manifest", "verify_sequence", "Sequence", "load_sequence",
           "read_matches"]

ENVIRONMENT_VARIABLE = "SIXPOINT_VGG_DATA"


@dataclass(frozen=True)
class _Layout:
    folder: str
    prefix: str
    views: tuple[str, ...]


SEQUENCES = {
    "model_house": _Layout("model_house", "house.", tuple(f"{k:03d}" for k in range(10))),
    "merton_college_I": _Layout("merton_college_I", "", ("001", "002", "003")),
}


class VGGDataMissing(FileNotFoundError):
    """The VGG data folder is not configured or does not hold the requested sequence."""


class VGGDataCorrupt(ValueError):
    """A file of a VGG sequence is missing, or differs from the manifest in size or SHA-256."""


@functools.cache
def manifest() -> dict:
    """The manifest: relative path (``sequence/file``) -> ``(size, sha256)`` of every file read.

    Examples
    --------
    >>> entries = manifest()
    >>> len(entries), entries["merton_college_I/p3d"][0]
    (30, 35133)
    """
    text = importlib.resources.files("sixpoint").joinpath("vgg_manifest.csv").read_text()
    rows = [line.split(",") for line in text.splitlines()
            if line and not line.startswith("#")][1:]
    return {path: (int(size), sha256) for path, size, sha256 in rows}


def _sha256(path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as file:
        for block in iter(lambda: file.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


_VERIFIED: set = set()


def verify_sequence(name: str, directory=None, entries=None) -> None:
    """Check every file of sequence ``name`` under ``directory`` against the manifest.

    A folder already verified with the same file sizes and modification times is not hashed
    again.

    Parameters
    ----------
    name : str
        A key of :data:`SEQUENCES`.
    directory : path, optional
        The data folder; default :func:`data_directory`.
    entries : dict, optional
        The manifest to check against (default :func:`manifest`).

    Raises
    ------
    VGGDataCorrupt
        One or more files missing, of the wrong size or with the wrong SHA-256; the message names
        each one and what differs.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> (folder / "merton_college_I").mkdir()
    >>> _ = (folder / "merton_college_I" / "p3d").write_text("1 2 3" + chr(10))
    >>> verify_sequence("merton_college_I", folder, {"merton_college_I/p3d": (7, "0" * 64)})
    Traceback (most recent call last):
    ...
    sixpoint.vgg.VGGDataCorrupt: the merton_college_I sequence differs from the manifest (sixpoint/vgg_manifest.csv): merton_college_I/p3d has 6 bytes, the manifest 7; fetch a fresh copy (python -m sixpoint.study.real.vgg_data fetch)
    """
    root = data_directory() if directory is None else pathlib.Path(directory)
    entries = manifest() if entries is None else entries
    mine = sorted(path for path in entries if path.split("/")[0] == name)
    stats = []
    for path in mine:
        try:
            stat = (root / path).stat()
            stats.append((path, stat.st_size, stat.st_mtime_ns))
        except OSError:
            stats.append((path, None, None))
    key = (str(root.resolve()), name, tuple(stats), tuple((p, entries[p]) for p in mine))
    if key in _VERIFIED:
        return
    problems = []
    for path, size, _ in stats:
        want_size, want_sha = entries[path]
        if size is None:
            problems.append(f"{path} is missing")
        elif size != want_size:
            problems.append(f"{path} has {size} bytes, the manifest {want_size}")
        else:
            found = _sha256(root / path)
            if found != want_sha:
                problems.append(f"{path} has the wrong SHA-256 ({found}, the manifest "
                                f"{want_sha})")
    if problems:
        raise VGGDataCorrupt(f"the {name} sequence differs from the manifest "
                             f"(sixpoint/vgg_manifest.csv): {'; '.join(problems)}; fetch a "
                             "fresh copy (python -m sixpoint.study.real.vgg_data fetch)")
    _VERIFIED.add(key)


def data_directory() -> pathlib.Path:
    """The folder named by ``SIXPOINT_VGG_DATA``; :class:`VGGDataMissing` if unset or absent.

    Examples
    --------
    >>> import os
    >>> saved = os.environ.pop("SIXPOINT_VGG_DATA", None)
    >>> data_directory()
    Traceback (most recent call last):
    ...
    sixpoint.vgg.VGGDataMissing: SIXPOINT_VGG_DATA is not set: point it at a folder holding the Oxford VGG sequences model_house/ and merton_college_I/ (see data/README.md)
    >>> if saved is not None: os.environ["SIXPOINT_VGG_DATA"] = saved
    """
    value = os.environ.get(ENVIRONMENT_VARIABLE)
    if not value:
        raise VGGDataMissing(
            f"{ENVIRONMENT_VARIABLE} is not set: point it at a folder holding the Oxford VGG "
            "sequences model_house/ and merton_college_I/ (see data/README.md)")
    path = pathlib.Path(value)
    if not path.is_dir():
        raise VGGDataMissing(f"{ENVIRONMENT_VARIABLE}={value} is not a folder")
    return path


@dataclass(frozen=True)
class Sequence:
    """One VGG sequence.

    Attributes
    ----------
    name : str
    cameras : ndarray, shape (V, 3, 4)
        The given camera matrices.
    corners : list of ndarray, each (n_v, 2)
        The corners of each view, pixels (origin top-left, x right, y down).
    matches : ndarray of int, shape (M, V)
        Corner index of each 3-D point in each view, -1 where not seen.
    points : ndarray, shape (M, 3)
        The given 3-D points, in the row order of ``matches``.
    """

    name: str
    cameras: np.ndarray
    corners: list
    matches: np.ndarray
    points: np.ndarray

    def seen_in(self, views) -> np.ndarray:
        """Indices of the 3-D points seen in every one of ``views`` (indices from 0)."""
        return np.flatnonzero(np.all(self.matches[:, list(views)] >= 0, axis=1))

    def tracks(self, views, points=None) -> np.ndarray:
        """Pixels (len(views), n, 2) of ``points`` (default: all seen in every view)."""
        points = self.seen_in(views) if points is None else np.asarray(points)
        if np.any(self.matches[np.ix_(points, list(views))] < 0):
            raise ValueError("`points` holds a point not seen in every one of `views`")
        return np.stack([self.corners[v][self.matches[points, v]] for v in views])


def read_matches(path) -> np.ndarray:
    """An ``nview-corners`` file as an (M, V) int array, -1 for ``*``.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "nview-corners"
    >>> _ = path.write_text("3 * 5" + chr(10) + "* 1 2" + chr(10))
    >>> read_matches(path).tolist()
    [[3, -1, 5], [-1, 1, 2]]
    """
    rows = []
    for number, line in enumerate(pathlib.Path(path).read_text().splitlines(), start=1):
        fields = line.split()
        if not fields:
            continue
        try:
            rows.append([-1 if f == "*" else int(f) for f in fields])
        except ValueError:
            raise ValueError(f"{path}, line {number}: expected integers or '*'") from None
    if len({len(r) for r in rows}) > 1:
        raise ValueError(f"{path}: rows have different numbers of views")
    return np.array(rows, dtype=int)


def _read_matrix(path, columns: int) -> np.ndarray:
    try:
        array = np.loadtxt(path, ndmin=2)
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path}: {exc}") from None
    if array.shape[1] != columns:
        raise ValueError(f"{path}: expected {columns} numbers per line, got {array.shape[1]}")
    return array


def load_sequence(name: str, directory=None, verify=True) -> Sequence:
    """Load ``"model_house"`` or ``"merton_college_I"`` from the VGG data folder.

    Parameters
    ----------
    name : str
        A key of :data:`SEQUENCES`.
    directory : path, optional
        The data folder; default :func:`data_directory` (``$SIXPOINT_VGG_DATA``).
    verify : bool
        Check the files against the manifest first (:func:`verify_sequence`); False reads files
        of the same layout that are not the published ones (e.g. simulated).

    Raises
    ------
    VGGDataMissing
        The folder is not configured, or lacks the sequence.
    VGGDataCorrupt
        With ``verify``: a file is missing or differs from the manifest.
    ValueError
        Unknown ``name``, or a malformed file (the message names it and the line).

    Examples
    --------
    >>> load_sequence("wooden_house", directory=".")
    Traceback (most recent call last):
    ...
    ValueError: `name` must be one of ['merton_college_I', 'model_house'], got 'wooden_house'
    """
    if name not in SEQUENCES:
        raise ValueError(f"`name` must be one of {sorted(SEQUENCES)}, got {name!r}")
    layout = SEQUENCES[name]
    root = (data_directory() if directory is None else pathlib.Path(directory)) / layout.folder
    if not root.is_dir():
        raise VGGDataMissing(f"{root} does not exist: the {name} sequence is missing")
    if verify:
        verify_sequence(name, root.parent)
    stem = lambda suffix: root / f"{layout.prefix}{suffix}"
    cameras = np.stack([_read_matrix(stem(f"{v}.P"), 4) for v in layout.views])
    corners = [_read_matrix(stem(f"{v}.corners"), 2) for v in layout.views]
    matches = read_matches(stem("nview-corners"))
    points = _read_matrix(stem("p3d"), 3)
    if cameras.shape[1:] != (3, 4):
        raise ValueError(f"{root}: camera files must hold 3 x 4 matrices")
    if matches.shape[1] != len(layout.views) or len(points) != len(matches):
        raise ValueError(f"{root}: nview-corners and p3d disagree with {len(layout.views)} views")
    for v, view in enumerate(corners):
        if matches[:, v].max() >= len(view):
            raise ValueError(f"{root}: view {layout.views[v]} has a match beyond its corners")
    return Sequence(name, cameras, corners, matches, points)
