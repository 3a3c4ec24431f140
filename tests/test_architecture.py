"""The house's structure as tests: imports run one way, each bundle group has one owner, one stage list."""

import ast
import re
from pathlib import Path

from service.store import STAGE_WEIGHTS, STAGES
from sparis.pipeline.stages import NAMES, WEIGHTS
from sparis.pipeline.stages import STAGES as REGISTRY

ROOT = Path(__file__).resolve().parents[1]
#: sparis/ subpackages, lowest first (docs/architecture.md): a module imports only from its own or lower.
LAYERS = [
    "geometry",
    "data",
    "mesh",
    "priors",
    "fields",
    "rendering",
    "models",
    "engine",
    "metrics",
    "pipeline",
]
#: The module that reads and writes each bundle group (its codec).
OWNERS = {
    "input": "sparis/data/bundle.py",
    "sampling": "sparis/data/bundle.py",
    "matches": "sparis/priors/codec.py",
    "poses": "sparis/data/bundle.py",
    "priors": "sparis/priors/codec.py",
    "training": "sparis/engine/checkpoint.py",
    "mesh": "sparis/mesh/codec.py",
    "metrics": "sparis/metrics/codec.py",
}


def _sources():
    for folder in ("sparis", "service", "benchmarks"):
        yield from sorted((ROOT / folder).rglob("*.py"))


def _imports(path: Path) -> list[str]:
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.append(node.module)
        elif isinstance(node, ast.Import):
            out += [a.name for a in node.names]
    return out


def test_imports_never_run_up_a_layer():
    assert set(LAYERS) == {p.name for p in (ROOT / "sparis").iterdir() if (p / "__init__.py").exists()}
    upward = []
    for path in (ROOT / "sparis").rglob("*.py"):
        rel = path.relative_to(ROOT / "sparis").parts
        if len(rel) < 2:
            continue
        for module in _imports(path):
            parts = module.split(".")
            if parts[0] == "sparis" and len(parts) > 1 and parts[1] in LAYERS:
                if LAYERS.index(parts[1]) > LAYERS.index(rel[0]):
                    upward.append(f"{path.relative_to(ROOT)} imports {module}")
    assert upward == []


def test_each_bundle_group_is_read_and_written_by_its_codec_only():
    names = "|".join(OWNERS)
    access = re.compile(
        rf"""(?:require|stage|is_complete|status|reset)\(\s*["']({names})["']"""
        rf"""|group(?:\.get\(|\[)\s*["']({names})["']"""
    )
    strays = []
    for path in _sources():
        rel = str(path.relative_to(ROOT))
        for m in access.finditer(path.read_text()):
            group = m.group(1) or m.group(2)
            if rel != OWNERS[group]:
                strays.append(f"{rel}: {m.group(0)}")
    assert strays == []
    # and the per-point arrays of the priors are named once, in their dataclasses
    assert '"pixel_src"' not in (ROOT / "sparis/pipeline/priors.py").read_text()


def test_one_stage_list():
    assert tuple(OWNERS) == NAMES
    assert STAGES == NAMES and STAGE_WEIGHTS == WEIGHTS
    assert abs(sum(WEIGHTS.values()) - 1.0) < 1e-9
    for n, stage in enumerate(REGISTRY):
        assert set(stage.inputs) <= set(NAMES[:n]), stage.name  # a stage reads only earlier ones


def test_a_pipeline_bundle_records_the_registry_order(tiny_dataset, tmp_path):
    from sparis.data.bundle import Bundle
    from sparis.pipeline.options import JobOptions
    from sparis.pipeline.run import reconstruct

    reconstruct(tiny_dataset.root, tmp_path, JobOptions(profile="smoke", matcher="sift", iterations=2))
    bundle = Bundle.open(tmp_path / "scene.zarr")
    assert bundle.stage_order == NAMES and all(bundle.is_complete(n) for n in NAMES)
