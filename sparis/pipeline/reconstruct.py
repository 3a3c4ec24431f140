"""Stages ``training``, ``mesh`` and ``metrics``."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict

import numpy as np
import torch
import trimesh

from sparis.data.bundle import Bundle
from sparis.engine.checkpoint import is_trained, resumed_config
from sparis.engine.config import ReconstructionConfig
from sparis.engine.trainer import Progress, Trainer, load_trained, resolve_device
from sparis.mesh.codec import read_mesh, write_mesh
from sparis.mesh.extract import extract_surface, remove_small_components, search_box
from sparis.mesh.topology import submesh
from sparis.metrics.codec import write_metrics
from sparis.metrics.evaluate import Cameras, EvalConfig, evaluate_meshes, range_config
from sparis.metrics.mesh import mesh_statistics
from sparis.metrics.rendered import RenderMetricsConfig, depth_agreement, psnr, render_pixels
from sparis.metrics.visibility import visible_faces
from sparis.pipeline.carve import free_space_faces, margins, prior_noise
from sparis.priors.build import pixel_points_world, view_points_world
from sparis.priors.codec import read_priors


def run_training(
    bundle: Bundle,
    config: ReconstructionConfig,
    progress: Callable[[Progress], None] | None = None,
    should_stop: Callable[[], bool] | None = None,
) -> dict[str, float]:
    """Stage ``training`` (resumes from the last checkpoint of an interrupted run, under its config)."""
    trainer = Trainer(bundle, resumed_config(bundle, config), progress, should_stop)
    return trainer.run()


#: Fewer prior points than this do not bound the scene well: the whole cube is searched instead.
MIN_BOX_POINTS = 500


def _mesh_box(bundle: Bundle, bound: float) -> tuple[np.ndarray, np.ndarray]:
    """Where to look for the surface (normalised frame): around the triangulated and the plane prior
    points (not the stereo depths: a tenth of the TUM cabinet's are a metre off), inside the cube."""
    to_norm = np.linalg.inv(bundle.world_from_normalised)
    stored = read_priors(bundle)
    K, c2w = bundle.K, bundle.c2w
    kinds = [
        [view_points_world(p, K, c2w) for p in stored.triangulated.values()],
        [pixel_points_world(v, p.pixel, p.depth, K, c2w) for v, p in stored.plane.items()],
    ]
    norm = [np.concatenate(k) @ to_norm[:3, :3].T + to_norm[:3, 3] for k in kinds if k]
    return search_box(norm, bound, MIN_BOX_POINTS)


def extract_world_mesh(
    bundle: Bundle, config: ReconstructionConfig, resolution: int | None = None
) -> trimesh.Trimesh:
    """Marching cubes on the trained SDF, cleaned, coloured, in the input world frame (metres)."""
    model = load_trained(bundle, config)
    device = resolve_device(config.train.device)
    lo, hi = _mesh_box(bundle, config.render.bound)
    mesh = extract_surface(
        model.sdf.sdf, lo, hi, resolution or config.mesh.resolution, config.mesh.chunk, device
    )
    mesh = remove_small_components(mesh, config.mesh.min_component_faces)
    if len(mesh.faces) == 0:
        return mesh
    world = bundle.world_from_normalised
    carving = None
    if config.mesh.carve_margin > 0:
        mesh, carving = _carve(bundle, mesh, config)
        if len(mesh.faces) == 0:
            return mesh
    if config.mesh.crop_to_views:
        views = bundle.sampling().selected
        w, h = bundle.image_size
        world_mesh = mesh.copy()
        world_mesh.apply_transform(world)
        keep = visible_faces(world_mesh, bundle.K[views], bundle.c2w[views], w, h, stride=4)
        mesh = submesh(mesh, keep)
    mesh.visual = trimesh.visual.ColorVisuals(mesh, vertex_colors=_vertex_colours(model, mesh, device))
    mesh.apply_transform(world)
    if carving is not None:
        mesh.metadata["carving"] = carving
    return mesh


def _carve(
    bundle: Bundle, mesh: trimesh.Trimesh, config: ReconstructionConfig
) -> tuple[trimesh.Trimesh, dict]:
    """Free-space carving of a normalised-frame mesh (``sparis.pipeline.carve``), with what it did."""
    cfg = config.mesh
    w, h = bundle.image_size
    world_mesh = mesh.copy()
    world_mesh.apply_transform(bundle.world_from_normalised)
    priors = read_priors(bundle)
    noise = prior_noise(world_mesh, priors, bundle.K, bundle.c2w, w, h)
    used = margins(noise, cfg.carve_margin, cfg.carve_sigmas)
    free = free_space_faces(world_mesh, priors, bundle.K, bundle.c2w, w, h, used, cfg.carve_radius)
    # carving can cut a floater loose from what it touched: the pieces go with the small parts
    out = remove_small_components(submesh(mesh, ~free), cfg.min_component_faces)
    info = {
        "prior_noise": {k: round(v, 5) for k, v in noise.items()},
        "margins": {k: round(v, 5) for k, v in used.items()},
        "free_faces": int(free.sum()),
        "removed_faces": len(mesh.faces) - len(out.faces),
    }
    return out, info


def _vertex_colours(model, mesh: trimesh.Trimesh, device: torch.device) -> np.ndarray:
    """Colour field at the vertices, seen head-on (view direction = -normal), appearance of image 0."""
    out = []
    verts = np.asarray(mesh.vertices, dtype=np.float32)
    for s in range(0, len(verts), 32768):
        x = torch.as_tensor(verts[s : s + 32768], device=device)
        with torch.no_grad():  # the field's gradient is explicit: it needs no autograd graph
            _, feats, grad = model.sdf.with_gradient(x, create_graph=False)
            n = torch.nn.functional.normalize(grad, dim=-1)
            rgb = model.colour(feats, -n, n, torch.zeros(len(x), dtype=torch.long, device=device))
        out.append((rgb.clamp(0, 1) * 255).round().byte().cpu().numpy())
    rgb = np.concatenate(out) if out else np.zeros((0, 3), np.uint8)
    return np.concatenate([rgb, np.full((len(rgb), 1), 255, np.uint8)], 1)


def run_mesh(bundle: Bundle, config: ReconstructionConfig) -> trimesh.Trimesh:
    """Stage ``mesh``: store the extracted mesh (world frame) in the bundle."""
    mesh = extract_world_mesh(bundle, config)
    write_mesh(
        bundle,
        mesh,
        mesh_statistics(mesh),
        resolution=config.mesh.resolution,
        config=asdict(config.mesh),
        carving=mesh.metadata.get("carving"),
    )
    return mesh


def rendered_metrics(
    bundle: Bundle, config: ReconstructionConfig, settings: RenderMetricsConfig | None = None
) -> dict:
    """GT-free metrics of the trained model: PSNR on held-out views (else on training views, so named)
    and the rendered depth's agreement with the triangulated priors (see ``sparis.metrics.rendered``)."""
    cfg = settings or RenderMetricsConfig()
    model = load_trained(bundle, config)
    device = resolve_device(config.train.device)
    rng = np.random.default_rng(0)

    def t(a: np.ndarray) -> torch.Tensor:
        return torch.as_tensor(a, dtype=torch.float32, device=device)

    norm_from_world = t(np.linalg.inv(bundle.world_from_normalised))

    def render(view: int, pixels: torch.Tensor, image_id: int) -> dict[str, np.ndarray]:
        K, c2w = t(bundle.K[view]), t(bundle.c2w[view])
        return render_pixels(model, K, c2w, norm_from_world, pixels, image_id, cfg.chunk)

    selected = bundle.sampling().selected.tolist()
    held_out = [v for v in range(bundle.num_views) if v not in selected]
    kind, views = ("heldout", held_out) if held_out else ("train", selected)
    views = [views[i] for i in np.linspace(0, len(views) - 1, min(cfg.max_views, len(views))).astype(int)]
    w, h = bundle.image_size
    ys, xs = np.mgrid[cfg.stride // 2 : h : cfg.stride, cfg.stride // 2 : w : cfg.stride]
    grid = t(np.stack([xs.ravel(), ys.ravel()], -1))
    scores = []
    for v in views:
        # held-out views have no trained appearance embedding: the first selected view's stands in
        out = render(v, grid, v if v in selected else selected[0])
        scores.append(psnr(out["rgb"], bundle.image(v)[ys, xs].reshape(-1, 3) / 255.0))
    rendered, prior, weight = [], [], []
    for p in read_priors(bundle).triangulated.values():
        if not len(p.depth):
            continue
        sel = rng.choice(len(p.depth), min(cfg.priors_per_view, len(p.depth)), replace=False)
        out = render(p.view, t(p.pixel[sel]), p.view)
        rendered.append(out["z"])
        prior.append(p.depth[sel])
        weight.append(p.certainty[sel] * p.weight[sel])
    cat = lambda a: np.concatenate(a) if a else np.zeros(0, np.float32)  # noqa: E731
    agreement = depth_agreement(cat(rendered), cat(prior), cat(weight), cfg.tolerance)
    return {
        f"{kind}_psnr": round(float(np.mean(scores)), 3) if scores else None,
        "psnr_views": views,
        "prior_depth": agreement,
    }


def run_metrics(
    bundle: Bundle, config: EvalConfig | None = None, recon: ReconstructionConfig | None = None
) -> dict:
    """Stage ``metrics``: mesh statistics, the GT-free rendering metrics when ``recon`` (the training's
    config) is given, and the F-score family against the bundle's GT mesh if it has one."""
    mesh = read_mesh(bundle)
    gt = bundle.gt_mesh()
    if gt is None:
        values: dict = {"mesh": mesh_statistics(mesh)}
    else:
        views = bundle.sampling().selected
        w, h = bundle.image_size
        cams = Cameras(bundle.K[views], bundle.c2w[views], w, h)
        # the input's own depth maps, where it has them, say how far its sensor sees
        config = range_config(config or EvalConfig(), bundle.extra("depth"))
        values = evaluate_meshes(mesh, trimesh.Trimesh(*gt, process=False), cams, config)
        values["mesh"] = values.pop("pred_mesh")
    if recon is not None and is_trained(bundle):
        values["rendering"] = rendered_metrics(bundle, recon)
    write_metrics(bundle, values, {"evaluation": asdict(config)} if gt is not None and config else {})
    return values
