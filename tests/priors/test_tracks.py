"""Star tracks from pair matches: grouping by the centre view's keypoint, and the initial depth."""

import numpy as np
import pytest

from sparis.priors.build import PairMatches
from sparis.priors.tracks import star_tracks

K = np.array([[100.0, 0, 50], [0, 100, 50], [0, 0, 1]])


def _pose(x):
    c2w = np.eye(4)
    c2w[0, 3] = x
    return c2w


def _pm(a, b, xy_a, xy_b):
    xy_a, xy_b = np.asarray(xy_a, np.float32), np.asarray(xy_b, np.float32)
    n = len(xy_a)
    return PairMatches(a, b, xy_a, xy_b, np.ones(n, np.float32), np.ones(n, np.float32), n)


def test_a_keypoint_matched_in_two_pairs_is_one_track_with_its_depth():
    # three cameras on the x axis 0.5 m apart, looking down +z; a point 2 m ahead of camera 0's centre
    # pixel (50, 50) appears at x = 50 - 100 * 0.5 / 2 = 25 in camera 1 and 0 in camera 2
    c2w = np.stack([_pose(0.0), _pose(0.5), _pose(1.0)])
    K3 = np.stack([K] * 3)
    matches = [
        _pm(0, 1, [[50, 50], [80, 50]], [[25, 50], [55, 50]]),  # (80, 50): a second point, seen twice
        _pm(0, 2, [[50, 50]], [[0, 50]]),
        _pm(1, 2, [[25, 50]], [[0, 50]]),  # centre 1: another track of the first point
    ]
    tracks = star_tracks(matches, [0, 1, 2], K3, c2w, max_tracks=10)
    assert len(tracks.centre) == 3  # (0: 50,50) seen by 3 views, (0: 80,50) and (1: 25,50) by 2
    first = int(np.flatnonzero((tracks.centre.numpy() == 0) & (tracks.pixel[:, 0].numpy() == 50))[0])
    assert tracks.depth[first].item() == pytest.approx(2.0)
    obs = tracks.point.numpy() == first
    assert sorted(tracks.view[obs].tolist()) == [1, 2]
    assert tracks.observed[obs].tolist() == [[25.0, 50.0], [0.0, 50.0]]
    # three views at least: only the first point's track is left; at most one track: the most seen
    assert len(star_tracks(matches, [0, 1, 2], K3, c2w, max_tracks=10, min_views=3).centre) == 1
    one = star_tracks(matches, [0, 1, 2], K3, c2w, max_tracks=1)
    assert len(one.centre) == 1 and len(one.point) == 2


def test_views_outside_the_selection_and_empty_input_give_no_tracks():
    c2w = np.stack([_pose(0.0), _pose(0.5)])
    matches = [_pm(0, 1, [[50, 50]], [[25, 50]])]
    assert len(star_tracks(matches, [0], np.stack([K] * 2), c2w, 10).centre) == 0
    assert len(star_tracks([], [0, 1], np.stack([K] * 2), c2w, 10).point) == 0


def test_group_median_hand_worked():
    from sparis.priors.tracks import _group_median

    out = _group_median(np.array([2, 0, 2, 2, 0, 3]), np.array([5.0, 1, 3, 4, 2, 7]), 5)
    assert np.allclose(out, [1.5, np.nan, 4.0, 7.0, np.nan], equal_nan=True)
