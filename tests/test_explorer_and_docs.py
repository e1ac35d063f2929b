import inspect

import numpy as np
import pytest

import sixpoint
from sixpoint.study.explorer import explore


class TestExplore:
    def test_paper_protocol(self):
        out = explore(noise=0.5, triplet=(4, 5, 6), plot=False)
        assert out.monte_carlo is None and out.figure is None
        assert 1 <= len(out.solutions) <= 3 and out.first_order_sd.shape == (3,)

    def test_monte_carlo_and_figure(self):
        out = explore(noise=1.0, protocol="monte-carlo", draws=50, rng=1)
        assert out.monte_carlo.shape == (50, 4) and out.figure is not None

    def test_rig_override_changes_sensitivity(self):
        near = explore(noise=1.0, radius_cm=40, plot=False).first_order_sd
        far = explore(noise=1.0, radius_cm=200, plot=False).first_order_sd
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


def _module_functions():
    import importlib
    import pkgutil
    skip = ("__main__", "derive_cubic_coefficients", "cubic_coefficients", "_validation")
    for info in pkgutil.walk_packages(sixpoint.__path__, "sixpoint."):
        if info.name.split(".")[-1] in skip:
            continue
        module = importlib.import_module(info.name)
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if inspect.isfunction(obj) and obj.__module__ == module.__name__:
                yield f"{info.name}.{name}", obj


UNDOCUMENTED_BY_EXAMPLE = {"sixpoint.cli.main"}  # documented by the module docstring and README


@pytest.mark.parametrize("name, function", list(_module_functions()), ids=lambda x: x if isinstance(x, str) else "")
def test_every_module_function_has_a_runnable_example(name, function):
    if name in UNDOCUMENTED_BY_EXAMPLE:
        pytest.skip("documented elsewhere")
    assert ">>>" in (function.__doc__ or ""), f"{name} has no Examples section"
