"""The loss terms against hand-worked values, and NaN-safety in value and gradient."""

import torch

from sparis.models.losses import reprojection_loss

# a camera at the origin looking down +z (OpenCV axes), f = 100 px, principal point (50, 40)
K = torch.tensor([[100.0, 0.0, 50.0], [0.0, 100.0, 40.0], [0.0, 0.0, 1.0]])
C2W = torch.eye(4)


def test_reprojection_loss_hand_worked():
    # (0.1, 0, 2) projects to (55, 40); the target (52, 44) is 3 px right and 4 px up: L2 5, L1 7
    points = torch.tensor([[0.1, 0.0, 2.0]])
    target = torch.tensor([[52.0, 44.0]])
    weight = torch.tensor([0.5])
    assert torch.isclose(reprojection_loss(points, K, C2W, target, weight, l2=True), torch.tensor(2.5))
    assert torch.isclose(reprojection_loss(points, K, C2W, target, weight, l2=False), torch.tensor(3.5))


def test_reprojection_loss_is_nan_free_for_points_behind_or_on_the_camera():
    # one point in front (error 5 px), one behind, one in the camera's plane, one NaN: only the first
    # counts, and the gradient is finite everywhere (the bug: NaN pixels masked after projection still
    # made every parameter NaN through 0 * NaN in the backward pass)
    points = torch.tensor(
        [[0.1, 0.0, 2.0], [0.1, 0.0, -2.0], [0.3, 0.2, 0.0], [float("nan"), 0.0, 1.0]], requires_grad=True
    )
    target = torch.tensor([[52.0, 44.0], [50.0, 40.0], [50.0, 40.0], [50.0, 40.0]])
    loss = reprojection_loss(points, K, C2W.expand(4, 4, 4), target, torch.ones(4), l2=True)
    assert torch.isclose(loss, torch.tensor(5.0))
    loss.backward()
    assert torch.isfinite(points.grad).all()
    assert (points.grad[1:] == 0).all()  # the masked points get no gradient
    # d|uv - t| / dx at the first point: f / z * (u - t_u) / err = 100 / 2 * 3 / 5 = 30
    assert torch.isclose(points.grad[0, 0], torch.tensor(30.0))


def test_masked_normal_loss_counts_only_rows_with_a_normal():
    from sparis.models.losses import masked_normal_loss, normal_loss

    pred = torch.tensor([[0.0, 0.0, 2.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], requires_grad=True)
    prior = torch.tensor([[0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    # row 0 agrees (0), row 1 has no prior, row 2 is 90 degrees off: L1 |(0,1,-1)| = 2 plus 1 - cos = 1
    loss = masked_normal_loss(pred, prior)
    assert torch.isclose(loss, torch.tensor(1.5))
    assert torch.isclose(loss, normal_loss(pred[[0, 2]], prior[[0, 2]]))
    loss.backward()
    assert pred.grad is not None and not pred.grad[1].any()  # the unknown row gets no gradient
    none = masked_normal_loss(pred, torch.zeros(3, 3))
    assert none.item() == 0.0 and none.requires_grad


def test_stereo_term_is_the_certainty_weighted_relative_depth_and_gated_by_its_weight():
    from sparis.models.batch import Group, Key, Outputs, RayBatch, RayGroup
    from sparis.models.losses import LossConfig, total_loss

    def group(n):
        return RayGroup(
            torch.zeros(n, 3), torch.tensor([[0.0, 0.0, 1.0]] * n), torch.zeros(n, dtype=torch.long)
        )

    batch = RayBatch(
        {Group.RGB: group(2), Group.STEREO: group(2)},
        {
            Key.RGB: torch.zeros(2, 3),
            Key.STEREO_DEPTH: torch.tensor([2.0, 4.0]),
            Key.STEREO_CERTAINTY: torch.tensor([1.0, 0.5]),
        },
    )
    per_ray = {
        "rgb": torch.zeros(4, 3),
        "depth": torch.tensor([0.0, 0.0, 2.2, 3.0]),
        "normal": torch.zeros(4, 3),
    }
    out = Outputs(batch.split(per_ray), grad=torch.ones(4, 3) / 3**0.5)
    # (1 * 0.2 / 2 + 0.5 * 1 / 4) / 2 = 0.1125, times the weight 0.05
    terms = total_loss(out, batch, LossConfig(stereo=0.05, eikonal=0.0))
    assert torch.isclose(terms["stereo"], torch.tensor(0.05 * 0.1125))
    assert "stereo" not in total_loss(out, batch, LossConfig(eikonal=0.0))  # weight 0: no term
