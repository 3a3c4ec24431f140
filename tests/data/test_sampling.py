import numpy as np
import pytest

from sparis.data.sampling import SamplingConfig, pose_distance, sample_views
from sparis.data.toy.render import render_view
from sparis.data.toy.scene import make_room


def room_inputs(seed, views=30):
    scene = make_room(seed=seed, views=views, width=64, height=48)
    depth = np.stack([render_view(scene, v).depth for v in range(views)])
    return np.repeat(scene.K[None], views, 0), scene.c2w, 64, 48, depth


def test_all_and_uniform():
    K, c2w, w, h, depth = room_inputs(0, views=12)
    sel, _, _, overlap = sample_views(K, c2w, w, h, SamplingConfig(), depth)
    assert sel.tolist() == list(range(12)) and overlap.shape == (12, 12)
    assert np.allclose(np.diag(overlap), 1.0)
    sel, *_ = sample_views(K, c2w, w, h, SamplingConfig(method="uniform", views=4), depth)
    assert sel.tolist() == [0, 4, 7, 11]
    with pytest.raises(ValueError, match="asked for 20"):
        sample_views(K, c2w, w, h, SamplingConfig(method="uniform", views=20), depth)


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("k", [8, 15])
def test_coverage_leaves_no_view_without_an_overlapping_partner(seed, k):
    K, c2w, w, h, depth = room_inputs(seed)
    config = SamplingConfig(method="coverage", views=k)
    sel, _, partner, overlap = sample_views(K, c2w, w, h, config, depth)
    assert len(sel) == k and len(set(sel.tolist())) == k
    sym = np.minimum(overlap, overlap.T)
    for i, p in zip(sel, partner, strict=True):
        assert p in sel and p != i
        assert sym[i, p] >= config.min_overlap
    # It spreads out: every view of the walk is nearer (in pose) to a chosen view than it is to the
    # nearest of the same number of consecutive views.
    dist = pose_distance(c2w)
    assert dist[:, sel].min(1).mean() < dist[:, :k].min(1).mean()
