"""The ``sparis`` command line."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from sparis import __version__
from sparis.errors import SparisError
from sparis.progress import Console


class CliError(Exception):
    """A user error: printed as one line naming the file or option, exit status 2."""


def _positive(kind: str, minimum: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{kind} must be an integer, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"{kind} must be >= {minimum}, got {value}")
        return value

    return parse


#: Capture effects ``--realistic`` can switch off one by one (``sparis.data.toy.capture.EFFECT_FIELDS``).
EFFECT_SWITCHES = ("exposure", "white-balance", "vignetting", "blur", "noise", "jpeg", "pose-noise")


def _cmd_toy(args: argparse.Namespace) -> int:
    from sparis.data.toy.export import write_toy_dataset
    from sparis.data.toy.scene import make_room, make_tiny

    out = Path(args.out)
    if out.exists() and any(out.iterdir()) and not args.overwrite:
        raise CliError(f"{out}: folder exists and is not empty (pass --overwrite to write into it)")
    start = time.perf_counter()
    if args.tiny:
        scene = make_tiny(views=args.views or 4, size=args.width or 32)
    else:
        scene = make_room(
            seed=args.seed,
            views=args.views or 20,
            width=args.width or 624,
            height=args.height or 468,
            exposure_jitter=args.exposure_jitter,
        )
    effects = None
    if args.realistic:
        from sparis.data.toy.capture import CaptureEffects

        off = [name for name in EFFECT_SWITCHES if getattr(args, "no_" + name.replace("-", "_"))]
        effects = CaptureEffects.realistic(seed=args.capture_seed).without(*off)
    elif any(getattr(args, "no_" + name.replace("-", "_")) for name in EFFECT_SWITCHES):
        raise CliError("--no-<effect> switches need --realistic")
    dataset = write_toy_dataset(scene, out, effects)
    summary = {
        "output": str(out),
        "views": len(dataset.frames),
        "width": scene.width,
        "height": scene.height,
        "room_size_m": [round(float(v), 3) for v in scene.room.size],
        "surfaces": len(scene.surfaces),
        "realistic": effects is not None,
        "seconds": round(time.perf_counter() - start, 2),
    }
    print(json.dumps(summary))
    return 0


def _cmd_bundle(args: argparse.Namespace) -> int:
    from sparis.data.bundle import Bundle
    from sparis.data.importers import load_dataset
    from sparis.data.sampling import SamplingConfig
    from sparis.pipeline.ingest import run_input
    from sparis.pipeline.stages import NAMES
    from sparis.pipeline.views import run_sampling

    options = {"model": args.colmap_model} if args.colmap_model is not None else {}
    method = args.sampling or ("coverage" if args.views else "all")
    try:
        dataset = load_dataset(Path(args.input), format=args.format, **options)
        bundle = Bundle.create(args.output, stages=NAMES, overwrite=args.overwrite)
        run_input(bundle, dataset, gt_mesh=Path(args.gt_mesh) if args.gt_mesh else None)
        run_sampling(bundle, SamplingConfig(method=method, views=args.views))
    except ValueError as err:  # sampling options out of range
        raise CliError(f"--views/--sampling: {err}") from None
    print(json.dumps(bundle.summary()))
    return 0


def _cmd_info(args: argparse.Namespace) -> int:
    from sparis.data.bundle import Bundle
    from sparis.metrics.codec import read_metrics

    bundle = Bundle.open(args.bundle)
    summary = bundle.summary()
    if metrics := read_metrics(bundle):
        summary["metrics"] = metrics
    if args.json:
        print(json.dumps(summary, indent=1))
        return 0
    print(f"bundle      {summary['url']} (schema {summary['schema_version']})")
    if "views" in summary:
        w, h = summary["resolution"]
        print(f"input       {summary['views']} views, {w}x{h}, from {summary['source_format']}")
        gt = "yes" if summary["gt_mesh"] else "no"
        print(f"extras      {', '.join(summary['extras']) or 'none'}; GT mesh: {gt}")
    if "sampling" in summary:
        s = summary["sampling"]
        print(f"sampling    {s['method']}: {len(s['selected'])} views {s['selected']}")
    print("stages      " + ", ".join(f"{k} {v}" for k, v in summary["stages"].items()))
    for name, value in summary.get("metrics", {}).items():
        print(f"metric      {name} = {value}")
    return 0


def _cmd_priors(args: argparse.Namespace) -> int:
    from sparis.data.bundle import Bundle
    from sparis.geometry.pose_refine import PoseRefineConfig
    from sparis.pipeline.priors import export_prior_points, run_matches, run_poses, run_priors
    from sparis.priors.build import PriorConfig
    from sparis.priors.codec import prior_info
    from sparis.priors.matching import MatcherConfig

    matcher = MatcherConfig(
        backend=args.matcher,
        xfeat_matcher=args.xfeat_matcher,
        max_keypoints=args.max_keypoints,
        onnx_model=args.onnx_model,
        refine=not args.no_refine,
        device=args.device,
    )
    config = PriorConfig(
        matcher=matcher,
        epipolar_variant=args.epipolar_weight,
        use_angular_filter=not args.no_angular_filter,
        poses=None if args.no_refine_poses else PoseRefineConfig(),
    )
    bundle = Bundle.open(args.bundle, mode="a")
    console = Console(quiet=args.quiet)
    for step, run in [
        ("matches", lambda: run_matches(bundle, config, progress=console.pairs("matches"))),
        ("poses", lambda: run_poses(bundle, config)),
        (
            "priors",
            lambda: run_priors(bundle, config, Path(args.normal_model) if args.normal_model else None),
        ),
    ]:
        console.started(step)
        start = time.perf_counter()
        summary = run()
        console.finished(step, time.perf_counter() - start)
    if args.export_points:
        export_prior_points(bundle, Path(args.export_points))
    stats: list[dict] = list(prior_info(bundle)["view_stats"])
    if args.json:
        print(json.dumps({"summary": summary, "views": stats}))
        return 0
    print(
        f"{'view':>5} {'source':>6} {'filter':>6} {'pixels':>7} {'angle':>7} {'err med':>8} {'err p90':>8}"
        f" {'<5cm':>6}"
    )
    for row in stats:
        gt = row.get("gt", {})
        med, p90, near = gt.get("median_rel"), gt.get("p90_rel"), gt.get("within_5cm")
        print(
            f"{row['view']:>5} {row['source']:>6} {'ok' if row['angular_filter_passed'] else 'fallbk':>6} "
            f"{row['prior_pixels']:>7} {row['median_angle_deg'] or 0:>6.1f}d "
            f"{'' if med is None else f'{100 * med:.2f}%':>8} {'' if p90 is None else f'{100 * p90:.2f}%':>8}"
            f" {'' if near is None else f'{100 * near:.0f}%':>6}"
        )
    print(json.dumps(summary))
    return 0


def _cameras_from(path: Path):
    """Cameras and their depth maps (None when absent) from a bundle (``.zarr``/``.zip``/URL), an
    evaluation folder (``eval/cameras.json``: the true cameras) or any supported dataset folder."""
    from sparis.data.bundle import Bundle
    from sparis.data.evaluation import is_eval_folder, read_eval
    from sparis.data.importers import load_dataset
    from sparis.data.readers import read_depth
    from sparis.metrics.evaluate import Cameras

    if path.suffix in (".zarr", ".zip") or "://" in str(path):
        b = Bundle.open(path)
        w, h = b.image_size
        return Cameras(b.K, b.c2w, w, h), b.extra("depth")
    if is_eval_folder(path):
        ev = read_eval(path)
        return Cameras(ev.K, ev.c2w, ev.frames[0].width, ev.frames[0].height), ev.depth_maps()
    ds = load_dataset(path, check_images=False)
    f0 = ds.frames[0]
    depth = None
    if all(f.depth for f in ds.frames):
        depth = [read_depth(ds.root / str(f.depth), ds.depth_scale) for f in ds.frames]
    cams = Cameras(
        np.stack([f.K for f in ds.frames]), np.stack([f.c2w for f in ds.frames]), f0.width, f0.height
    )
    return cams, depth


def _cmd_evaluate(args: argparse.Namespace) -> int:
    from sparis.data.readers import load_mesh
    from sparis.metrics.evaluate import EvalConfig, evaluate_meshes, range_config

    pred, gt = load_mesh(Path(args.pred)), load_mesh(Path(args.gt))
    cameras, depth = _cameras_from(Path(args.cameras)) if args.cameras else (None, None)
    protocol = args.protocol or ("neuris" if cameras is not None else "none")
    if protocol != "none" and cameras is None:
        raise CliError(f"--protocol {protocol} needs --cameras INPUT")
    config = EvalConfig(protocol=protocol, threshold=args.threshold, near=args.near, far=args.far)
    if args.far is not None:
        config = dataclasses.replace(config, range_source="--far")
    config = range_config(config, depth)
    print(json.dumps(evaluate_meshes(pred, gt, cameras, config), indent=1))
    return 0


def _cmd_fuse(args: argparse.Namespace) -> int:
    from sparis.data.importers import load_dataset
    from sparis.data.readers import read_depth
    from sparis.mesh.fusion import fuse_depth_maps

    ds = load_dataset(Path(args.input), check_images=False)
    missing = [f.name for f in ds.frames if not f.depth]
    if missing:
        raise CliError(f"{args.input}: frames without depth maps: {missing[:5]}")
    depth = np.stack([read_depth(ds.root / str(f.depth), ds.depth_scale) for f in ds.frames])
    start = time.perf_counter()
    mesh = fuse_depth_maps(
        depth,
        np.stack([f.K for f in ds.frames]),
        np.stack([f.c2w for f in ds.frames]),
        voxel=args.voxel,
        truncation=args.truncation,
        depth_range=(args.near, args.far),
        min_observations=args.min_observations,
    )
    if len(mesh.faces) == 0:
        raise CliError(f"{args.input}: the fused depth has no surface")
    mesh.export(args.output)
    summary = {
        "output": args.output,
        "views": len(ds.frames),
        "faces": len(mesh.faces),
        "area_m2": round(float(mesh.area), 3),
        "voxel_m": args.voxel,
        "truncation_m": args.truncation,
        "depth_range_m": [args.near, args.far],
        "min_observations": args.min_observations,
        "seconds": round(time.perf_counter() - start, 1),
    }
    print(json.dumps(summary))
    return 0


def _job_options(args: argparse.Namespace):
    """The job's options from the generated flags (the service's names), ``--config FILE`` and the
    dotted config flags (which win over the file), checked as the service checks them."""
    from sparis.pipeline.configtree import ConfigError, load_table, parse_text, read_file
    from sparis.pipeline.options import describe, parse_options, parse_pairs

    pairs = [
        f"{row['name']}={v}"
        for row in describe()
        if (v := getattr(args, f"opt_{row['name']}", None)) is not None
    ]
    values = parse_pairs(pairs)
    for legacy in ("angular_filter", "refine_poses"):  # --no-angular-filter, --no-refine-poses
        if getattr(args, f"no_{legacy}", False):
            values[legacy] = False
    try:
        overrides = read_file(Path(args.config)) if args.config else {}
        rows = load_table()
        for name, row in rows.items():
            text = getattr(args, f"cfg:{name}", None)
            if text is not None:
                overrides[name] = parse_text(row, text)
    except ConfigError as err:
        raise CliError(f"{err}") from None
    return parse_options({**values, **({"config": overrides} if overrides else {})})


def _cmd_reconstruct(args: argparse.Namespace) -> int:
    from sparis.pipeline.run import reconstruct

    options = _job_options(args)
    console = Console(quiet=args.quiet)
    metrics = reconstruct(
        Path(args.input),
        Path(args.output),
        options,
        gt_mesh=Path(args.gt_mesh) if args.gt_mesh else None,
        report=lambda stage, seconds, info: console.finished(stage, seconds),
        progress=console.pipeline_progress,
        started=console.started,
    )
    print(json.dumps(metrics))
    return 0


def _cmd_config(args: argparse.Namespace) -> int:
    from sparis.pipeline.configtree import JobConfig
    from sparis.pipeline.run import configs

    config = JobConfig(*configs(_job_options(args))).to_dict()
    plain = json.loads(json.dumps(config))  # tuples as lists
    if args.json:
        print(json.dumps(plain, indent=1))
    else:
        import yaml

        print(yaml.safe_dump(plain, sort_keys=False), end="")
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from sparis.data.bundle import Bundle
    from sparis.metrics.figures import FIGURES, report_html, write_figures

    out = Path(args.output)
    if not (out / "scene.zarr").exists():
        raise CliError(f"{out}: no scene.zarr; give the --output folder of a sparis reconstruct run")
    if not all((out / name).exists() for name in FIGURES):  # a run writes them; older runs did not
        write_figures(Bundle.open(out / "scene.zarr"), out)
    print(json.dumps({"report": str(report_html(out))}))
    return 0


def _cmd_export(args: argparse.Namespace) -> int:
    from sparis.data.bundle import Bundle
    from sparis.pipeline.export import export

    source = Path(args.output_or_bundle)
    url = source / "scene.zarr" if (source / "scene.zarr").exists() else source
    bundle = Bundle.open(url)
    dest = Path(args.dest) if args.dest else url.with_name(f"export-{args.to}")
    if dest.exists() and any(dest.iterdir()) and not args.overwrite:
        raise CliError(f"{dest} is not empty; --overwrite writes into it, --dest names another folder")
    paths = export(bundle, dest, args.to, selected_only=not args.all_views)
    print(json.dumps({"target": args.to, "dest": str(dest), "files": [str(p) for p in paths]}))
    return 0


def _job_arguments(parser: argparse.ArgumentParser) -> None:
    """The job's options (named as in the service) and every config field as a dotted flag, both
    generated from their definitions (``sparis.pipeline.options``, ``config_fields.json``)."""
    from sparis.pipeline.configtree import OWNED_BY_OPTIONS, load_table
    from sparis.pipeline.options import describe

    group = parser.add_argument_group("job options (the service's options, same names)")
    for row in describe():
        if row["type"] == "object":
            continue
        kwargs: dict = {
            "dest": f"opt_{row['name']}",
            "default": None,
            "help": (row["help"] + (f" ({row['default']})" if row["default"] is not None else "")).replace(
                "%",
                "%%",  # argparse formats help with %
            ),
        }
        if row["choices"]:
            kwargs["choices"] = row["choices"]
        elif row["type"] == "boolean":
            kwargs["choices"] = ["true", "false"]
        else:
            kwargs["metavar"] = row["type"].upper()
        group.add_argument(f"--{row['name'].replace('_', '-')}", **kwargs)
    for legacy in ("angular-filter", "refine-poses"):  # older spellings of --X false
        group.add_argument(f"--no-{legacy}", action="store_true", help=argparse.SUPPRESS)
    config = parser.add_argument_group(
        "method config: any field by its dotted name, over the profile (sparis config show lists them)"
    )
    config.add_argument(
        "--config", default=None, metavar="FILE", help="YAML or JSON of config fields (nested or dotted)"
    )
    for name, row in load_table().items():
        if name in OWNED_BY_OPTIONS:  # set by the job option above
            continue
        kind = {"numbers": "N,N,..", "off": "null"}.get(row["type"], row["type"].upper())
        text = row["help"].replace("%", "%%") or None
        config.add_argument(f"--{name}", dest=f"cfg:{name}", default=None, metavar=kind, help=text)


def _settings(args: argparse.Namespace, **names: str):
    """Service settings: the flags given override ``SPARIS_*`` environment variables."""
    from pydantic import ValidationError

    from service.settings import Settings

    given = {key: getattr(args, flag) for key, flag in names.items() if getattr(args, flag) is not None}
    try:
        return Settings(**given)
    except ValidationError as err:
        first = err.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise CliError(f"setting {where} (flag or SPARIS_{where.upper()}): {first['msg']}") from None


def _cmd_serve(args: argparse.Namespace) -> int:
    from service.main import serve

    serve(_settings(args, host="host", port="port", data_dir="data", slots="slots"))
    return 0


def _cmd_worker(args: argparse.Namespace) -> int:
    from service.distributed import worker_main

    settings = _settings(args, data_dir="data")
    queues = args.queues.split(",") if args.queues else [settings.celery_queue]
    worker_main(settings, queues, hostname=args.hostname)
    return 0


def _cmd_mesh(args: argparse.Namespace) -> int:
    import dataclasses

    from sparis.data.bundle import Bundle
    from sparis.engine.checkpoint import stored_config
    from sparis.mesh.codec import export_mesh
    from sparis.pipeline.reconstruct import extract_world_mesh

    bundle = Bundle.open(args.bundle)
    # the network's shape and the scene box are the training's: read its config, never retype it
    recon = stored_config(bundle, device=args.device)
    recon = dataclasses.replace(recon, mesh=dataclasses.replace(recon.mesh, resolution=args.resolution))
    # beside the bundle, never over the pipeline's own mesh.ply: named by its resolution
    default = Path(args.bundle).with_name(f"mesh-{args.resolution}.{args.format}")
    out = Path(args.output).with_suffix(f".{args.format}") if args.output else default
    if out.exists() and not args.overwrite:
        raise CliError(f"{out} exists; --overwrite replaces it, --output names another file")
    mesh = extract_world_mesh(bundle, recon)
    info: dict = {}
    if args.texture:
        if args.format == "ply":
            raise CliError("--texture needs --format obj (OBJ + MTL + PNG) or glb")
        from sparis.pipeline.texture import TextureConfig, bake, textured, unwrap

        start = time.perf_counter()
        cut, uv = unwrap(mesh)
        views = bundle.sampling().selected.tolist()
        images = [bundle.image(v) for v in views]
        atlas, seen = bake(
            cut, uv, images, bundle.K[views], bundle.c2w[views], TextureConfig(size=args.texture_size)
        )
        mesh = textured(cut, uv, atlas)
        info = {
            "texture": {
                "size": args.texture_size,
                "seen": round(seen, 4),
                "seconds": round(time.perf_counter() - start, 1),
            }
        }
    export_mesh(mesh, out)
    print(json.dumps({"output": str(out), "faces": len(mesh.faces), **info}))
    return 0


def _list_settings(parser: argparse.ArgumentParser) -> None:
    """``--help`` ends with every service setting, read only when help is asked for (pydantic-settings
    costs every other command 0.4 s at import)."""
    plain = parser.format_help

    def with_settings() -> str:
        try:
            from service.settings import describe_settings
        except ImportError:  # the service's extras are not installed
            return plain() + "\nsettings: install sparis[service] to run the service\n"
        head = "every setting, as an environment variable (or in .env; the flags above win):"
        return f"{plain()}\n{head}\n{describe_settings()}\n"

    parser.format_help = with_settings  # type: ignore[method-assign]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sparis", description=__doc__)
    parser.add_argument("--version", action="version", version=f"sparis {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    toy = sub.add_parser(
        "toy", help="write a procedural toy room with exact ground truth as a dataset folder"
    )
    toy.add_argument("out", help="output dataset folder")
    toy.add_argument(
        "--views", type=_positive("--views", 1), default=None, help="number of views (20; tiny: 4)"
    )
    toy.add_argument("--seed", type=int, default=0, help="seed of the room layout, textures and cameras")
    toy.add_argument(
        "--width", type=_positive("--width", 8), default=None, help="image width (624; tiny: 32)"
    )
    toy.add_argument("--height", type=_positive("--height", 8), default=None, help="image height (468)")
    toy.add_argument("--exposure-jitter", type=float, default=0.0, help="std-dev of a per-view exposure gain")
    toy.add_argument(
        "--tiny", action="store_true", help="the tiny test scene (a cube room, a ball and a box)"
    )
    toy.add_argument("--overwrite", action="store_true", help="write into a non-empty folder")
    toy.add_argument(
        "--realistic",
        action="store_true",
        help="capture it as a phone would: exposure, white balance, vignetting, motion blur, noise, JPEG 85, "
        "SLAM-like pose errors (1 cm, 0.5 deg); depth, normals and true poses go to eval/ only",
    )
    toy.add_argument("--capture-seed", type=int, default=0, help="seed of the capture effects' draws")
    for name in EFFECT_SWITCHES:
        toy.add_argument(f"--no-{name}", action="store_true", help=f"with --realistic: no {name}")
    toy.set_defaults(run=_cmd_toy)

    bundle = sub.add_parser("bundle", help="import a dataset folder, choose views and write a scene bundle")
    bundle.add_argument("input", help="dataset folder in any supported format (docs/formats.md)")
    bundle.add_argument("--output", required=True, help="scene bundle to write (SCENE.zarr)")
    bundle.add_argument("--format", default="auto", help="input format (auto-detected by default)")
    bundle.add_argument("--views", type=_positive("--views", 1), default=None, help="number of views to keep")
    bundle.add_argument(
        "--sampling",
        choices=["all", "uniform", "coverage"],
        default=None,
        help="view sampling (default: coverage with --views, else all)",
    )
    bundle.add_argument("--gt-mesh", default=None, help="ground-truth mesh (PLY/OBJ, input world frame)")
    bundle.add_argument(
        "--colmap-model", type=int, default=None, help="COLMAP: use sparse/N (default: largest)"
    )
    bundle.add_argument("--overwrite", action="store_true", help="replace an existing bundle")
    bundle.set_defaults(run=_cmd_bundle)

    priors = sub.add_parser("priors", help="match views and build the triangulated depth priors of a bundle")
    priors.add_argument("bundle", help="SCENE.zarr written by 'sparis bundle'")
    priors.add_argument(
        "--matcher", choices=["xfeat", "sift", "onnx"], default="xfeat", help="matcher backend"
    )
    priors.add_argument(
        "--xfeat-matcher",
        choices=["guided", "lighterglue", "star"],
        default="guided",
        help="how XFeat features are matched",
    )
    priors.add_argument(
        "--max-keypoints", type=_positive("--max-keypoints", 16), default=4096, help="features per image"
    )
    priors.add_argument("--onnx-model", default=None, help="dense matcher model for --matcher onnx")
    priors.add_argument(
        "--normal-model",
        default=None,
        help="ONNX monocular normal estimator for normal priors (docs/priors.md)",
    )
    priors.add_argument("--no-refine", action="store_true", help="skip the sub-pixel refinement of matches")
    priors.add_argument(
        "--epipolar-weight",
        choices=["code", "paper"],
        default="code",
        help="epipolar weight variant (docs/priors.md)",
    )
    priors.add_argument("--no-angular-filter", action="store_true", help="source = most matches (ablation)")
    priors.add_argument("--no-refine-poses", action="store_true", help="use the given poses as they are")
    priors.add_argument("--export-points", default=None, help="write the prior points as PLY (world, metres)")
    priors.add_argument("--device", default="cpu", help="torch device for learned matchers")
    priors.add_argument("--json", action="store_true", help="print JSON instead of a table")
    priors.add_argument("--quiet", action="store_true", help="no progress on stderr")
    priors.set_defaults(run=_cmd_priors)

    ev = sub.add_parser("evaluate", help="compare a predicted mesh with a GT mesh (JSON metrics)")
    ev.add_argument("pred", help="predicted mesh (PLY/OBJ/GLB), input world frame, metres")
    ev.add_argument("gt", help="ground-truth mesh, same frame")
    ev.add_argument(
        "--cameras", default=None, help="dataset folder or bundle whose cameras decide visibility"
    )
    ev.add_argument("--threshold", type=float, default=0.05, help="precision/recall distance, metres")
    ev.add_argument(
        "--protocol",
        choices=["neuris", "firsthit", "replica", "none"],
        default=None,
        help="culling protocol (default: neuris with --cameras, else none; docs/metrics.md)",
    )
    ev.add_argument("--near", type=float, default=0.05, help="nearest z-depth that counts, metres")
    ev.add_argument(
        "--far",
        type=float,
        default=None,
        help="farthest z-depth that counts, metres (default: the cameras' depth maps' range, else 5)",
    )
    ev.set_defaults(run=_cmd_evaluate)

    fuse = sub.add_parser(
        "fuse", help="fuse a dataset's sensor depth maps into a mesh (TSDF): the GT of an RGB-D capture"
    )
    fuse.add_argument("input", help="dataset folder whose frames have depth maps")
    fuse.add_argument("--output", required=True, help="mesh file (PLY/OBJ/GLB)")
    fuse.add_argument("--voxel", type=float, default=0.02, help="TSDF voxel size, metres")
    fuse.add_argument("--truncation", type=float, default=0.06, help="TSDF truncation, metres")
    fuse.add_argument("--near", type=float, default=0.3, help="nearest depth reading used, metres")
    fuse.add_argument("--far", type=float, default=4.0, help="farthest depth reading used, metres")
    fuse.add_argument(
        "--min-observations", type=int, default=3, help="views that must see a voxel for it to count"
    )
    fuse.set_defaults(run=_cmd_fuse)

    rec = sub.add_parser(
        "reconstruct",
        help="the whole job: dataset -> mesh.ply, metrics.json, scene.zarr",
        usage="sparis reconstruct INPUT --output DIR [options] [--config FILE] [--FIELD.NAME VALUE ...]",
    )
    rec.add_argument("input", help="dataset folder (any supported format) or a scene bundle")
    rec.add_argument("--output", required=True, help="output folder; a partial run there is resumed")
    rec.add_argument("--gt-mesh", default=None, help="GT mesh (input world frame) for the F-score family")
    rec.add_argument("--quiet", action="store_true", help="no progress on stderr (the JSON still comes)")
    _job_arguments(rec)
    rec.set_defaults(run=_cmd_reconstruct)

    cfg = sub.add_parser("config", help="the method config a job runs with")
    cfg_sub = cfg.add_subparsers(dest="config_command", required=True)
    show = cfg_sub.add_parser(
        "show",
        help="print the resolved config (profile, options, overrides) as YAML",
        usage="sparis config show [--json] [options] [--config FILE] [--FIELD.NAME VALUE ...]",
    )
    show.add_argument("--json", action="store_true", help="print JSON")
    _job_arguments(show)
    show.set_defaults(run=_cmd_config)

    mesh = sub.add_parser("mesh", help="re-extract the mesh of a trained bundle")
    mesh.add_argument("bundle", help="SCENE.zarr with a training stage")
    mesh.add_argument(
        "--resolution", type=_positive("--resolution", 8), default=512, help="marching-cubes cells"
    )
    mesh.add_argument("--format", choices=["ply", "obj", "glb"], default="ply", help="mesh file format")
    mesh.add_argument(
        "--output", default=None, help="mesh file (default: mesh-RESOLUTION.FORMAT beside the bundle)"
    )
    mesh.add_argument("--overwrite", action="store_true", help="replace the output file if it exists")
    mesh.add_argument(
        "--texture",
        action="store_true",
        help="obj/glb: a UV atlas (xatlas) baked from the input views instead of vertex colours (minutes)",
    )
    mesh.add_argument(
        "--texture-size", type=_positive("--texture-size", 64), default=1024, help="atlas side, texels"
    )
    mesh.add_argument("--device", default="auto", help="torch device (auto: cuda if available)")
    mesh.set_defaults(run=_cmd_mesh)

    rep = sub.add_parser("report", help="one self-contained HTML page of a run: figures and metrics")
    rep.add_argument("output", metavar="OUT", help="the output folder of a sparis reconstruct run")
    rep.set_defaults(run=_cmd_report)

    exp = sub.add_parser("export", help="a bundle's views, cameras or prior points for other tools")
    exp.add_argument("output_or_bundle", metavar="OUT", help="an output folder (OUT/scene.zarr) or a bundle")
    exp.add_argument(
        "--to",
        required=True,
        choices=["nerfstudio", "sdfstudio", "colmap", "pointcloud", "cameras"],
        help="nerfstudio transforms.json, sdfstudio meta_data.json, COLMAP sparse/0 (text), the prior "
        "points as PLY, or the cameras as JSON",
    )
    exp.add_argument("--dest", default=None, help="folder to write (default: OUT/export-TARGET)")
    exp.add_argument("--all-views", action="store_true", help="every view, not only the selected ones")
    exp.add_argument("--overwrite", action="store_true", help="write into a folder that is not empty")
    exp.set_defaults(run=_cmd_export)

    info = sub.add_parser("info", help="summarise a scene bundle")
    info.add_argument("bundle", help="SCENE.zarr, an fsspec URL or an exported .zip")
    info.add_argument("--json", action="store_true", help="print JSON")
    info.set_defaults(run=_cmd_info)

    serve = sub.add_parser(
        "serve",
        help="run the job service (REST API; settings also from SPARIS_* env)",
    )
    _list_settings(serve)
    serve.add_argument("--host", default=None, help="address to listen on (127.0.0.1)")
    serve.add_argument("--port", type=_positive("--port", 1), default=None, help="port (8000)")
    serve.add_argument("--data", default=None, help="data folder: jobs database, uploads, bundles")
    serve.add_argument(
        "--slots", type=_positive("--slots", 1), default=None, help="jobs that run at once (1)"
    )
    serve.set_defaults(run=_cmd_serve)

    worker = sub.add_parser(
        "worker",
        help="run a Celery worker of the distributed mode (docs/deploy.md)",
    )
    _list_settings(worker)
    worker.add_argument("--queues", default=None, help="comma-separated queues (SPARIS_CELERY_QUEUE: cpu)")
    worker.add_argument("--data", default=None, help="the shared data folder (SPARIS_DATA_DIR)")
    worker.add_argument("--hostname", default=None, help="worker name, e.g. gpu0@%%h (one worker per GPU)")
    worker.set_defaults(run=_cmd_worker)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args))
    except (CliError, SparisError) as err:  # what a user can fix; anything else is a bug: traceback
        code = f" [{err.code}]" if isinstance(err, SparisError) else ""
        print(f"sparis {args.command}: error: {err}{code}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
