"""Textured meshes: the bake's time and the texture's PSNR on held-out views, beside the vertex colours
the pipeline writes. Needs a kept run (``python -m benchmarks.reconstruct --quick --keep DIR``); bakes
from every other selected view and renders the rest. Prints one JSON document.

    python -m benchmarks.texture DIR/realistic-7-20-all [--size 1024]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import trimesh

from benchmarks.common import machine
from sparis.data.bundle import Bundle
from sparis.metrics.visibility import hit_map
from sparis.pipeline.texture import TextureConfig, bake, psnr, render_texture, unwrap


def vertex_colour_render(mesh: trimesh.Trimesh, K, c2w, width: int, height: int):
    """The mesh seen by a camera with its vertex colours (nearest vertex of each hit)."""
    hits = hit_map(mesh, K, c2w, width, height, 1)
    mask = hits.tri >= 0
    _, nearest = mesh.kdtree.query(hits.points[mask])
    image = np.zeros((height, width, 3))
    image[mask] = np.asarray(mesh.visual.vertex_colors)[nearest, :3]
    return image, mask


def run(keep: Path, size: int) -> dict:
    bundle = Bundle.open(keep / "out" / "scene.zarr")
    mesh = trimesh.load(keep / "out" / "mesh.ply", force="mesh", process=False)
    selected = bundle.sampling().selected.tolist()
    train, held = selected[::2], selected[1::2]
    start = time.perf_counter()
    cut, uv = unwrap(mesh)
    unwrap_s = time.perf_counter() - start
    images = [bundle.image(v) for v in train]
    width, height = bundle.image_size
    coloured = []
    for v in held:
        image, mask = vertex_colour_render(mesh, bundle.K[v], bundle.c2w[v], width, height)
        coloured.append(psnr(image, bundle.image(v), mask))
    # side by side on the same atlas: the default bake, and the most frontal view alone without gains
    bakes = {}
    for name, config in (
        ("default", TextureConfig(size=size)),
        ("best_view_no_gains", TextureConfig(size=size, mode="best", gains=False)),
    ):
        start = time.perf_counter()
        atlas, seen = bake(cut, uv, images, bundle.K[train], bundle.c2w[train], config)
        bake_s = time.perf_counter() - start
        textured = []
        for v in held:
            image, mask = render_texture(cut, uv, atlas, bundle.K[v], bundle.c2w[v], width, height)
            textured.append(psnr(image, bundle.image(v), mask))
        bakes[name] = {
            "config": {"mode": config.mode, "sharpness": config.sharpness, "gains": config.gains},
            "bake_s": round(bake_s, 1),
            "texels_seen": round(seen, 4),
            "heldout_psnr_db": round(statistics.median(textured), 2),
            "per_view": [round(x, 2) for x in textured],
        }
    return {
        "benchmark": "texture",
        "machine": machine(),
        "run": str(keep),
        "faces": len(mesh.faces),
        "atlas": size,
        "bake_views": len(train),
        "heldout_views": len(held),
        "unwrap_s": round(unwrap_s, 1),
        "heldout_psnr_vertex_colours_db": round(statistics.median(coloured), 2),
        "vertex_colours_per_view": [round(x, 2) for x in coloured],
        "bakes": bakes,
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m benchmarks.texture", description=__doc__)
    p.add_argument("run", help="a folder that benchmarks.reconstruct --keep wrote for one row")
    p.add_argument("--size", type=int, default=1024, help="atlas side, texels")
    args = p.parse_args(argv)
    print(json.dumps(run(Path(args.run), args.size), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
