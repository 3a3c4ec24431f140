"""Write a toy scene as a dataset folder: native ``sparis.json``, nerfstudio ``transforms.json``, images,
z-depth maps, normal maps and the GT mesh (layout in docs/formats.md)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from sparis.data.dataset import Dataset, Frame
from sparis.data.formats.native import write_native
from sparis.data.formats.nerfstudio import write_transforms
from sparis.data.formats.normals import write_normal_png
from sparis.data.toy.render import render_view
from sparis.data.toy.scene import ToyScene

GT_MESH = "gt_mesh.ply"


def write_toy_dataset(scene: ToyScene, out: Path) -> Dataset:
    """Render every view of ``scene`` and write the dataset folder ``out`` (created if needed)."""
    out = Path(out)
    for sub in ("images", "depth", "normals"):
        (out / sub).mkdir(parents=True, exist_ok=True)
    frames = []
    for view in range(len(scene.c2w)):
        name = f"{view:04d}"
        r = render_view(scene, view)
        image, depth, normal = f"images/{name}.png", f"depth/{name}.npy", f"normals/{name}.png"
        if not cv2.imwrite(str(out / image), r.rgb[..., ::-1]):
            raise OSError(f"could not write {out / image}")
        np.save(out / depth, r.depth)
        write_normal_png(out / normal, r.normals)
        frames.append(
            Frame(
                name,
                image,
                scene.K.copy(),
                scene.c2w[view].copy(),
                scene.width,
                scene.height,
                depth=depth,
                normal=normal,
            )
        )
    scene.gt_mesh().export(out / GT_MESH)
    source = {
        "generator": "sparis toy",
        "seed": scene.seed,
        "views": len(frames),
        "width": scene.width,
        "height": scene.height,
        "world": "metres, z up, floor at z = 0",
    }
    dataset = Dataset(out, frames, GT_MESH, source)
    write_native(dataset)
    write_transforms(dataset)
    return dataset
