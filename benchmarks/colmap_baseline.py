"""The classical pipeline a user would try first, on the same views as the method: COLMAP (pycolmap)
SIFT features, exhaustive matching, triangulation with the known poses, then Open3D's screened Poisson
on the triangulated points. The libraries' defaults throughout (Poisson depth 8, normals from 30 nearest
neighbours oriented towards the cameras that saw each point).

Needs the ``bench`` extra (``pip install -e '.[bench]'``: pycolmap, open3d-cpu); not a dependency of the
package itself.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np
import trimesh


def colmap_points(
    images: list[Path], K: np.ndarray, c2w: np.ndarray, width: int, height: int, workdir: Path
) -> tuple[np.ndarray, np.ndarray]:
    """Triangulated SIFT points ``(N, 3)`` and, per point, the mean unit direction ``(N, 3)`` towards
    the cameras that observed it.

    Args:
        images: image files (undistorted); K ``(V, 3, 3)`` pixel centres at integers; c2w ``(V, 4, 4)``
            OpenCV axes (COLMAP's too), metres.
    """
    import pycolmap

    workdir.mkdir(parents=True, exist_ok=True)
    image_dir = workdir / "images"
    image_dir.mkdir(exist_ok=True)
    names = []
    for i, src in enumerate(images):
        name = f"{i:04d}{Path(src).suffix}"
        target = image_dir / name
        if not target.exists():
            target.symlink_to(Path(src).resolve())
        names.append(name)
    database = workdir / "database.db"
    reader = pycolmap.ImageReaderOptions()
    reader.camera_model = "PINHOLE"
    # one camera per image, since real captures may change focal length; ours are shared by the caller
    reader.camera_params = ""
    pycolmap.extract_features(
        database,
        image_dir,
        image_names=names,
        camera_mode=pycolmap.CameraMode.PER_IMAGE,
        reader_options=reader,
    )
    pycolmap.match_exhaustive(database)
    rec = pycolmap.Reconstruction()
    db = pycolmap.Database.open(database)
    try:
        by_name = {img.name: img for img in db.read_all_images()}
        cameras = {cam.camera_id: cam for cam in db.read_all_cameras()}
        for i, name in enumerate(names):
            img = by_name[name]
            cam = cameras[img.camera_id]
            # COLMAP's pixel centres are at +0.5
            cam.params = np.array([K[i, 0, 0], K[i, 1, 1], K[i, 0, 2] + 0.5, K[i, 1, 2] + 0.5])
            cam.width, cam.height = width, height
            rec.add_camera_with_trivial_rig(cam)
            w2c = np.linalg.inv(c2w[i])
            image = pycolmap.Image(name=name, camera_id=cam.camera_id, image_id=img.image_id)
            rec.add_image_with_trivial_frame(image, pycolmap.Rigid3d(w2c[:3, :4]))
    finally:
        db.close()
    out = workdir / "sparse"
    out.mkdir(exist_ok=True)
    rec = pycolmap.triangulate_points(rec, database, image_dir, out)
    points, towards = [], []
    centres = {img.image_id: img.projection_center() for img in rec.images.values()}
    for p in rec.points3D.values():
        dirs = np.array([centres[e.image_id] - p.xyz for e in p.track.elements])
        dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
        points.append(p.xyz)
        towards.append(dirs.mean(0))
    if not points:
        return np.zeros((0, 3)), np.zeros((0, 3))
    return np.array(points), np.array(towards)


def poisson_mesh(points: np.ndarray, towards: np.ndarray) -> trimesh.Trimesh:
    """Open3D's screened Poisson (its defaults: depth 8) on points whose normals are estimated from their
    neighbours and flipped to face the cameras that saw them."""
    import open3d as o3d

    if len(points) < 10:
        return trimesh.Trimesh()
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    pcd.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(30))
    normals = np.asarray(pcd.normals)
    flip = (normals * towards).sum(1) < 0
    normals[flip] *= -1
    pcd.normals = o3d.utility.Vector3dVector(normals)
    mesh, _ = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(pcd)
    return trimesh.Trimesh(np.asarray(mesh.vertices), np.asarray(mesh.triangles), process=False)


def colmap_baseline(
    images: list[Path], K: np.ndarray, c2w: np.ndarray, width: int, height: int
) -> tuple[trimesh.Trimesh, dict]:
    """The baseline's mesh (world frame, metres) and what it took: points, seconds."""
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        points, towards = colmap_points(images, K, c2w, width, height, Path(tmp))
    sparse_s = time.perf_counter() - start
    mesh = poisson_mesh(points, towards)
    return mesh, {
        "points": len(points),
        "faces": len(mesh.faces),
        "sparse_s": round(sparse_s, 1),
        "seconds": round(time.perf_counter() - start, 1),
    }
