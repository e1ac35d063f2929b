"""The solver routes, registered in one place.

A route turns the three views' relative invariants into a binary cubic and a back-substitution
from its roots to points ``(X, Y, Z, T)``; it names how many Newton steps polish its cubic's
closed-form roots and its points on the equations (4)-(6).  The kernel, the scalar and batch
solvers, the command line's ``--method`` and every ``method=`` default read :data:`ROUTES` and
:data:`DEFAULT_METHOD`; ``python -m sixpoint.benchmarks.accuracy`` measures the routes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from . import p5_pencil, quan_cubic

__all__ = ["Route", "ROUTES", "DEFAULT_METHOD", "get_route"]


@dataclass(frozen=True)
class Route:
    """A solver route.

    Attributes
    ----------
    name : str
    build : callable
        ``build(invariants (6, 3, ...)) -> (cubic (4, ...), back_substitute)``.
    newton_steps : int
        Newton steps on the binary cubic after its closed-form roots.
    polish_steps : int
        Newton steps on (4)-(6) per point (:func:`sixpoint.polish.polish_points`).
    description : str
    """

    name: str
    build: Callable
    newton_steps: int
    polish_steps: int
    description: str


#: The routes by name.  The pencil route's roots are at the rounding level with one Newton step
#: on its cubic and no polishing; the paper's route needs two and three (``accuracy`` benchmark).
ROUTES = {route.name: route for route in (
    Route("p5", p5_pencil.route, newton_steps=1, polish_steps=0,
          description="the P^5 pencil of the remark in Sec. IV-E"),
    Route("cubic", quan_cubic.route, newton_steps=2, polish_steps=3,
          description="the paper's route: resultants, the cubic (9), then (10) and (4)"),
)}
#: The default route, the more accurate one.
DEFAULT_METHOD = "p5"


def get_route(method: str) -> Route:
    """The route named ``method``; ``ValueError`` naming the argument otherwise.

    Examples
    --------
    >>> get_route("p5").polish_steps
    0
    >>> get_route("pencil")
    Traceback (most recent call last):
    ...
    ValueError: `method` must be one of ['cubic', 'p5'], got 'pencil'
    """
    try:
        return ROUTES[method]
    except (KeyError, TypeError):
        raise ValueError(f"`method` must be one of {sorted(ROUTES)}, got {method!r}") from None
