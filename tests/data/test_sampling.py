import numpy as np
import pytest

from sparis.data.sampling import SamplingConfig, pose_distance, sample_views
from sparis.data.toy.render import render_view
from sparis.data.toy.scene import make_room
from sparis.errors import SparisError
from sparis.pipeline.views import check_overlap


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


def _looking(direction: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """A c2w (OpenCV axes: +z forward) at ``centre`` looking along ``direction`` (horizontal)."""
    z = direction / np.linalg.norm(direction)
    x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    c2w = np.eye(4)
    c2w[:3, :3] = np.stack([x, np.cross(z, x), z], 1)
    c2w[:3, 3] = centre
    return c2w


def test_views_that_see_nothing_in_common_are_refused_as_no_overlap():
    K = np.repeat(np.array([[50.0, 0, 32], [0, 50.0, 24], [0, 0, 1]])[None], 2, 0)
    apart = np.stack(
        [_looking(np.array([0, 0, 1.0]), np.zeros(3)), _looking(np.array([0, 0, -1.0]), np.zeros(3))]
    )
    *_, overlap = sample_views(K, apart, 64, 48, SamplingConfig())
    with pytest.raises(SparisError) as err:
        check_overlap(overlap, np.arange(2))
    assert err.value.code == "no_overlap" and err.value.field == "poses"
    # a quarter turn apart, 58 deg fields of view: still nothing in common; 30 deg apart: they overlap
    side = np.stack([apart[0], _looking(np.array([1.0, 0, 0]), np.zeros(3))])
    with pytest.raises(SparisError):
        check_overlap(sample_views(K, side, 64, 48, SamplingConfig())[3], np.arange(2))
    near = np.stack([apart[0], _looking(np.array([0.5, 0, 0.866]), np.zeros(3))])
    check_overlap(sample_views(K, near, 64, 48, SamplingConfig())[3], np.arange(2))
    # only the selected views count: two overlapping views among unrelated ones pass
    overlap = np.eye(4)
    overlap[1, 3] = overlap[3, 1] = 0.4
    check_overlap(overlap, np.array([1, 3]))
    with pytest.raises(SparisError):
        check_overlap(overlap, np.array([0, 1, 2]))
