import math

import numpy as np
import pytest

from sparis.priors.build import PriorConfig, ViewPriors, expected_depth_error, weigh_by_depth_error

K = np.tile(np.array([[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]]), (2, 1, 1))
B = 0.2  # view 1 sits 0.2 m right of view 0, both looking along +z


def _priors(depths):
    z = np.asarray(depths, np.float32)
    n = len(z)
    return ViewPriors(
        view=0,
        source=1,
        passed=True,
        score=0.01,
        pixel=np.tile(np.float32([320.0, 240.0]), (n, 1)),
        pixel_src=np.stack([320.0 - 500.0 * B / z, np.full(n, 240.0)], 1).astype(np.float32),
        depth=z,
        depth_src=z,
        certainty=np.ones(n, np.float32),
        weight=np.ones(n, np.float32),
        angle_deg=np.degrees(np.arctan(B / z)).astype(np.float32),
    )


def _c2w():
    c2w = np.tile(np.eye(4), (2, 1, 1))
    c2w[1, 0, 3] = B
    return c2w


def test_expected_depth_error_hand_worked():
    # a point at depth z straight ahead of view 0: (z^2 + b^2) / (f z b) per pixel of noise
    err = expected_depth_error(_priors([2.0, 4.0]), K, _c2w(), 1.0)
    assert err == pytest.approx([4.04 / 200.0, 16.04 / 400.0], rel=1e-5)
    assert expected_depth_error(_priors([2.0]), K, _c2w(), 0.5)[0] == pytest.approx(4.04 / 400.0, rel=1e-5)


def test_priors_whose_expected_error_passes_the_cap_go():
    # 2 % expected at 2 m, 4 % at 4 m: a 3 % cap keeps the first only; None keeps both
    config = PriorConfig(max_depth_error=0.03, depth_error_scale=None)
    kept, dropped = weigh_by_depth_error([_priors([2.0, 4.0])], K, _c2w(), config)
    assert dropped == 1 and kept[0].depth.tolist() == [2.0]
    assert math.isclose(kept[0].angle_deg[0], math.degrees(math.atan(B / 2.0)), rel_tol=1e-6)
    assert kept[0].certainty.tolist() == [1.0]
    config = PriorConfig(max_depth_error=None, depth_error_scale=None)
    same, none = weigh_by_depth_error([_priors([2.0, 4.0])], K, _c2w(), config)
    assert none == 0 and len(same[0].depth) == 2 and same[0].certainty.tolist() == [1.0, 1.0]


def test_certainty_falls_with_the_expected_error_squared_above_the_scale():
    # expected errors 0.58 % (0.5 m), 2.02 % (2 m), 4.01 % (4 m); scale 1 %: 1, (1 / 2.02)^2, (1 / 4.01)^2
    config = PriorConfig(max_depth_error=None, depth_error_scale=0.01)
    (out,), dropped = weigh_by_depth_error([_priors([0.5, 2.0, 4.0])], K, _c2w(), config)
    assert dropped == 0 and len(out.depth) == 3
    expected = [1.0, (0.01 / (4.04 / 200.0)) ** 2, (0.01 / (16.04 / 400.0)) ** 2]
    assert out.certainty == pytest.approx(expected, rel=1e-4)
