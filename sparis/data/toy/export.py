"""Write a toy scene as a dataset folder: native ``sparis.json``, nerfstudio ``transforms.json``, images,
z-depth maps, normal maps and the GT mesh (layout in docs/formats.md).

With capture effects (``sparis toy --realistic``) the folder holds what a user's capture holds: images
(JPEG, exposure, blur, noise...) and perturbed poses. The true poses and the exact depth and normal maps
go to ``eval/`` (``sparis.data.evaluation``), which no importer reads.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import cv2
import numpy as np

from sparis.data.dataset import Dataset, Frame
from sparis.data.evaluation import FOLDER as EVAL_FOLDER
from sparis.data.evaluation import EvalFrame, write_eval
from sparis.data.formats.native import write_native
from sparis.data.formats.nerfstudio import write_transforms
from sparis.data.formats.normals import write_normal_png
from sparis.data.toy.capture import CaptureEffects, apply_capture, draw_views, perturb_poses
from sparis.data.toy.render import render_view
from sparis.data.toy.scene import ToyScene

GT_MESH = "gt_mesh.ply"


def write_toy_dataset(scene: ToyScene, out: Path, effects: CaptureEffects | None = None) -> Dataset:
    """Render every view of ``scene`` and write the dataset folder ``out`` (created if needed).

    ``effects``: the capture model (None or all off: the exact renders, with depth and normal maps as
    inputs, for unit tests). With any effect on, depth and normals are written to ``eval/`` only.
    """
    out = Path(out)
    realistic = effects is not None and effects.any
    maps = out / EVAL_FOLDER if realistic else out
    for sub in ("depth", "normals"):
        (maps / sub).mkdir(parents=True, exist_ok=True)
    (out / "images").mkdir(parents=True, exist_ok=True)
    renders = [render_view(scene, view) for view in range(len(scene.c2w))]
    poses = scene.c2w
    captures = None
    if realistic:
        assert effects is not None
        typical = np.array(
            [float(np.median(r.depth[r.depth > 0])) if (r.depth > 0).any() else 2.0 for r in renders]
        )
        captures = draw_views(effects, scene.K, scene.c2w, scene.width, typical)
        poses = perturb_poses(effects, scene.c2w)
    suffix = ".jpg" if realistic and effects is not None and effects.jpeg_quality else ".png"
    frames, eval_frames = [], []
    for view, r in enumerate(renders):
        name = f"{view:04d}"
        image, depth, normal = f"images/{name}{suffix}", f"depth/{name}.npy", f"normals/{name}.png"
        rgb = r.rgb
        params: list[int] = []
        if captures is not None and effects is not None:
            rgb = apply_capture(rgb, captures[view], effects, np.random.default_rng([effects.seed, 5, view]))
            if effects.jpeg_quality:
                params = [cv2.IMWRITE_JPEG_QUALITY, int(effects.jpeg_quality)]
        if not cv2.imwrite(str(out / image), rgb[..., ::-1], params):
            raise OSError(f"could not write {out / image}")
        np.save(maps / depth, r.depth)
        write_normal_png(maps / normal, r.normals)
        frame = Frame(name, image, scene.K.copy(), poses[view].copy(), scene.width, scene.height)
        if not realistic:  # exact mode: the maps are inputs (unit tests use them)
            frame.depth, frame.normal = depth, normal
        frames.append(frame)
        eval_frames.append(
            EvalFrame(name, scene.K.copy(), scene.c2w[view].copy(), scene.width, scene.height, depth, normal)
        )
    if realistic:
        write_eval(maps, eval_frames, note="true cameras and exact maps of a sparis toy --realistic room")
    scene.gt_mesh().export(out / GT_MESH)
    source = {
        "generator": "sparis toy",
        "seed": scene.seed,
        "views": len(frames),
        "width": scene.width,
        "height": scene.height,
        "world": "metres, z up, floor at z = 0",
        **({"capture": dataclasses.asdict(effects)} if realistic and effects is not None else {}),
    }
    dataset = Dataset(out, frames, GT_MESH, source)
    write_native(dataset)
    write_transforms(_nerfstudio_depth(dataset))
    return dataset


def _nerfstudio_depth(dataset: Dataset) -> Dataset:
    """The dataset as nerfstudio should read it: nerfstudio multiplies every depth file, ``.npy`` too,
    by its ``depth_unit_scale_factor`` (1e-3 by default), so ``transforms.json`` names 16-bit PNGs in
    millimetres beside the ``.npy`` metres (0: no depth; beyond 65.535 m clipped)."""
    frames = []
    for frame in dataset.frames:
        if frame.depth and frame.depth.endswith(".npy"):
            depth = np.load(dataset.root / frame.depth)
            png = frame.depth.removesuffix(".npy") + ".png"
            mm = np.clip(np.round(np.nan_to_num(depth) * 1000.0), 0, 65535).astype(np.uint16)
            if not cv2.imwrite(str(dataset.root / png), mm):
                raise OSError(f"could not write {dataset.root / png}")
            frame = dataclasses.replace(frame, depth=png)
        frames.append(frame)
    return dataclasses.replace(dataset, frames=frames)
