"""GT-free metrics against hand-worked values."""

from __future__ import annotations

import math

import numpy as np

from sparis.metrics.rendered import depth_agreement, psnr


def test_psnr_of_a_uniform_error_of_a_tenth_is_20_db():
    target = np.full((10, 3), 0.5)
    assert math.isclose(psnr(target + 0.1, target), 20.0, abs_tol=1e-9)
    assert psnr(target, target) == math.inf


def test_depth_agreement_is_a_weighted_median_and_fraction():
    prior = np.array([1.0, 2.0, 4.0, 5.0])
    rendered = np.array([1.01, 2.2, 4.0, np.nan])  # rel. errors 0.01, 0.1, 0, (unusable)
    out = depth_agreement(rendered, prior, np.array([1.0, 3.0, 1.0, 1.0]), tolerance=0.05)
    # sorted errors 0 (w 1), 0.01 (w 1), 0.1 (w 3): half the weight (2.5) is reached at 0.1
    assert out == {"median_rel_error": 0.1, "within": 0.4, "count": 3}
    none = depth_agreement(np.array([1.0]), np.array([1.0]), np.array([0.0]), 0.05)
    assert none["count"] == 0 and none["within"] is None
