"""The command line's promise: every bad file gives one line naming it, exit code 2, and never a
traceback; good files from spreadsheets and standard input are read."""

import concurrent.futures
import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sixpoint import cli
from sixpoint.cli import MAX_INPUT_BYTES, InputError, read_views

EXAMPLES = pathlib.Path(__file__).parents[1] / "data" / "examples"
GOOD_JSON = (EXAMPLES / "paper_points_views123.json").read_text()
GOOD_CSV = (EXAMPLES / "paper_points_views123.csv").read_text()
GOOD = json.loads(GOOD_JSON)["views"]


def with_first(value: str) -> str:
    """The good JSON with its first coordinate replaced by ``value`` (raw JSON text)."""
    return GOOD_JSON.replace(json.dumps(GOOD[0][0][0]), value, 1)


def csv_with(row: str) -> str:
    """The good CSV with its first data row replaced by ``row``."""
    lines = GOOD_CSV.splitlines()
    return "\n".join([lines[0], row] + lines[2:]) + "\n"


FIRST_ROW = GOOD_CSV.splitlines()[1]
VIEW, POINT, X, Y = FIRST_ROW.split(",")

# name, content (str, bytes, or a callable making the path), words the message must contain
CATALOGUE = [
    ("nan.json", with_first("NaN"), "NaN is not a finite number"),
    ("infinity.json", with_first("Infinity"), "Infinity is not a finite number"),
    ("minus_infinity.json", with_first("-Infinity"), "-Infinity is not a finite number"),
    ("overflow.json", with_first("1e400"), "'1e400' is not a finite number"),
    ("digits400.json", with_first("9" * 400), "is not a finite number"),
    ("digits5000.json", with_first("9" * 5000), "(5000 characters)"),
    ("string_number.json", with_first('"12"'), "expected [x, y] or [x, y, w] numbers"),
    ("boolean.json", with_first("true"), "expected [x, y] or [x, y, w] numbers"),
    ("duplicate_key.json", '{"views": [], "views": ' + json.dumps(GOOD) + "}", "'views': given twice"),
    ("deep.json", "[" * 100_000 + "]" * 100_000, "nested too deeply"),
    ("deep_object.json", '{"views": ' + "[" * 100_000 + "]" * 100_000 + "}", "nested too deeply"),
    ("zero_point.json", json.dumps({"views": [[p + [1.0] for p in v] for v in GOOD]}).replace(
        "[" + ", ".join(map(str, GOOD[0][0] + [1.0])) + "]", "[0, 0, 0]", 1),
     "all-zero homogeneous point"),
    ("huge_pixels.json", json.dumps({"views": (np.array(GOOD) * 1e300).tolist()}),
     "beyond the supported"),
    ("top_level_list.json", json.dumps(GOOD), "key 'views': missing"),
    ("empty.json", "", "invalid JSON"),
    ("mixed_widths.json", json.dumps({"views": [[p + [1.0] for p in GOOD[0]]] + GOOD[1:]}),
     "mixes [x, y] and [x, y, w]"),
    ("binary.json", bytes(range(256)) * 4, "binary file"),
    ("utf16.csv", GOOD_CSV.encode("utf-16"), "UTF-16"),
    ("latin1.csv", ("# vue prise à l'été\n" + GOOD_CSV).encode("latin-1"), "not UTF-8 text"),
    ("bad_utf8.json", b'{"views": "\xed\xa0\x80"}', "not UTF-8 text"),
    ("csv_nan_x.csv", csv_with(f"{VIEW},{POINT},nan,{Y}"), "x: 'nan' is not a finite number"),
    ("csv_nan_y.csv", csv_with(f"{VIEW},{POINT},{X},nan"), "y: 'nan' is not a finite number"),
    ("csv_inf_y.csv", csv_with(f"{VIEW},{POINT},{X},inf"), "y: 'inf' is not a finite number"),
    ("csv_overflow_y.csv", csv_with(f"{VIEW},{POINT},{X},1e400"), "is not a finite number"),
    ("csv_digits5000.csv", csv_with(f"{VIEW},{POINT},{'9' * 5000},{Y}"), "(5000 characters)"),
    ("csv_digits5000_view.csv", csv_with(f"{'1' * 5000},{POINT},{X},{Y}"), "must be integers"),
    ("csv_word.csv", csv_with(f"{VIEW},{POINT},{X},north"), "'north' is not a number"),
    ("csv_header.csv", "v,p,x,y\n", "expected the header"),
    ("csv_fields.csv", csv_with(f"{VIEW},{POINT},{X}"), "expected 4 fields"),
    ("csv_range.csv", csv_with(f"4,{POINT},{X},{Y}"), "view must be 1-3"),
    ("csv_twice.csv", GOOD_CSV + FIRST_ROW + "\n", "given twice"),
    ("csv_missing.csv", "\n".join(GOOD_CSV.splitlines()[:-1]) + "\n", "is missing"),
    ("empty.csv", "", "expected the header"),
    ("large.json", " " * (MAX_INPUT_BYTES + 1) + GOOD_JSON, f"limit of {MAX_INPUT_BYTES} bytes"),
    ("notes.txt", GOOD_JSON, "unknown format '.txt'"),
    ("absent.json", None, "no such file"),
    ("a_directory.json", lambda path: path.mkdir(), "is a directory"),
    ("a_fifo.csv", lambda path: os.mkfifo(path), "not a regular file"),
    ("collinear.json", json.dumps({"views": [[[0, 0], [1, 1], [2, 2], [0, 1], [3, 1], [1, 4]]] * 3}),
     "degenerate configuration"),
]


def make(tmp_path, name, content):
    path = tmp_path / name
    if callable(content):
        content(path)
    elif isinstance(content, bytes):
        path.write_bytes(content)
    elif content is not None:
        path.write_text(content)
    return path


def run_command(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "sixpoint", *map(str, args)], input=stdin,
                          capture_output=True, timeout=120)


def test_catalogue_is_large():
    assert len(CATALOGUE) >= 30 and len({name for name, _, _ in CATALOGUE}) == len(CATALOGUE)


def test_every_bad_file_through_the_real_command(tmp_path):
    """The real command on each bad file: exit code 2, one line on stderr naming the file and
    the problem, no traceback, nothing on stdout."""
    paths = [make(tmp_path, name, content) for name, content, _ in CATALOGUE]
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda path: run_command("solve", path), paths))
    failures = []
    for (name, _, words), path, result in zip(CATALOGUE, paths, results):
        err = result.stderr.decode("utf-8", "replace")
        ok = (result.returncode == 2 and not result.stdout and "Traceback" not in err
              and err.count("\n") == 1 and err.startswith(f"error: {path}:") and words in err)
        if not ok:
            failures.append(f"{name}: exit {result.returncode}: {err[:300]!r}")
    assert not failures, "\n".join(failures)


def test_standard_input(tmp_path):
    ok = run_command("solve", "-", stdin=GOOD_CSV.encode())
    assert ok.returncode == 0 and b"3 real solutions" in ok.stdout
    ok = run_command("solve", "-", "--json", stdin=GOOD_JSON.encode())
    assert ok.returncode == 0 and json.loads(ok.stdout)["count"] == 3
    bad = run_command("solve", "-", stdin=b"[" * 100_000)
    assert bad.returncode == 2 and bad.stderr.startswith(b"error: -: ") and b"Traceback" not in bad.stderr


def test_unreadable_file_is_an_input_error(tmp_path, monkeypatch):
    """(Run in process: CI runs as root, which reads a file without read permission.)"""
    path = make(tmp_path, "locked.json", GOOD_JSON)

    def refuse(*args, **kwargs):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr("builtins.open", refuse)
    with pytest.raises(InputError, match="locked.json: cannot be read \\(permission denied\\)"):
        read_views(path)


@pytest.mark.parametrize("name, content", [
    ("bom.csv", "\ufeff" + GOOD_CSV),
    ("bom.json", "\ufeff" + GOOD_JSON),
    ("padded.csv", "".join(line + ",,\n" for line in GOOD_CSV.splitlines())),
    ("commented.csv", "# exported from a spreadsheet\n" + GOOD_CSV.replace("\n", "\n# a note\n", 3)),
    ("crlf.csv", GOOD_CSV.replace("\n", "\r\n")),
])
def test_spreadsheet_exports_are_read(tmp_path, name, content):
    views = read_views(make(tmp_path, name, content))
    np.testing.assert_array_equal(views, read_views(EXAMPLES / "paper_points_views123.csv"))


def check_reader(tmp_path, name, data: bytes):
    path = tmp_path / name
    path.write_bytes(data)
    try:
        views = read_views(path)
    except InputError as exc:
        assert str(exc).startswith(f"{path}: ") and "\n" not in str(exc)
        return
    assert views.shape in ((3, 6, 2), (3, 6, 3)) and np.all(np.isfinite(views))


FUZZ = settings(max_examples=150, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture])


@FUZZ
@given(data=st.binary(max_size=2000), suffix=st.sampled_from([".json", ".csv"]))
def test_fuzz_random_bytes(tmp_path, data, suffix):
    check_reader(tmp_path, "fuzz" + suffix, data)


def mutate(text: str, edits) -> bytes:
    data = bytearray(text.encode())
    for position, kind, value in edits:
        position %= len(data) + 1
        if kind == 0:
            data[position:position + 1] = bytes([value])
        elif kind == 1:
            data[position:position] = bytes([value])
        else:
            del data[position:position + 1]
    return bytes(data)


EDITS = st.lists(st.tuples(st.integers(0, 10_000), st.integers(0, 2), st.integers(0, 255)),
                 min_size=1, max_size=8)
SPECIAL = st.sampled_from(["NaN", "Infinity", "-Infinity", "nan", "inf", "1e400", "-1e400",
                           "9" * 400, "1e-400", "0", "-0", "1e300", "true", "null", '"1"', "[]"])


@FUZZ
@given(edits=EDITS, suffix=st.sampled_from([".json", ".csv"]))
def test_fuzz_mutated_valid_files(tmp_path, edits, suffix):
    check_reader(tmp_path, "mutated" + suffix,
                 mutate(GOOD_JSON if suffix == ".json" else GOOD_CSV, edits))


@FUZZ
@given(special=SPECIAL, index=st.integers(0, 35), depth=st.integers(0, 3000))
def test_fuzz_special_numbers_and_nesting(tmp_path, special, index, depth):
    numbers = [json.dumps(c) for view in GOOD for point in view for c in point]
    numbers[index] = special
    flat = iter(numbers)
    text = json.dumps(GOOD)
    for c in [json.dumps(c) for view in GOOD for point in view for c in point]:
        text = text.replace(c, "\x00", 1)
    text = "".join(next(flat) if ch == "\x00" else ch for ch in text)
    check_reader(tmp_path, "special.json", ('{"views": ' + "[" * depth + text + "]" * depth
                                            + "}").encode())
    v, rest = divmod(index, 12)
    p, c = divmod(rest, 2)
    row = ",".join([str(v + 1), str(p + 1)] + [special if k == c else repr(GOOD[v][p][k])
                                                for k in range(2)])
    lines = [line for line in GOOD_CSV.splitlines()
             if not line.startswith(f"{v + 1},{p + 1},")]
    check_reader(tmp_path, "special.csv", ("\n".join(lines + [row]) + "\n").encode())


def test_main_reports_input_errors_on_one_line(capsys, tmp_path):
    path = make(tmp_path, "nan.json", with_first("NaN"))
    assert cli.main(["solve", str(path)]) == 2
    out, err = capsys.readouterr()
    assert not out and err.count("\n") == 1 and str(path) in err
