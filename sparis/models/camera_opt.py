"""In-training pose refinement (BARF, NeRF--, nerfstudio's camera optimiser): a small rotation and
translation correction per view, learned from the same losses as the fields.

The poses stage's bundle adjustment fixes what the matches see; a view with few tracks keeps some of its
pose error (docs/priors.md 2b), and every colour ray carries a gradient on it. The correction is the one
``sparis.geometry.pose_refine`` uses (world-frame rotation about the camera centre, then a shift of the
centre), so a corrected pose is ``corrected_poses(c2w, correction)``. Its parameters are in units of
the expected error (``sigma_rot_deg``, ``sigma_t_m``), so one learning rate suits both, and they are
bounded by ``max_sigmas``. A rigid motion of every camera with the scene changes no loss (the gauge):
after each step the corrections' mean rotation and mean shift are removed, as the poses stage aligns its
result to the given poses.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn

from sparis.geometry.pose_refine import corrected_poses, rodrigues


@dataclass(frozen=True)
class CameraOptConfig:
    """Per-view pose corrections learned in training (off at ``lr`` 0)."""

    #: Adam learning rate of the corrections, in their std-devs per step (0: off; the poses are fixed)
    lr: float = 0.0
    sigma_rot_deg: float = 0.5  #: unit of the rotation correction, per axis (degrees)
    sigma_t_m: float = 0.01  #: unit of the translation correction (metres)
    max_sigmas: float = 3.0  #: each component is bounded by this many units
    #: fraction of the iterations before the corrections move (the fields first settle on the priors)
    start: float = 0.1
    #: the prior rays' losses move the corrections too (False: the colour rays' only, as BARF; measured
    #: worse here, docs/reconstruction.md: those rays' pose gradient is mostly noise at this budget)
    through_priors: bool = True


class CameraCorrections(nn.Module):
    """``(num_images, 6)`` corrections (rotation vector, translation), zero at start: one per bundle
    image, learned for ``views``."""

    views: torch.Tensor  #: (L,) the learned views (a buffer)
    unit: torch.Tensor  #: (6,) radians and metres per parameter unit (a buffer)

    def __init__(self, num_images: int, views: list[int], config: CameraOptConfig):
        super().__init__()
        self.config = config
        self.params = nn.Parameter(torch.zeros(num_images, 6))
        self.register_buffer("views", torch.as_tensor(views, dtype=torch.long), persistent=False)
        unit = [math.radians(config.sigma_rot_deg)] * 3 + [config.sigma_t_m] * 3
        self.register_buffer("unit", torch.tensor(unit), persistent=False)

    def correction(self, view: int) -> torch.Tensor:
        """``(6,)`` the view's correction: rotation vector (radians), translation (metres)."""
        return self.params[view] * self.unit

    def pose(self, c2w: torch.Tensor, view: int, learn: bool = True) -> torch.Tensor:
        """The view's corrected ``(4, 4)`` pose from its given ``c2w`` (differentiable in the correction
        when ``learn``)."""
        return corrected_poses(c2w, self._correction(view, learn).to(c2w.dtype))

    def rotation(self, view: int, learn: bool = True) -> torch.Tensor:
        """``(3, 3)`` the correction's rotation: a world-frame normal of the view turns by it."""
        return rodrigues(self._correction(view, learn)[:3])

    def _correction(self, view: int, learn: bool) -> torch.Tensor:
        x = self.correction(view)
        return x if learn else x.detach()

    @torch.no_grad()
    def constrain(self) -> None:
        """Remove the gauge (the mean correction over the learned views) and bound each component."""
        p = self.params
        p[self.views] -= p[self.views].mean(0)
        p.clamp_(-self.config.max_sigmas, self.config.max_sigmas)

    def summary(self) -> dict[str, list]:
        """Per learned view: the rotation correction's angle (degrees), the shift (centimetres) and the
        correction itself (``corrected_poses`` of the bundle's pose gives the trained one)."""
        x = (self.params.detach() * self.unit)[self.views]
        return {
            "views": self.views.tolist(),
            "corrections": [[round(float(c), 7) for c in row] for row in x.cpu()],
            "rotation_deg": [round(math.degrees(float(v)), 4) for v in x[:, :3].norm(dim=-1)],
            "translation_cm": [round(100 * float(v), 3) for v in x[:, 3:].norm(dim=-1)],
        }
