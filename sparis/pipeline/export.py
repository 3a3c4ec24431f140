"""``sparis export``: a scene bundle's views and cameras (the poses stage's refined ones once it ran) in
the layouts other tools read: nerfstudio, sdfstudio, COLMAP, the prior points as a point cloud, or the
cameras as JSON. Images are the bundle's (undistorted), so every camera is a plain pinhole."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from PIL import Image

from sparis.data.bundle import Bundle, BundleError
from sparis.data.dataset import Dataset, Frame
from sparis.data.formats.colmap import write_colmap
from sparis.data.formats.nerfstudio import write_transforms
from sparis.data.formats.sdfstudio import write_sdfstudio

TARGETS = ("nerfstudio", "sdfstudio", "colmap", "pointcloud", "cameras")


def bundle_dataset(bundle: Bundle, dest: Path, views: list[int]) -> Dataset:
    """``views`` of a bundle as a dataset folder in ``dest``: ``images/NAME.png`` and their cameras."""
    (dest / "images").mkdir(parents=True, exist_ok=True)
    K, c2w = bundle.K, bundle.c2w
    width, height = bundle.image_size
    frames = []
    for v in views:
        name = bundle.names[v]
        path = f"images/{name}.png"
        Image.fromarray(bundle.image(v)).save(dest / path)
        frames.append(Frame(name, path, K[v].copy(), c2w[v].copy(), width, height))
    return Dataset(dest, frames, source={"format": "sparis bundle", "bundle": str(bundle.url)})


def export(bundle: Bundle, dest: Path, target: str, selected_only: bool = True) -> list[Path]:
    """Write ``target``'s files into ``dest``; returns the main ones."""
    if target not in TARGETS:
        raise ValueError(f"unknown export target {target!r}; targets are {', '.join(TARGETS)}")
    dest.mkdir(parents=True, exist_ok=True)
    views = list(range(bundle.num_views))
    if selected_only:
        try:
            views = bundle.sampling().selected.tolist()
        except BundleError:  # not sampled yet: every view
            pass
    if target == "pointcloud":
        from sparis.pipeline.priors import export_prior_points

        return [export_prior_points(bundle, dest / "priors.ply")]
    if target == "cameras":
        return [write_cameras(bundle, dest / "cameras.json", views)]
    dataset = bundle_dataset(bundle, dest, views)
    if target == "nerfstudio":
        return [write_transforms(dataset, dest / "transforms.json")]
    if target == "sdfstudio":
        return [write_sdfstudio(dataset, dest / "meta_data.json")]
    model = dest / "sparse" / "0"
    model.mkdir(parents=True, exist_ok=True)
    write_colmap(dataset, model)
    return [model]


def write_cameras(bundle: Bundle, path: Path, views: list[int]) -> Path:
    """The cameras as JSON: our conventions (OpenCV axes, camera-to-world, metres, pixel centres at
    integer coordinates; docs/conventions.md), one entry per view."""
    K, c2w = bundle.K, bundle.c2w
    width, height = bundle.image_size
    doc = {
        "convention": "OpenCV axes (x right, y down, z forward), camera-to-world, metres, pixel centres "
        "at integer coordinates",
        "width": width,
        "height": height,
        "frames": [
            {"name": bundle.names[v], "K": np.asarray(K[v]).tolist(), "c2w": np.asarray(c2w[v]).tolist()}
            for v in views
        ],
    }
    path.write_text(json.dumps(doc, indent=1))
    return path
