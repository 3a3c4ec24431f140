"""The benchmark's scenes as a user captures them, and one evaluation for every row of a scene.

- ``realistic`` toy rooms: ``sparis toy --realistic`` (exposure, white balance, vignetting, motion blur,
  noise, JPEG 85, SLAM-like pose errors); the method sees images and noisy poses only; evaluation
  uses the true poses and the exact depth's range (``eval/``).
- ``exact`` toy rooms: the unit-test mode (exact normals and depth as inputs, perfect poses); kept
  for comparison with earlier figures, labelled so, never a headline.
- ``cabinet``: the real TUM RGB-D capture in ``tests/fixtures/tum-fr3-cabinet`` (58 frames, RGB only
  as input); GT: a TSDF of all 58 sensor depths (``sparis fuse``: 2 cm voxels, 6 cm truncation,
  readings 0.3-4 m, seen by >= 3 frames), evaluated within that 4 m range.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from sparis.data.toy.capture import EFFECT_FIELDS, CaptureEffects, perturb_poses
from sparis.metrics.evaluate import Cameras, EvalConfig, evaluate_meshes, evaluation_points
from sparis.metrics.mesh import split_metrics

CABINET = Path(__file__).resolve().parent.parent / "tests" / "fixtures" / "tum-fr3-cabinet"
#: The cabinet GT's fusion range: beyond 4 m it holds nothing trustworthy, so nothing beyond counts.
CABINET_FAR = 4.0
#: The pose errors of ``--slam-poses`` on the cabinet: the realistic toy rooms' (1 cm, 0.5 degree RMS).
SLAM_POSES = CaptureEffects.realistic().without(*(n for n in EFFECT_FIELDS if n != "pose-noise"))
KEYS = ("fscore", "precision", "recall", "accuracy", "completeness", "chamfer_l1")
#: The parts of a toy room (z up, the room the GT mesh's box) a row's metrics are split into.
ROOM_PARTS = ("floor", "ceiling", "walls", "objects")


def room_parts(points: np.ndarray, box: np.ndarray, tolerance: float = 0.03) -> np.ndarray:
    """``(N,)`` index into :data:`ROOM_PARTS` of each ``(N, 3)`` point of a toy room whose walls,
    floor and ceiling are the faces of ``box (2, 3)``: within ``tolerance`` of the floor, the ceiling,
    a wall (pictures hang within it), else an object (furniture)."""
    lo, hi = box
    near_lo, near_hi = np.abs(points - lo) < tolerance, np.abs(points - hi) < tolerance
    part = np.full(len(points), 3)
    part[near_lo[:, :2].any(1) | near_hi[:, :2].any(1)] = 2
    part[near_hi[:, 2]] = 1
    part[near_lo[:, 2]] = 0
    return part


@dataclass
class Scene:
    """A prepared benchmark scene: what the method gets (``dataset``, ``views`` to keep) and what the
    evaluation uses (``gt_mesh``, the true cameras of every input frame by name, the depth range)."""

    name: str
    dataset: Path
    gt_mesh: Path
    names: list[str]
    K: np.ndarray
    c2w: np.ndarray
    width: int
    height: int
    far: float
    range_source: str
    views: int | None = None  #: views the job keeps (coverage sampling); None: all
    room: bool = False  #: a toy room: the metrics are split by :data:`ROOM_PARTS` too

    def cameras(self, selected_names: list[str]) -> Cameras:
        where = {n: i for i, n in enumerate(self.names)}
        idx = [where[n] for n in selected_names]
        return Cameras(self.K[idx], self.c2w[idx], self.width, self.height)

    def evaluate(self, mesh: trimesh.Trimesh, selected_names: list[str]) -> dict:
        """The F-score family of ``mesh`` (world frame, metres) seen by the selected views' true cameras."""
        gt = trimesh.load(self.gt_mesh, force="mesh", process=False)
        config = EvalConfig(far=self.far, range_source=self.range_source)
        cameras = self.cameras(selected_names)
        points = evaluation_points(mesh, gt, cameras, config)
        values = evaluate_meshes(mesh, gt, cameras, config, points)
        # an empty mesh has infinite distances: null in the JSON, not the non-standard Infinity
        finite = {k: round(float(values[k]), 4) if np.isfinite(values[k]) else None for k in KEYS}
        out = {**finite, "range_m": values["range_m"]}
        if self.room:
            pred, truth = points[0].points, points[1].points
            labels = room_parts(truth, gt.bounds)
            out["by_part"] = split_metrics(pred, truth, labels, ROOM_PARTS, config.threshold)
        return out


def toy_scene(
    folder: Path,
    seed: int,
    views: int,
    realistic: bool,
    width: int = 624,
    height: int = 468,
    tiny: bool = False,
) -> Scene:
    """Write a toy room (``tiny``: the test scene) into ``folder`` and describe it (``realistic``: as a
    phone captures it)."""
    from sparis.data.evaluation import read_eval
    from sparis.data.toy.export import write_toy_dataset
    from sparis.data.toy.scene import make_room, make_tiny
    from sparis.metrics.evaluate import sensor_range

    effects = CaptureEffects.realistic(seed=seed) if realistic else None
    room = make_tiny(views=views) if tiny else make_room(seed=seed, views=views, width=width, height=height)
    ds = write_toy_dataset(room, folder, effects)
    width, height = room.width, room.height
    if realistic:
        ev = read_eval(folder / "eval")
        names, K, c2w, depth = [f.name for f in ev.frames], ev.K, ev.c2w, ev.depth_maps()
    else:
        names = [f.name for f in ds.frames]
        K, c2w = np.stack([f.K for f in ds.frames]), np.stack([f.c2w for f in ds.frames])
        depth = [np.load(folder / str(f.depth)) for f in ds.frames]
    far = sensor_range(depth or [])
    assert far is not None
    kind = "realistic" if realistic else "exact normals"
    return Scene(
        f"toy {'tiny' if tiny else f'seed {seed}'}, {views} views, {width}x{height}, {kind}",
        folder,
        folder / "gt_mesh.ply",
        names,
        K,
        c2w,
        width,
        height,
        round(far, 3),
        "the exact depth's range (99.9th percentile)",
        room=True,
    )


def cabinet_scene(
    folder: Path,
    views: int = 20,
    window: tuple[int, int] | None = None,
    slam_seed: int | None = None,
    width: int | None = None,
) -> Scene:
    """The cabinet as RGB only (a copy of its transforms.json without depth, the images copied); with
    ``window`` (first, stop) only those frames of the arc, in capture order: a part of the walk, as a
    user's shorter capture would be. With ``slam_seed`` the method's poses are the motion-capture ones
    moved as a SLAM system's are (:data:`SLAM_POSES`, drawn with that seed); the scene's true poses, which
    the evaluation uses, stay the motion capture's. With ``width`` the images are scaled to that many
    pixels across (the height in proportion, area-averaged, saved as PNG) and the intrinsics with them:
    a capture at another sensor size, such as the held-out captures' 540 x 360."""
    from sparis.data.importers import load_dataset

    doc = json.loads((CABINET / "transforms.json").read_text())
    if window is not None:
        doc["frames"] = doc["frames"][window[0] : window[1]]
    for frame in doc["frames"]:
        frame.pop("depth_file_path", None)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "transforms.json").write_text(json.dumps(doc))
    # a copy, not a link: the importers refuse paths that resolve outside the dataset folder
    shutil.copytree(CABINET / "images", folder / "images", dirs_exist_ok=True)
    shutil.copyfile(CABINET / "gt_mesh.ply", folder / "gt_mesh.ply")
    if width is not None:
        _scale_images(doc, folder, width)
        (folder / "transforms.json").write_text(json.dumps(doc))
    ds = load_dataset(folder)
    c2w = np.stack([f.c2w for f in ds.frames])  # the motion capture's, in the importer's axes
    slam = ""
    if slam_seed is not None:
        # the noise turns each camera about its centre in the world frame: the same in any camera axes
        given = np.array([f["transform_matrix"] for f in doc["frames"]], dtype=np.float64)
        moved = perturb_poses(dataclasses.replace(SLAM_POSES, seed=slam_seed), given)
        for frame, pose in zip(doc["frames"], moved, strict=True):
            frame["transform_matrix"] = pose.tolist()
        (folder / "transforms.json").write_text(json.dumps(doc))
        slam = f", SLAM poses (seed {slam_seed})"
    part = f" frames {window[0]}-{window[1] - 1}" if window else ""
    return Scene(
        f"tum-fr3-cabinet{part}, {views} views{slam}",
        folder,
        folder / "gt_mesh.ply",
        [f.name for f in ds.frames],
        np.stack([f.K for f in ds.frames]),
        c2w,
        ds.frames[0].width,
        ds.frames[0].height,
        CABINET_FAR,
        "the GT's fusion range (sensor readings 0.3-4 m)",
        views=views,
    )


def true_depth(scene: Scene) -> dict[str, np.ndarray]:
    """The true z-depth map (metres) of every frame of a scene, by frame name: the realistic toys' exact
    depth (``eval/``, never an input), the cabinet's sensor depth, an exact toy's input depth."""
    from sparis.data.evaluation import read_eval
    from sparis.data.importers import load_dataset
    from sparis.data.readers import read_depth

    if (scene.dataset / "eval").is_dir():
        ev = read_eval(scene.dataset / "eval")
        maps = ev.depth_maps()
        assert maps is not None
        return {f.name: m for f, m in zip(ev.frames, maps, strict=True)}
    root = CABINET if (scene.dataset / "transforms.json").exists() else scene.dataset
    ds = load_dataset(root)
    maps = {f.name: read_depth(root / str(f.depth), ds.depth_scale) for f in ds.frames if f.depth}
    # the cabinet scaled (--cabinet-width): its priors' pixels are the scaled images'
    return {n: depth_at_size(m, scene.width, scene.height) for n, m in maps.items()}


def depth_at_size(depth: np.ndarray, width: int, height: int) -> np.ndarray:
    """``depth`` ``(H, W)`` read at the pixel centres of an image of ``width`` x ``height`` covering the
    same view (the nearest reading, not a mean: a mean across an edge is a depth nothing has; 0, no
    reading, stays 0). Unchanged at its own size."""
    h, w = depth.shape
    if (w, h) == (width, height):
        return depth
    cols = np.minimum(((np.arange(width) + 0.5) * w / width).astype(int), w - 1)
    rows = np.minimum(((np.arange(height) + 0.5) * h / height).astype(int), h - 1)
    return depth[rows[:, None], cols[None, :]]


def _scale_images(doc: dict, folder: Path, width: int) -> None:
    """Scale a nerfstudio ``doc``'s images in ``folder`` to ``width`` pixels across (PNG, area-averaged;
    the JPEGs are not encoded twice) and its intrinsics with them (nerfstudio's principal point counts
    from the first pixel's corner, so it scales as it is; docs/conventions.md)."""
    from PIL import Image

    s = width / doc["w"]
    height = round(doc["h"] * s)
    for frame in doc["frames"]:
        src = folder / frame["file_path"]
        with Image.open(src) as im:
            im.convert("RGB").resize((width, height), Image.Resampling.BOX).save(src.with_suffix(".png"))
        src.unlink()
        frame["file_path"] = str(Path(frame["file_path"]).with_suffix(".png"))
    sx, sy = width / doc["w"], height / doc["h"]
    doc.update(
        w=width,
        h=height,
        fl_x=doc["fl_x"] * sx,
        fl_y=doc["fl_y"] * sy,
        cx=doc["cx"] * sx,
        cy=doc["cy"] * sy,
    )


def pose_errors(bundle, scene: Scene, trained: np.ndarray | None = None) -> dict:
    """Median rotation (degrees) and position (cm) error of the selected views' poses against the true
    ones: as given, as the poses stage left them and, with ``trained`` ``(V, 4, 4)`` (every bundle view),
    as training's pose corrections left them."""
    where = {n: i for i, n in enumerate(scene.names)}
    views = bundle.sampling().selected.tolist()
    true = scene.c2w[[where[bundle.names[v]] for v in views]]

    def errors(c2w: np.ndarray) -> tuple[float, float]:
        rel = np.einsum("vji,vjk->vik", c2w[views, :3, :3], true[:, :3, :3])
        cos = np.clip((np.trace(rel, axis1=1, axis2=2) - 1) / 2, -1, 1)
        rot = np.degrees(np.arccos(cos))
        pos = np.linalg.norm(c2w[views, :3, 3] - true[:, :3, 3], axis=1) * 100
        return round(float(np.median(rot)), 3), round(float(np.median(pos)), 2)

    (r0, p0), (r1, p1) = errors(bundle.input_c2w), errors(bundle.c2w)
    out = {"rot_err_deg_input": r0, "rot_err_deg_used": r1, "pos_err_cm_input": p0, "pos_err_cm_used": p1}
    if trained is not None:
        out["rot_err_deg_trained"], out["pos_err_cm_trained"] = errors(trained)
    return out
