import inspect

import numpy as np
import pytest

import sixpoint
from sixpoint.explorer import explore


class TestExplore:
    def test_paper_protocol(self):
        out = explore(noise=0.5, triplet=(4, 5, 6), plot=False)
        assert out["monte_carlo"] is None and out["figure"] is None
        assert 1 <= len(out["solutions"]) <= 3 and out["first_order_sd"].shape == (3,)

    def test_monte_carlo_and_figure(self):
        out = explore(noise=1.0, protocol="monte-carlo", draws=50, rng=1)
        assert out["monte_carlo"].shape == (50, 4) and out["figure"] is not None

    def test_rig_override_changes_sensitivity(self):
        near = explore(noise=1.0, radius_cm=40, plot=False)["first_order_sd"]
        far = explore(noise=1.0, radius_cm=200, plot=False)["first_order_sd"]
        assert not np.allclose(near, far)

    def test_bad_protocol(self):
        with pytest.raises(ValueError, match="`protocol`"):
            explore(protocol="bootstrap")


@pytest.mark.parametrize("name", sixpoint.__all__)
def test_public_api_documented_with_examples(name):
    obj = getattr(sixpoint, name)
    doc = inspect.getdoc(obj) or ""
    if inspect.isfunction(obj):
        for section in ("Parameters", "Returns", "Examples"):
            assert section in doc, f"{name} lacks a {section} section"
        assert ">>>" in doc
    else:
        assert doc, f"{name} has no docstring"
