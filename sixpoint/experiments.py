"""The simulation study of Sec. VI-A: the paper's six points, the rig, noise and tables."""

from __future__ import annotations

import numpy as np

__all__ = ["paper_points"]

#: The six points of Sec. VI-A.1 (cm).
PAPER_POINTS = ((2.0, 0.0, 12.0), (0.0, 6.0, 0.0), (12.0, 0.0, 14.0),
                (0.0, 6.0, 6.0), (-1.5, 19.5, 0.0), (0.0, 12.0, 12.0))


def paper_points() -> np.ndarray:
    """The six points (6, 3) of Sec. VI-A.1, in cm."""
    return np.array(PAPER_POINTS)
