"""Procedural toy rooms with exact ground truth, deterministic by seed.

A scene is a box room (floor, walls, ceiling) with furniture along its walls and a camera walk around
the room just inside the furniture: the capture a person makes walking round a room, each view looking
across it at the far walls and furniture, consecutive views overlapping.
World frame: metres, z up, floor at z = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import torch
import trimesh

from sparis.data.toy.primitives import Box, Cylinder, Primitive, Room, Sphere
from sparis.data.toy.textures import Material
from sparis.geometry.transforms import look_at

#: ScanNet's focal length at 624 x 468 (its 640 x 480 calibration, cropped), scaled with the width.
SCANNET_FOCAL_AT_624 = 577.87
UP = (0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Surface:
    """A primitive with one material per face (see ``Primitive.n_faces``)."""

    primitive: Primitive
    materials: tuple[Material, ...]
    label: str


@dataclass(frozen=True)
class Lighting:
    """Lambertian shading with one directional light, so colour does not depend on the view."""

    direction: tuple[float, float, float] = (0.35, -0.25, 0.9)  #: towards the light (normalised on use)
    ambient: float = 0.6  #: fraction of albedo lit regardless of orientation


@dataclass
class ToyScene:
    """The analytic scene and its cameras. ``K``: ``(3, 3)``; ``c2w``: ``(V, 4, 4)`` OpenCV axes."""

    surfaces: list[Surface]
    K: np.ndarray
    c2w: np.ndarray
    width: int
    height: int
    lighting: Lighting = field(default_factory=Lighting)
    exposure: np.ndarray | None = None  #: ``(V,)`` per-view gain, None for 1
    seed: int = 0

    @property
    def room(self) -> Room:
        return next(s.primitive for s in self.surfaces if isinstance(s.primitive, Room))

    def gt_mesh(self) -> trimesh.Trimesh:
        """Ground-truth triangle mesh of every surface (world frame, metres), normals facing free space."""
        mesh = trimesh.util.concatenate([s.primitive.mesh() for s in self.surfaces])
        assert isinstance(mesh, trimesh.Trimesh)
        return mesh


def scannet_intrinsics(width: int, height: int) -> np.ndarray:
    """``(3, 3)`` K like ScanNet's colour camera at this resolution, principal point at the image centre."""
    f = SCANNET_FOCAL_AT_624 * width / 624.0
    return np.array([[f, 0.0, (width - 1) / 2.0], [0.0, f, (height - 1) / 2.0], [0.0, 0.0, 1.0]])


def _wall_materials(rng: np.random.Generator) -> tuple[Material, ...]:
    floor = [
        Material("noise:11", tile_m=1.5, tint=(0.75, 0.55, 0.35)),
        Material("gravel", tile_m=1.2, tint=(0.8, 0.75, 0.7)),
        Material("grass", tile_m=1.5, tint=(0.6, 0.55, 0.45)),
    ][rng.integers(3)]
    ceiling = Material("paint:1", tint=(0.95, 0.95, 0.93))
    textured = [
        Material("brick", tile_m=1.6, tint=(0.9, 0.55, 0.45)),
        Material("noise:5", tile_m=2.0, tint=(0.7, 0.8, 0.9)),
        Material("text", tile_m=1.5, tint=(0.9, 0.9, 0.8)),
        Material("moon", tile_m=2.0, tint=(0.9, 0.85, 0.75)),
    ]
    rng.shuffle(textured)
    n_paint = int(rng.integers(1, 3))  # one or two nearly textureless walls
    paints = [Material(f"paint:{k}", tint=tuple(rng.uniform(0.75, 0.98, 3))) for k in range(2, 2 + n_paint)]
    walls = [*textured[: 4 - n_paint], *paints]
    rng.shuffle(walls)
    return (floor, ceiling, *walls)


def _object_material(rng: np.random.Generator) -> Material:
    name = rng.choice(
        [
            "astronaut",
            "coffee",
            "chelsea",
            "rocket",
            "hubble_deep_field",
            "immunohistochemistry",
            "retina",
            "coins",
            "camera",
            "noise:21",
            "noise:33",
            "gravel",
            "brick",
        ]
    )
    tint = (
        tuple(rng.uniform(0.6, 1.0, 3)) if name in ("coins", "camera", "gravel", "brick") else (1.0, 1.0, 1.0)
    )
    return Material(str(name), tile_m=float(rng.uniform(0.5, 1.0)), tint=tint)


def _wall_point(size: np.ndarray, wall: int, depth: float, along: float) -> tuple[float, float]:
    """Floor position ``depth`` metres from wall ``wall`` (0: x=0, 1: x=W, 2: y=0, 3: y=D), ``along`` it."""
    if wall == 0:
        return depth, along
    if wall == 1:
        return size[0] - depth, along
    if wall == 2:
        return along, depth
    return along, size[1] - depth


def _pictures(rng: np.random.Generator, size: np.ndarray, walls: list[int]) -> list[Surface]:
    """Two pictures on each of ``walls`` (the painted ones): bare walls are rare in real rooms, and a
    view of nothing but paint gives any matcher nothing to hold on to."""
    out = []
    for wall in walls:
        length = size[1] if wall < 2 else size[0]
        for half in (0, 1):
            w, h = rng.uniform(0.5, 0.9), rng.uniform(0.4, 0.7)
            along = rng.uniform(half * length / 2 + w / 2 + 0.1, (half + 1) * length / 2 - w / 2 - 0.1)
            x, y = _wall_point(size, wall, 0.012, along)
            yaw = 0.0 if wall < 2 else math.pi / 2
            box = Box((x, y, rng.uniform(1.0, 1.8)), (0.012, w / 2, h / 2), yaw)
            photo = str(rng.choice(["astronaut", "coffee", "chelsea", "rocket", "hubble_deep_field"]))
            out.append(Surface(box, (Material(photo, tile_m=max(w, h)),), "picture"))
    return out


def _furniture(rng: np.random.Generator, size: np.ndarray, count: int, band: float) -> list[Surface]:
    """Pieces along the walls, none overlapping and none in the band the cameras walk in."""
    out: list[Surface] = []
    pieces = 0
    taken: list[tuple[np.ndarray, float]] = []  # footprint discs on the floor: centre, radius
    kinds = ["cabinet", "table", "stool", "ball", "sofa", "frame", "column", "shelf"]
    attempts = 0
    while pieces < count and attempts < 400:
        attempts += 1
        kind = kinds[rng.integers(len(kinds))] if pieces >= 3 else ["table", "cabinet", "frame"][pieces]
        wall = int(rng.integers(4))  # 0: x=0, 1: x=W, 2: y=0, 3: y=D
        along_len = size[1] if wall < 2 else size[0]
        along = rng.uniform(0.5, along_len - 0.5)
        mat = _object_material(rng)

        def at(depth: float, along: float = along, wall: int = wall) -> tuple[float, float]:
            return _wall_point(size, wall, depth, along)

        yaw = 0.0 if wall < 2 else math.pi / 2
        if kind == "frame":  # a picture on the wall: thin, never on the floor
            w, h = rng.uniform(0.4, 0.9), rng.uniform(0.3, 0.7)
            x, y = at(0.015)
            z = rng.uniform(1.1, 1.9)
            piece = [Box((x, y, z), (0.015, w / 2, h / 2), yaw)]
            out.append(
                Surface(
                    piece[0],
                    (
                        Material(
                            str(rng.choice(["astronaut", "coffee", "chelsea", "rocket"])), tile_m=max(w, h)
                        ),
                    ),
                    "frame",
                )
            )
            pieces += 1
            continue
        if kind == "table":
            tw, td, th = rng.uniform(0.8, 1.4), rng.uniform(0.5, 0.8), rng.uniform(0.7, 0.8)
            radius = math.hypot(tw, td) / 2
        elif kind == "cabinet":
            tw, td, th = rng.uniform(0.5, 1.2), rng.uniform(0.35, 0.6), rng.uniform(0.8, 1.9)
            radius = math.hypot(tw, td) / 2
        elif kind == "sofa":
            tw, td, th = rng.uniform(1.4, 2.0), rng.uniform(0.7, 0.9), rng.uniform(0.4, 0.5)
            radius = math.hypot(tw, td) / 2
        elif kind == "shelf":
            tw, td, th = rng.uniform(0.6, 1.2), 0.3, 0.03
            radius = 0.0  # on the wall, above the floor
        elif kind in ("stool", "column"):
            r = rng.uniform(0.15, 0.3) if kind == "stool" else rng.uniform(0.1, 0.18)
            tw = td = 2 * r
            th = rng.uniform(0.4, 0.6) if kind == "stool" else size[2]
            radius = r
        else:  # ball
            r = rng.uniform(0.15, 0.3)
            tw = td = th = 2 * r
            radius = r
        depth = td / 2 + rng.uniform(0.02, max(0.03, band - td))
        if kind == "shelf":
            depth = td / 2
        x, y = at(depth)
        centre = np.array([x, y])
        if radius > 0 and any(np.linalg.norm(centre - c) < radius + r2 + 0.05 for c, r2 in taken):
            continue
        if radius > 0:
            taken.append((centre, radius))
        if kind in ("cabinet", "sofa"):
            prims: list[Primitive] = [Box((x, y, th / 2), (td / 2, tw / 2, th / 2), yaw)]
        elif kind == "shelf":
            prims = [Box((x, y, rng.uniform(1.0, 1.8)), (td / 2, tw / 2, th / 2), yaw)]
        elif kind == "table":
            leg = rng.uniform(0.025, 0.05)  # thin parts
            top = 0.04
            prims = [Box((x, y, th - top / 2), (td / 2, tw / 2, top / 2), yaw)]
            c, s = math.cos(yaw), math.sin(yaw)
            for sx in (-1, 1):
                for sy in (-1, 1):
                    lx, ly = sx * (td / 2 - leg), sy * (tw / 2 - leg)
                    prims.append(
                        Box(
                            (x + c * lx - s * ly, y + s * lx + c * ly, (th - top) / 2),
                            (leg / 2, leg / 2, (th - top) / 2),
                            yaw,
                        )
                    )
            ball_r = rng.uniform(0.06, 0.12)  # a small object on the table
            prims.append(Sphere((x, y, th + ball_r), ball_r))
        elif kind in ("stool", "column"):
            prims = [Cylinder((x, y), 0.0, th, radius)]
        else:
            prims = [Sphere((x, y, radius), radius)]
        for p in prims:
            out.append(Surface(p, (mat if not isinstance(p, Sphere) else _object_material(rng),), kind))
        pieces += 1
    return out


def camera_walk(rng: np.random.Generator, size: np.ndarray, views: int, ring: np.ndarray) -> np.ndarray:
    """Hand-held-like cameras: a loop just inside the furniture, 1.2-1.7 m high, looking into the room.

    Each camera looks across the room (through its middle, with some jitter) and down at the far side,
    so consecutive views overlap much and see the scene from positions ``2 pi ring / views`` apart.

    Args:
        ring: ``(2,)`` semi-axes of the elliptical loop around the room centre, metres.
    Returns:
        ``(views, 4, 4)`` c2w, OpenCV axes.
    """
    centre = size[:2] / 2
    phase = rng.uniform(0, 2 * math.pi)
    heights = np.clip(1.45 + 0.12 * np.cumsum(rng.normal(0, 0.6, views)) / max(1, math.sqrt(views)), 1.2, 1.7)
    poses = []
    for k in range(views):
        a = phase + 2 * math.pi * k / views
        pos = centre + ring * np.array([math.cos(a), math.sin(a)])
        heading = a + math.pi + rng.normal(0, math.radians(10))
        look = np.array([math.cos(heading), math.sin(heading)])
        target_xy = pos + look * (np.linalg.norm(pos - centre) + 0.4 * size[:2].min())
        target_z = rng.uniform(0.4, 1.0)
        eye = torch.tensor([pos[0], pos[1], heights[k]], dtype=torch.float64)
        target = torch.tensor([target_xy[0], target_xy[1], target_z], dtype=torch.float64)
        poses.append(look_at(eye, target, torch.tensor(UP, dtype=torch.float64)).numpy())
    return np.stack(poses)


def make_room(
    seed: int = 0, views: int = 20, width: int = 624, height: int = 468, exposure_jitter: float = 0.0
) -> ToyScene:
    """A procedural room: 3-6 m wide, 2.5-3 m high, 5-15 pieces of furniture, ``views`` cameras.

    Args:
        seed: everything (size, furniture, textures, cameras) follows from it.
        views: number of cameras on the walk.
        width, height: image size in pixels; intrinsics follow ScanNet's.
        exposure_jitter: standard deviation of a per-view gain (0: identical exposure).
    """
    if views < 1 or width < 8 or height < 8:
        raise ValueError("need views >= 1 and images of at least 8 x 8 pixels")
    rng = np.random.default_rng(seed)
    size = np.array([rng.uniform(3.0, 6.0), rng.uniform(3.0, 6.0), rng.uniform(2.5, 3.0)])
    band = min(1.0, 0.22 * size[:2].min())  # furniture stays within this distance of the walls
    walls = _wall_materials(rng)
    surfaces = [Surface(Room(tuple(size)), walls, "room")]
    surfaces += _furniture(rng, size, int(rng.integers(5, 16)), band)
    # Room faces 2-5 are the walls 0-3 of _wall_point.
    surfaces += _pictures(rng, size, [k for k, m in enumerate(walls[2:]) if m.texture.startswith("paint")])
    ring = np.maximum(size[:2] / 2 - band - 0.35, 0.3)  # cameras keep 0.35 m clear of the furniture
    c2w = camera_walk(rng, size, views, ring)
    exposure = None
    if exposure_jitter > 0:
        exposure = np.exp(rng.normal(0, exposure_jitter, views))
    return ToyScene(
        surfaces, scannet_intrinsics(width, height), c2w, width, height, exposure=exposure, seed=seed
    )


def make_tiny(views: int = 4, size: int = 32) -> ToyScene:
    """The tiny scene every test layer shares: a 2.4 m cube room, a ball and a box, ``views`` cameras
    close together looking at the same corner, ``size`` x ``size`` pixels."""
    room = Surface(Room((2.4, 2.4, 2.4)), _wall_materials(np.random.default_rng(0)), "room")
    ball = Surface(Sphere((1.7, 1.8, 0.35), 0.35), (Material("coffee", tile_m=1.0),), "ball")
    box = Surface(Box((0.7, 1.9, 0.3), (0.25, 0.25, 0.3), 0.4), (Material("astronaut", tile_m=0.8),), "box")
    poses = []
    for k in range(views):
        a = -0.25 + 0.5 * k / max(1, views - 1)
        eye = torch.tensor([1.2 + 0.5 * math.sin(a), 0.5, 1.5], dtype=torch.float64)
        target = torch.tensor([1.2 + 0.4 * math.sin(2 * a), 2.0, 0.6], dtype=torch.float64)
        poses.append(look_at(eye, target, torch.tensor(UP, dtype=torch.float64)).numpy())
    K = scannet_intrinsics(size, size)
    K[0, 0] = K[1, 1] = 0.8 * size  # a wider view than ScanNet's at this size
    return ToyScene([room, ball, box], K, np.stack(poses), size, size, seed=0)
