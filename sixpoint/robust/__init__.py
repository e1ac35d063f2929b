"""Robust estimation on top of the minimal solver: RANSAC, LO-RANSAC (:func:`fit_three_views`)
and projective bundle adjustment."""

from .bundle import BundleResult, bundle_adjust
from .fit import RobustFit, fit_three_views
from .ransac import RansacResult, ransac_three_views

__all__ = ["RansacResult", "ransac_three_views", "BundleResult", "bundle_adjust", "RobustFit",
           "fit_three_views"]
