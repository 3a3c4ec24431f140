"""SE(3) helpers on 4x4 homogeneous matrices (torch, batched over leading dimensions)."""

from __future__ import annotations

import torch


def _check_pose(pose: torch.Tensor, name: str = "pose") -> None:
    if pose.shape[-2:] != (4, 4):
        raise ValueError(f"{name} must be (..., 4, 4), got {tuple(pose.shape)}")


def make_pose(rotation: torch.Tensor, translation: torch.Tensor) -> torch.Tensor:
    """Stack ``(..., 3, 3)`` rotations and ``(..., 3)`` translations into ``(..., 4, 4)`` poses."""
    batch = torch.broadcast_shapes(rotation.shape[:-2], translation.shape[:-1])
    pose = torch.zeros((*batch, 4, 4), dtype=rotation.dtype, device=rotation.device)
    pose[..., :3, :3] = rotation
    pose[..., :3, 3] = translation
    pose[..., 3, 3] = 1.0
    return pose


def invert_pose(pose: torch.Tensor) -> torch.Tensor:
    """Invert rigid ``(..., 4, 4)`` transforms in closed form: ``[R t]^-1 = [R^T, -R^T t]``."""
    _check_pose(pose)
    rot_t = pose[..., :3, :3].transpose(-1, -2)
    return make_pose(rot_t, -(rot_t @ pose[..., :3, 3:4])[..., 0])


def transform_points(pose: torch.Tensor, points: torch.Tensor) -> torch.Tensor:
    """Apply ``(..., 4, 4)`` transforms to ``(..., N, 3)`` points -> ``(..., N, 3)``."""
    _check_pose(pose)
    return points @ pose[..., :3, :3].transpose(-1, -2) + pose[..., None, :3, 3]


def rotate_vectors(pose: torch.Tensor, vectors: torch.Tensor) -> torch.Tensor:
    """Apply only the rotation of ``(..., 4, 4)`` transforms to ``(..., N, 3)`` vectors."""
    _check_pose(pose)
    return vectors @ pose[..., :3, :3].transpose(-1, -2)


def skew(v: torch.Tensor) -> torch.Tensor:
    """Cross-product matrix: ``(..., 3)`` -> ``(..., 3, 3)`` with ``skew(a) @ b == a x b``."""
    zero = torch.zeros_like(v[..., 0])
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    rows = [
        torch.stack([zero, -z, y], dim=-1),
        torch.stack([z, zero, -x], dim=-1),
        torch.stack([-y, x, zero], dim=-1),
    ]
    return torch.stack(rows, dim=-2)


def rotation_error(pose: torch.Tensor) -> torch.Tensor:
    """How far ``(..., 4, 4)`` poses are from rigid: ``max |R^T R - I|`` and ``|det R - 1|`` -> ``(...,)``."""
    _check_pose(pose)
    rot = pose[..., :3, :3]
    eye = torch.eye(3, dtype=rot.dtype, device=rot.device)
    ortho = (rot.transpose(-1, -2) @ rot - eye).abs().amax(dim=(-1, -2))
    return torch.maximum(ortho, (torch.linalg.det(rot) - 1.0).abs())


def is_rigid(pose: torch.Tensor, tol: float = 1e-5) -> torch.Tensor:
    """``(..., 4, 4)`` -> ``(...,)`` bool: finite, bottom row ``[0 0 0 1]``, rotation orthonormal, det +1."""
    _check_pose(pose)
    finite = torch.isfinite(pose).all(dim=-1).all(dim=-1)
    bottom = torch.tensor([0.0, 0.0, 0.0, 1.0], dtype=pose.dtype, device=pose.device)
    bottom_ok = (pose[..., 3, :] - bottom).abs().amax(dim=-1) <= tol
    safe = torch.where(finite[..., None, None], pose, torch.eye(4, dtype=pose.dtype, device=pose.device))
    return finite & bottom_ok & (rotation_error(safe) <= tol)


def rotation_angle(rotation: torch.Tensor) -> torch.Tensor:
    """Angle of ``(..., 3, 3)`` rotations in radians, in ``[0, pi]`` -> ``(...,)``."""
    trace = rotation[..., 0, 0] + rotation[..., 1, 1] + rotation[..., 2, 2]
    return torch.acos(((trace - 1.0) / 2.0).clamp(-1.0, 1.0))


def look_at(eye: torch.Tensor, target: torch.Tensor, up: torch.Tensor) -> torch.Tensor:
    """Camera-to-world poses (OpenCV axes) of cameras at ``eye`` looking at ``target``.

    Args:
        eye, target: ``(..., 3)`` world points, metres.
        up: ``(..., 3)`` world up direction; the camera's -y axis leans towards it.
    Returns:
        ``(..., 4, 4)`` c2w with +z towards the target and +x to the right of the view.
    """
    forward = torch.nn.functional.normalize(target - eye, dim=-1)
    right = torch.nn.functional.normalize(torch.cross(forward, up.expand_as(forward), dim=-1), dim=-1)
    down = torch.cross(forward, right, dim=-1)
    rotation = torch.stack([right, down, forward], dim=-1)
    return make_pose(rotation, eye)
