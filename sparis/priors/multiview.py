"""Multi-view depths for the priors: a point matched in three or more views is triangulated from all of
them and checked in each, instead of from the reference and source view alone.

A reference view's source is its nearest neighbour in direction (the angular filter), so far surfaces are
triangulated over a narrow angle: on realistic seed 7 the far walls' priors (4.2 m, 4.9 degrees) lay a
median 5.3 cm off, twice the rest. Their keypoint was often matched in other views too (the star tracks
of :mod:`sparis.priors.tracks`, under the refined poses): all of its rays together fix it over the widest
baseline, and an observation that disagrees (a wrong match) is found and left out.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
import torch

from sparis.geometry.camera import camera_rays, project
from sparis.geometry.pose_refine import Tracks
from sparis.geometry.triangulation import triangulate_rays

if TYPE_CHECKING:  # build.py holds this module's config: no import at run time
    from sparis.priors.build import ViewPriors


@dataclass(frozen=True)
class MultiViewConfig:
    """How tracks are triangulated and checked."""

    min_views: int = 3  #: views that see a track (its centre included), after outliers go
    max_reprojection_px: float = 1.5  #: an observation farther than this from the point is an outlier
    min_angle_deg: float = 2.0  #: the widest angle between a track's rays must reach this
    #: a prior whose multi-view point reprojects farther than this from its pixels (its own match
    #: was the outlier) is dropped
    drop_inconsistent: bool = True


@dataclass
class TrackPoints:
    """Triangulated tracks: world points keyed by their centre view and pixel there."""

    centre: np.ndarray  #: (P,) bundle view of each track's centre
    pixel: np.ndarray  #: (P, 2) float64 its exact pixel there (shared by every pair of that keypoint)
    point: np.ndarray  #: (P, 3) world point, metres
    views: np.ndarray  #: (P,) views whose observations agree with it (centre included)
    angle_deg: np.ndarray  #: (P,) the widest angle between those rays

    def lookup(self, centre: int, pixel: np.ndarray) -> np.ndarray:
        """``(N,)`` index of the track of ``centre``'s keypoint at each ``pixel`` ``(N, 2)``; -1: none."""
        mine = np.flatnonzero(self.centre == centre)
        table = {(float(x), float(y)): int(i) for i, (x, y) in zip(mine, self.pixel[mine], strict=True)}
        px = np.asarray(pixel, np.float64)
        return np.array([table.get((float(x), float(y)), -1) for x, y in px], np.int64)


def triangulate_tracks(
    tracks: Tracks, views: list[int], K: np.ndarray, c2w: np.ndarray, config: MultiViewConfig
) -> TrackPoints:
    """Every track triangulated from the observations that agree: each pair of its centre and another
    view proposes a point, the proposal most observations reproject onto within ``max_reprojection_px``
    wins (the centre among them), and the point is fitted to those (:func:`triangulate_rays`). A least
    squares fit over all observations cannot tell a wrong match: one of three pulls the others off
    more than itself. Tracks with fewer than ``min_views`` agreeing views or a widest angle under
    ``min_angle_deg`` are dropped.

    Args:
        tracks: star tracks (camera indices into ``views``); K ``(V, 3, 3)``, c2w ``(V, 4, 4)``: all views.
    """
    cam = np.asarray(views)
    P = len(tracks.centre)
    # one row per observation: the centre's first, then the others'
    view = np.concatenate([tracks.centre.numpy(), tracks.view.numpy()]).astype(np.int64)
    pixel = np.concatenate([tracks.pixel.double().numpy(), tracks.observed.double().numpy()])
    point = np.concatenate([np.arange(P), tracks.point.numpy()]).astype(np.int64)
    Kv = torch.as_tensor(K[cam], dtype=torch.float64)
    Tv = torch.as_tensor(c2w[cam], dtype=torch.float64)
    origins, dirs = camera_rays(Kv[view], Tv[view], torch.as_tensor(pixel)[:, None])
    o, d = origins[:, 0].numpy(), dirs[:, 0].numpy()
    order = np.argsort(point, kind="stable")  # each track's rows, its centre first
    starts = np.searchsorted(point[order], np.arange(P + 1))
    out: dict[str, list] = {k: [] for k in ("index", "point", "views", "angle")}
    cos_min = np.cos(np.deg2rad(config.min_angle_deg))
    for t in range(P):
        rows = order[starts[t] : starts[t + 1]]
        if len(rows) < config.min_views:
            continue
        hyp = _midpoints(o[rows[0]], d[rows[0]], o[rows[1:]], d[rows[1:]])  # (n - 1, 3)
        err = _reprojection(Kv[view[rows]].numpy(), Tv[view[rows]].numpy(), hyp, pixel[rows])  # (n-1, n)
        inl = err <= config.max_reprojection_px
        score = inl.sum(1) - np.where(inl, err, 0).sum(1) / (err.size + 1.0)  # most inliers, then least error
        score[~inl[:, 0]] = -1  # the centre must agree
        best = int(np.argmax(score))
        if score[best] < config.min_views - 1:
            continue
        use = rows[inl[best]]
        fit, ok = triangulate_rays(
            torch.as_tensor(o[use]), torch.as_tensor(d[use]), torch.zeros(len(use), dtype=torch.long), 1
        )
        if not ok[0]:
            continue
        X = fit[0].numpy()
        e = _reprojection(Kv[view[rows]].numpy(), Tv[view[rows]].numpy(), X[None], pixel[rows])[0]
        agree = rows[e <= config.max_reprojection_px]
        if len(agree) < config.min_views or e[0] > config.max_reprojection_px:
            continue
        to_cam = o[agree] - X
        to_cam /= np.linalg.norm(to_cam, axis=1, keepdims=True)
        cos = to_cam @ to_cam.T
        if cos.min() > cos_min:
            continue
        out["index"].append(t)
        out["point"].append(X)
        out["views"].append(len(agree))
        out["angle"].append(np.degrees(np.arccos(np.clip(cos.min(), -1, 1))))
    idx = np.asarray(out["index"], np.int64)
    return TrackPoints(
        cam[tracks.centre.numpy()[idx]],
        tracks.pixel.double().numpy()[idx],
        np.asarray(out["point"]).reshape(-1, 3),
        np.asarray(out["views"], np.int64),
        np.asarray(out["angle"]),
    )


def _midpoints(o: np.ndarray, d: np.ndarray, o2: np.ndarray, d2: np.ndarray) -> np.ndarray:
    """Midpoints of the closest points of ray ``(o, d)`` and each of rays ``o2, d2`` ``(M, 3)``."""
    w0 = o - o2
    b = d2 @ d
    dd, e = w0 @ d, (d2 * w0).sum(1)
    denom = np.maximum(1.0 - b * b, 1e-12)
    s, t = (b * e - dd) / denom, (e - b * dd) / denom
    return (o + s[:, None] * d + o2 + t[:, None] * d2) / 2


def _reprojection(K: np.ndarray, c2w: np.ndarray, X: np.ndarray, pixel: np.ndarray) -> np.ndarray:
    """``(M, N)`` pixel error of points ``X`` ``(M, 3)`` in cameras ``(N, 3, 3)``, ``(N, 4, 4)`` against
    ``pixel`` ``(N, 2)``; infinite behind a camera."""
    cam = np.einsum("nji,mnj->mni", c2w[:, :3, :3], X[:, None, :] - c2w[None, :, :3, 3])  # R^T (X - t)
    z = cam[..., 2]
    uv = np.einsum("nij,mnj->mni", K, cam)
    uv = uv[..., :2] / np.where(np.abs(z) > 1e-12, z, 1e-12)[..., None]
    err = np.linalg.norm(uv - pixel[None], axis=-1)
    return np.where(z > 0, err, np.inf)


def multiview_priors(
    priors: list[ViewPriors], points: TrackPoints, K: np.ndarray, c2w: np.ndarray, config: MultiViewConfig
) -> tuple[list[ViewPriors], dict[str, int]]:
    """The priors with the depths of their tracks' points where they have one.

    A pair ``(a, b)`` keeps view ``a``'s keypoint exactly, so a prior of view ``v`` with source ``s`` is
    found among the tracks of ``min(v, s)`` by its pixel there. Its depths become the point's z in ``v``
    and ``s``; if the point reprojects farther than ``max_reprojection_px`` from either pixel, the
    prior's own match is the outlier and the prior goes (``drop_inconsistent``).

    Returns:
        the priors and counts: ``multiview`` (priors given a track's depth), ``dropped``.
    """
    out, moved, dropped = [], 0, 0
    for p in priors:
        if not len(p.depth):
            out.append(p)
            continue
        v, s = p.view, p.source
        idx = points.lookup(v, p.pixel) if v < s else points.lookup(s, p.pixel_src)
        has = idx >= 0
        if not has.any():
            out.append(p)
            continue
        X = torch.as_tensor(points.point[idx[has]])
        depth, depth_src = p.depth.copy(), p.depth_src.copy()
        angle = p.angle_deg.copy()
        keep = np.ones(len(p.depth), bool)
        for view, pix, z_out in ((v, p.pixel, depth), (s, p.pixel_src, depth_src)):
            uv, z = project(torch.as_tensor(K[view]), torch.as_tensor(c2w[view]), X)
            err = np.linalg.norm(uv.numpy() - pix[has], axis=-1)
            z_out[has] = z.numpy()
            if config.drop_inconsistent:
                keep[np.flatnonzero(has)[(err > config.max_reprojection_px) | (z.numpy() <= 0)]] = False
        angle[has] = np.maximum(angle[has], points.angle_deg[idx[has]])
        moved += int((has & keep).sum())
        dropped += int((~keep).sum())
        q = replace(p, depth=depth.astype(np.float32), depth_src=depth_src.astype(np.float32))
        q = replace(q, angle_deg=angle.astype(np.float32))
        out.append(q.subset(keep))
    return out, {"multiview": moved, "dropped": dropped}
