"""The Oxford VGG sequences: fetch them into a data folder, check a folder, write the manifest.

    python -m sixpoint.study.real.vgg_data fetch [--to DIR] [--url BASE]   # download, unpack, check
    python -m sixpoint.study.real.vgg_data verify [DIR]                      # check against the manifest
    python -m sixpoint.study.real.vgg_data manifest DIR                      # regenerate the manifest

The public archives (:data:`ARCHIVES`, under :data:`BASE_URL`) lay their files out in ``2D/``
(corners, matches) and ``3D/`` (cameras, points) folders; :func:`fetch` downloads them with pooch,
unpacks them, copies the files :func:`sixpoint.vgg.load_sequence` reads into the layout it
expects (``DIR/model_house/...``, ``DIR/merton_college_I/...``) and checks every one against the
manifest (:func:`sixpoint.vgg.verify_sequence`).  The archives themselves carry no published
hash, so the manifest of the files inside them is what is checked.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import pathlib
import shutil
import sys
import tempfile

from ... import vgg

__all__ = ["BASE_URL", "ARCHIVES", "default_folder", "archive_members", "fetch",
           "write_manifest", "main"]

#: Where the archives are published (the VGG multi-view data page links them); ``--url`` or
#: ``SIXPOINT_VGG_URL`` names a mirror laid out the same way.
BASE_URL = "https://www.robots.ox.ac.uk/~vgg/data/mview/"

#: The archive of each sequence, relative to :data:`BASE_URL`.
ARCHIVES = {"model_house": "model_house.tar.gz", "merton_college_I": "merton_college_I.tar.gz"}


def default_folder() -> pathlib.Path:
    """``$SIXPOINT_VGG_DATA`` if set, else ``~/.cache/sixpoint/vgg`` (pooch's cache folder).

    Examples
    --------
    >>> import os
    >>> saved = os.environ.get("SIXPOINT_VGG_DATA")
    >>> os.environ["SIXPOINT_VGG_DATA"] = "/data/vgg"
    >>> default_folder().as_posix()
    '/data/vgg'
    >>> _ = os.environ.pop("SIXPOINT_VGG_DATA") if saved is None else os.environ.update(
    ...     SIXPOINT_VGG_DATA=saved)
    """
    value = os.environ.get(vgg.ENVIRONMENT_VARIABLE)
    if value:
        return pathlib.Path(value)
    import pooch
    return pathlib.Path(pooch.os_cache("sixpoint")) / "vgg"


def archive_members(name: str) -> dict:
    """The files of sequence ``name`` that the reader needs: its relative path in the reader's
    layout (``sequence/file``) -> its path inside the public archive (``2D/...`` or ``3D/...``).

    Examples
    --------
    >>> members = archive_members("merton_college_I")
    >>> members["merton_college_I/001.P"], members["merton_college_I/nview-corners"]
    ('3D/001.P', '2D/nview-corners')
    """
    members = {}
    for path in vgg.manifest():
        sequence, file = path.split("/")
        if sequence == name:
            three_d = file.endswith((".P", "p3d"))
            members[path] = f"{'3D' if three_d else '2D'}/{file}"
    return members


def _find(unpacked: list, member: str) -> pathlib.Path | None:
    """The unpacked file whose path ends with ``member`` (archives may add a top folder)."""
    for path in unpacked:
        if path.as_posix().endswith("/" + member) or path.as_posix() == member:
            return path
    return None


def fetch(folder=None, base_url=None, names=tuple(vgg.SEQUENCES), progress=False) -> pathlib.Path:
    """Download the sequences ``names`` into ``folder`` and check them against the manifest.

    Parameters
    ----------
    folder : path, optional
        The data folder (default :func:`default_folder`); point ``SIXPOINT_VGG_DATA`` at it.
    base_url : str, optional
        Where the archives are (default ``$SIXPOINT_VGG_URL`` or :data:`BASE_URL`).
    names : sequence of str
        Keys of :data:`sixpoint.vgg.SEQUENCES`.
    progress : bool
        Show pooch's download progress bar (needs tqdm).

    Returns
    -------
    pathlib.Path
        The data folder.

    Raises
    ------
    ValueError
        An unknown sequence, or an archive without one of the files the reader needs.
    sixpoint.vgg.VGGDataCorrupt
        A fetched file differs from the manifest.

    Examples
    --------
    >>> fetch("/tmp/vgg", names=["wooden_house"])
    Traceback (most recent call last):
    ...
    ValueError: `names` must be among ['merton_college_I', 'model_house'], got ['wooden_house']
    >>> folder = fetch("~/vgg")                    # doctest: +SKIP
    """
    import pooch

    unknown = [n for n in names if n not in ARCHIVES]
    if unknown:
        raise ValueError(f"`names` must be among {sorted(ARCHIVES)}, got {unknown}")
    folder = default_folder() if folder is None else pathlib.Path(folder)
    base_url = base_url or os.environ.get("SIXPOINT_VGG_URL") or BASE_URL
    folder.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=folder) as scratch:
        for name in names:
            url = base_url.rstrip("/") + "/" + ARCHIVES[name]
            unpacked = pooch.retrieve(url, known_hash=None, fname=ARCHIVES[name], path=scratch,
                                      processor=pooch.Untar(extract_dir=name),
                                      progressbar=progress)
            root = pathlib.Path(scratch) / name
            unpacked = [pathlib.Path(p).relative_to(root) for p in unpacked]
            for target, member in archive_members(name).items():
                source = _find(unpacked, member)
                if source is None:
                    raise ValueError(f"{url} holds no {member} (needed as {target})")
                (folder / target).parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(root / source, folder / target)
            vgg.verify_sequence(name, folder)
    return folder


def write_manifest(folder, out=None) -> str:
    """The manifest of the files :func:`sixpoint.vgg.load_sequence` reads from ``folder`` (a copy
    known to be good), written to ``out`` (default: the package's ``vgg_manifest.csv``).

    Examples
    --------
    >>> text = write_manifest("/data/vgg", "/tmp/manifest.csv")   # doctest: +SKIP
    >>> text.splitlines()[2]                                       # doctest: +SKIP
    'path,size,sha256'
    """
    folder = pathlib.Path(folder)
    lines = ["# The Oxford VGG files sixpoint reads (sixpoint.vgg.load_sequence checks each on "
             "first use).",
             "# Generated from a copy that is known good by: python -m sixpoint.study.real.vgg_data "
             "manifest DIR",
             "path,size,sha256"]
    for name, layout in vgg.SEQUENCES.items():
        files = ([f"{layout.prefix}{v}.P" for v in layout.views]
                 + [f"{layout.prefix}{v}.corners" for v in layout.views]
                 + [f"{layout.prefix}nview-corners", f"{layout.prefix}p3d"])
        for file in files:
            data = (folder / name / file).read_bytes()
            lines.append(f"{name}/{file},{len(data)},{hashlib.sha256(data).hexdigest()}")
    text = "\n".join(lines) + "\n"
    out = pathlib.Path(vgg.__file__).with_name("vgg_manifest.csv") if out is None else out
    pathlib.Path(out).write_text(text)
    return text


def main(argv=None) -> int:
    """The command line (see the module docstring); returns the exit code, 2 on an error,
    which it prints on one line to standard error.

    Examples
    --------
    >>> main(["verify", "/nonexistent"])
    2
    """
    parser = argparse.ArgumentParser(prog="python -m sixpoint.study.real.vgg_data",
                                     description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    get = commands.add_parser("fetch", help="download the sequences and check them")
    get.add_argument("--to", type=pathlib.Path, default=None,
                     help="data folder (default $SIXPOINT_VGG_DATA or ~/.cache/sixpoint/vgg)")
    get.add_argument("--url", default=None, help=f"where the archives are (default {BASE_URL})")
    check = commands.add_parser("verify", help="check a data folder against the manifest")
    check.add_argument("folder", type=pathlib.Path, nargs="?", default=None)
    write = commands.add_parser("manifest", help="regenerate the manifest from a good copy")
    write.add_argument("folder", type=pathlib.Path)
    args = parser.parse_args(argv)
    try:
        if args.command == "fetch":
            folder = fetch(args.to, args.url, progress=sys.stderr.isatty())
            print(f"fetched and checked: {folder}\nexport {vgg.ENVIRONMENT_VARIABLE}={folder}")
        elif args.command == "verify":
            folder = default_folder() if args.folder is None else args.folder
            for name in vgg.SEQUENCES:
                vgg.verify_sequence(name, folder)
            print(f"{folder}: every file matches the manifest")
        else:
            write_manifest(args.folder)
            print(f"manifest written from {args.folder}")
    except (OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
