"""Depth accuracy against hand-worked values."""

import numpy as np
import pytest

from sparis.metrics.depth import accuracy, accuracy_by, depth_at, depth_errors, sample_accuracy


def test_depth_at_takes_the_nearest_pixel_and_zero_outside():
    depth = np.arange(12, dtype=np.float32).reshape(3, 4)  # row r, column c holds 4 r + c
    pixel = np.array([[0.0, 0.0], [2.6, 1.4], [3.0, 2.0], [4.0, 0.0], [-0.6, 1.0]])
    assert depth_at(pixel, depth).tolist() == [0.0, 7.0, 11.0, 0.0, 0.0]


def test_errors_skip_holes_and_accuracy_counts_the_thresholds():
    pred = np.array([1.02, 2.2, 3.0, 5.0, np.nan])
    gt = np.array([1.0, 2.0, 0.0, 4.0, 1.0])  # a hole (0) and a NaN prediction are not counted
    abs_err, rel_err = depth_errors(pred, gt)
    assert abs_err == pytest.approx([0.02, 0.2, 1.0])
    assert rel_err == pytest.approx([0.02, 0.1, 0.25])
    acc = accuracy(abs_err, rel_err)
    assert acc["count"] == 3 and acc["median_m"] == pytest.approx(0.2)
    assert acc["within_5cm"] == acc["within_5pct"] == round(1 / 3, 4)  # 1.02 (2 cm, 2 %) only
    assert accuracy(np.zeros(0), np.zeros(0)) == {**dict.fromkeys(acc), "count": 0}


def test_sample_accuracy_pools_views_and_leaves_out_views_without_a_map():
    depth = {0: np.full((2, 2), 2.0), 1: np.full((2, 2), 1.0)}
    samples = {
        0: (np.array([[0.0, 0.0], [1.0, 1.0]]), np.array([2.0, 2.1])),  # errors 0 and 10 cm
        1: (np.array([[1.0, 0.0]]), np.array([1.01])),  # 1 cm
        2: (np.array([[0.0, 0.0]]), np.array([9.0])),  # no map: left out
    }
    per_view, pooled = sample_accuracy(samples, depth)
    assert set(per_view) == {0, 1}
    assert per_view[0]["within_5cm"] == 0.5 and per_view[1]["median_m"] == pytest.approx(0.01)
    assert pooled["count"] == 3 and pooled["median_m"] == pytest.approx(0.01)


def test_accuracy_by_splits_the_pooled_samples_by_their_value_bins():
    # view 0: errors 0 cm (value 1), 10 cm (value 5) and a hole (value 1: left out); view 1: 1 cm
    # (value 3); view 2 has no map. Bins [0, 2), [2, 10): one sample at 0 cm, then 10 and 1 cm.
    depth = {0: np.array([[2.0, 2.0], [0.0, 2.0]]), 1: np.full((2, 2), 1.0)}
    samples = {
        0: (np.array([[0.0, 0.0], [1.0, 1.0], [0.0, 1.0]]), np.array([2.0, 2.1, 3.0])),
        1: (np.array([[1.0, 0.0]]), np.array([1.01])),
        2: (np.array([[0.0, 0.0]]), np.array([9.0])),
    }
    values = {0: np.array([1.0, 5.0, 1.0]), 1: np.array([3.0]), 2: np.array([1.0])}
    low, high = accuracy_by(samples, depth, values, (0.0, 2.0, 10.0))
    assert (low["from"], low["to"], low["count"], low["median_m"]) == (0.0, 2.0, 1, 0.0)
    assert high["count"] == 2 and high["within_5cm"] == 0.5 and high["p90_m"] == pytest.approx(0.091)
