"""The ray sampler: each iteration, one reference view's colour rays and its priors' rays as named groups
(``sparis.models.batch``), in the normalised frame, with the data the losses need."""

from __future__ import annotations

import numpy as np
import torch

from sparis.geometry.camera import camera_rays
from sparis.geometry.transforms import transform_points
from sparis.models.batch import Group, Key, RayBatch, RayGroup
from sparis.models.camera_opt import CameraCorrections
from sparis.priors.build import ViewPriors
from sparis.priors.mvs import StereoPriors
from sparis.priors.planes import PlanePriors, plane_normals


class RaySampler:
    """Draws batches from the selected views' images, normal maps and priors.

    Args:
        images: view -> ``(H, W, 3)`` float colours in [0, 1]; normals: view -> ``(H, W, 3)`` world-frame
            normal maps, or None; priors, planes, stereo: view -> its triangulated, plane and stereo
            priors; K ``(V, 3, 3)``,
            c2w ``(V, 4, 4)``: all bundle views, world frame; world_from_norm ``(4, 4)``.
        rng: the one random stream of the run (checkpointed with it).
        cameras: per-view pose corrections learned in training, or None (the poses as given): every
            ray, prior depth and world-frame normal then follows the corrected pose, differentiably.
    """

    def __init__(
        self,
        views: list[int],
        images: dict[int, torch.Tensor],
        normals: dict[int, torch.Tensor] | None,
        priors: dict[int, ViewPriors],
        planes: dict[int, PlanePriors],
        stereo: dict[int, StereoPriors],
        K: torch.Tensor,
        c2w: torch.Tensor,
        world_from_norm: torch.Tensor,
        rng: np.random.Generator,
        cameras: CameraCorrections | None = None,
    ):
        self.views, self.images, self.normals = views, images, normals
        self.priors, self.planes, self.stereo = priors, planes, stereo
        self.K, self.c2w, self.rng, self.cameras = K, c2w, rng, cameras
        self.device = K.device
        self.world_from_norm = world_from_norm
        self.norm_from_world = torch.linalg.inv(world_from_norm)
        self.scale = float(self.norm_from_world[0, 0])
        self.height, self.width = next(iter(images.values())).shape[:2]
        # each plane prior's plane normal, world frame (camera-frame normal rotated by c2w)
        self.plane_normals = {
            v: self._tensor(plane_normals(pl, K[v].cpu().numpy())) @ c2w[v, :3, :3].T.float()
            for v, pl in planes.items()
        }

    def _pose(self, view: int, prior: bool = False) -> torch.Tensor:
        """``(4, 4)`` the view's camera-to-world pose, corrected where the run learns corrections (for a
        ``prior`` ray's loss, differentiably only with ``camera_opt.through_priors``)."""
        c2w = self.c2w[view]
        if self.cameras is None:
            return c2w
        return self.cameras.pose(c2w, view, learn=not prior or self.cameras.config.through_priors)

    def _world_normals(self, view: int, normals: torch.Tensor, prior: bool = False) -> torch.Tensor:
        """``(N, 3)`` world-frame normals of the given pose turned with the view's correction."""
        if self.cameras is None:
            return normals
        learn = not prior or self.cameras.config.through_priors
        return normals @ self.cameras.rotation(view, learn).T

    def _rays(self, view: int, pixels: torch.Tensor, prior: bool = False) -> RayGroup:
        """World pixel rays of ``view`` -> normalised-frame origins and unit directions."""
        o, d = camera_rays(self.K[view], self._pose(view, prior), pixels)
        ids = torch.full((len(pixels),), view, device=self.device, dtype=torch.long)
        return RayGroup(transform_points(self.norm_from_world, o), d, ids)

    def _ray_depth(self, z: torch.Tensor, dirs: torch.Tensor, view: int) -> torch.Tensor:
        """z-depths (metres) of ``view`` along unit rays ``dirs`` -> ray distances, normalised units."""
        return z / (dirs @ self._pose(view, prior=True)[:3, 2]) * self.scale

    def _tensor(self, a: np.ndarray) -> torch.Tensor:
        return torch.as_tensor(a, device=self.device).float()

    def sample(self, rays: int, prior_rays: int, plane_rays: int, stereo_rays: int = 0) -> RayBatch:
        """One batch: ``rays`` colour rays of a random view, ``prior_rays`` of its priors (each with its
        source ray), ``plane_rays`` of its plane priors and ``stereo_rays`` of its stereo priors, where
        it has them."""
        view = int(self.rng.choice(self.views))
        idx = torch.as_tensor(self.rng.integers(0, self.width * self.height, rays), device=self.device)
        pix = torch.stack([idx % self.width, idx // self.width], -1).float()
        batch = RayBatch()
        batch.groups[Group.RGB] = self._rays(view, pix)
        batch.data[Key.RGB] = self.images[view].reshape(-1, 3)[idx]
        batch.data[Key.WORLD_FROM_NORM] = self.world_from_norm
        if self.normals is not None and view in self.normals:
            batch.data[Key.NORMAL] = self._world_normals(view, self.normals[view].reshape(-1, 3)[idx])
        pri = self.priors.get(view)
        if pri is not None and len(pri.depth) and prior_rays > 0:
            self._add_priors(batch, view, pri, prior_rays)
        plane = self.planes.get(view)
        if plane is not None and len(plane.depth) and plane_rays > 0:
            sel = self.rng.integers(0, len(plane.depth), plane_rays)
            group = self._rays(view, torch.as_tensor(plane.pixel[sel], device=self.device), prior=True)
            batch.groups[Group.PLANE] = group
            z = torch.as_tensor(plane.depth[sel], device=self.device)
            batch.data[Key.PLANE_DEPTH] = self._ray_depth(z, group.dirs, view)
            batch.data[Key.PLANE_CERTAINTY] = torch.as_tensor(plane.certainty[sel], device=self.device)
            normal = self.plane_normals[view][torch.as_tensor(sel, device=self.device)]
            batch.data[Key.PLANE_NORMAL] = self._world_normals(view, normal, prior=True)
        stereo = self.stereo.get(view)
        if stereo is not None and len(stereo.depth) and stereo_rays > 0:
            sel = self.rng.integers(0, len(stereo.depth), stereo_rays)
            group = self._rays(view, self._tensor(stereo.pixel[sel]), prior=True)
            batch.groups[Group.STEREO] = group
            batch.data[Key.STEREO_DEPTH] = self._ray_depth(self._tensor(stereo.depth[sel]), group.dirs, view)
            batch.data[Key.STEREO_CERTAINTY] = self._tensor(stereo.certainty[sel])
        return batch

    def _add_priors(self, batch: RayBatch, view: int, pri: ViewPriors, count: int) -> None:
        sel = self.rng.integers(0, len(pri.depth), count)
        src = pri.source
        px_r, px_s = self._tensor(pri.pixel[sel]), self._tensor(pri.pixel_src[sel])
        ref_rays, src_rays = self._rays(view, px_r, prior=True), self._rays(src, px_s, prior=True)
        batch.groups[Group.PRIOR_REF], batch.groups[Group.PRIOR_SRC] = ref_rays, src_rays
        data = batch.data
        # z-depth (metres) -> distance along the unit ray, normalised units
        data[Key.PRIOR_DEPTH] = self._ray_depth(self._tensor(pri.depth[sel]), ref_rays.dirs, view)
        data[Key.PRIOR_DEPTH_SRC] = self._ray_depth(self._tensor(pri.depth_src[sel]), src_rays.dirs, src)
        data[Key.PRIOR_CERTAINTY] = self._tensor(pri.certainty[sel])
        data[Key.PRIOR_WEIGHT] = self._tensor(pri.weight[sel])
        data[Key.PIXEL_REF], data[Key.PIXEL_SRC] = px_r, px_s
        data[Key.K_REF], data[Key.K_SRC] = self.K[view], self.K[src]
        data[Key.C2W_REF], data[Key.C2W_SRC] = self._pose(view, prior=True), self._pose(src, prior=True)
