"""Shared benchmark helpers: the machine record and toy-room bundles."""

from __future__ import annotations

import os
import platform
from pathlib import Path

import torch

from sparis.data.bundle import Bundle
from sparis.data.importers import load_dataset
from sparis.data.sampling import SamplingConfig
from sparis.data.toy.export import write_toy_dataset
from sparis.data.toy.scene import make_room
from sparis.pipeline.ingest import run_input
from sparis.pipeline.stages import NAMES
from sparis.pipeline.views import run_sampling


def machine() -> dict:
    return {
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "torch": torch.__version__,
        "torch_threads": torch.get_num_threads(),
        "device": "cuda" if torch.cuda.is_available() else "cpu",
    }


def toy_bundle(folder: Path, seed: int, views: int, width: int = 624, height: int = 468) -> Bundle:
    """Generate a toy room and bundle it with all its views (not timed by the callers)."""
    write_toy_dataset(make_room(seed=seed, views=views, width=width, height=height), folder / "data")
    bundle = Bundle.create(folder / "scene.zarr", stages=NAMES, overwrite=True)
    run_input(bundle, load_dataset(folder / "data"))
    run_sampling(bundle, SamplingConfig())
    return bundle
