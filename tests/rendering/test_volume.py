import math

import pytest
import torch

from sparis.rendering.volume import (
    composite_weights,
    composite_weights_loop,
    laplace_density,
    ray_box,
    sample_pdf,
    stratified,
)


def test_laplace_density_hand_worked():
    beta = torch.tensor(0.1)
    # On the surface: half the maximum density; deep in matter: 1 / beta; far in free space: ~0.
    assert laplace_density(torch.tensor(0.0), beta).item() == pytest.approx(5.0)
    assert laplace_density(torch.tensor(-10.0), beta).item() == pytest.approx(10.0)
    assert laplace_density(torch.tensor(0.2), beta).item() == pytest.approx(0.5 * math.exp(-2) / 0.1)
    assert laplace_density(torch.tensor(5.0), beta).item() == pytest.approx(0.0, abs=1e-12)


def test_weights_match_the_loop_reference():
    torch.manual_seed(0)
    density = torch.rand(5, 9, dtype=torch.float64) * 4
    t = torch.sort(torch.rand(5, 9, dtype=torch.float64) * 3, -1).values
    far = t[:, -1] + 0.3
    assert torch.allclose(composite_weights(density, t, far), composite_weights_loop(density, t, far))
    assert torch.allclose(composite_weights(density, t), composite_weights_loop(density, t))


def test_opaque_wall_takes_all_weight_at_its_depth():
    t = torch.linspace(0, 2, 201)[None]
    sdf = 1.0 - t  # a wall at distance 1, matter behind it
    w = composite_weights(laplace_density(sdf, torch.tensor(0.01)), t)
    depth = (w * t).sum() / w.sum()
    assert w.sum().item() == pytest.approx(1.0, abs=1e-3)
    assert depth.item() == pytest.approx(1.0, abs=0.02)


def test_ray_box_hand_worked():
    near, far = ray_box(
        torch.tensor([[0.0, 0.0, 0.0], [-3.0, 0.0, 0.0]]),
        torch.tensor([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]),
        2.0,
    )
    assert near.tolist() == [0.0, 1.0] and far.tolist() == [2.0, 5.0]


def test_stratified_and_pdf_sampling_stay_in_range():
    near, far = torch.tensor([0.5, 1.0]), torch.tensor([1.5, 3.0])
    t = stratified(near, far, 8, perturb=True)
    assert (t >= near[:, None]).all() and (t <= far[:, None]).all()
    bins = torch.linspace(0, 1, 11).expand(2, 11)
    weights = torch.zeros(2, 10)
    weights[:, 7] = 1.0  # all mass in [0.7, 0.8)
    s = sample_pdf(bins, weights, 64, perturb=False)
    assert ((s >= 0.7) & (s <= 0.8)).float().mean() > 0.9
