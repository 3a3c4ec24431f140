"""A training batch: named ray groups, rendered in one pass and split back by name, and the data the
losses compare against under :class:`Key`. Priors enter as data; each loss runs only when its group and
keys are present and its weight is positive."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

import torch


class Group(StrEnum):
    """The ray groups of a batch, in render order."""

    RGB = "rgb"  #: colour rays of one reference view
    PRIOR_REF = "prior_ref"  #: rays through the reference view's prior pixels
    PRIOR_SRC = "prior_src"  #: rays through their matched pixels in the source view
    PLANE = "plane"  #: rays through the reference view's plane-prior pixels
    STEREO = "stereo"  #: rays through the reference view's stereo-prior pixels


class Key(StrEnum):
    RGB = "rgb"  #: (N, 3) target colours of the colour rays
    NORMAL = "normal"  #: (N, 3) prior normals of the colour rays, world frame
    PRIOR_DEPTH = "prior_depth"  #: (P,) prior ray depth of the reference rays (normalised units)
    PRIOR_DEPTH_SRC = "prior_depth_src"  #: (P,) prior ray depth of the matched source rays
    PRIOR_CERTAINTY = "prior_certainty"  #: (P,) match certainty
    PRIOR_WEIGHT = "prior_weight"  #: (P,) epipolar weight
    PIXEL_SRC = "pixel_src"  #: (P, 2) matched pixels in the source view
    PIXEL_REF = "pixel_ref"  #: (P, 2) the reference pixels
    K_REF = "K_ref"  #: (3, 3)
    K_SRC = "K_src"  #: (3, 3)
    C2W_REF = "c2w_ref"  #: (4, 4) world frame
    C2W_SRC = "c2w_src"  #: (4, 4) world frame
    WORLD_FROM_NORM = "world_from_norm"  #: (4, 4) normalised -> world (reprojection is in pixels)
    PLANE_DEPTH = "plane_depth"  #: (Q,) plane-prior ray depth of the plane rays
    PLANE_CERTAINTY = "plane_certainty"  #: (Q,)
    PLANE_NORMAL = "plane_normal"  #: (Q, 3) the plane's unit normal, world frame (zero: unknown)
    STEREO_DEPTH = "stereo_depth"  #: (S,) stereo-prior ray depth of the stereo rays (normalised units)
    STEREO_CERTAINTY = "stereo_certainty"  #: (S,)


@dataclass
class RayGroup:
    """Rays in the normalised frame: origins ``(R, 3)``, unit directions ``(R, 3)``, image ids ``(R,)``."""

    origins: torch.Tensor
    dirs: torch.Tensor
    image_ids: torch.Tensor

    def __len__(self) -> int:
        return len(self.origins)

    def at(self, depth: torch.Tensor) -> torch.Tensor:
        """``(R, 3)`` points at ray distance ``depth (R,)``."""
        return self.origins + depth[:, None] * self.dirs


@dataclass
class RayBatch:
    """One iteration's rays by group (insertion order is render order) and the losses' data by key."""

    groups: dict[Group, RayGroup] = field(default_factory=dict)
    data: dict[Key, torch.Tensor] = field(default_factory=dict)

    def __contains__(self, key: Key) -> bool:
        return key in self.data

    def __getitem__(self, key: Key) -> torch.Tensor:
        return self.data[key]

    def __len__(self) -> int:
        return sum(len(g) for g in self.groups.values())

    def rays(self) -> RayGroup:
        """Every group's rays concatenated in order, to render in one pass."""
        parts = list(self.groups.values())
        return RayGroup(
            torch.cat([g.origins for g in parts]),
            torch.cat([g.dirs for g in parts]),
            torch.cat([g.image_ids for g in parts]),
        )

    def split(self, rendered: dict[str, torch.Tensor]) -> dict[Group, dict[str, torch.Tensor]]:
        """Per-ray outputs of :meth:`rays` (each ``(R, ...)``) back into their groups."""
        sizes = [len(g) for g in self.groups.values()]
        pieces = {k: torch.split(v, sizes) for k, v in rendered.items()}
        return {name: {k: v[i] for k, v in pieces.items()} for i, name in enumerate(self.groups)}


@dataclass
class Outputs:
    """What the model computes for a batch (``SurfaceModel.get_outputs``)."""

    #: per-ray outputs by group: rgb (R, 3), depth (R,) ray distance, normal (R, 3), opacity (R,)
    rays: dict[Group, dict[str, torch.Tensor]]
    grad: torch.Tensor  #: (R * S, 3) SDF gradients at every render sample
    surface_sdf: torch.Tensor | None = None  #: SDF at the prior surface points (``surface_points`` order)
    eikonal_grad: torch.Tensor | None = None  #: (M, 3) SDF gradients at extra uniform points
