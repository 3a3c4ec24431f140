"""The options a user chooses for a job: one definition for the CLI, the pipeline and the job service.

Torch-free on purpose: the service's API process validates options and lists them (``GET /v1/options``)
without importing the method.
"""

from __future__ import annotations

import dataclasses
import json
import re
from dataclasses import dataclass, field
from typing import Any

from sparis.errors import SparisError

#: Method profiles (:data:`sparis.engine.config.PROFILES`; a test keeps the two lists equal).
PROFILE_NAMES = ("smoke", "fast", "paper")
#: Loss ablations (:data:`sparis.engine.config.ABLATIONS`; a test keeps the two lists equal).
ABLATION_NAMES = (
    "no_priors",
    "normals",
    "depth",
    "reprojection",
    "all",
    "no_epipolar_weight",
    "no_plane_priors",
    "no_surface_sdf",
    "no_stereo",
)
SAMPLING_NAMES = ("all", "uniform", "coverage")
MATCHER_NAMES = ("xfeat", "sift", "onnx")


def _opt(
    default: Any,
    help: str,
    choices: tuple[str, ...] | None = None,
    minimum: int | None = None,
    maximum: int | None = None,
    pattern: str | None = None,
):
    meta = {"help": help, "choices": choices, "minimum": minimum, "maximum": maximum, "pattern": pattern}
    if isinstance(default, dict):
        return field(default_factory=dict, metadata=meta)
    return field(default=default, metadata=meta)


#: torch devices by form; whether the machine that runs the job has it is checked there
DEVICE_PATTERN = r"^(auto|cpu|cuda|cuda:[0-9]{1,2}|mps)$"


@dataclass(frozen=True)
class JobOptions:
    """What a user chooses for a reconstruction (the CLI flags, the job service's ``options``)."""

    profile: str = _opt(
        "fast", "method profile: smoke (seconds), fast (CPU default), paper (GPU)", PROFILE_NAMES
    )
    views: int | None = _opt(None, "number of views to use (default: all)", minimum=2, maximum=10_000)
    sampling: str | None = _opt(
        None, "view sampling (default: coverage when views is set, else all)", SAMPLING_NAMES
    )
    matcher: str = _opt("xfeat", "matcher backend: xfeat (default), sift, onnx (user model)", MATCHER_NAMES)
    onnx_model: str | None = _opt(None, "path of the dense matcher model for matcher onnx (on the server)")
    #: the paper's schedule is 200k; a bound keeps one job from holding a slot for days
    iterations: int | None = _opt(
        None, "override the profile's training iterations", minimum=1, maximum=1_000_000
    )
    ablation: str | None = _opt(None, "a loss ablation of the paper's Table 3", ABLATION_NAMES)
    angular_filter: bool = _opt(True, "false: choose source views by most matches (ablation)")
    refine_poses: bool = _opt(True, "false: use the given poses as they are (no bundle adjustment)")
    device: str = _opt(
        "auto", "torch device: auto (cuda if available), cpu, cuda, cuda:N, mps", pattern=DEVICE_PATTERN
    )
    #: applied after the profile, the ablation and the options above (sparis.pipeline.configtree)
    config: dict[str, Any] = _opt(  # noqa: RUF009 (a field with a default_factory)
        {}, 'any field of the method config by its dotted name: {"loss.depth": 0.02} (sparis config show)'
    )


class OptionError(SparisError, ValueError):
    """An option a user gave is unknown or has a wrong value; ``field`` names it."""

    def __init__(self, code: str, field: str, message: str):
        super().__init__(code, message, field=field)


def _type_name(annotation: str) -> str:
    base = annotation.replace(" | None", "")
    return {"str": "string", "int": "integer", "bool": "boolean", "dict[str, Any]": "object"}[base]


def describe() -> list[dict[str, Any]]:
    """Every option: name, type, default, nullable, choices, minimum, maximum, pattern, help."""
    rows = []
    for f in dataclasses.fields(JobOptions):
        annotation = str(f.type)
        rows.append(
            {
                "name": f.name,
                "type": _type_name(annotation),
                "nullable": "None" in annotation,
                "default": getattr(JobOptions(), f.name),
                "choices": list(f.metadata["choices"]) if f.metadata["choices"] else None,
                "minimum": f.metadata["minimum"],
                "maximum": f.metadata["maximum"],
                "pattern": f.metadata["pattern"],
                "help": f.metadata["help"],
            }
        )
    return rows


def json_schema() -> dict[str, Any]:
    """The options object as JSON Schema (the service's OpenAPI document): what :func:`parse_options`
    accepts, beyond which a value is refused."""
    properties: dict[str, Any] = {}
    for row in describe():
        one: dict[str, Any] = {"type": row["type"], "description": row["help"]}
        if row["default"] is not None:
            one["default"] = row["default"]
        for key, name in (("choices", "enum"), ("minimum", "minimum"), ("maximum", "maximum")):
            if row[key] is not None:
                one[name] = row[key]
        if row["pattern"] is not None:
            one["pattern"] = row["pattern"]
        properties[row["name"]] = {"anyOf": [one, {"type": "null"}]} if row["nullable"] else one
    properties["config"] = {**properties["config"], **_config_schema()}
    return {"type": "object", "properties": properties, "additionalProperties": False}


def _config_schema() -> dict[str, Any]:
    from sparis.pipeline.configtree import OWNED_BY_OPTIONS, load_table

    kinds: dict[str, dict[str, Any]] = {
        "integer": {"type": "integer"},
        "number": {"type": "number"},
        "boolean": {"type": "boolean"},
        "string": {"type": "string", "maxLength": 1000},
        "numbers": {"type": "array", "items": {"type": "number"}},
        "off": {"type": "null"},
    }
    properties: dict[str, Any] = {}
    for name, row in load_table().items():
        if name in OWNED_BY_OPTIONS:
            continue
        one = json.loads(json.dumps(kinds[row["type"]]))  # a copy, nested items too
        target = one["items"] if row["type"] == "numbers" else one
        if "minimum" in row:
            target["minimum"] = row["minimum"]
        if "maximum" in row:
            target["maximum"] = row["maximum"]
        if row.get("choices"):
            one["enum"] = row["choices"]
        if row["help"]:
            one["description"] = row["help"]
        nullable = row["nullable"] and row["type"] != "off"
        properties[name] = {"anyOf": [one, {"type": "null"}]} if nullable else one
    return {"properties": properties, "additionalProperties": False}


def parse_options(values: dict[str, Any]) -> JobOptions:
    """Check user-given options (JSON-like) and build :class:`JobOptions`; raises :class:`OptionError`."""
    if not isinstance(values, dict):
        raise OptionError("invalid_options", "options", "must be a JSON object")
    known = {row["name"]: row for row in describe()}
    for name, value in values.items():
        row = known.get(name)
        if row is None:
            raise OptionError("unknown_option", name, f"unknown option (options are {', '.join(known)})")
        if value is None:
            if not row["nullable"]:
                raise OptionError("invalid_option", name, "may not be null")
            continue
        kind = row["type"]
        if kind == "object":
            values[name] = _config_overrides(value)
            continue
        ok = {
            "string": isinstance(value, str),
            "integer": isinstance(value, int) and not isinstance(value, bool),
            "boolean": isinstance(value, bool),
        }[kind]
        if not ok:
            raise OptionError("invalid_option", name, f"must be a {kind}, got {value!r}")
        if row["choices"] and value not in row["choices"]:
            raise OptionError("invalid_option", name, f"must be one of {row['choices']}, got {value!r}")
        if row["minimum"] is not None and value < row["minimum"]:
            raise OptionError("invalid_option", name, f"must be >= {row['minimum']}, got {value}")
        if row["maximum"] is not None and value > row["maximum"]:
            raise OptionError("invalid_option", name, f"must be <= {row['maximum']}, got {value}")
        if row["pattern"] and not re.fullmatch(row["pattern"], value):
            raise OptionError("invalid_option", name, f"must match {row['pattern']}, got {value[:100]!r}")
    options = JobOptions(**values)
    if options.matcher == "onnx" and not options.onnx_model:
        raise OptionError("invalid_option", "onnx_model", "matcher onnx needs onnx_model")
    _check_needs(options)
    return options


def _check_needs(options: JobOptions) -> None:
    """The parts a job's overrides switch on beside what they, or the options, switch off (the API's
    early check, without the dataclasses; ``configtree.apply`` checks the resolved config)."""
    from sparis.pipeline.configtree import ConfigError, check_needs, load_table, switched_on

    overrides, rows = options.config or {}, load_table()

    def is_on(name: str) -> bool:
        if name == "priors.poses" and not options.refine_poses:
            return False
        on = switched_on(overrides, name)
        return on if on is not None else rows[name]["on"]

    try:
        check_needs(is_on)
    except ConfigError as err:
        raise OptionError("invalid_option", f"config.{err.field}", err.message) from None


def _config_overrides(value: Any) -> dict[str, Any]:
    from sparis.pipeline.configtree import ConfigError, check_overrides

    try:
        return check_overrides(value)
    except ConfigError as err:
        field = "config" if err.field == "config" else f"config.{err.field}"
        raise OptionError("invalid_option", field, err.message) from None


def parse_pairs(pairs: list[str]) -> dict[str, Any]:
    """``key=value`` strings (command lines) as typed option values, by each option's declared type."""
    known = {row["name"]: row for row in describe()}
    values: dict[str, Any] = {}
    for pair in pairs:
        name, sep, text = pair.partition("=")
        name = name.strip().replace("-", "_")
        if not sep:
            raise OptionError("invalid_option", pair, "expected key=value")
        row = known.get(name)
        if row is None:
            values[name] = text  # parse_options names it as unknown
            continue
        if text.lower() in ("none", "null") and row["nullable"]:
            values[name] = None
        elif row["type"] == "integer":
            try:
                values[name] = int(text)
            except ValueError:
                raise OptionError("invalid_option", name, f"must be an integer, got {text!r}") from None
        elif row["type"] == "object":
            try:
                values[name] = json.loads(text)
            except ValueError:
                raise OptionError(
                    "invalid_option", name, f"must be a JSON object, got {text[:100]!r}"
                ) from None
        elif row["type"] == "boolean":
            if text.lower() not in ("true", "false", "1", "0", "yes", "no"):
                raise OptionError("invalid_option", name, f"must be true or false, got {text!r}")
            values[name] = text.lower() in ("true", "1", "yes")
        else:
            values[name] = text
    return values
