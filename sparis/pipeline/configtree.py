"""The job's whole config as one tree of dotted names, read from the dataclasses themselves: every field
of sampling, priors and reconstruction can be set the same way from the CLI (``--loss.depth 0.02``,
``--config FILE``), the service (``{"config": {"loss.depth": 0.02}}``) and Python.

Names: ``sampling.*`` (:class:`SamplingConfig`), ``priors.*`` (:class:`PriorConfig`, nested: ``priors.
matcher.max_keypoints``, ``priors.planes.max_planes``) and the :class:`ReconstructionConfig` fields at
the top (``field.*``, ``render.*``, ``loss.*``, ``train.*``, ``warm_start.*``, ``mesh.*``).

``config_fields.json`` beside this module is the same table as data (``python -m
sparis.pipeline.configtree`` writes it; a test keeps it current) so that the API process and the CLI's
argument parser check overrides without importing torch.
"""

from __future__ import annotations

import ast
import dataclasses
import functools
import inspect
import json
import math
import sys
import types
import typing
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

TABLE = Path(__file__).with_name("config_fields.json")
#: fields a job option already sets, with its checks (a device this machine has, a model that is not a
#: server path, views the dataset has, bounded iterations): set the option instead
OWNED_BY_OPTIONS = {
    "sampling.method": "sampling",
    "sampling.views": "views",
    "priors.matcher.backend": "matcher",
    "priors.matcher.onnx_model": "onnx_model",
    "priors.matcher.device": "device",
    "train.device": "device",
    "train.iterations": "iterations",
    "priors.use_angular_filter": "angular_filter",
}
#: the largest value of the fields that set a job's memory or time (one job must not hold a machine);
#: any other integer is at most GENERIC_MAX, any number at most GENERIC_MAX too
LIMITS: dict[str, float] = {
    "sampling.grid": 64,
    "priors.matcher.max_keypoints": 32768,
    "priors.matcher.onnx_max_matches": 200_000,
    "priors.all_pairs_up_to": 64,
    "priors.neighbours": 64,
    "priors.poses.iterations": 1000,
    "priors.poses.max_tracks": 200_000,
    "priors.geometry_normals.samples": 10_000,
    "field.grid.levels": 32,
    "field.grid.features": 16,
    "field.grid.log2_table": 24,
    "field.grid.max_resolution": 8192,
    "field.frequencies": 16,
    "field.hidden": 1024,
    "field.layers": 16,
    "field.feature_dim": 1024,
    "field.colour_hidden": 1024,
    "field.colour_layers": 16,
    "field.appearance_dim": 256,
    "render.coarse_samples": 1024,
    "render.fine_samples": 1024,
    "loss.eikonal_points": 65536,
    "train.rays": 65536,
    "train.prior_rays": 65536,
    "train.plane_rays": 65536,
    "warm_start.iterations": 100_000,
    "warm_start.points": 1 << 20,
    "warm_start.splat_radius": 64,
    "mesh.resolution": 2048,
    "mesh.chunk": 1 << 22,
}
GENERIC_MAX = 1_000_000
#: sizes that cannot be zero (other numbers are at least 0 where their default is)
MINIMA: dict[str, int] = {
    name: 1
    for name in (
        "sampling.grid",
        "priors.matcher.max_keypoints",
        "priors.planes.stride",
        "field.grid.levels",
        "field.grid.features",
        "field.grid.log2_table",
        "field.grid.base_resolution",
        "field.grid.max_resolution",
        "field.hidden",
        "field.layers",
        "field.feature_dim",
        "field.colour_hidden",
        "field.colour_layers",
        "render.coarse_samples",
        "loss.eikonal_points",
        "train.rays",
        "train.checkpoint_every",
        "warm_start.points",
        "mesh.chunk",
    )
} | {"mesh.resolution": 8}
#: parts that work only beside others: one switched on beside a part it needs switched off is an error,
#: not a silent skip (the photometric alignment runs after the bundle adjustment, at stereo depths)
NEEDS: dict[str, tuple[str, ...]] = {"priors.photometric": ("priors.poses", "priors.stereo")}
#: a value given as text (a CLI flag, an env) for these types
KINDS = ("integer", "number", "boolean", "string", "numbers")


class ConfigError(ValueError):
    """An override that names no field or holds a value its field cannot take; ``field`` is its name."""

    def __init__(self, field: str, message: str):
        super().__init__(f"{field}: {message}")
        self.field, self.message = field, message


@dataclass(frozen=True)
class JobConfig:
    """Everything one job runs with: what the options resolve to, plus any overrides."""

    sampling: Any
    priors: Any
    recon: Any

    def to_dict(self) -> dict[str, Any]:
        return {
            "sampling": dataclasses.asdict(self.sampling),
            "priors": dataclasses.asdict(self.priors),
            **dataclasses.asdict(self.recon),
        }


# --- the table ----------------------------------------------------------------------------------------


def _roots() -> dict[str, type]:
    from sparis.data.sampling import SamplingConfig
    from sparis.engine.config import ReconstructionConfig
    from sparis.priors.build import PriorConfig

    return {"sampling": SamplingConfig, "priors": PriorConfig, "": ReconstructionConfig}


def _comments(cls: type) -> dict[str, str]:
    """A dataclass's field comments (``#:`` after the field, or on the line above it)."""
    try:
        lines, _ = inspect.getsourcelines(cls)
    except (OSError, TypeError):
        return {}
    out: dict[str, str] = {}
    above = ""
    for line in lines:
        text = line.strip()
        if text.startswith("#:"):
            above = (above + " " + text[2:].strip()).strip()
            continue
        if text.startswith("#"):  # a plain comment (for the code's readers) is not the field's help
            continue
        try:
            node = ast.parse(text.split("#:")[0].strip() or "pass").body[0]
        except SyntaxError:
            above = ""
            continue
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            after = text.split("#:", 1)[1].strip() if "#:" in text else ""
            out[node.target.id] = after or above
        above = ""
    return out


def _kind(hint: Any) -> tuple[str | type, bool]:
    """(table kind or nested dataclass, nullable) of a field's type hint."""
    args = typing.get_args(hint)
    nullable = type(None) in args
    if isinstance(hint, types.UnionType) or typing.get_origin(hint) is typing.Union:
        rest = [a for a in args if a is not type(None)]
        hint = rest[0] if len(rest) == 1 else str
    if dataclasses.is_dataclass(hint):
        return hint, nullable  # type: ignore[return-value]
    if typing.get_origin(hint) is tuple:
        return "numbers", nullable
    kind = {bool: "boolean", int: "integer", float: "number", str: "string"}.get(hint, "string")
    return kind, nullable


def fields(cls: type, prefix: str = "") -> list[dict[str, Any]]:
    """Every leaf of a config dataclass: ``{"name", "type", "nullable", "default", "help"}``, with
    ``on`` for a part that can be switched off (type ``off``: whether it is on by default),
    ``maximum`` for numbers and ``choices`` for strings whose comment lists them (the class's own
    default; profiles change some, ``sparis config show`` prints them)."""
    rows: list[dict[str, Any]] = []
    hints = typing.get_type_hints(cls)
    notes = _comments(cls)
    defaults = cls()
    for f in dataclasses.fields(cls):
        name = f"{prefix}{f.name}"
        kind, nullable = _kind(hints[f.name])
        if isinstance(kind, type):
            if nullable:  # a part that can be switched off: `priors.poses null`
                rows.append(
                    {
                        "name": name,
                        "type": "off",
                        "nullable": True,
                        "default": None,
                        "on": getattr(defaults, f.name) is not None,  # the part's own default
                        "help": notes.get(f.name, ""),
                    }
                )
            rows.extend(fields(kind, f"{name}."))
            continue
        default: Any = getattr(defaults, f.name)
        help = notes.get(f.name, "")
        row: dict[str, Any] = {
            "name": name,
            "type": kind,
            "nullable": nullable,
            "default": list(default) if isinstance(default, tuple) else default,
            "help": help,
        }
        if kind in ("integer", "number", "numbers"):
            lowest = min(default) if kind == "numbers" and default else default
            if name in MINIMA or (isinstance(lowest, (int, float)) and lowest >= 0):
                row["minimum"] = MINIMA.get(name, 0)
            row["maximum"] = LIMITS.get(name, GENERIC_MAX)
        if kind == "string" and " | " in help:
            row["choices"] = choices(help)
        rows.append(row)
    return rows


def choices(help: str) -> list[str]:
    """The choices a string field's comment lists: ``xfeat: guided | lighterglue | star`` ->
    ``[guided, lighterglue, star]``; ``code (symmetric distance) | paper (Sampson)`` -> ``[code, paper]``."""
    parts = help.split(" | ")
    parts[0] = parts[0].rsplit(": ", 1)[-1]
    return [part.split()[0] for part in parts if part.split()]


def table() -> list[dict[str, Any]]:
    """The whole tree's leaves, named as overrides name them."""
    rows = []
    for root, cls in _roots().items():
        rows.extend(fields(cls, f"{root}." if root else ""))
    return rows


@functools.cache
def load_table() -> dict[str, dict[str, Any]]:
    """``config_fields.json`` by name: what the API and the CLI parser check overrides against (read
    once; not to be changed by callers)."""
    return {row["name"]: row for row in json.loads(TABLE.read_text())}


# --- values -------------------------------------------------------------------------------------------


def parse_text(row: dict[str, Any], text: str) -> Any:
    """A value written as text (a CLI flag) in its field's type."""
    if row["nullable"] and text.lower() in ("null", "none"):
        return None
    kind = row["type"]
    try:
        if kind == "boolean":
            if text.lower() not in ("true", "false", "1", "0", "yes", "no"):
                raise ValueError(text)
            return text.lower() in ("true", "1", "yes")
        if kind == "integer":
            return int(text)
        if kind == "number":
            return float(text)
        if kind == "numbers":
            return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ConfigError(row["name"], f"expected {kind}, got {text!r}") from None
    if kind == "off":
        raise ConfigError(row["name"], "only null switches this part off")
    return text


def check(row: dict[str, Any], value: Any) -> Any:
    """``value`` (JSON-like) if its field can take it; raises :class:`ConfigError`. Numbers are finite,
    and never negative where the default is not."""
    name, kind = row["name"], row["type"]
    if value is None:
        if not row["nullable"]:
            raise ConfigError(name, "may not be null")
        return None
    if kind == "off":
        raise ConfigError(name, "only null switches this part off; set its fields to change it")
    if name in OWNED_BY_OPTIONS:
        raise ConfigError(name, f"set the option {OWNED_BY_OPTIONS[name]!r} instead (it is checked there)")
    ok = {
        "boolean": isinstance(value, bool),
        "integer": isinstance(value, int) and not isinstance(value, bool),
        "number": isinstance(value, (int, float)) and not isinstance(value, bool),
        "string": isinstance(value, str),
        "numbers": isinstance(value, list)
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value),
    }[kind]
    if not ok:
        raise ConfigError(name, f"expected {kind}, got {value!r}")
    numbers = value if kind == "numbers" else [value] if kind in ("integer", "number") else []
    for v in numbers:
        if not math.isfinite(v):
            raise ConfigError(name, f"must be finite, got {v!r}")
        if "minimum" in row and v < row["minimum"]:
            raise ConfigError(name, f"must be >= {row['minimum']}, got {v!r}")
        if v > row.get("maximum", GENERIC_MAX):
            raise ConfigError(name, f"must be <= {row.get('maximum', GENERIC_MAX)}, got {v!r}")
    if kind == "string" and row.get("choices") and value not in row["choices"]:
        raise ConfigError(name, f"must be one of {row['choices']}, got {value[:100]!r}")
    if kind == "string" and len(value) > 1000:
        raise ConfigError(name, "too long")
    return value


def check_overrides(overrides: Any, rows: dict[str, dict[str, Any]] | None = None) -> dict[str, Any]:
    """Dotted overrides, each checked against the table (``config_fields.json`` unless given)."""
    if not isinstance(overrides, dict):
        raise ConfigError("config", 'must be a JSON object of dotted names: {"loss.depth": 0.02}')
    rows = load_table() if rows is None else rows
    out = {}
    for name, value in overrides.items():
        row = rows.get(name)
        if row is None:
            raise ConfigError(str(name), "no such config field (sparis config show lists them)")
        out[name] = check(row, value)
    return out


def check_needs(is_on: Callable[[str], bool]) -> None:
    """Raises :class:`ConfigError` where a part of :data:`NEEDS` is on and one it needs is off
    (``is_on``: whether the part of that dotted name is on)."""
    for part, needs in NEEDS.items():
        if is_on(part):
            for need in needs:
                if not is_on(need):
                    raise ConfigError(part, f"needs {need}, which this job switches off")


def switched_on(overrides: dict[str, Any], name: str) -> bool | None:
    """Whether ``overrides`` switch the part ``name`` on (a field of it set), off (it set to null), or
    neither (None: its default holds)."""
    if name in overrides and overrides[name] is None:
        return False
    return True if any(key.startswith(f"{name}.") for key in overrides) else None


def flatten(data: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A nested config file (``{"loss": {"depth": 0.02}}``) as dotted overrides; dotted keys stay."""
    out: dict[str, Any] = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flatten(value, f"{name}."))
        else:
            out[name] = value
    return out


def read_file(path: Path) -> dict[str, Any]:
    """A config file, YAML or JSON, nested or dotted, as checked dotted overrides."""
    text = Path(path).read_text()
    if Path(path).suffix.lower() in (".yaml", ".yml"):
        import yaml

        try:
            data = yaml.safe_load(text) or {}
        except yaml.YAMLError as err:
            raise ConfigError(str(path), f"not YAML ({err})") from None
    else:
        try:
            data = json.loads(text)
        except ValueError as err:
            raise ConfigError(str(path), f"not JSON ({err})") from None
    if not isinstance(data, dict):
        raise ConfigError(str(path), "must hold a mapping of config fields")
    return check_overrides(flatten(data))


def apply(config: JobConfig, overrides: dict[str, Any]) -> JobConfig:
    """``config`` with each dotted override set (checked first); parts switched off stay off unless
    one of their fields is set (then the part comes back with its defaults)."""
    rows = load_table()  # the dataclasses' table, kept current by a test: no source parsing per job
    checked = check_overrides(overrides, rows)
    parts = {"sampling": config.sampling, "priors": config.priors, "recon": config.recon}
    for name, value in checked.items():
        root, path = (
            (name.split(".", 1)[0], name.split(".")[1:])
            if name.startswith(("sampling.", "priors."))
            else ("recon", name.split("."))
        )
        parts[root] = _set(parts[root], path, value, rows[name])
    check_needs(lambda name: _get(parts, name) is not None)
    return JobConfig(**parts)


def _get(parts: dict[str, Any], name: str) -> Any:
    """The value of the dotted ``name`` in ``parts`` (roots sampling, priors, recon); None below a part
    that is off."""
    path = name.split(".")
    root, *path = path if path[0] in ("sampling", "priors") else ["recon", *path]
    obj = parts[root]
    for head in path:
        obj = None if obj is None else getattr(obj, head)
    return obj


def _set(obj: Any, path: list[str], value: Any, row: dict[str, Any]) -> Any:
    head = path[0]
    if len(path) == 1:
        if row["type"] == "numbers" and value is not None:
            value = tuple(float(v) for v in value)
        return dataclasses.replace(obj, **{head: value})
    child = getattr(obj, head)
    if child is None:  # switched off: a field set turns it back on, with its defaults
        kind, _ = _kind(typing.get_type_hints(type(obj))[head])
        child = kind()  # type: ignore[operator]
    return dataclasses.replace(obj, **{head: _set(child, path[1:], value, row)})


def main(argv: list[str]) -> int:
    path = Path(argv[0]) if argv else TABLE
    path.write_text(json.dumps(table(), indent=1) + "\n")
    print(f"wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
