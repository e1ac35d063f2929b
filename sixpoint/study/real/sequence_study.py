"""The Table VI analogue: the real sequence of Sec. VI-B, simulated.

The paper's sequence: 24 images taken every one or two degrees while turning around an object
of about 30 cm made of two cubes, at about 2 m; the six points are visible cube corners; the
images used are about a quarter of 512 x 512.  The simulation: two cubes (15 cm and 10 cm), 24
cameras at 200 cm and 25 degrees elevation, consecutive azimuths 1.0-1.3 degrees apart (seeded),
focal length 900 px (the object spans about 140 px), corner noise uniform +-1 px.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..closest import closest_in_batch, solve_closest
from ...batch import solve_three_views_batch
from ...invariants import space_invariants
from ...simulation import intrinsics, look_at_camera, project

__all__ = ["CUBE_CORNERS", "TABLE_VI_TRIPLETS", "sequence_cameras", "sequence_views",
           "table_six"]

def _small_cube_corner(x, y, z):
    """A corner of the 10 cm cube, turned 30 degrees about z and set at (20, 2, 0) cm."""
    c, s = np.cos(np.radians(30.0)), np.sin(np.radians(30.0))
    return [20.0 + c * x - s * y, 2.0 + s * x + c * y, z]


#: The six points (cm): three corners of a 15 cm cube at the origin and three of a 10 cm cube
#: beside it, turned by 30 degrees (aligned cubes give special values such as beta = 1).  The
#: choice maximises the basis conditioning over all 3 + 3 corner sets (occlusion not modelled).
CUBE_CORNERS = np.array([[15.0, 15.0, 15.0], [0.0, 15.0, 15.0], [15.0, 0.0, 0.0],
                         _small_cube_corner(0, 0, 10), _small_cube_corner(10, 10, 10),
                         _small_cube_corner(10, 0, 0)])
#: The triplets of Table VI (views from 1); the printed "16, 19, 2" is read as 16, 19, 22.
TABLE_VI_TRIPLETS = ((1, 12, 23), (2, 13, 24), (1, 7, 13), (14, 19, 24), (1, 5, 9),
                     (13, 17, 21), (14, 18, 22), (2, 5, 8), (3, 6, 9), (14, 17, 20),
                     (16, 19, 22), (1, 3, 5), (15, 17, 19))


def sequence_azimuths(rng=24) -> np.ndarray:
    """The 24 azimuths (deg): steps of 1.0-1.3 degrees, seeded."""
    steps = np.random.default_rng(rng).uniform(1.0, 1.3, 23)
    return np.concatenate([[0.0], np.cumsum(steps)]) - 15.0


def sequence_cameras(rng=24) -> np.ndarray:
    """The 24 cameras (24, 3, 4) of the simulated sequence.

    Examples
    --------
    >>> sequence_cameras().shape
    (24, 3, 4)
    """
    target = CUBE_CORNERS.mean(axis=0)
    azimuth = np.radians(sequence_azimuths(rng) - 90.0)
    elevation = np.radians(25.0)
    centres = target + 200.0 * np.column_stack([
        np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth),
        np.full_like(azimuth, np.sin(elevation))])
    return np.array([look_at_camera(c, target, calibration=intrinsics(900.0)) for c in centres])


def sequence_views(rng=24) -> np.ndarray:
    """Exact images (24, 6, 2) of the six corners.

    Examples
    --------
    >>> views = sequence_views()
    >>> views.shape, bool(views.min() > 0 and views.max() < 512)
    ((24, 6, 2), True)
    """
    return project(sequence_cameras(rng), CUBE_CORNERS)


def table_six(noise=1.0, draws=200, rng=6) -> pd.DataFrame:
    """Table VI analogue: one seeded draw of +-``noise`` px corner noise for all 24 views (the
    paper's single measurement), plus the Monte Carlo median absolute error per triplet.

    ``camera_distance`` is the mean azimuth step between the triplet's consecutive views
    (deg), the paper's "camera dist." (about one degree per view).

    Examples
    --------
    >>> table = table_six(noise=0.0, draws=2)
    >>> len(table), bool(np.allclose(table["alpha"], table["alpha"][0]))
    (13, True)
    """
    truth = np.array(space_invariants(CUBE_CORNERS))
    exact = sequence_views()
    generator = np.random.default_rng(rng)
    noisy = exact + generator.uniform(-noise, noise, exact.shape)
    azimuths = sequence_azimuths()
    records = []
    for t in TABLE_VI_TRIPLETS:
        index = [v - 1 for v in t]
        inv, n = solve_closest(noisy[index], truth)
        draws_views = exact[index] + generator.uniform(-noise, noise, (draws, 3, 6, 2))
        mc, _ = closest_in_batch(solve_three_views_batch(draws_views), truth)
        error = np.nanmedian(np.abs(mc - truth), axis=0)
        records.append({"triplet": ",".join(map(str, t)),
                        "camera_distance": float(np.mean(np.diff(azimuths[index]))),
                        "alpha": inv[0], "beta": inv[1], "gamma": inv[2],
                        "unique": n == 1, "n_real": n,
                        "mc_median_abs_err_alpha": error[0], "mc_median_abs_err_beta": error[1],
                        "mc_median_abs_err_gamma": error[2]})
    table = pd.DataFrame.from_records(records)
    return table
