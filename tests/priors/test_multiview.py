"""Multi-view depths for the priors: tracks triangulated from all their views, outliers left out, and
the priors of a pair given their track's depth (hand-made three-camera cases)."""

import numpy as np
import torch

from sparis.geometry.camera import project
from sparis.geometry.pose_refine import Tracks
from sparis.priors.build import ViewPriors
from sparis.priors.multiview import MultiViewConfig, multiview_priors, triangulate_tracks

K1 = np.array([[500.0, 0, 320], [0, 500.0, 240], [0, 0, 1]])
K = np.stack([K1] * 4)


def _camera(x):
    c2w = np.eye(4)
    c2w[0, 3] = x
    return c2w


C2W = np.stack([_camera(x) for x in (0.0, 0.3, -0.3, 0.6)])  # cameras along x, looking along z
POINTS = np.array([[0.2, 0.1, 4.0], [-0.5, 0.3, 3.0]])


def _pixel(view, X):
    uv, _ = project(torch.as_tensor(K[view]), torch.as_tensor(C2W[view]), torch.as_tensor(X))
    return uv.numpy().reshape((*np.shape(X)[:-1], 2))


def _tracks(outlier_px=0.0, views=(1, 2)):
    """Both points centred in view 0 and seen by ``views``; the last view's observation of point 1 is
    off by ``outlier_px`` pixels."""
    observed = np.stack([_pixel(v, X) for X in POINTS for v in views])
    observed[-1, 0] += outlier_px
    return Tracks(
        centre=torch.tensor([0, 0]),
        pixel=torch.as_tensor(_pixel(0, POINTS).astype(np.float32)).double(),  # a matcher's float32
        depth=torch.tensor([4.0, 3.0], dtype=torch.float64),
        point=torch.tensor([0] * len(views) + [1] * len(views)),
        view=torch.tensor(list(views) * 2),
        observed=torch.as_tensor(observed),
    )


def test_tracks_give_their_points_and_an_outlier_is_found_where_the_views_can_tell():
    cams = [0, 1, 2, 3]
    points = triangulate_tracks(_tracks(), cams, K, C2W, MultiViewConfig())
    np.testing.assert_allclose(points.point, POINTS, atol=1e-4)
    assert points.views.tolist() == [3, 3]
    # widest angle of point 0: between the rays from x = 0.3 and x = -0.3 to (0.2, 0.1, 4)
    a, b = C2W[1, :3, 3] - POINTS[0], C2W[2, :3, 3] - POINTS[0]
    widest = np.degrees(np.arccos(a @ b / np.linalg.norm(a) / np.linalg.norm(b)))
    assert abs(points.angle_deg[0] - widest) < 1e-6
    # three views, one 20 px off: two views agree, under the minimum of three, so the track goes; with
    # two enough, the centre and its agreeing view fix the point (a least-squares fit over all three
    # would leave the centre worst, 6.6 px, and keep the wrong match)
    points = triangulate_tracks(_tracks(20.0), cams, K, C2W, MultiViewConfig())
    assert len(points.point) == 1
    np.testing.assert_allclose(points.point[0], POINTS[0], atol=1e-4)
    points = triangulate_tracks(_tracks(20.0), cams, K, C2W, MultiViewConfig(min_views=2))
    np.testing.assert_allclose(points.point, POINTS, atol=1e-4)
    assert points.views.tolist() == [3, 2]
    # four views, one 20 px off: the other three agree and fix the point
    points = triangulate_tracks(_tracks(20.0, (1, 2, 3)), cams, K, C2W, MultiViewConfig())
    np.testing.assert_allclose(points.point, POINTS, atol=1e-4)
    assert points.views.tolist() == [4, 3]


def _priors(depth, depth_src):
    px, px_src = _pixel(0, POINTS), _pixel(1, POINTS)
    f = np.float32
    n = len(POINTS)
    return ViewPriors(
        0, 1, True, 0.0, px.astype(f), px_src.astype(f), np.asarray(depth, f), np.asarray(depth_src, f),
        np.ones(n, f), np.ones(n, f), np.full(n, 3.0, f),
    )  # fmt: skip


def test_priors_take_their_tracks_depth_and_inconsistent_ones_go():
    points = triangulate_tracks(_tracks(), [0, 1, 2, 3], K, C2W, MultiViewConfig())
    # the two-view depths were 10 cm off; the track's point lies on both pixels' rays
    prior = _priors([4.1, 3.1], [4.1, 3.1])
    prior.pixel[:] = points.pixel  # the exact keypoint coordinates of view 0 (the pair's a-side)
    out, counts = multiview_priors([prior], points, K, C2W, MultiViewConfig())
    np.testing.assert_allclose(out[0].depth, POINTS[:, 2], rtol=1e-5)
    np.testing.assert_allclose(out[0].depth_src, POINTS[:, 2], rtol=1e-5)  # z in view 1 (shifted in x)
    assert counts == {"multiview": 2, "dropped": 0}
    assert (out[0].angle_deg > 3.0).all()  # the track's wider angle
    # a prior whose source pixel is not the track's (its own match was wrong) goes
    bad = _priors([4.1, 3.1], [4.1, 3.1])
    bad.pixel[:] = points.pixel
    bad.pixel_src[1, 0] += 15.0
    out, counts = multiview_priors([bad], points, K, C2W, MultiViewConfig())
    assert len(out[0].depth) == 1 and counts == {"multiview": 1, "dropped": 1}
    # a prior without a track keeps its two-view depth
    alone = _priors([4.1, 3.1], [4.1, 3.1])
    alone.pixel[:] = points.pixel + 0.25
    out, counts = multiview_priors([alone], points, K, C2W, MultiViewConfig())
    np.testing.assert_allclose(out[0].depth, [4.1, 3.1], rtol=1e-6)
    assert counts == {"multiview": 0, "dropped": 0}
