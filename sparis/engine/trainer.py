"""The trainer: samples rays and priors from a bundle, optimises the surface model, checkpoints into the
bundle's ``training`` group, reports progress and honours cancellation."""

from __future__ import annotations

import io
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from sparis.data.bundle import Bundle
from sparis.engine.checkpoint import TrainingRecord, model_state, training_stage
from sparis.engine.config import ReconstructionConfig
from sparis.engine.optim import grid_adam
from sparis.engine.rays import RaySampler
from sparis.engine.warmstart import fit_targets, warm_start
from sparis.errors import SparisError
from sparis.models.batch import RayBatch
from sparis.models.camera_opt import CameraCorrections
from sparis.models.surface import SurfaceModel
from sparis.priors.codec import PriorSet, read_priors


@dataclass
class Progress:
    """What a progress callback receives."""

    stage: str
    iteration: int
    total: int
    losses: dict[str, float]
    eta_s: float
    phase: str = ""  #: within a stage: training has "warm_start" then "render"


class Cancelled(Exception):
    """Raised when the cancellation check says stop (the last checkpoint stays in the bundle)."""


class TrainingDiverged(SparisError):
    """The loss or its gradient stayed non-finite: training stops; the last checkpoint written (all
    finite) stays in the bundle, so nothing corrupt is ever resumed or meshed."""

    def __init__(self, message: str):
        super().__init__("training_diverged", message, field="training")


class DeviceUnavailable(SparisError):
    """The device a run asks for does not exist on this machine."""

    def __init__(self, message: str):
        super().__init__("device_unavailable", message, field="device")


def resolve_device(name: str) -> torch.device:
    """``auto`` (CUDA when there is one), ``cpu``, ``cuda[:N]`` or ``mps``; a device this machine lacks
    (or a name torch does not know) is :class:`DeviceUnavailable`."""
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    try:
        device = torch.device(name)
    except RuntimeError:
        raise DeviceUnavailable(f"{name!r} is not a torch device") from None
    if device.type == "cuda":
        count = torch.cuda.device_count() if torch.cuda.is_available() else 0
        if (device.index or 0) >= count:
            raise DeviceUnavailable(f"{name!r} asked for, but this machine has {count} CUDA device(s)")
    elif device.type == "mps" and not torch.backends.mps.is_available():
        raise DeviceUnavailable("'mps' asked for, but this machine has no MPS device")
    return device


class Trainer:
    def __init__(
        self,
        bundle: Bundle,
        config: ReconstructionConfig,
        progress: Callable[[Progress], None] | None = None,
        should_stop: Callable[[], bool] | None = None,
    ):
        self.bundle, self.config = bundle, config
        self.progress, self.should_stop = progress, should_stop
        self.device = dev = resolve_device(config.train.device)
        torch.manual_seed(config.train.seed)
        self.rng = np.random.default_rng(config.train.seed)
        self.views = bundle.sampling().selected.tolist()
        self.world_from_norm = torch.as_tensor(bundle.world_from_normalised, dtype=torch.float32, device=dev)
        self.K = torch.as_tensor(bundle.K, dtype=torch.float32, device=dev)
        self.c2w = torch.as_tensor(bundle.c2w, dtype=torch.float32, device=dev)
        self.width, self.height = bundle.image_size
        self.images = {v: torch.as_tensor(bundle.image(v), device=dev).float().div(255.0) for v in self.views}
        stored = read_priors(bundle)
        self.normals = self._world_normals(self._normal_maps(stored))
        use_planes = config.loss.plane > 0 and config.train.plane_rays > 0
        use_stereo = config.loss.stereo > 0 and config.train.stereo_rays > 0
        self.prior_set = stored.for_training(use_planes, use_stereo)
        cam = config.camera_opt
        self.cameras = CameraCorrections(bundle.num_views, self.views, cam).to(dev) if cam.lr > 0 else None
        # its own Adam: the fields' groups and their schedule stay as they are with it off
        self.camera_optim = torch.optim.Adam(self.cameras.parameters(), cam.lr) if self.cameras else None
        self.priors, self.planes = self.prior_set.triangulated, self.prior_set.plane
        self.sampler = RaySampler(
            self.views,
            self.images,
            self.normals,
            self.priors,
            self.planes,
            self.prior_set.stereo,
            self.K,
            self.c2w,
            self.world_from_norm,
            self.rng,
            self.cameras,
        )
        self.model = SurfaceModel(config.field, config.render, bundle.num_views, config.loss).to(dev)
        cfg = config.train
        self.callbacks = self.model.get_training_callbacks(
            cfg.iterations, cfg.coarse_to_fine, cfg.start_levels
        )
        self.optim = grid_adam(self.model, config.train.lr, config.train.lr_grid)
        self.base_lrs = [config.train.lr, config.train.lr_grid]
        self.iteration = 0
        self.history: list[dict[str, float]] = []
        self.skipped = 0  #: steps whose loss or gradient was not finite (not applied)
        self._bad_run = 0
        # the per-step gradient check skips the large hash-grid tables: a NaN reaching them passes
        # through the MLPs' (small) parameters first; the full check runs before every checkpoint
        self._checked = [p for p in self.model.parameters() if p.numel() < 1 << 20]

    def _normal_maps(self, stored: PriorSet) -> dict[int, np.ndarray]:
        """Camera-frame normal maps: the input's, else the priors stage's estimates."""
        if self.bundle.has_extra("normals"):
            return {v: self.bundle.extra("normals", v) for v in self.views}  # type: ignore[misc]
        return dict(stored.normals)

    def _world_normals(self, maps: dict[int, np.ndarray]) -> dict[int, torch.Tensor] | None:
        """The normal maps rotated into the world frame."""
        if not maps:
            return None
        out = {}
        for v, n in maps.items():
            rot = self.c2w[v, :3, :3]
            out[v] = torch.as_tensor(n, dtype=torch.float32, device=self.device) @ rot.T
        return out

    def batch(self) -> RayBatch:
        cfg = self.config.train
        return self.sampler.sample(cfg.rays, cfg.prior_rays, cfg.plane_rays, cfg.stereo_rays)

    # --- optimisation ------------------------------------------------------------------------------

    def _set_lr(self) -> None:
        cfg = self.config.train
        warm = min(1.0, (self.iteration + 1) / max(1, cfg.warmup))
        decay = self._decay()
        for group, base in zip(self.optim.param_groups, self.base_lrs, strict=True):
            group["lr"] = base * warm * decay

    def _decay(self) -> float:
        """The learning rates' exponential decay at this iteration (to ``lr_decay`` at the end)."""
        cfg = self.config.train
        return cfg.lr_decay ** (self.iteration / max(1, cfg.iterations))

    def _schedules(self, iteration: int) -> None:
        for callback in self.callbacks:
            callback.run(iteration)

    def step(self) -> dict[str, float]:
        self.model.train()
        self._set_lr()
        self._schedules(self.iteration)
        batch = self.batch()
        terms = self.model.get_loss_dict(self.model.get_outputs(batch), batch)
        self.optim.zero_grad(set_to_none=True)
        if self.camera_optim is not None:
            self.camera_optim.zero_grad(set_to_none=True)
        finite = bool(torch.isfinite(terms["total"]))
        if finite:
            terms["total"].backward()
            finite = _finite(p.grad for p in self._checked)
            if self.cameras is not None:
                finite = finite and _finite([self.cameras.params.grad])
        if finite:
            self.optim.step()
            self._step_cameras()
            self._bad_run = 0
        else:  # one bad batch is skipped; a run of them means the model itself went wrong
            self.optim.zero_grad(set_to_none=True)
            self.skipped += 1
            self._bad_run += 1
            if self._bad_run >= self.config.train.max_skipped_steps:
                bad = sorted(k for k, v in terms.items() if not torch.isfinite(v.detach()))
                raise TrainingDiverged(
                    f"the loss or its gradient was not finite for {self._bad_run} steps in a row at "
                    f"iteration {self.iteration} (non-finite terms: {', '.join(bad) or 'gradients only'});"
                    " the last finite checkpoint is kept"
                )
        self.iteration += 1
        values = {k: float(v.detach()) for k, v in terms.items()}
        values["beta"] = float(self.model.beta.detach())
        return values

    def _step_cameras(self) -> None:
        """Move the pose corrections once the fields have settled (``camera_opt.start``), then take
        out their gauge."""
        if self.cameras is None or self.camera_optim is None:
            return
        cfg = self.config
        if self.iteration < cfg.camera_opt.start * cfg.train.iterations:
            return
        for group in self.camera_optim.param_groups:
            group["lr"] = cfg.camera_opt.lr * self._decay()
        self.camera_optim.step()
        self.cameras.constrain()

    # --- checkpoints -------------------------------------------------------------------------------

    def state(self) -> bytes:
        buf = io.BytesIO()
        torch.save(
            {
                "model": self.model.state_dict(),
                "optim": self.optim.state_dict(),
                "iteration": self.iteration,
                "rng": self.rng.bit_generator.state,
                "torch_rng": torch.get_rng_state(),
                **(
                    {"cameras": self.cameras.state_dict(), "camera_optim": self.camera_optim.state_dict()}
                    if self.cameras is not None and self.camera_optim is not None
                    else {}
                ),
            },
            buf,
        )
        return buf.getvalue()

    def load(self, blob: bytes) -> None:
        state = torch.load(io.BytesIO(blob), map_location=self.device, weights_only=False)
        self.model.load_state_dict(state["model"])
        self.optim.load_state_dict(state["optim"])
        self.iteration = int(state["iteration"])
        self.rng.bit_generator.state = state["rng"]
        torch.set_rng_state(state["torch_rng"])
        if self.cameras is not None and self.camera_optim is not None and "cameras" in state:
            self.cameras.load_state_dict(state["cameras"])
            self.camera_optim.load_state_dict(state["camera_optim"])

    def save_checkpoint(self, record: TrainingRecord) -> None:
        if not _finite(self.model.parameters()) or (
            self.cameras is not None and not _finite(self.cameras.parameters())
        ):
            raise TrainingDiverged(
                f"the model's parameters are not finite at iteration {self.iteration}; the last finite"
                " checkpoint is kept"
            )
        record.save(self.state(), self.iteration, self.history)

    def warm_start(self, record: TrainingRecord) -> None:
        """Fit the SDF to the priors (the warm start) and record it in the training stage."""
        began = time.perf_counter()
        cfg = self.config.warm_start
        targets = fit_targets(
            self.prior_set.depth_points(),
            self.bundle.K,
            self.bundle.c2w,
            self.width,
            self.height,
            np.linalg.inv(self.bundle.world_from_normalised),
            cfg,
        )
        if targets is None:
            return
        self._schedules(0)

        def report(step: int, losses: dict[str, float]) -> None:
            if self.progress is not None:
                eta = (time.perf_counter() - began) / step * (cfg.iterations - step)
                self.progress(Progress("training", step, cfg.iterations, losses, eta, "warm_start"))

        losses = warm_start(self.model.sdf, targets, cfg, self.config.train.seed, report)
        self.model.set_beta(cfg.beta)
        record.update(
            warm_start={
                "iterations": cfg.iterations,
                "band_voxels": len(targets.band),
                "free_voxels": len(targets.free),
                "losses": losses,
                "seconds": round(time.perf_counter() - began, 2),
            }
        )
        self.save_checkpoint(record)

    # --- the loop ----------------------------------------------------------------------------------

    def run(self) -> dict[str, float]:
        """Train to ``iterations`` inside the bundle's ``training`` stage, resuming a checkpoint if any."""
        cfg = self.config.train
        with training_stage(self.bundle, self.config, str(self.device)) as record:
            blob = record.checkpoint()
            if blob is not None:
                self.load(blob)
                self.history = record.history
            elif self.config.warm_start.iterations > 0 and self.priors:
                self.warm_start(record)
            start, first = time.perf_counter(), self.iteration
            last: dict[str, float] = {}
            while self.iteration < cfg.iterations:
                if self.should_stop is not None and self.should_stop():
                    self.save_checkpoint(record)
                    raise Cancelled(f"training cancelled at iteration {self.iteration}")
                last = self.step()
                if self.iteration % 10 == 0 or self.iteration == cfg.iterations:
                    self.history.append({"iteration": self.iteration, **last})
                if self.iteration % cfg.checkpoint_every == 0 or self.iteration == cfg.iterations:
                    self.save_checkpoint(record)
                if self.progress is not None:
                    rate = (time.perf_counter() - start) / max(1, self.iteration - first)
                    self.progress(
                        Progress(
                            "training",
                            self.iteration,
                            cfg.iterations,
                            last,
                            rate * (cfg.iterations - self.iteration),
                            "render",
                        )
                    )
            record.update(
                final_losses=last, seconds=round(time.perf_counter() - start, 2), skipped_steps=self.skipped
            )
            if self.cameras is not None:
                record.update(camera_corrections=self.cameras.summary())
        return last


def _finite(tensors) -> bool:
    checks = [torch.isfinite(t).all() for t in tensors if t is not None]
    return bool(torch.stack(checks).all()) if checks else True


def load_trained(bundle: Bundle, config: ReconstructionConfig) -> SurfaceModel:
    """The model of a bundle's completed (or interrupted) training stage, built from ``config`` (the
    stage's own, :func:`~sparis.engine.checkpoint.stored_config`, for a finished one)."""
    device = resolve_device(config.train.device)
    model = SurfaceModel(config.field, config.render, bundle.num_views, config.loss).to(device)
    model.load_state_dict(model_state(bundle, device))
    model.eval()
    return model
