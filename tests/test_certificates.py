"""No silent wrong answer: every returned solution reprojects the six points (its certificate).

Scenes are built degenerate in 3-D and projected (``sixpoint.simulation.degenerate_scenes``);
each goes through the scalar and the batch solver, which must either refuse it (a typed error,
a flag) or return solutions whose residual, recomputed here from the returned cameras, is within
the documented tolerance -- never a root at points 1-5, never the same root twice.
"""

import numpy as np
import pytest

from sixpoint import DegenerateConfigurationError, solve_three_views, solve_three_views_batch
from sixpoint.kernel import BASE_POINT_TOLERANCE, DUPLICATE_TOLERANCE, RESIDUAL_TOLERANCE
from sixpoint.routes import ROUTES
from sixpoint.simulation import degenerate_problem, degenerate_scenes, random_problem

BASE_POINTS = np.vstack([np.eye(4), np.full(4, 0.5)])


def recomputed_residual(cameras, point, views):
    """Largest pixel distance of the six canonical points projected by ``cameras`` (V, 3, 4)."""
    frame = np.vstack([np.eye(4), np.ones(4), point])
    projected = np.einsum("vij,nj->vni", cameras, frame)
    with np.errstate(all="ignore"):
        distance = np.linalg.norm(projected[..., :2] / projected[..., 2:] - views, axis=-1)
    return float(np.max(np.where(np.isfinite(distance), distance, np.inf)))


def up_to_sign(a, b):
    return min(np.linalg.norm(a - b), np.linalg.norm(a + b))


def check_solutions(points, cameras, residuals, views):
    """Solutions (R, 4), their cameras (R, V, 3, 4) and certificates (R,) are solutions: the
    certificate within the tolerance, and an independent evaluation of the reprojection within
    ten times it (an ill-conditioned root's evaluation depends on the order of its rounding);
    none at one of points 1-5, none twice."""
    scale = np.abs(views).max()
    for point, camera, residual in zip(points, cameras, residuals):
        assert residual <= RESIDUAL_TOLERANCE * scale
        assert recomputed_residual(camera, point, views) <= 10 * RESIDUAL_TOLERANCE * scale
        unit = point / np.linalg.norm(point)
        assert min(up_to_sign(unit, b / np.linalg.norm(b)) for b in BASE_POINTS) \
            > BASE_POINT_TOLERANCE
    for a in range(len(points)):
        for b in range(a + 1, len(points)):
            assert up_to_sign(points[a], points[b]) > DUPLICATE_TOLERANCE


def check_scene(views, method):
    """Whatever the scalar and the batch solver return is a solution, and a refusal is typed
    (scalar) or flagged with NaN padding (batch).  Returns the scalar's solutions (None when it
    refused) and whether the two solvers agree on the count."""
    batch = solve_three_views_batch(views[None], method=method, return_cameras=True)
    count = int(batch.counts[0])
    assert batch.degenerate[0] == (count == 0)
    assert np.all(np.isnan(batch.residuals[0, count:])) and np.all(np.isnan(batch.points[0, count:]))
    check_solutions(batch.points[0, :count], batch.cameras[0, :count], batch.residuals[0, :count],
                    views)
    try:
        solutions = solve_three_views(views, method=method)
    except DegenerateConfigurationError:
        return None, count == 0
    assert len(solutions) >= 1
    check_solutions([s.point for s in solutions], [s.cameras for s in solutions],
                    [s.residual for s in solutions], views)
    return solutions, count == len(solutions)


SCENES = [(label, offset, seed) for offset in (0.0, 1e-9, 1e-6, 1e-3) for seed in range(3)
          for label, _ in degenerate_scenes(offset, rng=seed)]


@pytest.mark.parametrize("method", sorted(ROUTES))
@pytest.mark.parametrize("offset", [0.0, 1e-9, 1e-6, 1e-3])
def test_degenerate_and_near_degenerate_scenes(method, offset):
    """Every scene, exact and near: refused, or solutions.  The two solvers decide alike but
    where a root sits at a tolerance's edge (a near double root, a residual near the tolerance),
    which rounding in another order can move."""
    refused = agree = 0
    for seed in range(3):
        for label, problem in degenerate_scenes(offset, rng=seed):
            solutions, same = check_scene(problem.views, method)
            refused += solutions is None
            agree += same
    assert agree >= 0.95 * 3 * 52
    if offset == 1e-3 and method == "p5":   # far from the locus: ordinary problems
        assert refused == 0 and agree == 3 * 52


@pytest.mark.parametrize("method", sorted(ROUTES))
def test_points_one_to_four_coplanar_never_give_point_five(method):
    """Points 1-4 coplanar in space: the base point (1, 1, 1, 1) -- point 6 on point 5, alpha =
    beta = gamma = 1 -- once came back as a solution with NaN or ~100 px reprojection error."""
    for seed in range(10):
        problem = degenerate_problem("coplanar", (1, 2, 3, 4), rng=seed)
        solutions = check_scene(problem.views, method)[0] or []
        assert not any(np.allclose(s.invariants, 1.0, atol=1e-6) for s in solutions)


@pytest.mark.parametrize("method", sorted(ROUTES))
def test_point_five_on_line_one_two_gives_no_duplicate(method):
    """Point 5 on the line through points 1 and 2 once gave a duplicated solution with ~1e4 px
    reprojection error."""
    for seed in range(10):
        check_scene(degenerate_problem("collinear", (1, 2, 5), rng=seed).views, method)


@pytest.mark.parametrize("method", sorted(ROUTES))
def test_point_six_in_plane_one_two_three_is_at_infinity(method):
    """Point 6 in the plane of points 1, 2, 3 has T = 0: returned as its homogeneous point with
    infinite invariants, in the scalar and the batch solver, not as large finite numbers."""
    found = 0
    for seed in range(10):
        problem = degenerate_problem("on_plane", (1, 2, 3), rng=seed)
        solutions = check_scene(problem.views, method)[0] or []
        batch = solve_three_views_batch(problem.views[None], method=method)
        at_infinity = [s for s in solutions if s.point[3] == 0]
        assert all(np.all(np.isinf(s.invariants)) for s in at_infinity)
        assert all(np.all(np.isfinite(s.invariants)) for s in solutions if s.point[3] != 0)
        assert np.sum(batch.points[0, :, 3] == 0) == len(at_infinity)
        assert np.sum(np.all(np.isinf(batch.invariants[0]), axis=-1)) == len(at_infinity)
        found += len(at_infinity)
    assert found >= (8 if method == "p5" else 5)   # the true point, in nearly every scene


@pytest.mark.parametrize("kind", ["one_centre", "equal_views"])
def test_dependent_views_are_refused_even_when_not_bitwise_equal(kind):
    """Views from one centre (or the same view twice, up to rounding) give dependent relations
    (3); the determinant of their Gram matrix was below its own rounding error, so they went
    through with a continuum of 'solutions'."""
    for seed in range(5):
        views = degenerate_problem(kind, rng=seed).views
        with pytest.raises(DegenerateConfigurationError, match="linearly dependent"):
            solve_three_views(views)
        assert solve_three_views_batch(views[None]).degenerate[0]


def test_no_solution_left_raises_naming_the_residual():
    """A problem whose only real roots fail the certificate raises, saying by how much."""
    for seed in range(20):
        problem = degenerate_problem("coplanar", (1, 2, 3, 4), rng=seed)
        try:
            solve_three_views(problem.views)
        except DegenerateConfigurationError as exc:
            if "reprojection residual" in str(exc):
                assert "tolerance" in str(exc)
                return
    pytest.skip("no scene of this kind left every root uncertified")  # pragma: no cover


@pytest.mark.parametrize("method", sorted(ROUTES))
def test_generic_problems_all_certified(method):
    """Generic problems, exact and noisy: nothing flagged, every root certified far below the
    tolerance, and the batch's residuals are the scalar's (both at the rounding level, so equal
    to within it: the batch's SIMD loops round in another order than a batch of one)."""
    rng = np.random.default_rng(5)
    views = np.stack([random_problem(rng=s).views for s in range(300)])
    views[150:] += rng.uniform(-1, 1, views[150:].shape)
    batch = solve_three_views_batch(views, method=method)
    assert not batch.degenerate.any()
    scale = np.abs(views).max(axis=(1, 2, 3))
    assert np.nanmax(batch.residuals / scale[:, None]) < 1e-2 * RESIDUAL_TOLERANCE
    for n in range(0, 300, 30):
        scalar = solve_three_views(views[n], method=method)
        np.testing.assert_allclose([s.residual for s in scalar],
                                   batch.residuals[n, :len(scalar)], rtol=0, atol=1e-10)


def test_complex_roots_are_certified_too():
    problem = random_problem(rng=8)        # one real and two complex solutions
    solutions = solve_three_views(problem.views, return_complex=True)
    assert [s.is_real for s in solutions] == [True, False, False]
    assert max(s.residual for s in solutions) < 1e-9


# Problems of the protocol search (figures/noise_readings.csv) whose certificate once turned on
# the last bits of a root: on whole pixels, a root whose camera's column c_mm is zero but for the
# rounding (a camera centre on a reference point); and a genuine root beside a nearly degenerate
# camera, whose reprojection amplifies the root's rounding about 1e9 times.
LAST_BIT_PROBLEMS = {
    "camera centre on point 3, whole pixels": [
        [[235.0, 248.0], [246.0, 273.0], [252.0, 248.0], [246.0, 258.0], [268.0, 262.0],
         [257.0, 241.0]],
        [[233.0, 246.0], [246.0, 272.0], [244.0, 247.0], [246.0, 257.0], [272.0, 263.0],
         [259.0, 241.0]],
        [[232.0, 245.0], [247.0, 271.0], [237.0, 246.0], [247.0, 257.0], [276.0, 264.0],
         [261.0, 241.0]]],
    "nearly degenerate camera": [
        [[208.81901276000588, 230.34142404089442], [241.00689279202152, 285.4032439893046],
         [212.89353525049438, 239.51400345341077], [239.1996752975041, 257.7812007724685],
         [302.85723006408233, 276.3629047777411], [269.0472182138346, 224.94941040786546]],
        [[208.51489358317883, 229.4073016264195], [242.01891609924547, 282.8667933511264],
         [204.26169112713012, 235.36696749529924], [243.25969568135784, 255.35340101876344],
         [309.23298645223787, 281.1583538134148], [273.37007205984156, 227.18838294444646]],
        [[214.55958567531735, 223.5867786107636], [249.46602536312525, 281.4052925836576],
         [193.28805354813875, 230.771322980446], [247.81804573472746, 254.045375927034],
         [314.5844736723073, 286.9684689022908], [277.52390434893994, 227.50264866776075]]],
}


@pytest.mark.parametrize("name", LAST_BIT_PROBLEMS)
def test_the_certificate_does_not_turn_on_the_last_bits_of_a_root(name):
    """Each root's verdict (solution or not) is the same for the root and for the root moved by
    a few units in its last place: another CPU's or BLAS's rounding cannot change a count."""
    from sixpoint.kernel import kernel_layout, reprojection_residuals, solve_kernel
    layout = kernel_layout(np.array(LAST_BIT_PROBLEMS[name])[None])
    out = solve_kernel(layout, complex_roots=False)
    rng = np.random.default_rng(0)
    roots = out["points"].real[:, out["is_real"][:, 0]]                   # (4, R, 1)
    verdicts = []
    for _ in range(40):
        moved = roots + rng.integers(-4, 5, roots.shape) * np.spacing(roots)
        residual = reprojection_residuals(moved, out["p5"], out["p6"], out["inverse"],
                                          layout[:, :2] / layout[:, 2:])
        verdicts.append(residual[:, 0] <= RESIDUAL_TOLERANCE * out["scale"][0])
    assert np.all(np.array(verdicts) == verdicts[0]), np.array(verdicts).sum(axis=0)
