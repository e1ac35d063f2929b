"""Loader for the Oxford VGG multi-view sequences (Model House, Merton College I).

The data are not in this repository: they are read from the folder named by the environment
variable ``SIXPOINT_VGG_DATA`` (see ``data/README.md``), laid out as

    $SIXPOINT_VGG_DATA/model_house/house.00N.P, house.00N.corners, house.nview-corners, house.p3d
    $SIXPOINT_VGG_DATA/merton_college_I/00N.P, 00N.corners, nview-corners, p3d

Formats (the VGG README files): ``*.P`` a 3x4 camera matrix; ``*.corners`` one ``x y`` corner
per line; ``nview-corners`` one row per 3-D point with, per view, the index of its corner in
that view's file or ``*`` when not seen; ``p3d`` one ``x y z`` point per line, in the row order
of ``nview-corners``.
"""

from __future__ import annotations

import os
import pathlib
from dataclasses import dataclass

import numpy as np

__all__ = ["ENVIRONMENT_VARIABLE", "SEQUENCES", "VGGDataMissing", "data_directory",
           "Sequence", "load_sequence", "read_matches"]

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


def load_sequence(name: str, directory=None) -> Sequence:
    """Load ``"model_house"`` or ``"merton_college_I"`` from the VGG data folder.

    Parameters
    ----------
    name : str
        A key of :data:`SEQUENCES`.
    directory : path, optional
        The data folder; default :func:`data_directory` (``$SIXPOINT_VGG_DATA``).

    Raises
    ------
    VGGDataMissing
        The folder is not configured, or lacks the sequence.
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
