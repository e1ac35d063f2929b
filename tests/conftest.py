"""Shared helpers: the problem generator lives in :mod:`sixpoint.simulation`."""

import numpy as np
import pytest
from hypothesis import settings

settings.register_profile("sixpoint", max_examples=40, deadline=None, derandomize=True)
settings.load_profile("sixpoint")

PAPER_POINTS = np.array([[2.0, 0.0, 12.0], [0.0, 6.0, 0.0], [12.0, 0.0, 14.0],
                         [0.0, 6.0, 6.0], [-1.5, 19.5, 0.0], [0.0, 12.0, 12.0]])


def random_collineation(rng, size):
    """A well-conditioned random collineation of P^(size-1)."""
    while True:
        matrix = np.eye(size) + 0.3 * rng.normal(size=(size, size))
        if np.linalg.cond(matrix) < 20:
            return matrix


def same_point(p, q, tol):
    """Homogeneous points equal up to scale."""
    p = np.asarray(p) / np.linalg.norm(p)
    q = np.asarray(q) / np.linalg.norm(q)
    return min(np.linalg.norm(p - q), np.linalg.norm(p + q)) < tol


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
