"""The benchmark scripts run (tiny sizes) and print the tables the README quotes."""

import pytest

from sixpoint.benchmarks import accuracy, profile_kernel, speed


def test_accuracy_prints_both_routes(capsys):
    accuracy.main(["--problems", "300"])
    out = capsys.readouterr().out
    assert "| cubic |" in out and "| p5 |" in out and "median conditioning" in out


def test_speed_prints_peer_scalar_and_batch(capsys):
    pytest.importorskip("cv2")
    speed.main(["--max-n", "1000", "--repeat", "1", "--scaling-n", "20000"])
    out = capsys.readouterr().out
    assert "OpenCV FM_7POINT (peer)" in out and "solve_three_views (scalar)" in out
    assert "| solve_three_views_batch | 1000 |" in out
    assert "results identical: True" in out and "| speed-up |" in out


def test_profile_restores_the_kernel(capsys):
    import sixpoint.kernel as kernel
    before = kernel.canonical_views
    profile_kernel.main(["--problems", "3000", "--repeat", "1"])
    out = capsys.readouterr().out
    assert "| canonical_views (Appendix) |" in out and kernel.canonical_views is before
