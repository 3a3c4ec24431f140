"""The zarr (v3) scene bundle: everything a job learns about a scene, one group per pipeline stage.

Schema (``docs/bundle.md`` describes every field)::

    SCENE.zarr/            attrs: schema_version, conventions, stage_order, stages, source, options,
                           normalisation
      input/               stage "input": rgb (V, H, W, 3) u8, K (V, 3, 3), c2w (V, 4, 4), optional depth,
                           normals, mask, gt_vertices, gt_faces; attrs: names, width, height, ...
      sampling/            stage "sampling": selected (K,), scores (K,), partner (K,), overlap (V, V)
      matches/             stage "matches" (sparis.priors.codec)
      poses/               stage "poses": c2w (V, 4, 4) the poses later stages use; attrs: refinement
      priors/, training/, mesh/, metrics/   later stages (each read and written by one codec)

A stage writes only its own group and marks itself complete last (``with bundle.stage(name) as group``):
a crash mid-stage leaves earlier stages intact, and re-running the stage starts its group afresh. The
stages and their order are data: the creator passes them (the pipeline's registry,
``sparis.pipeline.stages``) and the bundle keeps them in ``stage_order``.
Bundles open from a local path, an fsspec URL (``memory://``, ``s3://``, ...) or a ``.zip`` export.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime as dt
import zipfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, cast

import fsspec
import numpy as np
import zarr
import zarr.storage

from sparis.errors import SparisError
from sparis.geometry import conventions

#: 2: the stage order is stored in the bundle; plane priors and the training's config are stored.
#: 3: a ``poses`` stage (poses refined from the matches) between ``matches`` and ``priors``.
SCHEMA_VERSION = 3
POSES = "poses"
CONVENTIONS = {
    "units": conventions.UNITS,
    "camera_axes": conventions.CAMERA_AXES,
    "pose": "camera_to_world",
    "pixel_centre": conventions.PIXEL_CENTER_OFFSET,
    "depth": "z",
    "sdf_sign": "positive outside",
}


class BundleError(SparisError):
    """A bundle that is missing, of another schema, or lacks a stage that was asked for. Codes:
    ``bundle_not_found``, ``bundle_exists``, ``bundle_schema``, ``bundle_read_only``, ``bundle_corrupt``,
    ``stage_missing``."""

    def __init__(self, message: str, code: str = "bundle_corrupt"):
        super().__init__(code, message)


def _array(group: zarr.Group, name: str) -> zarr.Array:
    node = group[name]
    if not isinstance(node, zarr.Array):
        raise BundleError(f"{group.path}/{name} is not an array")
    return node


def _attr(node: zarr.Group | zarr.Array, key: str, default: Any = None) -> Any:
    return cast(Any, node.attrs.get(key, default))


def read_array(group: zarr.Group, name: str) -> np.ndarray:
    """The whole array ``name`` of a bundle group, as numpy."""
    return np.asarray(_array(group, name)[:])


def read_attr(node: zarr.Group | zarr.Array, key: str, default: Any = None) -> Any:
    """An attribute of a bundle group or array (plain JSON data)."""
    return _attr(node, key, default)


def _now() -> str:
    return dt.datetime.now(dt.UTC).isoformat(timespec="seconds")


@dataclass(frozen=True)
class Sampling:
    """The views a job uses: indices into ``input``, and why each was chosen."""

    method: str
    selected: np.ndarray  #: ``(K,)`` view indices, ascending
    scores: np.ndarray  #: ``(K,)`` score at selection (coverage: distance to views already chosen)
    partner: np.ndarray  #: ``(K,)`` index of the selected view it overlaps most (-1: none)
    overlap: np.ndarray  #: ``(V, V)`` estimated frustum overlap between all input views


class Bundle:
    """A scene bundle opened for reading or writing; see the module docstring for the layout."""

    def __init__(self, group: zarr.Group, url: str):
        self.group = group
        self.url = url

    # --- opening -----------------------------------------------------------------------------------

    @classmethod
    def create(
        cls,
        url: str | Path,
        stages: Sequence[str],
        overwrite: bool = False,
        storage_options: dict | None = None,
    ) -> Bundle:
        """Create an empty bundle whose groups are ``stages``, in run order (a later stage depends on the
        earlier ones); refuses to replace an existing bundle unless ``overwrite``.
        ``storage_options`` go to fsspec for a URL (s3: ``endpoint_url``, ``key``, ``secret``...)."""
        url = str(url)
        if not stages or len(set(stages)) != len(stages):
            raise ValueError(f"stages must be distinct names, got {list(stages)}")
        if not overwrite and _exists(url, storage_options):
            msg = f"{url}: a bundle already exists (pass overwrite to replace it)"
            raise BundleError(msg, "bundle_exists")
        group = zarr.open_group(url, mode="w", storage_options=_options(url, storage_options))
        attrs = {
            "schema_version": SCHEMA_VERSION,
            "conventions": CONVENTIONS,
            "stage_order": list(stages),
            "stages": {},
        }
        group.attrs.update(cast(Any, attrs))
        return cls(group, url)

    @classmethod
    def open(
        cls, url: str | Path, mode: Literal["r", "r+", "a"] = "r", storage_options: dict | None = None
    ) -> Bundle:
        """Open an existing bundle: a folder, an fsspec URL (with its ``storage_options``), or a ``.zip``
        made by :meth:`export_zip`."""
        url = str(url)
        try:
            if url.endswith(".zip"):
                if mode != "r":
                    raise BundleError(f"{url}: zip bundles are read-only", "bundle_read_only")
                group = zarr.open_group(zarr.storage.ZipStore(url, mode="r"), mode="r")
            else:
                group = zarr.open_group(url, mode=mode, storage_options=_options(url, storage_options))
        except (FileNotFoundError, zarr.errors.GroupNotFoundError, zipfile.BadZipFile) as err:
            raise BundleError(f"{url}: not a scene bundle ({err})", "bundle_not_found") from None
        version = group.attrs.get("schema_version")
        if version != SCHEMA_VERSION:
            raise BundleError(
                f"{url}: schema_version {version!r}, this Sparis reads {SCHEMA_VERSION} (run the job again)",
                "bundle_schema",
            )
        return cls(group, url)

    # --- stages ------------------------------------------------------------------------------------

    @property
    def stage_order(self) -> tuple[str, ...]:
        """The bundle's stages in run order."""
        return tuple(_attr(self.group, "stage_order", ()))

    def _later(self, name: str, inclusive: bool = False) -> tuple[str, ...]:
        order = self.stage_order
        if name not in order:
            raise ValueError(f"unknown stage {name!r}; stages are {order}")
        return order[order.index(name) + (0 if inclusive else 1) :]

    @property
    def stages(self) -> dict[str, dict[str, Any]]:
        return dict(_attr(self.group, "stages", {}))

    def status(self, stage: str) -> str:
        """``"complete"``, ``"running"`` (started, not finished: interrupted or running) or ``"missing"``."""
        return self.stages.get(stage, {}).get("status", "missing")

    def is_complete(self, stage: str) -> bool:
        return self.status(stage) == "complete"

    def _set_stage(self, stage: str, record: dict[str, Any]) -> None:
        stages = self.stages
        stages[stage] = record
        self.group.attrs["stages"] = cast(Any, stages)

    @contextlib.contextmanager
    def stage(self, name: str, resume: bool = False, **info: Any) -> Iterator[zarr.Group]:
        """Run a stage: its group is emptied, the stage marked running, and marked complete only at the end.

        Later stages depend on this one, so they are marked stale (their records removed) when it re-runs.
        With ``resume``, an interrupted (``running``) stage keeps what it wrote (training checkpoints).
        """
        later = self._later(name)
        keep = resume and self.status(name) == "running" and name in self.group
        if name in self.group and not keep:
            del self.group[name]
        stages = {k: v for k, v in self.stages.items() if k not in later}
        stages[name] = {"status": "running", "started": _now(), **info}
        self.group.attrs["stages"] = cast(Any, stages)
        node = self.group[name] if keep else self.group.create_group(name)
        assert isinstance(node, zarr.Group)
        yield node
        record = self.stages[name]
        record.update(status="complete", finished=_now())
        self._set_stage(name, record)

    def reset(self, stage: str) -> None:
        """Forget ``stage`` and every later one, so a resumed run redoes them (a restart from a stage)."""
        drop = self._later(stage, inclusive=True)
        for name in drop:
            if name in self.group:
                del self.group[name]
        self.group.attrs["stages"] = cast(Any, {k: v for k, v in self.stages.items() if k not in drop})

    def require(self, stage: str) -> zarr.Group:
        if not self.is_complete(stage):
            msg = f"{self.url}: stage {stage!r} is {self.status(stage)}; run it first"
            raise BundleError(msg, "stage_missing")
        group = self.group[stage]
        assert isinstance(group, zarr.Group)
        return group

    # --- typed accessors ---------------------------------------------------------------------------

    @property
    def names(self) -> list[str]:
        return list(_attr(self.require("input"), "names"))

    @property
    def files(self) -> list[str]:
        """Each view's image file, relative to the dataset folder it came from (``source["root"]``)."""
        return list(_attr(self.require("input"), "files"))

    @property
    def num_views(self) -> int:
        return len(self.names)

    @property
    def image_size(self) -> tuple[int, int]:
        """``(width, height)`` in pixels."""
        group = self.require("input")
        return int(_attr(group, "width")), int(_attr(group, "height"))

    def image(self, view: int) -> np.ndarray:
        """``(H, W, 3)`` uint8 RGB of one view (undistorted)."""
        return np.asarray(_array(self.require("input"), "rgb")[view])

    @property
    def K(self) -> np.ndarray:
        """``(V, 3, 3)`` intrinsics (pixels, after undistortion)."""
        return np.asarray(_array(self.require("input"), "K")[:])

    @property
    def c2w(self) -> np.ndarray:
        """``(V, 4, 4)`` camera-to-world poses the method uses (input world frame, OpenCV axes, metres):
        the ``poses`` stage's refined ones once it has run, the input's before."""
        if self.is_complete(POSES):
            return np.asarray(_array(self.group[POSES], "c2w")[:])  # type: ignore[arg-type]
        return self.input_c2w

    @property
    def input_c2w(self) -> np.ndarray:
        """``(V, 4, 4)`` the poses as the dataset gave them."""
        return np.asarray(_array(self.require("input"), "c2w")[:])

    def has_extra(self, name: str) -> bool:
        """Whether the input carries the optional array ``name`` (without reading it)."""
        return name in self.require("input")

    def extra(self, name: str, view: int | None = None) -> np.ndarray | None:
        """An optional input array (``depth``, ``normals``, ``mask``) for one view or all; None if absent."""
        group = self.require("input")
        if name not in group:
            return None
        arr = _array(group, name)
        return np.asarray(arr[view] if view is not None else arr[:])

    def gt_mesh(self) -> tuple[np.ndarray, np.ndarray] | None:
        """``(vertices (N, 3), faces (M, 3))`` of the GT mesh in the input world frame, if one was given."""
        group = self.require("input")
        if "gt_vertices" not in group:
            return None
        return np.asarray(_array(group, "gt_vertices")[:]), np.asarray(_array(group, "gt_faces")[:])

    @property
    def source(self) -> dict[str, Any]:
        return dict(_attr(self.group, "source", {}))

    @property
    def world_from_normalised(self) -> np.ndarray:
        """``(4, 4)`` normalised -> input world (set by the sampling stage from the selected cameras)."""
        norm = _attr(self.group, "normalisation")
        if norm is None:
            raise BundleError(f"{self.url}: no normalisation yet; run the sampling stage", "stage_missing")
        return np.asarray(norm["world_from_normalised"], dtype=np.float64)

    def sampling(self) -> Sampling:
        g = self.require("sampling")
        return Sampling(
            method=str(_attr(g, "method")),
            selected=np.asarray(_array(g, "selected")[:]),
            scores=np.asarray(_array(g, "scores")[:]),
            partner=np.asarray(_array(g, "partner")[:]),
            overlap=np.asarray(_array(g, "overlap")[:]),
        )

    # --- writers of the input and sampling groups (the stages decide what; these store it) ----------

    @contextlib.contextmanager
    def write_input(self, views: int, width: int, height: int) -> Iterator[InputWriter]:
        """Stage ``input``: store views one at a time (``rgb`` is chunked per view), then the rest."""
        with self.stage("input", views=views) as g:
            yield InputWriter(self, g, views, width, height)

    def write_sampling(
        self, sampling: Sampling, config: dict[str, Any], world_from_normalised: np.ndarray
    ) -> None:
        """Stage ``sampling``: the chosen views, their scores and the scene normalisation they fix."""
        with self.stage("sampling", method=sampling.method) as g:
            for name in ("selected", "scores", "partner", "overlap"):
                write_array(g, name, getattr(sampling, name))
            g.attrs.update({"method": sampling.method, "config": config})
            self.group.attrs["normalisation"] = {
                "world_from_normalised": np.asarray(world_from_normalised).tolist(),
                "scale": float(1.0 / world_from_normalised[0, 0]),
                "from": "camera centres of the selected views (MonoSDF)",
            }

    def write_poses(self, c2w: np.ndarray, info: dict[str, Any]) -> None:
        """Stage ``poses``: the camera poses every later stage uses (:attr:`c2w`), and how they were
        found (``info``: the refinement's statistics, or that the input's were kept)."""
        with self.stage(POSES) as g:
            write_array(g, "c2w", np.asarray(c2w, np.float64))
            g.attrs.update(info)

    def pose_info(self) -> dict[str, Any]:
        return dict(self.require(POSES).attrs)

    # --- export ------------------------------------------------------------------------------------

    def export_zip(self, path: str | Path) -> Path:
        """Write the whole bundle as one zip file (readable again with :meth:`open`)."""
        fs, root = fsspec.core.url_to_fs(self.url)
        root = root.rstrip("/")
        path = Path(path)
        with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_STORED) as zf:
            for file in sorted(fs.find(root)):
                zf.writestr(file[len(root) + 1 :], fs.cat_file(file))
        return path

    def summary(self) -> dict[str, Any]:
        """A plain-data summary for humans and the service (views, resolution, stages, metrics)."""
        out: dict[str, Any] = {"url": self.url, "schema_version": SCHEMA_VERSION, "stages": {}}
        for name in self.stage_order:
            out["stages"][name] = self.status(name)
        if self.is_complete("input"):
            out["views"] = self.num_views
            out["resolution"] = list(self.image_size)
            out["source_format"] = self.source.get("format")
            out["extras"] = [n for n in ("depth", "normals", "mask") if n in self.require("input")]
            out["gt_mesh"] = self.gt_mesh() is not None
        if self.is_complete("sampling"):
            s = self.sampling()
            out["sampling"] = {"method": s.method, "selected": s.selected.tolist()}
        return out


class InputWriter:
    """Stores what the input stage decodes (:meth:`Bundle.write_input`)."""

    def __init__(self, bundle: Bundle, group: zarr.Group, views: int, width: int, height: int):
        self.bundle, self.group = bundle, group
        self.rgb = group.create_array(
            "rgb", shape=(views, height, width, 3), dtype="uint8", chunks=(1, height, width, 3)
        )

    def image(self, view: int, rgb: np.ndarray) -> None:
        """``(H, W, 3)`` uint8 of one view, undistorted."""
        self.rgb[view] = rgb

    def extra(self, name: str, maps: np.ndarray) -> None:
        """``(V, H, W[, C])`` optional per-view maps: ``depth`` (z, metres), ``normals``, ``mask``."""
        write_array(self.group, name, maps, per_view=True)

    def cameras(self, K: np.ndarray, c2w: np.ndarray) -> None:
        write_array(self.group, "K", K)
        write_array(self.group, "c2w", c2w)

    def gt_mesh(self, vertices: np.ndarray, faces: np.ndarray) -> None:
        write_array(self.group, "gt_vertices", np.asarray(vertices, dtype=np.float64))
        write_array(self.group, "gt_faces", np.asarray(faces, dtype=np.int64))

    def describe(self, attrs: dict[str, Any], source: dict[str, Any]) -> None:
        """The views' names, files, size (``names``, ``files``, ``width``, ``height``, ...) and the source."""
        self.group.attrs.update(cast(Any, attrs))
        self.bundle.group.attrs["source"] = cast(Any, source)


def _options(url: str, storage_options: dict | None) -> dict | None:
    # zarr refuses storage options for a local path
    return storage_options if storage_options and "://" in url else None


def _exists(url: str, storage_options: dict | None = None) -> bool:
    fs, root = fsspec.core.url_to_fs(url, **(storage_options or {}))
    return bool(fs.exists(root.rstrip("/") + "/zarr.json"))


def write_array(group: zarr.Group, name: str, data: np.ndarray, per_view: bool = False) -> zarr.Array:
    """Store ``data`` under ``name``; per-view arrays are chunked one view per chunk."""
    data = np.ascontiguousarray(data)
    if per_view and data.ndim >= 1 and len(data):
        return group.create_array(name, data=data, chunks=(1, *data.shape[1:]))
    if data.size == 0:  # zarr cannot chunk an empty axis automatically
        return group.create_array(name, data=data, chunks=tuple(max(1, n) for n in data.shape))
    return group.create_array(name, data=data)


def write_records(group: zarr.Group, records: Sequence[Any]) -> None:
    """Store dataclass records (one per view) as columns: a scalar field (int, float, bool) becomes one
    ``(R,)`` array; an array field is concatenated over the records with ``<name>.offsets`` ``(R + 1,)``.
    Other fields (dicts, lists) are not stored; they must have defaults for :func:`read_records`."""
    if not records:
        group.attrs["records"] = 0
        return
    for f in dataclasses.fields(records[0]):
        values = [getattr(r, f.name) for r in records]
        if isinstance(values[0], np.ndarray):
            counts = [len(v) for v in values]
            write_array(group, f"{f.name}.offsets", np.concatenate([[0], np.cumsum(counts)]).astype(np.int64))
            write_array(group, f.name, np.concatenate(values))
        elif isinstance(values[0], bool | int | float | np.generic):
            write_array(group, f.name, np.asarray(values))
    group.attrs["records"] = len(records)


def read_records(group: zarr.Group, cls: type) -> list[Any]:
    """The records :func:`write_records` stored, as instances of the dataclass ``cls``."""
    count = int(_attr(group, "records", 0))
    if count == 0:
        return []
    columns: dict[str, list[Any]] = {}
    for f in dataclasses.fields(cls):
        if f.name not in group:
            continue
        data = read_array(group, f.name)
        if f"{f.name}.offsets" in group:
            off = read_array(group, f"{f.name}.offsets")
            columns[f.name] = [data[off[i] : off[i + 1]] for i in range(count)]
        else:
            columns[f.name] = data.tolist()
    return [cls(**{k: v[i] for k, v in columns.items()}) for i in range(count)]
