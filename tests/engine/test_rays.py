import numpy as np
import torch

from sparis.engine.rays import RaySampler
from sparis.models.batch import Group, Key
from sparis.priors.planes import PlanePriors


def test_a_view_whose_plane_priors_are_all_gone_samples_colour_only():
    # a view can keep a PlanePriors record with no cells left (every region dropped by the later
    # checks): the sampler must draw its colour rays and no plane rays, not fail on an empty range
    H, W = 6, 8
    K = torch.tensor([[10.0, 0, 4], [0, 10.0, 3], [0, 0, 1]]).expand(1, 3, 3).clone()
    images = {0: torch.rand(H, W, 3, generator=torch.Generator().manual_seed(0))}
    planes = {0: PlanePriors.empty()}
    sampler = RaySampler(
        [0], images, None, {}, planes, {}, K, torch.eye(4)[None], torch.eye(4), np.random.default_rng(1)
    )
    batch = sampler.sample(16, 8, 8)
    assert batch.groups[Group.RGB].dirs.shape == (16, 3)
    assert Group.PLANE not in batch.groups and Key.PLANE_DEPTH not in batch.data
