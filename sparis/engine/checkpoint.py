"""The codec of the ``training`` bundle group: no other module reads or writes it.

Layout (``docs/bundle.md``)::

    training/   checkpoint (B,) uint8: torch.save of model, optimiser, iteration and RNG states;
                attrs: config (the resolved :class:`ReconstructionConfig`, written when the stage starts),
                iteration, history (the last 400 loss rows), warm_start, final_losses, seconds,
                camera_corrections (where ``camera_opt`` learned pose corrections: per view, see
                :func:`trained_poses`)

The stored config is the one the checkpoint was trained with: a resumed run and everything that reads
the trained model (mesh, metrics, ``sparis mesh``) use it, whatever profile is asked for later.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
from collections.abc import Iterator
from typing import Any

import numpy as np
import torch
import zarr

from sparis.data.bundle import Bundle, BundleError, read_array, write_array
from sparis.engine.config import ReconstructionConfig, from_dict, to_dict
from sparis.geometry.pose_refine import corrected_poses

TRAINING = "training"


class TrainingRecord:
    """The ``training`` group of a running stage: checkpoints and statistics go through here."""

    def __init__(self, group: zarr.Group):
        self.group = group

    def checkpoint(self) -> bytes | None:
        """The last checkpoint's bytes, None before the first."""
        return read_array(self.group, "checkpoint").tobytes() if "checkpoint" in self.group else None

    @property
    def history(self) -> list[dict[str, float]]:
        return list(self.group.attrs.get("history", []))  # type: ignore[arg-type]

    def save(self, state: bytes, iteration: int, history: list[dict[str, float]]) -> None:
        if "checkpoint" in self.group:
            del self.group["checkpoint"]
        write_array(self.group, "checkpoint", np.frombuffer(state, dtype=np.uint8))
        self.group.attrs.update({"iteration": iteration, "history": history[-400:]})

    def update(self, **info: Any) -> None:
        """Plain-data statistics of the stage (warm start, final losses, seconds)."""
        self.group.attrs.update(info)


@contextlib.contextmanager
def training_stage(bundle: Bundle, config: ReconstructionConfig, device: str) -> Iterator[TrainingRecord]:
    """Run the training stage: an interrupted one keeps its checkpoint; ``config`` is recorded first (a
    resumed run reads it back with :func:`resumed_config` before it builds its model)."""
    with bundle.stage(TRAINING, resume=True, device=device) as group:
        if "config" not in group.attrs:
            group.attrs["config"] = to_dict(config)
        yield TrainingRecord(group)


def _group(bundle: Bundle, complete: bool) -> zarr.Group | None:
    if complete:
        return bundle.require(TRAINING)
    node = bundle.group.get(TRAINING) if bundle.status(TRAINING) != "missing" else None
    return node if isinstance(node, zarr.Group) else None


def stored_config(bundle: Bundle, device: str | None = None) -> ReconstructionConfig:
    """The config the bundle's (finished) training used; ``device`` replaces its device when given."""
    data = _group(bundle, complete=True).attrs.get("config")  # type: ignore[union-attr]
    if data is None:
        raise BundleError(f"{bundle.url}: the training stage recorded no config")
    return _on(from_dict(dict(data)), device)  # type: ignore[arg-type]


def resumed_config(bundle: Bundle, config: ReconstructionConfig) -> ReconstructionConfig:
    """``config``, or the config of an interrupted training stage that will be resumed (on ``config``'s
    device): a checkpoint only continues under the settings it was trained with."""
    group = _group(bundle, complete=False)
    if group is None or bundle.is_complete(TRAINING) or "config" not in group.attrs:
        return config
    return _on(from_dict(dict(group.attrs["config"])), config.train.device)  # type: ignore[arg-type]


def _on(config: ReconstructionConfig, device: str | None) -> ReconstructionConfig:
    if device is None:
        return config
    return dataclasses.replace(config, train=dataclasses.replace(config.train, device=device))


def model_state(bundle: Bundle, device: torch.device) -> dict[str, Any]:
    """The model weights of the training stage's last checkpoint (finished or interrupted)."""
    group = _group(bundle, complete=False)
    if group is None or "checkpoint" not in group:
        raise BundleError(f"{bundle.url}: stage 'training' has no checkpoint; run it first", "stage_missing")
    blob = read_array(group, "checkpoint").tobytes()
    return torch.load(io.BytesIO(blob), map_location=device, weights_only=False)["model"]


def is_trained(bundle: Bundle) -> bool:
    return bundle.is_complete(TRAINING)


def training_info(bundle: Bundle) -> dict[str, Any]:
    """The finished training stage's statistics (config, history, warm start, final losses, seconds)."""
    return dict(bundle.require(TRAINING).attrs)


def trained_poses(bundle: Bundle) -> np.ndarray | None:
    """``(V, 4, 4)`` the bundle's poses with the finished training's learned corrections applied (the
    views it did not learn keep theirs), or None where it learned none (``camera_opt`` off)."""
    recorded = training_info(bundle).get("camera_corrections")
    if not recorded:
        return None
    poses = bundle.c2w.copy()
    views = recorded["views"]
    corr = torch.as_tensor(recorded["corrections"], dtype=torch.float64)
    poses[views] = corrected_poses(torch.as_tensor(poses[views], dtype=torch.float64), corr).numpy()
    return poses
