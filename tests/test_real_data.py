"""The rules for the five reference points of the real-data study (no real data needed)."""

import numpy as np

from sixpoint.study.real import real_data


def test_refined_search_ends_at_a_local_optimum_of_the_conditioning():
    """Refining by swaps never lowers the sampled conditioning, and no single swap of the
    result raises it."""
    sequence = real_data.simulated_sequence(n_points=25)
    views = (0, 1, 2)
    seen = sequence.seen_in(views)

    def score(subset):
        return real_data.conditioning(sequence.points[subset], sequence.tracks(views, subset))

    sampled = real_data.choose_reference_points(sequence, views, samples=20)
    refined = real_data.choose_reference_points(sequence, views, samples=20, refine=True)
    assert len(set(refined.tolist())) == 5 and set(refined.tolist()) <= set(seen.tolist())
    assert score(refined) >= score(sampled)
    for i in range(5):
        for p in set(seen.tolist()) - set(refined.tolist()):
            assert score(np.r_[refined[:i], p, refined[i + 1:]]) <= score(refined) * (1 + 1e-9)


def test_search_returns_the_ordered_subset_it_scored():
    """The conditioning depends on the order (the first four points are the image basis): the
    reference returned is the best of the samples in the order it was scored, not re-sorted."""
    sequence = real_data.simulated_sequence(n_points=25)
    views = (0, 1, 2)
    seen = sequence.seen_in(views)
    generator = np.random.default_rng(5)
    samples = [generator.choice(seen, 5, replace=False) for _ in range(40)]
    scores = [real_data.conditioning(sequence.points[s], sequence.tracks(views, s))
              for s in samples]
    reference = real_data.choose_reference_points(sequence, views, samples=40, rng=5)
    assert reference.tolist() == samples[int(np.argmax(scores))].tolist()


def test_order_enters_the_conditioning():
    sequence = real_data.simulated_sequence(n_points=25)
    views = (0, 1, 2)
    reference = real_data.choose_reference_points(sequence, views, samples=40)
    rotations = [np.roll(reference, k) for k in range(5)]
    values = {round(real_data.conditioning(sequence.points[r], sequence.tracks(views, r)), 12)
              for r in rotations}
    assert len(values) > 1


def test_conditioning_is_the_documented_determinants():
    """The batch conditioning against the definition written out with the library's
    normalising similarity: the smallest |det| of the unit-row normalised 4-point subsets in
    3-D and 3-point subsets of image points 1-4 in every view."""
    import itertools

    import pytest

    from sixpoint.collineations import normalizing_similarity
    from sixpoint.simulation import random_problem

    def unit_rows(points):
        homogeneous = np.c_[points, np.ones(len(points))]
        normal = homogeneous @ normalizing_similarity(homogeneous).T
        return normal / np.linalg.norm(normal, axis=1, keepdims=True)

    for seed in range(5):
        problem = random_problem(rng=seed)
        X, images = problem.points[:5], problem.views[:, :5]
        space = unit_rows(X)
        values = [abs(np.linalg.det(space[list(q)])) for q in itertools.combinations(range(5), 4)]
        for image in images:
            plane = unit_rows(image[:4])
            values += [abs(np.linalg.det(plane[list(t)]))
                       for t in itertools.combinations(range(4), 3)]
        assert real_data.conditioning(X, images) == pytest.approx(min(values), rel=1e-12)
    with pytest.raises(real_data.DegenerateConfigurationError):
        real_data.conditioning(np.zeros((5, 3)), images)


def test_refining_ignores_gains_below_rounding(monkeypatch):
    """A move whose gain is rounding (here 1e-12 relative, as reordering the points of the
    minimising determinant gives) is not taken, so the result does not depend on the machine:
    with every better basis capped a hair above the sampled one, refining keeps the sample."""
    sequence = real_data.simulated_sequence(n_points=25)
    views = (0, 1, 2)
    sampled = real_data.choose_reference_points(sequence, views, samples=20)
    assert (real_data.choose_reference_points(sequence, views, samples=20, refine=True).tolist()
            != sampled.tolist())                            # there are better bases
    batch = real_data._conditioning_batch
    best = batch(sequence.points[sampled][None],
                 real_data._tracks_batch(sequence, views, sampled[None]))[0]
    monkeypatch.setattr(real_data, "_conditioning_batch",
                        lambda *a: np.minimum(batch(*a), best * (1 + 1e-12)))
    refined = real_data.choose_reference_points(sequence, views, samples=20, refine=True)
    assert refined.tolist() == sampled.tolist()
