"""The VGG loader on small synthetic files, and the real-data studies when the data are there."""

import os

import numpy as np
import pytest

from sixpoint import vgg
from sixpoint.study.real import real_data
from sixpoint.simulation import project, random_problem

HAVE_DATA = bool(os.environ.get(vgg.ENVIRONMENT_VARIABLE)) and os.path.isdir(
    os.environ.get(vgg.ENVIRONMENT_VARIABLE, ""))
needs_data = pytest.mark.skipif(
    not HAVE_DATA, reason=f"real data absent: set {vgg.ENVIRONMENT_VARIABLE} to the folder of "
    "the Oxford VGG sequences (see data/README.md)")


def write_sequence(root, problem, seen):
    folder = root / "merton_college_I"
    folder.mkdir(parents=True)
    for v, name in enumerate(("001", "002", "003")):
        np.savetxt(folder / f"{name}.P", problem.cameras[v])
        np.savetxt(folder / f"{name}.corners", problem.views[v][::-1])   # reversed order
    n = len(problem.points)
    lines = []
    for p in range(n):
        lines.append(" ".join(str(n - 1 - p) if seen[p, v] else "*" for v in range(3)))
    (folder / "nview-corners").write_text("\n".join(lines) + "\n")
    np.savetxt(folder / "p3d", problem.points)


class TestLoader:
    def test_reads_synthetic_sequence(self, tmp_path):
        problem = random_problem(rng=0, n_points=12)
        seen = np.ones((12, 3), bool)
        seen[3, 1] = False
        write_sequence(tmp_path, problem, seen)
        sequence = vgg.load_sequence("merton_college_I", tmp_path, verify=False)
        assert sequence.cameras.shape == (3, 3, 4) and sequence.matches.shape == (12, 3)
        assert sequence.matches[3, 1] == -1
        assert 3 not in sequence.seen_in([0, 1, 2]) and len(sequence.seen_in([0, 2])) == 12
        np.testing.assert_allclose(sequence.tracks([0, 1, 2]),
                                   problem.views[:, sequence.seen_in([0, 1, 2])])
        with pytest.raises(ValueError, match="not seen"):
            sequence.tracks([0, 1], [3])

    def test_environment_variable_missing(self, monkeypatch):
        monkeypatch.delenv(vgg.ENVIRONMENT_VARIABLE, raising=False)
        with pytest.raises(vgg.VGGDataMissing, match="SIXPOINT_VGG_DATA is not set"):
            vgg.load_sequence("model_house")

    def test_sequence_missing(self, tmp_path):
        with pytest.raises(vgg.VGGDataMissing, match="model_house sequence is missing"):
            vgg.load_sequence("model_house", tmp_path)

    def test_unknown_name(self, tmp_path):
        with pytest.raises(ValueError, match="`name` must be one of"):
            vgg.load_sequence("wooden_house", tmp_path)

    def test_malformed_matches(self, tmp_path):
        path = tmp_path / "nview-corners"
        path.write_text("1 2 *\n3 x 4\n")
        with pytest.raises(ValueError, match="line 2"):
            vgg.read_matches(path)





@pytest.fixture(scope="module")
def merton():
    return vgg.load_sequence("merton_college_I")


@needs_data
class TestRealData:
    def test_given_cameras_reproject_given_points(self, merton):
        seen = merton.seen_in([0, 1, 2])
        error = np.linalg.norm(project(merton.cameras, merton.points[seen])
                               - merton.tracks([0, 1, 2]), axis=-1)
        assert np.median(error) < 0.5

    def test_house_loads(self):
        house = vgg.load_sequence("model_house")
        assert house.cameras.shape == (10, 3, 4) and house.matches.shape[1] == 10

    def test_reconstruction_from_six_points(self, merton):
        reference = real_data.choose_reference_points(merton, (0, 1, 2), samples=300)
        sixth, error = real_data.choose_sixth_point(merton, (0, 1, 2), reference)
        assert error < 1.0
        study = real_data.reconstruction_study(merton, (0, 1, 2), reference, sixth)
        scene = np.ptp(merton.points, axis=0).max()
        assert np.median(study["reprojection"]) < 1.0
        assert np.median(study["error_3d"]) < 0.01 * scene

    def test_model_check_separates(self, merton):
        reference = real_data.choose_reference_points(merton, (0, 1, 2), samples=300)
        check = real_data.model_check(merton, 0, reference, trials=200)
        medians = check.groupby("kind")["residual"].median()
        assert medians["true"] < 1e-2 < medians["random"]

    @pytest.mark.parametrize("views, seed", [((1, 2, 6), 1), ((5, 6, 8), 2), ((2, 3, 4), 2)])
    def test_robust_fit_meets_the_goal(self, views, seed):
        """Model House triplets and seeds on which classifying by the linear triangulation, or
        optimising only the samples that beat the best optimised count, stops at 75-88 % of the
        given cameras' inliers: at least 97 % here, at an RMS at most the given cameras'."""
        from sixpoint.study.beyond.robust_benchmark import RMS_SLACK, benchmark
        house = vgg.load_sequence("model_house")
        [row] = benchmark([(house, views)], threshold=2.0, seeds=(seed,))
        assert row["recovered"] >= 0.97 and row["rms"] <= row["given_rms"] + RMS_SLACK, row
