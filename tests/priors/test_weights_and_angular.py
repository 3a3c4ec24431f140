import itertools
import math

import numpy as np
import pytest
import torch

from sparis.priors.angular import angular_score, choose_source
from sparis.priors.weights import epipolar_weight

D = torch.float64


def line_pair(offset_px: float):
    """F for a pure x-translation (epipolar lines are rows) and a match ``offset_px`` off its line."""
    K = torch.tensor([[500.0, 0, 320], [0, 500.0, 240], [0, 0, 1]], dtype=D)
    E = torch.tensor([[0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]], dtype=D)
    F = torch.linalg.inv(K).T @ E @ torch.linalg.inv(K)
    return F, torch.tensor([[100.0, 200.0]], dtype=D), torch.tensor([[50.0, 200.0 + offset_px]], dtype=D)


def test_paper_weight_is_a_quarter_at_zero_and_hand_worked():
    F, a, b = line_pair(0.0)
    assert epipolar_weight(F, a, b, "paper").item() == pytest.approx(0.25)
    # Offset 3 px: Sampson = 9 / 2 = 4.5 px^2 -> 0.5 (1 - sigmoid(0.45)).
    F, a, b = line_pair(3.0)
    expected = 0.5 * (1 - 1 / (1 + math.exp(-0.45)))
    assert epipolar_weight(F, a, b, "paper", gamma=0.1).item() == pytest.approx(expected)


def test_code_weight_is_one_at_zero_and_hand_worked():
    F, a, b = line_pair(0.0)
    assert epipolar_weight(F, a, b, "code").item() == pytest.approx(1.0)
    F, a, b = line_pair(10.0)  # symmetric distance 10 px -> 2 (1 - sigmoid(1))
    assert epipolar_weight(F, a, b, "code").item() == pytest.approx(2 * (1 - 1 / (1 + math.exp(-1.0))))


@pytest.mark.parametrize("variant", ["paper", "code"])
def test_weights_decrease_with_distance(variant):
    # Strictly decreasing while the sigmoid is not saturated (the paper's squared distance saturates
    # it beyond ~10 px at gamma = 0.1), never increasing after.
    ws = [epipolar_weight(*line_pair(d), variant).item() for d in np.linspace(0, 8, 9)]
    assert all(x > y for x, y in itertools.pairwise(ws))
    far = [epipolar_weight(*line_pair(d), variant).item() for d in np.linspace(8, 60, 14)]
    assert all(x >= y >= 0 for x, y in itertools.pairwise(far))
    with pytest.raises(ValueError):
        epipolar_weight(*line_pair(0.0), "other")


def test_angular_score_hand_worked():
    theta = math.radians(10)
    ref = torch.tensor([[0.0, 0.0, 1.0]] * 3, dtype=D)
    src = torch.tensor([[0.0, math.sin(theta), math.cos(theta)]] * 3, dtype=D)
    c = torch.tensor([1.0, 0.5, 0.2], dtype=D)
    assert angular_score(ref, src, c).item() == pytest.approx(1 - math.cos(theta))
    # Certainty weights the mean direction: a zero-certainty outlier does not move it.
    src2 = torch.cat([src, torch.tensor([[1.0, 0.0, 0.0]], dtype=D)])
    ref2 = torch.cat([ref, torch.tensor([[0.0, 0.0, 1.0]], dtype=D)])
    assert angular_score(ref2, src2, torch.cat([c, torch.zeros(1, dtype=D)])).item() == pytest.approx(
        1 - math.cos(theta)
    )


def test_choose_source_filters_then_counts_then_falls_back():
    assert choose_source({1: 0.01, 2: 0.0001, 3: 0.02}, {1: 100, 2: 900, 3: 50}, eps=0.001) == (1, True)
    assert choose_source({1: 0.0001, 2: 0.0002}, {1: 10, 2: 30}, eps=0.001) == (2, False)
    assert choose_source({1: 0.5, 2: 0.5}, {1: 30, 2: 30}, eps=0.001) == (1, True)  # ties: lower index
