"""What a viewer needs of a job, as small files beside the bundle (``OUTPUT/viewer/``), written as each
stage finishes so a web page or a script sees a running job's cameras and priors before its mesh. The
service serves them as they are (``GET /v1/jobs/{id}/cameras`` ...; docs/web.md), so its API process
reads no bundle and imports no numpy work.

Files (all in the input world frame, metres, OpenCV camera axes; docs/conventions.md)::

    cameras.json      every input view: name, selected, K, c2w, size; the poses in use
    priors.json       per selected view: source view, counts, mean certainty, error against GT depth
    points.json       at most MAX_POINTS prior points lifted to 3D, with certainty (and error)
    view-I.json       view I's prior pixels: u, v, certainty, kind, error (null without GT depth)
    view-I.jpg        view I's image (undistorted), as training saw it
    losses.jsonl      the training's losses as it runs, one object a line (appended)
    losses.json       the finished training's history
    mesh_error.ply    the mesh coloured by its distance to the GT mesh (with a GT mesh only)
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from sparis.data.bundle import Bundle
from sparis.engine.checkpoint import is_trained, training_info
from sparis.mesh.codec import read_mesh
from sparis.metrics.depth import depth_at
from sparis.metrics.mesh import nearest, surface_points
from sparis.priors.codec import has_priors, read_priors

#: at most this many prior points in ``points.json`` (a browser draws them at once)
MAX_POINTS = 20000
#: error colour scale of ``mesh_error.ply`` and the prior pixels, metres (the F-score threshold)
ERROR_SCALE_M = 0.05
#: the error ramp: 0 -> green, half the scale -> yellow, the scale and beyond -> red (RGB 0..255)
ERROR_RAMP = ((26, 152, 80), (254, 224, 139), (215, 48, 39))
#: which files each finished stage (re)writes
WRITTEN_AFTER = {
    "sampling": ("cameras.json",),
    "poses": ("cameras.json",),
    "priors": ("priors.json", "points.json"),
    "training": ("losses.json",),
    "metrics": ("mesh_error.ply",),
}


def error_colours(error: np.ndarray, scale: float = ERROR_SCALE_M) -> np.ndarray:
    """``(N,)`` metres -> ``(N, 3)`` uint8 colours on :data:`ERROR_RAMP` (NaN: grey)."""
    t = np.clip(np.nan_to_num(error, nan=0.0) / scale, 0.0, 1.0) * 2.0
    ramp = np.asarray(ERROR_RAMP, dtype=np.float64)
    low = np.minimum(t.astype(int), 1)
    frac = (t - low)[:, None]
    colours = ramp[low] * (1 - frac) + ramp[low + 1] * frac
    colours[np.isnan(error)] = 160
    return np.round(colours).astype(np.uint8)


def _write_json(path: Path, value: Any) -> None:
    tmp = path.with_suffix(path.suffix + ".part")
    tmp.write_text(json.dumps(value, separators=(",", ":")))
    os.replace(tmp, path)  # a reader never sees half a file


def cameras(bundle: Bundle) -> dict[str, Any]:
    """Every input view with its intrinsics and the pose the method uses."""
    w, h = bundle.image_size
    selected = set(bundle.sampling().selected.tolist())  # written once sampling has run
    K, c2w = bundle.K, bundle.c2w
    views = [
        {
            "index": i,
            "name": name,
            "selected": i in selected,
            "K": np.round(K[i], 6).tolist(),
            "c2w": np.round(c2w[i], 6).tolist(),
        }
        for i, name in enumerate(bundle.names)
    ]
    return {"width": w, "height": h, "axes": "opencv", "units": "m", "views": views}


@dataclass(frozen=True)
class ViewPoints:
    """One view's priors of every kind: pixels ``(N, 2)``, z-depth, certainty, kind (0 triangulated, 1
    plane) and error against GT depth (``(N,)``, NaN where there is none); the source view (-1: none)."""

    pixel: np.ndarray
    depth: np.ndarray
    certainty: np.ndarray
    kind: np.ndarray
    error: np.ndarray
    source: int


def view_points(bundle: Bundle, depth: np.ndarray | None) -> dict[int, ViewPoints]:
    """Every view with priors, by bundle view index; ``depth`` ``(V, H, W)`` the input's depth maps."""
    priors = read_priors(bundle)
    out: dict[int, ViewPoints] = {}
    for v in sorted(set(priors.triangulated) | set(priors.plane)):
        tri, plane = priors.triangulated.get(v), priors.plane.get(v)
        parts = [(k, p) for k, p in ((0, tri), (1, plane)) if p is not None]
        pixel = np.concatenate([p.pixel for _, p in parts]).astype(np.float64).reshape(-1, 2)
        z = np.concatenate([p.depth for _, p in parts]).astype(np.float64)
        kind = np.concatenate([np.full(len(p.depth), k, np.int8) for k, p in parts])
        error = np.full(len(z), np.nan)
        if depth is not None and len(z):
            truth = depth_at(pixel, depth[v])
            error = np.where(np.isfinite(truth) & (truth > 0), np.abs(z - truth), np.nan)
        certainty = np.concatenate([p.certainty for _, p in parts]).astype(np.float64)
        out[v] = ViewPoints(pixel, z, certainty, kind, error, -1 if tri is None else int(tri.source))
    return out


def lift(K: np.ndarray, c2w: np.ndarray, pixel: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Pixels ``(N, 2)`` with z-depth ``(N,)`` -> ``(N, 3)`` world points (``K`` 3x3, ``c2w`` 4x4)."""
    cam = np.stack([(pixel[:, 0] - K[0, 2]) / K[0, 0], (pixel[:, 1] - K[1, 2]) / K[1, 1], np.ones(len(z))], 1)
    cam = cam * z[:, None]
    return cam @ c2w[:3, :3].T + c2w[:3, 3]


def _rounded(values: np.ndarray, digits: int) -> list[float | None]:
    return [None if np.isnan(x) else round(float(x), digits) for x in values]


def write_priors(bundle: Bundle, out: Path) -> None:
    """``priors.json``, ``points.json`` and each view's ``view-I.json`` / ``view-I.jpg``."""
    from PIL import Image

    depth = bundle.extra("depth") if bundle.has_extra("depth") else None
    per_view = view_points(bundle, depth)
    names, K, c2w = bundle.names, bundle.K, bundle.c2w
    summary, points, certainty, error, owner = [], [], [], [], []
    for v in bundle.sampling().selected.tolist():
        Image.fromarray(bundle.image(v)).save(out / f"view-{v}.jpg", quality=88)
        p = per_view.get(v)
        n = 0 if p is None else len(p.depth)
        err = np.zeros(0) if p is None else p.error[~np.isnan(p.error)]
        source = -1 if p is None else p.source
        summary.append(
            {
                "view": v,
                "name": names[v],
                "source": source,
                "source_name": names[source] if source >= 0 else None,
                "triangulated": 0 if p is None else int((p.kind == 0).sum()),
                "plane": 0 if p is None else int((p.kind == 1).sum()),
                "mean_certainty": round(float(p.certainty.mean()), 4) if p is not None and n else None,
                "median_error_m": round(float(np.median(err)), 4) if len(err) else None,
            }
        )
        if p is None:
            _write_json(out / f"view-{v}.json", {"view": v, "u": [], "v": [], "certainty": [], "kind": []})
            continue
        _write_json(
            out / f"view-{v}.json",
            {
                "view": v,
                "u": np.round(p.pixel[:, 0], 1).tolist(),
                "v": np.round(p.pixel[:, 1], 1).tolist(),
                "certainty": np.round(p.certainty, 3).tolist(),
                "kind": p.kind.tolist(),
                "error": _rounded(p.error, 4) if depth is not None else None,
            },
        )
        points.append(lift(K[v], c2w[v], p.pixel, p.depth))
        certainty.append(p.certainty)
        error.append(p.error)
        owner.append(np.full(n, v))
    _write_json(
        out / "priors.json",
        {"views": summary, "error_scale_m": ERROR_SCALE_M, "has_gt_depth": depth is not None},
    )
    xyz = np.concatenate(points) if points else np.zeros((0, 3))
    total = len(xyz)
    keep = np.sort(np.random.default_rng(0).permutation(total)[:MAX_POINTS])  # an even thinning, fixed
    cat = [np.concatenate(a)[keep] if a else np.zeros(0) for a in (certainty, error, owner)]
    _write_json(
        out / "points.json",
        {
            "total": total,
            "xyz": np.round(xyz[keep], 4).ravel().tolist(),
            "certainty": np.round(cat[0], 3).tolist(),
            "error": _rounded(cat[1], 4) if depth is not None else None,
            "view": cat[2].astype(int).tolist(),
        },
    )


def write_mesh_error(bundle: Bundle, out: Path) -> bool:
    """``mesh_error.ply``: the mesh with each vertex coloured by its distance to the GT surface (points
    1 cm apart) on the 0..5 cm ramp."""
    gt = bundle.gt_mesh()
    if gt is None:
        return False
    import trimesh

    mesh = read_mesh(bundle)
    # 1 cm apart; oversampled 1.5x, not 4x: the 4x sort held the GIL for 6 s on the test room (a job
    # process's heartbeat went silent) for 20 % more points
    truth = surface_points(trimesh.Trimesh(*gt, process=False), spacing=0.01, oversample=1.5)
    dist, _ = nearest(np.asarray(mesh.vertices), truth.points)
    rgba = np.c_[error_colours(dist), np.full(len(dist), 255, np.uint8)]
    coloured = trimesh.Trimesh(mesh.vertices, mesh.faces, vertex_colors=rgba, process=False)
    tmp = out / "mesh_error.part.ply"
    coloured.export(tmp)
    os.replace(tmp, out / "mesh_error.ply")
    return True


def write_losses(bundle: Bundle, out: Path) -> None:
    history = list(training_info(bundle).get("history", []))
    _write_json(out / "losses.json", {"history": history})


def write_after(bundle: Bundle, output: Path, stage: str) -> None:
    """Write what ``stage`` (just finished) gives a viewer into ``output/viewer``."""
    out = output / "viewer"
    out.mkdir(parents=True, exist_ok=True)
    if stage in ("sampling", "poses"):
        _write_json(out / "cameras.json", cameras(bundle))
    elif stage == "priors" and has_priors(bundle):
        write_priors(bundle, out)
    elif stage == "training" and is_trained(bundle):
        write_losses(bundle, out)
    elif stage == "metrics":
        write_mesh_error(bundle, out)


def write_missing(bundle: Bundle, output: Path) -> None:
    """After a run: write what a finished stage gives but ``output/viewer`` lacks (a bundle from before
    viewers, or a folder copied without it)."""
    out = output / "viewer"
    for stage, names in WRITTEN_AFTER.items():
        if bundle.is_complete(stage) and not all((out / n).exists() for n in names):
            write_after(bundle, output, stage)


def forget_from(output: Path, stage: str, order: tuple[str, ...], resumed: bool = False) -> None:
    """Before ``stage`` runs (again): remove what it and later stages wrote, so a viewer never shows a
    redone stage's old result beside a new one (cameras stay: the input's poses are still true). A
    ``resumed`` stage (interrupted, going on from its checkpoint) keeps its live loss log."""
    out = output / "viewer"
    later = order[order.index(stage) :]
    for name in later:
        for file in WRITTEN_AFTER.get(name, ()):
            if file != "cameras.json":
                (out / file).unlink(missing_ok=True)
    if "priors" in later:
        for path in [*out.glob("view-*.json"), *out.glob("view-*.jpg")]:
            path.unlink(missing_ok=True)
    if "training" in later and not (resumed and stage == "training"):
        (out / "losses.jsonl").unlink(missing_ok=True)


class LossLog:
    """Appends the training's losses to ``output/viewer/losses.jsonl`` as it runs, at most one line a
    ``every_s`` seconds (and the last). A resumed training appends to the lines it had."""

    def __init__(self, output: Path, every_s: float = 1.0):
        self.path = output / "viewer" / "losses.jsonl"
        self.every_s, self._last = every_s, -1e9

    def __call__(self, iteration: int, total: int, losses: dict[str, float], now: float) -> None:
        if not losses or (now - self._last < self.every_s and iteration < total):
            return
        self._last = now
        self.path.parent.mkdir(parents=True, exist_ok=True)
        line = {"iteration": iteration, **{k: round(float(v), 6) for k, v in losses.items()}}
        with open(self.path, "a") as fh:
            fh.write(json.dumps(line) + "\n")
