"""sixpoint: invariants of six points and projective reconstruction from three views.

A reference implementation of L. Quan, "Invariants of six points and projective reconstruction
from three uncalibrated images", IEEE PAMI 17(1):34-46, 1995.
"""

from ._validation import DegenerateConfigurationError
from .batch import BatchSolutions, solve_three_views_batch
from .collineations import plane_collineation, space_collineation
from .epipolar import epipole, fundamental_matrix
from .five_views import solve_five_views, solve_many_views
from .invariants import image_invariants, relation_residual, space_invariants
from .reconstruction import reconstruct
from .solve import Solution, closest_solution, solve_three_views

__version__ = "0.1.0"

__all__ = [
    "DegenerateConfigurationError",
    "BatchSolutions",
    "closest_solution",
    "Solution",
    "epipole",
    "fundamental_matrix",
    "image_invariants",
    "plane_collineation",
    "reconstruct",
    "relation_residual",
    "solve_five_views",
    "solve_many_views",
    "solve_three_views",
    "solve_three_views_batch",
    "space_collineation",
    "space_invariants",
]
