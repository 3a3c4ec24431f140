"""The codecs of the ``matches`` and ``priors`` bundle groups: no other module reads or writes them.

Layout (``docs/bundle.md``)::

    matches/        pairs (M, 2), offsets (M + 1,), xy_a, xy_b (N, 2), certainty, weight (N,);
                    attrs: backend, config, seconds, pair_stats
    priors/         attrs: kinds, config, seconds, view_stats, summary
      triangulated/ one record per selected view (:class:`~sparis.priors.build.ViewPriors`, columns as
                    :func:`~sparis.data.bundle.write_records` stores them)
      plane/        one record per view with plane priors (:class:`~sparis.priors.planes.PlanePriors`),
                    ``views`` (R,) the view of each record
      normals       (K, H, W, 3) float16 estimated camera-frame normal maps of ``normal_views``
      stereo/       one record per view with stereo depths (:class:`~sparis.priors.mvs.StereoPriors`),
                    ``views`` (S,) the view of each record (absent in bundles from before it)

A prior kind is a subgroup of ``priors/`` and a field of :class:`PriorSet`; the loss term that uses it
is gated by its weight (docs/architecture.md: adding a prior type).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, cast

import numpy as np
import zarr

from sparis.data.bundle import Bundle, read_array, read_attr, read_records, write_array, write_records
from sparis.priors.build import PairMatches, ViewPriors
from sparis.priors.mvs import StereoPriors
from sparis.priors.planes import PlanePriors

MATCHES, PRIORS = "matches", "priors"
#: The prior kinds of a :class:`PriorSet`, as stored (subgroups of ``priors/``).
KINDS = ("triangulated", "plane", "stereo")


@dataclass
class PriorSet:
    """Every prior of a bundle, by kind and view (bundle view indices)."""

    triangulated: dict[int, ViewPriors] = field(default_factory=dict)  #: depth priors from the matches
    plane: dict[int, PlanePriors] = field(default_factory=dict)  #: depths of plane regions (normal maps)
    normals: dict[int, np.ndarray] = field(default_factory=dict)  #: estimated (H, W, 3) camera-frame maps
    drop_off_plane: bool = True  #: the plane config's rule, applied by :meth:`for_training`
    stereo: dict[int, StereoPriors] = field(default_factory=dict)  #: dense stereo depths (sparis.priors.mvs)

    def for_training(self, use_planes: bool, use_stereo: bool = False) -> PriorSet:
        """The priors a run uses: without plane (stereo) priors when their loss is off; with plane priors,
        less the triangulated priors inside a plane's region but off its plane when ``drop_off_plane``
        (mostly wrong: on seed 8, 75 % are off the GT depth by more than 3 %, against 1 % of those on
        their plane)."""
        stereo = dict(self.stereo) if use_stereo else {}
        if not use_planes:
            return PriorSet(dict(self.triangulated), {}, self.normals, self.drop_off_plane, stereo)
        tri = dict(self.triangulated)
        if self.drop_off_plane:
            for v, plane in self.plane.items():
                if v in tri and len(plane.off_plane):
                    keep = np.ones(len(tri[v].depth), bool)
                    keep[plane.off_plane] = False
                    tri[v] = tri[v].subset(keep)
        return PriorSet(tri, dict(self.plane), self.normals, self.drop_off_plane, stereo)

    def depth_points(self) -> list[ViewPriors]:
        """Each view's triangulated priors with its plane and stereo priors' pixels and depths appended
        (for fusion: the warm start's TSDF)."""
        out = []
        for v, pri in self.triangulated.items():
            extra = [p for p in (self.plane.get(v), self.stereo.get(v)) if p is not None]
            if extra:
                pri = replace(
                    pri,
                    pixel=np.concatenate([pri.pixel, *(p.pixel for p in extra)]),
                    depth=np.concatenate([pri.depth, *(p.depth for p in extra)]),
                )
            out.append(pri)
        return out


# --- matches -------------------------------------------------------------------------------------------


def write_matches(bundle: Bundle, result: list[PairMatches], info: dict[str, Any]) -> None:
    """Stage ``matches``: the pairs' matches, ragged (flat arrays + offsets), and ``info`` as attrs."""
    with bundle.stage(MATCHES, backend=info.get("backend")) as g:
        counts = np.array([len(p.certainty) for p in result], dtype=np.int64)
        write_array(g, "pairs", np.array([(p.a, p.b) for p in result], dtype=np.int32).reshape(-1, 2))
        write_array(g, "offsets", np.concatenate([[0], np.cumsum(counts)]).astype(np.int64))
        write_array(g, "xy_a", _cat([p.xy_a for p in result], (0, 2)))
        write_array(g, "xy_b", _cat([p.xy_b for p in result], (0, 2)))
        write_array(g, "certainty", _cat([p.certainty for p in result], (0,)))
        write_array(g, "weight", _cat([p.weight for p in result], (0,)))
        pair_stats = [{"pair": [p.a, p.b], "raw": p.raw, "inliers": len(p.certainty)} for p in result]
        g.attrs.update(cast(Any, {**info, "pair_stats": pair_stats}))


def read_matches(bundle: Bundle) -> list[PairMatches]:
    g = bundle.require(MATCHES)
    pairs, offsets = read_array(g, "pairs"), read_array(g, "offsets")
    xy_a, xy_b = read_array(g, "xy_a"), read_array(g, "xy_b")
    cert, weight = read_array(g, "certainty"), read_array(g, "weight")
    raw = [s["raw"] for s in read_attr(g, "pair_stats")]
    out = []
    for n, (a, b) in enumerate(pairs):
        s = slice(offsets[n], offsets[n + 1])
        out.append(PairMatches(int(a), int(b), xy_a[s], xy_b[s], cert[s], weight[s], int(raw[n])))
    return out


def match_info(bundle: Bundle) -> dict[str, Any]:
    """The matches stage's attrs (backend, config, seconds, pair_stats)."""
    return dict(bundle.require(MATCHES).attrs)


def _cat(arrays: list[np.ndarray], empty_shape: tuple[int, ...]) -> np.ndarray:
    return np.concatenate(arrays).astype(np.float32) if arrays else np.zeros(empty_shape, np.float32)


# --- priors --------------------------------------------------------------------------------------------


def write_priors(bundle: Bundle, priors: PriorSet, info: dict[str, Any]) -> None:
    """Stage ``priors``: every kind of ``priors`` and ``info`` (config, seconds, statistics) as attrs."""
    with bundle.stage(PRIORS) as g:
        tri = g.create_group("triangulated")
        write_records(tri, [_stored(p) for p in priors.triangulated.values()])
        plane = g.create_group("plane")
        write_records(plane, list(priors.plane.values()))
        write_array(plane, "views", np.array(list(priors.plane), dtype=np.int64))
        stereo = g.create_group("stereo")
        write_records(stereo, list(priors.stereo.values()))
        write_array(stereo, "views", np.array(list(priors.stereo), dtype=np.int64))
        if priors.normals:
            views = list(priors.normals)
            write_array(g, "normals", np.stack([priors.normals[v] for v in views]).astype(np.float16), True)
            g.attrs["normal_views"] = views
        g.attrs.update({**info, "kinds": list(KINDS)})


def _stored(p: ViewPriors) -> ViewPriors:
    # the arrays as float32 (the depth losses read them so); the candidates live in the view statistics
    arrays = ("pixel", "pixel_src", "depth", "depth_src", "certainty", "weight", "angle_deg")
    f32: dict[str, Any] = {name: np.asarray(getattr(p, name), np.float32) for name in arrays}
    return replace(p, candidates={}, **f32)


def has_priors(bundle: Bundle) -> bool:
    return bundle.is_complete(PRIORS)


def read_priors(bundle: Bundle) -> PriorSet:
    """The priors the priors stage stored (an empty set when the stage has not run)."""
    if not has_priors(bundle):
        return PriorSet()
    g = bundle.require(PRIORS)
    tri = read_records(_group(g, "triangulated"), ViewPriors)
    plane_group = _group(g, "plane")
    planes = read_records(plane_group, PlanePriors)
    plane_views = read_array(plane_group, "views").tolist()
    normals: dict[int, np.ndarray] = {}
    if "normals" in g:
        est = read_array(g, "normals")
        normals = {int(v): est[i].astype(np.float32) for i, v in enumerate(read_attr(g, "normal_views"))}
    stereo: dict[int, StereoPriors] = {}
    if "stereo" in g:
        stereo_group = _group(g, "stereo")
        views = read_array(stereo_group, "views").tolist()
        stereo = dict(zip(views, read_records(stereo_group, StereoPriors), strict=True))
    plane_config = (read_attr(g, "config", {}) or {}).get("planes") or {}
    return PriorSet(
        {p.view: p for p in tri},
        dict(zip(plane_views, planes, strict=True)),
        normals,
        bool(plane_config.get("drop_off_plane", True)),
        stereo,
    )


def prior_info(bundle: Bundle) -> dict[str, Any]:
    """The priors stage's attrs: config, seconds, ``view_stats`` (one row per view) and ``summary``."""
    return dict(bundle.require(PRIORS).attrs)


def _group(g: zarr.Group, name: str) -> zarr.Group:
    node = g[name]
    assert isinstance(node, zarr.Group)
    return node
