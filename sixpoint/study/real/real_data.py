"""The real-image studies of Sec. V and VI-B on the Oxford VGG sequences.

* :func:`choose_reference_points` -- the five reference points, by a conditioning rule;
* :func:`table_seven` -- every other point as the sixth: invariants from three views beside
  those of the given 3-D points (the Table VII analogue);
* :func:`reconstruction_study` -- projective reconstruction of all points from the cameras of
  one six-point set, rectified to Euclidean with the five reference points (Fig. 3);
* :func:`epipolar_study` -- F of every pair from six points against F of the given cameras;
* :func:`model_check` -- relation (3) for true and for random six-point sets.
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from ..._validation import DegenerateConfigurationError
from ...batch import solve_three_views_batch
from ...collineations import space_collineation
from ...epipolar import fundamental_matrix
from ..paper_tables import load_paper_table
from ...invariants import image_invariants, relation_residual, space_invariants
from ...robust.fit import fit_three_views
from ...reconstruction import reconstruct, reprojection_errors
from ...solve import solve_three_views

__all__ = ["best_reconstruction", "conditioning", "choose_reference_points", "choose_sixth_point", "table_seven", "summarize",
           "simulated_sequence",
           "reconstruction_study", "epipolar_study", "model_check",
           "hand_rule_reference", "angle_error", "reference_rules", "table_seven_errors"]


def _unit_rows(points):
    """Euclidean ``points`` (..., n, d) moved to centroid 0 and mean distance 1, made
    homogeneous and scaled to unit rows (..., n, d+1); NaN where the points coincide."""
    centred = points - points.mean(axis=-2, keepdims=True)
    spread = np.linalg.norm(centred, axis=-1).mean(axis=-1)[..., None, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        normal = np.concatenate([centred / spread, np.ones(points.shape[:-1] + (1,))], axis=-1)
        return normal / np.linalg.norm(normal, axis=-1, keepdims=True)


def _space_conditioning(points3d) -> np.ndarray:
    """The smallest normalised 4-point determinant of each of B five-point sets (B, 5, 3)."""
    space = _unit_rows(np.asarray(points3d, float))
    with np.errstate(invalid="ignore"):         # NaN rows (coinciding points) stay NaN
        return np.min([np.abs(np.linalg.det(space[:, list(q)]))
                       for q in itertools.combinations(range(5), 4)], axis=0)


def _conditioning_batch(points3d, images) -> np.ndarray:
    """:func:`conditioning` of B bases at once: ``points3d`` (B, 5, 3), ``images`` (B, V, 5, 2)."""
    plane = _unit_rows(np.asarray(images, float)[:, :, :4])
    with np.errstate(invalid="ignore"):
        values = [np.abs(np.linalg.det(plane[:, :, list(t)])).min(axis=1)
                  for t in itertools.combinations(range(4), 3)]
    return np.minimum(_space_conditioning(points3d), np.min(values, axis=0))


def conditioning(points3d, images) -> float:
    """Worst-case conditioning of a five-point basis: the smallest of the normalised 4-point
    determinants of the 3-D points (non-coplanarity) and of the 3-point determinants of image
    points 1-4 in every view (non-collinearity).  Larger is better; 0 is degenerate.

    Raises
    ------
    DegenerateConfigurationError
        The five 3-D points, or image points 1-4 of a view, coincide.

    Examples
    --------
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=0)
    >>> bool(0 < conditioning(problem.points[:5], problem.views[:, :5]) < 1)
    True
    """
    value = float(_conditioning_batch(np.asarray(points3d, float)[None],
                                      np.asarray(images, float)[None])[0])
    if np.isnan(value):
        raise DegenerateConfigurationError("the basis points coincide")
    return value


#: The relative gain in conditioning a refining move must bring: moves that only reorder the
#: minimising determinant's points change it by rounding, which would make the result
#: depend on the machine.
_GAIN = 1e-9


def _tracks_batch(sequence, views, subsets):
    """Pixels (B, V, 5, 2) of the points ``subsets`` (B, 5) in ``views``."""
    return np.stack([sequence.corners[v][sequence.matches[subsets, v]] for v in views], axis=1)


def choose_reference_points(sequence, views, samples=4000, rng=0, refine=False) -> np.ndarray:
    """Five reference points (indices into ``sequence.points``) seen in ``views``.

    The rule: among ``samples`` seeded random ordered 5-subsets of the points seen in all three
    views, the one with the largest :func:`conditioning` -- the paper's remark that the choice
    of basis matters, made explicit.  Near-coplanar or near-collinear bases blow up every
    invariant.  The order is part of the basis (the first four points are the image basis) and
    of its conditioning, so the subset is returned in the order scored.  With ``refine``, the
    best subset is then improved by moves: while replacing one of its points by another seen
    point, or exchanging the fifth point with one of the first four, raises the conditioning
    (by more than a relative 1e-9, above rounding), the best such move is made (a local optimum
    of the conditioning, never below the sampled one).

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=30)
    >>> reference = choose_reference_points(sequence, (0, 1, 2), samples=50)
    >>> len(set(reference.tolist()))
    5
    >>> refined = choose_reference_points(sequence, (0, 1, 2), samples=50, refine=True)
    >>> score = lambda r: conditioning(sequence.points[r], sequence.tracks((0, 1, 2), r))
    >>> bool(score(refined) >= score(reference))
    True
    """
    generator = np.random.default_rng(rng)
    seen = sequence.seen_in(views)

    def scores(subsets):
        subsets = np.asarray(subsets)
        values = _conditioning_batch(sequence.points[subsets],
                                     _tracks_batch(sequence, views, subsets))
        return np.where(np.isnan(values), -np.inf, values)

    drawn = np.array([generator.choice(seen, 5, replace=False) for _ in range(samples)])
    values = scores(drawn)
    best, best_score = drawn[np.argmax(values)], values.max()
    while refine:
        moves = [np.r_[best[:i], p, best[i + 1:]] for i in range(5) for p in seen if p not in best]
        moves += [best[np.r_[0:i, 4, i + 1:4, i]] for i in range(4)]
        values = scores(moves)
        if values.max() <= best_score * (1 + _GAIN):
            break
        best, best_score = moves[int(np.argmax(values))], values.max()
    return np.asarray(best)


def hand_rule_reference(sequence, views) -> np.ndarray:
    """Five reference points (indices into ``sequence.points``) by a rule a reader can apply by
    hand to the given 3-D structure of the points seen in all of ``views``: the point farthest
    from their centroid; the point farthest from it; the point farthest from the line of the
    two; the point farthest from the plane of the three; and the fifth that keeps every four of
    the five farthest from a common plane (the largest smallest normalised determinant); in
    that order, the first four being the image basis.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=30)
    >>> len(set(hand_rule_reference(sequence, (0, 1, 2)).tolist()))
    5
    """
    seen = sequence.seen_in(views)
    X = sequence.points[seen]
    chosen = [int(np.argmax(np.linalg.norm(X - X.mean(axis=0), axis=1)))]
    chosen.append(int(np.argmax(np.linalg.norm(X - X[chosen[0]], axis=1))))
    direction = X[chosen[1]] - X[chosen[0]]
    direction /= np.linalg.norm(direction)
    offset = X - X[chosen[0]]
    chosen.append(int(np.argmax(np.linalg.norm(offset - np.outer(offset @ direction, direction),
                                               axis=1))))
    normal = np.cross(X[chosen[1]] - X[chosen[0]], X[chosen[2]] - X[chosen[0]])
    chosen.append(int(np.argmax(np.abs(offset @ normal))))
    candidates = [k for k in range(len(X)) if k not in chosen]
    scores = np.full(len(X), -1.0)
    scores[candidates] = _space_conditioning(np.stack([X[chosen + [k]] for k in candidates]))
    chosen.append(int(np.argmax(scores)))
    return seen[chosen]


def angle_error(known, computed) -> np.ndarray:
    """The angle (degrees) between the homogeneous points ``(alpha, beta, gamma, 1)`` of known
    and computed invariants (..., 3), up to sign: a measure that stays finite where ``T`` is
    near 0 and the invariants themselves, and so their relative error, blow up.

    Examples
    --------
    >>> round(float(angle_error([1e6, 0.0, 0.0], [2e6, 0.0, 0.0])), 3)    # both near infinity
    0.0
    >>> round(float(angle_error([0.0, 0.0, 0.0], [1.0, 0.0, 0.0])), 1)
    45.0
    """
    def unit(v):
        v = np.asarray(v, float)
        h = np.concatenate([v, np.ones(v.shape[:-1] + (1,))], axis=-1)
        h = np.where(np.isinf(h), np.sign(h), h)
        return h / np.linalg.norm(h, axis=-1, keepdims=True)
    cosine = np.abs(np.sum(unit(known) * unit(computed), axis=-1))
    return np.degrees(np.arccos(np.clip(cosine, 0.0, 1.0)))


def reference_rules(sequences: dict, cases) -> tuple:
    """Table VII under three rules for the five reference points, per case ``(name, views)``:
    the conditioning search (:func:`choose_reference_points`), the same refined by swaps to a
    local optimum of the conditioning, and the rule by hand (:func:`hand_rule_reference`).
    Returns a summary frame (one row per case and rule: the reference, its
    :func:`conditioning` and :func:`summarize`) and the tables keyed by ``(name, views,
    rule)``.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=20)
    >>> summary, tables = reference_rules({"sim": sequence}, [("sim", (0, 1, 2))])
    >>> summary.index.tolist()          # doctest: +NORMALIZE_WHITESPACE
    ['sim (0, 1, 2) / conditioning search',
     'sim (0, 1, 2) / conditioning search, refined by swaps', 'sim (0, 1, 2) / by hand']
    """
    rows, tables = {}, {}
    for name, views in cases:
        sequence = sequences[name]
        for rule, reference in (
                ("conditioning search", choose_reference_points(sequence, views)),
                ("conditioning search, refined by swaps",
                 choose_reference_points(sequence, views, refine=True)),
                ("by hand", hand_rule_reference(sequence, views))):
            table = tables[name, views, rule] = table_seven(sequence, views, reference)
            rows[f"{name} {views} / {rule}"] = {
                "reference": [int(r) for r in reference],
                "conditioning": conditioning(sequence.points[reference],
                                             sequence.tracks(views, reference)),
                **summarize(table)}
    return pd.DataFrame(rows).T.infer_objects(), tables


def table_seven(sequence, views, reference) -> pd.DataFrame:
    """Table VII analogue: each other point seen in ``views`` as the sixth.

    Columns: ``sixth`` (point index), known ``alpha, beta, gamma`` from the given 3-D points,
    ``computed_*`` (the closest real solution), ``unique``, ``n_real``, ``rel_error`` and
    ``angle_deg`` (:func:`angle_error`).

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=12, noise=0.0)
    >>> table = table_seven(sequence, (0, 1, 2), [0, 1, 2, 3, 4])
    >>> len(table), bool(table["rel_error"].max() < 1e-8)
    (7, True)
    """
    reference = list(reference)
    others = [p for p in sequence.seen_in(views) if p not in reference]
    views_batch = np.stack([sequence.tracks(views, reference + [p]) for p in others])
    known = np.array([space_invariants(sequence.points[reference + [p]]) for p in others])
    result = solve_three_views_batch(views_batch)
    closest_all, counts = result.closest(known), result.counts
    records = []
    for n, p in enumerate(others):
        closest, count = closest_all[n], counts[n]
        records.append({"sixth": int(p), "alpha": known[n, 0], "beta": known[n, 1],
                        "gamma": known[n, 2], "computed_alpha": closest[0],
                        "computed_beta": closest[1], "computed_gamma": closest[2],
                        "unique": bool(count == 1), "n_real": int(count),
                        "rel_error": float(np.linalg.norm(closest - known[n])
                                           / np.linalg.norm(known[n])),
                        "angle_deg": float(angle_error(known[n], closest))})
    table = pd.DataFrame.from_records(records)
    table.attrs["reference"] = [int(r) for r in reference]
    return table


def summarize(table: pd.DataFrame) -> dict:
    """Median relative error, share within 10 % and 1 %, median angle error (degrees), share
    unique, number of sets.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=12, noise=0.0)
    >>> summary = summarize(table_seven(sequence, (0, 1, 2), [0, 1, 2, 3, 4]))
    >>> summary["sets"], summary["within_1pct"]
    (7, 1.0)
    """
    error = table["rel_error"].to_numpy()
    return {"sets": len(table), "median_rel_error": float(np.nanmedian(error)),
            "within_10pct": float(np.mean(error < 0.1)), "within_1pct": float(np.mean(error < 0.01)),
            "median_angle_deg": float(np.nanmedian(table["angle_deg"])),
            "unique_share": float(table["unique"].mean())}


def _best_solution(solutions, tracks):
    """The solution whose cameras reproject all ``tracks`` best (median error)."""
    scored = []
    for s in solutions:
        X = reconstruct(s.cameras, tracks)
        scored.append((np.median(reprojection_errors(s.cameras, X, tracks)), s, X))
    return min(scored, key=lambda item: item[0])


def reconstruction_study(sequence, views, reference, sixth) -> dict:
    """Sec. V-B on real data: cameras from the six points ``reference + [sixth]``, all points seen
    in ``views`` reconstructed, rectified by the inverse space collineation of the five
    reference points, compared with the given 3-D points.

    Among several solutions, the one whose cameras reproject all tracked points best is used
    (with more than six points the solution is unique in practice, as the paper notes).
    Returns the reprojection errors (V, n) px, the 3-D errors (n,) in the data's units, the
    rectified points (n, 3), the given points (n, 3) and the number of real solutions.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=30, noise=0.0)
    >>> study = reconstruction_study(sequence, (0, 1, 2), [0, 1, 2, 3, 4], 5)
    >>> bool(np.median(study["error_3d"]) < 1e-8), study["rectified"].shape
    (True, (30, 3))
    """
    six = list(reference) + [int(sixth)]
    solutions = solve_three_views(sequence.tracks(views, six))
    indices = sequence.seen_in(views)
    tracks = sequence.tracks(views, indices)
    _, solution, X = _best_solution(solutions, tracks)
    # canonical frame -> Euclidean: A4^-1, with A4 the collineation of the known reference points
    rectified = X @ np.linalg.inv(space_collineation(sequence.points[list(reference)])).T
    rectified = rectified[:, :3] / rectified[:, 3:]
    given = sequence.points[indices]
    return {"reprojection": reprojection_errors(solution.cameras, X, tracks),
            "error_3d": np.linalg.norm(rectified - given, axis=1), "rectified": rectified,
            "given": given, "n_real": len(solutions), "indices": indices}


def _symmetric_epipolar_distance(F, xi, xj):
    xi = np.c_[xi, np.ones(len(xi))]
    xj = np.c_[xj, np.ones(len(xj))]
    lines_j = xi @ F.T            # epipolar lines in view j
    lines_i = xj @ F              # epipolar lines in view i
    algebraic = np.abs(np.sum(xj * lines_j, axis=1))
    return 0.5 * (algebraic / np.linalg.norm(lines_j[:, :2], axis=1)
                  + algebraic / np.linalg.norm(lines_i[:, :2], axis=1))


def epipolar_study(sequence, views, reference, sixth, threshold=2.0, rng=0) -> pd.DataFrame:
    """Sec. V-C: F of every pair of ``views`` from the six-point cameras, against F of the
    robust fit of all points seen in the three views (:func:`sixpoint.robust.fit_three_views`
    with ``threshold`` px and ``rng``) and F of the given cameras: median symmetric epipolar
    distance (px) of all points seen in both views.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=30, noise=0.0)
    >>> table = epipolar_study(sequence, (0, 1, 2), [0, 1, 2, 3, 4], 5)
    >>> table["pair"].tolist(), bool(table[["six_point_F_px", "robust_fit_F_px"]].max().max() < 1e-6)
    (['0,1', '0,2', '1,2'], True)
    """
    six = list(reference) + [int(sixth)]
    indices = sequence.seen_in(views)
    _, solution, _ = _best_solution(solve_three_views(sequence.tracks(views, six)),
                                    sequence.tracks(views, indices))
    fit = fit_three_views(sequence.tracks(views), threshold=threshold, rng=rng)
    records = []
    for a, b in itertools.combinations(range(3), 2):
        pair = sequence.seen_in([views[a], views[b]])
        xi, xj = sequence.tracks([views[a], views[b]], pair)
        ours = fundamental_matrix(solution.cameras, a, b)
        given = fundamental_matrix(sequence.cameras[list(views)], a, b)
        records.append({"pair": f"{views[a]},{views[b]}", "points": len(pair),
                        "six_point_F_px": float(np.median(_symmetric_epipolar_distance(ours, xi, xj))),
                        "robust_fit_F_px": float(np.median(_symmetric_epipolar_distance(
                            fundamental_matrix(fit.cameras, a, b), xi, xj))),
                        "given_cameras_F_px": float(np.median(
                            _symmetric_epipolar_distance(given, xi, xj)))})
    return pd.DataFrame.from_records(records)


def model_check(sequence, view, reference, trials=2000, rng=0) -> pd.DataFrame:
    """Relation (3) as a model check in one image (Sec. III-E): |residual| for the true
    correspondences of every six-point set ``reference + [p]``, and for the same model matched
    to random image corners.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=30, noise=0.0)
    >>> check = model_check(sequence, 0, [0, 1, 2, 3, 4], trials=20)
    >>> bool(check.loc[check.kind == "true", "residual"].max() < 1e-9)
    True
    """
    rng = np.random.default_rng(rng)
    reference = list(reference)
    seen = sequence.seen_in([view])
    corners = sequence.corners[view]
    records = []
    for p in seen:
        if p in reference:
            continue
        six = reference + [int(p)]
        model = space_invariants(sequence.points[six])
        true_image = corners[sequence.matches[six, view]]
        records.append({"kind": "true", "residual": abs(relation_residual(
            model, image_invariants(true_image)))})
    models = [space_invariants(sequence.points[reference + [int(p)]])
              for p in rng.choice([q for q in seen if q not in reference], trials)]
    for model in models:
        while True:
            try:
                image = image_invariants(corners[rng.choice(len(corners), 6, replace=False)])
                break
            except ValueError:
                continue
        records.append({"kind": "random", "residual": abs(relation_residual(model, image))})
    return pd.DataFrame.from_records(records)


def choose_sixth_point(sequence, views, reference) -> tuple[int, float]:
    """The sixth point for the cameras, chosen from the images alone: the candidate whose
    six-point solution reprojects all points seen in ``views`` best (median, px).

    Returns ``(point index, median reprojection error)``.  No 3-D ground truth is used.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=30, noise=0.0)
    >>> reference = choose_reference_points(sequence, (0, 1, 2), samples=50)
    >>> sixth, error = choose_sixth_point(sequence, (0, 1, 2), reference)
    >>> sixth not in reference, bool(error < 1e-6)
    (True, True)
    """
    reference = list(reference)
    tracks = sequence.tracks(views)
    best = (None, np.inf)
    for p in sequence.seen_in(views):
        if p in reference:
            continue
        try:
            solutions = solve_three_views(sequence.tracks(views, reference + [int(p)]))
        except ValueError:
            continue
        if solutions:
            error = _best_solution(solutions, tracks)[0]
            if error < best[1]:
                best = (int(p), float(error))
    return best


def simulated_sequence(n_points=200, noise=0.5, rng=0, distance=6.0):
    """A :class:`sixpoint.vgg.Sequence` of three random cameras and ``n_points`` points (exact
    3-D points and cameras, images with uniform +-``noise`` px), for running the real-data
    studies on data with a known truth.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=20)
    >>> sequence.cameras.shape, len(sequence.seen_in([0, 1, 2]))
    ((3, 3, 4), 20)
    """
    from ...simulation import random_problem
    from ...vgg import Sequence
    generator = np.random.default_rng(rng)
    problem = random_problem(rng=generator, n_points=n_points, n_views=3, distance=distance)
    views = problem.views + generator.uniform(-noise, noise, problem.views.shape)
    matches = np.tile(np.arange(n_points)[:, None], (1, 3))
    return Sequence("simulated", problem.cameras, list(views), matches, problem.points)


def best_reconstruction(sequence, views, solutions):
    """The solution whose cameras reconstruct all of ``sequence``'s tracks in ``views`` with the
    smallest median reprojection error: the choice among several with the real data.

    Examples
    --------
    >>> sequence = simulated_sequence(n_points=15, noise=0.0, rng=1)
    >>> six = sequence.tracks((0, 1, 2))[:, :6]
    >>> best = best_reconstruction(sequence, (0, 1, 2), solve_three_views(six))
    >>> bool(np.allclose(best.invariants, space_invariants(sequence.points[:6]), rtol=1e-6))
    True
    """
    return _best_solution(solutions, sequence.tracks(views))[1]


def table_seven_errors() -> pd.DataFrame:
    """The paper's own errors in Table VII: per set, the relative error of the computed
    invariants against the known ones (``|computed - known| / |known|``, as this project
    measures its Table VII analogue) and the angle between their homogeneous points (degrees,
    :func:`angle_error`).

    Examples
    --------
    >>> errors = table_seven_errors()
    >>> len(errors), round(float(errors["rel_error"].median()), 3)
    (7, 0.025)
    """
    table = load_paper_table(7)
    known = table[["known_alpha", "known_beta", "known_gamma"]].astype(float).to_numpy()
    computed = table[["computed_alpha", "computed_beta", "computed_gamma"]].astype(float).to_numpy()
    return pd.DataFrame({"set": table["set"],
                         "rel_error": np.linalg.norm(computed - known, axis=1)
                         / np.linalg.norm(known, axis=1),
                         "angle_deg": angle_error(known, computed),
                         "unique": table["computed_unique"].astype(bool)})
