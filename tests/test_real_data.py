"""The rules for the five reference points of the real-data study (no real data needed)."""

import numpy as np

from sixpoint.study import real_data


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
            assert score(np.r_[refined[:i], p, refined[i + 1:]]) <= score(refined)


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
