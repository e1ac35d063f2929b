import json
import pathlib

import pytest

from sixpoint import cli

EXAMPLES = pathlib.Path(__file__).parents[1] / "data" / "examples"


def run(capsys, *argv):
    code = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


class TestSolve:
    @pytest.mark.parametrize("name", ["paper_points_views123.json", "paper_points_views123.csv"])
    def test_examples(self, capsys, name):
        code, out, err = run(capsys, "solve", EXAMPLES / name)
        assert code == 0 and not err
        assert "3 real solutions" in out
        import re
        values = [tuple(map(float, m)) for m in re.findall(
            r"alpha = (\S+)  beta = (\S+)  gamma = (\S+)", out)]
        assert any(abs(a - 0.526421) < 1e-5 and abs(b - 1.880619) < 1e-5
                   and abs(g - 0.745763) < 1e-5 for a, b, g in values)

    def test_json_output_and_cameras(self, capsys):
        code, out, _ = run(capsys, "solve", EXAMPLES / "paper_points_views123.json", "--json",
                           "--cameras")
        document = json.loads(out)
        assert code == 0 and document["count"] == 3 and document["unique"] is False
        assert len(document["solutions"][0]["cameras"]) == 3

    def test_cameras_text(self, capsys):
        code, out, _ = run(capsys, "solve", EXAMPLES / "paper_points_views123.csv", "--cameras",
                           "--method", "cubic")
        assert code == 0 and out.count("camera 3:") == 3

    def test_unique_flag(self, capsys, tmp_path):
        from sixpoint.simulation import random_problem
        views = random_problem(rng=8).views  # seed 8 has a unique real solution
        path = tmp_path / "one.json"
        path.write_text(json.dumps({"views": views.tolist()}))
        code, out, _ = run(capsys, "solve", path)
        assert code == 0 and "(unique)" in out


@pytest.mark.parametrize("name, content, message", [
    ("missing.json", None, "no such file"),
    ("a.txt", "x", "unknown format '.txt'"),
    ("a.json", "{\n  \"views\": [1, 2,\n", "line 3: invalid JSON"),
    ("a.json", '{"points": []}', "key 'views': missing"),
    ("a.json", '{"views": [[], [], []]}', "key 'views[0]': expected a list of 6 points"),
    ("a.json", '{"views": [[[1, 2], [1, 2], [1, 2], [1, 2], [1, 2], [1, "a"]], [], []]}',
     "key 'views[0][5]'"),
    ("a.csv", "v,p,x,y\n", "line 1: expected the header"),
    ("a.csv", "view,point,x,y\n1,1,2\n", "line 2: expected 4 fields"),
    ("a.csv", "view,point,x,y\n1,one,2,3\n", "line 2: view and point must be integers"),
    ("a.csv", "view,point,x,y\n4,1,2,3\n", "line 2: view must be 1-3"),
    ("a.csv", "view,point,x,y\n1,1,2,3\n1,1,2,3\n", "line 3: view 1 point 1 given twice"),
    ("a.csv", "view,point,x,y\n1,1,2,3\n", "view 1 point 2 is missing"),
])
def test_bad_files(capsys, tmp_path, name, content, message):
    path = tmp_path / name
    if content is not None:
        path.write_text(content)
    code, out, err = run(capsys, "solve", path)
    assert code == 2 and not out
    assert err.count("\n") == 1 and message in err and str(path) in err
    assert "Traceback" not in err


def test_degenerate_file(capsys, tmp_path):
    views = [[[0, 0], [1, 1], [2, 2], [0, 1], [3, 1], [1, 4]]] * 3
    path = tmp_path / "collinear.json"
    path.write_text(json.dumps({"views": views}))
    code, _, err = run(capsys, "solve", path)
    assert code == 2 and "degenerate configuration" in err and "collinear" in err


def test_reproduce_one_table(capsys, tmp_path):
    """``--table III`` prints the table's tests and its layout, writes what it printed and the
    plain reading's regenerated table, and says where each file went."""
    import pandas as pd
    from sixpoint.study.commands import add_reproduce
    code = cli.main(["reproduce", "--table", "III", "--out", str(tmp_path), "--quiet"],
                    extensions=[add_reproduce])
    out, _ = capsys.readouterr()
    lines = out.splitlines()
    assert code == 0 and lines[0].startswith("Table III: simulated views 1, 2, 3")
    assert f"Files written to {tmp_path}:" in lines
    for name in ("table3.md", "table3.csv", "table3_tests.csv", "table3_ours.csv"):
        assert any(line.startswith(f"  {tmp_path / name}  (") for line in lines), name
    assert any(line.startswith("The regenerated Tables I-V are under reading plain: the text's "
                               "plain reading") for line in lines)
    assert "the study's answer" not in out
    printed = out[:out.index("Files written to")].rstrip("\n")
    written = (tmp_path / "table3.md").read_text()
    assert printed in written                                 # it writes what it prints
    table = pd.read_csv(tmp_path / "table3.csv")
    assert len(table) == 36 and {"printed", "plain_low", "plain_high", "reads"} <= set(table)
    from sixpoint.study.summary import summary_table
    verdict = summary_table().set_index("the paper").loc["Table III", "verdict"]
    assert set(table["table_verdict"]) == {verdict}
    tests = pd.read_csv(tmp_path / "table3_tests.csv")
    assert tests["test"].tolist() == ["p_linearity_III_IV", "p_magnitude_III_V"]


def test_reproduce_a_table_under_the_fit(capsys, tmp_path):
    """The fit's table (notebook 11's appendix) sets each printed entry beside the fitted value;
    it is written only when asked for, and says what it is."""
    import pandas as pd
    from sixpoint.study.commands import add_reproduce
    code = cli.main(["reproduce", "--table", "III", "--reading", "fit", "--out", str(tmp_path),
                     "--quiet"], extensions=[add_reproduce])
    out, _ = capsys.readouterr()
    assert code == 0 and "under reading fit: notebook 11's appendix" in out
    assert (tmp_path / "table3_fit.csv").is_file() and not (tmp_path / "table3_ours.csv").exists()
    fit = pd.read_csv(tmp_path / "table3_fit.csv")
    assert len(fit) == 18 and {"printed", "predicted", "difference"} <= set(fit.columns)
    assert fit.loc[0, "printed"] == 0.527054


def test_reproduce_help_lists_tables(capsys):
    from sixpoint.study.commands import add_reproduce
    with pytest.raises(SystemExit):
        cli.main(["reproduce", "--help"], extensions=[add_reproduce])
    out = capsys.readouterr().out
    assert "monte-carlo" in out
    for name in ("I", "II", "III", "IV", "V", "VI", "VII"):
        assert f"Table {name}: " in out, name


def test_solve_help_states_both_formats(capsys):
    with pytest.raises(SystemExit):
        cli.main(["solve", "--help"])
    out = capsys.readouterr().out
    assert "JSON  {\"views\"" in out and "CSV   header view,point,x,y" in out


def test_the_program_has_both_layers_commands():
    import subprocess
    import sys
    out = subprocess.run([sys.executable, "-m", "sixpoint", "--help"], capture_output=True,
                         text=True, check=True).stdout
    assert "solve" in out and "reproduce" in out


def test_points_and_residuals(capsys):
    code, out, _ = run(capsys, "solve", EXAMPLES / "paper_points_views123.json", "--points")
    assert code == 0 and out.count("point (X, Y, Z, T) = (") == 3
    residuals = [float(line.split("residual ")[1].split()[0]) for line in out.splitlines()
                 if "residual" in line]
    assert len(residuals) == 3 and max(residuals) < 1e-8


def test_json_of_a_point_at_infinity_is_valid_json(capsys, tmp_path):
    from sixpoint.simulation import degenerate_problem
    views = degenerate_problem("on_plane", (1, 2, 3), rng=0).views
    path = tmp_path / "infinite.json"
    path.write_text(json.dumps({"views": views.tolist()}))
    code, out, _ = run(capsys, "solve", path, "--json")
    document = json.loads(out)                  # strict JSON: no Infinity
    assert code == 0 and any(s["alpha"] is None and s["point"][3] == 0
                             for s in document["solutions"])


def test_reproduce_shows_the_table(capsys, tmp_path):
    """The default is the paper's layout; ``--long`` is the listing, one line per entry."""
    from sixpoint.study.commands import add_reproduce
    code = cli.main(["reproduce", "--table", "III", "--out", str(tmp_path)],
                    extensions=[add_reproduce])
    lines = capsys.readouterr().out.splitlines()
    header = next(line for line in lines if line.startswith("noise "))
    assert code == 0 and header.split() == ["noise", "alpha", "d1", "beta", "d2", "gamma", "d3"]
    assert not any(line.startswith("row ") for line in lines)
    cli.main(["reproduce", "--table", "III", "--long", "--out", str(tmp_path), "--quiet"],
             extensions=[add_reproduce])
    lines = capsys.readouterr().out.splitlines()
    header = next(line for line in lines if line.startswith("row "))
    assert "printed" in header and "verdict" in header
