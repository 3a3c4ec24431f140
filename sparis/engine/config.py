"""Reconstruction configs and the named profiles. A method variant (an ablation) is a config."""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass, replace
from typing import Any

from sparis.engine.warmstart import WarmStartConfig
from sparis.fields.encoding import GridConfig
from sparis.fields.sdf import FieldConfig
from sparis.models.camera_opt import CameraOptConfig
from sparis.models.losses import LossConfig
from sparis.models.surface import RenderConfig


@dataclass(frozen=True)
class TrainConfig:
    """Optimisation schedule."""

    iterations: int = 2000  #: training iterations
    rays: int = 512  #: colour rays per iteration (one reference view)
    prior_rays: int = 256  #: prior rays per iteration (each with its matched source ray)
    plane_rays: int = 0  #: plane-prior rays per iteration (used when loss.plane > 0)
    stereo_rays: int = 0  #: stereo-prior rays per iteration (used when loss.stereo > 0)
    lr: float = 5e-4  #: Adam learning rate of the MLPs (paper)
    lr_grid: float = 1e-2  #: Adam learning rate of the hash-grid features
    lr_decay: float = 0.1  #: exponential decay to this fraction over training
    warmup: int = 100  #: linear learning-rate warm-up iterations
    coarse_to_fine: float = 0.0  #: fraction of the iterations over which grid levels switch on (0: all on)
    start_levels: int = 4  #: grid levels in use at the start (and in the warm start) with coarse_to_fine
    checkpoint_every: int = 250  #: write a checkpoint into the bundle every so many iterations
    max_skipped_steps: int = 5  #: stop (training_diverged) after this many non-finite steps in a row
    seed: int = 0  #: seed of the ray sampling and initialisation
    device: str = "auto"  #: torch device; auto = cuda if available, else cpu


@dataclass(frozen=True)
class MeshConfig:
    """Mesh extraction."""

    resolution: int = 256  #: marching-cubes cells along the longest side of the scene box
    chunk: int = 65536  #: points per SDF evaluation chunk
    min_component_faces: float = 0.002  #: drop connected parts with fewer faces than this fraction
    crop_to_views: bool = True  #: keep only triangles some input camera sees
    #: drop triangles nearer than (1 - margin) times a view's prior depth where they project: floaters in
    #: space the views saw through (sparis.pipeline.carve). The margin: at least this (0: no carving) ...
    carve_margin: float = 0.02
    carve_sigmas: float = 3.0  #: ... and this many times the prior kind's depth noise against the mesh
    carve_radius: int = 6  #: each prior depth covers this many pixels around it (the nearest wins)


@dataclass(frozen=True)
class ReconstructionConfig:
    """Everything ``sparis reconstruct`` needs after the priors."""

    field: FieldConfig = dataclasses.field(default_factory=FieldConfig)  #: networks
    render: RenderConfig = dataclasses.field(default_factory=RenderConfig)  #: sampling and rendering
    loss: LossConfig = dataclasses.field(default_factory=LossConfig)  #: loss weights and variants
    train: TrainConfig = dataclasses.field(default_factory=TrainConfig)  #: schedule
    warm_start: WarmStartConfig = dataclasses.field(default_factory=WarmStartConfig)  #: fit to priors first
    mesh: MeshConfig = dataclasses.field(default_factory=MeshConfig)  #: extraction
    #: per-view pose corrections learned in training (off by default)
    camera_opt: CameraOptConfig = dataclasses.field(default_factory=CameraOptConfig)


PROFILES: dict[str, ReconstructionConfig] = {
    # Seconds on the tiny scene: a check that the whole pipeline runs.
    "smoke": ReconstructionConfig(
        field=FieldConfig(
            grid=GridConfig(levels=6, log2_table=14, max_resolution=64),
            hidden=32,
            colour_hidden=32,
            appearance_dim=0,
        ),
        render=RenderConfig(coarse_samples=24, fine_samples=8),
        train=TrainConfig(iterations=150, rays=256, prior_rays=64, checkpoint_every=50, warmup=10),
        mesh=MeshConfig(resolution=64),
    ),
    # The CPU default: a hash grid and small MLPs. Coarse-to-fine from 2 grid levels over the first half
    # (measured on seed 7: F 0.801 -> 0.843, and cheaper: early iterations skip the fine levels); more
    # iterations did not help (1000: 0.836). Plane priors where normal maps exist (docs/reconstruction.md).
    # |SDF| at the prior points pins the zero crossing on them (seed 8, shared priors: F 0.837 without,
    # 0.862 at 0.1, 0.892 at 1, 0.892 at 3). About 5 minutes of training on 2 cores (docs/reconstruction.md).
    "fast": ReconstructionConfig(
        # the gradient pass skips samples behind the first surface and deep in free space: they add
        # nothing to the render (realistic seed 9: F 0.766 -> 0.769, training 834 -> 451 s on 2 slow
        # cores); that pays for 1000 iterations instead of 700 (the realistic rooms are still learning:
        # seed 8 0.793 -> 0.818, seed 7 0.864 -> 0.858, docs/reconstruction.md stop 35)
        render=RenderConfig(coarse_samples=32, fine_samples=16, cull_transmittance=1e-4, cull_free_betas=10),
        loss=LossConfig(plane=0.05, surface_sdf=1.0, plane_normal=0.05, stereo=0.05),
        train=TrainConfig(
            iterations=1000,
            rays=384,
            prior_rays=96,
            plane_rays=96,
            stereo_rays=96,
            coarse_to_fine=0.5,
            start_levels=2,
        ),
        warm_start=WarmStartConfig(iterations=300),
    ),
    # The paper's network and schedule, for GPUs: 8x256 MLP on positional encoding, 200k iterations.
    "paper": ReconstructionConfig(
        field=FieldConfig(
            use_grid=False, hidden=256, layers=8, feature_dim=256, colour_hidden=256, appearance_dim=32
        ),
        render=RenderConfig(coarse_samples=128, fine_samples=64),
        train=TrainConfig(iterations=200_000, rays=1024, prior_rays=512, checkpoint_every=5000, warmup=500),
        mesh=MeshConfig(resolution=512),
    ),
}

#: The paper's Table 3 rows as configs over a profile (normals need normal priors in the input); its
#: single-prior rows leave out the terms beyond the paper. The "without angular filter" row is a priors
#: config: ``PriorConfig(use_angular_filter=False)``.
_BEYOND_PAPER = {"plane": 0.0, "surface_sdf": 0.0, "stereo": 0.0}
ABLATIONS: dict[str, dict[str, float | bool]] = {
    "no_priors": {"depth": 0.0, "reprojection": 0.0, "normal": 0.0, **_BEYOND_PAPER},
    "normals": {"depth": 0.0, "reprojection": 0.0, **_BEYOND_PAPER},
    "depth": {"reprojection": 0.0, "normal": 0.0, **_BEYOND_PAPER},
    "reprojection": {"depth": 0.0, "normal": 0.0, **_BEYOND_PAPER},
    "all": {},
    "no_epipolar_weight": {"use_epipolar_weight": False},
    "no_plane_priors": {"plane": 0.0},  # beyond the paper: what the plane priors add
    "no_surface_sdf": {"surface_sdf": 0.0},  # beyond the paper: what pinning the zero crossing adds
    "no_stereo": {"stereo": 0.0},  # beyond the paper: what the stereo priors add
}


def profile(name: str, ablation: str | None = None) -> ReconstructionConfig:
    """A named profile, optionally with an ablation's loss changes applied."""
    if name not in PROFILES:
        raise ValueError(f"unknown profile {name!r}; profiles are {sorted(PROFILES)}")
    config = PROFILES[name]
    if ablation is not None:
        if ablation not in ABLATIONS:
            raise ValueError(f"unknown ablation {ablation!r}; ablations are {sorted(ABLATIONS)}")
        config = replace(config, loss=replace(config.loss, **ABLATIONS[ablation]))  # type: ignore[arg-type]
        if config.loss.depth == 0 and config.loss.reprojection == 0:
            # the warm start uses the triangulated depth priors: a row without them must not
            config = replace(config, warm_start=replace(config.warm_start, iterations=0))
    return config


def to_dict(config: ReconstructionConfig) -> dict:
    return dataclasses.asdict(config)


def from_dict(data: dict, cls: type = ReconstructionConfig) -> Any:
    """The config :func:`to_dict` wrote (nested dataclasses of plain values). Keys this version does
    not know are refused, so a bundle from another version never trains with half its settings."""
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - names)
    if unknown:
        raise ValueError(f"{cls.__name__}: unknown fields {unknown}")
    values = {}
    for name, value in data.items():
        kind = hints[name]
        nested = isinstance(kind, type) and dataclasses.is_dataclass(kind)
        values[name] = from_dict(value, kind) if nested else value
    return cls(**values)
