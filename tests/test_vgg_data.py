"""The VGG data's manifest and fetch: the reader names a missing, truncated or edited file, and
the fetch command downloads the public archives' layout (served here by a local HTTP server from
a copy of the shared files) into the reader's layout and checks it."""

import contextlib
import functools
import http.server
import os
import pathlib
import shutil
import tarfile
import threading

import pytest

from sixpoint import vgg
from sixpoint.study.real import vgg_data

SHARED = os.environ.get(vgg.ENVIRONMENT_VARIABLE, "")
needs_data = pytest.mark.skipif(
    not (SHARED and os.path.isdir(SHARED)),
    reason=f"real data absent: set {vgg.ENVIRONMENT_VARIABLE} (see data/README.md)")


@pytest.fixture
def copy(tmp_path):
    """A writable copy of the files the reader reads."""
    folder = tmp_path / "vgg"
    for path in vgg.manifest():
        (folder / path).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(pathlib.Path(SHARED) / path, folder / path)
    return folder


def test_manifest_lists_every_file_the_reader_reads():
    paths = set(vgg.manifest())
    assert len(paths) == 30
    assert {"model_house/house.nview-corners", "model_house/house.p3d", "merton_college_I/003.P",
            "model_house/house.009.corners"} <= paths
    for path, (size, sha) in vgg.manifest().items():
        assert size > 0 and len(sha) == 64 and int(sha, 16) >= 0, path


@needs_data
def test_manifest_is_fresh(tmp_path):
    """The committed manifest is what its generator writes from the shared copy."""
    text = vgg_data.write_manifest(SHARED, tmp_path / "manifest.csv")
    assert text == (pathlib.Path(vgg.__file__).with_name("vgg_manifest.csv")).read_text()


@needs_data
class TestCorruptCopies:
    def test_intact_copy_loads(self, copy):
        assert vgg.load_sequence("merton_college_I", copy).cameras.shape == (3, 3, 4)

    def test_missing_file(self, copy):
        (copy / "model_house" / "house.p3d").unlink()
        with pytest.raises(vgg.VGGDataCorrupt, match="model_house/house.p3d is missing"):
            vgg.load_sequence("model_house", copy)

    def test_truncated_file(self, copy):
        path = copy / "merton_college_I" / "002.corners"
        data = path.read_bytes()
        path.write_bytes(data[:-10])
        with pytest.raises(vgg.VGGDataCorrupt, match=f"merton_college_I/002.corners has "
                           f"{len(data) - 10} bytes, the manifest {len(data)}"):
            vgg.load_sequence("merton_college_I", copy)

    def test_edited_file_same_size(self, copy):
        """One digit changed: same size, the hash names it; after loading once, the edit is
        still caught (the verified folder is re-hashed when a file changes)."""
        vgg.load_sequence("merton_college_I", copy)
        path = copy / "merton_college_I" / "p3d"
        data = bytearray(path.read_bytes())
        k = next(i for i, c in enumerate(data) if chr(c).isdigit() and chr(c) != "7")
        data[k] = ord("7")
        path.write_bytes(bytes(data))
        os.utime(path, ns=(path.stat().st_atime_ns, path.stat().st_mtime_ns + 10**9))
        with pytest.raises(vgg.VGGDataCorrupt, match="merton_college_I/p3d has the wrong SHA-256"):
            vgg.load_sequence("merton_college_I", copy)

    def test_verify_false_reads_anyway(self, copy):
        (copy / "merton_college_I" / "001.lines").write_text("not read")
        path = copy / "merton_college_I" / "p3d"
        path.write_text(path.read_text() + "0 0 0\n")
        with pytest.raises(vgg.VGGDataCorrupt):
            vgg.load_sequence("merton_college_I", copy)
        with pytest.raises(ValueError, match="nview-corners and p3d disagree"):
            vgg.load_sequence("merton_college_I", copy, verify=False)


def _archives(source, out, edit=None):
    """The public archives' layout (2D/, 3D/ inside, one of them under a top folder) built from
    ``source``; ``edit`` names a file to corrupt."""
    out.mkdir()
    for name, archive in vgg_data.ARCHIVES.items():
        with tarfile.open(out / archive, "w:gz") as tar:
            for target, member in vgg_data.archive_members(name).items():
                path = source / target
                if edit == target:
                    path = out / "edited"
                    path.write_bytes((source / target).read_bytes() + b"\n")
                top = "house/" if name == "model_house" else ""
                tar.add(path, arcname=top + member)
            readme = out / "README"
            readme.write_text("a file the reader does not need\n")
            tar.add(readme, arcname="2D/README-2D")
    return out


@contextlib.contextmanager
def serving(folder):
    handler = functools.partial(_QuietHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()
        thread.join()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@needs_data
def test_fetch_from_a_local_server(tmp_path):
    pytest.importorskip("pooch")
    archives = _archives(pathlib.Path(SHARED), tmp_path / "served")
    with serving(archives) as url:
        folder = vgg_data.fetch(tmp_path / "fetched", base_url=url)
    assert sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()) \
        == sorted(vgg.manifest())
    house = vgg.load_sequence("model_house", folder)
    assert house.cameras.shape == (10, 3, 4)


@needs_data
def test_fetch_names_a_corrupt_archive(tmp_path):
    pytest.importorskip("pooch")
    archives = _archives(pathlib.Path(SHARED), tmp_path / "served", edit="merton_college_I/p3d")
    with serving(archives) as url:
        with pytest.raises(vgg.VGGDataCorrupt, match="merton_college_I/p3d has"):
            vgg_data.fetch(tmp_path / "fetched", base_url=url, names=["merton_college_I"])


@needs_data
def test_fetch_command(tmp_path, capsys):
    pytest.importorskip("pooch")
    archives = _archives(pathlib.Path(SHARED), tmp_path / "served")
    with serving(archives) as url:
        assert vgg_data.main(["fetch", "--to", str(tmp_path / "f"), "--url", url]) == 0
    assert f"export SIXPOINT_VGG_DATA={tmp_path / 'f'}" in capsys.readouterr().out
    assert vgg_data.main(["verify", str(tmp_path / "f")]) == 0
    (tmp_path / "f" / "model_house" / "house.000.P").write_text("1")
    assert vgg_data.main(["verify", str(tmp_path / "f")]) == 2
    assert "house.000.P has 1 bytes" in capsys.readouterr().err


def test_fetch_refuses_an_unknown_sequence(tmp_path):
    pytest.importorskip("pooch")
    with pytest.raises(ValueError, match="`names` must be among"):
        vgg_data.fetch(tmp_path, base_url="http://127.0.0.1:9/", names=["wooden_house"])
