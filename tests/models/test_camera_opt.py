import math

import numpy as np
import pytest
import torch

from sparis.engine.rays import RaySampler
from sparis.models.batch import Group, Key
from sparis.models.camera_opt import CameraCorrections, CameraOptConfig


def _cams(views=(0, 1, 2), num=4, **kw):
    return CameraCorrections(num, list(views), CameraOptConfig(lr=0.01, **kw))


def test_zero_corrections_keep_the_pose_and_a_unit_is_one_sigma():
    cams = _cams(sigma_rot_deg=0.5, sigma_t_m=0.01)
    c2w = torch.eye(4)
    c2w[:3, 3] = torch.tensor([1.0, 2.0, 3.0])
    assert torch.equal(cams.pose(c2w, 1), c2w)
    with torch.no_grad():
        cams.params[1] = torch.tensor([0.0, 0.0, 2.0, 1.0, 0.0, -3.0])
    pose = cams.pose(c2w, 1)
    # two units about z: a 1 degree turn (world frame, about the centre); the centre moves 1 cm in x, -3 in z
    angle = math.degrees(math.atan2(float(pose[1, 0]), float(pose[0, 0])))
    assert angle == pytest.approx(1.0, abs=1e-4)
    assert pose[:3, 3].tolist() == pytest.approx([1.01, 2.0, 2.97], abs=1e-6)
    assert torch.allclose(cams.rotation(1), pose[:3, :3], atol=1e-6)  # c2w's rotation was the identity
    summary = cams.summary()
    assert summary["views"] == [0, 1, 2]
    assert summary["rotation_deg"] == pytest.approx([0.0, 1.0, 0.0], abs=1e-4)
    assert summary["translation_cm"] == pytest.approx([0.0, math.sqrt(10), 0.0], abs=1e-3)
    assert summary["corrections"][1][3] == pytest.approx(0.01)


def test_constrain_takes_out_the_mean_of_the_learned_views_and_bounds_each_unit():
    cams = _cams(views=(0, 1, 2), num=4, max_sigmas=3.0)
    with torch.no_grad():
        cams.params[:3] = torch.tensor([[3.0] * 6, [0.0] * 6, [-6.0] * 6])  # mean -1 per component
        cams.params[3] = 7.0  # not learned: only bounded
    cams.constrain()
    assert cams.params[:3, 0].tolist() == [3.0, 1.0, -3.0]  # 4 -> bounded to 3; 1; -5 -> -3
    assert cams.params[3].tolist() == [3.0] * 6


def _sampler(cams):
    H, W = 6, 8
    K = torch.tensor([[10.0, 0, 4], [0, 10.0, 3], [0, 0, 1]]).expand(2, 3, 3).clone()
    c2w = torch.eye(4).expand(2, 4, 4).clone()
    c2w[1, 0, 3] = 0.5
    images = {v: torch.rand(H, W, 3, generator=torch.Generator().manual_seed(v)) for v in (0, 1)}
    normals = {v: torch.tensor([0.0, 0.0, -1.0]).expand(H, W, 3).clone() for v in (0, 1)}
    return RaySampler(
        [0, 1], images, normals, {}, {}, {}, K, c2w, torch.eye(4), np.random.default_rng(3), cams
    )


def test_the_sampler_follows_the_corrected_poses_differentiably():
    plain = _sampler(None).sample(16, 0, 0)
    cams = CameraCorrections(2, [0, 1], CameraOptConfig(lr=0.01))
    same = _sampler(cams).sample(16, 0, 0)  # zero corrections: the same rays (same random stream)
    assert torch.allclose(same.groups[Group.RGB].dirs, plain.groups[Group.RGB].dirs)
    with torch.no_grad():
        cams.params[:] = torch.tensor([0.0, 2.0, 0.0, 1.0, 0.0, 0.0])  # 1 deg about y, 1 cm along x
    batch = _sampler(cams).sample(16, 0, 0)
    rgb = batch.groups[Group.RGB]
    assert torch.allclose(
        rgb.origins - plain.groups[Group.RGB].origins, torch.tensor([0.01, 0, 0]), atol=1e-6
    )
    # directions and the world-frame normals turn by the correction's rotation
    turn = cams.rotation(0).detach()
    assert torch.allclose(rgb.dirs, plain.groups[Group.RGB].dirs @ turn.T, atol=1e-6)
    assert torch.allclose(batch[Key.NORMAL], plain[Key.NORMAL] @ turn.T, atol=1e-6)
    # a loss on the rays reaches every component of the sampled view's correction, and only its
    (rgb.origins.sum() + rgb.dirs[:, 0].sum()).backward()
    view = int(rgb.image_ids[0])
    grad = cams.params.grad
    assert torch.isfinite(grad).all() and (grad[view].abs() > 0).sum() >= 4
    assert (grad[1 - view] == 0).all()


@pytest.mark.parametrize("through_priors", [False, True])
def test_prior_rays_move_the_corrections_only_when_asked(through_priors):
    cams = CameraCorrections(2, [0, 1], CameraOptConfig(lr=0.01, through_priors=through_priors))
    sampler = _sampler(cams)
    assert sampler._pose(0).requires_grad  # the colour rays' pose always learns
    # the priors were triangulated with these poses: by default their losses do not pull on them
    assert sampler._pose(0, prior=True).requires_grad == through_priors
    normals = torch.tensor([[0.0, 0.0, 1.0]])
    assert sampler._world_normals(0, normals, prior=True).requires_grad == through_priors
