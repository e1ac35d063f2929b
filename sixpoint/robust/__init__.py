"""Robust estimation on top of the minimal solver: RANSAC and projective bundle adjustment."""

from .bundle import BundleResult, bundle_adjust
from .ransac import RansacResult, ransac_three_views

__all__ = ["RansacResult", "ransac_three_views", "BundleResult", "bundle_adjust"]
