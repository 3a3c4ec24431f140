"""Analytic surfaces of the toy rooms: exact ray casting and a matching triangle mesh.

World frame of the toy scenes: metres, z up, floor at z = 0. Each primitive answers
``hit(origins, dirs) -> t`` (ray distance to the first hit in front of the origin, ``inf`` for a miss)
and ``surface(points) -> (normals, uv, face)`` at hit points, where ``normals`` point into free space
(the side the camera sees), ``uv`` are surface coordinates in metres for texturing and ``face`` indexes the
primitive's materials. ``mesh()`` gives the ground-truth triangles, normals facing free space, and
``bounding_sphere()`` a ``(centre, radius)`` enclosing the primitive (to skip rays that cannot hit it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

_EPS = 1e-9
#: Segments around a cylinder's GT mesh: the chord error is r * (1 - cos(pi / n)), 0.1 mm at r = 0.3 m.
CYLINDER_SECTIONS = 128
#: Icosphere subdivisions of a sphere's GT mesh: about 0.3 mm error at r = 0.2 m.
SPHERE_SUBDIVISIONS = 5


def _rot_z(yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _slabs(o: np.ndarray, d: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit ray distances of an axis-aligned box: ``(N,)`` each."""
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        t0 = (lo - o) * inv
        t1 = (hi - o) * inv
    # 0 * inf is NaN for a ray on a slab plane: treat it as inside that slab.
    t0 = np.nan_to_num(t0, nan=-np.inf, posinf=np.inf, neginf=-np.inf)
    t1 = np.nan_to_num(t1, nan=np.inf, posinf=np.inf, neginf=-np.inf)
    near, far = np.minimum(t0, t1), np.maximum(t0, t1)
    t_in = np.maximum(np.maximum(near[:, 0], near[:, 1]), near[:, 2])
    t_out = np.minimum(np.minimum(far[:, 0], far[:, 1]), far[:, 2])
    return t_in, t_out


@dataclass(frozen=True)
class Room:
    """The inside of an axis-aligned box ``[0, size]``: floor (face 0), ceiling (1), walls (2-5)."""

    size: tuple[float, float, float]

    n_faces = 6

    def hit(self, o: np.ndarray, d: np.ndarray) -> np.ndarray:
        hi = np.asarray(self.size)
        _, t_exit = _slabs(o, d, np.zeros(3), hi)
        inside = np.all((o > 0) & (o < hi), axis=1)
        return np.where(inside & (t_exit > _EPS), t_exit, np.inf)

    def surface(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        hi = np.asarray(self.size)
        # Distance to each of the six planes; the nearest one is the face hit.
        dist = np.stack(
            [p[:, 2], hi[2] - p[:, 2], p[:, 0], hi[0] - p[:, 0], p[:, 1], hi[1] - p[:, 1]], axis=1
        )
        face = dist.argmin(axis=1)
        inward = np.array([[0, 0, 1], [0, 0, -1], [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], dtype=float)
        normals = inward[face]
        uv = np.where(
            (face <= 1)[:, None],
            p[:, [0, 1]],
            np.where((face <= 3)[:, None], p[:, [1, 2]], p[:, [0, 2]]),
        )
        return normals, uv, face

    def mesh(self) -> trimesh.Trimesh:
        box = trimesh.creation.box(bounds=[[0.0, 0.0, 0.0], list(self.size)])
        box.invert()  # seen from inside: normals point into the room
        return box

    def bounding_sphere(self) -> tuple[np.ndarray, float]:
        return np.asarray(self.size) / 2, float(np.inf)


@dataclass(frozen=True)
class Box:
    """A solid box rotated by ``yaw`` about +z around its centre."""

    center: tuple[float, float, float]
    half: tuple[float, float, float]
    yaw: float = 0.0

    n_faces = 1

    def _local(self, p: np.ndarray) -> np.ndarray:
        return (p - np.asarray(self.center)) @ _rot_z(self.yaw)

    def hit(self, o: np.ndarray, d: np.ndarray) -> np.ndarray:
        rot = _rot_z(self.yaw)
        h = np.asarray(self.half)
        t_in, t_out = _slabs(self._local(o), d @ rot, -h, h)
        return np.where((t_in <= t_out) & (t_in > _EPS), t_in, np.inf)

    def surface(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        local = self._local(p)
        h = np.asarray(self.half)
        axis = np.abs(np.abs(local) - h).argmin(axis=1)
        n_local = np.zeros_like(local)
        n_local[np.arange(len(p)), axis] = np.sign(local[np.arange(len(p)), axis])
        normals = n_local @ _rot_z(self.yaw).T
        other = np.array([[1, 2], [0, 2], [0, 1]])[axis]
        # Measured from a corner of the face, so a texture tile as big as the face shows once.
        uv = np.take_along_axis(local + h, other, axis=1) + 3.0 * axis[:, None]
        return normals, uv, np.zeros(len(p), dtype=np.int64)

    def bounding_sphere(self) -> tuple[np.ndarray, float]:
        return np.asarray(self.center), float(np.linalg.norm(self.half))

    def mesh(self) -> trimesh.Trimesh:
        transform = np.eye(4)
        transform[:3, :3] = _rot_z(self.yaw)
        transform[:3, 3] = self.center
        return trimesh.creation.box(extents=2.0 * np.asarray(self.half), transform=transform)


@dataclass(frozen=True)
class Cylinder:
    """A solid vertical cylinder with caps: axis through ``(x, y)``, from ``z0`` to ``z1``."""

    xy: tuple[float, float]
    z0: float
    z1: float
    radius: float

    n_faces = 1

    def hit(self, o: np.ndarray, d: np.ndarray) -> np.ndarray:
        c = np.asarray(self.xy)
        oxy, dxy = o[:, :2] - c, d[:, :2]
        a = (dxy**2).sum(1)
        b = 2.0 * (oxy * dxy).sum(1)
        cc = (oxy**2).sum(1) - self.radius**2
        disc = b**2 - 4 * a * cc
        with np.errstate(invalid="ignore", divide="ignore"):
            root = np.sqrt(np.where(disc >= 0, disc, np.nan))
            t_side = np.full(len(o), np.inf)
            for t in ((-b - root) / (2 * a), (-b + root) / (2 * a)):
                z = o[:, 2] + t * d[:, 2]
                ok = (t > _EPS) & (z >= self.z0) & (z <= self.z1)
                t_side = np.where(ok & (t < t_side), t, t_side)
            t_cap = np.full(len(o), np.inf)
            for zc in (self.z0, self.z1):
                t = (zc - o[:, 2]) / d[:, 2]
                q = oxy + t[:, None] * dxy
                ok = (t > _EPS) & ((q**2).sum(1) <= self.radius**2)
                t_cap = np.where(ok & (t < t_cap), t, t_cap)
        return np.minimum(t_side, t_cap)

    def surface(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        rel = p[:, :2] - np.asarray(self.xy)
        r = np.linalg.norm(rel, axis=1)
        d_side = np.abs(r - self.radius)
        d_top, d_bottom = np.abs(p[:, 2] - self.z1), np.abs(p[:, 2] - self.z0)
        side = d_side <= np.minimum(d_top, d_bottom)
        normals = np.zeros_like(p)
        normals[:, :2] = np.where(side[:, None], rel / np.maximum(r, _EPS)[:, None], 0.0)
        normals[:, 2] = np.where(side, 0.0, np.where(d_top < d_bottom, 1.0, -1.0))
        angle = np.arctan2(rel[:, 1], rel[:, 0])
        uv = np.where(side[:, None], np.stack([angle * self.radius, p[:, 2]], 1), rel + 5.0)
        return normals, uv, np.zeros(len(p), dtype=np.int64)

    def bounding_sphere(self) -> tuple[np.ndarray, float]:
        half_h = (self.z1 - self.z0) / 2
        return np.array([*self.xy, self.z0 + half_h]), float(np.hypot(self.radius, half_h))

    def mesh(self) -> trimesh.Trimesh:
        transform = np.eye(4)
        transform[:3, 3] = [self.xy[0], self.xy[1], (self.z0 + self.z1) / 2]
        return trimesh.creation.cylinder(
            radius=self.radius, height=self.z1 - self.z0, sections=CYLINDER_SECTIONS, transform=transform
        )


@dataclass(frozen=True)
class Sphere:
    """A solid sphere."""

    center: tuple[float, float, float]
    radius: float

    n_faces = 1

    def hit(self, o: np.ndarray, d: np.ndarray) -> np.ndarray:
        oc = o - np.asarray(self.center)
        b = (oc * d).sum(1)
        cc = (oc**2).sum(1) - self.radius**2
        disc = b**2 - cc
        with np.errstate(invalid="ignore"):
            root = np.sqrt(np.where(disc >= 0, disc, np.nan))
            t_near, t_far = -b - root, -b + root
        t = np.where(t_near > _EPS, t_near, np.where(t_far > _EPS, t_far, np.inf))
        return np.nan_to_num(t, nan=np.inf, posinf=np.inf)

    def surface(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        normals = (p - np.asarray(self.center)) / self.radius
        lon = np.arctan2(normals[:, 1], normals[:, 0])
        lat = np.arcsin(np.clip(normals[:, 2], -1.0, 1.0))
        return normals, np.stack([lon, lat], 1) * self.radius, np.zeros(len(p), dtype=np.int64)

    def bounding_sphere(self) -> tuple[np.ndarray, float]:
        return np.asarray(self.center), self.radius

    def mesh(self) -> trimesh.Trimesh:
        sphere = trimesh.creation.icosphere(subdivisions=SPHERE_SUBDIVISIONS, radius=self.radius)
        sphere.apply_translation(self.center)
        return sphere


Primitive = Room | Box | Cylinder | Sphere
